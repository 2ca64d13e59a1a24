//! From the flat parameter set to the physics: validation with messages that name the variable
//! and its valid range, and the derived quantities (K from geometry, spall windows).

use super::error::{ModelError, OutOfRange};
use super::params::{Inputs, Params};
use super::validity::Limits;
use super::variables::{self, Access, Causality, ModelKind, Values, Variable};
use crate::bearing::contact::ContactLaw;
use crate::bearing::dynamics::{BodyProps, Structure};
use crate::bearing::fault::{FaultLocation, Spall, SpallProfile, SpallSpec};
use crate::bearing::geometry::{BearingGeometry, OuterRaceway};
use crate::bearing::hertz::{EllipticMethod, Material, Raceways, bearing_hertz_constants};
use std::f64::consts::FRAC_PI_2;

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
    if ok {
        Ok(())
    } else {
        Err(OutOfRange::new(name, value.text(), valid).into())
    }
}

fn body(b: &super::params::Body) -> BodyProps {
    BodyProps {
        mass: b.mass_kg,
        stiffness: b.stiffness_n_per_m,
        damping: b.damping_ns_per_m,
    }
}

/// The message of a value outside its table range.
fn out_of_range(var: &Variable, value: &str) -> ModelError {
    ModelError::OutOfRange(OutOfRange {
        variable: var.name.to_string(),
        value: value.to_string(),
        valid: var.valid_text(),
        enumeration: var.enum_type.is_some(),
        reason: None,
    })
}

/// Every parameter of `kind` within the range of its table row, whether or not the
/// configuration uses it (a spall's size is checked with no fault selected too). The
/// conditions on other parameters follow in [`Config::new`].
pub fn check_table_ranges(kind: ModelKind, p: &Params) -> Result<(), ModelError> {
    let values = Values {
        params: p.clone(),
        ..Values::default()
    };
    let parameters =
        variables::model_variables(kind).filter(|v| v.causality == Causality::Parameter);
    for var in parameters {
        match var.access {
            Access::Real { get, .. } => {
                let x = get(&values);
                if !var.range.contains(x) {
                    return Err(out_of_range(var, &x.text()));
                }
            }
            Access::Integer { get, .. } => {
                let x = get(&values);
                let ok = match var.enum_type {
                    Some(e) => e.items.iter().any(|item| item.0 == x),
                    None => var.range.contains(f64::from(x)),
                };
                if !ok {
                    return Err(out_of_range(var, &x.text()));
                }
            }
        }
    }
    Ok(())
}

/// The relative tolerance the integrator works to: the tighter of `solver.rel_tol` and the
/// host's fmi2SetupExperiment tolerance. A host's default (OMSimulator always passes 1e-4)
/// may tighten the physics but never loosen it; a user who wants a looser tolerance sets
/// `solver.rel_tol` and passes none. A tolerance below what double precision resolves cannot be
/// met (the step size collapses to where round-off dominates and fmi2DoStep never returns;
/// fuzzing found 1.3e-71), so it is raised to [`MIN_REL_TOL`].
pub fn effective_rel_tol(solver_rel_tol: f64, host_tolerance: Option<f64>) -> f64 {
    host_tolerance
        .map_or(solver_rel_tol, |t| t.min(solver_rel_tol))
        .max(MIN_REL_TOL)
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
        check_table_ranges(kind, p)?;
        check(
            p.pitch_diameter_m > p.ball_diameter_m,
            "bearing.pitch_diameter",
            p.pitch_diameter_m,
            &format!("> bearing.ball_diameter ({})", p.ball_diameter_m),
        )?;
        geometry.validate().map_err(ModelError::Setup)?;
        // A clearance as large as the ball lets it fall out between the races.
        check(
            p.radial_clearance_m < p.ball_diameter_m,
            "bearing.radial_clearance",
            p.radial_clearance_m,
            &format!("[0, bearing.ball_diameter = {})", p.ball_diameter_m),
        )?;
        let outer = if p.outer_raceway == 1 {
            OuterRaceway::Spherical
        } else {
            OuterRaceway::Groove
        };
        check(
            p.contact_exponent == 1.5 || p.contact_stiffness > 0.0,
            "contact.exponent",
            p.contact_exponent,
            "1.5 unless contact.stiffness > 0 is given (K from geometry is defined for n = 1.5 only)",
        )?;
        // The spall's size and the ball that carries it are checked whatever the fault: a
        // value out of range is an error, not something that waits for the fault to be chosen.
        check(
            p.fault_width_m < p.ball_diameter_m,
            "fault.width",
            p.fault_width_m,
            &format!("(0, bearing.ball_diameter = {})", p.ball_diameter_m),
        )?;
        check(
            p.fault_ball <= p.n_balls,
            "fault.ball",
            p.fault_ball,
            &format!("1..{}", p.n_balls),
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
            body(&p.inner)
        } else {
            BodyProps {
                mass: 1.0,
                stiffness: 0.0,
                damping: 0.0,
            }
        };
        let outer_body = body(&p.outer);
        let resonator = body(&p.resonator);
        // The enumerations are within their items (check_table_ranges).
        let location = match p.fault_location {
            1 => FaultLocation::OuterRace,
            2 => FaultLocation::InnerRace,
            3 => FaultLocation::Ball((p.fault_ball - 1) as usize),
            _ => FaultLocation::None,
        };
        let spall = (location != FaultLocation::None)
            .then_some(())
            .and_then(|()| {
                let profile = if p.fault_profile == 2 {
                    SpallProfile::BallPath
                } else {
                    SpallProfile::Rectangular
                };
                let spec = SpallSpec {
                    location,
                    width_m: p.fault_width_m,
                    depth_m: p.fault_depth_m,
                    angle_rad: p.fault_angle_rad,
                    profile,
                };
                Spall::new(&geometry, &spec)
            });
        // A jitter of a ball spacing would let neighbouring balls pass each other.
        let ball_spacing = std::f64::consts::TAU / geometry.n_balls as f64;
        check(
            p.slip_amplitude_rad < ball_spacing,
            "slip.amplitude",
            p.slip_amplitude_rad,
            &format!("[0, 2*pi/bearing.n_balls = {ball_spacing})"),
        )?;
        if let Some(tol) = tolerance {
            check(
                tol > 0.0 && tol < 1.0,
                "tolerance (fmi2SetupExperiment)",
                tol,
                "(0, 1)",
            )?;
        }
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
            ModelKind::BearingElement => p.load_angle_rad,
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
            rel_tol: effective_rel_tol(p.rel_tol, tolerance),
            max_step_s: p.max_step_s,
            limits,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::range::Bound;

    fn config_with(kind: ModelKind, set: impl FnOnce(&mut Params)) -> Result<Config, ModelError> {
        let mut p = Params::default();
        set(&mut p);
        Config::new(kind, &p, &Inputs::default(), None)
    }

    fn rejected(kind: ModelKind, name: &str, set: impl FnOnce(&mut Params)) -> bool {
        match config_with(kind, set) {
            Err(e) => e.variable() == Some(name),
            Ok(_) => false,
        }
    }

    #[test]
    fn the_defaults_are_valid_for_both_models() {
        for kind in ModelKind::ALL {
            assert!(config_with(kind, |_| {}).is_ok());
        }
    }

    #[test]
    fn spall_parameters_out_of_range_are_rejected_with_no_fault_selected() {
        let healthy = |p: &mut Params| p.fault_location = 0;
        assert!(rejected(ModelKind::RollingBearing, "fault.width", |p| {
            healthy(p);
            p.fault_width_m = -1.0;
        }));
        assert!(rejected(ModelKind::RollingBearing, "fault.ball", |p| {
            healthy(p);
            p.fault_ball = 99;
        }));
        assert!(rejected(ModelKind::BearingElement, "fault.depth", |p| {
            healthy(p);
            p.fault_depth_m = 0.0;
        }));
        assert!(rejected(ModelKind::RollingBearing, "fault.profile", |p| {
            healthy(p);
            p.fault_profile = 7;
        }));
    }

    #[test]
    fn the_outer_groove_curvature_is_checked_with_a_spherical_raceway_too() {
        assert!(rejected(
            ModelKind::RollingBearing,
            "bearing.outer_groove_curvature",
            |p| {
                p.outer_raceway = 1;
                p.outer_groove_curvature = 2.0;
            }
        ));
    }

    /// Every bound of every table range is enforced: a value just past it is rejected naming
    /// the variable, and the limit itself is accepted exactly when the bound is inclusive.
    #[test]
    fn validation_enforces_every_table_bound() {
        for kind in ModelKind::ALL {
            let parameters =
                variables::model_variables(kind).filter(|v| v.causality == Causality::Parameter);
            for var in parameters {
                let Access::Real { set: Some(set), .. } = var.access else {
                    continue;
                };
                for (bound, outward) in [(var.range.lo, -1.0), (var.range.hi, 1.0)] {
                    let (limit, inclusive) = match bound {
                        Bound::Unbounded => continue,
                        Bound::Inclusive(x) => (x, true),
                        Bound::Exclusive(x) => (x, false),
                    };
                    let past = limit + outward * limit.abs().max(1e-3) * 1e-6;
                    let at = |x: f64| {
                        let mut values = Values::default();
                        set(&mut values, x);
                        Config::new(kind, &values.params, &values.inputs, None)
                    };
                    let ModelError::OutOfRange(err) = at(past).expect_err(var.name) else {
                        panic!("{}: not an out-of-range error", var.name)
                    };
                    assert_eq!(err.variable, var.name);
                    assert_eq!(err.valid, var.valid_text(), "{}: {err}", var.name);
                    let at_limit = at(limit);
                    if inclusive {
                        // other conditions (e.g. a clearance below the ball) may still fail, but
                        // not this bound
                        if let Err(ModelError::OutOfRange(e)) = at_limit {
                            let this_bound = e.variable == var.name && e.valid == var.valid_text();
                            assert!(!this_bound, "{}: {e}", var.name);
                        }
                    } else {
                        assert!(at_limit.is_err(), "{} = {limit} accepted", var.name);
                    }
                }
            }
        }
    }

    #[test]
    fn a_hosts_tolerance_only_tightens_the_integration() {
        // OMSimulator's default 1e-4 must not loosen the 5e-7 default
        assert_eq!(effective_rel_tol(5e-7, Some(1e-4)), 5e-7);
        assert_eq!(effective_rel_tol(5e-7, Some(1e-9)), 1e-9);
        assert_eq!(effective_rel_tol(1e-3, None), 1e-3);
        assert_eq!(effective_rel_tol(5e-7, Some(1e-300)), MIN_REL_TOL);
    }
}
