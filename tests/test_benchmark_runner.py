"""``python -m benchmarks`` runs every module when one fails and exits 1 at the end (issue 30:
a TimeoutError in benchmarks/nonlinear.py stopped every module after it)."""

import json
import sys
import types

import pytest

from benchmarks import __main__ as runner


def _module(name: str, run) -> None:
    module = types.ModuleType(f"benchmarks.{name}")
    module.run = run
    sys.modules[module.__name__] = module


@pytest.fixture
def fake_modules():
    def fails() -> list[dict]:
        raise TimeoutError("benchmark setup timed out")

    _module("zz_fails", fails)
    _module("zz_runs", lambda: [{"case": "one", "median_s": 0.5, "target_s": 1.0}])
    yield ["zz_fails", "zz_runs"]
    for name in ("zz_fails", "zz_runs"):
        del sys.modules[f"benchmarks.{name}"]


def test_a_failing_module_is_reported_and_the_next_still_runs(fake_modules, capsys):
    assert runner.main(fake_modules) == 1
    rows = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert rows[1]["module"] == "zz_fails" and rows[1]["error"].startswith("TimeoutError")
    assert {"module": "zz_runs", "case": "one", "median_s": 0.5, "target_s": 1.0} in rows
    assert rows[-1]["failed"] == ["zz_fails"] and rows[-1]["modules"] == 2


def test_every_module_passing_exits_zero(fake_modules, capsys):
    assert runner.main(fake_modules[1:]) == 0
    assert json.loads(capsys.readouterr().out.splitlines()[-1])["failed"] == []
