"""Benchmark: how fast the tolerance apps of notebook 07 answer a slider change.

Run:  .venv/bin/python benchmarks/bench_sliders.py [--repeat 15]

Prints one JSON object:
- ``elastic``: per slider of :func:`fourbar.widgets.elastic_tolerance_app`, the median over
  ``--repeat`` value changes (set ``slider.value`` as the browser does, so the ``observe``
  callback runs) of the total update time in ms -- computation (:func:`fourbar.tolerance.
  elastic_tolerance`), updating the artists in place, redrawing (blitting over the cached
  background, or a full draw when an axis range changed) and PNG encoding for the page -- with
  the median split ``compute_ms`` / ``draw_ms`` / ``render_ms``, the number of full redraws, and
  ``target_ms`` = 50;
- ``resynthesis``: median time of :func:`fourbar.tolerance.resynthesis` (one SLSQP solve with the
  paper's initial guess, a0x held) over several tau_max values, and of a full app update
  (solve + redraw + PNG), ``target_s`` = 1;
- ``manufacturing``: time of one Monte Carlo (200 samples) for reference (no target: it is an
  on-release slider);
- ``machine``: CPU count and the 1-minute load average (the numbers scale with contention).
"""
import argparse
import json
import os
import statistics
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

import matplotlib  # noqa: E402

matplotlib.use("Agg")

import numpy as np  # noqa: E402

from fourbar import tolerance as tol  # noqa: E402
from fourbar import widgets as W  # noqa: E402
from fourbar.examples import paper_example  # noqa: E402
from fourbar.report import reproduce  # noqa: E402


def _median_ms(values):
    return round(1e3 * statistics.median(values), 3)


def bench_elastic(ex, mech, repeat):
    app = W.elastic_tolerance_app(mech, ex.points, ex.load_case, units=tol.UNITS_IN_LBF)
    out = {}
    for name, slider in app.controls.items():
        v0 = slider.value
        # small steps around the default, as a dragged or arrow-keyed slider produces
        if type(slider).__name__ == "FloatLogSlider":
            values = [v0 * 10 ** (0.01 * (k % 5 + 1)) for k in range(repeat)]
        else:
            values = [v0 + slider.step * (k % 5 + 1) for k in range(repeat)]
        full0 = app.n_full_redraws
        rows = []
        for v in values:
            slider.value = v
            rows.append(dict(app.timings))
        slider.value = v0
        out[name] = {"total_ms": _median_ms([r["total_s"] for r in rows]),
                     "compute_ms": _median_ms([r["compute_s"] for r in rows]),
                     "draw_ms": _median_ms([r["draw_s"] for r in rows]),
                     "render_ms": _median_ms([r["render_s"] for r in rows]),
                     "full_redraws": app.n_full_redraws - full0, "changes": len(values)}
    # an extreme change (a follower so thin it buckles: utilisation far above the limit); the axes
    # have fixed ranges, so this too is an in-place update (full_redraws_extreme counts otherwise)
    full_before = app.n_full_redraws
    rows = []
    for k in range(max(3, repeat // 3)):
        app.update(follower_diameter=0.05 if k % 2 == 0 else ex.load_case.follower.diameter)
        rows.append(app.timings["total_s"])
    worst = max(v["total_ms"] for v in out.values())
    return {"per_slider": out, "median_of_medians_ms": round(statistics.median(v["total_ms"] for v in out.values()), 3),
            "worst_slider_ms": worst, "extreme_change_ms": _median_ms(rows),
            "full_redraws_extreme": app.n_full_redraws - full_before, "target_ms": 50.0,
            "meets_target": bool(worst < 50.0 and _median_ms(rows) < 50.0)}


def bench_resynthesis(ex, repeat):
    x0 = ex.initial_guess_at(0.0)
    taus = [2200.0, 1500.0, 1000.0, 700.0]
    times, ok = [], []
    for k in range(max(repeat // 2, len(taus))):
        lc = ex.load_case.replace(tau_max=taus[k % len(taus)])
        t = time.perf_counter()
        r = tol.resynthesis(ex.points, lc, x0, fixed={"a0x": 0.0})
        times.append(time.perf_counter() - t)
        ok.append(r.feasible)
    rapp = W.resynthesis_app(ex.points, ex.load_case, x0, fixed_coordinate="a0x", units=tol.UNITS_IN_LBF)
    app_times = []
    for k in range(len(taus) * 2):
        rapp.controls["tau_max"].value = taus[k % len(taus)]
        app_times.append(rapp.timings["total_s"])
    med = statistics.median(times)
    return {"solve_median_s": round(med, 4), "solve_max_s": round(max(times), 4),
            "app_update_median_s": round(statistics.median(app_times), 4), "feasible": int(sum(ok)),
            "solves": len(times), "target_s": 1.0,
            "meets_target": bool(statistics.median(app_times) < 1.0)}


def bench_manufacturing(ex, mech):
    t = time.perf_counter()
    r = tol.manufacturing_tolerance(mech, ex.points, 0.01, n=200, seed=0)
    dt = time.perf_counter() - t
    return {"n": r.n, "seconds": round(dt, 3), "ms_per_sample": round(1e3 * dt / r.n, 3)}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=15, help="value changes per slider (median kept)")
    ap.add_argument("--no-manufacturing", action="store_true", help="skip the Monte Carlo timing")
    args = ap.parse_args(argv)
    ex = paper_example()
    mech = reproduce(include_synthesis=False)["mechanisms"]["paper"]
    out = {"elastic": bench_elastic(ex, mech, args.repeat), "resynthesis": bench_resynthesis(ex, args.repeat)}
    if not args.no_manufacturing:
        out["manufacturing"] = bench_manufacturing(ex, mech)
    out["machine"] = {"cpus": os.cpu_count(), "load_average_1min": round(os.getloadavg()[0], 2),
                      "numpy": np.__version__, "matplotlib": matplotlib.__version__}
    print(json.dumps(out, indent=2))
    return out


if __name__ == "__main__":
    main()
