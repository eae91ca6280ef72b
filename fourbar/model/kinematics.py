"""Kinematics of the planar four-bar: link lengths, Grashof type, assembly, coupler pose,
transmission angle, and the crank angles at which prescribed poses are reached.

Notation (EQUATIONS.md): fixed pivots ``a0`` (crank), ``b0`` (follower); moving pivots ``a1``,
``b1`` in the coupler's first pose. Links: crank ``a0->a1`` (length r, the input), coupler
``a1->b1`` (c), follower ``b0->b1`` (f), ground ``a0->b0`` (g). Units: any consistent set; angles
in radians, transmission angles in degrees. Poses enter as displacement matrices D_j (eq 3).

Conventions
-----------
crank angle ``theta``: counter-clockwise angle of ``a1 - a0`` from +x, reported in [0, 2 pi)
    (the paper's printed crank angles use another convention, docs/reading_notes.md, note 4).
branch: sign of ``(b0 - a1) x (b1 - a1)``: +1 when ``b1`` is left of the directed line
    ``a1 -> b0``, -1 right of it, 0 at a toggle (a1, b1, b0 collinear) where the branches meet.
transmission angle ``mu`` (paper, section 7): angle at ``b1`` between coupler and follower, in
    [0, 180] deg, ``cos mu = (c^2 + f^2 - d^2) / (2 c f)`` with ``d = |a1 - b0|``; the same on both
    branches. ``d^2 = r^2 + g^2 - 2 r g cos(phi)`` (phi: crank angle from the ground line), so
    over a full rotation the extremes are at the dead centres ``d = |g - r|`` and ``d = g + r``.

The module-level functions are vectorized (arguments broadcast) for the selection algorithm
(section 7: Grashof filter, transmission-angle limits); the `FourBar` methods call them.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

from .._generated import kinematic_constraints as _gk
from .crank_angles import coupler_cost, fit_crank_angles, order_defect, pose_branches
from .poses import moved

__all__ = [
    "GRASHOF_TYPES", "CRANK_ROCKER", "DOUBLE_CRANK", "DOUBLE_ROCKER", "NON_GRASHOF",
    "CHANGE_POINT", "ROCKER_CRANK", "CHANGE_POINT_RTOL", "LINK_NAMES", "GRASHOF_SHORTEST_LINK", "grashof_margins",
    "grashof_type_codes", "crank_fully_rotates",
    "transmission_angle_from_diagonal", "transmission_angle_extremes", "Assembly",
    "CrankAngles", "FourBar",
]

#: Names of the Grashof types; ``GRASHOF_TYPES[code]`` names a code of `grashof_type_codes`.
GRASHOF_TYPES = ("crank-rocker", "double-crank", "double-rocker", "non-grashof", "change-point", "rocker-crank")
CRANK_ROCKER, DOUBLE_CRANK, DOUBLE_ROCKER, NON_GRASHOF, CHANGE_POINT, ROCKER_CRANK = range(6)
#: Relative tolerance on ``s + l == p + q`` for the change-point case.
CHANGE_POINT_RTOL = 1e-9
#: Link names (rows of `grashof_margins`); Grashof type -> index of its shortest link (its row).
LINK_NAMES = ("crank", "coupler", "follower", "ground")
GRASHOF_SHORTEST_LINK = {"crank-rocker": 0, "double-rocker": 1, "rocker-crank": 2, "double-crank": 3}
_TWO_PI = 2.0 * np.pi
_ASSEMBLY_RTOL = 1e-12  # tolerance on the squared half-chord near a toggle, relative to c^2
_TYPE_OF_SHORTEST = {k: GRASHOF_TYPES.index(t) for t, k in GRASHOF_SHORTEST_LINK.items()}


def _finite(value, name, shape=None):
    """Float array of ``value``; ValueError naming ``name`` if non-real, non-finite or mis-shaped."""
    try:
        arr = np.array(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be real number(s), got {value!r}") from None
    if shape is not None and arr.shape != shape:
        raise ValueError(f"{name} must have shape {shape}, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite, got non-finite value(s)")
    return arr


def _lengths(**named):
    """Validate named link lengths (finite, positive) and broadcast them together."""
    out = [_finite(value, name) for name, value in named.items()]
    for name, arr in zip(named, out):
        if np.any(arr <= 0):
            raise ValueError(f"{name} must be a positive length, got {arr[arr <= 0].flat[0]!r}")
    try:
        return np.broadcast_arrays(*out)
    except ValueError:
        shapes = ", ".join(f"{n} {a.shape}" for n, a in zip(named, out))
        raise ValueError(f"link lengths do not broadcast together: {shapes}") from None


def grashof_margins(crank, coupler, follower, ground):
    """Grashof margins (generated, :mod:`fourbar.symbolic.kinematics`), (..., 4, 6): row k (`LINK_NAMES`)
    all >= 0 iff link k is a shortest link and ``s + l <= p + q``; row `GRASHOF_SHORTEST_LINK[type]`
    is a type's set: ``(L_o - L_k) / P`` for the other links o, then ``(p + q - L_k - L_o) / P``."""
    return _gk.grashof_margins(*_lengths(crank=crank, coupler=coupler, follower=follower, ground=ground))


def _grashof_excess(margins):
    """``(s + l - (p + q)) / P`` from `grashof_margins` (exact: :mod:`fourbar.symbolic.kinematics`)."""
    return -margins[..., 3:].min(-1).max(-1)


def grashof_type_codes(crank, coupler, follower, ground, rtol=CHANGE_POINT_RTOL):
    """Grashof type of four-bars with the crank ``a0a1`` as input (paper, section 7).

    With shortest ``s``, longest ``l`` and the others ``p, q``: change-point when
    ``|s + l - (p + q)| <= rtol (p + q)``; else Grashof when ``s + l < p + q``, and then
    crank-rocker (crank shortest), double-crank (ground shortest), double-rocker (coupler
    shortest) or rocker-crank (follower shortest: the output turns fully, the input crank only
    rocks); else non-Grashof (triple rocker). A tie for the shortest goes to the first of crank,
    coupler, follower, ground. Evaluated from the generated margins (`grashof_margins`).

    Parameters
    ----------
    crank, coupler, follower, ground : array_like
        Positive link lengths, broadcast together. ``rtol``: tolerance of the change-point test.

    Returns
    -------
    ndarray of int
        ``GRASHOF_TYPES[code]`` names each code: 0 crank-rocker, 1 double-crank,
        2 double-rocker, 3 non-grashof, 4 change-point, 5 rocker-crank.
    """
    meets = (m := grashof_margins(crank, coupler, follower, ground)).min(-1) >= 0   # link k shortest, Grashof
    code = np.select([meets[..., k] for k in range(4)], [_TYPE_OF_SHORTEST[k] for k in range(4)], NON_GRASHOF)
    excess = _grashof_excess(m)                             # (s + l - pq) / P, and pq / P = (1 - excess) / 2
    code = np.where(np.abs(excess) <= rtol * (1.0 - excess) / 2.0, CHANGE_POINT, code)
    return code.astype(np.int64)[()]


def _diagonal_range(r, c, f, g):
    """Reachable range of ``d = |a1 - b0|``: crank circle range intersected with dyad reach."""
    return np.maximum(np.abs(g - r), np.abs(c - f)), np.minimum(g + r, c + f)


def crank_fully_rotates(crank, coupler, follower, ground, rtol=CHANGE_POINT_RTOL):
    """True where the crank turns fully (both dead centres reachable, ``g + r <= c + f``, ``|g - r| >= |c - f|``):
    crank-rockers, double-cranks and their change points, the crank or ground rows of `grashof_margins` >= -rtol."""
    return (grashof_margins(crank, coupler, follower, ground)[..., [0, 3], :].min(-1).max(-1) >= -rtol)[()]


def transmission_angle_from_diagonal(coupler, follower, diagonal):
    """Transmission angle (deg, section 7) from ``d = |a1 - b0|``: ``cos mu = (c^2 + f^2 - d^2) /
    (2 c f)`` (generated), clipped to [-1, 1] for rounding at toggles (pass only ``|c-f| <= d <= c+f``)."""
    cos_mu = _gk.transmission_cos(coupler, follower, diagonal)
    return np.degrees(np.arccos(np.clip(cos_mu, -1.0, 1.0)))


def transmission_angle_extremes(crank, coupler, follower, ground):
    """``(mu_min_deg, mu_max_deg)`` over the crank's motion (paper, section 7), vectorized.

    ``mu`` grows with ``d = |a1 - b0|``, so the extremes are at the ends of the range of ``d``:
    for a fully rotating crank the dead centres ``d = |g - r|``, ``g + r`` (crank collinear with
    ground); for a crank that cannot rotate fully, the reachable range (on each arc of it)
    ``[max(|g - r|, |c - f|), min(g + r, c + f)]``, whose ends are then toggles (mu = 0 or 180).
    NaN where the lengths cannot close a loop (a link longer than the other three together).
    """
    r, c, f, g = _lengths(crank=crank, coupler=coupler, follower=follower, ground=ground)
    lo, hi = _diagonal_range(r, c, f, g)
    closes = lo <= hi * (1.0 + 1e-12)
    hi = np.maximum(lo, hi)
    return (np.where(closes, transmission_angle_from_diagonal(c, f, lo), np.nan)[()],
            np.where(closes, transmission_angle_from_diagonal(c, f, hi), np.nan)[()])


def _cross(u, v):
    return u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]


def _hom(points):
    return np.concatenate([points, np.ones(points.shape[:-1] + (1,))], -1)


def _wrap(angle):
    """Wrap to [0, 2 pi) (np.mod can round a tiny negative angle up to 2 pi)."""
    out = np.mod(angle, _TWO_PI)
    return np.where(out >= _TWO_PI, 0.0, out)


class Assembly(NamedTuple):
    """Configuration(s) at crank angle(s) ``theta``: ``a1``, ``b1`` (..., 2); ``points``: None, dict
    name -> (..., 2) or (..., k, 2) array, as given to `FourBar`; ``assembled``: bool (...) mask,
    where False every coordinate but ``a1`` is NaN."""
    a1: np.ndarray
    b1: np.ndarray
    points: object
    assembled: np.ndarray


class CrankAngles(NamedTuple):
    """Result of `FourBar.crank_angles`: ``theta`` (N,) best-fit angles in [0, 2 pi); ``theta_pivot``
    (N,) angle of ``D_j a1`` about ``a0``; ``branch`` (N,) +1/-1 of each prescribed pose;
    ``residual`` (N,) RMS distance of the coupler points reached from those prescribed (inf where
    the crank cannot assemble near the pose); ``branch_defect``, ``order_defect``: bool."""
    theta: np.ndarray
    theta_pivot: np.ndarray
    branch: np.ndarray
    residual: np.ndarray
    branch_defect: bool
    order_defect: bool

    @property
    def defects(self):
        """Names of the defects found: a subset of ('branch defect', 'order defect')."""
        return tuple(n for n, on in (("branch defect", self.branch_defect),
                                     ("order defect", self.order_defect)) if on)


class FourBar:
    """A planar four-bar given by its pivots in the coupler's first pose (immutable).

    Parameters
    ----------
    a0, a1, b0, b1 : array_like, shape (2,)
        Crank fixed pivot, crank moving pivot, follower fixed pivot, follower moving pivot.
    coupler_points : dict of name -> 2-vector, or array_like (k, 2), optional
        Points carried rigidly by the coupler, in the first pose (e.g. p, q, r of pose 1).

    Raises ValueError (naming the argument) for non-finite or wrongly shaped input, a
    zero-length link or coincident fixed pivots.
    """

    __slots__ = ("_a0", "_a1", "_b0", "_b1", "_points", "_names")

    def __init__(self, a0, a1, b0, b1, coupler_points=None):
        p = {n: _finite(v, n, (2,)) for n, v in (("a0", a0), ("a1", a1), ("b0", b0), ("b1", b1))}
        scale = 1.0 + max(np.abs(v).max() for v in p.values())
        for i, j, what in (("a0", "b0", "fixed pivots a0 and b0 coincide (zero-length ground)"),
                           ("a0", "a1", "a1 coincides with a0 (zero-length crank a0->a1)"),
                           ("a1", "b1", "b1 coincides with a1 (zero-length coupler a1->b1)"),
                           ("b0", "b1", "b1 coincides with b0 (zero-length follower b0->b1)")):
            if np.hypot(*(p[j] - p[i])) <= 1e-12 * scale:
                raise ValueError(f"{i}, {j}: {what}; {i}={p[i].tolist()}, {j}={p[j].tolist()}")
        names, pts = None, None
        if isinstance(coupler_points, dict):
            names = tuple(coupler_points)
            pts = np.array([_finite(v, f"coupler_points[{k!r}]", (2,)) for k, v in coupler_points.items()]).reshape(-1, 2)
        elif coupler_points is not None:
            pts = _finite(coupler_points, "coupler_points")
        if pts is not None and (pts.ndim != 2 or pts.shape[1] != 2 or len(pts) == 0):
            raise ValueError(f"coupler_points must be a non-empty dict of 2-vectors or a (k, 2) array, "
                             f"got shape {pts.shape}")
        for name, arr in list(p.items()) + [("points", pts)]:
            if arr is not None:
                arr.setflags(write=False)
            object.__setattr__(self, "_" + name, arr)
        object.__setattr__(self, "_names", names)

    def __setattr__(self, name, value):
        raise AttributeError("FourBar is immutable; build a new one")

    def __reduce__(self):
        """Pickled as its constructor's arguments (it is immutable), so a FourBar, and every result
        holding one, crosses process boundaries (process pools, dask workers) and files."""
        points = None if self._points is None else (
            dict(zip(self._names, self._points)) if self._names is not None else self._points)
        return (type(self), (self._a0, self._a1, self._b0, self._b1, points))

    def __repr__(self):
        f = lambda v: f"({v[0]:.6g}, {v[1]:.6g})"  # noqa: E731
        return f"FourBar(a0={f(self._a0)}, a1={f(self._a1)}, b0={f(self._b0)}, b1={f(self._b1)})"

    a0 = property(lambda self: self._a0, doc="Crank fixed pivot.")
    a1 = property(lambda self: self._a1, doc="Crank moving pivot, first pose.")
    b0 = property(lambda self: self._b0, doc="Follower fixed pivot.")
    b1 = property(lambda self: self._b1, doc="Follower moving pivot, first pose.")

    @property
    def coupler_points(self):
        """Coupler points in the first pose, as given (dict or (k, 2) array), or None."""
        return self._pack(self._points)

    @property
    def _link_tuple(self):  # crank, coupler, follower, ground
        pairs = ((self._a0, self._a1), (self._a1, self._b1), (self._b0, self._b1), (self._a0, self._b0))
        return tuple(float(np.hypot(*(q - p))) for p, q in pairs)

    @property
    def link_lengths(self):
        """Dict with float keys ``crank``, ``coupler``, ``follower``, ``ground``."""
        return dict(zip(("crank", "coupler", "follower", "ground"), self._link_tuple))

    @property
    def perimeter(self):
        """Sum of the four link lengths (the selection's compactness measure, section 7)."""
        return float(sum(self._link_tuple))

    @property
    def grashof_type(self):
        """One of `GRASHOF_TYPES`, the crank a0a1 being the input (section 7)."""
        return GRASHOF_TYPES[int(grashof_type_codes(*self._link_tuple))]

    @property
    def crank_fully_rotates(self):
        """Whether the crank can turn a full revolution."""
        return bool(crank_fully_rotates(*self._link_tuple))

    @property
    def theta0(self):
        """Crank angle of the first pose, in [0, 2 pi)."""
        return float(_wrap(np.arctan2(*(self._a1 - self._a0)[::-1])))

    @property
    def branch(self):
        """Branch (+1/-1, 0 at a toggle) of the first-pose configuration; see module notes."""
        return int(self._branch_of(self._a1, self._b1))

    def _branch_of(self, a1, b1):
        cr = _cross(self._b0 - a1, b1 - a1)
        tol = 1e-12 * np.hypot(*np.moveaxis(self._b0 - a1, -1, 0)) * np.hypot(*np.moveaxis(b1 - a1, -1, 0))
        return np.where(np.abs(cr) <= tol, 0, np.sign(cr)).astype(int)

    def _branch_arg(self, branch):
        if branch is None:
            if self.branch == 0:
                raise ValueError("branch: the first pose is a toggle (a1, b1, b0 collinear); pass branch=+1 or -1")
            return self.branch
        b = np.asarray(branch)
        if b.size == 0 or not np.all((b == 1) | (b == -1)):
            raise ValueError(f"branch must be +1 or -1, got {branch!r}")
        return b.astype(int)

    def _pack(self, pts):
        if pts is None or self._names is None:
            return pts
        return {n: pts[..., i, :] for i, n in enumerate(self._names)}

    def _solve(self, theta, sign):
        """Circle intersection: a1 on the crank circle, b1 at distances c from a1, f from b0."""
        r, c, f, _ = self._link_tuple
        a1 = self._a0 + r * np.stack([np.cos(theta), np.sin(theta)], -1)
        d = self._b0 - a1
        dist = np.hypot(d[..., 0], d[..., 1])
        with np.errstate(divide="ignore", invalid="ignore"):
            x = (c * c - f * f + dist * dist) / (2.0 * dist)
            h2 = c * c - x * x
            ok = (dist > 1e-12 * (r + c + f)) & (h2 >= -_ASSEMBLY_RTOL * c * c)
            u = d / dist[..., None]
        h = np.sqrt(np.where(ok, np.maximum(h2, 0.0), np.nan))
        perp = np.stack([-u[..., 1], u[..., 0]], -1)
        b1 = a1 + x[..., None] * u + (np.asarray(sign) * h)[..., None] * perp
        return a1, b1, ok

    def _pose(self, a1, b1):
        """Homogeneous rigid transforms (..., 3, 3) taking (self.a1, self.b1) to (a1, b1)."""
        e0, e = self._b1 - self._a1, b1 - a1
        phi = np.arctan2(e[..., 1], e[..., 0]) - np.arctan2(e0[1], e0[0])
        cs, sn, T = np.cos(phi), np.sin(phi), np.zeros(phi.shape + (3, 3))
        T[..., 0, 0], T[..., 0, 1], T[..., 1, 0], T[..., 1, 1], T[..., 2, 2] = cs, -sn, sn, cs, 1.0
        T[..., :2, 2] = a1 - np.einsum("...ij,j->...i", T[..., :2, :2], self._a1)
        return T

    def _carry(self, a1, b1, pts):
        """Images (..., k, 2) of first-pose points ``pts`` (k, 2) under the coupler motion: the rigid
        motion of `_pose`, ``R(phi) (p - a1_first) + a1``, written out (the batched 3 x 3 products
        took most of a crank-angle search)."""
        e0, e = self._b1 - self._a1, b1 - a1
        phi = np.arctan2(e[..., 1], e[..., 0]) - np.arctan2(e0[1], e0[0])
        cs, sn = np.cos(phi)[..., None], np.sin(phi)[..., None]
        p = np.asarray(pts, float) - self._a1                     # (k, 2)
        return np.stack([cs * p[:, 0] - sn * p[:, 1] + a1[..., 0, None],
                         sn * p[:, 0] + cs * p[:, 1] + a1[..., 1, None]], -1)

    def assemble(self, theta, branch=None, check=True):
        """Positions of a1, b1 and the coupler points at crank angle(s) ``theta`` (an `Assembly`).

        Parameters
        ----------
        theta : float or array_like
            Crank angle(s), radians, counter-clockwise from +x of ``a0 -> a1``.
        branch : {+1, -1} or array_like, optional
            Assembly branch (module notes); default: the first pose's `branch`.
        check : bool
            If True raise ValueError (naming the angles) where the loop cannot close; if False
            mark them in ``Assembly.assembled`` (their coordinates are NaN).
        """
        theta = _finite(theta, "theta")
        sign = self._branch_arg(branch)
        a1, b1, ok = self._solve(theta, sign)
        if check and not np.all(ok):
            bad = np.atleast_1d(theta)[~np.atleast_1d(ok)]
            raise ValueError(f"theta: the four-bar cannot be assembled at crank angle(s) {bad[:6].round(6).tolist()} rad "
                             f"({np.degrees(bad[:6]).round(4).tolist()} deg){' ...' if bad.size > 6 else ''}")
        pts = None if self._points is None else self._carry(a1, b1, self._points)
        return Assembly(a1, b1, self._pack(pts), ok)

    def coupler_pose(self, theta, branch=None):
        """Rigid transform(s) (3, 3) or (..., 3, 3) taking the first-pose coupler to its pose at
        ``theta``, like the paper's D_j (eq 3); ValueError where it cannot be assembled."""
        asm = self.assemble(theta, branch)
        return self._pose(asm.a1, asm.b1)

    def coupler_points_at(self, theta, branch=None):
        """Coupler points at ``theta`` (dict or (..., k, 2) array as given); ValueError if none were given."""
        if self._points is None:
            raise ValueError("coupler_points: this FourBar was built without coupler points")
        return self.assemble(theta, branch).points

    def transmission_angle(self, theta, branch=None):
        """Transmission angle (deg) at crank angle(s) ``theta`` (section 7); same on both branches."""
        asm = self.assemble(theta, branch)
        _, c, f, _ = self._link_tuple
        return transmission_angle_from_diagonal(c, f, np.linalg.norm(asm.a1 - self._b0, axis=-1))[()]

    def transmission_angle_range(self):
        """(min_deg, max_deg) over a full rotation, or the reachable range (`transmission_angle_extremes`)."""
        lo, hi = transmission_angle_extremes(*self._link_tuple)
        return float(lo), float(hi)

    def crank_angles(self, displacements, refine=True, branch=None):
        """Crank angles reaching prescribed poses, their branches, branch and order defects.

        Parameters
        ----------
        displacements : array_like, (N, 3, 3) or (3, 3)
            ``D_j`` mapping the first pose to pose j (paper, eq 3; rigid or affine).
        branch : {+1, -1}, optional
            Fit every pose on this assembly branch (e.g. the mechanism's own, ``self.branch``)
            instead of the branch each prescribed pose implies; the branch defect is still
            reported from the prescribed poses.
        refine : bool
            If False, the angle of ``D_j a1`` about ``a0``. If True (default), the least-squares
            fit of the coupler points reached to the prescribed ``D_j`` images (of a1 and b1 if
            the FourBar has no coupler points) by the one crank-angle search,
            :func:`fourbar.model.crank_angles.fit_crank_angles`: the crank's range in closed
            form, a grid inside it (and the pivot angle), shrinking grids to convergence.

        Returns
        -------
        CrankAngles
            Branch of pose j: sign of ``(b0 - a1_j) x (b1_j - a1_j)``, ``a1_j = D_j a1``,
            ``b1_j = D_j b1`` (a toggle pose takes the majority). ``branch_defect``: poses on
            different branches (a warning for non-Grashof linkages, whose branches join at
            toggles). ``order_defect``: :func:`fourbar.model.crank_angles.order_defect`.
        """
        D = _finite(displacements, "displacements")
        D = D[None] if D.shape == (3, 3) else D
        if D.ndim != 3 or D.shape[1:] != (3, 3):
            raise ValueError(f"displacements must have shape (N, 3, 3) or (3, 3), got {D.shape}")
        if not np.allclose(D[:, 2, :], [0.0, 0.0, 1.0], atol=1e-9):
            raise ValueError("displacements: last row of each D_j must be (0, 0, 1)")
        found, defect = pose_branches(self, D)
        theta_pivot = _wrap(np.arctan2(*(moved(D, self._a1) - self._a0).T[::-1]))
        branch = found if branch is None else np.full(len(D), self._branch_arg(branch))
        ref = self._points if self._points is not None else np.stack([self._a1, self._b1])
        target = np.einsum("nij,kj->nki", D[:, :2], _hom(ref))
        if refine:
            fit = fit_crank_angles(self, ref, target, branch, start=theta_pivot)
            theta, cost = fit.theta, fit.cost
        else:
            theta = theta_pivot
            cost = coupler_cost(self, ref, target, branch, theta[:, None])[:, 0]
        residual = np.sqrt(cost / len(ref))
        return CrankAngles(theta, theta_pivot, branch, residual, defect, order_defect(self, theta))

    def crank_angle_at_pose(self, D, refine=True):
        """Best-fit crank angle (float, [0, 2 pi)) for one displacement matrix ``D`` (3, 3)."""
        D = _finite(D, "D")
        if D.shape != (3, 3):
            raise ValueError(f"D must be a 3x3 displacement matrix, got shape {D.shape}")
        return float(self.crank_angles(D, refine).theta[0])
