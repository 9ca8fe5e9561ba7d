"""Routes of /presets: the built-in vehicles."""

from __future__ import annotations

from fastapi import APIRouter
from pydantic import BaseModel, Field

from app.api.problems import SERVER_ERRORS, responses
from app.errors import NotFound
from app.vehicles import VehicleFamily, as_vehicle
from solver import presets

router = APIRouter(prefix="/presets", tags=["presets"], responses=SERVER_ERRORS)


class PresetSummary(BaseModel):
    """A built-in preset."""

    name: str = Field(description="Preset name, usable as {\"preset\": name} in requests")
    source: str = Field(description="Where its values come from (report, table)")


class PresetOut(PresetSummary):
    """A preset with its full spec."""

    spec: VehicleFamily = Field(description="The vehicle spec, SI units, of its family "
                                            "(told apart by kind)")


@router.get("", responses=responses(401, 422))
def list_presets() -> list[PresetSummary]:
    """Names and sources of the built-in presets."""
    return [PresetSummary(name=n, source=presets.get(n).source) for n in presets.names()]


@router.get("/{name}", responses=responses(401, 404, 422))
def get_preset(name: str) -> PresetOut:
    """One preset and its spec in SI."""
    try:
        preset = presets.get(name)
    except presets.UnknownPresetError:
        raise NotFound("preset", name) from None
    return PresetOut(name=name, source=preset.source, spec=as_vehicle(preset.spec()))
