"""The truck's equilibrium equations and their Newton iteration, compiled (MIT App. H).

:func:`truck_residual` evaluates the scaled residuals of :class:`solver.curving.truck.
TruckCurving` in one call: both wheelsets' contact outputs (``solver.curving.wheelset``)
plus the generalized suspension forces -K q, the primary springs (H.1.2), the secondary
breakaway torque (Fig. H.7) and the external forces on the suspended coordinates;
:func:`truck_jacobian` also their exact Jacobian. :func:`newton` is Newton's method on them
with the lateral step cap and the backtracking line search of the truck solver. The truck's
fixed data travel as one tuple (:data:`TRUCK_FIELDS`, built by ``TruckCurving``).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from solver.curving.contact import FIELDS
from solver.curving.smoothing import compact_clip, compact_clip_slope
from solver.curving.suspension import spring_force, spring_slope
from solver.curving.wheelset import _jacobian, _outputs

TRUCK_FIELDS = ("scales", "row_scales", "jacobian_scales", "suspended", "curvature_q",
                "offset_q", "external", "stiffness", "half_wheelbase", "half_spacing",
                "lateral_rates", "lateral_breakpoints", "lateral_width",
                "longitudinal_rates", "longitudinal_breakpoints", "longitudinal_width",
                "yaw_stiffness", "breakaway_torque", "breakaway_width")
"""Order of the truck tuple: variable and equation scalings (and their outer product),
positions of COORDINATES[:7] in x, q = z[suspended] + κ·curvature_q + offset_q, external
forces on the suspended equations, K (8 × 8), b, d_p, the lateral and longitudinal spring
laws (``solver.curving.suspension.SpringLaw``), k_sψ, T_b and the breakaway rounding."""


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _primary(q, b, dp, lat_rates, lat_bps, lat_w, lon_rates, lon_bps, lon_w, forces, slopes):
    """Generalized forces of the primary springs, two axleboxes per wheelset (H.1.2), and
    their slopes d/dq, over the first 6 coordinates."""
    forces[:] = 0.0
    slopes[:, :] = 0.0
    for w in range(2):
        i, x = 2 * w, b if w == 0 else -b
        deflection = q[i] - (q[4] + x * q[5])
        lateral = 2.0 * spring_force(deflection, lat_rates, lat_bps, lat_w)
        k = 2.0 * spring_slope(deflection, lat_rates, lat_bps, lat_w)
        forces[i] -= lateral
        forces[4] += lateral
        forces[5] += x * lateral
        for row, sign in ((i, -1.0), (4, 1.0), (5, x)):
            slopes[row, i] += sign * k
            slopes[row, 4] -= sign * k
            slopes[row, 5] -= sign * x * k
        stretch = dp * (q[i + 1] - q[5])
        couple = 2.0 * dp * spring_force(stretch, lon_rates, lon_bps, lon_w)
        c = 2.0 * dp * dp * spring_slope(stretch, lon_rates, lon_bps, lon_w)
        forces[i + 1] -= couple
        forces[5] += couple
        for row, sign in ((i + 1, -1.0), (5, 1.0)):
            slopes[row, i + 1] += sign * c
            slopes[row, 5] -= sign * c


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _suspension(truck, z, curvature, residual, suspension, slopes):
    """Adds the suspension's generalized forces and the external forces to the unscaled
    residual; ``suspension`` receives the generalized forces on COORDINATES[:7] and the
    secondary torque, ``slopes`` the primary springs' d/dq. Returns the breakaway's
    argument k_sψ (ψ_T - chord yaw)."""
    (_, _, _, suspended, curvature_q, offset_q, external, stiffness, b, dp, lat_rates,
     lat_bps, lat_w, lon_rates, lon_bps, lon_w, yaw_stiffness, breakaway_torque,
     breakaway_width) = truck
    q = curvature * curvature_q + offset_q
    for i in range(7):
        q[i] += z[suspended[i]]
    forces = np.empty(8)
    _primary(q, b, dp, lat_rates, lat_bps, lat_w, lon_rates, lon_bps, lon_w, forces, slopes)
    v = yaw_stiffness * (q[5] - q[7])
    suspension[7] = -compact_clip(v, -breakaway_torque, breakaway_torque, breakaway_width)
    for i in range(7):
        generalized = forces[i]
        for j in range(8):
            generalized -= stiffness[i, j] * q[j]
        suspension[i] = generalized
        residual[suspended[i]] += generalized + external[i]
    residual[suspended[5]] += suspension[7]
    return v


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def truck_residual(kernel, truck, x, curvature, residual, suspension):
    """Scaled residuals at scaled unknowns x into ``residual``; ``suspension`` receives the
    generalized suspension forces on COORDINATES[:7] and the secondary torque (8,)."""
    scales, row_scales = truck[0], truck[1]
    per = (x.size - 3) // 2
    z = x * scales
    residual[:] = 0.0
    out, patches, axle = np.empty(per), np.empty((2, 2, FIELDS)), np.empty(3)
    for w in range(2):
        start = w * per
        # numba's Dispatcher.__call__ is seen by mypy without its *args
        _outputs(*kernel, z[start], z[start + 1], z[start + 2:start + per].copy(), curvature,  # type: ignore[call-arg]  # numba's Dispatcher is typed without *args
                 out, patches, axle)
        residual[start:start + per] = out
    _suspension(truck, z, curvature, residual, suspension, np.empty((8, 8)))
    residual *= row_scales


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def truck_jacobian(kernel, truck, x, curvature, residual, jac, suspension):
    """:func:`truck_residual` and the exact Jacobian d(residual)/dx into ``jac``."""
    scales, row_scales, jacobian_scales, suspended = truck[0], truck[1], truck[2], truck[3]
    stiffness, yaw_stiffness, breakaway_torque, breakaway_width = (truck[7], truck[16],
                                                                   truck[17], truck[18])
    per = (x.size - 3) // 2
    z = x * scales
    residual[:] = 0.0
    jac[:, :] = 0.0
    out, block = np.empty(per), np.empty((per, per))
    for w in range(2):
        start = w * per
        # numba's Dispatcher.__call__ is seen by mypy without its *args
        _jacobian(*kernel, z[start], z[start + 1], z[start + 2:start + per].copy(),  # type: ignore[call-arg]  # numba's Dispatcher is typed without *args
                  curvature, out, block)
        residual[start:start + per] = out
        jac[start:start + per, start:start + per] = block
    slopes = np.empty((8, 8))
    v = _suspension(truck, z, curvature, residual, suspension, slopes)
    residual *= row_scales
    for i in range(7):
        for j in range(7):
            jac[suspended[i], suspended[j]] += slopes[i, j] - stiffness[i, j]
    jac[suspended[5], suspended[5]] -= yaw_stiffness * compact_clip_slope(
        v, -breakaway_torque, breakaway_torque, breakaway_width)
    jac *= jacobian_scales


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _decreases(residual, norm, fraction):
    """Armijo condition of the line search on the squared residual norm."""
    trial = residual @ residual
    return np.isfinite(trial) and trial < (1.0 - 1e-4 * fraction) * norm


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def newton(kernel, truck, x, curvature, laterals, lateral_step, tolerance, max_iterations):
    """Newton's method from x: each step's lateral displacements capped at
    ``lateral_step`` (scaled), halved until the squared residual decreases (Armijo), given
    up below 1/1000 of a step. Returns the last iterate and its largest |residual|."""
    n = x.size
    x = x.copy()
    residual, jac = np.empty(n), np.empty((n, n))
    trial_residual, trial_jac, suspension = np.empty(n), np.empty((n, n)), np.empty(8)
    truck_jacobian(kernel, truck, x, curvature, residual, jac, suspension)
    norm = residual @ residual
    for _ in range(max_iterations):
        if np.abs(residual).max() < tolerance:
            break
        try:
            step = np.linalg.solve(jac, -residual)
        except Exception:  # singular Jacobian: stop where we are
            break
        lateral = np.abs(step[laterals]).max()
        if lateral > lateral_step:
            step *= lateral_step / lateral
        fraction, with_jacobian = 1.0, True
        truck_jacobian(kernel, truck, x + step, curvature, trial_residual, trial_jac, suspension)
        while not _decreases(trial_residual, norm, fraction):
            fraction /= 2
            if fraction < 1e-3:
                return x, np.abs(residual).max()
            with_jacobian = False
            truck_residual(kernel, truck, x + fraction * step, curvature, trial_residual,
                           suspension)
        x = x + fraction * step
        residual[:] = trial_residual
        if with_jacobian:
            jac[:, :] = trial_jac
        else:
            truck_jacobian(kernel, truck, x, curvature, residual, jac, suspension)
        norm = residual @ residual
    return x, np.abs(residual).max()
