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
