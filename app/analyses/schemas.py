"""Request and response bodies of /analyses (every field documented with its unit)."""

from __future__ import annotations

from datetime import datetime
from typing import Annotated, Any, Literal

from pydantic import BaseModel, Field

from app.api.problems import FieldProblem
from app.deprecation import FlatFormRequest
from app.plots.schemas import PlotLink
from app.vehicles import VehicleInput
from solver.curving.condition import CurveCondition
from solver.curving.result import CurvingResult
from solver.nonlinear.options import NonlinearOptions
from solver.nonlinear.result import NonlinearCriticalSpeed
from solver.options import StabilityOptions
from solver.stability.options import LinearOptions
from solver.stability.result import StabilityResult

Status = Literal["queued", "running", "succeeded", "failed", "cancelled"]
AnalysisKind = Literal["stability", "curving"]
ResultType = Literal["stability.linear", "stability.nonlinear", "curving"]
LinearPlotName = Literal["root-locus", "damping", "mode-shape"]
NonlinearPlotName = Literal["bifurcation"]
CurvingPlotName = Literal["positions", "work"]
AnalysisPlotName = Literal[LinearPlotName, NonlinearPlotName, CurvingPlotName]
"""The plot names of each result type (app.plots.analysis.PLOTS draws them)."""

AnalysisResult = Annotated[
    StabilityResult | NonlinearCriticalSpeed | CurvingResult, Field(discriminator="type")]
"""Every analysis result, told apart by its ``type``: stability.linear, stability.nonlinear,
curving."""
AnalysisOptions = Annotated[LinearOptions | NonlinearOptions | CurveCondition,
                            Field(discriminator="kind")]
"""The options an analysis ran with, every default filled in, told apart by their ``kind``:
stability.linear, stability.nonlinear, curving."""


def options_kind(kind: str, options: dict[str, Any]) -> str:
    """The ``kind`` tag of stored options (rows written before the tag existed lack it)."""
    if kind == "curving":
        return "curving"
    return "stability.nonlinear" if options.get("method") == "nonlinear" else "stability.linear"


FLAT_OPTIONS = {
    "stability": {"model", "truck", "speed_min", "speed_max", "n_speeds", "method"},
    "curving": set(CurveCondition.model_fields) - {"kind"} | {"curve_radius"},
}
"""Option fields that requests before issue 13 gave beside the vehicle (deprecated)."""


def nest_flat_options(kind: str, body: Any) -> Any:
    """The deprecated flat form (options beside the vehicle, ``curve_radius``) as the nested
    one; kept for one release (docs/api.md)."""
    if not isinstance(body, dict):
        return body
    flat = {k: body[k] for k in FLAT_OPTIONS[kind] if k in body}
    if not flat or "options" in body:
        return body
    options = {k: v for k, v in flat.items() if v is not None}
    if "curve_radius" in options:
        options["radius"] = options.pop("curve_radius")
    return {**{k: v for k, v in body.items() if k not in flat}, "options": options}


class StabilityRequest(VehicleInput, FlatFormRequest):
    """POST /analyses/stability: a vehicle and the stability options."""

    options: StabilityOptions = Field(
        default_factory=LinearOptions,
        description="Linear (method linear, the default: model, truck, speed grid) or "
                    "nonlinear (method nonlinear: the freight wagon's ramp-down) options")

    @classmethod
    def nested(cls, body: Any) -> Any:
        return nest_flat_options("stability", body)


class CurvingRequest(VehicleInput, FlatFormRequest):
    """POST /analyses/curving: a vehicle, the curve and the running condition."""

    options: CurveCondition = Field(description="The curve and running condition")

    @classmethod
    def nested(cls, body: Any) -> Any:
        return nest_flat_options("curving", body)


JobErrorType = Literal["invalid_spec", "invalid_options", "no_equilibrium", "solver_error",
                       "timeout", "worker_died", "internal", "unknown_kind", "missing"]
"""Every ``error.type`` a worker writes (app/analyses/tasks.py, app/studies/tasks.py,
app/queue/worker.py, app/queue/jobs.py; tests/service/test_job_errors.py keeps them equal)."""


class JobError(BaseModel):
    """Why an analysis failed."""

    type: JobErrorType = Field(description=(
        "invalid_spec: the spec breaks a rule only the model checks (errors[] names the "
        "fields); invalid_options: the options do not suit the spec; no_equilibrium: no "
        "curving equilibrium; solver_error: a deterministic failure of the solver (not "
        "retried); timeout: longer than RAILDYN_JOB_TIMEOUT; worker_died: the worker died "
        "RAILDYN_MAX_DEATHS times; internal: a machine fault, after RAILDYN_MAX_ATTEMPTS "
        "attempts; unknown_kind: no worker runs this job kind (a version skew); missing: the "
        "analysis or study was deleted while queued"))
    message: str = Field(description="What went wrong and how to fix it")
    errors: list[FieldProblem] = Field(
        default_factory=list, description="Per-field problems (invalid_spec)")


class AnalysisOut(BaseModel):
    """An analysis, its status and timings, and its result or error."""

    id: str = Field(description="Analysis id")
    kind: AnalysisKind = Field(description="Analysis kind")
    status: Status = Field(description="Queue state of the analysis")
    preset: str | None = Field(description="Preset the spec came from, if any")
    options: AnalysisOptions = Field(
        description="The options the analysis runs with, defaults filled in (SI)")
    created_at: datetime = Field(description="Submission time, UTC")
    started_at: datetime | None = Field(description="Start of the latest attempt, UTC")
    finished_at: datetime | None = Field(description="End time, UTC")
    attempts: int = Field(description="Attempts started so far (count)")
    cancel_requested: bool = Field(description="Cancellation asked while running")
    result: AnalysisResult | None = Field(
        description="Result (SI) when status is succeeded; its type field says which: "
                    "stability.linear, stability.nonlinear or curving")
    error: JobError | None = Field(description="Error when status is failed")


class PlotList(BaseModel):
    """The plots that exist for an analysis's result (none before it succeeds)."""

    result_type: ResultType | None = Field(description="Type of the result; null without one")
    plots: list[PlotLink] = Field(description="Plots of that result type")


class Headline(BaseModel):
    """The headline numbers of a result (null where the result type has no such number)."""

    critical_speed: float | None = Field(
        description="Stability: critical speed, m/s (nonlinear: the fold of the limit-cycle "
                    "branch); null when stable up to speed_max")
    frequency_at_critical: float | None = Field(
        description="Linear stability: frequency of the critical mode, Hz")
    linear_critical_speed: float | None = Field(
        description="Nonlinear stability: Hopf point of the linearisation, m/s")
    flanging_wheel_work: float | None = Field(
        description="Curving: front truck flanging-wheel work, N (= J/m)")
    total_work: float | None = Field(description="Curving: front truck total work, N (= J/m)")


class AnalysisSummary(BaseModel):
    """One analysis in a list: status and headline numbers; the full result and options are
    at GET /analyses/{id}."""

    id: str = Field(description="Analysis id")
    kind: AnalysisKind = Field(description="Analysis kind")
    status: Status = Field(description="Queue state of the analysis")
    preset: str | None = Field(description="Preset the spec came from, if any")
    created_at: datetime = Field(description="Submission time, UTC")
    finished_at: datetime | None = Field(description="End time, UTC")
    result_type: ResultType | None = Field(
        description="Type of the result (stability.linear, stability.nonlinear, curving); "
                    "null until it succeeds")
    headline: Headline | None = Field(description="Headline numbers; null until it succeeds")


class AnalysisPage(BaseModel):
    """A page of analyses, newest first."""

    items: list[AnalysisSummary] = Field(description="Analyses on this page (summaries)")
    next_cursor: str | None = Field(description="Pass as ?cursor= for the next page; null at end")
