//! What a careless or hostile host can pass to the FMU, generated as tables rather than picked by
//! hand: bad pointers, counts and value references on every accessor, non-finite values on every
//! settable Real, parameters set too late, non-UTF-8 strings, and absurd but finite operating
//! points. Each must give a defined status and a logged reason (the standard has no instance to log
//! through for a NULL component, so that case only checks the status), and leave the instance
//! where it was.

use crate::fmu_host;

use bearing_fmu::fmi2::machine::ModelState;
use bearing_fmu::fmi2::types::*;
use bearing_fmu::model::ModelKind;
use bearing_fmu::model::variables::{Access, Causality, Variability, model_variables};
use fmu_host::{Api, Host, cdylib_path};
use std::ffi::c_char;
use std::ptr::{null, null_mut};
use std::time::{Duration, Instant};

const H: f64 = 1.0 / 51200.0;

fn api() -> Api {
    Api::load(&cdylib_path())
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Accessor {
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
}

const ACCESSORS: [Accessor; 8] = [
    Accessor::GetReal,
    Accessor::GetInteger,
    Accessor::GetBoolean,
    Accessor::GetString,
    Accessor::SetReal,
    Accessor::SetInteger,
    Accessor::SetBoolean,
    Accessor::SetString,
];

impl Accessor {
    fn is_get(self) -> bool {
        matches!(
            self,
            Accessor::GetReal | Accessor::GetInteger | Accessor::GetBoolean | Accessor::GetString
        )
    }

    /// A variable of this accessor's own type that can be read or written in every state used
    /// here, if the model has one (it has no Boolean or String variables).
    fn own_variable(self, kind: ModelKind) -> Option<&'static str> {
        match (self, kind) {
            (Accessor::GetReal | Accessor::SetReal, ModelKind::RollingBearing) => Some("load.y"),
            (Accessor::GetReal | Accessor::SetReal, ModelKind::BearingElement) => Some("journal.x"),
            (Accessor::GetInteger, _) => Some("bearing.n_balls"),
            _ => None,
        }
    }

    /// A variable of another type than this accessor's.
    fn foreign_variable(self) -> &'static str {
        match self {
            Accessor::GetReal | Accessor::SetReal => "bearing.n_balls",
            _ => "shaft.speed",
        }
    }

    /// Calls the accessor with these raw arguments; value buffers are big enough for `nvr`.
    fn call(
        self,
        h: &Host,
        c: fmi2Component,
        vr: *const u32,
        nvr: usize,
        null_values: bool,
    ) -> fmi2Status {
        let n = nvr.max(1);
        let (mut reals, mut ints, mut strs) = (vec![1.0; n], vec![1; n], vec![c"x".as_ptr(); n]);
        let api = h.api;
        unsafe {
            match self {
                Accessor::GetReal => {
                    (api.fmi2GetReal)(c, vr, nvr, pick_mut(&mut reals, null_values))
                }
                Accessor::GetInteger => {
                    (api.fmi2GetInteger)(c, vr, nvr, pick_mut(&mut ints, null_values))
                }
                Accessor::GetBoolean => {
                    (api.fmi2GetBoolean)(c, vr, nvr, pick_mut(&mut ints, null_values))
                }
                Accessor::GetString => {
                    (api.fmi2GetString)(c, vr, nvr, pick_mut(&mut strs, null_values))
                }
                Accessor::SetReal => (api.fmi2SetReal)(c, vr, nvr, pick(&reals, null_values)),
                Accessor::SetInteger => (api.fmi2SetInteger)(c, vr, nvr, pick(&ints, null_values)),
                Accessor::SetBoolean => (api.fmi2SetBoolean)(c, vr, nvr, pick(&ints, null_values)),
                Accessor::SetString => (api.fmi2SetString)(c, vr, nvr, pick(&strs, null_values)),
            }
        }
    }
}

fn pick<T>(v: &[T], null_values: bool) -> *const T {
    if null_values { null() } else { v.as_ptr() }
}

fn pick_mut<T>(v: &mut [T], null_values: bool) -> *mut T {
    if null_values {
        null_mut()
    } else {
        v.as_mut_ptr()
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum BadArgument {
    NullComponent,
    NullValueReferences,
    NullValues,
    ValueReferenceOutOfRange,
    ValueReferenceOfWrongType,
    ValueReferenceOfTheOtherModel,
}

const BAD_ARGUMENTS: [BadArgument; 6] = [
    BadArgument::NullComponent,
    BadArgument::NullValueReferences,
    BadArgument::NullValues,
    BadArgument::ValueReferenceOutOfRange,
    BadArgument::ValueReferenceOfWrongType,
    BadArgument::ValueReferenceOfTheOtherModel,
];

/// A fresh instance in Instantiated, InitializationMode or StepComplete.
fn instance_in(api: &Api, kind: ModelKind, state: ModelState) -> Host<'_> {
    let h = Host::new(api, kind, "bad-arguments");
    match state {
        ModelState::Instantiated => {}
        ModelState::InitializationMode => unsafe {
            assert_eq!(h.setup(None), fmi2Status::fmi2OK);
            assert_eq!((api.fmi2EnterInitializationMode)(h.c), fmi2Status::fmi2OK);
        },
        ModelState::StepComplete => h.initialize(),
        other => panic!("not used here: {other:?}"),
    }
    h.clear_log();
    h
}

/// A value reference that exists only in the other model.
fn other_models_vr(kind: ModelKind) -> u32 {
    let name = match kind {
        ModelKind::RollingBearing => "journal.x",
        ModelKind::BearingElement => "load.x",
    };
    let other = ModelKind::ALL.into_iter().find(|&k| k != kind).unwrap();
    let vr = bearing_fmu::model::variables::by_name(other, name)
        .unwrap()
        .value_reference;
    assert!(bearing_fmu::model::variables::by_value_reference(kind, vr).is_none());
    vr
}

#[test]
fn every_accessor_rejects_every_bad_argument_in_every_state_with_a_reason() {
    let api = api();
    let states = [
        ModelState::Instantiated,
        ModelState::InitializationMode,
        ModelState::StepComplete,
    ];
    let mut failures = Vec::new();
    let mut cases = 0;
    for kind in ModelKind::ALL {
        for state in states {
            for acc in ACCESSORS {
                if acc.is_get() && state == ModelState::Instantiated {
                    continue; // illegal in this state whatever the arguments: fmi2_state_machine
                }
                for bad in BAD_ARGUMENTS {
                    let h = instance_in(&api, kind, state);
                    let own = acc.own_variable(kind).map(|n| h.vr(n)).unwrap_or(0);
                    let (c, vr, null_values) = match bad {
                        BadArgument::NullComponent => (null_mut(), own, false),
                        BadArgument::NullValueReferences => (h.c, own, false),
                        BadArgument::NullValues => (h.c, own, true),
                        BadArgument::ValueReferenceOutOfRange => (h.c, u32::MAX, false),
                        BadArgument::ValueReferenceOfWrongType => {
                            (h.c, h.vr(acc.foreign_variable()), false)
                        }
                        BadArgument::ValueReferenceOfTheOtherModel => {
                            (h.c, other_models_vr(kind), false)
                        }
                    };
                    let vrs = [vr];
                    let vr_ptr = if bad == BadArgument::NullValueReferences {
                        null()
                    } else {
                        vrs.as_ptr()
                    };
                    let before = h.serialized_state();
                    let status = acc.call(&h, c, vr_ptr, 1, null_values);
                    cases += 1;
                    let msgs = h.messages();
                    let problem = if status != fmi2Status::fmi2Error {
                        Some(format!("status {status:?}"))
                    } else if bad != BadArgument::NullComponent && msgs.is_empty() {
                        Some("no log message".to_string())
                    } else if h.serialized_state() != before {
                        Some("the failed call changed the instance".to_string())
                    } else {
                        None
                    };
                    if let Some(p) = problem {
                        failures.push(format!("{kind:?} {state:?} {acc:?} {bad:?}: {p} {msgs:?}"));
                    }
                }
                // nvr = 0 with NULL arrays is a valid empty call
                let h = instance_in(&api, kind, state);
                cases += 1;
                let st = acc.call(&h, h.c, null(), 0, true);
                if st != fmi2Status::fmi2OK {
                    failures.push(format!(
                        "{kind:?} {state:?} {acc:?} nvr=0: {st:?} {:?}",
                        h.messages()
                    ));
                }
            }
        }
    }
    eprintln!("{cases} bad-argument cases");
    assert!(cases >= 250, "{cases}");
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// Every settable Real of `kind`: (name, value reference, causality, variability).
fn settable_reals(kind: ModelKind) -> Vec<(&'static str, u32, Causality, Variability)> {
    model_variables(kind)
        .filter(|v| matches!(v.access, Access::Real { set: Some(_), .. }))
        .map(|v| (v.name, v.value_reference, v.causality, v.variability))
        .collect()
}

#[test]
fn every_settable_real_rejects_nan_and_infinity_by_name_without_effect() {
    let api = api();
    let mut cases = 0;
    for kind in ModelKind::ALL {
        for (name, vr, causality, _) in settable_reals(kind) {
            let states: &[ModelState] = if causality == Causality::Input {
                &[ModelState::InitializationMode, ModelState::StepComplete]
            } else {
                &[ModelState::InitializationMode]
            };
            for &state in states {
                let h = instance_in(&api, kind, state);
                for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                    let before = h.get_real(&[name]);
                    let st = unsafe { (api.fmi2SetReal)(h.c, &vr, 1, &bad) };
                    cases += 1;
                    assert_eq!(st, fmi2Status::fmi2Error, "{kind:?} {name} = {bad}");
                    let msg = h.last_message();
                    assert!(
                        msg.contains(name) && msg.contains("finite"),
                        "{name}: {msg}"
                    );
                    assert_eq!(h.get_real(&[name]), before, "{name} changed");
                    h.clear_log();
                }
            }
        }
    }
    eprintln!("{cases} non-finite value cases");
    assert!(cases > 100, "{cases}");
}

#[test]
fn every_fixed_parameter_set_after_initialization_is_rejected_by_name() {
    let api = api();
    let mut cases = 0;
    for kind in ModelKind::ALL {
        let h = instance_in(&api, kind, ModelState::StepComplete);
        for v in model_variables(kind) {
            if v.causality != Causality::Parameter || v.variability != Variability::Fixed {
                continue;
            }
            let st = match v.access {
                Access::Real { .. } => unsafe {
                    (api.fmi2SetReal)(h.c, &v.value_reference, 1, &1.0)
                },
                Access::Integer { .. } => unsafe {
                    (api.fmi2SetInteger)(h.c, &v.value_reference, 1, &1)
                },
            };
            cases += 1;
            assert_eq!(st, fmi2Status::fmi2Error, "{kind:?} {}", v.name);
            let msg = h.last_message();
            assert!(
                msg.contains(v.name) && msg.contains("fixed parameter"),
                "{msg}"
            );
            h.clear_log();
        }
        assert_eq!(
            h.step(0.0, H),
            fmi2Status::fmi2OK,
            "the rejections had no effect"
        );
    }
    eprintln!("{cases} fixed-parameter-after-initialization cases");
    assert!(cases > 50, "{cases}");
}

#[test]
fn non_utf8_strings_get_a_defined_answer() {
    let api = api();
    let h = Host::new(&api, ModelKind::RollingBearing, "utf8");
    let bad: &[u8] = b"\xff\xfe\x80bearing\0";
    let bad_ptr = bad.as_ptr() as *const c_char;
    // a category that is not UTF-8 cannot name one of ours
    let cats = [bad_ptr];
    let st = unsafe { (api.fmi2SetDebugLogging)(h.c, fmi2True, 1, cats.as_ptr()) };
    assert_eq!(st, fmi2Status::fmi2Error);
    assert!(
        h.last_message().contains("categories[0]"),
        "{}",
        h.last_message()
    );
    // nor can a GUID
    let c = unsafe {
        (api.fmi2Instantiate)(
            c"x".as_ptr(),
            fmi2Type::fmi2CoSimulation,
            bad_ptr,
            null(),
            h.callbacks(),
            0,
            0,
        )
    };
    assert!(c.is_null());
    assert!(!h.last_message().is_empty());
    // an instance name is only echoed back in log messages: taken with replacement characters
    let guid = std::ffi::CString::new(ModelKind::RollingBearing.guid()).unwrap();
    let c = unsafe {
        (api.fmi2Instantiate)(
            bad_ptr,
            fmi2Type::fmi2CoSimulation,
            guid.as_ptr(),
            bad_ptr,
            h.callbacks(),
            0,
            0,
        )
    };
    assert!(!c.is_null(), "{:?}", h.messages());
    unsafe {
        assert_eq!((api.fmi2EnterInitializationMode)(c), fmi2Status::fmi2OK);
        assert_eq!((api.fmi2FreeInstance)(c), ());
    }
    // a string value for a String variable: the models have none, so the reference is unknown
    let vr = [0u32];
    let vals = [bad_ptr];
    let st = unsafe { (api.fmi2SetString)(h.c, vr.as_ptr(), 1, vals.as_ptr()) };
    assert_eq!(st, fmi2Status::fmi2Error);
    assert!(!h.last_message().is_empty());
}

/// When an absurd value is caught.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Caught {
    /// fmi2ExitInitializationMode fails and the instance is in Error.
    AtInitialization,
    /// fmi2DoStep refuses the step; the instance stays in StepComplete and steps on once the
    /// value is taken back.
    AtTheStep,
    /// A step starts but the physics cannot continue: fmi2DoStep fails, the instance is in Error.
    DuringTheStep,
}

struct Absurd {
    kind: ModelKind,
    name: &'static str,
    value: f64,
    caught: Caught,
    /// Words the message must contain.
    reason: &'static str,
}

fn absurd_values() -> Vec<Absurd> {
    use Caught::*;
    use ModelKind::{BearingElement as BE, RollingBearing as RB};
    let a = |kind, name, value, caught, reason| Absurd {
        kind,
        name,
        value,
        caught,
        reason,
    };
    vec![
        a(RB, "load.y", 1e9, AtInitialization, "load"),
        a(RB, "load.x", -1e9, AtInitialization, "load"),
        a(RB, "load.y", 1e9, AtTheStep, "load"),
        a(RB, "load.x", 1e300, AtTheStep, "load"),
        a(RB, "shaft.speed", 1e5, AtInitialization, "shaft.speed"),
        a(RB, "shaft.speed", -1e5, AtTheStep, "shaft.speed"),
        a(BE, "shaft.speed", 1e5, AtTheStep, "shaft.speed"),
        a(BE, "journal.x", 1.0, AtTheStep, "journal"),
        a(BE, "journal.y", -1e-3, AtTheStep, "journal"),
        a(
            RB,
            "bearing.radial_clearance",
            0.01,
            AtInitialization,
            "bearing.radial_clearance",
        ),
        a(
            BE,
            "bearing.radial_clearance",
            1.0,
            AtInitialization,
            "bearing.radial_clearance",
        ),
        a(
            RB,
            "solver.max_step",
            1e-300,
            AtInitialization,
            "solver.max_step",
        ),
        a(
            BE,
            "slip.amplitude",
            1e3,
            AtInitialization,
            "slip.amplitude",
        ),
        a(
            RB,
            "material.youngs_modulus",
            1e300,
            DuringTheStep,
            "non-finite",
        ),
        a(
            RB,
            "unbalance.mass_eccentricity",
            1.0,
            DuringTheStep,
            "contact deflection",
        ),
        // (solver.rel_tol = 1e-300 is raised to the 100·eps floor: tests/suite/fmi2_host.rs)
        a(
            RB,
            "outer.mass",
            1e-300,
            DuringTheStep,
            "step size underflow",
        ),
        a(RB, "contact.stiffness", 1e300, DuringTheStep, "non-finite"),
    ]
}

#[test]
fn absurd_finite_values_get_a_defined_status_and_a_reason_promptly() {
    let api = api();
    for case in absurd_values() {
        let label = format!("{:?} {} = {:e}", case.kind, case.name, case.value);
        let h = Host::new(&api, case.kind, "absurd");
        assert_eq!(h.setup(None), fmi2Status::fmi2OK);
        let good = if case.caught == Caught::AtTheStep {
            h.initialize();
            let good = h.get_real(&[case.name])[0];
            assert_eq!(
                h.set_real(&[case.name], &[case.value]),
                fmi2Status::fmi2OK,
                "{label}"
            );
            Some(good)
        } else {
            assert_eq!(
                h.set_real(&[case.name], &[case.value]),
                fmi2Status::fmi2OK,
                "{label}"
            );
            unsafe { assert_eq!((api.fmi2EnterInitializationMode)(h.c), fmi2Status::fmi2OK) };
            None
        };
        h.clear_log();
        let started = Instant::now();
        let status = match case.caught {
            Caught::AtInitialization => unsafe { (api.fmi2ExitInitializationMode)(h.c) },
            Caught::AtTheStep => h.step(0.0, H),
            Caught::DuringTheStep => {
                unsafe {
                    assert_eq!(
                        (api.fmi2ExitInitializationMode)(h.c),
                        fmi2Status::fmi2OK,
                        "{label}: {:?}",
                        h.messages()
                    )
                };
                // step on until it fails: it must, within a few milliseconds of simulated time
                let mut t = 0.0;
                let mut st = fmi2Status::fmi2OK;
                for k in 1..=200 {
                    st = h.step(t, H);
                    if st != fmi2Status::fmi2OK {
                        break;
                    }
                    t = k as f64 * H;
                }
                st
            }
        };
        let elapsed = started.elapsed();
        assert_eq!(status, fmi2Status::fmi2Error, "{label}: {:?}", h.messages());
        // 200 steps of 20 µs take ≈ 10 ms of CPU; a second means something spins
        assert!(
            elapsed < Duration::from_secs(1),
            "{label}: took {elapsed:?}"
        );
        let msg = h.last_message();
        assert!(
            msg.contains(case.reason),
            "{label}: '{msg}' lacks '{}'",
            case.reason
        );
        let expected_state = match case.caught {
            Caught::AtTheStep => ModelState::StepComplete,
            _ => ModelState::Error,
        };
        assert_eq!(h.machine_state(), expected_state, "{label}");
        if let Some(good) = good {
            assert_eq!(h.set_real(&[case.name], &[good]), fmi2Status::fmi2OK);
            assert_eq!(
                h.step(0.0, H),
                fmi2Status::fmi2OK,
                "{label}: {:?}",
                h.messages()
            );
        } else {
            // fmi2Reset leads out of Error, back to the defaults
            unsafe { assert_eq!((api.fmi2Reset)(h.c), fmi2Status::fmi2OK) };
            h.initialize();
            assert_eq!(h.step(0.0, H), fmi2Status::fmi2OK, "{label} after reset");
        }
    }
}

/// Status and last message of fmi2GetReal on `names`, without asserting OK.
fn try_get_real(h: &Host, names: &[&str]) -> (fmi2Status, String) {
    let vrs: Vec<_> = names.iter().map(|n| h.vr(n)).collect();
    let mut out = vec![0.0; vrs.len()];
    h.clear_log();
    let st = unsafe { (h.api.fmi2GetReal)(h.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
    (st, h.last_message())
}

#[test]
fn feedthrough_outputs_and_derivatives_of_a_journal_beyond_validity_are_fmi2_error() {
    // They were −448 kN (1 mm into the housing) and NaN (1e300 m) with fmi2OK: an implicit
    // master reads them while it iterates, before any fmi2DoStep could reject the input.
    let api = api();
    let h = Host::new(&api, ModelKind::BearingElement, "feedthrough");
    assert_eq!(h.set_real(&["journal.y"], &[3e-6]), fmi2Status::fmi2OK);
    h.initialize();
    assert_eq!(h.step(0.0, H), fmi2Status::fmi2OK);
    let (fx, fy) = (h.vr("journal.fx"), h.vr("journal.fy"));
    let (jx, jy) = (h.vr("journal.x"), h.vr("journal.y"));
    for (name, value) in [("journal.y", -1e-3), ("journal.x", 1e300)] {
        assert_eq!(h.set_real(&[name], &[value]), fmi2Status::fmi2OK);
        for outputs in [&["journal.fx"][..], &["journal.fy", "contact.fx"][..]] {
            let (st, msg) = try_get_real(&h, outputs);
            assert_eq!(st, fmi2Status::fmi2Error, "{name} = {value}: {outputs:?}");
            assert!(msg.contains("journal") && msg.contains("invalid"), "{msg}");
        }
        let mut d = [0.0; 2];
        h.clear_log();
        let st = unsafe {
            (api.fmi2GetDirectionalDerivative)(
                h.c,
                [fx, fy].as_ptr(),
                2,
                [jx, jy].as_ptr(),
                2,
                [1.0, 0.0].as_ptr(),
                d.as_mut_ptr(),
            )
        };
        assert_eq!(st, fmi2Status::fmi2Error, "{name} = {value}: derivatives");
        assert!(h.last_message().contains("journal"), "{}", h.last_message());
        // The sensor does not follow the journal at once: still readable.
        assert!(h.get_real(&["sensor.ay"])[0].is_finite());
        assert_eq!(h.machine_state(), ModelState::StepComplete);
        assert_eq!(
            h.set_real(&[name], &[if name == "journal.y" { 3e-6 } else { 0.0 }]),
            fmi2Status::fmi2OK
        );
        assert!(h.get_real(&["journal.fy"])[0].is_finite());
    }
}

#[test]
fn a_directional_derivative_that_overflows_is_fmi2_error_not_infinity() {
    // A seed of 1e308 m times a contact stiffness of order 1e8 N/m overflowed to -inf and was
    // handed to the host with fmi2OK (FMI 3 refuses it the same way).
    let api = api();
    let h = Host::new(&api, ModelKind::BearingElement, "overflow");
    assert_eq!(h.set_real(&["journal.y"], &[-3e-6]), fmi2Status::fmi2OK);
    h.initialize();
    let (fy, jy) = (h.vr("journal.fy"), h.vr("journal.y"));
    let mut d = [0.0];
    h.clear_log();
    let st = unsafe {
        (api.fmi2GetDirectionalDerivative)(
            h.c,
            [fy].as_ptr(),
            1,
            [jy].as_ptr(),
            1,
            [1e308].as_ptr(),
            d.as_mut_ptr(),
        )
    };
    assert_eq!(st, fmi2Status::fmi2Error, "dvUnknown {d:?}");
    let msg = h.last_message();
    assert!(
        msg.contains("dvUnknown[0]") && msg.contains("not finite"),
        "{msg}"
    );
    // An ordinary seed still works afterwards.
    let st = unsafe {
        (api.fmi2GetDirectionalDerivative)(
            h.c,
            [fy].as_ptr(),
            1,
            [jy].as_ptr(),
            1,
            [1.0].as_ptr(),
            d.as_mut_ptr(),
        )
    };
    assert_eq!(st, fmi2Status::fmi2OK);
    assert!(d[0].is_finite() && d[0] != 0.0, "{d:?}");
}

#[test]
fn a_misaligned_fmu_state_pointer_is_called_misaligned() {
    // It was reported as "FMUstate is NULL".
    let api = api();
    let h = Host::new(&api, ModelKind::RollingBearing, "misaligned");
    h.initialize();
    let mut buffer = [0u64; 4];
    let misaligned = unsafe { buffer.as_mut_ptr().cast::<u8>().add(1) }.cast::<fmi2FMUstate>();
    h.clear_log();
    assert_eq!(
        unsafe { (api.fmi2GetFMUstate)(h.c, misaligned) },
        fmi2Status::fmi2Error
    );
    let msg = h.last_message();
    assert!(msg.contains("misaligned") && !msg.contains("NULL"), "{msg}");
    assert_eq!(buffer, [0; 4], "nothing written");
}

#[test]
fn a_log_category_switched_off_with_logging_off_stays_silent() {
    // fmi2SetDebugLogging(c, fmi2False, 1, {"logStatusError"}) returned OK, but errors were
    // still logged (with debug logging off every status category counted as on).
    let api = api();
    let h = Host::new(&api, ModelKind::RollingBearing, "silenced");
    let cats = [c"logStatusError".as_ptr()];
    assert_eq!(
        unsafe { (api.fmi2SetDebugLogging)(h.c, fmi2False, 1, cats.as_ptr()) },
        fmi2Status::fmi2OK
    );
    h.clear_log();
    // fmi2DoStep before initialization: an illegal call sequence, fmi2Error.
    assert_eq!(h.step(0.0, H), fmi2Status::fmi2Error);
    assert!(h.messages().is_empty(), "{:?}", h.messages());
    // No categories: all of them are on again.
    assert_eq!(
        unsafe { (api.fmi2SetDebugLogging)(h.c, fmi2False, 0, null()) },
        fmi2Status::fmi2OK
    );
    assert_eq!(h.step(0.0, H), fmi2Status::fmi2Error);
    assert!(h.last_message().contains("illegal call sequence"));
}
