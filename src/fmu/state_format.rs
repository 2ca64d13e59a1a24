//! FMU state snapshots (fmi2GetFMUstate, fmi3GetFMUState & co.) and their serialized form,
//! one format for both standards.
//!
//! A snapshot is everything an instance needs to continue exactly where it was: the state
//! machine's state, every parameter and input, the experiment set up, and the simulation (the
//! integrator's state, step size, angles and random generators). Restoring one and stepping again
//! reproduces the original run bit for bit.
//!
//! Serialized layout (little-endian), self-checking so that a garbled or truncated buffer is
//! rejected, never misread:
//!
//! | bytes  | content |
//! |--------|---------|
//! | 0..8   | magic `b"BRGFMUST"` |
//! | 8..10  | format version (`u16`, [`FORMAT_VERSION`]) |
//! | 10..12 | model (`u16`: 1 RollingBearing, 2 BearingElement) |
//! | 12..16 | reserved, zero |
//! | 16..24 | payload length in bytes (`u64`) |
//! | 24..32 | FNV-1a 64 checksum of bytes 0..24 and of the payload |
//! | 32..   | payload: postcard encoding of the package version and the [`Snapshot`] |

use crate::model::variables::{self, Access, Causality};
use crate::model::{ModelKind, Simulation, Values};
use serde::{Deserialize, Serialize};

/// The first eight bytes of every serialized FMU state.
pub const MAGIC: [u8; 8] = *b"BRGFMUST";
/// 2: the balls are stored in quads of four (was: pairs), so a version-1 payload would decode
/// into the wrong fields; it is refused instead. 3: the simulation counts its time from an
/// epoch (its start time), stored after the communication time. 4: BearingElement's integrator
/// carries the journal's impulse (ten components, was eight) and the simulation the last step's
/// mean journal force. 5: the parameters hold the rig around the bearing (`rig.*`) and the
/// simulation its running state (modes, background, spin-axis walk, speed factor), and the
/// rig's integrator may carry the contact force's impulse. 6: the parameters hold three more
/// spalls (`fault2.*` … `fault4.*`) and the waviness (`waviness.*`), the simulation a list of
/// spalls (was: at most one), the waviness, and which spall each windowed ball is over. 7: the
/// parameters hold the electric drive's tones (`rig.drive.*`), the bearing type and the roller
/// length (`bearing.type`, `bearing.roller_length`), and the rig its clock and tones. 8: the
/// parameters hold the rows (`bearing.rows`, `bearing.row_stagger`, `fault.row` …
/// `fault4.row`), the ball set and the slip their row layout, each spall its row; the machine's
/// mount (`rig.mount.*`) and the rig a fifth oscillator for it; `solver.method`, and the
/// integrator tagged with its method (Dormand–Prince or the exponential one, which carries its
/// linear part). 9: the parameters hold the acquisition's anti-alias filter
/// (`sensor.antialias_hz`, `sensor.antialias_order`) and the simulation its sections and state;
/// the parameters hold `solver.keep_angles`, the simulation whether it keeps the angles across
/// a new input.
pub const FORMAT_VERSION: u16 = 9;
/// The bytes before the payload (see the layout above).
pub const HEADER_LEN: usize = 32;

/// The state machine's state as a snapshot records it: the states of FMI 2's Co-Simulation
/// machine, which the format was written for; each standard maps its own machine onto them
/// (`fmi2::machine`, `fmi3::machine`: FMI 3's Step Mode is recorded as StepComplete). The
/// variants' order is the encoding (postcard writes the index), so it never changes without a
/// new [`FORMAT_VERSION`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum RecordedState {
    /// No instance (no snapshot can hold it).
    StartAndEnd,
    /// Instantiated: every parameter may be set.
    Instantiated,
    /// Initialization Mode.
    InitializationMode,
    /// Between communication steps (FMI 3: Step Mode).
    StepComplete,
    /// An asynchronous step running (no snapshot can hold it).
    StepInProgress,
    /// A step returned Discard.
    StepFailed,
    /// An asynchronous step cancelled.
    StepCanceled,
    /// Terminated.
    Terminated,
    /// Error: reset, restore a state or free the instance.
    Error,
    /// Fatal (no snapshot can hold it).
    Fatal,
}

impl RecordedState {
    /// Whether a snapshot can hold this state: fmi2GetFMUstate and fmi3GetFMUState are refused
    /// in StartAndEnd, StepInProgress and Fatal (no instance, a step running, only freeing
    /// left), so no genuine state holds them.
    pub fn can_be_recorded(self) -> bool {
        !matches!(
            self,
            RecordedState::StartAndEnd | RecordedState::StepInProgress | RecordedState::Fatal
        )
    }
}

/// What fmi2SetupExperiment set.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Experiment {
    /// The host's relative tolerance, if it defined one (it can only tighten `solver.rel_tol`).
    pub tolerance: Option<f64>,
    /// startTime (s): where the simulation starts, in static equilibrium.
    pub start_time: f64,
    /// stopTime (s), if defined: no step may end beyond it.
    pub stop_time: Option<f64>,
}

impl Default for Experiment {
    fn default() -> Self {
        Experiment {
            tolerance: None,
            start_time: 0.0,
            stop_time: None,
        }
    }
}

/// One FMU state.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Snapshot {
    /// The state machine's state when the snapshot was taken (restored with it).
    pub machine: RecordedState,
    /// Every parameter, input and last output.
    pub values: Values,
    /// The experiment set up.
    pub experiment: Experiment,
    /// The simulation, if there was one: always from the end of initialization on; in
    /// Initialization Mode the one built on demand for reading outputs, if any.
    pub simulation: Option<Simulation>,
}

#[derive(Serialize, Deserialize)]
struct Payload {
    package_version: String,
    snapshot: Snapshot,
}

fn model_code(kind: ModelKind) -> u16 {
    match kind {
        ModelKind::RollingBearing => 1,
        ModelKind::BearingElement => 2,
    }
}

/// FNV-1a 64 over the concatenation of `parts`: the checksum of the serialized layout (public so
/// that the fuzz targets can re-seal a mutated payload and reach the payload decoder).
pub fn fnv1a64(parts: &[&[u8]]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for part in parts {
        for &b in *part {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    h
}

/// The serialized form of a snapshot of a `kind` instance.
pub fn serialize(kind: ModelKind, snapshot: &Snapshot) -> Result<Vec<u8>, String> {
    let payload = Payload {
        package_version: env!("CARGO_PKG_VERSION").to_string(),
        snapshot: snapshot.clone(),
    };
    let body =
        postcard::to_allocvec(&payload).map_err(|e| format!("cannot encode the FMU state: {e}"))?;
    let mut out = Vec::with_capacity(HEADER_LEN + body.len());
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&model_code(kind).to_le_bytes());
    out.extend_from_slice(&[0u8; 4]);
    out.extend_from_slice(&(body.len() as u64).to_le_bytes());
    let sum = fnv1a64(&[&out[..24], &body]);
    out.extend_from_slice(&sum.to_le_bytes());
    out.extend_from_slice(&body);
    Ok(out)
}

/// Why serialized bytes are not an FMU state this instance can take; one `Display` words it
/// for the FMI logger.
#[derive(Debug, Clone, PartialEq)]
pub enum StateError {
    /// Fewer bytes than the header.
    TooShort {
        /// The bytes given.
        len: usize,
    },
    /// The first 8 bytes are not bearing-fmu's magic.
    WrongMagic,
    /// Another format version.
    FormatVersion {
        /// The version in the header.
        found: u16,
    },
    /// A state of the other model.
    OtherModel {
        /// The model code in the header.
        code: u16,
        /// This instance's model.
        kind: ModelKind,
    },
    /// Fewer payload bytes than the header says.
    Truncated {
        /// The payload length in the header.
        claimed: u64,
        /// The payload bytes given.
        available: u64,
    },
    /// Non-zero bytes after the payload.
    TrailingBytes,
    /// The checksum does not match the bytes.
    Checksum,
    /// The payload does not decode (postcard's reason).
    Decode(String),
    /// Written by another version of bearing-fmu.
    PackageVersion {
        /// The version that wrote it.
        found: String,
    },
    /// A machine state no FMU state can have (fmi2GetFMUstate is refused there).
    MachineState(RecordedState),
    /// It holds a simulation of the other model.
    SimulationOfOtherModel,
    /// It decodes but breaks an invariant every state an instance takes satisfies: which.
    Inconsistent(String),
}

impl std::fmt::Display for StateError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StateError::TooShort { len } => write!(
                f,
                "serialized FMU state too short: {len} bytes, the header alone has {HEADER_LEN}"
            ),
            StateError::WrongMagic => {
                f.write_str("not a serialized bearing-fmu FMU state (wrong magic bytes)")
            }
            StateError::FormatVersion { found } => write!(
                f,
                "serialized FMU state has format version {found}, this FMU reads {FORMAT_VERSION}"
            ),
            StateError::OtherModel { code, kind } => write!(
                f,
                "serialized FMU state belongs to another model (code {code}), this instance is {}",
                kind.identifier()
            ),
            StateError::Truncated { claimed, available } => write!(
                f,
                "serialized FMU state is truncated: header says {claimed} payload bytes, {available} given"
            ),
            StateError::TrailingBytes => {
                f.write_str("serialized FMU state has unexpected bytes after its payload")
            }
            StateError::Checksum => {
                f.write_str("serialized FMU state is corrupted (checksum mismatch)")
            }
            StateError::Decode(e) => write!(f, "serialized FMU state cannot be decoded: {e}"),
            StateError::PackageVersion { found } => write!(
                f,
                "serialized FMU state was written by bearing-fmu {found}, this is {}",
                env!("CARGO_PKG_VERSION")
            ),
            StateError::MachineState(m) => write!(
                f,
                "serialized FMU state holds the machine state {m:?}, which no FMU state can have"
            ),
            StateError::SimulationOfOtherModel => {
                f.write_str("serialized FMU state holds a simulation of another model")
            }
            StateError::Inconsistent(why) => {
                write!(f, "serialized FMU state is inconsistent: {why}")
            }
        }
    }
}

impl std::error::Error for StateError {}

/// [`decode`] with the error as its text (what the FMI layer logs).
pub fn deserialize(kind: ModelKind, bytes: &[u8]) -> Result<Snapshot, String> {
    decode(kind, bytes).map_err(|e| e.to_string())
}

/// Reads a serialized snapshot for an instance of `kind`; every inconsistency is an error that
/// says what is wrong.
pub fn decode(kind: ModelKind, bytes: &[u8]) -> Result<Snapshot, StateError> {
    if bytes.len() < HEADER_LEN {
        return Err(StateError::TooShort { len: bytes.len() });
    }
    if bytes[..8] != MAGIC {
        return Err(StateError::WrongMagic);
    }
    let field = |a: usize, b: usize| -> &[u8] { &bytes[a..b] };
    let version = u16::from_le_bytes([bytes[8], bytes[9]]);
    if version != FORMAT_VERSION {
        return Err(StateError::FormatVersion { found: version });
    }
    let model = u16::from_le_bytes([bytes[10], bytes[11]]);
    if model != model_code(kind) {
        return Err(StateError::OtherModel { code: model, kind });
    }
    let mut len8 = [0u8; 8];
    len8.copy_from_slice(field(16, 24));
    let len = u64::from_le_bytes(len8);
    let available = (bytes.len() - HEADER_LEN) as u64;
    if len > available {
        return Err(StateError::Truncated {
            claimed: len,
            available,
        });
    }
    // a host may hand a larger buffer than fmi2SerializedFMUstateSize: only zero padding is allowed
    let (body, padding) = bytes[HEADER_LEN..].split_at(len as usize);
    if padding.iter().any(|&b| b != 0) {
        return Err(StateError::TrailingBytes);
    }
    let mut sum8 = [0u8; 8];
    sum8.copy_from_slice(field(24, 32));
    if u64::from_le_bytes(sum8) != fnv1a64(&[field(0, 24), body]) {
        return Err(StateError::Checksum);
    }
    let payload: Payload =
        postcard::from_bytes(body).map_err(|e| StateError::Decode(e.to_string()))?;
    if payload.package_version != env!("CARGO_PKG_VERSION") {
        return Err(StateError::PackageVersion {
            found: payload.package_version,
        });
    }
    // fmi2GetFMUstate cannot be called in StartAndEnd, StepInProgress or Fatal, so no FMU state
    // holds them; a forged one would leave the instance where nearly every call is refused
    // (found by fuzzing).
    if !payload.snapshot.machine.can_be_recorded() {
        return Err(StateError::MachineState(payload.snapshot.machine));
    }
    if let Some(sim) = &payload.snapshot.simulation
        && sim.kind() != kind
    {
        return Err(StateError::SimulationOfOtherModel);
    }
    check_invariants(kind, &payload.snapshot).map_err(StateError::Inconsistent)?;
    Ok(payload.snapshot)
}

/// What every snapshot an instance can take satisfies, checked on a decoded one: the checksum
/// only says the bytes are the ones written, and a host can re-seal forged ones (one made
/// fmi2GetReal panic, one made fmi2DoStep loop). Values as fmi2SetReal/fmi2SetInteger accept
/// them, an experiment as fmi2SetupExperiment does, a simulation wherever the machine state
/// needs one, and the simulation consistent with its parameters (see
/// `Simulation::check_restored`; a state taken in the Error state may hold the non-finite
/// numbers that made the step fail).
fn check_invariants(kind: ModelKind, snapshot: &Snapshot) -> Result<(), String> {
    for var in variables::model_variables(kind) {
        if !matches!(var.causality, Causality::Parameter | Causality::Input) {
            continue;
        }
        match var.access {
            Access::Real { get, .. } => {
                let x = get(&snapshot.values);
                if !x.is_finite() {
                    return Err(format!("{} = {x} is not finite", var.name));
                }
            }
            Access::Integer { get, .. } => {
                let x = get(&snapshot.values);
                if let Some(e) = var.enum_type
                    && !e.items.iter().any(|item| item.0 == x)
                {
                    return Err(format!("{} = {x} is not a {} value", var.name, e.name));
                }
            }
        }
    }
    let ex = &snapshot.experiment;
    let tolerance_ok = ex.tolerance.is_none_or(|t| t > 0.0 && t < 1.0);
    let stop_ok = ex.stop_time.is_none_or(|t| t >= ex.start_time);
    if !(tolerance_ok && ex.start_time.is_finite() && stop_ok) {
        return Err(format!("the experiment {ex:?} is invalid"));
    }
    let needs_simulation = matches!(
        snapshot.machine,
        RecordedState::StepComplete
            | RecordedState::StepFailed
            | RecordedState::StepCanceled
            | RecordedState::Terminated
    );
    match &snapshot.simulation {
        None if needs_simulation => Err(format!(
            "the machine state {:?} needs a simulation and there is none",
            snapshot.machine
        )),
        None => Ok(()),
        Some(_) if snapshot.machine == RecordedState::Instantiated => {
            Err("an instantiated instance holds no simulation".into())
        }
        Some(sim) => sim.check_restored(
            &snapshot.values.params,
            ex.tolerance,
            ex.start_time,
            snapshot.machine != RecordedState::Error,
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Inputs, Params};

    fn snapshot() -> Snapshot {
        let values = Values::default();
        let sim = Simulation::new(
            ModelKind::RollingBearing,
            &Params::default(),
            &Inputs::default(),
            0.0,
            None,
        )
        .expect("default parameters are valid");
        Snapshot {
            machine: RecordedState::StepComplete,
            values,
            experiment: Experiment::default(),
            simulation: Some(sim),
        }
    }

    #[test]
    fn round_trip() {
        let s = snapshot();
        let bytes = serialize(ModelKind::RollingBearing, &s).unwrap();
        let back = deserialize(ModelKind::RollingBearing, &bytes).unwrap();
        assert_eq!(back.values, s.values);
        assert_eq!(back.machine, s.machine);
        assert_eq!(serialize(ModelKind::RollingBearing, &back).unwrap(), bytes);
    }

    #[test]
    fn every_truncation_and_every_flipped_byte_is_rejected() {
        let bytes = serialize(ModelKind::RollingBearing, &snapshot()).unwrap();
        for n in 0..bytes.len() {
            let e = decode(ModelKind::RollingBearing, &bytes[..n]).unwrap_err();
            let expected = if n < HEADER_LEN {
                StateError::TooShort { len: n }
            } else {
                StateError::Truncated {
                    claimed: (bytes.len() - HEADER_LEN) as u64,
                    available: (n - HEADER_LEN) as u64,
                }
            };
            assert_eq!(e, expected, "truncated to {n}");
        }
        for i in 0..bytes.len() {
            let mut b = bytes.clone();
            b[i] ^= 0x5a;
            let e = decode(ModelKind::RollingBearing, &b).unwrap_err();
            // the magic, the version, the model and the length are checked before the sum
            let expected = match i {
                0..8 => StateError::WrongMagic,
                8..10 => StateError::FormatVersion {
                    found: FORMAT_VERSION ^ if i == 8 { 0x5a } else { 0x5a00 },
                },
                10..12 | 16..24 => continue,
                _ => StateError::Checksum,
            };
            assert_eq!(e, expected, "byte {i} flipped");
        }
        let mut padded = bytes.clone();
        padded.extend_from_slice(&[0, 0, 0]);
        assert!(
            decode(ModelKind::RollingBearing, &padded).is_ok(),
            "zero padding is allowed"
        );
        padded.push(1);
        assert_eq!(
            decode(ModelKind::RollingBearing, &padded).unwrap_err(),
            StateError::TrailingBytes,
            "non-zero padding"
        );
    }

    #[test]
    fn machine_states_no_snapshot_can_have_are_rejected() {
        for machine in [
            RecordedState::StartAndEnd,
            RecordedState::StepInProgress,
            RecordedState::Fatal,
        ] {
            let s = Snapshot {
                machine,
                ..snapshot()
            };
            let bytes = serialize(ModelKind::RollingBearing, &s).unwrap();
            let e = decode(ModelKind::RollingBearing, &bytes).unwrap_err();
            assert_eq!(e, StateError::MachineState(machine));
        }
    }

    #[test]
    fn states_of_earlier_formats_are_refused_by_their_version() {
        // Format 5 held one spall and no waviness; format 6's parameters end before the drive's
        // tones, bearing.type and bearing.roller_length; format 7's before the rows and the mount, format 8's before the
        // anti-alias filter. Their
        // payloads would decode into the wrong fields, so the header's version turns them away
        // before the payload is read.
        for old in [5u16, 6, 7, 8] {
            let mut bytes = serialize(ModelKind::RollingBearing, &snapshot()).unwrap();
            bytes[8..10].copy_from_slice(&old.to_le_bytes());
            assert_eq!(
                decode(ModelKind::RollingBearing, &bytes).unwrap_err(),
                StateError::FormatVersion { found: old }
            );
        }
    }

    #[test]
    fn a_roller_bearing_state_keeps_its_type_and_continues_bit_for_bit() {
        let p = Params {
            bearing_type: 2,
            roller_length_m: 7.7e-3,
            n_balls: 13,
            ball_diameter_m: 7.5e-3,
            pitch_diameter_m: 39.0e-3,
            fault_location: 1,
            fault_width_m: 0.5e-3,
            ..Params::default()
        };
        let restored = continues_bit_for_bit_after_a_round_trip(&p, 1000);
        assert_eq!(restored, p);
    }

    #[test]
    fn a_state_with_several_spalls_and_waviness_continues_bit_for_bit() {
        let mut p = Params {
            fault_location: 1,
            ..Params::default()
        };
        p.more_faults[0].location = 2;
        p.more_faults[1].location = 3;
        p.more_faults[1].ball = 4;
        p.waviness.outer.order = 13;
        p.waviness.outer.amplitude_m = 0.2e-6;
        p.waviness.ball.order = 2;
        p.waviness.ball.amplitude_m = 0.1e-6;
        p.waviness.ball.phase_step_rad = 2.4;
        continues_bit_for_bit_after_a_round_trip(&p, 2000);
    }

    #[test]
    fn a_double_row_state_with_a_spall_on_row_2_continues_bit_for_bit() {
        // staggered rows, an outer spall on row 2 and a ball spall on row 1, with slip: every
        // part of the state the rows enter (the ball set, the redraw schedule, the spalls' rows)
        let mut p = Params {
            rows: 2,
            row_stagger: 0.5,
            fault_location: 1,
            ..Params::default()
        };
        p.fault_rows[0] = 2;
        p.more_faults[0].location = 3;
        p.more_faults[0].ball = 5;
        let restored = continues_bit_for_bit_after_a_round_trip(&p, 2000);
        assert_eq!(restored, p);
    }

    #[test]
    fn a_state_with_the_anti_alias_filter_continues_bit_for_bit() {
        // the sections' state carries the last samples: a restored filter that lost it would
        // differ at once (noise makes every sample new)
        let mut p = Params {
            fault_location: 1,
            noise_rms_m_per_s2: 0.5,
            ..Params::default()
        };
        p.rig.antialias_hz = 20_000.0;
        p.rig.antialias_order = 5;
        let restored = continues_bit_for_bit_after_a_round_trip(&p, 1000);
        assert_eq!(restored, p);
    }

    /// Runs 200 steps with `p`, serializes and restores the state, and checks that the two
    /// simulations give the same sensor bits for `steps` more; returns the restored parameters.
    fn continues_bit_for_bit_after_a_round_trip(p: &Params, steps: usize) -> Params {
        let inputs = Inputs::default();
        let mut sim = Simulation::new(ModelKind::RollingBearing, p, &inputs, 0.0, None).unwrap();
        for _ in 0..200 {
            sim.do_step(&inputs, 1.0 / 51200.0).unwrap();
        }
        let s = Snapshot {
            machine: RecordedState::StepComplete,
            values: Values {
                params: p.clone(),
                ..Values::default()
            },
            experiment: Experiment::default(),
            simulation: Some(sim),
        };
        let bytes = serialize(ModelKind::RollingBearing, &s).unwrap();
        let back = deserialize(ModelKind::RollingBearing, &bytes).unwrap();
        let (mut a, mut b) = (s.simulation.unwrap(), back.simulation.unwrap());
        for _ in 0..steps {
            a.do_step(&inputs, 1.0 / 51200.0).unwrap();
            b.do_step(&inputs, 1.0 / 51200.0).unwrap();
            let (oa, ob) = (a.outputs(&inputs), b.outputs(&inputs));
            assert_eq!(oa.sensor_ay.to_bits(), ob.sensor_ay.to_bits());
        }
        back.values.params
    }

    #[test]
    fn another_model_is_rejected() {
        let bytes = serialize(ModelKind::RollingBearing, &snapshot()).unwrap();
        let e = decode(ModelKind::BearingElement, &bytes).unwrap_err();
        assert_eq!(
            e,
            StateError::OtherModel {
                code: model_code(ModelKind::RollingBearing),
                kind: ModelKind::BearingElement
            }
        );
    }
}
