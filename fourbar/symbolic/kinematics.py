"""Selection conditions of section 7 as smooth margins: Grashof type, transmission angle, branch, order.

Links (EQUATIONS.md): crank ``r = |a1 - a0|``, coupler ``c = |b1 - a1|``, follower
``f = |b1 - b0|``, ground ``g = |b0 - a0|``; perimeter ``P = r + c + f + g``. Every margin below is
dimensionless and ``>= 0`` where the condition holds; written in the design vector
``X = (a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y)`` (the lengths replaced by the norms above) it is
smooth wherever no link has zero length, so the generated code gives it with its exact Jacobian
with respect to X (for the integrated synthesis, :mod:`fourbar.studies.integrated`): the margins
in the link lengths with their Jacobian in the lengths, times that of the lengths in X
(:func:`link_lengths_jacobian`; the Grashof, transmission and link margins), or directly in X
(branch, order, the transmission angle at a pose).

Grashof (section 7). With shortest link ``s``, longest ``l`` and the others ``p, q``, some link
turns fully relative to the others iff ``s + l <= p + q``; which one is input or output decides
the type: crank shortest gives a crank-rocker, ground shortest a double-crank (drag link),
coupler shortest a double-rocker, follower shortest a rocker-crank. The general condition needs
``min``/``max`` (not smooth), but "link k is a shortest link and the linkage is Grashof" is a set
of six smooth inequalities (:func:`grashof_margins`): ``L_o - L_k >= 0`` for the three other links
o, and ``L_k + L_o <= (sum of the remaining two)`` for each o. Given k shortest, the sum inequality
with o = the longest is Grashof's ``s + l <= p + q`` and implies the other two (``L_k <= L_m`` and
``L_o <= l``), so the six hold together iff k is shortest and the linkage is Grashof. Each is
divided by P. The largest, over k, of the smallest of k's three sum margins is exactly
``(p + q - s - l) / P`` (for k = s it is that; for any other k it is no larger), so the
classification and the change-point test need nothing else.

Transmission angle (section 7): the angle ``mu`` at b1 between coupler and follower, from the
law of cosines in the triangle a1 b1 b0, ``cos mu = (c^2 + f^2 - d^2) / (2 c f)`` with the
diagonal ``d = |a1 - b0|`` (:func:`transmission_cos`). From the triangle a0 a1 b0,
``d^2 = r^2 + g^2 - 2 r g cos(phi)`` (phi: crank angle from the ground line), so over a full turn
of the crank d runs from ``|g - r|`` (phi = 0) to ``g + r`` (phi = pi), and since cos mu falls as d
grows, ``mu`` is smallest at ``d = |g - r|`` and largest at ``d = g + r``. The margins
(:func:`transmission_margins`) are taken **in cos mu**: ``cos(mu_min) - cos mu(|g - r|)`` and
``cos mu(g + r) - cos(mu_max)`` (limits in radians). Since ``d^2 = (g - r)^2`` needs no ``|.|``,
both are polynomials in the lengths over ``2 c f``: smooth and finite even where the loop cannot
close at a dead centre (|cos mu| > 1), where an angle ``arccos`` would be undefined and its
derivative infinite at the toggles (mu = 0, 180 deg). Near the usual limits the two scales agree
to the factor ``sin mu`` (0.64 at 40 and 140 deg).

Branch: ``sin`` of the angle at a1_j from ``b0 - a1_j`` to ``b1_j - a1_j`` (``a1_j = D_j a1``,
``b1_j = D_j b1``, pose j, eq 3): ``(b0 - a1_j) x (b1_j - a1_j) / (|.| |.|)`` (:func:`branch_sine`).
Its sign is the assembly branch at pose j (the sign :meth:`fourbar.kinematics.FourBar.crank_angles`
uses); no branch defect means one sign at every pose, so ``s * sine >= margin`` for the branch s.

Link length: ``(L_k - min_link) / P >= 0`` for every link (:func:`link_margins`), a designer's
shortest buildable link.

Order: the crank vector ``w_j = D_j a1 - a0`` at pose j. From pose j to pose k the crank turns by
the angle ``atan2(w_j x w_k, w_j . w_k)`` in (-pi, pi]; ``w_j x w_k / (|w_j| |w_k|)`` is its sine
(:func:`order_step`). The poses are met in order by a crank turning in direction s (+1 CCW) when
every step has ``s * sine > 0`` (turns that way, by less than half a turn) and the steps add up
to less than a full turn, ``2 pi - s * sum(angle) > 0``.
"""
import sympy as sp

from .common import X, a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, cross, displacement_matrix_symbolic, moved, vec

#: Link lengths (positive), in the order of :data:`LINKS`, and the diagonal d = |a1 - b0|.
crank, coupler, follower, ground, diagonal = sp.symbols("crank coupler follower ground diagonal", positive=True)
LENGTHS = (crank, coupler, follower, ground)
LINKS = ("crank", "coupler", "follower", "ground")
#: Transmission-angle limits (radians).
mu_min, mu_max = sp.symbols("mu_min mu_max", positive=True)
#: The free entries of a second pose's displacement matrix (pose k of an order step j -> k).
e11, e12, e13, e21, e22, e23 = sp.symbols("e11 e12 e13 e21 e22 e23", real=True)
EENTRIES = (e11, e12, e13, e21, e22, e23)

_A0, _A1, _B0, _B1 = vec(a0x, a0y), vec(a1x, a1y), vec(b0x, b0y), vec(b1x, b1y)


def _norm(u):
    return sp.sqrt(u.dot(u))


def link_lengths():
    """The four link lengths as norms of differences of X: a dict length symbol -> expression."""
    return {crank: _norm(_A1 - _A0), coupler: _norm(_B1 - _A1), follower: _norm(_B1 - _B0),
            ground: _norm(_B0 - _A0)}


def link_lengths_jacobian():
    """The 4 x 8 Jacobian of the link lengths (:data:`LENGTHS` order) with respect to X: a margin
    ``m(L)`` in the lengths has ``dm/dX = dm/dL dL/dX`` (the integrated synthesis composes the two
    generated factors, :func:`length_jacobian`, so the norms are taken once for all the margins)."""
    ll = link_lengths()
    return sp.Matrix([ll[L] for L in LENGTHS]).jacobian(sp.Matrix(X))


def length_jacobian(output):
    """Jacobian of a column of expressions in the link lengths with respect to :data:`LENGTHS`."""
    return output.jacobian(sp.Matrix(LENGTHS))


def grashof_margins(shortest):
    """The six margins (column, divided by the perimeter) that are all >= 0 iff link
    ``LINKS[shortest]`` is a shortest link and ``s + l <= p + q`` (module notes). Order: the three
    ``(L_o - L_k) / P`` for the other links o in :data:`LINKS` order, then the three
    ``(sum of the remaining two - L_k - L_o) / P`` for the same o."""
    k = LENGTHS[shortest]
    others = [L for L in LENGTHS if L is not k]
    P = sum(LENGTHS)
    out = [(o - k) / P for o in others]
    for o in others:
        p, q = (m for m in others if m is not o)
        out.append((p + q - k - o) / P)
    return sp.Matrix(out)


#: The shortest link length allowed (a design requirement; same unit as X).
min_link = sp.symbols("min_link", positive=True)


def link_margins():
    """``(L_k - min_link) / P`` for the four links in :data:`LINKS` order (P the perimeter): all
    >= 0 iff no link is shorter than ``min_link``; dimensionless, and of the scale of the Grashof
    margins."""
    P = sum(LENGTHS)
    return sp.Matrix([(L - min_link) / P for L in LENGTHS])


def grashof_table():
    """All four sets of :func:`grashof_margins` as a 4 x 6 matrix, row k = link k shortest."""
    return sp.Matrix.vstack(*(grashof_margins(k).T for k in range(4)))


def transmission_cos():
    """``cos mu = (c^2 + f^2 - d^2) / (2 c f)`` (law of cosines in the triangle a1 b1 b0)."""
    return (coupler**2 + follower**2 - diagonal**2) / (2 * coupler * follower)


def transmission_margins():
    """(cos(mu_min) - cos mu at d = |g - r|, cos mu at d = g + r - cos(mu_max)), in the lengths;
    both >= 0 iff mu_min <= mu <= mu_max over a full turn of a fully rotating crank."""
    cos_mu = transmission_cos()
    lo = cos_mu.xreplace({diagonal: ground - crank})     # d^2 = (g - r)^2: no |.| needed
    hi = cos_mu.xreplace({diagonal: ground + crank})
    return sp.Matrix([sp.cos(mu_min) - lo, hi - sp.cos(mu_max)])


def branch_sine():
    """``(b0 - a1_j) x (b1_j - a1_j) / (|.| |.|)`` at the pose of D = (d11 .. d23)."""
    D = displacement_matrix_symbolic()
    a1j, b1j = moved(D, _A1), moved(D, _B1)
    u, v = _B0 - a1j, b1j - a1j
    return cross(u, v) / (_norm(u) * _norm(v))


def pose_transmission_margins():
    """At the crank angle of pose j (D = d11 .. d23): ``(cos(mu_min) - cos mu_j, cos mu_j - cos(mu_max))``
    with ``cos mu_j = (c^2 + f^2 - d_j^2) / (2 c f)``, ``d_j = |D a1 - b0|`` and the coupler and
    follower lengths c, f of pose 1: the mechanism's own transmission angle with its crank at
    ``D a1`` (whatever b1 the displacement implies); both >= 0 iff mu_min <= mu_j <= mu_max. For a
    linkage driven over part of a turn (a rocking input) the transmission angle is limited over the
    motion used, so it is asked at the poses and where the motion passes the ground line."""
    D = displacement_matrix_symbolic()
    c, f = _norm(_B1 - _A1), _norm(_B1 - _B0)
    d = _norm(moved(D, _A1) - _B0)
    cos_mu = transmission_cos().xreplace({coupler: c, follower: f, diagonal: d})
    return sp.Matrix([sp.cos(mu_min) - cos_mu, cos_mu - sp.cos(mu_max)])


def order_step():
    """(sine, angle) of the crank's turn from pose j (d11 .. d23) to pose k (e11 .. e23):
    ``w_j x w_k / (|w_j| |w_k|)`` and ``atan2(w_j x w_k, w_j . w_k)``, ``w = D a1 - a0``."""
    E = sp.Matrix([[e11, e12, e13], [e21, e22, e23], [0, 0, 1]])
    wj, wk = moved(displacement_matrix_symbolic(), _A1) - _A0, moved(E, _A1) - _A0
    y = cross(wj, wk)
    return sp.Matrix([y / (_norm(wj) * _norm(wk)), sp.atan2(y, wj.dot(wk))])


def jacobian(output):
    """Jacobian of a column of expressions (or gradient of one expression) with respect to X."""
    if isinstance(output, sp.MatrixBase):
        return output.jacobian(sp.Matrix(X))
    return sp.Matrix([sp.diff(output, x) for x in X])
