"""Equivalent conicity as EN 15302 defines it (solver.contact.conicity): closed forms, jumps,
equilibrium offsets, asymmetric wheelsets, range errors."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import quad

from solver.contact import library
from solver.contact.conicity import (
    ConicityError,
    equilibrium_offset,
    equivalent_conicity,
    equivalent_conicity_from_delta_r,
    kinematic_oscillation,
    largest_amplitude,
)
from solver.contact.geometry import LEFT, TrackLayout, contact_table
from solver.contact.profiles import from_arrays

AMPLITUDES = np.array([0.0005, 0.001, 0.002, 0.003, 0.005])


def _jump_grid(at: float, lo: float = -0.01, hi: float = 0.01, step: float = 1e-4):
    """A y grid with the node ``at`` twice (the left and right values of a jump)."""
    left = np.arange(lo, at, step)
    right = np.arange(at, hi + step / 2, step)
    return np.concatenate([left, [at], right])


@pytest.mark.parametrize("method", ["en15302", "harmonic"])
@pytest.mark.parametrize("taper", [0.02, 0.1, 0.3])
def test_coned_wheelset_gives_its_cone(method, taper):
    """Δr = 2 γ y (Klingel's coned wheelset): tan γe = γ at every amplitude."""
    y = np.linspace(-0.01, 0.01, 201)
    values = equivalent_conicity_from_delta_r(y, 2 * taper * y, AMPLITUDES, method=method)
    np.testing.assert_allclose(values, taper, rtol=1e-9)


def test_cone_on_a_round_rail_from_the_profiles_matches_the_closed_form():
    """A coned wheel (slope γ) on a 5 mm crown radius rail: Δr from the contact geometry is
    linear, tan γe = γ (a + ρ γ)/(a - r0 γ) (Wickens; the roll about the wheelset centre
    r0 above the rails) at every amplitude, to 0.3 %."""
    gamma = np.tan(0.1)
    table = contact_table(*_cone_on_round_rail(gamma), _cone_layout(), y_max=0.006, n=121)
    a = table.primary("lateral_position")[60, LEFT]
    expected = gamma * (a + 0.005 * gamma) / (a - 0.45 * gamma)
    np.testing.assert_allclose(equivalent_conicity(table, [0.001, 0.002, 0.004]), expected,
                               rtol=3e-3)


def test_delta_r_with_a_jump_at_the_centre_matches_the_closed_form():
    """Δr = 2 λ y + d sign(y): V = λ y² + d |y|, and the wavelength integral is closed:
    I = (2/√λ) (π/2 - arcsin(d / (2 λ ŷ + d))), tan γe = (π/I)²."""
    lam, d = 0.1, 4e-4
    y = _jump_grid(0.0)
    delta_r = 2 * lam * y + d * np.where(np.arange(y.size) > np.flatnonzero(y == 0.0)[0], 1, -1)
    integral = 2 / np.sqrt(lam) * (np.pi / 2 - np.arcsin(d / (2 * lam * AMPLITUDES + d)))
    expected = (np.pi / integral) ** 2
    np.testing.assert_allclose(equivalent_conicity_from_delta_r(y, delta_r, AMPLITUDES),
                               expected, rtol=1e-6)
    assert equilibrium_offset(y, delta_r) == 0.0


def test_delta_r_with_an_off_centre_jump_matches_quadrature():
    """A 1 mm step of Δr at y = 2 mm: below it the cone's value, beyond it the wavelength
    integral of the piecewise potential (scipy quad on V written out by hand), and the
    oscillation is no longer centred: y2 - y0 < y0 - y1."""
    lam, jump, at = 0.1, 1e-3, 0.002
    y = _jump_grid(at)
    delta_r = 2 * lam * y + np.where(np.arange(y.size) > np.flatnonzero(y == at)[0], jump, 0.0)
    oscillation = kinematic_oscillation(y, delta_r, [0.0015, 0.003])
    assert oscillation.conicity[0] == pytest.approx(lam, rel=1e-9)

    def potential(x):
        return lam * x * x + (jump * (x - at) if x > at else 0.0)

    y1, y2 = oscillation.left_turning_point[1], oscillation.right_turning_point[1]
    assert y2 - y1 == pytest.approx(0.006, rel=1e-9)
    assert potential(y1) == pytest.approx(potential(y2), rel=1e-9)
    assert y2 < -y1
    c = potential(y1)
    integral = sum(quad(lambda x: 1 / np.sqrt(max(c - potential(x), 1e-300)), a, b,
                        limit=200)[0] for a, b in ((y1, 0.0), (0.0, at), (at, y2)))
    assert oscillation.conicity[1] == pytest.approx((np.pi / integral) ** 2, rel=1e-5)


def test_half_millimetre_radius_difference_offsets_the_equilibrium():
    """Cone of slope γ on knife-edge-like rails (crown radius ρ = 5 mm) with r_L - r_R =
    Δr0 = 0.5 mm at the profile origins. By hand, for small roll φ: the contact points move
    on the wheels by ∓(y + r0 φ), so Δr = Δr0 + 2γ y + 2γ r0 φ, and both wheels touching
    gives φ (2a - 2γ r0) = Δr0 + 2γ y. Hence Δr = (Δr0 + 2γ y) a/(a - γ r0): zero at
    y0 = -Δr0/(2γ) = -2.492 mm for γ = tan 0.1, and linear about it with the cone's
    λ = γ (a + ρ γ)/(a - r0 γ) (the crown adds ρ γ), which is tan γe at every amplitude."""
    gamma = np.tan(0.1)
    layout = _cone_layout(radius_difference=0.0005)
    table = contact_table(*_cone_on_round_rail(gamma), layout, y_max=0.008, n=161)
    delta_r = table.rolling_radius_difference()
    y0 = equilibrium_offset(table.y, delta_r)
    assert y0 == pytest.approx(-0.0005 / (2 * gamma), rel=1e-3)
    a = float(np.mean(table.interpolate("lateral_position", y0)))
    lam = gamma * (a + 0.005 * gamma) / (a - 0.45 * gamma)
    oscillation = kinematic_oscillation(table.y, delta_r, [0.001, 0.003])
    np.testing.assert_allclose(oscillation.conicity, lam, rtol=3e-3)
    centre = 0.5 * (oscillation.left_turning_point + oscillation.right_turning_point)
    np.testing.assert_allclose(centre, y0, atol=2e-6)


@pytest.fixture(scope="module")
def asymmetric_wheels():
    """S1002 on both sides, and an S1002 turned by 4 mrad (a steeper, re-profiled tread)."""
    s1002 = library.profile("s1002")
    return s1002, s1002.transformed(rotate=-0.004, name="s1002-steeper")


def _s1002_table(wheel_left, wheel_right):
    rail = library.profile("uic60")
    return contact_table(wheel_left, rail, library.layout("s1002", "uic60"), y_max=0.01, n=201,
                         wheel_right=wheel_right)


def test_mirrored_wheelset_gives_the_same_conicity(asymmetric_wheels):
    """Swapping the left and right wheels mirrors the wheelset: Δr'(y) = -Δr(-y), the same
    oscillations, the equilibrium mirrored."""
    plain, steeper = asymmetric_wheels
    ab, ba = _s1002_table(plain, steeper), _s1002_table(steeper, plain)
    amplitudes = [0.001, 0.002, 0.003, 0.004]
    np.testing.assert_allclose(equivalent_conicity(ab, amplitudes),
                               equivalent_conicity(ba, amplitudes), rtol=2e-3)
    y0_ab = equilibrium_offset(ab.y, ab.rolling_radius_difference())
    y0_ba = equilibrium_offset(ba.y, ba.rolling_radius_difference())
    assert y0_ab == pytest.approx(-y0_ba, abs=2e-5)
    assert abs(y0_ab) > 1e-4


def test_asymmetric_wheelset_is_not_the_symmetric_one(asymmetric_wheels):
    """Different left and right wheels: not the value of either symmetric wheelset, and the
    oscillation is centred off y = 0."""
    plain, steeper = asymmetric_wheels
    amplitudes = [0.002, 0.003]
    mixed = equivalent_conicity(_s1002_table(plain, steeper), amplitudes)
    for symmetric in (_s1002_table(plain, plain), _s1002_table(steeper, steeper)):
        assert np.all(np.abs(mixed / equivalent_conicity(symmetric, amplitudes) - 1) > 0.01)


def test_amplitude_out_of_range_names_the_range():
    y = np.linspace(-0.01, 0.01, 201)
    delta_r = 0.4 * y + 0.0005
    assert largest_amplitude(y, delta_r) == pytest.approx(0.00875)
    with pytest.raises(ConicityError, match=r"spans \[-10.000, 10.000\] mm .* y0 = -1.250 mm"
                                            r".* up to 8.750 mm"):
        equivalent_conicity_from_delta_r(y, delta_r, [0.003, 0.009])
    with pytest.raises(ConicityError, match=r"up to 8\.750 mm"):
        equivalent_conicity_from_delta_r(y, delta_r, 0.0088, method="harmonic")
    with pytest.raises(ConicityError, match="positive"):
        equivalent_conicity_from_delta_r(y, delta_r, 0.0)


@pytest.mark.parametrize("pair", ["s1002/uic60", "heumann/worn-rail", "aar-1-20-new/worn-rail"])
def test_the_largest_amplitude_the_table_holds_is_accepted_as_printed(pair):
    """Issue 27: 'holds amplitudes up to 12.000 mm' then refused 12.000 mm (the computed
    limit was 11.999999999999993 mm). The limit itself and its printed value are accepted
    and give the limit's conicity; 1 µm beyond is still refused."""
    from solver.contact.report import PairNames, pair_table

    table = pair_table(PairNames.parse(pair))
    y, delta_r = table.y, table.rolling_radius_difference()
    limit = largest_amplitude(y, delta_r)
    printed = round(limit * 1e3, 3) / 1e3
    at_limit = equivalent_conicity_from_delta_r(y, delta_r, limit)
    assert equivalent_conicity_from_delta_r(y, delta_r, printed) == pytest.approx(at_limit,
                                                                                  rel=1e-9)
    assert np.isfinite(at_limit) and at_limit > 0
    with pytest.raises(ConicityError, match="out of range"):
        equivalent_conicity_from_delta_r(y, delta_r, limit + 1e-6)


def test_delta_r_without_a_sign_change_has_no_equilibrium():
    y = np.linspace(-0.01, 0.01, 21)
    with pytest.raises(ConicityError, match="does not change sign"):
        equivalent_conicity_from_delta_r(y, 0.2 * y + 0.01, 0.001)


def test_bad_tables_are_refused():
    with pytest.raises(ConicityError, match="must not decrease"):
        equivalent_conicity_from_delta_r([0.0, 0.002, 0.001, 0.003], [-1e-4, 0, 1e-4, 2e-4],
                                         0.0005)
    with pytest.raises(ConicityError, match="not three"):
        equivalent_conicity_from_delta_r([-0.001, 0.0, 0.0, 0.0, 0.001], [-1, -1, 0, 1, 1],
                                         0.0005)
    with pytest.raises(ConicityError, match="method must be"):
        equivalent_conicity_from_delta_r([-0.001, 0.0, 0.001], [-1e-4, 0, 1e-4], 5e-4,
                                         method="describing")  # type: ignore[arg-type]  # an invalid method on purpose


def test_equilibrium_of_a_dead_band_is_its_middle():
    """Δr = 0 over |y - 1 mm| ≤ 1 mm (a cylindrical stretch): y0 in the middle of it."""
    y = np.linspace(-0.01, 0.01, 201)
    delta_r = np.where(np.abs(y - 0.001) <= 0.001 + 1e-12, 0.0, 0.2 * (y - 0.001))
    assert equilibrium_offset(y, delta_r) == pytest.approx(0.001, abs=1e-12)


def _cone_on_round_rail(slope):
    u = np.linspace(-0.04, 0.04, 801)
    wheel = from_arrays(u, slope * u, kind="wheel", name="cone")
    t = np.linspace(-1.2, 1.2, 2401)
    rail = from_arrays(0.005 * np.sin(t), 0.005 * (np.cos(t) - 1.0), kind="rail", name="round")
    return wheel, rail


def _cone_layout(radius_difference: float = 0.0) -> TrackLayout:
    return TrackLayout(gauge=1.435, gauge_depth=0.002, inclination=0.0, wheel_offset=0.7215,
                       nominal_radius=0.45, radius_difference=radius_difference)
