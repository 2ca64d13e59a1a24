//! The simulated bearing against theory and against itself: spall passage times, fault
//! severity, convergence to a tight-tolerance reference, and reproducibility (docs/model.md §4, §7).

use crate::common;

use bearing_fmu::bearing::geometry::BearingGeometry;
use bearing_fmu::model::{Inputs, ModelKind, Simulation};
use common::{case_params, rms, sensor_signal};
use std::f64::consts::TAU;

const FS: f64 = 51200.0;

/// The time a ball spends over the outer-race spall, read off the per-ball loads: the ball
/// passing the spall centre (π/2, mid load zone) unloads at entry and reloads at exit.
fn outer_spall_passage_s(case: &str) -> f64 {
    let p = case_params(case, false);
    let fs = 20.0 * FS; // 1 µs resolution: the shortest interval (OR1) is 386 µs
    let inputs = Inputs::default();
    let mut sim = Simulation::new(ModelKind::RollingBearing, &p, &inputs, 0.0, None).unwrap();
    // Ball 3 reaches π/2 after one ball spacing of cage rotation (ball 4 starts there).
    let (mut entry, mut exit) = (None, None);
    let mut was_loaded = true;
    for k in 0..(0.03 * fs) as usize {
        sim.do_step(&inputs, 1.0 / fs).unwrap();
        let loaded = sim.ball_loads(&inputs)[2] > 0.0;
        let t = (k + 1) as f64 / fs;
        if was_loaded && !loaded && entry.is_none() && t > 1e-3 {
            entry = Some(t);
        }
        if !was_loaded && loaded && entry.is_some() && exit.is_none() {
            exit = Some(t);
        }
        was_loaded = loaded;
    }
    exit.expect("ball 3 left the spall") - entry.expect("ball 3 entered the spall")
}

#[test]
fn outer_spall_passage_lasts_w_over_r_o_omega_c() {
    let g = BearingGeometry::CHAPTER_1204;
    let omega_c = g.cage_ratio() * TAU * 25.0;
    for (case, w) in [("OR1", 0.5e-3), ("OR2", 0.75e-3), ("OR3", 1.0e-3)] {
        let expected = w / (g.outer_race_radius_m() * omega_c);
        let measured = outer_spall_passage_s(case);
        assert!(
            (measured - expected).abs() / expected < 0.05,
            "{case}: {measured} s vs {expected} s"
        );
    }
}

#[test]
fn sensor_rms_grows_with_spall_width_and_matches_the_reference() {
    // docs/model.md §4 reference (slip 0, after 50 ms): OR1 3.84 → OR3 6.65, IR1 1.93 → IR3 3.30 m/s².
    // The references come from an independent implementation over 1 s; 0.5 s here, so 5 %.
    let level = |case: &str| {
        rms(&sensor_signal(&case_params(case, false), 0.5, FS)[(0.05 * FS) as usize..])
    };
    let or = [level("OR1"), level("OR2"), level("OR3")];
    let ir = [level("IR1"), level("IR2"), level("IR3")];
    assert!(or[0] < or[1] && or[1] < or[2], "{or:?}");
    assert!(ir[0] < ir[1] && ir[1] < ir[2], "{ir:?}");
    for (got, want) in [(or[0], 3.84), (or[2], 6.65), (ir[0], 1.93), (ir[2], 3.30)] {
        assert!(
            (got - want).abs() / want < 0.05,
            "{got} vs {want}: OR {or:?} IR {ir:?}"
        );
    }
}

#[test]
fn healthy_bearing_vibrates_five_orders_below_a_faulty_one() {
    // docs/model.md §6: healthy sensor RMS ≈ 5.2e-5 m/s² (varying compliance only).
    let healthy =
        rms(&sensor_signal(&case_params("healthy", false), 0.3, FS)[(0.05 * FS) as usize..]);
    assert!(healthy > 2e-5 && healthy < 1e-4, "healthy RMS {healthy}");
}

/// Relative RMS difference after the 50 ms start-up transient.
fn relative_rms_error(a: &[f64], reference: &[f64]) -> f64 {
    let skip = (0.05 * FS) as usize;
    let diff: Vec<f64> = a[skip..]
        .iter()
        .zip(&reference[skip..])
        .map(|(x, y)| x - y)
        .collect();
    rms(&diff) / rms(&reference[skip..])
}

#[test]
fn default_tolerance_converges_to_a_tight_reference_for_every_case() {
    // Reference: rtol 1e-10 (absolute tolerances scale with it: 1e-16 m, 1e-12 m/s, i.e.
    // 10^4 tighter than the defaults). Slip stays on: its redraws are breakpoints, so the
    // jitter sequence is the same at any tolerance.
    for case in ["healthy", "OR3", "IR3", "BALL"] {
        let p = case_params(case, true);
        let mut tight = p.clone();
        tight.rel_tol = 1e-10;
        let err = relative_rms_error(&sensor_signal(&p, 0.2, FS), &sensor_signal(&tight, 0.2, FS));
        assert!(err < 1e-3, "{case}: relative RMS error {err:e}");
    }
}

#[test]
fn same_seed_reproduces_the_signal_bit_for_bit() {
    let p = case_params("OR3", true);
    assert_eq!(sensor_signal(&p, 0.1, FS), sensor_signal(&p, 0.1, FS));
}

#[test]
fn different_seeds_give_different_slip() {
    let p = case_params("OR3", true);
    let mut q = p.clone();
    q.slip_seed = 7;
    assert_ne!(sensor_signal(&p, 0.2, FS), sensor_signal(&q, 0.2, FS));
}

#[test]
fn without_slip_the_seed_changes_nothing() {
    let p = case_params("OR3", false);
    let mut q = p.clone();
    q.slip_seed = 7;
    assert_eq!(sensor_signal(&p, 0.2, FS), sensor_signal(&q, 0.2, FS));
}

#[test]
fn slip_jitter_stays_within_half_the_amplitude_and_is_redrawn() {
    let p = case_params("healthy", true);
    let inputs = Inputs::default();
    let mut sim = Simulation::new(ModelKind::RollingBearing, &p, &inputs, 0.0, None).unwrap();
    assert!(sim.slip_jitter().iter().all(|&e| e == 0.0), "ε_j(0) = 0");
    // One cage turn (≈ 0.1 s) redraws every ball once.
    for _ in 0..(0.11 * FS) as usize {
        sim.do_step(&inputs, 1.0 / FS).unwrap();
    }
    let eps = sim.slip_jitter();
    assert!(
        eps.iter()
            .all(|&e| e != 0.0 && e.abs() <= 0.5 * p.slip_amplitude_rad),
        "{eps:?}"
    );
}

#[test]
fn the_ball_on_the_redraw_line_at_start_waits_a_full_cage_turn() {
    // Ball 10 starts exactly at 3π/2 = ψ_W + π: it must not redraw at t = 0+ (docs/model.md §2).
    let p = case_params("healthy", true);
    let inputs = Inputs::default();
    let mut sim = Simulation::new(ModelKind::RollingBearing, &p, &inputs, 0.0, None).unwrap();
    let cage_period = 1.0 / BearingGeometry::CHAPTER_1204.defect_frequencies(25.0).ftf;
    for _ in 0..((0.99 * cage_period) * FS) as usize {
        sim.do_step(&inputs, 1.0 / FS).unwrap();
    }
    assert_eq!(
        sim.slip_jitter()[9],
        0.0,
        "ball 10 redrew before a full turn"
    );
    for _ in 0..((0.02 * cage_period) * FS) as usize {
        sim.do_step(&inputs, 1.0 / FS).unwrap();
    }
    assert_ne!(
        sim.slip_jitter()[9],
        0.0,
        "ball 10 did not redraw after a full turn"
    );
}

#[test]
fn restored_snapshot_repeats_the_run_bit_for_bit() {
    let p = case_params("IR3", true);
    let inputs = Inputs::default();
    let mut sim = Simulation::new(ModelKind::RollingBearing, &p, &inputs, 0.0, None).unwrap();
    for _ in 0..1000 {
        sim.do_step(&inputs, 1.0 / FS).unwrap();
    }
    let mut copy = sim.clone();
    let (mut a, mut b) = (vec![], vec![]);
    for _ in 0..2000 {
        sim.do_step(&inputs, 1.0 / FS).unwrap();
        copy.do_step(&inputs, 1.0 / FS).unwrap();
        a.push(sim.outputs(&inputs).sensor_ay);
        b.push(copy.outputs(&inputs).sensor_ay);
    }
    assert_eq!(a, b);
}

#[test]
fn communication_step_size_does_not_change_the_physics() {
    // Constant inputs: the integrator runs through communication points, so 51.2 kHz and
    // 12.8 kHz communication see the same trajectory at the shared instants (to interpolation
    // accuracy, far below the signal).
    let p = case_params("OR3", false);
    let fine = sensor_signal(&p, 0.1, FS);
    let coarse = sensor_signal(&p, 0.1, FS / 4.0);
    let fine_at_coarse: Vec<f64> = fine.iter().step_by(4).copied().collect();
    let err = rms(&fine_at_coarse
        .iter()
        .zip(&coarse)
        .map(|(a, b)| a - b)
        .collect::<Vec<_>>())
        / rms(&coarse);
    assert!(err < 1e-3, "relative difference {err:e}");
}
