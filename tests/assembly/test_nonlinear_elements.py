"""The Coulomb and clearance elements in the assembled nonlinear kernel
(``solver.assembly.nonlinear_kernel``): without element rows, and with clearances that stay
open, a run is bitwise the one without them; the element forces are a clearance's stop
past its gap only and friction F·tanh(ṡ/v_ε); the kernel's Jacobian of them is exact. A
limited spring (MIT's secondary yaw breakaway) with ``friction_velocity`` carries its slider
as a state: off by default (every run bitwise as before), stuck at small amplitude (the
linear eigenvalue), slipping at T_b at large amplitude, dissipative."""

from __future__ import annotations

import hashlib

import numpy as np
import pytest

from solver import presets
from solver.assembly import nonlinear_kernel as kernel
from solver.assembly.curving_kernel import CLEARANCE, COULOMB
from solver.assembly.nonlinear import (
    NonlinearContact,
    NonlinearVehicle,
    simulate,
    spec_vehicle,
)
from solver.nonlinear.options import NonlinearOptions
from solver.stability.critical_speed import scan
from tests.assembly.test_nonlinear import small_amplitude_rates

BUMP_STOPS = {"secondary.lateral_bump_stop_gap": 1.0,
              "secondary.lateral_bump_stop_stiffness": 1.0e6}
FRICTION_VELOCITY = 1e-3


def _loco(overrides: dict[str, float] | None = None) -> NonlinearVehicle:
    return NonlinearVehicle.of(presets.load("locomotive-4axle").with_overrides(overrides or {}))


def test_open_clearances_and_no_friction_leave_the_kernel_as_it_was():
    """A run with bump stops whose 1 m gap never closes is bitwise the run without them;
    by default (no ``friction_velocity``) Garg's car has no element rows at all."""
    plain, stopped = _loco(), _loco(BUMP_STOPS)
    assert plain.elements.shape == (0, 4 + len(plain.model.dofs))
    assert stopped.elements.shape[0] == 2
    runs = [simulate(v, 30.0, 1.0) for v in (plain, stopped)]
    for name, history in runs[0].states.items():
        np.testing.assert_array_equal(runs[1].states[name], history)
    car = NonlinearVehicle.of(presets.load("freight-three-piece"))
    assert car.elements.shape[0] == 0


def test_element_forces():
    """A stop touches only past its gap, k_s·(s ∓ g) beyond; friction is F·tanh(ṡ/v_ε),
    odd, bounded by F."""
    row = np.array([CLEARANCE, 2.0e6, 0.01, 0.0, 1.0, -1.0])
    for q, expected in (((0.005, 0.0), 0.0), ((0.0, 0.01), 0.0), ((0.02, 0.0), 2.0e4),
                        ((0.0, 0.03), -4.0e4)):
        assert kernel.element_force(row, np.array(q), np.zeros(2))[0] == pytest.approx(expected)
    friction = np.array([COULOMB, 0.0, 8.0e3, FRICTION_VELOCITY, 1.0, 0.0])
    for rate in (1e-4, 1e-2, -1.0):
        force = kernel.element_force(friction, np.zeros(2), np.array([rate, 0.0]))[0]
        assert force == pytest.approx(8.0e3 * np.tanh(rate / FRICTION_VELOCITY))
        assert abs(force) <= 8.0e3


@pytest.mark.parametrize("case", ["loco-closed-stops", "garg-friction", "mit-sliders"])
def test_the_kernel_jacobian_of_the_elements_is_exact(case: str):
    """∂ẋ/∂x of the kernel against central differences of ẋ at a state with the stops
    closed (or the friction surfaces slipping slowly, or the sliders of the limited springs
    loaded to 0.8 F and slipping): 1e-6 of the largest entry."""
    if case == "loco-closed-stops":
        vehicle = _loco({**BUMP_STOPS, "secondary.lateral_bump_stop_gap": 1e-3})
    elif case == "garg-friction":
        vehicle = NonlinearVehicle.of(presets.load("freight-three-piece"),
                                      NonlinearContact(friction_velocity=FRICTION_VELOCITY))
    else:
        vehicle = _mit()
    n = len(vehicle.model.dofs)
    rng = np.random.default_rng(3)
    x = np.concatenate([rng.normal(scale=3e-3, size=n), rng.normal(scale=1e-3, size=n)])
    if case == "mit-sliders":
        x = np.concatenate([x, _sliders_at(vehicle, x, 0.8)])
    p, g = vehicle.kernel_parameters(30.0), vehicle.geometry.kernel_array()
    args = (vehicle.inverse_mass, vehicle.stiffness, vehicle.damping, vehicle.wheelsets,
            vehicle.elements, g, p)
    jac = kernel.jacobian(x, *args, 1e-7)
    step = 1e-8
    columns = []
    for i in range(x.size):
        dx = np.zeros(x.size)
        dx[i] = step
        columns.append((kernel.derivatives(x + dx, *args) - kernel.derivatives(x - dx, *args))
                       / (2 * step))
    assert np.abs(np.column_stack(columns) - jac).max() <= 1e-6 * np.abs(jac).max()


def test_friction_surfaces_run_as_coulomb_friction():
    """Garg's car with its wedges and centre plates as F·tanh(ṡ/v_ε) (their c_eq taken out
    of C): a run from a 1 mm offset at 10 m/s stays finite and decays, as with c_eq."""
    spec = presets.load("freight-three-piece")
    vehicle = NonlinearVehicle.of(spec, NonlinearContact(friction_velocity=FRICTION_VELOCITY))
    viscous = NonlinearVehicle.of(spec)
    assert vehicle.elements.shape[0] == 6
    assert np.trace(vehicle.damping) < np.trace(viscous.damping)
    run = simulate(vehicle, 10.0, 2.0)
    lateral = run.states["wheelset1.lateral"]
    assert np.all(np.isfinite(lateral))
    assert np.abs(lateral[-40:]).max() < 1e-3
    with pytest.raises(ValueError, match="friction_velocity must be > 0"):
        NonlinearVehicle.of(spec, NonlinearContact(friction_velocity=0.0))


def test_the_friction_velocity_is_a_nonlinear_option():
    """``NonlinearOptions.friction_velocity`` (null by default) reaches the vehicle the
    assembled critical speed runs (``spec_vehicle``); it must be positive."""
    spec = presets.load("freight-three-piece")
    assert NonlinearOptions(method="nonlinear").friction_velocity is None
    assert spec_vehicle(spec).elements.shape[0] == 0
    options = NonlinearOptions(method="nonlinear", friction_velocity=FRICTION_VELOCITY)
    assert spec_vehicle(spec, options.friction_velocity).elements.shape[0] == 6
    with pytest.raises(ValueError, match="friction_velocity"):
        NonlinearOptions(method="nonlinear", friction_velocity=-1.0)


BREAKAWAY_SPEED_RATIO = 1.2
"""Share of the linear critical speed of the large-amplitude runs (vehicle15 hunts there
on a flange cycle of 8 mm; its secondary yaw torque reaches 0.51 T_b of the preset)."""
LOW_BREAKAWAY = 2.0e3
"""N·m: a breakaway torque the hunting exceeds (a fifth of the preset's 10.2 kN·m)."""
GOLDEN = {"vehicle15": "9545c3e3bfc0f5ac", "freight25-friction": "0454bd72094e9a36",
          "loco17-stops": "d907f94eacffa9c9"}
"""sha256 (first 16 hex digits) of the final state of the runs of
``test_limited_springs_are_off_by_default`` on main before the sliders existed."""


def _mit(overrides: dict[str, float] | None = None,
         friction_velocity: float | None = FRICTION_VELOCITY) -> NonlinearVehicle:
    spec = presets.load("mit-conventional-new").with_overrides(overrides or {})
    return NonlinearVehicle.of(spec, NonlinearContact(friction_velocity=friction_velocity))


def _stretches(vehicle: NonlinearVehicle, q: np.ndarray) -> np.ndarray:
    """s = e·q of each limited spring (rows × samples, or rows for one q)."""
    limited = vehicle.elements[:, 0] == kernel.LIMITED_SPRING
    stretches: np.ndarray = vehicle.elements[limited, 4:] @ q
    return stretches


def _sliders_at(vehicle: NonlinearVehicle, x: np.ndarray, share: float) -> np.ndarray:
    """Slider positions z that load each limited spring to ``share`` of its limit in the
    direction its deflection is moving (loading: the slider slips)."""
    n = len(vehicle.model.dofs)
    rows = vehicle.elements[vehicle.elements[:, 0] == kernel.LIMITED_SPRING]
    s, rate = _stretches(vehicle, x[:n]), _stretches(vehicle, x[n:2 * n])
    sliders: np.ndarray = s - share * np.sign(rate) * rows[:, 2] / rows[:, 1]
    return sliders


def _torques(vehicle: NonlinearVehicle, states: dict[str, np.ndarray]) -> np.ndarray:
    """k (s - z) of each limited spring over a run (rows × samples)."""
    q = np.array([states[d] for d in vehicle.model.dofs])
    rows = vehicle.elements[vehicle.elements[:, 0] == kernel.LIMITED_SPRING]
    z = np.array([states[f"{name}.slider"] for name in vehicle.sliders])
    torques: np.ndarray = rows[:, 1:2] * (_stretches(vehicle, q) - z)
    return torques


def test_limited_springs_are_off_by_default():
    """Without ``friction_velocity`` the MIT vehicle has no sliders and no element rows,
    and the runs of vehicle15, Garg's car with its friction surfaces and a locomotive
    with closed stops are bitwise those of main before the sliders existed (their final
    states' hashes; the integrator's iteration matrix now reduces over q only)."""
    plain = spec_vehicle(presets.load("mit-conventional-new"))
    assert plain.sliders == [] and plain.elements.shape[0] == 0
    cases = {
        "vehicle15": plain,
        "freight25-friction": spec_vehicle(presets.load("freight-three-piece"), 1e-3),
        "loco17-stops": _loco({**BUMP_STOPS, "secondary.lateral_bump_stop_gap": 1e-3}),
    }
    for name, vehicle in cases.items():
        run = simulate(vehicle, 40.0, 1.0, initial_lateral_displacement=0.005)
        digest = hashlib.sha256(run.final_state.tobytes()).hexdigest()[:16]
        assert digest == GOLDEN[name], name


def test_the_slider_law_is_elasto_plastic_and_dissipates():
    """ż = ṡ|ρ|^N loading, 0 unloading (ρ = k(s - z)/F): a tenth of the limit slips at
    1e-10 of the deflection rate, 0.9 F at 0.9^N; the slider's power k(s - z)·ż ≥ 0 at
    random states (loading or not, either sign)."""
    k, limit = 3.5e6, 1.0e4
    row = np.array([kernel.LIMITED_SPRING, k, limit, 0.0, 1.0, 0.0])
    for ratio, rate, expected in ((0.1, 1e-2, 1e-2 * 0.1 ** kernel.SLIDER_EXPONENT),
                                  (0.9, 1e-2, 1e-2 * 0.9 ** kernel.SLIDER_EXPONENT),
                                  (-0.9, -1e-2, -1e-2 * 0.9 ** kernel.SLIDER_EXPONENT),
                                  (0.9, -1e-2, 0.0), (-0.9, 1e-2, 0.0)):
        q, v = np.array([ratio * limit / k, 0.0]), np.array([rate, 0.0])
        assert kernel.slider_rate(row, q, v, 0.0)[0] == pytest.approx(expected, abs=1e-300)
    rng = np.random.default_rng(7)
    for _ in range(2000):
        q, v = rng.normal(scale=limit / k, size=2), rng.normal(scale=1e-2, size=2)
        z = rng.normal(scale=limit / k)
        slip = kernel.slider_rate(row, q, v, z)[0]
        assert k * (q[0] - z) * slip >= 0.0


def test_the_linearisation_is_the_stuck_spring_s():
    """With the sliders the linear system is the one without them (K has the stuck k_sψ),
    and the kernel's Jacobian at centred running is it, the sliders' rows zero."""
    vehicle, plain = _mit(), _mit(friction_velocity=None)
    assert vehicle.sliders == ["truck1.truck.secondary_yaw", "truck2.truck.secondary_yaw"]
    a, b = vehicle.linear_system(), plain.linear_system()
    np.testing.assert_array_equal(a.stiffness, b.stiffness)
    np.testing.assert_array_equal(a.damping_suspension, b.damping_suspension)
    n = len(vehicle.model.dofs)
    speed = 40.0
    p, g = vehicle.kernel_parameters(speed), vehicle.geometry.kernel_array()
    jac = kernel.jacobian(np.zeros(2 * n + 2), vehicle.inverse_mass, vehicle.stiffness,
                          vehicle.damping, vehicle.wheelsets, vehicle.elements, g, p, 1e-9)
    linear = a.state_matrices(np.array([speed]))[0]
    assert np.abs(jac[:2 * n, :2 * n] - linear).max() <= 1e-6 * np.abs(linear).max()
    assert not np.any(jac[2 * n:])


def test_the_friction_surfaces_linearise_stuck():
    """With ``friction_velocity`` the kernel at centred running has the friction surfaces'
    slope F/v_ε, and ``NonlinearVehicle.linear_system`` (what the ramp and the
    continuation start from) is that linearisation, not the c_eq of the linear models:
    Garg's car's Hopf point moves (27.18 → 22.73 m/s on S1002/UIC60, docs/validation.md)."""
    spec = presets.load("freight-three-piece")
    vehicle = NonlinearVehicle.of(spec, NonlinearContact(friction_velocity=FRICTION_VELOCITY))
    n = len(vehicle.model.dofs)
    speed = 25.0
    jac = kernel.jacobian(np.zeros(2 * n), vehicle.inverse_mass, vehicle.stiffness,
                          vehicle.damping, vehicle.wheelsets, vehicle.elements,
                          vehicle.geometry.kernel_array(), vehicle.kernel_parameters(speed),
                          1e-9)
    linear = vehicle.linear_system().state_matrices(np.array([speed]))[0]
    assert np.abs(jac - linear).max() <= 1e-6 * np.abs(linear).max()
    viscous = NonlinearVehicle.of(spec).linear_system()
    assert scan(vehicle.linear_system()).critical_speed != pytest.approx(
        scan(viscous).critical_speed, rel=0.01)


@pytest.mark.parametrize("ratio", [0.8, 1.2], ids=["below", "above"])
def test_small_amplitude_runs_are_stuck_at_the_linear_eigenvalue(ratio: float):
    """vehicle15 with its sliders, started on the least-damped mode at 1e-5 m: it decays
    or grows at that eigenvalue's real part within 1 % (the sliders stay stuck)."""
    vehicle = _mit()
    critical = scan(vehicle.linear_system()).critical_speed
    assert critical is not None
    rate, fitted = small_amplitude_rates(vehicle, ratio * critical)
    assert fitted == pytest.approx(rate, rel=0.01)


def test_the_breakaway_slips_at_its_torque_in_hunting():
    """vehicle15 hunting at 1.2 × its linear critical speed with T_b = 2 kN·m: the stuck
    spring's torque k·s would exceed T_b several times over; with the sliders the torque
    k(s - z) stays within T_b (1e-3 for the integration), the sliders move by more than
    the stick deflection T_b/k, and the work they take out, ∫ k(s - z) ż dt, grows."""
    overrides = {"secondary.yaw_breakaway_torque": LOW_BREAKAWAY}
    vehicle, stuck = _mit(overrides), _mit(overrides, friction_velocity=None)
    critical = scan(vehicle.linear_system()).critical_speed
    assert critical is not None
    speed = BREAKAWAY_SPEED_RATIO * critical
    plain = simulate(stuck, speed, 4.0, initial_lateral_displacement=0.005)
    q = np.array([plain.states[d] for d in stuck.model.dofs])
    stiffness = vehicle.elements[0, 1]
    assert np.abs(stiffness * _stretches(vehicle, q)).max() > 2 * LOW_BREAKAWAY
    run = simulate(vehicle, speed, 4.0, initial_lateral_displacement=0.005)
    torques = _torques(vehicle, run.states)
    assert np.abs(torques).max() <= LOW_BREAKAWAY * (1 + 1e-3)
    assert np.abs(torques).max() >= 0.95 * LOW_BREAKAWAY
    for name in vehicle.sliders:
        z = run.states[f"{name}.slider"]
        assert np.ptp(z) > 2 * LOW_BREAKAWAY / stiffness
    n = len(vehicle.model.dofs)
    history = np.array([run.states[label] for label in vehicle.state_labels()])
    rates = np.array([vehicle.derivatives(x, speed)[2 * n:] for x in history.T.copy()]).T
    power = torques * rates
    assert power.min() >= 0.0
    work = np.sum(power, axis=0)
    assert work.sum() > 0.0


def test_simulate_and_the_bifurcation_diagram_take_the_friction_velocity(monkeypatch):
    """``solver.nonlinear.simulate`` and ``bifurcation_diagram`` pass ``friction_velocity``
    to the assembled vehicle: Garg's car runs its friction surfaces as Coulomb friction
    (another history), the MIT vehicle carries its sliders; the diagram is given the
    friction vehicle, and refused with sliders (the shooting does not carry them)."""
    from solver import nonlinear
    from solver.assembly import orbits

    car, mit = presets.load("freight-three-piece"), presets.load("mit-conventional-new")
    plain = nonlinear.simulate(car, 10.0, 0.5)
    rubbing = nonlinear.simulate(car, 10.0, 0.5, friction_velocity=FRICTION_VELOCITY)
    assert not np.array_equal(plain.states["wheelset1.lateral"],
                              rubbing.states["wheelset1.lateral"])
    run = nonlinear.simulate(mit, 40.0, 0.5, friction_velocity=FRICTION_VELOCITY)
    assert "truck1.truck.secondary_yaw.slider" in run.states
    given: list[NonlinearVehicle] = []
    monkeypatch.setattr(orbits, "bifurcation_diagram",
                        lambda vehicle, *args, **kwargs: given.append(vehicle))
    nonlinear.bifurcation_diagram(car, friction_velocity=FRICTION_VELOCITY)
    assert given[0].elements.shape[0] == 6
    with pytest.raises(ValueError, match="sliders of the limited springs"):
        nonlinear.bifurcation_diagram(mit, friction_velocity=FRICTION_VELOCITY)


def test_garg_s_warp_breakaway_is_a_limited_spring():
    """With ``secondary.warp_breakaway_moment`` M_w and ``friction_velocity`` each truck's
    warp spring carries a slider beside the six friction surfaces. No source gives M_w for
    this car; the hunting at 1.2 × its linear critical speed warps each truck by 0.5 kN·m
    of the stuck spring, so 200 N·m slips: every warp moment stays within M_w (1e-3) and
    each slider moves by more than 2 M_w/k_w."""
    limit = 200.0
    spec = presets.load("freight-three-piece").with_overrides(
        {"secondary.warp_breakaway_moment": limit})
    vehicle = NonlinearVehicle.of(spec, NonlinearContact(friction_velocity=FRICTION_VELOCITY))
    assert vehicle.sliders == ["bolster1.warp", "bolster2.warp"]
    assert vehicle.elements.shape[0] == 8
    critical = scan(vehicle.linear_system()).critical_speed
    assert critical is not None
    run = simulate(vehicle, BREAKAWAY_SPEED_RATIO * critical, 2.0,
                   initial_lateral_displacement=0.005)
    assert np.abs(_torques(vehicle, run.states)).max() <= limit * (1 + 1e-3)
    stiffness = spec.secondary.warp_stiffness
    for name in vehicle.sliders:
        assert np.ptp(run.states[f"{name}.slider"]) > 2 * limit / stiffness
