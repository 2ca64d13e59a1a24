//! Time-domain severity indicators and band energies.

use super::Spectrum;
use serde::Serialize;

/// Indicators of a signal (NumPy definitions: RMS = √⟨x²⟩ of the raw signal, moments about
/// the mean).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Indicators {
    /// ⟨x⟩.
    pub mean: f64,
    /// √⟨x²⟩ (raw signal; accelerometer signals have zero mean, so this is the AC level).
    pub rms: f64,
    /// max |x|.
    pub peak: f64,
    /// max x − min x.
    pub peak_to_peak: f64,
    /// peak / RMS of the raw signal (x including its mean).
    pub crest_factor: f64,
    /// Pearson kurtosis ⟨(x − x̄)⁴⟩ / σ⁴ (3 for Gaussian noise).
    pub kurtosis: f64,
    /// ⟨(x − x̄)³⟩ / σ³.
    pub skewness: f64,
}

/// Computes [`Indicators`].
pub fn indicators(x: &[f64]) -> Indicators {
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    let (mut m2, mut m3, mut m4, mut sq) = (0.0, 0.0, 0.0, 0.0);
    let (mut lo, mut hi, mut peak) = (f64::INFINITY, f64::NEG_INFINITY, 0.0f64);
    for &v in x {
        let d = v - mean;
        let d2 = d * d;
        m2 += d2;
        m3 += d2 * d;
        m4 += d2 * d2;
        sq += v * v;
        lo = lo.min(v);
        hi = hi.max(v);
        peak = peak.max(v.abs());
    }
    let (m2, m3, m4) = (m2 / n, m3 / n, m4 / n);
    let raw_rms = (sq / n).sqrt();
    Indicators {
        mean,
        rms: raw_rms,
        peak,
        peak_to_peak: hi - lo,
        crest_factor: if raw_rms > 0.0 { peak / raw_rms } else { 0.0 },
        kurtosis: if m2 > 0.0 { m4 / (m2 * m2) } else { 0.0 },
        skewness: if m2 > 0.0 { m3 / m2.powf(1.5) } else { 0.0 },
    }
}

/// Energy of an amplitude spectrum in [lo, hi) Hz as a mean square: Σ a²/2 (a sinusoid of
/// amplitude A contributes A²/2, its mean square), DC counted as a².
pub fn band_energy(s: &Spectrum, lo_hz: f64, hi_hz: f64) -> f64 {
    s.frequency_hz
        .iter()
        .zip(&s.amplitude)
        .filter(|(f, _)| **f >= lo_hz && **f < hi_hz)
        .map(|(f, a)| if *f == 0.0 { a * a } else { a * a / 2.0 })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::testdata::*;

    #[test]
    fn indicators_match_numpy_on_the_reference_signals() {
        // Same formulas as NumPy; sums of 10⁴ terms agree to ≈1e-14 relative.
        let r = reference_json();
        for name in ["clean", "noisy"] {
            let x = reference_signal(name);
            let t = &r[name]["time_indicators"];
            let i = indicators(&x);
            assert!(rel(i.rms, t["rms"].as_f64().unwrap()) < 1e-12, "{name} rms");
            assert!(rel(i.mean, t["mean"].as_f64().unwrap()) < 1e-12);
            assert!(rel(i.peak, t["peak_abs"].as_f64().unwrap()) < 1e-15);
            assert!(rel(i.peak_to_peak, t["peak_to_peak"].as_f64().unwrap()) < 1e-15);
            assert!(rel(i.crest_factor, t["crest_factor"].as_f64().unwrap()) < 1e-12);
            assert!(
                rel(i.kurtosis, t["kurtosis_pearson"].as_f64().unwrap()) < 1e-12,
                "{name} kurtosis"
            );
            assert!(rel(i.skewness, t["skewness"].as_f64().unwrap()) < 1e-12);
        }
    }

    #[test]
    fn band_energy_of_a_sinusoid_is_its_mean_square() {
        let s = Spectrum {
            frequency_hz: vec![0.0, 1.0, 2.0, 3.0],
            amplitude: vec![0.0, 0.0, 2.0, 0.0],
        };
        assert_eq!(band_energy(&s, 1.5, 2.5), 2.0);
        assert_eq!(band_energy(&s, 2.5, 4.0), 0.0);
    }
}
