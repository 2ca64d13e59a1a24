"""fmpy runs the FMUs and the numbers equal the Rust side bit for bit:
RollingBearing under fmpy.simulate_fmu == `bearing simulate --input` (speed ramp + load step),
BearingElement with a prescribed journal motion == the physics core driven directly."""

import csv
import math
import subprocess

import numpy as np
from fmpy import read_model_description, simulate_fmu

H = 1.0 / 51200.0


def held_input_signal(names, rows):
    """fmpy interpolates input tables linearly; to make it apply exactly the values an FMI host
    holds, every communication point t_k = k*h (computed as fmpy computes it) gets a pair of rows:
    (t_k, values before) and (t_k, values held from t_k). fmpy then takes the value after the
    event at each point, bit for bit, and keeps its grid (the events fall on it)."""
    dtype = [("time", np.float64)] + [(n, np.float64) for n in names]
    out = [(0.0, *rows[0])]
    for k in range(1, len(rows)):
        t = k * H
        out.append((t, *rows[k - 1]))
        out.append((t, *rows[k]))
    return np.array(out, dtype=dtype)


def write_table(path, names, rows):
    with open(path, "w") as f:
        f.write(",".join(["time", *names]) + "\n")
        for k, row in enumerate(rows):
            f.write(",".join([repr(k * H), *map(repr, row)]) + "\n")


def read_csv(path):
    with open(path) as f:
        reader = csv.reader(f)
        header = next(reader)
        cols = list(zip(*[[float(x) for x in r] for r in reader]))
    return {name: np.array(col) for name, col in zip(header, cols)}


def assert_bitwise(fmu, ref, names):
    assert len(fmu) == len(ref["time"])
    np.testing.assert_allclose(fmu["time"], ref["time"], rtol=0, atol=1e-12)
    for name in names:
        a = np.asarray(fmu[name], dtype=np.float64)
        b = ref[name]
        bad = np.flatnonzero(a.view(np.uint64) != b.view(np.uint64))
        assert bad.size == 0, f"{name}: {bad.size} samples differ, first at t = {ref['time'][bad[0]]}: {a[bad[0]]!r} vs {b[bad[0]]!r}"


def test_rolling_bearing_under_fmpy_equals_bearing_simulate(built, tmp_path):
    n = 2048
    names = ["shaft.speed", "load.x", "load.y"]
    rows = []
    for k in range(n):
        speed = 2 * math.pi * (20.0 + 10.0 * k / n)      # ramp 20 -> 30 Hz
        load_y = 50.0 if k < n // 2 else 120.0              # load step half way
        rows.append((speed, 0.0, load_y))
    table = tmp_path / "inputs.csv"
    write_table(table, names, rows)
    params = {"fault.location": 1, "fault.width": 0.75e-3, "fault.depth": 0.5e-3,
              "slip.seed": 7, "sensor.noise_rms": 0.05, "sensor.noise_seed": 3}
    out = tmp_path / "cli.csv"
    cmd = [str(built["bearing"]), "simulate", "--input", str(table), "--duration", repr(n * H),
           "--sample-rate", "51200", "--out", str(out), "--quiet"]
    for k, v in params.items():
        cmd += ["--set", f"{k}={v}"]
    subprocess.run(cmd, check=True)
    ref = read_csv(out)

    result = simulate_fmu(str(built["RollingBearing"]), start_time=0.0, stop_time=n * H, output_interval=H,
                          start_values=params, input=held_input_signal(names, rows))
    md = read_model_description(str(built["RollingBearing"]))
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    assert set(outputs) <= set(ref) and set(outputs) <= set(result.dtype.names)
    assert_bitwise(result, ref, outputs)
    # the inputs really acted: the ramp in the frequencies, the load step in the contact force
    assert result["freq.bpfo"][-1] > 1.45 * result["freq.bpfo"][1]
    assert result["contact.fy"][-1] > 100.0 and result["contact.fy"][n // 4] < 60.0


def test_bearing_element_under_fmpy_equals_the_core(built, tmp_path):
    n = 1024
    names = ["journal.x", "journal.y", "journal.vx", "journal.vy", "shaft.speed"]
    w = 2 * math.pi * 300.0
    rows = []
    for k in range(n):
        t = k * H
        x, y = 0.5e-6 * math.sin(w * t), 2.0e-6 + 1.0e-6 * math.cos(w * t)
        vx, vy = 0.5e-6 * w * math.cos(w * t), -1.0e-6 * w * math.sin(w * t)
        rows.append((x, y, vx, vy, 2 * math.pi * 25.0))
    motion = tmp_path / "motion.csv"
    write_table(motion, names, rows)
    params = {"fault.location": 2, "slip.seed": 5}
    out = tmp_path / "core.csv"
    subprocess.run([str(built["element_core"]), str(motion), str(out), *[f"{k}={v}" for k, v in params.items()]],
                   check=True)
    ref = read_csv(out)
    result = simulate_fmu(str(built["BearingElement"]), start_time=0.0, stop_time=n * H, output_interval=H,
                          start_values=params, input=held_input_signal(names, rows))
    md = read_model_description(str(built["BearingElement"]))
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    assert_bitwise(result, ref, outputs)
    fy = result["journal.fy"]
    assert np.all(np.isfinite(fy)) and fy.min() < -50.0, "the bearing pushes the journal back up"
    np.testing.assert_array_equal(result["journal.fx"], -result["contact.fx"])
