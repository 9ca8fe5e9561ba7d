"""Presets of the Garg & Dukkipati ch. 7 families: ``freight-three-piece``,
``locomotive-4axle``, ``locomotive-6axle``.

The chapter prints no parameter tables (it cites AAR reports R-460 and R-219, not
available here), so every value is either taken from a public source named beside it or
marked ASSUMED with the reasoning. The book's published numbers are therefore compared
with ours only with that caveat (docs/validation.md, "Ch. 7 families").

Sources:
- [MBSim] leo-bart/mbsim-wagons ``src/barbertruck.cpp`` (Barber three-piece truck model,
  Baruffaldi 2013): masses, inertias, adapter ("wheelbox") and spring-nest stiffnesses;
  coordinate axes there are x longitudinal, y vertical, z lateral.
- [MIT] Wormley, Hedrick, Nagurka (1984) Table 2.3: wheel/rail geometry and Kalker
  coefficients of the new AAR 1:20 wheel (the book's freight car runs new AAR wheels,
  λ 0.05), contact half distance.
- [SD40-2] EMD SD40-2 published data (Wikipedia infobox): 167,000 kg, 40 in wheels,
  13.26 m between bolsters, 4.14 m truck wheelbase.
- [G&D] Garg & Dukkipati ch. 7 text (seed 002): ranges of Figs. 7.8-7.13.
"""

from __future__ import annotations

from typing import Any

from solver.presets.mit import WHEEL_RAIL as MIT_WHEEL_RAIL
from solver.spec.vehicle import GRAVITY
from solver.units import to_si

CONTACT_HALF_DISTANCE = "2.32 ft"
"""[MIT] Table 2.3, a."""


def _kalker_at(wheel_load: float, creep_fraction: float) -> dict[str, Any]:
    """[MIT] Table 2.3 new-wheel tread coefficients (full Kalker at 15,000 lbf) scaled to
    ``wheel_load`` (N) by the load law of App. C (C-11): f11, f33 ∝ N^(2/3), f12 ∝ N,
    f22 ∝ N^(4/3)."""
    mit = MIT_WHEEL_RAIL["new"]
    ratio = wheel_load / to_si(mit["nominal_normal_load"], "N")
    powers = {"f11": 2 / 3, "f12": 1.0, "f22": 4 / 3, "f33": 2 / 3}
    units = {"f11": "N", "f12": "N*m", "f22": "N*m**2", "f33": "N"}
    tread = {name: to_si(value, units[name]) * ratio ** powers[name]
             for name, value in mit["tread"].items()}
    return {
        "conicity": 0.05,  # [G&D] Sec. 7.3.3: new AAR profile, effective conicity 0.05
        "contact_angle": mit["contact_angle"],
        "contact_angle_difference": mit["contact_angle_difference"],
        "roll_coefficient": mit["roll_coefficient"],
        "creep_fraction": creep_fraction,
        "nominal_normal_load": wheel_load,
        "tread": tread,
        "wheel_profile": mit["wheel_profile"],
        "rail_profile": mit["rail_profile"],
    }


# ---------------------------------------------------------------- freight car
WHEELSET_MASS = 1777.55      # [MBSim] wheelsetMass, kg
SIDE_FRAME_MASS = 630.0      # [MBSim] sideFrameMass, kg
BOLSTER_MASS = 911.0         # [MBSim] bolsterMass, kg
HOPPER_GROSS_MASS = 97_500.0
"""ASSUMED: an 80-ton (160,000 lb) open-top hopper loaded to capacity, light weight about
55,000 lb, i.e. 215,000 lb = 97.5 t on the rails (the book's test car is loaded; R-460's
data are not available)."""
NEST_SPRINGS = 7
"""[MBSim] seven outer coils per spring nest (nine positions, two empty)."""
STIFFNESS_PROPORTIONAL_DAMPING = 0.004
"""[MBSim] bolsterSpringDampingFactor: its spring laws damp with c = 0.004 s · k; applied
here to the adapters and the nests' longitudinal shear (without it the side frames'
longitudinal mode, 33 Hz, is undamped)."""
ADAPTER_LONGITUDINAL = 13_134_500.0  # [MBSim] wheelBoxStiffMatrix(0,0), N/m
ADAPTER_LATERAL = 8_756_300.0        # [MBSim] wheelBoxStiffMatrix(2,2), N/m
NEST_SHEAR = NEST_SPRINGS * 208_548.33
"""[MBSim] Ride Master coil matrix, radial 208,548 N/m per coil, x7 per nest."""


def freight_three_piece() -> dict[str, Any]:
    """An 80-ton hopper on three-piece (Barber-type) trucks with new AAR 1:20 wheels."""
    carbody_mass = HOPPER_GROSS_MASS - 2 * BOLSTER_MASS - 4 * SIDE_FRAME_MASS - 4 * WHEELSET_MASS
    wheel_load = HOPPER_GROSS_MASS * GRAVITY / 8
    return {
        "kind": "three-piece-freight",
        "truck_frame": "side-frames",
        "carbody": {
            "mass": carbody_mass,
            # ASSUMED: uniform box 14.0 m x 3.1 m x 3.2 m (hopper body with lading).
            "yaw_inertia": carbody_mass * (14.0**2 + 3.1**2) / 12,
            "roll_inertia": carbody_mass * (3.1**2 + 3.2**2) / 12,
            "truck_center_half_distance": "15 ft",  # ASSUMED: 30 ft truck centres
            # ASSUMED: c.g. 2.15 m above rail, centre plate 0.65 m above rail.
            "cg_height_above_secondary": "1.5 m",
        },
        "bolster": {"mass": BOLSTER_MASS, "roll_inertia": 508.90, "yaw_inertia": 511.40},
        # [MBSim] bolsterInertiaTensor (0,0) roll and (1,1) yaw (vertical axis), kg·m²
        "side_frame": {
            "mass": SIDE_FRAME_MASS,
            "yaw_inertia": 323.00,     # [MBSim] sideFrameInertiaTensor(1,1), kg·m²
            "half_spacing": 1.098,     # [MBSim] sideFrameTrack / 2, m
        },
        "truck": {"half_wheelbase": 1.829 / 2},  # [MBSim] wheelBase 1.829 m
        "wheelset": {
            "mass": WHEELSET_MASS,
            "roll_inertia": 1179.60,   # [MBSim] wheelsetInertiaTensor(0,0)
            "yaw_inertia": 1179.60,    # [MBSim] wheelsetInertiaTensor(1,1)
            "spin_inertia": 138.00,    # [MBSim] wheelsetInertiaTensor(2,2)
            "rolling_radius": "16.5 in",  # ASSUMED: 33 in wheels (70/80-ton car standard)
            "contact_half_distance": CONTACT_HALF_DISTANCE,
        },
        "primary": {
            "longitudinal_stiffness": ADAPTER_LONGITUDINAL,
            "lateral_stiffness": ADAPTER_LATERAL,
            "yaw_stiffness": 55_475.0,               # [MBSim] wheelBoxStiffMatrix(4,4), N·m/rad
            "longitudinal_damping": STIFFNESS_PROPORTIONAL_DAMPING * ADAPTER_LONGITUDINAL,
            "lateral_damping": STIFFNESS_PROPORTIONAL_DAMPING * ADAPTER_LATERAL,
        },
        "secondary": {
            "lateral_stiffness": NEST_SHEAR,
            "longitudinal_stiffness": NEST_SHEAR,
            "longitudinal_damping": STIFFNESS_PROPORTIONAL_DAMPING * NEST_SHEAR,
            "vertical_stiffness": NEST_SPRINGS * 572_410.86,  # [MBSim] coil vertical, x7
            # ASSUMED: A-3 ride-control wedges, 8 kN friction per nest at 5 mm, 1 Hz.
            "snubber": {"friction_force": "8 kN", "amplitude": "5 mm", "frequency": "1 Hz"},
            # ASSUMED: the book gives no warp stiffness; 2 MN·m/rad is a standard truck's
            # order of magnitude (the critical speed's trend with it is a check).
            "warp_stiffness": "2.0e6 N*m/rad",
            "yaw_stiffness": 0.0,  # ASSUMED: flat centre plate, friction only
            # ASSUMED: μ 0.15, half the carbody weight, 0.12 m effective radius -> 7.5 kN·m,
            # linearised at 0.01 rad and 1 Hz.
            "center_plate_friction": {"friction_torque": "7.5 kN*m", "amplitude": "0.01 rad",
                                      "frequency": "1 Hz"},
            "center_plate_lateral_stiffness": "1e8 N/m",  # ASSUMED: a stiff pin
            # ASSUMED: constant-contact side bearers, 5 MN/m each, AAR 50 in spacing.
            "side_bearer_vertical_stiffness": "5e6 N/m",
            "side_bearer_half_spacing": "25 in",
        },
        "wheel_rail": _kalker_at(wheel_load, creep_fraction=0.5),
        # creep_fraction 0.5: the MIT report's reduction of full Kalker values (Table 2.3)
    }


# ---------------------------------------------------------------- locomotives
WHEELSET_WITH_MOTOR = 3800.0
"""ASSUMED: wheelset 2,350 kg plus the nose-suspended half of a 2,900 kg traction motor."""


def locomotive(axles_per_truck: int) -> dict[str, Any]:
    """A North American road locomotive: six-axle (SD40-2 class) or four-axle (GP38-2 class)."""
    six = axles_per_truck == 3
    total = 167_000.0 if six else 113_400.0  # [SD40-2] 368,000 lb; ASSUMED GP38-2 250,000 lb
    truck_mass = 9000.0 if six else 6000.0   # ASSUMED frame + motor share not on the axles
    carbody_mass = total - 2 * truck_mass - 2 * axles_per_truck * WHEELSET_WITH_MOTOR
    length = 20.0 if six else 17.0           # ASSUMED body length for the inertias, m
    wheel_load = total * GRAVITY / (4 * axles_per_truck)
    wheel_rail = _kalker_at(wheel_load, creep_fraction=1.0)
    # [G&D] Fig. 7.13 spans 2-6 Mlb per wheel; ASSUMED base 6 Mlb lateral, 5 Mlb longitudinal
    wheel_rail["tread"]["f11"] = to_si("6e6 lbf", "N")
    wheel_rail["tread"]["f33"] = to_si("5e6 lbf", "N")
    return {
        "kind": "locomotive",
        "axles_per_truck": axles_per_truck,
        "carbody": {
            "mass": carbody_mass,
            "yaw_inertia": carbody_mass * (length**2 + 3.1**2) / 12,   # ASSUMED uniform box
            "roll_inertia": carbody_mass * (3.1**2 + 3.5**2) / 12,     # ASSUMED uniform box
            # [SD40-2] 13.26 m between bolsters; ASSUMED 9.45 m (31 ft) for the GP38-2 class
            "truck_center_half_distance": 13.26 / 2 if six else 9.45 / 2,
            "cg_height_above_secondary": "1.2 m",  # ASSUMED
        },
        "truck": {
            "mass": truck_mass,
            "roll_inertia": 6000.0 if six else 4000.0,    # ASSUMED, kg·m²
            "yaw_inertia": 20000.0 if six else 8000.0,    # ASSUMED, kg·m²
            # [SD40-2] 4.14 m truck wheelbase; ASSUMED 9 ft (2.743 m) for the GP38-2 class
            "half_wheelbase": 4.14 / 2 if six else 2.743 / 2,
            "secondary_height": "0.3 m",  # ASSUMED
            "primary_height": "0.2 m",    # ASSUMED
        },
        "wheelset": {
            "mass": WHEELSET_WITH_MOTOR,
            "roll_inertia": 1500.0,       # ASSUMED, kg·m²
            "yaw_inertia": 2000.0,        # ASSUMED with the motor share, kg·m²
            "spin_inertia": 250.0,        # ASSUMED, kg·m²
            "rolling_radius": "20 in",    # [SD40-2] 40 in wheels
            "contact_half_distance": CONTACT_HALF_DISTANCE,
        },
        "primary": {
            "longitudinal_stiffness": "2e7 N/m",    # ASSUMED: pedestal liners, stiff
            # ASSUMED: 4,000 lb/in per axle, inside the range of [G&D] Fig. 7.8
            "lateral_stiffness": "2000 lbf/in",
            "vertical_stiffness": "1e6 N/m",        # ASSUMED
            # [G&D] Sec. 7.4.4: 200-600 lb·s/in per axle span 113-128 mph around the base;
            # ASSUMED base 400 lb·s/in per axle
            "lateral_damping": "200 lbf*s/in",
            "half_spacing": "1.0 m",                # ASSUMED
        },
        "secondary": {
            "lateral_stiffness": "3.5e5 N/m",    # ASSUMED rubber pads
            "vertical_stiffness": "1e7 N/m",     # ASSUMED
            "yaw_stiffness": "7e5 N*m/rad",      # ASSUMED pads in shear
            "lateral_damping": "2e4 N*s/m",      # ASSUMED
            "half_spacing": "1.0 m",             # ASSUMED
        },
        "wheel_rail": wheel_rail,
    }
