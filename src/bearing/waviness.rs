//! Waviness of the races and the balls (docs/model.md "Waviness"): distributed defects that
//! change the local radius of a surface by A·cos(p·θ + ψ) around it. Each ball's contact
//! deflection loses the outer race's radius excess at the ball's angle and gains the inner
//! race's (at the ball's angle on the turning shaft) and its own at its two contact points
//! (Sopanen & Mikkola 2003, Part 1).

use super::kinematics::Kinematics;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// One wavy surface: radius excess A·cos(p·θ + ψ) at its angle θ.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Wave {
    /// Number of waves p around the surface (a whole number, so the excess is periodic).
    pub order: f64,
    /// Radius amplitude A (m).
    pub amplitude_m: f64,
    /// Phase ψ (rad).
    pub phase_rad: f64,
}

impl Wave {
    /// The radius excess (m) at the surface angle `theta`.
    #[inline]
    pub fn excess(&self, theta: f64) -> f64 {
        self.amplitude_m * (self.order * theta + self.phase_rad).cos()
    }
}

/// Waviness of the balls: ball j's radius excess is A·cos(p·θ + ψ_j) at its surface angle θ.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BallWaves {
    /// Number of waves p around each ball.
    pub order: f64,
    /// Radius amplitude A (m).
    pub amplitude_m: f64,
    /// ψ_j (rad) of each ball, ball 1 first.
    pub phase_rad: Vec<f64>,
}

impl BallWaves {
    /// The balls' waviness with ψ_j = ψ + (j−1)·Δψ.
    pub fn new(
        order: f64,
        amplitude_m: f64,
        phase_rad: f64,
        step_rad: f64,
        n_balls: usize,
    ) -> BallWaves {
        BallWaves {
            order,
            amplitude_m,
            phase_rad: (0..n_balls)
                .map(|j| phase_rad + j as f64 * step_rad)
                .collect(),
        }
    }

    /// Ball j's diameter excess between its two contacts (m) at the spin angle `spin`: the
    /// inner race touches the surface angle `spin`, the outer race the opposite point (the
    /// convention of a ball spall, src/bearing/fault.rs). Odd orders cancel: a ball with an
    /// odd number of waves has the same diameter in every direction.
    #[inline]
    pub fn diameter_excess(&self, j: usize, spin: f64) -> f64 {
        let psi = self.phase_rad[j];
        let p = self.order;
        self.amplitude_m * ((p * spin + psi).cos() + (p * (spin + PI) + psi).cos())
    }
}

/// The waviness of a bearing: any of the outer race, the inner race and the balls.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Waviness {
    /// The outer race's, fixed in the housing (θ: the housing angle).
    pub outer: Option<Wave>,
    /// The inner race's, turning with the shaft (θ: the angle on the shaft).
    pub inner: Option<Wave>,
    /// The balls'.
    pub ball: Option<BallWaves>,
}

impl Waviness {
    /// Whether every surface is round (then the contact model takes its fast path).
    pub fn is_round(&self) -> bool {
        self.outer.is_none() && self.inner.is_none() && self.ball.is_none()
    }

    /// The deflection ball j loses (m) at its angle `phi` in the housing at time `t`: the outer
    /// race's radius excess there, less the inner race's at the same place on the shaft, less
    /// the ball's diameter excess between its contacts. Like a spall's depth, it is subtracted
    /// from the approach of the races along the line of contact.
    #[inline]
    pub fn relief(&self, kin: &Kinematics, j: usize, phi: f64, t: f64) -> f64 {
        let mut r = 0.0;
        if let Some(w) = &self.outer {
            r += w.excess(phi);
        }
        if let Some(w) = &self.inner {
            r -= w.excess(phi - kin.shaft_at(t));
        }
        if let Some(b) = &self.ball {
            r -= b.diameter_excess(j, kin.spin_at(t));
        }
        r
    }

    /// The most deflection waviness can add to a ball (m): the deflection limit's check
    /// counts it against the clearance.
    pub fn max_interference_m(&self) -> f64 {
        self.outer.map_or(0.0, |w| w.amplitude_m)
            + self.inner.map_or(0.0, |w| w.amplitude_m)
            + self.ball.as_ref().map_or(0.0, |b| 2.0 * b.amplitude_m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn odd_ball_orders_keep_every_diameter() {
        let b = BallWaves::new(3.0, 1e-6, 0.4, 0.0, 1);
        for k in 0..16 {
            assert!(b.diameter_excess(0, 0.37 * k as f64).abs() < 1e-20);
        }
    }

    #[test]
    fn even_ball_orders_change_the_diameter_by_twice_the_amplitude() {
        let b = BallWaves::new(4.0, 1e-6, 0.0, 0.0, 1);
        assert!((b.diameter_excess(0, 0.0) - 2e-6).abs() < 1e-18);
        assert!((b.diameter_excess(0, PI / 4.0) + 2e-6).abs() < 1e-18);
    }

    #[test]
    fn ball_phases_step_from_ball_to_ball() {
        let b = BallWaves::new(2.0, 1e-6, 0.5, 0.25, 3);
        assert_eq!(b.phase_rad, vec![0.5, 0.75, 1.0]);
    }
}
