//! An in-process FMI 2.0 host: instances created through the exported `fmi2Instantiate` with a
//! real callback table whose logger records every message.

#![allow(clippy::missing_safety_doc)]

use bearing_fmu::fmi2::ffi::*;
use bearing_fmu::fmi2::types::*;
use bearing_fmu::model::ModelKind;
use std::cell::RefCell;
use std::ffi::{CStr, CString, c_char, c_void};
use std::ptr::null_mut;

/// One logged message.
#[derive(Debug, Clone)]
pub struct Message {
    pub status: fmi2Status,
    pub category: String,
    pub text: String,
}

pub type Log = RefCell<Vec<Message>>;

/// The logger handed to the FMU. The FMI type is variadic; the FMU calls it with exactly the five
/// fixed arguments, which on the C ABI reaches a non-variadic function of these five parameters
/// (as in tests/suite/fmu_host.rs).
unsafe extern "C" fn capture(
    env: *mut c_void,
    _name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
) {
    let text = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    // SAFETY: `env` is the `Log` of the `Callbacks` this instance was created with, which
    // outlives the instance.
    let log = unsafe { &*(env as *const Log) };
    log.borrow_mut().push(Message {
        status,
        category: text(category),
        text: text(message),
    });
}

/// A callback table with its recording logger. Must outlive every instance created with it.
pub struct Callbacks {
    pub log: Box<Log>,
    table: Box<fmi2CallbackFunctions>,
}

impl Default for Callbacks {
    fn default() -> Self {
        Self::new()
    }
}

impl Callbacks {
    pub fn new() -> Callbacks {
        let log: Box<Log> = Box::new(RefCell::new(Vec::new()));
        let table = Box::new(fmi2CallbackFunctions {
            // SAFETY: see `capture`.
            logger: Some(unsafe {
                std::mem::transmute::<*const (), fmi2CallbackLogger>(capture as *const ())
            }),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: (&*log as *const Log) as *mut c_void,
        });
        Callbacks { log, table }
    }

    pub fn table(&self) -> *const fmi2CallbackFunctions {
        &*self.table
    }

    /// Number of messages logged so far.
    pub fn count(&self) -> usize {
        self.log.borrow().len()
    }

    /// Whether a message of `status` was logged after the first `since` messages.
    pub fn logged_since(&self, since: usize, status: fmi2Status) -> bool {
        self.log.borrow()[since..]
            .iter()
            .any(|m| m.status == status)
    }

    pub fn last_text(&self) -> String {
        self.log
            .borrow()
            .last()
            .map(|m| m.text.clone())
            .unwrap_or_default()
    }

    /// Forgets the messages (keeps memory bounded over long call sequences).
    pub fn clear(&self) {
        self.log.borrow_mut().clear();
    }
}

pub fn guid(kind: ModelKind) -> CString {
    CString::new(kind.guid()).expect("GUIDs have no NUL")
}

/// A Co-Simulation instance of `kind`; NULL only if the FMU refuses (never for valid arguments).
pub fn instantiate(
    kind: ModelKind,
    name: &CStr,
    cb: &Callbacks,
    logging_on: bool,
) -> fmi2Component {
    let guid = guid(kind);
    unsafe {
        fmi2Instantiate(
            name.as_ptr(),
            fmi2Type::fmi2CoSimulation,
            guid.as_ptr(),
            c"file:///nowhere".as_ptr(),
            cb.table(),
            fmi2False,
            logging_on as fmi2Boolean,
        )
    }
}

/// The serialized bytes of the instance's current state, or None if the FMU refuses.
// `c` goes only to fmi2 functions, which look it up among the live instances and never
// dereference a pointer that is not one (so any value is safe here).
#[allow(clippy::not_unsafe_ptr_arg_deref)]
pub fn serialized_state(c: fmi2Component) -> Option<Vec<u8>> {
    unsafe {
        let mut s: fmi2FMUstate = null_mut();
        if fmi2GetFMUstate(c, &mut s) != fmi2Status::fmi2OK {
            return None;
        }
        let mut n = 0usize;
        let mut buf = Vec::new();
        let ok = fmi2SerializedFMUstateSize(c, s, &mut n) == fmi2Status::fmi2OK && {
            buf.resize(n, 0u8);
            fmi2SerializeFMUstate(c, s, buf.as_mut_ptr().cast(), n) == fmi2Status::fmi2OK
        };
        fmi2FreeFMUstate(c, &mut s);
        ok.then_some(buf)
    }
}

/// The time of the last completed communication point (fmi2LastSuccessfulTime), if the
/// instance's state allows asking. (`c`: as for [`serialized_state`].)
#[allow(clippy::not_unsafe_ptr_arg_deref)]
pub fn last_time(c: fmi2Component) -> Option<f64> {
    let mut t = 0.0;
    let st = unsafe { fmi2GetRealStatus(c, fmi2StatusKind::fmi2LastSuccessfulTime, &mut t) };
    (st == fmi2Status::fmi2OK).then_some(t)
}

/// The value reference of variable `name` of `kind`.
pub fn vr(kind: ModelKind, name: &str) -> fmi2ValueReference {
    bearing_fmu::model::variables::by_name(kind, name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference
}

/// The serialized header fields that cover the payload: bytes 16..24 hold its length, 24..32 the
/// FNV-1a 64 checksum of bytes 0..24 and the payload (src/fmi2/state.rs). Rewrites both so that
/// `bytes` (header plus payload) passes the integrity checks and reaches the payload decoder.
pub fn fix_state_checksum(bytes: &mut [u8]) {
    use bearing_fmu::fmi2::state::{HEADER_LEN, fnv1a64};
    if bytes.len() < HEADER_LEN {
        return;
    }
    let len = (bytes.len() - HEADER_LEN) as u64;
    bytes[16..24].copy_from_slice(&len.to_le_bytes());
    let (head, payload) = bytes.split_at(HEADER_LEN);
    let h = fnv1a64(&[&head[..24], payload]);
    bytes[24..32].copy_from_slice(&h.to_le_bytes());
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
