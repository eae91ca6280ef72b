"""fourbar.tolerance and fourbar.widgets, driven headlessly (no browser, Agg backend).

The apps are driven exactly as a browser would drive them: a slider's ``.value`` is set, its
``observe`` callback recomputes; the checks read the result, the figure's artists and the
text output.
"""
import dataclasses

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

from fourbar import fea  # noqa: E402
from fourbar import tolerance as tol  # noqa: E402
from fourbar import widgets as W  # noqa: E402
from fourbar.elastic import critical_load, euler_critical_load  # noqa: E402
from fourbar.examples import paper_example  # noqa: E402
from fourbar.integrated import pose_error  # noqa: E402
from fourbar.objective import constraint_margins  # noqa: E402
from fourbar.poses import displacement_matrices  # noqa: E402
from fourbar.report import reproduce  # noqa: E402
from fourbar.statics import static_loads  # noqa: E402


@pytest.fixture(scope="module")
def ex():
    return paper_example()


@pytest.fixture(scope="module")
def mech():
    return reproduce(include_synthesis=False)["mechanisms"]["paper"]


@pytest.fixture(scope="module")
def base(ex, mech):
    return tol.elastic_tolerance(mech, ex.points, ex.load_case, units=tol.UNITS_IN_LBF)


@pytest.fixture()
def app(ex, mech):
    return W.elastic_tolerance_app(mech, ex.points, ex.load_case, units=tol.UNITS_IN_LBF)


@pytest.fixture(scope="module")
def rapp(ex):
    return W.resynthesis_app(ex.points, ex.load_case, ex.initial_guess_at(0.0), fixed_coordinate="a0x",
                             units=tol.UNITS_IN_LBF)


def _heights(container):
    return np.array([p.get_height() for p in container])


# ------------------------------------------------------------------ elastic_tolerance
def test_elastic_tolerance_uses_the_statics_and_elastic_formulas(ex, mech, base):
    r = base.reached
    fb = r.mechanism
    s = static_loads(fb.a0, r.a1, fb.b0, r.b1, r.coupler_points[:, 1], ex.load_case.force)
    np.testing.assert_allclose(base.torque, s.torque, rtol=1e-12)
    np.testing.assert_allclose(base.follower_load, s.follower_force, rtol=1e-12)
    lc = ex.load_case
    L = fb.link_lengths
    assert base.critical_load == pytest.approx(euler_critical_load(lc.follower.E, lc.follower.second_moment,
                                                                   L["follower"]))
    np.testing.assert_allclose(base.margins["torque"], 1 - np.abs(s.torque) / lc.tau_max)
    # revolute joints: the deflection model's crank is the eq-22 cantilever
    np.testing.assert_allclose(base.fea_crank_deflection, base.crank_deflection, rtol=1e-6)
    # pose error = deflected - rigid coupler points from fea.deflect_poses at the reached configurations
    d = fea.deflect_poses(fb.a0, r.a1, fb.b0, r.b1, r.coupler_points[:, 1], lc.force, lc.crank, lc.follower,
                          coupler_points=r.coupler_points)
    np.testing.assert_allclose(base.pose_error, np.stack([x.coupler_points for x in d]) - r.coupler_points)
    # the paper's mechanism under the paper's load meets every limit (only geometric defects reported)
    assert all(v > 0 for v in base.min_margins.values())
    assert all("defect" in m for m in base.messages)
    assert 0 < base.worst_pose_error < 0.01


def test_crank_angles_are_those_of_fourbar(ex, base):
    fb = base.reached.mechanism
    ca = fb.crank_angles(displacement_matrices(ex.points), branch=fb.branch)   # its own assembly branch
    np.testing.assert_array_equal(base.reached.theta, ca.theta)
    assert np.all(base.reached.branch == fb.branch)
    assert base.reached.rigid_error[0] < 1e-9          # pose 1 is reached exactly


def test_synthesis_configuration_matches_constraint_margins(ex, mech, base):
    """At the synthesis configurations the fraction margins m agree with the synthesis's margins:
    1 - (v/limit)^2 = m (2 - m) for torque and deflection, m for buckling in compression."""
    r = tol.elastic_tolerance(mech, ex.points, ex.load_case, configuration="synthesis", reached=base.reached,
                              units=tol.UNITS_IN_LBF)
    X = tol.design_vector(mech)
    c = constraint_margins(X, displacement_matrices(ex.points), ex.points[:, 1], ex.load_case)
    for k, name in ((0, "torque"), (2, "deflection")):
        m = r.margins[name]
        np.testing.assert_allclose(m * (2 - m), c[:, k], atol=1e-9)
    comp = r.follower_load > 0
    np.testing.assert_allclose(r.margins["buckling"][comp], c[comp, 1], atol=1e-9)
    assert np.all(r.margins["buckling"][~comp] == 1.0) and np.all(c[~comp, 1] >= 1.0)
    assert "crank torque too high at poses 6-7: |T| 5638 in-lbf > tau_max 2200 in-lbf (worst at pose 7" in r.messages[2]
    assert r.critical_loads[0] == pytest.approx(r.critical_load)       # pose 1: D_1 = I, the link's length


def test_johnson_formula_with_yield_strength(ex, mech, base):
    lc = ex.load_case.replace(yield_strength=36e3)
    r = tol.elastic_tolerance(mech, ex.points, lc, reached=base.reached)
    f = lc.follower
    assert r.critical_load == pytest.approx(critical_load(f.E, f.second_moment, f.area,
                                                          base.reached.mechanism.link_lengths["follower"], 36e3))
    assert r.critical_load_formula == "Johnson" and r.critical_load < base.critical_load


def test_lockup_becomes_a_message(ex, mech, base):
    r = base.reached
    a1, b1 = r.a1.copy(), r.b1.copy()
    b0 = r.mechanism.b0
    b1[2] = b0 + 0.5 * (a1[2] - b0)                     # pose 3: a1, b1, b0 collinear
    locked = dataclasses.replace(r, b1=b1)
    out = tol.elastic_tolerance(mech, ex.points, ex.load_case, reached=locked)
    assert out.locked.tolist() == [False, False, True] + [False] * 5
    assert any(m.startswith("lock-up at pose 3") for m in out.messages)
    assert np.isnan(out.torque[2]) and np.isnan(out.pose_error_max[2])
    assert np.isfinite(out.torque[[0, 1, 3]]).all() and np.isfinite(out.pose_error_max[[0, 1, 3]]).all()


def test_format_poses():
    assert tol.format_poses([4, 5, 6]) == "poses 5-7"
    assert tol.format_poses([0, 2, 4, 5, 6]) == "poses 1, 3, 5-7"
    assert tol.format_poses([7]) == "pose 8"


# ------------------------------------------------------------------ the elastic-tolerance app
def test_app_builds_without_pyplot_and_shows_numbers(app):
    import matplotlib.pyplot as plt
    assert plt.get_fignums() == []
    assert set(app.controls) == {"E", "crank_diameter", "follower_diameter", "tau_max", "delta_max", "force"}
    assert app.image.value[:8] == b"\x89PNG\r\n\x1a\n"
    assert "P_cr = 1160 lbf" in app.html.value
    assert type(app.controls["E"]).__name__ == "FloatLogSlider"


def test_raising_tau_max_raises_the_torque_margin(app):
    before = app.last_result
    bars = app.figure.axes[0].containers[0]             # torque utilisation bars
    np.testing.assert_allclose(_heights(bars), np.abs(before.torque) / before.tau_max)
    png, text = app.image.value, app.html.value
    app.controls["tau_max"].value = 3000.0               # what a slider move does
    after = app.last_result
    assert after.tau_max == 3000.0
    assert np.all(after.margins["torque"] > before.margins["torque"])
    np.testing.assert_allclose(_heights(bars), np.abs(after.torque) / 3000.0)
    assert app.image.value != png and app.html.value != text
    np.testing.assert_array_equal(after.torque, before.torque)   # the load did not change


def test_tiny_follower_buckles_with_a_message_not_an_exception(app):
    s = app.controls["follower_diameter"]
    p0 = app.last_result.critical_load
    s.value = s.min
    r = app.last_result
    assert app.last_error is None and r is not None
    assert r.critical_load == pytest.approx(p0 * (s.min / 0.1875) ** 4)
    msg = [m for m in r.messages if m.startswith("follower buckles")]
    from fourbar.tolerance import format_poses
    buckled = np.flatnonzero(r.follower_load > r.critical_loads)
    assert buckled.size and msg and format_poses(buckled) in msg[0] and "P_cr" in msg[0]
    assert "follower buckles" in app.html.value and "Traceback" not in app.html.value
    assert _heights(app.figure.axes[0].containers[2]).max() > 1.0   # red bars above the limit line


def test_lower_E_scales_deflections_by_the_exact_factor(app):
    r0 = app.last_result
    e_bars = app.figure.axes[1].containers[0]
    app.controls["E"].value = app.controls["E"].value / 2.5
    r1 = app.last_result
    np.testing.assert_allclose(r1.crank_deflection, 2.5 * r0.crank_deflection, rtol=1e-12)
    np.testing.assert_allclose(r1.pose_error_max, 2.5 * r0.pose_error_max, rtol=1e-6)
    np.testing.assert_allclose(_heights(e_bars), r1.pose_error_max)
    np.testing.assert_allclose(r1.torque, r0.torque, rtol=1e-12)     # statically determinate
    assert r1.critical_load == pytest.approx(r0.critical_load / 2.5)


def test_force_scales_everything_and_zero_force_is_fine(app):
    r0 = app.last_result
    r2 = app.update(force=2000.0)
    np.testing.assert_allclose(r2.torque, 2 * r0.torque, rtol=1e-12)
    np.testing.assert_allclose(r2.pose_error_max, 2 * r0.pose_error_max, rtol=1e-6)
    r_zero = app.update(force=0.0)
    assert app.last_error is None
    assert np.all(r_zero.torque == 0) and np.allclose(r_zero.pose_error_max, 0)
    assert not [m for m in r_zero.messages if "defect" not in m]


def test_update_sets_several_controls_once_and_reset(app):
    n = app.n_updates
    app.update(E=2e7, crank_diameter=0.5)
    assert app.n_updates == n + 1
    assert app.last_result.load_case.crank.E == pytest.approx(2e7)
    assert app.last_result.load_case.crank.diameter == pytest.approx(0.5)
    app.reset()
    assert app.values() == app.defaults
    with pytest.raises(ValueError, match="unknown control"):
        app.update(nonsense=1)


def test_update_blits_when_the_axes_do_not_change(app):
    full = app.n_full_redraws
    for v in (0.19, 0.191, 0.192):
        app.controls["follower_diameter"].value = v
    assert app.n_full_redraws == full                    # only the bars and texts were redrawn
    assert app.timings["total_s"] < 1.0


def test_unexpected_error_is_text_not_traceback(ex, mech):
    app = W.elastic_tolerance_app(mech, ex.points, ex.load_case, controls=("E", "tau_max"))
    app._compute = lambda vals: (_ for _ in ()).throw(RuntimeError("boom"))
    app.controls["tau_max"].value = 1000.0
    assert isinstance(app.last_error, RuntimeError) and app.last_result is None
    assert "could not evaluate" in app.html.value and "boom" in app.html.value


# ------------------------------------------------------------------ re-synthesis
def test_resynthesis_active_torque_and_its_price(ex):
    x0 = ex.initial_guess_at(0.0)
    lc = ex.load_case.replace(tau_max=1000.0)
    r = tol.resynthesis(ex.points, lc, x0, fixed={"a0x": 0.0})
    assert r.feasible
    assert any(name.startswith("torque") for _, name in r.active_list)
    assert r.active[:, 0].any() and r.kkt_residual < 1e-4
    assert r.multipliers[r.active].min() >= 0
    # price = d f*/d tau_max, checked against two re-solves
    h = 10.0
    up = tol.resynthesis(ex.points, lc.replace(tau_max=1000.0 + h), r.x, fixed={"a0x": 0.0})
    down = tol.resynthesis(ex.points, lc.replace(tau_max=1000.0 - h), r.x, fixed={"a0x": 0.0})
    assert r.prices["tau_max"] < 0
    assert r.prices["tau_max"] == pytest.approx((up.fun - down.fun) / (2 * h), rel=0.02)
    assert r.prices["delta_max"] == 0.0                  # the deflection limit is not active


def test_resynthesis_without_active_limits_has_zero_prices(ex):
    r = tol.resynthesis(ex.points, ex.load_case, ex.initial_guess_at(0.0), fixed={"a0x": 0.0})
    assert r.feasible and not r.active.any()
    assert all(v == 0.0 for v in r.prices.values())
    assert "no limit is active" in r.messages[0]


def test_resynthesis_app_tiny_tau_max_is_infeasible_with_a_message(rapp):
    s = rapp.controls["tau_max"]
    s.value = s.min
    r = rapp.last_result
    assert rapp.last_error is None and not r.feasible
    assert r.active[:, 0].any()                          # the torque constraint is flagged
    assert r.messages[0].startswith("infeasible") and "raise tau_max" in r.messages[0]
    assert "INFEASIBLE" in rapp.html.value
    bars = rapp.figure.axes[1].containers[0]
    assert bars[0].get_height() < 0                       # torque margin bar below zero
    rapp.reset()
    assert rapp.last_result.feasible and "feasible optimum" in rapp.html.value


def test_resynthesis_app_held_coordinate(rapp):
    r = rapp.update(a0x=-1.0)
    assert r.x[0] == pytest.approx(-1.0) and r.fixed == {"a0x": -1.0}
    line = rapp.figure.axes[0].lines[-1]
    np.testing.assert_allclose(line.get_xydata()[0], r.x[0:2])     # the drawn a0 is the optimum's
    rapp.reset()


# ------------------------------------------------------------------ manufacturing
def test_manufacturing_is_reproducible_and_band_zero_is_rigid(ex, mech):
    a = tol.manufacturing_tolerance(mech, ex.points, 0.01, n=25, seed=0)
    b = tol.manufacturing_tolerance(mech, ex.points, 0.01, n=25, seed=0)
    c = tol.manufacturing_tolerance(mech, ex.points, 0.01, n=25, seed=1)
    np.testing.assert_array_equal(a.samples, b.samples)
    np.testing.assert_array_equal(a.worst, b.worst)
    assert not np.array_equal(a.samples, c.samples)
    assert np.abs(a.samples - tol.design_vector(mech)).max() <= 0.01
    zero = tol.manufacturing_tolerance(mech, ex.points, 0.0, n=5, seed=0)
    rigid = pose_error(mech, ex.points)
    np.testing.assert_allclose(zero.worst, rigid.worst)
    np.testing.assert_allclose(zero.nominal, rigid.max_distance, atol=1e-9)
    assert a.nominal_worst == pytest.approx(rigid.worst)
    # the unit errors depend on (n, seed) only: a wider band scales the same samples
    w = tol.manufacturing_tolerance(mech, ex.points, 0.02, n=25, seed=0)
    np.testing.assert_allclose(w.samples - tol.design_vector(mech), 2 * (a.samples - tol.design_vector(mech)))


def test_manufacturing_app_histogram(ex, mech):
    mapp = W.manufacturing_app(mech, ex.points, band=0.01, n=30, seed=0, units=tol.UNITS_IN_LBF)
    r = mapp.last_result
    hist = mapp.figure.axes[0].containers[0]
    assert _heights(hist).sum() == 30
    assert mapp.figure.axes[0].lines[0].get_xdata()[0] == pytest.approx(r.nominal_worst)
    z = mapp.update(band=0.0)
    np.testing.assert_allclose(z.worst, r.nominal_worst)
    assert "band = 0" in mapp.html.value and mapp.last_error is None


def test_bad_inputs_raise(ex, mech):
    with pytest.raises(ValueError, match="load_case"):
        tol.elastic_tolerance(mech, ex.points, None)
    with pytest.raises(ValueError, match="band"):
        tol.manufacturing_tolerance(mech, ex.points, -1.0)
    with pytest.raises(ValueError, match="mechanism"):
        tol.as_fourbar(np.zeros(5))
