//! THE variable table: every variable's name, value reference, type, causality, variability, unit,
//! description and accessor, written once. The FMI model description, the get/set dispatch, the
//! CLI's `--set`, the documentation page and the tests are all derived from it.

use super::params::{Inputs, OutputGroups, Outputs, Params};
pub use super::range::{Bound, Range};
use super::simulation::Simulation;
use std::f64::consts::FRAC_PI_2;

/// The smallest `solver.max_step` accepted (s): below a nanosecond (a 1 GHz rate, far beyond
/// any mode the model has) a step cap only makes a run take forever.
pub const MIN_MAX_STEP_S: f64 = 1e-9;

/// Which of the two models a variable belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum ModelKind {
    RollingBearing,
    BearingElement,
}

impl ModelKind {
    pub const ALL: [ModelKind; 2] = [ModelKind::RollingBearing, ModelKind::BearingElement];

    pub fn identifier(self) -> &'static str {
        match self {
            ModelKind::RollingBearing => "RollingBearing",
            ModelKind::BearingElement => "BearingElement",
        }
    }

    pub fn description(self) -> &'static str {
        match self {
            ModelKind::RollingBearing => {
                "Non-linear 6-DOF rolling-element bearing rig: shaft and inner race, housing and outer race, 15 kHz resonator; Hertzian ball contacts, slip, localized spalls. Load and speed in, vibration out."
            }
            ModelKind::BearingElement => {
                "The same bearing as a force element for a host rotor model: journal motion in, bearing force out; housing and resonator simulated inside."
            }
        }
    }

    /// The GUID fmi2Instantiate checks (fixed: it identifies the model's interface, not a build).
    pub fn guid(self) -> &'static str {
        match self {
            ModelKind::RollingBearing => "{8c4e0f4a-3b9e-4c61-9d52-6a1f2b7e0c01}",
            ModelKind::BearingElement => "{8c4e0f4a-3b9e-4c61-9d52-6a1f2b7e0c02}",
        }
    }

    pub fn from_guid(guid: &str) -> Option<ModelKind> {
        ModelKind::ALL.into_iter().find(|k| k.guid() == guid)
    }

    /// The model a host's GUID (FMI 2) or instantiation token (FMI 3, the same string) names,
    /// or the message that lists what this library serves; `what` names the argument.
    pub fn from_token(token: &str, what: &str) -> Result<ModelKind, String> {
        ModelKind::from_guid(token).ok_or_else(|| {
            let known: Vec<String> = ModelKind::ALL
                .iter()
                .map(|k| format!("{} {}", k.identifier(), k.guid()))
                .collect();
            format!(
                "unknown {what} {token} (this library serves {})",
                known.join(", ")
            )
        })
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// An FMI enumeration type: its name and (value, item name, description) triples.
#[derive(Debug)]
pub struct EnumType {
    pub name: &'static str,
    pub items: &'static [(i32, &'static str, &'static str)],
}

pub static OUTER_RACEWAY: EnumType = EnumType {
    name: "OuterRaceway",
    items: &[
        (1, "spherical", "self-aligning spherical outer raceway"),
        (2, "groove", "deep-groove outer raceway"),
    ],
};
pub static FAULT_LOCATION: EnumType = EnumType {
    name: "FaultLocation",
    items: &[
        (0, "none", "healthy bearing"),
        (1, "outer_race", "spall on the outer race"),
        (2, "inner_race", "spall on the inner race"),
        (3, "ball", "spall on one ball"),
    ],
};
pub static SPALL_PROFILE: EnumType = EnumType {
    name: "SpallProfile",
    items: &[
        (
            1,
            "rectangular",
            "full effective depth across the spall, sharp edges (the chapter)",
        ),
        (2, "ball_path", "depth follows the ball over the edges"),
    ],
};
pub static ENUM_TYPES: [&EnumType; 3] = [&OUTER_RACEWAY, &FAULT_LOCATION, &SPALL_PROFILE];

/// All values a model instance holds by name: parameters, inputs, and the outputs last computed.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Values {
    pub params: Params,
    pub inputs: Inputs,
    pub outputs: Outputs,
}

/// How a variable's value is read and (for parameters and inputs) written.
#[derive(Clone, Copy)]
pub enum Access {
    Real {
        get: fn(&Values) -> f64,
        set: Option<fn(&mut Values, f64)>,
    },
    Integer {
        get: fn(&Values) -> i32,
        set: Option<fn(&mut Values, i32)>,
    },
}

/// Which inputs an output depends on directly (at the same instant).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Feedthrough {
    None,
    /// Characteristic frequencies follow the shaft speed at once.
    ShaftSpeed,
    /// In BearingElement the contact force follows the journal position at once.
    JournalPosition,
}

/// Models a variable belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Models {
    Both,
    Only(ModelKind),
}

impl Models {
    pub fn contains(self, kind: ModelKind) -> bool {
        match self {
            Models::Both => true,
            Models::Only(k) => k == kind,
        }
    }
}

#[derive(Clone, Copy)]
pub struct Variable {
    pub name: &'static str,
    pub value_reference: u32,
    pub causality: Causality,
    pub variability: Variability,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub enum_type: Option<&'static EnumType>,
    pub description: &'static str,
    /// The valid range: checked by the configuration, quoted by error messages and the
    /// documentation, and `min`/`max` in modelDescription.xml (parameters and inputs).
    pub range: Range,
    pub models: Models,
    pub feedthrough: Feedthrough,
    /// The output groups a read of this variable needs computed (none for parameters and
    /// inputs).
    pub needs: OutputGroups,
    pub access: Access,
}

impl Variable {
    /// The valid range in words: enumeration items by value and name, "any" for an integer
    /// without bounds, else the range ("" for outputs, which take no value).
    pub fn valid_text(&self) -> String {
        if !settable(self) {
            return String::new();
        }
        if let Some(e) = self.enum_type {
            return e
                .items
                .iter()
                .map(|(v, name, _)| format!("{v} {name}"))
                .collect::<Vec<_>>()
                .join(", ");
        }
        if self.is_integer_typed() && self.range == Range::FINITE {
            return "any".to_string();
        }
        self.range.to_string()
    }

    pub fn is_real(&self) -> bool {
        matches!(self.access, Access::Real { .. })
    }

    pub fn is_integer_typed(&self) -> bool {
        matches!(self.access, Access::Integer { .. })
    }

    /// The start value as text (from the defaults; outputs and calculated parameters have none).
    pub fn start_value(&self) -> Option<String> {
        if matches!(
            self.causality,
            Causality::Output | Causality::CalculatedParameter
        ) {
            return None;
        }
        let v = Values::default();
        Some(match self.access {
            Access::Real { get, .. } => format!("{:?}", get(&v)),
            Access::Integer { get, .. } => get(&v).to_string(),
        })
    }
}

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

const RIG: Models = Models::Only(ModelKind::RollingBearing);
const ELEMENT: Models = Models::Only(ModelKind::BearingElement);
const BOTH: Models = Models::Both;
const M: Option<&str> = Some("m");
const RAD: Option<&str> = Some("rad");
const PA: Option<&str> = Some("Pa");
const KG: Option<&str> = Some("kg");
const N_PER_M: Option<&str> = Some("N/m");
const NS_PER_M: Option<&str> = Some("N.s/m");
const NONE: Option<&str> = None;
use Feedthrough::{JournalPosition as JOURNAL, None as NO_FEED, ShaftSpeed as SPEED};

/// The table. Value references: parameters 1–99, inputs 100–199, outputs 200–299; unique across types.
pub static VARIABLES: &[Variable] = &[
    int_param!(
        "bearing.n_balls",
        1,
        None,
        "number of balls N_b",
        Range::at_least(3.0).and("bearing.n_balls * bearing.ball_diameter < pi * bearing.pitch_diameter"),
        n_balls
    ),
    real_param!(
        "bearing.pitch_diameter",
        2,
        M,
        "pitch diameter D_p",
        Range::POSITIVE.and("> bearing.ball_diameter"),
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
        Range::NON_NEGATIVE.and("< bearing.ball_diameter"),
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
        "load-deflection exponent n (1.5 for balls)",
        Range::above(1.0).and("!= 1.5 requires contact.stiffness > 0"),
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
        Range::POSITIVE.and("< bearing.ball_diameter"),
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
        Range::at_least(1.0).and("<= bearing.n_balls"),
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
        Range::NON_NEGATIVE.and("< 2*pi/bearing.n_balls"),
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
        Range::FINITE.and("|shaft.speed| <= the n*d_m limit of 1e6 mm/min (3.04e3 rad/s for the chapter bearing)"),
        BOTH,
        shaft_speed_rad_s
    ),
    real_input!(
        "load.x",
        101,
        "N",
        "external load on the inner race, x",
        Range::FINITE.and("|(load.x, load.y)| <= the load at which the peak contact deflection reaches 1 % of bearing.ball_diameter (7.4e3 N for the chapter bearing)"),
        RIG,
        load_x_n
    ),
    real_input!(
        "load.y",
        102,
        "N",
        "external load on the inner race, y",
        Range::FINITE.and("|(load.x, load.y)| <= the load at which the peak contact deflection reaches 1 % of bearing.ball_diameter (7.4e3 N for the chapter bearing)"),
        RIG,
        load_y_n
    ),
    real_input!(
        "journal.x",
        103,
        "m",
        "journal (inner race) position x at the communication point",
        Range::FINITE.and("the journal may not press into the housing by more than 1 % of bearing.ball_diameter"),
        ELEMENT,
        journal_x_m
    ),
    real_input!(
        "journal.y",
        104,
        "m",
        "journal (inner race) position y at the communication point",
        Range::FINITE.and("the journal may not press into the housing by more than 1 % of bearing.ball_diameter"),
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
];

/// A per-ball output: one value per ball, ball 1 first. FMI 3 exposes each as a 1-D array
/// variable whose dimension is [`BALL_COUNT`]; the CLI's `simulate --per-ball` writes it as the
/// columns `ball1.<column>` ... `ballN.<column>`. FMI 2 has no arrays and does not list them.
#[derive(Clone, Copy)]
pub struct BallArray {
    pub name: &'static str,
    /// The CLI's column suffix: `ball<j>.<column>`.
    pub column: &'static str,
    pub value_reference: u32,
    pub unit: Option<&'static str>,
    pub description: &'static str,
    pub models: Models,
    pub feedthrough: Feedthrough,
    /// The values at the communication time, from the simulation state and the inputs.
    pub values: fn(&Simulation, &Inputs) -> Vec<f64>,
}

/// The parameter that counts the balls: the dimension of every [`BallArray`] (an FMI 3
/// structural parameter).
pub const BALL_COUNT: &str = "bearing.n_balls";

/// The per-ball outputs (value references in the outputs' range, after the scalar ones).
pub static BALL_ARRAYS: &[BallArray] = &[
    BallArray {
        name: "ball.load",
        column: "load",
        value_reference: 219,
        unit: Some("N"),
        description: "contact load Q_j of each ball",
        models: BOTH,
        feedthrough: JOURNAL,
        values: |sim, inputs| sim.ball_loads(inputs),
    },
    BallArray {
        name: "ball.deflection",
        column: "deflection",
        value_reference: 220,
        unit: M,
        description: "contact deflection delta_j of each ball (negative: the gap of an unloaded ball)",
        models: BOTH,
        feedthrough: JOURNAL,
        values: |sim, inputs| sim.ball_deflections(inputs),
    },
    BallArray {
        name: "ball.angle",
        column: "angle",
        value_reference: 221,
        unit: RAD,
        description: "angular position of each ball (cage angle plus its place in the cage), wrapped to [0, 2 pi)",
        models: BOTH,
        feedthrough: NO_FEED,
        values: |sim, _| sim.ball_angles(),
    },
];

/// The per-ball outputs of one model, in table order.
pub fn ball_arrays(kind: ModelKind) -> impl Iterator<Item = &'static BallArray> {
    BALL_ARRAYS.iter().filter(move |a| a.models.contains(kind))
}

/// The input names an array output depends on directly in the given model.
pub fn array_dependencies(kind: ModelKind, array: &BallArray) -> &'static [&'static str] {
    feedthrough_inputs(kind, array.feedthrough)
}

/// The variables of one model, in table order.
pub fn model_variables(kind: ModelKind) -> impl Iterator<Item = &'static Variable> {
    VARIABLES.iter().filter(move |v| v.models.contains(kind))
}

pub fn by_name(kind: ModelKind, name: &str) -> Option<&'static Variable> {
    model_variables(kind).find(|v| v.name == name)
}

/// Value references are below this (checked by a test): the index is a fixed array.
const VR_SLOTS: usize = 512;

/// Lookup by value reference: a direct index (hosts call this for every value of every
/// fmi2Get/Set, so it must not scan the table). The index lives inline in the static, not on
/// the heap: a host that dlcloses the library must not find memory that only a vanished static
/// pointed to.
pub fn by_value_reference(kind: ModelKind, vr: u32) -> Option<&'static Variable> {
    static INDEX: std::sync::LazyLock<[[Option<u16>; VR_SLOTS]; 2]> =
        std::sync::LazyLock::new(|| {
            ModelKind::ALL.map(|k| {
                let mut index = [None; VR_SLOTS];
                for (i, v) in VARIABLES.iter().enumerate() {
                    if v.models.contains(k)
                        && let Some(slot) = index.get_mut(v.value_reference as usize)
                    {
                        *slot = Some(i as u16);
                    }
                }
                index
            })
        });
    let slot = INDEX[kind as usize].get(vr as usize).copied().flatten()?;
    Some(&VARIABLES[slot as usize])
}

/// The input names an output depends on directly in the given model.
pub fn direct_dependencies(kind: ModelKind, var: &Variable) -> &'static [&'static str] {
    feedthrough_inputs(kind, var.feedthrough)
}

fn feedthrough_inputs(kind: ModelKind, feedthrough: Feedthrough) -> &'static [&'static str] {
    match (feedthrough, kind) {
        (Feedthrough::ShaftSpeed, _) => &["shaft.speed"],
        (Feedthrough::JournalPosition, ModelKind::BearingElement) => &["journal.x", "journal.y"],
        _ => &[],
    }
}

/// Sets a parameter or input by name from text: a number, or an enumeration item's name
/// (e.g. `fault.location=outer_race`). The error names the variable and what it accepts.
pub fn assign(kind: ModelKind, values: &mut Values, name: &str, text: &str) -> Result<(), String> {
    let var = by_name(kind, name).ok_or_else(|| {
        let known: Vec<&str> = model_variables(kind)
            .filter(|v| settable(v))
            .map(|v| v.name)
            .collect();
        format!(
            "unknown variable '{name}' for {} (settable: {})",
            kind.identifier(),
            known.join(", ")
        )
    })?;
    if !settable(var) {
        return Err(format!(
            "'{name}' is an output of {} and cannot be set",
            kind.identifier()
        ));
    }
    let text = text.trim();
    match var.access {
        Access::Real { set: Some(set), .. } => {
            let x: f64 = text.parse().map_err(|_| {
                format!(
                    "{name} = '{text}' is not a number (valid range {})",
                    var.valid_text()
                )
            })?;
            set(values, x);
        }
        Access::Integer { set: Some(set), .. } => {
            let by_item = var.enum_type.and_then(|e| {
                e.items
                    .iter()
                    .find(|(_, item, _)| *item == text)
                    .map(|(v, _, _)| *v)
            });
            let x = match by_item {
                Some(v) => v,
                None => text.parse::<i32>().map_err(|_| {
                    let items = var.enum_type.map(|e| {
                        e.items
                            .iter()
                            .map(|(v, n, _)| format!("{v}={n}"))
                            .collect::<Vec<_>>()
                            .join(", ")
                    });
                    format!(
                        "{name} = '{text}' is not an integer ({})",
                        items.unwrap_or_else(|| var.valid_text())
                    )
                })?,
            };
            set(values, x);
        }
        _ => unreachable!("settable variables have setters"),
    }
    Ok(())
}

/// Parameters and inputs can be set; outputs and calculated parameters cannot.
pub fn settable(v: &Variable) -> bool {
    matches!(v.causality, Causality::Parameter | Causality::Input)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    #[test]
    fn value_references_and_names_are_unique_in_each_model() {
        for kind in ModelKind::ALL {
            let mut vrs = HashSet::new();
            let mut names = HashSet::new();
            for v in model_variables(kind) {
                assert!(
                    vrs.insert(v.value_reference),
                    "duplicate vr {} in {kind:?}",
                    v.value_reference
                );
                assert!(
                    names.insert(v.name),
                    "duplicate name {} in {kind:?}",
                    v.name
                );
            }
        }
    }

    #[test]
    fn ball_arrays_share_no_name_or_value_reference_with_the_scalars() {
        for kind in ModelKind::ALL {
            for a in ball_arrays(kind) {
                assert!(
                    by_value_reference(kind, a.value_reference).is_none(),
                    "{}",
                    a.name
                );
                assert!(by_name(kind, a.name).is_none(), "{}", a.name);
            }
        }
        assert!(
            by_name(ModelKind::RollingBearing, BALL_COUNT).is_some_and(Variable::is_integer_typed)
        );
    }

    #[test]
    fn every_value_reference_fits_the_index() {
        assert!(
            VARIABLES
                .iter()
                .all(|v| (v.value_reference as usize) < VR_SLOTS)
        );
    }

    #[test]
    fn value_reference_index_agrees_with_the_table() {
        for kind in ModelKind::ALL {
            for vr in 0..VR_SLOTS as u32 + 10 {
                let scan = model_variables(kind)
                    .find(|v| v.value_reference == vr)
                    .map(|v| v.name);
                assert_eq!(
                    by_value_reference(kind, vr).map(|v| v.name),
                    scan,
                    "{kind:?} vr {vr}"
                );
            }
        }
    }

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
                only.outputs = Outputs {
                    loaded_balls: -1,
                    ..Outputs::default()
                };
                let garbage = f64::NAN;
                let o = &mut only.outputs;
                for x in [
                    &mut o.inner_x,
                    &mut o.inner_y,
                    &mut o.outer_x,
                    &mut o.outer_y,
                    &mut o.resonator_x,
                    &mut o.resonator_y,
                    &mut o.sensor_ax,
                    &mut o.sensor_ay,
                    &mut o.contact_fx,
                    &mut o.contact_fy,
                    &mut o.max_ball_load,
                    &mut o.cage_angle,
                    &mut o.ftf_hz,
                    &mut o.bpfo_hz,
                    &mut o.bpfi_hz,
                    &mut o.bsf_hz,
                    &mut o.journal_fx,
                    &mut o.journal_fy,
                    &mut o.contact_stiffness_used,
                ] {
                    *x = garbage;
                }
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
