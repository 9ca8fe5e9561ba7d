"""Time-domain simulation of the wagon at constant speed with flange-contact events.

The 42-state model of ``solver.nonlinear.model`` is integrated by the compiled Rosenbrock-W
integrator of ``solver.nonlinear.integrator`` (stiff: the bolster-carbody yaw damper
C_Sψ = 5e7 N·m·s/rad on I_BZ = 548 kg·m² and the massless rails, K_R/C_R = 1e3 s⁻¹). The
contact mode of each wheel (tread, or tread + flange) switches at events: a wheel reaches the
flange clearance (onset), its flange load falls to zero (release), or its rail deflects by
more than y_FCTOL (flange climb, outside the paper's model: the run stops there).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np

from solver.families import require_backend
from solver.nonlinear import integrator, model
from solver.nonlinear import parameters as P
from solver.nonlinear import states as S
from solver.nonlinear.hunting_kind import HuntingKind, carbody_energy_share, hunting_kind
from solver.nonlinear.limit_cycle import Oscillation, measure_oscillation
from solver.spec.freight import FreightWagonSpec

EventKind = Literal["onset", "release", "climb"]
MAX_EVENTS = 100_000
"""Contact transitions one run can record (a flange cycle makes ≈60 per simulated second)."""


@dataclass(frozen=True)
class FlangeEvent:
    """A flange-contact transition of one wheel."""

    time: float
    """s"""
    wheelset: int
    """1-4 (1 leads the front bogie)"""
    side: Literal["left", "right"]
    kind: EventKind


@dataclass
class SimulationResult:
    """Time histories and hunting measures of one run (SI)."""

    speed: float
    """m/s"""
    t: np.ndarray
    """Sample times, s"""
    states: dict[str, np.ndarray]
    """History of each state by label (``solver.nonlinear.states.state_labels``)"""
    flange_events: list[FlangeEvent] = field(default_factory=list)
    limit_cycle: Oscillation | None = None
    """Oscillation of ``wheelset1.lateral`` over the final window"""
    carbody_cycle: Oscillation | None = None
    """Oscillation of ``carbody.lateral`` over the same window"""
    climbed: bool = False
    """True if a rail deflected beyond y_FCTOL or a tread unloaded (run stopped there)"""
    final_state: np.ndarray | None = None
    """The 42 states at the end of the run (to continue from)"""
    final_mode: np.ndarray | None = None
    """Contact mode of the 8 wheels at the end of the run (1 = tread + flange)"""
    carbody_energy_share: float | None = None
    """Carbody share of the kinetic energy over the final window (``hunting_kind``)"""

    @property
    def hunting_kind(self) -> HuntingKind | None:
        """'truck' or 'body' hunting if the run ends on a persisting cycle without a flange
        climb (``solver.nonlinear.hunting_kind``), else None."""
        if (self.climbed or self.limit_cycle is None or not self.limit_cycle.persistent
                or self.carbody_energy_share is None):
            return None
        return hunting_kind(self.carbody_energy_share)

    def summary(self) -> dict[str, Any]:
        """JSON-ready summary without the time histories."""
        return {
            "speed": self.speed,
            "duration": float(self.t[-1] - self.t[0]),
            "limit_cycle": self.limit_cycle.to_dict() if self.limit_cycle else None,
            "flange_contacts": sum(e.kind == "onset" for e in self.flange_events),
            "flange_events": [e.__dict__ for e in self.flange_events],
            "climbed": self.climbed,
            "carbody_energy_share": self.carbody_energy_share,
            "hunting_kind": self.hunting_kind,
        }


def centred_state(p: np.ndarray) -> np.ndarray:
    """Centred equilibrium: all bodies on the track centreline, rails at their static
    deflection y_R = F_R/K_R under the tread forces (fixed-point iteration, Section 3.3)."""
    x = np.zeros(S.N_STATES)
    mode = np.zeros(S.N_RAILS, dtype=np.int64)
    if p[P.RAIL_DAMPING] == 0.0:
        return x
    lag = p[P.RAIL_DAMPING] / p[P.RAIL_STIFFNESS]
    for _ in range(4):
        x[S.RAIL:] += lag * model.derivatives(x, p, mode)[S.RAIL:]
    return x


def laterally_shifted(x: np.ndarray, displacement: float) -> np.ndarray:
    """``x`` with the wheelsets, truck frames and carbody moved laterally by ``displacement``."""
    shifted = x.copy()
    for index in (*range(S.WHEELSET_LATERAL, S.WHEELSET_LATERAL + 4),
                  S.TRUCK_LATERAL, S.TRUCK_LATERAL + 1, S.CARBODY_LATERAL):
        shifted[index] += displacement
    return shifted


def simulate(
    spec: FreightWagonSpec,
    speed: float,
    duration: float,
    initial_lateral_displacement: float = 0.005,
    sample_rate: float = 200.0,
    rtol: float = 1e-4,
    atol: float = 1e-7,
    max_step: float = 5e-3,
    initial_state: np.ndarray | None = None,
    initial_mode: np.ndarray | None = None,
    window: float | None = None,
) -> SimulationResult:
    """Run the wagon at constant ``speed`` (m/s) for ``duration`` (s) on tangent track.

    Starts from the centred equilibrium with every wheelset, truck frame and the carbody shifted
    laterally by ``initial_lateral_displacement`` (m, below the flange clearance), or from
    ``initial_state`` (42 states) in the contact modes ``initial_mode`` (8 wheels, default
    tread; e.g. a previous run's ``final_state`` and ``final_mode``). Samples at
    ``sample_rate`` (Hz). The limit cycle is measured on ``wheelset1.lateral`` over the final
    ``window`` s (default: a quarter of the run) with an amplitude floor of 1 % of the flange
    clearance, and the carbody's share of the kinetic energy over the same window (truck or
    body hunting, ``solver.nonlinear.hunting_kind``). Steps are capped at
    ``max_step`` (s; a flange contact lasts ≈10 ms) so that no contact is stepped over.
    A spec of a family without nonlinear hunting is ``solver.families.UnsupportedAnalysis``.
    """
    require_backend(spec, "wagon")
    p = P.pack(spec, speed)
    clearance = p[P.FLANGE_CLEARANCE]
    if initial_state is None:
        if abs(initial_lateral_displacement) >= clearance:
            raise ValueError(
                "initial_lateral_displacement must be smaller than the flange clearance "
                f"({clearance} m)"
            )
        x = laterally_shifted(centred_state(p), initial_lateral_displacement)
    else:
        x = np.asarray(initial_state, dtype=float).copy()
    mode = np.zeros(S.N_RAILS, dtype=np.int64)
    if initial_mode is not None:
        mode[:] = initial_mode
    grid = np.arange(0.0, duration + 0.5 / sample_rate, 1.0 / sample_rate)
    grid = grid[grid <= duration]
    (samples, n_samples, event_times, event_wheels, event_kinds, n_events, x, mode, status,
     t_end, *_) = integrator.integrate(x, mode, p, float(duration), grid, rtol, atol, max_step,
                                       MAX_EVENTS)
    if status < 0:
        raise RuntimeError(f"integration failed at t = {t_end:.4f} s: "
                           f"{integrator.STATUS_MESSAGES[status]}")
    kinds: tuple[EventKind, ...] = ("onset", "release", "climb")
    events = [FlangeEvent(float(time), int(wheel) // 2 + 1, ("left", "right")[wheel % 2],
                          kinds[kind])
              for time, wheel, kind in zip(event_times[:n_events], event_wheels[:n_events],
                                           event_kinds[:n_events])]
    climbed = status == integrator.CLIMBED
    t_all, y_all = grid[:n_samples], samples[:n_samples].T
    if climbed and t_all[-1] < t_end:
        t_all, y_all = np.append(t_all, t_end), np.column_stack([y_all, x])
    states = dict(zip(S.state_labels(), y_all))
    if t_all[-1] <= 0:
        return SimulationResult(speed, t_all, states, events, climbed=climbed, final_state=x,
                                final_mode=mode)
    final = window if window else 0.25 * t_all[-1]
    floor = 0.01 * clearance
    oscillation, carbody = (measure_oscillation(t_all, states[name], final, floor)
                            for name in ("wheelset1.lateral", "carbody.lateral"))
    share = carbody_energy_share(spec, t_all, y_all[S.VELOCITY:S.RAIL], final)
    return SimulationResult(speed, t_all, states, events, oscillation, carbody, climbed, x,
                            mode, share)
