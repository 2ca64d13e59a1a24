//! `solver.method = exponential` (docs/model.md §7, issue 29): the opt-in ETDRK4 integrator,
//! whose steps are not bound by the Dormand–Prince cap, against the rtol-1e-10 Dormand–Prince
//! reference (the measure of benches/floor.rs), its fault lines, its work and its snapshots.

use crate::common;

use bearing_fmu::model::{Inputs, ModelKind, Params, Simulation};
use bearing_fmu::solver::SolverStats;
use common::{case_params, resonance_envelope, rms, sensor_signal_and_stats};

const FS: f64 = 51200.0;
/// `solver.method`'s item "exponential".
const EXPONENTIAL: i32 = 2;
/// The tolerance docs/model.md §7 gives for the method (the default 5e-7 puts BALL at 4.9e-4,
/// at the edge of the requirement; 3e-7 leaves a factor of two).
const RTOL: f64 = 3e-7;

fn exponential(case: &str) -> Params {
    let mut p = case_params(case, true);
    (p.solver_method, p.rel_tol) = (EXPONENTIAL, RTOL);
    p
}

fn error_against_tight(case: &str, p: &Params, duration_s: f64) -> (f64, SolverStats) {
    common::error_against_tight(case, p, duration_s, FS)
}

#[test]
fn every_floor_case_is_within_5e_4_of_the_tight_reference_with_fewer_evaluations() {
    // benches/floor.rs's cases, 0.5 s with slip. Measured: healthy 1.4e-4, OR3 1.9e-4, IR3
    // 1.9e-4, BALL 2.4e-4, at 1.73e5–1.80e5 evaluations per simulated second against the
    // default's 3.08e5–3.84e5: the resonator's 15 kHz mode, integrated exactly, no longer
    // bounds the step, and the watched sensor keeps the healthy signal's free ringing right.
    for case in ["healthy", "OR3", "IR3", "BALL"] {
        let (err, stats) = error_against_tight(case, &exponential(case), 0.5);
        let (_, default_stats) = sensor_signal_and_stats(&case_params(case, true), 0.5, FS);
        assert!(err < 5e-4, "{case}: relative RMS error {err:e}");
        assert!(
            (stats.rhs_evaluations as f64) < 0.7 * default_stats.rhs_evaluations as f64,
            "{case}: {stats:?} against the default's {default_stats:?}"
        );
    }
}

#[test]
fn steps_go_past_the_dormand_prince_cap() {
    // The cap 1/51200 s is h|λ| = 1.84 on the resonator; the exponential steps are longer on
    // average (0.5 s of healthy: ≈ 21 600 accepted steps against the cap's 25 600).
    let (_, stats) = sensor_signal_and_stats(&exponential("healthy"), 0.2, FS);
    assert!((stats.accepted_steps as f64) < 0.9 * 0.2 * FS, "{stats:?}");
}

#[test]
fn the_fault_lines_are_those_of_the_default_method() {
    // The envelope's strongest line near BPFO / BPFI / 2·BSF (tests/suite/fault_signatures.rs)
    // at the same frequency (0.1 Hz bins) and within 1 % in amplitude.
    let f = bearing_fmu::bearing::geometry::BearingGeometry::CHAPTER_1204.defect_frequencies(25.0);
    for (case, line) in [("OR3", f.bpfo), ("IR3", f.bpfi), ("BALL", 2.0 * f.bsf)] {
        let default = resonance_envelope(&case_params(case, true))
            .peak_in(0.99 * line, 1.01 * line)
            .unwrap();
        let exp = resonance_envelope(&exponential(case))
            .peak_in(0.99 * line, 1.01 * line)
            .unwrap();
        assert!(
            (exp.frequency_hz - default.frequency_hz).abs() < 0.15,
            "{case}: {} Hz against {} Hz",
            exp.frequency_hz,
            default.frequency_hz
        );
        assert!(
            (exp.amplitude / default.amplitude - 1.0).abs() < 0.01,
            "{case}: {} against {}",
            exp.amplitude,
            default.amplitude
        );
    }
}

#[test]
fn a_restored_snapshot_repeats_the_run_bit_for_bit_and_is_refused_under_the_other_method() {
    let (p, inputs) = (exponential("OR3"), Inputs::default());
    let mut a = Simulation::new(ModelKind::RollingBearing, &p, &inputs, 0.0, None).unwrap();
    for _ in 0..500 {
        a.do_step(&inputs, 1.0 / FS).unwrap();
    }
    let bytes = postcard::to_allocvec(&a).unwrap();
    let mut b: Simulation = postcard::from_bytes(&bytes).unwrap();
    b.check_restored(&p, None, 0.0, true).unwrap();
    for _ in 0..500 {
        a.do_step(&inputs, 1.0 / FS).unwrap();
        b.do_step(&inputs, 1.0 / FS).unwrap();
        assert_eq!(a.outputs(&inputs).sensor_ay, b.outputs(&inputs).sensor_ay);
    }
    let mut other = p.clone();
    other.solver_method = 1;
    let refused = b.check_restored(&other, None, 0.0, true).unwrap_err();
    assert!(refused.contains("method"), "{refused}");
}

#[test]
fn the_force_element_with_a_moving_journal_agrees_with_the_default() {
    // BearingElement, the journal pressed 3 µm into the bearing and moving at 0.1 mm/s, so that
    // every step rewinds the integrator to new inputs and moves the impulse's origin: the
    // sensor within the requirement of the tight reference, the step's mean journal force
    // (the quadrature) within 1e-5 of it (measured: 1.3e-6; the force is mostly static).
    let run = |method: i32| {
        let mut p = case_params("OR3", true);
        (p.solver_method, p.rel_tol) = (method, if method == 1 { 1e-10 } else { RTOL });
        let mut inputs = Inputs {
            journal_y_m: 3e-6,
            journal_vy_m_s: 1e-4,
            ..Inputs::default()
        };
        let mut s = Simulation::new(ModelKind::BearingElement, &p, &inputs, 0.0, None).unwrap();
        let (mut ay, mut fy) = (vec![], vec![]);
        for k in 0..(0.2 * FS) as usize {
            inputs.journal_y_m = 3e-6 + 1e-4 * k as f64 / FS;
            s.do_step(&inputs, 1.0 / FS).unwrap();
            let out = s.outputs(&inputs);
            ay.push(out.sensor_ay);
            fy.push(out.journal_fy_mean);
        }
        (ay, fy)
    };
    let ((ref_ay, ref_fy), (ay, fy)) = (run(1), run(EXPONENTIAL));
    let skip = (0.05 * FS) as usize;
    let relative = |x: &[f64], r: &[f64]| {
        let diff: Vec<f64> = x[skip..]
            .iter()
            .zip(&r[skip..])
            .map(|(a, b)| a - b)
            .collect();
        rms(&diff) / rms(&r[skip..])
    };
    let err = relative(&ay, &ref_ay);
    assert!(err < 5e-4, "sensor: relative RMS error {err:e}");
    let err = relative(&fy, &ref_fy);
    assert!(err < 1e-5, "mean journal force: relative RMS error {err:e}");
}
