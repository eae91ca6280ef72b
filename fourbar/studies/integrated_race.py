"""The race of the integrated synthesis's first solves (:mod:`fourbar.studies.integrated`).

A multistart spends most of its work on starts that end far from the best design: on the 21
problem/drive cases of benchmarks/problems (64 starts each) the median first solve takes 45 SLSQP
iterations, the slowest tenth over 140, and those slow ones rarely end best. So the first solves
race, as in successive halving (Jamieson and Talwalkar 2016; Li et al., "Hyperband", 2018): every
first solve still running at its ``RACE_ITERATIONS``-th iteration waits there; of those of one
program (drive type), the better ``RACE_KEEP`` (rounded up) go on and the others stop at that
iterate, which is their answer (`Run.raced_out`; feasible or not as it is there). Better: a
smaller violation (``-min margin``) while above ``RACE_VIOLATION``, and among the starts within it
the smaller objective 26 (`race_key`); ties by start order. A start that ends before that
iteration is not in the race.

The verdict depends on the other starts, so the two ways of running them take it at the same
point with the same numbers:

- in lock-step (:func:`fourbar.studies.integrated_lockstep.run_starts`) a start's callback
  (:class:`fourbar.studies.integrated_stops._Stall`) notes its state and last accepted iterate
  there, and it goes on while it is among the better half of those arrived so far (else it waits,
  :data:`fourbar.synthesis.lockstep.PAUSE`: work that would likely be thrown away); every round the
  runner asks `verdicts` for those certain already, whatever the starts still on their way do
  (``unknown``); a start told to stop returns as if stopped at that iterate, and one whose SLSQP
  run ends before its verdict waits for it, so the winners need not wait for the slowest to arrive
  (holding every start there until all had arrived cut the iterations as much, but the paper's
  lock-step rounds only from 311 to 275, not to 195);
- one start at a time (an executor, or without the lock-step driver, `race_starts`): every start
  first runs as a probe (``Task.race_probe``), which stops at that iteration; the winners then run
  again from their starts, their first ``RACE_ITERATIONS`` iterations the very same, to the end.

So lock-step and an executor give the same answers, to the bit (tests/test_integrated_lockstep.py).

When the rule was chosen (the design coordinates as the variables, the second solves in a phase
of their own) it was first run offline on the first solves' SLSQP iterates of those 21 cases: at 30
iterations keeping a half, every case kept its best design and 33 % of the QP subproblems were
saved; keeping a quarter lost the best on 3 cases, at 20 iterations keeping a half on 1 (the
surgical problem, by 12 %), a second halving at 60 or 90 iterations on 1 or 2. Then, run, with
the chain-rule Grashof and transmission margins: on 19 of the 21 cases the same best objective (the
exact ones exact); the surgical problem, whose 64 starts find its basin by chance, a better one (any
type 0.2199 to 0.2167, crank-rocker 0.8207 to 0.2167); every success and every ``reached`` as
before; 35 % fewer QP subproblems (206,420 to 135,064) and program evaluations (516,726 to 340,761
rows), 14 % fewer lock-step rounds. On the paper's example: 2,325 to 1,751 SLSQP iterations, 311
to 195 rounds (benchmarks/bench_integrated.py).
"""
import math
from dataclasses import replace

__all__ = ["RACE_ITERATIONS", "RACE_KEEP", "RACE_VIOLATION", "races", "race_key", "verdicts", "race_starts"]

#: The iteration of a first solve at which the race holds it (0: no race).
RACE_ITERATIONS = 30
#: The share of the starts held there (of one program) that go on, rounded up.
RACE_KEEP = 0.5
#: Violations (``-min margin``) up to this count as feasible in the race: such starts are ranked by
#: objective 26, before every start further out, which are ranked by violation.
RACE_VIOLATION = 1e-3


def races(task):
    """The race's iteration for a task's first solve, 0 for none: a task that runs its second solve
    itself (``second_solve``) is in no race (the probes and the lock-step would part ways there)."""
    return 0 if task.second_solve else task.race


def race_key(state):
    """The rank (the smaller first) of a start held by the race with ``state`` (violation,
    objective 26) at the race's iteration."""
    violation, objective = state
    return (0, objective) if violation <= RACE_VIOLATION else (1, violation)


def verdicts(entries, unknown=None):
    """Go on (True) or stop, for each ``(program, state)`` of the starts held by the race, in
    their order (module notes). ``unknown``: program -> how many starts may still reach the
    race's iteration; then a verdict is given only where it is already certain, whatever those do
    (None elsewhere): stop if as many starts as that program can ever keep are already ahead; go
    on if it stays within the keep count even should every one of them come in ahead of it. So
    the verdicts given early are the ones given at the end."""
    unknown = unknown or {}
    groups = {}
    for k, (program, _) in enumerate(entries):
        groups.setdefault(program, []).append(k)
    out = [None] * len(entries)
    for program, ks in groups.items():
        u = unknown.get(program, 0)
        for r, k in enumerate(sorted(ks, key=lambda k: race_key(entries[k][1]))):    # ties: start order
            if r >= math.ceil(RACE_KEEP * (len(ks) + u)):
                out[k] = False
            elif all(r + j < math.ceil(RACE_KEEP * (len(ks) + j)) for j in range(u + 1)):
                out[k] = True
    return out


def race_starts(tasks, run):
    """The `Run` of every task, with the race, the starts run one at a time: ``run(tasks)`` maps
    tasks to their runs (an executor's ``map``, or one after another); the probes first, then the
    winners again from their starts (module notes). Tasks without a race (``race`` 0) run once."""
    if not any(races(t) for t in tasks):
        return list(run(tasks))
    runs = list(run([replace(t, race_probe=True) if races(t) else t for t in tasks]))
    held = [k for k, r in enumerate(runs) if r.race is not None]
    go = verdicts([(tasks[k].grashof, runs[k].race) for k in held])
    again = [k for k, g in zip(held, go) if g]
    for k, g in zip(held, go):
        if not g:
            runs[k] = replace(runs[k], raced_out=True)
    for k, r in zip(again, run([tasks[k] for k in again])):
        runs[k] = r
    return runs
