"""The left-hand curve as the mirror image of a right-hand one (issue 26).

App. H's truck model (``solver.curving.truck``) curves right: its continuation runs in
positive curvature and its coordinates follow H.1.1 (y towards the left, outer rail). Its
equations are symmetric under the reflection R: y → -y in the track's vertical centre plane
(x along the track, z up): R maps the left rail and wheel onto the right ones, a lateral
displacement or force y onto -y, a yaw or yaw moment ψ onto -ψ, the curve of curvature κ
onto -κ, and leaves x, z, loads, radii, contact angles (measured per wheel towards its
flange) and work unchanged. Every element of the suspension is symmetric (left and right
springs alike), so the equilibrium q of the inputs u on the left-hand curve is exactly
R q(R u) on the right-hand curve: the inputs reflected (the misalignment negated, the
contact table and creep coefficients mirrored, right wheel at y the left wheel at -y),
solved right, the outputs reflected. For a symmetric table and symmetric creep
coefficients the mirrored ones are the same, and a left curve is then the mirror image of
the right one with the mirrored misalignment.

What R does to the reported quantities (:func:`mirrored_result`): wheelset, truck and rail
lateral displacements, yaws, primary strokes, the secondary yaw torque and the wheels'
lateral forces change sign; the left and right wheel of each wheelset swap. In a patch's
contact-plane axes (t1 longitudinal, t2 = n × t1, n the normal; ``solver.curving.contact``)
t1 and n are vectors, R t1 and R n, so t2 becomes n' × t1' = det(R)·R t2 = -R t2: the lateral
creepage and creep force change sign, and so do the spin creepage (ω·n with ω a
pseudovector, ω' = -R ω) and the spin creep moment; the longitudinal ones, the normal
force, contact angle, rolling radius and work stay.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from solver.contact.table import FIELDS, ConstraintTable
from solver.curving.contact import CreepCoefficientSet
from solver.curving.result import (
    CurvingResult,
    PatchResult,
    TruckResult,
    WheelResult,
    WheelsetResult,
)


def _per_wheel(values: NDArray[np.float64]) -> NDArray[np.float64]:
    """A per-wheel table column (n, 2 wheels, ...) reflected: the right wheel at y is the
    left wheel at -y, on the reversed grid."""
    return np.ascontiguousarray(values[::-1, ::-1])


def mirrored_table(table: ConstraintTable) -> ConstraintTable:
    """R of a constraint table: grid -y reversed, roll odd (positive raising the left
    wheel), the per-wheel fields (measured per wheel: contact angle towards its flange,
    lateral position outwards) swapped between the wheels."""
    return ConstraintTable(
        y=np.ascontiguousarray(-table.y[::-1]), roll=np.ascontiguousarray(-table.roll[::-1]),
        **{field: _per_wheel(getattr(table, field)) for field in FIELDS},
        symmetric=table.symmetric, name=table.name)


def mirrored_coefficients(coefficients: CreepCoefficientSet) -> CreepCoefficientSet:
    """R of the creep coefficients tabulated over a table's grid (per wheel, per region)."""
    f11, f12, f22, f33 = (_per_wheel(getattr(coefficients, name))
                          for name in ("f11", "f12", "f22", "f33"))
    return CreepCoefficientSet(f11, f12, f22, f33, nominal_load=coefficients.nominal_load)


def _patch(patch: PatchResult) -> PatchResult:
    return patch.model_copy(update={
        name: -getattr(patch, name) for name in (
            "lateral_creepage", "spin_creepage", "lateral_creep_force", "spin_creep_moment")})


def _wheel(wheel: WheelResult) -> WheelResult:
    return wheel.model_copy(update={
        "side": "right" if wheel.side == "left" else "left",
        "lateral_force": -wheel.lateral_force,
        "patches": [_patch(p) for p in wheel.patches]})


def _wheelset(wheelset: WheelsetResult) -> WheelsetResult:
    left, right = wheelset.rail_displacement
    return wheelset.model_copy(update={
        "lateral_excursion": -wheelset.lateral_excursion,
        "angle_of_attack": -wheelset.angle_of_attack,
        "rail_displacement": [-right, -left],
        **{name: -value for name in ("primary_lateral_stroke", "primary_longitudinal_stroke")
           if (value := getattr(wheelset, name)) is not None}})


def _truck(truck: TruckResult) -> TruckResult:
    pairs = zip(truck.wheels[::2], truck.wheels[1::2], strict=True)
    return truck.model_copy(update={
        "truck_lateral": -truck.truck_lateral, "truck_yaw": -truck.truck_yaw,
        "secondary_yaw_torque": None if truck.secondary_yaw_torque is None
        else -truck.secondary_yaw_torque,
        "wheelsets": [_wheelset(w) for w in truck.wheelsets],
        "wheels": [_wheel(w) for left, right in pairs for w in (right, left)]})


def mirrored_result(result: CurvingResult) -> CurvingResult:
    """R of a curving result (module docstring): the other direction, every lateral and
    yaw quantity negated, each wheelset's wheels swapped (still listed left first); the
    flanging wheel is the other side's, its work the same. A result with ``elements`` (an
    assembled vehicle's, which solves either direction itself) is refused: an element's
    image and the sign of its deflection are the model's (a wedge on the left maps onto
    the right one, a lateral or yaw deflection changes sign, a longitudinal one does not)."""
    if result.elements is not None:
        raise ValueError("a result with elements is not reflected here: solve the other "
                         "direction (the elements' images are the assembled model's)")
    return result.model_copy(update={
        "direction": "left" if result.direction == "right" else "right",
        "trucks": [_truck(t) for t in result.trucks]})
