"""Input checking shared by the public functions: clear errors that name the argument."""
import numpy as np


def array(value, name, tail=None, min_leading=None):
    """``value`` as a finite float array whose trailing shape is ``tail``.

    Raises ValueError naming ``name`` for a wrong shape, non-finite entries, or text, booleans or
    None (which numpy would turn into numbers: "3" into 3.0, True into 1.0, None into NaN).
    """
    try:
        raw = np.asarray(value)
    except (TypeError, ValueError) as exc:          # a ragged nesting
        raise ValueError(f"{name} must be numeric, got {type(value).__name__}: {exc}") from None
    if raw.dtype.kind in "USbc" or (raw.dtype.kind == "O" and any(_not_a_number(v) for v in raw.reshape(-1))) \
            or (isinstance(value, (list, tuple)) and _holds_non_number(value)):
        shown = repr(value) if len(repr(value)) <= 60 else repr(value)[:57] + "..."
        raise ValueError(f"{name} must be numeric (real numbers, not text, booleans or None), got {shown}")
    try:
        arr = raw if raw.dtype == np.float64 else raw.astype(float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be numeric, got {type(value).__name__}: {exc}") from None
    if tail is not None:
        tail = tuple(tail)
        if arr.ndim < len(tail) or arr.shape[arr.ndim - len(tail):] != tail:
            want = "(..., " + ", ".join(map(str, tail)) + ")" if tail else "a scalar"
            raise ValueError(f"{name} must have shape {want}, got shape {arr.shape}")
        if min_leading is not None and (arr.ndim != len(tail) + 1 or arr.shape[0] < min_leading):
            raise ValueError(f"{name} must have shape (N, {', '.join(map(str, tail))}) with N >= "
                             f"{min_leading}, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        if arr.ndim == 0:
            raise ValueError(f"{name} must be finite, got {float(arr)}")
        bad = np.argwhere(~np.isfinite(arr))[:3].tolist()
        raise ValueError(f"{name} must be finite; non-finite entries at indices {bad}")
    return arr


def _not_a_number(v):
    """Text, a boolean, None or a complex number: what numpy would turn into a float, or NaN."""
    return v is None or isinstance(v, (str, bytes, bool, np.bool_, complex, np.complexfloating))


def _holds_non_number(seq, depth=0):
    """Whether a nested list/tuple holds `_not_a_number` entries (numpy turns [True, 2.0] into
    [1.0, 2.0] with a float dtype, so the dtype alone does not show them)."""
    for v in seq:
        if _not_a_number(v) or (depth < 6 and isinstance(v, (list, tuple)) and _holds_non_number(v, depth + 1)):
            return True
    return False


def positive(value, name, allow_array=True):
    """``value`` as a float (or array) that must be finite and > 0."""
    arr = array(value, name)
    if not allow_array and arr.ndim:
        raise ValueError(f"{name} must be a scalar, got shape {arr.shape}")
    if np.any(arr <= 0):
        raise ValueError(f"{name} must be positive, got {arr if arr.ndim else float(arr)}")
    return arr if arr.ndim else float(arr)


def point(value, name):
    """A 2-vector (or array of them, shape (..., 2))."""
    return array(value, name, tail=(2,))


def finite_result(value, what, inputs=""):
    """``value`` if every entry is finite, else a ValueError that says the evaluation overflowed
    (or hit 0/0) in floating point, naming ``what`` and the ``inputs`` that caused it (text, or a
    function giving it: formatted only for the error)."""
    arr = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(arr)):
        inputs = inputs() if callable(inputs) else inputs
        raise ValueError(f"{what} overflows floating point{' for ' + inputs if inputs else ''}: "
                         "the inputs are too large or too small in these units; rescale them (any consistent units work)")
    return value


def nonzero_result(value, what, inputs=""):
    """``value`` if no entry is exactly 0 (where positive inputs cannot give 0), else a ValueError
    naming the underflow (``inputs`` as for :func:`finite_result`)."""
    arr = np.asarray(value, dtype=float)
    if np.any(arr == 0):
        inputs = inputs() if callable(inputs) else inputs
        raise ValueError(f"{what} underflows to 0 in floating point{' for ' + inputs if inputs else ''}: "
                         "the inputs are too small in these units; rescale them (any consistent units work)")
    return value


def choice(value, name, options):
    """``value`` if it is one of ``options`` (compared with ==, strings only where the options are
    strings), else a ValueError listing the valid ones."""
    ok = any(type(value) is type(o) and value == o for o in options) if all(isinstance(o, str) for o in options) \
        else any(value == o for o in options)
    if not ok:
        raise ValueError(f"{name} must be one of {list(options)}, got {value!r}")
    return value


def number(value, name, positive=False):
    """``value`` as a finite float (and > 0 with ``positive``), else a ValueError naming ``name``
    (text, booleans and None refused: float("40") and float(True) would pass)."""
    if _not_a_number(value):
        raise ValueError(f"{name} must be a number, got {value!r}")
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None
    if not np.isfinite(v) or (positive and v <= 0):
        raise ValueError(f"{name} must be a finite{' positive' if positive else ''} number, got {value!r}")
    return v


def whole_number(value, name, minimum=0):
    """``value`` as an int >= ``minimum`` (bools and floats refused), else a ValueError naming ``name``."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < minimum:
        raise ValueError(f"{name} must be a whole number >= {minimum}, got {value!r}")
    return int(value)
