"""A spec file of the former kind ``three-piece-freight-car`` (issue 25) still runs for one
release, read as the side-frame configuration of ``three-piece-freight``, with one line on
stderr that says so."""

import json
import subprocess
import sys

from solver import presets


def test_a_spec_file_of_the_former_kind_runs_with_a_notice(tmp_path):
    car = presets.load("freight-three-piece").model_dump(mode="json")
    old = {**{k: v for k, v in car.items() if k != "truck_frame"},
           "kind": "three-piece-freight-car"}
    runs = {}
    for name, spec in (("old", old), ("new", car)):
        path = tmp_path / f"{name}.json"
        path.write_text(json.dumps(spec))
        runs[name] = subprocess.run(
            [sys.executable, "-m", "app.cli", "stability", str(path), "--json"],
            capture_output=True, text=True, timeout=300)
        assert runs[name].returncode == 0, runs[name].stderr
    assert (f"{tmp_path / 'old.json'}: vehicle kind 'three-piece-freight-car' is deprecated "
            "and read as kind 'three-piece-freight' with truck_frame 'side-frames'"
            in runs["old"].stderr)
    assert "deprecated" not in runs["new"].stderr
    old_result, new_result = (json.loads(runs[n].stdout) for n in ("old", "new"))
    assert old_result["model"] == "freight25"
    assert old_result["critical_speed"] == new_result["critical_speed"]
