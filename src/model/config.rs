//! From the flat parameter set to the physics: validation with messages that name the variable
//! and its valid range, and the derived quantities (K from geometry, spall windows).

use super::error::{ModelError, OutOfRange};
use super::params::{FaultParams, RaceWavinessParams, WavinessParams};
use super::params::{Inputs, Params};
use super::range::Relation;
use super::validity::Limits;
use super::variables::{self, Access, Causality, ModelKind, Values, Variable};
use crate::bearing::contact::ContactLaw;
use crate::bearing::dynamics::{BodyProps, Structure};
use crate::bearing::fault::{FaultLocation, Spall, SpallSpec};
use crate::bearing::geometry::{BearingGeometry, BearingType};
use crate::bearing::hertz::{EllipticMethod, Material, Raceways, bearing_hertz_constants};
use crate::bearing::line_contact::{LINE_CONTACT_EXPONENT, roller_constant};
use crate::bearing::rows::RowLayout;
use crate::bearing::waviness::{BallWaves, Wave, Waviness};
use std::f64::consts::{FRAC_PI_2, TAU};

/// The smallest relative tolerance the integrator works to: 100·ε (as MATLAB's ode45); smaller
/// requested tolerances (solver.rel_tol, fmi2SetupExperiment) are raised to it.
pub const MIN_REL_TOL: f64 = 100.0 * f64::EPSILON;

/// Everything a simulation needs, checked.
#[derive(Debug, Clone)]
pub struct Config {
    /// Ball count, pitch and ball diameters, contact angle (of one row).
    pub geometry: BearingGeometry,
    /// The rows of balls: how many, and the second row's stagger.
    pub rows: RowLayout,
    /// The bodies, the contact law (K from geometry and material when `contact.stiffness` is
    /// 0), the spall and the unbalance (0 for BearingElement).
    pub structure: Structure,
    /// `slip.amplitude`, rad.
    pub slip_amplitude_rad: f64,
    /// `slip.seed`.
    pub slip_seed: i32,
    /// ψ_W: the load-zone centre (slip is redrawn opposite it), rad: `load.angle` in
    /// BearingElement, the direction of (`load.x`, `load.y`) at start (π/2 for no load) in
    /// RollingBearing.
    pub load_zone_centre: f64,
    /// `sensor.noise_rms`, m/s2.
    pub noise_rms: f64,
    /// `sensor.noise_seed`.
    pub noise_seed: i32,
    /// The relative tolerance the integrator works to ([`effective_rel_tol`]).
    pub rel_tol: f64,
    /// `solver.max_step`, s.
    pub max_step_s: f64,
    /// `solver.method`.
    pub method: crate::solver::Method,
    /// The validity limits on deflection, load and speed for this bearing.
    pub limits: Limits,
    /// `rig.*`: the rig around the bearing.
    pub rig: crate::rig::RigParams,
}

/// The spall one `fault*.` group of variables describes on row `row` (1-based) of a bearing of
/// `geometry` (one row's) in `rows`, or none (`location` 0). A ball spall's ball is ball
/// `f.ball` of that row ([`RowLayout::element`]).
fn spall(
    geometry: &BearingGeometry,
    rows: &RowLayout,
    f: &FaultParams,
    row: i32,
) -> Result<Option<Spall>, ModelError> {
    // The enumerations are within their items (check_table_ranges).
    let location = enum_value(variables::fault_location(f.location))?;
    let row = (row - 1).max(0) as usize;
    let location = location(rows.element((f.ball - 1).max(0) as usize, row));
    if location == FaultLocation::None {
        return Ok(None);
    }
    let profile = enum_value(variables::spall_profile(f.profile))?;
    let spec = SpallSpec {
        location,
        width_m: f.width_m,
        depth_m: f.depth_m,
        angle_rad: f.angle_rad,
        profile,
    };
    Ok(Spall::new(geometry, &spec).map(|sp| sp.on_row(row)))
}

/// One race's waviness, none when its amplitude is 0.
fn race_wave(w: &RaceWavinessParams) -> Option<Wave> {
    (w.amplitude_m != 0.0).then_some(Wave {
        order: f64::from(w.order),
        amplitude_m: w.amplitude_m,
        phase_rad: w.phase_rad,
    })
}

/// The waviness of races and balls `w` describes for `n_balls` balls.
fn waviness(w: &WavinessParams, n_balls: usize) -> Waviness {
    let b = &w.ball;
    Waviness {
        outer: race_wave(&w.outer),
        inner: race_wave(&w.inner),
        ball: (b.amplitude_m != 0.0).then(|| {
            BallWaves::new(
                f64::from(b.order),
                b.amplitude_m,
                b.phase_rad,
                b.phase_step_rad,
                n_balls,
            )
        }),
    }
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
/// conditions on other parameters follow in [`check_relations`].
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

/// Every condition a parameter's table row states on other parameters ([`Relation`]), checked
/// from the row: the error names the variable, its value, the condition with the value of its
/// other side, and why the condition is there. The conditions on one other parameter come
/// first, then those on several (a ball larger than the pitch circle is reported as that, not
/// as balls that do not fit on it).
pub fn check_relations(kind: ModelKind, p: &Params) -> Result<(), ModelError> {
    let values = Values {
        params: p.clone(),
        ..Values::default()
    };
    let value = |name: &str| {
        variables::by_name(kind, name).map_or(f64::NAN, |v| match v.access {
            Access::Real { get, .. } => get(&values),
            Access::Integer { get, .. } => f64::from(get(&values)),
        })
    };
    let mut related: Vec<(&Variable, &Relation)> = variables::model_variables(kind)
        .filter(|v| v.causality == Causality::Parameter)
        .filter_map(|v| v.range.relation().map(|r| (v, r)))
        .collect();
    related.sort_by_key(|(_, r)| r.others().len());
    for (var, relation) in related {
        let (x, text) = match var.access {
            Access::Real { get, .. } => (get(&values), get(&values).text()),
            Access::Integer { get, .. } => (f64::from(get(&values)), get(&values).text()),
        };
        if let Err(valid) = relation.check(var.name, x, value) {
            let mut e = OutOfRange::new(var.name, text, valid);
            e.reason = relation.because.map(str::to_string);
            return Err(e.into());
        }
    }
    Ok(())
}

/// The physics value of an enumeration parameter: there is one, since [`check_table_ranges`]
/// lets only the items through.
fn enum_value<T>(means: Option<T>) -> Result<T, ModelError> {
    means.ok_or_else(|| {
        ModelError::Setup("an enumeration value outside its items passed validation".to_string())
    })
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
    /// Checks `p` (table ranges, then relations), the host `tolerance` (in (0, 1)) and the
    /// start `inputs` against the validity limits, and derives the configuration of `kind`.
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
        check_relations(kind, p)?;
        let outer = enum_value(variables::outer_raceway(p.outer_raceway))?;
        let bearing_type = enum_value(variables::bearing_type(p.bearing_type))?;
        if bearing_type == BearingType::CylindricalRoller {
            // a radial line contact: a contact angle would make it a tapered roller bearing
            check(
                p.contact_angle_rad == 0.0,
                "bearing.contact_angle",
                p.contact_angle_rad,
                "0 for bearing.type = cylindrical_roller",
            )?;
        }
        // From geometry (contact.stiffness 0) the law is the bearing type's: Hertz's point
        // contact (n = contact.exponent, which is then 3/2) or Palmgren's line contact.
        let (stiffness, exponent) = if p.contact_stiffness > 0.0 {
            (p.contact_stiffness, p.contact_exponent)
        } else if bearing_type == BearingType::CylindricalRoller {
            (roller_constant(p.roller_length_m), LINE_CONTACT_EXPONENT)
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
            let hertz =
                bearing_hertz_constants(&geometry, &raceways, &material, EllipticMethod::Exact);
            (hertz.effective, p.contact_exponent)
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
        let first = FaultParams {
            location: p.fault_location,
            width_m: p.fault_width_m,
            depth_m: p.fault_depth_m,
            angle_rad: p.fault_angle_rad,
            ball: p.fault_ball,
            profile: p.fault_profile,
        };
        let rows = RowLayout {
            balls_per_row: geometry.n_balls,
            rows: p.rows.max(1) as usize,
            stagger_rad: p.row_stagger * TAU / geometry.n_balls.max(1) as f64,
        };
        let mut spalls = Vec::new();
        for (f, &row) in std::iter::once(&first)
            .chain(&p.more_faults)
            .zip(&p.fault_rows)
        {
            if let Some(sp) = spall(&geometry, &rows, f, row)? {
                spalls.push(sp);
            }
        }
        let waviness = waviness(&p.waviness, rows.len());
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
            exponent,
            clearance_m: p.radial_clearance_m,
        };
        let limits = Limits::new(&geometry, &law, rows.rows);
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
            rows,
            structure: Structure {
                inner,
                outer: outer_body,
                resonator,
                law,
                spalls,
                waviness,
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
            method: enum_value(variables::solver_method(p.solver_method))?,
            limits,
            rig: p.rig,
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

    /// Each condition of a row on other parameters rejects a value that breaks it, naming the
    /// variable, the condition with the value of its other side, and why.
    #[test]
    fn each_relation_of_the_table_is_enforced_from_its_row() {
        // `name=value [the variable the error names, if another]: the condition it gives`; a ball
        // wider than the pitch circle is named as that, before the balls' fit.
        const CASES: &str = "\
            bearing.n_balls=16: bearing.n_balls * bearing.ball_diameter < pi * bearing.pitch_diameter = 0.10819645098963247
            bearing.pitch_diameter=7.12e-3: > bearing.ball_diameter = 0.00712
            bearing.ball_diameter=0.04 bearing.pitch_diameter: > bearing.ball_diameter = 0.04
            bearing.radial_clearance=7.12e-3: < bearing.ball_diameter = 0.00712
            contact.exponent=1.2: != 1.5 requires contact.stiffness > 0
            fault.width=8e-3: < bearing.ball_diameter = 0.00712
            fault.ball=13: <= bearing.n_balls = 12
            slip.amplitude=1: < 2*pi/bearing.n_balls = 0.5235987755982988";
        let cases = CASES.lines().map(|line| {
            let (case, valid) = line.trim().split_once(": ").unwrap();
            let (set, named) = case.split_once(' ').unwrap_or((case, ""));
            let (name, value) = set.split_once('=').unwrap();
            (
                name,
                value,
                if named.is_empty() { name } else { named },
                valid,
            )
        });
        for kind in ModelKind::ALL {
            for (set, value, name, valid) in cases.clone() {
                let mut values = Values::default();
                variables::assign(kind, &mut values, set, value).unwrap();
                let Err(ModelError::OutOfRange(e)) =
                    Config::new(kind, &values.params, &values.inputs, None)
                else {
                    panic!("{set}={value}: not rejected as out of range")
                };
                assert_eq!((e.variable.as_str(), e.valid.as_str()), (name, valid));
                let row = variables::by_name(kind, name).unwrap();
                let because = row.range.relation().unwrap().because;
                assert_eq!(e.reason.as_deref(), because, "{name}");
            }
        }
        let ok = |set: fn(&mut Params)| config_with(ModelKind::RollingBearing, set).is_ok();
        assert!(ok(|p| p.n_balls = 15) && ok(|p| p.fault_ball = 12));
        assert!(ok(|p| {
            p.contact_exponent = 1.2;
            p.contact_stiffness = 1e9;
        }));
    }

    #[test]
    fn every_relation_names_variables_of_its_model() {
        for kind in ModelKind::ALL {
            for v in variables::model_variables(kind) {
                for other in v.range.relation().map(|r| r.others()).unwrap_or_default() {
                    assert!(
                        variables::by_name(kind, other).is_some(),
                        "{}: {other}",
                        v.name
                    );
                }
            }
        }
    }

    /// The bearing layer checks a geometry on its own (the CLI's bearing files, the analysis):
    /// it accepts exactly the geometries the table accepts.
    #[test]
    fn the_geometrys_own_check_agrees_with_the_table() {
        for n_balls in [2, 3, 12, 15, 16, 40] {
            for ball_diameter_m in [-1e-3, 0.0, 7.12e-3, 8e-3, 0.034, 0.04] {
                for pitch_diameter_m in [7.12e-3, 0.03, 34.44e-3, 0.039] {
                    for contact_angle_rad in [-0.1, 0.0, 0.3, FRAC_PI_2] {
                        let g = BearingGeometry {
                            n_balls: n_balls as usize,
                            pitch_diameter_m,
                            ball_diameter_m,
                            contact_angle_rad,
                        };
                        let mut p = Params {
                            n_balls,
                            ball_diameter_m,
                            pitch_diameter_m,
                            contact_angle_rad,
                            ..Params::default()
                        };
                        // the other parameters that depend on the ball diameter stay valid
                        p.fault_width_m = p.fault_width_m.min(ball_diameter_m / 2.0);
                        p.fault_width_m = p.fault_width_m.max(1e-6);
                        p.slip_amplitude_rad = 0.0;
                        let table = check_table_ranges(ModelKind::RollingBearing, &p)
                            .and_then(|()| check_relations(ModelKind::RollingBearing, &p));
                        assert_eq!(g.validate().is_ok(), table.is_ok(), "{g:?}: {table:?}");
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
