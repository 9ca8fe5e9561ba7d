"""``raildyn contact WHEEL/RAIL --forces``: the creep forces of the wheelset at one position
(``solver.contact.creep_forces``), patch by patch, as a table, JSON (SI) or CSV."""

from __future__ import annotations

import json
from enum import StrEnum
from pathlib import Path
from typing import TYPE_CHECKING

import typer

from app.cli.choices import Units
from app.cli.output import Column, echo, print_table, write_csv

if TYPE_CHECKING:  # the solver is imported when the command runs (start-up time)
    from solver.contact.creep_forces import WheelsetForces
    from solver.contact.geometry import ContactTable


class CreepLaw(StrEnum):
    """Creep laws of ``solver.creep`` (``--help`` lists them)."""

    fastsim = "fastsim"
    polach = "polach"
    mit_heuristic = "mit-heuristic"
    kalker_linear = "kalker-linear"


def _columns(units: Units) -> list[Column]:
    length, force = ("mm", "kN") if units is Units.si else ("in", "lbf")
    return [Column("wheel"), Column("region"), Column("u wheel", "m", length, ".2f"),
            Column("u rail", "m", length, ".2f"), Column("x", "m", length, ".2f"),
            Column("δ", "rad", digits=".4f"), Column("a", "m", length, ".2f"),
            Column("b", "m", length, ".2f"), Column("ξ", "1", digits=".3e"),
            Column("η", "1", digits=".3e"), Column("φ", "1/m", digits=".4f"),
            Column("FN", "N", force, ".3f"), Column("FX", "N", force, ".3f"),
            Column("FS", "N", force, ".3f"), Column("MN", "N*m", digits=".2f")]


def _rows(result: WheelsetForces) -> list[list[object]]:
    return [[p.side, p.region, p.wheel_position, p.rail_position, p.longitudinal_position,
             p.contact_angle, p.semi_axis_longitudinal, p.semi_axis_lateral,
             p.longitudinal_creepage, p.lateral_creepage, p.spin_creepage, p.normal_force,
             p.longitudinal_force, p.lateral_force, p.spin_moment] for p in result.patches]


def show_forces(table: ContactTable, *, y: str, yaw: str, load: str, speed: str,
                friction: float, creep_law: CreepLaw, units: Units, as_json: bool,
                csv: Path | None) -> None:
    """Compute and print (or write) the creep forces; bad values are BadParameter naming
    their option."""
    from solver.contact.creep_forces import creep_forces
    from solver.units import to_si

    values = {}
    for option, text, unit in (("--y", y, "m"), ("--yaw", yaw, "rad"), ("--load", load, "N"),
                               ("--speed", speed, "m/s")):
        try:
            values[option] = to_si(text, unit)
        except ValueError as exc:
            raise typer.BadParameter(str(exc), param_hint=option) from None
    try:
        result = creep_forces(table, y=values["--y"], yaw=values["--yaw"],
                              normal_load=values["--load"], speed=values["--speed"],
                              friction=friction, creep_law=creep_law.value)
    except ValueError as exc:
        raise typer.BadParameter(str(exc), param_hint="--y/--load/--speed/--friction") from None
    if csv is not None:
        write_csv(csv, _columns(units), _rows(result), units)
    if as_json:
        typer.echo(json.dumps(result.model_dump()))
        return
    _print(result, units)


def _print(result: WheelsetForces, units: Units) -> None:
    force = Column("", "N", "kN" if units is Units.si else "lbf", ".3f")
    print_table(_columns(units), _rows(result), units,
                title=f"{result.creep_law}: y = {result.y * 1e3:.2f} mm, yaw = "
                      f"{result.yaw * 1e3:.2f} mrad, roll = {result.roll * 1e3:.3f} mrad, "
                      f"μ = {result.friction:g}")
    columns = [Column("wheel"), Column("X", "N", force.unit, ".3f"),
               Column("Y", "N", force.unit, ".3f"), Column("Q", "N", force.unit, ".3f"),
               Column("Y/Q", "1", digits=".3f")]
    print_table(columns, ([w.side, w.longitudinal, w.lateral, w.vertical,
                           w.lateral_to_vertical] for w in result.wheels), units,
                title="sums per wheel, track axes")
    x, lateral, z = (force.cell(v, units) for v in result.force)
    moment = Column("", "N*m", digits=".1f")
    echo(f"wheelset: X {x}, Y {lateral}, Z {z} {force.shown_unit(units)}; yaw moment "
         f"{moment.cell(result.moment[2], units)} {moment.shown_unit(units)}")
