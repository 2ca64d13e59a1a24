"""`bearing diagnose --json` on a real recording: the fields docs/interface.md promises."""
import json

import pytest

from analysis_helpers import ROOT, run

REC = ROOT.parent / "shared" / "data" / "recordings"


@pytest.mark.skipif(not REC.exists(), reason="../shared/data beside the repository")
def test_diagnose_json_has_the_interface_fields():
    meta = json.loads((REC / "1797_ORat6_7_DE12.json").read_text())
    b = meta["bearing"]
    r = run("diagnose", REC / "1797_ORat6_7_DE12.csv", "--fs", meta["fs_hz"],
            "--balls", b["n_balls"], "--ball-diameter", b["ball_diameter_in"] * 0.0254,
            "--pitch-diameter", b["pitch_diameter_in"] * 0.0254, "--shaft-hz", meta["shaft_hz"],
            "--json")
    d = json.loads(r.stdout)
    assert d["verdict"] == "outer_race"
    for fault in ("outer_race", "inner_race", "ball"):
        for key in ("expected_hz", "detected_hz", "strength", "harmonics", "sidebands"):
            assert key in d["faults"][fault]
    assert len(d["band_hz"]) == 2 and d["band_hz"][0] < d["band_hz"][1]
    for key in ("rms", "peak", "crest_factor", "kurtosis"):
        assert d["indicators"][key] > 0
    # BPFO of this record: 3.5848 × shaft speed (the sidecar's multiple).
    assert abs(d["faults"]["outer_race"]["expected_hz"] / meta["shaft_hz"] - 3.5848) < 1e-3
