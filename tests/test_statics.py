"""Statics (eqs 15-17, 20, 23, 24): virtual work, equilibrium, signs, lock-up, bad input."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import fourbar
from fourbar import LockupError, static_loads


def _circle_intersection(c0, r0, c1, r1, sign):
    """Independent position analysis: the intersection of two circles on the side `sign`."""
    d = c1 - c0
    L = np.hypot(*d)
    a = (r0**2 - r1**2 + L**2) / (2 * L)
    h = np.sqrt(r0**2 - a**2)
    base = c0 + a * d / L
    perp = np.array([-d[1], d[0]]) / L
    return base + sign * h * perp


def _moved(a0, a1, b0, b1, q, dtheta):
    """Rotate the crank by dtheta about a0 and re-assemble the rigid four-bar on the same branch."""
    c, s = np.cos(dtheta), np.sin(dtheta)
    a1n = a0 + np.array([[c, -s], [s, c]]) @ (a1 - a0)
    r_c, r_f = np.linalg.norm(b1 - a1), np.linalg.norm(b1 - b0)
    cands = [_circle_intersection(a1n, r_c, b0, r_f, sg) for sg in (1, -1)]
    b1n = min(cands, key=lambda p: np.linalg.norm(p - b1))
    # q moves rigidly with the coupler: express it in the frame (a1, b1)
    e = (b1 - a1) / r_c
    n = np.array([-e[1], e[0]])
    u, v = (q - a1) @ e, (q - a1) @ n
    en = (b1n - a1n) / r_c
    nn = np.array([-en[1], en[0]])
    return a1n + u * en + v * nn


def _random_mechanism(rng):
    while True:
        a0 = rng.normal(0, 1, 2)
        b0 = a0 + np.array([rng.uniform(3, 5), rng.normal(0, 0.5)])
        a1 = a0 + rng.uniform(0.8, 1.5) * np.array([np.cos(t := rng.uniform(0, 2 * np.pi)), np.sin(t)])
        b1 = b0 + rng.uniform(2.5, 4) * np.array([np.cos(t2 := rng.uniform(0.3, 2.8)), np.sin(t2)])
        q = a1 + rng.uniform(0.2, 0.8) * (b1 - a1) + rng.normal(0, 0.7, 2)
        f = rng.normal(0, 100, 2)
        u, v = b1 - a1, b1 - b0
        if abs(u[0] * v[1] - u[1] * v[0]) > 0.2 * np.linalg.norm(u) * np.linalg.norm(v):
            return a0, a1, b0, b1, q, f


@pytest.mark.parametrize("seed", range(40))
def test_virtual_work(seed):
    """T dtheta + F . dq = 0 for a small crank rotation of the rigid four-bar (central difference).

    Error budget of dq at h = 1e-6, relative to |T| + |F| |dq|: truncation h^2 |d3q/dtheta3| / 6,
    ~1e-12; round-off of the re-assembly, about eps |x| / (h sin) with |x| <= ~6 the coordinates
    and sin >= 0.2 the coupler-follower sine of _random_mechanism: up to ~7e-9 (the worst of 2000
    seeds is 9.8e-9, round-off dominated: it grows as h shrinks). These 40 seeds reach 1.2e-9."""
    a0, a1, b0, b1, q, f = _random_mechanism(np.random.default_rng(seed))
    h = 1e-6
    dq = (_moved(a0, a1, b0, b1, q, h) - _moved(a0, a1, b0, b1, q, -h)) / (2 * h)
    T = static_loads(a0, a1, b0, b1, q, f).torque
    assert T * 1.0 + f @ dq == pytest.approx(0.0, abs=1e-8 * (abs(T) + np.linalg.norm(f) * np.linalg.norm(dq)))


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 10**6))
def test_equilibrium_of_each_body(seed):
    """Coupler: F + follower force + crank pin force = 0 with zero moment; crank: moment about a0."""
    a0, a1, b0, b1, q, f = _random_mechanism(np.random.default_rng(seed))
    s = static_loads(a0, a1, b0, b1, q, f)
    cross = lambda u, v: u[0] * v[1] - u[1] * v[0]  # noqa: E731
    S = s.k * (b1 - b0)                 # follower on coupler
    P = -s.crank_load                   # crank on coupler
    scale = np.linalg.norm(f) * 10
    assert np.allclose(P + S + f, 0, atol=1e-9 * scale)
    assert cross(b1 - a1, S) + cross(q - a1, f) == pytest.approx(0, abs=1e-9 * scale)
    assert cross(a1 - a0, s.crank_load) + s.torque == pytest.approx(0, abs=1e-9 * scale)
    assert s.follower_force == pytest.approx(s.k * np.linalg.norm(b1 - b0))
    assert abs(s.crank_transverse_load) == pytest.approx(abs(s.torque) / np.linalg.norm(a1 - a0))


def test_compression_is_positive():
    """A vertical follower directly under the load, the crank unloaded: the follower is compressed."""
    a0, a1 = np.array([0.0, 0.0]), np.array([0.0, 1.0])
    b0, b1 = np.array([3.0, 0.0]), np.array([3.0, 1.0])
    s = static_loads(a0, a1, b0, b1, q=b1, force=[0.0, -50.0])
    assert s.follower_force == pytest.approx(50.0)
    assert s.follower_in_compression
    assert s.torque == pytest.approx(0.0, abs=1e-12)
    t = static_loads(a0, a1, b0, b1, q=b1, force=[0.0, 50.0])
    assert t.follower_force == pytest.approx(-50.0) and not t.follower_in_compression


def test_torque_sign_is_counter_clockwise_positive():
    """Load hanging at the crank tip of a horizontal crank: the drive must hold it with a CCW torque."""
    a0, a1 = np.array([0.0, 0.0]), np.array([1.0, 0.0])
    b0, b1 = np.array([4.0, 0.0]), np.array([4.0, 2.0])
    s = static_loads(a0, a1, b0, b1, q=a1, force=[0.0, -10.0])
    assert s.torque == pytest.approx(10.0)      # the load would turn the crank clockwise


def test_broadcasting_over_poses():
    rng = np.random.default_rng(3)
    mechs = [_random_mechanism(rng) for _ in range(5)]
    stacked = [np.array([m[i] for m in mechs]) for i in range(6)]
    s = static_loads(*stacked)
    assert s.torque.shape == (5,) and s.crank_load.shape == (5, 2)
    for i, m in enumerate(mechs):
        assert s.torque[i] == pytest.approx(float(static_loads(*m).torque))


def test_lockup_is_reported():
    """a1 = (1, 0), b1 = (4, 2), b0 = (7, 4) are collinear: eqs 15-17 are singular there."""
    with pytest.raises(LockupError, match="lock-up"):
        static_loads([0, 0], [1, 0], [7, 4], [4, 2], q=[2, 2], force=[0, -1])
    near = static_loads([0, 0], [1, 0], [7, 4.01], [4, 2], q=[2, 2], force=[0, -1])
    assert np.isfinite(near.torque)


@pytest.mark.parametrize("kwargs,match", [
    ({"a0": [0, 0, 0]}, "a0 must have shape"),
    ({"q": [np.nan, 0]}, "q must be finite"),
    ({"force": "abc"}, "force must be numeric"),
    ({"a1": [0, 0]}, "crank a0-a1 has zero length"),
])
def test_bad_input(kwargs, match):
    base = dict(a0=[0, 0], a1=[1, 1], b0=[4, 0], b1=[4, 2], q=[2, 2], force=[0, -1])
    base.update(kwargs)
    with pytest.raises(ValueError, match=match):
        static_loads(**base)


# --- the one limit check: utilisation = value / limit, exceeded above 1 ------------------------

def _paper_pose():
    from fourbar.examples import paper_example
    ex = paper_example()
    a0, a1, b0, b1 = ex.design_vector().reshape(4, 2)
    return ex, a0, a1, b0, b1, ex.points[0, 1]


@pytest.mark.parametrize("u_torque, u_defl", [(1.2, 0.9), (0.95, 1.1), (1.01, 1.49)])
def test_limit_check_flags_utilisations_just_above_one(u_torque, u_defl):
    """Limits set to value / u from eqs 17, 22, 24 evaluated here: the check reports u (to the
    round-off of a few flops, ~1e-15 relative) and flags exactly the limits with u > 1."""
    from fourbar.model.elastic import cantilever_deflection, euler_critical_load
    from fourbar.model.limits import check_limits
    ex, a0, a1, b0, b1, q = _paper_pose()
    lc = ex.load_case
    s = static_loads(a0, a1, b0, b1, q, lc.force)
    Lc, Lf = np.hypot(*(a1 - a0)), np.hypot(*(b1 - b0))
    delta = abs(float(cantilever_deflection(float(s.crank_transverse_load), Lc, lc.crank.E, lc.crank.second_moment)))
    lc2 = lc.replace(tau_max=abs(float(s.torque)) / u_torque, delta_max=delta / u_defl)
    chk = check_limits(a0, a1[None], b0, b1[None], q[None], lc2)
    np.testing.assert_allclose(chk.torque.utilisation, [u_torque], rtol=1e-12)
    np.testing.assert_allclose(chk.deflection.utilisation, [u_defl], rtol=1e-12)
    p_cr = float(euler_critical_load(lc.follower.E, lc.follower.second_moment, Lf))
    np.testing.assert_allclose(chk.buckling.utilisation, [max(float(s.follower_force), 0.0) / p_cr], rtol=1e-12)
    assert chk.buckling.utilisation[0] < 1
    expected = tuple(n for n, u in (("torque", u_torque), ("deflection", u_defl)) if u > 1)
    assert chk.violated == expected and chk.ok is False
    assert chk.torque.exceeded_poses == ([1] if u_torque > 1 else [])


def test_limit_check_passes_just_below_one():
    from fourbar.model.limits import check_limits
    ex, a0, a1, b0, b1, q = _paper_pose()
    s = static_loads(a0, a1, b0, b1, q, ex.load_case.force)
    lc2 = ex.load_case.replace(tau_max=abs(float(s.torque)) / 0.999, delta_max=1.0)
    chk = check_limits(a0, a1[None], b0, b1[None], q[None], lc2)
    assert chk.ok and chk.violated == () and 0.998 < chk.torque.utilisation[0] < 1


def test_utilisation_from_the_solver_margins_equals_the_limit_check():
    """Two implementations: the solver's smooth margins (1 - u^2, 1 - u) converted back, and
    value / limit. A load case with different E and diameter for crank and follower (a swapped
    section changes the buckling and deflection columns)."""
    from fourbar.model.elastic import LoadCase, RoundRod
    from fourbar.model.limits import check_limits, utilisation_from_margins
    from fourbar.synthesis import kernels
    ex, a0, a1, b0, b1, _ = _paper_pose()
    D = fourbar.rigid_displacements(ex.points)
    q = ex.points[:, 1]
    lc = LoadCase(force=[200.0, -1000.0], tau_max=1500.0, delta_max=0.004,
                  crank=RoundRod(1.0e7, 0.7), follower=RoundRod(3.0e7, 0.2))
    X = np.concatenate([a0, a1, b0, b1])
    u = utilisation_from_margins(kernels.constraint_margins(X, D, q, lc))
    A1 = np.einsum("nij,j->ni", D, np.append(a1, 1.0))[:, :2]
    B1 = np.einsum("nij,j->ni", D, np.append(b1, 1.0))[:, :2]
    chk = check_limits(a0, A1, b0, B1, q, lc)
    compressed = chk.buckling.value > 0
    # margins are 1 - u^2: u = sqrt(1 - m) loses ~eps / u^2 relative; 1e-10 is far above it
    np.testing.assert_allclose(u[:, 0], chk.torque.utilisation, rtol=1e-10)
    np.testing.assert_allclose(u[:, 2], chk.deflection.utilisation, rtol=1e-10)
    np.testing.assert_allclose(u[compressed, 1], chk.buckling.utilisation[compressed], rtol=1e-10)
    assert compressed.any() and np.ptp(chk.torque.utilisation) > 0.1


@pytest.mark.parametrize("excess, exceeded", [(2e-13, False), (4e-9, False), (1e-6, True)])
def test_an_active_limit_within_the_solvers_tolerance_holds(excess, exceeded):
    """The syntheses accept margins 1 - u^2 >= -1e-8, so an active torque limit may end at
    u = 1 + 5e-9: the limit check counts it as held (UTILISATION_TOL), a real excess not."""
    from fourbar.model.limits import UTILISATION_TOL, check_limits
    from fourbar.synthesis.scaled import FEASIBILITY_TOL
    ex, a0, a1, b0, b1, q = _paper_pose()
    s = static_loads(a0, a1, b0, b1, q, ex.load_case.force)
    lc2 = ex.load_case.replace(tau_max=abs(float(s.torque)) / (1 + excess), delta_max=1.0)
    chk = check_limits(a0, a1[None], b0, b1[None], q[None], lc2)
    margin = 1 - chk.torque.utilisation[0] ** 2            # the solvers' margin of eq 18
    assert (margin >= -FEASIBILITY_TOL) == (not exceeded) and UTILISATION_TOL == FEASIBILITY_TOL
    assert chk.ok is (not exceeded) and chk.torque.exceeded_poses == ([1] if exceeded else [])
