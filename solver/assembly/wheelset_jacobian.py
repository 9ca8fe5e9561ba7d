"""Exact Jacobian of the assembled kernel's wheel/rail forces on one wheelset (issue 25).

:func:`wheelset_block` is ∂(F_Y, M_Z)/∂(y, ψ, ẏ, ψ̇) of
``solver.assembly.nonlinear_kernel.wheelset_forces`` (its docstring has the force law: MIT
report App. C.2, C.3, G), differentiated term by term:

* geometry: the cubic Hermite interpolant's derivative in y of each row (Δr', δ_L', δ_R',
  φ', with the node slopes of the geometry array) and of the roll slope φ' (φ'', the
  interpolant's second derivative); beyond the grid the end tangent's slope, and zero for
  φ'' (the rows go on linearly);
* creepages of wheel s = ±1 (C-6, C-7): ∂ξx/∂y = -s Δr'/(2 r0), ∂ξx/∂ψ̇ = -s a/V,
  ∂ξy/∂ψ = -1, ∂ξy/∂ẏ = 1/V, ∂ξsp/∂y = -s δ_s'/r0, ∂ξsp/∂ψ̇ = 1/V;
* the creep law at the constant wheel load W/2, ∂(F_x, F_y, M_z)/∂(ξx, ξy, ξsp)
  (:func:`creep_slopes`): Kalker linear, constant, Kalker's coefficients
  [[-f33, 0, 0], [0, -f11, -f12], [0, f12, -f22]] (C-8..C-10) — which are every law's
  slopes in its linear range (small creepage); App. G's heuristic, F = ε(β) F' with
  F' = K ξ, β = |F'_xy|/(μN): dF = ε K dξ + F' ε'(β) (F'_x K_x + F'_y K_y)·dξ/(|F'_xy| μN)
  (ε' of ``solver.creep.heuristic.saturation_slope``; at F'_xy = 0 the second term
  vanishes with F'); FASTSIM and Polach by complex step of the compiled law
  (``solver.complex_step``: the laws evaluate in complex arithmetic), exact to round-off,
  the branch taken (FASTSIM's adhesion/slip of each element) differentiated as taken.
  At zero creepage Polach's s_C = 0 has no complex step; there the slopes are its linear
  limit, F_x = -f33 ξx, F_y = -f11 ξy - |f12| ξsp, M_z = 0 (the closed form's limit, ε → 0
  and K_M → -(2/3)|ε_M|; Polach gives no spin moment, and its spin force takes |f12|);
* sums F = Σ F_y,s, M = Σ(-s a F_x,s + M_z,s);
* gravitational stiffness (C-23, C-26): ∂F/∂y = -(W/2)(δ_L' - δ_R' + 2φ'),
  ∂M/∂ψ = (W/2) a (δ_L + δ_R), ∂M/∂y = (W/2) a ψ (δ_L' + δ_R');
* gyroscopic coupling (C-24, C-27), spin = g I_wy V/r0 φ'(y): ∂F/∂ψ̇ = spin,
  ∂M/∂ẏ = -spin, ∂F/∂y = g I_wy V/r0 φ'' ψ̇, ∂M/∂y = -g I_wy V/r0 φ'' ẏ;
* the flange spring: ∂F/∂y = -k_f beyond ±y_fc.

tests/assembly/test_wheelset_jacobian.py checks it against Richardson-extrapolated central
differences of ``wheelset_forces`` (≤ 1.1e-9 of a row, every law, linear and profile
geometry, tread and flange) and shows with it that the assembled linear system is the
kernel's Jacobian at centred running to round-off (5e-17; the kernel's docstring states it,
central differences can show it to 1e-6).

The integrator (``nonlinear_integrator``) keeps its central-difference blocks
(``nonlinear_kernel.contact_block``): a W-method keeps its order with any J, and with this
block a 10-s locomotive run took 0.96-0.98 × the CPU time with the default heuristic law,
while FASTSIM's complex step costs 1.2 × its eight differences (docs/benchmarks.md, "Exact
wheel/rail Jacobians").
"""

from __future__ import annotations

import numpy as np
from numba import njit

from solver.assembly.nonlinear_kernel import (
    ANGLE_LEFT,
    ANGLE_LEFT_CENTRE,
    ANGLE_RIGHT,
    ANGLE_RIGHT_CENTRE,
    CREEP_LAW,
    DELTA_R,
    F11,
    F12,
    F22,
    F33,
    FLANGE_CLEARANCE,
    FLANGE_STIFFNESS,
    FRICTION,
    GRAVITY_LOAD,
    GRID_START,
    GRID_STEP,
    GYROSCOPIC,
    HALF_DISTANCE,
    N_FUNCTIONS,
    ROLL,
    ROLLING_RADIUS,
    SPEED,
    WHEEL_LOAD,
    _interpolated,
    creep,
)
from solver.complex_step import STEP
from solver.creep.heuristic import saturation, saturation_slope

HEURISTIC, KALKER_LINEAR, POLACH = 0, 1, 3
"""Indices in ``nonlinear_kernel.CREEP_LAWS``: the heuristic and Kalker linear are
differentiated in closed form, FASTSIM and Polach by complex step (Polach at zero creepage
by its linear limit)."""


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def creep_slopes(xi_x, xi_y, xi_sp, load, f11, f12, f22, f33, friction, law, slopes):  # type: ignore[no-untyped-def]  # numba kernel: numba infers its types at compile time
    """∂(F_x, F_y, M_z)/∂(ξx, ξy, ξsp) of the kernel's creep law at a fixed load and
    coefficients, into ``slopes`` (3 × 3; module docstring)."""
    slopes[:, :] = 0.0
    if law in (HEURISTIC, KALKER_LINEAR):
        limit = friction * load
        if load <= 0.0 or (law == HEURISTIC and limit <= 0.0):
            return
        scale, slope, fx, fy, mz = 1.0, 0.0, 0.0, 0.0, 0.0
        if law == HEURISTIC:
            fx, fy, mz = -f33 * xi_x, -f11 * xi_y - f12 * xi_sp, f12 * xi_y - f22 * xi_sp
            resultant = np.sqrt(fx * fx + fy * fy)
            scale = saturation(resultant / limit)
            if resultant > 0.0:  # ε'(β) ∂β/∂(F'x, F'y); zero with F' at F' = 0
                slope = saturation_slope(resultant / limit) / (resultant * limit)
        slopes[0, 0], slopes[1, 1], slopes[1, 2] = -scale * f33, -scale * f11, -scale * f12
        slopes[2, 1], slopes[2, 2] = scale * f12, -scale * f22
        # d_beta · |F'| μN = (F'x K_x + F'y K_y)·dξ, K_x = (-f33, 0, 0), K_y = (0, -f11, -f12)
        d_beta = (-slope * f33 * fx, -slope * f11 * fy, -slope * f12 * fy)
        for row, linear in enumerate((fx, fy, mz)):
            for column in range(3):
                slopes[row, column] += linear * d_beta[column]
        return
    if law == POLACH and xi_x == 0.0 and xi_y == 0.0 and xi_sp == 0.0:
        if load > 0.0:  # zero creepage: the linear limit (s_C = 0 has no complex step)
            slopes[0, 0], slopes[1, 1], slopes[1, 2] = -f33, -f11, -abs(f12)
        return
    for column in range(3):
        step = 1j * STEP
        out = creep(xi_x + (step if column == 0 else 0.0), xi_y + (step if column == 1 else 0.0),
                    xi_sp + (step if column == 2 else 0.0), load, f11, f12, f22, f33,
                    friction, law)
        for row in range(3):
            slopes[row, column] = out[row].imag / STEP


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _geometry_slopes(g, y, p):  # type: ignore[no-untyped-def]  # numba kernel: numba infers its types at compile time
    """d/dy of ``nonlinear_kernel._interpolated``'s (Δr, δ_L, δ_R, φ, φ') at y: the Hermite
    interpolant's first derivative of each row and its second of φ; beyond the grid the end
    node's slopes and 0."""
    step = p[GRID_STEP]
    position = (y - p[GRID_START]) / step
    last = g.shape[1] - 1
    slope = N_FUNCTIONS
    if position <= 0.0 or position >= last:
        node = 0 if position <= 0.0 else last
        return (g[slope + DELTA_R, node], g[slope + ANGLE_LEFT, node],
                g[slope + ANGLE_RIGHT, node], g[slope + ROLL, node], 0.0)
    k = min(int(np.floor(position)), last - 1)
    t = position - k
    second = ((12 * t - 6) * (g[ROLL, k] - g[ROLL, k + 1]) / (step * step)
              + ((6 * t - 4) * g[slope + ROLL, k] + (6 * t - 2) * g[slope + ROLL, k + 1]) / step)
    return (_hermite_slope(g, DELTA_R, k, t, step), _hermite_slope(g, ANGLE_LEFT, k, t, step),
            _hermite_slope(g, ANGLE_RIGHT, k, t, step), _hermite_slope(g, ROLL, k, t, step),
            second)


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _hermite_slope(g, row, k, t, step):  # type: ignore[no-untyped-def]  # numba kernel: numba infers its types at compile time
    """d/dy of the cubic Hermite interpolant of ``row`` at t in [node k, k + 1]:
    (h00' v_k + h01' v_{k+1})/step + h10' m_k + h11' m_{k+1}, with h00' = 6t² - 6t = -h01',
    h10' = 3t² - 4t + 1, h11' = 3t² - 2t."""
    t2 = t * t
    return (((6 * t2 - 6 * t) * (g[row, k] - g[row, k + 1])) / step
            + (3 * t2 - 4 * t + 1) * g[N_FUNCTIONS + row, k]
            + (3 * t2 - 2 * t) * g[N_FUNCTIONS + row, k + 1])


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def wheelset_block(y, psi, ydot, psidot, g, p):  # type: ignore[no-untyped-def]  # numba kernel: numba infers its types at compile time
    """∂(F_Y, M_Z)/∂(y, ψ, ẏ, ψ̇) of ``nonlinear_kernel.wheelset_forces`` at that state
    (2 × 4, SI; module docstring)."""
    speed, a, r0 = p[SPEED], p[HALF_DISTANCE], p[ROLLING_RADIUS]
    delta_r, angle_left, angle_right, _, roll_slope = _interpolated(g, y, p)
    d_delta_r, d_left, d_right, d_roll, d_roll_slope = _geometry_slopes(g, y, p)
    xi_y = ydot / speed - psi
    block = np.zeros((2, 4))
    law = np.empty((3, 3))
    for side, angle, centre, d_angle in ((1.0, angle_left, p[ANGLE_LEFT_CENTRE], d_left),
                                         (-1.0, angle_right, p[ANGLE_RIGHT_CENTRE], d_right)):
        xi_x = -side * (a * psidot / speed + delta_r / (2.0 * r0))
        xi_sp = psidot / speed - side * (angle - centre) / r0
        creep_slopes(xi_x, xi_y, xi_sp, p[WHEEL_LOAD], p[F11], p[F12], p[F22], p[F33],
                     p[FRICTION], int(p[CREEP_LAW]), law)
        # ∂ξx/∂y, ∂ξx/∂ψ̇, ∂ξsp/∂y; ∂ξy/∂ψ = -1, ∂ξy/∂ẏ = ∂ξsp/∂ψ̇ = 1/V
        x_y, x_psidot = -side * d_delta_r / (2.0 * r0), -side * a / speed
        sp_y = -side * d_angle / r0
        for row, weight, out in ((1, 1.0, 0), (0, -side * a, 1), (2, 1.0, 1)):
            block[out, 0] += weight * (law[row, 0] * x_y + law[row, 2] * sp_y)
            block[out, 1] -= weight * law[row, 1]
            block[out, 2] += weight * law[row, 1] / speed
            block[out, 3] += weight * (law[row, 0] * x_psidot + law[row, 2] / speed)
    load = p[GRAVITY_LOAD]
    block[0, 0] -= load * (d_left - d_right + 2.0 * d_roll)
    block[1, 0] += load * a * psi * (d_left + d_right)
    block[1, 1] += load * a * (angle_left + angle_right)
    gyroscopic = p[GYROSCOPIC] * speed / r0
    block[0, 3] += gyroscopic * roll_slope
    block[1, 2] -= gyroscopic * roll_slope
    block[0, 0] += gyroscopic * d_roll_slope * psidot
    block[1, 0] -= gyroscopic * d_roll_slope * ydot
    if y > p[FLANGE_CLEARANCE] or y < -p[FLANGE_CLEARANCE]:
        block[0, 0] -= p[FLANGE_STIFFNESS]
    return block

