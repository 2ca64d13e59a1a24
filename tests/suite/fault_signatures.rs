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

/// Peak near each candidate, searched within ±1 % (2·BSF and BPFO are only 2.8 % apart).
fn candidate_peaks(s: &Spectrum) -> [(f64, f64); 3] {
    candidates().map(|f| {
        let p = s.peak_in(0.99 * f, 1.01 * f).unwrap();
        (p.frequency_hz, p.amplitude)
    })
}

fn assert_line_dominates(case: &str, expected: usize) {
    let peaks = candidate_peaks(&envelope_of(case));
    let f = candidates()[expected];
    let (found, amp) = peaks[expected];
    assert!(
        (found - f).abs() / f < 0.005,
        "{case}: line at {found} Hz, expected {f} Hz ({peaks:?})"
    );
    for (i, p) in peaks.iter().enumerate() {
        assert!(
            i == expected || p.1 < amp,
            "{case}: candidate {i} at {p:?} beats {amp} ({peaks:?})"
        );
    }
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
