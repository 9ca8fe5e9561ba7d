"""Creep force laws: Kalker's linear coefficients, their saturation, FASTSIM and Polach.

The creep-law interface every law implements (``solver.creep.laws``), plain and vectorised,
free of spec objects, for the curving model, the nonlinear model and the assembled vehicle
model alike::

    law(ξ, η, φ, N, a, b, *, friction, shear_modulus, poisson, speed) -> (F_x, F_y, M_z)

ξ, η creepages (-), φ spin (1/m), N normal force (N), a, b Hertz semi-axes (rolling,
lateral; m), μ, G (Pa), ν, V (m/s); forces on the wheel in the contact plane (N) and the
moment about the normal (N·m), arrays of the broadcast shape, signs of Kalker's linear theory
(F_x = -G ab C11 ξ). ``creep_law(name, **options)`` returns the law registered as
``kalker-linear``, ``mit-heuristic``, ``fastsim`` or ``polach``.

The curving kernel's own per-patch interface is numba-compiled and takes the coefficients at
the patch load: ``law(ξx, ξy, ξsp, N, f11, f12, f22, f33, μ) -> (F_x, F_y, M_z)``
(:func:`solver.creep.heuristic.creep_forces`, the MIT report's App. G law).
"""

from solver.creep.laws import CREEP_LAW_NAMES, CREEP_LAWS, CreepLaw, CreepLawName, creep_law

__all__ = ["CREEP_LAWS", "CREEP_LAW_NAMES", "CreepLaw", "CreepLawName", "creep_law"]
