//! Shaft-synchronous forces on the housing (unbalance 1×, misalignment 2×, looseness k×),
//! phase-locked to the integrated shaft angle and averaged exactly over a communication step.

use super::params::RigParams;
use serde::{Deserialize, Serialize};

/// The number of harmonics of the looseness series.
pub const LOOSENESS_HARMONICS: usize = 8;

/// The forces' constants: amplitudes and the seeded phases of the 2× and looseness terms.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ShaftForces {
    /// m_u e (kg·m).
    pub unbalance_kg_m: f64,
    /// 2× amplitude (N) and phase (rad).
    pub misalignment: (f64, f64),
    /// k× amplitudes (N) and phases (rad) along the load direction (y), k = 1, 2, ….
    pub looseness: [(f64, f64); LOOSENESS_HARMONICS],
}

/// The mean of cos(θ0 + φ + ωτ) over τ in [0, h], with Δ = ωh: cos(θ0 + φ + Δ/2)·sinc(Δ/2); and
/// the same for sin.
#[inline]
fn mean_cos_sin(theta0: f64, delta: f64) -> (f64, f64) {
    let half = 0.5 * delta;
    let sinc = if half.abs() < 1e-8 {
        1.0
    } else {
        half.sin() / half
    };
    let (s, c) = (theta0 + half).sin_cos();
    (c * sinc, s * sinc)
}

impl ShaftForces {
    /// From the parameters, with the phases `phases` (uniform in [0, 2π): one for the 2×
    /// term, then one per looseness harmonic).
    pub fn new(p: &RigParams, phases: &[f64; LOOSENESS_HARMONICS + 1]) -> ShaftForces {
        let mut looseness = [(0.0, 0.0); LOOSENESS_HARMONICS];
        let mut amp = p.looseness_n;
        for (k, l) in looseness.iter_mut().enumerate() {
            *l = (amp, phases[k + 1]);
            amp *= p.looseness_decay;
        }
        ShaftForces {
            unbalance_kg_m: p.unbalance_kg_m,
            misalignment: (p.misalignment_n, phases[0]),
            looseness,
        }
    }

    /// Whether any force is on.
    pub fn is_on(&self) -> bool {
        self.unbalance_kg_m > 0.0 || self.misalignment.0 > 0.0 || self.looseness[0].0 > 0.0
    }

    /// The forces' mean (x, y) over a step that starts at shaft angle `theta0` (rad) and lasts
    /// `h` seconds at speed `omega` (rad/s).
    pub fn step_mean(&self, theta0: f64, omega: f64, h: f64) -> (f64, f64) {
        let delta = omega * h;
        let mut f = (0.0, 0.0);
        if self.unbalance_kg_m > 0.0 {
            let (c, s) = mean_cos_sin(theta0, delta);
            let amp = self.unbalance_kg_m * omega * omega;
            f.0 += amp * c;
            f.1 += amp * s;
        }
        let (a2, p2) = self.misalignment;
        if a2 > 0.0 {
            let (c, s) = mean_cos_sin(2.0 * theta0 + p2, 2.0 * delta);
            f.0 += a2 * c;
            f.1 += a2 * s;
        }
        for (k, &(a, p)) in self.looseness.iter().enumerate() {
            if a > 0.0 {
                let k = (k + 1) as f64;
                f.1 += a * mean_cos_sin(k * theta0 + p, k * delta).0;
            }
        }
        f
    }

    /// The amplitude (N) of the force along y at the `order`-th shaft harmonic: what the
    /// sensor's line at `order` × shaft speed is the transfer path's response to.
    pub fn y_amplitude(&self, order: usize, omega: f64) -> f64 {
        let mut re = 0.0;
        let mut im = 0.0;
        let mut add = |a: f64, p: f64, sin: bool| {
            // a cos(kθ + p) or a sin(kθ + p) as a phasor of cos(kθ)
            let q = if sin {
                p - std::f64::consts::FRAC_PI_2
            } else {
                p
            };
            re += a * q.cos();
            im += a * q.sin();
        };
        if order == 1 {
            add(self.unbalance_kg_m * omega * omega, 0.0, true);
        }
        if order == 2 {
            add(self.misalignment.0, self.misalignment.1, true);
        }
        if let Some(&(a, p)) = self.looseness.get(order.wrapping_sub(1)) {
            add(a, p, false);
        }
        re.hypot(im)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_step_mean_is_the_exact_mean_of_the_rotating_force() {
        let p = RigParams {
            unbalance_kg_m: 1e-4,
            misalignment_n: 3.0,
            looseness_n: 2.0,
            ..RigParams::default()
        };
        let phases = [0.3, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 0.5, 1.5];
        let forces = ShaftForces::new(&p, &phases);
        let (theta0, omega, h) = (1.234, 2.0 * std::f64::consts::PI * 30.0, 1e-3);
        // midpoint rule on 20000 sub-steps of the instantaneous force
        let n = 20000;
        let mut sum = (0.0, 0.0);
        for i in 0..n {
            let th = theta0 + omega * h * (i as f64 + 0.5) / n as f64;
            let u = 1e-4 * omega * omega;
            sum.0 += u * th.cos() + 3.0 * (2.0 * th + 0.3).cos();
            sum.1 += u * th.sin() + 3.0 * (2.0 * th + 0.3).sin();
            let mut a = 2.0;
            for k in 1..=LOOSENESS_HARMONICS {
                sum.1 += a * (k as f64 * th + phases[k]).cos();
                a *= 0.5;
            }
        }
        let m = forces.step_mean(theta0, omega, h);
        assert!((m.0 - sum.0 / n as f64).abs() < 1e-7, "{m:?} {sum:?}");
        assert!((m.1 - sum.1 / n as f64).abs() < 1e-7, "{m:?} {sum:?}");
    }
}
