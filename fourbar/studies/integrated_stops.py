"""When a start of the integrated synthesis stops early, and how its direct runs keep quiet.

`_Stall` is the SLSQP callback of every start (:mod:`fourbar.studies.integrated_program`): it
stops a stuck start by either of two rules, each depending on that start's own iterates only, so
lock-step and one start after another agree; and it notes a first solve's state at the race's
iteration (:mod:`fourbar.studies.integrated_race`), where the verdict depends on the other starts
(in lock-step it also answers the runner's questions of that verdict). `_quiet`
is the warnings context of a start run directly, in this process or an executor's.
"""
import contextlib
import threading
import warnings

import numpy as np

from ..synthesis.lockstep import PAUSE
from .integrated_race import races

__all__ = ["LINE_SEARCH_TRIALS", "LINE_SEARCH_FAILURES", "STALL_ITERATIONS", "STALL_VIOLATION"]

#: Early stop of a hopeless start: SLSQP stops when the worst violation (-min margin) has stayed at
#: least STALL_VIOLATION for STALL_ITERATIONS iterations without a 1 % improvement (`_Stall`).
STALL_ITERATIONS = 100
STALL_VIOLATION = 1.0
#: scipy's SLSQP line search tries at most this many points per iteration (the full step and ten
#: reductions) and then takes the last one, whether or not the merit function went down.
LINE_SEARCH_TRIALS = 11
#: Early stop of a stuck start: SLSQP stops after this many iterations in a row whose line search
#: ran out of trials (`_Stall`).
LINE_SEARCH_FAILURES = 3


class _Stall:
    """SLSQP callback: raises StopIteration (scipy then returns the current point) when a start is
    stuck, by either of two rules:

    - **line search**: the last ``LINE_SEARCH_FAILURES`` iterations each took ``LINE_SEARCH_TRIALS``
      trial points, the most scipy's SLSQP tries: its merit function (objective plus weighted
      violations) did not go down enough along the QP's direction after ten reductions of the
      step, three times in a row, so SLSQP is taking tiny steps that do not descend. When the
      rule was chosen (the search then ran in the user's frame), on the paper's example one start
      (41) ran into a corner of the SLSQP bounds with a1 = b0 = b1 and took 11 trials per
      iteration for 80 iterations: 1,122 lock-step rounds, the last ~420 for it alone; with the
      rule 284. 23 starts stopped by it; 13 of them would have ended feasible, at 205-242 (the
      best is 3.17, reached by 14 other starts, as before). On every problem of
      benchmarks/problems, with each drive type, the best design was the same (to rounding, for
      the exact ones: objective 26 below 1e-16). In the poses' own frame
      (:class:`fourbar.synthesis.seeds.CanonicalFrame`) it cut the paper's rounds from 1,209 to
      585, with the same best design; 33 starts end feasible, not 40 (with the second solves in a
      phase of their own, :func:`fourbar.studies.integrated_phases.second_solves`: from 1,207 to
      396; 16 feasible, not 19; and with the design coordinates as the variables: from 608 to
      311, 23 feasible, not 24).
    - **violation**: the worst violation at the iterates has not improved by 1 % for
      ``STALL_ITERATIONS`` iterations while it is at least ``STALL_VIOLATION``. Such a start ends
      infeasible anyway (starts at violations >= 2e4, a lock-up, ``integrated_program._LOCKED``, running to maxiter
      = 300). One paper start (objective 205, not the best 3.17) stalled for 156 iterations at a
      violation >= 1 and still ended feasible, so it was lost; with the line-search rule this rule
      stopped no start of the paper's example (1 without it). In the poses' own frame, without
      the line-search rule, it cut the rounds from 2,372 to 1,209 (2,370 to 1,207 with the second
      solves in a phase of their own; with the design coordinates as the variables it stops no
      start of the paper's example).

    Both depend on the start's own iterates only, so lock-step and one start after another agree.
    A stopped start answers the last point SLSQP accepted
    (:meth:`fourbar.studies.integrated_program.Start._slsqp`)."""

    def __init__(self, start):
        self.start, self.best, self.since = start, np.inf, 0
        self.trials_at, self.failures, self.iterations, self.here = start.n_trials, 0, 0, None
        self.race = races(start.task) if start.n_solves == 0 else 0   # a first solve races, if its task does

    def __call__(self, zk):
        s = self.start
        self.iterations += 1
        trials, self.trials_at = s.n_trials - self.trials_at, s.n_trials
        self.failures = self.failures + 1 if trials >= LINE_SEARCH_TRIALS else 0
        if self.failures >= LINE_SEARCH_FAILURES and s.task.line_search_stop:
            raise StopIteration
        evaluated = zk.tolist() == s._vkey          # the start's key of its last values (a list)
        if evaluated:
            worst = -float(np.min(s._vval[1]))
            if worst < self.best * 0.99:
                self.best, self.since = worst, 0
            else:
                self.since += 1
                if self.since >= STALL_ITERATIONS and self.best >= STALL_VIOLATION:
                    raise StopIteration
        if self.iterations == self.race:            # the race's iteration (integrated_race)
            s.race_state = s.race_entry = (max(0.0, worst), s._vval[0]) if evaluated else (np.inf, np.inf)
            s.may_pause = False
            if s.lockstep:                          # goes on; stops here after all if the verdict says so
                s.race_open, self.here = True, (s._accepted, self.iterations)   # (as a stop here answers)
            elif s.task.race_probe:
                raise StopIteration                 # a probe stops here; `race_starts` decides

    def dropped(self):
        """(z, nit) of the race's iteration where the verdict stopped the start, else None
        (:func:`fourbar.synthesis.lockstep.slsqp_steps`'s ``race``)."""
        if self.here is None or not self.start.raced_out:
            return None
        self.start._accepted = self.here[0]         # the start's answer: as if stopped there
        return self.here

    def open(self):
        return self.start.race_open

    def waiting(self):
        return self.start.race_open and self.start.race_wait

    def after_error(self):
        """A lock-step start whose SLSQP run raised after it passed the race's iteration: as a probe
        (which stops there) would, it takes its verdict: (z, nit) of that iterate if the verdict
        stops it, else None (it failed, as when run to its end). A generator (it may wait)."""
        if not (self.start.lockstep and self.here is not None):
            return None
        while self.start.race_open:
            yield None, PAUSE
        return self.dropped()


def _now(steps):
    """The value of a generator of `Start`'s that evaluates directly (never yields)."""
    try:
        next(steps)
    except StopIteration as done:
        return done.value
    raise RuntimeError("a direct evaluation asked the lock-step runner")       # pragma: no cover


@contextlib.contextmanager
def _quiet():
    """numpy's floating-point warnings off (``np.errstate``, per thread) and, in the main thread,
    RuntimeWarnings too (scipy's, e.g. a step rounded outside the bounds): ``warnings.catch_warnings``
    swaps a process-wide filter list, so in an executor's worker threads it would leave a filter
    behind (two threads entering and leaving out of order restore each other's lists)."""
    with contextlib.ExitStack() as stack:
        stack.enter_context(np.errstate(all="ignore"))
        if threading.current_thread() is threading.main_thread():
            stack.enter_context(warnings.catch_warnings())
            warnings.simplefilter("ignore", RuntimeWarning)
        yield
