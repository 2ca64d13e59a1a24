//! The complete, flat set of model parameters and inputs as the variable table sees them.
//! Enumerations are kept as their FMI integer values here and turned into types by `Config`.

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Mass, stiffness and viscous damping of one body on its support.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Body {
    /// Mass, kg (`inner.mass`, `outer.mass`, `resonator.mass`).
    pub mass_kg: f64,
    /// Support stiffness, N/m (`inner.stiffness`, `outer.stiffness`, `resonator.stiffness`).
    pub stiffness_n_per_m: f64,
    /// Viscous support damping, N.s/m (`inner.damping`, `outer.damping`, `resonator.damping`).
    pub damping_ns_per_m: f64,
}

/// Every parameter of both models (docs/model.md §5 defaults; docs/interface.md names).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Params {
    /// `bearing.n_balls`: number of balls N_b.
    pub n_balls: i32,
    /// `bearing.pitch_diameter`: pitch diameter D_p, m.
    pub pitch_diameter_m: f64,
    /// `bearing.ball_diameter`: ball diameter D_b, m.
    pub ball_diameter_m: f64,
    /// `bearing.contact_angle`: contact angle alpha, rad.
    pub contact_angle_rad: f64,
    /// `bearing.radial_clearance`: radial clearance per ball g (half the diametral clearance), m.
    pub radial_clearance_m: f64,
    /// `bearing.inner_groove_curvature`: inner groove curvature ratio f_i = r_groove/D_b (dimensionless).
    pub inner_groove_curvature: f64,
    /// `bearing.outer_raceway`: outer raceway shape, `OuterRaceway`: 1 spherical, 2 groove.
    pub outer_raceway: i32,
    /// `bearing.outer_groove_curvature`: outer groove curvature ratio f_o, groove raceway only (dimensionless).
    pub outer_groove_curvature: f64,
    /// `material.youngs_modulus`: Young's modulus of balls and races, Pa.
    pub youngs_modulus_pa: f64,
    /// `material.poisson_ratio`: Poisson's ratio of balls and races.
    pub poisson_ratio: f64,
    /// `contact.stiffness`: load-deflection constant K of Q = K delta^n, N/m^n; 0 = computed from
    /// geometry and material.
    pub contact_stiffness: f64,
    /// `contact.exponent`: load-deflection exponent n of Q = K delta^n (1.5 for balls).
    pub contact_exponent: f64,
    /// `inner.*`: shaft and inner race (mass m_i, centring stiffness k_i, damping c_i); RollingBearing only.
    pub inner: Body,
    /// `outer.*`: outer race and housing (mass m_o, housing support stiffness k_o, damping c_o).
    pub outer: Body,
    /// `resonator.*`: the unit resonator carrying the sensor (m_r, k_r, c_r).
    pub resonator: Body,
    /// `unbalance.mass_eccentricity`: rotating unbalance m_u e on the shaft, kg.m; RollingBearing only.
    pub unbalance_kg_m: f64,
    /// `fault.location`: where the spall is, `FaultLocation`: 0 none, 1 outer race, 2 inner race, 3 ball.
    pub fault_location: i32,
    /// `fault.width`: circumferential spall width W, m.
    pub fault_width_m: f64,
    /// `fault.depth`: spall depth D, m.
    pub fault_depth_m: f64,
    /// `fault.angle`: angle of the outer spall centre / of the inner spall centre at t = 0, rad.
    pub fault_angle_rad: f64,
    /// `fault.ball`: the ball that carries a ball spall, 1-based.
    pub fault_ball: i32,
    /// `fault.profile`: depth profile across the spall, `SpallProfile`: 1 rectangular, 2 ball_path.
    pub fault_profile: i32,
    /// `slip.amplitude`: slip jitter amplitude phi_slip (redrawn on the unloaded side), rad.
    pub slip_amplitude_rad: f64,
    /// `slip.seed`: seed of the slip generator (ChaCha8).
    pub slip_seed: i32,
    /// `sensor.noise_rms`: RMS of the Gaussian noise added to `sensor.ax` and `sensor.ay` at each
    /// communication point, m/s2.
    pub noise_rms_m_per_s2: f64,
    /// `sensor.noise_seed`: seed of the sensor-noise generator.
    pub noise_seed: i32,
    /// `solver.rel_tol`: integrator relative tolerance (a tighter fmi2SetupExperiment tolerance is
    /// used instead).
    pub rel_tol: f64,
    /// `solver.max_step`: largest integrator step, s.
    pub max_step_s: f64,
    /// `solver.method`: 1 Dormand–Prince (the default), 2 exponential (ETDRK4).
    pub solver_method: i32,
    /// `solver.keep_angles`: 1 keeps the ball, cage and shaft angles and the events scheduled
    /// from them across a new input at an unchanged shaft speed (no re-referencing; the last
    /// bits of the angles differ from a re-referenced run's); 0 (the default) re-references
    /// them at every new input.
    pub keep_angles: i32,
    /// `load.angle`: nominal load direction psi_W (the load-zone centre; slip redrawn opposite it),
    /// rad; BearingElement only.
    pub load_angle_rad: f64,
    /// `rig.*`: the rig around the bearing (transfer path, shaft forces, background, speed
    /// fluctuation, ball spin axis); every feature off by default.
    pub rig: crate::rig::RigParams,
    /// `fault2.*`, `fault3.*`, `fault4.*`: further localized defects beside `fault.*`, each with
    /// the same fields; none by default.
    pub more_faults: [FaultParams; MORE_FAULTS],
    /// `waviness.*`: the distributed defects of the races and the balls; none by default.
    pub waviness: WavinessParams,
    /// `bearing.type`: what rolls, `BearingType`: 1 deep_groove_ball, 2 cylindrical_roller.
    pub bearing_type: i32,
    /// `bearing.roller_length`: effective roller length l (the line contact's length), m;
    /// cylindrical rollers only.
    pub roller_length_m: f64,
    /// `bearing.rows`: rows of `bearing.n_balls` balls between the same two races (1 or 2).
    pub rows: i32,
    /// `bearing.row_stagger`: the second row's balls' offset in the cage from the first row's,
    /// as a fraction of the ball pitch 2π/N_b (0: side by side, 0.5: half a pitch).
    pub row_stagger: f64,
    /// `fault.row`, `fault2.row` … `fault4.row`: the row (1-based) each spall is on: the row
    /// whose raceway carries a race spall, the row of the ball that carries a ball spall.
    pub fault_rows: [i32; 1 + MORE_FAULTS],
}

impl Params {
    /// The rolling elements of every row, `bearing.n_balls` · `bearing.rows`: the length of
    /// the per-ball outputs (row 1's balls first). Negative counts, which validation refuses,
    /// count as none (one row).
    pub fn rolling_elements(&self) -> usize {
        self.n_balls.max(0) as usize * self.rows.max(1) as usize
    }
}

/// How many localized defects the model carries beside `fault.*` (`fault2.*` … `fault4.*`).
pub const MORE_FAULTS: usize = 3;

/// One localized defect as its `faultN.*` variables give it (the fields of `fault.*`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FaultParams {
    /// `faultN.location`, `FaultLocation`: 0 none, 1 outer race, 2 inner race, 3 ball.
    pub location: i32,
    /// `faultN.width`: circumferential spall width W, m.
    pub width_m: f64,
    /// `faultN.depth`: spall depth D, m.
    pub depth_m: f64,
    /// `faultN.angle`: angle of the outer spall centre / of the inner spall centre at t = 0, rad.
    pub angle_rad: f64,
    /// `faultN.ball`: the ball that carries a ball spall, 1-based.
    pub ball: i32,
    /// `faultN.profile`, `SpallProfile`: 1 rectangular, 2 ball_path.
    pub profile: i32,
}

impl Default for FaultParams {
    /// No defect; the other fields as `fault.*`'s defaults.
    fn default() -> Self {
        FaultParams {
            location: 0,
            width_m: 1.0e-3,
            depth_m: 0.75e-3,
            angle_rad: PI / 2.0,
            ball: 1,
            profile: 1,
        }
    }
}

/// Waviness of one race: its radius deviates by A·cos(p·θ + ψ) at the angle θ on the race.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct RaceWavinessParams {
    /// `waviness.<race>.order`: number of waves p around the race.
    pub order: i32,
    /// `waviness.<race>.amplitude`: radius amplitude A, m (0: a round race).
    pub amplitude_m: f64,
    /// `waviness.<race>.phase`: phase ψ, rad.
    pub phase_rad: f64,
}

/// Waviness of the balls: ball j's radius deviates by A·cos(p·θ_b + ψ + (j−1)·Δψ) at the spin
/// angle θ_b on its surface.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct BallWavinessParams {
    /// `waviness.ball.order`: number of waves p around each ball.
    pub order: i32,
    /// `waviness.ball.amplitude`: radius amplitude A, m (0: round balls).
    pub amplitude_m: f64,
    /// `waviness.ball.phase`: phase ψ of ball 1, rad.
    pub phase_rad: f64,
    /// `waviness.ball.phase_step`: phase increment Δψ from one ball to the next, rad (0: all in
    /// phase).
    pub phase_step_rad: f64,
}

/// `waviness.*`: the races' and the balls' waviness.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct WavinessParams {
    /// `waviness.outer.*`: the outer race (fixed in the housing).
    pub outer: RaceWavinessParams,
    /// `waviness.inner.*`: the inner race (turning with the shaft).
    pub inner: RaceWavinessParams,
    /// `waviness.ball.*`: the balls.
    pub ball: BallWavinessParams,
}

/// Default relative tolerance of the integrator (docs/model.md §7: absolute tolerances scale with it,
/// 5e-13 m and 5e-9 m/s). 5e-7 keeps every case within 5.4e-4 relative RMS of a rtol-1e-10
/// reference (the 1e-3 requirement with a factor-two margin; 1e-6 gives 1.0e-3 for BALL).
pub const DEFAULT_REL_TOL: f64 = 5e-7;
/// Default cap on the integrator step (docs/model.md §7).
pub const DEFAULT_MAX_STEP_S: f64 = 1.0 / 51200.0;

impl Default for Params {
    fn default() -> Self {
        Params {
            n_balls: 12,
            pitch_diameter_m: 34.44e-3,
            ball_diameter_m: 7.12e-3,
            contact_angle_rad: 0.0,
            radial_clearance_m: 0.0,
            inner_groove_curvature: 0.52,
            outer_raceway: 1,
            outer_groove_curvature: 0.53,
            youngs_modulus_pa: 2.08e11,
            poisson_ratio: 0.3,
            contact_stiffness: 0.0,
            contact_exponent: 1.5,
            inner: Body {
                mass_kg: 1.507,
                stiffness_n_per_m: 1.47e5,
                damping_ns_per_m: 1376.8,
            },
            outer: Body {
                mass_kg: 1.043,
                stiffness_n_per_m: 3.13e8,
                damping_ns_per_m: 2210.7,
            },
            resonator: Body {
                mass_kg: 1.0,
                stiffness_n_per_m: 4.535e9,
                damping_ns_per_m: 4812.0,
            },
            unbalance_kg_m: 0.0,
            fault_location: 0,
            fault_width_m: 1.0e-3,
            fault_depth_m: 0.75e-3,
            fault_angle_rad: PI / 2.0,
            fault_ball: 1,
            fault_profile: 1,
            slip_amplitude_rad: 0.01,
            slip_seed: 0,
            noise_rms_m_per_s2: 0.0,
            noise_seed: 0,
            rel_tol: DEFAULT_REL_TOL,
            max_step_s: DEFAULT_MAX_STEP_S,
            solver_method: 1,
            keep_angles: 0,
            load_angle_rad: PI / 2.0,
            rig: crate::rig::RigParams::default(),
            more_faults: [FaultParams::default(); MORE_FAULTS],
            waviness: WavinessParams::default(),
            bearing_type: 1,
            // unused by the default ball bearing; a roller as long as the default ball is wide
            roller_length_m: 7.12e-3,
            rows: 1,
            row_stagger: 0.0,
            fault_rows: [1; 1 + MORE_FAULTS],
        }
    }
}

/// Continuous inputs of both models (each model uses its own subset).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// `shaft.speed`: shaft angular speed omega_s, rad/s.
    pub shaft_speed_rad_s: f64,
    /// `load.x`: external load on the inner race, x, N (RollingBearing).
    pub load_x_n: f64,
    /// `load.y`: external load on the inner race, y, N (RollingBearing).
    pub load_y_n: f64,
    /// `journal.x`: journal (inner race) position x at the communication point, m (BearingElement).
    pub journal_x_m: f64,
    /// `journal.y`: journal (inner race) position y at the communication point, m (BearingElement).
    pub journal_y_m: f64,
    /// `journal.vx`: journal velocity x, held over the communication step, m/s (BearingElement).
    pub journal_vx_m_s: f64,
    /// `journal.vy`: journal velocity y, held over the communication step, m/s (BearingElement).
    pub journal_vy_m_s: f64,
}

impl Default for Inputs {
    fn default() -> Self {
        Inputs {
            shaft_speed_rad_s: 2.0 * PI * 25.0,
            load_x_n: 0.0,
            load_y_n: 50.0,
            journal_x_m: 0.0,
            journal_y_m: 0.0,
            journal_vx_m_s: 0.0,
            journal_vy_m_s: 0.0,
        }
    }
}

/// Groups of outputs that cost their own work at a communication point, so that a host
/// reading only the sensor does not pay for a contact evaluation it never reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct OutputGroups(u8);

impl OutputGroups {
    /// No group.
    pub const NONE: OutputGroups = OutputGroups(0);
    /// Body positions and the sensor accelerations: the interpolated state.
    pub const MOTION: OutputGroups = OutputGroups(1);
    /// Contact and journal forces, ball-load statistics: the interpolated state and a sum over
    /// the balls.
    pub const CONTACT: OutputGroups = OutputGroups(2);
    /// The cage angle, wrapped into [0, 2π).
    pub const CAGE: OutputGroups = OutputGroups(4);
    /// Characteristic frequencies and the contact stiffness in use: inputs and parameters only.
    pub const SETTINGS: OutputGroups = OutputGroups(8);
    /// What the last communication step stored: the journal force averaged over it.
    pub const STEP: OutputGroups = OutputGroups(16);
    /// Every group.
    pub const ALL: OutputGroups = OutputGroups(31);

    /// The groups in `self` or in `other`.
    pub const fn union(self, other: OutputGroups) -> OutputGroups {
        OutputGroups(self.0 | other.0)
    }

    /// The groups of `self` not in `other`.
    pub const fn minus(self, other: OutputGroups) -> OutputGroups {
        OutputGroups(self.0 & !other.0)
    }

    /// Whether `self` and `other` share a group.
    pub const fn intersects(self, other: OutputGroups) -> bool {
        self.0 & other.0 != 0
    }

    /// Whether no group is in `self`.
    pub const fn is_empty(self) -> bool {
        self.0 == 0
    }
}

/// Everything the models report (SI units; frequencies in Hz). Each field is read by one row of
/// the variable table and written by [`Simulation::update_outputs`](super::Simulation::update_outputs)
/// for the group the row names: a new output is a field, its row and its computation (the tests
/// find the fields through serde, with no list of them to keep).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Outputs {
    /// `inner.x`: inner race displacement x, m.
    pub inner_x: f64,
    /// `inner.y`: inner race displacement y, m.
    pub inner_y: f64,
    /// `outer.x`: outer race (housing) displacement x, m.
    pub outer_x: f64,
    /// `outer.y`: outer race (housing) displacement y, m.
    pub outer_y: f64,
    /// `resonator.x`: resonator displacement x, m.
    pub resonator_x: f64,
    /// `resonator.y`: resonator displacement y, m.
    pub resonator_y: f64,
    /// `sensor.ax`: resonator acceleration x (sensor), m/s2.
    pub sensor_ax: f64,
    /// `sensor.ay`: resonator acceleration y (sensor, the chapter's accelerometer), m/s2.
    pub sensor_ay: f64,
    /// `contact.fx`: total force of the balls on the outer race, x, N.
    pub contact_fx: f64,
    /// `contact.fy`: total force of the balls on the outer race, y, N.
    pub contact_fy: f64,
    /// `contact.max_ball_load`: largest ball load, N.
    pub max_ball_load: f64,
    /// `contact.loaded_balls`: number of balls in contact.
    pub loaded_balls: i32,
    /// `cage.angle`: cage angle, wrapped to [0, 2π), rad.
    pub cage_angle: f64,
    /// `freq.ftf`: fundamental train frequency at the current speed, Hz.
    pub ftf_hz: f64,
    /// `freq.bpfo`: ball pass frequency, outer race, at the current speed, Hz.
    pub bpfo_hz: f64,
    /// `freq.bpfi`: ball pass frequency, inner race, at the current speed, Hz.
    pub bpfi_hz: f64,
    /// `freq.bsf`: ball spin frequency at the current speed, Hz.
    pub bsf_hz: f64,
    /// `journal.fx`: force of the bearing on the journal, x (= -`contact.fx`), N.
    pub journal_fx: f64,
    /// `journal.fy`: force of the bearing on the journal, y (= -`contact.fy`), N.
    pub journal_fy: f64,
    /// `journal.fx_mean`: `journal.fx` averaged over the last communication step, N.
    pub journal_fx_mean: f64,
    /// `journal.fy_mean`: `journal.fy` averaged over the last communication step, N.
    pub journal_fy_mean: f64,
    /// `contact.stiffness_used`: the load-deflection constant K actually used, N/m^n.
    pub contact_stiffness_used: f64,
}
