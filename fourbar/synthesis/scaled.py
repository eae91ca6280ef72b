"""One solve of the non-linear program of section 6 (:mod:`fourbar.synthesis.program`), in
nondimensional variables: objective 26 and the margins of constraints 18, 21, 25 with exact
derivatives (:mod:`fourbar.synthesis.kernels`), as callbacks for ``scipy.optimize.minimize`` and
as lock-step steps (:mod:`fourbar.synthesis.lockstep`: many solves of a sweep or of the seeded
starts, one vectorized evaluation for all); and the checked result of the solve (limits as
utilisation = value / limit, :func:`fourbar.model.limits.check_limits`).
"""
import copy
import warnings

import numpy as np

from .._text import format_poses
from ..model.limits import MARGIN_TOL, check_limits, utilisation_from_margins, utilisation_number
from ..model.poses import moved, pose_size
from .objective import CONSTRAINT_NAMES
from .result import SynthesisResult
import fourbar.synthesis.compensation_kernels as compensation_kernels
import fourbar.synthesis.kernels as kernels
import fourbar.synthesis.lockstep as lockstep
from .seeds import DEGENERATE_LINK      # the one threshold: a link under 1 % of the pose size is degenerate

#: A result is feasible when every constraint margin is >= -FEASIBILITY_TOL.
FEASIBILITY_TOL = MARGIN_TOL
#: Default pose tolerance: this fraction of the poses' size (:func:`fourbar.model.poses.pose_size`).
DEFAULT_POSE_TOLERANCE = 1e-3
_NO_GRADIENT = {"COBYLA", "COBYQA", "Nelder-Mead", "Powell"}
_LOCKED = -1e6        # stands in, inside the solver, for a margin made non-finite by a lock-up
#: The limit of fourbar.model.limits behind each margin column (CONSTRAINT_NAMES order).
_COLUMN_LIMIT = ("torque", "buckling", "deflection")


def _evaluate(X, D, q, load_case, parts=(0, 1, 2, 3), compensate=False):
    """(f, grad f, margins, Jacobian) of the unscaled program at X (..., 8), the listed parts
    (others None; the margins only with a load case); non-finite margins (lock-up) become a large
    negative number and their Jacobian rows zero, so SLSQP backs off. ``compensate``: the
    compensated objective (:mod:`fourbar.synthesis.compensation_kernels`) instead of eq 26."""
    if compensate:
        ck = compensation_kernels
        obj = (lambda: ck.compensated_objective(X, D, q, load_case),
               lambda: ck.compensated_objective_gradient(X, D, q, load_case))
    else:
        obj = (lambda: kernels.objective(X, D), lambda: kernels.objective_gradient(X, D))
    calls = (*obj,
             lambda: kernels.constraint_margins(X, D, q, load_case),
             lambda: kernels.constraint_jacobian(X, D, q, load_case))
    out = [None] * 4
    with np.errstate(all="ignore"):
        if compensate and 0 in parts and 1 in parts:     # one pass: the same residuals serve both
            out[0], out[1] = compensation_kernels.program_objective(X, D, q, load_case, True)
            parts = [k for k in parts if k > 1]
        for k in parts:
            if k < 2 or load_case is not None:
                v = calls[k]()
                out[k] = v if k == 0 else np.where(np.isfinite(v), v, _LOCKED if k == 2 else 0.0)
    return out


def _evaluate_rows(first):
    """The lock-step runner's batched call for programs sharing ``first``'s D, q and load case:
    `_evaluate` at the posted points, as per-row lists of the four parts: the values of every row;
    the derivatives of every row when some row asks for them (a solve asking for the values at a
    trial point then has the derivatives there too, should SLSQP accept the step: one round less,
    for little more work in a call made anyway), else None."""
    def rows(X, which, parts):
        vals = _evaluate(X, first.D, first.q, first.lc,
                         (0, 1, 2, 3) if lockstep.DERIVATIVES in parts else (0, 2), first.compensate)
        return [[None if v is None else v[k] for v in vals] for k in range(len(X))]
    return rows


def run_programs(progs):
    """The results of these programs (sharing D, q and the load case), in lock-step: generators of
    SLSQP steps (:func:`fourbar.synthesis.lockstep.run_steps`), or for other solvers threads
    (:func:`fourbar.synthesis.lockstep.run_lockstep`)."""
    if all(p.lockstep_ready() for p in progs):
        with warnings.catch_warnings(), np.errstate(all="ignore"):   # here: the steps interleave
            warnings.simplefilter("ignore", RuntimeWarning)
            return lockstep.run_steps(progs, _evaluate_rows(progs[0]))
    return lockstep.run_lockstep(progs)


def minimize(*args, **kwargs):
    """``scipy.optimize.minimize``, imported on first use (scipy.optimize takes ~0.3 s to import)."""
    from scipy.optimize import minimize as scipy_minimize
    return scipy_minimize(*args, **kwargs)


class _ScaledProgram:
    """One solve: scaled callbacks over the free coordinates, evaluated once per point z.

    ``evaluator`` (set by :func:`fourbar.synthesis.lockstep.run_lockstep`) replaces the direct
    evaluation by one shared with the other solves of a sweep.
    """

    def __init__(self, pts, D, lc, x0, free, bounds, method, jac, options):
        self.pts, self.D, self.q, self.lc = pts, D, pts[:, 1], lc
        self.x0, self.free = x0, free
        self.held = tuple(i for i in range(8) if i not in set(free.tolist()))
        self.method, self.jac, self.options = method, jac, options
        # Nondimensional design variables z = (x - c) / L, with c the centroid of the pose points and
        # L their RMS distance from it: the solver's path, its tolerances and its answer (mapped
        # back) do not depend on the length unit or on where the frame is.
        flat = pts.reshape(-1, 2)
        centre = flat.mean(axis=0)
        self.length = float(np.sqrt(np.mean(np.sum((flat - centre) ** 2, axis=1))))
        self.centre8 = np.tile(centre, 4)
        self.pose_size = pose_size(pts)
        self._centre_free = self.centre8[free]
        self.inv_scale = self.length ** -4
        self.bounds = None if bounds is None else [
            ((lo - self.centre8[i]) / self.length, (hi - self.centre8[i]) / self.length)
            for (lo, hi), i in zip(bounds, free)]
        self.evaluator = None
        self.displacements = ""
        self.pose_tolerance = None
        self.compensate = False
        self._key, self._vals = None, None

    def with_start(self, x0, held=None):
        """This program (same points, D, load case, bounds, method and options) from the start
        ``x0`` (8,), the ``held`` coordinates ({index: value}, default this program's) written in."""
        prog = copy.copy(self)
        prog.x0 = np.array(x0, dtype=float)
        for i in self.held if held is None else held:
            prog.x0[i] = (self.x0 if held is None else held)[i]
        prog.evaluator, prog._key, prog._vals = None, None, None
        return prog

    def to_z(self, x):
        """Nondimensional free variables of the design x (8,)."""
        return (np.asarray(x, float)[self.free] - self.centre8[self.free]) / self.length

    def full(self, z):
        x = self.x0.copy()
        x[self.free] = self._centre_free + self.length * np.asarray(z, float)
        return x

    def evaluate_many(self, X):
        """``_evaluate`` at stacked designs X (M, 8): the lock-step runner's batched call."""
        return _evaluate(X, self.D, self.q, self.lc, compensate=self.compensate)

    def _part(self, z, k):
        if self._key is None or not np.array_equal(z, self._key):
            self._key = np.array(z, dtype=float)
            self._vals = list(self.evaluator(self.full(z))) if self.evaluator else [None] * 4
        if self._vals[k] is None:
            self._vals[k] = _evaluate(self.full(z), self.D, self.q, self.lc, (k,), self.compensate)[k]
        return self._vals[k]

    def fun(self, z):
        return float(self._part(z, 0)) * self.inv_scale

    def grad(self, z):                      # d(f / L^4)/dz = L^-3 df/dx
        return self._part(z, 1)[self.free] * (self.inv_scale * self.length)

    def cons(self, z):
        return self._part(z, 2).reshape(-1)

    def cons_jac(self, z):                  # dc/dz = L dc/dx (the margins are dimensionless)
        return self._part(z, 3).reshape(-1, 8)[:, self.free] * self.length

    def lockstep_ready(self):
        """Whether :meth:`steps` can run this solve (SLSQP, exact derivatives, known options)."""
        return self.method == "SLSQP" and self.jac == "exact" and lockstep.driver_available(self.options)

    def _asked(self, z, part):
        """Lock-step step: the unscaled parts of ``part`` (values: f and margins; derivatives:
        gradient and Jacobian) at z, posted to the runner unless cached (`_evaluate_rows`)."""
        if not lockstep.same(z, self._key):
            self._key, self._vals = np.array(z, dtype=float), [None] * 4
        k = (0, 2) if part == lockstep.VALUES else (1, 3)
        if self._vals[k[0]] is None:
            got = yield self.full(z), part                       # the four parts, those not evaluated None
            self._vals = [old if new is None else new for old, new in zip(self._vals, got)]
        return self._vals[k[0]], self._vals[k[1]]

    def _values(self, z):                   # as fun and cons
        f, c = yield from self._asked(z, lockstep.VALUES)
        return float(f) * self.inv_scale, (c.reshape(-1) if self.lc is not None else np.empty(0))

    def _derivatives(self, z):              # as grad and cons_jac
        g, J = yield from self._asked(z, lockstep.DERIVATIVES)
        return g[self.free] * (self.inv_scale * self.length), \
            (J.reshape(-1, 8)[:, self.free] * self.length if self.lc is not None else np.empty((0, len(self.free))))

    def steps(self):
        """:meth:`solve` as a generator of lock-step steps (:func:`fourbar.synthesis.lockstep.run_steps`,
        which silences the warnings): scipy's SLSQP loop (:func:`fourbar.synthesis.lockstep.slsqp_steps`),
        the same steps as :meth:`solve`."""
        try:
            res = yield from lockstep.slsqp_steps(self._values, self._derivatives, self.to_z(self.x0), self.bounds,
                                                  self.options)
            return self.result(self.full(res.x), res)
        except Exception as exc:                                   # as solve(): never let an error escape
            return self.failed(f"scipy.optimize.minimize ({self.method}) raised {type(exc).__name__}: {exc}")

    def solve(self):
        exact = self.jac == "exact" and self.method not in _NO_GRADIENT
        kw = {"method": self.method, "bounds": self.bounds, "options": self.options}
        if exact:
            kw["jac"] = self.grad
        if self.lc is not None:
            con = {"type": "ineq", "fun": self.cons}
            if exact:
                con["jac"] = self.cons_jac
            kw["constraints"] = [con]
        try:
            with warnings.catch_warnings(), np.errstate(all="ignore"):
                warnings.simplefilter("ignore", RuntimeWarning)
                res = minimize(self.fun, self.to_z(self.x0), **kw)
            return self.result(self.full(res.x), res)
        except Exception as exc:                                   # never let scipy's error escape
            return self.failed(f"scipy.optimize.minimize ({self.method}) raised {type(exc).__name__}: {exc}")

    def failed(self, error):
        """The result of a solve that raised ``error`` (text): x0, unsolved."""
        return self.result(self.x0.copy(), None, error)

    def limit_check(self, x):
        """:func:`fourbar.model.limits.check_limits` at the synthesis configurations
        ``a0, D_j a1, b0, D_j b1, q_j`` of design x; None without a load case, at a non-finite x
        or where the statics are undefined (a zero-length link)."""
        if self.lc is None or not np.all(np.isfinite(x)):
            return None
        try:
            return check_limits(x[0:2], moved(self.D, x[2:4]), x[4:6], moved(self.D, x[6:8]), self.q, self.lc)
        except ValueError:
            return None

    def _violations(self, x, m):
        """Messages: lock-up poses, then each violated limit with its poses and its utilisation
        (value / limit, from check_limits; from the margins where the statics are undefined)."""
        if self.lc is None:
            return []
        check = self.limit_check(x)
        locked = np.isinf(m).any(axis=1) | (check.locked if check is not None else False)
        msg = []
        if locked.any():
            msg.append(f"lock-up configuration (a1, b1, b0 collinear) at pose(s) {(np.flatnonzero(locked) + 1).tolist()}: "
                       "the statics are singular there")
        with np.errstate(all="ignore"):
            u = utilisation_from_margins(m)
        for k, name in enumerate(CONSTRAINT_NAMES):
            if check is not None:
                lim = getattr(check, _COLUMN_LIMIT[k])
                u[:, k] = np.where(lim.evaluated, lim.utilisation, u[:, k])
            bad = np.flatnonzero((m[:, k] < -FEASIBILITY_TOL) & ~locked)
            if bad.size:
                worst = bad[np.argmax(u[bad, k])]
                msg.append(f"{name} exceeded at {format_poses(bad)}: utilisation "
                           f"{utilisation_number(u[worst, k])} (pose {worst + 1})")
        return msg

    def _degenerate(self, x):
        """A message if a link is shorter than DEGENERATE_LINK x the pose size (no four-bar), else None."""
        piv = x.reshape(4, 2)       # a0, a1, b0, b1
        links = {"crank a0-a1": (0, 1), "coupler a1-b1": (1, 3), "follower b0-b1": (2, 3), "ground a0-b0": (0, 2)}
        lengths = {name: np.linalg.norm(piv[j] - piv[i]) for name, (i, j) in links.items()}
        short = [f"{name} ({v:.3g})" for name, v in lengths.items() if v < DEGENERATE_LINK * self.length]
        return None if not short else ("degenerate design: " + ", ".join(short) + f" shorter than {DEGENERATE_LINK:g}"
                                       " x the pose size; start elsewhere (x0) or bound the pivots apart")

    def _cached_at(self, res):
        """(objective, margins) at the solver's answer from the last evaluation, when that was there
        and every margin was finite (the same numbers as evaluating again), else None."""
        if res is None or not lockstep.same(np.asarray(res.x, float), self._key) or self._vals[0] is None:
            return None
        if self.lc is None:
            return self._vals[0], np.empty((self.pts.shape[0], 0))
        m = self._vals[2]
        return None if m is None or np.any(m == _LOCKED) else (self._vals[0], m)

    def result(self, x, res, error=None):
        n = self.pts.shape[0]
        cached = self._cached_at(res)
        with np.errstate(all="ignore"):
            fun = float(_evaluate(x, self.D, self.q, self.lc, (0,), self.compensate)[0] if cached is None
                        else cached[0])
            m = np.empty((n, 0)) if self.lc is None else \
                kernels.constraint_margins(x, self.D, self.q, self.lc) if cached is None else cached[1].copy()
        m = np.where(np.isnan(m) | np.isposinf(m), -np.inf, m)
        msg = [error if res is None else str(res.message)]
        msg += self._violations(x, m)
        if np.all(np.isfinite(x)):   # a collapsed link is no four-bar, whatever the objective says
            msg += [t for t in (self._degenerate(x),) if t]
        feasible = len(msg) == 1 and np.isfinite(fun) and np.all(np.isfinite(x))
        ok = bool(res is not None and res.success and feasible)
        if res is not None and res.success and not feasible:
            msg[0] += " (scipy), but the design is infeasible"
        mult = getattr(res, "multipliers", None) if self.lc is not None else None
        if mult is not None:
            mult = np.asarray(mult, float)
            mult = mult.reshape(n, 3).copy() if mult.size == 3 * n else None
        count = lambda key: int(getattr(res, key, -1)) if res is not None else 0  # noqa: E731
        return SynthesisResult(x=x, fun=fun, success=ok, message="; ".join(msg), margins=m, nit=count("nit"),
                               nfev=count("nfev"), njev=count("njev"), multipliers=mult,
                               status=int(getattr(res, "status", 0) or 0) if res is not None else -1,
                               objective_scale=self.length ** 4, points=self.pts,
                               pose_tolerance=(self.pose_tolerance if self.pose_tolerance is not None
                                               else DEFAULT_POSE_TOLERANCE * self.pose_size),
                               displacements=self.displacements, D=self.D, load_case=self.lc,
                               compensated=self.compensate, constraints_hold=ok)
