"""Right-hand side of the 42-state wagon model (Kanoje et al. 2017, Sections 3-5), compiled.

ẋ = f(x; p, mode): q̇ = v, M v̇ = Q_contact + Q_suspension, and per rail either
C_R ẏ_R = F_R − K_R y_R (tread contact, Section 3.3) or ẏ_R = ẏ_W (the flanging rail moves
with the wheelset, Section 3.4). ``mode[2 i + k]`` is 1 while wheel k (0 left, 1 right) of
wheelset i is in tread + flange contact. With C_R = 0 the rail is quasi-static: its
displacement solves K_R y_R = F_R by one fixed-point pass and its states stay constant.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from solver.nonlinear import parameters as P
from solver.nonlinear import states as S
from solver.nonlinear.contact import wheelset_contact
from solver.nonlinear.suspension import add_suspension_forces

CONTACT_TOLERANCE = 1e-9
"""Event tolerance for flange onset, m (1e-7 of the flange clearance)."""
ONSET, RELEASE, CLIMB = 0, 1, 2
"""Rows of ``contact_margins``: the kinds of contact transition."""


@njit(cache=True)
def mass_vector(p: np.ndarray) -> np.ndarray:
    """Diagonal mass matrix of the 17 coordinates (kg, kg·m²), in state order."""
    m = np.empty(S.N_COORDINATES)
    m[S.WHEELSET_LATERAL:S.WHEELSET_LATERAL + 4] = p[P.MASS_WHEELSET]
    m[S.WHEELSET_YAW:S.WHEELSET_YAW + 4] = p[P.YAW_INERTIA_WHEELSET]
    m[S.TRUCK_LATERAL:S.TRUCK_LATERAL + 2] = p[P.MASS_TRUCK]
    m[S.TRUCK_YAW:S.TRUCK_YAW + 2] = p[P.YAW_INERTIA_TRUCK]
    m[S.BOLSTER_YAW:S.BOLSTER_YAW + 2] = p[P.YAW_INERTIA_BOLSTER]
    m[S.CARBODY_LATERAL] = p[P.MASS_CARBODY]
    m[S.CARBODY_YAW] = p[P.YAW_INERTIA_CARBODY]
    m[S.CARBODY_ROLL] = p[P.ROLL_INERTIA_CARBODY]
    return m


@njit(cache=True)
def _contact(x, p, mode, i, left, right):
    return wheelset_contact(
        x[S.WHEELSET_LATERAL + i], x[S.WHEELSET_YAW + i],
        x[S.VELOCITY + S.WHEELSET_LATERAL + i], x[S.VELOCITY + S.WHEELSET_YAW + i],
        left, right, mode[2 * i], mode[2 * i + 1], p,
    )


@njit(cache=True)
def wheelset_with_rails(x: np.ndarray, p: np.ndarray, mode: np.ndarray, i: int):
    """Contact forces of wheelset ``i`` with its rails' displacement and rate (Section 3.3).

    A flanging rail moves with the wheelset (ẏ_R = ẏ_W); a rail in tread contact obeys
    C_R ẏ_R + K_R y_R = F_R. With C_R = 0 the rail is quasi-static: y_R = F_R/K_R by one
    fixed-point pass (∂F_R/∂y_R ≈ 1e-4 K_R), ẏ_R = 0. Returns (y_R left, y_R right, ẏ_R left,
    ẏ_R right, output of ``wheelset_contact``).
    """
    ydot = x[S.VELOCITY + S.WHEELSET_LATERAL + i]
    left, right = x[S.RAIL + 2 * i], x[S.RAIL + 2 * i + 1]
    stiffness, damping = p[P.RAIL_STIFFNESS], p[P.RAIL_DAMPING]
    out = _contact(x, p, mode, i, left, right)
    if damping == 0.0:
        if not mode[2 * i]:
            left = out[2] / stiffness
        if not mode[2 * i + 1]:
            right = out[3] / stiffness
        out = _contact(x, p, mode, i, left, right)
        rate_left = ydot if mode[2 * i] else 0.0
        rate_right = ydot if mode[2 * i + 1] else 0.0
        return left, right, rate_left, rate_right, out
    rate_left = ydot if mode[2 * i] else (out[2] - stiffness * left) / damping
    rate_right = ydot if mode[2 * i + 1] else (out[3] - stiffness * right) / damping
    return left, right, rate_left, rate_right, out


@njit(cache=True)
def contact_rows(i: int) -> np.ndarray:
    """Entries of ẋ that the contact of wheelset ``i`` drives: ÿ_W, ψ̈_W, ẏ_R left, ẏ_R right."""
    return np.array([S.VELOCITY + S.WHEELSET_LATERAL + i, S.VELOCITY + S.WHEELSET_YAW + i,
                     S.RAIL + 2 * i, S.RAIL + 2 * i + 1])


@njit(cache=True)
def contact_columns(i: int) -> np.ndarray:
    """States the contact of wheelset ``i`` depends on: y_W, ψ_W, ẏ_W, ψ̇_W, y_R left, right."""
    return np.array([S.WHEELSET_LATERAL + i, S.WHEELSET_YAW + i,
                     S.VELOCITY + S.WHEELSET_LATERAL + i, S.VELOCITY + S.WHEELSET_YAW + i,
                     S.RAIL + 2 * i, S.RAIL + 2 * i + 1])


@njit(cache=True)
def _wheelset_terms(x, p, mode, i, rates, margins):
    """Contact of wheelset ``i``: its contributions to the ``contact_rows`` of ẋ into ``rates``
    (F_Y/m_W, M_Z/I_WZ, the two rail rates, zero for quasi-static rails) and, unless
    ``margins`` is empty, its wheels' columns of the ``contact_margins`` array."""
    left, right, rate_left, rate_right, out = wheelset_with_rails(x, p, mode, i)
    quasi_static = p[P.RAIL_DAMPING] == 0.0
    rates[0] = out[0] / p[P.MASS_WHEELSET]
    rates[1] = out[1] / p[P.YAW_INERTIA_WHEELSET]
    rates[2] = 0.0 if quasi_static else rate_left
    rates[3] = 0.0 if quasi_static else rate_right
    if margins.shape[1] == 0:
        return
    y = x[S.WHEELSET_LATERAL + i]
    for k, (excursion, deflection) in enumerate(((y - left, left), (right - y, -right))):
        wheel = 2 * i + k
        margins[:, wheel] = np.inf
        if mode[wheel]:
            margins[RELEASE, wheel] = out[4 + k]
            margins[CLIMB, wheel] = min(1.0 - deflection / p[P.FLANGE_TOLERANCE],
                                        out[6 + k] / p[P.AXLE_LOAD])
        else:
            margins[ONSET, wheel] = p[P.FLANGE_CLEARANCE] + CONTACT_TOLERANCE - excursion


@njit(cache=True)
def contact_rates(x: np.ndarray, p: np.ndarray, mode: np.ndarray, i: int) -> np.ndarray:
    """Contributions of the contact of wheelset ``i`` to the ``contact_rows`` of ẋ:
    F_Y/m_W, M_Z/I_WZ and the two rail rates (zero for quasi-static rails, C_R = 0)."""
    rates = np.empty(4)
    _wheelset_terms(x, p, mode, i, rates, np.empty((3, 0)))
    return rates


@njit(cache=True)
def _evaluate(x, p, mode, margins):
    q = x[:S.N_COORDINATES]
    v = x[S.VELOCITY:S.VELOCITY + S.N_COORDINATES]
    force = np.zeros(S.N_COORDINATES)
    add_suspension_forces(q, v, p, force)
    dx = np.zeros(S.N_STATES)
    dx[:S.N_COORDINATES] = v
    dx[S.VELOCITY:S.VELOCITY + S.N_COORDINATES] = force / mass_vector(p)
    rates = np.empty(4)
    for i in range(S.N_WHEELSETS):
        _wheelset_terms(x, p, mode, i, rates, margins)
        rows = contact_rows(i)
        for r in range(4):
            dx[rows[r]] += rates[r]
    return dx


@njit(cache=True)
def derivatives(x: np.ndarray, p: np.ndarray, mode: np.ndarray) -> np.ndarray:
    """ẋ of the 42-state model (state layout in ``solver.nonlinear.states``)."""
    return _evaluate(x, p, mode, np.empty((3, 0)))


@njit(cache=True)
def derivatives_and_margins(x: np.ndarray, p: np.ndarray, mode: np.ndarray):
    """ẋ and the ``contact_margins`` array from one evaluation of the contact."""
    margins = np.empty((3, S.N_RAILS))
    return _evaluate(x, p, mode, margins), margins


@njit(cache=True)
def contact_jacobian(x: np.ndarray, p: np.ndarray, mode: np.ndarray, i: int,
                     step: float) -> np.ndarray:
    """∂(contact_rates)/∂(contact_columns) of wheelset ``i`` (4 × 6, central differences)."""
    columns = contact_columns(i)
    block = np.empty((4, 6))
    probe = x.copy()
    for c in range(6):
        k = columns[c]
        probe[k] = x[k] + step
        forward = contact_rates(probe, p, mode, i)
        probe[k] = x[k] - step
        backward = contact_rates(probe, p, mode, i)
        probe[k] = x[k]
        block[:, c] = (forward - backward) / (2.0 * step)
    return block


@njit(cache=True)
def jacobian(x: np.ndarray, p: np.ndarray, mode: np.ndarray, step: float) -> np.ndarray:
    """∂ẋ/∂x by central differences of ``derivatives`` with absolute step ``step``."""
    n = x.size
    jac = np.empty((n, n))
    probe = x.copy()
    for k in range(n):
        probe[k] = x[k] + step
        forward = derivatives(probe, p, mode)
        probe[k] = x[k] - step
        backward = derivatives(probe, p, mode)
        probe[k] = x[k]
        jac[:, k] = (forward - backward) / (2.0 * step)
    return jac


@njit(cache=True)
def contact_margins(x: np.ndarray, p: np.ndarray, mode: np.ndarray) -> np.ndarray:
    """Per wheel (column 2 i + k, k = 0 left, 1 right), the quantities that change sign at a
    contact transition (Sections 3.4, 3.6), one row per kind:

    - ONSET: y_FC + 1 nm − net excursion of the wheel towards its rail, m (tread wheels; the
      nanometre lets a wheel released exactly at y_FC start its tread segment off zero);
    - RELEASE: flange normal load F_NLF, N (flanging wheels);
    - CLIMB: min(1 − rail deflection / y_FCTOL, tread normal load / N), - (flanging wheels):
      the rail has yielded by the two-point travel, or the tread has unloaded.
    Entries that do not apply to a wheel's current mode are +inf.
    """
    return derivatives_and_margins(x, p, mode)[1]


@njit(cache=True)
def wheel_margin(x: np.ndarray, p: np.ndarray, mode: np.ndarray, wheel: int,
                 kind: int) -> float:
    """One entry of ``contact_margins``, from the contact of that wheel's wheelset only."""
    margins = np.empty((3, S.N_RAILS))
    _wheelset_terms(x, p, mode, wheel // 2, np.empty(4), margins)
    return margins[kind, wheel]
