"""``raildyn hunting``: nonlinear time-domain hunting of any family with nonlinear hunting
(``solver.families``: the Kanoje wagon's own model, or the assembled model of the others).
Flange contacts, the continuation's diagram and coexisting hunting are printed only where
the family's backend gives them."""

from __future__ import annotations

import json
from collections.abc import Iterable
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import typer

from app.cli.choices import Units
from app.cli.output import Column, echo, print_table, quantity, write_csv

if TYPE_CHECKING:  # the command imports the solver lazily (start-up time); these are types
    from solver.families import Vehicle
    from solver.nonlinear import BifurcationDiagram, NonlinearCriticalSpeed, SimulationResult

Table = tuple[list[Column], Iterable[list[Any]]]


def _load(source: str, assignments: list[str]) -> tuple[Vehicle, bool]:
    """A preset name or a JSON spec file of a family with nonlinear hunting, with overrides,
    and whether its backend records flange contacts."""
    from app.cli.inputs import load_spec
    from solver import families

    spec = load_spec(source, assignments)
    try:
        backend = families.nonlinear_backend(spec)
    except families.UnsupportedAnalysis as exc:
        raise typer.BadParameter(exc.message, param_hint="PRESET_OR_SPEC_FILE") from None
    return spec, backend.flange_events


def hunting(
    source: Annotated[str, typer.Argument(metavar="PRESET_OR_SPEC_FILE")],
    speed: Annotated[str, typer.Option(help="Forward speed, e.g. '20 m/s'")] = "20 m/s",
    duration: Annotated[str, typer.Option(help="Simulated time, e.g. '10 s'")] = "10 s",
    initial_displacement: Annotated[
        str, typer.Option(help="Initial lateral shift of the vehicle, e.g. '5 mm'")] = "5 mm",
    critical_speed: Annotated[bool, typer.Option(
        "--critical-speed", help="Find the nonlinear critical speed instead")] = False,
    method: Annotated[str, typer.Option(
        help="Critical speed by 'continuation' (fold of the orbit branch; hunting that "
             "persists below it tracked down by long runs) or 'ramp'")
    ] = "continuation",
    bifurcation: Annotated[bool, typer.Option(
        "--bifurcation", help="Follow the hunting orbits from the Hopf point (diagram)")] = False,
    speed_range: Annotated[str | None, typer.Option(
        help="Speed range of --bifurcation, e.g. '30 m/s:55 m/s' (default 0.5-1.25 × Hopf)")
    ] = None,
    plot: Annotated[Path | None, typer.Option(help="Write a figure here (.png or .svg)")] = None,
    csv: Annotated[Path | None, typer.Option(
        "--csv", help="Write the time history (or the ramp-down branch) as CSV here")] = None,
    friction_velocity: Annotated[str | None, typer.Option(
        help="Run an assembled family's friction surfaces and limited springs as Coulomb "
             "friction with this slip velocity, e.g. '1 mm/s' (NonlinearOptions."
             "friction_velocity); default: their equivalent viscous dampers")] = None,
    set_: Annotated[list[str] | None, typer.Option("--set", help="FIELD=VALUE override")] = None,
    units: Annotated[Units, typer.Option(help="Units of the summary, CSV and plot")] = Units.si,
    as_json: Annotated[bool, typer.Option(
        "--json", help="Print the result as JSON (SI), with the coordinates' time histories")
    ] = False,
) -> None:
    """Simulate a vehicle at one speed (limit cycle, flange contacts) or find its critical speed."""
    from solver import nonlinear
    from solver.nonlinear.options import DEFAULT_OPTIONS, NonlinearOptions
    from solver.units import to_si

    spec, flange_events = _load(source, set_ or [])
    if method not in ("continuation", "ramp"):
        raise typer.BadParameter("use 'continuation' or 'ramp'", param_hint="--method")
    result: NonlinearCriticalSpeed | SimulationResult | BifurcationDiagram
    friction = {} if friction_velocity is None else {
        "friction_velocity": to_si(friction_velocity, "m/s")}
    try:
        if bifurcation:
            result = nonlinear.bifurcation_diagram(spec, _speed_range(speed_range), **friction)
            payload = result.model_dump()
        elif critical_speed:
            stored = {} if not friction else {"options": NonlinearOptions.model_validate(
                {**DEFAULT_OPTIONS.model_dump(), **friction})}
            result = nonlinear.critical_speed(
                spec, method="ramp" if method == "ramp" else "continuation", **stored)
            payload = result.model_dump()
        else:
            result = nonlinear.simulate(
                spec, speed=to_si(speed, "m/s"), duration=to_si(duration, "s"),
                initial_lateral_displacement=to_si(initial_displacement, "m"), **friction)
            payload = {**result.summary(), "history": _history(result)}
    except ValueError as exc:
        raise typer.BadParameter(str(exc)) from None
    diagram = _diagram(result)
    if plot is not None:
        from app.cli.figures import save
        from app.plots.analysis import bifurcation_diagram
        from app.plots.hunting import time_history

        if isinstance(result, nonlinear.BifurcationDiagram):  # --bifurcation
            from app.plots.bifurcation import bifurcation_figure

            save(bifurcation_figure(result), plot)
        elif isinstance(result, nonlinear.NonlinearCriticalSpeed):  # --critical-speed
            save(bifurcation_diagram(result, units.value), plot)
        else:
            save(time_history(result, units.value), plot)
    if csv is not None:
        if diagram is not None:
            columns, rows = _diagram_table(diagram, units)
        elif isinstance(result, nonlinear.NonlinearCriticalSpeed):
            columns, rows = _branch_table(result, units, flange_events)
        elif isinstance(result, nonlinear.SimulationResult):
            columns, rows = _history_table(result, units)
        write_csv(csv, columns, rows, units)
    if as_json:
        typer.echo(json.dumps(payload))
    elif isinstance(result, nonlinear.NonlinearCriticalSpeed):  # --critical-speed
        _print_branch(result, units, flange_events)
        if diagram is not None:
            _print_diagram(diagram, units)
    elif diagram is not None:
        _print_diagram(diagram, units)
    elif isinstance(result, nonlinear.SimulationResult):
        _print_run(result, units, flange_events)


def _speed_range(text: str | None) -> tuple[float, float] | None:
    from solver.units import to_si

    if text is None:
        return None
    low, sep, high = text.partition(":")
    if not sep:
        raise typer.BadParameter("write LOW:HIGH, e.g. '30 m/s:55 m/s'",
                                 param_hint="--speed-range")
    return to_si(low, "m/s"), to_si(high, "m/s")


def _diagram(result: SimulationResult | NonlinearCriticalSpeed | BifurcationDiagram
             ) -> BifurcationDiagram | None:
    """The bifurcation diagram of a ``--bifurcation`` or continuation result, else None."""
    from solver import nonlinear

    if isinstance(result, nonlinear.BifurcationDiagram):
        return result
    diagram: BifurcationDiagram | None = getattr(result, "bifurcation", None)
    return diagram


DIAGRAM = [Column("speed", "m/s", digits=".3f"), Column("period", "s", digits=".5f"),
           Column("stable"), Column("largest |multiplier|", digits=".4f"),
           Column("flange onsets"), Column("residual / y_FC", digits=".1e")]


def _diagram_table(diagram: BifurcationDiagram, units: Units) -> Table:
    length = "mm" if units is Units.si else "in"
    columns = [DIAGRAM[0], Column("amplitude", "m", length, ".3f"), *DIAGRAM[1:]]
    rows = [[p.speed, p.amplitude, p.period, p.stable, p.largest_multiplier, p.flange_onsets,
             p.residual] for p in diagram.points]
    return columns, rows


def _print_diagram(diagram: BifurcationDiagram, units: Units) -> None:
    folds = ", ".join(quantity(fold.speed, "m/s", units, ".3f") for fold in diagram.folds)
    echo(f"Hopf {quantity(diagram.hopf_speed, 'm/s', units, '.3f')} "
         f"({diagram.hopf_frequency:.3f} Hz); folds {folds or 'none'}; the branch's "
         f"critical speed {quantity(diagram.critical_speed, 'm/s', units, '.3f')}; "
         f"stopped: {diagram.stopped}")
    print_table(*_diagram_table(diagram, units), units)


def _history(result: SimulationResult) -> dict[str, list[float]]:
    """t (s) and the generalised coordinates (m, rad) of a run, for JSON: the states that
    have a ``<name>_velocity`` (not the velocities, nor the wagon's rails)."""
    return {"t": result.t.tolist(),
            **{name: values.tolist() for name, values in result.states.items()
               if f"{name}_velocity" in result.states}}


def _state_column(label: str, units: Units) -> Column:
    """Column of one state: lateral m (in), angles rad (deg), their rates, rails m (in)."""
    si = units is Units.si
    angular = label.split("_velocity")[0].rsplit(".", 1)[-1] in ("yaw", "roll")
    unit = ("rad" if si else "deg") if angular else ("m" if si else "in")
    if label.endswith("_velocity"):
        return Column(label, f"{'rad' if angular else 'm'}/s", f"{unit}/s")
    return Column(label, "rad" if angular else "m", unit)


def _history_table(result: SimulationResult, units: Units) -> Table:
    labels = list(result.states)
    columns = [Column("t", "s"), *(_state_column(label, units) for label in labels)]
    rows = ([t, *(result.states[label][k] for label in labels)]
            for k, t in enumerate(result.t))
    return columns, rows


BRANCH = [Column("speed", "m/s", digits=".2f"), Column("amplitude", "m", digits=".3f"),
          Column("frequency", "Hz", digits=".2f"), Column("branch"),
          Column("flange contacts"), Column("hunting")]


def _branch_columns(units: Units, flange_events: bool) -> list[Column]:
    length = "mm" if units is Units.si else "in"
    return [BRANCH[0], Column("amplitude", "m", length, ".3f"), *BRANCH[2:4],
            *BRANCH[4:5] * flange_events, BRANCH[5]]


def _branch_table(result: NonlinearCriticalSpeed, units: Units, flange_events: bool) -> Table:
    """The ramp's (or tracking's) runs; the flange-contact count only where the backend
    records flange onsets (a flange spring has none)."""
    rows = [[p.speed, p.amplitude, p.frequency or None,
             "limit cycle" if p.persistent else "decaying",
             *[p.flange_contacts] * flange_events, p.kind]
            for p in result.branch]
    return _branch_columns(units, flange_events), rows


def _print_run(result: SimulationResult, units: Units, flange_events: bool) -> None:
    cycle = result.limit_cycle
    assert cycle is not None  # simulate() always measures the final window
    length = "mm" if units is Units.si else "in"
    frequency = f"{cycle.frequency:.2f} Hz" if cycle.frequency else "-"
    state = (f"limit cycle ({result.hunting_kind} hunting)" if result.hunting_kind
             else "limit cycle" if cycle.persistent else "decaying")
    echo(f"{quantity(result.speed, 'm/s', units)}: {state}, leading-wheelset amplitude "
         f"{quantity(cycle.amplitude, 'm', units, '.3f', length)}, {frequency}"
         + (f", {sum(e.kind == 'onset' for e in result.flange_events)} flange contacts"
            if flange_events else "")
         + (", flange climb: run stopped" if result.climbed else ""))


def _print_branch(result: NonlinearCriticalSpeed, units: Units, flange_events: bool) -> None:
    from solver.stability import SpeedGrid

    nonlinear_speed = (quantity(result.critical_speed, "m/s", units) if result.critical_speed
                       else "no limit cycle found")
    linear_speed = (quantity(result.linear_critical_speed, "m/s", units)
                    if result.linear_critical_speed
                    else f"stable to {quantity(SpeedGrid().maximum, 'm/s', units, '.0f')}")
    echo(f"nonlinear critical speed {nonlinear_speed} (linear {linear_speed}); {result.method}")
    for strategy, why in result.declined.items():
        echo(f"{strategy} did not answer: {why}")
    other = result.coexisting
    if result.hunting_kind is not None:
        echo(f"{result.hunting_kind} hunting")
    if other is not None:
        length = "mm" if units is Units.si else "in"
        echo(f"{other.kind} hunting below it: met at {quantity(other.found_at, 'm/s', units)} "
             f"(carbody {quantity(other.carbody_amplitude, 'm', units, '.1f', length)}), "
             f"stops at {quantity(other.lowest_speed, 'm/s', units)}")
    print_table(*_branch_table(result, units, flange_events), units)
