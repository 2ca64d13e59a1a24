"""What the non-linear bearing adds, seen in a run-up: the unbalance response through the first
critical speed, and in the faulty bearing's housing sensor (sensor.ay of station A) the BPFO family:
envelope spectrogram (lines rising with speed) and order spectrum (envelope resampled by shaft
angle: the family stands at k * BPFO/f_s). Envelope tools from examples/rotor_coupling/orders.py."""

from __future__ import annotations

from pathlib import Path

import numpy as np

import ross_bearings as rb
import orders  # examples/rotor_coupling (on the path through ross_bearings)

FAMILY = 3  # BPFO harmonics looked for


def shaft_angle(t, omega):
    return np.concatenate([[0.0], np.cumsum(0.5 * (omega[1:] + omega[:-1]) * np.diff(t))])


def whirl_amplitude(t, z, omega):
    """Synchronous (1x) whirl amplitude of the complex displacement z at every sample: z turned
    back by the shaft angle, averaged over the last revolution (the rest of the whirl, other
    orders and the static offset, averages out)."""
    theta = shaft_angle(t, omega)
    c = np.concatenate([[0.0], np.cumsum(z * np.exp(-1j * theta))])
    start = np.searchsorted(theta, theta - 2 * np.pi)
    idx = np.arange(len(t))
    ok = theta >= theta[0] + 2 * np.pi
    amp = np.abs((c[idx + 1] - c[start]) / np.maximum(idx + 1 - start, 1))
    return t[ok], omega[ok] / (2 * np.pi), amp[ok]


def bpfo_family(env, t, theta, bpfo_order, fs):
    """Order spectrum of the envelope; for k = 1..FAMILY the peak near k * bpfo_order and its
    height over the spectrum's median."""
    o, spec = orders.order_spectrum(env, t, theta, fs)
    rows = []
    med = np.median(spec[(o > 0.5) & (o < 20)])
    for k in range(1, FAMILY + 1):
        band = np.abs(o - k * bpfo_order) < 0.15
        i = np.argmax(np.where(band, spec, 0))
        rows.append({"k": k, "expected_order": float(k * bpfo_order), "peak_order": float(o[i]),
                     "over_median": float(spec[i] / med)})
    return o, spec, rows


def analyse(run, rotor, stations, speed, out: Path, plot=True, y_linear=None):
    """Summary numbers of the run-up (and runup.png); y_linear: the same run-up of ROSS's linear
    reference (displacements from equilibrium), drawn for comparison."""
    t = run.t
    omega = speed(t)
    theta = shaft_angle(t, omega)
    nd = rotor.number_dof
    disk = 2
    y = run.q - run.q0
    z_disk = y[:, nd * disk] + 1j * y[:, nd * disk + 1]
    tc, f_shaft, amp = whirl_amplitude(t, z_disk, omega)
    peak = int(np.argmax(amp))
    lin = None
    if y_linear is not None:
        lin = whirl_amplitude(t, y_linear[:, nd * disk] + 1j * y_linear[:, nd * disk + 1], omega)
    a = run.bearings["outputs"][0]
    sensor, bpfo = a["sensor.ay"], a["freq.bpfo"]
    env = orders.envelope(sensor, rb.FS)
    keep = t > 0.05
    bpfo_order = float(np.median(bpfo[keep] / (omega[keep] / (2 * np.pi))))
    o, spec, family = bpfo_family(env[keep], t[keep], theta[keep], bpfo_order, rb.FS)
    tracks = orders.track_line(env, t, rb.FS, bpfo, window_s=0.1, hop_s=0.1)
    summary = {
        "speed_hz": [float(omega[0] / (2 * np.pi)), float(omega[-1] / (2 * np.pi))],
        "peak_whirl_um": float(amp[peak] * 1e6), "peak_at_shaft_hz": float(f_shaft[peak]),
        "bpfo_order": bpfo_order, "bpfo_family": family,
        "bpfo_track": [{"t": r[0], "expected_hz": r[1], "found_hz": r[2]} for r in tracks],
        **({"linear_peak_whirl_um": float(lin[2].max() * 1e6),
            "linear_peak_at_shaft_hz": float(lin[1][np.argmax(lin[2])])} if lin is not None else {}),
        "sensor_ay_rms": float(np.sqrt(np.mean(sensor[keep] ** 2))),
        "cpu_s": run.cpu_s, "cpu_per_sim_s": run.cpu_s / t[-1], "wall_per_sim_s": run.wall_s / t[-1],
    }
    if plot:
        _plot(t, omega, tc, f_shaft, amp, y, nd, stations, rotor, sensor, env, bpfo, o, spec, bpfo_order,
              out / "runup.png", lin)
    return summary


def _plot(t, omega, tc, f_shaft, amp, y, nd, stations, rotor, sensor, env, bpfo, o, spec, bpfo_order, path, lin):
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from scipy.signal import spectrogram
    except ImportError:
        return
    fig, ax = plt.subplots(2, 2, figsize=(10, 6.4), dpi=72)
    ax[0, 0].plot(f_shaft[::64], amp[::64] * 1e6, "k", label="BearingElement FMUs")
    if lin is not None:
        ax[0, 0].plot(lin[1][::64], lin[2][::64] * 1e6, "r--", lw=0.8, label="ROSS linear (FMU tangent)")
        ax[0, 0].legend(fontsize=7)
    ax[0, 0].set(xlabel="shaft speed (Hz)", ylabel="1x whirl of disk 1 (um)",
                 title="unbalance response through the first critical")
    for st in stations:
        d = st.dofs(rotor)
        ax[0, 1].plot(t, y[:, d[1]] * 1e6, lw=0.5, label=f"journal {st.name}, y")
    ax[0, 1].set(xlabel="t (s)", ylabel="from equilibrium (um)", title="journals")
    ax[0, 1].legend(fontsize=7)
    f, tt, S = spectrogram(env, fs=rb.FS, nperseg=4096, noverlap=2048)
    sel = f < 600
    level = 10 * np.log10(S[sel] + 1e-30)
    ax[1, 0].pcolormesh(tt, f[sel], level, shading="auto", cmap="magma", vmin=np.percentile(level, 50))
    for k in range(1, 4):
        ax[1, 0].plot(t[::512], k * bpfo[::512], "c--", lw=0.7)
    ax[1, 0].set(xlabel="t (s)", ylabel="Hz", title="envelope of sensor.ay, A (dashed: k x freq.bpfo)")
    sel = o < 16
    ax[1, 1].plot(o[sel], spec[sel], "k", lw=0.7)
    for k in range(1, 4):
        ax[1, 1].axvline(k * bpfo_order, color="c", ls="--", lw=0.7)
    ax[1, 1].set(xlabel="order (per shaft revolution)", ylabel="envelope amplitude (m/s^2)",
                 title=f"order spectrum (dashed: k x BPFO/f_s = k x {bpfo_order:.3f})")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
