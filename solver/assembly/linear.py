"""The assembled configurations under the linear-model names of the stability analyses.

Each entry has the signature of a model builder of ``solver.stability.families``
(``(spec, truck, assumptions) -> LinearModel``; ``truck`` matters to truck6 only), so a
family's hand-derived model can be replaced by its assembled one entry by entry.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from solver.assembly import locomotive, mit, three_piece
from solver.mechanics.system import LinearSystem
from solver.stability.wheelrail import Assumptions

Builder = Callable[[Any, str, Assumptions], LinearSystem]

LINEAR_MODELS: dict[str, Builder] = {
    "truck6": lambda spec, truck, a: mit.truck6(spec, truck, a).linear_system(),
    "vehicle15": lambda spec, _truck, a: mit.vehicle15(spec, a).linear_system(),
    "loco17": lambda spec, _truck, a: locomotive.locomotive(spec, a).linear_system(),
    "loco21": lambda spec, _truck, a: locomotive.locomotive(spec, a).linear_system(),
    "freight25": lambda spec, _truck, a: three_piece.freight_car(spec, a).linear_system(),
}
"""Linear-model name -> the assembled model's linear system (loco17 and loco21 are the
same assembly: ``axles_per_truck`` of the spec decides)."""
