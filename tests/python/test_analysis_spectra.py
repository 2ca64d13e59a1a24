"""Spectra and envelope spectra of `bearing` against NumPy/SciPy computed live, on a signal of our
own. Same algorithms, so only rounding separates them: 1e-9 relative on lines above 1e-6 of the
peak (smaller bins are cancellations of larger terms and carry absolute error ≈ 1e-15·peak)."""
import numpy as np
import scipy.signal

from analysis_helpers import own_signal, read_spectrum, run, write_csv

FS = 25600.0


def close(ours, theirs, rel=1e-9):
    peak = np.max(np.abs(theirs))
    big = np.abs(theirs) > 1e-6 * peak
    assert ours.shape == theirs.shape
    assert np.all(np.abs(ours[big] - theirs[big]) <= rel * np.abs(theirs[big])), np.max(
        np.abs(ours[big] - theirs[big]) / np.abs(theirs[big]))
    assert np.all(np.abs(ours - theirs) <= 1e-12 * peak)


def test_hann_spectrum_is_amplitude_correct_like_numpy(tmp_path):
    t, x = own_signal(FS)
    write_csv(tmp_path / "x.csv", t, x)
    run("spectrum", tmp_path / "x.csv", "--out", tmp_path / "s.csv")
    f, a = read_spectrum(tmp_path / "s.csv")
    w = scipy.signal.get_window("hann", x.size)
    ref = 2 * np.abs(np.fft.rfft(x * w)) / w.sum()
    ref[0] /= 2
    if x.size % 2 == 0:
        ref[-1] /= 2
    close(a, ref)
    assert np.allclose(f, np.fft.rfftfreq(x.size, 1 / FS), rtol=1e-12)


def test_welch_spectrum_matches_scipy_welch(tmp_path):
    t, x = own_signal(FS)
    write_csv(tmp_path / "x.csv", t, x)
    run("spectrum", tmp_path / "x.csv", "--segment", 2048, "--out", tmp_path / "s.csv")
    _, a = read_spectrum(tmp_path / "s.csv")
    _, p = scipy.signal.welch(x, FS, window="hann", nperseg=2048, noverlap=1024, detrend=False,
                              scaling="spectrum")
    ref = np.sqrt(2 * p)
    ref[0] /= np.sqrt(2)
    ref[-1] /= np.sqrt(2)
    close(a, ref)


def test_full_band_envelope_spectrum_matches_scipy_hilbert(tmp_path):
    t, x = own_signal(FS)
    write_csv(tmp_path / "x.csv", t, x)
    run("envelope", tmp_path / "x.csv", "--band", f"0:{FS / 2}", "--out", tmp_path / "e.csv")
    _, a = read_spectrum(tmp_path / "e.csv")
    e = np.abs(scipy.signal.hilbert(x))
    ref = 2 * np.abs(np.fft.rfft(e - e.mean())) / x.size
    ref[0] /= 2
    ref[-1] /= 2
    close(a, ref)


def test_butterworth_envelope_matches_scipy_sosfiltfilt(tmp_path):
    t, x = own_signal(FS)
    write_csv(tmp_path / "x.csv", t, x)
    run("envelope", tmp_path / "x.csv", "--band", "3000:5500", "--filter", "butter4", "--squared",
        "--out", tmp_path / "e.csv")
    _, a = read_spectrum(tmp_path / "e.csv")
    sos = scipy.signal.butter(4, [3000, 5500], "bandpass", fs=FS, output="sos")
    e = np.abs(scipy.signal.hilbert(scipy.signal.sosfiltfilt(sos, x))) ** 2
    ref = 2 * np.abs(np.fft.rfft(e - e.mean())) / x.size
    ref[0] /= 2
    ref[-1] /= 2
    close(a, ref)


def test_kurtogram_band_envelope_spectrum_shows_the_impact_rate(tmp_path):
    # No chirp here: a chirp crossing a narrow band is a transient that the kurtogram would
    # rightly rate as impulsive.
    t, x = own_signal(FS, seconds=2.0, chirp=False)
    write_csv(tmp_path / "x.csv", t, x)
    run("envelope", tmp_path / "x.csv", "--squared", "--out", tmp_path / "e.csv")
    f, a = read_spectrum(tmp_path / "e.csv")
    sel = (f > 50) & (f < 150)
    assert abs(f[sel][np.argmax(a[sel])] - 97.3) < 1.0
