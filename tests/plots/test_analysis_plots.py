"""Analysis plots render to PNG and SVG in both unit systems."""

import pytest

from app.plots.analysis import PLOTS, analysis_plots
from app.plots.render import render
from app.plots.units import SPEED, WORK
from solver import curving, presets
from solver.stability import analyze


@pytest.fixture(scope="module")
def stability_result():
    return analyze(presets.load("mit-conventional-new"))


@pytest.fixture(scope="module")
def curving_result():
    return curving.analyze(presets.load("mit-conventional-new"), degree_of_curve=10)


@pytest.mark.parametrize("name", sorted(PLOTS["stability.linear"]))
@pytest.mark.parametrize("units", ["si", "imperial"])
def test_stability_plots_render(stability_result, name, units):
    figure = analysis_plots(stability_result, units)[name].draw()
    assert render(figure, "png").startswith(b"\x89PNG")
    assert b"<svg" in render(figure, "svg")[:400]


@pytest.mark.parametrize("name", sorted(PLOTS["curving"]))
def test_curving_plots_render(curving_result, name):
    figure = analysis_plots(curving_result, "imperial")[name].draw()
    assert render(figure, "png").startswith(b"\x89PNG")


@pytest.mark.parametrize("name", sorted(PLOTS["curving"]))
def test_curving_plots_of_a_six_axle_locomotive_render(name):
    """Three wheelsets per truck, a radius rather than a degree of curve in the title."""
    result = curving.analyze(presets.load("locomotive-6axle"),
                             curving.CurveCondition(radius=300))
    figure = analysis_plots(result, "si")[name].draw()
    assert "R = 300 m" in " ".join(ax.get_title() for ax in figure.axes)
    assert max(len(ax.get_xticklabels()) for ax in figure.axes) == 12  # 12 wheels
    assert render(figure, "png").startswith(b"\x89PNG")


def test_imperial_display_converts_exactly():
    assert float(SPEED(0.44704, "imperial")) == pytest.approx(1.0)
    assert float(WORK(4.4482216152605, "imperial")) == pytest.approx(1.0)


def test_unknown_format_is_refused(stability_result):
    with pytest.raises(ValueError):
        render(analysis_plots(stability_result, "si")["damping"].draw(), "gif")


def test_damping_plot_draws_every_named_mode(stability_result):
    damping = analysis_plots(stability_result, "si")["damping"].draw().axes[0]
    labels = [text.get_text() for text in damping.get_legend().get_texts()]
    assert "hunting (kinematic)" in labels and "truck yaw" in labels
    assert len(labels) == len(stability_result.tracked_modes)


def test_root_locus_limits_hold_the_lightly_damped_roots(stability_result):
    axis = analysis_plots(stability_result, "si")["root-locus"].draw().axes[0]
    left, right = axis.get_xlim()
    assert min(min(m.eigenvalue_real) for m in stability_result.tracked_modes) < -1000
    assert -200 < left < 0 < right  # not the -8806 1/s of the creep roots at walking speed


def test_mode_shape_puts_lateral_and_angular_components_on_separate_axes(stability_result):
    figure = analysis_plots(stability_result, "si")["mode-shape"].draw()
    lateral, angular = figure.axes[0], figure.axes[1]
    assert lateral.get_ylabel() == "lateral amplitude [mm]"
    assert angular.get_ylabel() == "angular amplitude [mrad]"
    assert all(t.get_text().endswith(".lateral") for t in lateral.get_xticklabels())
    assert all(t.get_text().endswith(".yaw") for t in angular.get_xticklabels())


@pytest.mark.parametrize("name", sorted(PLOTS["stability.linear"]))
def test_results_stored_before_tracking_still_plot(stability_result, name):
    untracked = stability_result.model_copy(update={"tracked_modes": []})
    assert render(analysis_plots(untracked, "si")[name].draw(), "png").startswith(b"\x89PNG")


def test_every_result_type_has_plots():
    from typing import get_args

    from app.analyses.schemas import AnalysisResult

    union = get_args(AnalysisResult)[0]
    types = {model.model_fields["type"].default for model in get_args(union)}
    assert set(PLOTS) == types and all(PLOTS.values())


def test_plot_titles_are_whole_phrases():
    """Titles are written for the listing, not cut from a docstring mid-sentence."""
    titles = [title for plots in PLOTS.values() for title, _ in plots.values()]
    assert all(t[0].isupper() and not t.endswith((".", ",", " the", " of")) for t in titles)
    assert len(set(titles)) == len(titles)


@pytest.mark.parametrize("units", ["si", "imperial"])
def test_bifurcation_diagram_renders(units):
    """Rendering only: a branch shaped like a ramp-down (the solver's runs take minutes)."""
    from solver.nonlinear import NonlinearCriticalSpeed

    result = NonlinearCriticalSpeed(critical_speed=39.8, linear_critical_speed=48.0, branch=[
        {"speed": v, "amplitude": a, "frequency": f, "persistent": p, "flange_contacts": n}
        for v, a, f, p, n in [(55.2, 0.009, 1.9, True, 12), (45.2, 0.008, 1.7, True, 11),
                              (40.2, 0.007, 1.6, True, 10), (39.5, 0.001, None, False, 0)]])
    figure = analysis_plots(result, units)["bifurcation"].draw()
    assert render(figure, "png").startswith(b"\x89PNG")


def _attractor_diagram():
    """A branch followed down from a ramp's cycle until it loses stability at a grazing (no
    fold), like K_PX 3e7 N/m (hand-built; the solver's run takes minutes)."""
    from solver.nonlinear import BifurcationDiagram

    def orbit(speed, stable, onsets):
        return {"speed": speed, "period": 0.49, "amplitude": 0.00816, "amplitudes": {},
                "stable": stable, "largest_multiplier": 0.98 if stable else 1.005,
                "multipliers": None, "trivial_multiplier_error": 1e-6, "residual": 1e-7,
                "flange_onsets": onsets, "arclength": 41.2 - speed}

    return BifurcationDiagram(
        hopf_speed=83.6, hopf_frequency=4.5, folds=[], grazing=[40.82], critical_speed=40.83,
        fold_speed=None, stopped="critical speed found", origin="attractor", full_jacobians=9,
        points=[orbit(41.16, True, 8), orbit(40.83, True, 8), orbit(40.81, False, 6)])


def test_bifurcation_diagram_from_an_attractor_renders():
    """Rendering only: the attractor's branch, titled by the ramp's cycle it starts from."""
    from app.plots.bifurcation import bifurcation_figure

    figure = bifurcation_figure(_attractor_diagram())
    assert "ramp's cycle at 41.16" in figure.axes[0].get_title()
    assert render(figure, "png").startswith(b"\x89PNG")


def test_tracking_result_shows_the_long_runs_below_the_orbits():
    """A tracking result: the orbit stretch plus the long runs below it and where the hunting
    stops (hand-built like K_PX 3e7 N/m)."""
    from solver.nonlinear import NonlinearCriticalSpeed

    result = NonlinearCriticalSpeed(
        critical_speed=40.70, linear_critical_speed=83.6, method="tracking",
        fold_speed=None, bifurcation=_attractor_diagram(), branch=[
            {"speed": v, "amplitude": a, "frequency": 2.0, "persistent": p,
             "flange_contacts": 400}
            for v, a, p in [(40.73, 0.00817, True), (40.70, 0.00817, True),
                            (40.66, 0.0014, False), (40.23, 0.0001, False)]])
    figure = analysis_plots(result, "si")["bifurcation"].draw()
    labels = figure.axes[0].get_legend_handles_labels()[1]
    assert "hunting stops 40.70 m/s" in labels and "decayed (long runs)" in labels
    assert render(figure, "png").startswith(b"\x89PNG")


def test_body_hunting_below_the_critical_speed_is_drawn_beside_it():
    """The body hunting met below the truck hunting's end (hand-built like C_PX 10 kN·s/m,
    K_PX 3e7 N/m: truck hunting ends at 40.96 m/s, the carbody-sway cycle at 26.39): its
    long runs and where it stops are in the legend."""
    from solver.nonlinear import NonlinearCriticalSpeed

    body = {"kind": "body", "lowest_speed": 26.39, "found_at": 40.86, "frequency": 1.62,
            "carbody_amplitude": 0.0536, "branch": [
                {"speed": v, "amplitude": a, "frequency": 1.62, "persistent": p,
                 "flange_contacts": 400, "kind": "body" if p else None}
                for v, a, p in [(40.86, 0.0084, True), (26.39, 0.0081, True),
                                (26.35, 0.0002, False)]]}
    result = NonlinearCriticalSpeed(
        critical_speed=40.96, linear_critical_speed=83.6, method="continuation",
        fold_speed=None, bifurcation=_attractor_diagram(), hunting_kind="truck",
        coexisting=body)
    figure = analysis_plots(result, "si")["bifurcation"].draw()
    labels = figure.axes[0].get_legend_handles_labels()[1]
    assert "body hunting stops 26.39 m/s" in labels and "body hunting (long runs)" in labels
    assert render(figure, "png").startswith(b"\x89PNG")
