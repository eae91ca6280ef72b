"""The Latin hypercube of the space-filling starts (fourbar.synthesis.seeds.latin_hypercube):
the very numbers of scipy.stats.qmc.LatinHypercube (an independent implementation, so the starts
did not change when the package stopped importing scipy.stats), and the Latin property itself."""
import numpy as np
from hypothesis import given, settings, strategies as st

from fourbar.synthesis import seeds
from fourbar.synthesis.seeds import latin_hypercube


@given(n=st.integers(1, 200), d=st.integers(1, 10), seed=st.integers(0, 2**32 - 1))
@settings(max_examples=60, deadline=None)
def test_latin_hypercube_is_scipys(n, d, seed):
    from scipy.stats import qmc
    want = qmc.LatinHypercube(d=d, rng=np.random.default_rng(seed)).random(n)
    got = latin_hypercube(n, d, np.random.default_rng(seed))
    assert got.shape == (n, d)
    assert np.array_equal(got, want)


@given(n=st.integers(1, 300), d=st.integers(1, 8), seed=st.integers(0, 2**32 - 1))
@settings(max_examples=60, deadline=None)
def test_one_point_per_stratum_in_every_coordinate(n, d, seed):
    u = latin_hypercube(n, d, np.random.default_rng(seed))
    assert np.all((u > 0.0) & (u <= 1.0))
    for column in u.T:                           # stratum k, ((k - 1) / n, k / n], holds exactly one point
        assert np.array_equal(np.sort(np.ceil(column * n).astype(int)), np.arange(1, n + 1))


def test_the_generator_continues():
    """Two draws from one generator differ (the sample is not a function of n alone)."""
    rng = np.random.default_rng(3)
    assert not np.array_equal(latin_hypercube(16, 8, rng), latin_hypercube(16, 8, rng))


def test_seeding_does_not_import_scipy_stats():
    """Seeding the starts never loads scipy.stats (0.7 s of import); run in a fresh interpreter."""
    import subprocess
    import sys
    code = ("import sys, fourbar; ex = fourbar.examples.paper_example(); "
            "from fourbar.synthesis.seeds import seed_designs; seed_designs(ex.points, n_space=32); "
            "print('scipy.stats' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
    assert "latin_hypercube" in seeds.__all__
