"""Issue 25: the exact wheel/rail Jacobians against the central differences they replace or
stand beside, CPU time, interleaved in one process (medians).

- wagon42's contact block (``solver.nonlinear.contact.tread_jacobian``: the load fixed
  point's implicit derivative, complex-step partials) against central differences of
  ``wheelset_contact`` in its six states (12 calls, step 1e-9: what the wagon's
  linearisation took before), one wheelset at its operating point, 40 m/s;
- the assembled kernel's block (``solver.assembly.wheelset_jacobian.wheelset_block``)
  against ``nonlinear_kernel.contact_block`` (8 calls, what the integrator uses), the
  six-axle locomotive on S1002/UIC60 off centre;
each with App. G's heuristic (the presets' law) and FASTSIM (the dearest law); and the
wagon's whole linear analysis (``stability.analyze``)."""

from __future__ import annotations

import time

import numpy as np

from benchmarks.timing import interleaved_medians, median_seconds
from solver import presets, stability
from solver.assembly import nonlinear_kernel as kernel
from solver.assembly.nonlinear import NonlinearContact, NonlinearVehicle
from solver.assembly.nonlinear_integrator import JACOBIAN_STEP
from solver.assembly.wagon import wagon
from solver.assembly.wheelset_jacobian import wheelset_block
from solver.contact.tables import pair_constraints
from solver.nonlinear import parameters as P
from solver.nonlinear.contact import tread_jacobian, wheelset_contact
from solver.nonlinear.linearization import JACOBIAN_STEP as WAGON_STEP

REPEAT = 20
LAWS = ("mit-heuristic", "fastsim")


def _differences(state: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Central differences of ``wheelset_contact`` in tread contact, step 1e-9."""
    columns = []
    for e in np.eye(6) * WAGON_STEP:
        forward = np.array(wheelset_contact(*(state + e), 0, 0, p)[:4])
        columns.append((forward - np.array(wheelset_contact(*(state - e), 0, 0, p)[:4]))
                       / (2.0 * WAGON_STEP))
    return np.array(columns).T


def run() -> list[dict]:
    return [row for law in LAWS for row in _rows(law)]


def _rows(law: str) -> list[dict]:
    spec = presets.load("indian-freight-empty").with_overrides({"wheel_rail.creep_law": law})
    p = P.pack(spec, 40.0)
    rails = wagon(spec)._operating_rails(p)
    state = np.array([0.0, 0.0, 0.0, 0.0, rails[0], rails[1]])
    exact_s, differences_s = interleaved_medians(
        [lambda: tread_jacobian(state, 0, 0, p), lambda: _differences(state, p)],
        REPEAT, clock=time.process_time)
    rows = [{"case": f"wagon42 contact block, {law}: exact / central differences",
             "median_s": exact_s, "differences_s": differences_s,
             "ratio": exact_s / differences_s, "target_s": None},
            {"case": f"wagon42 stability.analyze, {law}",
             "median_s": median_seconds(lambda: stability.analyze(spec), 5,
                                        clock=time.process_time),
             "target_s": None}]
    vehicle = NonlinearVehicle.of(presets.load("locomotive-6axle"), NonlinearContact(
        geometry=pair_constraints("s1002", "uic60"), creep_law=law))
    g, q = vehicle.geometry.kernel_array(), vehicle.kernel_parameters(30.0)
    x = np.zeros(2 * len(vehicle.model.dofs))
    n, (iy, ipsi) = len(vehicle.model.dofs), vehicle.wheelsets[0]
    x[[iy, ipsi, n + iy, n + ipsi]] = 3.137e-3, 2e-3, 0.02, 0.01
    exact_s, differences_s = interleaved_medians(
        [lambda: wheelset_block(x[iy], x[ipsi], x[n + iy], x[n + ipsi], g, q),
         lambda: kernel.contact_block(x, n, iy, ipsi, g, q, JACOBIAN_STEP)],
        REPEAT * 10, clock=time.process_time)
    rows.append({"case": f"assembled kernel wheelset block, {law}: exact / differences",
                 "median_s": exact_s, "differences_s": differences_s,
                 "ratio": exact_s / differences_s, "target_s": None})
    return rows
