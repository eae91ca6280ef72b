"""The public objective/constraint functions check their inputs and refuse undefined margins."""
import numpy as np
import pytest

import fourbar
from fourbar import LockupError
from fourbar.examples import paper_example


@pytest.fixture(scope="module")
def ex():
    return paper_example()


def test_many_designs_at_once_match_one_by_one(ex):
    D = fourbar.displacement_matrices(ex.points)
    X = ex.design_vector() + np.random.default_rng(1).normal(0, 0.05, (5, 8))
    f = fourbar.objective(X, D)
    m = fourbar.constraint_margins(X, D, ex.q, ex.load_case)
    assert f.shape == (5,) and m.shape == (5, 8, 3)
    for i in range(5):
        assert f[i] == pytest.approx(float(fourbar.objective(X[i], D)), rel=1e-13)
        np.testing.assert_allclose(m[i], fourbar.constraint_margins(X[i], D, ex.q, ex.load_case), rtol=1e-13)


@pytest.mark.parametrize("bad,match", [
    (dict(X=np.zeros(7)), "X must have shape"),
    (dict(X=[np.nan] * 8), "X must be finite"),
    (dict(D=np.zeros((8, 3, 3))), "last row"),
    (dict(D=np.zeros((3, 3))), "D must have shape"),
    (dict(q=np.zeros((7, 2))), "q must have shape"),
    (dict(load_case={"tau_max": 1}), "load_case must be a fourbar.LoadCase"),
])
def test_bad_input_names_the_argument(ex, bad, match):
    args = dict(X=ex.design_vector(), D=fourbar.displacement_matrices(ex.points), q=ex.q, load_case=ex.load_case)
    args.update(bad)
    with pytest.raises(ValueError, match=match):
        fourbar.constraint_margins(**args)
    if set(bad) <= {"X", "D"}:
        with pytest.raises(ValueError, match=match):
            fourbar.objective(args["X"], args["D"])


def test_lockup_raises_instead_of_returning_inf(ex):
    """b0 on the line a1 b1 in pose 1 (D_1 = I): the statics are singular there."""
    D = fourbar.displacement_matrices(ex.points)
    X = ex.design_vector()
    a1, b1 = X[2:4], X[6:8]
    X[4:6] = b1 + 1.5 * (b1 - a1)
    with pytest.raises(LockupError, match=r"pose\(s\) \[1"):
        fourbar.constraint_margins(X, D, ex.q, ex.load_case)
    with pytest.raises(LockupError):
        fourbar.constraint_jacobian(X, D, ex.q, ex.load_case)
