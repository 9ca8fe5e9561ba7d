"""The curve and running condition of a steady-state curving analysis (MIT report Chapter 4,
App. F and H): one definition used by the CLI, the service, its workers and the studies."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from solver.stability.options import MAX_SPEED
from solver.units import Quantity

MAX_CURVE_RADIUS = 1e6
"""Largest curve radius accepted, m (above, the track is straight for any vehicle)."""

CONDITION_AXES = {
    "degree_of_curve": "degree",
    "radius": "m",
    "superelevation": "rad",
    "speed": "m/s",
    "cant_deficiency": "rad",
}
"""Fields a study may vary per point (``curve.<field>`` axes) and their SI units."""

COUNTERPARTS = {"degree_of_curve": "radius", "radius": "degree_of_curve",
                "speed": "cant_deficiency", "cant_deficiency": "speed"}
"""Each of these gives the same quantity as its counterpart: setting one clears the other."""


class Misalignment(BaseModel):
    """Wheelset offsets from their truck-frame positions, the same in both trucks (Fig. H.8)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    lead_lateral: Quantity("m") = Field(  # type: ignore[valid-type]
        default=0.0, ge=-0.05, le=0.05, description="Lead wheelset lateral offset y1m, m")
    lead_yaw: Quantity("rad") = Field(  # type: ignore[valid-type]
        default=0.0, ge=-0.05, le=0.05, description="Lead wheelset yaw offset ψ1m, rad")
    trailing_lateral: Quantity("m") = Field(  # type: ignore[valid-type]
        default=0.0, ge=-0.05, le=0.05, description="Trailing wheelset lateral offset y2m, m")
    trailing_yaw: Quantity("rad") = Field(  # type: ignore[valid-type]
        default=0.0, ge=-0.05, le=0.05, description="Trailing wheelset yaw offset ψ2m, rad")

    def as_tuple(self) -> tuple[float, float, float, float]:
        return (self.lead_lateral, self.lead_yaw, self.trailing_lateral, self.trailing_yaw)


class CurveCondition(BaseModel):
    """The curve by degree or radius, the condition by speed or cant deficiency (neither:
    balanced running), and the loads on the vehicle."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    kind: Literal["curving"] = Field(
        default="curving", description="Tag of the options type (always sent back)")
    degree_of_curve: float | None = Field(
        default=None, gt=0, lt=180, description="Degree of curve D = 2·asin(50 ft / R), deg")
    radius: Quantity("m") | None = Field(  # type: ignore[valid-type]
        default=None, gt=0, le=MAX_CURVE_RADIUS,
        description="Curve radius instead of a degree of curve, m (at most 1e6)")
    superelevation: Quantity("rad") = Field(  # type: ignore[valid-type]
        default=0.0, ge=0, lt=0.5, description="Track cant angle θ, rad (e.g. \"3 deg\")")
    speed: Quantity("m/s") | None = Field(  # type: ignore[valid-type]
        default=None, ge=0, le=MAX_SPEED, description="Running speed, m/s (at most 300)")
    cant_deficiency: Quantity("rad") | None = Field(  # type: ignore[valid-type]
        default=None, gt=-0.5, lt=0.5, description="Cant deficiency φd instead of a speed, rad")
    drive_torque: Quantity("N*m") = Field(  # type: ignore[valid-type]
        default=0.0, gt=-1e6, lt=1e6,
        description="Traction (+) or braking (-) torque on every wheelset, N·m")
    buff_force: Quantity("N") = Field(  # type: ignore[valid-type]
        default=0.0, gt=-1e7, lt=1e7,
        description="Compressive (+) coupler force at each carbody end, N (pushes the ends "
                    "outwards by F·L_c/R)")
    coupler_distance: Quantity("m") | None = Field(  # type: ignore[valid-type]
        default=None, gt=0, lt=50,
        description="Coupler pivot distance L_c from the carbody centre, m; null: 1.25 × the "
                    "truck-centre half distance")
    misalignment: Misalignment = Field(
        default_factory=Misalignment, description="Wheelset misalignment (Fig. H.8)")
    coupled: bool = Field(
        default=False, description="Iterate the front/rear coupling through the carbody "
                                   "(App. H-1..H-3) instead of decoupled half-carbody models")

    @model_validator(mode="after")
    def _one_curve_one_condition(self) -> CurveCondition:
        if (self.degree_of_curve is None) == (self.radius is None):
            raise ValueError("give exactly one of degree_of_curve and radius")
        if self.speed is not None and self.cant_deficiency is not None:
            raise ValueError("give speed or cant_deficiency, not both")
        return self

    def at(self, changes: dict[str, float]) -> CurveCondition:
        """The condition with some of :data:`CONDITION_AXES` replaced (a study point); a
        replaced field's counterpart (radius for degree_of_curve, ...) is cleared."""
        update: dict[str, Any] = {COUNTERPARTS[name]: None for name in changes
                                  if name in COUNTERPARTS and COUNTERPARTS[name] not in changes}
        update.update(changes)
        return self.model_validate({**self.model_dump(), **update})

    def arguments(self) -> dict[str, Any]:
        """Keyword arguments of :func:`solver.curving.analyze`."""
        return {**self.model_dump(exclude={"kind", "misalignment"}),
                "misalignment": self.misalignment.as_tuple()}
