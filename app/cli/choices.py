"""Fixed choices of the command-line options, as enums so ``--help`` lists them.

Kept free of heavy imports: ``raildyn --help`` loads this module.
"""

from __future__ import annotations

from enum import StrEnum


class Units(StrEnum):
    """Unit system of tables, CSV files and plots (JSON stays SI)."""

    si = "si"
    imperial = "imperial"


class Model(StrEnum):
    """Linear stability model (``solver.stability`` families)."""

    truck6 = "truck6"
    vehicle15 = "vehicle15"
    wagon42 = "wagon42"
    freight25 = "freight25"
    loco17 = "loco17"
    loco21 = "loco21"


class Direction(StrEnum):
    """Curve direction seen in the direction of travel (``solver.curving.CurveCondition``)."""

    right = "right"
    left = "left"


class Truck(StrEnum):
    """Truck of the 6-DOF model."""

    front = "front"
    rear = "rear"
