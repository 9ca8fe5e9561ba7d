"""Plot of a wheelset's contact: Δr(y), the contact angles and tan γe(ŷ) (EN 15302 and the
harmonic linearisation), the three curves engineers judge a profile pair by."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike

from app.plots.render import new_figure
from solver.contact.conicity import (
    Method,
    equilibrium_offset,
    equivalent_conicity_from_delta_r,
    largest_amplitude,
)

if TYPE_CHECKING:  # matplotlib is imported by the first figure drawn (app.plots.render)
    from matplotlib.figure import Figure

CURVE_POINTS = 50
"""Amplitudes at which the tan γe curve is drawn."""


def conicity_figure(y: ArrayLike, delta_r: ArrayLike, *, title: str,
                    contact_angle: tuple[ArrayLike, ArrayLike] | None = None) -> Figure:
    """Δr(y) [mm], contact angles left/right [rad] when known (profile input), and tan γe vs
    amplitude [mm] by both methods, from 0.1 mm to the largest amplitude the table holds
    for both."""
    y, delta_r = np.asarray(y, dtype=float), np.asarray(delta_r, dtype=float)
    panels = 3 if contact_angle is not None else 2
    fig = new_figure(7.0, 2.6 * panels)
    axes = fig.subplots(panels, 1)
    axes[0].plot(y * 1e3, delta_r * 1e3, color="C0")
    axes[0].axhline(0.0, color="k", lw=0.6)
    axes[0].set_xlabel("lateral displacement y [mm]")
    axes[0].set_ylabel("Δr = r_L - r_R [mm]")
    axes[0].set_title(title)
    if contact_angle is not None:
        left, right = contact_angle
        axes[1].plot(y * 1e3, np.asarray(left), color="C1", label="left wheel")
        axes[1].plot(y * 1e3, np.asarray(right), color="C2", label="right wheel")
        axes[1].set_xlabel("lateral displacement y [mm]")
        axes[1].set_ylabel("contact angle δ [rad]")
        axes[1].legend()
    y0 = equilibrium_offset(y, delta_r)
    reach = min(largest_amplitude(y, delta_r), y0 - y[0], y[-1] - y0)  # both methods
    amplitudes = np.linspace(1.0e-4, reach, CURVE_POINTS)
    curve = axes[-1]
    styles: tuple[tuple[Method, str], ...] = (("en15302", "-"), ("harmonic", "--"))
    for method, style in styles:
        values = equivalent_conicity_from_delta_r(y, delta_r, amplitudes, method=method)
        curve.plot(amplitudes * 1e3, values, style, label=method)
    curve.set_xlabel("amplitude ŷ [mm]")
    curve.set_ylabel("equivalent conicity tan γe [-]")
    curve.legend()
    return fig
