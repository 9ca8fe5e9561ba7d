"""Steady-state curving as the equilibrium of an assembled vehicle model (issue 26).

Coordinates q are the model's own ones measured from the curved track: each body's lateral
offset from the track centre line at its c.g., its yaw from the local tangent (a
wheelset's angle of attack), its longitudinal displacement from the radial position. On a
curve of signed curvature κ the suspension sees the bodies' absolute displacements in the
frame of the vehicle centre's tangent, q + κ·g with, per body at (x_b, y_b) (App. H.1.1's
convention: curving to the right for κ > 0, the left rail outer):
    lateral  -x_b²/2,   yaw  -x_b,   longitudinal  y_b·x_b
(the local tangent at x_b is turned by -κ x_b and the centre line is offset by -κ x_b²/2;
each wheelset's radial yaw relative to its frame, -κ a_x, is the difference of two such
terms). The equilibrium of every coordinate and every wheelset's contact unknowns
(``solver.curving.wheelset``: wheel loads, flange shares, spin, rails) is
    -K (q + κ g - q_m) + Σ_nonlinear + Q_contact(q, c; κ) + Q_unbalanced = 0,
    r_w(q, c; κ) = 0 per wheelset,
with K the assembled linear elements (their steering offsets included), q_m the resting
offsets of misaligned wheelsets (App. H-8, H-9, Fig. H.8: the suspension sees a wheelset's
displacement less its misalignment, the contact the displacement itself), the nonlinear
elements of ``solver.assembly.elements`` at their state (Σ_nonlinear, each -eᵀ f(e·(q + κg
- q_m))): a Coulomb element (k in series with a slider, force limited to ±F, MIT Fig.
H.7's breakaway; a named spring turned into one by a :class:`Breakaway`) stuck or sliding
as the curve is entered quasi-statically from tangent track, a clearance's stop engaged
once its gap is closed (its inner stiffness is linear, in K), the wheel/rail force and yaw
moment of each wheelset from its contact table and creep law (App. F, G:
``solver.curving.wheelset``, flanging through the table's contact-mode condition) and the
unbalanced lateral force m·g·φ_d at each body's c.g. The Jacobian is exact (the contact
blocks from ``solver.curving.tangents``); residual and Jacobian are one compiled call
(``solver.assembly.curving_kernel``), and so is Newton's method with the App. H step cap
on the wheelsets and line search; scipy's MINPACK hybrj on the same Jacobian as a
fallback, continuation in curvature from tangent track (``solver.curving.truck``'s
scheme); iterates with a wheelset beyond its contact table are rejected.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import cached_property
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import root

from solver.assembly.bodies import POSE
from solver.assembly.curving_kernel import (
    CLEARANCE,
    COULOMB,
    element_force,
    equations,
    newton,
    residuals,
)
from solver.assembly.elements import Breakaway, Clearance, Coulomb, SpringDamper
from solver.assembly.model import VehicleModel
from solver.contact.tables import pair_constraints
from solver.creep.compiled import law_index
from solver.curving.analysis import hertz_coefficient_set, power_balance_error
from solver.curving.contact import ContactArrays
from solver.curving.result import ElementCondition, ElementType
from solver.curving.track import Curve
from solver.curving.truck import (
    ANGLE_SCALE,
    BREAKAWAY_SMOOTHING,
    LATERAL_STEP,
    LENGTH_SCALE,
    NEWTON_TOLERANCE,
    CurvingConvergenceError,
)
from solver.curving.wheelset import WheelsetContactModel, WheelsetState, evaluate
from solver.spec.vehicle import GRAVITY

Array = NDArray[np.float64]
TRANSLATIONS = ("longitudinal", "lateral", "vertical")
POLISH_TOLERANCE = 1e-13
"""Largest scaled residual Newton aims at on the last continuation step (round-off
permitting; NEWTON_TOLERANCE is enough to accept it): the power balance F-33 of the result
is then good to ~1e-11."""

TRUCK_FIRST_STEP = 3e-3
"""First continuation step of one truck (two wheelsets), 1/m: ``solver.curving.truck``'s."""
VEHICLE_FIRST_STEP = 1e-3
"""First continuation step of a whole vehicle (four or six wheelsets), 1/m. From tangent
track a 3e-3 step (R ≈ 330 m at once) takes every wheelset from the tread to its flange in
one Newton solve; Newton stalls on the contact-mode corners, MINPACK's fallback often ends
beyond a contact table, and the step is halved after both have been paid for. From 1e-3
the solves of the validation curves (600 and 300 m, 0 and 0.1 rad, both directions) end
in the same equilibria (to 1e-12 of the scaled unknowns) in 37 % fewer evaluations over
the four whole-vehicle families (docs/benchmarks.md, "Assembled curving")."""


CLEARANCE_SMOOTHING = 1e-3
"""Width of a clearance stop's rounded corner past the gap, relative to the gap
(``solver.assembly.curving_kernel``: the stop touches only past the gap, exactly)."""


@dataclass(frozen=True)
class ElementState:
    """A nonlinear element at the equilibrium: its stretch s = e·(q + κg - q_m) (m or rad),
    its force (the characteristic's, N or N·m, tension positive: k_0·s plus the stop's for a
    clearance) and its state, ``stuck``/``sliding`` (Coulomb: |k·s| ≤ F or beyond) or
    ``open``/``closed`` (clearance: |s| ≤ g or beyond)."""

    name: str
    kind: ElementType
    stretch: float
    force: float
    state: ElementCondition


@dataclass(frozen=True)
class CurvingState:
    """A solved equilibrium: coordinates (track-relative, SI) and every wheelset's contact,
    in the order of the model's contacts (the first is the lead wheelset)."""

    coordinates: dict[str, float]
    wheelsets: tuple[WheelsetState, ...]
    residual: float
    continuation_steps: int
    power_balance_error: float
    unknowns: Array | None = None
    """The scaled unknowns of the equilibrium (a warm start for a neighbouring one)."""
    elements: tuple[ElementState, ...] = ()
    """The model's Coulomb and clearance elements, in the model's order."""

    @property
    def flanging_wheel_work(self) -> float:
        """Work of the lead wheelset's outer (left) wheel, N·m/m (F-32)."""
        return float(self.wheelsets[0].patches.work[0].sum())

    @property
    def total_work(self) -> float:
        return float(sum(w.patches.work.sum() for w in self.wheelsets))

    @property
    def lead_angle_of_attack(self) -> float:
        return self.wheelsets[0].yaw

    def l_over_v(self, wheelset: int = 0, side: int = 0) -> float:
        """|F_y|/F_z of one wheel (side 0 left, 1 right)."""
        force = self.wheelsets[wheelset].patches.force[side].sum(axis=0)
        return float(abs(force[1]) / force[2])


def load_shift(model: VehicleModel, cant_deficiency: float, contact_half_distance: float
               ) -> float:
    """ΔV per wheel of the cant-deficiency overturning moment Σ m_b·g·φ_d·h_b shared equally
    by the wheelsets, 2a apart (the App. H-18..H-24 reading of ``solver.curving.analysis``
    over the model's bodies), N."""
    moment = sum(GRAVITY * cant_deficiency * body.inertia.get("lateral", 0.0) * body.height
                 for body in model.bodies if "lateral" in body.dofs)
    return moment / len(model.contacts) / (2 * contact_half_distance)


def profile_contact(wheel: str, rail: str, axle_load: float, shift: float = 0.0, *,
                    friction: float, creep_fraction: float = 1.0,
                    rail_stiffness: float | None = None,
                    creep_law: str = "mit-heuristic") -> WheelsetContactModel:
    """The wheelset contact model of a built-in (or file) profile pair on its default track
    layout: constraint table, Kalker coefficients of the Hertz ellipses at the static wheel
    load, wheel loads axle_load/2 ± ``shift`` (left outer on a right-hand curve), rigid
    rails unless ``rail_stiffness`` (N/m per rail); ``creep_law`` a name of
    ``solver.creep.compiled.COMPILED_LAWS``."""
    table = pair_constraints(wheel, rail)
    return WheelsetContactModel(
        table=table,
        coefficients=hertz_coefficient_set(wheel, rail, table, axle_load / 2, creep_fraction),
        friction=friction, wheel_loads=axle_load / 2 + np.array([shift, -shift]),
        drive_torque=0.0, rail_stiffness=rail_stiffness,
        switch_excursion=table.flange_contact_displacement(), arrays=ContactArrays.of(table),
        creep_law=law_index(creep_law))


class AssembledCurving:
    """The curving equations of ``model`` on ``curve`` (``direction`` +1: curving right,
    as App. H; -1 the mirror curve); ``contact`` the wheelset contact model (the same for
    every wheelset: table, creep law, wheel loads, drive torque); ``breakaways`` named
    springs of the model turned into Coulomb elements (``VehicleModel.with_breakaways``);
    ``extra_forces``
    generalised forces on named coordinates (N, N·m); ``misalignment`` resting offsets
    q_m of named coordinates (m, rad): the elements see q + κg - q_m, the contact q
    (App. H-8, H-9's wheelset misalignment when the coordinates are a wheelset's lateral
    and yaw, Fig. H.8)."""

    def __init__(self, model: VehicleModel, contact: WheelsetContactModel, curve: Curve,
                 direction: int = 1, breakaways: Sequence[Breakaway] = (),
                 extra_forces: Mapping[str, float] | None = None,
                 misalignment: Mapping[str, float] | None = None):
        self.model = model.with_breakaways(breakaways)
        self.contact, self.curve = contact, curve
        self.curvature = direction / curve.radius
        n, self.per = len(model.dofs), contact.unknowns
        self.n = n
        self.size = n + self.per * len(model.contacts)
        self._wheelset_dofs = [(model.dofs.index(f"{c.wheelset}.lateral"),
                                model.dofs.index(f"{c.wheelset}.yaw")) for c in model.contacts]
        self._external = self._unbalanced(direction * curve.cant_deficiency)
        for name, force in (extra_forces or {}).items():
            self._external[model.dofs.index(name)] += force
        self._offset = np.zeros(n)
        for name, offset in (misalignment or {}).items():
            self._offset[model.dofs.index(name)] += offset
        self._scales, self._rows = self._scalings()

    @cached_property
    def geometry(self) -> Array:
        """g of the module docstring: q_absolute = q + κ g."""
        g = np.zeros(self.n)
        for body in self.model.bodies:
            x, y = body.location
            for coordinate, value in (("lateral", -x * x / 2), ("yaw", -x),
                                      ("longitudinal", y * x)):
                if coordinate in body.dofs:
                    g[self.model.dofs.index(body.dof(coordinate))] = value
        return g

    @cached_property
    def _nonlinear(self) -> tuple[SpringDamper, ...]:
        """The elements with a nonlinear part: Coulomb elements of finite limit, clearances
        with a gap and a stop."""
        return tuple(e for e in self.model.elements
                     if (isinstance(e, Coulomb) and e.limit < np.inf)
                     or (isinstance(e, Clearance) and e.gap > 0 and e.stop_stiffness > 0))

    @cached_property
    def _linear(self) -> tuple[Array, Array, NDArray[np.int64], Array, Array, Array]:
        """K of the linear elements and parts (a clearance's inner stiffness); rows, type
        codes, stiffnesses, limits and roundings of the nonlinear ones."""
        nonlinear = {id(e) for e in self._nonlinear}

        def linear_part(e: SpringDamper) -> float:
            """A clearance's inner stiffness; a Coulomb element of infinite limit stuck."""
            if isinstance(e, Coulomb):
                return 0.0 if id(e) in nonlinear else e.stiffness
            return e.stiffness if id(e) in nonlinear else e.linear_stiffness

        linear = [(e, linear_part(e)) for e in self.model.elements if linear_part(e)]
        rows = self.model.rows([e.spring_deflection for e, _ in linear])
        stiffness = rows.T @ (np.array([k for _, k in linear])[:, None] * rows)
        elements = self._nonlinear
        element_rows: Array = self.model.rows([e.spring_deflection for e in elements]
                                              ).reshape(len(elements), self.n)
        codes = [_kernel_code(e) for e in elements]
        kinds = np.array([code for code, _, _ in codes], dtype=np.int64)
        k = np.array([stiffness for _, stiffness, _ in codes])
        limits = np.array([limit for _, _, limit in codes])
        widths: Array = np.where(kinds == COULOMB, BREAKAWAY_SMOOTHING * np.maximum(limits, 1.0),
                          CLEARANCE_SMOOTHING * limits)
        return stiffness, element_rows, kinds, k, limits, widths

    def _unbalanced(self, cant_deficiency: float) -> Array:
        """Generalised force of m_b·g·φ_d along y at each body's c.g."""
        force = np.zeros(self.n)
        lateral = POSE.index("lateral")
        for body in self.model.bodies:
            mass = body.inertia.get("lateral", 0.0)
            force += self.model.motions[body.name][lateral] * mass * GRAVITY * cant_deficiency
        return force

    def _scalings(self) -> tuple[Array, Array]:
        """Variable scales (lengths 1 mm, angles 1 mrad, loads the static wheel load) and
        equation scales (forces by the wheel load, moments by load × 1 m)."""
        load = self.contact.load_scale
        scales, rows = np.empty(self.size), np.empty(self.size)
        for i, name in enumerate(self.model.dofs):
            translation = name.rsplit(".", 1)[1] in TRANSLATIONS
            scales[i] = LENGTH_SCALE if translation else ANGLE_SCALE
            rows[i] = 1 / load
        own = [load, load, 1.0, 1.0, ANGLE_SCALE] + [LENGTH_SCALE] * (self.per - 5)
        scales[self.n:] = np.tile(own, len(self.model.contacts))
        rows[self.n:] = 1.0
        return scales, rows

    def _contact_slice(self, w: int) -> slice:
        return slice(self.n + w * self.per, self.n + (w + 1) * self.per)

    @cached_property
    def _data(self) -> tuple[Any, ...]:
        """The fixed data of the compiled equations (``curving_kernel.FIELDS``)."""
        stiffness, element_rows, kinds, k, limits, widths = self._linear
        lateral, yaw = (np.array(column, dtype=np.int64)
                        for column in zip(*self._wheelset_dofs))
        return (self._scales, self._rows, self._rows[:, None] * self._scales[None, :],
                np.ascontiguousarray(stiffness), self.geometry, self._offset, self._external,
                np.ascontiguousarray(element_rows), kinds, k, limits, widths, lateral, yaw,
                self.per)

    def residual_and_jacobian(self, x: Array, curvature: float) -> tuple[Array, Array]:
        """Scaled residuals at scaled unknowns x and their exact Jacobian d/dx, one compiled
        call (``solver.assembly.curving_kernel``)."""
        residual, jac = np.empty(self.size), np.empty((self.size, self.size))
        equations(self.contact.kernel, self._data,
                  np.ascontiguousarray(x, dtype=float), float(curvature), residual, jac)
        return residual, jac

    def residual(self, x: Array, curvature: float) -> Array:
        """The scaled residuals of :meth:`residual_and_jacobian` alone (a quarter of the
        cost: the wheelsets' outputs without their tangents)."""
        residual = np.empty(self.size)
        residuals(self.contact.kernel, self._data, np.ascontiguousarray(x, dtype=float),
                  float(curvature), residual)
        return residual

    def initial_guess(self) -> Array:
        """Tangent-track start: centred bodies, static wheel loads, tread contact."""
        u = np.zeros(self.size)
        start = [*self.contact.wheel_loads, 0.0, 0.0, 0.0] + [0.0] * (self.per - 5)
        for w in range(len(self.model.contacts)):
            u[self._contact_slice(w)] = start
        result: Array = u / self._scales
        return result

    @cached_property
    def _laterals(self) -> Array:
        """Positions of the wheelsets' lateral displacements: the coordinates whose Newton
        step is capped (the tread's linear response overshoots the flange); the other
        bodies' offsets (a carbody's chord offset κl²/2 is ~0.1 m) are not."""
        return np.array([iy for iy, _ in self._wheelset_dofs], dtype=int)

    @cached_property
    def _table_reach(self) -> float:
        """Largest wheelset excursion the contact table covers, m."""
        return float(np.abs(self.contact.table.y).max())

    def _on_table(self, x: Array) -> bool:
        """Every wheelset within the contact table (beyond it the tables are extrapolated:
        a wheel off its rail, not an equilibrium)."""
        lateral = x[self._laterals] * self._scales[self._laterals]
        return bool(np.abs(lateral).max() < self._table_reach)

    def _newton(self, x: Array, curvature: float, max_iterations: int = 30,
                tolerance: float = NEWTON_TOLERANCE) -> tuple[Array, float]:
        """Newton's method, lateral steps capped at LATERAL_STEP (scaled), backtracking
        until the squared residual decreases with every wheelset on its table (one compiled
        loop, ``solver.assembly.curving_kernel.newton``)."""
        solution, worst = newton(self.contact.kernel, self._data,
                                 np.ascontiguousarray(x, dtype=float), float(curvature),
                                 self._laterals, LATERAL_STEP, self._table_reach, tolerance,
                                 max_iterations)
        return solution, float(worst)

    def _root(self, x: Array, curvature: float, tolerance: float = NEWTON_TOLERANCE
              ) -> tuple[Array, float]:
        """Newton (aiming at ``tolerance``), then MINPACK hybrj on the same Jacobian if
        Newton stalls above NEWTON_TOLERANCE (its function calls the residuals alone)."""
        solution, worst = self._newton(x, curvature, tolerance=tolerance)
        if worst < NEWTON_TOLERANCE:
            return solution, worst
        fallback = root(lambda v: self.residual(v, curvature), x,
                        jac=lambda v: self.residual_and_jacobian(v, curvature)[1],
                        method="hybr", options={"xtol": 1e-12})
        fallback_worst = float(np.abs(fallback.fun).max())
        if fallback_worst < worst and self._on_table(fallback.x):
            return fallback.x, fallback_worst
        return solution, worst

    def solve(self, first_step: float | None = None, smallest_fraction: float = 1 / 256,
              start: Array | None = None) -> CurvingState:
        """Continuation in |κ| from tangent track, steps of at most ``first_step`` (1/m;
        default :data:`TRUCK_FIRST_STEP` for one truck's two wheelsets, App. H's scheme,
        :data:`VEHICLE_FIRST_STEP` for a whole vehicle) growing by half after a success and
        halving after a failure; raises
        :class:`CurvingConvergenceError` with the curvature reached if the path ends.
        ``start`` (:attr:`CurvingState.unknowns` of a neighbouring equilibrium, e.g. the
        previous point of a study): Newton at the full curvature from there first, the
        continuation only if that does not converge (as ``solver.curving.truck``'s warm
        start; where the equilibrium is not unique it stays on the neighbour's branch)."""
        target = self.curvature
        if start is not None and start.shape == (self.size,) and self._on_table(start):
            solution, worst = self._root(start, target, POLISH_TOLERANCE)
            if worst < NEWTON_TOLERANCE:
                return self.state(solution, 1, worst)
        if first_step is None:
            first_step = (TRUCK_FIRST_STEP if len(self.model.contacts) <= 2
                          else VEHICLE_FIRST_STEP)
        x, reached, steps = self.initial_guess(), 0.0, 0
        step = min(abs(target), first_step)
        worst = 0.0
        while abs(reached) < abs(target) * (1 - 1e-12):
            trial = np.sign(target) * min(abs(target), abs(reached) + step)
            final = trial == target
            solution, worst = self._root(x, trial, POLISH_TOLERANCE if final else
                                         NEWTON_TOLERANCE)
            if worst < NEWTON_TOLERANCE:
                x, reached, steps = solution, trial, steps + 1
                step *= 1.5
                continue
            step /= 2
            if step < smallest_fraction * abs(target):
                raise CurvingConvergenceError(
                    f"no equilibrium beyond curvature {reached:.5g} 1/m towards "
                    f"{target:.5g} 1/m (continuation step below {step:.3g} 1/m)", worst)
        if target == 0.0:
            x, worst = self._root(x, 0.0, POLISH_TOLERANCE)
            if worst >= NEWTON_TOLERANCE:
                raise CurvingConvergenceError("no tangent-track equilibrium", worst)
        return self.state(x, steps, worst)

    def state(self, x: Array, steps: int = 0, residual: float | None = None
              ) -> CurvingState:
        """The equilibrium's coordinates and wheelset contact states at scaled x
        (``residual``: its largest scaled residual, if known)."""
        u = x * self._scales
        if residual is None:
            residual = float(np.abs(self.residual_and_jacobian(x, self.curvature)[0]).max())
        wheelsets = tuple(
            evaluate(self.contact, u[iy], u[ipsi], u[self._contact_slice(w)],
                     self.curvature)[0]
            for w, (iy, ipsi) in enumerate(self._wheelset_dofs))
        return CurvingState(
            coordinates=dict(zip(self.model.dofs, u[:self.n].tolist())),
            wheelsets=wheelsets, residual=residual,
            continuation_steps=steps,
            power_balance_error=power_balance_error(wheelsets, self.curvature,
                                                    self.contact.drive_torque),
            unknowns=x.copy(), elements=self.element_states(u[:self.n]))

    def element_states(self, q: Array) -> tuple[ElementState, ...]:
        """Every Coulomb and clearance element of the model at track-relative coordinates
        q: stretch, force (the rounded characteristic the equilibrium uses) and state."""
        _, _, kinds, k, limits, widths = self._linear
        absolute = q + self.curvature * self.geometry - self._offset
        nonlinear = {e.name: i for i, e in enumerate(self._nonlinear)}
        states = []
        for element in self.model.elements:
            if not isinstance(element, Coulomb | Clearance):
                continue
            stretch = float(self.model.rows([element.spring_deflection])[0] @ absolute)
            i = nonlinear.get(element.name)
            if isinstance(element, Coulomb):
                force = (element.spring_force(stretch) if i is None else float(
                    element_force(kinds[i], stretch, k[i], limits[i], widths[i])[0]))
                state: ElementCondition = "sliding" if element.sliding(stretch) else "stuck"
                states.append(ElementState(element.name, "coulomb", stretch, force, state))
                continue
            force = element.linear_stiffness * stretch if i is None else (
                element.stiffness * stretch
                + float(element_force(kinds[i], stretch, k[i], limits[i], widths[i])[0]))
            state = "closed" if element.gap == 0 or element.closed(stretch) else "open"
            states.append(ElementState(element.name, "clearance", stretch, force, state))
        return tuple(states)


def _kernel_code(element: SpringDamper) -> tuple[int, float, float]:
    """The curving kernel's type code, stiffness and limit of a nonlinear element: a
    Coulomb element's stick stiffness and slip limit F, a clearance's stop stiffness and
    gap g."""
    if isinstance(element, Coulomb):
        return COULOMB, element.stiffness, element.limit
    if isinstance(element, Clearance):
        return CLEARANCE, element.stop_stiffness, element.gap
    raise TypeError(f"element {element.name!r} is not a Coulomb or clearance element")
