"""How analyses fail: the error types a job reports are the ones the schema declares."""

from __future__ import annotations

import re
from pathlib import Path
from typing import get_args

import pytest

import solver.nonlinear
from app.analyses import service, tasks
from app.analyses.schemas import JobErrorType, StabilityRequest
from app.db.engine import Database
from app.db.migrations import upgrade
from app.queue import jobs
from app.queue.worker import PermanentJobError
from app.settings import Settings
from solver.spec import SpecError


@pytest.fixture
def db(tmp_path: Path):
    url = f"sqlite:///{tmp_path / 'raildyn.db'}"
    upgrade(url)
    database = Database(url)
    yield database
    database.dispose()


def test_a_spec_the_nonlinear_model_refuses_is_invalid_spec(db, monkeypatch):
    """A cross-field rule that only the wagon's model checks fails the job as invalid_spec
    naming the field, as it does for the linear method (not solver_error)."""
    request = StabilityRequest.model_validate(
        {"preset": "indian-freight-empty", "options": {"method": "nonlinear"}})
    service.submit(db, Settings(database_url="sqlite://"), request)
    claim = jobs.claim(db, "w:1:a", lease_seconds=30, max_deaths=3)
    assert claim is not None

    def refuse(*_args, **_kwargs):
        raise SpecError([("wheel_rail.flange_clearance", "must be positive")])

    monkeypatch.setattr(solver.nonlinear, "critical_speed", refuse)  # run_stability's import
    with pytest.raises(PermanentJobError) as failure:
        tasks.run_stability(claim, db)
    assert failure.value.as_error() == {
        "type": "invalid_spec", "message": "wheel_rail.flange_clearance: must be positive",
        "errors": [{"field": "wheel_rail.flange_clearance", "message": "must be positive"}]}


EMITTED = re.compile(r'PermanentJobError\(\s*"(\w+)"|"type":\s*"(\w+)"|"(internal|solver_error)"')


def test_job_error_type_declares_exactly_the_types_workers_write():
    """Every literal error type in the worker-side sources, against the schema's Literal."""
    root = Path(__file__).resolve().parents[2] / "app"
    sources = [root / "analyses" / "tasks.py", root / "studies" / "tasks.py",
               root / "queue" / "worker.py", root / "queue" / "jobs.py"]
    written = {name for source in sources
               for match in EMITTED.finditer(source.read_text())
               for name in match.groups() if name}
    assert written == set(get_args(JobErrorType))
