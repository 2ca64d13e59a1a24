//! One FMU instance's logic, the same for FMI 2.0 and FMI 3.0: the experiment, get/set through
//! the variable table, initialization, stepping, directional derivatives and the parts of an FMU
//! state. Safe Rust on Rust values; each standard's `ffi` turns C pointers into slices, checks
//! its state machine and calls in with its state as a [`Phase`].

use crate::fmu::state_format::Experiment;
use crate::model::config::effective_rel_tol;
use crate::model::variables::{self, Access, BallArray, Causality, Variability, Variable};
use crate::model::{ModelKind, OutputGroups, Simulation, StepError, Values};

/// Why a call failed.
#[derive(Debug)]
pub enum Fail {
    /// Bad arguments or a call in the wrong state: fmi2Error/fmi3Error, the call had no effect
    /// and the instance stays in its state.
    Reject(String),
    /// The model could not do what was asked (invalid parameters at initialization, a failed
    /// step): fmi2Error/fmi3Error, and the instance enters the Error state (setting an FMU state,
    /// reset or freeing the instance lead out of it).
    Error(String),
}

/// What a call that returns nothing but its status gives: `Ok` is fmi2OK/fmi3OK.
pub type Outcome = Result<(), Fail>;

/// A variable's getter in the table.
type Getter<T> = fn(&Values) -> T;

/// A [`Fail::Reject`] with `msg`, for `return reject(…)`.
pub fn reject<T>(msg: impl Into<String>) -> Result<T, Fail> {
    Err(Fail::Reject(msg.into()))
}

/// Every value of a sensitivity is finite: a product that overflows (a seed of 1e308 times a
/// stiffness) is an error, as a non-finite output is, not an infinity handed to the host
/// (fmi2GetDirectionalDerivative, fmi3GetDirectionalDerivative and fmi3GetAdjointDerivative).
pub fn check_finite_sensitivity(name: &str, sensitivity: &[f64]) -> Result<(), Fail> {
    match sensitivity.iter().position(|x| !x.is_finite()) {
        Some(k) => Err(Fail::Reject(format!(
            "{name}[{k}] = {} is not finite: the seed is too large for the derivatives \
             (scale it down)",
            sensitivity[k]
        ))),
        None => Ok(()),
    }
}

/// Where an instance is, as far as the shared logic cares.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// Instantiated (FMI 3: also Configuration Mode): every parameter may be set, no simulation.
    Instantiated,
    /// Initialization Mode: parameters may be set; outputs are computed on demand.
    Initialization,
    /// Between communication steps: inputs and tunable parameters may be set.
    Stepping,
    /// Terminated, or after an error: nothing may be set.
    Ended,
}

/// The names a standard gives the functions that messages mention.
pub struct Dialect {
    /// `fmi2ExitInitializationMode` or `fmi3ExitInitializationMode`: named when a fixed
    /// parameter is set too late.
    pub exit_initialization: &'static str,
}

/// Two communication points closer than this are the same point. Hosts compute t = start + n·h
/// and this instance ends each step at the host's t + h, so the two differ by rounding only: a
/// nanosecond per second of simulated time, but never more than a thousandth of the step (at
/// hour nine a nanosecond per second would be more than a whole step of 20 µs, and a host that
/// skipped a step would go unnoticed) and never less than 16 ulps of t.
pub fn time_tolerance(t: f64, h: f64) -> f64 {
    let ulp = f64::EPSILON * t.abs();
    (1e-9 * t.abs().max(1.0)).min(1e-3 * h).max(16.0 * ulp)
}

/// One instance of RollingBearing or BearingElement, behind either standard: the values by
/// name, the experiment, and the [`Simulation`] from the end of initialization on. The
/// standard's `Instance` owns one and passes its state machine's state in as a [`Phase`].
pub struct Core {
    /// The model the host instantiated (by GUID or instantiation token).
    pub kind: ModelKind,
    dialect: &'static Dialect,
    values: Values,
    experiment: Experiment,
    /// From the end of initialization on; in Initialization Mode built on demand (outputs and
    /// calculated parameters may be read there) and dropped again by every set.
    simulation: Option<Simulation>,
    /// The groups of `values.outputs` that hold the outputs of the current simulation state
    /// and inputs (each group is computed when one of its variables is first read).
    fresh_outputs: OutputGroups,
}

impl Core {
    /// A fresh instance: default values, no experiment yet, no simulation.
    pub fn new(kind: ModelKind, dialect: &'static Dialect) -> Core {
        Core {
            kind,
            dialect,
            values: Values::default(),
            experiment: Experiment::default(),
            simulation: None,
            fresh_outputs: OutputGroups::NONE,
        }
    }

    /// Parameters, inputs and the outputs last computed (which may be stale: reads go through
    /// [`Core::get_real`] and [`Core::get_integer`]).
    pub fn values(&self) -> &Values {
        &self.values
    }

    // ----- lifecycle -------------------------------------------------------------------------

    /// fmi2SetupExperiment, or the tolerance and times fmi3EnterInitializationMode gives:
    /// checks them (tolerance in (0, 1), finite start, stop not before start) and drops any
    /// simulation built on demand, which started at the old time.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Outcome {
        if let Some(tol) = tolerance
            && !(tol > 0.0 && tol < 1.0)
        {
            return reject(format!("tolerance {tol} is invalid: valid (0, 1)"));
        }
        if !start_time.is_finite() {
            return reject(format!("startTime {start_time} is not finite"));
        }
        if let Some(stop) = stop_time
            && (stop.is_nan() || stop < start_time)
        {
            return reject(format!("stopTime {stop} is before startTime {start_time}"));
        }
        self.experiment = Experiment {
            tolerance,
            start_time,
            stop_time,
        };
        self.simulation = None;
        Ok(())
    }

    fn build_simulation(&self) -> Result<Simulation, String> {
        Simulation::new(
            self.kind,
            &self.values.params,
            &self.values.inputs,
            self.experiment.start_time,
            self.experiment.tolerance,
        )
        .map_err(|e| e.to_string())
    }

    /// Makes sure there is a simulation: in Initialization Mode it is built from the current
    /// parameters when there is none yet; afterwards it exists unless initialization failed.
    fn ensure_simulation(&mut self, phase: Phase) -> Result<&Simulation, Fail> {
        if self.simulation.is_none() {
            if phase != Phase::Initialization {
                return reject("no simulation: initialization did not complete");
            }
            let sim = self.build_simulation().map_err(Fail::Reject)?;
            self.fresh_outputs = OutputGroups::NONE;
            return Ok(self.simulation.insert(sim));
        }
        self.simulation
            .as_ref()
            .ok_or_else(|| Fail::Reject("no simulation".to_string()))
    }

    /// Ends initialization: builds the simulation (invalid parameters are [`Fail::Error`]) and
    /// returns the message to log.
    pub fn exit_initialization_mode(&mut self) -> Result<Option<String>, Fail> {
        if self.simulation.is_none() {
            match self.build_simulation() {
                Ok(sim) => self.simulation = Some(sim),
                Err(e) => return Err(Fail::Error(format!("invalid parameters: {e}"))),
            }
        }
        self.fresh_outputs = OutputGroups::NONE;
        if self
            .refresh_outputs(Phase::Stepping, OutputGroups::SETTINGS)
            .is_err()
        {
            return Ok(None);
        }
        let solver_rel_tol = self.values.params.rel_tol;
        let host = match self.experiment.tolerance {
            Some(t) => format!("the host's tolerance {t:e}"),
            None => "no host tolerance".to_string(),
        };
        Ok(Some(format!(
            "initialized at t = {}: contact.stiffness_used = {}; integrating to a relative \
             tolerance of {:e} (solver.rel_tol = {solver_rel_tol:e}, {host}: a host's \
             tolerance can only tighten it)",
            self.experiment.start_time,
            self.values.outputs.contact_stiffness_used,
            effective_rel_tol(solver_rel_tol, self.experiment.tolerance),
        )))
    }

    /// fmi2Reset/fmi3Reset: back to what [`Core::new`] made.
    pub fn reset(&mut self) {
        *self = Core::new(self.kind, self.dialect);
    }

    // ----- values ----------------------------------------------------------------------------

    /// Brings the output groups `groups` of `values.outputs` up to date.
    fn refresh_outputs(&mut self, phase: Phase, groups: OutputGroups) -> Outcome {
        if groups.minus(self.fresh_outputs).is_empty() {
            return Ok(());
        }
        let inputs = self.values.inputs;
        let mut outputs = self.values.outputs;
        // All of `groups`, not only the stale ones: a simulation built just now by
        // ensure_simulation makes every group stale.
        let sim = self.ensure_simulation(phase)?;
        if groups.intersects(OutputGroups::CONTACT) {
            sim.check_feedthrough(&inputs).map_err(|e| {
                Fail::Reject(format!("the contact outputs cannot be evaluated: {e}"))
            })?;
        }
        sim.update_outputs(&inputs, groups, &mut outputs);
        self.values.outputs = outputs;
        self.fresh_outputs = self.fresh_outputs.union(groups);
        Ok(())
    }

    /// The variable with value reference `vr` if `is_type` accepts it; otherwise the
    /// rejection that names what `vr` is (or that there is none), `type_name` naming the type
    /// the host asked for.
    pub fn variable(
        &self,
        vr: u32,
        type_name: &str,
        is_type: impl Fn(&Variable) -> bool,
    ) -> Result<&'static Variable, Fail> {
        match lookup(self.kind, vr) {
            Some(v) if is_type(v) => Ok(v),
            Some(v) => reject(format!(
                "value reference {vr} is {}, not a {type_name} variable",
                v.name
            )),
            None => reject(format!(
                "no {type_name} variable with value reference {vr} in {}",
                self.kind.identifier()
            )),
        }
    }

    /// Reads `vrs` into `out` through the table's getters: all references are checked first
    /// (nothing is written on error), the outputs are brought up to date only when read.
    fn read<T>(
        &mut self,
        phase: Phase,
        vrs: &[u32],
        out: &mut [T],
        type_name: &str,
        getter: fn(&Access) -> Option<Getter<T>>,
    ) -> Outcome {
        let mut needs = OutputGroups::NONE;
        for &vr in vrs {
            let v = self.variable(vr, type_name, |v| getter(&v.access).is_some())?;
            needs = needs.union(v.needs);
        }
        self.refresh_outputs(phase, needs)?;
        for (slot, &vr) in out.iter_mut().zip(vrs) {
            if let Some(get) = lookup(self.kind, vr).and_then(|v| getter(&v.access)) {
                *slot = get(&self.values);
            }
        }
        Ok(())
    }

    /// fmi2GetReal/fmi3GetFloat64 of scalars: every reference is checked before anything is
    /// written, and only the output groups read are brought up to date.
    pub fn get_real(&mut self, phase: Phase, vrs: &[u32], out: &mut [f64]) -> Outcome {
        self.read(phase, vrs, out, "Real", |a| match a {
            Access::Real { get, .. } => Some(*get),
            Access::Integer { .. } => None,
        })
    }

    /// fmi2GetInteger/fmi3GetInt32 (and the enumerations), as [`Core::get_real`].
    pub fn get_integer(&mut self, phase: Phase, vrs: &[u32], out: &mut [i32]) -> Outcome {
        self.read(phase, vrs, out, "Integer", |a| match a {
            Access::Integer { get, .. } => Some(*get),
            Access::Real { .. } => None,
        })
    }

    /// The values of a per-ball array at the current communication point.
    pub fn ball_values(&mut self, phase: Phase, array: &BallArray) -> Result<Vec<f64>, Fail> {
        let inputs = self.values.inputs;
        Ok((array.values)(self.ensure_simulation(phase)?, &inputs))
    }

    /// The number of balls: the length of every per-ball array.
    pub fn ball_count(&self) -> usize {
        match &self.simulation {
            Some(sim) => sim.n_balls(),
            None => self.values.params.rolling_elements(),
        }
    }

    /// Neither model has Boolean or String variables: any value reference is unknown.
    pub fn no_variables_of_type(&self, vrs: &[u32], type_name: &str) -> Outcome {
        match vrs.first() {
            None => Ok(()),
            Some(vr) => reject(format!(
                "no {type_name} variable with value reference {vr} in {}",
                self.kind.identifier()
            )),
        }
    }

    /// Whether `var` may be set now; the reason when not.
    pub fn check_settable(&self, phase: Phase, var: &Variable) -> Outcome {
        match var.causality {
            Causality::Output | Causality::CalculatedParameter => reject(format!(
                "{} is {} and cannot be set",
                var.name,
                causality_name(var.causality)
            )),
            Causality::Parameter => match (var.variability, phase) {
                (_, Phase::Instantiated | Phase::Initialization) => Ok(()),
                (Variability::Tunable, Phase::Stepping) => Ok(()),
                _ => reject(format!(
                    "{} is a fixed parameter: it can only be set before {}",
                    var.name, self.dialect.exit_initialization
                )),
            },
            Causality::Input => Ok(()),
        }
    }

    fn after_set(&mut self, phase: Phase) {
        if matches!(phase, Phase::Instantiated | Phase::Initialization) {
            // parameters and initial inputs decide the static equilibrium: rebuild on demand
            self.simulation = None;
        }
        self.fresh_outputs = OutputGroups::NONE;
    }

    /// fmi2SetReal/fmi3SetFloat64: every reference and value is checked (known, Real,
    /// settable now, finite) before any is set, so a rejected call changes nothing. Before the
    /// end of initialization a set drops the simulation (the equilibrium depends on it).
    pub fn set_real(&mut self, phase: Phase, vrs: &[u32], vals: &[f64]) -> Outcome {
        let mut setters = Vec::with_capacity(vrs.len());
        for (&vr, &x) in vrs.iter().zip(vals) {
            let var = self.variable(vr, "Real", Variable::is_real)?;
            self.check_settable(phase, var)?;
            if !x.is_finite() {
                return reject(format!("{} = {x} is not a finite number", var.name));
            }
            if let Access::Real { set: Some(set), .. } = var.access {
                setters.push((set, x));
            }
        }
        for (set, x) in setters {
            set(&mut self.values, x);
        }
        self.after_set(phase);
        Ok(())
    }

    /// fmi2SetInteger/fmi3SetInt32: as [`Core::set_real`]; an enumeration value must be one
    /// of its type's items.
    pub fn set_integer(&mut self, phase: Phase, vrs: &[u32], vals: &[i32]) -> Outcome {
        let mut setters = Vec::with_capacity(vrs.len());
        for (&vr, &x) in vrs.iter().zip(vals) {
            let var = self.variable(vr, "Integer", Variable::is_integer_typed)?;
            self.check_settable(phase, var)?;
            if let Some(e) = var.enum_type
                && !e.items.iter().any(|item| item.0 == x)
            {
                return reject(format!(
                    "{} = {x} is not a {} value: valid {}",
                    var.name,
                    e.name,
                    var.valid_text()
                ));
            }
            if let Access::Integer { set: Some(set), .. } = var.access {
                setters.push((set, x));
            }
        }
        for (set, x) in setters {
            set(&mut self.values, x);
        }
        self.after_set(phase);
        Ok(())
    }

    // ----- stepping --------------------------------------------------------------------------

    /// fmi2DoStep/fmi3DoStep from `current` (which must be the instance's time within
    /// [`time_tolerance`]) by `h`, not beyond the stop time. A rejected step (bad inputs or
    /// step size) changes nothing; a failed one is [`Fail::Error`].
    pub fn do_step(&mut self, current: f64, h: f64) -> Outcome {
        if !(h > 0.0 && h.is_finite()) {
            return reject(format!(
                "communication step size {h} is invalid: it must be > 0 and finite"
            ));
        }
        let Some(sim) = self.simulation.as_mut() else {
            return reject("no simulation: initialization did not complete");
        };
        let t = sim.time();
        if !current.is_finite() || (current - t).abs() > time_tolerance(t, h) {
            return reject(format!(
                "currentCommunicationPoint {current} differs from the instance's time {t}"
            ));
        }
        if let Some(stop) = self.experiment.stop_time
            && current + h > stop + time_tolerance(stop, h)
        {
            return reject(format!(
                "step to {} goes beyond the stop time {stop}",
                current + h
            ));
        }
        self.fresh_outputs = OutputGroups::NONE;
        sim.align_time(current);
        match sim.do_step(&self.values.inputs, h) {
            Ok(()) => Ok(()),
            Err(StepError::Rejected(e)) => reject(format!("step from t = {t} rejected: {e}")),
            Err(StepError::Failed(e)) => Err(Fail::Error(format!(
                "step from t = {t} with h = {h} failed: {e}"
            ))),
        }
    }

    /// The time of the last completed communication point.
    pub fn time(&self) -> f64 {
        self.simulation
            .as_ref()
            .map_or(self.experiment.start_time, Simulation::time)
    }

    // ----- directional derivatives -----------------------------------------------------------

    /// J = ∂(unknown outputs)/∂(known inputs) at the current time, one row per unknown. The
    /// force outputs use the bearing's tangent stiffness; other outputs with a direct dependency
    /// (ModelStructure) use a central difference of the outputs; outputs without one have zero
    /// partials. BearingElement only (RollingBearing declares no derivatives).
    pub fn jacobian(
        &mut self,
        phase: Phase,
        unknowns: &[u32],
        knowns: &[u32],
    ) -> Result<Vec<Vec<f64>>, Fail> {
        if self.kind != ModelKind::BearingElement {
            return reject(format!(
                "{} provides no directional derivatives (providesDirectionalDerivative=\"false\")",
                self.kind.identifier()
            ));
        }
        let of_causality = |vr: u32, role: &str, causality: Causality, what: &str| {
            let v = self.variable(vr, "Real", Variable::is_real)?;
            if v.causality == causality {
                Ok(v)
            } else {
                reject(format!("{role} {} is not {what}", v.name))
            }
        };
        let unknown_vars = unknowns
            .iter()
            .map(|&vr| of_causality(vr, "unknown", Causality::Output, "an output"))
            .collect::<Result<Vec<_>, _>>()?;
        let known_vars = knowns
            .iter()
            .map(|&vr| of_causality(vr, "known", Causality::Input, "an input"))
            .collect::<Result<Vec<_>, _>>()?;
        let inputs = self.values.inputs;
        self.ensure_simulation(phase)?;
        let Some(sim) = self.simulation.as_ref() else {
            return reject("no simulation");
        };
        sim.check_feedthrough(&inputs)
            .map_err(|e| Fail::Reject(format!("the derivatives cannot be evaluated: {e}")))?;
        let stiffness = sim.journal_stiffness(&inputs);
        Ok(unknown_vars
            .iter()
            .map(|u| {
                known_vars
                    .iter()
                    .map(|k| partial(self.kind, sim, &self.values, &stiffness, u, k))
                    .collect()
            })
            .collect())
    }

    // ----- FMU states ------------------------------------------------------------------------

    /// What an FMU state holds besides the state machine's state.
    pub fn parts(&self) -> (Values, Experiment, Option<Simulation>) {
        (
            self.values.clone(),
            self.experiment,
            self.simulation.clone(),
        )
    }

    /// Sets the instance to the parts of an FMU state ([`Core::parts`]); every output is then
    /// recomputed when read.
    pub fn restore(&mut self, values: &Values, experiment: Experiment, sim: &Option<Simulation>) {
        self.values = values.clone();
        self.experiment = experiment;
        self.simulation = sim.clone();
        self.fresh_outputs = OutputGroups::NONE;
    }
}

/// The variable of `kind` with value reference `vr`.
fn lookup(kind: ModelKind, vr: u32) -> Option<&'static Variable> {
    variables::by_value_reference(kind, vr)
}

fn causality_name(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "a parameter",
        Causality::CalculatedParameter => "a calculated parameter",
        Causality::Input => "an input",
        Causality::Output => "an output",
    }
}

/// ∂u/∂k for an output u and an input k of `kind` at the current simulation state.
fn partial(
    kind: ModelKind,
    sim: &Simulation,
    values: &Values,
    stiffness: &[[f64; 2]; 2],
    u: &Variable,
    k: &Variable,
) -> f64 {
    // rows: journal.fx, journal.fy; columns: journal.x, journal.y (contact.f = -journal.f)
    let row = match u.name {
        "journal.fx" => Some((0, 1.0)),
        "journal.fy" => Some((1, 1.0)),
        "contact.fx" => Some((0, -1.0)),
        "contact.fy" => Some((1, -1.0)),
        _ => None,
    };
    let col = match k.name {
        "journal.x" => Some(0),
        "journal.y" => Some(1),
        _ => None,
    };
    if let (Some((r, sign)), Some(c)) = (row, col) {
        return sign * stiffness[r][c];
    }
    if row.is_some() || !variables::direct_dependencies(kind, u).contains(&k.name) {
        return 0.0;
    }
    central_difference(sim, values, u, k)
}

/// Central difference of output `u` with respect to input `k`, the outputs being a pure function
/// of the inputs at a fixed simulation state.
fn central_difference(sim: &Simulation, values: &Values, u: &Variable, k: &Variable) -> f64 {
    let (
        Access::Real { get: get_u, .. },
        Access::Real {
            get: get_k,
            set: Some(set_k),
        },
    ) = (u.access, k.access)
    else {
        return 0.0;
    };
    let x = get_k(values);
    // displacements live on the micrometre scale of ball deflections
    let scale = if k.unit == Some("m") { 1e-6 } else { 1.0 };
    let d = 1e-6 * x.abs().max(scale);
    let eval = |xk: f64| {
        let mut v = values.clone();
        set_k(&mut v, xk);
        v.outputs = sim.outputs(&v.inputs);
        get_u(&v)
    };
    (eval(x + d) - eval(x - d)) / (2.0 * d)
}
