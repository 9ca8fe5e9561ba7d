"""``raildyn curving``: steady-state curving of a preset or spec file (MIT Ch. 4; the
locomotives and Garg's freight car as whole assembled vehicles)."""

from __future__ import annotations

import json
import math
from typing import TYPE_CHECKING, Annotated

import typer

from app.cli.choices import Direction, Units
from app.cli.output import Column, echo, print_table, quantity

if TYPE_CHECKING:  # the command imports the solver lazily (start-up time); these are types
    from solver.curving.result import CurvingResult


def _trucks_columns(units: Units) -> list[Column]:
    """Work in N (= J/m) or ft·lbf/ft; angle of attack in mrad or deg; excursion in mm or in."""
    si = units is Units.si
    work = "N" if si else "ft·lbf/ft"
    return [Column("truck"), Column("flanging-wheel work", "N", work, ".1f"),
            Column("total work", "N", work, ".1f"),
            Column("lead angle of attack", "rad", "mrad" if si else "deg", ".3f"),
            Column("lead lateral excursion", "m", "mm" if si else "in", ".3f"),
            Column("flanging wheel L/V", "1", digits=".3f")]


def curving_command(
    source: Annotated[str, typer.Argument(metavar="PRESET_OR_SPEC_FILE")],
    degree_of_curve: Annotated[float | None, typer.Option(
        help="Degree of curve D (0: tangent track)")] = None,
    radius: Annotated[str | None, typer.Option(help="Curve radius, e.g. '300 m'")] = None,
    direction: Annotated[Direction, typer.Option(
        help="Curve direction: right (the left rail outer, as MIT App. H) or left (the "
             "mirror image: the right wheels flange)")] = Direction.right,
    superelevation: Annotated[str, typer.Option(
        help="Track cant, angle or height: '3 deg', '6 in' (sin θ = h / 1.524 m)")] = "0 rad",
    cant_deficiency: Annotated[str | None, typer.Option(
        help="Angle or height, e.g. '3 deg', '75 mm', '3 in' (sin φd = h / 1.524 m)")] = None,
    speed: Annotated[str | None, typer.Option(help="e.g. '34 mph'")] = None,
    drive_torque: Annotated[str, typer.Option(help="Traction torque per wheelset")] = "0 N*m",
    buff_force: Annotated[str, typer.Option(help="Compressive coupler force")] = "0 N",
    carbody_lateral_force: Annotated[str, typer.Option(
        help="Lateral force on each half carbody, + towards the outer rail")] = "0 N",
    coupler_distance: Annotated[str | None, typer.Option(
        help="Coupler pivot distance from the carbody centre (default 1.25 × l_s)")] = None,
    misalignment: Annotated[list[str] | None, typer.Option(
        help="FIELD=VALUE wheelset misalignment, e.g. lead_yaw='2 mrad' (Fig. H.8)")] = None,
    coupled: Annotated[bool, typer.Option(
        help="Iterate the front/rear coupling (H-1..H-3)")] = False,
    set_: Annotated[list[str] | None, typer.Option("--set", help="FIELD=VALUE override")] = None,
    units: Annotated[Units, typer.Option(help="Units of the summary and table")] = Units.si,
    as_json: Annotated[bool, typer.Option("--json", help="Print the result as JSON (SI)")] = False,
) -> None:
    """Wheelset positions, contact forces, L/V and contact-patch work on a curve."""
    from pydantic import ValidationError

    from app.cli.inputs import load_spec, parse_assignments
    from solver import curving, families

    loaded = load_spec(source, set_ or [])
    try:
        families.require(loaded, "curving")
    except families.UnsupportedAnalysis as exc:
        raise typer.BadParameter(exc.message, param_hint="PRESET_OR_SPEC_FILE") from None
    curve = {name: value for name, value in (("degree_of_curve", degree_of_curve),
                                             ("radius", radius)) if value is not None}
    try:
        condition = curving.CurveCondition(
            **curve, direction=direction.value, superelevation=superelevation,
            cant_deficiency=cant_deficiency,
            speed=speed, drive_torque=drive_torque, buff_force=buff_force,
            carbody_lateral_force=carbody_lateral_force,
            coupler_distance=coupler_distance,
            misalignment=parse_assignments(misalignment or []), coupled=coupled)
        result = curving.analyze(loaded, condition)
    except ValidationError as exc:
        raise typer.BadParameter("; ".join(
            f"{'.'.join(map(str, e['loc'])) or 'curve'}: "
            f"{e['msg'].removeprefix('Value error, ')}" for e in exc.errors())) from None
    except ValueError as exc:
        raise typer.BadParameter(str(exc)) from None
    except curving.CurvingConvergenceError as exc:
        typer.echo(f"no equilibrium found: {exc}", err=True)
        raise typer.Exit(2) from None
    if as_json:
        typer.echo(json.dumps(result.model_dump()))
        return
    _print_summary(result, units)


def _print_summary(result: CurvingResult, units: Units) -> None:
    """The curve in one system: radius and cant deficiency as a height in mm (SI), or
    degree of curve and cant deficiency in inches (imperial). The height is h = 2b0·sin φ_d
    over the track's contact-point distance 2b0, as the input is converted."""
    from solver.curving.condition import TRACK_CONTACT_DISTANCE

    si = units is Units.si
    height = TRACK_CONTACT_DISTANCE * math.sin(result.cant_deficiency)
    speed = quantity(result.speed, "m/s", units, ".1f")
    deficiency = quantity(height, "m", units, ".1f" if si else ".2f", unit="mm" if si else "in")
    if result.radius is None:
        curve = "tangent track"
    elif si:
        curve = f"R = {result.radius:.1f} m"
    else:
        curve = f"{result.degree_of_curve:.2f}° curve"
    if result.radius is not None and result.direction == "left":
        curve += " (left-hand curve: the right wheels outer)"
    echo(f"{curve} at {speed}, cant deficiency {deficiency}")
    print_table(_trucks_columns(units), (
        [t.position, t.flanging_wheel_work, t.total_work, t.wheelsets[0].angle_of_attack,
         t.wheelsets[0].lateral_excursion, result.flanging_wheel(k).l_over_v]
        for k, t in enumerate(result.trucks)), units)
