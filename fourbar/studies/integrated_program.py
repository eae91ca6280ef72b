"""The per-start program of the integrated synthesis (:mod:`fourbar.studies.integrated`).

One start is SLSQP on objective 26 (scaled by ``length^4``, like :func:`fourbar.synthesis.synthesize`)
subject to constraints 18, 21, 25 at every pose (:func:`fourbar.synthesis.kernels.constraint_margins`)
and the selection conditions of section 7 as smooth margins, all with exact derivatives from the
generated code (:mod:`fourbar._generated.kinematic_constraints`, derived in
:mod:`fourbar.symbolic.kinematics`):

- Grashof (crank-rocker, double-crank): the six margins (per perimeter) of the requested type,
  each ``>= margin``; none for a rocking input (drive "rocker");
- transmission angle, for a crank over its whole turn: in cos mu with the crank collinear with the
  ground, ``d = |g - r|`` and ``g + r``; for a rocking input over the motion used: at every
  pose's configuration (:func:`fourbar._generated.kinematic_constraints.pose_transmission_margins`,
  and re-checked between the poses afterwards); with the limits moved ``MU_MARGIN`` deg inward
  (so the reported range lies inside [mu_min, mu_max]); unlike an angle (arccos, clipped) it
  keeps its gradient where a dead centre cannot close, so more starts reach feasibility (when
  this was chosen, on the paper's example: 32 of 64, against 29 with the clipped angle);
- branch: ``s * sine >= margin`` at every pose, s the branch of the start's first pose;
- links (with ``min_link``): ``(L_k - min_link) / perimeter >= 0`` for the four links;
- order (once a direction s is chosen): ``s * sine > 0`` of every step and
  ``2 pi - s * (sum of the step angles) > 0``.

The integrated synthesis poses the problem in the poses' own frame and unit
(:class:`fourbar.synthesis.seeds.CanonicalFrame`, :func:`fourbar.studies.integrated.integrated_synthesis`:
origin at the centroid of the pose points, axes along their principal axes, lengths in their RMS
size), so that the search and its answer do not depend on the length unit, the placement or the
orientation of the user's frame; there the design coordinates themselves are the variables (a
task without a frame, ``centre`` None). A task with a frame (the last run on the user's own poses)
has nondimensional variables ``z = R^T (x - c) / L`` per pivot, with c the centroid of the pose
points, R their principal axes and L their RMS size (:func:`fourbar.synthesis.seeds.pose_frame`;
R is the identity when the user gives bounds, which are in the user's axes).

Without an executor the starts run in lock-step (:func:`fourbar.studies.integrated_lockstep.run_starts`):
one vectorized evaluation of the program (`program_values`, elementwise over a stack; a single
design is a stack of one) per SLSQP step for all the running starts, the same answers as one start
after another (tests/test_integrated_lockstep.py). A stuck start stops early
(:mod:`fourbar.studies.integrated_stops`): after three iterations in a row whose line search ran
out of trials, or when its violation has stalled at >= 1 for 100 iterations; and the first solves
race (:mod:`fourbar.studies.integrated_race`): at their 30th iteration the worse half of those
still running stop. On the paper's example (in the poses' own frame, the design coordinates as the
variables) the stall rules cut the lock-step rounds from 608 to 311 and the SLSQP iterations from
2,743 to 2,325, the race then to 195 and 1,751, with the same best design
(benchmarks/bench_integrated.py; every problem of benchmarks/problems, each drive type, 64 starts).

Every start first runs its first solve (its task with ``second_solve`` False, all the starts
together); then the second solves worth running
(:func:`fourbar.studies.integrated_phases.second_solves`: those whose first answer is below the
best feasible design that passes the independent check) run as tasks of their own, together; with
an executor, each phase is one ``map``. In lock-step the second solves not barred so far start at
once, beside the first solves still running
(:class:`fourbar.studies.integrated_phases.SecondSolveBar`), and count where ``second_solves``
keeps them: the same answer, without waiting for the slowest first solve.
"""
from dataclasses import dataclass, replace

import numpy as np

from .._generated import kinematic_constraints as _gk
from ..model.limits import MARGIN_TOL
from ..model.poses import d_entries
from ..synthesis import kernels, lockstep
import fourbar.synthesis.compensation_kernels as compensation_kernels
from ..synthesis.lockstep import BOTH, DERIVATIVES, VALUES
from .integrated_phases import SecondSolveBar, polish_task, second_solves  # noqa: F401  (names of this module too)
from .integrated_stops import (LINE_SEARCH_FAILURES, LINE_SEARCH_TRIALS, STALL_ITERATIONS,  # noqa: F401
                               STALL_VIOLATION, _now, _quiet, _Stall)

#: A start is feasible when every margin is >= -FEASIBILITY_TOL.
FEASIBILITY_TOL = MARGIN_TOL
#: The transmission-angle constraints hold this far (deg) inside [mu_min, mu_max].
MU_MARGIN = 1e-6
#: Grashof type -> generated (margins, Jacobian in the link lengths) of its six inequalities.
GRASHOF_MARGINS = {"crank-rocker": (_gk.crank_rocker_margins, _gk.crank_rocker_length_jacobian),
                   "double-crank": (_gk.double_crank_margins, _gk.double_crank_length_jacobian)}
_LOCKED = -1e6
@dataclass(frozen=True, eq=False)
class Task:
    """Everything one start needs (picklable, for an executor). ``mu``: (mu_min, mu_max) in deg;
    ``length``: the poses' size (scales objective 26); ``signs``: (branch, order or None) to hold
    fixed, or None to take the branch from ``x0``'s first pose and choose the order direction."""
    points: np.ndarray
    D: np.ndarray
    load_case: object
    x0: np.ndarray
    bounds: tuple
    grashof: str
    mu: tuple
    margin: float
    length: float
    order: bool
    options: dict
    signs: tuple = None
    centre: np.ndarray = None
    rotation: np.ndarray = None
    compensate: bool = False                 # the deflection-compensated objective (compensation_kernels)
    line_search_stop: bool = True            # `_Stall`'s line-search rule (off for the polish run)
    second_solve: bool = True                # False: a needed second solve is left to `second_solves`
    min_link: float = 0.0                    # the shortest link allowed (task units; 0: none)
    race: int = 0                            # the first solve's race iteration (integrated_race; 0: none)
    race_probe: bool = False                 # run one at a time: stop at the race's iteration

    def to_z(self, x):
        """Nondimensional variables of the design x (module notes); without a frame (``centre``
        None) the design itself (a copy)."""
        if self.centre is None:
            return np.array(x, float)
        return self.rotation.T @ (np.asarray(x, float) - self.centre) / self.length

    def to_x(self, z):
        if self.centre is None:
            return np.array(z, float)
        return self.centre + self.length * (self.rotation @ np.asarray(z, float))


@dataclass(frozen=True, eq=False)
class Run:
    """Outcome of one start: design ``x``, objective 26, whether every margin holds, and the
    branch and order signs it was solved with (``order`` None: not constrained); ``needs_second``:
    its task left the second solve (with the order margins, in the direction ``order``) undone,
    and ``x`` (not feasible) is the first solve's answer; ``race``: (violation, objective) at the
    race's iteration (:mod:`fourbar.studies.integrated_race`; None: ended before it), and
    ``raced_out``: stopped there by the race."""
    x: np.ndarray
    objective: float
    feasible: bool
    branch: float
    order: float
    needs_second: bool = False
    race: tuple = None
    raced_out: bool = False


@dataclass(frozen=True, eq=False)
class SelectionMargins:
    """The selection margins of one design, with their Jacobians (m, 8): ``grashof`` (6; None for
    a rocking input), ``transmission`` (2: mu >= mu_min, mu <= mu_max over a crank's turn; 2 N for
    a rocking input, at each pose), ``branch`` (N), ``links`` (4, with a shortest link: None
    without), and with an order sign ``order_step`` (N - 1) and ``order_total`` (1); ``order_*``
    None without. Stacked in that order (the order margins last)."""
    grashof: tuple
    transmission: tuple
    branch: tuple
    order_step: tuple = None
    order_total: tuple = None
    links: tuple = None

    FIELDS = ("grashof", "transmission", "branch", "links", "order_step", "order_total")

    def parts(self):
        return [p for p in (getattr(self, f) for f in self.FIELDS) if p is not None]

    def stacked(self):
        """(margins (..., m), Jacobian (..., m, 8)) of all parts, in the order of the fields (None
        where left out, see `selection_margins`)."""
        parts = self.parts()
        return tuple(None if parts[0][k] is None else np.concatenate([p[k] for p in parts], axis)
                     for k, axis in ((0, -1), (1, -2)))


def _collinear_passed(x, D, direction):
    """(near, far), shape (..., 2): whether the input's motion from pose 1 through the poses in order
    (each step turned in ``direction``, +1 counter-clockwise; None: not known, taken as not passed)
    passes the crank angle pointing from a0 towards b0 (near, ``d = |g - r|``) or away from it
    (far). ``x`` (..., 8) and ``direction`` (scalar or (...)) broadcast."""
    x = np.asarray(x, float)
    if direction is None:
        return np.zeros(x.shape[:-1] + (2,), bool)
    s = np.asarray(direction, float)[..., None]
    a0x, a0y, a1x, a1y = (x[..., i, None] for i in range(4))      # (..., 1) against the N poses
    wx = D[:, 0, 0] * a1x + D[:, 0, 1] * a1y + D[:, 0, 2] - a0x     # D_j a1 - a0
    wy = D[:, 1, 0] * a1x + D[:, 1, 1] * a1y + D[:, 1, 2] - a0y
    th = np.arctan2(wy, wx)
    swept = np.mod(s * np.diff(th, axis=-1), 2 * np.pi).sum(axis=-1)
    phi = np.arctan2(x[..., 5] - x[..., 1], x[..., 4] - x[..., 0])
    return np.stack([np.mod(s[..., 0] * (ang - th[..., 0]), 2 * np.pi) <= swept for ang in (phi, phi + np.pi)], -1)


def selection_margins(x, task, s_branch, s_order, part=None):
    """The selection margins (module notes) at the design ``x`` (8,) or a stack (M, 8) with branch
    sign ``s_branch`` and order sign ``s_order`` (None: no order margins; scalars, or (M,) for a
    stack: every value is elementwise, so a row of a stack is the margins of that row alone).
    ``part``: :data:`~fourbar.synthesis.lockstep.VALUES` or ``DERIVATIVES`` leaves the Jacobians,
    or the margins, None (default: both)."""
    X = np.asarray(x, float)
    if X.ndim == 1:       # one design as a stack of one: the same array code (a 0-d design would take
        one = selection_margins(X[None], task, s_branch, s_order, part)  # numpy's scalar power, not sqrt)
        return SelectionMargins(**{f: None if p is None else tuple(None if a is None else a[0] for a in p)
                                   for f, p in ((f, getattr(one, f)) for f in SelectionMargins.FIELDS)})
    val, der = part != DERIVATIVES, part != VALUES

    def pair(value, jacobian):
        return (value() if val else None, jacobian() if der else None)
    xs, xp = tuple(X[..., i] for i in range(8)), tuple(X[..., i, None] for i in range(8))  # (..., 1): the poses
    lead, sb, ds = X.shape[:-1], np.asarray(s_branch, float)[..., None], d_entries(task.D)
    lims = np.radians(task.mu[0] + MU_MARGIN), np.radians(task.mu[1] - MU_MARGIN)
    out = dict(branch=pair(lambda: sb * _gk.branch_sine(*xp, *ds) - task.margin,
                           lambda: sb[..., None] * _gk.branch_sine_gradient(*xp, *ds)))
    L, dL = _gk.link_lengths(*xs), _gk.link_lengths_jacobian(*xs) if der else None   # margins in the lengths:
    L = tuple(L[..., k] for k in range(4))                                             # the chain rule
    if task.min_link > 0:                                  # a shortest buildable link
        out["links"] = pair(lambda: _gk.link_margins(*L, task.min_link),
                            lambda: _gk.link_margins_length_jacobian(*L, task.min_link) @ dL)
    if task.grashof in GRASHOF_MARGINS:
        value, jac = GRASHOF_MARGINS[task.grashof]
        out["grashof"] = pair(lambda: value(*L) - task.margin, lambda: jac(*L) @ dL)
        out["transmission"] = pair(lambda: _gk.transmission_margins(*L, *lims),
                                   lambda: _gk.transmission_length_jacobian(*L, *lims) @ dL)
    else:                                  # a rocking input: the transmission angle over the motion used
        out["grashof"] = None
        # between two poses mu is monotonic except where the crank is collinear with the ground
        # (d = |g - r|: mu smallest, d = g + r: largest); where the motion passes such an angle
        # the extreme is the whole-turn margin there, else that row is inactive (+1, no gradient)
        passed = _collinear_passed(X, task.D, s_order)
        out["transmission"] = pair(
            lambda: np.concatenate([_gk.pose_transmission_margins(*xp, *ds, *lims).reshape(lead + (-1,)),
                                    np.where(passed, _gk.transmission_margins(*L, *lims), 1.0)], -1),
            lambda: np.concatenate([_gk.pose_transmission_jacobian(*xp, *ds, *lims).reshape(lead + (-1, 8)),
                                    np.where(passed[..., None], _gk.transmission_length_jacobian(*L, *lims) @ dL,
                                             0.0)], -2))
    if s_order is not None:
        so = np.asarray(s_order, float)[..., None]
        steps = d_entries(task.D[:-1]) + d_entries(task.D[1:])
        st = _gk.order_step(*xp, *steps) if val else None
        st_jac = _gk.order_step_jacobian(*xp, *steps) if der else None
        out["order_step"] = pair(lambda: so * st[..., 0], lambda: so[..., None] * st_jac[..., 0, :])
        out["order_total"] = pair(lambda: 2 * np.pi - so * st[..., 1].sum(axis=-1)[..., None],
                                  lambda: -so[..., None] * st_jac[..., 1, :].sum(axis=-2)[..., None, :])
    return SelectionMargins(**out)


def program_values(x, task, s_branch, s_order, part=None):
    """(objective 26 / length^4, its gradient, margins, Jacobian) in the design coordinates at
    ``x`` (8,) or a stack (M, 8) (signs as in `selection_margins`), non-finite values replaced;
    elementwise over the stack. ``part`` :data:`~fourbar.synthesis.lockstep.VALUES`: only (objective,
    margins); ``DERIVATIVES``: only (gradient, Jacobian). `Start` maps the derivatives to its variables z."""
    scale = task.length ** 4
    val, der = part != DERIVATIVES, part != VALUES
    with np.errstate(all="ignore"):
        c, J = selection_margins(x, task, s_branch, s_order, part).stacked()
        if task.load_case is not None:
            lead = np.shape(x)[:-1]
            q = task.points[:, 1]
            if val:
                m = kernels.constraint_margins(x, task.D, q, task.load_case).reshape(lead + (-1,))
                c = np.concatenate([np.where(np.isfinite(m), m, _LOCKED), c], -1)
            if der:
                mj = kernels.constraint_jacobian(x, task.D, q, task.load_case).reshape(lead + (-1, 8))
                J = np.concatenate([mj, J], -2)
        if val and der and task.compensate:         # one pass: the same residuals serve both
            f, gf = compensation_kernels.program_objective(x, task.D, task.points[:, 1], task.load_case, True)
        else:
            f = _objective(x, task, 0) if val else None
            gf = _objective(x, task, 1) if der else None
        if val:
            f = f / scale
            f, c = np.where(np.isfinite(f), f, 1e30), np.where(np.isfinite(c), c, _LOCKED)
        if der:
            gf, J = _finite(gf) / scale, _finite(J)
    return (f, c) if part == VALUES else (gf, J) if part == DERIVATIVES else (f, gf, c, J)


def _objective(x, task, derivative):
    """Objective 26 (``derivative`` 0) or its gradient (1) at x; the compensated objective and its
    gradient (:mod:`fourbar.synthesis.compensation_kernels`) for a task with ``compensate``."""
    if task.compensate:
        ck, q = compensation_kernels, task.points[:, 1]
        return (ck.compensated_objective_gradient if derivative else ck.compensated_objective)(x, task.D, q,
                                                                                              task.load_case)
    return (kernels.objective_gradient if derivative else kernels.objective)(x, task.D)


def _finite(a):
    """``np.nan_to_num(a)`` (nan -> 0, +-inf -> +-max), without its work when every entry is finite."""
    return a if np.isfinite(a).all() else np.nan_to_num(a)


class Start:
    """One start (module notes). With ``task.order``, the first solve leaves the order out; if its
    answer meets the order margins in neither turning direction, a second solve from it adds them
    in the direction closer to feasible (a crank may turn either way): in this start, or, when
    its task has ``second_solve`` False, as a task of its own (`second_solves`). `steps` is the start as a
    generator: with ``lockstep`` (set by `run_starts`) its SLSQP runs are
    :func:`fourbar.synthesis.lockstep.slsqp_steps` and it yields each point at which it needs the
    program to the lock-step runner (:func:`fourbar.synthesis.lockstep.run_steps`), which evaluates
    the points of all the starts at once; else it calls ``scipy.optimize.minimize`` and evaluates
    directly (`solve`)."""

    def __init__(self, task):
        if task.centre is None:              # no frame given: the variables are x (length 1)
            task = replace(task, length=1.0)
        self.task = task
        self.q, self.x0 = task.points[:, 1], np.asarray(task.x0, float)
        if task.signs is None:
            first = _gk.branch_sine(*self.x0, *d_entries(task.D[0]))
            self.s_branch, self.s_order = (-1.0 if first < 0 else 1.0), None
        else:
            self.s_branch, self.s_order = task.signs
        self.x, self.ok, self.nit, self.n_solves, self.n_trials = self.x0, False, 0, 0, 0
        self.lockstep, self.on_done, self._vkey, self._dkey, self._accepted = False, None, None, None, None
        self.pending = False                     # a second solve needed and left undone (`Run.needs_second`)
        self.board, self.first, self._final = None, None, None   # lock-step's `SecondSolveBar`; `final`
        self.race_state, self.raced_out, self.may_pause, self.race_open = None, False, False, False  # integrated_race
        self.race_entry, self.race_wait = None, False      # the first solve's race_state (kept: ranked); held back
        self._dxdz = None if task.centre is None else task.length * task.rotation       # x = c + L R z

    def margins(self, x, s_order=False, part=None):
        """`selection_margins` at ``x`` with this start's signs (or the order sign ``s_order``);
        ``part`` as there (VALUES: the margins without their Jacobians)."""
        return selection_margins(x, self.task, self.s_branch, self.s_order if s_order is False else s_order, part)

    def _asked(self, z, part):
        """Caches (objective, margins) (``part`` VALUES) or (gradient, Jacobian) (DERIVATIVES) in the
        variables z (module notes), scaled, non-finite values replaced (`program_values`).
        Derivatives at a point without values there come with the values (so the values cache always
        holds the last point evaluated, which `_Stall` reads). A generator: in lock-step it yields
        ``(x, part)`` to the runner."""
        zl = z.tolist()                      # the keys: lists of floats (`lockstep.same`'s comparison)
        if zl == (self._vkey if part == VALUES else self._dkey):
            return
        if part == DERIVATIVES and zl != self._vkey:
            part = BOTH
        elif part == VALUES:
            self.n_trials += 1
        t = self.task                        # (in lock-step the runner stacks z at once: no copy needed)
        x = z if self.lockstep and t.centre is None else t.to_x(z)
        row = (yield x, part) if self.lockstep else program_values(x, t, self.s_branch, self.s_order, part)
        if len(row) == 4:                    # the runner may give all four (`_evaluate_rows`)
            part = BOTH
        if part != DERIVATIVES:
            self._vkey, self._vval = zl, (float(row[0]), row[-2 if part == BOTH else 1])
        if part != VALUES:
            g, J = row if part == DERIVATIVES else row[1::2]
            self._dkey, self._dval = zl, (g, J) if self._dxdz is None else (g @ self._dxdz, J @ self._dxdz)

    def _values(self, z):
        yield from self._asked(z, VALUES)
        return self._vval

    def _derivatives(self, z):
        self._accepted = np.array(z)   # SLSQP asks for derivatives at x0 and at each accepted step only
        yield from self._asked(z, DERIVATIVES)
        return self._dval

    def _eval(self, z):
        """(objective, gradient, margins, Jacobian) in the variables z, evaluated directly."""
        (f, c), (g, J) = _now(self._values(z)), _now(self._derivatives(z))
        return f, g, c, J

    def _slsqp(self, x0):
        """SLSQP from the design x0 (a generator, see `_asked`); returns (design x, feasible)."""
        self._vkey = self._dkey = self._accepted = None      # the constraint set may have changed
        t = self.task
        z0 = t.to_z(x0)
        if t.bounds is not None:
            z0 = np.clip(z0, [b[0] for b in t.bounds], [b[1] for b in t.bounds])
        stall = None
        try:
            if self.lockstep:               # warnings and errstate: set by run_starts around all the starts
                stall = _Stall(self)
                res = yield from lockstep.slsqp_steps(self._values, self._derivatives, z0, t.bounds, t.options,
                                                      stall, stall if stall.race else None)
            else:
                con = {"type": "ineq", "fun": lambda z: _now(self._values(z))[1],
                       "jac": lambda z: _now(self._derivatives(z))[1]}
                with _quiet():
                    from scipy.optimize import minimize
                    res = minimize(lambda z: _now(self._values(z))[0], z0, jac=lambda z: _now(self._derivatives(z))[0],
                                   method="SLSQP", bounds=t.bounds, constraints=[con], options=t.options,
                                   callback=_Stall(self))
        except (ValueError, ArithmeticError, np.linalg.LinAlgError):  # a failed start is not feasible,
            held = None if stall is None else (yield from stall.after_error())  # unless the race stopped it
            if held is None:                                                     # before (`_Stall.after_error`)
                return x0, False
            res = {"status": 99, "nit": held[1], "x": held[0]}
        # stopped by `_Stall` (status 99): scipy returns the first trial point of the next step,
        # untried; the last point SLSQP accepted is the start's answer
        z = self._accepted if res["status"] == 99 and self._accepted is not None else res["x"]
        self.nit, self.n_solves = self.nit + int(res.get("nit", 0)), self.n_solves + 1
        ok = bool(np.all(np.isfinite(z)) and np.all((yield from self._values(z))[1] >= -FEASIBILITY_TOL))
        return t.to_x(z), ok

    def _needs_second(self):
        """After the first solve: choose the order direction (with ``task.order``) and say whether the
        answer violates the order margins, so that a second solve is needed (a generator)."""
        if not (self.ok and self.task.order and self.s_order is None):
            return False
        m = selection_margins(np.stack([self.x, self.x]), self.task, np.full(2, self.s_branch), np.array([1.0, -1.0]),
                              VALUES)                      # both directions in one stack (row by row: as alone)
        both = np.concatenate([m.order_step[0], m.order_total[0]], -1).min(-1)
        worst = {1.0: both[0], -1.0: both[1]}
        self.s_order = max(worst, key=worst.get)
        self._vkey = self._dkey = None     # with the order sign, a rocking input's margins grow too
        return bool(np.min((yield from self._values(self.task.to_z(self.x)))[1]) < -FEASIBILITY_TOL)

    def steps(self):
        """The start's solves (the first; the second, with the order margins, if needed) as a
        generator (class notes); returns its `Run`, calling ``on_done()`` (if set) at the end."""
        self.x, self.ok = yield from self._slsqp(self.x0)
        self.may_pause = False
        if (yield from self._needs_second()):
            if self.task.second_solve:               # (the race's state is the first solve's: its answer goes)
                self.race_state, self.raced_out = None, False
                self.x, self.ok = yield from self._slsqp(self.x)
            else:
                self.ok, self.pending = False, True
                self.first = self.run()
                if self.board is not None and not self.board.skips(self.task, self.first):
                    # in lock-step, beside the other starts' first solves: `second_solves` decides later
                    # whether it counts (the same solve as its own task would run)
                    self.race_state, self.raced_out = None, False
                    self.x, self.ok = yield from self._slsqp(self.x)
                    self.pending = False
                    self.board.speculative[self.board.index[id(self)]] = self.run()
        elif self.board is not None:
            self.board.offer(self.task, self.final())
        if self.on_done is not None:
            self.on_done()
        return self.final()

    def final(self):
        """The start's `Run`, made once after its steps (the first answer where the second solve
        was left to `second_solves`), else `run`."""
        if self._final is None:
            self._final = self.first if self.first is not None else self.run()
        return self._final

    def failed(self, text):                  # a start whose steps raised is not feasible
        self.ok, self.may_pause, self.race_open = False, False, False

    def run(self):
        """The start's `Run` (after its solves); objective 26 inf where it cannot be evaluated (a
        stopped start's design may lock up under the load: no NaN, no warning)."""
        with np.errstate(all="ignore"):
            f = float(_objective(self.x, self.task, 0))
        return Run(self.x, f if np.isfinite(f) else float("inf"), self.ok, self.s_branch, self.s_order, self.pending,
                   self.race_state, self.raced_out)

    def solve(self):
        """The start's `Run`, its solves one after another, evaluated directly (as in lock-step,
        without the warnings of designs where the program is undefined: those are handled)."""
        with _quiet():
            return _now(self.steps())


def run_start(task):
    """Module-level (picklable) worker: one `Task` -> its `Run`."""
    return Start(task).solve()
