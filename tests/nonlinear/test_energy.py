"""Energy of the conservative wagon: creep, dampers, friction and rail damping removed."""

import numpy as np
import pytest

from solver.nonlinear import parameters as P
from solver.nonlinear import simulate, state_labels
from solver.nonlinear import states as S
from solver.nonlinear.model import mass_vector, wheelset_with_rails
from solver.nonlinear.suspension import suspension_energy

CONSERVATIVE = {
    "wheel_rail.creep_fraction": 0.0,
    "primary.longitudinal_damping": 0.0,
    "primary.lateral_damping": 0.0,
    "secondary.lateral_damping": 0.0,
    "secondary.vertical_damping": 0.0,
    "secondary.yaw_damping": 0.0,
    "secondary.yaw_breakaway_torque": 0.0,
    "secondary.yaw_friction_viscous_band": 0.0,
    "rail.lateral_damping": 0.0,
}
SPEED = 0.01
"""m/s: the spin gyroscopic pair of the paper's equations (sin δ against λ) is not exactly
power-neutral; at running speed it exchanges ~1e-4 of the energy (docs/validation.md)."""


NODES, WEIGHTS = np.polynomial.legendre.leggauss(16)


def _contact_potential(p, y, psi):
    """U(y, ψ) = −∫₀^y F_Y(s, 0) ds − ∫₀^ψ M_Z(y, t) dt of one wheelset's wheel/rail forces
    (quasi-static rails included; Gauss-Legendre). Exact where F_Y does not depend on ψ
    (the case without creep) up to ∂M_Z/∂y, which is below 1e-3 N·m/m here."""
    mode = np.zeros(S.N_RAILS, dtype=np.int64)

    def out(lateral, yaw):
        x = np.zeros(S.N_STATES)
        x[S.WHEELSET_LATERAL], x[S.WHEELSET_YAW] = lateral, yaw
        return wheelset_with_rails(x, p, mode, 0)[4]

    lateral = 0.5 * y * sum(w * out(0.5 * y * (1 + s), 0.0)[0] for s, w in zip(NODES, WEIGHTS))
    yaw = 0.5 * psi * sum(w * out(y, 0.5 * psi * (1 + s))[1] for s, w in zip(NODES, WEIGHTS))
    return -lateral - yaw


def _energy_drift(spec, amplitude, rtol):
    """Largest |E(t) − E(0)|/E(0) over 1 s from a lateral/yaw disturbance of ``amplitude`` m."""
    p = P.pack(spec, SPEED)
    x0 = np.zeros(S.N_STATES)
    x0[S.WHEELSET_LATERAL] = amplitude
    x0[S.WHEELSET_YAW + 1] = amplitude / 2
    x0[S.CARBODY_LATERAL] = -amplitude
    result = simulate(spec, SPEED, 1.0, initial_state=x0, rtol=rtol, atol=1e-3 * rtol,
                      sample_rate=50)
    history = np.array([result.states[label] for label in state_labels()])
    mass = mass_vector(p)

    def energy(x):
        q, v = x[:S.N_COORDINATES], x[S.VELOCITY:S.VELOCITY + S.N_COORDINATES]
        contact = sum(_contact_potential(p, q[i], q[4 + i]) for i in range(S.N_WHEELSETS))
        return 0.5 * np.sum(mass * v * v) + suspension_energy(q, p) + contact

    energies = np.array([energy(x) for x in history.T])
    return np.max(np.abs(energies - energies[0])) / energies[0]


@pytest.mark.slow
@pytest.mark.parametrize("amplitude", [pytest.param(1e-4, id="0.1mm"),
                                       pytest.param(1e-3, id="1mm")])
def test_energy_is_conserved(wagon, amplitude):
    assert _energy_drift(wagon.with_overrides(CONSERVATIVE), amplitude, 1e-9) < 3e-6


def test_energy_error_is_the_integrators(wagon):
    """The drift falls in proportion to the tolerance (≈1100 rtol: the L-stable method's
    numerical dissipation), so the model itself conserves energy."""
    spec = wagon.with_overrides(CONSERVATIVE)
    coarse, fine = (_energy_drift(spec, 1e-3, rtol) for rtol in (1e-7, 1e-8))
    assert 5.0 < coarse / fine < 20.0
