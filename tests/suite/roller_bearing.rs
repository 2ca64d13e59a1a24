//! Cylindrical roller bearings (`bearing.type = cylindrical_roller`, docs/model.md §3c): line
//! contact with Palmgren's exponent 10/9, Stribeck's load sharing for line contact, and the
//! defect lines of the same kinematic formulas as for balls (contact angle 0, the roller
//! diameter for the ball's).

use crate::common;

use bearing_fmu::model::bearings;
use bearing_fmu::model::{Inputs, ModelKind, Params, Simulation};

/// `p` with the NU 205 preset's rollers (13 rollers 7.5 mm × 7.7 mm on a 39 mm pitch circle).
fn nu205(mut p: Params) -> Params {
    let b = bearings::resolve("NU205").unwrap();
    p.bearing_type = 2;
    p.n_balls = b.n_balls as i32;
    p.ball_diameter_m = b.ball_diameter_m;
    p.pitch_diameter_m = b.pitch_diameter_m;
    p.roller_length_m = b.roller_length_m.unwrap();
    p
}

/// At rest under `load_x` N along +x, where roller 1 sits at t = 0 (the cage angle starts at
/// 0): the peak roller load over the load the rollers carry, times Z.
fn peak_load_ratio(p: &Params, load_x: f64) -> f64 {
    let o = common::at_rest_under_x(p, load_x);
    o.max_ball_load * f64::from(p.n_balls) / o.contact_fx
}

#[test]
fn the_peak_roller_load_at_zero_clearance_is_stribecks_4_08_f_over_z() {
    // Q_max = F / Σ cos^{n+1} ψ_j over the loaded rollers; for Z = 13 with a roller on the load
    // line the sum gives Z·Q_max/F = 4.093 for n = 10/9 (4.08 is the large-Z integral) and
    // 4.373 for balls' 3/2 (4.37): 1 % separates them and holds the discrete sum.
    let p = nu205(Params {
        slip_amplitude_rad: 0.0,
        ..Params::default()
    });
    let roller = peak_load_ratio(&p, 500.0);
    assert!((roller - 4.08).abs() < 0.01 * 4.08, "Z·Q_max/F = {roller}");
    let balls = Params {
        bearing_type: 1,
        ..p.clone()
    };
    let ball = peak_load_ratio(&balls, 500.0);
    assert!(
        (ball - 4.37).abs() < 0.01 * 4.37,
        "balls: Z·Q_max/F = {ball}"
    );
}

#[test]
fn the_contact_force_grows_as_the_deflection_to_the_power_10_9() {
    // At zero clearance the load zone does not change with the load, so the total force is
    // K·δ^n·Σcos^{n+1}ψ_j: the ratio of two static equilibria gives n itself, to the
    // equilibrium solve's precision.
    let p = nu205(Params {
        slip_amplitude_rad: 0.0,
        ..Params::default()
    });
    let at = |load: f64| {
        let inputs = Inputs {
            load_x_n: load,
            load_y_n: 0.0,
            ..Inputs::default()
        };
        let sim = Simulation::new(ModelKind::RollingBearing, &p, &inputs, 0.0, None).unwrap();
        let o = sim.outputs(&inputs);
        (o.contact_fx, o.inner_x - o.outer_x)
    };
    let ((f1, d1), (f2, d2)) = (at(200.0), at(2000.0));
    let n = (f2 / f1).ln() / (d2 / d1).ln();
    assert!((n - 10.0 / 9.0).abs() < 1e-6, "exponent {n}");
}

/// The chapter's case `case` (slip on) in the NU 205: its envelope line at candidate
/// `expected` of (BPFO, BPFI, 2·BSF) lies within 0.5 % of the kinematic frequency and beats
/// the other two (the candidates are ≥ 4.8 % apart for the NU 205).
fn assert_roller_line_dominates(case: &str, expected: usize) {
    let p = nu205(common::case_params(case, true));
    let f = bearings::resolve("NU205").unwrap().defect_frequencies(25.0);
    let candidates = [f.bpfo, f.bpfi, 2.0 * f.bsf];
    common::assert_line_dominates(&common::resonance_envelope(&p), candidates, expected, case);
}

#[test]
fn an_outer_race_spall_in_a_roller_bearing_shows_bpfo_in_the_envelope() {
    // BPFO = Z/2·(1 − D/D_p)·f_s = 131.25 Hz at 25 Hz.
    assert_roller_line_dominates("OR3", 0);
}

#[test]
fn an_inner_race_spall_in_a_roller_bearing_shows_bpfi_in_the_envelope() {
    // BPFI = Z/2·(1 + D/D_p)·f_s = 193.75 Hz at 25 Hz.
    assert_roller_line_dominates("IR3", 1);
}

#[test]
fn a_roller_bearing_with_a_contact_angle_is_refused() {
    let p = nu205(Params {
        contact_angle_rad: 0.1,
        ..Params::default()
    });
    let e = Simulation::new(ModelKind::RollingBearing, &p, &Inputs::default(), 0.0, None)
        .err()
        .unwrap()
        .to_string();
    assert!(
        e.contains("bearing.contact_angle") && e.contains("cylindrical_roller"),
        "{e}"
    );
}
