//! The complete, flat set of model parameters and inputs as the variable table sees them.
//! Enumerations are kept as their FMI integer values here and turned into types by `Config`.

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Mass, stiffness and viscous damping of one body on its support.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Body {
    pub mass_kg: f64,
    pub stiffness_n_per_m: f64,
    pub damping_ns_per_m: f64,
}

/// Every parameter of both models (docs/model.md §5 defaults; docs/interface.md names).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Params {
    pub n_balls: i32,
    pub pitch_diameter_m: f64,
    pub ball_diameter_m: f64,
    pub contact_angle_rad: f64,
    pub radial_clearance_m: f64,
    pub inner_groove_curvature: f64,
    /// `OuterRaceway`: 1 spherical, 2 groove.
    pub outer_raceway: i32,
    pub outer_groove_curvature: f64,
    pub youngs_modulus_pa: f64,
    pub poisson_ratio: f64,
    /// 0 = computed from geometry and material.
    pub contact_stiffness: f64,
    pub contact_exponent: f64,
    pub inner: Body,
    pub outer: Body,
    pub resonator: Body,
    pub unbalance_kg_m: f64,
    /// `FaultLocation`: 0 none, 1 outer race, 2 inner race, 3 ball.
    pub fault_location: i32,
    pub fault_width_m: f64,
    pub fault_depth_m: f64,
    pub fault_angle_rad: f64,
    /// 1-based ball index.
    pub fault_ball: i32,
    /// `SpallProfile`: 1 rectangular, 2 ball_path.
    pub fault_profile: i32,
    pub slip_amplitude_rad: f64,
    pub slip_seed: i32,
    pub noise_rms_m_per_s2: f64,
    pub noise_seed: i32,
    pub rel_tol: f64,
    pub max_step_s: f64,
    /// BearingElement: nominal load direction (the load-zone centre).
    pub load_angle_rad: f64,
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
            load_angle_rad: PI / 2.0,
        }
    }
}

/// Continuous inputs of both models (each model uses its own subset).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    pub shaft_speed_rad_s: f64,
    pub load_x_n: f64,
    pub load_y_n: f64,
    pub journal_x_m: f64,
    pub journal_y_m: f64,
    pub journal_vx_m_s: f64,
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
    pub const ALL: OutputGroups = OutputGroups(15);

    pub const fn union(self, other: OutputGroups) -> OutputGroups {
        OutputGroups(self.0 | other.0)
    }

    /// The groups of `self` not in `other`.
    pub const fn minus(self, other: OutputGroups) -> OutputGroups {
        OutputGroups(self.0 & !other.0)
    }

    pub const fn intersects(self, other: OutputGroups) -> bool {
        self.0 & other.0 != 0
    }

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
    pub inner_x: f64,
    pub inner_y: f64,
    pub outer_x: f64,
    pub outer_y: f64,
    pub resonator_x: f64,
    pub resonator_y: f64,
    pub sensor_ax: f64,
    pub sensor_ay: f64,
    pub contact_fx: f64,
    pub contact_fy: f64,
    pub max_ball_load: f64,
    pub loaded_balls: i32,
    pub cage_angle: f64,
    pub ftf_hz: f64,
    pub bpfo_hz: f64,
    pub bpfi_hz: f64,
    pub bsf_hz: f64,
    pub journal_fx: f64,
    pub journal_fy: f64,
    pub contact_stiffness_used: f64,
}
