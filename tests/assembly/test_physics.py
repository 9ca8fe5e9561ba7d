"""Physics of the assembled model that must hold whatever the parameters: the linear
matrices are the exact Jacobian of the force function (central differences, 1e-8), M and
the suspension stiffness and damping are symmetric, the suspension does not resist a rigid
motion of the whole vehicle, and the zero-speed and zero-creep limits."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from solver import presets
from solver.assembly import VehicleModel
from solver.mechanics.assembly import WheelsetForceBlocks
from solver.stability.wheelrail import Assumptions, wheelset_force_blocks
from tests.assembly.configurations import BY_NAME, CONFIGURATIONS, MIT

MIT_CASES = ("mit-fsr1-new", "mit-ssr-heumann")
CASES = [(c, preset) for c in CONFIGURATIONS
         for preset in (MIT_CASES if c.presets == MIT else c.presets)]
"""Each configuration on presets with every element active (FSR: steering offsets; SSR:
interaxle linkages)."""
IDS = [f"{c.name}-{p}" for c, p in CASES]
JACOBIAN_TOLERANCE = 1e-8
SPEED = 40.0


@pytest.fixture(params=CASES, ids=IDS)
def case(request):
    configuration, preset = request.param
    return configuration, presets.load(preset)


@pytest.fixture
def model(case) -> VehicleModel:
    configuration, spec = case
    return configuration.assembled(spec)


def _central_differences(func, x: np.ndarray, step: float = 1e-6) -> np.ndarray:
    columns = []
    for i in range(len(x)):
        dx = np.zeros_like(x)
        dx[i] = step
        columns.append((func(x + dx) - func(x - dx)) / (2 * step))
    return np.column_stack(columns)


def test_linear_matrices_are_the_jacobian_of_the_forces(model):
    n = len(model.dofs)
    rng = np.random.default_rng(1)
    q, rates = rng.normal(scale=1e-3, size=n), rng.normal(scale=1e-2, size=n)
    _, damping, stiffness = model.linear_system().matrices(SPEED)
    dq = _central_differences(lambda x: model.forces(x, rates, SPEED), q)
    drate = _central_differences(lambda x: model.forces(q, x, SPEED), rates)
    assert np.abs(-dq - stiffness).max() <= JACOBIAN_TOLERANCE * np.abs(stiffness).max()
    assert np.abs(-drate - damping).max() <= JACOBIAN_TOLERANCE * np.abs(damping).max()


def test_mass_symmetric_positive_definite_and_suspension_symmetric(model):
    suspension = replace(model, contacts=()).linear_system()
    assert np.array_equal(suspension.mass, suspension.mass.T)
    assert np.all(np.linalg.eigvalsh(suspension.mass) > 0)
    for matrix in (suspension.stiffness, suspension.damping_suspension):
        assert np.allclose(matrix, matrix.T, rtol=0, atol=1e-12 * np.abs(matrix).max())


@pytest.mark.parametrize(("configuration", "preset"), [
    ("vehicle15", "mit-fsr1-new"), ("vehicle15", "mit-ssr-heumann"),
    ("loco17", "locomotive-4axle"), ("loco21", "locomotive-6axle"),
    ("freight25", "freight-three-piece")])
def test_suspension_does_not_resist_a_rigid_motion_of_the_vehicle(configuration, preset):
    """Lateral translation and yaw of the whole vehicle deflect no element (the MIT
    vehicle with σ = 0, so that its trucks' roll constraint stays at rest)."""
    spec = presets.load(preset)
    if configuration == "vehicle15":
        spec = spec.with_overrides({"wheel_rail.roll_coefficient": 0.0})
    model = BY_NAME[configuration].assembled(spec)
    suspension = replace(model, contacts=()).linear_system()
    for lateral, yaw in ((1e-3, 0.0), (0.0, 1e-3)):
        q = model.rigid_motion(lateral, yaw)
        scale = np.abs(suspension.stiffness).max() * np.abs(q).max()
        assert np.abs(suspension.stiffness @ q).max() <= 1e-12 * scale


def test_zero_speed_limit(model):
    """Stiffness forces do not depend on V; as V → 0 the creep forces V·Q → -C_creep q'
    dominate and dissipate (the symmetric part of C_creep is positive semidefinite)."""
    n = len(model.dofs)
    rng = np.random.default_rng(2)
    q, rates, zero = rng.normal(size=n), rng.normal(size=n), np.zeros(n)
    np.testing.assert_allclose(model.forces(q, zero, 1e-6), model.forces(q, zero, 100.0),
                               rtol=1e-12, atol=0)
    creep = model.linear_system().damping_creep
    slow = 1e-9
    np.testing.assert_allclose(slow * model.forces(zero, rates, slow), -creep @ rates,
                               rtol=1e-6, atol=1e-6 * np.abs(creep @ rates).max())
    assert np.linalg.eigvalsh((creep + creep.T) / 2).min() >= -1e-9 * np.abs(creep).max()


def test_zero_creep_limit(case):
    """Without creep (only the gravitational stiffness at the contacts), without gyroscopic
    coupling and without dampers the system is conservative and speed independent: every
    eigenvalue is purely imaginary or purely real (λ² real, K symmetric)."""
    configuration, spec = case
    model = configuration.assembled(spec)
    full = wheelset_force_blocks(spec, Assumptions())
    no_gravity = wheelset_force_blocks(spec, Assumptions(gravitational=False))
    n = 2
    gravity_only = WheelsetForceBlocks(np.zeros((n, n)), np.zeros((n, n)),
                                       full.stiffness - no_gravity.stiffness)
    conservative = replace(
        model, contacts=tuple(replace(c, blocks=gravity_only) for c in model.contacts),
        elements=tuple(replace(e, damping=0.0) for e in model.elements))
    system = conservative.linear_system()
    assert not system.damping_creep.any() and not system.damping_gyro.any()
    assert not system.damping_suspension.any()
    stiffness = system.stiffness
    assert np.allclose(stiffness, stiffness.T, rtol=0, atol=1e-12 * np.abs(stiffness).max())
    squared = np.linalg.eigvals(np.linalg.solve(system.mass, stiffness))
    assert np.abs(squared.imag).max() <= 1e-9 * np.abs(squared).max()
