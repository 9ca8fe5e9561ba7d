"""The optional ``forces`` block of ``POST /contact``: the creep forces of the wheelset at
one position (``solver.contact.creep_forces``), answered beside the contact report.

Quantities are numbers in SI or strings with units ("5 mm", "12 mrad", "10 kN", "2 m/s");
bad values are answered 422 naming ``forces.<field>`` and the rule.
"""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field

from app.errors import InvalidInput
from solver.contact.creep_forces import POISSON, SHEAR_MODULUS, WheelsetForces, creep_forces
from solver.contact.geometry import ContactTable
from solver.contact.report import ContactReport
from solver.creep import CreepLawName
from solver.units import to_si

YAW_LIMIT = 0.1
"""Largest |yaw| accepted (rad): the contact points are the unyawed wheelset's, a
small-angle view (docs/validation.md)."""
LIMITS = {"load": (0.0, 5.0e5, "N"), "speed": (0.0, 200.0, "m/s"),
          "shear_modulus": (1.0e9, 1.0e12, "Pa")}
"""Open lower and closed upper bounds of the positive quantities, SI."""


class ForcesRequest(BaseModel):
    """Where the wheelset is and how it is loaded, for its patch-by-patch creep forces."""

    model_config = ConfigDict(extra="forbid")

    y: str | float = Field(default="0 mm", description="Lateral displacement, towards the "
                                                       "left rail; within the contact table")
    yaw: str | float = Field(default="0 rad",
                             description=f"Yaw angle, counter-clockwise; |yaw| ≤ {YAW_LIMIT} rad")
    load: str | float = Field(default="10 kN", description="Vertical load per wheel (> 0)")
    speed: str | float = Field(default="2 m/s", description="Rolling speed (> 0)")
    friction: float = Field(default=0.3, gt=0, le=1.5, description="Coefficient of friction")
    creep_law: CreepLawName = Field(default="fastsim", description="Creep law")
    longitudinal_creepage: float = Field(
        default=0.0, ge=-1, le=1, description="Imposed ξ0 of the wheelset (0: pure rolling)")
    shear_modulus: str | float = Field(default=SHEAR_MODULUS,
                                       description="Shear modulus of wheel and rail")
    poisson: float = Field(default=POISSON, ge=0, le=0.5, description="Poisson's ratio")


class ContactForcesReport(ContactReport):
    """The contact report and, when the request asked for them, the creep forces."""

    forces: WheelsetForces | None = Field(
        default=None, description="Creep forces at the requested position (SI)")


def _value(request: ForcesRequest, name: str, unit: str) -> float:
    try:
        return to_si(getattr(request, name), unit)
    except ValueError as exc:
        raise InvalidInput([(f"forces.{name}", str(exc))]) from None


def _bounded(request: ForcesRequest, name: str) -> float:
    low, high, unit = LIMITS[name]
    value = _value(request, name, unit)
    if not low < value <= high:
        raise InvalidInput([(f"forces.{name}",
                             f"must lie in ({low:g}, {high:g}] {unit}, got {value:g}")])
    return value


def with_forces(report: ContactReport, table: ContactTable | None,
                request: ForcesRequest | None) -> ContactForcesReport:
    """``report`` with the creep forces of ``request`` on ``table`` (none if not asked; a Δr
    report has no table, and the request model refuses ``forces`` with ``delta_r``)."""
    answer = ContactForcesReport(**dict(report))
    if request is None or table is None:
        return answer
    yaw = _value(request, "yaw", "rad")
    if abs(yaw) > YAW_LIMIT:
        raise InvalidInput([("forces.yaw", f"|yaw| must not exceed {YAW_LIMIT} rad")])
    y = _value(request, "y", "m")
    try:
        answer.forces = creep_forces(
            table, y=y, yaw=yaw, normal_load=_bounded(request, "load"),
            speed=_bounded(request, "speed"), friction=request.friction,
            creep_law=request.creep_law, shear_modulus=_bounded(request, "shear_modulus"),
            poisson=request.poisson, longitudinal_creepage=request.longitudinal_creepage)
    except ValueError as exc:
        raise InvalidInput([("forces.y", str(exc))]) from None
    return answer
