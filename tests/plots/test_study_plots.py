"""Study plots from result rows: sweeps, trade-off, heat map."""

import numpy as np
import pytest

from app.plots.render import render
from app.plots.study import Field, heat_map, sweep, tradeoff

KPX = Field("primary.longitudinal_stiffness", "N/m")
CONICITY = Field("wheel_rail.conicity", "dimensionless")


@pytest.fixture
def grid_rows():
    rows = []
    for k in np.linspace(1e6, 5e6, 4):
        for c in (0.05, 0.1):
            rows.append({"point": {KPX.path: k, CONICITY.path: c},
                         "critical_speed": 50 + k / 1e6 - 100 * c,
                         "flanging_wheel_work": 100 + k / 1e5})
    rows.append({"point": {KPX.path: 9e6, CONICITY.path: 0.1}, "critical_speed": None,
                 "error": "no crossing"})
    return rows


@pytest.mark.parametrize("units", ["si", "imperial"])
def test_sweep_with_groups(grid_rows, units):
    fig = sweep(grid_rows, KPX, "critical_speed", group=CONICITY, units=units)
    assert len(fig.axes[0].lines) == 2
    expected = {"si": "[MN/m]", "imperial": "[kip/ft]"}[units]
    assert fig.axes[0].get_xlabel() == f"primary longitudinal stiffness k_px {expected}"
    assert fig.axes[0].get_legend().get_texts()[0].get_text() == "wheel/rail conicity λ = 0.05"
    assert render(fig, "png").startswith(b"\x89PNG")
    assert fig.axes[0].xaxis.get_major_formatter().get_offset() == ""


def test_log_spaced_axis_is_drawn_on_a_log_scale():
    rows = [{"point": {KPX.path: k}, "critical_speed": 40 + np.log10(k)}
            for k in np.geomspace(1e5, 1e8, 7)]
    assert sweep(rows, KPX, "critical_speed").axes[0].get_xscale() == "log"
    linear = [{"point": {KPX.path: k}, "critical_speed": 40.0} for k in np.linspace(1e5, 1e8, 7)]
    assert sweep(linear, KPX, "critical_speed").axes[0].get_xscale() == "linear"


def test_tradeoff_and_heat_map_render(grid_rows):
    assert render(tradeoff(grid_rows, group=CONICITY), "svg")
    fig = heat_map(grid_rows, KPX, CONICITY, "critical_speed")
    assert render(fig, "png").startswith(b"\x89PNG")


def test_study_plots_are_listed_with_titles_and_drawn_only_when_asked(grid_rows, monkeypatch):
    from app.plots import study

    drawn = []
    monkeypatch.setattr(study, "heat_map", lambda *args: drawn.append(args) or "figure")
    plots = study.study_plots("stability", [KPX, CONICITY], grid_rows)
    assert list(plots) == ["critical-speed", "heat-map"] and drawn == []
    assert plots["critical-speed"].title == ("Critical speed vs primary longitudinal stiffness "
                                             "k_px, one line per wheel/rail conicity λ")
    assert plots["heat-map"].draw() == "figure" and len(drawn) == 1
    assert study.study_plots("target", [KPX], grid_rows) == {}
