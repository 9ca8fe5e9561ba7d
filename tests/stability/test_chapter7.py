"""Garg & Dukkipati ch. 7 families (issue 12): freight25, loco17, loco21, checks 1-7
(check 7: the wagon linearisation against freight25, docs/validation.md)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from solver import presets, stability
from solver.mechanics.assembly import WheelsetForceBlocks
from solver.mechanics.system import LinearSystem
from solver.nonlinear import linear_critical_speed
from solver.spec.three_piece import ThreePieceFreightCarSpec
from solver.stability import build_model
from solver.stability.critical_speed import SpeedGrid, scan
from solver.stability.modal import damping_ratios, eigenvalues, least_damped
from solver.stability.wheelrail import Assumptions, wheelset_force_blocks
from solver.units import from_si, to_si
from tests.reference import freight25, locomotive, vehicle15
from tests.stability.chapter7_reductions import (
    RIGID,
    locomotive_from_mit,
    matching_pair,
    rigid_freight_car_from_mit,
    rigid_mit,
    wagon_wheelset_blocks,
    with_wheelset_blocks,
)

FAMILIES = ["freight-three-piece", "locomotive-4axle", "locomotive-6axle"]
KINEMATIC = Assumptions(gravitational=False, gyroscopic_sign=0.0)
"""No gravitational stiffness, no gyroscopic coupling: the pure creep kinematics."""


@pytest.fixture(scope="module", params=FAMILIES)
def spec(request):
    return presets.load(request.param)


def _wheel_rail_removed(system: LinearSystem, spec,
                        assumptions: Assumptions = Assumptions()) -> LinearSystem:
    """The system without its wheel/rail blocks: suspension and inertia only."""
    none = np.zeros((2, 2))
    bare = with_wheelset_blocks(system, wheelset_force_blocks(spec, assumptions),
                                WheelsetForceBlocks(none, none, none))
    return replace(bare, damping_creep=np.zeros_like(system.mass),
                   damping_gyro=np.zeros_like(system.mass))


# ---------------------------------------------------------------- check 1
def test_mass_is_spd_and_suspension_is_symmetric_psd(spec):
    system = build_model(spec)
    bare = _wheel_rail_removed(system, spec)
    for matrix in (system.mass, bare.stiffness, bare.damping_suspension):
        np.testing.assert_allclose(matrix, matrix.T, rtol=0, atol=1e-9 * np.abs(matrix).max())
    assert np.linalg.eigvalsh(system.mass).min() > 0
    for matrix in (bare.stiffness, bare.damping_suspension):
        assert np.linalg.eigvalsh(matrix).min() > -1e-9 * np.abs(matrix).max()


def test_degrees_of_freedom_of_each_family():
    sizes = {name: build_model(presets.load(name)).size for name in FAMILIES}
    assert sizes == {"freight-three-piece": 25, "locomotive-4axle": 17, "locomotive-6axle": 21}
    assert stability.analyze(presets.load("locomotive-4axle"), grid=stability.SpeedGrid(
        count=5)).model == "loco17"


def test_results_do_not_depend_on_the_input_units():
    base = presets.load("locomotive-6axle")
    imperial = base.with_overrides({"primary.lateral_stiffness": "2000 lbf/in",
                                    "truck.half_wheelbase": "6.79134 ft"})
    si = base.with_overrides({"primary.lateral_stiffness": to_si("2000 lbf/in", "N/m"),
                              "truck.half_wheelbase": to_si("6.79134 ft", "m")})
    a, b = stability.critical_speeds([imperial, si])
    assert a == b


# ---------------------------------------------------------------- check 2
def _rigid_motions(system: LinearSystem, spec) -> np.ndarray:
    """Uniform lateral and rigid yaw (about the carbody centre) as coordinate vectors."""
    length = spec.carbody.truck_center_half_distance
    if spec.kind == "locomotive":
        axle_x = locomotive.axle_positions(spec)
        n = spec.axles_per_truck
        x = {f"wheelset{t * n + k + 1}": s * length + axle_x[k]
             for t, s in enumerate((1, -1)) for k in range(n)}
        x.update({"truck1": length, "truck2": -length})
    else:
        b = spec.truck.half_wheelbase
        x = {f"wheelset{i}": xi for i, xi in
             enumerate((length + b, length - b, -length + b, -length - b), start=1)}
        x.update({"bolster1": length, "bolster2": -length})
        x.update({f"side_frame{j}": s * length for j, s in zip((1, 2, 3, 4), (1, 1, -1, -1))})
    lateral, yaw = np.zeros(system.size), np.zeros(system.size)
    for k, name in enumerate(system.dofs):
        body, coordinate = name.split(".")
        if coordinate == "lateral":
            lateral[k] = 1.0
            yaw[k] = x.get(body, 0.0)
        elif coordinate == "yaw":
            yaw[k] = 1.0
        elif coordinate == "longitudinal":  # side frames 1, 3 left (+d), 2, 4 right (-d)
            side = 1 if int(body[-1]) % 2 else -1
            yaw[k] = -side * spec.side_frame.half_spacing
    return np.stack([lateral, yaw])


def _free_motions(spec) -> tuple[LinearSystem, int]:
    """The suspension-only system and the number of its zero-stiffness motions."""
    bare = _wheel_rail_removed(build_model(spec, assumptions=KINEMATIC), spec, KINEMATIC)
    scale = np.abs(bare.stiffness).max()
    singular = np.linalg.svd(bare.stiffness, compute_uv=False)
    return bare, int((singular < 1e-10 * scale).sum())


def test_null_space_of_the_suspension_is_the_free_rigid_motions(spec):
    """Without creep and gravitational stiffness, K has exactly two free motions: uniform
    lateral and rigid yaw. The freight car's flat centre plate has no yaw stiffness (friction
    only), which frees each truck's yaw; with a yaw stiffness it has the two."""
    if isinstance(spec, ThreePieceFreightCarSpec):
        assert _free_motions(spec)[1] == 4
        spec = spec.with_overrides({"secondary.yaw_stiffness": "1e5 N*m/rad"})
    bare, count = _free_motions(spec)
    scale = np.abs(bare.stiffness).max()
    for motion in _rigid_motions(bare, spec):
        assert np.abs(bare.stiffness @ motion).max() < 1e-9 * scale * np.abs(motion).max()
    assert count == 2


# ---------------------------------------------------------------- check 3
def _mirror(system: LinearSystem, spec, kind: str) -> np.ndarray:
    """Signed permutation of a fore-aft ('front-rear') or left-right mirror."""
    n = spec.axle_count if spec.kind == "locomotive" else 4
    front_rear = {f"wheelset{i}": f"wheelset{n + 1 - i}" for i in range(1, n + 1)}
    front_rear.update({"truck1": "truck2", "truck2": "truck1", "bolster1": "bolster2",
                       "bolster2": "bolster1", "side_frame1": "side_frame3",
                       "side_frame3": "side_frame1", "side_frame2": "side_frame4",
                       "side_frame4": "side_frame2"})
    left_right = {"side_frame1": "side_frame2", "side_frame2": "side_frame1",
                  "side_frame3": "side_frame4", "side_frame4": "side_frame3"}
    flips = {"front-rear": {"yaw", "longitudinal"}, "left-right": {"lateral", "yaw", "roll"}}
    bodies = front_rear if kind == "front-rear" else left_right
    t = np.zeros((system.size, system.size))
    for k, name in enumerate(system.dofs):
        body, coordinate = name.split(".")
        target = system.dofs.index(f"{bodies.get(body, body)}.{coordinate}")
        t[target, k] = -1.0 if coordinate in flips[kind] else 1.0
    return t


def test_front_rear_mirror_maps_the_suspension_onto_itself(spec):
    """Fore-aft reflection (x -> -x): M, the suspension K and C are invariant, so their
    free-vibration eigenvalues are; creep is not (the direction of travel)."""
    system = build_model(spec)
    bare = _wheel_rail_removed(system, spec)
    t = _mirror(system, spec, "front-rear")
    for matrix in (system.mass, bare.stiffness, bare.damping_suspension):
        np.testing.assert_allclose(t @ matrix @ t.T, matrix, atol=1e-9 * np.abs(matrix).max())


def test_left_right_mirror_maps_the_whole_system_onto_itself(spec):
    """Sign conventions: y, ψ, φ -> -y, -ψ, -φ with left and right side frames exchanged
    leaves M, C(V) and K unchanged, creep and gravitational terms included."""
    system = build_model(spec)
    t = _mirror(system, spec, "left-right")
    for matrix in (system.mass, system.stiffness, system.damping_suspension,
                   system.damping_creep, system.damping_gyro):
        np.testing.assert_allclose(t @ matrix @ t.T, matrix,
                                   atol=1e-9 * max(np.abs(matrix).max(), 1.0))


# ---------------------------------------------------------------- check 4
def _kinematic_frequency(system: LinearSystem, speed: float = 1.0) -> float:
    """Frequency (Hz) of the neutral (least |ζ|) oscillatory mode at low speed."""
    values = eigenvalues(system, np.array([speed]))[0]
    values = values[np.abs(values.imag) > 1e-3]
    return float(np.abs(values[np.argmin(np.abs(damping_ratios(values)))].imag) / (2 * np.pi))


def _klingel(spec, speed: float = 1.0) -> float:
    a, r0 = spec.wheelset.contact_half_distance, spec.wheelset.rolling_radius
    return speed / (2 * np.pi) * np.sqrt(spec.wheel_rail.conicity / (a * r0))


def _pure_creep(spec):
    """f12 = f22 = 0, f33 = f11, no contact angle or roll: the kinematic formulas' case."""
    return {"wheel_rail.tread.f12": 0.0, "wheel_rail.tread.f22": 0.0,
            "wheel_rail.contact_angle": 0.0, "wheel_rail.roll_coefficient": 0.0,
            "wheel_rail.tread.f33": spec.wheel_rail.tread.f11}


@pytest.mark.parametrize("warp, kinematic", [(RIGID, "rigid truck"), (0.0, "free wheelset")])
def test_warp_limits_give_the_rigid_truck_and_free_wheelset_kinematics(warp, kinematic):
    base = presets.load("freight-three-piece")
    spec = base.with_overrides({
        **_pure_creep(base), "primary.lateral_stiffness": RIGID,
        "primary.longitudinal_stiffness": RIGID, "secondary.longitudinal_stiffness": RIGID,
        "secondary.yaw_stiffness": 0.0, "secondary.center_plate_friction.friction_torque": 0.0,
        "secondary.warp_stiffness": warp, "primary.yaw_stiffness": warp,
    })
    a, b = spec.wheelset.contact_half_distance, spec.truck.half_wheelbase
    expected = _klingel(spec) * (a / np.hypot(a, b) if kinematic == "rigid truck" else 1.0)
    assert _kinematic_frequency(freight25.model(spec, KINEMATIC)) == pytest.approx(
        expected, rel=0.01)


@pytest.mark.parametrize("axles", [2, 3])
def test_rigid_locomotive_truck_kinematics_and_the_three_axle_rule(axles):
    """Rigid truck: f = f_Klingel·a/√(a² + b_e²), b_e² = b² (2 axles) or 2s²/3 (3 axles)."""
    base = presets.load("locomotive-6axle")
    spec = base.with_overrides({
        **_pure_creep(base), "axles_per_truck": axles, "primary.lateral_stiffness": RIGID,
        "primary.longitudinal_stiffness": RIGID, "secondary.lateral_stiffness": 0.0,
        "secondary.yaw_stiffness": 0.0})
    a, s = spec.wheelset.contact_half_distance, spec.truck.half_wheelbase
    effective = s * s if axles == 2 else 2 * s * s / 3
    expected = _klingel(spec) * a / np.sqrt(a * a + effective)
    assert _kinematic_frequency(locomotive.model(spec, KINEMATIC)) == pytest.approx(
        expected, rel=0.01)


# ---------------------------------------------------------------- check 5
@pytest.fixture(scope="module")
def mit_without_roll():
    """Table 2.3 conventional truck with σ = 0: vehicle15's truck roll σ(y1+y2)/2a is zero,
    as in the locomotive with its truck roll locked."""
    return presets.load("mit-conventional-new").with_overrides(
        {"wheel_rail.roll_coefficient": 0.0})


def test_two_axle_locomotive_with_locked_truck_roll_is_vehicle15(mit_without_roll):
    expected = stability.analyze(mit_without_roll, model="vehicle15")
    ours = stability.analyze(locomotive_from_mit(mit_without_roll))
    assert ours.model == "loco17"
    assert ours.critical_speed == pytest.approx(expected.critical_speed, rel=1e-4)
    assert ours.frequency_at_critical == pytest.approx(expected.frequency_at_critical, rel=1e-4)


def test_freight_car_with_tied_side_frames_is_a_rigid_truck_vehicle(mit_without_roll):
    rigid = rigid_mit(mit_without_roll)
    expected = stability.analyze(rigid, model="vehicle15")
    ours = stability.analyze(rigid_freight_car_from_mit(mit_without_roll))
    assert ours.critical_speed == pytest.approx(expected.critical_speed, rel=0.005)
    assert ours.frequency_at_critical == pytest.approx(expected.frequency_at_critical, rel=0.005)


# ---------------------------------------------------------------- check 6
def _mph(speeds) -> np.ndarray:
    return np.array([from_si(v, "mph", "m/s") for v in speeds])


BOOK_SENSITIVITIES = {
    # variation of locomotive-6axle: (overrides of the base spec, the book's figure, mph;
    # Sec. 7.4.4, Figs. 7.7-7.13; the book's parameters are not published)
    "base": (lambda b: {}, "121.5"),
    "primary lateral damping x0.5": (
        lambda b: {"primary.lateral_damping": 0.5 * b.primary.lateral_damping},
        "113 (200 lb·s/in per axle)"),
    "primary lateral damping x1.5": (
        lambda b: {"primary.lateral_damping": 1.5 * b.primary.lateral_damping},
        "128 (600 lb·s/in per axle)"),
    "truck yaw inertia +50%": (lambda b: {"truck.yaw_inertia": 1.5 * b.truck.yaw_inertia},
                               "106 (−12.8 %)"),
    "wheelset yaw inertia +50%": (
        lambda b: {"wheelset.yaw_inertia": 1.5 * b.wheelset.yaw_inertia}, "116 (−4.5 %)"),
    "f11 2 Mlb": (lambda b: {"wheel_rail.tread.f11": "2e6 lbf"}, "109"),
    "f11 6 Mlb": (lambda b: {"wheel_rail.tread.f11": "6e6 lbf"}, "121.5"),
    "f33 2 Mlb": (lambda b: {"wheel_rail.tread.f33": "2e6 lbf"}, "152"),
    "f33 6 Mlb": (lambda b: {"wheel_rail.tread.f33": "6e6 lbf"}, "110"),
    "carbody yaw inertia +100%": (
        lambda b: {"carbody.yaw_inertia": 2 * b.carbody.yaw_inertia}, "−2 %"),
    "carbody mass +50%": (lambda b: {"carbody.mass": 1.5 * b.carbody.mass}, "little effect"),
    "truck mass +50%": (lambda b: {"truck.mass": 1.5 * b.truck.mass}, "little effect"),
    "secondary lateral damping x2": (
        lambda b: {"secondary.lateral_damping": 2 * b.secondary.lateral_damping},
        "little effect"),
    "conicity x2": (lambda b: {"wheel_rail.conicity": 2 * b.wheel_rail.conicity},
                    "matters most"),
    "primary lateral stiffness x2": (
        lambda b: {"primary.lateral_stiffness": 2 * b.primary.lateral_stiffness},
        "matters most"),
}
"""Also the rows of docs/validation.md, "Check 6" (python -m tests.validation_tables)."""


def locomotive_sensitivity_speeds() -> dict[str, float]:
    """Critical speed (mph) of locomotive-6axle and of each variation of Sec. 7.4.4."""
    base = presets.load("locomotive-6axle")
    specs = [base.with_overrides(overrides(base))
             for overrides, _ in BOOK_SENSITIVITIES.values()]
    return dict(zip(BOOK_SENSITIVITIES, _mph(stability.critical_speeds(specs))))


@pytest.fixture(scope="module")
def locomotive_sensitivities() -> dict[str, float]:
    return locomotive_sensitivity_speeds()


def test_locomotive_sensitivities_point_the_books_way(locomotive_sensitivities):
    v = locomotive_sensitivities
    base = v["base"]
    assert v["primary lateral damping x0.5"] < base < v["primary lateral damping x1.5"]
    assert v["truck yaw inertia +50%"] < base - 5          # book: 121.5 -> 106 mph
    assert v["wheelset yaw inertia +50%"] < base           # book: 121.5 -> 116 mph
    assert v["f11 2 Mlb"] < v["f11 6 Mlb"]                 # book: 109 -> 121.5 mph
    assert v["f33 2 Mlb"] > v["f33 6 Mlb"]                 # book: 152 -> 110 mph
    assert abs(v["carbody yaw inertia +100%"] / base - 1) < 0.03  # book: -2 %
    for small in ("carbody mass +50%", "truck mass +50%", "secondary lateral damping x2"):
        assert abs(v[small] / base - 1) < 0.05, small      # book: little effect
    changes = {name: abs(speed / base - 1) for name, speed in v.items() if name != "base"}
    assert abs(v["conicity x2"] / base - 1) > 0.25          # book: conicity matters most,
    assert abs(v["primary lateral stiffness x2"] / base - 1) > 0.25  # with k_py
    assert max(changes, key=changes.get) in ("conicity x2", "primary lateral stiffness x2",
                                             "f33 2 Mlb")


def test_freight_car_hunting_frequency_at_35_mph_is_between_the_kinematic_bounds():
    spec = presets.load("freight-three-piece")
    speed = to_si("35 mph", "m/s")
    _, frequency = least_damped(eigenvalues(build_model(spec), np.array([speed])))
    a, b = spec.wheelset.contact_half_distance, spec.truck.half_wheelbase
    free = _klingel(spec, speed)
    assert free * a / np.hypot(a, b) < frequency[0] < free * 1.05  # book: 0.97 Hz (test 1.0)


def test_freight_car_critical_speed_falls_with_conicity_and_rises_with_warp_stiffness():
    base = presets.load("freight-three-piece")
    conicity = _mph(stability.critical_speeds(
        [base.with_overrides({"wheel_rail.conicity": lam}) for lam in (0.05, 0.1, 0.2)]))
    warp = _mph(stability.critical_speeds(
        [base.with_overrides({"secondary.warp_stiffness": k}) for k in (2e5, 2e6, 2e7)]))
    assert conicity[0] > conicity[1] > conicity[2]
    assert warp[0] < warp[1] < warp[2]


def test_friction_elements_enter_as_equivalent_viscous_dampers():
    base = presets.load("freight-three-piece")
    snubber = base.secondary.snubber
    expected = 4 * snubber.friction_force / (
        np.pi * snubber.amplitude * 2 * np.pi * snubber.frequency)
    assert base.secondary.nest_lateral_damping == pytest.approx(
        base.secondary.lateral_damping + expected)
    harder = base.with_overrides({"secondary.snubber.friction_force": "16 kN"})
    assert harder.secondary.nest_lateral_damping == pytest.approx(
        base.secondary.lateral_damping + 2 * expected)


def test_vehicle15_reference_is_unchanged_by_the_families():
    """Guard: the MIT families keep their own model (Tables 3.1/5.1 pin the numbers)."""
    spec = presets.load("mit-conventional-new")
    assert stability.analyze(spec).model == "truck6"
    assert build_model(spec, "vehicle15").size == vehicle15.model(spec).size == 15


# ---------------------------------------------------------------- check 7
@pytest.mark.parametrize("conicity", [0.02, 0.01, 0.005])
def test_wagon_linearisation_and_freight25_agree_in_the_matching_limit(conicity):
    """The matching limit is small conicity (r0·λ/a -> 0) at equal axle loads: the wagon's
    tread forces differ from App. C's by factors 1 + O(r0·λ/a) (next test), which make the
    gap -11.4 % at the preset's λ = 0.125 and -1.6, -0.2, -0.9 % at these λ
    (docs/validation.md, "Check 7")."""
    wagon, car = matching_pair(conicity)
    expected = linear_critical_speed(wagon).critical_speed
    assert stability.analyze(car).critical_speed == pytest.approx(expected, rel=0.02)


def test_wagon_tread_forces_are_app_c_with_load_transfer_and_roll_rate():
    """Term by term at λ = 0.125 (a cone on knife-edge rails, δ = atan λ), linear creep
    (μ -> ∞), no spin creep or gyroscopic term: the wagon's normal loads N/(2 cos δ) scale
    f11, f33 by g = cos(δ)^(-2/3); the roll-moment balance moves load between the wheels
    under a lateral creep force, whose leaning normals add to it: κ = a/(c (a c − r0 s));
    its lateral creepage has the roll rate r0·φ' = r0 λ y'/a. App. C (C-22..C-26) has
    constant loads and ξy = y'/V − ψ."""
    wagon, car = matching_pair(0.125, {"wheel_rail.friction_coefficient": 1e6,
                                       "wheel_rail.creep.f12": "0 N*m",
                                       "wheel_rail.creep.f22": "0 N*m**2",
                                       "wheelset.spin_inertia": 1e-9})
    app_c = wheelset_force_blocks(car)
    ours = wagon_wheelset_blocks(wagon)
    lam, a, r0 = 0.125, car.wheelset.contact_half_distance, car.wheelset.rolling_radius
    c, s = np.cos(np.arctan(lam)), np.sin(np.arctan(lam))
    g, kappa = c ** (-2 / 3), a / (c * (a * c - r0 * s))
    gravity = (c + s * (2 * a * s + r0 * c) / (a * c - r0 * s)) / c
    assert ours.damping_creep[0, 0] == pytest.approx(
        app_c.damping_creep[0, 0] * g * kappa * (1 + r0 * lam / a), rel=1e-4)
    assert ours.stiffness[0, 1] == pytest.approx(app_c.stiffness[0, 1] * g * kappa, rel=1e-4)
    assert ours.damping_creep[1, 1] == pytest.approx(app_c.damping_creep[1, 1] * g, rel=1e-4)
    assert ours.stiffness[1, 0] == pytest.approx(app_c.stiffness[1, 0] * g, rel=1e-4)
    assert ours.stiffness[0, 0] == pytest.approx(app_c.stiffness[0, 0] * gravity, rel=1e-4)


def test_freight25_with_the_wagons_wheel_rail_blocks_meets_the_wagon():
    """At the preset's λ = 0.125 with every wagon term (saturation, spin, gyroscopic) the
    whole gap sits in the wheel/rail blocks: freight25 with the wagon's linearised blocks
    in place of App. C's is within 0.4 % of the wagon (its suspension, inertia mapping)."""
    wagon, car = matching_pair(0.125)
    system = with_wheelset_blocks(freight25.model(car), wheelset_force_blocks(car),
                                  wagon_wheelset_blocks(wagon))
    expected = linear_critical_speed(wagon).critical_speed
    assert scan(system, SpeedGrid()).critical_speed == pytest.approx(expected, rel=0.01)
