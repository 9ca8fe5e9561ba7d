"""The assembled curving cases of tests/assembly/test_curving*.py, docs/validation.md
("Curving of the assembled vehicle model") and benchmarks/assembly_curving.py: each family's
assembled model with its contact model and breakaway elements on a curve.

The MIT truck runs as its App. H half-vehicle reduction on the rebuilt MIT new-wheel table
(``solver.assembly.mit.half_vehicle``); the locomotives and Garg's freight car run as whole
vehicles on S1002/UIC60 (1:40, 1435 mm) with Kalker's coefficients of the Hertz ellipses at
the static wheel load and friction 0.3 (the specs carry linearised wheel/rail data only).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any

from solver import presets
from solver.assembly import Body, locomotive, mit, three_piece, wagon
from solver.assembly.curving import AssembledCurving, CurvingState, load_shift, profile_contact
from solver.assembly.elements import Breakaway
from solver.assembly.model import VehicleModel
from solver.curving.analysis import contact_model
from solver.curving.track import Curve, curve
from tests.curving.mit_chapter4 import LBF_PER_FT, geometry_overrides

FRICTION = 0.3
MIT_PRESET = "mit-conventional-new-loaded"
FAMILIES = ("mit", "locomotive-4axle", "locomotive-6axle", "freight-three-piece",
            "indian-freight-empty")


def mit_spec(preset: str = MIT_PRESET, overrides: dict[str, Any] | None = None) -> Any:
    """A Chapter 4 spec on its rebuilt table (k_px 5.0e5 lb/ft unless overridden)."""
    return presets.load(preset).with_overrides(
        {"primary.longitudinal_stiffness": 5.0e5 * LBF_PER_FT,
         **geometry_overrides(preset), **(overrides or {})},
        hold_damping_ratio=True)


@dataclass(frozen=True)
class FamilyCase:
    """One family with spec overrides: its assembled model and curving equations."""

    family: str
    overrides: tuple[tuple[str, Any], ...] = ()

    def spec(self) -> Any:
        if self.family == "mit":
            return mit_spec(overrides=dict(self.overrides))
        return presets.load(self.family).with_overrides(dict(self.overrides))

    def model(self, spec: Any) -> VehicleModel:
        if self.family == "mit":
            return mit.half_vehicle(spec, "front")
        if self.family.startswith("locomotive"):
            return locomotive.locomotive(spec)
        if self.family == "indian-freight-empty":
            return wagon.curving_model(spec)[0]
        return three_piece.freight_car(spec)

    def equations(self, condition: Curve, direction: int = 1) -> AssembledCurving:
        spec = self.spec()
        model = self.model(spec)
        if self.family == "mit":
            contact = contact_model(spec, condition)
            breakaways = [Breakaway("truck.secondary_yaw", spec.secondary.yaw_breakaway_torque)]
        else:
            shift = load_shift(model, condition.cant_deficiency,
                               spec.wheelset.contact_half_distance)
            contact = profile_contact("s1002", "uic60", spec.axle_load, shift,
                                      friction=FRICTION)
            breakaways = (wagon.curving_model(spec)[1]
                          if self.family == "indian-freight-empty" else [])
        if direction < 0:  # the outer wheel is the right one
            contact = replace(contact, wheel_loads=contact.wheel_loads[::-1].copy())
        return AssembledCurving(model, contact, condition, direction, breakaways)

    def solve(self, radius: float, cant_deficiency: float = 0.0,
              direction: int = 1) -> CurvingState:
        return self.equations(condition(radius, cant_deficiency), direction).solve()


def mirror_names(case: FamilyCase) -> dict[str, str]:
    """Each coordinate's counterpart on the mirror image: the body at (x, -y)."""
    bodies = case.model(case.spec()).bodies

    def kind(body: Body) -> tuple[str, tuple[str, ...]]:
        return body.name.rstrip("0123456789"), body.dofs

    by_place = {(b.location, kind(b)): b.name for b in bodies}
    mirror = {}
    for body in bodies:
        x, y = body.location
        image = by_place[((x, -y), kind(body))]
        for name in body.dof_names():
            mirror[name] = name.replace(body.name, image, 1)
    return mirror


def condition(radius: float, cant_deficiency: float = 0.0) -> Curve:
    """A curve of ``radius`` (m; math.inf: tangent track) at ``cant_deficiency`` (rad)."""
    if math.isinf(radius):
        return Curve(math.inf, cant_deficiency, 20.0)
    return curve(radius=radius, cant_deficiency=cant_deficiency)


WARP_BREAKAWAY = 5.0e3
"""A warp moment at which the three-piece truck's wedges slip, N·m, for the checks (the
preset has none: no published value; the 300 m curves warp the truck against it)."""
BUMP_STOPS = (("secondary.lateral_bump_stop_gap", 0.02),
              ("secondary.lateral_bump_stop_stiffness", 1.0e6))
"""Secondary lateral bump stops of the checks: 20 mm gap, 1 MN/m (no published value; with
2 MN/m the four-axle locomotive's continuation to 600 m at 0.1 rad stalls at R = 603 m in
its wheelset 2's contact, docs/validation.md "Coulomb and clearance elements")."""
MIDDLE_AXLE_PLAY = (("primary.middle_axle_lateral_play", 0.01),)
"""±10 mm lateral play of a three-axle truck's middle wheelset, for the checks."""
ELEMENT_CASES = {
    "freight-three-piece+warp": FamilyCase(
        "freight-three-piece", (("secondary.warp_breakaway_moment", WARP_BREAKAWAY),)),
    "locomotive-4axle+bump-stops": FamilyCase("locomotive-4axle", BUMP_STOPS),
    "locomotive-6axle+play+bump-stops": FamilyCase("locomotive-6axle",
                                                   MIDDLE_AXLE_PLAY + BUMP_STOPS),
}
"""The families with every Coulomb and clearance element their specs can have (Garg's car
has its wedges and centre-plate friction in the preset)."""

VALIDATION_FAMILIES = ("locomotive-4axle", "locomotive-6axle", "freight-three-piece",
                       "indian-freight-empty")
VALIDATION_CURVES = ((600.0, 0.0), (600.0, 0.1), (300.0, 0.0), (300.0, 0.1))


def warp_angles(state: CurvingState) -> list[float]:
    """Per three-piece truck the bolster's yaw relative to its side frames, rad: ψ_bolster -
    (y_lead - y_trail)/(2b) (the side frames yaw with the wheelsets' chord; the curve's
    -κx of both cancels in the difference)."""
    b = presets.load("freight-three-piece").truck.half_wheelbase
    q = state.coordinates
    return [q[f"bolster{t}.yaw"] - (q[f"wheelset{2 * t - 1}.lateral"]
                                    - q[f"wheelset{2 * t}.lateral"]) / (2 * b) for t in (1, 2)]


def centre_plate_turns(state: CurvingState, radius: float) -> list[float]:
    """Per wagon truck the frame's yaw against the carbody, rad: ψ_F - κx_F - ψ_C (absolute
    yaws; the breakaway element's deflection, curving right, κ = 1/R)."""
    spec = presets.load("indian-freight-empty")
    q = state.coordinates
    return [q[f"truck{t}.yaw"] - sign * spec.carbody.truck_center_half_distance / radius
            - q["carbody.yaw"] for t, sign in ((1, 1), (2, -1))]


def _extra(family: str, state: CurvingState, radius: float) -> str:
    """The last column: warp (Garg car), centre-plate state (wagon), carbody roll."""
    if family.startswith("freight"):
        return ", ".join(f"warp {w * 1e3:.2f} mrad" for w in warp_angles(state))
    if family == "indian-freight-empty":
        secondary = presets.load(family).secondary

        def plate(turn: float) -> str:
            torque = secondary.yaw_stiffness * abs(turn)
            return "sliding" if torque > secondary.yaw_breakaway_torque else "stuck"

        return ", ".join(f"frame-carbody {turn * 1e3:.2f} mrad ({plate(turn)})"
                         for turn in centre_plate_turns(state, radius))
    return f"carbody roll {state.coordinates['carbody.roll'] * 1e3:.1f} mrad"


def validation_table() -> str:
    """The markdown table of docs/validation.md, "Curving of the assembled vehicle model"."""
    lines = ["| vehicle | R (m) | φ_d (rad) | flanging-wheel work (N·m/m) | lead L/V | "
             "lead AoA (mrad) | lead y (mm) | per wheelset: y (mm) / AoA (mrad) | extra |",
             "|---|---|---|---|---|---|---|---|---|"]
    for family in VALIDATION_FAMILIES:
        for radius, cant in VALIDATION_CURVES:
            state = FamilyCase(family).solve(radius, cant)
            per = ", ".join(f"{w.lateral * 1e3:.1f}/{w.yaw * 1e3:.2f}" for w in state.wheelsets)
            extra = _extra(family, state, radius)
            lines.append(
                f"| {family} | {radius:.0f} | {cant:.1f} | {state.flanging_wheel_work:.0f} | "
                f"{state.l_over_v():.3f} | {state.lead_angle_of_attack * 1e3:.2f} | "
                f"{state.wheelsets[0].lateral * 1e3:.2f} | {per} | {extra} |")
    return "\n".join(lines)


WITHOUT_FRICTION = (("secondary.center_plate_friction.friction_torque", 0.0),
                    ("secondary.snubber.friction_force", 0.0))
"""Garg's car with its wedges and centre plates free of friction (limits 0: no force)."""
ELEMENT_ROWS = (
    ("freight-three-piece", "none (friction 0)", WITHOUT_FRICTION),
    ("freight-three-piece", "wedges, centre plates (preset)", ()),
    ("freight-three-piece", "the same + warp breakaway 5 kN·m",
     (("secondary.warp_breakaway_moment", WARP_BREAKAWAY),)),
    ("locomotive-4axle", "none (preset)", ()),
    ("locomotive-4axle", "bump stops 20 mm, 1 MN/m", BUMP_STOPS),
    ("locomotive-6axle", "none (preset)", ()),
    ("locomotive-6axle", "middle-axle play ±10 mm", MIDDLE_AXLE_PLAY),
    ("locomotive-6axle", "play + bump stops", MIDDLE_AXLE_PLAY + BUMP_STOPS),
)
"""The rows of docs/validation.md, "Coulomb and clearance elements"."""


def _states(state: CurvingState) -> str:
    """The elements' states, grouped by kind of element: name suffix, state, |force|."""
    groups: dict[str, list[str]] = {}
    for e in state.elements:
        kind = e.name.rsplit(".", 1)[1].rstrip("LR")
        unit = "N·m" if kind in ("center_plate_friction", "warp") else "N"
        groups.setdefault(kind, []).append(f"{e.state} {abs(e.force) / 1e3:.1f}")
        groups[kind][-1] += f" k{unit}"
    return "; ".join(f"{kind}: {', '.join(v)}" for kind, v in groups.items()) or "-"


def elements_table() -> str:
    """The markdown table of docs/validation.md, "Coulomb and clearance elements"."""
    lines = ["| vehicle | elements | R (m) | φ_d (rad) | flanging-wheel work (N·m/m) | "
             "lead L/V | lead AoA (mrad) | per wheelset y (mm) | element states (|force|) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for family, label, overrides in ELEMENT_ROWS:
        for radius, cant in VALIDATION_CURVES:
            state = FamilyCase(family, overrides).solve(radius, cant)
            per = ", ".join(f"{w.lateral * 1e3:.1f}" for w in state.wheelsets)
            lines.append(
                f"| {family} | {label} | {radius:.0f} | {cant:.1f} | "
                f"{state.flanging_wheel_work:.0f} | {state.l_over_v():.3f} | "
                f"{state.lead_angle_of_attack * 1e3:.2f} | {per} | {_states(state)} |")
    return "\n".join(lines)


if __name__ == "__main__":
    print(validation_table())
    print()
    print(elements_table())
