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
    """The spec class of a stored or submitted spec dictionary, by its ``kind`` and its
    family's configuration field (``solver.families.configuration_for``: a former kind is
    read as the configuration it was merged into; the default family when absent or
    unknown, whose validation then names the bad ``kind``)."""
    from solver.families import configuration_for

    return configuration_for(data)[1].spec_class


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
