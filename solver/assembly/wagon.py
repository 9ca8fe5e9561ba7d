"""The Kanoje freight wagon assembled from bodies and elements: its linear model ``wagon42``
(Kanoje, Sharma, Harsha 2017, Sections 3-5; issue 25).

Bodies: four wheelsets (lateral, yaw), two truck frames (the side-frame pair of a CASNUB
bogie as one rigid frame: lateral, yaw), two bolsters (yaw only: the paper gives the bolster
no lateral coordinate), the carbody (lateral, yaw, roll) and eight massless rails (lateral),
one under each wheel. Elements, with the counts of the paper's equations:
- primary, per axlebox: a bushing (K_PX, K_PY) at ±d_p between wheelset and frame
  (``suspension.axlebox_pair``; the paper's 2K_PY lateral and 2d_p²K_PX yaw per wheelset);
- secondary, per side: lateral K_SY and vertical K_SZ springs at ±d_s between the frame
  centre and the carbody h_CS below its c.g., and per bogie the bolster-carbody yaw
  spring/damper K_Sψ, C_Sψ (``suspension.secondary_suspension`` with the bolster yawing);
- centre plate, per bogie: the friction torque between frame and bolster in its viscous
  band, a yaw damper of slope C_0 (no torque without a breakaway torque T_0: the band is
  clip(C_0 ψ̇, -T_0, T_0)), as the linearisation of Section 4's Coulomb element;
- rail, per wheel: the massless rail's support, spring K_R and damper C_R to the track
  (Section 3.3: C_R ẏ_R + K_R y_R = F_R).
The carbody has no roll weight term: the wagon's equations carry no -W·h·φ (the Garg car's
``gravity_roll``), and the assembly keeps the paper's model.

Wheel/rail: the wagon's own contact law (``solver.nonlinear.contact.wheelset_contact``: the
two-zone profile in tread contact, roll-rate, spin and yaw creepages, Kalker coefficients
at the patch load, the spec's creep law saturating them, normal loads from the wheelset's
vertical and roll balance, the rails' deflection in the tread radii), linearised about its
operating point at centred running: the wheelsets on the centreline, the rails at their
static deflection under the tread forces (``solver.nonlinear.simulation.centred_state``).
The operating point is not force-free at the patch (the spin creepage ∓sin δ_T/r0 of the
conical tread loads each patch laterally, and the creep law's slope there is not Kalker's),
so the contact blocks are the law's exact Jacobian at that point, at each speed
(``solver.nonlinear.contact.tread_jacobian``): the implicit-function derivative of the
normal loads' fixed point with every partial derivative a complex step of the compiled law
(``solver.complex_step``), exact to round-off
(docs/validation.md: 1e-9 of each row against Richardson-extrapolated central differences,
where the nonlinear model's own linearisation, central differences with
``solver.nonlinear.linearization.JACOBIAN_STEP``, carries ~1e-7). It differentiates, in one
pass, what the law computes: the creepages ξx = (V − Rθ̇ ∓ aψ̇)/V, ξy = [ẏ_W +
R(φ̇ − θ̇ψ)]/[V cos(δ ± φ)], ξsp with the two-zone tread's slopes ∂R/∂y = ±λ,
∂φ/∂y = λ/a (Kanoje et al. Sections 2, 3.1), the creep law at the patch load (in its linear
range ∂F/∂ξ are Kalker's coefficients, C-8..C-10 with G-10's load scaling; beyond it the
law's own slope), the normal loads of the vertical and roll balance (Section 3.2) and the
gravitational stiffness of the inclined normal loads, −Σ ±F_N sin(δ ± φ). Over (y_W, ψ_W,
ẏ_W, ψ̇_W, y_RL, y_RR) they give (F_Y, M_Z) on the wheelset and the lateral forces on its
rails.

Linear model: M q'' + C(V) q' + K q = 0 over the 17 coordinates and the 8 rails, M zero on
the rails; with C_R > 0 the rails are first-order states, ṙ = -C_rr⁻¹(K_rq q + K_rr r +
C_rq q'), so x = (q, q', r) has 42 states (``solver.nonlinear.states``' layout); with
C_R = 0 they are quasi-static, r = -K_rr⁻¹(K_rq q + C_rq q') condensed into the bodies'
equations, and their 8 states are constant (zero rows and columns).

Steady curving (issue 26): :func:`curving_model`, the same running gear with the bolster
eliminated (centre-plate friction in series with K_Sψ: a breakaway element) for
``solver.assembly.curving``.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from solver.assembly.bodies import Body, ground
from solver.assembly.elements import (
    SpringDamper,
    WheelRailContact,
    Y,
    Z,
    rotational_spring_damper,
    spring_damper,
)
from solver.assembly.model import VehicleModel
from solver.assembly.suspension import axlebox_pair, secondary_suspension
from solver.mechanics.assembly import WheelsetForceBlocks
from solver.mechanics.system import FirstOrderSystem
from solver.nonlinear import parameters as P
from solver.nonlinear import states as S
from solver.nonlinear.contact import tread_jacobian, wheelset_contact
from solver.nonlinear.simulation import centred_state
from solver.spec.freight import FreightWagonSpec

if TYPE_CHECKING:
    from solver.assembly.elements import Breakaway

Array = NDArray[np.float64]
RAILS = tuple(f"rail{i}.{side}" for i in range(1, 5) for side in ("left", "right"))
"""The rail bodies, in the state order of ``solver.nonlinear.states`` (left, right per
wheelset)."""
POSITIONS, RATES = [0, 1, 4, 5], [2, 3]
"""Columns of the contact Jacobian: y_W, ψ_W, y_RL, y_RR (positions) and ẏ_W, ψ̇_W."""
SPLIT_SPEEDS = (10.0, 40.0)
"""Speeds (m/s) at which :meth:`WagonModel.held_rail_blocks` separates creep and
gyroscopic damping."""
QUASI_STATIC_PASSES = 8
"""Fixed-point passes y_R = F_R(y_R)/K_R for the static rail deflection of quasi-static
rails (each contracts by ∂F_R/∂y_R / K_R ≈ 1e-4)."""


@dataclass(frozen=True)
class WagonModel:
    """The wagon's bodies and elements (:attr:`vehicle`, no linear wheel/rail blocks: the
    contact is the wagon's own law, :meth:`contact_jacobian`) and its linear model."""

    spec: FreightWagonSpec
    vehicle: VehicleModel

    @property
    def dofs(self) -> tuple[str, ...]:
        """The 17 body coordinates (``solver.nonlinear.states.coordinate_labels``)."""
        return self.vehicle.dofs[:S.N_COORDINATES]

    @cached_property
    def _parameters(self) -> Array:
        return P.pack(self.spec, 1.0)

    @cached_property
    def _constant(self) -> tuple[Array, Array, Array]:
        """M, the suspension and rail damping, and the stiffness over the 25 coordinates."""
        system = self.vehicle.linear_system()
        return system.mass, system.damping_suspension, system.stiffness

    @property
    def coordinate_mass(self) -> tuple[float, ...]:
        """Mass or inertia of each body coordinate, kg or kg·m² (M is diagonal here)."""
        return tuple(float(m) for m in np.diag(self._constant[0])[:S.N_COORDINATES])

    def contact_jacobian(self, speed: float) -> Array:
        """∂(F_Y, M_Z, F_RL, F_RR)/∂(y_W, ψ_W, ẏ_W, ψ̇_W, y_RL, y_RR) of each wheelset at
        its operating point in tread contact (module docstring: exact, by complex step),
        shape (4, 4, 6)."""
        p = self._parameters.copy()
        p[P.SPEED] = speed
        rails = self._operating_rails(p)
        return np.array([tread_jacobian(np.array([0.0, 0.0, 0.0, 0.0, rails[2 * i],
                                                  rails[2 * i + 1]]), 0, 0, p)
                         for i in range(S.N_WHEELSETS)])

    def held_rail_blocks(self) -> WheelsetForceBlocks:
        """The contact's (F_Y, M_Z) over (y_W, ψ_W) with the rails held at their static
        deflection, split as the linear models do: K, and C(V) = C_creep/V + V·C_gyro
        solved from the Jacobian at :data:`SPLIT_SPEEDS` (the creepages scale with 1/V, the
        spin's roll moment with V: the split is exact, to round-off)."""
        low, high = SPLIT_SPEEDS
        jacobians = [self.contact_jacobian(v)[0][:2] for v in SPLIT_SPEEDS]
        rates = [-jacobian[:, RATES] for jacobian in jacobians]
        gyro = (rates[0] * low - rates[1] * high) / (low * low - high * high)
        creep = rates[0] * low - low * low * gyro
        return WheelsetForceBlocks(creep, gyro, -jacobians[0][:, POSITIONS[:2]])

    def _operating_rails(self, p: Array) -> Array:
        """The 8 rail displacements at centred running, m: ``centred_state``'s, or for
        quasi-static rails (C_R = 0) the fixed point of y_R = F_R(y_R)/K_R."""
        if p[P.RAIL_DAMPING] > 0.0:
            return centred_state(p)[S.RAIL:]
        rails = np.zeros(S.N_RAILS)
        for _ in range(QUASI_STATIC_PASSES):
            for i in range(S.N_WHEELSETS):
                out = wheelset_contact(0.0, 0.0, 0.0, 0.0, rails[2 * i], rails[2 * i + 1],
                                       0, 0, p)
                rails[2 * i:2 * i + 2] = np.array(out[2:4]) / p[P.RAIL_STIFFNESS]
        return rails

    def matrices(self, speed: float) -> tuple[Array, Array, Array]:
        """(M, C(V), K) over the 17 coordinates and the 8 rails at ``speed`` (m/s): the
        elements' and -(the contact Jacobian) at each wheelset's and its rails' rows."""
        mass, damping, stiffness = self._constant
        damping, stiffness = damping.copy(), stiffness.copy()
        dofs = self.vehicle.dofs
        for i, block in enumerate(self.contact_jacobian(speed)):
            wheelset = f"wheelset{i + 1}"
            rows = [dofs.index(f"{wheelset}.lateral"), dofs.index(f"{wheelset}.yaw"),
                    dofs.index(f"{RAILS[2 * i]}.lateral"),
                    dofs.index(f"{RAILS[2 * i + 1]}.lateral")]
            stiffness[np.ix_(rows, rows)] -= block[:, POSITIONS]
            damping[np.ix_(rows, rows[:2])] -= block[:, RATES]
        return mass, damping, stiffness

    def state_matrix(self, speed: float) -> Array:
        """A(V) of x = (q, q', r), 42 × 42 (module docstring)."""
        mass, damping, stiffness = self.matrices(speed)
        n, m = S.N_COORDINATES, S.N_RAILS
        body, rail = slice(0, n), slice(n, n + m)
        m_inv = np.linalg.inv(mass[body, body])
        k_bb, k_br = stiffness[body, body], stiffness[body, rail]
        k_rb, k_rr = stiffness[rail, body], stiffness[rail, rail]
        c_bb, c_br = damping[body, body], damping[body, rail]
        c_rb, c_rr = damping[rail, body], damping[rail, rail]
        a = np.zeros((2 * n + m, 2 * n + m))
        a[:n, n:2 * n] = np.eye(n)
        q, v, r = slice(0, n), slice(n, 2 * n), slice(2 * n, 2 * n + m)
        if self.spec.rail.lateral_damping > 0.0:
            rail_rate = -np.linalg.solve(c_rr, np.hstack([k_rb, c_rb, k_rr]))
            a[r, q], a[r, v] = rail_rate[:, :n], rail_rate[:, n:2 * n]
            a[r, r] = rail_rate[:, 2 * n:]
            a[v, q] = -m_inv @ (k_bb + c_br @ a[r, q])
            a[v, v] = -m_inv @ (c_bb + c_br @ a[r, v])
            a[v, r] = -m_inv @ (k_br + c_br @ a[r, r])
        else:
            deflection = -np.linalg.solve(k_rr, np.hstack([k_rb, c_rb]))
            a[v, q] = -m_inv @ (k_bb + k_br @ deflection[:, :n])
            a[v, v] = -m_inv @ (c_bb + k_br @ deflection[:, n:])
        return a

    def linear_model(self) -> FirstOrderSystem:
        """``wagon42``: A(V) for the stability scan, the mode shapes and their names."""
        return FirstOrderSystem(self.dofs, self.state_matrix, self.coordinate_mass)


def _running_gear(spec: FreightWagonSpec
                  ) -> tuple[list[Body], list[Body], Body, list[SpringDamper]]:
    """Wheelsets, truck frames, the carbody and the primary suspension. Heights: wheelsets,
    frames and the secondary at axle height r0, the carbody c.g. h_CS above the secondary
    (the spec gives no other heights; only the carbody rolls, so only h_CS enters the
    linear model, and the curving load shift takes the carbody at r0 + h_CS)."""
    w, t, c = spec.wheelset, spec.truck, spec.carbody
    prim = spec.primary
    axle = w.rolling_radius
    carbody = Body("carbody", ("lateral", "yaw", "roll"),
                   {"lateral": c.mass, "yaw": c.yaw_inertia, "roll": c.roll_inertia},
                   height=axle + c.cg_height_above_secondary)
    wheelsets, frames = [], []
    elements: list[SpringDamper] = []
    for j, truck_sign in enumerate(S.TRUCK_SIGN, start=1):
        centre = truck_sign * c.truck_center_half_distance
        frame = Body(f"truck{j}", ("lateral", "yaw"),
                     {"lateral": t.mass, "yaw": t.yaw_inertia}, height=axle,
                     location=(centre, 0.0))
        for i in (2 * j - 1, 2 * j):
            x = S.WHEELSET_SIGN[i - 1] * t.half_wheelbase
            wheelset = Body(f"wheelset{i}", ("lateral", "yaw"),
                            {"lateral": w.mass, "yaw": w.yaw_inertia}, height=axle,
                            location=(centre + x, 0.0))
            wheelsets.append(wheelset)
            elements += axlebox_pair(
                wheelset, frame, x, axle, prim.half_spacing,
                (prim.longitudinal_stiffness, prim.lateral_stiffness, 0.0),
                (prim.longitudinal_damping, prim.lateral_damping, 0.0))
        frames.append(frame)
    return wheelsets, frames, carbody, elements


def wagon(spec: FreightWagonSpec) -> WagonModel:
    """The wagon of ``spec`` as an assembly, coordinates in the nonlinear model's order
    (``solver.nonlinear.states``) and then the rails."""
    sec = spec.secondary
    wheelsets, frames, carbody, elements = _running_gear(spec)
    track = ground("track")
    bolsters = []
    for frame in frames:
        bolster = Body(frame.name.replace("truck", "bolster"), ("yaw",),
                       {"yaw": spec.bolster.yaw_inertia}, height=frame.height,
                       location=frame.location)
        elements += secondary_suspension(frame, carbody, frame.location[0], frame.height, sec,
                                         yaw_body=bolster)
        band = sec.yaw_friction_viscous_band if sec.yaw_breakaway_torque > 0.0 else 0.0
        elements.append(rotational_spring_damper(f"{bolster.name}.centre_plate", frame,
                                                 bolster, Z, 0.0, band))
        bolsters.append(bolster)
    rails = [Body(name, ("lateral",)) for name in RAILS]
    elements += [spring_damper(f"{rail.name}.support", rail.point(), track.point(), Y,
                               spec.rail.lateral_stiffness, spec.rail.lateral_damping)
                 for rail in rails]
    order = (*S.coordinate_labels(), *(rail.dof("lateral") for rail in rails))
    vehicle = VehicleModel((*wheelsets, *frames, *bolsters, carbody, *rails, track),
                           tuple(elements), (), order)
    return WagonModel(spec, vehicle)


def curving_model(spec: FreightWagonSpec) -> tuple[VehicleModel, list[Breakaway]]:
    """The wagon for steady curving (``solver.assembly.curving``) and its breakaway
    elements. In a steady state the bolster, held by the centre-plate friction on one side
    and K_Sψ on the other, carries one torque T through both: the frame turns against the
    carbody through K_Sψ in series with a Coulomb slider, T = K_Sψ(ψ_F - ψ_C) up to the
    breakaway torque T_0 and T_0 beyond it (sliding) as the curve is entered from tangent
    track, the breakaway element ``truck<j>.secondary_yaw`` (an elastic-perfectly-plastic
    spring, the MIT Fig. H.7 element); the bolster is eliminated. No rails: the curving
    contact carries its own (``profile_contact``). The contacts carry the wagon's contact
    law linearised with its rails held (:meth:`WagonModel.held_rail_blocks`), so that
    the model's ``linear_system`` is the wagon's on stiff rails."""
    from solver.assembly.elements import Breakaway

    wheelsets, frames, carbody, elements = _running_gear(spec)
    breakaways = []
    for frame in frames:
        elements += secondary_suspension(frame, carbody, frame.location[0], frame.height,
                                         spec.secondary)
        breakaways.append(Breakaway(f"{frame.name}.secondary_yaw",
                                    spec.secondary.yaw_breakaway_torque))
    blocks = wagon(spec).held_rail_blocks()
    model = VehicleModel((*wheelsets, *frames, carbody), tuple(elements),
                         tuple(WheelRailContact(w.name, blocks) for w in wheelsets),
                         tuple(S.coordinate_labels()[:S.BOLSTER_YAW]
                               + S.coordinate_labels()[S.CARBODY_LATERAL:]))
    return model, breakaways
