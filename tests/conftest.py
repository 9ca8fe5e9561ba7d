"""Suite-wide hooks: the expected failures summarised one line each.

``addopts`` (pyproject.toml) asks for failures, errors and skips in pytest's short summary
(``-rfEs``) but not for xfails, whose reasons are paragraphs (a known miss of a published
figure with its explanation); this hook lists them instead, each cut to the terminal width.
The full reason stays in the test (``pytest.mark.xfail(reason=...)``) and in ``-rx``.
"""

from __future__ import annotations

import pytest


def _fit(line: str, width: int) -> str:
    """``line`` on one line, cut to ``width`` characters with an ellipsis."""
    line = " ".join(line.split())
    return line if len(line) <= width else line[: width - 1] + "…"


MIN_WIDTH = 120
"""Characters per line at least (CI's output has no terminal, whose width pytest takes as 80)."""


def pytest_terminal_summary(terminalreporter: pytest.TerminalReporter) -> None:
    xfailed = terminalreporter.stats.get("xfailed", [])
    if not xfailed:
        return
    width = max(terminalreporter._tw.fullwidth, MIN_WIDTH)
    terminalreporter.write_sep("-", f"{len(xfailed)} xfailed (known misses, reasons in -rx)")
    for report in xfailed:
        name = report.nodeid.rsplit("/", 1)[-1]  # file::test[case], without the directories
        terminalreporter.write_line(_fit(f"XFAIL {name} - {report.wasxfail}", width))
