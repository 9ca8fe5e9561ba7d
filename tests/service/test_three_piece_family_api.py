"""The three-piece family through the service (issue 25): a bad spec gets the errors of its
own configuration; the former kind ``three-piece-freight-car`` (now the side-frame
configuration of ``three-piece-freight``) is read in the new form for one release and
answered with ``Deprecation``/``Sunset``, and analyses and studies stored with it before the
merge still load and run in a worker."""

from __future__ import annotations

from email.utils import parsedate_to_datetime
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from app.analyses import service, tasks
from app.analyses.schemas import StabilityRequest
from app.db.engine import Database
from app.db.migrations import upgrade
from app.db.tables import Analysis
from app.deprecation import DEPRECATED_SINCE, FORMER_KIND_SINCE, SUNSET
from app.main import create_app
from app.queue import jobs
from app.settings import Settings
from app.studies import tasks as study_tasks
from app.studies.tasks import ChunkInputs
from solver import families, presets
from solver.studies.options import StudyOptions

pytestmark = pytest.mark.filterwarnings("ignore::solver.families.DeprecatedKindWarning")

CAR = presets.load("freight-three-piece")
NEW = CAR.model_dump(mode="json")
OLD = {**{k: v for k, v in NEW.items() if k != "truck_frame"},
       "kind": "three-piece-freight-car"}
"""Garg's car as a spec was written before the merge."""
AXES = [{"field": "secondary.warp_stiffness", "values": [2e5, 2e7]}]


@pytest.fixture(scope="module")
def client(tmp_path_factory):
    url = f"sqlite:///{tmp_path_factory.mktemp('former') / 'raildyn.db'}"
    upgrade(url)
    with TestClient(create_app(Settings(database_url=url))) as client:
        yield client


@pytest.mark.parametrize(("truck_frame", "own", "other"), [
    ("side-frames", "spec.side_frame", "spec.rail"), (None, "spec.rail", "spec.side_frame")])
def test_a_bad_spec_gets_the_errors_of_its_own_configuration_only(client, truck_frame, own,
                                                                  other):
    """Chosen by kind and truck_frame (absent: rigid), without the union's tag in the
    field paths."""
    spec = {"kind": "three-piece-freight", **({"truck_frame": truck_frame} if truck_frame
                                              else {})}
    answer = client.post("/analyses/stability", json={"spec": spec})
    assert answer.status_code == 422, answer.text
    fields = [e["field"] for e in answer.json()["errors"]]
    assert own in fields and other not in fields
    assert all(f.startswith("spec.") and "three-piece-freight" not in f for f in fields)


def test_an_unknown_truck_frame_is_refused_with_the_family_s_configurations(client):
    answer = client.post("/analyses/stability", json={
        "spec": {"kind": "three-piece-freight", "truck_frame": "bogie"}})
    assert answer.status_code == 422, answer.text
    (error,) = answer.json()["errors"]
    assert error["field"] == "spec"
    assert "three-piece-freight (three-piece freight car; truck_frame rigid, the default, " \
           "or side-frames)" in error["message"]


@pytest.mark.parametrize(("path", "body"), [
    ("/analyses/stability", lambda spec: {"spec": spec, "options": {"n_speeds": 5}}),
    ("/analyses/curving", lambda spec: {"spec": spec, "options": {"radius": "300 m"}}),
    ("/studies", lambda spec: {"kind": "stability", "base": {"spec": spec}, "axes": AXES}),
], ids=["stability", "curving", "study"])
def test_the_former_kind_is_answered_with_deprecation_and_sunset(client, path, body):
    old = client.post(path, json=body(OLD))
    assert old.status_code == 202, old.text
    assert old.headers["deprecation"] == f"@{int(FORMER_KIND_SINCE.timestamp())}"
    assert parsedate_to_datetime(old.headers["sunset"]) == SUNSET
    assert SUNSET.date() == families.FORMER_KINDS_SUNSET
    new = client.post(path, json=body(NEW))
    assert new.status_code == 202, new.text
    assert "deprecation" not in new.headers and "sunset" not in new.headers
    assert new.json()["options"] == old.json()["options"]


def test_the_former_kind_and_the_flat_form_take_the_earlier_date(client):
    answer = client.post("/analyses/stability", json={"spec": OLD, "n_speeds": 5})
    assert answer.status_code == 202, answer.text
    assert answer.headers["deprecation"] == f"@{int(DEPRECATED_SINCE.timestamp())}"
    assert DEPRECATED_SINCE < FORMER_KIND_SINCE


def test_a_stored_analysis_of_the_former_kind_runs(tmp_path: Path):
    """An analysis queued before the merge keeps its spec as it was stored; the worker
    reads it as the side-frame configuration and runs freight25."""
    url = f"sqlite:///{tmp_path / 'raildyn.db'}"
    upgrade(url)
    db = Database(url)
    try:
        request = StabilityRequest.model_validate(
            {"preset": "freight-three-piece", "options": {"n_speeds": 5}})
        out = service.submit(db, Settings(database_url=url), request)
        with db.write_session() as session:
            session.get(Analysis, out.id).spec = OLD
        claim = jobs.claim(db, "w:1:a", lease_seconds=30, max_deaths=3)
        assert claim is not None
        with pytest.warns(families.DeprecatedKindWarning):
            result = tasks.run_stability(claim, db)
        assert result["model"] == "freight25" and result["critical_speed"] > 5
    finally:
        db.dispose()


def test_a_stored_study_chunk_of_the_former_kind_computes_the_same_points():
    """A study stored before the merge keeps its base spec as it was; its chunks read it
    as the side-frame configuration (``app.studies.tasks.compute_chunk``)."""
    options = StudyOptions().model_dump(mode="json")
    points = [{"secondary.warp_stiffness": 2e5}, {"secondary.warp_stiffness": 2e7}]
    with pytest.warns(families.DeprecatedKindWarning):
        old = study_tasks.compute_chunk(ChunkInputs("stability", OLD, options, points))
    new = study_tasks.compute_chunk(ChunkInputs("stability", NEW, options, points))
    assert old == new and all(row["error"] is None for row in old)
