"""CWT of `bearing` against PyWavelets called live, on a signal of our own."""
import numpy as np
import pywt

from analysis_helpers import own_signal, run, write_csv

FS = 25600.0


def read_cwt(path):
    d = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return d[:, 0], d[:, 1], d[:, 2:]


def legacy_cwt(x, scales, int_psi, grid):
    """The integrate-then-differentiate algorithm of pywt.cwt (method='conv'), for any
    integrated wavelet (pywt.cwt itself refuses discrete wavelets such as sym12)."""
    out = np.empty((len(scales), x.size))
    step = grid[1] - grid[0]
    for i, s in enumerate(scales):
        j = (np.arange(s * (grid[-1] - grid[0]) + 1) / (s * step)).astype(int)
        j = j[j < int_psi.size]
        conv = np.convolve(x, int_psi[j][::-1])
        coef = -np.sqrt(s) * np.diff(conv)
        d = (coef.size - x.size) / 2.0
        out[i] = coef[int(np.floor(d)): coef.size - int(np.ceil(d))]
    return out


def per_scale_close(ours, theirs, tol):
    # Direct and FFT convolution differ by rounding of the sums: relative to each scale's peak.
    peak = np.max(np.abs(theirs), axis=1, keepdims=True)
    err = np.max(np.abs(ours - theirs) / peak)
    assert err < tol, err


def test_morlet_cwt_matches_pywt_to_1e10(tmp_path):
    t, x = own_signal(FS, seconds=0.1)
    write_csv(tmp_path / "x.csv", t, x)
    run("cwt", tmp_path / "x.csv", "--wavelet", "morl", "--log-scales", "2:128:9",
        "--out", tmp_path / "c.csv")
    scales, freqs, coef = read_cwt(tmp_path / "c.csv")
    ref, ref_f = pywt.cwt(x, scales, "morl", sampling_period=1 / FS, method="conv")
    per_scale_close(coef, ref, 1e-10)
    assert np.allclose(freqs, ref_f, rtol=1e-12)


def test_sym12_wavelet_function_matches_pywt_wavefun_to_1e8(tmp_path):
    run("cwt", "unused.csv", "--wavelet", "sym12", "--precision", 10, "--wavefun", tmp_path / "w.csv")
    d = np.loadtxt(tmp_path / "w.csv", delimiter=",", skiprows=1)
    _, psi, x = pywt.Wavelet("sym12").wavefun(level=10)
    assert d.shape[0] == psi.size
    assert np.array_equal(d[:, 0], x)
    assert np.max(np.abs(d[:, 1] - psi)) < 1e-8 * np.max(np.abs(psi))
    int_psi, _ = pywt.integrate_wavelet("sym12", precision=10)
    assert np.max(np.abs(d[:, 2] - int_psi)) < 1e-8 * np.max(np.abs(int_psi))


def test_sym12_cwt_matches_the_pywt_algorithm_to_1e8(tmp_path):
    t, x = own_signal(FS, seconds=0.1)
    write_csv(tmp_path / "x.csv", t, x)
    run("cwt", tmp_path / "x.csv", "--wavelet", "sym12", "--precision", 10, "--scales", "2:20:3",
        "--out", tmp_path / "c.csv")
    scales, freqs, coef = read_cwt(tmp_path / "c.csv")
    assert list(scales) == [2, 5, 8, 11, 14, 17, 20]
    int_psi, grid = pywt.integrate_wavelet("sym12", precision=10)
    per_scale_close(coef, legacy_cwt(x, scales, int_psi, grid), 1e-8)
    assert np.allclose(freqs, pywt.central_frequency("sym12", 10) * FS / scales, rtol=1e-12)
