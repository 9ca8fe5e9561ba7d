"""Linear critical speed: every zero-damping crossing of the least-damped mode up to V_max.

MIT report Section 2.3.1: the critical speed is the lowest forward speed at which the least
damped eigenvalue has zero damping. The search scans ζ_min(V) on a speed grid (one batched
eigenvalue call), brackets every sign change and refines each with Brent's method
(scipy.optimize.brentq). A sign change from stable to unstable is a 'destabilizing'
crossing (truck hunting, or the start of a carbody-hunting window); the reverse closes a
window. An unstable system at the lowest scanned speed is a kinematic instability. The
batched path (:func:`first_crossings`) brackets the first destabilizing crossing of many
systems at once and refines all of them together by bisection with batched eigenvalues.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import cast

import numpy as np
from scipy.optimize import brentq, minimize_scalar

from solver.mechanics.system import (
    LinearModel,
    LinearSystem,
    SystemStack,
    stacked_state_matrices,
)
from solver.stability.modal import eigenvalues, least_damped, least_damped_ratio

SPEED_TOLERANCE = 1e-4
"""Absolute tolerance on a refined crossing speed, m/s."""
UNSTABLE_SIDE = SPEED_TOLERANCE / 2
"""The frequency of a crossing is read this far (m/s) on its unstable side: at the refined
speed itself the crossing mode's |ζ| can be below ``NEUTRAL_DAMPING``, and a neutral mode
is not the least-damped one (``solver.stability.modal``)."""


@dataclass(frozen=True)
class SpeedGrid:
    """Scan grid: ``count`` speeds from ``minimum`` to ``maximum`` (m/s), evenly spaced."""

    minimum: float = 0.5
    maximum: float = 134.112  # 300 mph
    count: int = 61

    def speeds(self) -> np.ndarray:
        return np.linspace(self.minimum, self.maximum, self.count)


@dataclass(frozen=True)
class Crossing:
    """A zero-damping crossing: speed (m/s), frequency there (Hz), and its direction."""

    speed: float
    frequency: float
    direction: str  # "destabilizing" | "restabilizing"


@dataclass(frozen=True)
class Scan:
    """ζ_min and its frequency on the grid, plus the refined crossings."""

    speeds: np.ndarray
    damping_ratio: np.ndarray
    frequency: np.ndarray
    eigenvalues: np.ndarray
    crossings: list[Crossing]

    @property
    def kinematic_instability(self) -> bool:
        """Unstable already at the lowest scanned speed."""
        return bool(self.damping_ratio[0] < 0)

    @property
    def critical_speed(self) -> float | None:
        """Lowest speed with a zero-damping mode (lowest grid speed if kinematically unstable)."""
        if self.kinematic_instability:
            return float(self.speeds[0])
        first = self.first_destabilizing
        return None if first is None else first.speed

    @property
    def first_destabilizing(self) -> Crossing | None:
        return next((c for c in self.crossings if c.direction == "destabilizing"), None)

    @property
    def critical_frequency(self) -> float | None:
        """Frequency (Hz) of the critical mode: at the first destabilizing crossing, or of the
        least-damped mode at the lowest grid speed if kinematically unstable."""
        if self.kinematic_instability:
            return float(self.frequency[0])
        first = self.first_destabilizing
        return None if first is None else first.frequency


def scan(system: LinearModel, grid: SpeedGrid = SpeedGrid(),
         eig: np.ndarray | None = None) -> Scan:
    """Scan ζ_min(V) over ``grid`` and refine every sign change to ``SPEED_TOLERANCE``.

    A narrow unstable window can fit between two grid speeds where ζ_min is positive at
    both (the freight wagon at K_PY 1e6 N/m is unstable from 18.9 m/s, stable again before
    the next 2.2 m/s grid speed): every grid-local minimum of ζ_min below ``DIP_DAMPING``
    is minimised over its two neighbouring intervals (:func:`_hidden_window`) and, where the
    minimum is negative, both of its crossings are refined too.

    ``eig``: the eigenvalues at ``grid.speeds()`` if the caller has them already.
    """
    speeds = grid.speeds()
    eig = eigenvalues(system, speeds) if eig is None else eig
    zeta, freq = least_damped(eig)
    brackets = [(speeds[i], speeds[i + 1], zeta[i] >= 0)
                for i in np.nonzero(np.signbit(zeta[:-1]) != np.signbit(zeta[1:]))[0]]
    for i in range(1, len(speeds) - 1):
        if 0 <= zeta[i] < DIP_DAMPING and zeta[i] <= min(zeta[i - 1], zeta[i + 1]):
            brackets += _hidden_window(system, speeds[i - 1], speeds[i + 1])
    crossings = []
    for low, high, destabilizing in sorted(brackets):
        speed = brentq(lambda v: least_damped_ratio(system, v), low, high,
                       xtol=SPEED_TOLERANCE)
        probe = speed + UNSTABLE_SIDE if destabilizing else speed - UNSTABLE_SIDE
        _, f = least_damped(eigenvalues(system, np.array([probe])))
        crossings.append(Crossing(float(speed), float(f[0]),
                                  "destabilizing" if destabilizing else "restabilizing"))
    return Scan(speeds, zeta, freq, eig, crossings)


DIP_DAMPING = 0.01
"""A grid-local minimum of ζ_min below this is searched for an unstable window between the
grid speeds (a dip to 1 % damping on a 2.2 m/s grid can hide a window of ~1 m/s)."""


def _hidden_window(system: LinearModel, low: float, high: float) -> list[tuple[float, float, bool]]:
    """Brackets (low, high, destabilizing) of an unstable window inside [low, high] whose
    ends are stable: ζ_min is minimised there (bounded Brent, scipy.optimize); none if the
    minimum stays positive."""
    dip = minimize_scalar(lambda v: least_damped_ratio(system, v), bounds=(low, high),
                          method="bounded", options={"xatol": SPEED_TOLERANCE})
    if dip.fun >= 0:
        return []
    return [(low, float(dip.x), True), (float(dip.x), high, False)]


BATCH_GRID = SpeedGrid(count=21)
"""Coarser scan for the batched path: the refinement, not the grid, sets the accuracy."""


def first_crossings(systems: list[LinearModel], grid: SpeedGrid = BATCH_GRID,
                    tolerance: float = SPEED_TOLERANCE) -> np.ndarray:
    """Critical speed (m/s) of each system; NaN where stable up to ``grid.maximum``.

    Kinematically unstable systems get ``grid.minimum``. M, C, K systems of one size are
    refined together (:func:`_batched_first_crossings`); any other linear model (a state
    matrix given directly, e.g. the freight wagon's linearisation) by :func:`scan`.
    """
    result = np.full(len(systems), np.nan)
    batched = [k for k, s in enumerate(systems) if isinstance(s, LinearSystem)]
    for size in {systems[k].size for k in batched}:
        rows = [k for k in batched if systems[k].size == size]
        result[rows] = _batched_first_crossings(
            [cast(LinearSystem, systems[k]) for k in rows], grid, tolerance)
    for k in sorted(set(range(len(systems))) - set(batched)):
        critical = scan(systems[k], grid).critical_speed
        result[k] = np.nan if critical is None else critical
    return result


SCAN_BLOCK = 4
"""Grid speeds evaluated per batched eigenvalue call of the first-crossing search; a system
leaves the scan after the block where it first goes unstable (same result, fewer calls)."""


def _batched_first_crossings(systems: list[LinearSystem], grid: SpeedGrid,
                             tolerance: float) -> np.ndarray:
    """First crossing of M, C, K systems of one size: the grid is scanned upwards in blocks
    of ``SCAN_BLOCK`` speeds, each system only until its first unstable block, and the
    first unstable grid interval of every system is refined together by the Illinois
    variant of regula falsi on ζ_min(V)."""
    speeds = grid.speeds()
    stack = SystemStack.of(systems, np.broadcast_to(speeds, (len(systems), len(speeds))))
    zeta = np.full((len(systems), len(speeds)), np.nan)
    active = np.arange(len(systems))
    for start in range(0, len(speeds), SCAN_BLOCK):
        block = speeds[start:start + SCAN_BLOCK]
        zeta[active, start:start + len(block)] = _least_damped_stack(
            _rows(stack, active, np.broadcast_to(block, (len(active), len(block)))))
        active = active[~(zeta[active, start:start + len(block)] < 0).any(axis=1)]
        if active.size == 0:
            break
    unstable = zeta < 0
    has = unstable.any(axis=1)
    first = np.argmax(unstable, axis=1)
    result = np.full(len(systems), np.nan)
    result[has & (first == 0)] = grid.minimum
    rows = np.nonzero(has & (first > 0))[0]
    if rows.size:
        above = first[rows]
        below = above - 1
        result[rows] = _illinois(
            stack, rows, speeds[below], zeta[rows, below], speeds[above], zeta[rows, above],
            tolerance,
        )
    return result


def critical_frequencies(systems: list[LinearModel], critical: np.ndarray) -> np.ndarray:
    """Frequency (Hz) of the mode that goes unstable at each system's critical speed (NaN
    where that is NaN): the least-damped mode ``UNSTABLE_SIDE`` above it; M, C, K systems of
    one size in one batched eigenvalue call."""
    speeds = critical + UNSTABLE_SIDE
    result = np.full(len(systems), np.nan)
    rows = [int(k) for k in np.nonzero(np.isfinite(speeds))[0]]
    batched = [k for k in rows if isinstance(systems[k], LinearSystem)]
    for size in {systems[k].size for k in batched}:
        group = [k for k in batched if systems[k].size == size]
        stack = SystemStack.of([cast(LinearSystem, systems[k]) for k in group],
                               speeds[group, None])
        result[group] = least_damped(np.linalg.eigvals(stacked_state_matrices(stack)))[1][:, 0]
    for k in sorted(set(rows) - set(batched)):
        result[k] = least_damped(eigenvalues(systems[k], speeds[k:k + 1]))[1][0]
    return result


def _least_damped_stack(stack: SystemStack) -> np.ndarray:
    return least_damped(np.linalg.eigvals(stacked_state_matrices(stack)))[0]


def _rows(stack: SystemStack, rows: np.ndarray, speeds: np.ndarray) -> SystemStack:
    """Systems ``rows`` of ``stack`` at the speeds ``speeds`` (one row of speeds each)."""
    return SystemStack(
        stack.mass[rows], stack.damping_suspension[rows], stack.damping_creep[rows],
        stack.damping_gyro[rows], stack.stiffness[rows], speeds,
    )


def _at_speeds(stack: SystemStack, rows: np.ndarray, speeds: np.ndarray) -> np.ndarray:
    """ζ_min of systems ``rows`` of ``stack``, each at its own speed."""
    return _least_damped_stack(_rows(stack, rows, speeds[:, None]))[:, 0]


def _illinois(stack: SystemStack, rows: np.ndarray, low: np.ndarray, z_low: np.ndarray,
              high: np.ndarray, z_high: np.ndarray, tolerance: float,
              max_iterations: int = 60) -> np.ndarray:
    """Root of ζ_min on [low, high] (ζ_min(low) ≥ 0 > ζ_min(high)) for every row at once.

    Illinois regula falsi: the secant point replaces the end of equal sign; an end kept
    twice in a row has its ζ halved, which keeps superlinear convergence.
    """
    low, high = low.astype(float).copy(), high.astype(float).copy()
    z_low, z_high = z_low.astype(float).copy(), z_high.astype(float).copy()
    side = np.zeros(len(rows), dtype=int)
    active = np.arange(len(rows))
    for _ in range(max_iterations):
        active = active[(high[active] - low[active]) > tolerance]
        if active.size == 0:
            break
        lo, hi, zl, zh = low[active], high[active], z_low[active], z_high[active]
        trial = np.clip(hi - zh * (hi - lo) / (zh - zl), lo + tolerance / 4, hi - tolerance / 4)
        z = _at_speeds(stack, rows[active], trial)
        stable = z >= 0
        low[active] = np.where(stable, trial, lo)
        z_low[active] = np.where(stable, z, np.where(side[active] == -1, zl / 2, zl))
        high[active] = np.where(stable, hi, trial)
        z_high[active] = np.where(stable, np.where(side[active] == 1, zh / 2, zh), z)
        side[active] = np.where(stable, 1, -1)
    result: np.ndarray = 0.5 * (low + high)
    return result
