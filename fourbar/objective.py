"""The non-linear program of section 6: objective 26 and constraints 18, 21, 25 over all poses.

Each function takes the design vector ``X = (a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y)`` (shape
(8,), or (..., 8) for many designs at once) and the displacement matrices ``D`` (N, 3, 3) of
eq 3, and evaluates every pose in one vectorized call of the generated code
(:mod:`fourbar._generated.motion`, :mod:`fourbar._generated.constraints`).

The public functions check their inputs (a ValueError names the argument) and raise
:class:`fourbar.LockupError` where a margin is undefined (a1, b1, b0 collinear at some pose).
The solvers call the unchecked ``_``-prefixed twins inside their loops, where inputs are known
to be valid and a lock-up must become an infeasible point rather than an error.
"""
import numpy as np

from ._generated import constraints as _gc
from ._generated import motion as _gm
from ._validate import array
from .poses import d_entries

__all__ = ["objective", "objective_gradient", "constant_length_residuals", "constraint_margins",
           "constraint_jacobian", "CONSTRAINT_NAMES"]

#: Names of the three constraints per pose, in the order of :func:`constraint_margins`.
CONSTRAINT_NAMES = ("torque (eq 18)", "buckling (eq 21)", "deflection (eq 25)")


def _split(X, D):
    X = np.asarray(X, dtype=float)
    D = np.asarray(D, dtype=float)
    xs = tuple(X[..., None, i] for i in range(8))          # (..., 1) broadcasts against N poses
    return xs, d_entries(D)


def _constant_length_residuals(X, D):
    """(g_a, g_b) of eqs 1 and 2 for every pose: shape (..., N, 2)."""
    xs, ds = _split(X, D)
    return _gm.constant_length_residuals(*xs, *ds)


def _objective(X, D):
    """Objective 26: ``sum_j g_a,j^2 + g_b,j^2`` (pose 1 contributes zero). Shape (...)."""
    xs, ds = _split(X, D)
    return _gm.objective_term(*xs, *ds).sum(axis=-1)


def _objective_gradient(X, D):
    """Exact gradient of objective 26 with respect to X: shape (..., 8)."""
    xs, ds = _split(X, D)
    return _gm.objective_term_gradient(*xs, *ds).sum(axis=-2)


def _params(load_case):
    lc = load_case
    return (lc.tau_max, lc.crank.E, lc.crank.second_moment, lc.delta_max, lc.follower.E,
            lc.follower.second_moment)


def _johnson_poses(xs, ds, load_case):
    """Poses whose follower is shorter than Johnson's slenderness limit (only with a yield strength)."""
    from .elastic import _johnson_applies
    fo = load_case.follower
    return _johnson_applies(fo.E, fo.second_moment, fo.area, _gc.follower_length(*xs, *ds), load_case.yield_strength)


def _johnson_args(q, load_case):
    f, fo = load_case.force, load_case.follower
    return (q[:, 0], q[:, 1], f[0], f[1], fo.E, fo.second_moment, fo.area, load_case.yield_strength)


def _constraint_margins(X, D, q, load_case):
    """:func:`constraint_margins` without input checks (lock-ups give non-finite values)."""
    xs, ds = _split(X, D)
    q = np.asarray(q, dtype=float)
    f = load_case.force
    out = _gc.constraint_margins(*xs, *ds, q[:, 0], q[:, 1], f[0], f[1], *_params(load_case))
    if load_case.yield_strength is not None:
        short = _johnson_poses(xs, ds, load_case)
        cj = _gc.johnson_buckling_margin(*xs, *ds, *_johnson_args(q, load_case))
        out[..., 1] = np.where(short, cj, out[..., 1])
    return out


def _constraint_jacobian(X, D, q, load_case):
    """:func:`constraint_jacobian` without input checks."""
    xs, ds = _split(X, D)
    q = np.asarray(q, dtype=float)
    f = load_case.force
    out = _gc.constraint_margins_jacobian(*xs, *ds, q[:, 0], q[:, 1], f[0], f[1], *_params(load_case))
    if load_case.yield_strength is not None:
        short = _johnson_poses(xs, ds, load_case)
        gj = _gc.johnson_buckling_margin_gradient(*xs, *ds, *_johnson_args(q, load_case))
        out[..., 1, :] = np.where(short[..., None], gj, out[..., 1, :])
    return out


# --- checked public functions --------------------------------------------------------------------

def _check(X, D, q=None, load_case=None):
    X = array(X, "X", tail=(8,))
    D = array(D, "D", tail=(3, 3))
    if D.ndim != 3 or D.shape[0] < 1:
        raise ValueError(f"D must have shape (N, 3, 3) (fourbar.displacement_matrices), got {D.shape}")
    if not np.allclose(D[:, 2, :], (0.0, 0.0, 1.0)):
        raise ValueError("D: the last row of every displacement matrix must be (0, 0, 1) (eq 3)")
    if q is None:
        return X, D
    q = array(q, "q", tail=(2,))
    if q.shape != (D.shape[0], 2):
        raise ValueError(f"q must have shape (N, 2) = ({D.shape[0]}, 2), the load point in each pose; got {q.shape}")
    from .elastic import LoadCase
    if not isinstance(load_case, LoadCase):
        raise ValueError(f"load_case must be a fourbar.LoadCase, got {type(load_case).__name__}")
    return X, D, q


def _no_lockup(values, what):
    bad = ~np.isfinite(values)
    if np.any(bad):
        poses = sorted({int(i) + 1 for i in np.argwhere(bad)[:, -2 if values.ndim >= 2 else 0]})
        from .statics import LockupError
        raise LockupError(f"{what} undefined at pose(s) {poses}: lock-up configuration (a1, b1, b0 collinear, "
                          "eqs 15-17 singular) or a zero-length link")
    return values


def _raise_at_lockup(X, D):
    """LockupError where any pose's configuration a0, D_j a1, b0, D_j b1 is a lock-up (the
    tolerance of :func:`fourbar.statics.lockup_mask`, as for :func:`fourbar.static_loads`)."""
    from .poses import moved
    from .statics import LockupError, lockup_mask
    Xb = X[..., None, :]                                      # (..., 1, 8) against N poses
    locked = lockup_mask(Xb[..., 0:2], moved(D, Xb[..., 2:4]), Xb[..., 4:6], moved(D, Xb[..., 6:8]))
    if np.any(locked):
        poses = sorted({int(i) + 1 for i in np.argwhere(locked)[:, -1]})
        raise LockupError(f"lock-up configuration (a1, b1, b0 collinear) at pose(s) {poses}: the statics "
                          "(eqs 15-17) and so the margins of eqs 18, 21, 25 are singular there")


def constant_length_residuals(X, D):
    """(g_a, g_b) of eqs 1 and 2 for every pose: shape (..., N, 2)."""
    return _constant_length_residuals(*_check(X, D))


def objective(X, D):
    """Objective 26: ``sum_j g_a,j^2 + g_b,j^2`` over the poses (pose 1 contributes zero). Shape (...)."""
    return _objective(*_check(X, D))


def objective_gradient(X, D):
    """Exact gradient of objective 26 with respect to X (generated by sympy): shape (..., 8)."""
    return _objective_gradient(*_check(X, D))


def constraint_margins(X, D, q, load_case):
    """Margins of constraints 18, 21, 25 at every pose: shape (..., N, 3), feasible where >= 0.

    ``q`` (N, 2) is the load point in each pose. The margins are ``1 - (T/tau_max)^2`` (eq 18),
    ``1 - R_b / P_cr`` (eq 21 as ``1 - R_b L_f^2 / (pi^2 E_f I_f)``; compression only: a follower
    in tension gets >= 1) and ``1 - (delta/delta_max)^2`` (eq 25, delta the crank-tip deflection of
    eq 22), each at the pose's configuration ``a0, D_j a1, b0, D_j b1``. ``P_cr`` is Euler's load
    (eq 19); with a ``yield_strength`` in the load case, poses whose follower is shorter than
    Johnson's slenderness limit use Johnson's load (the paper's section 9 suggests it).
    Raises LockupError where a margin is undefined.
    """
    X, D, q = _check(X, D, q, load_case)
    _raise_at_lockup(X, D)
    with np.errstate(all="ignore"):
        return _no_lockup(_constraint_margins(X, D, q, load_case), "constraint margins")


def constraint_jacobian(X, D, q, load_case):
    """Exact Jacobian of :func:`constraint_margins` with respect to X: shape (..., N, 3, 8)."""
    X, D, q = _check(X, D, q, load_case)
    _raise_at_lockup(X, D)
    with np.errstate(all="ignore"):
        J = _constraint_jacobian(X, D, q, load_case)
    return _no_lockup(J.reshape(J.shape[:-2] + (-1,)), "constraint Jacobian").reshape(J.shape)
