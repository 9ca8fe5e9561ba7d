"""Polach's closed-form creep forces, with spin and with the adhesion-limit extension.

O. Polach, *A fast wheel-rail forces calculation computer code*, Vehicle System Dynamics 33
Suppl. (1999) 728-739 (the method and its spin term); O. Polach, *Creep forces in
simulations of traction vehicles running on adhesion limit*, Wear 258 (2005) 992-1000 (the
reduction factors k_A, k_S and the friction falling with slip velocity). Creepages ξ, η (-),
spin φ (1/m), semi-axes a, b (m), normal force N, friction μ:

    η_C = η + φ a if |η + φ a| > |η| else η,   s_C = (ξ² + η_C²)^{1/2}
    ε   = (G π a b c_jj / (4 N μ)) s_C,   c_jj = ((C11 ξ/s)² + (C22 η/s)²)^{1/2}, s = |(ξ, η)|
    F   = (2 N μ / π) [k_A ε / (1 + (k_A ε)²) + arctan(k_S ε)]
    F_x = -F ξ / s_C,   F_y = -F η / s_C - F_yS

(ε is Polach 2005's (2/3) C π a² b s / (N μ) with the contact-stiffness coefficient
C = (3/8)(G/a) c_jj of Kalker's theory), and the lateral force of spin

    K_S  = 1 + 6.3 (1 - e^{-a/b})
    ε_M  = (8/3) G b (ab)^{1/2} C23 s_C / (K_S N μ),   δ = (ε_M² - 1)/(ε_M² + 1)
    K_M  = |ε_M| (δ³/3 - δ²/2 + 1/6) - (1/3)(1 - δ²)^{3/2}
    F_yS = -(9/16) a N μ K_M K_S φ / s_C

which tends to Kalker's G (ab)^{3/2} C23 φ for small creepage. Friction falls with the slip
velocity w = V s_C as μ = μ0 [(1 - A) e^{-B w} + A] (A = μ∞/μ0, B in s/m; Polach 2005);
k_A = k_S = 1 and A = 1 give the 1999 method. Polach's method gives no spin moment: M_z = 0.
Signs as ``solver.creep.kalker`` (forces on the wheel, opposing the creepage).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit
from numpy.typing import ArrayLike, NDArray

from solver.complex_step import real_abs
from solver.creep.fastsim import ASPECT_RANGE
from solver.creep.kalker import coefficient, coefficient_table
from solver.creep.patches import flat_patches

Array = NDArray[np.float64]


def falling_friction(static: ArrayLike, slip_velocity: ArrayLike, ratio: float,
                     decay: float) -> Array:
    """μ = μ0 [(1 - A) e^{-B w} + A] (Polach 2005): μ0 = ``static``, w (m/s), A = ``ratio``
    (μ∞/μ0, -), B = ``decay`` (s/m)."""
    w = np.abs(np.asarray(slip_velocity, dtype=float))
    result: Array = np.asarray(static, dtype=float) * ((1.0 - ratio) * np.exp(-decay * w)
                                                      + ratio)
    return result


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def spin_factor(a, b):  # type: ignore[no-untyped-def]  # numba kernel: numba infers its types at compile time
    """K_S = 1 + 6.3 (1 - e^{-a/b}) of a patch with semi-axes a, b (module docstring): it
    depends on the patch's shape only."""
    return 1.0 + 6.3 * (1.0 - math.exp(-a / b))


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def patch_forces(xi, eta, phi, normal_force, a, b, friction, f11, f12, f33, speed, k_a, k_s,  # type: ignore[no-untyped-def]  # numba kernel: numba infers its types at compile time
                 friction_ratio, friction_decay):
    """(F_x, F_y N) of one patch by Polach (module docstring) from its linear coefficients
    f11 = G ab C22, f12 = G (ab)^{3/2} C23, f33 = G ab C11 (N, N·m, N): G ab c_jj s =
    |(f33 ξ, f11 η)| and G b (ab)^{1/2} C23 = f12/a. ``friction`` μ0, ``speed`` V (m/s)."""
    if normal_force <= 0.0:
        return 0.0, 0.0
    return shaped_patch_forces(xi, eta, phi, normal_force, a, friction, f11, f12, f33, speed,
                               k_a, k_s, friction_ratio, friction_decay, spin_factor(a, b))


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def shaped_patch_forces(xi, eta, phi, normal_force, a, friction, f11, f12, f33, speed, k_a,  # type: ignore[no-untyped-def]  # numba kernel: numba infers its types at compile time
                        k_s, friction_ratio, friction_decay, k_spin):
    """:func:`patch_forces` with the patch's :func:`spin_factor` given (a consumer whose
    patches keep their shape computes it once). Branches on real parts and ``real_abs``
    for |·|, so that the law also evaluates in complex arithmetic (a complex step)."""
    s_c_eta = eta + phi * a
    eta_c = s_c_eta if abs(s_c_eta.real) > abs(eta.real) else eta
    s_c = np.sqrt(xi * xi + eta_c * eta_c)
    if normal_force.real <= 0.0 or s_c.real <= 0.0:
        return 0.0, 0.0
    mu = friction
    if friction_decay > 0.0:  # Polach 2005's falling friction (skipped: e^0 = 1)
        w = real_abs(speed * s_c)
        mu *= (1.0 - friction_ratio) * np.exp(-friction_decay * w) + friction_ratio
    s = np.sqrt(xi * xi + eta * eta)
    stiffness = np.sqrt((f33 * xi) ** 2 + (f11 * eta) ** 2) / s if s.real > 0.0 else f11
    eps = math.pi * stiffness * s_c / (4.0 * normal_force * mu)
    force = 2.0 * normal_force * mu / math.pi * (k_a * eps / (1.0 + (k_a * eps) ** 2)
                                                  + np.arctan(k_s * eps))
    eps_m = 8.0 / 3.0 * (f12 / a) * s_c / (k_spin * normal_force * mu)
    delta = (eps_m ** 2 - 1.0) / (eps_m ** 2 + 1.0)
    # δ³ and (1 - δ²)^{3/2} as products: numba's complex power of a negative base (δ < 0)
    # goes through exp(n log δ), whose imaginary round-off would swamp a complex step
    root = np.sqrt(1.0 - delta ** 2)
    k_m = (real_abs(eps_m) * (delta ** 2 * delta / 3.0 - delta ** 2 / 2.0 + 1.0 / 6.0)
           - root * root * root / 3.0)
    spin_force = -9.0 / 16.0 * a * normal_force * mu * k_m * k_spin * phi / s_c
    return -force * xi / s_c, -force * eta / s_c - spin_force


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def on_ellipse(xi, eta, phi, normal_force, a, b, friction, shear_modulus, table, speed, k_a,  # type: ignore[no-untyped-def]  # numba kernel: numba infers its types at compile time
               k_s, friction_ratio, friction_decay):
    """:func:`patch_forces` of a patch given by its semi-axes a, b (m) and G (Pa): Kalker's
    C11, C22, C23 at a/b clipped to ``ASPECT_RANGE`` (``table``:
    ``solver.creep.kalker.coefficient_table``)."""
    if normal_force <= 0.0:
        return 0.0, 0.0
    ratio = min(max(a / b, ASPECT_RANGE[0]), ASPECT_RANGE[1])
    area = shear_modulus * a * b
    return patch_forces(xi, eta, phi, normal_force, a, b, friction,
                        area * coefficient(table, 1, ratio),
                        area * np.sqrt(a * b) * coefficient(table, 2, ratio),
                        area * coefficient(table, 0, ratio), speed, k_a, k_s, friction_ratio,
                        friction_decay)


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def _each_patch(xi, eta, phi, normal_force, a, b, friction, shear_modulus, table, speed, k_a,  # type: ignore[no-untyped-def]  # numba kernel: numba infers its types at compile time
                k_s, friction_ratio, friction_decay, out):
    for k in range(xi.size):
        out[k, 0], out[k, 1] = on_ellipse(
            xi[k], eta[k], phi[k], normal_force[k], a[k], b[k], friction[k], shear_modulus,
            table, speed, k_a, k_s, friction_ratio, friction_decay)


def check_options(k_a: float, k_s: float, friction_ratio: float, friction_decay: float
                  ) -> None:
    """ValueError unless 0 < k_S ≤ k_A ≤ 1, 0 < A ≤ 1 and B ≥ 0 (module docstring)."""
    if not 0.0 < k_s <= k_a <= 1.0:
        raise ValueError("Polach's reduction factors need 0 < k_s <= k_a <= 1")
    if not 0.0 < friction_ratio <= 1.0 or friction_decay < 0.0:
        raise ValueError("falling friction needs 0 < A <= 1 and B >= 0 (s/m)")


def polach(xi: ArrayLike, eta: ArrayLike, phi: ArrayLike, normal_force: ArrayLike,
           a: ArrayLike, b: ArrayLike, *, friction: ArrayLike, shear_modulus: float,
           poisson: float, speed: float = 0.0, k_a: float = 1.0, k_s: float = 1.0,
           friction_ratio: float = 1.0, friction_decay: float = 0.0
           ) -> tuple[Array, Array, Array]:
    """Polach's forces (F_x, F_y N, M_z = 0 N·m) on the wheel of each patch (module
    docstring). ``friction`` is μ0; ``speed`` V (m/s) gives the slip velocity V s_C for
    the falling friction (``friction_ratio`` A, ``friction_decay`` B s/m); ``k_a``, ``k_s``
    the reduction factors (0 < k_S ≤ k_A ≤ 1). Arguments broadcast together."""
    check_options(k_a, k_s, friction_ratio, friction_decay)
    shape, flat = flat_patches(xi, eta, phi, normal_force, a, b, friction)
    out = np.zeros((flat[0].size, 2))
    _each_patch(*flat, float(shear_modulus), coefficient_table(poisson), float(speed),  # type: ignore[call-arg]  # mypy sees numba's Dispatcher.__call__ without *args
                float(k_a), float(k_s), float(friction_ratio), float(friction_decay), out)
    fx, fy = out[:, 0].reshape(shape), out[:, 1].reshape(shape)
    return fx, fy, np.zeros_like(fx)
