"""The "full" linear wheel/rail terms (issue 25): roll-rate creepage, load transfer, patch
load and contact lever, and the Garg freight car against the Kanoje wagon in the matching
limit (docs/validation.md, "Full linear wheel/rail terms")."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from solver import presets, stability
from solver.assembly import VehicleModel, three_piece
from solver.nonlinear import linear_critical_speed, parameters
from solver.nonlinear.contact import wheelset_contact
from solver.stability.critical_speed import SpeedGrid, scan
from solver.stability.wheelrail import FULL_TERMS, Assumptions, wheelset_force_blocks
from tests.stability.chapter7_reductions import RIGID, matching_pair, wagon_wheelset_blocks

MATCHING_LIMIT = {"wheel_rail.friction_coefficient": 1e6, "wheel_rail.creep.f12": "0 N*m",
                  "wheel_rail.creep.f22": "0 N*m**2", "primary.lateral_stiffness": RIGID}
"""Wagon fields of the matching limit: large μ (linear creep), f12 = f22 = 0, primary
lateral as rigid as the car's adapters."""
CONICITIES = [0.005, 0.01, 0.02, 0.05, 0.075, 0.1, 0.125]


def full_matching_pair(conicity: float, contact_angle: float | None = None):
    """The wagon and the Garg car of check 7 in the matching limit, the car with "full"
    terms and its creep coefficients given at the static wheel load as the wagon's (so
    that both scale them to the same patch load). δ0 = σ = λ unless ``contact_angle``."""
    wagon, car = matching_pair(conicity, MATCHING_LIMIT)
    overrides = {"wheel_rail.nominal_normal_load": car.axle_load / 2,
                 "wheel_rail.linear_terms": "full"}
    if contact_angle is not None:
        overrides["wheel_rail.contact_angle"] = contact_angle
    return wagon, car.with_overrides(overrides)


def without_carbody_gravity(model: VehicleModel) -> VehicleModel:
    """The car without its carbody roll weight term -W·h·φ, which the wagon has not."""
    return replace(model, elements=tuple(e for e in model.elements
                                         if e.name != "carbody.gravity"))


def car_critical_speed(car, assumptions: Assumptions = Assumptions()) -> float:
    model = without_carbody_gravity(three_piece.freight_car(car, assumptions))
    speed = scan(model.linear_system(), SpeedGrid()).critical_speed
    assert speed is not None
    return speed


@pytest.mark.parametrize("name", [n for n in presets.names()
                                  if n != "indian-freight-empty"])
def test_every_preset_keeps_the_app_c_terms(name):
    """The presets' Tables 3.1/5.1/5.2 and ch. 7 numbers rest on App. C: none asks for
    "full", and App. C is "full" with every term switched off."""
    spec = presets.load(name)
    assert spec.wheel_rail.linear_terms == "mit-app-c"
    full = spec.with_overrides({"wheel_rail.linear_terms": "full"})
    assert np.allclose(wheelset_force_blocks(full).stiffness,
                       wheelset_force_blocks(spec, Assumptions(full_terms=FULL_TERMS)).stiffness)


@pytest.mark.parametrize("conicity", [0.01, 0.125])
def test_full_blocks_are_the_wagons_linearised_tread_forces(conicity):
    """On the wagon's own geometry (a cone on knife-edge rails, δ0 = atan λ, σ = λ, Δ = 0)
    every term of the "full" blocks is the wagon's compiled contact linearised at the
    centred state (central differences, rails held) to 1e-4 of the block's largest entry."""
    wagon, car = full_matching_pair(conicity, contact_angle=math.atan(conicity))
    ours, wagons = wheelset_force_blocks(car), wagon_wheelset_blocks(wagon)
    for block in ("damping_creep", "damping_gyro", "stiffness"):
        expected = getattr(wagons, block)
        scale = np.abs(expected).max(axis=1, keepdims=True)
        assert np.abs(getattr(ours, block) - expected) / scale == pytest.approx(0, abs=1e-4)
    assert ours.stiffness[1, 1] == pytest.approx(_wagon_yaw_gravity(wagon), rel=1e-6)


def _wagon_yaw_gravity(wagon, step: float = 1e-9) -> float:
    """-∂M_Z/∂ψ of the wagon's compiled contact at y = ψ = 0 on undeflected rails (central
    differences): the yaw gravitational stiffness, three orders below its row's f33 term,
    which the 42-state centred state moves by up to 0.8 % (its rails stand apart by their
    static deflection under the steady lateral normal components)."""
    p = parameters.pack(wagon, 30.0)
    moment = [wheelset_contact(0.0, sign * step, 0.0, 0.0, 0.0, 0.0, 0, 0, p)[1]
              for sign in (1.0, -1.0)]
    return -(moment[0] - moment[1]) / (2 * step)


@pytest.mark.parametrize("conicity", CONICITIES)
def test_with_full_terms_the_garg_car_and_the_wagon_agree(conicity):
    """Issue 25: same loads, δ0 = σ = λ, Δ = 0, f12 = f22 = 0, rigid primary lateral, large
    μ, no carbody roll weight on either side: linear critical speeds within 0.5 % (App. C
    is -0.6 to -12.5 % off)."""
    wagon, car = full_matching_pair(conicity)
    expected = linear_critical_speed(wagon).critical_speed
    assert car_critical_speed(car) == pytest.approx(expected, rel=0.005)


def test_roll_rate_and_load_transfer_each_raise_the_critical_speed():
    """At λ = 0.125 the roll rate (×(1 + r0σ/a) on the lateral creep damping) and the load
    transfer (×κ on the lateral creep force) each add lateral creep damping and raise the
    critical speed by several per cent; the patch load (f11, f33 × cos(δ0)^(-2/3)) and the
    contact lever (a - r0 tan δ0) move it by less than 0.1 %."""
    _, car = full_matching_pair(0.125)
    car = car.with_overrides({"wheel_rail.linear_terms": "mit-app-c"})
    app_c = car_critical_speed(car)
    moved = {term: car_critical_speed(car, Assumptions(full_terms=frozenset({term}))) / app_c - 1
             for term in FULL_TERMS}
    assert moved["roll_rate"] > 0.05
    assert moved["load_transfer"] > 0.03
    assert abs(moved["patch_load"]) < 1e-3
    assert abs(moved["contact_lever"]) < 1e-3


def test_the_spec_field_reaches_freight25_and_the_assembled_car():
    """``wheel_rail.linear_terms = "full"`` gives ``stability.analyze`` (hand-derived
    freight25) and the assembled car the same critical speed."""
    _, car = full_matching_pair(0.05)
    model = three_piece.freight_car(car)
    assembled = scan(model.linear_system(), SpeedGrid()).critical_speed
    assert stability.analyze(car).critical_speed == pytest.approx(assembled, rel=1e-6)


def _lateral_force_from_the_balance(spec, y: float, creep: float, roll_moment: float) -> float:
    """Σ(F_CY + F_NY) of a wheelset displaced by y, with each patch's lateral creep force
    ``creep`` in its contact plane and a roll moment I_wy·(V/r0)·ψ' on the wheelset (the
    gyroscopic one, entering the balance as Kanoje's −I_WY θ'ψ'): the normal loads solved
    exactly from the vertical and roll balance about the axle centre (Kanoje Sec. 3.2),
    contact angles δ0 ± (Δ + σ)y/a in track axes, radii r0 ± λy, contacts at ±a."""
    wr, ws = spec.wheel_rail, spec.wheelset
    a, r0, lam = ws.contact_half_distance, ws.rolling_radius, wr.conicity
    sides = np.array([1.0, -1.0])
    angle = wr.contact_angle + sides * (wr.contact_angle_difference + wr.roll_coefficient) * y / a
    radius = r0 + sides * lam * y
    lateral, vertical = creep * np.cos(angle), sides * creep * np.sin(angle)
    balance = np.array([np.cos(angle), sides * (a * np.cos(angle) - radius * np.sin(angle))])
    rhs = np.array([spec.axle_load - vertical.sum(),
                    -(sides * a * vertical + radius * lateral).sum() - roll_moment])
    normal = np.linalg.solve(balance, rhs)
    return float((lateral - sides * normal * np.sin(angle)).sum())


@pytest.mark.parametrize("name", ["mit-conventional-heumann", "mit-conventional-new"])
def test_load_transfer_terms_are_the_linearised_roll_balance(name):
    """On the Heumann wheel's geometry (λ 0.2, δ0 0.195, Δ 4.0, σ 0.17: all different, so
    beyond the wagon's cone) and the new wheel's (0.05, Δ = 0) the load-transfer terms are
    the central differences of the exact balance: the gravitational stiffness, κ on the
    lateral creep force and the lever of a roll moment."""
    spec = presets.load(name)
    blocks = wheelset_force_blocks(spec, Assumptions(full_terms=frozenset({"load_transfer"}),
                                                     f12_sign=0.0, gyroscopic_sign=1.0))
    f11 = wheelset_force_blocks(spec).damping_creep[0, 0] / 2
    spin = spec.wheelset.spin_inertia / spec.wheelset.rolling_radius
    c = np.cos(spec.wheel_rail.contact_angle)

    def slope(argument: str, step: float) -> float:
        """∂F_Y/∂argument at the centred state, central differences."""
        at = {"y": 0.0, "creep": 0.0, "roll_moment": 0.0}
        forward = _lateral_force_from_the_balance(spec, **{**at, argument: step})
        backward = _lateral_force_from_the_balance(spec, **{**at, argument: -step})
        return (forward - backward) / (2 * step)

    assert blocks.stiffness[0, 0] == pytest.approx(-slope("y", 1e-6), rel=1e-6)
    assert blocks.damping_creep[0, 0] / (2 * f11) == pytest.approx(
        slope("creep", 1.0) / (2 * c), rel=1e-9)
    assert -blocks.damping_gyro[0, 1] / spin == pytest.approx(slope("roll_moment", 1.0),
                                                              rel=1e-9)
