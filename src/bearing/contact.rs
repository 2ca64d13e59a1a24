//! Ball deflections, load-zone switching and the total contact force (MODEL.md §3).
//!
//! This is the hot path of every right-hand side: one sin/cos of the cage angle per call, each
//! ball's direction by rotating its stored offset, and δ·√δ instead of powf for n = 3/2.

use super::fault::{Facing, Spall, SpallProfile};
use super::kinematics::Kinematics;
use serde::{Deserialize, Serialize};

/// Load–deflection law Q = K δⁿ of one ball with radial clearance g.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ContactLaw {
    /// K (N/m^n).
    pub stiffness: f64,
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
        self.exponent * self.stiffness * delta.powf(self.exponent - 1.0)
    }
}

/// Every ball's angular offset from the cage angle, φ_j − θ_c = 2π(j−1)/N + ε_j, with its
/// cosine and sine, and what the spall does to it in the current integration segment.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BallSet {
    pub offset: Vec<f64>,
    cos_offset: Vec<f64>,
    sin_offset: Vec<f64>,
    /// Depth felt by each ball (constant over a segment for the rectangular profile).
    depth: Vec<f64>,
    /// Balls inside the spall window during the current segment, and what they face.
    windowed: Vec<(usize, Facing)>,
}

impl BallSet {
    pub fn new(n_balls: usize) -> BallSet {
        let mut b = BallSet {
            offset: vec![0.0; n_balls],
            cos_offset: vec![1.0; n_balls],
            sin_offset: vec![0.0; n_balls],
            depth: vec![0.0; n_balls],
            windowed: Vec::with_capacity(4),
        };
        for j in 0..n_balls {
            b.set_offset(j, std::f64::consts::TAU * j as f64 / n_balls as f64);
        }
        b
    }

    pub fn len(&self) -> usize {
        self.offset.len()
    }

    pub fn is_empty(&self) -> bool {
        self.offset.is_empty()
    }

    pub fn set_offset(&mut self, j: usize, offset: f64) {
        self.offset[j] = offset;
        let (s, c) = offset.sin_cos();
        self.sin_offset[j] = s;
        self.cos_offset[j] = c;
    }

    /// Decides which balls are over the spall for a segment by looking at its time `t_probe`
    /// (the segment's midpoint: never ambiguous at an edge).
    pub fn classify(&mut self, spall: Option<&Spall>, kin: &Kinematics, t_probe: f64) {
        self.windowed.clear();
        self.depth.iter_mut().for_each(|d| *d = 0.0);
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
                self.depth[j] = sp.depth(facing, rel);
            }
        }
    }
}

/// Total force of the balls on the outer race, and what else callers may want.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ContactForce {
    pub fx: f64,
    pub fy: f64,
    pub max_ball_load: f64,
    pub loaded_balls: u32,
    /// ∂(fx, fy)/∂(x_i − x_o, y_i − y_o): [[∂fx/∂x, ∂fx/∂y], [∂fy/∂x, ∂fy/∂y]].
    pub stiffness: [[f64; 2]; 2],
}

/// The ball set with the law: computes forces for a relative displacement (dx, dy) = inner − outer.
pub struct ContactModel<'a> {
    pub law: &'a ContactLaw,
    pub balls: &'a BallSet,
    pub spall: Option<&'a Spall>,
    pub kin: &'a Kinematics,
}

impl ContactModel<'_> {
    /// (fx, fy) only: the right-hand side's call.
    #[inline]
    pub fn force(&self, t: f64, dx: f64, dy: f64) -> (f64, f64) {
        let b = self.balls;
        let (s, c) = self.kin.cage_at(t).sin_cos();
        let path_depths = self.path_depths(t);
        let g = self.law.clearance_m;
        let (mut fx, mut fy) = (0.0, 0.0);
        for j in 0..b.len() {
            let cj = c * b.cos_offset[j] - s * b.sin_offset[j];
            let sj = s * b.cos_offset[j] + c * b.sin_offset[j];
            let depth = if path_depths.is_some() {
                self.depth_at(j, t)
            } else {
                b.depth[j]
            };
            let delta = dx * cj + dy * sj - g - depth;
            if delta > 0.0 {
                let q = self.law.load(delta);
                fx += q * cj;
                fy += q * sj;
            }
        }
        (fx, fy)
    }

    /// Forces plus ball-load statistics and the tangent stiffness (outputs, equilibrium, FMI).
    pub fn detail(&self, t: f64, dx: f64, dy: f64) -> ContactForce {
        let b = self.balls;
        let (s, c) = self.kin.cage_at(t).sin_cos();
        let mut out = ContactForce::default();
        for j in 0..b.len() {
            let cj = c * b.cos_offset[j] - s * b.sin_offset[j];
            let sj = s * b.cos_offset[j] + c * b.sin_offset[j];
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
        let b = self.balls;
        let (s, c) = self.kin.cage_at(t).sin_cos();
        out.clear();
        for j in 0..b.len() {
            let cj = c * b.cos_offset[j] - s * b.sin_offset[j];
            let sj = s * b.cos_offset[j] + c * b.sin_offset[j];
            out.push(dx * cj + dy * sj - self.law.clearance_m - self.depth_at(j, t));
        }
    }

    #[inline]
    fn path_depths(&self, _t: f64) -> Option<()> {
        match self.spall {
            Some(sp) if sp.profile == SpallProfile::BallPath && !self.balls.windowed.is_empty() => {
                Some(())
            }
            _ => None,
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
            _ => self.balls.depth[j],
        }
    }
}
