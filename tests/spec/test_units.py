"""The bounded quantity grammar at the spec boundary (solver.units.parse_quantity)."""

from __future__ import annotations

import contextlib
import time

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from solver.units import MAX_QUANTITY_LENGTH, to_si

HOSTILE = [
    "9**9**9",
    "10**10**10 lbf/ft",
    "1 m**9999999",
    "2**2**2**2**2**2 N/m",
    "(" * 60 + "m" + ")" * 60,
    " * ".join(["m"] * 400),
    "1 " + "*".join(["lbf"] * 30),
    "1e99999 N/m",
    "1 m**1e9",
]


@pytest.mark.parametrize("text", HOSTILE)
def test_hostile_unit_strings_are_refused_at_once(text):
    """Refused in ~10 us by the grammar; pint evaluating them held the GIL for >= 90 s. The
    bound is loose (0.5 s) so that a loaded machine does not fail it; it still catches the
    freeze by five orders of magnitude."""
    start = time.perf_counter()
    with pytest.raises(ValueError):
        to_si(text, "N/m")
    assert time.perf_counter() - start < 0.5


@pytest.mark.parametrize(
    ("text", "unit", "expected"),
    [
        ("1.35e5 lbf/ft", "N/m", 1.35e5 * 4.4482216152605 / 0.3048),
        ("120 mph", "m/s", 120 * 0.44704),
        ("12 slug*ft**2", "kg*m**2", 12 * 4.4482216152605 / 0.3048 * 0.3048**2),
        ("3 kN*s/m", "N*s/m", 3000.0),
        ("2 N·s/m", "N*s/m", 2.0),
        ("5 1/s", "1/s", 5.0),
        ("4 (lbf*s)/ft", "N*s/m", 4 * 4.4482216152605 / 0.3048),
        ("5 lbf ft/rad", "N*m/rad", 5 * 4.4482216152605 * 0.3048),
        ("1 m^2/s**2", "m**2/s**2", 1.0),
        ("0.05", "dimensionless", 0.05),
        ("-3.5e-2 mm", "m", -3.5e-5),
    ],
)
def test_ordinary_unit_strings_convert_exactly(text, unit, expected):
    assert to_si(text, unit) == pytest.approx(expected, rel=1e-14)


def test_over_long_strings_name_the_limit():
    with pytest.raises(ValueError, match=str(MAX_QUANTITY_LENGTH)):
        to_si("1 " + "m" * MAX_QUANTITY_LENGTH, "m")


@settings(max_examples=400, deadline=200)
@given(st.text(alphabet="0123456789.eE+-*/^() mNlbfts·", max_size=200))
def test_any_string_of_unit_characters_is_answered_quickly(text):
    """Whatever the string, the answer is a float or a ValueError, within the deadline."""
    with contextlib.suppress(ValueError):
        to_si(text, "N/m")


@pytest.mark.parametrize("text", ["١٠٠٠٠٠ lbf/ft", "１２０ mph", "1.5e٣ N/m", "2 m**²"])
def test_digits_outside_ascii_are_refused(text):
    """Python's float() reads Arabic-Indic and fullwidth digits; a unit string does not."""
    with pytest.raises(ValueError, match="ASCII digits"):
        to_si(text, "N/m")
