//! One FMI 3.0 instance: its state machine, logger and FMU states around the standard-neutral
//! [`Core`] that FMI 2 shares, and what FMI 3 adds over it: typed access (Float64, Int32, UInt64
//! for the structural parameter, Int64 for enumerations), the per-ball arrays, the independent
//! variable `time`, Configuration Mode and adjoint derivatives.

use super::logger::Logger;
use super::machine::{Function, ModelState};
use super::types::fmi3Status;
use super::variables::{Fmi3Type, TIME_VALUE_REFERENCE, Target, target};
use crate::fmu::core::{Core, Dialect, check_finite_sensitivity, reject};
pub use crate::fmu::core::{Fail, Outcome};
use crate::fmu::owned_states::OwnedStates;
use crate::fmu::state_format::{self, Snapshot};
use crate::model::ModelKind;

/// How FMI 3.0 names the functions the shared messages mention.
pub static FMI3: Dialect = Dialect {
    exit_initialization: "fmi3ExitInitializationMode",
};

/// One FMI 3.0 Co-Simulation instance, which fmi3InstantiateCoSimulation boxes and hands to
/// the host as its `fmi3Instance`.
pub struct Instance {
    /// The model the instantiation token named.
    pub kind: ModelKind,
    /// The instanceName.
    pub name: String,
    /// Where the instance's messages go.
    pub logger: Logger,
    /// The state machine's state; `ffi` checks it ([`Instance::check_state`]) and moves it
    /// to Error or Fatal when a call fails so.
    pub state: ModelState,
    core: Core,
    /// The FMU states this instance created and has not freed.
    pub fmu_states: OwnedStates,
}

/// One value reference resolved against the type of the call.
struct Resolved {
    vr: u32,
    target: Target,
}

impl Instance {
    /// A fresh instance in Instantiated, as fmi3InstantiateCoSimulation makes it.
    pub fn new(kind: ModelKind, name: &str, logger: Logger) -> Instance {
        Instance {
            kind,
            name: name.to_string(),
            logger,
            state: ModelState::Instantiated,
            core: Core::new(kind, &FMI3),
            fmu_states: OwnedStates::default(),
        }
    }

    /// The state-machine check made at every entry point.
    pub fn check_state(&self, f: Function) -> Outcome {
        if f.allowed_in(self.state) {
            Ok(())
        } else {
            reject(format!(
                "illegal call sequence: {} is not allowed in state {:?}",
                f.name(),
                self.state
            ))
        }
    }

    /// Logs `msg` as an informational message (category logEvents: shown with debug logging).
    pub fn log_info(&self, msg: &str) {
        self.logger.log(fmi3Status::fmi3OK, msg);
    }

    // ----- lifecycle -------------------------------------------------------------------------

    /// fmi3EnterConfigurationMode: the structural parameters `bearing.n_balls` and `bearing.rows`
    /// may be set.
    pub fn enter_configuration_mode(&mut self) -> Outcome {
        self.state = ModelState::ConfigurationMode;
        Ok(())
    }

    /// fmi3ExitConfigurationMode: back to Instantiated.
    pub fn exit_configuration_mode(&mut self) -> Outcome {
        self.state = ModelState::Instantiated;
        Ok(())
    }

    /// fmi3EnterInitializationMode with its experiment (FMI 3 has no fmi3SetupExperiment;
    /// checked as [`Core::setup_experiment`] does).
    pub fn enter_initialization_mode(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Outcome {
        self.core
            .setup_experiment(tolerance, start_time, stop_time)?;
        self.state = ModelState::InitializationMode;
        Ok(())
    }

    /// Ends initialization in Step Mode (the FMU has no Event Mode).
    pub fn exit_initialization_mode(&mut self) -> Outcome {
        let info = self.core.exit_initialization_mode()?;
        self.state = ModelState::StepMode;
        if let Some(info) = info {
            self.log_info(&info);
        }
        Ok(())
    }

    /// fmi3Terminate: enters Terminated (the outputs stay readable).
    pub fn terminate(&mut self) -> Outcome {
        self.state = ModelState::Terminated;
        Ok(())
    }

    /// fmi3Reset: back to the state after instantiation (defaults, no experiment).
    pub fn reset(&mut self) -> Outcome {
        self.core.reset();
        self.state = ModelState::Instantiated;
        self.log_info("reset to the state after fmi3InstantiateCoSimulation");
        Ok(())
    }

    // ----- values ----------------------------------------------------------------------------

    /// Resolves every value reference as a variable of type `ty` (all are checked before
    /// anything is read or written) and checks that `n_values` is the number of values they
    /// hold (arrays hold one per ball).
    fn resolve(&self, vrs: &[u32], ty: Fmi3Type, n_values: usize) -> Result<Vec<Resolved>, Fail> {
        let mut resolved = Vec::with_capacity(vrs.len());
        let mut count = 0;
        for &vr in vrs {
            let t = target(self.kind, vr).ok_or_else(|| {
                Fail::Reject(format!(
                    "no variable with value reference {vr} in {}",
                    self.kind.identifier()
                ))
            })?;
            if t.fmi3_type() != ty {
                return reject(format!(
                    "value reference {vr} is {}, a {} variable, not {}",
                    t.name(),
                    t.fmi3_type().name(),
                    ty.name()
                ));
            }
            count += match t {
                Target::Array(_) => self.core.ball_count(),
                _ => 1,
            };
            resolved.push(Resolved { vr, target: t });
        }
        if count != n_values {
            return reject(format!(
                "nValues is {n_values}, but the {} value references hold {count} values",
                vrs.len()
            ));
        }
        Ok(resolved)
    }

    /// fmi3GetFloat64: scalars, `time` and the per-ball arrays (one value per ball), in the
    /// order of `vrs`; `out` must hold exactly their values.
    pub fn get_float64(&mut self, vrs: &[u32], out: &mut [f64]) -> Outcome {
        let resolved = self.resolve(vrs, Fmi3Type::Float64, out.len())?;
        let phase = self.state.phase();
        let mut at = 0;
        for r in resolved {
            match r.target {
                Target::Time => {
                    out[at] = self.core.time();
                    at += 1;
                }
                Target::Scalar(_) => {
                    self.core.get_real(phase, &[r.vr], &mut out[at..at + 1])?;
                    at += 1;
                }
                Target::Array(a) => {
                    let values = self.core.ball_values(phase, a)?;
                    let n = values.len();
                    out[at..at + n].copy_from_slice(&values);
                    at += n;
                }
            }
        }
        Ok(())
    }

    /// Int32, Int64 (enumerations) and UInt64 (the structural parameter): the table's integers.
    pub fn get_integers<T>(
        &mut self,
        vrs: &[u32],
        ty: Fmi3Type,
        out: &mut [T],
        convert: fn(i32) -> T,
    ) -> Outcome {
        self.resolve(vrs, ty, out.len())?;
        let mut values = vec![0; vrs.len()];
        let phase = self.state.phase();
        self.core.get_integer(phase, vrs, &mut values)?;
        for (slot, x) in out.iter_mut().zip(values) {
            *slot = convert(x);
        }
        Ok(())
    }

    /// Types neither model has: any value reference is unknown (or of another type).
    pub fn no_variables_of_type(&self, vrs: &[u32], ty: &str) -> Outcome {
        let Some(&vr) = vrs.first() else {
            return Ok(());
        };
        match target(self.kind, vr) {
            Some(t) => reject(format!(
                "value reference {vr} is {}, a {} variable, not {ty}",
                t.name(),
                t.fmi3_type().name()
            )),
            None => reject(format!(
                "no {ty} variable with value reference {vr} in {}",
                self.kind.identifier()
            )),
        }
    }

    /// Only the structural parameter may be set in Configuration Mode, and only there.
    fn check_configuration(&self, resolved: &[Resolved]) -> Outcome {
        let configuring = self.state == ModelState::ConfigurationMode;
        for r in resolved {
            let structural =
                matches!(r.target, Target::Scalar(v) if super::variables::is_structural(v));
            if structural && !configuring {
                return reject(format!(
                    "{} is a structural parameter: it can only be set in Configuration Mode \
                     (fmi3EnterConfigurationMode after instantiation)",
                    r.target.name()
                ));
            }
            if configuring && !structural {
                return reject(format!(
                    "{} is not a structural parameter: only those can be set in Configuration Mode",
                    r.target.name()
                ));
            }
            if matches!(r.target, Target::Time | Target::Array(_)) {
                return reject(format!("{} cannot be set", r.target.name()));
            }
        }
        Ok(())
    }

    /// fmi3SetFloat64 of scalars (`time` and the arrays are outputs): as [`Core::set_real`].
    pub fn set_float64(&mut self, vrs: &[u32], vals: &[f64]) -> Outcome {
        let resolved = self.resolve(vrs, Fmi3Type::Float64, vals.len())?;
        self.check_configuration(&resolved)?;
        let phase = self.state.phase();
        self.core.set_real(phase, vrs, vals)
    }

    /// Int32, Int64 (enumerations) and UInt64 (the structural parameter), each value within
    /// the table's 32-bit integers.
    pub fn set_integers<T: Copy + std::fmt::Display>(
        &mut self,
        vrs: &[u32],
        ty: Fmi3Type,
        vals: &[T],
        convert: fn(T) -> Option<i32>,
    ) -> Outcome {
        let resolved = self.resolve(vrs, ty, vals.len())?;
        self.check_configuration(&resolved)?;
        let mut narrow = Vec::with_capacity(vals.len());
        for (r, &x) in resolved.iter().zip(vals) {
            match convert(x) {
                Some(v) if in_bounds(r.target, v) => narrow.push(v),
                _ => {
                    return reject(format!(
                        "{} = {x} is out of range: valid {}",
                        r.target.name(),
                        match r.target {
                            Target::Scalar(v) => v.valid_text(),
                            _ => String::new(),
                        }
                    ));
                }
            }
        }
        let phase = self.state.phase();
        self.core.set_integer(phase, vrs, &narrow)
    }

    // ----- stepping --------------------------------------------------------------------------

    /// fmi3DoStep ([`Core::do_step`]).
    pub fn do_step(&mut self, current: f64, h: f64) -> Outcome {
        self.core.do_step(current, h)
    }

    /// The time of the last completed communication point.
    pub fn time(&self) -> f64 {
        self.core.time()
    }

    // ----- derivatives -----------------------------------------------------------------------

    fn jacobian(&mut self, unknowns: &[u32], knowns: &[u32]) -> Result<Vec<Vec<f64>>, Fail> {
        for &vr in unknowns.iter().chain(knowns) {
            if vr == TIME_VALUE_REFERENCE {
                return reject("time is the independent variable, not an input or output");
            }
            if let Some(Target::Array(a)) = target(self.kind, vr) {
                return reject(format!(
                    "{} is an array: derivatives are provided for the scalar outputs",
                    a.name
                ));
            }
        }
        let phase = self.state.phase();
        self.core.jacobian(phase, unknowns, knowns)
    }

    /// fmi3GetDirectionalDerivative: sensitivity = J·seed.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> Outcome {
        check_lengths(seed.len(), knowns.len(), sensitivity.len(), unknowns.len())?;
        let j = self.jacobian(unknowns, knowns)?;
        for (slot, row) in sensitivity.iter_mut().zip(&j) {
            *slot = row.iter().zip(seed).fold(0.0, |sum, (d, s)| sum + d * s);
        }
        check_finite_sensitivity("sensitivity", sensitivity)
    }

    /// fmi3GetAdjointDerivative: sensitivity = seedᵀ·J.
    pub fn adjoint_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> Outcome {
        check_lengths(seed.len(), unknowns.len(), sensitivity.len(), knowns.len())?;
        let j = self.jacobian(unknowns, knowns)?;
        for (k, slot) in sensitivity.iter_mut().enumerate() {
            *slot = j
                .iter()
                .zip(seed)
                .fold(0.0, |sum, (row, s)| sum + row[k] * s);
        }
        check_finite_sensitivity("sensitivity", sensitivity)
    }

    /// The inputs `vr` depends on directly: one (element of vr, input) pair per dependency,
    /// elements numbered from 1 for arrays and 0 for scalars.
    pub fn dependencies(&self, vr: u32) -> Result<Vec<(usize, u32)>, Fail> {
        let t = target(self.kind, vr).ok_or_else(|| {
            Fail::Reject(format!(
                "no variable with value reference {vr} in {}",
                self.kind.identifier()
            ))
        })?;
        let inputs = super::variables::dependency_references(self.kind, t);
        Ok(match t {
            Target::Array(_) => (1..=self.core.ball_count())
                .flat_map(|e| inputs.iter().map(move |&i| (e, i)))
                .collect(),
            _ => inputs.into_iter().map(|i| (0, i)).collect(),
        })
    }

    // ----- FMU states ------------------------------------------------------------------------

    /// fmi3GetFMUState's content (the FMI 2 snapshot, the state stored as its FMI 2
    /// counterpart); refused in a state that has none.
    pub fn snapshot(&self) -> Result<Snapshot, Fail> {
        let machine = self.state.to_stored().ok_or_else(|| {
            Fail::Reject(format!(
                "an FMU state cannot hold the state {:?}",
                self.state
            ))
        })?;
        let (values, experiment, simulation) = self.core.parts();
        Ok(Snapshot {
            machine,
            values,
            experiment,
            simulation,
        })
    }

    /// fmi3SetFMUState: the instance as it was when `snapshot` was taken.
    pub fn restore(&mut self, snapshot: &Snapshot) -> Outcome {
        let state = ModelState::from_stored(snapshot.machine).ok_or_else(|| {
            Fail::Reject(format!(
                "the FMU state holds {:?}, which no FMI 3 state corresponds to",
                snapshot.machine
            ))
        })?;
        let (held, here) = (ball_count_of(snapshot), self.core.ball_count());
        if held != here {
            return reject(format!(
                "the FMU state holds {held} rolling elements (bearing.n_balls × bearing.rows), \
                 this instance has {here}: a state sets only an instance of the same structure \
                 (set the structural parameters in Configuration Mode first)"
            ));
        }
        self.state = state;
        self.core
            .restore(&snapshot.values, snapshot.experiment, &snapshot.simulation);
        Ok(())
    }

    /// fmi3SerializeFMUState's bytes (the layout both standards share, [`state_format`]).
    pub fn serialize(&self, snapshot: &Snapshot) -> Result<Vec<u8>, Fail> {
        state_format::serialize(self.kind, snapshot).map_err(Fail::Reject)
    }

    /// fmi3DeserializeFMUState: checks and decodes the bytes, refusing a state FMI 3 has no
    /// counterpart of.
    pub fn deserialize(&self, bytes: &[u8]) -> Result<Snapshot, Fail> {
        let snapshot = state_format::deserialize(self.kind, bytes).map_err(Fail::Reject)?;
        if ModelState::from_stored(snapshot.machine).is_none() {
            return reject(format!(
                "the FMU state holds {:?}, which no FMI 3 state corresponds to",
                snapshot.machine
            ));
        }
        Ok(snapshot)
    }
}

/// Is `v` within the bounds of the structural parameter `target` (`bearing.n_balls` >= 3,
/// `bearing.rows` 1 or 2)?
/// Checked when it is set, in Configuration Mode, so that the host hears of a bad count at
/// the call that gave it. Only the bounds: the condition on the diameters (the balls fit the
/// pitch circle) waits for fmi3ExitInitializationMode, since the diameters may be set after
/// fmi3ExitConfigurationMode.
fn in_bounds(target: Target, v: i32) -> bool {
    match target {
        Target::Scalar(var) if super::variables::is_structural(var) => {
            var.range.contains(f64::from(v))
        }
        _ => true,
    }
}

/// The rolling elements (`bearing.n_balls` × `bearing.rows`) a snapshot holds (the simulation's count once
/// there is one, as [`Core::ball_count`]).
fn ball_count_of(snapshot: &Snapshot) -> usize {
    match &snapshot.simulation {
        Some(sim) => sim.n_balls(),
        None => snapshot.values.params.rolling_elements(),
    }
}

/// The seed has one value per seeded variable and the sensitivity one per computed one.
fn check_lengths(n_seed: usize, seeded: usize, n_sensitivity: usize, computed: usize) -> Outcome {
    if n_seed != seeded || n_sensitivity != computed {
        return reject(format!(
            "nSeed = {n_seed} and nSensitivity = {n_sensitivity}, expected {seeded} and {computed} \
             (one value per scalar variable)"
        ));
    }
    Ok(())
}
