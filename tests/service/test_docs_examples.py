"""Every request example of docs/api.md is accepted by the server, and every problem example
is what the server answers (issue 28: the page had drifted from the API)."""

from __future__ import annotations

import pytest
from fastapi.testclient import TestClient

from app.db.migrations import upgrade
from app.main import create_app
from app.settings import Settings
from tests.service.api_examples import examples

REQUESTS = examples("request")
PROBLEMS = examples("problem")


@pytest.fixture(scope="module")
def client(tmp_path_factory):
    url = f"sqlite:///{tmp_path_factory.mktemp('docs') / 'raildyn.db'}"
    upgrade(url)
    with TestClient(create_app(Settings(database_url=url))) as client:
        yield client


def test_the_page_has_examples_of_every_submission():
    assert {(e.method, e.path) for e in REQUESTS} >= {
        ("POST", "/analyses/stability"), ("POST", "/analyses/curving"), ("POST", "/studies"),
        ("POST", "/contact")}
    assert PROBLEMS


@pytest.mark.parametrize("example", REQUESTS, ids=[e.id for e in REQUESTS])
def test_request_example_is_accepted(client, example):
    response = client.request(example.method, example.path, json=example.body)
    assert response.status_code in (200, 202), response.text


@pytest.mark.parametrize("example", PROBLEMS, ids=[e.id for e in PROBLEMS])
def test_problem_example_is_what_the_server_answers(client, example):
    response = client.request(example.method, example.path, json=example.body)
    assert response.headers["content-type"] == "application/problem+json"
    assert response.json() == example.shown
