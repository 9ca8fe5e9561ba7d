"""The Manchester contact benchmark's case A-2.2 set-up (Shackleton & Iwnicki, *Comparison
of wheel-rail contact codes for railway vehicle simulation: an introduction to the
Manchester Contact Benchmark and initial results*, Vehicle System Dynamics 46 (2008)):
S1002 wheels on UIC60 rails inclined 1:40, gauge 1435 mm, the wheelset displaced by
y = 0 … 10 mm in 0.5 mm steps and yawed by 0 … 24 mrad in 1.2 mrad steps, 10 kN vertical
load per wheel, μ = 0.3, G = 82 GPa, ν = 0.28, 2 m/s. The profiles are the benchmark's own
files (``solver.contact.library``).
"""

from __future__ import annotations

import numpy as np

from solver.contact.creep_forces import POISSON, SHEAR_MODULUS, WheelsetForces, creep_forces

PAIR = "s1002/uic60"
LATERAL = tuple(float(v) for v in np.round(np.arange(21) * 0.5e-3, 6))
"""y = 0 … 10 mm in 0.5 mm steps (m)."""
YAW = tuple(float(v) for v in np.round(np.arange(21) * 1.2e-3, 6))
"""ψ = 0 … 24 mrad in 1.2 mrad steps (rad)."""
LOAD = 1.0e4
FRICTION = 0.3
SPEED = 2.0


def case(y: float, yaw: float, creep_law: str = "fastsim") -> WheelsetForces:
    """One A-2.2 case (module docstring)."""
    return creep_forces(PAIR, y=y, yaw=yaw, normal_load=LOAD, speed=SPEED, friction=FRICTION,
                        creep_law=creep_law, shear_modulus=SHEAR_MODULUS, poisson=POISSON)


def cases(creep_law: str = "fastsim") -> list[WheelsetForces]:
    """Every A-2.2 case, y outer, yaw inner (441 positions)."""
    return [case(y, yaw, creep_law) for y in LATERAL for yaw in YAW]
