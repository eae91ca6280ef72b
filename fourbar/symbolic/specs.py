"""What :mod:`fourbar.codegen` generates: each function's arguments, expressions and docstring.

Arguments are listed explicitly and in order; the generator refuses an expression that uses a
symbol that is not an argument.
"""
from dataclasses import dataclass

import sympy as sp

from . import compensation, elasticity, joint_design, kinematics, motion, sizing, statics
from .common import (DENTRIES, X, A_f, E_c, E_f, I_c, I_f, a0x, a0y, a1x, a1y, b1x, b1y, d11, d12, d13, d21, d22,
                     d23, delta_max, fx, fy, q1x, q1y, qx, qy, sigma_y_f, tau_max)

CONFIG = X + (qx, qy, fx, fy)
PARAMS = (tau_max, E_c, I_c, delta_max, E_f, I_f)


def _moved_pivots():
    """Replace a1, b1 (first pose) by D a1, D b1 (pose j), simultaneously."""
    return {a1x: d11 * a1x + d12 * a1y + d13, a1y: d21 * a1x + d22 * a1y + d23,
            b1x: d11 * b1x + d12 * b1y + d13, b1y: d21 * b1x + d22 * b1y + d23}


def motion_module():
    g_a, g_b = motion.constant_length_residuals()
    term = motion.objective_term()
    args = X + DENTRIES
    return {"file": "motion.py", "source": "fourbar/symbolic/motion.py",
            "doc": "Constant-length residuals (eqs 1, 2) and objective-26 terms, per pose.",
            "functions": [
                sp_fn("constant_length_residuals", args, sp.Matrix([g_a, g_b]),
                      "(g_a, g_b) of eqs 1 and 2 for one pose with displacement entries d11..d23; shape (..., 2)."),
                sp_fn("constant_length_jacobian", args, motion.residual_jacobian(),
                      "Jacobian of (g_a, g_b) with respect to X = (a0x, ..., b1y); shape (..., 2, 8)."),
                sp_fn("objective_term", args, term,
                      "One pose's term g_a^2 + g_b^2 of the objective, eq 26; shape (...)."),
                sp_fn("objective_term_gradient", args, motion.objective_term_gradient(),
                      "Exact gradient of one objective-26 term with respect to X; shape (..., 8)."),
            ]}


def compensation_module():
    c = compensation
    d = c.link_deflections()
    args = CONFIG + c.SECTION
    cfg = sp.Matrix(c.CONFIG10)
    s, u, lengths = c.deflection_scalars(), c.first_order_unloaded(), c.unloaded_lengths()
    largs = X + c.SCALARS
    return {"file": "compensation.py", "source": "fourbar/symbolic/compensation.py",
            "doc": "Deflection compensation (eqs 1, 2 on the unloaded links): the crank-tip and follower deflections of\n"
                   "the revolute model (eqs 4-8) and their exact inverse, the unloaded link lengths of a loaded configuration.",
            "functions": [
                sp_fn("link_deflections", args, sp.Matrix([*d["delta_a"], d["delta_L"]]),
                      "(delta_ax, delta_ay, Delta L) at a configuration a0, a1, b0, b1 with force (fx, fy) at q: the crank\n"
                      "tip's displacement (axial R_a.e L/(E_c A_c), transverse eq 22) and the follower's elongation\n"
                      "-R_b L_f/(E_f A_f). Shape (..., 3)."),
                sp_fn("deflection_scalars", args, s,
                      "(alpha, w, Delta L, v) at a configuration: the crank's elongation, its tip's transverse deflection\n"
                      "(eq 22), the follower's elongation and b1's displacement across the follower. Shape (..., 4)."),
                sp_fn("deflection_scalars_jacobian", args, s.jacobian(cfg),
                      "Exact Jacobian of deflection_scalars with respect to (a0x, a0y, a1x, a1y, b0x, b0y, b1x, b1y, qx, qy);\n"
                      "shape (..., 4, 10).", cse_optimizations=None),
                sp_fn("first_order_unloaded", args, u,
                      "(a1 - delta_a, b1 - delta_b, q - delta_q) of a loaded configuration: its unloaded configuration to\n"
                      "first order. Shape (..., 6)."),
                sp_fn("first_order_unloaded_jacobian", args, u.jacobian(cfg),
                      "Exact Jacobian of first_order_unloaded with respect to (a0x, ..., b1y, qx, qy); shape (..., 6, 10).",
                      cse_optimizations=None),
                sp_fn("unloaded_lengths", largs, lengths,
                      "(L_c, L_f) = (sqrt(|a0a1|^2 - w^2) - alpha, sqrt(|b0b1|^2 - v^2) - Delta L): the unloaded crank and\n"
                      "follower lengths of the loaded configuration a0, a1, b0, b1 (the linear model inverted). Shape (..., 2)."),
                sp_fn("unloaded_lengths_jacobian", largs, lengths.jacobian(sp.Matrix(largs)),
                      "Exact Jacobian of unloaded_lengths with respect to (a0x, ..., b1y, alpha, w, Delta L, v); shape (..., 2, 12)."),
                sp_fn("unloaded_crank_tip", (a0x, a0y, a1x, a1y) + c.SCALARS[:2], c.unloaded_crank_tip(),
                      "The unloaded crank tip a0 + L_c e_u of the loaded tip a1 (a1 - a0 = (L_c + alpha) e_u + w perp(e_u)).\n"
                      "Shape (..., 2)."),
            ]}


def statics_module():
    out = statics.statics_outputs()
    c = statics.configuration()
    from .common import cross
    vector = sp.Matrix([out[n] for n in ("k", "T", "R_b", "R_ax", "R_ay", "R_at")])
    return {"file": "statics.py", "source": "fourbar/symbolic/statics.py",
            "doc": "Statics of the loaded four-bar at one configuration (eqs 15, 17, 20, 23, 24), signed.",
            "functions": [
                sp_fn("lockup_cross", CONFIG[:8], cross(c["a1b1"], c["b0b1"]),
                      "a1b1 x b0b1: zero at a lock-up configuration (a1, b1, b0 collinear), where eqs 15-17 are singular."),
                sp_fn("static_loads", CONFIG, vector,
                      "(k, T, R_b, R_ax, R_ay, R_at) at a configuration a0, a1, b0, b1 with force (fx, fy) at q;\n"
                      "k = (F x a1q)/(a1b1 x b0b1) (eq 15), T = (k b0b1 + F) x a0a1 (eq 17, drive torque, CCW +),\n"
                      "R_b = k |b0b1| (eq 20, compression +), R_a = k b0b1 + F (eq 23), R_at = R_a x a0a1/|a0a1| (eq 24).\n"
                      "Shape (..., 6)."),
            ]}


def constraints_module():
    c = elasticity.constraint_margins()
    sub = _moved_pivots()
    margins = sp.Matrix([c["c18"], c["c21"], c["c25"]]).xreplace(sub)
    jac = margins.jacobian(sp.Matrix(X))
    args = X + DENTRIES + (qx, qy, fx, fy) + PARAMS
    cj = c["c21_johnson"].xreplace(sub)
    cj_grad = sp.Matrix([sp.diff(cj, x) for x in X])
    jargs = X + DENTRIES + (qx, qy, fx, fy, E_f, I_f, A_f, sigma_y_f)
    return {"file": "constraints.py", "source": "fourbar/symbolic/elasticity.py (constraint_margins)",
            "doc": "Margins of constraints 18, 21 and 25 at one pose (moving pivots moved by D), >= 0 feasible.",
            "functions": [
                sp_fn("constraint_margins", args, margins,
                      "(c18, c21, c25) at one pose: 1 - (T/tau_max)^2, 1 - R_b L_f^2/(pi^2 E_f I_f),\n"
                      "1 - (T L_c^2/(3 E_c I_c delta_max))^2, with a1, b1 moved to the pose by D and q the pose's q.\n"
                      "Shape (..., 3)."),
                sp_fn("constraint_margins_jacobian", args, jac,
                      "Exact Jacobian of (c18, c21, c25) with respect to X; shape (..., 3, 8)."),
                sp_fn("follower_length", X + DENTRIES, c["L_f"].xreplace(sub),
                      "Follower length |D b1 - b0| at one pose (decides Euler or Johnson buckling)."),
                sp_fn("johnson_buckling_margin", jargs, cj,
                      "1 - R_b / P_J at one pose, P_J Johnson's short-column load; shape (...)."),
                sp_fn("johnson_buckling_margin_gradient", jargs, cj_grad,
                      "Exact gradient of the Johnson buckling margin with respect to X; shape (..., 8)."),
            ]}


def kinematic_constraints_module():
    k = kinematics
    cr, dc = k.grashof_margins(0), k.grashof_margins(3)
    tr, links = k.transmission_margins(), k.link_margins()
    br, order = k.branch_sine(), k.order_step()
    targs = k.LENGTHS + (k.mu_min, k.mu_max)
    ptr, pargs = k.pose_transmission_margins(), X + DENTRIES + (k.mu_min, k.mu_max)
    return {"file": "kinematic_constraints.py", "source": "fourbar/symbolic/kinematics.py",
            "doc": "Selection conditions of section 7 as smooth margins (>= 0 where they hold): Grashof type,\n"
                   "transmission angle, branch and order; in the link lengths (with their Jacobians in the lengths and\n"
                   "the lengths' in X), and in X with exact Jacobians.",
            "functions": [
                sp_fn("grashof_margins", k.LENGTHS, k.grashof_table(),
                      "Row k (crank, coupler, follower, ground): six margins / perimeter, all >= 0 iff link k is a\n"
                      "shortest link and s + l <= p + q; (L_o - L_k) for the other links o, then\n"
                      "(sum of the remaining two - L_k - L_o) for the same o. Shape (..., 4, 6)."),
                sp_fn("transmission_cos", (k.coupler, k.follower, k.diagonal), k.transmission_cos(),
                      "cos mu = (c^2 + f^2 - d^2) / (2 c f), the transmission angle at b1 from d = |a1 - b0|."),
                sp_fn("link_lengths", X, sp.Matrix([k.link_lengths()[L] for L in k.LENGTHS]),
                      "(crank, coupler, follower, ground) lengths of the design X; shape (..., 4)."),
                sp_fn("link_lengths_jacobian", X, k.link_lengths_jacobian(),
                      "Exact Jacobian of link_lengths with respect to X; shape (..., 4, 8)."),
                sp_fn("crank_rocker_margins", k.LENGTHS, cr,
                      "Crank-rocker Grashof margins (row 0 of grashof_margins) in the link lengths; shape (..., 6)."),
                sp_fn("crank_rocker_length_jacobian", k.LENGTHS, k.length_jacobian(cr),
                      "Exact Jacobian of crank_rocker_margins with respect to the link lengths; shape (..., 6, 4)."),
                sp_fn("double_crank_margins", k.LENGTHS, dc,
                      "Double-crank (drag link) Grashof margins (row 3 of grashof_margins) in the link lengths;\n"
                      "shape (..., 6)."),
                sp_fn("double_crank_length_jacobian", k.LENGTHS, k.length_jacobian(dc),
                      "Exact Jacobian of double_crank_margins with respect to the link lengths; shape (..., 6, 4)."),
                sp_fn("link_margins", k.LENGTHS + (k.min_link,), links,
                      "(L_k - min_link) / perimeter for crank, coupler, follower, ground: all >= 0 iff no link is\n"
                      "shorter than min_link. Shape (..., 4)."),
                sp_fn("link_margins_length_jacobian", k.LENGTHS + (k.min_link,), k.length_jacobian(links),
                      "Exact Jacobian of link_margins with respect to the link lengths; shape (..., 4, 4)."),
                sp_fn("transmission_margins", targs, tr,
                      "(cos(mu_min) - cos mu at d = |g - r|, cos mu at d = g + r - cos(mu_max)) in the link lengths,\n"
                      "limits in radians: both >= 0 iff mu_min <= mu <= mu_max over a full turn of the crank.\n"
                      "Shape (..., 2)."),
                sp_fn("transmission_length_jacobian", targs, k.length_jacobian(tr),
                      "Exact Jacobian of transmission_margins with respect to the link lengths; shape (..., 2, 4)."),
                sp_fn("pose_transmission_margins", pargs, ptr,
                      "(cos(mu_min) - cos mu_j, cos mu_j - cos(mu_max)), mu_j the transmission angle with the crank at D a1\n"
                      "(from d_j = |D a1 - b0| and pose 1's c, f; limits in radians): both >= 0 iff mu_min <= mu_j <= mu_max.\n"
                      "Shape (..., 2)."),
                sp_fn("pose_transmission_jacobian", pargs, k.jacobian(ptr),
                      "Exact Jacobian of pose_transmission_margins with respect to X; shape (..., 2, 8)."),
                sp_fn("branch_sine", X + DENTRIES, br,
                      "(b0 - a1_j) x (b1_j - a1_j) / (|.| |.|) at the pose of D (a1_j = D a1, b1_j = D b1): its sign is\n"
                      "the assembly branch there. Shape (...)."),
                sp_fn("branch_sine_gradient", X + DENTRIES, k.jacobian(br),
                      "Exact gradient of branch_sine with respect to X; shape (..., 8)."),
                sp_fn("order_step", X + DENTRIES + k.EENTRIES, order,
                      "(sine, angle) of the crank's turn from pose j (D = d11..d23) to pose k (E = e11..e23):\n"
                      "w_j x w_k / (|w_j| |w_k|) and atan2(w_j x w_k, w_j . w_k), w = D a1 - a0. Shape (..., 2)."),
                sp_fn("order_step_jacobian", X + DENTRIES + k.EENTRIES, k.jacobian(order),
                      "Exact Jacobian of order_step with respect to X; shape (..., 2, 8)."),
            ]}


def elastic_module():
    sec = elasticity.round_section()
    cant = elasticity.cantilever()
    eul = elasticity.euler_buckling()
    jon = elasticity.johnson()
    E, I, A, L, P, d, sy = (elasticity.E, elasticity.I, elasticity.A, elasticity.L, elasticity.P,
                            elasticity.d, elasticity.sigma_y)
    return {"file": "elastic.py", "source": "fourbar/symbolic/elasticity.py",
            "doc": "Section properties, cantilever deflection (eq 22), Euler (eq 19) and Johnson buckling.",
            "functions": [
                sp_fn("solid_round_area", (d,), sec["A"], "Area pi d^2/4 of a solid round section."),
                sp_fn("solid_round_second_moment", (d,), sec["I"], "Second moment of area pi d^4/64 of a solid round section."),
                sp_fn("cantilever_deflection", (P, L, E, I), cant["tip_deflection"],
                      "Tip deflection P L^3/(3 E I) of a cantilever under a transverse tip load (eq 22)."),
                sp_fn("cantilever_tip_slope", (P, L, E, I), cant["tip_slope"],
                      "Tip slope P L^2/(2 E I) of a cantilever under a transverse tip load."),
                sp_fn("euler_critical_load", (E, I, L), eul["P_cr"],
                      "Euler critical load pi^2 E I / L^2 of a pinned-pinned column (eq 19)."),
                sp_fn("johnson_critical_load", (E, I, A, L, sy), jon["P_cr"],
                      "Johnson's critical load A (sigma_y - sigma_y^2 (L/r)^2/(4 pi^2 E)), r = sqrt(I/A)."),
                sp_fn("johnson_slenderness_limit", (E, sy), jon["slenderness_limit"],
                      "Slenderness L/r = pi sqrt(2 E / sigma_y) below which Johnson's formula applies."),
            ]}


def elements_module():
    E, I, A, L = elasticity.E, elasticity.I, elasticity.A, elasticity.L
    return {"file": "elements.py", "source": "fourbar/symbolic/elasticity.py (frame_element, axial_element, rotation)",
            "doc": "Element stiffness matrices (eqs 6, 7) and the rotation M of eq 8 (use M.T @ k @ M).",
            "functions": [
                sp_fn("frame_element_local", (E, A, I, L), elasticity.frame_element()["k"],
                      "Euler-Bernoulli frame element stiffness (eq 6), element axes, DOF (u1, v1, phi1, u2, v2, phi2); (..., 6, 6)."),
                sp_fn("axial_element_local", (E, A, L), elasticity.axial_element()["k"],
                      "Axial-only element stiffness (eq 7), element axes; (..., 6, 6)."),
                sp_fn("element_rotation", (elasticity.theta,), elasticity.rotation(),
                      "Rotation M of eq 8: u_local = M u_global; global stiffness M.T @ k @ M; (..., 6, 6)."),
            ]}


@dataclass(frozen=True)
class Function:
    """One generated function: its name, ordered argument symbols, output expression(s) and doc."""
    name: str
    args: tuple
    output: object          # sympy Expr, or a sympy Matrix (column vector -> 1-D trailing shape)
    doc: str
    cse_optimizations: object = "basic"   # sympy.cse's optimizations; None for large Jacobians (fast codegen)


def sp_fn(name, args, output, doc, cse_optimizations="basic"):
    return Function(name=name, args=tuple(args), output=output, doc=doc, cse_optimizations=cse_optimizations)


def sizing_module():
    z = sizing
    P, L, E = z.P, z.L, z.E
    return {"file": "sizing.py", "source": "fourbar/symbolic/sizing.py",
            "doc": "Section sizing: the smallest solid round diameter meeting each limit (the limits inverted for d).",
            "functions": [
                sp_fn("crank_deflection_diameter", (P, L, E, z.delta_max), z.crank_deflection_diameter(),
                      "d with the crank-tip deflection P L^3 / (3 E I(d)) (eq 22) equal to delta_max (eq 25); P = |R_at| > 0."),
                sp_fn("crank_bending_diameter", (P, L, z.sigma_a), z.crank_bending_diameter(),
                      "d with the root bending stress P L (d/2) / I(d) equal to sigma_a; P = |R_at| > 0."),
                sp_fn("follower_euler_diameter", (P, L, E), z.follower_euler_diameter(),
                      "d with Euler's load pi^2 E I(d) / L^2 (eq 19) equal to the compression P > 0 (eq 21 active)."),
                sp_fn("follower_johnson_diameter", (P, L, E, z.sigma_y), z.follower_johnson_diameter(),
                      "d with Johnson's short-column load equal to the compression P > 0."),
                sp_fn("johnson_transition_diameter", (L, E, z.sigma_y), z.johnson_transition_diameter(),
                      "d at which the slenderness L / sqrt(I/A) equals Johnson's limit (Euler below, Johnson above)."),
                sp_fn("follower_axial_diameter", (P, z.sigma_a), z.follower_axial_diameter(),
                      "d with the axial stress P / A(d) equal to sigma_a; P = |R_b| > 0."),
            ]}


# ---- joint design of sections and pivots (fourbar/symbolic/joint_design.py) --------------------
def joint_design_module():
    j = joint_design
    u = j.signed_utilisations()
    sub = _moved_pivots()
    load = DENTRIES + (qx, qy, fx, fy)
    main = sp.Matrix([u["torque"], u["deflection"], u["buckling_euler"]]).xreplace(sub)
    margs = X + load + (tau_max, E_c, delta_max, E_f, j.d_c, j.d_f)
    john = u["buckling_johnson"].xreplace(sub)
    jargs = X + load + (E_f, j.d_f, sigma_y_f)
    stress = sp.Matrix([u["crank_stress"], u["follower_stress"]]).xreplace(sub)
    sargs = X + load + (j.d_c, j.d_f, j.sigma_a)
    vol = j.link_volume()
    h, inner = j.pose_error_proxy(), j.pose_error_inner()
    lengths = j.link_lengths_squared()
    return {"file": "joint_design.py", "source": "fourbar/symbolic/joint_design.py",
            "doc": "Signed utilisations of the limits in the pivots and the diameters (d_c, d_f), their Jacobians with\n"
                   "respect to the random variables (a0x..b1y, d_c, d_f, E factor, force factor), the pose-error proxy,\n"
                   "link volume and squared link lengths; at one pose (moving pivots moved by D, load at the pose's q).",
            "functions": [
                sp_fn("joint_utilisations", margs, main,
                      "(T / tau_max, delta / delta_max, R_b / P_euler) at one pose, signed (eqs 18, 25, 21), solid round\n"
                      "crank and follower of diameters d_c, d_f. Shape (..., 3)."),
                sp_fn("joint_utilisations_jacobian", margs, j.random_jacobian(main),
                      "Exact Jacobian of joint_utilisations with respect to (a0x..b1y, d_c, d_f, e_E, s_F), the factors\n"
                      "on E and on the force at 1. Shape (..., 3, 12)."),
                sp_fn("joint_johnson_utilisation", jargs, john,
                      "R_b / P_J (Johnson's short-column load of a solid round follower of diameter d_f) at one pose."),
                sp_fn("joint_johnson_utilisation_gradient", jargs, j.random_jacobian(john),
                      "Exact gradient of joint_johnson_utilisation with respect to the 12 random variables; shape (..., 12)."),
                sp_fn("joint_stress_utilisations", sargs, stress,
                      "(crank root bending stress, follower axial stress) / sigma_a at one pose, signed. Shape (..., 2)."),
                sp_fn("joint_stress_utilisations_jacobian", sargs, j.random_jacobian(stress),
                      "Exact Jacobian of joint_stress_utilisations with respect to the 12 random variables; (..., 2, 12)."),
                sp_fn("pose_error_inner", X + DENTRIES + j.POSE_POINTS, inner,
                      "The pose-error proxy's inner variables (D a1 - a0, D a1 - c, g_a, D b1 - b0, D b1 - c, g_b) at one\n"
                      "pose, c the centroid of its p, q, r. Shape (..., 10)."),
                sp_fn("pose_error_inner_jacobian", X + DENTRIES + j.POSE_POINTS, inner.jacobian(sp.Matrix(X)),
                      "Exact Jacobian of pose_error_inner with respect to X; shape (..., 10, 8)."),
                sp_fn("pose_error_proxy", j.INNER + j.POSE_POINTS + DENTRIES + j.FIRST_POINTS, h,
                      "Squared distances of the prescribed p, q, r from the closest pose the mechanism reaches, to first\n"
                      "order in the residuals of eqs 1, 2 (symbolic/joint_design.py), from the inner variables. Shape (..., 3)."),
                sp_fn("pose_error_proxy_jacobian", j.INNER + j.POSE_POINTS + DENTRIES + j.FIRST_POINTS, h.jacobian(sp.Matrix(j.INNER)),
                      "Exact Jacobian of pose_error_proxy with respect to the inner variables; shape (..., 3, 10)."),
                sp_fn("link_volume", j.DESIGN, vol,
                      "pi/4 (d_c^2 |a1 - a0| + d_f^2 |b1 - b0|): volume of the solid round crank and follower."),
                sp_fn("link_volume_gradient", j.DESIGN, sp.Matrix([sp.diff(vol, v) for v in j.DESIGN]),
                      "Exact gradient of link_volume with respect to (a0x..b1y, d_c, d_f); shape (..., 10)."),
                sp_fn("link_lengths_squared", X, lengths,
                      "Squared lengths (crank, coupler, follower, ground) of the pivots in pose 1. Shape (..., 4)."),
                sp_fn("link_lengths_squared_jacobian", X, lengths.jacobian(sp.Matrix(X)),
                      "Exact Jacobian of link_lengths_squared with respect to X; shape (..., 4, 8)."),
            ]}


def all_modules():
    """Every generated module's specification, in a fixed order."""
    return [motion_module(), compensation_module(), statics_module(), constraints_module(), kinematic_constraints_module(),
            elastic_module(), elements_module(), sizing_module(), joint_design_module()]
