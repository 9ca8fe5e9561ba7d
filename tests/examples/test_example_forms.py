"""Every study file in examples/ is on the current (nested) request form (issue 30)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from app.studies.schemas import StudyRequest

EXAMPLES = sorted((Path(__file__).resolve().parents[2] / "examples").glob("*.json"))


@pytest.mark.parametrize("path", EXAMPLES, ids=[p.stem for p in EXAMPLES])
def test_example_is_on_the_nested_form(path):
    assert not StudyRequest.model_validate(json.loads(path.read_text())).flat_form
