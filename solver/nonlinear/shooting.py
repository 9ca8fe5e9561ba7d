"""Periodic orbits of the wagon by shooting on a Poincaré section (half-period symmetric map).

The wagon on tangent track is symmetric under the reflection R of the track centreline
(every lateral, yaw and roll coordinate and its rate changes sign, the left and right rails
swap with a change of sign, and so do the wheels' contact modes). A hunting cycle is
R-symmetric, x(t + T/2) = R x(t), so it is a fixed point of the half-period map

    H(x₀; T, V) = R φ(T/2; x₀, V),     r(x₀, T, V) = H(x₀; T, V) − x₀ = 0,

with the Poincaré section y_W1(0) = 0 (the leading wheelset crosses the centreline) as the
phase condition that removes the orbit's time shift; the period T is an unknown. The map
costs half a period of integration, and its 42 × 42 Jacobian ∂H/∂x₀ gives the monodromy
matrix of the full orbit, M = (∂H/∂x₀)², so the Floquet multipliers are the squares of the
eigenvalues of ∂H/∂x₀; the trivial one (along ẋ) is 1 and is checked.

Orbits that are not R-symmetric (the ramp's hunting at K_PX ≥ 1e7 N/m has 3 flange onsets
in one half of the period and 4 in the other) are fixed points of the full-period map
φ(T; x₀, V) instead (``symmetric=False``: twice the integration, M = ∂φ/∂x₀ directly).

Derivatives: compiled finite differences of ``integrator.replay``, i.e. of one fixed
discretisation (the logged steps, Jacobians and event sequence of the nominal run), not of
adaptive runs (whose step-size control would put noise of order rtol into every difference)
and not of the variational equations (which need the exact ∂f/∂x at every stage of every step
— a 42-column finite-difference Jacobian of the contact per stage, ≈100 right-hand sides per
step — and a saltation matrix at each flange transition; the replayed differences include the
saltation automatically because the event instants are re-located in every perturbed run).
∂r/∂T = R f(x(T/2))/2 is exact. The 42 state columns replay as one batch
(``integrator.replay_batch``): same p, so the same logged Jacobians and LU factors, evaluated
once.

Flange transitions are part of the orbit: the nominal run's event sequence is the orbit's
contact pattern. A perturbation that changes it (a contact grazing within the difference
step) makes ``replay`` report EVENTS_CHANGED; the column is then differenced the other way.
The start modes are kept consistent with the start state (a wheel past its flange clearance
starts in flange contact) and with the symmetry (the start modes are R of the end modes).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from solver.nonlinear import integrator, model
from solver.nonlinear import parameters as P
from solver.nonlinear import states as S

SECTION = S.WHEELSET_LATERAL
"""Poincaré section: the state held at zero at the start of the orbit (wheelset 1 lateral)."""
FREE = np.array([k for k in range(S.N_STATES) if k != SECTION])
"""States that are unknowns of the shooting (all but the section coordinate)."""
DIFFERENCE_STEP = 1e-7
"""Finite-difference step of the replayed map, relative to each unknown's scale."""
LOG_STEPS = 50_000
"""Steps a half period may take (the step log's rows)."""
MAX_EVENTS = 2_000
"""Contact transitions a half period may contain."""
PEAK_SAMPLES = 401
"""Samples of an adaptive run from which its states' peaks are taken (the orbit's body
amplitudes)."""


def reflect(x: np.ndarray) -> np.ndarray:
    """R x: the state mirrored about the track centreline."""
    mirrored = -x
    rails = x[S.RAIL:].reshape(S.N_WHEELSETS, 2)
    mirrored[S.RAIL:] = -rails[:, ::-1].reshape(-1)
    return mirrored


def reflect_mode(mode: np.ndarray) -> np.ndarray:
    """The contact modes of the mirrored state (left and right wheel of each wheelset swap)."""
    return mode.reshape(S.N_WHEELSETS, 2)[:, ::-1].reshape(-1).copy()


def state_scale(p: np.ndarray, angular_frequency: float) -> np.ndarray:
    """Scale of each state for the norms: y_FC for displacements and angles, y_FC ω for rates."""
    scale = np.full(S.N_STATES, p[P.FLANGE_CLEARANCE])
    scale[S.VELOCITY:S.VELOCITY + S.N_COORDINATES] *= angular_frequency
    return scale


def consistent_mode(x: np.ndarray, p: np.ndarray, mode: np.ndarray) -> np.ndarray:
    """``mode`` corrected so that the start state lies in it: a tread wheel past its flange
    clearance flanges, a flanging wheel with a negative flange load treads."""
    mode = mode.copy()
    for _ in range(2):
        margins = model.contact_margins(x, p, mode)
        for wheel in range(S.N_RAILS):
            if mode[wheel] == 0 and margins[model.ONSET, wheel] < 0.0:
                mode[wheel] = 1
            elif mode[wheel] == 1 and margins[model.RELEASE, wheel] < 0.0:
                mode[wheel] = 0
    return mode


class ShootingError(RuntimeError):
    """The half-period map cannot be evaluated (integration failure or flange climb)."""


@dataclass
class HalfPeriod:
    """One evaluation of the half-period map, with the log that ``replay`` needs."""

    start: np.ndarray
    mode: np.ndarray
    end: np.ndarray
    end_mode: np.ndarray
    step_log: np.ndarray
    n_steps: int
    refresh_log: np.ndarray
    onsets: int
    """Flange onsets in the half period"""
    symmetric: bool = True
    """The run is the half period of an R-symmetric orbit (closed by R); False: the full
    period of any orbit (closed by the identity)"""
    peaks: np.ndarray | None = None
    """max |x_k| of each state over the run (``PEAK_SAMPLES`` samples of the adaptive run;
    None for a replay)"""

    def closing(self, x: np.ndarray) -> np.ndarray:
        """R x for the half-period map, x for the full-period one."""
        return reflect(x) if self.symmetric else x

    @property
    def start_mode_next(self) -> np.ndarray:
        """The contact modes the orbit's next start has (R of the end modes, or the end
        modes); equal to ``mode`` on a closed orbit."""
        return reflect_mode(self.end_mode) if self.symmetric else self.end_mode.copy()

    @property
    def residual_state(self) -> np.ndarray:
        """R x(T/2) − x₀ (symmetric) or x(T) − x₀ (SI)."""
        result: np.ndarray = self.closing(self.end) - self.start
        return result

    @property
    def onsets_per_period(self) -> int:
        """Flange onsets over the whole orbit."""
        return 2 * self.onsets if self.symmetric else self.onsets


def duration(period: float, symmetric: bool) -> float:
    """Integration time of one map evaluation: T/2 for the half-period map, else T."""
    return 0.5 * period if symmetric else period


def half_period(x0: np.ndarray, mode: np.ndarray, p: np.ndarray, period: float, rtol: float,
                atol: float, max_step: float, symmetric: bool = True) -> HalfPeriod:
    """Integrate from (x₀, modes) for T/2 (``symmetric``, else T) with step logging; raises
    ShootingError on failure."""
    step_log = np.zeros((LOG_STEPS, 3))
    refresh_log = np.zeros((LOG_STEPS // integrator.JACOBIAN_REFRESH + MAX_EVENTS + 2,
                            S.N_STATES))
    interval = duration(period, symmetric)
    out = integrator.integrate_logged(x0, mode, p, interval,
                                      np.linspace(0.0, interval, PEAK_SAMPLES), rtol, atol,
                                      max_step, MAX_EVENTS, step_log, refresh_log)
    status, n_events, kinds = out[8], out[5], out[4]
    if status == integrator.CLIMBED:
        raise ShootingError("a wheel climbs its flange on this orbit (outside the model)")
    if status < 0:
        raise ShootingError(f"integration failed: {integrator.STATUS_MESSAGES[status]}")
    onsets = int(np.sum(kinds[:n_events] == model.ONSET))
    peaks = np.abs(out[0][:out[1]]).max(axis=0)
    return HalfPeriod(x0.copy(), mode.copy(), out[6], out[7], step_log, int(out[12]),
                      refresh_log, onsets, symmetric, peaks)


def replayed(run: HalfPeriod, x0: np.ndarray, p: np.ndarray, period: float) -> HalfPeriod | None:
    """The half-period map from ``x0`` on the step grid of ``run`` (``integrator.replay``;
    smooth in x₀, T and V, so Newton converges on it without step-control noise), or None
    when the flange contacts differ from the logged ones."""
    end, mode, status = integrator.replay(x0, run.mode, p, duration(period, run.symmetric),
                                          run.step_log, run.n_steps, run.refresh_log)
    if status != integrator.FINISHED:
        return None
    return HalfPeriod(x0.copy(), run.mode.copy(), end, mode, run.step_log, run.n_steps,
                      run.refresh_log, run.onsets, run.symmetric)


def _replayed_ends(run: HalfPeriod, starts: np.ndarray, p: np.ndarray, period: float
                   ) -> tuple[np.ndarray, np.ndarray]:
    """End states of the replays of ``run`` from each row of ``starts`` (one batch, shared
    Jacobians and LU factors), and whether each kept the run's flange contacts (and with
    them its modes)."""
    ends, _, status = integrator.replay_batch(starts, run.mode, p,
                                              duration(period, run.symmetric),
                                              run.step_log, run.n_steps, run.refresh_log)
    same: np.ndarray = status == integrator.FINISHED
    return ends, same


def _differences(run: HalfPeriod, p: np.ndarray, period: float, base: np.ndarray,
                 offsets: np.ndarray, params_step: np.ndarray, sizes: np.ndarray
                 ) -> np.ndarray:
    """Rows (H̃(x₀ + σ offsets_k; p + σ params_step) − base)/(σ sizes_k) of the unreflected
    map H̃, forwards (σ = 1), or backwards (σ = −1) for the rows whose flange contacts change
    forwards."""
    rows = np.empty_like(offsets)
    pending = np.arange(offsets.shape[0])
    for sign in (1.0, -1.0):
        ends, same = _replayed_ends(run, run.start + sign * offsets[pending],
                                    p + sign * params_step, period)
        done = pending[same]
        rows[done] = (ends[same] - base) / (sign * sizes[done, None])
        pending = pending[~same]
        if pending.size == 0:
            return rows
    raise ShootingError("the flange contacts change within a difference step both ways "
                        "(the orbit grazes a flange)")


def map_jacobian(run: HalfPeriod, p: np.ndarray, period: float, scale: np.ndarray,
                 speed_scale: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Derivatives of H at the run's start, scaled (state k in units of ``scale[k]``, speed in
    ``speed_scale``): (∂H/∂x₀ 42 × 42, ∂H/∂T per unit of T 42, ∂H/∂V 42).

    The 42 state columns are one ``replay_batch`` (same p, same logged Jacobians); the speed
    column changes p and so its Jacobians, and is a replay of its own."""
    ends, same = _replayed_ends(run, run.start[None, :], p, period)
    if not same[0]:
        raise ShootingError("the replay of the nominal run changed its flange contacts")
    base = ends[0]
    steps = DIFFERENCE_STEP * scale
    rows = _differences(run, p, period, base, np.diag(steps), np.zeros_like(p), steps)
    states = np.array([run.closing(row) for row in rows]).T * scale
    delta_v = DIFFERENCE_STEP * speed_scale
    params_step = np.zeros_like(p)
    params_step[P.SPEED] = delta_v
    row = _differences(run, p, period, base, np.zeros((1, S.N_STATES)), params_step,
                       np.array([delta_v]))[0]
    speed = run.closing(row) * speed_scale
    return states / scale[:, None], period_rate(run, p) / scale, speed / scale


def period_rate(run: HalfPeriod, p: np.ndarray) -> np.ndarray:
    """∂H/∂T per unit of T (SI): R f(x(T/2))/2 for the half-period map, f(x(T)) for the
    full-period one (exact: the run's end moves along the flow)."""
    rate: np.ndarray = duration(1.0, run.symmetric) * run.closing(
        model.derivatives(run.end, p, run.end_mode))
    return rate


CLUSTER = 0.05
"""Eigenvalues of ∂H/∂x₀ this close to the trivial one form a cluster with it (near a fold
or the Hopf point a second multiplier approaches 1)."""


def floquet_multipliers(states_jacobian: np.ndarray, flow: np.ndarray, symmetric: bool = True
                        ) -> tuple[np.ndarray, float]:
    """Floquet multipliers of the full orbit from ∂H/∂x₀ (scaled) and the scaled flow
    direction ẋ(0): (non-trivial multipliers μ = λ(∂H/∂x₀)² — or λ for the full-period map
    (not ``symmetric``) — by decreasing modulus, the trivial multiplier).

    The trivial eigenvalue of ∂H/∂x₀ is 1 with eigenvector ẋ(0). It is measured by the
    Rayleigh quotient ẋ·(∂H/∂x₀ ẋ)/ẋ·ẋ, which is well conditioned; the eigenvalue whose
    eigenvector is most nearly parallel to ẋ(0) is removed from the spectrum. Near a fold or
    the Hopf point a second eigenvalue λ₂ approaches 1 and the pair is ill conditioned
    (errors ∝ √ε of the matrix error ε), but its sum is not: λ₂ is taken as λ₁ + λ₂ − 1.
    """
    values, vectors = np.linalg.eig(states_jacobian)
    direction = flow / np.linalg.norm(flow)
    rayleigh = float(direction @ states_jacobian @ direction)
    alignment = np.abs(direction @ vectors) / np.linalg.norm(vectors, axis=0)
    trivial = int(np.argmax(alignment))
    others = np.delete(values, trivial)
    near = np.flatnonzero(np.abs(others - values[trivial]) < CLUSTER)
    if near.size == 1:
        others[near[0]] = (others[near[0]] + values[trivial] - 1.0).real
    power = 2 if symmetric else 1
    multipliers = others ** power
    order = np.argsort(-np.abs(multipliers))
    return multipliers[order], rayleigh ** power
