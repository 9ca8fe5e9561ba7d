"""GET /contact/{wheel}/{rail}: equivalent conicity of built-in pairs in the API."""

import pytest
from fastapi.testclient import TestClient

from app.main import create_app
from app.settings import Settings


@pytest.fixture(scope="module")
def client(tmp_path_factory):
    database = tmp_path_factory.mktemp("contact") / "raildyn.db"
    return TestClient(create_app(Settings(database_url=f"sqlite:///{database}")))


def test_s1002_uic60_conicity_at_3_mm(client):
    response = client.get("/contact/s1002/uic60", params={"amplitude": "3 mm"})
    assert response.status_code == 200
    (value,) = response.json()["equivalent_conicity"]
    assert value["amplitude"] == pytest.approx(0.003)
    assert 0.15 < value["value"] < 0.2


def test_unknown_profile_is_404(client):
    response = client.get("/contact/no-such-wheel/uic60")
    assert response.status_code == 404
    assert "no-such-wheel" in response.json()["detail"]


def test_bad_amplitude_is_422(client):
    assert client.get("/contact/s1002/uic60", params={"amplitude": "3 kg"}).status_code == 422
    assert client.get("/contact/s1002/uic60", params={"gauge": "1 m"}).status_code == 422


def _benchmark_file(name: str) -> str:
    from solver.contact import library
    return open(library._data_file(name)).read()


def test_post_with_uploaded_profile_files_answers_the_get_report(client):
    """The SIMPACK files of the built-in pair, uploaded as text: the same conicity as
    GET /contact/s1002/uic60 (the file rail is already inclined, the file default)."""
    body = {"wheel": {"format": "simpack", "text": _benchmark_file("MBench_S1002_v3.prw")},
            "rail": {"format": "simpack", "text": _benchmark_file("MBench_UIC60_v3.prr")},
            "amplitude": ["3 mm", 0.004]}
    posted = client.post("/contact", json=body)
    assert posted.status_code == 200, posted.json()
    got = client.get("/contact/s1002/uic60", params={"amplitude": ["3 mm", "4 mm"]}).json()
    for a, b in zip(posted.json()["equivalent_conicity"], got["equivalent_conicity"], strict=True):
        assert a["value"] == pytest.approx(b["value"], rel=1e-6)
    assert posted.json()["conicity_method"] == "en15302"


def test_post_with_built_in_names_and_a_diameter_difference(client):
    response = client.post("/contact", json={"wheel": "s1002", "rail": "uic60",
                                             "wheel_diameter_difference": "1 mm",
                                             "amplitude": ["3 mm"]})
    assert response.status_code == 200
    data = response.json()
    assert data["wheel_right"] == "s1002" and data["equilibrium_offset"] < -1e-4


def test_post_with_a_delta_r_table(client):
    points = [[y, 0.3 * y + 0.2] for y in range(-8, 9)]
    response = client.post("/contact", json={"delta_r": {"points": points},
                                             "amplitude": ["3 mm"]})
    assert response.status_code == 200
    data = response.json()
    assert data["source"] == "delta_r" and data["centred"] is None
    assert data["equivalent_conicity"][0]["value"] == pytest.approx(0.15, rel=1e-9)
    too_far = client.post("/contact", json={"delta_r": {"points": points},
                                            "amplitude": ["9 mm"]})
    assert too_far.status_code == 422 and "up to 7.333 mm" in too_far.json()["detail"]


@pytest.mark.parametrize("body, field, text", [
    ({"wheel": "/etc/passwd", "rail": "uic60"}, "body.wheel", "unknown built-in wheel"),
    ({"wheel": "s1002", "rail": {"format": "csv", "text": "0,0\n10,1\n5,2\n20,3\n30,4\n"}},
     "body.rail", "line 3"),
    ({"wheel": "s1002"}, "(root)", "give `wheel` and `rail`"),
    ({"wheel": {"format": "points", "points": [[0, 0], [1, 0.05]]}, "rail": "uic60"},
     "body.wheel", "at least 4 points"),
])
def test_post_names_the_bad_field(client, body, field, text):
    response = client.post("/contact", json=body)
    assert response.status_code == 422
    errors = response.json()["errors"]
    assert errors[0]["field"] == field and text in errors[0]["message"], errors


def test_post_refuses_an_oversized_profile_text(client):
    from app.contact.endpoints import MAX_PROFILE_CHARACTERS
    body = {"wheel": {"format": "csv", "text": "0,0\n" * (MAX_PROFILE_CHARACTERS // 4 + 1)},
            "rail": "uic60"}
    response = client.post("/contact", json=body)
    assert response.status_code == 422
    assert response.json()["errors"][0]["field"].startswith("wheel")


def test_post_with_forces_answers_the_patches_at_that_position(client):
    """The forces block (issue 27): creep_forces of the pair at y = 5 mm, yaw 12 mrad."""
    body = {"wheel": "s1002", "rail": "uic60", "amplitude": ["3 mm"],
            "forces": {"y": "5 mm", "yaw": "12 mrad", "load": "10 kN", "speed": "2 m/s",
                       "creep_law": "fastsim"}}
    response = client.post("/contact", json=body)
    assert response.status_code == 200, response.json()
    forces = response.json()["forces"]
    assert forces["y"] == pytest.approx(0.005) and forces["yaw"] == pytest.approx(0.012)
    assert {p["side"] for p in forces["patches"]} == {"left", "right"}
    for p in forces["patches"]:
        assert p["normal_force"] > 0 and p["semi_axis_longitudinal"] > 0
    assert client.post("/contact", json={"wheel": "s1002", "rail": "uic60"}).json()[
        "forces"] is None


@pytest.mark.parametrize("forces, field", [
    pytest.param({"y": "50 mm"}, "body.forces.y", id="outside-table"),
    pytest.param({"yaw": "0.5 rad"}, "body.forces.yaw", id="yaw-too-large"),
    pytest.param({"load": "-1 kN"}, "body.forces.load", id="negative-load"),
    pytest.param({"speed": "2 kg"}, "body.forces.speed", id="wrong-unit"),
])
def test_bad_forces_block_is_422_naming_the_field(client, forces, field):
    response = client.post("/contact", json={"wheel": "s1002", "rail": "uic60",
                                             "forces": forces})
    assert response.status_code == 422
    assert field in str(response.json())


def test_forces_with_a_delta_r_table_is_422(client):
    response = client.post("/contact", json={"delta_r": {"points": [[-1, -0.1], [1, 0.1]]},
                                             "forces": {}})
    assert response.status_code == 422
