"""The paper's sweep (section 8, Fig. 5): hold one design coordinate at each of M values and
synthesize, giving the pivot loci.

The M solves are independent: by default they run in lock-step (:mod:`fourbar.synthesis.lockstep`,
one vectorized evaluation of the program for all of them), or on an executor (one
:class:`SweepTask` per solve, picklable), or one after another (``continuation``: each from the
previous success).
"""
from dataclasses import dataclass, field

import numpy as np

from .._jsonable import jsonable
from .._validate import array
from ..model.records import array_from, units_record
from .program import (COORDINATES, SynthesisResult, _coordinate_index, _held_coordinates, _prepare, _start_vector,
                      run_programs, synthesize)

__all__ = ["SweepResult", "SweepTask", "sweep"]


@dataclass(frozen=True, eq=False)
class SweepResult:
    """Outcome of :func:`sweep`: one :class:`SynthesisResult` per swept value.

    ``x`` (M, 8), ``fun`` (M,) and ``success`` (M,) stack the results' fields.
    """
    coordinate: str
    values: np.ndarray
    results: tuple
    x: np.ndarray
    fun: np.ndarray
    success: np.ndarray

    def loci(self):
        """Pivot loci of the successful solves (the paper's Fig. 5): dict of (M_ok, 2) arrays."""
        xs = self.x[self.success]
        return {name: xs[:, 2 * k:2 * k + 2] for k, name in enumerate(("a0", "a1", "b0", "b1"))}

    def best(self):
        """The successful result with the smallest objective 26, ranked as the syntheses rank
        (:func:`fourbar.synthesis.seeds.rank_key`: exact solutions tie, the smaller pose error,
        then the smaller perimeter; ValueError if none succeeded)."""
        from .seeds import EXACT_OBJECTIVE, pose_frame, rank_key
        ok = np.flatnonzero(self.success)
        if not ok.size:
            raise ValueError(f"no solve of the sweep over {self.coordinate} succeeded")
        size = pose_frame(self.results[ok[0]].points)[3]
        return self.results[min(ok, key=lambda k: rank_key(self.fun[k], self.x[k], size,
                                                          self.results[k].worst_pose_error
                                                          if self.fun[k] <= EXACT_OBJECTIVE * size ** 4 else None))]

    def to_dict(self, units=None):
        """JSON-ready: the swept coordinate and values, the loci of the successful solves (each
        pivot (M_ok, 2), the input of :func:`fourbar.select`), and every result
        (:meth:`SynthesisResult.to_dict`, with its points and load case); ``units``: labels."""
        return jsonable({"units": units_record(units), "coordinate": self.coordinate, "values": self.values,
                         "x": self.x, "fun": self.fun, "success": self.success, "loci": self.loci(),
                         "results": [r.to_dict(units) for r in self.results]})

    @classmethod
    def from_dict(cls, d):
        """The :class:`SweepResult` of :meth:`to_dict`."""
        results = tuple(SynthesisResult.from_dict(r) for r in d["results"])
        return cls(coordinate=d["coordinate"], values=array_from(d["values"]), results=results,
                   x=np.array([r.x for r in results]).reshape(-1, 8), fun=np.array([r.fun for r in results]),
                   success=np.array([r.success for r in results], dtype=bool))


@dataclass(frozen=True, eq=False)
class SweepTask:
    """One solve of a sweep: :func:`~fourbar.synthesis.program.synthesize`'s arguments, with the
    swept coordinate among the ``held`` ones ({coordinate index: value}, written into a copy of
    the start ``x0``)."""
    points: np.ndarray
    load_case: object
    x0: np.ndarray
    held: dict
    settings: dict = field(default_factory=dict)     # bounds, method, jac, options, displacements

    def program(self):
        """The validated, scaled program of this solve."""
        return _prepare(self.points, self.load_case, x0=self.x0, fixed=self.held, **self.settings)


def run_task(task):
    """Module-level (picklable) worker for executors: one solve."""
    return task.program().solve()


_SWEEP_KEYWORDS = {"coordinate", "continuation", "executor", "vectorized"}
#: synthesize's keywords of its seeded multistart (without x0), which a sweep (from x0) has not.
_MULTISTART_KEYWORDS = ("n_starts", "seed")


def _synthesize_keywords():
    import inspect
    return set(inspect.signature(synthesize).parameters)


_SYNTHESIZE_KEYWORDS = _synthesize_keywords()


def sweep(points, load_case, values, x0, coordinate="a0x", continuation=False, executor=None,
          vectorized=True, **synth_kwargs):
    """The paper's sweep (section 8, Fig. 5): hold one coordinate at each value and synthesize.

    Parameters
    ----------
    points, load_case
        As for :func:`synthesize`.
    values : array_like, shape (M,)
        Values of the held coordinate (the paper: a0x = -2.00, -1.95, ..., 2.00).
    x0 : mechanism
        Initial guess of every solve, any form :func:`synthesize` accepts, with the held
        coordinate set to each value.
    coordinate : str or int
        The held coordinate, one of :data:`COORDINATES` (or its index).
    continuation : bool
        Start each solve from the previous successful solution (sequentially, in the order of
        ``values``) instead of ``x0``; the first solve, and any before a success, start from x0.
    executor : concurrent.futures.Executor-like, optional
        Anything with ``.map`` or ``.submit`` (a ProcessPoolExecutor, a Dask client's executor),
        used to run the independent solves in parallel; not with ``continuation``.
    vectorized : bool
        Without executor and continuation, with ``jac="exact"``: run the solves in lock-step
        (:func:`fourbar.synthesis.scaled.run_programs`) so that each evaluation of eq 26 and the
        margins is one vectorized call for all of them (same answers as one by one, several times
        faster). False: one solve after another.
    **synth_kwargs
        Passed to :func:`synthesize` (bounds, fixed, method, jac, options, displacements).

    Returns
    -------
    SweepResult
    """
    idx = _coordinate_index(coordinate, "coordinate")
    vals = array(values, "values")
    if vals.ndim != 1 or vals.size == 0:
        raise ValueError(f"values must be a non-empty 1-D array, got shape {vals.shape}")
    x0 = _start_vector(x0)
    allowed = _SYNTHESIZE_KEYWORDS - {"points", "load_case", "x0"} - set(_MULTISTART_KEYWORDS)
    multistart = sorted(set(synth_kwargs) & set(_MULTISTART_KEYWORDS))
    if multistart:
        raise ValueError(f"sweep does not take {multistart}: every value is solved from x0 (with continuation, "
                         "from the previous value's answer), one start each; for seeded starts call "
                         "fourbar.synthesize with the coordinate held (fixed=...) for each value")
    unknown = sorted(set(synth_kwargs) - allowed)
    if unknown:
        import difflib
        near = {u: difflib.get_close_matches(u, sorted(allowed | _SWEEP_KEYWORDS), n=1) for u in unknown}
        hint = "; ".join(f"{u!r}: did you mean {m[0]!r}?" for u, m in near.items() if m)
        raise ValueError(f"sweep got unknown keyword(s) {unknown}{' (' + hint + ')' if hint else ''}; valid: "
                         f"{sorted(_SWEEP_KEYWORDS)} and synthesize's {sorted(allowed)}")
    held = _held_coordinates(synth_kwargs.pop("fixed", None))
    if idx in held:
        raise ValueError(f"fixed: the swept coordinate {COORDINATES[idx]} cannot also be fixed")
    if continuation and executor is not None:
        raise ValueError("executor: a continuation sweep is sequential, so it cannot use an executor")
    if executor is not None and not (hasattr(executor, "map") or hasattr(executor, "submit")):
        raise ValueError(f"executor must have a .map or .submit method, got {type(executor).__name__}")

    def task(v, start):         # the program writes the held values into its copy of the start
        return SweepTask(points, load_case, start, {**held, idx: float(v)}, synth_kwargs)

    first = task(vals[0], x0).program()              # validates every argument once, up front

    def program(v, start):      # the same program as task(v, start).program(), without re-validating
        return first.with_start(start, {**held, idx: float(v)})
    if continuation:
        results, start = [], x0
        for v in vals:
            results.append(program(v, start).solve())
            start = results[-1].x if results[-1].success else start
    elif executor is not None:
        tasks = [task(v, x0) for v in vals]
        out = list(executor.map(run_task, tasks)) if hasattr(executor, "map") else \
            [executor.submit(run_task, t) for t in tasks]
        results = [r if isinstance(r, SynthesisResult) else r.result() for r in out]
    elif vectorized and first.jac == "exact":
        results = run_programs([first] + [program(v, x0) for v in vals[1:]])
    else:
        results = [first.solve()] + [program(v, x0).solve() for v in vals[1:]]
    return SweepResult(coordinate=COORDINATES[idx], values=vals.copy(), results=tuple(results),
                       x=np.array([r.x for r in results]), fun=np.array([r.fun for r in results]),
                       success=np.array([r.success for r in results], dtype=bool))
