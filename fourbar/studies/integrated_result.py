"""The result of :func:`fourbar.studies.integrated.integrated_synthesis` and the loaded pose errors
it reports (:func:`loaded_pose_errors`)."""
from dataclasses import dataclass

import numpy as np

from .._jsonable import jsonable
from ..model.reach import PoseError, pose_error, rigid_and_refit_pose_errors
from ..synthesis.result import loaded_phrases, reach_verdict, reached_limits_phrase

__all__ = ["DRIVES", "IntegratedResult", "loaded_pose_errors"]

#: How the input link is driven: through a full turn (crank-rocker, double-crank programs), or over
#: part of a turn from the first pose through the others to the last (rocker program).
DRIVES = ("full turn", "part of a turn")


@dataclass(frozen=True, eq=False)
class IntegratedResult:
    """Outcome of :func:`integrated_synthesis`.

    ``mechanism``: dict a0, a1, b0, b1; ``x`` (8,); ``objective``: eq 26; ``margins``: dict
    constraint name -> margin(s), >= 0 feasible (per-pose arrays for eqs 18/21/25, branch and
    order); ``success``: a feasible start was found *and* the independent check passed
    (and, the poses missed, the limits hold where the mechanism is); ``constraints_hold``: the
    first two alone (what ``success`` was before that addition);
    ``n_starts``, ``n_feasible``; ``grashof_type``, ``transmission_angle_range`` (deg, full
    rotation), ``branch_defect``, ``order_defect``: from :class:`fourbar.kinematics.FourBar`,
    not from the constraints; ``pose_error``: :class:`PoseError`; ``message``; ``start_objectives``:
    eq 26 of every feasible start, in ranking order (:func:`fourbar.synthesis.seeds.rank_key`: by
    objective, exact solutions tied, the more compact first). ``compensated``: the deflection-compensated program
    (``compensate_deflection=True``: ``objective`` is the compensated one, ``pose_error`` the
    unloaded mechanism's, :func:`fourbar.synthesis.compensation.unloaded_mechanism`);
    ``loaded_pose_error`` (with a load case): the coupler deflected by eqs 4-8 at refitted crank
    angles (``elastic_angles="refit"``), whose worst ``worst_loaded_pose_error`` judges ``reached``
    for a compensated design.
    """
    mechanism: dict
    x: np.ndarray
    objective: float
    margins: dict
    success: bool
    n_starts: int
    n_feasible: int
    grashof_type: str
    transmission_angle_range: tuple
    branch_defect: bool
    order_defect: bool
    pose_error: PoseError
    message: str
    start_objectives: np.ndarray
    pose_tolerance: float = None
    reached: bool = False
    worst_pose_error: float = float("inf")
    worst_rotation_error: float = float("nan")
    drive: str = ""
    displacements: str = ""
    compensated: bool = False
    loaded_pose_error: PoseError = None
    constraints_hold: bool = None            # the constraints and the FourBar check (None: as success)

    @property
    def worst_loaded_pose_error(self):
        """Largest distance of a prescribed point from the loaded coupler's (None without a load case)."""
        pe = self.loaded_pose_error
        return None if pe is None else (float("inf") if pe.worst_elastic is None else pe.worst_elastic)

    def summary(self):
        """Worst pose error first (length and degrees), then type, range, feasibility, message."""
        lo, hi = self.transmission_angle_range
        over = "the whole turn" if self.drive == DRIVES[0] else "the motion used"
        mu = (f"transmission {lo:.2f}-{hi:.2f} deg over {over}" if np.isfinite(lo) and np.isfinite(hi)
              else "transmission angle not evaluated (the mechanism does not assemble along the motion)")
        has_load = self.loaded_pose_error is not None
        loaded, rotation = loaded_phrases(has_load, self.compensated, self.loaded_pose_error,
                                          self.worst_loaded_pose_error, self.worst_rotation_error)
        loaded = (" rigid" + loaded) if has_load else ""
        return (f"worst pose error {self.worst_pose_error:.4g}{loaded} (tolerance {self.pose_tolerance:.3g}: "
                f"{_verdict(self)}), {rotation}; "
                f"{self.grashof_type}, input driven {'through a' if self.drive == DRIVES[0] else 'over'} {self.drive}; {mu}; "
                f"{'compensated objective' if self.compensated else 'objective 26'} = {self.objective:.6g}; "
                f"{'feasible' if self.success else 'NOT feasible'}"
                f"{reached_limits_phrase(self.pose_error, getattr(self.loaded_pose_error, 'load_case', None), self.reached)}"
                f"; {self.message}")

    def to_dict(self):
        """JSON-ready: the mechanism as [x, y] lists, the results and the pose errors."""
        pe = self.pose_error
        return jsonable({"mechanism": self.mechanism, "x": self.x, "objective_26": self.objective,
                         "success": self.success, "constraints_hold": self.constraints_hold,
                         "reached": self.reached, "pose_tolerance": self.pose_tolerance,
                         "worst_pose_error": self.worst_pose_error, "worst_rotation_error_deg": self.worst_rotation_error,
                         "pose_error": None if pe is None else pe.max_distance,
                         "rotation_error_deg": None if pe is None else pe.rotation_error,
                         "grashof_type": self.grashof_type, "drive": self.drive,
                         "transmission_angle_range_deg": self.transmission_angle_range,
                         "branch_defect": self.branch_defect, "order_defect": self.order_defect,
                         "margins": self.margins, "n_starts": self.n_starts, "n_feasible": self.n_feasible,
                         "start_objectives": self.start_objectives, "displacements": self.displacements,
                         "compensated": self.compensated, "worst_loaded_pose_error": self.worst_loaded_pose_error,
                         "loaded_pose_error": None if self.loaded_pose_error is None else self.loaded_pose_error.to_dict(),
                         "message": self.message})



def _verdict(result):
    loaded = None if result.compensated else result.worst_loaded_pose_error
    return reach_verdict(result.compensated, result.reached, loaded, result.pose_tolerance)

def loaded_pose_errors(fb, x, points, load_case, compensate):
    """(pose error, loaded pose error or None) of a design: ``fb`` (the FourBar of x) itself, or for
    a compensated design its unloaded mechanism; the loaded one with refitted crank angles."""
    if compensate:
        from ..synthesis.compensation import unloaded_mechanism
        try:
            fb = unloaded_mechanism(x, points, load_case)
        except ValueError:
            return None, None
    if load_case is None:
        return pose_error(fb, points), None
    if compensate:
        refit = pose_error(fb, points, load_case, elastic_angles="refit", coupler_points=fb.coupler_points)
        return refit, refit
    return rigid_and_refit_pose_errors(fb, points, load_case)                  # one rigid fit for both
