"""Serialisable results of the steady-state curving analysis (SI units)."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, Field, computed_field

ContactType = Literal["tread", "flange", "two-point"]
"""A wheel's contact: one point on the tread or the flange region, or two separate points."""

class PatchResult(BaseModel):
    """One contact patch (tread or flange) of one wheel."""

    region: Literal["tread", "flange"] = Field(description="Wheel region of the patch")
    normal_force: float = Field(description="Normal force, N")
    longitudinal_creepage: float = Field(description="ξx in the contact plane, -")
    lateral_creepage: float = Field(description="ξy in the contact plane, -")
    spin_creepage: float = Field(description="ξsp, 1/m")
    longitudinal_creep_force: float = Field(description="Creep force along ξx on the wheel, N")
    lateral_creep_force: float = Field(description="Creep force along ξy on the wheel, N")
    spin_creep_moment: float = Field(description="Creep moment about the normal, N·m")
    work: float = Field(description="Frictional work per distance travelled, N (= J/m)")
    contact_angle: float = Field(description="Contact-plane inclination to the track plane, rad")
    rolling_radius: float = Field(description="Rolling radius, m")


class WheelResult(BaseModel):
    """One wheel: its patches, resultant forces and the derailment quotient."""

    wheelset: int = Field(description="Wheelset of the truck counted from its lead (1), "
                                      "rearwards")
    side: Literal["left", "right"] = Field(
        description="Side seen in the direction of travel; the outer (high) rail's is the "
                    "result's outer_side (left on a right-hand curve)")
    contact: ContactType = Field(description="Contact type")
    lateral_force: float = Field(description="Lateral force of the rail on the wheel, N (+ left)")
    vertical_force: float = Field(description="Vertical force of the rail on the wheel, N")
    l_over_v: float = Field(description="|lateral| / vertical force, -")
    nadal_limit: float = Field(
        description="Nadal's (tan δ - μ)/(1 + μ tan δ) at the wheel's largest loaded contact angle")
    work: float = Field(description="Work of all the wheel's patches, N (= J/m)")
    patches: list[PatchResult] = Field(description="Loaded patches of the wheel")


class WheelsetResult(BaseModel):
    """One wheelset's position on the curve."""

    lateral_excursion: float = Field(description="Lateral offset from the track centre line, m")
    angle_of_attack: float = Field(description="Yaw relative to the local radial line, rad")
    spin_perturbation: float = Field(description="β: Ω = (1+β)V/r0, -")
    rail_displacement: list[float] = Field(description="Left, right rail lateral deflection, m")
    primary_lateral_stroke: float | None = Field(
        description="Primary lateral deflection, m; null for the whole assembled vehicles "
                    "(locomotives, freight car), which do not report it yet")
    primary_longitudinal_stroke: float | None = Field(
        description="Primary longitudinal deflection at the axlebox, d_p·(ψ_w - ψ_T), m; null "
                    "for the whole assembled vehicles")


class TruckResult(BaseModel):
    """One truck with the half carbody above it (App. H), or one truck of a whole
    assembled vehicle."""

    position: Literal["front", "rear"] = Field(description="Truck of the vehicle")
    flanging_wheel_work: float = Field(
        description="Work at the lead wheelset's outer wheel (left on a right-hand curve), N")
    total_work: float = Field(description="Work of all the truck's wheels, N (= J/m)")
    power: float = Field(description="Total work × speed, W")
    truck_lateral: float = Field(
        description="Truck lateral offset, m (App. H: from the wheelsets' chord; assembled "
                    "vehicles: the truck frame's (freight car: bolster's) from the track)")
    truck_yaw: float = Field(
        description="Truck yaw, rad (App. H: truck reference; assembled vehicles: the "
                    "frame's (bolster's) from the local tangent)")
    secondary_yaw_torque: float | None = Field(
        description="Secondary yaw torque on the truck, N·m; null for the whole assembled "
                    "vehicles, which do not report it yet")
    wheelsets: list[WheelsetResult] = Field(description="The truck's wheelsets, lead first")
    wheels: list[WheelResult] = Field(description="1L, 1R, 2L, 2R (, 3L, 3R) on curves of "
                                                  "either direction")
    power_balance_error: float = Field(
        description="|work - external power/V| / work over the wheelsets (F-33 check), -")
    continuation_steps: int = Field(description="Curvature steps the solver needed")


ElementType = Literal["coulomb", "clearance"]
ElementCondition = Literal["stuck", "sliding", "open", "closed"]


class ElementResult(BaseModel):
    """A Coulomb or clearance element of an assembled vehicle at the equilibrium."""

    name: str = Field(description="Element of the assembled model, e.g. bolster1.warp, "
                                  "truck1.bump_stop")
    type: ElementType = Field(
        description="coulomb: a stick stiffness in series with a slider; clearance: a gap "
                    "and a stop past it")
    state: ElementCondition = Field(
        description="stuck/sliding (coulomb: |k·δ| up to or beyond its limit), open/closed "
                    "(clearance: |δ| up to or beyond its gap)")
    deflection: float = Field(description="δ of the element, m or rad")
    force: float = Field(description="Force (N) or torque (N·m) of the element along δ, "
                                     "tension positive")


class CurvingResult(BaseModel):
    """Steady-state curving of the front and rear truck (the MIT truck: decoupled
    half-carbody models; the other families: one whole-vehicle equilibrium)."""

    type: Literal["curving"] = Field(default="curving", description="Result type (discriminator)")
    family: str = Field(default="generic-truck",
                        description="Spec kind of the vehicle (solver.families) that was solved")

    direction: Literal["right", "left"] = Field(
        default="right", description="Curve direction (lateral results: y positive to the "
                                     "left on either)")
    radius: float | None = Field(description="Curve radius, m; null on tangent track")
    degree_of_curve: float = Field(description="D = 2 asin(50 ft / R), deg; 0 on tangent track")
    cant_deficiency: float = Field(description="φ_d, rad")
    speed: float = Field(description="Forward speed, m/s")
    flanging_wheel_work: float = Field(description="Front truck flanging-wheel work, N")
    total_work: float = Field(description="Front truck total work, N (= J/m)")
    trucks: list[TruckResult] = Field(description="Front, rear truck")
    elements: list[ElementResult] | None = Field(
        default=None,
        description="The whole assembled vehicle's Coulomb and clearance elements at their "
                    "state (friction wedges, centre plates, warp, axle play, bump stops); "
                    "null for App. H's trucks")

    @computed_field(  # type: ignore[prop-decorator]  # pydantic's computed-field pattern; mypy does not type decorators over a property
        description="Side of the outer (high) rail and so of the flanging wheels: left on "
                    "a right-hand curve, right on a left-hand one")
    @property
    def outer_side(self) -> Literal["left", "right"]:
        return "left" if self.direction == "right" else "right"

    def flanging_wheel(self, truck: int = 0) -> WheelResult:
        """The outer wheel of the lead wheelset of truck ``truck`` (0 front, 1 rear)."""
        return next(w for w in self.trucks[truck].wheels
                    if w.wheelset == 1 and w.side == self.outer_side)
