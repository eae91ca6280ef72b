"""Tests of fourbar.integrated: integrated multi-start synthesis with the selection conditions
as constraints, and the pose error of a mechanism (rigid and elastic links)."""
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor

import numpy as np
import pytest

from fourbar.elastic import cantilever_deflection, euler_critical_load
from fourbar.examples import paper_example
from fourbar.integrated import FEASIBILITY_TOL, IntegratedResult, integrated_synthesis, pose_error
from fourbar.kinematics import FourBar
from fourbar.objective import constraint_margins, objective
from fourbar.poses import displacement_matrices
from fourbar.statics import static_loads

# A known crank-rocker: crank 1, coupler 3.5, follower 3, ground 4 (s + l = 5 < 6.5, crank
# shortest); transmission angle 54.3-100.3 deg over the full turn.
A0, B0 = np.array([0.0, 0.0]), np.array([4.0, 0.0])
R, C, F = 1.0, 3.5, 3.0
LOCAL = np.array([[1.0, 1.2], [1.6, 1.5], [2.2, 1.1]])     # p, q, r in the coupler frame (origin a1, x to b1)


def position(theta, branch=1):
    """Own position analysis by circle intersection: a1, b1 and the coupler points p, q, r."""
    a1 = A0 + R * np.array([np.cos(theta), np.sin(theta)])
    d = B0 - a1
    dist = np.linalg.norm(d)
    x = (C * C - F * F + dist * dist) / (2 * dist)
    h = np.sqrt(C * C - x * x)
    u = d / dist
    b1 = a1 + x * u + branch * h * np.array([-u[1], u[0]])
    e = (b1 - a1) / C
    rot = np.array([[e[0], -e[1]], [e[1], e[0]]])
    return a1, b1, a1 + LOCAL @ rot.T


def sampled(thetas, branch=1):
    out = [position(t, branch) for t in thetas]
    a1, b1 = out[0][0], out[0][1]
    return {"a0": A0, "a1": a1, "b0": B0, "b1": b1}, np.array([o[2] for o in out])


THETAS = np.radians([20.0, 60.0, 100.0, 150.0, 210.0, 280.0])


def assert_feasible(res, points, load_case, mu=(40.0, 140.0)):
    """Every margin >= -1e-8, and the FourBar check of type, transmission range and branch."""
    assert isinstance(res, IntegratedResult)
    assert res.success, res.message
    for name, m in res.margins.items():
        assert np.all(np.asarray(m) >= -FEASIBILITY_TOL), (name, m)
    D = displacement_matrices(points)
    if load_case is not None:
        assert np.all(constraint_margins(res.x, D, points[:, 1], load_case) >= -FEASIBILITY_TOL)
    assert res.objective == pytest.approx(float(objective(res.x, D)))
    fb = FourBar(**res.mechanism)
    assert fb.grashof_type == res.grashof_type == "crank-rocker"
    lo, hi = fb.transmission_angle_range()
    assert (lo, hi) == pytest.approx(res.transmission_angle_range)
    assert mu[0] - 1e-6 <= lo < hi <= mu[1] + 1e-6
    sampled_mu = fb.transmission_angle(np.linspace(0, 2 * np.pi, 3601))   # the whole turn assembles
    assert mu[0] - 1e-6 <= sampled_mu.min() and sampled_mu.max() <= mu[1] + 1e-6
    ca = fb.crank_angles(D)
    assert not ca.branch_defect and not res.branch_defect
    assert not ca.order_defect and not res.order_defect
    assert 1 <= res.n_feasible <= res.n_starts


def test_rigid_synthesis_recovers_a_known_crank_rocker():
    mech, pts = sampled(THETAS)
    res = integrated_synthesis(pts, None, n_starts=12, seed=1)
    assert_feasible(res, pts, None)
    assert res.objective < 1e-20
    x_true = np.concatenate([mech[k] for k in ("a0", "a1", "b0", "b1")])
    assert np.allclose(res.x, x_true, atol=1e-8)                # over-determined (6 poses): unique
    assert res.pose_error.worst < 1e-9
    assert np.all(np.abs(res.pose_error.rotation_error) < 1e-7)
    assert res.pose_error.elastic_max_distance is None          # rigid: no load case
    assert set(res.margins) >= {"branch", "order: step", "transmission: mu >= mu_min"}


def test_the_polish_runs_on_near_exact_problems_only(monkeypatch):
    """The last SLSQP run (ftol 0) follows on an exact problem, where it takes eq 26 below 1e-20,
    and not on the paper's example (eq 26 / L^4 = 0.19, ftol 1e-12: nothing left to gain)."""
    from fourbar.studies import integrated as integrated_module
    calls, real = [], integrated_module.run_start

    def counted(task):
        calls.append(task)
        return real(task)
    monkeypatch.setattr(integrated_module, "run_start", counted)
    _, pts = sampled(THETAS)
    exact = integrated_synthesis(pts, None, n_starts=12, seed=1, progress=False)
    assert len(calls) == 1 and calls[0].options["ftol"] == 0.0 and exact.objective < 1e-20
    calls.clear()
    ex = paper_example()
    inexact = integrated_synthesis(ex.points, ex.load_case, n_starts=8, displacements="affine", progress=False)
    assert inexact.success and calls == []


def test_poses_met_clockwise_and_on_the_other_branch():
    """The crank may turn either way, and either assembly branch may be the right one."""
    mech, pts = sampled(THETAS[::-1], branch=-1)
    res = integrated_synthesis(pts, None, n_starts=12, seed=2)
    assert_feasible(res, pts, None)
    assert res.objective < 1e-20 and res.pose_error.worst < 1e-9 and res.pose_error.branch == -1


def test_executor_gives_the_same_answer_and_no_feasible_start_is_reported():
    mech, pts = sampled(THETAS)
    seq = integrated_synthesis(pts, None, n_starts=4, seed=3, order=False)
    with ThreadPoolExecutor(2) as pool:
        par = integrated_synthesis(pts, None, n_starts=4, seed=3, order=False, executor=pool)
    assert np.array_equal(seq.x, par.x) and seq.n_feasible == par.n_feasible
    assert np.array_equal(seq.start_objectives, par.start_objectives)
    assert "order: step" not in seq.margins
    # one SLSQP iteration, and a transmission angle within 1 deg of 90 over a whole turn: no start
    # is feasible (the seeds include the exact dyads of these poses, which violate the angle)
    bad = integrated_synthesis(pts, None, n_starts=2, seed=0, mu_min=89.5, mu_max=90.5, options={"maxiter": 1})
    assert not bad.success and bad.n_feasible == 0 and "no feasible start" in bad.message


def test_pose_error_is_zero_on_own_poses_and_grows_with_a_perturbed_pivot():
    mech, pts = sampled(THETAS)
    pe = pose_error(mech, pts)
    assert pe.branch == 1
    assert pe.worst < 1e-9 and np.all(np.abs(pe.rotation_error) < 1e-7)
    assert np.allclose(np.mod(pe.theta - THETAS + np.pi, 2 * np.pi) - np.pi, 0.0, atol=1e-9)
    # the same angles as FourBar.crank_angles (its refined least-squares fit on each pose's branch)
    ca = FourBar(**mech, coupler_points=pts[0]).crank_angles(displacement_matrices(pts))
    assert np.allclose(np.mod(pe.theta - ca.theta + np.pi, 2 * np.pi) - np.pi, 0.0, atol=1e-9)
    # same answer from a FourBar and from the design vector
    x = np.concatenate([mech[k] for k in ("a0", "a1", "b0", "b1")])
    assert pose_error(FourBar(**mech), pts).worst < 1e-9 and pose_error(x, pts).worst < 1e-9
    errs = []
    for delta in (0.01, 0.05, 0.2):
        bad = dict(mech, b0=mech["b0"] + (delta, 0.0))
        errs.append(pose_error(bad, pts).worst)
    assert errs[0] > 1e-4 and errs[0] < errs[1] < errs[2]
    bad = dict(mech, a0=mech["a0"] + (0.0, 0.05))
    assert pose_error(bad, pts).worst > 1e-3


def test_pose_error_on_the_other_branch_and_bad_input():
    mech, pts = sampled(THETAS, branch=-1)
    pe = pose_error(mech, pts)
    assert pe.branch == -1 and pe.worst < 1e-9
    assert pose_error(mech, pts, branch=1).worst > 0.1          # the other circuit misses the poses
    with pytest.raises(ValueError):
        pose_error(np.zeros(7), pts)
    with pytest.raises(ValueError, match="grashof must be one of"):
        integrated_synthesis(pts, None, grashof="drag-link", n_starts=2)
    with pytest.raises(ValueError, match="pose_tolerance"):
        integrated_synthesis(pts, None, n_starts=2, pose_tolerance=0.0)
    with pytest.raises(ValueError):
        integrated_synthesis(pts, None, n_starts=0)
    with pytest.raises(ValueError):
        integrated_synthesis(pts, None, mu_min=100.0, mu_max=90.0, n_starts=2)


def test_elastic_pose_error_of_the_paper_mechanism():
    ex = paper_example()
    pe = pose_error(ex.mechanism_corrected, ex.points, ex.load_case)
    assert pe.max_distance[0] < 1e-9                          # pose 1 defines the coupler
    assert pe.worst > 0.1                                     # the paper's mechanism misses poses 5-8
    assert pe.elastic_max_distance is not None and pe.elastic_note == ""
    # the deflection moves the coupler points, by a small amount
    moved = np.linalg.norm(pe.elastic_points - pe.points, axis=-1)
    assert np.all(moved > 0) and np.all(moved < 0.1)


def _check_paper_conditions(res, ex):
    """Every condition of the paper's example, checked with the statics and elastic modules at
    the prescribed poses (where constraints 18, 21, 25 act) and at the configurations reached."""
    lc, pts = ex.load_case, ex.points
    D = displacement_matrices(pts)
    assert_feasible(res, pts, lc)
    m = res.mechanism
    hom = lambda p: np.append(p, 1.0)  # noqa: E731
    a1j = np.array([Dj[:2] @ hom(m["a1"]) for Dj in D])
    b1j = np.array([Dj[:2] @ hom(m["b1"]) for Dj in D])
    pe = res.pose_error
    ca = FourBar(**m, coupler_points=pts[0]).crank_angles(D)        # pose_error's 1-D fit agrees
    assert np.allclose(np.mod(pe.theta - ca.theta + np.pi, 2 * np.pi) - np.pi, 0.0, atol=1e-5)
    for a1, b1, q in ((a1j, b1j, pts[:, 1]), (None, None, pe.points[:, 1])):
        if a1 is None:                                         # reached configurations
            asm = FourBar(**m).assemble(pe.theta, branch=pe.branch)
            a1, b1 = asm.a1, asm.b1
        # No slack at the reached configurations either: constraints 18, 21, 25 act only at the
        # prescribed poses, but the optimum leaves them inactive (utilisations ~0.86, 0.78, 0.78
        # there; the active constraints are the transmission-angle limits) and the reached
        # configurations (worst pose error ~0.085 in) use ~0.89, 0.85, 0.82.
        s = static_loads(m["a0"], a1, m["b0"], b1, q, lc.force)
        assert np.all(np.abs(s.torque) <= lc.tau_max)
        L = np.linalg.norm(a1 - m["a0"], axis=-1)
        defl = np.abs(cantilever_deflection(s.crank_transverse_load, L, lc.crank.E, lc.crank.second_moment))
        assert np.all(defl <= lc.delta_max)
        Lf = np.linalg.norm(b1 - m["b0"], axis=-1)
        assert np.all(s.follower_force <= euler_critical_load(lc.follower.E, lc.follower.second_moment, Lf))
    assert pe.elastic_max_distance is not None
    assert np.all(np.isfinite(pe.elastic_max_distance))
    paper = pose_error(ex.mechanism_corrected, pts, lc)
    assert res.objective < float(objective(ex.design_vector(), D))
    assert pe.worst < paper.worst


@pytest.fixture(scope="module")
def paper_runs():
    """Two independent runs on the paper's example: 24 starts of seed 3 in this process, and the
    run the reproduce report uses (64 starts, seed 0) on two worker processes; both with the
    paper's eq 3 displacements, as the report."""
    ex = paper_example()
    few = integrated_synthesis(ex.points, ex.load_case, n_starts=24, seed=3, displacements="affine", progress=False)
    with ProcessPoolExecutor(2) as pool:
        default = integrated_synthesis(ex.points, ex.load_case, seed=0, executor=pool, displacements="affine",
                                       progress=False)
    return ex, few, default


def _stop_tol(ex, res):
    """SLSQP stops a start when eq 26 / length^4 changes by less than ftol = 1e-12 (the default
    options): relative to the objective that is ftol length^4 / f. Runs and starts that end at
    the same minimum agree to a few times this."""
    length = float(np.ptp(ex.points.reshape(-1, 2), axis=0).max())
    return 1e-12 * length ** 4 / res.objective


def test_paper_example_integrated_few_starts(paper_runs):
    ex, few, _ = paper_runs
    _check_paper_conditions(few, ex)


def test_paper_example_integrated_default_run(paper_runs):
    ex, few, res = paper_runs
    _check_paper_conditions(res, ex)
    assert res.n_starts == 64 and res.n_feasible >= 10
    # below the paper's mechanism (eq 26 at its design vector; also in _check_paper_conditions)
    assert res.objective < float(objective(ex.design_vector(), displacement_matrices(ex.points)))
    # independent runs (other seed, other starts, with and without an executor) reach the same
    # optimum, and within each run more than one start reaches it
    tol = 10 * _stop_tol(ex, res)                                   # ~2e-9
    assert few.objective == pytest.approx(res.objective, rel=tol)
    np.testing.assert_allclose(few.x, res.x, rtol=0, atol=1e-5)     # 1e-5 in; Table 1 is rounded to 6e-4 in
    for run in (few, res):
        starts = np.asarray(run.start_objectives)
        assert np.sum(starts <= run.objective * (1 + tol)) >= 2, starts[:4]


def test_selection_margins_closed_forms_on_the_known_crank_rocker():
    """The program's selection margins at the known crank-rocker (poses at THETAS), against closed
    forms: Grashof per perimeter, transmission extremes, branch sines at a1_j and the crank's turns."""
    from dataclasses import replace
    from fourbar.studies.integrated_program import MU_MARGIN, Start, Task
    mech, pts = sampled(THETAS)
    D = displacement_matrices(pts)
    x = np.concatenate([mech[k] for k in ("a0", "a1", "b0", "b1")])
    task = Task(pts, D, None, x, None, "crank-rocker", (40.0, 140.0), 1e-3, 1.0, True, {})
    start = Start(task)
    assert start.s_branch == 1.0 and start.s_order is None
    m = start.margins(x, 1.0)
    G, P = 4.0, R + C + F + 4.0
    np.testing.assert_allclose(m.grashof[0], np.array([C - R, F - R, G - R, F + G - R - C, C + G - R - F,
                                                       C + F - R - G]) / P - 1e-3, rtol=1e-12)
    lo, hi = FourBar(**mech).transmission_angle_range()       # 54.3 .. 100.3 deg
    mu = np.degrees(np.arccos([np.cos(np.radians(40.0 + MU_MARGIN)) - m.transmission[0][0],
                               m.transmission[0][1] + np.cos(np.radians(140.0 - MU_MARGIN))]))
    np.testing.assert_allclose(mu, [lo, hi], rtol=1e-12)
    sines = []
    for t in THETAS:                                           # own position analysis
        a1, b1, _ = position(t)
        u, v = B0 - a1, b1 - a1
        sines.append((u[0] * v[1] - u[1] * v[0]) / (np.linalg.norm(u) * np.linalg.norm(v)))
    np.testing.assert_allclose(m.branch[0], np.array(sines) - 1e-3, rtol=1e-10)
    steps = np.diff(THETAS)
    np.testing.assert_allclose(m.order_step[0], np.sin(steps), rtol=1e-10)
    np.testing.assert_allclose(m.order_total[0], [2 * np.pi - (THETAS[-1] - THETAS[0])], rtol=1e-12)
    clockwise = Start(replace(task, signs=(1.0, -1.0))).margins(x)  # the other direction: every step fails
    assert np.all(clockwise.order_step[0] < 0) and clockwise.order_total[0][0] > 2 * np.pi


def test_program_jacobian_vs_central_differences():
    """The stacked constraint Jacobian of one start (eqs 18, 21, 25 and every selection margin, with
    the branch and order signs applied) against central differences of its margins, h = 1e-5 in.
    Tolerance as in tests/test_generated.py: F (100 h^2 / (6 L^3) + 4 eps / h) with L = 1 in (every
    length here is longer), F = max(1, |margin|) per row."""
    from fourbar.studies.integrated_program import Start, Task
    ex = paper_example()
    D = displacement_matrices(ex.points)
    x = np.array([0.05866, 0.47957, 1.53607, 2.81032, 6.74522, -0.03918, 7.49779, 3.87817])  # near the optimum
    for signs in ((1.0, 1.0), (-1.0, -1.0)):
        start = Start(Task(ex.points, D, ex.load_case, x, None, "crank-rocker", (40.0, 140.0), 1e-3, 1.0, True, {},
                           signs))
        c, J = start._eval(x)[2:]
        assert J.shape == (len(c), 8) and len(c) == 3 * 8 + 6 + 2 + 8 + 7 + 1
        h = 1e-5
        fd = np.stack([(start._eval(x + h * e)[2] - start._eval(x - h * e)[2]) / (2 * h) for e in np.eye(8)], -1)
        tol = np.maximum(1.0, np.abs(c))[:, None] * (100 * h**2 / 6 + 4 * np.finfo(float).eps / h)
        assert np.all(np.abs(J - fd) <= tol), np.abs(J - fd).max()


def test_thread_executor_leaves_the_warning_filters_as_they_were():
    """Starts in worker threads: no process-wide warnings filter is left behind (catch_warnings is
    not thread-safe; the starts use errstate there), and the answer is the serial one."""
    import warnings
    from concurrent.futures import ThreadPoolExecutor
    ex = paper_example()
    before = list(warnings.filters)
    serial = integrated_synthesis(ex.points, ex.load_case, n_starts=8, progress=False, displacements="affine")
    for _ in range(3):
        with warnings.catch_warnings(record=True) as seen:
            warnings.simplefilter("always")
            inside = list(warnings.filters)
            with ThreadPoolExecutor(4) as pool:
                res = integrated_synthesis(ex.points, ex.load_case, n_starts=8, progress=False,
                                           displacements="affine", executor=pool)
            assert list(warnings.filters) == inside
        assert not [w for w in seen if issubclass(w.category, RuntimeWarning)]
        assert np.array_equal(res.x, serial.x)
    assert list(warnings.filters) == before


def test_a_pose_the_mechanism_cannot_reach_is_explained_in_the_message(monkeypatch):
    """Where the chosen mechanism cannot reach a pose on its branch (distance inf) the message says
    why (the PoseError's note), not only "worst pose error inf"."""
    import dataclasses
    import fourbar.studies.integrated as integrated_module
    real = integrated_module.loaded_pose_errors
    note = "pose(s) [3] cannot be reached on branch 1: the crank does not turn far enough; their distances are inf"

    def unreachable(fb, x, points, load_case, compensate):
        pe, loaded = real(fb, x, points, load_case, compensate)
        ok = np.ones(len(points), bool)
        ok[2] = False
        return dataclasses.replace(pe, reachable=ok, note=note, max_distance=np.where(ok, pe.max_distance, np.inf)), loaded
    monkeypatch.setattr(integrated_module, "loaded_pose_errors", unreachable)
    ex = paper_example()
    res = integrated_synthesis(ex.points, None, n_starts=2, progress=False)
    assert res.worst_pose_error == np.inf and not res.reached
    assert f"worst pose error inf ({note})" in res.message, res.message


def test_a_design_over_a_limit_where_it_is_gives_way_to_the_next_that_holds_every_limit():
    """The paper's example, any drive type: the best design (the rocker program's, eq 26 = 0.0135) misses
    the poses and, at the configurations it reaches, deflects its crank just over delta_max; the
    next distinct design that passes the FourBar check holds every limit there and is reported,
    the message saying why. Checked by virtual work on an independent position analysis at the
    reached crank angles: the crank's tip deflection |T| L^2 / (3 E I) within delta_max."""
    from oracles import torque_by_virtual_work
    ex = paper_example()
    lc = ex.load_case
    res = integrated_synthesis(ex.points, lc, grashof=None, displacements="affine", progress=False)
    assert res.success and not res.reached, res.message
    assert ("the best design that passes the FourBar check (eq 26 = 0.01345, from the rocker program) misses the "
            "poses and exceeds a limit where it is (deflection utilisation 1.001" in res.message), res.message
    T = torque_by_virtual_work(res.x, ex.points[0], res.pose_error.theta, lc.force)
    L = np.linalg.norm(res.x[2:4] - res.x[0:2])
    I = np.pi * lc.crank.diameter ** 4 / 64
    assert np.max(T) <= lc.tau_max * (1 + 1e-6)
    assert np.max(T * L ** 2 / (3 * lc.crank.E * I)) <= lc.delta_max * (1 + 1e-6)


def test_a_margin_missed_on_the_given_poses_by_the_frames_rounding_is_solved_again(monkeypatch):
    """A design feasible in the poses' own frame that misses a margin on the user's poses (there the
    frame's rounding moves a design lying on a constraint; here a margin made to read -1e-6 the first
    time the user's poses are judged) is solved again on the user's poses from it: the result holds,
    and says so."""
    from fourbar.studies import integrated as integrated_module
    from fourbar.synthesis.lockstep import VALUES
    real, seen = integrated_module.program_values, []

    def first_short(x, task, s_branch, s_order, part=None):
        out = real(x, task, s_branch, s_order, part)
        if part == VALUES and task.centre is not None and not seen:        # the user's poses, first time
            seen.append(True)
            out = (out[0], out[1] - 1e-6)
        return out
    monkeypatch.setattr(integrated_module, "program_values", first_short)
    ex = paper_example()
    res = integrated_synthesis(ex.points, ex.load_case, n_starts=8, displacements="affine", progress=False)
    assert seen and res.success and res.constraints_hold
    assert "solved again on the given poses" in res.message
    monkeypatch.setattr(integrated_module, "program_values", real)
    plain = integrated_synthesis(ex.points, ex.load_case, n_starts=8, displacements="affine", progress=False)
    assert "solved again on the given poses" not in plain.message
    np.testing.assert_allclose(res.objective, plain.objective, rtol=1e-8)
