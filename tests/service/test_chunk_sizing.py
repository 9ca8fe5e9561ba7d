"""Study chunks hold about ``study_chunk_seconds`` of work: the points per chunk follow the
cost per point measured on earlier chunks of the same kind (the defaults before any ran),
capped at ``study_chunk_points``."""

from __future__ import annotations

import pytest
from sqlalchemy import select

from app.db.engine import Database
from app.db.tables import Job
from app.queue import jobs
from app.settings import Settings
from app.studies import chunks, service
from app.studies.schemas import StudyRequest

NONLINEAR = {"kind": "stability", "base": {"preset": "indian-freight-empty"},
             "options": {"stability": {"method": "nonlinear"}},
             "axes": [{"field": "primary.lateral_damping", "start": "2000 N*s/m",
                       "stop": "6000 N*s/m", "num": 24}]}
LINEAR = {"kind": "stability", "base": {"preset": "mit-conventional-new"},
          "axes": [{"field": "primary.longitudinal_stiffness", "start": "1e4 lbf/ft",
                    "stop": "1e6 lbf/ft", "num": 2000}]}


def _chunk_sizes(db: Database, study_id: str) -> list[int]:
    with db.read_session() as session:
        return [j.payload["stop"] - j.payload["start"] for j in session.scalars(
            select(Job).where(Job.study_id == study_id).order_by(Job.id))]


def _history(db: Database, key: str, chunk_points: int, seconds: float, count: int) -> None:
    """``count`` succeeded chunks of ``key``, each ``chunk_points`` points in ``seconds``."""
    with db.write_session() as session:
        for k in range(count):
            session.add(Job(kind=chunks.CHUNK_KIND, state=jobs.SUCCEEDED,
                            priority=jobs.PRIORITY_STUDY, attempt=1, failures=0, deaths=0,
                            max_attempts=3, timeout=600.0, cancel_requested=False,
                            payload={"start": 0, "stop": chunk_points, "cost_key": key},
                            created_at=1000.0 + k, started_at=1000.0 + k,
                            finished_at=1000.0 + k + seconds))


def test_a_nonlinear_study_gets_chunks_of_about_the_target_time(database_url):
    db = Database(database_url)
    settings = Settings(database_url=database_url)
    request = StudyRequest.model_validate(NONLINEAR)
    first = service.submit(db, settings, request)
    # nothing measured yet: the default cost of a nonlinear critical speed, 9.2 s a point
    assert set(_chunk_sizes(db, first.id)) == {1}
    assert 0.5 * settings.study_chunk_seconds < chunks.DEFAULT_SECONDS_PER_POINT[
        "stability.nonlinear"] < 1.5 * settings.study_chunk_seconds
    # measured on this database: 2.5 s a point (a faster machine, shorter ramps)
    _history(db, "stability.nonlinear", chunk_points=2, seconds=5.0, count=6)
    second = service.submit(db, settings, request)
    sizes = _chunk_sizes(db, second.id)
    assert sizes == [4] * 6  # 4 points × 2.5 s = the 10 s target
    with db.read_session() as session:
        assert chunks.seconds_per_point(session, "stability.nonlinear") == pytest.approx(2.5)
    longer = service.submit(db, Settings(database_url=database_url, study_chunk_seconds=30.0),
                            request)
    assert _chunk_sizes(db, longer.id) == [12, 12]
    db.dispose()


def test_cheap_points_are_capped_at_study_chunk_points(database_url):
    db = Database(database_url)
    study = service.submit(db, Settings(database_url=database_url, study_chunk_points=500),
                           StudyRequest.model_validate(LINEAR))
    assert _chunk_sizes(db, study.id) == [500] * 4  # 10 s / 1 ms = 10,000 > the cap
    db.dispose()


def test_costs_are_kept_per_kind_and_model():
    assert chunks.cost_key("stability", "vehicle15") == "stability:vehicle15"
    assert chunks.cost_key("stability.nonlinear", None) == "stability.nonlinear"
    assert chunks.chunk_points(9.2, 10.0, 500) == 1
    assert chunks.chunk_points(30.0, 10.0, 500) == 1  # a point longer than the target
    assert chunks.chunk_points(2e-3, 10.0, 500) == 500
