"""Several spalls and waviness beside the healthy bearing (issue 30; docs/model.md §4a, §4b).

Runs the `bearing` CLI for each case (1 s of sensor.ay at 51.2 kHz, slip off) and draws
real_bearings.png: envelope spectra of the spall cases, raw spectra of the waviness cases, each with
the healthy bearing and the theory's line frequencies.

    python examples/real_bearings/figures.py [path/to/bearing]   (default target/release/bearing)
"""

import subprocess
import sys
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy.signal import butter, hilbert, sosfiltfilt  # noqa: E402

HERE = Path(__file__).resolve().parent
FS = 51200.0
Z = 12
SHAFT_HZ = 25.0
# The chapter's 1204 (docs/model.md §2): cage and ball-spin frequencies at 25 Hz.
GAMMA = 7.12 / 34.44
FC = 0.5 * SHAFT_HZ * (1 - GAMMA)
FB = 0.5 * SHAFT_HZ * 34.44 / 7.12 * (1 - GAMMA**2)
BPFO, BPFI = Z * FC, Z * (SHAFT_HZ - FC)


def simulate(cli, settings):
    with tempfile.TemporaryDirectory() as d:
        out = Path(d) / "run.csv"
        args = [cli, "simulate", "--duration", "1", "--outputs", "sensor.ay", "--out", str(out), "--quiet"]
        for s in ["slip.amplitude=0"] + settings:
            args += ["--set", s]
        subprocess.run(args, check=True)
        x = np.loadtxt(out, delimiter=",", skiprows=1)[:, 1]
    return x[int(0.05 * FS):]


def spectrum(x):
    w = np.hanning(len(x))
    a = 2 * np.abs(np.fft.rfft((x - x.mean()) * w)) / w.sum()
    return np.fft.rfftfreq(len(x), 1 / FS), a


def envelope_spectrum(x):
    sos = butter(4, [11000, 19000], btype="bandpass", fs=FS, output="sos")
    return spectrum(np.abs(hilbert(sosfiltfilt(sos, x))))


def main():
    cli = sys.argv[1] if len(sys.argv) > 1 else "target/release/bearing"
    outer = ["fault.location=outer_race"]
    half = np.pi / (2 * Z)
    cases = {
        "healthy": [],
        "one outer spall": [f"fault.location=outer_race", f"fault.angle={np.pi / 2 - half}"],
        "two outer spalls π/Z apart": [
            "fault.location=outer_race", f"fault.angle={np.pi / 2 - half}",
            "fault2.location=outer_race", f"fault2.angle={np.pi / 2 + half}",
        ],
        "outer + inner spall": outer + ["fault2.location=inner_race"],
        "inner waviness p = 13": ["waviness.inner.order=13", "waviness.inner.amplitude=0.5e-6"],
        "outer waviness p = 13": ["waviness.outer.order=13", "waviness.outer.amplitude=0.5e-6"],
        "ball waviness p = 4": [
            "waviness.ball.order=4", "waviness.ball.amplitude=0.5e-6", "waviness.ball.phase_step=2.4",
        ],
    }
    x = {name: simulate(cli, s) for name, s in cases.items()}
    fig, ax = plt.subplots(2, 2, figsize=(12, 8))

    def panel(a, names, spec, lines, title, hi):
        for n in names:
            f, s = spec(x[n])
            keep = f < hi
            a.semilogy(f[keep], s[keep], label=n, lw=0.8)
        for lf, lab in lines:
            a.axvline(lf, color="k", ls=":", lw=0.7)
            a.text(lf, a.get_ylim()[1], lab, rotation=90, va="top", ha="right", fontsize=7)
        a.set_title(title, fontsize=9)
        a.set_xlabel("frequency (Hz)")
        a.legend(fontsize=7)

    panel(ax[0, 0], ["healthy", "one outer spall", "two outer spalls π/Z apart"], envelope_spectrum,
          [(BPFO, "BPFO"), (2 * BPFO, "2·BPFO"), (3 * BPFO, "3·BPFO")],
          "Envelope (11–19 kHz): two spalls π/Z apart cancel the odd BPFO harmonics", 400)
    panel(ax[0, 1], ["healthy", "outer + inner spall"], envelope_spectrum,
          [(BPFO, "BPFO"), (BPFI, "BPFI"), (2 * BPFO, "2·BPFO"), (2 * BPFI, "2·BPFI")],
          "Envelope: an outer and an inner spall show both families", 400)
    panel(ax[1, 0], ["healthy", "inner waviness p = 13", "outer waviness p = 13"], spectrum,
          [(Z * (SHAFT_HZ - FC) + SHAFT_HZ, "Z(fs−fc)+fs"), (Z * FC, "Z·fc")],
          "sensor.ay spectrum: race waviness, order Z + 1, 0.5 µm", 400)
    panel(ax[1, 1], ["healthy", "ball waviness p = 4"], spectrum,
          [(4 * FB - FC, "4fb−fc"), (4 * FB, "4fb"), (4 * FB + FC, "4fb+fc")],
          "sensor.ay spectrum: ball waviness, order 4, 0.5 µm, phases stepping 2.4 rad", 400)
    fig.tight_layout()
    fig.savefig(HERE / "real_bearings.png", dpi=110)
    print("wrote", HERE / "real_bearings.png")


if __name__ == "__main__":
    main()
