"""fourbar: planar four-bar motion generation with elasticity constraints.

Implements, checks and extends Al-Smadi, Russell and Sodhi, "Four-bar motion generation with
elasticity constraints and optimization", Proc. IMechE Part K 223 (2009) 245-253.

The formulas are derived with sympy in :mod:`fourbar.symbolic` and generated into
:mod:`fourbar._generated` (``python -m fourbar.codegen``); the modules here wrap them.
"""
from .elastic import (LoadCase, RoundRod, cantilever_deflection, cantilever_tip_slope, critical_load,
                      euler_critical_load, johnson_critical_load, johnson_slenderness_limit,
                      solid_round_area, solid_round_second_moment)
from .objective import (constant_length_residuals, constraint_jacobian, constraint_margins, objective,
                        objective_gradient)
from .poses import (displacement_matrices, points_from_xytheta, rigid_displacements, rigidity_defect,
                    validate_points)
from .statics import LockupError, StaticLoads, static_loads
from .kinematics import GRASHOF_TYPES, FourBar
from .synthesis import SweepResult, SynthesisResult, sweep, synthesize
from .burmester import center_point_curve, circle_point_for, dyad_for_center, exact_dyads
from .selection import SelectionResult, select
from .integrated import IntegratedResult, integrated_synthesis, pose_error
from . import examples, fea, report  # noqa: E402  (modules used as fourbar.fea.deflect, ...)

__version__ = "0.1.0"

__all__ = [
    "LoadCase", "RoundRod", "cantilever_deflection", "cantilever_tip_slope", "critical_load",
    "euler_critical_load", "johnson_critical_load", "johnson_slenderness_limit", "solid_round_area",
    "solid_round_second_moment", "constant_length_residuals", "constraint_jacobian",
    "constraint_margins", "objective", "objective_gradient", "displacement_matrices",
    "points_from_xytheta", "rigid_displacements", "rigidity_defect", "validate_points",
    "LockupError", "StaticLoads", "static_loads", "GRASHOF_TYPES", "FourBar", "SweepResult",
    "SynthesisResult", "sweep", "synthesize", "center_point_curve", "circle_point_for",
    "dyad_for_center", "exact_dyads", "SelectionResult", "select", "IntegratedResult",
    "integrated_synthesis", "pose_error",
]
