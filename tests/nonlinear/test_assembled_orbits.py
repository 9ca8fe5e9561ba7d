"""Periodic hunting orbits of the assembled vehicles by shooting (``solver.assembly.orbits``,
issue 25): the half-period map's symmetry, its replay, and its orbits next to the Hopf point
against the linear model they bifurcate from (vehicle15 and the six-axle locomotive on
S1002/UIC60, 1:40, 1435 mm), and the command line's diagram of an assembled family."""

from __future__ import annotations

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from app.cli import cli
from solver import presets
from solver.assembly import nonlinear_integrator as integrator
from solver.assembly.nonlinear import NonlinearContact, NonlinearVehicle
from solver.assembly.orbits import AssembledOrbits
from solver.contact.tables import pair_constraints
from solver.nonlinear.shooting import floquet_multipliers
from solver.stability.critical_speed import scan

S1002_UIC60 = pair_constraints("s1002", "uic60")
HOPF_TOLERANCE = 0.005
"""Relative: the brief's bound on the first orbits' speed and period against the Hopf point
(they lie 0.1 m/s above it at 0.06 mm: the branch leaves at an angle, see
``AssembledOrbits._branch_direction``)."""


@pytest.fixture(params=["mit-conventional-new", "locomotive-6axle"], scope="module",
                ids=["vehicle15", "loco21"])
def orbits(request) -> AssembledOrbits:
    vehicle = NonlinearVehicle.of(presets.load(request.param),
                                  NonlinearContact(geometry=S1002_UIC60))
    return AssembledOrbits(vehicle, rtol=1e-6, tolerance=1e-4)


def test_the_kernel_is_odd_so_minus_identity_maps_orbits_to_orbits(orbits):
    """f(−x) = −f(x) for states in tread and in flange contact (R = −I, the symmetry the
    half-period map closes with)."""
    rng = np.random.default_rng(7)
    v = orbits.vehicle
    for amplitude in (1e-4, 3e-3, 9e-3):  # centre, tread, past y_fc = 6.24 mm
        x = amplitude * rng.standard_normal(orbits.n_states)
        f = v.derivatives(x, 30.0)
        assert np.max(np.abs(v.derivatives(-x, 30.0) + f)) <= 1e-12 * np.max(np.abs(f))


def test_a_replay_of_the_logged_run_is_the_run(orbits):
    """``replay_batch`` from the logged start with the logged p is the adaptive run itself,
    and a perturbed start moves the end smoothly: forward and central differences of step
    1e-7 agree to their truncation error (measured 3e-5 relative); differences of adaptive
    runs at rtol 1e-6 would carry noise of order rtol/step = 10."""
    u = orbits.u_hopf + 0.05 * orbits.tangent_hopf
    run, _ = orbits.evaluate(u, orbits.start_mode())
    _, period, _, p = orbits.split(u)
    end = orbits._replayed_ends(run, run.start[None, :], p, period)[0]
    assert np.max(np.abs(end - run.end)) <= 1e-13 * np.max(np.abs(run.end))
    step = 1e-7 * orbits.scale
    k = orbits.section + 1
    e = np.zeros(orbits.n_states)
    e[k] = step[k]
    plus, minus = orbits._replayed_ends(run, np.array([run.start + e, run.start - e]),
                                        p, period)
    forward, central = (plus - end) / step[k], (plus - minus) / (2 * step[k])
    assert np.max(np.abs(forward - central)) <= 1e-3 * np.max(np.abs(central))


def test_the_orbits_are_born_at_the_linear_critical_speed(orbits):
    """The first orbit of the branch (section rate 1 % of y_fc ω_H, ≈0.06 mm) lies at the
    linear critical speed of the same model and at its hunting period within 0.5 %, and its
    trivial Floquet multiplier is 1: the shooting map and the linear system agree."""
    linear = scan(orbits.vehicle.linear_system()).critical_speed
    assert linear is not None and orbits.hopf_speed == pytest.approx(linear, rel=1e-9)
    first = orbits.u_hopf + orbits.tangent_hopf * (
        0.01 / orbits.tangent_hopf[orbits.amplitude_unknown])  # _branch_direction's orbit
    run, residual = orbits.evaluate(first, orbits.start_mode())
    assert np.max(np.abs(residual)) <= 1e-4
    _, period, speed, p = orbits.split(first)
    assert speed == pytest.approx(linear, rel=HOPF_TOLERANCE)
    assert period == pytest.approx(orbits.hopf_period, rel=HOPF_TOLERANCE)
    _, states = orbits.jacobian(first, run)
    _, trivial = floquet_multipliers(states, orbits.flow(run, p) / orbits.scale)
    assert abs(trivial - 1.0) <= 1e-3


def test_the_orbit_is_mirror_symmetric_over_a_full_period(orbits):
    """Integrated over a whole period (adaptive, not the half-period map), the first orbit
    passes through −x₀ at T/2 and closes at T, to the integration tolerance."""
    u = orbits.u_hopf + orbits.tangent_hopf * (
        0.01 / orbits.tangent_hopf[orbits.amplitude_unknown])
    x0, period, _, p = orbits.split(u)
    v = orbits.vehicle
    times = np.array([0.5 * period, period])
    samples, n, *_ = integrator.integrate(
        x0, v.inverse_mass, v.stiffness, v.damping, v.wheelsets, v.elements, orbits.geometry, p,
        period,
        times, 1e-9, 1e-15, period / 200)
    size = np.max(np.abs(x0))
    assert n == 2
    assert np.max(np.abs(samples[0] + x0)) <= 1e-3 * size
    assert np.max(np.abs(samples[1] - x0)) <= 1e-3 * size


def test_the_command_line_draws_an_assembled_family_s_diagram(tmp_path):
    """``raildyn hunting PRESET --bifurcation`` runs the assembled orbits through the
    registry (the preset's own AAR 1:20/worn-rail table) and draws them."""
    plot = tmp_path / "diagram.png"
    run = CliRunner().invoke(cli, ["hunting", "locomotive-6axle", "--bifurcation",
                                   "--speed-range", "40 m/s:45 m/s", "--plot", str(plot),
                                   "--json"])
    assert run.exit_code == 0, run.output
    diagram = json.loads(run.output)
    assert diagram["origin"] == "hopf" and len(diagram["points"]) > 10
    assert diagram["points"][0]["speed"] == pytest.approx(diagram["hopf_speed"], rel=0.005)
    assert plot.read_bytes().startswith(b"\x89PNG")
