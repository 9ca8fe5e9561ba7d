"""Nonlinear time-domain hunting of a freight wagon (Kanoje, Sharma, Harsha 2017).

- ``simulate(spec, speed, duration, initial_lateral_displacement)``: time histories, flange
  events, limit-cycle amplitude and frequency;
- ``linearize(spec, speed) -> (A, labels)``: the state matrix about the centred state;
- ``linear_critical_speed(spec)``: every zero-damping crossing of its least-damped mode, by
  the stability scan (the wagon's linear model ``wagon42`` of ``solver.families``);
- ``critical_speed(spec, method="continuation" | "ramp")``: the nonlinear critical speed, the
  fold of the hunting branch (path-following, default) or by a speed ramp-down;
- ``bifurcation_diagram(spec, speed_range)``: the hunting orbits followed in speed from the
  Hopf point (amplitudes, periods, Floquet stability, folds).
"""

from solver.nonlinear.continuation import BifurcationDiagram, bifurcation_diagram
from solver.nonlinear.critical_speed import critical_speed
from solver.nonlinear.linear_model import (
    FirstOrderSystem,
    LinearStability,
    freight_wagon_model,
    linear_critical_speed,
)
from solver.nonlinear.linearization import linearize
from solver.nonlinear.options import Options
from solver.nonlinear.result import BranchPoint, CoexistingHunting, NonlinearCriticalSpeed
from solver.nonlinear.simulation import FlangeEvent, SimulationResult, simulate
from solver.nonlinear.states import state_labels

__all__ = [
    "BifurcationDiagram",
    "BranchPoint",
    "CoexistingHunting",
    "FirstOrderSystem",
    "FlangeEvent",
    "LinearStability",
    "NonlinearCriticalSpeed",
    "Options",
    "SimulationResult",
    "bifurcation_diagram",
    "critical_speed",
    "freight_wagon_model",
    "linear_critical_speed",
    "linearize",
    "simulate",
    "state_labels",
]
