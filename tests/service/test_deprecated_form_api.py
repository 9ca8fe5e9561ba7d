"""The deprecated flat request form is answered with ``Deprecation`` (RFC 9745) and
``Sunset`` (RFC 8594) headers, the nested form without them (issue 30; docs/api.md)."""

from __future__ import annotations

from email.utils import parsedate_to_datetime

import pytest

from app.deprecation import DEPRECATED_SINCE, SUNSET

pytestmark = pytest.mark.timeout(120)

PRESET = {"preset": "mit-conventional-new"}
FORMS = [
    pytest.param("/analyses/curving", {**PRESET, "degree_of_curve": 5},
                 {**PRESET, "options": {"degree_of_curve": 5}}, id="curving"),
    pytest.param("/analyses/stability", {**PRESET, "n_speeds": 11},
                 {**PRESET, "options": {"n_speeds": 11}}, id="stability"),
    pytest.param("/studies", {
        "kind": "stability", "base": PRESET, "options": {"model": "truck6"},
        "axes": [{"field": "wheel_rail.conicity", "values": [0.05, 0.1]}]}, {
        "kind": "stability", "base": PRESET, "options": {"stability": {"model": "truck6"}},
        "axes": [{"field": "wheel_rail.conicity", "values": [0.05, 0.1]}]}, id="study"),
]


@pytest.mark.parametrize(("path", "flat", "nested"), FORMS)
def test_the_flat_form_is_answered_with_deprecation_and_sunset(live_server, path, flat,
                                                               nested):
    old = live_server.client.post(path, json=flat)
    assert old.status_code == 202, old.text
    assert old.headers["deprecation"] == f"@{int(DEPRECATED_SINCE.timestamp())}"
    assert parsedate_to_datetime(old.headers["sunset"]) == SUNSET > DEPRECATED_SINCE
    new = live_server.client.post(path, json=nested)
    assert new.status_code == 202, new.text
    assert "deprecation" not in new.headers and "sunset" not in new.headers
    assert new.json()["options"] == old.json()["options"]
