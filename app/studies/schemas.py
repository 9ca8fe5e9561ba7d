"""Request and response bodies of /studies."""

from __future__ import annotations

from datetime import datetime
from typing import Any, Literal

from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    SerializerFunctionWrapHandler,
    model_serializer,
    model_validator,
)

from app.analyses.schemas import Status
from app.deprecation import FlatFormRequest
from app.plots.schemas import PlotLink
from app.vehicles import Override, VehicleInput
from solver.studies import StudyOptions, check

StudyKind = Literal["stability", "curving", "tradeoff", "target"]
Combine = Literal["grid", "zip"]
"""grid: every combination of the axes' values; zip: the i-th values together."""


class Axis(BaseModel):
    """One varied field: explicit ``values``, or ``start``/``stop``/``num`` (+ spacing)."""

    model_config = ConfigDict(extra="forbid")

    field: str = Field(description=(
        "Dotted numeric spec field (e.g. primary.longitudinal_stiffness), a curve condition "
        "(curve.degree_of_curve, curve.radius, curve.superelevation, curve.speed, "
        "curve.cant_deficiency), or critical_speed, the target of a target study"))
    values: list[Override] | None = Field(
        default=None, min_length=1,
        description="Values in the field's SI unit, or strings with units (\"1.0e5 lbf/ft\")",
    )
    start: Override | None = Field(default=None, description="First value of a range (units ok)")
    stop: Override | None = Field(default=None, description="Last value of a range (units ok)")
    num: int | None = Field(default=None, ge=1, description="Number of range values (count)")
    spacing: Literal["linear", "log"] = Field(
        default="linear", description="Range spacing: linear, or log (geometric)"
    )

    @model_validator(mode="after")
    def _values_or_range(self) -> Axis:
        ranged = (self.start, self.stop, self.num)
        if self.values is not None and any(v is not None for v in ranged):
            raise ValueError("give either values or start/stop/num, not both")
        if self.values is None and any(v is None for v in ranged):
            raise ValueError("give values, or all of start, stop and num")
        return self


class StudyRequest(FlatFormRequest):
    """POST /studies: a base vehicle, the axes, and how they combine."""

    model_config = ConfigDict(extra="forbid")

    kind: StudyKind = Field(description=(
        "stability: critical speed per point; curving: work per point; tradeoff: both; "
        "target: solve one field for the target critical_speed of each point"))
    base: VehicleInput = Field(description="Base vehicle: a preset (+ overrides) or a spec")
    axes: list[Axis] = Field(min_length=1, max_length=8, description="Varied fields (1 to 8)")
    combine: Combine = Field(
        default="grid", description="grid: every combination; zip: i-th values together"
    )
    options: StudyOptions = Field(default_factory=StudyOptions,
                                  description="Options applied at every point")

    @classmethod
    def nested(cls, body: Any) -> Any:
        return nest_flat_study_options(body)

    @property
    def former_kind(self) -> bool:
        """Whether the base vehicle's spec named a former kind."""
        return self.base.former_kind

    @model_validator(mode="after")
    def _kind_has_its_inputs(self) -> StudyRequest:
        check(self.kind, self.options)
        if self.kind == "target" and not any(a.field == "critical_speed" for a in self.axes):
            raise ValueError("a target study needs a critical_speed axis (the targets)")
        return self


def nest_flat_study_options(body: Any) -> Any:
    """The deprecated form (``solve_for`` beside the options, ``options.model`` and
    ``options.method`` beside the curve, ``curve_radius``) as the nested one; kept for one
    release (docs/api.md)."""
    if not isinstance(body, dict) or not isinstance(body.get("options", {}), dict):
        return body  # not a study body: validation names what is wrong
    body = dict(body)
    options = dict(body.get("options") or {})
    if "solve_for" in body:
        options.setdefault("solve_for", body.pop("solve_for"))
    stability = {k: options.pop(k) for k in ("model", "method") if k in options}
    if stability and "stability" not in options:
        options["stability"] = stability
    curve = options.get("curving")
    if isinstance(curve, dict) and "curve_radius" in curve:
        options["curving"] = {**{k: v for k, v in curve.items() if k != "curve_radius"},
                              "radius": curve["curve_radius"]}
    if options or "options" in body:
        body["options"] = options
    return body


class Progress(BaseModel):
    """Points finished so far."""

    done: int = Field(description="Points with a result (count)")
    failed: int = Field(description="Points that failed (count)")
    total: int = Field(description="Points in the study (count)")
    seconds_left: float | None = Field(
        default=None, description="Estimated time to finish at the rate so far, s; null "
                                  "before the first chunk finishes or once the study ended")


class ResolvedAxis(BaseModel):
    """An axis as stored: the field and its values in SI."""

    field: str = Field(description="Dotted spec field")
    unit: str = Field(description="SI unit of the values")
    values: list[float] = Field(description="Values in the SI unit")


def _only_row_keys_required(schema: dict[str, Any]) -> None:
    """A row carries :data:`ROW_KEYS` and only its study kind's outputs
    (``_only_given_outputs``), so its schema, as a response too, requires only those."""
    schema["required"] = sorted(ROW_KEYS)


class ResultRow(BaseModel):
    """One study point and its headline outputs (those of its study's kind)."""

    model_config = ConfigDict(json_schema_extra=_only_row_keys_required)

    index: int = Field(description="Point number (row-major over the axes for a grid)")
    point: dict[str, float] = Field(description="Field -> value at this point (SI)")
    critical_speed: float | None = Field(
        default=None, description="Stability: critical (hunting) speed, m/s; null when stable "
                                  "up to the highest speed searched, or not a stability study"
    )
    flanging_wheel_work: float | None = Field(
        default=None, description="Curving: work at the front truck's flanging wheel, N (= J/m)"
    )
    total_work: float | None = Field(
        default=None, description="Curving: work of the front truck's four wheels, N (= J/m)"
    )
    linear_critical_speed: float | None = Field(
        default=None, description="Nonlinear stability: Hopf point of the linearisation, m/s")
    truck_hunting_speed: float | None = Field(
        default=None, description="Nonlinear stability: lowest speed of the truck hunting "
                                  "found (the critical speed if truck hunting is what the "
                                  "wagon has above the Hopf point, else the coexisting "
                                  "hunting's), m/s; null if none was met")
    body_hunting_speed: float | None = Field(
        default=None, description="Nonlinear stability: the same for body hunting (the "
                                  "carbody holds most of the cycle's kinetic energy), m/s")
    frequency_at_critical: float | None = Field(
        default=None, description="Stability: frequency of the critical mode, Hz")
    lead_angle_of_attack: float | None = Field(
        default=None, description="Curving: front truck lead wheelset angle of attack, rad")
    flanging_wheel_l_over_v: float | None = Field(
        default=None, description="Curving: L/V of the front truck's flanging wheel, -")
    power: float | None = Field(
        default=None, description="Curving: front truck work × speed, W")
    rear_flanging_wheel_work: float | None = Field(
        default=None, description="Curving: work at the rear truck's flanging wheel, N")
    rear_total_work: float | None = Field(
        default=None, description="Curving: work of the rear truck's four wheels, N")
    rear_power: float | None = Field(default=None, description="Curving: rear truck power, W")
    solved_value: float | None = Field(
        default=None, description="Target: solved field value (SI unit of the field); null "
                                  "when the target is not reachable in the bracket")
    error: str | None = Field(description="Why this point failed, if it did")

    # Left without a return annotation (hence the ignore): pydantic keeps the model's schema.
    @model_serializer(mode="wrap")
    def _only_given_outputs(self, handler: SerializerFunctionWrapHandler):  # type: ignore[no-untyped-def]  # unannotated so pydantic keeps the row's schema
        """Only the outputs the row was given (its study kind's, app.studies.service), not
        null fields of the other kinds."""
        data = handler(self)
        return {k: v for k, v in data.items() if k in ROW_KEYS or k in self.model_fields_set}


ROW_KEYS = {"index", "point", "error"}
"""The fields every result row carries, whatever its study's kind."""


class StudyOut(BaseModel):
    """A study: status, progress and the results table of finished points."""

    id: str = Field(description="Study id")
    kind: StudyKind = Field(description="Analysis run at each point")
    status: Status = Field(description="queued, running, succeeded (all points), failed (some "
                                       "chunk failed) or cancelled")
    created_at: datetime = Field(description="Submission time, UTC")
    combine: Combine = Field(description="How the axes combine")
    axes: list[ResolvedAxis] = Field(description="Axes in SI")
    options: StudyOptions = Field(description="Options applied at every point, defaults "
                                              "filled in, solve_for's bracket in SI")
    progress: Progress = Field(description="Points done, failed and total")
    results: list[ResultRow] = Field(description="Finished points, by index (one page)")
    results_offset: int = Field(default=0, description="Index of the page's first row (count)")
    results_total: int = Field(default=0, description="Rows available in all pages (count)")


class StudySummary(BaseModel):
    """A study in a list: what it varies and how far it has got, without its results."""

    id: str = Field(description="Study id")
    kind: StudyKind = Field(description="Analysis run at each point")
    status: Status = Field(description="queued, running, succeeded, failed or cancelled")
    created_at: datetime = Field(description="Submission time, UTC")
    combine: Combine = Field(description="How the axes combine")
    fields: list[str] = Field(description="Varied fields, one per axis")
    progress: Progress = Field(description="Points done, failed and total")


class StudyPage(BaseModel):
    """A page of studies, newest first."""

    items: list[StudySummary] = Field(description="Studies on this page")
    next_cursor: str | None = Field(description="Pass as ?cursor= for the next page; null at end")


class StudyPlotList(BaseModel):
    """The plots a study has (they depend on its kind and axes; each draws the points finished
    so far)."""

    kind: str = Field(description="Kind of the study")
    plots: list[PlotLink] = Field(description="Plots of that kind over these axes")
