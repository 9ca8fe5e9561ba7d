"""Prints the table of docs/validation.md, "Nonlinear critical speed with friction elements":
the ramp-down's nonlinear critical speed of the MIT vehicle15 and Garg's freight car on
S1002/UIC60 (1:40, 1435 mm) with their friction elements off (friction surfaces as their
equivalent viscous dampers, limited springs stuck) and on (``friction_velocity`` v_ε:
wedges and centre plates F·tanh(ṡ/v_ε), the secondary yaw breakaway's slider a state),
the Hopf point of the kernel's own linearisation, the share of its limit each element's force
reaches on the lowest holding cycle, and Garg's car with friction by continuation.

    PYTHONPATH=. python docs/figures/assembled_friction.py
"""

from __future__ import annotations

import time

import numpy as np
from scipy.optimize import brentq

from solver import presets
from solver.assembly import nonlinear_kernel as kernel
from solver.assembly.nonlinear import NonlinearContact, NonlinearVehicle, simulate
from solver.assembly.nonlinear_critical_speed import (
    continuation_critical_speed,
    ramp_critical_speed,
)
from solver.contact.tables import pair_constraints
from solver.nonlinear.continuation import Attractor

FRICTION_VELOCITY = 1e-3
"""v_ε, m/s (rad/s for a centre plate and a yaw breakaway): 1/100 of the hunting's slip
rates (≈0.1 m/s, 0.1 rad/s at 4-6 mm and 4 Hz)."""
CASES = (("mit-conventional-new", "MIT vehicle15", {}),
         ("mit-conventional-new", "MIT vehicle15, T_b = 2 kN·m",
          {"secondary.yaw_breakaway_torque": 2.0e3}),
         ("freight-three-piece", "Garg freight25", {}))


def kernel_hopf(vehicle: NonlinearVehicle) -> tuple[float, float]:
    """(V, Hz) where the kernel's own Jacobian at centred running (the friction surfaces'
    F·tanh(ṡ/v_ε) there a damper F/v_ε, the sliders stuck) first has an eigenvalue with a
    positive real part, on 0.5 m/s steps from 5 m/s, bisected to 1e-3 m/s."""
    n = len(vehicle.model.dofs)
    geometry = vehicle.geometry.kernel_array()
    centred = vehicle.with_sliders(np.zeros(2 * n))

    def least_damped(speed: float) -> complex:
        jac = kernel.jacobian(centred, vehicle.inverse_mass, vehicle.stiffness,
                              vehicle.damping, vehicle.wheelsets, vehicle.elements, geometry,
                              vehicle.kernel_parameters(speed), 1e-9)
        values = np.linalg.eigvals(jac[:2 * n, :2 * n])
        return complex(values[np.argmax(values.real)])

    low = 5.0
    while least_damped(low + 0.5).real < 0:
        low += 0.5
    speed = brentq(lambda v: least_damped(v).real, low, low + 0.5, xtol=1e-3)
    return speed, abs(least_damped(speed).imag) / (2 * np.pi)


def element_loads(vehicle: NonlinearVehicle, speed: float, state: np.ndarray) -> str:
    """Per element row: its largest |force| over 2 s of the cycle, share of its limit."""
    run = simulate(vehicle, speed, 2.0, initial_state=state)
    history = np.array([run.states[label] for label in vehicle.state_labels()])
    n = len(vehicle.model.dofs)
    shares = []
    for row in vehicle.elements:
        s = row[4:] @ history[:n]
        if int(row[0]) == kernel.LIMITED_SPRING:
            force = row[1] * (s - history[2 * n + int(row[3])])
        else:
            force = row[2] * np.tanh((row[4:] @ history[n:2 * n]) / row[3])
        shares.append(float(np.abs(force).max() / row[2]))
    return ", ".join(f"{share:.2f}" for share in shares)


def main() -> None:
    table = pair_constraints("s1002", "uic60")
    for preset, title, overrides in CASES:
        spec = presets.load(preset).with_overrides(overrides)
        for velocity in (None, FRICTION_VELOCITY):
            start = time.process_time()
            vehicle = NonlinearVehicle.of(spec, NonlinearContact(geometry=table,
                                                                 friction_velocity=velocity))
            seeds: list[Attractor] = []
            result = ramp_critical_speed(vehicle, seeds=seeds)
            holding = [b for b in result.branch if b.persistent]
            lowest = min(holding, key=lambda b: b.speed) if holding else None
            seed = min(seeds, key=lambda a: a.speed) if seeds else None
            loads = (element_loads(vehicle, seed.speed, np.asarray(seed.state))
                     if velocity is not None and seed is not None else "-")
            hopf, frequency = kernel_hopf(vehicle)
            print(f"| {title} | {'on' if velocity else 'off'} | "
                  f"{result.linear_critical_speed:.2f} | {hopf:.2f}; {frequency:.2f} Hz | "
                  f"{result.critical_speed:.2f} | "
                  f"{result.hunting_kind} | "
                  f"{1e3 * lowest.amplitude if lowest else float('nan'):.1f} mm at "
                  f"{lowest.speed if lowest else float('nan'):.2f} | {loads} | "
                  f"{time.process_time() - start:.0f} s", flush=True)
    car = NonlinearVehicle.of(presets.load("freight-three-piece"), NonlinearContact(
        geometry=table, friction_velocity=FRICTION_VELOCITY))
    result = continuation_critical_speed(car)
    print(f"Garg freight25, friction on, by {result.method}: {result.critical_speed:.2f} m/s;"
          f" declined {result.declined}")


if __name__ == "__main__":
    main()
