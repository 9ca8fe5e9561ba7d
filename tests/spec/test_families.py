"""The family registry (issue 25): one declaration of each family's spec class, linear
models and analyses, and every other view derived from it."""

from __future__ import annotations

import re
import subprocess
import sys
import typing
from dataclasses import replace
from pathlib import Path

import pytest

from app.cli.choices import Model
from app.errors import InvalidInput
from app.vehicles import FAMILY_TAGS, VehicleInput, check_spec_family
from solver import families, presets, stability
from solver.families import FAMILIES, UnsupportedAnalysis
from solver.spec import SpecError, spec_class
from solver.stability.result import ModelName
from tests.registry import changed

ROOT = Path(__file__).resolve().parents[2]


CONFIGURATIONS = [(f, c) for f in FAMILIES.values() for c in f.configurations]


def test_spec_class_and_the_http_union_are_the_registry():
    assert {f.tag(c): spec_class({"kind": f.kind, **({f.discriminator: c.name}
                                                     if f.discriminator else {})})
            for f, c in CONFIGURATIONS} == {f.tag(c): c.spec_class for f, c in CONFIGURATIONS}
    assert spec_class({}) is FAMILIES[families.DEFAULT_KIND].configurations[0].spec_class
    assert {f.tag(c) for f, c in CONFIGURATIONS} == FAMILY_TAGS
    assert set(typing.get_args(families.Vehicle)) == {c.spec_class for _, c in CONFIGURATIONS}
    for f, c in CONFIGURATIONS:
        spec = VehicleInput(preset=c.example_preset).resolve()
        assert type(spec) is c.spec_class and families.family_of(spec) is f
        assert families.configuration_of(spec) is c
        parsed = VehicleInput.model_validate({"spec": spec.model_dump()}).resolve()
        assert type(parsed) is c.spec_class


def test_the_three_piece_kinds_are_one_family_and_its_spec_without_a_frame_is_rigid():
    """Issue 25: the Kanoje wagon and Garg's car are the rigid-frame and side-frame
    configurations of one kind; a spec of the kind without ``truck_frame`` (the wagon's
    form before the merge) is the rigid-frame one."""
    wagon, car = presets.load("indian-freight-empty"), presets.load("freight-three-piece")
    assert wagon.kind == car.kind == "three-piece-freight"
    assert (wagon.truck_frame, car.truck_frame) == ("rigid", "side-frames")
    before = {k: v for k, v in wagon.model_dump().items() if k != "truck_frame"}
    assert spec_class(before).parse(before) == wagon
    assert VehicleInput.model_validate({"spec": before}).resolve() == wagon


def test_the_former_kind_is_read_as_the_side_frame_configuration_with_a_warning():
    """``three-piece-freight-car`` (before the merge) stays readable for one release:
    files, stored specs and requests of it are parsed into the new form, with a
    DeprecatedKindWarning."""
    car = presets.load("freight-three-piece")
    old = {**{k: v for k, v in car.model_dump().items() if k != "truck_frame"},
           "kind": "three-piece-freight-car"}
    with pytest.warns(families.DeprecatedKindWarning, match="three-piece-freight-car.*2027"):
        assert spec_class(old).parse(old) == car
    with pytest.warns(families.DeprecatedKindWarning):
        assert VehicleInput.model_validate({"spec": old}).resolve() == car
    assert families.family("three-piece-freight-car") is FAMILIES["three-piece-freight"]


def test_a_model_of_the_other_configuration_is_refused_naming_both():
    with pytest.raises(ValueError, match=r"'freight25' does not analyse.*truck_frame "
                                         r"'rigid'.*use 'wagon42'"):
        stability.resolve_model(presets.load("indian-freight-empty"), "freight25")
    with pytest.raises(ValueError, match=r"'wagon42' does not analyse.*'side-frames'"):
        stability.build_model(presets.load("freight-three-piece"), "wagon42")


def test_an_unknown_kind_is_refused_with_the_registry_s_kinds():
    with pytest.raises(ValueError, match="kind must be one of generic-truck") as caught:
        VehicleInput.model_validate({"spec": {"kind": "tram"}})
    assert all(f"{kind} (" in str(caught.value) for kind in FAMILIES)


def test_the_static_model_names_are_the_registry_s():
    """ModelName (a Literal for the schema) and the CLI's --model choices list exactly the
    registry's linear models."""
    assert sorted(typing.get_args(ModelName)) == sorted(families.linear_model_names())
    assert sorted(m.value for m in Model) == sorted(families.linear_model_names())


@pytest.mark.parametrize(("family", "configuration"), CONFIGURATIONS,
                         ids=[f.tag(c) for f, c in CONFIGURATIONS])
def test_every_linear_model_of_every_configuration_builds(family, configuration):
    spec = presets.load(configuration.example_preset)
    for name in configuration.linear_models:
        if configuration.fits(spec, name) is None:
            assert stability.build_model(spec, name).size > 0
        else:
            with pytest.raises(ValueError, match=name):
                stability.resolve_model(spec, name)
    assert stability.resolve_model(spec, None) == configuration.default_model_for(spec)


def test_an_unsupported_analysis_names_the_family_the_configuration_and_the_analysis(
        monkeypatch):
    """Every configuration curves (issue 26), so the wagon's curving is taken away here to
    see the refusal a configuration without an analysis gets; Garg's car, the other
    configuration of the family, still curves and is named among those that do."""
    family = FAMILIES["three-piece-freight"]
    rigid, side_frames = family.configurations
    monkeypatch.setitem(FAMILIES, "three-piece-freight", changed(
        family, "rigid", analyses=rigid.analyses - {"curving"}))
    wagon = presets.load("indian-freight-empty")
    with pytest.raises(UnsupportedAnalysis) as caught:
        families.require(wagon, "curving")
    error = caught.value
    assert isinstance(error, SpecError) and isinstance(error, ValueError)
    assert error.errors[0][0] == "kind"
    for words in ("steady-state curving is not available for the three-piece freight car "
                  "family (kind 'three-piece-freight'; truck_frame 'rigid'",
                  "generic-truck", "mit-conventional-new", "locomotive-4axle",
                  "truck_frame 'side-frames'", "freight-three-piece"):
        assert words in error.message
    with pytest.raises(InvalidInput) as refused:
        check_spec_family("curving", "linear", wagon)
    assert refused.value.errors == [("preset", error.message)]
    assert families.require(presets.load("freight-three-piece"), "curving") is side_frames
    assert "curving" in FAMILIES["three-piece-freight"].analyses


def test_the_checks_follow_the_registry(monkeypatch):
    """Take curving from the generic truck and nonlinear hunting from the locomotive: the
    service's, the command line's and ``solver.nonlinear``'s checks follow (they hold no
    list of their own)."""
    truck, loco = FAMILIES["generic-truck"], FAMILIES["locomotive"]
    monkeypatch.setitem(FAMILIES, "generic-truck", changed(
        truck, analyses=truck.analyses - {"curving"}))
    monkeypatch.setitem(FAMILIES, "locomotive", changed(
        loco, analyses=loco.analyses - {"nonlinear-hunting"}, nonlinear=None))
    mit = presets.load("mit-conventional-new")
    with pytest.raises(InvalidInput) as refused:
        check_spec_family("curving", "linear", mit)
    assert "is not available for the MIT generic truck" in refused.value.errors[0][1]
    locomotive = presets.load("locomotive-4axle")
    with pytest.raises(InvalidInput) as refused:
        check_spec_family("stability", "nonlinear", locomotive)
    assert refused.value.errors[0][0] == "options.method"
    assert "indian-freight-empty" in refused.value.errors[0][1]
    from solver import nonlinear

    with pytest.raises(UnsupportedAnalysis, match=r"nonlinear hunting.*'locomotive'"):
        nonlinear.critical_speed(locomotive)
    from typer.testing import CliRunner

    from app.cli import cli

    result = CliRunner().invoke(cli, ["curving", "mit-conventional-new",
                                      "--degree-of-curve", "5"])
    words = " ".join(re.sub("[│╭╮╰╯─]", " ", result.output).split())
    assert result.exit_code == 2 and "steady-state curving is not available" in words
    assert "curving: no" in _table_row(families.capability_table(), "generic-truck")
    result = CliRunner().invoke(cli, ["hunting", "locomotive-4axle"])
    words = " ".join(re.sub("[│╭╮╰╯─]", " ", result.output).split())
    assert result.exit_code == 2 and "nonlinear hunting (time simulation" in words
    assert "nonlinear-hunting: no" in _table_row(families.capability_table(), "locomotive")


def test_a_configuration_needs_a_nonlinear_backend_for_nonlinear_hunting_and_only_it():
    wagon = FAMILIES["three-piece-freight"].configurations[0]
    with pytest.raises(ValueError, match="nonlinear backend"):
        replace(wagon, nonlinear=None)
    with pytest.raises(ValueError, match="nonlinear backend"):
        changed(FAMILIES["locomotive"], analyses=frozenset({"linear-stability"}))


def test_a_family_of_several_configurations_names_them_by_a_discriminator():
    three_piece = FAMILIES["three-piece-freight"]
    with pytest.raises(ValueError, match="discriminator"):
        replace(three_piece, discriminator=None)
    with pytest.raises(ValueError, match="uniquely"):
        replace(three_piece, configurations=three_piece.configurations[:1] * 2)
    with pytest.raises(ValueError, match="former kind"):
        replace(three_piece, former_kinds={"three-piece-freight-car": "bogie"})
    rigid, side_frames = three_piece.configurations
    with pytest.raises(ValueError, match="must default to its family's kind"):
        replace(three_piece, configurations=(replace(rigid, name="side-frames"),
                                             replace(side_frames, name="rigid")))


def _table_row(table: str, kind: str) -> str:
    head = [cell.strip() for cell in table.splitlines()[0].strip("|").split("|")]
    row = next(line for line in table.splitlines() if f"(`{kind}`)" in line)
    cells = [cell.strip() for cell in row.strip("|").split("|")]
    return "; ".join(f"{h}: {c}" for h, c in zip(head, cells, strict=True))


def test_docs_api_carries_the_registry_s_capability_table():
    text = (ROOT / "docs" / "api.md").read_text()
    assert families.capability_table() in text, (
        "docs/api.md's capability table is stale: paste solver.families.capability_table()")


KINDS = "|".join(re.escape(kind) for kind in FAMILIES)
FAMILY_LIST = re.compile(
    rf"""(Tag\(|[=!]=\s*|\{{\s*)["']({KINDS})["']|["']({KINDS})["']\s*:"""
    r"|(if|elif|and|or|not) isinstance\([^)]*\b(VehicleSpec|FreightWagonSpec|"
    r"ThreePieceFreightCarSpec|LocomotiveSpec)\b"
    r"|import solver\.nonlinear\s+# noqa|\bLinearFamily\(")
"""What the old lists looked like: a dict keyed by kind, a Tag, a kind compared, a branch
on a family's spec class, an import for its registration side effect."""
ALLOWED = {"solver/families.py", "solver/presets/chapter7.py"}
"""The registry itself, and a preset that states its own kind."""


def test_no_other_list_of_what_a_family_supports():
    found = [f"{path.relative_to(ROOT)}:{n}: {line.strip()}"
             for top in ("app", "solver") for path in sorted((ROOT / top).rglob("*.py"))
             if str(path.relative_to(ROOT)) not in ALLOWED
             for n, line in enumerate(path.read_text().splitlines(), 1)
             if FAMILY_LIST.search(line)]
    assert not found, "derive these from solver.families:\n" + "\n".join(found)


def test_the_wagon_s_linear_model_needs_no_import_side_effect():
    """``stability.build_model`` and ``analyze`` of the wagon in a fresh interpreter, with
    nothing imported first (the registry imports the model when it builds it)."""
    code = (
        "from solver import presets, stability\n"
        "spec = presets.load('indian-freight-empty')\n"
        "assert stability.build_model(spec).size == 17\n"
        "r = stability.analyze(spec, grid=stability.SpeedGrid(minimum=30, maximum=50, "
        "count=3))\n"
        "print(r.model)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=False, cwd=ROOT, timeout=600)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "wagon42"
