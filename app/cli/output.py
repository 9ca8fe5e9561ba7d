"""Tables and CSV files of the commands, in the unit system asked for.

Every column that has a unit shows it in its header, ``name [unit]``, escaped so rich does
not take ``[mph]`` for markup; values are converted from SI by ``app.plots.units``.
"""

from __future__ import annotations

import csv
import io
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from app.cli.choices import Units


@dataclass(frozen=True)
class Column:
    """A table or CSV column: name, SI unit of its values (None: text or counts), the
    display unit if fixed (else the system's), and the number format."""

    name: str
    si_unit: str | None = None
    unit: str | None = None
    digits: str = ".4g"

    def shown_unit(self, units: Units) -> str | None:
        from app.plots.units import display_unit

        if self.si_unit is None:
            return None
        return self.unit or display_unit(self.si_unit, units.value)

    def header(self, units: Units) -> str:
        from app.plots.units import pretty

        unit = self.shown_unit(units)
        return self.name if unit is None else f"{self.name} [{pretty(unit)}]"

    def value(self, value: Any, units: Units) -> Any:
        """The SI value in the column's unit (text and None unchanged)."""
        from app.plots.units import convert

        if self.si_unit is None or value is None or isinstance(value, str):
            return value
        return float(convert(value, self.si_unit, units.value, self.shown_unit(units)))

    def cell(self, value: Any, units: Units) -> str:
        """The value as table text ('-' for None; a tuple as 'a, b')."""
        if isinstance(value, tuple):
            return ", ".join(self.cell(v, units) for v in value)
        shown = self.value(value, units)
        if shown is None:
            return "-"
        if not isinstance(shown, float):
            return str(shown)
        from app.plots.units import number

        return number(shown, self.digits)


def print_table(columns: list[Column], rows: Iterable[list[Any]], units: Units,
                title: str | None = None) -> None:
    """A rich table with escaped ``name [unit]`` headers."""
    from rich.console import Console
    from rich.markup import escape
    from rich.table import Table

    table = Table(*(escape(c.header(units)) for c in columns), title=title)
    for row in rows:
        table.add_row(*(escape(c.cell(v, units)) for c, v in zip(columns, row, strict=True)))
    Console().print(table)


def echo(text: str) -> None:
    """A line of text (rich markup escaped)."""
    from rich.console import Console
    from rich.markup import escape

    Console().print(escape(text))


def csv_text(columns: list[Column], rows: Iterable[list[Any]], units: Units) -> str:
    """CSV with ``name [unit]`` headers and full-precision values in those units."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow([c.header(units).replace("²", "^2") for c in columns])
    for row in rows:
        writer.writerow([_csv_cell(c.value(v, units)) for c, v in zip(columns, row, strict=True)])
    return buffer.getvalue()


def _csv_cell(value: Any) -> str:
    if value is None:
        return ""
    return repr(value) if isinstance(value, float) else str(value)


def write_csv(path: Path, columns: list[Column], rows: Iterable[list[Any]], units: Units) -> None:
    path.write_text(csv_text(columns, rows, units))


def quantity(value: float | None, si_unit: str, units: Units, digits: str = ".2f",
             unit: str | None = None) -> str:
    """'53.94 m/s' or '120.7 mph': an SI value in the system's unit, with the unit ('-' for
    None)."""
    column = Column("", si_unit, unit, digits)
    return f"{column.cell(value, units)} {column.shown_unit(units)}"

