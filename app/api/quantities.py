"""Request fields that take an SI number or a unit string within a stated physical range.

The range is checked on the SI value, after pint has converted a unit string, so
``"-5 mm"`` and ``-0.005`` break the same rule; NaN and infinities never pass
(:func:`solver.units.to_si`). The JSON schema states the range with the standard keywords at
the property level (``exclusiveMinimum``, ``maximum`` …), which constrain the number branch
only: a generated client can check numbers, and the server checks strings once converted.
"""

from __future__ import annotations

import re
from typing import Annotated, Any

from pydantic import AfterValidator, BeforeValidator, WithJsonSchema

from solver.units import to_si


def BoundedQuantity(si_unit: str, *, minimum: float | None = None,
                    exclusive_minimum: float | None = None, maximum: float | None = None,
                    what: str) -> Any:
    """Annotated float in ``si_unit``: a finite number (SI) or a unit string, at least
    ``minimum`` (or above ``exclusive_minimum``) and at most ``maximum``; ``what`` says
    what the range is (it ends the 422 message)."""

    def in_range(value: float) -> float:
        low_ok = ((minimum is None or value >= minimum)
                  and (exclusive_minimum is None or value > exclusive_minimum))
        if not low_ok or (maximum is not None and value > maximum):
            allowed = _range(si_unit, minimum, exclusive_minimum, maximum)
            raise ValueError(f"{value:.6g} {si_unit} is outside {allowed}: {what}")
        return value

    bounds = {key: value for key, value in (
        ("minimum", minimum), ("exclusiveMinimum", exclusive_minimum), ("maximum", maximum))
        if value is not None}
    return Annotated[
        float,
        BeforeValidator(lambda v: to_si(_plain_number(v), si_unit)),
        AfterValidator(in_range),
        WithJsonSchema({"anyOf": [{"type": "number"}, {"type": "string"}], **bounds,
                        "x-unit": si_unit}),
    ]


PLAIN_NUMBER = re.compile(r"\s*[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d{1,4})?\s*", re.ASCII)
"""A number without a unit, as a query string carries one (``?amplitude=0.003``)."""


def _plain_number(value: Any) -> Any:
    """A string that is only a number means that number in SI, as a JSON number does."""
    return float(value) if isinstance(value, str) and PLAIN_NUMBER.fullmatch(value) else value


def _range(unit: str, minimum: float | None, exclusive_minimum: float | None,
           maximum: float | None) -> str:
    low = (f"[{minimum:g}" if minimum is not None
           else f"({exclusive_minimum:g}" if exclusive_minimum is not None else "(-inf")
    high = f"{maximum:g}]" if maximum is not None else "inf)"
    return f"{low}, {high} {unit}"
