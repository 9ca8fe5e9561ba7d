"""``wheel_rail.geometry``: where the wheel/rail constraint functions come from.

Either a profile pair (built-in names, tabulated by ``solver.contact.geometry``) or a contact
table (the report's own way, App. F.1.2: r, δ of both wheels against the lateral excursion),
given as a CSV/JSON file, as inline columns in the format of ``solver.contact.table_io``, or
by the name of a built-in table (``solver.contact.mit_tables``: the MIT report's geometries
rebuilt from its statements).
The table is read and validated when the spec is: a broken rule is a SpecError (HTTP 422)
naming the column.
"""

from __future__ import annotations

from typing import Any, Literal, cast

from pydantic import Field, PrivateAttr, model_validator

from solver.contact import mit_tables, table_io
from solver.contact.table import ConstraintTable, TableError
from solver.contact.tables import pair_constraints
from solver.file_access import check_file_allowed
from solver.spec.base import SpecModel


class ProfilePair(SpecModel):
    """Constraint functions computed from a built-in wheel and rail profile."""

    source: Literal["profiles"] = Field(description="Discriminator: a profile pair")
    wheel: str = Field(description="Built-in wheel profile, e.g. aar-1-20-new")
    rail: str = Field(description="Built-in rail profile, e.g. worn-rail")

    def table(self) -> ConstraintTable:
        try:
            return pair_constraints(self.wheel, self.rail)
        except KeyError as exc:
            raise ValueError(str(exc).strip("'\"")) from None


class ContactTableInput(SpecModel):
    """Constraint functions tabulated over the wheelset's lateral excursion: a file, inline
    columns (``{"y [m]": [...], "roll [rad]": [...], "left_tread_rolling_radius [m]": [...],
    ...}``, solver.contact.table_io) or a built-in table by name."""

    source: Literal["table"] = Field(description="Discriminator: a contact table")
    file: str | None = Field(default=None, description="Path of a .csv or .json table")
    columns: dict[str, list[float | None]] | None = Field(
        default=None, description="Inline columns 'quantity [unit]' -> values (null = missing)")
    builtin: str | None = Field(
        default=None, description=("Built-in table: " + ", ".join(mit_tables.names())
                                   + " (the MIT report's geometries, docs/validation.md)"))
    symmetry: Literal["symmetric", "asymmetric"] = Field(
        default="symmetric", description="Inline tables: mirrored left/right wheels, or not")
    name: str = Field(default="", description="Label of the table")
    _table: ConstraintTable | None = PrivateAttr(default=None)

    @model_validator(mode="after")
    def _read(self) -> ContactTableInput:
        if sum(v is not None for v in (self.file, self.columns, self.builtin)) != 1:
            raise ValueError("give one of 'file', 'columns' or 'builtin'")
        if self.file is not None:
            check_file_allowed(self.file, "contact table file")
        try:
            self._table = self._read_table()
        except KeyError as exc:
            raise ValueError(str(exc).strip("'\"")) from None
        except TableError as exc:
            raise ValueError(f"contact table: {exc}") from None
        except OSError as exc:
            raise ValueError(f"contact table file: {exc.strerror}: {self.file}") from None
        return self

    def _read_table(self) -> ConstraintTable:
        if self.builtin is not None:
            return mit_tables.builtin_table(self.builtin)
        if self.file is not None:
            return table_io.read(self.file)
        # columns is the one given when file and builtin are not (checked by _read)
        columns = cast("dict[str, list[Any]]", self.columns)
        return table_io.from_columns(columns, self.symmetry, self.name)

    def table(self) -> ConstraintTable:
        assert self._table is not None
        return self._table


Geometry = ProfilePair | ContactTableInput

