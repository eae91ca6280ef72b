"""Generated NumPy code against sympy's lambdify, and every generated derivative against finite
differences (relative error under 1e-6; the kinematic constraints: a tolerance derived from the step)."""
import importlib

import numpy as np
import pytest
import sympy as sp

from fourbar import _generated
from fourbar._generated import constraints, elastic, elements, motion, statics  # noqa: F401
from fourbar.symbolic import specs

RNG = np.random.default_rng(20260)


def _all_functions():
    for mod in specs.all_modules():
        for fn in mod["functions"]:
            yield mod["file"][:-3], fn


FUNCTIONS = list(_all_functions())


def _random_args(fn, n=7):
    """Random inputs: coordinates ~ N(0, 3), positive parameters in [0.5, 3], the deflection
    scalars of the compensation ~ N(0, 0.1) (small against the links, as the model needs)."""
    from fourbar.symbolic.compensation import SCALARS
    vals = []
    for s in fn.args:
        if s in SCALARS:
            vals.append(RNG.normal(0.0, 0.1, n))
        elif s.is_positive:
            vals.append(RNG.uniform(0.5, 3.0, n))
        else:
            vals.append(RNG.normal(0.0, 3.0, n))
    return vals


@pytest.mark.parametrize("modname,fn", FUNCTIONS, ids=[f"{m}.{f.name}" for m, f in FUNCTIONS])
def test_generated_matches_lambdify(modname, fn):
    gen = getattr(importlib.import_module(f"fourbar._generated.{modname}"), fn.name)
    args = _random_args(fn)
    out = gen(*args)
    ref_f = sp.lambdify(fn.args, fn.output, modules="numpy")
    for i in range(len(args[0])):
        ref = np.asarray(ref_f(*[a[i] for a in args]), dtype=float)
        got = out[i]
        ref = ref.reshape(got.shape)
        np.testing.assert_allclose(got, ref, rtol=1e-10, atol=1e-10 * (1 + np.abs(ref).max()))


def test_broadcasting_over_leading_dimensions():
    """All N poses in one call: arguments of shapes (4, 1) and (1, 5) give (4, 5, ...) outputs."""
    fn = [f for m, f in FUNCTIONS if f.name == "objective_term_gradient"][0]
    args = [RNG.normal(size=(4, 1)) if i < 8 else RNG.normal(size=(1, 5)) for i in range(len(fn.args))]
    out = _generated.motion.objective_term_gradient(*args)
    assert out.shape == (4, 5, 8)
    one = _generated.motion.objective_term_gradient(*[np.broadcast_to(a, (4, 5))[2, 3] for a in args])
    np.testing.assert_allclose(out[2, 3], one, rtol=1e-13)


def _fd_jacobian(f, x, h=1e-6):
    """Central differences of f (R^8 -> R^m) with a relative step."""
    cols = []
    for i in range(x.size):
        step = h * max(1.0, abs(x[i]))
        xp, xm = x.copy(), x.copy()
        xp[i] += step
        xm[i] -= step
        cols.append((f(xp) - f(xm)) / (2 * step))
    return np.stack(cols, axis=-1)


def _rel_err(a, b):
    return np.abs(a - b).max() / max(np.abs(b).max(), 1e-300)


def _random_pose_args():
    X = RNG.normal(0, 2, 8)
    th = RNG.uniform(-1, 1)
    d = (np.cos(th), -np.sin(th), RNG.normal(), np.sin(th), np.cos(th), RNG.normal())
    return X, d


@pytest.mark.parametrize("trial", range(20))
def test_objective_gradient_and_residual_jacobian_vs_fd(trial):
    X, d = _random_pose_args()
    g = _generated.motion.objective_term_gradient(*X, *d)
    fd = _fd_jacobian(lambda x: _generated.motion.objective_term(*x, *d), X)
    assert _rel_err(g, fd) < 1e-6
    J = _generated.motion.constant_length_jacobian(*X, *d)
    fdJ = _fd_jacobian(lambda x: _generated.motion.constant_length_residuals(*x, *d), X)
    assert _rel_err(J, fdJ) < 1e-6


@pytest.mark.parametrize("trial", range(20))
def test_constraint_jacobian_vs_fd(trial):
    X, d = _random_pose_args()
    q = RNG.normal(0, 2, 2)
    params = (2200.0, 29e6, 0.0155, 0.013, 29e6, 6.07e-5)
    f = lambda x: _generated.constraints.constraint_margins(*x, *d, *q, 0.0, -1000.0, *params)  # noqa: E731
    J = _generated.constraints.constraint_margins_jacobian(*X, *d, *q, 0.0, -1000.0, *params)
    h = 1e-7
    fd = _fd_jacobian(f, X, h=h)
    m = f(X)
    for row in range(3):       # row-wise: the three margins have very different sizes
        # central differences carry round-off ~ eps |f| / step (step >= h) plus truncation ~ h^2 times
        # the third derivative; 50 eps max(1, |f|) / h bounds the first with room, 1e-6 |J| the second
        tol = 1e-6 * np.abs(fd[row]).max() + 50 * np.finfo(float).eps * max(1.0, abs(m[row])) / h
        assert np.abs(J[row] - fd[row]).max() <= tol, row


# A 1/4 in steel follower, yield 36 ksi: Johnson's load applies below L = r_g * pi sqrt(2 E / sigma_y)
JOHNSON_PARAMS = (29e6, np.pi * 0.25 ** 4 / 64, np.pi * 0.25 ** 2 / 4, 36e3)     # E_f, I_f, A_f, sigma_y
JOHNSON_LIMIT = 0.25 / 4 * np.pi * np.sqrt(2 * 29e6 / 36e3)                    # ~7.9 in


def _random_johnson_pose(rng):
    """A random pose whose follower is short (Johnson's range) and away from lock-up, where the
    margin and its gradient are smooth (at lock-up, a1 b1 b0 collinear, both blow up)."""
    while True:
        X = rng.normal(0, 2, 8)
        th = rng.uniform(-1, 1)
        d = (np.cos(th), -np.sin(th), rng.normal(), np.sin(th), np.cos(th), rng.normal())
        a1 = np.array([d[0] * X[2] + d[1] * X[3] + d[2], d[3] * X[2] + d[4] * X[3] + d[5]])
        b1 = np.array([d[0] * X[6] + d[1] * X[7] + d[2], d[3] * X[6] + d[4] * X[7] + d[5]])
        u, v = b1 - a1, b1 - X[4:6]
        sin = (u[0] * v[1] - u[1] * v[0]) / (np.linalg.norm(u) * np.linalg.norm(v))
        if 0.5 < np.linalg.norm(v) < JOHNSON_LIMIT and abs(sin) > 0.1:
            return X, d


@pytest.mark.parametrize("trial", range(20))
def test_johnson_buckling_margin_gradient_vs_fd(trial):
    rng = np.random.default_rng(1000 + trial)
    X, d = _random_johnson_pose(rng)
    q = rng.normal(0, 2, 2)
    args = (*d, *q, 0.0, -1000.0, *JOHNSON_PARAMS)
    assert _generated.constraints.follower_length(*X, *d) < JOHNSON_LIMIT
    f = lambda x: np.atleast_1d(_generated.constraints.johnson_buckling_margin(*x, *args))  # noqa: E731
    g = _generated.constraints.johnson_buckling_margin_gradient(*X, *args)
    assert g.shape == (8,)
    fd = _fd_jacobian(f, X)[0]
    assert _rel_err(g, fd) < 1e-6
    # R_b (eq 15, 20) and L_f do not involve the crank pivot a0: neither does the margin
    assert np.all(g[:2] == 0.0) and np.abs(fd[:2]).max() < 1e-6 * np.abs(fd).max()


def test_wrapped_objective_gradient_vs_fd():
    import fourbar
    from fourbar.examples import paper_example
    ex = paper_example()
    D = fourbar.displacement_matrices(ex.points)
    X = ex.design_vector()
    g = fourbar.objective_gradient(X, D)
    fd = _fd_jacobian(lambda x: np.atleast_1d(fourbar.objective(x, D)), X)[0]
    assert _rel_err(g, fd) < 1e-6
    J = fourbar.constraint_jacobian(X, D, ex.q, ex.load_case)
    fdJ = _fd_jacobian(lambda x: fourbar.constraint_margins(x, D, ex.q, ex.load_case), X, h=1e-7)
    for j in range(8):
        for c in range(3):
            assert _rel_err(J[j, c], fdJ[j, c]) < 1e-6, (j, c)


def test_element_matrices_are_symmetric_and_rotation_orthogonal():
    k = _generated.elements.frame_element_local(2.0, 3.0, 0.5, 1.7)
    assert np.allclose(k, k.T)
    M = _generated.elements.element_rotation(np.linspace(-3, 3, 11))
    assert np.allclose(M @ np.swapaxes(M, -1, -2), np.eye(6))


def test_objective_gradient_chain_rule_equals_direct_derivative():
    """The generated gradient is written as 2 J^T g; it must equal differentiating eq 26's term."""
    from fourbar.symbolic import motion as symbolic_motion
    from fourbar.symbolic.common import X
    f, g = symbolic_motion.objective_term(), symbolic_motion.objective_term_gradient()
    assert all(sp.expand(sp.diff(f, x) - g[i]) == 0 for i, x in enumerate(X))


# --- kinematic constraints (Grashof, transmission, branch, order): Jacobians vs central differences ---

def _moved(d, p):
    return np.array([d[0] * p[0] + d[1] * p[1] + d[2], d[3] * p[0] + d[4] * p[1] + d[5]])


def _random_rigid(rng):
    th = rng.uniform(-np.pi, np.pi)
    return (np.cos(th), -np.sin(th), rng.normal(), np.sin(th), np.cos(th), rng.normal())


KC_LMIN = 0.5      # every length entering a margin (links, |b0 - a1_j|, |b1_j - a1_j|, |w_j|) at least this


def _random_kinematic_design(rng):
    """A design X and two poses (d, e) where every margin is smooth: no length below KC_LMIN and the
    crank's step from pose d to pose e away from half a turn (where atan2 jumps by 2 pi)."""
    while True:
        X, d, e = rng.normal(0, 2, 8), _random_rigid(rng), _random_rigid(rng)
        a0, a1, b0, b1 = X.reshape(4, 2)
        a1d, b1d, a1e = _moved(d, a1), _moved(d, b1), _moved(e, a1)
        wd, we = a1d - a0, a1e - a0
        lengths = [a1 - a0, b1 - a1, b1 - b0, b0 - a0, b0 - a1d, b1d - a1d, wd, we]
        angle = np.arctan2(wd[0] * we[1] - wd[1] * we[0], wd @ we)
        if min(np.linalg.norm(v) for v in lengths) > KC_LMIN and abs(angle) < np.pi - 0.2:
            return X, d, e


KINEMATIC_JACOBIANS = [   # (value, Jacobian, extra arguments after X given (d, e)); "L:": in the link lengths
    ("link_lengths", "link_lengths_jacobian", lambda d, e: ()),
    ("L:crank_rocker_margins", "crank_rocker_length_jacobian", lambda d, e: ()),
    ("L:double_crank_margins", "double_crank_length_jacobian", lambda d, e: ()),
    ("L:transmission_margins", "transmission_length_jacobian", lambda d, e: (np.radians(40.0), np.radians(140.0))),
    ("L:link_margins", "link_margins_length_jacobian", lambda d, e: (0.3,)),
    ("branch_sine", "branch_sine_gradient", lambda d, e: d),
    ("order_step", "order_step_jacobian", lambda d, e: (*d, *e)),
]


def _kinematic_pair(kc, value, jacobian):
    """(value, Jacobian) in X of a generated pair; for a margin in the link lengths ("L:") both
    composed with the generated lengths: the Jacobian by the chain rule, dm/dL dL/dX, as the
    integrated synthesis composes them (fourbar.studies.integrated_program.selection_margins)."""
    if not value.startswith("L:"):
        return getattr(kc, value), getattr(kc, jacobian)
    f, J = getattr(kc, value[2:]), getattr(kc, jacobian)
    return (lambda *a: f(*kc.link_lengths(*a[:8]), *a[8:]),
            lambda *a: J(*kc.link_lengths(*a[:8]), *a[8:]) @ kc.link_lengths_jacobian(*a[:8]))


@pytest.mark.parametrize("value,jacobian,extra", KINEMATIC_JACOBIANS, ids=[v for v, _, _ in KINEMATIC_JACOBIANS])
def test_kinematic_constraint_jacobians_vs_fd(value, jacobian, extra):
    """Each generated Jacobian against central differences with the absolute step h = 1e-5.

    Tolerance from the step: the central difference errs by h^2/6 |f'''| (truncation) plus about
    eps |f| / h (round-off). The margins are dimensionless (homogeneous of degree 0 in the lengths),
    so each derivative with respect to a coordinate brings a factor of at most ~1/length:
    |f'''| <= K F / KC_LMIN^3 with F = max(1, |f|) (|f| <= 2 but for the transmission margins, whose
    cos mu grows like length^2 / (c f) where the loop cannot close) and a generous K = 100. That gives
    F (100 h^2 / (6 KC_LMIN^3) + 4 eps / h) = F (1.3e-8 + 9e-11); the observed errors are below
    F 1e-9. A wrong derivative errs by O(F / length), some 1e7 times more.
    """
    from fourbar._generated import kinematic_constraints as kc
    h = 1e-5
    f, J = _kinematic_pair(kc, value, jacobian)
    rng = np.random.default_rng(4040)
    for _ in range(25):
        X, d, e = _random_kinematic_design(rng)
        args = extra(d, e)
        jac = np.asarray(J(*X, *args))
        F = max(1.0, np.abs(f(*X, *args)).max())
        tol = F * (100 * h**2 / (6 * KC_LMIN**3) + 4 * np.finfo(float).eps / h)
        fd = np.stack([(np.atleast_1d(f(*(X + h * ei), *args)) - np.atleast_1d(f(*(X - h * ei), *args))) / (2 * h)
                       for ei in np.eye(8)], axis=-1)
        assert jac.shape == np.shape(f(*X, *args)) + (8,)
        np.testing.assert_allclose(jac.reshape(fd.shape), fd, rtol=0, atol=tol)
        assert np.abs(fd).max() > 1e3 * tol          # the test can fail: the derivatives are not ~0


def _random_deflected_configuration(rng):
    """A configuration away from lock-up (sin of the transmission angle > 0.2, links > 1) with a
    stiff section (deflections ~1e-2 of the links), and the deflection scalars' arguments."""
    while True:
        a0, a1, b0, b1, q = rng.normal(0, 3, (5, 2))
        c, f = b1 - a1, b1 - b0
        sin = (c[0] * f[1] - c[1] * f[0]) / (np.linalg.norm(c) * np.linalg.norm(f))
        if abs(sin) > 0.2 and min(np.linalg.norm(v) for v in (a1 - a0, c, f)) > 1.0:
            return np.concatenate([a0, a1, b0, b1, q]), (0.3, -0.5, 200.0, 0.5, 1.0, 150.0, 1.5)


@pytest.mark.parametrize("value,jacobian", [("deflection_scalars", "deflection_scalars_jacobian"),
                                            ("first_order_unloaded", "first_order_unloaded_jacobian")])
def test_compensation_jacobians_vs_fd(value, jacobian):
    from fourbar._generated import compensation as gc
    rng = np.random.default_rng(77)
    f, J = getattr(gc, value), getattr(gc, jacobian)
    for _ in range(20):
        cfg, rest = _random_deflected_configuration(rng)
        fd = _fd_jacobian(lambda c: f(*c, *rest), cfg)
        assert _rel_err(J(*cfg, *rest), fd) < 1e-6


def test_unloaded_lengths_jacobian_vs_fd():
    from fourbar._generated import compensation as gc
    rng = np.random.default_rng(78)
    for _ in range(20):
        cfg, _ = _random_deflected_configuration(rng)
        args = np.concatenate([cfg[:8], rng.normal(0, 0.05, 4)])          # scalars small against the links
        fd = _fd_jacobian(lambda a: gc.unloaded_lengths(*a), args)
        assert _rel_err(gc.unloaded_lengths_jacobian(*args), fd) < 1e-6
        # zero deflection: the lengths are the configuration's own
        np.testing.assert_allclose(gc.unloaded_lengths(*cfg[:8], 0, 0, 0, 0),
                                   [np.linalg.norm(cfg[2:4] - cfg[0:2]), np.linalg.norm(cfg[6:8] - cfg[4:6])], rtol=1e-14)
