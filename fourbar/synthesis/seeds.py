"""Starting designs for the local SQP solves, seeded from exact solutions and a space-filling
design, the same in any unit and any frame.

SQP (:func:`fourbar.synthesize`) is local: its answer is the basin it starts in. Good starts are
designs that already reach some of the poses exactly:

- **exact dyads** (Burmester theory, :mod:`fourbar.synthesis.burmester`): for N >= 5 poses the 0,
  2 or 4 real dyads of several 5-pose subsets (the first and last pose and others spread between
  them); for N = 4 dyads along the center-point curve; for N = 2, 3 the circle points of center
  points spread over the poses' box. Every ordered pair of two different dyads is a four-bar
  (crank dyad, follower dyad);
- a **Latin hypercube** (McKay, Beckman and Conover 1979; :func:`latin_hypercube`, the same
  numbers as ``scipy.stats.qmc.LatinHypercube``) of pivots in a square box aligned with the
  principal axes of the pose points, centred on their centroid, of half-width ``BOX_FACTOR``
  times the poses' largest half-extent along those axes, so that the starts rotate, move and
  scale with the problem.

Designs with a link shorter than ``DEGENERATE_LINK`` times the poses' size are dropped, and
near-duplicates (closer than ``DEDUPE`` times the size) merged. :func:`seed_designs` returns them
ordered by objective 26; where they tie, exact pairs first, then those without a branch defect
(`_branch_defect`), then the shorter crank.
"""
from dataclasses import dataclass

import numpy as np

from ..model.poses import displacement_matrices, validate_points
from .burmester import center_point_curve, circle_point_for, exact_dyads
import fourbar.synthesis.kernels as kernels

__all__ = ["Seeds", "seed_designs", "starting_designs", "pose_frame", "CanonicalFrame", "canonical_round",
           "latin_hypercube", "rank_key", "ranking_objective", "perimeter_rank",
           "BOX_FACTOR", "DEGENERATE_LINK", "EXACT_OBJECTIVE"]

#: Half-width of the start box, in multiples of the poses' largest half-extent along a principal axis.
BOX_FACTOR = 2.5
#: A design with a link shorter than this times the poses' size is no four-bar.
DEGENERATE_LINK = 1e-2
#: Designs closer than this times the poses' size are one start.
DEDUPE = 1e-3
#: Most 5-pose subsets whose exact dyads seed the starts.
MAX_SUBSETS = 6
#: Objective 26 at or below this times size^4 is zero to round-off: an exact solution (planted
#: problems end at 1e-29 to 1e-20 size^4, the exact solutions of 4 poses, a continuum, at about
#: 1e-22; the paper's example, not exact, at 3.6e-5 size^4 without the load, 0.19 with it and the
#: selection conditions). Exact designs tie (`ranking_objective`): which of them has the smaller
#: round-off would depend on the unit and the frame.
EXACT_OBJECTIVE = 1e-16


@dataclass(frozen=True, eq=False)
class Seeds:
    """Starting designs (M, 8), their objective 26 (M,), their origin ("exact" or
    "space-filling") and the pose frame (centroid (2,), principal axes (2, 2) as columns, the
    largest half-extent of the pose points along them (2,), size: RMS distance of the pose points
    from the centroid)."""
    x: np.ndarray
    objective: np.ndarray
    origin: tuple
    centre: np.ndarray
    axes: np.ndarray
    spread: np.ndarray
    size: float


def pose_frame(points):
    """Centroid, principal axes (columns, right-handed), the largest half-extent of all pose points
    along each axis, and the RMS distance from the centroid (the poses' size): every quantity
    rotates, moves and scales with the problem."""
    flat = np.asarray(points, float).reshape(-1, 2)
    centre = flat.mean(axis=0)
    rel = flat - centre
    _, _, vt = np.linalg.svd(rel, full_matrices=False)
    axes = vt.T
    for k in range(2):                          # sign: the axis points towards the first pose's side
        if rel[:3].mean(axis=0) @ axes[:, k] < 0:
            axes[:, k] *= -1
    if np.linalg.det(axes) < 0:
        axes[:, 1] *= -1
    spread = np.abs(rel @ axes).max(axis=0)
    size = float(np.sqrt(np.mean(np.sum(rel ** 2, axis=1))))
    return centre, axes, spread, size


#: In :class:`CanonicalFrame`, every number of the problem is rounded to the power of two nearest
#: this fraction of its own scale (the coordinates: of the poses' size).
CANONICAL_QUANTUM = 1e-10


def canonical_round(a, scale):
    """``a`` rounded to the power of two nearest :data:`CANONICAL_QUANTUM` times ``scale``
    (unchanged for a scale of 0)."""
    a = np.asarray(a, float)
    if not scale > 0:
        return a
    quantum = 2.0 ** np.round(np.log2(CANONICAL_QUANTUM * scale))
    return np.round(a / quantum) * quantum


@dataclass(frozen=True)
class CanonicalFrame:
    """The poses' own frame and unit, where a multistart runs so that its answer does not depend
    on the user's frame or length unit: origin ``centre`` (the centroid of the pose points),
    ``axes`` (their principal axes, :func:`pose_frame`, or the identity for bounds given in the
    user's axes), length unit ``size`` (their RMS size). Every number of the problem in it is
    rounded to :data:`CANONICAL_QUANTUM` of its scale (`canonical_round`): a rotation,
    translation or change of unit of the input changes them by round-off only, which the rounding
    removes (unless a number lies within round-off of a rounding boundary), so the search takes
    bitwise the same steps. Each coordinate moves by at most 6e-11 of the poses' size. A design found in this
    frame is `design`'d back to the user's, where it is measured against the user's own poses."""
    centre: np.ndarray
    axes: np.ndarray
    size: float

    @classmethod
    def of(cls, points, principal_axes=True):
        centre, axes, _, size = pose_frame(points)
        return cls(centre, axes if principal_axes else np.eye(2), size)

    def points(self, points):
        """Points (..., 2) of the user's frame in this one, rounded."""
        return canonical_round((np.asarray(points, float) - self.centre) @ self.axes / self.size, 1.0)

    def design(self, X):
        """Designs X (..., 8) of this frame -> the user's frame and unit."""
        X = np.asarray(X, float)
        return (X.reshape(X.shape[:-1] + (4, 2)) @ self.axes.T * self.size + self.centre).reshape(X.shape)

    def bounds(self, b):
        """Bounds (8, 2) of the design coordinates, user's axes (``axes`` the identity) -> this frame,
        rounded (infinite ones stay)."""
        return canonical_round((np.asarray(b, float) - np.tile(self.centre, 4)[:, None]) / self.size, 1.0)

    def held(self, held):
        """Held design coordinates ``{index: value}``, user's axes (``axes`` the identity) -> this
        frame, rounded."""
        return {i: float(canonical_round((v - self.centre[i % 2]) / self.size, 1.0)) for i, v in held.items()}

    def load_case(self, lc):
        """A LoadCase in this frame: the force rotated into the axes; in the unit ``size``: torque
        limit and deflection limit / size, diameters / size, moduli and yield strength * size^2
        (the margins of eqs 18, 21 and 25 are unchanged), each rounded to its own scale."""
        if lc is None:
            return None
        from ..model.elastic import RoundRod
        L = self.size
        r = lambda v: float(canonical_round(v, abs(v)))                              # noqa: E731
        rod = lambda s: RoundRod(r(s.E * L ** 2), r(s.diameter / L))                   # noqa: E731
        f = self.axes.T @ lc.force
        return lc.replace(force=canonical_round(f, float(np.linalg.norm(f))), tau_max=r(lc.tau_max / L),
                          delta_max=r(lc.delta_max / L), crank=rod(lc.crank), follower=rod(lc.follower),
                          yield_strength=None if lc.yield_strength is None else r(lc.yield_strength * L ** 2))


def _subsets(n):
    """Up to MAX_SUBSETS index sets of 5 poses: spread over 0..n-1, always distinct."""
    out = []
    base = np.linspace(0, n - 1, 5)
    for shift in np.linspace(0, 1, MAX_SUBSETS, endpoint=False):
        idx = tuple(sorted({int(round(b + shift * (n - 1) / 4)) % n for b in base}))
        if len(idx) == 5 and idx not in out:
            out.append(idx)
    return out or [tuple(range(5))]


def _exact_dyads(pts, centre, axes, spread, size):
    n = len(pts)
    dyads = []
    if n >= 5:
        for idx in _subsets(n):
            try:
                dyads += exact_dyads(pts[list(idx)])
            except ValueError:                   # a degenerate subset: no exact dyads from it
                continue
    elif n == 4:
        try:                # sampled in the poses' own frame (its line directions start from an axis of
            local = (pts - centre) @ axes / size           # the frame given): the same dyads in any frame
            centres, circles = (centre + size * c @ axes.T for c in center_point_curve(local, n=48))
            ok = np.all(np.isfinite(centres), axis=1) & np.all(np.isfinite(circles), axis=1)
            dyads += list(zip(centres[ok], circles[ok]))
        except ValueError:
            pass
    else:                                       # 2 or 3 poses: every center point has a circle point
        half = BOX_FACTOR * spread.max()
        u = np.linspace(-1, 1, 5)
        grid = np.array([centre + axes @ (half * np.array((a, b))) for a in u for b in u])
        try:
            circles = circle_point_for(pts, grid)
            dyads += [(a0, a1) for a0, a1 in zip(grid, circles) if np.all(np.isfinite(a1))]
        except ValueError:
            pass
    far = [(np.asarray(a0, float), np.asarray(a1, float)) for a0, a1 in dyads
           if np.hypot(*(np.asarray(a1) - a0)) >= DEGENERATE_LINK * size
           and np.hypot(*(np.asarray(a0) - centre)) <= 50 * size]
    pairs = [np.concatenate([c[0], c[1], f[0], f[1]]) for i, c in enumerate(far) for j, f in enumerate(far)
             if i != j]
    return np.array(pairs).reshape(-1, 8)


def starting_designs(seeds, n_starts):
    """The starts of a multistart of ``n_starts`` from ``seeds`` (:func:`seed_designs`): up to a
    quarter exact dyad pairs (at least two: a pair and its swap; best objective first), the rest
    space-filling, so that the starts are not all neighbours of one exact solution (on a 7-pose set
    the 8 best exact pairs all slid into one degenerate design). Returns (starts (M, 8), how many
    are exact), M <= n_starts."""
    origin = np.array(seeds.origin)
    exact = seeds.x[origin == "exact"][: min(n_starts, max(2, n_starts // 4))]
    filling = seeds.x[origin == "space-filling"][: n_starts - len(exact)]
    return np.concatenate([exact, filling]), len(exact)


def ranking_objective(f, size):
    """Objective 26 ``f`` as the syntheses rank their starts by: 0 for an exact solution (at most
    ``EXACT_OBJECTIVE * size^4``, ``size`` the poses' RMS size), so that exact solutions tie and
    are told apart by what they reach and by `perimeter_rank`, the same in any unit and frame;
    inf where not finite; else ``f``."""
    f = float(f)
    return float("inf") if not np.isfinite(f) else 0.0 if f <= EXACT_OBJECTIVE * size ** 4 else f


def rank_key(f, x, size, pose_error=None):
    """The key by which the syntheses rank their answers (the smaller first): `ranking_objective`
    (exact solutions tie at 0); among exact ones the worst pose error (``pose_error``, where
    known) over ``size`` to 9 digits, then `perimeter_rank`; inf where x is not finite. Every part
    is a quantity of the design itself, so the ranking is the same in any unit and frame."""
    obj = ranking_objective(f, size)
    err = 0.0
    if obj == 0.0 and pose_error is not None:
        err = round(pose_error / size, 9) if np.isfinite(pose_error) else float("inf")
    return (obj, err, perimeter_rank(x, size) if np.all(np.isfinite(x)) else float("inf"))


def perimeter_rank(x, size):
    """The perimeter (the sum of the four link lengths, section 7's compactness) of the design x
    over the poses' size, to 9 digits: the last tie-break of the syntheses' ranking (the smaller
    first), a quantity of the design itself, so the same in any unit and frame."""
    piv = np.asarray(x, float).reshape(4, 2)
    links = ((0, 1), (1, 3), (2, 3), (0, 2))        # crank, coupler, follower, ground
    return round(float(sum(np.linalg.norm(piv[j] - piv[i]) for i, j in links)) / size, 9)


def latin_hypercube(n, d, rng):
    """n points of a scrambled Latin hypercube in (0, 1]^d (McKay, Beckman and Conover 1979): each
    of the d coordinates takes one point in each of the n strata ``((k - 1) / n, k / n]``, at a
    uniform random place in it, the strata in a random order per coordinate. The numbers are drawn
    from a child of the generator ``rng`` (``rng.spawn(1)[0]``), so they are the very numbers of
    ``scipy.stats.qmc.LatinHypercube(d, rng=rng).random(n)`` (strength 1, scrambled, not optimized;
    tests/test_seeds.py compares them bitwise). Written here because importing ``scipy.stats``
    takes about 0.7 s, a quarter of ``python -m fourbar reproduce``."""
    rng = rng.spawn(1)[0]
    jitter = rng.uniform(size=(n, d))
    strata = np.tile(np.arange(1, n + 1), (d, 1))
    for row in strata:
        rng.shuffle(row)
    return (strata.T - jitter) / n


def _space_filling(n, seed, centre, axes, spread):
    if n <= 0:
        return np.empty((0, 8))
    half = BOX_FACTOR * spread.max()
    u = latin_hypercube(n, 8, np.random.default_rng(seed)) * 2.0 - 1.0     # (n, 8) in [-1, 1]
    local = u.reshape(n, 4, 2) * half
    return (centre + local @ axes.T).reshape(n, 8)


def _not_degenerate(X, size):
    piv = X.reshape(-1, 4, 2)
    links = ((0, 1), (1, 3), (2, 3), (0, 2))        # crank, coupler, follower, ground
    shortest = np.min([np.linalg.norm(piv[:, j] - piv[:, i], axis=-1) for i, j in links], axis=0)
    return shortest >= DEGENERATE_LINK * size


def _branch_defect(X, D):
    """Whether each design (M, 8) has a branch defect at the synthesis configurations: the branch
    sine (:func:`fourbar._generated.kinematic_constraints.branch_sine`, the sign of the assembly)
    changes sign between the poses, so the mechanism cannot pass through them all without being
    taken apart. Of exact solutions tied on the objective (4 poses: a continuum of them) those
    without come first."""
    from .._generated.kinematic_constraints import branch_sine
    from ..model.poses import d_entries
    with np.errstate(all="ignore"):
        s = branch_sine(*(X[:, i, None] for i in range(8)), *d_entries(D))
    return ~(np.all(s > 0, axis=1) | np.all(s < 0, axis=1))


def seed_designs(points, n_space=16, seed=0, displacements=None):
    """Starting designs for ``points`` (a :class:`Seeds`): exact dyad pairs and ``n_space``
    space-filling designs, non-degenerate, deduplicated, ordered by objective 26."""
    pts = validate_points(points, "points", min_poses=2)
    centre, axes, spread, size = pose_frame(pts)
    D = displacement_matrices(pts) if displacements is None else np.asarray(displacements, float)
    exact = _exact_dyads(pts, centre, axes, spread, size)
    filling = _space_filling(int(n_space), seed, centre, axes, spread)
    X = np.concatenate([exact, filling])
    origin = np.array(["exact"] * len(exact) + ["space-filling"] * len(filling))
    keep = np.all(np.isfinite(X), axis=1) & _not_degenerate(X, size)
    X, origin = X[keep], origin[keep]
    with np.errstate(all="ignore"):
        f = kernels.objective(X, D)
    f = np.where(np.isfinite(f), f, np.inf)
    # ties (a dyad pair and the same pair swapped have the same objective, to round-off) are broken
    # by quantities of the design itself, not by round-off, so that the order moves with the frame:
    # the objective to 9 digits relative to size^4, then the shorter crank first
    rel = np.round(np.where(np.isfinite(f), f / size ** 4, np.inf), 9)
    crank = np.round(np.linalg.norm(X[:, 2:4] - X[:, 0:2], axis=1) / size, 9)
    order = np.lexsort((crank, _branch_defect(X, D), origin != "exact", rel))
    X, origin, f = X[order], origin[order], f[order]
    chosen = []
    for k in range(len(X)):                      # keep the first of near-duplicates (the better one)
        if not chosen or np.all(np.max(np.abs(X[k] - X[chosen]), axis=1) > DEDUPE * size):
            chosen.append(k)
    return Seeds(x=X[chosen], objective=f[chosen], origin=tuple(origin[chosen]), centre=centre, axes=axes,
                 spread=spread, size=size)
