"""Plots of a parameter study (MIT report Chapters 3-5): an output against one swept field,
one line per value of a second field (Figs. 3.2-3.19, 4.5-4.25), the work/critical-speed
trade-off per curve (Figs. 5.3-5.10), and heat maps of 2-D grids.

Inputs are plain: the swept fields with their SI unit, and result rows
``{"point": {field: value}, output: value, ...}`` as the study service returns them.
"""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass
from functools import partial
from typing import TYPE_CHECKING, Any, Literal, get_args

import numpy as np
import numpy.typing as npt

from app.plots.labels import field_name
from app.plots.render import Plot, new_figure
from app.plots.units import (
    SPEED,
    WORK,
    UnitSystem,
    convert,
    display_unit,
    engineering,
    number,
    pretty,
)

if TYPE_CHECKING:  # matplotlib is imported by the first figure drawn (app.plots.render)
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

OUTPUTS = {
    "critical_speed": ("critical speed", SPEED),
    "flanging_wheel_work": ("flanging-wheel work", WORK),
    "total_work": ("total work", WORK),
}


@dataclass(frozen=True)
class Field:
    """A swept field: dotted path and SI unit."""

    path: str
    unit: str

    def axis(self, values: list[float], units: UnitSystem) -> Axis:
        """How this field's ``values`` (SI) are shown in ``units``: display unit with an
        engineering prefix chosen from all of them, and the human label."""
        factor, unit = engineering(convert(values, self.unit, units),
                                   display_unit(self.unit, units))
        return Axis(self, units, factor, pretty(unit), log_spaced(values))


@dataclass(frozen=True)
class Axis:
    """A field as drawn: ``shown(si) = convert(si) / factor`` in ``unit``."""

    field: Field
    units: UnitSystem
    factor: float
    unit: str
    log: bool

    def __call__(self, values: npt.ArrayLike) -> npt.NDArray[np.float64]:
        return convert(values, self.field.unit, self.units) / self.factor

    @property
    def label(self) -> str:
        """'primary longitudinal stiffness k_px [MN/m]'."""
        return f"{field_name(self.field.path)} [{self.unit}]"

    def value_label(self, value: float) -> str:
        """'primary longitudinal stiffness k_px = 4.38 MN/m' (a legend entry; no unit for a
        dimensionless field: 'conicity λ = 0.05')."""
        shown = f"{field_name(self.field.path)} = {number(float(self(value)), '.4g')}"
        return shown if self.unit == "-" else f"{shown} {self.unit}"

    def apply(self, ax: Axes, which: Literal["x", "y"] = "x") -> None:
        """Label the matplotlib axis; log scale for log-spaced values, never an offset."""
        getattr(ax, f"set_{which}label")(self.label)
        if self.log:
            getattr(ax, f"set_{which}scale")("log")
        else:
            ax.ticklabel_format(axis=which, useOffset=False, style="plain")


def log_spaced(values: npt.ArrayLike) -> bool:
    """True for three or more positive values evenly spaced in log but not in linear scale
    (a study axis made with a geometric progression)."""
    xs = np.unique(np.asarray(values, dtype=float))
    if xs.size < 3 or xs[0] <= 0:
        return False
    steps, log_steps = np.diff(xs), np.diff(np.log(xs))
    return bool(np.allclose(log_steps, log_steps[0], rtol=1e-3)
                and not np.allclose(steps, steps[0], rtol=1e-3))


def _values(rows: list[dict[str, Any]], field: Field) -> list[float]:
    return [r["point"][field.path] for r in rows if field.path in r["point"]]


def _series(rows: list[dict[str, Any]], x: Field, y: str, group: Field | None
            ) -> dict[float | None, list[tuple[float, float]]]:
    lines: dict[float | None, list[tuple[float, float]]] = defaultdict(list)
    for row in rows:
        value = row.get(y)
        if value is None:
            continue
        key = None if group is None else row["point"][group.path]
        lines[key].append((row["point"][x.path], value))
    return {k: sorted(v) for k, v in sorted(lines.items(), key=lambda kv: (kv[0] is None, kv[0]))}


def sweep(rows: list[dict[str, Any]], x: Field, output: str, group: Field | None = None,
          units: UnitSystem = "si") -> Figure:
    """``output`` against field ``x``, one line per value of ``group`` (if given); a log x
    axis when the swept values are log-spaced."""
    name, quantity = OUTPUTS[output]
    fig = new_figure()
    ax = fig.add_subplot()
    x_axis = x.axis(_values(rows, x), units)
    g_axis = None if group is None else group.axis(_values(rows, group), units)
    for key, points in _series(rows, x, output, group).items():
        xs, ys = np.array(points).T
        label = None if key is None or g_axis is None else g_axis.value_label(key)
        ax.plot(x_axis(xs), quantity(ys, units), "o-", ms=3, label=label)
    x_axis.apply(ax, "x")
    ax.set_ylabel(f"{name} [{quantity.label(units)}]")
    if group is not None:
        ax.legend(fontsize=8)
    return fig


def tradeoff(rows: list[dict[str, Any]], group: Field | None = None,
             units: UnitSystem = "si") -> Figure:
    """Flanging-wheel work against critical speed, one line per ``group`` value (curve)."""
    fig = new_figure()
    ax = fig.add_subplot()
    g_axis = None if group is None else group.axis(_values(rows, group), units)
    lines: dict[float | None, list[tuple[float, float]]] = defaultdict(list)
    for row in rows:
        if row.get("critical_speed") is None or row.get("flanging_wheel_work") is None:
            continue
        key = None if group is None else row["point"][group.path]
        lines[key].append((row["critical_speed"], row["flanging_wheel_work"]))
    for key, points in sorted(lines.items(), key=lambda kv: (kv[0] is None, kv[0])):
        vs, ws = np.array(sorted(points)).T
        label = None if key is None or g_axis is None else g_axis.value_label(key)
        ax.plot(SPEED(vs, units), WORK(ws, units), "o-", ms=3, label=label)
    ax.set_xlabel(f"critical speed [{SPEED.label(units)}]")
    ax.set_ylabel(f"flanging-wheel work [{WORK.label(units)}]")
    if group is not None:
        ax.legend(fontsize=8)
    ax.set_title("Curving / stability trade-off")
    return fig


def heat_map(rows: list[dict[str, Any]], x: Field, y: Field, output: str,
             units: UnitSystem = "si") -> Figure:
    """``output`` over a 2-D grid of fields ``x`` and ``y`` (missing points blank)."""
    name, quantity = OUTPUTS[output]
    xs = sorted({r["point"][x.path] for r in rows})
    ys = sorted({r["point"][y.path] for r in rows})
    grid = np.full((len(ys), len(xs)), np.nan)
    for r in rows:
        if r.get(output) is not None:
            grid[ys.index(r["point"][y.path]), xs.index(r["point"][x.path])] = r[output]
    fig = new_figure()
    ax = fig.add_subplot()
    x_axis, y_axis = x.axis(xs, units), y.axis(ys, units)
    mesh = ax.pcolormesh(x_axis(xs), y_axis(ys), quantity(grid, units), shading="nearest",
                         cmap="viridis")
    fig.colorbar(mesh, ax=ax, label=f"{name} [{quantity.label(units)}]")
    x_axis.apply(ax, "x")
    y_axis.apply(ax, "y")
    return fig


StudyPlotName = Literal["critical-speed", "work", "tradeoff", "heat-map"]
STUDY_PLOT_NAMES: tuple[StudyPlotName, ...] = get_args(StudyPlotName)


def study_plots(kind: str, fields: list[Field], rows: list[dict[str, Any]],
                units: UnitSystem = "si", curve_fields: frozenset[str] = frozenset(),
                target_field: str = "critical_speed") -> dict[str, Plot]:
    """The plots a study of ``kind`` over ``fields`` has, each drawn only when asked for: its
    output against the first swept spec field (grouped by a second axis), the trade-off,
    and a heat map for 2-D stability grids. Target studies have none (their table is the
    result)."""
    swept = [f for f in fields if f.path != target_field]
    if kind == "target" or not swept:
        return {}
    x = next((f for f in swept if f.path not in curve_fields), swept[0])
    group = next((f for f in swept if f.path != x.path), None)
    per = "" if group is None else f", one line per {field_name(group.path)}"
    plots: dict[str, Plot] = {}
    if kind in ("stability", "tradeoff"):
        plots["critical-speed"] = Plot(f"Critical speed vs {field_name(x.path)}{per}",
                                       partial(sweep, rows, x, "critical_speed", group, units))
    if kind in ("curving", "tradeoff"):
        plots["work"] = Plot(f"Flanging-wheel work vs {field_name(x.path)}{per}",
                             partial(sweep, rows, x, "flanging_wheel_work", group, units))
    if kind == "tradeoff":
        plots["tradeoff"] = Plot(f"Flanging-wheel work vs critical speed{per}",
                                 partial(tradeoff, rows, group, units))
    if kind == "stability" and group is not None:
        plots["heat-map"] = Plot(f"Critical speed over {field_name(x.path)} and "
                                 f"{field_name(group.path)}",
                                 partial(heat_map, rows, x, group, "critical_speed", units))
    return plots
