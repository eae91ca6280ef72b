"""Test oracles: plain-loop reference implementations the library is checked against.

``select_bruteforce`` is the motion-generator selection of section 7 (Appendix 2, Fig. 4 blocks
1-4) written as a Python loop over pairs of dyads, one `FourBar` per pair, using only the public
model API (`FourBar`, `displacement_matrices`, objective 26). It shares no code with
``fourbar.studies.selection``: degenerate pairs are those `FourBar` refuses, Appendix 2
``"literal"`` runs the MathCAD loop on coordinates (`appendix2_loop`), the other readings are
their sentences in the selection module's notes, objective 26 is evaluated one pair at a time.
Used by ``tests/test_selection.py`` and ``benchmarks/bench_selection.py`` (which puts ``tests/``
on ``sys.path``, as pytest does).
"""
from __future__ import annotations

import numpy as np

from fourbar.model.kinematics import GRASHOF_TYPES, FourBar
from fourbar.model.poses import displacement_matrices, validate_points
from fourbar.synthesis.objective import objective as objective26

APPENDIX2_MODES = ("literal", "counterpart", "same-point", "none")


def appendix2_loop(row, CRANK):
    """Appendix 2 for ONE row (a0, a1, b0, b1), transcribed loop by loop: True if the row is kept."""
    half, M1 = len(CRANK) // 2, row
    for j in range(half):
        if np.array_equal(row[0], CRANK[j]):                # continue if cell_i,0 = CRANK_j
            continue
        M1 = None if np.array_equal(row[2], CRANK[j + half]) else M1   # M1 <- (inf ...) if ...
    return M1 is not None


def _appendix2_reading(c, f, m, mode):
    """The non-literal readings for crank dyad ``c``, follower dyad ``f`` of ``2 m`` dyads."""
    if mode == "counterpart":       # drop (b_j, a_j): a sweep point's own pair with roles swapped
        return not (c >= m and f == c - m)
    if mode == "same-point":        # keep only the sweep solutions (a_j, b_j)
        return c < m and f == c + m
    return True                     # "none"


def _checked_inputs(loci, grashof, mu_min, mu_max, points, objective_limit, appendix2):
    """The oracle's own argument checks (ValueError naming the argument, as `select` raises)."""
    arrays = {}
    for name, value in loci.items():
        a = np.asarray(value, dtype=float)
        if a.ndim != 2 or a.shape[1] != 2 or len(a) < 1:
            raise ValueError(f"{name} must have shape (M, 2) with M >= 1, got {a.shape}")
        if not np.all(np.isfinite(a)):
            raise ValueError(f"{name} must be finite")
        arrays[name] = a
    if len({a.shape for a in arrays.values()}) > 1:
        raise ValueError(f"a0, a1, b0, b1 must have the same shape (M, 2), got {[a.shape for a in arrays.values()]}")
    if grashof is not None and grashof not in GRASHOF_TYPES:
        raise ValueError(f"grashof must be None or one of {GRASHOF_TYPES}, got {grashof!r}")
    if not 0.0 <= float(mu_min) < float(mu_max) <= 180.0:
        raise ValueError(f"mu_min, mu_max must satisfy 0 <= mu_min < mu_max <= 180, got {mu_min}, {mu_max}")
    if appendix2 not in APPENDIX2_MODES:
        raise ValueError(f"appendix2 must be one of {APPENDIX2_MODES}, got {appendix2!r}")
    pts = None if points is None else validate_points(points, "points")
    if objective_limit is not None and (pts is None or float(objective_limit) < 0):
        raise ValueError("objective_limit must be >= 0 and needs points")
    return arrays, pts


def _has_defects(fb, D):
    """Branch/order defect or an unreachable pose (`FourBar.crank_angles`)."""
    ca = fb.crank_angles(D)
    return bool(ca.defects) or not np.all(np.isfinite(ca.residual))


def select_bruteforce(a0, a1, b0, b1, grashof="crank-rocker", mu_min=40, mu_max=140, points=None,
                      read_as_one_locus=True, check_defects=True, objective_limit=None, appendix2="literal"):
    """The selection of ``fourbar.selection.select`` as a plain loop; returns ``(pair or None, counts)``."""
    loci, pts = _checked_inputs(dict(a0=a0, a1=a1, b0=b0, b1=b1), grashof, mu_min, mu_max, points,
                                objective_limit, appendix2)
    m = len(loci["a0"])
    fixed, moving = np.concatenate([loci["a0"], loci["b0"]]), np.concatenate([loci["a1"], loci["b1"]])
    D = None if pts is None else displacement_matrices(pts)

    def stages(c, f):  # yields each filter's verdict in order; stops at the first failure
        try:
            fb = FourBar(fixed[c], moving[c], fixed[f], moving[f])
        except ValueError:
            yield "distinct", False
            return
        lo, hi = fb.transmission_angle_range()
        checks = [("distinct", lambda: True), ("grashof", lambda: grashof is None or fb.grashof_type == grashof),
                  ("appendix2", lambda: appendix2_loop((fixed[c], moving[c], fixed[f], moving[f]), fixed)
                   if appendix2 == "literal" else _appendix2_reading(c, f, m, appendix2)),
                  ("transmission", lambda: mu_min <= lo and hi <= mu_max)]
        if objective_limit is not None:
            x = np.concatenate([fb.a0, fb.a1, fb.b0, fb.b1])
            checks.append(("objective", lambda: float(objective26(x, D)) <= objective_limit))
        for name, check in checks:
            ok = bool(check())
            yield name, ok
            if not ok:
                return
        L = fb.link_lengths
        survivors.append((L["crank"] + L["coupler"] + L["follower"] + L["ground"], c, f, fb))

    names = ["distinct", "grashof", "appendix2", "transmission"] + (["objective"] if objective_limit is not None else [])
    counts, survivors = {"candidates": 0, **dict.fromkeys(names, 0)}, []
    for c in range(2 * m if read_as_one_locus else m):
        for f in (range(2 * m) if read_as_one_locus else range(m, 2 * m)):
            if c != f:
                counts["candidates"] += 1
                for name, ok in stages(c, f):
                    counts[name] += ok
    for k, name in enumerate(names):
        if counts[name] == 0:
            return None, {n: counts[n] for n in ["candidates"] + names[:k + 1]}
    survivors.sort(key=lambda t: t[:3])
    if check_defects and pts is not None:
        clean = next((t[1:3] for t in survivors if not _has_defects(FourBar(
            t[3].a0, t[3].a1, t[3].b0, t[3].b1, coupler_points=pts[0]), D)), None)
        counts["defects"] = int(clean is not None)
        return clean, counts
    return survivors[0][1:3], counts


def scan_pose_error(mech, pts, n=40000):
    """Per pose, the largest distance of a prescribed point from the closest pose the linkage
    reaches on pose 1's branch: circle intersection over a grid of ``n`` crank angles (nothing
    from the package: an independent position analysis). Its own resolution is about
    (crank + coupler-point arm) * pi / n."""
    a0, a1, b0, b1 = (np.asarray(mech[k], float) for k in ("a0", "a1", "b0", "b1"))
    r, c, f = np.linalg.norm(a1 - a0), np.linalg.norm(b1 - a1), np.linalg.norm(b1 - b0)
    cross = lambda u, v: u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]  # noqa: E731
    sign = np.sign(cross(b0 - a1, b1 - a1))
    th = np.linspace(0, 2 * np.pi, n, endpoint=False)
    A1 = a0 + r * np.stack([np.cos(th), np.sin(th)], -1)
    d = b0 - A1
    L = np.linalg.norm(d, axis=-1)
    x = (c * c - f * f + L * L) / (2 * L)
    h2 = c * c - x * x
    u = d / L[:, None]
    B1 = A1 + x[:, None] * u + (sign * np.sqrt(np.maximum(h2, 0)))[:, None] * np.stack([-u[:, 1], u[:, 0]], -1)
    e0 = (b1 - a1) / c
    loc = np.stack([((pts[0] - a1) * e0).sum(-1), cross(e0, pts[0] - a1)], -1)
    e = (B1 - A1) / c
    n_ = np.stack([-e[:, 1], e[:, 0]], -1)
    carried = A1[:, None] + loc[None, :, :1] * e[:, None] + loc[None, :, 1:] * n_[:, None]
    dist = np.linalg.norm(carried[None] - pts[:, None], axis=-1).max(-1)
    dist = np.where((h2 >= 0)[None], dist, np.inf)
    return dist.min(axis=1)


def torque_by_virtual_work(x, coupler, theta, force):
    """|T| at crank angles theta of the mechanism x carrying the coupler points ``coupler`` (pose 1's
    p, q, r), the force at q: T = -F . dq/dtheta (virtual work, central differences) on an
    independent position analysis (circle intersection on pose 1's branch): nothing from the
    package."""
    a0, a1, b0, b1 = np.asarray(x, float).reshape(4, 2)
    r, c, f = np.linalg.norm(a1 - a0), np.linalg.norm(b1 - a1), np.linalg.norm(b1 - b0)
    cross = lambda u, v: u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]  # noqa: E731
    sign = np.sign(cross(b0 - a1, b1 - a1))
    e0 = (b1 - a1) / c
    q_local = np.array([(coupler[1] - a1) @ e0, cross(e0, coupler[1] - a1)])

    def q_at(th):
        A1 = a0 + r * np.stack([np.cos(th), np.sin(th)], -1)
        d = b0 - A1
        L = np.linalg.norm(d, axis=-1)
        along = (c * c - f * f + L * L) / (2 * L)
        u = d / L[:, None]
        B1 = A1 + along[:, None] * u + (sign * np.sqrt(c * c - along ** 2))[:, None] * np.stack([-u[:, 1], u[:, 0]], -1)
        e = (B1 - A1) / c
        return A1 + q_local[0] * e + q_local[1] * np.stack([-e[:, 1], e[:, 0]], -1)
    h = 1e-6
    dq = (q_at(theta + h) - q_at(theta - h)) / (2 * h)
    return np.abs(dq @ np.asarray(force, float))
