"""Bad input through the public API: a ValueError that names the argument, never a numpy or
scipy exception from deep inside, never a silent NaN or inf.

Each public function gets a valid baseline call; then every argument in turn is replaced by
values of the wrong type, shape, finiteness or range. The expected outcome is a ``ValueError``
(or subclass) whose message contains the argument's name.
"""
import math
import re
import warnings

import numpy as np
import pytest

import fourbar
import fourbar.model.limits
import fourbar.tolerance
from fourbar import fea
from fourbar.examples import paper_example

EX = paper_example()
PTS = EX.points
X = EX.design_vector()
LC = EX.load_case
D = fourbar.displacement_matrices(PTS)
Q = PTS[:, 1]
A0, A1, B0, B1 = X.reshape(4, 2)
ROD = fourbar.RoundRod(29e6, 0.75)

NOT_A_NUMBER = ("abc", None, [1, "x"], {"a": 1})
NON_FINITE = (np.nan, np.inf, -np.inf)


def _pt_bad():
    return ["abc", None, [1.0], [1.0, 2.0, 3.0], [np.nan, 0.0], [np.inf, 0.0]]


def _pos_bad():
    return ["abc", None, np.nan, np.inf, 0.0, -1.0]


def _scalar_pos_bad():
    return _pos_bad() + [[1.0, 2.0]]


# (function, baseline kwargs, {argument: [bad values]}, names the message may use)
CASES = [
    (fourbar.euler_critical_load, dict(E=29e6, I=ROD.second_moment, L=3.0),
     {"E": _pos_bad(), "I": _pos_bad(), "L": _pos_bad()}),
    (fourbar.cantilever_deflection, dict(P=100.0, L=2.0, E=29e6, I=ROD.second_moment),
     {"L": _pos_bad(), "E": _pos_bad(), "I": _pos_bad(), "P": ["abc", None, np.nan]}),
    (fourbar.johnson_critical_load, dict(E=29e6, I=ROD.second_moment, A=ROD.area, L=2.0, yield_strength=36e3),
     {"E": _pos_bad(), "yield_strength": _pos_bad(), "L": _pos_bad()}),
    (fourbar.solid_round_area, dict(d=0.75), {"d": _pos_bad()}),
    (fourbar.solid_round_second_moment, dict(d=0.75), {"d": _pos_bad()}),
    (fourbar.RoundRod, dict(E=29e6, diameter=0.75), {"E": _scalar_pos_bad(), "diameter": _scalar_pos_bad()}),
    (fourbar.LoadCase, dict(force=(0, -1000), tau_max=2200, delta_max=0.013, crank=ROD, follower=ROD),
     {"force": _pt_bad(), "tau_max": _scalar_pos_bad(), "delta_max": _scalar_pos_bad(),
      "crank": [None, "rod", 1.0], "follower": [None, "rod", 1.0], "yield_strength": [0.0, -1.0, np.nan, "x"]}),
    (fourbar.displacement_matrices, dict(points=PTS),
     {"points": ["abc", None, PTS[:, :2], PTS[..., :1], np.full_like(PTS, np.nan)]}),
    (fourbar.rigid_displacements, dict(points=PTS), {"points": ["abc", None, PTS[:, :2]]}),
    (fourbar.rigidity_defect, dict(D=D), {"D": ["abc", None, D[:, :2], np.full_like(D, np.nan)]}),
    (fourbar.points_from_xytheta, dict(x=[0, 1, 2], y=[0, 1, 2], theta=[0, 0.1, 0.2]),
     {"x": ["abc", None, [np.nan, 0, 0]], "theta": ["abc", [0, 0]], "degrees": ["yes", 2],
      "local_points": [[(0, 0), (1, 0)], "abc", [(0, 0), (1, 0), (2, 0)]]}),
    (fourbar.static_loads, dict(a0=A0, a1=A1, b0=B0, b1=B1, q=Q[0], force=LC.force),
     {"a0": _pt_bad(), "a1": _pt_bad(), "b0": _pt_bad(), "b1": _pt_bad(), "q": _pt_bad(), "force": _pt_bad(),
      "lockup_tol": [np.nan, -1.0, "x"]}),
    (fourbar.objective, dict(X=X, D=D), {"X": ["abc", X[:7], np.full(8, np.nan)], "D": ["abc", D[:, :2]]}),
    (fourbar.constraint_margins, dict(X=X, D=D, q=Q, load_case=LC),
     {"X": ["abc", X[:7]], "q": ["abc", Q[:3]], "load_case": [None, "lc"]}),
    (fourbar.FourBar, dict(a0=A0, a1=A1, b0=B0, b1=B1),
     {"a0": _pt_bad(), "a1": _pt_bad() + [A0], "coupler_points": ["abc", [[1.0]], [[np.nan, 1.0]]]}),
    (fourbar.synthesize, dict(points=PTS, load_case=LC, x0=X),
     {"points": ["abc", PTS[:, :2], np.repeat(PTS[:1], 5, axis=0), PTS[[0, 1, 2, 1]]],
      "load_case": ["lc", 3.0], "x0": ["abc", X[:5], np.full(8, np.nan)],
      "bounds": ["abc", [(0, 1)] * 3], "fixed": [{"zz": 1.0}, {"a0x": "x"}, "a0x"],
      "method": ["nope", 3], "options": ["x", {"maxiter": -1}, {"bogus": 1}, {"ftol": -1.0}], "displacements": ["nope"], "compensate_deflection": ["yes", 1, None]}),
    (fourbar.sweep, dict(points=PTS, load_case=LC, values=[-1.0], x0=X),
     {"values": ["abc", [np.nan]], "coordinate": ["zz", 8, 2.5], "x0": ["abc", X[:5]], "executor": ["pool"]}),
    (fourbar.exact_dyads, dict(points=PTS[:5]), {"points": ["abc", PTS[:5, :2], PTS[:6][None]]}),
    (fourbar.center_point_curve, dict(points=PTS[:4], n=31), {"n": [0, -3, "x", 2.5], "radius": [-1.0, np.nan, "x"]}),
    (fourbar.select, dict(a0=[A0, A0 + 0.1], a1=[A1, A1 + 0.1], b0=[B0, B0 + 0.1], b1=[B1, B1 + 0.1]),
     {"a0": ["abc", [[np.nan, 0.0]]], "grashof": ["nope", 3], "mu_min": ["x", np.nan, -5.0],
      "mu_max": ["x", 500.0], "appendix2": ["nope"], "objective_limit": [-1.0, "x"]}),
    (fourbar.integrated_synthesis, dict(points=PTS, load_case=LC, n_starts=1),
     {"points": [np.repeat(PTS[:1], 5, axis=0), PTS[[0, 1, 2, 3, 0]]], "grashof": ["nope", 3], "mu_min": ["x", np.nan], "n_starts": [0, -1, 2.5, "x"], "seed": [-1, "abc", 1.5],
      "bounds": ["abc"], "margin": [-1.0, "x"], "displacements": ["nope"], "options": ["x", {"maxiter": "x"}, {"maxiter": 0}, {"maxitr": 5}],
      "compensate_deflection": ["yes", 0]}),
    (fourbar.pose_error, dict(fourbar_or_pivots=X, points=PTS),
     {"fourbar_or_pivots": ["abc", X[:5], {"a0": A0}], "points": ["abc", PTS[:, :2]], "branch": [0, 2, "x"],
      "grid": [0, 2.5, "x"], "elastic_angles": ["best", 1, "refit"], "coupler_points": ["abc", [[0.0, 0.0]], [[np.nan, 0.0]] * 3]}),
    (fea.deflect, dict(a0=A0, a1=A1, b0=B0, b1=B1, q=Q[0], force=LC.force, crank=ROD, follower=ROD),
     {"a0": _pt_bad(), "force": _pt_bad(), "crank": [None, "rod"], "coupler_points": [[[np.nan, 0.0]], "abc"],
      "joint_model": ["nope"], "coupler_stiffness_factor": ["x", -1.0, 0.0]}),
    (paper_example, dict(pose_scale=12.0), {"pose_scale": [None, "x", 0.0, -1.0, np.nan]}),
    (fourbar.tolerance.elastic_tolerance, dict(mechanism=X, points=PTS, load_case=LC),
     {"mechanism": ["abc", X[:5], {"a0": A0}], "load_case": [None, "lc"], "joint_model": ["nope"],
      "configuration": ["nope", 3]}),
    (fourbar.tolerance.manufacturing_tolerance, dict(mechanism=X, points=PTS, band=0.01, n=2),
     {"band": [-1.0, np.nan, "x"], "n": [0, -2]}),
    (fourbar.tolerance.resynthesis, dict(points=PTS, load_case=LC, x0=X),
     {"load_case": [None, "lc"], "x0": ["abc", X[:5]]}),
    (fourbar.size_sections, dict(mechanism=X, points=PTS, load_case=LC),
     {"mechanism": ["abc", X[:5]], "load_case": [None, "lc"], "configuration": ["nope"],
      "allowable_stress": [-1.0, 0.0, "x", np.nan]}),
    (fourbar.Tolerances, dict(pivot=0.01), {"pivot": [-1.0, np.nan, "x"], "diameter": [-0.1], "E": [-0.1],
                                             "force": [np.inf]}),
    (fourbar.reliability, dict(mechanism=X, points=PTS, load_case=LC, tolerances=fourbar.Tolerances(pivot=1e-3),
                               n_samples=50, n_check=0),
     {"tolerances": [None, 0.1], "n_samples": [0, -5, 2.5, "x"], "seed": [-1, "x"], "load_case": [None],
      "pose_tolerance": [-1.0, 0.0]}),
    (fourbar.design_sections, dict(points=PTS, load_case=LC, x0=X, tolerances=fourbar.Tolerances(pivot=1e-3),
                                   probability=0.9, n_samples=200, max_rounds=1),
     {"probability": [0, 1, -0.1, 1.5, np.nan, "x", None, True], "load_case": [None, "lc"],
      "pose_error_bound": [-1.0, 0.0, "x", np.nan], "tolerances": [0.1, None], "allowable_stress": [-1.0, "x"],
      "n_samples": [0, 2.5, 10, 99], "seed": [-1], "max_rounds": [0], "x0": ["abc", X[:4]]}),  # p = 0.9: n >= 100
    (fourbar.Tolerances, dict(), {"pivot": [-1e-3], "diameter": [-1e-3, np.nan], "E": [-0.02], "force": [-0.03]}),
    (fourbar.model.limits.check_limits, dict(a0=A0, a1=A1[None], b0=B0, b1=B1[None], q=Q[:1], load_case=LC),
     {"load_case": [None, "lc"]}),
    (fourbar.fea.deflect_poses, dict(a0=A0, a1=A1[None], b0=B0, b1=B1[None], q=Q[:1], force=LC.force, crank=ROD,
                                     follower=ROD),
     {"a1": ["abc", None, A1, [[np.nan, 0.0]]], "follower": [None, "rod"], "joint_model": ["nope"]}),
]

PARAMS = [pytest.param(fn, base, arg, bad, id=f"{fn.__name__}-{arg}-{k}")
          for fn, base, bads in CASES for arg, values in bads.items() for k, bad in enumerate(values)]


def _finite_everywhere(obj, depth=0):
    """True if no float field of a result (arrays, dataclass fields) is NaN or inf."""
    if depth > 3:
        return True
    if isinstance(obj, (float, np.floating)):
        return math.isfinite(obj)
    if isinstance(obj, np.ndarray) and obj.dtype.kind == "f":
        return bool(np.all(np.isfinite(obj)))
    if hasattr(obj, "__dataclass_fields__"):
        return all(_finite_everywhere(getattr(obj, f), depth + 1) for f in obj.__dataclass_fields__)
    return True


@pytest.mark.parametrize("fn, base, arg, bad", PARAMS)
def test_bad_argument_is_named(fn, base, arg, bad):
    kwargs = {**base, arg: bad}
    with np.errstate(all="ignore"):
        with pytest.raises(ValueError) as info:
            fn(**kwargs)
    msg = str(info.value)
    assert arg in msg or arg.replace("_", " ") in msg, f"{fn.__name__}({arg}={bad!r}): {msg}"


@pytest.mark.parametrize("fn, base", [pytest.param(fn, base, id=fn.__name__) for fn, base, _ in CASES])
def test_baseline_is_valid(fn, base):
    """The baselines above are valid calls (so each bad case changes one thing only)."""
    with np.errstate(all="ignore"):
        fn(**base)


@pytest.mark.parametrize("fn, kwargs, fragment", [
    (fourbar.euler_critical_load, dict(E=1.0, I=1.0, L=1e-200), "overflow"),
    (fourbar.cantilever_deflection, dict(P=1e300, L=1e3, E=1.0, I=1e-300), "overflow"),
    (fourbar.johnson_slenderness_limit, dict(E=1e308, yield_strength=5e-324), "overflow"),
    (fourbar.johnson_critical_load, dict(E=1e-300, I=1.0, A=1.0, L=1e200, yield_strength=1e200), "overflow"),
    (fourbar.RoundRod, dict(E=29e6, diameter=1e-100), "underflow"),
])
def test_overflow_and_underflow_are_named(fn, kwargs, fragment):
    """A clear ValueError, and no floating-point RuntimeWarning from inside the generated code
    on the way (the warnings filter turns one into an error)."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(ValueError, match=fragment):
            fn(**kwargs)


@pytest.mark.parametrize("keyword", ["n_starts", "seed"])
def test_sweep_names_the_multistart_keywords_it_does_not_take(keyword):
    with pytest.raises(ValueError, match=f"sweep does not take \\['{keyword}'\\]"):
        fourbar.sweep(PTS, LC, [-1.0], X, **{keyword: 2})


def test_misspelled_solver_option_is_named_with_a_hint():
    """scipy only warns about an SLSQP option it does not know and ignores it (a misspelled
    maxiter runs 100 iterations); the syntheses name it."""
    with pytest.raises(ValueError, match="unknown SLSQP option.*'maxitr': did you mean 'maxiter'"):
        fourbar.synthesize(PTS, LC, x0=X, options={"maxitr": 5})


def test_misspelled_keyword_lists_the_valid_ones():
    with pytest.raises(ValueError) as info:
        fourbar.sweep(PTS, LC, [-1.0], X, continuaton=True)
    assert "did you mean 'continuation'" in str(info.value) and "method" in str(info.value)


@pytest.mark.parametrize("pts, fragment", [
    (np.repeat(PTS[:1], 5, axis=0), "all 5 poses are the same pose: there is no motion"),
    (PTS[[0, 1, 2, 1]], "poses 2 and 4 are the same pose"),
    (PTS[[0, 1, 0, 1]], "poses 1 and 3 are the same pose (and 1 more pair)"),
])
def test_repeated_poses_are_named(pts, fragment):
    """A repeated pose adds no condition and poses all alike have no motion: the syntheses say
    so (before, identical poses came back 'reached' and 'feasible')."""
    for fn in (fourbar.synthesize, lambda p: fourbar.integrated_synthesis(p, None, n_starts=1, progress=False)):
        with pytest.raises(ValueError, match=re.escape(fragment)):
            fn(pts)


@pytest.mark.parametrize("bad", ["3", True, np.bool_(True), None, 1 + 2j, ["1", 2.0]])
def test_text_booleans_and_none_are_not_numbers(bad):
    """numpy turns "3" into 3.0, True into 1.0 and None into NaN; an argument that is meant to be
    a number says so instead (before, LoadCase(tau_max="3") was a load case with tau_max 3.0)."""
    rod = fourbar.RoundRod(29e6, 0.75)
    with pytest.raises(ValueError, match="tau_max must be numeric"):
        fourbar.LoadCase(force=(0, -1000), tau_max=bad, delta_max=0.013, crank=rod, follower=rod)


def test_flags_and_load_cases_of_the_syntheses_are_checked():
    """order and progress are True or False (a string was taken as True); pose_error's load_case
    is a LoadCase (a string reached deep inside as an AttributeError); "any" is None's name."""
    ex = paper_example()
    with pytest.raises(ValueError, match="order must be True or False"):
        fourbar.integrated_synthesis(ex.points, None, order="no")
    with pytest.raises(ValueError, match="progress must be True or False"):
        fourbar.integrated_synthesis(ex.points, None, progress="no")
    with pytest.raises(ValueError, match="load_case must be a fourbar.LoadCase or None"):
        fourbar.pose_error(np.arange(8.0), ex.points, "x")
    a = fourbar.integrated_synthesis(ex.points, None, grashof="any", n_starts=2, progress=False)
    b = fourbar.integrated_synthesis(ex.points, None, grashof=None, n_starts=2, progress=False)
    np.testing.assert_array_equal(a.x, b.x)
