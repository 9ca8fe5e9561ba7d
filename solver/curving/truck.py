"""Steady curving of one truck under a half carbody (MIT report App. H, eqs. H-1..H-9).

Degrees of freedom (H.1.1), in the truck reference frame (the chord through the track
centre line at the two wheelsets): lateral excursion y_i and angle of attack ψ_i of the
lead (i = 1, x = +b) and trailing (x = -b) wheelset, truck lateral y_T and yaw ψ_T, and the
lateral displacement y_cs of the carbody at the secondary connection. Seen from the truck
reference the local track tangent at wheelset i is turned by ∓b/R, and the carbody chord
by s·l_s/R at the truck centre (s = +1 front, -1 rear truck): these are the curvature
inputs. The suspension is the generic truck of ``solver.mechanics.truck`` (secondary
lateral, interaxle and forced-steering linkages with their offsets), whose generalized
forces -K(q - q_m) enter the equilibrium, q_m the wheelset misalignments (H-8, H-9); the
primary springs are the piecewise-linear ones of ``solver.curving.suspension`` (H.1.2);
the secondary yaw is the breakaway element of Fig. H.7: torque ks_ψ·Δψ limited to ±T_b.
Cant deficiency loads each body with m·g·φ_d and the coupler adds a lateral force on the
half carbody (B vector, eq. H-6). The wheel/rail forces come from
``solver.curving.wheelset``.
The unknowns of both wheelsets and the truck are solved together by Newton's method with
continuation in curvature from tangent track; the Jacobian is exact, the contact block's
included (``solver.curving.tangents``), and residual, Jacobian and iteration are compiled
(``solver.curving.truck_kernel``), with MINPACK hybrj and Levenberg-Marquardt on the same
Jacobian as fallbacks.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from scipy.optimize import root

from solver.curving.suspension import lateral_law, longitudinal_law
from solver.curving.track import Curve
from solver.curving.truck_kernel import newton, truck_jacobian, truck_residual
from solver.curving.wheelset import (
    WheelsetContactModel,
    WheelsetState,
    evaluate,
    initial_unknowns,
)
from solver.mechanics.assembly import SystemBuilder
from solver.mechanics.truck import TruckCoordinates, add_suspension
from solver.spec import VehicleSpec
from solver.spec.vehicle import GRAVITY

COORDINATES = ["wheelset1.lateral", "wheelset1.yaw", "wheelset2.lateral", "wheelset2.yaw",
               "truck.lateral", "truck.yaw", "carbody.lateral", "carbody.yaw"]
"""Suspension coordinates (truck reference); carbody yaw is the prescribed chord angle."""

BREAKAWAY_SMOOTHING = 1e-3
"""Relative width of the rounded corners of the breakaway characteristic (Fig. H.7),
``solver.curving.smoothing.compact_clip``: exactly k·Δψ within T_b - w/2, exactly ±T_b
beyond T_b + w/2 (the Coulomb elements of the assembled curving, the same rounding)."""
LENGTH_SCALE = 1e-3
ANGLE_SCALE = 1e-3
NEWTON_TOLERANCE = 1e-10
"""Largest scaled residual of a converged equilibrium."""
LATERAL_STEP = 8.0
"""Largest Newton step of a lateral displacement, in units of LENGTH_SCALE (8 mm, about a
flange clearance): from tangent track the tread's linear response overshoots the flange
by several clearances, and the contact-mode residual then saturates."""


class CurvingConvergenceError(RuntimeError):
    """The equilibrium was not found; ``residual`` is the largest scaled residual left."""

    def __init__(self, message: str, residual: float):
        self.residual = residual
        super().__init__(f"{message} (largest scaled residual {residual:.3g})")


@dataclass(frozen=True)
class TruckInputs:
    """External inputs of one truck besides the curve (B vector of eq. H-6, H-8, H-1..H-3).

    misalignment: resting offsets (y1m m, ψ1m rad, y2m m, ψ2m rad) of the wheelsets in the
    truck (Fig. H.8). carbody_lateral_force: coupler (buff/draft) or front/rear coupling
    force on the half carbody at the secondary, N. carbody_yaw: carbody yaw beyond the
    chord angle (front/rear coupling, H-1), rad.
    """

    misalignment: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)
    carbody_lateral_force: float = 0.0
    carbody_yaw: float = 0.0


def suspension_stiffness(spec: VehicleSpec, sign: int) -> np.ndarray:
    """K over COORDINATES: secondary lateral and linkages (primary and secondary yaw are
    the nonlinear elements of the curving model)."""
    builder = SystemBuilder(COORDINATES)
    u, zero = builder.unit, builder.zero()
    coords = TruckCoordinates(
        sign=sign, y1=u(COORDINATES[0]), psi1=u(COORDINATES[1]), y2=u(COORDINATES[2]),
        psi2=u(COORDINATES[3]), yt=u(COORDINATES[4]), psit=u(COORDINATES[5]),
        truck_roll=zero, carbody_lateral=u(COORDINATES[6]), carbody_yaw=u(COORDINATES[7]),
        carbody_roll=zero,
    )
    add_suspension(builder, coords, spec, linear_primary=False, secondary_yaw=False)
    return builder.build().stiffness


@dataclass(frozen=True)
class TruckState:
    """Solved equilibrium of one truck."""

    wheelsets: tuple[WheelsetState, WheelsetState]
    truck_lateral: float
    truck_yaw: float
    carbody_lateral: float
    secondary_torque: float
    suspension_forces: np.ndarray  # generalized forces on COORDINATES[:7]
    residual: float
    continuation_steps: int
    unknowns: np.ndarray  # the scaled unknowns x of the solver (a warm start's ``start``)


class TruckCurving:
    """The equations of one truck on a curve; ``solve()`` returns a :class:`TruckState`."""

    def __init__(self, spec: VehicleSpec, curve: Curve, sign: int,
                 contact: WheelsetContactModel, inputs: TruckInputs = TruckInputs()):
        self.spec, self.curve, self.sign, self.contact = spec, curve, sign, contact
        self.inputs = inputs
        body, weight = spec.carbody, GRAVITY * curve.cant_deficiency
        self._unbalanced = weight * np.array(
            [spec.wheelset.mass, spec.truck.mass, 0.5 * (body.mass + body.payload_mass)])
        """Cant-deficiency forces m·g·φ_d on a wheelset, the truck and the half carbody."""
        self.stiffness = suspension_stiffness(spec, sign)
        self.n_contact = contact.unknowns
        per = 2 + self.n_contact
        self.size = 2 * per + 3
        self._scales = self._variable_scales()
        load, b = self.contact.load_scale, spec.truck.half_wheelbase
        rows = np.ones(self.size)
        rows[[0, per, 2 * per, 2 * per + 2]] = 1 / load
        rows[[1, per + 1, 2 * per + 1]] = 1 / (load * b)
        """Scaling of each equation (rows): forces by the wheel load, moments by load × b,
        the wheelsets' own residuals are scaled already."""
        self._laterals = np.array([0, per, 2 * per, 2 * per + 2])
        """Positions of the lateral displacements (wheelsets, truck, carbody) in x."""
        suspended = np.array([0, 1, per, per + 1, 2 * per, 2 * per + 1, 2 * per + 2])
        """Positions in x of the unknowns that COORDINATES[:7] are (y, ψ of both
        wheelsets, truck y and ψ, carbody y)."""
        curvature_q = np.array([0.0, -b, 0.0, b, 0.0, 0.0, 0.0,
                                sign * body.truck_center_half_distance])
        offset_q = -np.array([*inputs.misalignment, 0.0, 0.0, 0.0, -inputs.carbody_yaw])
        """q = z[suspended] (+ the chord yaw) + κ·curvature_q + offset_q: the local track
        tangent at each wheelset turned by ∓b/R, the carbody chord by s·l_s/R, minus the
        misalignments."""
        external = np.array([self._unbalanced[0], 0.0, self._unbalanced[0], 0.0,
                             self._unbalanced[1], 0.0,
                             self._unbalanced[2] + inputs.carbody_lateral_force])
        """External forces on the suspended equations."""
        sec, lateral, longitudinal = (spec.secondary, lateral_law(spec.primary),
                                      longitudinal_law(spec.primary))
        self._truck = (
            self._scales, rows, rows[:, None] * self._scales[None, :], suspended,
            curvature_q, offset_q, external, self.stiffness, b, spec.primary.half_spacing,
            lateral.rates, lateral.breakpoints, lateral.width, longitudinal.rates,
            longitudinal.breakpoints, longitudinal.width, sec.yaw_stiffness,
            sec.yaw_breakaway_torque, BREAKAWAY_SMOOTHING * max(sec.yaw_breakaway_torque, 1.0))
        """The fixed data of the compiled equations (solver.curving.truck_kernel.TRUCK_FIELDS)."""

    def _variable_scales(self) -> np.ndarray:
        load = self.contact.wheel_loads.mean()
        contact = [load, load, 1.0, 1.0, ANGLE_SCALE] + [LENGTH_SCALE] * (self.n_contact - 5)
        wheelset = [LENGTH_SCALE, ANGLE_SCALE, *contact]
        return np.array(wheelset * 2 + [LENGTH_SCALE, ANGLE_SCALE, LENGTH_SCALE])

    def _equations(self, x: np.ndarray, curvature: float, with_jacobian: bool
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Scaled residuals, their Jacobian (if asked) and the suspension forces
        (generalized on COORDINATES[:7], then the secondary torque), one compiled call."""
        residual, suspension = np.empty(self.size), np.empty(8)
        jac = np.empty((self.size, self.size))
        x = np.ascontiguousarray(x, dtype=float)
        if with_jacobian:
            truck_jacobian(self.contact.kernel, self._truck, x, curvature, residual, jac,
                           suspension)
        else:
            truck_residual(self.contact.kernel, self._truck, x, curvature, residual, suspension)
        return residual, jac, suspension

    def residual(self, x: np.ndarray, curvature: float) -> np.ndarray:
        """Scaled residuals of all equations at scaled unknowns ``x``."""
        return self._equations(x, curvature, False)[0]

    def residual_and_jacobian(self, x: np.ndarray, curvature: float
                              ) -> tuple[np.ndarray, np.ndarray]:
        """Residuals and their exact Jacobian over ``x`` (the suspension's stiffness
        matrix, primary spring slopes and breakaway slope; each wheelset's contact block
        from :func:`solver.curving.wheelset.jacobian`), one compiled call."""
        residual, jac, _ = self._equations(x, curvature, True)
        return residual, jac

    def state(self, x: np.ndarray, curvature: float) -> TruckState:
        """The truck's state (wheelset contact states for the results) at ``x``."""
        z = x * self._scales
        per = 2 + self.n_contact
        w1, w2, (yt, psit, ycs) = z[:per], z[per:2 * per], z[2 * per:]
        states = [evaluate(self.contact, w[0], w[1], w[2:], curvature)[0] for w in (w1, w2)]
        residual, _, suspension = self._equations(x, curvature, False)
        return TruckState((states[0], states[1]), yt, psit, ycs, float(suspension[7]),
                          suspension[:7].copy(), float(np.abs(residual).max()), 0, x.copy())

    def initial_guess(self) -> np.ndarray:
        wheelset = np.concatenate([[0.0, 0.0], initial_unknowns(self.contact)])
        z = np.concatenate([wheelset, wheelset, [0.0, 0.0, 0.0]])
        result: np.ndarray = z / self._scales
        return result

    def _root(self, x: np.ndarray, curvature: float) -> tuple[np.ndarray, float]:
        """Newton's method with the Jacobian of :meth:`residual_and_jacobian` and a
        backtracking line search; MINPACK hybrj (same Jacobian), then Levenberg-Marquardt,
        if it stalls. Returns the solution and its largest residual."""
        x_new, worst = self._newton(x, curvature)
        if worst < NEWTON_TOLERANCE:
            return x_new, worst
        def fun(v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
            return self.residual_and_jacobian(v, curvature)
        best = (x_new, worst)
        for method in ("hybr", "lm"):
            solution = root(fun, x, jac=True, method=method, options={"xtol": 1e-12})
            worst = float(np.abs(solution.fun).max())
            best = min(best, (solution.x, worst), key=lambda pair: pair[1])
            if worst < NEWTON_TOLERANCE:
                break
        return best

    def _newton(self, x: np.ndarray, curvature: float, max_iterations: int = 30
                ) -> tuple[np.ndarray, float]:
        """Newton's method with the lateral step cap and line search, compiled
        (:func:`solver.curving.truck_kernel.newton`)."""
        solution, worst = newton(self.contact.kernel, self._truck,
                                 np.ascontiguousarray(x, dtype=float), curvature,
                                 self._laterals, LATERAL_STEP, NEWTON_TOLERANCE,
                                 max_iterations)
        return solution, float(worst)

    def _jump(self, x: np.ndarray, target: float, tolerance: float, reached: float,
              steps: int) -> tuple[np.ndarray, int]:
        """Direct solves at the target curvature from the last equilibrium and a flanging
        guess; raises :class:`CurvingConvergenceError` if neither converges."""
        worst = np.inf
        for start in (x, self.flanging_guess()):
            solution, residual = self._root(start, target)
            worst = min(worst, residual)
            if worst < tolerance:
                return solution, steps + 1
        raise CurvingConvergenceError(
            f"no equilibrium beyond curvature {reached:.5g} 1/m towards {target:.5g} 1/m, "
            "nor by a direct solve", worst)

    def flanging_guess(self) -> np.ndarray:
        """Lead wheelset in two-point contact at the flange clearance, the rest centred."""
        z = self.initial_guess() * self._scales
        y_sw = self.contact.switch_excursion or 0.0
        b, kappa = self.spec.truck.half_wheelbase, self.curve.curvature
        z[0], z[1], z[4] = y_sw, b * kappa, 0.5
        z[-3] = 0.5 * y_sw
        result: np.ndarray = z / self._scales
        return result

    def solve(self, tolerance: float = NEWTON_TOLERANCE, first_step: float = 3e-3,
              smallest_fraction: float = 1 / 256, start: np.ndarray | None = None
              ) -> TruckState:
        """Continuation in curvature from tangent track: steps of at most ``first_step``
        (1/m, about a 5° curve) that grow by half after a success and halve after a
        failure. If the path ends (a fold: the equilibrium jumps to another branch), the
        full curvature is tried directly from the last equilibrium and from a flanging
        guess before giving up. ``start`` (the scaled unknowns of a neighbouring
        equilibrium, :attr:`TruckState.unknowns`): Newton's method at the full curvature
        from there first (a warm start along a study axis); the continuation runs only if
        that does not converge. On tangent track (zero curvature) the equilibrium is
        solved directly from the centred and the flanging guess."""
        target = self.curve.curvature
        if start is not None and start.shape == (self.size,):
            solution, worst = self._newton(start, target)
            if worst < tolerance:
                return self._checked(solution, target, 1)
        x, reached, steps = self.initial_guess(), 0.0, 0
        if target == 0:  # tangent track: no continuation, a direct solve (misalignment)
            x, steps = self._jump(x, target, tolerance, reached, steps)
        step = min(target, first_step)
        while reached < target * (1 - 1e-12):
            trial = min(target, reached + step)
            solution, worst = self._root(x, trial)
            if worst < tolerance:
                x, reached, steps = solution, trial, steps + 1
                step *= 1.5
                continue
            step /= 2
            if step < smallest_fraction * target:
                x, steps = self._jump(x, target, tolerance, reached, steps)
                break
        return self._checked(x, target, steps)

    def _checked(self, x: np.ndarray, curvature: float, steps: int) -> TruckState:
        state = self.state(x, curvature)
        if state.residual > 1e-6:
            raise CurvingConvergenceError("equilibrium residual too large", state.residual)
        return replace(state, continuation_steps=steps)

