"""The generated tables of docs/validation.md, from the tests' own cases.

Each table takes its cases and published values from the test module that asserts them
(imported, never copied), runs our solver on them and replaces the block between
``<!-- generated:NAME -->`` and ``<!-- end generated -->`` in docs/validation.md.

    python -m tests.validation_tables                   # every table (Chapter 4 curving: minutes)
    python -m tests.validation_tables --skip-expensive  # cheap tables only; expensive blocks
                                                        # keep the figures the file holds

With ``--skip-expensive`` an expensive table (``Table.expensive``) is not solved: its rows are
read back from the block in the file, after checking that their case and published columns
are still the tests' (otherwise the script stops and asks for a full run). The "At a glance"
block summarises every generated table. tests/test_validation_tables.py checks, without
solving, that every block's case and published columns are the tests' cases.
"""

from __future__ import annotations

import argparse
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

DOC = Path(__file__).resolve().parents[1] / "docs" / "validation.md"
BLOCK = re.compile(r"(<!-- generated:(?P<name>[a-z0-9-]+) -->\n)(?P<body>.*?)"
                   r"(<!-- end generated -->)", re.DOTALL)
MPH = 0.44704
Row = tuple[str, ...]


@dataclass(frozen=True)
class Table:
    """One generated block: its header, its (case, published) list and how to compute its rows.

    ``rows()`` returns whole rows whose first two cells are ``cases()``; ``glance(rows)`` the
    block's line of the "At a glance" table (source, published, ours, difference, note)."""

    name: str
    header: Row
    cases: Callable[[], list[tuple[str, str]]]
    rows: Callable[[], list[Row]]
    glance: Callable[[list[Row]], Row]
    expensive: bool = False


def percent(ours: float, published: float, digits: int = 1) -> str:
    return f"{100 * (ours / published - 1):+.{digits}f} %"


def _span(values: Sequence[float], fmt: str) -> str:
    low, high = f"{min(values):{fmt}}", f"{max(values):{fmt}}"
    return low if low == high else f"{low}–{high}"


def _largest(rows: list[Row], column: int) -> str:
    """The largest |difference| of a column of "+0.3 %" cells."""
    values = [abs(float(r[column].split()[0])) for r in rows if r[column].endswith("%")]
    return f"≤ {max(values):.1f} %"


# ------------------------------------------------------------------ linear stability, MIT Ch. 3
def _critical_mph(preset: str, overrides: dict | None = None, **options: str) -> float:
    from solver import presets
    from solver.stability import analyze

    spec = presets.load(preset)
    if overrides:
        spec = spec.with_overrides(overrides, hold_damping_ratio=True)
    return analyze(spec, **options).critical_speed / MPH


def _table_3_1_cases() -> list[tuple[str, str]]:
    from tests.stability.test_published import TABLE_3_1

    return [(f"{preset} {model}", f"{mph}") for preset, model, mph, _ in TABLE_3_1]


def _table_3_1_rows() -> list[Row]:
    from tests.stability.test_published import TABLE_3_1

    rows = []
    for (case, published), (preset, model, mph, _) in zip(_table_3_1_cases(), TABLE_3_1):
        ours = _critical_mph(preset, model=model)
        rows.append((case, published, f"{ours:.1f}", percent(ours, mph), ""))
    return rows


def _table_5_1_cells() -> list[tuple[str, str, str, float, float]]:
    """(case, preset, field, stiffness SI, published mph) in the test's order."""
    from tests.stability.test_published import DESIGNS, TABLE_5_1

    return [(f"{label} {field.split('.')[-1]} {row[col + 1]:.3g}, {row[0]} mph",
             preset, field, row[col + 1] * scale, float(row[0]))
            for row in TABLE_5_1 for col, (preset, field, scale, label) in enumerate(DESIGNS)]


def _table_5_1_cases() -> list[tuple[str, str]]:
    return [(case, f"{mph:.1f}") for case, _, _, _, mph in _table_5_1_cells()]


def _table_5_1_rows() -> list[Row]:
    rows = []
    for case, preset, field, stiffness, mph in _table_5_1_cells():
        speeds = [_critical_mph(preset, {field: stiffness}, model=model, truck=truck)
                  for model, truck in (("truck6", "front"), ("truck6", "rear"),
                                       ("vehicle15", "front"))]
        rows.append((case, f"{mph:.1f}", f"{speeds[0]:.1f}", percent(speeds[0], mph),
                     f"rear truck {speeds[1]:.1f}, 15-DOF {speeds[2]:.1f}"))
    return rows


def _heumann_cases() -> list[tuple[str, str]]:
    from tests.stability.test_published import BASELINE_MPH, HEUMANN_BASELINES

    return [(preset, f"{BASELINE_MPH:.1f}") for preset in HEUMANN_BASELINES]


def _heumann_rows() -> list[Row]:
    from tests.stability.test_published import BASELINE_MPH

    rows = []
    for preset, published in _heumann_cases():
        ours = _critical_mph(preset)
        rear = _critical_mph(preset, model="truck6", truck="rear")
        vehicle = _critical_mph(preset, model="vehicle15")
        rows.append((preset, published, f"{ours:.1f}", percent(ours, BASELINE_MPH),
                     f"rear truck {rear:.1f}, 15-DOF {vehicle:.1f}"))
    return rows


def _inverse_cells() -> list[tuple[str, str, float, float, str]]:
    """(design label, preset, published stiffness in the table's unit, speed mph, example
    study file) of Table 5.1 in the test's order, by design."""
    from tests.stability.test_published import DESIGNS, TABLE_5_1

    files = {"conv": "conventional"}
    return [(label, preset, row[col + 1], float(row[0]),
             f"table-5-1-{files.get(label, label)}.json")
            for col, (preset, _, _, label) in enumerate(DESIGNS) for row in TABLE_5_1]


def _inverse_cases() -> list[tuple[str, str]]:
    return [(f"{label} {speed:.0f} mph", f"{stiffness:.3g}")
            for label, _, stiffness, speed, _ in _inverse_cells()]


def _inverse_rows() -> list[Row]:
    """The stiffness the example target study solves for at each speed (its bracket and
    options), against Table 5.1's."""
    import json

    from solver import presets
    from solver.stability import solve_for_critical_speed
    from tests.stability.test_published import DESIGNS

    scale = {label: factor for _, _, factor, label in DESIGNS}
    rows = []
    for (case, published), (label, preset, stiffness, speed, name) in zip(
            _inverse_cases(), _inverse_cells()):
        study = json.loads((DOC.parents[1] / "examples" / name).read_text())
        options = study["options"]
        result = solve_for_critical_speed(
            presets.load(preset), options["solve_for"]["field"], speed * MPH,
            tuple(options["solve_for"]["bracket"]), model=options["stability"]["model"],
            hold_damping_ratio=options["hold_damping_ratio"])
        if result.value is None:
            rows.append((case, published, "not found", "—", result.message))
            continue
        ours = result.value / scale[label]
        rows.append((case, published, f"{ours:.3g}", percent(ours, stiffness), name))
    return rows


def _inverse_glance(rows: list[Row]) -> Row:
    within = sum(1 for r in rows if r[3].endswith("%") and abs(float(r[3].split()[0])) <= 3)
    return (f"Table 5.1 (MIT) by inverse design, {len(rows)} stiffnesses",
            "the stiffness for each critical speed", "target studies (examples/table-5-1-*)",
            f"{within} of {len(rows)} within 3 %",
            "FSR I at 100 mph ill-conditioned (flat in k_b2)")


def _speed_glance(source: str, note: str = "") -> Callable[[list[Row]], Row]:
    def glance(rows: list[Row]) -> Row:
        return (f"{source}, {len(rows)} cases", _span([float(r[1]) for r in rows], ".1f") + " mph",
                _span([float(r[2]) for r in rows], ".1f") + " mph", _largest(rows, 3), note)
    return glance


# ------------------------------------------------------------------ curving, MIT Ch. 4
def _table_4_1_cases() -> list[tuple[str, str]]:
    from tests.curving.mit_chapter4 import TABLE_4_1

    return [(name, f"{rigid:g}") for name, (rigid, _) in TABLE_4_1.items()]


def _table_4_1_rows() -> list[Row]:
    from tests.curving.mit_chapter4 import (
        TABLE_4_1,
        difference,
        table_4_1_result,
        table_4_1_values,
    )

    rigid, flexible = (table_4_1_values(table_4_1_result(f)) for f in (False, True))
    return [(name, f"{pub_rigid:g}", f"{rigid[name]:.4g}", difference(rigid[name], pub_rigid),
             f"{pub_flex:g}", f"{flexible[name]:.4g}", difference(flexible[name], pub_flex))
            for name, (pub_rigid, pub_flex) in TABLE_4_1.items()]


def _table_4_1_glance(rows: list[Row]) -> Row:
    work = {r[0]: r for r in rows}["total work (ft·lb/ft)"]
    return ("curving Table 4.1 (MIT), 10 quantities × rigid/flexible rails, loaded car",
            f"total work {work[1]} ft·lb/ft", f"{work[2]} ft·lb/ft", work[3],
            "flanging-wheel work and the flexible inner rail miss (section below)")


def _chapter_4_cases_list() -> list:
    from tests.curving.mit_chapter4 import section_4_2_cases, table_cases

    return section_4_2_cases() + table_cases()


def _chapter_4_cases() -> list[tuple[str, str]]:
    from tests.curving.mit_chapter4 import published_text

    return [(case.label, published_text(case)) for case in _chapter_4_cases_list()]


def _chapter_4_rows() -> list[Row]:
    from tests.curving.mit_chapter4 import published_text, work_cell

    rows = []
    for case in _chapter_4_cases_list():
        ours, diff, aoa = work_cell(case)
        rows.append((case.label, published_text(case), ours, diff, aoa))
    return rows


def _chapter_4_glance(rows: list[Row]) -> Row:
    from tests.curving.test_chapter4 import MISSES

    met = sum(1 for r in rows if r[0] not in MISSES)
    return (f"flanging-wheel work, Tables 4.2–4.5 + Section 4.2 (MIT), {len(rows)} cells",
            "< 1 to 206 ft·lb/ft", _span([float(r[2]) for r in rows if r[2][0].isdigit()], ".1f")
            + " ft·lb/ft", f"{met} of {len(rows)} within target",
            "target 15 % new / 20 % Heumann; every miss a strict xfail with its reason")


def _table_4_7_cases() -> list[tuple[str, str]]:
    from tests.curving.test_track_inputs import TABLE_4_7_RADIAL

    cases = []
    for param in TABLE_4_7_RADIAL:
        preset, excursion, force = param.values
        cases += [(f"{preset}: lead lateral excursion (in)", f"{excursion:.3f}"),
                  (f"{preset}: lead wheel lateral force (lb)", f"{force}")]
    return cases


def _table_4_7_rows() -> list[Row]:
    from tests.curving.test_track_inputs import TABLE_4_7_RADIAL, table_4_7_lead

    rows = []
    for param in TABLE_4_7_RADIAL:
        preset, excursion, force = param.values
        ours_excursion, ours_force = table_4_7_lead(preset)
        rows += [(f"{preset}: lead lateral excursion (in)", f"{excursion:.3f}",
                  f"{ours_excursion:.3f}", percent(ours_excursion, excursion, 0), ""),
                 (f"{preset}: lead wheel lateral force (lb)", f"{force}", f"{ours_force:.0f}",
                  percent(ours_force, force, 0), "")]
    return rows


def _table_4_7_glance(rows: list[Row]) -> Row:
    return ("Table 4.7 radial misalignment, tangent track (MIT p. 4-60)",
            _span([float(r[1]) for r in rows if "excursion" in r[0]], ".3f") + " in, "
            + _span([float(r[1]) for r in rows if "force" in r[0]], ".0f") + " lb",
            _span([float(r[2]) for r in rows if "excursion" in r[0]], ".3f") + " in, "
            + _span([float(r[2]) for r in rows if "force" in r[0]], ".0f") + " lb",
            _largest(rows, 3), "read from the text; Table 4.7 itself is not in our copy")


# ------------------------------------------------------------------ contact geometry
def _manchester_cases() -> list[tuple[str, str]]:
    from tests.contact.test_geometry import MANCHESTER_A22

    return [(f"{shift:g} mm", f"{roll:.4e}") for shift, roll, _ in MANCHESTER_A22]


def _manchester_rows() -> list[Row]:
    from tests.contact.test_geometry import MANCHESTER_A22, manchester_table

    table = manchester_table()
    rows = []
    for (case, published), (shift, roll, radius) in zip(_manchester_cases(), MANCHESTER_A22):
        y = shift * 1e-3
        ours_roll = float(table.interpolate("roll", y))
        ours_radius = float(table.interpolate("rolling_radius", y).mean()) * 1e3
        rows.append((case, published, f"{ours_roll:.4e}", percent(ours_roll, roll),
                     f"{radius:.3f}", f"{ours_radius:.3f}", f"{ours_radius - radius:+.2f} mm"))
    return rows


def _manchester_glance(rows: list[Row]) -> Row:
    radius = max(abs(float(r[6].split()[0])) for r in rows)
    return (f"Manchester benchmark A-2.2 roll and rolling radius (S1002/UIC60), {len(rows)} shifts",
            "roll " + _span([float(r[1]) for r in rows], ".2g") + " rad",
            "roll " + _span([float(r[2]) for r in rows], ".2g") + " rad",
            f"roll {_largest(rows, 3)}, radius ≤ {radius:.2f} mm",
            "rigid contact; the benchmark adds yaw and an elastic approach")


# ------------------------------------------------------------------ Garg & Dukkipati ch. 7
def _check_6_cases() -> list[tuple[str, str]]:
    from tests.stability.test_chapter7 import BOOK_SENSITIVITIES

    return [(name, book) for name, (_, book) in BOOK_SENSITIVITIES.items()]


def _check_6_rows() -> list[Row]:
    from tests.stability.test_chapter7 import locomotive_sensitivity_speeds

    speeds = locomotive_sensitivity_speeds()
    base = speeds["base"]
    return [(name, book, f"{speeds[name]:.1f}",
             "" if name == "base" else percent(speeds[name], base), "")
            for name, book in _check_6_cases()]


def _check_6_glance(rows: list[Row]) -> Row:
    base = rows[0]
    return (f"six-axle locomotive (Garg & Dukkipati 7.4), base and {len(rows) - 1} variations",
            f"{base[1]} mph", f"{base[2]} mph", "every direction as the book",
            "the book's parameters are not published (\"Check 6\")")


TABLES: tuple[Table, ...] = (
    Table("table-3-1", ("case", "published (mph)", "ours (mph)", "difference", "note"),
          _table_3_1_cases, _table_3_1_rows,
          _speed_glance("linear critical speeds, Table 3.1 (MIT)")),
    Table("table-5-1", ("case", "published (mph)", "ours (mph)", "difference", "note"),
          _table_5_1_cases, _table_5_1_rows,
          _speed_glance("Table 5.1 (MIT), stiffness → critical speed, 6-DOF front truck")),
    Table("table-5-1-inverse", ("case", "published stiffness", "ours (target study)",
                                "difference", "study file"),
          _inverse_cases, _inverse_rows, _inverse_glance),
    Table("heumann-baselines", ("preset", "published (mph)", "ours (mph)", "difference", "note"),
          _heumann_cases, _heumann_rows,
          _speed_glance("Heumann baselines (MIT Section 2.5, designed for 120 mph)",
                        "FSR k_b2 by inverse design (Table 3.2 lost)")),
    Table("table-4-1", ("quantity", "published rigid", "ours rigid", "difference",
                        "published flexible (k_rail 5e6 lb/ft)", "ours flexible", "difference"),
          _table_4_1_cases, _table_4_1_rows, _table_4_1_glance, expensive=True),
    Table("chapter-4-work", ("case", "published", "ours", "difference",
                             "lead angle of attack (deg)"),
          _chapter_4_cases, _chapter_4_rows, _chapter_4_glance, expensive=True),
    Table("table-4-7", ("case", "published", "ours", "difference", "note"),
          _table_4_7_cases, _table_4_7_rows, _table_4_7_glance, expensive=True),
    Table("check-6", ("variation of locomotive-6axle", "book", "ours (mph)",
                      "change from our base", "note"),
          _check_6_cases, _check_6_rows, _check_6_glance),
    Table("manchester-a22", ("lateral shift", "published roll (rad)", "ours", "difference",
                             "published V/Ω (mm)", "ours (r_L + r_R)/2", "difference"),
          _manchester_cases, _manchester_rows, _manchester_glance),
)
GLANCE_HEADER = ("case (source)", "published", "ours", "difference", "note")


def markdown(header: Row, rows: list[Row]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    return "\n".join(lines + ["| " + " | ".join(row) + " |" for row in rows]) + "\n"


def parse_rows(body: str) -> list[Row]:
    """The data rows of a markdown table block (header and rule skipped)."""
    lines = [line for line in body.splitlines() if line.startswith("|")]
    return [tuple(cell.strip() for cell in line.strip().strip("|").split("|"))
            for line in lines[2:]]


def blocks(text: str) -> dict[str, str]:
    return {m["name"]: m["body"] for m in BLOCK.finditer(text)}


def stale_cases(table: Table, body: str) -> list[str]:
    """Where a block's (case, published) columns differ from the tests' cases."""
    shown = [row[:2] for row in parse_rows(body)]
    expected = table.cases()
    if shown == expected:
        return []
    missing = [f"{c} | {p}" for c, p in expected if (c, p) not in shown]
    extra = [f"{c} | {p}" for c, p in shown if (c, p) not in expected]
    return [f"{table.name}: not in the block: {m}" for m in missing] + [
        f"{table.name}: not in the tests: {e}" for e in extra] or [f"{table.name}: order differs"]


def generate(text: str, skip_expensive: bool = False) -> str:
    found = blocks(text)
    bodies, glance = {}, []
    for table in TABLES:
        if table.name not in found:
            raise SystemExit(f"docs/validation.md has no block <!-- generated:{table.name} -->")
        if table.expensive and skip_expensive:
            problems = stale_cases(table, found[table.name])
            if problems:
                raise SystemExit("\n".join([*problems, "run without --skip-expensive"]))
            rows = parse_rows(found[table.name])
        else:
            rows = table.rows()
        bodies[table.name] = markdown(table.header, rows)
        glance.append(table.glance(rows))
    bodies["at-a-glance"] = markdown(GLANCE_HEADER, glance)
    return BLOCK.sub(lambda m: m.group(1) + bodies.get(m["name"], m["body"]) + m.group(4), text)


def main(argv: Sequence[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--skip-expensive", action="store_true",
                        help="keep the figures of the expensive blocks (Chapter 4 curving)")
    args = parser.parse_args(argv)
    DOC.write_text(generate(DOC.read_text(encoding="utf-8"), args.skip_expensive),
                   encoding="utf-8")


if __name__ == "__main__":
    main()
