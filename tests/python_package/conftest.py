"""Fixtures of the Python package's tests. They run in a fresh venv with the wheel installed
(scripts/test.sh: `scripts/build-wheel.sh`, then `pip install target/wheels/...whl`), never on
the source tree, and compare the package with the `bearing` CLI of the same build
(BEARING_CLI, default target/release/bearing)."""

import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
CLI = Path(os.environ.get("BEARING_CLI", ROOT / "target" / "release" / "bearing"))


def pytest_configure(config):
    import bearing_fmu

    # The wheel's copy, not python/bearing-fmu/python: a test of the source tree would not see a
    # file missing from the wheel (the FMUs, the stubs, the extension itself).
    installed = Path(bearing_fmu.__file__).resolve()
    assert ROOT / "python" not in installed.parents, f"bearing_fmu imported from the source tree: {installed}"


@pytest.fixture(scope="session")
def cli():
    """Runs `bearing ARGS...`; returns the completed process (stdout, stderr as text)."""
    assert CLI.is_file(), f"{CLI}: build the CLI first (bash scripts/build.sh) or set BEARING_CLI"

    def run(*args, check=True):
        p = subprocess.run([str(CLI), *map(str, args)], capture_output=True, text=True)
        if check and p.returncode != 0:
            raise AssertionError(f"bearing {' '.join(map(str, args))}: exit {p.returncode}: {p.stderr}")
        return p

    return run


def cli_error(cli, *args):
    """The CLI's one-line error for ARGS, without the `bearing: ` prefix (exit code 2)."""
    p = cli(*args, check=False)
    assert p.returncode == 2, (p.returncode, p.stderr)
    line = p.stderr.strip()
    assert line.startswith("bearing: ") and "\n" not in line, p.stderr
    return line[len("bearing: "):]


def read_csv(path):
    """The CLI's CSV as {column: float64 array}: ryu's shortest text parses back to the same
    double, so equality here is equality of the bits."""
    with open(path) as f:
        header = f.readline().strip().split(",")
        rows = [list(map(float, line.split(","))) for line in f if line.strip()]
    a = np.array(rows, dtype=np.float64)
    return {h: a[:, j] for j, h in enumerate(header)}


@pytest.fixture(scope="session")
def or3_csv(cli, tmp_path_factory):
    """1 s of OR3 at 25 Hz and 200 N from the CLI: the signal both sides analyse (the diagnosis
    needs 8 cage periods, 0.81 s, after the 0.05 s it skips)."""
    out = tmp_path_factory.mktemp("or3") / "or3.csv"
    cli("simulate", "--case", "OR3", "--duration", "1", "--set", "shaft.speed=25Hz",
        "--set", "load.y=200", "--outputs", "sensor.ay", "--out", out, "--quiet")
    return out


def json_of(text):
    return json.loads(text)
