"""Benchmark: the synthesis on every pose file in benchmarks/problems/ (published and planted).

For each problem: ``fourbar.integrated_synthesis(points, None, grashof=..., mu_min=...,
mu_max=..., n_starts=...)`` with the drive type asked for (a planted problem: its planted type;
a published one: any type, ``None``); where that raises ValueError for the drive type (a version
that formulates fewer types), ``fourbar.synthesize(points)`` instead; the ``method`` column says
which ran. Then, from the result's pivots and independently of the solver's own report:

- ``found``: Grashof type of the result (``FourBar.grashof_type``);
- ``obj26``: objective 26 as the method reports it (length^4);
- ``err``, ``err_deg``: worst pose error (``fourbar.pose_error(mechanism, points)``: ``.worst``
  in the poses' unit, ``.rotation_error`` max in degrees);
- ``drive``: how the result's input is driven (``full turn`` or ``part of a turn``, the result's
  own ``drive``);
- ``mu``: transmission-angle range (deg) over the motion the result uses (the whole turn of a
  driven crank; from the first pose through the poses to the last for an input driven over part
  of a turn), as the result's independent check reports it; ``synthesize`` results: full range;
- ``reached``: the result's ``reached`` (worst pose error within its pose tolerance, 1e-3 of the
  poses' size); ``success`` (constraints hold, independent check passed) is in the JSON;
- ``defects``: ``B`` branch defect, ``O`` order defect, ``-`` none (``FourBar.crank_angles``);
- ``time``: seconds of the synthesis call;
- ``recovery`` (planted problems only): largest distance of a found pivot from the planted one
  (the better of the two dyad labellings), divided by the problem size (the largest extent of the
  bounding box of the planted pivots and all coupler points). Planted problems should be recovered
  to 1e-6; this is reported, not asserted (tests do the asserting).

Usage: ``python benchmarks/bench_problems.py [--json out.json] [--starts 16] [-k NAME]``; the JSON
is always printed at the end as well. About 1-3 minutes with 16 starts.
"""
import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

import fourbar  # noqa: E402
from fourbar.design.posefile import read_poses  # noqa: E402
from fourbar.model.poses import rigid_displacements  # noqa: E402

PROBLEMS = HERE / "problems"
PLANTED_JSON = PROBLEMS / "planted.json"
RECOVERY_TOL = 1e-6
#: transmission limits (deg) for the published problems (the paper's section 8 uses 40-140)
PUBLISHED_MU = {"al_smadi_2009_table1": (40.0, 140.0)}
DEFAULT_MU = (30.0, 150.0)
MU_SLACK = 5.0      # deg outside the planted mechanism's own range


def _pivots(mech):
    return np.array([np.asarray(mech[k], float) for k in ("a0", "a1", "b0", "b1")])


def _planted_limits(truth, points):
    """Transmission limits a planted mechanism meets with MU_SLACK to spare: over the full turn
    (Grashof cranks) or over the crank angles the poses span (a rocking input)."""
    fb = fourbar.FourBar(*_pivots(truth))
    if truth["drive"] == "rocker":
        th = np.radians(np.linspace(truth["crank_angles_deg"][0], truth["crank_angles_deg"][-1], 721))
        mu = fb.transmission_angle(th)
        lo, hi = float(np.min(mu)), float(np.max(mu))
    else:
        lo, hi = fb.transmission_angle_range()
    return max(lo - MU_SLACK, 1.0), min(hi + MU_SLACK, 179.0)


def _recovery(found, truth, points):
    true = _pivots(truth)
    got = _pivots(found)
    swapped = got[[2, 3, 0, 1]]
    dist = min(np.linalg.norm(got - true, axis=1).max(), np.linalg.norm(swapped - true, axis=1).max())
    allpts = np.vstack([true, np.asarray(points, float).reshape(-1, 2)])
    size = float(np.ptp(allpts, axis=0).max())
    return float(dist / size)


def _synthesize(points, drive, mu, n_starts):
    t0 = time.perf_counter()
    try:
        res = fourbar.integrated_synthesis(points, None, grashof=drive, mu_min=mu[0], mu_max=mu[1],
                                           n_starts=n_starts, progress=False)
        method = "integrated"
        mech, obj, ok = res.mechanism, float(res.objective), bool(res.success)
        extra = dict(reached=bool(res.reached), drive=res.drive,
                     transmission_range=[float(v) for v in res.transmission_angle_range])
    except ValueError as exc:
        if "grashof" not in str(exc):
            raise
        res = fourbar.synthesize(points)
        method = "synthesize"
        mech = dict(zip(("a0", "a1", "b0", "b1"), np.asarray(res.x, float).reshape(4, 2)))
        obj, ok = float(res.fun), bool(res.success)
        fb = fourbar.FourBar(*_pivots(mech))
        extra = dict(reached=bool(res.reached), drive="",
                     transmission_range=[float(v) for v in fb.transmission_angle_range()])
    return method, mech, obj, ok, extra, time.perf_counter() - t0


def run_problem(path, truths, n_starts):
    name = path.stem
    pf = read_poses(path)
    pts = pf.points
    truth = truths.get(name)
    if truth is not None:
        drive, mu = truth["drive"], _planted_limits(truth, pts)
    else:
        drive, mu = None, PUBLISHED_MU.get(name, DEFAULT_MU)
    method, mech, obj, ok, extra, seconds = _synthesize(pts, drive, mu, n_starts)
    fb = fourbar.FourBar(*_pivots(mech))
    pe = fourbar.pose_error(mech, pts)
    ca = fb.crank_angles(rigid_displacements(pts))
    row = dict(name=name, n_poses=int(len(pts)), units=pf.units, method=method, drive_asked=drive or "any",
               mu_limits=list(mu), found=fb.grashof_type, success=ok, objective_26=obj,
               worst_pose_error=float(pe.worst), worst_rotation_deg=float(np.nanmax(np.abs(pe.rotation_error))),
               **extra,
               branch_defect=bool(ca.branch_defect), order_defect=bool(ca.order_defect),
               time_s=seconds, mechanism={k: [float(v) for v in mech[k]] for k in ("a0", "a1", "b0", "b1")})
    if truth is not None:
        row["recovery"] = _recovery(mech, truth, pts)
        row["recovered"] = row["recovery"] <= RECOVERY_TOL
    return row


def table(rows):
    head = (f"{'problem':<38} {'N':>2} {'method':<10} {'asked':<12} {'found':<13} {'obj26':>10} "
            f"{'err':>10} {'err_deg':>8} {'reached':>7} {'drive':<14} {'mu range':>13} {'def':>3} {'time':>6} {'recovery':>9}")
    lines = [head, "-" * len(head)]
    for r in rows:
        d = ("B" if r["branch_defect"] else "") + ("O" if r["order_defect"] else "") or "-"
        rec = f"{r['recovery']:.1e}" if "recovery" in r else ""
        mu = "{:.1f}-{:.1f}".format(*r["transmission_range"])
        lines.append(f"{r['name']:<38} {r['n_poses']:>2} {r['method']:<10} {r['drive_asked']:<12} "
                     f"{r['found']:<13} {r['objective_26']:>10.3e} {r['worst_pose_error']:>10.3e} "
                     f"{r['worst_rotation_deg']:>8.4f} {str(r['reached']):>7} {r['drive'] or '-':<14} {mu:>13} {d:>3} {r['time_s']:>6.1f} {rec:>9}")
    return "\n".join(lines)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", help="also write the rows as JSON to this file")
    ap.add_argument("--starts", type=int, default=16, help="n_starts of integrated_synthesis (default 16)")
    ap.add_argument("-k", default="", help="only problems whose name contains this")
    args = ap.parse_args(argv)
    truths = json.loads(PLANTED_JSON.read_text()) if PLANTED_JSON.is_file() else {}
    files = sorted(p for p in PROBLEMS.glob("*.csv") if args.k in p.stem)
    rows = []
    for path in files:
        rows.append(run_problem(path, truths, args.starts))
        print(f"  {path.stem}: {rows[-1]['time_s']:.1f} s", file=sys.stderr, flush=True)
    print(table(rows))
    missed = [r["name"] for r in rows if "recovery" in r and not r["recovered"]]
    if missed:
        print(f"planted problems NOT recovered to {RECOVERY_TOL:g} of their size: {', '.join(missed)}")
    text = json.dumps(rows, indent=1)
    if args.json:
        Path(args.json).write_text(text + "\n")
    print(text)
    return rows


if __name__ == "__main__":
    main()
