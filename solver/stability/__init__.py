"""Linear hunting stability (MIT report Chapter 3, App. C, D, E; Garg & Dukkipati ch. 7).

``analyze(spec, options)`` scans the least-damped mode over speed, reports every
zero-damping crossing and follows every mode branch by name (``tracking``);
``critical_speeds(specs)`` is the batched path for studies;
``solve_for_critical_speed`` is the inverse design of Table 5.1.
"""

from __future__ import annotations

from typing import Literal, overload

import numpy as np

from solver.mechanics.system import LinearModel
from solver.spec import SpecModel
from solver.stability.critical_speed import (
    BATCH_GRID,
    SpeedGrid,
    critical_frequencies,
    first_crossings,
    scan,
)
from solver.stability.families import build as _build
from solver.stability.families import configuration_of, resolve_model
from solver.stability.inverse import solve_for_critical_speed
from solver.stability.modal import modes
from solver.stability.options import Options
from solver.stability.result import InverseDesignResult, ModelName, StabilityResult
from solver.stability.tracking import track
from solver.stability.wheelrail import DEFAULT_ASSUMPTIONS, Assumptions

__all__ = [
    "Assumptions",
    "InverseDesignResult",
    "ModelName",
    "Options",
    "SpeedGrid",
    "StabilityResult",
    "analyze",
    "build_model",
    "configuration_of",
    "critical_speeds",
    "resolve_model",
    "solve_for_critical_speed",
]

DEFAULT_OPTIONS = Options()
"""The defaults of ``analyze`` (those of :class:`Options`)."""

def build_model(spec: SpecModel, model: str | None = None, truck: str = "front",
                assumptions: Assumptions = DEFAULT_ASSUMPTIONS) -> LinearModel:
    """The linear model of ``spec``: ``model`` of its family, or the family's default
    (``solver.families``: e.g. the 6-DOF front/rear truck or the 15-DOF vehicle of a
    generic-truck vehicle, the wagon's linearisation of its nonlinear model)."""
    return _build(spec, model, truck, assumptions)


def analyze(spec: SpecModel, options: Options | None = None, *, model: str | None = None,
            truck: str | None = None, grid: SpeedGrid | None = None,
            assumptions: Assumptions = DEFAULT_ASSUMPTIONS) -> StabilityResult:
    """Eigenvalues vs speed, every zero-damping crossing, and the modes at the critical speed.

    ``options`` is the :class:`Options` (LinearOptions) the service stores; a script may
    instead name ``model``, ``truck`` and ``grid``, each defaulting to that of
    ``Options()``. The modes are given at the critical speed, or at ``grid.maximum`` when
    the spec is stable over the whole range. A family without linear stability, or a model
    of another family, is a ValueError naming both (``solver.families``).
    """
    if options is not None and (model, truck, grid) != (None, None, None):
        raise TypeError("give analyze() either options or model/truck/grid, not both")
    chosen = options or DEFAULT_OPTIONS
    model = resolve_model(spec, model or chosen.model)
    truck = truck or chosen.truck
    grid = grid or chosen.grid()
    system = build_model(spec, model, truck, assumptions)
    values, vectors = np.linalg.eig(system.state_matrices(grid.speeds()))
    result = scan(system, grid, values)
    critical = result.critical_speed
    mode_speed = critical if critical is not None else grid.maximum
    return StabilityResult(
        model=model,
        truck=truck if model == "truck6" else "both",
        critical_speed=critical,
        frequency_at_critical=result.critical_frequency,
        stable_up_to=grid.minimum if result.kinematic_instability else (
            critical if critical is not None else grid.maximum
        ),
        speed_min=grid.minimum,
        speed_max=grid.maximum,
        kinematic_instability=result.kinematic_instability,
        crossings=[c.__dict__ for c in result.crossings],
        speeds=result.speeds.tolist(),
        least_damped_damping_ratio=result.damping_ratio.tolist(),
        least_damped_frequency=result.frequency.tolist(),
        eigenvalues_real=result.eigenvalues.real.tolist(),
        eigenvalues_imag=result.eigenvalues.imag.tolist(),
        mode_speed=mode_speed,
        modes=modes(system, mode_speed),
        dofs=list(system.dofs),
        tracked_modes=[
            {"name": b.name, "dominant_dof": b.dominant_dof,
             "damping_ratio": b.damping_ratio.tolist(), "frequency": b.frequency.tolist(),
             "eigenvalue_real": b.eigenvalues.real.tolist(),
             "eigenvalue_imag": b.eigenvalues.imag.tolist(), "critical_speed": b.critical_speed}
            for b in track(system, grid.speeds(), values, vectors, model, tuple(
                c.speed for c in result.crossings if c.direction == "destabilizing"))
        ],
    )


@overload
def critical_speeds(specs: list[SpecModel], model: str | None = None,
                    truck: str = "front", grid: SpeedGrid = BATCH_GRID,
                    assumptions: Assumptions = DEFAULT_ASSUMPTIONS,
                    with_frequency: Literal[False] = False) -> np.ndarray: ...


@overload
def critical_speeds(specs: list[SpecModel], model: str | None = None,
                    truck: str = "front", grid: SpeedGrid = BATCH_GRID,
                    assumptions: Assumptions = DEFAULT_ASSUMPTIONS, *,
                    with_frequency: Literal[True]) -> tuple[np.ndarray, np.ndarray]: ...


def critical_speeds(specs: list[SpecModel], model: str | None = None,
                    truck: str = "front", grid: SpeedGrid = BATCH_GRID,
                    assumptions: Assumptions = DEFAULT_ASSUMPTIONS,
                    with_frequency: bool = False
                    ) -> np.ndarray | tuple[np.ndarray, np.ndarray]:
    """Critical speed (m/s) of each spec, NaN where stable up to ``grid.maximum`` (batched).

    With ``with_frequency`` also the frequency (Hz) of the critical mode: a pair of arrays.
    """
    systems = [build_model(s, model, truck, assumptions) for s in specs]
    speeds = first_crossings(systems, grid)
    if not with_frequency:
        return speeds
    return speeds, critical_frequencies(systems, speeds)
