"""Worker task of a study chunk: evaluate the points of its index range with
``solver.studies.evaluate`` and write one ``study_points`` row per point in the transaction
that completes the chunk (or, when the chunk fails for good, one error row per point).

The solver, the study axes and the vehicle specs are not imported with this module but by the
processes that run chunks, before their first claim (``Task.imports``, as in
:mod:`app.analyses.tasks`)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from sqlalchemy import delete, insert
from sqlalchemy.orm import Session

from app.db.engine import Database
from app.db.tables import Study, StudyPoint
from app.queue.jobs import Claim, Completion, Record
from app.queue.worker import PermanentJobError, Split, Task


def _load(claim: Claim, db: Database) -> Study:
    with db.read_session() as session:
        study = session.get(Study, claim.study_id)
        if study is None:
            raise PermanentJobError("missing", f"study {claim.study_id} was deleted")
        session.expunge(study)
        return study


def _points(study: Study, claim: Claim) -> list[dict[str, float]]:
    from app.studies import axes as study_axes
    from app.studies.schemas import ResolvedAxis

    axes = [ResolvedAxis.model_validate(a) for a in study.axes]
    return study_axes.points(axes, study.combine, claim.payload["start"], claim.payload["stop"])


def _record(claim: Claim, rows: list[dict[str, Any]]) -> Record:
    """Replace the chunk's rows (a resumed chunk overwrites its earlier error rows)."""
    start, stop = claim.payload["start"], claim.payload["stop"]

    def write(session: Session) -> None:
        session.execute(delete(StudyPoint).where(
            StudyPoint.study_id == claim.study_id, StudyPoint.index >= start,
            StudyPoint.index < stop))
        if rows:
            session.execute(insert(StudyPoint), rows)

    return write


def _row(study_id: str, index: int, point: dict[str, float], error: str | None,
         outputs: dict[str, Any]) -> dict[str, Any]:
    return {"study_id": study_id, "index": index, "point": point, "error": error,
            "outputs": {k: v for k, v in outputs.items() if v is not None}}


@dataclass(frozen=True)
class ChunkInputs:
    """What a chunk's computation needs, read from the database by :func:`load_chunk`."""

    kind: str
    base_spec: dict[str, Any]
    options: dict[str, Any]
    points: list[dict[str, float]]


def load_chunk(claim: Claim, db: Database) -> ChunkInputs:
    """The study's kind, base spec, options and the points start..stop-1 of the chunk."""
    study = _load(claim, db)
    return ChunkInputs(study.kind, study.base_spec, study.options, _points(study, claim))


def compute_chunk(inputs: ChunkInputs) -> list[dict[str, Any]]:
    """The points evaluated as ``raildyn study`` evaluates them locally: stability points in
    one batched search, curving points one solve each, targets by inverse design (pure: no
    database, so it runs on a Dask worker as well as in a local worker)."""
    from solver.spec import spec_class
    from solver.studies import StudyOptions, evaluate

    options = StudyOptions.model_validate(inputs.options)
    base = spec_class(inputs.base_spec).model_validate(inputs.base_spec)
    return evaluate(inputs.kind, base, inputs.points, options)


def finish_chunk(claim: Claim, evaluated: list[dict[str, Any]]) -> Completion:
    """One row per point, written with the chunk's completion; the job's own result is the
    chunk's counts."""
    assert claim.study_id is not None  # a chunk job always belongs to a study
    start = claim.payload["start"]
    rows = [_row(claim.study_id, start + k, r.pop("point"), r.pop("error"), r)
            for k, r in enumerate(evaluated)]
    failed = sum(r["error"] is not None for r in rows)
    return Completion({"points": len(rows), "failed": failed}, _record(claim, rows))


def failed_chunk(claim: Claim, error: dict[str, Any]) -> Record:
    """Rows of a chunk that failed for good: every point carries the chunk's error."""

    def write(session: Session) -> None:
        study = session.get(Study, claim.study_id)
        if study is None:
            return
        message = error.get("message", "failed")
        rows = [_row(study.id, claim.payload["start"] + k, p, message, {})
                for k, p in enumerate(_points(study, claim))]
        _record(claim, rows)(session)

    return write


TASKS = {"study_chunk": Task.of(Split(load_chunk, compute_chunk, finish_chunk),
                                on_failed=failed_chunk,
                                imports=("app.studies.axes", "app.studies.schemas", "solver.spec",
                                         "solver.studies"))}
