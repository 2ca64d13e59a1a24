"""Shared helpers of the analysis tests: the `bearing` binary and a signal of our own."""
import os
import pathlib
import subprocess

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]


def bearing_bin():
    """$BEARING_BIN, else target/release/bearing (scripts/test.sh builds it), else the debug one."""
    env = os.environ.get("BEARING_BIN")
    if env:
        return env
    for profile in ("release", "debug"):
        p = ROOT / "target" / profile / "bearing"
        if p.exists():
            return str(p)
    raise RuntimeError("build the CLI first: bash scripts/build.sh")


def run(*args, check=True):
    r = subprocess.run([bearing_bin(), *map(str, args)], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"bearing {' '.join(map(str, args))}: exit {r.returncode}: {r.stderr}")
    return r


def own_signal(fs=25600.0, seconds=0.4, seed=7, chirp=True):
    """Impacts at 97.3 Hz (jittered like a slipping bearing) ringing 4.2 kHz, plus a 1.1 kHz tone,
    a chirp and Gaussian noise: not the reference signal, made here."""
    n = int(fs * seconds)
    t = np.arange(n) / fs
    rng = np.random.default_rng(seed)
    x = 0.3 * np.sin(2 * np.pi * 1100 * t)
    if chirp:
        x += 0.2 * np.sin(2 * np.pi * (200 + 3000 * t) * t)
    wn = 2 * np.pi * 4200
    for k in range(int(seconds * 97.3) + 1):
        t0 = (k + 0.01 * rng.uniform(-1, 1)) / 97.3
        m = t >= t0
        x[m] += np.exp(-0.04 * wn * (t[m] - t0)) * np.sin(wn * (t[m] - t0))
    return t, x + 0.1 * rng.standard_normal(n)


def write_csv(path, t, x, name="accel"):
    with open(path, "w") as f:
        f.write(f"time,{name}\n")
        for a, b in zip(t, x):
            f.write(f"{float(a)!r},{float(b)!r}\n")


def read_spectrum(path):
    d = np.loadtxt(path, delimiter=",", skiprows=1)
    return d[:, 0], d[:, 1]
