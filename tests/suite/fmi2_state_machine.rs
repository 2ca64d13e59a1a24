//! A Rust host (libloading) calls every fmi2 function in every reachable state of the
//! Co-Simulation state machine and checks the status against the standard's table (FMI 2.0
//! §4.2.4, transcribed here independently of src/fmi2/machine.rs): a call that is not allowed
//! returns fmi2Error with "illegal call sequence" and leaves the state unchanged; an allowed call
//! succeeds, or fails with its own reason where the feature is documented as unsupported.

use crate::fmu_host;

use bearing_fmu::fmi2::machine::ModelState;
use bearing_fmu::fmi2::types::*;
use bearing_fmu::model::ModelKind;
use fmu_host::{Api, Host, cdylib_path};
use std::ptr::null_mut;

#[derive(Debug, Clone, Copy, PartialEq)]
enum S {
    Instantiated,
    InitializationMode,
    StepComplete,
    Terminated,
    /// Error after a failed initialization (there is no simulation).
    Error,
    /// Instantiated again, by fmi2Reset after a completed step.
    AfterReset,
    /// Error after a failed fmi2DoStep (the simulation exists but cannot go on).
    StepFailed,
}

const ALL: [S; 7] = [
    S::Instantiated,
    S::InitializationMode,
    S::StepComplete,
    S::Terminated,
    S::Error,
    S::AfterReset,
    S::StepFailed,
];

/// The state of the standard's table that `s` is.
fn standard(s: S) -> S {
    match s {
        S::AfterReset => S::Instantiated,
        S::StepFailed => S::Error,
        other => other,
    }
}

fn machine(s: S) -> ModelState {
    match standard(s) {
        S::Instantiated => ModelState::Instantiated,
        S::InitializationMode => ModelState::InitializationMode,
        S::StepComplete => ModelState::StepComplete,
        S::Terminated => ModelState::Terminated,
        _ => ModelState::Error,
    }
}

/// A fresh BearingElement instance driven into state `s`.
fn drive_to<'a>(api: &'a Api, s: S) -> Host<'a> {
    let h = Host::new(api, ModelKind::BearingElement, "state-machine");
    match s {
        S::Instantiated => {}
        S::Error => {
            // two balls are not a bearing: initialization fails and the instance enters Error
            assert_eq!(
                h.set_integer(&["bearing.n_balls"], &[2]),
                fmi2Status::fmi2OK
            );
            unsafe {
                assert_eq!((api.fmi2EnterInitializationMode)(h.c), fmi2Status::fmi2OK);
                assert_eq!((api.fmi2ExitInitializationMode)(h.c), fmi2Status::fmi2Error);
            }
            assert!(
                h.last_message().contains("bearing.n_balls"),
                "{:?}",
                h.messages()
            );
        }
        S::StepFailed => {
            assert_eq!(h.setup(Some(1.0)), fmi2Status::fmi2OK);
            unsafe {
                assert_eq!((api.fmi2EnterInitializationMode)(h.c), fmi2Status::fmi2OK);
                assert_eq!((api.fmi2ExitInitializationMode)(h.c), fmi2Status::fmi2OK);
            }
            // a journal flung at 1 km/s presses 2 cm into the housing within the step
            assert_eq!(h.set_real(&["journal.vx"], &[1e3]), fmi2Status::fmi2OK);
            assert_eq!(h.step(0.0, 1.0 / 51200.0), fmi2Status::fmi2Error);
            assert!(
                h.last_message().contains("contact deflection"),
                "{:?}",
                h.messages()
            );
        }
        _ => {
            assert_eq!(h.setup(Some(1.0)), fmi2Status::fmi2OK);
            unsafe { assert_eq!((api.fmi2EnterInitializationMode)(h.c), fmi2Status::fmi2OK) };
            if s != S::InitializationMode {
                unsafe { assert_eq!((api.fmi2ExitInitializationMode)(h.c), fmi2Status::fmi2OK) };
            }
            if s == S::Terminated {
                unsafe { assert_eq!((api.fmi2Terminate)(h.c), fmi2Status::fmi2OK) };
            }
            if s == S::AfterReset {
                assert_eq!(h.step(0.0, 1.0 / 51200.0), fmi2Status::fmi2OK);
                unsafe { assert_eq!((api.fmi2Reset)(h.c), fmi2Status::fmi2OK) };
            }
        }
    }
    assert_eq!(h.machine_state(), machine(s));
    h.clear_log();
    h
}

/// What an allowed call returns.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Allowed {
    Ok,
    /// fmi2Error with a reason (an unsupported feature), never "illegal call sequence".
    Unsupported,
}

type Call = fn(&Host) -> fmi2Status;

struct Case {
    name: &'static str,
    allowed: &'static [S],
    outcome: fn(S) -> Allowed,
    call: Call,
}

fn ok(_: S) -> Allowed {
    Allowed::Ok
}
fn unsupported(_: S) -> Allowed {
    Allowed::Unsupported
}

use S::{
    Error as E, InitializationMode as M, Instantiated as I, StepComplete as C, Terminated as T,
};

fn cases() -> Vec<Case> {
    vec![
        Case {
            name: "fmi2SetDebugLogging",
            allowed: &[I, M, C, T, E],
            outcome: ok,
            call: |h| unsafe {
                let cats = [c"logEvents".as_ptr()];
                (h.api.fmi2SetDebugLogging)(h.c, fmi2True, 1, cats.as_ptr())
            },
        },
        Case {
            name: "fmi2SetupExperiment",
            allowed: &[I],
            outcome: ok,
            call: |h| h.setup(Some(1.0)),
        },
        Case {
            name: "fmi2EnterInitializationMode",
            allowed: &[I],
            outcome: ok,
            call: |h| unsafe { (h.api.fmi2EnterInitializationMode)(h.c) },
        },
        Case {
            name: "fmi2ExitInitializationMode",
            allowed: &[M],
            outcome: ok,
            call: |h| unsafe { (h.api.fmi2ExitInitializationMode)(h.c) },
        },
        Case {
            name: "fmi2Terminate",
            allowed: &[C],
            outcome: ok,
            call: |h| unsafe { (h.api.fmi2Terminate)(h.c) },
        },
        Case {
            name: "fmi2Reset",
            allowed: &[I, M, C, T, E],
            outcome: ok,
            call: |h| unsafe { (h.api.fmi2Reset)(h.c) },
        },
        Case {
            name: "fmi2GetReal",
            allowed: &[M, C, T, E],
            outcome: ok,
            call: |h| unsafe {
                let vr = [h.vr("journal.x")];
                let mut v = [0.0];
                (h.api.fmi2GetReal)(h.c, vr.as_ptr(), 1, v.as_mut_ptr())
            },
        },
        Case {
            name: "fmi2GetInteger",
            allowed: &[M, C, T, E],
            outcome: ok,
            call: |h| unsafe {
                let vr = [h.vr("bearing.n_balls")];
                let mut v = [0];
                (h.api.fmi2GetInteger)(h.c, vr.as_ptr(), 1, v.as_mut_ptr())
            },
        },
        Case {
            name: "fmi2GetBoolean",
            allowed: &[M, C, T, E],
            outcome: ok,
            call: |h| unsafe { (h.api.fmi2GetBoolean)(h.c, std::ptr::null(), 0, null_mut()) },
        },
        Case {
            name: "fmi2GetString",
            allowed: &[M, C, T, E],
            outcome: ok,
            call: |h| unsafe { (h.api.fmi2GetString)(h.c, std::ptr::null(), 0, null_mut()) },
        },
        Case {
            name: "fmi2SetReal",
            allowed: &[I, M, C],
            outcome: ok,
            call: |h| h.set_real(&["journal.x"], &[1e-7]),
        },
        Case {
            name: "fmi2SetInteger",
            allowed: &[I, M, C],
            outcome: ok,
            call: |h| unsafe { (h.api.fmi2SetInteger)(h.c, std::ptr::null(), 0, std::ptr::null()) },
        },
        Case {
            name: "fmi2SetBoolean",
            allowed: &[I, M, C],
            outcome: ok,
            call: |h| unsafe { (h.api.fmi2SetBoolean)(h.c, std::ptr::null(), 0, std::ptr::null()) },
        },
        Case {
            name: "fmi2SetString",
            allowed: &[I, M, C],
            outcome: ok,
            call: |h| unsafe { (h.api.fmi2SetString)(h.c, std::ptr::null(), 0, std::ptr::null()) },
        },
        Case {
            name: "fmi2GetFMUstate",
            allowed: &[I, M, C, T, E],
            outcome: ok,
            call: |h| unsafe {
                let mut s: fmi2FMUstate = null_mut();
                let st = (h.api.fmi2GetFMUstate)(h.c, &mut s);
                if !s.is_null() {
                    (h.api.fmi2FreeFMUstate)(h.c, &mut s);
                }
                st
            },
        },
        Case {
            name: "fmi2SetFMUstate",
            allowed: &[I, M, C, T, E],
            outcome: ok,
            call: |h| with_state(h, |h, s| unsafe { (h.api.fmi2SetFMUstate)(h.c, s) }),
        },
        Case {
            name: "fmi2FreeFMUstate",
            allowed: &[I, M, C, T, E],
            outcome: ok,
            call: |h| unsafe {
                let mut s: fmi2FMUstate = null_mut();
                (h.api.fmi2FreeFMUstate)(h.c, &mut s)
            },
        },
        Case {
            name: "fmi2SerializedFMUstateSize",
            allowed: &[I, M, C, T, E],
            outcome: ok,
            call: |h| {
                with_state(h, |h, s| unsafe {
                    let mut n = 0usize;
                    (h.api.fmi2SerializedFMUstateSize)(h.c, s, &mut n)
                })
            },
        },
        Case {
            name: "fmi2SerializeFMUstate",
            allowed: &[I, M, C, T, E],
            outcome: ok,
            call: |h| {
                with_state(h, |h, s| unsafe {
                    let mut buf = vec![0u8; 1 << 16];
                    (h.api.fmi2SerializeFMUstate)(h.c, s, buf.as_mut_ptr().cast(), buf.len())
                })
            },
        },
        Case {
            name: "fmi2DeSerializeFMUstate",
            allowed: &[I, M, C, T, E],
            outcome: ok,
            call: |h| unsafe {
                let bytes = h.serialized_state();
                let mut s: fmi2FMUstate = null_mut();
                let st = (h.api.fmi2DeSerializeFMUstate)(
                    h.c,
                    bytes.as_ptr().cast(),
                    bytes.len(),
                    &mut s,
                );
                if !s.is_null() {
                    (h.api.fmi2FreeFMUstate)(h.c, &mut s);
                }
                st
            },
        },
        Case {
            name: "fmi2GetDirectionalDerivative",
            allowed: &[M, C, T, E],
            // after a failed initialization there is no simulation to differentiate; after a
            // failed step the housing is 0.26 mm from the journal, beyond the validity of the
            // contact model, and the journal force is not evaluated there
            outcome: |s| {
                if s == E || s == S::StepFailed {
                    Allowed::Unsupported
                } else {
                    Allowed::Ok
                }
            },
            call: |h| unsafe {
                let u = [h.vr("journal.fx")];
                let k = [h.vr("journal.x")];
                let dv = [1.0];
                let mut out = [0.0];
                (h.api.fmi2GetDirectionalDerivative)(
                    h.c,
                    u.as_ptr(),
                    1,
                    k.as_ptr(),
                    1,
                    dv.as_ptr(),
                    out.as_mut_ptr(),
                )
            },
        },
        Case {
            name: "fmi2SetRealInputDerivatives",
            allowed: &[I, M, C],
            outcome: unsupported,
            call: |h| unsafe {
                let vr = [h.vr("journal.x")];
                (h.api.fmi2SetRealInputDerivatives)(
                    h.c,
                    vr.as_ptr(),
                    1,
                    [1].as_ptr(),
                    [0.0].as_ptr(),
                )
            },
        },
        Case {
            name: "fmi2GetRealOutputDerivatives",
            allowed: &[C, T, E],
            outcome: unsupported,
            call: |h| unsafe {
                let vr = [h.vr("journal.fx")];
                let mut v = [0.0];
                (h.api.fmi2GetRealOutputDerivatives)(
                    h.c,
                    vr.as_ptr(),
                    1,
                    [1].as_ptr(),
                    v.as_mut_ptr(),
                )
            },
        },
        Case {
            name: "fmi2DoStep",
            allowed: &[C],
            outcome: ok,
            call: |h| h.step(0.0, 1.0 / 51200.0),
        },
        Case {
            name: "fmi2CancelStep",
            allowed: &[],
            outcome: unsupported,
            call: |h| unsafe { (h.api.fmi2CancelStep)(h.c) },
        },
        Case {
            name: "fmi2GetStatus",
            allowed: &[C, T],
            outcome: unsupported,
            call: |h| unsafe {
                let mut v = fmi2Status::fmi2OK;
                (h.api.fmi2GetStatus)(h.c, fmi2StatusKind::fmi2DoStepStatus, &mut v)
            },
        },
        Case {
            name: "fmi2GetRealStatus",
            allowed: &[C, T],
            outcome: ok,
            call: |h| unsafe {
                let mut v = -1.0;
                (h.api.fmi2GetRealStatus)(h.c, fmi2StatusKind::fmi2LastSuccessfulTime, &mut v)
            },
        },
        Case {
            name: "fmi2GetIntegerStatus",
            allowed: &[C, T],
            outcome: unsupported,
            call: |h| unsafe {
                let mut v = 0;
                (h.api.fmi2GetIntegerStatus)(h.c, fmi2StatusKind::fmi2LastSuccessfulTime, &mut v)
            },
        },
        Case {
            name: "fmi2GetBooleanStatus",
            allowed: &[C, T],
            outcome: ok,
            call: |h| unsafe {
                let mut v = 7;
                (h.api.fmi2GetBooleanStatus)(h.c, fmi2StatusKind::fmi2Terminated, &mut v)
            },
        },
        Case {
            name: "fmi2GetStringStatus",
            allowed: &[C, T],
            outcome: unsupported,
            call: |h| unsafe {
                let mut v: fmi2String = std::ptr::null();
                (h.api.fmi2GetStringStatus)(h.c, fmi2StatusKind::fmi2PendingStatus, &mut v)
            },
        },
    ]
}

/// Calls `f` with an FMU state of `h` taken in its current state (and frees it afterwards).
fn with_state(h: &Host, f: fn(&Host, fmi2FMUstate) -> fmi2Status) -> fmi2Status {
    unsafe {
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!((h.api.fmi2GetFMUstate)(h.c, &mut s), fmi2Status::fmi2OK);
        h.clear_log();
        let st = f(h, s);
        (h.api.fmi2FreeFMUstate)(h.c, &mut s);
        st
    }
}

#[test]
fn every_function_in_every_state() {
    let api = Api::load(&cdylib_path());
    let cases = cases();
    let mut failures = Vec::new();
    let mut checked = 0;
    for case in &cases {
        for s in ALL {
            let h = drive_to(&api, s);
            let status = (case.call)(&h);
            let msgs = h.messages();
            let illegal = msgs.iter().any(|m| m.contains("illegal call sequence"));
            let problem = if case.allowed.contains(&standard(s)) {
                match (case.outcome)(s) {
                    Allowed::Ok if status != fmi2Status::fmi2OK => {
                        Some(format!("expected fmi2OK, got {status:?}"))
                    }
                    Allowed::Unsupported
                        if status != fmi2Status::fmi2Error || illegal || msgs.is_empty() =>
                    {
                        Some(format!("expected fmi2Error with a reason, got {status:?}"))
                    }
                    _ => None,
                }
            } else if status != fmi2Status::fmi2Error || !illegal {
                Some(format!(
                    "expected fmi2Error + illegal call sequence, got {status:?}"
                ))
            } else if h.machine_state() != machine(s) {
                Some(format!(
                    "an illegal call changed the state to {:?}",
                    h.machine_state()
                ))
            } else {
                None
            };
            if let Some(p) = problem {
                failures.push(format!("{} in {s:?}: {p}; log {msgs:?}", case.name));
            }
            checked += 1;
        }
    }
    assert_eq!(checked, cases.len() * ALL.len());
    assert!(
        failures.is_empty(),
        "{} of {checked} cases failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn the_table_covers_every_exported_function() {
    let names: Vec<&str> = cases().iter().map(|c| c.name).collect();
    for f in bearing_fmu::fmi2::machine::Function::ALL {
        let n = f.name();
        let instance_free = matches!(
            n,
            "fmi2GetTypesPlatform" | "fmi2GetVersion" | "fmi2Instantiate" | "fmi2FreeInstance"
        );
        assert!(
            instance_free || names.contains(&n),
            "{n} has no state-machine case"
        );
    }
}
