"""The OpenAPI contract integrators generate clients from (issue 28): every error an
operation can answer is declared, bodies that are not JSON are a 400, field paths follow one
convention."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from app.main import create_app
from app.settings import Settings

DOCUMENT = json.loads((Path(__file__).resolve().parents[2] / "openapi" / "openapi.json")
                      .read_text(encoding="utf-8"))
DATABASE_PATHS = ("/analyses", "/studies", "/ready", "/metrics")
OPERATIONS = [(path, method, operation) for path, item in DOCUMENT["paths"].items()
              for method, operation in item.items()]


@pytest.fixture(scope="module")
def client(tmp_path_factory):
    database = tmp_path_factory.mktemp("contract") / "raildyn.db"
    with TestClient(create_app(Settings(database_url=f"sqlite:///{database}"))) as client:
        yield client


@pytest.mark.parametrize("path, method, operation", OPERATIONS,
                         ids=[f"{m} {p}" for p, m, _ in OPERATIONS])
def test_every_operation_declares_its_server_errors(path, method, operation):
    responses = operation["responses"]
    assert "application/problem+json" in responses["500"]["content"]
    if path.startswith(DATABASE_PATHS) or path.startswith("/contact"):
        assert "Retry-After" in responses["503"]["headers"]
    if "requestBody" in operation:
        assert {"400", "408", "413", "422"} <= set(responses)


def test_metrics_is_declared_as_text_only():
    assert list(DOCUMENT["paths"]["/metrics"]["get"]["responses"]["200"]["content"]) == [
        "text/plain"]


def test_a_body_that_is_not_json_is_a_400_naming_line_and_column(client):
    response = client.post("/analyses/stability", content=b'{"preset": "mit-ssr-new",\n'
                                                          b' "options": }',
                           headers={"Content-Type": "application/json"})
    assert response.status_code == 400
    problem = response.json()
    assert "line 2, column 13" in problem["detail"], problem
    assert [e["field"] for e in problem["errors"]] == ["(root)"]


@pytest.mark.parametrize("method, path, body, field", [
    ("post", "/analyses/stability", {"preset": "no-such"}, "preset"),
    ("post", "/analyses/stability", {"preset": "mit-ssr-new", "options": {"n_speeds": 1}},
     "options.n_speeds"),
    ("post", "/studies", {"kind": "stability", "base": {"preset": "no-such"},
                          "axes": [{"field": "wheel_rail.conicity", "values": [0.1]}]},
     "base.preset"),
    ("post", "/contact", {"wheel": "s1002", "rail": "uic60", "amplitude": ["3 mm", "0 mm"]},
     "amplitude.1"),
    ("get", "/analyses?stauts=queued", None, "stauts"),
    ("get", "/analyses?limit=0", None, "limit"),
])
def test_field_paths_are_dotted_paths_from_the_body_root(client, method, path, body, field):
    response = client.request(method, path, json=body)
    assert response.status_code == 422
    assert [e["field"] for e in response.json()["errors"]] == [field]


def _conforms(instance: object, component: str) -> None:
    import jsonschema_rs  # schemathesis's validator

    root = {"$ref": f"#/components/schemas/{component}", "components": DOCUMENT["components"]}
    jsonschema_rs.Draft202012Validator(root).validate(instance)


def test_every_preset_is_sent_as_its_typed_family_spec(client):
    """PresetOut.spec is the vehicle union, one member per family configuration told apart
    by its kind and, within the three-piece family, its truck_frame (the union has no
    single-property discriminator since two configurations share a kind); every field
    required and present, and each preset matches exactly one member's constants."""
    schemas = DOCUMENT["components"]["schemas"]
    members = [schemas[ref["$ref"].rsplit("/", 1)[1]]["properties"]
               for ref in schemas["PresetOut"]["properties"]["spec"]["oneOf"]]
    names = [p["name"] for p in client.get("/presets").json()]
    for name in names:
        preset = client.get(f"/presets/{name}").json()
        _conforms(preset, "PresetOut")
        spec = preset["spec"]
        matching = [m for m in members
                    if all(spec.get(field) == m[field]["const"]
                           for field in ("kind", "truck_frame") if field in m)]
        assert len(matching) == 1, (name, spec["kind"])


def test_request_schemas_leave_defaults_optional_and_responses_require_them():
    schemas = DOCUMENT["components"]["schemas"]
    assert "required" not in schemas["LinearOptions"]
    assert set(schemas["LinearOptionsOut"]["required"]) == set(
        schemas["LinearOptionsOut"]["properties"])
    assert schemas["Problem"]["required"] == ["type", "title", "status", "detail"]
    assert not [name for name in schemas if "-" in name or "Type0" in name]


def test_a_geometry_error_path_leaves_out_the_source_tag(client):
    spec = client.get("/presets/mit-conventional-new").json()["spec"]
    spec["wheel_rail"] |= {"geometry": {"source": "table", "builtin": "nope"},
                           "wheel_profile": None, "rail_profile": None}
    response = client.post("/analyses/stability", json={"spec": spec})
    assert response.status_code == 422
    assert [e["field"] for e in response.json()["errors"]] == ["spec.wheel_rail.geometry"]


def test_plot_name_enums_are_the_plots_each_result_type_draws():
    from typing import get_args

    from app.analyses.schemas import CurvingPlotName, LinearPlotName, NonlinearPlotName
    from app.plots.analysis import PLOTS

    assert {result_type: tuple(plots) for result_type, plots in PLOTS.items()} == {
        "stability.linear": get_args(LinearPlotName),
        "stability.nonlinear": get_args(NonlinearPlotName),
        "curving": get_args(CurvingPlotName)}
