# GENERATED FILE: do not edit by hand.
# Source: fourbar/symbolic/kinematics.py
# Written by fourbar.codegen with sympy 1.14.0.
# Regenerate with: python -m fourbar.codegen   (check with: python -m fourbar.codegen --check)

"""Selection conditions of section 7 as smooth margins (>= 0 where they hold): Grashof type,
transmission angle, branch and order; in the link lengths, and in X with exact Jacobians.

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


def crank_rocker_margins(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y):
    """Crank-rocker Grashof margins (row 0 of grashof_margins) of the design X; shape (..., 6).
    """
    a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y = _as_arrays(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y)
    x0 = numpy.sqrt((a0x - a1x)**2 + (a0y - a1y)**2)
    x1 = -b1x
    x2 = -b1y
    x3 = numpy.sqrt((a1x + x1)**2 + (a1y + x2)**2)
    x4 = x0 - x3
    x5 = numpy.sqrt((a0x - b0x)**2 + (a0y - b0y)**2)
    x6 = numpy.sqrt((b0x + x1)**2 + (b0y + x2)**2)
    x7 = (x0 + x3 + x5 + x6)**(-1.0)
    x8 = -x6
    x9 = x0 + x8
    x10 = -x5
    out = numpy.empty(_broadcast_shape(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y) + (6,))
    out[..., 0] = -x4*x7
    out[..., 1] = -x7*x9
    out[..., 2] = -x7*(x0 + x10)
    out[..., 3] = -x7*(x10 + x3 + x9)
    out[..., 4] = -x7*(x10 + x4 + x6)
    out[..., 5] = -x7*(x4 + x5 + x8)
    return out


def crank_rocker_jacobian(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y):
    """Exact Jacobian of crank_rocker_margins with respect to X; shape (..., 6, 8).
    """
    a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y = _as_arrays(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y)
    x0 = a0x - a1x
    x1 = a0y - a1y
    x2 = numpy.sqrt(x0**2 + x1**2)
    x3 = a0x - b0x
    x4 = a0y - b0y
    x5 = numpy.sqrt(x3**2 + x4**2)
    x6 = -b1x
    x7 = a1x + x6
    x8 = -b1y
    x9 = a1y + x8
    x10 = numpy.sqrt(x7**2 + x9**2)
    x11 = b0x + x6
    x12 = b0y + x8
    x13 = numpy.sqrt(x11**2 + x12**2)
    x14 = x10 + x13 + x2 + x5
    x15 = x14**(-1.0)
    x16 = x2**(-1.0)
    x17 = x0*x16
    x18 = -x0
    x19 = -x1
    x20 = numpy.sqrt(x18**2 + x19**2)
    x21 = -x7
    x22 = -x9
    x23 = numpy.sqrt(x21**2 + x22**2)
    x24 = x20 - x23
    x25 = x20**(-1.0)
    x26 = x0*x25
    x27 = -x3
    x28 = -x4
    x29 = numpy.sqrt(x27**2 + x28**2)
    x30 = x29**(-1.0)
    x31 = x3*x30
    x32 = x26 + x31
    x33 = x1*x16
    x34 = x1*x25
    x35 = x30*x4
    x36 = x34 + x35
    x37 = x18*x25
    x38 = x23**(-1.0)
    x39 = x38*x7
    x40 = x37 + x39
    x41 = x15*x24
    x42 = -x37 + x39
    x43 = x19*x25
    x44 = x38*x9
    x45 = x43 + x44
    x46 = -x43 + x44
    x47 = x5**(-1.0)
    x48 = x3*x47
    x49 = x13**(-1.0)
    x50 = x11*x49
    x51 = -x50
    x52 = -x48 - x51
    x53 = x14**(-2.0)
    x54 = -x10 + x2
    x55 = x53*x54
    x56 = x4*x47
    x57 = x12*x49
    x58 = -x57
    x59 = -x56 - x58
    x60 = x10**(-1.0)
    x61 = x60*x7
    x62 = x21*x38
    x63 = -x11
    x64 = -x12
    x65 = numpy.sqrt(x63**2 + x64**2)
    x66 = x65**(-1.0)
    x67 = x63*x66
    x68 = x62 + x67
    x69 = x60*x9
    x70 = x22*x38
    x71 = x64*x66
    x72 = x70 + x71
    x73 = -x65
    x74 = x20 + x73
    x75 = x15*x74
    x76 = -x13
    x77 = x2 + x76
    x78 = x15*x77
    x79 = -x29
    x80 = x20 + x79
    x81 = x15*x80
    x82 = -x26 + x31
    x83 = -x34 + x35
    x84 = x27*x30
    x85 = x11*x66
    x86 = x84 + x85
    x87 = x28*x30
    x88 = x12*x66
    x89 = x87 + x88
    x90 = x50 + x61
    x91 = -x5
    x92 = x53*(x2 + x91)
    x93 = x57 + x69
    x94 = x15*(x23 + x74 + x79)
    x95 = x15*(x10 + x77 + x91)
    x96 = x15*(x95 - 1)
    x97 = x15*(x24 + x65 + x79)
    x98 = x13 + x54 + x91
    x99 = x15*x98
    x100 = x15*(x5 + x54 + x76)
    x101 = x15*(x100 - 1)
    x102 = x15*(x24 + x29 + x73)
    x103 = x15*(x100 + 1)
    out = numpy.empty(_broadcast_shape(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y) + (6, 8))
    out[..., 0, 0] = x15*(x15*x24*x32 - x17)
    out[..., 0, 1] = x15*(x15*x24*x36 - x33)
    out[..., 0, 2] = x15*(x40*x41 + x42)
    out[..., 0, 3] = x15*(x41*x45 + x46)
    out[..., 0, 4] = x52*x55
    out[..., 0, 5] = x55*x59
    out[..., 0, 6] = x15*(x15*x24*x68 - x61)
    out[..., 0, 7] = x15*(x15*x24*x72 - x69)
    out[..., 1, 0] = x15*(x15*x32*x74 - x17)
    out[..., 1, 1] = x15*(x15*x36*x74 - x33)
    out[..., 1, 2] = x15*(x17 + x40*x75)
    out[..., 1, 3] = x15*(x33 + x45*x75)
    out[..., 1, 4] = x15*(x50 + x52*x78)
    out[..., 1, 5] = x15*(x57 + x59*x78)
    out[..., 1, 6] = x15*(x15*x68*x74 - x50)
    out[..., 1, 7] = x15*(x15*x72*x74 - x57)
    out[..., 2, 0] = x15*(x32*x81 + x82)
    out[..., 2, 1] = x15*(x36*x81 + x83)
    out[..., 2, 2] = x15*(x17 + x40*x81)
    out[..., 2, 3] = x15*(x33 + x45*x81)
    out[..., 2, 4] = x15*(x15*x80*x86 - x48)
    out[..., 2, 5] = x15*(x15*x80*x89 - x56)
    out[..., 2, 6] = -x90*x92
    out[..., 2, 7] = -x92*x93
    out[..., 3, 0] = x15*(x32*x94 + x82)
    out[..., 3, 1] = x15*(x36*x94 + x83)
    out[..., 3, 2] = x96*(-x17 + x61)
    out[..., 3, 3] = x96*(-x33 + x69)
    out[..., 3, 4] = x15*(-x48 + x50 + x52*x95)
    out[..., 3, 5] = x15*(-x56 + x57 + x59*x95)
    out[..., 3, 6] = x15*(-x62 + x67 + x68*x94)
    out[..., 3, 7] = x15*(-x70 + x71 + x72*x94)
    out[..., 4, 0] = x15*(x32*x97 + x82)
    out[..., 4, 1] = x15*(x36*x97 + x83)
    out[..., 4, 2] = x15*(x40*x97 + x42)
    out[..., 4, 3] = x15*(x45*x97 + x46)
    out[..., 4, 4] = x15*(x15*x52*x98 - x48 - x50)
    out[..., 4, 5] = x15*(x15*x59*x98 - x56 - x57)
    out[..., 4, 6] = -x15*(x51 + x61 + x90*x99)
    out[..., 4, 7] = -x15*(x58 + x69 + x93*x99)
    out[..., 5, 0] = x101*(x17 + x48)
    out[..., 5, 1] = x101*(x33 + x56)
    out[..., 5, 2] = x15*(x102*x40 + x42)
    out[..., 5, 3] = x15*(x102*x45 + x46)
    out[..., 5, 4] = x15*(x102*x86 - x84 + x85)
    out[..., 5, 5] = x15*(x102*x89 - x87 + x88)
    out[..., 5, 6] = -x103*x90
    out[..., 5, 7] = -x103*x93
    return out


def double_crank_margins(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y):
    """Double-crank (drag link) Grashof margins (row 3 of grashof_margins) of X; shape (..., 6).
    """
    a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y = _as_arrays(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y)
    x0 = numpy.sqrt((a0x - a1x)**2 + (a0y - a1y)**2)
    x1 = numpy.sqrt((a0x - b0x)**2 + (a0y - b0y)**2)
    x2 = x0 - x1
    x3 = -b1x
    x4 = -b1y
    x5 = numpy.sqrt((a1x + x3)**2 + (a1y + x4)**2)
    x6 = numpy.sqrt((b0x + x3)**2 + (b0y + x4)**2)
    x7 = (x0 + x1 + x5 + x6)**(-1.0)
    x8 = -x5
    x9 = x1 + x8
    x10 = -x6
    out = numpy.empty(_broadcast_shape(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y) + (6,))
    out[..., 0] = x2*x7
    out[..., 1] = -x7*x9
    out[..., 2] = -x7*(x1 + x10)
    out[..., 3] = -x7*(x0 + x10 + x9)
    out[..., 4] = x7*(x2 + x6 + x8)
    out[..., 5] = x7*(x10 + x2 + x5)
    return out


def double_crank_jacobian(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y):
    """Exact Jacobian of double_crank_margins with respect to X; shape (..., 6, 8).
    """
    a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y = _as_arrays(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y)
    x0 = a0x - a1x
    x1 = a0y - a1y
    x2 = numpy.sqrt(x0**2 + x1**2)
    x3 = a0x - b0x
    x4 = a0y - b0y
    x5 = numpy.sqrt(x3**2 + x4**2)
    x6 = -b1x
    x7 = a1x + x6
    x8 = -b1y
    x9 = a1y + x8
    x10 = numpy.sqrt(x7**2 + x9**2)
    x11 = b0x + x6
    x12 = b0y + x8
    x13 = numpy.sqrt(x11**2 + x12**2)
    x14 = x10 + x13 + x2 + x5
    x15 = x14**(-1.0)
    x16 = -x0
    x17 = -x1
    x18 = numpy.sqrt(x16**2 + x17**2)
    x19 = x18**(-1.0)
    x20 = -x3
    x21 = -x4
    x22 = numpy.sqrt(x20**2 + x21**2)
    x23 = x22**(-1.0)
    x24 = x0*x19 + x23*x3
    x25 = x2 - x5
    x26 = x15*x25
    x27 = x5**(-1.0)
    x28 = x27*x3
    x29 = x2**(-1.0)
    x30 = x0*x29
    x31 = x28 - x30
    x32 = x1*x19 + x23*x4
    x33 = x27*x4
    x34 = x1*x29
    x35 = x33 - x34
    x36 = x16*x19
    x37 = -x7
    x38 = -x9
    x39 = numpy.sqrt(x37**2 + x38**2)
    x40 = x39**(-1.0)
    x41 = x40*x7
    x42 = x36 + x41
    x43 = x17*x19
    x44 = x40*x9
    x45 = x43 + x44
    x46 = x20*x23
    x47 = -x11
    x48 = -x12
    x49 = numpy.sqrt(x47**2 + x48**2)
    x50 = x49**(-1.0)
    x51 = x11*x50
    x52 = x46 + x51
    x53 = x21*x23
    x54 = x12*x50
    x55 = x53 + x54
    x56 = x10**(-1.0)
    x57 = x56*x7
    x58 = x13**(-1.0)
    x59 = x11*x58
    x60 = x57 + x59
    x61 = x14**(-2.0)
    x62 = x25*x61
    x63 = x56*x9
    x64 = x12*x58
    x65 = x63 + x64
    x66 = x22 - x39
    x67 = x30 - x57
    x68 = -x67
    x69 = -x10
    x70 = x5 + x69
    x71 = x15*x70
    x72 = x34 - x63
    x73 = -x72
    x74 = x15*x66
    x75 = x37*x40
    x76 = x47*x50
    x77 = x75 + x76
    x78 = x38*x40
    x79 = x48*x50
    x80 = x78 + x79
    x81 = -x49
    x82 = x22 + x81
    x83 = -x13
    x84 = x61*(x5 + x83)
    x85 = x15*x82
    x86 = -x46 + x51
    x87 = -x53 + x54
    x88 = x15*(x2 + x70 + x83)
    x89 = x15*(x88 - 1)
    x90 = x15*(x18 + x66 + x81)
    x91 = x15*(x88 + 1)
    x92 = x15*(x13 + x25 + x69)
    x93 = x15*(x10 + x25 + x83)
    x94 = x15*(x93 + 1)
    out = numpy.empty(_broadcast_shape(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y) + (6, 8))
    out[..., 0, 0] = x15*(-x24*x26 - x31)
    out[..., 0, 1] = x15*(-x26*x32 - x35)
    out[..., 0, 2] = -x15*(x26*x42 + x30)
    out[..., 0, 3] = -x15*(x26*x45 + x34)
    out[..., 0, 4] = x15*(-x26*x52 + x28)
    out[..., 0, 5] = x15*(-x26*x55 + x33)
    out[..., 0, 6] = x60*x62
    out[..., 0, 7] = x62*x65
    out[..., 1, 0] = x15*(x15*x24*x66 - x28)
    out[..., 1, 1] = x15*(x15*x32*x66 - x33)
    out[..., 1, 2] = x15*(x57 + x68*x71)
    out[..., 1, 3] = x15*(x63 + x71*x73)
    out[..., 1, 4] = x15*(x28 + x52*x74)
    out[..., 1, 5] = x15*(x33 + x55*x74)
    out[..., 1, 6] = x15*(x15*x66*x77 - x57)
    out[..., 1, 7] = x15*(x15*x66*x80 - x63)
    out[..., 2, 0] = x15*(x15*x24*x82 - x28)
    out[..., 2, 1] = x15*(x15*x32*x82 - x33)
    out[..., 2, 2] = x68*x84
    out[..., 2, 3] = x73*x84
    out[..., 2, 4] = x15*(x52*x85 + x86)
    out[..., 2, 5] = x15*(x55*x85 + x87)
    out[..., 2, 6] = x15*(x15*x77*x82 - x59)
    out[..., 2, 7] = x15*(x15*x80*x82 - x64)
    out[..., 3, 0] = x89*(x28 + x30)
    out[..., 3, 1] = x89*(x33 + x34)
    out[..., 3, 2] = x15*(-x36 + x41 + x42*x90)
    out[..., 3, 3] = x15*(-x43 + x44 + x45*x90)
    out[..., 3, 4] = x15*(x52*x90 + x86)
    out[..., 3, 5] = x15*(x55*x90 + x87)
    out[..., 3, 6] = -x60*x91
    out[..., 3, 7] = -x65*x91
    out[..., 4, 0] = x15*(-x24*x92 - x31)
    out[..., 4, 1] = x15*(-x32*x92 - x35)
    out[..., 4, 2] = -x15*(x30 + x42*x92 + x57)
    out[..., 4, 3] = -x15*(x34 + x45*x92 + x63)
    out[..., 4, 4] = -x15*(x46 - x51 + x52*x92)
    out[..., 4, 5] = -x15*(x53 - x54 + x55*x92)
    out[..., 4, 6] = -x15*(x75 - x76 + x77*x92)
    out[..., 4, 7] = -x15*(x78 - x79 + x80*x92)
    out[..., 5, 0] = x15*(-x24*x93 - x31)
    out[..., 5, 1] = x15*(-x32*x93 - x35)
    out[..., 5, 2] = x15*(-x42*x93 - x67)
    out[..., 5, 3] = x15*(-x45*x93 - x72)
    out[..., 5, 4] = -x52*x94
    out[..., 5, 5] = -x55*x94
    out[..., 5, 6] = x15*(-x57 + x59 - x77*x93)
    out[..., 5, 7] = x15*(-x63 + x64 - x80*x93)
    return out


def link_margins(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, min_link):
    """(L_k - min_link) / perimeter for crank, coupler, follower, ground of the design X: all >= 0 iff
    no link is shorter than min_link. Shape (..., 4).
    """
    a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, min_link = _as_arrays(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, min_link)
    x0 = numpy.sqrt((a0x - a1x)**2 + (a0y - a1y)**2)
    x1 = numpy.sqrt((a0x - b0x)**2 + (a0y - b0y)**2)
    x2 = -b1x
    x3 = -b1y
    x4 = numpy.sqrt((a1x + x2)**2 + (a1y + x3)**2)
    x5 = numpy.sqrt((b0x + x2)**2 + (b0y + x3)**2)
    x6 = (x0 + x1 + x4 + x5)**(-1.0)
    out = numpy.empty(_broadcast_shape(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, min_link) + (4,))
    out[..., 0] = -x6*(min_link - x0)
    out[..., 1] = -x6*(min_link - x4)
    out[..., 2] = -x6*(min_link - x5)
    out[..., 3] = -x6*(min_link - x1)
    return out


def link_margins_jacobian(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, min_link):
    """Exact Jacobian of link_margins with respect to X; shape (..., 4, 8).
    """
    a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, min_link = _as_arrays(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, min_link)
    x0 = a0x - a1x
    x1 = a0y - a1y
    x2 = numpy.sqrt(x0**2 + x1**2)
    x3 = a0x - b0x
    x4 = a0y - b0y
    x5 = numpy.sqrt(x3**2 + x4**2)
    x6 = -b1x
    x7 = a1x + x6
    x8 = -b1y
    x9 = a1y + x8
    x10 = numpy.sqrt(x7**2 + x9**2)
    x11 = b0x + x6
    x12 = b0y + x8
    x13 = numpy.sqrt(x11**2 + x12**2)
    x14 = x10 + x13 + x2 + x5
    x15 = x14**(-1.0)
    x16 = x2**(-1.0)
    x17 = x0*x16
    x18 = x5**(-1.0)
    x19 = x18*x3
    x20 = x17 + x19
    x21 = min_link - x2
    x22 = x15*x21
    x23 = x1*x16
    x24 = x18*x4
    x25 = x23 + x24
    x26 = -x0
    x27 = -x1
    x28 = numpy.sqrt(x26**2 + x27**2)
    x29 = min_link - x28
    x30 = x28**(-1.0)
    x31 = -x7
    x32 = -x9
    x33 = numpy.sqrt(x31**2 + x32**2)
    x34 = x33**(-1.0)
    x35 = x13**(-1.0)
    x36 = x11*x35
    x37 = -x19 + x36
    x38 = x14**(-2.0)
    x39 = x21*x38
    x40 = x12*x35
    x41 = -x24 + x40
    x42 = x10**(-1.0)
    x43 = x42*x7
    x44 = x36 + x43
    x45 = x42*x9
    x46 = x40 + x45
    x47 = min_link - x10
    x48 = x38*x47
    x49 = -x17 + x43
    x50 = x15*x47
    x51 = -x23 + x45
    x52 = min_link - x33
    x53 = -x11
    x54 = -x12
    x55 = numpy.sqrt(x53**2 + x54**2)
    x56 = x55**(-1.0)
    x57 = x31*x34 + x53*x56
    x58 = x32*x34 + x54*x56
    x59 = min_link - x13
    x60 = x38*x59
    x61 = x15*x59
    x62 = min_link - x55
    x63 = min_link - x5
    x64 = x15*x63
    x65 = x38*x63
    x66 = -x3
    x67 = -x4
    x68 = numpy.sqrt(x66**2 + x67**2)
    x69 = min_link - x68
    x70 = x68**(-1.0)
    out = numpy.empty(_broadcast_shape(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, min_link) + (4, 8))
    out[..., 0, 0] = x15*(x17 + x20*x22)
    out[..., 0, 1] = x15*(x22*x25 + x23)
    out[..., 0, 2] = x15*(x15*x29*(x26*x30 + x34*x7) - x17)
    out[..., 0, 3] = x15*(x15*x29*(x27*x30 + x34*x9) - x23)
    out[..., 0, 4] = x37*x39
    out[..., 0, 5] = x39*x41
    out[..., 0, 6] = -x39*x44
    out[..., 0, 7] = -x39*x46
    out[..., 1, 0] = x20*x48
    out[..., 1, 1] = x25*x48
    out[..., 1, 2] = x15*(x43 + x49*x50)
    out[..., 1, 3] = x15*(x45 + x50*x51)
    out[..., 1, 4] = x37*x48
    out[..., 1, 5] = x41*x48
    out[..., 1, 6] = x15*(x15*x52*x57 - x43)
    out[..., 1, 7] = x15*(x15*x52*x58 - x45)
    out[..., 2, 0] = x20*x60
    out[..., 2, 1] = x25*x60
    out[..., 2, 2] = x49*x60
    out[..., 2, 3] = x51*x60
    out[..., 2, 4] = x15*(x36 + x37*x61)
    out[..., 2, 5] = x15*(x40 + x41*x61)
    out[..., 2, 6] = x15*(x15*x57*x62 - x36)
    out[..., 2, 7] = x15*(x15*x58*x62 - x40)
    out[..., 3, 0] = x15*(x19 + x20*x64)
    out[..., 3, 1] = x15*(x24 + x25*x64)
    out[..., 3, 2] = x49*x65
    out[..., 3, 3] = x51*x65
    out[..., 3, 4] = x15*(x15*x69*(x11*x56 + x66*x70) - x19)
    out[..., 3, 5] = x15*(x15*x69*(x12*x56 + x67*x70) - x24)
    out[..., 3, 6] = -x44*x65
    out[..., 3, 7] = -x46*x65
    return out


def transmission_margins(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, mu_min, mu_max):
    """(cos(mu_min) - cos mu at d = |g - r|, cos mu at d = g + r - cos(mu_max)), limits in radians:
    both >= 0 iff mu_min <= mu <= mu_max over a full turn of the crank. Shape (..., 2).
    """
    a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, mu_min, mu_max = _as_arrays(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, mu_min, mu_max)
    x0 = numpy.sqrt((a0x - a1x)**2 + (a0y - a1y)**2)
    x1 = numpy.sqrt((a0x - b0x)**2 + (a0y - b0y)**2)
    x2 = -b1x
    x3 = -b1y
    x4 = (a1x + x2)**2 + (a1y + x3)**2
    x5 = (b0x + x2)**2 + (b0y + x3)**2
    x6 = x4 + x5
    x7 = 1/numpy.sqrt(x4)
    x8 = 1/numpy.sqrt(x5)
    out = numpy.empty(_broadcast_shape(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, mu_min, mu_max) + (2,))
    out[..., 0] = -1/2*x7*x8*(x6 - (x0 - x1)**2) + numpy.cos(mu_min)
    out[..., 1] = (1/2)*x7*x8*(x6 - (x0 + x1)**2) - numpy.cos(mu_max)
    return out


def transmission_jacobian(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, mu_min, mu_max):
    """Exact Jacobian of transmission_margins with respect to X; shape (..., 2, 8).
    """
    a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, mu_min, mu_max = _as_arrays(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, mu_min, mu_max)
    x0 = -a1x
    x1 = a0x + x0
    x2 = -a1y
    x3 = a0y + x2
    x4 = numpy.sqrt(x1**2 + x3**2)
    x5 = x4**(-1.0)
    x6 = x1*x5
    x7 = -b0x
    x8 = a0x + x7
    x9 = -b0y
    x10 = a0y + x9
    x11 = numpy.sqrt(x10**2 + x8**2)
    x12 = x11**(-1.0)
    x13 = x12*x8
    x14 = -b1x
    x15 = a1x + x14
    x16 = -b1y
    x17 = a1y + x16
    x18 = x15**2 + x17**2
    x19 = b0x + x14
    x20 = b0y + x16
    x21 = x19**2 + x20**2
    x22 = 1/(numpy.sqrt(x18)*numpy.sqrt(x21))
    x23 = x22*(-x11 + x4)
    x24 = x3*x5
    x25 = x10*x12
    x26 = -x1
    x27 = -x3
    x28 = numpy.sqrt(x26**2 + x27**2)
    x29 = -x8
    x30 = -x10
    x31 = numpy.sqrt(x29**2 + x30**2)
    x32 = x28 - x31
    x33 = x18**(-1.0)
    x34 = x18 + x21
    x35 = -1/2*x32**2 + (1/2)*x34
    x36 = x33*x35
    x37 = x15*x36
    x38 = x17*x36
    x39 = x31**(-1.0)
    x40 = -x32*x39
    x41 = x21**(-1.0)
    x42 = x35*x41
    x43 = x19*x42
    x44 = b1x + x7
    x45 = x20*x42
    x46 = b1y + x9
    x47 = 2*b1x + x7
    x48 = 2*b1y + x9
    x49 = x11 + x4
    x50 = x22*x49
    x51 = x28 + x31
    x52 = x51/x28
    x53 = (1/2)*x34 - 1/2*x49**2
    x54 = x33*x53
    x55 = x0 + x15*x54
    x56 = x17*x54 + x2
    x57 = x39*x51
    x58 = x41*x53
    x59 = x19*x58
    x60 = x20*x58
    out = numpy.empty(_broadcast_shape(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, mu_min, mu_max) + (2, 8))
    out[..., 0, 0] = x23*(-x13 + x6)
    out[..., 0, 1] = x23*(x24 - x25)
    out[..., 0, 2] = x22*(-x15 - x32*x6 + x37)
    out[..., 0, 3] = x22*(-x17 - x24*x32 + x38)
    out[..., 0, 4] = x22*(x29*x40 + x43 + x44)
    out[..., 0, 5] = x22*(x30*x40 + x45 + x46)
    out[..., 0, 6] = x22*(-x0 - x37 - x43 - x47)
    out[..., 0, 7] = x22*(-x2 - x38 - x45 - x48)
    out[..., 1, 0] = -x50*(x13 + x6)
    out[..., 1, 1] = -x50*(x24 + x25)
    out[..., 1, 2] = -x22*(b1x + x26*x52 + x55)
    out[..., 1, 3] = -x22*(b1y + x27*x52 + x56)
    out[..., 1, 4] = -x22*(x29*x57 + x44 + x59)
    out[..., 1, 5] = -x22*(x30*x57 + x46 + x60)
    out[..., 1, 6] = x22*(x47 + x55 + x59)
    out[..., 1, 7] = x22*(x48 + x56 + x60)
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
