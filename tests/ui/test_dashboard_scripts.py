"""The dashboard's pure display rules, run by Node on the shipped ES modules (issue 30):
one unit vocabulary ('-' for a dimensionless unit), options as text (no raw JSON), the
curve a study's points really ran on, and plot captions from titles, not slugs."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
from pathlib import Path

import pytest

STATIC = Path(__file__).resolve().parents[2] / "app" / "ui" / "static"
NODE = shutil.which("node")
FAKE_BROWSER = """
class Node {}
class Element extends Node {
  constructor(tag) { super(); this.tag = tag; this.attributes = {}; this.children = []; }
  setAttribute(name, value) { this.attributes[name] = value; }
  append(...children) { this.children.push(...children); }
  get text() { return this.children.map((c) => c.text ?? c.data).join(""); }
}
class Text extends Node { constructor(data) { super(); this.data = data; } }
globalThis.Node = Node;
globalThis.document = { createElement: (tag) => new Element(tag),
                        createTextNode: (data) => new Text(data) };
globalThis.sessionStorage = { getItem: () => null };
globalThis.localStorage = { getItem: () => null };
globalThis.fetch = async () => ({ ok: true, status: 200, blob: async () => "png" });
URL.createObjectURL = () => "blob:plot";
"""


def node(script: str) -> object:
    """The JSON that ``script`` (an ES module with ``static`` as the import base) prints."""
    if NODE is None:
        if os.environ.get("CI") == "true":
            pytest.fail("node is needed for the dashboard script tests")
        pytest.skip("node is not installed")
    run = subprocess.run([NODE, "--input-type=module", "-e", FAKE_BROWSER + script],
                         cwd=STATIC, capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stderr
    return json.loads(run.stdout)


def test_a_dimensionless_unit_is_a_dash():
    shown = node("""
import { unitLabel, withUnit } from "./format.js";
console.log(JSON.stringify([unitLabel("1"), unitLabel("dimensionless"), unitLabel("N/m"),
                            withUnit(0.05, "dimensionless"), withUnit(2, "N/m")]));
""")
    assert shown == ["-", "-", "N/m", "0.05", "2 N/m"]


def test_misalignment_is_shown_as_text_not_json():
    shown = node("""
import { optionsText } from "./format.js";
console.log(JSON.stringify(optionsText({degree_of_curve: 5, radius: null, superelevation: 0,
  misalignment: {lead_lateral: 0, lead_yaw: 0.002, trailing_lateral: 0, trailing_yaw: 0}})));
""")
    assert shown == ["degree_of_curve=5", "superelevation=0", "misalignment.lead_yaw=0.002"]


def test_a_study_s_curve_is_the_axis_that_varies_it():
    shown = node("""
import { studyCurve } from "./api.js";
const study = (axes, curving) => ({ axes: axes.map((field) => ({ field })), options: { curving } });
console.log(JSON.stringify([
  studyCurve(study(["curve.degree_of_curve"], { degree_of_curve: 10 })),
  studyCurve(study(["primary.longitudinal_stiffness"], { degree_of_curve: 10 })),
  studyCurve(study([], { degree_of_curve: 0, speed: 20 })),
  studyCurve(study([], null))]));
""")
    assert shown == [["text", "varied by the curve.degree_of_curve axis"], ["degrees", 10],
                     ["text", "tangent track"], None]


def test_a_plot_caption_is_its_title():
    shown = node("""
import { plotFigure } from "./dom.js";
const figure = await plotFigure("/studies/x/plots/critical-speed.png", "critical-speed",
                                "Critical speed against k_px");
console.log(JSON.stringify(figure.children.find((c) => c.tag === "figcaption").text));
""")
    assert shown == "Critical speed against k_px"
