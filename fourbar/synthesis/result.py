"""The result of one synthesis (:func:`fourbar.synthesize`), with what the mechanism reaches.

A :class:`SynthesisResult` holds the design, objective 26, the margins of eqs 18, 21, 25, the
solver's counts and the inputs; on first use it measures the mechanism itself
(:func:`fourbar.pose_error`): the worst pose error in the poses' unit and in degrees, and whether
every pose is reached within the pose tolerance. It is saved with :meth:`SynthesisResult.to_dict`
and read back with :meth:`SynthesisResult.from_dict`.
"""
import dataclasses
import functools
from dataclasses import dataclass, field

import numpy as np

from .._jsonable import jsonable
from ..model.mechanism import as_fourbar, design_vector
from ..model.reach import pose_error
from ..model.records import array_from, load_case_from_record, load_case_record, mechanism_record, units_record
from .objective import CONSTRAINT_NAMES

__all__ = ["SynthesisResult"]


@dataclass(frozen=True, eq=False)
class SynthesisResult:
    """Outcome of :func:`synthesize`.

    Attributes
    ----------
    x : ndarray, shape (8,)
        ``(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y)``, fixed coordinates included (also as
        ``.a0, .a1, .b0, .b1``; the moving pivots in the first pose). For a compensated design
        (``compensated``) the pivots of the *loaded* first pose, where the deflected coupler carries
        p, q, r: the mechanism to build is ``unloaded``, not ``x``.
    fun : float
        Objective 26 at ``x``, unscaled (units length^4).
    success : bool
        True only if scipy reported success and every margin is >= -:data:`FEASIBILITY_TOL`
        (:func:`fourbar.synthesize` adds: where the poses are missed, the limits hold at the
        configurations the mechanism reaches, :func:`infeasible_where_reached`).
    constraints_hold : bool
        The program's own verdict, without that addition: scipy converged, every margin at the
        synthesis configurations >= -:data:`FEASIBILITY_TOL`, no degenerate link (what a study of
        the program itself, e.g. its limit prices, asks).
    message : str
        scipy's message plus any lock-up and each violated limit with its poses (1-based) and its
        largest utilisation = value / limit (:func:`fourbar.model.limits.check_limits` at the
        synthesis configurations), e.g. ``torque (eq 18) exceeded at poses 6-7: utilisation 1.04
        (pose 6)``.
    margins : ndarray, shape (N, 3)
        Margins of eqs 18, 21, 25 per pose (order of :data:`fourbar.objective.CONSTRAINT_NAMES`),
        >= 0 feasible, ``-inf`` at a lock-up pose; shape (N, 0) without a load case.
    nit, nfev, njev, status : int
        scipy's counts (-1 when unavailable) and exit status (-1 when scipy raised an error).
    multipliers : ndarray, shape (N, 3), or None
        SLSQP's KKT multipliers of the margins (``OptimizeResult.multipliers``, scipy >= 1.15), for
        the scaled objective; None for other methods or without constraints.
    pose_error, worst_pose_error, worst_rotation_error, reached, pose_tolerance
        What the mechanism itself reaches (:func:`fourbar.pose_error`, computed on first use):
        the worst distance in the poses' unit and rotation in degrees, and whether every pose is
        within ``pose_tolerance``. ``summary()`` prints them first.
    displacements, D : str, ndarray (N, 3, 3)
        Which displacement matrices the program used (eq 3 or rigid fits), and the matrices.
    n_starts : int
        Starts solved (seeded starts when no x0 was given).
    load_case : LoadCase or None
        The load case of the program. :meth:`to_dict` records the result with its inputs
        (``points``, ``load_case``), :meth:`from_dict` reads it back.
    compensated : bool
        A deflection-compensated synthesis (``compensate_deflection=True``): ``fun`` is the
        compensated objective, ``x`` places the coupler's pivots in the loaded first pose and
        ``unloaded`` is the mechanism to build (:func:`fourbar.synthesis.compensation.unloaded_mechanism`).
    unloaded, loaded_pose_error, worst_loaded_pose_error
        The mechanism to build (a FourBar carrying p, q, r; for a rigid synthesis x itself), and
        with a load case what it reaches loaded (:func:`fourbar.pose_error` with the crank angles
        refitted to the deflected coupler, ``elastic_angles="refit"``). ``pose_error`` is always
        the unloaded mechanism's rigid one; ``reached`` judges the loaded error of a compensated
        design (its purpose), the rigid one otherwise.
    """
    x: np.ndarray
    fun: float
    success: bool
    message: str
    margins: np.ndarray
    nit: int
    nfev: int
    njev: int
    multipliers: np.ndarray = None
    status: int = 0
    objective_scale: float = 1.0
    points: np.ndarray = field(default=None, repr=False)
    pose_tolerance: float = None
    displacements: str = ""
    n_starts: int = 1
    D: np.ndarray = field(default=None, repr=False)
    load_case: object = field(default=None, repr=False)
    compensated: bool = False
    constraints_hold: bool = None        # the program's own verdict (None: as ``success``)

    def to_dict(self, units=None):
        """JSON-ready: the mechanism ``{"a0": [x, y], ...}`` (``x``; for a compensated design the pivots in
        the loaded first pose), objective 26 (length^4; the compensated objective when ``compensated``),
        the margins (N, 3; ``None`` at a lock-up, -inf), the pose error (:meth:`PoseError.to_dict`), the
        loaded pose error (refitted crank angles; with a load case), ``"unloaded_mechanism"``: the
        pivots of the mechanism to build (:attr:`unloaded`: ``x`` itself for a rigid design, the
        unloaded configuration of a compensated one; informative, :meth:`from_dict` recomputes it
        from ``x`` and the load case), the solver's counts and the inputs (points, load case, D);
        ``units``: labels (a length unit such as "in", or a dict)."""
        pe = self.pose_error
        d = {"units": units_record(units), "mechanism": mechanism_record(self.x), "reached": self.reached,
             "worst_pose_error": self.worst_pose_error, "worst_rotation_error_deg": self.worst_rotation_error,
             "pose_error": None if pe is None else pe.to_dict(units),
             "loaded_pose_error": None if self.loaded_pose_error is None else self.loaded_pose_error.to_dict(units),
             "worst_loaded_pose_error": self.worst_loaded_pose_error,
             "unloaded_mechanism": None if self.unloaded is None else mechanism_record(design_vector(self.unloaded)),
             **{f.name: getattr(self, f.name) for f in dataclasses.fields(self)},
             "load_case": load_case_record(self.load_case), "margin_columns": CONSTRAINT_NAMES}
        return jsonable(d)

    @classmethod
    def from_dict(cls, d):
        """The :class:`SynthesisResult` of :meth:`to_dict` (its pose errors are recomputed from x)."""
        kw = {f.name: d[f.name] for f in dataclasses.fields(cls) if f.name in d}
        arr = {k: array_from(d.get(k), -np.inf if k == "margins" else np.nan)
               for k in ("x", "margins", "multipliers", "points", "D")}
        if arr["margins"] is not None and arr["margins"].ndim < 2:      # (N, 0) without a load case
            arr["margins"] = arr["margins"].reshape(len(d["points"]), -1)
        return cls(**{**kw, **arr, "load_case": load_case_from_record(d.get("load_case"))})

    @functools.cached_property
    def unloaded(self):
        """The mechanism to build, a FourBar carrying the first pose's p, q, r: ``x`` itself, or for
        a compensated design its unloaded configuration; None if it is no four-bar."""
        try:
            if not self.compensated:
                return as_fourbar(self.x, self.points)
            from .compensation import unloaded_mechanism
            return unloaded_mechanism(self.x, self.points, self.load_case)
        except ValueError:
            return None

    def _pose_error(self, load_case=None):
        fb = self.unloaded
        if fb is None:
            return None
        try:
            return pose_error(fb, self.points, load_case, elastic_angles="rigid" if load_case is None else "refit",
                              coupler_points=fb.coupler_points)
        except ValueError:
            return None

    @functools.cached_property
    def pose_error(self):
        """:class:`fourbar.model.reach.PoseError` of the mechanism actually assembled (rigid links;
        for a compensated design the unloaded mechanism): how far it misses each prescribed pose,
        in the poses' unit and in degrees. None if the design is no four-bar."""
        if not self.compensated:
            try:
                return pose_error(self.x, self.points)
            except ValueError:
                return None
        return self._pose_error()

    @functools.cached_property
    def loaded_pose_error(self):
        """The pose error with the load case (its ``elastic_*``: the coupler deflected by eqs 4-8,
        crank angles refitted to it, ``elastic_angles="refit"``); None without a load case."""
        return None if self.load_case is None else self._pose_error(self.load_case)

    @property
    def worst_loaded_pose_error(self):
        """Largest distance (poses' unit) of a prescribed point from the loaded coupler's (None
        without a load case; inf where it cannot be evaluated)."""
        if self.load_case is None:
            return None
        pe = self.loaded_pose_error
        return float("inf") if pe is None or pe.worst_elastic is None else pe.worst_elastic

    @property
    def worst_pose_error(self):
        """Largest distance (poses' unit) of a prescribed point from the closest pose reached (inf
        if a pose cannot be reached or the design is no four-bar)."""
        pe = self.pose_error
        return float("inf") if pe is None else pe.worst

    @property
    def worst_rotation_error(self):
        """Largest rotation (deg) between a prescribed pose and the closest pose reached (NaN if
        none can be reached)."""
        pe = self.pose_error
        if pe is None or not np.any(np.isfinite(pe.rotation_error)):
            return float("nan")
        return float(np.nanmax(np.abs(pe.rotation_error)))

    @property
    def reached(self):
        """Every prescribed pose is reached within ``pose_tolerance`` (by the mechanism itself,
        not only by the constant-length conditions of eqs 1, 2)."""
        worst = self.worst_loaded_pose_error if self.compensated else self.worst_pose_error
        return bool(worst <= self.pose_tolerance)

    @property
    def worst_loaded_rotation_error(self):
        """Largest rotation (deg) between a prescribed pose and the loaded coupler's (NaN without a
        load case or where it cannot be evaluated)."""
        return worst_rotation(self.loaded_pose_error, loaded=True)

    def summary(self):
        """Worst pose error first (length and degrees; rigid, and loaded with a load case; the
        rotation of a compensated design is the loaded one), then feasibility and the message."""
        loaded, rotation = loaded_phrases(self.load_case is not None, self.compensated, self.loaded_pose_error,
                                          self.worst_loaded_pose_error, self.worst_rotation_error)
        return (f"worst pose error {self.worst_pose_error:.4g} rigid{loaded} (tolerance {self.pose_tolerance:.3g}: "
                f"{_verdict(self)}), {rotation}; "
                f"{'compensated objective' if self.compensated else 'objective 26'} = {self.fun:.6g}; "
                f"{'feasible' if self.success else 'NOT feasible'}"
                f"{reached_limits_phrase(self.pose_error, self.load_case, self.reached)}; {self.message}")

    a0 = property(lambda self: self.x[0:2], doc="Crank fixed pivot a0.")
    a1 = property(lambda self: self.x[2:4], doc="Crank moving pivot a1 (first pose; loaded, for a compensated "
                  "design: build ``unloaded``).")
    b0 = property(lambda self: self.x[4:6], doc="Follower fixed pivot b0.")
    b1 = property(lambda self: self.x[6:8], doc="Follower moving pivot b1 (first pose; loaded, for a compensated "
                  "design: build ``unloaded``).")



def worst_rotation(pe, loaded=False):
    """Largest |rotation| (deg) of a PoseError, rigid or (``loaded``) of the deflected coupler; NaN if none."""
    r = None if pe is None else (pe.elastic_rotation_error if loaded else pe.rotation_error)
    if r is None or not np.any(np.isfinite(r)):
        return float("nan")
    return float(np.nanmax(np.abs(r)))


def limits_exceeded_where_reached(pe, load_case, reached):
    """With a load case and the poses missed: ``(exceeded, note)``, the limits exceeded at the
    configurations the mechanism reaches (:func:`fourbar.model.limits.limits_where_reached`; the
    synthesis holds them at its synthesis configurations only) as phrases with their utilisation
    and pose, and lock-ups; None otherwise (no load case, poses reached, nothing reachable)."""
    if reached or load_case is None or pe is None or pe.mechanism is None or not np.any(pe.reachable):
        return None
    from ..model.limits import limits_where_reached
    from ..model.limits import utilisation_number
    chk = limits_where_reached(pe, load_case)
    bad = [f"{lim.name} utilisation {utilisation_number(lim.max_utilisation)} (pose {lim.worst_pose})"
           for lim in chk.limits if lim.exceeded_poses]
    if chk.locked.any():
        bad.append(f"lock-up at pose(s) {(np.flatnonzero(chk.locked) + 1).tolist()}")
    return bad, chk.note


def reached_limits_phrase(pe, load_case, reached):
    """The summary's phrase on :func:`limits_exceeded_where_reached` ("" where not evaluated): the
    one wording of :class:`SynthesisResult` and the integrated synthesis's result."""
    found = limits_exceeded_where_reached(pe, load_case, reached)
    if found is None:
        return ""
    bad, note = found
    text = ("over its limit: " + ", ".join(bad) if bad else "every limit holds") + (f" ({note})" if note else "")
    return "; at the configurations the mechanism reaches (not the synthesis configurations, the poses being missed) " + text


def infeasible_where_reached(pe, load_case, reached):
    """The message part saying why a result whose constraints hold at the synthesis configurations
    is no success: a limit exceeded (or a lock-up) where the mechanism actually is, the poses
    being missed; "" when none is (or not evaluated)."""
    found = limits_exceeded_where_reached(pe, load_case, reached)
    if not found or not found[0]:
        return ""
    return f"not feasible where the mechanism is: {', '.join(found[0])} at the configurations it reaches"


def loaded_phrases(has_load_case, compensated, loaded_pe, worst_loaded, rigid_rotation):
    """(loaded, rotation): the summary's loaded pose error (with why it is inf: the PoseError's
    ``elastic_note``) and its rotation, the loaded one (labelled) for a compensated design. The one
    wording of :class:`SynthesisResult` and the integrated synthesis's result."""
    loaded = ""
    if has_load_case:
        loaded = f"; loaded (eqs 4-8, crank angles refitted) {worst_loaded:.4g}" + (
            " (compensated design)" if compensated else "")
        if not np.isfinite(worst_loaded):
            why = (loaded_pe.elastic_note or loaded_pe.note) if loaded_pe is not None else ""
            loaded += f" ({why or 'the mechanism to build does not assemble'})"
    rotation = (f"loaded rotation {worst_rotation(loaded_pe, loaded=True):.4g} deg" if compensated
                else f"rotation {rigid_rotation:.4g} deg")
    return loaded, rotation


def reach_verdict(compensated, reached, loaded_error, pose_tolerance):
    """The summary's word on the poses: 'reached' / 'MISSED' as the result's ``reached`` judges
    them (the loaded coupler for a compensated design, the rigid mechanism otherwise), and for a
    rigid design whose loaded coupler (``loaded_error``, None without a load case) misses, that too.
    The one wording of :class:`SynthesisResult` and the integrated synthesis's result."""
    word = ("loaded " if compensated else "") + ("reached" if reached else "MISSED")
    if not compensated and loaded_error is not None and reached and loaded_error > pose_tolerance:
        word += (f" with rigid links, MISSED under the load by {loaded_error:.4g} "
                 "(compensate_deflection=True designs for the loaded coupler)")
    return word


def _verdict(result):
    loaded = None if result.compensated or result.load_case is None else result.worst_loaded_pose_error
    return reach_verdict(result.compensated, result.reached, loaded, result.pose_tolerance)
