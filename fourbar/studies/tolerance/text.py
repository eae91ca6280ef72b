"""Text of the tolerance studies: unit labels, pose lists, limit messages.

A message about a limit reads the one limit check (:mod:`fourbar.model.limits`): value, limit
and **utilisation = value / limit** (1 = the limit), e.g. ``crank torque too high at poses 6-7:
|T| 5634 in-lbf / tau_max 2200 in-lbf = utilisation 2.56 (pose 7)``.
"""
import numpy as np

from ..._text import format_poses  # noqa: F401  (re-exported: fourbar.tolerance.format_poses)

from ...model.limits import LIMIT_SYMBOLS, utilisation_number

__all__ = ["UNITS_IN_LBF", "unit_labels", "format_poses", "exceeded_message", "utilisation_text"]

#: Unit labels of the paper's example (in, lbf, psi, in-lbf), for the messages.
UNITS_IN_LBF = {"length": "in", "force": "lbf", "torque": "in-lbf", "stress": "psi"}
_NO_UNITS = {"length": "", "force": "", "torque": "", "stress": ""}


def unit_labels(units):
    """Unit suffixes for messages: dict length/force/torque/stress -> " in" etc. ("" when not given)."""
    u = dict(_NO_UNITS)
    u.update(units or {})
    return {k: (" " + v if v else "") for k, v in u.items()}


def exceeded_message(what, limit, unit="", fmt=".4g", note=""):
    """The sentence for a :class:`fourbar.model.limits.Limit` exceeded at some pose, or None:
    ``"{what} at poses 6-7: |T| 5634 in-lbf / tau_max 2200 in-lbf = utilisation 2.56 (pose 7)"``
    (the worst pose's numbers; ``note`` is appended in the parentheses, e.g. the buckling formula)."""
    bad = limit.exceeded_poses
    if not bad:
        return None
    sym, lim, _ = LIMIT_SYMBOLS[limit.name]
    w = limit.worst_pose - 1
    return (f"{what} at {format_poses(np.array(bad) - 1)}: {sym} {limit.value[w]:{fmt}}{unit} / {lim} "
            f"{limit.limit[w]:{fmt}}{unit} = utilisation {utilisation_number(limit.utilisation[w])} (pose {w + 1}{note})")


def utilisation_text(u):
    """``"utilisation 1.00"`` or ``"utilisation up to 1.3"`` style text of an array of utilisations."""
    u = np.asarray(u, float)
    f = u[np.isfinite(u)]
    if not f.size:
        return "utilisation not evaluated"
    return f"utilisation {f.max():.3g}" if f.size == 1 else f"utilisation up to {f.max():.3g}"
