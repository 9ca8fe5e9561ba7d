"""Wheel/rail forces on one wheelset: Kanoje et al. (2017) Sections 2, 3.1-3.8 (compiled).

Idealised profile (Section 2): tread of constant conicity λ up to the flange clearance y_FC;
at y_FC a second patch on the flange (contact angle δ_F, radius r_F) joins the tread patch
(two-point contact, Sections 3.4-3.8) while the flanging rail moves with the wheelset.
Per patch: creepages with roll, spin and yaw (3.1/3.5), Kalker forces with load scaling,
heuristic saturation (``solver.creep.heuristic.creep_forces``; or the law
``wheel_rail.creep_law`` names, ``solver.creep.compiled``), resolution to track
axes; normal loads from vertical, roll and (two-point) lateral balance (3.2/3.7). Creep
forces and normal loads depend on each other; they are iterated to a fixed point (1e-6 N), so
that the forces are the same on both sides of a flange release (flange load zero) and smooth
enough in the state for the integrator's finite-difference Jacobian. :func:`tread_jacobian`
is the law's exact Jacobian (implicit function theorem on that fixed point, complex-step
partials; wagon42's linearisation, ``solver.assembly.wagon``).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from solver.complex_step import STEP, positive_part
from solver.creep.compiled import shaped_patch_creep
from solver.nonlinear import dense
from solver.nonlinear import parameters as P

LOAD_TOLERANCE = 1e-6
"""N: the creep forces and the patch normal loads are iterated to this change (fixed point;
each pass contracts the change ≈10×, so 6-10 passes). At 1e-2 N the forces jumped by ~1e-3 N
where the pass count changed, which spoilt the finite-difference Jacobian of the integrator
and cut its steps 5×."""
LOAD_ITERATIONS = 30
"""Upper bound on those iterations."""

# Rows of the per-patch work array of ``wheelset_contact``.
SIDE, RADIUS, COS, SIN, FLANGE, CX, CY, CZ, MY, MZ, NORMAL, RHS = range(12)


@njit(cache=True)
def _patches(y, rail_left, rail_right, flange_left, flange_right, phi, p, like):
    """Work array (12 × patches) with side (+1 left, −1 right), radius, cos and sin of δ ± φ
    and the flange flag of each patch: left tread, [left flange], right tread, [right flange];
    of the type of the number ``like`` (float, or complex for a complex step)."""
    r0, lam = p[P.ROLLING_RADIUS], p[P.CONICITY]
    n = 2 + flange_left + flange_right
    w = np.zeros((12, n), dtype=np.asarray(like).dtype)
    k = 0
    for sign, tread_radius, flanging in ((1.0, r0 + lam * (y - rail_left), flange_left),
                                         (-1.0, r0 + lam * (rail_right - y), flange_right)):
        for patch_is_flange in range(1 + flanging):
            angle = p[P.FLANGE_CONTACT_ANGLE] if patch_is_flange else p[P.TREAD_CONTACT_ANGLE]
            w[SIDE, k] = sign
            w[RADIUS, k] = p[P.FLANGE_RADIUS] if patch_is_flange else tread_radius
            w[COS, k] = np.cos(angle + sign * phi)
            w[SIN, k] = np.sin(angle + sign * phi)
            w[FLANGE, k] = patch_is_flange
            k += 1
    return w


@njit(cache=True)
def _balance_matrix(w, flange_left, flange_right, p):
    """Coefficients of the patch normal loads in the balance equations (Sections 3.2, 3.7).

    Rows: vertical Σ F_N cos(δ ± φ); roll about the wheelset centre Σ ±F_N [a cos(δ ± φ) −
    R sin(δ ± φ)]; for each flanging side its lateral balance −Σ ±F_N sin(δ ± φ). Square: one
    row per patch.
    """
    a = p[P.CONTACT_HALF_DISTANCE]
    n = w.shape[1]
    matrix = np.zeros((n, n), dtype=w.dtype)
    for k in range(n):
        matrix[0, k] = w[COS, k]
        matrix[1, k] = w[SIDE, k] * (a * w[COS, k] - w[RADIUS, k] * w[SIN, k])
    row = 2
    for flanging, sign in ((flange_left, 1.0), (flange_right, -1.0)):
        if flanging:
            for k in range(n):
                if w[SIDE, k] == sign:
                    matrix[row, k] = -w[SIDE, k] * w[SIN, k]
            row += 1
    return matrix


@njit(cache=True)
def _balance_rhs(w, psi, psidot, flange_left, flange_right, reaction_left, reaction_right, p):
    """Right-hand sides of the balance equations of ``_balance_matrix``, into ``w[RHS]``.

    Vertical F_Z* = N − Σ F_CZ; roll M_φ* = −Σ[±a F_CZ + R(F_CY − ψ F_CX) + ψ M_CY] − I_WY θ̇ ψ̇;
    flanging side −(C_R ẏ_W + K_R y_R) − Σ F_CY (the rail moves with the wheel, Section 3.4).
    The printed closed forms V_L/Δ, V_LT/Δ2 ... are these equations solved by Cramer's rule.
    """
    a = p[P.CONTACT_HALF_DISTANCE]
    n = w.shape[1]
    rhs = w[RHS]
    rhs[:] = 0.0
    rhs[0] = p[P.AXLE_LOAD]
    rhs[1] = -p[P.SPIN_INERTIA] * p[P.SPEED] / p[P.ROLLING_RADIUS] * psidot
    for k in range(n):
        rhs[0] -= w[CZ, k]
        rhs[1] -= (w[SIDE, k] * a * w[CZ, k] + w[RADIUS, k] * (w[CY, k] - psi * w[CX, k])
                   + psi * w[MY, k])
    row = 2
    for flanging, sign, reaction in ((flange_left, 1.0, reaction_left),
                                     (flange_right, -1.0, reaction_right)):
        if flanging:
            rhs[row] = reaction
            for k in range(n):
                if w[SIDE, k] == sign:
                    rhs[row] -= w[CY, k]
            row += 1


@njit(cache=True)
def load_scaled_coefficients(load, p):
    """Kalker's coefficients at patch load ``load`` (N ≥ 0) from those at the nominal load
    F_N* (Section 3.1; docs/validation.md, wagon item 6): (f11, f12, f22, f33) with
    f11, f33 ∝ (F_N/F_N*)^(2/3), f12 ∝ F_N/F_N*, f22 ∝ (F_N/F_N*)^(4/3)."""
    scale = load / p[P.NOMINAL_LOAD]
    two_thirds = scale ** (2.0 / 3.0)
    return (p[P.F11] * two_thirds, p[P.F12] * scale, p[P.F22] * two_thirds * two_thirds,
            p[P.F33] * two_thirds)


@njit(cache=True)
def _creep(w, slip, phi, phidot, psi, psidot, p):
    """Saturated creep forces of each patch in track axes (Sections 3.1, 3.5, 3.6), written
    into rows CX, CY, CZ, MY, MZ of ``w`` (F_CX, F_CY, F_CZ, M_CY, M_CZ per patch).

    ξx = (V − R θ̇ ∓ a ψ̇)/V, ξy = [ẏ_W + R(φ̇ − θ̇ ψ)]/[V cos(δ ± φ)],
    ξsp = [∓θ̇ sin(δ ± φ) + (ψ̇ + φ θ̇) cos(δ ± φ)]/V (upper sign left), θ̇ = V/r_0;
    F'x = −f33 ξx, F'y = −f11 ξy − f12 ξsp, M'z = f12 ξy − f22 ξsp with the coefficients of
    ``load_scaled_coefficients``; saturated by the law ``wheel_rail.creep_law``
    (``solver.creep.compiled.shaped_patch_creep`` with the shape packed once,
    ``parameters.ELLIPSE_SHAPE``: by default the heuristic ε(β),
    β = √(F'x² + F'y²)/(μ F_N)).
    """
    speed = p[P.SPEED]
    a = p[P.CONTACT_HALF_DISTANCE]
    omega = speed / p[P.ROLLING_RADIUS]
    for k in range(w.shape[1]):
        side, radius, c, s = w[SIDE, k], w[RADIUS, k], w[COS, k], w[SIN, k]
        load = positive_part(w[NORMAL, k])
        f11, f12, f22, f33 = load_scaled_coefficients(load, p)
        xi_x = (speed - radius * omega - side * a * psidot) / speed
        xi_y = (slip + radius * (phidot - omega * psi)) / (speed * c)
        xi_sp = (-side * omega * s + (psidot + phi * omega) * c) / speed
        fx, fy, mz = shaped_patch_creep(xi_x, xi_y, xi_sp, load, f11, f12, f22, f33,
                                        p[P.FRICTION], int(p[P.CREEP_LAW]),
                                        p[P.ELLIPSE_SHAPE:P.ELLIPSE_SHAPE + 3])
        w[CX, k] = fx
        w[CY, k] = fy * c
        w[CZ, k] = side * fy * s
        w[MY, k] = -side * mz * s
        w[MZ, k] = mz * c


@njit(cache=True)
def _solve_loads(w, inverse):
    """w[NORMAL] = inverse @ w[RHS] (the balance solved for the patch normal loads); returns
    the largest change of a load, N."""
    n = w.shape[1]
    change = 0.0
    for row in range(n):
        load = 0.0
        for k in range(n):
            load += inverse[row, k] * w[RHS, k]
        change = max(change, abs(load - w[NORMAL, row]))
        w[NORMAL, row] = load
    return change


@njit(cache=True)
def wheelset_contact(y, psi, ydot, psidot, rail_left, rail_right, flange_left, flange_right, p,
                     load_tolerance=LOAD_TOLERANCE):
    """Wheel/rail forces on one wheelset (Sections 3.1-3.8).

    Arguments: wheelset lateral y (m), yaw ψ (rad), their rates, the lateral displacements of
    the left and right rail (m), the contact mode of each wheel (0 tread, 1 tread + flange).
    Returns (F_Y on the wheelset, N; M_Z on the wheelset, N·m; lateral force on the left rail,
    on the right rail, N; flange normal load left, right, N; tread normal load left, right, N).
    Wheelset roll φ = (R_L − R_R)/2a with R = r_0 + λ·(net excursion) and φ̇ = λ ẏ_W/a
    (Section 2). The creepages are taken relative to the undeflected rail (ẏ_R left out), in
    both contact modes, so that the forces are continuous when a flange unloads; a flanging
    rail moves with the wheelset and reacts −(C_R ẏ_W + K_R y_R). The loads are iterated
    until no load changes by more than ``load_tolerance`` (N; at most
    :data:`LOAD_ITERATIONS` passes); with 0 until a pass leaves every load exactly as it was:
    the fixed point to round-off.

    Complex arguments are accepted (every branch looks at real parts, ``max(F_N, 0)`` is
    ``solver.complex_step.positive_part``): the complex step of :func:`tread_jacobian`.
    """
    w, inverse, kinematics = _setup(y, psi, ydot, psidot, rail_left, rail_right, flange_left,
                                    flange_right, p)
    phi, phidot, reaction_left, reaction_right = kinematics
    _iterate_loads(w, inverse, psi, ydot, psidot, flange_left, flange_right, phi, phidot,
                   reaction_left, reaction_right, p, load_tolerance)
    return _outputs(w, psi, kinematics, p)


@njit(cache=True, inline="always")
def _setup(y, psi, ydot, psidot, rail_left, rail_right, flange_left, flange_right, p):
    """The work array of the patches, the inverse of the balance matrix and (φ, φ̇, the
    flanging rails' reactions −(C_R ẏ_W + K_R y_R) left and right) of
    :func:`wheelset_contact`'s state, in the arithmetic of its arguments."""
    a = p[P.CONTACT_HALF_DISTANCE]
    lam = p[P.CONICITY]
    phi = lam * (2.0 * y - rail_left - rail_right) / (2.0 * a)
    phidot = lam * ydot / a
    w = _patches(y, rail_left, rail_right, flange_left, flange_right, phi, p,
                 y + psi + ydot + psidot + rail_left + rail_right)
    reaction_left = -(p[P.RAIL_DAMPING] * ydot + p[P.RAIL_STIFFNESS] * rail_left)
    reaction_right = -(p[P.RAIL_DAMPING] * ydot + p[P.RAIL_STIFFNESS] * rail_right)
    inverse = dense.inverse(_balance_matrix(w, flange_left, flange_right, p))
    return w, inverse, (phi, phidot, reaction_left, reaction_right)


@njit(cache=True, inline="always")
def _iterate_loads(w, inverse, psi, ydot, psidot, flange_left, flange_right, phi, phidot,
                   reaction_left, reaction_right, p, tolerance):
    """The patch loads w[NORMAL] without creep, then passes of the creep forces at the loads
    and the balance solved for new ones until no load changes by more than ``tolerance``
    (N; at most :data:`LOAD_ITERATIONS` passes)."""
    _balance_rhs(w, psi, psidot, flange_left, flange_right, reaction_left, reaction_right, p)
    _solve_loads(w, inverse)
    for _ in range(LOAD_ITERATIONS):
        _creep(w, ydot, phi, phidot, psi, psidot, p)
        _balance_rhs(w, psi, psidot, flange_left, flange_right, reaction_left, reaction_right,
                     p)
        if _solve_loads(w, inverse) <= tolerance:
            break


@njit(cache=True, inline="always")
def _outputs(w, psi, kinematics, p):
    """:func:`wheelset_contact`'s outputs from the creep forces and loads in ``w``."""
    a = p[P.CONTACT_HALF_DISTANCE]
    phi, phidot = kinematics[0], kinematics[1]
    force, moment = 0.0, -p[P.SPIN_INERTIA] * p[P.SPEED] / p[P.ROLLING_RADIUS] * phidot
    rail_force = np.zeros(2, dtype=w.dtype)
    flange_load = np.zeros(2, dtype=w.dtype)
    tread_load = np.zeros(2, dtype=w.dtype)
    for k in range(w.shape[1]):
        side, radius, c, s = w[SIDE, k], w[RADIUS, k], w[COS, k], w[SIN, k]
        lateral = w[CY, k] - side * w[NORMAL, k] * s
        force += lateral
        moment += (-side * a * w[CX, k] - psi * side * (a - radius * s / c) * lateral
                   + w[MZ, k] - phi * w[MY, k])
        wheel = 0 if side.real > 0.0 else 1
        rail_force[wheel] -= lateral
        if w[FLANGE, k].real:
            flange_load[wheel] += w[NORMAL, k]
        else:
            tread_load[wheel] += w[NORMAL, k]
    return (force, moment, rail_force[0], rail_force[1], flange_load[0], flange_load[1],
            tread_load[0], tread_load[1])


@njit(cache=True)
def _stepped(state, loads, column, flange_left, flange_right, p):
    """Complex step of one pass at the converged ``loads``: in state ``column`` (0-5), or in
    load ``column - 6``. Returns Im/h of (the pass's new loads, the outputs F_Y, M_Z, F_RL,
    F_RR with the creep forces and loads at ``loads``): ∂T/∂(x, N) and ∂G/∂(x, N)."""
    z = state.astype(np.complex128)
    if column < 6:
        z[column] += 1j * STEP
    w, inverse, kinematics = _setup(z[0], z[1], z[2], z[3], z[4], z[5], flange_left,
                                    flange_right, p)
    n = loads.size
    w[NORMAL] = loads
    if column >= 6:
        w[NORMAL, column - 6] += 1j * STEP
    phi, phidot, reaction_left, reaction_right = kinematics
    _creep(w, z[2], phi, phidot, z[1], z[3], p)
    out = _outputs(w, z[1], kinematics, p)
    _balance_rhs(w, z[1], z[3], flange_left, flange_right, reaction_left, reaction_right, p)
    _solve_loads(w, inverse)
    pass_slopes = np.empty(n)
    for k in range(n):
        pass_slopes[k] = w[NORMAL, k].imag / STEP
    output_slopes = np.empty(4)
    for row in range(4):
        output_slopes[row] = out[row].imag / STEP
    return pass_slopes, output_slopes


@njit(cache=True)
def tread_jacobian(state, flange_left, flange_right, p):
    """∂(F_Y, M_Z, F_RL, F_RR)/∂(y_W, ψ_W, ẏ_W, ψ̇_W, y_RL, y_RR) of :func:`wheelset_contact`
    at ``state`` (those six, SI) in the given contact modes, 4 × 6: the derivative of the
    converged law, creepages, creep law, geometry and load balance together, exact to
    round-off. The loads N are the fixed point of one pass N = T(x, N) (creep forces at N,
    the balance solved; Sections 3.2, 3.7) and the outputs are G(x, N), so by the implicit
    function theorem

        dF/dx = ∂G/∂x + ∂G/∂N (I − ∂T/∂N)⁻¹ ∂T/∂x

    with every partial derivative a complex step of one pass at the converged real loads
    (``solver.complex_step``): 6 + (number of patches) passes instead of iterating the
    step through the fixed point. In the creep law's linear range the derivatives of the
    patch forces in the creepages are Kalker's coefficients at the patch load (MIT report
    C-8..C-10, G-10)."""
    w, inverse, kinematics = _setup(state[0], state[1], state[2], state[3], state[4],
                                    state[5], flange_left, flange_right, p)
    phi, phidot, reaction_left, reaction_right = kinematics
    _iterate_loads(w, inverse, state[1], state[2], state[3], flange_left, flange_right, phi,
                   phidot, reaction_left, reaction_right, p, 0.0)
    loads = w[NORMAL].copy()
    n = loads.size
    pass_state, output_state = np.empty((n, 6)), np.empty((4, 6))
    pass_loads, output_loads = np.empty((n, n)), np.empty((4, n))
    for column in range(6 + n):
        pass_slopes, output_slopes = _stepped(state, loads, column, flange_left,
                                              flange_right, p)
        if column < 6:
            pass_state[:, column], output_state[:, column] = pass_slopes, output_slopes
        else:
            pass_loads[:, column - 6] = pass_slopes
            output_loads[:, column - 6] = output_slopes
    return output_state + output_loads @ np.linalg.solve(np.eye(n) - pass_loads, pass_state)
