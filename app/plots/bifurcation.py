"""Bifurcation diagram of the wagon's hunting (``solver.nonlinear.bifurcation_diagram``):
leading-wheelset amplitude vs speed, stable orbits solid, unstable dashed, the Hopf point
and the folds marked, the linear critical speed as a vertical line beside them."""

from __future__ import annotations

from typing import TYPE_CHECKING

from app.plots.render import new_figure, unique_legend
from solver.nonlinear import BifurcationDiagram

if TYPE_CHECKING:  # matplotlib is imported by the first figure drawn (app.plots.render)
    from matplotlib.figure import Figure


def bifurcation_figure(diagram: BifurcationDiagram) -> Figure:
    """The figure of ``diagram`` (amplitudes in mm)."""
    figure = new_figure()
    axis = figure.add_subplot()
    branches = diagram.branches()
    for k, branch in enumerate(branches):
        # Each stretch starts at the last point of the previous one, so the curve is unbroken.
        points = ([branches[k - 1].points[-1]] if k else []) + branch.points
        style, color, label = {True: ("-", "C0", "stable orbits"),
                               False: ("--", "C3", "unstable orbits"),
                               None: (":", "grey", "stability not computed")}[branch.stable]
        axis.plot([p.speed for p in points], [p.amplitude * 1e3 for p in points], style,
                  color=color, label=label)
    axis.plot([diagram.hopf_speed], [0.0], "ko", label=f"Hopf {diagram.hopf_speed:.2f} m/s")
    for fold in diagram.folds:
        axis.plot([fold.speed], [fold.amplitude * 1e3], "s", color="C2", mfc="none")
    if diagram.fold_speed is not None:
        axis.plot([], [], "s", color="C2", mfc="none",
                  label=f"folds; stable from {diagram.fold_speed:.2f} m/s")
    if diagram.origin == "attractor" and diagram.fold_speed is None:
        axis.axvline(diagram.critical_speed, ls="-.", c="C2",
                     label=f"stable cycles end {diagram.critical_speed:.2f} m/s")
    axis.axvline(diagram.hopf_speed, ls=":", c="grey", label="linear critical speed")
    unique_legend(axis)
    axis.set(xlabel="speed [m/s]", ylabel="max |y| of wheelset 1 [mm]",
             title="hunting orbits (continuation from the Hopf point)"
             if diagram.origin == "hopf" else
             f"hunting orbits (continuation from the ramp's cycle at "
             f"{diagram.points[0].speed:.2f} m/s)")
    return figure
