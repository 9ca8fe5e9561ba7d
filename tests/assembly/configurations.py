"""The families the assembled model covers: for each configuration its presets, the
hand-derived model and the assembly function, and the ±30 % random specs of the tests."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from solver import presets
from solver.assembly import VehicleModel, locomotive, mit, three_piece
from solver.mechanics.system import LinearSystem
from tests.reference import freight25, truck6, vehicle15
from tests.reference import locomotive as loco


@dataclass(frozen=True)
class Configuration:
    name: str
    presets: tuple[str, ...]
    hand_derived: Callable[[Any], LinearSystem]
    assembled: Callable[[Any], VehicleModel]


MIT = tuple(n for n in presets.names() if n.startswith("mit-"))
CONFIGURATIONS = [
    Configuration("truck6-front", MIT, truck6.model, mit.truck6),
    Configuration("truck6-rear", MIT, lambda s: truck6.model(s, "rear"),
                  lambda s: mit.truck6(s, "rear")),
    Configuration("vehicle15", MIT, vehicle15.model, mit.vehicle15),
    Configuration("loco17", ("locomotive-4axle",), loco.model, locomotive.locomotive),
    Configuration("loco21", ("locomotive-6axle",), loco.model, locomotive.locomotive),
    Configuration("freight25", ("freight-three-piece",), freight25.model,
                  three_piece.freight_car),
]
BY_NAME = {c.name: c for c in CONFIGURATIONS}
PRESET_CASES = [(c.name, p) for c in CONFIGURATIONS for p in c.presets]
RANDOM_SETS = 24
SPREAD = 0.3


def perturbed(data: Any, rng: np.random.Generator) -> Any:
    """Every float of a spec dictionary times a uniform factor in [1 - 0.3, 1 + 0.3]."""
    if isinstance(data, dict):
        return {key: perturbed(value, rng) for key, value in data.items()}
    if isinstance(data, float):
        return data * rng.uniform(1 - SPREAD, 1 + SPREAD)
    return data


def random_specs(configuration: Configuration, seed: int = 25) -> list[Any]:
    """``RANDOM_SETS`` specs around the configuration's presets (cycled), seeded."""
    rng = np.random.default_rng(seed)
    specs = []
    for k in range(RANDOM_SETS):
        base = presets.load(configuration.presets[k % len(configuration.presets)])
        specs.append(type(base).parse(perturbed(base.model_dump(mode="json"), rng)))
    return specs


def in_order_of(system: LinearSystem, dofs: tuple[str, ...]) -> dict[str, np.ndarray]:
    """The five matrices of ``system`` with rows and columns permuted to ``dofs``."""
    index = np.ix_(*[[system.dofs.index(d) for d in dofs]] * 2)
    return {name: getattr(system, name)[index] for name in MATRICES}


MATRICES = ("mass", "damping_suspension", "damping_creep", "damping_gyro", "stiffness")
