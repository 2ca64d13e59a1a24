//! The fast kurtogram (J. Antoni, "Fast computation of the kurtogram for the detection of
//! transient faults", MSSP 21, 2007): spectral kurtosis over Antoni's 1/3-binary tree of bands.
//!
//! Level k (k = 0, 1, 2, …) splits [0, fs/2] into 2^k equal bands; the intermediate levels
//! k + 0.6 (k ≥ 1) into 3·2^(k−1). In each band the complex envelope c is formed from the FFT bins
//! of the band (an ideal band-pass shifted to baseband and decimated: one inverse FFT of the
//! band's own length, so a level costs about one FFT of the signal), and its kurtosis
//! K = ⟨|c − c̄|⁴⟩ / ⟨|c − c̄|²⟩² − 2 (zero for Gaussian noise, positive for repetitive impulses)
//! is the value of the map. The band of largest K is the demodulation band.

use super::{AnalysisError, AnalysisResult, complex_fft, rfft};
use rustfft::num_complex::Complex64;

/// Options of [`kurtogram`].
#[derive(Debug, Clone)]
pub struct KurtogramOptions {
    /// Deepest binary level (bands of fs/2^(level+1)).
    pub max_level: usize,
    /// Bands narrower than this are not considered (a demodulation band must be wider than
    /// the highest modulation frequency of interest, or the fault lines are filtered away).
    pub min_bandwidth_hz: f64,
}

impl Default for KurtogramOptions {
    fn default() -> Self {
        KurtogramOptions {
            max_level: 6,
            min_bandwidth_hz: 0.0,
        }
    }
}

/// One band of the kurtogram.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KurtogramBand {
    /// Antoni's level: 0, 1, 1.6, 2, 2.6, …
    pub level: f64,
    /// The band's lower edge (Hz).
    pub lo_hz: f64,
    /// The band's upper edge (Hz).
    pub hi_hz: f64,
    /// K of the band's complex envelope: 0 for Gaussian noise, positive for impulses.
    pub kurtosis: f64,
}

/// The whole map, level by level, and the best band.
#[derive(Debug, Clone)]
pub struct Kurtogram {
    /// Levels in increasing order; each a list of bands from low to high frequency.
    pub levels: Vec<Vec<KurtogramBand>>,
    /// The band of largest K: the demodulation band.
    pub best: KurtogramBand,
}

impl Kurtogram {
    /// The best band's edges (Hz).
    pub fn best_band_hz(&self) -> (f64, f64) {
        (self.best.lo_hz, self.best.hi_hz)
    }
}

/// Computes the fast kurtogram of `x` sampled at `fs`.
pub fn kurtogram(x: &[f64], fs: f64, opts: &KurtogramOptions) -> AnalysisResult<Kurtogram> {
    kurtogram_trimmed(x, fs, opts, 0.0)
}

/// The fast kurtogram with the first and last `edge_fraction` of every band's complex envelope
/// left out of its kurtosis. The band filter is ideal in the FFT, which treats the record as
/// periodic: the jump from the last sample to the first rings in every band as one "impulse"
/// at the record edges, and in a band that holds almost no energy that impulse alone makes a
/// large kurtosis. Trimming the edges (after tapering the record) leaves only what repeats.
pub fn kurtogram_trimmed(
    x: &[f64],
    fs: f64,
    opts: &KurtogramOptions,
    edge_fraction: f64,
) -> AnalysisResult<Kurtogram> {
    let n = x.len();
    if n < 64 {
        return Err(AnalysisError::too_few("a kurtogram", n, 64));
    }
    let spec = rfft(x);
    let df = fs / n as f64;
    let nyq = fs / 2.0;

    // Band counts per level: 1, 2, 3, 4, 6, 8, 12, …
    let mut layout: Vec<(f64, usize)> = vec![(0.0, 1)];
    for k in 1..=opts.max_level {
        layout.push((k as f64, 1 << k));
        if k < opts.max_level {
            layout.push((k as f64 + 0.6, 3 << (k - 1)));
        }
    }
    let mut levels = Vec::new();
    let mut best: Option<KurtogramBand> = None;
    for (level, count) in layout {
        let width = nyq / count as f64;
        if width < opts.min_bandwidth_hz && level > 0.0 {
            break;
        }
        // A band needs a few bins to have an envelope worth a kurtosis.
        if width / df < 8.0 {
            break;
        }
        let mut bands = Vec::with_capacity(count);
        for b in 0..count {
            let (lo, hi) = (b as f64 * width, (b + 1) as f64 * width);
            let klo = (lo / df).ceil() as usize;
            let khi = ((hi / df).ceil() as usize).min(spec.len());
            let m = khi.saturating_sub(klo);
            let mut c: Vec<Complex64> = spec[klo..khi].to_vec();
            if m == 0 {
                continue;
            }
            complex_fft(m, true).process(&mut c);
            let trim = ((edge_fraction.clamp(0.0, 0.25) * m as f64) as usize).min(m / 4);
            let kurt = complex_kurtosis(&c[trim..m - trim]);
            let band = KurtogramBand {
                level,
                lo_hz: lo,
                hi_hz: hi,
                kurtosis: kurt,
            };
            if best.is_none_or(|bb| kurt > bb.kurtosis) {
                best = Some(band);
            }
            bands.push(band);
        }
        levels.push(bands);
    }
    let best =
        best.ok_or_else(|| AnalysisError::Failed("no kurtogram band fits the signal".into()))?;
    Ok(Kurtogram { levels, best })
}

/// Kurtosis of a complex signal, ⟨|c − c̄|⁴⟩/⟨|c − c̄|²⟩² − 2 (0 for circular Gaussian noise).
pub fn complex_kurtosis(c: &[Complex64]) -> f64 {
    let n = c.len() as f64;
    let mean = c.iter().sum::<Complex64>() / n;
    let (mut m2, mut m4) = (0.0, 0.0);
    for v in c {
        let p = (v - mean).norm_sqr();
        m2 += p;
        m4 += p * p;
    }
    m2 /= n;
    m4 /= n;
    if m2 > 0.0 { m4 / (m2 * m2) - 2.0 } else { 0.0 }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::testdata::gaussian_noise as noise;
    use std::f64::consts::PI;

    #[test]
    fn kurtogram_finds_the_band_of_repetitive_impulses_in_noise() {
        // Impulses every 10 ms ringing at 3.3 kHz, buried in white noise: the best band must
        // contain 3.3 kHz, and noise alone gives kurtosis near 0 elsewhere.
        let fs = 20000.0;
        let n = 40000;
        let mut x = noise(n, 7);
        for k in 0..200 {
            let t0 = k as f64 * 0.01 + 0.003;
            for (i, v) in x.iter_mut().enumerate() {
                let t = i as f64 / fs - t0;
                if (0.0..0.01).contains(&t) {
                    *v +=
                        4.0 * (-2.0 * PI * 3300.0 * 0.05 * t).exp() * (2.0 * PI * 3300.0 * t).sin();
                }
            }
        }
        let k = kurtogram(&x, fs, &KurtogramOptions::default()).unwrap();
        assert!(
            k.best.lo_hz <= 3300.0 && 3300.0 <= k.best.hi_hz,
            "{:?}",
            k.best
        );
        assert!(k.best.kurtosis > 1.0, "{:?}", k.best);
    }

    #[test]
    fn gaussian_noise_has_spectral_kurtosis_near_zero() {
        // Estimator spread for M samples is about sqrt(4/M) (circular Gaussian): with M ≥ 600 per
        // band at level 4, |K| < 0.5 everywhere.
        let x = noise(20000, 3);
        let k = kurtogram(
            &x,
            10000.0,
            &KurtogramOptions {
                max_level: 4,
                ..Default::default()
            },
        )
        .unwrap();
        for level in &k.levels[1..] {
            for b in level {
                assert!(b.kurtosis.abs() < 0.5, "{b:?}");
            }
        }
    }

    #[test]
    fn band_layout_is_antonis_one_third_binary_tree() {
        let x = noise(4096, 1);
        let k = kurtogram(
            &x,
            1000.0,
            &KurtogramOptions {
                max_level: 3,
                ..Default::default()
            },
        )
        .unwrap();
        let counts: Vec<(f64, usize)> = k.levels.iter().map(|l| (l[0].level, l.len())).collect();
        assert_eq!(
            counts,
            vec![(0.0, 1), (1.0, 2), (1.6, 3), (2.0, 4), (2.6, 6), (3.0, 8)]
        );
    }

    #[test]
    fn min_bandwidth_stops_the_tree() {
        let x = noise(4096, 1);
        let k = kurtogram(
            &x,
            1000.0,
            &KurtogramOptions {
                max_level: 6,
                min_bandwidth_hz: 100.0,
            },
        )
        .unwrap();
        assert!(
            k.levels
                .iter()
                .flatten()
                .all(|b| b.hi_hz - b.lo_hz >= 100.0)
        );
    }
}
