"""Tests of fourbar.burmester: exact (Burmester / Suh-Radcliffe) dyad synthesis for 2-5 poses.

The prescribed poses come from a known four-bar moved by an independent position analysis here
(circle intersection at given crank angles, one assembly branch, coupler points carried rigidly),
so both of its dyads must be among the exact solutions.
"""
import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from fourbar.burmester import (center_point_cubic, center_point_curve, circle_point_for,
                               dyad_for_center, dyad_residuals, exact_dyads)


# ----------------------------------------------------------------------------- test-side model
def _cross(u, v):
    return u[0] * v[1] - u[1] * v[0]


def _rot(phi):
    return np.array([[np.cos(phi), -np.sin(phi)], [np.sin(phi), np.cos(phi)]])


def fourbar_poses(a0, a1, b0, b1, pqr, crank_steps):
    """Coupler points p, q, r of a four-bar at crank angles theta_1 + step (one assembly branch)."""
    a0, a1, b0, b1, pqr = (np.asarray(v, dtype=float) for v in (a0, a1, b0, b1, pqr))
    crank, coupler, follower = (np.linalg.norm(v) for v in (a1 - a0, b1 - a1, b1 - b0))
    theta1 = np.arctan2(*(a1 - a0)[::-1])
    branch = np.sign(_cross(b0 - a1, b1 - a1))
    poses = []
    for step in crank_steps:
        a = a0 + crank * np.array([np.cos(theta1 + step), np.sin(theta1 + step)])
        d = np.linalg.norm(b0 - a)
        x = (d ** 2 + coupler ** 2 - follower ** 2) / (2 * d)
        y = np.sqrt(coupler ** 2 - x ** 2)                 # NaN if the linkage cannot assemble
        e = (b0 - a) / d
        b = a + x * e + branch * y * np.array([-e[1], e[0]])
        assert np.sign(_cross(b0 - a, b - a)) == branch
        phi = np.arctan2(*(b - a)[::-1]) - np.arctan2(*(b1 - a1)[::-1])
        poses.append(a + (pqr - a1) @ _rot(phi).T)
    return np.array(poses)


def constant_length_defect(points, a0, a1):
    """|D_j a1 - a0|^2 - |a1 - a0|^2 with D_j = P_j inv(P_1) computed here (eq 3)."""
    P = np.concatenate([np.swapaxes(points, 1, 2), np.ones((len(points), 1, 3))], axis=1)
    D = P @ np.linalg.inv(P[0])
    a1j = D[1:, :2, :2] @ a1 + D[1:, :2, 2]
    return np.sum((a1j - a0) ** 2, axis=-1) - np.sum((a1 - a0) ** 2)


def dyad_error(solutions, a0, a1):
    """Distance from (a0, a1) to the nearest returned dyad (inf if there is none)."""
    target = np.concatenate([a0, a1])
    return min((np.linalg.norm(np.concatenate(s) - target) for s in solutions), default=np.inf)


# A Grashof crank-rocker: ground |b0 - a0| = 4.01, crank 1, coupler ~3.05, follower ~2.72.
A0, A1 = np.array([0.0, 0.0]), np.array([np.cos(1.0), np.sin(1.0)])
B0, B1 = np.array([4.0, 0.3]), np.array([3.2, 2.9])
PQR = np.array([[1.0, 3.0], [2.0, 3.5], [1.5, 4.2]])
STEPS = [0.0, 0.3, 0.6, 0.9, 1.2]
POSES = fourbar_poses(A0, A1, B0, B1, PQR, STEPS)


def test_test_model_is_a_rigid_four_bar():
    for pose in POSES:                                     # coupler triangle keeps its shape
        np.testing.assert_allclose(np.linalg.norm(pose[1] - pose[0]), np.linalg.norm(PQR[1] - PQR[0]))
        np.testing.assert_allclose(np.linalg.norm(pose[2] - pose[1]), np.linalg.norm(PQR[2] - PQR[1]))
    for a0, a1 in ((A0, A1), (B0, B1)):
        assert np.abs(constant_length_defect(POSES, a0, a1)).max() < 1e-12


# ----------------------------------------------------------------------------- 5 poses
def test_exact_dyads_recovers_both_dyads_of_the_four_bar():
    sols = exact_dyads(POSES)
    assert len(sols) in (2, 4)
    assert dyad_error(sols, A0, A1) < 1e-6
    assert dyad_error(sols, B0, B1) < 1e-6


def test_every_exact_dyad_keeps_its_length_in_all_poses():
    sols = exact_dyads(POSES)
    for a0, a1 in sols:
        assert a0.shape == a1.shape == (2,)
        g = constant_length_defect(POSES, a0, a1)
        assert np.abs(g).max() <= 1e-9 * np.sum((a1 - a0) ** 2)
        np.testing.assert_allclose(dyad_residuals(POSES, a0, a1), g, atol=1e-9 * np.sum((a1 - a0) ** 2))
    assert len({tuple(np.round(np.concatenate(s), 6)) for s in sols}) == len(sols)   # no duplicates


def test_exact_dyads_are_similarity_covariant():
    R, s, t = _rot(0.7), 37.5, np.array([-120.0, 45.0])
    moved = s * POSES @ R.T + t
    sols, msols = exact_dyads(POSES), exact_dyads(moved)
    assert len(msols) == len(sols)
    for a0, a1 in sols:
        assert dyad_error(msols, s * R @ a0 + t, s * R @ a1 + t) < 1e-6 * s


def test_exact_dyads_on_rounded_data_stay_near_the_true_dyads():
    steps = [0.0, 0.6, 1.3, 2.0, 2.8]                      # well-spread poses
    exact = fourbar_poses(A0, A1, B0, B1, PQR, steps)
    rounded = np.round(exact, 4)                           # the paper's four decimals
    sols = exact_dyads(rounded)
    assert dyad_error(sols, A0, A1) < 1e-2
    assert dyad_error(sols, B0, B1) < 1e-2


def test_exact_dyads_rejects_degenerate_pose_sets():
    translations = np.array([PQR + [0.5 * j, 0.1 * j * j] for j in range(5)])
    with pytest.raises(ValueError, match="points"):
        exact_dyads(translations)
    duplicate = POSES[[0, 1, 1, 3, 4]]
    with pytest.raises(ValueError, match="points"):
        exact_dyads(duplicate)
    common_pole = np.array([PQR @ _rot(a).T for a in (0.0, 0.2, 0.5, 0.7, 1.1)])
    with pytest.raises(ValueError, match="points"):
        exact_dyads(common_pole)


# ----------------------------------------------------------------------------- 4 poses
def test_center_point_cubic_vanishes_at_both_fixed_pivots_and_the_poles():
    four = POSES[:4]
    rng = np.random.default_rng(0)
    typical = np.median(np.abs(center_point_cubic(four, rng.uniform(-5, 8, (200, 2)))))
    for a0 in (A0, B0):
        assert abs(center_point_cubic(four, a0)) < 1e-10 * typical
    P = np.concatenate([np.swapaxes(four, 1, 2), np.ones((4, 1, 3))], axis=1)
    D = P @ np.linalg.inv(P[0])
    for j in (1, 2, 3):                                    # poles P_1j lie on the curve
        pole = np.linalg.solve(np.eye(2) - D[j, :2, :2], D[j, :2, 2])
        assert abs(center_point_cubic(four, pole)) < 1e-10 * typical


def test_circle_point_for_the_fixed_pivots_is_the_moving_pivot():
    four = POSES[:4]
    np.testing.assert_allclose(circle_point_for(four, A0), A1, atol=1e-9)
    np.testing.assert_allclose(circle_point_for(four, B0), B1, atol=1e-9)
    np.testing.assert_allclose(circle_point_for(four, np.stack([A0, B0])), np.stack([A1, B1]), atol=1e-9)


def test_center_point_curve_samples_are_exact_dyads_and_pass_the_pivots():
    four = POSES[:4]
    centers, circles = center_point_curve(four, n=721)
    assert centers.shape == circles.shape == (2 * 721 + 1, 2)
    ok = np.all(np.isfinite(centers), axis=1) & np.all(np.isfinite(circles), axis=1)
    assert ok.sum() > 500
    for a0, a1 in zip(centers[ok], circles[ok]):
        g = constant_length_defect(four, a0, a1)
        assert np.abs(g).max() <= 1e-9 * (np.sum((a1 - a0) ** 2) + 1.0)
    for a0, a1 in ((A0, A1), (B0, B1)):                    # the curve passes close to the pivots
        i = np.argmin(np.linalg.norm(centers[ok] - a0, axis=1))
        assert np.linalg.norm(centers[ok][i] - a0) < 0.05
        assert np.linalg.norm(circles[ok][i] - a1) < 0.2


def test_center_point_curve_rejects_degenerate_and_wrong_pose_counts():
    with pytest.raises(ValueError, match="points"):
        center_point_curve(np.array([PQR + [0.5 * j, 0.1 * j * j] for j in range(4)]))
    with pytest.raises(ValueError, match="points"):
        center_point_curve(POSES[[0, 1, 1, 3]])
    with pytest.raises(ValueError, match="points"):
        center_point_curve(POSES)
    with pytest.raises(ValueError, match="points"):
        center_point_cubic(POSES[:3], A0)


# ----------------------------------------------------------------------------- 3 and 2 poses
def test_dyad_for_center_three_poses_recovers_the_moving_pivots():
    three = POSES[[0, 2, 4]]
    for a0, a1 in ((A0, A1), (B0, B1)):
        got0, got1 = dyad_for_center(three, a0)
        np.testing.assert_allclose(got0, a0)
        np.testing.assert_allclose(got1, a1, atol=1e-9)


def test_dyad_for_center_three_poses_any_center_gives_a_dyad():
    three = POSES[:3]
    for a0 in np.random.default_rng(1).uniform(-6, 6, (20, 2)):
        _, a1 = dyad_for_center(three, a0)
        g = constant_length_defect(three, a0, a1)
        assert np.abs(g).max() <= 1e-9 * (np.sum((a1 - a0) ** 2) + 1.0)


def test_two_poses_give_the_solution_nearest_to_near():
    two = POSES[:2]
    a0, near = np.array([1.0, -2.0]), np.array([3.0, 1.0])
    a1 = circle_point_for(two, a0, near=near)
    assert abs(constant_length_defect(two, a0, a1)[0]) < 1e-9 * np.sum((a1 - a0) ** 2)
    # g is linear in a1 for a rigid displacement: the solutions form a line normal to grad g.
    grad = np.array([constant_length_defect(two, a0, a1 + e)[0] for e in np.eye(2)])
    grad -= constant_length_defect(two, a0, a1)[0]
    assert abs(_cross(grad, a1 - near)) < 1e-9 * np.linalg.norm(grad) * (1 + np.linalg.norm(a1 - near))
    _, a1_default = dyad_for_center(two, a0)                # default: near the pose-1 coupler points
    assert abs(constant_length_defect(two, a0, a1_default)[0]) < 1e-9 * np.sum((a1_default - a0) ** 2)


# ----------------------------------------------------------------------------- bad input
@pytest.mark.parametrize("bad, words", [
    (np.zeros((5, 3)), "shape"),
    (np.zeros((5, 2, 2)), "shape"),
    (POSES[:1], "at least 2"),
    (np.concatenate([POSES, POSES[:1] + 1.0]), "fourbar.synthesize"),
    (np.where(np.arange(30).reshape(5, 3, 2) == 7, np.nan, POSES), "finite"),
    (np.where(np.arange(30).reshape(5, 3, 2) == 7, np.inf, POSES), "finite"),
    (np.concatenate([POSES[:4], [[[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]]]]), "collinear"),
    ("not points", ""),
])
def test_bad_points_raise_value_error_naming_points(bad, words):
    for call in (exact_dyads, lambda p: dyad_for_center(p, A0), lambda p: circle_point_for(p, A0)):
        with pytest.raises(ValueError, match="points") as info:
            call(bad)
        assert words in str(info.value)


def test_exact_dyads_needs_exactly_five_poses():
    with pytest.raises(ValueError, match="points"):
        exact_dyads(POSES[:4])


def test_bad_center_point_raises():
    with pytest.raises(ValueError, match="a0"):
        dyad_for_center(POSES[:3], [np.nan, 0.0])
    with pytest.raises(ValueError, match="a0"):
        dyad_for_center(POSES[:3], [1.0, 2.0, 3.0])


# ----------------------------------------------------------------------------- properties
@st.composite
def crank_rockers(draw):
    """A random Grashof crank-rocker (crank shortest) in a random frame, with 5 spread poses."""
    fl = st.floats
    crank = 1.0
    coupler, follower, ground = (draw(fl(2.0, 4.0)) for _ in range(3))
    longest = max(coupler, follower, ground)
    assume(crank + longest <= coupler + follower + ground - longest - 0.2)
    gang, th = draw(fl(0, 2 * np.pi)), draw(fl(0, 2 * np.pi))
    a0, b0 = np.zeros(2), ground * np.array([np.cos(gang), np.sin(gang)])
    a1 = np.array([np.cos(th), np.sin(th)])
    d = np.linalg.norm(b0 - a1)
    x = (d ** 2 + coupler ** 2 - follower ** 2) / (2 * d)
    e = (b0 - a1) / d
    b1 = a1 + x * e + draw(st.sampled_from([-1, 1])) * np.sqrt(coupler ** 2 - x ** 2) * np.array([-e[1], e[0]])
    pqr = a1 + np.array([[draw(fl(-3, 3)) for _ in range(2)] for _ in range(3)])
    assume(abs(_cross(pqr[1] - pqr[0], pqr[2] - pqr[0])) > 0.3)
    steps = np.cumsum([0.0] + [draw(fl(0.25, 1.0)) for _ in range(4)]) * draw(st.sampled_from([-1, 1]))
    scale, shift, turn = 10 ** draw(fl(-2, 3)), np.array([draw(fl(-100, 100)) for _ in range(2)]), draw(fl(-3, 3))
    frame = lambda v: scale * (np.asarray(v) @ _rot(turn).T) + scale * shift
    poses = frame(fourbar_poses(a0, a1, b0, b1, pqr, steps))
    return poses, [frame(v) for v in (a0, a1, b0, b1)], scale


@settings(max_examples=60, deadline=None, database=None,
          suppress_health_check=[HealthCheck.filter_too_much, HealthCheck.too_slow])
@given(crank_rockers())
def test_property_random_four_bars_are_recovered(case):
    poses, (a0, a1, b0, b1), scale = case
    sols = exact_dyads(poses)
    assert len(sols) in (2, 4)
    assert dyad_error(sols, a0, a1) < 1e-6 * scale
    assert dyad_error(sols, b0, b1) < 1e-6 * scale
    for c0, c1 in sols:
        g = constant_length_defect(poses, c0, c1)
        assert np.abs(g).max() <= 1e-9 * (np.sum((c1 - c0) ** 2) + scale ** 2)
    np.testing.assert_allclose(circle_point_for(poses[:4], a0), a1, atol=1e-6 * scale)
    np.testing.assert_allclose(dyad_for_center(poses[:3], b0)[1], b1, atol=1e-6 * scale)
