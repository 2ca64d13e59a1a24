"""The FMI 3.0 FMUs (target/fmu/fmi3) in real importers: fmpy's FMI 3 validation finds no
problem, fmpy and the Reference FMUs' fmusim simulate both models, the FMI 3 RollingBearing gives
the FMI 2 FMU's bits, bearing.n_balls is a structural parameter that sizes the per-ball arrays,
and those arrays are the CLI's `simulate --per-ball` columns."""

import csv
import subprocess
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.validation import validate_fmu

ROOT = Path(__file__).resolve().parents[2]
FMUSIM = ROOT.parent / "shared" / "tools" / "fmi-importers" / "fmusim"
MODELS = ["RollingBearing", "BearingElement"]
H = 1.0 / 51200.0
OR3 = {"fault.location": 1, "fault.width": 1e-3, "fault.depth": 0.75e-3}
ARRAYS = ["ball.load", "ball.deflection", "ball.angle"]


def bits(x):
    return np.ascontiguousarray(x, dtype=np.float64).view(np.uint64)


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return [h.strip().strip('"') for h in rows[0]], rows[1:]


@pytest.mark.parametrize("model", MODELS)
def test_fmpy_validation_finds_no_problem(built, model):
    assert validate_fmu(str(built[f"fmi3/{model}"])) == []


@pytest.mark.parametrize("model", MODELS)
def test_the_model_description_is_fmi3_with_the_fmi2_guid_as_token(built, model):
    md3 = read_model_description(str(built[f"fmi3/{model}"]))
    md2 = read_model_description(str(built[model]))
    assert md3.fmiVersion == "3.0"
    assert md3.instantiationToken == md2.guid
    n_balls, rows = (next(v for v in md3.modelVariables if v.name == name)
                     for name in ("bearing.n_balls", "bearing.rows"))
    for count in (n_balls, rows):
        assert (count.type, count.causality) == ("UInt64", "structuralParameter")
    for name in ARRAYS:
        array = next(v for v in md3.modelVariables if v.name == name)
        # balls × rows, row-major: the order of the simulation's elements (k·rows + r)
        assert [d.valueReference for d in array.dimensions] == [n_balls.valueReference,
                                                                 rows.valueReference]


def test_fmpy_gives_the_fmi2_bits_of_or3_sensor_ay_over_half_a_second(built):
    runs = [simulate_fmu(str(built[fmu]), stop_time=0.5, output_interval=H, start_values=OR3,
                         output=["sensor.ay"])
            for fmu in ("fmi3/RollingBearing", "RollingBearing")]
    assert len(runs[0]) == len(runs[1]) == 25601
    assert np.max(np.abs(runs[0]["sensor.ay"])) > 1.0
    assert np.array_equal(bits(runs[0]["sensor.ay"]), bits(runs[1]["sensor.ay"]))


def test_fmpy_simulates_bearing_element_with_the_fmi2_journal_force(built):
    start = {**OR3, "journal.y": -2e-6, "shaft.speed": 150.0}
    runs = [simulate_fmu(str(built[fmu]), stop_time=0.05, output_interval=H, start_values=start,
                         output=["journal.fy"])
            for fmu in ("fmi3/BearingElement", "BearingElement")]
    assert np.max(np.abs(runs[0]["journal.fy"])) > 1.0  # the journal carries load
    assert np.array_equal(bits(runs[0]["journal.fy"]), bits(runs[1]["journal.fy"]))


@pytest.mark.parametrize("model", MODELS)
def test_fmusim_runs_the_fmu_clean_with_fmpys_sensor(built, model, tmp_path):
    out = tmp_path / "out.csv"
    run = subprocess.run([str(FMUSIM), "--interface-type", "cs", "--stop-time", "0.02",
                          "--output-interval", repr(H), "--start-value", "fault.location", "1",
                          "--output-variable", "sensor.ay", "--output-file", str(out),
                          str(built[f"fmi3/{model}"])],
                         capture_output=True, text=True, cwd=tmp_path, timeout=300)
    text = run.stdout + run.stderr
    assert run.returncode == 0, text
    assert "warning" not in text.lower() and "error" not in text.lower(), text
    header, rows = read_csv(out)
    ay = np.array([float(r[header.index("sensor.ay")]) for r in rows])
    ref = simulate_fmu(str(built[f"fmi3/{model}"]), stop_time=0.02, output_interval=H,
                       start_values={"fault.location": 1}, output=["sensor.ay"])["sensor.ay"]
    assert len(ay) == len(ref)
    # fmusim prints 16 significant digits
    assert np.max(np.abs(ay - ref)) <= 4e-15 * max(np.max(np.abs(ref)), 1e-300)


def test_fmusim_sets_the_structural_parameter_and_the_arrays_follow(built, tmp_path):
    out = tmp_path / "out.csv"
    run = subprocess.run([str(FMUSIM), "--interface-type", "cs", "--stop-time", "0.001",
                          "--output-interval", repr(H), "--start-value", "bearing.n_balls", "9",
                          "--output-variable", "ball.load", "--output-file", str(out),
                          str(built["fmi3/RollingBearing"])],
                         capture_output=True, text=True, cwd=tmp_path, timeout=300)
    assert run.returncode == 0, run.stdout + run.stderr
    header, rows = read_csv(out)
    loads = rows[-1][header.index("ball.load")].split()
    assert len(loads) == 9 and max(float(q) for q in loads) > 0


def test_the_per_ball_arrays_are_the_clis_per_ball_columns(built, tmp_path):
    out = tmp_path / "per_ball.csv"
    subprocess.run([str(built["bearing"]), "simulate", "--case", "OR3", "--duration", "0.02",
                    "--per-ball", "--outputs", "sensor.ay", "--quiet", "--out", str(out)],
                   check=True, capture_output=True)
    header, rows = read_csv(out)
    cli = np.array([[float(x) for x in r] for r in rows])
    res = simulate_fmu(str(built["fmi3/RollingBearing"]), stop_time=0.02, output_interval=H,
                       start_values=OR3, output=ARRAYS)
    assert len(res) == len(cli)
    for name in ARRAYS:
        suffix = name.split(".")[1]
        columns = [header.index(f"ball{j}.{suffix}") for j in range(1, 13)]
        # fmpy shapes the array by its dimensions, (bearing.n_balls, bearing.rows) = (12, 1)
        assert res[name].shape == (len(cli), 12, 1), name
        assert np.array_equal(bits(res[name][:, :, 0]), bits(cli[:, columns])), name
