"""``raildyn conicity --delta-r`` reads the ``field [unit]`` CSV that ``raildyn contact --csv``
writes (issue 30): the same equivalent conicity from the file as from the profile pair."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from typer.testing import CliRunner

from app.cli import cli
from solver.contact.delta_r import parse_delta_r_csv
from solver.contact.profiles import ProfileError

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "delta-r-s1002-uic60.csv"


def run(*args: str) -> str:
    result = CliRunner().invoke(cli, list(args), env={"COLUMNS": "250"})
    assert result.exit_code == 0, result.output
    return result.output


def conicities(output: str) -> list[float]:
    return [row["value"] for row in json.loads(output)["equivalent_conicity"]]


@pytest.fixture(scope="module")
def from_profiles() -> list[float]:
    return conicities(run("contact", "s1002/uic60", "--json"))


@pytest.mark.parametrize("units", ["si", "imperial"])
def test_conicity_reads_the_csv_of_contact(tmp_path, from_profiles, units):
    functions = tmp_path / "f.csv"
    run("contact", "s1002/uic60", "--csv", str(functions), "--units", units)
    from_file = conicities(run("conicity", "--delta-r", str(functions), "--json"))
    assert from_file == pytest.approx(from_profiles, rel=1e-9)


def test_the_sample_delta_r_file_gives_the_pair_s_conicity(from_profiles):
    assert conicities(run("conicity", "--delta-r", str(EXAMPLE), "--json")) == pytest.approx(
        from_profiles, rel=1e-4)


def test_header_units_name_the_columns_and_plain_files_stay_in_mm():
    rows = "-1,-0.2\n0,0\n1,0.2\n"
    y, delta_r = parse_delta_r_csv("y [in],Δr [in]\n" + rows.replace("1,", "0.01,"),
                                   name="dr.csv")
    assert y[-1] == pytest.approx(0.000254) and delta_r[-1] == pytest.approx(0.2 * 0.0254)
    y, delta_r = parse_delta_r_csv(rows, name="dr.csv")
    assert y[-1] == pytest.approx(1e-3) and delta_r[-1] == pytest.approx(2e-4)
    with pytest.raises(ProfileError, match="no Δr column"):
        parse_delta_r_csv("y [m],roll [rad],r [m]\n-1,0,0\n0,0,0\n1,0,0\n", name="dr.csv")
    with pytest.raises(ProfileError, match="not a length"):
        parse_delta_r_csv("y [mm],Δr [rad]\n" + rows, name="dr.csv")


def test_help_says_what_the_plot_shows():
    text = " ".join(run("conicity", "--help").split())
    assert "contact angle" not in text and "tan γe" in text and "field [unit]" in text
