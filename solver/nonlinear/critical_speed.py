"""Nonlinear critical speed of the wagon: the fold of the hunting branch, by continuation
(default) or by ramping the speed down along the limit cycle (``method="ramp"``).

``method="continuation"``: ``solver.nonlinear.continuation.bifurcation_diagram`` follows the
periodic orbits from the Hopf point and returns the lowest speed of a stable orbit — the
fold (saddle-node) where the branch turns up into stable orbits — or the Hopf point if that
is lower. Deterministic: no run length or persistence threshold enters.

``method="ramp"`` (speed ramp-down in steps, a numerical continuation of the stable hunting cycle):
1. at ``speed_start`` the wagon is released from its linear hunting mode shape (least-damped
   eigenvector) scaled so that the largest wheelset excursion is 0.9 y_FC, and run in
   ``duration``-second pieces until it hunts on a limit cycle (the start speed is above the
   linear critical speed, where the centred state is unstable, so it must);
2. the speed is lowered in steps of ``speed_step``; each run starts from the final state and
   contact modes of the previous one and lasts ``duration`` s;
3. when the cycle no longer persists (amplitude below 1 % of y_FC, or shrinking by more than
   5 % from the first to the second half of the run), the interval between the last persisting
   and the first decaying speed is bisected down to ``tolerance``, always starting from the
   last persisting cycle.
Above the linear critical speed the centred state is unstable, so the motion cannot die out:
a run there that leaves the flange cycle has jumped to a smaller cycle (the supercritical
branch of another mode, e.g. at K_PY = 1e6 N/m), and the ramp goes on from it.
The nonlinear critical speed is the lowest speed at which a cycle persists: the fold of the
stable branch of the bifurcation diagram, or the Hopf point if that branch reaches it.
"""

from __future__ import annotations

from typing import Literal, cast

import numpy as np

from solver.nonlinear import parameters as P
from solver.nonlinear import states as S
from solver.nonlinear.continuation import CRITICAL_SPEED_FOUND, bifurcation_diagram
from solver.nonlinear.limit_cycle import Oscillation
from solver.nonlinear.linear_model import linear_critical_speed
from solver.nonlinear.linearization import least_damped_mode, linearize
from solver.nonlinear.result import BranchPoint, NonlinearCriticalSpeed
from solver.nonlinear.simulation import SimulationResult, centred_state, simulate
from solver.spec.freight import FreightWagonSpec


def hunting_disturbance(spec: FreightWagonSpec, speed: float) -> np.ndarray:
    """Centred state plus the least-damped mode shape, largest wheelset excursion 0.9 y_FC."""
    a, _ = linearize(spec, speed)
    _, vector = least_damped_mode(a)
    shape = (vector / vector[np.argmax(np.abs(vector[S.WHEELSET_LATERAL:4]))]).real
    p = P.pack(spec, speed)
    scale = 0.9 * p[P.FLANGE_CLEARANCE] / np.max(np.abs(shape[:4]))
    result: np.ndarray = centred_state(p) + scale * shape
    return result


def _cycle(run: SimulationResult) -> Oscillation:
    """The run's oscillation; never None here (only a zero-length run has none)."""
    return cast(Oscillation, run.limit_cycle)


def settle_on_limit_cycle(
    spec: FreightWagonSpec, speed: float, chunk: float = 2.0, max_duration: float = 16.0
) -> tuple[SimulationResult, float]:
    """Run from ``hunting_disturbance`` in ``chunk``-second pieces until the leading wheelset
    is on a persisting cycle or ``max_duration`` s have passed. Above the Hopf point the
    first flange impacts can throw the wagon back near the centre, from where the hunting
    mode regrows at Re λ; hence the repeated pieces. Returns the last piece and the time run."""
    run = simulate(spec, speed, chunk, initial_state=hunting_disturbance(spec, speed),
                   window=0.5 * chunk)
    elapsed = chunk
    while not _cycle(run).persistent and not run.climbed and elapsed < max_duration:
        run = simulate(spec, speed, chunk, initial_state=run.final_state,
                       initial_mode=run.final_mode, window=0.5 * chunk)
        elapsed += chunk
    return run, elapsed


def _point(run: SimulationResult, persistent: bool) -> BranchPoint:
    cycle = _cycle(run)
    return BranchPoint(speed=run.speed, amplitude=cycle.amplitude, frequency=cycle.frequency,
                       persistent=persistent,
                       flange_contacts=sum(e.kind == "onset" for e in run.flange_events))


def critical_speed(
    spec: FreightWagonSpec,
    method: Literal["continuation", "ramp"] = "continuation",
    **ramp_options: float | None,
) -> NonlinearCriticalSpeed:
    """Nonlinear critical speed (m/s) of ``spec`` by ``method``; ``ramp_options`` are those
    of :func:`ramp_critical_speed` (used by the ramp, and by the continuation's fallback).

    When the continuation ends without reaching a stable orbit (``bifurcation.stopped``
    says why: e.g. at K_PX ≥ 1e7 N/m the symmetric branch zig-zags through flange grazings
    without restabilising, docs/validation.md), the result is the ramp's, with
    ``method="ramp"`` and the partial diagram attached: an unstable branch alone does not
    bound the critical speed."""
    # ramp_options are ramp_critical_speed's keyword arguments, passed through unchecked
    if method == "ramp":
        return ramp_critical_speed(spec, **ramp_options)  # type: ignore[arg-type]
    if method != "continuation":
        raise ValueError("method must be 'continuation' or 'ramp'")
    try:
        diagram = bifurcation_diagram(spec, stop_at_critical_speed=True, stability="folds")
    except ValueError:
        return NonlinearCriticalSpeed(critical_speed=None, linear_critical_speed=None,
                                      method="continuation")
    if not diagram.stopped.startswith(CRITICAL_SPEED_FOUND):
        ramp = ramp_critical_speed(spec, **ramp_options)  # type: ignore[arg-type]
        return ramp.model_copy(update={"fold_speed": diagram.fold_speed,
                                       "bifurcation": diagram})
    return NonlinearCriticalSpeed(
        critical_speed=diagram.critical_speed, linear_critical_speed=diagram.hopf_speed,
        method="continuation", fold_speed=diagram.fold_speed, bifurcation=diagram)


def ramp_critical_speed(
    spec: FreightWagonSpec,
    speed_start: float | None = None,
    speed_step: float = 2.5,
    tolerance: float = 0.25,
    duration: float = 8.0,
    settle: float = 16.0,
    speed_min: float = 5.0,
) -> NonlinearCriticalSpeed:
    """Nonlinear critical speed (m/s) and the stable branch of the bifurcation diagram by the
    speed ramp-down.

    ``speed_start`` defaults to 1.15 × the linear critical speed; at most ``settle`` s are run
    there (``settle_on_limit_cycle``) before the ramp-down. Next to the fold a cycle decays
    slowly, so short runs place the fold too low: for the preset 39.35, 39.51, 39.82, 39.94,
    40.02 m/s with ``duration`` 2, 4, 8, 16, 32 s (default 8 s).
    """
    linear = linear_critical_speed(spec).critical_speed
    start = speed_start or (1.15 * linear if linear else None)
    if start is None:
        return NonlinearCriticalSpeed(critical_speed=None, linear_critical_speed=linear)
    first, _ = settle_on_limit_cycle(spec, start, duration, settle)
    branch = [_point(first, _cycle(first).persistent)]
    if not _cycle(first).persistent:
        return NonlinearCriticalSpeed(critical_speed=None, linear_critical_speed=linear,
                                      branch=branch)
    last = first

    def holds(run: SimulationResult) -> bool:
        # linear is None only with an explicit speed_start on a linearly stable wagon
        return not run.climbed and (_cycle(run).persistent
                                    or run.speed > linear)  # type: ignore[operator]

    def step(speed: float) -> SimulationResult:
        run = simulate(spec, speed, duration, initial_state=last.final_state,
                       initial_mode=last.final_mode, window=0.5 * duration)
        branch.append(_point(run, holds(run)))
        return run

    upper, lower = start, None
    speed = start - speed_step
    while speed >= speed_min:
        run = step(speed)
        if not holds(run):
            lower = speed
            break
        upper, last = speed, run
        speed -= speed_step
    if lower is None:
        return NonlinearCriticalSpeed(critical_speed=upper, linear_critical_speed=linear,
                                      branch=branch)
    while upper - lower > tolerance:
        middle = 0.5 * (upper + lower)
        run = step(middle)
        if holds(run):
            upper, last = middle, run
        else:
            lower = middle
    branch.sort(key=lambda point: -point.speed)
    return NonlinearCriticalSpeed(critical_speed=upper, linear_critical_speed=linear,
                                  branch=branch)
