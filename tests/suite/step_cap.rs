//! The step cap `solver.max_step` and the floor it sets (docs/model.md §7, "Where the floor comes
//! from"): what the cap is for, what it costs, and the lighter setting the docs offer.

use crate::common;

use bearing_fmu::model::Params;
use bearing_fmu::solver::SolverStats;
use common::{case_params, sensor_signal_and_stats};

const FS: f64 = 51200.0;

fn run(p: &Params, duration_s: f64) -> (Vec<f64>, SolverStats) {
    sensor_signal_and_stats(p, duration_s, FS)
}

fn error_against_tight(case: &str, p: &Params, duration_s: f64) -> (f64, SolverStats) {
    common::error_against_tight(case, p, duration_s, FS)
}

#[test]
fn the_healthy_bearing_steps_at_the_cap_without_a_rejection() {
    // The floor: nothing in the healthy case asks for a shorter step than 1/51200 s, so every
    // step is the cap's and six evaluations each (FSAL), plus the fresh first stage after
    // each breakpoint (slip redraws, rebases): 3.08e5 per simulated second.
    let duration = 0.2;
    let (_, stats) = run(&case_params("healthy", true), duration);
    assert_eq!(stats.rejected_steps, 0, "{stats:?}");
    let cap_steps = duration * FS;
    let accepted = stats.accepted_steps as f64;
    assert!(
        accepted >= cap_steps && accepted < 1.01 * cap_steps,
        "{stats:?}"
    );
    let restarts = stats.rhs_evaluations - 6 * stats.accepted_steps;
    assert!(restarts < stats.accepted_steps / 100, "{stats:?}");
}

#[test]
fn without_the_cap_the_healthy_signal_fills_with_resonator_noise() {
    // Free, the step settles at the edge of the explicit pair's stability on the 15 kHz mode
    // (h|λ| ≈ 2.4), where the error estimate cannot see the wrong damping of the resonator's
    // free ringing: the healthy signal (5e-5 m/s²) is off by its own size, while with the cap
    // it is within 1e-3.
    let mut free = case_params("healthy", true);
    free.max_step_s = 1.0;
    let (err, stats) = error_against_tight("healthy", &free, 0.3);
    assert!(err > 0.3, "free step: relative RMS error {err:e}");
    // and it did take longer steps than the cap: the floor is that of the cap, not the model
    assert!((stats.accepted_steps as f64) < 0.85 * 0.3 * FS, "{stats:?}");
}

#[test]
fn the_lighter_setting_of_the_docs_is_cheaper_and_within_the_requirement_for_every_case() {
    // docs/model.md §7: solver.max_step = 2.1701e-5 s (1/46080) with solver.rel_tol = 3e-7
    // takes fewer evaluations than the defaults, every case within 5e-4 of the reference
    // (the requirement is 1e-3; healthy, whose error is the step's alone, 5.0e-4 there).
    for case in ["healthy", "OR3", "IR3", "BALL"] {
        let mut light = case_params(case, true);
        (light.max_step_s, light.rel_tol) = (2.1701e-5, 3e-7);
        let (err, stats) = error_against_tight(case, &light, 0.2);
        let (_, default_stats) = run(&case_params(case, true), 0.2);
        assert!(err < 6e-4, "{case}: relative RMS error {err:e}");
        assert!(
            stats.rhs_evaluations < default_stats.rhs_evaluations,
            "{case}: {stats:?} against the default's {default_stats:?}"
        );
    }
}
