"""Compiled stiff integrator of an assembled vehicle's nonlinear model (issue 25).

The same method as the wagon's (``solver.nonlinear.integrator``: ROS34PW2, the 4-stage,
order-3 L-stable Rosenbrock-W method of Rang & Angermann, BIT 45, 2005, with its embedded
order-2 solution for step-size control and its tableau), without contact events: the flange
of ``solver.assembly.nonlinear_kernel`` is a stiff spring, not a change of contact mode.
J is the kernel's Jacobian (suspension exact, contact by central differences), refreshed
every ``JACOBIAN_REFRESH`` accepted steps; a W-method keeps its order for any J. Samples
come from the cubic Hermite interpolant of each step, so a run is one compiled call.
``integrate_logged`` records the accepted steps and the states of the Jacobian refreshes,
and ``replay_batch`` integrates other starts on that grid (the wagon's ``integrator.replay``
without events): the smooth map the periodic-orbit shooting of
``solver.assembly.orbits`` differentiates.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from solver.assembly import nonlinear_kernel as kernel
from solver.nonlinear import dense
from solver.nonlinear.integrator import (
    FIRST_STEP,
    GAMMA,
    HOLD_FACTOR,
    JACOBIAN_STEP,
    MAX_FACTOR,
    MIN_FACTOR,
    MIN_STEP,
    SAFETY,
    _error_norm,
    _hermite,
    combine_stages,
    stage_coupling,
    stage_point,
)

JACOBIAN_REFRESH = 10
"""Accepted steps between refreshes of J (the creep damping moves with saturation)."""
FINISHED, STEP_TOO_SMALL, NOT_FINITE, LOG_FULL, GRID_SHORT = 0, -1, -3, -4, -6
STATUS_MESSAGES = {
    STEP_TOO_SMALL: "step size fell below 1e-12 s",
    NOT_FINITE: "the right-hand side is not finite",
    LOG_FULL: "more steps than the step log holds",
    GRID_SHORT: "the duration ends before the logged steps do",
}


@njit(cache=True)
def _iteration_matrix(jac, h, n):
    """LU factors of I − hγJ reduced to the states after the n coordinates q: with
    w = (v, z) (z the kernel's sliders, often none), J = [[0, (I 0)], [A, B]] and c = hγ
    the stage (I − cJ) k = r gives k_q = r_q + c k_v and (I − cB − c²(A 0)) k_w =
    r_w + cA r_q."""
    size = jac.shape[0] - n
    c = h * GAMMA
    w = np.empty((size, size))
    for row in range(size):
        for col in range(size):
            w[row, col] = -c * jac[n + row, n + col]
            if col < n:
                w[row, col] -= c * c * jac[n + row, col]
        w[row, row] += 1.0
    order = dense.lu_factor(w)
    return w, order


@njit(cache=True)
def _solve_stage(lu, order, jac, h, r, n):
    """k with (I − hγJ) k = r from the factors of ``_iteration_matrix``."""
    c = h * GAMMA
    reduced = r[n:].copy()
    for row in range(reduced.size):
        total = 0.0
        for col in range(n):
            total += jac[n + row, col] * r[col]
        reduced[row] += c * total
    k = np.empty(r.size)
    dense.lu_solve(lu, order, reduced, k[n:])
    k[:n] = r[:n] + c * k[n:2 * n]
    return k


@njit(cache=True)
def _step(x, f, h, jac, lu, order, inverse_mass, stiffness, damping, wheelsets, elements, g, p):
    """One ROS34PW2 step from (x, f = f(x)); returns (x_{n+1}, error estimate). The stage
    sums are the wagon integrator's (``solver.nonlinear.integrator``)."""
    k = np.zeros((4, x.size))
    for i in range(4):
        stage_f = f if i == 0 else kernel.derivatives(
            stage_point(x, k, i), inverse_mass, stiffness, damping, wheelsets, elements, g, p)
        coupling = stage_coupling(k, i)
        k[i] = _solve_stage(lu, order, jac, h, h * stage_f + h * (jac @ coupling),
                            stiffness.shape[0])
    return combine_stages(x, k)


@njit(cache=True)
def integrate(x0, inverse_mass, stiffness, damping, wheelsets, elements, g, p, duration,
              sample_times, rtol, atol, max_step):
    """Integrate from ``x0`` for ``duration`` s, sampling at ``sample_times`` (increasing,
    within [0, duration]). Returns (samples [len(sample_times) × 2n], samples written,
    final state, status FINISHED or a negative failure code, final time, accepted steps,
    rejected steps)."""
    return integrate_logged(x0, inverse_mass, stiffness, damping, wheelsets, elements, g, p,
                            duration, sample_times, rtol, atol, max_step, np.empty((0, 2)),
                            np.empty((0, x0.size)))[:7]


@njit(cache=True)
def integrate_logged(x0, inverse_mass, stiffness, damping, wheelsets, elements, g, p, duration,
                     sample_times, rtol, atol, max_step, step_log, refresh_log):
    """``integrate``, and when ``step_log`` has rows, a record of the accepted steps for
    ``replay_batch``: per step its size and whether J was refreshed after it (``step_log``,
    rows × 2), and the state of each Jacobian evaluation (``refresh_log``; row 0 the start).
    Returns ``integrate``'s tuple + (steps logged, refreshes logged); a full log ends the run
    with LOG_FULL."""
    logging = step_log.shape[0] > 0
    x = x0.copy()
    samples = np.zeros((sample_times.size, x.size))
    f = kernel.derivatives(x, inverse_mass, stiffness, damping, wheelsets, elements, g, p)
    if not np.all(np.isfinite(f)):
        return samples, 0, x, NOT_FINITE, 0.0, 0, 0, 0, 0
    jac = kernel.jacobian(x, inverse_mass, stiffness, damping, wheelsets, elements, g, p,
                          JACOBIAN_STEP)
    n_refreshes = 0
    if logging:
        refresh_log[0] = x
        n_refreshes = 1
    t, h = 0.0, min(FIRST_STEP, max_step)
    lu, order = _iteration_matrix(jac, h, stiffness.shape[0])
    n_samples, accepted, rejected, since_refresh = 0, 0, 0, 0
    while n_samples < sample_times.size and sample_times[n_samples] <= 0.0:
        samples[n_samples] = x
        n_samples += 1
    while t < duration:
        if h < MIN_STEP:
            return (samples, n_samples, x, STEP_TOO_SMALL, t, accepted, rejected,
                    accepted if logging else 0, n_refreshes)
        step = min(h, duration - t)
        if step != h:
            lu, order = _iteration_matrix(jac, step, stiffness.shape[0])
        x_new, error = _step(x, f, step, jac, lu, order, inverse_mass, stiffness,
                             damping, wheelsets, elements, g, p)
        norm = _error_norm(error, x, x_new, rtol, atol)
        if not np.isfinite(norm):
            norm = 1e10
        factor = min(MAX_FACTOR, max(MIN_FACTOR, SAFETY * norm ** (-1.0 / 3.0)))
        if norm > 1.0:
            rejected += 1
            h = step * factor
            lu, order = _iteration_matrix(jac, h, stiffness.shape[0])
            continue
        f_new = kernel.derivatives(x_new, inverse_mass, stiffness, damping, wheelsets, elements,
                                   g, p)
        while n_samples < sample_times.size and sample_times[n_samples] <= t + step:
            theta = (sample_times[n_samples] - t) / step
            samples[n_samples] = _hermite(x, f, x_new, f_new, step, theta)
            n_samples += 1
        t += step
        x, f = x_new, f_new
        accepted += 1
        since_refresh += 1
        refresh = since_refresh >= JACOBIAN_REFRESH
        if logging:
            if accepted > step_log.shape[0] or (refresh and n_refreshes
                                                == refresh_log.shape[0]):
                return (samples, n_samples, x, LOG_FULL, t, accepted, rejected,
                        accepted - 1, n_refreshes)
            step_log[accepted - 1, 0] = step
            step_log[accepted - 1, 1] = 1.0 if refresh else 0.0
            if refresh:
                refresh_log[n_refreshes] = x
                n_refreshes += 1
        if refresh:
            jac = kernel.jacobian(x, inverse_mass, stiffness, damping, wheelsets, elements, g, p,
                                  JACOBIAN_STEP)
            since_refresh = 0
        proposed = min(step * factor, max_step)
        if refresh or proposed > HOLD_FACTOR * step or proposed < step:
            h = proposed
            lu, order = _iteration_matrix(jac, h, stiffness.shape[0])
        else:
            h = step
    return (samples, n_samples, x, FINISHED, t, accepted, rejected,
            accepted if logging else 0, n_refreshes)


@njit(cache=True)
def replay_batch(starts, inverse_mass, stiffness, damping, wheelsets, elements, g, p, duration,
                 step_log, n_steps, refresh_log):
    """Integrate from each row of ``starts`` with the steps of a logged run
    (``integrate_logged``) instead of step-size control: the same step sizes and the same
    Jacobians J (at the logged states, with this ``p``), the last step ending at
    ``duration``. Near the logged start this map is smooth in the start and in ``p``, so its
    finite differences are the derivatives of one fixed discretisation (internal numerical
    differentiation, Bock 1981) without step-control noise; the starts share every J and LU
    factor. Returns (final states, status per start: FINISHED, NOT_FINITE, or GRID_SHORT
    when ``duration`` ends before the logged steps but the last)."""
    n = starts.shape[0]
    xs = starts.copy()
    status = np.full(n, FINISHED, dtype=np.int64)
    elapsed = 0.0
    for k in range(n_steps - 1):
        elapsed += step_log[k, 0]
    last = duration - elapsed
    if last <= 0.0:
        status[:] = GRID_SHORT
        return xs, status
    jac = kernel.jacobian(refresh_log[0], inverse_mass, stiffness, damping, wheelsets,
                          elements, g, p, JACOBIAN_STEP)
    used = 1
    factored_h = -1.0
    lu, order = _iteration_matrix(jac, 1.0, stiffness.shape[0])
    for k in range(n_steps):
        h = step_log[k, 0] if k < n_steps - 1 else last
        if h != factored_h:
            lu, order = _iteration_matrix(jac, h, stiffness.shape[0])
            factored_h = h
        for j in range(n):
            if status[j] != FINISHED:
                continue
            f = kernel.derivatives(xs[j], inverse_mass, stiffness, damping, wheelsets,
                                   elements, g, p)
            if not np.all(np.isfinite(f)):
                status[j] = NOT_FINITE
                continue
            xs[j] = _step(xs[j], f, h, jac, lu, order, inverse_mass, stiffness, damping,
                          wheelsets, elements, g, p)[0]
        if step_log[k, 1] > 0.0:
            jac = kernel.jacobian(refresh_log[used], inverse_mass, stiffness, damping,
                                  wheelsets, elements, g, p, JACOBIAN_STEP)
            used += 1
            factored_h = -1.0
    return xs, status
