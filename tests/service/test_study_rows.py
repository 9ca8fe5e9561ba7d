"""Study points are rows: written with the chunk's completion (or its final failure), paged
and counted in SQL, streamed as CSV."""

from __future__ import annotations

import pytest

from app.cli.worker import worker_tasks
from app.db.engine import Database
from app.queue.worker import PermanentJobError, Task, WorkerProcess
from app.settings import Settings
from app.studies import service
from app.studies.schemas import StudyRequest
from app.studies.tasks import failed_chunk

STUDY = {"kind": "stability", "base": {"preset": "mit-conventional-new"}, "axes": [
    {"field": "wheel_rail.conicity", "values": [0.05, 0.1, 0.2, 0.25, 0.3]}]}


def _run(url: str, tasks, jobs: int) -> None:
    WorkerProcess(Settings(database_url=url, heartbeat_seconds=60), tasks).run(max_jobs=jobs)


def test_chunks_write_rows_that_pages_and_csv_read(database_url):
    db = Database(database_url)
    settings = Settings(database_url=database_url, study_chunk_points=2)
    try:
        out = service.submit(db, settings, StudyRequest.model_validate(STUDY))
        assert out.results == [] and out.progress.total == 5
        _run(database_url, worker_tasks(), 3)
        done = service.get(db, out.id)
        assert done.status == "succeeded"
        assert (done.progress.done, done.progress.failed, done.results_total) == (5, 0, 5)
        assert [r.index for r in done.results] == [0, 1, 2, 3, 4]
        assert all(r.critical_speed > 0 for r in done.results)
        page = service.get(db, out.id, offset=1, limit=2)
        assert [r.index for r in page.results] == [1, 2] and page.results_total == 5
        assert service.get(db, out.id, limit=0).results == []
        lines = list(service.csv_lines(db, out.id))
        assert len(lines) == 6 and lines[0].startswith("index,wheel_rail.conicity [")
        assert lines[2].split(",")[1] == "0.1"
    finally:
        db.dispose()


def test_a_chunk_that_fails_for_good_leaves_error_rows(database_url):
    def broken(claim, db):
        raise PermanentJobError("invalid_options", "the chunk cannot run")

    db = Database(database_url)
    settings = Settings(database_url=database_url, study_chunk_points=3)
    try:
        out = service.submit(db, settings, StudyRequest.model_validate(STUDY))
        _run(database_url, {"study_chunk": Task(broken, on_failed=failed_chunk)}, 2)
        failed = service.get(db, out.id)
        assert failed.status == "failed"
        assert (failed.progress.done, failed.progress.failed) == (0, 5)
        assert {r.error for r in failed.results} == {"the chunk cannot run"}
    finally:
        db.dispose()


def test_unknown_study_csv_is_refused_before_streaming(database_url):
    from app.errors import NotFound

    db = Database(database_url)
    try:
        with pytest.raises(NotFound):
            service.csv_lines(db, "st_missing")
    finally:
        db.dispose()
