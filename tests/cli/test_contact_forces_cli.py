"""``raildyn contact PAIR --forces``: the patch table, JSON and CSV of creep_forces."""

from __future__ import annotations

import csv
import json

import pytest
from typer.testing import CliRunner

from app.cli import cli

FORCES = ["contact", "s1002/uic60", "--forces", "--y", "5mm", "--yaw", "12mrad", "--load",
          "10 kN", "--speed", "2 m/s", "--creep-law", "fastsim"]


def run(*args: str, code: int = 0) -> str:
    result = CliRunner().invoke(cli, list(args), env={"COLUMNS": "250"})
    assert result.exit_code == code, result.output
    return result.output


def test_table_lists_both_wheels_patches_with_units():
    output = run(*FORCES)
    assert "FN [kN]" in output and "u wheel [mm]" in output and "φ [1/m]" in output
    assert "│ left  │ tread" in output and "│ right │ tread" in output
    assert "│ left  │ second-zone" in output
    assert "sums per wheel" in output


def test_json_is_the_solver_result_in_si():
    from solver.contact import creep_forces

    data = json.loads(run(*FORCES, "--json"))
    expected = creep_forces("s1002/uic60", y=0.005, yaw=0.012, normal_load=1e4, speed=2.0,
                            friction=0.3, creep_law="fastsim")
    assert data["patches"][0]["normal_force"] == pytest.approx(
        expected.patches[0].normal_force, rel=1e-12)
    assert data["creep_law"] == "fastsim"


def test_csv_has_one_row_per_patch(tmp_path):
    path = tmp_path / "forces.csv"
    run(*FORCES, "--csv", str(path), "--creep-law", "polach")
    rows = list(csv.DictReader(path.open()))
    assert [(r["wheel"], r["region"]) for r in rows] == [
        ("left", "tread"), ("left", "second-zone"), ("right", "tread")]  # two zones at 5 mm
    assert float(rows[0]["FN [kN]"]) > 10.0


def test_position_outside_the_table_is_a_usage_error():
    assert "outside the contact table" in run(*FORCES[:3], "--y", "50 mm", code=2)
    assert "--yaw" in run(*FORCES[:3], "--yaw", "3 kg", code=2)
