"""The independent check of the integrated synthesis's designs (:mod:`fourbar.studies.integrated`):
each chosen design is rebuilt as a :class:`fourbar.model.kinematics.FourBar` and its Grashof type,
transmission angle over the motion used, branch and order defects and link lengths are measured
afresh, against the conditions of its start's program (:mod:`fourbar.studies.integrated_program`).
"""
from dataclasses import dataclass, replace

import numpy as np

from ..model.kinematics import FourBar, transmission_angle_from_diagonal
from ..model.limits import MARGIN_TOL
from ..synthesis.seeds import DEGENERATE_LINK, pose_frame
from ..synthesis.lockstep import VALUES
from .integrated_program import Start, _collinear_passed, program_values
from .integrated_result import DRIVES

__all__ = ["PATH_SAMPLES"]


@dataclass(frozen=True, eq=False)
class _Check:
    """The independent FourBar check of a design: ``fourbar`` (None if invalid), its Grashof type,
    ``drive`` (:data:`DRIVES`: the input turned through a full turn, or over part of a turn
    through the poses), the transmission-angle range (deg) over that motion, branch and order
    defects, and the names of the failed checks."""
    fourbar: object
    grashof_type: str
    transmission_range: tuple
    branch_defect: bool
    order_defect: bool
    failed: tuple
    drive: str = ""


#: Angles per step between poses at which a rocking input's motion is re-checked.
PATH_SAMPLES = 64


def _motion_used(fb, theta, branch, direction):
    """Crank angles along the motion from the first pose through the poses in order to the last
    (each step turned in ``direction``, +1 counter-clockwise), ``PATH_SAMPLES`` per step."""
    th = np.asarray(theta, float)
    steps = np.mod(direction * np.diff(th), 2 * np.pi)
    path = [th[j] + direction * np.linspace(0.0, steps[j], PATH_SAMPLES) for j in range(len(steps))]
    return np.concatenate(path) if path else th


def _short_links(fb, task):
    """A failed check naming the links shorter than the task's ``min_link`` (to the margins'
    tolerance, MARGIN_TOL of the perimeter), else ""."""
    L = fb.link_lengths
    short = [f"{k} {v:.4g}" for k, v in L.items() if v < task.min_link - MARGIN_TOL * sum(L.values())]
    return f"links shorter than min_link {task.min_link:.4g}: {', '.join(short)}" if short else ""


def _degenerate(fb, task):
    """A message if a link is shorter than DEGENERATE_LINK times the poses' RMS size (no four-bar
    to build: e.g. both fixed pivots on one point), else ""."""
    size = pose_frame(task.points)[3]
    short = [f"{k} {v:.3g}" for k, v in fb.link_lengths.items() if v < DEGENERATE_LINK * size]
    return f"degenerate design ({', '.join(short)} shorter than {DEGENERATE_LINK:g} x the poses' size)" if short else ""


def _verify(prob, x, grashof, tol=1e-6):
    """Check ``x`` with FourBar against the conditions of ``prob``'s task (tol in degrees)."""
    t = prob.task
    try:
        fb = FourBar(x[0:2], x[2:4], x[4:6], x[6:8], coupler_points=t.points[0])
    except ValueError as exc:
        return _Check(None, "invalid", (np.nan, np.nan), True, True, (f"invalid mechanism: {exc}",))
    gtype = fb.grashof_type
    degenerate, short = _degenerate(fb, t), _short_links(fb, t)
    if t.grashof in ("crank-rocker", "double-crank"):
        drive = DRIVES[0]
        lo, hi = fb.transmission_angle_range()
        ca = fb.crank_angles(t.D)
        checks = {"grashof type": gtype == t.grashof, "transmission range": lo >= t.mu[0] - tol and hi <= t.mu[1] + tol,
                  "branch defect": not ca.branch_defect, "order defect": not (t.order and ca.order_defect),
                  degenerate or "not degenerate": not degenerate, short or "no link under min_link": not short}
        return _Check(fb, gtype, (lo, hi), ca.branch_defect, ca.order_defect,
                      tuple(k for k, v in checks.items() if not v), drive)
    drive = DRIVES[1]
    # a rocking input: on the mechanism's own branch, along the motion used
    ca = fb.crank_angles(t.D, branch=fb.branch if fb.branch != 0 else None)
    direction = prob.s_order if prob.s_order is not None else (1.0 if np.mod(np.diff(ca.theta), 2 * np.pi).sum()
                                                                <= np.mod(-np.diff(ca.theta), 2 * np.pi).sum() else -1.0)
    path = _motion_used(fb, ca.theta, ca.branch[0], direction)
    asm = fb.assemble(path, branch=int(ca.branch[0]), check=False)
    assembled = bool(np.all(asm.assembled))
    L = fb.link_lengths
    d = np.linalg.norm(asm.a1 - fb.b0, axis=-1)
    near, far = _collinear_passed(x, t.D, direction)       # the exact extremes, where the motion passes them
    d = np.concatenate([d, [abs(L["ground"] - L["crank"])] if near else [], [L["ground"] + L["crank"]] if far else []])
    with np.errstate(invalid="ignore"):
        mu = transmission_angle_from_diagonal(L["coupler"], L["follower"], d)
    lo, hi = (float(np.nanmin(mu)), float(np.nanmax(mu))) if assembled else (np.nan, np.nan)
    checks = {"passes no toggle between the poses": assembled,
              "transmission range over the motion used": assembled and lo >= t.mu[0] - tol and hi <= t.mu[1] + tol,
              "branch defect": not ca.branch_defect, "order defect": not (t.order and ca.order_defect),
              "reaches every pose on its branch": bool(np.all(np.isfinite(ca.residual))),
              degenerate or "not degenerate": not degenerate, short or "no link under min_link": not short}
    return _Check(fb, gtype, (lo, hi), ca.branch_defect, ca.order_defect, tuple(k for k, v in checks.items() if not v),
                  drive)


class _Checks:
    """The independent FourBar check (`_verify`) of the starts' designs, each made once:
    ``of(task, run)`` -> (the start's program with the run's signs, the check)."""

    def __init__(self):
        self.done = {}

    def of(self, task, run):
        if id(run) not in self.done:          # the run is kept with its check: its id stays its own
            prob = Start(replace(task, signs=(run.branch, run.order)))
            self.done[id(run)] = (run, prob, _verify(prob, run.x, task.grashof))
        return self.done[id(run)][1:]

    def passes(self, task, run):
        return not self.of(task, run)[1].failed


def _fallback(runs, tasks):
    """With no feasible start: the start with the smallest objective 26, or where no start's can be
    evaluated (every design locks up under the load), the one with the smallest worst violation."""
    objs = [r.objective if np.isfinite(r.objective) else np.inf for r in runs]
    if np.isfinite(min(objs)):
        return [int(np.argmin(objs))], "the smallest objective"
    worst = []
    for r, t in zip(runs, tasks):
        with np.errstate(all="ignore"):
            c = program_values(r.x, t, r.branch, r.order, VALUES)[1]
        worst.append(-float(np.min(c)) if np.all(np.isfinite(c)) else np.inf)
    return [int(np.argmin(worst))], "the smallest violation (no start's objective can be evaluated)"
