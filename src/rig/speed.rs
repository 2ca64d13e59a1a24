//! Shaft-speed fluctuation: a slow, smooth relative deviation δ(t) of the shaft speed from the
//! host's `shaft.speed`, a sum of three sinusoids with seeded phases at frequencies up to
//! `rig.speed.fluctuation_frequency` (drive speed ripple, load variation, belt slip).

use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// The fluctuation's components relative to its highest frequency (not harmonically related,
/// so the sum does not repeat within a run).
const RATIOS: [f64; 3] = [1.0, 0.618_034, 0.381_966];

/// δ(t) = Σ a sin(2π f_i t + φ_i), with equal amplitudes a = rms·√(2/3) (so RMS(δ) = rms).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SpeedFluctuation {
    amplitude: f64,
    frequency_hz: [f64; 3],
    phase: [f64; 3],
}

impl SpeedFluctuation {
    /// `rms` relative, highest frequency `f_hz`, phases uniform in [0, 2π).
    pub fn new(rms: f64, f_hz: f64, phase: [f64; 3]) -> SpeedFluctuation {
        SpeedFluctuation {
            amplitude: rms * (2.0f64 / 3.0).sqrt(),
            frequency_hz: RATIOS.map(|r| r * f_hz),
            phase,
        }
    }

    /// Whether the speed fluctuates.
    pub fn is_on(&self) -> bool {
        self.amplitude > 0.0
    }

    /// The factor 1 + δ(t) on the shaft speed at `t` (s, from the start of the run); exactly 1
    /// when off.
    pub fn factor(&self, t: f64) -> f64 {
        if !self.is_on() {
            return 1.0;
        }
        let d: f64 = (0..3)
            .map(|i| (TAU * self.frequency_hz[i] * t + self.phase[i]).sin())
            .sum();
        1.0 + self.amplitude * d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_relative_deviation_has_the_stated_rms_and_stays_within_its_peak() {
        let f = SpeedFluctuation::new(0.01, 2.0, [0.1, 2.0, 4.0]);
        let n = 200_000;
        let dt = 1e-3;
        let (mut sum2, mut peak) = (0.0f64, 0.0f64);
        for i in 0..n {
            let d = f.factor(i as f64 * dt) - 1.0;
            sum2 += d * d;
            peak = peak.max(d.abs());
        }
        let rms = (sum2 / n as f64).sqrt();
        // 200 s holds ≥ 150 periods of the slowest component: the cross terms average out to ≈ 1 %
        assert!((rms / 0.01 - 1.0).abs() < 0.03, "{rms}");
        assert!(peak <= 3.0 * 0.01 * (2.0f64 / 3.0).sqrt() + 1e-12);
        assert_eq!(SpeedFluctuation::new(0.0, 2.0, [0.0; 3]).factor(3.0), 1.0);
    }
}
