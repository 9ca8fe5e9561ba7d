"""Unit handling at the spec boundary (pint).

Numbers inside the solver are SI floats. A spec value may be a plain number (taken as SI)
or a string with units such as ``"1.35e5 lbf/ft"`` or ``"120 mph"``; it is converted to the
SI unit of the field's dimension exactly, with pint's definitions (1 lbf = 4.4482216152605 N,
1 ft = 0.3048 m, 1 slug = 1 lbf·s²/ft).
"""

from __future__ import annotations

import math
import re
from functools import lru_cache
from typing import TYPE_CHECKING, Annotated, Any

import pint
from pydantic import BeforeValidator, WithJsonSchema

_REGISTRY: pint.UnitRegistry[Any] = pint.UnitRegistry()
_REGISTRY.define("slug = lbf * s**2 / ft")


def registry() -> pint.UnitRegistry[Any]:
    """The shared pint unit registry."""
    return _REGISTRY


@lru_cache(maxsize=256)
def _si_unit(si_unit: str) -> pint.Unit:
    return _REGISTRY.Unit(si_unit)


MAX_QUANTITY_LENGTH = 120
"""Longest unit string accepted at the boundary (the longest legitimate one is ~20)."""
MAX_UNIT_TOKENS = 24
"""Most unit names, operators and exponents in one string."""
MAX_UNIT_EXPONENT = 9
"""Largest |exponent| on a unit (``m**2``); any more is no physical unit."""
MAX_PAREN_DEPTH = 2

_NUMBER = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d{1,4})?", re.ASCII)
_TOKEN = re.compile(
    r"\s*(?:(?P<power>\*\*|\^)|(?P<op>[*/·⋅])|(?P<paren>[()])"
    r"|(?P<exponent>[+-]?\d+(?:\.\d+)?)|(?P<name>[A-Za-z_°µμΩ%][A-Za-z0-9_]*))",
    re.ASCII,
)
"""ASCII digits only (``re.ASCII``): Python's ``\\d`` and ``float`` also read Arabic-Indic or
fullwidth digits, which no unit string of a spec means."""


def to_si(value: Any, si_unit: str) -> float:
    """Convert ``value`` (number = already SI, or a string with units) to a float in ``si_unit``.

    Raises ``ValueError`` naming the expected dimension when the units do not match, and for
    any string outside the bounded grammar of :func:`parse_quantity`.
    """
    if isinstance(value, bool):
        raise ValueError("expected a number or a string with units, not a boolean")
    if isinstance(value, (int, float)):
        return _finite(float(value), value)
    if not isinstance(value, str):
        raise ValueError(f"expected a number in {si_unit} or a string with units")
    magnitude, unit = parse_quantity(value)
    try:
        return _finite((magnitude * unit).to(_si_unit(si_unit)).magnitude, value)
    except pint.errors.DimensionalityError:
        raise ValueError(
            f"{value!r} has units {unit:~} but this field needs units "
            f"convertible to {si_unit}"
        ) from None


def parse_quantity(text: str) -> tuple[float, pint.Unit]:
    """Split ``"1.35e5 lbf/ft"`` into a float magnitude and a pint unit, with bounded work.

    pint's own parser evaluates arbitrary arithmetic (``"9**9**9"`` is an integer power that
    holds the GIL for minutes), so a string from outside is first read by this grammar:
    ``number [unit]`` where ``unit`` is names joined by ``*``, ``/``, ``·`` or a space, each
    name optionally raised (``**`` or ``^``) to a number of magnitude at most
    ``MAX_UNIT_EXPONENT``, with at most ``MAX_PAREN_DEPTH`` levels of parentheses and
    ``MAX_UNIT_TOKENS`` tokens, ``MAX_QUANTITY_LENGTH`` characters in all. Only single unit
    names reach pint; the arithmetic on units is done here. Raises ``ValueError`` saying which
    rule the string breaks.
    """
    text = text.strip()
    if len(text) > MAX_QUANTITY_LENGTH:
        raise ValueError(f"a quantity string may have at most {MAX_QUANTITY_LENGTH} characters")
    if any(char.isdigit() and not char.isascii() for char in text):
        raise ValueError(f"cannot parse {text!r} as a quantity: write numbers with the ASCII "
                         "digits 0-9")
    number = _NUMBER.match(text)
    if number is None:
        raise ValueError(f"cannot parse {text!r} as a quantity: it must start with a number")
    magnitude = _finite(float(number.group()), text)
    tokens = _unit_tokens(text[number.end():], text)
    if not tokens:
        return magnitude, _REGISTRY.Unit("dimensionless")
    unit, rest = _unit_product(tokens, text, depth=0)
    if rest:
        raise ValueError(f"cannot parse {text!r} as a quantity: unexpected {rest[0][1]!r}")
    return magnitude, unit


def _unit_tokens(text: str, given: str) -> list[tuple[str, str]]:
    """(kind, text) tokens of a unit expression; ``ValueError`` past the token cap."""
    tokens: list[tuple[str, str]] = []
    position = 0
    while position < len(text):
        if text[position:].isspace():
            break
        match = _TOKEN.match(text, position)
        if match is None or match.end() == position:
            raise ValueError(f"cannot parse {given!r} as a quantity: "
                             f"unexpected {text[position:].strip()[:10]!r}")
        kind = match.lastgroup
        assert kind is not None
        tokens.append((kind, match.group(kind)))
        if len(tokens) > MAX_UNIT_TOKENS:
            raise ValueError(f"a unit may have at most {MAX_UNIT_TOKENS} names and operators")
        position = match.end()
    return tokens


def _unit_product(tokens: list[tuple[str, str]], given: str,
                  depth: int) -> tuple[pint.Unit, list[tuple[str, str]]]:
    """Factors joined by ``*``, ``/`` or juxtaposition, left to right (pint's precedence)."""
    unit, tokens = _unit_factor(tokens, given, depth)
    while tokens and tokens[0] != ("paren", ")"):
        divide = tokens[0] == ("op", "/")
        if tokens[0][0] == "op":
            tokens = tokens[1:]
        factor, tokens = _unit_factor(tokens, given, depth)
        unit = unit / factor if divide else unit * factor
    return unit, tokens


def _unit_factor(tokens: list[tuple[str, str]], given: str,
                 depth: int) -> tuple[pint.Unit, list[tuple[str, str]]]:
    """A unit name, ``1`` (as in ``1/s``) or a parenthesised product, with an optional power."""
    if not tokens:
        raise ValueError(f"cannot parse {given!r} as a quantity: a unit is missing at the end")
    kind, text = tokens[0]
    if (kind, text) == ("paren", "("):
        if depth >= MAX_PAREN_DEPTH:
            raise ValueError(f"a unit may nest at most {MAX_PAREN_DEPTH} parentheses")
        unit, tokens = _unit_product(tokens[1:], given, depth + 1)
        if not tokens or tokens[0] != ("paren", ")"):
            raise ValueError(f"cannot parse {given!r} as a quantity: unbalanced parentheses")
    elif kind == "name":
        unit = _unit_name(text)
    elif (kind, text) == ("exponent", "1"):
        unit = _REGISTRY.Unit("dimensionless")
    else:
        raise ValueError(f"cannot parse {given!r} as a quantity: unexpected {text!r}")
    tokens = tokens[1:]
    if tokens and tokens[0][0] == "power":
        if len(tokens) < 2 or tokens[1][0] != "exponent":
            raise ValueError(f"cannot parse {given!r} as a quantity: a power needs a number")
        exponent = float(tokens[1][1])
        if abs(exponent) > MAX_UNIT_EXPONENT:
            raise ValueError(f"unit exponents are limited to ±{MAX_UNIT_EXPONENT}")
        # pint's stubs type Unit.__pow__ as returning the base PlainUnit
        unit = unit ** (int(exponent) if exponent.is_integer() else exponent)  # type: ignore[assignment]  # pint's stubs type Unit ** n as PlainUnit
        tokens = tokens[2:]
    return unit, tokens


@lru_cache(maxsize=512)
def _unit_name(name: str) -> pint.Unit:
    """One unit name (``lbf``, ``mph``, ``kN``) looked up in the registry."""
    try:
        return _REGISTRY.Unit(name)
    except (pint.errors.UndefinedUnitError, ValueError, AttributeError, TypeError):
        raise ValueError(f"{name!r} is not a unit pint knows") from None


def _finite(number: Any, given: Any) -> float:
    """``number`` as a finite float, or ValueError naming what was given."""
    try:
        result = float(number)
    except (TypeError, ValueError, ArithmeticError):
        raise ValueError(f"{given!r} is not a real number") from None
    if not math.isfinite(result):
        raise ValueError(f"{given!r} is not a finite number")
    return result


def from_si(value: float, unit: str, si_unit: str) -> float:
    """Express an SI value ``value`` (in ``si_unit``) in ``unit`` (e.g. for display)."""
    return float(_REGISTRY.Quantity(value, si_unit).to(unit).magnitude)


def Quantity(si_unit: str) -> Any:
    """Annotated float type accepting SI numbers or unit strings, stored in ``si_unit``.

    Usage: ``mass: Quantity("kg")``. The JSON schema advertises ``number | string``.
    """
    return Annotated[
        float,
        BeforeValidator(lambda v: to_si(v, si_unit)),
        WithJsonSchema(
            {
                "anyOf": [{"type": "number"}, {"type": "string"}],
                "description": f"SI value in {si_unit}, or a string with units",
                "x-unit": si_unit,
            }
        ),
    ]


# SI field types by unit. To mypy each is the float it validates to: a call such as
# ``Quantity("m/s")`` in an annotation is no type to mypy (solver/spec/quantities.py does the
# same for the bounded spec types).
if TYPE_CHECKING:
    Meters = float
    Radians = float
    MetersPerSecond = float
    Seconds = float
    Hertz = float
    Newtons = float
    NewtonMeters = float
else:
    Meters, Radians = Quantity("m"), Quantity("rad")
    MetersPerSecond, Seconds, Hertz = Quantity("m/s"), Quantity("s"), Quantity("Hz")
    Newtons, NewtonMeters = Quantity("N"), Quantity("N*m")
