"""Periodic hunting orbits of an assembled vehicle by half-period shooting, continued in speed
from the Hopf point (issue 25): the wagon's continuation (``solver.nonlinear.continuation.
follow_branch``) on the assembled kernel's orbit family.

Symmetry. The assembled right-hand side is odd, f(−x) = −f(x): the suspension is linear
(``VehicleModel``'s K and C), and each wheelset's wheel/rail forces
(``nonlinear_kernel.wheelset_forces``) are odd in (y, ψ, ẏ, ψ̇) when the profile pair is
symmetric (Δr(−y) = −Δr(y), δ_L(−y) = δ_R(y), φ(−y) = −φ(y): the left and right wheels
swap; the flange spring and the saturated creep laws are odd). So R = −I maps orbits to
orbits (for every state, lateral, yaw, roll, and the freight car's side-frame longitudinal
coordinates too: R needs to be a symmetry of the equations, not the physical mirror), and
the hunting cycle born at the Hopf point, x(t) ≈ Re(v e^{iωt}) with x(t + T/2) = −x(t),
stays R-symmetric. It is a fixed point of the half-period map (True; Kaas-Petersen)

    H(x₀; T, V) = −φ(T/2; x₀, V),     r = H − x₀ = 0,

with the Poincaré section y_W1(0) = 0 (the leading wheelset's lateral) as phase condition;
the monodromy matrix of the full orbit is (∂H/∂x₀)², so the Floquet multipliers are the
squares of ∂H/∂x₀'s eigenvalues (``shooting.floquet_multipliers``). A table whose Δr(0)
is not 0 is refused by ``ContactGeometry.of_table``; an asymmetric one that passes that
test would break the symmetry (the mirror test of tests/assembly/test_nonlinear.py guards
S1002/UIC60).

Derivatives. As for the wagon (``solver.nonlinear.shooting``): forward differences of a
replay (``nonlinear_integrator.replay_batch``: the adaptive run's steps and Jacobians, one
batch for the 2n state columns), smooth in x₀ and V; ∂H/∂T = −f(x(T/2))/2 exactly. The
flange is a spring (a continuous force), so there are no contact events: a run's
``onsets`` (what the continuation's grazing logic compares) is 0, and the flange
engagements (a wheelset's |y| passing y_fc between samples) are reported per period in
``onsets_per_period``.

Scaling: displacements and angles by y_fc, rates by y_fc ω_H, the period by T_H = 2π/ω_H,
the speed by ``SPEED_UNIT``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.linalg import expm

from solver.assembly import nonlinear_integrator as integrator
from solver.assembly import nonlinear_kernel as kernel
from solver.assembly.nonlinear import NonlinearVehicle
from solver.nonlinear.continuation import (
    LINEAR_SPEED_STEP,
    NEWTON_TOLERANCE,
    SECTION_RUN,
    SECTION_SAMPLES,
    Attractor,
    BifurcationDiagram,
    follow_branch,
)
from solver.nonlinear.orbit_family import section_crossing
from solver.nonlinear.shooting import DIFFERENCE_STEP, LOG_STEPS, PEAK_SAMPLES, ShootingError
from solver.stability.critical_speed import scan

SPEED_UNIT = 10.0
"""m/s: the unit of the speed in the arclength. Next to the Hopf point the branch rises
≈10 m/s per y_fc of section rate (``AssembledOrbits._branch_direction``); with the wagon's
1 m/s it runs almost parallel to the trivial orbits x = 0 (any T, V), onto which the
corrector then falls."""
NO_MODES = np.zeros(0, dtype=np.int64)
"""The assembled model has no contact modes."""


def _mirror(x: np.ndarray) -> np.ndarray:
    """R x = −x (module docstring)."""
    return -x


@dataclass
class AssembledRun:
    """One evaluation of the half-period (or full-period) map, with its step log."""

    start: np.ndarray
    end: np.ndarray
    step_log: np.ndarray
    n_steps: int
    refresh_log: np.ndarray
    engagements: int
    """Flange engagements in the run (a wheelset's |y| passes y_fc)"""
    symmetric: bool = True
    peaks: np.ndarray | None = None
    mode: np.ndarray = field(default_factory=lambda: NO_MODES)
    onsets: int = 0
    """No contact events: the map is continuous across flange contact"""

    def closing(self, x: np.ndarray) -> np.ndarray:
        return _mirror(x) if self.symmetric else x

    @property
    def residual_state(self) -> np.ndarray:
        """R x(T/2) − x₀ (symmetric) or x(T) − x₀ (SI)."""
        result: np.ndarray = self.closing(self.end) - self.start
        return result

    @property
    def start_mode_next(self) -> np.ndarray:
        return self.mode

    @property
    def onsets_per_period(self) -> int:
        """Flange engagements over the whole orbit."""
        return 2 * self.engagements if self.symmetric else self.engagements


class AssembledOrbits:
    """The hunting orbits of one ``NonlinearVehicle`` (an ``OrbitFamily[AssembledRun]``):
    runs at ``rtol`` (absolute tolerance 1e-3 rtol y_fc), orbits converged to ``tolerance``
    (the scaled residual's max norm)."""

    def __init__(self, vehicle: NonlinearVehicle, rtol: float, tolerance: float):
        linear = vehicle.linear_system()
        hopf = scan(linear).critical_speed
        if hopf is None:
            raise ValueError("no Hopf point in the linear scan: no hunting branch to follow")
        self.vehicle, self.linear = vehicle, linear
        self.n_states = 2 * len(vehicle.model.dofs)
        self.section = int(vehicle.wheelsets[0, 0])
        self.free = np.array([k for k in range(self.n_states) if k != self.section])
        self.hopf_speed = hopf
        values, vectors = np.linalg.eig(self.state_matrix(hopf))
        hunting = int(np.argmax(values.real))
        self.omega = float(values[hunting].imag)
        if self.omega <= 0.0:
            value = values[hunting]
            raise ValueError(f"the mode crossing at the Hopf point is not oscillatory "
                             f"(λ = {value:.4g})")
        self.hopf_period = 2.0 * np.pi / self.omega
        clearance = vehicle.geometry.flange_clearance
        n = len(vehicle.model.dofs)
        self.scale = np.full(self.n_states, clearance)
        self.scale[n:] *= self.omega
        self.rtol, self.tolerance = rtol, tolerance
        self.atol = 1e-3 * rtol * clearance
        self.symmetric = True
        self.geometry = vehicle.geometry.kernel_array()
        shape = (vectors[:, hunting] / vectors[self.section, hunting] * -1j).real
        self.u_hopf = self.unknowns(np.zeros(self.n_states), self.hopf_period, hopf)
        tangent = np.zeros(self.u_hopf.size)
        tangent[:self.free.size] = shape[self.free] / self.scale[self.free]
        self.tangent_hopf = tangent / np.linalg.norm(tangent)
        self._amplitude = int(np.flatnonzero(self.free == n + self.section)[0])
        self.tangent_hopf = self._branch_direction()
        names = [f"wheelset{k + 1}" for k in range(vehicle.wheelsets.shape[0])]
        lateral = {int(w): name for w, name in zip(vehicle.wheelsets[:, 0], names,
                                                  strict=True)}
        self._bodies = {lateral.get(k, dof.removesuffix(".lateral")): k
                        for k, dof in enumerate(vehicle.model.dofs) if dof.endswith(".lateral")}

    def _branch_direction(self) -> np.ndarray:
        """The unit secant from the Hopf point to the orbit of section rate
        ``START_AMPLITUDE`` (scaled), converged by Newton with that rate held; the
        eigenvector's tangent if it does not converge.

        The creep laws' saturation has a term quadratic in the creepage (|ξ|ξ), so the
        kernel is not twice differentiable at centred running and the Hopf bifurcation is
        not smooth: the branch leaves the Hopf point at an angle to the eigenvector's
        direction, V − V_H ∝ amplitude (vehicle15 on S1002/UIC60: 1.4 m/s per unit of scaled
        amplitude), instead of along it with V − V_H ∝ amplitude². The continuation's first
        step along the eigenvector would meet a tangent turned by ≈70° and be halved below
        its minimum step."""
        u = self.u_hopf + START_AMPLITUDE * self.tangent_hopf / self.tangent_hopf[
            self._amplitude]
        for _ in range(START_ITERATIONS):
            try:
                run, residual = self.evaluate(u, NO_MODES)
                jac = self.jacobian(u, run)[0]
            except ShootingError:
                break
            if np.max(np.abs(residual)) <= NEWTON_TOLERANCE * self.tolerance:
                secant: np.ndarray = (u - self.u_hopf) / np.linalg.norm(u - self.u_hopf)
                return secant
            held = np.zeros(u.size)
            held[self._amplitude] = 1.0
            u = u + np.linalg.solve(np.vstack([jac, held]), -np.append(residual, 0.0))
        return self.tangent_hopf

    @property
    def bodies(self) -> dict[str, int]:
        """Each body's lateral state: wheelset1… in contact order, the others by name."""
        return self._bodies

    @property
    def amplitude_unknown(self) -> int:
        """Index in u of ẏ_W1(0)."""
        return self._amplitude

    @property
    def speed_scale(self) -> float:
        return SPEED_UNIT

    def state_matrix(self, speed: float) -> np.ndarray:
        """A(V) of the assembled linear system (the kernel's Jacobian at centred running)."""
        return np.asarray(self.linear.state_matrices(np.array([speed]))[0])

    @staticmethod
    def start_mode() -> np.ndarray:
        return NO_MODES

    def unknowns(self, x0: np.ndarray, period: float, speed: float) -> np.ndarray:
        return np.concatenate([x0[self.free] / self.scale[self.free],
                               [period / self.hopf_period, speed / SPEED_UNIT]])

    def split(self, u: np.ndarray) -> tuple[np.ndarray, float, float, np.ndarray]:
        """(x₀, T, V, kernel parameters at V) of the scaled unknowns."""
        x0 = np.zeros(self.n_states)
        x0[self.free] = u[:self.free.size] * self.scale[self.free]
        speed = float(u[-1] * SPEED_UNIT)
        return x0, float(u[-2] * self.hopf_period), speed, self.vehicle.kernel_parameters(speed)

    def duration(self, period: float) -> float:
        return 0.5 * period if self.symmetric else period

    def run(self, x0: np.ndarray, p: np.ndarray, period: float) -> AssembledRun:
        """The adaptive run from x₀ over T/2 (or T) with its step log; ShootingError if it
        fails."""
        v = self.vehicle
        step_log = np.zeros((LOG_STEPS, 2))
        refresh_log = np.zeros((LOG_STEPS // integrator.JACOBIAN_REFRESH + 2, self.n_states))
        interval = self.duration(period)
        samples, n_samples, end, status, *_, n_steps, _ = integrator.integrate_logged(
            x0, v.inverse_mass, v.stiffness, v.damping, v.wheelsets, v.elements, self.geometry, p,
            interval, np.linspace(0.0, interval, PEAK_SAMPLES), self.rtol, self.atol,
            min(5e-3, period / 40.0), step_log, refresh_log)
        if status != integrator.FINISHED:
            raise ShootingError(f"integration failed: {integrator.STATUS_MESSAGES[status]}")
        history = samples[:n_samples]
        lateral = np.abs(history[:, v.wheelsets[:, 0]])
        contact = lateral > v.geometry.flange_clearance
        engagements = int(np.sum(contact[1:] & ~contact[:-1]))
        return AssembledRun(x0.copy(), end, step_log, int(n_steps), refresh_log, engagements,
                            self.symmetric, np.abs(history).max(axis=0))

    def _replay(self, run: AssembledRun, starts: np.ndarray, p: np.ndarray, period: float
                ) -> tuple[np.ndarray, np.ndarray]:
        """(end states, status per start) of the replays of ``run`` from ``starts``."""
        v = self.vehicle
        ends, status = integrator.replay_batch(
            starts, v.inverse_mass, v.stiffness, v.damping, v.wheelsets, v.elements,
            self.geometry, p, self.duration(period), run.step_log, run.n_steps, run.refresh_log)
        return np.asarray(ends), np.asarray(status)

    def _replayed_ends(self, run: AssembledRun, starts: np.ndarray, p: np.ndarray,
                       period: float) -> np.ndarray:
        ends, status = self._replay(run, starts, p, period)
        if np.any(status != integrator.FINISHED):
            raise ShootingError("a replay of the run failed")
        return ends

    def derivatives(self, x: np.ndarray, p: np.ndarray) -> np.ndarray:
        v = self.vehicle
        return np.asarray(kernel.derivatives(x, v.inverse_mass, v.stiffness, v.damping,
                                             v.wheelsets, v.elements, self.geometry, p))

    def evaluate(self, u: np.ndarray, mode: np.ndarray, grid: AssembledRun | None = None
                 ) -> tuple[AssembledRun, np.ndarray]:
        """The run from u (a replay on ``grid``'s steps if given and it reaches T/2, else
        adaptive) and the scaled residual; ``mode`` is unused (no contact modes)."""
        x0, period, speed, p = self.split(u)
        if period <= 0.0 or speed <= 0.0:
            raise ShootingError("non-positive period or speed")
        run = None
        if grid is not None:
            ends, status = self._replay(grid, x0[None, :], p, period)
            if status[0] == integrator.FINISHED:
                run = AssembledRun(x0.copy(), ends[0], grid.step_log, grid.n_steps,
                                   grid.refresh_log, grid.engagements, self.symmetric)
        if run is None:
            run = self.run(x0, p, period)
        return run, run.residual_state / self.scale

    def period_rate(self, run: AssembledRun, p: np.ndarray) -> np.ndarray:
        """∂H/∂T per unit of T (SI): R f(x(T/2))/2, or f(x(T))."""
        rate: np.ndarray = self.duration(1.0) * run.closing(self.derivatives(run.end, p))
        return rate

    def flow(self, run: AssembledRun, p: np.ndarray) -> np.ndarray:
        return self.derivatives(run.start, p)

    def on_section(self, attractor: Attractor) -> tuple[np.ndarray, float, np.ndarray]:
        """The wagon's ``continuation._on_section`` on this model: a run of ``SECTION_RUN``
        s from the attractor at its speed, cut at y_W1 = 0 with ẏ_W1 > 0."""
        v = self.vehicle
        times = np.linspace(0.0, SECTION_RUN, SECTION_SAMPLES)
        samples, n_samples, _, status, *_ = integrator.integrate(
            np.asarray(attractor.state, dtype=float), v.inverse_mass, v.stiffness, v.damping,
            v.wheelsets, v.elements, self.geometry, v.kernel_parameters(attractor.speed),
            SECTION_RUN, times, self.rtol, self.atol, min(5e-3, self.hopf_period / 40.0))
        if status != integrator.FINISHED:
            raise ShootingError(f"the attractor's run failed: "
                                f"{integrator.STATUS_MESSAGES[status]}")
        try:
            x0, period, _ = section_crossing(times, samples[:n_samples], self.section)
        except ValueError:
            raise ShootingError("the attractor does not cross the centreline twice") from None
        return x0, period, NO_MODES

    def jacobian(self, u: np.ndarray, run: AssembledRun) -> tuple[np.ndarray, np.ndarray]:
        """(∂r/∂u, scaled ∂H/∂x₀): forward differences of the replay, 2n state columns in
        one batch, the speed column a replay of its own (another p)."""
        _, period, speed, p = self.split(u)
        base = self._replayed_ends(run, run.start[None, :], p, period)[0]
        steps = DIFFERENCE_STEP * self.scale
        ends = self._replayed_ends(run, run.start + np.diag(steps), p, period)
        columns = run.closing((ends - base).T) / steps[None, :]
        states = columns * self.scale[None, :] / self.scale[:, None]
        delta = DIFFERENCE_STEP * SPEED_UNIT
        moved = self.vehicle.kernel_parameters(speed + delta)
        by_speed = run.closing(self._replayed_ends(run, run.start[None, :], moved, period)[0]
                               - base) / delta
        rate = self.period_rate(run, p) / self.scale
        return self._residual_jacobian(u, states, rate, by_speed * SPEED_UNIT / self.scale), \
            states

    def linear_jacobian(self, u: np.ndarray, run: AssembledRun) -> np.ndarray:
        """∂r/∂u of the small orbits next to the Hopf point from ẋ = A(V) x (the first
        step's corrector, as the wagon's ``_Continuation.linear_jacobian``): ∂H/∂x₀ =
        R e^(A T/2), ∂H/∂V by a central difference of ±``LINEAR_SPEED_STEP``."""
        x0, period, speed, p = self.split(u)
        interval = self.duration(period)

        def half_map(v: float) -> np.ndarray:
            result: np.ndarray = run.closing(expm(self.state_matrix(v) * interval))
            return result

        delta = LINEAR_SPEED_STEP
        by_speed = (half_map(speed + delta) - half_map(speed - delta)) @ x0 / (2 * delta)
        states = half_map(speed) * self.scale[None, :] / self.scale[:, None]
        rate = self.period_rate(run, p) / self.scale
        return self._residual_jacobian(u, states, rate, by_speed * SPEED_UNIT / self.scale)

    def _residual_jacobian(self, u: np.ndarray, states: np.ndarray, rate: np.ndarray,
                           speed: np.ndarray) -> np.ndarray:
        jac = np.empty((self.n_states, u.size))
        jac[:, :self.free.size] = (states - np.eye(self.n_states))[:, self.free]
        jac[:, -2] = rate * self.hopf_period
        jac[:, -1] = speed
        return jac


START_AMPLITUDE = 0.01
"""Section rate ẏ_W1(0) of the first orbit, in units of y_fc ω_H (≈1 % of y_fc)."""
START_ITERATIONS = 8
"""Newton iterations on that orbit."""
RTOL = 1e-6
"""Relative tolerance of the shooting runs (the wagon's)."""
TOLERANCE = 1e-4
"""Residual tolerance of an orbit, share of y_fc (the wagon's)."""


MIN_STEP = 1e-5
"""Smallest continuation step (scaled arclength; the wagon's is 1e-3): next to the Hopf
point, and where the orbits cross the 0.1 mm nodes of the S1002/UIC60 table, the branch
turns within 1e-4."""


def bifurcation_diagram(vehicle: NonlinearVehicle,
                        speed_range: tuple[float, float] | None = None,
                        rtol: float = RTOL, tolerance: float = TOLERANCE,
                        min_step: float = MIN_STEP, **options: Any) -> BifurcationDiagram:
    """The hunting orbits of ``vehicle`` followed in speed from the Hopf point, or from an
    attractor (``start``, towards lower speeds, full-period map): ``follow_branch`` and its
    ``options``."""
    return follow_branch(AssembledOrbits(vehicle, rtol, tolerance), speed_range,
                         min_step=min_step, **options)
