"""Envelope-spectrum features on an order axis (orders of shaft speed), fixed before any real
recording was scored.

A window of a signal gives one feature vector:
- for each of four fixed bands (fractions of the sampling rate, so the same at every rate) the
  squared-envelope spectrum (SES: 4th-order Butterworth band-pass, zero phase, |analytic signal|²,
  Hann window) and in it the strength of the lines of every fault family (shaft 1×, BPFO, BPFI,
  2×BSF, FTF; harmonics 1–3) and of the modulation sidebands (BPFI ± 1×, 2×BSF ± FTF): the
  highest bin within ±2 % of the line over the median of the SES within ±25 % (log10);
- the strongest of each family's summed strengths over the bands (where the resonance sits is
  the rig's business, not the fault's);
- the wide band's SES sampled at fixed orders 0.5–10 in steps of 0.25 (each bin's maximum over
  the median of the range, log10);
- the raw spectrum's shaft lines 1–3× over their local floor;
- time indicators: kurtosis and crest factor of the raw signal, kurtosis of each band.
Every feature is a ratio or a shape: independent of the unit (g or m/s²) and of the gain."""

import numpy as np
from scipy.signal import butter, sosfiltfilt, hilbert
from scipy.stats import kurtosis

BANDS_FS = [(0.02, 0.45), (0.02, 0.12), (0.12, 0.25), (0.25, 0.45)]  # fractions of fs
FAMILIES = ["SHAFT", "BPFO", "BPFI", "BSF2", "FTF"]
HARMONICS = (1, 2, 3)
LINE_REL_TOL = 0.02  # slip: measured lines sit 0.1-1.3 % from the kinematic values
FLOOR_REL = 0.25
ORDER_GRID = np.arange(0.5, 10.0 + 1e-9, 0.25)
MAX_BAND_HZ = 20_000.0  # accelerometers' usable range


def family_orders(orders):
    return {"SHAFT": 1.0, **{k: orders[k] for k in ("BPFO", "BPFI", "BSF2", "FTF")}}


def _spectrum(x, fs):
    w = np.hanning(len(x))
    p = np.abs(np.fft.rfft((x - x.mean()) * w)) ** 2
    f = np.fft.rfftfreq(len(x), 1 / fs)
    return f, p


def line_strength(f, p, f0):
    """Highest bin within ±2 % of f0 (at least ±1 bin) over the median within ±25 %."""
    df = f[1] - f[0]
    half = max(LINE_REL_TOL * f0, 1.01 * df)
    peak = (f >= f0 - half) & (f <= f0 + half)
    floor = (f >= f0 * (1 - FLOOR_REL) - 3 * df) & (f <= f0 * (1 + FLOOR_REL) + 3 * df) & ~peak
    if not peak.any() or floor.sum() < 3:
        return 0.0
    return float(np.log10(p[peak].max() / max(np.median(p[floor]), 1e-300)))


def _bands(fs):
    top = min(0.45 * fs, MAX_BAND_HZ)
    return [(lo * fs, min(hi * fs, top)) for lo, hi in BANDS_FS]


def envelope_spectrum(x, fs, band):
    sos = butter(4, band, btype="bandpass", fs=fs, output="sos")
    y = sosfiltfilt(sos, x)
    env2 = np.abs(hilbert(y)) ** 2
    f, p = _spectrum(env2, fs)
    return y, f, p


def feature_names():
    names = []
    for b in range(len(BANDS_FS)):
        for fam in FAMILIES:
            names += [f"b{b}_{fam}_h{h}" for h in HARMONICS]
        names += [f"b{b}_BPFI_sb", f"b{b}_BSF2_sb"]
    names += [f"max_{fam}" for fam in FAMILIES]
    names += [f"ses_o{o:.2f}" for o in ORDER_GRID]
    names += [f"raw_shaft_h{h}" for h in HARMONICS]
    names += ["kurt_raw", "crest_raw"] + [f"kurt_b{b}" for b in range(len(BANDS_FS))]
    return names


def window_features(x, fs, shaft_hz, orders):
    x = np.asarray(x, dtype=np.float64)
    x = x - x.mean()
    fam = family_orders(orders)
    out, kurts, fam_sum = [], [], {k: [] for k in FAMILIES}
    wide = None
    for b, band in enumerate(_bands(fs)):
        y, f, p = envelope_spectrum(x, fs, band)
        kurts.append(kurtosis(y, fisher=False))
        for k in FAMILIES:
            s = [line_strength(f, p, h * fam[k] * shaft_hz) for h in HARMONICS]
            out += s
            fam_sum[k].append(sum(s))
        sb_i = [line_strength(f, p, (fam["BPFI"] + d) * shaft_hz) for d in (-1, 1)]
        sb_b = [line_strength(f, p, (fam["BSF2"] + d * fam["FTF"]) * shaft_hz) for d in (-1, 1)]
        out += [float(np.mean(sb_i)), float(np.mean(sb_b))]
        if b == 0:
            wide = (f, p)
    out += [max(fam_sum[k]) for k in FAMILIES]
    f, p = wide
    o = f / shaft_hz
    rng = (o >= ORDER_GRID[0] - 0.125) & (o < ORDER_GRID[-1] + 0.125)
    med = max(np.median(p[rng]), 1e-300)
    for c in ORDER_GRID:
        sel = (o >= c - 0.125) & (o < c + 0.125)
        out.append(float(np.log10(max(p[sel].max(), 1e-300) / med)) if sel.any() else 0.0)
    fr, pr = _spectrum(x, fs)
    out += [line_strength(fr, pr, h * shaft_hz) for h in HARMONICS]
    out += [float(np.log10(kurtosis(x, fisher=False))), float(np.log10(np.abs(x).max() / x.std()))]
    out += [float(np.log10(k)) for k in kurts]
    return np.asarray(out, dtype=np.float64)


def windows(x, fs, shaft_hz, revs, hop_revs, skip_s=0.0):
    """Windows of `revs` shaft revolutions every `hop_revs`, after `skip_s` seconds."""
    n = int(round(revs * fs / shaft_hz))
    hop = int(round(hop_revs * fs / shaft_hz))
    start = int(round(skip_s * fs))
    return [x[s:s + n] for s in range(start, len(x) - n + 1, hop)]


SHAPE_FS = np.geomspace(0.005, 0.45, 24)  # where the spectral shape is sampled, fractions of fs


def spectral_shape(x, fs):
    """The power spectrum's shape (Welch, normalised to its total) at fixed fractions of fs, in
    log10, and its flatness: the transfer path and the background, which the fault features
    leave out on purpose. Only the domain classifier reads these."""
    from scipy.signal import welch
    f, p = welch(np.asarray(x, dtype=np.float64), fs=fs, nperseg=min(len(x), 1024))
    keep = (f > 0) & (f <= 0.45 * fs)
    f, p = f[keep], p[keep] / p[keep].sum()
    shape = np.log10(np.interp(SHAPE_FS * fs, f, p) + 1e-300)
    flatness = np.exp(np.mean(np.log(p + 1e-300))) / np.mean(p)
    return np.append(shape, flatness)
