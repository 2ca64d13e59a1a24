//! Ball deflections, load-zone switching and the total contact force (docs/model.md §3).
//!
//! This is the hot path of every right-hand side: one sin/cos of the cage angle per call, each
//! ball's direction by rotating its stored offset, and δ·√δ instead of powf for n = 3/2.

use super::fault::{Facing, Spall, SpallProfile};
use super::kinematics::Kinematics;
use super::trig;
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

/// Every ball's angular offset from the cage angle, φ_j − θ_c = 2π(j−1)/N + ε_j, with its
/// cosine and sine, and what the spall does to it in the current integration segment.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BallSet {
    /// φ_j − θ_c (rad) of each ball, ball 1 first: the even spacing plus the slip jitter.
    pub offset: Vec<f64>,
    quads: Vec<BallQuad>,
    /// Balls inside the spall window during the current segment, and what they face.
    windowed: Vec<(usize, Facing)>,
}

impl BallSet {
    /// `n_balls` evenly spaced balls (no jitter), none in a spall.
    pub fn new(n_balls: usize) -> BallSet {
        let pad = BallQuad {
            cos: [0.0; 4],
            sin: [0.0; 4],
            depth: [NEVER_TOUCHES; 4],
        };
        let mut b = BallSet {
            offset: vec![0.0; n_balls],
            quads: vec![pad; n_balls.div_ceil(4)],
            windowed: Vec::with_capacity(4),
        };
        for j in 0..n_balls {
            b.set_offset(j, std::f64::consts::TAU * j as f64 / n_balls as f64);
            b.set_depth(j, 0.0);
        }
        b
    }

    /// The number of balls.
    pub fn len(&self) -> usize {
        self.offset.len()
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

    /// Checks a ball set restored from bytes: `n` balls with finite offsets, the quads holding
    /// their sines and cosines (and never-touching padding), depths only where a ball is over
    /// the spall, none deeper than it. The reason when not.
    pub fn check_restored(&self, n: usize, spall: Option<&Spall>) -> Result<(), String> {
        if self.offset.len() != n || self.quads.len() != n.div_ceil(4) || self.windowed.len() > n {
            return Err(format!(
                "the ball set has {} offsets and {} quads, for {n} balls",
                self.offset.len(),
                self.quads.len()
            ));
        }
        let deepest = spall.map_or(0.0, |s| s.depth_inner_m.max(s.depth_outer_m));
        for j in 0..4 * self.quads.len() {
            let (c, s, depth) = self.ball(j);
            let ok = if j < n {
                let (sin, cos) = self.offset[j].sin_cos();
                let windowed = self.windowed.iter().any(|w| w.0 == j);
                self.offset[j].is_finite()
                    && c == cos
                    && s == sin
                    && if windowed {
                        (0.0..=deepest).contains(&depth)
                    } else {
                        depth == 0.0
                    }
            } else {
                c == 0.0 && s == 0.0 && depth == NEVER_TOUCHES
            };
            if !ok {
                return Err(format!("ball {} of the ball set is inconsistent", j + 1));
            }
        }
        if spall.is_none() && !self.windowed.is_empty() {
            return Err("the ball set has balls over a spall the bearing does not have".into());
        }
        Ok(())
    }

    /// Whether ball `j` (0-based) is over the spall in the current segment.
    pub fn is_windowed(&self, j: usize) -> bool {
        self.windowed.iter().any(|w| w.0 == j)
    }

    /// Takes ball `j` off the spall for the current segment: it rolls as a healthy ball (a
    /// ball spall whose track misses the contact, docs/model.md "The rig around the bearing").
    pub fn release(&mut self, j: usize) {
        self.windowed.retain(|w| w.0 != j);
        self.set_depth(j, 0.0);
    }

    /// Decides which balls are over the spall for a segment by looking at its time `t_probe`
    /// (the segment's midpoint: never ambiguous at an edge).
    pub fn classify(&mut self, spall: Option<&Spall>, kin: &Kinematics, t_probe: f64) {
        self.windowed.clear();
        for j in 0..self.len() {
            self.set_depth(j, 0.0);
        }
        let Some(sp) = spall else { return };
        for j in 0..self.len() {
            if let super::fault::FaultLocation::Ball(k) = sp.location
                && k != j
            {
                continue;
            }
            let rel = sp.relative_angle(kin, self.offset[j], t_probe);
            if let Some(facing) = sp.window(rel) {
                self.windowed.push((j, facing));
                self.set_depth(j, sp.depth(facing, rel));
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
    /// The ball-path profile with a ball inside its window: depth varies along the path.
    BallPath,
}

/// The ball set with the law: computes forces for a relative displacement (dx, dy) = inner − outer.
pub struct ContactModel<'a> {
    /// The load–deflection law of every ball.
    pub law: &'a ContactLaw,
    /// The balls' offsets and the spall window of the current segment.
    pub balls: &'a BallSet,
    /// The spall, if the bearing has one.
    pub spall: Option<&'a Spall>,
    /// The cage and ball-spin angles in time.
    pub kin: &'a Kinematics,
    sum: ForceSum,
}

impl<'a> ContactModel<'a> {
    /// Borrows the parts and decides once how the force is summed (Hertz n = 3/2, another
    /// exponent, or the ball-path profile with a ball in the spall window).
    // Built at every communication step: inlined, so the model is built in place, not copied.
    #[inline(always)]
    pub fn new(
        law: &'a ContactLaw,
        balls: &'a BallSet,
        spall: Option<&'a Spall>,
        kin: &'a Kinematics,
    ) -> ContactModel<'a> {
        let path = matches!(spall, Some(sp) if sp.profile == SpallProfile::BallPath)
            && !balls.windowed.is_empty();
        let sum = if path {
            ForceSum::BallPath
        } else if law.exponent == 1.5 {
            ForceSum::Hertz
        } else {
            ForceSum::Law
        };
        ContactModel {
            law,
            balls,
            spall,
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
        if self.sum == ForceSum::BallPath {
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
        if self.sum == ForceSum::BallPath {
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
    /// profile inside its window).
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

    /// Depth felt by ball j at time t: the segment's constant, or the ball-path profile.
    #[inline]
    fn depth_at(&self, j: usize, t: f64) -> f64 {
        match self.spall {
            Some(sp) if sp.profile == SpallProfile::BallPath => {
                match self.balls.windowed.iter().find(|(k, _)| *k == j) {
                    Some(&(_, facing)) => {
                        sp.depth(facing, sp.relative_angle(self.kin, self.balls.offset[j], t))
                    }
                    None => 0.0,
                }
            }
            _ => self.balls.ball(j).2,
        }
    }
}
