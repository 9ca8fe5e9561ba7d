"""The MIT report's Chapter 4 curving cases and their published values, shared by
tests/curving/test_chapter4.py and the tables of docs/validation.md.

All cases: the loaded car (`<preset>-loaded`, docs/validation.md "Which car Chapter 4
curves") on the MIT geometry rebuilt from the report's statements (built-in tables
``mit-new-aar-1-20`` / ``mit-heumann``, docs/validation.md "The MIT geometry rebuilt"),
balanced running, rigid rails unless stated, front truck; the flanging wheel is the left
(outer) wheel of the lead wheelset. 1 ft·lb/ft = 4.448 N.

The tables of docs/validation.md are generated from these cases:
``python -m tests.validation_tables``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cache

import numpy as np

from solver import curving, presets
from solver.curving import CurvingConvergenceError, CurvingResult

FT_LB_PER_FT = 4.4482216152605
LBF = 4.4482216152605
LBF_PER_FT = LBF / 0.3048
FT_LBF_PER_RAD = LBF * 0.3048
INCH = 0.0254
FLEXIBLE_RAIL = 5.0e6 * LBF_PER_FT
"""Table 4.1's flexible rail (illegible in the OCR; what its 0.0147 in under 6135 lb implies)."""


@dataclass(frozen=True)
class Case:
    """One published curving case: preset, overrides, curve and the published work."""

    label: str
    preset: str
    degree: float
    published_work: float | None  # flanging-wheel work, ft·lb/ft; None: an upper bound below
    overrides: dict = field(default_factory=dict)
    below: float | None = None  # published "less than" bound, ft·lb/ft

    def result(self) -> CurvingResult | str:
        return _solve(self.preset, tuple(sorted(self.overrides.items())), self.degree)


REBUILT = {"new": "mit-new-aar-1-20", "heumann": "mit-heumann"}
"""Built-in table of each preset wheel (solver.contact.mit_tables)."""


def geometry_overrides(preset: str) -> dict:
    """Overrides that put ``preset`` on the rebuilt table of its wheel (the default of the
    loaded Heumann twins)."""
    wheels = next(w for w in REBUILT if f"-{w}" in preset)
    return {"wheel_rail.wheel_profile": None, "wheel_rail.rail_profile": None,
            "wheel_rail.geometry": {"source": "table", "builtin": REBUILT[wheels]}}


@cache
def _solve(preset: str, overrides: tuple, degree: float) -> CurvingResult | str:
    spec = presets.load(preset).with_overrides(
        {**dict(overrides), **geometry_overrides(preset)}, hold_damping_ratio=True)
    try:
        return curving.analyze(spec, degree_of_curve=degree)
    except CurvingConvergenceError as exc:
        return str(exc)


def _kpx(value: float) -> dict:
    return {"primary.longitudinal_stiffness": value * LBF_PER_FT}


def _interaxle(kb2: float) -> dict:
    return {"interaxle.bending_stiffness": kb2 * FT_LBF_PER_RAD,
            "interaxle.shear_stiffness": 1.0e6 * LBF_PER_FT}


DEGREES = (2.5, 5, 10, 20)
TABLES = {
    # Table 4.2: conventional, k_px 5.0e5 lb/ft
    "4.2": ("conventional", _kpx(5.0e5), {"new": (33, 80, 130, 206), "heumann": (8, 24, 62, 130)}),
    # Table 4.3: SSR, k_px 5.0e5, k_b2 1.0e3, k_s2 1.0e6
    "4.3": ("ssr", {**_kpx(5.0e5), **_interaxle(1.0e3)},
            {"new": (34, 81, 131, 194), "heumann": (14, 29, 61, 122)}),
    # Table 4.4: FSR I, k_px 7.0e4, k_b2 1.0e6, k_s2 1.0e6
    "4.4": ("fsr1", {**_kpx(7.0e4), **_interaxle(1.0e6)},
            {"new": (1, 18, 60, 93), "heumann": (1, 2, 7, 19)}),
    # Table 4.5: FSR II, k_px 1.0e3, k_b2 1.0e6, k_s2 1.0e6
    "4.5": ("fsr2", {**_kpx(1.0e3), **_interaxle(1.0e6)},
            {"new": (1, 2, 33, 72), "heumann": (1, 2, 3, 16)}),
}


def table_cases() -> list[Case]:
    cases = []
    for table, (design, overrides, published) in TABLES.items():
        for wheels, works in published.items():
            for degree, work in zip(DEGREES, works):
                cases.append(Case(f"Table {table} {design} {wheels} {degree}°",
                                  f"mit-{design}-{wheels}-loaded", degree, work, overrides))
    return cases


def section_4_2_cases() -> list[Case]:
    """Section 4.2 (Fig. 4.12): baseline conventional truck (k_px 1.35e5), new wheels:
    under 1 ft·lb/ft below 2.5°, 39/90/149 ft·lb/ft at 5/10/20°."""
    below = [Case(f"Section 4.2 baseline {d}°", "mit-conventional-new-loaded", d, None, below=1.0)
             for d in (1.0, 2.0)]
    return below + [Case(f"Section 4.2 baseline {d}°", "mit-conventional-new-loaded", d, w)
                    for d, w in ((5, 39), (10, 90), (20, 149))]


TABLE_4_1 = {
    # quantity: (rigid, flexible) as published
    "lead wheelset lateral (in)": (0.3210, 0.3357),
    "lead angle of attack (deg)": (0.6000, 0.5993),
    "trailing wheelset lateral (in)": (-0.0922, -0.0763),
    "trailing angle of attack (deg)": (0.1028, 0.1012),
    "lead left rail displacement (in)": (0.0, 0.0147),
    "lead right rail displacement (in)": (0.0, -0.0011),
    "lead left wheel lateral force (lb)": (-6140.0, -6135.0),
    "lead right wheel lateral force (lb)": (3998.0, 3999.0),
    "work at lead left wheel (ft·lb/ft)": (130.0, 130.0),
    "total work (ft·lb/ft)": (196.0, 195.0),
}


def table_4_1_result(flexible: bool) -> CurvingResult:
    overrides = _kpx(5.0e5)
    if flexible:
        overrides["wheel_rail.rail_lateral_stiffness"] = FLEXIBLE_RAIL
    result = _solve("mit-conventional-new-loaded", tuple(sorted(overrides.items())), 10)
    assert not isinstance(result, str), result
    return result


def table_4_1_values(result: CurvingResult) -> dict[str, float]:
    truck = result.trucks[0]
    lead, trail = truck.wheelsets
    left, right = truck.wheels[:2]
    return {
        "lead wheelset lateral (in)": lead.lateral_excursion / INCH,
        "lead angle of attack (deg)": float(np.degrees(lead.angle_of_attack)),
        "trailing wheelset lateral (in)": trail.lateral_excursion / INCH,
        "trailing angle of attack (deg)": float(np.degrees(trail.angle_of_attack)),
        "lead left rail displacement (in)": lead.rail_displacement[0] / INCH,
        "lead right rail displacement (in)": lead.rail_displacement[1] / INCH,
        "lead left wheel lateral force (lb)": left.lateral_force / LBF,
        "lead right wheel lateral force (lb)": right.lateral_force / LBF,
        "work at lead left wheel (ft·lb/ft)": result.flanging_wheel_work / FT_LB_PER_FT,
        "total work (ft·lb/ft)": result.total_work / FT_LB_PER_FT,
    }


def difference(ours: float, published: float) -> str:
    if published == 0:
        return f"{ours - published:+.4f}"
    return f"{100 * (ours / published - 1):+.0f} %"


def published_text(case: Case) -> str:
    """The published work as the report gives it ("< 1" for an upper bound)."""
    return f"< {case.below:g}" if case.below is not None else f"{case.published_work}"


def work_cell(case: Case) -> tuple[str, str, str]:
    """(ours, difference, lead angle of attack) of one case."""
    result = case.result()
    if isinstance(result, str):
        return "no equilibrium", "—", "—"
    work = result.flanging_wheel_work / FT_LB_PER_FT
    aoa = float(np.degrees(result.trucks[0].wheelsets[0].angle_of_attack))
    if case.below is not None:
        return f"{work:.1f}", "within" if work < case.below else "above", f"{aoa:.3f}"
    return f"{work:.1f}", difference(work, case.published_work), f"{aoa:.3f}"
