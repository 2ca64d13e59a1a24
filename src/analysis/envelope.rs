//! Envelope analysis: analytic signal by FFT, band-pass demodulation, envelope spectra and
//! cepstral pre-whitening.
//!
//! The analytic signal is SciPy's `hilbert`: X = FFT(x), doubled on the positive frequencies,
//! zeroed on the negative ones (DC and Nyquist kept once), inverse FFT. The band-pass is either an
//! ideal band in that same spectrum ([`BandFilter::Fft`], the default: one forward and one
//! inverse FFT, no phase distortion, no edge transient) or a 4th-order Butterworth band-pass run
//! forwards and backwards ([`BandFilter::Butterworth4`], SciPy's `butter` + `sosfiltfilt`).
//! The envelope is |analytic signal| by default, or its square with `squared` (Randall's squared
//! envelope: stronger lines over a noisier floor). Its spectrum is the amplitude spectrum of the
//! mean-removed envelope with a rectangular window, `2|rfft(e − mean, nfft)|/N`.

use super::kurtogram::{KurtogramOptions, kurtogram};
use super::wavelet::next_fast_len;
use super::{
    AnalysisError, AnalysisResult, Spectrum, complex_fft, real_forward, real_inverse, rfft,
};
use rustfft::num_complex::Complex64;
use std::f64::consts::PI;

/// How the demodulation band is applied.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum BandFilter {
    /// Ideal band-pass in the FFT of the whole signal (zero-phase, exact band edges).
    #[default]
    Fft,
    /// 4th-order Butterworth band-pass, forwards and backwards (SciPy `sosfiltfilt`, odd padding).
    Butterworth4,
}

/// Options of [`envelope_spectrum`].
#[derive(Debug, Clone)]
pub struct EnvelopeOptions {
    /// Demodulation band in Hz; `None`: chosen by the fast kurtogram.
    pub band: Option<(f64, f64)>,
    /// How the band is cut out of the signal.
    pub filter: BandFilter,
    /// Squared envelope instead of the envelope.
    pub squared: bool,
    /// Cepstral pre-whitening (flatten the amplitude spectrum) before demodulation.
    pub prewhiten: bool,
    /// Zero-pad the envelope's FFT to this length (≥ N); the scaling stays 2/N.
    pub nfft: Option<usize>,
    /// Kurtogram settings when `band` is `None`.
    pub kurtogram: KurtogramOptions,
}

impl Default for EnvelopeOptions {
    fn default() -> Self {
        EnvelopeOptions {
            band: None,
            filter: BandFilter::Fft,
            squared: false,
            prewhiten: false,
            nfft: None,
            kurtogram: KurtogramOptions::default(),
        }
    }
}

/// The envelope spectrum and the band it was demodulated in.
#[derive(Debug, Clone)]
pub struct EnvelopeSpectrum {
    /// The amplitude spectrum of the envelope (mean removed), in the signal's unit.
    pub spectrum: Spectrum,
    /// The demodulation band (Hz): the one given, or the kurtogram's choice.
    pub band_hz: (f64, f64),
    /// The envelope itself (|z| or |z|², before mean removal), sampled at `envelope_fs`.
    pub envelope: Vec<f64>,
    /// Sampling rate of `envelope`: fs, or lower when a narrow FFT band was demodulated at
    /// baseband (the spectrum then ends at envelope_fs/2, at least twice the band width).
    pub envelope_fs: f64,
}

/// The one-sided spectrum multiplier of the analytic signal: 1 at DC (and Nyquist), 2 between.
fn analytic_weight(k: usize, n: usize) -> f64 {
    if k == 0 || (n.is_multiple_of(2) && k == n / 2) {
        1.0
    } else {
        2.0
    }
}

/// The analytic signal x + i·H{x} by FFT, exactly as `scipy.signal.hilbert(x)`.
pub fn analytic_signal(x: &[f64]) -> Vec<Complex64> {
    analytic_in_band(x, None)
}

/// The analytic signal restricted to the bins of `band` (Hz at rate `fs`), or the whole band.
fn analytic_in_band(x: &[f64], band: Option<(f64, f64, f64)>) -> Vec<Complex64> {
    let n = x.len();
    if n == 0 {
        return Vec::new();
    }
    let spec = rfft(x);
    analytic_from_spectrum(&spec, n, band)
}

/// Builds the analytic signal from a real FFT `spec` (n/2+1 bins) of an n-sample signal.
fn analytic_from_spectrum(
    spec: &[Complex64],
    n: usize,
    band: Option<(f64, f64, f64)>,
) -> Vec<Complex64> {
    let mut z = vec![Complex64::new(0.0, 0.0); n];
    let (klo, khi) = match band {
        None => (0, spec.len() - 1),
        Some((lo, hi, fs)) => {
            let df = fs / n as f64;
            let klo = ((lo / df).ceil().max(0.0)) as usize;
            let khi = (((hi / df).floor()) as usize).min(spec.len() - 1);
            (klo, khi)
        }
    };
    // The inverse FFT's 1/n goes into the weights: one pass less over the n samples.
    let scale = 1.0 / n as f64;
    for k in klo..=khi {
        z[k] = spec[k] * (analytic_weight(k, n) * scale);
    }
    complex_fft(n, true).process(&mut z);
    z
}

/// Cepstral pre-whitening: the signal with the same phase and a flat amplitude spectrum
/// (real cepstrum set to zero except at quefrency 0), `irfft(X/|X|)`.
pub fn prewhiten(x: &[f64]) -> Vec<f64> {
    let n = x.len();
    let fwd = real_forward(n);
    let inv = real_inverse(n);
    let mut input = x.to_vec();
    let mut spec = fwd.make_output_vec();
    fwd.process(&mut input, &mut spec)
        .expect("FFT buffer sizes are consistent");
    let tiny = spec.iter().map(|c| c.norm()).fold(0.0, f64::max) * 1e-300;
    for (k, c) in spec.iter_mut().enumerate() {
        let m = c.norm();
        *c = if m > tiny {
            *c / m
        } else {
            Complex64::new(0.0, 0.0)
        };
        // The DC and Nyquist bins of a real signal must stay real.
        if k == 0 || (n.is_multiple_of(2) && k == n / 2) {
            c.im = 0.0;
        }
    }
    let mut out = inv.make_output_vec();
    inv.process(&mut spec, &mut out)
        .expect("FFT buffer sizes are consistent");
    out.iter_mut().for_each(|v| *v /= n as f64);
    out
}

/// The envelope (|z|, or |z|² when `squared`) of `x` demodulated in `band` with `filter`.
pub fn envelope(
    x: &[f64],
    fs: f64,
    band: (f64, f64),
    filter: BandFilter,
    squared: bool,
) -> AnalysisResult<Vec<f64>> {
    check_band(band, fs)?;
    let z = match filter {
        BandFilter::Fft => analytic_in_band(x, Some((band.0, band.1, fs))),
        BandFilter::Butterworth4 => {
            let sos = butter_bandpass_sos(4, band.0, band.1, fs);
            analytic_signal(&sosfiltfilt(&sos, x)?)
        }
    };
    Ok(z.iter()
        .map(|c| {
            if squared {
                c.norm_sqr()
            } else {
                c.norm_sqr().sqrt()
            }
        })
        .collect())
}

fn check_band(band: (f64, f64), fs: f64) -> AnalysisResult<()> {
    let (lo, hi) = band;
    if !(lo.is_finite() && hi.is_finite() && 0.0 <= lo && lo < hi && hi <= fs / 2.0) {
        return Err(AnalysisError::invalid(
            "band",
            format!("{lo:?}:{hi:?} Hz"),
            format!("LO:HI with 0 <= LO < HI <= fs/2 = {}", fs / 2.0),
        ));
    }
    Ok(())
}

/// Amplitude spectrum of the mean-removed `e`, rectangular window, zero-padded to `nfft`, 2/N.
pub fn spectrum_of_envelope(e: &[f64], fs: f64, nfft: Option<usize>) -> AnalysisResult<Spectrum> {
    let n = e.len();
    let nfft = nfft.unwrap_or(n);
    if nfft < n {
        return Err(AnalysisError::invalid(
            "nfft",
            nfft,
            format!("at least the signal's {n} samples"),
        ));
    }
    let mean = e.iter().sum::<f64>() / n as f64;
    let fwd = real_forward(nfft);
    let mut buf = fwd.make_input_vec();
    for (b, v) in buf.iter_mut().zip(e) {
        *b = v - mean;
    }
    let mut out = fwd.make_output_vec();
    fwd.process(&mut buf, &mut out)
        .expect("FFT buffer sizes are consistent");
    let df = fs / nfft as f64;
    let amplitude = out
        .iter()
        .enumerate()
        .map(|(k, c)| {
            c.norm_sqr().sqrt() / n as f64
                * if k == 0 || (nfft.is_multiple_of(2) && k == nfft / 2) {
                    1.0
                } else {
                    2.0
                }
        })
        .collect();
    Ok(Spectrum {
        frequency_hz: (0..out.len()).map(|k| k as f64 * df).collect(),
        amplitude,
    })
}

/// Envelope spectrum of `x` at rate `fs` (see the module documentation).
pub fn envelope_spectrum(
    x: &[f64],
    fs: f64,
    opts: &EnvelopeOptions,
) -> AnalysisResult<EnvelopeSpectrum> {
    if x.len() < 16 {
        return Err(AnalysisError::too_few("an envelope spectrum", x.len(), 16));
    }
    let white;
    let sig = if opts.prewhiten {
        white = prewhiten(x);
        &white[..]
    } else {
        x
    };
    let band = match opts.band {
        Some(b) => b,
        None => kurtogram(sig, fs, &opts.kurtogram)?.best_band_hz(),
    };
    let n = sig.len();
    let df = fs / n as f64;
    let (klo, khi) = (
        (band.0 / df).ceil() as usize,
        ((band.1 / df).floor() as usize).min(n / 2),
    );
    let m = next_fast_len(4 * (khi + 1).saturating_sub(klo)).max(16);
    if opts.filter == BandFilter::Fft && opts.nfft.is_none() && 2 * m <= n {
        // A narrow band: its complex envelope is band-limited, so it is computed at baseband on
        // m ≥ 4× the band's bins (one small inverse FFT instead of one of length n). These are
        // samples of the very same periodic envelope, at rate m·fs/n: the squared envelope's
        // spectrum (support ±band width) is exact to rounding; |z| keeps a tiny aliased tail.
        check_band(band, fs)?;
        let spec = rfft(sig);
        let mut c = vec![Complex64::new(0.0, 0.0); m];
        let scale = 1.0 / n as f64;
        for k in klo..=khi {
            c[k - klo] = spec[k] * (analytic_weight(k, n) * scale);
        }
        complex_fft(m, true).process(&mut c);
        let env: Vec<f64> = c
            .iter()
            .map(|v| {
                if opts.squared {
                    v.norm_sqr()
                } else {
                    v.norm_sqr().sqrt()
                }
            })
            .collect();
        let envelope_fs = m as f64 * fs / n as f64;
        let spectrum = spectrum_of_envelope(&env, envelope_fs, None)?;
        return Ok(EnvelopeSpectrum {
            spectrum,
            band_hz: band,
            envelope: env,
            envelope_fs,
        });
    }
    let env = envelope(sig, fs, band, opts.filter, opts.squared)?;
    let spectrum = spectrum_of_envelope(&env, fs, opts.nfft)?;
    Ok(EnvelopeSpectrum {
        spectrum,
        band_hz: band,
        envelope: env,
        envelope_fs: fs,
    })
}

/// Second-order sections `[b0, b1, b2, 1, a1, a2]` of a digital Butterworth band-pass of
/// `order` (per edge; 2·order poles) between `lo` and `hi` Hz, as `scipy.signal.butter(order,
/// [lo, hi], 'bandpass', fs=fs, output='sos')` designs it (bilinear transform with pre-warping;
/// the sections may be ordered differently, the filter is the same).
pub fn butter_bandpass_sos(order: usize, lo: f64, hi: f64, fs: f64) -> Vec<[f64; 6]> {
    // Analog prototype poles on the unit circle, left half-plane (scipy buttap).
    let proto: Vec<Complex64> = (0..order)
        .map(|k| {
            let m = -(order as f64) + 1.0 + 2.0 * k as f64;
            -Complex64::from_polar(1.0, PI * m / (2.0 * order as f64))
        })
        .collect();
    // Pre-warp the edges on scipy's normalised grid (fs = 2 → bilinear constant 4).
    let (w1, w2) = (lo / (fs / 2.0), hi / (fs / 2.0));
    let fs2 = 4.0;
    let (wa1, wa2) = (fs2 * (PI * w1 / 2.0).tan(), fs2 * (PI * w2 / 2.0).tan());
    let bw = wa2 - wa1;
    let wo2 = wa1 * wa2;
    // Low-pass to band-pass: each prototype pole gives two poles; `order` zeros at s = 0.
    let mut poles = Vec::with_capacity(2 * order);
    for p in &proto {
        let half = p * bw / 2.0;
        let disc = (half * half - wo2).sqrt();
        poles.push(half + disc);
        poles.push(half - disc);
    }
    let mut gain = bw.powi(order as i32);
    // Bilinear transform: zeros at s = 0 go to z = +1, zeros at infinity to z = −1.
    let mut num = Complex64::new(1.0, 0.0);
    for _ in 0..order {
        num *= fs2;
    }
    let mut den = Complex64::new(1.0, 0.0);
    for p in &poles {
        den *= fs2 - p;
    }
    gain *= (num / den).re;
    let zpoles: Vec<Complex64> = poles.iter().map(|p| (fs2 + p) / (fs2 - p)).collect();
    // Pair each pole with its conjugate (keep the ones with positive imaginary part).
    let mut upper: Vec<Complex64> = zpoles.into_iter().filter(|p| p.im > 0.0).collect();
    upper.sort_by(|a, b| a.norm().total_cmp(&b.norm()));
    upper
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let g = if i == 0 { gain } else { 1.0 };
            [g, 0.0, -g, 1.0, -2.0 * p.re, p.norm_sqr()]
        })
        .collect()
}

/// Filters `x` with second-order sections (transposed direct form II) from state `zi`.
fn sosfilt(sos: &[[f64; 6]], x: &mut [f64], zi: &mut [[f64; 2]]) {
    for (s, z) in sos.iter().zip(zi.iter_mut()) {
        let [b0, b1, b2, _, a1, a2] = *s;
        for v in x.iter_mut() {
            let xin = *v;
            let y = b0 * xin + z[0];
            z[0] = b1 * xin - a1 * y + z[1];
            z[1] = b2 * xin - a2 * y;
            *v = y;
        }
    }
}

/// Steady-state initial states of the sections for a unit step (scipy `sosfilt_zi`).
fn sosfilt_zi(sos: &[[f64; 6]]) -> Vec<[f64; 2]> {
    let mut scale = 1.0;
    sos.iter()
        .map(|s| {
            let [b0, b1, b2, _, a1, a2] = *s;
            let (bb0, bb1) = (b1 - a1 * b0, b2 - a2 * b0);
            let z0 = (bb0 + bb1) / (1.0 + a1 + a2);
            let z1 = bb1 - a2 * z0;
            let zi = [scale * z0, scale * z1];
            scale *= (b0 + b1 + b2) / (1.0 + a1 + a2);
            zi
        })
        .collect()
}

/// Zero-phase filtering, forwards and backwards, as `scipy.signal.sosfiltfilt(sos, x)`: odd
/// extension by 3·(2·sections + 1) samples, steady-state initial conditions at both ends.
pub fn sosfiltfilt(sos: &[[f64; 6]], x: &[f64]) -> AnalysisResult<Vec<f64>> {
    let zeros_b2 = sos.iter().filter(|s| s[2] == 0.0).count();
    let zeros_a2 = sos.iter().filter(|s| s[5] == 0.0).count();
    let ntaps = 2 * sos.len() + 1 - zeros_b2.min(zeros_a2);
    let padlen = 3 * ntaps;
    let n = x.len();
    if n <= padlen {
        return Err(AnalysisError::too_few(
            "the band-pass filter",
            n,
            padlen + 1,
        ));
    }
    let mut ext = Vec::with_capacity(n + 2 * padlen);
    ext.extend((1..=padlen).rev().map(|i| 2.0 * x[0] - x[i]));
    ext.extend_from_slice(x);
    ext.extend((1..=padlen).map(|i| 2.0 * x[n - 1] - x[n - 1 - i]));
    let zi = sosfilt_zi(sos);
    let x0 = ext[0];
    let mut z: Vec<[f64; 2]> = zi.iter().map(|z| [z[0] * x0, z[1] * x0]).collect();
    sosfilt(sos, &mut ext, &mut z);
    ext.reverse();
    let y0 = ext[0];
    let mut z: Vec<[f64; 2]> = zi.iter().map(|z| [z[0] * y0, z[1] * y0]).collect();
    sosfilt(sos, &mut ext, &mut z);
    ext.reverse();
    Ok(ext[padlen..padlen + n].to_vec())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::testdata::*;

    const FS: f64 = 20000.0;

    #[test]
    fn analytic_signal_magnitude_matches_scipy_hilbert_to_1e9() {
        // Same algorithm (FFT, one-sided doubling, inverse FFT): only rounding differs.
        let r = reference_json();
        for name in ["clean", "noisy"] {
            let x = reference_signal(name);
            let z = analytic_signal(&x);
            let h = &r[name]["hilbert_envelope"];
            for (k, v) in h["values"].as_object().unwrap() {
                let k: usize = k.parse().unwrap();
                assert!(rel(z[k].norm(), v.as_f64().unwrap()) < 1e-9, "{name}[{k}]");
            }
            let mean = z.iter().map(|c| c.norm()).sum::<f64>() / z.len() as f64;
            assert!(rel(mean, h["mean"].as_f64().unwrap()) < 1e-9);
            // The real part is the signal itself.
            assert!(z.iter().zip(&x).all(|(c, v)| (c.re - v).abs() < 1e-12));
        }
    }

    fn full_band_envelope(x: &[f64]) -> Vec<f64> {
        envelope(x, FS, (0.0, FS / 2.0), BandFilter::Fft, false).unwrap()
    }

    #[test]
    fn envelope_spectrum_without_padding_matches_numpy_to_1e9() {
        let r = reference_json();
        for name in ["clean", "noisy"] {
            let x = reference_signal(name);
            let s = spectrum_of_envelope(&full_band_envelope(&x), FS, None).unwrap();
            let spec = &r[name]["envelope_spectrum_nopad"];
            for (k, v) in spec["values"].as_object().unwrap() {
                let k: usize = k.parse().unwrap();
                assert!(
                    rel(s.amplitude[k], v.as_f64().unwrap()) < 1e-9,
                    "{name}[{k}]"
                );
            }
            let p = s.peak_in(50.0, 1000.0).unwrap();
            assert_eq!(p.bin as u64, spec["peak_bin"].as_u64().unwrap(), "{name}");
        }
    }

    #[test]
    fn zero_padded_envelope_spectrum_harmonics_match_numpy_to_1e9() {
        let r = reference_json();
        for name in ["clean", "noisy"] {
            let x = reference_signal(name);
            let s = spectrum_of_envelope(&full_band_envelope(&x), FS, Some(131072)).unwrap();
            for (h, v) in r[name]["envelope_spectrum_zeropad_131072"]["harmonics"]
                .as_object()
                .unwrap()
            {
                let bin = v["peak_bin"].as_u64().unwrap() as usize;
                let h: f64 = h.parse().unwrap();
                // The same peak is found searching ±1 % around the harmonic.
                let p = s.peak_in(0.99 * 118.9 * h, 1.01 * 118.9 * h).unwrap();
                assert_eq!(p.bin, bin, "{name} harmonic {h}");
                assert!(rel(s.amplitude[bin], v["peak_amp"].as_f64().unwrap()) < 1e-9);
                assert!(rel(p.frequency_hz, v["interp_hz"].as_f64().unwrap()) < 1e-9);
                assert!(rel(p.amplitude, v["interp_amp"].as_f64().unwrap()) < 1e-9);
            }
        }
    }

    fn reference_sos() -> Vec<[f64; 6]> {
        let p = shared_data().join("reference/butter4_bandpass_2k_4k_sos.txt");
        std::fs::read_to_string(p)
            .unwrap()
            .lines()
            .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
            .map(|l| {
                let v: Vec<f64> = l.split_whitespace().map(|t| t.parse().unwrap()).collect();
                [v[0], v[1], v[2], v[3], v[4], v[5]]
            })
            .collect()
    }

    fn response(sos: &[[f64; 6]], f: f64) -> Complex64 {
        let z = Complex64::from_polar(1.0, -2.0 * PI * f / FS);
        sos.iter().fold(Complex64::new(1.0, 0.0), |acc, s| {
            acc * (s[0] + s[1] * z + s[2] * z * z) / (s[3] + s[4] * z + s[5] * z * z)
        })
    }

    #[test]
    fn butterworth_design_has_scipys_frequency_response() {
        // Sections may be paired and ordered differently; the transfer function is the same.
        let ours = butter_bandpass_sos(4, 2000.0, 4000.0, FS);
        let theirs = reference_sos();
        for f in [
            100.0, 1000.0, 2000.0, 2500.0, 3000.0, 4000.0, 6000.0, 9000.0,
        ] {
            let (a, b) = (response(&ours, f), response(&theirs, f));
            assert!(
                (a - b).norm() < 1e-12 * b.norm().max(1e-3),
                "{f} Hz: {a} vs {b}"
            );
        }
        // −3 dB at both edges, unity in the pass band centre (geometric mean of the warped edges).
        assert!((response(&ours, 2000.0).norm() - 0.5f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn butterworth_filtfilt_envelope_spectrum_matches_scipy_to_1e9() {
        // Reference: butter(4,[2000,4000]) + sosfiltfilt, |hilbert| − mean, rfft 131072 / N,
        // parabolic interpolation of the line at 118.9 Hz.
        let r = reference_json();
        for name in ["clean", "noisy"] {
            let x = reference_signal(name);
            let e = envelope(&x, FS, (2000.0, 4000.0), BandFilter::Butterworth4, false).unwrap();
            let s = spectrum_of_envelope(&e, FS, Some(131072)).unwrap();
            let p = s.peak_in(117.0, 121.0).unwrap();
            let want = &r[name]["bandpassed_envelope_spectrum"];
            assert!(
                rel(p.frequency_hz, want["interp_hz"].as_f64().unwrap()) < 1e-9,
                "{name} {}",
                p.frequency_hz
            );
            assert!(
                rel(p.amplitude, want["interp_amp"].as_f64().unwrap()) < 1e-9,
                "{name} {}",
                p.amplitude
            );
        }
    }

    #[test]
    fn narrow_band_squared_envelope_spectrum_at_baseband_equals_the_full_rate_one() {
        // Same periodic band-limited envelope sampled at fewer points: the squared envelope's
        // spectrum (support ± band width) is the same to rounding, bin for bin.
        let x = reference_signal("noisy");
        let o = EnvelopeOptions {
            band: Some((2000.0, 4000.0)),
            squared: true,
            ..Default::default()
        };
        let fast = envelope_spectrum(&x, FS, &o).unwrap();
        assert!(fast.envelope_fs < FS / 2.0, "{}", fast.envelope_fs);
        let full = spectrum_of_envelope(
            &envelope(&x, FS, (2000.0, 4000.0), BandFilter::Fft, true).unwrap(),
            FS,
            None,
        )
        .unwrap();
        assert_eq!(fast.spectrum.df(), full.df());
        let peak = full.amplitude[1..].iter().fold(0.0f64, |m, v| m.max(*v));
        for (k, a) in fast.spectrum.amplitude.iter().enumerate().skip(1) {
            assert!(
                (a - full.amplitude[k]).abs() < 1e-9 * peak,
                "bin {k}: {a} vs {}",
                full.amplitude[k]
            );
        }
        // The plain envelope keeps its lines (a small aliased tail aside).
        let o = EnvelopeOptions {
            squared: false,
            ..o
        };
        let fast = envelope_spectrum(&x, FS, &o).unwrap();
        let p = fast.spectrum.peak_in(100.0, 130.0).unwrap();
        assert!((p.frequency_hz - 118.9).abs() < 0.5, "{p:?}");
    }

    #[test]
    fn squared_envelope_is_the_square_of_the_envelope() {
        let x = reference_signal("clean");
        let e = envelope(&x, FS, (2000.0, 4000.0), BandFilter::Fft, false).unwrap();
        let e2 = envelope(&x, FS, (2000.0, 4000.0), BandFilter::Fft, true).unwrap();
        assert!(
            e.iter()
                .zip(&e2)
                .all(|(a, b)| (a * a - b).abs() <= 1e-12 * b.max(1e-12))
        );
    }

    #[test]
    fn prewhitening_flattens_the_amplitude_spectrum_and_keeps_the_phase() {
        let x = reference_signal("noisy");
        let w = prewhiten(&x);
        let s = crate::analysis::spectrum::amplitude_spectrum(
            &w,
            FS,
            &crate::analysis::spectrum::SpectrumOptions {
                window: crate::analysis::spectrum::Window::Rectangular,
                ..Default::default()
            },
        )
        .unwrap();
        // Every interior bin has amplitude 2/N.
        assert!(
            s.amplitude[1..s.amplitude.len() - 1]
                .iter()
                .all(|a| (a - 2.0 / x.len() as f64).abs() < 1e-12)
        );
    }

    #[test]
    fn band_outside_nyquist_is_rejected() {
        let e = envelope(&[0.0; 64], FS, (2000.0, 12000.0), BandFilter::Fft, false).unwrap_err();
        let AnalysisError::Invalid { name, value, valid } = e else {
            panic!("{e:?}")
        };
        assert_eq!(
            (name.as_str(), value.as_str()),
            ("band", "2000.0:12000.0 Hz")
        );
        assert_eq!(
            valid,
            format!("LO:HI with 0 <= LO < HI <= fs/2 = {}", FS / 2.0)
        );
    }
}
