"""Elastic tolerance: how close to its limits is a mechanism, and how far does elasticity move
the coupler? (:func:`elastic_tolerance`)

At the configuration the mechanism reaches for each prescribed pose
(:func:`fourbar.model.reach.reached_configurations`, the one crank-angle search) the limits are
read from the one limit check, :func:`fourbar.model.limits.check_limits`: crank torque against
``tau_max`` (eq 18), crank-tip deflection against ``delta_max`` (eqs 22, 25), follower load
against its critical load (Euler, eq 19; Johnson's formula when the load case has a yield
strength), each as a **utilisation = value / limit** (1 = the limit). The coupler pose error
caused by the elastic links comes from :func:`fourbar.fea.deflect_poses` (deflected minus rigid
coupler points, eqs 4-8). Problems are sentences in ``messages``, never exceptions.
"""
from dataclasses import dataclass

import numpy as np

from ..._jsonable import jsonable
from ...model import fea
from ...model.elastic import LoadCase, critical_load, euler_critical_load
from ...model.limits import LIMIT_NAMES, LimitCheck, check_limits
from ...model.reach import Reached, reached_configurations
from ...model.records import load_case_record, mechanism_record, units_record
from .text import exceeded_message, format_poses, unit_labels

__all__ = ["ElasticTolerance", "elastic_tolerance"]


@dataclass(frozen=True, eq=False)
class ElasticTolerance:
    """Result of :func:`elastic_tolerance`; per-pose arrays have shape (N,), NaN at poses where the
    quantity does not exist (lock-up, unreachable pose).

    Attributes
    ----------
    utilisation : dict name -> (N,)
        ``value / limit`` for "torque", "deflection", "buckling" (1 = the limit, 0.8 = 80 % used,
        exceeded above 1 + UTILISATION_TOL, :func:`fourbar.model.limits.exceeds`), from :func:`fourbar.model.limits.check_limits` (``limits``, the full
        :class:`~fourbar.model.limits.LimitCheck`).
    margins : dict name -> (N,)
        Kept for compatibility: exactly ``1 - utilisation`` (the fraction of the limit left).
        Not the synthesis's smooth margins (``1 - u^2``, see :mod:`fourbar.model.limits`).
    torque : signed crank torque T (eq 17), drive on crank, CCW +; ``tau_max`` its limit.
    crank_deflection : |delta| of the crank tip (eq 22 with R_at of eq 24, a cantilever of the
        configuration's crank length, as in eq 25); ``delta_max`` its limit.
        ``fea_crank_deflection``: the same from the deflection model of ``joint_model`` (equal
        for the revolute model, which is statically determinate).
    follower_load : R_b (eq 20), + compression; ``critical_load``: P_cr of the follower link
        (``critical_load_formula`` "Euler eq 19" or "Johnson"); ``critical_loads`` (N,): P_cr with
        the follower length of each configuration (all equal for "reached"; for "synthesis" the
        affine ``D_j`` changes ``|b1_j - b0|``, and eq 21 uses it). A follower in tension cannot
        buckle: utilisation 0.
    rigid_points, elastic_points : (N, 3, 2) coupler points p, q, r with rigid / elastic links.
    pose_error : (N, 3, 2) elastic minus rigid coupler points; ``pose_error_max`` (N,) the
        largest point shift per pose. ``rigid_error`` (N,): distance of the rigid mechanism's
        p, q, r from the prescribed ones (the synthesis error, independent of the load).
    messages : tuple of str, every limit exceeded and every problem met.
    ok : no limit exceeded and no problem at any pose.
    """
    reached: Reached
    load_case: LoadCase
    joint_model: str
    configuration: str
    torque: np.ndarray
    tau_max: float
    crank_deflection: np.ndarray
    fea_crank_deflection: np.ndarray
    delta_max: float
    follower_load: np.ndarray
    critical_load: float
    critical_loads: np.ndarray
    critical_load_formula: str
    utilisation: dict
    margins: dict
    limits: LimitCheck
    rigid_points: np.ndarray
    elastic_points: np.ndarray
    pose_error: np.ndarray
    pose_error_max: np.ndarray
    rigid_error: np.ndarray
    locked: np.ndarray
    messages: tuple
    ok: bool

    @property
    def max_utilisation(self):
        """dict name -> largest utilisation over the evaluated poses (NaN if none)."""
        return {lim.name: lim.max_utilisation for lim in self.limits.limits}

    @property
    def min_margins(self):
        """dict name -> smallest margin (``1 - max_utilisation``) over the poses (NaN if none)."""
        return {k: 1.0 - v for k, v in self.max_utilisation.items()}

    @property
    def worst_pose_error(self):
        """Largest elastic coupler-point shift over the poses (NaN if none could be computed)."""
        f = self.pose_error_max[np.isfinite(self.pose_error_max)]
        return float(f.max()) if f.size else float("nan")

    def to_dict(self, units=None):
        """JSON-ready: the inputs (mechanism ``{"a0": [x, y], ...}``, prescribed points, load case,
        joint model, configuration), the crank angles reached, the loads and limits per pose (the
        limit check, :meth:`LimitCheck.to_dict`), the coupler points with rigid and elastic links
        and their shift (length unit; ``None`` where a value does not exist) and the messages;
        ``units``: labels (a length unit such as "in", or a dict)."""
        r = self.reached
        d = {f: getattr(self, f) for f in ("joint_model", "configuration", "torque", "tau_max", "crank_deflection",
                                             "fea_crank_deflection", "delta_max", "follower_load", "critical_load",
                                             "critical_loads", "critical_load_formula", "utilisation",
                                             "max_utilisation", "rigid_points", "elastic_points", "pose_error",
                                             "pose_error_max", "worst_pose_error", "rigid_error", "locked",
                                             "messages", "ok")}
        return jsonable({"units": units_record(units), "mechanism": mechanism_record(r.mechanism),
                         "points": r.points, "load_case": load_case_record(self.load_case),
                         "theta": r.theta, "branch": r.branch, "assembled": r.assembled, "defects": r.defects,
                         **d, "limits": self.limits.to_dict(units)})


def _defect_messages(r):
    msgs = []
    if (~r.assembled).any():
        msgs.append(f"the mechanism cannot be assembled near {format_poses(np.flatnonzero(~r.assembled))}: "
                    "no loads or deflections there")
    for d in r.defects:
        if d == "branch defect":
            other = np.flatnonzero(r.pose_branch != r.branch)
            msgs.append(f"circuit (branch) defect: {format_poses(other)} prescribed on the other assembly "
                        "circuit; the mechanism cannot move there without being taken apart, so it is reached "
                        "as closely as the mechanism's own circuit allows")
        else:
            msgs.append("order defect: the crank angles that reach the poses best do not follow the "
                        "prescribed order of the poses")
    return msgs


def _elastic_shift(r, lc, joint_model, usable):
    """Deflected coupler points and the model's crank-tip deflection at the reached
    configurations (one call; a singular pose is retried alone and reported)."""
    rigid, n = r.coupler_points, len(r.points)
    elastic, fea_delta, failed = np.full_like(rigid, np.nan), np.full(n, np.nan), []
    fb = r.mechanism

    def run(ids):
        res = fea.deflect_poses(fb.a0, r.a1[ids], fb.b0, r.b1[ids], rigid[ids, 1], lc.force, lc.crank,
                                lc.follower, coupler_points=rigid[ids], joint_model=joint_model)
        for j, d in zip(ids, res):
            elastic[j] = d.coupler_points
            fea_delta[j] = d.crank_tip_deflection_magnitude
    idx = np.flatnonzero(usable)
    if idx.size:
        try:
            run(idx)
        except ValueError:
            for j in idx:
                try:
                    run(np.array([j]))
                except ValueError:
                    failed.append(j)
    return elastic, fea_delta, failed


def elastic_tolerance(mechanism, points, load_case, joint_model="revolute", configuration="reached",
                      reached=None, units=None):
    """Limits (utilisation = value / limit) and elastic pose error of a mechanism under a load case.

    Parameters
    ----------
    mechanism : FourBar, dict with a0, a1, b0, b1, (4, 2) pivots or 8-vector X
        Pivots in the first pose (e.g. ``reproduce(include_synthesis=False)["mechanisms"]["paper"]``).
    points : array_like, shape (N, 3, 2)
        Prescribed coupler points p, q, r; the force acts at q.
    load_case : fourbar.LoadCase
        Force, limits, crank and follower sections (``LoadCase.replace`` for slider values).
    joint_model : {"revolute", "paper"}
        Joint model of :func:`fourbar.fea.deflect_poses` for the pose error.
    configuration : {"reached", "synthesis"}
        Where the limits are checked: "reached" (default), the mechanism assembled at the crank
        angle that reaches each pose best (the physical mechanism); "synthesis", at
        ``D_j a1, D_j b1`` with the load at the prescribed ``q_j`` (what the constraints of
        :func:`fourbar.synthesis.synthesize` see). The pose error always uses "reached".
    reached : Reached, optional
        Precomputed :func:`reached_configurations` of this mechanism and these points (saves the
        crank-angle search when only the load case changes).
    units : dict, optional
        Unit labels for the messages, keys length, force, torque (e.g. :data:`UNITS_IN_LBF`).

    Returns
    -------
    ElasticTolerance
        Problems are in ``messages`` (never raised): limits exceeded (poses, and value / limit =
        utilisation at the worst pose), lock-ups, unreachable poses, branch/order defects.
    """
    if not isinstance(load_case, LoadCase):
        raise ValueError(f"load_case must be a fourbar.LoadCase, got {type(load_case).__name__}")
    if configuration not in ("reached", "synthesis"):
        raise ValueError(f"configuration must be 'reached' or 'synthesis', got {configuration!r}")
    if joint_model not in fea.JOINT_MODELS:
        raise ValueError(f"joint_model must be one of {fea.JOINT_MODELS}, got {joint_model!r}")
    r = reached if reached is not None else reached_configurations(mechanism, points)
    u = unit_labels(units)
    fb, pts, lc = r.mechanism, r.points, load_case
    n = len(pts)
    msgs = _defect_messages(r)
    if configuration == "reached":
        a1, b1, q, usable = r.a1, r.b1, r.coupler_points[:, 1], r.assembled
    else:
        a1, b1, q, usable = r.synthesis_a1, r.synthesis_b1, pts[:, 1], np.ones(n, bool)
    chk = check_limits(fb.a0, a1, fb.b0, b1, q, lc, evaluate=usable)
    locked = chk.locked
    if locked.any():
        msgs.append(f"lock-up at {format_poses(np.flatnonzero(locked))}: a1, b1 and b0 are collinear, "
                    "the statics are singular (the loads are unbounded there)")
    fol = lc.follower
    pcr = float(critical_load(fol.E, fol.second_moment, fol.area, fb.link_lengths["follower"], lc.yield_strength))
    formula = "Euler eq 19"
    if lc.yield_strength is not None and pcr != float(euler_critical_load(fol.E, fol.second_moment,
                                                                          fb.link_lengths["follower"])):
        formula = "Johnson"
    for what, lim, unit, fmt, note in (
            ("crank torque too high", chk.torque, u["torque"], ".0f", ""),
            ("crank deflects too much", chk.deflection, u["length"], ".4g", ""),
            ("follower buckles", chk.buckling, u["force"], ".0f", f"; {formula}")):
        m = exceeded_message(what, lim, unit, fmt, note)
        if m:
            msgs.append(m)
    util = {lim.name: lim.utilisation for lim in chk.limits}

    # elastic pose error at the reached configurations (deflection model, eqs 4-8)
    ok_fea = r.assembled & (~locked if configuration == "reached" else True)
    elastic, fea_delta, failed = _elastic_shift(r, lc, joint_model, ok_fea)
    if failed:
        msgs.append(f"deflection model singular at {format_poses(failed)} (lock-up of the revolute model): "
                    "no pose error there")
    rigid = r.coupler_points
    err = elastic - rigid
    with np.errstate(invalid="ignore"):
        err_max = np.linalg.norm(err, axis=-1).max(axis=-1)
    return ElasticTolerance(
        reached=r, load_case=lc, joint_model=joint_model, configuration=configuration, torque=chk.torque_signed,
        tau_max=lc.tau_max, crank_deflection=chk.deflection.value, fea_crank_deflection=fea_delta,
        delta_max=lc.delta_max, follower_load=chk.follower_force, critical_load=pcr,
        critical_loads=chk.buckling.limit, critical_load_formula=formula, utilisation=util,
        margins={k: 1.0 - util[k] for k in LIMIT_NAMES}, limits=chk, rigid_points=rigid, elastic_points=elastic,
        pose_error=err, pose_error_max=err_max, rigid_error=r.rigid_error, locked=locked, messages=tuple(msgs),
        ok=not msgs)
