"""Serialisable results of the linear stability analyses (SI units throughout)."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, Field

ModelName = Literal["truck6", "vehicle15", "wagon42", "freight25", "loco17", "loco21"]
"""Every linear model ``stability.analyze`` can run: those of ``solver.families`` (spelled out
for the schema; tests/spec/test_families.py checks that they match)."""


class CrossingResult(BaseModel):
    """A zero-damping crossing of the least-damped mode."""

    speed: float = Field(description="Forward speed of the crossing, m/s")
    frequency: float = Field(description="Frequency of the least-damped mode there, Hz")
    direction: Literal["destabilizing", "restabilizing"] = Field(
        description="destabilizing: stable below, unstable above; restabilizing: the reverse"
    )


class ModeComponent(BaseModel):
    """One degree of freedom of a normalised mode shape."""

    dof: str = Field(description="Degree of freedom, e.g. 'wheelset1.yaw'")
    amplitude: float = Field(description="Amplitude relative to the largest component, -")
    phase: float = Field(description="Phase relative to the largest component, rad")


class Mode(BaseModel):
    """An oscillatory mode at one speed."""

    eigenvalue_real: float = Field(description="Re(s), 1/s (positive = growing)")
    eigenvalue_imag: float = Field(description="Im(s), rad/s")
    damping_ratio: float = Field(description="ζ = -Re(s)/|s|, -")
    frequency: float = Field(description="Damped frequency |Im(s)|/2π, Hz")
    dominant_dof: str = Field(description="Degree of freedom with the largest amplitude")
    shape: list[ModeComponent] = Field(description="Normalised shape (lateral m, angles rad)")


class TrackedMode(BaseModel):
    """One eigenvalue branch followed across the speed scan (solver.stability.tracking)."""

    name: str = Field(description="Mode name from its dominant coordinates, e.g. 'hunting "
                                  "(kinematic)', 'lower sway', 'carbody yaw', 'rear truck yaw'")
    dominant_dof: str = Field(description="Coordinate with the largest kinetic-energy share")
    damping_ratio: list[float] = Field(description="ζ at each scan speed, -")
    frequency: list[float] = Field(description="Damped frequency at each scan speed, Hz")
    eigenvalue_real: list[float] = Field(description="Re(s) at each scan speed, 1/s")
    eigenvalue_imag: list[float] = Field(description="Im(s) ≥ 0 at each scan speed, rad/s")
    critical_speed: float | None = Field(
        description="Lowest speed at which this branch has zero damping, m/s; null if it "
                    "stays damped over the scan")


class StabilityResult(BaseModel):
    """Linear hunting stability of one spec over a speed range."""

    type: Literal["stability.linear"] = Field(
        default="stability.linear", description="Result type (discriminator)")

    model: ModelName = Field(
        description="Linear model: 6-DOF truck, 15-DOF vehicle, the 42-state freight wagon "
                    "linearised about its centred state, the 25-DOF three-piece-truck freight "
                    "car, or the 17/21-DOF locomotive")
    truck: Literal["front", "rear", "both"] = Field(description="Truck analysed (6-DOF)")
    critical_speed: float | None = Field(
        description="Lowest speed with a zero-damping mode, m/s; null if stable up to speed_max"
    )
    frequency_at_critical: float | None = Field(
        description="Frequency of the critical mode, Hz; null if stable up to speed_max"
    )
    stable_up_to: float = Field(
        description="Highest speed up to which every mode is damped, m/s (= speed_max if stable)"
    )
    speed_min: float = Field(description="Lowest speed scanned, m/s")
    speed_max: float = Field(description="Highest speed scanned, m/s")
    kinematic_instability: bool = Field(
        description="Unstable already at speed_min (e.g. forced steering at very low conicity)"
    )
    crossings: list[CrossingResult] = Field(description="Every zero-damping crossing, by speed")
    speeds: list[float] = Field(description="Scan speeds, m/s")
    least_damped_damping_ratio: list[float] = Field(description="ζ_min at each scan speed, -")
    least_damped_frequency: list[float] = Field(description="Frequency of ζ_min mode, Hz")
    eigenvalues_real: list[list[float]] = Field(description="Re of all eigenvalues per speed, 1/s")
    eigenvalues_imag: list[list[float]] = Field(
        description="Im of all eigenvalues per speed, rad/s")
    mode_speed: float = Field(description="Speed at which `modes` are given, m/s")
    modes: list[Mode] = Field(description="Oscillatory modes at mode_speed, least damped first")
    dofs: list[str] = Field(description="Degrees of freedom of the model")
    tracked_modes: list[TrackedMode] = Field(
        default_factory=list,
        description="Every oscillatory eigenvalue branch over the scan, named; the one whose "
                    "critical_speed equals the result's is the mode that goes unstable first")


class InverseDesignResult(BaseModel):
    """Value of one spec field that gives a target critical speed."""

    field: str = Field(description="Dotted path of the solved field")
    target_critical_speed: float = Field(description="Target critical speed, m/s")
    value: float | None = Field(description="Solved value (SI), null if not reachable")
    critical_speed: float | None = Field(description="Critical speed at the solved value, m/s")
    converged: bool = Field(description="True if the target was met within tolerance")
    message: str = Field(description="How it was found, or why the target is unreachable")
