//! The C types of the FMI 2.0 API (fmi2TypesPlatform.h, fmi2FunctionTypes.h), spelled as the
//! standard spells them so that the generated header declares every function with the official
//! type names and a signature drift is a compile error against the official headers.
//!
//! Enumerations that the host passes *in* (`fmi2Type`, `fmi2StatusKind`) are transparent integers
//! here: a host may pass any `int`, and a Rust enum holding an undeclared value would be undefined
//! behaviour.

#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use std::ffi::{c_char, c_int, c_uint, c_void};

/// An instance, as the host holds it: the address of our boxed `Instance`.
pub type fmi2Component = *mut c_void;
/// The host's own pointer, passed back to its callbacks untouched.
pub type fmi2ComponentEnvironment = *mut c_void;
/// An FMU state, as the host holds it: the address of a boxed snapshot the instance owns.
pub type fmi2FMUstate = *mut c_void;
/// A variable's value reference (modelDescription.xml's `valueReference`).
pub type fmi2ValueReference = c_uint;
/// A Real value.
pub type fmi2Real = f64;
/// An Integer or Enumeration value.
pub type fmi2Integer = c_int;
/// A Boolean: [`fmi2True`] or [`fmi2False`] (a host may pass any `int`).
pub type fmi2Boolean = c_int;
/// A character of a C string.
pub type fmi2Char = c_char;
/// A NUL-terminated C string (may be NULL where the standard allows it).
pub type fmi2String = *const fmi2Char;
/// A byte of a serialized FMU state.
pub type fmi2Byte = c_char;

/// True.
pub const fmi2True: fmi2Boolean = 1;
/// False.
pub const fmi2False: fmi2Boolean = 0;

/// Return status of every fmi2 function (ordered by severity).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum fmi2Status {
    /// Done.
    fmi2OK = 0,
    /// Done, with something the host should know (logged).
    fmi2Warning = 1,
    /// Not done, the instance is usable (this library does not return it).
    fmi2Discard = 2,
    /// Failed; the instance may be in the Error state (see [`crate::fmu::core::Fail`]).
    fmi2Error = 3,
    /// Failed beyond recovery: the instance cannot be used any more.
    fmi2Fatal = 4,
    /// An asynchronous step is still running (never: this library steps synchronously).
    fmi2Pending = 5,
}

impl fmi2Status {
    /// The enumerator's name, for log messages (`fmi2OK`, …).
    pub fn name(self) -> &'static str {
        match self {
            fmi2Status::fmi2OK => "fmi2OK",
            fmi2Status::fmi2Warning => "fmi2Warning",
            fmi2Status::fmi2Discard => "fmi2Discard",
            fmi2Status::fmi2Error => "fmi2Error",
            fmi2Status::fmi2Fatal => "fmi2Fatal",
            fmi2Status::fmi2Pending => "fmi2Pending",
        }
    }
}

/// `fmi2Type` as passed to fmi2Instantiate: 0 = fmi2ModelExchange, 1 = fmi2CoSimulation.
#[repr(transparent)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct fmi2Type(pub c_int);

impl fmi2Type {
    /// Model Exchange (not provided: fmi2Instantiate refuses it).
    pub const fmi2ModelExchange: fmi2Type = fmi2Type(0);
    /// Co-Simulation, the only interface these FMUs provide.
    pub const fmi2CoSimulation: fmi2Type = fmi2Type(1);
}

/// `fmi2StatusKind` as passed to fmi2Get*Status.
#[repr(transparent)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct fmi2StatusKind(pub c_int);

impl fmi2StatusKind {
    /// The status of an asynchronous fmi2DoStep.
    pub const fmi2DoStepStatus: fmi2StatusKind = fmi2StatusKind(0);
    /// The text of a pending step's status.
    pub const fmi2PendingStatus: fmi2StatusKind = fmi2StatusKind(1);
    /// The time of the last successful step (fmi2GetRealStatus).
    pub const fmi2LastSuccessfulTime: fmi2StatusKind = fmi2StatusKind(2);
    /// Whether the slave wants the simulation to end (fmi2GetBooleanStatus).
    pub const fmi2Terminated: fmi2StatusKind = fmi2StatusKind(3);
}

/// The host's logger. The message is passed as the format string with every '%' doubled and no
/// further arguments.
pub type fmi2CallbackLogger = unsafe extern "C" fn(
    componentEnvironment: fmi2ComponentEnvironment,
    instanceName: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
    ...
);
/// The host's calloc: `nobj` objects of `size` bytes, zeroed (unused: Rust allocates).
pub type fmi2CallbackAllocateMemory = unsafe extern "C" fn(nobj: usize, size: usize) -> *mut c_void;
/// The host's free, for what its allocateMemory gave (unused).
pub type fmi2CallbackFreeMemory = unsafe extern "C" fn(obj: *mut c_void);
/// Called when an asynchronous step ends (unused: steps are synchronous).
pub type fmi2StepFinished =
    unsafe extern "C" fn(componentEnvironment: fmi2ComponentEnvironment, status: fmi2Status);

/// The callbacks a host passes to fmi2Instantiate (null function pointers are `None`).
#[repr(C)]
pub struct fmi2CallbackFunctions {
    /// Where messages go (required by the standard; a NULL logger means silence here).
    pub logger: Option<fmi2CallbackLogger>,
    /// The host's allocator (required by the standard; unused).
    pub allocateMemory: Option<fmi2CallbackAllocateMemory>,
    /// The host's deallocator (unused).
    pub freeMemory: Option<fmi2CallbackFreeMemory>,
    /// Asynchronous step completion (unused).
    pub stepFinished: Option<fmi2StepFinished>,
    /// Passed back as the first argument of `logger`.
    pub componentEnvironment: fmi2ComponentEnvironment,
}
