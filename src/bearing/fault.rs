//! Localized spalls: where they are, when a ball is over one, and how deep the ball drops
//! (docs/model.md §4). A ball of radius R_b cannot reach the bottom of a narrow spall, so the felt
//! depth is limited by the sagittas of ball and race over the half-width.

use super::geometry::{BearingGeometry, reduce_angle, wrap_pi};
use super::kinematics::{Kinematics, next_crossing};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Which surface carries the spall (the `fault.location` parameter, typed).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum FaultLocation {
    /// A healthy bearing.
    None,
    /// On the outer race, fixed in the housing.
    OuterRace,
    /// On the inner race, turning with the shaft.
    InnerRace,
    /// 0-based index of the ball that carries the spall.
    Ball(usize),
}

/// How the depth a ball feels varies across the spall (the `fault.profile` parameter, typed).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum SpallProfile {
    /// Full effective depth across the window, sharp edges (the chapter).
    Rectangular,
    /// The depth follows the ball over the edges: continuous.
    BallPath,
}

/// Size and place of a spall as the user gives it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SpallSpec {
    /// The surface that carries it.
    pub location: FaultLocation,
    /// Circumferential width W (m).
    pub width_m: f64,
    /// Depth D (m).
    pub depth_m: f64,
    /// Outer: centre angle; inner: centre angle at t = 0 (rad).
    pub angle_rad: f64,
    /// The depth profile across the window.
    pub profile: SpallProfile,
}

/// Which race a spall on a ball currently faces, or the race that carries a race spall.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Facing {
    /// The inner race.
    Inner,
    /// The outer race.
    Outer,
}

/// The spall prepared for the contact model: angular windows and effective depths.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Spall {
    /// The surface that carries it.
    pub location: FaultLocation,
    /// The depth profile across the window.
    pub profile: SpallProfile,
    /// Half-width of the window in the carrier's angle (race angle, or ball spin angle).
    pub half_angle: f64,
    /// Radius of the surface that carries the spall (r_o, r_i or R_b): arc length = radius × angle.
    pub carrier_radius_m: f64,
    /// Effective depth (m) against the inner race: D, or less where the ball cannot reach the
    /// bottom (the sagittas of ball and race over the half-width).
    pub depth_inner_m: f64,
    /// Effective depth (m) against the outer race, limited alike.
    pub depth_outer_m: f64,
    /// Relative curvature (1/m) against the inner race for the `BallPath` profile:
    /// h(u) = u²/2 · curvature, (1/R_b + 1/r_i)/2.
    pub path_curvature_inner: f64,
    /// Relative curvature (1/m) against the outer race, (1/R_b − 1/r_o)/2.
    pub path_curvature_outer: f64,
    /// The window's centre (rad, reduced): for an outer-race spall its angle in the housing,
    /// for an inner-race spall its angle on the shaft (where it is at t = 0).
    pub centre_rad: f64,
    /// The row (0-based) whose raceway carries a race spall, or whose ball carries a ball
    /// spall: only that row's balls meet it (docs/model.md §3b).
    pub row: usize,
}

/// Sagitta of a circle of radius r over a half-chord x.
pub fn sagitta(r: f64, x: f64) -> f64 {
    r - (r * r - x * x).sqrt()
}

impl Spall {
    /// The spall of `spec` in `geometry`; `None` for a healthy bearing.
    pub fn new(geometry: &BearingGeometry, spec: &SpallSpec) -> Option<Spall> {
        if spec.location == FaultLocation::None {
            return None;
        }
        let rb = geometry.ball_radius_m();
        let (ro, ri) = (
            geometry.outer_race_radius_m(),
            geometry.inner_race_radius_m(),
        );
        let x = 0.5 * spec.width_m;
        let ball_sag = sagitta(rb, x);
        // Concave outer race: its sagitta subtracts; convex inner race: it adds.
        let depth_outer = spec.depth_m.min(ball_sag - sagitta(ro, x));
        let depth_inner = spec.depth_m.min(ball_sag + sagitta(ri, x));
        let (half_angle, carrier) = match spec.location {
            FaultLocation::OuterRace => (x / ro, ro),
            FaultLocation::InnerRace => (x / ri, ri),
            FaultLocation::Ball(_) => (x / rb, rb),
            FaultLocation::None => unreachable!(),
        };
        Some(Spall {
            location: spec.location,
            profile: spec.profile,
            half_angle,
            carrier_radius_m: carrier,
            depth_inner_m: depth_inner,
            depth_outer_m: depth_outer,
            path_curvature_inner: 0.5 * (1.0 / rb + 1.0 / ri),
            path_curvature_outer: 0.5 * (1.0 / rb - 1.0 / ro),
            centre_rad: reduce_angle(spec.angle_rad),
            row: 0,
        })
    }

    /// The same spall on row `row` (0-based) of a double-row bearing.
    pub fn on_row(self, row: usize) -> Spall {
        Spall { row, ..self }
    }

    /// The carrier angle (rad, not wrapped) at `t` of the ball with jittered offset `offset`,
    /// measured from the window's centre (its rate is [`Spall::relative_rate`]). For a ball
    /// spall that is the spin angle (facing inner at 0).
    #[inline]
    pub fn relative_angle(&self, kin: &Kinematics, offset: f64, t: f64) -> f64 {
        match self.location {
            FaultLocation::OuterRace => kin.cage_at(t) + offset - self.centre_rad,
            FaultLocation::InnerRace => kin.cage_at(t) + offset - kin.shaft_at(t) - self.centre_rad,
            FaultLocation::Ball(_) => kin.spin_at(t),
            FaultLocation::None => 0.0,
        }
    }

    /// d/dt of [`Spall::relative_angle`] (rad/s): the cage speed over an outer-race spall, the
    /// cage speed less the shaft speed over an inner-race spall, the spin speed on a ball.
    pub fn relative_rate(&self, kin: &Kinematics) -> f64 {
        match self.location {
            FaultLocation::OuterRace => kin.cage_speed,
            FaultLocation::InnerRace => kin.cage_speed - kin.shaft_speed,
            FaultLocation::Ball(_) => kin.spin_speed,
            FaultLocation::None => 0.0,
        }
    }

    /// Whether a ball at this relative angle is over the spall, and against which race.
    #[inline]
    pub fn window(&self, relative: f64) -> Option<Facing> {
        match self.location {
            FaultLocation::OuterRace => {
                (wrap_pi(relative).abs() < self.half_angle).then_some(Facing::Outer)
            }
            FaultLocation::InnerRace => {
                (wrap_pi(relative).abs() < self.half_angle).then_some(Facing::Inner)
            }
            FaultLocation::Ball(_) => {
                if wrap_pi(relative).abs() < self.half_angle {
                    Some(Facing::Inner)
                } else if wrap_pi(relative - PI).abs() < self.half_angle {
                    Some(Facing::Outer)
                } else {
                    None
                }
            }
            FaultLocation::None => None,
        }
    }

    /// Depth felt by a ball inside the window facing `facing`, at this relative angle.
    #[inline]
    pub fn depth(&self, facing: Facing, relative: f64) -> f64 {
        let full = match facing {
            Facing::Inner => self.depth_inner_m,
            Facing::Outer => self.depth_outer_m,
        };
        match self.profile {
            SpallProfile::Rectangular => full,
            SpallProfile::BallPath => {
                let centre =
                    if facing == Facing::Outer && matches!(self.location, FaultLocation::Ball(_)) {
                        PI
                    } else {
                        0.0
                    };
                let from_edge = (self.half_angle - wrap_pi(relative - centre).abs()).max(0.0)
                    * self.carrier_radius_m;
                let curvature = match facing {
                    Facing::Inner => self.path_curvature_inner,
                    Facing::Outer => self.path_curvature_outer,
                };
                full.min(from_edge * from_edge * curvature)
            }
        }
    }

    /// The angles (relative to the window's centre) where a ball enters or leaves a window.
    pub fn edges(&self) -> impl Iterator<Item = f64> + '_ {
        let h = self.half_angle;
        let n = if matches!(self.location, FaultLocation::Ball(_)) {
            4
        } else {
            2
        };
        [-h, h, PI - h, PI + h].into_iter().take(n)
    }

    /// The next time after `t` a ball with this offset crosses a window edge.
    pub fn next_edge(&self, kin: &Kinematics, offset: f64, t: f64) -> f64 {
        let rel = self.relative_angle(kin, offset, t);
        let rate = self.relative_rate(kin);
        // Skip a crossing within 1e-9 of the half-width ahead: it is the one just processed.
        let gap = 1e-9 * self.half_angle;
        self.edges()
            .map(|e| next_crossing(t, rel, rate, e, gap))
            .fold(f64::INFINITY, f64::min)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spall(location: FaultLocation, w: f64, d: f64) -> Spall {
        let spec = SpallSpec {
            location,
            width_m: w,
            depth_m: d,
            angle_rad: PI / 2.0,
            profile: SpallProfile::Rectangular,
        };
        Spall::new(&BearingGeometry::CHAPTER_1204, &spec).unwrap()
    }

    #[test]
    fn table_3_2_spalls_are_deeper_than_the_ball_can_drop() {
        // OR3: W = 1 mm, D = 0.75 mm; the ball drops only C_dr − C_do ≈ 29 µm.
        let s = spall(FaultLocation::OuterRace, 1.0e-3, 0.75e-3);
        assert!(
            (s.depth_outer_m - 29.27e-6).abs() < 0.05e-6,
            "{}",
            s.depth_outer_m
        );
        let s = spall(FaultLocation::InnerRace, 1.0e-3, 0.75e-3);
        assert!(
            (s.depth_inner_m - 44.44e-6).abs() < 0.05e-6,
            "{}",
            s.depth_inner_m
        );
    }

    #[test]
    fn a_centre_of_any_size_is_where_its_direction_points() {
        // fault.angle = 1e15 rad (ulp 0.125 rad) used to be subtracted from the ball angles
        // as it was: the spall window's position was lost in rounding.
        let mut spec = SpallSpec {
            location: FaultLocation::OuterRace,
            width_m: 1.0e-3,
            depth_m: 0.75e-3,
            angle_rad: 1e15,
            profile: SpallProfile::Rectangular,
        };
        let far = Spall::new(&BearingGeometry::CHAPTER_1204, &spec).unwrap();
        spec.angle_rad = 1e15f64.sin().atan2(1e15f64.cos());
        let near = Spall::new(&BearingGeometry::CHAPTER_1204, &spec).unwrap();
        assert_eq!(far, near);
    }

    #[test]
    fn shallow_spall_limits_the_depth() {
        let s = spall(FaultLocation::OuterRace, 1.0e-3, 5e-6);
        assert_eq!(s.depth_outer_m, 5e-6);
    }

    #[test]
    fn ball_path_profile_rises_from_zero_at_the_edges() {
        let mut s = spall(FaultLocation::OuterRace, 1.0e-3, 0.75e-3);
        s.profile = SpallProfile::BallPath;
        assert!(s.depth(Facing::Outer, s.half_angle) < 1e-20);
        // At the centre the parabola u²/2·(1/R_b − 1/r_o) is the sagitta difference to 1 %.
        assert!((s.depth(Facing::Outer, 0.0) - s.depth_outer_m).abs() < 0.01 * s.depth_outer_m);
        let near_edge = s.depth(Facing::Outer, 0.9 * s.half_angle);
        assert!(near_edge > 0.0 && near_edge < s.depth_outer_m);
    }

    #[test]
    fn ball_spall_faces_inner_at_zero_spin_and_outer_at_pi() {
        let s = spall(FaultLocation::Ball(0), 0.5e-3, 0.5e-3);
        assert_eq!(s.window(0.0), Some(Facing::Inner));
        assert_eq!(s.window(PI), Some(Facing::Outer));
        assert_eq!(s.window(PI / 2.0), None);
        assert!(s.depth_inner_m > s.depth_outer_m);
    }
}
