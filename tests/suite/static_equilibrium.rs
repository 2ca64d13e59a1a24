//! Static load sharing and the linearised modes of the healthy bearing (docs/model.md §6).

use bearing_fmu::model::{Inputs, ModelKind, Params, Simulation};

fn healthy_at_rest() -> (Simulation, Inputs) {
    let p = Params {
        slip_amplitude_rad: 0.0,
        ..Params::default()
    };
    let inputs = Inputs::default();
    (
        Simulation::new(ModelKind::RollingBearing, &p, &inputs, 0.0, None).unwrap(),
        inputs,
    )
}

#[test]
fn peak_ball_load_under_50_n_matches_stribeck_reference() {
    // Ball 4 sits at the load-zone centre at t = 0: peak 18.05 N (Stribeck 4.37 W/Z).
    let (sim, inputs) = healthy_at_rest();
    let q = sim.outputs(&inputs).max_ball_load;
    assert!((q - 18.05).abs() / 18.05 < 0.02, "peak ball load {q} N");
}

#[test]
fn peak_contact_deflection_under_50_n_is_2_31_micrometres() {
    let (sim, inputs) = healthy_at_rest();
    let o = sim.outputs(&inputs);
    let delta_max = (o.inner_y - o.outer_y) - 0.0; // ball 4 is at π/2: its deflection is Δy
    assert!(
        (delta_max - 2.31e-6).abs() / 2.31e-6 < 0.03,
        "δ_max = {delta_max}"
    );
}

#[test]
fn the_bearing_carries_99_3_percent_of_the_load() {
    // The weak centring spring k_i takes the rest.
    let (sim, inputs) = healthy_at_rest();
    let share = sim.outputs(&inputs).contact_fy / inputs.load_y_n;
    assert!((share - 0.993).abs() < 0.001, "share {share}");
}

#[test]
fn equilibrium_balances_every_body() {
    let (sim, inputs) = healthy_at_rest();
    let o = sim.outputs(&inputs);
    let p = Params::default();
    // Inner: k_i y_i + f_y = F_y; housing: k_o y_o = f_y (resonator at rest on it).
    assert!((p.inner.stiffness_n_per_m * o.inner_y + o.contact_fy - 50.0).abs() < 1e-9);
    assert!((p.outer.stiffness_n_per_m * o.outer_y - o.contact_fy).abs() < 1e-9);
    assert!(o.sensor_ay.abs() < 1e-9 && o.contact_fx.abs() < 1e-9);
}

#[test]
fn two_balls_straddling_the_load_centre_share_a_lower_peak() {
    // Half a ball spacing later (cage turned by π/12) balls 3 and 4 straddle π/2: 17.18 N.
    let p = Params {
        slip_amplitude_rad: 0.0,
        ..Params::default()
    };
    let inputs = Inputs {
        load_x_n: 0.0,
        load_y_n: 50.0,
        ..Inputs::default()
    };
    // Rotate the load instead of the cage: the same relative geometry.
    let angle = std::f64::consts::FRAC_PI_2 + std::f64::consts::PI / 12.0;
    let inputs = Inputs {
        load_x_n: 50.0 * angle.cos(),
        load_y_n: 50.0 * angle.sin(),
        ..inputs
    };
    let sim = Simulation::new(ModelKind::RollingBearing, &p, &inputs, 0.0, None).unwrap();
    let q = sim.outputs(&inputs).max_ball_load;
    assert!((q - 17.18).abs() / 17.18 < 0.02, "peak {q}");
}

#[test]
fn linearised_modes_match_model_md() {
    let (sim, inputs) = healthy_at_rest();
    let (undamped, damped) = sim.linear_modes(&inputs);
    let expect = [535.0, 698.0, 2012.0, 2064.0, 15133.0, 15139.0];
    for (f, e) in undamped.iter().zip(expect) {
        assert!((f - e).abs() / e < 0.02, "undamped {undamped:?}");
    }
    let expect_damped = [530.0, 695.0, 2010.0, 15110.0];
    for e in expect_damped {
        assert!(
            damped.iter().any(|f| (f - e).abs() / e < 0.02),
            "damped {damped:?} lacks {e}"
        );
    }
}
