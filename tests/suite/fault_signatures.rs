//! Each simulated fault shows its own line in the envelope spectrum of the sensor signal
//! (docs/model.md §6): outer race at BPFO, inner race at BPFI, ball at 2·BSF; and the healthy
//! bearing's BPFO line is tiny in absolute terms.

use crate::common;

use bearing_fmu::analysis::Spectrum;
use bearing_fmu::bearing::geometry::BearingGeometry;
use common::case_params;

/// Envelope spectrum of 1 s of `sensor.ay` (slip on, as a real bearing), judged after 50 ms.
fn envelope_of(case: &str) -> Spectrum {
    common::resonance_envelope(&case_params(case, true))
}

/// Candidate lines at 25 Hz: BPFO, BPFI, 2·BSF.
fn candidates() -> [f64; 3] {
    let f = BearingGeometry::CHAPTER_1204.defect_frequencies(25.0);
    [f.bpfo, f.bpfi, 2.0 * f.bsf]
}

fn assert_line_dominates(case: &str, expected: usize) {
    common::assert_line_dominates(&envelope_of(case), candidates(), expected, case);
}

#[test]
fn outer_race_fault_shows_bpfo_in_the_envelope() {
    assert_line_dominates("OR3", 0);
}

#[test]
fn inner_race_fault_shows_bpfi_in_the_envelope() {
    assert_line_dominates("IR3", 1);
}

#[test]
fn ball_fault_shows_twice_the_ball_spin_frequency_in_the_envelope() {
    assert_line_dominates("BALL", 2);
}

#[test]
fn healthy_bpfo_line_is_below_one_percent_of_the_smallest_outer_race_fault() {
    // "No fault" is a number: the healthy bearing does show BPFO (varying compliance), but
    // the line is orders of magnitude weaker than OR1's (both in m/s²).
    let bpfo = candidates()[0];
    let healthy = envelope_of("healthy")
        .peak_in(0.99 * bpfo, 1.01 * bpfo)
        .unwrap()
        .amplitude;
    let or1 = envelope_of("OR1")
        .peak_in(0.99 * bpfo, 1.01 * bpfo)
        .unwrap()
        .amplitude;
    assert!(healthy < 0.01 * or1, "healthy {healthy} vs OR1 {or1} m/s²");
}
