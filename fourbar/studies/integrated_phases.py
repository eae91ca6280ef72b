"""The integrated synthesis's two phases (:mod:`fourbar.studies.integrated`): every start's first
solve (without the order margins), then the second solves (with them) still worth running
(`second_solves`); in lock-step most of those start beside the first solves (`SecondSolveBar`);
and the task of the last run that polishes a near-exact answer (`polish_task`).
The starts themselves: :mod:`fourbar.studies.integrated_program`.
"""
from dataclasses import replace

from ..synthesis.program import POLISH_OPTIONS, near_exact
from ..synthesis.seeds import ranking_objective

__all__ = ["SecondSolveBar", "second_solves", "polish_task"]


def _rank(task, run):
    """A run's objective 26 as the starts are ranked (`ranking_objective`: exact designs tie)."""
    return ranking_objective(run.objective, task.length)


def _exact(task, run):
    """Whether a run's design is exact or near-exact (an exact problem: exact designs tie, the more
    compact wins): `ranking_objective` 0, or :func:`fourbar.synthesis.program.near_exact`."""
    return _rank(task, run) == 0.0 or near_exact(task.options.get("ftol", 1e-6), run.objective / task.length ** 4)


class SecondSolveBar:
    """In lock-step, where the first solves of all the starts run together: the best feasible first
    answer so far whose design passes the independent check (``passes(task, run)``), offered as the
    starts finish. `second_solves`'s bar, made of all of them, is never above it, so a start whose
    first answer is at or above it (unless it is near-exact: then every second solve runs) will
    not get its second solve; every other start runs its second solve at once, beside the first
    solves still running (``speculative``: start index -> its `Run`), and `second_solves` decides
    afterwards which of them count: the same answers as the two phases one after another, without
    waiting for the slowest first solve."""

    def __init__(self, starts, passes):
        self.passes, self.best, self.speculative = passes, None, {}
        self.index = {id(s): k for k, s in enumerate(starts)}

    def offer(self, task, run):
        if run.feasible and (self.best is None or _rank(task, run) < _rank(*self.best)) and self.passes(task, run):
            self.best = (task, run)

    def skips(self, task, run):
        return self.best is not None and not _exact(*self.best) and _rank(task, run) >= _rank(*self.best)


def second_solves(tasks, runs, passes=None):
    """The second solves (with the order margins) left undone by starts whose tasks have
    ``second_solve`` False, that are still worth running: ``[(k, task)]`` for each start k whose
    first solve, without the order margins, ended below the best objective 26 (`ranking_objective`)
    of the feasible starts whose designs pass ``passes(task, run)`` (the independent check: a
    design that meets the margins but fails it, e.g. a degenerate one, sets no bar); every one
    where that best is exact or near-exact (:func:`fourbar.synthesis.program.near_exact`: an exact problem,
    whose exact designs tie and the more compact wins; on a 4-pose set, a continuum of exact
    designs, skipping them took the perimeter of the design found from 592 to 662). A second
    solve adds constraints to the first's program and starts at its answer. On the 21
    problem/drive cases of benchmarks/problems, when this was chosen, the best objectives stayed
    (the surgical problem aside, whose 64 starts find its basin by chance: 0.42 and 0.54 became
    0.22 and 0.82), the lock-step evaluations fell by 5 % and the rounds by 9 % in all (the
    paper's example: 8,531 to 6,342 and 585 to 311; with `SecondSolveBar`, and the design
    coordinates as the variables). Each task is the start's, from its first answer, with its
    signs held: the very same solve as the start would have run (`Start.steps`)."""
    def rank(k):                  # exact designs tie (seeds.ranking_objective): compactness decides among them
        return _rank(tasks[k], runs[k])
    feasible = sorted((k for k, r in enumerate(runs) if r.feasible), key=rank)
    best = next((k for k in feasible if passes is None or passes(tasks[k], runs[k])), None)
    if best is not None and not _exact(tasks[best], runs[best]):
        bar = rank(best)
        keep = [k for k, r in enumerate(runs) if r.needs_second and rank(k) < bar]
    else:                         # no bar, or an exact problem: every second solve
        keep = [k for k, r in enumerate(runs) if r.needs_second]
    return [(k, replace(tasks[k], x0=runs[k].x, signs=(runs[k].branch, runs[k].order), second_solve=True, race=0))
            for k in keep]


def polish_task(task, run):
    """The task of a last SLSQP run from ``run`` with ``ftol=0`` (SLSQP's ftol is absolute), its
    signs held, without the line-search stop (near an exact optimum with ftol 0, line searches run
    out of trials as a matter of course: the run goes on to SLSQP's own stop or ``maxiter``); it is in
    no race (:mod:`fourbar.studies.integrated_race`)."""
    return replace(task, x0=run.x, options={**task.options, **POLISH_OPTIONS},
                   signs=(run.branch, run.order), line_search_stop=False, race=0)
