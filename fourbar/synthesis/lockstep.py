"""Lock-step solves: many independent SQP solves, one vectorized evaluation for all.

Every solve is a generator (its ``steps()``) that yields ``(x, part)`` whenever it needs the
program at a design point x (8,): ``part`` is :data:`VALUES` (objective 26 and the margins of eqs
18, 21, 25, and those of the selection conditions in the integrated synthesis) or
:data:`DERIVATIVES` (their gradient and Jacobian). Once every running solve has posted its point,
all the points are evaluated in one call of the generated code (:func:`run_steps`, with a batched
evaluation the caller gives: :func:`fourbar.synthesis.scaled.run_programs`,
:func:`fourbar.studies.integrated_lockstep.run_starts`) and every solve continues with its share.
No threads: :func:`slsqp_steps` is scipy's SLSQP loop (``scipy.optimize._slsqp_py._minimize_slsqp``
of scipy 1.16-1.17, around its C core ``scipy.optimize._slsqplib.slsqp``, which takes one step per
call) written as such a generator, so each solve takes the very same steps as
``scipy.optimize.minimize(method="SLSQP")`` (the evaluation of a stack is elementwise; the tests
compare lock-step and sequential answers with array_equal, ``benchmarks/bench_sweep.py`` too).

Other solvers (trust-constr, ...) and another scipy version (:data:`SCIPY_VERSIONS`) use
:func:`run_lockstep`: each solve in its own thread, posting its points to the same meeting point
(the integrated synthesis then runs its starts one after another).
"""
import threading

import numpy as np

#: scipy's C SLSQP (scipy >= 1.16: reverse communication), imported on first use (`_core`).
_slsqp_core = None

__all__ = ["run_steps", "slsqp_steps", "driver_available", "run_lockstep", "same", "VALUES", "DERIVATIVES", "BOTH",
           "PAUSE", "CHUNK"]

#: What a solve asks for at a point: objective and constraint values, or their derivatives (or,
#: BOTH, all four). PAUSE (no point): the solve waits (for a race's verdict, :func:`slsqp_steps`);
#: the runner resumes it every round (:func:`run_steps`).
VALUES, DERIVATIVES, BOTH, PAUSE = 0, 1, None, 2
#: The SLSQP options :func:`slsqp_steps` knows (others: scipy's own loop, in threads); ``eps``, the
#: finite-difference step, is not used with exact derivatives.
SLSQP_OPTIONS = frozenset({"maxiter", "ftol", "eps"})
#: Most solves run in lock-step threads at once (:func:`run_lockstep`).
CHUNK = 256
_EXIT = {-1: "Gradient evaluation required (g & a)", 0: "Optimization terminated successfully",
         1: "Function evaluation required (f & c)", 2: "More equality constraints than independent variables",
         3: "More than 3*n iterations in LSQ subproblem", 4: "Inequality constraints incompatible",
         5: "Singular matrix E in LSQ subproblem", 6: "Singular matrix C in LSQ subproblem",
         7: "Rank-deficient equality constraint subproblem HFTI", 8: "Positive directional derivative for linesearch",
         9: "Iteration limit reached"}


#: The scipy versions whose SLSQP loop :func:`slsqp_steps` is (tests/test_lockstep.py checks it
#: against ``scipy.optimize.minimize``); with another scipy the solves run as before the driver:
#: scipy's own loop, in threads or one after another.
SCIPY_VERSIONS = ("1.17",)


def _core():
    """scipy's C SLSQP step, or None with a scipy of another version (module notes)."""
    global _slsqp_core
    if _slsqp_core is None:
        import scipy
        if ".".join(scipy.__version__.split(".")[:2]) not in SCIPY_VERSIONS:
            return None             # pragma: no cover
        try:                        # imported here: scipy.optimize takes ~0.3 s to import
            from scipy.optimize._slsqplib import slsqp as _slsqp_core
        except ImportError:         # pragma: no cover
            return None
    return _slsqp_core


def driver_available(options):
    """Whether :func:`slsqp_steps` stands in for ``minimize(method="SLSQP", options=options)``."""
    return set(options or {}) <= SLSQP_OPTIONS and _core() is not None


def same(a, b):
    """``np.array_equal(a, b)`` for two float vectors of one shape, or False if ``b`` is None
    (scipy's cache test: -0.0 == 0.0, nan != nan: the fresh Python floats compare by value),
    several times faster."""
    return b is not None and a.tolist() == b.tolist()


def slsqp_steps(values, derivatives, z0, bounds=None, options=None, callback=None, race=None):
    """``scipy.optimize.minimize(fun, z0, jac=..., method="SLSQP", bounds=bounds, constraints=[one
    "ineq" block with its jac], options=options, callback=callback)`` as a generator: the objective
    and the constraints at z come from ``f, c = yield from values(z)``, their gradient and Jacobian
    from ``g, J = yield from derivatives(z)`` (each caches its last point, as scipy's
    ScalarFunction and the callers' functions do). ``callback(z)`` at each new iterate may raise
    StopIteration (status 99, as minimize). Returns scipy's OptimizeResult, field for field (a solve
    the race stopped: ``x``, ``nit``, ``status``, ``message``, ``success`` only).

    ``race`` (optional, a race among solves whose verdict comes later: the integrated synthesis's,
    :mod:`fourbar.studies.integrated_race`): ``race.dropped()`` is None, or ``(z, nit)``: the
    runner's verdict is to stop the solve at that earlier iterate, so it returns as if ``callback``
    had raised StopIteration there (x = z, nit, status 99); ``race.open()``: the solve has passed that
    iterate and the verdict is still to come, so before it ends it yields ``(None, PAUSE)`` and
    waits for it; ``race.waiting()``: meanwhile it is held back (yields PAUSE) between steps."""
    from scipy.optimize import OptimizeResult
    core = _core()
    opts = {"maxiter": 100, "ftol": 1.0e-6, **(options or {})}
    x = np.asarray(z0, dtype=float).reshape(-1).copy()
    n = x.size
    if bounds is None or len(bounds) == 0:
        xl, xu = np.full(n, np.nan), np.full(n, np.nan)
        x = np.clip(x, -np.inf, np.inf)
    else:
        b = np.array([(-np.inf if lo is None else float(lo), np.inf if hi is None else float(hi))
                      for lo, hi in bounds], float)
        if b.shape != (n, 2) or np.any(b[:, 1] < b[:, 0]):
            raise ValueError("bounds: one (low, high) pair per variable, low <= high")
        x = np.clip(x, b[:, 0], b[:, 1])
        xl, xu = (np.where(np.isfinite(b[:, k]), b[:, k], np.nan) for k in (0, 1))
    f, c = yield from values(x)
    g, J = yield from derivatives(x)
    m = int(np.size(c))
    acc = float(opts["ftol"])
    state = {"acc": acc, "alpha": 0.0, "f0": 0.0, "gs": 0.0, "h1": 0.0, "h2": 0.0, "h3": 0.0, "h4": 0.0,
             "t": 0.0, "t0": 0.0, "tol": 10.0 * acc, "exact": 0, "inconsistent": 0, "reset": 0, "iter": 0,
             "itermax": int(opts["maxiter"]), "line": 0, "m": m, "meq": 0, "mode": 0, "n": n}
    indices = np.zeros(max(m + 2 * n + 2, 1), dtype=np.int32)
    size = n * (n + 1) // 2 + 3 * m * n + 9 * m + 8 * n * n + 35 * n + 28      # scipy's, with no equalities
    buffer = np.zeros(max(size + (2 * n * (n + 1) if m == 0 else 0), 1))
    mult = np.zeros(max(1, m + 2 * n + 2))
    C = np.zeros((max(1, m), n), order="F")
    d = np.zeros(max(1, m))
    if m:
        C[:m] = J
        d[:m] = c
    sf_x, fresh_f, fresh_g, nfev, ngev = x.copy(), True, True, 1, 1    # scipy's ScalarFunction counts
    it_prev, stopped = 0, False
    while True:
        core(state, f, g, C, d, x, mult, xl, xu, buffer, indices)
        mode = state["mode"]
        if abs(mode) == 1 and not same(x, sf_x):
            sf_x, fresh_f, fresh_g = x.copy(), False, False
        if mode == 1:
            f, c = yield from values(x)
            nfev, fresh_f = nfev + (not fresh_f), True
            if m:
                d[:m] = c
        elif mode == -1:
            g, J = yield from derivatives(x)
            ngev, fresh_g = ngev + (not fresh_g), True
            if m:
                C[:m] = J
        while race is not None and race.waiting():
            yield None, PAUSE                  # held back by the race until its verdict (or until it may go on)
        if race is not None and race.dropped() is not None:
            break
        if state["iter"] > it_prev and callback is not None:
            try:
                callback(np.copy(x))
            except StopIteration:
                stopped = True
                break
        if abs(mode) != 1:
            break
        it_prev = state["iter"]
    while race is not None and race.open():
        yield None, PAUSE                  # the end of the solve before the race's verdict: wait for it
    if race is not None and race.dropped() is not None:
        x, nit = race.dropped()
        res = OptimizeResult(x=np.array(x), nit=nit, status=99, success=False, multipliers=mult[:m],
                             message="`callback` raised `StopIteration`.")
        return res
    res = OptimizeResult(x=x, fun=f, jac=g, nit=state["iter"], nfev=nfev, njev=ngev, status=mode,
                         message=_EXIT[mode], success=mode == 0, multipliers=mult[:m])
    if stopped:
        res.success, res.status, res.message = False, 99, "`callback` raised `StopIteration`."
    return res


def run_steps(solves, evaluate_rows, decide=None):
    """Run the solves' ``steps()`` generators in lock-step (module notes); returns what each
    returns, in order (``solve.failed(text)`` for one that raised). ``evaluate_rows(X, which,
    parts)``: the rows of values at the stacked points X (M, 8) posted by the solves
    ``solves[which[k]]`` for ``parts[k]`` (:data:`VALUES` or :data:`DERIVATIVES`).

    A race among the solves (:func:`slsqp_steps`'s ``race``): while some solve has its ``race_open``
    attribute set (it has passed the race's point, its verdict is to come), ``decide()`` is called
    once per round to give the verdicts it can (clearing ``race_open``); a solve that posted
    :data:`PAUSE` is resumed every round and posts it again while it must still wait."""
    gens = [s.steps() for s in solves]
    results, pending, paused = [None] * len(solves), {}, []

    def advance(i, row=None, exc=None):
        try:
            asked = gens[i].throw(exc) if exc is not None else gens[i].send(row)
        except StopIteration as stop:
            results[i] = stop.value
        except Exception as err:                   # steps() guard scipy's errors; this is a last guard
            results[i] = solves[i].failed(f"{type(err).__name__}: {err}")
        else:
            if asked[1] == PAUSE:
                paused.append(i)
            else:
                pending[i] = asked

    for i in range(len(gens)):
        advance(i)
    while pending or paused:
        if decide is not None and any(getattr(s, "race_open", False) for s in solves):
            decide()
        if paused:                                     # each goes on, or posts PAUSE again if it must wait
            waiting, paused[:] = list(paused), []
            for i in waiting:
                advance(i)
            if not pending:
                if paused and decide is not None:
                    decide()
                    waiting, paused[:] = list(paused), []
                    for i in waiting:
                        advance(i)
                    if paused and not pending:
                        raise RuntimeError("lock-step: every solve waits for a verdict that cannot come")
                continue
        which = list(pending)
        asked = [pending.pop(i) for i in which]
        try:
            rows = evaluate_rows(np.stack([a[0] for a in asked]), which, [a[1] for a in asked])
        except Exception as exc:                   # hand it to every waiting solve
            for i in which:
                advance(i, exc=exc)
            continue
        for i, row in zip(which, rows):
            advance(i, row)
    return results


class _LockStep:
    """The meeting point of a chunk of threaded solves: collects their points, evaluates them together."""

    def __init__(self, n_solves, evaluate_rows, offset=0):
        self.active, self.pending, self.out = n_solves, {}, {}
        self.cond = threading.Condition()
        self.evaluate_rows, self.offset = evaluate_rows, offset

    def request(self, i, x):
        """Solve i's values at its point x (8,), once every running solve has posted its point."""
        with self.cond:
            self.pending[i] = x
            self._flush()
            while i not in self.out:
                self.cond.wait()
            val = self.out.pop(i)
        if isinstance(val, Exception):
            raise val
        return val

    def done(self):
        with self.cond:
            self.active -= 1
            self._flush()

    def _flush(self):
        if not self.pending or len(self.pending) < self.active:
            return
        idx = list(self.pending)
        try:
            rows = self.evaluate_rows(np.stack([self.pending[i] for i in idx]), [self.offset + i for i in idx])
            self.out.update(zip(idx, rows))
        except Exception as exc:                 # hand it to every waiting solve, never deadlock
            self.out.update({i: exc for i in idx})
        self.pending.clear()
        self.cond.notify_all()


def _rows_of(evaluate_many):
    """``evaluate_many(X)`` -> a list of arrays over the rows, as per-row value lists."""
    def rows(X, which):
        vals = evaluate_many(X)
        return [[None if v is None else v[k] for v in vals] for k in range(len(X))]
    return rows


def run_lockstep(solves, evaluate_rows=None):
    """Run ``solves`` in lock-step threads (any scipy solver); returns their results in order. Each
    solve needs ``solve()``, ``failed(text)`` and an ``evaluator`` slot. The batched evaluation is
    ``evaluate_rows(X, which)``: the values at the stacked points X (M, 8) posted by the solves
    ``solves[which[k]]``, as a list of M per-row values (each solve's ``evaluator(x)`` returns its
    row). By default (programs of :mod:`fourbar.synthesis.program` sharing D, q and the load case)
    the first solve's ``evaluate_many(X)`` (a list of arrays over the rows) serves every chunk."""
    results = [None] * len(solves)
    for start in range(0, len(solves), CHUNK):
        chunk = solves[start:start + CHUNK]
        step = _LockStep(len(chunk), evaluate_rows or _rows_of(chunk[0].evaluate_many), start)

        def work(k):
            s = chunk[k]
            try:
                s.evaluator = lambda x: step.request(k, x)
                results[start + k] = s.solve()
            except Exception as exc:                          # solve() wraps scipy; this is a last guard
                results[start + k] = s.failed(f"{type(exc).__name__}: {exc}")
            finally:
                s.evaluator = None
                step.done()
        threads = [threading.Thread(target=work, args=(k,), daemon=True) for k in range(len(chunk))]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
    return results
