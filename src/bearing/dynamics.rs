//! Right-hand sides (docs/model.md §1, eq. 3.1): the 6-DOF rig (RollingBearing) and the 4-DOF force
//! element whose inner race follows a journal motion given from outside (BearingElement).

use super::contact::{BallSet, ContactLaw, ContactModel};
use super::fault::Spall;
use super::kinematics::Kinematics;
use super::xy::Xy;
use crate::simd::Isa;
use crate::solver::{STAGES, System};
use serde::{Deserialize, Serialize};
use std::cell::Cell;

/// Mass, stiffness and damping of one body.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BodyProps {
    /// m (kg).
    pub mass: f64,
    /// k (N/m): of the shaft support (inner), the housing's mount (outer), or the resonator's
    /// spring to the housing.
    pub stiffness: f64,
    /// c (N·s/m), acting like the stiffness.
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
    /// Shaft and inner race on the shaft support (driven by the journal in BearingElement, so
    /// unused there).
    pub inner: BodyProps,
    /// Housing and outer race on their mount.
    pub outer: BodyProps,
    /// The sensor's resonator, mounted on the housing.
    pub resonator: BodyProps,
    /// Every ball's load–deflection law.
    pub law: ContactLaw,
    /// The localized fault, if any.
    pub spall: Option<Spall>,
    /// m_u e of the rotating unbalance on the shaft (kg·m).
    pub unbalance_kg_m: f64,
}

/// What drives the right-hand side over a span of constant inputs.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Drive {
    /// External load on the inner race, x (N; RollingBearing's `load.x`).
    pub load_x: f64,
    /// External load on the inner race, y (N; RollingBearing's `load.y`).
    pub load_y: f64,
    /// Journal position at `journal_t` and its velocity (BearingElement).
    pub journal_t: f64,
    /// Journal x (m) at `journal_t`.
    pub journal_x: f64,
    /// Journal y (m) at `journal_t`.
    pub journal_y: f64,
    /// Journal velocity x (m/s), held from `journal_t`.
    pub journal_vx: f64,
    /// Journal velocity y (m/s), held from `journal_t`.
    pub journal_vy: f64,
}

impl Drive {
    /// The journal position (m) at time `t` on the model's clock: linear from `journal_t`.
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
    /// Bodies, contact law and spall.
    pub structure: &'a Structure,
    /// The angles in time.
    pub kin: &'a Kinematics,
    /// The balls' offsets and spall window.
    pub balls: &'a BallSet,
    /// Loads or journal motion in force.
    pub drive: &'a Drive,
    /// 1/m of inner race, housing and resonator.
    inv_mass: [f64; 3],
    /// The contact model, with its way of summing the force chosen once.
    contact: ContactModel<'a>,
    /// (sin, cos) of the cage angle at the stage times of the current step.
    cage_at_stages: Cell<[(f64, f64); STAGES]>,
}

impl<'a> Rhs<'a> {
    /// Borrows the parts and builds the contact model (see [`ContactModel::new`]).
    // Built at every communication step: inlined, so the model is built in place, not copied.
    #[inline(always)]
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
            contact: ContactModel::new(&structure.law, balls, structure.spall.as_ref(), kin),
            cage_at_stages: Cell::new([(0.0, 0.0); STAGES]),
        }
    }

    /// The cage angle's (sin, cos) at all stage times of a step, in one go.
    #[inline(always)]
    fn begin_step(&self, stage_times: &[f64; STAGES]) {
        let angles = stage_times.map(|t| self.kin.cage_at(t));
        self.cage_at_stages.set(super::trig::sin_cos_many(angles));
    }

    /// The contact model the right-hand side sums the ball forces with.
    #[inline(always)]
    pub fn contact(&self) -> &ContactModel<'a> {
        &self.contact
    }

    /// Housing and resonator accelerations given the contact force `f` on the outer race, from
    /// the housing's and the resonator's positions and velocities.
    #[inline(always)]
    fn housing(&self, pos: [Xy; 2], vel: [Xy; 2], f: Xy) -> [Xy; 2] {
        let (o, r) = (&self.structure.outer, &self.structure.resonator);
        let [pos_o, pos_r] = pos;
        let [vel_o, vel_r] = vel;
        let rel = (vel_r - vel_o) * r.damping + (pos_r - pos_o) * r.stiffness;
        // The contact force arrives last (it is on the critical path of the stage): one fused
        // multiply-add onto what the housing's own state gives.
        let own = (rel - vel_o * o.damping - pos_o * o.stiffness) * self.inv_mass[1];
        [f.mul_add(self.inv_mass[1], own), -rel * self.inv_mass[2]]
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
/// The element's quadratures, integrated after its states: the impulse of the bearing on the
/// journal, ∫ journal.fx dt and ∫ journal.fy dt (N s). A host's implicit integrator needs the
/// mean force over its step, and a ball entering a spall makes the force jump inside a step:
/// only the model, which steps onto the spall's edges, can integrate across the jump.
pub const ELEMENT_QUADRATURES: usize = 2;
/// The element integrator's components: the states, then the quadratures.
pub const ELEMENT_INTEGRATED: usize = ELEMENT_STATES + ELEMENT_QUADRATURES;

/// The 6-DOF rig.
pub struct RigRhs<'a>(pub Rhs<'a>);

impl System<RIG_STATES> for RigRhs<'_> {
    #[inline(always)]
    fn rhs(&self, isa: Isa, t: f64, y: &[f64; RIG_STATES], dy: &mut [f64; RIG_STATES]) {
        self.rhs_with_cage(isa, t, self.0.contact().cage_sin_cos(t), y, dy);
    }

    #[inline(always)]
    fn begin_step(&self, stage_times: &[f64; STAGES]) {
        self.0.begin_step(stage_times);
    }

    #[inline(always)]
    fn rhs_stage(
        &self,
        isa: Isa,
        stage: usize,
        t: f64,
        y: &[f64; RIG_STATES],
        dy: &mut [f64; RIG_STATES],
    ) {
        self.rhs_with_cage(isa, t, self.0.cage_at_stages.get()[stage], y, dy);
    }
}

impl RigRhs<'_> {
    /// f(t, y) with the cage angle's (sin, cos) at t given, computed with `isa`.
    #[inline(always)]
    fn rhs_with_cage(
        &self,
        isa: Isa,
        t: f64,
        cage: (f64, f64),
        y: &[f64; RIG_STATES],
        dy: &mut [f64; RIG_STATES],
    ) {
        rig_rhs(&self.0, isa, t, cage, y, dy);
    }
}

/// The rig's right-hand side on the first [`RIG_STATES`] components of `y` and `dy`; returns
/// the contact force on the outer race (N).
#[inline(always)]
fn rig_rhs<const N: usize>(
    s: &Rhs<'_>,
    isa: Isa,
    t: f64,
    cage: (f64, f64),
    y: &[f64; N],
    dy: &mut [f64; N],
) -> Xy {
    let (pos_i, pos_o, pos_r) = (Xy::at(y, 0), Xy::at(y, 2), Xy::at(y, 4));
    let (vel_i, vel_o, vel_r) = (Xy::at(y, 6), Xy::at(y, 8), Xy::at(y, 10));
    let d = pos_i - pos_o;
    let f = s.contact().force_with_cage(isa, t, cage, d.0[0], d.0[1]);
    let f = Xy([f.0, f.1]);
    let load = s.shaft_load(t);
    let i = &s.structure.inner;
    // the contact force last, fused on (see `housing`)
    let own = (Xy([load.0, load.1]) - vel_i * i.damping - pos_i * i.stiffness) * s.inv_mass[0];
    let acc_i = f.mul_add(-s.inv_mass[0], own);
    let [acc_o, acc_r] = s.housing([pos_o, pos_r], [vel_o, vel_r], f);
    let pairs = [vel_i.0, vel_o.0, vel_r.0, acc_i.0, acc_o.0, acc_r.0];
    isa.put_pairs(&mut dy[..RIG_STATES], pairs);
    f
}

/// The rig's quadratures when the rig around the bearing has a transfer path: the impulse of
/// the balls on the outer race, ∫ contact.fx dt and ∫ contact.fy dt (N s), whose mean over a
/// communication step drives the path's modes (src/rig).
pub const RIG_QUADRATURES: usize = 2;
/// The rig integrator's components with the transfer path: the states, then the quadratures.
pub const RIG_INTEGRATED: usize = RIG_STATES + RIG_QUADRATURES;

/// The 6-DOF rig with the contact force's impulse as quadratures (the same states, steps and
/// bits as [`RigRhs`]: quadratures stay outside the error control).
pub struct RigPathRhs<'a>(pub Rhs<'a>);

impl System<RIG_INTEGRATED> for RigPathRhs<'_> {
    #[inline(always)]
    fn rhs(&self, isa: Isa, t: f64, y: &[f64; RIG_INTEGRATED], dy: &mut [f64; RIG_INTEGRATED]) {
        let f = rig_rhs(&self.0, isa, t, self.0.contact().cage_sin_cos(t), y, dy);
        (dy[RIG_STATES], dy[RIG_STATES + 1]) = (f.0[0], f.0[1]);
    }

    #[inline(always)]
    fn begin_step(&self, stage_times: &[f64; STAGES]) {
        self.0.begin_step(stage_times);
    }

    #[inline(always)]
    fn rhs_stage(
        &self,
        isa: Isa,
        stage: usize,
        t: f64,
        y: &[f64; RIG_INTEGRATED],
        dy: &mut [f64; RIG_INTEGRATED],
    ) {
        let cage = self.0.cage_at_stages.get()[stage];
        let f = rig_rhs(&self.0, isa, t, cage, y, dy);
        (dy[RIG_STATES], dy[RIG_STATES + 1]) = (f.0[0], f.0[1]);
    }
}

/// The force element: the inner race moves with the journal.
pub struct ElementRhs<'a>(pub Rhs<'a>);

impl System<ELEMENT_INTEGRATED> for ElementRhs<'_> {
    // inlined into the stepping loop, as the rig's: out of line it would be compiled without
    // FMA, and each fused multiply-add would become a libm call
    #[inline(always)]
    fn rhs(
        &self,
        isa: Isa,
        t: f64,
        y: &[f64; ELEMENT_INTEGRATED],
        dy: &mut [f64; ELEMENT_INTEGRATED],
    ) {
        self.rhs_with_cage(isa, t, self.0.contact().cage_sin_cos(t), y, dy);
    }

    #[inline(always)]
    fn begin_step(&self, stage_times: &[f64; STAGES]) {
        self.0.begin_step(stage_times);
    }

    #[inline(always)]
    fn rhs_stage(
        &self,
        isa: Isa,
        stage: usize,
        t: f64,
        y: &[f64; ELEMENT_INTEGRATED],
        dy: &mut [f64; ELEMENT_INTEGRATED],
    ) {
        self.rhs_with_cage(isa, t, self.0.cage_at_stages.get()[stage], y, dy);
    }
}

impl ElementRhs<'_> {
    /// f(t, y) with the cage angle's (sin, cos) at t given, computed with `isa`; the
    /// quadratures' derivative is the force on the journal, the contact force's reaction.
    #[inline(always)]
    fn rhs_with_cage(
        &self,
        isa: Isa,
        t: f64,
        cage: (f64, f64),
        y: &[f64; ELEMENT_INTEGRATED],
        dy: &mut [f64; ELEMENT_INTEGRATED],
    ) {
        let s = &self.0;
        let (jx, jy) = s.drive.journal_at(t);
        let f = s
            .contact()
            .force_with_cage(isa, t, cage, jx - y[0], jy - y[1]);
        let (vel_o, vel_r) = (Xy::at(y, 4), Xy::at(y, 6));
        let [acc_o, acc_r] =
            s.housing([Xy::at(y, 0), Xy::at(y, 2)], [vel_o, vel_r], Xy([f.0, f.1]));
        isa.put_pairs(dy, [vel_o.0, vel_r.0, acc_o.0, acc_r.0]);
        (dy[ELEMENT_STATES], dy[ELEMENT_STATES + 1]) = (-f.0, -f.1);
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
