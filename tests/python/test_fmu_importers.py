"""Two third-party FMI importers run both FMUs clean, and their sensor.ay equals fmpy's on the
same time grid: the FMU Compliance Checker (FMI Library) and the Modelica Reference FMUs'
fmusim, prebuilt in ../shared/tools/fmi-importers (their libraries come from
scripts/setup-cross.sh)."""

import csv
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu

ROOT = Path(__file__).resolve().parents[2]
IMPORTERS = ROOT.parent / "shared" / "tools" / "fmi-importers"
FMU_CHECK = IMPORTERS / "fmuCheck.linux64"
FMUSIM = IMPORTERS / "fmusim"
MODELS = ["RollingBearing", "BearingElement"]
H = 1.0 / 51200.0
STOP = 0.1


def importer(path):
    assert path.exists(), f"{path} not found: the importers ship in shared/tools/fmi-importers"
    return str(path)


def read_columns(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    header = [h.strip().strip('"') for h in rows[0]]
    data = np.array([[float(x) for x in r] for r in rows[1:] if r], dtype=float)
    return {name: data[:, i] for i, name in enumerate(header)}


def fmpy_sensor_ay(fmu, start_values):
    res = simulate_fmu(str(fmu), stop_time=STOP, output_interval=H, start_values=start_values,
                       output=["sensor.ay"])
    return res["time"], res["sensor.ay"]


def on_grid(times):
    """The communication-point index of each time (the importers add h step by step, so their
    times drift by ulps from k*h)."""
    k = np.rint(np.asarray(times) / H).astype(int)
    assert np.all(np.abs(np.asarray(times) - k * H) < 1e-9), "times off the 1/51200 s grid"
    return k


@pytest.mark.parametrize("model", MODELS)
def test_compliance_checker_reports_no_warning_and_no_error(built, model, tmp_path):
    out_csv = tmp_path / "out.csv"
    run = subprocess.run([importer(FMU_CHECK), "-k", "cs", "-h", repr(H), "-s", repr(STOP),
                          "-o", str(out_csv), str(built[model])],
                         capture_output=True, text=True, cwd=tmp_path, timeout=300)
    text = run.stdout + run.stderr
    assert run.returncode == 0, text
    summary = text[text.index("FMU check summary"):]
    assert re.search(r"FMU reported:\s+0 warning\(s\) and error\(s\)", summary), summary
    assert re.search(r"0 Warning\(s\)\s+0 Error\(s\)", summary), summary
    assert "Simulation finished successfully at time 0.1" in text, text


def test_compliance_checker_sensor_equals_fmpy(built, tmp_path):
    # The checker sets no parameters: both run the defaults (RollingBearing: the chapter's
    # healthy bearing under 50 N; BearingElement's defaults hold the journal at the housing
    # centre, where nothing moves).
    model = "RollingBearing"
    out_csv = tmp_path / "out.csv"
    subprocess.run([importer(FMU_CHECK), "-k", "cs", "-h", repr(H), "-s", repr(STOP),
                    "-o", str(out_csv), str(built[model])],
                   capture_output=True, text=True, cwd=tmp_path, timeout=300, check=True)
    checker = read_columns(out_csv)
    t, ay = fmpy_sensor_ay(built[model], {})
    k = on_grid(checker["time"])
    scale = np.max(np.abs(ay))
    assert len(k) > 10 and scale > 0
    # The checker adds h to its time at every step, so its step ends drift by ulps from fmpy's
    # k*h and the adaptive integrator ends each step a hair differently: the two agree to the
    # integrator's tolerance (5e-7 relative), not bit for bit (measured: 4e-10 of the peak).
    assert np.max(np.abs(checker["sensor.ay"] - ay[k])) <= 5e-7 * scale


# An outer-race spall; BearingElement's journal held 2 µm into the load zone so that it carries load.
START_VALUES = {
    "RollingBearing": {"fault.location": 1},
    "BearingElement": {"fault.location": 1, "journal.y": -2e-6},
}


@pytest.mark.parametrize("model", MODELS)
def test_fmusim_runs_an_outer_race_fault_clean_and_equals_fmpy(built, model, tmp_path):
    out_csv = tmp_path / "out.csv"
    starts = [a for name, v in START_VALUES[model].items() for a in ("--start-value", name, repr(v))]
    run = subprocess.run([importer(FMUSIM), "--interface-type", "cs", "--stop-time", repr(STOP),
                          "--output-interval", repr(H), *starts,
                          "--output-variable", "sensor.ay", "--output-file", str(out_csv),
                          str(built[model])],
                         capture_output=True, text=True, cwd=tmp_path, timeout=300)
    text = run.stdout + run.stderr
    assert run.returncode == 0, text
    assert "warning" not in text.lower() and "error" not in text.lower(), text
    sim = read_columns(out_csv)
    t, ay = fmpy_sensor_ay(built[model], START_VALUES[model])
    k = on_grid(sim["time"])
    assert len(k) == len(t)
    # fmusim prints 16 significant digits, so the last bit may round away: 1e-15 relative
    scale = np.max(np.abs(ay))
    assert scale > 0
    assert np.max(np.abs(sim["sensor.ay"] - ay[k])) <= 1e-15 * scale * 4
