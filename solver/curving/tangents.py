"""Exact derivatives of the wheelset contact kernel (forward mode, MIT report App. F.1, G).

:func:`patch_tangents` differentiates what :func:`solver.curving.contact._patches` computes
for each patch — the patch force F = N n + F_x t1 + F_y t2 and its moment P × F + M_z n
about the wheelset centre — and the axle direction e_a, with respect to any n inputs, given
the derivatives of the kernel's own inputs (wheel excursions, wheelset lateral position,
yaw, spin and patch loads) with respect to them. It reads the values from the kernel's
output and follows the same chain:

* table values (radius, contact angle, lateral position, roll, creep coefficients) are
  linear between nodes: their slope is the segment's, zero beyond the table's ends;
* e_a and the wheel surface are R(ψ, φ) applied to the wheel-frame point and normal, so
  dP = dR·p + R·dp (dR from dψ and dφ);
* the patch azimuth α solves g(α) = n_x(1 + κ(y + P_y)) - κ n_y P_x = 0, so dα = -g_p/g_α
  (implicit function theorem at the kernel's converged α);
* slip, contact-plane axes t1 = (e_x - n_x n)/|e_x - n_x n|, t2 = n × t1 and the creepages
  (G-3..G-8) by the product rule;
* the creep law (G-1, G-2, G-10..G-13): f ∝ N^(2/3), N, N^(4/3) scaling, β = F'_r/(μN),
  F = ε(β) F' with dε/dβ from :func:`solver.creep.heuristic.saturation_slope`. At zero load
  the derivative is the one-sided limit from positive load (the law is fully saturated
  there: F → μN F'/F'_r), which is what a forward difference in the flange share sees.
  The other compiled laws (Kalker linear, FASTSIM, Polach: ``wheel_rail.creep_law``) are
  differentiated by central differences of the compiled law in its eight inputs (creepages,
  load, coefficients; :func:`_creep_difference_tangent`), the rest of the chain exactly.
  FASTSIM's discrete force is piecewise smooth in the creepages (an element changes from
  adhesion to slip): the difference quotient is a secant across at most one such change,
  enough for Newton's method, which converges on the residual (the equations themselves
  are exact). FASTSIM is differentiated on the coarser :data:`JACOBIAN_GRID`.

tests/curving/test_tangents.py checks every entry against central differences.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from solver.creep.compiled import patch_creep_on_grid
from solver.creep.heuristic import saturation, saturation_slope
from solver.curving.contact import (
    AZIMUTH,
    CREEP,
    CREEPAGE,
    FORCE,
    LATERAL,
    LOAD,
    LONGITUDINAL,
    NORMAL,
    POSITION,
    _interp_row,
)

CREEPAGE_STEP = 1e-7
"""Step of the central differences of a law in ξx and ξy (-): well inside the linear range
of a tread patch (saturation begins near 1e-3) and far above rounding (~1e-16/1e-7)."""
SPIN_STEP = 1e-5
"""Step in ξsp (1/m): the spin creepage of a tread patch is ~1e-2/m, of a flange ~1/m."""
RELATIVE_STEP = 1e-6
"""Relative step in the patch load (of N0) and in each coefficient."""
JACOBIAN_GRID = (8, 20)
"""(strips, elements) of the FASTSIM differentiated for the Jacobian: an eighth of the
default grid's cells (the residual keeps the default grid). Its slopes differ from the fine
grid's by FASTSIM's discretisation error (a few per cent where the patch partly slides), so
Newton's method converges linearly at about that rate instead of quadratically; 16 law
calls per patch on the fine grid made the Jacobian ~30× the heuristic's solve."""

_P, _N, _T1, _T2 = POSITION.start, NORMAL.start, LONGITUDINAL.start, LATERAL.start
_XI, _F, _FORCE = CREEPAGE.start, CREEP.start, FORCE.start


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _interp_slope(y, x, i):
    """d(weight)/dx of :func:`_interp_row` on segment i: 1/Δy inside the table, 0 beyond."""
    if x <= y[0] or x >= y[-1]:
        return 0.0
    return 1.0 / (y[i + 1] - y[i])


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _rotate(rot, d_rot, v, d_v, out):
    """out = d(R v) = dR·v + R·dv, (3, n)."""
    for r in range(3):
        for k in range(out.shape[1]):
            out[r, k] = (d_rot[r, 0, k] * v[0] + d_rot[r, 1, k] * v[1] + d_rot[r, 2, k] * v[2]
                         + rot[r, 0] * d_v[0, k] + rot[r, 1] * d_v[1, k] + rot[r, 2] * d_v[2, k])


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _cross_tangent(a, d_a, b, d_b, out):
    """out = d(a × b) = da × b + a × db, (3, n)."""
    for k in range(out.shape[1]):
        out[0, k] = d_a[1, k] * b[2] - d_a[2, k] * b[1] + a[1] * d_b[2, k] - a[2] * d_b[1, k]
        out[1, k] = d_a[2, k] * b[0] - d_a[0, k] * b[2] + a[2] * d_b[0, k] - a[0] * d_b[2, k]
        out[2, k] = d_a[0, k] * b[1] - d_a[1, k] * b[0] + a[0] * d_b[1, k] - a[1] * d_b[0, k]


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _dot_tangent(a, d_a, b, d_b, out):
    """out = d(a · b) = da·b + a·db, (n,)."""
    for k in range(out.size):
        out[k] = (d_a[0, k] * b[0] + d_a[1, k] * b[1] + d_a[2, k] * b[2]
                  + a[0] * d_b[0, k] + a[1] * d_b[1, k] + a[2] * d_b[2, k])


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _rotation_tangent(yaw, roll, d_yaw, d_roll, rot, d_rot):
    """R(ψ, φ) of the kernel (yaw about z, then roll about the axle) and dR, (3, 3, n)."""
    cy, sy, cr, sr = np.cos(yaw), np.sin(yaw), np.cos(roll), np.sin(roll)
    rot[0, 0], rot[0, 1], rot[0, 2] = cy, -sy * cr, sy * sr
    rot[1, 0], rot[1, 1], rot[1, 2] = sy, cy * cr, -cy * sr
    rot[2, 0], rot[2, 1], rot[2, 2] = 0.0, sr, cr
    by_yaw = ((-sy, -cy * cr, cy * sr), (cy, -sy * cr, sy * sr), (0.0, 0.0, 0.0))
    by_roll = ((0.0, sy * sr, sy * cr), (0.0, -cy * sr, -cy * cr), (0.0, cr, -sr))
    for r in range(3):
        for c in range(3):
            for k in range(d_yaw.size):
                d_rot[r, c, k] = by_yaw[r][c] * d_yaw[k] + by_roll[r][c] * d_roll[k]


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _coefficient(table, i, w, side, region, d_w, d_out):
    """A tabulated patch value at weight w of segment i, and its derivative into d_out."""
    low, high = table[i, side, region], table[i + 1, side, region]
    for k in range(d_out.size):
        d_out[k] = (high - low) * d_w[k]
    return low * (1 - w) + high * w


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _creep_tangent(xi, d_xi, raw_load, d_load, coefficients, d_coefficients,
                   nominal_load, friction, d_creep):
    """d(F_x, F_y, M_z) of the heuristic law at one patch (module docstring), (3, n).

    ``coefficients``: the patch's f11, f12, f22, f33 at the nominal load (interpolated),
    ``d_coefficients`` their derivatives (4, n); ``raw_load``: the patch load before the
    kernel clips it at zero."""
    n = d_load.size
    d_creep[:, :] = 0.0
    c11, c12, c22, c33 = coefficients[0], coefficients[1], coefficients[2], coefficients[3]
    if raw_load < 0.0:
        return
    if raw_load == 0.0:
        # F = μN·F'/F'_r near N = 0, where F' → -(f33 ξx, f11 ξy)·(N/N0)^(2/3)
        lx, ly = -c33 * xi[0], -c11 * xi[1]
        resultant = np.sqrt(lx * lx + ly * ly)
        if resultant > 0.0:
            for k in range(n):
                d_creep[0, k] = friction * d_load[k] * lx / resultant
                d_creep[1, k] = friction * d_load[k] * ly / resultant
        return
    ratio = raw_load / nominal_load
    r23 = ratio ** (2.0 / 3.0)
    a11, a12, a22, a33 = r23 * c11, ratio * c12, r23 * r23 * c22, r23 * c33
    lx, ly = -a33 * xi[0], -a11 * xi[1] - a12 * xi[2]
    lm = a12 * xi[1] - a22 * xi[2]
    limit = friction * raw_load
    resultant = np.sqrt(lx * lx + ly * ly)
    beta = resultant / limit
    eps, slope = saturation(beta), saturation_slope(beta)
    for k in range(n):
        d_ratio = d_load[k] / nominal_load
        d_r23 = 2.0 / 3.0 * r23 / ratio * d_ratio
        d11 = d_r23 * c11 + r23 * d_coefficients[0, k]
        d12 = d_ratio * c12 + ratio * d_coefficients[1, k]
        d22 = 2.0 * r23 * d_r23 * c22 + r23 * r23 * d_coefficients[2, k]
        d33 = d_r23 * c33 + r23 * d_coefficients[3, k]
        d_lx = -(d33 * xi[0] + a33 * d_xi[0, k])
        d_ly = -(d11 * xi[1] + a11 * d_xi[1, k] + d12 * xi[2] + a12 * d_xi[2, k])
        d_lm = d12 * xi[1] + a12 * d_xi[1, k] - d22 * xi[2] - a22 * d_xi[2, k]
        d_beta = -beta * d_load[k] / raw_load
        if resultant > 0.0:
            d_beta += (lx * d_lx + ly * d_ly) / (resultant * limit)
        d_eps = slope * d_beta
        d_creep[0, k] = d_eps * lx + eps * d_lx
        d_creep[1, k] = d_eps * ly + eps * d_ly
        d_creep[2, k] = d_eps * lm + eps * d_lm


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _law_at(inputs, nominal_load, friction, law):
    """(F_x, F_y, M_z) of the law of index ``law`` at inputs (ξx, ξy, ξsp, N, f11, f12,
    f22, f33 at the nominal load), the coefficients scaled to N as the kernel does (G-10)."""
    load = max(inputs[3], 0.0)
    ratio = load / nominal_load
    r23 = ratio ** (2.0 / 3.0)
    return patch_creep_on_grid(inputs[0], inputs[1], inputs[2], load, r23 * inputs[4],
                               ratio * inputs[5], r23 * r23 * inputs[6], r23 * inputs[7],
                               friction, law, JACOBIAN_GRID[0], JACOBIAN_GRID[1])


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _creep_difference_tangent(xi, d_xi, raw_load, d_load, coefficients, d_coefficients,
                              nominal_load, friction, law, d_creep):
    """d(F_x, F_y, M_z) of any compiled law (Kalker linear, FASTSIM, Polach) at one patch,
    (3, n), by central differences of the law in its eight inputs (module docstring; the
    heuristic keeps :func:`_creep_tangent`'s exact form). Steps: :data:`CREEPAGE_STEP` in
    ξx, ξy, :data:`SPIN_STEP` (1/m) in ξsp, :data:`RELATIVE_STEP` of N0 in the load and of
    each coefficient; at zero load the load difference is one-sided (forward), as the
    flange share sees it."""
    d_creep[:, :] = 0.0
    if raw_load < 0.0:
        return
    base = np.empty(8)
    base[0], base[1], base[2], base[3] = xi[0], xi[1], xi[2], raw_load
    base[4:] = coefficients
    steps = np.empty(8)
    steps[0], steps[1], steps[2] = CREEPAGE_STEP, CREEPAGE_STEP, SPIN_STEP
    steps[3] = RELATIVE_STEP * nominal_load
    for m in range(4):
        steps[4 + m] = RELATIVE_STEP * max(abs(coefficients[m]), 1e-300)
    slopes = np.empty((3, 8))
    trial = base.copy()
    for j in range(8):
        trial[j] = base[j] + steps[j]
        plus = _law_at(trial, nominal_load, friction, law)
        if j == 3 and raw_load - steps[j] < 0.0:
            trial[j], width = base[j], steps[j]
        else:
            trial[j], width = base[j] - steps[j], 2.0 * steps[j]
        minus = _law_at(trial, nominal_load, friction, law)
        trial[j] = base[j]
        for r in range(3):
            slopes[r, j] = (plus[r] - minus[r]) / width
    for k in range(d_load.size):
        for r in range(3):
            total = slopes[r, 3] * d_load[k]
            for j in range(3):
                total += slopes[r, j] * d_xi[j, k]
            for m in range(4):
                total += slopes[r, 4 + m] * d_coefficients[m, k]
            d_creep[r, k] = total


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _azimuth_tangent(point, normal, point_a, normal_a, d_point, d_normal, lateral, d_lateral,
                     curvature):
    """Adds dα·(∂P/∂α, ∂n/∂α) to d_point, d_normal, dα = -g_p/g_α (module docstring)."""
    base = 1.0 + curvature * (lateral + point[1])
    g_a = (normal_a[0] * base + normal[0] * curvature * point_a[1]
           - curvature * (normal_a[1] * point[0] + normal[1] * point_a[0]))
    for k in range(d_lateral.size):
        g_p = (d_normal[0, k] * base + normal[0] * curvature * (d_lateral[k] + d_point[1, k])
               - curvature * (d_normal[1, k] * point[0] + normal[1] * d_point[0, k]))
        d_alpha = -g_p / g_a
        for r in range(3):
            d_point[r, k] += point_a[r] * d_alpha
            d_normal[r, k] += normal_a[r] * d_alpha


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def patch_tangents(y, lateral_position, rolling_radius, contact_angle, roll_table, f11, f12,
                   f22, f33, nominal_load, friction, law, r0, excursions, lateral, yaw, spin,
                   curvature, patches, axle, d_excursions, d_lateral, d_yaw, d_spin, d_loads,
                   d_force, d_moment, d_axle):
    """Derivatives (module docstring) of each patch's force and moment, d_force and d_moment
    (2, 2, 3, n), and of the axle direction, d_axle (3, n), from those of the kernel inputs:
    d_excursions (2, n), d_lateral, d_yaw, d_spin (n,), d_loads (2, 2, n). ``patches`` and
    ``axle`` are the kernel's output at the same inputs."""
    n = d_lateral.size
    mean = 0.5 * (excursions[0] + excursions[1])
    mean_i, mean_w = _interp_row(y, mean)
    roll = roll_table[mean_i] * (1 - mean_w) + roll_table[mean_i + 1] * mean_w
    roll_slope = (roll_table[mean_i + 1] - roll_table[mean_i]) * _interp_slope(y, mean, mean_i)
    d_roll = 0.5 * roll_slope * (d_excursions[0] + d_excursions[1])
    rot, d_rot = np.empty((3, 3)), np.empty((3, 3, n))
    _rotation_tangent(yaw, roll, d_yaw, d_roll, rot, d_rot)
    d_axle[:, :] = d_rot[:, 1, :]
    omega, d_omega = (1.0 + spin) / r0, d_spin / r0
    d_w, d_radius, d_angle, d_axial = np.empty(n), np.empty(n), np.empty(n), np.empty(n)
    coefficients, d_coefficients = np.empty(4), np.empty((4, n))
    d_pw, d_nw = np.zeros((3, n)), np.zeros((3, n))
    d_point, d_normal = np.empty((3, n)), np.empty((3, n))
    d_cross, d_slip, d_t1, d_t2 = (np.empty((3, n)), np.empty((3, n)), np.empty((3, n)),
                                   np.empty((3, n)))
    d_xi, d_creep, d_tmp = np.empty((3, n)), np.empty((3, n)), np.empty((3, n))
    d_dot, slip, cross = np.empty(n), np.empty(3), np.empty(3)
    point_a, normal_a = np.empty(3), np.empty(3)
    for side in range(2):
        sign = 1.0 if side == 0 else -1.0
        i, w = _interp_row(y, excursions[side])
        d_w[:] = _interp_slope(y, excursions[side], i) * d_excursions[side]
        for region in range(2):
            o = patches[side, region]
            point, normal, t1, t2 = o[_P:_P + 3], o[_N:_N + 3], o[_T1:_T1 + 3], o[_T2:_T2 + 3]
            radius = _coefficient(rolling_radius, i, w, side, region, d_w, d_radius)
            angle = _coefficient(contact_angle, i, w, side, region, d_w, d_angle)
            axial = sign * _coefficient(lateral_position, i, w, side, region, d_w, d_axial)
            sa, ca = np.sin(o[AZIMUTH]), np.cos(o[AZIMUTH])
            cd, sd = np.cos(angle), np.sin(angle)
            pw, nw = (radius * sa, axial, -radius * ca), (-cd * sa, -sign * sd, cd * ca)
            d_pw[0], d_pw[1], d_pw[2] = d_radius * sa, sign * d_axial, -d_radius * ca
            d_nw[0], d_nw[1], d_nw[2] = sd * sa * d_angle, -sign * cd * d_angle, -sd * ca * d_angle
            _rotate(rot, d_rot, pw, d_pw, d_point)
            _rotate(rot, d_rot, nw, d_nw, d_normal)
            # ∂P/∂α = R (r cos α, 0, r sin α), ∂n/∂α = -cos δ · R (cos α, 0, sin α)
            for r in range(3):
                point_a[r] = radius * (rot[r, 0] * ca + rot[r, 2] * sa)
                normal_a[r] = -cd * (rot[r, 0] * ca + rot[r, 2] * sa)
            _azimuth_tangent(point, normal, point_a, normal_a, d_point, d_normal, lateral,
                             d_lateral, curvature)
            # slip = ω e_a × P + (κ(P_y + y) + 1, -κ P_x, 0), as in the kernel
            cross[0] = axle[1] * point[2] - axle[2] * point[1]
            cross[1] = axle[2] * point[0] - axle[0] * point[2]
            cross[2] = axle[0] * point[1] - axle[1] * point[0]
            slip[0] = omega * cross[0] + curvature * (point[1] + lateral) + 1.0
            slip[1] = omega * cross[1] - curvature * point[0]
            slip[2] = omega * cross[2]
            _cross_tangent(axle, d_axle, point, d_point, d_cross)
            for k in range(n):
                d_slip[0, k] = (d_omega[k] * cross[0] + omega * d_cross[0, k]
                                + curvature * (d_point[1, k] + d_lateral[k]))
                d_slip[1, k] = (d_omega[k] * cross[1] + omega * d_cross[1, k]
                                - curvature * d_point[0, k])
                d_slip[2, k] = d_omega[k] * cross[2] + omega * d_cross[2, k]
            # t1 = u/|u|, u = e_x - n_x n: dt1 = (du - t1 (t1·du))/|u|
            norm_u = np.sqrt((1.0 - normal[0] ** 2) ** 2 + (normal[0] * normal[1]) ** 2
                             + (normal[0] * normal[2]) ** 2)
            for k in range(n):
                du0 = -2.0 * normal[0] * d_normal[0, k]
                du1 = -d_normal[0, k] * normal[1] - normal[0] * d_normal[1, k]
                du2 = -d_normal[0, k] * normal[2] - normal[0] * d_normal[2, k]
                along = t1[0] * du0 + t1[1] * du1 + t1[2] * du2
                d_t1[0, k] = (du0 - t1[0] * along) / norm_u
                d_t1[1, k] = (du1 - t1[1] * along) / norm_u
                d_t1[2, k] = (du2 - t1[2] * along) / norm_u
            _cross_tangent(normal, d_normal, t1, d_t1, d_t2)
            _dot_tangent(slip, d_slip, t1, d_t1, d_xi[0])
            _dot_tangent(slip, d_slip, t2, d_t2, d_xi[1])
            _dot_tangent(axle, d_axle, normal, d_normal, d_dot)
            spin_along = axle[0] * normal[0] + axle[1] * normal[1] + axle[2] * normal[2]
            for k in range(n):
                d_xi[2, k] = (d_omega[k] * spin_along + omega * d_dot[k]
                              - curvature * d_normal[2, k])
            coefficients[0] = _coefficient(f11, i, w, side, region, d_w, d_coefficients[0])
            coefficients[1] = _coefficient(f12, i, w, side, region, d_w, d_coefficients[1])
            coefficients[2] = _coefficient(f22, i, w, side, region, d_w, d_coefficients[2])
            coefficients[3] = _coefficient(f33, i, w, side, region, d_w, d_coefficients[3])
            if law == 0:
                _creep_tangent(o[_XI:_XI + 3], d_xi, o[LOAD], d_loads[side, region],
                               coefficients, d_coefficients, nominal_load, friction, d_creep)
            else:
                _creep_difference_tangent(o[_XI:_XI + 3], d_xi, o[LOAD], d_loads[side, region],
                                          coefficients, d_coefficients, nominal_load,
                                          friction, law, d_creep)
            # F = N n + F_x t1 + F_y t2; M = P × F + M_z n
            load, fx, fy, mz = o[LOAD], o[_F], o[_F + 1], o[_F + 2]
            force = o[_FORCE:_FORCE + 3]
            d_f = d_force[side, region]
            for r in range(3):
                for k in range(n):
                    d_f[r, k] = (d_loads[side, region, k] * normal[r] + load * d_normal[r, k]
                                 + d_creep[0, k] * t1[r] + fx * d_t1[r, k]
                                 + d_creep[1, k] * t2[r] + fy * d_t2[r, k])
            _cross_tangent(point, d_point, force, d_f, d_tmp)
            for r in range(3):
                for k in range(n):
                    d_moment[side, region, r, k] = (d_tmp[r, k] + d_creep[2, k] * normal[r]
                                                    + mz * d_normal[r, k])
