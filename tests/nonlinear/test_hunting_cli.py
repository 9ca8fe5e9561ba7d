"""``raildyn hunting`` end to end (typer runner)."""

import json
import re

import pytest
from typer.testing import CliRunner

import solver.nonlinear
from app.cli import cli
from solver.families import FAMILIES
from solver.nonlinear import BifurcationDiagram, BranchPoint, NonlinearCriticalSpeed
from tests.registry import changed


def test_hunting_json_and_plot(tmp_path):
    figure = tmp_path / "run.png"
    result = CliRunner().invoke(cli, ["hunting", "indian-freight-empty", "--speed", "72 km/h",
                                      "--duration", "2 s", "--json", "--plot", str(figure)])
    assert result.exit_code == 0, result.output
    summary = json.loads(result.output)
    assert summary["speed"] == 20.0 and summary["duration"] == 2.0
    assert summary["limit_cycle"]["persistent"] is False
    assert figure.stat().st_size > 0


def test_hunting_rejects_a_family_without_nonlinear_hunting(monkeypatch):
    """Every family has nonlinear hunting: the generic truck's is taken away here."""
    truck = FAMILIES["generic-truck"]
    monkeypatch.setitem(FAMILIES, "generic-truck", changed(
        truck, analyses=truck.analyses - {"nonlinear-hunting"}, nonlinear=None))
    result = CliRunner().invoke(cli, ["hunting", "mit-conventional-new"])
    assert result.exit_code != 0
    words = " ".join(re.sub("[│╭╮╰╯─]", " ", result.output).split())
    assert "not available for the MIT generic truck family" in words
    assert "e.g. preset indian-freight-empty" in words


def test_bifurcation_plot_marks_hopf_and_folds(tmp_path):
    """The diagram figure: stable solid, unstable dashed, Hopf and fold markers."""
    from app.plots.bifurcation import bifurcation_figure
    from solver.nonlinear.continuation import BifurcationDiagram, Fold, OrbitPoint

    def point(speed, amplitude, stable):
        return OrbitPoint(speed=speed, period=0.3, amplitude=amplitude,
                          amplitudes={"wheelset1": amplitude}, stable=stable,
                          largest_multiplier=0.9 if stable else 1.1, multipliers=None,
                          trivial_multiplier_error=1e-6, residual=1e-6, flange_onsets=0,
                          arclength=0.0)

    diagram = BifurcationDiagram(
        hopf_speed=44.0, hopf_frequency=3.7,
        points=[point(43.0, 0.004, False), point(40.0, 0.008, False), point(42.0, 0.0082, True)],
        folds=[Fold(speed=39.9, amplitude=0.0081, stable_side=True)], grazing=[],
        critical_speed=39.9, fold_speed=39.9, stopped="test", full_jacobians=0)
    figure = bifurcation_figure(diagram)
    lines = figure.axes[0].get_lines()
    assert {line.get_linestyle() for line in lines} >= {"-", "--"}
    labels = [text.get_text() for text in figure.axes[0].get_legend().get_texts()]
    assert any("Hopf" in label for label in labels)
    assert any("stable from 39.90" in label for label in labels)
    figure.savefig(tmp_path / "diagram.png")


def test_hunting_time_history_exports(tmp_path):
    files = {units: tmp_path / f"{units}.csv" for units in ("si", "imperial")}
    outputs = {}
    for units, path in files.items():
        result = CliRunner().invoke(cli, ["hunting", "indian-freight-empty", "--speed", "20 m/s",
                                          "--duration", "0.5 s", "--units", units,
                                          "--csv", str(path), "--json"])
        assert result.exit_code == 0, result.output
        outputs[units] = json.loads(result.output)
    history = outputs["si"]["history"]
    assert len(history["t"]) == len(history["wheelset1.lateral"]) > 10
    si_rows = [line.split(",") for line in files["si"].read_text().splitlines()]
    imperial_rows = [line.split(",") for line in files["imperial"].read_text().splitlines()]
    assert si_rows[0][:2] == ["t [s]", "wheelset1.lateral [m]"]
    assert imperial_rows[0][:2] == ["t [s]", "wheelset1.lateral [in]"]
    assert len(si_rows) == len(history["t"]) + 1
    for si, imperial in zip(si_rows[1:], imperial_rows[1:]):
        assert float(imperial[1]) * 0.0254 == pytest.approx(float(si[1]), rel=1e-12, abs=1e-15)


def test_hunting_rejects_an_unknown_critical_speed_method():
    result = CliRunner().invoke(cli, ["hunting", "indian-freight-empty", "--critical-speed",
                                      "--method", "guess"])
    assert result.exit_code != 0
    assert "continuation" in result.output


@pytest.mark.slow
def test_hunting_bifurcation_follows_the_orbits_over_the_given_range(tmp_path):
    """--bifurcation runs the continuation (the options were once parsed and ignored)."""
    figure = tmp_path / "diagram.png"
    result = CliRunner().invoke(cli, ["hunting", "indian-freight-empty", "--bifurcation",
                                      "--speed-range", "43 m/s:45 m/s", "--json",
                                      "--plot", str(figure)])
    assert result.exit_code == 0, result.output
    diagram = json.loads(result.output)
    assert diagram["hopf_speed"] == pytest.approx(44.127, abs=0.01)
    speeds = [p["speed"] for p in diagram["points"]]
    assert len(speeds) > 2 and min(speeds) > 41.0 and max(speeds) < 47.0  # one step past 43-45
    assert figure.stat().st_size > 0


def _tracked_below_the_fold() -> NonlinearCriticalSpeed:
    """The shape of the preset's result: fold 40.405 m/s, hunting tracked down to 39.979."""
    diagram = BifurcationDiagram(hopf_speed=44.14, hopf_frequency=3.708, points=[], folds=[],
                                 grazing=[], critical_speed=40.405, fold_speed=40.405,
                                 stopped="critical speed found", full_jacobians=11)
    runs = [BranchPoint(speed=speed, amplitude=8e-3 if hunts else 1e-5, frequency=2.0,
                        persistent=hunts, flange_contacts=60 if hunts else 0)
            for speed, hunts in ((40.135, True), (39.979, True), (39.948, False))]
    return NonlinearCriticalSpeed(critical_speed=39.979, linear_critical_speed=44.14,
                                  branch=runs, method="tracking", fold_speed=40.405,
                                  bifurcation=diagram)


def test_critical_speed_line_is_the_results_not_the_diagrams(monkeypatch):
    monkeypatch.setattr(solver.nonlinear, "critical_speed",
                        lambda spec, method, **options: _tracked_below_the_fold())
    result = CliRunner().invoke(cli, ["hunting", "indian-freight-empty", "--critical-speed"],
                                env={"COLUMNS": "250"})
    assert result.exit_code == 0, result.output
    first, *rest = result.output.splitlines()
    assert first.startswith("nonlinear critical speed 39.98 m/s") and "tracking" in first
    assert "39.95" in result.output and "decaying" in result.output  # the tracking runs
    diagram_line = next(line for line in rest if line.startswith("Hopf 44.140 m/s"))
    assert "the branch's critical speed 40.405 m/s" in diagram_line


def test_critical_speed_names_its_kind_and_the_coexisting_hunting(monkeypatch):
    """The kind of hunting the critical speed follows, and the body hunting met below it
    (the shape of C_PX 10 kN·s/m, K_PX 3e7 N/m: truck hunting to 40.96 m/s, the carbody-sway
    cycle from 40.86 down to 26.39)."""
    body = {"kind": "body", "lowest_speed": 26.39, "found_at": 40.86, "frequency": 1.62,
            "carbody_amplitude": 0.0536, "branch": []}
    found = _tracked_below_the_fold().model_copy(
        update={"hunting_kind": "truck",
                "coexisting": solver.nonlinear.CoexistingHunting(**body)})
    monkeypatch.setattr(solver.nonlinear, "critical_speed",
                        lambda spec, method, **options: found)
    result = CliRunner().invoke(cli, ["hunting", "indian-freight-empty", "--critical-speed"],
                                env={"COLUMNS": "250"})
    assert result.exit_code == 0, result.output
    lines = result.output.splitlines()
    assert lines[1] == "truck hunting"
    assert lines[2] == ("body hunting below it: met at 40.86 m/s (carbody 53.6 mm), "
                        "stops at 26.39 m/s")


def test_friction_velocity_runs_an_assembled_family_s_friction_and_is_refused_by_the_wagon():
    """``--friction-velocity`` reaches the assembled kernel (Garg's car: its wedges and
    centre plates as Coulomb friction, which changes the run) and is a clear error for the
    Kanoje wagon, whose model has its own wedges, rather than being ignored."""
    base = ["hunting", "freight-three-piece", "--speed", "25 m/s", "--duration", "1 s",
            "--json"]
    viscous = json.loads(CliRunner().invoke(cli, base).output)
    coulomb = CliRunner().invoke(cli, [*base, "--friction-velocity", "1 mm/s"])
    assert coulomb.exit_code == 0, coulomb.output
    assert json.loads(coulomb.output)["history"] != viscous["history"]
    refused = CliRunner().invoke(cli, ["hunting", "indian-freight-empty", "--duration", "1 s",
                                       "--friction-velocity", "1 mm/s"])
    assert refused.exit_code != 0
    words = " ".join(re.sub("[│╭╮╰╯─]", " ", refused.output).split())
    assert "has its own friction wedges" in words
