"""The exact wheel/rail Jacobian of the assembled kernel
(``solver.assembly.wheelset_jacobian.wheelset_block``; issue 25): against
Richardson-extrapolated central differences of ``nonlinear_kernel.wheelset_forces`` for
every creep law, on the linear geometry and on profile tables, in tread and flange contact;
and at centred running, where it makes the kernel's Jacobian the assembled linear system to
round-off (test_nonlinear.py can show that only to its differences' 1e-6)."""

from __future__ import annotations

import numpy as np
import pytest

from solver import presets
from solver.assembly import nonlinear_kernel as kernel
from solver.assembly.nonlinear import NonlinearContact, NonlinearVehicle
from solver.assembly.wheelset_jacobian import wheelset_block
from solver.contact.tables import pair_constraints
from solver.creep.compiled import COMPILED_LAWS
from solver.stability.critical_speed import SpeedGrid, scan

S1002_UIC60 = pair_constraints("s1002", "uic60")
VEHICLES = [
    pytest.param(("locomotive-6axle", "linear"), id="loco21-linear"),
    pytest.param(("locomotive-6axle", S1002_UIC60), id="loco21-s1002"),
    pytest.param(("mit-conventional-heumann", "table"), id="vehicle15-heumann-table"),
]
STEP = 1e-7
"""Central-difference step in y, ψ, ẏ, ψ̇ (SI), extrapolated (4 D(h/2) − D(h))/3. The
states below lie off the geometry grid's nodes (0.1 mm), where the Hermite interpolant's
second derivative (the gyroscopic term's φ'') jumps and a difference across a node is a
secant."""
AGREEMENT = 1e-8
"""Over each row's largest entry (measured ≤ 1.1e-9)."""
STATES = [np.array([3.137e-3, 2e-3, 0.02, 0.01]), np.array([-1.733e-3, -1e-3, -0.01, 0.03])]
"""(y, ψ, ẏ, ψ̇) in tread contact; a third state 1.347 mm past the flange clearance."""


def _differences(state: np.ndarray, g: np.ndarray, p: np.ndarray, step: float) -> np.ndarray:
    columns = [(np.array(kernel.wheelset_forces(*(state + e), g, p))
                - np.array(kernel.wheelset_forces(*(state - e), g, p))) / (2.0 * step)
               for e in np.eye(4) * step]
    return np.array(columns).T


@pytest.mark.parametrize("law", COMPILED_LAWS)
@pytest.mark.parametrize("case", VEHICLES)
def test_block_is_the_extrapolated_differences(case, law):
    preset, geometry = case
    vehicle = NonlinearVehicle.of(presets.load(preset),
                                  NonlinearContact(geometry=geometry, creep_law=law))
    g, p = vehicle.geometry.kernel_array(), vehicle.kernel_parameters(30.0)
    flange = np.array([p[kernel.FLANGE_CLEARANCE] + 1.347e-3, 1e-3, 0.01, 0.005])
    for state in (*STATES, flange):
        exact = wheelset_block(*state, g, p)
        coarse = _differences(state, g, p, STEP)
        extrapolated = (4.0 * _differences(state, g, p, STEP / 2) - coarse) / 3.0
        error = np.abs(exact - extrapolated) / np.abs(exact).max(axis=1, keepdims=True)
        assert error.max() < AGREEMENT, (state, error.max())


def _kernel_jacobian(vehicle: NonlinearVehicle, speed: float) -> np.ndarray:
    """∂ẋ/∂x of ``nonlinear_kernel.derivatives`` at centred running: the suspension's
    matrices and M⁻¹Pᵀ times each wheelset's exact block."""
    n = len(vehicle.model.dofs)
    m_inv = vehicle.inverse_mass
    a = np.zeros((2 * n, 2 * n))
    a[:n, n:] = np.eye(n)
    a[n:, :n], a[n:, n:] = -m_inv @ vehicle.stiffness, -m_inv @ vehicle.damping
    g, p = vehicle.geometry.kernel_array(), vehicle.kernel_parameters(speed)
    for iy, ipsi in vehicle.wheelsets:
        block = wheelset_block(0.0, 0.0, 0.0, 0.0, g, p)
        a[n:, [iy, ipsi, n + iy, n + ipsi]] += m_inv[:, [iy, ipsi]] @ block
    return a


@pytest.mark.parametrize("preset", ["mit-conventional-new", "locomotive-6axle",
                                    "freight-three-piece"])
def test_kernel_jacobian_at_centred_running_is_the_linear_system(preset):
    """The kernel's forces linearise to ``solver.stability.wheelrail``'s blocks exactly
    (nonlinear_kernel's docstring): with the exact block the Jacobian is the assembled linear
    system to round-off (App. G's heuristic at zero creepage has Kalker's slopes)."""
    vehicle = NonlinearVehicle.of(presets.load(preset))
    critical = scan(vehicle.linear_system(), SpeedGrid(1.0, 150.0, 61)).critical_speed
    assert critical is not None
    for speed in (0.8 * critical, 1.2 * critical):
        linear = vehicle.linear_system().state_matrices(np.array([speed]))[0]
        error = np.abs(_kernel_jacobian(vehicle, speed) - linear).max()
        assert error <= 1e-14 * np.abs(linear).max()  # 5e-17 measured
