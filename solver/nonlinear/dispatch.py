"""Nonlinear hunting of every family: ``solver.nonlinear.simulate``, ``critical_speed`` and
``bifurcation_diagram`` run the backend ``solver.families`` gives the spec's configuration.

Backends (``solver.families.NonlinearBackend``): the Kanoje wagon's 42-state model
(``three-piece-freight`` with rigid truck frames: ``solver.nonlinear.simulation``,
``critical_speed``, ``continuation``) and the assembled model with nonlinear wheel/rail
forces (``generic-truck``, ``three-piece-freight`` with side frames, ``locomotive``:
``solver.assembly.nonlinear``, ``nonlinear_critical_speed``, ``orbits``, on the spec's own
wheel/rail geometry, see ``solver.assembly.nonlinear.spec_contact``). Both have the
continuation of the periodic orbits (``solver.nonlinear.continuation.follow_branch`` on the
backend's orbit family) and the ramp; a backend without continuation would have its
bifurcation diagram refused (``UnsupportedStrategy``).
"""

from __future__ import annotations

from typing import Any, Literal

from solver.families import UnsupportedStrategy, nonlinear_backend
from solver.nonlinear.continuation import BifurcationDiagram
from solver.nonlinear.options import DEFAULT_OPTIONS, NonlinearOptions
from solver.nonlinear.result import NonlinearCriticalSpeed
from solver.nonlinear.simulation import SimulationResult


def simulate(spec: Any, speed: float, duration: float, **options: Any) -> SimulationResult:
    """Run ``spec`` at constant ``speed`` (m/s) for ``duration`` (s) on tangent track; the
    ``options`` (e.g. ``initial_lateral_displacement`` m, ``initial_state``, ``window``) are
    those of the family's ``simulate``. ``UnsupportedAnalysis`` for a family without
    nonlinear hunting."""
    result: SimulationResult = nonlinear_backend(spec).simulate(spec, speed, duration,
                                                                **options)
    return result


def critical_speed(spec: Any, options: NonlinearOptions = DEFAULT_OPTIONS, *,
                   method: Literal["continuation", "ramp"] | None = None
                   ) -> NonlinearCriticalSpeed:
    """Nonlinear critical speed of ``spec`` with the stored ``options`` (``method``
    replaces ``options.nonlinear_method``); the result's ``method`` names the strategy that
    answered and ``declined`` why the others did not."""
    result: NonlinearCriticalSpeed = nonlinear_backend(spec).critical_speed(spec, options,
                                                                            method)
    return result


def bifurcation_diagram(spec: Any, speed_range: tuple[float, float] | None = None,
                        **options: Any) -> BifurcationDiagram:
    """The hunting orbits of ``spec`` followed in speed from the Hopf point: the backend's
    ``bifurcation_diagram`` (the wagon's ``solver.nonlinear.continuation`` or the assembled
    ``solver.assembly.orbits``) with ``options`` (those of ``continuation.follow_branch``,
    and ``rtol``, ``tolerance``). ``UnsupportedStrategy`` for a family whose model has no
    continuation."""
    backend = nonlinear_backend(spec)
    if backend.bifurcation_diagram is None:
        raise UnsupportedStrategy(spec, "continuation",
                                  "the bifurcation diagram (unstable orbits and folds)")
    diagram: BifurcationDiagram = backend.bifurcation_diagram(spec, speed_range, **options)
    return diagram
