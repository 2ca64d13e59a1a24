//! Right-hand sides (MODEL.md §1, eq. 3.1): the 6-DOF rig (RollingBearing) and the 4-DOF force
//! element whose inner race follows a journal motion given from outside (BearingElement).

use super::contact::{BallSet, ContactLaw, ContactModel};
use super::fault::Spall;
use super::kinematics::Kinematics;
use crate::solver::System;
use serde::{Deserialize, Serialize};

/// Mass, stiffness and damping of one body.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BodyProps {
    pub mass: f64,
    pub stiffness: f64,
    pub damping: f64,
}

impl BodyProps {
    /// 1/m: the right-hand side multiplies (a division costs ~15 cycles of latency).
    #[inline(always)]
    pub fn inv_mass(&self) -> f64 {
        1.0 / self.mass
    }
}

/// The constant physical description shared by both models.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Structure {
    pub inner: BodyProps,
    pub outer: BodyProps,
    pub resonator: BodyProps,
    pub law: ContactLaw,
    pub spall: Option<Spall>,
    /// m_u e of the rotating unbalance on the shaft (kg·m).
    pub unbalance_kg_m: f64,
}

/// What drives the right-hand side over a span of constant inputs.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Drive {
    pub load_x: f64,
    pub load_y: f64,
    /// Journal position at `journal_t` and its velocity (BearingElement).
    pub journal_t: f64,
    pub journal_x: f64,
    pub journal_y: f64,
    pub journal_vx: f64,
    pub journal_vy: f64,
}

impl Drive {
    #[inline]
    pub fn journal_at(&self, t: f64) -> (f64, f64) {
        let dt = t - self.journal_t;
        (
            self.journal_x + self.journal_vx * dt,
            self.journal_y + self.journal_vy * dt,
        )
    }
}

/// Everything a right-hand side reads: borrowed, so the integrator can be borrowed mutably.
pub struct Rhs<'a> {
    pub structure: &'a Structure,
    pub kin: &'a Kinematics,
    pub balls: &'a BallSet,
    pub drive: &'a Drive,
    /// 1/m of inner race, housing and resonator.
    inv_mass: [f64; 3],
}

impl<'a> Rhs<'a> {
    pub fn new(
        structure: &'a Structure,
        kin: &'a Kinematics,
        balls: &'a BallSet,
        drive: &'a Drive,
    ) -> Rhs<'a> {
        let inv_mass = [
            structure.inner.inv_mass(),
            structure.outer.inv_mass(),
            structure.resonator.inv_mass(),
        ];
        Rhs {
            structure,
            kin,
            balls,
            drive,
            inv_mass,
        }
    }

    #[inline]
    pub fn contact(&self) -> ContactModel<'_> {
        ContactModel {
            law: &self.structure.law,
            balls: self.balls,
            spall: self.structure.spall.as_ref(),
            kin: self.kin,
        }
    }

    /// Housing and resonator accelerations given the contact force on the outer race.
    /// Layout of `pos`/`vel`: [x_o, y_o, x_r, y_r].
    #[inline(always)]
    fn housing(&self, pos: [f64; 4], vel: [f64; 4], f: (f64, f64)) -> [f64; 4] {
        let (o, r) = (&self.structure.outer, &self.structure.resonator);
        let rel =
            |k: usize| r.damping * (vel[k + 2] - vel[k]) + r.stiffness * (pos[k + 2] - pos[k]);
        let (rx, ry) = (rel(0), rel(1));
        [
            (f.0 - o.damping * vel[0] - o.stiffness * pos[0] + rx) * self.inv_mass[1],
            (f.1 - o.damping * vel[1] - o.stiffness * pos[1] + ry) * self.inv_mass[1],
            -rx * self.inv_mass[2],
            -ry * self.inv_mass[2],
        ]
    }

    /// External force on the shaft: the constant load plus the rotating unbalance.
    #[inline]
    pub fn shaft_load(&self, t: f64) -> (f64, f64) {
        let u = self.structure.unbalance_kg_m;
        if u == 0.0 {
            return (self.drive.load_x, self.drive.load_y);
        }
        let w = self.kin.shaft_speed;
        let (s, c) = super::trig::sin_cos(self.kin.shaft_at(t));
        (
            self.drive.load_x + u * w * w * c,
            self.drive.load_y + u * w * w * s,
        )
    }
}

/// Rig state layout: [x_i, y_i, x_o, y_o, x_r, y_r, then the six velocities].
pub const RIG_STATES: usize = 12;
/// Element state layout: [x_o, y_o, x_r, y_r, then the four velocities].
pub const ELEMENT_STATES: usize = 8;

/// The 6-DOF rig.
pub struct RigRhs<'a>(pub Rhs<'a>);

impl System<RIG_STATES> for RigRhs<'_> {
    #[inline(always)]
    fn rhs(&self, t: f64, y: &[f64; RIG_STATES], dy: &mut [f64; RIG_STATES]) {
        let s = &self.0;
        let f = s.contact().force(t, y[0] - y[2], y[1] - y[3]);
        let (fx_ext, fy_ext) = s.shaft_load(t);
        let i = &s.structure.inner;
        dy[..6].copy_from_slice(&y[6..]);
        dy[6] = (fx_ext - i.damping * y[6] - i.stiffness * y[0] - f.0) * s.inv_mass[0];
        dy[7] = (fy_ext - i.damping * y[7] - i.stiffness * y[1] - f.1) * s.inv_mass[0];
        let a = s.housing([y[2], y[3], y[4], y[5]], [y[8], y[9], y[10], y[11]], f);
        dy[8..12].copy_from_slice(&a);
    }
}

/// The force element: the inner race moves with the journal.
pub struct ElementRhs<'a>(pub Rhs<'a>);

impl System<ELEMENT_STATES> for ElementRhs<'_> {
    #[inline]
    fn rhs(&self, t: f64, y: &[f64; ELEMENT_STATES], dy: &mut [f64; ELEMENT_STATES]) {
        let s = &self.0;
        let (jx, jy) = s.drive.journal_at(t);
        let f = s.contact().force(t, jx - y[0], jy - y[1]);
        dy[..4].copy_from_slice(&y[4..]);
        let a = s.housing([y[0], y[1], y[2], y[3]], [y[4], y[5], y[6], y[7]], f);
        dy[4..8].copy_from_slice(&a);
    }
}

/// Acceleration of the resonator (the sensor) from positions and velocities of housing and resonator.
pub fn resonator_acceleration(
    r: &BodyProps,
    pos_o: (f64, f64),
    pos_r: (f64, f64),
    vel_o: (f64, f64),
    vel_r: (f64, f64),
) -> (f64, f64) {
    (
        -(r.damping * (vel_r.0 - vel_o.0) + r.stiffness * (pos_r.0 - pos_o.0)) / r.mass,
        -(r.damping * (vel_r.1 - vel_o.1) + r.stiffness * (pos_r.1 - pos_o.1)) / r.mass,
    )
}
