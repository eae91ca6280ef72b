"""Re-synthesis: the best mechanism for new limits, which limits bind, and what each costs
(:func:`resynthesis`, :func:`limit_prices`).

It calls :func:`fourbar.synthesis.synthesize` and turns the Lagrange multipliers into prices
``d f* / d limit`` (envelope theorem). The solver's smooth margins (``1 - u^2`` torque and
deflection, ``1 - u`` buckling) are shown to a user as **utilisation = value / limit**
(:func:`fourbar.model.limits.utilisation_from_margins`).
"""
from dataclasses import dataclass

import numpy as np

from ..._jsonable import jsonable
from ...model.elastic import LoadCase
from ...model.kinematics import FourBar
from ...model.limits import utilisation_from_margins
from ...model.mechanism import as_fourbar, design_vector
from ...model.poses import displacement_matrices, moved, validate_points
from ...model.records import load_case_record, mechanism_record, units_record
from ...model.statics import static_loads
from ...synthesis import kernels
from ...synthesis.objective import CONSTRAINT_NAMES
from .text import format_poses, unit_labels, utilisation_text

__all__ = ["ACTIVE_TOL", "LIMITS", "Resynthesis", "resynthesis", "limit_prices"]

#: A constraint of the synthesis is *active* when its margin is below this.
ACTIVE_TOL = 1e-6
#: Parameters whose price :func:`limit_prices` computes, with the LoadCase.replace keyword.
LIMITS = ("tau_max", "delta_max", "follower_diameter", "crank_diameter", "E", "force")


@dataclass(frozen=True, eq=False)
class Resynthesis:
    """Result of :func:`resynthesis`.

    Attributes
    ----------
    result : fourbar.synthesis.SynthesisResult
        The solve (``x``, ``fun`` = objective 26, ``success``, ``message``, ``margins`` (N, 3),
        ``multipliers`` (N, 3) of the scaled problem).
    mechanism : FourBar or None
        The optimum as a FourBar (None if its links degenerate).
    feasible : bool
        ``result.constraints_hold``: scipy converged and every margin >= -1e-8 (the program's
        verdict; ``result.success`` also asks, where the poses are missed, that the limits hold
        at the configurations the mechanism reaches, and the messages say when they do not).
    active : (N, 3) bool
        Margin below :data:`ACTIVE_TOL` (columns: :data:`fourbar.objective.CONSTRAINT_NAMES`).
    utilisation : (N, 3)
        value / limit at the synthesis configurations of the optimum, same columns, from the
        solver's margins (:func:`fourbar.model.limits.utilisation_from_margins`); an active
        torque or deflection constraint has utilisation 1. What the messages show.
    active_list : tuple of (pose, constraint name), 1-based poses.
    multipliers : (N, 3) array or None
        Lagrange multipliers of the margins in the *unscaled* objective: ``lambda = L^4 lambda_s``
        (see ``objective_scale``), so that ``d f* / d c_jk = -lambda_jk`` for a constraint
        relaxed to ``c_jk >= -eps``.
    objective_scale : float or None
        ``L^4``, the factor by which :func:`~fourbar.synthesis.synthesize` divides objective 26
        (``L`` a length of the problem). Taken from the result when it exposes it, otherwise
        recovered from KKT stationarity ``grad f = L^4 sum lambda_s grad c`` by least squares;
        ``kkt_residual`` is the relative residual of that fit (small = trustworthy prices).
    prices : dict limit -> float
        ``d f* / d limit`` for each of :data:`LIMITS` (envelope theorem, :func:`limit_prices`);
        units of objective 26 (length^4) per unit of the limit. Negative: raising the limit
        lowers the optimum objective (a binding upper limit such as tau_max).
    messages : tuple of str
    """
    result: object
    mechanism: object
    feasible: bool
    active: np.ndarray
    utilisation: np.ndarray
    active_list: tuple
    multipliers: np.ndarray
    objective_scale: float
    kkt_residual: float
    prices: dict
    load_case: LoadCase
    fixed: dict
    messages: tuple

    @property
    def x(self):
        """The optimum design vector (8,) (``result.x``)."""
        return self.result.x

    @property
    def fun(self):
        """Objective 26 at the optimum (``result.fun``)."""
        return self.result.fun

    def to_dict(self, units=None):
        """JSON-ready: the solve (:meth:`SynthesisResult.to_dict`, with its points and load case),
        the active limits, the utilisation (N, 3) and multipliers, the prices ``d f* / d limit``
        (length^4 per unit of the limit), the inputs (load case, fixed coordinates) and the
        messages; ``units``: labels (a length unit such as "in", or a dict)."""
        return jsonable({"units": units_record(units), "mechanism": mechanism_record(self.x),
                         "feasible": self.feasible, "fun": self.fun, "columns": CONSTRAINT_NAMES,
                         "active": self.active, "utilisation": self.utilisation, "active_list": self.active_list,
                         "multipliers": self.multipliers, "objective_scale": self.objective_scale,
                         "kkt_residual": self.kkt_residual, "prices": self.prices,
                         "load_case": load_case_record(self.load_case), "fixed": self.fixed,
                         "messages": self.messages, "result": self.result.to_dict(units)})


def _param_case(lc, name, value):
    """The load case with one parameter changed (force: its magnitude, direction kept)."""
    if name == "force":
        f = lc.force
        mag = float(np.hypot(*f))
        return lc.replace(force=f * (value / mag))
    return lc.replace(**{name: value})


def _param_value(lc, name):
    return {"tau_max": lc.tau_max, "delta_max": lc.delta_max, "follower_diameter": lc.follower.diameter,
            "crank_diameter": lc.crank.diameter, "E": lc.crank.E,
            "force": float(np.hypot(*lc.force))}[name]


def limit_prices(x, points, load_case, multipliers, rel_step=1e-6, D=None):
    """Prices ``d f* / d p`` of the limits p in :data:`LIMITS` at an optimum (envelope theorem).

    With ``f*(p) = min f(x) s.t. c(x; p) >= 0`` and unscaled multipliers ``lambda`` (>= 0),
    ``d f*/dp = -sum_jk lambda_jk d c_jk / d p``; ``d c / d p`` is a central difference of
    :func:`fourbar.objective.constraint_margins` in p (relative step ``rel_step``). ``E`` changes
    crank and follower together; ``force`` is the magnitude (direction kept). A zero force has
    no price (NaN). ``D``: the displacement matrices of the synthesis (default eq 3).
    """
    D = displacement_matrices(points) if D is None else np.asarray(D, float)
    q = np.asarray(points, float)[:, 1]
    lam = np.nan_to_num(np.asarray(multipliers, float))
    out = {}
    for name in LIMITS:
        p = _param_value(load_case, name)
        if p == 0:
            out[name] = float("nan")
            continue
        h = rel_step * p
        with np.errstate(all="ignore"):
            cp = kernels.constraint_margins(x, D, q, _param_case(load_case, name, p + h))
            cm = kernels.constraint_margins(x, D, q, _param_case(load_case, name, p - h))
        dc = np.nan_to_num((cp - cm) / (2 * h))
        out[name] = float(-(lam * dc).sum()) + 0.0     # + 0.0: no "-0" prices
    return out


def resynthesis(points, load_case, x0, fixed=None, units=None, **synth_kwargs):
    """The constrained optimum for a load case (slider values), its active limits and their prices.

    Parameters
    ----------
    points : array_like, shape (N, 3, 2)
        Prescribed coupler points.
    load_case : fourbar.LoadCase
        Force and limits (``LoadCase.replace`` with the slider values).
    x0 : array_like, shape (8,), FourBar or dict
        Start of the SQP (e.g. the paper's initial guess, or the current mechanism).
    fixed : dict or None
        Coordinates held, e.g. ``{"a0x": 0.0}`` (the paper's sweep holds a0x).
    units : dict, optional
        Unit labels for the messages (:data:`UNITS_IN_LBF`).
    **synth_kwargs
        Passed to :func:`fourbar.synthesis.synthesize` (method, options, bounds, ...).

    Returns
    -------
    Resynthesis
        Infeasibility is a message, e.g. when tau_max is below the torque every design found needs.

    Notes
    -----
    SLSQP's multipliers ``lambda_s`` belong to the scaled objective ``f / L^4`` and the
    dimensionless margins. The unscaled multiplier ``lambda = L^4 lambda_s`` is the rate at which
    objective 26 (length^4) would fall if that margin were relaxed by one unit; the price of a
    limit p chains it with ``d c / d p`` (:func:`limit_prices`). For the torque margin
    ``c = 1 - (T/tau_max)^2`` at an active pose ``d c / d tau_max = 2 / tau_max``, so the price of
    tau_max is ``-2 lambda / tau_max`` summed over the active poses. Prices are local: they hold
    for small changes of the limit and the same set of active constraints.
    """
    from ...synthesis.program import synthesize   # imported here: synthesis imports much of the package
    from ...synthesis.result import infeasible_where_reached

    pts = validate_points(points, "points")
    if not isinstance(load_case, LoadCase):
        raise ValueError(f"load_case must be a fourbar.LoadCase (resynthesis prices its limits), got "
                         f"{type(load_case).__name__}")
    if isinstance(x0, FourBar) or hasattr(x0, "keys"):
        x0 = design_vector(x0)
    res = synthesize(pts, load_case, x0=x0, fixed=fixed, **synth_kwargs)
    u = unit_labels(units)
    m = np.asarray(res.margins, float)
    active = np.nan_to_num(m, nan=-np.inf) < ACTIVE_TOL
    util = utilisation_from_margins(m)
    names = CONSTRAINT_NAMES
    active_list = tuple((int(j) + 1, names[k]) for j, k in zip(*np.nonzero(active)))
    msgs = []
    try:
        mech = as_fourbar(res.x, pts)
    except ValueError as exc:
        mech = None
        msgs.append(f"the optimum is degenerate: {exc}")
    held = {_fixed_index(k) for k in (fixed or {})}
    free = [i for i in range(8) if i not in held]
    lam_s = None if res.multipliers is None else np.asarray(res.multipliers, float)
    scale, kkt = res.objective_scale, float("nan")
    if lam_s is not None:
        _, kkt = _kkt_scale(res.x, res.D, pts, load_case, lam_s, free)      # the KKT residual, as a check
    lam = None if lam_s is None or scale is None else lam_s * scale
    prices = {k: float("nan") for k in LIMITS}
    feasible = bool(res.success if res.constraints_hold is None else res.constraints_hold)
    if feasible and lam_s is not None and not np.any(np.nan_to_num(lam_s)):
        prices = {k: 0.0 for k in LIMITS}          # no multiplier: no limit restricts the optimum
    elif lam is not None and feasible:
        prices = limit_prices(res.x, pts, load_case, lam, D=res.D)
    if feasible and not res.success:               # the program holds; the mechanism, elsewhere, does not
        msgs.append(infeasible_where_reached(res.pose_error, load_case, res.reached) or res.message)
    if not feasible:
        msgs.append("infeasible: " + _infeasible_text(res, pts, load_case, u, util))
    else:
        if active_list:
            by = {}
            for j, nm in active_list:
                by.setdefault(nm, []).append(j - 1)
            msgs.append("active limits: " + "; ".join(
                f"{nm} at {format_poses(v)} ({utilisation_text(util[v, names.index(nm)])})"
                for nm, v in by.items()))
        else:
            msgs.append("no limit is active: the elastic constraints do not restrict this optimum")
    return Resynthesis(result=res, mechanism=mech, feasible=feasible, active=active, utilisation=util,
                       active_list=active_list, multipliers=lam, objective_scale=scale, kkt_residual=kkt,
                       prices=prices, load_case=load_case, fixed=dict(fixed or {}), messages=tuple(msgs))


def _fixed_index(key):
    from ...synthesis.program import COORDINATES
    return COORDINATES.index(key) if isinstance(key, str) else int(key)


def _kkt_scale(x, D, pts, lc, lam_s, free):
    """L^4 from grad f = L^4 sum lambda_s grad c over the free coordinates (least squares)."""
    with np.errstate(all="ignore"):
        g = kernels.objective_gradient(x, D)[free]
        J = np.nan_to_num(kernels.constraint_jacobian(x, D, pts[:, 1], lc))
    h = np.einsum("nk,nki->i", np.nan_to_num(lam_s), J)[free]
    hh = float(h @ h)
    if not np.isfinite(hh) or hh == 0.0:
        return None, float("nan")
    s = float(g @ h) / hh
    resid = float(np.linalg.norm(g - s * h) / max(np.linalg.norm(g), 1e-300))
    return (s if s > 0 else None), resid


def _infeasible_text(res, pts, lc, u, util):
    """Why a re-synthesis failed, in words: the violated constraints, the largest torque of the
    last iterate (statics at its synthesis configurations) and what to change."""
    parts = []
    m = np.asarray(res.margins, float)
    for k, name in enumerate(CONSTRAINT_NAMES):
        bad = np.flatnonzero(np.nan_to_num(m[:, k], nan=-np.inf) < -1e-8)
        if bad.size:
            parts.append(f"{name} violated at {format_poses(bad)} ({utilisation_text(util[bad, k])})")
    if np.isinf(m).any():
        parts.append("the last iterate locks up (a1, b1, b0 collinear)")
    hint = []
    if (m[:, 0] < -1e-8).any():
        worst = ""
        try:
            D = res.D if res.D is not None else displacement_matrices(pts)
            x = np.asarray(res.x, float)
            a1j, b1j = moved(D, x[2:4]), moved(D, x[6:8])
            T = static_loads(x[0:2], a1j, x[4:6], b1j, pts[:, 1], lc.force).torque
            worst = f" (the last iterate needs |T| up to {np.abs(T).max():.0f}{u['torque']})"
        except ValueError:
            pass
        hint.append(f"tau_max = {lc.tau_max:.0f}{u['torque']} is too low for the designs the SQP can reach "
                    f"from this start{worst}: raise tau_max")
    if (m[:, 1] < -1e-8).any():
        hint.append("thicken the follower")
    if (m[:, 2] < -1e-8).any():
        hint.append("raise delta_max or thicken the crank")
    text = "no design meets every limit from this start (" + "; ".join(parts or [str(res.message)]) + ")"
    if hint:
        text += ": " + ", ".join(hint)
    return text + f". Objective 26 of the last iterate: {res.fun:.4g}. scipy: {str(res.message).split(';')[0]}"


