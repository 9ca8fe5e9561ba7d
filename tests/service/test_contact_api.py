"""GET /contact/{wheel}/{rail}: equivalent conicity of built-in pairs in the API."""

import time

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
    ({"wheel": "/etc/passwd", "rail": "uic60"}, "wheel", "unknown built-in wheel"),
    ({"wheel": "s1002", "rail": {"format": "csv", "text": "0,0\n10,1\n5,2\n20,3\n30,4\n"}},
     "rail", "line 3"),
    ({"wheel": "s1002"}, "(root)", "give `wheel` and `rail`"),
    ({"wheel": {"format": "points", "points": [[0, 0], [1, 0.05]]}, "rail": "uic60"},
     "wheel", "at least 4 points"),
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
    pytest.param({"y": "50 mm"}, "forces.y", id="outside-table"),
    pytest.param({"yaw": "0.5 rad"}, "forces.yaw", id="yaw-too-large"),
    pytest.param({"load": "-1 kN"}, "forces.load", id="negative-load"),
    pytest.param({"speed": "2 kg"}, "forces.speed", id="wrong-unit"),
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


S1002_UIC60 = '"wheel": "s1002", "rail": "uic60"'
HOSTILE_LAYOUTS = [
    ('"gauge_depth": 0', "gauge_depth"),
    ('"gauge_depth": -1e-9', "gauge_depth"),
    ('"gauge_depth": "-5 mm"', "gauge_depth"),
    ('"inclination": 1e6', "inclination"),
    ('"inclination": 12.566370614359172', "inclination"),
    ('"inclination": NaN', "inclination"),
    ('"back_to_back": NaN', "back_to_back"),
    ('"back_to_back": Infinity', "back_to_back"),
    ('"back_to_back": "2 m"', "back_to_back"),
    ('"wheel_diameter_difference": -Infinity', "wheel_diameter_difference"),
    ('"wheel_diameter_difference": "0.5 m"', "wheel_diameter_difference"),
    ('"amplitude": [1e-300]', "amplitude.0"),
    ('"amplitude": ["3 mm", NaN]', "amplitude.1"),
    ('"gauge": "１４３５ mm"', "gauge"),
    ('"gauge_depth": "١٤ mm"', "gauge_depth"),
]
"""Bodies that once reached the solver (a 500, numbers for a 1e6 rad rail, or a misleading
422 after a second of computing): raw JSON, as NaN and Infinity are not JSON numbers."""


@pytest.mark.parametrize("extra, field", HOSTILE_LAYOUTS)
def test_hostile_layout_is_refused_at_the_schema(client, extra, field):
    started = time.perf_counter()
    response = client.post("/contact", content=f"{{{S1002_UIC60}, {extra}}}",
                           headers={"Content-Type": "application/json"})
    elapsed = time.perf_counter() - started
    assert response.status_code == 422, response.text
    assert [e["field"] for e in response.json()["errors"]] == [field]
    assert elapsed < 0.2, f"{elapsed:.3f} s: the body reached the solver"


def test_layout_bounds_are_standard_keywords_of_the_property(client):
    schema = client.get("/openapi.json").json()["components"]["schemas"]["ContactRequest"]
    depth = schema["properties"]["gauge_depth"]
    assert depth["exclusiveMinimum"] == 0 and depth["maximum"] == 0.03
    assert {"type": "null"} in depth["anyOf"]
    assert schema["properties"]["inclination"]["maximum"] == 0.1
