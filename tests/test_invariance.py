"""Units and frames do not change a design.

Scaling every length by s = 10^k (k in [-6, 6]) with a consistent load case (E -> E / s^2,
tau_max -> tau_max s, delta_max -> delta_max s, diameters -> d s, force unchanged: then
EI / L^3 -> EI / L^3 / s, the deflections scale by s, the torques by s, the buckling loads are
unchanged) and rotating / translating the whole problem (the force rotated too) give the same
design mapped back, to 1e-6 of the poses' size, for `fourbar.synthesize` (from a mapped x0 and
from its default seeded starts), `fourbar.sweep` and `fourbar.fea.deflect`.

`fourbar.sweep` is checked under scaling and translation only: the swept coordinate (a0x) is a
coordinate of the frame, and a rotated problem would sweep a different line of pivots.

The examples are derandomized (the same on every run) and few, so that the module runs in
seconds; the ends of the ranges are added as explicit examples where a unit bug would show.

Two problems: a planted exact one (poses from a known four-bar, objective 26 reaches 0) and the
paper's example.
"""
import numpy as np
from hypothesis import example, given, settings, strategies as st

import fourbar
from fourbar import fea
from fourbar.examples import paper_example
from fourbar.model.elastic import LoadCase, RoundRod

EX = paper_example()
PLANTED_FB = fourbar.FourBar([0.0, 0.0], [1.2, 0.9], [4.0, 0.3], [3.6, 2.9],
                             coupler_points=[[1.0, 2.5], [2.0, 3.0], [2.6, 2.2]])
PLANTED = PLANTED_FB.assemble(np.linspace(0.5, 1.6, 6)).points
# a different E and diameter for crank and follower, so that a swapped section is seen
PLANTED_LC = LoadCase(force=[0.0, -10.0], tau_max=1e3, delta_max=1e-1,
                      crank=RoundRod(2e5, 0.3), follower=RoundRod(7e4, 0.2))
# a start near (not at) the planted mechanism
PLANTED_X0 = np.concatenate([PLANTED_FB.a0, PLANTED_FB.a1, PLANTED_FB.b0, PLANTED_FB.b1]) + \
    np.array([0.05, -0.03, 0.02, 0.04, -0.04, 0.03, 0.01, -0.05])
# four poses of the same mechanism: a continuum of exact solutions (Burmester's curves), where the
# choice among them must not be made by round-off
PLANTED4 = PLANTED_FB.assemble(np.linspace(0.5, 1.6, 4)).points
# rtol of the comparison: 1e-6 of the poses' size, as the tolerance of the design's coordinates
RTOL = 1e-6
FEW = settings(max_examples=6, deadline=None, derandomize=True)

exponents = st.integers(min_value=-6, max_value=6)
angles = st.floats(min_value=-np.pi, max_value=np.pi, allow_nan=False)
# Translations up to 1e3 (times the scale s): a shift of T times the poses' size leaves the poses
# only eps T of relative precision in their coordinates, whatever the package does (a shift of
# 1e3 at s = 1e-6, 1e9 sizes, lost 1e-5 of the design: representation, not the solver).
shifts = st.tuples(*[st.floats(min_value=-1e3, max_value=1e3, allow_nan=False)] * 2).map(np.array)


def _size(points):
    return float(np.max(np.ptp(points.reshape(-1, 2), axis=0)))


def _rot(theta):
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, -s], [s, c]])


def scaled_load_case(lc, s, R=np.eye(2)):
    return LoadCase(force=R @ lc.force, tau_max=lc.tau_max * s, delta_max=lc.delta_max * s,
                    crank=RoundRod(lc.crank.E / s ** 2, lc.crank.diameter * s),
                    follower=RoundRod(lc.follower.E / s ** 2, lc.follower.diameter * s))


def moved(x, s=1.0, R=np.eye(2), c=np.zeros(2)):
    """Points or a design vector (..., 2k) under x -> R (s x) + c."""
    x = np.asarray(x, float)
    return (s * x.reshape(-1, 2) @ R.T + c).reshape(x.shape)


def back(x, s=1.0, R=np.eye(2), c=np.zeros(2)):
    x = np.asarray(x, float)
    return ((x.reshape(-1, 2) - c) @ R / s).reshape(x.shape)


def test_helpers_are_not_the_identity():
    """The maps used below move things (a check of the test, not of the package)."""
    x = np.arange(8.0)
    assert not np.allclose(moved(x, 10.0, _rot(0.3), np.ones(2)), x)
    np.testing.assert_allclose(back(moved(x, 10.0, _rot(0.3), np.ones(2)), 10.0, _rot(0.3), np.ones(2)), x,
                               atol=1e-12)


_REF = {}


def _reference(name):
    if name not in _REF:
        if name == "planted":
            _REF[name] = fourbar.synthesize(PLANTED, PLANTED_LC)
        elif name == "planted_x0":
            _REF[name] = fourbar.synthesize(PLANTED, PLANTED_LC, x0=PLANTED_X0)
        elif name == "planted4":
            _REF[name] = fourbar.synthesize(PLANTED4)
        elif name == "paper_x0":
            _REF[name] = fourbar.synthesize(EX.points, EX.load_case, x0=EX.initial_guess_at(-1.0))
        else:
            _REF[name] = fourbar.synthesize(EX.points, EX.load_case)
    return _REF[name]


def _check_synthesis(name, s, R, c):
    c = s * c                      # translations in units of the scaled problem (see shifts)
    ref = _reference(name)
    assert ref.success
    pts, lc = (PLANTED4, None) if name == "planted4" else (PLANTED, PLANTED_LC) if name.startswith("planted") \
        else (EX.points, EX.load_case)
    x0 = {"paper_x0": EX.initial_guess_at(-1.0), "planted_x0": PLANTED_X0}.get(name)
    x0 = None if x0 is None else moved(x0, s, R, c)
    res = fourbar.synthesize(moved(pts, s, R, c), None if lc is None else scaled_load_case(lc, s, R), x0=x0)
    assert res.success == ref.success
    np.testing.assert_allclose(back(res.x, s, R, c), ref.x, rtol=0, atol=RTOL * _size(pts))
    # objective 26 has units length^4
    np.testing.assert_allclose(res.fun / s ** 4, ref.fun, rtol=1e-6, atol=1e-12 * _size(pts) ** 4)


@FEW
@given(k=exponents)
@example(k=-6)
@example(k=6)
def test_planted_synthesis_scales(k):
    _check_synthesis("planted", 10.0 ** k, np.eye(2), np.zeros(2))


@FEW
@given(theta=angles, c=shifts)
def test_planted_synthesis_rotates_and_translates(theta, c):
    _check_synthesis("planted", 1.0, _rot(theta), c)


@FEW
@given(k=exponents, theta=angles, c=shifts)
@example(k=3, theta=0.0, c=np.zeros(2))
@example(k=0, theta=1.274, c=np.array([-51.2, 204.9]))
def test_four_pose_synthesis_picks_one_exact_solution_in_every_frame(k, theta, c):
    """Four poses: every start that ends exact ties on objective 26 (round-off decides it, and
    differs with the frame), so the default synthesis ranks them by pose error, then perimeter;
    the seeds sample the center-point curve in the poses' own frame, and those without a branch
    defect come first. The chosen design reaches the poses and is the same in every frame (before,
    on a 4-pose set: 96, 28 and 0 mm pose error in three frames)."""
    ref = _reference("planted4")
    assert ref.reached and fourbar.pose_error(ref.x, PLANTED4).worst < 1e-6 * _size(PLANTED4)
    _check_synthesis("planted4", 10.0 ** k, _rot(theta), c)


def test_planted_synthesis_finds_the_planted_mechanism():
    """The default seeded starts reach objective 26 = 0 on an exact problem; the reference of
    the invariance tests is a real solution, not an arbitrary stop."""
    res = _reference("planted")
    assert res.fun < 1e-16 * _size(PLANTED) ** 4
    assert fourbar.pose_error(res.x, PLANTED).worst < 1e-6 * _size(PLANTED)


@FEW
@given(k=exponents, theta=angles, c=shifts)
def test_planted_synthesis_from_mapped_x0(k, theta, c):
    _check_synthesis("planted_x0", 10.0 ** k, _rot(theta), c)


@FEW
@given(k=exponents, theta=angles, c=shifts)
@example(k=-6, theta=np.pi / 2, c=np.array([1e3, -1e3]))
@example(k=6, theta=-3.0, c=np.array([-1e3, 0.0]))
def test_paper_synthesis_from_mapped_x0(k, theta, c):
    _check_synthesis("paper_x0", 10.0 ** k, _rot(theta), c)


@settings(max_examples=3, deadline=None, derandomize=True)
@given(k=exponents, theta=angles)
def test_paper_synthesis_from_default_starts(k, theta):
    _check_synthesis("paper_default", 10.0 ** k, _rot(theta), np.array([17.0, -5.0]))


@settings(max_examples=3, deadline=None, derandomize=True)
@given(k=exponents, c=shifts)
def test_sweep_scales_and_translates(k, c):
    """Scaling and translation only (module docstring): a0x is a frame coordinate."""
    s = 10.0 ** k
    c = s * c                      # see shifts
    values = np.array([-1.0, 0.0, 1.0])
    ref = fourbar.sweep(EX.points, EX.load_case, values, EX.initial_guess)
    res = fourbar.sweep(moved(EX.points, s, c=c), scaled_load_case(EX.load_case, s), s * values + c[0],
                        moved(EX.initial_guess, s, c=c))
    assert ref.success.all() and np.array_equal(res.success, ref.success)
    np.testing.assert_allclose(back(res.x, s, c=c), ref.x, rtol=0, atol=RTOL * _size(EX.points))
    np.testing.assert_allclose(res.fun / s ** 4, ref.fun, rtol=1e-6, atol=1e-12 * _size(EX.points) ** 4)


@settings(max_examples=16, deadline=None, derandomize=True)
@given(k=st.integers(min_value=-7, max_value=7), theta=angles, c=shifts, rigid=st.booleans())
@example(k=7, theta=0.3, c=np.zeros(2), rigid=True)       # the ends, where an unscaled K looked singular
@example(k=-7, theta=-2.0, c=np.array([5.0, 1.0]), rigid=False)
def test_deflect_scales_rotates_and_translates(k, theta, c, rigid):
    """u -> R u s, phi unchanged, forces -> R F, moments -> M s, for the rigid and the 1e6
    coupler. The 1e6 coupler's K has rcond ~ 6e-9 (fea module notes), so its displacements are
    accurate to ~ eps / rcond ~ 4e-8 relative; the rigid coupler's to ~1e-12."""
    s, R = 10.0 ** k, _rot(theta)
    c = s * c                      # see shifts
    # an inclined force and a follower of another E and diameter than the crank
    lc = LoadCase(force=[300.0, -1000.0], tau_max=EX.load_case.tau_max, delta_max=EX.load_case.delta_max,
                  crank=EX.load_case.crank, follower=RoundRod(2.1e7, 0.25))
    x, q = EX.design_vector(), EX.points[0, 1]
    csf = np.inf if rigid else 1e6
    kw = dict(coupler_stiffness_factor=csf)
    a0, a1, b0, b1 = x.reshape(4, 2)
    ref = fea.deflect(a0, a1, b0, b1, q, lc.force, lc.crank, lc.follower, **kw)
    m = moved(x, s, R, c).reshape(4, 2)
    L = scaled_load_case(lc, s, R)
    res = fea.deflect(*m, moved(q, s, R, c), L.force, L.crank, L.follower, **kw)
    rel = 1e-10 if rigid else 1e-6
    for node in fea.NODES:
        u, u0 = res.nodes[node], ref.nodes[node]
        scale = np.max(np.abs(ref.U))
        np.testing.assert_allclose(u[:2] @ R / s, u0[:2], rtol=0, atol=rel * scale)
        np.testing.assert_allclose(u[2], u0[2], rtol=0, atol=rel * np.max(np.abs(ref.U[2::3])))
    np.testing.assert_allclose(res.crank_tip_deflection / s, ref.crank_tip_deflection, rtol=rel)
    np.testing.assert_allclose(res.follower_force, ref.follower_force, rtol=rel)
    np.testing.assert_allclose(res.drive_moment / s, ref.drive_moment, rtol=rel)
    np.testing.assert_allclose(res.coupler_rotation, ref.coupler_rotation, rtol=rel)
    # rcond is of the Jacobi-scaled K, whose scaling is per global axis: unchanged by units and
    # translation, but only an estimate under rotation (an order of magnitude at most here)
    assert 0.1 < float(res.rcond / ref.rcond) < 10.0
    assert ref.crank_tip_deflection != 0 and ref.drive_moment != 0


@settings(max_examples=6, deadline=None, derandomize=True)
@given(k=exponents, theta=angles, c=shifts)
@example(k=0, theta=np.pi / 2, c=np.zeros(2))
def test_seeded_starts_move_with_the_problem(k, theta, c):
    """The default starts (exact dyad pairs and the Latin hypercube in the poses' principal-axes
    box) are the moved starts of the unmoved problem, with objective 26 times s^4: the starts,
    not only the best design, are frame- and unit-free."""
    from fourbar.synthesis.seeds import seed_designs, starting_designs
    s, R = 10.0 ** k, _rot(theta)
    c = s * c                      # see shifts
    for pts in (PLANTED, PLANTED4, EX.points):
        ref = seed_designs(pts)
        got = seed_designs(moved(pts, s, R, c))
        assert len(got.x) == len(ref.x) > 4
        mapped = back(got.x, s, R, c)
        # each start of the moved problem is a start of the unmoved one (order may differ at ties)
        gap = np.abs(mapped[:, None, :] - ref.x[None, :, :]).max(axis=-1).min(axis=1)
        assert gap.max() < RTOL * _size(pts)
        np.testing.assert_allclose(np.sort(got.objective) / s ** 4, np.sort(ref.objective), rtol=1e-6,
                                   atol=1e-12 * _size(pts) ** 4)
        # and the starts a multistart takes from them (the first exact pairs, the first of the
        # Latin hypercube) are the moved starts, in the same order
        for n in (8, 64):
            want, k_ref = starting_designs(ref, n)
            have, k_got = starting_designs(got, n)
            assert k_got == k_ref and len(have) == len(want)
            np.testing.assert_allclose(back(have, s, R, c), want, rtol=0, atol=RTOL * _size(pts))
