"""One unit system switch: every CLI table header shows its unit, and SI and imperial CSV
files hold the same numbers once their headers' units are read back."""

import csv
import io
import json
import re

import pytest
from typer.testing import CliRunner

from app.cli import cli
from app.plots.units import DISPLAY
from app.studies.schemas import ResolvedAxis
from app.studies.service import OUTPUTS, csv_table
from solver.units import to_si

TEXT_COLUMNS = {"truck", "direction", "mode", "branch", "flange contacts"}
"""Columns of names and counts, without a unit."""


def run(*args: str) -> str:
    result = CliRunner().invoke(cli, list(args), env={"COLUMNS": "250"})
    assert result.exit_code == 0, result.output
    return result.output


def headers(output: str) -> list[list[str]]:
    """Header cells of every rich table in ``output`` (the rows between ┃ … ┃)."""
    return [[cell.strip() for cell in line.strip().strip("┃").split("┃")]
            for line in output.splitlines() if line.startswith("┃")]


COMMANDS = [
    ("stability", "mit-conventional-new", "--model", "vehicle15"),
    ("curving", "mit-conventional-new", "--degree-of-curve", "2", "--cant-deficiency", "50 mm"),
    ("contact", "s1002/uic60"),
]


@pytest.mark.parametrize("units", ["si", "imperial"])
@pytest.mark.parametrize("command", COMMANDS, ids=[c[0] for c in COMMANDS])
def test_every_table_header_shows_its_unit(command, units):
    tables = headers(run(*command, "--units", units))
    assert tables
    for cell in (c for row in tables for c in row):
        assert cell in TEXT_COLUMNS or re.search(r"\[[^\]]+\]$", cell), cell
    if units == "imperial" and command[0] == "stability":
        assert "speed [mph]" in tables[0]


def test_curving_speaks_one_system():
    si = run("curving", "mit-conventional-new", "--degree-of-curve", "2", "--units", "si")
    imperial = run("curving", "mit-conventional-new", "--degree-of-curve", "2",
                   "--units", "imperial")
    assert si.startswith("R = ") and "mm" in si.splitlines()[0] and " rad" not in si
    assert imperial.startswith("2.00° curve") and " in" in imperial.splitlines()[0]
    assert "[ft·lbf/ft]" in imperial and "[mm]" not in imperial


def test_contact_gives_the_rail_inclination_as_a_ratio():
    assert "rail inclination 1:40" in run("contact", "s1002/uic60")


def _read(text: str) -> tuple[list[str], list[list[str]]]:
    rows = list(csv.reader(io.StringIO(text)))
    return rows[0], rows[1:]


def _in_si(header: str, cell: str) -> float:
    unit = re.search(r"\[([^\]]+)\]$", header).group(1)
    return float(cell) if unit == "-" else to_si(f"{cell} {unit}", _si_unit_of(unit))


def _si_unit_of(display: str) -> str:
    return next(si for si, shown in DISPLAY.items() if display in shown and si != "degree")


def assert_same_after_conversion(si_text: str, imperial_text: str) -> None:
    si_header, si_rows = _read(si_text)
    imperial_header, imperial_rows = _read(imperial_text)
    assert [h.split(" [")[0] for h in si_header] == [h.split(" [")[0] for h in imperial_header]
    for si_row, imperial_row in zip(si_rows, imperial_rows, strict=True):
        for h_si, h_imp, a, b in zip(si_header, imperial_header, si_row, imperial_row,
                                        strict=True):
            if "[" not in h_si or a == "":
                assert a == b
                continue
            assert _in_si(h_imp, b) == pytest.approx(_in_si(h_si, a), rel=1e-12, abs=1e-15)


@pytest.mark.parametrize("kind", sorted(OUTPUTS))
def test_study_csv_agrees_in_si_and_imperial(kind):
    axes = [ResolvedAxis(field="primary.longitudinal_stiffness", unit="N/m",
                         values=[1.4e6, 2.9e6]),
            ResolvedAxis(field="curve.cant_deficiency", unit="rad", values=[0.0, 0.05])]
    rows = [{"index": k, "point": {"primary.longitudinal_stiffness": v,
                                   "curve.cant_deficiency": 0.05 * k},
             "error": None, **{name: 1.5 + k for name, _ in OUTPUTS[kind]}}
            for k, v in enumerate([1.4e6, 2.9e6])]
    solved = ("secondary.yaw_stiffness", "N*m/rad")
    si, imperial = (csv_table(kind, axes, rows, units, solved) for units in ("si", "imperial"))
    assert_same_after_conversion(si, imperial)
    if kind == "target":
        assert "secondary.yaw_stiffness [N·m/rad]" in si.splitlines()[0]
        assert "[SI]" not in si


def test_contact_function_csv_agrees_in_si_and_imperial(tmp_path):
    files = {units: tmp_path / f"{units}.csv" for units in ("si", "imperial")}
    for units, path in files.items():
        run("contact", "s1002/uic60", "--units", units, "--csv", str(path), "--json")
    si, imperial = files["si"].read_text(), files["imperial"].read_text()
    assert si.splitlines()[0].startswith("y [m],roll [rad],")
    assert imperial.splitlines()[0].startswith("y [in],roll [deg],")
    assert_same_after_conversion(si, imperial)


def test_contact_plot(tmp_path):
    figure = tmp_path / "functions.svg"
    report = json.loads(run("contact", "s1002/uic60", "--plot", str(figure), "--json",
                            "--units", "imperial"))
    assert report["functions"] is None and report["gauge"] == 1.435  # JSON stays SI
    assert b"<svg" in figure.read_bytes()[:400]


def test_fixed_choices_are_listed_in_help():
    text = run("stability", "--help")
    for choices in ("truck6|vehicle15", "front|rear", "si|imperial"):
        assert choices in text


def test_the_command_line_loads_no_numerics_until_a_command_runs():
    import subprocess
    import sys

    probe = ("import sys, app.cli; heavy = [m for m in ('numpy', 'solver', 'matplotlib', "
             "'sqlalchemy', 'uvicorn', 'scipy', 'numba') if m in sys.modules]; print(heavy)")
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                         check=True)
    assert out.stdout.strip() == "[]"


def test_stability_of_the_freight_wagon_from_the_lazy_command_line():
    out = run("stability", "indian-freight-empty", "--units", "imperial")
    assert out.startswith("critical speed 98.71 mph") and "hunting (kinematic)" in out
