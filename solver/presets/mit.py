"""Presets of the MIT report, Table 2.3, in the report's own (imperial) units.

Wormley, Hedrick, Nagurka (1984), Table 2.3 'Baseline Rail/Vehicle Parameters', Section 3.4
(L-prototype gains) and Table 5.1 (FSR interaxle bending stiffness for 120 mph, new wheels).
Values are strings with units so pint converts them exactly. Interpretations of the OCR
text are listed in docs/validation.md ("Reading of Table 2.3").
"""

from __future__ import annotations

from typing import Any

HALF_KALKER_NOMINAL_LOAD = "15000 lbf"
"""Table 2.3 note: creep coefficients are half-Kalker values at a 15,000 lb patch load."""


def _full_kalker(half_kalker: float, unit: str) -> str:
    """Table 2.3 lists half-Kalker values; the spec stores full Kalker (creep_fraction 0.5)."""
    return f"{2 * half_kalker!r} {unit}"


def _creep(f11: float, f12: float, f22: float, f33: float) -> dict[str, str]:
    return {
        "f11": _full_kalker(f11, "lbf"),
        "f12": _full_kalker(f12, "lbf*ft"),
        "f22": _full_kalker(f22, "lbf*ft**2"),
        "f33": _full_kalker(f33, "lbf"),
    }


WHEEL_RAIL: dict[str, dict[str, Any]] = {
    "new": {
        "conicity": 0.05,
        "contact_angle": 0.05,
        "contact_angle_difference": 0.0,
        "roll_coefficient": 0.05,
        "friction_coefficient": 0.30,
        "creep_fraction": 0.5,
        "nominal_normal_load": HALF_KALKER_NOMINAL_LOAD,
        "tread": _creep(1.09e6, 8615.0, 82.0, 1.18e6),
        "flange": _creep(7.34e5, 6820.0, 2.0, 6.71e5),
        "wheel_profile": "aar-1-20-new",
        "rail_profile": "worn-rail",
    },
    "heumann": {
        "conicity": 0.20,
        "contact_angle": 0.195,
        "contact_angle_difference": 4.0,
        "roll_coefficient": 0.17,
        "friction_coefficient": 0.30,
        "creep_fraction": 0.5,
        "nominal_normal_load": HALF_KALKER_NOMINAL_LOAD,
        "tread": _creep(1.01e6, 9620.0, 14.0, 9.805e5),
        "flange": _creep(5.755e5, 4735.0, 1.0, 5.26e5),
        "wheel_profile": "heumann",
        "rail_profile": "worn-rail",
    },
}

LOADED_GEOMETRY: dict[str, dict[str, Any]] = {
    "heumann": {"source": "table", "builtin": "mit-heumann"},
}
"""Contact geometry the loaded twin of a wheel curves on: the report's geometry rebuilt
from its statements (solver.contact.mit_tables; docs/validation.md, "The MIT geometry
rebuilt"), the one the Chapter 4 comparisons validate. The new wheel's rebuilt table
(mit-new-aar-1-20) is its profile pair's own, so the new wheel keeps the pair."""

PROFILE_PAIR_OVERRIDE = ('wheel_rail.geometry={"source": "profiles", "wheel": "%s", '
                         '"rail": "worn-rail"}')
"""The one override (``--set``) that puts a loaded twin back on its profile pair."""


def loaded_geometry_note(wheels: str) -> str:
    """What a loaded twin's source line says about the geometry it curves on."""
    wheel = WHEEL_RAIL[wheels]["wheel_profile"]
    if wheels not in LOADED_GEOMETRY:
        return (f"curves on the {wheel}/worn-rail profile pair (the rebuilt "
                f"mit-new-aar-1-20 table is that pair's own)")
    return (f"curves on the rebuilt {LOADED_GEOMETRY[wheels]['builtin']} table; the profile "
            f"pair: --set '{PROFILE_PAIR_OVERRIDE % wheel}'")


def wheel_rail(wheels: str, loaded: bool) -> dict[str, Any]:
    """``wheel_rail`` of a Table 2.3 wheel: its profile pair, or for a loaded twin the
    geometry of :data:`LOADED_GEOMETRY`."""
    values = WHEEL_RAIL[wheels]
    if not loaded or wheels not in LOADED_GEOMETRY:
        return values
    return {**{k: v for k, v in values.items() if k not in ("wheel_profile", "rail_profile")},
            "geometry": LOADED_GEOMETRY[wheels]}


GEOMETRY = {
    "rolling_radius": "1.167 ft",
    "contact_half_distance": "2.32 ft",
    "half_wheelbase": "3.75 ft",
    "primary_half_spacing": "1.92 ft",
    "secondary_half_spacing": "3.71 ft",
    "truck_center_half_distance": "23.75 ft",
    "secondary_height": "1.48 ft",
    "primary_height": "0.52 ft",
    "truck_cg_height": "2.375 ft",
    "carbody_cg_above_secondary": "2.90 ft",
}

WHEELSET = {
    "conventional": {"mass": "126 slug", "roll_inertia": "399 slug*ft**2",
                     "spin_inertia": "28 slug*ft**2", "yaw_inertia": "547 slug*ft**2"},
    "radial": {"mass": "151 slug", "roll_inertia": "494 slug*ft**2",
               "spin_inertia": "28 slug*ft**2", "yaw_inertia": "946 slug*ft**2"},
}

PRIMARY_LONGITUDINAL = {
    # (k_px lb/ft, c_px lb·s/ft) from Table 2.3 for the four baseline designs
    ("conventional", "new"): (1.35e5, 574.0),
    ("radial", "new"): (1.20e5, 756.0),
    ("conventional", "heumann"): (6.50e5, 2760.0),
    ("radial", "heumann"): (5.00e5, 3150.0),
}

FSR_PRIMARY_LONGITUDINAL = {"fsr1": 7.0e4, "fsr2": 1.0e3}
"""Section 3.1: FSR I k_px = 7.0e4 lb/ft, FSR II k_px = 1.0e3 lb/ft."""

FSR_BENDING_STIFFNESS = {
    # Table 5.1, 120 mph row (new wheels), ft·lb/rad.
    ("fsr1", "new"): 1.68e5,
    ("fsr2", "new"): 4.1e5,
    # Heumann wheels: Table 3.2 is lost in this copy. Found with
    # solver.stability.solve_for_critical_speed (6-DOF front truck, 120 mph, lower-stiffness
    # branch, bracket 1e6..2.5e6 ft·lb/rad) and rounded to 3 figures; docs/validation.md.
    ("fsr1", "heumann"): 1.67e6,
    ("fsr2", "heumann"): 2.01e6,
}

VEHICLE_WEIGHT = {
    # Table 2.3 'VEHICLE WEIGHT' (lb): (unloaded, loaded = with passengers).
    "conventional": (75_800.0, 95_800.0),
    "radial": (79_000.0, 99_000.0),
}


def payload(truck: str) -> str:
    """Passenger payload of the loaded car: Table 2.3's loaded minus unloaded vehicle weight
    (20,000 lb for both trucks), as a mass (a weight of W lbf is a mass of W lb)."""
    unloaded, loaded = VEHICLE_WEIGHT[truck]
    return f"{loaded - unloaded!r} lb"


PURE_ROLLING_LINE_GAIN = 0.1579
"""G_prl = b / l_s (eq. 2-9), Table 2.3; = G2 of the L prototype (Section 3.4)."""

L_PROTOTYPE_SECONDARY_GAIN = "0.3088 1/ft"
"""G3 of the L prototype (Section 3.4). It multiplies a lateral displacement in the steering
law, so it carries 1/length; the report's unit system is feet (interpretation, see
docs/validation.md)."""


def _radial_damping_ratio() -> float:
    k, c = PRIMARY_LONGITUDINAL[("radial", "new")]
    return c / k


def mit_vehicle(truck: str, wheels: str, kpx: float, cpx: float,
                kb2: float = 0.0, ks2: float = 0.0, forced: bool = False,
                loaded: bool = False) -> dict[str, Any]:
    """Spec dictionary of a Table 2.3 vehicle; ``truck`` is 'conventional' or 'radial';
    ``loaded`` adds the passenger payload (:func:`payload`) and takes the loaded twin's
    contact geometry (:func:`wheel_rail`)."""
    g = GEOMETRY
    spec: dict[str, Any] = {
        "carbody": {
            "mass": "1560 slug",
            "payload_mass": payload(truck) if loaded else "0 lb",
            "roll_inertia": "4.40e4 slug*ft**2",
            "pitch_inertia": "8.96e5 slug*ft**2",
            "yaw_inertia": "8.96e5 slug*ft**2",
            "truck_center_half_distance": g["truck_center_half_distance"],
            "cg_height_above_secondary": g["carbody_cg_above_secondary"],
        },
        "truck": {
            "mass": "146 slug",
            "roll_inertia": "1166 slug*ft**2",
            "pitch_inertia": "668 slug*ft**2",
            "yaw_inertia": "1251 slug*ft**2",
            "half_wheelbase": g["half_wheelbase"],
            "secondary_height": g["secondary_height"],
            "primary_height": g["primary_height"],
            "cg_height": g["truck_cg_height"],
        },
        "wheelset": {
            **WHEELSET[truck],
            "rolling_radius": g["rolling_radius"],
            "contact_half_distance": g["contact_half_distance"],
        },
        "primary": {
            "longitudinal_stiffness": f"{kpx!r} lbf/ft",
            "lateral_stiffness": "7.50e5 lbf/ft",
            "vertical_stiffness": "1.0e6 lbf/ft",
            "longitudinal_damping": f"{cpx!r} lbf*s/ft",
            "lateral_damping": "620 lbf*s/ft",
            "vertical_damping": "600 lbf*s/ft",
            "half_spacing": g["primary_half_spacing"],
        },
        "secondary": {
            "lateral_stiffness": "19500 lbf/ft",
            "vertical_stiffness": "20400 lbf/ft",
            "yaw_stiffness": "2.6e6 lbf*ft/rad",
            "lateral_damping": "1420 lbf*s/ft",
            "vertical_damping": "1630 lbf*s/ft",
            "yaw_damping": "0.0 lbf*ft*s/rad",
            "yaw_breakaway_torque": "7500 lbf*ft",
            "half_spacing": g["secondary_half_spacing"],
        },
        "interaxle": {
            "bending_stiffness": f"{kb2!r} lbf*ft/rad",
            "shear_stiffness": f"{ks2!r} lbf/ft",
        },
        "wheel_rail": wheel_rail(wheels, loaded),
    }
    if forced:
        spec["steering"] = {
            "prototype": "L",
            "curvature_gain": PURE_ROLLING_LINE_GAIN,
            "secondary_gain": L_PROTOTYPE_SECONDARY_GAIN,
            "cant_deficiency_gain": 0.0,
        }
    return spec


def conventional(wheels: str, loaded: bool = False) -> dict[str, Any]:
    kpx, cpx = PRIMARY_LONGITUDINAL[("conventional", wheels)]
    return mit_vehicle("conventional", wheels, kpx, cpx, loaded=loaded)


def self_steered(wheels: str, loaded: bool = False) -> dict[str, Any]:
    kpx, cpx = PRIMARY_LONGITUDINAL[("radial", wheels)]
    return mit_vehicle("radial", wheels, kpx, cpx, kb2=1.0e3, ks2=1.0e6, loaded=loaded)


def forced_steered(design: str, wheels: str, loaded: bool = False) -> dict[str, Any]:
    """FSR I/II: L prototype, radial masses, c_px/k_px held at the radial-truck ratio."""
    kpx = FSR_PRIMARY_LONGITUDINAL[design]
    kb2 = FSR_BENDING_STIFFNESS[(design, wheels)]
    return mit_vehicle("radial", wheels, kpx, kpx * _radial_damping_ratio(),
                       kb2=kb2, ks2=1.0e6, forced=True, loaded=loaded)
