"""Serialisable result of the freight wagon's nonlinear critical speed (SI units)."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, Field

from solver.nonlinear.continuation import BifurcationDiagram


class BranchPoint(BaseModel):
    """One speed of the bifurcation diagram (leading wheelset)."""

    speed: float = Field(description="Forward speed of the run, m/s")
    amplitude: float = Field(
        description="Limit-cycle amplitude of wheelset1.lateral at the end of the run, m")
    frequency: float | None = Field(description="Frequency of the cycle, Hz; null if none")
    persistent: bool = Field(
        description="True where the motion persists (on a limit cycle, or above the linear "
                    "critical speed, where the centred state is unstable), False where it "
                    "decays")
    flange_contacts: int = Field(description="Flange onsets during the run (count)")


class NonlinearCriticalSpeed(BaseModel):
    """Nonlinear critical speed of the three-piece freight wagon (Kanoje et al. Section 6)
    and the stable branch of its bifurcation diagram."""

    type: Literal["stability.nonlinear"] = Field(
        default="stability.nonlinear", description="Result type (discriminator)")
    critical_speed: float | None = Field(
        description="Lowest speed with a persisting limit cycle, m/s; null if no cycle "
                    "persists at the start speed")
    linear_critical_speed: float | None = Field(
        description="Hopf point of the linearisation, m/s; null if linearly stable")
    branch: list[BranchPoint] = Field(
        default_factory=list,
        description="Ramp: visited speeds in decreasing order (continuation: the 8-s ramp "
                    "run beside it; tracking: the long runs that followed the hunting down)")
    method: Literal["continuation", "tracking", "ramp"] = Field(
        default="ramp", description=(
            "continuation: the fold of the hunting-orbit branch followed from the Hopf point, "
            "or the end of the stable orbits followed from the ramp's persisting cycles where "
            "that branch never restabilises (issue 16); tracking: below that fold or those "
            "orbits (bifurcation) the wagon still hunts — on the attractor the ramp brings "
            "from above, or on quasi-periodic or chaotic flange cycles — followed down by long "
            "runs in small speed steps (branch) to where it stops; ramp: speed ramp-down "
            "simulations from a flange-contact limit cycle, then bisection"))
    fold_speed: float | None = Field(
        default=None, description="Continuation: the fold bounding the stable orbits (where "
                                  "the branch turns up into them from the Hopf point, or "
                                  "out of them followed down from an attractor), m/s; "
                                  "null if none was passed")
    bifurcation: BifurcationDiagram | None = Field(
        default=None, description="Continuation: the followed branch (orbits, folds, grazing "
                                  "contacts); also attached when the ramp stood in for it")
