"""Bifurcation diagram of the wagon's hunting: pseudo-arclength continuation of its periodic
orbits in speed from the Hopf point (True; Kaas-Petersen; the DYTSI approach).

Unknowns u = (x₀ without the section coordinate, T, V), scaled (``shooting.state_scale``,
T by the Hopf period, V by 1 m/s); equations: the half-period shooting residual
r(u) = R φ(T/2; x₀, V) − x₀ = 0 (``solver.nonlinear.shooting``) and the arclength condition
τ_k · (u − u_k) = Δs. Each step:

1. predictor u = u_k + Δs τ_k, with τ_k the unit tangent (the null vector of ∂r/∂u at u_k,
   oriented along τ_(k−1));
2. corrector: chord Newton on [r; τ_k·(u − u_k) − Δs] with the Jacobian of u_k and Broyden
   updates, to ‖r‖∞ ≤ ``tolerance`` (scaled by y_FC), on the step grid of u_k's run while
   the contacts allow (a replay, ≈half the cost of an adaptive run);
3. at the new point the full Jacobian (42 + 1 replayed difference runs), the tangent and the
   Floquet multipliers; a step that does not converge in ``MAX_ITERATIONS`` or turns the
   tangent by more than ``MAX_TURN`` is halved; easy steps grow by 1.5 up to ``max_step``.
   (With ``stability="folds"`` the tangent is the secant of the last two points and the
   Jacobian the corrector's Broyden update; a failed step refreshes both from a full
   Jacobian. With ``stability_interval`` k > 1 the full Jacobian comes every k-th orbit,
   past grazings, at folds and where a stable stretch ends — bisected between its last
   stable and first unstable orbit —, the tangent elsewhere from the Broyden Jacobian:
   the attractors' stretches of the critical speed, where the Jacobians cost most.)

Start: the Hopf point V_H of ``linear_critical_speed`` with the trivial orbit x_c (centred
state), T_H = 2π/ω_H and the tangent τ₀ = (Re v, 0, 0) of its hunting eigenvector v
(phased so that y_W1 = 0 with ẏ_W1 > 0 on the section): the first step is the orbit of
amplitude ≈Δs₀ along the eigenvector, corrected with the Jacobian of the linearised map
(``_Continuation.linear_jacobian``; a full one at the first orbit gives its stability).

Start from an attractor (``start``): where the branch from the Hopf point never restabilises
(K_PX ≥ 1e7 N/m: it zig-zags unstable through flange grazings), the cycle a simulation hunts
on — the ramp's lowest persisting one — is converged by Newton at its speed with the
full-period map (it need not be R-symmetric) and followed towards lower speeds to its fold.

Folds (saddle-node of cycles) are where the speed component of τ changes sign between two
points; the fold speed is the extremum of the cubic Hermite interpolant of V(s) through
them. A change in the number of flange impacts per period along the branch (a grazing
contact) is a non-smooth point: the replayed differences of the old contact pattern do not
describe the new one, so the chord corrector fails or the tangent turns, the step is halved
until it steps over the grazing point with a fresh Jacobian; each point records its flange
onsets per period and ``grazing`` lists the speeds where the count changes.
"""

from __future__ import annotations

import contextlib
import math
from dataclasses import dataclass
from typing import Any, Literal, cast

import numpy as np
from pydantic import BaseModel, Field
from scipy.linalg import expm
from scipy.optimize import brentq

from solver.families import require_backend
from solver.nonlinear import integrator, model, shooting
from solver.nonlinear import parameters as P
from solver.nonlinear import states as S
from solver.nonlinear.linear_model import linear_critical_speed
from solver.nonlinear.linearization import least_damped_mode, linearize
from solver.nonlinear.orbit_family import OrbitFamily, OrbitRun, section_crossing
from solver.nonlinear.simulation import centred_state
from solver.spec.freight import FreightWagonSpec

HOPF_BRACKET = 0.5
"""m/s: half-width of the bracket in which the linear critical speed is refined."""
LINEAR_SPEED_STEP = 1e-3
"""m/s: central-difference step in speed of the linearised half-period map."""
SPEED_SCALE = 1.0
"""m/s: unit of the speed in the arclength."""
MAX_ITERATIONS = 10
"""Corrector iterations before a step is halved."""
JUMP_LIMIT = 2.0
"""A corrected orbit farther than this many steps from its prediction is rejected."""
NEWTON_TOLERANCE = 0.01
"""Corrector iterations on a fixed step grid stop at this fraction of the orbit tolerance."""
ADAPTIVE_MEMORY = 4
"""Adaptive runs ``_Continuation`` keeps for reuse: a step integrates the same start again
(the first prediction from the Hopf point, then the corrector's first iterate; across a
grazing the prediction for its flange onsets, then for its contact pattern's Jacobian, then
as the corrector's first iterate). Each holds its step log (≈3 MB)."""
MAX_TURN = math.radians(30.0)
"""Largest angle between successive tangents before a step is halved."""
AMPLITUDE_UNKNOWN = int(np.flatnonzero(shooting.FREE == S.VELOCITY + shooting.SECTION)[0])
"""Index in u of ẏ_W1(0), the orbit's amplitude measure on the section."""
CRITICAL_SPEED_FOUND = "critical speed found"
"""Start of ``BifurcationDiagram.stopped`` when ``stop_at_critical_speed`` ended the run."""
STABILITY_RESOLUTION = 0.02
"""m/s: the step into the first unstable orbit of an attractor's branch is halved until the
stable and the unstable orbit are this close in speed."""
SUPERCRITICAL_MARGIN = 1.0
"""m/s: a stable branch from the Hopf point followed this far up gives critical = V_H."""
BODIES = {
    "wheelset1": S.WHEELSET_LATERAL, "wheelset2": S.WHEELSET_LATERAL + 1,
    "wheelset3": S.WHEELSET_LATERAL + 2, "wheelset4": S.WHEELSET_LATERAL + 3,
    "truck1": S.TRUCK_LATERAL, "truck2": S.TRUCK_LATERAL + 1, "carbody": S.CARBODY_LATERAL,
}
"""Bodies whose lateral amplitude (max |y| over the orbit) each point records."""


class OrbitPoint(BaseModel):
    """One periodic orbit of the branch."""

    speed: float = Field(description="Forward speed, m/s")
    period: float = Field(description="Period of the orbit, s")
    amplitude: float = Field(description="max |y| of wheelset 1 over the orbit, m")
    amplitudes: dict[str, float] = Field(
        description="max |y| of each body (wheelset1-4, truck1-2, carbody) over the orbit, m")
    stable: bool | None = Field(
        description="Every non-trivial Floquet multiplier inside the unit circle (null: not "
                    "computed at this point)")
    largest_multiplier: float | None = Field(
        description="Largest modulus of a non-trivial Floquet multiplier, -")
    multipliers: list[tuple[float, float]] | None = Field(
        description="The four largest non-trivial Floquet multipliers (real, imaginary), -")
    trivial_multiplier_error: float | None = Field(
        description="|μ_trivial − 1|, μ_trivial the Rayleigh quotient of the monodromy along "
                    "the flow (1 on an exact orbit), -")
    residual: float = Field(description="Shooting residual max |R x(T/2) − x(0)| / y_FC, -")
    flange_onsets: int = Field(description="Flange onsets per period (all wheels)")
    arclength: float = Field(description="Arclength from the Hopf point (scaled units), -")


class Fold(BaseModel):
    """A saddle-node of cycles: the branch turns back in speed."""

    speed: float = Field(description="Fold speed (cubic Hermite interpolation), m/s")
    amplitude: float = Field(description="Wheelset-1 amplitude there, m")
    stable_side: bool = Field(
        description="True if the branch is stable on one side of the fold (a stability "
                    "boundary of the stable branch)")


class Branch(BaseModel):
    """A run of consecutive orbits of equal stability."""

    stable: bool | None = Field(
        description="True/False where the Floquet multipliers were computed, null where not")
    points: list[OrbitPoint] = Field(description="The orbits of the run, in arclength order")


class BifurcationDiagram(BaseModel):
    """Hunting cycles of the wagon vs speed from the Hopf point (SI)."""

    hopf_speed: float = Field(description="Hopf point of the linearisation, m/s")
    hopf_frequency: float = Field(description="Hunting frequency at the Hopf point, Hz")
    points: list[OrbitPoint] = Field(description="Orbits along the branch, in arclength order")
    folds: list[Fold] = Field(description="Folds of the branch, in arclength order")
    grazing: list[float] = Field(
        description="Speeds between which the number of flange onsets per period changes, "
                    "m/s (midpoints of the bracketing points)")
    critical_speed: float = Field(
        description="Lowest speed with a stable orbit on the branch, or the Hopf point if "
                    "that is lower, m/s")
    fold_speed: float | None = Field(
        description="Lowest fold at which the branch turns up in speed and becomes stable (the "
                    "saddle-node of the stable hunting cycle), m/s; null if none was passed")
    stopped: str = Field(description="Why the continuation ended")
    origin: Literal["hopf", "attractor"] = Field(
        default="hopf", description="hopf: the branch followed from the Hopf point; "
        "attractor: from a simulated hunting cycle (the ramp's), towards lower speeds")
    full_jacobians: int = Field(description="Full shooting Jacobians computed (cost measure)")

    def branches(self) -> list[Branch]:
        """The points split into runs of equal stability (stable solid, unstable dashed)."""
        runs: list[Branch] = []
        for point in self.points:
            if not runs or runs[-1].stable != point.stable:
                runs.append(Branch(stable=point.stable, points=[]))
            runs[-1].points.append(point)
        return runs


@dataclass
class _State:
    """A converged point: unknowns, tangent, its half-period run and contact modes."""

    u: np.ndarray
    tangent: np.ndarray
    jacobian: np.ndarray
    run: OrbitRun | None
    arclength: float
    states: np.ndarray | None = None
    """Scaled ∂H/∂x₀ that came with a full finite-difference ``jacobian`` (None: the
    ``jacobian`` is Broyden-updated)"""

    @property
    def fresh(self) -> bool:
        """``jacobian`` is a full finite-difference one (else Broyden-updated)."""
        return self.states is not None


_Outcome = tuple[np.ndarray, OrbitRun, int, np.ndarray]
"""A corrector result: (u, adaptive run, iterations, Broyden-updated dr/du)."""
_Mark = tuple[int, int, int, int]
"""Lengths of a tracer's points, folds, lower folds and grazing lists (``_Tracer.mark``)."""


class _Continuation:
    """The orbit family of one spec: scaling, evaluation of r(u) and its derivatives (the
    wagon's ``OrbitFamily[shooting.HalfPeriod]``)."""

    bodies = BODIES
    amplitude_unknown = AMPLITUDE_UNKNOWN
    speed_scale = SPEED_SCALE

    def __init__(self, spec: FreightWagonSpec, rtol: float, tolerance: float):
        linear = linear_critical_speed(spec)
        if linear.critical_speed is None:
            raise ValueError("no Hopf point below 100 m/s: no hunting branch to follow")
        self.spec = spec
        self.hopf_speed = _refined_hopf(spec, linear.critical_speed)
        self.p = P.pack(spec, self.hopf_speed)
        value, vector = least_damped_mode(linearize(spec, self.hopf_speed)[0])
        self.omega = value.imag
        self.hopf_period = 2.0 * np.pi / self.omega
        self.scale = shooting.state_scale(self.p, self.omega)
        self.rtol, self.tolerance = rtol, tolerance
        self.symmetric = True
        """Orbits by the half-period map (R-symmetric), else by the full-period one"""
        self.recent: dict[tuple[bytes, bytes, bytes, float, bool], shooting.HalfPeriod] = {}
        """The last adaptive runs, oldest first (``_adaptive``)"""
        self.atol = 1e-3 * rtol * self.p[P.FLANGE_CLEARANCE]
        shape = (vector / vector[shooting.SECTION] * -1j).real
        centre = centred_state(self.p)
        self.u_hopf = self.unknowns(centre, self.hopf_period, self.hopf_speed)
        tangent = np.zeros(self.u_hopf.size)
        tangent[:shooting.FREE.size] = shape[shooting.FREE] / self.scale[shooting.FREE]
        self.tangent_hopf = tangent / np.linalg.norm(tangent)

    @staticmethod
    def start_mode() -> np.ndarray:
        """Tread contact on every wheel."""
        return np.zeros(S.N_RAILS, dtype=np.int64)

    def on_section(self, attractor: Attractor) -> tuple[np.ndarray, float, np.ndarray]:
        """``_on_section`` of this family."""
        return _on_section(self, attractor)

    def flow(self, run: shooting.HalfPeriod, p: np.ndarray) -> np.ndarray:
        """ẋ at the run's start in its contact modes."""
        result: np.ndarray = model.derivatives(run.start, p, run.mode)
        return result

    def unknowns(self, x0: np.ndarray, period: float, speed: float) -> np.ndarray:
        return np.concatenate([x0[shooting.FREE] / self.scale[shooting.FREE],
                               [period / self.hopf_period, speed / SPEED_SCALE]])

    def split(self, u: np.ndarray) -> tuple[np.ndarray, float, float, np.ndarray]:
        """(x₀, T, V, parameter vector) of the scaled unknowns."""
        x0 = np.zeros(S.N_STATES)
        x0[shooting.FREE] = u[:shooting.FREE.size] * self.scale[shooting.FREE]
        speed = u[-1] * SPEED_SCALE
        p = self.p.copy()
        p[P.SPEED] = speed
        return x0, u[-2] * self.hopf_period, speed, p

    def evaluate(self, u: np.ndarray, mode: np.ndarray,
                 grid: shooting.HalfPeriod | None = None
                 ) -> tuple[shooting.HalfPeriod, np.ndarray]:
        """The half-period run from u in (consistent) modes and the scaled residual: on the
        step grid of ``grid`` if given and its contacts still apply, else adaptive."""
        x0, period, speed, p = self.split(u)
        if period <= 0.0 or speed <= 0.0:
            raise shooting.ShootingError("non-positive period or speed")
        start_mode = shooting.consistent_mode(x0, p, mode)
        run = None
        if grid is not None and np.array_equal(start_mode, grid.mode):
            run = shooting.replayed(grid, x0, p, period)
        if run is None:
            run = self._adaptive(x0, start_mode, p, period)
        return run, run.residual_state / self.scale

    def _adaptive(self, x0: np.ndarray, mode: np.ndarray, p: np.ndarray, period: float
                  ) -> shooting.HalfPeriod:
        """``shooting.half_period`` from (x₀, modes) at p, or the same run if it is one of
        the last ``ADAPTIVE_MEMORY`` (a deterministic function of its arguments, never
        mutated: the result is the one a new run gives, bit for bit)."""
        key = (x0.tobytes(), mode.tobytes(), p.tobytes(), period, self.symmetric)
        run = self.recent.pop(key, None)
        if run is None:
            run = shooting.half_period(x0, mode, p, period, self.rtol, self.atol,
                                       self.max_step(period), self.symmetric)
        self.recent[key] = run
        if len(self.recent) > ADAPTIVE_MEMORY:
            del self.recent[next(iter(self.recent))]
        return run

    @staticmethod
    def max_step(period: float) -> float:
        """Step cap: 5 ms like ``simulate`` (a flange contact lasts ≈10 ms), ≤ T/40."""
        return min(5e-3, period / 40.0)

    def jacobian(self, u: np.ndarray, run: shooting.HalfPeriod
                 ) -> tuple[np.ndarray, np.ndarray]:
        """(∂r/∂u 42 × 43, scaled ∂H/∂x₀ 42 × 42)."""
        _, period, _, p = self.split(u)
        states, rate, speed = shooting.map_jacobian(run, p, period, self.scale, SPEED_SCALE)
        return self._residual_jacobian(u, states, rate, speed), states

    def linear_jacobian(self, u: np.ndarray, run: shooting.HalfPeriod) -> np.ndarray:
        """∂r/∂u (42 × 43) of the small orbits next to the Hopf point from the linearisation
        ẋ = A(V)(x − x_c) instead of 44 replayed runs (the first step's corrector):
        ∂H/∂x₀ = R e^(A T/2), ∂H/∂V = R ∂e^(A(V) T/2)/∂V (x₀ − x_c) by a central difference
        of ±``LINEAR_SPEED_STEP``, ∂H/∂T from ``shooting.period_rate``. Its
        error is of the order of the orbit's amplitude; the corrector's Broyden updates and
        the full Jacobian at the first orbit take over from it."""
        x0, period, speed, p = self.split(u)
        reflection = np.array([shooting.reflect(column) for column in np.eye(S.N_STATES)]).T
        centre = centred_state(p)

        def half_map(v: float) -> np.ndarray:
            matrix: np.ndarray = reflection @ expm(linearize(self.spec, v)[0] * 0.5 * period)
            return matrix

        delta = LINEAR_SPEED_STEP
        by_speed = (half_map(speed + delta) - half_map(speed - delta)) @ (x0 - centre) / (2 * delta)
        scale = self.scale
        states = half_map(speed) * scale[None, :] / scale[:, None]
        rate = shooting.period_rate(run, p) / scale
        return self._residual_jacobian(u, states, rate, by_speed * SPEED_SCALE / scale)

    def _residual_jacobian(self, u: np.ndarray, states: np.ndarray, rate: np.ndarray,
                           speed: np.ndarray) -> np.ndarray:
        """∂r/∂u from the scaled ∂H/∂x₀, ∂H/∂T per unit of T and ∂H/∂V."""
        jac = np.empty((S.N_STATES, u.size))
        jac[:, :shooting.FREE.size] = (states - np.eye(S.N_STATES))[:, shooting.FREE]
        jac[:, -2] = rate * self.hopf_period
        jac[:, -1] = speed
        return jac


def _growth_rate(spec: FreightWagonSpec, speed: float) -> float:
    return least_damped_mode(linearize(spec, speed)[0])[0].real


def _refined_hopf(spec: FreightWagonSpec, speed: float) -> float:
    """The Hopf point near ``speed`` (the linear critical speed) to 1e-6 m/s: Brent's method
    on Re λ of the least-damped mode in a bracket of ±``HOPF_BRACKET``; ``speed`` itself if
    Re λ does not change sign there."""
    low, high = max(speed - HOPF_BRACKET, 0.1), speed + HOPF_BRACKET
    if _growth_rate(spec, low) * _growth_rate(spec, high) > 0.0:
        return speed
    return float(brentq(lambda v: _growth_rate(spec, v), low, high, xtol=1e-6))


def _tangent(jac: np.ndarray, previous: np.ndarray) -> np.ndarray:
    """Unit null vector of ``jac`` oriented along ``previous``: [J; τ_prevᵀ] τ = e_last."""
    system = np.vstack([jac, previous])
    rhs = np.zeros(previous.size)
    rhs[-1] = 1.0
    tangent: np.ndarray = np.linalg.solve(system, rhs)
    unit: np.ndarray = tangent / np.linalg.norm(tangent)
    return unit


def _correct(family: OrbitFamily[Any], prediction: np.ndarray, mode: np.ndarray,
             jac: np.ndarray, anchor: np.ndarray, tangent: np.ndarray, step: float,
             grid: OrbitRun | None = None) -> _Outcome | None:
    """Chord Newton with Broyden updates on [r(u); τ·(u − anchor) − Δs] from ``prediction``
    (at least one update, so that the Broyden Jacobian learns along the branch).

    The iterations run on the step grid of ``grid`` (the last orbit's run) while its flange
    contacts apply, else on that of the prediction's adaptive run (a smooth map), to
    ``NEWTON_TOLERANCE`` × tolerance; the orbit is accepted when an adaptive run from it has a
    residual within ``family.tolerance`` (otherwise Newton goes on, on that run's grid).
    Returns (u, adaptive run, iterations, Broyden-updated ∂r/∂u) or None."""
    system = np.vstack([jac, tangent])
    u = prediction.copy()
    previous = None
    for iteration in range(1, MAX_ITERATIONS + 1):
        run, residual = family.evaluate(u, mode, grid)
        grid = run
        mode = run.start_mode_next
        consistent = np.array_equal(mode, run.mode)
        if (consistent and iteration > 1
                and np.max(np.abs(residual)) <= NEWTON_TOLERANCE * family.tolerance):
            check, check_residual = family.evaluate(u, mode)
            if (np.array_equal(check.start_mode_next, check.mode)
                    and np.max(np.abs(check_residual)) <= family.tolerance):
                return u, check, iteration, system[:-1]
            grid, residual = check, check_residual
        g = np.append(residual, tangent @ (u - anchor) - step)
        if previous is not None:
            du, g_old = previous
            system += np.outer(g - g_old - system @ du, du) / (du @ du)
        du = np.linalg.solve(system, -g)
        if not np.all(np.isfinite(du)):
            return None
        previous = (du, g)
        u = u + du
    return None


def _near(outcome: _Outcome | None, prediction: np.ndarray, step: float, onsets: set[int],
          true_tangent: bool = True) -> _Outcome | None:
    """``outcome`` of ``_correct`` unless — when the prediction followed a true tangent —
    it has a number of flange onsets outside ``onsets`` (those of the current orbit and of
    the prediction) or lies farther than ``JUMP_LIMIT`` steps from the prediction: the
    corrector jumped to a neighbouring branch, e.g. from the flange cycles back to the
    tread-contact ones, 0.4 mm apart near the fold. With secant predictions (folds mode)
    neither test applies: a secant can miss by more than two steps near a sharp turn, and a
    corrector that crosses a grazing contact from a prediction that does not is legitimate
    there (both tests made the fold search fail on the preset)."""
    if outcome is None or not true_tangent:
        return outcome
    if np.linalg.norm(outcome[0] - prediction) > JUMP_LIMIT * step:
        return None
    if outcome[1].onsets not in onsets:
        return None
    return outcome


def _amplitude_reversed(du: np.ndarray, tangent: np.ndarray, amplitude: int) -> bool:
    """A secant step that lowers the orbit's amplitude (the section rate ẏ_W1(0)) where the
    last secant raised it, or the reverse: the corrector crossed a sharp fold and came back
    along the other side (K_PY 3.6e6 N/m, C_PX 30 kN·s/m: across the flange fold at 38.83
    m/s onto the stable orbits, then back down the unstable ones to the Hopf point, which
    was then taken for the critical speed). The amplitude grows along the hunting branch
    through its folds, so a reversal is a failed step (halved, with a true tangent, itself
    oriented so that the amplitude keeps growing: at that corner the secant from the far
    side makes more than 90° with the forward tangent). ``amplitude``: the index of that
    rate in u (``OrbitFamily.amplitude_unknown``)."""
    return bool(du[amplitude] * tangent[amplitude] < 0.0)


def _hermite_extremum(v0: float, d0: float, v1: float, d1: float, h: float) -> float | None:
    """θ ∈ (0, 1) where the cubic Hermite interpolant of (v0, v0') → (v1, v1') over length h
    has zero slope, or None."""
    # V'(θ)·h = a θ² + b θ + c from the derivatives of the Hermite basis.
    a = 6.0 * v0 + 3.0 * h * d0 - 6.0 * v1 + 3.0 * h * d1
    b = -6.0 * v0 - 4.0 * h * d0 + 6.0 * v1 - 2.0 * h * d1
    c = h * d0
    roots = np.roots([a, b, c]) if abs(a) > 1e-300 else np.array([-c / b])
    inside = [r.real for r in roots if abs(r.imag) < 1e-12 and 0.0 < r.real < 1.0]
    return min(inside) if inside else None


def _hermite_value(v0: float, d0: float, v1: float, d1: float, h: float,
                  theta: float) -> float:
    t2, t3 = theta ** 2, theta ** 3
    return ((2 * t3 - 3 * t2 + 1) * v0 + (t3 - 2 * t2 + theta) * h * d0
            + (-2 * t3 + 3 * t2) * v1 + (t3 - t2) * h * d1)


class _Tracer:
    """Builds the diagram point by point (measures, folds, grazing, stop rule)."""

    def __init__(self, family: OrbitFamily[Any], secant: bool):
        self.family = family
        self.secant = secant
        """Tangents are secants of the last two points (a fold is then estimated from the
        parabola V(s) through the last three points, else by Hermite interpolation)"""
        self.points: list[OrbitPoint] = []
        self.folds: list[Fold] = []
        self.lower_folds: list[tuple[float, int]] = []
        """(speed, index of the point after) of folds where the branch turns up in speed
        with stable orbits on one side (into them from the Hopf point; out of them when
        followed down from an attractor)"""
        self.grazing: list[float] = []
        self.from_attractor = False
        """The branch starts from an attractor's orbit (and is followed to lower speeds)"""

    def measure(self, state: _State, states_jacobian: np.ndarray | None) -> OrbitPoint:
        """The orbit's amplitudes (a sampled map interval), residual, flange onsets and, given
        ∂H/∂x₀, its Floquet multipliers."""
        family = self.family
        _, period, speed, _ = family.split(state.u)
        run = cast(OrbitRun, state.run)  # only the Hopf start has no run
        peaks = cast(np.ndarray, run.peaks)  # accepted runs are adaptive (``_correct``)
        amplitudes = {name: float(peaks[k]) for name, k in family.bodies.items()}
        residual = float(np.max(np.abs(run.residual_state / family.scale)))
        point = OrbitPoint(
            speed=speed, period=period, amplitude=amplitudes["wheelset1"], amplitudes=amplitudes,
            stable=None, largest_multiplier=None, multipliers=None,
            trivial_multiplier_error=None, residual=residual, flange_onsets=run.onsets_per_period,
            arclength=state.arclength)
        if states_jacobian is not None:
            self.restate(states_jacobian, state, point)
        return point

    def restate(self, states_jacobian: np.ndarray, state: _State,
                point: OrbitPoint | None = None) -> None:
        """Floquet multipliers of ``state`` into ``point`` (default: the last point)."""
        point = point or self.points[-1]
        _, _, _, p = self.family.split(state.u)
        run = cast(OrbitRun, state.run)  # only the Hopf start has no run
        flow = self.family.flow(run, p) / self.family.scale
        multipliers, trivial = shooting.floquet_multipliers(states_jacobian, flow,
                                                            run.symmetric)
        point.largest_multiplier = float(np.abs(multipliers[0]))
        point.stable = point.largest_multiplier < 1.0
        point.multipliers = [(float(m.real), float(m.imag)) for m in multipliers[:4]]
        point.trivial_multiplier_error = abs(trivial - 1.0)

    def add(self, previous: _State, state: _State, point: OrbitPoint) -> None:
        """Append ``point``; record a change of flange onsets and a fold before it."""
        if self.points:
            last = self.points[-1]
            if point.flange_onsets != last.flange_onsets:
                self.grazing.append(0.5 * (last.speed + point.speed))
            d0, d1 = self.speed_slopes(previous, state, point.speed)
            if d0 * d1 < 0.0:
                fold = (self._parabola([*self.points[-2:], point]) if self.secant
                        and len(self.points) > 1 else
                        self._fold(last, point, d0, d1, state.arclength - previous.arclength))
                self.folds.append(fold)
                if d1 > 0.0 and (point.stable or last.stable):
                    fold.stable_side = True
                    self.lower_folds.append((fold.speed, len(self.points)))
        self.points.append(point)

    @staticmethod
    def _fold(a: OrbitPoint, b: OrbitPoint, d0: float, d1: float, h: float) -> Fold:
        theta = _hermite_extremum(a.speed, d0, b.speed, d1, h)
        if theta is None:
            theta = 0.5
        speed = _hermite_value(a.speed, d0, b.speed, d1, h, theta)
        amplitude = a.amplitude + theta * (b.amplitude - a.amplitude)
        return Fold(speed=float(speed), amplitude=float(amplitude),
                    stable_side=bool(a.stable or b.stable))

    def speed_slopes(self, previous: _State, state: _State, speed: float
                     ) -> tuple[float, float]:
        """dV/ds before and at the new point: the tangents' speed components, or with secant
        tangents the differences of the points' speeds (a tangent refreshed after a failed
        step may already point past a fold, so only the points themselves are reliable)."""
        if not self.secant:
            unit = self.family.speed_scale
            return previous.tangent[-1] * unit, state.tangent[-1] * unit
        if len(self.points) < 2:
            return 0.0, 0.0
        return (self.points[-1].speed - self.points[-2].speed, speed - self.points[-1].speed)

    @staticmethod
    def _parabola(points: list[OrbitPoint]) -> Fold:
        """Fold at the vertex of the parabola V(s) through three points around the turn."""
        s = np.array([p.arclength for p in points])
        v = np.array([p.speed for p in points])
        a, b, c = np.polyfit(s - s[1], v, 2)
        vertex = -b / (2.0 * a) if a != 0.0 else 0.0
        vertex = float(np.clip(vertex, s[0] - s[1], s[2] - s[1]))
        amplitude = float(np.interp(vertex + s[1], s, [p.amplitude for p in points]))
        return Fold(speed=float(np.polyval([a, b, c], vertex)), amplitude=amplitude,
                    stable_side=bool(any(p.stable for p in points[1:])))

    def critical_speed(self) -> float:
        """min(V_H, lowest speed of a stable point or of a fold bounding a stable stretch)."""
        speeds = [self.family.hopf_speed]
        speeds += [point.speed for point in self.points if point.stable]
        speeds += [fold.speed for fold in self.folds if fold.stable_side]
        return float(min(speeds))

    def fold_speed(self) -> float | None:
        """The lowest of the folds where the branch turns up into stable orbits."""
        return min((speed for speed, _ in self.lower_folds), default=None)

    def critical_speed_known(self) -> bool:
        """True once the branch has turned up at a fold into stable flange-contact orbits, or
        (no fold yet) risen stable ``SUPERCRITICAL_MARGIN`` above a supercritical Hopf
        point; from an attractor, once an orbit is unstable after stable ones (at a fold, or
        where a flange grazing or another bifurcation ends the stable stretch without one).
        A fold into stable tread-contact orbits does not end the search: at C_PX 60-100
        kN·s/m, K_PX 1e7 N/m the branch turns up into stable small cycles 0.04 m/s below the
        Hopf point (67.6 m/s) while the wagon hunts on flange cycles down to ≈47 m/s."""
        if self.from_attractor:
            return bool(self.lower_folds) or (self.points[-1].stable is False
                                               and self.stable_seen())
        if any(self.points[index].flange_onsets > 0 for _, index in self.lower_folds):
            return True
        return (not self.folds and bool(self.points[0].stable)
                and self.points[-1].speed >= self.family.hopf_speed + SUPERCRITICAL_MARGIN)

    def stable_seen(self) -> bool:
        """Some orbit of the branch so far is stable."""
        return any(point.stable for point in self.points)

    def mark(self) -> _Mark:
        """The state of the diagram, to go back to (``rollback``)."""
        return len(self.points), len(self.folds), len(self.lower_folds), len(self.grazing)

    def rollback(self, mark: _Mark) -> None:
        """Drop the points, folds and grazings recorded since ``mark``."""
        points, folds, lower_folds, grazing = mark
        del self.points[points:], self.folds[folds:], self.lower_folds[lower_folds:]
        del self.grazing[grazing:]


class _Follower:
    """The continuation loop: predictor, corrector, step control, Jacobians where needed."""

    def __init__(self, family: OrbitFamily[Any], tracer: _Tracer, every_point: bool,
                 min_step: float, interval: int = 1):
        self.family, self.tracer = family, tracer
        self.every_point, self.min_step = every_point, min_step
        self.interval = interval
        """With true tangents (``every_point``): the full Jacobian at every ``interval``-th
        orbit, at grazings and folds, and while the end of a stable stretch is bisected"""
        self.bisecting = False
        """The end of the stable stretch is being bisected (every orbit gets its Jacobian)"""
        self.measured: _State | None = None
        """The last accepted orbit with Floquet multipliers"""
        self.unmeasured: list[tuple[_State, _Mark]] = []
        """The accepted orbits since then, each with the tracer's mark before it was added"""
        self.pattern: tuple[tuple[float, int], np.ndarray] | None = None
        """((arclength of the current orbit, flange onsets), ∂r/∂u) of the last
        ``_pattern_jacobian``"""
        self.current = _State(family.u_hopf, family.tangent_hopf, np.empty(0), None, 0.0)
        self.mode = family.start_mode()
        self.full_jacobians = 0

    def full_jacobian(self, u: np.ndarray, run: OrbitRun
                      ) -> tuple[np.ndarray, np.ndarray]:
        self.full_jacobians += 1
        return self.family.jacobian(u, run)

    def advance(self, step: float) -> tuple[_State, np.ndarray | None, int] | None:
        """One continuation step of length ``step``: (new state, ∂H/∂x₀ or None, corrector
        iterations), or None when it fails (the caller halves the step)."""
        current = self.current
        prediction = current.u + step * current.tangent
        jac = current.jacobian
        if jac.size == 0:
            run, _ = self.family.evaluate(prediction, self.mode)
            jac = self.family.linear_jacobian(prediction, run)
        outcome = _correct(self.family, prediction, self.mode, jac, current.u,
                           current.tangent, step, current.run)
        if current.run is not None and self.every_point:
            outcome = _near(outcome, prediction, step, self._allowed_onsets(outcome, prediction))
        if outcome is None and current.run is not None:
            outcome = self._across_grazing(prediction, step)
        if outcome is None:
            return None
        u, run, iterations, jac_new = outcome
        states = None
        if self.every_point:
            if self._due(run):
                jac_new, states = self.full_jacobian(u, run)
            tangent = _tangent(jac_new, current.tangent)
        else:
            tangent = (u - current.u) / np.linalg.norm(u - current.u)
        turned = tangent @ current.tangent < math.cos(MAX_TURN) if self.every_point else (
            _amplitude_reversed(u - current.u, current.tangent,
                                self.family.amplitude_unknown))
        if turned and step > self.min_step:
            return None
        arclength = current.arclength + float(np.linalg.norm(u - current.u))
        return (_State(u, tangent, jac_new, run, arclength, states), states,
                iterations)

    def _due(self, run: OrbitRun) -> bool:
        """The new orbit (``run``) gets a full Jacobian: every ``interval``-th orbit, past a
        grazing (its flange onsets differ from the current orbit's), while bisecting the
        end of a stable stretch, and at the Hopf start's first orbit."""
        current_run = self.current.run
        return (self.interval == 1 or self.bisecting or current_run is None
                or run.onsets_per_period != current_run.onsets_per_period
                or len(self.unmeasured) + 1 >= self.interval)

    def _allowed_onsets(self, outcome: _Outcome | None, prediction: np.ndarray) -> set[int]:
        """The flange onsets ``_near`` accepts for ``outcome``: the current orbit's, and the
        prediction's (an adaptive run, made only when ``outcome`` has other onsets)."""
        allowed = {cast(OrbitRun, self.current.run).onsets}
        if outcome is None or outcome[1].onsets in allowed:
            return allowed
        return self._onsets(prediction)

    def _onsets(self, prediction: np.ndarray) -> set[int]:
        """Flange onsets of the current orbit and of the predicted one (if it integrates)."""
        # called only once the branch has left the Hopf start (current.run is set)
        allowed = {cast(OrbitRun, self.current.run).onsets}
        with contextlib.suppress(shooting.ShootingError):
            allowed.add(self.family.evaluate(prediction, self.mode)[0].onsets)
        return allowed

    def _across_grazing(self, prediction: np.ndarray, step: float) -> _Outcome | None:
        """Where the prediction has another number of flange onsets than the current orbit
        (a grazing contact between them, where the map is not differentiable and the branch
        may turn sharply), the corrector is retried with the Jacobian of the prediction's
        contact pattern, first along the tangent, then with the section rate ẏ_W1(0) (the
        amplitude) as the step's parameter instead of the arclength, so that a corner of the
        branch at the grazing point is followed whichever way the speed turns."""
        try:
            run, _ = self.family.evaluate(prediction, self.mode)
        except shooting.ShootingError:
            run = None
        current = self.current
        current_run = cast(OrbitRun, current.run)  # set: see advance()
        if run is not None and run.onsets != current_run.onsets:
            jac = self._pattern_jacobian(prediction, run)
            outcome = _near(_correct(self.family, prediction, self.mode, jac, current.u,
                                     current.tangent, step), prediction, step,
                            {current_run.onsets, run.onsets}, self.every_point)
            if outcome is not None:
                return outcome
        direction = np.zeros(current.u.size)
        amplitude = self.family.amplitude_unknown
        direction[amplitude] = np.sign(current.tangent[amplitude]) or 1.0
        prediction = current.u + step * direction
        run, _ = self.family.evaluate(prediction, self.mode)
        if run.onsets == current_run.onsets:
            return None
        jac = self._pattern_jacobian(prediction, run)
        outcome = _correct(self.family, prediction, self.mode, jac, current.u, direction, step)
        if outcome is None or (self.every_point and outcome[1].onsets != run.onsets):
            return None
        return outcome

    def _pattern_jacobian(self, prediction: np.ndarray, run: shooting.HalfPeriod
                          ) -> np.ndarray:
        """∂r/∂u at ``prediction`` (its adaptive ``run``) for the corrector across a grazing:
        the full Jacobian of the first prediction from the current orbit with that number
        of flange onsets, reused for the next ones from it (the halved steps and the
        amplitude-parameter retry of ``_across_grazing``: the same contact pattern, a chord
        matrix that the corrector's Broyden updates refine)."""
        key = (self.current.arclength, run.onsets)
        if self.pattern is None or self.pattern[0] != key:
            self.pattern = key, self.full_jacobian(prediction, run)[0]
        return self.pattern[1]

    def stability_at(self, state: _State) -> np.ndarray:
        """∂H/∂x₀ at ``state``; the fresh Jacobian replaces its Broyden one. Computed
        once per state: an orbit refreshed after a failed step keeps it for its Floquet
        multipliers (the bisection of a stable stretch's end, a fold)."""
        if state.states is None:
            state.jacobian, state.states = self.full_jacobian(
                state.u, cast(OrbitRun, state.run))  # not the Hopf start
        return state.states

    def at_fold(self, state: _State) -> np.ndarray:
        """∂H/∂x₀ of the new orbit ``state`` where the tangents' speed components change
        sign after an orbit without multipliers (a fold), and its tangent from that fresh
        Jacobian (the fold's interpolation and its stable side need them)."""
        states = self.stability_at(state)
        state.tangent = _tangent(state.jacobian, self.current.tangent)
        return states

    def measure_current(self) -> None:
        """Floquet multipliers of the current orbit (the tracer's last point), which has
        none: the other side of a fold."""
        self.measure_unmeasured(self.current, len(self.tracer.points) - 1)
        self.measured, self.unmeasured = self.current, []

    def measure_unmeasured(self, state: _State, index: int) -> bool:
        """Floquet multipliers of ``state``, the tracer's point ``index``, into that point;
        its tangent from the fresh Jacobian. Returns whether it is stable."""
        states = self.stability_at(state)
        state.tangent = _tangent(state.jacobian, state.tangent)
        point = self.tracer.points[index]
        self.tracer.restate(states, state, point)
        return bool(point.stable)

    def back_to_stable(self) -> float | None:
        """A new orbit is unstable while the last orbits (``unmeasured``) have no
        multipliers and the one before them (``measured``) is stable: the last stable and
        the first unstable orbit among them by bisection (their multipliers computed). If
        one of them is unstable, the diagram is rolled back to the stable orbit before it,
        which becomes the current one, and the arclength between the two is returned; else
        None (the new orbit is the first unstable one)."""
        candidates = self.unmeasured
        first = len(self.tracer.points) - len(candidates)
        low, high = -1, len(candidates)  # a stable and an unstable orbit (-1: ``measured``)
        while high - low > 1:
            middle = (low + high) // 2
            if self.measure_unmeasured(candidates[middle][0], first + middle):
                low = middle
            else:
                high = middle
        self.unmeasured = []
        if high == len(candidates):
            self.measured = self.current  # measured stable; ``unstable`` is the first
            return None
        self.tracer.rollback(candidates[high][1])
        self.current = self.measured = (candidates[low][0] if low >= 0
                                        else cast(_State, self.measured))
        self.mode = cast(shooting.HalfPeriod, self.current.run).mode
        return candidates[high][0].arclength - self.current.arclength

    def accepted(self, state: _State, measured: bool, mark: _Mark) -> None:
        """``state`` (added to the tracer after ``mark``, with multipliers if ``measured``)
        becomes the current orbit."""
        if measured:
            self.measured, self.unmeasured = state, []
        elif self.interval > 1:
            self.unmeasured.append((state, mark))
        self.current, self.mode = state, cast(OrbitRun, state.run).mode

    def refresh(self) -> None:
        """After a failed step: a fresh Jacobian at the current point unless it has one
        (across a grazing contact the Broyden one describes the old contact pattern)."""
        if not self.current.fresh and self.current.run is not None:
            self.stability_at(self.current)
            tangent = _tangent(self.current.jacobian, self.current.tangent)
            if not self.every_point and _amplitude_reversed(
                    tangent, self.current.tangent, self.family.amplitude_unknown):
                tangent = -tangent  # past a sharp corner the secant misorients it
            self.current.tangent = tangent


@dataclass(frozen=True)
class Attractor:
    """A state on (or close to) a stable hunting cycle, e.g. the end of a ramp run at
    ``speed`` (m/s) in contact modes ``mode``: a start for a branch that the Hopf point's
    does not reach (at K_PX ≥ 1e7 N/m the ramp hunts on orbits with all eight wheels
    flanging, docs/validation.md)."""

    state: np.ndarray
    mode: np.ndarray
    speed: float


SECTION_RUN = 2.5
"""s integrated from an attractor to find two section crossings (hunting at 1-5 Hz; the
ramp's cycle can be of another mode than the Hopf point's: 2.1 Hz against 4.5 Hz at
K_PX 3e7 N/m)."""
SECTION_SAMPLES = 5001
"""Samples of that run (0.5 ms apart)."""


def _on_section(family: _Continuation, attractor: Attractor
                ) -> tuple[np.ndarray, float, np.ndarray]:
    """(state on the section y_W1 = 0 with ẏ_W1 > 0, period, modes) of the cycle through
    ``attractor``: linear interpolation between samples at the first upward crossing of a
    run of ``SECTION_RUN`` s; the period is the time between two such crossings."""
    p = family.p.copy()
    p[P.SPEED] = attractor.speed
    times = np.linspace(0.0, SECTION_RUN, SECTION_SAMPLES)
    out = integrator.integrate(attractor.state, attractor.mode, p, SECTION_RUN, times,
                               family.rtol, family.atol, family.max_step(family.hopf_period),
                               shooting.MAX_EVENTS)
    if out[8] != integrator.FINISHED:
        raise shooting.ShootingError("the attractor's run failed (a flange climb?)")
    try:
        x0, period, crossed = section_crossing(times, out[0][:out[1]], shooting.SECTION)
    except ValueError:
        raise shooting.ShootingError("the attractor does not cross the centreline twice"
                                     ) from None
    mode = attractor.mode.copy()
    for time, wheel, kind in zip(out[2][:out[5]], out[3][:out[5]], out[4][:out[5]],
                                 strict=True):
        if time <= crossed:
            mode[wheel] = kind == model.ONSET
    return x0, period, shooting.consistent_mode(x0, p, mode)


def _attractor_state(follower: _Follower, attractor: Attractor
                     ) -> tuple[_State, np.ndarray]:
    """The periodic orbit next to ``attractor`` by Newton at its speed (the corrector with
    the speed as the step's parameter, a full Jacobian), with its tangent oriented towards
    lower speeds and a fresh Jacobian; and its ∂H/∂x₀ (for the Floquet multipliers)."""
    family = follower.family
    x0, period, mode = family.on_section(attractor)
    u = family.unknowns(x0, period, attractor.speed)
    run: OrbitRun = family.evaluate(u, mode)[0]
    jac = follower.full_jacobian(u, run)[0]
    speed_axis = np.zeros(u.size)
    speed_axis[-1] = 1.0
    outcome = _correct(family, u, mode, jac, u, speed_axis, 0.0)
    if outcome is None:
        raise shooting.ShootingError("no periodic orbit converges from the attractor")
    u, run = outcome[0], outcome[1]
    jac, states = follower.full_jacobian(u, run)
    return _State(u, _tangent(jac, -speed_axis), jac, run, 0.0, states), states


def bifurcation_diagram(
    spec: FreightWagonSpec,
    speed_range: tuple[float, float] | None = None,
    rtol: float = 1e-6,
    tolerance: float = 1e-4,
    **options: Any,
) -> BifurcationDiagram:
    """The wagon's hunting orbits from the Hopf point: :func:`follow_branch` with
    ``options`` on the wagon's orbit family (``_Continuation``; half-period symmetric map,
    or the full-period one from an attractor ``start``). A spec of a family without
    nonlinear hunting is ``solver.families.UnsupportedAnalysis``, one of another backend a
    ``SpecError`` naming ``solver.nonlinear``'s dispatching entry points."""
    require_backend(spec, "wagon")
    return follow_branch(_Continuation(spec, rtol, tolerance), speed_range, **options)


def follow_branch(
    family: OrbitFamily[Any],
    speed_range: tuple[float, float] | None = None,
    first_step: float = 0.02,
    max_step: float = 2.0,
    min_step: float = 1e-3,
    max_points: int = 80,
    stop_at_critical_speed: bool = False,
    stability: str = "every point",
    start: Attractor | None = None,
    stability_interval: int = 1,
) -> BifurcationDiagram:
    """Follow the hunting orbits of ``family`` from the Hopf point until the speed leaves
    ``speed_range`` (m/s; default 0.5 V_H … 1.25 V_H, the lower end halved from the start
    speed if it is below V_H), ``max_points`` orbits, a step below
    ``min_step``, or — with ``stop_at_critical_speed`` — as soon as the branch turns up at a
    fold into stable orbits (or, from a supercritical Hopf point, has risen stable by
    ``SUPERCRITICAL_MARGIN``).

    Steps are in scaled arclength (``family.scale``: y_FC, Hopf period, 1 m/s); orbits are
    converged to the family's residual ``tolerance`` (relative to y_FC).
    ``stability="every point"`` computes the full Jacobian, tangent and Floquet multipliers
    at every orbit; ``"folds"`` only at the first orbit, just after each fold where the
    branch turns up in speed, and after a failed step (elsewhere the corrector's Broyden
    Jacobian, secant tangents, and ``stable`` is None): what the critical speed needs.
    With ``"every point"`` and ``stability_interval`` k > 1 the full Jacobian (tangent and
    multipliers) is computed at every k-th orbit only, and at the orbits past a grazing
    (other flange onsets than the orbit before), on both sides of a fold and at every orbit
    of the bisection of a stable stretch's end; the orbits between have the corrector's
    Broyden Jacobian and its tangent, and ``stable`` None. Where a computed orbit is
    unstable after a stable one, the orbits between are bisected for the first unstable
    one, the diagram is cut back to the stable orbit before it and the step into it halved
    as with k = 1 (an attractor's stretch, ``start``): what the end of the stable stretch
    needs.

    With ``start`` the branch is followed from the periodic orbit next to that attractor
    (with its Floquet multipliers) towards lower speeds instead of from the Hopf point; its
    fold is where the stable cycle ceases to exist.
    """
    if stability not in ("every point", "folds"):
        raise ValueError("stability must be 'every point' or 'folds'")
    if stability_interval < 1:
        raise ValueError("stability_interval must be at least 1")
    family.symmetric = start is None
    lowest = family.hopf_speed if start is None else min(family.hopf_speed, start.speed)
    low, high = speed_range or (0.5 * lowest, 1.25 * family.hopf_speed)
    tracer = _Tracer(family, secant=stability == "folds")
    follower = _Follower(family, tracer, stability == "every point", min_step,
                         stability_interval)
    if start is not None:
        seed, seed_states = _attractor_state(follower, start)
        tracer.add(seed, seed, tracer.measure(seed, seed_states))
        tracer.from_attractor = True
        follower.accepted(seed, True, tracer.mark())
    step, stopped = first_step, "max_points"
    while len(tracer.points) < max_points:
        try:
            outcome = follower.advance(step)
        except shooting.ShootingError:
            outcome = None
        if outcome is None:
            step *= 0.5
            follower.refresh()
            if step < min_step:
                stopped = ("step below min_step (no convergence; e.g. a flange climb or a "
                           "grazing contact)")
                break
            continue
        state, states, iterations = outcome
        previous = follower.current
        _, _, speed, _ = family.split(state.u)
        d0, d1 = tracer.speed_slopes(previous, state, speed)
        turned_up = d0 < 0.0 < d1
        if states is None and not follower.every_point and (not tracer.points or turned_up):
            states = follower.stability_at(state)
        # a fold after an orbit without multipliers
        fold = states is None and follower.every_point and d0 * d1 < 0.0
        try:
            if fold:
                states = follower.at_fold(state)
            point = tracer.measure(state, states)
            cut = (tracer.from_attractor and point.stable is False
                   and bool(follower.unmeasured) and tracer.stable_seen())
            back = follower.back_to_stable() if cut else None
            if fold and not cut and follower.unmeasured:
                follower.measure_current()
        except shooting.ShootingError:  # a Jacobian's replays graze: as a failed step
            step *= 0.5
            if step < min_step:
                stopped = ("step below min_step (a Jacobian's flange contacts change within "
                           "a difference step both ways)")
                break
            continue
        if cut:
            follower.bisecting = True
            if back is not None:  # an orbit before this one is already unstable
                step = 0.5 * back
                continue
        if (tracer.from_attractor and point.stable is False and tracer.stable_seen()
                and step > 2.0 * min_step
                and abs(point.speed - tracer.points[-1].speed) > STABILITY_RESOLUTION):
            step *= 0.5  # bisect the end of the attractor's stable stretch
            follower.bisecting = True
            continue
        mark = tracer.mark()
        tracer.add(previous, state, point)
        # a state from advance() carries its run
        follower.accepted(state, states is not None, mark)
        step = min(max_step, step * 1.5) if iterations <= 5 else (
            step * 0.7 if iterations >= 9 else step)
        if not low <= point.speed <= high:
            stopped = "speed left speed_range"
            break
        if stop_at_critical_speed and tracer.critical_speed_known():
            stopped = CRITICAL_SPEED_FOUND + (
                " (the attractor's branch lost stability)" if start is not None else
                " (a fold into stable orbits, or a stable supercritical branch)")
            break
    return BifurcationDiagram(
        hopf_speed=family.hopf_speed, hopf_frequency=family.omega / (2.0 * np.pi),
        points=tracer.points, folds=tracer.folds, grazing=tracer.grazing,
        critical_speed=tracer.critical_speed(), fold_speed=tracer.fold_speed(),
        stopped=stopped, origin="hopf" if start is None else "attractor",
        full_jacobians=follower.full_jacobians)
