"""Section sizing: the smallest crank and follower diameters that meet the elastic limits.

Design for stiffness and strength (beyond the paper, issue 13). The crank and the follower are
solid round rods (the paper's example); the loads (eqs 17, 20, 24, :func:`fourbar.model.statics.static_loads`)
do not depend on the diameters, so each limit gives the smallest diameter in closed form, pose by
pose, and the section is the largest of these over the poses:

=========================  ===========================================  ====================================
limit                      condition                                    smallest diameter
=========================  ===========================================  ====================================
crank deflection (eq 25)   ``|R_at| L^3 / (3 E I) <= delta_max``         ``(64 |R_at| L^3 / (3 pi E delta_max))^(1/4)``
crank bending stress       ``M c / I <= sigma_a``, ``M = |R_at| L``,      ``(32 |R_at| L / (pi sigma_a))^(1/3)``
                           ``c = d/2`` (root of the cantilever)
follower buckling (eq 21)  ``R_b <= P_cr``, Euler (eq 19)               ``(64 R_b L^2 / (pi^3 E))^(1/4)``
                           or Johnson's load (short follower)           ``sqrt(4 R_b / (pi sigma_y) + 4 sigma_y L^2 / (pi^2 E))``
follower axial stress      ``|R_b| / A <= sigma_a``                      ``sqrt(4 |R_b| / (pi sigma_a))``
=========================  ===========================================  ====================================

with ``I = pi d^4 / 64``, ``A = pi d^2 / 4``; these are derived by inverting the limits with sympy in
:mod:`fourbar.symbolic.sizing` (the tests check the two agree). Johnson's case is closed-form as
well, because for a solid round rod ``A (L/r)^2 = 4 pi L^2`` does not depend on d: Euler applies
while the rod is thinner than ``d_t = 4 L / (pi sqrt(2 E / sigma_y))`` (slenderness at Johnson's
limit), so the follower's diameter is Euler's when that is <= d_t and Johnson's otherwise (both
loads increase with d and meet at d_t). No root finding is needed; the tests check the result
against a bracketed root (``scipy.optimize.brentq``) of :func:`fourbar.model.elastic.critical_load`.

A follower in tension (R_b <= 0) cannot buckle and needs no diameter for eq 21. The torque limit
(eq 18) does not depend on the diameters; it is reported in the check, not sized. The sized load
case is checked afterwards by :func:`fourbar.model.limits.check_limits` (utilisation = value /
limit; 1 at the active pose). The closed form's rounding leaves the active utilisation a few ulps
above 1 about as often as not (58 of 60 random load cases on the paper's example, at most 5 ulps),
so the diameter is then the next float up until the check holds (at most ``ROUNDING_STEPS``; a
note says so if that does not suffice, which would mean the closed form and the check disagree).
Units: any consistent set.
"""
from dataclasses import dataclass, field

import numpy as np

from .._generated import sizing as _gen

from .._jsonable import jsonable
from .._validate import positive
from ..model.limits import check_limits, utilisation_fixed
from ..model.mechanism import as_fourbar, design_vector
from ..model.records import load_case_record, mechanism_record, units_record
from ..model.poses import displacement_matrices, moved, validate_points
from ..model.statics import static_loads
from ..model.reach import pose_error

__all__ = ["ActiveLimit", "SectionSizing", "size_sections", "CONFIGURATIONS", "crank_deflection_diameter",
           "crank_bending_diameter", "follower_buckling_diameter", "follower_axial_diameter"]

#: Where the limits are evaluated: the synthesis's configurations (a0, D_j a1, b0, D_j b1, load
#: at the prescribed q_j) or those the mechanism reaches (:func:`fourbar.model.reach.pose_error`).
CONFIGURATIONS = ("synthesis", "reached")


@dataclass(frozen=True)
class ActiveLimit:
    """The limit that sets a diameter: its name (a key of :attr:`SectionSizing.required`) and the
    1-based pose where it is active."""
    limit: str
    pose: int


@dataclass(frozen=True, eq=False)
class SectionSizing:
    """Result of :func:`size_sections` (N poses).

    ``crank_diameter``, ``follower_diameter``: the smallest diameters meeting every limit at every
    evaluated pose; ``link_volume``: ``pi/4 (d_c^2 L_c + d_f^2 L_f)`` with the mechanism's crank and
    follower lengths; ``active``: dict ``"crank"``/``"follower"`` -> :class:`ActiveLimit` (None when
    no limit needs any diameter: the load case's diameter is kept); ``required``: dict limit name ->
    (N,) the diameter each limit alone needs at each pose (0 where it needs none, NaN where the pose
    is not evaluated); ``load_case``: the load case with the new diameters; ``check``: the
    :class:`~fourbar.model.limits.LimitCheck` of that load case; ``stress``: dict name -> (N,)
    utilisation of the stress limits (empty without ``allowable_stress``); ``configuration``;
    ``note``; the inputs ``mechanism`` (8,), ``points`` (N, 3, 2), ``allowable_stress``.
    """
    crank_diameter: float
    follower_diameter: float
    link_volume: float
    active: dict
    required: dict = field(repr=False)
    load_case: object = field(repr=False)
    check: object = field(repr=False)
    stress: dict = field(repr=False)
    configuration: str
    note: str = ""
    mechanism: np.ndarray = field(default=None, repr=False)
    points: np.ndarray = field(default=None, repr=False)
    allowable_stress: float = None

    def summary(self, unit=""):
        """A few lines: each diameter and the limit (and pose) that sets it, the link volume, then
        every limit of the sized load case at its worst pose as value / limit = utilisation."""
        sp = f" {unit}" if unit else ""

        def sets(link):
            a = self.active[link]
            return "no limit needs any: the load case's is kept" if a is None else f"set by {a.limit} at pose {a.pose}"
        lines = [f"section sizing at the {self.configuration} configurations: crank diameter {self.crank_diameter:.4g}{sp} "
                 f"({sets('crank')}), follower diameter {self.follower_diameter:.4g}{sp} ({sets('follower')}); "
                 f"link volume {self.link_volume:.4g}{sp and sp + '^3'}"]
        for lim in self.check.limits:
            w = lim.worst_pose
            if w is None:
                continue
            lines.append(f"  {lim.name}: {lim.value[w - 1]:.4g} / {lim.limit[w - 1]:.4g} = "
                         f"{utilisation_fixed(lim.utilisation[w - 1])} (pose {w}){'  EXCEEDED' if w in lim.exceeded_poses else ''}")
        for name, u in self.stress.items():
            if np.any(np.isfinite(u)):
                j = int(np.nanargmax(u))
                lines.append(f"  {name}: utilisation {u[j]:.3f} (pose {j + 1}; allowable {self.allowable_stress:.4g})")
        if self.note:
            lines.append(f"  note: {self.note}")
        return "\n".join(lines)

    def to_dict(self, units=None):
        """JSON-ready: the diameters (length unit), the link volume (length^3), the limit that sets
        each diameter and its pose, the diameter each limit needs per pose, the limit check of the
        sized load case (:meth:`LimitCheck.to_dict`), the stress utilisation and the inputs
        (mechanism ``{"a0": [x, y], ...}``, points, configuration, allowable stress, the load case
        with the new diameters); ``units``: labels (a length unit such as "in", or a dict)."""
        active = {k: None if v is None else {"limit": v.limit, "pose": v.pose} for k, v in self.active.items()}
        return jsonable({"units": units_record(units), "mechanism": mechanism_record(self.mechanism),
                         "points": self.points, "configuration": self.configuration,
                         "allowable_stress": self.allowable_stress, "crank_diameter": self.crank_diameter,
                         "follower_diameter": self.follower_diameter, "link_volume": self.link_volume,
                         "active": active, "required": self.required, "stress": self.stress,
                         "load_case": load_case_record(self.load_case), "check": self.check.to_dict(units),
                         "note": self.note})


# ---- the closed forms (derived in fourbar.symbolic.sizing, generated), vectorized; 0 where no load
def _where_loaded(load, fn, *args):
    load = np.abs(np.asarray(load, float))
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(load > 0, fn(np.where(load > 0, load, 1.0), *args), 0.0)


def crank_deflection_diameter(R_at, L, E, delta_max):
    """``(64 |R_at| L^3 / (3 pi E delta_max))^(1/4)``: eq 25 active (eq 22 with I = pi d^4/64)."""
    return _where_loaded(R_at, _gen.crank_deflection_diameter, L, E, delta_max)


def crank_bending_diameter(R_at, L, sigma_a):
    """``(32 |R_at| L / (pi sigma_a))^(1/3)``: root bending stress ``M c / I = sigma_a``."""
    return _where_loaded(R_at, _gen.crank_bending_diameter, L, sigma_a)


def follower_buckling_diameter(R_b, L, E, yield_strength=None):
    """Smallest d with ``R_b <= P_cr(d)``: Euler (eq 19) ``(64 R_b L^2 / (pi^3 E))^(1/4)``, or with
    a yield strength, Johnson's ``sqrt(4 R_b / (pi sigma_y) + 4 sigma_y L^2 / (pi^2 E))`` where
    Euler's diameter is above the transition ``d_t = 4 L / (pi sqrt(2 E / sigma_y))``. 0 in tension."""
    Rc = np.maximum(np.asarray(R_b, float), 0.0)
    d = _where_loaded(Rc, _gen.follower_euler_diameter, L, E)
    if yield_strength is not None:
        d_t = _gen.johnson_transition_diameter(L, E, yield_strength)
        d_j = _where_loaded(Rc, _gen.follower_johnson_diameter, L, E, yield_strength)
        d = np.where(d > d_t, d_j, d)
    return d


def follower_axial_diameter(R_b, sigma_a):
    """``sqrt(4 |R_b| / (pi sigma_a))``: axial stress ``|R_b| / A = sigma_a`` (tension or compression)."""
    return _where_loaded(R_b, _gen.follower_axial_diameter, sigma_a)


# ---- the study ---------------------------------------------------------------------------------
def _configurations(fb, pts, configuration):
    """(a1 (N, 2), b1 (N, 2), q (N, 2), evaluated (N,), note) at the chosen configurations."""
    if configuration == "synthesis":
        D = displacement_matrices(pts)
        return moved(D, fb.a1), moved(D, fb.b1), pts[:, 1], np.ones(len(pts), bool), ""
    pe = pose_error(fb, pts)
    asm = fb.assemble(pe.theta, branch=pe.branch, check=False)
    ok = np.asarray(pe.reachable, bool)
    return np.asarray(asm.a1), np.asarray(asm.b1), np.asarray(asm.points)[:, 1], ok, pe.note


#: Most steps of one ulp up from a closed-form diameter whose limit reads just above 1 by rounding.
ROUNDING_STEPS = 16


def _largest(required, names):
    """(diameter, ActiveLimit) of the largest entry over the limits ``names`` and the poses."""
    best = None
    for name in names:
        r = np.where(np.isfinite(required[name]), required[name], -np.inf)
        j = int(np.argmax(r))
        if r[j] > 0 and (best is None or r[j] > best[0]):
            best = (float(r[j]), ActiveLimit(name, j + 1))
    return best


def size_sections(mechanism, points, load_case, configuration="synthesis", allowable_stress=None):
    """The smallest solid round crank and follower diameters meeting the elastic limits (module notes).

    Parameters
    ----------
    mechanism : FourBar, dict a0..b1, (4, 2) pivots or 8-vector
    points : array_like, shape (N, 3, 2)
        Prescribed coupler points; the load acts at q.
    load_case : fourbar.LoadCase
        Force, ``delta_max``, moduli (its diameters are replaced), optional yield strength (Johnson).
    configuration : {"synthesis", "reached"}
        ``"synthesis"``: a0, D_j a1, b0, D_j b1 with the load at the prescribed q_j (what the
        synthesis constraints see, eq 3); ``"reached"``: the configurations the mechanism reaches
        closest to each pose on its own branch (:func:`fourbar.model.reach.pose_error`); a pose
        it cannot reach is not evaluated (named in ``note``).
    allowable_stress : float, optional
        When given, also the crank's root bending stress and the follower's axial stress must
        stay below it (the same allowable for both links).

    Returns
    -------
    SectionSizing

    Raises
    ------
    ValueError
        For bad arguments (naming them); :class:`~fourbar.model.statics.LockupError` when an
        evaluated pose is a lock-up (the loads are unbounded there, no section can carry them).
    """
    pts = validate_points(points, "points")
    fb = as_fourbar(mechanism, pts)
    if not hasattr(load_case, "crank") or not hasattr(load_case, "replace"):
        raise ValueError(f"load_case must be a fourbar.LoadCase, got {load_case!r}")
    if configuration not in CONFIGURATIONS:
        raise ValueError(f"configuration must be one of {CONFIGURATIONS}, got {configuration!r}")
    sa = None if allowable_stress is None else positive(allowable_stress, "allowable_stress", allow_array=False)
    a1, b1, q, use, note = _configurations(fb, pts, configuration)
    if not use.any():
        raise ValueError(f"points: the mechanism reaches none of the poses on its branch ({note})")
    lc = load_case
    s = static_loads(fb.a0, a1[use], fb.b0, b1[use], q[use], lc.force)
    Lc = np.linalg.norm(a1[use] - fb.a0, axis=-1)
    Lf = np.linalg.norm(b1[use] - fb.b0, axis=-1)
    n = len(pts)

    def per_pose(values):
        out = np.full(n, np.nan)
        out[use] = values
        return out

    Ec, Ef = lc.crank.E, lc.follower.E
    required = {"crank deflection": per_pose(crank_deflection_diameter(s.crank_transverse_load, Lc, Ec, lc.delta_max)),
                "follower buckling": per_pose(follower_buckling_diameter(s.follower_force, Lf, Ef, lc.yield_strength))}
    if sa is not None:
        required["crank bending stress"] = per_pose(crank_bending_diameter(s.crank_transverse_load, Lc, sa))
        required["follower axial stress"] = per_pose(follower_axial_diameter(s.follower_force, sa))
    crank = _largest(required, [k for k in required if k.startswith("crank")])
    follower = _largest(required, [k for k in required if k.startswith("follower")])
    dc = crank[0] if crank else lc.crank.diameter
    dfo = follower[0] if follower else lc.follower.diameter

    def evaluated(dc, dfo):
        """(load case, limit check, stress utilisations) with these diameters."""
        sized = lc.replace(crank_diameter=dc, follower_diameter=dfo)
        check = check_limits(fb.a0, a1, fb.b0, b1, q, sized, evaluate=use)
        stress = {}
        if sa is not None:
            Rat, Rb = check.crank_transverse_load, check.follower_force
            Lc_all = np.linalg.norm(a1 - fb.a0, axis=-1)
            with np.errstate(invalid="ignore"):
                stress["crank bending stress"] = np.abs(Rat) * Lc_all * (dc / 2) / sized.crank.second_moment / sa
                stress["follower axial stress"] = np.abs(Rb) / sized.follower.area / sa
        return sized, check, stress

    def over(check, stress, link):
        """Whether a limit the link's diameter sets reads above 1 at an evaluated pose."""
        u = [check.deflection.utilisation if link == "crank" else check.buckling.utilisation]
        u += [v for k, v in stress.items() if k.startswith(link)]
        return any(np.any(np.nan_to_num(np.where(use, x, 0.0)) > 1.0) for x in u)

    sized, check, stress = evaluated(dc, dfo)
    up = []
    for _ in range(ROUNDING_STEPS):   # the closed form's rounding leaves u = 1 + a few ulps: the next diameter up
        up = [link for link, got in (("crank", crank), ("follower", follower)) if got and over(check, stress, link)]
        if not up:
            break
        dc = np.nextafter(dc, np.inf) if "crank" in up else dc
        dfo = np.nextafter(dfo, np.inf) if "follower" in up else dfo
        sized, check, stress = evaluated(dc, dfo)
    else:
        up = [link for link, got in (("crank", crank), ("follower", follower)) if got and over(check, stress, link)]
    links = fb.link_lengths
    volume = np.pi / 4.0 * (dc**2 * links["crank"] + dfo**2 * links["follower"])
    notes = [note] if note else []
    if up:                           # not rounding: the closed form and the check disagree (a bug to report)
        notes.append(f"the {' and '.join(up)} diameter still exceeds its limit by more than rounding after "
                     f"{ROUNDING_STEPS} ulps up (closed form and limit check disagree)")
    for link, got in (("crank", crank), ("follower", follower)):
        if got is None:
            notes.append(f"no limit needs any {link} diameter at the evaluated poses; the load case's is kept")
    return SectionSizing(crank_diameter=float(dc), follower_diameter=float(dfo), link_volume=float(volume),
                         active={"crank": crank[1] if crank else None,
                                 "follower": follower[1] if follower else None},
                         required=required, load_case=sized, check=check, stress=stress,
                         configuration=configuration, note="; ".join(notes), mechanism=design_vector(fb), points=pts,
                         allowable_stress=sa)
