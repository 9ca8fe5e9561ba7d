"""Physics every assembled curving equilibrium must obey, for each family
(tests/assembly/curving_cases.py): mirror symmetry of the two curve directions, tangent
track at zero curvature, the power balance F-33, the radial-steering limit and the growth
of the work with curvature and with the primary longitudinal stiffness."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from solver.assembly.curving import AssembledCurving, CurvingState
from solver.curving import CurvingConvergenceError
from tests.assembly.curving_cases import FAMILIES, FamilyCase, condition, mirror_names

FLANGING = 300.0
"""Radius of the flanging curve of the checks, m."""


@pytest.mark.parametrize("family", FAMILIES)
def test_mirror_symmetry(family: str) -> None:
    """The left-hand curve is the mirror image: lateral, roll and yaw change sign,
    longitudinal displacements move to the mirrored body, the wheels swap."""
    case = FamilyCase(family)
    right, left = (case.solve(FLANGING, 0.05, direction) for direction in (1, -1))
    for name, mirrored_name in mirror_names(case).items():
        value, mirrored = right.coordinates[name], left.coordinates[mirrored_name]
        expected = value if name.endswith(".longitudinal") else -value
        assert mirrored == pytest.approx(expected, abs=1e-9, rel=1e-6), name
    for w_right, w_left in zip(right.wheelsets, left.wheelsets):
        np.testing.assert_allclose(w_left.patches.work[::-1], w_right.patches.work,
                                   rtol=1e-6, atol=1e-9)
        np.testing.assert_allclose(w_left.flange_share[::-1], w_right.flange_share,
                                   atol=1e-9)


@pytest.mark.parametrize("family", FAMILIES)
def test_zero_curvature_is_tangent_track(family: str) -> None:
    """κ = 0 without cant deficiency is centred running on tangent track: every body
    centred, static wheel loads on the treads, left and right wheels alike (the spin
    creepage of the coned treads still does work); a very large radius approaches it."""
    case = FamilyCase(family)
    equations = case.equations(condition(math.inf))
    tangent = equations.solve()
    assert max(abs(v) for v in tangent.coordinates.values()) < 1e-12
    for w in tangent.wheelsets:
        np.testing.assert_allclose(w.patches.force[:, :, 2].sum(axis=1),
                                   equations.contact.wheel_loads, rtol=1e-9)
        np.testing.assert_allclose(w.flange_share, 0.0, atol=1e-6)  # smoothed corner
        assert w.patches.work[0].sum() == pytest.approx(w.patches.work[1].sum(), rel=1e-9)
    nearly = case.solve(1e7)
    assert max(abs(v) for v in nearly.coordinates.values()) < 1e-4
    assert nearly.total_work == pytest.approx(tangent.total_work, rel=1e-3)


@pytest.mark.parametrize("cant_deficiency", [0.0, 0.1])
@pytest.mark.parametrize("radius", [600.0, 300.0])
@pytest.mark.parametrize("family", FAMILIES)
def test_power_balance(family: str, radius: float, cant_deficiency: float) -> None:
    """Σ patch work = the external power per unit distance (F-33) to 1e-9."""
    state = FamilyCase(family).solve(radius, cant_deficiency)
    assert state.power_balance_error <= 1e-9
    assert state.residual < 1e-9


SOFT_YAW = {
    "mit": {"primary.longitudinal_stiffness": 1.0, "secondary.yaw_stiffness": 1.0},
    "locomotive-4axle": {"primary.longitudinal_stiffness": 1.0},
    "locomotive-6axle": {"primary.longitudinal_stiffness": 1.0,
                         "primary.lateral_stiffness": 1.0e3},
    "freight-three-piece": {"primary.longitudinal_stiffness": 1.0,
                            "primary.yaw_stiffness": 1.0,
                            "secondary.center_plate_friction.friction_torque": 0.0},
    "indian-freight-empty": {"primary.longitudinal_stiffness": 1.0,
                             "primary.lateral_stiffness": 1.0e3},
}
"""Wheelsets free to yaw in their frames (the six-axle truck's middle axle also free
laterally: three axles cannot all sit on one frame's line at their pure-rolling offsets;
the wagon's too: its stiff primary lateral, 3.6e7 N/m, holds both axles on the frame's line
and a lateral creep force, with its angle of attack, takes the difference). Garg's car
without its centre-plate friction, in both: on any curve the truck turns under the carbody,
the centre plate slides and its friction torque turns the bolster against the warp
stiffness, a warp (Wolf 2004's "resistance to bolster rotation") of the same size at every
radius, which the radial-steering limit is not about."""
WITHOUT_FRICTION = {
    "freight-three-piece": (("secondary.center_plate_friction.friction_torque", 0.0),)}


@pytest.mark.parametrize("family", FAMILIES)
def test_radial_steering_limit(family: str) -> None:
    """With no yaw restraint each wheelset steers towards the radial position on a tread
    curve: its angle of attack falls to a few % of a rigid wheelset's b/R (it does not
    vanish: at its pure-rolling offset the contact-angle difference pushes it back, and
    only a lateral creep force, ψ ≈ k_grav·y/(2 f11), balances that), far below the stiff
    truck's lead angle."""
    radius = 3000.0
    stiff = FamilyCase(family, WITHOUT_FRICTION.get(family, ())).solve(radius)
    soft_case = FamilyCase(family, tuple(SOFT_YAW[family].items()))
    soft = soft_case.solve(radius)
    geometric = soft_case.spec().truck.half_wheelbase / radius
    assert abs(stiff.lead_angle_of_attack) > 0.2 * geometric
    for w in soft.wheelsets:
        assert abs(w.yaw) <= 0.06 * geometric


@pytest.mark.parametrize("family", FAMILIES)
def test_work_grows_with_curvature_and_longitudinal_stiffness(family: str) -> None:
    works = [FamilyCase(family).solve(r).flanging_wheel_work for r in (1000.0, 600.0, 300.0,
                                                                      200.0)]
    assert np.all(np.diff(works) > 0)
    spec = FamilyCase(family).spec()
    kpx = spec.primary.longitudinal_stiffness
    stiffer = [FamilyCase(family, (("primary.longitudinal_stiffness", f * kpx),)
                          ).solve(FLANGING).flanging_wheel_work for f in (0.5, 1.0, 2.0)]
    assert np.all(np.diff(stiffer) > 0)


def test_no_equilibrium_is_reported() -> None:
    """A half carbody held laterally by nothing under an unbalanced force has no
    equilibrium: the solve raises with the curvature reached, not a silent result."""
    case = FamilyCase("mit", (("secondary.lateral_stiffness", 0.0),
                              ("interaxle.shear_stiffness", 0.0)))
    with pytest.raises(CurvingConvergenceError, match="no equilibrium beyond curvature"):
        case.solve(FLANGING, 0.1)


LEAD_YAW = 2e-3
"""A lead-wheelset yaw misalignment ψ1m (rad, Fig. H.8) of the checks below."""


def _misaligned(family: str, radius: float, direction: int, misalignment: dict[str, float]
                ) -> CurvingState:
    """The family's equilibrium with resting offsets of named coordinates."""
    plain = FamilyCase(family).equations(condition(radius), direction)
    return AssembledCurving(plain.model, plain.contact, plain.curve, direction,
                            misalignment=misalignment).solve()


@pytest.mark.parametrize("family", ["locomotive-4axle", "locomotive-6axle"])
def test_misalignment_steers_on_tangent_track(family: str) -> None:
    """Each truck's lead wheelset yawed ψ1m in its frame on tangent track: its suspension pulls it
    towards ψ1m, its creep forces back to the track (the angle of attack has ψ1m's sign,
    less than ψ1m), and it rolls along the yaw into a lateral offset; the mirrored
    misalignment gives the mirror image, every coordinate negated."""
    case = FamilyCase(family)
    leads = ("wheelset1.yaw", f"wheelset{len(case.model(case.spec()).contacts) // 2 + 1}.yaw")
    plus = _misaligned(family, math.inf, 1, dict.fromkeys(leads, LEAD_YAW))
    minus = _misaligned(family, math.inf, 1, dict.fromkeys(leads, -LEAD_YAW))
    lead = plus.wheelsets[0]
    assert 0 < lead.yaw < LEAD_YAW
    assert abs(lead.lateral) > 1e-5
    for name, value in plus.coordinates.items():
        assert minus.coordinates[name] == pytest.approx(-value, rel=1e-6, abs=1e-12), name
    for w_plus, w_minus in zip(plus.wheelsets, minus.wheelsets):
        np.testing.assert_allclose(w_minus.patches.work[::-1], w_plus.patches.work,
                                   rtol=1e-6, atol=1e-9)


def test_misalignment_mirror_symmetry_on_a_curve() -> None:
    """On the left-hand curve the mirrored misalignment (lateral and yaw offsets negated)
    gives the mirror image of the right-hand curve's equilibrium."""
    family = "locomotive-6axle"
    offsets = {"wheelset1.lateral": 1e-3, "wheelset1.yaw": LEAD_YAW,
               "wheelset3.yaw": -1e-3, "wheelset4.lateral": -1e-3}
    right = _misaligned(family, FLANGING, 1, offsets)
    left = _misaligned(family, FLANGING, -1, {k: -v for k, v in offsets.items()})
    for name, mirrored_name in mirror_names(FamilyCase(family)).items():
        value, mirrored = right.coordinates[name], left.coordinates[mirrored_name]
        expected = value if name.endswith(".longitudinal") else -value
        assert mirrored == pytest.approx(expected, abs=1e-9, rel=1e-6), name
    aligned = FamilyCase(family).solve(FLANGING)
    assert abs(right.lead_angle_of_attack - aligned.lead_angle_of_attack) > 1e-4


TRACTION = 20e3
"""Drive torque per wheelset of the checks below, N·m (about 40 kN of tractive effort per
axle on the 0.5 m wheels: 0.2 of the wheel loads, 2/3 of the friction 0.3)."""


def _driven(family: str, radius: float, direction: int = 1,
            torque: float = TRACTION) -> AssembledCurving:
    plain = FamilyCase(family).equations(condition(radius), direction)
    return AssembledCurving(plain.model, replace(plain.contact, drive_torque=torque),
                            plain.curve, direction)


@pytest.mark.parametrize("family", ["locomotive-4axle", "locomotive-6axle"])
def test_drive_torque_is_the_tractive_effort(family: str) -> None:
    """On tangent track each driven wheelset's contact forces balance the torque about its
    axle (the spin equilibrium: their moment about the axle is -T, exactly), and their
    longitudinal creep forces sum to T/r0 (the rest, 1e-4, is the spin creep moments'
    share about the axle through the contact angle); the power balance F-33 holds with the
    torque's power T·Ω/V; and so for braking (-T)."""
    for torque in (TRACTION, -TRACTION):
        equations = _driven(family, math.inf, torque=torque)
        state = equations.solve()
        r0 = equations.contact.nominal_radius
        assert state.power_balance_error <= 1e-9
        for w in state.wheelsets:
            assert w.moment[1] == pytest.approx(-torque, rel=1e-9)
            assert w.patches.creep[..., 0].sum() == pytest.approx(torque / r0, rel=2e-4)


@pytest.mark.parametrize("family", ["locomotive-4axle", "locomotive-6axle"])
def test_traction_on_a_curve(family: str) -> None:
    """On the 300 m curve the driven vehicle is the mirror image of itself on the left-hand
    curve, its power balance holds with the torque, and traction worsens the curving: the
    longitudinal creep forces it takes from the friction the steering moment shares (App.
    G's saturation of the resultant creep force) leave the lead wheelset at a larger angle
    of attack and the patches doing more work."""
    right, left = (_driven(family, FLANGING, direction).solve() for direction in (1, -1))
    for name, mirrored_name in mirror_names(FamilyCase(family)).items():
        value, mirrored = right.coordinates[name], left.coordinates[mirrored_name]
        expected = value if name.endswith(".longitudinal") else -value
        assert mirrored == pytest.approx(expected, abs=1e-9, rel=1e-6), name
    assert right.power_balance_error <= 1e-9
    coasting = FamilyCase(family).solve(FLANGING)
    assert right.lead_angle_of_attack > coasting.lead_angle_of_attack
    assert right.total_work > coasting.total_work
