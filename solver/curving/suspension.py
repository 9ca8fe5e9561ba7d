"""Piecewise-linear primary springs of the curving model (MIT report App. H.1.2).

Lateral: trilinear hardening spring (Fig. H.4) with rates KPY1 (= k_py) up to DY1, KPY2 up
to DY2 and KPY3 beyond (a stop when KPY3 ≫ KPY2). Longitudinal: bilinear spring (Fig. H.5),
KPX1 (= k_px) up to DX1 and KPX2 beyond. Both are odd functions of the deflection; their
corners are rounded over 2 % of the first breakpoint (``solver.curving.smoothing``).
Without breakpoints in the spec the springs are linear, as in the stability models. The
force and its slope are compiled (the truck equations of ``solver.curving.truck_kernel``
call them); :class:`SpringLaw` holds one spring's rates and breakpoints as arrays.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import cast

import numpy as np
from numba import njit

from solver.curving.smoothing import ramp, ramp_slope
from solver.spec.vehicle import PrimarySuspension

CORNER_FRACTION = 0.02
"""Corner rounding width as a fraction of the first breakpoint."""


@dataclass(frozen=True)
class SpringLaw:
    """Odd piecewise-linear spring: slope rates[0], changing to rates[k] beyond
    breakpoints[k-1] (N/m, m), corners rounded over ``width`` (m)."""

    rates: np.ndarray
    breakpoints: np.ndarray
    width: float

    @classmethod
    def of(cls, rates: list[float], breakpoints: list[float]) -> SpringLaw:
        width = CORNER_FRACTION * breakpoints[0] if breakpoints else 0.0
        return cls(np.array(rates, dtype=float), np.array(breakpoints, dtype=float), width)


def lateral_law(primary: PrimarySuspension) -> SpringLaw:
    """One axlebox's lateral spring (Fig. H.4)."""
    if primary.lateral_breakpoints is None:
        return SpringLaw.of([primary.lateral_stiffness], [])
    # set whenever lateral_breakpoints is (the spec validator pairs them)
    beyond = cast("tuple[float, float]", primary.lateral_stiffnesses_beyond)
    return SpringLaw.of([primary.lateral_stiffness, *beyond], list(primary.lateral_breakpoints))


def longitudinal_law(primary: PrimarySuspension) -> SpringLaw:
    """One axlebox's longitudinal spring (Fig. H.5)."""
    if primary.longitudinal_breakpoint is None:
        return SpringLaw.of([primary.longitudinal_stiffness], [])
    # set whenever longitudinal_breakpoint is (the spec validator pairs them)
    rates = [primary.longitudinal_stiffness, cast(float, primary.longitudinal_stiffness_beyond)]
    return SpringLaw.of(rates, [primary.longitudinal_breakpoint])


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def spring_force(deflection, rates, breakpoints, width):  # type: ignore[no-untyped-def]  # numba kernel: numba types the arguments at compile time
    """Force of a :class:`SpringLaw` at ``deflection`` (m), N."""
    force = rates[0] * deflection
    for k in range(breakpoints.size):
        extra = rates[k + 1] - rates[k]
        force += extra * (ramp(deflection - breakpoints[k], width)
                          - ramp(-deflection - breakpoints[k], width))
    return force


# Untyped on purpose: numba infers the argument types; @njit is untyped to mypy.
@njit(cache=True)
def spring_slope(deflection, rates, breakpoints, width):  # type: ignore[no-untyped-def]  # numba kernel: numba types the arguments at compile time
    """d(:func:`spring_force`)/d(deflection), N/m."""
    slope = rates[0]
    for k in range(breakpoints.size):
        extra = rates[k + 1] - rates[k]
        slope += extra * (ramp_slope(deflection - breakpoints[k], width)
                          + ramp_slope(-deflection - breakpoints[k], width))
    return slope
