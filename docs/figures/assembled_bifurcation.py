"""Draws figures/assembled-bifurcation-s1002.png (docs/validation.md, "Nonlinear hunting of
the assembled families"): the ramp-down's branch of every assembled family on S1002/UIC60
(1:40, 1435 mm) and its linear and nonlinear critical speeds.

    PYTHONPATH=. python docs/figures/assembled_bifurcation.py
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from solver import presets
from solver.assembly.nonlinear import NonlinearContact, NonlinearVehicle
from solver.assembly.nonlinear_critical_speed import ramp_critical_speed
from solver.contact.tables import pair_constraints

FAMILIES = (("mit-conventional-new", "MIT vehicle15"), ("locomotive-4axle", "loco17"),
            ("locomotive-6axle", "loco21"), ("freight-three-piece", "Garg freight25"))


def main() -> None:
    table = pair_constraints("s1002", "uic60")
    figure, axes = plt.subplots(2, 2, figsize=(10, 7), sharey=True)
    for axis, (preset, title) in zip(axes.flat, FAMILIES):
        vehicle = NonlinearVehicle.of(presets.load(preset), NonlinearContact(geometry=table))
        result = ramp_critical_speed(vehicle)
        linear, critical = result.linear_critical_speed, result.critical_speed
        print(f"{preset}: linear {linear:.2f} m/s, nonlinear {critical:.2f} m/s, "
              f"{result.hunting_kind} hunting")
        for held, marker in ((True, "o"), (False, "x")):
            points = [b for b in result.branch if b.persistent == held]
            axis.plot([b.speed for b in points], [1e3 * b.amplitude for b in points], marker,
                      color="C0", label="limit cycle (holds)" if held else "decays")
        top = max(b.speed for b in result.branch)
        axis.plot([0.6 * critical, linear], [0, 0], "-", color="k", label="centred: stable")
        axis.plot([linear, top], [0, 0], "--", color="k", label="centred: unstable")
        axis.axvline(linear, color="C3", lw=0.8, label=f"linear {linear:.1f} m/s")
        axis.axvline(critical, color="C2", lw=0.8, label=f"nonlinear {critical:.1f} m/s")
        axis.axhline(1e3 * vehicle.geometry.flange_clearance, color="grey", lw=0.5, ls=":")
        axis.set_title(f"{title} ({preset}), {result.hunting_kind} hunting")
        axis.set_xlabel("speed, m/s")
        axis.set_ylabel("wheelset1 lateral amplitude, mm")
        axis.legend(fontsize=7)
    figure.suptitle("Assembled families on S1002/UIC60 1:40, 1435 mm: ramp-down branch "
                    "(dotted: flange clearance)")
    figure.tight_layout()
    figure.savefig(Path(__file__).with_name("assembled-bifurcation-s1002.png"), dpi=110)


if __name__ == "__main__":
    main()
