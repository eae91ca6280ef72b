"""The integrated synthesis's starts in lock-step (:mod:`fourbar.studies.integrated`, the default
without an executor): every start (:class:`fourbar.studies.integrated_program.Start`) is a
generator of SLSQP steps (:func:`fourbar.synthesis.lockstep.slsqp_steps`, scipy's SLSQP loop) that
posts the points where it needs the program; :func:`fourbar.synthesis.lockstep.run_steps` evaluates
the points of all the running starts at once (`program_values`, elementwise over the stack, so every
start gets the numbers it would get alone: the same answers as one start at a time,
``race_starts(tasks, lambda b: map(run_start, b))`` with the race of the first solves
(:mod:`fourbar.studies.integrated_race`), ``map(run_start, tasks)`` without it;
tests/test_integrated_lockstep.py), no threads.
"""
import warnings

import numpy as np

from ..synthesis import lockstep
from ..synthesis.lockstep import BOTH, DERIVATIVES, VALUES
from .integrated_phases import SecondSolveBar
from .integrated_program import GRASHOF_MARGINS, Start, program_values
from .integrated_race import race_starts, races, verdicts

__all__ = ["run_starts"]


def _program_key(start):
    """Starts with equal keys share one vectorized evaluation (same program). For a crank (a Grashof
    program) the order margins come last and nothing else depends on the order sign, so starts with
    and without them share it too (`_evaluate_rows` drops them where not asked for); for a rocking
    input the transmission rows depend on it, so those starts are kept apart."""
    base = start.__dict__.get("_program_key")              # the task's part, made once per start
    if base is None:
        t = start.task
        base = start._program_key = (id(t.points), id(t.D), id(t.load_case), t.grashof, t.mu, t.margin, t.length,
                                     t.min_link, t.grashof not in GRASHOF_MARGINS)
    return base + (base[-1] and start.s_order is None,)


def _evaluate_rows(starts):
    """The lock-step runner's batched call for these starts: one `program_values` call per group of
    starts sharing a program (`_program_key`), over the stacked designs: the values, or when some
    row asks for derivatives, values and derivatives of every row (a start asking for the values at
    a trial point then has the derivatives there too, should SLSQP accept the step: one lock-step
    round less, for little more work in a call made anyway). Each row gets what it asked for (all
    four parts where they were computed for a values request)."""
    def evaluate(X, which, parts):
        rows, groups = [None] * len(which), {}
        for k, i in enumerate(which):
            groups.setdefault(_program_key(starts[i]), []).append(k)
        for ks in groups.values():
            both = any(parts[k] != VALUES for k in ks)
            group = [starts[which[k]] for k in ks]
            orders = [s.s_order for s in group]
            s_order = None if all(o is None for o in orders) else \
                np.array([1.0 if o is None else o for o in orders])         # any sign where dropped
            vals = program_values(X[ks], group[0].task, np.array([s.s_branch for s in group]), s_order,
                                  BOTH if both else VALUES)
            if s_order is None or None not in orders:      # every row as computed: split in one go
                for k, row in zip(ks, zip(*vals)):
                    rows[k] = (row[1], row[3]) if parts[k] == DERIVATIVES else row
                continue
            drop = -len(group[0].task.points)                # the order margins: N - 1 steps, the total
            cut = (1,) if len(vals) == 2 else (2, 3)                  # the margins (and Jacobian rows)
            for j, (k, o) in enumerate(zip(ks, orders)):
                row = [v[j][:drop] if o is None and i in cut else v[j] for i, v in enumerate(vals)]
                rows[k] = (row[1], row[3]) if parts[k] == DERIVATIVES else tuple(row)
        return rows
    return evaluate


def run_starts(tasks, on_done=None, passes=None):
    """Every `Task` -> its `Run`, equal to one start at a time (module notes): all the starts run in
    lock-step (:func:`fourbar.synthesis.lockstep.run_steps`, no threads), one vectorized
    evaluation of the program per SLSQP step for all the running starts (`_evaluate_rows` groups
    the starts with and without order margins, and by the part asked for); the evaluation of a
    stack is elementwise, so every start gets the values it would get alone. ``on_done()`` is
    called as each start finishes. Options the lock-step SLSQP does not know: one after another.
    With ``passes`` (the independent check, for tasks with ``second_solve`` False): ``(runs,
    speculative)``, the second solves started beside the first ones
    (:class:`fourbar.studies.integrated_phases.SecondSolveBar`)."""
    if not all(lockstep.driver_available(t.options) for t in tasks):
        runs = race_starts(tasks, lambda batch: [Start(t).solve() for t in batch])   # the race as with an executor
        for _ in runs if on_done is not None else ():
            on_done()
        return runs if passes is None else (runs, {})
    starts = [Start(t) for t in tasks]
    board = None if passes is None else SecondSolveBar(starts, passes)
    for s in starts:
        s.lockstep, s.on_done, s.board, s.may_pause = True, on_done, board, races(s.task) > 0

    seen = [None]

    def decide():        # the race (integrated_race): the verdicts certain so far, whatever the others do
        unknown = {}
        for s in starts:
            if s.may_pause:                         # may still reach the race's iteration
                unknown[s.task.grashof] = unknown.get(s.task.grashof, 0) + 1
        held = [s for s in starts if s.race_entry is not None]       # every start that reached it
        if seen[0] == (len(held), unknown):         # nothing new since the last round: no new verdict
            return
        seen[0] = (len(held), unknown)
        entries = [(s.task.grashof, s.race_entry) for s in held]
        for s, g, now in zip(held, verdicts(entries, unknown), verdicts(entries)):
            if s.race_open and g is not None:
                s.raced_out, s.race_open = not g, False
            s.race_wait = not now                   # below the keep line so far: it waits (no work that may go)
    with warnings.catch_warnings(), np.errstate(all="ignore"):
        warnings.simplefilter("ignore", RuntimeWarning)
        lockstep.run_steps(starts, _evaluate_rows(starts), decide)
    runs = [s.final() for s in starts]
    return runs if board is None else (runs, board.speculative)
