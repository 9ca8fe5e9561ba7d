"""`raildyn hunting --critical-speed` reports the result's critical speed first, then the
diagram it came with (whose own critical speed, the fold, can be higher: issue 16)."""

from typer.testing import CliRunner

import solver.nonlinear
from app.cli import cli
from solver.nonlinear import BifurcationDiagram, BranchPoint, NonlinearCriticalSpeed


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
