//! Ball-spall kinematics: a ball's spin axis wanders, so a spall on it meets the races only
//! while its track passes within the contact (Harris & Kotzalas; the "irregular, weak 2×BSF"
//! of measured ball faults, e.g. Smith & Randall 2015 on the CWRU data). The angle ψ between
//! the spall and the plane of the contact track performs a random walk, one step per pass of
//! the spall by a race; the spall strikes when ψ is within `strike_halfangle` of 0 or π.

use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::f64::consts::{PI, TAU};

/// The spin-axis angle's walk and the decision for the current pass.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BallWander {
    /// RMS step of ψ per pass (rad).
    step_rad: f64,
    /// The strike half-angle (rad).
    halfangle_rad: f64,
    /// ψ at pass `pass` (rad, wrapped to [−π, π)).
    psi: f64,
    /// The pass ψ holds for: ⌊spin angle / π⌉ (even: the inner race, odd: the outer).
    pass: i64,
    rng: ChaCha8Rng,
    /// The last pass counted.
    counted: Option<i64>,
    /// Passes seen and passes that struck (for the tests and reports).
    passes: u64,
    strikes: u64,
}

fn wrap_pi(x: f64) -> f64 {
    (x + PI).rem_euclid(TAU) - PI
}

impl BallWander {
    /// The walk with its generator; ψ starts uniform in [−π, π) (its stationary distribution).
    pub fn new(step_rad: f64, halfangle_rad: f64, mut rng: ChaCha8Rng) -> BallWander {
        use rand::RngExt;
        let psi = rng.random_range(-PI..PI);
        BallWander {
            step_rad,
            halfangle_rad,
            psi,
            pass: 0,
            rng,
            counted: None,
            passes: 0,
            strikes: 0,
        }
    }

    /// The long-run fraction of passes that strike: ψ is uniform on the circle, and the spall
    /// strikes within `halfangle` of 0 and of π, so 2·halfangle/π (1 from π/2 up).
    pub fn strike_fraction(&self) -> f64 {
        (2.0 * self.halfangle_rad / PI).min(1.0)
    }

    /// (passes seen, passes that struck) since the start.
    pub fn counts(&self) -> (u64, u64) {
        (self.passes, self.strikes)
    }

    /// Whether the spall strikes in pass `pass` (the spin angle at a time inside the window,
    /// over π, rounded). Walks ψ on to that pass, one draw per pass in between.
    pub fn strikes(&mut self, pass: i64) -> bool {
        use rand_distr::{Distribution, StandardNormal};
        let steps = pass.abs_diff(self.pass).min(1 << 20);
        for _ in 0..steps {
            let z: f64 = StandardNormal.sample(&mut self.rng);
            self.psi = wrap_pi(self.psi + self.step_rad * z);
        }
        self.pass = pass;
        let strike = self.psi.abs().min(PI - self.psi.abs()) < self.halfangle_rad;
        if self.counted != Some(pass) {
            self.counted = Some(pass);
            self.passes += 1;
            self.strikes += u64::from(strike);
        }
        strike
    }

    /// Checks a restored walk: finite ψ in range and consistent counts.
    pub fn check_restored(&self, step_rad: f64, halfangle_rad: f64) -> Result<(), String> {
        if self.step_rad != step_rad
            || self.halfangle_rad != halfangle_rad
            || !(-PI..PI).contains(&self.psi)
            || self.strikes > self.passes
        {
            return Err("the ball spin-axis walk is inconsistent".into());
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn the_fraction_of_passes_that_strike_is_twice_the_halfangle_over_pi() {
        // 0.6 rad per pass mixes ψ over the circle in ≈ (π/0.6)² ≈ 27 passes: 2e5 passes hold
        // ≈ 7000 independent stretches, so the fraction is within ≈ 0.5 % of its limit.
        let mut w = BallWander::new(0.6, 0.3, ChaCha8Rng::seed_from_u64(7));
        for pass in 1..=200_000 {
            w.strikes(pass);
        }
        let (passes, strikes) = w.counts();
        let fraction = strikes as f64 / passes as f64;
        let expected = 2.0 * 0.3 / PI;
        assert!(
            (fraction - expected).abs() < 0.01,
            "{fraction} vs {expected}"
        );
        assert!((w.strike_fraction() - expected).abs() < 1e-15);
    }

    #[test]
    fn the_same_pass_asks_again_without_a_draw() {
        let mut w = BallWander::new(0.6, 0.3, ChaCha8Rng::seed_from_u64(1));
        let a = w.strikes(5);
        let copy = w.clone();
        assert_eq!(w.strikes(5), a);
        assert_eq!(w, copy);
    }
}
