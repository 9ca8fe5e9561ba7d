"""The OpenAPI document as clients read it: FastAPI's, with the conventions of the API applied.

- error responses under ``application/problem+json``;
- a property that is a bare ``$ref`` carries its model's description;
- bounds in the standard keywords (``exclusiveMinimum``, ``minimum``, ``exclusiveMaximum``,
  ``maximum``) at the property level: pydantic writes a constraint it cannot place on a
  custom schema as ``gt``/``ge``/``lt``/``le`` inside the branch of an optional field's
  ``anyOf``, which no generator reads. Numeric keywords constrain only numbers, so lifting
  them beside a ``number | string | null`` union says the same thing.
"""

from __future__ import annotations

from typing import Any

from fastapi import FastAPI
from fastapi.openapi.utils import get_openapi

from app.api import problems

STANDARD_BOUNDS = {"gt": "exclusiveMinimum", "ge": "minimum", "lt": "exclusiveMaximum",
                   "le": "maximum"}
"""pydantic's constraint names -> the JSON Schema keywords."""
BOUND_KEYWORDS = frozenset(STANDARD_BOUNDS.values())


def openapi(app: FastAPI) -> dict[str, Any]:
    """The app's OpenAPI document, built once."""
    if app.openapi_schema is None:
        schema = get_openapi(title=app.title, version=app.version,
                             description=app.description, routes=app.routes)
        for path in schema["paths"].values():
            for operation in path.values():
                _problem_media_type(operation)
        schemas = schema["components"]["schemas"]
        _describe_nested_models(schemas)
        _standard_bounds(schema)
        app.openapi_schema = schema
    return app.openapi_schema


def _problem_media_type(operation: dict[str, Any]) -> None:
    for status, response in operation.get("responses", {}).items():
        content = response.get("content", {})
        if status[0] in "45" and content:
            response["content"] = {problems.MEDIA_TYPE: next(iter(content.values()))}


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
