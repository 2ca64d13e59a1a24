"""examples/sim2real (docs/sim2real.md) in a reduced form: two set-ups with healthy recordings
(CWRU 48 kHz drive end and HIT-SM at 900 rpm: nine recordings), a few simulated runs per class,
two candidate classifiers, today's model and `randomize = "field"`. End to end: plans, `bearing sweep`, features, model choice on
simulated runs, the recordings scored, the domain classifier, the report files."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
RECORDINGS = Path(os.environ.get("BEARING_RECORDINGS", ROOT.parent / "shared" / "data" / "recordings"))
SETUPS = "CWRU-DE-48k,HITMFS-51.2k-900"
N_RECORDINGS = 9  # 6 CWRU 48 kHz drive end (with the normal baseline) + 3 HIT-SM at 900 rpm


@pytest.fixture(scope="module")
def results(tmp_path_factory, bearing_cli):
    assert RECORDINGS.is_dir(), f"the development recordings are not at {RECORDINGS} (set BEARING_RECORDINGS)"
    out = tmp_path_factory.mktemp("sim2real")
    r = subprocess.run([sys.executable, str(ROOT / "examples" / "sim2real" / "benchmark.py"),
                        "--bearing", bearing_cli, "--recordings", str(RECORDINGS), "--out", str(out),
                        "--setups", SETUPS, "--runs-per-class", "9", "--models", "logreg-C0.1,forest",
                        "--variants", "today,field"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return out, json.loads((out / "results.json").read_text()), r.stdout


@pytest.mark.parametrize("variant", ["today", "field"])
def test_the_classifier_chosen_on_simulated_runs_is_far_above_chance_on_an_unseen_resonance(results, variant):
    _, res, _ = results
    v = res["variants"][variant]
    # four classes: chance is 0.25. The folds leave one sensor-resonance band out, so this is a
    # transfer to an unseen band within the simulation; envelope lines at the fault orders do not
    # depend on where the resonance is, and a classifier that had learnt the band would fail here.
    assert v["sim_cv"][v["model"]]["mean"] >= 0.7, v["sim_cv"]


@pytest.mark.parametrize("variant", ["today", "field"])
def test_every_recording_is_called_once_and_the_metrics_are_proportions(results, variant):
    _, res, _ = results
    v = res["variants"][variant]
    assert sum(map(sum, v["confusion"]["matrix"])) == N_RECORDINGS
    assert len(v["records"]) == N_RECORDINGS
    assert {r["call"] for r in v["records"]} <= set(v["confusion"]["labels"])
    for key in ("balanced_accuracy", "accuracy", "window_balanced_accuracy"):
        assert 0.0 <= v[key] <= 1.0, key
    # both set-ups hold a healthy recording, so the healthy domain AUC exists
    for auc in (*v["domain_auc_healthy"].values(), *v["domain_auc_all"].values()):
        assert auc is not None and 0.0 <= auc <= 1.0


def test_the_report_is_written_as_markdown_json_and_a_figure(results):
    out, res, stdout = results
    md = (out / "results.md").read_text()
    assert "| true \\ called |" in md and "CWRU-DE-48k-1796rpm" in md
    assert (out / "confusion.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "| today |" in stdout and "| field |" in stdout



def _field_rows(bearing_cli, tmp_path, variant_name, signals=False):
    """The run table of a one-draw, half-revolution sweep of the HIT-SM set-up's plan for a
    variant (only the draws matter here, not the signals; with `signals`, also each run's
    signal's SHA-256 by run id)."""
    sys.path.insert(0, str(ROOT / "examples" / "sim2real"))
    import csv
    import plans
    import variants
    from setups import load_setups
    setup = next(s for s in load_setups(RECORDINGS) if s.key.startswith("HITMFS-51.2k-900"))
    v = variants.get(variant_name)
    plan = plans.write_plan(setup, tmp_path / variant_name / "plan.toml", subband=0, runs_per_class=1,
                            revs=0.5, skip_s=0.0, seed=7, noise_rms=v.noise_rms, extra_top=v.top(setup),
                            extra_set=v.set(setup), extra_vary=v.vary(setup), drop_vary=v.drop_vary)
    out = plan.with_name("data")
    subprocess.run([bearing_cli, "sweep", str(plan), "--out", str(out), "--quiet"], check=True)
    with open(out / "runs.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    if signals:
        import hashlib
        return rows, {r["run_id"]: hashlib.sha256((out / r["signal"]).read_bytes()).hexdigest() for r in rows}
    return rows


def test_each_ablation_switches_off_its_feature_and_leaves_every_other_draw_as_it_was(bearing_cli, tmp_path):
    # The ablation (docs/sim2real.md) measures one feature's worth only if everything else in the
    # training set stays: the field draws every variable whether or not the plan fixes it, and
    # the drive and the mount are drawn last.
    sys.path.insert(0, str(ROOT / "examples" / "sim2real"))
    import variants
    base = _field_rows(bearing_cli, tmp_path, "field")
    for group, off in variants.FIELD_OFF.items():
        rows = _field_rows(bearing_cli, tmp_path, f"field-no-{group}")
        assert len(rows) == len(base) == 4
        for b, r in zip(base, rows):
            for col, value in b.items():
                if col in off:
                    assert float(r[col]) == off[col], (group, col)
                elif col not in ("signal", "wall_s", "elapsed_s"):
                    assert r[col] == value, (group, col)


def test_the_field_draws_the_rotor_load_and_leaves_the_field_draws_as_they_were(bearing_cli, tmp_path):
    # `field` leaves the unbalance the bearing carries to the sweep's field draw (drawn last,
    # a stream of its own); `field-no-rotor-load` keeps the baseline's range of it. Leaving a
    # range out of [vary] redraws the plan's other ranges (one stream in the plan's order), so
    # only the field's own columns must agree.
    sys.path.insert(0, str(ROOT / "examples" / "sim2real"))
    import math
    import variants
    base = _field_rows(bearing_cli, tmp_path, "field")
    rows = _field_rows(bearing_cli, tmp_path, "field-no-rotor-load")
    for b, r in zip(base, rows):
        omega = 2 * math.pi * float(b["shaft_speed_hz"])
        # half a 2-50 kg rotor at G 1-16 mm/s against the baseline's 1e-6-1e-4 kg m
        assert 1e-3 / omega <= float(b[variants.ROTOR_LOAD]) <= 0.4 / omega
        assert 1e-6 <= float(r[variants.ROTOR_LOAD]) <= 1e-4
        for col, value in b.items():
            if col.startswith(("rig.", "sensor.")) and col != "sensor.noise_seed":
                assert r[col] == value, col


def test_field_previous_gives_the_signals_of_the_field_before_the_filter_and_the_rotor_load(bearing_cli, tmp_path):
    # The field's draws are appended (docs/sweep.md): with the filter off and the baseline's
    # rotor load, the runs are those of the field before either existed, byte for byte. The
    # fixture holds the SHA-256 of each run's signal from main's binary at commit 4de94d9 (the
    # `field` variant of then: the same plan).
    import json
    want = json.loads((ROOT / "tests" / "python" / "fixtures" / "field_previous_signals.json").read_text())
    _, got = _field_rows(bearing_cli, tmp_path, "field-previous", signals=True)
    assert got == want
