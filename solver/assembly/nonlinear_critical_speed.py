"""Nonlinear critical speed of an assembled vehicle (issue 25): by continuation of its
periodic orbits (default) or by the speed ramp-down.

``method="ramp"``: the wagon's ramp (``solver.nonlinear.critical_speed``, steps 1-3 of its
docstring) on a ``solver.assembly.nonlinear.NonlinearVehicle``: released at the start speed
(default 1.15 × the linear critical speed of its assembled linear system) from the
least-damped mode shape with the largest wheelset excursion 0.9 y_fc, run in pieces until it
hunts on a persisting cycle, then ``ramp_down``: lower the speed in steps from the last
cycle, bisect between the last persisting and the first decaying speed. The result is the
wagon's ``NonlinearCriticalSpeed`` (``method="ramp"``); its ``branch`` is the stable branch
of the bifurcation diagram (limit-cycle amplitude of the first wheelset against speed).

``method="continuation"`` (``continuation_critical_speed``), the wagon's chain on the
assembled orbits (``solver.assembly.orbits``): the branch from the Hopf point
(half-period symmetric shooting, folds by the secant tangents) answers if it turns up at a
fold into stable flange-contact orbits, or rises stable 1 m/s above a supercritical Hopf
point. On S1002/UIC60 it does not: the orbits born there stay below ≈0.15 mm (the table's
0.1 mm node spacing; docs/validation.md) and fold among themselves, without reaching the
flange cycles the ramp hunts on. Then the ramp runs and the branch of its lowest persisting
cycle (the next higher ones if that fails, ``options.seed_tries``) is followed towards lower speeds
by full-period shooting, Floquet multipliers at every orbit, until it loses stability at
its fold: the critical speed is the lowest stable orbit's speed (or the Hopf point, if
lower), the ramp's branch attached. If no such stretch is found, the ramp's result stands
with both reasons in ``declined`` (and its branch, not the small orbits from the Hopf
point, as the diagram to plot).

``critical_speed(spec, options)`` is the family entry of ``solver.nonlinear.critical_speed``
for the assembled families, on the spec's own geometry
(``solver.assembly.nonlinear.spec_vehicle``).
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
from solver.assembly.orbits import bifurcation_diagram
from solver.nonlinear.continuation import CRITICAL_SPEED_FOUND, Attractor, BifurcationDiagram
from solver.nonlinear.critical_speed import ramp_down
from solver.nonlinear.options import DEFAULT_OPTIONS, NonlinearOptions
from solver.nonlinear.result import NonlinearCriticalSpeed
from solver.nonlinear.shooting import ShootingError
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
    seeds: list[Attractor] | None = None,
) -> NonlinearCriticalSpeed:
    """Nonlinear critical speed (m/s) of ``vehicle`` by the ramp-down (module docstring);
    the options mean what they mean for the wagon's ``ramp_critical_speed``, and so do
    ``seeds`` (the end of every persisting cycle is appended). Null when the vehicle is
    linearly stable up to 134 m/s and no ``speed_start`` is given, or when no cycle persists
    at the start speed."""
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
                     speed_step, tolerance, speed_min, seeds)


def continuation_critical_speed(vehicle: NonlinearVehicle,
                                options: NonlinearOptions = DEFAULT_OPTIONS
                                ) -> NonlinearCriticalSpeed:
    """Nonlinear critical speed of ``vehicle`` by continuation (module docstring), the
    ramp with ``options``' ramp arguments where the branch from the Hopf point does not
    answer, or at once (``declined["continuation"]`` saying why) for a vehicle with
    sliders (``NonlinearVehicle.require_orbit_states``)."""
    try:
        vehicle.require_orbit_states("the continuation")
    except ValueError as exc:
        ramp = ramp_critical_speed(vehicle, **options.ramp_arguments())
        return ramp.model_copy(update={"declined": {"continuation": str(exc),
                                                    **ramp.declined}})
    declined: dict[str, str] = {}
    try:
        hopf = bifurcation_diagram(vehicle, stop_at_critical_speed=True, stability="folds")
    except (ValueError, ShootingError) as exc:  # no Hopf point, or its first orbit failed
        hopf, declined["hopf-continuation"] = None, str(exc)
    if hopf is not None and hopf.stopped.startswith(CRITICAL_SPEED_FOUND):
        return NonlinearCriticalSpeed(
            critical_speed=hopf.critical_speed, linear_critical_speed=hopf.hopf_speed,
            method="continuation", fold_speed=hopf.fold_speed, bifurcation=hopf)
    if hopf is not None:
        declined["hopf-continuation"] = (f"the branch from the Hopf point found no stable "
                                         f"flange-contact orbit: {hopf.stopped}")
    seeds: list[Attractor] = []
    ramp = ramp_critical_speed(vehicle, seeds=seeds, **options.ramp_arguments())
    seeds.sort(key=lambda seed: seed.speed)
    stretches = (_stable_stretch(vehicle, seed) for seed in seeds[:options.seed_tries])
    stretch = next((d for d in stretches if d is not None), None)
    if stretch is None:
        reason = ("no periodic orbit of the ramp's lowest cycles converged into a stable "
                  "stretch" if seeds else "the ramp found no persisting cycle to start from")
        return ramp.model_copy(update={"declined": {
            **declined, "continuation": reason, **ramp.declined}})
    return NonlinearCriticalSpeed(
        critical_speed=stretch.critical_speed, linear_critical_speed=stretch.hopf_speed,
        branch=ramp.branch, method="continuation", fold_speed=stretch.fold_speed,
        bifurcation=stretch, hunting_kind=ramp.hunting_kind, declined=declined)


def _stable_stretch(vehicle: NonlinearVehicle, seed: Attractor) -> BifurcationDiagram | None:
    """The branch of the periodic orbit next to ``seed`` followed down until its stable
    orbits end; None if Newton fails or no stable orbit is met."""
    try:
        diagram = bifurcation_diagram(vehicle, stop_at_critical_speed=True, start=seed)
    except (ShootingError, ValueError):
        return None
    return diagram if diagram.stopped.startswith(CRITICAL_SPEED_FOUND) else None


def critical_speed(spec: AssembledSpec, options: NonlinearOptions = DEFAULT_OPTIONS,
                   method: Literal["continuation", "ramp"] | None = None
                   ) -> NonlinearCriticalSpeed:
    """Nonlinear critical speed of an assembled family's ``spec`` on ``spec_vehicle(spec)``
    (the spec's own geometry, its friction surfaces as Coulomb friction with
    ``options.friction_velocity``) with ``options``; ``method`` replaces
    ``options.nonlinear_method``: :func:`continuation_critical_speed` or
    :func:`ramp_critical_speed`."""
    vehicle = spec_vehicle(spec, options.friction_velocity)
    if (method or options.nonlinear_method) == "ramp":
        return ramp_critical_speed(vehicle, **options.ramp_arguments())
    return continuation_critical_speed(vehicle, options)
