"""Deflection-compensated synthesis (fourbar.synthesize(..., compensate_deflection=True)).

The compensated residuals (fourbar/symbolic/compensation.py) use the crank-tip deflection and the
follower's elongation of the revolute model of fourbar.fea (eqs 4-8, rigid coupler); here they are
checked against fea.deflect itself, against central differences, against eq 26 at zero force, on a
planted problem (the compensated design reaches the poses loaded), for unit and frame invariance
and for bad input.
"""
import numpy as np
import pytest

import fourbar
from fourbar.model.elastic import LoadCase, RoundRod
from fourbar.model.fea import deflect
from fourbar.model.poses import choose_displacements, pose_size
from fourbar.model.reach import PoseError, pose_error
from fourbar.studies.integrated import integrated_synthesis
from fourbar.synthesis import compensation
from fourbar.synthesis.result import SynthesisResult
import fourbar.synthesis.compensation_kernels as ck
import fourbar.synthesis.kernels as kernels

from oracles import scan_pose_error
from test_invariance import back, moved, scaled_load_case, _rot

# The plant: a crank-rocker in mm (benchmarks/problems/planted.json's pivots), five poses.
PLANT = fourbar.FourBar((0, 0), (40, 60), (240, 10), (220, 160), coupler_points=[(100, 160), (130, 200), (170, 170)])
POINTS = np.asarray(PLANT.assemble(np.radians(56.31 + np.array([0, 40, 80, 130, 190]))).points, float)
# 100 N at q, at 150 deg: the follower is in tension in every pose (no buckling limit acts); a stiff
# steel crank and a thin polymer follower (E 3 GPa, 1.5 mm), whose elongation of ~2.5 mm the crank
# angle cannot take up. Torque and deflection limits loose: no limit matters.
FORCE = 100.0 * np.array([np.cos(np.radians(150)), np.sin(np.radians(150))])
LC = LoadCase(force=FORCE, tau_max=1e9, delta_max=1e9, crank=RoundRod(2e5, 10.0), follower=RoundRod(3e3, 1.5))


@pytest.fixture(scope="module")
def designs():
    return fourbar.synthesize(POINTS, LC), fourbar.synthesize(POINTS, LC, compensate_deflection=True)


def _perp(v):
    return np.stack([-v[..., 1], v[..., 0]], -1)


def test_link_deflections_match_fea_deflect():
    """delta_a and Delta L give the coupler's motion of fea.deflect (revolute, rigid coupler) to
    rounding: the crank tip moves by delta_a, the follower lengthens by Delta L, and the rigid
    coupler's points move by delta_a + w perp(x - a1) with w fixed by the follower's elongation."""
    rng = np.random.default_rng(7)
    lc = LoadCase(force=(30.0, -50.0), tau_max=1.0, delta_max=1.0, crank=RoundRod(2e5, 3.0),
                  follower=RoundRod(7e4, 2.5))
    for _ in range(20):
        a0, a1, b0, b1, q = rng.normal(0, 50, (5, 2))
        pts = np.array([a1, q, b1, q + rng.normal(0, 20, 2)])
        d = compensation.link_deflections(a0, a1, b0, b1, q, lc)
        fe = deflect(a0, a1, b0, b1, q, lc.force, lc.crank, lc.follower, coupler_points=pts)
        scale = np.abs(fe.coupler_points - pts).max()
        e_f = (b1 - b0) / np.linalg.norm(b1 - b0)
        w = (d[2] - d[:2] @ e_f) / (_perp(b1 - a1) @ e_f)
        mine = pts + d[:2] + w * _perp(pts - a1)
        assert np.abs(mine - fe.coupler_points).max() <= 1e-9 * scale
        assert np.abs(fe.nodes["a1"][:2] - d[:2]).max() <= 1e-9 * scale
        assert abs((fe.nodes["b1"][:2] - fe.nodes["b0"][:2]) @ e_f - d[2]) <= 1e-9 * scale
        assert scale > 1e-3                      # the configurations deflect measurably


def _problem(rng):
    D, _ = choose_displacements(POINTS, "auto")
    X = np.concatenate([PLANT.a0, PLANT.a1, PLANT.b0, PLANT.b1]) + rng.normal(0, 5, 8)
    return X, D, POINTS[:, 1]


def test_gradient_vs_central_differences():
    """The generated gradient against central differences with the step h = 1e-4 mm: the central
    difference errs by h^2/6 |f'''| (truncation) plus ~ eps |f| / h (round-off); |f'''| <= K f_s / l^3
    with f_s = |f| + l |grad f| the objective's scale, l = 10 mm (pivots >= 40 mm apart) and K = 100."""
    rng = np.random.default_rng(3)
    h, l = 1e-4, 10.0
    for _ in range(10):
        X, D, q = _problem(rng)
        f = compensation.compensated_objective(X, D, q, LC)
        g = compensation.compensated_objective_gradient(X, D, q, LC)
        fd = np.array([(compensation.compensated_objective(X + h * e, D, q, LC)
                        - compensation.compensated_objective(X - h * e, D, q, LC)) / (2 * h) for e in np.eye(8)])
        fs = abs(f) + l * np.abs(g).max()
        tol = 100 * h**2 * fs / (6 * l**3) + 10 * np.finfo(float).eps * abs(f) / h
        np.testing.assert_allclose(g, fd, rtol=0, atol=tol)
        assert np.abs(g).max() > 1e3 * tol       # the test can fail
        # and it differs from eq 26's gradient (the deflections matter)
        assert np.abs(g - kernels.objective_gradient(X, D)).max() > 1e3 * tol


@pytest.mark.parametrize("how", ["zero force", "rigid sections"])
def test_no_deflection_is_objective_26(how):
    rng = np.random.default_rng(5)
    lc = LC.replace(force=(0.0, 0.0)) if how == "zero force" else LC.replace(E=1e30)
    for _ in range(5):
        X, D, q = _problem(rng)
        f26, g26 = kernels.objective(X, D), kernels.objective_gradient(X, D)
        np.testing.assert_allclose(compensation.compensated_objective(X, D, q, lc), f26, rtol=1e-12)
        np.testing.assert_allclose(compensation.compensated_objective_gradient(X, D, q, lc), g26, rtol=1e-12,
                                   atol=1e-12 * np.abs(g26).max())
        np.testing.assert_allclose(compensation.compensated_residuals(X, D, q, lc),
                                   kernels.constant_length_residuals(X, D), rtol=1e-12, atol=1e-9)


def test_compensated_design_reaches_the_poses_loaded(designs):
    """The planted problem: the rigid design (the plant) misses the poses loaded by ~1 % of their
    size; the compensated one reaches them loaded at least 5 times better (same definition:
    pose_error with the load case, crank angles refitted to the deflected coupler)."""
    rigid, comp = designs
    size = pose_size(POINTS)
    assert rigid.success and comp.success and comp.compensated and not rigid.compensated
    np.testing.assert_allclose(rigid.x, np.concatenate([PLANT.a0, PLANT.a1, PLANT.b0, PLANT.b1]), atol=1e-3)
    r_loaded, c_loaded = rigid.worst_loaded_pose_error, comp.worst_loaded_pose_error
    assert r_loaded > 5e-3 * size                          # clearly large: the load matters
    assert c_loaded <= 0.2 * r_loaded
    for res in designs:                                    # the one definition, recomputed by hand
        fb = res.unloaded
        pe = pose_error(fb, POINTS, LC, elastic_angles="refit", coupler_points=fb.coupler_points)
        assert pe.worst_elastic == pytest.approx(res.worst_loaded_pose_error, rel=1e-9)
    # the compensated design's unloaded mechanism misses the poses rigidly by about the deflection
    assert comp.worst_pose_error > 0.5 * r_loaded
    # its rigid pose error, by an independent position analysis of the unloaded mechanism
    fb = comp.unloaded
    mech = {"a0": fb.a0, "a1": fb.a1, "b0": fb.b0, "b1": fb.b1}
    scan = scan_pose_error(mech, np.concatenate([fb.coupler_points[None], POINTS[1:]]))
    # pose_error fits the crank angle by least squares, the scan minimizes the largest distance: the
    # scan's is the smaller, by at most sqrt(3) (three points), each up to the scan's resolution
    res = (fb.link_lengths["crank"] + np.abs(fb.coupler_points - fb.a1).max() * 2) * np.pi / 40000
    ls = np.max(comp.pose_error.max_distance[1:])
    assert scan[1:].max() - res <= ls <= np.sqrt(3) * (scan[1:].max() + res)
    assert "compensated design" in comp.summary() and "loaded" in rigid.summary()


def test_unloaded_mechanism_loaded_is_the_first_pose(designs):
    """fea.deflect at the unloaded configuration moves its coupler points onto pose 1 up to the
    second order of the linear model: a tenth of the force leaves a hundredth of the miss (a first-
    order error would leave a tenth)."""
    x = designs[1].x
    miss, moved_by = [], []
    for k in (1.0, 0.1):
        lc = LC.replace(force=k * LC.force)
        fb = compensation.unloaded_mechanism(x, POINTS, lc)
        cp = fb.coupler_points
        d = deflect(fb.a0, fb.a1, fb.b0, fb.b1, cp[1], lc.force, lc.crank, lc.follower, coupler_points=cp)
        miss.append(np.abs(d.coupler_points - POINTS[0]).max())
        moved_by.append(np.abs(cp - POINTS[0]).max())
        assert fb.link_lengths["coupler"] == pytest.approx(np.linalg.norm(x[6:8] - x[2:4]), rel=1e-12)
    assert moved_by[0] > 1.0 and moved_by[1] == pytest.approx(0.1 * moved_by[0], rel=0.05)
    assert miss[0] < 0.05 * moved_by[0] and miss[1] < 0.02 * miss[0]


def test_refit_angles_are_never_worse_and_round_trip(designs):
    rigid = designs[0]
    pe_r = pose_error(rigid.x, POINTS, LC)
    pe_f = pose_error(rigid.x, POINTS, LC, elastic_angles="refit")
    assert pe_r.elastic_angles == "rigid" and pe_f.elastic_angles == "refit"
    np.testing.assert_array_equal(pe_r.elastic_theta, pe_r.theta)
    np.testing.assert_array_equal(pe_f.theta, pe_r.theta)                 # the rigid part is unchanged
    sq = lambda pe: (pe.elastic_distance ** 2).sum(-1)  # noqa: E731
    assert np.all(sq(pe_f) <= sq(pe_r) + 1e-12)
    assert pe_f.worst_elastic < pe_r.worst_elastic
    back_ = PoseError.from_dict(pe_f.to_dict())
    assert back_.elastic_angles == "refit"
    np.testing.assert_allclose(back_.elastic_theta, pe_f.elastic_theta)
    comp = designs[1]
    d = SynthesisResult.from_dict(comp.to_dict())
    assert d.compensated and d.worst_loaded_pose_error == pytest.approx(comp.worst_loaded_pose_error, rel=1e-9)
    np.testing.assert_allclose(d.unloaded.coupler_points, comp.unloaded.coupler_points)
    rec = comp.to_dict()
    assert rec["loaded_pose_error"]["elastic_angles"] == "refit" and rec["compensated"] is True


@pytest.mark.parametrize("s,theta,c", [(1e-3, 0.0, (0.0, 0.0)), (25.4, 1.0, (500.0, -300.0))])
def test_compensated_synthesis_is_unit_and_frame_invariant(designs, s, theta, c):
    R = _rot(theta)
    pts = moved(POINTS.reshape(-1, 2), s, R, np.asarray(c)).reshape(POINTS.shape)
    lc = scaled_load_case(LC, s, R)
    res = fourbar.synthesize(pts, lc, compensate_deflection=True)
    ref = designs[1]
    np.testing.assert_allclose(back(res.x.reshape(4, 2), s, R, np.asarray(c)).ravel(), ref.x, atol=1e-6 * pose_size(POINTS))
    assert res.worst_loaded_pose_error / s == pytest.approx(ref.worst_loaded_pose_error, rel=1e-4)


def test_bad_input():
    with pytest.raises(ValueError, match="compensate_deflection=True needs a load_case"):
        fourbar.synthesize(POINTS, compensate_deflection=True)
    with pytest.raises(ValueError, match="compensate_deflection must be True or False"):
        fourbar.synthesize(POINTS, LC, compensate_deflection="yes")
    with pytest.raises(ValueError, match="compensate_deflection=True needs a load_case"):
        integrated_synthesis(POINTS, None, compensate_deflection=True)
    with pytest.raises(ValueError, match="elastic_angles must be one of"):
        pose_error(PLANT, POINTS, LC, elastic_angles="best")
    with pytest.raises(ValueError, match="coupler_points must be p, q, r"):
        pose_error(PLANT, POINTS, coupler_points=np.zeros((2, 2)))
    with pytest.raises(ValueError, match="load_case must be a fourbar.LoadCase"):
        compensation.compensated_objective(np.arange(8.0), choose_displacements(POINTS, "auto")[0], POINTS[:, 1], None)


def test_integrated_synthesis_compensated():
    rigid = integrated_synthesis(POINTS, LC, n_starts=4, progress=False)
    comp = integrated_synthesis(POINTS, LC, n_starts=4, progress=False, compensate_deflection=True)
    assert comp.compensated and not rigid.compensated
    assert comp.loaded_pose_error.elastic_angles == "refit"
    assert comp.worst_loaded_pose_error <= 0.2 * rigid.worst_loaded_pose_error
    assert "compensated design" in comp.summary() and comp.to_dict()["compensated"] is True
    X = comp.x
    D, _ = choose_displacements(POINTS, "auto")
    assert comp.objective == pytest.approx(float(ck.compensated_objective(X, D, POINTS[:, 1], LC)))


class _OneAfterAnother:
    map = staticmethod(map)


@pytest.mark.parametrize("executor", [None, _OneAfterAnother()], ids=["lockstep", "one-after-another"])
def test_integrated_compensated_warns_of_nothing(executor):
    """Eight starts, some stopped where the compensated objective is undefined (a design that locks
    up under the load): no RuntimeWarning reaches the user, and no start's objective is NaN."""
    import warnings
    from fourbar.studies import integrated_program as ip
    runs, real = [], ip.Start.run

    def run(self):
        out = real(self)
        runs.append(out)
        return out
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        ip.Start.run = run
        try:
            res = integrated_synthesis(POINTS, LC, n_starts=8, progress=False, compensate_deflection=True,
                                       executor=executor)
        finally:
            ip.Start.run = real
    assert res.success
    assert runs and not any(np.isnan(r.objective) for r in runs)


def test_a_compensated_miss_is_stated_loaded():
    """A tolerance below what the compensated design reaches loaded: not reached, and the message
    gives the loaded number."""
    res = fourbar.synthesize(POINTS, LC, compensate_deflection=True, pose_tolerance=1e-6)
    assert not res.reached
    assert f"worst loaded pose error {res.worst_loaded_pose_error:.4g}" in res.message


def test_crank_bending_compensation_is_not_worse_than_rigid():
    """The reviewer's case, where the crank's bending dominates: the linear model's crank length
    |t|^2 = (|u| + alpha)^2 + w^2 must be inverted exactly (subtracting delta_a across the loaded
    crank doubles the w^2 / 2L term, and the compensated design missed loaded by twice the rigid
    one's error). Same definition of the loaded error for both: refitted crank angles."""
    fb = fourbar.FourBar([0, 0], [40, 60], [240, 10], [220, 160], coupler_points=[[80, 120], [100, 110], [90, 140]])
    pts = fb.assemble(np.radians(56.31 + np.linspace(0, 200, 6))).points
    lc = LoadCase(force=[0, -50.0], tau_max=1e5, delta_max=5.0, crank=RoundRod(2.1e5, 4.0), follower=RoundRod(2.1e5, 4.0))
    rigid, comp = fourbar.synthesize(pts, lc), fourbar.synthesize(pts, lc, compensate_deflection=True)
    assert comp.success and rigid.success
    assert rigid.worst_loaded_pose_error > 1e-2                # the load matters (~0.02 mm)
    assert comp.worst_loaded_pose_error <= rigid.worst_loaded_pose_error


def test_summary_gives_the_loaded_rotation_and_why_a_loaded_error_is_inf(designs):
    import dataclasses
    from fourbar.synthesis.result import loaded_phrases
    comp = designs[1]
    rot = comp.worst_loaded_rotation_error
    assert np.isfinite(rot) and rot == pytest.approx(np.nanmax(np.abs(comp.loaded_pose_error.elastic_rotation_error)))
    assert f"loaded rotation {rot:.4g} deg" in comp.summary()
    assert f"rotation {designs[0].worst_rotation_error:.4g} deg" in designs[0].summary()
    pe = dataclasses.replace(comp.loaded_pose_error, elastic_note="deflection model failed: lock-up")
    loaded, _ = loaded_phrases(True, True, pe, float("inf"), float("nan"))
    assert loaded.endswith("inf (compensated design) (deflection model failed: lock-up)")


def test_outside_the_small_deflection_range_is_no_success(designs):
    """A 3 mm crank and a thin polymer follower: the links deflect by more than 5 % of their length,
    where the linear model (and so the compensation) does not apply: no success, and the message
    says so with the number; the same for the integrated synthesis."""
    lc = LC.replace(crank=RoundRod(2e5, 3.0))
    res = fourbar.synthesize(POINTS, lc, compensate_deflection=True)
    ratio, link, pose = compensation.largest_deflection(res.x, res.D, POINTS[:, 1], lc)
    assert ratio > compensation.SMALL_DEFLECTION and not res.success
    assert f"outside its range: |delta|/L = {ratio:.3g} at the {link} (pose {pose})" in res.message
    assert "outside its range" in res.summary()
    # by hand: the crank tip's deflection over the crank's length at that pose
    D = res.D
    a1 = D[pose - 1, :2, :2] @ res.x[2:4] + D[pose - 1, :2, 2]
    b1 = D[pose - 1, :2, :2] @ res.x[6:8] + D[pose - 1, :2, 2]
    d = compensation.link_deflections(res.x[0:2], a1, res.x[4:6], b1, POINTS[pose - 1, 1], lc)
    by_hand = np.hypot(*d[:2]) / np.linalg.norm(a1 - res.x[0:2]) if link == "crank" else \
        abs(d[2]) / np.linalg.norm(b1 - res.x[4:6])
    assert by_hand == pytest.approx(ratio, rel=1e-12)
    # the stiff design of the planted test is inside the range
    stiff = designs[1]
    assert compensation.deflection_range_note(stiff.x, stiff.D, POINTS[:, 1], LC) == "" and stiff.success
    integ = integrated_synthesis(POINTS, lc, n_starts=2, progress=False, compensate_deflection=True)
    assert not integ.success and "outside its range" in integ.message


def test_a_load_that_locks_every_start_is_reported_not_nan():
    """The paper's load x 1000, compensated: no start's objective can be evaluated (every design
    locks up or leaves the linear deflection model); the result says so, with inf and no warning."""
    import dataclasses
    import warnings
    ex = fourbar.examples.paper_example()
    lc = dataclasses.replace(ex.load_case, force=1000.0 * ex.load_case.force)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        res = integrated_synthesis(ex.points, lc, n_starts=8, progress=False, displacements="affine",
                                   compensate_deflection=True)
    assert not res.success and res.objective == np.inf
    assert "smallest violation" in res.message and "cannot be evaluated" in res.message
