//! The C boundary: every function of the FMI 3.0 API, with the guarantees of the FMI 2 layer.
//!
//! Each export checks its pointers, looks the instance up among the live FMI 3 instances (a
//! freed, foreign or FMI 2 pointer is rejected, not dereferenced), checks the state machine,
//! delegates to [`Instance`], logs the reason of every non-OK status through the host's
//! fmi3LogMessageCallback and never lets a panic cross into the host (a panic becomes
//! fmi3Fatal and puts the instance into the Fatal state).
//!
//! Statuses: a call in the wrong state, a NULL pointer, an unknown value reference, a wrong
//! number of values or a bad value returns fmi3Error and has no effect; a model failure (invalid
//! parameters at fmi3ExitInitializationMode, a failed step) returns fmi3Error and enters the
//! Error state. The functions of Model Exchange, Scheduled Execution, clocks, Event Mode and the
//! types neither model has (Float32, the small integers, Boolean, String, Binary) return
//! fmi3Error with a message saying so.
//!
//! The functions are `unsafe`: the host must pass pointers to as many elements as it announces.

#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
#![deny(clippy::undocumented_unsafe_blocks)]

use super::instance::{Fail, Instance, Outcome};
use super::logger::Logger;
use super::machine::{Function, ModelState};
use super::types::*;
use super::variables::Fmi3Type;
use crate::fmu::ffi::{
    guard, host_mut, host_slice, host_slice_mut, host_str, impl_guarded, name_lossy,
};
use crate::fmu::owned_states::write_serialized;
use crate::fmu::registry::FMI3 as LIVE;
use crate::model::ModelKind;
use std::ffi::c_char;
use std::panic::catch_unwind;
use std::ptr;

impl_guarded!(fmi3Status {
    fmi3OK,
    fmi3Error,
    fmi3Fatal
});

/// Runs `body` on the instance behind `c` if `f` is allowed in its state ([`guard`]).
fn call(c: fmi3Instance, f: Function, body: impl FnOnce(&mut Instance) -> Outcome) -> fmi3Status {
    guard(&LIVE, c, f, body)
}

/// A function this FMU does not provide: fmi3Error with the reason (after the state check).
fn unsupported(c: fmi3Instance, f: Function, why: &str) -> fmi3Status {
    call(c, f, |_| Err(Fail::Reject(format!("not supported: {why}"))))
}

const NO_EVENT_MODE: &str = "the FMU has no Event Mode (hasEventMode=\"false\")";
const NO_CLOCKS: &str = "the FMU has no clocks";
const CO_SIMULATION_ONLY: &str =
    "this is a Co-Simulation instance (the FMU implements Co-Simulation only)";

// ----- inquiry ---------------------------------------------------------------------------------

/// Returns "3.0".
#[unsafe(no_mangle)]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

/// Switches debug logging on or off, for the given categories (all when nCategories is 0).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    call(instance, Function::SetDebugLogging, |inst| {
        let cats = host_slice!(categories, nCategories, "categories[]")?;
        let names = cats
            .iter()
            .enumerate()
            .map(|(i, &p)| host_str!(p, &format!("categories[{i}]")))
            .collect::<Result<Vec<_>, _>>()?;
        inst.logger
            .set_debug_logging(loggingOn, &names)
            .map_err(|e| Fail::Reject(e.to_string()))
    })
}

// ----- creation and destruction ---------------------------------------------------------------

/// Not supported: the FMU implements Co-Simulation only (NULL, with a logged reason).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    let _ = (
        instanceName,
        instantiationToken,
        resourcePath,
        visible,
        loggingOn,
    );
    refuse_interface(instanceEnvironment, logMessage, "Model Exchange")
}

/// Not supported: the FMU implements Co-Simulation only (NULL, with a logged reason).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    clockUpdate: fmi3ClockUpdateCallback,
    lockPreemption: fmi3LockPreemptionCallback,
    unlockPreemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    let _ = (
        instanceName,
        instantiationToken,
        resourcePath,
        visible,
        loggingOn,
        clockUpdate,
        lockPreemption,
        unlockPreemption,
    );
    refuse_interface(instanceEnvironment, logMessage, "Scheduled Execution")
}

fn refuse_interface(
    environment: fmi3InstanceEnvironment,
    log: fmi3LogMessageCallback,
    interface: &str,
) -> fmi3Instance {
    let _ = catch_unwind(|| {
        Logger::new(log, environment, false).log(
            fmi3Status::fmi3Error,
            &format!("{interface} is not supported: the FMU implements Co-Simulation only"),
        )
    });
    ptr::null_mut()
}

/// Creates a Co-Simulation instance of the model whose instantiation token is given
/// (RollingBearing or BearingElement: the tokens are the FMI 2 GUIDs); NULL, with a logged
/// reason, for an unknown token or an empty name. Event Mode and intermediate updates are not
/// used whatever the host offers (the model description declares neither).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    earlyReturnAllowed: fmi3Boolean,
    requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let _ = (
        resourcePath,
        visible,
        eventModeUsed,
        earlyReturnAllowed,
        requiredIntermediateVariables,
        nRequiredIntermediateVariables,
        intermediateUpdate,
    );
    catch_unwind(|| {
        instantiate(
            instanceName,
            instantiationToken,
            loggingOn,
            instanceEnvironment,
            logMessage,
        )
    })
    .unwrap_or(ptr::null_mut())
}

/// fmi3InstantiateCoSimulation's work, on the export's arguments as the host passed them (only
/// the export calls it, so the pointers carry the export's contract).
fn instantiate(
    instance_name: fmi3String,
    token: fmi3String,
    logging_on: bool,
    environment: fmi3InstanceEnvironment,
    log: fmi3LogMessageCallback,
) -> fmi3Instance {
    // SAFETY: NULL or a NUL-terminated string from the host.
    let name = unsafe { name_lossy(instance_name) };
    let logger = Logger::new(log, environment, logging_on);
    let fail = |msg: String| {
        logger.log(
            fmi3Status::fmi3Error,
            &format!("fmi3InstantiateCoSimulation: {msg}"),
        );
        ptr::null_mut()
    };
    if name.is_empty() {
        return fail("instanceName is NULL or empty".to_string());
    }
    let token = match host_str!(token, "instantiationToken") {
        Ok(g) => g,
        Err(Fail::Reject(m) | Fail::Error(m)) => return fail(m),
    };
    let kind = match ModelKind::from_token(token, "instantiationToken") {
        Ok(kind) => kind,
        Err(m) => return fail(m),
    };
    let inst = Instance::new(kind, &name, logger);
    inst.log_info(&format!(
        "instantiated {} ({})",
        kind.identifier(),
        kind.guid()
    ));
    LIVE.adopt(inst).cast()
}

/// Frees the instance and every FMU state it still owns.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    // SAFETY: LIVE holds only the instances `instantiate` adopted (a foreign, freed or NULL
    // pointer is ignored).
    unsafe { LIVE.release(instance.cast::<Instance>()) }
}

// ----- initialization, termination, reset -----------------------------------------------------

/// Sets up the experiment (as FMI 2 does: a tolerance in (0, 1) can only tighten
/// solver.rel_tol; a finite start time; a stop time not before it) and enters Initialization Mode.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    toleranceDefined: fmi3Boolean,
    tolerance: fmi3Float64,
    startTime: fmi3Float64,
    stopTimeDefined: fmi3Boolean,
    stopTime: fmi3Float64,
) -> fmi3Status {
    call(instance, Function::EnterInitializationMode, |inst| {
        inst.enter_initialization_mode(
            toleranceDefined.then_some(tolerance),
            startTime,
            stopTimeDefined.then_some(stopTime),
        )
    })
}

/// Validates the parameters (fmi3Error naming the variable and its valid range), computes the
/// contact stiffness and the static equilibrium, and enters Step Mode.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
    call(
        instance,
        Function::ExitInitializationMode,
        Instance::exit_initialization_mode,
    )
}

/// Not supported (hasEventMode="false"): fmi3Error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status {
    unsupported(instance, Function::EnterEventMode, NO_EVENT_MODE)
}

/// Enters the Terminated state; the outputs stay readable; fmi3OK.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
    call(instance, Function::Terminate, Instance::terminate)
}

/// Back to the state after fmi3InstantiateCoSimulation: default values, no experiment; fmi3OK.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
    call(instance, Function::Reset, Instance::reset)
}

// ----- getting and setting values -------------------------------------------------------------

/// Every Real of the table, the per-ball arrays (one value per ball) and `time` (value
/// reference 0).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    call(instance, Function::GetFloat64, |inst| {
        let vr = host_slice!(valueReferences, nValueReferences, "valueReferences[]")?;
        let out = host_slice_mut!(values, nValues, "values[]")?;
        inst.get_float64(vr, out)
    })
}

/// The integer parameters and contact.loaded_balls.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    call(instance, Function::GetInt32, |inst| {
        let vr = host_slice!(valueReferences, nValueReferences, "valueReferences[]")?;
        let out = host_slice_mut!(values, nValues, "values[]")?;
        inst.get_integers(vr, Fmi3Type::Int32, out, |x| x)
    })
}

/// The enumerations (FMI 3 reads them as Int64).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int64,
    nValues: usize,
) -> fmi3Status {
    call(instance, Function::GetInt64, |inst| {
        let vr = host_slice!(valueReferences, nValueReferences, "valueReferences[]")?;
        let out = host_slice_mut!(values, nValues, "values[]")?;
        inst.get_integers(vr, Fmi3Type::Enumeration, out, i64::from)
    })
}

/// The structural parameters bearing.n_balls and bearing.rows.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetUInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3UInt64,
    nValues: usize,
) -> fmi3Status {
    call(instance, Function::GetUInt64, |inst| {
        let vr = host_slice!(valueReferences, nValueReferences, "valueReferences[]")?;
        let out = host_slice_mut!(values, nValues, "values[]")?;
        inst.get_integers(vr, Fmi3Type::UInt64, out, |x| x.max(0) as u64)
    })
}

/// Sets Float64 parameters and inputs; every reference and value is checked (known, Float64, settable now, finite, nValues matching) before any is set, so an fmi3Error changes nothing; `time` and the per-ball arrays cannot be set.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFloat64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    call(instance, Function::SetFloat64, |inst| {
        let vr = host_slice!(valueReferences, nValueReferences, "valueReferences[]")?;
        let vals = host_slice!(values, nValues, "values[]")?;
        inst.set_float64(vr, vals)
    })
}

/// Sets the Int32 parameters, checked as fmi3SetFloat64.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    call(instance, Function::SetInt32, |inst| {
        let vr = host_slice!(valueReferences, nValueReferences, "valueReferences[]")?;
        let vals = host_slice!(values, nValues, "values[]")?;
        inst.set_integers(vr, Fmi3Type::Int32, vals, Some)
    })
}

/// Sets the enumeration parameters (FMI 3 writes them as Int64), checked as fmi3SetFloat64; a value must be one of its type's items.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int64,
    nValues: usize,
) -> fmi3Status {
    call(instance, Function::SetInt64, |inst| {
        let vr = host_slice!(valueReferences, nValueReferences, "valueReferences[]")?;
        let vals = host_slice!(values, nValues, "values[]")?;
        inst.set_integers(vr, Fmi3Type::Enumeration, vals, |x| i32::try_from(x).ok())
    })
}

/// bearing.n_balls and bearing.rows, in Configuration Mode only (fmi3EnterConfigurationMode after
/// instantiation).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetUInt64(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3UInt64,
    nValues: usize,
) -> fmi3Status {
    call(instance, Function::SetUInt64, |inst| {
        let vr = host_slice!(valueReferences, nValueReferences, "valueReferences[]")?;
        let vals = host_slice!(values, nValues, "values[]")?;
        inst.set_integers(vr, Fmi3Type::UInt64, vals, |x| i32::try_from(x).ok())
    })
}

/// A getter of a type neither model has: the arrays are checked, then any value reference is
/// an error.
fn absent_get<T>(
    instance: fmi3Instance,
    f: Function,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut T,
    n_values: usize,
    ty: &str,
) -> fmi3Status {
    call(instance, f, |inst| {
        let vr = host_slice!(vr, nvr, "valueReferences[]")?;
        host_slice_mut!(values, n_values, "values[]")?;
        inst.no_variables_of_type(vr, ty)
    })
}

/// A setter of a type neither model has (as [`absent_get`]).
fn absent_set<T>(
    instance: fmi3Instance,
    f: Function,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const T,
    n_values: usize,
    ty: &str,
) -> fmi3Status {
    call(instance, f, |inst| {
        let vr = host_slice!(vr, nvr, "valueReferences[]")?;
        host_slice!(values, n_values, "values[]")?;
        inst.no_variables_of_type(vr, ty)
    })
}

/// Neither model has Float32 variables: fmi3Error for any value reference.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFloat32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Float32,
    nValues: usize,
) -> fmi3Status {
    absent_get(
        instance,
        Function::GetFloat32,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        "Float32",
    )
}

/// Neither model has Int8 variables: fmi3Error for any value reference.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetInt8(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int8,
    nValues: usize,
) -> fmi3Status {
    absent_get(
        instance,
        Function::GetInt8,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        "Int8",
    )
}

/// Neither model has UInt8 variables: fmi3Error for any value reference.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetUInt8(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3UInt8,
    nValues: usize,
) -> fmi3Status {
    absent_get(
        instance,
        Function::GetUInt8,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        "UInt8",
    )
}

/// Neither model has Int16 variables: fmi3Error for any value reference.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetInt16(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int16,
    nValues: usize,
) -> fmi3Status {
    absent_get(
        instance,
        Function::GetInt16,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        "Int16",
    )
}

/// Neither model has UInt16 variables: fmi3Error for any value reference.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetUInt16(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3UInt16,
    nValues: usize,
) -> fmi3Status {
    absent_get(
        instance,
        Function::GetUInt16,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        "UInt16",
    )
}

/// Neither model has UInt32 variables: fmi3Error for any value reference.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetUInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3UInt32,
    nValues: usize,
) -> fmi3Status {
    absent_get(
        instance,
        Function::GetUInt32,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        "UInt32",
    )
}

/// Neither model has Boolean variables: fmi3Error for any value reference.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    absent_get(
        instance,
        Function::GetBoolean,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        "Boolean",
    )
}

/// Neither model has String variables: fmi3Error for any value reference.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetString(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3String,
    nValues: usize,
) -> fmi3Status {
    absent_get(
        instance,
        Function::GetString,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        "String",
    )
}

/// Neither model has Binary variables: fmi3Error for any value reference.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    valueSizes: *mut usize,
    values: *mut fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    let _ = valueSizes;
    absent_get(
        instance,
        Function::GetBinary,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        "Binary",
    )
}

/// Not supported (no clocks): fmi3Error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetClock(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Clock,
) -> fmi3Status {
    let _ = (valueReferences, nValueReferences, values);
    unsupported(instance, Function::GetClock, NO_CLOCKS)
}

/// Neither model has Float32 variables: fmi3Error for any value reference.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFloat32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Float32,
    nValues: usize,
) -> fmi3Status {
    absent_set(
        instance,
        Function::SetFloat32,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        "Float32",
    )
}

/// Neither model has Int8 variables: fmi3Error for any value reference.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetInt8(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int8,
    nValues: usize,
) -> fmi3Status {
    absent_set(
        instance,
        Function::SetInt8,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        "Int8",
    )
}

/// Neither model has UInt8 variables: fmi3Error for any value reference.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetUInt8(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3UInt8,
    nValues: usize,
) -> fmi3Status {
    absent_set(
        instance,
        Function::SetUInt8,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        "UInt8",
    )
}

/// Neither model has Int16 variables: fmi3Error for any value reference.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetInt16(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int16,
    nValues: usize,
) -> fmi3Status {
    absent_set(
        instance,
        Function::SetInt16,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        "Int16",
    )
}

/// Neither model has UInt16 variables: fmi3Error for any value reference.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetUInt16(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3UInt16,
    nValues: usize,
) -> fmi3Status {
    absent_set(
        instance,
        Function::SetUInt16,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        "UInt16",
    )
}

/// Neither model has UInt32 variables: fmi3Error for any value reference.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetUInt32(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3UInt32,
    nValues: usize,
) -> fmi3Status {
    absent_set(
        instance,
        Function::SetUInt32,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        "UInt32",
    )
}

/// Neither model has Boolean variables: fmi3Error for any value reference.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetBoolean(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    absent_set(
        instance,
        Function::SetBoolean,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        "Boolean",
    )
}

/// Neither model has String variables: fmi3Error for any value reference.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetString(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3String,
    nValues: usize,
) -> fmi3Status {
    absent_set(
        instance,
        Function::SetString,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        "String",
    )
}

/// Neither model has Binary variables: fmi3Error for any value reference.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetBinary(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    valueSizes: *const usize,
    values: *const fmi3Binary,
    nValues: usize,
) -> fmi3Status {
    let _ = valueSizes;
    absent_set(
        instance,
        Function::SetBinary,
        valueReferences,
        nValueReferences,
        values,
        nValues,
        "Binary",
    )
}

/// Not supported (no clocks): fmi3Error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetClock(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Clock,
) -> fmi3Status {
    let _ = (valueReferences, nValueReferences, values);
    unsupported(instance, Function::SetClock, NO_CLOCKS)
}

// ----- variable dependencies ------------------------------------------------------------------

/// The number of direct dependencies of an output on inputs (as in ModelStructure; per element
/// for the per-ball arrays).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
    instance: fmi3Instance,
    valueReference: fmi3ValueReference,
    nDependencies: *mut usize,
) -> fmi3Status {
    call(
        instance,
        Function::GetNumberOfVariableDependencies,
        |inst| {
            let n = host_mut!(nDependencies, "nDependencies")?;
            *n = inst.dependencies(valueReference)?.len();
            Ok(())
        },
    )
}

/// The direct dependencies themselves: all of kind fmi3Dependent.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetVariableDependencies(
    instance: fmi3Instance,
    dependent: fmi3ValueReference,
    elementIndicesOfDependent: *mut usize,
    independents: *mut fmi3ValueReference,
    elementIndicesOfIndependents: *mut usize,
    dependencyKinds: *mut fmi3DependencyKind,
    nDependencies: usize,
) -> fmi3Status {
    call(instance, Function::GetVariableDependencies, |inst| {
        let deps = inst.dependencies(dependent)?;
        if deps.len() != nDependencies {
            return Err(Fail::Reject(format!(
                "nDependencies is {nDependencies}, the variable has {} \
                 (fmi3GetNumberOfVariableDependencies)",
                deps.len()
            )));
        }
        let n = nDependencies;
        let elements =
            host_slice_mut!(elementIndicesOfDependent, n, "elementIndicesOfDependent[]")?;
        let inputs = host_slice_mut!(independents, n, "independents[]")?;
        let input_elements = host_slice_mut!(
            elementIndicesOfIndependents,
            n,
            "elementIndicesOfIndependents[]"
        )?;
        let kinds = host_slice_mut!(dependencyKinds, n, "dependencyKinds[]")?;
        for (i, (element, input)) in deps.into_iter().enumerate() {
            elements[i] = element;
            inputs[i] = input;
            input_elements[i] = 0;
            kinds[i] = fmi3DependencyKind::fmi3Dependent;
        }
        Ok(())
    })
}

// ----- FMU states -----------------------------------------------------------------------------

/// Copies the instance's state into `*FMUState` (a new state when it is NULL).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    call(instance, Function::GetFMUState, |inst| {
        let target = host_mut!(FMUState, "FMUState")?;
        let snapshot = inst.snapshot()?;
        inst.fmu_states.store(target, snapshot)
    })
}

/// Restores the instance to a state this instance got with fmi3GetFMUState or fmi3DeserializeFMUState; another pointer is fmi3Error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
) -> fmi3Status {
    call(instance, Function::SetFMUState, |inst| {
        let snapshot = inst.fmu_states.get(FMUState)?.clone();
        inst.restore(&snapshot)
    })
}

/// Frees `*FMUState` and sets it to NULL (a NULL state is fine).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    call(instance, Function::FreeFMUState, |inst| {
        let target = host_mut!(FMUState, "FMUState")?;
        inst.fmu_states.free(target)
    })
}

/// Writes to `*size` the byte count fmi3SerializeFMUState needs for one of this instance's states.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    call(instance, Function::SerializedFMUStateSize, |inst| {
        let size = host_mut!(size, "size")?;
        let bytes = inst.serialize(inst.fmu_states.get(FMUState)?)?;
        *size = bytes.len();
        Ok(())
    })
}

/// Writes the serialized state (the FMI 2 FMUs' format); `size` must be at
/// least fmi3SerializedFMUStateSize (the rest is zeroed).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    call(instance, Function::SerializeFMUState, |inst| {
        let bytes = inst.serialize(inst.fmu_states.get(FMUState)?)?;
        // SAFETY: the export's contract: a non-NULL serializedState holds `size` writable bytes.
        unsafe { write_serialized(&bytes, serializedState, size, "fmi3SerializedFMUStateSize") }
    })
}

/// Reads a serialized state into `*FMUState` (a new state when it is NULL); a garbled, truncated
/// or foreign buffer is fmi3Error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    call(instance, Function::DeserializeFMUState, |inst| {
        let bytes = host_slice!(serializedState, size, "serializedState[]")?;
        let target = host_mut!(FMUState, "FMUState")?;
        let snapshot = inst.deserialize(bytes)?;
        inst.fmu_states.store(target, snapshot)
    })
}

// ----- derivatives ----------------------------------------------------------------------------

/// BearingElement: sensitivity = J·seed, J the derivatives of its scalar outputs with respect
/// to its inputs (journal.fx/fy from the bearing's tangent stiffness). RollingBearing: fmi3Error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize,
) -> fmi3Status {
    call(instance, Function::GetDirectionalDerivative, |inst| {
        let unknowns = host_slice!(unknowns, nUnknowns, "unknowns[]")?;
        let knowns = host_slice!(knowns, nKnowns, "knowns[]")?;
        let seed = host_slice!(seed, nSeed, "seed[]")?;
        let sensitivity = host_slice_mut!(sensitivity, nSensitivity, "sensitivity[]")?;
        check_seed(seed)?;
        inst.directional_derivative(unknowns, knowns, seed, sensitivity)
    })
}

/// BearingElement: sensitivity = seedᵀ·J (the same J). RollingBearing: fmi3Error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize,
) -> fmi3Status {
    call(instance, Function::GetAdjointDerivative, |inst| {
        let unknowns = host_slice!(unknowns, nUnknowns, "unknowns[]")?;
        let knowns = host_slice!(knowns, nKnowns, "knowns[]")?;
        let seed = host_slice!(seed, nSeed, "seed[]")?;
        let sensitivity = host_slice_mut!(sensitivity, nSensitivity, "sensitivity[]")?;
        check_seed(seed)?;
        inst.adjoint_derivative(unknowns, knowns, seed, sensitivity)
    })
}

fn check_seed(seed: &[f64]) -> Outcome {
    match seed.iter().find(|x| !x.is_finite()) {
        Some(x) => Err(Fail::Reject(format!("seed contains {x}"))),
        None => Ok(()),
    }
}

// ----- configuration --------------------------------------------------------------------------

/// From Instantiated: bearing.n_balls and bearing.rows (the structural parameters) may be set until
/// fmi3ExitConfigurationMode.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    call(
        instance,
        Function::EnterConfigurationMode,
        Instance::enter_configuration_mode,
    )
}

/// Leaves Configuration Mode, back to Instantiated; fmi3OK.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ExitConfigurationMode(instance: fmi3Instance) -> fmi3Status {
    call(
        instance,
        Function::ExitConfigurationMode,
        Instance::exit_configuration_mode,
    )
}

// ----- clocks and discrete states: not supported ----------------------------------------------

/// This FMU has no clocks: fmi3Error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetIntervalDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    intervals: *mut fmi3Float64,
    qualifiers: *mut fmi3IntervalQualifier,
) -> fmi3Status {
    let _ = (valueReferences, nValueReferences, intervals, qualifiers);
    unsupported(instance, Function::GetIntervalDecimal, NO_CLOCKS)
}

/// This FMU has no clocks: fmi3Error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetIntervalFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *mut fmi3UInt64,
    resolutions: *mut fmi3UInt64,
    qualifiers: *mut fmi3IntervalQualifier,
) -> fmi3Status {
    let _ = (
        valueReferences,
        nValueReferences,
        counters,
        resolutions,
        qualifiers,
    );
    unsupported(instance, Function::GetIntervalFraction, NO_CLOCKS)
}

/// This FMU has no clocks: fmi3Error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetShiftDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    shifts: *mut fmi3Float64,
) -> fmi3Status {
    let _ = (valueReferences, nValueReferences, shifts);
    unsupported(instance, Function::GetShiftDecimal, NO_CLOCKS)
}

/// This FMU has no clocks: fmi3Error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetShiftFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *mut fmi3UInt64,
    resolutions: *mut fmi3UInt64,
) -> fmi3Status {
    let _ = (valueReferences, nValueReferences, counters, resolutions);
    unsupported(instance, Function::GetShiftFraction, NO_CLOCKS)
}

/// This FMU has no clocks: fmi3Error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetIntervalDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    intervals: *const fmi3Float64,
) -> fmi3Status {
    let _ = (valueReferences, nValueReferences, intervals);
    unsupported(instance, Function::SetIntervalDecimal, NO_CLOCKS)
}

/// This FMU has no clocks: fmi3Error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetIntervalFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *const fmi3UInt64,
    resolutions: *const fmi3UInt64,
) -> fmi3Status {
    let _ = (valueReferences, nValueReferences, counters, resolutions);
    unsupported(instance, Function::SetIntervalFraction, NO_CLOCKS)
}

/// This FMU has no clocks: fmi3Error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetShiftDecimal(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    shifts: *const fmi3Float64,
) -> fmi3Status {
    let _ = (valueReferences, nValueReferences, shifts);
    unsupported(instance, Function::SetShiftDecimal, NO_CLOCKS)
}

/// This FMU has no clocks: fmi3Error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetShiftFraction(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    counters: *const fmi3UInt64,
    resolutions: *const fmi3UInt64,
) -> fmi3Status {
    let _ = (valueReferences, nValueReferences, counters, resolutions);
    unsupported(instance, Function::SetShiftFraction, NO_CLOCKS)
}

/// Not supported (hasEventMode="false"): fmi3Error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(instance: fmi3Instance) -> fmi3Status {
    unsupported(instance, Function::EvaluateDiscreteStates, NO_EVENT_MODE)
}

/// Not supported (hasEventMode="false"): fmi3Error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    instance: fmi3Instance,
    discreteStatesNeedUpdate: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
    valuesOfContinuousStatesChanged: *mut fmi3Boolean,
    nextEventTimeDefined: *mut fmi3Boolean,
    nextEventTime: *mut fmi3Float64,
) -> fmi3Status {
    let _ = (
        discreteStatesNeedUpdate,
        terminateSimulation,
        nominalsOfContinuousStatesChanged,
        valuesOfContinuousStatesChanged,
        nextEventTimeDefined,
        nextEventTime,
    );
    unsupported(instance, Function::UpdateDiscreteStates, NO_EVENT_MODE)
}

// ----- Model Exchange: not supported ----------------------------------------------------------

/// Model Exchange only; this FMU implements Co-Simulation only: fmi3Error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(instance: fmi3Instance) -> fmi3Status {
    unsupported(
        instance,
        Function::EnterContinuousTimeMode,
        CO_SIMULATION_ONLY,
    )
}

/// Model Exchange only; this FMU implements Co-Simulation only: fmi3Error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    instance: fmi3Instance,
    noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    enterEventMode: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
) -> fmi3Status {
    let _ = (
        noSetFMUStatePriorToCurrentPoint,
        enterEventMode,
        terminateSimulation,
    );
    unsupported(
        instance,
        Function::CompletedIntegratorStep,
        CO_SIMULATION_ONLY,
    )
}

/// Model Exchange only; this FMU implements Co-Simulation only: fmi3Error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    let _ = time;
    unsupported(instance, Function::SetTime, CO_SIMULATION_ONLY)
}

/// Model Exchange only; this FMU implements Co-Simulation only: fmi3Error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetContinuousStates(
    instance: fmi3Instance,
    continuousStates: *const fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    let _ = (continuousStates, nContinuousStates);
    unsupported(instance, Function::SetContinuousStates, CO_SIMULATION_ONLY)
}

/// Model Exchange only; this FMU implements Co-Simulation only: fmi3Error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
    instance: fmi3Instance,
    derivatives: *mut fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    let _ = (derivatives, nContinuousStates);
    unsupported(
        instance,
        Function::GetContinuousStateDerivatives,
        CO_SIMULATION_ONLY,
    )
}

/// Model Exchange only; this FMU implements Co-Simulation only: fmi3Error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetEventIndicators(
    instance: fmi3Instance,
    eventIndicators: *mut fmi3Float64,
    nEventIndicators: usize,
) -> fmi3Status {
    let _ = (eventIndicators, nEventIndicators);
    unsupported(instance, Function::GetEventIndicators, CO_SIMULATION_ONLY)
}

/// Model Exchange only; this FMU implements Co-Simulation only: fmi3Error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetContinuousStates(
    instance: fmi3Instance,
    continuousStates: *mut fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    let _ = (continuousStates, nContinuousStates);
    unsupported(instance, Function::GetContinuousStates, CO_SIMULATION_ONLY)
}

/// Model Exchange only; this FMU implements Co-Simulation only: fmi3Error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
    instance: fmi3Instance,
    nominals: *mut fmi3Float64,
    nContinuousStates: usize,
) -> fmi3Status {
    let _ = (nominals, nContinuousStates);
    unsupported(
        instance,
        Function::GetNominalsOfContinuousStates,
        CO_SIMULATION_ONLY,
    )
}

/// Model Exchange only; this FMU implements Co-Simulation only: fmi3Error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
    instance: fmi3Instance,
    nEventIndicators: *mut usize,
) -> fmi3Status {
    let _ = nEventIndicators;
    unsupported(
        instance,
        Function::GetNumberOfEventIndicators,
        CO_SIMULATION_ONLY,
    )
}

/// Model Exchange only; this FMU implements Co-Simulation only: fmi3Error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
    instance: fmi3Instance,
    nContinuousStates: *mut usize,
) -> fmi3Status {
    let _ = nContinuousStates;
    unsupported(
        instance,
        Function::GetNumberOfContinuousStates,
        CO_SIMULATION_ONLY,
    )
}

// ----- Co-Simulation --------------------------------------------------------------------------

/// Only from Event Mode, which this FMU never enters: fmi3ExitInitializationMode ends in Step
/// Mode already.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterStepMode(instance: fmi3Instance) -> fmi3Status {
    unsupported(instance, Function::EnterStepMode, NO_EVENT_MODE)
}

/// Not supported (maxOutputDerivativeOrder="0"): fmi3Error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    orders: *const fmi3Int32,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    let _ = (valueReferences, nValueReferences, orders, values, nValues);
    unsupported(
        instance,
        Function::GetOutputDerivatives,
        "output derivatives are not provided (maxOutputDerivativeOrder=\"0\")",
    )
}

/// Advances from currentCommunicationPoint (which must equal the instance's time within 1e-9 s
/// per second) by communicationStepSize (> 0, not beyond the stop time), inputs held. Never asks
/// for event handling, termination or an early return; lastSuccessfulTime is the instance's
/// time after the call. The four output arguments may be NULL.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DoStep(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    let _ = noSetFMUStatePriorToCurrentPoint;
    call(instance, Function::DoStep, |inst| {
        let result = inst.do_step(currentCommunicationPoint, communicationStepSize);
        for flag in [eventHandlingNeeded, terminateSimulation, earlyReturn] {
            if let Ok(flag) = host_mut!(flag, "flag") {
                *flag = false;
            }
        }
        if let Ok(t) = host_mut!(lastSuccessfulTime, "lastSuccessfulTime") {
            *t = inst.time();
        }
        result
    })
}

// ----- Scheduled Execution: not supported -----------------------------------------------------

/// Scheduled Execution only; this FMU implements Co-Simulation only: fmi3Error.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ActivateModelPartition(
    instance: fmi3Instance,
    clockReference: fmi3ValueReference,
    activationTime: fmi3Float64,
) -> fmi3Status {
    let _ = (clockReference, activationTime);
    unsupported(
        instance,
        Function::ActivateModelPartition,
        CO_SIMULATION_ONLY,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::variables::by_name;

    fn instance(kind: ModelKind) -> fmi3Instance {
        // SAFETY: every pointer handed to the exports below is NULL, a live local of the
        // length passed with it, or an instance this test made (or freed, to see it refused),
        // used by this thread only.
        unsafe {
            let token = std::ffi::CString::new(kind.guid()).unwrap();
            let c = fmi3InstantiateCoSimulation(
                c"t".as_ptr(),
                token.as_ptr(),
                ptr::null(),
                false,
                false,
                false,
                false,
                ptr::null(),
                0,
                ptr::null_mut(),
                None,
                None,
            );
            assert!(!c.is_null());
            c
        }
    }

    fn vr(name: &str) -> u32 {
        let kind = ModelKind::BearingElement;
        by_name(kind, name)
            .map(|v| v.value_reference)
            .or_else(|| {
                crate::model::variables::ball_arrays(kind)
                    .find(|a| a.name == name)
                    .map(|a| a.value_reference)
            })
            .unwrap()
    }

    fn initialize(c: fmi3Instance) {
        // SAFETY: every pointer handed to the exports below is NULL, a live local of the
        // length passed with it, or an instance this test made (or freed, to see it refused),
        // used by this thread only.
        unsafe {
            assert_eq!(
                fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
                fmi3Status::fmi3OK
            );
            assert_eq!(fmi3ExitInitializationMode(c), fmi3Status::fmi3OK);
        }
    }

    #[test]
    fn a_panic_becomes_fmi3_fatal_and_only_free_is_left() {
        // SAFETY: every pointer handed to the exports below is NULL, a live local of the
        // length passed with it, or an instance this test made (or freed, to see it refused),
        // used by this thread only.
        unsafe {
            let c = instance(ModelKind::RollingBearing);
            let st = call(c, Function::EnterInitializationMode, |_| panic!("boom"));
            assert_eq!(st, fmi3Status::fmi3Fatal);
            assert_eq!((*c.cast::<Instance>()).state, ModelState::Fatal);
            assert_eq!(fmi3Reset(c), fmi3Status::fmi3Error);
            fmi3FreeInstance(c);
        }
    }

    #[test]
    fn freed_foreign_and_fmi2_instances_are_not_dereferenced() {
        // SAFETY: every pointer handed to the exports below is NULL, a live local of the
        // length passed with it, or an instance this test made (or freed, to see it refused),
        // used by this thread only.
        unsafe {
            let c = instance(ModelKind::BearingElement);
            fmi3FreeInstance(c);
            assert_eq!(fmi3Terminate(c), fmi3Status::fmi3Error);
            let mut local = 0u64;
            let foreign = (&mut local as *mut u64).cast();
            assert_eq!(fmi3Reset(foreign), fmi3Status::fmi3Error);
            let callbacks = crate::fmi2::types::fmi2CallbackFunctions {
                logger: None,
                allocateMemory: None,
                freeMemory: None,
                stepFinished: None,
                componentEnvironment: ptr::null_mut(),
            };
            let guid = std::ffi::CString::new(ModelKind::BearingElement.guid()).unwrap();
            let fmi2 = crate::fmi2::ffi::fmi2Instantiate(
                c"t".as_ptr(),
                crate::fmi2::types::fmi2Type::fmi2CoSimulation,
                guid.as_ptr(),
                ptr::null(),
                &callbacks,
                0,
                0,
            );
            assert_eq!(fmi3Reset(fmi2), fmi3Status::fmi3Error);
            crate::fmi2::ffi::fmi2FreeInstance(fmi2);
        }
    }

    #[test]
    fn the_ball_count_is_set_in_configuration_mode_only_and_sizes_the_arrays() {
        // SAFETY: every pointer handed to the exports below is NULL, a live local of the
        // length passed with it, or an instance this test made (or freed, to see it refused),
        // used by this thread only.
        unsafe {
            let c = instance(ModelKind::BearingElement);
            let (n, load) = ([vr("bearing.n_balls")], [vr("ball.load")]);
            let nine = [9u64];
            let set = |c| fmi3SetUInt64(c, n.as_ptr(), 1, nine.as_ptr(), 1);
            assert_eq!(set(c), fmi3Status::fmi3Error, "Instantiated");
            assert_eq!(fmi3EnterConfigurationMode(c), fmi3Status::fmi3OK);
            let mass = [vr("outer.mass")];
            let one = [1.0];
            assert_eq!(
                fmi3SetFloat64(c, mass.as_ptr(), 1, one.as_ptr(), 1),
                fmi3Status::fmi3Error,
                "a non-structural parameter in Configuration Mode"
            );
            assert_eq!(set(c), fmi3Status::fmi3OK);
            assert_eq!(fmi3ExitConfigurationMode(c), fmi3Status::fmi3OK);
            initialize(c);
            let mut loads = [f64::NAN; 12];
            let p = loads.as_mut_ptr();
            let get = |n| fmi3GetFloat64(c, load.as_ptr(), 1, p, n);
            assert_eq!(get(12), fmi3Status::fmi3Error);
            assert_eq!(get(9), fmi3Status::fmi3OK);
            assert!(loads[..9].iter().all(|q| q.is_finite()));
            fmi3FreeInstance(c);
        }
    }

    #[test]
    fn the_row_count_is_structural_and_a_double_row_array_holds_both_rows_ball_by_ball() {
        // SAFETY: every pointer handed to the exports below is NULL, a live local of the
        // length passed with it, or an instance this test made, used by this thread only.
        unsafe {
            let c = instance(ModelKind::RollingBearing);
            let (rows, load) = ([vr("bearing.rows")], [vr("ball.load")]);
            let two = [2u64];
            let set = |c, v: &[u64; 1]| fmi3SetUInt64(c, rows.as_ptr(), 1, v.as_ptr(), 1);
            assert_eq!(set(c, &two), fmi3Status::fmi3Error, "Instantiated");
            assert_eq!(fmi3EnterConfigurationMode(c), fmi3Status::fmi3OK);
            assert_eq!(set(c, &[3]), fmi3Status::fmi3Error, "three rows");
            assert_eq!(set(c, &two), fmi3Status::fmi3OK);
            assert_eq!(fmi3ExitConfigurationMode(c), fmi3Status::fmi3OK);
            initialize(c);
            let mut got = [0u64];
            assert_eq!(
                fmi3GetUInt64(c, rows.as_ptr(), 1, got.as_mut_ptr(), 1),
                fmi3Status::fmi3OK
            );
            assert_eq!(got, two);
            let mut loads = [f64::NAN; 24];
            let p = loads.as_mut_ptr();
            let get = |n| fmi3GetFloat64(c, load.as_ptr(), 1, p, n);
            assert_eq!(get(12), fmi3Status::fmi3Error, "one row's worth");
            assert_eq!(get(24), fmi3Status::fmi3OK);
            // Two identical rows side by side, no stagger: element 2k and 2k + 1 are ball k
            // of rows 1 and 2, which sit at the same angle and carry the same load.
            for k in 0..12 {
                assert_eq!(loads[2 * k], loads[2 * k + 1], "ball {}", k + 1);
            }
            assert!(loads.iter().any(|&q| q > 1.0), "{loads:?}");
            fmi3FreeInstance(c);
        }
    }

    #[test]
    fn a_ball_count_below_three_is_refused_when_it_is_set() {
        // SAFETY: every pointer handed to the exports below is NULL, a live local of the
        // length passed with it, or an instance this test made (or freed, to see it refused),
        // used by this thread only.
        unsafe {
            let c = instance(ModelKind::BearingElement);
            let n = [vr("bearing.n_balls")];
            assert_eq!(fmi3EnterConfigurationMode(c), fmi3Status::fmi3OK);
            for count in [0u64, 1, 2] {
                let st = fmi3SetUInt64(c, n.as_ptr(), 1, [count].as_ptr(), 1);
                assert_eq!(st, fmi3Status::fmi3Error, "n_balls = {count}");
            }
            let three = [3u64];
            assert_eq!(
                fmi3SetUInt64(c, n.as_ptr(), 1, three.as_ptr(), 1),
                fmi3Status::fmi3OK
            );
            fmi3FreeInstance(c);
        }
    }

    /// A serialized state of a 9-ball instance, taken after initialization.
    fn nine_ball_state() -> Vec<u8> {
        // SAFETY: every pointer handed to the exports below is NULL, a live local of the
        // length passed with it, or an instance this test made (or freed, to see it refused),
        // used by this thread only.
        unsafe {
            let c = instance(ModelKind::BearingElement);
            let (n, nine) = ([vr("bearing.n_balls")], [9u64]);
            assert_eq!(fmi3EnterConfigurationMode(c), fmi3Status::fmi3OK);
            assert_eq!(
                fmi3SetUInt64(c, n.as_ptr(), 1, nine.as_ptr(), 1),
                fmi3Status::fmi3OK
            );
            assert_eq!(fmi3ExitConfigurationMode(c), fmi3Status::fmi3OK);
            initialize(c);
            let mut state: fmi3FMUState = ptr::null_mut();
            assert_eq!(fmi3GetFMUState(c, &mut state), fmi3Status::fmi3OK);
            let mut size = 0;
            assert_eq!(
                fmi3SerializedFMUStateSize(c, state, &mut size),
                fmi3Status::fmi3OK
            );
            let mut bytes = vec![0u8; size];
            assert_eq!(
                fmi3SerializeFMUState(c, state, bytes.as_mut_ptr(), size),
                fmi3Status::fmi3OK
            );
            fmi3FreeFMUState(c, &mut state);
            fmi3FreeInstance(c);
            bytes
        }
    }

    #[test]
    fn a_state_of_another_ball_count_is_refused_and_the_arrays_keep_their_length() {
        // SAFETY: every pointer handed to the exports below is NULL, a live local of the
        // length passed with it, or an instance this test made (or freed, to see it refused),
        // used by this thread only.
        unsafe {
            let bytes = nine_ball_state();
            let c = instance(ModelKind::BearingElement);
            initialize(c);
            let mut state: fmi3FMUState = ptr::null_mut();
            let st = fmi3DeserializeFMUState(c, bytes.as_ptr(), bytes.len(), &mut state);
            if st == fmi3Status::fmi3OK {
                assert_eq!(fmi3SetFMUState(c, state), fmi3Status::fmi3Error);
            }
            let load = [vr("ball.load")];
            let mut loads = [f64::NAN; 12];
            assert_eq!(
                fmi3GetFloat64(c, load.as_ptr(), 1, loads.as_mut_ptr(), 12),
                fmi3Status::fmi3OK,
                "the 12-ball instance still has 12 balls"
            );
            fmi3FreeFMUState(c, &mut state);
            fmi3FreeInstance(c);
        }
    }

    #[test]
    fn a_directional_derivative_that_overflows_is_an_error_not_infinity() {
        // SAFETY: every pointer handed to the exports below is NULL, a live local of the
        // length passed with it, or an instance this test made (or freed, to see it refused),
        // used by this thread only.
        unsafe {
            let c = instance(ModelKind::BearingElement);
            let (unknowns, knowns) = ([vr("journal.fy")], [vr("journal.y")]);
            let minus = [-3e-6];
            assert_eq!(
                fmi3SetFloat64(c, knowns.as_ptr(), 1, minus.as_ptr(), 1),
                fmi3Status::fmi3OK
            );
            initialize(c);
            // In contact |dfy/dy| is a stiffness of order 1e8 N/m: 1e308 m times it overflows.
            let seed = [1e308];
            let mut out = [0.0];
            for f in [fmi3GetDirectionalDerivative, fmi3GetAdjointDerivative] {
                let st = f(
                    c,
                    unknowns.as_ptr(),
                    1,
                    knowns.as_ptr(),
                    1,
                    seed.as_ptr(),
                    1,
                    out.as_mut_ptr(),
                    1,
                );
                assert_eq!(st, fmi3Status::fmi3Error, "sensitivity {out:?}");
            }
            fmi3FreeInstance(c);
        }
    }

    #[test]
    fn the_live_fmu_states_of_an_instance_are_bounded_and_freeing_one_makes_room() {
        // SAFETY: every pointer handed to the exports below is NULL, a live local of the
        // length passed with it, or an instance this test made (or freed, to see it refused),
        // used by this thread only.
        unsafe {
            use crate::fmu::owned_states::MAX_STATES;
            let c = instance(ModelKind::BearingElement);
            initialize(c);
            let mut states = vec![ptr::null_mut(); MAX_STATES];
            for s in &mut states {
                assert_eq!(fmi3GetFMUState(c, s), fmi3Status::fmi3OK);
            }
            let mut one_more: fmi3FMUState = ptr::null_mut();
            assert_eq!(fmi3GetFMUState(c, &mut one_more), fmi3Status::fmi3Error);
            assert!(one_more.is_null());
            // overwriting a state it holds is still fine, and a freed one makes room
            assert_eq!(fmi3GetFMUState(c, &mut states[0]), fmi3Status::fmi3OK);
            assert_eq!(fmi3FreeFMUState(c, &mut states[1]), fmi3Status::fmi3OK);
            assert_eq!(fmi3GetFMUState(c, &mut one_more), fmi3Status::fmi3OK);
            fmi3FreeInstance(c);
        }
    }

    #[test]
    fn the_adjoint_derivative_is_the_transposed_directional_derivative() {
        // SAFETY: every pointer handed to the exports below is NULL, a live local of the
        // length passed with it, or an instance this test made (or freed, to see it refused),
        // used by this thread only.
        unsafe {
            let c = instance(ModelKind::BearingElement);
            let y = [vr("journal.y")];
            let minus = [-3e-6];
            assert_eq!(
                fmi3SetFloat64(c, y.as_ptr(), 1, minus.as_ptr(), 1),
                fmi3Status::fmi3OK
            );
            initialize(c);
            let unknowns = [vr("journal.fx"), vr("journal.fy")];
            let knowns = [vr("journal.x"), vr("journal.y")];
            let mut jacobian = [[0.0; 2]; 2];
            for (k, column) in [[1.0, 0.0], [0.0, 1.0]].iter().enumerate() {
                let mut out = [0.0; 2];
                let st = fmi3GetDirectionalDerivative(
                    c,
                    unknowns.as_ptr(),
                    2,
                    knowns.as_ptr(),
                    2,
                    column.as_ptr(),
                    2,
                    out.as_mut_ptr(),
                    2,
                );
                assert_eq!(st, fmi3Status::fmi3OK);
                (jacobian[0][k], jacobian[1][k]) = (out[0], out[1]);
            }
            assert!(jacobian[1][1] < 0.0, "{jacobian:?}");
            for (u, row) in [[1.0, 0.0], [0.0, 1.0]].iter().enumerate() {
                let mut out = [0.0; 2];
                let st = fmi3GetAdjointDerivative(
                    c,
                    unknowns.as_ptr(),
                    2,
                    knowns.as_ptr(),
                    2,
                    row.as_ptr(),
                    2,
                    out.as_mut_ptr(),
                    2,
                );
                assert_eq!(st, fmi3Status::fmi3OK);
                assert_eq!(out, jacobian[u]);
            }
            fmi3FreeInstance(c);
        }
    }

    #[test]
    fn types_neither_model_has_are_refused_and_values_are_not_readable_before_initialization() {
        // SAFETY: every pointer handed to the exports below is NULL, a live local of the
        // length passed with it, or an instance this test made (or freed, to see it refused),
        // used by this thread only.
        unsafe {
            let c = instance(ModelKind::RollingBearing);
            let sensor = [207u32];
            let mut x = [0.0f64];
            assert_eq!(
                fmi3GetFloat64(c, sensor.as_ptr(), 1, x.as_mut_ptr(), 1),
                fmi3Status::fmi3Error,
                "Instantiated"
            );
            initialize(c);
            let mut f = [0.0f32];
            assert_eq!(
                fmi3GetFloat32(c, sensor.as_ptr(), 1, f.as_mut_ptr(), 1),
                fmi3Status::fmi3Error
            );
            assert_eq!(
                fmi3GetFloat64(c, sensor.as_ptr(), 1, x.as_mut_ptr(), 1),
                fmi3Status::fmi3OK
            );
            fmi3FreeInstance(c);
        }
    }
}
