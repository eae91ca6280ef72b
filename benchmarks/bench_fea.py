"""Benchmark: the deflection model of eqs 4-8 (fourbar.fea) for a batch of poses, vectorized
(``deflect_poses``, one batched solve) vs one ``deflect`` call per pose.

Run:  .venv/bin/python benchmarks/bench_fea.py [--poses 8] [--repeat 20]

Prints one JSON object:
- ``deflect_poses_s``: seconds per ``deflect_poses`` call on ``--poses`` random configurations,
  best of 5 rounds of ``--repeat`` calls each;
- ``per_pose_loop_s``: seconds for the same poses through ``deflect`` one at a time (same rounds);
- ``speedup`` = per_pose_loop_s / deflect_poses_s;
- ``max_rel_dU``: the largest difference of the displacements between the two, relative to the
  largest displacement (the tests check agreement; this only shows it was the same work);
- ``joint_model``, ``coupler_stiffness_factor``, ``cpu_count``.
"""
import argparse
import json
import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

import numpy as np  # noqa: E402

from fourbar import fea  # noqa: E402

E = 29e6
CRANK, FOLLOWER = (E, 0.75), (E, 0.1875)
F = np.array([0.0, -1000.0])


def random_configs(n, seed=21, min_sin=0.3):
    """n random configurations away from lock-up (as in tests/test_fea.py)."""
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < n:
        a0, a1, b0, b1 = rng.uniform(-5, 5, size=(4, 2))
        q = 0.5 * (a1 + b1) + rng.uniform(-2, 2, size=2)
        pts = [a0, a1, b0, b1, q]
        dists = [np.linalg.norm(p - r) for i, p in enumerate(pts) for r in pts[i + 1:]]
        u, v = b1 - a1, b1 - b0
        sin = (u[0] * v[1] - u[1] * v[0]) / (np.linalg.norm(u) * np.linalg.norm(v))
        if min(dists) > 1.0 and abs(sin) > min_sin:
            out.append((a0, a1, b0, b1, q))
    return [np.array(c) for c in zip(*out)]


def best_time(fn, repeat, rounds=5):
    best = np.inf
    for _ in range(rounds):
        t = time.perf_counter()
        for _ in range(repeat):
            fn()
        best = min(best, (time.perf_counter() - t) / repeat)
    return best


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--poses", type=int, default=8, help="poses per batch")
    ap.add_argument("--repeat", type=int, default=20, help="calls per timing round")
    args = ap.parse_args(argv)

    a0, a1, b0, b1, q = random_configs(max(1, args.poses))
    batch = lambda: fea.deflect_poses(a0, a1, b0, b1, q, F, CRANK, FOLLOWER)  # noqa: E731
    loop = lambda: [fea.deflect(a0[i], a1[i], b0[i], b1[i], q[i], F, CRANK, FOLLOWER)  # noqa: E731
                    for i in range(len(a0))]
    res, ones = batch(), loop()                              # warm-up, and the work compared
    umax = max(np.abs(o.U).max() for o in ones)
    dU = max(np.abs(r.U - o.U).max() for r, o in zip(res, ones)) / umax
    t_batch, t_loop = best_time(batch, args.repeat), best_time(loop, args.repeat)
    out = {"n_poses": len(a0), "deflect_poses_s": round(t_batch, 6), "per_pose_loop_s": round(t_loop, 6),
           "speedup": round(t_loop / t_batch, 2), "max_rel_dU": float(dU),
           "joint_model": res[0].joint_model, "coupler_stiffness_factor": 1e6, "cpu_count": os.cpu_count()}
    print(json.dumps(out, indent=1))
    return out


if __name__ == "__main__":
    main()
