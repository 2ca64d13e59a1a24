"""`bearing diagnose --json` on real recordings: the fields docs/interface.md promises, the
evidence the verdict rests on (speed, families, bands) and the evidence plot."""
import json

import pytest

from analysis_helpers import ROOT, run

REC = ROOT.parent / "shared" / "data" / "recordings"
needs_data = pytest.mark.skipif(not REC.exists(), reason="../shared/data beside the repository")


def diagnose(name, *extra):
    meta = json.loads((REC / f"{name}.json").read_text())
    b = meta["bearing"]
    r = run("diagnose", REC / f"{name}.csv", "--fs", meta["fs_hz"],
            "--balls", b["n_balls"], "--ball-diameter", b["ball_diameter_in"] * 0.0254,
            "--pitch-diameter", b["pitch_diameter_in"] * 0.0254, "--shaft-hz", meta["shaft_hz"],
            "--json", *extra)
    return meta, json.loads(r.stdout)


@needs_data
def test_diagnose_json_has_the_interface_fields():
    meta, d = diagnose("1797_ORat6_7_DE12")
    assert d["verdict"] == "outer_race"
    for fault in ("outer_race", "inner_race", "ball"):
        for key in ("expected_hz", "detected_hz", "strength", "harmonics", "sidebands",
                    "family_strength", "detected"):
            assert key in d["faults"][fault]
    assert len(d["band_hz"]) == 2 and d["band_hz"][0] < d["band_hz"][1]
    for key in ("rms", "peak", "crest_factor", "kurtosis"):
        assert d["indicators"][key] > 0
    # BPFO of this record: 3.5848 × shaft speed (the sidecar's multiple), at the measured speed.
    assert abs(d["faults"]["outer_race"]["expected_hz"] / d["shaft_hz"] - 3.5848) < 1e-3


@needs_data
def test_diagnose_json_says_how_the_speed_was_found_and_what_each_family_became():
    meta, d = diagnose("1797_ORat6_7_DE12")
    s = d["speed"]
    assert s["method"] == "raw_spectrum_harmonics"
    # Within 0.5 % of the file's 1796 rpm (the motor's slip between load states is about that).
    assert abs(s["shaft_hz"] / meta["shaft_hz"] - 1) < 0.005
    assert s["uncertainty_hz"] > 0 and len(s["lines"]) >= 2
    statuses = {f["fault"]: f["status"] for f in d["families"]}
    assert statuses["outer_race"] == "kept"
    assert all(v in ("set_aside", "not_found") for k, v in statuses.items() if k != "outer_race")
    assert all(f["why"] for f in d["families"])
    chosen = [b for b in d["bands"] if b["chosen"]]
    assert len(chosen) == 1 and chosen[0]["band_hz"] == d["band_hz"] and chosen[0]["why"]


@needs_data
def test_the_healthy_baseline_at_48_khz_is_healthy():
    meta, d = diagnose("1797_Normal_0_DE12")
    assert meta["fs_hz"] == 48000.0
    assert d["verdict"] == "healthy", d["reasons"]


@needs_data
def test_plot_draws_the_evidence(tmp_path):
    png = tmp_path / "evidence.png"
    svg = tmp_path / "evidence.svg"
    diagnose("1797_IR_7_DE12", "--plot", png)
    assert png.read_bytes()[1:4] == b"PNG"
    diagnose("1797_IR_7_DE12", "--plot", svg)
    text = svg.read_text()
    # The envelope spectrum with found peaks, and the kurtogram below it.
    assert "found peak" in text and "Kurtogram" in text and "BPFI" in text


@needs_data
def test_diagnose_json_carries_the_spall_width_with_its_method_and_interval():
    # HIT-SM OR8_900: an 8° outer-race fault, 3.28 mm of raceway at r_o = 23.49 mm; the
    # entry-exit reading is 17 % low (docs/severity.md), the ±25 % here.
    meta, d = diagnose("HITMFS_OR8_900")
    s = d["severity"]
    for key in ("width_m", "low_m", "high_m", "method", "events", "why"):
        assert key in s
    assert s["method"] == "entry_exit_average" and s["events"] >= 10
    assert s["low_m"] <= s["width_m"] <= s["high_m"]
    true = 8 * 3.141592653589793 / 180 * 23.49e-3
    assert abs(s["width_m"] / true - 1) < 0.25, s


@needs_data
def test_no_width_without_a_named_fault():
    meta, d = diagnose("1797_Normal_0_DE12")
    s = d["severity"]
    assert s["width_m"] is None and s["method"] == "none" and "no fault named" in s["why"]


@needs_data
def test_plot_marks_the_entry_and_exit_of_the_ball_passes(tmp_path):
    svg = tmp_path / "passes.svg"
    diagnose("HITMFS_OR8_900", "--plot", svg)
    assert "Ball passes: entry (green) and exit (red)" in svg.read_text()
