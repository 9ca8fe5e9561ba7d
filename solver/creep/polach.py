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

import numpy as np
from numpy.typing import ArrayLike, NDArray

from solver.creep.fastsim import ASPECT_RANGE
from solver.creep.kalker import kalker_coefficient

Array = NDArray[np.float64]


def falling_friction(static: ArrayLike, slip_velocity: ArrayLike, ratio: float,
                     decay: float) -> Array:
    """μ = μ0 [(1 - A) e^{-B w} + A] (Polach 2005): μ0 = ``static``, w (m/s), A = ``ratio``
    (μ∞/μ0, -), B = ``decay`` (s/m)."""
    w = np.abs(np.asarray(slip_velocity, dtype=float))
    result: Array = np.asarray(static, dtype=float) * ((1.0 - ratio) * np.exp(-decay * w)
                                                      + ratio)
    return result


def polach(xi: ArrayLike, eta: ArrayLike, phi: ArrayLike, normal_force: ArrayLike,
           a: ArrayLike, b: ArrayLike, *, friction: ArrayLike, shear_modulus: float,
           poisson: float, speed: float = 0.0, k_a: float = 1.0, k_s: float = 1.0,
           friction_ratio: float = 1.0, friction_decay: float = 0.0
           ) -> tuple[Array, Array, Array]:
    """Polach's forces (F_x, F_y N, M_z = 0 N·m) on the wheel of each patch (module
    docstring). ``friction`` is μ0; ``speed`` V (m/s) gives the slip velocity V s_C for
    the falling friction (``friction_ratio`` A, ``friction_decay`` B s/m); ``k_a``, ``k_s``
    the reduction factors (0 < k_S ≤ k_A ≤ 1). Arguments broadcast together."""
    if not 0.0 < k_s <= k_a <= 1.0:
        raise ValueError("Polach's reduction factors need 0 < k_s <= k_a <= 1")
    if not 0.0 < friction_ratio <= 1.0 or friction_decay < 0.0:
        raise ValueError("falling friction needs 0 < A <= 1 and B >= 0 (s/m)")
    xi, eta, phi, load, a, b, mu0 = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (
        xi, eta, phi, normal_force, a, b, friction)))
    loaded = load > 0.0
    load = np.where(loaded, load, 1.0)
    a, b = np.where(loaded, a, 1.0), np.where(loaded, b, 1.0)
    ratio = np.clip(a / b, *ASPECT_RANGE)
    c11, c22, c23 = (kalker_coefficient(n, ratio, poisson) for n in ("C11", "C22", "C23"))
    g = shear_modulus
    s = np.hypot(xi, eta)
    eta_spin = eta + phi * a
    eta_c = np.where(np.abs(eta_spin) > np.abs(eta), eta_spin, eta)
    s_c = np.hypot(xi, eta_c)
    sliding = s_c > 0.0
    s_c = np.where(sliding, s_c, 1.0)
    mu = falling_friction(mu0, speed * s_c, friction_ratio, friction_decay)
    safe_s = np.where(s > 0.0, s, 1.0)
    c_jj = np.where(s > 0.0, np.hypot(c11 * xi / safe_s, c22 * eta / safe_s), c22)
    eps = g * np.pi * a * b * c_jj * s_c / (4.0 * load * mu)
    force = 2.0 * load * mu / np.pi * (k_a * eps / (1.0 + (k_a * eps) ** 2)
                                       + np.arctan(k_s * eps))
    k_spin = 1.0 + 6.3 * (1.0 - np.exp(-a / b))
    eps_m = 8.0 / 3.0 * g * b * np.sqrt(a * b) * c23 * s_c / (k_spin * load * mu)
    delta = (eps_m ** 2 - 1.0) / (eps_m ** 2 + 1.0)
    k_m = (np.abs(eps_m) * (delta ** 3 / 3.0 - delta ** 2 / 2.0 + 1.0 / 6.0)
           - np.sqrt((1.0 - delta ** 2) ** 3) / 3.0)
    spin_force = -9.0 / 16.0 * a * load * mu * k_m * k_spin * phi / s_c
    keep = loaded & sliding
    fx = np.where(keep, -force * xi / s_c, 0.0)
    fy = np.where(keep, -force * eta / s_c - spin_force, 0.0)
    return fx, fy, np.zeros_like(fx)
