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
ordered by objective 26, exact pairs first when they tie.
"""
from dataclasses import dataclass

import numpy as np

from ..model.poses import displacement_matrices, validate_points
from .burmester import center_point_curve, circle_point_for, exact_dyads
import fourbar.synthesis.kernels as kernels

__all__ = ["Seeds", "seed_designs", "pose_frame", "latin_hypercube", "BOX_FACTOR", "DEGENERATE_LINK"]

#: Half-width of the start box, in multiples of the poses' largest half-extent along a principal axis.
BOX_FACTOR = 2.5
#: A design with a link shorter than this times the poses' size is no four-bar.
DEGENERATE_LINK = 1e-2
#: Designs closer than this times the poses' size are one start.
DEDUPE = 1e-3
#: Most 5-pose subsets whose exact dyads seed the starts.
MAX_SUBSETS = 6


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
        try:
            centres, circles = center_point_curve(pts, n=48)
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
    order = np.lexsort((crank, origin != "exact", rel))
    X, origin, f = X[order], origin[order], f[order]
    chosen = []
    for k in range(len(X)):                      # keep the first of near-duplicates (the better one)
        if not chosen or np.all(np.max(np.abs(X[k] - X[chosen]), axis=1) > DEDUPE * size):
            chosen.append(k)
    return Seeds(x=X[chosen], objective=f[chosen], origin=tuple(origin[chosen]), centre=centre, axes=axes,
                 spread=spread, size=size)
