"""Analyses in the database: submit (record + job in one transaction), read, list, cancel."""

from __future__ import annotations

import time
from datetime import UTC, datetime
from typing import Any

from sqlalchemy import Row, select

from app.analyses.schemas import (
    AnalysisOut,
    AnalysisPage,
    AnalysisSummary,
    CurvingRequest,
    Headline,
    StabilityRequest,
    options_kind,
)
from app.db.engine import Database
from app.db.tables import Analysis, Job, new_id
from app.errors import NotFound
from app.queue import jobs
from app.settings import Settings
from app.vehicles import check_curve_condition, check_spec_family, with_resolved_model

KINDS = {StabilityRequest: "stability", CurvingRequest: "curving"}


def submit(db: Database, settings: Settings,
           request: StabilityRequest | CurvingRequest) -> AnalysisOut:
    """Resolve the vehicle, check it suits the analysis, then store the analysis (options
    with every default filled in) and enqueue its job atomically."""
    kind = KINDS[type(request)]
    spec = request.resolve()
    check_spec_family(kind, getattr(request.options, "method", "linear"), spec,
                      getattr(request.options, "model", None))
    if isinstance(request, CurvingRequest):
        check_curve_condition(spec, request.options)
    options = with_resolved_model(request.options, spec).model_dump()
    now = time.time()
    with db.write_session() as session:
        analysis = Analysis(id=new_id("an"), kind=kind, created_at=now, preset=request.preset,
                            spec=spec.model_dump(), options=options)
        session.add(analysis)
        analysis.job = jobs.enqueue(
            session, kind, priority=jobs.PRIORITY_INTERACTIVE, analysis_id=analysis.id,
            max_attempts=settings.max_attempts, timeout=settings.job_timeout, now=now,
        )
    return to_out(analysis)


def get(db: Database, analysis_id: str) -> AnalysisOut:
    with db.read_session() as session:
        analysis = session.get(Analysis, analysis_id)
        if analysis is None:
            raise NotFound("analysis", analysis_id)
        return to_out(analysis)


HEADLINE = ("critical_speed", "frequency_at_critical", "linear_critical_speed",
            "flanging_wheel_work", "total_work")
"""Top-level result numbers a list shows, read out of the stored result in SQL."""


def list_page(db: Database, *, status: str | None, kind: str | None, limit: int,
              cursor: str | None) -> AnalysisPage:
    """Newest first; the cursor is the id of the last item of the previous page. Only the
    summary columns and the headline numbers are read, never the spec or the full result."""
    query = (select(Analysis.id, Analysis.kind, Job.state, Analysis.preset,
                    Analysis.created_at, Job.finished_at, Job.result["type"].as_string(),
                    *(Job.result[name].as_float() for name in HEADLINE))
             .join(Job, Job.analysis_id == Analysis.id)
             .order_by(Analysis.id.desc()).limit(limit + 1))
    if status is not None:
        query = query.where(Job.state == status)
    if kind is not None:
        query = query.where(Analysis.kind == kind)
    if cursor is not None:
        query = query.where(Analysis.id < cursor)
    with db.read_session() as session:
        rows = session.execute(query).all()
    items = [_summary(row) for row in rows[:limit]]
    more = len(rows) > limit
    return AnalysisPage(items=items, next_cursor=items[-1].id if more else None)


def _summary(row: Row[*tuple[Any, ...]]) -> AnalysisSummary:
    id_, kind, state, preset, created_at, finished_at, result_type, *numbers = row
    succeeded = state == jobs.SUCCEEDED
    return AnalysisSummary(
        id=id_, kind=kind, status=state, preset=preset, created_at=_time(created_at),
        finished_at=_time(finished_at), result_type=result_type if succeeded else None,
        headline=Headline(**dict(zip(HEADLINE, numbers, strict=True))) if succeeded else None)


def cancel(db: Database, analysis_id: str) -> AnalysisOut:
    with db.write_session() as session:
        job = session.scalars(
            select(Job).where(Job.analysis_id == analysis_id).with_for_update()
        ).first()
        if job is None:
            raise NotFound("analysis", analysis_id)
        jobs.request_cancel(session, [job])
        analysis = job.analysis
        assert analysis is not None
        return to_out(analysis)


def _time(epoch: float | None) -> datetime | None:
    return None if epoch is None else datetime.fromtimestamp(epoch, UTC)


def to_out(analysis: Analysis) -> AnalysisOut:
    """The API view: the analysis with its job's state, timings, result and error."""
    job = analysis.job
    return AnalysisOut.model_validate({
        "id": analysis.id, "kind": analysis.kind, "status": job.state,
        "preset": analysis.preset,
        "options": {"kind": options_kind(analysis.kind, analysis.options), **analysis.options},
        "created_at": _time(analysis.created_at), "started_at": _time(job.started_at),
        "finished_at": _time(job.finished_at), "attempts": job.attempt,
        "cancel_requested": job.cancel_requested,
        "result": job.result if job.state == jobs.SUCCEEDED else None,
        "error": job.error if job.state == jobs.FAILED else None,
    })
