"""Invariants of the wheel/rail forces (Kanoje et al. 2017, Section 3)."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from solver.nonlinear import contact as C
from solver.nonlinear import parameters as P
from solver.nonlinear.contact import _creep, wheelset_contact

coordinates = st.tuples(
    st.floats(-0.0079, 0.0079), st.floats(-0.01, 0.01),
    st.floats(-0.2, 0.2), st.floats(-0.5, 0.5),
)


@settings(max_examples=60, deadline=None)
@given(coordinates, st.floats(5.0, 60.0))
def test_mirror_symmetry(wagon, state, speed):
    """Mirroring the wheelset about the track centreline mirrors its forces (tread contact)."""
    y, psi, ydot, psidot = state
    p = P.pack(wagon, speed)
    rail = 3e-5
    right = wheelset_contact(y, psi, ydot, psidot, rail, -rail, 0, 0, p)
    left = wheelset_contact(-y, -psi, -ydot, -psidot, rail, -rail, 0, 0, p)
    assert np.isclose(right[0], -left[0], rtol=1e-9, atol=1e-6)
    assert np.isclose(right[1], -left[1], rtol=1e-9, atol=1e-6)
    assert np.isclose(right[2], -left[3], rtol=1e-9, atol=1e-6)


@settings(max_examples=60, deadline=None)
@given(coordinates, st.floats(5.0, 60.0))
def test_normal_loads_carry_the_axle_load(wagon, state, speed):
    """Tread loads stay positive and sum to about the axle load (Section 3.2)."""
    p = P.pack(wagon, speed)
    out = wheelset_contact(*state, 0.0, 0.0, 0, 0, p)
    loads = np.array(out[6:8])
    assert np.all(loads > 0.0)
    assert np.isclose(loads.sum(), wagon.wheelset.axle_load, rtol=0.05)


def test_centred_wheelset_feels_no_net_force(wagon):
    out = wheelset_contact(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0, 0, P.pack(wagon, 20.0))
    assert abs(out[0]) < 1e-9 and abs(out[1]) < 1e-9
    assert out[2] > 0.0 > out[3]  # each rail is pushed outwards by its tread


@settings(max_examples=80, deadline=None)
@given(coordinates, st.floats(5.0, 60.0), st.floats(0.0, 8e4), st.sampled_from([0.0, 1.2]))
def test_saturated_creep_never_exceeds_adhesion(wagon, state, speed, load, flange_angle):
    """Section 3.1: √(F_CX² + F_CY'²) ≤ μ F_N at every patch, tread or flange."""
    y, psi, ydot, psidot = state
    p = P.pack(wagon, speed)
    side = np.array([1.0, -1.0])
    angle = np.array([p[P.TREAD_CONTACT_ANGLE] + flange_angle, p[P.TREAD_CONTACT_ANGLE]])
    phi = 0.125 * y / 0.717
    w = np.zeros((12, 2))
    w[C.SIDE] = side
    w[C.RADIUS] = [0.5 + 0.125 * y, 0.5 - 0.125 * y]
    w[C.COS], w[C.SIN] = np.cos(angle + side * phi), np.sin(angle + side * phi)
    normal = w[C.NORMAL] = np.array([load, 0.5 * load])
    _creep(w, ydot, phi, 0.125 * ydot / 0.717, psi, psidot, p)
    in_plane = np.hypot(w[C.CX], w[C.CY] / w[C.COS])
    assert np.all(in_plane <= wagon.wheel_rail.friction_coefficient * normal * (1 + 1e-12) + 1e-9)


def test_creep_coefficients_scale_with_the_patch_load_as_hertz(wagon):
    """Section 3.1 (docs/validation.md, wagon item 6): at twice the nominal load a patch has
    f11, f33 × 2^(2/3), f12 × 2 and f22 × 2^(4/3); seen through the spin-only forces of
    ``_creep`` (ξx = ξy = 0, friction so large that nothing saturates)."""
    p = P.pack(wagon, 30.0)
    p[P.FRICTION] = 1e12
    nominal = p[P.NOMINAL_LOAD]
    coefficients = np.array(C.load_scaled_coefficients(2.0 * nominal, p))
    at_nominal = np.array([p[P.F11], p[P.F12], p[P.F22], p[P.F33]])
    np.testing.assert_allclose(coefficients / at_nominal,
                               [2 ** (2 / 3), 2.0, 2 ** (4 / 3), 2 ** (2 / 3)], rtol=1e-12)

    def spin_forces(load: float) -> tuple[float, float]:
        w = np.zeros((12, 1))
        w[C.SIDE], w[C.RADIUS] = 1.0, p[P.ROLLING_RADIUS]
        w[C.COS], w[C.SIN] = np.cos(0.3), np.sin(0.3)
        w[C.NORMAL] = load
        _creep(w, 0.0, 0.0, 0.0, 0.0, 0.0, p)
        return w[C.CY, 0], w[C.MZ, 0]

    (lateral, moment), (lateral_2, moment_2) = spin_forces(nominal), spin_forces(2 * nominal)
    assert np.isclose(lateral_2 / lateral, 2.0, rtol=1e-9)  # f12 ξsp
    assert np.isclose(moment_2 / moment, 2 ** (4 / 3), rtol=1e-9)  # f22 ξsp
