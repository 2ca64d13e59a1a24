//! BearingElement's journal semantics (docs/interface.md): within a step the journal moves as
//! x + v·(t − t_c); the force output follows the journal position at once (direct feedthrough).

use bearing_fmu::model::{Inputs, ModelKind, Params, Simulation};

fn element(inputs: &Inputs) -> Simulation {
    let p = Params {
        slip_amplitude_rad: 0.0,
        ..Params::default()
    };
    Simulation::new(ModelKind::BearingElement, &p, inputs, 0.0, None).unwrap()
}

#[test]
fn force_after_a_step_is_taken_where_the_journal_motion_has_carried_it() {
    let h = 1.0 / 51200.0;
    let moving = Inputs {
        journal_y_m: 3e-6,
        journal_vy_m_s: 0.01,
        ..Inputs::default()
    };
    let mut sim = element(&moving);
    sim.do_step(&moving, h).unwrap();
    let held = sim.outputs(&moving).journal_fy;
    // The host now reports the journal at the end of that motion: the same force.
    let arrived = Inputs {
        journal_y_m: 3e-6 + 0.01 * h,
        ..moving
    };
    let reported = sim.outputs(&arrived).journal_fy;
    assert!(
        (held - reported).abs() <= 1e-12 * reported.abs(),
        "{held} vs {reported}"
    );
}

#[test]
fn force_follows_a_new_journal_position_at_once() {
    let still = Inputs {
        journal_y_m: 3e-6,
        ..Inputs::default()
    };
    let sim = element(&still);
    let pushed = Inputs {
        journal_y_m: 3.5e-6,
        ..still
    };
    assert!(
        sim.outputs(&pushed).journal_fy < sim.outputs(&still).journal_fy,
        "a deeper journal is pushed back harder"
    );
}

#[test]
fn journal_force_opposes_the_contact_force_and_starts_in_housing_equilibrium() {
    let still = Inputs {
        journal_y_m: 3e-6,
        ..Inputs::default()
    };
    let sim = element(&still);
    let o = sim.outputs(&still);
    assert_eq!(o.journal_fy, -o.contact_fy);
    // The housing rests on its support: k_o y_o = f_y.
    let k_o = Params::default().outer.stiffness_n_per_m;
    assert!((k_o * o.outer_y - o.contact_fy).abs() < 1e-9 * o.contact_fy.abs());
    assert!(o.sensor_ay.abs() < 1e-9);
}

/// A loaded journal over an outer-race spall at the bottom (the load zone), slip off.
fn over_a_spall() -> (Simulation, Inputs) {
    let p = Params {
        slip_amplitude_rad: 0.0,
        fault_location: 1,
        fault_width_m: 1e-3,
        fault_depth_m: 0.75e-3,
        fault_angle_rad: 1.5 * std::f64::consts::PI,
        ..Params::default()
    };
    let loaded = Inputs {
        journal_y_m: -10e-6,
        ..Inputs::default()
    };
    let sim = Simulation::new(ModelKind::BearingElement, &p, &loaded, 0.0, None).unwrap();
    (sim, loaded)
}

#[test]
fn the_mean_force_before_the_first_step_is_the_force_at_the_start() {
    let (sim, loaded) = over_a_spall();
    let o = sim.outputs(&loaded);
    assert_eq!(
        (o.journal_fx_mean, o.journal_fy_mean),
        (o.journal_fx, o.journal_fy)
    );
}

#[test]
fn the_mean_force_of_a_step_is_the_integral_of_the_force_across_the_spall_edges() {
    // 20 ms at 25 Hz: balls pass the spall every 13 ms (BPFO ≈ 76 Hz), so the step holds at
    // least one edge, where the ball's load (≈ 170 N here) drops or returns at once.
    let (mut one_step, loaded) = over_a_spall();
    let h = 0.02;
    one_step.do_step(&loaded, h).unwrap();
    let mean = one_step.outputs(&loaded).journal_fy_mean;

    // The reference: the same run in 4096 steps, the force at each communication point
    // integrated by the trapezoidal rule. Each edge costs it at most ΔF·(h/4096)/2 ≈ 4e-4 N s
    // against the step's impulse of ≈ 8 N s (5e-5), and the two runs' integrators differ by
    // their tolerance (1e-6): 2e-4 of the mean is a margin of several times both.
    let (mut fine, _) = over_a_spall();
    let n = 4096;
    let dt = h / n as f64;
    let mut previous = fine.outputs(&loaded).journal_fy;
    let (mut impulse, mut lowest, mut highest) = (0.0, previous, previous);
    for _ in 0..n {
        fine.do_step(&loaded, dt).unwrap();
        let f = fine.outputs(&loaded).journal_fy;
        impulse += 0.5 * (previous + f) * dt;
        (lowest, highest) = (lowest.min(f), highest.max(f));
        previous = f;
    }
    let reference = impulse / h;
    assert!(
        (mean - reference).abs() < 2e-4 * reference.abs(),
        "mean {mean} N vs the integrated force {reference} N"
    );
    // What the test tells apart: the force at either end of the step is not its mean.
    let at_start = over_a_spall().0.outputs(&loaded).journal_fy;
    assert!(
        highest - lowest > 50.0,
        "the step holds a spall edge: {lowest} .. {highest} N, mean {mean}"
    );
    assert!((at_start - reference).abs() > 10.0 * 2e-4 * reference.abs());
    assert!((previous - reference).abs() > 10.0 * 2e-4 * reference.abs());
}

#[test]
fn step_impulses_add_up_to_the_impulse_of_one_long_step_of_a_moving_journal() {
    // The journal sweeps 2 µm up through the load zone over 10 ms. Split into 200 steps whose
    // inputs carry it along the same line (each a new input: the integrator rewinds to the
    // step's start and the impulse's origin moves there), the steps' impulses must add up to the
    // long step's. The two runs take different integrator steps, so they agree only to the
    // integrator's accuracy: 4e-11 measured, 1e-8 asked (a lost or doubled origin shift is off
    // by a whole step's impulse, 1/200 of the total).
    let (mut long, start) = over_a_spall();
    let (mut split, _) = over_a_spall();
    let (h, n, v) = (0.01, 200, 2e-4);
    let moving = Inputs {
        journal_vy_m_s: v,
        ..start
    };
    long.do_step(&moving, h).unwrap();
    let whole = long.outputs(&moving).journal_fy_mean * h;
    let dt = h / n as f64;
    let mut sum = 0.0;
    for k in 0..n {
        let at = Inputs {
            journal_y_m: start.journal_y_m + v * k as f64 * dt,
            ..moving
        };
        split.do_step(&at, dt).unwrap();
        sum += split.outputs(&at).journal_fy_mean * dt;
    }
    assert!(
        (sum - whole).abs() < 1e-8 * whole.abs(),
        "200 steps: {sum} N s, one step: {whole} N s"
    );
}

#[test]
fn a_restored_state_repeats_the_mean_force_bit_for_bit() {
    // Mid-run, with a moving journal (every step rewinds and moves the impulse's origin), the
    // state is saved as bytes; the run from the restored bytes gives the same mean forces.
    let (mut sim, start) = over_a_spall();
    let h = 1.0 / 51200.0;
    let at = |k: usize| Inputs {
        journal_y_m: start.journal_y_m + 1e-8 * (k as f64 * 0.3).sin(),
        journal_vy_m_s: 1e-4 * (k as f64 * 0.3).cos(),
        ..start
    };
    for k in 0..300 {
        sim.do_step(&at(k), h).unwrap();
    }
    let bytes = postcard::to_allocvec(&sim).unwrap();
    let run = |sim: &mut Simulation| -> Vec<u64> {
        (300..600)
            .flat_map(|k| {
                sim.do_step(&at(k), h).unwrap();
                let o = sim.outputs(&at(k));
                [o.journal_fx_mean.to_bits(), o.journal_fy_mean.to_bits()]
            })
            .collect()
    };
    let first = run(&mut sim);
    let mut restored: Simulation = postcard::from_bytes(&bytes).unwrap();
    assert_eq!(run(&mut restored), first);
}
