"""Curving of the assembled families over HTTP (issue 26): a locomotive, Garg's freight car
and the Kanoje wagon through the real server and its worker, the fields they do not take
refused with a 422."""

from __future__ import annotations

import pytest

from tests.service.harness import wait_until

pytestmark = pytest.mark.timeout(240)


def _finished(live_server, response) -> dict:
    assert response.status_code == 202, response.text
    done: dict = wait_until(
        lambda: (b := live_server.client.get(response.headers["location"]).json())
        ["status"] in ("succeeded", "failed") and b, 180, "the curving job")
    assert done["status"] == "succeeded", done["error"]
    return done


@pytest.mark.parametrize(("preset", "kind", "wheelsets"), [
    ("locomotive-6axle", "locomotive", 3), ("freight-three-piece", "three-piece-freight", 2),
    ("indian-freight-empty", "three-piece-freight", 2)])
def test_assembled_family_curves_through_the_service(live_server, preset, kind, wheelsets):
    response = live_server.client.post("/analyses/curving", json={
        "preset": preset, "options": {"radius": "300 m", "cant_deficiency": "75 mm"}})
    result = _finished(live_server, response)["result"]
    assert result["type"] == "curving" and result["family"] == kind
    front = result["trucks"][0]
    assert len(front["wheelsets"]) == wheelsets and len(front["wheels"]) == 2 * wheelsets
    assert 0 < result["flanging_wheel_work"] <= result["total_work"]
    assert front["wheels"][0]["l_over_v"] > 0
    lead = front["wheelsets"][0]["angle_of_attack"]
    if preset == "indian-freight-empty":
        # the wagon's soft primary yaw steers its wheelsets: the lead is near radial
        # (docs/validation.md, "Curving of the assembled vehicle model"), well below b/R
        assert abs(lead) < 1e-3
    else:
        assert lead > 0
    assert front["secondary_yaw_torque"] is None


def test_fields_the_assembled_solver_does_not_take_are_a_422(live_server):
    response = live_server.client.post("/analyses/curving", json={
        "preset": "freight-three-piece",
        "options": {"radius": 300, "drive_torque": "5 kN*m", "coupled": True}})
    assert response.status_code == 422, response.text
    fields = {e["field"] for e in response.json()["errors"]}
    assert fields == {"options.drive_torque", "options.coupled"}


def test_a_locomotive_study_with_a_field_it_does_not_take_is_a_422(live_server):
    response = live_server.client.post("/studies", json={
        "kind": "curving", "base": {"preset": "locomotive-6axle"},
        "options": {"curving": {"radius": 300, "coupled": True}},
        "axes": [{"field": "curve.radius", "values": ["300 m", "600 m"]}]})
    assert response.status_code == 422, response.text
    assert [e["field"] for e in response.json()["errors"]] == ["options.curving.coupled"]
