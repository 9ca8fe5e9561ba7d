"""Options of a linear stability analysis (MIT report Section 2.3.1, App. C-E): the model,
the truck, and the speed grid the least-damped mode is scanned on. Every default is a value,
so a stored options object says exactly what ran."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from solver.stability.critical_speed import BATCH_GRID, SpeedGrid
from solver.stability.result import ModelName
from solver.units import MetersPerSecond

DEFAULT_GRID = SpeedGrid()
MAX_SPEED = 300.0
"""Highest speed accepted, m/s (1080 km/h; the wheel-on-rail record is 160 m/s)."""


class LinearOptions(BaseModel):
    """Linear stability: eigenvalues vs speed, every zero-damping crossing."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    kind: Literal["stability.linear"] = Field(
        default="stability.linear", description="Tag of the options type (always sent back)")
    method: Literal["linear"] = Field(
        default="linear", description="linear: eigenvalues vs speed (App. C-E)")
    model: ModelName | None = Field(
        default=None, description="Linear model of the spec's family: truck6 (6-DOF single "
                                  "truck, App. C) or vehicle15 (15-DOF vehicle, App. E) of a "
                                  "generic-truck vehicle, wagon42, freight25, loco17/loco21; "
                                  "null = the family's default, resolved at submission")
    truck: Literal["front", "rear"] = Field(
        default="front", description="Which truck the 6-DOF model represents")
    speed_min: MetersPerSecond = Field(
        default=DEFAULT_GRID.minimum, gt=0, lt=MAX_SPEED, description="Lowest speed scanned, m/s")
    speed_max: MetersPerSecond = Field(
        default=DEFAULT_GRID.maximum, gt=0.5, le=MAX_SPEED,
        description="Highest speed scanned, m/s (default 134.112 = 300 mph; at most 300)")
    n_speeds: int = Field(
        default=DEFAULT_GRID.count, ge=2, le=2000,
        description="Speeds scanned from speed_min to speed_max (count). Studies bracket the "
                    f"first crossing on at most {BATCH_GRID.count} of them and refine it")

    @model_validator(mode="after")
    def _increasing(self) -> LinearOptions:
        if self.speed_min >= self.speed_max:
            raise ValueError("speed_min must be below speed_max")
        return self

    def grid(self) -> SpeedGrid:
        """The scan grid of a single analysis."""
        return SpeedGrid(minimum=self.speed_min, maximum=self.speed_max, count=self.n_speeds)

    def batch_grid(self) -> SpeedGrid:
        """The bracketing grid of the batched study path (refinement sets the accuracy)."""
        return SpeedGrid(minimum=self.speed_min, maximum=self.speed_max,
                         count=min(self.n_speeds, BATCH_GRID.count))


Options = LinearOptions
"""``solver.stability.Options`` (named LinearOptions in the OpenAPI document)."""
