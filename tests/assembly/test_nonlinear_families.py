"""Nonlinear hunting of every family through the registry (issue 25): ``solver.nonlinear``'s
entry points dispatch to the family's backend, the command line and the studies run them,
and an assembled family's critical speed says which strategy answered."""

from __future__ import annotations

import json
from dataclasses import replace

import pytest
from typer.testing import CliRunner

from app.cli import cli
from solver import families, nonlinear, presets
from solver.assembly import nonlinear_critical_speed as assembled
from solver.assembly.nonlinear import spec_contact, spec_vehicle
from solver.families import FAMILIES, SpecError, UnsupportedStrategy
from solver.nonlinear import simulation
from solver.nonlinear.options import NonlinearOptions
from solver.studies.evaluate import evaluate
from solver.studies.options import StudyOptions
from tests.registry import changed

SHORT = NonlinearOptions(method="nonlinear", duration=2.0, settle=4.0)
"""A cheap ramp (short runs place the critical speed a little low: only its existence and
bounds are checked here)."""
ASSEMBLED = [c.example_preset for f in FAMILIES.values() for c in f.configurations
             if c.nonlinear is families.ASSEMBLED_HUNTING]


def test_every_family_has_nonlinear_hunting_and_its_backend():
    assert families.supporting("nonlinear-hunting") == list(FAMILIES.values())
    rigid, side_frames = FAMILIES["three-piece-freight"].configurations
    assert rigid.nonlinear is families.WAGON_HUNTING
    assert side_frames.nonlinear is families.ASSEMBLED_HUNTING
    assert sorted(ASSEMBLED) == ["freight-three-piece", "locomotive-4axle",
                                 "mit-conventional-new"]
    assert "yes (assembled: continuation, ramp)" in families.capability_table()
    assert "yes (wagon: continuation, ramp)" in families.capability_table()


@pytest.mark.parametrize("preset", ASSEMBLED)
def test_simulate_runs_the_assembled_model_on_the_spec_s_own_geometry(preset):
    spec = presets.load(preset)
    assert spec_contact(spec).geometry == "table"  # every preset names a profile pair
    run = nonlinear.simulate(spec, speed=30.0, duration=1.0,
                             initial_lateral_displacement=0.002)
    assert list(run.states)[:len(spec_vehicle(spec).model.dofs)] == list(
        spec_vehicle(spec).model.dofs)
    assert run.t[-1] == pytest.approx(1.0) and not run.flange_events


def test_a_spec_without_profiles_runs_on_its_linear_constants():
    spec = presets.load("locomotive-6axle")
    bare = spec.model_copy(update={"wheel_rail": spec.wheel_rail.model_copy(
        update={"wheel_profile": None, "rail_profile": None})})
    assert spec_contact(bare).geometry == "linear"
    vehicle = spec_vehicle(bare)
    assert vehicle.geometry.coefficients.conicity == pytest.approx(
        bare.wheel_rail.conicity)


def test_the_assembled_critical_speed_by_the_ramp():
    """The ramp strategy of the registry's entry point (continuation against it:
    tests/nonlinear/test_assembled_orbits.py)."""
    spec = presets.load("locomotive-6axle")
    asked = nonlinear.critical_speed(spec, SHORT, method="ramp")
    assert asked.method == "ramp" and asked.declined == {}
    linear = asked.linear_critical_speed
    assert linear is not None and asked.critical_speed is not None
    # above the Hopf point the centred state is unstable: hunting persists there
    assert 0.8 * linear < asked.critical_speed < linear + SHORT.tolerance
    assert asked.branch[0].persistent and not asked.branch[-1].persistent
    assert asked.critical_speed == assembled.ramp_critical_speed(
        spec_vehicle(spec), **SHORT.ramp_arguments()).critical_speed


def test_the_assembled_bifurcation_diagram_runs_through_the_registry():
    diagram = nonlinear.bifurcation_diagram(presets.load("locomotive-4axle"), max_points=3)
    assert len(diagram.points) == 3 and diagram.origin == "hopf"
    assert diagram.points[0].speed == pytest.approx(diagram.hopf_speed, rel=0.005)


def test_a_backend_without_continuation_names_the_missing_strategy(monkeypatch):
    ramp_only = replace(families.ASSEMBLED_HUNTING, strategies=frozenset({"ramp"}),
                        bifurcation_diagram=None)
    monkeypatch.setitem(FAMILIES, "locomotive", changed(FAMILIES["locomotive"],
                                                        nonlinear=ramp_only))
    with pytest.raises(UnsupportedStrategy, match=r"continuation.*'locomotive'.*ramp-down"):
        nonlinear.bifurcation_diagram(presets.load("locomotive-4axle"))


def test_the_wagon_s_own_model_refuses_another_family_s_spec():
    with pytest.raises(SpecError, match=r"wagon nonlinear model.*solver\.nonlinear\.simulate"):
        simulation.simulate(presets.load("freight-three-piece"), 20.0, 1.0)


def test_a_nonlinear_study_point_on_an_assembled_family():
    (row,) = evaluate("stability", presets.load("freight-three-piece"),
                      [{"secondary.warp_stiffness": 2e6}],
                      StudyOptions(stability=SHORT))
    assert row["error"] is None
    assert row["critical_speed"] > 5 and row["linear_critical_speed"] > 5


def test_hunting_cli_runs_an_assembled_family():
    runner = CliRunner()
    run = runner.invoke(cli, ["hunting", "locomotive-6axle", "--speed", "30 m/s",
                              "--duration", "5 s"])
    assert run.exit_code == 0, run.output
    assert "30.00 m/s" in run.output and "flange contacts" not in run.output
    found = runner.invoke(cli, ["hunting", "locomotive-6axle", "--critical-speed", "--json",
                                "--method", "ramp"])
    assert found.exit_code == 0, found.output
    result = json.loads(found.output)
    assert result["method"] == "ramp" and result["declined"] == {}
    table = runner.invoke(cli, ["hunting", "locomotive-6axle", "--critical-speed",
                                "--method", "ramp"])
    assert "flange contacts" not in table.output and "limit cycle" in table.output
