"""What a mechanism actually reaches: the closest poses on its own assembly branch.

The synthesis (eqs 1, 2, 26) only asks that the moving pivots keep their distances; whether the
*mechanism* then passes through the prescribed poses, and how far it misses them, is answered
here, once, for every study and report:

- :func:`pose_error`: distance (in the poses' unit) and rotation (deg) between each prescribed
  pose and the closest pose the mechanism reaches, with rigid and (eqs 4-8) elastic links; the
  elastic one at the rigid fit's crank angles or at angles refitted to the deflected coupler
  (``elastic_angles="refit"``: with revolute joints the crank's bending mostly turns the crank,
  which a refitted angle takes up; what remains is what no crank angle can undo).
- :func:`reached_configurations`: those configurations (a1, b1, p, q, r per pose, branch and
  order defects), where the studies evaluate loads and limits.

Both call the one crank-angle search, :func:`fourbar.model.crank_angles.fit_crank_angles`, with
the same targets (the prescribed p, q, r) on the same branch (the mechanism's own: a built
mechanism cannot change branch without being taken apart), so they give identical crank angles.

Units: any consistent set.
"""
from dataclasses import dataclass

import numpy as np

from .crank_angles import GRID, fit_crank_angles, order_defect, pose_branches
from .fea import deflect
from .elastic import LoadCase
from .kinematics import FourBar
from .._jsonable import jsonable
from .._validate import array
from .mechanism import as_fourbar, design_vector
from .records import (array_from, load_case_from_record, load_case_record, mechanism_from_record, mechanism_record,
                      units_record)
from .poses import displacement_matrices, moved, validate_points

__all__ = ["ELASTIC_ANGLES", "PoseError", "pose_error", "Reached", "reached_configurations"]

_cross = lambda u, v: u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]  # noqa: E731
_norm = lambda u: np.hypot(u[..., 0], u[..., 1])  # noqa: E731


@dataclass(frozen=True, eq=False)
class PoseError:
    """How closely a mechanism reaches prescribed poses (:func:`pose_error`); N poses.

    ``theta`` (N,): crank angles (rad, CCW of ``a1 - a0`` from +x) of the closest poses reached on
    ``branch`` (the first pose's branch); ``points`` (N, 3, 2): the coupler points p, q, r there;
    ``distance`` (N, 3): their distances from the prescribed points; ``max_distance`` (N,);
    ``rotation_error`` (N,): signed rotation (deg) of the least-squares rigid fit taking the
    prescribed points to those reached. ``elastic_*``: the same with the coupler points moved
    by :func:`fourbar.fea.deflect` at each reached configuration; None without a load case, and
    ``elastic_note`` says why when the model could not be evaluated. ``elastic_angles`` says at
    which crank angles (``elastic_theta``, rad): "rigid" (the rigid fit's ``theta``) or "refit"
    (those minimizing the distances of the deflected points, :func:`pose_error`).
    ``coupler_points`` (3, 2): where the mechanism's coupler carries p, q, r in its given
    configuration, when given (None: the prescribed first pose's).
    ``reachable`` (N,): False where the crank cannot assemble near a pose on ``branch``; such a
    pose's distances are ``inf`` (and its rotation error NaN), and ``note`` names it.
    ``mechanism`` (8,), ``prescribed`` (N, 3, 2), ``load_case``, ``grid``: the inputs
    (:meth:`to_dict` records them, :meth:`from_dict` reads them back).
    """
    theta: np.ndarray
    branch: int
    points: np.ndarray
    distance: np.ndarray
    max_distance: np.ndarray
    rotation_error: np.ndarray
    elastic_points: np.ndarray = None
    elastic_distance: np.ndarray = None
    elastic_max_distance: np.ndarray = None
    elastic_rotation_error: np.ndarray = None
    elastic_note: str = ""
    reachable: np.ndarray = None
    note: str = ""
    mechanism: np.ndarray = None
    prescribed: np.ndarray = None
    load_case: object = None
    grid: int = GRID
    elastic_angles: str = "rigid"
    elastic_theta: np.ndarray = None
    coupler_points: np.ndarray = None

    @property
    def worst(self):
        """Largest point distance over all poses (rigid links)."""
        return float(np.max(self.max_distance))

    @property
    def worst_elastic(self):
        """Largest point distance over all poses with elastic links (None without)."""
        return None if self.elastic_max_distance is None else float(np.max(self.elastic_max_distance))

    def to_dict(self, units=None):
        """JSON-ready: the inputs (mechanism, prescribed poses, load case), the per-pose errors
        (distances in the poses' length unit, rotations in degrees; ``None`` for inf / NaN) and
        ``units`` (labels: a length unit such as "in", or a dict)."""
        d = {"units": units_record(units), "mechanism": mechanism_record(self.mechanism),
             "prescribed": self.prescribed, "load_case": load_case_record(self.load_case), "grid": self.grid,
             "worst": self.worst, "worst_elastic": self.worst_elastic,
             **{f: getattr(self, f) for f in _POSE_ERROR_ARRAYS}, "branch": self.branch, "note": self.note,
             "elastic_note": self.elastic_note, "elastic_angles": self.elastic_angles, "rotation_unit": "deg"}
        return jsonable(d)

    @classmethod
    def from_dict(cls, d):
        """The :class:`PoseError` of :meth:`to_dict` (``None`` read back as inf for distances,
        NaN otherwise)."""
        arrays = {f: array_from(d.get(f), np.inf if "distance" in f else np.nan) for f in _POSE_ERROR_ARRAYS}
        arrays["reachable"] = array_from(d.get("reachable"), dtype=bool)
        return cls(**arrays, branch=int(d["branch"]), note=d.get("note", ""), elastic_note=d.get("elastic_note", ""),
                   mechanism=mechanism_from_record(d.get("mechanism")), prescribed=array_from(d.get("prescribed")),
                   load_case=load_case_from_record(d.get("load_case")), grid=int(d.get("grid", GRID)),
                   elastic_angles=d.get("elastic_angles", "rigid"))


_POSE_ERROR_ARRAYS = ("theta", "points", "distance", "max_distance", "rotation_error", "elastic_points",
                      "elastic_distance", "elastic_max_distance", "elastic_rotation_error", "reachable",
                      "elastic_theta", "coupler_points")
#: Crank angles of the elastic pose error: the rigid fit's, or refitted to the deflected coupler.
ELASTIC_ANGLES = ("rigid", "refit")
#: The refit: central-difference step (rad), Gauss-Newton iterations, convergence (rad).
REFIT_STEP, REFIT_ITERATIONS, REFIT_TOL = 1e-6, 12, 1e-8


def _fit_rotation(prescribed, reached):
    """Signed rotation (deg) of the least-squares rigid fit prescribed -> reached, (..., 3, 2)."""
    a = prescribed - prescribed.mean(-2, keepdims=True)
    b = reached - reached.mean(-2, keepdims=True)
    return np.degrees(np.arctan2(_cross(a, b).sum(-1), (a * b).sum((-1, -2))))


def _own_branch(fb, branch):
    if branch is not None and branch not in (1, -1):
        raise ValueError(f"branch must be +1, -1 or None (the first pose's), got {branch!r}")
    return int(branch if branch is not None else (fb.branch or 1))


def _reach(fb, pts, branch, grid, ref=None):
    """The one search, as pose_error and reached_configurations use it: p, q, r of pose 1 (or
    ``ref``) carried by the coupler, fitted to the prescribed p, q, r on ``branch``."""
    return fit_crank_angles(fb, pts[0] if ref is None else ref, pts, branch, grid=grid)


def _deflected(fb, br, theta, load_case, fallback):
    """Coupler points deflected by :func:`deflect` at crank angles ``theta`` (M,), and where the
    loop closes (elsewhere the configuration at ``fallback`` angles is used and marked False)."""
    asm = fb.assemble(theta, branch=br, check=False)
    ok = np.asarray(asm.assembled, bool)
    if not ok.all():
        alt = fb.assemble(np.where(ok, theta, fallback), branch=br, check=False)
        asm = alt
    d = deflect(fb.a0, asm.a1, fb.b0, asm.b1, asm.points[:, 1], load_case.force, load_case.crank,
                load_case.follower, coupler_points=asm.points)
    return d.coupler_points, ok


def _refit(fb, br, theta, pts, load_case):
    """Per pose, the crank angle minimizing the squared distances of the deflected coupler points
    from the prescribed ones: Gauss-Newton in theta from the rigid fit's angle, the derivative by
    central differences (step :data:`REFIT_STEP`), a step halved while it does not decrease the
    distance, until every step is below :data:`REFIT_TOL` (the distance is stationary there, so
    the error of the angle enters it squared); a pose whose neighbouring angles cannot assemble
    keeps its angle. The full step is tried with its two neighbouring angles, which the next
    iteration's differences need if it is taken."""
    th, n, h = np.array(theta, float), len(theta), REFIT_STEP
    target = pts.reshape(n, -1)
    around = lambda t: _deflected(fb, br, np.concatenate([t, t + h, t - h]), load_case, np.tile(theta, 3))  # noqa: E731
    cost = lambda p: np.sum((p.reshape(len(p), -1)[:n] - target) ** 2, -1)                                 # noqa: E731
    here = around(th)
    for _ in range(REFIT_ITERATIONS):
        p, ok = here
        r0, rp, rm = np.split(p.reshape(3 * n, -1), 3)
        J = (rp - rm) / (2 * h)
        with np.errstate(all="ignore"):
            step = -np.sum(J * (r0 - target), -1) / np.sum(J * J, -1)
        step = np.where(np.all(np.split(ok, 3), axis=0) & np.isfinite(step), step, 0.0)
        if np.max(np.abs(step)) < REFIT_TOL:
            break
        c0 = np.sum((r0 - target) ** 2, -1)
        trial = around(th + step)
        worse = ~(cost(trial[0]) <= c0)
        if not worse.any():                  # the full step everywhere: its neighbours are at hand
            th, here = th + step, trial
            continue
        for _ in range(3):                   # else the step halved where it did not decrease (4 trials in all)
            step = np.where(worse, 0.5 * step, step)
            worse = ~(cost(_deflected(fb, br, th + step, load_case, theta)[0]) <= c0)
            if not worse.any():
                break
        th = th + np.where(worse, 0.0, step)
        if worse.all():                      # at the minimum to rounding
            break
        here = around(th)
    return th


def pose_error(fourbar_or_pivots, points, load_case=None, branch=None, grid=GRID, elastic_angles="rigid",
               coupler_points=None):
    """Distance between prescribed poses and the closest poses a mechanism actually reaches.

    The mechanism carries the prescribed pose-1 points p, q, r rigidly on its coupler. For each
    pose j the crank angle is the least-squares fit of those three points to the prescribed ones
    on one branch (default: the first pose's), found by the one crank-angle search
    (:func:`fourbar.model.crank_angles.fit_crank_angles`: the crank's range in closed form, a
    grid inside it, shrinking grids to convergence), as :func:`reached_configurations` does.

    Parameters
    ----------
    fourbar_or_pivots : FourBar, dict with a0, a1, b0, b1, or array_like (8,)
        The mechanism (pivots in the first pose); a FourBar's own coupler points are ignored.
    points : array_like, shape (N, 3, 2)
        Prescribed coupler points.
    load_case : fourbar.LoadCase, optional
        When given, also the elastic pose error: the coupler points moved by
        :func:`fourbar.fea.deflect` (eqs 4-8) under ``load_case.force`` at q.
    elastic_angles : {"rigid", "refit"}
        The crank angles of the elastic pose error: "rigid" (default) the rigid fit's; "refit"
        per pose the angle whose deflected coupler points come closest to the prescribed ones
        (a few Gauss-Newton steps from the rigid fit's angle; a deflection-compensated design,
        :func:`fourbar.synthesize` with ``compensate_deflection=True``, reaches its poses loaded
        at angles slightly different from the rigid fit's). "refit" needs a ``load_case``.
    coupler_points : array_like (3, 2), optional
        Where the coupler carries p, q, r in the given configuration of the mechanism (default
        the prescribed first pose's, ``points[0]``); e.g. the unloaded configuration of a
        compensated design.
    branch : {+1, -1}, optional
        Assembly branch to search on; default the first pose's (:attr:`FourBar.branch`).
    grid : int
        Angles per full turn of the global grid (each arc of a rocking crank gets at least
        :data:`fourbar.model.crank_angles.MIN_PER_ARC`).

    Returns
    -------
    PoseError
    """
    pts = validate_points(points, "points")
    if load_case is not None and not isinstance(load_case, LoadCase):
        raise ValueError(f"load_case must be a fourbar.LoadCase or None, got {type(load_case).__name__}")
    if not isinstance(elastic_angles, str) or elastic_angles not in ELASTIC_ANGLES:
        raise ValueError(f"elastic_angles must be one of {list(ELASTIC_ANGLES)}, got {elastic_angles!r}")
    if elastic_angles != "rigid" and load_case is None:
        raise ValueError(f"elastic_angles={elastic_angles!r} fits the crank angles to the coupler deflected by a load "
                         "and needs a load_case (a fourbar.LoadCase); without one use elastic_angles='rigid'")
    ref = pts[0]
    if coupler_points is not None:
        ref = array(coupler_points, "coupler_points", tail=(2,))
        if ref.shape != (3, 2):
            raise ValueError(f"coupler_points must be p, q, r, shape (3, 2), got {ref.shape}")
    fb = as_fourbar(fourbar_or_pivots, ref[None], name="fourbar_or_pivots")
    return _measured(fb, pts, ref, _own_branch(fb, branch), grid, load_case, (elastic_angles,),
                     None if coupler_points is None else ref)[0]


def _measured(fb, pts, ref, br, grid, load_case, kinds, coupler_points):
    """`pose_error` of the validated arguments, one `PoseError` for each of ``kinds`` (elastic
    angles): one rigid fit serves them all."""
    fit = _reach(fb, pts, br, grid, ref)
    theta = fit.theta
    asm = fb.assemble(theta, branch=br, check=False)
    ok = np.asarray(asm.assembled, bool) & fit.assembled
    reached = asm.points
    with np.errstate(invalid="ignore"):
        dist = np.where(ok[:, None], _norm(reached - pts), np.inf)     # inf: documented "unreachable"
        rot = np.where(ok, _fit_rotation(pts, reached), np.nan)
    base = dict(theta=theta, branch=br, points=reached, distance=dist, max_distance=dist.max(-1),
                rotation_error=rot, reachable=ok, mechanism=design_vector(fb), prescribed=pts, load_case=load_case,
                grid=grid, coupler_points=coupler_points)
    if not ok.all():
        base["note"] = (f"pose(s) {(np.flatnonzero(~ok) + 1).tolist()} cannot be reached on branch {br}: "
                        "the crank does not turn far enough; their distances are inf")
    found = []
    for kind in kinds:
        out = dict(base, elastic_angles=kind)
        if load_case is not None:
            if not ok.all():
                out["elastic_note"] = "a pose could not be reached on this branch"
            else:
                try:
                    with np.errstate(all="ignore"):
                        th_e = theta if kind == "rigid" else _refit(fb, br, theta, pts, load_case)
                        deflected = _deflected(fb, br, th_e, load_case, theta)[0]
                    edist = _norm(deflected - pts)
                    out.update(elastic_points=deflected, elastic_distance=edist, elastic_max_distance=edist.max(-1),
                               elastic_rotation_error=_fit_rotation(pts, deflected), elastic_theta=th_e)
                except ValueError as exc:
                    out["elastic_note"] = f"deflection model failed: {exc}"
        found.append(PoseError(**out))
    return found


def rigid_and_refit_pose_errors(fb, points, load_case, coupler_points=None):
    """``(pose_error(fb, points, load_case), pose_error(fb, points, load_case, elastic_angles="refit",
    coupler_points=coupler_points))`` of a FourBar ``fb`` (its first pose's own branch) from one
    rigid fit; ``coupler_points`` as in `pose_error` (the rigid one's are then those too)."""
    pts = validate_points(points, "points")
    ref = pts[0] if coupler_points is None else np.asarray(coupler_points, float)
    fb = as_fourbar(fb, ref[None], name="fb")
    return tuple(_measured(fb, pts, ref, _own_branch(fb, None), GRID, load_case, ("rigid", "refit"),
                           None if coupler_points is None else ref))


@dataclass(frozen=True, eq=False)
class Reached:
    """The configurations a mechanism reaches closest to each prescribed pose (N poses).

    ``mechanism``: the FourBar (with pose-1 p, q, r as coupler points); ``points`` (N, 3, 2):
    prescribed; ``theta`` (N,): crank angles (rad), the same as :func:`pose_error`'s;
    ``branch`` (N,): the mechanism's own branch; ``a1``, ``b1`` (N, 2) and ``coupler_points``
    (N, 3, 2) there (NaN where the loop cannot close, ``assembled`` False); ``rigid_error`` (N,):
    largest distance of the reached p, q, r from the prescribed ones; ``residual`` (N,): RMS of
    the same; ``defects``: ('branch defect', 'order defect') as found; ``pose_branch`` (N,):
    the branch each prescribed pose implies (a branch defect where they differ,
    :func:`fourbar.model.crank_angles.pose_branches`).
    ``synthesis_a1``, ``synthesis_b1``: ``D_j a1``, ``D_j b1``, the configurations the synthesis
    constraints see.
    """
    mechanism: FourBar
    points: np.ndarray
    theta: np.ndarray
    branch: np.ndarray
    a1: np.ndarray
    b1: np.ndarray
    coupler_points: np.ndarray
    assembled: np.ndarray
    rigid_error: np.ndarray
    residual: np.ndarray
    defects: tuple
    synthesis_a1: np.ndarray
    synthesis_b1: np.ndarray
    pose_branch: np.ndarray = None


def reached_configurations(mechanism, points, grid=GRID):
    """The configurations ``mechanism`` reaches for each prescribed pose (a :class:`Reached`).

    The same search, targets and branch as :func:`pose_error` (identical ``theta``). Depends on
    the geometry only, not on the load case, so an interactive study computes it once and passes
    it to :func:`fourbar.tolerance.elastic_tolerance` as ``reached=``.
    """
    pts = validate_points(points, "points")
    fb = as_fourbar(mechanism, pts)
    D = displacement_matrices(pts)
    br = _own_branch(fb, None)
    fit = _reach(fb, pts, br, grid)
    pose_branch, branch_defect = pose_branches(fb, D)
    defects = tuple(n for n, on in (("branch defect", branch_defect),
                                    ("order defect", order_defect(fb, fit.theta))) if on)
    asm = fb.assemble(fit.theta, branch=br, check=False)
    cp = np.asarray(asm.points, float)
    ok = np.asarray(asm.assembled, bool) & fit.assembled
    with np.errstate(invalid="ignore"):
        err = np.linalg.norm(cp - pts, axis=-1).max(axis=-1)
    return Reached(mechanism=fb, points=pts, theta=fit.theta, branch=np.full(len(pts), br), a1=asm.a1, b1=asm.b1,
                   coupler_points=cp, assembled=ok, rigid_error=np.where(ok, err, np.inf),
                   residual=np.sqrt(fit.cost / 3.0), defects=defects, synthesis_a1=moved(D, fb.a1),
                   synthesis_b1=moved(D, fb.b1), pose_branch=pose_branch)
