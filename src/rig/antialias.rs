//! The acquisition's anti-alias filter (`sensor.antialias_hz`, `sensor.antialias_order`;
//! docs/model.md "The acquisition's anti-alias filter"): a digital Butterworth low-pass on the
//! sensor signal as sampled at the communication points, designed by the bilinear transform
//! pre-warped to its corner at f_s = 1/h and run as cascaded second-order sections in
//! transposed direct form II (the form of `scipy.signal.sosfilt`).
//!
//! A real acquisition card's sigma-delta converter decimates through a steep digital filter
//! whose pass band ends at 0.39–0.45 f_s; the Butterworth stands in for its magnitude below
//! f_s/2. On the sampled stream it shapes what lies below f_s/2; it cannot undo the aliasing
//! of content above it (the field keeps its modes below 0.4 f_s, so there is little to alias).

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The highest order: four second-order sections (fixed-size state). Order 8 falls at
/// 48 dB/octave; a sigma-delta card's transition band (0.45 → 0.55 f_s) is steeper than any
/// order, and above the corner the bilinear transform's zero at f_s/2 already takes the
/// gain to nothing, so more sections would add state without changing what is sampled.
pub const MAX_ORDER: u32 = 8;
const MAX_SECTIONS: usize = MAX_ORDER as usize / 2;

/// A step within this relative distance of the one the sections are designed for is the same
/// sample rate: a host on the grid t_k = k·h passes t_{k+1} − t_k, which differs from h by
/// rounding (a few ulps), and redesigning for that would only add rounding.
const SAME_STEP_REL: f64 = 1e-6;

/// One second-order section b(z)/a(z) with a0 = 1 (a first-order one has b2 = a2 = 0).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Section {
    /// b0, b1, b2.
    pub b: [f64; 3],
    /// a1, a2.
    pub a: [f64; 2],
}

impl Section {
    /// One sample x through the section with state z (transposed direct form II).
    #[inline]
    fn run(&self, z: &mut [f64; 2], x: f64) -> f64 {
        let y = self.b[0] * x + z[0];
        z[0] = self.b[1] * x - self.a[0] * y + z[1];
        z[1] = self.b[2] * x - self.a[1] * y;
        y
    }

    /// The state in which a constant input x has run forever (the output is then g·x, g the
    /// section's gain at 0 Hz, 1 up to rounding); returns the output.
    fn settle(&self, z: &mut [f64; 2], x: f64) -> f64 {
        let g = (self.b[0] + self.b[1] + self.b[2]) / (1.0 + self.a[0] + self.a[1]);
        let y = g * x;
        z[1] = self.b[2] * x - self.a[1] * y;
        z[0] = y - self.b[0] * x;
        y
    }
}

/// The sections of an order-`order` Butterworth low-pass with its −3 dB corner at `corner_hz`
/// for sampling at 1/`step_s`: K = tan(π f_c h) pre-warps the corner (the bilinear transform
/// maps the analog frequency 2/h · tan(π f h) to f), each pair of the analog prototype's poles
/// s² + s/Q + 1 (1/Q = 2 sin((2k − 1)π / 2N)) becomes a section with its double zero at
/// z = −1, and an odd order's real pole a first-order section. Every section has unit gain at
/// 0 Hz. `None` for more than [`MAX_ORDER`] or a corner not below f_s/2.
pub fn design(corner_hz: f64, order: u32, step_s: f64) -> Option<Vec<Section>> {
    let ratio = corner_hz * step_s;
    if !(ratio > 0.0 && ratio < 0.5 && (1..=MAX_ORDER).contains(&order)) {
        return None;
    }
    let k = (PI * ratio).tan();
    let k2 = k * k;
    let n = f64::from(order);
    let mut sections: Vec<Section> = (1..=order / 2)
        .map(|i| {
            let inv_q = 2.0 * ((2.0 * f64::from(i) - 1.0) * PI / (2.0 * n)).sin();
            let norm = 1.0 / (1.0 + k * inv_q + k2);
            let b0 = k2 * norm;
            Section {
                b: [b0, 2.0 * b0, b0],
                a: [2.0 * (k2 - 1.0) * norm, (1.0 - k * inv_q + k2) * norm],
            }
        })
        .collect();
    if order % 2 == 1 {
        let norm = 1.0 / (1.0 + k);
        sections.push(Section {
            b: [k * norm, k * norm, 0.0],
            a: [(k - 1.0) * norm, 0.0],
        });
    }
    Some(sections)
}

/// Why a step is refused: the corner is not below the Nyquist frequency of 1/`step_s`.
pub fn corner_error(corner_hz: f64, step_s: f64) -> String {
    format!(
        "sensor.antialias_hz = {corner_hz} Hz is not below f_s/2 = {} Hz, half the sample \
         rate of this communication step (h = {step_s} s): a digital low-pass has its corner \
         below f_s/2 (lower sensor.antialias_hz or shorten the step)",
        0.5 / step_s
    )
}

/// The running filter on sensor.ax and sensor.ay.
///
/// Its first output is the first sample itself: the filter starts as if that sample had been
/// its input forever (the machine at rest in its initial state before the run), which needs no
/// sample rate; the sections are designed at the first step, for its h. A later step of
/// another h (beyond rounding) redesigns them for the new rate and keeps their state: the
/// corner stays at `sensor.antialias_hz`, and the output stays continuous, with a transient of
/// the order of the coefficients' change. A stream of varying steps is no sampled acquisition,
/// so what it gives is a filter only approximately; the filter of a constant step is exact.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AntiAlias {
    corner_hz: f64,
    order: u32,
    /// The communication step the sections are designed for (s); 0 before the first step.
    step_s: f64,
    sections: Vec<Section>,
    /// Each section's state on x, then y.
    states: [[[f64; 2]; MAX_SECTIONS + 1]; 2],
    /// The filtered sensor.ax, sensor.ay at the communication time (m/s²).
    out: (f64, f64),
}

impl AntiAlias {
    /// The filter of `corner_hz` (0: none) and `order`, whose first sample is `first`.
    pub fn new(corner_hz: f64, order: i32, first: (f64, f64)) -> Option<AntiAlias> {
        (corner_hz > 0.0).then(|| AntiAlias {
            corner_hz,
            order: order.clamp(1, MAX_ORDER as i32) as u32,
            step_s: 0.0,
            sections: Vec::new(),
            states: [[[0.0; 2]; MAX_SECTIONS + 1]; 2],
            out: first,
        })
    }

    /// Whether a step of `step_s` can be filtered (the corner below its f_s/2).
    pub fn check_step(&self, step_s: f64) -> Result<(), String> {
        if self.corner_hz * step_s < 0.5 {
            Ok(())
        } else {
            Err(corner_error(self.corner_hz, step_s))
        }
    }

    /// Takes the unfiltered sample `raw` at the end of a step of `step_s` (checked by
    /// [`AntiAlias::check_step`]).
    pub fn push(&mut self, raw: (f64, f64), step_s: f64) {
        let first = self.step_s == 0.0;
        let new_rate = first || (step_s / self.step_s - 1.0).abs() > SAME_STEP_REL;
        if new_rate && let Some(s) = design(self.corner_hz, self.order, step_s) {
            self.sections = s;
            self.step_s = step_s;
        }
        let (sections, states) = (&self.sections, &mut self.states);
        let run = |z: &mut [[f64; 2]; MAX_SECTIONS + 1], x0: f64, settle: bool| {
            sections.iter().zip(z.iter_mut()).fold(x0, |x, (s, z)| {
                if settle { s.settle(z, x) } else { s.run(z, x) }
            })
        };
        if first {
            let (x, y) = self.out;
            run(&mut states[0], x, true);
            run(&mut states[1], y, true);
        }
        self.out = (
            run(&mut states[0], raw.0, false),
            run(&mut states[1], raw.1, false),
        );
    }

    /// The filtered sensor.ax, sensor.ay at the communication time.
    #[inline]
    pub fn output(&self) -> (f64, f64) {
        self.out
    }

    /// Checks a filter restored from bytes against the parameters it must have been made of
    /// (`corner_hz`, `order`): the sections must be the design for its step, and with `usable`
    /// every state and output finite.
    pub fn check_restored(
        this: Option<&AntiAlias>,
        corner_hz: f64,
        order: i32,
        usable: bool,
    ) -> Result<(), String> {
        let Some(f) = this else {
            return if corner_hz > 0.0 {
                Err("the state has no anti-alias filter, its parameters one".into())
            } else {
                Ok(())
            };
        };
        let designed = if f.step_s == 0.0 {
            f.sections.is_empty()
        } else {
            design(f.corner_hz, f.order, f.step_s).as_ref() == Some(&f.sections)
        };
        if f.corner_hz != corner_hz
            || i64::from(f.order) != i64::from(order)
            || !designed
            || (f.step_s != 0.0 && !f.step_s.is_finite())
        {
            return Err("the anti-alias filter differs from its parameters".into());
        }
        let finite = f.states.iter().flatten().flatten().all(|v| v.is_finite())
            && f.out.0.is_finite()
            && f.out.1.is_finite();
        if usable && !finite {
            return Err("the anti-alias filter's state is not finite".into());
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// |H(e^{iωh})| of the cascade at `f_hz`.
    fn gain(sections: &[Section], f_hz: f64, step_s: f64) -> f64 {
        let w = 2.0 * PI * f_hz * step_s;
        sections
            .iter()
            .map(|s| {
                let (c1, s1, c2, s2) = (w.cos(), -w.sin(), (2.0 * w).cos(), -(2.0 * w).sin());
                let num = (
                    s.b[0] + s.b[1] * c1 + s.b[2] * c2,
                    s.b[1] * s1 + s.b[2] * s2,
                );
                let den = (1.0 + s.a[0] * c1 + s.a[1] * c2, s.a[0] * s1 + s.a[1] * s2);
                num.0.hypot(num.1) / den.0.hypot(den.1)
            })
            .product()
    }

    #[test]
    fn the_design_is_butterworth_at_every_frequency_after_prewarping() {
        // Bilinear transform of |H_a(jΩ)|² = 1/(1 + (Ω/Ω_c)^2N) with Ω = tan(π f h):
        // |H(f)|² = 1/(1 + (tan(π f h)/tan(π f_c h))^2N), −3.01 dB at the corner.
        let (fc, h) = (20_000.0, 1.0 / 48_000.0);
        for order in 1..=MAX_ORDER {
            let s = design(fc, order, h).unwrap();
            assert_eq!(s.len(), order.div_ceil(2) as usize);
            for f in [0.0, 100.0, 5_000.0, 15_000.0, 20_000.0, 22_000.0, 23_900.0] {
                let r = (PI * f * h).tan() / (PI * fc * h).tan();
                let theory = 1.0 / (1.0 + r.powi(2 * order as i32)).sqrt();
                let got = gain(&s, f, h);
                assert!(
                    (got - theory).abs() < 1e-12,
                    "order {order} at {f} Hz: {got} vs {theory}"
                );
            }
            assert!((20.0 * gain(&s, fc, h).log10() + 3.0103).abs() < 1e-4);
        }
    }

    #[test]
    fn a_corner_at_or_above_half_the_sample_rate_has_no_design() {
        assert!(design(24_000.0, 4, 1.0 / 48_000.0).is_none());
        assert!(design(30_000.0, 4, 1.0 / 48_000.0).is_none());
        assert!(design(10_000.0, 9, 1.0 / 48_000.0).is_none());
        let f = AntiAlias::new(24_000.0, 4, (0.0, 0.0)).unwrap();
        assert!(f.check_step(1.0 / 48_000.0).is_err());
        assert!(f.check_step(1.0 / 48_001.0).is_ok());
    }

    #[test]
    fn a_constant_input_passes_unchanged_from_the_first_sample() {
        // settled on its first sample, a unit-DC-gain filter holds a constant input
        let mut f = AntiAlias::new(4_000.0, 5, (2.5, -1.0)).unwrap();
        assert_eq!(f.output(), (2.5, -1.0));
        for _ in 0..100 {
            f.push((2.5, -1.0), 1e-4);
            let (x, y) = f.output();
            assert!(
                (x - 2.5).abs() < 1e-13 && (y + 1.0).abs() < 1e-13,
                "{x} {y}"
            );
        }
    }

    #[test]
    fn no_corner_is_no_filter() {
        assert!(AntiAlias::new(0.0, 4, (1.0, 1.0)).is_none());
        assert!(AntiAlias::check_restored(None, 0.0, 4, true).is_ok());
        assert!(AntiAlias::check_restored(None, 100.0, 4, true).is_err());
    }

    #[test]
    fn a_restored_filter_must_hold_the_design_of_its_step() {
        let mut f = AntiAlias::new(4_000.0, 4, (0.0, 0.0)).unwrap();
        f.push((1.0, 1.0), 1e-4);
        assert!(AntiAlias::check_restored(Some(&f), 4_000.0, 4, true).is_ok());
        assert!(AntiAlias::check_restored(Some(&f), 4_000.0, 6, true).is_err());
        let mut forged = f.clone();
        forged.sections[0].a[1] *= 1.0 + 1e-15;
        assert!(AntiAlias::check_restored(Some(&forged), 4_000.0, 4, true).is_err());
        let mut nan = f.clone();
        nan.states[1][0][0] = f64::NAN;
        assert!(AntiAlias::check_restored(Some(&nan), 4_000.0, 4, true).is_err());
        assert!(AntiAlias::check_restored(Some(&nan), 4_000.0, 4, false).is_ok());
    }

    #[test]
    fn a_new_step_redesigns_for_its_rate_and_a_rounded_one_does_not() {
        let mut f = AntiAlias::new(4_000.0, 4, (0.0, 0.0)).unwrap();
        f.push((1.0, 0.0), 1e-4);
        let designed = f.sections.clone();
        f.push((1.0, 0.0), 1e-4 * (1.0 + 1e-12));
        assert_eq!(f.sections, designed);
        f.push((1.0, 0.0), 5e-5);
        assert_eq!(f.sections, design(4_000.0, 4, 5e-5).unwrap());
        assert_eq!(f.step_s, 5e-5);
    }
}
