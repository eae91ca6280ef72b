# GENERATED FILE: do not edit by hand.
# Source: fourbar/symbolic/kinematics.py
# Written by fourbar.codegen with sympy 1.14.0.
# Regenerate with: python -m fourbar.codegen   (check with: python -m fourbar.codegen --check)

"""Selection conditions of section 7 as smooth margins (>= 0 where they hold): Grashof type,
transmission angle, branch and order; in the link lengths (with their Jacobians in the lengths and
the lengths' in X), and in X with exact Jacobians.

Generated from ``fourbar/symbolic/kinematics.py``; see that module for the derivation.
"""
import numpy


def _as_arrays(*args):
    return [numpy.asarray(a, dtype=float) for a in args]


def _broadcast_shape(*args):
    # numpy.broadcast (arrays, at most 64) is several times faster than numpy.broadcast_shapes
    return numpy.broadcast(*args).shape if len(args) <= 32 else numpy.broadcast_shapes(*(a.shape for a in args))


def grashof_margins(crank, coupler, follower, ground):
    """Row k (crank, coupler, follower, ground): six margins / perimeter, all >= 0 iff link k is a
    shortest link and s + l <= p + q; (L_o - L_k) for the other links o, then
    (sum of the remaining two - L_k - L_o) for the same o. Shape (..., 4, 6).
    """
    crank, coupler, follower, ground = _as_arrays(crank, coupler, follower, ground)
    x0 = coupler - crank
    x1 = (coupler + crank + follower + ground)**(-1.0)
    x2 = x0*x1
    x3 = -follower
    x4 = crank + x3
    x5 = x1*x4
    x6 = -ground
    x7 = x1*(crank + x6)
    x8 = coupler + x6
    x9 = x1*(x4 + x8)
    x10 = -x9
    x11 = x1*(ground + x0 + x3)
    x12 = follower + x6
    x13 = x1*(x0 + x12)
    x14 = x1*(coupler + x3)
    x15 = x1*x8
    x16 = -x13
    x17 = -x11
    x18 = x1*x12
    out = numpy.empty(_broadcast_shape(crank, coupler, follower, ground) + (4, 6))
    out[..., 0, 0] = x2
    out[..., 0, 1] = -x5
    out[..., 0, 2] = -x7
    out[..., 0, 3] = x10
    out[..., 0, 4] = x11
    out[..., 0, 5] = x13
    out[..., 1, 0] = -x2
    out[..., 1, 1] = -x14
    out[..., 1, 2] = -x15
    out[..., 1, 3] = x10
    out[..., 1, 4] = x16
    out[..., 1, 5] = x17
    out[..., 2, 0] = x5
    out[..., 2, 1] = x14
    out[..., 2, 2] = -x18
    out[..., 2, 3] = x11
    out[..., 2, 4] = x16
    out[..., 2, 5] = x9
    out[..., 3, 0] = x7
    out[..., 3, 1] = x15
    out[..., 3, 2] = x18
    out[..., 3, 3] = x13
    out[..., 3, 4] = x17
    out[..., 3, 5] = x9
    return out


def transmission_cos(coupler, follower, diagonal):
    """cos mu = (c^2 + f^2 - d^2) / (2 c f), the transmission angle at b1 from d = |a1 - b0|.
    """
    coupler, follower, diagonal = _as_arrays(coupler, follower, diagonal)
    out = numpy.empty(_broadcast_shape(coupler, follower, diagonal) + ())
    out[...] = (1/2)*(coupler**2 - diagonal**2 + follower**2)/(coupler*follower)
    return out


def link_lengths(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y):
    """(crank, coupler, follower, ground) lengths of the design X; shape (..., 4).
    """
    a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y = _as_arrays(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y)
    x0 = -b1x
    x1 = -b1y
    out = numpy.empty(_broadcast_shape(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y) + (4,))
    out[..., 0] = numpy.sqrt((a0x - a1x)**2 + (a0y - a1y)**2)
    out[..., 1] = numpy.sqrt((a1x + x0)**2 + (a1y + x1)**2)
    out[..., 2] = numpy.sqrt((b0x + x0)**2 + (b0y + x1)**2)
    out[..., 3] = numpy.sqrt((a0x - b0x)**2 + (a0y - b0y)**2)
    return out


def link_lengths_jacobian(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y):
    """Exact Jacobian of link_lengths with respect to X; shape (..., 4, 8).
    """
    a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y = _as_arrays(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y)
    x0 = a0x - a1x
    x1 = a0y - a1y
    x2 = 1/numpy.sqrt(x0**2 + x1**2)
    x3 = x0*x2
    x4 = x1*x2
    x5 = -b1x
    x6 = a1x + x5
    x7 = -b1y
    x8 = a1y + x7
    x9 = 1/numpy.sqrt(x6**2 + x8**2)
    x10 = x6*x9
    x11 = x8*x9
    x12 = b0x + x5
    x13 = b0y + x7
    x14 = 1/numpy.sqrt(x12**2 + x13**2)
    x15 = x12*x14
    x16 = x13*x14
    x17 = a0x - b0x
    x18 = a0y - b0y
    x19 = 1/numpy.sqrt(x17**2 + x18**2)
    x20 = x17*x19
    x21 = x18*x19
    out = numpy.empty(_broadcast_shape(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y) + (4, 8))
    out[..., 0, 0] = x3
    out[..., 0, 1] = x4
    out[..., 0, 2] = -x3
    out[..., 0, 3] = -x4
    out[..., 0, 4] = 0
    out[..., 0, 5] = 0
    out[..., 0, 6] = 0
    out[..., 0, 7] = 0
    out[..., 1, 0] = 0
    out[..., 1, 1] = 0
    out[..., 1, 2] = x10
    out[..., 1, 3] = x11
    out[..., 1, 4] = 0
    out[..., 1, 5] = 0
    out[..., 1, 6] = -x10
    out[..., 1, 7] = -x11
    out[..., 2, 0] = 0
    out[..., 2, 1] = 0
    out[..., 2, 2] = 0
    out[..., 2, 3] = 0
    out[..., 2, 4] = x15
    out[..., 2, 5] = x16
    out[..., 2, 6] = -x15
    out[..., 2, 7] = -x16
    out[..., 3, 0] = x20
    out[..., 3, 1] = x21
    out[..., 3, 2] = 0
    out[..., 3, 3] = 0
    out[..., 3, 4] = -x20
    out[..., 3, 5] = -x21
    out[..., 3, 6] = 0
    out[..., 3, 7] = 0
    return out


def crank_rocker_margins(crank, coupler, follower, ground):
    """Crank-rocker Grashof margins (row 0 of grashof_margins) in the link lengths; shape (..., 6).
    """
    crank, coupler, follower, ground = _as_arrays(crank, coupler, follower, ground)
    x0 = coupler - crank
    x1 = (coupler + crank + follower + ground)**(-1.0)
    x2 = -follower
    x3 = crank + x2
    x4 = -ground
    out = numpy.empty(_broadcast_shape(crank, coupler, follower, ground) + (6,))
    out[..., 0] = x0*x1
    out[..., 1] = -x1*x3
    out[..., 2] = -x1*(crank + x4)
    out[..., 3] = -x1*(coupler + x3 + x4)
    out[..., 4] = x1*(ground + x0 + x2)
    out[..., 5] = x1*(follower + x0 + x4)
    return out


def crank_rocker_length_jacobian(crank, coupler, follower, ground):
    """Exact Jacobian of crank_rocker_margins with respect to the link lengths; shape (..., 6, 4).
    """
    crank, coupler, follower, ground = _as_arrays(crank, coupler, follower, ground)
    x0 = coupler + crank + follower + ground
    x1 = x0**(-1.0)
    x2 = coupler - crank
    x3 = x1*x2
    x4 = x0**(-2.0)
    x5 = -x2*x4
    x6 = -follower
    x7 = crank + x6
    x8 = x1*x7
    x9 = x4*x7
    x10 = -ground
    x11 = crank + x10
    x12 = x1*x11
    x13 = x11*x4
    x14 = x1*(coupler + x10 + x7)
    x15 = x1*(x14 - 1)
    x16 = x1*(x14 + 1)
    x17 = x1*(ground + x2 + x6)
    x18 = -x1*(x17 + 1)
    x19 = x1*(1 - x17)
    x20 = x1*(follower + x10 + x2)
    x21 = -x1*(x20 + 1)
    x22 = x1*(1 - x20)
    out = numpy.empty(_broadcast_shape(crank, coupler, follower, ground) + (6, 4))
    out[..., 0, 0] = -x1*(x3 + 1)
    out[..., 0, 1] = x1*(1 - x3)
    out[..., 0, 2] = x5
    out[..., 0, 3] = x5
    out[..., 1, 0] = x1*(x8 - 1)
    out[..., 1, 1] = x9
    out[..., 1, 2] = x1*(x8 + 1)
    out[..., 1, 3] = x9
    out[..., 2, 0] = x1*(x12 - 1)
    out[..., 2, 1] = x13
    out[..., 2, 2] = x13
    out[..., 2, 3] = x1*(x12 + 1)
    out[..., 3, 0] = x15
    out[..., 3, 1] = x15
    out[..., 3, 2] = x16
    out[..., 3, 3] = x16
    out[..., 4, 0] = x18
    out[..., 4, 1] = x19
    out[..., 4, 2] = x18
    out[..., 4, 3] = x19
    out[..., 5, 0] = x21
    out[..., 5, 1] = x22
    out[..., 5, 2] = x22
    out[..., 5, 3] = x21
    return out


def double_crank_margins(crank, coupler, follower, ground):
    """Double-crank (drag link) Grashof margins (row 3 of grashof_margins) in the link lengths;
    shape (..., 6).
    """
    crank, coupler, follower, ground = _as_arrays(crank, coupler, follower, ground)
    x0 = -ground
    x1 = crank + x0
    x2 = coupler + ground
    x3 = (crank + follower + x2)**(-1.0)
    x4 = coupler + x0
    x5 = -crank
    x6 = -follower
    out = numpy.empty(_broadcast_shape(crank, coupler, follower, ground) + (6,))
    out[..., 0] = x1*x3
    out[..., 1] = x3*x4
    out[..., 2] = x3*(follower + x0)
    out[..., 3] = x3*(follower + x4 + x5)
    out[..., 4] = -x3*(x2 + x5 + x6)
    out[..., 5] = x3*(coupler + x1 + x6)
    return out


def double_crank_length_jacobian(crank, coupler, follower, ground):
    """Exact Jacobian of double_crank_margins with respect to the link lengths; shape (..., 6, 4).
    """
    crank, coupler, follower, ground = _as_arrays(crank, coupler, follower, ground)
    x0 = coupler + ground
    x1 = crank + follower + x0
    x2 = x1**(-1.0)
    x3 = -ground
    x4 = crank + x3
    x5 = x2*x4
    x6 = x1**(-2.0)
    x7 = -x4*x6
    x8 = coupler + x3
    x9 = -x6*x8
    x10 = x2*x8
    x11 = follower + x3
    x12 = -x11*x6
    x13 = x11*x2
    x14 = -crank
    x15 = x2*(follower + x14 + x8)
    x16 = -x2*(x15 + 1)
    x17 = x2*(1 - x15)
    x18 = -follower
    x19 = x2*(x0 + x14 + x18)
    x20 = x2*(x19 + 1)
    x21 = x2*(x19 - 1)
    x22 = x2*(coupler + x18 + x4)
    x23 = x2*(1 - x22)
    x24 = -x2*(x22 + 1)
    out = numpy.empty(_broadcast_shape(crank, coupler, follower, ground) + (6, 4))
    out[..., 0, 0] = x2*(1 - x5)
    out[..., 0, 1] = x7
    out[..., 0, 2] = x7
    out[..., 0, 3] = -x2*(x5 + 1)
    out[..., 1, 0] = x9
    out[..., 1, 1] = x2*(1 - x10)
    out[..., 1, 2] = x9
    out[..., 1, 3] = -x2*(x10 + 1)
    out[..., 2, 0] = x12
    out[..., 2, 1] = x12
    out[..., 2, 2] = x2*(1 - x13)
    out[..., 2, 3] = -x2*(x13 + 1)
    out[..., 3, 0] = x16
    out[..., 3, 1] = x17
    out[..., 3, 2] = x17
    out[..., 3, 3] = x16
    out[..., 4, 0] = x20
    out[..., 4, 1] = x21
    out[..., 4, 2] = x20
    out[..., 4, 3] = x21
    out[..., 5, 0] = x23
    out[..., 5, 1] = x23
    out[..., 5, 2] = x24
    out[..., 5, 3] = x24
    return out


def link_margins(crank, coupler, follower, ground, min_link):
    """(L_k - min_link) / perimeter for crank, coupler, follower, ground: all >= 0 iff no link is
    shorter than min_link. Shape (..., 4).
    """
    crank, coupler, follower, ground, min_link = _as_arrays(crank, coupler, follower, ground, min_link)
    x0 = -min_link
    x1 = (coupler + crank + follower + ground)**(-1.0)
    out = numpy.empty(_broadcast_shape(crank, coupler, follower, ground, min_link) + (4,))
    out[..., 0] = x1*(crank + x0)
    out[..., 1] = x1*(coupler + x0)
    out[..., 2] = x1*(follower + x0)
    out[..., 3] = x1*(ground + x0)
    return out


def link_margins_length_jacobian(crank, coupler, follower, ground, min_link):
    """Exact Jacobian of link_margins with respect to the link lengths; shape (..., 4, 4).
    """
    crank, coupler, follower, ground, min_link = _as_arrays(crank, coupler, follower, ground, min_link)
    x0 = coupler + crank + follower + ground
    x1 = x0**(-1.0)
    x2 = -min_link
    x3 = crank + x2
    x4 = x0**(-2.0)
    x5 = -x3*x4
    x6 = coupler + x2
    x7 = -x4*x6
    x8 = follower + x2
    x9 = -x4*x8
    x10 = ground + x2
    x11 = -x10*x4
    out = numpy.empty(_broadcast_shape(crank, coupler, follower, ground, min_link) + (4, 4))
    out[..., 0, 0] = x1*(-x1*x3 + 1)
    out[..., 0, 1] = x5
    out[..., 0, 2] = x5
    out[..., 0, 3] = x5
    out[..., 1, 0] = x7
    out[..., 1, 1] = x1*(-x1*x6 + 1)
    out[..., 1, 2] = x7
    out[..., 1, 3] = x7
    out[..., 2, 0] = x9
    out[..., 2, 1] = x9
    out[..., 2, 2] = x1*(-x1*x8 + 1)
    out[..., 2, 3] = x9
    out[..., 3, 0] = x11
    out[..., 3, 1] = x11
    out[..., 3, 2] = x11
    out[..., 3, 3] = x1*(-x1*x10 + 1)
    return out


def transmission_margins(crank, coupler, follower, ground, mu_min, mu_max):
    """(cos(mu_min) - cos mu at d = |g - r|, cos mu at d = g + r - cos(mu_max)) in the link lengths,
    limits in radians: both >= 0 iff mu_min <= mu <= mu_max over a full turn of the crank.
    Shape (..., 2).
    """
    crank, coupler, follower, ground, mu_min, mu_max = _as_arrays(crank, coupler, follower, ground, mu_min, mu_max)
    x0 = coupler**2 + follower**2
    x1 = coupler**(-1.0)
    x2 = follower**(-1.0)
    out = numpy.empty(_broadcast_shape(crank, coupler, follower, ground, mu_min, mu_max) + (2,))
    out[..., 0] = -1/2*x1*x2*(x0 - (crank - ground)**2) + numpy.cos(mu_min)
    out[..., 1] = (1/2)*x1*x2*(x0 - (crank + ground)**2) - numpy.cos(mu_max)
    return out


def transmission_length_jacobian(crank, coupler, follower, ground, mu_min, mu_max):
    """Exact Jacobian of transmission_margins with respect to the link lengths; shape (..., 2, 4).
    """
    crank, coupler, follower, ground, mu_min, mu_max = _as_arrays(crank, coupler, follower, ground, mu_min, mu_max)
    x0 = crank - ground
    x1 = follower**(-1.0)
    x2 = coupler**(-1.0)
    x3 = x1*x2
    x4 = x0*x3
    x5 = coupler**2
    x6 = x5**(-1.0)
    x7 = follower**2
    x8 = x5 + x7
    x9 = -x0**2 + x8
    x10 = x7**(-1.0)
    x11 = crank + ground
    x12 = -x11*x3
    x13 = -1/2*x11**2 + (1/2)*x8
    out = numpy.empty(_broadcast_shape(crank, coupler, follower, ground, mu_min, mu_max) + (2, 4))
    out[..., 0, 0] = x4
    out[..., 0, 1] = x1*((1/2)*x6*x9 - 1)
    out[..., 0, 2] = x2*((1/2)*x10*x9 - 1)
    out[..., 0, 3] = -x4
    out[..., 1, 0] = x12
    out[..., 1, 1] = x1*(-x13*x6 + 1)
    out[..., 1, 2] = x2*(-x10*x13 + 1)
    out[..., 1, 3] = x12
    return out


def pose_transmission_margins(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23, mu_min, mu_max):
    """(cos(mu_min) - cos mu_j, cos mu_j - cos(mu_max)), mu_j the transmission angle with the crank at D a1
    (from d_j = |D a1 - b0| and pose 1's c, f; limits in radians): both >= 0 iff mu_min <= mu_j <= mu_max.
    Shape (..., 2).
    """
    a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23, mu_min, mu_max = _as_arrays(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23, mu_min, mu_max)
    x0 = -b1x
    x1 = -b1y
    x2 = (a1x + x0)**2 + (a1y + x1)**2
    x3 = (b0x + x0)**2 + (b0y + x1)**2
    x4 = -1/2*(x2 + x3 - (a1x*d11 + a1y*d12 - b0x + d13)**2 - (a1x*d21 + a1y*d22 - b0y + d23)**2)/(numpy.sqrt(x2)*numpy.sqrt(x3))
    out = numpy.empty(_broadcast_shape(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23, mu_min, mu_max) + (2,))
    out[..., 0] = x4 + numpy.cos(mu_min)
    out[..., 1] = -x4 - numpy.cos(mu_max)
    return out


def pose_transmission_jacobian(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23, mu_min, mu_max):
    """Exact Jacobian of pose_transmission_margins with respect to X; shape (..., 2, 8).
    """
    a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23, mu_min, mu_max = _as_arrays(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23, mu_min, mu_max)
    x0 = -b0x
    x1 = a1x*d11 + a1y*d12 + d13
    x2 = x0 + x1
    x3 = -b0y
    x4 = a1x*d21 + a1y*d22 + d23
    x5 = x3 + x4
    x6 = -b1x
    x7 = a1x + x6
    x8 = -b1y
    x9 = a1y + x8
    x10 = x7**2 + x9**2
    x11 = b0x + x6
    x12 = b0y + x8
    x13 = x11**2 + x12**2
    x14 = (1/2)*x10 + (1/2)*x13 - 1/2*x2**2 - 1/2*x5**2
    x15 = x14/x10
    x16 = -a1x + x15*x7
    x17 = 1/(numpy.sqrt(x10)*numpy.sqrt(x13))
    x18 = x17*(b1x + d11*x2 + d21*x5 + x16)
    x19 = -a1y + x15*x9
    x20 = x17*(b1y + d12*x2 + d22*x5 + x19)
    x21 = x14/x13
    x22 = x11*x21
    x23 = x1 - x22 + x6
    x24 = x12*x21
    x25 = -x24 + x4 + x8
    x26 = 2*b1x + x0 + x16 + x22
    x27 = 2*b1y + x19 + x24 + x3
    out = numpy.empty(_broadcast_shape(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23, mu_min, mu_max) + (2, 8))
    out[..., 0, 0] = 0
    out[..., 0, 1] = 0
    out[..., 0, 2] = x18
    out[..., 0, 3] = x20
    out[..., 0, 4] = -x17*x23
    out[..., 0, 5] = -x17*x25
    out[..., 0, 6] = -x17*x26
    out[..., 0, 7] = -x17*x27
    out[..., 1, 0] = 0
    out[..., 1, 1] = 0
    out[..., 1, 2] = -x18
    out[..., 1, 3] = -x20
    out[..., 1, 4] = x17*x23
    out[..., 1, 5] = x17*x25
    out[..., 1, 6] = x17*x26
    out[..., 1, 7] = x17*x27
    return out


def branch_sine(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23):
    """(b0 - a1_j) x (b1_j - a1_j) / (|.| |.|) at the pose of D (a1_j = D a1, b1_j = D b1): its sign is
    the assembly branch there. Shape (...).
    """
    a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23 = _as_arrays(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23)
    x0 = a1x*d11 + a1y*d12
    x1 = -b0x + d13 + x0
    x2 = a1x*d21 + a1y*d22
    x3 = -b0y + d23 + x2
    x4 = -b1x*d11 - b1y*d12 + x0
    x5 = -b1x*d21 - b1y*d22 + x2
    out = numpy.empty(_broadcast_shape(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23) + ())
    out[...] = (x1*x5 - x3*x4)/(numpy.sqrt(x1**2 + x3**2)*numpy.sqrt(x4**2 + x5**2))
    return out


def branch_sine_gradient(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23):
    """Exact gradient of branch_sine with respect to X; shape (..., 8).
    """
    a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23 = _as_arrays(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23)
    x0 = a1x*d21
    x1 = a1y*d22
    x2 = x0 + x1
    x3 = -b0y + d23 + x2
    x4 = a1x*d11 + a1y*d12
    x5 = -b0x + d13 + x4
    x6 = -b1x*d11 - b1y*d12 + x4
    x7 = b1x*d21
    x8 = b1y*d22
    x9 = x2 - x7 - x8
    x10 = x3**2 + x5**2
    x11 = -x3*x6 + x5*x9
    x12 = x11/x10
    x13 = x6**2 + x9**2
    x14 = x11/x13
    x15 = 1/(numpy.sqrt(x10)*numpy.sqrt(x13))
    x16 = -x3
    x17 = -x5
    x18 = -x6
    x19 = -x9
    out = numpy.empty(_broadcast_shape(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23) + (8,))
    out[..., 0] = 0
    out[..., 1] = 0
    out[..., 2] = -x15*(d11*x3 - d11*x9 - d21*x5 + d21*x6 + x12*(d11*x5 + d21*x3) + x14*(d11*x6 + d21*x9))
    out[..., 3] = -x15*(d12*x3 - d12*x9 - d22*x5 + d22*x6 + x12*(d12*x5 + d22*x3) + x14*(d12*x6 + d22*x9))
    out[..., 4] = x15*(-x0 - x1 + x12*x5 + x7 + x8)
    out[..., 5] = x15*(x12*x3 + x6)
    out[..., 6] = -x15*(d11*x16 - d21*x17 + x14*(d11*x18 + d21*x19))
    out[..., 7] = -x15*(d12*x16 - d22*x17 + x14*(d12*x18 + d22*x19))
    return out


def order_step(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23, e11, e12, e13, e21, e22, e23):
    """(sine, angle) of the crank's turn from pose j (D = d11..d23) to pose k (E = e11..e23):
    w_j x w_k / (|w_j| |w_k|) and atan2(w_j x w_k, w_j . w_k), w = D a1 - a0. Shape (..., 2).
    """
    a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23, e11, e12, e13, e21, e22, e23 = _as_arrays(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23, e11, e12, e13, e21, e22, e23)
    x0 = -a0x
    x1 = a1x*d11 + a1y*d12 + d13 + x0
    x2 = -a0y
    x3 = a1x*d21 + a1y*d22 + d23 + x2
    x4 = a1x*e11 + a1y*e12 + e13 + x0
    x5 = a1x*e21 + a1y*e22 + e23 + x2
    x6 = x1*x5 - x3*x4
    out = numpy.empty(_broadcast_shape(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23, e11, e12, e13, e21, e22, e23) + (2,))
    out[..., 0] = x6/(numpy.sqrt(x1**2 + x3**2)*numpy.sqrt(x4**2 + x5**2))
    out[..., 1] = numpy.arctan2(x6, x1*x4 + x3*x5)
    return out


def order_step_jacobian(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23, e11, e12, e13, e21, e22, e23):
    """Exact Jacobian of order_step with respect to X; shape (..., 2, 8).
    """
    a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23, e11, e12, e13, e21, e22, e23 = _as_arrays(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23, e11, e12, e13, e21, e22, e23)
    x0 = -a0x
    x1 = a1x*d11
    x2 = a1y*d12
    x3 = d13 + x1 + x2
    x4 = x0 + x3
    x5 = -a0y
    x6 = a1x*e21
    x7 = a1y*e22
    x8 = e23 + x6 + x7
    x9 = x5 + x8
    x10 = a1x*e11
    x11 = a1y*e12
    x12 = e13 + x10 + x11
    x13 = x0 + x12
    x14 = a1x*d21 + a1y*d22 + d23
    x15 = x14 + x5
    x16 = -x13*x15 + x4*x9
    x17 = x15**2 + x4**2
    x18 = x16/x17
    x19 = x13**2 + x9**2
    x20 = x16/x19
    x21 = -e23 + x14 - x6 - x7
    x22 = 1/(numpy.sqrt(x17)*numpy.sqrt(x19))
    x23 = d21*x13
    x24 = e11*x15
    x25 = d22*x13
    x26 = e12*x15
    x27 = x13*x4 + x15*x9
    x28 = (x16**2 + x27**2)**(-1.0)
    out = numpy.empty(_broadcast_shape(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23, e11, e12, e13, e21, e22, e23) + (2, 8))
    out[..., 0, 0] = x22*(x13*x20 + x18*x4 + x21)
    out[..., 0, 1] = x22*(-d13 - x1 + x12 + x15*x18 - x2 + x20*x9)
    out[..., 0, 2] = x22*(d11*x9 + e21*x4 - x18*(d11*x4 + d21*x15) - x20*(e11*x13 + e21*x9) - x23 - x24)
    out[..., 0, 3] = x22*(d12*x9 + e22*x4 - x18*(d12*x4 + d22*x15) - x20*(e12*x13 + e22*x9) - x25 - x26)
    out[..., 0, 4] = 0
    out[..., 0, 5] = 0
    out[..., 0, 6] = 0
    out[..., 0, 7] = 0
    out[..., 1, 0] = x28*(x16*(-2*a0x + x12 + x3) + x21*x27)
    out[..., 1, 1] = x28*(x16*(-2*a0y + x14 + x8) - x27*(-e13 - x10 - x11 + x3))
    out[..., 1, 2] = x28*(-x16*(d11*x13 + d21*x9 + e11*x4 + e21*x15) + x27*(d11*x9 + e21*x4 - x23 - x24))
    out[..., 1, 3] = x28*(-x16*(d12*x13 + d22*x9 + e12*x4 + e22*x15) + x27*(d12*x9 + e22*x4 - x25 - x26))
    out[..., 1, 4] = 0
    out[..., 1, 5] = 0
    out[..., 1, 6] = 0
    out[..., 1, 7] = 0
    return out
