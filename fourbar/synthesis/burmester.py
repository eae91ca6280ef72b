"""Exact dyad synthesis for 2 to 5 prescribed poses (Burmester theory).

A dyad is a fixed pivot ``a0`` (the *center point*) and a moving pivot ``a1`` (the *circle
point*, given in the coupler's first pose).  With the displacement matrices of Suh & Radcliffe
(1978), ``D_j = P_j inv(P_1)`` (eq 3 of Al-Smadi, Russell & Sodhi 2009), the dyad must keep its
length in every pose (eqs 1 and 2)::

    g_j = |D_j hom(a1) - a0|^2 - |a1 - a0|^2 = 0,    j = 2..N.

For a rigid displacement ``x -> R_j x + t_j`` (rotation angle ``theta_j``) half of ``g_j`` is::

    f_j = (1 - cos theta_j) (a0 . a1) + sin theta_j (a0 x a1) + a1 . (R_j^T t_j) - a0 . t_j
          + |t_j|^2 / 2,

which is bilinear: for a fixed ``a0`` it is *linear* in ``a1`` and vice versa.  Burmester theory
then gives, for N poses (N - 1 equations in 4 unknowns):

* N = 2: every ``a0`` works, ``a1`` lies on a line (a 3-parameter family);
* N = 3: a 2-parameter family, ``a1`` is unique for a generic ``a0``;
* N = 4: ``a0`` must lie on the *center-point curve*, the cubic ``det M(a0) = 0`` of the 3x3
  augmented linear system in ``a1`` (it passes through the six poles ``P_ik``);
* N = 5: 0, 2 or 4 real *Burmester points* (generically).

Method for 5 poses (:func:`exact_dyads`).  Only two bilinear monomials occur, ``m = a0 . a1`` and
``n = a0 x a1``.  Treating them as extra unknowns makes the 4 equations *linear* in the 6 unknowns
``z = (m, n, a0, a1)``; the solutions form a 2-plane ``z = z_p + N w`` (SVD, orthonormal ``N``).
Restoring ``m = a0 . a1`` and ``n = a0 x a1`` gives two conics in ``w = (lambda, mu)``, whose (at
most 4, by Bezout) intersections are the Burmester points: the resultant in ``mu`` is a quartic in
``lambda``.  This is equivalent to intersecting the center-point cubics of poses 1234 and 1235 but
without their spurious common points (the poles ``P12, P13, P23`` and the circular points at
infinity).  Every candidate is polished by Newton steps on the 4 original equations and kept only
if its residual is at round-off level; duplicates are merged.

Limits.  Poses are fitted by the nearest rigid motion (least squares on p, q, r), so for rounded
data the returned dyads satisfy the *rigid* conditions to round-off and eq 3's affine ones only to
the rounding level.  Degenerate pose sets (duplicate poses, pure translations, rotations about one
common pole) make the linear system rank-deficient or the conics share a component (a continuum of
solutions); these raise ValueError.  Nearly degenerate sets are ill-conditioned.  Tangent
(double) Burmester points may come out once, or be lost when round-off makes the pair complex;
solutions at or very near infinity (slider dyads) are not returned.  For N > 5 there is no exact
solution in general: use ``fourbar.synthesize`` (least squares, eq 26).

All functions work in any consistent length unit.  Internally coordinates are normalised (pose-set
centroid at the origin, unit RMS radius); the results are returned in the caller's units.
"""
from __future__ import annotations

import numpy as np

from .._validate import point as _as_points2
from ..model.poses import displacement_matrices, rigid_displacements, validate_points

__all__ = ["exact_dyads", "center_point_curve", "center_point_cubic", "circle_point_for",
           "dyad_for_center", "dyad_residuals"]

_CHART_ANGLES = (0.6180339887, 1.4142135624, 2.7182818285)  # generic rotations of the w-plane


# ----------------------------------------------------------------------------- input handling
def _validate(points, name="points", n_poses=None):
    """Pose set (N, 3, 2) checked by fourbar.poses, plus the 2 <= N <= 5 range of exact synthesis."""
    arr = validate_points(points, name)
    n = arr.shape[0]
    if n < 2:
        raise ValueError(f"{name} has {n} pose(s); dyad synthesis needs at least 2")
    if n > 5:
        raise ValueError(f"{name} has {n} poses; exact (Burmester) synthesis handles at most 5, "
                         "use fourbar.synthesize for N > 5")
    if n_poses is not None and n != n_poses:
        raise ValueError(f"{name} has {n} poses; this function needs exactly {n_poses}")
    return arr


class _PoseSet:
    """The poses, normalised (centroid 0, RMS size 1), as the rigid-displacement coefficients of
    ``f_j`` for poses 2..N."""

    def __init__(self, points):
        self.center = points.reshape(-1, 2).mean(axis=0)
        self.scale = float(np.sqrt(np.mean(np.sum((points - self.center) ** 2, axis=-1))))
        pts = (points - self.center) / self.scale
        D = rigid_displacements(pts)
        self.rot, self.t = D[:, :2, :2], D[:, :2, 2]
        self.cos, self.sin = self.rot[1:, 0, 0], self.rot[1:, 1, 0]
        self.tj = self.t[1:]
        self.u = np.einsum("jki,jk->ji", self.rot[1:], self.tj)  # R_j^T t_j
        self.h = 0.5 * np.sum(self.tj ** 2, axis=-1)
        self.near_default = pts[0].mean(axis=0)

    def to_norm(self, a):
        return (a - self.center) / self.scale

    def to_user(self, a):
        return self.center + self.scale * a

    def linear_in_a1(self, a0):
        """``C (..., N-1, 2)`` and ``e (..., N-1)`` with ``f_j = C_j . a1 - e_j`` (a0 normalised)."""
        a0 = a0[..., None, :]
        ja0 = np.stack([-a0[..., 1], a0[..., 0]], axis=-1)
        C = self.u + (1 - self.cos)[:, None] * a0 + self.sin[:, None] * ja0
        e = np.sum(self.tj * a0, axis=-1) - self.h
        return C, e

    def residual(self, x):
        C, e = self.linear_in_a1(x[:2])
        return C @ x[2:] - e

    def jacobian(self, x, C=None):
        """Jacobian of `residual` at x; ``C``: `linear_in_a1`'s C at x[:2], if at hand."""
        a0, a1 = x[:2], x[2:]
        if C is None:
            C, _ = self.linear_in_a1(a0)
        d_a0 = ((1 - self.cos)[:, None] * a1 + self.sin[:, None] * np.array([a1[1], -a1[0]])
                - self.tj)
        return np.hstack([d_a0, C])

    def newton_system(self, x):
        """(`jacobian`, `residual`) at x from one `linear_in_a1` (the very same numbers)."""
        C, e = self.linear_in_a1(x[:2])
        return self.jacobian(x, C), C @ x[2:] - e

    def solve_a1(self, a0, near):
        """Least-squares ``a1`` for normalised ``a0`` (..., 2); the one nearest ``near`` if not unique."""
        C, e = self.linear_in_a1(a0)
        r = e - np.einsum("...jk,...k->...j", C, near)
        return near + np.einsum("...kj,...j->...k", np.linalg.pinv(C), r)


# ----------------------------------------------------------------------------- 2 and 3 poses
def circle_point_for(points, a0, near=None):
    """Circle point (moving pivot in pose 1) ``a1`` that pairs with a center point ``a0``.

    Solves the N - 1 constant-length conditions (eqs 1-2 of Al-Smadi, Russell & Sodhi 2009, with
    the Suh & Radcliffe (1978) displacements of eq 3), which are linear in ``a1`` once ``a0`` is
    fixed, in the least-squares sense.

    Parameters
    ----------
    points : array_like, shape (N, 3, 2), 2 <= N <= 5
        Coupler points p, q, r of each pose.
    a0 : array_like, shape (..., 2)
        Center point(s) (fixed pivot), in the units of `points`.
    near : array_like, shape (2,), optional
        Where the solution is not unique (N = 2: ``a1`` lies on a line through the pole P12; or a
        rank-deficient ``a0`` such as a pole), return the solution nearest to `near`.  Default: the
        centroid of p, q, r in pose 1.

    Returns
    -------
    a1 : ndarray, shape (..., 2)
        For N = 3 the exact, generically unique circle point (Burmester: a 2-parameter family of
        dyads).  For N = 4 exact only when `a0` is on the center-point curve; for N = 5 only at a
        Burmester point (see :func:`exact_dyads`); otherwise the least-squares compromise.
    """
    prob = _PoseSet(_validate(points))
    a0n = prob.to_norm(_as_points2(a0, "a0"))
    nearn = prob.near_default if near is None else prob.to_norm(_as_points2(near, "near"))
    return prob.to_user(prob.solve_a1(a0n, nearn))


def dyad_for_center(points, a0, near=None):
    """Dyad ``(a0, a1)`` with the given fixed pivot, for 2 or 3 poses (any N in 2..5 accepted).

    Burmester theory: for 3 poses every center point ``a0`` has (generically) exactly one circle
    point, a 2-parameter family of dyads; for 2 poses the circle points of ``a0`` form a line (a
    1-parameter family for each ``a0``) and the point nearest `near` is returned.  See
    :func:`circle_point_for` for the parameters; returns ``(a0, a1)`` as float 2-vectors.
    """
    a0 = _as_points2(a0, "a0")
    if a0.shape != (2,):
        raise ValueError(f"a0 must be a single 2-vector; got shape {a0.shape}")
    return a0.copy(), circle_point_for(points, a0, near)


def dyad_residuals(points, a0, a1):
    """Constant-length conditions ``g_j = |D_j hom(a1) - a0|^2 - |a1 - a0|^2``, j = 2..N.

    Uses the (affine) displacement matrices of eq 3, ``D_j = P_j inv(P_1)`` (Suh & Radcliffe
    1978), as in eqs 1-2 of the paper.  `a0`, `a1` broadcast with shape (..., 2); the result has
    shape (..., N - 1) in squared length units.
    """
    import fourbar.synthesis.kernels as kernels      # the generated eq 1 (one formula, one place)
    D = displacement_matrices(_validate(points))
    a0, a1 = _as_points2(a0, "a0"), _as_points2(a1, "a1")
    a0, a1 = np.broadcast_arrays(a0, a1)
    X = np.concatenate([a0, a1, a0, a1], axis=-1)            # the dyad as both crank and follower
    return kernels.constant_length_residuals(X, D)[..., 1:, 0]


# ----------------------------------------------------------------------------- 4 poses
def _cubic_norm(prob, a0n, with_scale=False):
    C, e = prob.linear_in_a1(a0n)
    M = np.concatenate([C, -e[..., None]], axis=-1)
    det = np.linalg.det(M)
    return (det, np.prod(np.linalg.norm(M, axis=-1), axis=-1)) if with_scale else det


def center_point_cubic(points, a0):
    """Value of the center-point cubic ``det M(a0)`` for 4 poses (zero on the curve).

    ``M(a0)`` is the 3x3 augmented matrix of the linear equations in ``(a1, 1)``; its entries are
    affine in ``a0``, so the determinant is a cubic (Burmester's center-point curve).  It is
    evaluated in normalised coordinates, so the value is dimensionless; compare it with values at
    other points.  `a0` has shape (..., 2); the result has shape (...).
    """
    prob = _PoseSet(_validate(points, n_poses=4))
    return _cubic_norm(prob, prob.to_norm(_as_points2(a0, "a0")))


def _best_pole(prob):
    """Pole P_ik (fixed point of the relative motion i -> k) with the largest rotation."""
    best, n = None, len(prob.rot)
    for i in range(n):
        for k in range(i + 1, n):
            R = prob.rot[k] @ prob.rot[i].T
            t = prob.t[k] - R @ prob.t[i]
            weight = 1.0 - R[0, 0]                        # 2 sin^2(theta/2)
            if best is None or weight > best[0]:
                best = (weight, np.linalg.solve(np.eye(2) - R, t) if weight > 1e-12 else None)
    if best[1] is None:
        raise ValueError("points: the 4 poses are pure translations of one another; the "
                         "center-point curve is degenerate")
    return best[1]


def center_point_curve(points, n=721, radius=None):
    """Sample Burmester's center-point curve of 4 poses and the matching circle points.

    Every line through a pole ``P_ik`` (which lies on the cubic) meets the curve in two more
    points, the roots of a quadratic; the line is swept through `n` directions in [0, pi).

    Parameters
    ----------
    points : array_like, shape (4, 3, 2)
        Coupler points p, q, r of each pose.
    n : int
        Number of line directions (the result has ``2 n + 1`` rows).
    radius : float, optional
        Samples farther than this from the centroid of all points are set to NaN (the cubic has a
        branch to infinity).  Default: 10 times the RMS distance of the points from that centroid.

    Returns
    -------
    centers, circles : ndarray, shape (2 n + 1, 2)
        Center points ``a0`` and their circle points ``a1`` (pose 1); ``(centers[i], circles[i])``
        is an exact 4-pose dyad.  The rows trace the curve continuously apart from jumps at
        infinity; NaN rows mark gaps (no real point, cropped, or a circle point at infinity), so the
        arrays can be line-plotted directly.
    """
    prob = _PoseSet(_validate(points, n_poses=4))
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)):
        raise ValueError(f"n must be a whole number of samples, got {n!r}")
    if radius is not None and (isinstance(radius, (bool, str)) or not isinstance(radius, (int, float, np.number))
                               or not (np.isfinite(radius) and radius > 0)):
        raise ValueError(f"radius must be a positive length (or None for 10x the pose size), got {radius!r}")
    if int(n) < 2:
        raise ValueError(f"n must be at least 2; got {n}")
    rad = 10.0 if radius is None else float(radius) / prob.scale
    pole = _best_pole(prob)
    phi = np.linspace(0.0, np.pi, int(n), endpoint=False)
    d = np.stack([np.cos(phi), np.sin(phi)], axis=-1)
    nodes = np.array([-1.0, -0.5, 0.5, 1.0])
    vals, ref = _cubic_norm(prob, pole + nodes[:, None, None] * d, True)  # exact cubic in rho
    if np.abs(vals).max() <= 1e-10 * ref.max():
        raise ValueError("points: degenerate 4-pose set (the center-point cubic vanishes "
                         "identically: coincident poses or rotations about one common pole)")
    c = np.linalg.solve(np.vander(nodes, 4, increasing=True), vals)  # rho^0..rho^3; c[0] ~ 0
    c1, c2, c3 = c[1], c[2], c[3]
    with np.errstate(divide="ignore", invalid="ignore"):
        disc = c2 ** 2 - 4 * c3 * c1
        q = -0.5 * (c2 + np.where(c2 >= 0, 1.0, -1.0) * np.sqrt(disc))
        roots = np.sort(np.stack([q / c3, c1 / q], axis=-1), axis=-1)  # NaN where disc < 0
    rho = np.concatenate([roots[:, 0], roots[:, 1], roots[:1, 0]])
    dd = np.concatenate([d, d, d[:1]])
    centers = pole + rho[:, None] * dd
    centers[~(np.linalg.norm(centers, axis=-1) <= rad)] = np.nan
    ok = np.all(np.isfinite(centers), axis=-1)
    circles = np.full_like(centers, np.nan)
    circles[ok] = prob.solve_a1(centers[ok], prob.near_default)
    circles[~(np.linalg.norm(circles, axis=-1) <= 1e3 * rad)] = np.nan
    return prob.to_user(centers), prob.to_user(circles)


# ----------------------------------------------------------------------------- 5 poses
def _conic_intersections(Q1, Q2):
    """Approximate real intersections (lambda, mu) of two affine conics ``w^T Q w = 0``, w=(l,m,1)."""
    P = np.polynomial.polynomial
    for ang in _CHART_ANGLES:                             # rotate the chart to avoid degeneracy
        G = np.eye(3)
        G[:2, :2] = [[np.cos(ang), -np.sin(ang)], [np.sin(ang), np.cos(ang)]]
        A1, A2 = (G.T @ Q @ G for Q in (Q1, Q2))
        coeffs = [(Q[1, 1], np.array([2 * Q[1, 2], 2 * Q[0, 1]]),
                   np.array([Q[2, 2], 2 * Q[0, 2], Q[0, 0]])) for Q in (A1, A2)]
        (a1, b1, c1), (a2, b2, c2) = coeffs
        r1 = P.polysub(a1 * c2, a2 * c1)
        r2 = P.polysub(a1 * b2, a2 * b1)
        r3 = P.polysub(P.polymul(b1, c2), P.polymul(b2, c1))
        res = P.polysub(P.polymul(r1, r1), P.polymul(r2, r3))
        size = max(np.abs(A1).max(), np.abs(A2).max()) ** 4
        if np.abs(res).max() > 1e-12 * size:
            break
    else:
        raise ValueError("points: degenerate 5-pose set (the Burmester conics share a component, "
                         "i.e. a continuum of solutions)")
    res = np.trim_zeros(np.where(np.abs(res) > 1e-14 * np.abs(res).max(), res, 0.0), "b")
    out = []
    for lam in P.polyroots(res) if len(res) > 1 else []:
        if abs(lam.imag) > 1e-4 * (1 + abs(lam)):
            continue
        lam = lam.real
        cands = [np.array([lam, mu.real]) for a, b, c in coeffs
                 for mu in np.roots([a, P.polyval(lam, b), P.polyval(lam, c)])]
        score = [sum(abs(np.append(w, 1) @ Q @ np.append(w, 1)) for Q in (A1, A2))
                 / (1 + w @ w) for w in cands]
        keep = [w for w, s in zip(cands, score) if s <= max(min(score), 1e-8 * np.sqrt(size))]
        out.extend(G[:2, :2] @ w for w in keep)
    return out


def _newton(prob, x, steps=30):
    for _ in range(steps):
        J, r = prob.newton_system(x)
        dx = np.linalg.lstsq(J, -r, rcond=None)[0]
        x = x + dx
        if not np.all(np.isfinite(x)):
            return None
        if np.linalg.norm(dx) <= 1e-12 * (1 + np.linalg.norm(x)):
            J, r = prob.newton_system(x)
            return x + np.linalg.lstsq(J, -r, rcond=None)[0]
    return x


def exact_dyads(points):
    """All real dyads through 5 prescribed poses (Burmester points), by exact synthesis.

    Parameters
    ----------
    points : array_like, shape (5, 3, 2)
        Coupler points p, q, r of each pose (any consistent length unit).

    Returns
    -------
    list of (a0, a1)
        Every real solution of the 4 constant-length conditions (eqs 1-2 of Al-Smadi, Russell &
        Sodhi 2009 with the Suh & Radcliffe (1978) displacements D_j of eq 3): ``a0`` the fixed
        pivot (center point), ``a1`` the moving pivot in pose 1 (circle point), as float 2-vectors,
        sorted by ``a0``.  Burmester theory gives 0, 2 or 4 of them (1 or 3 only for tangent,
        double solutions).  Any two can be combined into a four-bar that reaches all 5 poses
        (possibly on different assembly branches or out of order, which is not checked here).

    Raises
    ------
    ValueError
        If `points` is not a valid (5, 3, 2) pose set, or the pose set is degenerate (duplicate
        poses, pure translations, all rotations about one pole).

    Notes
    -----
    See the module docstring: the bilinear terms ``a0 . a1`` and ``a0 x a1`` are linearised,
    leaving two conics whose 4 (complex) intersections are found through a quartic resultant,
    then each real candidate is polished by Newton's method on the original equations and
    verified; spurious and duplicate candidates are dropped.
    """
    prob = _PoseSet(_validate(points, n_poses=5))
    L = np.column_stack([1 - prob.cos, prob.sin, -prob.tj, prob.u])   # z = (m, n, a0, a1)
    U, S, Vt = np.linalg.svd(L)
    if S[-1] <= 1e-9 * S[0]:
        raise ValueError("points: degenerate 5-pose set (the linearised Burmester system has "
                         "rank < 4: duplicate poses, pure translations or a common pole?)")
    zp = Vt[:4].T @ ((U.T @ -prob.h) / S)
    H = np.column_stack([Vt[4:].T, zp])                    # z_k = H[k] . (lambda, mu, 1)

    def sym(a, b):
        return 0.5 * (np.outer(a, b) + np.outer(b, a))

    e3 = np.array([0.0, 0.0, 1.0])
    Q1 = sym(H[0], e3) - sym(H[2], H[4]) - sym(H[3], H[5])        # m - a0 . a1
    Q2 = sym(H[1], e3) - sym(H[2], H[5]) + sym(H[3], H[4])        # n - a0 x a1
    sols = []
    for w in _conic_intersections(Q1, Q2):
        z = H @ np.append(w, 1.0)
        x = _newton(prob, z[2:6])
        if x is None or np.linalg.norm(x) > 1e7:
            continue
        if np.abs(prob.residual(x)).max() > 1e-10 * (1 + x @ x):
            continue
        if all(np.linalg.norm(x - y) > 1e-7 * (1 + np.linalg.norm(x)) for y in sols):
            sols.append(x)
    sols.sort(key=lambda x: (x[0], x[1]))
    return [(prob.to_user(x[:2]), prob.to_user(x[2:])) for x in sols]
