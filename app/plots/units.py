"""Display units: results are SI; tables, CSV files and plots show SI or imperial units.

One table (:data:`DISPLAY`) maps each SI unit the service produces to the unit shown in
each system, so a CLI table, a CSV column and a plot axis of the same quantity agree. A
display unit is written in the grammar of ``solver.units.to_si`` (``lbf·ft/rad``), so a
CSV header ``field [unit]`` can be read back; :func:`pretty` turns it into an axis label
(``kg·m²``). Plots scale values by an engineering prefix (:func:`engineering`) instead of
matplotlib's "1e6" offset.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np
import numpy.typing as npt

from solver.units import from_si

UnitSystem = Literal["si", "imperial"]


DISPLAY: dict[str, tuple[str, str]] = {
    # SI unit: (SI display, imperial display)
    "m/s": ("m/s", "mph"),
    "N": ("N", "lbf"),
    "J/m": ("N", "ft·lbf/ft"),  # contact-patch work per distance run (MIT Ch. 4)
    "N/m": ("N/m", "lbf/ft"),
    "N*m/rad": ("N·m/rad", "lbf·ft/rad"),
    "N*s/m": ("N·s/m", "lbf·s/ft"),
    "N*m*s/rad": ("N·m·s/rad", "lbf·ft·s/rad"),
    "N*m": ("N·m", "lbf·ft"),
    "kg": ("kg", "slug"),
    "kg*m**2": ("kg·m^2", "slug·ft^2"),
    "m": ("m", "in"),
    "rad": ("rad", "deg"),
    "degree": ("deg", "deg"),
    "W": ("W", "hp"),
    "Hz": ("Hz", "Hz"),
    "s": ("s", "s"),
    "1": ("1", "1"),
    "dimensionless": ("1", "1"),
    "deg": ("deg", "deg"),
}
"""Display unit of each SI unit, per system."""


def display_unit(si_unit: str, system: UnitSystem) -> str:
    """The unit a quantity of SI unit ``si_unit`` is shown in (itself if not tabulated)."""
    si, imperial = DISPLAY.get(si_unit, (si_unit, si_unit))
    return si if system == "si" else imperial


def csv_unit(si_unit: str, system: UnitSystem) -> str:
    """The unit of a CSV header ``field [unit]``: the display unit in the grammar of
    ``solver.units.to_si``, a dimensionless one as '-'."""
    unit = display_unit(si_unit, system)
    return "-" if unit in DIMENSIONLESS else unit


def convert(value: npt.ArrayLike, si_unit: str, system: UnitSystem,
            unit: str | None = None) -> npt.NDArray[np.float64]:
    """SI value(s) in the display unit of ``system`` (or in ``unit``)."""
    target = unit or display_unit(si_unit, system)
    factor = 1.0 if target in ("1", si_unit) else from_si(1.0, target.replace("·", "*"), si_unit)
    return np.asarray(value, dtype=float) * factor


DIMENSIONLESS = ("1", "dimensionless", "-")
"""How a dimensionless unit may come (SI unit strings, pint's name); it is shown as '-'."""


def pretty(unit: str) -> str:
    """An axis or table label for a display unit: squares as ², products with ·, a
    dimensionless unit as '-'."""
    if unit in DIMENSIONLESS:
        return "-"
    return unit.replace("**2", "²").replace("^2", "²").replace("*", "·")


def number(value: float, spec: str) -> str:
    """``format(value, spec)`` with a negative zero written as zero ('-0.000' → '0.000': a
    damping ratio of -2e-5 at the critical speed rounds to 0, not to a signed 0)."""
    text = format(value, spec)
    if text.startswith("-") and float(text) == 0:
        return text[1:]
    return text


SI_PREFIXES = ((1e9, "G"), (1e6, "M"), (1e3, "k"))
SI_PREFIXABLE = ("N", "W", "J", "Pa")


def engineering(values: npt.ArrayLike, unit: str) -> tuple[float, str]:
    """(factor, unit) that show ``values`` (in ``unit``) with at most three integer digits:
    N/m → MN/m, kg → t, lbf → kip; the unit unchanged when no prefix applies."""
    magnitude = float(np.nanmax(np.abs(values))) if np.size(values) else 0.0
    if not math.isfinite(magnitude) or magnitude < 1e3:
        return 1.0, unit
    if unit.startswith(SI_PREFIXABLE):
        factor, prefix = next((f, p) for f, p in SI_PREFIXES if magnitude >= f)
        return factor, prefix + unit
    if unit.startswith("lbf") and magnitude >= 1e4:
        return 1e3, "kip" + unit[3:]
    if unit.startswith("kg") and magnitude >= 1e4:
        return 1e3, "t" + unit[2:]
    return 1.0, unit


@dataclass(frozen=True)
class DisplayQuantity:
    """A result quantity with a fixed display unit per system (plots of results)."""

    si_unit: str
    si_display: tuple[str, str]  # (unit, label)
    imperial_display: tuple[str, str]

    def label(self, system: UnitSystem) -> str:
        return (self.si_display if system == "si" else self.imperial_display)[1]

    def __call__(self, value: npt.ArrayLike, system: UnitSystem) -> npt.NDArray[np.float64]:
        """SI value(s) converted to the unit shown in ``system``."""
        unit = (self.si_display if system == "si" else self.imperial_display)[0]
        return convert(value, self.si_unit, system, unit)


SPEED = DisplayQuantity("m/s", ("m/s", "m/s"), ("mph", "mph"))
WORK = DisplayQuantity("N", ("N", "N (= J/m)"), ("ft·lbf/ft", "ft·lbf/ft"))
FORCE = DisplayQuantity("N", ("kN", "kN"), ("lbf", "lbf"))
LENGTH = DisplayQuantity("m", ("mm", "mm"), ("in", "in"))
ANGLE = DisplayQuantity("rad", ("deg", "deg"), ("deg", "deg"))
SMALL_ANGLE = DisplayQuantity("rad", ("mrad", "mrad"), ("deg", "deg"))
