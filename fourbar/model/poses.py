"""Prescribed coupler poses and displacement matrices (the paper's eq 3).

A pose set is an array ``points`` of shape (N, 3, 2): for pose j the coupler points p, q, r, each
(x, y). The displacement matrix ``D_j = P_j inv(P_1)`` (eq 3, pose matrix ``P = [[px, qx, rx],
[py, qy, ry], [1, 1, 1]]``) maps the first pose onto pose j. For exact data it is a rigid motion;
for rounded data (the paper's four decimals) it is only affine, and :func:`rigid_displacements`
gives the least-squares rigid fit instead (docs/reading_notes.md, note 11).
"""
import numpy as np

from .._validate import array

__all__ = ["validate_points", "pose_matrices", "displacement_matrices", "rigid_displacements",
           "rigidity_defect", "points_from_xytheta", "d_entries", "moved", "pose_size", "choose_displacements",
           "displacements_kind", "DISPLACEMENTS", "EXACT_RIGIDITY", "ROUNDING_RIGIDITY"]

#: Accepted values of the ``displacements`` argument of the synthesis functions.
DISPLACEMENTS = ("auto", "affine", "rigid")
#: A rigidity defect (:func:`rigidity_defect`) at most this is exact data (floating-point round-off).
EXACT_RIGIDITY = 1e-9
#: A rigidity defect above this is no rounding: the pose is scaled, sheared or mirrored.
ROUNDING_RIGIDITY = 0.1


#: The largest coordinate magnitude of a pose set (objective 26 is a fourth power of lengths).
MAX_COORDINATE = 1e60


def validate_points(points, name="points", min_poses=1, distinct=False):
    """Check a pose set: shape (N, 3, 2), finite, and p, q, r not collinear in any pose; with
    ``distinct`` (the syntheses' prescribed poses) also no two poses the same (to 1e-12 of the
    poses' extent): a repeated pose adds no condition, and poses all alike have no motion.

    Returns it as a float array. Raises ValueError naming ``name`` otherwise.
    """
    pts = array(points, name, tail=(3, 2), min_leading=min_poses)
    big = np.abs(pts).max() if pts.size else 0.0
    if big > MAX_COORDINATE:
        raise ValueError(f"{name}: coordinates up to {MAX_COORDINATE:g} in magnitude (objective 26 is a fourth power "
                         f"of lengths), got {big:.3g}; give them in a larger length unit")
    u = pts[:, 1] - pts[:, 0]
    v = pts[:, 2] - pts[:, 0]
    m = np.maximum(np.abs(u).max(-1), np.abs(v).max(-1))[:, None]       # per pose: scale-free
    with np.errstate(invalid="ignore", divide="ignore"):
        u, v = np.where(m > 0, u / m, 0.0), np.where(m > 0, v / m, 0.0)
    area2 = u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0]
    scale = np.maximum(np.einsum("ij,ij->i", u, u), np.einsum("ij,ij->i", v, v))
    bad = np.flatnonzero(np.abs(area2) <= 1e-12 * np.maximum(scale, np.finfo(float).tiny))
    if bad.size:
        raise ValueError(f"{name}: p, q, r are collinear (or coincide) in pose(s) {(bad + 1).tolist()}, "
                         "so the pose matrix of eq 3 is singular; give three non-collinear coupler points")
    if distinct and len(pts) > 1:
        # the largest distance between corresponding points of two poses, against the poses' size
        gap = np.linalg.norm(pts[:, None] - pts[None, :], axis=-1).max(axis=-1)
        same = [(int(i) + 1, int(j) + 1) for i, j in zip(*np.nonzero(np.triu(gap <= 1e-12 * pose_size(pts), 1)))]
        if same and len(same) == len(pts) * (len(pts) - 1) // 2:
            raise ValueError(f"{name}: all {len(pts)} poses are the same pose: there is no motion to generate; "
                             "give distinct poses of the coupler")
        if same:
            more = len(same) - 1
            also = "" if not more else f" (and {more} more pair{'s' if more > 1 else ''})"
            raise ValueError(f"{name}: poses {' and '.join(map(str, same[0]))} are the same pose{also}: a repeated "
                             "pose adds no condition; give each pose once")
    return pts


def pose_matrices(points):
    """Pose matrices ``P_j = [[px, qx, rx], [py, qy, ry], [1, 1, 1]]`` of eq 3, shape (N, 3, 3)."""
    pts = validate_points(points)
    P = np.ones((pts.shape[0], 3, 3))
    P[:, :2, :] = np.swapaxes(pts, 1, 2)
    return P


def displacement_matrices(points):
    """Displacement matrices of eq 3, ``D_j = P_j inv(P_1)``, for every pose (``D_1`` = identity).

    Parameters
    ----------
    points : array_like, shape (N, 3, 2)
        Coupler points p, q, r (x, y) of each pose.

    Returns
    -------
    ndarray, shape (N, 3, 3)
        Affine maps with last row (0, 0, 1); ``D_j @ [p1x, p1y, 1] = [pjx, pjy, 1]`` and likewise
        for q and r.
    """
    P = pose_matrices(points)
    D = np.linalg.solve(np.swapaxes(P[0], 0, 1)[None], np.swapaxes(P, 1, 2))   # (P1^T)^-1 Pj^T
    D = np.swapaxes(D, 1, 2)
    D[:, 2, :] = (0.0, 0.0, 1.0)
    D[0] = np.eye(3)              # exactly, by definition (the solve leaves round-off when P_1 is ill-conditioned)
    return D


def rigid_displacements(points):
    """Least-squares rigid motions (rotation + translation) taking pose 1's p, q, r to pose j's.

    The Kabsch/Procrustes fit, a proper rotation (no reflection). Returns (N, 3, 3).
    """
    pts = validate_points(points)
    c = pts.mean(axis=1)                               # (N, 2) centroids
    X0 = pts[0] - c[0]
    out = np.zeros((pts.shape[0], 3, 3))
    for j in range(pts.shape[0]):
        H = X0.T @ (pts[j] - c[j])
        U, _, Vt = np.linalg.svd(H)
        sgn = np.sign(np.linalg.det(Vt.T @ U.T)) or 1.0
        R = Vt.T @ np.diag([1.0, sgn]) @ U.T
        out[j, :2, :2] = R
        out[j, :2, 2] = c[j] - R @ c[0]
        out[j, 2, 2] = 1.0
    return out


def rigidity_defect(D):
    """How far each displacement's 2x2 block is from a rotation: ``|B^T B - I|`` (Frobenius).

    Zero for a rigid motion; for the paper's four-decimal poses it is not (docs/reading_notes.md, note 11).
    """
    D = array(D, "D", tail=(3, 3))
    B = D[..., :2, :2]
    return np.linalg.norm(np.swapaxes(B, -1, -2) @ B - np.eye(2), axis=(-2, -1))


def pose_size(points):
    """The largest distance between two prescribed coupler points: the size of the problem, in the
    poses' unit (independent of the frame). Tolerances such as the default pose tolerance are
    fractions of it."""
    flat = np.asarray(points, float).reshape(-1, 2)
    diff = flat[:, None, :] - flat[None, :, :]
    return float(np.sqrt(np.max(np.sum(diff ** 2, axis=-1))))


def choose_displacements(points, displacements="auto"):
    """The displacement matrices for a synthesis, and a note saying which were used.

    ``"affine"``: eq 3, ``D_j = P_j inv(P_1)``; ``"rigid"``: the least-squares rigid fits
    (:func:`rigid_displacements`); ``"auto"`` (default of the synthesis functions): eq 3 when the
    data are exactly rigid (every :func:`rigidity_defect` at most :data:`EXACT_RIGIDITY`), the
    rigid fits when they are only rounded (defect up to :data:`ROUNDING_RIGIDITY`; the note says
    so). In every mode a pose that is mirrored (the motion from pose 1 reverses orientation) or
    scaled or sheared beyond rounding (defect above :data:`ROUNDING_RIGIDITY`) raises a
    ValueError naming the pose: no rigid coupler can move that way.

    Returns ``(D, note)``.
    """
    if not isinstance(displacements, str) or displacements not in DISPLACEMENTS:
        raise ValueError(f"displacements must be one of {list(DISPLACEMENTS)}, got {displacements!r}")
    pts = validate_points(points, "points")
    D = displacement_matrices(pts)
    det = np.linalg.det(D[:, :2, :2])
    defect = rigidity_defect(D)
    mirrored = np.flatnonzero(det < 0)
    if mirrored.size:
        raise ValueError(f"points: pose(s) {(mirrored + 1).tolist()} are mirror images of pose 1 (p, q, r in the "
                         "opposite order around the triangle); a rigid coupler cannot reach them")
    bad = np.flatnonzero(defect > ROUNDING_RIGIDITY)
    if bad.size and displacements != "rigid":
        j = bad[np.argmax(defect[bad])]
        raise ValueError(f"points: pose(s) {(bad + 1).tolist()} are not rigid motions of pose 1: the triangle p, q, r "
                         f"is scaled or sheared (rigidity defect {defect[j]:.3g} at pose {j + 1}, area ratio "
                         f"{det[j]:.3g}); check the data, or fit rigid motions anyway with displacements='rigid' "
                         "(python -m fourbar design: --displacements rigid)")
    if displacements == "affine":
        return D, "eq 3 displacements (affine)"
    if displacements == "rigid" or defect.max() > EXACT_RIGIDITY:
        note = "least-squares rigid displacements"
        if displacements == "auto":
            note += (f" (the pose data are not exactly rigid: rigidity defect up to {defect.max():.2g}, "
                     "as from rounding; displacements='affine' keeps eq 3)")
        return rigid_displacements(pts), note
    return D, EXACT_NOTE


#: :func:`choose_displacements`'s note for exactly rigid data with ``"auto"``.
EXACT_NOTE = "eq 3 displacements (the data are exactly rigid)"


def displacements_kind(note):
    """``"rigid"`` or ``"affine"``: which displacements a note of :func:`choose_displacements`
    names (to make the same choice for a copy of the poses in another frame)."""
    return "rigid" if note.startswith("least-squares rigid") else "affine"


def points_from_xytheta(x, y, theta, degrees=False, local_points=((0.0, 0.0), (1.0, 0.0), (0.0, 1.0))):
    """Pose set from positions and orientations: each pose puts ``local_points`` (coupler frame)
    at origin (x_j, y_j) rotated by theta_j counter-clockwise. Returns (N, 3, 2).

    Parameters
    ----------
    x, y : array_like (N,)
        Positions of the coupler frame's origin.
    theta : array_like (N,)
        Orientations, in radians, or in degrees with ``degrees=True``. Radians larger than 2 pi in
        magnitude raise a warning that names ``degrees=True`` (they are almost always degrees).
    degrees : bool
        Whether ``theta`` is in degrees.
    local_points : array_like (3, 2)
        The points p, q, r in the coupler frame (the load acts at q in the synthesis).
    """
    x = array(x, "x").reshape(-1)
    y = array(y, "y").reshape(-1)
    th = array(theta, "theta").reshape(-1)
    if not isinstance(degrees, (bool, np.bool_)) and np.shape(degrees) == (3, 2):
        degrees, local_points = False, degrees       # the first version's positional local_points
    if not isinstance(degrees, (bool, np.bool_)):
        raise ValueError(f"degrees must be True or False, got {degrees!r}")
    if not (x.shape == y.shape == th.shape):
        raise ValueError(f"x, y and theta must have the same length, got {x.size}, {y.size}, {th.size}")
    if degrees:
        th = np.radians(th)
    elif th.size and np.max(np.abs(th)) > 2 * np.pi:
        import warnings
        warnings.warn(f"theta reaches {np.max(np.abs(th)):.4g} rad, more than a full turn: if the angles are in "
                      "degrees, pass degrees=True", UserWarning, stacklevel=2)
    loc = array(local_points, "local_points", tail=(2,))
    if loc.shape != (3, 2):
        raise ValueError(f"local_points must have shape (3, 2), got {loc.shape}")
    c, s = np.cos(th), np.sin(th)
    R = np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2)      # (N, 2, 2)
    ext = float(np.ptp(loc, axis=0).max())
    rel = (loc - loc[0]) / ext if 0 < ext < np.inf else np.zeros((3, 2))    # scale-free: no overflow
    if not abs(rel[1, 0] * rel[2, 1] - rel[1, 1] * rel[2, 0]) > 1e-12:
        raise ValueError(f"local_points must be three non-collinear points, got {loc.tolist()}")
    pts = np.einsum("nij,kj->nki", R, loc) + np.stack([x, y], -1)[:, None, :]
    return validate_points(pts)


def d_entries(D):
    """The six free entries (d11, d12, d13, d21, d22, d23) of displacement matrices (..., 3, 3)."""
    D = np.asarray(D, dtype=float)
    return (D[..., 0, 0], D[..., 0, 1], D[..., 0, 2], D[..., 1, 0], D[..., 1, 1], D[..., 1, 2])


def moved(D, point):
    """A first-pose point moved into every pose: ``D_j hom(point)``, shape (N, 2).

    For a moving pivot this is the configuration the synthesis constraints see at pose j
    (``a1_j = D_j a1``, ``b1_j = D_j b1``). ``D`` (N, 3, 3) and ``point`` (..., 2) broadcast as
    arrays: pass points of shape (M, 1, 2) to move M points into all N poses, giving (M, N, 2).
    """
    D = array(D, "D", tail=(3, 3))
    p = array(point, "point", tail=(2,))
    return np.einsum("...ij,...j->...i", D[..., :2, :2], p) + D[..., :2, 2]
