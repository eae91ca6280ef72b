"""N-pose motion generation with elasticity constraints: the non-linear program of section 6.

Minimize objective 26 (the squared constant-length residuals of eqs 1 and 2 summed over the
poses) subject to the torque (eq 18), buckling (eq 21) and crank-deflection (eq 25) constraints
at every pose, by sequential quadratic programming (SQP; scipy's SLSQP, as the paper's Mathcad
solver).

Every formula comes from :mod:`fourbar.synthesis.kernels` (generated code with exact gradients
and Jacobians); this module validates the input and assembles the program of each solve, whose
scaled callbacks and checked answer (limits as utilisation = value / limit) are
:mod:`fourbar.synthesis.scaled`. The sweep of one coordinate (the paper's Fig. 5) is
:mod:`fourbar.synthesis.sweep`; its lock-step evaluation of many solves at once is
:mod:`fourbar.synthesis.lockstep`. Units: any consistent set (the paper: in, lbf, psi, in-lbf).
"""
import dataclasses

import numpy as np

from .._validate import number, whole_number
from ..model.elastic import LoadCase
from ..model.poses import DISPLACEMENTS, choose_displacements, displacements_kind, validate_points
from .arguments import COORDINATES, _bounds, _coordinate_index, _held_coordinates, _start_vector, check_options  # noqa: F401
from .result import SynthesisResult
from .scaled import (DEFAULT_POSE_TOLERANCE, DEGENERATE_LINK, FEASIBILITY_TOL, _ScaledProgram,  # noqa: F401
                     run_programs)

__all__ = ["COORDINATES", "FEASIBILITY_TOL", "DEFAULT_POSE_TOLERANCE", "DEFAULT_STARTS", "SynthesisResult",
           "synthesize"]

#: Seeded starts that :func:`synthesize` runs when no x0 is given.
DEFAULT_STARTS = 8
_METHODS = {m.lower(): m for m in ("SLSQP", "trust-constr", "COBYLA", "COBYQA", "L-BFGS-B", "BFGS",
                                   "TNC", "CG", "Nelder-Mead", "Powell")}
_CONSTRAINED = {"SLSQP", "trust-constr", "COBYLA", "COBYQA"}
_DEFAULT_OPTIONS = {"SLSQP": {"maxiter": 200, "ftol": 1e-12}}
#: The chosen start of a multistart run in the poses' own frame (:func:`synthesize`,
#: :func:`fourbar.integrated_synthesis`) is polished on the user's poses by a last
#: SLSQP run with ``ftol=0`` when ``ftol`` (absolute, on
#: objective 26 / L^4) is more than this fraction of its objective: an exact or near-exact problem,
#: where the first stop leaves the design far from what the arithmetic allows (planted problems:
#: objective 26 from ~1e-20 to ~1e-21 length^4, pose error ~1e-13). Above it (at most 1e-8 relative
#: left to gain) the polish did not help on any problem of benchmarks/problems or the paper's
#: example: it was rejected (ending higher: 1e-10 relative on the paper, and on the surgical
#: problem 2e10 times the objective, at another point) or 1e-12 lower, for 0.05-0.25 s.
POLISH_RELATIVE = 1e-8
#: The SLSQP options of that last run (on top of the run's own).
POLISH_OPTIONS = {"ftol": 0.0, "maxiter": 100}


def near_exact(ftol, relative_objective):
    """Whether a multistart's chosen design gets the polish (:data:`POLISH_RELATIVE`): SLSQP's
    ``ftol`` (absolute, on objective 26 / L^4) above that fraction of ``relative_objective``
    (objective 26 / L^4 of the design). The one rule of :func:`synthesize` and
    :func:`fourbar.integrated_synthesis`."""
    return ftol > POLISH_RELATIVE * relative_objective


def _prepare(points, load_case=None, x0=None, bounds=None, fixed=None, method="SLSQP", jac="exact",
            options=None, displacements="auto", compensate_deflection=False):
    """Validate :func:`synthesize`'s arguments and build the scaled program of the solve."""
    pts = validate_points(points, "points", min_poses=2, distinct=True)
    if load_case is not None and not isinstance(load_case, LoadCase):
        raise ValueError(f"load_case must be a fourbar.LoadCase or None, got {type(load_case).__name__}")
    if not isinstance(displacements, str) or displacements not in DISPLACEMENTS:
        raise ValueError(f"displacements must be one of {list(DISPLACEMENTS)}, got {displacements!r}")
    if jac not in ("exact", "fd"):
        raise ValueError(f"jac must be 'exact' (generated derivatives) or 'fd' (scipy finite differences), got {jac!r}")
    meth = _METHODS.get(str(method).lower()) if isinstance(method, str) else None
    if meth is None:
        raise ValueError(f"method must be one of {sorted(_METHODS.values())}, got {method!r}")
    if load_case is not None and meth not in _CONSTRAINED:
        raise ValueError(f"method {meth!r} cannot handle constraints 18, 21, 25; use one of {sorted(_CONSTRAINED)}")
    check_options(options, meth)
    held = _held_coordinates(fixed)
    x0 = _start_vector(x0)
    for i, v in held.items():
        x0[i] = v
    free = np.array([i for i in range(8) if i not in held])
    D, note = choose_displacements(pts, displacements)
    opts = {**_DEFAULT_OPTIONS.get(meth, {}), **(options or {})}
    prog = _ScaledProgram(pts, D, load_case, x0, free, _bounds(bounds, free), meth, jac, opts)
    prog.displacements = note
    prog.compensate = _compensate(compensate_deflection, load_case)
    return prog


def _compensate(value, load_case):
    if not isinstance(value, (bool, np.bool_)):
        raise ValueError(f"compensate_deflection must be True or False, got {value!r}")
    if value and load_case is None:
        raise ValueError("compensate_deflection=True needs a load_case (the force and the sections that deflect "
                         "the links); give a fourbar.LoadCase or use compensate_deflection=False")
    return bool(value)


def synthesize(points, load_case=None, x0=None, bounds=None, fixed=None, method="SLSQP", jac="exact",
               options=None, displacements="auto", pose_tolerance=None, n_starts=DEFAULT_STARTS, seed=0,
               compensate_deflection=False):
    """Synthesize a four-bar motion generator for N prescribed poses (section 6).

    Minimizes objective 26, ``f(X) = sum_j g_a,j^2 + g_b,j^2`` (eqs 1, 2), subject to the torque
    (eq 18), buckling (eq 21) and crank-deflection (eq 25) constraints at every pose j = 1..N,
    by SQP (scipy's SLSQP, the paper's method). The constraints are the dimensionless margins of
    :func:`fourbar.constraint_margins` with the load at ``q_j = points[j, 1]``; eq 21 acts in
    compression only (a follower in tension gets a margin >= 1, it cannot buckle). Euler's
    eq 19 is used, or Johnson's formula for short followers when the load case has a
    ``yield_strength`` (see :func:`fourbar.constraint_margins`).

    Parameters
    ----------
    points : array_like, shape (N, 3, 2)
        Coupler points p, q, r of each pose. N >= 3 for a useful answer (the paper uses 8; exact
        solutions exist for N <= 5). N = 2 is accepted but under-determined: a whole family of
        designs reaches objective 0.
    load_case : fourbar.LoadCase, optional
        Force at q and the limits of eqs 18, 21, 25. None: rigid synthesis, no constraints.
    x0 : mechanism, optional
        Initial guess in any form of :func:`fourbar.model.mechanism.design_vector` (a FourBar, a
        dict a0..b1, four pivots (4, 2) or ``(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y)``). Default:
        ``n_starts`` seeds of :func:`fourbar.synthesis.seeds.seed_designs` (up to a quarter pairs of
        exact Burmester dyads of 5-pose subsets, the best first, the rest a Latin hypercube in a
        box aligned with the poses' principal axes: :func:`fourbar.synthesis.seeds.starting_designs`,
        as the integrated synthesis; never a degenerate design), solved in lock-step in the poses'
        own frame and unit (with ``bounds`` or ``fixed``, in the user's axes: that frame's origin
        and unit only), then solved again on the user's poses from the best feasible,
        non-degenerate answer, which is returned.
    bounds : sequence of 8 (low, high) pairs, optional
        None = unbounded; the bounds of fixed coordinates are ignored.
    fixed : dict, optional
        ``{coordinate name or index: value}``, e.g. ``{"a0x": -1.0}``: held at value, not optimized.
    method : str
        "SLSQP" (default); "trust-constr", "COBYLA", "COBYQA" also handle the constraints;
        unconstrained scipy methods are allowed for a rigid synthesis.
    jac : {"exact", "fd"}
        "exact": the generated gradient of eq 26 and Jacobian of the margins; "fd": scipy's
        finite differences (for comparison).
    options : dict, optional
        scipy solver options; SLSQP defaults to ``{"maxiter": 200, "ftol": 1e-12}``.
    displacements : {"auto", "affine", "rigid"}
        "affine": ``D_j = P_j inv(P_1)`` (eq 3); "rigid": least-squares rigid fits
        (:func:`fourbar.rigid_displacements`); "auto" (default): eq 3 for exactly rigid data, the
        rigid fits for rounded data (the result's ``displacements`` says which). A mirrored or
        scaled pose raises ValueError (:func:`fourbar.model.poses.choose_displacements`).
    pose_tolerance : float, optional
        The result's ``reached`` is True when the mechanism's worst pose error is at most this
        (poses' unit); default :data:`DEFAULT_POSE_TOLERANCE` times :func:`fourbar.model.poses.pose_size`.
    n_starts : int
        Seeded starts without x0.
    seed : int
        Seed of the space-filling starts.
    compensate_deflection : bool
        True (needs a load case): design the unloaded mechanism so that the coupler *deflected*
        by the load (eqs 4-8, revolute joints, rigid coupler) reaches the poses: eqs 1, 2 and 26
        on the deflected links (:mod:`fourbar.symbolic.compensation`), with its exact gradient.
        ``x`` (and ``a1``, ``b1``, the record's "mechanism") then places the coupler's pivots in
        the loaded first pose: it is *not* the mechanism to build, the result's ``unloaded`` is
        (its record's "unloaded_mechanism"), and ``loaded_pose_error`` says what it reaches
        loaded. The linear model holds for small deflections: where a link deflects by more than
        :data:`fourbar.synthesis.compensation.SMALL_DEFLECTION` (5 %) of its length the result is
        no success, and its message says so with the number.

    Returns
    -------
    SynthesisResult
        ``success`` is True only when scipy succeeded, every margin >= -1e-8 and no link is
        degenerate: the constraints hold (``constraints_hold``); and, when the poses are missed (the
        mechanism then sits elsewhere than at the synthesis configurations), the limits hold at the
        configurations it reaches too (:func:`fourbar.synthesis.result.infeasible_where_reached`;
        without ``x0``: the best seeded start's, solved again on the user's poses, whose ``nit``
        and ``nfev`` are that last solve's; not for a compensated design, judged loaded).
        ``reached`` says whether the mechanism reaches the poses (``worst_pose_error``,
        ``worst_rotation_error`` in degrees); a design that meets the constraints but misses the
        poses says so in its message, with the number. Limits no
        design can meet (e.g. a tiny tau_max) give success=False and a message naming the limit,
        its poses and its utilisation.

    Notes
    -----
    The program is solved in nondimensional variables ``z = (x - c) / L``, with ``c`` the centroid
    of the pose points and ``L`` their RMS distance from it, and objective 26 (units length^4) as
    ``f / L^4``; the margins are already dimensionless. So ``ftol`` is a relative accuracy, and the
    design does not depend on the length unit or on the placement of the frame (to solver
    tolerance).
    A lock-up configuration (a1, b1, b0 collinear) makes the margins non-finite: the solver sees
    a large violation there and a final design in lock-up is reported infeasible.

    Raises
    ------
    ValueError
        For bad input (fewer than 2 poses, non-finite or collinear points, a repeated pose, wrong
        x0 shape, bad bounds, fixed, method, jac, options or displacements; numbers given as text,
        booleans or None), naming the argument.
    """
    tol = _pose_tolerance(pose_tolerance)
    n = whole_number(n_starts, "n_starts", 1)
    seed = whole_number(seed, "seed")
    if x0 is not None:
        prog = _prepare(points, load_case, x0, bounds, fixed, method, jac, options, displacements,
                        compensate_deflection)
        prog.pose_tolerance = tol
        return _with_reach(prog.solve())
    first, progs, n_exact, frame = _seeded_programs(points, load_case, bounds, fixed, method, jac, options,
                                                    displacements, compensate_deflection, tol, n, seed)
    results = run_programs(progs) if len(progs) > 1 else [progs[0].solve()]
    # feasible first, then those whose mechanism reaches the poses (a dyad pair driven from the wrong
    # side may need to pass a toggle: same objective, poses missed), then the smallest objective; of
    # compensated designs the smallest loaded pose error (what they are judged by: several near-exact
    # solutions differ there by the linear model's second-order remainder, which the objective omits).
    # Exact solutions tie on the objective (`ranking_objective`: their round-off would decide, and
    # differ with the unit and the frame; 4 poses have a continuum of them): of those the smaller
    # pose error (to 1e-9 of the size), then the smaller perimeter
    from .seeds import rank_key, pose_frame
    size = pose_frame(progs[0].pts)[3]

    def rank(k):
        r = results[k]
        reached = r.success and r.reached
        if r.compensated:
            return (not r.success, not reached, r.worst_loaded_pose_error)
        return (not r.success, not reached, *rank_key(r.fun, r.x, size, r.worst_pose_error if r.success else None))
    best = min(range(len(results)), key=rank)
    res = results[best]
    if frame is not None:          # the best, solved again on the user's own poses, in the user's frame
        polish = first.method == "SLSQP" and res.success and \
            near_exact(first.options.get("ftol", 1e-6), res.fun / res.objective_scale)
        res = first.with_start(frame.design(res.x)).solve()
        if polish:                 # the frame's rounding moved the poses by ~1e-10: polished with ftol 0
            polish = first.with_start(res.x)
            polish.options = {**first.options, **POLISH_OPTIONS}
            p = polish.solve()
            if p.fun < res.fun and np.all(p.margins >= -FEASIBILITY_TOL) and "degenerate design" not in p.message:
                res = first.with_start(p.x).solve()
    res = dataclasses.replace(res, n_starts=len(results), message=(
        f"best of {len(results)} seeded starts ({n_exact} from exact dyads; "
        f"{sum(r.success for r in results)} feasible): {res.message}"))
    return _with_reach(res)


def _seeded_programs(points, load_case, bounds, fixed, method, jac, options, displacements, compensate, tol, n,
                     seed):
    """The programs of :func:`synthesize`'s seeded starts: ``(first, programs, n_exact, frame)``.
    ``first`` validates every argument (the user's frame). The starts run in the poses' own frame
    and unit (:class:`fourbar.synthesis.seeds.CanonicalFrame`, ``frame``), so that the search does
    not depend on the user's frame or unit, and the best is solved again from there on the user's
    own poses (with the user's bounds and held coordinates). With bounds or held coordinates, which
    are in the user's axes, that frame keeps the user's axes: its origin and unit are the poses'
    (so the search does not depend on a translation or a change of unit of the whole problem)."""
    from .seeds import CanonicalFrame, seed_designs, starting_designs
    first = _prepare(points, load_case, np.zeros(8) + np.arange(8), bounds, fixed, method, jac, options,
                     displacements, compensate)   # validates every argument once
    first.pose_tolerance = tol
    if bounds is None and fixed is None:
        frame, b, held = CanonicalFrame.of(first.pts), None, None
    else:             # bounds and held coordinates are in the user's axes: the poses' own origin and unit only
        frame = CanonicalFrame.of(first.pts, principal_axes=False)
        b = None if bounds is None else frame.bounds(np.array(_bounds(bounds, range(8)), float))
        held = frame.held(_held_coordinates(fixed))
    search = _prepare(frame.points(first.pts), frame.load_case(first.lc), np.zeros(8) + np.arange(8), b, held,
                      method, jac, options, displacements_kind(first.displacements), compensate)
    search.pose_tolerance = None if tol is None else tol / frame.size
    seeds = seed_designs(search.pts, n_space=max(2 * n, 8), seed=seed, displacements=search.D)
    starts, n_exact = starting_designs(seeds, n)
    if search.bounds is not None:
        lo = np.full(8, -np.inf)
        hi = np.full(8, np.inf)
        lo[search.free], hi[search.free] = (search.full([b[i] for b in search.bounds]) for i in (0, 1))
        starts = np.clip(starts, lo, hi)
    progs = [search.with_start(x) for x in starts]                    # the held coordinates written in
    for prog in progs:
        prog.pose_tolerance = search.pose_tolerance
    return first, progs, n_exact, frame


def _pose_tolerance(value):
    return None if value is None else number(value, "pose_tolerance", positive=True)


def _with_reach(res):
    """The result, its message stating the pose error when the poses are missed (and, for a compensated
    design, no success where the linear deflection model is outside its range)."""
    if res.compensated and np.all(np.isfinite(res.x)):
        from .compensation import deflection_range_note
        note = deflection_range_note(res.x, res.D, res.points[:, 1], res.load_case)
        if note:
            res = dataclasses.replace(res, success=False, constraints_hold=False, message=f"{res.message}; {note}")
    if res.reached or not np.all(np.isfinite(res.x)):
        return res
    if res.success and not res.compensated:
        from .result import infeasible_where_reached
        why = infeasible_where_reached(res.pose_error, res.load_case, res.reached)
        if why:
            res = dataclasses.replace(res, success=False, message=f"{res.message}; {why}")
    if res.compensated:          # a compensated design is judged loaded
        pe = res.loaded_pose_error
        where = "" if pe is None or pe.elastic_max_distance is None else \
            f" (pose {int(np.argmax(pe.elastic_max_distance)) + 1})"
        return dataclasses.replace(res, message=(
            f"{res.message}; the poses are missed loaded: worst loaded pose error {res.worst_loaded_pose_error:.4g}"
            f"{where}, above the pose tolerance {res.pose_tolerance:.3g}"))
    pe = res.pose_error
    where = "" if pe is None else f" (pose {int(np.argmax(pe.max_distance)) + 1})"
    why = f" ({pe.note})" if pe is not None and pe.note and not np.isfinite(res.worst_pose_error) else ""
    return dataclasses.replace(res, message=(
        f"{res.message}; the poses are missed: worst pose error {res.worst_pose_error:.4g}{where}{why}, rotation "
        f"{res.worst_rotation_error:.3g} deg, above the pose tolerance {res.pose_tolerance:.3g}"))


def __getattr__(name):
    """``sweep`` and ``SweepResult`` moved to :mod:`fourbar.synthesis.sweep`; still importable here."""
    if name in ("sweep", "SweepResult"):
        import importlib                  # the package attribute `sweep` is the function, not the module
        return getattr(importlib.import_module("fourbar.synthesis.sweep"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
