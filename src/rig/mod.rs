//! The rig around the bearing (docs/model.md "The rig around the bearing"): what a real machine
//! adds between the bearing and the accelerometer. A transfer path of structural modes and
//! the machine's mount driven by the force on the housing, shaft-synchronous forces (unbalance, misalignment, looseness),
//! a coloured background, a fluctuating shaft speed and a ball spall that strikes only when the
//! ball's wandering spin axis brings it round. Plain physics, no I/O; every feature is off at
//! its default, and then nothing here runs.

pub mod antialias;
pub mod ball_spin;
pub mod drive;
pub mod modes;
pub mod params;
pub mod shaft;
pub mod speed;

pub use antialias::AntiAlias;
pub use ball_spin::BallWander;
pub use drive::DriveTones;
pub use modes::{Mode, ModeState};
pub use params::{MAX_MODES, ModeParams, RigParams};
pub use shaft::ShaftForces;
pub use speed::SpeedFluctuation;

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// The rig's random streams, one per feature, so that switching one feature off (an ablation)
/// leaves every other feature's draws as they were.
mod stream {
    pub const FORCE: u64 = 1;
    pub const LOWFREQ: u64 = 2;
    pub const PHASES: u64 = 3;
    pub const WANDER: u64 = 4;
    pub const DRIVE: u64 = 5;
}

fn generator(seed: i32, stream: u64) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::seed_from_u64(seed as i64 as u64);
    rng.set_stream(stream);
    rng
}

/// How many oscillators the transfer path has: the structural modes, then the mount.
const PATH_MODES: usize = MAX_MODES + 1;

/// The running rig: the modes' states on both axes, the background's generators and state,
/// and what the rig adds to the sensor at the communication time.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Rig {
    params: RigParams,
    /// `rig.mode1` … `rig.mode4`, then `rig.mount` (the housing's rigid-body mode: added
    /// last, so a rig without it sums the modes as before).
    modes: [Mode; PATH_MODES],
    /// Each mode's state on x, then y.
    states: [[ModeState; 2]; PATH_MODES],
    shaft: ShaftForces,
    speed: SpeedFluctuation,
    force_rng: ChaCha8Rng,
    lowfreq_rng: ChaCha8Rng,
    /// The low-frequency background on x and y (m/s²).
    lowfreq: (f64, f64),
    /// The ball's spin-axis walk (with `rig.ball.wander` > 0).
    wander: Option<BallWander>,
    /// The electric drive's tones (with `rig.drive.carrier_level` > 0).
    drive: Option<DriveTones>,
    /// The rig's clock: the time from the start of the run to the last step's end (s), for
    /// the drive's tones.
    clock_s: f64,
    /// What the rig adds to sensor.ax, sensor.ay at the communication time (m/s²).
    added: (f64, f64),
}

fn normal(rng: &mut ChaCha8Rng) -> f64 {
    use rand_distr::{Distribution, StandardNormal};
    StandardNormal.sample(rng)
}

impl Rig {
    /// The rig of `p` at the start of a run.
    pub fn new(p: &RigParams) -> Rig {
        let mut phases = generator(p.seed, stream::PHASES);
        let mut draw = || phases.random_range(0.0..TAU);
        let shaft_phases = std::array::from_fn(|_| draw());
        let speed_phases = std::array::from_fn(|_| draw());
        let mut lowfreq_rng = generator(p.seed, stream::LOWFREQ);
        let lowfreq = if p.lowfreq_rms_m_per_s2 > 0.0 {
            // stationary from the start
            let s = p.lowfreq_rms_m_per_s2;
            (s * normal(&mut lowfreq_rng), s * normal(&mut lowfreq_rng))
        } else {
            (0.0, 0.0)
        };
        Rig {
            params: *p,
            modes: std::array::from_fn(|k| Mode::new(p.modes.get(k).unwrap_or(&p.mount))),
            states: [[ModeState::default(); 2]; PATH_MODES],
            shaft: ShaftForces::new(p, &shaft_phases),
            speed: SpeedFluctuation::new(
                p.speed_fluctuation_rms,
                p.speed_fluctuation_hz,
                speed_phases,
            ),
            force_rng: generator(p.seed, stream::FORCE),
            lowfreq_rng,
            lowfreq,
            wander: (p.ball_wander_rad > 0.0).then(|| {
                BallWander::new(
                    p.ball_wander_rad,
                    p.ball_strike_halfangle_rad,
                    generator(p.seed, stream::WANDER),
                )
            }),
            drive: (p.drive_carrier_level_m_per_s2 > 0.0).then(|| {
                let mut phases = generator(p.seed, stream::DRIVE);
                DriveTones::new(
                    p.drive_line_hz,
                    p.drive_modulation,
                    p.drive_carrier_hz,
                    p.drive_carrier_level_m_per_s2,
                    p.drive_carrier_decay,
                    std::array::from_fn(|_| phases.random_range(0.0..TAU)),
                )
            }),
            clock_s: 0.0,
            added: lowfreq,
        }
    }

    /// Puts every mode at rest under the constant force `f` (N, x and y) on the housing: the
    /// run starts in equilibrium.
    pub fn settle(&mut self, f: (f64, f64)) {
        for (m, s) in self.modes.iter().zip(&mut self.states) {
            *s = [m.at_rest(f.0), m.at_rest(f.1)];
        }
    }

    /// Whether the transfer path has a mode: then the model must integrate the contact force's
    /// mean over each step for it.
    pub fn has_modes(&self) -> bool {
        self.params.has_modes()
    }

    /// Whether the sensor signal is the rig's (anything else than the bare resonator).
    pub fn changes_sensor(&self) -> bool {
        self.params.changes_sensor()
    }

    /// The factor on the host's shaft speed at `t` (model clock): exactly 1 without a
    /// fluctuation.
    pub fn speed_factor(&self, t: f64) -> f64 {
        self.speed.factor(t)
    }

    /// Whether the shaft speed fluctuates (`rig.speed.fluctuation_rms` > 0).
    pub fn speed_fluctuates(&self) -> bool {
        self.speed.is_on()
    }

    /// The spin-axis walk of a ball spall, if it wanders.
    pub fn wander_mut(&mut self) -> Option<&mut BallWander> {
        self.wander.as_mut()
    }

    /// The spin-axis walk (read only).
    pub fn wander(&self) -> Option<&BallWander> {
        self.wander.as_ref()
    }

    /// Advances the rig over a communication step of `h` s: `contact_mean` is the mean force of
    /// the balls on the outer race over the step (N), `theta0` the shaft angle at the step's
    /// start, `omega` the shaft speed over it.
    pub fn step(&mut self, h: f64, contact_mean: (f64, f64), theta0: f64, omega: f64) {
        let mut a = (0.0, 0.0);
        if self.has_modes() {
            let mut f = contact_mean;
            if self.shaft.is_on() {
                let s = self.shaft.step_mean(theta0, omega, h);
                f = (f.0 + s.0, f.1 + s.1);
            }
            if self.params.force_psd_n2_per_hz > 0.0 {
                // white noise of one-sided PSD S averaged over h: variance S / (2h)
                let sigma = (self.params.force_psd_n2_per_hz / (2.0 * h)).sqrt();
                f.0 += sigma * normal(&mut self.force_rng);
                f.1 += sigma * normal(&mut self.force_rng);
            }
            for (m, s) in self.modes.iter_mut().zip(&mut self.states) {
                if m.is_on() {
                    a.0 += m.step(&mut s[0], h, f.0);
                    a.1 += m.step(&mut s[1], h, f.1);
                }
            }
        }
        let rms = self.params.lowfreq_rms_m_per_s2;
        if rms > 0.0 {
            // first-order low-pass (Ornstein–Uhlenbeck) noise sampled exactly
            let r = (-TAU * self.params.lowfreq_corner_hz * h).exp();
            let k = rms * (1.0 - r * r).sqrt();
            self.lowfreq = (
                r * self.lowfreq.0 + k * normal(&mut self.lowfreq_rng),
                r * self.lowfreq.1 + k * normal(&mut self.lowfreq_rng),
            );
        }
        if let Some(d) = &self.drive {
            // the motor frame carries the tones on both axes alike
            let tones = d.step_mean(self.clock_s, h);
            a = (a.0 + tones, a.1 + tones);
        }
        self.clock_s += h;
        self.added = (a.0 + self.lowfreq.0, a.1 + self.lowfreq.1);
    }

    /// The sensor's (x, y) from the resonator's acceleration: `rig.resonator.gain` times it
    /// plus what the rig adds.
    #[inline]
    pub fn sensor(&self, resonator: (f64, f64)) -> (f64, f64) {
        let g = self.params.resonator_gain;
        (
            g * resonator.0 + self.added.0,
            g * resonator.1 + self.added.1,
        )
    }

    /// The sensor's steady-state acceleration amplitude per newton of a sinusoidal force along
    /// one axis at `f_hz`, through every mode (the transfer path's |H(f)|).
    pub fn accelerance(&self, f_hz: f64) -> f64 {
        let (re, im) = self
            .modes
            .iter()
            .filter(|m| m.is_on())
            .map(|m| m.accelerance_complex(f_hz))
            .fold((0.0, 0.0), |a, b| (a.0 + b.0, a.1 + b.1));
        re.hypot(im)
    }

    /// The shaft-synchronous forces.
    pub fn shaft_forces(&self) -> &ShaftForces {
        &self.shaft
    }

    /// Checks a rig restored from bytes against the parameters: the same constants, and with
    /// `usable` (a state that may be stepped on) finite states.
    pub fn check_restored(&self, p: &RigParams, usable: bool) -> Result<(), String> {
        let fresh = Rig::new(p);
        let finite = self
            .states
            .iter()
            .flatten()
            .all(|s| s.u.is_finite() && s.v.is_finite())
            && self.lowfreq.0.is_finite()
            && self.lowfreq.1.is_finite()
            && self.added.0.is_finite()
            && self.added.1.is_finite()
            && self.clock_s.is_finite();
        let same = self.params == *p
            && self.modes == fresh.modes
            && self.shaft == fresh.shaft
            && self.speed == fresh.speed
            && self.wander.is_some() == fresh.wander.is_some()
            && self.drive == fresh.drive;
        if !(same && (finite || !usable)) {
            return Err(
                "the rig's constants differ from its parameters or its state is not finite".into(),
            );
        }
        if let Some(w) = &self.wander {
            w.check_restored(p.ball_wander_rad, p.ball_strike_halfangle_rad)?;
        }
        Ok(())
    }
}
