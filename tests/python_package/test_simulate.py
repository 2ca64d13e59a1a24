"""bearing_fmu.simulate gives the bits `bearing simulate` writes: the same run (run_spec), the
same steps, the same outputs."""

import numpy as np

import bearing_fmu as bf
from conftest import ROOT, read_csv


def test_simulate_equals_the_cli_csv_bit_for_bit(cli, tmp_path):
    out = tmp_path / "run.csv"
    outputs = ["sensor.ay", "sensor.ax", "inner.y", "contact.loaded_balls"]
    cli("simulate", "--case", "IR2", "--duration", "0.05", "--sample-rate", "25600",
        "--set", "shaft.speed=1500rpm", "--set", "load.y=300", "--set", "sensor.noise_rms=0.5",
        "--outputs", ",".join(outputs), "--out", out, "--quiet")
    want = read_csv(out)
    t, y = bf.simulate(case="IR2", duration=0.05, sample_rate=25600, outputs=outputs,
                       set={"shaft.speed": "1500rpm", "load.y": 300, "sensor.noise_rms": 0.5})
    assert np.array_equal(t, want["time"])
    assert list(y) == outputs
    for name in outputs:
        # bitwise: the same float64 (an integer output compares as its exact value)
        assert np.array_equal(y[name], want[name]), name


def test_every_output_and_per_ball_match_the_cli(cli, tmp_path):
    out = tmp_path / "all.csv"
    cli("simulate", "--case", "BALL", "--duration", "0.01", "--bearing", "6205",
        "--speed-profile", "ramp:10:30:0.01", "--per-ball", "--out", out, "--quiet")
    want = read_csv(out)
    r = bf.simulate(case="BALL", duration=0.01, bearing="6205", speed_profile="ramp:10:30:0.01",
                    per_ball=True, outputs=None)
    assert r.keys() == list(want)
    for name in want:
        assert np.array_equal(r[name], want[name]), name


def test_an_input_mapping_is_the_input_table_of_the_cli(cli, tmp_path):
    table = tmp_path / "inputs.csv"
    table.write_text("time,load.y,shaft.speed\n0,100,157\n0.004,400,120.5\n")
    out = tmp_path / "run.csv"
    cli("simulate", "--duration", "0.01", "--input", table, "--out", out, "--quiet")
    want = read_csv(out)
    inputs = {"time": [0, 0.004], "load.y": np.array([100.0, 400.0]), "shaft.speed": [157, 120.5]}
    t, y = bf.simulate(duration=0.01, inputs=inputs)
    assert np.array_equal(y["sensor.ay"], want["sensor.ay"])
    t2, y2 = bf.simulate(duration=0.01, inputs=table)
    assert np.array_equal(y2["sensor.ay"], want["sensor.ay"])


def test_the_result_unpacks_indexes_and_becomes_a_dataframe():
    import pandas as pd

    r = bf.simulate(duration=0.00125, outputs=("sensor.ay", "resonator.y"))
    t, y = r
    # 0.00125 s at 51.2 kHz: 64 steps, 65 samples from t = 0
    assert len(r) == len(t) == 65 and t[-1] == 0.00125
    assert r["sensor.ay"] is y["sensor.ay"] and r["time"] is t
    df = r.to_pandas()
    assert isinstance(df, pd.DataFrame)
    assert list(df.columns) == ["time", "sensor.ay", "resonator.y"]
    assert np.array_equal(df["resonator.y"].to_numpy(), y["resonator.y"])


def test_the_default_outputs_are_the_sensor_acceleration_alone():
    t, y = bf.simulate(duration=0.00125)
    assert list(y) == ["sensor.ay"] and y["sensor.ay"].dtype == np.float64


def test_a_rig_file_is_the_cli_rig_option(cli, tmp_path):
    # A fitted rig (transfer-path modes, shaft lines, background) changes the sensor: the package
    # applies it where --rig does (after the bearing, before set), to the same bits.
    rig = ROOT / "examples" / "rigs" / "cwru_de48.toml"
    out = tmp_path / "rig.csv"
    cli("simulate", "--case", "OR2", "--duration", "0.02", "--sample-rate", "48000",
        "--bearing", "6205", "--rig", rig, "--set", "shaft.speed=1796rpm", "--out", out, "--quiet")
    want = read_csv(out)
    t, y = bf.simulate(case="OR2", duration=0.02, sample_rate=48000, bearing="6205", rig=rig,
                       set={"shaft.speed": "1796rpm"})
    assert np.array_equal(y["sensor.ay"], want["sensor.ay"])
    _, bare = bf.simulate(case="OR2", duration=0.02, sample_rate=48000, bearing="6205",
                          set={"shaft.speed": "1796rpm"})
    assert not np.array_equal(bare["sensor.ay"], want["sensor.ay"]), "the rig changed nothing"

