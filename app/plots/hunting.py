"""Plots of nonlinear hunting (Kanoje et al. 2017 Figs. 1-6 style): the time history and
phase plot of one run of any family (the bifurcation diagram is
``app.plots.analysis.bifurcation_diagram``)."""

from __future__ import annotations

import re
from typing import TYPE_CHECKING

from app.plots.render import new_figure
from app.plots.units import LENGTH, SPEED, UnitSystem, convert

if TYPE_CHECKING:  # matplotlib is imported by the first figure drawn (app.plots.render)
    from matplotlib.figure import Figure

if TYPE_CHECKING:  # the simulation module compiles numba kernels; plots need only its types
    from solver.nonlinear.simulation import SimulationResult


def time_history(result: SimulationResult, units: UnitSystem = "si") -> Figure:
    """Leading-wheelset and carbody lateral displacement against time, and the leading
    wheelset's phase plot (``solver.nonlinear.SimulationResult``)."""
    fig = new_figure(10.0, 4.0)
    history, phase = fig.subplots(1, 2)
    leading = leading_wheelset(result)
    lateral = LENGTH(result.states[leading], units)
    history.plot(result.t, lateral, lw=0.8, label="wheelset 1")
    history.plot(result.t, LENGTH(result.states["carbody.lateral"], units), lw=0.8,
                 label="carbody")
    history.set(xlabel="time t [s]", ylabel=f"lateral displacement [{LENGTH.label(units)}]",
                title=f"{SPEED(result.speed, units):.1f} {SPEED.label(units)}")
    history.legend()
    velocity_unit = "m/s" if units == "si" else "in/s"
    phase.plot(lateral, convert(result.states[f"{leading}_velocity"], "m/s", units,
                                velocity_unit), lw=0.6)
    phase.set(xlabel=f"wheelset 1 lateral [{LENGTH.label(units)}]",
              ylabel=f"lateral velocity [{velocity_unit}]", title="phase plot, leading wheelset")
    return fig


LEADING = re.compile(r"(.+\.)?wheelset1\.lateral")


def leading_wheelset(result: SimulationResult) -> str:
    """The leading wheelset's lateral coordinate: ``wheelset1.lateral`` (the wagon, the
    freight car, the locomotives) or ``truck1.wheelset1.lateral`` (the MIT vehicle)."""
    return next(name for name in result.states if LEADING.fullmatch(name))
