"""Issue 14: hostile input, failures as problem+json, classified job errors, physical bounds,
resumable failed chunks, token rules, metrics and the access log.

Hole numbers refer to the issue: 1/2 hostile unit strings, 3 database outage, 4 completion
under a blip, 5 deterministic errors and bounds, 6 failed chunks, 7 tokens, 8 start-up.
"""

from __future__ import annotations

import itertools
import logging
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest
from fastapi.testclient import TestClient
from pydantic import ValidationError
from sqlalchemy.exc import OperationalError

from app.db.engine import Database
from app.db.migrations import upgrade
from app.db.tables import Job
from app.main import create_app
from app.queue import jobs, supervisor
from app.queue.worker import Task, WorkerProcess
from app.settings import Settings
from app.studies import service as studies
from app.studies.schemas import StudyRequest
from app.studies.tasks import TASKS as STUDY_TASKS
from app.studies.tasks import failed_chunk
from tests.service.test_api import _problem

pytestmark = pytest.mark.timeout(180)

ROOT = Path(__file__).resolve().parents[2]
PRESET = {"preset": "mit-conventional-new"}
HOSTILE_UNITS = ["9**9**9", "10**10**10 lbf/ft", " * ".join(["lbf"] * 1000),
                 "(" * 500 + "m" + ")" * 500, "1 m**99999999"]
QUANTITY_FIELDS = [
    ("/analyses/stability", lambda v: {**PRESET, "options": {"speed_max": v}},
     "options.speed_max"),
    ("/analyses/stability", lambda v: {**PRESET, "overrides": {"carbody.mass": v}},
     "overrides.carbody.mass"),
    ("/analyses/curving", lambda v: {**PRESET, "options": {"radius": v}}, "options.radius"),
    ("/analyses/curving", lambda v: {**PRESET, "options": {"degree_of_curve": 4,
                                                           "superelevation": v}},
     "options.superelevation"),
    ("/studies", lambda v: {"kind": "stability", "base": PRESET, "axes": [
        {"field": "primary.lateral_stiffness", "values": [1e6, v]}]}, "axes.0.values.1"),
]


@pytest.mark.parametrize("text", HOSTILE_UNITS, ids=range(len(HOSTILE_UNITS)))
@pytest.mark.parametrize(("path", "body", "field"), QUANTITY_FIELDS,
                         ids=[f.removeprefix("options.") for _, _, f in QUANTITY_FIELDS])
def test_hostile_unit_strings_are_422_naming_the_field_within_2_s(live_server, path, body,
                                                                   field, text):
    """Holes 1 and 2, over HTTP: no frozen API, no RecursionError 500."""
    start = time.perf_counter()
    response = live_server.client.post(path, json=body(text))
    assert time.perf_counter() - start < 2.0
    problem = _problem(response, 422)
    assert field in {e["field"] for e in problem["errors"]}, problem


def test_health_answers_while_hostile_requests_arrive(live_server):
    """Hole 1: the API keeps answering /health while hostile unit strings keep coming."""
    stop, latencies = threading.Event(), []

    def hammer(_: int) -> None:
        import httpx
        with httpx.Client(base_url=live_server.url, timeout=30) as client:
            while not stop.is_set():
                client.post("/analyses/stability",
                            json={**PRESET, "options": {"speed_max": "9**9**9"}})

    with ThreadPoolExecutor(4) as pool:
        futures = [pool.submit(hammer, i) for i in range(4)]
        try:
            for _ in range(20):
                start = time.perf_counter()
                assert live_server.client.get("/health").status_code == 200
                latencies.append(time.perf_counter() - start)
                time.sleep(0.05)
        finally:
            stop.set()
        for future in futures:
            future.result()
    assert max(latencies) < 1.0, latencies


@pytest.mark.parametrize(("path", "body", "field", "words"), [
    ("/analyses/stability", {**PRESET, "options": {"speed_max": 1e300}}, "options.speed_max",
     "less than or equal"),
    ("/analyses/stability", {**PRESET, "overrides": {"carbody.mass": 1e300}},
     "overrides.carbody.mass", "physical bound"),
    ("/analyses/stability", {**PRESET, "overrides": {"primary.lateral_stiffness": "1e30 N/m"}},
     "overrides.primary.lateral_stiffness", "physical bound"),
    ("/analyses/curving", {**PRESET, "options": {"degree_of_curve": 4, "speed": "3000 mph"}},
     "options.speed", "less than or equal"),
    ("/analyses/stability", {**PRESET, "overrides": {"wheel_rail.rail_profile": "uic61"}},
     "overrides.wheel_rail.rail_profile", "unknown rail profile"),
    ("/analyses/curving", {**PRESET, "options": {"degree_of_curve": 4},
                           "overrides": {"wheel_rail.wheel_profile": "/nowhere/wheel.prw"}},
     "overrides.wheel_rail.wheel_profile", "cannot name a file on the server"),
])
def test_unphysical_values_and_unknown_profiles_are_422_at_submission(live_server, path, body,
                                                                      field, words):
    """Hole 5: refused when submitted, not accepted (202) and failed when the job runs."""
    problem = _problem(live_server.client.post(path, json=body), 422)
    messages = {e["field"]: e["message"] for e in problem["errors"]}
    assert field in messages and words in messages[field], problem


@pytest.fixture
def sqlite_url(tmp_path: Path) -> str:
    url = f"sqlite:///{tmp_path / 'raildyn.db'}"
    upgrade(url)
    return url


def test_database_unavailable_is_503_with_retry_after():
    """Hole 3: every endpoint that needs the database, not only /ready."""
    app = create_app(Settings(database_url="postgresql+psycopg://nobody@127.0.0.1:1/none"))
    client = TestClient(app)
    for method, path in (("GET", "/analyses"), ("GET", "/studies/st_x"),
                         ("POST", "/analyses/stability"), ("GET", "/metrics")):
        response = client.request(method, path, json=PRESET if method == "POST" else None)
        problem = _problem(response, 503)
        assert int(response.headers["Retry-After"]) > 0 and "unreachable" in problem["detail"]
    assert client.get("/health").status_code == 200


def test_unexpected_errors_are_500_problems_with_a_logged_error_id(sqlite_url, caplog):
    app = create_app(Settings(database_url=sqlite_url))

    def broken() -> None:
        raise RuntimeError("a bug")

    app.add_api_route("/broken", broken)
    with caplog.at_level(logging.ERROR, logger="raildyn.api"):
        response = TestClient(app).get("/broken")
    problem = _problem(response, 500)
    error_id = problem["detail"].split("error id ")[1].split()[0]
    assert any(error_id in r.getMessage() and r.exc_info for r in caplog.records)
    assert "a bug" not in problem["detail"]


def test_access_log_has_one_structured_line_per_request(sqlite_url, caplog):
    client = TestClient(create_app(Settings(database_url=sqlite_url)))
    with caplog.at_level(logging.INFO, logger="raildyn.access"):
        client.get("/health")
        client.get("/analyses/an_nothing")
    import json
    lines = [json.loads(r.getMessage()) for r in caplog.records if r.name == "raildyn.access"]
    assert [(line["path"], line["status"]) for line in lines] == [
        ("/health", 200), ("/analyses/an_nothing", 404)]
    assert all(line["duration_ms"] >= 0 and line["method"] == "GET" for line in lines)


def test_metrics_report_queue_depth_durations_failures_and_workers(sqlite_url):
    db = Database(sqlite_url)
    with db.write_session() as session:
        for _ in range(3):
            jobs.enqueue(session, "noop", max_attempts=3, timeout=10.0)
    claim = jobs.claim(db, "w:1:a", lease_seconds=30, max_deaths=3)
    jobs.complete(db, claim, {"ok": True})
    claim = jobs.claim(db, "w:1:a", lease_seconds=30, max_deaths=3)
    jobs.fail(db, claim, {"type": "solver_error", "message": "x"}, retry=False)
    db.dispose()
    text = TestClient(create_app(Settings(database_url=sqlite_url))).get("/metrics").text
    for line in ('raildyn_jobs{state="queued"} 1.0', 'raildyn_jobs{state="succeeded"} 1.0',
                 'raildyn_jobs{state="failed"} 1.0', 'raildyn_job_failures_total{kind="noop"} 1.0',
                 'raildyn_job_duration_seconds_count{kind="noop"} 1.0', "raildyn_workers 0.0",
                 'raildyn_job_worker_deaths_total{kind="noop"} 0.0'):
        assert line in text, text


def _worker(url: str, runners) -> WorkerProcess:
    tasks = {kind: Task(run) for kind, run in runners.items()}
    return WorkerProcess(Settings(database_url=url, poll_seconds=0.01), tasks)


def _one_job(url: str) -> int:
    db = Database(url)
    with db.write_session() as session:
        job = jobs.enqueue(session, "probe", max_attempts=3, timeout=30.0)
        session.flush()
        job_id = job.id
    db.dispose()
    return job_id


def _job(url: str, job_id: int) -> Job:
    db = Database(url)
    with db.read_session() as session:
        job = session.get(Job, job_id)
    db.dispose()
    return job


def test_completion_is_retried_under_the_same_claim_through_database_blips(sqlite_url,
                                                                           monkeypatch):
    """Hole 4: a blip while storing the result neither kills the worker nor loses it."""
    job_id = _one_job(sqlite_url)
    real, claims = jobs.complete, []

    def flaky(db, claim, result, **kwargs):
        claims.append(claim)
        if len(claims) <= 3:
            raise OperationalError("UPDATE jobs", {}, Exception("server closed the connection"))
        return real(db, claim, result, **kwargs)

    monkeypatch.setattr(jobs, "complete", flaky)
    worker = _worker(sqlite_url, {"probe": lambda claim, db: {"answer": 42}})
    assert worker._run_next()
    job = _job(sqlite_url, job_id)
    assert (job.state, job.result, job.attempt, job.failures) == ("succeeded", {"answer": 42},
                                                                  1, 0)
    assert len(claims) == 4 and all(c is claims[0] for c in claims), "one claim, one token"


def test_expired_leases_are_not_reclaimed_right_after_an_outage(sqlite_url, monkeypatch):
    """An outage longer than the lease expires every running job's lease; a worker back
    first claims queued jobs only for two heartbeats, so that the live holder renews its
    lease instead of being counted dead (the reclaim still happens once it stays away)."""
    job_id = _one_job(sqlite_url)
    db = Database(sqlite_url)
    holder = jobs.claim(db, "w:1:a", lease_seconds=30, max_deaths=3, now=0.0)
    assert holder is not None
    assert jobs.claim(db, "w:2:b", lease_seconds=30, max_deaths=3, now=100.0,
                      reclaim=False) is None
    assert jobs.heartbeat(db, holder, lease_seconds=30, now=101.0).held
    assert jobs.claim(db, "w:2:b", lease_seconds=30, max_deaths=3, now=200.0) is not None
    db.dispose()
    assert _job(sqlite_url, job_id).deaths == 1

    clock = iter(itertools.count(1000.0, 0.5))
    monkeypatch.setattr("app.queue.worker.time.monotonic", lambda: next(clock))
    worker = _worker(sqlite_url, {})
    seen = []
    monkeypatch.setattr(jobs, "claim", lambda *a, reclaim, **k: seen.append(reclaim))
    worker._run_next()
    worker.database.failed(OperationalError("SELECT", {}, Exception("connection refused")))
    worker.database.answered()
    worker._run_next()
    for _ in range(int(4 * worker.settings.heartbeat_seconds)):  # 0.5 s per clock reading
        worker._run_next()
    assert seen[:2] == [True, False] and seen[-1] is True


@pytest.mark.parametrize(("error", "state", "failures", "kind"), [
    (RuntimeError("Failed to converge after 100 iterations."), "failed", 1, "solver_error"),
    (OSError(28, "No space left on device"), "queued", 1, "internal"),
    (OperationalError("SELECT", {}, Exception("connection refused")), "queued", 0, None),
])
def test_deterministic_errors_fail_at_once_and_only_infrastructure_is_retried(
        sqlite_url, error, state, failures, kind):
    """Hole 5: 'Failed to converge' is the job's answer, not a reason to run it three times."""
    job_id = _one_job(sqlite_url)

    def runner(claim, db):
        raise error

    _worker(sqlite_url, {"probe": runner})._run_next()
    job = _job(sqlite_url, job_id)
    assert (job.state, job.failures, job.attempt) == (state, failures, 1)
    assert (job.error or {}).get("type") == kind
    if state == "failed":
        assert "Failed to converge" in job.error["message"]


def test_resume_requeues_failed_chunks_and_keeps_finished_rows(sqlite_url):
    """Hole 6."""
    db = Database(sqlite_url)
    settings = Settings(database_url=sqlite_url, study_chunk_points=2)
    request = StudyRequest.model_validate({"kind": "stability", "base": PRESET, "axes": [
        {"field": "primary.lateral_stiffness", "values": [1e6, 2e6, 3e6, 4e6]}]})
    study = studies.submit(db, settings, request)
    first = jobs.claim(db, "w:1:a", lease_seconds=30, max_deaths=3)
    done = STUDY_TASKS["study_chunk"].run(first, db)
    jobs.complete(db, first, done.result, record=done.record)
    finished = studies.get(db, study.id).results
    second = jobs.claim(db, "w:1:a", lease_seconds=30, max_deaths=3)
    error = {"type": "solver_error", "message": "boom"}
    jobs.fail(db, second, error, retry=False, record=failed_chunk(second, error))
    failed = studies.get(db, study.id)
    assert failed.status == "failed" and [r.error for r in failed.results[2:]] == ["boom"] * 2
    resumed = studies.resume(db, study.id)
    assert studies.get(db, study.id).results == finished  # the error rows went with resume
    db.dispose()
    assert resumed.status == "running" and resumed.progress.failed == 0
    assert [r.index for r in finished] == [0, 1] and all(r.critical_speed for r in finished)
    again = _job(sqlite_url, second.job_id)
    assert (again.state, again.failures, again.error) == ("queued", 0, None)


@pytest.mark.parametrize("token", ["", "   ", "short"])
def test_empty_or_short_tokens_are_refused(token):
    """Hole 7: an empty RAILDYN_API_TOKEN used to turn authentication off silently."""
    with pytest.raises(ValidationError, match="at least 16"):
        Settings(api_token=token)


def _serve(*args: str, env: dict[str, str] | None = None) -> subprocess.CompletedProcess:
    import os
    return subprocess.run([sys.executable, "-m", "app.cli", "serve", "--workers", "0",
                           "--port", "1", *args], cwd=ROOT, capture_output=True, text=True,
                          timeout=60, env={**os.environ, **(env or {})})


def test_serve_refuses_an_empty_token_and_an_open_address_without_one(tmp_path):
    """Hole 7 at start-up: one line and exit status 2, no traceback."""
    url = f"sqlite:///{tmp_path / 'x.db'}"
    empty = _serve("--database-url", url, env={"RAILDYN_API_TOKEN": ""})
    assert empty.returncode == 2 and "RAILDYN_API_TOKEN" in empty.stderr
    open_bind = _serve("--host", "0.0.0.0", "--database-url", url)
    assert open_bind.returncode == 2 and "--allow-unauthenticated" in open_bind.stderr
    for done in (empty, open_bind):
        assert "Traceback" not in done.stderr and len(done.stderr.strip().splitlines()) == 1


class _DeadProcess:
    pid, exitcode = 1234, 1

    def is_alive(self) -> bool:
        return False


def test_workers_that_die_young_are_restarted_with_growing_pauses(monkeypatch):
    """Hole 8: no respawn storm (formerly one new worker every few seconds, forever)."""
    monkeypatch.setattr(supervisor, "start_worker", lambda *_: _DeadProcess())
    slot = supervisor.Slot.start(Settings(), {})
    restarts, now = [], 0.0
    while now < 300:
        slot.check(now)
        if slot.restart_at is None:
            restarts.append(now)
        now += 1.0
    gaps = [b - a for a, b in itertools.pairwise(restarts)]
    assert gaps == sorted(gaps) and gaps[-1] >= supervisor.MAX_RESTART_DELAY_SECONDS
    assert len(restarts) < 12


def test_405_allow_header_lists_every_method_of_the_path(sqlite_url):
    """Starlette named only the first route's method (POST /studies, not GET)."""
    client = TestClient(create_app(Settings(database_url=sqlite_url)))
    for path, allowed in (("/studies", "GET, POST"), ("/analyses/stability", "POST"),
                          ("/analyses/an_x", "GET")):
        response = client.request("OPTIONS", path)
        _problem(response, 405)
        assert response.headers["Allow"] == allowed, path
