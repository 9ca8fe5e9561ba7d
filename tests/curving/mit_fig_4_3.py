"""The single-wheelset experiment of the MIT report's Figs. 4.3 and 4.4 (Section 4.1),
reproduced with our contact model; shared by tests/curving/test_fig_4_3.py and the
"Open: flange-patch saturation" section of docs/validation.md.

What the report's text says the figures plot (Figs. 4.3/4.4 themselves are not legible in
the OCR): one wheelset, new AAR 1:20 wheels, a 10° curve, **zero angle of attack**, under a
prescribed wheelset lateral force F_lat (-2,000 to 14,000 lb on the axis of Fig. 4.3); Fig.
4.3 plots the wheelset yaw moment, Fig. 4.4 the flanging-wheel work against the flanging
wheel's L/V. For the new wheel "the lateral excursion equals the flange clearance and the
outer wheel is in two point tread-flange contact for the range of lateral forces plotted",
and "the creep forces at the flange contact patch do not saturate until the lateral force
exceeds 14,000 lb" / "until (L/V) ≈ 1.2 (equivalent to a wheelset lateral force of 14,000
lb)".

Our experiment: the loaded car's wheelset (``mit-conventional-new-loaded``, 11,976 lb per
wheel, docs/validation.md "Which car Chapter 4 curves") on the rebuilt table
``mit-new-aar-1-20``, rigid rails, balanced running (no load shift), yaw ψ = 0. Unknowns:
the lateral excursion y and the wheelset's own unknowns of solver.curving.wheelset (normal
loads, flange share λ of each wheel, spin perturbation β); equations: lateral equilibrium
F_y,contact + F_lat = 0 and the wheelset's own residuals (vertical, spin F-16, contact
mode). The yaw moment is whatever the contact gives (in the report the suspension would
supply it). Creep law exactly App. G (G-10..G-13, solver.creep.heuristic): per patch
β = |F'|/(μN) from Kalker's linear forces, ε(β) = 1 - β/3 + β²/27 (β < 3), 1/β (β ≥ 3);
the saturation ratio is |F|/(μN) = εβ, which reaches 1 only at β ≥ 3 (full slip).

Regenerate the markdown table: ``PYTHONPATH=$PWD python tests/curving/mit_fig_4_3.py``.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import numpy as np
from scipy.optimize import root

from solver import presets
from solver.curving.analysis import contact_model
from solver.curving.track import curve
from solver.curving.wheelset import WheelsetContactModel, WheelsetState, evaluate

LBF = 4.4482216152605
INCH = 0.0254
FT_LB_PER_FT = LBF
PRESET = "mit-conventional-new-loaded"
GEOMETRY = {"wheel_rail.wheel_profile": None, "wheel_rail.rail_profile": None,
            "wheel_rail.geometry": {"source": "table", "builtin": "mit-new-aar-1-20"}}
DEGREE_OF_CURVE = 10.0
LATERAL_FORCES_LB = tuple(range(0, 15001, 1000))
"""Fig. 4.3's axis (-2,000..14,000 lb) and on to 20,000 lb, past the report's 14,000 lb."""
PUBLISHED_UNSATURATED_UP_TO_LB = 14000.0
PUBLISHED_L_OVER_V_AT_14000 = 1.2
FLANGE = (0, 1)  # [side, region]: the flanging (left, outer) wheel's flange patch
TREAD = (0, 0)
_SCALES = np.array([1e-3, 0.0, 0.0, 1.0, 1.0, 1e-2])
"""Variable scales of the root search: y in mm, loads in units of the static wheel load
(filled in per model), λ, β in percent."""


@dataclass(frozen=True)
class Patch:
    """One contact patch of the solution: load, creepages, creep forces and saturation."""

    normal_load: float  # N
    creepage: tuple[float, float, float]  # ξx, ξy (-), ξsp (1/m)
    creep: tuple[float, float, float]  # F_x, F_y (N), M_z (N·m), saturated (G-13)
    linear: tuple[float, float, float]  # Kalker's linear F'_x, F'_y, M'_z (G-1, G-2)
    friction: float

    @property
    def beta(self) -> float:
        """β = |F'|/(μN) of eq. (G-11), the unsaturated resultant over the adhesion limit."""
        return float(np.hypot(*self.linear[:2]) / (self.friction * self.normal_load))

    @property
    def beta_longitudinal(self) -> float:
        """|F'_x|/(μN) = f33 |ξx|/(μN) ∝ |ξx| N^(-1/3) (G-10): the longitudinal part of β."""
        return float(abs(self.linear[0]) / (self.friction * self.normal_load))

    @property
    def beta_lateral(self) -> float:
        """|F'_y|/(μN) = |f11 ξy + f12 ξsp|/(μN): the lateral part of β; at zero yaw ξy = 0
        and f12 ∝ N (G-10), so it does not change with the patch load."""
        return float(abs(self.linear[1]) / (self.friction * self.normal_load))

    @property
    def unsaturated_creepage_limit(self) -> float:
        """Largest |ξx| for which this patch stays below full slip (β < 3), its lateral
        part unchanged: |ξx| < sqrt(9 - β_y²) · μN/f33 (0 if the lateral part alone
        saturates it)."""
        margin = 9.0 - self.beta_lateral ** 2
        per_creepage = self.beta_longitudinal / abs(self.creepage[0])
        return float(np.sqrt(margin) / per_creepage) if margin > 0 else 0.0

    @property
    def saturation(self) -> float:
        """|F|/(μN) = ε·β: 1 means full slip (β ≥ 3)."""
        return float(np.hypot(*self.creep[:2]) / (self.friction * self.normal_load))

    @property
    def creep_to_linear(self) -> float:
        """ε = |F|/|F'| (G-13): 1 in the linear range, 1/β in full slip."""
        return float(np.hypot(*self.creep[:2]) / np.hypot(*self.linear[:2]))


@dataclass(frozen=True)
class Point:
    """The wheelset's equilibrium under one prescribed lateral force."""

    lateral_force: float  # F_lat on the wheelset, outwards, N
    lateral: float  # y, m
    yaw_moment: float  # contact yaw moment on the wheelset, N·m
    l_over_v: float  # flanging wheel
    flanging_wheel_work: float  # J/m
    tread: Patch
    flange: Patch

    @property
    def flange_share(self) -> float:
        """λ: the flange patch's share of the flanging wheel's normal load."""
        return self.flange.normal_load / (self.flange.normal_load + self.tread.normal_load)


@cache
def model() -> tuple[WheelsetContactModel, float]:
    """The experiment's contact model (static loads) and the curvature of a 10° curve."""
    spec = presets.load(PRESET).with_overrides(GEOMETRY, hold_damping_ratio=True)
    return contact_model(spec), curve(degree_of_curve=DEGREE_OF_CURVE).curvature


def linear_creep(m: WheelsetContactModel, state: WheelsetState, index: tuple[int, int]
                 ) -> tuple[float, float, float]:
    """Kalker's linear forces of one patch, F'_x = -f33 ξx, F'_y = -f11 ξy - f12 ξsp,
    M'_z = f12 ξy - f22 ξsp (G-1, G-2), with the coefficients interpolated at the wheel's
    excursion and scaled to the patch load (G-10) as the curving kernel does."""
    side, region = index
    c, p = m.coefficients, state.patches
    excursion = state.lateral - state.rail_displacement[side]
    ratio = p.normal_load[index] / c.nominal_load

    def at(values: np.ndarray, power: float) -> float:
        return float(np.interp(excursion, m.table.y, values[:, side, region]) * ratio ** power)

    f11, f12, f22, f33 = at(c.f11, 2 / 3), at(c.f12, 1.0), at(c.f22, 4 / 3), at(c.f33, 2 / 3)
    xi_x, xi_y, xi_sp = p.creepage[index]
    return -f33 * xi_x, -f11 * xi_y - f12 * xi_sp, f12 * xi_y - f22 * xi_sp


def _patch(m: WheelsetContactModel, state: WheelsetState, index: tuple[int, int]) -> Patch:
    p = state.patches
    return Patch(normal_load=float(p.normal_load[index]),
                 creepage=tuple(float(v) for v in p.creepage[index]),  # type: ignore[arg-type]  # a tuple of three floats, built from a length-3 row
                 creep=tuple(float(v) for v in p.creep[index]),  # type: ignore[arg-type]  # a tuple of three floats, built from a length-3 row
                 linear=linear_creep(m, state, index), friction=m.friction)


def equilibrium(lateral_force: float, guess: np.ndarray | None = None
                ) -> tuple[Point, np.ndarray]:
    """Zero-yaw wheelset under ``lateral_force`` (N, outwards): the solved point and its
    unknowns [y, N_L, N_R, λ_L, λ_R, β] (a warm start for the next force)."""
    m, curvature = model()
    scales = _SCALES.copy()
    scales[1:3] = m.load_scale
    if guess is None:
        guess = np.array([m.switch_excursion or 0.0, *m.wheel_loads, 0.0, 0.0, 0.0])

    def residual(z: np.ndarray) -> np.ndarray:
        x = z * scales
        state, own = evaluate(m, x[0], 0.0, x[1:], curvature)
        return np.concatenate([[(state.force[1] + lateral_force) / m.load_scale], own])

    solution = root(residual, guess / scales, method="hybr", options={"xtol": 1e-12})
    if not solution.success or np.abs(residual(solution.x)).max() > 1e-8:
        raise RuntimeError(f"no equilibrium at F_lat = {lateral_force / LBF:.0f} lb: "
                           f"{solution.message}")
    x = solution.x * scales
    state, _ = evaluate(m, x[0], 0.0, x[1:], curvature)
    wheel = state.patches.force[0].sum(axis=0)
    point = Point(lateral_force=lateral_force, lateral=state.lateral,
                  yaw_moment=float(state.moment[2]), l_over_v=float(abs(wheel[1]) / wheel[2]),
                  flanging_wheel_work=float(state.patches.work[0].sum()),
                  tread=_patch(m, state, TREAD), flange=_patch(m, state, FLANGE))
    return point, x


@cache
def sweep() -> tuple[Point, ...]:
    """Equilibria over :data:`LATERAL_FORCES_LB`, each warm-started from the previous."""
    points, guess = [], None
    for force in LATERAL_FORCES_LB:
        point, guess = equilibrium(force * LBF, guess)
        points.append(point)
    return tuple(points)


def markdown() -> str:
    """The sweep as the table of docs/validation.md."""
    rows = ["| F_lat (lb) | λ | L/V | flange N (lb) | tread ξx | flange ξx | flange ξsp (1/m) "
            "| β_x | β_y | β | \\|F\\|/(μN) | \\|F\\|/\\|F'\\| | \\|ξx\\| for β < 3 "
            "| tread \\|F\\|/(μN) | yaw moment (ft·lb) | work (ft·lb/ft) |",
            "|" + "---|" * 16]
    for p in sweep():
        f = p.flange
        rows.append(
            f"| {p.lateral_force / LBF:,.0f} | {p.flange_share:.3f} | {p.l_over_v:.3f} | "
            f"{f.normal_load / LBF:,.0f} | {p.tread.creepage[0]:.4f} | {f.creepage[0]:.4f} | "
            f"{f.creepage[2]:.3f} | {f.beta_longitudinal:.2f} | {f.beta_lateral:.2f} | "
            f"{f.beta:.2f} | {f.saturation:.3f} | {f.creep_to_linear:.3f} | "
            f"{f.unsaturated_creepage_limit:.4f} | {p.tread.saturation:.3f} | "
            f"{p.yaw_moment / (LBF * 0.3048):,.0f} | {p.flanging_wheel_work / FT_LB_PER_FT:.1f} |")
    return "\n".join(rows)


if __name__ == "__main__":
    print(markdown())
