//! The transfer path's structural modes, advanced exactly over a communication step.
//!
//! Each mode is ü + 2ζω u̇ + ω² u = g F(t) with F held at its mean over the step (a zero-order
//! hold of the step's mean force, so an impact shorter than a sample keeps its impulse). The
//! exact solution over a step of length h is x(t + h) = x_ss + Φ(h) (x(t) − x_ss) with the
//! static deflection x_ss = (g F / ω², 0) and the state-transition matrix Φ of the damped
//! oscillator. The sample is the mode's mean acceleration over the step, (u̇(t + h) − u̇(t))/h,
//! as an averaging acquisition takes it: the end-of-step ü = g F − 2ζω u̇ − ω² u would pair the
//! step's mean force with a state that lags it by half a step, an error g·Ḟ·h/2 that swamps
//! the quasi-static response far below resonance (5× the 1× line at 12.8 kHz).

use super::params::ModeParams;
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// One mode on one axis: modal displacement and velocity (u in m·(s²/m)·N… the units of g F / ω²).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ModeState {
    /// u.
    pub u: f64,
    /// u̇.
    pub v: f64,
}

/// A mode's constants and its state-transition matrix for the last step size (a cache: two
/// modes are equal when their constants are).
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
pub struct Mode {
    /// ω_n (rad/s).
    omega: f64,
    /// ζ.
    zeta: f64,
    /// g (1/kg).
    gain: f64,
    /// The step size `phi` is for (NaN: none yet).
    #[serde(skip, default = "nan")]
    h: f64,
    #[serde(skip)]
    phi: [[f64; 2]; 2],
}

impl PartialEq for Mode {
    fn eq(&self, o: &Mode) -> bool {
        (self.omega, self.zeta, self.gain) == (o.omega, o.zeta, o.gain)
    }
}

fn nan() -> f64 {
    f64::NAN
}

impl Mode {
    /// The mode the parameters describe.
    pub fn new(p: &ModeParams) -> Mode {
        Mode {
            omega: TAU * p.frequency_hz,
            zeta: p.damping_ratio,
            gain: p.gain_per_kg,
            h: f64::NAN,
            phi: [[0.0; 2]; 2],
        }
    }

    /// At rest under a constant force `f` (its static deflection).
    pub fn at_rest(&self, f: f64) -> ModeState {
        ModeState {
            u: self.gain * f / (self.omega * self.omega),
            v: 0.0,
        }
    }

    /// Φ(h) of the underdamped oscillator (0 < ζ < 1).
    fn transition(&mut self, h: f64) -> [[f64; 2]; 2] {
        if self.h != h {
            let sigma = self.zeta * self.omega;
            let wd = self.omega * (1.0 - self.zeta * self.zeta).sqrt();
            let e = (-sigma * h).exp();
            let (s, c) = (wd * h).sin_cos();
            self.phi = [
                [e * (c + sigma / wd * s), e * s / wd],
                [
                    -e * self.omega * self.omega / wd * s,
                    e * (c - sigma / wd * s),
                ],
            ];
            self.h = h;
        }
        self.phi
    }

    /// Advances `x` over a step of `h` seconds under the step's mean force `f` (N); returns
    /// the mode's mean acceleration over the step (m/s²).
    pub fn step(&mut self, x: &mut ModeState, h: f64, f: f64) -> f64 {
        let v0 = x.v;
        let phi = self.transition(h);
        let u_ss = self.gain * f / (self.omega * self.omega);
        let du = x.u - u_ss;
        let (u, v) = (
            u_ss + phi[0][0] * du + phi[0][1] * x.v,
            phi[1][0] * du + phi[1][1] * x.v,
        );
        *x = ModeState { u, v };
        (v - v0) / h
    }

    /// |ü / F| for a sinusoidal force of frequency `f_hz` in steady state: the accelerance
    /// g ω² / |ω_n² − ω² + 2jζω_n ω| (→ g (f/f_n)² far below resonance, g/2ζ at it, g above).
    pub fn accelerance(&self, f_hz: f64) -> f64 {
        let w = TAU * f_hz;
        let re = self.omega * self.omega - w * w;
        let im = 2.0 * self.zeta * self.omega * w;
        self.gain * w * w / re.hypot(im)
    }

    /// The complex accelerance ü/F at `f_hz` (re, im).
    pub fn accelerance_complex(&self, f_hz: f64) -> (f64, f64) {
        let w = TAU * f_hz;
        let re = self.omega * self.omega - w * w;
        let im = 2.0 * self.zeta * self.omega * w;
        let d = re * re + im * im;
        // −ω² g / (re + j im)
        let k = -self.gain * w * w / d;
        (k * re, -k * im)
    }

    /// Whether the mode is on (a gain above zero).
    pub fn is_on(&self) -> bool {
        self.gain > 0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mode(f: f64, zeta: f64, gain: f64) -> Mode {
        Mode::new(&ModeParams {
            frequency_hz: f,
            damping_ratio: zeta,
            gain_per_kg: gain,
        })
    }

    #[test]
    fn a_constant_force_leaves_a_mode_at_rest_with_no_acceleration() {
        let mut m = mode(2000.0, 0.03, 2.0);
        let mut x = m.at_rest(40.0);
        for _ in 0..100 {
            let a = m.step(&mut x, 1.0 / 51200.0, 40.0);
            assert!(a.abs() < 1e-9, "{a}");
        }
    }

    #[test]
    fn the_free_decay_rings_at_the_damped_frequency_and_decays_at_zeta_omega() {
        // Release from a displacement: u(t) = e^{−ζωt}(cos ω_d t + ζω/ω_d sin ω_d t) u0.
        let mut m = mode(1000.0, 0.05, 1.0);
        let mut x = ModeState { u: 1.0, v: 0.0 };
        let h = 1e-5;
        for _ in 0..1000 {
            m.step(&mut x, h, 0.0);
        }
        let t = 1000.0 * h;
        let w = TAU * 1000.0;
        let wd = w * (1.0f64 - 0.0025).sqrt();
        let exact = (-0.05 * w * t).exp() * ((wd * t).cos() + 0.05 * w / wd * (wd * t).sin());
        assert!((x.u - exact).abs() < 1e-12, "{} vs {exact}", x.u);
    }

    #[test]
    fn the_accelerance_is_g_over_two_zeta_at_resonance_and_falls_as_f_squared_below() {
        let m = mode(3000.0, 0.02, 1.5);
        assert!((m.accelerance(3000.0) - 1.5 / 0.04).abs() < 1e-9);
        let low = m.accelerance(30.0);
        assert!((low / (1.5 * 1e-4) - 1.0).abs() < 1e-3, "{low}");
        let (re, im) = m.accelerance_complex(1234.0);
        assert!((re.hypot(im) - m.accelerance(1234.0)).abs() < 1e-12);
    }
}
