//! Ball deflections, load-zone switching and the total contact force (docs/model.md §3).
//!
//! This is the hot path of every right-hand side: one sin/cos of the cage angle per call, each
//! ball's direction by rotating its stored offset, and δ·√δ instead of powf for n = 3/2.

use super::fault::{Facing, FaultLocation, Spall, SpallProfile};
use super::kinematics::Kinematics;
use super::rows::RowLayout;
use super::trig;
use super::waviness::Waviness;
use crate::simd::{BallQuad, HertzSums, Isa};
use serde::{Deserialize, Serialize};

/// Load–deflection law Q = K δⁿ of one ball with radial clearance g.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ContactLaw {
    /// K (N/m^n).
    pub stiffness: f64,
    /// Load–deflection exponent n: 3/2 for point (ball) contact; the hot path specializes it.
    pub exponent: f64,
    /// Radial clearance per ball g (m).
    pub clearance_m: f64,
}

impl ContactLaw {
    /// Ball load for deflection δ > 0.
    #[inline(always)]
    pub fn load(&self, delta: f64) -> f64 {
        if self.exponent == 1.5 {
            self.stiffness * delta * delta.sqrt()
        } else {
            self.stiffness * delta.powf(self.exponent)
        }
    }

    /// dQ/dδ for δ > 0.
    #[inline]
    pub fn load_slope(&self, delta: f64) -> f64 {
        if self.exponent == 1.5 {
            1.5 * self.stiffness * delta.sqrt()
        } else {
            self.exponent * self.stiffness * delta.powf(self.exponent - 1.0)
        }
    }
}

/// Depth of the padding ball: it never reaches the race.
const NEVER_TOUCHES: f64 = 1.0;

/// A ball inside a spall's window during the current segment.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct Windowed {
    /// The ball (0-based).
    ball: usize,
    /// The spall (its index in the bearing's list of spalls).
    spall: usize,
    /// The race the spall faces the ball against.
    facing: Facing,
    /// The depth felt at the segment's probe (the ball's segment depth sums these).
    depth: f64,
}

/// Every ball's angular offset from the cage angle, φ_j − θ_c = 2π(j−1)/N + ε_j, with its
/// cosine and sine, and what the spalls do to it in the current integration segment. A
/// double-row bearing's balls are one set, row 1's first ([`RowLayout`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BallSet {
    /// φ_j − θ_c (rad) of each ball, ball 1 first: the even spacing plus the slip jitter.
    pub offset: Vec<f64>,
    /// The rows the balls are in.
    layout: RowLayout,
    quads: Vec<BallQuad>,
    /// Balls inside a spall window during the current segment, and what they face.
    windowed: Vec<Windowed>,
}

impl BallSet {
    /// `n_balls` evenly spaced balls in one row (no jitter), none in a spall.
    pub fn new(n_balls: usize) -> BallSet {
        BallSet::in_rows(RowLayout::single(n_balls))
    }

    /// The balls of every row of `layout`, evenly spaced in each (no jitter), none in a spall.
    pub fn in_rows(layout: RowLayout) -> BallSet {
        let n_balls = layout.len();
        let pad = BallQuad {
            cos: [0.0; 4],
            sin: [0.0; 4],
            depth: [NEVER_TOUCHES; 4],
        };
        let mut b = BallSet {
            offset: vec![0.0; n_balls],
            layout,
            quads: vec![pad; n_balls.div_ceil(4)],
            windowed: Vec::with_capacity(4),
        };
        for j in 0..n_balls {
            b.set_offset(j, layout.pitch_offset(j));
            b.set_depth(j, 0.0);
        }
        b
    }

    /// The number of balls (of every row).
    pub fn len(&self) -> usize {
        self.offset.len()
    }

    /// The rows the balls are in.
    pub fn layout(&self) -> &RowLayout {
        &self.layout
    }

    /// The balls a spall can meet: the one that carries a ball spall, or every ball of the
    /// row a race spall is on.
    pub fn balls_meeting(&self, spall: &Spall) -> std::iter::StepBy<std::ops::Range<usize>> {
        match spall.location {
            FaultLocation::Ball(k) => (k.min(self.len())..(k + 1).min(self.len())).step_by(1),
            _ => self.layout.balls_of_row(spall.row),
        }
    }

    /// Whether the set has no balls (never, for a validated model: N ≥ 3).
    pub fn is_empty(&self) -> bool {
        self.offset.is_empty()
    }

    /// Sets ball `j`'s (0-based) offset from the cage angle (rad) and its stored cosine and sine.
    pub fn set_offset(&mut self, j: usize, offset: f64) {
        self.offset[j] = offset;
        let (s, c) = offset.sin_cos();
        self.quads[j / 4].sin[j % 4] = s;
        self.quads[j / 4].cos[j % 4] = c;
    }

    fn set_depth(&mut self, j: usize, depth: f64) {
        self.quads[j / 4].depth[j % 4] = depth;
    }

    /// (cos, sin, segment depth) of ball j.
    #[inline]
    fn ball(&self, j: usize) -> (f64, f64, f64) {
        let q = &self.quads[j / 4];
        (q.cos[j % 4], q.sin[j % 4], q.depth[j % 4])
    }

    /// Checks a ball set restored from bytes: the balls of `layout` with finite offsets, the
    /// quads holding their sines and cosines (and never-touching padding), depths only where a
    /// ball is over a spall of `spalls` (on the spall's row), none deeper than they are
    /// together. The reason when not.
    pub fn check_restored(&self, layout: &RowLayout, spalls: &[Spall]) -> Result<(), String> {
        let n = layout.len();
        if self.layout != *layout {
            return Err("the ball set's rows differ from the parameters".into());
        }
        if self.offset.len() != n
            || self.quads.len() != n.div_ceil(4)
            || self.windowed.len() > n * spalls.len()
        {
            return Err(format!(
                "the ball set has {} offsets and {} quads, for {n} balls",
                self.offset.len(),
                self.quads.len()
            ));
        }
        for w in &self.windowed {
            let sp = spalls
                .get(w.spall)
                .ok_or("the ball set has a ball over a spall the bearing does not have")?;
            let right_ball = self.balls_meeting(sp).any(|j| j == w.ball);
            let deepest = sp.depth_inner_m.max(sp.depth_outer_m);
            let twice = self
                .windowed
                .iter()
                .filter(|o| o.ball == w.ball && o.spall == w.spall)
                .count()
                > 1;
            if !right_ball || twice || !(0.0..=deepest).contains(&w.depth) {
                return Err(format!(
                    "ball {} of the ball set is over spall {} inconsistently",
                    w.ball + 1,
                    w.spall + 1
                ));
            }
        }
        for j in 0..4 * self.quads.len() {
            let (c, s, depth) = self.ball(j);
            let ok = if j < n {
                let (sin, cos) = self.offset[j].sin_cos();
                self.offset[j].is_finite()
                    && c == cos
                    && s == sin
                    && depth == self.windowed_depth(j)
            } else {
                c == 0.0 && s == 0.0 && depth == NEVER_TOUCHES
            };
            if !ok {
                return Err(format!("ball {} of the ball set is inconsistent", j + 1));
            }
        }
        Ok(())
    }

    /// The segment depth of ball `j`: the sum of the depths of the spalls it is over (in the
    /// order they were found, from 0: one spall's depth exactly).
    fn windowed_depth(&self, j: usize) -> f64 {
        self.windowed
            .iter()
            .filter(|w| w.ball == j)
            .fold(0.0, |d, w| d + w.depth)
    }

    /// Whether ball `j` (0-based) is over spall `spall` (its index) in the current segment.
    pub fn is_windowed(&self, j: usize, spall: usize) -> bool {
        self.windowed
            .iter()
            .any(|w| w.ball == j && w.spall == spall)
    }

    /// Takes ball `j` off spall `spall` for the current segment: it rolls as a healthy ball
    /// there (a ball spall whose track misses the contact, docs/model.md "The rig around the
    /// bearing").
    pub fn release(&mut self, j: usize, spall: usize) {
        self.windowed.retain(|w| w.ball != j || w.spall != spall);
        let depth = self.windowed_depth(j);
        self.set_depth(j, depth);
    }

    /// Decides which balls are over which spall for a segment by looking at its time
    /// `t_probe` (the segment's midpoint: never ambiguous at an edge).
    pub fn classify(&mut self, spalls: &[Spall], kin: &Kinematics, t_probe: f64) {
        self.windowed.clear();
        for j in 0..self.len() {
            self.set_depth(j, 0.0);
        }
        for (i, sp) in spalls.iter().enumerate() {
            for j in self.balls_meeting(sp) {
                let rel = sp.relative_angle(kin, self.offset[j], t_probe);
                if let Some(facing) = sp.window(rel) {
                    let depth = sp.depth(facing, rel);
                    self.windowed.push(Windowed {
                        ball: j,
                        spall: i,
                        facing,
                        depth,
                    });
                    let q = &mut self.quads[j / 4];
                    q.depth[j % 4] += depth;
                }
            }
        }
    }
}

/// The same sums for any exponent, with the law's loads (not scaled by K afterwards).
fn law_sum_quads<const STATS: bool>(
    quads: &[BallQuad],
    law: &ContactLaw,
    u: f64,
    v: f64,
) -> HertzSums {
    let (mut fu, mut fv) = ([0.0; 2], [0.0; 2]);
    let mut out = HertzSums::default();
    for p in quads {
        for b in 0..4 {
            let delta = u * p.cos[b] + v * p.sin[b] - law.clearance_m - p.depth[b];
            if delta > 0.0 {
                let q = law.load(delta);
                fu[b % 2] += q * p.cos[b];
                fv[b % 2] += q * p.sin[b];
                if STATS {
                    out.max_q = out.max_q.max(q);
                    out.loaded += 1;
                }
            }
        }
    }
    out.fu = fu[0] + fu[1];
    out.fv = fv[0] + fv[1];
    out
}

/// What the outputs report of the contact: the force and the ball-load statistics.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BallLoads {
    /// Total force of the balls on the outer race, x (N): `contact.fx`.
    pub fx: f64,
    /// Total force of the balls on the outer race, y (N): `contact.fy`.
    pub fy: f64,
    /// The largest ball load Q_j (N): `contact.max_ball_load`.
    pub max_ball_load: f64,
    /// The number of balls with δ_j > 0: `contact.loaded_balls`.
    pub loaded_balls: u32,
}

/// Total force of the balls on the outer race, and what else callers may want.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ContactForce {
    /// Total force of the balls on the outer race, x (N).
    pub fx: f64,
    /// Total force of the balls on the outer race, y (N).
    pub fy: f64,
    /// The largest ball load Q_j (N).
    pub max_ball_load: f64,
    /// The number of balls with δ_j > 0.
    pub loaded_balls: u32,
    /// ∂(fx, fy)/∂(x_i − x_o, y_i − y_o): [[∂fx/∂x, ∂fx/∂y], [∂fy/∂x, ∂fy/∂y]].
    pub stiffness: [[f64; 2]; 2],
}

/// How the total force is summed, decided once when the model is built rather than at every
/// evaluation (the checks cost as much as the sum over a quad of balls).
#[derive(Debug, Clone, Copy, PartialEq)]
enum ForceSum {
    /// n = 3/2, depths constant over the segment.
    Hertz,
    /// Any other exponent, depths constant over the segment.
    Law,
    /// Depth varying along the path: the ball-path profile with a ball inside its window, or
    /// a wavy race or ball.
    Varying,
}

/// The ball set with the law: computes forces for a relative displacement (dx, dy) = inner − outer.
pub struct ContactModel<'a> {
    /// The load–deflection law of every ball.
    pub law: &'a ContactLaw,
    /// The balls' offsets and the spall windows of the current segment.
    pub balls: &'a BallSet,
    /// The bearing's spalls (none for a healthy bearing).
    pub spalls: &'a [Spall],
    /// The waviness of races and balls.
    pub waviness: &'a Waviness,
    /// The cage and ball-spin angles in time.
    pub kin: &'a Kinematics,
    sum: ForceSum,
}

impl<'a> ContactModel<'a> {
    /// Borrows the parts and decides once how the force is summed (Hertz n = 3/2, another
    /// exponent, or depths varying along the path: the ball-path profile with a ball in a
    /// spall window, or waviness).
    // Built at every communication step: inlined, so the model is built in place, not copied.
    #[inline(always)]
    pub fn new(
        law: &'a ContactLaw,
        balls: &'a BallSet,
        spalls: &'a [Spall],
        waviness: &'a Waviness,
        kin: &'a Kinematics,
    ) -> ContactModel<'a> {
        let path = balls
            .windowed
            .iter()
            .any(|w| spalls[w.spall].profile == SpallProfile::BallPath);
        let sum = if path || !waviness.is_round() {
            ForceSum::Varying
        } else if law.exponent == 1.5 {
            ForceSum::Hertz
        } else {
            ForceSum::Law
        };
        ContactModel {
            law,
            balls,
            spalls,
            waviness,
            kin,
            sum,
        }
    }
}

impl ContactModel<'_> {
    /// (fx, fy) only: the right-hand side's call, inlined into it (the call, its prologue and
    /// the model's fields spilled for it cost more than the sum over a pair of balls). The
    /// Hertz sum runs on `isa`, the caller's instruction set.
    #[inline(always)]
    pub fn force(&self, isa: Isa, t: f64, dx: f64, dy: f64) -> (f64, f64) {
        self.force_with_cage(isa, t, self.cage_sin_cos(t), dx, dy)
    }

    /// The same with the cage angle's (sin, cos) at `t` already computed.
    #[inline(always)]
    pub fn force_with_cage(
        &self,
        isa: Isa,
        t: f64,
        cage: (f64, f64),
        dx: f64,
        dy: f64,
    ) -> (f64, f64) {
        if self.sum == ForceSum::Varying {
            let c = self.detail(t, dx, dy);
            return (c.fx, c.fy);
        }
        let l = self.cage_frame_loads::<false>(isa, cage, dx, dy);
        (l.fx, l.fy)
    }

    /// (sin, cos) of the cage angle at `t`.
    #[inline(always)]
    pub fn cage_sin_cos(&self, t: f64) -> (f64, f64) {
        trig::sin_cos(self.kin.cage_at(t))
    }

    /// Force and ball-load statistics without the stiffness: the outputs' call. Computed as the
    /// right-hand side computes the force, so contact.fx/fy are the force that was integrated.
    #[inline(always)]
    pub fn loads(&self, isa: Isa, t: f64, dx: f64, dy: f64) -> BallLoads {
        if self.sum == ForceSum::Varying {
            let c = self.detail(t, dx, dy);
            return BallLoads {
                fx: c.fx,
                fy: c.fy,
                max_ball_load: c.max_ball_load,
                loaded_balls: c.loaded_balls,
            };
        }
        self.cage_frame_loads::<true>(isa, self.cage_sin_cos(t), dx, dy)
    }

    /// The sum over the balls with depths constant over the segment (all but the ball-path
    /// profile inside its window and waviness).
    #[inline(always)]
    fn cage_frame_loads<const STATS: bool>(
        &self,
        isa: Isa,
        cage: (f64, f64),
        dx: f64,
        dy: f64,
    ) -> BallLoads {
        let (s, c) = cage;
        // Rotate the displacement into the cage frame once; each ball then needs two products.
        let (u, v) = (dx * c + dy * s, dy * c - dx * s);
        let quads = &self.balls.quads;
        // The load constant (Hertz: K; the law's sum is in newtons already) goes into the
        // rotation back to x, y, so the force is two fused operations after the sums arrive:
        // it is on the critical path of every stage.
        let (h, k) = if self.sum == ForceSum::Hertz {
            let h = isa.hertz_sum::<STATS>(quads, u, v, self.law.clearance_m);
            (h, self.law.stiffness)
        } else {
            (law_sum_quads::<STATS>(quads, self.law, u, v), 1.0)
        };
        let (kc, ks) = (k * c, k * s);
        BallLoads {
            fx: h.fu.mul_add(kc, -(h.fv * ks)),
            fy: h.fu.mul_add(ks, h.fv * kc),
            max_ball_load: h.max_q * k,
            loaded_balls: h.loaded,
        }
    }

    /// Forces plus ball-load statistics and the tangent stiffness (outputs, equilibrium, FMI).
    pub fn detail(&self, t: f64, dx: f64, dy: f64) -> ContactForce {
        let (s, c) = trig::sin_cos(self.kin.cage_at(t));
        let mut out = ContactForce::default();
        for j in 0..self.balls.len() {
            let (cos_off, sin_off, _) = self.balls.ball(j);
            let cj = c * cos_off - s * sin_off;
            let sj = s * cos_off + c * sin_off;
            let delta = dx * cj + dy * sj - self.law.clearance_m - self.depth_at(j, t);
            if delta > 0.0 {
                let q = self.law.load(delta);
                let k = self.law.load_slope(delta);
                out.fx += q * cj;
                out.fy += q * sj;
                out.max_ball_load = out.max_ball_load.max(q);
                out.loaded_balls += 1;
                out.stiffness[0][0] += k * cj * cj;
                out.stiffness[0][1] += k * cj * sj;
                out.stiffness[1][1] += k * sj * sj;
            }
        }
        out.stiffness[1][0] = out.stiffness[0][1];
        out
    }

    /// Deflection of every ball (for per-ball output).
    pub fn ball_deflections(&self, t: f64, dx: f64, dy: f64, out: &mut Vec<f64>) {
        let (s, c) = trig::sin_cos(self.kin.cage_at(t));
        out.clear();
        for j in 0..self.balls.len() {
            let (cos_off, sin_off, _) = self.balls.ball(j);
            let cj = c * cos_off - s * sin_off;
            let sj = s * cos_off + c * sin_off;
            out.push(dx * cj + dy * sj - self.law.clearance_m - self.depth_at(j, t));
        }
    }

    /// Depth felt by ball j at time t: the segment's constant, or the ball-path profile, plus
    /// the relief of waviness.
    #[inline]
    fn depth_at(&self, j: usize, t: f64) -> f64 {
        if self.sum != ForceSum::Varying {
            return self.balls.ball(j).2;
        }
        let spalls = self
            .balls
            .windowed
            .iter()
            .filter(|w| w.ball == j)
            .fold(0.0, |d, w| {
                let sp = &self.spalls[w.spall];
                d + match sp.profile {
                    SpallProfile::BallPath => sp.depth(
                        w.facing,
                        sp.relative_angle(self.kin, self.balls.offset[j], t),
                    ),
                    SpallProfile::Rectangular => w.depth,
                }
            });
        if self.waviness.is_round() {
            return spalls;
        }
        let phi = self.kin.cage_at(t) + self.balls.offset[j];
        spalls + self.waviness.relief(self.kin, j, phi, t)
    }
}
