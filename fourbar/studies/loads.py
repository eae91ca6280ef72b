"""A design's loads in one call: per pose, the crank angle reached, the loads and every limit.

:func:`design_loads` assembles the mechanism where it reaches each prescribed pose best
(:func:`fourbar.model.reach.pose_error`, on the mechanism's own branch), and evaluates there the
crank torque (eq 17), the follower force (eq 20, + compression), the crank-tip deflection (eqs
22, 24), the follower's buckling load (eq 19, or Johnson's) and the utilisation of each limit
(value / limit, 1 = the limit; :func:`fourbar.model.limits.check_limits`). Units: any consistent
set; ``units`` only labels the output.
"""
from dataclasses import dataclass, field

import numpy as np

from .._jsonable import jsonable
from ..model.elastic import LoadCase
from ..model.limits import LIMIT_NAMES, LIMIT_SYMBOLS, exceeds, limits_where_reached
from ..model.mechanism import as_fourbar
from ..model.poses import validate_points
from ..model.reach import pose_error
from ..model.records import unit_set

__all__ = ["DesignLoads", "design_loads", "unit_set"]


@dataclass(frozen=True, eq=False)
class DesignLoads:
    """Per pose (N,): ``theta_deg`` crank angle reached (CCW of a0->a1 from +x), ``assembled``
    (the mechanism assembles there, at the crank angle closest to the pose; how close it comes is
    ``pose_error``, which the design's ``reached`` judges);
    ``pose_error`` (largest point distance, length unit) and ``rotation_error_deg``;
    ``torque`` (signed, CCW +), ``follower_force`` (+ compression), ``crank_deflection``,
    ``buckling_load`` (P_cr at the follower's length); ``utilisation``: dict limit name ->
    (N,) value / limit; ``limits``: dict name -> limit value; ``units``; ``note``."""
    theta_deg: np.ndarray
    assembled: np.ndarray
    pose_error: np.ndarray
    rotation_error_deg: np.ndarray
    torque: np.ndarray
    follower_force: np.ndarray
    crank_deflection: np.ndarray
    buckling_load: np.ndarray
    utilisation: dict
    limits: dict
    units: dict = field(default_factory=dict)
    note: str = ""

    @property
    def ok(self):
        """The loads' verdict: every pose's configuration assembles and every utilisation is within
        its limit (:func:`fourbar.model.limits.exceeds`), whatever the pose error."""
        return bool(self.assembled.all() and not any(np.any(exceeds(np.nan_to_num(u, nan=np.inf)))
                                                   for u in self.utilisation.values()))

    def rows(self):
        """One dict per pose, in the output's units."""
        out = []
        for j in range(len(self.theta_deg)):
            r = {"pose": j + 1, "crank_angle_deg": self.theta_deg[j], "assembled": bool(self.assembled[j]),
                 "pose_error": self.pose_error[j], "rotation_error_deg": self.rotation_error_deg[j],
                 "torque": self.torque[j], "follower_force": self.follower_force[j],
                 "crank_deflection": self.crank_deflection[j], "buckling_load": self.buckling_load[j]}
            r.update({f"utilisation_{n}": self.utilisation[n][j] for n in LIMIT_NAMES})
            out.append(r)
        return out

    def table(self):
        """The per-pose table as text, units in the header."""
        u = self.units
        head = (f"{'pose':>4} {'crank deg':>9} {'error ' + u.get('length', ''):>12} {'rot deg':>8} "
                f"{'T ' + u.get('torque', ''):>12} {'R_b ' + u.get('force', ''):>11} "
                f"{'delta ' + u.get('length', ''):>11} {'P_cr ' + u.get('force', ''):>11} "
                f"{'u_T':>6} {'u_delta':>7} {'u_buck':>6}")
        lines = [head]
        for r in self.rows():
            lines.append(f"{r['pose']:>4} {r['crank_angle_deg']:>9.3f} {r['pose_error']:>12.4g} "
                         f"{r['rotation_error_deg']:>8.3f} {r['torque']:>12.5g} {r['follower_force']:>11.5g} "
                         f"{r['crank_deflection']:>11.4g} {r['buckling_load']:>11.5g} "
                         f"{r['utilisation_torque']:>6.3f} {r['utilisation_deflection']:>7.3f} "
                         f"{r['utilisation_buckling']:>6.3f}")
        return "\n".join(lines)

    def to_dict(self):
        """JSON-ready: the per-pose rows, the limits and the units."""
        return jsonable({"units": self.units, "limits": self.limits, "poses": self.rows(), "ok": self.ok,
                         "note": self.note})


def design_loads(mechanism, points, load_case, units=None):
    """Loads and limits of ``mechanism`` at the poses it reaches (a :class:`DesignLoads`).

    Parameters
    ----------
    mechanism : FourBar, dict a0, a1, b0, b1, (4, 2) or 8-vector
    points : array_like (N, 3, 2)
        Prescribed coupler points; the force acts at q.
    load_case : fourbar.LoadCase
    units : dict or str, optional
        Unit labels (a length unit such as "mm" gives the usual set, :func:`unit_set`).
    """
    if not isinstance(load_case, LoadCase):
        raise ValueError(f"load_case must be a fourbar.LoadCase, got {type(load_case).__name__}")
    pts = validate_points(points, "points")
    fb = as_fourbar(mechanism, pts)
    units = unit_set(units) if isinstance(units, str) or units is None else dict(units)
    if units is None or not units:
        units = unit_set("")
    pe = pose_error(fb, pts)
    ok = np.asarray(pe.reachable, bool)
    chk = limits_where_reached(pe, load_case)
    notes = [n for n in (pe.note, chk.note) if n]
    return DesignLoads(theta_deg=np.degrees(pe.theta), assembled=ok, pose_error=pe.max_distance,
                       rotation_error_deg=pe.rotation_error, torque=chk.torque_signed,
                       follower_force=chk.follower_force, crank_deflection=chk.deflection.value,
                       buckling_load=chk.buckling.limit,
                       utilisation={n: getattr(chk, n).utilisation for n in LIMIT_NAMES},
                       limits={LIMIT_SYMBOLS["torque"][1]: load_case.tau_max,
                               LIMIT_SYMBOLS["deflection"][1]: load_case.delta_max},
                       units=units, note="; ".join(notes))
