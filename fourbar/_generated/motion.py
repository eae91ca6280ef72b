# GENERATED FILE: do not edit by hand.
# Source: fourbar/symbolic/motion.py
# Written by fourbar.codegen with sympy 1.14.0.
# Regenerate with: python -m fourbar.codegen   (check with: python -m fourbar.codegen --check)

"""Constant-length residuals (eqs 1, 2) and objective-26 terms, per pose.

Generated from ``fourbar/symbolic/motion.py``; see that module for the derivation.
"""
import numpy


def _as_arrays(*args):
    return tuple(numpy.asarray(a, dtype=float) for a in args)


def _broadcast_shape(*args):
    return numpy.broadcast_shapes(*(numpy.shape(a) for a in args))


def constant_length_residuals(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23):
    """(g_a, g_b) of eqs 1 and 2 for one pose with displacement entries d11..d23; shape (..., 2).
    """
    a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23 = _as_arrays(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23)
    x0 = a1x**2
    x1 = a1y**2
    x2 = d11**2
    x3 = d21**2
    x4 = d12**2
    x5 = d22**2
    x6 = 2*a0x
    x7 = 2*a0y
    x8 = a1x*x6
    x9 = a1y*x7
    x10 = a1y*d12
    x11 = a1x*d21
    x12 = 2*d13
    x13 = d11*x12
    x14 = 2*d23
    x15 = d22*x14
    x16 = 2*d11
    x17 = 2*d22
    x18 = d13**2 + d23**2
    x19 = b1x**2
    x20 = b1y**2
    x21 = 2*b0x
    x22 = 2*b0y
    x23 = b1x*x21
    x24 = b1y*x22
    x25 = b1y*d12
    x26 = b1x*d21
    out = numpy.empty(_broadcast_shape(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23) + (2,))
    out[..., 0] = a1x*x10*x16 + a1x*x13 + a1y*x11*x17 + a1y*x15 - d11*x8 - d13*x6 - d22*x9 - d23*x7 + x0*x2 + x0*x3 - x0 + x1*x4 + x1*x5 - x1 + x10*x12 - x10*x6 + x11*x14 - x11*x7 + x18 + x8 + x9
    out[..., 1] = b1x*x13 + b1x*x16*x25 + b1y*x15 + b1y*x17*x26 - d11*x23 - d13*x21 - d22*x24 - d23*x22 + x12*x25 + x14*x26 + x18 + x19*x2 + x19*x3 - x19 + x20*x4 + x20*x5 - x20 - x21*x25 - x22*x26 + x23 + x24
    return out


def constant_length_jacobian(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23):
    """Jacobian of (g_a, g_b) with respect to X = (a0x, ..., b1y); shape (..., 2, 8).
    """
    a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23 = _as_arrays(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23)
    x0 = -a1x
    x1 = a1x*d11
    x2 = a1y*d12
    x3 = -a1y
    x4 = a1x*d21
    x5 = a1y*d22
    x6 = d11**2
    x7 = d21**2
    x8 = d11*d13 + d21*d23
    x9 = d12**2
    x10 = d22**2
    x11 = d12*d13 + d22*d23
    x12 = -b1x
    x13 = b1x*d11
    x14 = b1y*d12
    x15 = -b1y
    x16 = b1x*d21
    x17 = b1y*d22
    out = numpy.empty(_broadcast_shape(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23) + (2, 8))
    out[..., 0, 0] = -2*d13 - 2*x0 - 2*x1 - 2*x2
    out[..., 0, 1] = -2*d23 - 2*x3 - 2*x4 - 2*x5
    out[..., 0, 2] = -2*a0x*d11 + 2*a0x - 2*a0y*d21 + 2*a1x*x6 + 2*a1x*x7 + 2*d11*x2 + 2*d21*x5 + 2*x0 + 2*x8
    out[..., 0, 3] = -2*a0x*d12 - 2*a0y*d22 + 2*a0y + 2*a1y*x10 + 2*a1y*x9 + 2*d12*x1 + 2*d22*x4 + 2*x11 + 2*x3
    out[..., 0, 4] = 0
    out[..., 0, 5] = 0
    out[..., 0, 6] = 0
    out[..., 0, 7] = 0
    out[..., 1, 0] = 0
    out[..., 1, 1] = 0
    out[..., 1, 2] = 0
    out[..., 1, 3] = 0
    out[..., 1, 4] = -2*d13 - 2*x12 - 2*x13 - 2*x14
    out[..., 1, 5] = -2*d23 - 2*x15 - 2*x16 - 2*x17
    out[..., 1, 6] = -2*b0x*d11 + 2*b0x - 2*b0y*d21 + 2*b1x*x6 + 2*b1x*x7 + 2*d11*x14 + 2*d21*x17 + 2*x12 + 2*x8
    out[..., 1, 7] = -2*b0x*d12 - 2*b0y*d22 + 2*b0y + 2*b1y*x10 + 2*b1y*x9 + 2*d12*x13 + 2*d22*x16 + 2*x11 + 2*x15
    return out


def objective_term(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23):
    """One pose's term g_a^2 + g_b^2 of the objective, eq 26; shape (...).
    """
    a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23 = _as_arrays(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23)
    x0 = a1x**2
    x1 = a1y**2
    x2 = d11**2
    x3 = d21**2
    x4 = d12**2
    x5 = d22**2
    x6 = 2*a0x
    x7 = 2*a0y
    x8 = a1x*x6
    x9 = a1y*x7
    x10 = a1y*d12
    x11 = a1x*d21
    x12 = 2*d13
    x13 = d11*x12
    x14 = 2*d23
    x15 = d22*x14
    x16 = 2*d11
    x17 = 2*d22
    x18 = d13**2 + d23**2
    x19 = b1x**2
    x20 = b1y**2
    x21 = 2*b0x
    x22 = 2*b0y
    x23 = b1x*x21
    x24 = b1y*x22
    x25 = b1y*d12
    x26 = b1x*d21
    out = numpy.empty(_broadcast_shape(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23) + ())
    out[...] = (b1x*x13 + b1x*x16*x25 + b1y*x15 + b1y*x17*x26 - d11*x23 - d13*x21 - d22*x24 - d23*x22 + x12*x25 + x14*x26 + x18 + x19*x2 + x19*x3 - x19 + x20*x4 + x20*x5 - x20 - x21*x25 - x22*x26 + x23 + x24)**2 + (a1x*x10*x16 + a1x*x13 + a1y*x11*x17 + a1y*x15 - d11*x8 - d13*x6 - d22*x9 - d23*x7 + x0*x2 + x0*x3 - x0 + x1*x4 + x1*x5 - x1 + x10*x12 - x10*x6 + x11*x14 - x11*x7 + x18 + x8 + x9)**2
    return out


def objective_term_gradient(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23):
    """Exact gradient of one objective-26 term with respect to X; shape (..., 8).
    """
    a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23 = _as_arrays(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23)
    x0 = -a1x
    x1 = a1x*d11
    x2 = a1y*d12
    x3 = a1x**2
    x4 = a1y**2
    x5 = d11**2
    x6 = d21**2
    x7 = d12**2
    x8 = d22**2
    x9 = 2*a0x
    x10 = 2*a0y
    x11 = a1x*d21
    x12 = a1y*d22
    x13 = 2*d13
    x14 = 2*d23
    x15 = d13**2 + d23**2
    x16 = 4*a1x*x9 + 4*a1y*x10 - 4*d13*x9 - 4*d23*x10 + 4*x1*x13 + 8*x1*x2 - 4*x1*x9 - 4*x10*x11 - 4*x10*x12 + 8*x11*x12 + 4*x11*x14 + 4*x12*x14 + 4*x13*x2 + 4*x15 - 4*x2*x9 + 4*x3*x5 + 4*x3*x6 - 4*x3 + 4*x4*x7 + 4*x4*x8 - 4*x4
    x17 = -a1y
    x18 = d11*d13
    x19 = d21*d23
    x20 = x18 + x19
    x21 = d12*d13
    x22 = d22*d23
    x23 = x21 + x22
    x24 = -b1x
    x25 = b1x*d11
    x26 = b1y*d12
    x27 = b1x**2
    x28 = b1y**2
    x29 = 2*b0x
    x30 = 2*b0y
    x31 = b1x*d21
    x32 = b1y*d22
    x33 = 2*b1x
    x34 = 2*b1y
    x35 = 4*b1x*x29 + 4*b1y*x30 - 4*d13*x29 - 4*d23*x30 + 4*x15 + 4*x18*x33 + 4*x19*x33 + 4*x21*x34 + 4*x22*x34 + 8*x25*x26 - 4*x25*x29 - 4*x26*x29 + 4*x27*x5 + 4*x27*x6 - 4*x27 + 4*x28*x7 + 4*x28*x8 - 4*x28 - 4*x30*x31 - 4*x30*x32 + 8*x31*x32
    x36 = -b1y
    out = numpy.empty(_broadcast_shape(a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, d11, d12, d13, d21, d22, d23) + (8,))
    out[..., 0] = -x16*(d13 + x0 + x1 + x2)
    out[..., 1] = -x16*(d23 + x11 + x12 + x17)
    out[..., 2] = x16*(-a0x*d11 + a0x - a0y*d21 + a1x*x5 + a1x*x6 + d11*x2 + d21*x12 + x0 + x20)
    out[..., 3] = x16*(-a0x*d12 - a0y*d22 + a0y + a1y*x7 + a1y*x8 + d12*x1 + d22*x11 + x17 + x23)
    out[..., 4] = -x35*(d13 + x24 + x25 + x26)
    out[..., 5] = -x35*(d23 + x31 + x32 + x36)
    out[..., 6] = x35*(-b0x*d11 + b0x - b0y*d21 + b1x*x5 + b1x*x6 + d11*x26 + d21*x32 + x20 + x24)
    out[..., 7] = x35*(-b0x*d12 - b0y*d22 + b0y + b1y*x7 + b1y*x8 + d12*x25 + d22*x31 + x23 + x36)
    return out
