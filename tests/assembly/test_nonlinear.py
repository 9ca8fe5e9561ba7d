"""Physics of the nonlinear hunting model of the assembled families (issue 25): its Jacobian
about centred running is the assembled linear system; a small-amplitude run decays or grows
at the least-damped eigenvalue's rate (below and above the linear critical speed); the
mirrored start gives the mirrored history."""

from __future__ import annotations

import numpy as np
import pytest

from solver import presets
from solver.assembly.nonlinear import NonlinearContact, NonlinearVehicle, simulate
from solver.assembly.nonlinear_critical_speed import ramp_critical_speed
from solver.contact.tables import pair_constraints
from solver.nonlinear.simulation import SimulationResult
from solver.stability.critical_speed import SpeedGrid, scan

S1002_UIC60 = pair_constraints("s1002", "uic60")
"""S1002 wheel on UIC60 rail, 1:40, 1435 mm (the library's default layout)."""
FAMILIES = [
    pytest.param(("mit-conventional-new", "vehicle", "linear"), id="vehicle15"),
    pytest.param(("mit-fsr1-new", "truck6", "linear"), id="truck6-fsr1"),
    pytest.param(("locomotive-4axle", "vehicle", "linear"), id="loco17"),
    pytest.param(("locomotive-6axle", "vehicle", "linear"), id="loco21"),
    pytest.param(("freight-three-piece", "vehicle", "linear"), id="freight25"),
    pytest.param(("mit-conventional-heumann", "vehicle", "table"), id="vehicle15-heumann-table"),
    pytest.param(("locomotive-6axle", "vehicle", S1002_UIC60), id="loco21-s1002"),
    pytest.param(("freight-three-piece", "vehicle", S1002_UIC60), id="freight25-s1002"),
]
JACOBIAN_STEP = 1e-9
"""m, rad, m/s, rad/s: the saturation's quadratic term makes the central-difference error
∝ step (≈1e-7 relative at 1e-9)."""
JACOBIAN_TOLERANCE = 1e-6
RATE_TOLERANCE = 0.01
MIRROR_TOLERANCE = 1e-5
"""Relative: the two runs take their own steps (rtol 1e-7), so they agree to the
integration error, not to the last bit."""
AMPLITUDE = 1e-5
"""m: largest wheelset excursion of the small-amplitude runs (saturation ≈1e-4 there)."""


@pytest.fixture(params=FAMILIES, scope="module")
def vehicle(request) -> NonlinearVehicle:
    preset, configuration, geometry = request.param
    return NonlinearVehicle.of(presets.load(preset), NonlinearContact(geometry=geometry),
                               configuration=configuration)


@pytest.fixture(scope="module")
def critical_speed(vehicle) -> float:
    speed = scan(vehicle.linear_system(), SpeedGrid(1.0, 150.0, 61)).critical_speed
    assert speed is not None and speed > 1.0
    return speed


def test_jacobian_at_centred_running_is_the_assembled_linear_system(vehicle, critical_speed):
    n = 2 * len(vehicle.model.dofs)
    centred = np.zeros(n)
    for speed in (0.8 * critical_speed, 1.2 * critical_speed):
        columns = [(vehicle.derivatives(centred + JACOBIAN_STEP * e, speed)
                    - vehicle.derivatives(centred - JACOBIAN_STEP * e, speed))
                   / (2 * JACOBIAN_STEP) for e in np.eye(n)]
        linear = vehicle.linear_system().state_matrices(np.array([speed]))[0]
        error = np.abs(np.column_stack(columns) - linear).max()
        assert error <= JACOBIAN_TOLERANCE * np.abs(linear).max()


@pytest.mark.parametrize("ratio", [0.8, 1.2], ids=["below", "above"])
def test_small_amplitude_rate_is_the_least_damped_eigenvalue(vehicle, critical_speed, ratio):
    """Started on the real part of the least-damped eigenvector v (eigenvalue λ), the linear
    motion is Re(v e^{λt}); its projection z = wᴴx on the left eigenvector is ½ wᴴv e^{λt},
    so log|z| rises at Re λ."""
    speed = ratio * critical_speed
    rate, fitted = small_amplitude_rates(vehicle, speed)
    assert (rate > 0) == (ratio > 1)
    assert fitted == pytest.approx(rate, rel=RATE_TOLERANCE)


def small_amplitude_rates(vehicle: NonlinearVehicle, speed: float) -> tuple[float, float]:
    """(Re s of the least-damped oscillatory eigenvalue of the linear system at ``speed``,
    the growth rate fitted to a run started on that mode at ``AMPLITUDE`` of the wheelsets'
    lateral: the projection of the history on the mode, log-linear over ≥ 3 periods or one
    time constant, at most 8 s; a vehicle's sliders, if any, are left out of the
    projection)."""
    linear = vehicle.linear_system().state_matrices(np.array([speed]))[0]
    eigenvalues, vectors = np.linalg.eig(linear)
    k = max((i for i in range(eigenvalues.size) if eigenvalues[i].imag > 0),
            key=lambda i: eigenvalues[i].real)
    rate = float(eigenvalues[k].real)
    mode = vectors[:, k] * AMPLITUDE / np.abs(vectors[vehicle.wheelsets[:, 0], k]).max()
    duration = min(max(3 * 2 * np.pi / eigenvalues[k].imag, 1 / abs(rate)), 8.0)
    run = simulate(vehicle, speed, duration, initial_state=mode.real, rtol=1e-8, atol=1e-14,
                   max_step=2e-3, sample_rate=400.0)
    history = np.array([run.states[label]
                        for label in vehicle.state_labels()[:vectors.shape[0]]])
    projection = np.linalg.inv(vectors)[k] @ history
    return rate, float(np.polyfit(run.t, np.log(np.abs(projection)), 1)[0])


def test_mirrored_start_gives_the_mirrored_history(vehicle, critical_speed):
    """y → -y (every lateral, yaw and roll coordinate negated) of a start that reaches the
    flange and saturates the creep forces."""
    speed = 1.2 * critical_speed
    start = vehicle.centred_displacement(0.6 * vehicle.geometry.flange_clearance)
    runs = [simulate(vehicle, speed, 1.5, initial_state=sign * start, rtol=1e-7, atol=1e-12)
            for sign in (1.0, -1.0)]
    for label in vehicle.state_labels():
        a, b = runs[0].states[label], runs[1].states[label]
        assert np.abs(a + b).max() <= MIRROR_TOLERANCE * max(np.abs(a).max(), 1e-12), label


def test_the_s1002_uic60_geometry_is_mirror_symmetric():
    geometry = NonlinearVehicle.of(presets.load("locomotive-6axle"),
                                   NonlinearContact(geometry=S1002_UIC60)).geometry
    assert np.abs(geometry.rolling_radius_difference
                  + geometry.rolling_radius_difference[::-1]).max() < 1e-6
    assert np.abs(geometry.angle_left - geometry.angle_right[::-1]).max() < 1e-6


@pytest.mark.slow
def test_ramp_critical_speed_of_a_locomotive_on_s1002():
    """The ramp-down (``solver.nonlinear.critical_speed.ramp_down``) on the six-axle
    locomotive: above the Hopf point every run holds, so the nonlinear critical speed is at
    most the linear one; the branch holds above it and decays just below it."""
    vehicle = NonlinearVehicle.of(presets.load("locomotive-6axle"),
                                  NonlinearContact(geometry=S1002_UIC60))
    result = ramp_critical_speed(vehicle, tolerance=0.5, duration=4.0)
    assert result.linear_critical_speed is not None and result.critical_speed is not None
    assert result.critical_speed <= result.linear_critical_speed
    assert result.hunting_kind == "truck"
    assert all(b.persistent for b in result.branch if b.speed >= result.critical_speed)
    assert any(not b.persistent for b in result.branch
               if result.critical_speed - 0.5 <= b.speed < result.critical_speed)


def test_a_family_without_an_assembly_is_refused_by_name():
    with pytest.raises(ValueError, match=r"three-piece freight car family \(kind "
                                         r"'three-piece-freight'; truck_frame 'rigid'.*\); "
                                         r"it has: none"):
        NonlinearVehicle.of(presets.load("indian-freight-empty"))


def test_table_geometry_takes_the_spec_profiles_into_the_linear_model():
    """With geometry "table" the model's linear constants are the profile pair's centre
    coefficients, so its linear system is the linearisation of the same table."""
    spec = presets.load("locomotive-4axle")
    vehicle = NonlinearVehicle.of(spec, NonlinearContact(geometry="table"))
    pair = pair_constraints(spec.wheel_rail.wheel_profile, spec.wheel_rail.rail_profile)
    centre = pair.centre_coefficients(spec.wheelset.contact_half_distance)
    assert vehicle.geometry.coefficients == centre
    assert vehicle.spec.wheel_rail.conicity == centre.conicity
    assert vehicle.spec.wheel_rail.contact_angle_difference == centre.contact_angle_difference


def test_simulate_takes_a_spec_and_returns_the_wagons_result_type():
    run = simulate(presets.load("locomotive-4axle"), 20.0, 1.0)
    assert isinstance(run, SimulationResult)
    assert {"wheelset1.lateral", "carbody.roll_velocity"} <= set(run.states)
    assert run.summary()["flange_contacts"] == 0 and not run.climbed
