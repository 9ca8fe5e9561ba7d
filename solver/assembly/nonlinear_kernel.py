"""Compiled right-hand side of an assembled vehicle with nonlinear wheel/rail forces (issue 25).

One kernel for every family: the suspension of ``solver.assembly.model.VehicleModel`` enters
as its assembled matrices (K, C_suspension: the linear elements and the linear parts of the
others), its nonlinear elements as rows e over q with a type code, and each wheelset's
wheel/rail forces are nonlinear in its (y, ψ, ẏ, ψ̇):

    q̇ = v,   M v̇ = -K q - C v - Σ_elements e f_e(e·q, e·v)
                      + Σ_wheelsets Pᵀ (F_Y, M_Z)(y, ψ, ẏ, ψ̇; V).

Elements (``solver.assembly.elements``; the type codes of ``solver.assembly.curving_kernel``):
a clearance's stop (CLEARANCE), f = k_s (s - clip(s, -g, g)) at s = e·q, piecewise linear
as the flange spring below; a friction surface (COULOMB), f = F tanh(ṡ/v_ε) at ṡ = e·v,
Coulomb's law regularised over the slip velocity v_ε (its linear models' equivalent
damper c_eq is then not in C). One row per element: (type, k_s or 0, g or F, 0 or v_ε, e);
without rows the kernel is the one without elements, bitwise.

A limited spring (LIMITED_SPRING: a stick stiffness k in series with a slider of limit F, a
Coulomb element whose spring is in K: MIT's secondary yaw breakaway T_b, Garg's warp
breakaway) carries the slider's position z as a state of its own, appended to x = (q, v, z),
row (type, k, F, index of z, e). Its force is k(s - z) along s = e·q, i.e. the K q of its
stuck spring and k z e beyond it, and the slider moves by the smooth elasto-plastic law of
Bouc and Wen with β = γ = 1/2, A = 1 (Y.-K. Wen, "Method for random vibration of hysteretic
systems", J. Eng. Mech. Div. ASCE 102(EM2), 1976, 249-263, eq. 2; with β = γ the
elasto-plastic element of R. Bouc, 1967), written for the slider with ρ = k(s - z)/F:
    ż = ṡ |ρ|^N   while loading (ṡ ρ > 0),   ż = 0 unloading,
so the force k(s - z) obeys ḟ = k ṡ (1 - |ρ|^N) loading and k ṡ unloading: stuck (ż = 0) at
|ρ| ≪ 1, approaching ±F as it slips, never past it (ḟ → 0 as |ρ| → 1), elastic again as
soon as the deflection turns back; N → ∞ is the elastic-perfectly-plastic element
(:data:`SLIDER_EXPONENT`). The slider's power f ż = F |ρ|^(N+1) max(ṡ sign ρ, 0) ≥ 0: it
only dissipates. ż is continuous (Lipschitz) in the state, its ṡ-slope steps at ṡ = 0; no
velocity regularisation enters, so a stuck slider holds a static force without creep.
About centred running (ρ = 0) all of ż's derivatives vanish (N ≥ 2): the linearisation is
the stuck spring's, K alone.

Wheel/rail forces of one wheelset (MIT report App. C.2, C.3 with the geometry from a table
and the creep saturated, App. G). Geometry as functions of y, linearly interpolated on a
uniform grid: rolling-radius difference Δr = r_L - r_R, tread contact angles δ_L, δ_R,
wheelset roll φ and its slope dφ/dy. Creepages of wheel s (+1 left, -1 right) (C-6, C-7):
    ξx = -s(aψ̇/V + Δr/(2 r0)),   ξy = ẏ/V - ψ,   ξsp = ψ̇/V - s(δ_s - δ_s(0))/r0,
forces on the wheel from the creep law (``solver.creep``: Kalker's linear forces at the
static wheel load W/2, saturated; App. G's heuristic by default, or Kalker linear,
FASTSIM or Polach: ``wheel_rail.creep_law``), summed (C-22, C-25):
    F_cr = Σ F_y,s,   T_cr = -a Σ s F_x,s + Σ M_z,s.
The spin creepage is taken from the centred contact angle δ_s(0): that part is equal and
opposite on the two wheels, cancels from App. C's linear sums and would otherwise saturate
the centred creep coefficients (docs/validation.md, "Nonlinear hunting of the assembled
families"). Gravitational force and moment of the normal loads W/2 at small contact angles
(C-23, C-26), gyroscopic coupling of the spinning wheelset (C-24, C-27):
    F_g = -(W/2)(δ_L - δ_R + 2φ),   T_g = (W/2) a ψ (δ_L + δ_R),
    F_j = g I_wy (V/r0) φ'(y) ψ̇,    T_j = -g I_wy (V/r0) φ'(y) ẏ    (g: gyroscopic sign),
and a flange a stiff lateral spring past the flange clearance y_fc:
    F_f = -k_f (y - y_fc) for y > y_fc,   -k_f (y + y_fc) for y < -y_fc.
About centred running these forces linearise to ``solver.stability.wheelrail``'s blocks
exactly (Δr' = 2λ, (δ_L - δ_R)' = 2Δ/a, φ' = σ/a, δ_s(0) = δ0), so the assembled linear
system is this kernel's Jacobian.

Geometry between the grid nodes is the cubic Hermite interpolant of the node values and
their central-difference slopes (C¹, so the integrator's error control sees no kinks at the
nodes; at y = 0 the slopes are ``centre_coefficients``'); beyond the grid each row goes on
along its end tangent.

The creep law is chosen by ``p[CREEP_LAW]``, the index of a law of the ``solver.creep``
interface in :data:`CREEP_LAWS` (:func:`creep`). An index rather than a function argument:
numba types a function argument by its identity, so a kernel taking one would be compiled
afresh in every process instead of loaded from the on-disk cache.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from solver.assembly.curving_kernel import CLEARANCE, COULOMB
from solver.creep.compiled import COMPILED_LAWS, patch_creep

# Entries of the parameter vector ``p``.
(SPEED, HALF_DISTANCE, ROLLING_RADIUS, WHEEL_LOAD, GRAVITY_LOAD, F11, F12, F22, F33,
 FRICTION, GYROSCOPIC, FLANGE_CLEARANCE, FLANGE_STIFFNESS, GRID_START, GRID_STEP,
 ANGLE_LEFT_CENTRE, ANGLE_RIGHT_CENTRE, CREEP_LAW, N_PARAMETERS) = range(19)
"""SPEED V m/s; HALF_DISTANCE a m; ROLLING_RADIUS r0 m; WHEEL_LOAD W/2 of the creep law N;
GRAVITY_LOAD W/2 of F_g, T_g (0 without them) N; F11..F33 Kalker's coefficients (N, N·m,
N·m², N) with the f12 sign applied; FRICTION μ; GYROSCOPIC g·I_wy kg·m²; FLANGE_CLEARANCE
y_fc m; FLANGE_STIFFNESS k_f N/m; GRID_START, GRID_STEP the geometry grid's first node and
spacing, m; ANGLE_*_CENTRE δ_s(0) rad; CREEP_LAW the law's index in CREEP_LAWS."""

LIMITED_SPRING = max(COULOMB, CLEARANCE) + 1
"""Type code of a limited spring's row (module docstring), beside ``curving_kernel``'s."""
SLIDER_EXPONENT = 10.0
"""N of the slider law (module docstring): the slip rate is |ρ|^N of the deflection rate,
1e-3 at half the limit, 0.35 at 0.9 F (Wen 1976 fits n from 1 to ~20; larger N comes
closer to the elastic-perfectly-plastic corner and makes the model stiffer there)."""

CREEP_LAWS = COMPILED_LAWS
"""Names of the creep laws :func:`creep` dispatches to, by index (``solver.creep.compiled``:
index 0 is App. G's heuristic, then Kalker linear, FASTSIM and Polach)."""

# Rows of the geometry array ``g`` (one column per grid node): the values of Δr, δ_L, δ_R,
# φ, then their slopes d/dy in the same order (row + N_FUNCTIONS).
DELTA_R, ANGLE_LEFT, ANGLE_RIGHT, ROLL, N_FUNCTIONS = range(5)
N_GEOMETRY = 2 * N_FUNCTIONS


@njit(cache=True)
def creep(xi_x, xi_y, xi_sp, load, f11, f12, f22, f33, friction, law):
    """(F_x, F_y, M_z) on the wheel of one patch by the law of index ``law`` in
    :data:`CREEP_LAWS` (``solver.creep.compiled.patch_creep``)."""
    return patch_creep(xi_x, xi_y, xi_sp, load, f11, f12, f22, f33, friction, law)


@njit(cache=True)
def _interpolated(g, y, p):
    """The geometry at y (module docstring): (Δr, δ_L, δ_R, φ, dφ/dy)."""
    step = p[GRID_STEP]
    position = (y - p[GRID_START]) / step
    last = g.shape[1] - 1
    out = np.empty(N_FUNCTIONS)
    if position <= 0.0 or position >= last:
        node = 0 if position <= 0.0 else last
        offset = (position - node) * step
        for row in range(N_FUNCTIONS):
            out[row] = g[row, node] + g[N_FUNCTIONS + row, node] * offset
        return (out[DELTA_R], out[ANGLE_LEFT], out[ANGLE_RIGHT], out[ROLL],
                g[N_FUNCTIONS + ROLL, node])
    k = min(int(np.floor(position)), last - 1)
    t = position - k
    t2, t3 = t * t, t * t * t
    h00, h10, h01, h11 = 2 * t3 - 3 * t2 + 1, t3 - 2 * t2 + t, -2 * t3 + 3 * t2, t3 - t2
    for row in range(N_FUNCTIONS):
        out[row] = (h00 * g[row, k] + h10 * step * g[N_FUNCTIONS + row, k]
                    + h01 * g[row, k + 1] + h11 * step * g[N_FUNCTIONS + row, k + 1])
    r, m = ROLL, N_FUNCTIONS + ROLL
    roll_slope = ((6 * t2 - 6 * t) * (g[r, k] - g[r, k + 1]) / step
                  + (3 * t2 - 4 * t + 1) * g[m, k] + (3 * t2 - 2 * t) * g[m, k + 1])
    return out[DELTA_R], out[ANGLE_LEFT], out[ANGLE_RIGHT], out[ROLL], roll_slope


@njit(cache=True)
def wheelset_forces(y, psi, ydot, psidot, g, p):
    """Lateral force F_Y (N) and yaw moment M_Z (N·m) on one wheelset (module docstring)."""
    speed, a, r0 = p[SPEED], p[HALF_DISTANCE], p[ROLLING_RADIUS]
    delta_r, angle_left, angle_right, roll, roll_slope = _interpolated(g, y, p)
    xi_y = ydot / speed - psi
    force, moment = 0.0, 0.0
    for side, angle, centre in ((1.0, angle_left, p[ANGLE_LEFT_CENTRE]),
                                (-1.0, angle_right, p[ANGLE_RIGHT_CENTRE])):
        xi_x = -side * (a * psidot / speed + delta_r / (2.0 * r0))
        xi_sp = psidot / speed - side * (angle - centre) / r0
        fx, fy, mz = creep(xi_x, xi_y, xi_sp, p[WHEEL_LOAD], p[F11], p[F12], p[F22], p[F33],
                           p[FRICTION], int(p[CREEP_LAW]))
        force += fy
        moment += -side * a * fx + mz
    load = p[GRAVITY_LOAD]
    force -= load * (angle_left - angle_right + 2.0 * roll)
    moment += load * a * psi * (angle_left + angle_right)
    spin = p[GYROSCOPIC] * speed / r0 * roll_slope
    force += spin * psidot
    moment -= spin * ydot
    clearance = p[FLANGE_CLEARANCE]
    if y > clearance:
        force -= p[FLANGE_STIFFNESS] * (y - clearance)
    elif y < -clearance:
        force -= p[FLANGE_STIFFNESS] * (y + clearance)
    return force, moment


@njit(cache=True)
def element_force(row, q, v):
    """(f, df/ds, df/dṡ) of the element of ``row`` (module docstring) at q, v."""
    kind, n = int(row[0]), q.size
    if kind == CLEARANCE:
        stretch, gap = 0.0, row[2]
        for i in range(n):
            stretch += row[4 + i] * q[i]
        if stretch > gap:
            return row[1] * (stretch - gap), row[1], 0.0
        if stretch < -gap:
            return row[1] * (stretch + gap), row[1], 0.0
        return 0.0, 0.0, 0.0
    rate = 0.0
    for i in range(n):
        rate += row[4 + i] * v[i]
    t = np.tanh(rate / row[3])
    return row[2] * t, 0.0, row[2] * (1.0 - t * t) / row[3]


@njit(cache=True)
def slider_rate(row, q, v, z):
    """(ż, ∂ż/∂ρ, ∂ż/∂ṡ) of the slider of a limited spring's ``row`` at position z
    (module docstring): ż = ṡ |ρ|^N loading, 0 unloading, ρ = k(e·q - z)/F."""
    stretch, rate = 0.0, 0.0
    for i in range(q.size):
        stretch += row[4 + i] * q[i]
        rate += row[4 + i] * v[i]
    ratio = row[1] * (stretch - z) / row[2]
    if rate * ratio <= 0.0:
        return 0.0, 0.0, 0.0
    power = abs(ratio) ** SLIDER_EXPONENT
    return rate * power, rate * SLIDER_EXPONENT * power / ratio, power


@njit(cache=True)
def derivatives(x, inverse_mass, stiffness, damping, wheelsets, elements, g, p):
    """ẋ = (v, M⁻¹Q, ż) of the state x = (q, v, z); ``wheelsets`` holds each wheelset's
    indices of y and ψ among the n coordinates, ``elements`` the element rows, z the
    sliders of the limited springs (module docstring; none: x = (q, v))."""
    n = stiffness.shape[0]
    q, v = x[:n], x[n:2 * n]
    force = -(stiffness @ q) - damping @ v
    dx = np.empty(x.size)
    for e in range(elements.shape[0]):
        if int(elements[e, 0]) == LIMITED_SPRING:
            slider = 2 * n + int(elements[e, 3])
            f = -elements[e, 1] * x[slider]
            dx[slider] = slider_rate(elements[e], q, v, x[slider])[0]
        else:
            f = element_force(elements[e], q, v)[0]
        for i in range(n):
            force[i] -= elements[e, 4 + i] * f
    for w in range(wheelsets.shape[0]):
        iy, ipsi = wheelsets[w, 0], wheelsets[w, 1]
        fy, mz = wheelset_forces(q[iy], q[ipsi], v[iy], v[ipsi], g, p)
        force[iy] += fy
        force[ipsi] += mz
    dx[:n] = v
    dx[n:2 * n] = inverse_mass @ force
    return dx


@njit(cache=True)
def contact_block(x, n, iy, ipsi, g, p, step):
    """∂(F_Y, M_Z)/∂(y, ψ, ẏ, ψ̇) of one wheelset at x (2 × 4, central differences)."""
    base = np.array([x[iy], x[ipsi], x[n + iy], x[n + ipsi]])
    block = np.empty((2, 4))
    for c in range(4):
        plus, minus = base.copy(), base.copy()
        plus[c] += step
        minus[c] -= step
        f_plus = wheelset_forces(plus[0], plus[1], plus[2], plus[3], g, p)
        f_minus = wheelset_forces(minus[0], minus[1], minus[2], minus[3], g, p)
        block[0, c] = (f_plus[0] - f_minus[0]) / (2.0 * step)
        block[1, c] = (f_plus[1] - f_minus[1]) / (2.0 * step)
    return block


@njit(cache=True)
def _limited_spring_jacobian(jac, x, inverse_mass, row, n):
    """Add a limited spring's terms to ``jacobian``: its force k z e on v̇, its slider's
    ż(ρ, ṡ) with ∂ρ/∂q = k e/F, ∂ρ/∂z = -k/F."""
    slider = 2 * n + int(row[3])
    stiffness, limit = row[1], row[2]
    pulled = inverse_mass @ row[4:]
    for i in range(n):
        jac[n + i, slider] += stiffness * pulled[i]
    _, ratio_slope, rate_slope = slider_rate(row, x[:n], x[n:2 * n], x[slider])
    for j in range(n):
        jac[slider, j] += ratio_slope * stiffness / limit * row[4 + j]
        jac[slider, n + j] += rate_slope * row[4 + j]
    jac[slider, slider] -= ratio_slope * stiffness / limit


@njit(cache=True)
def jacobian(x, inverse_mass, stiffness, damping, wheelsets, elements, g, p, step):
    """∂ẋ/∂x: the suspension and the elements exactly, each wheelset's contact by
    ``contact_block``."""
    n = stiffness.shape[0]
    jac = np.zeros((x.size, x.size))
    for k in range(n):
        jac[k, n + k] = 1.0
    jac[n:2 * n, :n] = -(inverse_mass @ stiffness)
    jac[n:2 * n, n:2 * n] = -(inverse_mass @ damping)
    for e in range(elements.shape[0]):
        if int(elements[e, 0]) == LIMITED_SPRING:
            _limited_spring_jacobian(jac, x, inverse_mass, elements[e], n)
            continue
        _, slope, rate_slope = element_force(elements[e], x[:n], x[n:2 * n])
        if slope == 0.0 and rate_slope == 0.0:
            continue
        row = elements[e, 4:]
        pulled = inverse_mass @ row
        for i in range(n):
            for j in range(n):
                jac[n + i, j] -= slope * pulled[i] * row[j]
                jac[n + i, n + j] -= rate_slope * pulled[i] * row[j]
    for w in range(wheelsets.shape[0]):
        iy, ipsi = wheelsets[w, 0], wheelsets[w, 1]
        block = contact_block(x, n, iy, ipsi, g, p, step)
        columns = (iy, ipsi, n + iy, n + ipsi)
        for c in range(4):
            for row in range(n):
                jac[n + row, columns[c]] += (inverse_mass[row, iy] * block[0, c]
                                             + inverse_mass[row, ipsi] * block[1, c])
    return jac
