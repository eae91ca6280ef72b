"""The one limit check: crank torque (eq 18), crank deflection (eqs 22, 25) and follower buckling
(eqs 19, 21, or Johnson's load) at given configurations, as value / limit / utilisation.

**Utilisation is value / limit**, and 1 is the limit: 0.8 means 80 % of the limit is used, 1.25
means 25 % over. Every report, study, widget and message reads limits through this module, so a
user sees one number for one pose.

=============  ==========================================  ===============================
limit          value at pose j                             limit
=============  ==========================================  ===============================
``torque``     ``|T_j|``, eq 17 (signed statics)           ``tau_max``
``deflection`` ``delta_j = |R_at,j| L_c,j^3 / (3 E_c I_c)``  ``delta_max``
               (eqs 22, 24)
``buckling``   ``max(R_b,j, 0)``, follower compression     ``P_cr(L_f,j)``: Euler (eq 19), or
               (eq 20; a follower in tension cannot        Johnson's load where the load case
               buckle)                                     gives a yield strength and the
                                                           follower is short
=============  ==========================================  ===============================

``L_c,j = |a1_j - a0|`` and ``L_f,j = |b1_j - b0|`` are the lengths at the configuration given:
constant for a rigid mechanism, varying with j at the synthesis configurations ``D_j a1, D_j b1``
when the displacement matrices are affine (rounded data).

The solver keeps smooth margins internally (:mod:`fourbar.synthesis.kernels`):
``1 - u^2`` for torque and deflection, ``1 - u`` for buckling, feasible where >= 0;
:func:`utilisation_from_margins` converts them, so that what a user reads is always ``u``.

A limit is **exceeded** where ``u > 1 + UTILISATION_TOL`` (:func:`exceeds`): the syntheses accept
margins down to -1e-8 (their ``FEASIBILITY_TOL``), so a limit that is active at their answer ends
within about 5e-9 of ``u = 1``, on either side; such a design meets its limits here too.
"""
from dataclasses import dataclass

import numpy as np

from .elastic import LoadCase, cantilever_deflection, critical_load
from .._jsonable import jsonable
from .records import load_case_record, units_record
from .statics import lockup_mask, static_loads

__all__ = ["LIMIT_NAMES", "Limit", "LimitCheck", "check_limits", "limits_where_reached", "utilisation_from_margins",
           "exceeds", "utilisation_fixed", "utilisation_number", "UTILISATION_TOL", "MARGIN_TOL"]

#: The three limits, in the order of the synthesis constraints (eqs 18, 21, 25 are torque,
#: buckling, deflection there; here the order is the reading order below).
LIMIT_NAMES = ("torque", "deflection", "buckling")
#: For each limit: symbol of the value, symbol of the limit, kind of unit.
LIMIT_SYMBOLS = {"torque": ("|T|", "tau_max", "torque"), "deflection": ("delta", "delta_max", "length"),
                 "buckling": ("R_b", "P_cr", "force")}
_MARGIN_COLUMN = {"torque": 0, "buckling": 1, "deflection": 2}     # columns of the solver's margins
#: The syntheses accept a margin down to -MARGIN_TOL (their ``FEASIBILITY_TOL``, taken from here).
MARGIN_TOL = 1e-8
#: A utilisation above 1 + UTILISATION_TOL exceeds its limit (module notes: the margin tolerance
#: allows u up to sqrt(1 + MARGIN_TOL) for torque and deflection, 1 + MARGIN_TOL for buckling).
UTILISATION_TOL = MARGIN_TOL


def exceeds(u):
    """Where the utilisation ``u`` (array) exceeds its limit: ``u > 1 + UTILISATION_TOL`` (False at NaN)."""
    with np.errstate(invalid="ignore"):
        return np.asarray(u, float) > 1.0 + UTILISATION_TOL


@dataclass(frozen=True, eq=False)
class Limit:
    """One limit at N poses: ``value`` (N,), ``limit`` (N,), ``utilisation`` (N,) = value / limit
    (NaN only where ``evaluated`` is False: lock-up or a pose not reached, see the check's note)."""
    name: str
    value: np.ndarray
    limit: np.ndarray
    utilisation: np.ndarray
    evaluated: np.ndarray

    @property
    def worst_pose(self):
        """1-based pose of the largest utilisation (None if no pose was evaluated)."""
        u = np.where(self.evaluated, self.utilisation, -np.inf)
        return int(np.argmax(u)) + 1 if self.evaluated.any() else None

    @property
    def max_utilisation(self):
        """Largest utilisation over the evaluated poses (NaN if none)."""
        return float(np.max(self.utilisation[self.evaluated])) if self.evaluated.any() else float("nan")

    @property
    def exceeded_poses(self):
        """1-based poses where the utilisation exceeds the limit (:func:`exceeds`)."""
        return (np.flatnonzero(self.evaluated & exceeds(self.utilisation)) + 1).tolist()

    def describe(self, unit="", fmt=".4g"):
        """One line: ``torque: |T| 1963 in-lbf / tau_max 2200 in-lbf = 0.892 (pose 5)``."""
        sym, lim, _ = LIMIT_SYMBOLS[self.name]
        w = self.worst_pose
        if w is None:
            return f"{self.name}: not evaluated"
        sp = f" {unit}" if unit else ""
        return (f"{self.name}: {sym} {self.value[w - 1]:{fmt}}{sp} / {lim} {self.limit[w - 1]:{fmt}}{sp} "
                f"= {self.utilisation[w - 1]:.3f} (pose {w})")


@dataclass(frozen=True, eq=False)
class LimitCheck:
    """:func:`check_limits`'s result: ``torque``, ``deflection``, ``buckling`` (each a
    :class:`Limit`), the signed loads (``torque_signed``, ``follower_force`` + compression,
    ``crank_transverse_load``; NaN where not evaluated), ``locked`` (N,) lock-up poses, ``note``;
    the inputs: ``load_case`` and ``configurations`` (dict a0, b0 (2,), a1, b1, q (N, 2))."""
    torque: Limit
    deflection: Limit
    buckling: Limit
    torque_signed: np.ndarray
    follower_force: np.ndarray
    crank_transverse_load: np.ndarray
    locked: np.ndarray
    note: str = ""
    load_case: object = None
    configurations: dict = None

    @property
    def limits(self):
        """The three :class:`Limit` objects in :data:`LIMIT_NAMES` order."""
        return tuple(getattr(self, n) for n in LIMIT_NAMES)

    @property
    def ok(self):
        """No limit exceeded (:func:`exceeds`: utilisation above 1 + UTILISATION_TOL) at an evaluated
        pose, and no pose locks up."""
        return not self.locked.any() and not any(lim.exceeded_poses for lim in self.limits)

    @property
    def violated(self):
        """Names of the limits exceeded at some pose."""
        return tuple(lim.name for lim in self.limits if lim.exceeded_poses)

    def to_dict(self, units=None):
        """JSON-ready: per limit its value, limit and utilisation (N,) (value / limit; ``None``
        where not evaluated), worst pose (1-based) and exceeded poses; the signed loads; the
        inputs (load case, configurations) and ``units`` (a length unit such as "in", or a dict
        of labels; each limit names its kind of unit)."""
        lims = {lim.name: {"value": lim.value, "limit": lim.limit, "utilisation": lim.utilisation,
                           "evaluated": lim.evaluated, "max_utilisation": lim.max_utilisation,
                           "worst_pose": lim.worst_pose, "exceeded_poses": lim.exceeded_poses,
                           "unit": LIMIT_SYMBOLS[lim.name][2]} for lim in self.limits}
        return jsonable({"units": units_record(units), "limits": lims, "torque_signed": self.torque_signed,
                         "follower_force": self.follower_force, "crank_transverse_load": self.crank_transverse_load,
                         "locked": self.locked, "ok": self.ok, "violated": self.violated, "note": self.note,
                         "load_case": load_case_record(self.load_case), "configurations": self.configurations})


def _utilisation_text(u, kind):
    """``u`` in format ``kind`` ("g" or "f") with 3 digits, more where an excess of the limit
    (:func:`exceeds`) would read 1."""
    for digits in range(3, 12):
        text = f"{u:.{digits}{kind}}"
        if not exceeds(u) or float(text) > 1.0:
            return text
    return text


def utilisation_number(u):
    """A utilisation to 3 significant digits, more where an excess of the limit (:func:`exceeds`)
    would read 1."""
    return _utilisation_text(u, "g")


def utilisation_fixed(u):
    """A utilisation to 3 decimals (1.000 at an active limit), more where an excess of the limit
    (:func:`exceeds`) would read 1.000."""
    return _utilisation_text(u, "f")


def limits_where_reached(pose_error, load_case):
    """:func:`check_limits` at the configurations a mechanism reaches: ``pose_error`` (a
    :class:`fourbar.model.reach.PoseError`) gives its crank angles and branch; the load acts at
    the reached q; a pose it cannot reach is not evaluated. Where the poses are missed these
    differ from the synthesis configurations ``D_j a1, D_j b1`` at which the syntheses hold the
    limits (eqs 18, 21, 25), and so may the utilisations."""
    from .mechanism import as_fourbar
    fb = as_fourbar(pose_error.mechanism, pose_error.prescribed)
    asm = fb.assemble(pose_error.theta, branch=pose_error.branch, check=False)
    # the load at the q the mechanism's own coupler reaches (``pose_error.points``: for a
    # compensated design the unloaded coupler's points, not the first prescribed pose's)
    return check_limits(fb.a0, asm.a1, fb.b0, asm.b1, np.asarray(pose_error.points)[:, 1], load_case,
                        evaluate=np.asarray(pose_error.reachable, bool))


def check_limits(a0, a1, b0, b1, q, load_case, evaluate=None):
    """Torque, deflection and buckling utilisation at N configurations (a :class:`LimitCheck`).

    Parameters
    ----------
    a0, b0 : array_like (2,)
        Fixed pivots.
    a1, b1, q : array_like (N, 2)
        Moving pivots and the load point in each configuration (the reached configurations, or
        the synthesis configurations ``D_j a1, D_j b1, q_j``).
    load_case : fourbar.LoadCase
        Force at q, limits, sections.
    evaluate : array_like of bool (N,), optional
        Poses to evaluate (e.g. those the mechanism reaches); default all. A pose at a lock-up is
        not evaluated either: it is flagged in ``locked`` and named in ``note``.
    """
    if not isinstance(load_case, LoadCase):
        raise ValueError(f"load_case must be a fourbar.LoadCase, got {type(load_case).__name__}")
    a0, b0 = np.asarray(a0, float), np.asarray(b0, float)
    a1, b1, q = (np.asarray(v, float).reshape(-1, 2) for v in (a1, b1, q))
    n = len(a1)
    use = np.ones(n, bool) if evaluate is None else np.asarray(evaluate, bool).reshape(n).copy()
    with np.errstate(invalid="ignore"):
        use &= np.all(np.isfinite(a1) & np.isfinite(b1) & np.isfinite(q), axis=-1)
    locked = np.zeros(n, bool)
    locked[use] = lockup_mask(a0, a1[use], b0, b1[use])
    use &= ~locked
    T, Rb, Rat = (np.full(n, np.nan) for _ in range(3))
    Lc, Lf = np.linalg.norm(a1 - a0, axis=-1), np.linalg.norm(b1 - b0, axis=-1)
    lc = load_case
    delta, pcr = np.full(n, np.nan), np.full(n, np.nan)
    if use.any():
        s = static_loads(a0, a1[use], b0, b1[use], q[use], lc.force)
        T[use], Rb[use], Rat[use] = s.torque, s.follower_force, s.crank_transverse_load
        c, f = lc.crank, lc.follower
        delta[use] = np.abs(cantilever_deflection(Rat[use], Lc[use], c.E, c.second_moment))
        pcr[use] = critical_load(f.E, f.second_moment, f.area, Lf[use], lc.yield_strength)
    values = {"torque": np.abs(T), "deflection": delta, "buckling": np.where(use, np.maximum(Rb, 0.0), np.nan)}
    limits = {"torque": np.full(n, float(lc.tau_max)), "deflection": np.full(n, float(lc.delta_max)),
              "buckling": pcr}
    out = {}
    for name in LIMIT_NAMES:
        with np.errstate(invalid="ignore", divide="ignore"):
            u = np.where(use, values[name] / limits[name], np.nan)
        out[name] = Limit(name, values[name], limits[name], u, use.copy())
    notes = []
    if locked.any():
        notes.append(f"lock-up (a1, b1, b0 collinear) at pose(s) {(np.flatnonzero(locked) + 1).tolist()}: "
                     "the statics are singular there, no loads")
    skipped = ~use & ~locked
    if skipped.any():
        notes.append(f"pose(s) {(np.flatnonzero(skipped) + 1).tolist()} not evaluated (not reached)")
    return LimitCheck(**out, torque_signed=T, follower_force=Rb, crank_transverse_load=Rat, locked=locked,
                      note="; ".join(notes), load_case=lc,
                      configurations={"a0": a0, "b0": b0, "a1": a1, "b1": b1, "q": q})


def utilisation_from_margins(margins):
    """Utilisation (..., N, 3) in the solver's column order (torque, buckling, deflection) from the
    solver's margins of :func:`fourbar.synthesis.objective.constraint_margins`: ``sqrt(1 - m)`` for
    torque and deflection (``m = 1 - u^2``), ``max(1 - m, 0)`` for buckling (``m = 1 - u``; a
    follower in tension has ``m > 1`` and uses none of its buckling load)."""
    m = np.asarray(margins, float)
    u = np.empty_like(m)
    for name, col in _MARGIN_COLUMN.items():
        if name == "buckling":
            u[..., col] = np.maximum(1.0 - m[..., col], 0.0)
        else:
            u[..., col] = np.sqrt(np.maximum(1.0 - m[..., col], 0.0))
    return u
