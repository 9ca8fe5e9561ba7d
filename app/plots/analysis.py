"""Plots of one analysis: stability (root locus and damping and frequency vs speed of every
tracked, named mode; mode shape at the critical speed; like seed 002 Figs. 7.2, 7.3), the
freight wagon's nonlinear critical speed (bifurcation diagram; like Kanoje et al. Fig. 7)
and curving (wheelset positions and wheel forces, work per contact patch; like MIT
Fig. 5.15).

``PLOTS`` maps each result type to its plots: what ``GET /analyses/{id}/plots`` lists."""

from __future__ import annotations

from collections.abc import Callable
from functools import partial
from typing import TYPE_CHECKING, Any

import numpy as np
import numpy.typing as npt

from app.plots.render import Plot, new_figure, unique_legend
from app.plots.units import ANGLE, FORCE, LENGTH, SMALL_ANGLE, SPEED, WORK, UnitSystem, number
from solver.curving.result import CurvingResult
from solver.nonlinear.result import CoexistingHunting, NonlinearCriticalSpeed
from solver.stability.result import ModeComponent, StabilityResult, TrackedMode
from solver.stability.tracking import HUNTING

if TYPE_CHECKING:  # matplotlib is imported by the first figure drawn (app.plots.render)
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

LIGHTLY_DAMPED = 0.5
"""Root-locus limits cover the roots with ζ below this (the heavily creep-damped roots far
left, down to thousands of 1/s at walking speed, would leave the plot empty)."""


def _modes(result: StabilityResult) -> list[TrackedMode]:
    """Tracked modes, the least damped first (a result stored before tracking: the
    least-damped envelope as one unnamed line)."""
    if result.tracked_modes:
        return sorted(result.tracked_modes, key=lambda m: min(m.damping_ratio))
    imag = 2 * np.pi * np.array(result.least_damped_frequency)
    zeta = np.array(result.least_damped_damping_ratio)
    magnitude = imag / np.sqrt(np.maximum(1 - zeta**2, 1e-12))
    return [TrackedMode(name="least damped", dominant_dof="",
                        critical_speed=result.critical_speed, damping_ratio=zeta.tolist(),
                        frequency=result.least_damped_frequency,
                        eigenvalue_real=(-zeta * magnitude).tolist(),
                        eigenvalue_imag=imag.tolist())]


def _style(mode: TrackedMode, rank: int) -> dict[str, Any]:
    """Hunting modes drawn bold, the others thin; one colour per mode."""
    hunting = mode.name.startswith(HUNTING)
    return {"color": f"C{rank % 10}", "lw": 2.2 if hunting else 1.0,
            "alpha": 1.0 if hunting or mode.critical_speed is not None else 0.8}


def root_locus(result: StabilityResult, units: UnitSystem = "si") -> Figure:
    """Every tracked branch over the speed scan (Re in 1/s, Im/2π in Hz), labelled at its
    end, dots marking the lowest and highest speed; limits around the lightly damped roots."""
    fig = new_figure(7.5, 5.0)
    ax = fig.add_subplot()
    modes = _modes(result)
    real = np.concatenate([m.eigenvalue_real for m in modes])
    freq = np.concatenate([np.array(m.eigenvalue_imag) / (2 * np.pi) for m in modes])
    zeta = np.concatenate([m.damping_ratio for m in modes])
    light = zeta < LIGHTLY_DAMPED
    for rank, mode in enumerate(modes):
        x, y = np.array(mode.eigenvalue_real), np.array(mode.eigenvalue_imag) / (2 * np.pi)
        style = _style(mode, rank)
        ax.plot(x, y, **style, label=mode.name)
        ax.plot(x[0], y[0], "o", ms=3, color=style["color"])
        ax.plot(x[-1], y[-1], "s", ms=3, color=style["color"])
    ax.axvline(0.0, color="k", lw=0.8)
    if light.any():
        left, right = real[light].min(), max(real[light].max(), 0.0)
        pad = 0.08 * (right - left or 1.0)
        ax.set_xlim(left - pad, right + pad)
        ax.set_ylim(0.0, 1.08 * max(freq[light].max(), 1e-3))
    ax.set_xlabel("real part of eigenvalue [1/s]")
    ax.set_ylabel("damped frequency [Hz]")
    ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5))
    v_min, v_max = SPEED(result.speed_min, units), SPEED(result.speed_max, units)
    ax.set_title(f"Root locus, {result.model} ({result.truck}): "
                 f"● {v_min:.0f} → ■ {v_max:.0f} {SPEED.label(units)}")
    return fig


def damping_and_frequency(result: StabilityResult, units: UnitSystem = "si") -> Figure:
    """Damping ratio and frequency of every named mode vs speed, crossings marked."""
    fig = new_figure(8.0, 6.5)
    damping, frequency = fig.subplots(2, 1, sharex=True)
    speeds = SPEED(result.speeds, units)
    modes = _modes(result)
    for rank, mode in enumerate(modes):
        style = _style(mode, rank)
        damping.plot(speeds, mode.damping_ratio, **style, label=mode.name)
        frequency.plot(speeds, mode.frequency, **style)
    damping.axhline(0.0, color="k", lw=0.8)
    lowest = min(min(m.damping_ratio) for m in modes)
    damping.set_ylim(min(lowest, 0.0) - 0.05, 1.02)
    damping.set_ylabel("damping ratio ζ [-]")
    frequency.set_ylabel("damped frequency [Hz]")
    frequency.set_xlabel(f"speed [{SPEED.label(units)}]")
    damping.legend(fontsize=7, ncol=2, loc="upper right")
    for crossing in result.crossings:
        for ax in (damping, frequency):
            ax.axvline(SPEED(crossing.speed, units), color="C3", ls="--", lw=0.8)
    critical = _critical_mode(result)
    title = "stable over the range" if result.critical_speed is None else (
        f"critical speed {SPEED(result.critical_speed, units):.1f} {SPEED.label(units)}"
        + (f" ({critical})" if critical else ""))
    damping.set_title(title)
    return fig


def _critical_mode(result: StabilityResult) -> str | None:
    """Name of the tracked mode that goes unstable at the critical speed."""
    if result.critical_speed is None:
        return None
    unstable = [(m.critical_speed, m) for m in result.tracked_modes
                if m.critical_speed is not None]
    first = min(unstable, key=lambda pair: pair[0], default=None)
    return None if first is None else first[1].name


ANGULAR = ("yaw", "roll", "pitch")


def mode_shape(result: StabilityResult, units: UnitSystem = "si") -> Figure:
    """The least-damped mode at ``result.mode_speed``: lateral amplitudes (per unit of the
    largest lateral one, in mm or in) and angular amplitudes (mrad or deg per that unit) on
    separate axes, phases as dots on the right."""
    fig = new_figure(8.0, 6.0)
    if not result.modes:
        ax = fig.add_subplot()
        ax.text(0.5, 0.5, "no oscillatory mode", ha="center", transform=ax.transAxes)
        return fig
    mode = result.modes[0]
    angular = [c for c in mode.shape if c.dof.rsplit(".", 1)[-1] in ANGULAR]
    lateral = [c for c in mode.shape if c not in angular]
    reference = max((c.amplitude for c in lateral), default=1.0) or 1.0
    unit_length = LENGTH(1e-3, units) if units == "si" else 1.0  # 1 mm or 1 in
    scale_si = (1e-3 if units == "si" else 0.0254) / reference   # largest lateral = 1 unit
    top, bottom = fig.subplots(2, 1)
    _bars(top, lateral, LENGTH(np.array([c.amplitude for c in lateral]) * scale_si, units),
          f"lateral amplitude [{LENGTH.label(units)}]")
    _bars(bottom, angular, SMALL_ANGLE(np.array([c.amplitude for c in angular]) * scale_si, units),
          f"angular amplitude [{SMALL_ANGLE.label(units)}]")
    name = _critical_mode(result) if result.critical_speed is not None else None
    fig.suptitle(f"{name or 'least-damped mode'} at {SPEED(result.mode_speed, units):.1f} "
                 f"{SPEED.label(units)}: {mode.frequency:.2f} Hz, "
                 f"ζ = {number(mode.damping_ratio, '.3f')} "
                 f"(scaled to {unit_length:.0f} {LENGTH.label(units)} largest lateral)",
                 fontsize=10)
    return fig


def _bars(ax: Axes, components: list[ModeComponent], amplitudes: npt.ArrayLike,
          label: str) -> None:
    names = [c.dof for c in components]
    ax.bar(range(len(names)), amplitudes, color="C0")
    ax.set_xticks(range(len(names)), names, rotation=30, ha="right", fontsize=8)
    ax.set_ylabel(label)
    phase = ax.twinx()
    phase.plot(range(len(names)), np.degrees([c.phase for c in components]), "o", color="C3")
    phase.set_ylim(-190, 190)
    phase.set_yticks([-180, -90, 0, 90, 180])
    phase.set_ylabel("phase [deg]", color="C3")


def bifurcation_diagram(result: NonlinearCriticalSpeed, units: UnitSystem = "si") -> Figure:
    """Leading-wheelset limit-cycle amplitude at every speed of the ramp-down, persisting and
    decaying runs marked, with the nonlinear critical speed and the linear Hopf point; for a
    continuation result the followed orbit branch (``app.plots.bifurcation``, SI), for a
    tracking result the long runs below it and where the hunting stops, and the hunting of
    the other kind met below the critical speed, if any."""
    if result.bifurcation is not None:
        from app.plots.bifurcation import bifurcation_figure

        figure = bifurcation_figure(result.bifurcation)
        if result.method == "tracking":
            _add_tracking(figure.axes[0], result)
        if result.coexisting is not None:
            _add_coexisting(figure.axes[0], result.coexisting)
        return figure
    fig = new_figure()
    ax = fig.add_subplot()
    for persistent, marker, label in ((True, "o", "limit cycle"), (False, "x", "decaying")):
        points = [b for b in result.branch if b.persistent == persistent]
        ax.plot(SPEED([b.speed for b in points], units),
                LENGTH([b.amplitude for b in points], units), marker, label=label)
    if result.linear_critical_speed is not None:
        ax.axvline(float(SPEED(result.linear_critical_speed, units)), ls="--", color="grey",
                   label="linear (Hopf)")
    if result.critical_speed is not None:
        ax.axvline(float(SPEED(result.critical_speed, units)), color="C3", lw=0.8,
                   label="nonlinear critical")
    ax.set_xlabel(f"speed [{SPEED.label(units)}]")
    ax.set_ylabel(f"leading wheelset amplitude [{LENGTH.label(units)}]")
    ax.set_title("bifurcation diagram (ramp-down)")
    ax.legend(fontsize=8)
    return fig


def _add_tracking(axis: Axes, result: NonlinearCriticalSpeed) -> None:
    """The tracking runs (m/s, mm like the orbit diagram): hunting ones as dots, decaying
    ones as crosses, and the speed where the hunting stops."""
    for persistent, marker, label in ((True, ".", "hunting (long runs)"),
                                      (False, "x", "decayed (long runs)")):
        points = [b for b in result.branch if b.persistent == persistent]
        axis.plot([b.speed for b in points], [b.amplitude * 1e3 for b in points], marker,
                  color="C1", label=label)
    if result.critical_speed is not None:
        axis.axvline(result.critical_speed, color="C1", lw=0.8,
                     label=f"hunting stops {result.critical_speed:.2f} m/s")
    unique_legend(axis)


def _add_coexisting(axis: Axes, other: CoexistingHunting) -> None:
    """The long runs that tracked the coexisting hunting down (leading wheelset, mm),
    hunting ones as diamonds, and the speed where it stops."""
    for persistent, marker, label in ((True, "d", f"{other.kind} hunting (long runs)"),
                                      (False, "x", f"{other.kind} hunting decayed")):
        points = [b for b in other.branch if b.persistent == persistent]
        axis.plot([b.speed for b in points], [b.amplitude * 1e3 for b in points], marker,
                  color="C4", label=label, mfc="none")
    axis.axvline(other.lowest_speed, color="C4", lw=0.8, ls=":",
                 label=f"{other.kind} hunting stops {other.lowest_speed:.2f} m/s")
    unique_legend(axis)


def curving_positions(result: CurvingResult, units: UnitSystem = "si") -> Figure:
    """Wheelset lateral excursion, angle of attack and wheel lateral forces of both trucks
    (two or three wheelsets each)."""
    fig = new_figure(8.0, 4.5)
    position, forces = fig.subplots(1, 2)
    labels = [f"{t.position} {i + 1}" for t in result.trucks for i in range(len(t.wheelsets))]
    excursion = [w.lateral_excursion for t in result.trucks for w in t.wheelsets]
    attack = [w.angle_of_attack for t in result.trucks for w in t.wheelsets]
    x = np.arange(len(labels))
    position.bar(x - 0.2, LENGTH(excursion, units), 0.4, label=f"excursion [{LENGTH.label(units)}]")
    position.bar(x + 0.2, ANGLE(attack, units) * 10, 0.4, label="angle of attack [0.1 deg]")
    position.set_xticks(x, labels, fontsize=8)
    position.legend(fontsize=8)
    position.set_title("wheelsets")
    wheels = [w for t in result.trucks for w in t.wheels]
    names = [f"{t.position[0]}{w.wheelset}{w.side[0].upper()}"
             for t in result.trucks for w in t.wheels]
    forces.bar(range(len(wheels)), FORCE([w.lateral_force for w in wheels], units), color="C2")
    forces.set_xticks(range(len(wheels)), names, fontsize=8)
    forces.set_ylabel(f"lateral force on wheel [{FORCE.label(units)}]")
    forces.set_title(_curve_title(result))
    return fig


def _curve_title(result: CurvingResult) -> str:
    """The curve in words: tangent track, or its degree of curve (the MIT report's measure),
    radius and direction when it is left-hand."""
    if result.radius is None:
        return "tangent track"
    hand = "left-hand " if result.direction == "left" else ""
    return f"{result.degree_of_curve:.1f}° {hand}curve (R = {result.radius:.0f} m)"


def work_per_patch(result: CurvingResult, units: UnitSystem = "si") -> Figure:
    """Work at every contact patch (f1L = front truck, leading wheelset, left wheel ...),
    tread and flange stacked."""
    fig = new_figure()
    ax = fig.add_subplot()
    wheels = [(t.position[0], w) for t in result.trucks for w in t.wheels]
    per_truck = len(result.trucks[0].wheels)  # a gap between the trucks
    x = np.array([i + i // per_truck for i in range(len(wheels))], dtype=float)
    def work(region: str) -> npt.NDArray[np.float64]:
        return WORK([sum(p.work for p in w.patches if p.region == region) for _, w in wheels],
                    units)

    tread, flange = work("tread"), work("flange")
    ax.bar(x, tread, color="C0", label="tread")
    ax.bar(x, flange, bottom=tread, color="C1", label="flange")
    ax.set_xticks(x, [f"{truck}{w.wheelset}{w.side[0].upper()}" for truck, w in wheels], fontsize=8)
    ax.set_ylabel(f"work [{WORK.label(units)}]")
    ax.legend()
    ax.set_title(f"Contact-patch work, {_curve_title(result)} "
                 f"(front truck total {WORK(result.total_work, units):.1f} {WORK.label(units)})")
    return fig


PlotFunction = Callable[[Any, UnitSystem], "Figure"]
"""A figure of one result in a unit system."""

PLOTS: dict[str, dict[str, tuple[str, PlotFunction]]] = {
    "stability.linear": {
        "root-locus": ("Root locus of every tracked mode over the speed scan", root_locus),
        "damping": ("Damping ratio and frequency of the named modes vs speed",
                    damping_and_frequency),
        "mode-shape": ("Shape of the least-damped mode at the critical speed", mode_shape),
    },
    "stability.nonlinear": {
        "bifurcation": ("Limit-cycle amplitude vs speed (bifurcation diagram)",
                        bifurcation_diagram),
    },
    "curving": {
        "positions": ("Wheelset excursions, angles of attack and wheel lateral forces",
                      curving_positions),
        "work": ("Work at every contact patch", work_per_patch),
    },
}
"""Result type -> plot name -> (title, figure function): what ``GET /analyses/{id}/plots``
lists."""


def analysis_plots(result: Any, units: UnitSystem = "si") -> dict[str, Plot]:
    """The plots of one result (``result.type`` picks them), each drawn when asked for."""
    return {name: Plot(title, partial(figure, result, units))
            for name, (title, figure) in PLOTS[result.type].items()}
