"""Rounded corners for the piecewise-linear laws of the curving model.

Newton's method stalls on a kink of the residual; each corner of a piecewise-linear law
is replaced by the hyperbola ramp(v) = (v + sqrt(v² + w²))/2, which differs from
max(v, 0) by at most w/2 (at v = 0) and by w²/(4|v|) away from it. Compiled, so that the
curving kernels call them too.
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True)
def ramp(v, width: float):
    """Smoothed max(v, 0) over ``width`` (same units as v)."""
    return 0.5 * (v + np.sqrt(v * v + width * width))


@njit(cache=True)
def ramp_slope(v, width: float):
    """d ramp / dv (0 ≤ · ≤ 1); a step at 0 for zero width."""
    if width == 0.0:
        return 1.0 if v > 0 else 0.0
    return 0.5 * (1.0 + v / np.sqrt(v * v + width * width))


@njit(cache=True)
def smooth_clip(x, low: float, high: float, width: float):
    """Π_[low,high](x) with corners rounded over ``width``."""
    return low + ramp(x - low, width) - ramp(x - high, width)


@njit(cache=True)
def smooth_clip_slope(x, low: float, high: float, width: float):
    """d smooth_clip / dx."""
    return ramp_slope(x - low, width) - ramp_slope(x - high, width)


@njit(cache=True)
def compact_ramp(v, width: float):
    """max(v, 0) with its corner rounded on one side only: 0 for v ≤ 0 (exactly),
    v²/(2w) on 0 < v < w, v - w/2 beyond (C¹; a stop that touches only once v > 0)."""
    if v <= 0.0:
        return 0.0
    if v < width:
        return 0.5 * v * v / width
    return v - 0.5 * width


@njit(cache=True)
def compact_ramp_slope(v, width: float):
    """d compact_ramp / dv: 0, v/w, 1 on the three pieces."""
    if v <= 0.0:
        return 0.0
    if v < width:
        return v / width
    return 1.0


@njit(cache=True)
def compact_clip(x, low: float, high: float, width: float):
    """Π_[low,high](x) with each corner rounded on [corner - w/2, corner + w/2] only
    (:func:`compact_ramp`): exactly x between, exactly low or high beyond (C¹)."""
    return (x - compact_ramp(x - high + 0.5 * width, width)
            + compact_ramp(low - x + 0.5 * width, width))


@njit(cache=True)
def compact_clip_slope(x, low: float, high: float, width: float):
    """d compact_clip / dx."""
    return (1.0 - compact_ramp_slope(x - high + 0.5 * width, width)
            - compact_ramp_slope(low - x + 0.5 * width, width))
