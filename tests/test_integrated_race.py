"""The race of the integrated synthesis's first solves (fourbar.studies.integrated_race).

In lock-step the verdicts are given as soon as they are certain, while some starts have not yet
reached the race's iteration; one start at a time (an executor) they are given once, at the end.
The two must agree, whatever the order in which the starts arrive and whatever their states; the
end verdicts keep, of each program, the better half (rounded up) by `race_key`.
"""
import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

import fourbar
from fourbar.studies import integrated_race as race

_state = st.tuples(st.sampled_from([0.0, 1e-4, 1e-3, 0.5, 3.0, 1e3]),         # violations (ties too)
                   st.sampled_from([0.0, 0.2, 1.0, 7.5, 1e6]))                 # objectives
_entries = st.lists(st.tuples(st.sampled_from(["crank-rocker", "rocker"]), _state), min_size=1, max_size=14)


@settings(max_examples=300, deadline=None)
@given(entries=_entries, data=st.data())
def test_early_verdicts_are_the_end_verdicts(entries, data):
    final = race.verdicts(entries)
    for program in {p for p, _ in entries}:
        ks = [k for k, (p, _) in enumerate(entries) if p == program]
        kept = [k for k in ks if final[k]]
        assert len(kept) == math.ceil(race.RACE_KEEP * len(ks))
        # every start kept ranks before every start stopped (ties: the earlier start)
        key = lambda k: (race.race_key(entries[k][1]), k)                           # noqa: E731
        assert all(key(a) < key(b) for a in kept for b in ks if not final[b])
    # the starts arrive in any order; the verdicts certain at each moment are the end ones
    order = data.draw(st.permutations(range(len(entries))))
    for n in range(len(entries) + 1):
        arrived = sorted(order[:n])                     # the lock-step runner lists them in start order
        unknown = {}
        for k in order[n:]:
            unknown[entries[k][0]] = unknown.get(entries[k][0], 0) + 1
        early = race.verdicts([entries[k] for k in arrived], unknown)
        for k, v in zip(arrived, early):
            assert v is None or v == final[k]
        if n == len(entries):
            assert early == final


def test_race_key_ranks_near_feasible_starts_by_objective_first():
    within, beyond = race.RACE_VIOLATION / 2, race.RACE_VIOLATION * 2
    keys = sorted([(beyond, 0.1), (within, 5.0), (0.0, 9.0), (10.0, 0.0)], key=race.race_key)
    assert keys == [(within, 5.0), (0.0, 9.0), (beyond, 0.1), (10.0, 0.0)]


def test_the_race_keeps_the_best_design_and_says_so(monkeypatch):
    """The paper's example (64 starts): with the race the best design is the one found by every start
    run to its end (objective 26 to 1e-9); the message counts the stopped starts."""
    from fourbar.studies import integrated
    ex = fourbar.examples.paper_example()
    with_race = fourbar.integrated_synthesis(ex.points, ex.load_case, displacements="affine", progress=False)
    monkeypatch.setattr(integrated, "RACE_ITERATIONS", 0)                # no race: every start to its end
    without = fourbar.integrated_synthesis(ex.points, ex.load_case, displacements="affine", progress=False)
    assert with_race.success and without.success
    np.testing.assert_allclose(with_race.objective, without.objective, rtol=1e-9)
    assert f"stopped at SLSQP iteration {race.RACE_ITERATIONS} by the race" in with_race.message
    assert "by the race" not in without.message
