"""Joint design of sections and pivots (fourbar.design_sections): the paper's example designed
lighter than its sections at the same pose-error bound, exact Jacobians, active limits, unit
invariance, the pose-error proxy against pose_error, and chance constraints met in a fresh
Monte Carlo sample.

The bound of the paper comparison: the pose error (fourbar.pose_error) of the package's
synthesized mechanism for the paper's load case (fourbar.synthesize with the paper's diameters,
crank 3/4 in, follower 3/16 in); the paper-section design's volume is that mechanism's crank and
follower with those diameters.
"""
import json

import numpy as np
import pytest

import fourbar
from fourbar.examples import paper_example
from fourbar.model.poses import rigid_displacements
from fourbar.studies import joint_program as jp
from fourbar.studies.joint_design import JointDesign
from fourbar.design.posefile import read_poses
from fourbar.synthesis.program import DEFAULT_POSE_TOLERANCE
from fourbar.synthesis.seeds import DEGENERATE_LINK
from tests.test_invariance import scaled_load_case

EX = paper_example()
PTS, LC = EX.points, EX.load_case


@pytest.fixture(scope="module")
def paper():
    syn = fourbar.synthesize(PTS, LC)
    bound = fourbar.pose_error(syn.x, PTS).worst
    L = fourbar.FourBar(*syn.x.reshape(4, 2)).link_lengths
    paper_volume = np.pi / 4 * (LC.crank.diameter ** 2 * L["crank"] + LC.follower.diameter ** 2 * L["follower"])
    jd = fourbar.design_sections(PTS, LC, pose_error_bound=bound, x0=syn.x)
    return syn, bound, paper_volume, jd


def test_paper_example_is_lighter_and_meets_every_limit(paper):
    syn, bound, paper_volume, jd = paper
    assert syn.success and jd.success, jd.message
    check = jd.limit_check()
    assert check.ok and max(lim.max_utilisation for lim in check.limits) <= 1.0
    pe = fourbar.pose_error(jd.mechanism, PTS)
    assert np.all(pe.reachable) and pe.worst <= bound
    assert jd.worst_pose_error == pytest.approx(pe.worst)
    assert jd.link_volume < paper_volume
    fb = fourbar.FourBar(*jd.mechanism.reshape(4, 2)).link_lengths
    assert jd.link_volume == pytest.approx(np.pi / 4 * (jd.crank_diameter ** 2 * fb["crank"]
                                                        + jd.follower_diameter ** 2 * fb["follower"]))
    # no heavier than sizing the start mechanism's sections alone
    assert jd.link_volume <= fourbar.size_sections(syn.x, PTS, LC).link_volume * (1 + 1e-9)
    assert jd.pose_error_bound == bound and "missed" not in jd.message          # an explicit bound is honoured
    # the loaded pose error (refit crank angles) with the designed sections, reported beside the rigid one
    loaded = fourbar.pose_error(jd.mechanism, PTS, jd.load_case, elastic_angles="refit").worst_elastic
    assert jd.worst_loaded_pose_error == pytest.approx(loaded, rel=1e-12) and loaded > jd.worst_pose_error
    assert f"{loaded:.4g}" in jd.summary("in")


def test_shrinking_a_diameter_breaks_a_limit(paper):
    """KKT: the volume falls strictly with either diameter and the pose error does not depend on
    them, so at the optimum each diameter's limit (crank deflection, follower buckling) is active:
    1% thinner exceeds it."""
    _, _, _, jd = paper
    x, lc = jd.mechanism, jd.load_case
    D = fourbar.displacement_matrices(PTS)
    for change, limit in (({"crank_diameter": 0.99 * jd.crank_diameter}, "deflection"),
                          ({"follower_diameter": 0.99 * jd.follower_diameter}, "buckling")):
        thin = fourbar.model.limits.check_limits(x[0:2], fourbar.model.poses.moved(D, x[2:4]), x[4:6],
                                                 fourbar.model.poses.moved(D, x[6:8]), PTS[:, 1], lc.replace(**change))
        assert limit in thin.violated


def test_round_trip_and_summary(paper):
    jd = paper[3]
    back = JointDesign.from_dict(jd.to_dict())
    np.testing.assert_allclose(back.mechanism, jd.mechanism)
    assert back.limits == jd.limits and back.success == jd.success and back.link_volume == jd.link_volume
    assert back.load_case.crank.diameter == jd.crank_diameter
    text = jd.summary("in")
    assert "deflection" in text and "pose error" in text


def _cd(f, v, h):
    out = []
    for i in range(len(v)):
        e = np.zeros(len(v))
        e[i] = h[i]
        out.append((f(v + e) - f(v - e)) / (2 * h[i]))
    return np.stack(out, axis=-1)


@pytest.mark.parametrize("johnson", [False, True])
def test_utilisation_jacobian_matches_central_differences(johnson):
    lc = LC.replace(yield_strength=36e3) if johnson else LC
    x = EX.design_vector() * 0.7 + np.array([1.0, 1.2, 0.0, 0.5, 1.0, 0.0, 0.2, 0.0])
    D = fourbar.displacement_matrices(PTS)
    v = np.concatenate([x, [0.7, 0.45 if johnson else 0.2, 1.0, 1.0]])

    def u(v):
        c = lc.replace(E=lc.crank.E * v[10])
        return jp.utilisations(v[:8], D, PTS[:, 1], c, v[8], v[9], 30e3, force_factor=v[11])[0]

    J = jp.utilisations(v[:8], D, PTS[:, 1], lc, v[8], v[9], 30e3)[1]
    num = _cd(u, v, 1e-6 * np.maximum(np.abs(v), 1.0))
    np.testing.assert_allclose(J, num, rtol=1e-5, atol=1e-7 * np.abs(J).max())


def test_pose_error_proxy_and_volume_gradients():
    x = EX.design_vector()
    D = rigid_displacements(PTS)
    H = jp.pose_error_proxy(x, D, PTS)[1]
    num = _cd(lambda y: jp.pose_error_proxy(y, D, PTS)[0], x, np.full(8, 1e-6))
    np.testing.assert_allclose(H, num, rtol=1e-5, atol=1e-7 * np.abs(H).max())
    v = np.concatenate([x, [0.7, 0.2]])
    g = jp.volume(x, 0.7, 0.2)[1]
    np.testing.assert_allclose(g, _cd(lambda y: np.array(jp.volume(y[:8], y[8], y[9])[0]), v, np.full(10, 1e-6)),
                               rtol=1e-7)


def test_link_lengths_squared_match_the_mechanism_and_their_jacobian():
    x = EX.design_vector()
    l2, J = jp.link_lengths_squared(x)
    L = fourbar.FourBar(*x.reshape(4, 2)).link_lengths
    np.testing.assert_allclose(np.sqrt(l2), [L[k] for k in ("crank", "coupler", "follower", "ground")], rtol=1e-12)
    np.testing.assert_allclose(J, _cd(lambda y: jp.link_lengths_squared(y)[0], x, np.full(8, 1e-6)), rtol=1e-7)


@pytest.mark.parametrize("name", ["norton_example_5_2_in.csv", "mccarthy_soh_2011_table6_4_sofa_cm.csv",
                                  "mccarthy_soh_2011_table6_7_pedal_mm.csv"])
def test_problems_whose_least_volume_collapsed_a_link(name):
    """These once raised (a zero-length crank or follower from as_fourbar): now a result, either a
    failure that says why or a design whose links are all at least DEGENERATE_LINK x the pose size.
    The default bound is DEFAULT_POSE_TOLERANCE x the pose size. Where the synthesized start misses
    the poses the message names the start's miss; where it reaches them (Norton's, since the
    default starts mix exact and space-filling designs) it is the design, and no miss is claimed."""
    pts = read_poses(f"benchmarks/problems/{name}").points
    size = np.ptp(pts.reshape(-1, 2), 0).max()
    lc = fourbar.LoadCase(force=[0, -100.0], tau_max=100 * size, delta_max=0.01 * size,
                          crank=fourbar.RoundRod(2e5, 0.05 * size), follower=fourbar.RoundRod(2e5, 0.05 * size))
    jd = fourbar.design_sections(pts, lc)
    ps = fourbar.model.poses.pose_size(pts)
    assert jd.pose_error_bound == pytest.approx(DEFAULT_POSE_TOLERANCE * ps, rel=1e-12)
    e0 = fourbar.pose_error(fourbar.synthesize(pts, lc).x, pts).worst
    if e0 > jd.pose_error_bound:
        assert f"missed the poses by {e0:.4g}" in jd.message
    else:
        assert jd.success and "missed the poses" not in jd.message and jd.worst_pose_error <= jd.pose_error_bound
    lengths = np.sqrt(jp.link_lengths_squared(jd.mechanism)[0])
    if jd.success:
        assert np.all(lengths >= DEGENERATE_LINK * ps) and jd.worst_pose_error <= jd.pose_error_bound
    else:
        assert np.all(lengths >= DEGENERATE_LINK * ps) or "degenerate design" in jd.message
        assert "above the bound" in jd.message or "limits exceeded" in jd.message or "degenerate" in jd.message \
            or "does not reach" in jd.message


def test_pose_error_proxy_is_the_first_order_pose_error():
    """On an exact problem, a perturbed mechanism's real pose error (pose_error) and the proxy agree
    to first order (relative difference shrinking with the perturbation)."""
    fb = fourbar.FourBar([0.0, 0.0], [1.2, 0.9], [4.0, 0.3], [3.6, 2.9],
                         coupler_points=[[1.0, 2.5], [2.0, 3.0], [2.6, 2.2]])
    asm = fb.assemble(np.linspace(0.5, 1.6, 6))
    P = asm.points
    x0 = np.concatenate([fb.a0, asm.a1[0], fb.b0, asm.b1[0]])          # the pivots in the first pose
    assert fourbar.pose_error(x0, P).worst < 1e-12
    D = fourbar.displacement_matrices(P)
    gaps = []
    for eps in (1e-3, 1e-4):
        x = x0 + eps * np.array([1, -2, 0.5, 1, 2, -1, 0.3, 1])
        real = fourbar.pose_error(x, P).max_distance[1:]
        proxy = np.sqrt(jp.pose_error_proxy(x, D, P)[0].max(axis=1))[1:]
        gaps.append(np.max(np.abs(proxy - real) / real))
    assert gaps[1] < 0.2 * gaps[0] and gaps[1] < 1e-3


def test_unit_invariance():
    x0 = fourbar.synthesize(PTS, LC).x
    base = fourbar.design_sections(PTS, LC, pose_error_bound=2e-3, x0=x0)
    for s in (25.4, 1e-3):
        jd = fourbar.design_sections(PTS * s, scaled_load_case(LC, s), pose_error_bound=2e-3 * s, x0=x0 * s)
        assert jd.success == base.success
        np.testing.assert_allclose(jd.mechanism / s, base.mechanism, atol=1e-6 * fourbar.model.poses.pose_size(PTS))
        assert jd.crank_diameter / s == pytest.approx(base.crank_diameter, rel=1e-6)
        assert jd.follower_diameter / s == pytest.approx(base.follower_diameter, rel=1e-6)
        assert jd.link_volume / s ** 3 == pytest.approx(base.link_volume, rel=1e-6)


def test_chance_constrained_design_meets_its_probability_in_a_fresh_sample(paper):
    syn, bound, _, det = paper
    tol = fourbar.Tolerances(pivot=1e-3, diameter=2e-3, E=0.03, force=0.01)
    p = 0.99
    # the deterministic design does not meet it (its active limits hold about half the time)
    rel = fourbar.reliability(det.mechanism, PTS, det.load_case, tol, n_samples=20000, seed=5, n_check=0)
    assert min(rel.monte_carlo[k] for k in ("deflection", "buckling")) < 0.9
    cc = fourbar.design_sections(PTS, LC, pose_error_bound=2 * bound, x0=syn.x, tolerances=tol, probability=p,
                                 seed=11)
    assert cc.success, cc.message
    for k, v in cc.monte_carlo.items():
        assert v >= p, (k, v)
    # and again in another sample, drawn here
    again = fourbar.reliability(cc.mechanism, PTS, cc.load_case, tol, n_samples=20000, seed=12345, n_check=0)
    for k in ("torque", "deflection", "buckling"):
        assert again.monte_carlo[k] >= p, (k, again.monte_carlo[k])
    assert cc.link_volume > det.link_volume
    # all limits together and the pose-error bound, from the fresh sample itself (same seed, same draws)
    same = fourbar.reliability(cc.mechanism, PTS, cc.load_case, tol, n_samples=cc.n_samples, seed=11, n_check=0,
                               pose_tolerance=cc.pose_error_bound)
    held = np.all([same.worst[k] <= 1.0 for k in ("torque", "deflection", "buckling")], axis=0)
    assert cc.all_limits_probability == np.mean(held) <= min(cc.monte_carlo.values())
    assert cc.all_limits_probability < min(cc.monte_carlo.values())             # two limits active: not the same
    assert cc.pose_error_probability == np.mean(same.worst["pose error"] <= 1.0) == same.monte_carlo["pose error"]
    text = cc.summary("in")
    assert "per limit, not jointly" in text and "all limits hold together" in text and "held nominally" in text
    back = JointDesign.from_dict(cc.to_dict())
    assert back.all_limits_probability == cc.all_limits_probability and back.summary("in") == text


def _planted_mm(local_points=((0.0, 0.0), (1.0, 0.0), (0.0, 1.0))):
    """The planted crank-rocker (mm) with a small coupler triangle (1 mm legs against poses 146 mm
    in size: the pose-error proxy's ratio to the real error moves most between solves), a steel
    crank and follower under 200 N, and the exact synthesized start."""
    xyt = np.loadtxt("benchmarks/problems/planted_crank_rocker_mm.csv", delimiter=",", comments="#", skiprows=3)
    pts = fourbar.points_from_xytheta(xyt[:, 0], xyt[:, 1], xyt[:, 2], degrees=True, local_points=local_points)
    lc = fourbar.LoadCase(force=(0.0, -200.0), tau_max=30000.0, delta_max=0.5, crank=fourbar.RoundRod(2e5, 10.0),
                          follower=fourbar.RoundRod(2e5, 8.0))
    return pts, lc, fourbar.synthesize(pts, lc).x


def test_planted_problem_with_a_small_coupler_triangle_is_designed():
    """Beyond the paper: the default bound (DEFAULT_POSE_TOLERANCE x the pose size) is met, every
    limit holds, and the design is lighter than sizing the exact start's sections alone."""
    pts, lc, x0 = _planted_mm()
    assert fourbar.pose_error(x0, pts).worst < 1e-9
    jd = fourbar.design_sections(pts, lc, x0=x0)
    assert jd.success, jd.message
    pe = fourbar.pose_error(jd.mechanism, pts)
    assert np.all(pe.reachable) and pe.worst <= jd.pose_error_bound
    assert jd.limit_check().ok
    assert jd.link_volume < fourbar.size_sections(x0, pts, lc).link_volume


def test_no_solve_meets_the_bound_returns_the_sized_start():
    """With one solve only, the first solve misses the bound (the proxy bound starts at the bound and
    the real error comes out well above it): the result is never worse than sizing alone, the start
    with its sections sized, which meets everything; the message names the closest solve's miss."""
    pts, lc, x0 = _planted_mm()
    jd = fourbar.design_sections(pts, lc, x0=x0, max_rounds=1)
    sized = fourbar.size_sections(x0, pts, lc)
    assert jd.success and "the start with its sections sized by fourbar.size_sections meets everything; no solve " \
        "improved on it" in jd.message, jd.message
    assert "above the bound" in jd.message and np.isnan(jd.defect_bound)
    np.testing.assert_allclose(jd.mechanism, x0, rtol=0, atol=1e-9 * fourbar.model.poses.pose_size(pts))
    assert jd.crank_diameter == pytest.approx(sized.crank_diameter, rel=1e-12)
    assert jd.follower_diameter == pytest.approx(sized.follower_diameter, rel=1e-12)
    assert jd.limit_check().ok and jd.worst_pose_error <= jd.pose_error_bound
    back = JointDesign.from_dict(json.loads(json.dumps(jd.to_dict(), allow_nan=False)))
    assert np.isnan(back.defect_bound) and back.link_volume == jd.link_volume and back.message == jd.message


def test_closest_failure_is_reported_not_the_lightest():
    """Among solves that all miss, the one nearest the bound is the one reported (a lighter design
    ten times outside the bound tells the engineer less)."""
    from fourbar.studies.joint_design import _rank

    def solve(ok, worst, volume, u=0.9):
        return dict(ok=ok, pe_ok=worst <= 1.0, worst=worst, volume=volume, limits={"torque": {"utilisation": u}})
    near, far_light = solve(False, 1.05, 10.0), solve(False, 10.0, 1.0)
    good, lighter_good = solve(True, 0.9, 20.0), solve(True, 0.95, 15.0)
    assert max([far_light, near], key=lambda a: _rank(a, 1.0)) is near
    assert max([far_light, near, good, lighter_good], key=lambda a: _rank(a, 1.0)) is lighter_good
    # within the bound but a limit far exceeded is further from a design than 5 % outside the bound
    over_limit = solve(False, 0.5, 0.5, u=1e4)
    assert max([over_limit, near], key=lambda a: _rank(a, 1.0)) is near
    unreached = solve(False, np.inf, 0.1)
    assert max([unreached, far_light], key=lambda a: _rank(a, 1.0)) is far_light


def test_sized_start_is_returned_as_sized_for_perturbed_starts():
    """The fallback takes the start and its sized sections as they are: rebuilt through the program's
    variables, x moves by an ulp, enough to put a utilisation of exactly 1 above it (seen at draw 13
    below: FAILED with the start meeting everything). Every perturbed start (within the bound, one
    solve only) gives a design at least as light as sizing it alone, meeting everything."""
    pts, lc, x0 = _planted_mm()
    rng = np.random.default_rng(0)
    for _ in range(16):
        x = x0 + rng.normal(0.0, 1e-3, 8)
        jd = fourbar.design_sections(pts, lc, x0=x, max_rounds=1)
        sized = fourbar.size_sections(x, pts, lc)
        assert jd.success, jd.message
        assert jd.link_volume <= sized.link_volume * (1 + 1e-12) and jd.limit_check().ok


def test_progress_counts_the_solves(monkeypatch):
    """The progress bar (tqdm, shown after a second) counts every solve the result reports, and
    closes; progress=False asks for none."""
    from fourbar.studies import joint_design as jdm
    made = []

    class Bar:
        def __init__(self):
            self.n, self.closed = 0, False

        def update(self, k):
            self.n += k

        def close(self):
            self.closed = True

    def bar(total, progress, what, unit="it"):
        made.append((progress, Bar()))
        return None if progress is False else made[-1][1]
    monkeypatch.setattr(jdm, "progress_bar", bar)
    jd = fourbar.design_sections(PTS, LC, x0=EX.design_vector(), pose_error_bound=2.0, max_rounds=3)
    (progress, b), = made
    assert progress is None and b.closed and b.n == jd.rounds >= 1
    fourbar.design_sections(PTS, LC, x0=EX.design_vector(), pose_error_bound=2.0, max_rounds=1, progress=False)
    assert made[-1][0] is False
