"""Section properties, eqs 19 and 22, Johnson's formula, load cases, poses and eq 3."""
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

import fourbar
from fourbar import poses


def test_closed_forms():
    d, E, L, P = 0.75, 29e6, 2.0, 150.0
    I = fourbar.solid_round_second_moment(d)
    assert I == pytest.approx(np.pi * d**4 / 64)
    assert fourbar.solid_round_area(d) == pytest.approx(np.pi * d**2 / 4)
    assert fourbar.cantilever_deflection(P, L, E, I) == pytest.approx(P * L**3 / (3 * E * I))
    assert fourbar.euler_critical_load(E, I, L) == pytest.approx(np.pi**2 * E * I / L**2)


def test_paper_follower_critical_load_is_not_1464():
    """Eq 19 with the paper's follower (3/16 in, 3.8685 in, 29e6 psi) gives about 1160 lbf."""
    I = fourbar.solid_round_second_moment(0.1875)
    assert fourbar.euler_critical_load(29e6, I, 3.8685) == pytest.approx(1160.3, abs=0.1)


@settings(max_examples=50, deadline=None)
@given(st.floats(1e6, 1e8), st.floats(0.05, 2.0), st.floats(1e7, 1e9))
def test_johnson_meets_euler_tangentially_at_the_limit(E, d, sy):
    A, I = fourbar.solid_round_area(d), fourbar.solid_round_second_moment(d)
    r = np.sqrt(I / A)
    L = fourbar.johnson_slenderness_limit(E, sy) * r
    pe, pj = fourbar.euler_critical_load(E, I, L), fourbar.johnson_critical_load(E, I, A, L, sy)
    assert pj == pytest.approx(pe, rel=1e-9)
    assert pj == pytest.approx(A * sy / 2, rel=1e-9)
    h = 1e-6 * L      # same slope: d/dL of both agree
    se = (fourbar.euler_critical_load(E, I, L + h) - fourbar.euler_critical_load(E, I, L - h)) / (2 * h)
    sj = (fourbar.johnson_critical_load(E, I, A, L + h, sy) - fourbar.johnson_critical_load(E, I, A, L - h, sy)) / (2 * h)
    assert sj == pytest.approx(se, rel=1e-5)
    assert fourbar.critical_load(E, I, A, 0.5 * L, sy) < fourbar.euler_critical_load(E, I, 0.5 * L)


@pytest.mark.parametrize("func,args,name", [
    (fourbar.euler_critical_load, (-1, 1, 1), "E"),
    (fourbar.euler_critical_load, (1, 1, 0), "L"),
    (fourbar.cantilever_deflection, (1, 1, 1, np.inf), "I"),
    (fourbar.solid_round_area, (0.0,), "d"),
])
def test_bad_elastic_input(func, args, name):
    with pytest.raises(ValueError, match=f"^{name} must"):
        func(*args)


def test_load_case_validation_and_replace():
    rod = fourbar.RoundRod(29e6, 0.75)
    lc = fourbar.LoadCase(force=[0, -1000], tau_max=2200, delta_max=0.013, crank=rod,
                          follower=fourbar.RoundRod(29e6, 0.1875))
    assert lc.replace(E=10e6).crank.E == 10e6 and lc.replace(E=10e6).follower.diameter == 0.1875
    assert lc.replace(follower_diameter=0.3).follower.diameter == 0.3
    with pytest.raises(ValueError, match="tau_max must be positive"):
        lc.replace(tau_max=0)
    with pytest.raises(ValueError, match="diameter must be positive"):
        fourbar.RoundRod(29e6, -1)
    with pytest.raises(ValueError, match="force must"):
        fourbar.LoadCase(force=[0, 1, 2], tau_max=1, delta_max=1, crank=rod, follower=rod)


def _rigid_poses(rng, n=5):
    local = rng.normal(0, 1, (3, 2))
    th = rng.uniform(-np.pi, np.pi, n)
    xy = rng.normal(0, 5, (n, 2))
    return poses.points_from_xytheta(xy[:, 0], xy[:, 1], th, local), th, xy, local


@settings(max_examples=30, deadline=None)
@given(st.integers(0, 10**6))
def test_displacement_matrices_map_pose_one_to_pose_j(seed):
    pts, th, xy, local = _rigid_poses(np.random.default_rng(seed))
    D = fourbar.displacement_matrices(pts)
    hom1 = np.vstack([pts[0].T, np.ones(3)])
    for j in range(len(pts)):
        np.testing.assert_allclose((D[j] @ hom1)[:2].T, pts[j], atol=1e-9)
    np.testing.assert_allclose(D[0], np.eye(3), atol=1e-12)
    assert fourbar.rigidity_defect(D).max() < 1e-9      # exact data: rigid motions
    np.testing.assert_allclose(fourbar.rigid_displacements(pts), D, atol=1e-9)


def test_rounded_paper_poses_are_not_rigid():
    from fourbar.examples import paper_example
    D = fourbar.displacement_matrices(paper_example().points)
    defect = fourbar.rigidity_defect(D)
    assert defect[0] == pytest.approx(0, abs=1e-12) and defect[1:].max() > 1e-3
    R = fourbar.rigid_displacements(paper_example().points)
    assert fourbar.rigidity_defect(R).max() < 1e-12


@pytest.mark.parametrize("pts,match", [
    (np.zeros((2, 3)), "shape"),
    ([[[0, 0], [1, 1], [2, 2]]], "collinear"),
    ([[[0, 0], [1, np.nan], [2, 0]]], "finite"),
])
def test_bad_points(pts, match):
    with pytest.raises(ValueError, match=match):
        fourbar.displacement_matrices(pts)
