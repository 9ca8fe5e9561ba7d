"""The table of docs/validation.md, "Creep law of the curving and nonlinear models": MIT
Table 4.1 (rigid rails) and the Section 4.2 cells rerun with each ``wheel_rail.creep_law``
(``python -m tests.curving.creep_law_table``)."""

from __future__ import annotations

import numpy as np

from solver import curving, presets
from solver.creep.compiled import COMPILED_LAWS
from solver.curving.truck import CurvingConvergenceError
from tests.curving.mit_chapter4 import (
    FT_LB_PER_FT,
    INCH,
    LBF,
    LBF_PER_FT,
    geometry_overrides,
    section_4_2_cases,
)

PRESET = "mit-conventional-new-loaded"


def _work(law: str, overrides: dict, degree: float) -> str:
    spec = presets.load(PRESET).with_overrides(
        {**overrides, **geometry_overrides(PRESET), "wheel_rail.creep_law": law},
        hold_damping_ratio=True)
    try:
        result = curving.analyze(spec, degree_of_curve=degree)
    except CurvingConvergenceError:
        return "no equilibrium"
    return f"{result.flanging_wheel_work / FT_LB_PER_FT:.1f}"


def markdown() -> str:
    header = "| quantity | published | " + " | ".join(COMPILED_LAWS) + " |"
    lines = [header, "|---|---|" + "---|" * len(COMPILED_LAWS)]
    table = {}
    for law in COMPILED_LAWS:
        spec = presets.load(PRESET).with_overrides(
            {"primary.longitudinal_stiffness": 5.0e5 * LBF_PER_FT,
             **geometry_overrides(PRESET), "wheel_rail.creep_law": law},
            hold_damping_ratio=True)
        result = curving.analyze(spec, degree_of_curve=10)
        truck = result.trucks[0]
        lead = truck.wheelsets[0]
        table[law] = {
            "Table 4.1 lead wheelset lateral (in)": lead.lateral_excursion / INCH,
            "Table 4.1 lead angle of attack (deg)": float(np.degrees(lead.angle_of_attack)),
            "Table 4.1 lead left wheel lateral force (lb)": truck.wheels[0].lateral_force / LBF,
            "Table 4.1 work at lead left wheel (ft·lb/ft)":
                result.flanging_wheel_work / FT_LB_PER_FT,
            "Table 4.1 total work (ft·lb/ft)": result.total_work / FT_LB_PER_FT,
        }
    published = {"Table 4.1 lead wheelset lateral (in)": "0.3210",
                 "Table 4.1 lead angle of attack (deg)": "0.6000",
                 "Table 4.1 lead left wheel lateral force (lb)": "-6140",
                 "Table 4.1 work at lead left wheel (ft·lb/ft)": "130",
                 "Table 4.1 total work (ft·lb/ft)": "196"}
    for name, value in published.items():
        lines.append(f"| {name} | {value} | "
                     + " | ".join(f"{table[law][name]:.4g}" for law in COMPILED_LAWS) + " |")
    for case in section_4_2_cases():
        shown = f"< {case.below:g}" if case.below is not None else f"{case.published_work}"
        overrides = dict(case.overrides) if case.overrides else {}
        lines.append(f"| {case.label} flanging-wheel work (ft·lb/ft) | {shown} | "
                     + " | ".join(_work(law, overrides, case.degree) for law in COMPILED_LAWS)
                     + " |")
    return "\n".join(lines)


if __name__ == "__main__":
    print(markdown())
