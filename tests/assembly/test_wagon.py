"""The Kanoje wagon assembled (``solver.assembly.wagon``) reproduces the hand-derived wagon42
(frozen in ``tests/reference/wagon42.py``): the same equations of motion, eigenvalues and
critical speed for the preset and 24 random specs, and the registry builds it (issue 25)."""

from __future__ import annotations

import numpy as np
import pytest

from solver import presets, stability
from solver.assembly.wagon import wagon
from solver.nonlinear import states as S
from solver.stability.critical_speed import SPEED_TOLERANCE, SpeedGrid, scan
from solver.stability.families import build
from solver.stability.wheelrail import DEFAULT_ASSUMPTIONS
from tests.assembly.configurations import RANDOM_SETS, perturbed
from tests.reference.wagon42 import freight_wagon_model

PRESET = "indian-freight-empty"
N = S.N_COORDINATES
BODY_ROWS, RAIL_ROWS = slice(N, 2 * N), slice(2 * N, S.N_STATES)
SPEEDS = (10.0, 44.0, 90.0)
REFERENCE_ROUND_OFF = 3e-8
"""Relative bound (in norm) on the difference of the equations: the reference's central
differences with a 1e-9 step carry up to 4e-7 of a row's largest entry in single contact
entries (the yaw moment's left and right terms cancel) against the assembly's exact
complex-step Jacobian; measured ≤ 8.8e-9 on the bodies' rows and ≤ 8.8e-10 on the rails'
over the preset, its variants and the 24 random specs (tests/assembly/test_wagon_jacobian.py
checks the exact Jacobian itself)."""


def wagon_random_specs(seed: int = 42) -> list:
    """``RANDOM_SETS`` wagons with every float of the preset × U(0.7, 1.3), seeded; the
    flange contact angle (70°, unused in tread contact) kept below its 1.5 rad bound."""
    rng = np.random.default_rng(seed)
    base = presets.load(PRESET)
    specs = []
    for _ in range(RANDOM_SETS):
        data = perturbed(base.model_dump(mode="json"), rng)
        data["wheel_rail"]["flange_contact_angle"] = base.wheel_rail.flange_contact_angle
        specs.append(type(base).parse(data))
    return specs


def _forces(spec, a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The equations behind A: the bodies' rows times their masses (−K, −C, −K_rail
    columns of M q'' = Q) and the rails' rows times C_R (−K, −C of C_R ẏ_R = F_R − K_R y_R)."""
    mass = np.array(wagon(spec).coordinate_mass)
    return mass[:, None] * a[BODY_ROWS], spec.rail.lateral_damping * a[RAIL_ROWS]


def _assert_same_equations(spec) -> None:
    assembled, reference = wagon(spec), freight_wagon_model(spec)
    assert assembled.coordinate_mass == pytest.approx(reference.coordinate_mass, rel=1e-15)
    assert assembled.dofs == reference.dofs
    for speed in SPEEDS:
        ours = _forces(spec, assembled.state_matrix(speed))
        theirs = _forces(spec, reference.state_matrix(speed))
        for block in range(2):
            error = np.linalg.norm(ours[block] - theirs[block]) / np.linalg.norm(theirs[block])
            assert error < REFERENCE_ROUND_OFF, (speed, block, error)


def test_preset_has_the_hand_derived_equations():
    """M, C, K of the bodies and the rails' rows to the reference's round-off (3.9e-9 and
    2e-10 measured)."""
    _assert_same_equations(presets.load(PRESET))


@pytest.mark.parametrize("override", [
    {"secondary.yaw_breakaway_torque": 0.0}, {"wheel_rail.creep_law": "fastsim"},
    {"wheel_rail.creep_law": "kalker-linear"}, {"wheel_rail.creep_law": "polach"},
    {"wheel_rail.creep.f12": 0.0}], ids=str)
def test_variants_have_the_hand_derived_equations(override):
    """No centre-plate torque without a breakaway torque; every creep law at its spin
    operating point; no spin coupling."""
    _assert_same_equations(presets.load(PRESET).with_overrides(override))


def test_random_specs_have_the_hand_derived_equations():
    for spec in wagon_random_specs():
        _assert_same_equations(spec)


def _assert_same_critical_speed(spec) -> float | None:
    """Critical speeds within the scan's Brent tolerance (the two refinements stop apart
    by up to it) and the eigenvalues at the reference's crossing to 1e-9."""
    assembled, reference = wagon(spec).linear_model(), freight_wagon_model(spec)
    ours, theirs = scan(assembled, SpeedGrid()), scan(reference, SpeedGrid())
    if theirs.critical_speed is None:
        assert ours.critical_speed is None
        return None
    assert ours.critical_speed == pytest.approx(theirs.critical_speed, abs=2 * SPEED_TOLERANCE)
    speed = np.array([theirs.critical_speed])
    ours_roots = np.sort_complex(np.linalg.eigvals(assembled.state_matrices(speed)[0]))
    theirs_roots = np.sort_complex(np.linalg.eigvals(reference.state_matrices(speed)[0]))
    assert np.abs(ours_roots - theirs_roots).max() < 1e-9 * np.abs(theirs_roots).max()
    return ours.critical_speed


def test_preset_critical_speed():
    assert _assert_same_critical_speed(presets.load(PRESET)) == pytest.approx(44.13, abs=0.01)


def test_random_specs_critical_speeds():
    speeds = [_assert_same_critical_speed(spec) for spec in wagon_random_specs()]
    assert sum(s is not None for s in speeds) >= RANDOM_SETS // 2


def test_quasi_static_rails_are_condensed_exactly():
    """With C_R = 0 the rails are condensed (r = -K_rr⁻¹(K_rq q + C_rq q')); the reference
    took one fixed-point pass y_R = F_R/K_R (its error ∂F_R/∂y_R/K_R ≈ 1e-4 on a rail
    correction of that order): equations within 1e-6, critical speed within 1e-4, and the
    rails' states constant."""
    spec = presets.load(PRESET).with_overrides({"rail.lateral_damping": 0.0})
    assembled, reference = wagon(spec), freight_wagon_model(spec)
    ours, theirs = assembled.state_matrix(40.0), reference.state_matrix(40.0)
    assert not ours[RAIL_ROWS].any() and not ours[:, RAIL_ROWS].any()
    error = np.linalg.norm(ours[BODY_ROWS] - theirs[BODY_ROWS]) / np.linalg.norm(theirs[BODY_ROWS])
    assert error < 1e-6
    speed = scan(assembled.linear_model(), SpeedGrid()).critical_speed
    assert speed == pytest.approx(scan(reference, SpeedGrid()).critical_speed, rel=1e-4)


def test_the_registry_builds_the_assembly():
    """``wagon42`` of the registry and ``stability.analyze`` are the assembled wagon."""
    spec = presets.load(PRESET)
    model = build(spec, "wagon42", "front", DEFAULT_ASSUMPTIONS)
    assert np.array_equal(model.state_matrices(np.array([30.0]))[0],
                          wagon(spec).state_matrix(30.0))
    result = stability.analyze(spec)
    assert result.model == "wagon42"
    assert result.critical_speed == pytest.approx(
        scan(wagon(spec).linear_model(), SpeedGrid()).critical_speed, abs=1e-9)


def test_the_carbody_has_no_roll_weight_and_the_rails_no_mass():
    """The wagon's equations carry no -W·h·φ on the carbody (the Garg car's element) and
    its rails are massless: the assembly keeps both."""
    model = wagon(presets.load(PRESET))
    names = {element.name for element in model.vehicle.elements}
    assert "carbody.gravity" not in names
    mass = model.vehicle.linear_system().mass
    assert not mass[N:].any() and np.all(np.diag(mass)[:N] > 0)


def test_held_rail_blocks_split_the_contact_by_speed():
    """K, C_creep/V + V·C_gyro of the curving model's contacts are the wagon's contact
    Jacobian (rails held) at a third speed, to round-off (1.8e-14 measured: the split is
    exact and the Jacobian has no difference error)."""
    model = wagon(presets.load(PRESET))
    blocks = model.held_rail_blocks()
    speed = 25.0
    jacobian = model.contact_jacobian(speed)[0][:2]
    rates = blocks.damping_creep / speed + speed * blocks.damping_gyro
    assert np.abs(rates + jacobian[:, [2, 3]]).max() < 1e-12 * np.abs(rates).max()
    assert np.abs(blocks.stiffness + jacobian[:, [0, 1]]).max() < 1e-12 * np.abs(
        blocks.stiffness).max()
    assert np.abs(blocks.damping_gyro).max() > 0


@pytest.mark.parametrize(("torque", "sliding"), [(None, True), (1e7, False)])
def test_centre_plates_slide_in_a_curve_unless_their_torque_is_large(torque, sliding):
    """On 300 m both trucks turn by ≈ κ·l_s = 17.5 mrad against the carbody: K_Sψ times
    that exceeds the preset's T_0 (10.2 kN·m), so the plates slide; with T_0 = 1e7 N·m
    they stick and the turn is K_Sψ's alone."""
    from tests.assembly.curving_cases import FamilyCase, centre_plate_turns

    overrides = () if torque is None else (("secondary.yaw_breakaway_torque", torque),)
    case = FamilyCase(PRESET, overrides)
    secondary = case.spec().secondary
    turns = centre_plate_turns(case.solve(300.0), 300.0)
    assert turns[0] < 0 < turns[1]  # the trucks turn oppositely against the carbody
    assert all((secondary.yaw_stiffness * abs(t) > secondary.yaw_breakaway_torque) == sliding
               for t in turns)


def test_a_rigid_motion_of_the_bodies_deflects_no_suspension_element():
    """Moving every body (not the rails) laterally and yawing it about the wagon's centre
    deflects no primary, secondary or centre-plate element: their attachment points are
    where the bodies are (this fails if an axlebox or a secondary sits at the wrong x)."""
    vehicle = wagon(presets.load(PRESET)).vehicle
    q = vehicle.rigid_motion(0.01, 0.002)
    q[N:] = 0.0  # the rails stay on the track
    forces = vehicle.linear_system().stiffness @ q
    assert np.abs(forces[:N]).max() < 1e-9 * np.abs(vehicle.linear_system().stiffness).max()
