"""Envelope analysis of a (variable-speed) sensor signal: the envelope of the resonance band, its
spectrogram (fault lines in Hz follow the speed) and its order spectrum (the envelope resampled at
equal shaft-angle increments: a fault line stays at one order, e.g. BPFO/f_s = 4.76 for the chapter's
bearing, whatever the speed)."""

from __future__ import annotations

import numpy as np
from scipy.signal import butter, hilbert, sosfiltfilt

STARTUP = 0.05


def envelope(x, fs, band=(8000.0, 20000.0)):
    """|analytic signal| of the band-passed x, mean removed."""
    sos = butter(6, band, btype="bandpass", fs=fs, output="sos")
    env = np.abs(hilbert(sosfiltfilt(sos, x)))
    return env - env.mean()


def order_spectrum(env, t, angle, fs, samples_per_rev=64, max_order_lowpass=None):
    """Envelope resampled by shaft angle (uniform in angle), Hann window, amplitude spectrum.
    Returns (orders, amplitude). The envelope is low-passed below the order Nyquist at the slowest
    speed first (no aliasing in the angle domain)."""
    omega = np.gradient(angle, t)
    f_min = float(np.min(omega)) / (2 * np.pi)
    cutoff = 0.8 * (samples_per_rev / 2) * f_min
    if cutoff < 0.45 * fs:
        sos = butter(8, cutoff, btype="lowpass", fs=fs, output="sos")
        env = sosfiltfilt(sos, env)
    dtheta = 2 * np.pi / samples_per_rev
    grid = np.arange(angle[0], angle[-1], dtheta)
    e = np.interp(grid, angle, env)
    e = e - e.mean()
    w = np.hanning(len(e))
    spec = 2 * np.abs(np.fft.rfft(e * w)) / w.sum()
    orders = np.fft.rfftfreq(len(e), d=1.0 / samples_per_rev)
    return orders, spec


def track_line(env, t, fs, expected_hz, window_s=0.1, hop_s=0.05, search=0.1):
    """Short-time envelope spectra; in each window the peak within +-search (relative) of the
    expected line (its mean over the window). Returns rows (t_mid, expected, detected)."""
    n = int(window_s * fs)
    hop = int(hop_s * fs)
    rows = []
    for start in range(0, len(env) - n + 1, hop):
        seg = env[start:start + n] - env[start:start + n].mean()
        w = np.hanning(n)
        nfft = 8 * n
        spec = np.abs(np.fft.rfft(seg * w, nfft))
        f = np.fft.rfftfreq(nfft, 1.0 / fs)
        fe = float(np.mean(expected_hz[start:start + n]))
        band = (f > fe * (1 - search)) & (f < fe * (1 + search))
        rows.append((float(t[start + n // 2]), fe, float(f[band][np.argmax(spec[band])])))
    return rows


def analyse(cols, fs, out, tag, fault="outer", plot=True, bearing="A"):
    t = cols["time"]
    keep = t >= STARTUP
    t = t[keep]
    x = cols[f"bearing{bearing}.sensor.ay"][keep]
    angle = cols["shaft.angle"][keep]
    speed = cols["shaft.speed"][keep]
    bpfo = cols[f"bearing{bearing}.freq.bpfo"][keep]
    env = envelope(x, fs)
    shaft_hz = speed / (2 * np.pi)
    line_order = float(np.median(bpfo / shaft_hz))  # BPFO per shaft turn
    expected = bpfo
    name = "BPFO"
    if fault == "inner":
        expected, name = cols[f"bearing{bearing}.freq.bpfi"][keep], "BPFI"
        line_order = float(np.median(expected / shaft_hz))
    orders, ospec = order_spectrum(env, t, angle, fs)
    band = (orders > 0.9 * line_order) & (orders < 1.1 * line_order)
    peak_order = float(orders[band][np.argmax(ospec[band])])
    floor = float(np.median(ospec[(orders > 1.0) & (orders < 30.0)]))
    summary = {"line": name, "expected_order": line_order, "detected_order": peak_order,
               "order_resolution": float(orders[1]), "peak_over_median": float(ospec[band].max() / floor),
               "speed_hz": (float(shaft_hz.min()), float(shaft_hz.max()))}
    rows = []
    if t[-1] - t[0] >= 0.1:
        rows = track_line(env, t, fs, expected)
        summary["tracking"] = rows
    print(f"{name}: expected order {line_order:.4f}, order-spectrum peak at {peak_order:.4f} "
          f"(resolution {orders[1]:.4f}), {summary['peak_over_median']:.0f}x the median level; "
          f"speed {shaft_hz.min():.1f}..{shaft_hz.max():.1f} Hz")
    for tm, fe, fd in rows:
        print(f"  t = {tm:6.3f} s  expected {name} {fe:8.2f} Hz  detected {fd:8.2f} Hz  ({100 * (fd / fe - 1):+.2f} %)")
    if plot:
        _plot(cols, t, x, env, fs, orders, ospec, line_order, expected, name, out, tag)
    return summary


def _plot(cols, t, x, env, fs, orders, ospec, line_order, expected, name, out, tag):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not installed: no plots (pip install -r examples/rotor_coupling/requirements.txt)")
        return
    fig, axs = plt.subplots(2, 2, figsize=(11, 7.5))
    ax = axs[0, 0]
    for key, label in (("disk.y", "disk y"), ("disk.x", "disk x"), ("journalA.y", "journal A y (x10)")):
        v = cols[key] - cols[key][0]
        ax.plot(cols["time"], 1e6 * v * (10 if "journal" in key else 1), label=label, lw=0.8)
    ax2 = ax.twinx()
    ax2.plot(cols["time"], cols["shaft.speed"] / (2 * np.pi), "k:", lw=1)
    ax2.set_ylabel("shaft speed (Hz), dotted")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("displacement from static equilibrium (µm)")
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title("Jeffcott rotor on two BearingElement FMUs")
    ax = axs[0, 1]
    ax.plot(t, x, lw=0.4)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("sensor.ay, bearing A (m/s²)")
    ax.set_title("Sensor signal")
    ax = axs[1, 0]
    nper = int(0.1 * fs)
    ax.specgram(env, NFFT=nper, Fs=fs, noverlap=nper * 9 // 10, pad_to=4 * nper, xextent=(t[0], t[-1]),
                cmap="viridis")
    ax.plot(t, expected, "r--", lw=0.8, label=f"{name} (freq output)")
    ax.plot(t, 2 * expected, "r:", lw=0.8, label=f"2×{name}")
    ax.set_ylim(0, 3 * float(np.max(expected)))
    ax.set_xlabel("time (s)")
    ax.set_ylabel("frequency (Hz)")
    ax.set_title("Envelope spectrogram")
    ax.legend(fontsize=8, loc="upper left")
    ax = axs[1, 1]
    ax.plot(orders, ospec, lw=0.8)
    for k in (1, 2, 3):
        ax.axvline(k * line_order, color="r", ls="--", lw=0.6)
    ax.set_xlim(0, 4 * line_order)
    ax.set_xlabel("order (per shaft revolution)")
    ax.set_ylabel("envelope amplitude (m/s²)")
    ax.set_title(f"Order spectrum of the envelope ({name} = {line_order:.3f} orders)")
    fig.tight_layout()
    path = out / f"jeffcott_{tag}.png"
    fig.savefig(path, dpi=100)
    plt.close(fig)
    print(f"wrote {path}")
