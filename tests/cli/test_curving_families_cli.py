"""``raildyn curving`` for the assembled families (issue 26): the table, --json, and the
fields they do not take refused naming the field."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from app.cli import cli


def test_six_axle_locomotive_table_and_json():
    table = CliRunner().invoke(cli, ["curving", "locomotive-6axle", "--radius", "300 m"])
    assert table.exit_code == 0, table.output
    assert "R = 300.0 m" in table.output and "front" in table.output
    run = CliRunner().invoke(cli, ["curving", "locomotive-6axle", "--radius", "300 m",
                                   "--json"])
    assert run.exit_code == 0, run.output
    result = json.loads(run.output)
    assert result["family"] == "locomotive"
    assert [len(t["wheelsets"]) for t in result["trucks"]] == [3, 3]


def test_a_field_the_locomotive_does_not_take_is_refused():
    run = CliRunner().invoke(cli, ["curving", "locomotive-4axle", "--radius", "300 m",
                                   "--coupled"])
    assert run.exit_code == 2
    assert "coupled" in run.output and "locomotive" in run.output


def test_the_wagon_curves():
    """The Kanoje wagon through the same path (issue 26): two trucks of two wheelsets, the
    flanging wheel's work positive."""
    run = CliRunner().invoke(cli, ["curving", "indian-freight-empty", "--radius", "300 m",
                                   "--json"])
    assert run.exit_code == 0, run.output
    result = json.loads(run.output)
    assert result["family"] == "three-piece-freight"
    assert [len(t["wheelsets"]) for t in result["trucks"]] == [2, 2]
    assert 0 < result["flanging_wheel_work"] <= result["total_work"]


def test_direction_left():
    """``--direction left`` (issue 26): the mirror image, the right wheel flanging; a value
    other than right or left is refused naming the option."""
    runs = {direction: CliRunner().invoke(cli, ["curving", "locomotive-4axle", "--radius",
                                                "300 m", "--direction", direction, "--json"])
            for direction in ("right", "left")}
    assert all(run.exit_code == 0 for run in runs.values()), runs
    right, left = (json.loads(runs[d].output) for d in ("right", "left"))
    assert (left["direction"], left["outer_side"]) == ("left", "right")
    assert left["flanging_wheel_work"] == pytest.approx(right["flanging_wheel_work"], rel=1e-9)
    assert (left["trucks"][0]["wheelsets"][0]["lateral_excursion"]
            == pytest.approx(-right["trucks"][0]["wheelsets"][0]["lateral_excursion"],
                             rel=1e-9))
    table = CliRunner().invoke(cli, ["curving", "locomotive-4axle", "--radius", "300 m",
                                     "--direction", "left"])
    assert table.exit_code == 0, table.output
    assert "left-hand curve" in table.output
    bad = CliRunner().invoke(cli, ["curving", "locomotive-4axle", "--radius", "300 m",
                                   "--direction", "up"])
    assert bad.exit_code == 2 and "--direction" in bad.output
