"""Validated vehicle specifications (pydantic v2), SI inside, units at the boundary."""

from typing import Any

from solver.spec.base import SpecError, SpecModel
from solver.spec.vehicle import (
    Carbody,
    Interaxle,
    PrimarySuspension,
    SecondarySuspension,
    Steering,
    Truck,
    VehicleSpec,
    WheelRail,
    Wheelset,
)


def spec_class(data: dict[str, Any]) -> type[SpecModel]:
    """The spec class of a stored or submitted spec dictionary, by its ``kind``
    (``solver.families``; the default family when absent or unknown, whose validation then
    names the bad ``kind``)."""
    from solver.families import DEFAULT_KIND, FAMILIES

    return FAMILIES.get(data.get("kind", DEFAULT_KIND), FAMILIES[DEFAULT_KIND]).spec_class


__all__ = [
    "Carbody",
    "Interaxle",
    "PrimarySuspension",
    "SecondarySuspension",
    "SpecError",
    "SpecModel",
    "Steering",
    "Truck",
    "VehicleSpec",
    "WheelRail",
    "Wheelset",
    "spec_class",
]
