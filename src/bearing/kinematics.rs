//! Shaft, cage and ball-spin angles, integrated exactly from the shaft speed (docs/model.md §2).
//!
//! Speeds are inputs held constant between communication points, so within a span of constant
//! speed every angle is linear in time: θ(t) = θ(t_ref) + ω (t − t_ref). The angles are kept as
//! whole turns plus a fraction in [0, 2π) so that hours of rotation lose no precision.

use super::geometry::{BearingGeometry, wrap_2pi};
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// An unbounded angle: `turns` whole revolutions plus `frac` in [0, 2π).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Angle {
    /// Whole revolutions.
    pub turns: i64,
    /// The rest (rad), in [0, 2π).
    pub frac: f64,
}

impl Angle {
    /// Adds `delta` radians, renormalising the fraction.
    pub fn advanced(self, delta: f64) -> Angle {
        let raw = self.frac + delta;
        let whole = (raw / TAU).floor();
        let mut frac = raw - whole * TAU;
        let mut turns = self.turns + whole as i64;
        if frac >= TAU {
            frac -= TAU;
            turns += 1;
        }
        if frac < 0.0 {
            frac += TAU;
            turns -= 1;
        }
        Angle { turns, frac }
    }
}

/// Angles at a reference time and the constant speeds since then.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Kinematics {
    /// The reference time (s, on the model's clock) the angles below hold at.
    pub t_ref: f64,
    /// Shaft (inner race) angle at `t_ref`.
    pub shaft: Angle,
    /// Cage angle θ_c at `t_ref`: ball 1's jitter-free angle.
    pub cage: Angle,
    /// Ball spin angle (relative to the cage) at `t_ref`.
    pub spin: Angle,
    /// ω_s (rad/s), the `shaft.speed` in force since `t_ref`.
    pub shaft_speed: f64,
    /// ω_c = ω_s (1 − γ)/2 (rad/s).
    pub cage_speed: f64,
    /// Ball spin speed relative to the cage (rad/s), ω_s · D_p/(2 D_b) · (1 − γ²).
    pub spin_speed: f64,
    cage_ratio: f64,
    spin_ratio: f64,
}

impl Kinematics {
    /// All angles zero at `t0` (docs/model.md §2 initial conditions).
    pub fn new(geometry: &BearingGeometry, t0: f64, shaft_speed: f64) -> Kinematics {
        let (cage_ratio, spin_ratio) = (geometry.cage_ratio(), geometry.spin_ratio());
        Kinematics {
            t_ref: t0,
            shaft: Angle::default(),
            cage: Angle::default(),
            spin: Angle::default(),
            shaft_speed,
            cage_speed: cage_ratio * shaft_speed,
            spin_speed: spin_ratio * shaft_speed,
            cage_ratio,
            spin_ratio,
        }
    }

    /// Cage angle fraction at t (not wrapped: fraction at t_ref plus the linear advance).
    #[inline]
    pub fn cage_at(&self, t: f64) -> f64 {
        self.cage.frac + self.cage_speed * (t - self.t_ref)
    }

    /// Shaft angle fraction at t (not wrapped), as [`Kinematics::cage_at`].
    #[inline]
    pub fn shaft_at(&self, t: f64) -> f64 {
        self.shaft.frac + self.shaft_speed * (t - self.t_ref)
    }

    /// Ball spin angle fraction at t (not wrapped), as [`Kinematics::cage_at`].
    #[inline]
    pub fn spin_at(&self, t: f64) -> f64 {
        self.spin.frac + self.spin_speed * (t - self.t_ref)
    }

    /// Moves the reference to `t` with the current speeds, then switches to `shaft_speed`.
    pub fn rebase(&mut self, t: f64, shaft_speed: f64) {
        let dt = t - self.t_ref;
        self.shaft = self.shaft.advanced(self.shaft_speed * dt);
        self.cage = self.cage.advanced(self.cage_speed * dt);
        self.spin = self.spin.advanced(self.spin_speed * dt);
        self.t_ref = t;
        self.shaft_speed = shaft_speed;
        self.cage_speed = self.cage_ratio * shaft_speed;
        self.spin_speed = self.spin_ratio * shaft_speed;
    }

    /// Checks kinematics restored from bytes against the geometry and the shaft speed in
    /// force: the ratios and speeds as `new` and `rebase` make them, the fractions in [0, 2π).
    pub fn check_restored(
        &self,
        geometry: &BearingGeometry,
        shaft_speed: f64,
    ) -> Result<(), String> {
        let (cage_ratio, spin_ratio) = (geometry.cage_ratio(), geometry.spin_ratio());
        if self.cage_ratio != cage_ratio
            || self.spin_ratio != spin_ratio
            || self.shaft_speed != shaft_speed
            || self.cage_speed != cage_ratio * shaft_speed
            || self.spin_speed != spin_ratio * shaft_speed
        {
            return Err("the kinematics' speeds differ from the geometry and shaft.speed".into());
        }
        let in_turn = |a: &Angle| (0.0..TAU).contains(&a.frac);
        if !(self.t_ref.is_finite()
            && in_turn(&self.shaft)
            && in_turn(&self.cage)
            && in_turn(&self.spin))
        {
            return Err("the kinematics' reference time or angles are invalid".into());
        }
        Ok(())
    }

    /// Cage angle at t wrapped to [0, 2π) (an output at every communication point).
    pub fn cage_wrapped(&self, t: f64) -> f64 {
        wrap_turns(self.cage_at(t))
    }
}

/// `angle` wrapped to [0, 2π) by subtracting whole turns: for the few hundred turns an angle
/// gains between rebases this is fmod's exact result to within an ulp, without fmod's
/// bit-by-bit loop. 2π is split so that k·TAU_HI is exact for |k| < 2²⁶.
fn wrap_turns(angle: f64) -> f64 {
    const TAU_HI: f64 = f64::from_bits(TAU.to_bits() & !((1u64 << 27) - 1));
    const TAU_LO: f64 = TAU - TAU_HI;
    // Far out (or NaN) the general routine decides.
    if angle.is_nan() || angle.abs() >= 1e6 {
        return wrap_2pi(angle);
    }
    let k = (angle * (1.0 / TAU)) as i64 as f64;
    let r = (angle - k * TAU_HI) - k * TAU_LO;
    if r < 0.0 {
        // Truncation rounds negative angles up; rounding can leave a sliver on either side.
        wrap_2pi(r)
    } else if r >= TAU {
        r - TAU
    } else {
        r
    }
}

/// The first time after `t` at which an angle moving as `angle_now + rate·(τ − t)` reaches
/// `target` (mod 2π), or ∞ if it does not move. A crossing closer than `min_gap` radians
/// ahead counts as the one just passed and is skipped.
///
/// The time returned is always a double strictly after `t`: a crossing that rounds onto `t`
/// is the one being processed at `t`, whatever `min_gap` says. (Late in a run one ulp of time
/// is a larger angle than `min_gap`: at t = 4096 s, 9e-13 s is 6e-11 rad of cage angle, when
/// the gap of a 1 mm spall's edge is 2.5e-11 rad. The crossing just processed then came back
/// at `t` itself and the step never moved on.)
#[inline]
pub fn next_crossing(t: f64, angle_now: f64, rate: f64, target: f64, min_gap: f64) -> f64 {
    if rate == 0.0 {
        return f64::INFINITY;
    }
    let ahead = if rate > 0.0 {
        wrap_2pi(target - angle_now)
    } else {
        wrap_2pi(angle_now - target)
    };
    let ahead = if ahead < min_gap { ahead + TAU } else { ahead };
    let next = t + ahead / rate.abs();
    if next > t {
        next
    } else {
        t + (ahead + TAU) / rate.abs()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ten_hours_of_rotation_keep_the_fraction_precise() {
        let g = BearingGeometry::CHAPTER_1204;
        let w = TAU * 25.0;
        let mut k = Kinematics::new(&g, 0.0, w);
        // Rebase every second for ten hours; the exact cage angle is a whole number of turns
        // plus (1−γ)/2 · 25 · 36000 turns.
        for s in 1..=36_000 {
            k.rebase(s as f64, w);
        }
        let turns_exact = g.cage_ratio() * 25.0 * 36_000.0;
        let frac_exact = (turns_exact - turns_exact.floor()) * TAU;
        assert!(
            (k.cage.frac - frac_exact).abs() < 1e-6,
            "{} vs {}",
            k.cage.frac,
            frac_exact
        );
        assert_eq!(k.cage.turns, turns_exact.floor() as i64);
    }

    #[test]
    fn wrapping_whole_turns_agrees_with_fmod() {
        for i in -20_000..20_000 {
            let a = i as f64 * 0.0312345;
            let (w, exact) = (wrap_turns(a), wrap_2pi(a));
            assert!((0.0..TAU).contains(&w), "{a} -> {w}");
            let d = (w - exact).abs();
            assert!(
                d <= 4.0 * f64::EPSILON * a.abs().max(1.0) || d > TAU - 1e-9,
                "{a}"
            );
        }
        assert_eq!(wrap_turns(1e7), wrap_2pi(1e7));
    }

    #[test]
    fn crossing_ahead_in_either_direction() {
        assert!((next_crossing(0.0, 0.0, 1.0, 1.0, 1e-12) - 1.0).abs() < 1e-15);
        assert!((next_crossing(0.0, 0.0, -1.0, 1.0, 1e-12) - (TAU - 1.0)).abs() < 1e-12);
        assert!(next_crossing(0.0, 0.0, 0.0, 1.0, 1e-12).is_infinite());
        // A crossing just passed is not repeated.
        assert!((next_crossing(0.0, 1.0, 1.0, 1.0, 1e-9) - TAU).abs() < 1e-12);
    }

    #[test]
    fn a_crossing_that_rounds_onto_now_is_the_one_being_processed() {
        // At t = 1e6 s one ulp of time (1.2e-10 s) is 7e-9 rad of a 63 rad/s cage: a crossing
        // 1e-9 rad ahead (above the gap) is less than half an ulp away and rounds onto t.
        let t = 1e6;
        let rate = 63.0;
        let next = next_crossing(t, 1.0 - 1e-9, rate, 1.0, 1e-11);
        assert!(next > t, "{next}");
        assert!(
            (next - t - TAU / rate).abs() < 1e-9,
            "the next turn's crossing: {next}"
        );
    }
}
