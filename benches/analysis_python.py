"""Python side of `cargo bench --bench analysis`: times PyWavelets and SciPy on signals of the
same size as the Rust benchmark and prints one JSON object (medians in seconds)."""
import json
import sys
import time

import numpy as np
import pywt
import scipy.fft
import scipy.signal


def median_time(fn, reps):
    ts = []
    for _ in range(reps):
        t0 = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t0)
    return float(np.median(ts))


def main():
    reps = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    fs = 51200.0
    rng = np.random.default_rng(1)
    x1 = rng.standard_normal(51200)
    x10 = rng.standard_normal(512000)
    scales = np.geomspace(2.0, 256.0, 64)

    int_psi, grid = pywt.integrate_wavelet("sym12", precision=10)

    def legacy_fft(data):
        # pywt.cwt's method='fft' code path with the sym12 integrated wavelet (pywt.cwt itself
        # accepts only continuous wavelets).
        out = np.empty((len(scales), data.size))
        step = grid[1] - grid[0]
        for i, s in enumerate(scales):
            j = (np.arange(s * (grid[-1] - grid[0]) + 1) / (s * step)).astype(int)
            j = j[j < int_psi.size]
            k = int_psi[j][::-1]
            n = scipy.fft.next_fast_len(data.size + k.size - 1)
            conv = np.fft.ifft(np.fft.fft(k, n) * np.fft.fft(data, n))[: data.size + k.size - 1]
            coef = -np.sqrt(s) * np.diff(conv).real
            d = (coef.size - data.size) / 2.0
            out[i] = coef[int(np.floor(d)) : coef.size - int(np.ceil(d))]
        return out

    band = (2000.0, 8000.0)

    def envelope_spectrum(x):
        X = np.fft.rfft(x)
        f = np.fft.rfftfreq(x.size, 1 / fs)
        Z = np.zeros(x.size, complex)
        sel = (f >= band[0]) & (f <= band[1])
        Z[: X.size][sel] = 2 * X[sel]
        e = np.abs(np.fft.ifft(Z))
        return 2 * np.abs(np.fft.rfft(e - e.mean())) / x.size

    def scipy_envelope_spectrum(x):
        e = np.abs(scipy.signal.hilbert(x))
        return 2 * np.abs(np.fft.rfft(e - e.mean())) / x.size

    res = {
        "numpy": np.__version__,
        "scipy": scipy.__version__,
        "pywt": pywt.__version__,
        "cwt_morl_pywt_fft_s": median_time(lambda: pywt.cwt(x1, scales, "morl", sampling_period=1 / fs, method="fft"), reps),
        "cwt_sym12_numpy_fft_s": median_time(lambda: legacy_fft(x1), reps),
        "envelope_fft_band_numpy_s": median_time(lambda: envelope_spectrum(x10), reps),
        "envelope_scipy_hilbert_s": median_time(lambda: scipy_envelope_spectrum(x10), reps),
    }
    print(json.dumps(res))


if __name__ == "__main__":
    main()
