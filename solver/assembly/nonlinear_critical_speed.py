"""Nonlinear critical speed of an assembled vehicle by the speed ramp-down (issue 25).

The wagon's ramp (``solver.nonlinear.critical_speed``, steps 1-3 of its docstring) on a
``solver.assembly.nonlinear.NonlinearVehicle``: released at the start speed (default 1.15 ×
the linear critical speed of its assembled linear system) from the least-damped mode shape
with the largest wheelset excursion 0.9 y_fc, run in pieces until it hunts on a persisting
cycle, then ``ramp_down``: lower the speed in steps from the last cycle, bisect between the
last persisting and the first decaying speed. The result is the wagon's
``NonlinearCriticalSpeed`` (``method="ramp"``); its ``branch`` is the stable branch of the
bifurcation diagram (limit-cycle amplitude of the first wheelset against speed).
"""

from __future__ import annotations

import numpy as np

from solver.assembly.nonlinear import Array, NonlinearVehicle, simulate
from solver.nonlinear.critical_speed import ramp_down
from solver.nonlinear.options import DEFAULT_OPTIONS
from solver.nonlinear.result import NonlinearCriticalSpeed
from solver.nonlinear.simulation import SimulationResult
from solver.stability.critical_speed import scan

RELEASE_AMPLITUDE = 0.9
"""Largest wheelset excursion of the release, share of y_fc (as the wagon's)."""


def hunting_disturbance(vehicle: NonlinearVehicle, speed: float) -> Array:
    """The real part of the least-damped eigenvector at ``speed``, scaled so that the
    largest wheelset lateral excursion is 0.9 y_fc (state q, q')."""
    linear = vehicle.linear_system().state_matrices(np.array([speed]))[0]
    eigenvalues, vectors = np.linalg.eig(linear)
    vector = vectors[:, int(np.argmax(eigenvalues.real))]
    lateral = vector[vehicle.wheelsets[:, 0]]
    shape = (vector / lateral[np.argmax(np.abs(lateral))]).real
    scale = RELEASE_AMPLITUDE * vehicle.geometry.flange_clearance / np.abs(
        shape[vehicle.wheelsets[:, 0]]).max()
    result: Array = scale * shape
    return result


def settle_on_limit_cycle(vehicle: NonlinearVehicle, speed: float, chunk: float,
                          max_duration: float) -> SimulationResult:
    """Run from ``hunting_disturbance`` in ``chunk``-second pieces until the first wheelset
    is on a persisting cycle or ``max_duration`` s have passed; the last piece."""
    run = simulate(vehicle, speed, chunk, initial_state=hunting_disturbance(vehicle, speed),
                   window=0.5 * chunk)
    elapsed = chunk
    while not _persists(run) and elapsed < max_duration:
        run = simulate(vehicle, speed, chunk, initial_state=run.final_state,
                       window=0.5 * chunk)
        elapsed += chunk
    return run


def _persists(run: SimulationResult) -> bool:
    return run.limit_cycle is not None and run.limit_cycle.persistent


def ramp_critical_speed(
    vehicle: NonlinearVehicle,
    speed_start: float | None = DEFAULT_OPTIONS.speed_start,
    speed_step: float = DEFAULT_OPTIONS.speed_step,
    tolerance: float = DEFAULT_OPTIONS.tolerance,
    duration: float = DEFAULT_OPTIONS.duration,
    settle: float = DEFAULT_OPTIONS.settle,
    speed_min: float = DEFAULT_OPTIONS.speed_min,
) -> NonlinearCriticalSpeed:
    """Nonlinear critical speed (m/s) of ``vehicle`` by the ramp-down (module docstring);
    the options mean what they mean for the wagon's ``ramp_critical_speed``. Null when the
    vehicle is linearly stable up to 134 m/s and no ``speed_start`` is given, or when no
    cycle persists at the start speed."""
    linear = scan(vehicle.linear_system()).critical_speed
    top = speed_start or (1.15 * linear if linear else None)
    if top is None:
        return NonlinearCriticalSpeed(critical_speed=None, linear_critical_speed=linear,
                                      declined={"ramp": "linearly stable over the scan and "
                                                        "no speed_start: no speed to start "
                                                        "the ramp-down from"})
    first = settle_on_limit_cycle(vehicle, top, duration, settle)

    def run_from(last: SimulationResult, speed: float) -> SimulationResult:
        return simulate(vehicle, speed, duration, initial_state=last.final_state,
                        window=0.5 * duration)

    return ramp_down(first, _persists(first), first.hunting_kind, linear, run_from,
                     speed_step, tolerance, speed_min)
