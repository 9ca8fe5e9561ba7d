"""The OpenAPI document as clients read it: FastAPI's, with the conventions of the API applied.

- input and output schemas apart: a response schema requires every field the server always
  sends (pydantic's ``json_schema_serialization_defaults_required`` for every model, as
  :class:`ResponseFieldsRequired`), while a request schema leaves defaulted fields optional;
  where the two differ, the request's keeps the model's name and the response's is
  ``<Model>Out`` (FastAPI's ``Model-Input``/``Model-Output`` share one title, which client
  generators turn into two classes of one name);
- a union a response carries (told apart by a ``kind`` or ``type`` every member requires)
  gets an OpenAPI ``discriminator`` with its mapping, so generated clients pick the member by
  its tag instead of by the first one that parses;
- shared types named once (:data:`NAMED`): the enums of units, image formats, model names,
  states, kinds and plot names, and the overrides map, each a component that every use
  refers to, instead of one inline copy per use (which generators turn into
  ``GetStudyCsvUnits``, ``LinearOptionsModelType0`` …);
- security optional (``[{}, {bearer: []}]``): the server asks for the token only when
  ``RAILDYN_API_TOKEN`` is set;
- error responses under ``application/problem+json``; 408 (a body slower than
  ``RAILDYN_MIN_BODY_RATE``) declared on every operation that takes a body;
- a property that is a bare ``$ref`` carries its model's description;
- bounds in the standard keywords (``exclusiveMinimum``, ``minimum``, ``exclusiveMaximum``,
  ``maximum``) at the property level: pydantic writes a constraint it cannot place on a
  custom schema as ``gt``/``ge``/``lt``/``le`` inside the branch of an optional field's
  ``anyOf``, which no generator reads. Numeric keywords constrain only numbers, so lifting
  them beside a ``number | string | null`` union says the same thing.
"""

from __future__ import annotations

import json
from typing import Any, Literal

from fastapi import FastAPI
from fastapi._compat import v2 as fastapi_pydantic
from fastapi.openapi.utils import get_openapi
from pydantic import TypeAdapter
from pydantic_core import core_schema

from app.analyses.schemas import (
    AnalysisKind,
    AnalysisPlotName,
    CurvingPlotName,
    JobErrorType,
    LinearPlotName,
    NonlinearPlotName,
    ResultType,
    Status,
)
from app.api import problems
from app.plots.render import ImageFormat
from app.plots.study import StudyPlotName
from app.plots.units import UnitSystem
from app.studies.schemas import Combine, StudyKind
from app.vehicles import Override
from solver.nonlinear.hunting_kind import HuntingKind
from solver.stability.result import ModelName

STANDARD_BOUNDS = {"gt": "exclusiveMinimum", "ge": "minimum", "lt": "exclusiveMaximum",
                   "le": "maximum"}
"""pydantic's constraint names -> the JSON Schema keywords."""
BOUND_KEYWORDS = frozenset(STANDARD_BOUNDS.values())


NAMED: dict[str, Any] = {
    "UnitSystem": UnitSystem, "ImageFormat": ImageFormat, "ModelName": ModelName,
    "Status": Status, "AnalysisKind": AnalysisKind, "ResultType": ResultType,
    "AnalysisPlotName": AnalysisPlotName, "LinearPlotName": LinearPlotName,
    "NonlinearPlotName": NonlinearPlotName, "CurvingPlotName": CurvingPlotName,
    "StudyKind": StudyKind, "StudyPlotName": StudyPlotName, "Combine": Combine,
    "JobErrorType": JobErrorType, "Overrides": dict[str, Override],
    "HuntingKind": HuntingKind,
    "FlangeContact": Literal["two-point", "single-point"],  # ContactReport.flange_contact
    "TableColumns": dict[str, list[float | None]],  # spec ContactTableInput.columns
}
"""Component name -> the Python type whose inline schemas it replaces."""
ANNOTATIONS = frozenset({"title", "description", "default", "examples"})
"""Keys of an inline schema that stay beside the ``$ref`` that replaces it."""
TAGS = ("kind", "type")
"""Properties that tell the members of a union apart."""


class ResponseFieldsRequired(fastapi_pydantic.GenerateJsonSchema):
    """FastAPI's schema generator with ``json_schema_serialization_defaults_required`` on for
    every model: in a response every field is sent (a field that may be left out says so
    with pydantic's ``exclude_if``), so its schema requires it."""

    def field_is_required(self, field: core_schema.ModelField | core_schema.DataclassField
                          | core_schema.TypedDictField, total: bool) -> bool:
        if self.mode == "serialization":
            return field.get("serialization_exclude_if") is None
        return super().field_is_required(field, total)


def openapi(app: FastAPI) -> dict[str, Any]:
    """The app's OpenAPI document, built once."""
    if app.openapi_schema is None:
        # FastAPI builds its generator by this module-level name and offers no parameter
        # for it; it is restored at once (the document is built once per app)
        default = fastapi_pydantic.GenerateJsonSchema
        fastapi_pydantic.GenerateJsonSchema = ResponseFieldsRequired  # type: ignore[misc]  # swapping a module-level class for one call
        try:
            schema = get_openapi(title=app.title, version=app.version,
                                 description=app.description, routes=app.routes)
        finally:
            fastapi_pydantic.GenerateJsonSchema = default  # type: ignore[misc]  # restoring the module-level class
        for path in schema["paths"].values():
            for operation in path.values():
                _problem_media_type(operation)
                _declare_slow_body(operation)
        _name_split_schemas(schema)
        _name_shared_types(schema)
        _optional_security(schema)
        schemas = schema["components"]["schemas"]
        _describe_nested_models(schemas)
        _standard_bounds(schema)
        _discriminators(schema, schemas)
        app.openapi_schema = schema
    return app.openapi_schema


SPLIT_SUFFIXES = {"-Input": "", "-Output": "Out"}
"""FastAPI's suffixes of a model's request and response schemas -> ours."""


def _name_split_schemas(document: dict[str, Any]) -> None:
    """``LinearOptions-Input`` -> ``LinearOptions``, ``LinearOptions-Output`` ->
    ``LinearOptionsOut``: names, titles and every ``$ref`` (in place)."""
    schemas = document["components"]["schemas"]
    renames = {}
    for name in list(schemas):
        for suffix, ours in SPLIT_SUFFIXES.items():
            if name.endswith(suffix):
                renames[name] = name.removesuffix(suffix) + ours
    for old, new in renames.items():
        schemas[new] = schemas.pop(old)
        schemas[new]["title"] = new
    prefix = "#/components/schemas/"
    refs = {prefix + old: prefix + new for old, new in renames.items()}
    _rewrite_refs(document, refs)
    document["components"]["schemas"] = dict(sorted(schemas.items()))


def _name_shared_types(document: dict[str, Any]) -> None:
    """Every inline schema equal to one of :data:`NAMED` (annotations aside) becomes a
    ``$ref`` to a component of that name (in place)."""
    named = {name: TypeAdapter(kind).json_schema() for name, kind in NAMED.items()}
    refs = {_key(schema): name for name, schema in named.items()}
    _replace_inline(document["paths"], refs)
    _replace_inline(document["components"]["schemas"], refs)
    document["components"]["schemas"].update(named)
    document["components"]["schemas"] = dict(sorted(document["components"]["schemas"].items()))


def _key(schema: dict[str, Any]) -> str:
    return json.dumps({k: v for k, v in schema.items() if k not in ANNOTATIONS},
                      sort_keys=True)


def _replace_inline(node: Any, refs: dict[str, str]) -> None:
    items = enumerate(node) if isinstance(node, list) else (
        node.items() if isinstance(node, dict) else ())
    for key, value in list(items):
        if isinstance(value, dict) and ("enum" in value or "additionalProperties" in value):
            name = refs.get(_key(value))
            if name is not None:
                node[key] = {"$ref": f"#/components/schemas/{name}",
                             **{k: v for k, v in value.items() if k in ANNOTATIONS}}
                continue
        _replace_inline(value, refs)


def _optional_security(document: dict[str, Any]) -> None:
    """``security: [{}, {bearer: []}]`` on every operation that declares the bearer."""
    for item in document["paths"].values():
        for operation in item.values():
            security = operation.get("security")
            if security and {} not in security:
                operation["security"] = [{}, *security]


def _rewrite_refs(node: Any, refs: dict[str, str]) -> None:
    if isinstance(node, list):
        for item in node:
            _rewrite_refs(item, refs)
    elif isinstance(node, dict):
        for key, value in node.items():
            if isinstance(value, str) and value in refs and key in ("$ref", "mapping"):
                node[key] = refs[value]
            elif key == "mapping" and isinstance(value, dict):
                node[key] = {tag: refs.get(ref, ref) for tag, ref in value.items()}
            else:
                _rewrite_refs(value, refs)


def _problem_media_type(operation: dict[str, Any]) -> None:
    for status, response in operation.get("responses", {}).items():
        content = response.get("content", {})
        if status[0] in "45" and content:
            response["content"] = {problems.MEDIA_TYPE: next(iter(content.values()))}


def _declare_slow_body(operation: dict[str, Any]) -> None:
    """408 on every operation that takes a body (app.api.slow_body answers it to any
    request, but only a body can arrive too slowly), in status order."""
    if "requestBody" in operation:
        operation["responses"] = dict(sorted({**operation["responses"], "408": {
            "description": problems.DESCRIPTIONS[408],
            "content": {problems.MEDIA_TYPE: {
                "schema": {"$ref": "#/components/schemas/Problem"}}},
        }}.items()))


def _describe_nested_models(schemas: dict[str, Any]) -> None:
    """A property that is a bare ``$ref`` to a model gets that model's description."""
    for model in schemas.values():
        for prop in model.get("properties", {}).values():
            ref = prop.get("$ref", "")
            if ref and "description" not in prop:
                target = schemas.get(ref.rsplit("/", 1)[-1], {})
                if "description" in target:
                    prop["description"] = target["description"]


def _standard_bounds(node: Any) -> None:
    """Rename pydantic's bound keys and lift bounds out of an optional field's branch,
    everywhere in ``node`` (in place)."""
    if isinstance(node, list):
        for item in node:
            _standard_bounds(item)
        return
    if not isinstance(node, dict):
        return
    for item in node.values():
        _standard_bounds(item)
    for old, new in STANDARD_BOUNDS.items():
        if old in node and isinstance(node[old], (int, float)) and new not in node:
            node[new] = node.pop(old)
    _lift_optional_branch(node)


def _lift_optional_branch(node: dict[str, Any]) -> None:
    """``{anyOf: [{anyOf: [number, string], maximum: …}, null]}`` ->
    ``{anyOf: [number, string, null], maximum: …}``."""
    branches = node.get("anyOf")
    if not isinstance(branches, list) or {"type": "null"} not in branches:
        return
    inner = [b for b in branches if b != {"type": "null"}]
    if len(inner) != 1 or set(inner[0]) - BOUND_KEYWORDS - {"anyOf", "x-unit",
                                                             "description"}:
        return
    (branch,) = inner
    if "anyOf" not in branch or not BOUND_KEYWORDS & set(branch):
        return
    node["anyOf"] = [*branch["anyOf"], {"type": "null"}]
    for key, value in branch.items():
        if key != "anyOf":
            node.setdefault(key, value)


def _discriminators(node: Any, schemas: dict[str, Any]) -> None:
    """Add ``discriminator`` to every ``oneOf``/``anyOf`` of ``$ref`` members that all
    require one tag property with a constant value (in place)."""
    if isinstance(node, list):
        for item in node:
            _discriminators(item, schemas)
        return
    if not isinstance(node, dict):
        return
    for item in node.values():
        _discriminators(item, schemas)
    for union in ("oneOf", "anyOf"):
        members = [m for m in node.get(union, []) if m != {"type": "null"}]
        if "discriminator" in node or len(members) < 2 or not all("$ref" in m for m in members):
            continue
        for tag in TAGS:
            mapping = _tag_mapping(members, tag, schemas)
            if mapping is not None:
                node["discriminator"] = {"propertyName": tag, "mapping": mapping}
                break


def _tag_mapping(members: list[dict[str, Any]], tag: str,
                 schemas: dict[str, Any]) -> dict[str, str] | None:
    mapping = {}
    for member in members:
        target = schemas.get(member["$ref"].rsplit("/", 1)[-1], {})
        value = target.get("properties", {}).get(tag, {}).get("const")
        if value is None or tag not in target.get("required", []) or value in mapping:
            return None
        mapping[value] = member["$ref"]
    return mapping
