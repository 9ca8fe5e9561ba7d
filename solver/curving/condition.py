"""The curve and running condition of a steady-state curving analysis (MIT report Chapter 4,
App. F and H): one definition used by the CLI, the service, its workers and the studies."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Annotated, Any, Literal

from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, WithJsonSchema, model_validator

from solver.stability.options import MAX_SPEED
from solver.units import Meters, MetersPerSecond, NewtonMeters, Newtons, Radians, to_si

MAX_CURVE_RADIUS = 1e6
"""Largest curve radius accepted, m (above, the track is straight for any vehicle; tangent
track is ``degree_of_curve: 0`` or ``radius: null``)."""

TRACK_CONTACT_DISTANCE = 60 * 0.0254
"""Contact-point distance 2b0 of the track over which a cant height is measured, m: 60 in
(1.524 m), the US practice of the report's sources, in which the FRA's 3 in of unbalance is
the φ_d < 0.05 g that the report quotes as the FRA limit (Sec. 4.3, Fig. 4.13, ref. [30])."""


def cant_angle(value: Any) -> float:
    """A cant or cant deficiency as an angle, rad: a number (rad), an angle ("3 deg") or a
    height over the track's contact points ("75 mm", "3 in"), sin φ = h / 2b0 with
    2b0 = :data:`TRACK_CONTACT_DISTANCE` (the rail heads' height difference over the
    hypotenuse between the contact points)."""
    if not isinstance(value, str):
        return to_si(value, "rad")
    try:
        return to_si(value, "rad")
    except ValueError:
        pass
    try:
        height = to_si(value, "m")
    except ValueError:
        raise ValueError(f"{value!r} is neither an angle (rad, deg) nor a cant height (mm, in)"
                         ) from None
    if not abs(height) < TRACK_CONTACT_DISTANCE:
        raise ValueError(f"a cant height of {value!r} is not below the contact-point distance "
                         f"2b0 = {TRACK_CONTACT_DISTANCE} m")
    return math.asin(height / TRACK_CONTACT_DISTANCE)


if TYPE_CHECKING:  # to mypy a cant is the float it validates to
    CantAngle = float
else:
    CantAngle = Annotated[float, BeforeValidator(cant_angle), WithJsonSchema({
        "anyOf": [{"type": "number"}, {"type": "string"}],
        "description": "SI value in rad, or an angle (\"3 deg\") or a cant height (\"3 in\", "
                       "\"75 mm\") with sin φ = h / 2b0, 2b0 = 1.524 m (60 in)",
        "x-unit": "rad"})]

CONDITION_AXES = {
    "degree_of_curve": "deg",
    "radius": "m",
    "superelevation": "rad",
    "speed": "m/s",
    "cant_deficiency": "rad",
}
"""Fields a study may vary per point (``curve.<field>`` axes) and their SI units."""

Direction = Literal["right", "left"]
"""Which way the track curves, seen in the direction of travel (MIT App. H: right)."""

COUNTERPARTS = {"degree_of_curve": "radius", "radius": "degree_of_curve",
                "speed": "cant_deficiency", "cant_deficiency": "speed"}
"""Each of these gives the same quantity as its counterpart: setting one clears the other."""


class Misalignment(BaseModel):
    """Wheelset offsets from their truck-frame positions, the same in both trucks (Fig. H.8)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    lead_lateral: Meters = Field(
        default=0.0, ge=-0.05, le=0.05, description="Lead wheelset lateral offset y1m, m")
    lead_yaw: Radians = Field(
        default=0.0, ge=-0.05, le=0.05, description="Lead wheelset yaw offset ψ1m, rad")
    trailing_lateral: Meters = Field(
        default=0.0, ge=-0.05, le=0.05, description="Trailing wheelset lateral offset y2m, m")
    trailing_yaw: Radians = Field(
        default=0.0, ge=-0.05, le=0.05, description="Trailing wheelset yaw offset ψ2m, rad")

    def as_tuple(self) -> tuple[float, float, float, float]:
        return (self.lead_lateral, self.lead_yaw, self.trailing_lateral, self.trailing_yaw)

    def mirrored(self) -> Misalignment:
        """The mirror image in the track's vertical centre plane: every lateral offset and
        yaw changes sign."""
        return Misalignment(**{name: -value for name, value in self.model_dump().items()})


class CurveCondition(BaseModel):
    """The curve by degree or radius (tangent track: ``degree_of_curve: 0`` or ``radius:
    null``), the condition by speed or cant deficiency (neither: balanced running), and the
    loads on the vehicle."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    kind: Literal["curving"] = Field(
        default="curving", description="Tag of the options type (always sent back)")
    degree_of_curve: float | None = Field(
        default=None, ge=0, lt=180,
        description="Degree of curve D = 2·asin(50 ft / R), deg; 0: tangent track")
    radius: Meters | None = Field(
        default=None, gt=0, le=MAX_CURVE_RADIUS,
        description="Curve radius instead of a degree of curve, m (at most 1e6); null without "
                    "a degree of curve: tangent track")
    direction: Direction = Field(
        default="right",
        description="Curve direction seen in the direction of travel: right (the left rail "
                    "outer, as MIT App. H) or left (the mirror image: the right rail outer, "
                    "its wheels the flanging ones); misalignment and results keep y positive "
                    "to the left")
    superelevation: CantAngle = Field(
        default=0.0, ge=0, lt=0.5,
        description="Track cant θ, rad: an angle (\"3 deg\") or a height (\"3 in\"), "
                    "sin θ = h / 2b0 over the track's contact-point distance 2b0 = 1.524 m "
                    "(60 in)")
    speed: MetersPerSecond | None = Field(
        default=None, ge=0, le=MAX_SPEED,
        description="Running speed, m/s (at most 300); needed on tangent track")
    cant_deficiency: CantAngle | None = Field(
        default=None, gt=-0.5, lt=0.5,
        description="Cant deficiency φd instead of a speed, rad: an angle (\"2 deg\") or a "
                    "height (\"3 in\"), sin φd = h / 2b0 over the track's contact-point "
                    "distance 2b0 = 1.524 m (60 in)")
    drive_torque: NewtonMeters = Field(
        default=0.0, gt=-1e6, lt=1e6,
        description="Traction (+) or braking (-) torque on every wheelset, N·m")
    carbody_lateral_force: Newtons = Field(
        default=0.0, gt=-1e7, lt=1e7,
        description="Lateral force on each half carbody, N (+ towards the outer rail: the "
                    "left one of a right-hand curve, the right one of a left-hand curve; "
                    "App. H's F_c)")
    buff_force: Newtons = Field(
        default=0.0, gt=-1e7, lt=1e7,
        description="Compressive (+) coupler force at each carbody end, N (pushes the ends "
                    "outwards by F·L_c/R)")
    coupler_distance: Meters | None = Field(
        default=None, gt=0, lt=50,
        description="Coupler pivot distance L_c from the carbody centre, m; null: 1.25 × the "
                    "truck-centre half distance")
    misalignment: Misalignment = Field(
        default_factory=Misalignment,
        description="Wheelset misalignment (Fig. H.8; y positive to the left, yaw "
                    "counter-clockwise, on curves of either direction)")
    coupled: bool = Field(
        default=False, description="Iterate the front/rear coupling through the carbody "
                                   "(App. H-1..H-3) instead of decoupled half-carbody models")

    @model_validator(mode="before")
    @classmethod
    def _null_radius_is_tangent_track(cls, data: Any) -> Any:
        """``radius: null`` given without a degree of curve is tangent track (D = 0)."""
        if (isinstance(data, dict) and "radius" in data and data["radius"] is None
                and data.get("degree_of_curve") is None):
            return {**data, "degree_of_curve": 0.0}
        return data

    @model_validator(mode="after")
    def _one_curve_one_condition(self) -> CurveCondition:
        if (self.degree_of_curve is None) == (self.radius is None):
            raise ValueError("give exactly one of degree_of_curve and radius (tangent track: "
                             "degree_of_curve 0 or radius null)")
        if self.speed is not None and self.cant_deficiency is not None:
            raise ValueError("give speed or cant_deficiency, not both")
        if self.tangent and self.speed is None:
            raise ValueError("on tangent track give the speed (no speed balances a cant "
                             "deficiency there)")
        return self

    @property
    def tangent(self) -> bool:
        """Straight track (degree of curve 0)."""
        return self.degree_of_curve == 0

    @property
    def sign(self) -> int:
        """+1 on a right-hand curve (κ > 0 in App. H.1.1's convention), -1 on a left-hand
        one."""
        return 1 if self.direction == "right" else -1

    def mirrored(self) -> CurveCondition:
        """The mirror image: the other direction, the misalignment mirrored; every other
        field is measured from the curve (cant, cant deficiency and the lateral forces
        towards its outer rail) and stays."""
        return self.model_copy(update={"direction": "left" if self.sign > 0 else "right",
                                       "misalignment": self.misalignment.mirrored()})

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
