"""Cant heights and tangent track over HTTP give what the CLI gives (issue 30)."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from app.cli import cli
from tests.curving.test_track_inputs import INCH, RADIAL_MISALIGNMENT
from tests.service.harness import wait_until

pytestmark = pytest.mark.timeout(240)


def _http(live_server, options: dict) -> dict:
    response = live_server.client.post("/analyses/curving", json={
        "preset": "mit-ssr-new-loaded", "options": options})
    assert response.status_code == 202, response.text
    done = wait_until(
        lambda: (b := live_server.client.get(response.headers["location"]).json())
        ["status"] in ("succeeded", "failed") and b, 180, "the curving job")
    assert done["status"] == "succeeded", done["error"]
    result: dict = done["result"]
    return result


def _cli(*args: str) -> dict:
    run = CliRunner().invoke(cli, ["curving", "mit-ssr-new-loaded", *args, "--json"])
    assert run.exit_code == 0, run.output
    result: dict = json.loads(run.output)
    return result


def test_cant_deficiency_as_a_height_over_http_equals_the_cli(live_server):
    http = _http(live_server, {"degree_of_curve": 3, "cant_deficiency": "3 in",
                               "superelevation": "2 in"})
    cli_result = _cli("--degree-of-curve", "3", "--cant-deficiency", "3 in",
                      "--superelevation", "2 in")
    assert http["cant_deficiency"] == pytest.approx(cli_result["cant_deficiency"], rel=1e-12)
    assert http["flanging_wheel_work"] == pytest.approx(cli_result["flanging_wheel_work"],
                                                        rel=1e-6)


def test_table_4_7_tangent_track_case_runs_over_http(live_server):
    """The radial-misalignment tangent-track case (tests/curving/test_track_inputs.py)."""
    http = _http(live_server, {"radius": None, "speed": "20 m/s",
                               "misalignment": RADIAL_MISALIGNMENT})
    assert http["radius"] is None and http["degree_of_curve"] == 0
    lead = http["trucks"][0]["wheelsets"][0]["lateral_excursion"] / INCH
    assert lead == pytest.approx(0.310, rel=0.03)


def test_a_left_hand_curve_over_http_equals_the_cli(live_server):
    """``direction: left`` (issue 26): the stored options keep it, the result says the
    right wheels are outer, and it is the CLI's ``--direction left``."""
    http = _http(live_server, {"degree_of_curve": 5, "direction": "left",
                               "cant_deficiency": "2 in"})
    cli_result = _cli("--degree-of-curve", "5", "--direction", "left",
                      "--cant-deficiency", "2 in")
    assert (http["direction"], http["outer_side"]) == ("left", "right")
    assert http["trucks"][0]["wheelsets"][0]["lateral_excursion"] < 0
    assert http["flanging_wheel_work"] == pytest.approx(cli_result["flanging_wheel_work"],
                                                        rel=1e-6)


def test_a_bad_direction_is_a_422_naming_the_field(live_server):
    response = live_server.client.post("/analyses/curving", json={
        "preset": "mit-ssr-new-loaded", "options": {"degree_of_curve": 5, "direction": "up"}})
    assert response.status_code == 422, response.text
    assert [e["field"] for e in response.json()["errors"]] == ["options.direction"]
