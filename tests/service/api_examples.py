"""The request and problem examples of docs/api.md, read from the page itself.

A request example is the ```json block after ``<!-- request: METHOD /path -->``; a problem
example is the block after ``<!-- problem: METHOD /path BODY -->``, the answer to BODY.
tests/service/test_docs_examples.py sends them to the server; tests/service/test_typescript.py
type-checks the request examples against the TypeScript types of the OpenAPI document.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

PAGE = Path(__file__).resolve().parents[2] / "docs" / "api.md"
MARKED = re.compile(r"<!-- (request|problem): (GET|POST) (\S+)(?: ([^\n]*?))? -->\n"
                    r"```json\n(.*?)\n```", re.S)


@dataclass(frozen=True)
class Example:
    kind: str
    """request or problem"""
    method: str
    path: str
    body: Any
    """The request body (problem examples: the body whose answer the block shows)."""
    shown: Any
    """The JSON block (request examples: the body itself)."""
    line: int

    @property
    def id(self) -> str:
        return f"{self.method} {self.path} (docs/api.md:{self.line})"


def examples(kind: str) -> list[Example]:
    text = PAGE.read_text(encoding="utf-8")
    found = []
    for match in MARKED.finditer(text):
        marked, method, path, given, block = match.groups()
        if marked != kind:
            continue
        shown = json.loads(block)
        body = json.loads(given) if given else shown
        found.append(Example(marked, method, path, body, shown,
                             text.count("\n", 0, match.start()) + 1))
    return found
