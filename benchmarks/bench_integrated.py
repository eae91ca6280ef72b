"""Benchmark: the integrated synthesis's 64 starts on the paper's example, lock-step vs one after
another, against the package's own 81-solve paper sweep in the same run; and the reproduce command.

Run:  .venv/bin/python benchmarks/bench_integrated.py [--repeat 5] [--profile] [--no-command]

Prints one JSON object:
- ``integrated_lockstep_s``: ``integrated_synthesis(ex.points, ex.load_case, displacements="affine")``
  with the default 64 starts, all the starts in lock-step (the default), best of ``--repeat`` runs;
  ``integrated_lockstep_cpu_s`` its CPU time (less disturbed by other processes on a shared machine);
- ``integrated_sequential_s``: the same with an executor whose map runs the starts one after another;
- ``sweep_s``: ``sweep(ex.points, ex.load_case, ex.sweep_values, ex.initial_guess,
  displacements="affine")`` (81 solves in lock-step), best of ``--repeat`` runs; ``sweep_cpu_s``;
- ``ratio_integrated_over_sweep`` (issue 9's target: at most ``target_ratio`` 3, ``meets_target``),
  ``ratio_integrated_over_sweep_cpu``, ``ratio_sequential_to_sweep``, ``speedup_lockstep``;
  ``ratio_pairs_cpu``: the CPU-time ratio of each sweep and the integrated run just after it,
  sorted (the runs are interleaved: on a shared machine whose speed drifts by tens of percent
  within a minute, a pair sees one state of it);
- ``lockstep_equals_sequential``: the same design to the bit, the same message;
- SLSQP iterations of the starts and of the sweep, the number of SLSQP calls of the starts;
- without ``--no-command``: ``reproduce_s``, the wall time of ``python -m fourbar reproduce`` in a
  fresh interpreter (target ``reproduce_target_s`` 3), and ``import_s``, of ``python -c "import
  fourbar"`` less that of ``python -c pass`` (best of 3 each);
- the time split of one more lock-step run (`time_split`): ``lockstep_rounds`` (batched
  evaluations) and the seconds in them, ``slsqp_core_calls`` and ``slsqp_core_s`` (scipy's C SLSQP
  step alone), ``slsqp_core_over_sweep`` (that C time alone over the whole sweep: a floor of the
  ratio for these iteration counts);
- with ``--profile``: the top functions (internal time) of one lock-step run.
"""
import argparse
import cProfile
import io
import json
import os
import pstats
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))

import numpy as np  # noqa: E402

import fourbar  # noqa: E402


class OneAfterAnother:
    """An executor-like object whose map runs whole starts one after another."""
    map = staticmethod(map)


#: Issue 9: the 64 integrated starts within this many times the paper sweep; the reproduce command
#: within this many seconds.
TARGET_RATIO, REPRODUCE_TARGET_S = 3, 3.0
ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


def integrated(executor=None):
    """(wall s, CPU s, IntegratedResult) of the default integrated synthesis on the paper's example."""
    ex = fourbar.examples.paper_example()
    t, c = time.perf_counter(), time.process_time()
    res = fourbar.integrated_synthesis(ex.points, ex.load_case, displacements="affine", progress=False,
                                       executor=executor)
    return time.perf_counter() - t, time.process_time() - c, res


def paper_sweep():
    """(wall s, CPU s, SweepResult) of the paper's sweep."""
    ex = fourbar.examples.paper_example()
    t, c = time.perf_counter(), time.process_time()
    res = fourbar.sweep(ex.points, ex.load_case, ex.sweep_values, ex.initial_guess, displacements="affine")
    return time.perf_counter() - t, time.process_time() - c, res


def command_seconds(args, repeat=3):
    """Best wall time of ``python args`` in a fresh interpreter, run from the repository root."""
    env = {**os.environ, "PYTHONPATH": ROOT + os.pathsep + os.environ.get("PYTHONPATH", "")}
    best = float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        subprocess.run([sys.executable, *args], cwd=ROOT, env=env, check=True, stdout=subprocess.DEVNULL)
        best = min(best, time.perf_counter() - t)
    return best


def start_iterations():
    """(SLSQP iterations, SLSQP calls) of the 64 starts (lock-step; and of the polish run, where there is one)."""
    from fourbar.studies.integrated_program import Start
    made, orig_init = [], Start.__init__

    def init(self, task):
        orig_init(self, task)
        made.append(self)
    Start.__init__ = init
    try:
        integrated()
    finally:
        Start.__init__ = orig_init
    return sum(s.nit for s in made), sum(s.n_solves for s in made)


def time_split():
    """Where one lock-step run's time goes: (wall s, lock-step rounds (batched evaluations), seconds
    in them, calls of scipy's C SLSQP step, seconds in it); the rest is the Python of the SLSQP loop
    and the starts. The lock-step run takes one round per evaluation of its longest-running start,
    and a round costs about the same for 1 or 64 rows (overhead-bound array code), so its time is
    about rounds x (cost of a round) + SLSQP steps x (cost of a step)."""
    from fourbar.studies import integrated_lockstep as il
    from fourbar.synthesis import lockstep
    spent, rounds, core_s, core_calls = [0.0], [0], [0.0], [0]
    real_rows, real_core = il._evaluate_rows, lockstep._core()

    def timed_rows(starts):
        evaluate = real_rows(starts)

        def rows(X, which, parts):
            t = time.perf_counter()
            try:
                return evaluate(X, which, parts)
            finally:
                spent[0] += time.perf_counter() - t
                rounds[0] += 1
        return rows

    def timed_core(*args):
        t = time.perf_counter()
        try:
            return real_core(*args)
        finally:
            core_s[0] += time.perf_counter() - t
            core_calls[0] += 1
    il._evaluate_rows, lockstep._slsqp_core = timed_rows, timed_core
    try:
        wall = integrated()[0]
    finally:
        il._evaluate_rows, lockstep._slsqp_core = real_rows, real_core
    return wall, rounds[0], spent[0], core_calls[0], core_s[0]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=5,
                    help="interleaved runs of the sweep and the lock-step integrated synthesis (best kept)")
    ap.add_argument("--profile", action="store_true", help="profile one run (cProfile)")
    ap.add_argument("--no-command", action="store_true", help="skip timing python -m fourbar reproduce")
    args = ap.parse_args(argv)

    paper_sweep()                                         # warm-up: imports, caches
    integrated()
    sweeps, locks = [], []
    for _ in range(max(1, args.repeat)):        # interleaved: each pair sees the machine in one state
        sweeps.append(paper_sweep())
        locks.append(integrated())
    pairs = sorted(lk[1] / sw_[1] for lk, sw_ in zip(locks, sweeps))
    sweep_s, sweep_cpu, sw = min(sweeps, key=lambda r: r[0])[0], min(r[1] for r in sweeps), sweeps[0][2]
    lock_s, lock_cpu, lock = min(locks, key=lambda r: r[0])[0], min(r[1] for r in locks), locks[0][2]
    seq_s, _, seq = integrated(OneAfterAnother())
    nit, n_solves = start_iterations()
    out = {"n_starts": int(lock.n_starts), "n_feasible": int(lock.n_feasible),
           "integrated_lockstep_s": round(lock_s, 3), "integrated_lockstep_cpu_s": round(lock_cpu, 3),
           "integrated_sequential_s": round(seq_s, 3), "sweep_s": round(sweep_s, 3), "sweep_cpu_s": round(sweep_cpu, 3),
           "sweep_n_solves": int(sw.values.size),
           "ratio_integrated_over_sweep": round(lock_s / sweep_s, 2),
           "ratio_integrated_over_sweep_cpu": round(lock_cpu / sweep_cpu, 2),
           "ratio_pairs_cpu": [round(r, 2) for r in pairs], "target_ratio": TARGET_RATIO,
           "meets_target": bool(lock_s / sweep_s <= TARGET_RATIO),
           "ratio_sequential_to_sweep": round(seq_s / sweep_s, 2),
           "speedup_lockstep": round(seq_s / lock_s, 2),
           "lockstep_equals_sequential": bool(np.array_equal(lock.x, seq.x) and lock.message == seq.message),
           "objective_26": lock.objective, "starts_slsqp_iterations": nit, "starts_slsqp_calls": n_solves,
           "sweep_slsqp_iterations": int(sum(r.nit for r in sw.results)), "cpu_count": os.cpu_count()}
    if not args.no_command:
        rep = command_seconds(["-m", "fourbar", "reproduce"])
        imp = command_seconds(["-c", "import fourbar"], 3) - command_seconds(["-c", "pass"], 3)
        out.update(reproduce_s=round(rep, 3), reproduce_target_s=REPRODUCE_TARGET_S,
                   reproduce_meets_target=bool(rep <= REPRODUCE_TARGET_S), import_s=round(imp, 3))
    wall, rounds, eval_s, core_calls, core_s = time_split()
    out.update(split_wall_s=round(wall, 3), lockstep_rounds=rounds, lockstep_batched_evaluation_s=round(eval_s, 3),
               slsqp_core_calls=core_calls, slsqp_core_s=round(core_s, 3),
               slsqp_core_over_sweep=round(core_s / sweep_s, 2))
    if args.profile:
        prof = cProfile.Profile()
        prof.enable()
        integrated()
        prof.disable()
        buf = io.StringIO()
        pstats.Stats(prof, stream=buf).sort_stats("tottime").print_stats(20)
        out["profile_lockstep_tottime_top20"] = [ln for ln in buf.getvalue().splitlines() if ln.strip()]
    print(json.dumps(out, indent=1))
    return out


if __name__ == "__main__":
    main()
