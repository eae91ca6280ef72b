"""Arguments of :func:`fourbar.synthesize` and :func:`fourbar.sweep` checked: coordinates, held
coordinates, start vector, bounds, solver options (each a ValueError naming the argument)."""
import numpy as np

from .._validate import array
from ..model.mechanism import design_vector

#: Names of the design coordinates, in the order of the design vector X.
COORDINATES = ("a0x", "a0y", "a1x", "a1y", "b0x", "b0y", "b1x", "b1y")


def _coordinate_index(key, name):
    if isinstance(key, str):
        if key not in COORDINATES:
            raise ValueError(f"{name}: unknown coordinate {key!r}; use one of {COORDINATES} or an index 0-7")
        return COORDINATES.index(key)
    if isinstance(key, (int, np.integer)) and not isinstance(key, bool) and 0 <= key < 8:
        return int(key)
    raise ValueError(f"{name} must be a coordinate name in {COORDINATES} or an index 0-7, got {key!r}")


def _held_coordinates(fixed):
    """The public ``fixed`` argument as ``{coordinate index: held value}``, checked."""
    if fixed is None:
        return {}
    if not hasattr(fixed, "items"):
        raise ValueError(f"fixed must be a dict {{coordinate: value}}, got {type(fixed).__name__}")
    held = {}
    for key, value in fixed.items():
        i = _coordinate_index(key, "fixed")
        if i in held:
            raise ValueError(f"fixed: coordinate {COORDINATES[i]} is given twice")
        v = array(value, f"fixed[{key!r}]")
        if v.ndim:
            raise ValueError(f"fixed[{key!r}] must be a scalar, got shape {v.shape}")
        held[i] = float(v)
    if len(held) == 8:
        raise ValueError("fixed: all 8 coordinates are fixed, nothing is left to optimize")
    return held


def _start_vector(x0, name="x0"):
    """x0 of any mechanism form (FourBar, dict a0..b1, (4, 2), 8-vector) as a fresh 8-vector."""
    try:
        return design_vector(x0, name=name).astype(float)
    except ValueError as exc:
        msg = str(exc)
        raise ValueError(msg if msg.startswith(name) else f"{name}: {msg}") from None


def _bounds(bounds, free):
    if bounds is None:
        return None
    try:
        b = np.array([[-np.inf if lo is None else lo, np.inf if hi is None else hi] for lo, hi in bounds], float)
    except (TypeError, ValueError):
        raise ValueError("bounds must be 8 (low, high) pairs, one per coordinate (None = unbounded)") from None
    if b.shape != (8, 2) or np.isnan(b).any() or np.any(b[:, 0] > b[:, 1]):
        raise ValueError(f"bounds must be 8 (low, high) pairs with low <= high (None = unbounded), got {b.tolist()}")
    return [tuple(b[i]) for i in free]


#: The options of scipy's SLSQP (``scipy.optimize.show_options("minimize", "slsqp")``, scipy 1.16-1.17).
SLSQP_OPTIONS = ("maxiter", "ftol", "eps", "disp", "iprint", "finite_diff_rel_step", "workers")
#: Options that are iteration counts, and tolerances (numbers >= 0), in any scipy method.
_COUNTS, _TOLERANCES = ("maxiter",), ("ftol", "gtol", "xtol", "eps", "barrier_tol", "initial_tr_radius")


def check_options(options, method="SLSQP"):
    """The solver ``options`` (a dict, or None) checked: an SLSQP option it does not know (scipy
    only warns and ignores it), an iteration count that is not a whole number >= 1, a tolerance
    that is not a finite number >= 0: a ValueError naming ``options['...']``."""
    if options is None:
        return
    if not hasattr(options, "items"):
        raise ValueError(f"options must be a dict of scipy solver options, got {type(options).__name__}")
    if str(method).upper() == "SLSQP":
        unknown = sorted(set(map(str, options)) - set(SLSQP_OPTIONS))
        if unknown:
            import difflib
            near = {u: difflib.get_close_matches(u, SLSQP_OPTIONS, n=1) for u in unknown}
            hint = "; ".join(f"{u!r}: did you mean {m[0]!r}?" for u, m in near.items() if m)
            raise ValueError(f"options: unknown SLSQP option(s) {unknown}{' (' + hint + ')' if hint else ''}; "
                             f"valid: {list(SLSQP_OPTIONS)}")
    for key, value in options.items():
        if key in _COUNTS and (isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1):
            raise ValueError(f"options['{key}'] must be a whole number >= 1, got {value!r}")
        if key in _TOLERANCES and (isinstance(value, (bool, str)) or not isinstance(value, (int, float, np.number))
                                   or not np.isfinite(value) or value < 0):
            raise ValueError(f"options['{key}'] must be a finite number >= 0, got {value!r}")
