"""Compiled stiff integrator of the wagon model with flange-contact events.

Method: ROS34PW2, the 4-stage, order-3 L-stable Rosenbrock-W method of Rang & Angermann
(BIT 45, 2005, 761-787) with its embedded order-2 solution for step-size control:

    (I − hγJ) k_i = h f(x + Σ_{j<i} α_ij k_j) + h J Σ_{j<i} γ_ij k_j,   i = 1..4
    x_{n+1} = x + Σ b_i k_i,   error = Σ (b_i − b̂_i) k_i.

A W-method keeps order 3 for *any* matrix J; J only has to carry the stiff part of the model
for stability. That part is linear and fixed by the contact modes: the bolster-carbody yaw
damper C_Sψ/I_BZ ≈ 9e4 1/s and the tread-contact rails K_R/C_R = 1e3 1/s. J is therefore the
finite-difference Jacobian of the start state, and after a contact transition of wheelset i
only its six columns (y, ψ, ẏ, ψ̇ of the wheelset, its two rails) are recomputed.

Events (the paper's contact transitions, Sections 3.4, 3.6): after each accepted step the
margins of ``model.contact_margins`` are compared with those at the step start; a margin that
goes from positive to zero or below locates its root on the cubic Hermite interpolant of the
step (Illinois regula falsi on that wheelset's margin). The earliest root ends the step there:
the contact mode of that wheel switches (onset → tread + flange, release → tread) and
integration continues; a climb stops the run. Output samples are taken from the same
interpolant, so the whole run is one compiled call without per-step Python.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from solver.nonlinear import dense, model
from solver.nonlinear import states as S

GAMMA = 0.435866521508459
ALPHA = np.array([
    [0.0, 0.0, 0.0],
    [0.87173304301691801, 0.0, 0.0],
    [0.84457060015369423, -0.11299064236484185, 0.0],
    [0.0, 0.0, 1.0],
])
GAMMA_OFF = np.array([
    [0.0, 0.0, 0.0],
    [-0.87173304301691801, 0.0, 0.0],
    [-0.90338057013044082, 0.054180672388095326, 0.0],
    [0.24212380706095346, -1.2232505839045147, 0.54526025533510214],
])
WEIGHTS = np.array([0.24212380706095346, -1.2232505839045147, 1.5452602553351020,
                    0.435866521508459])
EMBEDDED = np.array([0.37810903145819369, -0.096042292212423178, 0.5, 0.2179332607542295])

SAFETY = 0.9
MIN_FACTOR = 0.2
MAX_FACTOR = 5.0
HOLD_FACTOR = 1.2
"""A proposed growth of the step below this keeps the step, and with it the LU factors."""
FIRST_STEP = 1e-5
"""s: the controller grows it by up to 5× per step."""
MIN_STEP = 1e-12
"""s: a step below this ends the run as failed (the model cannot be integrated there)."""
ROOT_TOLERANCE = 1e-12
"""s: event times are located to this width."""
ROOT_TOLERANCE_REPLAY = 1e-16
"""s: the same in ``replay``, whose finite differences (perturbations ≈1e-9 of the state)
must not see the root finder's bracket."""
JACOBIAN_STEP = 1e-9
"""Finite-difference step of J, SI unit of each state."""
JACOBIAN_REFRESH = 20
"""Accepted steps between refreshes of the contact blocks of J (creep damping and load
scaling move with the state; with J frozen at the start the steps are ≈5× shorter)."""

FINISHED, CLIMBED, STEP_TOO_SMALL, TOO_MANY_EVENTS, NOT_FINITE = 0, 1, -1, -2, -3
LOG_FULL, EVENTS_CHANGED = -4, -5
STATUS_MESSAGES = {
    STEP_TOO_SMALL: "step size fell below 1e-12 s",
    TOO_MANY_EVENTS: "more contact transitions than the event buffer holds",
    NOT_FINITE: "the right-hand side is not finite at the start state",
    LOG_FULL: "more steps than the step log holds",
    EVENTS_CHANGED: "the contact transitions differ from the logged run's",
}


@njit(cache=True)
def _add_contact_blocks(jac, x, p, mode, wheelsets, sign):
    """jac += sign × ∂(contact rates)/∂(contact states) of each wheelset in ``wheelsets``."""
    for i in wheelsets:
        block = model.contact_jacobian(x, p, mode, i, JACOBIAN_STEP)
        rows, columns = model.contact_rows(i), model.contact_columns(i)
        for r in range(4):
            for c in range(6):
                jac[rows[r], columns[c]] += sign * block[r, c]


@njit(cache=True)
def _refreshed(base, x, p, mode):
    """J = the contact-independent part ``base`` + every wheelset's contact block at x."""
    jac = base.copy()
    _add_contact_blocks(jac, x, p, mode, np.arange(S.N_WHEELSETS), 1.0)
    return jac


@njit(cache=True)
def _hermite(x0, f0, x1, f1, h, theta):
    """Cubic Hermite interpolant of a step at fraction ``theta`` (third order, like the step)."""
    t2 = theta * theta
    t3 = t2 * theta
    return ((2.0 * t3 - 3.0 * t2 + 1.0) * x0 + (t3 - 2.0 * t2 + theta) * h * f0
            + (-2.0 * t3 + 3.0 * t2) * x1 + (t3 - t2) * h * f1)


@njit(cache=True)
def _locate(x0, f0, x1, f1, h, p, mode, wheel, kind, g0, g1, tolerance):
    """Fraction θ ∈ (0, 1] of the step where margin ``kind`` of ``wheel`` reaches zero
    (Illinois regula falsi on the interpolant to a bracket of ``tolerance`` s; g0 > 0 ≥ g1)."""
    lo, hi, g_lo, g_hi = 0.0, 1.0, g0, g1
    side = 0
    while (hi - lo) * h > tolerance:
        theta = (lo * g_hi - hi * g_lo) / (g_hi - g_lo)
        if not (lo < theta < hi):
            theta = 0.5 * (lo + hi)
        g = model.wheel_margin(_hermite(x0, f0, x1, f1, h, theta), p, mode, wheel, kind)
        if g > 0.0:
            lo, g_lo = theta, g
            if side == -1:
                g_hi *= 0.5
            side = -1
        else:
            hi, g_hi = theta, g
            if side == 1:
                g_lo *= 0.5
            side = 1
        if g == 0.0:
            return theta
    return hi


@njit(cache=True)
def _error_norm(error, x0, x1, rtol, atol):
    total = 0.0
    for k in range(error.size):
        scale = atol + rtol * max(abs(x0[k]), abs(x1[k]))
        total += (error[k] / scale) ** 2
    return np.sqrt(total / error.size)


@njit(cache=True)
def _iteration_matrix(jac, h):
    """LU factors of I − hγJ reduced to the velocities and rails.

    The coordinate rows of J are q̇ = v exactly, so with c = hγ the stage equation
    (I − cJ) k = r gives k_q = r_q + c k_v, and the rest is the 25 × 25 system
    [[I − cB − c²A, −cC], [−c(E + cD), I − cF]] [k_v; k_r] = [r_v + cA r_q; r_r + cD r_q]
    with J = [[0, I, 0], [A, B, C], [D, E, F]] (rows and columns q, v, rails).
    """
    nq = S.N_COORDINATES
    c = h * GAMMA
    m = jac.shape[0] - nq
    w = np.empty((m, m))
    for row in range(m):
        for col in range(m):
            w[row, col] = -c * jac[nq + row, nq + col]
            if col < nq:
                w[row, col] -= c * c * jac[nq + row, col]
        w[row, row] += 1.0
    order = dense.lu_factor(w)
    return w, order


@njit(cache=True)
def _solve_stage(lu, order, jac, h, r):
    """k with (I − hγJ) k = r from the factors of ``_iteration_matrix``."""
    nq = S.N_COORDINATES
    c = h * GAMMA
    n = r.size
    reduced = r[nq:].copy()
    for row in range(n - nq):
        total = 0.0
        for col in range(nq):
            total += jac[nq + row, col] * r[col]
        reduced[row] += c * total
    k = np.empty(n)
    dense.lu_solve(lu, order, reduced, k[nq:])
    for row in range(nq):
        k[row] = r[row] + c * k[nq + row]
    return k


@njit(cache=True)
def stage_point(x, k, i):
    """x + Σ_{j<i} α_ij k_j: where stage i of ROS34PW2 evaluates the derivatives."""
    shifted = x.copy()
    for j in range(i):
        shifted += ALPHA[i, j] * k[j]
    return shifted


@njit(cache=True)
def stage_coupling(k, i):
    """Σ_{j<i} γ_ij k_j: the earlier stages' share of stage i's right-hand side."""
    coupling = np.zeros(k.shape[1])
    for j in range(i):
        coupling += GAMMA_OFF[i, j] * k[j]
    return coupling


@njit(cache=True)
def combine_stages(x, k):
    """x_{n+1} = x + Σ b_i k_i and the error estimate Σ (b_i − b̂_i) k_i of ROS34PW2."""
    x_new = x.copy()
    error = np.zeros(x.size)
    for i in range(4):
        x_new += WEIGHTS[i] * k[i]
        error += (WEIGHTS[i] - EMBEDDED[i]) * k[i]
    return x_new, error


@njit(cache=True)
def _rosenbrock_step(x, f, h, jac, lu, order, p, mode):
    """One ROS34PW2 step from (x, f = f(x)) with the factors of ``_iteration_matrix``;
    returns (x_{n+1}, error estimate). Stage 1 has no coupling (J·0 = 0 is not formed)."""
    k = np.zeros((4, x.size))
    k[0] = _solve_stage(lu, order, jac, h, h * f)
    for i in range(1, 4):
        stage_f = model.derivatives(stage_point(x, k, i), p, mode)
        k[i] = _solve_stage(lu, order, jac, h, h * stage_f + h * (jac @ stage_coupling(k, i)))
    return combine_stages(x, k)


@njit(cache=True)
def _first_crossing(g_old, g_new, x0, f0, x1, f1, h, p, mode, tolerance):
    """Earliest event of the step: (θ, wheel, kind) or (2.0, -1, -1) when none."""
    best_theta, best_wheel, best_kind = 2.0, -1, -1
    for kind in range(3):
        for wheel in range(S.N_RAILS):
            if g_old[kind, wheel] > 0.0 and g_new[kind, wheel] <= 0.0:
                theta = _locate(x0, f0, x1, f1, h, p, mode, wheel, kind,
                                g_old[kind, wheel], g_new[kind, wheel], tolerance)
                if theta < best_theta:
                    best_theta, best_wheel, best_kind = theta, wheel, kind
    return best_theta, best_wheel, best_kind


@njit(cache=True)
def integrate(x0, mode0, p, duration, sample_times, rtol, atol, max_step, max_events):
    """Integrate the wagon from ``x0`` in contact modes ``mode0`` for ``duration`` s.

    Returns (samples [len(sample_times) × 42], number of samples written, event times, event
    wheels (2 i + k), event kinds (``model.ONSET``, ``RELEASE``, ``CLIMB``), number of events,
    final state, final modes, status (FINISHED, CLIMBED or a negative failure code), final time,
    number of accepted steps, number of rejected steps).
    """
    return integrate_logged(x0, mode0, p, duration, sample_times, rtol, atol, max_step,
                            max_events, np.empty((0, 3)), np.empty((0, x0.size)))[:12]


@njit(cache=True)
def _log_step(step_log, n_logged, h, event, refreshes):
    """Row ``n_logged`` of the step log: step size, event code (wheel + 8 kind, or -1) and the
    number of Jacobian refreshes after the step; returns False when the log is full."""
    if n_logged == step_log.shape[0]:
        return False
    step_log[n_logged, 0], step_log[n_logged, 1], step_log[n_logged, 2] = h, event, refreshes
    return True


@njit(cache=True)
def integrate_logged(x0, mode0, p, duration, sample_times, rtol, atol, max_step, max_events,
                     step_log, refresh_log):
    """``integrate``, and when ``step_log`` has rows, a record of the accepted steps for
    ``replay``: per step its size, event code and number of Jacobian refreshes after it
    (``step_log``, rows × 3), and the state of each Jacobian evaluation (``refresh_log``;
    row 0 the start). Returns ``integrate``'s tuple + (steps logged, refreshes logged); a full
    log ends the run with LOG_FULL.
    """
    logging = step_log.shape[0] > 0
    n = x0.size
    mode = mode0.copy()
    x = x0.copy()
    samples = np.zeros((sample_times.size, n))
    event_times = np.zeros(max_events)
    event_wheels = np.zeros(max_events, dtype=np.int64)
    event_kinds = np.zeros(max_events, dtype=np.int64)
    n_samples, n_events, accepted, rejected, n_refreshes = 0, 0, 0, 0, 0
    t = 0.0
    while n_samples < sample_times.size and sample_times[n_samples] <= t:
        samples[n_samples] = x
        n_samples += 1
    f, g = model.derivatives_and_margins(x, p, mode)
    if not np.all(np.isfinite(f)):
        return (samples, n_samples, event_times, event_wheels, event_kinds, n_events, x, mode,
                NOT_FINITE, t, accepted, rejected, 0, 0)
    jac = model.jacobian(x, p, mode, JACOBIAN_STEP)
    base = jac.copy()
    _add_contact_blocks(base, x, p, mode, np.arange(S.N_WHEELSETS), -1.0)
    if logging:
        refresh_log[0] = x
        n_refreshes = 1
    since_refresh = 0
    h = min(FIRST_STEP, max_step)
    factored_h = -1.0
    status = FINISHED
    while t < duration:
        h = min(h, max_step, duration - t)
        last = h == duration - t
        if h < MIN_STEP:
            status = STEP_TOO_SMALL
            break
        if h != factored_h:
            lu, order = _iteration_matrix(jac, h)
            factored_h = h
        x_new, error = _rosenbrock_step(x, f, h, jac, lu, order, p, mode)
        norm = _error_norm(error, x, x_new, rtol, atol)
        if not np.isfinite(norm) or norm > 1.0:
            rejected += 1
            factor = MIN_FACTOR if not np.isfinite(norm) else max(
                MIN_FACTOR, SAFETY * norm ** (-1.0 / 3.0))
            h *= factor
            continue
        f_new, g_new = model.derivatives_and_margins(x_new, p, mode)
        theta, wheel, kind = _first_crossing(g, g_new, x, f, x_new, f_new, h, p, mode,
                                             ROOT_TOLERANCE)
        t_new = t + theta * h if wheel >= 0 else (duration if last else t + h)
        while n_samples < sample_times.size and sample_times[n_samples] <= t_new:
            theta_sample = (sample_times[n_samples] - t) / h
            samples[n_samples] = _hermite(x, f, x_new, f_new, h, theta_sample)
            n_samples += 1
        if wheel >= 0:
            x_new = _hermite(x, f, x_new, f_new, h, theta)
        step_h = h
        accepted += 1
        t, x = t_new, x_new
        factor = MAX_FACTOR if norm == 0.0 else min(MAX_FACTOR, SAFETY * norm ** (-1.0 / 3.0))
        since_refresh += 1
        refreshes = 0
        if since_refresh == JACOBIAN_REFRESH:
            jac, since_refresh, factored_h = _refreshed(base, x, p, mode), 0, -1.0
            refreshes = 1
        if wheel >= 0 and kind != model.CLIMB:
            refreshes += 1
        if logging:
            if n_refreshes + refreshes > refresh_log.shape[0] or not _log_step(
                    step_log, accepted - 1, step_h, wheel + 8 * kind if wheel >= 0 else -1,
                    refreshes):
                status = LOG_FULL
                break
            for _ in range(refreshes):
                refresh_log[n_refreshes] = x
                n_refreshes += 1
        if wheel < 0:
            f, g = f_new, g_new
            if not 1.0 <= factor <= HOLD_FACTOR:
                h *= factor
            continue
        if n_events == max_events:
            status = TOO_MANY_EVENTS
            break
        event_times[n_events], event_wheels[n_events], event_kinds[n_events] = t, wheel, kind
        n_events += 1
        if kind == model.CLIMB:
            status = CLIMBED
            break
        mode[wheel] = 1 if kind == model.ONSET else 0
        jac, since_refresh, factored_h = _refreshed(base, x, p, mode), 0, -1.0
        f, g = model.derivatives_and_margins(x, p, mode)
    return (samples, n_samples, event_times, event_wheels, event_kinds, n_events, x, mode,
            status, t, accepted, rejected, accepted if logging else 0, n_refreshes)


@njit(cache=True)
def _switch(mode, code):
    """Apply a logged event code (wheel + 8 kind) to the contact modes."""
    wheel, kind = code % 8, code // 8
    mode[wheel] = 1 if kind == model.ONSET else 0


@njit(cache=True)
def _replayed_step(x, f, g, h, jac, lu, order, p, mode, code):
    """One logged step of a replayed start: (x, f, g, time advanced, same event as the log).
    After an event x is the state at the event and f, g are stale (the modes switch)."""
    x_new, _ = _rosenbrock_step(x, f, h, jac, lu, order, p, mode)
    f_new, g_new = model.derivatives_and_margins(x_new, p, mode)
    theta, wheel, kind = _first_crossing(g, g_new, x, f, x_new, f_new, h, p, mode,
                                         ROOT_TOLERANCE_REPLAY)
    if (wheel + 8 * kind if wheel >= 0 else -1) != code:
        return x, f, g, 0.0, False
    if wheel >= 0:
        return _hermite(x, f, x_new, f_new, h, theta), f, g, theta * h, True
    return x_new, f_new, g_new, h, True


@njit(cache=True)
def replay_batch(starts, mode0, p, duration, step_log, n_steps, refresh_log):
    """``replay`` of each row of ``starts`` (n × 42), all in lockstep on the logged grid.

    The Jacobians J (at the logged states, in the logged modes) and the LU factors of
    I − hγJ for each step size are those of the logged event sequence, the same for every
    start that keeps it: they are evaluated once per refresh and once per distinct h, not once
    per start. A start whose events differ from the log is stopped (EVENTS_CHANGED) and its
    row is not advanced further; the starts that keep the log's events have had exactly the
    Jacobians and factors a lone ``replay`` computes. The last step ends each start at
    ``duration`` (its own h, since its event instants are its own). Returns (final states,
    final modes of the logged sequence, status per start).
    """
    n = starts.shape[0]
    xs = starts.copy()
    fs = np.empty_like(starts)
    gs = np.empty((n, 3, S.N_RAILS))
    times = np.zeros(n)
    status = np.full(n, FINISHED, dtype=np.int64)
    mode = mode0.copy()
    for j in range(n):
        fs[j], gs[j] = model.derivatives_and_margins(xs[j], p, mode)
        if not np.all(np.isfinite(fs[j])):
            status[j] = NOT_FINITE
    jac = model.jacobian(refresh_log[0], p, mode, JACOBIAN_STEP)
    base = jac.copy()
    _add_contact_blocks(base, refresh_log[0], p, mode, np.arange(S.N_WHEELSETS), -1.0)
    used = 1
    factored_h = -1.0
    for k in range(n_steps):
        code = int(step_log[k, 1])
        for j in range(n):
            if status[j] != FINISHED:
                continue
            h = step_log[k, 0] if k < n_steps - 1 else duration - times[j]
            if h <= 0.0:
                status[j] = EVENTS_CHANGED
                continue
            if h != factored_h:
                lu, order = _iteration_matrix(jac, h)
                factored_h = h
            xs[j], fs[j], gs[j], advanced, same = _replayed_step(
                xs[j], fs[j], gs[j], h, jac, lu, order, p, mode, code)
            times[j] += advanced
            if not same:
                status[j] = EVENTS_CHANGED
        if code >= 0:
            _switch(mode, code)
        refreshes = int(step_log[k, 2])
        if refreshes:
            used += refreshes
            jac, factored_h = _refreshed(base, refresh_log[used - 1], p, mode), -1.0
        if code >= 0:
            for j in range(n):
                if status[j] == FINISHED:
                    fs[j], gs[j] = model.derivatives_and_margins(xs[j], p, mode)
    return xs, mode, status


@njit(cache=True)
def replay(x0, mode0, p, duration, step_log, n_steps, refresh_log):
    """Integrate from ``x0`` with the steps of a logged run (``integrate_logged``) instead of
    step-size control: the same step sizes, the same Jacobians J (evaluated at the logged
    states, in the current modes) and the same events in the same order; only the event
    instants are located anew (to ROOT_TOLERANCE_REPLAY), and the last step ends at
    ``duration``. For starts near the logged one this map is smooth in ``x0`` and ``p``: its
    finite differences are the derivatives of one fixed discretisation (internal numerical
    differentiation, Bock 1981), free of the step-control noise that differences of two
    adaptive runs carry. Returns (final state, final modes, status): FINISHED, or
    EVENTS_CHANGED when the events differ from the log (a grazing contact), NOT_FINITE.
    ``replay_batch`` of the one start.
    """
    ends, mode, status = replay_batch(x0.reshape(1, -1), mode0, p, duration, step_log,
                                      n_steps, refresh_log)
    return ends[0], mode, status[0]
