//! Spectral summaries for fitting a rig to a recording (`bearing calibrate`): the one-sided
//! PSD from a Welch amplitude spectrum, a line-robust smoothed envelope of it, resonance peaks
//! with their half-power bandwidths, and 1/3-octave band levels.

use super::spectrum::{SpectrumOptions, Window, amplitude_spectrum};
use super::{AnalysisResult, Spectrum};

/// A one-sided power spectral density (unit²/Hz) on a uniform grid.
#[derive(Debug, Clone)]
pub struct Psd {
    /// Bin frequencies (Hz).
    pub frequency_hz: Vec<f64>,
    /// Density at each bin.
    pub density: Vec<f64>,
}

impl Psd {
    /// Bin spacing (Hz).
    pub fn df(&self) -> f64 {
        self.frequency_hz.get(1).copied().unwrap_or(1.0)
    }
}

/// Welch PSD with Hann segments of `segment` samples (50 % overlap, mean removed): from the
/// amplitude spectrum a (a sinusoid of amplitude A shows as A), PSD = a² N / (3 fs), the
/// Hann window's noise-equivalent bandwidth 1.5 fs/N with a² = 2·PSD·ENBW·(Σw/N)⁻²… folded
/// into one factor.
pub fn welch_psd(x: &[f64], fs: f64, segment: usize) -> AnalysisResult<Psd> {
    let opts = SpectrumOptions {
        window: Window::Hann,
        segment: Some(segment.min(x.len())),
        detrend_mean: true,
        ..SpectrumOptions::default()
    };
    let s = amplitude_spectrum(x, fs, &opts)?;
    let n = segment.min(x.len()) as f64;
    Ok(Psd {
        density: s.amplitude.iter().map(|a| a * a * n / (3.0 * fs)).collect(),
        frequency_hz: s.frequency_hz,
    })
}

/// The PSD smoothed by a running median over ±`rel` of each frequency (at least ±`min_bins`
/// bins): narrow lines (shaft harmonics, fault lines) do not lift the envelope.
pub fn smoothed(psd: &Psd, rel: f64, min_bins: usize) -> Vec<f64> {
    let n = psd.density.len();
    let df = psd.df();
    let mut out = Vec::with_capacity(n);
    let mut window = Vec::new();
    for k in 0..n {
        let half = ((psd.frequency_hz[k] * rel / df) as usize).max(min_bins);
        let (lo, hi) = (k.saturating_sub(half), (k + half + 1).min(n));
        window.clear();
        window.extend_from_slice(&psd.density[lo..hi]);
        window.sort_by(f64::total_cmp);
        out.push(window[window.len() / 2]);
    }
    out
}

/// A resonance of a smoothed PSD: its centre and its half-power band above a floor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Resonance {
    /// Frequency of the maximum (Hz).
    pub frequency_hz: f64,
    /// The density there.
    pub peak: f64,
    /// Where the excess over the floor falls to half on either side (Hz).
    pub half_power_hz: (f64, f64),
}

/// Up to `count` resonances of the smoothed density `s` (on `psd`'s grid) in [lo, hi] Hz, the
/// strongest excess over `floor` first, each at least a factor `separation` in frequency
/// from the others.
pub fn resonances(
    psd: &Psd,
    s: &[f64],
    floor: f64,
    (lo, hi): (f64, f64),
    count: usize,
    separation: f64,
) -> Vec<Resonance> {
    let f = &psd.frequency_hz;
    let mut maxima: Vec<usize> = (1..s.len().saturating_sub(1))
        .filter(|&k| {
            f[k] >= lo && f[k] <= hi && s[k] > floor && s[k] >= s[k - 1] && s[k] > s[k + 1]
        })
        .collect();
    maxima.sort_by(|&a, &b| s[b].total_cmp(&s[a]));
    let mut out: Vec<Resonance> = Vec::new();
    for k in maxima {
        if out.len() == count {
            break;
        }
        if out
            .iter()
            .any(|r| (f[k] / r.frequency_hz).max(r.frequency_hz / f[k]) < separation)
        {
            continue;
        }
        let half = floor + 0.5 * (s[k] - floor);
        let mut a = k;
        while a > 0 && s[a] > half {
            a -= 1;
        }
        let mut b = k;
        while b + 1 < s.len() && s[b] > half {
            b += 1;
        }
        out.push(Resonance {
            frequency_hz: f[k],
            peak: s[k],
            half_power_hz: (f[a], f[b]),
        });
    }
    out
}

/// 1/3-octave band centres (Hz), 1000·2^(n/3), whose bands lie within [lo, hi].
pub fn third_octave_centres(lo: f64, hi: f64) -> Vec<f64> {
    let edge = 2f64.powf(1.0 / 6.0);
    (-40..=40)
        .map(|n| 1000.0 * 2f64.powf(f64::from(n) / 3.0))
        .filter(|&c| c / edge >= lo && c * edge <= hi)
        .collect()
}

/// The level (dB re 1 unit²) of the PSD's power in each 1/3-octave band around `centres`.
pub fn band_levels_db(psd: &Psd, centres: &[f64]) -> Vec<f64> {
    let edge = 2f64.powf(1.0 / 6.0);
    let df = psd.df();
    centres
        .iter()
        .map(|&c| {
            let power: f64 = psd
                .frequency_hz
                .iter()
                .zip(&psd.density)
                .filter(|(f, _)| **f >= c / edge && **f < c * edge)
                .map(|(_, d)| d * df)
                .sum();
            10.0 * power.max(1e-300).log10()
        })
        .collect()
}

/// The amplitude of a line near `f_hz` (within ±`rel`) above the local floor of an amplitude
/// spectrum: the peak with the median of the neighbourhood (±5 `rel`, the line excluded)
/// subtracted in power.
pub fn line_amplitude(s: &Spectrum, f_hz: f64, rel: f64) -> f64 {
    let Some(peak) = s.peak_in(f_hz * (1.0 - rel), f_hz * (1.0 + rel)) else {
        return 0.0;
    };
    let mut around: Vec<f64> = s
        .frequency_hz
        .iter()
        .zip(&s.amplitude)
        .filter(|(f, _)| {
            let d = (**f - f_hz).abs();
            d > rel * f_hz && d < 5.0 * rel * f_hz
        })
        .map(|(_, a)| *a)
        .collect();
    around.sort_by(f64::total_cmp);
    let floor = around.get(around.len() / 2).copied().unwrap_or(0.0);
    (peak.amplitude.powi(2) - floor * floor).max(0.0).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_welch_psd_of_white_noise_integrates_to_its_variance() {
        let x = crate::analysis::testdata::gaussian_noise(1 << 16, 3);
        let fs = 1000.0;
        let p = welch_psd(&x, fs, 1024).unwrap();
        let total: f64 = p.density.iter().sum::<f64>() * p.df();
        let var = x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64;
        assert!((total / var - 1.0).abs() < 0.05, "{total} vs {var}");
    }

    #[test]
    fn a_third_octave_band_of_white_noise_holds_its_share_of_the_power() {
        let p = Psd {
            frequency_hz: (0..10_000).map(f64::from).collect(),
            density: vec![1e-3; 10_000],
        };
        let levels = band_levels_db(&p, &[1000.0]);
        // the 1 kHz band is 2^(1/6) − 2^(−1/6) = 0.2316 of its centre wide: 231.6 Hz × 1e-3
        assert!((levels[0] - 10.0 * (0.2316f64 * 1000.0 * 1e-3).log10()).abs() < 0.05);
    }
}
