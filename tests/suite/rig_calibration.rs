//! `bearing calibrate` on a real recording: the fitted rig, simulated with the healthy
//! bearing, reproduces the recording's spectral envelope (1/3-octave band levels).

use crate::common::recordings_dir;
use bearing_fmu::analysis::recordings::load;
use bearing_fmu::cli::calibrate::fit;

#[test]
#[ignore = "needs the development recordings beside the repository (../shared/data/recordings); scripts/test-needs-setup.sh runs it"]
fn a_rig_fitted_to_the_cwru_healthy_record_reproduces_its_band_levels_within_3_db() {
    let r = load(&recordings_dir(), "1797_Normal_0_DE12").unwrap();
    // the CWRU records are in g
    let x: Vec<f64> = r.samples.iter().map(|v| v * 9.80665).collect();
    let f = fit(&x, r.fs, &r.geometry, r.shaft_hz, 2.0).unwrap();
    // the stated accuracy: median |simulated − recorded| over the 1/3-octave bands ≤ 3 dB
    let median = f.median_abs_error_db();
    assert!(f.centres.len() >= 15, "{} bands", f.centres.len());
    assert!(
        median <= 3.0,
        "median |error| {median} dB: {:?}",
        f.errors_db
    );
    // the rig found the record's structure: modes on, shaft lines, a sensor floor
    assert!(f.rig.has_modes());
    assert!(f.noise_rms > 0.0);
    assert!(f.rig.unbalance_kg_m > 0.0 || f.rig.looseness_n > 0.0);
}

#[test]
#[ignore = "needs the development recordings beside the repository (../shared/data/recordings); scripts/test-needs-setup.sh runs it"]
fn a_rig_fitted_to_the_hit_healthy_record_keeps_the_bearings_own_lines_under_the_recording() {
    let r = load(&recordings_dir(), "HITMFS_Normal_900").unwrap();
    let x: Vec<f64> = r.samples.iter().map(|v| v * 9.80665).collect();
    let f = fit(&x, r.fs, &r.geometry, r.shaft_hz, 2.0).unwrap();
    // The healthy bearing's own ball-pass lines (BPFO = 53.8 Hz and its harmonics) go through
    // the fitted frame mode. A path fitted without them put the 50–160 Hz bands 20–24 dB above
    // the recording; with them the path's scale comes down. What is left over is the four
    // modes' shape against 26 bands (the worst band 8 dB over, at 157 Hz): 10 dB is that
    // with a margin, half of what the lines alone gave.
    let worst = f.errors_db.iter().copied().fold(f64::MIN, f64::max);
    assert!(
        worst <= 10.0,
        "worst band {worst} dB over: {:?}",
        f.errors_db
    );
    // and the median band as stated in docs/model.md (3.2 dB; 3.9 before)
    let median = f.median_abs_error_db();
    assert!(
        median <= 3.5,
        "median |error| {median} dB: {:?}",
        f.errors_db
    );
}
