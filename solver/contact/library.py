"""Built-in wheel and rail profiles and the track layouts they are normally assembled with.

From files (Manchester contact benchmark, Shackleton & Iwnicki 2008, shipped with their
Apache-2.0 notice in ``solver/profiles/data``):

- ``s1002``: S1002 wheel, origin at the taping line; nominal radius 460 mm, taping lines
  750 mm from the wheelset centre (1360 mm back-to-back + 70 mm).
- ``uic60``: UIC60 rail. The benchmark file is already inclined 1:40; it is turned back
  upright by atan(1/40) here (the head is then symmetric about its centre line within
  1e-6 mm, tests/contact/test_library.py), and the layout inclines it again.

Reconstructed for the MIT report (Wormley, Hedrick, Nagurka 1984, Section 2.5 and
App. F.1.2: "new wheel and Heumann wheel, both on worn rail of standard gage"; ref. [22]'s
tables are not in the report). Built from lines and arcs (``solver.contact.construction``),
dimensions in inches as a US designer would give them; what each gets is in
docs/validation.md ("Reconstructed MIT profiles"):

- ``worn-rail``: symmetric head: 10 in crown radius to a slope of 0.10, 0.6 in gauge (and
  field) corner radius to 85°, then a straight face; upright (no inclination), gauge point
  5/8 in below the top.
- ``aar-1-20-new``: new AAR wheel: 1/20 tread taper, a 0.45 in throat radius (tighter than the
  rail's 0.6 in corner, hence the jump to two-point tread/flange contact), a straight 65°
  flange face, 1 in flange height, 0.3 in flange-tip radius. The tread length from the
  centred contact point to the throat (0.883 in) is chosen so that two-point contact
  begins at y = 0.32 in (App. F.1.2). Origin at the centred contact point: 14.0 in radius.
- ``heumann``: single-point-contact wheel: a concave tread arc of 13.5 in radius (conformal
  with the 10 in crown, so the contact point runs across the tread about 3.9 times faster than the
  wheelset moves), a 0.8 in throat arc (looser than the 0.6 in corner, so contact climbs the
  flange continuously) up to a 65° flange face. Centred contact at a slope of 0.05;
  nominal conicity about 0.20 (Section 2.5). Origin at the centred contact: 14.0 in.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import cache
from importlib import resources
from pathlib import Path

import numpy as np

from solver.contact.construction import Arc, Line, two_sided
from solver.contact.geometry import TrackLayout, rail_in_track
from solver.contact.profiles import (
    Profile,
    from_arrays,
    parse_csv,
    parse_miniprof,
    parse_simpack,
    read_simpack,
)
from solver.file_access import check_file_allowed

INCH = 0.0254
STANDARD_GAUGE = 1.435
"""Track gauge (m), 1435 mm = 56.5 in."""
UIC60_FILE_INCLINATION = float(np.arctan(1.0 / 40.0))
"""The Manchester benchmark UIC60 file is already inclined 1:40 (its header says so)."""

MIT_CENTRED_ROLLING_RADIUS = 14.0 * INCH
"""Section 2.5: profiles 'modified to account for a centered rolling radius of 14.0 in'."""
MIT_FLANGE_CLEARANCE = 0.32 * INCH
"""App. F.1.2: flange clearance of the new wheel on worn rail, 0.32 in."""

_FLANGE_ANGLE = np.radians(65.0)
"""App. F.1.2: 'for severe flanging the contact angle approaches 65°'."""
_WORN_CROWN_RADIUS = 10.0 * INCH
_WORN_CROWN_SLOPE = 0.10
_WORN_CORNER_RADIUS = 0.6 * INCH
_WORN_FACE_ANGLE = np.radians(85.0)
_AAR_TAPER = float(np.arctan(1.0 / 20.0))
_AAR_TREAD_TO_THROAT = 0.8830 * INCH
_AAR_THROAT_RADIUS = 0.45 * INCH
_HEUMANN_TREAD_RADIUS = 13.5 * INCH
_HEUMANN_THROAT_RADIUS = 0.8 * INCH
_HEUMANN_CENTRED_SLOPE = 0.05
_FLANGE_HEIGHT = 1.0 * INCH
_FLANGE_TIP_RADIUS = 0.3 * INCH
_FLANGE_BACK_ANGLE = np.radians(-60.0)


@dataclass(frozen=True)
class WheelDefaults:
    """How a built-in wheel sits on its wheelset: nominal radius at the profile origin and
    lateral position of the origin from the wheelset centre (m); ``origin_from_inner_face``
    (m) places the origin relative to the wheel's inner face (None where the profile does not
    define one), so that a back-to-back distance B gives wheel_offset = B/2 + that."""

    nominal_radius: float
    wheel_offset: float
    origin_from_inner_face: float | None = None


@dataclass(frozen=True)
class RailDefaults:
    """How a built-in rail is laid: inclination (rad) and gauge-point depth (m)."""

    inclination: float
    gauge_depth: float


def _data_file(name: str) -> str:
    return str(resources.files("solver") / "profiles" / "data" / name)


def _s1002() -> Profile:
    return read_simpack(_data_file("MBench_S1002_v3.prw"), name="s1002")


def _uic60() -> Profile:
    canted = read_simpack(_data_file("MBench_UIC60_v3.prr"), name="uic60")
    return canted.transformed(rotate=-UIC60_FILE_INCLINATION)


def _worn_rail() -> Profile:
    def half(sign: float) -> list[Line | Arc]:
        return [Arc(_WORN_CROWN_RADIUS, sign * _WORN_CROWN_SLOPE),
                Arc(_WORN_CORNER_RADIUS, sign * _WORN_FACE_ANGLE), Line(1.0 * INCH)]
    y, z = two_sided(0.0, half(1.0), half(-1.0))
    return from_arrays(y, z, kind="rail", name="worn-rail")


def _flange(throat: Arc, drop_before_face: float) -> list[Line | Arc]:
    """Throat, straight 65° face and tip, the face long enough for a 1 in flange height
    measured from the profile origin to the lowest point of the tip."""
    tip_drop = _FLANGE_TIP_RADIUS * (1.0 - np.cos(_FLANGE_ANGLE))
    face = (_FLANGE_HEIGHT - drop_before_face - tip_drop) / np.sin(_FLANGE_ANGLE)
    return [throat, Line(face), Arc(_FLANGE_TIP_RADIUS, _FLANGE_BACK_ANGLE)]


def _aar_1_20_new() -> Profile:
    throat = Arc(_AAR_THROAT_RADIUS, _FLANGE_ANGLE)
    drop = (_AAR_TREAD_TO_THROAT * np.sin(_AAR_TAPER)
            + _AAR_THROAT_RADIUS * (np.cos(_AAR_TAPER) - np.cos(_FLANGE_ANGLE)))
    gauge_side = [Line(_AAR_TREAD_TO_THROAT), *_flange(throat, drop)]
    y, z = two_sided(_AAR_TAPER, gauge_side, [Line(4.0 * INCH)])
    return from_arrays(y, z, kind="wheel", name="aar-1-20-new")


def _heumann() -> Profile:
    a0, a1 = _HEUMANN_CENTRED_SLOPE, _WORN_CROWN_SLOPE
    throat = Arc(_HEUMANN_THROAT_RADIUS, _FLANGE_ANGLE)
    drop = (_HEUMANN_TREAD_RADIUS * (np.cos(a0) - np.cos(a1))
            + _HEUMANN_THROAT_RADIUS * (np.cos(a1) - np.cos(_FLANGE_ANGLE)))
    gauge_side = [Arc(_HEUMANN_TREAD_RADIUS, a1), *_flange(throat, drop)]
    field_side: list[Line | Arc] = [Arc(_HEUMANN_TREAD_RADIUS, -0.30), Line(1.0 * INCH)]
    y, z = two_sided(a0, gauge_side, field_side)
    return from_arrays(y, z, kind="wheel", name="heumann")


_WHEELS = {"s1002": _s1002, "aar-1-20-new": _aar_1_20_new, "heumann": _heumann}
_RAILS = {"uic60": _uic60, "worn-rail": _worn_rail}
_RAIL_DEFAULTS = {
    "uic60": RailDefaults(inclination=UIC60_FILE_INCLINATION, gauge_depth=0.014),
    "worn-rail": RailDefaults(inclination=0.0, gauge_depth=0.625 * INCH),
}
_CENTRED_SLOPE = {"aar-1-20-new": _AAR_TAPER, "heumann": _HEUMANN_CENTRED_SLOPE}


def names() -> dict[str, list[str]]:
    """Built-in profile names by kind."""
    return {"wheel": sorted(_WHEELS), "rail": sorted(_RAILS)}


@cache
def profile(name: str) -> Profile:
    """The built-in profile ``name`` (see the module docstring)."""
    builder = _WHEELS.get(name) or _RAILS.get(name)
    if builder is None:
        raise KeyError(f"unknown profile {name!r}; built-in wheels: {sorted(_WHEELS)},"
                       f" rails: {sorted(_RAILS)}")
    return builder()


def rail_defaults(name: str) -> RailDefaults:
    """Inclination and gauge depth a built-in rail is laid with."""
    return _RAIL_DEFAULTS[name]


@cache
def wheel_defaults(name: str) -> WheelDefaults:
    """Nominal radius and lateral origin position of a built-in wheel. The reconstructed MIT
    wheels are placed so that, centred on ``worn-rail`` at standard gauge, they touch at their
    origin (where the radius is 14.0 in)."""
    if name == "s1002":
        return FILE_WHEEL_DEFAULTS
    if name not in _CENTRED_SLOPE:
        raise KeyError(f"unknown wheel {name!r}; built-in wheels: {sorted(_WHEELS)}")
    layout = TrackLayout(STANDARD_GAUGE, rail_defaults("worn-rail").gauge_depth, 0.0, 0.0,
                         MIT_CENTRED_ROLLING_RADIUS)
    offset = centred_contact_lateral(profile("worn-rail"), layout, _CENTRED_SLOPE[name])
    return WheelDefaults(nominal_radius=MIT_CENTRED_ROLLING_RADIUS, wheel_offset=offset)


def centred_contact_lateral(rail: Profile, layout: TrackLayout, slope_angle: float) -> float:
    """Lateral distance from the track centre (m) of the gauge-side rail point whose slope
    in the track frame is ``slope_angle``: where a centred wheel of that slope touches."""
    inclined, gauge_point = rail_in_track(rail, layout)
    top = inclined.y[np.argmax(inclined.z)]
    y = np.linspace(gauge_point, top, 4001)
    slope = inclined.slope(y)[::-1]
    touch = float(np.interp(np.tan(slope_angle), slope, y[::-1]))
    return layout.gauge / 2.0 + touch - gauge_point


S1002_TAPING_LINE = 0.070
"""Taping line (profile origin) of S1002 from the wheel's inner face (m)."""
STANDARD_BACK_TO_BACK = 1.360
"""Back-to-back distance of standard-gauge wheelsets (m)."""
FILE_WHEEL_DEFAULTS = WheelDefaults(nominal_radius=0.460,
                                    wheel_offset=STANDARD_BACK_TO_BACK / 2 + S1002_TAPING_LINE,
                                    origin_from_inner_face=S1002_TAPING_LINE)
"""S1002, and assumed for wheels read from files: 460 mm radius, origin at the taping line
70 mm from the inner face, 750 mm from the wheelset centre (1360 mm back-to-back)."""
FILE_RAIL_DEFAULTS = RailDefaults(inclination=0.0, gauge_depth=0.014)
"""Assumed for rails read from files: laid as given (no added inclination), gauge point
14 mm below the top."""


def layout(wheel: str, rail: str, *, gauge: float = STANDARD_GAUGE,
           inclination: float | None = None, gauge_depth: float | None = None,
           wheel_offset: float | None = None, nominal_radius: float | None = None,
           back_to_back: float | None = None, wheel_diameter_difference: float = 0.0
           ) -> TrackLayout:
    """The track layout of a wheel/rail pair given by name (built-in) or file path (the
    FILE_*_DEFAULTS); any argument given overrides the default. ``back_to_back`` (m) sets
    wheel_offset = B/2 + the wheel's origin-to-inner-face distance (not with
    ``wheel_offset``); ``wheel_diameter_difference`` (m) is D_left - D_right."""
    rails = _RAIL_DEFAULTS.get(rail, FILE_RAIL_DEFAULTS)
    wheels = wheel_defaults(wheel) if wheel in _WHEELS else FILE_WHEEL_DEFAULTS
    if back_to_back is not None:
        if wheel_offset is not None:
            raise ValueError("give either back_to_back or wheel_offset, not both")
        if wheels.origin_from_inner_face is None:
            raise ValueError(f"wheel {wheel!r} defines no inner face; give wheel_offset "
                             "(wheelset centre to profile origin) instead of back_to_back")
        wheel_offset = back_to_back / 2 + wheels.origin_from_inner_face
    base = TrackLayout(gauge=gauge, gauge_depth=rails.gauge_depth,
                       inclination=rails.inclination, wheel_offset=wheels.wheel_offset,
                       nominal_radius=wheels.nominal_radius,
                       radius_difference=0.5 * wheel_diameter_difference)
    overrides = {k: v for k, v in (("inclination", inclination), ("gauge_depth", gauge_depth),
                                   ("wheel_offset", wheel_offset),
                                   ("nominal_radius", nominal_radius)) if v is not None}
    return replace(base, **overrides)


def split_pair(pair: str) -> tuple[str, str]:
    """'WHEEL/RAIL' -> (wheel, rail); each a built-in name or a profile file path (which may
    contain '/' itself: the first split whose halves both resolve is taken)."""
    def known(part: str, kind: str) -> bool:
        builtin = _WHEELS if kind == "wheel" else _RAILS
        return part in builtin or (Path(part).suffix.lower() in _EXTENSIONS
                                   and Path(part).is_file())
    cuts = [i for i, ch in enumerate(pair) if ch == "/"]
    for i in cuts:
        wheel, rail = pair[:i], pair[i + 1:]
        if known(wheel, "wheel") and known(rail, "rail"):
            return wheel, rail
    raise ValueError(f"cannot read {pair!r} as WHEEL/RAIL: built-in wheels {sorted(_WHEELS)},"
                     f" rails {sorted(_RAILS)}, or paths to .prw/.prr/.csv/.whl/.ban files")


PROFILE_FORMATS = ("simpack", "csv", "miniprof")
"""File formats ``parse_profile`` reads (extensions .prw/.prr, .csv, .whl/.ban)."""
_EXTENSIONS = {".prw": "simpack", ".prr": "simpack", ".csv": "csv", ".whl": "miniprof",
               ".ban": "miniprof"}


def profile_format(filename: str) -> str:
    """The format of a profile file from its extension (``PROFILE_FORMATS``)."""
    found = _EXTENSIONS.get(Path(filename).suffix.lower())
    if found is None:
        raise ValueError(f"{filename!r}: unknown profile file type; use .prw/.prr (SIMPACK), "
                         ".csv (y, z in mm, z up) or .whl/.ban (MiniProf)")
    return found


def parse_profile(text: str, file_format: str, kind: str, *, name: str) -> Profile:
    """A profile of ``kind`` from the text of a file in ``file_format`` (checked)."""
    if file_format == "simpack":
        loaded = parse_simpack(text, name=name)
    elif file_format == "csv":
        loaded = parse_csv(text, kind=kind, name=name)  # type: ignore[arg-type]  # kind is 'wheel' or 'rail', checked by the callers
    elif file_format == "miniprof":
        loaded = parse_miniprof(text, kind=kind, name=name)  # type: ignore[arg-type]  # kind is 'wheel' or 'rail', checked by the callers
    else:
        raise ValueError(f"unknown profile format {file_format!r}; use {list(PROFILE_FORMATS)}")
    if loaded.kind != kind:
        raise ValueError(f"{name!r} is a {loaded.kind} profile, expected a {kind}")
    return loaded


def check_profile(name_or_path: str, kind: str) -> str:
    """``name_or_path`` if it names a built-in ``kind`` profile or a readable profile file of
    that kind; ``ValueError`` saying what is known otherwise (so a spec is checked when it is
    given, not when a job first reads the profile)."""
    builtin = _WHEELS if kind == "wheel" else _RAILS
    if name_or_path in builtin:
        return name_or_path
    if not name_or_path.lower().endswith((".prw", ".prr", ".csv")):
        raise ValueError(f"unknown {kind} profile {name_or_path!r}; built-in {kind}s: "
                         f"{sorted(builtin)}, or a path to a .prw/.prr/.csv file")
    check_file_allowed(name_or_path, f"{kind} profile")
    if not Path(name_or_path).is_file():
        raise ValueError(f"no {kind} profile file {name_or_path!r}")
    resolve_profile(name_or_path, kind)
    return name_or_path


def resolve_profile(name_or_path: str, kind: str) -> Profile:
    """A built-in profile by name, or one read from a file (``profile_format``)."""
    builtin = _WHEELS if kind == "wheel" else _RAILS
    if name_or_path in builtin:
        return profile(name_or_path)
    if name_or_path in _WHEELS or name_or_path in _RAILS:
        raise ValueError(f"{name_or_path!r} is not a built-in {kind} profile; "
                         f"built-in {kind}s: {sorted(builtin)}")
    check_file_allowed(name_or_path, f"{kind} profile")
    path = Path(name_or_path)
    file_format = profile_format(name_or_path)
    return parse_profile(path.read_text(errors="replace"), file_format, kind, name=path.stem)
