"""MIT report Figs. 4.3/4.4 (Section 4.1): one wheelset with new wheels at zero angle of
attack on a 10° curve under a prescribed lateral force (experiment and its reading of the
report in mit_fig_4_3.py; tabulated in docs/validation.md "Open: flange-patch saturation").
"""

from __future__ import annotations

import numpy as np
import pytest
from mit_fig_4_3 import (
    LBF,
    PUBLISHED_L_OVER_V_AT_14000,
    PUBLISHED_UNSATURATED_UP_TO_LB,
    Point,
    model,
    sweep,
)

SATURATES_EARLY = (
    "our flange patch is in full slip (β ≥ 3) from the onset of flange contact up to ~11,400 lb "
    "and leaves it as it takes load: at the two-point jump its longitudinal creepage is fixed "
    "by r_F - r_T (0.382 in: 0.027, 0.024 after the spin balance) and f33·|ξx|/(μN) ∝ "
    "N^(-1/3) (G-10), so a lightly loaded flange patch is always saturated; the report's "
    "'not until 14,000 lb' needs |ξx| < 0.008 at 1,000 lb (validation.md, issue 10)")


def plotted() -> list[Point]:
    """The points of Fig. 4.3's range with the flange in contact (1,000..14,000 lb)."""
    return [p for p in sweep() if 0 < p.lateral_force <= PUBLISHED_UNSATURATED_UP_TO_LB * LBF]


@pytest.mark.xfail(strict=True, reason=SATURATES_EARLY)
def test_flange_patch_unsaturated_up_to_14000_lb() -> None:
    saturated = [round(p.lateral_force / LBF) for p in plotted() if p.flange.beta >= 3]
    assert not saturated, f"flange patch in full slip at {saturated} lb"


def test_two_point_contact_at_the_flange_clearance_over_the_plotted_range() -> None:
    """'the lateral excursion equals the flange clearance and the outer wheel is in two
    point tread-flange contact for the range of lateral forces plotted' (Section 4.1)."""
    clearance = model()[0].switch_excursion
    for p in plotted():
        assert p.lateral == pytest.approx(clearance, abs=1e-6)
        assert 0.0 < p.flange_share < 1.0


def test_l_over_v_near_1_2_at_14000_lb() -> None:
    """'(L/V) ≈ 1.2 (equivalent to a wheelset lateral force of 14,000 lb)': one decimal."""
    point = next(p for p in sweep() if p.lateral_force == pytest.approx(14000 * LBF))
    assert point.l_over_v == pytest.approx(PUBLISHED_L_OVER_V_AT_14000, abs=0.05)


def test_flange_patch_obeys_appendix_g() -> None:
    """The kernel's flange creep force is Kalker's linear force scaled by ε(β) (G-11..G-13):
    |F|/(μN) = β - β²/3 + β³/27 below β = 3, exactly 1 (full slip) at or above it."""
    for p in sweep()[1:]:
        f, beta = p.flange, p.flange.beta
        expected = 1.0 if beta >= 3 else beta - beta ** 2 / 3 + beta ** 3 / 27
        assert f.saturation == pytest.approx(expected, rel=1e-9)
        np.testing.assert_allclose(f.creep, np.multiply(f.creep_to_linear, f.linear),
                                   rtol=1e-9, atol=1e-9)


def test_flange_patch_desaturates_as_it_takes_load() -> None:
    """With the patch geometry fixed at the two-point jump, β_x = f33|ξx|/(μN) ∝ |ξx|·N^(-1/3)
    (G-10) and β_y = |f12 ξsp|/(μN) does not depend on N: as the flange takes load (N up, |ξx|
    down as the wheel rolls more on its flange) β falls at every step of lateral force."""
    points = sweep()[1:]
    assert np.all(np.diff([p.flange.normal_load for p in points]) > 0)
    assert np.all(np.diff([abs(p.flange.creepage[0]) for p in points]) < 0)
    assert np.all(np.diff([p.flange.beta for p in points]) < 0)
