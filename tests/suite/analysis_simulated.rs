//! Diagnosis of signals from the model itself (`bearing simulate`, sensor.ay at 51.2 kHz) with
//! measurement noise added (sensor.noise_rms = 0.01 m/s²; docs/model.md §6: a noise-free healthy
//! bearing shows a real but tiny BPFO line, so "healthy" is judged on noisy signals). The first
//! 50 ms are skipped: the start-up transient of docs/model.md §2.

use bearing_fmu::analysis::diagnose::{DiagnoseOptions, Diagnosis, Verdict, diagnose};
use bearing_fmu::analysis::io::{ReadOptions, read_signal};
use bearing_fmu::bearing::geometry::BearingGeometry;
use std::process::Command;

fn simulate_and_diagnose(case: &str, seconds: f64) -> Diagnosis {
    let dir = std::env::temp_dir().join(format!("bearing-sim-{case}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("x.csv");
    let status = Command::new(env!("CARGO_BIN_EXE_bearing"))
        .args([
            "simulate",
            "--case",
            case,
            "--set",
            "sensor.noise_rms=0.01",
            "--quiet",
        ])
        .args([
            "--duration",
            &seconds.to_string(),
            "--outputs",
            "sensor.ay",
            "--out",
        ])
        .arg(&out)
        .status()
        .unwrap();
    assert!(status.success());
    let sig = read_signal(
        &out,
        &ReadOptions {
            column: Some("sensor.ay".into()),
            ..Default::default()
        },
    )
    .unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    assert!((sig.fs - 51200.0).abs() < 1e-6);
    let skip = (0.05 * sig.fs) as usize;
    diagnose(
        &sig.samples[skip..],
        sig.fs,
        &BearingGeometry::CHAPTER_1204,
        25.0,
        &DiagnoseOptions::default(),
    )
    .unwrap()
}

#[test]
fn simulated_outer_race_spall_is_outer_race() {
    let d = simulate_and_diagnose("OR3", 2.0);
    assert_eq!(d.verdict, Verdict::OuterRace, "{:?}", d.reasons);
    // No slip on the outer race line beyond the cage jitter: BPFO 118.99 Hz within 0.5 %.
    assert!((d.faults.outer_race.detected_hz / 118.99 - 1.0).abs() < 0.005);
}

#[test]
fn simulated_inner_race_spall_is_inner_race_with_shaft_sidebands() {
    let d = simulate_and_diagnose("IR3", 2.0);
    assert_eq!(d.verdict, Verdict::InnerRace, "{:?}", d.reasons);
    assert!(d.faults.inner_race.sidebands.iter().all(|l| l.significant));
}

#[test]
fn simulated_ball_spall_is_ball() {
    // A single ball strikes only while it crosses the load zone, once per cage turn: its energy
    // spreads over 2·BSF ± k·FTF. Four seconds (40 cage turns) resolve the comb.
    let d = simulate_and_diagnose("BALL", 4.0);
    assert_eq!(d.verdict, Verdict::Ball, "{:?}", d.reasons);
    assert!((d.faults.ball.expected_hz - 115.76).abs() < 0.01);
}

#[test]
fn simulated_healthy_bearing_with_noise_is_healthy() {
    let d = simulate_and_diagnose("healthy", 2.0);
    assert_eq!(d.verdict, Verdict::Healthy, "{:?}", d.reasons);
}
