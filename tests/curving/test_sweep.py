"""Warm starts and contact-geometry reuse along a study axis (issue 10, Speed).

A :class:`solver.curving.analysis.Sweep` starts each point's Newton solve from the previous
point's equilibrium; the equilibria must be the ones the continuation from tangent track
finds, to the solver's tolerance.
"""

import numpy as np
import pytest

from solver import curving, presets
from solver.curving.analysis import Sweep

NEW = "mit-conventional-new-loaded"


def _assert_same(cold, warm):
    for a, b in zip(cold.trucks, warm.trucks, strict=True):
        assert b.total_work == pytest.approx(a.total_work, rel=1e-8)
        assert b.flanging_wheel_work == pytest.approx(a.flanging_wheel_work, rel=1e-8)
        for wa, wb in zip(a.wheelsets, b.wheelsets, strict=True):
            assert wb.lateral_excursion == pytest.approx(wa.lateral_excursion, abs=1e-9)
            assert wb.angle_of_attack == pytest.approx(wa.angle_of_attack, abs=1e-9)


@pytest.mark.parametrize("preset", [NEW, "mit-fsr1-heumann-loaded"])
def test_a_k_px_and_curvature_sweep_finds_the_cold_equilibria(preset):
    base = presets.load(preset)
    points = [(base.with_overrides({"primary.longitudinal_stiffness": k}), degree)
              for k in (2e5, 2e6, 1e7) for degree in (2.5, 10, 20)]
    sweep = Sweep()
    for spec, degree in points:
        warm = curving.analyze(spec, degree_of_curve=degree, sweep=sweep)
        _assert_same(curving.analyze(spec, degree_of_curve=degree), warm)
    assert [t.continuation_steps for t in warm.trucks] == [1, 1]  # solved from the last point


def test_a_useless_start_falls_back_to_the_continuation():
    spec = presets.load(NEW)
    cold = curving.analyze(spec, degree_of_curve=10)
    sweep = Sweep()
    curving.analyze(spec, degree_of_curve=10, sweep=sweep)
    sweep.starts = {sign: np.full_like(x, 1e3) for sign, x in sweep.starts.items()}
    warm = curving.analyze(spec, degree_of_curve=10, sweep=sweep)
    _assert_same(cold, warm)
    assert warm.trucks[0].continuation_steps == cold.trucks[0].continuation_steps > 1


def test_the_contact_geometry_is_built_once_per_wheel_rail():
    spec = presets.load(NEW)
    sweep = Sweep()
    curving.analyze(spec, degree_of_curve=5, sweep=sweep)
    first = sweep.geometry
    curving.analyze(spec.with_overrides({"primary.longitudinal_stiffness": 3e6}),
                    degree_of_curve=10, sweep=sweep)
    assert sweep.geometry is first
    halved = spec.with_overrides({"wheel_rail.creep_fraction": 0.25})
    curving.analyze(halved, degree_of_curve=10, sweep=sweep)
    assert sweep.geometry is not first
    np.testing.assert_allclose(sweep.geometry.coefficients.f11, first.coefficients.f11 / 2)


def test_a_flexible_rail_point_after_a_rigid_one_starts_cold():
    """Rigid and flexible rails have different unknowns: the start does not fit."""
    spec = presets.load(NEW)
    flexible = spec.with_overrides({"wheel_rail.rail_lateral_stiffness": 7.3e7})
    sweep = Sweep()
    curving.analyze(spec, degree_of_curve=10, sweep=sweep)
    warm = curving.analyze(flexible, degree_of_curve=10, sweep=sweep)
    _assert_same(curving.analyze(flexible, degree_of_curve=10), warm)
    assert warm.trucks[0].continuation_steps > 1


def test_a_sweep_over_a_spec_on_a_table_file_reuses_its_geometry(tmp_path):
    """Each study point re-parses the spec and reads the table file again; the sweep
    compares wheel_rail by value and keeps the geometry (it raised on the second point)."""
    from solver import presets
    from solver.contact import table_io
    from solver.contact.tables import pair_constraints
    from solver.curving.analysis import Sweep, analyze

    path = tmp_path / "table.json"
    table_io.write(pair_constraints("aar-1-20-new", "worn-rail"), path)
    data = presets.load("mit-conventional-new-loaded").model_dump(mode="json")
    data["wheel_rail"].update(wheel_profile=None, rail_profile=None,
                              geometry={"source": "table", "file": str(path)})
    spec = type(presets.load("mit-conventional-new-loaded")).parse(data)
    sweep = Sweep()
    analyze(spec, degree_of_curve=5, sweep=sweep)
    geometry = sweep.geometry
    analyze(spec.with_overrides({"primary.longitudinal_stiffness": 1e6}), degree_of_curve=5,
            sweep=sweep)
    assert sweep.geometry is geometry
