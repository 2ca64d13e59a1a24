"""A bad argument is a BearingError (a ValueError) whose text is the CLI's error line for the
same option, never a crash."""

import numpy as np
import pytest

import bearing_fmu as bf
from conftest import cli_error

OUT = "/dev/null"


@pytest.mark.parametrize("cli_args, kwargs", [
    (["--set", "shaft.sped=1"], dict(set={"shaft.sped": 1})),
    (["--set", "shaft.speed=25Hz"], dict(set={"shaft.speed": "25Hz"}, speed_profile="ramp:1:2:1")),
    (["--set", "load.y=1e12"], dict(set={"load.y": 1e12})),
    (["--set", "shaft.speed=25furlongs"], dict(set=["shaft.speed=25furlongs"])),
    (["--case", "OR4"], dict(case="OR4")),
    (["--preset", "fast"], dict(preset="fast")),
    (["--bearing", "6666"], dict(bearing="6666")),
    (["--duration", "0.00001"], dict(duration=0.00001)),
    (["--duration=-1"], dict(duration=-1)),
    (["--speed-profile", "ramp:1:2"], dict(speed_profile="ramp:1:2")),
    (["--outputs", "sensor.az"], dict(outputs=["sensor.az"])),
], ids=lambda v: str(v))
def test_simulate_errors_are_the_cli_messages(cli, cli_args, kwargs):
    if "speed_profile" in kwargs and "set" in kwargs:
        cli_args = cli_args + ["--speed-profile", kwargs["speed_profile"]]
    duration = [] if any(a.startswith("--duration") for a in cli_args) else ["--duration", "0.01"]
    want = cli_error(cli, "simulate", *duration, *cli_args, "--out", OUT)
    kwargs.setdefault("duration", 0.01)
    with pytest.raises(bf.BearingError) as e:
        bf.simulate(**kwargs)
    assert isinstance(e.value, ValueError)
    assert str(e.value) == want


@pytest.fixture(scope="module")
def signal_file(tmp_path_factory):
    rng = np.random.default_rng(1)
    x = rng.standard_normal(4096)
    path = tmp_path_factory.mktemp("sig") / "x.csv"
    path.write_text("x\n" + "\n".join(repr(float(v)) for v in x) + "\n")
    return path, x


@pytest.mark.parametrize("command, cli_args, call", [
    ("spectrum", ["--window", "hamm"], lambda x: bf.spectrum(x, 1000, window="hamm")),
    ("spectrum", ["--segment", "8192"], lambda x: bf.spectrum(x, 1000, segment=8192)),
    ("envelope", ["--filter", "butter8"], lambda x: bf.envelope(x, 1000, filter="butter8")),
    ("envelope", ["--band", "400:300"], lambda x: bf.envelope(x, 1000, band=(400, 300))),
    ("cwt", ["--precision", "20", "--out", OUT], lambda x: bf.cwt(x, 1000, precision=20)),
    ("cwt", ["--wavelet", "haar", "--out", OUT], lambda x: bf.cwt(x, 1000, wavelet="haar")),
    ("cwt", ["--log-scales", "1:8:0", "--out", OUT], lambda x: bf.cwt(x, 1000, log_scales=(1, 8, 0))),
    ("diagnose", [], lambda x: bf.diagnose(x, 1000)),
    ("diagnose", ["--bearing", "6205"], lambda x: bf.diagnose(x, 1000, bearing="6205")),
    ("diagnose", ["--bearing", "6205", "--shaft-hz=-3"],
     lambda x: bf.diagnose(x, 1000, bearing="6205", shaft_hz=-3)),
    ("diagnose", ["--balls", "9", "--shaft-hz", "25"], lambda x: bf.diagnose(x, 1000, balls=9, shaft_hz=25)),
    ("diagnose", ["--bearing", "6205", "--shaft-hz", "25", "--slip-tolerance", "0.5"],
     lambda x: bf.diagnose(x, 1000, bearing="6205", shaft_hz=25, slip_tolerance=0.5)),
    ("kurtogram", ["--fs", "0"], lambda x: bf.kurtogram(x, 0)),
], ids=lambda v: str(v) if isinstance(v, (str, list)) else "")
def test_analysis_errors_are_the_cli_messages(cli, signal_file, command, cli_args, call):
    path, x = signal_file
    fs = [] if "--fs" in cli_args else ["--fs", "1000"]
    want = cli_error(cli, command, path, *fs, *cli_args)
    with pytest.raises(bf.BearingError) as e:
        call(x)
    # The CLI names its file where the package has no file: "FILE: " before an analysis's
    # error, and FILE where the package says x (the array)
    assert str(e.value) in (want, want.replace(f"{path}: ", ""), want.replace(str(path), "x"))


def test_a_short_or_non_finite_signal_gets_the_cli_message_naming_x_for_the_file(cli, tmp_path):
    path = tmp_path / "short.csv"
    path.write_text("x\n" + "\n".join(["0.5"] * 10) + "\n")
    want = cli_error(cli, "kurtogram", path, "--fs", "1000")
    with pytest.raises(bf.BearingError) as e:
        bf.kurtogram(np.full(10, 0.5), 1000)
    assert str(e.value) == want.replace(str(path), "x")
    with pytest.raises(bf.BearingError, match="finite"):
        bf.spectrum(np.array([0.0, np.nan] * 32), 1000)


def test_a_two_dimensional_array_is_refused():
    with pytest.raises(bf.BearingError, match="one-dimensional"):
        bf.spectrum(np.zeros((64, 2)), 1000)


def test_fmu_path_refuses_an_unknown_model_or_version():
    with pytest.raises(bf.BearingError, match="unknown"):
        bf.fmu_path("Gearbox")
    with pytest.raises(bf.BearingError, match="2 or 3"):
        bf.fmu_path("RollingBearing", fmi_version=1)
