//! Windowed, amplitude-correct one-sided spectra.
//!
//! Scaling: a sinusoid of amplitude A on a bin shows as A. With window w and N samples,
//! `a[k] = 2|X[k]| / Σw` for 0 < k < N/2, and `|X[k]| / Σw` at DC and Nyquist (for a
//! rectangular window: `2|rfft(x)|/N`, NumPy's usual amplitude spectrum). Zero-padding to `nfft`
//! refines the grid without changing the scaling (the divisor stays Σw over the real samples).
//! Welch averaging (`segment`) averages power over segments and takes the square root, which keeps
//! a steady sinusoid's amplitude.

use super::{AnalysisError, AnalysisResult, Spectrum};
use std::f64::consts::PI;

/// Spectral windows (periodic, "DFT-even", as SciPy's `get_window` builds them for spectra).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Window {
    /// Hann (raised cosine): the default.
    #[default]
    Hann,
    /// Hamming (0.54 − 0.46 cos).
    Hamming,
    /// No window (boxcar).
    Rectangular,
    /// Flat-top (SciPy's coefficients): best amplitude accuracy between bins.
    Flattop,
}

impl Window {
    /// The window a `--window` name means (`hann`/`hanning`, `hamming`,
    /// `rect`/`rectangular`/`boxcar`/`none`, `flattop`; any case).
    pub fn parse(s: &str) -> AnalysisResult<Window> {
        match s.to_ascii_lowercase().as_str() {
            "hann" | "hanning" => Ok(Window::Hann),
            "hamming" => Ok(Window::Hamming),
            "rect" | "rectangular" | "boxcar" | "none" => Ok(Window::Rectangular),
            "flattop" => Ok(Window::Flattop),
            _ => Err(AnalysisError::Unknown {
                what: "window",
                given: s.to_string(),
                known: "hann, hamming, rect, flattop",
            }),
        }
    }

    /// The `n` window samples.
    pub fn samples(self, n: usize) -> Vec<f64> {
        let cos_sum = |a: &[f64]| -> Vec<f64> {
            (0..n)
                .map(|i| {
                    let x = 2.0 * PI * i as f64 / n as f64;
                    a.iter()
                        .enumerate()
                        .map(|(k, ak)| if k % 2 == 0 { *ak } else { -ak } * (k as f64 * x).cos())
                        .sum()
                })
                .collect()
        };
        match self {
            Window::Rectangular => vec![1.0; n],
            Window::Hann => cos_sum(&[0.5, 0.5]),
            Window::Hamming => cos_sum(&[0.54, 0.46]),
            Window::Flattop => cos_sum(&[
                0.21557895,
                0.41663158,
                0.277263158,
                0.083578947,
                0.006947368,
            ]),
        }
    }
}

/// Options of [`amplitude_spectrum`].
#[derive(Debug, Clone, Default)]
pub struct SpectrumOptions {
    /// The window applied to each segment.
    pub window: Window,
    /// Zero-pad each (segment's) FFT to this length (≥ the segment length).
    pub nfft: Option<usize>,
    /// Welch averaging: segment length in samples (`None`: one segment, the whole signal).
    pub segment: Option<usize>,
    /// Welch overlap as a fraction of the segment in [0, 1) (default 0.5).
    pub overlap: Option<f64>,
    /// Subtract each segment's mean before windowing.
    pub detrend_mean: bool,
}

/// The amplitude spectrum of `x` sampled at `fs` (see the module documentation for the scaling).
pub fn amplitude_spectrum(x: &[f64], fs: f64, opts: &SpectrumOptions) -> AnalysisResult<Spectrum> {
    let seg = opts.segment.unwrap_or(x.len());
    if seg < 2 || seg > x.len() {
        return Err(AnalysisError::too_few(
            format!("a spectrum segment of {seg} samples"),
            x.len(),
            seg,
        ));
    }
    let nfft = opts.nfft.unwrap_or(seg);
    if nfft < seg {
        return Err(AnalysisError::invalid(
            "nfft",
            nfft,
            format!("at least the segment's {seg} samples"),
        ));
    }
    super::limits::check_fft_len("the spectrum (--nfft)", nfft)?;
    let overlap = opts.overlap.unwrap_or(0.5);
    if !(0.0..1.0).contains(&overlap) {
        return Err(AnalysisError::invalid("overlap", overlap, "in [0, 1)"));
    }
    let hop = if seg == x.len() {
        seg
    } else {
        (((1.0 - overlap) * seg as f64).round() as usize).max(1)
    };
    let w = opts.window.samples(seg);
    let wsum: f64 = w.iter().sum();
    let fft = super::real_forward(nfft);
    let mut buf = fft.make_input_vec();
    let mut out = fft.make_output_vec();
    let nbins = nfft / 2 + 1;
    let mut power = vec![0.0; nbins];
    let mut count = 0usize;
    let mut start = 0;
    while start + seg <= x.len() {
        let s = &x[start..start + seg];
        let mean = if opts.detrend_mean {
            s.iter().sum::<f64>() / seg as f64
        } else {
            0.0
        };
        for i in 0..seg {
            buf[i] = (s[i] - mean) * w[i];
        }
        buf[seg..].iter_mut().for_each(|v| *v = 0.0);
        fft.process(&mut buf, &mut out)
            .map_err(|e| AnalysisError::Failed(format!("FFT failed: {e}")))?;
        for (p, c) in power.iter_mut().zip(&out) {
            *p += c.norm_sqr();
        }
        count += 1;
        start += hop;
    }
    let amplitude = power
        .iter()
        .enumerate()
        .map(|(k, p)| {
            let edge = k == 0 || (nfft.is_multiple_of(2) && k == nfft / 2);
            (p / count as f64).sqrt() / wsum * if edge { 1.0 } else { 2.0 }
        })
        .collect();
    let df = fs / nfft as f64;
    Ok(Spectrum {
        frequency_hz: (0..nbins).map(|k| k as f64 * df).collect(),
        amplitude,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::testdata::*;

    #[test]
    fn rectangular_spectrum_matches_numpy_to_1e9() {
        // Same FFT, same scaling: only rounding (≈1e-15 relative on strong bins) separates them;
        // 1e-9 leaves room for weak bins whose value is a cancellation of larger terms.
        let r = reference_json();
        for name in ["clean", "noisy"] {
            let x = reference_signal(name);
            let s = amplitude_spectrum(
                &x,
                20000.0,
                &SpectrumOptions {
                    window: Window::Rectangular,
                    ..Default::default()
                },
            )
            .unwrap();
            let spec = &r[name]["amp_spectrum"];
            assert_eq!(s.df(), 2.0);
            for (k, v) in spec["values"].as_object().unwrap() {
                let k: usize = k.parse().unwrap();
                let want = v.as_f64().unwrap();
                assert!(
                    rel(s.amplitude[k], want) < 1e-9,
                    "{name} bin {k}: {} vs {want}",
                    s.amplitude[k]
                );
            }
            let peak = s.peak_in(100.0, 9000.0).unwrap();
            assert_eq!(peak.bin as u64, spec["peak_bin"].as_u64().unwrap());
            assert!(rel(s.amplitude[peak.bin], spec["peak_amp"].as_f64().unwrap()) < 1e-9);
        }
    }

    #[test]
    fn hann_spectrum_gives_the_amplitude_of_an_on_bin_sinusoid() {
        // Amplitude-correct scaling: a 3 V sine at 100 Hz reads 3 V on its bin, for any window.
        let fs = 1000.0;
        let x: Vec<f64> = (0..1000)
            .map(|i| 3.0 * (2.0 * PI * 100.0 * i as f64 / fs).sin())
            .collect();
        for w in [
            Window::Hann,
            Window::Hamming,
            Window::Rectangular,
            Window::Flattop,
        ] {
            let s = amplitude_spectrum(
                &x,
                fs,
                &SpectrumOptions {
                    window: w,
                    ..Default::default()
                },
            )
            .unwrap();
            assert!(
                (s.amplitude[100] - 3.0).abs() < 1e-9,
                "{w:?}: {}",
                s.amplitude[100]
            );
        }
    }

    #[test]
    fn welch_average_keeps_a_steady_sinusoid_amplitude() {
        let fs = 1024.0;
        let x: Vec<f64> = (0..8192)
            .map(|i| 2.0 * (2.0 * PI * 64.0 * i as f64 / fs).cos())
            .collect();
        let o = SpectrumOptions {
            segment: Some(1024),
            ..Default::default()
        };
        let s = amplitude_spectrum(&x, fs, &o).unwrap();
        assert_eq!(s.df(), 1.0);
        assert!((s.amplitude[64] - 2.0).abs() < 1e-9, "{}", s.amplitude[64]);
    }

    #[test]
    fn hann_window_is_periodic_like_scipy() {
        // scipy.signal.get_window('hann', 4) = [0, 0.5, 1, 0.5].
        let w = Window::Hann.samples(4);
        for (a, b) in w.iter().zip([0.0, 0.5, 1.0, 0.5]) {
            assert!((a - b).abs() < 1e-15);
        }
    }
}
