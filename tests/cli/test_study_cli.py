"""``raildyn study`` (issue 30): without ``--out`` it writes into a temporary directory it
names, never into the working directory; ``--units imperial`` prints its table."""

from __future__ import annotations

import json
import re
import shutil
from pathlib import Path

from typer.testing import CliRunner

from app.cli import cli

STUDY = {"kind": "stability", "base": {"preset": "mit-conventional-new"},
         "options": {"stability": {"model": "truck6", "n_speeds": 21}},
         "axes": [{"field": "primary.longitudinal_stiffness",
                   "values": ["1.0e5 lbf/ft", "1.35e5 lbf/ft"]}]}


def run(tmp_path: Path, *args: str) -> str:
    study = tmp_path / "study.json"
    study.write_text(json.dumps(STUDY))
    result = CliRunner().invoke(cli, ["study", str(study), *args], env={"COLUMNS": "250"})
    assert result.exit_code == 0, result.output
    return result.output


def test_without_out_the_results_go_to_a_named_temporary_directory(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    output = run(tmp_path, "--units", "imperial")
    named = re.search(r"results in (\S+)", output)
    assert named is not None, output
    directory = Path(named.group(1))
    assert directory.is_absolute() and tmp_path not in directory.parents
    assert (directory / "results.csv").is_file()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["study.json"]
    assert "[mph]" in output and "[lbf/ft]" in output  # the table, in imperial units
    shutil.rmtree(directory)


def test_out_names_the_directory(tmp_path):
    output = run(tmp_path, "--out", str(tmp_path / "here"))
    assert (tmp_path / "here" / "results.csv").is_file() and "[m/s]" in output
