//! Seeded slip jitter (docs/model.md §2, eqs. 3.4–3.6): each ball's angle carries a random offset
//! ε_j that is redrawn whenever its jitter-free angle crosses ψ_W + π, the unloaded side, so a
//! redraw never puts a jump into a force. Draws happen between integration segments, never
//! inside the right-hand side.

use super::contact::BallSet;
use super::geometry::reduce_angle;
use super::kinematics::{Kinematics, next_crossing};
use super::rows::RowLayout;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Angular gap below which a ball counts as exactly on the redraw line (no redraw at t = 0,
/// no second redraw right after one).
const ON_LINE_RAD: f64 = 1e-9;

/// Every ball's slip offset ε_j, uniform in ±`slip.amplitude`/2 from a ChaCha8 stream seeded by
/// `slip.seed`, with each ball's next redraw time. Part of the saved state: a restored run draws
/// the same numbers.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct SlipJitter {
    amplitude_rad: f64,
    rng: ChaCha8Rng,
    /// ψ_W + π (ψ_W reduced to one turn: load.angle may be any finite angle).
    redraw_angle: f64,
    /// ε_j.
    jitter: Vec<f64>,
    /// Next redraw time of each ball under the current speed.
    next_redraw: Vec<f64>,
    /// The rows the balls are in (each ball's jitter-free place in the cage).
    layout: RowLayout,
}

impl SlipJitter {
    /// No jitter yet (every ε_j = 0, no redraw scheduled): `amplitude_rad` peak to peak,
    /// redraws on the line opposite `load_zone_centre` (rad).
    pub fn new(amplitude_rad: f64, seed: i32, load_zone_centre: f64, n_balls: usize) -> SlipJitter {
        SlipJitter::in_rows(
            amplitude_rad,
            seed,
            load_zone_centre,
            RowLayout::single(n_balls),
        )
    }

    /// The same for the balls of every row of `layout`: each ball is redrawn when it crosses
    /// the line, whatever its row (the rows' load zones lie under the same load).
    pub fn in_rows(
        amplitude_rad: f64,
        seed: i32,
        load_zone_centre: f64,
        layout: RowLayout,
    ) -> SlipJitter {
        let n_balls = layout.len();
        SlipJitter {
            amplitude_rad,
            rng: ChaCha8Rng::seed_from_u64(seed as i64 as u64),
            redraw_angle: reduce_angle(load_zone_centre) + PI,
            jitter: vec![0.0; n_balls],
            next_redraw: vec![f64::INFINITY; n_balls],
            layout,
        }
    }

    /// Whether there is slip at all (amplitude > 0); without it nothing is ever scheduled.
    pub fn enabled(&self) -> bool {
        self.amplitude_rad > 0.0
    }

    /// The jitter-free angle of ball j at t.
    fn jitter_free(&self, kin: &Kinematics, j: usize, t: f64) -> f64 {
        kin.cage_at(t) + self.layout.pitch_offset(j)
    }

    /// Recomputes every ball's next redraw after the kinematics changed at `t`.
    pub fn schedule_all(&mut self, kin: &Kinematics, t: f64) {
        if !self.enabled() {
            return;
        }
        let n = self.jitter.len();
        for j in 0..n {
            self.next_redraw[j] = next_crossing(
                t,
                self.jitter_free(kin, j, t),
                kin.cage_speed,
                self.redraw_angle,
                ON_LINE_RAD,
            );
        }
    }

    /// The earliest pending redraw: (time, ball).
    pub fn next(&self) -> (f64, usize) {
        self.next_redraw
            .iter()
            .copied()
            .enumerate()
            .fold(
                (f64::INFINITY, 0),
                |best, (j, t)| if t < best.0 { (t, j) } else { best },
            )
    }

    /// Performs ball j's redraw at time t (= its scheduled time) and schedules its next one.
    pub fn redraw(&mut self, j: usize, kin: &Kinematics, t: f64, balls: &mut BallSet) {
        let u: f64 = self.rng.random();
        self.jitter[j] = (u - 0.5) * self.amplitude_rad;
        balls.set_offset(j, self.layout.pitch_offset(j) + self.jitter[j]);
        self.next_redraw[j] = next_crossing(
            t,
            self.jitter_free(kin, j, t),
            kin.cage_speed,
            self.redraw_angle,
            ON_LINE_RAD,
        );
    }

    /// ε_j of every ball (rad), ball 1 first.
    pub fn jitter(&self) -> &[f64] {
        &self.jitter
    }

    /// Checks slip restored from bytes: the amplitude of the parameters, one jitter and one
    /// redraw time per ball, each jitter within ±amplitude/2 and in the ball's offset, no redraw
    /// before `not_before` (none at all without slip). The reason when not.
    pub fn check_restored(
        &self,
        amplitude_rad: f64,
        balls: &BallSet,
        not_before: f64,
    ) -> Result<(), String> {
        let n = balls.len();
        if self.amplitude_rad != amplitude_rad
            || self.jitter.len() != n
            || self.next_redraw.len() != n
            || self.layout != *balls.layout()
            || !self.redraw_angle.is_finite()
        {
            return Err("the slip state differs from the parameters or the ball count".into());
        }
        for j in 0..n {
            let e = self.jitter[j];
            let offset = self.layout.pitch_offset(j) + e;
            let t = self.next_redraw[j];
            let ok = e.abs() <= 0.5 * amplitude_rad
                && balls.offset[j] == offset
                && if self.enabled() {
                    t >= not_before
                } else {
                    t == f64::INFINITY
                };
            if !ok {
                return Err(format!("the slip of ball {} is inconsistent", j + 1));
            }
        }
        Ok(())
    }
}
