"""The two-zone idealised profile of the nonlinear freight wagon, from its parameters or
from a constraint table.

Kanoje, Sharma, Harsha (2017), Section 2, idealise the wheel as a tread of constant
conicity λ (contact angle δ_T) up to the flange clearance y_FC, where a second patch on the
flange (contact angle δ_F, rolling radius r_F) joins the tread patch. Section 3.4 puts the
flange patch at the tread radius at y_FC plus the flange rise over the two-point travel
y_FCTOL: r_F = r_0 + λ y_FC + y_FCTOL tan δ_F, and the tread at δ_T = atan λ (a cone on a
knife-edge rail).

A constraint table (:class:`~solver.contact.table.ConstraintTable`, e.g. the MIT report's
tabulated geometry) gives the same five numbers measured instead of idealised
(:func:`from_table`): λ and δ_T from the table's centre (``centre_coefficients``), y_FC where
the left wheel's flange point reaches the rail (``flange_contact_displacement``), and δ_F, r_F
of that flange point at y_FC. The wagon's model keeps its own roll (φ = λ y / a) and
straight tread: the table's Δ and σ and the shape of r(y) beyond its centre slope are not
used (docs/validation.md, "The wagon on a contact table").
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from solver.contact.geometry import FLANGE, LEFT, TREAD
from solver.contact.table import ConstraintTable

RADIUS_TOLERANCE = 5.0e-4
"""Largest difference (m) between a table's centred rolling radius and the wheelset's r_0
accepted: a larger one means the table is of another wheel."""


@dataclass(frozen=True)
class TwoZoneProfile:
    """λ, δ_T (rad), y_FC (m), δ_F (rad), r_F (m) of the idealised wheel (Section 2)."""

    conicity: float
    tread_contact_angle: float
    flange_clearance: float
    flange_contact_angle: float
    flange_radius: float


def from_parameters(conicity: float, flange_clearance: float, flange_contact_angle: float,
                    rolling_radius: float, flange_tolerance: float) -> TwoZoneProfile:
    """The paper's idealisation: δ_T = atan λ, r_F = r_0 + λ y_FC + y_FCTOL tan δ_F."""
    return TwoZoneProfile(
        conicity=conicity,
        tread_contact_angle=math.atan(conicity),
        flange_clearance=flange_clearance,
        flange_contact_angle=flange_contact_angle,
        flange_radius=(rolling_radius + conicity * flange_clearance
                       + flange_tolerance * math.tan(flange_contact_angle)),
    )


def from_table(table: ConstraintTable, rolling_radius: float,
               half_distance: float) -> TwoZoneProfile:
    """The five numbers measured on ``table`` (module docstring). ``rolling_radius`` r_0 and
    ``half_distance`` a are the wheelset's (m). Raises ValueError when the table cannot stand
    for the symmetric two-zone wheel: asymmetric, no flange contact within its range, or a
    centred rolling radius more than ``RADIUS_TOLERANCE`` from r_0."""
    if not table.symmetric:
        raise ValueError("the wagon's two-zone profile is the same on both wheels; an "
                         "asymmetric table cannot be reduced to it")
    centre_radius = float(table.rolling_radius[table.centre_index(), LEFT, TREAD])
    if abs(centre_radius - rolling_radius) > RADIUS_TOLERANCE:
        raise ValueError(f"the table's centred rolling radius {centre_radius:.4f} m differs "
                         f"from wheelset.rolling_radius {rolling_radius:.4f} m: the table is "
                         "of another wheel")
    onset = table.flange_contact_displacement()
    if onset is None:
        raise ValueError("the table has no flange contact on the left wheel within its "
                         "range: the wagon needs a flange clearance")
    centre = table.centre_coefficients(half_distance)
    flanged = table.flange_exists()[:, LEFT]
    y = table.y[flanged]
    return TwoZoneProfile(
        conicity=centre.conicity,
        tread_contact_angle=centre.contact_angle,
        flange_clearance=onset,
        flange_contact_angle=float(np.interp(onset, y, table.contact_angle[flanged, LEFT,
                                                                            FLANGE])),
        flange_radius=float(np.interp(onset, y, table.rolling_radius[flanged, LEFT, FLANGE])),
    )
