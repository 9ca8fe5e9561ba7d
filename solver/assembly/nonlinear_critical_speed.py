"""Nonlinear critical speed of an assembled vehicle by the speed ramp-down (issue 25).

The wagon's ramp (``solver.nonlinear.critical_speed``, steps 1-3 of its docstring) on a
``solver.assembly.nonlinear.NonlinearVehicle``: released at the start speed (default 1.15 ×
the linear critical speed of its assembled linear system) from the least-damped mode shape
with the largest wheelset excursion 0.9 y_fc, run in pieces until it hunts on a persisting
cycle, then ``ramp_down``: lower the speed in steps from the last cycle, bisect between the
last persisting and the first decaying speed. The result is the wagon's
``NonlinearCriticalSpeed`` (``method="ramp"``); its ``branch`` is the stable branch of the
bifurcation diagram (limit-cycle amplitude of the first wheelset against speed).

``critical_speed(spec, options)`` is the family entry of ``solver.nonlinear.critical_speed``
for the assembled families: the ramp on the spec's own geometry
(``solver.assembly.nonlinear.spec_vehicle``). There is no shooting or continuation of
periodic orbits for the assembled models yet, so the default ``nonlinear_method``
"continuation" is answered by the ramp, with the reason in ``declined["continuation"]``.
"""

from __future__ import annotations

from typing import Literal

import numpy as np

from solver.assembly.nonlinear import (
    Array,
    AssembledSpec,
    NonlinearVehicle,
    simulate,
    spec_vehicle,
)
from solver.nonlinear.critical_speed import ramp_down
from solver.nonlinear.options import DEFAULT_OPTIONS, NonlinearOptions
from solver.nonlinear.result import NonlinearCriticalSpeed
from solver.nonlinear.simulation import SimulationResult
from solver.stability.critical_speed import scan

NO_CONTINUATION = ("no shooting or continuation of periodic orbits for the assembled models "
                   "yet: the ramp answered")
"""``declined["continuation"]`` of an assembled family's critical speed."""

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


def critical_speed(spec: AssembledSpec, options: NonlinearOptions = DEFAULT_OPTIONS,
                   method: Literal["continuation", "ramp"] | None = None
                   ) -> NonlinearCriticalSpeed:
    """Nonlinear critical speed of an assembled family's ``spec`` by :func:`ramp_critical_speed`
    with ``options``' ramp arguments, on ``spec_vehicle(spec)`` (the spec's own geometry);
    ``method`` replaces ``options.nonlinear_method``. The result's ``method`` is "ramp";
    asked for "continuation", its ``declined`` says why that did not answer."""
    result = ramp_critical_speed(spec_vehicle(spec), **options.ramp_arguments())
    if (method or options.nonlinear_method) == "ramp":
        return result
    return result.model_copy(update={"declined": {"continuation": NO_CONTINUATION,
                                                  **result.declined}})
