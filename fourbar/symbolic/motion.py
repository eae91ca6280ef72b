"""Motion generation after Suh and Radcliffe: eqs 1-3 and the objective, eq 26.

The displacement matrix (eq 3) maps the coupler's first pose onto pose j. It is built from the
three coupler points p, q, r of both poses: ``D_j = P_j inv(P_1)`` with the pose matrix
``P = [[px, qx, rx], [py, qy, ry], [1, 1, 1]]``. Its last row is always ``(0, 0, 1)``, so it has six
free entries ``d11 .. d23``; for exact (rigid) pose data its upper-left 2x2 block is a rotation.

A dyad (fixed pivot a0, moving pivot a1 given in pose 1) keeps its length through all poses when
(eq 1) ``g_a = |D a1 - a0|^2 - |a1 - a0|^2 = 0`` and likewise (eq 2) for (b0, b1). The objective
(eq 26) sums the squares of these residuals over poses 2..N; here one term per pose is derived,
and the package sums the terms (all poses in one vectorized call).
"""
import sympy as sp

from .common import (X, a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, displacement_matrix_symbolic,
                     moved, vec)


def pose_matrix(px, py, qx_, qy_, rx, ry):
    """The pose matrix P of eq 3 for coupler points p, q, r."""
    return sp.Matrix([[px, qx_, rx], [py, qy_, ry], [1, 1, 1]])


def derive_displacement_matrix():
    """Derive eq 3: the affine map taking pose 1's p, q, r onto pose j's.

    Returns a dict with the symbolic pose matrices ``P1``, ``Pj``, the displacement ``D`` (eq 3)
    and ``check``: ``D P1 - Pj`` simplified (the zero matrix), and ``last_row`` of D.
    """
    s = sp.symbols("p1x p1y q1x q1y r1x r1y pjx pjy qjx qjy rjx rjy", real=True)
    P1 = pose_matrix(*s[:6])
    Pj = pose_matrix(*s[6:])
    D = sp.simplify(Pj * P1.inv())
    return {"P1": P1, "Pj": Pj, "D": D, "check": sp.simplify(D * P1 - Pj),
            "last_row": sp.simplify(D[2, :])}


def constant_length_residuals():
    """The constant-length conditions, eqs 1 and 2, for one pose with displacement D.

    Returns ``(g_a, g_b)`` as sympy expressions in X and the entries of D.
    """
    D = displacement_matrix_symbolic()
    a0, a1, b0, b1 = vec(a0x, a0y), vec(a1x, a1y), vec(b0x, b0y), vec(b1x, b1y)
    a1j, b1j = moved(D, a1), moved(D, b1)
    g_a = (a1j - a0).dot(a1j - a0) - (a1 - a0).dot(a1 - a0)
    g_b = (b1j - b0).dot(b1j - b0) - (b1 - b0).dot(b1 - b0)
    return g_a, g_b          # kept in this compact form: the generated code evaluates it as written


def objective_term():
    """One pose's term of the objective, eq 26: ``g_a^2 + g_b^2``."""
    g_a, g_b = constant_length_residuals()
    return g_a**2 + g_b**2


def objective_term_gradient():
    """The exact gradient of one objective term with respect to X (an 8-vector), written by the
    chain rule as ``2 J^T g`` (J: :func:`residual_jacobian`, g = (g_a, g_b)); equal to
    differentiating :func:`objective_term` directly (checked in the tests), but cheaper to evaluate."""
    g = sp.Matrix(constant_length_residuals())
    return 2 * residual_jacobian().T * g


def residual_jacobian():
    """The 2x8 Jacobian of (g_a, g_b) with respect to X."""
    g = sp.Matrix(constant_length_residuals())
    return g.jacobian(sp.Matrix(X))
