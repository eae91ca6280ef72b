"""Integrated synthesis on anyone's poses: every drive type, honest results, the frame drops out.

The planted problems (benchmarks/problems/planted.json, written by make_planted.py) come from a
crank-rocker, a drag link and a non-Grashof linkage driven over part of a turn. Each must be
recovered with ``grashof=None``; the pose error is checked by an independent position analysis
written here (circle intersection and a dense scan of the crank angle).
"""
import json
from pathlib import Path

import numpy as np
import pytest

import fourbar
from fourbar.__main__ import main
from fourbar.design.posefile import read_poses
from oracles import scan_pose_error

ROOT = Path(__file__).resolve().parents[1]
PROBLEMS = ROOT / "benchmarks" / "problems"
PLANTED = json.loads((PROBLEMS / "planted.json").read_text())


def _problem(name):
    info = PLANTED[name]
    return info, read_poses(PROBLEMS / info["file"]).points


@pytest.mark.parametrize("name", sorted(PLANTED))
def test_planted_problems_recovered_with_any_drive_type(name):
    info, pts = _problem(name)
    size = fourbar.model.poses.pose_size(pts)
    res = fourbar.integrated_synthesis(pts, None, grashof=None, mu_min=5.0, mu_max=175.0, n_starts=16,
                                       progress=False)
    assert res.success and res.reached, res.message
    assert res.worst_pose_error < 1e-6 * size
    # independent: a scan of 40000 crank angles resolves the angle to 1.6e-4 rad, so its own error is
    # below (crank + coupler-point arm) * 1e-4; 1e-3 of the size bounds it here
    assert scan_pose_error(res.mechanism, pts, n=40000).max() < 1e-3 * size
    truth = info["grashof_type"]
    assert res.grashof_type in (truth, fourbar.FourBar(*(np.asarray(res.mechanism[k]) for k in
                                                          ("a0", "a1", "b0", "b1"))).grashof_type)


def test_a_drive_type_that_cannot_reach_the_poses_says_so():
    """The rocker's poses with a crank-rocker required: feasible designs may exist, but they miss
    the poses; the result says so with the number."""
    _, pts = _problem("planted_rocker_mm")
    res = fourbar.integrated_synthesis(pts, None, grashof="crank-rocker", n_starts=8, progress=False)
    assert not (res.success and res.reached)
    if not res.reached:
        assert "the poses are missed: worst pose error" in res.message
        assert f"{res.worst_pose_error:.4g}" in res.message


def test_synthesize_states_a_miss():
    """Five poses no four-bar reaches (a circle traversed by a translating triangle with a twist):
    synthesize's least-squares optimum misses them, and says how far."""
    t = np.linspace(0, 2 * np.pi, 7, endpoint=False)
    pts = fourbar.points_from_xytheta(3 * np.cos(t), 2 * np.sin(2 * t), 0.8 * np.sin(3 * t),
                                      local_points=[(0, 0), (0.5, 0), (0, 0.5)])
    res = fourbar.synthesize(pts)
    assert not res.reached and res.worst_pose_error > res.pose_tolerance
    assert "the poses are missed" in res.message and f"{res.worst_pose_error:.4g}" in res.message


def _moved(points, angle, shift, scale=1.0):
    c, s = np.cos(angle), np.sin(angle)
    R = np.array([[c, -s], [s, c]])
    return scale * (np.asarray(points) @ R.T) + shift


@pytest.mark.parametrize("angle, shift, scale", [(0.65, (13.0, -7.0), 1.0), (2.1, (-250.0, 40.0), 1e-3)])
def test_the_frame_drops_out(angle, shift, scale):
    """Rotating, moving and scaling the whole problem gives the same objective (over scale^4)
    and the same design mapped back, with the default starts."""
    _, pts = _problem("planted_double_crank_mm")
    kw = dict(grashof=None, mu_min=5.0, mu_max=175.0, n_starts=8, progress=False)
    a = fourbar.integrated_synthesis(pts, None, **kw)
    b = fourbar.integrated_synthesis(_moved(pts, angle, shift, scale), None, **kw)
    size = fourbar.model.poses.pose_size(pts)
    assert a.success and b.success
    np.testing.assert_allclose(b.objective / scale ** 4, a.objective, atol=1e-12 * size ** 4)
    for k in ("a0", "a1", "b0", "b1"):
        np.testing.assert_allclose(b.mechanism[k], _moved(a.mechanism[k], angle, shift, scale), atol=1e-6 * size * scale)
    sa, sb = fourbar.synthesize(pts), fourbar.synthesize(_moved(pts, angle, shift, scale))
    np.testing.assert_allclose(sb.fun / scale ** 4, sa.fun, atol=1e-12 * size ** 4)


def test_dask_cluster_equals_serial():
    distributed = pytest.importorskip("distributed")
    _, pts = _problem("planted_crank_rocker_mm")
    kw = dict(grashof="crank-rocker", mu_min=30.0, mu_max=150.0, n_starts=4, progress=False)
    serial = fourbar.integrated_synthesis(pts, None, **kw)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False, dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        remote = fourbar.integrated_synthesis(pts, None, executor=client.get_executor(), **kw)
    np.testing.assert_array_equal(remote.x, serial.x)
    assert remote.objective == serial.objective and remote.message == serial.message


def test_seeded_synthesize_lockstep_equals_sequential():
    """synthesize without x0 solves its seeded starts in lock-step (one vectorized evaluation per
    iteration for all); the same starts solved one after another give the same designs."""
    from fourbar.synthesis import program
    info, pts = _problem("planted_double_crank_mm")
    _, progs, _, frame = program._seeded_programs(pts, None, None, None, "SLSQP", "exact", None, "auto", False, None,
                                                  4, 0)
    lockstep = program.run_programs(progs)
    sequential = [p.with_start(p.x0).solve() for p in progs]
    for a, b in zip(lockstep, sequential):
        np.testing.assert_array_equal(a.x, b.x)
        assert a.fun == b.fun and a.message == b.message
    res = fourbar.synthesize(pts, n_starts=4)
    assert res.success and res.reached and res.n_starts == 4
    # the answer is the best start's, solved again on the user's poses (exact here: ~1e-21)
    best = min(r.fun for r in lockstep if r.success) * frame.size ** 4
    assert res.fun <= max(best, 1e-16 * frame.size ** 4)


from hypothesis import given, settings, strategies as st  # noqa: E402


@settings(max_examples=5, deadline=None, derandomize=True)   # the same examples on every run (CI)
@given(k=st.integers(-6, 6), angle=st.floats(-np.pi, np.pi), shift=st.tuples(st.floats(-3, 3), st.floats(-3, 3)))
def test_integrated_synthesis_in_any_unit_and_frame(k, angle, shift):
    """Lengths times 10^k with a consistent load case (E / s^2, tau_max s, delta_max s, diameters
    s, the force rotated with the frame), the frame rotated and moved (by up to 3 poses' sizes, in
    the new unit), with the same starts: the same design mapped back, to 1e-6 of the poses' size."""
    _, pts = _problem("planted_crank_rocker_mm")
    size = fourbar.model.poses.pose_size(pts)
    s = 10.0 ** k
    lc = fourbar.LoadCase(force=(0.0, -200.0), tau_max=3e4, delta_max=0.5, crank=fourbar.RoundRod(2e5, 10.0),
                          follower=fourbar.RoundRod(2e5, 8.0))
    c, sn = np.cos(angle), np.sin(angle)
    lc_s = fourbar.LoadCase(force=(200.0 * sn, -200.0 * c), tau_max=3e4 * s, delta_max=0.5 * s,
                            crank=fourbar.RoundRod(2e5 / s ** 2, 10.0 * s), follower=fourbar.RoundRod(2e5 / s ** 2, 8.0 * s))
    kw = dict(grashof="crank-rocker", mu_min=30.0, mu_max=150.0, n_starts=4, progress=False)
    a = fourbar.integrated_synthesis(pts, lc, **kw)
    b = fourbar.integrated_synthesis(_moved(pts, angle, np.asarray(shift) * size * s, s), lc_s, **kw)
    assert a.success == b.success and a.reached == b.reached
    for key in ("a0", "a1", "b0", "b1"):
        np.testing.assert_allclose(b.mechanism[key], _moved(a.mechanism[key], angle, np.asarray(shift) * size * s, s),
                                   atol=1e-6 * size * s)


def test_a_collapsed_design_is_no_success():
    """Both fixed pivots on one point (ground ~1e-9) meet every smooth margin of a double-crank
    program (the reviewer's case): the independent check calls it degenerate, never a success."""
    from fourbar.studies.integrated import _degenerate, DRIVES
    _, pts = _problem("planted_double_crank_mm")
    fb = fourbar.FourBar((0.0, 0.0), (30.0, 5.0), (1e-9, 0.0), (10.0, 40.0), coupler_points=pts[0])

    class _T:
        points = pts
    assert "degenerate design" in _degenerate(fb, _T) and "ground" in _degenerate(fb, _T)
    good = fourbar.FourBar(*(np.asarray(PLANTED["planted_double_crank_mm"][k]) for k in ("a0", "a1", "b0", "b1")),
                           coupler_points=pts[0])
    assert _degenerate(good, _T) == ""
    res = fourbar.integrated_synthesis(pts, None, grashof=None, mu_min=5.0, mu_max=175.0, n_starts=8, progress=False)
    found = fourbar.FourBar(*(np.asarray(res.mechanism[k]) for k in ("a0", "a1", "b0", "b1")), coupler_points=pts[0])
    assert res.success and _degenerate(found, _T) == "", res.message
    # any type: the double-crank program's full turn (the planted drag link) beats the rocker's
    assert res.grashof_type == "double-crank" and res.drive == DRIVES[0] and "over the whole turn" in res.summary()


@pytest.mark.parametrize("n_poses", [3, 4, 5])
def test_few_poses_are_seeded_and_solved(n_poses):
    """3 poses (a 2-parameter family of dyads: center points over the box), 4 (the center-point
    curve), 5 (Burmester points): the seeds hold exact dyad pairs, none degenerate, and the
    default synthesize reaches the poses for 4 and 5; for 3, where every pair is exact but most
    have circuit or order defects, it may not, and then it says so with the number."""
    from fourbar.synthesis.seeds import DEGENERATE_LINK, seed_designs
    _, pts = _problem("planted_crank_rocker_mm")
    pts = pts[:n_poses]
    seeds = seed_designs(pts)
    assert "exact" in seeds.origin
    piv = seeds.x.reshape(-1, 4, 2)
    assert min(np.linalg.norm(piv[:, j] - piv[:, i], axis=-1).min()
               for i, j in ((0, 1), (1, 3), (2, 3), (0, 2))) >= DEGENERATE_LINK * seeds.size
    res = fourbar.synthesize(pts)
    assert res.success, res.message
    if n_poses > 3:
        assert res.reached, res.message
    else:
        assert res.reached or f"worst pose error {res.worst_pose_error:.4g}" in res.message


def test_any_drive_type_is_never_worse_than_one_type():
    """``grashof=None`` runs the crank-rocker, double-crank and rocker programs from the same
    starts and reports the best: never worse than a search limited to one type. On this 5-pose
    set (mm) the rocker program alone, which any type used to be, ends at 111,042 with 12 starts;
    the double-crank program finds 106,802."""
    t = np.radians([0, -15, -35, -60, -90])
    pts = fourbar.points_from_xytheta(np.array([0, 40, 85, 120, 150.0]), np.array([0, 25, 35, 30, 10.0]), t,
                                      local_points=[(0, 0), (30, 0), (0, 20)])
    kw = dict(n_starts=12, progress=False)
    one = {g: fourbar.integrated_synthesis(pts, None, grashof=g, **kw) for g in ("crank-rocker", "double-crank", "rocker")}
    best = min(r.objective for r in one.values() if r.success)
    anyt = fourbar.integrated_synthesis(pts, None, grashof=None, **kw)
    assert anyt.success, anyt.message
    assert anyt.objective <= best < one["rocker"].objective
    assert anyt.grashof_type == "double-crank" and anyt.drive == "full turn"
    assert "from the double-crank program" in anyt.message and anyt.n_starts == 3 * 12


PICK_AND_PLACE = "# units: mm\nx,y,angle\n0,0,0\n40,25,-10\n90,40,-20\n140,35,-30\n185,15,-40\n210,-10,-45\n"


@pytest.mark.parametrize("angle, shift", [(0.0, (1000.0, -500.0)), (0.65, (3.0, 4.0)), (np.pi, (0.0, 0.0))])
def test_a_loaded_multistart_does_not_depend_on_the_frame(tmp_path, angle, shift):
    """A reviewer's 6-pose pick-and-place set (mm) under a load, 8 starts: moved by (1000, -500)
    mm, or rotated, with the force rotated alike, the same design comes back. Before the search
    ran in the poses' own frame (seeds.CanonicalFrame), the integrated synthesis found objective
    24,702 here, 131,500 moved and 82,888 rotated by 0.65 rad: round-off steered the starts."""
    (tmp_path / "pnp.csv").write_text(PICK_AND_PLACE)
    pts = read_poses(tmp_path / "pnp.csv").points
    size = fourbar.model.poses.pose_size(pts)
    c, s = np.cos(angle), np.sin(angle)

    def load(force):
        return fourbar.LoadCase(force=force, tau_max=2000.0, delta_max=1e-3, crank=fourbar.RoundRod(2e5, 10.0),
                                follower=fourbar.RoundRod(2e5, 8.0))
    moved = _moved(pts, angle, shift)
    force = np.array([0.0, -50.0])
    for run in (lambda p, f: fourbar.integrated_synthesis(p, load(f), n_starts=8, progress=False),
                lambda p, f: fourbar.synthesize(p, load(f))):
        a, b = run(pts, force), run(moved, np.array([[c, -s], [s, c]]) @ force)
        fa, fb = (getattr(r, "objective", None) or r.fun for r in (a, b))
        assert a.success == b.success and a.reached == b.reached
        np.testing.assert_allclose(fb, fa, rtol=1e-8)
        np.testing.assert_allclose(np.reshape(b.x, (4, 2)), _moved(np.reshape(a.x, (4, 2)), angle, shift),
                                   atol=1e-6 * size)
        assert abs(b.worst_pose_error - a.worst_pose_error) <= 1e-6 * size


@pytest.mark.parametrize("shift, scale", [((1000.0, -500.0), 1.0), ((3.0, 4.0), 25.4)])
def test_synthesize_with_bounds_does_not_depend_on_where_the_frame_is(shift, scale):
    """Bounds (in the user's axes) on a pick-and-place set (mm) under a load: moved, or in another
    length unit, with the bounds and the load case alike, synthesize's seeded search gives the same
    design (its frame keeps the user's axes, and takes the poses' origin and unit). In the user's
    frame it had ended at objective 58,695 here and 1.14e7 moved by (1000, -500) mm."""
    xya = np.array([[0, 0, 0], [40, 25, -10], [90, 40, -20], [140, 35, -30], [185, 15, -40], [210, -10, -45.0]])
    pts = fourbar.points_from_xytheta(xya[:, 0], xya[:, 1], np.radians(xya[:, 2]),
                                      local_points=[(0, 0), (30, 0), (0, 20)])
    size = fourbar.model.poses.pose_size(pts)

    def load(s):
        return fourbar.LoadCase(force=(0.0, -50.0), tau_max=5000.0 * s, delta_max=0.5 * s,
                                crank=fourbar.RoundRod(2e5 / s ** 2, 8.0 * s), follower=fourbar.RoundRod(2e5 / s ** 2, 8.0 * s))
    b = np.array([[-100.0, 300.0], [-150.0, 150.0]] * 4)
    t8 = np.tile(np.asarray(shift), 4)[:, None]
    a = fourbar.synthesize(pts, load(1.0), bounds=b)
    m = fourbar.synthesize(pts * scale + np.asarray(shift), load(scale), bounds=b * scale + t8)
    np.testing.assert_allclose(m.fun / scale ** 4, a.fun, rtol=1e-8)
    np.testing.assert_allclose(m.x, a.x * scale + t8[:, 0], atol=1e-6 * size * scale)
    assert a.success == m.success and a.reached == m.reached


FIVE_POSES = "# units: mm\nx,y,angle\n0,0,90\n30,45,60\n80,70,30\n130,60,0\n170,20,-20\n"


def test_a_shortest_link_is_held_and_checked(tmp_path, capsys):
    """min_link: no link shorter than it (a constraint of the program, re-checked on the FourBar).
    On this 5-pose set (mm) the best design without it has a 0.98 mm ground and a 1.3 mm coupler
    (above the 1 % degeneracy threshold); with min_link=5 every link, measured afresh from the
    pivots, is at least 5 mm, the margins are named, and the design command says it."""
    (tmp_path / "five.csv").write_text(FIVE_POSES)
    pts = read_poses(tmp_path / "five.csv").points

    def links(res):
        a0, a1, b0, b1 = np.reshape(res.x, (4, 2))
        return np.linalg.norm([a1 - a0, b1 - a1, b1 - b0, b0 - a0], axis=1)
    free = fourbar.integrated_synthesis(pts, None, grashof=None, n_starts=16, progress=False)
    assert links(free).min() < 5.0
    held = fourbar.integrated_synthesis(pts, None, grashof=None, n_starts=16, progress=False, min_link=5.0)
    assert held.constraints_hold, held.message
    assert links(held).min() >= 5.0 * (1 - 1e-6)
    names = [f"link: {k} >= min_link" for k in ("crank", "coupler", "follower", "ground")]
    assert all(n in held.margins and held.margins[n] >= -1e-8 for n in names)
    with pytest.raises(ValueError, match="min_link"):
        fourbar.integrated_synthesis(pts, None, n_starts=2, progress=False, min_link=-1.0)
    assert main(["design", str(tmp_path / "five.csv"), "--starts", "16", "--min-link", "5"]) in (0, 1)
    assert "(shortest allowed 5 mm)" in capsys.readouterr().out
    assert main(["design", str(tmp_path / "five.csv"), "--min-link", "-2"]) == 2
    assert "--min-link must be a finite length >= 0" in capsys.readouterr().err
