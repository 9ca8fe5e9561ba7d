"""Spec of a North American freight car on three-piece trucks (Garg & Dukkipati Sec. 7.3).

Eleven bodies, 25 degrees of freedom (``solver.assembly.three_piece``): carbody with lading,
two bolsters, four side frames, four wheelsets. Element counts: primary (adapter) elements
per axlebox (two per wheelset), spring-nest elements per side (two per truck), warp,
centre-plate yaw and side bearers per truck (side bearers per side). Friction snubbers and
centre-plate friction can be given as a friction force (torque) and an amplitude; they enter
the linear models as equivalent viscous dampers, c_eq = 4F/(πAω)
(``solver.mechanics.friction``), and the steady curving equilibrium as Coulomb elements: the
centre-plate friction torque limits the centre-plate yaw torque, ``warp_breakaway_moment``
the warp moment (docs/validation.md, "Coulomb and clearance elements"). Field names
follow the MIT vehicle's where the element is the same. All values SI; unit strings accepted.
"""

from __future__ import annotations

from typing import Any, ClassVar, Literal

from pydantic import Field, model_validator

from solver.mechanics.friction import equivalent_viscous_damping
from solver.spec.base import SpecModel, check_trucks_fit
from solver.spec.quantities import (
    Angle,
    Damping,
    Force,
    Inertia,
    Length,
    Mass,
    RotDamping,
    RotStiffness,
    Stiffness,
    Torque,
)
from solver.spec.vehicle import GRAVITY, Wheelset
from solver.spec.wheel_rail import LinearWheelRail
from solver.units import Hertz


class FrictionDamper(SpecModel):
    """A friction element given by its friction force and the motion it linearises for."""

    friction_force: Force = Field(ge=0, description="F, friction (slip) force, N")
    amplitude: Length = Field(gt=0, description="A, amplitude of the relative motion, m")
    frequency: Hertz = Field(
        gt=0, description="Frequency of the motion (e.g. the hunting frequency), Hz")

    @property
    def equivalent_damping(self) -> float:
        """c_eq = 4F/(πAω), N·s/m."""
        return equivalent_viscous_damping(self.friction_force, self.amplitude, self.frequency)


class RotaryFrictionDamper(SpecModel):
    """A rotary friction element (centre plate) by its friction torque and angular amplitude."""

    friction_torque: Torque = Field(ge=0, description="T, friction (slip) torque, N·m")
    amplitude: Angle = Field(gt=0, description="θ, amplitude of the relative yaw, rad")
    frequency: Hertz = Field(
        gt=0, description="Frequency of the motion (e.g. the hunting frequency), Hz")

    @property
    def equivalent_damping(self) -> float:
        """c_eq = 4T/(πθω), N·m·s/rad."""
        return equivalent_viscous_damping(self.friction_torque, self.amplitude, self.frequency)


class CarbodyWithLading(SpecModel):
    """Carbody with integral lading: lateral, yaw and roll."""

    mass: Mass = Field(gt=0, description="m_c, carbody mass with lading, kg")
    roll_inertia: Inertia = Field(gt=0, description="I_cx, roll moment of inertia, kg·m²")
    yaw_inertia: Inertia = Field(gt=0, description="I_cz, yaw moment of inertia, kg·m²")
    truck_center_half_distance: Length = Field(
        gt=0, description="L, half the distance between the bolster (truck) centres, m")
    cg_height_above_secondary: Length = Field(
        ge=0, description="h_c, carbody c.g. above the centre plate and side bearers, m")


class TruckBolster(SpecModel):
    """Truck bolster: lateral, roll and yaw."""

    mass: Mass = Field(gt=0, description="m_b, bolster mass, kg")
    roll_inertia: Inertia = Field(gt=0, description="I_bx, roll moment of inertia, kg·m²")
    yaw_inertia: Inertia = Field(gt=0, description="I_bz, yaw moment of inertia, kg·m²")


class SideFrame(SpecModel):
    """One side frame: lateral and longitudinal; it yaws with the chord of its wheelsets."""

    mass: Mass = Field(gt=0, description="m_s, side frame mass, kg")
    yaw_inertia: Inertia = Field(ge=0, description="I_sz, side frame yaw inertia, kg·m²")
    half_spacing: Length = Field(
        gt=0, description="d, half the lateral distance between the side frames (adapters "
                          "and spring nests sit on the side-frame centre lines), m")


class ThreePieceTruck(SpecModel):
    """Truck geometry."""

    half_wheelbase: Length = Field(gt=0, description="b, half the truck wheelbase, m")


class Adapter(SpecModel):
    """Primary suspension (bearing adapter in the side-frame pedestal), per axlebox."""

    longitudinal_stiffness: Stiffness = Field(ge=0, description="k_px per adapter, N/m")
    lateral_stiffness: Stiffness = Field(ge=0, description="k_py per adapter, N/m")
    yaw_stiffness: RotStiffness = Field(
        ge=0, description="k_pψ per adapter: wheelset yaw relative to the side frame, N·m/rad")
    longitudinal_damping: Damping = Field(default=0.0, ge=0, description="c_px per adapter, N·s/m")
    lateral_damping: Damping = Field(default=0.0, ge=0, description="c_py per adapter, N·s/m")
    yaw_damping: RotDamping = Field(default=0.0, ge=0, description="c_pψ per adapter, N·m·s/rad")


class ThreePieceSecondary(SpecModel):
    """Spring nest per side, warp restraint, centre plate and side bearers per truck."""

    lateral_stiffness: Stiffness = Field(ge=0, description="k_sy per nest (2 per truck), N/m")
    longitudinal_stiffness: Stiffness = Field(ge=0, description="k_sx per nest, N/m")
    vertical_stiffness: Stiffness = Field(ge=0, description="k_sz per nest, N/m")
    lateral_damping: Damping = Field(default=0.0, ge=0, description="c_sy per nest, N·s/m")
    longitudinal_damping: Damping = Field(default=0.0, ge=0, description="c_sx per nest, N·s/m")
    vertical_damping: Damping = Field(default=0.0, ge=0, description="c_sz per nest, N·s/m")
    snubber: FrictionDamper | None = Field(
        default=None, description="Friction snubber (wedges) per nest: its c_eq adds to the "
                                  "nest's lateral and vertical damping")
    warp_stiffness: RotStiffness = Field(
        ge=0, description="k_w, warp (parallelogramming) stiffness per truck: bolster yaw "
                          "relative to the side frames, N·m/rad")
    warp_damping: RotDamping = Field(default=0.0, ge=0, description="c_w per truck, N·m·s/rad")
    yaw_stiffness: RotStiffness = Field(
        ge=0, description="k_sψ, centre-plate yaw stiffness bolster-carbody per truck, N·m/rad")
    yaw_damping: RotDamping = Field(
        default=0.0, ge=0, description="c_sψ, centre-plate yaw damping per truck, N·m·s/rad")
    center_plate_friction: RotaryFrictionDamper | None = Field(
        default=None, description="Centre-plate friction: its c_eq adds to yaw_damping")
    center_plate_lateral_stiffness: Stiffness = Field(
        gt=0, description="Lateral stiffness of the centre-plate pin per truck, N/m")
    side_bearer_vertical_stiffness: Stiffness = Field(
        ge=0, description="Side-bearer vertical stiffness per side (roll bolster-carbody), N/m")
    side_bearer_vertical_damping: Damping = Field(
        default=0.0, ge=0, description="Side-bearer vertical damping per side, N·s/m")
    side_bearer_half_spacing: Length = Field(
        gt=0, description="Half the lateral distance between the side bearers, m")
    warp_breakaway_moment: Torque | None = Field(
        default=None, ge=0,
        description="M_w, warp moment per truck at which the friction wedges slip (the "
                    "bolster then turns against the side frames at M_w; below it the warp "
                    "stiffness holds), N·m; null: the warp stays linear. Curving only: the "
                    "linear models take the warp stiffness and damping")
    side_bearer_friction: FrictionDamper | None = Field(
        default=None,
        description="Friction per side bearer (constant-contact side bearers) between bolster "
                    "and carbody, longitudinal at the bearer: a relative yaw ψ slides each "
                    "bearer by ∓dψ, so a pair resists it with up to 2·F·d. Linear models: its "
                    "c_eq on that path; curving: a friction surface at ±F; null: none")

    @property
    def nest_lateral_damping(self) -> float:
        """c_sy plus the snubber's equivalent damping, N·s/m."""
        return self.lateral_damping + (self.snubber.equivalent_damping if self.snubber else 0.0)

    @property
    def nest_vertical_damping(self) -> float:
        """c_sz plus the snubber's equivalent damping, N·s/m."""
        return self.vertical_damping + (self.snubber.equivalent_damping if self.snubber else 0.0)

    @property
    def center_plate_yaw_damping(self) -> float:
        """c_sψ plus the centre-plate friction's equivalent damping, N·m·s/rad."""
        friction = self.center_plate_friction
        return self.yaw_damping + (friction.equivalent_damping if friction else 0.0)


class ThreePieceFreightCarSpec(SpecModel):
    """A four-axle freight car on two three-piece trucks (linear model freight25): the
    side-frame configuration of the three-piece freight family. The former kind
    ``three-piece-freight-car`` is read as it for one release (``solver.families.
    current_form``)."""

    kind: Literal["three-piece-freight"] = Field(
        default="three-piece-freight",
        description="Spec family: freight car on three-piece trucks (solver.families)")
    truck_frame: Literal["side-frames"] = Field(
        default="side-frames",
        description="Configuration of the three-piece family: side frames that warp (four "
                    "side frames, warp restraint, side bearers; Garg & Dukkipati 7.3). A "
                    "spec of the family must give it: without it the spec is the rigid-frame "
                    "one")
    name: str = Field(default="custom", description="Label of the car")
    description: str = Field(default="", description="Free text, e.g. the source")
    carbody: CarbodyWithLading
    bolster: TruckBolster
    side_frame: SideFrame
    truck: ThreePieceTruck
    wheelset: Wheelset
    primary: Adapter
    secondary: ThreePieceSecondary
    wheel_rail: LinearWheelRail

    damping_pairs: ClassVar[dict[str, str]] = {
        "primary.longitudinal_stiffness": "primary.longitudinal_damping",
        "primary.lateral_stiffness": "primary.lateral_damping",
        "primary.yaw_stiffness": "primary.yaw_damping",
        "secondary.lateral_stiffness": "secondary.lateral_damping",
        "secondary.longitudinal_stiffness": "secondary.longitudinal_damping",
        "secondary.vertical_stiffness": "secondary.vertical_damping",
        "secondary.warp_stiffness": "secondary.warp_damping",
        "secondary.yaw_stiffness": "secondary.yaw_damping",
        "secondary.side_bearer_vertical_stiffness": "secondary.side_bearer_vertical_damping",
    }

    @model_validator(mode="before")
    @classmethod
    def _former_kind(cls, data: Any) -> Any:
        from solver.families import current_form

        return current_form(data)

    @model_validator(mode="after")
    def _geometry_consistent(self) -> ThreePieceFreightCarSpec:
        check_trucks_fit(self.truck.half_wheelbase, self.carbody.truck_center_half_distance)
        return self

    @property
    def vehicle_mass(self) -> float:
        """Carbody with lading + 2 bolsters + 4 side frames + 4 wheelsets, kg."""
        return (self.carbody.mass + 2 * self.bolster.mass + 4 * self.side_frame.mass
                + 4 * self.wheelset.mass)

    @property
    def axle_load(self) -> float:
        """Vertical load of one wheelset on the rails, vehicle weight / 4, N."""
        return self.vehicle_mass * GRAVITY / 4
