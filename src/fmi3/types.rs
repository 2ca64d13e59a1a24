//! The C types of the FMI 3.0 API (fmi3PlatformTypes.h, fmi3FunctionTypes.h), spelled as the
//! standard spells them so that the generated header declares every function with the official
//! type names and a signature drift is a compile error against the official headers.
//!
//! Enumerations the host passes *in* (`fmi3DependencyKind` and `fmi3IntervalQualifier` are
//! only written by this FMU, `fmi3Status` only returned) need no transparent wrapper here.

#![allow(non_camel_case_types, non_upper_case_globals, non_snake_case)]

use std::ffi::{c_char, c_void};

/// An instance, as the host holds it: the address of our boxed `Instance`.
pub type fmi3Instance = *mut c_void;
/// The host's own pointer, passed back to its callbacks untouched.
pub type fmi3InstanceEnvironment = *mut c_void;
/// An FMU state, as the host holds it: the address of a boxed snapshot the instance owns.
pub type fmi3FMUState = *mut c_void;
/// A variable's value reference (modelDescription.xml's `valueReference`).
pub type fmi3ValueReference = u32;
/// A Float32 value (no variable of this type).
pub type fmi3Float32 = f32;
/// A Float64 value: every Real of the table, and `time`.
pub type fmi3Float64 = f64;
/// An Int8 value (no variable of this type).
pub type fmi3Int8 = i8;
/// A UInt8 value (no variable of this type).
pub type fmi3UInt8 = u8;
/// An Int16 value (no variable of this type).
pub type fmi3Int16 = i16;
/// A UInt16 value (no variable of this type).
pub type fmi3UInt16 = u16;
/// An Int32 value: the integer parameters and outputs.
pub type fmi3Int32 = i32;
/// A UInt32 value (no variable of this type).
pub type fmi3UInt32 = u32;
/// An Int64 value: how FMI 3 gets and sets Enumeration variables.
pub type fmi3Int64 = i64;
/// A UInt64 value: the structural parameter `bearing.n_balls`.
pub type fmi3UInt64 = u64;
/// C's `bool`, which is Rust's `bool` in the C ABI.
pub type fmi3Boolean = bool;
/// A character of a C string.
pub type fmi3Char = c_char;
/// A NUL-terminated C string.
pub type fmi3String = *const fmi3Char;
/// A byte of a Binary value or a serialized FMU state.
pub type fmi3Byte = u8;
/// A Binary value: a pointer to bytes whose length is passed beside it.
pub type fmi3Binary = *const fmi3Byte;
/// A Clock's activation (no clocks here).
pub type fmi3Clock = bool;

/// Return status of every fmi3 function (ordered by severity).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum fmi3Status {
    /// Done.
    fmi3OK = 0,
    /// Done, with something the host should know (logged).
    fmi3Warning = 1,
    /// Not done, the instance is usable (this library does not return it).
    fmi3Discard = 2,
    /// Failed; the instance may be in the Error state (see [`crate::fmu::core::Fail`]).
    fmi3Error = 3,
    /// Failed beyond recovery: the instance cannot be used any more.
    fmi3Fatal = 4,
}

/// How an unknown depends on a known (fmi3GetVariableDependencies).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum fmi3DependencyKind {
    /// On the independent variable (time) only.
    fmi3Independent = 0,
    /// Constant factor.
    fmi3Constant = 1,
    /// A factor fixed after initialization.
    fmi3Fixed = 2,
    /// A factor that changes only when a tunable parameter does.
    fmi3Tunable = 3,
    /// A factor that changes only at events.
    fmi3Discrete = 4,
    /// Any dependency: what this FMU declares for every direct dependency.
    fmi3Dependent = 5,
}

/// What fmi3GetIntervalDecimal and friends say of a clock's interval (no clocks here).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum fmi3IntervalQualifier {
    /// Not known yet.
    fmi3IntervalNotYetKnown = 0,
    /// Unchanged since the last call.
    fmi3IntervalUnchanged = 1,
    /// Changed.
    fmi3IntervalChanged = 2,
}

// The callbacks are nullable function pointers (Option<fn>: NULL is None), named as the standard
// names them so that the generated header uses the official types.

/// The host's logger: the message is plain text (not a format string, unlike FMI 2).
pub type fmi3LogMessageCallback = Option<
    unsafe extern "C" fn(
        instanceEnvironment: fmi3InstanceEnvironment,
        status: fmi3Status,
        category: fmi3String,
        message: fmi3String,
    ),
>;

/// The host's intermediate-update callback (accepted and never called:
/// `providesIntermediateUpdate="false"`).
pub type fmi3IntermediateUpdateCallback = Option<
    unsafe extern "C" fn(
        instanceEnvironment: fmi3InstanceEnvironment,
        intermediateUpdateTime: fmi3Float64,
        intermediateVariableSetRequested: fmi3Boolean,
        intermediateVariableGetAllowed: fmi3Boolean,
        intermediateStepFinished: fmi3Boolean,
        canReturnEarly: fmi3Boolean,
        earlyReturnRequested: *mut fmi3Boolean,
        earlyReturnTime: *mut fmi3Float64,
    ),
>;

/// Scheduled Execution's clock callback (Co-Simulation never calls it).
pub type fmi3ClockUpdateCallback =
    Option<unsafe extern "C" fn(instanceEnvironment: fmi3InstanceEnvironment)>;
/// Scheduled Execution's lock callback (never called).
pub type fmi3LockPreemptionCallback = Option<unsafe extern "C" fn()>;
/// Scheduled Execution's unlock callback (never called).
pub type fmi3UnlockPreemptionCallback = Option<unsafe extern "C" fn()>;
