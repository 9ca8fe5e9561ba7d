"""Studies in the database: submit (study + chunk jobs in one transaction), read, cancel."""

from __future__ import annotations

import csv
import io
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from datetime import UTC, datetime
from typing import Any

from sqlalchemy import delete, func, select
from sqlalchemy.orm import Session

from app.db.engine import Database
from app.db.tables import Job, Study, StudyPoint, new_id
from app.errors import InvalidInput, NotFound
from app.plots.units import UnitSystem, convert, csv_unit
from app.queue import jobs
from app.settings import Settings
from app.studies import axes as study_axes
from app.studies import chunks
from app.studies.schemas import (
    Progress,
    ResolvedAxis,
    ResultRow,
    StudyOut,
    StudyPage,
    StudyRequest,
    StudySummary,
)
from app.vehicles import (
    Vehicle,
    check_curve_condition,
    check_spec_family,
    with_resolved_model,
)
from solver.options import NonlinearOptions
from solver.studies import StudyOptions


@dataclass(frozen=True)
class ResolvedStudy:
    """A study request with everything resolved once: the base spec, the axes and the
    solve_for bracket in SI, the point count."""

    kind: str
    combine: str
    base: Vehicle
    axes: list[ResolvedAxis]
    options: StudyOptions
    total: int

    def points(self, start: int, stop: int) -> list[dict[str, float]]:
        return study_axes.points(self.axes, self.combine, start, stop)


def resolve(request: StudyRequest, max_points: int | None = None) -> ResolvedStudy:
    """Resolve the base vehicle, the axes (SI, checked against the spec's rules) and
    solve_for; refuse studies over ``max_points`` and spec families the kind cannot run.
    The endpoint (via :func:`submit`) and ``raildyn study`` both start here."""
    base = request.base.resolve(prefix="base.")
    total = study_axes.point_count(
        [len(a.values) if a.values is not None else a.num or 0 for a in request.axes],
        request.combine,
    )
    if max_points is not None and total > max_points:
        raise InvalidInput([("axes", f"the study has {total} points; the limit is "
                                     f"{max_points} (RAILDYN_MAX_STUDY_POINTS)")])
    axes = study_axes.resolve(request.axes, base)
    options = request.options
    check_spec_family("curving" if request.kind in ("curving", "tradeoff") else "stability",
                      options.stability.method, base, getattr(options.stability, "model", None),
                      where="options.stability.")
    if request.kind in ("curving", "tradeoff") and options.curving is not None:
        check_curve_condition(base, options.curving, where="options.curving.")
    options = options.model_copy(update={
        "stability": with_resolved_model(options.stability, base)})
    if options.solve_for is not None:
        options = options.model_copy(update={
            "solve_for": study_axes.resolve_solve_for(options.solve_for, base)})
    return ResolvedStudy(request.kind, request.combine, base, axes, options, total)


def submit(db: Database, settings: Settings, request: StudyRequest) -> StudyOut:
    """Resolve the study, then store it and its chunk jobs in one transaction; chunks hold
    about ``study_chunk_seconds`` of work each (:mod:`app.studies.chunks`)."""
    study = resolve(request, settings.max_study_points)
    now = time.time()
    key = chunks.cost_key(table_kind(study.kind, study.options),
                          getattr(study.options.stability, "model", None))
    with db.write_session() as session:
        row = Study(id=new_id("st"), kind=study.kind, created_at=now,
                    base_spec=study.base.model_dump(), axes=[a.model_dump() for a in study.axes],
                    combine=study.combine, options=study.options.model_dump(),
                    total_points=study.total)
        session.add(row)
        chunk = chunks.chunk_points(chunks.seconds_per_point(session, key),
                                    settings.study_chunk_seconds, settings.study_chunk_points)
        row.jobs = [
            jobs.enqueue(session, chunks.CHUNK_KIND, priority=jobs.PRIORITY_STUDY,
                         payload={"start": start, "stop": min(start + chunk, study.total),
                                  "cost_key": key},
                         study_id=row.id, max_attempts=settings.max_attempts,
                         timeout=settings.job_timeout, now=now)
            for start in range(0, study.total, chunk)
        ]
        session.flush()
        return to_out(session, row, 0, 0)


def _load(session: Session, study_id: str) -> Study:
    study = session.get(Study, study_id)
    if study is None:
        raise NotFound("study", study_id)
    return study


def get(db: Database, study_id: str, offset: int = 0, limit: int | None = None) -> StudyOut:
    """The study with one page of its results table (rows ``offset`` .. ``offset+limit-1``);
    only that page is read from the database."""
    with db.read_session() as session:
        return to_out(session, _load(session, study_id), offset, limit)


def list_page(db: Database, *, limit: int, cursor: str | None) -> StudyPage:
    """Newest first; the cursor is the id of the last study of the previous page. Progress
    and states are counted in SQL for the whole page at once; no result row is read."""
    query = select(Study).order_by(Study.id.desc()).limit(limit + 1)
    if cursor is not None:
        query = query.where(Study.id < cursor)
    with db.read_session() as session:
        studies = list(session.scalars(query))
        page = studies[:limit]
        ids = [s.id for s in page]
        counts = {study_id: (finished, failed) for study_id, finished, failed in session.execute(
            select(StudyPoint.study_id, func.count(), func.count(StudyPoint.error))
            .where(StudyPoint.study_id.in_(ids)).group_by(StudyPoint.study_id))}
        states: dict[str | None, list[str]] = {}  # Job.study_id is nullable; here never None
        for study_id, state in session.execute(
                select(Job.study_id, Job.state).where(Job.study_id.in_(ids))
                .group_by(Job.study_id, Job.state)):
            states.setdefault(study_id, []).append(state)
        items = [summary(s, counts.get(s.id, (0, 0)), states.get(s.id, [])) for s in page]
    return StudyPage(items=items, next_cursor=items[-1].id if len(studies) > limit else None)


def summary(study: Study, counts: tuple[int, int], states: list[str]) -> StudySummary:
    """The list view: status and progress, no result rows."""
    finished, failed = counts
    state = status(states)
    return StudySummary(
        id=study.id, kind=study.kind, status=state,
        created_at=datetime.fromtimestamp(study.created_at, UTC), combine=study.combine,
        fields=[a["field"] for a in study.axes],
        progress=Progress(done=finished - failed, failed=failed, total=study.total_points,
                          seconds_left=_seconds_left(study, finished, state)))


def cancel(db: Database, study_id: str) -> StudyOut:
    """Cancel the queued chunks of a study and ask the running ones to stop."""
    return _on_chunks(db, study_id, jobs.request_cancel)


def resume(db: Database, study_id: str) -> StudyOut:
    """Queue the cancelled and failed chunks of a study again; succeeded chunks keep their
    results. A failed chunk's error rows go in the same transaction, so its points count as
    pending again until it completes."""
    return _on_chunks(db, study_id, _resume_chunks)


def _resume_chunks(session: Session, chunks: list[Job]) -> None:
    failed = [job for job in chunks if job.state == jobs.FAILED]
    jobs.resume(session, chunks)
    for job in failed:
        if job.state == jobs.QUEUED:
            session.execute(delete(StudyPoint).where(
                StudyPoint.study_id == job.study_id,
                StudyPoint.index >= job.payload["start"],
                StudyPoint.index < job.payload["stop"]))


def _on_chunks(db: Database, study_id: str,
               action: Callable[[Session, list[Job]], object]) -> StudyOut:
    """Apply a queue transition to all of a study's chunk jobs, rows locked (FOR UPDATE)."""
    with db.write_session() as session:
        study = _load(session, study_id)
        locked = list(session.scalars(
            select(Job).where(Job.study_id == study_id).with_for_update()
        ))
        action(session, locked)
        session.flush()
        return to_out(session, study, 0, 0)


def status(states: list[str]) -> str:
    """The study's state from its chunks' states."""
    if all(s == jobs.QUEUED for s in states):
        return jobs.QUEUED
    if not all(s in jobs.TERMINAL for s in states):
        return jobs.RUNNING
    for state in (jobs.CANCELLED, jobs.FAILED):
        if state in states:
            return state
    return jobs.SUCCEEDED


def _states(session: Session, study_id: str) -> list[str]:
    """Distinct states of the study's chunks (one grouped query, not one row per chunk)."""
    return list(session.scalars(
        select(Job.state).where(Job.study_id == study_id).group_by(Job.state)))


def _counts(session: Session, study_id: str) -> tuple[int, int]:
    """(finished points, failed points), counted in SQL."""
    finished, failed = session.execute(
        select(func.count(), func.count(StudyPoint.error))
        .where(StudyPoint.study_id == study_id)).one()
    return finished, failed


def _page(session: Session, study_id: str, offset: int,
          limit: int | None) -> Iterator[StudyPoint]:
    query = (select(StudyPoint).where(StudyPoint.study_id == study_id)
             .order_by(StudyPoint.index).offset(offset))
    if limit is not None:
        query = query.limit(limit)
    return iter(session.scalars(query.execution_options(yield_per=1000)))


def result_row(point: StudyPoint, outputs: list[str]) -> ResultRow:
    """The row of a point with exactly the ``outputs`` of its study's table kind (null where
    the point has none, e.g. it failed)."""
    return ResultRow.model_validate(
        {**{name: point.outputs.get(name) for name in outputs}, "index": point.index,
         "point": point.point, "error": point.error})


def to_out(session: Session, study: Study, offset: int = 0, limit: int | None = None) -> StudyOut:
    """The API view: status from the chunks, progress and ETA counted in SQL, one page."""
    finished, failed = _counts(session, study.id)
    state = status(_states(session, study.id))
    outputs = [name for name, _ in OUTPUTS[table_kind(
        study.kind, StudyOptions.model_validate(study.options))]]
    page = [] if limit == 0 else [result_row(p, outputs)
                                  for p in _page(session, study.id, offset, limit)]
    return StudyOut.model_validate({
        "id": study.id, "kind": study.kind, "status": state,
        "created_at": datetime.fromtimestamp(study.created_at, UTC), "combine": study.combine,
        "axes": study.axes, "options": study.options,
        "progress": Progress(done=finished - failed, failed=failed, total=study.total_points,
                             seconds_left=_seconds_left(study, finished, state)),
        "results": page, "results_offset": offset, "results_total": finished,
    })


def _seconds_left(study: Study, finished: int, state: str) -> float | None:
    """Remaining points at the rate of the points finished since submission."""
    if state in jobs.TERMINAL or finished == 0:
        return None
    elapsed = max(time.time() - study.created_at, 1e-3)
    return elapsed / finished * (study.total_points - finished)


STABILITY_OUTPUTS = [("critical_speed", "m/s"), ("frequency_at_critical", "Hz")]
CURVING_OUTPUTS = [("flanging_wheel_work", "J/m"), ("total_work", "J/m"),
                   ("lead_angle_of_attack", "rad"), ("flanging_wheel_l_over_v", "1"),
                   ("power", "W"), ("rear_flanging_wheel_work", "J/m"),
                   ("rear_total_work", "J/m"), ("rear_power", "W")]
OUTPUTS = {
    "stability": STABILITY_OUTPUTS,
    "curving": CURVING_OUTPUTS,
    "tradeoff": STABILITY_OUTPUTS + CURVING_OUTPUTS,
    "target": [("solved_value", "1"), ("critical_speed", "m/s")],
    "stability.nonlinear": [("critical_speed", "m/s"), ("linear_critical_speed", "m/s"),
                            ("truck_hunting_speed", "m/s"), ("body_hunting_speed", "m/s")],
}
"""Outputs of each study table (``table_kind``), as CSV columns (name, SI unit in the
header)."""


def table_kind(kind: str, options: StudyOptions) -> str:
    """The key of a study's outputs in ``OUTPUTS``: its kind, or ``stability.nonlinear`` for
    a stability study by the nonlinear method (Hopf point and body hunting beside the
    critical speed, no frequency)."""
    nonlinear = isinstance(options.stability, NonlinearOptions)
    return "stability.nonlinear" if kind == "stability" and nonlinear else kind


def csv_lines(db: Database, study_id: str, units: UnitSystem = "si") -> Iterator[str]:
    """The results table of a study as CSV lines in SI or imperial units, read from the
    database as they are sent (rows in batches, never the whole table in memory). An unknown
    id raises here, before the first line."""
    with db.read_session() as session:
        study = _load(session, study_id)
        options = StudyOptions.model_validate(study.options)
        solved = None if options.solve_for is None else (
            options.solve_for.field, options.solve_for.unit or "1")
        table = CsvTable(table_kind(study.kind, options),
                         [ResolvedAxis.model_validate(a) for a in study.axes], units, solved)
    return _csv_rows(db, study_id, table)


def _csv_rows(db: Database, study_id: str, table: CsvTable) -> Iterator[str]:
    yield table.header()
    with db.read_session() as session:
        for point in _page(session, study_id, 0, None):
            yield table.line({**point.outputs, "index": point.index, "point": point.point,
                              "error": point.error})


def csv_table(kind: str, axes: list[ResolvedAxis], rows: list[dict[str, Any]],
              units: UnitSystem = "si", solved: tuple[str, str] | None = None) -> str:
    """The whole table as one CSV string (``raildyn study``)."""
    table = CsvTable(kind, axes, units, solved)
    return table.header() + "".join(table.line(row) for row in rows)


@dataclass(frozen=True)
class CsvTable:
    """CSV of a study: index, one column per axis, the outputs of its ``table_kind``, error;
    every header
    ``field [unit]`` in the display unit of ``units`` (a target study's solved value is
    headed by the solved field, ``solved = (field, SI unit)``)."""

    kind: str
    axes: list[ResolvedAxis]
    units: UnitSystem = "si"
    solved: tuple[str, str] | None = None

    def _outputs(self) -> list[tuple[tuple[str, str], str]]:
        return [(self.solved if name == "solved_value" and self.solved else (name, unit), name)
                for name, unit in OUTPUTS[self.kind]]

    def header(self) -> str:
        axis_fields = {a.field for a in self.axes}
        return _csv(["index",
                     *(f"{a.field} [{csv_unit(a.unit, self.units)}]" for a in self.axes),
                     *(f"{'result.' if field in axis_fields else ''}{field} "
                       f"[{csv_unit(unit, self.units)}]"
                       for (field, unit), _ in self._outputs()),
                     "error"])

    def line(self, row: dict[str, Any]) -> str:
        values = [_cell(row.get(name), unit, self.units) for (_, unit), name in self._outputs()]
        return _csv([row["index"],
                     *(_cell(row["point"][a.field], a.unit, self.units) for a in self.axes),
                     *values, row["error"] or ""])


def _csv(values: list[Any]) -> str:
    buffer = io.StringIO()
    csv.writer(buffer, lineterminator="\n").writerow(values)
    return buffer.getvalue()


def _cell(value: float | None, si_unit: str, units: UnitSystem) -> str:
    if value is None:
        return ""
    return repr(float(convert(value, si_unit, units))) if units != "si" else repr(value)
