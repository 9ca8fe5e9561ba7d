"""Built-in vehicle presets, named as in docs/conventions.md ("Presets").

``solver.presets.load(name)`` returns a validated spec; ``names()`` lists them.
Each preset keeps its source's original values (with units) and is converted exactly.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from solver.presets import chapter7, freight, mit
from solver.spec import SpecModel, VehicleSpec
from solver.spec.freight import FreightWagonSpec
from solver.spec.locomotive import LocomotiveSpec
from solver.spec.three_piece import ThreePieceFreightCarSpec


@dataclass(frozen=True)
class Preset:
    """A named spec recipe: where it comes from and how to build its dictionary."""

    name: str
    source: str
    build: Callable[[], dict[str, Any]]
    spec_class: type[SpecModel] = VehicleSpec

    def spec(self) -> SpecModel:
        data = {"name": self.name, "description": self.source, **self.build()}
        return self.spec_class.parse(data)


def _mit(name: str, source: str, build: Callable[[], dict[str, Any]]) -> Preset:
    return Preset(name, f"Wormley, Hedrick, Nagurka (1984): {source}", build)


_MIT_UNLOADED = [
    ("mit-conventional-new", "Table 2.3, conventional truck, new AAR 1/20 wheel",
     lambda loaded: mit.conventional("new", loaded)),
    ("mit-conventional-heumann", "Table 2.3, conventional truck, Heumann wheel",
     lambda loaded: mit.conventional("heumann", loaded)),
    ("mit-ssr-new", "Table 2.3, self-steered radial truck, new wheel",
     lambda loaded: mit.self_steered("new", loaded)),
    ("mit-ssr-heumann", "Table 2.3, self-steered radial truck, Heumann wheel",
     lambda loaded: mit.self_steered("heumann", loaded)),
    ("mit-fsr1-new", "FSR I (L type, k_px 7.0e4 lb/ft), k_b2 of Table 5.1 at 120 mph",
     lambda loaded: mit.forced_steered("fsr1", "new", loaded)),
    ("mit-fsr2-new", "FSR II (L type, k_px 1.0e3 lb/ft), k_b2 of Table 5.1 at 120 mph",
     lambda loaded: mit.forced_steered("fsr2", "new", loaded)),
    ("mit-fsr1-heumann", "FSR I, Heumann wheel, k_b2 for 120 mph by inverse design",
     lambda loaded: mit.forced_steered("fsr1", "heumann", loaded)),
    ("mit-fsr2-heumann", "FSR II, Heumann wheel, k_b2 for 120 mph by inverse design",
     lambda loaded: mit.forced_steered("fsr2", "heumann", loaded)),
]
"""The MIT designs (unloaded car, Table 2.3). Each also has a ``<name>-loaded`` twin with
the passenger payload of Table 2.3 (loaded minus unloaded weight): the car the report's
curving results are for (docs/validation.md, "Which car Chapter 4 curves")."""

LOADED_SUFFIX = "-loaded"


def _mit_pair(name: str, source: str, build: Callable[[bool], dict[str, Any]]
              ) -> list[Preset]:
    """The unloaded preset and its loaded twin (which curves on the rebuilt geometry of its
    wheel, :data:`solver.presets.mit.LOADED_GEOMETRY`)."""
    wheels = name.rsplit("-", 1)[1]
    return [_mit(name, source, lambda: build(False)),
            _mit(name + LOADED_SUFFIX, f"{source}; loaded car (Table 2.3 payload, 20,000 lb); "
                                       f"{mit.loaded_geometry_note(wheels)}",
                 lambda: build(True))]


_PRESETS: dict[str, Preset] = {
    p.name: p for entry in _MIT_UNLOADED for p in _mit_pair(*entry)
}


class UnknownPresetError(KeyError):
    """No preset of that name; the message lists the known names."""

    def __init__(self, name: str):
        self.name = name
        super().__init__(f"unknown preset {name!r}; known presets: {', '.join(names())}")

    def __str__(self) -> str:
        result: str = self.args[0]
        return result


def register(preset: Preset) -> None:
    """Add a preset (used by model families outside ``mit``, e.g. the freight wagon)."""
    _PRESETS[preset.name] = preset


def names() -> list[str]:
    """Names of all built-in presets."""
    return list(_PRESETS)


def get(name: str) -> Preset:
    """The :class:`Preset` of that name."""
    try:
        return _PRESETS[name]
    except KeyError:
        raise UnknownPresetError(name) from None


def load(name: str) -> SpecModel:
    """Validated spec of the named preset."""
    return get(name).spec()


register(Preset("indian-freight-empty", "Kanoje, Sharma, Harsha (2017): Table 1, empty wagon",
                freight.indian_freight_empty, spec_class=FreightWagonSpec))
_CH7 = "Garg & Dukkipati ch. 7 (values cited or ASSUMED in solver/presets/chapter7.py)"
register(Preset("freight-three-piece",
                f"{_CH7}: 80-ton hopper, three-piece trucks, new AAR 1:20 wheels",
                chapter7.freight_three_piece, spec_class=ThreePieceFreightCarSpec))
register(Preset("locomotive-4axle", f"{_CH7}: four-axle road locomotive (GP38-2 class)",
                lambda: chapter7.locomotive(2), spec_class=LocomotiveSpec))
register(Preset("locomotive-6axle", f"{_CH7}: six-axle road locomotive (SD40-2 class)",
                lambda: chapter7.locomotive(3), spec_class=LocomotiveSpec))
