"""The integrated synthesis's starts in lock-step equal the starts run one after another, to the bit.

Lock-step (the default without an executor) runs all the starts as generators of SLSQP steps with one
vectorized evaluation of the program per step (fourbar.studies.integrated_lockstep.run_starts);
an executor maps whole starts (run_start). The evaluation of a stack is elementwise and a single
design is evaluated as a stack of one, so every start must see the very same numbers and take the
very same SLSQP path: the designs are compared with array_equal, not a tolerance.
"""
import json
from dataclasses import replace
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

import fourbar
from fourbar.design.posefile import read_poses
from fourbar.studies import integrated as integrated_module
from fourbar.studies import integrated_lockstep as il
from fourbar.studies import integrated_program as ip
from fourbar.studies import integrated_race as race
from fourbar.studies import integrated_stops as stops

PROBLEMS = Path(__file__).resolve().parents[1] / "benchmarks" / "problems"
PLANTED = json.loads((PROBLEMS / "planted.json").read_text())


class _OneAfterAnother:
    """An executor-like object whose map runs the starts one after another in this process."""
    map = staticmethod(map)


def _tasks(monkeypatch, *args, **kwargs):
    """The tasks integrated_synthesis builds for these arguments (its lock-step runner captured)."""
    seen = []
    real = integrated_module.run_starts

    def capture(tasks, **kwargs):
        seen.extend(tasks)
        return real(tasks, **kwargs)
    monkeypatch.setattr(integrated_module, "run_starts", capture)
    fourbar.integrated_synthesis(*args, progress=False, **kwargs)
    monkeypatch.setattr(integrated_module, "run_starts", real)
    return seen


def _one_after_another(tasks):
    """The runs of the tasks one at a time, with the race as an executor runs it (probes, then the
    winners again: integrated_race.race_starts)."""
    return race.race_starts(tasks, lambda batch: [ip.run_start(t) for t in batch])


def _assert_runs_equal(lock, seq):
    assert len(lock) == len(seq)
    for a, b in zip(lock, seq):
        np.testing.assert_array_equal(a.x, b.x)
        assert (a.objective, a.feasible, a.branch, a.order, a.needs_second, a.race, a.raced_out) == \
            (b.objective, b.feasible, b.branch, b.order, b.needs_second, b.race, b.raced_out)


def _assert_results_equal(lock, seq):
    np.testing.assert_array_equal(lock.x, seq.x)
    assert lock.objective == seq.objective and lock.message == seq.message
    np.testing.assert_array_equal(lock.start_objectives, seq.start_objectives)


def test_paper_example_lockstep_equals_sequential(monkeypatch):
    ex = fourbar.examples.paper_example()
    kw = dict(n_starts=8, seed=3, displacements="affine")
    tasks = _tasks(monkeypatch, ex.points, ex.load_case, **kw)
    lock, seq = il.run_starts(tasks), _one_after_another(tasks)
    _assert_runs_equal(lock, seq)
    assert any(r.feasible for r in lock) and any(r.order is not None for r in lock)
    # the race held some starts at its iteration: it stopped some and let others go on
    assert any(r.raced_out for r in lock) and any(r.race is not None and not r.raced_out for r in lock)
    _assert_results_equal(fourbar.integrated_synthesis(ex.points, ex.load_case, progress=False, **kw),
                          fourbar.integrated_synthesis(ex.points, ex.load_case, progress=False,
                                                       executor=_OneAfterAnother(), **kw))


@pytest.mark.parametrize("drive, name", [("crank-rocker", "planted_crank_rocker_mm"),
                                         ("double-crank", "planted_double_crank_mm"),
                                         ("rocker", "planted_rocker_mm")])
def test_planted_problem_lockstep_equals_sequential(monkeypatch, drive, name):
    pts = read_poses(PROBLEMS / PLANTED[name]["file"]).points
    kw = dict(grashof=drive, mu_min=5.0, mu_max=175.0, n_starts=8)
    tasks = _tasks(monkeypatch, pts, None, **kw)
    lock, seq = il.run_starts(tasks), _one_after_another(tasks)
    _assert_runs_equal(lock, seq)
    # second phases with the order margins happened and the result was found
    assert any(r.order is not None for r in lock)
    a = fourbar.integrated_synthesis(pts, None, progress=False, **kw)
    _assert_results_equal(a, fourbar.integrated_synthesis(pts, None, progress=False, executor=_OneAfterAnother(), **kw))
    assert a.success and a.reached, a.message
    # starts with given signs (the polish runs: ftol 0, both signs held) mixed with and without an
    # order sign are evaluated in separate groups of one lock-step round, still equal
    polish = [ip.polish_task(t, r) for t, r in zip(tasks, lock)]
    polish[0] = replace(polish[0], signs=(lock[0].branch, None))
    _assert_runs_equal(il.run_starts(polish), [ip.run_start(t) for t in polish])


def test_a_stack_is_evaluated_row_by_row(monkeypatch):
    """program_values of a stack (M, 8) with per-row signs: each row equals the design alone."""
    ex = fourbar.examples.paper_example()
    task = _tasks(monkeypatch, ex.points, ex.load_case, n_starts=2, displacements="affine")[0]
    rng = np.random.default_rng(0)
    X = task.x0 + 0.05 * rng.standard_normal((16, 8))
    sb, so = np.where(rng.random(16) < 0.5, -1.0, 1.0), np.where(rng.random(16) < 0.5, -1.0, 1.0)
    for prog in (task, replace(task, grashof="rocker")):
        for s_order in (None, so):
            stack = ip.program_values(X, prog, sb, s_order)
            for k in range(len(X)):
                one = ip.program_values(X[k], prog, sb[k], None if s_order is None else s_order[k])
                for a, b in zip(stack, one):
                    np.testing.assert_array_equal(a[k], b)


@pytest.mark.parametrize("grashof, min_link", [("crank-rocker", 0.0), ("double-crank", 0.05), ("rocker", 0.05)])
def test_program_jacobian_against_central_differences(monkeypatch, grashof, min_link):
    """The whole program's gradient and Jacobian (the Grashof, transmission and link margins by the
    chain rule through the link lengths) against central differences of its values, step 1e-6 in
    the poses' unit (size 1): a wrong factor errs by O(1), the differences by ~1e-8."""
    ex = fourbar.examples.paper_example()
    task = replace(_tasks(monkeypatch, ex.points, ex.load_case, n_starts=2, displacements="affine")[0],
                   grashof=grashof, min_link=min_link)
    x, h = task.x0, 1e-6
    f, g, c, J = ip.program_values(x, task, 1.0, 1.0)
    fd = np.stack([(np.concatenate([[a], b]) - np.concatenate([[a2], b2])) / (2 * h)
                   for (a, b), (a2, b2) in ((ip.program_values(x + h * e, task, 1.0, 1.0, ip.VALUES),
                                             ip.program_values(x - h * e, task, 1.0, 1.0, ip.VALUES)) for e in np.eye(8))],
                   axis=-1)
    exact = np.vstack([g[None], J])
    scale = np.maximum(1.0, np.abs(exact).max(axis=1, keepdims=True))
    np.testing.assert_allclose(exact / scale, fd / scale, rtol=0, atol=1e-6)
    assert np.abs(J).max() > 1e-2


class _Counting:
    """Just what `_Stall` reads of a start: its trial count, its last values, whether its task
    has the line-search stop (and the race: none)."""
    def __init__(self, line_search_stop=True):
        self.n_trials, self._vkey, self._vval, self.n_solves = 0, None, None, 0
        self.task = SimpleNamespace(line_search_stop=line_search_stop, race=0, second_solve=False)


@pytest.mark.parametrize("trials, stops_after", [(ip.LINE_SEARCH_TRIALS, ip.LINE_SEARCH_FAILURES),
                                                 (ip.LINE_SEARCH_TRIALS - 1, None)])
def test_stall_stops_after_line_searches_run_out_in_a_row(trials, stops_after):
    start = _Counting()
    stall = ip._Stall(start)
    for it in range(1, 3 * ip.LINE_SEARCH_FAILURES + 1):
        start.n_trials += trials
        if stops_after is not None and it == stops_after:
            with pytest.raises(StopIteration):
                stall(np.zeros(8))
            return
        stall(np.zeros(8))
    assert stops_after is None


def test_no_line_search_stop_for_the_polish():
    """The polish run (ftol 0) goes on through failed line searches: its task turns the rule off."""
    start = _Counting(line_search_stop=False)
    stall = ip._Stall(start)
    for _ in range(3 * ip.LINE_SEARCH_FAILURES):
        start.n_trials += ip.LINE_SEARCH_TRIALS
        stall(np.zeros(8))
    task = ip.polish_task(ip.Task(*[None] * 10, options={"ftol": 1e-12}), ip.Run(np.zeros(8), 1.0, True, 1.0, None))
    assert task.line_search_stop is False and task.options["ftol"] == 0.0


def test_stall_counts_only_consecutive_line_search_failures():
    """A line search that succeeds in between starts the count again."""
    start = _Counting()
    stall = ip._Stall(start)
    for k in range(4 * ip.LINE_SEARCH_FAILURES):
        start.n_trials += ip.LINE_SEARCH_TRIALS if (k + 1) % ip.LINE_SEARCH_FAILURES else 2
        stall(np.zeros(8))                      # never LINE_SEARCH_FAILURES failures in a row


def test_line_search_rule_keeps_the_best_design(monkeypatch):
    """The paper's example with and without the line-search stop: the same best design (the stop
    cuts only starts that end elsewhere), found with fewer SLSQP iterations."""
    ex = fourbar.examples.paper_example()
    made, real_init = [], ip.Start.__init__

    def init(self, task):
        real_init(self, task)
        made.append(self)
    monkeypatch.setattr(ip.Start, "__init__", init)

    def run():
        made.clear()
        res = fourbar.integrated_synthesis(ex.points, ex.load_case, displacements="affine", progress=False)
        return res, sum(s.nit for s in made)
    with_rule, nit_with = run()
    monkeypatch.setattr(stops, "LINE_SEARCH_FAILURES", 10**9)
    without, nit_without = run()
    assert with_rule.success and without.success
    assert with_rule.objective == pytest.approx(without.objective, rel=1e-9)
    assert np.allclose(with_rule.x, without.x, rtol=0, atol=1e-7 * np.abs(without.x).max())
    assert nit_with < nit_without


def test_a_stopped_start_answers_its_last_accepted_point(monkeypatch):
    """A start stopped by `_Stall` reports the last point SLSQP accepted (where it last asked for
    derivatives), not the untried trial point scipy hands back on a callback's stop (lock-step
    gives the same answers: the tests above)."""
    ex = fourbar.examples.paper_example()
    tasks = _tasks(monkeypatch, ex.points, ex.load_case, n_starts=16, seed=0, displacements="affine")
    starts = [ip.Start(t) for t in tasks]
    accepted = {id(s): [] for s in starts}
    stops = set()
    real_derivatives, real_call = ip.Start._derivatives, ip._Stall.__call__

    def derivatives(self, z):
        accepted[id(self)].append(self.task.to_x(np.array(z)))
        return (yield from real_derivatives(self, z))

    def call(self, zk):
        try:
            return real_call(self, zk)
        except StopIteration:
            stops.add(id(self.start))
            raise
    monkeypatch.setattr(ip.Start, "_derivatives", derivatives)
    monkeypatch.setattr(ip._Stall, "__call__", call)
    runs = [s.solve() for s in starts]
    checked = 0
    for s, run in zip(starts, runs):
        if id(s) in stops and s.n_solves == 1:          # one solve, and it was stopped
            checked += 1
            np.testing.assert_array_equal(run.x, accepted[id(s)][-1])
            assert np.isfinite(run.objective)
    assert checked >= 1


def test_a_second_solve_left_to_the_second_phase_is_the_same_solve(monkeypatch):
    """A start whose task leaves its second solve (with the order margins) undone reports it
    (Run.needs_second, not feasible); run as its own task (second_solves) it gives, to the bit, the
    answer of the start that runs both solves itself."""
    ex = fourbar.examples.paper_example()
    tasks = [t for t in _tasks(monkeypatch, ex.points, ex.load_case, n_starts=8, seed=3, displacements="affine")
             if t.signs is None]
    both = [ip.run_start(replace(t, second_solve=True)) for t in tasks]
    first = [ip.run_start(replace(t, second_solve=False)) for t in tasks]
    pending = [k for k, r in enumerate(first) if r.needs_second]
    assert pending and all(not first[k].feasible for k in pending)
    for k, r in enumerate(first):
        if k not in pending:
            np.testing.assert_array_equal(r.x, both[k].x)
    second = ip.second_solves(tasks, [r if k in pending else replace(r, feasible=False)    # no bar: every one
                                      for k, r in enumerate(first)])
    assert [k for k, _ in second] == pending
    _assert_runs_equal([ip.run_start(t) for _, t in second], [both[k] for k in pending])


def test_second_solves_are_kept_below_the_best_design_that_passes_the_check():
    """Only first answers below the best feasible start's objective get their second solve, a
    feasible start that fails the independent check (passes False) sets no bar, and where the best
    is near-exact (an exact problem: exact designs tie, the more compact wins) every one runs."""
    t = ip.Task(*[None] * 8, 1.0, None, options={"ftol": 1e-12})
    x = np.arange(8.0)
    runs = [ip.Run(x, 5.0, True, 1.0, None), ip.Run(x + 1, 3.0, False, -1.0, 1.0, needs_second=True),
            ip.Run(x, 7.0, False, 1.0, -1.0, needs_second=True), ip.Run(x, 1.0, True, 1.0, None)]
    tasks = [replace(t, second_solve=False)] * 4
    passes = lambda task, run: run.objective != 1.0              # noqa: E731  (the design at 1.0 fails)
    second = ip.second_solves(tasks, runs, passes)
    assert [k for k, _ in second] == [1]
    task = second[0][1]
    np.testing.assert_array_equal(task.x0, x + 1)
    assert task.signs == (-1.0, 1.0) and task.second_solve
    assert ip.second_solves(tasks, runs) == []                   # the degenerate 1.0 would bar both
    assert [k for k, _ in ip.second_solves(tasks[1:3], runs[1:3])] == [0, 1]   # no feasible start: all run
    exact = [replace(runs[0], objective=1e-9)] + runs[1:3]       # 1e-9: ftol 1e-12 > 1e-8 of it
    assert [k for k, _ in ip.second_solves(tasks[:3], exact)] == [1, 2]
    assert [k for k, _ in ip.second_solves(tasks[:3], [replace(runs[0], objective=1e-3)] + runs[1:3])] == []
    ftol0 = [replace(t, options={"ftol": 0.0}) for t in tasks[:3]]          # exact (1e-20) without near_exact
    assert [k for k, _ in ip.second_solves(ftol0, [replace(runs[0], objective=1e-20)] + runs[1:3])] == [1, 2]


def test_second_solves_run_beside_the_first_ones_give_the_two_phases_answer(monkeypatch):
    """In lock-step the second solves not already barred start beside the other starts' first solves
    (SecondSolveBar); second_solves then keeps some and drops others. The answer is the one of the
    two phases one after another (an executor: every first solve, then the kept second solves)."""
    pts = read_poses(PROBLEMS / "mccarthy_soh_2011_table6_1_steering_mm.csv").points
    kw = dict(grashof=None, n_starts=8, progress=False)
    seen, real = {}, il.run_starts

    def capture(tasks, on_done=None, passes=None):
        out = real(tasks, on_done=on_done, passes=passes)
        if passes is not None:
            runs, early = out
            seen.update(early=set(early), kept={k for k, _ in ip.second_solves(tasks, runs, passes)})
        return out
    monkeypatch.setattr(integrated_module, "run_starts", capture)
    lock = fourbar.integrated_synthesis(pts, None, **kw)
    assert seen["early"] & seen["kept"] and seen["early"] - seen["kept"], seen      # some count, some do not
    _assert_results_equal(lock, fourbar.integrated_synthesis(pts, None, executor=_OneAfterAnother(), **kw))


def test_options_the_lockstep_driver_does_not_know_run_scipys_own_loop_to_the_same_answer():
    """An SLSQP option the lock-step driver does not know (``disp``) runs every start through
    scipy.optimize.minimize, one after another, in the same two phases: the same answer."""
    ex = fourbar.examples.paper_example()
    kw = dict(n_starts=6, seed=1, displacements="affine", progress=False)
    own = fourbar.integrated_synthesis(ex.points, ex.load_case, options={"disp": False}, **kw)
    _assert_results_equal(own, fourbar.integrated_synthesis(ex.points, ex.load_case, **kw))
    assert "not solved again with the order margins" in own.message


@pytest.mark.parametrize("at", [31, 34])
def test_a_start_that_fails_after_the_race_takes_its_verdict_as_a_probe_would(monkeypatch, at):
    """A start whose SLSQP run raises after it passed the race's iteration (here: every first solve
    at iteration `at`, injected): in lock-step it takes the race's verdict as its probe, which stops
    at the race's iteration, does; the same runs as one at a time (a reviewer's case: 32 starts,
    seed 2, where the two had parted)."""
    ex = fourbar.examples.paper_example()
    tasks = _tasks(monkeypatch, ex.points, ex.load_case, n_starts=32, seed=2, displacements="affine")
    real = stops._Stall.__call__

    def failing(self, zk):
        real(self, zk)
        if self.race and self.iterations == at:
            raise ValueError("injected")
    monkeypatch.setattr(stops._Stall, "__call__", failing)
    lock, seq = il.run_starts(tasks), _one_after_another(tasks)
    _assert_runs_equal(lock, seq)
    assert any(r.raced_out for r in lock) and any(r.race is not None and not r.raced_out for r in lock)


def test_a_task_that_runs_its_second_solve_itself_is_in_no_race(monkeypatch):
    """Tasks with ``second_solve`` True (and a race iteration) are not raced, in lock-step as one at
    a time: the same runs, none stopped by the race (a reviewer's case, where a probe's second
    solve had taken it out of the race's ranking)."""
    ex = fourbar.examples.paper_example()
    tasks = [replace(t, second_solve=True) for t in
             _tasks(monkeypatch, ex.points, ex.load_case, n_starts=32, seed=0, displacements="affine")]
    assert all(t.race for t in tasks)
    lock, seq = il.run_starts(tasks), _one_after_another(tasks)
    _assert_runs_equal(lock, seq)
    assert not any(r.raced_out for r in lock)
