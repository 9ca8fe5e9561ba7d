"""Rolling radius difference tables Δr(y) as measuring devices and other tools export them.

A CSV of two columns, lateral displacement y and Δr = r_L - r_R, in mm by default (header
and comment lines before the data are skipped; separators as ``profiles.numeric_rows``).
A header of ``field [unit]`` cells (as ``raildyn contact --csv`` writes: ``y [m]``, ...,
``Δr [m]``, ...) names the columns and their units: the ``y`` and ``Δr`` columns are read
in the units they state, whatever other columns the file has.
A jump in Δr is two rows with the same y (the values left and right of it), which
``solver.contact.conicity`` treats exactly. Rows are checked and a bad one is named by its
line: y must not decrease (and not repeat more than once), neighbouring rows at most
``MAX_STEP`` apart, values inside ``ENVELOPE``.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from solver.contact.profiles import Labels, ProfileError, numeric_rows
from solver.units import to_si

MAX_STEP = 1.0e-3
"""Largest y step between neighbouring rows (m): EN 15302 work tabulates every 0.01-0.1 mm."""
ENVELOPE = (0.050, 0.050)
"""Plausible (|y| max, |Δr| max) in m: a wheelset's lateral play and the largest rolling
radius difference a flange gives."""


HEADER_CELL = re.compile(r"^\s*(?P<field>[^\[\]]*?)\s*\[(?P<unit>[^\[\]]+)\]\s*$")
"""A ``field [unit]`` header cell."""
FIELD_NAMES = {"y": ("y", "lateral displacement"),
               "Δr": ("δr", "delta_r", "delta r", "dr", "r_l - r_r", "rolling radius difference")}
"""Header names (lower case) of the two columns read."""


def parse_delta_r_csv(text: str, *, name: str, unit: float = 1.0e-3
                      ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """(y, Δr) in m from the text of a Δr CSV (module docstring); without a ``field [unit]``
    header ``unit`` is metres per file unit (default mm)."""
    header = _unit_header(text, name)
    if header is None:
        data, labels = numeric_rows(text, columns=2, name=name)
        y, delta_r = data[:, 0] * unit, data[:, 1] * unit
    else:
        (y_column, y_unit), (dr_column, dr_unit), columns = header
        data, labels = numeric_rows(text, columns=columns, name=name)
        y, delta_r = data[:, y_column] * y_unit, data[:, dr_column] * dr_unit
    _check(y, delta_r, labels, name)
    return y, delta_r


def _unit_header(text: str, name: str
                 ) -> tuple[tuple[int, float], tuple[int, float], int] | None:
    """((column, m per unit) of y, the same of Δr, number of columns) from the last line
    before the data if all its cells are ``field [unit]``; None if there is no such line.
    With two columns and names not recognised, the first is y and the second Δr."""
    line = _header_line(text)
    if line is None:
        return None
    separator = next((s for s in (",", ";", "\t") if s in line), None)
    cells = [HEADER_CELL.match(c) for c in (line.split(separator) if separator else [line])]
    if not cells or any(c is None for c in cells):
        return None
    fields = [(c["field"].strip().lower(), c["unit"].strip()) for c in cells if c is not None]
    found = {key: next((i for i, (f, _) in enumerate(fields) if f in names), None)
             for key, names in FIELD_NAMES.items()}
    if None in found.values() and len(fields) == 2:
        found = {"y": 0, "Δr": 1}
    missing = [key for key, column in found.items() if column is None]
    if missing:
        raise ProfileError(f"{name}: the header has no {' or '.join(missing)} column "
                           f"(found {', '.join(f for f, _ in fields)})")
    y_column, dr_column = found["y"], found["Δr"]
    assert y_column is not None and dr_column is not None  # none missing (checked above)
    return ((y_column, _metres(fields[y_column], name)),
            (dr_column, _metres(fields[dr_column], name)), len(fields))


def _header_line(text: str) -> str | None:
    """The last non-comment line before the first line that starts with a number."""
    header = None
    for line in text.splitlines():
        stripped = line.strip()
        if not stripped or stripped.startswith("#"):
            continue
        if re.match(r"[+-]?(\d|\.\d)", stripped):
            return header
        header = stripped
    return header


def _metres(field: tuple[str, str], name: str) -> float:
    """Metres per file unit of a column whose header states ``unit``."""
    label, unit = field
    try:
        return to_si(f"1 {unit}", "m")
    except ValueError:
        raise ProfileError(f"{name}: column {label!r} is in {unit!r}, not a length") from None


def read_delta_r_csv(path: str | Path, *, unit: float = 1.0e-3
                     ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """``parse_delta_r_csv`` of the file at ``path``."""
    path = Path(path)
    return parse_delta_r_csv(path.read_text(errors="replace"), name=path.name, unit=unit)


def checked_points(y: NDArray[np.float64], delta_r: NDArray[np.float64], *, name: str) -> None:
    """The checks of the module docstring for a Δr point list (labels 'point i')."""
    _check(np.asarray(y, dtype=float), np.asarray(delta_r, dtype=float),
           [f"point {i + 1}" for i in range(np.size(y))], name)


def _check(y: NDArray[np.float64], delta_r: NDArray[np.float64], labels: Labels, name: str) -> None:
    if y.size < 3:
        raise ProfileError(f"{name}: a Δr table needs at least 3 rows, got {y.size}")
    bad = np.flatnonzero(~(np.isfinite(y) & np.isfinite(delta_r)))
    if bad.size:
        raise ProfileError(f"{name}, {labels[bad[0]]}: values must be finite numbers")
    step = np.diff(y)
    problems = [
        (step < 0, "y decreases; rows must be in increasing y"),
        (np.concatenate([[False], (step[1:] == 0) & (step[:-1] == 0)]),
         "a third row at the same y; a jump is two rows (left and right value)"),
        (step > MAX_STEP,
         f"more than {MAX_STEP * 1e3:g} mm after the previous row (missing data?)"),
    ]
    for mask, message in problems:
        hit = np.flatnonzero(mask)
        if hit.size:
            raise ProfileError(f"{name}, {labels[hit[0] + 1]}: {message}")
    y_max, dr_max = ENVELOPE
    outside = np.flatnonzero((np.abs(y) > y_max) | (np.abs(delta_r) > dr_max))
    if outside.size:
        i = outside[0]
        raise ProfileError(f"{name}, {labels[i]}: (y, Δr) = ({y[i] * 1e3:.4g}, "
                           f"{delta_r[i] * 1e3:.4g}) mm lies outside |y| ≤ {y_max * 1e3:g} mm, "
                           f"|Δr| ≤ {dr_max * 1e3:g} mm (check the unit)")
