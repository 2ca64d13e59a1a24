//! `solver.keep_angles` (issue 29): at a new input with the shaft speed unchanged the model
//! keeps its angles, and the events scheduled from them, instead of re-referencing them at the
//! input. Off by default; on, only the rounding of the angles changes, so every output stays
//! what the re-referencing run gives to within what that rounding moves.

use bearing_fmu::model::{Inputs, ModelKind, Outputs, Params, Simulation, cases};

const H: f64 = 1.0 / 51200.0;

fn params(case: &str, keep_angles: i32) -> Params {
    let mut p = Params::default();
    cases::case(case).unwrap().apply(&mut p);
    p.keep_angles = keep_angles;
    p
}

/// The rotor host of `cargo bench --bench simulate`'s OR3-elem: the journal 1.5 µm into the
/// load zone on a 0.2 µm, 25 Hz whirl, its velocity the orbit's derivative, set at every step.
fn orbit(t: f64) -> Inputs {
    let w = std::f64::consts::TAU * 25.0;
    Inputs {
        journal_x_m: 0.2e-6 * (w * t).cos(),
        journal_y_m: 1.5e-6 + 0.2e-6 * (w * t).sin(),
        journal_vx_m_s: -0.2e-6 * w * (w * t).sin(),
        journal_vy_m_s: 0.2e-6 * w * (w * t).cos(),
        ..Inputs::default()
    }
}

/// A host that sets RollingBearing's vertical load at every step: 50 N ± 5 N at 30 Hz.
fn varying_load(t: f64) -> Inputs {
    Inputs {
        load_y_n: 50.0 + 5.0 * (std::f64::consts::TAU * 30.0 * t).sin(),
        ..Inputs::default()
    }
}

/// The outputs after each of `steps` steps with the host's inputs of that step.
fn run(sim: &mut Simulation, host: fn(f64) -> Inputs, from: usize, steps: usize) -> Vec<Outputs> {
    (from..from + steps)
        .map(|k| {
            let inputs = host(k as f64 * H);
            sim.do_step(&inputs, H).unwrap();
            sim.outputs(&inputs)
        })
        .collect()
}

fn relative_rms_difference(a: &[f64], b: &[f64]) -> f64 {
    let diff: f64 = a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum();
    let norm: f64 = b.iter().map(|y| y * y).sum();
    (diff / norm).sqrt()
}

/// Runs `kind` under `host` for 0.1 s with the angles re-referenced and kept; the largest
/// relative RMS difference of sensor.ay and of `force` between the two.
fn kept_against_rebased(
    kind: ModelKind,
    case: &str,
    host: fn(f64) -> Inputs,
    force: fn(&Outputs) -> f64,
) -> (f64, f64) {
    let outputs = |keep| {
        let p = params(case, keep);
        let mut sim = Simulation::new(kind, &p, &host(0.0), 0.0, None).unwrap();
        run(&mut sim, host, 0, 5120)
    };
    let (rebased, kept) = (outputs(0), outputs(1));
    let column = |o: &[Outputs], f: &dyn Fn(&Outputs) -> f64| o.iter().map(f).collect::<Vec<_>>();
    let ay = |o: &Outputs| o.sensor_ay;
    assert_ne!(
        column(&kept, &ay),
        column(&rebased, &ay),
        "{case}: the angles' last bits differ, so the sensor's do: the option is in effect"
    );
    (
        relative_rms_difference(&column(&kept, &ay), &column(&rebased, &ay)),
        relative_rms_difference(&column(&kept, &force), &column(&rebased, &force)),
    )
}

#[test]
fn the_angles_are_re_referenced_at_every_input_by_default() {
    assert_eq!(Params::default().keep_angles, 0);
}

#[test]
fn kept_angles_give_the_element_s_outputs_to_rounding_under_a_rotor_host() {
    for case in ["OR3", "IR3", "BALL", "healthy"] {
        let (ay, fy) =
            kept_against_rebased(ModelKind::BearingElement, case, orbit, |o| o.journal_fy);
        assert!(ay < TOLERANCE && fy < TOLERANCE, "{case}: {ay:e}, {fy:e}");
    }
}

#[test]
fn kept_angles_give_the_rig_s_outputs_to_rounding_under_a_varying_load() {
    for case in ["OR3", "IR3", "BALL"] {
        let (ay, fy) = kept_against_rebased(ModelKind::RollingBearing, case, varying_load, |o| {
            o.contact_fy
        });
        assert!(ay < TOLERANCE && fy < TOLERANCE, "{case}: {ay:e}, {fy:e}");
    }
}

/// The two runs differ by the rounding of the angles (≈ 1e-16 rad a step) as the dynamics
/// carry it: 6e-12 to 1e-10 of the sensor's RMS and below 4e-12 of the force's over these 0.1 s
/// runs, with or without slip; the bound leaves 100×, and is still 3e4 times below the
/// integrator's own error against a tight run (3e-4, docs/model.md §7).
const TOLERANCE: f64 = 1e-8;

#[test]
fn a_restored_state_keeps_the_angles_bit_for_bit() {
    // Saved mid-run and restored, a simulation that keeps its angles continues as the original
    // does: the option is part of the state.
    let p = params("OR3", 1);
    let mut sim = Simulation::new(ModelKind::BearingElement, &p, &orbit(0.0), 0.0, None).unwrap();
    run(&mut sim, orbit, 0, 300);
    let bytes = postcard::to_allocvec(&sim).unwrap();
    let bits = |o: Vec<Outputs>| -> Vec<u64> {
        o.iter()
            .flat_map(|o| [o.sensor_ay.to_bits(), o.journal_fy.to_bits()])
            .collect()
    };
    let first = bits(run(&mut sim, orbit, 300, 300));
    let mut restored: Simulation = postcard::from_bytes(&bytes).unwrap();
    assert_eq!(bits(run(&mut restored, orbit, 300, 300)), first);
}
