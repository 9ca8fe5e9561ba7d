"""``raildyn stability``: linear critical speed of a preset or spec file."""

from __future__ import annotations

import json
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from app.cli.choices import Model, Truck, Units
from app.cli.output import Column, echo, print_table, quantity

if TYPE_CHECKING:  # the command imports the solver lazily (start-up time)
    from solver.stability.result import StabilityResult

CROSSINGS = [Column("speed", "m/s", digits=".1f"), Column("direction"),
             Column("frequency", "Hz", digits=".2f")]
MODES = [Column("mode"), Column("critical speed", "m/s", digits=".1f"),
         Column("least damping ratio ζ", "1", digits=".3f"),
         Column("frequency at V_max", "Hz", digits=".2f")]


def stability(
    source: Annotated[str, typer.Argument(metavar="PRESET_OR_SPEC_FILE")],
    set_: Annotated[list[str] | None, typer.Option("--set", help="FIELD=VALUE override")] = None,
    model: Annotated[Model | None, typer.Option(
        help="Linear model: truck6 or vehicle15 (generic-truck vehicles), wagon42, freight25, "
             "loco17, loco21; default: the spec family's")] = None,
    truck: Annotated[Truck, typer.Option(help="Truck of the 6-DOF model")] = Truck.front,
    speed_max: Annotated[str, typer.Option(help="Highest speed scanned")] = "300 mph",
    units: Annotated[Units, typer.Option(help="Units of the tables and plots")] = Units.si,
    plot: Annotated[Path | None, typer.Option(
        help="Write the damping/frequency plot here (.png or .svg)")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print the result as JSON (SI)")] = False,
) -> None:
    """Eigenvalues vs speed, every named mode and the linear critical speed (MIT report
    App. C/E; Garg & Dukkipati ch. 7 for freight cars and locomotives)."""
    from pydantic import ValidationError

    from app.cli.inputs import load_spec
    from solver.stability import Options, analyze, resolve_model

    spec = load_spec(source, set_ or [])
    model_name = None if model is None else model.value
    try:
        resolve_model(spec, model_name)
    except ValueError as exc:
        raise typer.BadParameter(str(exc), param_hint="--model") from None
    try:
        options = Options(model=model_name, truck=truck.value, speed_max=speed_max)
    except ValidationError as exc:
        raise typer.BadParameter(str(exc), param_hint="--speed-max") from None
    result = analyze(spec, options)
    if plot is not None:
        from app.cli.figures import save
        from app.plots.analysis import damping_and_frequency

        save(damping_and_frequency(result, units.value), plot)
    if as_json:
        typer.echo(json.dumps(result.model_dump()))
        return
    _print_summary(result, units)


def _print_summary(result: StabilityResult, units: Units) -> None:
    if result.critical_speed is None:
        echo(f"stable up to {quantity(result.speed_max, 'm/s', units, '.1f')}")
    else:
        first = min(((m.critical_speed, m) for m in result.tracked_modes
                     if m.critical_speed is not None), key=lambda pair: pair[0], default=None)
        echo(f"critical speed {quantity(result.critical_speed, 'm/s', units)}, "
             f"{result.frequency_at_critical:.2f} Hz"
             + (f", {first[1].name}" if first is not None else "")
             + (" (kinematic instability)" if result.kinematic_instability else ""))
    print_table(CROSSINGS, ([c.speed, c.direction, c.frequency] for c in result.crossings),
                units, title="zero-damping crossings")
    modes = sorted(result.tracked_modes, key=lambda m: (m.critical_speed is None,
                                                        m.critical_speed or min(m.damping_ratio)))
    print_table(MODES, ([m.name, m.critical_speed, min(m.damping_ratio), m.frequency[-1]]
                        for m in modes), units, title="modes")
