"""The Coulomb and clearance elements in the assembled nonlinear kernel
(``solver.assembly.nonlinear_kernel``): without element rows, and with clearances that stay
open, a run is bitwise the one without them; the element forces are a clearance's stop
past its gap only and friction F·tanh(ṡ/v_ε); the kernel's Jacobian of them is exact."""

from __future__ import annotations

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


@pytest.mark.parametrize("case", ["loco-closed-stops", "garg-friction"])
def test_the_kernel_jacobian_of_the_elements_is_exact(case: str):
    """∂ẋ/∂x of the kernel against central differences of ẋ at a state with the stops
    closed (or the friction surfaces slipping slowly): 1e-6 of the largest entry."""
    if case == "loco-closed-stops":
        vehicle = _loco({**BUMP_STOPS, "secondary.lateral_bump_stop_gap": 1e-3})
    else:
        vehicle = NonlinearVehicle.of(presets.load("freight-three-piece"),
                                      NonlinearContact(friction_velocity=FRICTION_VELOCITY))
    n = len(vehicle.model.dofs)
    rng = np.random.default_rng(3)
    x = np.concatenate([rng.normal(scale=3e-3, size=n), rng.normal(scale=1e-3, size=n)])
    p, g = vehicle.kernel_parameters(30.0), vehicle.geometry.kernel_array()
    args = (vehicle.inverse_mass, vehicle.stiffness, vehicle.damping, vehicle.wheelsets,
            vehicle.elements, g, p)
    jac = kernel.jacobian(x, *args, 1e-7)
    step = 1e-8
    columns = []
    for i in range(2 * n):
        dx = np.zeros(2 * n)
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
