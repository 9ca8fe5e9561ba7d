"""The Python entry points take the options objects the service stores (issue 25), and a
cell a family cannot run is the registry's error, not an AttributeError from deep inside."""

from __future__ import annotations

import importlib
import inspect

import pytest

from solver import nonlinear, presets, stability
from solver.families import FAMILIES, UnsupportedAnalysis
from solver.nonlinear.options import DEFAULT_OPTIONS, NonlinearOptions
from solver.stability.options import LinearOptions
from tests.registry import changed

CRITICAL_SPEED = importlib.import_module("solver.nonlinear.critical_speed")


def test_analyze_takes_the_stored_options():
    spec = presets.load("mit-ssr-new")
    options = LinearOptions(model="vehicle15", speed_max="200 mph", n_speeds=31)
    by_options = stability.analyze(spec, options)
    by_keywords = stability.analyze(spec, model="vehicle15", grid=options.grid())
    assert by_options.model_dump(mode="json") == by_keywords.model_dump(mode="json")
    assert by_options.speed_max == pytest.approx(200 * 0.44704)
    assert stability.analyze(spec).model_dump() == stability.analyze(
        spec, LinearOptions()).model_dump()
    with pytest.raises(TypeError, match="not both"):
        stability.analyze(spec, options, model="truck6")


def test_a_linear_model_of_another_family_names_both():
    with pytest.raises(ValueError, match=r"'freight25'.*'locomotive'.*loco17"):
        stability.analyze(presets.load("locomotive-4axle"), LinearOptions(model="freight25"))


@pytest.mark.parametrize("call", [
    lambda spec: nonlinear.simulate(spec, speed=20.0, duration=1.0),
    lambda spec: nonlinear.critical_speed(spec),
    lambda spec: nonlinear.bifurcation_diagram(spec),
], ids=["simulate", "critical_speed", "bifurcation_diagram"])
def test_nonlinear_hunting_of_a_family_without_it_is_the_registry_s_error(call, monkeypatch):
    """Was ``AttributeError: 'WheelRail' object has no attribute 'two_zone_profile'``
    (every family has nonlinear hunting now: the generic truck's is taken away here)."""
    truck = FAMILIES["generic-truck"]
    monkeypatch.setitem(FAMILIES, "generic-truck", changed(
        truck, analyses=truck.analyses - {"nonlinear-hunting"}, nonlinear=None))
    with pytest.raises(UnsupportedAnalysis, match=r"MIT generic truck.*indian-freight-empty"):
        call(presets.load("mit-conventional-new"))


def test_critical_speed_runs_the_options_it_is_given(monkeypatch):
    """The stored options reach the ramp-down unchanged, and its defaults are the options'."""
    seen: dict[str, object] = {}

    def ramp(spec, **options):
        seen.update(options)
        return "ramp result"

    monkeypatch.setattr(CRITICAL_SPEED, "ramp_critical_speed", ramp)
    wagon = presets.load("indian-freight-empty")
    options = NonlinearOptions(method="nonlinear", nonlinear_method="ramp", speed_step=1.5,
                               duration="4 s", speed_start=48.0)
    assert nonlinear.critical_speed(wagon, options) == "ramp result"
    assert seen == options.ramp_arguments()
    assert seen["duration"] == 4.0 and seen["speed_start"] == 48.0
    seen.clear()
    nonlinear.critical_speed(wagon, method="ramp")
    assert seen == DEFAULT_OPTIONS.ramp_arguments()


def test_the_ramp_s_defaults_are_the_options_defaults():
    defaults = {name: p.default for name, p in inspect.signature(
        CRITICAL_SPEED.ramp_critical_speed).parameters.items()
        if name in DEFAULT_OPTIONS.ramp_arguments()}
    assert defaults == DEFAULT_OPTIONS.ramp_arguments()


def test_a_strategy_that_does_not_answer_says_why(monkeypatch):
    """The continuation's ValueError (no Hopf point) and the ramp's missing start speed are
    reasons in the result, not a bare null that reads like 'stable'."""
    wagon = presets.load("indian-freight-empty")

    def no_hopf(*_args, **_kwargs):
        raise ValueError("no Hopf point below 100 m/s: no hunting branch to follow")

    monkeypatch.setattr(CRITICAL_SPEED, "bifurcation_diagram", no_hopf)
    result = nonlinear.critical_speed(wagon)
    assert result.critical_speed is None
    assert result.declined == {"hopf-continuation": "no Hopf point below 100 m/s: no "
                                                    "hunting branch to follow"}
    monkeypatch.setattr(CRITICAL_SPEED, "linear_critical_speed",
                        lambda spec: stability.StabilityResult.model_construct(
                            critical_speed=None))
    ramp = nonlinear.critical_speed(wagon, method="ramp")
    assert ramp.critical_speed is None and "no speed to start" in ramp.declined["ramp"]
    assert ramp.model_dump(mode="json")["declined"] == ramp.declined


def test_the_command_line_prints_why_a_strategy_did_not_answer(monkeypatch):
    from typer.testing import CliRunner

    from app.cli import cli

    found = nonlinear.NonlinearCriticalSpeed(
        critical_speed=None, linear_critical_speed=None, method="continuation",
        declined={"hopf-continuation": "no Hopf point below 100 m/s"})
    monkeypatch.setattr(nonlinear, "critical_speed", lambda spec, method: found)
    result = CliRunner().invoke(cli, ["hunting", "indian-freight-empty", "--critical-speed"],
                                env={"COLUMNS": "250"})
    assert result.exit_code == 0, result.output
    assert "hopf-continuation did not answer: no Hopf point below 100 m/s" in result.output
