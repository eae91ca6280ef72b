"""The elastic-tolerance app: sliders for the load case, showing
:func:`fourbar.studies.tolerance.elastic_tolerance` as utilisation = value / limit per pose."""
import numpy as np

from ...model.elastic import LoadCase
from ...model.limits import exceeds
from ...studies import tolerance as tol
from .framework import (BAD_COLOUR, UTIL_FLOOR, UTIL_TOP, ToleranceApp, agg_figure, elastic_controls, esc,
                        fmt_number, load_case_from, messages_html, values_html)

__all__ = ["elastic_tolerance_app"]


def elastic_tolerance_app(mechanism, points, load_case, joint_model="revolute", configuration="reached",
                          units=None, controls=None):
    """Sliders for E, crank and follower diameters, tau_max, delta_max and |F|, showing
    :func:`fourbar.tolerance.elastic_tolerance` of ``mechanism``.

    The figure: left, the utilisation ``value / limit`` of each limit per pose (torque, crank
    deflection, follower load; the line at 1 is the limit), the study's ``utilisation`` itself
    (:func:`fourbar.model.limits.check_limits`); right, the elastic shift of the
    coupler points per pose. The text: the numbers per pose and the messages.

    Parameters
    ----------
    mechanism, points, load_case, joint_model, configuration, units
        As for :func:`fourbar.tolerance.elastic_tolerance`.
    controls : sequence of str, optional
        Which sliders (default all six, see :func:`elastic_controls`).

    Returns
    -------
    ToleranceApp
        ``last_result`` is an :class:`fourbar.tolerance.ElasticTolerance`.
    """
    if not isinstance(load_case, LoadCase):
        raise ValueError(f"load_case must be a fourbar.LoadCase, got {type(load_case).__name__}")
    reached = tol.reached_configurations(mechanism, points)
    n = len(reached.points)
    ctl = elastic_controls(load_case, True, **({"names": tuple(controls)} if controls else {}))
    u = tol.unit_labels(units)
    fig, (ax_u, ax_e) = agg_figure((10.0, 3.4), width_ratios=(1.6, 1.0))
    x = np.arange(1, n + 1)
    wdt = 0.27
    series = (("torque", "torque |T| / tau_max", "C0"), ("deflection", "crank deflection / delta_max", "C1"),
              ("buckling", "follower load / P_cr", "C3"))
    bars = {k: ax_u.bar(x + (i - 1) * wdt, np.zeros(n), wdt, color=c, label=lab)
            for i, (k, lab, c) in enumerate(series)}
    ax_u.axhline(1.0, color="k", lw=1, ls="--")
    ax_u.set_yscale("log")
    ax_u.set_ylim(UTIL_FLOOR, UTIL_TOP)      # fixed: a slider step never rescales (no full redraw)
    ax_u.set_xticks(x)
    ax_u.set_xlabel("pose")
    ax_u.set_ylabel("utilisation = value / limit (log)")
    ax_u.legend(fontsize=8, loc="lower center", bbox_to_anchor=(0.5, 1.08), ncols=3, frameon=False)
    ebar = ax_e.bar(x, np.zeros(n), 0.6, color="C2")
    ax_e.set_ylim(1e-7, 1e-3)                  # placeholder until the first result (see draw)
    ax_e.set_yscale("log")                     # fixed decades around the first result
    ax_e.set_xticks(x)
    ax_e.set_xlabel("pose")
    ax_e.set_ylabel(f"coupler-point shift{u['length']}")
    t_u = ax_u.text(0.5, 1.02, "", transform=ax_u.transAxes, ha="center", va="bottom", fontsize=10)
    t_e = ax_e.text(0.5, 1.02, "", transform=ax_e.transAxes, ha="center", va="bottom", fontsize=10)
    animated = [p for bc in bars.values() for p in bc.patches] + list(ebar.patches) + [t_u, t_e]
    fixed_e = []

    def compute(vals):
        return tol.elastic_tolerance(reached.mechanism, reached.points, load_case_from(load_case, vals),
                                     joint_model=joint_model, configuration=configuration, reached=reached,
                                     units=units)

    def draw(r):
        for k, bc in bars.items():
            for rect, h in zip(bc.patches, np.nan_to_num(r.utilisation[k], nan=0.0)):
                rect.set_height(h)
        worst = max((v for v in r.max_utilisation.values() if np.isfinite(v)), default=np.nan)
        bad = bool(exceeds(worst)) or not np.isfinite(worst)
        t_u.set_text(f"largest utilisation {fmt_number(worst, '.3g')}" + ("  EXCEEDED" if bad else " (limit 1)"))
        t_u.set_color(BAD_COLOUR if bad else "k")
        e = np.nan_to_num(r.pose_error_max, nan=0.0)
        for rect, h in zip(ebar.patches, e):
            rect.set_height(h)
        if not fixed_e:       # the first result sets the range once: 4 decades below, 3 above
            ref = float(e.max()) if e.max() > 0 else 1e-3
            ax_e.set_ylim(ref * 1e-4, ref * 1e3)
            fixed_e.append(ref)
        t_e.set_text(f"elastic pose error: worst {fmt_number(r.worst_pose_error, '.3g')}{u['length']}")

    def describe(vals, r):
        head = (f"<div>follower critical load P_cr = {r.critical_load:.4g}{u['force']} "
                f"({esc(r.critical_load_formula)}); limits: tau_max = {r.tau_max:.5g}{u['torque']}, "
                f"delta_max = {r.delta_max:.4g}{u['length']}</div>")
        rows = "".join(
            f"<tr><td>{j + 1}</td><td>{fmt_number(np.degrees(r.reached.theta[j]), '.2f')}</td>"
            f"<td>{fmt_number(r.torque[j], '.1f')}</td><td>{fmt_number(r.utilisation['torque'][j], '.3f')}</td>"
            f"<td>{fmt_number(r.crank_deflection[j], '.5f')}</td><td>{fmt_number(r.utilisation['deflection'][j], '.3f')}</td>"
            f"<td>{fmt_number(r.follower_load[j], '.1f')}</td><td>{fmt_number(r.utilisation['buckling'][j], '.3f')}</td>"
            f"<td>{fmt_number(r.pose_error_max[j], '.3e')}</td></tr>" for j in range(n))
        table = ("<table style='font-size:90%'><tr><th>pose</th><th>crank angle (deg)</th>"
                 f"<th>T{esc(u['torque'])}</th><th>|T| / tau_max</th><th>delta{esc(u['length'])}</th>"
                 f"<th>delta / delta_max</th><th>R_b{esc(u['force'])} (+comp.)</th><th>R_b / P_cr</th><th>elastic shift{esc(u['length'])}</th>"
                 f"</tr>{rows}</table>")
        return values_html(vals) + head + messages_html(r.messages, "every limit met at every pose") + table

    title = ("<b>Elastic tolerance</b>: move a slider to change the material, the sections, the limits or "
             "the load; bars above the dashed line exceed their limit.")
    return ToleranceApp(ctl, fig, compute, draw, describe, title, animated)
