"""Wheel/rail contact from profiles: profiles, rigid contact geometry (the contact functions
tabulated per profile pair), equivalent conicity (EN 15302), the Hertz contact ellipse and
the per-patch creep coefficients, the report ``raildyn contact`` prints, and the creep forces
of a wheelset at one position (``creep_forces``).

Kalker's creep coefficient table itself is in ``solver.creep.kalker``.
"""

from solver.contact.conicity import (
    ConicityError,
    equilibrium_offset,
    equivalent_conicity,
    equivalent_conicity_from_delta_r,
    nominal_conicity,
)
from solver.contact.creep_forces import WheelsetForces, creep_forces
from solver.contact.geometry import ContactTable, TrackLayout, contact_table
from solver.contact.hertz import contact_ellipse
from solver.contact.patches import patches
from solver.contact.profiles import (
    Profile,
    ProfileError,
    from_arrays,
    read_csv,
    read_simpack,
)
from solver.contact.report import ContactReport, contact_report, pair_conicity

__all__ = [
    "ConicityError", "ContactReport", "ContactTable", "Profile", "ProfileError", "TrackLayout",
    "WheelsetForces", "contact_ellipse", "contact_report", "contact_table", "creep_forces",
    "equilibrium_offset", "equivalent_conicity", "equivalent_conicity_from_delta_r", "from_arrays",
    "nominal_conicity", "pair_conicity", "patches", "read_csv", "read_simpack",
]
