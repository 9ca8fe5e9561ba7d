"""The wagon's linear model for the stability scan, and its linear critical speed.

The freight wagon of Kanoje et al. (issue 6) is linearised numerically about its centred
state (``solver.nonlinear.linearize``), with massless first-order rails, so it has no
M, C, K form; :class:`FirstOrderSystem` gives the stability scan and the mode shapes what
they need: state matrices at any speed and the names of the position coordinates (the
first ``len(dofs)`` states). The family registry (``solver.families``) names it as the
wagon's linear model ``wagon42``, so ``stability.analyze`` and
:func:`linear_critical_speed` run one and the same scan (``stability.critical_speed.scan``):
every zero-damping crossing of the least-damped mode, refined by Brent's method.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from typing import Any

import numpy as np
from numpy.typing import ArrayLike

from solver.nonlinear.hunting_kind import coordinate_mass
from solver.nonlinear.linearization import linearize
from solver.nonlinear.states import coordinate_labels
from solver.spec.freight import FreightWagonSpec
from solver.stability.critical_speed import Crossing, SpeedGrid, scan


@dataclass(frozen=True)
class FirstOrderSystem:
    """x' = A(V) x; ``dofs`` names the position states at the top of x."""

    dofs: tuple[str, ...]
    state_matrix: Callable[[float], np.ndarray]
    coordinate_mass: tuple[float, ...] | None = None
    """Mass or inertia of each position coordinate (kg, kg·m²), for naming modes by their
    kinetic-energy distribution (``solver.stability.tracking``); None if unknown."""

    @property
    def size(self) -> int:
        return len(self.dofs)

    def state_matrices(self, speeds: ArrayLike) -> np.ndarray:
        """A at each speed, shape (len(speeds), n, n)."""
        return np.stack([self.state_matrix(float(v)) for v in np.atleast_1d(speeds)])


def freight_wagon_model(spec: FreightWagonSpec) -> FirstOrderSystem:
    """The wagon's state matrix A(V) about the centred state (``linearize``)."""
    return FirstOrderSystem(tuple(coordinate_labels()), lambda v: linearize(spec, v)[0],
                            coordinate_mass(spec))


@dataclass(frozen=True)
class LinearStability:
    """Linear critical speed of the wagon (least-damped mode reaching zero damping)."""

    critical_speed: float | None
    """m/s; None when stable over the whole range (the grid minimum if unstable there)"""
    frequency_at_critical: float | None
    """Hz"""
    speeds: list[float]
    """Scan speeds, m/s"""
    least_damped_damping_ratio: list[float]
    """ζ of the least-damped mode at each scan speed, -"""
    least_damped_frequency: list[float]
    """Frequency of that mode, Hz"""
    crossings: list[Crossing] = field(default_factory=list)
    """Every zero-damping crossing of the scan, by speed (unstable windows included)"""

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready dictionary (SI)."""
        return asdict(self)


def linear_critical_speed(spec: FreightWagonSpec,
                          grid: SpeedGrid = SpeedGrid()) -> LinearStability:
    """Lowest speed on ``grid`` (m/s) where the least-damped mode of ``linearize`` has zero
    damping, with every crossing: the stability scan of ``solver.stability`` (issue 12's
    fix: a narrow unstable window, e.g. 15.8-19.1 m/s at K_PY 3.6e5 N/m, is found)."""
    result = scan(freight_wagon_model(spec), grid)
    return LinearStability(
        result.critical_speed, result.critical_frequency, result.speeds.tolist(),
        result.damping_ratio.tolist(),
        result.frequency.tolist(), list(result.crossings),
    )
