"""A double-row bearing with a spall on one row beside the healthy double row (issue 30 item 4;
docs/model.md §3b).

Runs the `bearing` CLI (slip off, 25 Hz, the chapter's 1204 geometry for each row) for one row
under 50 N and for two rows under 100 N (each row carrying the one row's load), healthy and with
the chapter's OR3 spall (on row 1 of the double row), and draws double_row.png: left, the
envelope spectra with the one row's BPFO; right, the per-ball loads of the ball that meets the
spall first, in each row, through one pass of the spall.

    python examples/real_bearings/double_row.py [path/to/bearing]   (default target/release/bearing)
"""

import subprocess
import sys
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from rollers import envelope_spectrum  # noqa: E402  (the 11–19 kHz envelope; this folder)

HERE = Path(__file__).resolve().parent
FS = 51200.0
SHAFT_HZ = 25.0
Z = 12
BPFO = 0.5 * Z * (1 - 7.12 / 34.44) * SHAFT_HZ


def simulate(cli, args):
    """1 s of sensor.ay and the per-ball loads (columns ball1.load … ballN.load)."""
    with tempfile.TemporaryDirectory() as d:
        out = Path(d) / "run.csv"
        cmd = [cli, "simulate", "--duration", "1", "--outputs", "sensor.ay", "--per-ball", "--out", str(out),
               "--quiet", "--set", "slip.amplitude=0"] + args
        subprocess.run(cmd, check=True)
        header = out.read_text().split("\n", 1)[0].split(",")
        data = np.loadtxt(out, delimiter=",", skiprows=1)
    loads = np.array([data[:, i] for i, name in enumerate(header) if name.endswith(".load")]).T
    return data[:, 0], data[:, 1], loads


def main():
    cli = sys.argv[1] if len(sys.argv) > 1 else "target/release/bearing"
    two = ["--set", "bearing.rows=2", "--set", "load.y=100"]
    runs = {
        "one row, 50 N, healthy": [],
        "one row, 50 N, OR3": ["--case", "OR3"],
        "double row, 100 N, healthy": two,
        "double row, 100 N, OR3 on row 1": two + ["--case", "OR3"],
    }
    results = {name: simulate(cli, a) for name, a in runs.items()}
    fig, ax = plt.subplots(1, 2, figsize=(12, 4.5))
    for name, (_, x, _) in results.items():
        f, s = envelope_spectrum(x[int(0.05 * FS):])
        keep = f < 450
        ax[0].semilogy(f[keep], s[keep], lw=0.8, label=name)
    for h in (1, 2, 3):
        ax[0].axvline(h * BPFO, color="k", ls=":", lw=0.6)
    ax[0].text(BPFO, 1e-3, f"BPFO {BPFO:.1f} Hz", rotation=90, va="bottom", ha="right", fontsize=7)
    ax[0].set_title("Envelope (11–19 kHz): the spall on one row strikes at the one row's BPFO", fontsize=9)
    ax[0].set_xlabel("frequency (Hz)")
    ax[0].set_ylabel("envelope amplitude (m/s²)")
    ax[0].legend(fontsize=7)
    # One pass of the spall (at 90°, the load direction): the first ball of row 1 to drop to zero
    # after 50 ms, and the same ball of row 2 (elements 2(k-1) and 2(k-1)+1, docs/model.md §3b).
    t, _, loads = results["double row, 100 N, OR3 on row 1"]
    t1, _, loads1 = results["one row, 50 N, OR3"]
    start = int(0.05 * FS)
    row1 = loads[:, 0::2]
    k, n = next((j, i) for i in range(start, len(t)) for j in range(Z) if row1[i - 1, j] > 5 and row1[i, j] == 0)
    span = slice(n - 60, n + 100)
    ms = (t[span] - t[n]) * 1e3
    # side by side (no stagger) the two balls have one angle and one pair of races: one load
    # outside the spall
    ax[1].plot(ms, loads[span, 2 * k + 1], lw=3, alpha=0.5, color="C1",
               label=f"double row: ball {k + 1} of row 2 (sound raceway)")
    ax[1].plot(ms, loads[span, 2 * k], lw=1, color="C0", label=f"double row: ball {k + 1} of row 1 (over the spall)")
    one = loads1[:, k]
    m = next(i for i in range(start, len(t1)) if one[i - 1] > 5 and one[i] == 0)
    ax[1].plot((t1[m - 60:m + 100] - t1[m]) * 1e3, one[m - 60:m + 100], "--", color="C2",
               label=f"one row at 50 N: ball {k + 1}")
    ax[1].set_title("Ball loads through one pass of the OR3 spall", fontsize=9)
    ax[1].set_xlabel("time from the drop into the spall (ms)")
    ax[1].set_ylabel("ball load (N)")
    ax[1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(HERE / "double_row.png", dpi=110)
    print("wrote", HERE / "double_row.png")


if __name__ == "__main__":
    main()
