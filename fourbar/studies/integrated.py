"""Integrated synthesis (beyond the paper): the selection conditions inside the optimization.

The paper (sections 6-8) first sweeps one coordinate, solving the program of eq 26 with
constraints 18, 21, 25, and only afterwards *selects* among the solutions by Grashof type,
transmission angle and perimeter. Here the selection conditions are smooth inequalities of the
same program, so that one multi-start SLSQP returns a mechanism that meets all of them:

- eqs 18, 21, 25 at every pose (:func:`fourbar.objective.constraint_margins`);
- crank-rocker Grashof conditions on the link lengths r (crank), c, f, g: the crank shorter than
  each other link, and ``r + l <= (sum of the other two)`` for l = c, f, g in turn (per perimeter);
- the transmission angle within ``[mu_min, mu_max]`` over the whole rotation, at the two dead
  centres ``d = |g - r|`` and ``g + r`` (as margins in cos mu);
- branch consistency: ``s (b0 - a1_j) x (b1_j - a1_j) / (|.| |.|) >= margin`` at every pose j, with
  ``a1_j = D_j a1``, ``b1_j = D_j b1`` and s the branch of the start (the sign
  :meth:`fourbar.kinematics.FourBar.crank_angles` uses);
- order (optional): from each pose to the next the crank angle of ``D_j a1`` about ``a0`` turns
  the same way (either way: a crank may be driven in both directions) by less than half a turn,
  and by less than a full turn in all.

Every constraint and the objective have exact derivatives from the generated code (eqs 18, 21,
25 via :mod:`fourbar.synthesis.kernels`; the selection conditions are derived in
:mod:`fourbar.symbolic.kinematics`); the per-start program is :mod:`fourbar.studies.integrated_program`.
Every result is re-checked independently with :class:`fourbar.kinematics.FourBar`.

The starts run in the poses' own frame and unit (:class:`fourbar.synthesis.seeds.CanonicalFrame`:
origin at their centroid, axes along their principal axes, lengths in their RMS size, the load case
converted, every number rounded to 1e-10 of its scale), so a rotation, translation or change of
length unit of the whole problem gives bitwise the same search. Without it, round-off of the
user's coordinates steered the starts: on a 6-pose set (mm) with 8 starts, moving the poses by
(1000, -500) took the worst pose error from 4.97 to 220 mm (tests/test_drive_types.py). The chosen
design is mapped back, polished on the user's own poses where it is near-exact (the rounding moved
each coordinate by up to 6e-11 of their size), and checked, measured and reported in the user's frame.
:func:`pose_error` measures how closely a mechanism actually reaches the prescribed poses, with
rigid and (via :func:`fourbar.fea.deflect`) elastic links. Units: any consistent set.
"""
from dataclasses import replace

import numpy as np

from .._progress import progress_bar
from .._validate import number, whole_number
from ..model.elastic import LoadCase
from ..model.limits import utilisation_from_margins
from ..model.kinematics import GRASHOF_SHORTEST_LINK, LINK_NAMES
from ..model.poses import choose_displacements, displacements_kind, pose_size, validate_points
from ..synthesis.seeds import CanonicalFrame, pose_frame, rank_key, seed_designs, starting_designs
from ..synthesis import kernels
from ..synthesis.arguments import check_options
from ..synthesis.objective import CONSTRAINT_NAMES
from ..synthesis.compensation import deflection_range_note
from ..synthesis.compensation_kernels import program_objective
from ..synthesis.program import DEFAULT_POSE_TOLERANCE, POLISH_RELATIVE, _compensate, near_exact  # noqa: F401
from .integrated_program import (FEASIBILITY_TOL, MU_MARGIN, Start, Task, _collinear_passed,  # noqa: F401
                                 _objective, polish_task, program_values, run_start, second_solves)
from ..synthesis.lockstep import VALUES
from .integrated_lockstep import run_starts
from .integrated_race import RACE_ITERATIONS, race_starts
from ..model.reach import PoseError, pose_error  # noqa: F401  (fourbar.integrated.pose_error)
from .integrated_result import DRIVES, IntegratedResult, loaded_pose_errors  # noqa: F401  (DRIVES: a name of this module)
from .integrated_check import PATH_SAMPLES, _Checks, _degenerate, _fallback, _verify  # noqa: F401
from ..synthesis.result import infeasible_where_reached

__all__ = ["PoseError", "IntegratedResult", "pose_error", "integrated_synthesis", "FEASIBILITY_TOL"]


def _grashof_names(grashof):
    """Names of the six Grashof margins of a type, in the order of the generated margins."""
    k = LINK_NAMES[GRASHOF_SHORTEST_LINK[grashof]]
    others = [n for n in LINK_NAMES if n != k]
    return tuple(f"grashof: {k} < {o}" for o in others) + tuple(
        f"grashof: {k} + {o} <= {' + '.join(n for n in others if n != o)}" for o in others)


#: Drive types of :func:`integrated_synthesis` (None: any type).
DRIVE_TYPES = ("crank-rocker", "double-crank", "rocker", None)
#: The programs a search for any drive type (``grashof=None``) runs, each from the same starts.
ANY_TYPE_PROGRAMS = ("crank-rocker", "double-crank", "rocker")
#: Where the chosen design misses the poses and exceeds a limit at the configurations it reaches,
#: the integrated synthesis tries this many of the next designs that pass the FourBar check, in
#: order, and reports the first that holds every limit there.
WHERE_REACHED_TRIES = 4
#: Default SLSQP bounds: this many times the poses' largest half-extent along a principal axis
#: (a square box in the principal axes, around the centroid).
BOUND_FACTOR = 5.0


def _bounds(bounds):
    """The user's bounds as an (8, 2) array, or None."""
    if bounds is None:
        return None
    try:
        b = np.asarray(bounds, float)
    except (TypeError, ValueError):
        raise ValueError(f"bounds must be 8 (low, high) pairs of numbers, got {bounds!r}") from None
    if b.shape != (8, 2) or not np.all(np.isfinite(b)) or np.any(b[:, 0] >= b[:, 1]):
        raise ValueError(f"bounds must be 8 finite (low, high) pairs with low < high, got {bounds!r}")
    return b


def _frame(pts, b):
    """(centre (8,), rotation (8, 8), length L, bounds in z or None): the nondimensional variables
    of the per-start program (:mod:`fourbar.studies.integrated_program`); ``b``: `_bounds`."""
    centre, axes, spread, size = pose_frame(pts)
    c8 = np.tile(centre, 4)
    if b is not None:
        zb = (b - c8[:, None]) / size
        return c8, np.eye(8), size, tuple(map(tuple, zb))
    rot = np.kron(np.eye(4), axes)
    half = BOUND_FACTOR * spread.max() / size
    return c8, rot, size, tuple((-half, half) for _ in range(8))


def _starts(pts, D, n_starts, seed, bounds):
    """Seeded starts (:func:`fourbar.synthesis.seeds.seed_designs`): up to a quarter exact dyad
    pairs (best objective first), the rest space-filling; inside ``bounds`` when given."""
    X, n_exact = starting_designs(seed_designs(pts, n_space=2 * n_starts, seed=seed, displacements=D), n_starts)
    if bounds is not None:
        b = np.asarray(bounds, float)
        X = np.clip(X, b[:, 0], b[:, 1])
    return X, n_exact


def _run_all(tasks, executor, progress, what, checks):
    """(The `Run` of every task, the number of second solves skipped): whole starts mapped by the
    executor, else all in lock-step (:func:`fourbar.studies.integrated_lockstep.run_starts`); first
    every start's first solve, then the second solves still worth running
    (:func:`fourbar.studies.integrated_phases.second_solves`), in the same way (in lock-step most
    of them have run beside the first solves already: `SecondSolveBar`); a progress bar over the
    finished solves."""
    bar = progress_bar(len(tasks), progress, what, unit="solve")
    tick = None if bar is None else (lambda: bar.update(1))

    def run(batch):
        if bar is not None and bar.n + len(batch) > bar.total:      # more solves: the bar's end moves
            n = bar.n                                                # (reset: the notebook widget's too)
            bar.reset(total=n + len(batch))
            bar.update(n)
        if executor is None:
            return run_starts(batch, on_done=tick)
        out = []
        for r in executor.map(run_start, batch):
            out.append(r)
            if tick:
                tick()
        return out
    try:
        first = [replace(t, second_solve=False, race=RACE_ITERATIONS) for t in tasks]
        runs, done = run_starts(first, on_done=tick, passes=checks.passes) if executor is None else \
            (race_starts(first, run), {})
        second = []
        for k, t in second_solves(tasks, runs, checks.passes):
            if k in done:                      # run beside the first solves (lock-step): the same solve
                runs[k] = done[k]
            else:
                second.append((k, t))
        for (k, _), r in zip(second, run([t for _, t in second])):
            runs[k] = r
        return runs, sum(r.needs_second for r in runs)
    finally:
        if bar is not None:
            bar.close()


def integrated_synthesis(points, load_case, grashof="crank-rocker", mu_min=40.0, mu_max=140.0, n_starts=64,
                         seed=0, bounds=None, executor=None, order=True, margin=1e-3, displacements="auto",
                         options=None, pose_tolerance=None, progress=None, compensate_deflection=False,
                         min_link=None):
    """Multi-start synthesis with the selection conditions as constraints (module notes).

    Parameters
    ----------
    points : array_like, shape (N, 3, 2)
        Prescribed coupler points p, q, r of each pose (N >= 3).
    load_case : fourbar.LoadCase or None
        Load and limits of eqs 18, 21, 25; None: rigid links, no elastic constraints.
    grashof : {"crank-rocker", "double-crank", "rocker", None (or "any")}
        Drive type. "crank-rocker" (the paper's) and "double-crank" (drag link): Grashof type
        required, transmission angle limited over the crank's whole turn. "rocker": the input
        link rocks through the poses (a double-rocker, a non-Grashof linkage, or any linkage
        driven over part of a turn): the transmission angle is limited over the motion used,
        from the first pose through the poses in order to the last, and the mechanism must not
        pass a toggle or change circuit on the way. None: any type: the crank-rocker, double-crank
        and rocker programs, each from the same starts (:data:`ANY_TYPE_PROGRAMS`; about twice
        the time of one type in lock-step), and the best defect-free mechanism of all of them; so
        it is never worse than a search limited to one type with the same starts. The result's
        ``grashof_type`` and ``drive`` say what it is, its message which program found it, and
        ``n_starts`` counts the starts of all three programs.
    mu_min, mu_max : float
        Transmission-angle limits (deg).
    n_starts : int
        Number of starts: exact dyad pairs and a Latin hypercube in a box aligned with the poses'
        principal axes (:mod:`fourbar.synthesis.seeds`), deduplicated, never degenerate.
    seed : int
        Seed of the Latin hypercube.
    bounds : array_like (8, 2), optional
        Bounds of the design coordinates (user's axes). Default: the poses' centroid +- 5 times
        their largest half-extent, along their principal axes (rotates and scales with the problem).
    executor : concurrent.futures.Executor-like, optional
        Its ``.map`` runs the starts (a ProcessPoolExecutor, or a ``dask.distributed``
        ``Client.get_executor()``): one map for their first solves as probes of the race
        (:mod:`fourbar.studies.integrated_race`: at their 30th SLSQP iteration the worse half of
        those still running stop), one for the winners again to their end, one for the second
        solves worth running (with the order margins, :func:`fourbar.studies.integrated_phases.second_solves`).
        Default: all the starts in lock-step in this process (one vectorized evaluation of the program per
        SLSQP step for all of them; the same answer, :func:`fourbar.studies.integrated_lockstep.run_starts`).
    order : bool
        Also constrain the order of the poses along the input's motion and require no order defect.
    margin : float
        Margin of the Grashof (relative to the perimeter) and branch (sine) inequalities.
    displacements : {"auto", "affine", "rigid"}
        As in :func:`fourbar.synthesize`: eq 3, the rigid fits, or eq 3 for exact data and the
        rigid fits for rounded data.
    options : dict, optional
        SLSQP options, default ``{"maxiter": 300, "ftol": 1e-12}``.
    pose_tolerance : float, optional
        ``reached`` is True when the worst pose error is at most this (poses' unit); default
        1e-3 of :func:`fourbar.model.poses.pose_size`.
    progress : bool, optional
        A progress bar (tqdm) over the starts, shown after a second; False: none.
    compensate_deflection : bool
        As in :func:`fourbar.synthesize`: objective 26 on the links deflected by the load (needs a
        load case); the selection conditions stay on the design vector's links.
    min_link : float, optional
        The shortest link length allowed (the poses' unit), e.g. what can be built: a constraint
        ``(L - min_link) / perimeter >= 0`` on crank, coupler, follower and ground, re-checked on
        the FourBar. Default: none (only a degenerate link, under 1 % of the poses' size, is refused).

    Returns
    -------
    IntegratedResult
        The feasible start with the smallest eq 26 that passes the independent FourBar check
        (on a near-exact problem polished by a last SLSQP run with ``ftol=0``,
        :data:`POLISH_RELATIVE`), with its pose error; if it misses the poses and exceeds a limit
        at the configurations it reaches, the next such design (of :data:`WHERE_REACHED_TRIES`
        distinct ones) that holds every limit there, the message saying so (the second solves
        left out below the first design are not revisited for it). ``success``: the
        constraints hold and the check passes, and where the poses are missed the limits hold at
        the configurations the mechanism reaches too; ``reached``: the poses are reached within
        ``pose_tolerance``; a miss is stated in the message with its number.
    """
    pts = validate_points(points, "points", min_poses=3, distinct=True)
    if load_case is not None and not isinstance(load_case, LoadCase):
        raise ValueError(f"load_case must be a fourbar.LoadCase or None, got {type(load_case).__name__}")
    if not (grashof is None or (isinstance(grashof, str) and grashof in DRIVE_TYPES + ("any",))):
        raise ValueError(f"grashof must be one of {list(DRIVE_TYPES)} (or 'any', as None), got {grashof!r}")
    grashof = None if grashof == "any" else grashof
    programs = ANY_TYPE_PROGRAMS if grashof is None else (grashof,)
    mu_min, mu_max = number(mu_min, "mu_min"), number(mu_max, "mu_max")
    if not 0.0 <= mu_min < mu_max <= 180.0:
        raise ValueError(f"need 0 <= mu_min < mu_max <= 180 (degrees), got mu_min={mu_min!r}, mu_max={mu_max!r}")
    n_starts = whole_number(n_starts, "n_starts", 1)
    seed = whole_number(seed, "seed")
    for name, flag in (("order", order), ("progress", progress)):
        if not (isinstance(flag, (bool, np.bool_)) or (name == "progress" and flag is None)):
            raise ValueError(f"{name} must be True or False{' (or None)' if name == 'progress' else ''}, got {flag!r}")
    margin = number(margin, "margin")
    if not 0.0 <= margin < 1.0:
        raise ValueError(f"margin must be in [0, 1), got {margin!r}")
    check_options(options, "SLSQP")
    opts = {"maxiter": 300, "ftol": 1e-12, **(options or {})}
    if executor is not None and not hasattr(executor, "map"):
        raise ValueError(f"executor must have a .map method (concurrent.futures.Executor), got {type(executor).__name__}")
    tol = None if pose_tolerance is None else number(pose_tolerance, "pose_tolerance", positive=True)
    min_link = 0.0 if min_link is None else number(min_link, "min_link")
    if not min_link >= 0.0:
        raise ValueError(f"min_link must be a length >= 0 (the poses' unit; None or 0: no limit), got {min_link!r}")
    compensate = _compensate(compensate_deflection, load_case)
    D_user, d_note = choose_displacements(pts, displacements)
    # the search runs in the poses' own frame and unit (seeds.CanonicalFrame), the report in the user's
    user_bounds = _bounds(bounds)
    frame = CanonicalFrame.of(pts, principal_axes=user_bounds is None)
    P, lc = frame.points(pts), frame.load_case(load_case)
    D = choose_displacements(P, displacements_kind(d_note))[0]
    b = None if user_bounds is None else frame.bounds(user_bounds)
    # in that frame the design coordinates are the variables (origin at the centroid, the principal
    # axes, the poses' size 1): the box of `_frame` about the origin, or the user's bounds converted
    length = 1.0
    xbounds = _frame(P, None)[3] if b is None else tuple(map(tuple, b))
    starts, n_exact = _starts(P, D, n_starts, seed, b)
    tasks = [Task(P, D, lc, x0, xbounds, program, (mu_min, mu_max), margin, length, bool(order), opts,
                  compensate=compensate, min_link=min_link / frame.size) for program in programs for x0 in starts]
    checks = _Checks()
    runs, skipped = _run_all(tasks, executor, progress, f"integrated synthesis ({', '.join(programs)})", checks)
    raced = sum(r.raced_out for r in runs)
    feasible = sorted((k for k, r in enumerate(runs) if r.feasible),   # exact solutions tie: the more compact
                      key=lambda k: rank_key(runs[k].objective, runs[k].x, length))      # first (rank_key)
    objs = np.array([runs[k].objective for k in feasible]) * frame.size ** 4              # in the user's unit
    fallback, by = _fallback(runs, tasks)

    def checked(k):
        return (checks.of(tasks[k], runs[k])[0], runs[k].x, checks.of(tasks[k], runs[k])[1])

    rejected, check = 0, None
    for k in feasible or fallback:       # the best feasible start that also passes the FourBar check
        prob, x, check = checked(k)
        if not check.failed:
            break
        rejected += 1
    if feasible and rejected == len(feasible):      # none passed: report the best feasible one
        k = feasible[0]
        prob, x, check = checked(k)
    each = f"{len(starts)} for each of the programs {', '.join(programs)}" if len(programs) > 1 else ""
    seeded = f"{n_exact} seeded from exact dyads" + (" per program" if each else "")
    msg = (f"{len(feasible)} of {len(runs)} starts feasible ({seeded}{', ' * bool(each)}{each})"
           if feasible else f"no feasible start among {len(runs)}{f' ({each})' if each else ''}; reporting the start "
           f"with {by}")
    if skipped:
        msg += (f"; {skipped} start{'s' * (skipped > 1)} missed the order margins and {'were' if skipped > 1 else 'was'} "
                "not solved again with the order margins: without them already no better than the best feasible design "
                "that passes the FourBar check (counted as not feasible)")
    if raced:
        msg += (f"; {raced} start{'s' * (raced > 1)} stopped at SLSQP iteration {RACE_ITERATIONS} by the race (the "
                "worse half of those still running then, of each program)")
    if feasible and rejected == len(feasible):
        msg += f"; all failed the FourBar check, the best with: {', '.join(check.failed)}"
    elif feasible and rejected:
        msg += f"; the {rejected} best failed the FourBar check (e.g. an order defect of the best-fit crank angles)"

    def report(k, x, note=""):
        """The result of start k's design x, measured, checked and reported in the user's frame and
        unit, against the user's poses."""
        ok = runs[k].feasible
        x = frame.design(x)
        if user_bounds is not None:           # the frame's rounding of the bounds: within the user's own
            x = np.clip(x, user_bounds[:, 0], user_bounds[:, 1])
        centre, rotation, length_u, zbounds = _frame(pts, user_bounds)
        user = replace(tasks[k], points=pts, D=D_user, load_case=load_case, centre=centre, rotation=rotation,
                       length=length_u, bounds=zbounds, signs=(runs[k].branch, runs[k].order), min_link=min_link)
        prob = Start(user)
        check = _verify(prob, x, grashof)
        with np.errstate(all="ignore"):          # the margins on the user's own poses decide (not the frame's)
            ok = ok and bool(np.all(program_values(x, user, runs[k].branch, runs[k].order, VALUES)[1] >= -FEASIBILITY_TOL))
        if runs[k].feasible and not ok and not check.failed:
            # feasible in the poses' frame, a margin missed on the user's own poses (the frame's rounding
            # moved a design that lies on a constraint): solved again there, from it, its signs held
            again = run_start(replace(user, x0=x, race=0))
            check_a = _verify(prob, again.x, grashof) if again.feasible else None
            if check_a is not None and not check_a.failed:
                x, ok, check = again.x, True, check_a
                note += "; solved again on the given poses (a margin missed there by the rounding of their frame)"
        if ok and not check.failed and near_exact(opts["ftol"], runs[k].objective / length ** 4):
            # near-exact: polished on the user's own poses (the frame's rounding moved them by ~1e-10)
            polished = run_start(polish_task(user, replace(runs[k], x=x)))
            check_p = _verify(prob, polished.x, grashof) if polished.feasible and \
                polished.objective <= _objective(x, user, 0) else None
            if check_p is not None and not check_p.failed:
                x, check = polished.x, check_p
        text = msg + note + (f"; the reported design is from the {tasks[k].grashof} program" if each else "")
        return _finish(prob, x, ok, len(runs), len(feasible), objs, text, check, tol, d_note)

    res = report(k, x)
    if res.constraints_hold and not res.success and k in feasible:
        # it misses the poses and, where it actually is, exceeds a limit: the next designs that pass
        # the check, in order, may hold them (WHERE_REACHED_TRIES of them)
        tried, later = [runs[k].x], []
        for j in feasible[feasible.index(k) + 1:]:   # other designs (many starts end at one: 1e-4 of the size apart)
            if len(later) < WHERE_REACHED_TRIES and not checked(j)[2].failed and \
                    min(np.max(np.abs(runs[j].x - t)) for t in tried) > 1e-4:
                tried.append(runs[j].x)
                later.append(j)
        why = infeasible_where_reached(res.pose_error, load_case, res.reached).replace("not feasible where the mechanism "
                                                                                       "is: ", "")
        first = (f"; the best design that passes the FourBar check (eq 26 = {res.objective:.4g}, from the "
                 f"{tasks[k].grashof} program) misses the poses and exceeds a limit where it is ({why})")
        for n, j in enumerate(later, 1):
            alt = report(j, runs[j].x, first + (f", and so do the {n - 1} next" if n > 1 else "") + "; reporting the next")
            if alt.success:
                return alt
            if not alt.constraints_hold:        # failed otherwise on the user's own poses: no "next" to count
                break
    return res


def _finish(prob, x, ok, n, n_feas, objs, msg, check, pose_tolerance, displacements):
    """Named margins and the pose error of the chosen design, with its FourBar check."""
    t = prob.task
    N = len(t.points)
    margins = {}
    if t.load_case is not None:
        m = kernels.constraint_margins(x, t.D, prob.q, t.load_case)
        margins.update({name: m[:, i] for i, name in enumerate(CONSTRAINT_NAMES)})
    e = prob.margins(x)
    if e.grashof is not None:
        margins.update(dict(zip(_grashof_names(t.grashof), e.grashof[0])))
        margins["transmission: mu >= mu_min"], margins["transmission: mu <= mu_max"] = e.transmission[0]
    else:
        tr = e.transmission[0]
        margins["transmission at the poses: mu >= mu_min"] = tr[:2 * N:2]
        margins["transmission at the poses: mu <= mu_max"] = tr[1:2 * N:2]
        margins["transmission where the crank passes the ground line: mu >= mu_min"] = tr[2 * N]
        margins["transmission where the crank passes the ground line: mu <= mu_max"] = tr[2 * N + 1]
    margins["branch"] = e.branch[0]
    if e.links is not None:
        margins.update({f"link: {name} >= min_link": v for name, v in zip(LINK_NAMES, e.links[0])})
    if e.order_step is not None:
        margins["order: step"], margins["order: total < one turn"] = e.order_step[0], e.order_total[0][0]
    mech = {k: x[2 * i:2 * i + 2].copy() for i, k in enumerate(("a0", "a1", "b0", "b1"))}
    if not ok:        # name what the reported design violates (eqs 18, 21, 25 per pose, then the rest)
        bad = []
        for name, val in margins.items():
            v = np.atleast_1d(np.asarray(val, float))
            worst = np.where(np.isfinite(v), v, -np.inf)
            if worst.min() < -FEASIBILITY_TOL:
                where = f" at pose(s) {(np.flatnonzero(worst < -FEASIBILITY_TOL) + 1).tolist()}" if v.size == N else ""
                if name in CONSTRAINT_NAMES:
                    u = utilisation_from_margins(m)[:, CONSTRAINT_NAMES.index(name)]
                    bad.append(f"{name}{where} (utilisation up to {np.nanmax(u):.3g})")
                else:
                    bad.append(f"{name}{where} (worst margin {worst.min():.3g})")
        if bad:
            msg = f"{msg}; violated: " + "; ".join(bad)
    if check.failed and ok:
        msg += "; independent check failed: " + ", ".join(check.failed)
    perr, loaded = (None, None) if check.fourbar is None else loaded_pose_errors(check.fourbar, x, t.points,
                                                                              t.load_case, t.compensate)
    tol = pose_tolerance if pose_tolerance is not None else DEFAULT_POSE_TOLERANCE * pose_size(t.points)
    worst = float("inf") if perr is None else perr.worst
    rot = float("nan") if perr is None or not np.any(np.isfinite(perr.rotation_error)) else \
        float(np.nanmax(np.abs(perr.rotation_error)))
    reached = bool((worst if not t.compensate else loaded.worst_elastic if loaded else np.inf) <= tol)
    if not reached:
        why = f" ({perr.note})" if perr is not None and perr.note and not np.isfinite(worst) else ""
        msg += (f"; the poses are missed: worst pose error {worst:.4g}{why}, rotation {rot:.3g} deg, above the pose "
                f"tolerance {tol:.3g}")
    why = "" if t.compensate or not (ok and not check.failed) else infeasible_where_reached(perr, t.load_case, reached)
    if why:
        msg += f"; {why}"
    with np.errstate(all="ignore"):
        fun = float(program_objective(x, t.D, prob.q, t.load_case, t.compensate)[0])
        note = deflection_range_note(x, t.D, prob.q, t.load_case) if t.compensate and np.all(np.isfinite(x)) else ""
    if not np.isfinite(fun):
        fun = float("inf")
        msg += (f"; the {'deflection-compensated ' if t.compensate else ''}objective 26 cannot be evaluated at this "
                "design (inf): the load locks it up or deflects it beyond the linear model")
    if note:
        msg += f"; {note}"
    holds = bool(ok and not check.failed and not note)
    return IntegratedResult(mech, x, fun, margins, bool(holds and not why), n,
                            n_feas, check.grashof_type, check.transmission_range, check.branch_defect,
                            check.order_defect, perr, msg, objs, pose_tolerance=tol, reached=reached,
                            worst_pose_error=worst, worst_rotation_error=rot, drive=check.drive,
                            displacements=displacements, compensated=t.compensate, loaded_pose_error=loaded,
                            constraints_hold=holds)
