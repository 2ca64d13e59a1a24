//! The rows of the variable table: every variable's name, value reference, causality,
//! variability, unit, description, valid range and where its value lives in [`Values`](super::Values).

use super::Range;
use super::enums::{BEARING_TYPE, FAULT_LOCATION, OUTER_RACEWAY, SOLVER_METHOD, SPALL_PROFILE};
use super::types::{Access, Causality, Feedthrough, ModelKind, Models, Variability, Variable};
use crate::model::params::OutputGroups;
use crate::model::range::{Factor, Relation};
use crate::model::validity;
use std::f64::consts::FRAC_PI_2;

/// The smallest `solver.max_step` accepted (s): below a nanosecond (a 1 GHz rate, far beyond
/// any mode the model has) a step cap only makes a run take forever.
pub const MIN_MAX_STEP_S: f64 = 1e-9;

macro_rules! real_param {
    ($name:literal, $vr:literal, $unit:expr, $desc:literal, $range:expr, $models:expr, $($field:tt)+) => {
        Variable {
            name: $name, value_reference: $vr, causality: Causality::Parameter, variability: Variability::Fixed,
            unit: $unit, display_unit: None, enum_type: None, description: $desc, range: $range, models: $models,
            feedthrough: Feedthrough::None, needs: OutputGroups::NONE,
            access: Access::Real { get: |v| v.params.$($field)+, set: Some(|v, x| v.params.$($field)+ = x) },
        }
    };
}

macro_rules! int_param {
    ($name:literal, $vr:literal, $enum:expr, $desc:literal, $range:expr, $($field:tt)+) => {
        Variable {
            name: $name, value_reference: $vr, causality: Causality::Parameter, variability: Variability::Fixed,
            unit: None, display_unit: None, enum_type: $enum, description: $desc, range: $range, models: Models::Both,
            feedthrough: Feedthrough::None, needs: OutputGroups::NONE,
            access: Access::Integer { get: |v| v.params.$($field)+, set: Some(|v, x| v.params.$($field)+ = x) },
        }
    };
}

macro_rules! real_input {
    ($name:literal, $vr:literal, $unit:literal, $desc:literal, $range:expr, $models:expr, $field:ident) => {
        Variable {
            name: $name,
            value_reference: $vr,
            causality: Causality::Input,
            variability: Variability::Continuous,
            unit: Some($unit),
            display_unit: None,
            enum_type: None,
            description: $desc,
            range: $range,
            models: $models,
            feedthrough: Feedthrough::None,
            needs: OutputGroups::NONE,
            access: Access::Real {
                get: |v| v.inputs.$field,
                set: Some(|v, x| v.inputs.$field = x),
            },
        }
    };
}

macro_rules! real_output {
    ($name:literal, $vr:literal, $unit:expr, $desc:literal, $models:expr, $feed:expr, $needs:expr, $field:ident) => {
        Variable {
            name: $name,
            value_reference: $vr,
            causality: Causality::Output,
            variability: Variability::Continuous,
            unit: $unit,
            display_unit: None,
            enum_type: None,
            description: $desc,
            range: Range::FINITE,
            models: $models,
            feedthrough: $feed,
            needs: $needs,
            access: Access::Real {
                get: |v| v.outputs.$field,
                set: None,
            },
        }
    };
}

pub(super) const RIG: Models = Models::Only(ModelKind::RollingBearing);
pub(super) const ELEMENT: Models = Models::Only(ModelKind::BearingElement);
pub(super) const BOTH: Models = Models::Both;
pub(super) const M: Option<&str> = Some("m");
pub(super) const RAD: Option<&str> = Some("rad");
const PA: Option<&str> = Some("Pa");
const KG: Option<&str> = Some("kg");
const N_PER_M: Option<&str> = Some("N/m");
const NS_PER_M: Option<&str> = Some("N.s/m");
const NONE: Option<&str> = None;
const HZ: Option<&str> = Some("Hz");
const PER_KG: Option<&str> = Some("1/kg");
use Feedthrough::{JournalPosition as JOURNAL, None as NO_FEED, ShaftSpeed as SPEED};

/// The highest waviness order accepted: beyond a few hundred waves the lines leave the
/// resonator's band and waviness becomes roughness, which a contact model of whole balls does
/// not resolve.
pub const MAX_WAVINESS_ORDER: f64 = 500.0;
/// The largest waviness amplitude accepted (m): 10 µm, beyond the fractions of a micrometre to
/// a few micrometres of real waviness (Sopanen & Mikkola 2003, Part 2) and still a small part
/// of a ball's deflection limit (the deflection check counts it, src/bearing/waviness.rs).
pub const MAX_WAVINESS_AMPLITUDE_M: f64 = 1e-5;

/// The table. Value references: parameters 1–99, inputs 100–199, outputs 200–299; unique across types.
pub static VARIABLES: &[Variable] = &[
    int_param!(
        "bearing.n_balls",
        1,
        None,
        "number of balls N_b",
        Range::at_least(3.0).and(
            Relation::product_less_than(
                "bearing.ball_diameter",
                Factor::PI,
                "bearing.pitch_diameter"
            )
            .because("the balls must fit side by side on the pitch circle")
        ),
        n_balls
    ),
    real_param!(
        "bearing.pitch_diameter",
        2,
        M,
        "pitch diameter D_p",
        Range::POSITIVE.and(Relation::greater_than("bearing.ball_diameter")),
        BOTH,
        pitch_diameter_m
    ),
    real_param!(
        "bearing.ball_diameter",
        3,
        M,
        "ball diameter D_b",
        Range::POSITIVE,
        BOTH,
        ball_diameter_m
    ),
    real_param!(
        "bearing.contact_angle",
        4,
        RAD,
        "contact angle alpha",
        Range::closed_open(0.0, FRAC_PI_2),
        BOTH,
        contact_angle_rad
    ),
    real_param!(
        "bearing.radial_clearance",
        5,
        M,
        "radial clearance per ball g (half the diametral clearance)",
        Range::NON_NEGATIVE.and(
            Relation::less_than("bearing.ball_diameter")
                .because("a clearance as large as the ball lets it fall out between the races")
        ),
        BOTH,
        radial_clearance_m
    ),
    real_param!(
        "bearing.inner_groove_curvature",
        6,
        NONE,
        "inner groove curvature ratio f_i = r_groove/D_b",
        Range::open(0.5, 1.0),
        BOTH,
        inner_groove_curvature
    ),
    int_param!(
        "bearing.outer_raceway",
        7,
        Some(&OUTER_RACEWAY),
        "outer raceway shape",
        Range::closed(1.0, 2.0),
        outer_raceway
    ),
    real_param!(
        "bearing.outer_groove_curvature",
        8,
        NONE,
        "outer groove curvature ratio f_o (groove raceway only)",
        Range::open(0.5, 1.0),
        BOTH,
        outer_groove_curvature
    ),
    real_param!(
        "material.youngs_modulus",
        9,
        PA,
        "Young's modulus of balls and races",
        Range::POSITIVE,
        BOTH,
        youngs_modulus_pa
    ),
    real_param!(
        "material.poisson_ratio",
        10,
        NONE,
        "Poisson's ratio of balls and races",
        Range::open(0.0, 0.5),
        BOTH,
        poisson_ratio
    ),
    real_param!(
        "contact.stiffness",
        11,
        Some("N/m^n"),
        "load-deflection constant K of Q = K delta^n; 0 = from geometry and material",
        Range::NON_NEGATIVE,
        BOTH,
        contact_stiffness
    ),
    real_param!(
        "contact.exponent",
        12,
        NONE,
        "load-deflection exponent n of a given contact.stiffness (from geometry: 1.5 balls, 10/9 rollers)",
        Range::above(1.0).and(Relation::unless(1.5, "contact.stiffness", 0.0).because(
            "K from geometry comes with its own exponent (3/2 for balls, 10/9 for rollers)"
        )),
        BOTH,
        contact_exponent
    ),
    real_param!(
        "outer.mass",
        13,
        KG,
        "mass of outer race and housing m_o",
        Range::POSITIVE,
        BOTH,
        outer.mass_kg
    ),
    real_param!(
        "outer.stiffness",
        14,
        N_PER_M,
        "housing support stiffness k_o",
        Range::POSITIVE,
        BOTH,
        outer.stiffness_n_per_m
    ),
    real_param!(
        "outer.damping",
        15,
        NS_PER_M,
        "housing support damping c_o",
        Range::NON_NEGATIVE,
        BOTH,
        outer.damping_ns_per_m
    ),
    real_param!(
        "resonator.mass",
        16,
        KG,
        "unit resonator mass m_r",
        Range::POSITIVE,
        BOTH,
        resonator.mass_kg
    ),
    real_param!(
        "resonator.stiffness",
        17,
        N_PER_M,
        "resonator stiffness k_r",
        Range::POSITIVE,
        BOTH,
        resonator.stiffness_n_per_m
    ),
    real_param!(
        "resonator.damping",
        18,
        NS_PER_M,
        "resonator damping c_r",
        Range::NON_NEGATIVE,
        BOTH,
        resonator.damping_ns_per_m
    ),
    int_param!(
        "fault.location",
        19,
        Some(&FAULT_LOCATION),
        "where the spall is",
        Range::closed(0.0, 3.0),
        fault_location
    ),
    real_param!(
        "fault.width",
        20,
        M,
        "circumferential spall width W",
        Range::POSITIVE.and(Relation::less_than("bearing.ball_diameter")),
        BOTH,
        fault_width_m
    ),
    real_param!(
        "fault.depth",
        21,
        M,
        "spall depth D",
        Range::POSITIVE,
        BOTH,
        fault_depth_m
    ),
    real_param!(
        "fault.angle",
        22,
        RAD,
        "angle of the outer spall centre / of the inner spall centre at t = 0",
        Range::FINITE,
        BOTH,
        fault_angle_rad
    ),
    int_param!(
        "fault.ball",
        23,
        None,
        "the ball that carries a ball spall (1-based)",
        Range::at_least(1.0).and(Relation::at_most("bearing.n_balls")),
        fault_ball
    ),
    int_param!(
        "fault.profile",
        24,
        Some(&SPALL_PROFILE),
        "depth profile across the spall",
        Range::closed(1.0, 2.0),
        fault_profile
    ),
    real_param!(
        "slip.amplitude",
        25,
        RAD,
        "slip jitter amplitude phi_slip (redrawn on the unloaded side)",
        Range::NON_NEGATIVE.and(
            Relation::less_than_per(Factor::TWO_PI, "bearing.n_balls")
                .because("a jitter of a ball spacing would let neighbouring balls pass each other")
        ),
        BOTH,
        slip_amplitude_rad
    ),
    int_param!(
        "slip.seed",
        26,
        None,
        "seed of the slip generator (ChaCha8)",
        Range::FINITE,
        slip_seed
    ),
    real_param!(
        "sensor.noise_rms",
        27,
        Some("m/s2"),
        "RMS of Gaussian noise added to sensor.ax and sensor.ay at each communication point",
        Range::NON_NEGATIVE,
        BOTH,
        noise_rms_m_per_s2
    ),
    int_param!(
        "sensor.noise_seed",
        28,
        None,
        "seed of the sensor-noise generator",
        Range::FINITE,
        noise_seed
    ),
    // The acquisition's anti-alias filter (docs/model.md "The acquisition's anti-alias
    // filter"): 140–141.
    real_param!(
        "sensor.antialias_hz",
        140,
        HZ,
        "-3 dB corner of the acquisition's Butterworth anti-alias low-pass on sensor.ax, sensor.ay as sampled at the communication points, below half the sample rate 1/h (0: no filter)",
        Range::NON_NEGATIVE,
        BOTH,
        rig.antialias_hz
    ),
    int_param!(
        "sensor.antialias_order",
        141,
        None,
        "Butterworth order of the anti-alias low-pass (1-8; each pair of orders is a second-order section)",
        Range::closed(1.0, 8.0),
        rig.antialias_order
    ),
    real_param!(
        "solver.rel_tol",
        29,
        NONE,
        "integrator relative tolerance (a tighter fmi2SetupExperiment tolerance is used instead)",
        Range::open(0.0, 1.0),
        BOTH,
        rel_tol
    ),
    real_param!(
        "solver.max_step",
        30,
        Some("s"),
        "largest integrator step",
        Range::at_least(MIN_MAX_STEP_S),
        BOTH,
        max_step_s
    ),
    int_param!(
        "solver.method",
        120,
        Some(&SOLVER_METHOD),
        "integration scheme (the exponential one ignores solver.max_step)",
        Range::closed(1.0, 2.0),
        solver_method
    ),
    int_param!(
        "solver.keep_angles",
        125,
        None,
        "1: a new input at an unchanged shaft speed keeps the angles and the events scheduled from them (no re-referencing: faster for a host that sets inputs at every step, last bits differ); 0: re-reference at every new input",
        Range::closed(0.0, 1.0),
        keep_angles
    ),
    real_param!(
        "inner.mass",
        31,
        KG,
        "mass of shaft and inner race m_i",
        Range::POSITIVE,
        RIG,
        inner.mass_kg
    ),
    real_param!(
        "inner.stiffness",
        32,
        N_PER_M,
        "shaft centring stiffness k_i",
        Range::POSITIVE,
        RIG,
        inner.stiffness_n_per_m
    ),
    real_param!(
        "inner.damping",
        33,
        NS_PER_M,
        "shaft damping c_i",
        Range::NON_NEGATIVE,
        RIG,
        inner.damping_ns_per_m
    ),
    real_param!(
        "unbalance.mass_eccentricity",
        34,
        Some("kg.m"),
        "rotating unbalance m_u e on the shaft",
        Range::NON_NEGATIVE,
        RIG,
        unbalance_kg_m
    ),
    real_param!(
        "load.angle",
        35,
        RAD,
        "nominal load direction psi_W (load-zone centre; slip redrawn opposite it)",
        Range::FINITE,
        ELEMENT,
        load_angle_rad
    ),
    real_param!(
        "rig.resonator.gain",
        36,
        NONE,
        "factor on the resonator's acceleration in the sensor signal (1: the bare model)",
        Range::NON_NEGATIVE,
        BOTH,
        rig.resonator_gain
    ),
    real_param!(
        "rig.mode1.frequency",
        37,
        HZ,
        "natural frequency of the transfer path's mode 1",
        Range::POSITIVE,
        BOTH,
        rig.modes[0].frequency_hz
    ),
    real_param!(
        "rig.mode1.damping",
        38,
        NONE,
        "damping ratio of mode 1 (fraction of critical)",
        Range::open(0.0, 1.0),
        BOTH,
        rig.modes[0].damping_ratio
    ),
    real_param!(
        "rig.mode1.gain",
        39,
        PER_KG,
        "accelerance of mode 1 above resonance, m/s2 per N on the housing (0: off)",
        Range::NON_NEGATIVE,
        BOTH,
        rig.modes[0].gain_per_kg
    ),
    real_param!(
        "rig.mode2.frequency",
        40,
        HZ,
        "natural frequency of the transfer path's mode 2",
        Range::POSITIVE,
        BOTH,
        rig.modes[1].frequency_hz
    ),
    real_param!(
        "rig.mode2.damping",
        41,
        NONE,
        "damping ratio of mode 2 (fraction of critical)",
        Range::open(0.0, 1.0),
        BOTH,
        rig.modes[1].damping_ratio
    ),
    real_param!(
        "rig.mode2.gain",
        42,
        PER_KG,
        "accelerance of mode 2 above resonance, m/s2 per N on the housing (0: off)",
        Range::NON_NEGATIVE,
        BOTH,
        rig.modes[1].gain_per_kg
    ),
    real_param!(
        "rig.mode3.frequency",
        43,
        HZ,
        "natural frequency of the transfer path's mode 3",
        Range::POSITIVE,
        BOTH,
        rig.modes[2].frequency_hz
    ),
    real_param!(
        "rig.mode3.damping",
        44,
        NONE,
        "damping ratio of mode 3 (fraction of critical)",
        Range::open(0.0, 1.0),
        BOTH,
        rig.modes[2].damping_ratio
    ),
    real_param!(
        "rig.mode3.gain",
        45,
        PER_KG,
        "accelerance of mode 3 above resonance, m/s2 per N on the housing (0: off)",
        Range::NON_NEGATIVE,
        BOTH,
        rig.modes[2].gain_per_kg
    ),
    real_param!(
        "rig.mode4.frequency",
        46,
        HZ,
        "natural frequency of the transfer path's mode 4",
        Range::POSITIVE,
        BOTH,
        rig.modes[3].frequency_hz
    ),
    real_param!(
        "rig.mode4.damping",
        47,
        NONE,
        "damping ratio of mode 4 (fraction of critical)",
        Range::open(0.0, 1.0),
        BOTH,
        rig.modes[3].damping_ratio
    ),
    real_param!(
        "rig.mode4.gain",
        48,
        PER_KG,
        "accelerance of mode 4 above resonance, m/s2 per N on the housing (0: off)",
        Range::NON_NEGATIVE,
        BOTH,
        rig.modes[3].gain_per_kg
    ),
    real_param!(
        "rig.shaft.unbalance",
        49,
        Some("kg.m"),
        "rotor unbalance m_u e: a force m_u e omega_s^2 at 1x on the transfer path",
        Range::NON_NEGATIVE,
        BOTH,
        rig.unbalance_kg_m
    ),
    real_param!(
        "rig.shaft.misalignment",
        51,
        Some("N"),
        "amplitude of the 2x misalignment force on the transfer path",
        Range::NON_NEGATIVE,
        BOTH,
        rig.misalignment_n
    ),
    real_param!(
        "rig.shaft.looseness",
        52,
        Some("N"),
        "amplitude of the 1x term of the looseness series (k x along the load, each decay times the last)",
        Range::NON_NEGATIVE,
        BOTH,
        rig.looseness_n
    ),
    real_param!(
        "rig.shaft.looseness_decay",
        53,
        NONE,
        "ratio of successive looseness harmonics",
        Range::closed_open(0.0, 1.0),
        BOTH,
        rig.looseness_decay
    ),
    real_param!(
        "rig.background.force_psd",
        54,
        Some("N2/Hz"),
        "one-sided PSD of white force noise on the transfer path (coloured by the modes)",
        Range::NON_NEGATIVE,
        BOTH,
        rig.force_psd_n2_per_hz
    ),
    real_param!(
        "rig.background.lowfreq_rms",
        55,
        Some("m/s2"),
        "RMS of the first-order low-pass background acceleration",
        Range::NON_NEGATIVE,
        BOTH,
        rig.lowfreq_rms_m_per_s2
    ),
    real_param!(
        "rig.background.lowfreq_corner",
        56,
        HZ,
        "corner frequency of the low-pass background",
        Range::POSITIVE,
        BOTH,
        rig.lowfreq_corner_hz
    ),
    real_param!(
        "rig.speed.fluctuation_rms",
        57,
        NONE,
        "RMS of the relative shaft-speed fluctuation (applied at each communication point)",
        Range::closed_open(0.0, 0.1),
        BOTH,
        rig.speed_fluctuation_rms
    ),
    real_param!(
        "rig.speed.fluctuation_frequency",
        58,
        HZ,
        "highest frequency of the shaft-speed fluctuation",
        Range::POSITIVE,
        BOTH,
        rig.speed_fluctuation_hz
    ),
    real_param!(
        "rig.ball.wander",
        59,
        RAD,
        "RMS change of the ball's spin-axis angle per spall pass (0: fixed axis, every pass strikes)",
        Range::NON_NEGATIVE,
        BOTH,
        rig.ball_wander_rad
    ),
    real_param!(
        "rig.ball.strike_halfangle",
        60,
        RAD,
        "how far off the contact track a ball spall still strikes",
        Range::open(0.0, FRAC_PI_2),
        BOTH,
        rig.ball_strike_halfangle_rad
    ),
    int_param!(
        "rig.seed",
        61,
        None,
        "seed of the rig's random draws (background, phases, spin-axis walk)",
        Range::FINITE,
        rig.seed
    ),
    // The electric drive's tones (docs/model.md "The rig around the bearing"): 62–66.
    real_param!(
        "rig.drive.line_frequency",
        62,
        HZ,
        "the supply's electrical frequency f_e: the drive's tones beat at 2 f_e",
        Range::POSITIVE,
        BOTH,
        rig.drive_line_hz
    ),
    real_param!(
        "rig.drive.modulation",
        63,
        NONE,
        "depth of the drive tones' amplitude modulation at 2 f_e",
        Range::closed(0.0, 1.0),
        BOTH,
        rig.drive_modulation
    ),
    real_param!(
        "rig.drive.carrier_frequency",
        64,
        HZ,
        "fundamental of the drive's tone series (inverter carrier, slot tones)",
        Range::POSITIVE,
        BOTH,
        rig.drive_carrier_hz
    ),
    real_param!(
        "rig.drive.carrier_level",
        65,
        Some("m/s2"),
        "RMS of the drive tones' fundamental at the sensor (0: no drive tones)",
        Range::NON_NEGATIVE,
        BOTH,
        rig.drive_carrier_level_m_per_s2
    ),
    real_param!(
        "rig.drive.carrier_decay",
        66,
        NONE,
        "ratio of successive harmonics of the drive's tone series",
        Range::closed_open(0.0, 1.0),
        BOTH,
        rig.drive_carrier_decay
    ),
    // The machine on its mounts, the housing's rigid-body mode (docs/model.md "The rig around
    // the bearing"): 130–132.
    real_param!(
        "rig.mount.frequency",
        130,
        HZ,
        "natural frequency of the machine on its mounts (the housing's rigid-body mode)",
        Range::POSITIVE,
        BOTH,
        rig.mount.frequency_hz
    ),
    real_param!(
        "rig.mount.damping",
        131,
        NONE,
        "damping ratio of the mount mode (fraction of critical)",
        Range::open(0.0, 1.0),
        BOTH,
        rig.mount.damping_ratio
    ),
    real_param!(
        "rig.mount.gain",
        132,
        PER_KG,
        "1/mass of the machine on its mounts: m/s2 per N on the housing above the mount frequency (0: off)",
        Range::NON_NEGATIVE,
        BOTH,
        rig.mount.gain_per_kg
    ),
    // Several localized defects and waviness (issue 30): value references 72–99.
    int_param!(
        "fault2.location",
        72,
        Some(&FAULT_LOCATION),
        "where spall 2 is (as fault.location)",
        Range::closed(0.0, 3.0),
        more_faults[0].location
    ),
    real_param!(
        "fault2.width",
        73,
        M,
        "circumferential width of spall 2",
        Range::POSITIVE.and(Relation::less_than("bearing.ball_diameter")),
        BOTH,
        more_faults[0].width_m
    ),
    real_param!(
        "fault2.depth",
        74,
        M,
        "depth of spall 2",
        Range::POSITIVE,
        BOTH,
        more_faults[0].depth_m
    ),
    real_param!(
        "fault2.angle",
        75,
        RAD,
        "angle of the centre of spall 2 (as fault.angle)",
        Range::FINITE,
        BOTH,
        more_faults[0].angle_rad
    ),
    int_param!(
        "fault2.ball",
        76,
        None,
        "the ball that carries spall 2 if it is on a ball (1-based)",
        Range::at_least(1.0).and(Relation::at_most("bearing.n_balls")),
        more_faults[0].ball
    ),
    int_param!(
        "fault2.profile",
        77,
        Some(&SPALL_PROFILE),
        "depth profile across spall 2",
        Range::closed(1.0, 2.0),
        more_faults[0].profile
    ),
    int_param!(
        "fault3.location",
        78,
        Some(&FAULT_LOCATION),
        "where spall 3 is (as fault.location)",
        Range::closed(0.0, 3.0),
        more_faults[1].location
    ),
    real_param!(
        "fault3.width",
        79,
        M,
        "circumferential width of spall 3",
        Range::POSITIVE.and(Relation::less_than("bearing.ball_diameter")),
        BOTH,
        more_faults[1].width_m
    ),
    real_param!(
        "fault3.depth",
        80,
        M,
        "depth of spall 3",
        Range::POSITIVE,
        BOTH,
        more_faults[1].depth_m
    ),
    real_param!(
        "fault3.angle",
        81,
        RAD,
        "angle of the centre of spall 3 (as fault.angle)",
        Range::FINITE,
        BOTH,
        more_faults[1].angle_rad
    ),
    int_param!(
        "fault3.ball",
        82,
        None,
        "the ball that carries spall 3 if it is on a ball (1-based)",
        Range::at_least(1.0).and(Relation::at_most("bearing.n_balls")),
        more_faults[1].ball
    ),
    int_param!(
        "fault3.profile",
        83,
        Some(&SPALL_PROFILE),
        "depth profile across spall 3",
        Range::closed(1.0, 2.0),
        more_faults[1].profile
    ),
    int_param!(
        "fault4.location",
        84,
        Some(&FAULT_LOCATION),
        "where spall 4 is (as fault.location)",
        Range::closed(0.0, 3.0),
        more_faults[2].location
    ),
    real_param!(
        "fault4.width",
        85,
        M,
        "circumferential width of spall 4",
        Range::POSITIVE.and(Relation::less_than("bearing.ball_diameter")),
        BOTH,
        more_faults[2].width_m
    ),
    real_param!(
        "fault4.depth",
        86,
        M,
        "depth of spall 4",
        Range::POSITIVE,
        BOTH,
        more_faults[2].depth_m
    ),
    real_param!(
        "fault4.angle",
        87,
        RAD,
        "angle of the centre of spall 4 (as fault.angle)",
        Range::FINITE,
        BOTH,
        more_faults[2].angle_rad
    ),
    int_param!(
        "fault4.ball",
        88,
        None,
        "the ball that carries spall 4 if it is on a ball (1-based)",
        Range::at_least(1.0).and(Relation::at_most("bearing.n_balls")),
        more_faults[2].ball
    ),
    int_param!(
        "fault4.profile",
        89,
        Some(&SPALL_PROFILE),
        "depth profile across spall 4",
        Range::closed(1.0, 2.0),
        more_faults[2].profile
    ),
    int_param!(
        "waviness.outer.order",
        90,
        None,
        "number of waves p around the outer race (fixed in the housing)",
        Range::closed(0.0, MAX_WAVINESS_ORDER),
        waviness.outer.order
    ),
    real_param!(
        "waviness.outer.amplitude",
        91,
        M,
        "radius amplitude of the waviness of the outer race (fixed in the housing) (0: round)",
        Range::closed(0.0, MAX_WAVINESS_AMPLITUDE_M),
        BOTH,
        waviness.outer.amplitude_m
    ),
    real_param!(
        "waviness.outer.phase",
        92,
        RAD,
        "phase psi of the waviness of the outer race (fixed in the housing): radius excess A cos(p theta + psi)",
        Range::FINITE,
        BOTH,
        waviness.outer.phase_rad
    ),
    int_param!(
        "waviness.inner.order",
        93,
        None,
        "number of waves p around the inner race (on the shaft)",
        Range::closed(0.0, MAX_WAVINESS_ORDER),
        waviness.inner.order
    ),
    real_param!(
        "waviness.inner.amplitude",
        94,
        M,
        "radius amplitude of the waviness of the inner race (on the shaft) (0: round)",
        Range::closed(0.0, MAX_WAVINESS_AMPLITUDE_M),
        BOTH,
        waviness.inner.amplitude_m
    ),
    real_param!(
        "waviness.inner.phase",
        95,
        RAD,
        "phase psi of the waviness of the inner race (on the shaft): radius excess A cos(p theta + psi)",
        Range::FINITE,
        BOTH,
        waviness.inner.phase_rad
    ),
    int_param!(
        "waviness.ball.order",
        96,
        None,
        "number of waves p around each ball (0 with a phase step: a spread of ball diameters)",
        Range::closed(0.0, MAX_WAVINESS_ORDER),
        waviness.ball.order
    ),
    real_param!(
        "waviness.ball.amplitude",
        97,
        M,
        "radius amplitude of the balls' waviness (0: round balls)",
        Range::closed(0.0, MAX_WAVINESS_AMPLITUDE_M),
        BOTH,
        waviness.ball.amplitude_m
    ),
    real_param!(
        "waviness.ball.phase",
        98,
        RAD,
        "phase of ball 1's waviness",
        Range::FINITE,
        BOTH,
        waviness.ball.phase_rad
    ),
    real_param!(
        "waviness.ball.phase_step",
        99,
        RAD,
        "phase increment of the waviness from one ball to the next (0: all balls in phase)",
        Range::FINITE,
        BOTH,
        waviness.ball.phase_step_rad
    ),
    int_param!(
        "bearing.type",
        107,
        Some(&BEARING_TYPE),
        "what rolls between the races: balls (point contact) or cylindrical rollers (line contact)",
        Range::closed(1.0, 2.0),
        bearing_type
    ),
    real_param!(
        "bearing.roller_length",
        108,
        M,
        "effective roller length l of the line contact (cylindrical rollers only)",
        Range::POSITIVE,
        BOTH,
        roller_length_m
    ),
    int_param!(
        "bearing.rows",
        110,
        None,
        "rows of bearing.n_balls balls between the same two races (2: a double-row bearing)",
        Range::closed(1.0, 2.0),
        rows
    ),
    real_param!(
        "bearing.row_stagger",
        111,
        NONE,
        "offset of the second row's balls in the cage from the first row's, as a fraction of the ball pitch 2 pi/bearing.n_balls (0: side by side)",
        Range::closed(0.0, 1.0),
        BOTH,
        row_stagger
    ),
    int_param!(
        "fault.row",
        112,
        None,
        "the row the spall is on (1-based): the row whose raceway carries it, or the row of its ball",
        Range::closed(1.0, 2.0).and(Relation::at_most("bearing.rows")),
        fault_rows[0]
    ),
    int_param!(
        "fault2.row",
        113,
        None,
        "the row spall 2 is on (1-based): the row whose raceway carries it, or the row of its ball",
        Range::closed(1.0, 2.0).and(Relation::at_most("bearing.rows")),
        fault_rows[1]
    ),
    int_param!(
        "fault3.row",
        114,
        None,
        "the row spall 3 is on (1-based): the row whose raceway carries it, or the row of its ball",
        Range::closed(1.0, 2.0).and(Relation::at_most("bearing.rows")),
        fault_rows[2]
    ),
    int_param!(
        "fault4.row",
        115,
        None,
        "the row spall 4 is on (1-based): the row whose raceway carries it, or the row of its ball",
        Range::closed(1.0, 2.0).and(Relation::at_most("bearing.rows")),
        fault_rows[3]
    ),
    Variable {
        name: "contact.stiffness_used",
        value_reference: 50,
        causality: Causality::CalculatedParameter,
        variability: Variability::Fixed,
        unit: Some("N/m^n"),
        display_unit: None,
        enum_type: None,
        description: "the load-deflection constant K actually used",
        range: Range::FINITE,
        models: BOTH,
        feedthrough: NO_FEED,
        needs: OutputGroups::SETTINGS,
        access: Access::Real {
            get: |v| v.outputs.contact_stiffness_used,
            set: None,
        },
    },
    real_input!(
        "shaft.speed",
        100,
        "rad/s",
        "shaft angular speed omega_s",
        Range::FINITE.and_limit(validity::SPEED_LIMIT),
        BOTH,
        shaft_speed_rad_s
    ),
    real_input!(
        "load.x",
        101,
        "N",
        "external load on the inner race, x",
        Range::FINITE.and_limit(validity::LOAD_LIMIT),
        RIG,
        load_x_n
    ),
    real_input!(
        "load.y",
        102,
        "N",
        "external load on the inner race, y",
        Range::FINITE.and_limit(validity::LOAD_LIMIT),
        RIG,
        load_y_n
    ),
    real_input!(
        "journal.x",
        103,
        "m",
        "journal (inner race) position x at the communication point",
        Range::FINITE.and_limit(validity::JOURNAL_LIMIT),
        ELEMENT,
        journal_x_m
    ),
    real_input!(
        "journal.y",
        104,
        "m",
        "journal (inner race) position y at the communication point",
        Range::FINITE.and_limit(validity::JOURNAL_LIMIT),
        ELEMENT,
        journal_y_m
    ),
    real_input!(
        "journal.vx",
        105,
        "m/s",
        "journal velocity x, held over the communication step",
        Range::FINITE,
        ELEMENT,
        journal_vx_m_s
    ),
    real_input!(
        "journal.vy",
        106,
        "m/s",
        "journal velocity y, held over the communication step",
        Range::FINITE,
        ELEMENT,
        journal_vy_m_s
    ),
    real_output!(
        "inner.x",
        200,
        M,
        "inner race displacement x",
        RIG,
        NO_FEED,
        OutputGroups::MOTION,
        inner_x
    ),
    real_output!(
        "inner.y",
        201,
        M,
        "inner race displacement y",
        RIG,
        NO_FEED,
        OutputGroups::MOTION,
        inner_y
    ),
    real_output!(
        "outer.x",
        202,
        M,
        "outer race (housing) displacement x",
        BOTH,
        NO_FEED,
        OutputGroups::MOTION,
        outer_x
    ),
    real_output!(
        "outer.y",
        203,
        M,
        "outer race (housing) displacement y",
        BOTH,
        NO_FEED,
        OutputGroups::MOTION,
        outer_y
    ),
    real_output!(
        "resonator.x",
        204,
        M,
        "resonator displacement x",
        BOTH,
        NO_FEED,
        OutputGroups::MOTION,
        resonator_x
    ),
    real_output!(
        "resonator.y",
        205,
        M,
        "resonator displacement y",
        BOTH,
        NO_FEED,
        OutputGroups::MOTION,
        resonator_y
    ),
    real_output!(
        "sensor.ax",
        206,
        Some("m/s2"),
        "resonator acceleration x (sensor)",
        BOTH,
        NO_FEED,
        OutputGroups::MOTION,
        sensor_ax
    ),
    real_output!(
        "sensor.ay",
        207,
        Some("m/s2"),
        "resonator acceleration y (sensor, the chapter's accelerometer)",
        BOTH,
        NO_FEED,
        OutputGroups::MOTION,
        sensor_ay
    ),
    real_output!(
        "contact.fx",
        208,
        Some("N"),
        "total force of the balls on the outer race, x",
        BOTH,
        JOURNAL,
        OutputGroups::CONTACT,
        contact_fx
    ),
    real_output!(
        "contact.fy",
        209,
        Some("N"),
        "total force of the balls on the outer race, y",
        BOTH,
        JOURNAL,
        OutputGroups::CONTACT,
        contact_fy
    ),
    real_output!(
        "contact.max_ball_load",
        210,
        Some("N"),
        "largest ball load",
        BOTH,
        JOURNAL,
        OutputGroups::CONTACT,
        max_ball_load
    ),
    Variable {
        name: "contact.loaded_balls",
        value_reference: 211,
        causality: Causality::Output,
        variability: Variability::Discrete,
        unit: None,
        display_unit: None,
        enum_type: None,
        description: "number of balls in contact",
        range: Range::FINITE,
        models: BOTH,
        feedthrough: JOURNAL,
        needs: OutputGroups::CONTACT,
        access: Access::Integer {
            get: |v| v.outputs.loaded_balls,
            set: None,
        },
    },
    real_output!(
        "cage.angle",
        212,
        RAD,
        "cage angle, wrapped to [0, 2 pi)",
        BOTH,
        NO_FEED,
        OutputGroups::CAGE,
        cage_angle
    ),
    real_output!(
        "freq.ftf",
        213,
        Some("Hz"),
        "fundamental train frequency at the current speed",
        BOTH,
        SPEED,
        OutputGroups::SETTINGS,
        ftf_hz
    ),
    real_output!(
        "freq.bpfo",
        214,
        Some("Hz"),
        "ball pass frequency, outer race, at the current speed",
        BOTH,
        SPEED,
        OutputGroups::SETTINGS,
        bpfo_hz
    ),
    real_output!(
        "freq.bpfi",
        215,
        Some("Hz"),
        "ball pass frequency, inner race, at the current speed",
        BOTH,
        SPEED,
        OutputGroups::SETTINGS,
        bpfi_hz
    ),
    real_output!(
        "freq.bsf",
        216,
        Some("Hz"),
        "ball spin frequency at the current speed",
        BOTH,
        SPEED,
        OutputGroups::SETTINGS,
        bsf_hz
    ),
    real_output!(
        "journal.fx",
        217,
        Some("N"),
        "force of the bearing on the journal, x (= -contact.fx)",
        ELEMENT,
        JOURNAL,
        OutputGroups::CONTACT,
        journal_fx
    ),
    real_output!(
        "journal.fy",
        218,
        Some("N"),
        "force of the bearing on the journal, y (= -contact.fy)",
        ELEMENT,
        JOURNAL,
        OutputGroups::CONTACT,
        journal_fy
    ),
    real_output!(
        "journal.fx_mean",
        222,
        Some("N"),
        "journal.fx averaged over the last communication step: its impulse / step size (journal.fx at the start before the first step)",
        ELEMENT,
        NO_FEED,
        OutputGroups::STEP,
        journal_fx_mean
    ),
    real_output!(
        "journal.fy_mean",
        223,
        Some("N"),
        "journal.fy averaged over the last communication step: its impulse / step size (journal.fy at the start before the first step)",
        ELEMENT,
        NO_FEED,
        OutputGroups::STEP,
        journal_fy_mean
    ),
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::params::{Outputs, Params};
    use crate::model::variables::{Values, model_variables};

    #[test]
    fn setters_write_what_getters_read() {
        for var in VARIABLES {
            let mut v = Values::default();
            match var.access {
                Access::Real {
                    get,
                    set: Some(set),
                } => {
                    set(&mut v, 0.123_456);
                    assert_eq!(get(&v), 0.123_456, "{}", var.name);
                }
                Access::Integer {
                    get,
                    set: Some(set),
                } => {
                    set(&mut v, 7);
                    assert_eq!(get(&v), 7, "{}", var.name);
                }
                _ => assert!(matches!(
                    var.causality,
                    Causality::Output | Causality::CalculatedParameter
                )),
            }
        }
    }
    #[test]
    fn only_outputs_and_calculated_parameters_need_output_groups() {
        for v in VARIABLES {
            let computed = matches!(
                v.causality,
                Causality::Output | Causality::CalculatedParameter
            );
            assert_eq!(!v.needs.is_empty(), computed, "{}", v.name);
        }
    }
    /// The names of the fields of [`Outputs`], from its serde form: no list of them is kept by
    /// hand, so a new output needs only its row and its computation.
    fn output_fields() -> Vec<String> {
        let value = serde_json::to_value(Outputs::default()).unwrap();
        value.as_object().unwrap().keys().cloned().collect()
    }

    /// [`Outputs`] with the named fields set to garbage (-1.2345e300, an integer to -1) and the
    /// others 0.
    fn with_garbage(fields: &[String]) -> Outputs {
        let mut value = serde_json::to_value(Outputs::default()).unwrap();
        for f in fields {
            let x = &mut value[f.as_str()];
            *x = if x.is_f64() {
                serde_json::json!(-1.2345e300)
            } else {
                serde_json::json!(-1)
            };
        }
        serde_json::from_value(value).unwrap()
    }

    /// Each field of [`Outputs`] is read by exactly one row of the table (a field without a row,
    /// or two rows reading one field, shows).
    #[test]
    fn every_output_field_is_one_row() {
        let clean = Values::default();
        let fields = output_fields();
        assert!(fields.len() > 10, "{fields:?}");
        for f in &fields {
            let dirty = Values {
                outputs: with_garbage(std::slice::from_ref(f)),
                ..Values::default()
            };
            let readers: Vec<&str> = VARIABLES
                .iter()
                .filter(|v| match v.access {
                    Access::Real { get, .. } => get(&dirty).to_bits() != get(&clean).to_bits(),
                    Access::Integer { get, .. } => get(&dirty) != get(&clean),
                })
                .map(|v| v.name)
                .collect();
            assert_eq!(readers.len(), 1, "Outputs::{f} is read by {readers:?}");
        }
    }

    #[test]
    fn each_output_is_computed_by_the_group_it_needs() {
        use crate::model::{Inputs, Simulation, cases};
        let mut params = Params::default();
        cases::case("OR3").unwrap().apply(&mut params);
        for kind in ModelKind::ALL {
            let inputs = Inputs {
                journal_vx_m_s: 1e-4,
                ..Inputs::default()
            };
            let mut sim = Simulation::new(kind, &params, &inputs, 0.0, None).unwrap();
            for _ in 0..50 {
                sim.do_step(&inputs, 1.0 / 51200.0).unwrap();
            }
            let all = Values {
                outputs: sim.outputs(&inputs),
                ..Values::default()
            };
            for v in model_variables(kind).filter(|v| !v.needs.is_empty()) {
                // Every field starts as garbage: a group that does not write this output shows.
                let mut only = all.clone();
                only.outputs = with_garbage(&output_fields());
                sim.update_outputs(&inputs, v.needs, &mut only.outputs);
                match v.access {
                    Access::Real { get, .. } => {
                        assert_eq!(get(&only).to_bits(), get(&all).to_bits(), "{}", v.name)
                    }
                    Access::Integer { get, .. } => assert_eq!(get(&only), get(&all), "{}", v.name),
                }
            }
        }
    }
}
