"""Linear-elastic deflection model of the loaded four-bar (paper eqs 4-8).

Nodes ``a0, a1, q, b1, b0`` with three degrees of freedom each, ``(u, v, phi)``; ``F = K U``
(eq 4). The crank ``a0-a1`` and the two coupler elements ``a1-q``, ``q-b1`` are Euler-Bernoulli
frame elements (eq 6), the follower ``b0-b1`` is an axial-only element (eq 7). Element
matrices are assembled as ``M.T @ k @ M`` with ``M`` the rotation of eq 8 (``u_local = M u_global``);
the paper prints ``M k M^-1`` (eq 5), which rotates the element the wrong way, see
:func:`transform_comparison` and docs/reading_notes.md, note 5. The matrices ``k`` and ``M`` are generated
from the symbolic derivation (``fourbar/_generated/elements.py``); they are not retyped here.
Element, assembly and solve helpers live in :mod:`fourbar.model.fea_elements` (re-exported here).
DOFs are named, never numbered by hand: :data:`DOF` maps ``(node, component)`` to an index.

Supports: ``a0`` is clamped (``u, v, phi``: the drive holds the crank), ``b0`` is pinned
(``u, v``). The follower is axial-only, so nothing gives stiffness to the rotation DOF of ``b0``;
it is held by the supports as well (a spurious DOF, its "reaction" is always zero) so that ``K`` is not
singular. The reported ``phi`` of ``b0`` is therefore 0.

Joint models (docs/reading_notes.md, note 7):

* ``"revolute"`` (default, the physical four-bar): crank and coupler have separate rotation DOFs
  at ``a1`` (a pin; 16 DOFs). At ``b1`` the axial follower takes no moment anyway, so the
  coupler's rotation there is its own. The structure is then statically determinate: the forces
  equal the rigid-body statics (:func:`fourbar.statics.static_loads`, eqs 15-24) whatever the
  stiffnesses, and the crank is a cantilever loaded at its tip (eq 22).
* ``"paper"``: the paper's literal 15x15 model; crank and coupler share the rotation at ``a1``
  (a welded joint). The joint then carries a moment and the forces differ from the statics.

The model is linear (small deflections, equilibrium in the undeformed configuration). Units: any
consistent set. :func:`deflect` assembles and solves a nondimensional model (coordinates from
``a0`` in units of the longest link ``L``, moduli in units of the crank's ``E``, forces in units
of ``E L^2``) and maps the results back, so scaling every length by ``s`` (with ``E / s^2`` and
diameters ``* s``) scales the deflections by ``s`` and leaves its singularity and conditioning
tests unchanged, at any unit (tests/test_invariance.py: 1e-7 to 1e7). All point arguments
broadcast over leading (pose) dimensions.

Singularity and precision: zero-length links and coincident nodes are refused by name; the
revolute model is a mechanism at a lock-up (a1, b1, b0 collinear) and is refused there (the
welded paper model is not singular at a lock-up). Any other singular K (e.g. a missing support in
:func:`solve`) is detected from the eigenvalues of the Jacobi-scaled free block, never returned
as inf/NaN. A finite but near-rigid coupler makes K ill-conditioned (``rcond`` ~ 1e-10 for the
paper's factor 1e6): forces are then accurate to about ``eps / rcond * |F|``. The default, an
exactly rigid coupler (``coupler_stiffness_factor=inf``), keeps the conditioning of the crank and
follower (``rcond`` ~ 1e-4) and its forces match the statics to ~1e-12.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validate import array, point
from .fea_elements import (RCOND_LIMIT, _where, assemble, element_stiffness, section_properties,  # noqa: F401
                           solve, transform_comparison)
from .statics import LOCKUP_TOL, LockupError, lockup_mask

__all__ = ["JOINT_MODELS", "NODES", "DOF", "SUPPORTS", "RCOND_LIMIT", "dof", "Deflection", "section_properties", "element_stiffness",
           "assemble", "solve", "mechanism_stiffness", "deflect", "deflect_poses", "transform_comparison"]

JOINT_MODELS = ("revolute", "paper")
NODES = ("a0", "a1", "q", "b1", "b0")
COMPONENTS = ("u", "v", "phi")
#: Global DOF index of (node, component): node-major over NODES, then ("a1", "phi_coupler"), the
#: coupler's own rotation at a1 of the revolute model (the 16th DOF; the paper model has 15).
DOF = {**{(n, c): 3 * i + k for i, n in enumerate(NODES) for k, c in enumerate(COMPONENTS)},
       ("a1", "phi_coupler"): 3 * len(NODES)}
#: DOFs held by the supports: a0 clamped (u, v, phi), b0 pinned (u, v) plus its stiffness-free phi.
SUPPORTS = tuple(DOF[n, c] for n in ("a0", "b0") for c in COMPONENTS)
LENGTH_RTOL = 1e-9      # a link shorter than this times the mechanism size counts as zero length


def dof(node, *components):
    """Global DOF indices of ``node``'s components (default u, v, phi), e.g. ``dof("q", "u", "v")``."""
    return [DOF[node, c] for c in (components or COMPONENTS)]


def _coupler_phi_a1(n_dof):
    """The coupler's rotation DOF at a1: its own (revolute, 16 DOFs) or shared with the crank (paper)."""
    return DOF["a1", "phi_coupler"] if n_dof == len(DOF) else DOF["a1", "phi"]


def _cross(u, v):
    return u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]


def _perp(u):
    return np.stack([-u[..., 1], u[..., 0]], axis=-1)


def mechanism_stiffness(a0, a1, b0, b1, q, crank, follower, joint_model="revolute",
                        coupler_stiffness_factor=1e6):
    """Unsupported global stiffness of the four-bar.

    Returns ``(K, labels, supports, element_data)``: K (..., n, n) with n = 15 (``"paper"``) or 16
    (``"revolute"``, extra DOF ``a1.phi_coupler``), the DOF labels (:data:`DOF` order), the DOFs
    held by the supports (:data:`SUPPORTS`) and ``{name: (dofs, ke)}`` per element.
    """
    if joint_model not in JOINT_MODELS:
        raise ValueError(f"joint_model must be one of {JOINT_MODELS}, got {joint_model!r}")
    if not (np.isfinite(coupler_stiffness_factor) and coupler_stiffness_factor > 0):
        raise ValueError("coupler_stiffness_factor must be finite and positive")
    P = dict(zip(NODES, np.broadcast_arrays(*(np.asarray(p, float) for p in (a0, a1, q, b1, b0)))))
    if P["a0"].shape[-1:] != (2,):
        raise ValueError("points must have shape (..., 2)")
    if not all(np.all(np.isfinite(p)) for p in P.values()):
        raise ValueError("points must be finite")
    links = {"crank a0-a1": ("a0", "a1"), "coupler a1-q": ("a1", "q"),
             "coupler q-b1": ("q", "b1"), "coupler a1-b1": ("a1", "b1"),
             "follower b0-b1": ("b0", "b1"), "ground a0-b0": ("a0", "b0")}
    lengths = {k: np.hypot(*np.moveaxis(P[j] - P[i], -1, 0)) for k, (i, j) in links.items()}
    size = np.max(np.stack(list(lengths.values())), axis=0)
    for name, L in lengths.items():
        if np.any(~(L > LENGTH_RTOL * size)):
            raise ValueError(f"{name} has zero length (coincident nodes)")
    Ec, Ac, Ic = section_properties(crank)
    Ef, Af, _ = section_properties(follower)
    labels = [f"{n}.{c}" for n, c in DOF]
    if joint_model == "revolute":
        labels[DOF["a1", "phi"]] = "a1.phi_crank"
    else:
        labels.pop()                  # the paper's welded a1: one rotation for crank and coupler
    a1c = _coupler_phi_a1(len(labels))

    def dofs(i, j, phi_i=None):
        return np.array(dof(i, "u", "v") + [DOF[i, "phi"] if phi_i is None else phi_i] + dof(j))

    Eq = coupler_stiffness_factor * Ec
    elements = {
        "crank": (dofs("a0", "a1"), element_stiffness(P["a0"], P["a1"], Ec, Ac, Ic, "crank a0-a1")),
        "coupler a1-q": (dofs("a1", "q", a1c),
                         element_stiffness(P["a1"], P["q"], Eq, Ac, Ic, "coupler a1-q")),
        "coupler q-b1": (dofs("q", "b1"),
                         element_stiffness(P["q"], P["b1"], Eq, Ac, Ic, "coupler q-b1")),
        "follower": (dofs("b0", "b1"),
                     element_stiffness(P["b0"], P["b1"], Ef, Af, None, "follower b0-b1")),
    }
    K = assemble(len(labels), elements.values())
    return K, tuple(labels), list(SUPPORTS), elements


@dataclass(frozen=True, eq=False)
class Deflection:
    """Result of :func:`deflect`. Arrays carry the leading (pose) dimensions of the inputs.

    ``nodes``: node -> (u, v, phi) (``"a1"`` carries the crank's rotation, ``"a1_coupler"`` the
    coupler's; they coincide for the paper model). ``reactions``: ``"a0"``/``"b0"`` -> (Rx, Ry, M),
    the forces the supports apply. ``follower_force``: axial force, positive = compression.
    ``drive_moment``: reaction moment at a0 = the torque the drive applies to the crank (CCW +).
    ``crank_tip_load``: force on the crank at a1; ``crank_transverse_load``: its eq-24 component
    ``R_a x a0a1/|a0a1|``. ``crank_tip_deflection``: displacement of a1 relative to a0 across the
    crank, positive in the sense of a positive ``crank_transverse_load`` (clockwise about a0), so
    that for the revolute model it equals ``cantilever_deflection(R_at, L, E, I)`` (eq 22), sign
    included. Coupler rigid-body motion, least
    squares over the translations of its nodes a1, q, b1: ``u(x) = coupler_translation +
    coupler_rotation * perp(x - coupler_center)``; ``coupler_fit_residual`` is the RMS distortion.
    ``coupler_points``: the given points moved by that (linearized, small-rotation) motion, so
    that the coupler nodes move by their nodal displacements; the O(rotation^2) stretch this
    implies is beyond the accuracy of the linear model. None when no points were given.
    ``K`` (unsupported), ``U``, ``dof_labels``; ``rcond``: reciprocal condition number of the
    Jacobi-scaled supported K (of the reduced system for a rigid coupler). A finite stiff coupler
    makes K ill-conditioned: forces (reactions, follower force, drive moment) are accurate to
    about ``eps / rcond * |F|`` (~1e-7 |F| for the paper's factor 1e6; the default rigid coupler
    avoids this). With a rigid coupler ``K`` holds the crank and follower elements only.
    """

    joint_model: str
    coupler_stiffness_factor: float
    nodes: dict
    reactions: dict
    follower_force: np.ndarray
    drive_moment: np.ndarray
    crank_tip_load: np.ndarray
    crank_transverse_load: np.ndarray
    crank_tip_deflection: np.ndarray
    crank_tip_deflection_magnitude: np.ndarray
    coupler_rotation: np.ndarray
    coupler_translation: np.ndarray
    coupler_center: np.ndarray
    coupler_fit_residual: np.ndarray
    coupler_points: np.ndarray | None
    K: np.ndarray
    U: np.ndarray
    dof_labels: tuple
    rcond: np.ndarray


def _solve_rigid_coupler(a1, q, b1, elements, labels, supports, f, joint_model):
    """``coupler_stiffness_factor=inf``: the coupler as an exactly rigid body (the limit the paper
    approximates with a modulus 10^6 times the crank's). Its nodes a1, q, b1 follow the small
    rigid motion ``(u_q, v_q, phi)`` of the coupler, ``u(x) = u_q + phi perp(x - q)``; the other
    DOFs stay. Only the crank and follower elements carry stiffness, so K keeps the conditioning
    of those two links. Returns ``(U, R, rcond, K)`` in the full DOFs."""
    n = len(labels)
    phi_c = _coupler_phi_a1(n)
    coupler_dofs = dof("a1", "u", "v") + dof("q") + dof("b1") + [phi_c]
    keep = [i for i in range(n) if i not in coupler_dofs]          # a0, (a1.phi_crank), b0
    m = len(keep) + 3
    batch = a1.shape[:-1]
    T = np.zeros(batch + (n, m))
    for col, i in enumerate(keep):
        T[..., i, col] = 1.0
    cu, cv, cp = m - 3, m - 2, m - 1                               # coupler u_q, v_q, phi
    for node, x in (("a1", a1), ("q", q), ("b1", b1)):
        r = x - q
        iu, iv = dof(node, "u", "v")
        T[..., iu, cu], T[..., iu, cp] = 1.0, -r[..., 1]
        T[..., iv, cv], T[..., iv, cp] = 1.0, r[..., 0]
    for i in (DOF["q", "phi"], DOF["b1", "phi"], phi_c):           # the coupler's rotations
        T[..., i, cp] = 1.0
    K = assemble(n, [elements["crank"], elements["follower"]])
    K = np.broadcast_to(K, batch + (n, n))
    Tt = np.swapaxes(T, -1, -2)            # T^T K T as matrix products (a 3-operand einsum: 30x slower)
    Kr = Tt @ K @ T
    fr = (Tt @ f[..., None])[..., 0]
    supports_r = [keep.index(i) for i in supports if i in keep]
    labels_r = [labels[i] for i in keep] + ["coupler.u", "coupler.v", "coupler.phi"]
    Ur, _, rcond = solve(Kr, fr, supports_r, labels_r, hint=f" [{joint_model} joint model, rigid coupler]")
    U = (T @ Ur[..., None])[..., 0]
    R = (K @ U[..., None])[..., 0] - f
    R[..., [i for i in range(n) if i not in supports]] = 0.0
    return U, R, rcond, K


def _rotation_mask(n_dof):
    """True at the rotation DOFs of an ``n_dof`` model (the phi of each node, and a1.phi_coupler)."""
    rot = np.zeros(n_dof, bool)
    rot[[DOF[nd, "phi"] for nd in NODES]] = True
    if n_dof == len(DOF):
        rot[DOF["a1", "phi_coupler"]] = True
    return rot


@dataclass(frozen=True)
class _Scales:
    """Reference scales of the nondimensional model: length ``L`` (the longest of crank, ground,
    follower and coupler sides, over all poses), origin ``a0``, modulus ``E`` (the crank's),
    force ``E L^2``. Back to the caller's units: ``u = L u~`` (rotations unchanged), forces
    ``E L^2 F~``, moments ``E L^3 M~``; stiffness ``E L`` (force/length), ``E L^2`` (mixed),
    ``E L^3`` (moment/rotation)."""

    origin: np.ndarray
    L: float
    E: float

    @classmethod
    def of(cls, a0, a1, b0, b1, q, crank):
        sides = [np.hypot(*np.moveaxis(v - u, -1, 0)) for u, v in ((a0, a1), (a0, b0), (b0, b1), (a1, q), (a1, b1))]
        L = float(np.max(sides))
        if not (np.isfinite(L) and L > 0):
            L = 1.0                  # all nodes coincide: mechanism_stiffness names the zero length
        return cls(origin=a0, L=L, E=section_properties(crank)[0])

    @property
    def force(self):
        return self.E * self.L ** 2

    def length(self, p):
        return (p - self.origin) / self.L

    def section(self, sec):
        E, A, _ = section_properties(sec)
        return (E / self.E, 2.0 * np.sqrt(A / np.pi) / self.L)

    def stiffness(self, K, rot):
        d = np.where(rot, self.L, 1.0)
        return K * (self.E * self.L) * d[:, None] * d[None, :]


def deflect(a0, a1, b0, b1, q, force, crank, follower, coupler_points=None,
            joint_model="revolute", coupler_stiffness_factor=np.inf):
    """Deflections of the four-bar ``a0, a1, b1, b0`` under ``force`` at coupler node ``q``.

    ``crank``/``follower``: solid round sections (``.E`` and ``.diameter``, or ``(E, d)``).
    ``coupler_points``: optional (..., k, 2) points on the coupler (e.g. p, q, r) to be moved.
    ``coupler_stiffness_factor``: the coupler's modulus over the crank's. The default ``inf``
    makes the coupler exactly rigid (condensed to its three rigid-body DOFs), the limit the paper
    approximates with 10^6 (pass ``1e6`` for its literal model): it avoids the ill-conditioning of
    a stiff coupler, and the revolute model's forces then match the statics to ~1e-12.
    Raises ValueError on zero-length links, coincident nodes or any other singular stiffness
    matrix, and :class:`fourbar.statics.LockupError` (a ValueError) at a lock-up (a1, b1, b0
    collinear to :data:`fourbar.statics.LOCKUP_TOL`; revolute model).
    """
    named = {n: point(v, n) for n, v in (("a0", a0), ("a1", a1), ("b0", b0), ("b1", b1), ("q", q), ("force", force))}
    try:
        a0, a1, b0, b1, q, force = np.broadcast_arrays(*named.values())
    except ValueError:
        raise ValueError("a0, a1, b0, b1, q and force must broadcast together; got shapes "
                         + ", ".join(f"{n} {v.shape}" for n, v in named.items())) from None
    try:
        factor = float(coupler_stiffness_factor)
    except (TypeError, ValueError):
        raise ValueError(f"coupler_stiffness_factor must be a positive number or inf, got {coupler_stiffness_factor!r}") from None
    if not factor > 0:
        raise ValueError(f"coupler_stiffness_factor must be positive (inf: exactly rigid coupler), got {factor!r}")
    if coupler_points is not None:
        coupler_points = array(coupler_points, "coupler_points", tail=(2,))
        if coupler_points.ndim < 2:
            raise ValueError(f"coupler_points must have shape (..., k, 2), got {coupler_points.shape}")
    for name, sec in (("crank", crank), ("follower", follower)):
        try:
            section_properties(sec)
        except ValueError as exc:
            raise ValueError(f"{name}: {exc}") from None
    rigid = factor == np.inf
    # Nondimensional model (lengths / L, moduli / E_crank, forces / (E_crank L^2)): every entry
    # of the solved system is then unchanged when all lengths are scaled consistently, so the
    # singularity and conditioning tests see the same numbers at any unit; mapped back below.
    sc = _Scales.of(a0, a1, b0, b1, q, crank)
    a0n, a1n, b0n, b1n, qn = (sc.length(p) for p in (a0, a1, b0, b1, q))
    K, labels, supports, elements = mechanism_stiffness(a0n, a1n, b0n, b1n, qn, sc.section(crank),
                                                         sc.section(follower), joint_model,
                                                         1.0 if rigid else coupler_stiffness_factor)
    if joint_model == "revolute":
        locked = lockup_mask(a0n, a1n, b0n, b1n, LOCKUP_TOL)      # the one lock-up test (fourbar.statics)
        if np.any(locked):
            where = _where(np.argwhere(np.atleast_1d(locked))[0]) if locked.ndim else ""
            raise LockupError(f"singular stiffness matrix{where}: lock-up, a1, b1 and b0 are "
                              "collinear (the follower cannot resist the coupler's rotation about a1)")
    n = K.shape[-1]
    f = np.zeros(K.shape[:-1])
    f[..., dof("q", "u", "v")] = force / sc.force
    if rigid:
        U, R, rcond, K = _solve_rigid_coupler(a1n, qn, b1n, elements, labels, supports, f, joint_model)
    else:
        U, R, rcond = solve(K, f, supports, labels, hint=f" [{joint_model} joint model]")
    # end forces in the nondimensional model, then everything back to the caller's units
    ends = {name: sc.force * np.einsum("...ij,...j->...i", ke, U[..., dofs])[..., 3:5]
            for name, (dofs, ke) in elements.items()}
    rot = _rotation_mask(n)
    U = np.where(rot, U, U * sc.L)                                  # u, v * L; phi unchanged
    R = np.where(rot, R * sc.force * sc.L, R * sc.force)            # forces, moments
    K = sc.stiffness(K, rot)

    nodes = {name: U[..., dof(name)] for name in NODES}
    nodes["a1_coupler"] = U[..., dof("a1", "u", "v") + [_coupler_phi_a1(n)]]
    reactions = {"a0": R[..., dof("a0")], "b0": R[..., dof("b0")]}

    def end_forces(name):            # forces applied to the element's second node (u2, v2), global axes
        return ends[name]

    e_f = (b1 - b0) / np.hypot(*np.moveaxis(b1 - b0, -1, 0))[..., None]
    follower_force = -np.sum(end_forces("follower") * e_f, axis=-1)
    L_c = np.hypot(*np.moveaxis(a1 - a0, -1, 0))
    e_c = (a1 - a0) / L_c[..., None]
    tip_load = end_forces("crank")
    # measured along -perp(e_c), the direction in which a positive R_at (eq 24) pushes the tip, so
    # that crank_tip_deflection has the sign of cantilever_deflection(R_at, ...) (eq 22)
    tip_defl = -np.sum((nodes["a1"][..., :2] - nodes["a0"][..., :2]) * _perp(e_c), axis=-1)

    X = np.stack([a1, q, b1], axis=-2)                              # coupler nodes
    Uc = np.stack([nodes["a1_coupler"][..., :2], nodes["q"][..., :2], nodes["b1"][..., :2]], axis=-2)
    c = X.mean(axis=-2)
    r = X - c[..., None, :]
    t = Uc.mean(axis=-2)
    w = np.sum(_cross(r, Uc), axis=-1) / np.sum(r * r, axis=(-2, -1))
    resid = Uc - t[..., None, :] - w[..., None, None] * _perp(r)
    resid = np.sqrt(np.mean(np.sum(resid ** 2, axis=-1), axis=-1))
    moved = None
    if coupler_points is not None:
        pts = np.asarray(coupler_points, float)
        if pts.ndim < 2 or pts.shape[-1] != 2:
            raise ValueError("coupler_points must have shape (..., k, 2)")
        moved = pts + t[..., None, :] + w[..., None, None] * _perp(pts - c[..., None, :])
    return Deflection(
        joint_model=joint_model, coupler_stiffness_factor=float(coupler_stiffness_factor),
        nodes=nodes, reactions=reactions, follower_force=follower_force,
        drive_moment=R[..., DOF["a0", "phi"]], crank_tip_load=tip_load,
        crank_transverse_load=_cross(tip_load, e_c), crank_tip_deflection=tip_defl,
        crank_tip_deflection_magnitude=np.abs(tip_defl), coupler_rotation=w,
        coupler_translation=t, coupler_center=c, coupler_fit_residual=resid,
        coupler_points=moved, K=K, U=U, dof_labels=labels, rcond=rcond)


def deflect_poses(a0, a1, b0, b1, q, force, crank, follower, coupler_points=None,
                  joint_model="revolute", coupler_stiffness_factor=np.inf):
    """:func:`deflect` for N poses at once: ``a1, b1, q`` (and optionally ``coupler_points``
    (N, k, 2)) per pose, shape (N, 2); ``a0, b0, force`` broadcast. Returns a list of N
    single-pose :class:`Deflection` (one vectorized solve; a singular pose is named by index)."""
    a1 = point(a1, "a1")
    if a1.ndim != 2:
        raise ValueError(f"a1 must have shape (N, 2) (one moving pivot per pose), got {a1.shape}")
    res = deflect(a0, a1, b0, b1, q, force, crank, follower, coupler_points, joint_model,
                  coupler_stiffness_factor)
    out = []
    for i in range(a1.shape[0]):
        kw = {}
        for name in Deflection.__dataclass_fields__:
            v = getattr(res, name)
            if isinstance(v, dict):
                v = {k: x[i] for k, x in v.items()}
            elif isinstance(v, np.ndarray):
                v = v[i]
            kw[name] = v
        out.append(Deflection(**kw))
    return out
