//! From the flat parameter set to the physics: validation with messages that name the variable
//! and its valid range, and the derived quantities (K from geometry, spall windows).

use super::params::{Inputs, Params};
use super::validity::Limits;
use super::variables::ModelKind;
use crate::bearing::contact::ContactLaw;
use crate::bearing::dynamics::{BodyProps, Structure};
use crate::bearing::fault::{FaultLocation, Spall, SpallProfile, SpallSpec};
use crate::bearing::geometry::{BearingGeometry, OuterRaceway};
use crate::bearing::hertz::{EllipticMethod, Material, Raceways, bearing_hertz_constants};
use std::f64::consts::FRAC_PI_2;
use std::fmt;

/// A parameter or input that cannot be simulated; the message names it and its valid range.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelError(pub String);

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ModelError {}

/// The smallest relative tolerance the integrator works to: 100·ε (as MATLAB's ode45); smaller
/// requested tolerances (solver.rel_tol, fmi2SetupExperiment) are raised to it.
pub const MIN_REL_TOL: f64 = 100.0 * f64::EPSILON;

/// Everything a simulation needs, checked.
#[derive(Debug, Clone)]
pub struct Config {
    pub geometry: BearingGeometry,
    pub structure: Structure,
    pub slip_amplitude_rad: f64,
    pub slip_seed: i32,
    /// ψ_W: the load-zone centre (slip is redrawn opposite it).
    pub load_zone_centre: f64,
    pub noise_rms: f64,
    pub noise_seed: i32,
    pub rel_tol: f64,
    pub max_step_s: f64,
    pub limits: Limits,
}

/// The smallest `solver.max_step` accepted (s).
pub const MIN_MAX_STEP_S: f64 = 1e-9;

/// A value as a message shows it: short even when it is 1e300 (Rust's `Display` for f64 writes
/// every digit of the decimal expansion; `Debug` switches to exponent notation).
trait ValueText {
    fn text(&self) -> String;
}

impl ValueText for f64 {
    fn text(&self) -> String {
        format!("{self:?}")
    }
}

impl ValueText for i32 {
    fn text(&self) -> String {
        self.to_string()
    }
}

fn check(ok: bool, name: &str, value: impl ValueText, valid: &str) -> Result<(), ModelError> {
    let value = value.text();
    if ok {
        Ok(())
    } else {
        Err(ModelError(format!(
            "{name} = {value} is invalid: valid range {valid}"
        )))
    }
}

fn positive(name: &str, v: f64) -> Result<(), ModelError> {
    check(v.is_finite() && v > 0.0, name, v, "> 0 (finite)")
}

fn non_negative(name: &str, v: f64) -> Result<(), ModelError> {
    check(v.is_finite() && v >= 0.0, name, v, ">= 0 (finite)")
}

fn open_interval(name: &str, v: f64, lo: f64, hi: f64) -> Result<(), ModelError> {
    check(
        v.is_finite() && v > lo && v < hi,
        name,
        v,
        &format!("({lo}, {hi})"),
    )
}

fn body(prefix: &str, b: &super::params::Body) -> Result<BodyProps, ModelError> {
    positive(&format!("{prefix}.mass"), b.mass_kg)?;
    positive(&format!("{prefix}.stiffness"), b.stiffness_n_per_m)?;
    non_negative(&format!("{prefix}.damping"), b.damping_ns_per_m)?;
    Ok(BodyProps {
        mass: b.mass_kg,
        stiffness: b.stiffness_n_per_m,
        damping: b.damping_ns_per_m,
    })
}

impl Config {
    pub fn new(
        kind: ModelKind,
        p: &Params,
        inputs: &Inputs,
        tolerance: Option<f64>,
    ) -> Result<Config, ModelError> {
        let geometry = BearingGeometry {
            n_balls: p.n_balls.max(0) as usize,
            pitch_diameter_m: p.pitch_diameter_m,
            ball_diameter_m: p.ball_diameter_m,
            contact_angle_rad: p.contact_angle_rad,
        };
        check(p.n_balls >= 3, "bearing.n_balls", p.n_balls, ">= 3")?;
        positive("bearing.ball_diameter", p.ball_diameter_m)?;
        check(
            p.pitch_diameter_m.is_finite() && p.pitch_diameter_m > p.ball_diameter_m,
            "bearing.pitch_diameter",
            p.pitch_diameter_m,
            &format!("> bearing.ball_diameter ({})", p.ball_diameter_m),
        )?;
        geometry.validate().map_err(ModelError)?;
        // A clearance as large as the ball lets it fall out between the races.
        check(
            p.radial_clearance_m >= 0.0 && p.radial_clearance_m < p.ball_diameter_m,
            "bearing.radial_clearance",
            p.radial_clearance_m,
            &format!("[0, bearing.ball_diameter = {})", p.ball_diameter_m),
        )?;
        open_interval(
            "bearing.inner_groove_curvature",
            p.inner_groove_curvature,
            0.5,
            1.0,
        )?;
        let outer = match p.outer_raceway {
            1 => OuterRaceway::Spherical,
            2 => OuterRaceway::Groove,
            v => {
                return Err(ModelError(format!(
                    "bearing.outer_raceway = {v} is invalid: valid values 1 (spherical), 2 (groove)"
                )));
            }
        };
        if outer == OuterRaceway::Groove {
            open_interval(
                "bearing.outer_groove_curvature",
                p.outer_groove_curvature,
                0.5,
                1.0,
            )?;
        }
        positive("material.youngs_modulus", p.youngs_modulus_pa)?;
        open_interval("material.poisson_ratio", p.poisson_ratio, 0.0, 0.5)?;
        non_negative("contact.stiffness", p.contact_stiffness)?;
        check(
            p.contact_exponent.is_finite() && p.contact_exponent > 1.0,
            "contact.exponent",
            p.contact_exponent,
            "> 1",
        )?;
        check(
            p.contact_exponent == 1.5 || p.contact_stiffness > 0.0,
            "contact.exponent",
            p.contact_exponent,
            "1.5 unless contact.stiffness > 0 is given (K from geometry is defined for n = 1.5 only)",
        )?;
        let stiffness = if p.contact_stiffness > 0.0 {
            p.contact_stiffness
        } else {
            let raceways = Raceways {
                inner_groove_curvature: p.inner_groove_curvature,
                outer,
                outer_groove_curvature: p.outer_groove_curvature,
            };
            let material = Material {
                youngs_modulus_pa: p.youngs_modulus_pa,
                poisson_ratio: p.poisson_ratio,
            };
            bearing_hertz_constants(&geometry, &raceways, &material, EllipticMethod::Exact)
                .effective
        };
        let inner = if kind == ModelKind::RollingBearing {
            body("inner", &p.inner)?
        } else {
            BodyProps {
                mass: 1.0,
                stiffness: 0.0,
                damping: 0.0,
            }
        };
        let outer_body = body("outer", &p.outer)?;
        let resonator = body("resonator", &p.resonator)?;
        non_negative("unbalance.mass_eccentricity", p.unbalance_kg_m)?;
        let location = match p.fault_location {
            0 => FaultLocation::None,
            1 => FaultLocation::OuterRace,
            2 => FaultLocation::InnerRace,
            3 => {
                check(
                    (1..=p.n_balls).contains(&p.fault_ball),
                    "fault.ball",
                    p.fault_ball,
                    &format!("1..{}", p.n_balls),
                )?;
                FaultLocation::Ball((p.fault_ball - 1) as usize)
            }
            v => {
                return Err(ModelError(format!(
                    "fault.location = {v} is invalid: valid values 0 (none), 1 (outer_race), 2 (inner_race), 3 (ball)"
                )));
            }
        };
        let spall = if location == FaultLocation::None {
            None
        } else {
            check(
                p.fault_width_m.is_finite()
                    && p.fault_width_m > 0.0
                    && p.fault_width_m < p.ball_diameter_m,
                "fault.width",
                p.fault_width_m,
                &format!("(0, bearing.ball_diameter = {})", p.ball_diameter_m),
            )?;
            positive("fault.depth", p.fault_depth_m)?;
            check(
                p.fault_angle_rad.is_finite(),
                "fault.angle",
                p.fault_angle_rad,
                "finite",
            )?;
            let profile = match p.fault_profile {
                1 => SpallProfile::Rectangular,
                2 => SpallProfile::BallPath,
                v => {
                    return Err(ModelError(format!(
                        "fault.profile = {v} is invalid: valid values 1 (rectangular), 2 (ball_path)"
                    )));
                }
            };
            let spec = SpallSpec {
                location,
                width_m: p.fault_width_m,
                depth_m: p.fault_depth_m,
                angle_rad: p.fault_angle_rad,
                profile,
            };
            Spall::new(&geometry, &spec)
        };
        // A jitter of a ball spacing would let neighbouring balls pass each other.
        let ball_spacing = std::f64::consts::TAU / geometry.n_balls as f64;
        check(
            p.slip_amplitude_rad >= 0.0 && p.slip_amplitude_rad < ball_spacing,
            "slip.amplitude",
            p.slip_amplitude_rad,
            &format!("[0, 2*pi/bearing.n_balls = {ball_spacing})"),
        )?;
        non_negative("sensor.noise_rms", p.noise_rms_m_per_s2)?;
        open_interval("solver.rel_tol", p.rel_tol, 0.0, 1.0)?;
        if let Some(tol) = tolerance {
            open_interval("tolerance (fmi2SetupExperiment)", tol, 0.0, 1.0)?;
        }
        // Below a nanosecond (a 1 GHz rate, far beyond any mode the model has) a step cap
        // only makes a run take forever.
        check(
            p.max_step_s.is_finite() && p.max_step_s >= MIN_MAX_STEP_S,
            "solver.max_step",
            p.max_step_s,
            &format!(">= {MIN_MAX_STEP_S:e} s (finite)"),
        )?;
        let law = ContactLaw {
            stiffness,
            exponent: p.contact_exponent,
            clearance_m: p.radial_clearance_m,
        };
        let limits = Limits::new(&geometry, &law);
        // At t = 0 the housing is in equilibrium with the journal, so only the journal's
        // offset from it matters, and that is checked on the equilibrium (Simulation::new).
        let housing = (inputs.journal_x_m, inputs.journal_y_m);
        limits.check_inputs(kind, inputs, housing, 0.0)?;
        let load_zone_centre = match kind {
            ModelKind::RollingBearing => {
                if inputs.load_x_n == 0.0 && inputs.load_y_n == 0.0 {
                    FRAC_PI_2
                } else {
                    inputs.load_y_n.atan2(inputs.load_x_n)
                }
            }
            ModelKind::BearingElement => {
                check(
                    p.load_angle_rad.is_finite(),
                    "load.angle",
                    p.load_angle_rad,
                    "finite",
                )?;
                p.load_angle_rad
            }
        };
        Ok(Config {
            geometry,
            structure: Structure {
                inner,
                outer: outer_body,
                resonator,
                law,
                spall,
                unbalance_kg_m: if kind == ModelKind::RollingBearing {
                    p.unbalance_kg_m
                } else {
                    0.0
                },
            },
            slip_amplitude_rad: p.slip_amplitude_rad,
            slip_seed: p.slip_seed,
            load_zone_centre,
            noise_rms: p.noise_rms_m_per_s2,
            noise_seed: p.noise_seed,
            // A relative tolerance below what double precision resolves cannot be met: the
            // step size collapses to where round-off dominates and fmi2DoStep never returns
            // (fuzzing: fmi2SetupExperiment tolerance 1.3e-71). Raised to the floor instead.
            rel_tol: tolerance.unwrap_or(p.rel_tol).max(MIN_REL_TOL),
            max_step_s: p.max_step_s,
            limits,
        })
    }
}
