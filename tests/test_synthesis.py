"""Tests of N-pose synthesis and the pivot sweep (fourbar.synthesis, the paper's section 6).

The reference four-bar is moved by an independent circle-intersection position analysis written
here; the loads at a solution are recomputed from fourbar.static_loads and eqs 19, 22.
"""
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor

import numpy as np
import pytest

import fourbar.synthesis.program as syn
from fourbar import LoadCase, RoundRod, cantilever_deflection, euler_critical_load, static_loads
from fourbar.objective import CONSTRAINT_NAMES, constraint_margins, objective
from fourbar.poses import displacement_matrices
from fourbar.synthesis import COORDINATES, SweepResult, SynthesisResult, sweep, synthesize

# A crank-rocker (crank 1.2 shortest; 1.2 + 4.03 <= 3.5 + 3.0) and a coupler triangle on it.
A0, B0 = np.array([0.0, 0.0]), np.array([4.0, 0.5])
CRANK, COUPLER, FOLLOWER = 1.2, 3.5, 3.0
LOCAL = np.array([[0.6, 1.0], [1.4, 1.3], [2.0, 0.8]])       # p, q, r in the coupler frame (a1, a1->b1)


def circle_intersection(c1, r1, c2, r2, sign=1.0):
    """One intersection of two circles: the one to the left (sign=+1) of c1 -> c2."""
    d = np.linalg.norm(c2 - c1)
    a = (r1 ** 2 - r2 ** 2 + d ** 2) / (2 * d)
    h = np.sqrt(r1 ** 2 - a ** 2)
    e = (c2 - c1) / d
    return c1 + a * e + sign * h * np.array([-e[1], e[0]])


def known_poses(angles_deg):
    """Poses (N, 3, 2) of the reference four-bar at the crank angles, and its design X."""
    pts, X = [], None
    for th in np.radians(angles_deg):
        a1 = A0 + CRANK * np.array([np.cos(th), np.sin(th)])
        b1 = circle_intersection(a1, COUPLER, B0, FOLLOWER, sign=-1.0)
        u = (b1 - a1) / COUPLER
        R = np.array([[u[0], -u[1]], [u[1], u[0]]])
        pts.append(a1 + LOCAL @ R.T)
        if X is None:
            X = np.concatenate([A0, a1, B0, b1])
    return np.array(pts), X


ANGLES = [20, 60, 100, 150, 200, 250, 300]
POINTS, TRUTH = known_poses(ANGLES)
LENGTH = 3.0
X_NEAR = TRUTH + np.array([0.08, -0.05, 0.04, 0.06, -0.07, 0.05, 0.03, -0.06])
STEEL = 29e6


def load_case(tau_max=2000.0, delta_max=0.02, force=(0.0, -500.0)):
    return LoadCase(force=force, tau_max=tau_max, delta_max=delta_max,
                    crank=RoundRod(STEEL, 0.5), follower=RoundRod(STEEL, 0.25))


def independent_margins(x, points, lc):
    """Margins of eqs 18, 21, 25 from static_loads, eq 19 and eq 22 (not the generated margins)."""
    D = displacement_matrices(points)
    a0, a1, b0, b1 = x[0:2], x[2:4], x[4:6], x[6:8]
    out = []
    for j in range(len(points)):
        a1j = D[j, :2, :2] @ a1 + D[j, :2, 2]
        b1j = D[j, :2, :2] @ b1 + D[j, :2, 2]
        s = static_loads(a0, a1j, b0, b1j, points[j, 1], lc.force)
        pcr = euler_critical_load(lc.follower.E, lc.follower.second_moment, np.linalg.norm(b1j - b0))
        delta = cantilever_deflection(s.crank_transverse_load, np.linalg.norm(a1j - a0), lc.crank.E,
                                      lc.crank.second_moment)
        out.append([1 - (s.torque / lc.tau_max) ** 2, 1 - s.follower_force / pcr, 1 - (delta / lc.delta_max) ** 2])
    return np.array(out)


def assert_feasible(res, points, lc, where_reached=True):
    """res succeeded, and its design meets constraints 18, 21, 25 to FEASIBILITY_TOL: by its own
    margins, by the generated margins recomputed at res.x, and by the independent statics. With
    ``where_reached=False``: the program's constraints hold (scipy succeeded, every margin at the
    synthesis configurations), whether or not the limits also hold where the mechanism is when it
    misses the poses (``success`` then says no, and the message why)."""
    if where_reached:
        assert res.success, res.message
    else:
        assert res.status == 0 and (res.success or "not feasible where the mechanism is" in res.message), res.message
    tol = syn.FEASIBILITY_TOL
    assert np.all(res.margins >= -tol)
    m = constraint_margins(res.x, displacement_matrices(points), points[:, 1], lc)
    assert np.all(m >= -tol), res.message
    assert np.all(independent_margins(res.x, points, lc) >= -tol), res.message


# --- rigid N-pose synthesis -------------------------------------------------------------------

@pytest.mark.parametrize("displacements", ["affine", "rigid"])
def test_rigid_synthesis_recovers_known_mechanism(displacements):
    res = synthesize(POINTS, x0=X_NEAR, displacements=displacements)
    assert isinstance(res, SynthesisResult) and res.success, res.message
    assert res.fun < 1e-10 * LENGTH ** 4
    np.testing.assert_allclose(res.x, TRUTH, atol=1e-5)
    np.testing.assert_allclose(res.a0, A0, atol=1e-5)
    np.testing.assert_allclose(res.b1, TRUTH[6:], atol=1e-5)
    assert res.margins.shape == (7, 0) and res.multipliers is None


def test_six_and_eight_poses():
    for angles in ([10, 70, 130, 190, 250, 310], [0, 45, 90, 135, 180, 225, 270, 315]):
        pts, truth = known_poses(angles)
        res = synthesize(pts, x0=truth + 0.05)
        assert res.success and res.fun < 1e-10 * LENGTH ** 4
        np.testing.assert_allclose(res.x, truth, atol=1e-5)


def test_two_poses_accepted_under_determined():
    res = synthesize(POINTS[:2], x0=X_NEAR)
    assert res.success and res.fun < 1e-12


def test_fixed_coordinates_are_held():
    res = synthesize(POINTS, x0=X_NEAR, fixed={"a0x": 0.0, 5: 0.5})
    assert res.x[0] == 0.0 and res.x[5] == 0.5
    assert res.success and res.fun < 1e-10 * LENGTH ** 4
    np.testing.assert_allclose(res.x, TRUTH, atol=1e-5)


def test_bounds_respected():
    bounds = [(None, None)] * 8
    bounds[1] = (0.2, 1.0)                                   # truth a0y = 0 excluded
    res = synthesize(POINTS, x0=X_NEAR + [0, 0.3, 0, 0, 0, 0, 0, 0], bounds=bounds)
    assert 0.2 - 1e-12 <= res.x[1] <= 1.0 and res.fun > 1e-6


# --- exact derivatives handed to SLSQP ----------------------------------------------------------

@pytest.mark.parametrize("fixed", [None, {"a0x": 0.1, "b1y": 2.0}])
def test_scaled_gradient_and_jacobian_match_finite_differences(fixed):
    prob = syn._prepare(POINTS, load_case(), x0=X_NEAR, fixed=fixed)
    z = prob.x0[prob.free] + 0.01
    h = 1e-6
    g_fd, j_fd = [], []
    for k in range(z.size):
        e = np.zeros_like(z)
        e[k] = h
        g_fd.append((prob.fun(z + e) - prob.fun(z - e)) / (2 * h))
        j_fd.append((prob.cons(z + e) - prob.cons(z - e)) / (2 * h))
    g, J = prob.grad(z), prob.cons_jac(z)
    assert J.shape == (3 * len(POINTS), z.size)
    np.testing.assert_allclose(g, g_fd, rtol=1e-6, atol=1e-8 * np.abs(g).max())
    np.testing.assert_allclose(J, np.array(j_fd).T, rtol=1e-5, atol=1e-7 * np.abs(J).max())


# --- loaded synthesis ---------------------------------------------------------------------------

@pytest.mark.parametrize("force", [(0.0, -500.0), (0.0, 500.0)])     # follower in tension / compression
def test_loaded_solution_margins_match_independent_statics(force):
    lc = load_case(tau_max=300.0, force=force)                              # the exact mechanism needs ~400 in-lbf
    assert independent_margins(TRUTH, POINTS, lc)[:, 0].min() < 0
    res = synthesize(POINTS, lc, x0=X_NEAR)
    np.testing.assert_allclose(res.margins, independent_margins(res.x, POINTS, lc), rtol=1e-9, atol=1e-9)
    assert res.margins.min() == pytest.approx(0.0, abs=1e-7)   # the torque limit binds
    assert res.fun > 1e-8                                      # at the price of pose accuracy
    assert res.multipliers.shape == (len(POINTS), 3) and res.multipliers.max() > 0
    assert_feasible(res, POINTS, lc, where_reached=False)
    # the poses missed, the mechanism sits elsewhere, where its torque exceeds the limit: no success
    assert not res.reached and not res.success and "not feasible where the mechanism is: torque" in res.message
    assert res.constraints_hold                                # the program's own verdict stands


def test_exact_and_fd_jacobians_reach_the_same_design():
    lc = load_case(tau_max=300.0)
    a, b = synthesize(POINTS, lc, x0=X_NEAR), synthesize(POINTS, lc, x0=X_NEAR, jac="fd")
    assert_feasible(a, POINTS, lc, where_reached=False)
    assert_feasible(b, POINTS, lc, where_reached=False)
    np.testing.assert_allclose(a.x, b.x, atol=1e-4)


def test_impossible_torque_limit_is_reported():
    res = synthesize(POINTS, load_case(tau_max=1e-3), x0=X_NEAR)
    assert not res.success
    assert "torque (eq 18)" in res.message and "pose" in res.message
    assert np.all(np.isfinite(res.x)) and not np.isnan(res.margins).any()


@pytest.mark.parametrize("limits, name", [(dict(tau_max=300.0), "torque"), (dict(tau_max=1e-3), "torque"),
                                          (dict(delta_max=2e-5), "deflection")])
def test_infeasible_message_states_the_utilisation_of_check_limits(limits, name):
    """The message of an infeasible result names the limit, its poses and its largest utilisation
    = value / limit, which is fourbar.model.limits.check_limits at the synthesis configurations
    a0, D_j a1, b0, D_j b1, q_j (statics + eqs 19, 22; independent of the solver's margins)."""
    import re
    from fourbar.model.limits import check_limits
    lc = load_case(**limits)
    res = synthesize(POINTS, lc, x0=X_NEAR, options={"maxiter": 3})       # stopped early: infeasible
    assert not res.success
    D = displacement_matrices(POINTS)
    x = res.x
    chk = getattr(check_limits(x[0:2], D[:, :2, :2] @ x[2:4] + D[:, :2, 2], x[4:6], D[:, :2, :2] @ x[6:8] + D[:, :2, 2],
                               POINTS[:, 1], lc), name)
    found = re.search(name + r" \(eq \d+\) exceeded at poses? ([\d, -]+): utilisation ([\d.e+]+) \(pose (\d+)\)",
                      res.message)
    assert found, res.message
    assert int(found.group(3)) == chk.worst_pose and chk.max_utilisation > 1
    assert float(found.group(2)) == pytest.approx(chk.max_utilisation, rel=5e-3)
    poses = [p for part in found.group(1).split(", ") for p in
             (range(int(part.split("-")[0]), int(part.split("-")[-1]) + 1))]
    assert poses == chk.exceeded_poses
    assert "margin" not in res.message


def test_x0_accepts_every_mechanism_form():
    from fourbar import FourBar
    forms = [FourBar(X_NEAR[0:2], X_NEAR[2:4], X_NEAR[4:6], X_NEAR[6:8]), X_NEAR.reshape(4, 2),
             dict(zip(("a0", "a1", "b0", "b1"), X_NEAR.reshape(4, 2))), list(X_NEAR)]
    ref = synthesize(POINTS, x0=X_NEAR)
    for x0 in forms:
        np.testing.assert_array_equal(synthesize(POINTS, x0=x0).x, ref.x)


def test_every_success_is_feasible():
    """Random starts within +-0.6 of the known mechanism, torque limits on both sides of the
    torque the exact mechanism needs: every success is feasible, and the check is not vacuous
    (there are successes, and program solutions where the torque limit is active; those miss the
    poses, and are successes only where the limits also hold at the configurations reached)."""
    need = np.sqrt(1 - independent_margins(TRUTH, POINTS, load_case(tau_max=1.0))[:, 0]).max()
    rng = np.random.default_rng(2009)
    n_success = n_active = 0
    for k in range(12):
        # odd k: below the exact mechanism's torque, which is then infeasible; even k: above it
        tau_max = need * rng.uniform(0.75, 0.95) if k % 2 else rng.uniform(need, 3000.0)
        lc = load_case(tau_max=tau_max)
        res = synthesize(POINTS, lc, x0=TRUTH + rng.uniform(-0.6, 0.6, 8))
        assert np.isfinite(res.fun) and not np.isnan(res.margins).any()
        assert isinstance(res.success, bool) and res.message
        if res.success:
            assert_feasible(res, POINTS, lc)
            n_success += 1
        if res.status == 0 and res.margins.min() >= -syn.FEASIBILITY_TOL:
            assert_feasible(res, POINTS, lc, where_reached=False)
            n_active += bool(res.margins[:, 0].min() < 1e-6)
    assert n_success >= 1 and n_active >= 1, (n_success, n_active)


def test_lockup_is_infeasible_never_nan():
    x = TRUTH.copy()
    x[4:6] = x[6:8] + 2.0 * (x[6:8] - x[2:4])                  # b0 on the line a1 b1: lock-up in pose 1
    prob = syn._prepare(POINTS, load_case(), x0=x)
    res = prob.result(x, None, "probe")
    assert not res.success and "lock-up" in res.message and "pose(s) [1" in res.message
    assert res.margins[0].min() < -1e10 and not np.isnan(res.margins).any()
    prob.D = prob.D.copy()
    prob.D[0] = np.eye(3)                                        # exactly collinear: non-finite margins
    x[2:8] = [1.0, 0.0, 5.0, 0.0, 3.0, 0.0]
    from fourbar import LockupError
    from fourbar.synthesis import kernels
    with np.errstate(all="ignore"):
        raw = kernels.constraint_margins(x, prob.D, prob.q, load_case())       # the solvers' unchecked twin
    assert not np.isfinite(raw[0]).all()
    with pytest.raises(LockupError, match=r"pose\(s\) \[1\]"):       # the public function says so
        constraint_margins(x, prob.D, prob.q, load_case())
    res = prob.result(x, None, "probe")
    assert not res.success and "lock-up" in res.message and np.isneginf(res.margins[0]).any()
    assert not np.isnan(res.margins).any()
    assert np.all(np.isfinite(prob.cons(x[prob.free]))) and np.all(np.isfinite(prob.cons_jac(x[prob.free])))
    out = synthesize(POINTS, load_case(), x0=x)                  # starting there raises nothing,
    assert np.isfinite(out.fun) and not np.isnan(out.margins).any()
    assert_feasible(out, POINTS, load_case(), where_reached=False)   # and the solver leaves the lock-up
    # ...to a design that misses the poses and locks up where the mechanism actually is: no success
    assert not out.success and "lock-up at pose(s)" in out.message


def test_scipy_error_is_wrapped(monkeypatch):
    def boom(*a, **k):
        raise RuntimeError("solver exploded")
    import fourbar.synthesis.scaled as scaled            # the home of one solve's scipy call
    monkeypatch.setattr(scaled, "minimize", boom)
    res = synthesize(POINTS, load_case(), x0=X_NEAR)
    assert not res.success and "RuntimeError" in res.message and "solver exploded" in res.message
    np.testing.assert_array_equal(res.x, X_NEAR)
    monkeypatch.setattr(scaled.lockstep, "_slsqp_core", boom)   # the lock-step driver's C core, too
    for out in sweep(POINTS, load_case(), VALUES[:2], X_NEAR).results:
        assert not out.success and "RuntimeError" in out.message and "solver exploded" in out.message


def test_johnson_buckling_with_a_yield_strength():
    """With a yield strength, short followers are limited by Johnson's load: the margin equals
    1 - R_b / P_J from static_loads and johnson_critical_load, its gradient matches finite
    differences, and a successful synthesis respects it."""
    from fourbar import johnson_critical_load, johnson_slenderness_limit
    from fourbar.objective import constraint_jacobian
    lc = LoadCase(force=(0, -500), tau_max=2000, delta_max=0.02, crank=RoundRod(STEEL, 0.5),
                  follower=RoundRod(STEEL, 0.25), yield_strength=36e3)
    D = displacement_matrices(POINTS)
    X = np.asarray(X_NEAR, float)
    m = constraint_margins(X, D, POINTS[:, 1], lc)
    fo = lc.follower
    a1j = D[:, :2] @ np.append(X[2:4], 1)
    b1j = D[:, :2] @ np.append(X[6:8], 1)
    L = np.linalg.norm(b1j - X[4:6], axis=1)
    assert np.all(L / np.sqrt(fo.second_moment / fo.area) < johnson_slenderness_limit(STEEL, 36e3))
    Rb = static_loads(X[0:2], a1j, X[4:6], b1j, POINTS[:, 1], lc.force).follower_force
    PJ = johnson_critical_load(STEEL, fo.second_moment, fo.area, L, 36e3)
    np.testing.assert_allclose(m[:, 1], 1 - Rb / PJ, rtol=1e-10)
    assert np.all(PJ < euler_critical_load(STEEL, fo.second_moment, L))
    J = constraint_jacobian(X, D, POINTS[:, 1], lc)
    h = 1e-6
    fd = np.stack([(constraint_margins(X + h * e, D, POINTS[:, 1], lc) - constraint_margins(X - h * e, D, POINTS[:, 1], lc))
                   / (2 * h) for e in np.eye(8)], axis=-1)
    np.testing.assert_allclose(J[:, 1], fd[:, 1], rtol=1e-6, atol=1e-8 * np.abs(fd[:, 1]).max())
    res = synthesize(POINTS, lc, x0=X_NEAR)
    assert res.success, res.message
    assert res.margins.min() >= -syn.FEASIBILITY_TOL
    # at the solution the followers are still short, and the margin is still Johnson's
    a1j = D[:, :2] @ np.append(res.x[2:4], 1)
    b1j = D[:, :2] @ np.append(res.x[6:8], 1)
    L = np.linalg.norm(b1j - res.x[4:6], axis=1)
    assert np.all(L / np.sqrt(fo.second_moment / fo.area) < johnson_slenderness_limit(STEEL, 36e3))
    Rb = static_loads(res.x[0:2], a1j, res.x[4:6], b1j, POINTS[:, 1], lc.force).follower_force
    PJ = johnson_critical_load(STEEL, fo.second_moment, fo.area, L, 36e3)
    np.testing.assert_allclose(res.margins[:, 1], 1 - Rb / PJ, rtol=1e-10)
    assert np.all(Rb <= PJ * (1 + syn.FEASIBILITY_TOL))


# --- bad input ----------------------------------------------------------------------------------

@pytest.mark.parametrize("kwargs, match", [
    (dict(points=POINTS[:1]), "points"),
    (dict(points=np.where(np.arange(42).reshape(7, 3, 2) == 5, np.nan, POINTS)), "points"),
    (dict(x0=np.zeros(7)), "x0"),
    (dict(x0=[np.inf] + [0] * 7), "x0"),
    (dict(fixed={"a9x": 1.0}), "fixed"),
    (dict(fixed={"a0x": 1.0, 0: 2.0}), "fixed"),
    (dict(fixed={k: 0.0 for k in COORDINATES}), "fixed"),
    (dict(fixed=[1, 2]), "fixed"),
    (dict(bounds=[(0, 1)] * 7), "bounds"),
    (dict(bounds=[(1, 0)] * 8), "bounds"),
    (dict(method="nope"), "method"),
    (dict(method="BFGS", load_case=load_case()), "method"),
    (dict(jac="magic"), "jac"),
    (dict(displacements="projective"), "displacements"),
    (dict(load_case="heavy"), "load_case"),
    (dict(options=3), "options"),
])
def test_bad_input_raises(kwargs, match):
    kw = dict(points=POINTS, x0=X_NEAR)
    kw.update(kwargs)
    with pytest.raises(ValueError, match=match):
        synthesize(**kw)


def test_default_x0_reaches_the_known_mechanism():
    """Without x0 the program starts from seeds (exact dyads of 5-pose subsets, space-filling
    designs): none is degenerate, and seven exact poses determine both dyads, so SLSQP reaches
    the mechanism (the crude single start of the first version collapsed here)."""
    from fourbar.synthesis.seeds import DEGENERATE_LINK, seed_designs
    seeds = seed_designs(POINTS)
    piv = seeds.x.reshape(-1, 4, 2)
    links = [np.linalg.norm(piv[:, j] - piv[:, i], axis=-1) for i, j in ((0, 1), (1, 3), (2, 3), (0, 2))]
    assert np.min(links) >= DEGENERATE_LINK * seeds.size and "exact" in seeds.origin
    res = synthesize(POINTS)
    assert isinstance(res, SynthesisResult) and res.success, res.message
    assert res.n_starts == syn.DEFAULT_STARTS and "seeded starts" in res.message
    assert res.fun < 1e-10 * LENGTH ** 4 and res.reached and res.worst_pose_error < 1e-6 * LENGTH
    np.testing.assert_allclose(res.x, TRUTH, atol=1e-5)


# --- sweep --------------------------------------------------------------------------------------

VALUES = np.linspace(-0.3, 0.3, 5)


def test_sweep_lockstep_equals_sequential_and_process_pool():
    lc = load_case(tau_max=300.0)
    lock = sweep(POINTS, lc, VALUES, X_NEAR)
    seq = sweep(POINTS, lc, VALUES, X_NEAR, vectorized=False)
    with ProcessPoolExecutor(2) as ex:
        par = sweep(POINTS, lc, VALUES, X_NEAR, executor=ex)
    assert isinstance(lock, SweepResult) and lock.coordinate == "a0x"
    np.testing.assert_array_equal(lock.x[:, 0], VALUES)
    for other in (seq, par):
        np.testing.assert_allclose(other.x, lock.x, rtol=0, atol=1e-12)
        np.testing.assert_allclose(other.fun, lock.fun, rtol=1e-12, atol=1e-300)
        np.testing.assert_array_equal(other.success, lock.success)
    assert lock.success.all()
    for r in lock.results:
        assert_feasible(r, POINTS, lc)


def test_sweep_submit_only_executor_and_continuation():
    class SubmitOnly:
        def __init__(self, ex):
            self.ex = ex

        def submit(self, fn, *args):
            return self.ex.submit(fn, *args)

    with ThreadPoolExecutor(2) as ex:
        sub = sweep(POINTS, None, VALUES, X_NEAR, coordinate="b0y", executor=SubmitOnly(ex))
    cont = sweep(POINTS, None, VALUES, X_NEAR, coordinate=5, continuation=True)
    assert sub.coordinate == cont.coordinate == "b0y"
    np.testing.assert_array_equal(sub.x[:, 5], VALUES)
    assert sub.success.all() and cont.success.all()
    np.testing.assert_allclose(sub.fun, cont.fun, atol=1e-8)


def test_sweep_loci_and_best():
    res = sweep(POINTS, None, VALUES, X_NEAR)
    loci = res.loci()
    assert set(loci) == {"a0", "a1", "b0", "b1"} and all(v.shape == (5, 2) for v in loci.values())
    np.testing.assert_array_equal(loci["a0"][:, 0], VALUES)
    best = res.best()
    assert best.fun == res.fun.min() and best.x[0] == pytest.approx(0.0)    # the truth has a0x = 0
    bad = sweep(POINTS, load_case(tau_max=1e-3), VALUES[:2], X_NEAR, options={"maxiter": 30})
    assert not bad.success.any() and bad.loci()["a1"].shape == (0, 2)
    with pytest.raises(ValueError, match="no solve"):
        bad.best()


@pytest.mark.parametrize("kwargs, match", [
    (dict(values=[[0.0, 1.0]]), "values"),
    (dict(values=[]), "values"),
    (dict(coordinate="c0x"), "coordinate"),
    (dict(coordinate=8), "coordinate"),
    (dict(fixed={"a0x": 1.0}), "fixed"),
    (dict(continuation=True, executor=ThreadPoolExecutor(1)), "executor"),
    (dict(executor=object()), "executor"),
    (dict(x0=np.zeros(3)), "x0"),
    (dict(method="nope"), "method"),
])
def test_sweep_bad_input(kwargs, match):
    kw = dict(points=POINTS, load_case=None, values=VALUES, x0=X_NEAR)
    kw.update(kwargs)
    with pytest.raises(ValueError, match=match):
        sweep(**kw)


def test_constraint_names_order():
    assert CONSTRAINT_NAMES[0].startswith("torque") and "21" in CONSTRAINT_NAMES[1] and "25" in CONSTRAINT_NAMES[2]


def test_a_pose_the_mechanism_cannot_reach_is_explained_in_the_message():
    """Where a pose cannot be reached on the mechanism's branch its distance is inf; the message
    says why (the PoseError's note), not only "worst pose error inf"."""
    import dataclasses
    from fourbar.synthesis.program import _with_reach
    from fourbar.examples import paper_example
    ex = paper_example()
    res = synthesize(ex.points, None, x0=ex.design_vector(), options={"maxiter": 1})
    pe = res.pose_error
    ok = np.ones(len(ex.points), bool)
    ok[6] = False
    note = "pose(s) [7] cannot be reached on branch 1: the crank does not turn far enough; their distances are inf"
    unreachable = dataclasses.replace(pe, reachable=ok, note=note,
                                      max_distance=np.where(ok, pe.max_distance, np.inf))
    res.__dict__["pose_error"] = unreachable               # the cached property, as if computed so
    assert res.worst_pose_error == np.inf and not res.reached
    msg = _with_reach(res).message
    assert "worst pose error inf (pose 7) (pose(s) [7] cannot be reached on branch 1" in msg, msg


def _coupler_poses(x, y, angles_deg, local):
    """Poses of a coupler carrying the points ``local`` (its frame) to (x, y) at the angles given."""
    out = []
    for a, b, t in zip(x, y, np.radians(angles_deg)):
        R = np.array([[np.cos(t), -np.sin(t)], [np.sin(t), np.cos(t)]])
        out.append(np.asarray(local, float) @ R.T + (a, b))
    return np.array(out)


def test_default_starts_mix_exact_and_space_filling_designs():
    """A user's 7-pose set (metres): the 8 best exact dyad pairs were all the default starts, and
    every one slid into one degenerate design (coupler 1e-8 m, no feasible start). The starts are
    now up to a quarter exact pairs and the rest space-filling (seeds.starting_designs, as the
    integrated synthesis), and the default call ends feasible and non-degenerate."""
    from fourbar.synthesis.seeds import DEGENERATE_LINK, pose_frame, seed_designs, starting_designs
    pts = _coupler_poses([1.2, 1.35, 1.5, 1.62, 1.7, 1.74, 1.75], [0.3, 0.42, 0.5, 0.55, 0.56, 0.52, 0.45],
                         [10, 25, 38, 50, 64, 80, 95], ((0, 0), (0.05, 0.01), (-0.01, 0.04)))
    starts, n_exact = starting_designs(seed_designs(pts, n_space=16), 8)
    assert len(starts) == 8 and n_exact == 2
    res = synthesize(pts)
    assert res.success, res.message
    size = pose_frame(pts)[3]
    assert min(res.unloaded.link_lengths.values()) >= DEGENERATE_LINK * size
    assert "2 from exact dyads" in res.message
