"""``raildyn contact WHEEL/RAIL`` and ``raildyn conicity --delta-r FILE``: equivalent conicity
(EN 15302) and contact of a wheelset on a track, as tables with units and an optional plot."""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from app.cli.choices import Units
from app.cli.contact_forces import CreepLaw, show_forces
from app.cli.output import Column, echo, print_table, quantity, write_csv

if TYPE_CHECKING:  # the commands import the solver lazily (start-up time); these are types
    from numpy.typing import ArrayLike

    from solver.contact.report import ContactFunctions, ContactReport

FUNCTIONS = [Column("y", "m"), Column("roll", "rad"), Column("rolling radius left", "m"),
             Column("rolling radius right", "m"), Column("Δr", "m"),
             Column("contact angle left", "rad"), Column("contact angle right", "rad")]
"""The contact functions as CSV columns (Δr = r_left − r_right)."""


def parse_inclination(text: str) -> float:
    """Rail inclination (rad) from '1/40', '1:40', an angle with units ('0.025 rad') or a
    plain number (rad)."""
    from solver.units import to_si

    for separator in ("/", ":"):
        if separator in text:
            rise, run = text.split(separator, 1)
            try:
                return math.atan(float(rise) / float(run))
            except (ValueError, ZeroDivisionError):
                raise ValueError(f"inclination {text!r}: expected a ratio such as 1/40") from None
    return to_si(text, "rad")


def _length(text: str | None) -> float | None:
    from solver.units import to_si

    return None if text is None else to_si(text, "m")


def _amplitudes(texts: list[str] | None) -> tuple[float, ...]:
    from solver.contact.report import DEFAULT_AMPLITUDES
    from solver.units import to_si

    return tuple(to_si(a, "m") for a in texts or []) or DEFAULT_AMPLITUDES


AmplitudeOption = Annotated[list[str] | None, typer.Option(
    help="Wheelset amplitude for the equivalent conicity (repeatable; default 1..6 mm)")]
PlotOption = Annotated[Path | None, typer.Option(
    help="Write Δr(y), the left and right contact angles δ(y) and tan γe(ŷ) to this PNG or "
         "SVG file")]
JsonOption = Annotated[bool, typer.Option("--json", help="Print the report as JSON (SI)")]
UnitsOption = Annotated[Units, typer.Option(help="Units of the tables, CSV and plot text")]


def contact(
    pair: Annotated[str, typer.Argument(metavar="WHEEL/RAIL",
                                        help="e.g. s1002/uic60, aar-1-20-new/worn-rail, or "
                                             "paths to .prw/.prr/.csv/.whl/.ban files (left "
                                             "side, and right unless given)")],
    wheel_right: Annotated[str | None, typer.Option(
        help="Right wheel profile (name or file), if not the left one")] = None,
    rail_right: Annotated[str | None, typer.Option(
        help="Right rail profile (name or file), if not the left one")] = None,
    gauge: Annotated[str, typer.Option(help="Track gauge")] = "1435 mm",
    inclination: Annotated[str | None, typer.Option(
        help="Rail inclination: 1/40, 1:20, '0.025 rad' (default: uic60 1/40, worn-rail 0)")
    ] = None,
    gauge_depth: Annotated[str | None, typer.Option(
        help="Gauge point below the top of rail (default: uic60 14 mm, worn-rail 5/8 in)")
    ] = None,
    back_to_back: Annotated[str | None, typer.Option(
        help="Back-to-back distance of the wheels (default 1360 mm for S1002 and files)")
    ] = None,
    wheel_diameter_difference: Annotated[str, typer.Option(
        help="Left minus right wheel diameter at the profile origins")] = "0 mm",
    amplitude: AmplitudeOption = None,
    y_max: Annotated[str, typer.Option(help="Largest tabulated lateral displacement")] = "12 mm",
    functions: Annotated[bool, typer.Option("--functions", help="Include the tabulated "
                                            "contact functions")] = False,
    plot: PlotOption = None,
    csv: Annotated[Path | None, typer.Option(
        "--csv", help="Write the contact functions (y, Δr, contact angles) as CSV here")] = None,
    units: UnitsOption = Units.si,
    as_json: JsonOption = False,
    table_out: Annotated[Path | None, typer.Option(
        "--table-out", help="Write the pair's contact table (constraint functions, SI) to "
                            "this .csv or .json file, the format wheel_rail.geometry reads; "
                            "--y-max '15 mm' gives the grid curving uses")] = None,
    forces: Annotated[bool, typer.Option(
        "--forces", help="Print the creep forces at --y/--yaw patch by patch instead (--json, "
                         "--csv write them)")] = False,
    y: Annotated[str, typer.Option("--y", help="Lateral displacement for --forces")] = "0 mm",
    yaw: Annotated[str, typer.Option("--yaw", help="Yaw angle for --forces")] = "0 mrad",
    load: Annotated[str, typer.Option(help="Vertical load per wheel for --forces")] = "10 kN",
    speed: Annotated[str, typer.Option(help="Rolling speed for --forces")] = "2 m/s",
    friction: Annotated[float, typer.Option(help="Coefficient of friction for --forces")
                        ] = 0.3,
    creep_law: Annotated[CreepLaw, typer.Option(help="Creep law for --forces")
                         ] = CreepLaw.fastsim,
) -> None:
    """Equivalent conicity (EN 15302), equilibrium, contact and flange contact of a wheelset."""
    from solver.contact import table_io
    from solver.contact.report import PairNames, grid_nodes, pair_table, table_report
    from solver.contact.table import ConstraintTable
    from solver.units import to_si

    try:
        names = PairNames.parse(pair, wheel_right=wheel_right, rail_right=rail_right)
        half_width = to_si(y_max, "m")
        table = pair_table(
            names, gauge=to_si(gauge, "m"),
            inclination=None if inclination is None else parse_inclination(inclination),
            gauge_depth=_length(gauge_depth), back_to_back=_length(back_to_back),
            wheel_diameter_difference=to_si(wheel_diameter_difference, "m"),
            y_max=half_width, n=grid_nodes(half_width))
        report = table_report(table, names.all(), amplitudes=_amplitudes(amplitude),
                              include_functions=functions or plot is not None or csv is not None)
    except (ValueError, KeyError) as exc:
        raise typer.BadParameter(str(exc).strip("'\""), param_hint="WHEEL/RAIL") from None
    if table_out is not None:
        try:
            table_io.write(ConstraintTable.of(table, pair), table_out)
        except (ValueError, OSError) as exc:
            raise typer.BadParameter(str(exc), param_hint="--table-out") from None
    if forces:
        show_forces(table, y=y, yaw=yaw, load=load, speed=speed, friction=friction,
                    creep_law=creep_law, units=units, as_json=as_json, csv=csv)
        return
    f = report.functions
    if csv is not None and f is not None:
        write_csv(csv, FUNCTIONS, _function_rows(f), units)
    if plot is not None and f is not None:
        delta_r = [left - right for left, right in zip(f.rolling_radius_left,
                                                       f.rolling_radius_right, strict=True)]
        _write_plot(plot, f.y, delta_r, f"{_pair_title(report)}, gauge "
                    f"{quantity(report.gauge, 'm', units, '.1f', _length_unit(units))}",
                    (f.contact_angle_left, f.contact_angle_right))
    if not functions:
        report = report.model_copy(update={"functions": None})
    if as_json:
        typer.echo(json.dumps(report.model_dump()))
        return
    _print_summary(report, units)


def _function_rows(f: ContactFunctions) -> list[list[float]]:
    return [[y, roll, rl, rr, rl - rr, dl, dr] for y, roll, rl, rr, dl, dr in zip(
        f.y, f.roll, f.rolling_radius_left, f.rolling_radius_right, f.contact_angle_left,
        f.contact_angle_right, strict=True)]


def conicity(
    delta_r: Annotated[Path, typer.Option(
        "--delta-r", help="CSV of y and Δr = r_L - r_R: 'field \\[unit]' headers as "
                          "`raildyn contact --csv` writes (its y and Δr columns are read), "
                          "or two columns in mm; a jump is two rows at one y "
                          "(sample: examples/delta-r-s1002-uic60.csv)",
        exists=True, dir_okay=False)],
    amplitude: AmplitudeOption = None,
    plot: Annotated[Path | None, typer.Option(
        help="Write Δr(y) and tan γe(ŷ) (EN 15302 and harmonic) to this PNG or SVG file")
    ] = None,
    units: UnitsOption = Units.si,
    as_json: JsonOption = False,
) -> None:
    """Equivalent conicity (EN 15302) from a measured or exported Δr(y) table."""
    from solver.contact.delta_r import read_delta_r_csv
    from solver.contact.report import delta_r_report

    try:
        y, values = read_delta_r_csv(delta_r)
        report = delta_r_report(y, values, amplitudes=_amplitudes(amplitude))
    except ValueError as exc:
        raise typer.BadParameter(str(exc), param_hint="--delta-r") from None
    if plot is not None:
        _write_plot(plot, y, values, f"Δr from {delta_r.name}")
    if as_json:
        typer.echo(json.dumps(report.model_dump()))
        return
    _print_summary(report, units)


def _pair_title(report: ContactReport) -> str:
    wheels = report.wheel if report.wheel_right == report.wheel else (
        f"{report.wheel} | {report.wheel_right}")
    rails = report.rail if report.rail_right == report.rail else (
        f"{report.rail} | {report.rail_right}")
    return f"{wheels} on {rails}"


def _write_plot(path: Path, y: ArrayLike, delta_r: ArrayLike, title: str,
                contact_angle: tuple[ArrayLike, ArrayLike] | None = None) -> None:
    from app.plots.contact import conicity_figure
    from app.plots.render import render

    image_format = path.suffix.lower().lstrip(".")
    if image_format not in ("png", "svg"):
        raise typer.BadParameter("the plot file must end in .png or .svg", param_hint="--plot")
    figure = conicity_figure(y, delta_r, title=title, contact_angle=contact_angle)
    path.write_bytes(render(figure, "png" if image_format == "png" else "svg"))


def inclination_ratio(angle: float) -> str:
    """A rail inclination as engineers write it: '1:40' (or 'vertical')."""
    return "vertical" if abs(angle) < 1e-9 else f"1:{1 / math.tan(angle):.0f}"


def _length_unit(units: Units) -> str:
    return "mm" if units is Units.si else "in"


def _print_summary(report: ContactReport, units: Units) -> None:
    length, digits = _length_unit(units), (".3f" if units is Units.si else ".4f")

    def size(value: float | None, fmt: str = digits) -> str:
        return quantity(value, "m", units, fmt, length)

    if report.source == "profiles":
        assert report.inclination is not None  # a profile pair's report has its layout
        gauge = size(report.gauge, ".1f" if units is Units.si else ".3f")
        echo(f"{_pair_title(report)}: gauge {gauge}, "
             f"rail inclination {inclination_ratio(report.inclination)}, "
             f"wheel offset {size(report.wheel_offset)}, "
             f"diameter difference {size(report.wheel_diameter_difference or 0.0)}")
    echo(f"equilibrium offset y0 = {size(report.equilibrium_offset)}, "
         f"nominal conicity {report.nominal_conicity:.4f}, amplitudes up to "
         f"{size(report.largest_amplitude)}")
    columns = [Column("amplitude ŷ", "m", length, ".2f" if units is Units.si else ".3f"),
               Column("tan γe EN 15302", "1", digits=".4f"),
               Column("harmonic", "1", digits=".4f"),
               Column("turning points", "m", length, digits)]
    print_table(columns, ([r.amplitude, r.value, r.harmonic,
                           (r.left_turning_point, r.right_turning_point)]
                          for r in report.equivalent_conicity), units)
    c = report.centred
    if c is not None:
        angle = quantity(c.contact_angle, "rad", units, ".4f",
                         "rad" if units is Units.si else "deg")
        echo(f"at equilibrium (left wheel): r = {size(c.rolling_radius)}, δ = {angle}, "
             f"a = {size(c.lateral_position, '.1f' if units is Units.si else '.3f')}")
    if report.source != "profiles":
        return
    if report.flange_contact_displacement is None:
        echo("no flange contact within the table")
    else:
        echo(f"flange contact ({report.flange_contact}) at y = "
             f"{size(report.flange_contact_displacement)}")
