"""Nonlinear time-domain hunting of an assembled vehicle, for every family (issue 25).

``NonlinearVehicle.of(spec)`` joins the family's ``VehicleModel`` (its suspension matrices)
with nonlinear wheel/rail forces per wheelset (``solver.assembly.nonlinear_kernel``: contact
geometry from a table or from the linear constants, a saturating creep law, a flange spring);
``simulate`` runs it at constant speed on tangent track and returns the wagon's
``solver.nonlinear.simulation.SimulationResult``. The model is built so that its Jacobian
about centred running is the assembled linear system of the same geometry
(``NonlinearVehicle.linear_system``): with ``geometry="table"`` the linear constants λ, δ0,
Δ, σ are those of the table's centre (``ConstraintTable.centre_coefficients``).

Families (their assemblies in ``solver.families``): the MIT generic-truck vehicle (App. E,
``vehicle15``; ``truck6`` on request), the road locomotives (loco17/loco21) and Garg &
Dukkipati's freight car on three-piece trucks (freight25).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any, Literal

import numpy as np
from numpy.typing import NDArray

from solver import families
from solver.assembly import nonlinear_integrator as integrator
from solver.assembly import nonlinear_kernel as kernel
from solver.assembly.bodies import POSE
from solver.assembly.curving_kernel import CLEARANCE, COULOMB
from solver.assembly.elements import Breakaway, Clearance, Coulomb, SpringDamper
from solver.assembly.model import VehicleModel
from solver.contact.geometry import LEFT, RIGHT, TREAD
from solver.contact.table import CentreCoefficients, ConstraintTable
from solver.contact.tables import pair_constraints
from solver.creep.compiled import check_recoverable, law_index
from solver.creep.laws import CreepLawName
from solver.mechanics.system import LinearSystem
from solver.nonlinear.limit_cycle import measure_oscillation
from solver.nonlinear.simulation import SimulationResult
from solver.spec import VehicleSpec
from solver.spec.locomotive import LocomotiveSpec
from solver.spec.three_piece import ThreePieceFreightCarSpec
from solver.spec.vehicle import WheelRail
from solver.stability.wheelrail import (
    DEFAULT_ASSUMPTIONS,
    Assumptions,
    effective_conicity,
    linear_geometry,
    tread_creep_coefficients,
)

Array = NDArray[np.float64]
AssembledSpec = VehicleSpec | LocomotiveSpec | ThreePieceFreightCarSpec
Configuration = Literal["vehicle", "truck6"]
CreepLaw = CreepLawName
"""A creep law of ``solver.assembly.nonlinear_kernel.CREEP_LAWS`` (``wheel_rail.creep_law``)."""

FLANGE_STIFFNESS = 14.67e7
"""N/m: lateral stiffness of the flange contact, the rail's lateral stiffness K_R of Kanoje
et al. (2017) Table 1 (the flanging rail carries the flange force)."""
FLANGE_CLEARANCE = 0.008
"""m: flange clearance y_fc of the linear geometry, Kanoje et al. (2017) Table 1 (a table
gives its own, ``ConstraintTable.flange_contact_displacement``)."""
FRICTION = 0.30
"""μ of a family whose spec has none (locomotive, freight car): MIT Table 2.3's."""
LINEAR_GRID_HALF_WIDTH = 0.05
"""m: the linear geometry's grid (-w, 0, w); linear interpolation reproduces it anywhere."""
AMPLITUDE_FLOOR = 0.01
"""Share of the flange clearance below which a final oscillation does not count as a
limit cycle (as the wagon's ``simulate``)."""


@dataclass(frozen=True)
class ContactGeometry:
    """Wheel/rail geometry of every wheelset as functions of its lateral excursion y: on a
    uniform grid ``y`` (m, a node at 0), Δr = r_L - r_R (m), tread contact angles δ_L, δ_R
    (rad), roll φ (rad); the flange clearance y_fc (m); the linear constants of its centre."""

    y: Array
    rolling_radius_difference: Array
    angle_left: Array
    angle_right: Array
    roll: Array
    flange_clearance: float
    coefficients: CentreCoefficients

    @classmethod
    def linear(cls, coefficients: CentreCoefficients, half_distance: float,
               flange_clearance: float = FLANGE_CLEARANCE) -> ContactGeometry:
        """App. C's geometry (C-1, C-3, C-5): Δr = 2λy, δ_L,R = δ0 ± Δy/a, φ = σy/a."""
        c, a = coefficients, half_distance
        y: Array = np.array([-LINEAR_GRID_HALF_WIDTH, 0.0, LINEAR_GRID_HALF_WIDTH])
        left: Array = c.contact_angle + c.contact_angle_difference * y / a
        right: Array = c.contact_angle - c.contact_angle_difference * y / a
        delta_r: Array = 2 * c.conicity * y
        roll: Array = c.roll_coefficient * y / a
        return cls(y, delta_r, left, right, roll,
                   flange_clearance, coefficients)

    @classmethod
    def of_table(cls, table: ConstraintTable, half_distance: float,
                 flange_clearance: float | None = None) -> ContactGeometry:
        """The tread points of a constraint table resampled on a uniform grid of its median
        spacing h about y = 0 (so that the centre slopes are those of
        ``centre_coefficients``: (f(h) - f(-h))/2h); the flange clearance from the table
        unless given. Symmetric equilibrium only (a table whose Δr vanishes off y = 0 is
        refused: the linear models measure y from that offset)."""
        coefficients = table.centre_coefficients(half_distance)
        h = float(np.median(np.diff(table.y)))
        reach = int(np.floor(min(-table.y[0], table.y[-1]) / h + 1e-9))
        y: Array = h * np.arange(-reach, reach + 1, dtype=np.float64)
        radius = table.rolling_radius[:, :, TREAD]
        angle = table.contact_angle[:, :, TREAD]

        def resampled(values: Array) -> Array:
            result: Array = np.interp(y, table.y, values)
            return result
        delta_r = resampled(radius[:, LEFT] - radius[:, RIGHT])
        if abs(np.interp(0.0, y, delta_r)) > 1e-9:
            raise ValueError(f"contact table {table.name!r}: Δr(0) = "
                             f"{np.interp(0.0, y, delta_r):.3g} m; nonlinear hunting needs a "
                             "table centred at y = 0")
        clearance = flange_clearance or table.flange_contact_displacement()
        if clearance is None:
            raise ValueError(f"contact table {table.name!r} has no flange contact; give "
                             "flange_clearance")
        return cls(y, delta_r, resampled(angle[:, LEFT]), resampled(angle[:, RIGHT]),
                   resampled(table.roll), float(clearance), coefficients)

    def kernel_array(self) -> Array:
        """The geometry rows of ``solver.assembly.nonlinear_kernel``: the values, then their
        slopes by central differences at the inner nodes (one-sided at the ends)."""
        g = np.empty((kernel.N_GEOMETRY, self.y.size))
        for row, values in ((kernel.DELTA_R, self.rolling_radius_difference),
                            (kernel.ANGLE_LEFT, self.angle_left),
                            (kernel.ANGLE_RIGHT, self.angle_right), (kernel.ROLL, self.roll)):
            g[row] = values
            g[kernel.N_FUNCTIONS + row] = np.gradient(values, self.y, edge_order=1)
        return g


@dataclass(frozen=True)
class NonlinearContact:
    """Wheel/rail inputs of the nonlinear model that the linear specs do not hold.

    ``geometry``: "linear" (App. C's λ, δ0, Δ, σ of the spec, no profile nonlinearity),
    "table" (the spec's constraint table or profile pair) or a ``ConstraintTable``.
    ``friction_coefficient``: μ (default the spec's, else :data:`FRICTION`);
    ``flange_clearance`` (m; default the table's, else :data:`FLANGE_CLEARANCE`);
    ``flange_stiffness`` N/m; ``creep_law`` the name of a law of the ``solver.creep``
    interface the kernel dispatches to (``nonlinear_kernel.CREEP_LAWS``; default the spec's
    ``wheel_rail.creep_law``); ``friction_velocity`` v_ε (m/s, or rad/s for a rotary
    surface): the model's friction surfaces (a three-piece truck's wedges, its centre plate)
    as Coulomb friction F·tanh(ṡ/v_ε) instead of their equivalent viscous dampers c_eq
    (default None: c_eq, as the linear models), and its limited springs (a spring in series
    with a slider: MIT's secondary yaw breakaway torque ``secondary.yaw_breakaway_torque``,
    Garg's ``secondary.warp_breakaway_moment``) as elasto-plastic elements whose sliders
    are states of their own (``nonlinear_kernel``, LIMITED_SPRING; v_ε does not enter
    them); None: those stay their stuck springs. Clearances are always their
    piecewise-linear stops.
    """

    geometry: Literal["linear", "table"] | ConstraintTable = "linear"
    friction_coefficient: float | None = None
    flange_clearance: float | None = None
    flange_stiffness: float = FLANGE_STIFFNESS
    creep_law: CreepLaw | None = None
    friction_velocity: float | None = None


def assembled_model(spec: AssembledSpec, assumptions: Assumptions = DEFAULT_ASSUMPTIONS,
                    configuration: Configuration = "vehicle") -> VehicleModel:
    """The family's assembly in ``configuration`` (``solver.families.assembly``):
    ``mit.vehicle15`` (or ``mit.truck6``, front truck), ``locomotive.locomotive`` or
    ``three_piece.freight_car``; ValueError naming the family if it has none."""
    return families.assembly(spec, configuration)(spec, assumptions)


def _spec_table(spec: AssembledSpec) -> ConstraintTable:
    wr = spec.wheel_rail
    if isinstance(wr, WheelRail):
        return wr.constraint_table()
    if not wr.wheel_profile or not wr.rail_profile:
        raise ValueError("geometry 'table' needs wheel_rail.wheel_profile and rail_profile")
    return pair_constraints(wr.wheel_profile, wr.rail_profile)


def spec_contact(spec: AssembledSpec) -> NonlinearContact:
    """The spec's own wheel/rail geometry: its constraint table (``wheel_rail.geometry``,
    or the wheel_profile/rail_profile pair) where it has one, else App. C's linear
    constants; the other inputs at their defaults. With a table the linear constants of the
    model are those of the table's centre, not the spec's λ, δ0, Δ, σ (a spec whose linear
    models ignore its profiles, ``linear_from_geometry`` false, can therefore have another
    Hopf point here than in ``solver.stability.analyze``)."""
    wr = spec.wheel_rail
    has_table = getattr(wr, "geometry", None) is not None or bool(
        wr.wheel_profile and wr.rail_profile)
    return NonlinearContact(geometry="table" if has_table else "linear")


def spec_vehicle(spec: AssembledSpec, friction_velocity: float | None = None
                 ) -> NonlinearVehicle:
    """``NonlinearVehicle.of(spec, spec_contact(spec))``: the vehicle the family entry
    points of ``solver.nonlinear`` run (``friction_velocity``: the contact's, default
    None)."""
    contact = replace(spec_contact(spec), friction_velocity=friction_velocity)
    return NonlinearVehicle.of(spec, contact)


def with_coefficients(spec: Any, coefficients: CentreCoefficients) -> Any:
    """``spec`` with the linear wheel/rail constants λ, δ0, Δ, σ replaced (no equivalent
    conicity, no ``linear_from_geometry``): the linear model of a geometry's centre."""
    c = coefficients
    update: dict[str, Any] = {
        "conicity": c.conicity, "contact_angle": c.contact_angle,
        "contact_angle_difference": c.contact_angle_difference,
        "roll_coefficient": c.roll_coefficient, "conicity_amplitude": None}
    if isinstance(spec.wheel_rail, WheelRail):
        update["linear_from_geometry"] = False
    return spec.model_copy(update={"wheel_rail": spec.wheel_rail.model_copy(update=update)})


@dataclass(frozen=True)
class NonlinearVehicle:
    """An assembled vehicle with nonlinear wheel/rail forces, ready for the compiled kernel.

    ``model`` is the family's assembly on ``spec`` (whose linear constants are the
    geometry's centre); the state is x = (q, q') over ``model.dofs``.
    """

    spec: Any
    model: VehicleModel
    geometry: ContactGeometry
    contact: NonlinearContact
    assumptions: Assumptions
    inverse_mass: Array
    stiffness: Array
    damping: Array
    wheelsets: NDArray[np.int64]
    parameters: Array
    elements: Array
    """The kernel's element rows (``nonlinear_kernel``): (type, k_s or 0, g or F, 0 or v_ε,
    e over q) per clearance with a stop and, with ``friction_velocity``, per friction
    surface, and (LIMITED_SPRING, k, F, slider index, e) per limited spring."""

    @classmethod
    def of(cls, spec: AssembledSpec, contact: NonlinearContact = NonlinearContact(),
           assumptions: Assumptions = DEFAULT_ASSUMPTIONS,
           configuration: Configuration = "vehicle") -> NonlinearVehicle:
        """Raises ValueError naming the family if it has no assembly."""
        families.assembly(spec, configuration)
        a = spec.wheelset.contact_half_distance
        if contact.geometry == "linear":
            centre = linear_geometry(spec)
            coefficients = CentreCoefficients(effective_conicity(spec), centre.contact_angle,
                                              centre.contact_angle_difference,
                                              centre.roll_coefficient)
            geometry = ContactGeometry.linear(coefficients, a,
                                              contact.flange_clearance or FLANGE_CLEARANCE)
        else:
            table = _spec_table(spec) if contact.geometry == "table" else contact.geometry
            geometry = ContactGeometry.of_table(table, a, contact.flange_clearance)
        linear_spec = with_coefficients(spec, geometry.coefficients)
        model = assembled_model(linear_spec, assumptions, configuration)
        if contact.friction_velocity is not None:
            model = model.with_breakaways(_breakaways(linear_spec, model))
        elements = _element_rows(model, contact.friction_velocity)
        friction = {id(e) for e in model.elements if _is_friction(e, contact.friction_velocity)}
        suspension = VehicleModel(model.bodies, model.elements, (), model.order or ())
        linear = suspension.linear_system()
        damping = linear.damping_suspension
        if friction:
            damping = VehicleModel(
                model.bodies, tuple(replace(e, damping=0.0) if id(e) in friction else e
                                    for e in model.elements), (), model.order or ()
            ).linear_system().damping_suspension
        wheelsets = np.array([[model.dofs.index(f"{c.wheelset}.{axis}") for axis in
                               ("lateral", "yaw")] for c in model.contacts], dtype=np.int64)
        inverse_mass = np.asarray(np.linalg.inv(linear.mass), dtype=np.float64)
        return cls(linear_spec, model, geometry, contact, assumptions,
                   inverse_mass, linear.stiffness, damping,
                   wheelsets, _parameters(linear_spec, geometry, contact, assumptions),
                   elements)

    def linear_system(self) -> LinearSystem:
        """The assembled linear system this model linearises to about centred running: the
        model's, its limited springs stuck; with ``friction_velocity`` the friction surfaces
        there as the slope of F·tanh(ṡ/v_ε) at ṡ = 0, a damper F/v_ε (stuck: 8e6 N·s/m for
        Garg's wedges at v_ε = 1e-3 m/s), not the equivalent c_eq of the linear models."""
        linear = self.model.linear_system()
        friction = self.elements[self.elements[:, 0] == COULOMB]
        if not friction.size:
            return linear
        rows = friction[:, 4:]
        damping = self.damping + rows.T @ ((friction[:, 2] / friction[:, 3])[:, None] * rows)
        return replace(linear, damping_suspension=damping)

    def kernel_parameters(self, speed: float) -> Array:
        p = self.parameters.copy()
        p[kernel.SPEED] = speed
        return p

    def derivatives(self, x: Array, speed: float) -> Array:
        """ẋ at state x (2n) and speed (m/s)."""
        result: Array = kernel.derivatives(
            np.asarray(x, dtype=float), self.inverse_mass,
            self.stiffness, self.damping, self.wheelsets, self.elements,
            self.geometry.kernel_array(),
            self.kernel_parameters(speed))
        return result

    @property
    def sliders(self) -> list[str]:
        """The limited springs whose slider positions end the state, in order."""
        return [e.name for e in self.model.elements
                if _is_limited(e, self.contact.friction_velocity)]

    def require_orbit_states(self, analysis: str) -> None:
        """ValueError naming ``analysis`` if the state has sliders: the periodic-orbit
        shooting of ``solver.assembly.orbits`` takes x = (q, q') only."""
        if self.sliders:
            raise ValueError(f"{analysis} does not follow the sliders of the limited springs "
                             f"{self.sliders} (friction_velocity set); use the ramp")

    def centred_displacement(self, lateral: float) -> Array:
        """State with every body moved laterally by ``lateral`` m, at rest relative to the
        track (``VehicleModel.rigid_motion``), every slider at 0."""
        return self.with_sliders(np.concatenate([self.model.rigid_motion(lateral, 0.0),
                                                 np.zeros(len(self.model.dofs))]))

    def with_sliders(self, x: Array) -> Array:
        """A state (q, q') of 2n with the sliders at 0 appended (unchanged without any)."""
        result: Array = np.concatenate([x, np.zeros(len(self.sliders))])
        return result

    def state_labels(self) -> list[str]:
        """Coordinates, then ``<name>_velocity`` (the wagon's naming), then
        ``<limited spring>.slider`` (its slider's position z, the spring's units)."""
        return [*self.model.dofs, *(f"{d}_velocity" for d in self.model.dofs),
                *(f"{name}.slider" for name in self.sliders)]

    def carbody_energy_share(self, t: Array, velocities: Array, window: float) -> float | None:
        """The carbody's share of the kinetic energy ½ q'ᵀMq' over the final ``window`` s
        (``solver.nonlinear.hunting_kind``); None without a moving carbody."""
        carbody = next((b for b in self.model.bodies if b.name == "carbody"), None)
        if carbody is None or not carbody.dofs:
            return None
        final = t >= t[-1] - window
        v = velocities[:, final]
        motion = self.model.motions["carbody"]
        body = sum(inertia * (motion[POSE.index(c)] @ v) ** 2
                   for c, inertia in carbody.inertia.items())
        mass = np.linalg.inv(self.inverse_mass)
        total = float(np.sum(v * (mass @ v)))
        return float(np.sum(body)) / total if total > 0 else None


def _is_friction(element: SpringDamper, friction_velocity: float | None) -> bool:
    """A friction surface in parallel with the suspension, run as Coulomb friction."""
    return (friction_velocity is not None and isinstance(element, Coulomb)
            and not element.stuck_in_linear_model)


def _is_limited(element: SpringDamper, friction_velocity: float | None) -> bool:
    """A limited spring (a breakaway) run with its slider as a state."""
    return (friction_velocity is not None and isinstance(element, Coulomb)
            and element.stuck_in_linear_model and element.limit < np.inf)


def _breakaways(spec: Any, model: VehicleModel) -> list[Breakaway]:
    """The secondary yaw springs limited to the spec's breakaway torque T_b where its
    secondary has one (the MIT vehicle: Fig. H.7, ``secondary.yaw_breakaway_torque``; App.
    H's curving truck has it, the assembly's linear springs do not); none for a spec
    without (the other assembled families' limits are elements of their assemblies)."""
    torque = getattr(spec.secondary, "yaw_breakaway_torque", None)
    if torque is None:
        return []
    return [Breakaway(e.name, torque) for e in model.elements
            if e.name.endswith(".secondary_yaw")]


def _element_rows(model: VehicleModel, friction_velocity: float | None) -> Array:
    """The kernel's element rows (``NonlinearVehicle.elements``): clearances with a gap and
    a stop, and when ``friction_velocity`` is given (> 0) the friction surfaces and the
    limited springs (their sliders numbered in the model's order)."""
    if friction_velocity is not None and not friction_velocity > 0:
        raise ValueError(f"friction_velocity must be > 0 m/s, got {friction_velocity}")
    rows: list[tuple[int, float, float, float, SpringDamper]] = []
    sliders = 0
    for e in model.elements:
        if isinstance(e, Clearance) and e.gap > 0 and e.stop_stiffness > 0:
            rows.append((CLEARANCE, e.stop_stiffness, e.gap, 0.0, e))
        elif _is_friction(e, friction_velocity):
            assert isinstance(e, Coulomb) and friction_velocity is not None
            rows.append((COULOMB, 0.0, e.limit, friction_velocity, e))
        elif _is_limited(e, friction_velocity):
            assert isinstance(e, Coulomb)
            rows.append((kernel.LIMITED_SPRING, e.stiffness, e.limit, float(sliders), e))
            sliders += 1
    n = len(model.dofs)
    table = np.zeros((len(rows), 4 + n))
    if rows:
        table[:, 4:] = model.rows([e.spring_deflection for *_, e in rows])
        table[:, :4] = [r[:4] for r in rows]
    return table


def _parameters(spec: Any, geometry: ContactGeometry, contact: NonlinearContact,
                assumptions: Assumptions) -> Array:
    """The kernel's parameter vector without the speed (``nonlinear_kernel`` entries)."""
    f11, f12, f22, f33 = tread_creep_coefficients(spec, assumptions)
    ws = spec.wheelset
    p = np.zeros(kernel.N_PARAMETERS)
    p[kernel.HALF_DISTANCE] = ws.contact_half_distance
    p[kernel.ROLLING_RADIUS] = ws.rolling_radius
    p[kernel.WHEEL_LOAD] = spec.axle_load / 2
    p[kernel.GRAVITY_LOAD] = spec.axle_load / 2 if assumptions.gravitational else 0.0
    p[kernel.F11], p[kernel.F12], p[kernel.F22], p[kernel.F33] = (
        f11, assumptions.f12_sign * f12, f22, f33)
    friction = contact.friction_coefficient or getattr(spec.wheel_rail, "friction_coefficient",
                                                       FRICTION)
    p[kernel.FRICTION] = friction
    p[kernel.GYROSCOPIC] = assumptions.gyroscopic_sign * ws.spin_inertia
    p[kernel.FLANGE_CLEARANCE] = geometry.flange_clearance
    p[kernel.FLANGE_STIFFNESS] = contact.flange_stiffness
    p[kernel.GRID_START] = geometry.y[0]
    p[kernel.GRID_STEP] = geometry.y[1] - geometry.y[0]
    centre = geometry.y.size // 2
    p[kernel.ANGLE_LEFT_CENTRE] = geometry.angle_left[centre]
    p[kernel.ANGLE_RIGHT_CENTRE] = geometry.angle_right[centre]
    law = contact.creep_law or spec.wheel_rail.creep_law
    if law in ("fastsim", "polach"):
        check_recoverable(f11, f12, f22)
    p[kernel.CREEP_LAW] = law_index(law)
    return p


def simulate(
    vehicle: NonlinearVehicle | AssembledSpec,
    speed: float,
    duration: float,
    initial_lateral_displacement: float = 0.001,
    initial_state: Array | None = None,
    sample_rate: float = 200.0,
    rtol: float = 1e-4,
    atol: float = 1e-7,
    max_step: float = 5e-3,
    window: float | None = None,
) -> SimulationResult:
    """Run ``vehicle`` at constant ``speed`` (m/s) for ``duration`` (s) on tangent track.

    Starts with every body shifted laterally by ``initial_lateral_displacement`` (m) at rest,
    or from ``initial_state`` (2n: q then q'). Samples at ``sample_rate`` Hz; the limit cycle
    is measured on the first wheelset's lateral displacement (and the carbody's) over the
    final ``window`` s (default a quarter of the run), amplitude floor 1 % of y_fc. Flange
    contact is a spring, so no flange events are recorded and a run never climbs.
    A spec is run as ``NonlinearVehicle.of(spec)`` (App. C's linear geometry, defaults).
    With limited springs (``NonlinearVehicle.sliders``) the state ends with their sliders;
    an ``initial_state`` of 2n starts them at 0. Raises RuntimeError naming the time if the
    integration fails.
    """
    if not isinstance(vehicle, NonlinearVehicle):
        vehicle = NonlinearVehicle.of(vehicle)
    n = len(vehicle.model.dofs)
    if initial_state is None:
        x0 = vehicle.centred_displacement(initial_lateral_displacement)
    else:
        x0 = np.asarray(initial_state, dtype=float).copy()
        if x0.size == 2 * n:
            x0 = vehicle.with_sliders(x0)
    grid = np.arange(0.0, duration + 0.5 / sample_rate, 1.0 / sample_rate)
    grid = grid[grid <= duration]
    samples, n_samples, x, status, t_end, *_ = integrator.integrate(
        x0, vehicle.inverse_mass, vehicle.stiffness,
        vehicle.damping, vehicle.wheelsets, vehicle.elements, vehicle.geometry.kernel_array(),
        vehicle.kernel_parameters(speed), float(duration), grid, rtol, atol, max_step)
    if status < 0:
        raise RuntimeError(f"integration failed at t = {t_end:.4f} s: "
                           f"{integrator.STATUS_MESSAGES[status]}")
    t, history = grid[:n_samples], samples[:n_samples].T
    labels = vehicle.state_labels()
    states = dict(zip(labels, history))
    if t[-1] <= 0:
        return SimulationResult(speed, t, states, final_state=x)
    final = window if window else 0.25 * t[-1]
    floor = AMPLITUDE_FLOOR * vehicle.geometry.flange_clearance
    first = vehicle.model.dofs[int(vehicle.wheelsets[0, 0])]
    cycle = measure_oscillation(t, states[first], final, floor)
    carbody = (measure_oscillation(t, states["carbody.lateral"], final, floor)
               if "carbody.lateral" in states else None)
    share = vehicle.carbody_energy_share(t, history[n:2 * n], final)
    return SimulationResult(speed, t, states, limit_cycle=cycle, carbody_cycle=carbody,
                            final_state=x, carbody_energy_share=share)
