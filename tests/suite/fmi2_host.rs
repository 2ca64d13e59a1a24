//! A Rust host (libloading) drives the cdylib through the C API: values, parameter rules, FMU
//! states, directional derivatives, bad arguments, and equality with the physics core.

use crate::fmu_host;

use bearing_fmu::fmi2::types::*;
use bearing_fmu::model::{Inputs, ModelKind, Params, Simulation, Values, variables};
use fmu_host::{Api, Host, cdylib_path};
use std::ffi::CString;
use std::ptr::{null, null_mut};

const H: f64 = 1.0 / 51200.0;

fn api() -> Api {
    Api::load(&cdylib_path())
}

/// The step sizes a host on the grid t_k = k·h passes.
fn grid_step(k: u64) -> (f64, f64) {
    let t = k as f64 * H;
    (t, (k + 1) as f64 * H - t)
}

/// An initialized RollingBearing FMU with an outer-race fault, its parameters, and the core
/// simulation of the same parameters, both at t = 0.
fn faulty_rig_and_core<'a>(api: &'a Api, name: &str) -> (Host<'a>, Params, Simulation) {
    let h = Host::new(api, ModelKind::RollingBearing, name);
    assert_eq!(h.set_integer(&["fault.location"], &[1]), fmi2Status::fmi2OK);
    h.initialize();
    let params = Params {
        fault_location: 1,
        ..Params::default()
    };
    let sim = Simulation::new(
        ModelKind::RollingBearing,
        &params,
        &Inputs::default(),
        0.0,
        None,
    )
    .unwrap();
    (h, params, sim)
}

#[test]
fn rolling_bearing_matches_the_core_bit_for_bit() {
    let api = api();
    let (h, params, mut sim) = faulty_rig_and_core(&api, "rig");
    let names: Vec<&str> = variables::model_variables(ModelKind::RollingBearing)
        .filter(|v| v.is_real() && v.causality == variables::Causality::Output)
        .map(|v| v.name)
        .collect();
    let mut inputs = Inputs::default();
    for k in 0..200 {
        if k == 100 {
            inputs.load_y_n = 80.0;
            inputs.shaft_speed_rad_s = 170.0;
            assert_eq!(
                h.set_real(&["load.y", "shaft.speed"], &[80.0, 170.0]),
                fmi2Status::fmi2OK
            );
        }
        let (t, dt) = grid_step(k);
        assert_eq!(h.step(t, dt), fmi2Status::fmi2OK, "{}", h.last_message());
        sim.do_step(&inputs, dt).unwrap();
        let mut v = Values {
            params: params.clone(),
            inputs,
            outputs: sim.outputs(&inputs),
        };
        v.inputs = inputs;
        let fmu = h.get_real(&names);
        for (name, got) in names.iter().zip(fmu) {
            let var = variables::by_name(ModelKind::RollingBearing, name).unwrap();
            let variables::Access::Real { get, .. } = var.access else {
                unreachable!()
            };
            assert_eq!(got.to_bits(), get(&v).to_bits(), "{name} at step {k}");
        }
    }
}

#[test]
fn outputs_are_readable_in_initialization_mode_and_parameters_fixed_afterwards() {
    let api = api();
    let h = Host::new(&api, ModelKind::RollingBearing, "rig");
    assert_eq!(h.setup(None), fmi2Status::fmi2OK);
    unsafe { assert_eq!((api.fmi2EnterInitializationMode)(h.c), fmi2Status::fmi2OK) };
    let k = h.get_real(&["contact.stiffness_used"])[0];
    assert!((k - 5.154e9).abs() / 5.154e9 < 0.01, "K = {k}");
    // parameters may still change in initialization mode, and the calculated parameter follows
    assert_eq!(
        h.set_real(&["contact.stiffness"], &[7e9]),
        fmi2Status::fmi2OK
    );
    assert_eq!(h.get_real(&["contact.stiffness_used"])[0], 7e9);
    unsafe { assert_eq!((api.fmi2ExitInitializationMode)(h.c), fmi2Status::fmi2OK) };
    // a fixed parameter after initialization: fmi2Error naming it, and nothing changed
    assert_eq!(
        h.set_real(&["contact.stiffness"], &[8e9]),
        fmi2Status::fmi2Error
    );
    assert!(
        h.last_message().contains("contact.stiffness"),
        "{}",
        h.last_message()
    );
    assert_eq!(h.get_real(&["contact.stiffness"])[0], 7e9);
    // outputs and calculated parameters are never settable
    assert_eq!(h.set_real(&["sensor.ay"], &[1.0]), fmi2Status::fmi2Error);
    assert_eq!(
        h.set_real(&["contact.stiffness_used"], &[1.0]),
        fmi2Status::fmi2Error
    );
    // inputs are, and the instance is still usable after the rejected calls
    assert_eq!(h.set_real(&["load.y"], &[60.0]), fmi2Status::fmi2OK);
    assert_eq!(h.step(0.0, H), fmi2Status::fmi2OK, "{}", h.last_message());
}

#[test]
fn invalid_parameters_fail_initialization_naming_the_variable_and_range() {
    let api = api();
    for (name, value, range) in [
        ("bearing.ball_diameter", -1.0, "> 0"),
        ("material.poisson_ratio", 0.7, "(0, 0.5)"),
        ("solver.max_step", 0.0, ">= 1e-9"),
    ] {
        let h = Host::new(&api, ModelKind::BearingElement, "bad");
        assert_eq!(h.set_real(&[name], &[value]), fmi2Status::fmi2OK);
        assert_eq!(h.setup(None), fmi2Status::fmi2OK);
        unsafe {
            assert_eq!((api.fmi2EnterInitializationMode)(h.c), fmi2Status::fmi2OK);
            assert_eq!((api.fmi2ExitInitializationMode)(h.c), fmi2Status::fmi2Error);
        }
        let msg = h.last_message();
        assert!(msg.contains(name) && msg.contains(range), "{name}: {msg}");
        // fmi2Reset leads out of the Error state
        unsafe { assert_eq!((api.fmi2Reset)(h.c), fmi2Status::fmi2OK) };
        h.initialize();
    }
}

#[test]
fn bad_values_and_null_pointers_are_rejected_without_effect() {
    let api = api();
    let h = Host::new(&api, ModelKind::RollingBearing, "bad-values");
    // non-finite values, unknown enumeration items, wrong types and unknown references
    assert_eq!(h.set_real(&["load.y"], &[f64::NAN]), fmi2Status::fmi2Error);
    assert_eq!(
        h.set_real(&["shaft.speed"], &[f64::INFINITY]),
        fmi2Status::fmi2Error
    );
    assert_eq!(
        h.set_integer(&["fault.location"], &[9]),
        fmi2Status::fmi2Error
    );
    assert!(h.last_message().contains("fault.location"));
    unsafe {
        let vr = [h.vr("bearing.n_balls")];
        assert_eq!(
            (api.fmi2SetReal)(h.c, vr.as_ptr(), 1, [3.0].as_ptr()),
            fmi2Status::fmi2Error
        );
        let vr = [9999u32];
        assert_eq!(
            (api.fmi2SetReal)(h.c, vr.as_ptr(), 1, [3.0].as_ptr()),
            fmi2Status::fmi2Error
        );
        assert_eq!(
            (api.fmi2SetBoolean)(h.c, vr.as_ptr(), 1, [1].as_ptr()),
            fmi2Status::fmi2Error
        );
        let s = [c"x".as_ptr()];
        assert_eq!(
            (api.fmi2SetString)(h.c, vr.as_ptr(), 1, s.as_ptr()),
            fmi2Status::fmi2Error
        );
        // NULL arrays with elements announced
        assert_eq!(
            (api.fmi2SetReal)(h.c, null(), 1, [3.0].as_ptr()),
            fmi2Status::fmi2Error
        );
        let vr = [h.vr("load.y")];
        assert_eq!(
            (api.fmi2SetReal)(h.c, vr.as_ptr(), 1, null()),
            fmi2Status::fmi2Error
        );
        // a batch with one bad entry changes nothing
        let vrs = [h.vr("load.x"), h.vr("load.y")];
        assert_eq!(
            (api.fmi2SetReal)(h.c, vrs.as_ptr(), 2, [5.0, f64::NAN].as_ptr()),
            fmi2Status::fmi2Error
        );
        // NULL component
        assert_eq!(
            (api.fmi2SetReal)(null_mut(), vrs.as_ptr(), 2, [5.0, 1.0].as_ptr()),
            fmi2Status::fmi2Error
        );
        assert_eq!(
            (api.fmi2DoStep)(null_mut(), 0.0, H, 1),
            fmi2Status::fmi2Error
        );
        (api.fmi2FreeInstance)(null_mut());
    }
    h.initialize();
    assert_eq!(h.get_real(&["load.x", "load.y"]), [0.0, 50.0]);
    unsafe {
        let vr = [h.vr("sensor.ay")];
        assert_eq!(
            (api.fmi2GetReal)(h.c, vr.as_ptr(), 1, null_mut()),
            fmi2Status::fmi2Error
        );
        assert_eq!(
            (api.fmi2GetFMUstate)(h.c, null_mut()),
            fmi2Status::fmi2Error
        );
        assert_eq!(
            (api.fmi2SetFMUstate)(h.c, null_mut()),
            fmi2Status::fmi2Error
        );
        let mut foreign = 0x1234usize as fmi2FMUstate;
        assert_eq!(
            (api.fmi2FreeFMUstate)(h.c, &mut foreign),
            fmi2Status::fmi2Error
        );
        assert_eq!((api.fmi2SetFMUstate)(h.c, foreign), fmi2Status::fmi2Error);
    }
    // step checks: h > 0, the current time, the stop time
    assert_eq!(h.step(0.0, 0.0), fmi2Status::fmi2Error);
    assert_eq!(h.step(0.0, -H), fmi2Status::fmi2Error);
    assert_eq!(h.step(0.0, f64::NAN), fmi2Status::fmi2Error);
    assert_eq!(h.step(0.5, H), fmi2Status::fmi2Error);
    assert!(
        h.last_message()
            .contains("differs from the instance's time"),
        "{}",
        h.last_message()
    );
    assert_eq!(
        h.step(1e-13, H),
        fmi2Status::fmi2OK,
        "within the time tolerance: {}",
        h.last_message()
    );
}

#[test]
fn stop_time_is_enforced() {
    let api = api();
    let h = Host::new(&api, ModelKind::BearingElement, "stop");
    assert_eq!(h.setup(Some(2.0 * H)), fmi2Status::fmi2OK);
    unsafe {
        assert_eq!((api.fmi2EnterInitializationMode)(h.c), fmi2Status::fmi2OK);
        assert_eq!((api.fmi2ExitInitializationMode)(h.c), fmi2Status::fmi2OK);
    }
    assert_eq!(h.step(0.0, H), fmi2Status::fmi2OK);
    assert_eq!(h.step(H, 2.0 * H), fmi2Status::fmi2Error);
    assert!(h.last_message().contains("stop time"));
    assert_eq!(h.step(H, H), fmi2Status::fmi2OK);
}

#[test]
fn instantiate_rejects_wrong_guid_type_and_name_with_a_logged_reason() {
    let api = api();
    let ok = Host::new(&api, ModelKind::RollingBearing, "ok");
    let callbacks = ok.callbacks();
    let guid = CString::new(ModelKind::RollingBearing.guid()).unwrap();
    let cases: [(&std::ffi::CStr, fmi2Type, *const std::ffi::c_char, &str); 4] = [
        (
            c"x",
            fmi2Type::fmi2CoSimulation,
            c"{not-a-guid}".as_ptr(),
            "unknown GUID",
        ),
        (c"x", fmi2Type::fmi2CoSimulation, null(), "fmuGUID is NULL"),
        (
            c"x",
            fmi2Type::fmi2ModelExchange,
            guid.as_ptr(),
            "Co-Simulation only",
        ),
        (
            c"",
            fmi2Type::fmi2CoSimulation,
            guid.as_ptr(),
            "instanceName",
        ),
    ];
    for (name, ty, g, reason) in cases {
        ok.clear_log();
        let c = unsafe { (api.fmi2Instantiate)(name.as_ptr(), ty, g, null(), callbacks, 0, 0) };
        assert!(c.is_null(), "{reason}");
        assert!(
            ok.last_message().contains(reason),
            "{reason}: {:?}",
            ok.messages()
        );
    }
    let c = unsafe {
        (api.fmi2Instantiate)(
            c"x".as_ptr(),
            fmi2Type(7),
            guid.as_ptr(),
            null(),
            callbacks,
            0,
            0,
        )
    };
    assert!(c.is_null());
    let c = unsafe {
        (api.fmi2Instantiate)(
            c"x".as_ptr(),
            fmi2Type::fmi2CoSimulation,
            guid.as_ptr(),
            null(),
            null(),
            0,
            0,
        )
    };
    assert!(c.is_null(), "no callbacks");
}

#[test]
fn fmu_state_restores_and_reproduces_the_run_bit_for_bit() {
    let api = api();
    let h = Host::new(&api, ModelKind::RollingBearing, "states");
    assert_eq!(h.set_integer(&["fault.location"], &[2]), fmi2Status::fmi2OK);
    assert_eq!(
        h.set_real(&["sensor.noise_rms"], &[0.5]),
        fmi2Status::fmi2OK
    );
    h.initialize();
    for k in 0..50 {
        let (t, dt) = grid_step(k);
        assert_eq!(h.step(t, dt), fmi2Status::fmi2OK);
    }
    let mut saved: fmi2FMUstate = null_mut();
    unsafe { assert_eq!((api.fmi2GetFMUstate)(h.c, &mut saved), fmi2Status::fmi2OK) };
    let bytes = h.serialized_state();
    let run = |from: u64| -> Vec<u64> {
        (from..from + 100)
            .flat_map(|k| {
                let (t, dt) = grid_step(k);
                assert_eq!(h.step(t, dt), fmi2Status::fmi2OK, "{}", h.last_message());
                h.get_real(&["sensor.ay", "sensor.ax", "contact.fy"])
                    .into_iter()
                    .map(f64::to_bits)
            })
            .collect()
    };
    let first = run(50);
    unsafe { assert_eq!((api.fmi2SetFMUstate)(h.c, saved), fmi2Status::fmi2OK) };
    assert_eq!(run(50), first, "restored state");
    // through the serialized bytes, into a second instance
    let other = Host::new(&api, ModelKind::RollingBearing, "other");
    let mut s: fmi2FMUstate = null_mut();
    unsafe {
        assert_eq!(
            (api.fmi2DeSerializeFMUstate)(other.c, bytes.as_ptr().cast(), bytes.len(), &mut s),
            fmi2Status::fmi2OK
        );
        assert_eq!((api.fmi2SetFMUstate)(other.c, s), fmi2Status::fmi2OK);
        assert_eq!((api.fmi2FreeFMUstate)(other.c, &mut s), fmi2Status::fmi2OK);
    }
    let replay: Vec<u64> = (50..150)
        .flat_map(|k| {
            let (t, dt) = grid_step(k);
            assert_eq!(other.step(t, dt), fmi2Status::fmi2OK);
            other
                .get_real(&["sensor.ay", "sensor.ax", "contact.fy"])
                .into_iter()
                .map(f64::to_bits)
        })
        .collect();
    assert_eq!(replay, first, "deserialized state in another instance");
    // overwriting an existing state in place, then freeing it
    unsafe {
        assert_eq!((api.fmi2GetFMUstate)(h.c, &mut saved), fmi2Status::fmi2OK);
        assert_eq!((api.fmi2FreeFMUstate)(h.c, &mut saved), fmi2Status::fmi2OK);
        assert!(saved.is_null());
    }
}

/// Truncated, garbled and foreign serialized states: tests/suite/fmi2_state_corruption.rs (property
/// tests). Here: the host's buffer for fmi2SerializeFMUstate is too small.
#[test]
fn serializing_into_a_too_small_buffer_is_an_error() {
    let api = api();
    let h = Host::new(&api, ModelKind::BearingElement, "small");
    h.initialize();
    unsafe {
        let mut st: fmi2FMUstate = null_mut();
        assert_eq!((api.fmi2GetFMUstate)(h.c, &mut st), fmi2Status::fmi2OK);
        let mut small = vec![0u8; 16];
        assert_eq!(
            (api.fmi2SerializeFMUstate)(h.c, st, small.as_mut_ptr().cast(), small.len()),
            fmi2Status::fmi2Error
        );
        assert!(
            h.last_message().contains("too small"),
            "{}",
            h.last_message()
        );
        assert_eq!((api.fmi2FreeFMUstate)(h.c, &mut st), fmi2Status::fmi2OK);
    }
    assert_eq!(h.step(0.0, H), fmi2Status::fmi2OK);
}

fn directional(h: &Host, unknowns: &[&str], knowns: &[&str], dv: &[f64]) -> (fmi2Status, Vec<f64>) {
    let u: Vec<_> = unknowns.iter().map(|n| h.vr(n)).collect();
    let k: Vec<_> = knowns.iter().map(|n| h.vr(n)).collect();
    let mut out = vec![f64::NAN; u.len()];
    let st = unsafe {
        (h.api.fmi2GetDirectionalDerivative)(
            h.c,
            u.as_ptr(),
            u.len(),
            k.as_ptr(),
            k.len(),
            dv.as_ptr(),
            out.as_mut_ptr(),
        )
    };
    (st, out)
}

#[test]
fn bearing_element_directional_derivatives_match_finite_differences() {
    let api = api();
    let h = Host::new(&api, ModelKind::BearingElement, "jacobian");
    let (x0, y0) = (0.3e-6, 2.0e-6);
    assert_eq!(
        h.set_real(&["journal.x", "journal.y"], &[x0, y0]),
        fmi2Status::fmi2OK
    );
    h.initialize();
    for k in 0..20 {
        let (t, dt) = grid_step(k);
        assert_eq!(h.step(t, dt), fmi2Status::fmi2OK);
    }
    let forces = ["journal.fx", "journal.fy"];
    let mut jac = [[0.0; 2]; 2];
    for (c, name) in ["journal.x", "journal.y"].iter().enumerate() {
        let (st, col) = directional(&h, &forces, &[name], &[1.0]);
        assert_eq!(st, fmi2Status::fmi2OK, "{}", h.last_message());
        jac[0][c] = col[0];
        jac[1][c] = col[1];
    }
    // central differences through fmi2SetReal / fmi2GetReal (direct feedthrough)
    let d = 1e-10;
    for (c, name) in ["journal.x", "journal.y"].iter().enumerate() {
        let base = [x0, y0][c];
        assert_eq!(h.set_real(&[name], &[base + d]), fmi2Status::fmi2OK);
        let plus = h.get_real(&forces);
        assert_eq!(h.set_real(&[name], &[base - d]), fmi2Status::fmi2OK);
        let minus = h.get_real(&forces);
        assert_eq!(h.set_real(&[name], &[base]), fmi2Status::fmi2OK);
        for r in 0..2 {
            let fd = (plus[r] - minus[r]) / (2.0 * d);
            let scale = jac[0][0].abs().max(jac[1][1].abs());
            assert!(
                (fd - jac[r][c]).abs() <= 1e-4 * scale,
                "d{}/d{name}: analytic {} vs fd {fd}",
                forces[r],
                jac[r][c]
            );
        }
    }
    assert!(
        jac[1][1] < 0.0,
        "a pushed-down journal is pushed back: {jac:?}"
    );
    // velocity terms are zero, directions add up linearly, contact.f = -journal.f
    let (st, v) = directional(&h, &forces, &["journal.vx", "journal.vy"], &[1.0, 1.0]);
    assert_eq!((st, v), (fmi2Status::fmi2OK, vec![0.0, 0.0]));
    let (_, comb) = directional(
        &h,
        &["journal.fy", "contact.fy"],
        &["journal.x", "journal.y"],
        &[2.0, -3.0],
    );
    assert_eq!(comb[0], 2.0 * jac[1][0] + -3.0 * jac[1][1]);
    assert_eq!(comb[1], -comb[0]);
    // outputs without direct dependency have zero partials; frequencies follow the speed
    let (_, z) = directional(&h, &["resonator.y"], &["journal.y"], &[1.0]);
    assert_eq!(z, [0.0]);
    let (st, f) = directional(&h, &["freq.bpfo"], &["shaft.speed"], &[1.0]);
    assert_eq!(st, fmi2Status::fmi2OK);
    let bpfo = h.get_real(&["freq.bpfo", "shaft.speed"]);
    assert!(
        (f[0] - bpfo[0] / bpfo[1]).abs() < 1e-6 * f[0].abs(),
        "{f:?} vs {bpfo:?}"
    );
    // knowns must be inputs, unknowns outputs
    assert_eq!(
        directional(&h, &forces, &["outer.mass"], &[1.0]).0,
        fmi2Status::fmi2Error
    );
    assert_eq!(
        directional(&h, &["journal.x"], &["journal.y"], &[1.0]).0,
        fmi2Status::fmi2Error
    );
    // RollingBearing provides none
    let rig = Host::new(&api, ModelKind::RollingBearing, "rig");
    rig.initialize();
    assert_eq!(
        directional(&rig, &["contact.fy"], &["load.y"], &[1.0]).0,
        fmi2Status::fmi2Error
    );
    assert!(rig.last_message().contains("providesDirectionalDerivative"));
}

#[test]
fn outputs_read_one_at_a_time_are_those_of_the_current_step() {
    // The FMU computes an output group (motion, contact, cage, settings) when one of its
    // variables is first read after a step. A group read late, alone, or after steps where only
    // the sensor was read must still be that of the current state: checked against the core
    // stepped alongside, which computes every output at every step.
    let api = api();
    let (h, params, mut sim) = faulty_rig_and_core(&api, "apart");
    let inputs = Inputs::default();
    let outputs: Vec<&variables::Variable> = variables::model_variables(ModelKind::RollingBearing)
        .filter(|v| v.causality == variables::Causality::Output)
        .collect();
    for k in 0..120 {
        let (t, dt) = grid_step(k);
        assert_eq!(h.step(t, dt), fmi2Status::fmi2OK);
        sim.do_step(&inputs, dt).unwrap();
        let core = Values {
            params: params.clone(),
            inputs,
            outputs: sim.outputs(&inputs),
        };
        // two steps in three only the sensor, as a host recording vibration does
        let reads: Vec<&variables::Variable> = if k % 3 != 2 {
            vec![variables::by_name(ModelKind::RollingBearing, "sensor.ay").unwrap()]
        } else {
            // every output, one per call, starting at a different one each time
            (0..outputs.len())
                .map(|i| outputs[(i + k as usize) % outputs.len()])
                .collect()
        };
        for v in reads {
            match v.access {
                variables::Access::Real { get, .. } => {
                    let got = h.get_real(&[v.name])[0];
                    assert_eq!(
                        got.to_bits(),
                        get(&core).to_bits(),
                        "{} at step {k}",
                        v.name
                    );
                }
                variables::Access::Integer { get, .. } => {
                    let got = h.get_integer(&[v.name])[0];
                    assert_eq!(got, get(&core), "{} at step {k}", v.name);
                }
            }
        }
    }
}

#[test]
fn two_instances_are_independent() {
    let api = api();
    let a = Host::new(&api, ModelKind::RollingBearing, "a");
    let b = Host::new(&api, ModelKind::RollingBearing, "b");
    assert_eq!(b.set_integer(&["fault.location"], &[1]), fmi2Status::fmi2OK);
    a.initialize();
    b.initialize();
    let solo = Host::new(&api, ModelKind::RollingBearing, "solo");
    solo.initialize();
    for k in 0..100 {
        let (t, dt) = grid_step(k);
        assert_eq!(a.step(t, dt), fmi2Status::fmi2OK);
        assert_eq!(b.step(t, dt), fmi2Status::fmi2OK);
        assert_eq!(solo.step(t, dt), fmi2Status::fmi2OK);
        assert_eq!(
            a.get_real(&["sensor.ay"])[0].to_bits(),
            solo.get_real(&["sensor.ay"])[0].to_bits()
        );
    }
    assert_ne!(a.get_real(&["sensor.ay"]), b.get_real(&["sensor.ay"]));
}

#[test]
fn log_messages_escape_percent_and_name_the_function() {
    let api = api();
    let h = Host::new(&api, ModelKind::RollingBearing, "100% rig");
    assert_eq!(
        h.set_integer(&["fault.location"], &[42]),
        fmi2Status::fmi2Error
    );
    let m = h.cb.last().unwrap();
    assert_eq!(
        m.instance, "100% rig",
        "the name is an argument, not the format"
    );
    assert_eq!(m.status, fmi2Status::fmi2Error);
    assert_eq!(m.category, "logStatusError");
    assert!(m.text.starts_with("fmi2SetInteger: "), "{}", m.text);
    // a '%' in a message reaches the host doubled (it is the format string)
    let cats = [c"50%s".as_ptr()];
    assert_eq!(
        unsafe { (api.fmi2SetDebugLogging)(h.c, 1, 1, cats.as_ptr()) },
        fmi2Status::fmi2Error
    );
    assert!(
        h.last_message().contains("\"50%%s\""),
        "{}",
        h.last_message()
    );
}

#[test]
fn the_instance_follows_the_hosts_clock_at_hour_nine() {
    // A host that passes a constant h and computes t_k = start + k·h: a running sum of h inside
    // the FMU would drift from t_k by a systematic rounding error per step (≈ 1e-12 s at 9 h,
    // milliseconds over a 10-hour run: enough to fail the communication-point check). The
    // instance must end each step exactly at the host's t_k + h.
    let api = api();
    let h = Host::new(&api, ModelKind::RollingBearing, "hour-nine");
    let start = 9.0 * 3600.0;
    h.initialize_at(start, None);
    let mut running_sum = start;
    let mut drifted = false;
    for k in 0..2000u32 {
        let t = start + f64::from(k) * H;
        assert_eq!(h.step(t, H), fmi2Status::fmi2OK, "{}", h.last_message());
        let mut last = 0.0;
        unsafe {
            (api.fmi2GetRealStatus)(h.c, fmi2StatusKind::fmi2LastSuccessfulTime, &mut last);
        }
        assert_eq!(last, t + H, "step {k}");
        running_sum += H;
        drifted |= running_sum != t + H;
    }
    assert!(
        drifted,
        "the test must exercise a grid that a running sum misses"
    );
    assert!(h.get_real(&["sensor.ay"])[0].is_finite());
    // a host that lost a step is caught, at hour nine as at t = 0
    let t = start + 2000.0 * H;
    assert_eq!(h.step(t + H, H), fmi2Status::fmi2Error);
    assert!(
        h.last_message()
            .contains("differs from the instance's time")
    );
    assert_eq!(h.step(t, H), fmi2Status::fmi2OK);
}

#[test]
fn tolerances_below_double_precision_are_raised_not_a_hang() {
    // fuzz/fmi2_calls (a timeout): fmi2SetupExperiment with tolerance 1.3e-71 (or solver.rel_tol 1e-300) made the first
    // fmi2DoStep run forever. Such a tolerance now works as the floor, MIN_REL_TOL.
    use bearing_fmu::model::config::MIN_REL_TOL;
    let api = api();
    for kind in ModelKind::ALL {
        let run = |tol: f64| {
            let h = Host::new(&api, kind, "tight");
            h.initialize_at(0.0, Some(tol));
            (0..4)
                .flat_map(|k| {
                    let (t, dt) = grid_step(k);
                    assert_eq!(h.step(t, dt), fmi2Status::fmi2OK, "{}", h.last_message());
                    h.get_real(&["outer.y"]).into_iter().map(f64::to_bits)
                })
                .collect::<Vec<u64>>()
        };
        assert_eq!(run(1.3e-71), run(MIN_REL_TOL), "{kind:?}");
    }
}

#[test]
fn a_hosts_default_tolerance_does_not_loosen_the_physics() {
    // OMSimulator passes its default 1e-4 to every fmi2SetupExperiment; it once replaced
    // solver.rel_tol (5e-7) and put the OR3 signal 2.6 % off. A looser host tolerance now
    // leaves the run exactly as without one; a tighter one is used.
    let api = api();
    let run = |tol: Option<f64>| {
        let h = Host::new(&api, ModelKind::RollingBearing, "host tolerance");
        assert_eq!(h.set_integer(&["fault.location"], &[1]), fmi2Status::fmi2OK);
        h.initialize_at(0.0, tol);
        (0..400)
            .map(|k| {
                let (t, dt) = grid_step(k);
                assert_eq!(h.step(t, dt), fmi2Status::fmi2OK, "{}", h.last_message());
                h.get_real(&["sensor.ay"])[0].to_bits()
            })
            .collect::<Vec<u64>>()
    };
    let own = run(None);
    assert_eq!(run(Some(1e-4)), own);
    assert_ne!(run(Some(1e-9)), own);
}

#[test]
fn a_journal_crushed_into_the_housing_is_refused_at_initialization() {
    // fuzz/fmi2_calls (a timeout): a journal displaced by -2.3e77 m (finite, so accepted by
    // fmi2SetReal) made the integrator's step size collapse and one fmi2DoStep never returned.
    // The validity limit now refuses it at initialization; the integrator's work limit
    // (dopri5::work_limit, unit-tested there) stays behind it.
    let api = api();
    let h = Host::new(&api, ModelKind::BearingElement, "crushed");
    assert_eq!(
        h.set_real(&["journal.x", "journal.y"], &[-2.3350428921520125e77, 2e-6]),
        fmi2Status::fmi2OK
    );
    assert_eq!(h.setup(None), fmi2Status::fmi2OK);
    let start = std::time::Instant::now();
    unsafe {
        assert_eq!((api.fmi2EnterInitializationMode)(h.c), fmi2Status::fmi2OK);
        assert_eq!((api.fmi2ExitInitializationMode)(h.c), fmi2Status::fmi2Error);
    }
    assert!(start.elapsed().as_secs() < 5, "{:?}", start.elapsed());
    assert!(
        h.last_message().contains("contact deflection"),
        "{}",
        h.last_message()
    );
    // fmi2Reset leads out of the Error state
    unsafe { assert_eq!((api.fmi2Reset)(h.c), fmi2Status::fmi2OK) };
    h.initialize();
    assert_eq!(h.step(0.0, H), fmi2Status::fmi2OK);
}

#[test]
fn a_run_far_out_in_time_runs_on_the_clock_of_its_start() {
    // fuzz/fmi2_calls (a timeout): shaft.speed = -5.5e303 rad/s put the spall edges and slip
    // redraws closer than time resolves, and fmi2DoStep never returned; such a speed is now
    // refused by the validity limit, and the event guard of Simulation::do_step stands behind
    // it. Far out in time the model no longer runs out of resolution: it counts its clock from
    // the start time, so at t = 1e12 s (where a double resolves 0.12 ms, more than the step cap
    // and a spall passage) a faulted model steps as at t = 0. Only a step the host's own clock
    // cannot resolve is refused.
    let api = api();
    let h = Host::new(&api, ModelKind::RollingBearing, "far-out");
    assert_eq!(h.set_integer(&["fault.location"], &[1]), fmi2Status::fmi2OK);
    let t0 = 1e12;
    h.initialize_at(t0, None);
    let start = std::time::Instant::now();
    let mut t = t0;
    for _ in 0..100 {
        assert_eq!(h.step(t, 1e-2), fmi2Status::fmi2OK, "{:?}", h.messages());
        t += 1e-2;
    }
    assert!(start.elapsed().as_secs() < 30, "{:?}", start.elapsed());
    assert!(h.get_real(&["sensor.ay"])[0].is_finite());
    assert_eq!(h.step(t, 1e-5), fmi2Status::fmi2Error);
    let msg = h.last_message();
    assert!(msg.contains("below the time resolution"), "{msg}");
}
