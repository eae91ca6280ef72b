"""Elastic limits of the crank and follower: eqs 19, 21, 22, 25 and Johnson's short-column formula.

The formulas are derived in :mod:`fourbar.symbolic.elasticity` (notebook 03) and generated into
:mod:`fourbar._generated.elastic`. Sections are solid round rods, as in the paper's example.
Units: any consistent set (the paper: psi, in, lbf).
"""
from dataclasses import dataclass, field

import numpy as np

from .._generated import elastic as _gen
from .._validate import array, finite_result, nonzero_result, positive

__all__ = ["RoundRod", "LoadCase", "solid_round_area", "solid_round_second_moment",
           "euler_critical_load", "johnson_critical_load", "johnson_slenderness_limit",
           "critical_load", "cantilever_deflection", "cantilever_tip_slope"]


def solid_round_area(d):
    """Area ``pi d^2 / 4`` of a solid round section of diameter ``d`` (> 0)."""
    d = positive(d, "d")
    return _scalar(nonzero_result(_checked(_gen.solid_round_area, (d,), "the area pi d^2/4", lambda: f"d = {d}"),
                                  "the area pi d^2/4", lambda: f"d = {d}"))


def solid_round_second_moment(d):
    """Second moment of area ``pi d^4 / 64`` of a solid round section of diameter ``d`` (> 0)."""
    d = positive(d, "d")
    I = _checked(_gen.solid_round_second_moment, (d,), "the second moment pi d^4/64", lambda: f"d = {d}")
    return _scalar(nonzero_result(I, "the second moment pi d^4/64", lambda: f"d = {d}"))


def euler_critical_load(E, I, L):
    """Euler's critical load of a pinned-pinned column, ``P_cr = pi^2 E I / L^2`` (eq 19)."""
    E, I, L = positive(E, "E"), positive(I, "I"), positive(L, "L")
    return _scalar(_checked(_gen.euler_critical_load, (E, I, L), "Euler's load pi^2 E I / L^2 (eq 19)",
                            lambda: f"E = {E}, I = {I}, L = {L}"))


def cantilever_deflection(P, L, E, I):
    """Tip deflection of a cantilever under a transverse tip load, ``P L^3 / (3 E I)`` (eq 22).

    ``P`` may have either sign (the deflection has its sign); L, E, I must be positive.
    """
    P, L, E, I = array(P, "P"), positive(L, "L"), positive(E, "E"), positive(I, "I")
    return _scalar(_checked(_gen.cantilever_deflection, (P, L, E, I), "the deflection P L^3 / (3 E I) (eq 22)",
                            lambda: f"P = {P}, L = {L}, E = {E}, I = {I}"))


def cantilever_tip_slope(P, L, E, I):
    """Tip slope of a cantilever under a transverse tip load, ``P L^2 / (2 E I)``."""
    P, L, E, I = array(P, "P"), positive(L, "L"), positive(E, "E"), positive(I, "I")
    return _scalar(_checked(_gen.cantilever_tip_slope, (P, L, E, I), "the tip slope P L^2 / (2 E I)",
                            lambda: f"P = {P}, L = {L}, E = {E}, I = {I}"))


def johnson_slenderness_limit(E, yield_strength):
    """Slenderness ``L/r = pi sqrt(2 E / sigma_y)`` where Johnson's parabola meets Euler's curve."""
    E, sy = positive(E, "E"), positive(yield_strength, "yield_strength")
    return _scalar(_checked(_gen.johnson_slenderness_limit, (E, sy), "Johnson's slenderness limit pi sqrt(2 E / sigma_y)",
                            lambda: f"E = {E}, yield_strength = {sy}"))


def johnson_critical_load(E, I, A, L, yield_strength):
    """Johnson's critical load ``A (sigma_y - sigma_y^2 (L/r)^2 / (4 pi^2 E))``, ``r = sqrt(I/A)``.

    Meant for columns shorter than :func:`johnson_slenderness_limit`; use :func:`critical_load` to
    pick Euler or Johnson by slenderness.
    """
    args = (positive(E, "E"), positive(I, "I"), positive(A, "A"), positive(L, "L"),
            positive(yield_strength, "yield_strength"))
    return _scalar(_checked(_gen.johnson_critical_load, args, "Johnson's load A (sigma_y - sigma_y^2 (L/r)^2 / (4 pi^2 E))",
                            lambda: "E = {}, I = {}, A = {}, L = {}, yield_strength = {}".format(*args)))


def critical_load(E, I, A, L, yield_strength=None):
    """The buckling load of a pinned-pinned column: Euler (eq 19), or Johnson's formula when a yield
    strength is given and the slenderness ``L / sqrt(I/A)`` is below the limit."""
    pe = euler_critical_load(E, I, L)
    if yield_strength is None:
        return pe
    args = (positive(E, "E"), positive(I, "I"), positive(A, "A"), positive(L, "L"),
            positive(yield_strength, "yield_strength"))
    with np.errstate(all="ignore"):      # Johnson's load only where it applies (it may overflow elsewhere)
        pj = _gen.johnson_critical_load(*args)
        load = np.where(_johnson_applies(E, I, A, L, yield_strength), pj, pe)
    return _scalar(finite_result(load, "the buckling load (Euler, eq 19, or Johnson's)",
                                 lambda: "E = {}, I = {}, A = {}, L = {}, yield_strength = {}".format(*args)))


def _johnson_applies(E, I, A, L, yield_strength):
    """True where the column is shorter than Johnson's limit: ``L / sqrt(I/A) < pi sqrt(2 E / sigma_y)``
    (unchecked inputs: used inside the solvers' loops too)."""
    with np.errstate(all="ignore"):
        return np.asarray(L) / np.sqrt(np.asarray(I) / np.asarray(A)) < _gen.johnson_slenderness_limit(E, yield_strength)


def _checked(formula, args, what, inputs):
    """``formula(*args)`` (generated code), evaluated without floating-point warnings; a ValueError
    naming ``what`` and the ``inputs`` where it overflows (:func:`fourbar._validate.finite_result`)."""
    with np.errstate(all="ignore"):
        value = formula(*args)
    return finite_result(value, what, inputs)


def _scalar(x):
    x = np.asarray(x)
    return float(x) if x.ndim == 0 else x


@dataclass(frozen=True)
class RoundRod:
    """A solid round rod: modulus ``E`` and ``diameter`` (both > 0).

    Validated once, on construction; ``area`` (``pi d^2 / 4``) and ``second_moment``
    (``pi d^4 / 64``) are computed then and stored, so the solvers' loops read plain floats.
    """
    E: float
    diameter: float
    area: float = field(init=False, repr=False, compare=False)
    second_moment: float = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        object.__setattr__(self, "E", positive(self.E, "E", allow_array=False))
        object.__setattr__(self, "diameter", positive(self.diameter, "diameter", allow_array=False))
        try:
            object.__setattr__(self, "area", solid_round_area(self.diameter))
            object.__setattr__(self, "second_moment", solid_round_second_moment(self.diameter))
        except ValueError as exc:
            raise ValueError(f"diameter {self.diameter!r}: {exc}") from None

    @property
    def EI(self):
        return self.E * self.second_moment


@dataclass(frozen=True)
class LoadCase:
    """The load and the elastic limits of a synthesis (the paper's section 8 gives one).

    Validated once, on construction (``force`` is stored read-only), so the solvers use the load
    case itself inside their loops.

    Parameters
    ----------
    force : (2,) array_like
        Force F at coupler point q.
    tau_max : float
        Largest allowed crank torque magnitude (eq 18).
    delta_max : float
        Largest allowed transverse crank-tip deflection (eq 25).
    crank, follower : RoundRod
        Sections and moduli of the crank and the follower.
    yield_strength : float, optional
        When given, the buckling limit uses Johnson's formula for short followers (the paper's
        suggestion in section 9); otherwise Euler's (eq 19).
    """
    force: np.ndarray
    tau_max: float
    delta_max: float
    crank: RoundRod
    follower: RoundRod
    yield_strength: float = None
    name: str = field(default="", compare=False)

    def __post_init__(self):
        f = array(self.force, "force", tail=(2,))
        if f.shape != (2,):
            raise ValueError(f"force must be one 2-vector (fx, fy), got shape {f.shape}")
        f = f.copy()
        f.flags.writeable = False           # validated once: the load case cannot change afterwards
        object.__setattr__(self, "force", f)
        object.__setattr__(self, "tau_max", positive(self.tau_max, "tau_max", allow_array=False))
        object.__setattr__(self, "delta_max", positive(self.delta_max, "delta_max", allow_array=False))
        for nm in ("crank", "follower"):
            if not isinstance(getattr(self, nm), RoundRod):
                raise ValueError(f"{nm} must be a fourbar.RoundRod(E, diameter), got {getattr(self, nm)!r}")
        if self.yield_strength is not None:
            object.__setattr__(self, "yield_strength", positive(self.yield_strength, "yield_strength", allow_array=False))

    def replace(self, **changes):
        """A copy with some fields changed (``E``/``crank_diameter``/``follower_diameter`` accepted too)."""
        import dataclasses
        allowed = {f.name for f in dataclasses.fields(self)} | {"E", "crank_diameter", "follower_diameter"}
        unknown = sorted(set(changes) - allowed)
        if unknown:
            raise ValueError(f"LoadCase.replace: unknown field(s) {unknown}; valid: {sorted(allowed)}")
        E = changes.pop("E", None)
        dc = changes.pop("crank_diameter", None)
        dfo = changes.pop("follower_diameter", None)
        crank = changes.pop("crank", self.crank)
        follower = changes.pop("follower", self.follower)
        if E is not None or dc is not None:
            crank = RoundRod(E if E is not None else crank.E, dc if dc is not None else crank.diameter)
        if E is not None or dfo is not None:
            follower = RoundRod(E if E is not None else follower.E, dfo if dfo is not None else follower.diameter)
        return dataclasses.replace(self, crank=crank, follower=follower, **changes)
