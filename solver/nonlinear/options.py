"""Options of the freight wagon's nonlinear critical speed (:func:`solver.nonlinear.
critical_speed`: continuation of the hunting orbits, or the speed ramp-down along the limit
cycle; Kanoje et al. Section 6)."""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from solver.units import MetersPerSecond, Seconds

RAMP_FIELDS = frozenset({"speed_start", "speed_step", "tolerance", "duration", "settle",
                         "speed_min"})
"""The options the ramp-down takes (``NonlinearOptions.ramp_arguments``)."""


class NonlinearOptions(BaseModel):
    """The ramp-down's start, step, tolerance and run lengths; the continuation's
    stability cadence and its search below the stable orbits (seeds, releases, tracking):
    every tuning constant of the nonlinear critical speed, so that a stored options object
    says what ran."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    kind: Literal["stability.nonlinear"] = Field(
        default="stability.nonlinear",
        description="Tag of the options type (always sent back)")
    method: Literal["nonlinear"] = Field(
        description="nonlinear: the nonlinear critical speed by time simulation (every "
                    "family: the freight wagon's own model, the others' assembled model; "
                    "see nonlinear_method)")
    nonlinear_method: Literal["continuation", "ramp"] = Field(
        default="continuation", description=(
            "continuation (every family): "
            "the fold of the hunting-orbit branch followed from the Hopf point "
            "(deterministic), else the stable orbits followed from the ramp's cycles; "
            "for the freight wagon, where the ramp's hunting persists below that fold or "
            "those orbits, it is tracked down by long runs to where it stops (result method "
            "'tracking'); where no stretch of stable orbits is found the ramp answers and "
            "the result's declined says why; ≈20 s to minutes. ramp: speed ramp-down "
            "simulations with the options below"))
    speed_start: MetersPerSecond | None = Field(
        default=None, gt=0, le=200,
        description="Speed the ramp-down starts from, m/s; null: 1.15 × the linear critical "
                    "speed (the Hopf point)")
    speed_step: MetersPerSecond = Field(
        default=2.5, gt=0, le=50, description="Ramp-down step, m/s")
    tolerance: MetersPerSecond = Field(
        default=0.25, gt=0, le=10, description="Bisection tolerance on the critical speed, m/s")
    duration: Seconds = Field(
        default=8.0, gt=0, le=120, description="Simulated time per speed, s")
    settle: Seconds = Field(
        default=16.0, gt=0, le=240, description="Longest run at the start speed to reach the "
                                                "limit cycle, s")
    speed_min: MetersPerSecond = Field(
        default=5.0, gt=0, le=200, description="Lowest speed the ramp-down visits, m/s")
    stability_interval: int = Field(
        default=4, ge=1, le=50, description=(
            "continuation from the ramp's cycles (where the branch from the Hopf point does "
            "not restabilise): the Floquet multipliers (a full-period Jacobian, the cost of "
            "≈42 periods of integration) at every k-th orbit of an attractor's branch, and "
            "at grazings, folds and by bisection where the stable stretch ends; 1: at "
            "every orbit"))

    seed_tries: int = Field(
        default=3, ge=1, le=20, description=(
            "continuation from the ramp's cycles: how many of its lowest persisting cycles "
            "are tried, lowest first, as starts of a stretch of stable orbits"))
    seed_settle: Seconds = Field(
        default=32.0, gt=0, le=240, description=(
            "continuation from the ramp's cycles (the freight wagon): run at a cycle's speed "
            "before its orbit is converged by Newton, s (the ramp's runs end ≈0.3 % of the "
            "flange clearance off the cycle; Newton needs it closer)"))
    release_offset: MetersPerSecond = Field(
        default=0.1, gt=0, le=5, description=(
            "the freight wagon: speed below the end of a stable stretch, or of a tracked "
            "hunting, where a release from the least-damped mode looks for the next "
            "attractor (and for coexisting hunting of the other kind), m/s"))
    max_releases: int = Field(
        default=5, ge=0, le=20, description=(
            "the freight wagon: stretches of stable orbits, or tracked huntings, followed "
            "one below the other through those releases"))
    tracking_step: MetersPerSecond = Field(
        default=0.5, gt=0, le=10, description=(
            "the freight wagon's tracking of hunting below the stable periodic orbits "
            "(result method 'tracking'): speed step between its long runs, m/s"))
    tracking_duration: Seconds = Field(
        default=32.0, gt=0, le=240, description=(
            "simulated time per run of that tracking, s (next to where the hunting stops "
            "its transients last tens of seconds: at K_PX 1e7 N/m the end moves from 49.43 "
            "to 49.50 m/s with 64-s runs)"))
    tracking_tolerance: MetersPerSecond = Field(
        default=0.05, gt=0, le=5, description=(
            "bisection tolerance of the speed where the tracked hunting stops, m/s; a "
            "tracking that ends less than this below a fold leaves the fold as the answer"))
    friction_velocity: MetersPerSecond | None = Field(
        default=None, gt=0, le=1, description=(
            "the assembled families: slip velocity v_ε over which their friction surfaces "
            "(a three-piece truck's wedges and centre plates) run as Coulomb friction "
            "F·tanh(ṡ/v_ε) instead of their equivalent viscous dampers, m/s (rad/s for a "
            "centre plate), and their limited springs (a secondary yaw breakaway torque, a "
            "warp breakaway moment) slip past their limit; the linearisation then has the "
            "surfaces and springs stuck. null: the dampers and plain springs, as the linear "
            "models (solver.assembly.nonlinear_kernel). The Kanoje wagon's model has its own "
            "wedges and refuses it"))

    def ramp_arguments(self) -> dict[str, Any]:
        """Keyword arguments of the ramp-down (``critical_speed.ramp_critical_speed``)."""
        return self.model_dump(include=set(RAMP_FIELDS))


DEFAULT_OPTIONS = NonlinearOptions(method="nonlinear")
"""The nonlinear critical speed's defaults: the only place they are written."""


Options = NonlinearOptions
"""``solver.nonlinear.Options`` (named NonlinearOptions in the OpenAPI document)."""
