"""The synthesis sections of the reproduction report: the paper's sweep, the selection (section
7) and the integrated synthesis (beyond the paper), paper beside package; and
:func:`elastic_check`, the limits of a mechanism at the poses it reaches. Called by
:func:`fourbar.report.reproduce` with the analysis of the printed mechanism.
"""
from __future__ import annotations

import time

import numpy as np

from ..examples import PRINTED
from ..model.kinematics import FourBar
from ..model.limits import check_limits
from ..model.mechanism import as_fourbar
from ..model.reach import pose_error
from .rows import mech_dict, row

__all__ = ["sections", "elastic_check", "DEFAULT_INTEGRATED_STARTS"]

#: Starting points of the integrated synthesis in ``python -m fourbar reproduce``.
DEFAULT_INTEGRATED_STARTS = 64
_UNITS = {"torque": ("in-lb", ".0f"), "deflection": ("in", ".4f"), "buckling": ("lbf", ".0f")}


def elastic_check(ex, mech, pose_err):
    """Crank torque (eq 18), crank deflection (eq 25) and follower load against the critical load
    (eq 21) of a mechanism at the configurations where it reaches each prescribed pose best (the
    crank angles and branch of ``pose_err``, a :class:`fourbar.model.reach.PoseError`), read
    through :func:`fourbar.model.limits.check_limits`.

    Returns a dict: ``torque`` |T| (N,), ``deflection`` (N,), ``follower_force`` (N,, signed,
    + compression), ``P_cr`` (the follower's critical load), ``utilisation`` {limit: (N,)} =
    value / limit, ``max_utilisation`` {limit: float}, ``limits`` (the
    :class:`~fourbar.model.limits.LimitCheck`) and ``ok`` (every limit held, no lock-up).
    """
    fb = as_fourbar(mech, ex.points, name="mech")
    asm = fb.assemble(pose_err.theta, pose_err.branch)
    chk = check_limits(fb.a0, asm.a1, fb.b0, asm.b1, asm.points[:, 1], ex.load_case, evaluate=pose_err.reachable)
    pcr = chk.buckling.limit[chk.buckling.evaluated]       # one follower length: the same at every pose
    return {"torque": chk.torque.value, "deflection": chk.deflection.value, "follower_force": chk.follower_force,
            "P_cr": float(pcr.min()) if pcr.size else float("nan"),
            "utilisation": {lim.name: lim.utilisation for lim in chk.limits},
            "max_utilisation": {lim.name: lim.max_utilisation for lim in chk.limits},
            "limits": chk, "ok": chk.ok}


def sections(ex, m, integrated_starts=None):
    """Run the sweep, the selection and the integrated synthesis; return the report sections
    ``synthesis``, ``selection``, ``beyond_paper``, plus ``loci``, ``selection_summary``,
    ``integrated_mechanism``, updates to ``objective_26`` and ``mechanisms`` and timings (merged
    into the report by the caller). ``m`` is :func:`fourbar.report.analyse_mechanism` of the
    printed mechanism."""
    out = {"timings": {}, "objective_26": {}, "mechanisms": {}}
    loci = _sweep_section(ex, m, out)
    _selection_section(ex, loci, out)
    _integrated_section(ex, m, integrated_starts or DEFAULT_INTEGRATED_STARTS, out)
    return out


def _sweep_section(ex, m, out):
    """The paper's sweep over a0x (section 8): rows ``synthesis``, ``loci``; returns the loci."""
    from ..synthesis import program as synthesis
    P = PRINTED
    t = time.perf_counter()
    sw = synthesis.sweep(ex.points, ex.load_case, ex.sweep_values, ex.initial_guess, coordinate="a0x",
                         displacements="affine")      # the paper's eq 3, as printed (reading note 11)
    out["timings"]["sweep_s"] = time.perf_counter() - t
    best = sw.best() if np.any(sw.success) else None
    rows = [row(f"sweep points solved of {len(sw.values)} (a0x = -2.00:0.05:2.00)", None, int(np.sum(sw.success)),
                "SLSQP on the generated exact gradients, from the paper's initial guesses", 0)]
    if best is not None:
        rows.append(row("a0x of the best sweep point", None, best.x[0], "smallest objective 26 of the sweep", 2))
        out["objective_26"]["sweep_best"] = float(best.fun)
        out["objective_26"]["sweep_best_over_paper_mechanism"] = float(best.fun / m["objective_26"])
        out["mechanisms"]["sweep_best"] = mech_dict(best.x, objective_26=float(best.fun))
        fbb = FourBar(best.a0, best.a1, best.b0, best.b1)
        mu = fbb.transmission_angle_range()
        rows.append(row("Grashof type of the best sweep point", P["grashof_type"], fbb.grashof_type,
                        "the objective alone does not ask for a crank-rocker"))
        rows.append(row("transmission angle range of the best sweep point (deg)", list(P["transmission_angle_limits"]),
                        list(mu) if np.all(np.isfinite(mu)) else "no full rotation",
                        "full rotation, closed form at the two crank positions collinear with the ground", 2))
        pe_best = pose_error(best.x, ex.points)
        rows.append(row("worst pose error of the best sweep point, rigid links (in)", None, pe_best.worst,
                        "max distance of prescribed p, q, r from the closest pose the mechanism reaches", 4))
    out["objective_26"]["sweep"] = {"a0x": sw.values.tolist(), "objective_26": sw.fun.tolist(),
                                    "success": sw.success.tolist()}
    out["synthesis"] = rows
    loci = sw.loci()
    out["loci"] = {k: v.tolist() for k, v in loci.items()}
    return loci


def _selection_section(ex, loci, out):
    """The selection of section 7 (Fig. 4) on the sweep's loci: rows ``selection``, ``selection_summary``."""
    from ..studies import selection
    P = PRINTED
    t = time.perf_counter()
    sel = selection.select(loci["a0"], loci["a1"], loci["b0"], loci["b1"], grashof=ex.selection["grashof"],
                           mu_min=ex.selection["mu_min"], mu_max=ex.selection["mu_max"], points=ex.points,
                           load_case=ex.load_case)
    out["timings"]["selection_s"] = time.perf_counter() - t
    rows = [row(f"candidates after '{k}'", None, v, "selection counts, in the order of Fig. 4", 0)
            for k, v in sel.counts.items()]
    pm = P["mechanism"]
    if sel.mechanism is not None:
        sm = sel.mechanism
        for name in ("a0", "a1", "b0", "b1"):
            rows.append(row(f"selected {name}", pm[name], sm[name], "note 10: the package's own sweep and selection"))
        for k in ("crank", "coupler", "follower", "ground"):
            rows.append(row(f"selected {k} length", P["link_lengths"][k], sel.link_lengths[k], "note 10"))
        rows.append(row("selected Grashof type", P["grashof_type"], sel.grashof_type, "Grashof filter"))
        rows.append(row("selected transmission angle range (deg)", list(P["transmission_angle_limits"]),
                        list(sel.transmission_angle_range), "transmission-angle filter, full rotation", 2))
        rows.append(row("selected perimeter", sum(P["link_lengths"].values()), sel.perimeter,
                        "minimum-perimeter block", 4))
        out["objective_26"]["selected"] = float(sel.objective)
        out["mechanisms"]["selected"] = mech_dict(sm, objective_26=float(sel.objective))
    else:
        rows.append(row("selected mechanism", "a0 = (5.820, 3.571), ...", "none",
                        f"note 10: no candidate passes; the last ones were removed by '{sel.removed_by}'"))
        for i, nm in enumerate(sel.near_misses[:3]):
            rows.append(row(f"near miss {i + 1}", None, _near_miss(nm), f"best candidates before '{sel.removed_by}'", 3))
    out["selection"] = rows
    out["selection_summary"] = sel.summary()


def _limit_reason(eq, lim):
    """``limit tau_max (eq 18); utilisation = value / limit: torque: |T| 1963 in-lb / tau_max 2200
    in-lb = 0.892 (pose 5)``."""
    unit, fmt = _UNITS[lim.name]
    return f"{eq}; utilisation = value / limit: {lim.describe(unit, fmt)}"


def _integrated_section(ex, m, n_starts, out):
    """The integrated synthesis (beyond the paper): rows ``beyond_paper``, ``integrated_mechanism``."""
    from ..studies import integrated
    P = PRINTED
    t = time.perf_counter()
    # no executor: the starts in lock-step (one vectorized evaluation per SLSQP call), faster
    # here than whole starts in two processes
    res = integrated.integrated_synthesis(ex.points, ex.load_case, grashof=ex.selection["grashof"],
                                          displacements="affine", progress=False,
                                          mu_min=ex.selection["mu_min"], mu_max=ex.selection["mu_max"],
                                          n_starts=n_starts, seed=0)
    out["timings"]["integrated_s"] = time.perf_counter() - t
    pe_paper = pose_error(m["fourbar"], ex.points, ex.load_case)
    rows = [row("starts / feasible starts", None, [res.n_starts, res.n_feasible],
                "seeded and Latin-hypercube starts, SLSQP with the selection conditions as constraints; a start "
                "whose answer misses the order margins and is not solved again with them (its answer, without "
                "them, already above the best) is not feasible", 0)]
    if res.constraints_hold:
        im = res.mechanism
        out["mechanisms"]["integrated"] = mech_dict(im, objective_26=float(res.objective))
        out["objective_26"]["integrated"] = float(res.objective)
        pe = res.pose_error
        chk = elastic_check(ex, im, pe)
        lim = chk["limits"]
        lo, hi = res.transmission_angle_range
        defects = [n for n, on in (("circuit (branch) defect", res.branch_defect), ("order defect", res.order_defect)) if on]
        rows += [
            row("Grashof type", P["grashof_type"], res.grashof_type, "a constraint of the optimization; checked by FourBar"),
            row("transmission angle range over a full rotation (deg)", list(P["transmission_angle_limits"]), [lo, hi],
                "required {:g}-{:g} deg; the paper's mechanism reaches [{:.1f}, {:.1f}]".format(
                    *P["transmission_angle_limits"], *m["transmission_angle_range"]), 2),
            row("branch / order defect", "none", ", ".join(defects) or "none", "FourBar.crank_angles at the prescribed poses"),
            row("max crank torque at the reached poses (in-lb)", P["tau_max"], chk["torque"].max(),
                _limit_reason("limit tau_max (eq 18)", lim.torque), 0),
            row("max crank deflection at the reached poses (in)", P["delta_max"], chk["deflection"].max(),
                _limit_reason("limit delta_max (eq 25)", lim.deflection), 4),
            row("max follower compression at the reached poses (lbf)", None, chk["follower_force"].max(),
                _limit_reason(f"eq 21, critical load P_cr = {chk['P_cr']:.0f} lbf of this follower", lim.buckling), 0),
            row("utilisation = value / limit at the reached poses, max over poses (1 = the limit)", None,
                chk["max_utilisation"], "fourbar.model.limits.check_limits; above 1 at poses: "
                + ", ".join(f"{x.name} {x.exceeded_poses or 'none'}" for x in lim.limits)
                + (f"; {lim.note}" if lim.note else ""), 3),
            row("worst pose error, rigid links (in)", pe_paper.worst, pe.worst,
                "paper: the paper's mechanism; package: the integrated one (max point distance over poses)", 4),
            row("worst pose error, elastic links (in)", pe_paper.worst_elastic, pe.worst_elastic,
                "the same with the deflection model (revolute joints)", 4),
            row("pose error per pose, rigid (in)", pe_paper.max_distance, pe.max_distance,
                "distance of prescribed p, q, r from the closest pose reached", 4),
        ]
        out["integrated_mechanism"] = mech_dict(
            im, objective_26=float(res.objective),
            all_conditions_met=bool(chk["ok"] and res.grashof_type == P["grashof_type"]
                                    and lo >= ex.selection["mu_min"] - 1e-9 and hi <= ex.selection["mu_max"] + 1e-9
                                    and not res.branch_defect),
            pose_error_rigid=pe.max_distance.tolist(), pose_error_elastic=(None if pe.elastic_max_distance is None
                                                                         else pe.elastic_max_distance.tolist()),
            max_torque=float(chk["torque"].max()), max_deflection=float(chk["deflection"].max()),
            max_follower_compression=float(chk["follower_force"].max()), P_cr=float(chk["P_cr"]),
            max_utilisation=chk["max_utilisation"],
            transmission_angle_range=[lo, hi], grashof_type=res.grashof_type, n_starts=res.n_starts,
            n_feasible=res.n_feasible, worker_processes=1)
    else:
        rows.append(row("integrated result", None, "none feasible", res.message))
    rows.append(row("paper's mechanism: worst pose error, rigid / elastic (in)", None,
                    [pe_paper.worst, pe_paper.worst_elastic if pe_paper.worst_elastic is not None else float("nan")],
                    "for comparison", 4))
    out["beyond_paper"] = rows


def _near_miss(nm):
    """A near miss of the selection as a JSON-ready dict (numbers stay numbers)."""
    out = {}
    for k, v in nm.items():
        if isinstance(v, dict):
            continue
        if isinstance(v, (str, bool)):
            out[k] = v
        elif isinstance(v, (int, np.integer)):
            out[k] = int(v)
        else:
            a = np.asarray(v, float)
            out[k] = float(a) if a.ndim == 0 else a.tolist()
    return out
