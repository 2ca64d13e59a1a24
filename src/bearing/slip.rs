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
use std::f64::consts::{PI, TAU};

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
    /// The earliest of `next_redraw` as [`SlipJitter::next`] finds it, while known. Not saved:
    /// found again after a restore. Asked before every integration segment, and a rotor host
    /// reschedules at every step (BENCHMARKS.md, issue 29).
    #[serde(skip)]
    earliest: Option<(f64, usize)>,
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
            earliest: None,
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

    /// Recomputes every ball's next redraw after the kinematics changed at `t`, each with the
    /// bits of [`next_crossing`] from the ball's jitter-free angle at `t`.
    ///
    /// A rotor host moves BearingElement's journal at every step, and every new input
    /// reschedules all balls: through `next_crossing` one at a time that was ≈ 690 instructions
    /// per input, nearly half of what a new input cost (BENCHMARKS.md, issue 29). Here the
    /// balls take the same operations without branches or calls (`short_path`); should any
    /// ball fall outside that path, all are computed again by `next_crossing` itself.
    pub fn schedule_all(&mut self, kin: &Kinematics, t: f64) {
        if !self.enabled() {
            return;
        }
        // The cage's angle at t, once for all balls (the same bits as per ball).
        let cage = kin.cage_at(t);
        let rate = kin.cage_speed;
        let line = self.redraw_angle;
        let layout = &self.layout;
        if !(rate != 0.0 && short_path(&mut self.next_redraw, layout, cage, rate, line, t)) {
            for (j, next) in self.next_redraw.iter_mut().enumerate() {
                *next = next_crossing(t, cage + layout.pitch_offset(j), rate, line, ON_LINE_RAD);
            }
        }
        self.earliest = None;
        self.earliest = Some(self.next());
    }

    /// The earlier of two (time, ball), the first on a tie.
    #[inline(always)]
    fn earlier(best: (f64, usize), candidate: (f64, usize)) -> (f64, usize) {
        if candidate.0 < best.0 {
            candidate
        } else {
            best
        }
    }

    /// The earliest pending redraw: (time, ball), the lowest ball on a tie.
    pub fn next(&self) -> (f64, usize) {
        self.earliest.unwrap_or_else(|| {
            self.next_redraw
                .iter()
                .copied()
                .enumerate()
                .map(|(j, t)| (t, j))
                .fold((f64::INFINITY, 0), Self::earlier)
        })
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
        self.earliest = None;
        self.earliest = Some(self.next());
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

/// Every ball's next redraw from the cage angle `cage` at `t` (ball j at cage plus its place
/// in `layout`, the line at `line`, the cage turning at `rate` ≠ 0) into `next`, by the IEEE operations of
/// [`next_crossing`] (and of `wrap_2pi` within two turns: fmod's remainder, then rem_euclid's
/// correction) without its branches and calls. True when every ball took that short path:
/// its angle to the line within two turns (always, after a rebase) and the crossing after
/// `t`; otherwise `next` is to be computed again.
fn short_path(
    next: &mut [f64],
    layout: &RowLayout,
    cage: f64,
    rate: f64,
    line: f64,
    t: f64,
) -> bool {
    let speed = rate.abs();
    let mut short = true;
    for (j, next) in next.iter_mut().enumerate() {
        let angle = cage + layout.pitch_offset(j);
        let to_line = if rate > 0.0 {
            line - angle
        } else {
            angle - line
        };
        let magnitude = to_line.abs();
        let rem = if magnitude >= TAU {
            magnitude - TAU
        } else {
            magnitude
        };
        let fmod = rem.copysign(to_line);
        let wrapped = if fmod < 0.0 { fmod + TAU } else { fmod };
        let ahead = if wrapped >= TAU { 0.0 } else { wrapped };
        let ahead = if ahead < ON_LINE_RAD {
            ahead + TAU
        } else {
            ahead
        };
        *next = t + ahead / speed;
        short &= magnitude < 2.0 * TAU && *next > t;
    }
    short
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::bearing::geometry::BearingGeometry;

    /// What `schedule_all` must give: each ball's redraw from `next_crossing`, one at a time.
    fn one_at_a_time(slip: &SlipJitter, kin: &Kinematics, t: f64) -> Vec<f64> {
        let n = slip.jitter.len();
        (0..n)
            .map(|j| {
                next_crossing(
                    t,
                    slip.jitter_free(kin, j, t),
                    kin.cage_speed,
                    slip.redraw_angle,
                    ON_LINE_RAD,
                )
            })
            .collect()
    }

    #[test]
    fn the_schedule_of_all_balls_has_the_bits_of_next_crossing() {
        let g = BearingGeometry::CHAPTER_1204;
        let mut rng = ChaCha8Rng::seed_from_u64(29);
        let (mut cases, mut short) = (0, 0);
        // Load-zone centres on either side of a turn (the redraw line then spans [−π, 3π)),
        // speeds either way and none, start times from 0 to late in a long run (where a
        // crossing can round onto t), and cage angles right on and next to the line.
        for &centre in &[0.0, 1.0, -3.0, PI, -PI, 6.0, 1e3] {
            for &speed in &[TAU * 25.0, -TAU * 25.0, 0.0, 1e-3, 3e4, -7.7] {
                for &t in &[0.0, 0.37, 4096.0, 1e6, 9.9e6] {
                    for k in 0..40 {
                        // one row of 9 to 12 balls, or two of 8 staggered by half a pitch
                        let layout = if k % 5 == 4 {
                            RowLayout {
                                balls_per_row: 8,
                                rows: 2,
                                stagger_rad: PI / 8.0,
                            }
                        } else {
                            RowLayout::single(9 + k % 4)
                        };
                        let mut slip = SlipJitter::in_rows(0.01, 7, centre, layout);
                        let mut kin = Kinematics::new(&g, 0.0, speed);
                        let frac: f64 = if k < 4 {
                            // the line itself, a hair either side of it, and 2π before it
                            let line = slip.redraw_angle.rem_euclid(TAU);
                            [line, line + 1e-10, line - 2e-9, line - 1e-15][k]
                        } else {
                            rng.random::<f64>() * TAU
                        };
                        kin.cage.frac = frac.rem_euclid(TAU);
                        kin.rebase(t, speed);
                        slip.schedule_all(&kin, t);
                        let want = one_at_a_time(&slip, &kin, t);
                        for (got, want) in slip.next_redraw.iter().zip(&want) {
                            assert_eq!(got.to_bits(), want.to_bits(), "{centre} {speed} {t} {k}");
                        }
                        // the short path itself, where it claims to apply
                        let cage = kin.cage_at(t);
                        let (rate, line) = (kin.cage_speed, slip.redraw_angle);
                        let mut next = vec![0.0; want.len()];
                        if rate != 0.0 && short_path(&mut next, &slip.layout, cage, rate, line, t) {
                            let bits =
                                |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                            assert_eq!(bits(&next), bits(&want), "{centre} {speed} {t} {k}");
                            short += 1;
                        }
                        cases += 1;
                    }
                }
            }
        }
        assert_eq!(cases, 7 * 6 * 5 * 40);
        // the short path is the one taken (in every case but the still cage's, 1 in 6)
        assert!(short > cases * 4 / 5, "{short} of {cases}");
    }

    #[test]
    fn the_earliest_redraw_is_the_lowest_ball_on_a_tie() {
        let mut slip = SlipJitter::new(0.01, 7, 0.0, 4);
        slip.next_redraw = vec![3.0, 1.0, 2.0, 1.0];
        assert_eq!(slip.next(), (1.0, 1));
    }
}
