"""Shared fixtures of the FMU tests: build the FMUs, the CLI and the core driver first (never test
a stale .fmu). BEARING_FMU_PROFILE=dev builds debug binaries (quicker to build, slower to run);
the default is release, as scripts/test.sh builds."""

import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PROFILE = os.environ.get("BEARING_FMU_PROFILE", "release")
TARGET = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
BIN_DIR = TARGET / ("release" if PROFILE == "release" else "debug")


def cargo(*args):
    profile = ["--release"] if PROFILE == "release" else []
    subprocess.run(["cargo", *args[:1], *profile, *args[1:]], cwd=ROOT, check=True)


@pytest.fixture(scope="session")
def built():
    """Builds the FMUs, `bearing` and the core driver; returns their paths.

    Every build here selects the whole workspace, as scripts/test.sh and fmu_build do: a
    different selection of packages may resolve other features and rebuild the library."""
    cargo("build", "-q", "--workspace", "--bins", "--examples")
    subprocess.run([str(BIN_DIR / "fmu_build"), "--profile", "release" if PROFILE == "release" else "dev"],
                   cwd=ROOT, check=True)
    paths = {
        "RollingBearing": TARGET / "fmu" / "RollingBearing.fmu",
        "BearingElement": TARGET / "fmu" / "BearingElement.fmu",
        "fmi3/RollingBearing": TARGET / "fmu" / "fmi3" / "RollingBearing.fmu",
        "fmi3/BearingElement": TARGET / "fmu" / "fmi3" / "BearingElement.fmu",
        "bearing": BIN_DIR / "bearing",
        "element_core": BIN_DIR / "examples" / "bearing_element_core",
    }
    for p in paths.values():
        assert p.exists(), p
    return paths


@pytest.fixture(scope="session")
def bearing_cli(request):
    """The `bearing` CLI: $BEARING_EXE when set (a binary built elsewhere), else the one `built`
    builds."""
    env = os.environ.get("BEARING_EXE")
    return env if env else str(request.getfixturevalue("built")["bearing"])
