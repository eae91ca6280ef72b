"""The engineer's workflow: own poses in, a buildable design out (``python -m fourbar design``).

:func:`make_design` runs the integrated synthesis (:func:`fourbar.integrated_synthesis`) on a pose
set and a load case, then measures the result independently: the pose error of the mechanism
actually assembled (:func:`fourbar.model.reach.pose_error`), its loads and the utilisation of
every limit at the poses it reaches (:func:`fourbar.studies.loads.design_loads`). The
:class:`Design` it returns can be written as JSON, a CSV link table, a DXF drawing and an SVG
(:mod:`fourbar.design.export`) and read back (:meth:`Design.from_dict`).
"""
from dataclasses import dataclass, field

import numpy as np

from .._jsonable import jsonable
from .._validate import number
from ..model.limits import exceeds, utilisation_fixed, utilisation_number
from ..model.records import load_case_from_record, load_case_record
from ..model.mechanism import PIVOTS, as_fourbar
from ..model.poses import pose_size, validate_points
from ..studies.loads import DesignLoads, design_loads, unit_set
from ..model.reach import pose_error

__all__ = ["Design", "make_design", "DEFAULT_POSE_TOLERANCE"]

#: Default pose tolerance: this fraction of the poses' size (largest extent of all their points).
DEFAULT_POSE_TOLERANCE = 1e-3


@dataclass(frozen=True, eq=False)
class Design:
    """A designed four-bar with everything measured about it.

    ``mechanism``: dict a0, a1, b0, b1 (arrays (2,)); ``points`` (N, 3, 2) the prescribed poses;
    ``load_case`` (or None); ``units``: labels; ``drive_type``: Grashof type of the mechanism;
    ``drive``: how its input is driven ("full turn", or "part of a turn" through the poses);
    ``transmission_range`` (deg); ``pose_error`` (N,) largest point distance (length unit) and
    ``rotation_error_deg`` (N,); ``pose_tolerance`` (length); ``reached``: every pose within it;
    ``feasible``: the synthesis met its constraints and its independent check; ``loads``: a
    :class:`~fourbar.studies.loads.DesignLoads` (None without a load case); ``message``;
    ``inputs``: the settings that produced it.
    """
    mechanism: dict
    points: np.ndarray
    load_case: object
    units: dict
    drive_type: str
    transmission_range: tuple
    pose_error: np.ndarray
    rotation_error_deg: np.ndarray
    pose_tolerance: float
    reached: bool
    feasible: bool
    loads: DesignLoads = None
    drive: str = ""
    message: str = ""
    inputs: dict = field(default_factory=dict)

    @property
    def ok(self):
        """Feasible, every pose reached within the tolerance, every limit held where it reaches."""
        return bool(self.feasible and self.reached and (self.loads is None or self.loads.ok))

    def fourbar(self):
        """The mechanism as a FourBar carrying pose 1's p, q, r."""
        return as_fourbar(self.mechanism, self.points)

    def title(self):
        lo, hi = self.transmission_range
        return f"{self.drive_type}, transmission {lo:.1f}-{hi:.1f} deg"

    def link_lengths(self):
        return self.fourbar().link_lengths

    def summary(self):
        """A short summary, pose error first, limits as value / limit / utilisation."""
        u = self.units
        L = u.get("length", "")
        sp = f" {L}" if L else ""
        worst = int(np.nanargmax(self.pose_error)) + 1
        rot = np.abs(np.asarray(self.rotation_error_deg, float))
        turned = f"{np.nanmax(rot):.4g} deg (pose {int(np.nanargmax(rot)) + 1})" if np.any(np.isfinite(rot)) else "n/a"
        lines = [f"worst pose error: {np.nanmax(self.pose_error):.4g}{sp} (pose {worst}); worst rotation error "
                 f"{turned}; tolerance {self.pose_tolerance:.4g}{sp}: " + ("poses reached" if self.reached else "POSES MISSED")]
        ll = self.link_lengths()
        ml = self.inputs.get("min_link")
        lines.append("links: " + ", ".join(f"{k} {v:.5g}{sp}" for k, v in ll.items())
                     + (f" (shortest allowed {ml:.5g}{sp})" if ml else ""))
        lo, hi = self.transmission_range
        over = "over part of a turn, through the poses" if self.drive == "part of a turn" else "through a full turn"
        if np.isfinite(lo) and np.isfinite(hi):
            lines.append(f"drive type: {self.drive_type}, input driven {over}; transmission angle {lo:.2f}-{hi:.2f} deg "
                         f"over that motion")
        else:
            lines.append(f"drive type: {self.drive_type}; the mechanism does not assemble along the motion")
        fails = [] if self.reached else [f"poses missed (worst pose error {np.nanmax(self.pose_error):.4g}{sp})"]
        if not self.feasible:
            fails.append("the synthesis did not meet its constraints and checks (see below)")
        if self.loads is not None:
            lim = {"torque": ("|T|", "tau_max", u.get("torque", "")), "deflection": ("delta", "delta_max", L),
                   "buckling": ("R_b", "P_cr", u.get("force", ""))}
            for name, (sym, lname, unit) in lim.items():
                util = self.loads.utilisation[name]
                if not np.any(np.isfinite(util)):
                    lines.append(f"{name}: not evaluated (no pose reached)")
                    continue
                j = int(np.nanargmax(np.where(np.isfinite(util), util, -np.inf)))
                val = {"torque": abs(self.loads.torque[j]), "deflection": self.loads.crank_deflection[j],
                       "buckling": max(self.loads.follower_force[j], 0.0)}[name]
                limit = {"torque": self.load_case.tau_max, "deflection": self.load_case.delta_max,
                         "buckling": self.loads.buckling_load[j]}[name]
                us = f" {unit}" if unit else ""
                over = bool(exceeds(util[j]))
                lines.append(f"{name}: {sym} {val:.4g}{us} / {lname} {limit:.4g}{us} = utilisation "
                             f"{utilisation_fixed(util[j])} (pose {j + 1}){'  EXCEEDED' if over else ''}")
                if over:
                    fails.append(f"{name} over its limit at the configuration reached at pose {j + 1} "
                                 f"(utilisation {utilisation_number(util[j])})")
                if name == "buckling" and self.load_case.yield_strength is None:
                    lines.append(_euler_note(self.loads.buckling_load, self.load_case.follower, u))
            if u.get("force"):
                lines.append(f"units: lengths {L}; forces {u['force']}, torques {u.get('torque', '')} and stresses "
                             f"{u.get('stress', '')} assumed to go with them (the inputs must be in those units)")
        if not self.ok and not fails and self.loads is not None and self.loads.note:
            fails.append(self.loads.note)              # e.g. a pose where the mechanism locks up
        verdict = "meets everything" if self.ok else "does NOT meet everything: " + "; ".join(fails)
        lines.append(f"verdict: {verdict}; synthesis{f' (lengths in {L})' if L else ''}: {self.message}")
        return "\n".join(lines)

    def to_dict(self):
        """JSON-ready dict: the mechanism as [x, y] lists, the results, the units and the inputs."""
        d = {"mechanism": {k: self.mechanism[k] for k in PIVOTS}, "units": self.units,
             "link_lengths": self.link_lengths(), "drive_type": self.drive_type, "drive": self.drive,
             "transmission_range_deg": self.transmission_range, "pose_error": self.pose_error,
             "rotation_error_deg": self.rotation_error_deg, "pose_tolerance": self.pose_tolerance,
             "reached": self.reached, "feasible": self.feasible, "ok": self.ok, "message": self.message,
             "points": self.points, "load_case": load_case_record(self.load_case), "inputs": self.inputs,
             "loads": None if self.loads is None else self.loads.to_dict()}
        return jsonable(d)

    @classmethod
    def from_dict(cls, d):
        """Rebuild a Design from :meth:`to_dict` (the loads are recomputed from the mechanism)."""
        pts = validate_points(d["points"], "points")
        lc = load_case_from_record(d.get("load_case"))
        mech = {k: np.asarray(d["mechanism"][k], float) for k in PIVOTS}
        loads = None if lc is None else design_loads(mech, pts, lc, units=d.get("units"))
        nan = lambda v: np.array([np.nan if x is None else x for x in v], float)  # noqa: E731
        return cls(mechanism=mech, points=pts, load_case=lc, units=dict(d.get("units", {})),
                   drive_type=d["drive_type"], drive=d.get("drive", ""),
                   transmission_range=tuple(np.nan if v is None else v for v in d["transmission_range_deg"]),
                   pose_error=nan(d["pose_error"]), rotation_error_deg=nan(d["rotation_error_deg"]),
                   pose_tolerance=float(d["pose_tolerance"]), reached=bool(d["reached"]),
                   feasible=bool(d["feasible"]), loads=loads, message=d.get("message", ""),
                   inputs=dict(d.get("inputs", {})))


def _euler_note(buckling_load, follower, units):
    """The summary's line on Euler's load (eq 19) without a yield strength: the largest critical
    stress P_cr / A; Johnson's load, lower, applies where it exceeds half the yield strength."""
    with np.errstate(invalid="ignore"):
        stress = float(np.nanmax(np.asarray(buckling_load, float))) / follower.area
    s = units.get("stress", "")
    return (f"  (buckling by Euler's load, eq 19, for an elastic column: critical stress P_cr/A up to {stress:.4g}"
            f"{' ' + s if s else ''}; valid only if the follower's yield strength exceeds {2 * stress:.4g}"
            f"{' ' + s if s else ''}, else Johnson's lower load applies: give the yield strength, --yield-strength)")


def make_design(points, load_case=None, grashof=None, mu_min=40.0, mu_max=140.0, n_starts=64,
                pose_tolerance=None, units="", seed=0, **synthesis_options):
    """Synthesize a four-bar for ``points`` and measure it (a :class:`Design`).

    ``pose_tolerance`` (length) defaults to :data:`DEFAULT_POSE_TOLERANCE` times the poses' size;
    ``units`` is a length-unit label (e.g. "mm") or a dict of labels. Other keywords go to
    :func:`fourbar.integrated_synthesis`.
    """
    from ..studies.integrated import integrated_synthesis
    pts = validate_points(points, "points", min_poses=3, distinct=True)
    size = pose_size(pts)
    if pose_tolerance is None:
        pose_tolerance = DEFAULT_POSE_TOLERANCE * size
    pose_tolerance = number(pose_tolerance, "pose_tolerance", positive=True)
    unit_labels = unit_set(units) if isinstance(units, str) else dict(units)
    if load_case is None:                # a kinematic design: only the length unit is known
        unit_labels = {k: v for k, v in unit_labels.items() if k in ("length", "angle")}
    res = integrated_synthesis(pts, load_case, grashof=grashof, mu_min=mu_min, mu_max=mu_max, n_starts=n_starts,
                               seed=seed, pose_tolerance=pose_tolerance, **synthesis_options)
    fb = as_fourbar(res.mechanism, pts)
    pe = pose_error(fb, pts)
    loads = None if load_case is None else design_loads(fb, pts, load_case, units=unit_labels)
    reached = bool(np.all(np.isfinite(pe.max_distance)) and np.max(pe.max_distance) <= pose_tolerance)
    msg = res.message                    # states a miss, with its number, when the poses are missed
    inputs = {"grashof": grashof if grashof is not None else "any", "mu_min": mu_min, "mu_max": mu_max, "n_starts": n_starts, "seed": seed,
              "pose_tolerance": pose_tolerance, **{k: v for k, v in synthesis_options.items()
                                                  if isinstance(v, (int, float, str, bool, type(None)))}}
    return Design(mechanism={k: np.asarray(res.mechanism[k], float) for k in PIVOTS}, points=pts,
                  load_case=load_case, units=unit_labels,
                  drive_type=fb.grashof_type, drive=res.drive,
                  transmission_range=tuple(res.transmission_angle_range), pose_error=pe.max_distance,
                  rotation_error_deg=pe.rotation_error, pose_tolerance=pose_tolerance, reached=reached,
                  feasible=bool(res.constraints_hold), loads=loads, message=msg, inputs=inputs)
