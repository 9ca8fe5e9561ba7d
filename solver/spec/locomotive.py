"""Spec of a road locomotive on two two- or three-axle trucks (Garg & Dukkipati Sec. 7.4).

Models ``loco17`` (two-axle trucks) and ``loco21`` (three-axle trucks, middle axle at the
truck centre), ``solver.assembly.locomotive``. Element counts follow the MIT vehicle:
primary per axlebox (two per wheelset), secondary lateral and vertical per side (two per
truck), secondary yaw per truck. The traction motors are not separate bodies: their share
of mass and yaw inertia is lumped into ``wheelset.mass`` and ``wheelset.yaw_inertia`` (the
nose-suspended half), the rest into the truck. All values SI; unit strings accepted.
"""

from __future__ import annotations

from typing import ClassVar, Literal

from pydantic import Field, model_validator

from solver.spec.base import SpecModel, check_trucks_fit
from solver.spec.quantities import (
    Damping,
    Inertia,
    Length,
    Mass,
    RotDamping,
    RotStiffness,
    Stiffness,
)
from solver.spec.vehicle import GRAVITY, Wheelset
from solver.spec.wheel_rail import LinearWheelRail


class LocomotiveCarbody(SpecModel):
    """Carbody (with engine, fuel and equipment): lateral, roll and yaw."""

    mass: Mass = Field(gt=0, description="m_c, carbody mass, kg")
    roll_inertia: Inertia = Field(gt=0, description="J_c, roll moment of inertia, kg·m²")
    yaw_inertia: Inertia = Field(gt=0, description="I_c, yaw moment of inertia, kg·m²")
    truck_center_half_distance: Length = Field(
        gt=0, description="L, half the distance between the truck (bolster) centres, m")
    cg_height_above_secondary: Length = Field(
        ge=0, description="h_c, carbody c.g. above the secondary suspension, m")


class LocomotiveTruck(SpecModel):
    """Truck frame (with the traction-motor share not on the wheelsets): lateral, roll, yaw."""

    mass: Mass = Field(gt=0, description="m_t, truck frame mass, kg")
    roll_inertia: Inertia = Field(gt=0, description="J_t, roll moment of inertia, kg·m²")
    yaw_inertia: Inertia = Field(gt=0, description="I_t, yaw moment of inertia, kg·m²")
    half_wheelbase: Length = Field(
        gt=0, description="b, half the truck wheelbase (outer axles at ±b), m")
    secondary_height: Length = Field(
        description="h_ts, height of the secondary lateral suspension above the truck c.g., m")
    primary_height: Length = Field(
        description="h_tp, height of the truck c.g. above the primary lateral suspension, m")


class LocomotivePrimary(SpecModel):
    """Primary suspension per axlebox (two per wheelset)."""

    longitudinal_stiffness: Stiffness = Field(ge=0, description="k_px per axlebox, N/m")
    lateral_stiffness: Stiffness = Field(ge=0, description="k_py per axlebox, N/m")
    vertical_stiffness: Stiffness = Field(ge=0, description="k_pz per axlebox (truck roll), N/m")
    longitudinal_damping: Damping = Field(default=0.0, ge=0, description="c_px per axlebox, N·s/m")
    lateral_damping: Damping = Field(default=0.0, ge=0, description="c_py per axlebox, N·s/m")
    vertical_damping: Damping = Field(default=0.0, ge=0, description="c_pz per axlebox, N·s/m")
    half_spacing: Length = Field(
        gt=0, description="d_p, half the lateral spacing of the primary springs, m")
    middle_axle_lateral_play: Length | None = Field(
        default=None, ge=0,
        description="g, lateral play per side of the middle wheelset of a three-axle truck "
                    "in its axleboxes, m: within ±g it moves laterally free of the frame, "
                    "beyond it against middle_axle_play_stiffness; null: no play (k_py)")
    middle_axle_play_stiffness: Stiffness | None = Field(
        default=None, ge=0,
        description="Lateral stiffness per axlebox of the middle wheelset past its play, "
                    "N/m; null: k_py")

    @model_validator(mode="after")
    def _play_stiffness_needs_play(self) -> LocomotivePrimary:
        if self.middle_axle_play_stiffness is not None and self.middle_axle_lateral_play is None:
            raise ValueError("primary.middle_axle_play_stiffness needs "
                             "primary.middle_axle_lateral_play")
        return self


class LocomotiveSecondary(SpecModel):
    """Secondary suspension between truck and carbody (lateral, vertical per side; yaw per
    truck)."""

    lateral_stiffness: Stiffness = Field(ge=0, description="k_sy per side (2 per truck), N/m")
    vertical_stiffness: Stiffness = Field(ge=0, description="k_sz per side (roll), N/m")
    yaw_stiffness: RotStiffness = Field(ge=0, description="k_sψ per truck, N·m/rad")
    lateral_damping: Damping = Field(default=0.0, ge=0, description="c_sy per side, N·s/m")
    vertical_damping: Damping = Field(default=0.0, ge=0, description="c_sz per side, N·s/m")
    yaw_damping: RotDamping = Field(default=0.0, ge=0, description="c_sψ per truck, N·m·s/rad")
    half_spacing: Length = Field(
        gt=0, description="d_s, half the lateral spacing of the secondary vertical springs, m")
    lateral_bump_stop_gap: Length | None = Field(
        default=None, ge=0,
        description="Lateral clearance per side between truck frame and carbody before the "
                    "secondary lateral bump stop (one per truck, at the truck centre) "
                    "touches, m; null: no bump stop")
    lateral_bump_stop_stiffness: Stiffness | None = Field(
        default=None, ge=0,
        description="Stiffness of the secondary lateral bump stop past its gap, N/m")

    @model_validator(mode="after")
    def _bump_stop_complete(self) -> LocomotiveSecondary:
        if (self.lateral_bump_stop_gap is None) != (self.lateral_bump_stop_stiffness is None):
            raise ValueError("secondary.lateral_bump_stop_gap and "
                             "secondary.lateral_bump_stop_stiffness are given together")
        return self


class LocomotiveSpec(SpecModel):
    """A locomotive: carbody, two trucks of two or three axles, wheelsets with motor share."""

    kind: Literal["locomotive"] = Field(
        default="locomotive", description="Spec family: road locomotive (Garg & Dukkipati 7.4)")
    name: str = Field(default="custom", description="Label of the locomotive")
    description: str = Field(default="", description="Free text, e.g. the source")
    axles_per_truck: Literal[2, 3] = Field(
        description="2: four-axle locomotive (loco17); 3: six-axle locomotive (loco21)")
    carbody: LocomotiveCarbody
    truck: LocomotiveTruck
    wheelset: Wheelset
    primary: LocomotivePrimary
    secondary: LocomotiveSecondary
    wheel_rail: LinearWheelRail

    damping_pairs: ClassVar[dict[str, str]] = {
        "primary.longitudinal_stiffness": "primary.longitudinal_damping",
        "primary.lateral_stiffness": "primary.lateral_damping",
        "primary.vertical_stiffness": "primary.vertical_damping",
        "secondary.lateral_stiffness": "secondary.lateral_damping",
        "secondary.vertical_stiffness": "secondary.vertical_damping",
        "secondary.yaw_stiffness": "secondary.yaw_damping",
    }

    @model_validator(mode="after")
    def _geometry_consistent(self) -> LocomotiveSpec:
        check_trucks_fit(self.truck.half_wheelbase, self.carbody.truck_center_half_distance)
        if self.primary.middle_axle_lateral_play is not None and self.axles_per_truck != 3:
            raise ValueError("primary.middle_axle_lateral_play needs three-axle trucks "
                             "(axles_per_truck 3)")
        return self

    @property
    def axle_count(self) -> int:
        return 2 * self.axles_per_truck

    @property
    def vehicle_mass(self) -> float:
        """Carbody + 2 trucks + all wheelsets, kg."""
        return self.carbody.mass + 2 * self.truck.mass + self.axle_count * self.wheelset.mass

    @property
    def axle_load(self) -> float:
        """Vertical load of one wheelset on the rails, vehicle weight / axle count, N."""
        return self.vehicle_mass * GRAVITY / self.axle_count
