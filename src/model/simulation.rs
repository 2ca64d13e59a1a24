//! One running model: the integrator, the discrete bearing state between integration segments,
//! and the event loop that steps exactly onto spall edges and slip redraws. Both the FMI layer
//! and the CLI drive this type, so a standalone run and an FMI host give identical numbers.

use super::config::Config;
use super::error::ModelError;
use super::linear_part;
use super::params::{Inputs, OutputGroups, Outputs, Params};
use super::validity::Limits;
use super::variables::ModelKind;
use crate::bearing::contact::{BallSet, ContactModel};
use crate::bearing::dynamics::{
    Drive, ELEMENT_INTEGRATED, ELEMENT_QUADRATURES, ElementRhs, RIG_INTEGRATED, RIG_QUADRATURES,
    RIG_STATES, Rhs, RigPathRhs, RigRhs, Structure, resonator_acceleration,
};
use crate::bearing::equilibrium::{element_equilibrium, rig_equilibrium};
use crate::bearing::geometry::{BearingGeometry, DefectFrequencies};
use crate::bearing::kinematics::Kinematics;
use crate::bearing::slip::SlipJitter;
use crate::rig::{AntiAlias, Rig};
use crate::simd::{ForIsa, Isa};
use crate::solver::{SolverStats, StepFailure, Stepper};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;
use std::fmt;

/// Why a communication step could not be completed.
#[derive(Debug, Clone, PartialEq)]
pub enum StepError {
    /// A bad argument or input; the simulation is unchanged.
    Rejected(String),
    /// The physics could not continue (the integrator failed); the state is no longer usable.
    Failed(String),
}

impl fmt::Display for StepError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StepError::Rejected(m) | StepError::Failed(m) => f.write_str(m),
        }
    }
}

impl std::error::Error for StepError {}

/// Both variants are a few hundred bytes and live inside one `Simulation`: boxing buys nothing.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, Serialize, Deserialize)]
enum Integrator {
    Rig(Stepper<RIG_STATES>),
    /// The rig's states, then the contact force's impulse (the rig around the bearing has a
    /// transfer path whose modes the step's mean force drives).
    RigPath(Stepper<RIG_INTEGRATED, RIG_QUADRATURES>),
    /// The housing's states, then the journal's impulse (quadratures).
    Element(Stepper<ELEMENT_INTEGRATED, ELEMENT_QUADRATURES>),
}

/// Gaussian measurement noise on the sensor outputs, drawn once per communication point.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct SensorNoise {
    rms: f64,
    rng: ChaCha8Rng,
    ax: f64,
    ay: f64,
}

impl SensorNoise {
    fn draw(&mut self) {
        if self.rms > 0.0 {
            use rand_distr::{Distribution, StandardNormal};
            let ax: f64 = StandardNormal.sample(&mut self.rng);
            let ay: f64 = StandardNormal.sample(&mut self.rng);
            self.ax = self.rms * ax;
            self.ay = self.rms * ay;
        }
    }
}

/// (x, y) of inner race, housing and resonator.
type BodyPairs = [(f64, f64); 3];

/// A running RollingBearing or BearingElement: made by [`Simulation::new`] from validated
/// parameters and the initial inputs, advanced by [`Simulation::do_step`] one communication step
/// at a time with the inputs held over the step, read at the communication time by
/// [`Simulation::outputs`] or [`Simulation::update_outputs`]. A clone is a complete snapshot (the
/// FMI layer serializes it as the FMU state).
///
/// # Example
///
/// BearingElement as a host rotor model drives it: the host sets the journal position, reads
/// the force the bearing puts on the journal (direct feedthrough: no step needed), and, like a
/// co-simulation master that may reject a step, saves the state before stepping and restores it
/// to redo the step with the same result.
///
/// ```
/// use bearing_fmu::model::{Inputs, ModelKind, Params, Simulation};
///
/// let params = Params::default();
/// let mut inputs = Inputs::default(); // journal centred in the housing, 25 Hz shaft
/// let mut sim = Simulation::new(ModelKind::BearingElement, &params, &inputs, 0.0, None)?;
///
/// // No clearance by default: a centred journal touches the balls but does not load them.
/// let centred = sim.outputs(&inputs);
/// assert_eq!((centred.journal_fx, centred.journal_fy), (0.0, 0.0));
///
/// // The host moves the journal 2 µm along +y: the ball at angle φ is squeezed by
/// // δ = 2 µm · sin φ and carries Q = K δ^1.5 (Hertz), and the bearing pushes the journal
/// // back along −y with the sum of their y components (the x components cancel).
/// inputs.journal_y_m = 2e-6;
/// let pushed = sim.outputs(&inputs);
/// let k = sim.contact_stiffness();
/// let hertz: f64 = sim
///     .ball_angles()
///     .iter()
///     .map(|&phi| (inputs.journal_y_m * phi.sin(), phi.sin()))
///     .filter(|&(delta, _)| delta > 0.0)
///     .map(|(delta, sin)| k * delta.powf(1.5) * sin)
///     .sum();
/// assert!(hertz > 10.0, "{hertz} N");
/// assert!((pushed.journal_fy + hertz).abs() < 1e-9 * hertz);
/// assert!(pushed.journal_fx.abs() < 1e-9 * hertz);
/// // ∂journal.fy/∂journal.y is the negative of the bearing's tangent stiffness.
/// assert!(sim.journal_stiffness(&inputs)[1][1] < 0.0);
///
/// // Save, step, restore, step again: the same bits.
/// let saved = sim.clone();
/// sim.do_step(&inputs, 1e-4)?;
/// let first = sim.outputs(&inputs);
/// sim = saved;
/// sim.do_step(&inputs, 1e-4)?;
/// assert_eq!(sim.outputs(&inputs), first);
/// assert_eq!(sim.time(), 1e-4);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Simulation {
    kind: ModelKind,
    geometry: BearingGeometry,
    structure: Structure,
    kin: Kinematics,
    balls: BallSet,
    slip: SlipJitter,
    drive: Drive,
    integrator: Integrator,
    /// Communication time, the host's (the integrator may be up to one step ahead of it).
    time: f64,
    /// The start time: every time inside (integrator, angles, events, journal motion) is
    /// counted from it, so a run started at t = 1e6 s computes with the resolution of t = 0
    /// (ulp(1e6 s) = 1.2e-10 s is 7e-9 rad of cage angle; a model that counted from zero lost
    /// its spall edges from t ≈ 4096 s). See [`MAX_RUN_S`].
    epoch: f64,
    /// The inputs in force since the kinematics were last re-referenced.
    inputs: Inputs,
    next_edge: f64,
    next_rebase: f64,
    noise: SensorNoise,
    defect_per_hz: DefectFrequencies,
    limits: Limits,
    /// BearingElement: the force on the journal averaged over the last communication step,
    /// ∫ journal.f dt / h (N); before the first step, the force at the start.
    step_mean_force: (f64, f64),
    /// The rig around the bearing (`rig.*`): transfer path, shaft forces, background, speed
    /// fluctuation, ball spin axis.
    rig: Rig,
    /// The acquisition's anti-alias filter on the sensor signal (`sensor.antialias_hz` > 0).
    antialias: Option<AntiAlias>,
    /// The factor on `shaft.speed` in force since the kinematics were last re-referenced
    /// (exactly 1 without `rig.speed.fluctuation_rms`).
    speed_factor: f64,
    /// `solver.keep_angles`: a new input at an unchanged shaft speed leaves the kinematics,
    /// the slip schedule and the segment as they are (see [`Simulation::apply_inputs`]).
    keep_angles: bool,
    /// The instruction set, chosen once when the simulation is made. Not saved: a restored
    /// state (which a host may have forged) detects the CPU afresh.
    #[serde(skip, default = "Isa::detect")]
    isa: Isa,
    /// What the last full segment set-up found, for a new input at the same speed. Not saved:
    /// a restored state sets its first segment up in full.
    #[serde(skip)]
    segment_memo: SegmentMemo,
}

/// What a segment's set-up finds that a new journal input at an unchanged shaft speed does not
/// change: every (spall, ball) pair's next edge, and which balls are over which spall. A rotor
/// host sets a new journal at every step, and finding these again cost ≈ 5 600 instructions
/// per input (BENCHMARKS.md, issue 29). Reused only where the reuse gives the bits a full
/// set-up gives (`Simulation::resume_segment`): the kinematics, rebased at the input, then
/// differ from those of the set-up only by rounding, and every decision kept (which pair's edge
/// comes first, which side of its edges each ball is on) is separated from that rounding by a
/// margin far above it.
#[derive(Debug, Clone, Default)]
struct SegmentMemo {
    /// The set-up's time and kinematics (`None`: nothing to reuse).
    start: Option<(f64, Kinematics)>,
    /// Each (spall, ball) pair's next edge after the start, with the pair.
    edges: Vec<(f64, usize, usize)>,
    /// The earliest of `edges` (its index) and the earliest of the others.
    first: usize,
    runner_up: f64,
    /// The probe of the classification in the ball set, and whether that classification is
    /// the same for any probe between the same edges: rectangular spalls (a depth that does not
    /// depend on the probe) and no spin-axis walk acting on it.
    probe: f64,
    classes_reusable: bool,
    /// The slowest spall's relative rate (rad/s) and the longest crossing a set-up skips as the
    /// one just processed (s), at the set-up's speeds: a resumed segment has the same speeds.
    slowest_rate: f64,
    skipped_s: f64,
}

/// The smallest number of events (spall edges, slip redraws) one communication step may hold
/// before it fails; see `Simulation::do_step`.
const EVENT_LIMIT_FLOOR: u64 = 100_000;

/// Rebase the angle reference every this many shaft turns (keeps θ(t_ref) + ω·Δt precise).
const REBASE_TURNS: f64 = 64.0;

/// The longest run (s after its start time, ≈ 116 days): a step that would end later is
/// refused. The model's clock counts from the start time, and 1e7 s into a run its resolution
/// is 1.9e-9 s (0.2 µrad of a 100 Hz cage); there every case's signal statistics (RMS and
/// kurtosis of sensor.ay, the defect line) are still those of the run's first second to 1e-3
/// (tests/suite/long_runs.rs; at 1e6 s to 1e-5), while at 1e9 s the defect lines are off by 30 % and
/// at 1e10 s the integrator fails. Any finite start time is fine.
pub const MAX_RUN_S: f64 = 1e7;

/// Absolute tolerances per component (docs/model.md §7): 1e-6 m and 1e-2 m/s times rtol.
fn abs_tolerances(rtol: f64) -> (f64, f64) {
    (1e-6 * rtol, 1e-2 * rtol)
}

/// The element integrator's absolute tolerances: positions, velocities, and for the impulse
/// quadratures (outside the error control) the velocities' value, which is never used.
fn element_abs_tolerances(rtol: f64) -> [f64; ELEMENT_INTEGRATED] {
    let (atol_x, atol_v) = abs_tolerances(rtol);
    let mut atol = [atol_v; ELEMENT_INTEGRATED];
    atol[..4].fill(atol_x);
    atol
}

/// The rig integrator's absolute tolerances (the quadratures' value is never used).
fn rig_abs_tolerances<const N: usize>(rtol: f64) -> [f64; N] {
    let (atol_x, atol_v) = abs_tolerances(rtol);
    let mut atol = [atol_v; N];
    atol[..6].fill(atol_x);
    atol
}

impl Simulation {
    /// Validates the parameters, computes K and starts at rest in static equilibrium at `start_time`.
    pub fn new(
        kind: ModelKind,
        params: &Params,
        inputs: &Inputs,
        start_time: f64,
        tolerance: Option<f64>,
    ) -> Result<Simulation, ModelError> {
        Self::with_epoch(kind, params, inputs, start_time, start_time, tolerance)
    }

    /// As [`Simulation::new`], with the model's clock counting from `epoch` ≤ `start_time`
    /// instead of from the start: the state of a run from `epoch` that has reached
    /// `start_time`, as far as the arithmetic of time and angles goes (tests start at hour ten
    /// of a run without simulating ten hours).
    #[doc(hidden)]
    pub fn with_epoch(
        kind: ModelKind,
        params: &Params,
        inputs: &Inputs,
        start_time: f64,
        epoch: f64,
        tolerance: Option<f64>,
    ) -> Result<Simulation, ModelError> {
        let isa = Isa::detect();
        Self::with_isa(kind, params, inputs, start_time, epoch, tolerance, isa)
    }

    /// As [`Simulation::with_epoch`], computing with `isa` (the tests compare the instruction
    /// sets' bits).
    fn with_isa(
        kind: ModelKind,
        params: &Params,
        inputs: &Inputs,
        start_time: f64,
        epoch: f64,
        tolerance: Option<f64>,
        isa: Isa,
    ) -> Result<Simulation, ModelError> {
        if !start_time.is_finite() {
            return Err(ModelError::Setup(format!(
                "start time {start_time} is invalid: must be finite"
            )));
        }
        let local_start = start_time - epoch;
        if !(epoch.is_finite() && (0.0..=MAX_RUN_S).contains(&local_start)) {
            return Err(ModelError::Setup(format!(
                "epoch {epoch} is invalid for start time {start_time}: must be at most {MAX_RUN_S:e} s before it"
            )));
        }
        let cfg = Config::new(kind, params, inputs, tolerance)?;
        let kin = Kinematics::new(&cfg.geometry, local_start, inputs.shaft_speed_rad_s);
        let rtol = cfg.rel_tol;
        let placeholder = Integrator::Element(Stepper::DormandPrince(
            crate::solver::Dopri5::with_quadratures(
                local_start,
                [0.0; ELEMENT_INTEGRATED],
                rtol,
                element_abs_tolerances(rtol),
                cfg.max_step_s,
            ),
        ));
        let method = cfg.method;
        let mut sim = Simulation {
            kind,
            geometry: cfg.geometry,
            structure: cfg.structure,
            kin,
            balls: BallSet::in_rows(cfg.rows),
            slip: SlipJitter::in_rows(
                cfg.slip_amplitude_rad,
                cfg.slip_seed,
                cfg.load_zone_centre,
                cfg.rows,
            ),
            drive: Drive::default(),
            integrator: placeholder,
            time: start_time,
            epoch,
            inputs: *inputs,
            next_edge: f64::INFINITY,
            next_rebase: f64::INFINITY,
            noise: SensorNoise {
                rms: cfg.noise_rms,
                rng: ChaCha8Rng::seed_from_u64(cfg.noise_seed as i64 as u64),
                ax: 0.0,
                ay: 0.0,
            },
            defect_per_hz: cfg.geometry.defect_frequencies(1.0),
            limits: cfg.limits,
            step_mean_force: (0.0, 0.0),
            speed_factor: 1.0,
            // set after the first set-up below, which must run in full
            keep_angles: false,
            rig: Rig::new(&cfg.rig),
            antialias: None,
            isa,
            segment_memo: SegmentMemo::default(),
        };
        sim.speed_factor = sim.rig.speed_factor(local_start);
        sim.apply_inputs(local_start, inputs);
        sim.keep_angles = params.keep_angles == 1;
        let contact = ContactModel::new(
            &sim.structure.law,
            &sim.balls,
            &sim.structure.spalls,
            &sim.structure.waviness,
            &sim.kin,
        );
        sim.integrator = match kind {
            ModelKind::RollingBearing => {
                let eq = rig_equilibrium(
                    &contact,
                    local_start,
                    &sim.structure.inner,
                    &sim.structure.outer,
                    (inputs.load_x_n, inputs.load_y_n),
                )
                .map_err(ModelError::Setup)?;
                let mut y = [0.0; RIG_STATES];
                y[..6].copy_from_slice(&[
                    eq.inner.0, eq.inner.1, eq.outer.0, eq.outer.1, eq.outer.0, eq.outer.1,
                ]);
                if sim.rig.has_modes() {
                    let mut yq = [0.0; RIG_INTEGRATED];
                    yq[..RIG_STATES].copy_from_slice(&y);
                    let atol = rig_abs_tolerances(rtol);
                    Integrator::RigPath(Stepper::new(
                        method,
                        local_start,
                        yq,
                        rtol,
                        atol,
                        cfg.max_step_s,
                        || linear_part::rig(&sim.structure, rtol),
                    ))
                } else {
                    let atol = rig_abs_tolerances(rtol);
                    Integrator::Rig(Stepper::new(
                        method,
                        local_start,
                        y,
                        rtol,
                        atol,
                        cfg.max_step_s,
                        || linear_part::rig(&sim.structure, rtol),
                    ))
                }
            }
            ModelKind::BearingElement => {
                let o = element_equilibrium(
                    &contact,
                    local_start,
                    &sim.structure.outer,
                    (inputs.journal_x_m, inputs.journal_y_m),
                )
                .map_err(ModelError::Setup)?;
                // The impulse counts from the start (zero).
                let mut y = [0.0; ELEMENT_INTEGRATED];
                y[..4].copy_from_slice(&[o.0, o.1, o.0, o.1]);
                let atol = element_abs_tolerances(rtol);
                Integrator::Element(Stepper::new(
                    method,
                    local_start,
                    y,
                    rtol,
                    atol,
                    cfg.max_step_s,
                    || linear_part::element(&sim.structure, rtol),
                ))
            }
        };
        if kind == ModelKind::BearingElement {
            // The mean over a step of length zero: the force at the start (the contact group
            // alone: the motion and settings outputs are not needed for it).
            let mut start = Outputs::default();
            sim.update_outputs(inputs, OutputGroups::CONTACT, &mut start);
            sim.step_mean_force = (start.journal_fx, start.journal_fy);
        }
        if sim.rig.has_modes() {
            // the transfer path starts at rest under the force at the start
            let mut start = Outputs::default();
            sim.update_outputs(inputs, OutputGroups::CONTACT, &mut start);
            sim.rig.settle((start.contact_fx, start.contact_fy));
        }
        sim.check_deflection()?;
        sim.noise.draw();
        sim.antialias = AntiAlias::new(
            cfg.rig.antialias_hz,
            cfg.rig.antialias_order,
            sim.raw_sensor(),
        );
        Ok(sim)
    }

    /// Checks a simulation restored from bytes (a deserialized FMU state, which a host may have
    /// forged and re-sealed): what `new` derives from the parameters (`params`, `tolerance`,
    /// started at `start_time`) must be what it holds, the sizes must agree with the ball count,
    /// and with `usable` (a state that may be stepped on, i.e. not one taken in the Error
    /// state) every time, angle and state must be finite and in order: the integrator's last
    /// step around the communication time, no pending event before the integrator. A forged
    /// state once made fmi2GetReal panic (a ball count off by one) and fmi2DoStep loop.
    pub fn check_restored(
        &self,
        params: &Params,
        tolerance: Option<f64>,
        start_time: f64,
        usable: bool,
    ) -> Result<(), String> {
        let cfg = Config::new(self.kind, params, &self.inputs, tolerance)
            .map_err(|e| format!("its parameters or inputs are invalid: {e}"))?;
        let derived = self.geometry == cfg.geometry
            && self.structure == cfg.structure
            && self.limits == cfg.limits
            && self.defect_per_hz == cfg.geometry.defect_frequencies(1.0)
            && self.noise.rms == cfg.noise_rms
            && self.epoch == start_time
            && (self.rig.speed_fluctuates() || self.speed_factor == 1.0)
            && self.speed_factor.is_finite()
            && self.speed_factor > 0.0
            && self.keep_angles == (params.keep_angles == 1);
        if !derived {
            return Err(
                "the simulation's bearing, structure, limits or start differ from its parameters"
                    .into(),
            );
        }
        self.rig.check_restored(&cfg.rig, usable)?;
        AntiAlias::check_restored(
            self.antialias.as_ref(),
            cfg.rig.antialias_hz,
            cfg.rig.antialias_order,
            usable,
        )?;
        self.balls
            .check_restored(&cfg.rows, &self.structure.spalls)?;
        self.kin.check_restored(
            &cfg.geometry,
            self.inputs.shaft_speed_rad_s * self.speed_factor,
        )?;
        let t_int = match &self.integrator {
            Integrator::Rig(s)
                if self.kind == ModelKind::RollingBearing && !self.rig.has_modes() =>
            {
                let atol = rig_abs_tolerances(cfg.rel_tol);
                s.check_restored(
                    cfg.method,
                    cfg.rel_tol,
                    &atol,
                    cfg.max_step_s,
                    || linear_part::rig(&cfg.structure, cfg.rel_tol),
                    usable,
                )?;
                s.time()
            }
            Integrator::RigPath(s)
                if self.kind == ModelKind::RollingBearing && self.rig.has_modes() =>
            {
                let atol = rig_abs_tolerances(cfg.rel_tol);
                s.check_restored(
                    cfg.method,
                    cfg.rel_tol,
                    &atol,
                    cfg.max_step_s,
                    || linear_part::rig(&cfg.structure, cfg.rel_tol),
                    usable,
                )?;
                s.time()
            }
            Integrator::Element(s) if self.kind == ModelKind::BearingElement => {
                let atol = element_abs_tolerances(cfg.rel_tol);
                s.check_restored(
                    cfg.method,
                    cfg.rel_tol,
                    &atol,
                    cfg.max_step_s,
                    || linear_part::element(&cfg.structure, cfg.rel_tol),
                    usable,
                )?;
                s.time()
            }
            _ => return Err("the integrator is of the other model".into()),
        };
        let d = &self.drive;
        let u = &self.inputs;
        if (
            d.load_x,
            d.load_y,
            d.journal_x,
            d.journal_y,
            d.journal_vx,
            d.journal_vy,
        ) != (
            u.load_x_n,
            u.load_y_n,
            u.journal_x_m,
            u.journal_y_m,
            u.journal_vx_m_s,
            u.journal_vy_m_s,
        ) || !d.journal_t.is_finite()
        {
            return Err("the drive differs from the inputs in force".into());
        }
        if !usable {
            return self.slip.check_restored(
                cfg.slip_amplitude_rad,
                &self.balls,
                f64::NEG_INFINITY,
            );
        }
        self.slip
            .check_restored(cfg.slip_amplitude_rad, &self.balls, t_int)?;
        let now = self.now();
        let (t_prev, t_int) = match &self.integrator {
            Integrator::Rig(s) => (s.last_step_start(), s.time()),
            Integrator::RigPath(s) => (s.last_step_start(), s.time()),
            Integrator::Element(s) => (s.last_step_start(), s.time()),
        };
        let ordered = self.time.is_finite()
            && (0.0..=MAX_RUN_S).contains(&now)
            && t_prev <= now
            && now <= t_int
            && self.kin.t_ref <= t_int
            && d.journal_t <= t_int
            && self.next_edge >= t_int
            && self.next_rebase >= t_int
            && self.noise.ax.is_finite()
            && self.noise.ay.is_finite()
            && self.step_mean_force.0.is_finite()
            && self.step_mean_force.1.is_finite();
        if !ordered {
            return Err(format!(
                "the simulation's times are out of order or not finite (communication time {}, \
                 integrator at {t_int} after its start)",
                self.time
            ));
        }
        Ok(())
    }

    /// Where the integrator has the housing (outer race) now: no interpolation, the validity
    /// check of the inputs needs no more.
    fn housing(&self) -> (f64, f64) {
        match &self.integrator {
            Integrator::Rig(s) => (s.state()[2], s.state()[3]),
            Integrator::RigPath(s) => (s.state()[2], s.state()[3]),
            Integrator::Element(s) => (s.state()[0], s.state()[1]),
        }
    }

    /// The validity of the state the integrator has reached (see `validity`).
    fn check_deflection(&self) -> Result<(), ModelError> {
        let (t, inner, outer) = match &self.integrator {
            Integrator::Rig(s) => {
                let y = s.state();
                (s.time(), (y[0], y[1]), (y[2], y[3]))
            }
            Integrator::RigPath(s) => {
                let y = s.state();
                (s.time(), (y[0], y[1]), (y[2], y[3]))
            }
            Integrator::Element(s) => {
                let y = s.state();
                (s.time(), self.drive.journal_at(s.time()), (y[0], y[1]))
            }
        };
        self.limits.check_deflection(
            self.epoch + t,
            inner,
            outer,
            self.structure.law.clearance_m - self.structure.waviness.max_interference_m(),
        )
    }

    /// The communication time on the model's clock (counted from the start time).
    #[inline(always)]
    fn now(&self) -> f64 {
        self.time - self.epoch
    }

    /// The number of balls (the length of the per-ball outputs).
    pub fn n_balls(&self) -> usize {
        self.balls.len()
    }

    /// Which model this is (RollingBearing or BearingElement).
    pub fn kind(&self) -> ModelKind {
        self.kind
    }

    /// The communication time (s, the host's clock): the start time plus the steps taken.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The bearing's geometry (from the `bearing.*` parameters).
    pub fn geometry(&self) -> &BearingGeometry {
        &self.geometry
    }

    /// The load–deflection constant in use (N/m^n).
    pub fn contact_stiffness(&self) -> f64 {
        self.structure.law.stiffness
    }

    /// The integrator's counts since the start (right-hand sides, accepted and rejected steps).
    pub fn solver_stats(&self) -> SolverStats {
        match &self.integrator {
            Integrator::Rig(s) => s.stats(),
            Integrator::RigPath(s) => s.stats(),
            Integrator::Element(s) => s.stats(),
        }
    }

    /// Re-references the kinematics and the drive at `t` for new inputs, and reschedules events.
    /// With `solver.keep_angles` at an unchanged shaft speed only the drive moves: the angles
    /// run on from their last reference, as between inputs, and every event scheduled from
    /// them (spall edges, slip redraws, the next re-referencing) and the balls' classes stay
    /// what they are. Re-referencing at the same speed changes nothing but the angles' last
    /// bits; under a rotor host that sets the journal at every step it is most of the cost of
    /// an input (issue 29: the element 1.85× RollingBearing's CPU time re-referencing, 1.25×
    /// keeping).
    fn apply_inputs(&mut self, t: f64, inputs: &Inputs) {
        let shaft_speed = inputs.shaft_speed_rad_s * self.speed_factor;
        let keep = self.keep_angles && shaft_speed == self.kin.shaft_speed;
        self.set_drive(t, inputs);
        if keep {
            self.invalidate_derivative();
            return;
        }
        self.kin.rebase(t, shaft_speed);
        self.slip.schedule_all(&self.kin, t);
        self.schedule_rebase(t);
        if !self.resume_segment(t) {
            self.begin_segment(t);
        }
    }

    /// The drive (loads, journal motion from `t`) and the inputs in force.
    fn set_drive(&mut self, t: f64, inputs: &Inputs) {
        self.drive = Drive {
            load_x: inputs.load_x_n,
            load_y: inputs.load_y_n,
            journal_t: t,
            journal_x: inputs.journal_x_m,
            journal_y: inputs.journal_y_m,
            journal_vx: inputs.journal_vx_m_s,
            journal_vy: inputs.journal_vy_m_s,
        };
        self.inputs = *inputs;
    }

    fn schedule_rebase(&mut self, t: f64) {
        let w = self.kin.shaft_speed.abs();
        self.next_rebase = if w > 0.0 {
            t + REBASE_TURNS * TAU / w
        } else {
            f64::INFINITY
        };
    }

    fn next_event(&self) -> f64 {
        self.next_edge.min(self.slip.next().0).min(self.next_rebase)
    }

    /// Starts an integration segment at `t`: finds the next spall edge and decides which balls
    /// are over the spall until the next event, looking at the segment's midpoint. Remembers
    /// what it found for [`Simulation::resume_segment`].
    fn begin_segment(&mut self, t: f64) {
        let mut memo = std::mem::take(&mut self.segment_memo);
        memo.edges.clear();
        for (i, sp) in self.structure.spalls.iter().enumerate() {
            // a ball spall's ball, or every ball of a race spall's row
            let balls = self.balls.balls_meeting(sp);
            memo.edges
                .extend(balls.map(|j| (sp.next_edge(&self.kin, self.balls.offset[j], t), i, j)));
        }
        // The minimum of all (f64::min returns one of its operands: the bits of that pair's
        // edge, whatever the order).
        self.next_edge = memo.edges.iter().map(|e| e.0).fold(f64::INFINITY, f64::min);
        memo.first = memo
            .edges
            .iter()
            .position(|e| e.0 == self.next_edge)
            .unwrap_or(0);
        memo.runner_up = memo
            .edges
            .iter()
            .enumerate()
            .filter(|&(n, _)| n != memo.first)
            .map(|(_, e)| e.0)
            .fold(f64::INFINITY, f64::min);
        memo.start = Some((t, self.kin));
        let spalls = &self.structure.spalls;
        memo.slowest_rate = spalls
            .iter()
            .map(|sp| sp.relative_rate(&self.kin).abs())
            .fold(f64::INFINITY, f64::min);
        // The crossing a set-up skips as the one just processed, as time.
        memo.skipped_s = spalls
            .iter()
            .map(|sp| 1e-9 * sp.half_angle / sp.relative_rate(&self.kin).abs())
            .fold(0.0, f64::max);
        self.segment_memo = memo;
        let probe = self.probe(t);
        self.classify_balls(probe);
        self.invalidate_derivative();
    }

    /// The midpoint of the segment from `t` to the next event: where the balls are classified
    /// (never ambiguous at an edge).
    fn probe(&self, t: f64) -> f64 {
        let t_next = self.next_event();
        if t_next.is_finite() {
            0.5 * (t + t_next)
        } else {
            t
        }
    }

    /// Classifies the balls at `probe` and lets the spin-axis walk act on a ball spall.
    fn classify_balls(&mut self, probe: f64) {
        self.balls
            .classify(&self.structure.spalls, &self.kin, probe);
        let rectangular = self
            .structure
            .spalls
            .iter()
            .all(|sp| sp.profile == crate::bearing::fault::SpallProfile::Rectangular);
        let walk_acts = match self.structure.spalls.first().map(|sp| sp.location) {
            Some(crate::bearing::fault::FaultLocation::Ball(k)) => {
                self.balls.is_windowed(k, 0) && self.rig.wander().is_some()
            }
            _ => false,
        };
        self.segment_memo.probe = probe;
        self.segment_memo.classes_reusable = rectangular && !walk_acts;
        self.wander_ball_spall(probe);
    }

    fn invalidate_derivative(&mut self) {
        match &mut self.integrator {
            Integrator::Rig(s) => s.invalidate_derivative(),
            Integrator::RigPath(s) => s.invalidate_derivative(),
            Integrator::Element(s) => s.invalidate_derivative(),
        }
    }

    /// Starts a segment at `t` after new inputs at the speed of the last full set-up, with the
    /// bits [`Simulation::begin_segment`] would give, from what it remembered: the pair whose
    /// edge came first is asked again (its edge from the kinematics now), the others are not
    /// and the classification is kept, where that provably changes nothing. False (nothing
    /// done) where it might.
    ///
    /// Why it is the same. The kinematics rebased since the set-up hold the same speeds, and
    /// their angles differ from the set-up's by the rebasing's rounding, `drift`, measured here.
    /// Every pair's next edge now is then its edge then, to within `margin` (that drift over
    /// the slowest relative rate, the times' rounding, and 1e-11 rad for the angles' own), or
    /// later: a later start only skips crossings. So when the first pair's edge now leads the
    /// others' by more than twice the margin, it is the minimum a full set-up finds. No ball
    /// crosses an edge between the set-up's start (plus the crossing it skips as just
    /// processed) and that edge, so every probe in that span, kept a margin from its ends,
    /// sees each ball on the same side of its edges: the same classification.
    fn resume_segment(&mut self, t: f64) -> bool {
        let memo = &self.segment_memo;
        let Some((t_start, kin_start)) = memo.start else {
            return false;
        };
        let kin = &self.kin;
        let later = t > t_start;
        if !later
            || kin.shaft_speed != kin_start.shaft_speed
            || kin.cage_speed != kin_start.cage_speed
            || kin.spin_speed != kin_start.spin_speed
        {
            return false;
        }
        let Some(&(first_edge, spall, ball)) = memo.edges.get(memo.first) else {
            return false;
        };
        let angle_drift = |a: crate::bearing::kinematics::Angle,
                           b: crate::bearing::kinematics::Angle,
                           speed: f64| {
            ((b.turns as f64 - a.turns as f64) * TAU
                + (b.frac - a.frac)
                + speed * ((t - kin.t_ref) - (t - kin_start.t_ref)))
                .abs()
        };
        let drift = angle_drift(kin_start.shaft, kin.shaft, kin.shaft_speed)
            + angle_drift(kin_start.cage, kin.cage, kin.cage_speed)
            + angle_drift(kin_start.spin, kin.spin, kin.spin_speed);
        let spalls = &self.structure.spalls;
        // The rates are the speeds', which are the set-up's.
        let (slowest, skipped) = (memo.slowest_rate, memo.skipped_s);
        if !(drift < 1e-9 && slowest > 0.0 && slowest.is_finite() && skipped.is_finite()) {
            return false;
        }
        let edge = spalls[spall].next_edge(kin, self.balls.offset[ball], t);
        let margin = 16.0 * f64::EPSILON * t.abs().max(edge.abs()) + (drift + 1e-11) / slowest;
        let after_start = t_start + skipped + margin;
        if !(edge.is_finite() && edge + margin < memo.runner_up - margin && t > after_start) {
            return false;
        }
        let span = after_start..=(first_edge.min(edge) - margin);
        let classes_kept = memo.classes_reusable && span.contains(&memo.probe);
        self.next_edge = edge;
        let probe = self.probe(t);
        if !(classes_kept && span.contains(&probe)) {
            self.classify_balls(probe);
        }
        self.invalidate_derivative();
        true
    }

    /// With a wandering spin axis (`rig.ball.wander`), a ball spall's pass strikes only when
    /// the walk puts the spall on the contact track: otherwise the ball rolls over this pass
    /// as a healthy ball. The pass is the spin angle at the probe over π, rounded (the windows
    /// are centred at 0, facing the inner race, and π, facing the outer).
    fn wander_ball_spall(&mut self, probe: f64) {
        // The walk is the first spall's (`fault.*`'s), when that is on a ball.
        let Some(sp) = self.structure.spalls.first() else {
            return;
        };
        let crate::bearing::fault::FaultLocation::Ball(k) = sp.location else {
            return;
        };
        if !self.balls.is_windowed(k, 0) {
            return;
        }
        let Some(w) = self.rig.wander_mut() else {
            return;
        };
        let pass = 2 * self.kin.spin.turns
            + (self.kin.spin_at(probe) / std::f64::consts::PI).round() as i64;
        if !w.strikes(pass) {
            self.balls.release(k, 0);
        }
    }

    /// Handles every event due at `t` (the integrator stands exactly there). Each ball redraws
    /// at most once at one time in a run the model resolves; more means its next redraw rounds
    /// back onto `t` (a cage speed of ~1e303 rad/s, found by fuzzing) and would loop forever.
    fn process_events(&mut self, t: f64) -> Result<(), String> {
        let mut redraws = 0;
        loop {
            let (tr, j) = self.slip.next();
            if tr > t {
                break;
            }
            redraws += 1;
            if redraws > 2 * self.balls.len() + 2 {
                return Err(format!(
                    "the slip redraws at t = {} do not move on: the inputs are beyond what the model resolves",
                    self.epoch + t
                ));
            }
            self.slip.redraw(j, &self.kin, tr, &mut self.balls);
        }
        if self.next_rebase <= t {
            self.kin.rebase(t, self.kin.shaft_speed);
            self.schedule_rebase(t);
        }
        self.begin_segment(t);
        Ok(())
    }

    fn integrator_time(&self) -> f64 {
        match &self.integrator {
            Integrator::Rig(s) => s.time(),
            Integrator::RigPath(s) => s.time(),
            Integrator::Element(s) => s.time(),
        }
    }

    /// Integrates until `t_target`, never past `t_stop` (the model's clock); a failure names
    /// the host's time.
    fn advance(&mut self, t_target: f64, t_stop: f64) -> Result<(), String> {
        let isa = self.isa;
        let rhs = Rhs::new(&self.structure, &self.kin, &self.balls, &self.drive);
        match &mut self.integrator {
            Integrator::Rig(s) => s.advance(isa, &RigRhs(rhs), t_target, t_stop),
            Integrator::RigPath(s) => s.advance(isa, &RigPathRhs(rhs), t_target, t_stop),
            Integrator::Element(s) => s.advance(isa, &ElementRhs(rhs), t_target, t_stop),
        }
        .map_err(|e: StepFailure| e.after(self.epoch).to_string())
    }

    /// Takes the host's communication time `t` as the current time. A host that passes a
    /// constant h and computes t_k = k·h gets communication points that differ from a running
    /// sum of h by a systematic rounding error of up to half an ulp per step; over a 10-hour run
    /// at 51.2 kHz that adds up to milliseconds, far more than any tolerance on the time check.
    /// Following the host keeps the two clocks within an ulp forever. The caller checks that `t`
    /// is within its tolerance of `time()`.
    pub fn align_time(&mut self, t: f64) {
        self.time = t;
    }

    /// One communication step [t, t + h] with `inputs` held (BearingElement: the journal moves
    /// linearly with journal.vx, journal.vy from its position at t).
    pub fn do_step(&mut self, inputs: &Inputs, step_size: f64) -> Result<(), StepError> {
        // The rig's inputs, unchanged since they were last checked, are still valid (the limits
        // are fixed at initialization); the element's journal is checked against the housing,
        // which moves, at every step.
        let inputs_changed = *inputs != self.inputs;
        if inputs_changed || self.kind == ModelKind::BearingElement {
            let housing = self.housing();
            self.limits
                .check_inputs(self.kind, inputs, housing, self.structure.law.clearance_m)
                .map_err(|e| StepError::Rejected(e.to_string()))?;
        }
        if !(step_size > 0.0 && step_size < f64::INFINITY) {
            return Err(StepError::Rejected(format!(
                "communication step size {step_size} is invalid: must be > 0 and finite"
            )));
        }
        if let Some(f) = &self.antialias {
            f.check_step(step_size).map_err(StepError::Rejected)?;
        }
        let t_end = self.time + step_size;
        // On the model's clock: counted from the start time.
        let (t0, t1) = (self.now(), t_end - self.epoch);
        if t1 <= t0 {
            return Err(StepError::Rejected(format!(
                "communication step size {step_size} is below the time resolution at t = {}",
                self.time
            )));
        }
        if t1 > MAX_RUN_S {
            return Err(StepError::Rejected(format!(
                "a step to t = {t_end} ends {t1:e} s after the start of the run, beyond the longest \
                 run of {MAX_RUN_S:e} s (116 days), past which the model's clock no longer keeps \
                 the signal what it is at the start: start a new run (fmi2SetupExperiment's \
                 startTime may be any time)"
            )));
        }
        let moving_journal = self.kind == ModelKind::BearingElement
            && (inputs.journal_vx_m_s != 0.0 || inputs.journal_vy_m_s != 0.0);
        // A fluctuating speed (rig.speed) changes the speed in force at every step, like a
        // host that sets shaft.speed at every communication point.
        let speed_factor = self.rig.speed_factor(t0);
        let speed_changed = speed_factor != self.speed_factor;
        if inputs_changed || moving_journal || speed_changed {
            // The integrator may have stepped past t0 with the old inputs: go back to t0.
            match &mut self.integrator {
                Integrator::Rig(s) => s.rewind_to(t0),
                Integrator::RigPath(s) => s.rewind_to(t0),
                Integrator::Element(s) => s.rewind_to(t0),
            }
            self.speed_factor = speed_factor;
            self.apply_inputs(t0, inputs);
        }
        // The journal's (the contact's) impulse counts from t0 (the integrator stands at or
        // past it).
        match &mut self.integrator {
            Integrator::Element(s) => {
                let at_t0 = s.quadratures_at(t0);
                s.shift_quadratures(&at_t0);
            }
            Integrator::RigPath(s) => {
                let at_t0 = s.quadratures_at(t0);
                s.shift_quadratures(&at_t0);
            }
            Integrator::Rig(_) => {}
        }
        // An absurd but finite input (a shaft speed of 5e303 rad/s, found by fuzzing) puts the
        // events (spall edges, slip redraws) closer than time can resolve: without a limit one
        // communication step never ends. A million events per simulated second, plus 1e5, is
        // far beyond any real run (thousands per second at 1000 rad/s with a ball fault).
        let mut events = 0u64;
        while self.integrator_time() < t1 {
            events += 1;
            if events > EVENT_LIMIT_FLOOR {
                let max_events = EVENT_LIMIT_FLOOR + (step_size * 1e6).min(1e15) as u64;
                if events > max_events {
                    return Err(StepError::Failed(format!(
                        "more than {max_events} events (spall edges, slip redraws) in one step from t = {}: the inputs are beyond what the model resolves",
                        self.time
                    )));
                }
            }
            let t_event = self.next_event();
            let result = if t_event <= t1 {
                self.advance(t_event, t_event)
                    .and_then(|_| self.process_events(t_event))
            } else {
                self.advance(t1, t_event)
            };
            result.map_err(StepError::Failed)?;
        }
        self.check_deflection()
            .map_err(|e| StepError::Failed(e.to_string()))?;
        if let Integrator::Element(s) = &self.integrator {
            let impulse = s.quadratures_at(t1);
            self.step_mean_force = (impulse[0] / (t1 - t0), impulse[1] / (t1 - t0));
        }
        if self.rig.changes_sensor() {
            let h = t1 - t0;
            let contact_mean = match &self.integrator {
                Integrator::RigPath(s) => {
                    let impulse = s.quadratures_at(t1);
                    (impulse[0] / h, impulse[1] / h)
                }
                // the journal's force is the contact force's reaction
                Integrator::Element(_) => (-self.step_mean_force.0, -self.step_mean_force.1),
                Integrator::Rig(_) => (0.0, 0.0),
            };
            let theta0 = self.kin.shaft_at(t0);
            self.rig.step(h, contact_mean, theta0, self.kin.shaft_speed);
        }
        self.time = t_end;
        self.noise.draw();
        if self.antialias.is_some() {
            let raw = self.raw_sensor();
            if let Some(f) = &mut self.antialias {
                f.push(raw, step_size);
            }
        }
        Ok(())
    }

    /// The mechanical state at the communication time: (positions, velocities) of
    /// [inner, outer, resonator] as (x, y) pairs.
    #[inline(always)]
    fn bodies(&self, inputs: &Inputs) -> (BodyPairs, BodyPairs) {
        match &self.integrator {
            Integrator::Rig(s) => {
                let y = s.interpolate(self.now());
                (
                    [(y[0], y[1]), (y[2], y[3]), (y[4], y[5])],
                    [(y[6], y[7]), (y[8], y[9]), (y[10], y[11])],
                )
            }
            Integrator::RigPath(s) => {
                let y = s.interpolate(self.now());
                (
                    [(y[0], y[1]), (y[2], y[3]), (y[4], y[5])],
                    [(y[6], y[7]), (y[8], y[9]), (y[10], y[11])],
                )
            }
            Integrator::Element(s) => {
                let y = s.interpolate(self.now());
                // Direct feedthrough: new inputs put the journal where the host says it is now;
                // the inputs held over the last step put it where their motion x + v·(t − t_c)
                // has carried it (docs/interface.md), which is where the housing was integrated to.
                let j = if *inputs == self.inputs {
                    self.drive.journal_at(self.now())
                } else {
                    (inputs.journal_x_m, inputs.journal_y_m)
                };
                (
                    [j, (y[0], y[1]), (y[2], y[3])],
                    [
                        (inputs.journal_vx_m_s, inputs.journal_vy_m_s),
                        (y[4], y[5]),
                        (y[6], y[7]),
                    ],
                )
            }
        }
    }

    /// The sensor signal as sampled, before the acquisition's filter: the resonator's
    /// acceleration, what the rig adds, and the sensor noise.
    #[inline(always)]
    fn sensor_sample(&self, pos: &BodyPairs, vel: &BodyPairs) -> (f64, f64) {
        let (ax, ay) =
            resonator_acceleration(&self.structure.resonator, pos[1], pos[2], vel[1], vel[2]);
        let (ax, ay) = if self.rig.changes_sensor() {
            self.rig.sensor((ax, ay))
        } else {
            (ax, ay)
        };
        (ax + self.noise.ax, ay + self.noise.ay)
    }

    /// [`Simulation::sensor_sample`] at the communication time (the sensor does not depend on
    /// the journal's inputs).
    fn raw_sensor(&self) -> (f64, f64) {
        let (pos, vel) = self.bodies(&self.inputs);
        self.sensor_sample(&pos, &vel)
    }

    fn contact(&self) -> ContactModel<'_> {
        ContactModel::new(
            &self.structure.law,
            &self.balls,
            &self.structure.spalls,
            &self.structure.waviness,
            &self.kin,
        )
    }

    /// All outputs at the communication time for these inputs.
    pub fn outputs(&self, inputs: &Inputs) -> Outputs {
        let mut out = Outputs::default();
        self.update_outputs(inputs, OutputGroups::ALL, &mut out);
        out
    }

    /// Writes the outputs of `groups` at the communication time into `out`, leaving the other
    /// fields as they are: a host that reads only the sensor skips the contact evaluation.
    pub fn update_outputs(&self, inputs: &Inputs, groups: OutputGroups, out: &mut Outputs) {
        self.isa.run(OutputsAt {
            sim: self,
            inputs,
            groups,
            out,
        })
    }

    /// The outputs, compiled for the simulation's instruction set by [`Isa::run`] (see
    /// [`OutputsAt`]): with AVX the interpolation and the Hertz sum run four states or balls
    /// per instruction, with the same bits as the portable build (element-wise IEEE
    /// operations, fused multiply-adds where the portable build calls `mul_add`, as in the
    /// integrator).
    #[inline(always)]
    fn update_outputs_body(
        &self,
        isa: Isa,
        inputs: &Inputs,
        groups: OutputGroups,
        out: &mut Outputs,
    ) {
        if groups.intersects(OutputGroups::MOTION.union(OutputGroups::CONTACT)) {
            let (pos, vel) = self.bodies(inputs);
            if groups.intersects(OutputGroups::MOTION) {
                (out.inner_x, out.inner_y) = pos[0];
                (out.outer_x, out.outer_y) = pos[1];
                (out.resonator_x, out.resonator_y) = pos[2];
                (out.sensor_ax, out.sensor_ay) = match &self.antialias {
                    Some(f) => f.output(),
                    None => self.sensor_sample(&pos, &vel),
                };
            }
            if groups.intersects(OutputGroups::CONTACT) {
                let c =
                    self.contact()
                        .loads(isa, self.now(), pos[0].0 - pos[1].0, pos[0].1 - pos[1].1);
                (out.contact_fx, out.contact_fy) = (c.fx, c.fy);
                (out.journal_fx, out.journal_fy) = (-c.fx, -c.fy);
                out.max_ball_load = c.max_ball_load;
                out.loaded_balls = c.loaded_balls as i32;
            }
        }
        if groups.intersects(OutputGroups::CAGE) {
            out.cage_angle = self.kin.cage_wrapped(self.now());
        }
        if groups.intersects(OutputGroups::STEP) {
            (out.journal_fx_mean, out.journal_fy_mean) = self.step_mean_force;
        }
        if groups.intersects(OutputGroups::SETTINGS) {
            let shaft_hz = inputs.shaft_speed_rad_s / TAU;
            let f = &self.defect_per_hz;
            out.ftf_hz = f.ftf * shaft_hz;
            out.bpfo_hz = f.bpfo * shaft_hz;
            out.bpfi_hz = f.bpfi * shaft_hz;
            out.bsf_hz = f.bsf * shaft_hz;
            out.contact_stiffness_used = self.structure.law.stiffness;
        }
    }

    /// Whether the outputs that follow the inputs at once can be evaluated for `inputs`: for
    /// BearingElement, the journal force and the contact outputs (direct feedthrough) and their
    /// derivatives need the journal, where `bodies` puts it, within the model's validity range
    /// about the housing at the communication time (1 mm into the housing gave −448 kN, 1e300 m
    /// NaN, both with fmi2OK, to an implicit master iterating on them). The rig's outputs do not
    /// depend on its inputs until the next step, which checks them.
    pub fn check_feedthrough(&self, inputs: &Inputs) -> Result<(), ModelError> {
        if self.kind != ModelKind::BearingElement {
            return Ok(());
        }
        let (pos, _) = self.bodies(inputs);
        let at = Inputs {
            journal_x_m: pos[0].0,
            journal_y_m: pos[0].1,
            ..*inputs
        };
        self.limits
            .check_inputs(self.kind, &at, pos[1], self.structure.law.clearance_m)
    }

    /// ∂(journal.fx, journal.fy)/∂(journal.x, journal.y) at the communication time: the negative
    /// of the bearing's tangent stiffness (the journal force opposes the contact force).
    pub fn journal_stiffness(&self, inputs: &Inputs) -> [[f64; 2]; 2] {
        let (pos, _) = self.bodies(inputs);
        let k = self
            .contact()
            .detail(self.now(), pos[0].0 - pos[1].0, pos[0].1 - pos[1].1)
            .stiffness;
        [[-k[0][0], -k[0][1]], [-k[1][0], -k[1][1]]]
    }

    /// Per-ball loads Q_j (N) at the communication time (ball 1 first).
    pub fn ball_loads(&self, inputs: &Inputs) -> Vec<f64> {
        self.ball_deflections(inputs)
            .iter()
            .map(|&x| {
                if x > 0.0 {
                    self.structure.law.load(x)
                } else {
                    0.0
                }
            })
            .collect()
    }

    /// Per-ball contact deflections δ_j (m) at the communication time (ball 1 first): the
    /// approach of the races along ball j's line of contact less clearance and spall depth;
    /// negative is the gap of an unloaded ball.
    pub fn ball_deflections(&self, inputs: &Inputs) -> Vec<f64> {
        let (pos, _) = self.bodies(inputs);
        let mut d = Vec::new();
        self.contact().ball_deflections(
            self.now(),
            pos[0].0 - pos[1].0,
            pos[0].1 - pos[1].1,
            &mut d,
        );
        d
    }

    /// Per-ball angular positions (rad, wrapped to [0, 2π)) at the communication time: the cage
    /// angle plus each ball's offset in the cage (slip jitter included), ball 1 first.
    pub fn ball_angles(&self) -> Vec<f64> {
        // the model clock, as the cage angle output uses: the host clock would shift every ball by
        // the start time's cage turn
        let cage = self.kin.cage_wrapped(self.now());
        self.balls
            .offset
            .iter()
            .map(|&offset| (cage + offset).rem_euclid(TAU))
            .collect()
    }

    /// Linearised natural frequencies about the current contact state (undamped, damped), Hz.
    pub fn linear_modes(&self, inputs: &Inputs) -> (Vec<f64>, Vec<f64>) {
        let (pos, _) = self.bodies(inputs);
        let k = self
            .contact()
            .detail(self.now(), pos[0].0 - pos[1].0, pos[0].1 - pos[1].1)
            .stiffness;
        let s = &self.structure;
        crate::bearing::equilibrium::rig_modes(&s.inner, &s.outer, &s.resonator, k)
    }

    /// The rig around the bearing as it stands at the communication time.
    pub fn rig(&self) -> &Rig {
        &self.rig
    }

    /// Slip jitter currently applied to each ball (rad).
    pub fn slip_jitter(&self) -> &[f64] {
        self.slip.jitter()
    }

    /// The instruction set this simulation computes with (AVX and FMA where the CPU has
    /// them): the numbers are the same bits with either.
    pub fn isa(&self) -> Isa {
        self.isa
    }
}

/// One `update_outputs`: a body for [`Isa::run`] to compile per instruction set.
struct OutputsAt<'a> {
    sim: &'a Simulation,
    inputs: &'a Inputs,
    groups: OutputGroups,
    out: &'a mut Outputs,
}

impl ForIsa for OutputsAt<'_> {
    type Output = ();

    #[inline(always)]
    fn run(self, isa: Isa) {
        self.sim
            .update_outputs_body(isa, self.inputs, self.groups, self.out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::cases;

    /// Outputs of `steps` communication steps of 1/51200 s, printed at full precision (Debug
    /// round-trips every f64, so equal text is equal bits), and the solver's counts.
    fn run(kind: ModelKind, case: &str, steps: usize, isa: Isa) -> (Vec<String>, SolverStats) {
        let mut params = Params::default();
        cases::case(case).unwrap().apply(&mut params);
        let inputs = Inputs {
            journal_vx_m_s: 1e-4,
            ..Inputs::default()
        };
        let mut sim = Simulation::with_isa(kind, &params, &inputs, 0.0, 0.0, None, isa).unwrap();
        let mut out = Vec::with_capacity(steps);
        for _ in 0..steps {
            sim.do_step(&inputs, 1.0 / 51200.0).unwrap();
            out.push(format!("{:?}", sim.outputs(&inputs)));
        }
        (out, sim.solver_stats())
    }

    /// BearingElement under a rotor host that sets a new journal at every step, `steps` steps:
    /// every output and the saved state (as fmi2GetFMUstate serializes it) after each, and how
    /// many inputs reused the last segment set-up. With `full_set_up`, every input sets its
    /// segment up in full, as the model did before it kept what the journal does not change.
    fn orbiting_journal(params: &Params, steps: usize, full_set_up: bool) -> (Vec<String>, usize) {
        let h = 1.0 / 51200.0;
        let w = TAU * 25.0;
        let orbit = |t: f64| Inputs {
            journal_x_m: 0.2e-6 * (w * t).cos(),
            journal_y_m: 1.5e-6 + 0.2e-6 * (w * t).sin(),
            journal_vx_m_s: -0.2e-6 * w * (w * t).sin(),
            journal_vy_m_s: 0.2e-6 * w * (w * t).cos(),
            ..Inputs::default()
        };
        let kind = ModelKind::BearingElement;
        let mut sim = Simulation::new(kind, params, &orbit(0.0), 0.0, None).unwrap();
        let (mut record, mut reused) = (Vec::with_capacity(steps), 0);
        for k in 0..steps {
            if full_set_up {
                sim.segment_memo = SegmentMemo::default();
            }
            let inputs = orbit(k as f64 * h);
            let t0 = sim.now();
            sim.do_step(&inputs, h).unwrap();
            reused += usize::from(sim.segment_memo.start.is_some_and(|(t, _)| t < t0));
            let snapshot = crate::fmu::state_format::Snapshot {
                machine: crate::fmu::state_format::RecordedState::StepComplete,
                values: crate::model::Values {
                    params: params.clone(),
                    inputs,
                    outputs: Default::default(),
                },
                experiment: Default::default(),
                simulation: Some(sim.clone()),
            };
            let state = crate::fmu::state_format::serialize(kind, &snapshot).unwrap();
            record.push(format!("{:?} {state:?}", sim.outputs(&inputs)));
        }
        (record, reused)
    }

    #[test]
    fn a_new_journal_keeps_the_segment_set_up_with_the_bits_of_a_full_one() {
        // The journal moves at every step and the shaft speed does not: most inputs reuse the
        // set-up, and outputs and states stay those of a full set-up at every input, to the bit
        // (a kept edge an ulp off would move every step after it).
        let mut cases: Vec<(&str, Params)> = Vec::new();
        for case in ["OR3", "IR3", "BALL", "healthy"] {
            let mut p = Params::default();
            cases::case(case).unwrap().apply(&mut p);
            cases.push((case, p));
        }
        let mut ball_path = cases[0].1.clone();
        ball_path.fault_profile = 2;
        cases.push(("OR3, ball path", ball_path));
        let mut three = cases[0].1.clone();
        three.more_faults[0].location = 2;
        three.more_faults[1].location = 3;
        three.more_faults[1].ball = 4;
        cases.push(("OR3 + IR + ball 4", three));
        let mut wandering = cases[2].1.clone();
        wandering.rig.ball_wander_rad = 0.3;
        cases.push(("BALL, wandering axis", wandering));
        for (name, p) in &cases {
            let (kept, reused) = orbiting_journal(p, 2000, false);
            let (full, _) = orbiting_journal(p, 2000, true);
            assert!(
                reused > 1000 || *name == "healthy",
                "{name}: {reused} of 2000 reused"
            );
            for (k, (a, b)) in kept.iter().zip(&full).enumerate() {
                assert_eq!(a, b, "{name}: step {k}");
            }
        }
    }

    /// A snapshot of a running OR3 model with slip, as fmi2GetFMUstate takes it.
    fn running_snapshot() -> crate::fmu::state_format::Snapshot {
        let mut params = Params::default();
        cases::case("OR3").unwrap().apply(&mut params);
        let inputs = Inputs::default();
        let mut sim =
            Simulation::new(ModelKind::RollingBearing, &params, &inputs, 0.0, None).unwrap();
        for _ in 0..200 {
            sim.do_step(&inputs, 1.0 / 51200.0).unwrap();
        }
        crate::fmu::state_format::Snapshot {
            machine: crate::fmu::state_format::RecordedState::StepComplete,
            values: crate::model::Values {
                params,
                inputs,
                outputs: Default::default(),
            },
            experiment: Default::default(),
            simulation: Some(sim),
        }
    }

    /// Serializes `snapshot` (a valid checksum over whatever it holds) and reads it back.
    fn reread(snapshot: &crate::fmu::state_format::Snapshot) -> Result<(), String> {
        use crate::fmu::state_format;
        let bytes = state_format::serialize(ModelKind::RollingBearing, snapshot)?;
        state_format::deserialize(ModelKind::RollingBearing, &bytes).map(|_| ())
    }

    #[test]
    fn forged_states_with_a_valid_checksum_are_refused() {
        type Forgery = (&'static str, fn(&mut Simulation));
        let forgeries: [Forgery; 16] = [
            ("a ball too few", |s| {
                s.balls.offset.pop();
            }),
            ("a jitter too many", |s| {
                let n = s.balls.len();
                s.slip = SlipJitter::new(0.01, 0, 1.0, n + 1);
            }),
            ("a ball's sine", |s| s.balls.set_offset(0, 0.5)),
            ("a negative step size", |s| match &mut s.integrator {
                Integrator::Rig(d) => {
                    let mut v = serde_json::to_value(&*d).unwrap();
                    v["DormandPrince"]["h"] = serde_json::json!(-1.0);
                    *d = serde_json::from_value(v).unwrap();
                }
                _ => unreachable!(),
            }),
            ("a NaN communication time", |s| s.time = f64::NAN),
            ("a communication time after the integrator", |s| {
                s.time += 1.0
            }),
            ("another start", |s| s.epoch = 5.0),
            ("a spall edge in the past", |s| s.next_edge = -1.0),
            ("a rebase in the past", |s| s.next_rebase = -1.0),
            ("NaN redraw times", |s| {
                let mut k = s.kin;
                k.t_ref = f64::NAN;
                s.slip.schedule_all(&k, 0.0);
            }),
            ("a doubled cage speed", |s| s.kin.cage_speed *= 2.0),
            ("a cage angle beyond a turn", |s| s.kin.cage.frac = 7.0),
            ("a stiffer contact", |s| s.structure.law.stiffness *= 2.0),
            ("another drive", |s| s.drive.load_y = 1e4),
            ("infinite noise", |s| s.noise.ax = f64::INFINITY),
            ("a NaN ball offset", |s| s.balls.offset[0] = f64::NAN),
        ];
        let genuine = running_snapshot();
        assert_eq!(reread(&genuine), Ok(()), "the genuine state");
        for (what, forge) in forgeries {
            let mut snapshot = genuine.clone();
            forge(snapshot.simulation.as_mut().unwrap());
            match reread(&snapshot) {
                Err(e) => assert!(e.contains("inconsistent"), "{what}: {e}"),
                Ok(()) => panic!("{what}: accepted"),
            }
        }
    }

    #[test]
    fn a_state_whose_balls_or_spalls_are_on_other_rows_is_refused() {
        // A forged double row in a single-row model (balls and slip agreeing with each other)
        // and a spall moved to a row the bearing does not have: neither is what the
        // parameters give.
        use crate::bearing::rows::RowLayout;
        let genuine = running_snapshot();
        let mut snapshot = genuine.clone();
        let s = snapshot.simulation.as_mut().unwrap();
        let layout = RowLayout {
            rows: 2,
            ..*s.balls.layout()
        };
        s.balls = BallSet::in_rows(layout);
        s.slip = SlipJitter::in_rows(0.01, 0, 1.0, layout);
        assert!(reread(&snapshot).unwrap_err().contains("inconsistent"));
        let mut snapshot = genuine;
        snapshot.simulation.as_mut().unwrap().structure.spalls[0].row = 1;
        assert!(reread(&snapshot).unwrap_err().contains("inconsistent"));
    }

    #[test]
    fn a_state_taken_in_the_error_state_may_hold_what_made_the_step_fail() {
        // A step that failed (a non-finite state) leaves the instance in the Error state with
        // that simulation, and fmi2GetFMUstate may be called there: such a state is genuine.
        let mut snapshot = running_snapshot();
        snapshot.machine = crate::fmu::state_format::RecordedState::Error;
        snapshot.simulation.as_mut().unwrap().noise.ax = f64::NAN;
        assert_eq!(reread(&snapshot), Ok(()));
        // Its structure is still checked.
        snapshot.simulation.as_mut().unwrap().balls.offset.pop();
        assert!(reread(&snapshot).is_err());
    }

    #[test]
    fn a_step_cap_beyond_any_step_the_error_control_takes_is_no_cap() {
        // solver.max_step >= 1.7e10 s failed the first step with "step size underflow" (the
        // underflow test scaled with the cap). A cap above the model's steps (≈ 1e-5 s) caps
        // nothing: 1e12 s and f64::MAX give the bits of 1 ms, also over a one-second step.
        let run = |max_step: f64| {
            let mut params = Params::default();
            cases::case("OR3").unwrap().apply(&mut params);
            params.max_step_s = max_step;
            let inputs = Inputs::default();
            let mut sim =
                Simulation::new(ModelKind::RollingBearing, &params, &inputs, 0.0, None).unwrap();
            let mut out = Vec::new();
            for _ in 0..100 {
                sim.do_step(&inputs, 1.0 / 51200.0).unwrap();
                out.push(sim.outputs(&inputs).sensor_ay.to_bits());
            }
            sim.do_step(&inputs, 1.0).unwrap();
            out.push(sim.outputs(&inputs).sensor_ay.to_bits());
            out
        };
        let reference = run(1e-3);
        assert_eq!(run(1e12), reference);
        assert_eq!(run(f64::MAX), reference);
    }

    #[test]
    #[cfg_attr(not(target_arch = "x86_64"), ignore = "AVX exists only on x86-64")]
    fn the_avx_path_of_the_whole_model_gives_the_portable_bits() {
        // The portable code (CPUs without AVX and FMA) must reproduce the AVX path exactly: the
        // whole model, integrator, contact sums, dynamics and outputs, through spall edges.
        let avx = crate::simd::avx_to_compare();
        for (kind, case) in [
            (ModelKind::RollingBearing, "OR3"),
            (ModelKind::RollingBearing, "BALL"),
            (ModelKind::BearingElement, "IR3"),
        ] {
            let fast = run(kind, case, 2000, avx);
            let portable = run(kind, case, 2000, Isa::Portable);
            assert_eq!(fast.1, portable.1, "{case}: solver counts");
            for (k, (a, b)) in fast.0.iter().zip(&portable.0).enumerate() {
                assert_eq!(a, b, "{case}, step {k}");
            }
        }
    }

    #[test]
    fn a_simulation_computes_with_what_the_cpu_has_and_a_restored_one_asks_again() {
        let inputs = Inputs::default();
        let sim = |isa| {
            Simulation::with_isa(
                ModelKind::RollingBearing,
                &Params::default(),
                &inputs,
                0.0,
                0.0,
                None,
                isa,
            )
            .unwrap()
        };
        assert_eq!(sim(Isa::detect()).isa(), Isa::detect());
        // as an FMU state saves it (postcard)
        let saved = postcard::to_allocvec(&sim(Isa::Portable)).unwrap();
        let restored: Simulation = postcard::from_bytes(&saved).unwrap();
        assert_eq!(restored.isa(), Isa::detect());
    }

    #[test]
    fn ball_angles_follow_the_cage_angle_output_whatever_the_start_time() {
        // ball 1 sits at the cage angle plus its slip offset; a host starting at t = 1 s sees
        // the same model (the clock counts from the start), so the same angles
        let angles = |start: f64| {
            let mut sim = Simulation::new(
                ModelKind::RollingBearing,
                &Params::default(),
                &Inputs::default(),
                start,
                None,
            )
            .unwrap();
            sim.do_step(&Inputs::default(), 1e-3).unwrap();
            let cage = sim.outputs(&Inputs::default()).cage_angle;
            (cage, sim.ball_angles())
        };
        let (cage0, balls0) = angles(0.0);
        let (cage1, balls1) = angles(1.0);
        // 1e-12 rad: the round-off of 1.001 s - 1 s; the host clock's error would be the
        // cage's turn in 1 s (2π·FTF·1 s, tens of rad)
        assert!((cage0 - cage1).abs() < 1e-12, "{cage0} vs {cage1}");
        for (a, b) in balls0.iter().zip(&balls1) {
            assert!((a - b).abs() < 1e-12, "{a} vs {b}");
        }
    }

    #[test]
    fn events_closer_than_a_step_can_take_are_stopped_by_the_event_limit() {
        // The input limits (shaft.speed ≤ 3.04e3 rad/s) keep a host from getting here, so the
        // inputs are applied past them: at 3e9 rad/s the balls cross the outer-race spall's
        // edges ≈ 2e10 times a second, a few hundred thousand times in one communication step.
        // The step must end with an error naming the events, not run for hours.
        let mut params = Params::default();
        cases::case("OR3").unwrap().apply(&mut params);
        let slow = Inputs::default();
        let mut sim =
            Simulation::new(ModelKind::RollingBearing, &params, &slow, 0.0, None).unwrap();
        let absurd = Inputs {
            shaft_speed_rad_s: 3e9,
            ..slow
        };
        sim.apply_inputs(0.0, &absurd);
        let started = std::time::Instant::now();
        match sim.do_step(&absurd, 1.0 / 51200.0) {
            Err(StepError::Failed(e)) => assert!(
                e.contains("events (spall edges, slip redraws) in one step"),
                "{e}"
            ),
            other => panic!("expected the event limit, got {other:?}"),
        }
        assert!(started.elapsed().as_secs_f64() < 30.0);
    }
}
