//! The in-process FMI 2.0 host of the fuzz targets: instances created through the library's own
//! `fmi2Instantiate` with a callback table whose logger records every message. The host itself
//! is crates/fmi-test-host, shared with the integration tests; this module adds the fuzz input
//! decoding of fmu_state_deserialize.

use bearing_fmu::fmi2::types::*;
use bearing_fmu::model::ModelKind;
pub use fmi_test_host::{Api, Callbacks, Log, Message, fix_state_checksum, guid, vr};
use std::ffi::CStr;
use std::sync::OnceLock;

/// The library's fmi2 functions, called in-process (the same the cdylib exports).
pub fn api() -> &'static Api {
    static API: OnceLock<Api> = OnceLock::new();
    API.get_or_init(Api::in_process)
}

/// A Co-Simulation instance of `kind`; NULL only if the FMU refuses (never for valid arguments).
pub fn instantiate(
    kind: ModelKind,
    name: &CStr,
    cb: &Callbacks,
    logging_on: bool,
) -> fmi2Component {
    api().instantiate(kind, name, cb, logging_on)
}

/// The serialized bytes of the instance's current state, or None if the FMU refuses.
pub fn serialized_state(c: fmi2Component) -> Option<Vec<u8>> {
    api().serialized_state(c)
}

/// The time of the last completed communication point, if the instance's state allows asking.
pub fn last_time(c: fmi2Component) -> Option<f64> {
    api().last_time(c)
}

/// An fmu_state_deserialize input: a mode byte, then the serialized state. Bit 0 of the mode:
/// re-seal the header ([`fix_state_checksum`]); bit 1: the instance is a BearingElement (else a
/// RollingBearing). Returns the model, the bytes to deserialize and whether they were re-sealed.
pub fn state_input(data: &[u8]) -> Option<(ModelKind, Vec<u8>, bool)> {
    let (&mode, bytes) = data.split_first()?;
    let mut bytes = bytes.to_vec();
    let resealed = mode & 1 != 0;
    if resealed {
        fix_state_checksum(&mut bytes);
    }
    let kind = if mode & 2 == 0 {
        ModelKind::RollingBearing
    } else {
        ModelKind::BearingElement
    };
    Some((kind, bytes, resealed))
}
