"""The MIT App. H truck curving model as a reduction of the assembled vehicle model: on the
same inputs the assembled half vehicle (``solver.assembly.mit.half_vehicle`` with the
secondary yaw breakaway) reproduces ``solver.curving.truck.TruckCurving`` within 0.5 % for
the Chapter 4 cells (Tables 4.2-4.5, new and Heumann wheels) and the Table 4.1 values."""

from __future__ import annotations

import numpy as np
import pytest

from solver.assembly import mit
from solver.assembly.curving import AssembledCurving
from solver.assembly.elements import Breakaway
from solver.curving.analysis import contact_model
from solver.curving.track import curve
from solver.curving.truck import TruckCurving, TruckInputs
from tests.assembly.curving_cases import mit_spec
from tests.curving.mit_chapter4 import FLEXIBLE_RAIL, TABLES, table_cases

TOLERANCE = 5e-3


def _pair(preset: str, overrides: dict, degree: float, truck: str = "front"):
    spec = mit_spec(preset, overrides)
    condition = curve(degree_of_curve=degree)
    contact = contact_model(spec, condition)
    sign = 1 if truck == "front" else -1
    app_h = TruckCurving(spec, condition, sign, contact).solve()
    assembled = AssembledCurving(
        mit.half_vehicle(spec, truck), contact, condition,
        breakaways=[Breakaway("truck.secondary_yaw", spec.secondary.yaw_breakaway_torque)]
    ).solve()
    return app_h, assembled


def _close(value: float, reference: float, scale: float) -> None:
    assert abs(value - reference) <= TOLERANCE * max(abs(reference), scale)


CELLS = [pytest.param(c.preset, c.overrides, c.degree, id=c.label) for c in table_cases()]


@pytest.mark.parametrize(("preset", "overrides", "degree"), CELLS)
def test_chapter4_cells(preset: str, overrides: dict, degree: float) -> None:
    app_h, assembled = _pair(preset, overrides, degree)
    lead = app_h.wheelsets[0]
    _close(assembled.flanging_wheel_work, float(lead.patches.work[0].sum()), 1.0)
    _close(assembled.total_work, float(sum(w.patches.work.sum() for w in app_h.wheelsets)), 1.0)
    for w, w_assembled in zip(app_h.wheelsets, assembled.wheelsets):
        _close(w_assembled.yaw, w.yaw, 1e-5)
        _close(w_assembled.lateral, w.lateral, 1e-5)


@pytest.mark.parametrize("flexible", [False, True], ids=["rigid", "flexible"])
@pytest.mark.parametrize("truck", ["front", "rear"])
def test_table_4_1(flexible: bool, truck: str) -> None:
    """Table 4.1's quantities (positions, rail displacements, wheel forces, work) on the
    conventional truck at 10°, both trucks."""
    overrides = {"wheel_rail.rail_lateral_stiffness": FLEXIBLE_RAIL} if flexible else {}
    app_h, assembled = _pair("mit-conventional-new-loaded", {**TABLES["4.2"][1], **overrides},
                             10, truck)
    for w, w_assembled in zip(app_h.wheelsets, assembled.wheelsets):
        _close(w_assembled.lateral, w.lateral, 1e-5)
        _close(w_assembled.yaw, w.yaw, 1e-5)
        for side in (0, 1):
            _close(float(w_assembled.rail_displacement[side]), float(w.rail_displacement[side]),
                   1e-6)
            force, force_assembled = (s.patches.force[side].sum(axis=0) for s in (w, w_assembled))
            _close(float(force_assembled[1]), float(force[1]), 100.0)
            _close(float(w_assembled.patches.work[side].sum()), float(w.patches.work[side].sum()),
                   1.0)
    # the truck's lateral is measured from the local track, App. H's from the chord: κb²/2
    b, kappa = mit_spec().truck.half_wheelbase, curve(degree_of_curve=10).curvature
    _close(assembled.coordinates["truck.lateral"] + kappa * b * b / 2, app_h.truck_lateral, 1e-5)


MISALIGNMENT = (1.5e-3, 2e-3, -1e-3, -1.5e-3)
"""y1m (m), ψ1m (rad), y2m (m), ψ2m (rad) of Fig. H.8: every one away from zero."""


@pytest.mark.parametrize("degree", [0.0, 5.0, 10.0])
@pytest.mark.parametrize("truck", ["front", "rear"])
def test_misalignment(truck: str, degree: float) -> None:
    """App. H-8, H-9's wheelset misalignment as the assembled model's resting offsets q_m of
    the wheelsets' lateral and yaw: the same equilibrium as TruckCurving's, on tangent
    track and on tread and flanging curves, to round-off of the solve."""
    spec = mit_spec()
    condition = curve(degree_of_curve=degree) if degree else curve(degree_of_curve=0.0,
                                                                    speed=20.0)
    contact = contact_model(spec, condition)
    sign = 1 if truck == "front" else -1
    app_h = TruckCurving(spec, condition, sign, contact,
                         TruckInputs(misalignment=MISALIGNMENT)).solve()
    names = ("wheelset1.lateral", "wheelset1.yaw", "wheelset2.lateral", "wheelset2.yaw")
    assembled = AssembledCurving(
        mit.half_vehicle(spec, truck), contact, condition,
        breakaways=[Breakaway("truck.secondary_yaw", spec.secondary.yaw_breakaway_torque)],
        misalignment=dict(zip(names, MISALIGNMENT))).solve()
    aligned = AssembledCurving(
        mit.half_vehicle(spec, truck), contact, condition,
        breakaways=[Breakaway("truck.secondary_yaw", spec.secondary.yaw_breakaway_torque)]
    ).solve()
    for w, w_assembled, w_aligned in zip(app_h.wheelsets, assembled.wheelsets,
                                         aligned.wheelsets):
        assert w_assembled.lateral == pytest.approx(w.lateral, rel=1e-8, abs=1e-12)
        assert w_assembled.yaw == pytest.approx(w.yaw, rel=1e-8, abs=1e-12)
        assert abs(w_assembled.yaw - w_aligned.yaw) > 1e-5  # the offsets do act
        np.testing.assert_allclose(w_assembled.patches.work, w.patches.work, rtol=1e-8,
                                   atol=1e-9)


@pytest.mark.parametrize("torque", [10e3, -10e3], ids=["traction", "braking"])
@pytest.mark.parametrize("degree", [0.0, 5.0, 10.0])
def test_drive_torque(degree: float, torque: float) -> None:
    """App. H's drive torque on every wheelset's spin equilibrium (the contact model's
    ``drive_torque``): the assembled half vehicle gives TruckCurving's equilibrium and its
    power balance F-33 with the torque's power T·Ω/V, to round-off of the solve."""
    spec = mit_spec()
    condition = curve(degree_of_curve=degree) if degree else curve(degree_of_curve=0.0,
                                                                    speed=20.0)
    contact = contact_model(spec, condition, drive_torque=torque)
    app_h = TruckCurving(spec, condition, 1, contact).solve()
    assembled = AssembledCurving(
        mit.half_vehicle(spec, "front"), contact, condition,
        breakaways=[Breakaway("truck.secondary_yaw", spec.secondary.yaw_breakaway_torque)]
    ).solve()
    assert assembled.power_balance_error <= 1e-9
    for w, w_assembled in zip(app_h.wheelsets, assembled.wheelsets):
        assert w_assembled.lateral == pytest.approx(w.lateral, rel=1e-8, abs=1e-12)
        assert w_assembled.yaw == pytest.approx(w.yaw, rel=1e-8, abs=1e-12)
        assert w_assembled.spin == pytest.approx(w.spin, rel=1e-8, abs=1e-12)
        np.testing.assert_allclose(w_assembled.patches.work, w.patches.work, rtol=1e-8,
                                   atol=1e-9)
