"""Joint design of sections and pivots: the lightest crank and follower that meet every limit while
the mechanism still reaches the poses; optionally with a required probability under tolerances.

Beyond the paper (issue 13, items 1b and 3b). :func:`fourbar.size_sections` sizes the sections of a
*given* mechanism; :func:`design_sections` moves the pivots too. Design variables: the 8 pivot
coordinates X and the crank and follower diameters (solid round rods, as in the paper's example).

**Program** (:mod:`fourbar.studies.joint_program`, every formula generated from
:mod:`fourbar.symbolic.joint_design` with exact derivatives):

- minimize the link volume ``pi/4 (d_c^2 L_c + d_f^2 L_f)``;
- subject to the **pose-error proxy** ``e^2 <= t^2`` for p, q and r at every pose, e the distance
  of the prescribed point from the closest pose the mechanism reaches, to first order in the
  residuals of eqs 1, 2 (:func:`fourbar.studies.joint_program.pose_error_proxy`; a length, where
  objective 26 is in length^4 and is no bound an engineer can set);
- every link (crank, coupler, follower, ground) at least ``DEGENERATE_LINK`` times the poses' size
  long (:func:`fourbar.model.poses.pose_size`), as smooth constraints on the squared lengths: least
  volume would otherwise pull the crank or the follower to zero length, which is no four-bar
  (each solve, :func:`~fourbar.studies.joint_program.chance_solve`, is first run without them
  and repeated with them if a link comes out shorter: an optimum that meets them without them is
  also the optimum with them, and SLSQP's path is sensitive to the extra rows);
- and to every limit at every pose at the synthesis configurations (a0, D_j a1, b0, D_j b1, load
  at q_j; D_j of eq 3 as :func:`fourbar.size_sections` and :func:`fourbar.reliability`): torque
  (eq 18), crank deflection (eq 25), follower buckling (eq 21, Euler, or Johnson with a yield
  strength) and, with ``allowable_stress``, the crank's root bending stress and the follower's
  axial stress: ``|u| <= 1`` (``u <= 1`` for buckling), u the signed utilisation.

**The pose-error bound.** e is a first-order proxy; what is bounded is the real pose error of the
rigid mechanism (:func:`fourbar.pose_error`, the largest distance of p, q, r from the prescribed
points on the mechanism's branch, in the poses' unit). The proxy bound t starts at ``bound``
(per pose); after each solve the pose error is measured and t scaled at each pose by
``BOUND_AIM bound / (its pose error)`` (0.97; clipped to [0.25, 4]: smaller after a miss, larger
after a pose error well inside the bound), at most ``max_rounds`` solves, each from the same start,
stopping at a design that meets everything with its pose error at least ``BOUND_STOP`` (0.93) of
the bound. The lightest design that meets everything is returned; if no solve does, the start
with its sections sized (:func:`fourbar.size_sections`, which meets every limit) when its pose
error is within the bound (never worse than sizing alone; the message says so and names the
closest solve's miss), else the solve closest to meeting everything (the larger of its pose
error's relative excess over the bound and its worst utilisation's over 1). The default bound is
``DEFAULT_POSE_TOLERANCE`` times the poses' size; a start that misses the poses by more than that
is named in the message with its miss (the design must then do better than its start). The
loaded pose error (the coupler under the load with the designed sections,
``elastic_angles="refit"``) is reported, not bounded: thinner sections deflect more.

**Chance constraints** (``tolerances`` and ``probability`` p): each limit must hold with
probability p at every pose, by FOSM: ``1 - |u| >= z_p S`` with ``z_p = Phi^-1(p)`` and
``S = |grad u * sigma|`` (:func:`fourbar.studies.reliability.fosm_std`, the exact gradient with
respect to the random variables of :func:`fourbar.reliability`: pivots, diameters, E factor, force
factor). S is held fixed in a solve and updated from the solution until it changes by less than
1e-4 (at most 10 solves; the usual sequential scheme, each solve with exact gradients). The design
is then checked in Monte Carlo samples (:func:`fourbar.reliability`): FOSM is first order, and a
utilisation such as the deflection's ``~ d^-4`` is skewed, and "at every pose" is a joint
event, so FOSM's probability can be optimistic; where a **calibration sample** (seeds
``seed + 1000003 + k``, k < 3) shows a limit's probability ``p_k`` below the aim
``p* = p + 3 sqrt(p (1 - p) / n_samples)`` (three standard errors above p, so that a fresh sample's
estimate, itself scattered by one standard error, still comes out at or above p), that limit's z
is raised by ``Phi^-1(p*) - Phi^-1(p_k)`` and the design solved again. The returned design is checked in a
**fresh Monte Carlo sample** (:func:`fourbar.reliability` with ``seed``; the
design itself uses no sample): the probability that each limit holds at all poses and its
standard error ``se``; the stresses are evaluated on the same samples. **Rule:** the probability
is required **per limit** (each limit at all poses, not all limits together) and met when
``p_MC >= p`` for every limit, in that fresh sample (no allowance for its scatter). The same
samples also give the probability that all limits hold together (at most the smallest per-limit
one; reported, not required) and the probability that the pose error is within the bound (the
bound is a nominal constraint: reported, not held with probability p). ``n_samples`` must be at
least ``10 / (1 - p)`` (:func:`min_samples`).

**Success** only when SLSQP converged, every limit holds (:func:`fourbar.model.limits.check_limits`
with the designed sections, utilisation <= 1; stresses likewise), the pose error is within the
bound at every pose (all reachable on the mechanism's branch), no link is degenerate (shorter than
``DEGENERATE_LINK`` times the poses' size; a coincident pair of pivots is reported so, never
raised), and with a probability the Monte Carlo rule holds. Units: any consistent set (results do not depend on it).
"""
import numpy as np

from .._progress import progress_bar
from .._validate import number, positive, whole_number
from ..model.elastic import LoadCase
from ..model.limits import check_limits, exceeds
from ..model.mechanism import as_fourbar, design_vector
from ..model.poses import choose_displacements, displacement_matrices, moved, pose_size, validate_points
from ..model.reach import pose_error
from ..synthesis.program import DEFAULT_POSE_TOLERANCE, synthesize
from ..synthesis.seeds import DEGENERATE_LINK
from .joint_program import JointProgram, chance_solve, link_lengths_squared, magnitude, utilisations, volume
from .reliability import Tolerances, reliability
from .reliability_result import standard_error
from .joint_result import JointDesign
from .sizing import size_sections

__all__ = ["JointDesign", "design_sections", "min_samples"]

_LINKS = ("crank", "coupler", "follower", "ground")       # the order of link_lengths_squared
_CALIBRATIONS, _CAL_SEED = 3, 1_000_003       # FOSM corrections from calibration samples (seed + _CAL_SEED + k)
_AIM_SE = 3.0                                 # the calibration aims this many standard errors above p


def ndtr(x):
    """The standard normal CDF (scipy.special.ndtr, imported on first use: ~0.2 s)."""
    from scipy.special import ndtr as _ndtr
    return _ndtr(x)


def ndtri(p):
    """Its inverse (scipy.special.ndtri, imported on first use)."""
    from scipy.special import ndtri as _ndtri
    return _ndtri(p)


def _probability(p):
    if p is None:
        return None
    v = number(p, "probability") if not isinstance(p, str) else None
    if v is None or not 0.0 < v < 1.0:
        raise ValueError(f"probability must be a number strictly between 0 and 1 (e.g. 0.99), got {p!r}")
    return v


def _check(points, load_case, pose_error_bound, allowable_stress, tolerances, probability, n_samples, seed,
           max_rounds):
    pts = validate_points(points, "points", min_poses=2, distinct=True)
    if not isinstance(load_case, LoadCase):
        raise ValueError(f"load_case must be a fourbar.LoadCase (the force, limits and moduli to design for), "
                         f"got {load_case!r}")
    bound = None if pose_error_bound is None else positive(pose_error_bound, "pose_error_bound", allow_array=False)
    sa = None if allowable_stress is None else positive(allowable_stress, "allowable_stress", allow_array=False)
    p = _probability(probability)
    if (p is None) != (tolerances is None):
        raise ValueError("probability and tolerances go together: a required probability needs the tolerances "
                         f"(fourbar.Tolerances) it holds under, got probability={probability!r}, "
                         f"tolerances={tolerances!r}")
    if tolerances is not None and not isinstance(tolerances, Tolerances):
        raise ValueError(f"tolerances must be a fourbar.Tolerances, got {tolerances!r}")
    n = whole_number(n_samples, "n_samples", 1)
    if p is not None and n < min_samples(p):
        raise ValueError(f"n_samples must be at least {min_samples(p)} (= 10 / (1 - probability)) to resolve the "
                         f"probability {p:g} in the Monte Carlo check, got {n_samples!r}")
    return pts, bound, sa, p, n, whole_number(seed, "seed"), whole_number(max_rounds, "max_rounds", 1)


def min_samples(p):
    """The fewest Monte Carlo samples that resolve a probability p: ``ceil(10 / (1 - p))`` (about ten
    expected failures, so that an estimate of 1 +- 0 cannot pass for a met requirement)."""
    return int(np.ceil(10.0 / (1.0 - p) - 1e-9))


def _assess(prog, res, text, S, z, bound, start=None):
    """Everything about one solve, or with ``start`` = (x, d) about the start itself with its sized
    sections (taken as they are: a round trip through the program's variables moves x by an ulp,
    enough to put a utilisation of exactly 1 above it): design, volume, limits, pose error,
    messages, ok."""
    if start is not None:
        x, d = (np.asarray(v, float) for v in start)
    else:
        x, d = prog.design(res.x) if res is not None else prog.design(prog.y_ref)
    lc = prog.lc.replace(crank_diameter=float(d[0]), follower_diameter=float(d[1]))
    msg = [text if res is None or res.success else f"SLSQP: {text}"]
    ok = start is not None or (res is not None and bool(res.success))
    solver_ok = ok
    lengths = np.sqrt(link_lengths_squared(x)[0])
    short = [n for n, v in zip(_LINKS, lengths) if not v >= DEGENERATE_LINK * pose_size(prog.pts)]
    if short:
        msg.append(f"degenerate design: {', '.join(short)} shorter than {DEGENERATE_LINK:g} x the pose size")
    check = check_limits(x[0:2], moved(prog.D, x[2:4]), x[4:6], moved(prog.D, x[6:8]), prog.q, lc)
    limits = {}
    for lim in check.limits:
        w = lim.worst_pose or 1
        limits[lim.name] = {"value": float(lim.value[w - 1]), "limit": float(lim.limit[w - 1]),
                            "utilisation": float(lim.utilisation[w - 1]), "pose": w}
    u, J, _, _ = prog.evaluate(x, d)
    if prog.sa is not None:
        for k, name in enumerate(prog.names[3:], start=3):
            a = np.abs(u[:, k])
            w = int(np.nanargmax(a))
            limits[name] = {"value": float(a[w] * prog.sa), "limit": prog.sa, "utilisation": float(a[w]), "pose": w + 1}
    bad = [n for n, v in limits.items() if exceeds(v["utilisation"]) or not np.isfinite(v["utilisation"])] \
        + list(check.violated)
    if check.locked.any() or bad:
        msg.append("limits exceeded: " + ", ".join(f"{n} {limits[n]['utilisation']:.4g} (pose {limits[n]['pose']})"
                                                   for n in dict.fromkeys(bad)) + (" lock-up" if check.locked.any()
                                                                                   else ""))
    try:
        pe = pose_error(x, prog.pts)
    except ValueError:                        # coincident pivots: no four-bar (reported as degenerate above)
        pe = None
    if pe is None:
        worst, rot, errors, reached = np.inf, np.nan, np.full(len(prog.pts), np.inf), False
    else:
        worst, rot = float(np.max(pe.max_distance)), float(np.nanmax(np.abs(pe.rotation_error)))
        errors, reached = pe.max_distance, bool(np.all(pe.reachable))
    if pe is not None and not reached:
        msg.append(f"the mechanism does not reach every pose on its branch ({pe.note})")
    elif pe is not None and worst > bound:
        msg.append(f"pose error {worst:.4g} above the bound {bound:.4g} (pose {int(np.argmax(pe.max_distance)) + 1})")
    fosm = None
    if prog.sigma is not None:
        Sf = prog.std(J)
        with np.errstate(divide="ignore", invalid="ignore"):
            pj = np.where(Sf > 0, ndtr((1.0 - magnitude(u, prog.names)) / Sf), 1.0 * (magnitude(u, prog.names) <= 1))
        fosm = {n: float(np.min(pj[:, k])) for k, n in enumerate(prog.names)}
    ok = ok and len(msg) == 1
    return dict(x=x, d=d, lc=lc, volume=volume(x, *d)[0], limits=limits, worst=worst, rot=rot, errors=errors,
                pe_ok=bool(reached and worst <= bound), ok=ok, msg=msg, fosm=fosm, solver_ok=solver_ok)


def _loaded_pose_error(a, pts):
    """Worst loaded pose error (:func:`fourbar.pose_error`, ``elastic_angles="refit"``) of an assessed
    design with its sections, or NaN where it cannot be evaluated (a degenerate design)."""
    try:
        e = pose_error(a["x"], pts, a["lc"], elastic_angles="refit").worst_elastic
        return float("nan") if e is None else float(e)
    except ValueError:
        return float("nan")


#: The proxy bound's adjustment (`_search`): aim each pose's error at this fraction of the bound,
#: stop once a design meets everything with its worst error at least BOUND_STOP of the bound. The
#: proxy's ratio to the real pose error changes by a few percent from one solve to the next, so an
#: aim closer to the bound keeps landing just outside it (a 6-pose problem with a 1 mm coupler
#: triangle: 0.148 against 0.146 after 8 solves with 0.99 / 0.98); the stop lies below the aim by
#: that scatter, else a design landing a little under the aim is solved again unchanged.
BOUND_AIM, BOUND_STOP = 0.97, 0.93


def _excess(a, bound):
    """How far an assessed solve is from meeting everything: the larger of the pose error's relative
    excess over the bound and the worst utilisation's over 1 (inf for a pose not reached or a
    limit that cannot be evaluated); 0 for a design within both."""
    pose = max(a["worst"] / bound - 1.0, 0.0) if np.isfinite(a["worst"]) else np.inf
    u = [v["utilisation"] for v in a["limits"].values()]
    limit = max([max(x - 1.0, 0.0) if np.isfinite(x) else np.inf for x in u], default=0.0)
    return max(pose, limit)


def _rank(a, bound):
    """Order of assessed solves, best last: meeting everything, then the smaller excess over the
    bound and the limits (`_excess`), then the lighter."""
    return a["ok"], -_excess(a, bound), -a["volume"]


def _search(prog, bound, z, max_rounds, bar=None):
    """The pose-error bound's adjustment (module notes): (the best assessed solve, solves run); a
    progress ``bar`` counts the solves."""
    tol = np.full(len(prog.pts), bound)
    best, rounds = None, 0
    for rounds in range(1, max_rounds + 1):
        res, text, S, _ = chance_solve(prog, tol, z, None)
        if bar is not None:
            bar.update(1)
        a = _assess(prog, res, text, S, z, bound)
        a["tol"] = tol
        if best is None or _rank(a, bound) > _rank(best, bound):
            best = a
        e = a["errors"]
        if (a["ok"] and a["worst"] >= BOUND_STOP * bound) or not np.all(np.isfinite(e)):
            break
        tol = tol * np.clip(BOUND_AIM * bound / np.maximum(e, 1e-300), 0.25, 4.0)
    return best, rounds


def _monte_carlo(a, prog, tolerances, n_samples, seed, pose_tolerance=None):
    """Monte Carlo (:func:`fourbar.reliability`) of an assessed design: (probability per limit that it
    holds at all poses, its standard error, the probability that all limits hold together at all
    poses, the probability that the pose error is within ``pose_tolerance`` or None), all from the
    same samples."""
    rel = reliability(a["x"], prog.pts, a["lc"], tolerances, n_samples=n_samples, seed=seed, n_check=0,
                      pose_tolerance=pose_tolerance)
    held = {k: rel.worst[k] <= 1.0 for k in ("torque", "deflection", "buckling")}     # NaN (not evaluable) fails
    if prog.sa is not None:
        V = rel.samples
        valid = np.all(V[:, 8:] > 0, axis=1)
        with np.errstate(all="ignore"):
            u, _ = utilisations(V[:, :8], prog.D, prog.q, prog.lc, V[:, 8], V[:, 9], prog.sa, force_factor=V[:, 11])
        for k, name in enumerate(prog.names[3:], start=3):
            held[name] = valid & (np.abs(u[..., k]).max(axis=1) <= 1.0)
    mc = {k: float(np.mean(v)) for k, v in held.items()}
    se = {k: standard_error(p, n_samples) for k, p in mc.items()}
    joint = float(np.mean(np.all(np.stack(list(held.values())), axis=0)))
    return mc, se, joint, None if pose_tolerance is None else rel.monte_carlo["pose error"]


def _design(prog, pts, bound, z, p, tolerances, n_samples, seed, max_rounds, x_start, d_start, bar):
    """The solves of :func:`design_sections` (module notes): the bound's adjustment, the sized start
    when no solve meets everything (deterministic), the calibration and the fresh Monte Carlo
    check (with a probability). Returns (best assessed, solves, messages, Monte Carlo, its standard
    errors, all limits together, pose error within the bound)."""
    best, rounds = _search(prog, bound, z, max_rounds, bar)
    if p is None and not best["ok"]:       # never worse than sizing the start's sections alone
        start = _assess(prog, None, "", None, z, bound, start=(x_start, d_start))
        if start["ok"]:
            start["tol"] = np.full(len(pts), np.nan)                  # not solved: no proxy bound
            why = best["msg"][1:] if best["solver_ok"] else best["msg"]
            start["msg"] = [f"the start with its sections sized by fourbar.size_sections meets everything; no solve "
                            f"improved on it (the closest: {'; '.join(why)})"]
            best = start
    msg = list(best["msg"])
    mc = se = joint = p_pose = None
    if p is not None:
        aim = min(p + _AIM_SE * standard_error(p, n_samples), 0.5 * (1.0 + p))
        for k in range(_CALIBRATIONS):               # calibration samples: never the fresh one below
            mc = _monte_carlo(best, prog, tolerances, n_samples, seed + _CAL_SEED + k)[0]
            gap = np.array([max(float(ndtri(aim) - ndtri(np.clip(mc[n], 1e-9, 1 - 1e-9))), 0.0) for n in prog.names])
            if not np.any(gap > 0):
                break
            best, r = _search(prog, bound, z + gap, max_rounds, bar)
            z, rounds = z + gap, rounds + r
        msg = list(best["msg"])
        mc, se, joint, p_pose = _monte_carlo(best, prog, tolerances, n_samples, seed, pose_tolerance=bound)
        miss = [f"{k} {v:.4f} +- {se[k]:.4f}" for k, v in mc.items() if v < p]
        if miss:
            msg.append(f"Monte Carlo probability (fresh sample, seed {seed}) below the required {p:g}: "
                       + ", ".join(miss))
    return best, rounds, msg, mc, se, joint, p_pose


def design_sections(points, load_case, pose_error_bound=None, x0=None, allowable_stress=None, tolerances=None,
                    probability=None, n_samples=20000, seed=1, max_rounds=8, progress=None):
    """The lightest solid round crank and follower, and the pivots, meeting every limit within a
    pose-error bound (module notes); optionally with a required probability under tolerances.

    Parameters
    ----------
    points : array_like (N, 3, 2)
        Prescribed coupler points p, q, r; the load acts at q.
    load_case : fourbar.LoadCase
        Force, tau_max (eq 18), delta_max (eq 25), moduli, optional yield strength (Johnson); its
        diameters are replaced by the designed ones.
    pose_error_bound : float, optional
        Largest allowed pose error of the rigid mechanism (poses' unit, :func:`fourbar.pose_error`).
        Default: ``DEFAULT_POSE_TOLERANCE`` times the poses' size (a start that misses by more is
        named in the message).
    x0 : mechanism, optional
        The start (any form of :func:`fourbar.model.mechanism.design_vector`); default
        :func:`fourbar.synthesize` ``(points, load_case)``. Start diameters: :func:`fourbar.size_sections`.
    allowable_stress : float, optional
        Also bound the crank's root bending stress and the follower's axial stress by it.
    tolerances : fourbar.Tolerances, optional; probability : float in (0, 1), optional
        Together: chance constraints, the probability required of each limit separately (module
        notes), checked by Monte Carlo with ``n_samples`` (at least ``10 / (1 - probability)``)
        samples and ``seed``.
    max_rounds : int
        Most solves of the pose-error bound's adjustment.
    progress : bool, optional
        A progress bar (tqdm) counting the solves, shown after a second; False: none.

    Returns
    -------
    JointDesign
        The lightest design that meets every limit and the pose-error bound (``success``); if no
        solve does, the start with its sections sized (:func:`fourbar.size_sections`) when that
        meets them (deterministic design; the message says so and names the closest solve's
        miss), else the solve closest to meeting everything, with ``success`` False and what failed.

    Raises
    ------
    ValueError
        For bad arguments, naming them.
    """
    pts, bound, sa, p, n_samples, seed, max_rounds = _check(points, load_case, pose_error_bound, allowable_stress,
                                                            tolerances, probability, n_samples, seed, max_rounds)
    x_start = design_vector(synthesize(pts, load_case).x if x0 is None else as_fourbar(x0, pts, name="x0"))
    sized = size_sections(x_start, pts, load_case, allowable_stress=sa)
    d_start = np.array([sized.crank_diameter, sized.follower_diameter])
    D = displacement_matrices(pts)
    size = pose_size(pts)
    prog = JointProgram(pts, D, choose_displacements(pts, "auto")[0], load_case, sa, x_start, d_start,
                        None if p is None else tolerances.sigma, min_link=DEGENERATE_LINK * size)
    pe0 = pose_error(x_start, pts)
    e0 = float(np.max(pe0.max_distance)) if np.all(pe0.reachable) else np.inf
    notes = []
    if bound is None:
        bound = DEFAULT_POSE_TOLERANCE * size
        if not e0 <= bound:
            notes.append(f"the start ({'given' if x0 is not None else 'synthesized'}) missed the poses by "
                         + (f"{e0:.4g}" if np.isfinite(e0) else "more than any distance (a pose not reached)")
                         + f"; default bound {DEFAULT_POSE_TOLERANCE:g} x the pose size = {bound:.4g}")
    z = np.zeros(len(prog.names)) if p is None else np.full(len(prog.names), float(ndtri(p)))
    bar = progress_bar(None, progress, "joint design", unit="solve")
    try:
        best, rounds, msg, mc, se, joint, p_pose = _design(prog, pts, bound, z, p, tolerances, n_samples, seed,
                                                           max_rounds, x_start, d_start, bar)
    finally:
        if bar is not None:
            bar.close()
    ok = best["ok"] and len(msg) == len(best["msg"])
    return JointDesign(mechanism=best["x"], crank_diameter=float(best["d"][0]), follower_diameter=float(best["d"][1]),
                       link_volume=best["volume"], start_volume=sized.link_volume, limits=best["limits"],
                       worst_pose_error=best["worst"], worst_rotation_error=best["rot"], pose_error_bound=bound,
                       worst_loaded_pose_error=_loaded_pose_error(best, pts),
                       defect_bound=float(np.max(best["tol"])), success=bool(ok), message="; ".join(msg + notes),
                       rounds=rounds,
                       points=pts, load_case=best["lc"], allowable_stress=sa, probability=p,
                       tolerances=tolerances if p is not None else None, monte_carlo=mc, standard_error=se,
                       all_limits_probability=joint, pose_error_probability=p_pose,
                       fosm=best["fosm"], n_samples=n_samples if p is not None else None,
                       seed=seed if p is not None else None)
