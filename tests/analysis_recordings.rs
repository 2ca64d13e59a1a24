//! Diagnosis of real recordings (CWRU 12k drive end, MFPT) in ../shared/data/recordings, with the
//! default options for every file: no tuning per record.

use bearing_fmu::analysis::diagnose::{DiagnoseOptions, Diagnosis, Verdict, diagnose};
use bearing_fmu::analysis::io::{ReadOptions, read_signal};
use bearing_fmu::bearing::geometry::BearingGeometry;
use std::path::PathBuf;

fn recordings() -> PathBuf {
    PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../shared/data/recordings"
    ))
}

/// Reads a recording and its sidecar (geometry in inches, sampling rate, shaft speed) and diagnoses it.
fn diagnose_recording(name: &str) -> Diagnosis {
    let dir = recordings();
    let meta: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join(format!("{name}.json"))).unwrap())
            .unwrap();
    let b = &meta["bearing"];
    let inch = 0.0254;
    let geometry = BearingGeometry {
        n_balls: b["n_balls"].as_u64().or(b["n_rollers"].as_u64()).unwrap() as usize,
        ball_diameter_m: b["ball_diameter_in"]
            .as_f64()
            .or(b["roller_diameter_in"].as_f64())
            .unwrap()
            * inch,
        pitch_diameter_m: b["pitch_diameter_in"].as_f64().unwrap() * inch,
        contact_angle_rad: b["contact_angle_deg"].as_f64().unwrap().to_radians(),
    };
    let fs = meta["fs_hz"].as_f64().unwrap();
    let signal = read_signal(
        &dir.join(format!("{name}.csv")),
        &ReadOptions {
            fs: Some(fs),
            ..Default::default()
        },
    )
    .unwrap();
    diagnose(
        &signal.samples,
        fs,
        &geometry,
        meta["shaft_hz"].as_f64().unwrap(),
        &DiagnoseOptions::default(),
    )
    .unwrap()
}

fn summary(d: &Diagnosis) -> String {
    serde_json::to_string(&d.faults).unwrap()
}

#[test]
fn cwru_105_inner_race_7_mils_is_inner_race() {
    let d = diagnose_recording("1797_IR_7_DE12");
    assert_eq!(d.verdict, Verdict::InnerRace, "{}", summary(&d));
    // BPFI is 162.2 Hz; real lines sit within 1 % of it.
    assert!((d.faults.inner_race.detected_hz / 162.19 - 1.0).abs() < 0.01);
}

#[test]
fn cwru_209_inner_race_21_mils_is_inner_race() {
    let d = diagnose_recording("1797_IR_21_DE12");
    assert_eq!(d.verdict, Verdict::InnerRace, "{}", summary(&d));
    // The ±f_s sidebands are part of the evidence (the spall passes the load zone once per turn).
    assert!(
        d.faults.inner_race.sidebands.iter().any(|l| l.significant),
        "{}",
        summary(&d)
    );
}

#[test]
fn mfpt_inner_race_is_inner_race() {
    let d = diagnose_recording("MFPT_InnerRaceFault_vload_1");
    assert_eq!(d.verdict, Verdict::InnerRace, "{}", summary(&d));
    assert!((d.faults.inner_race.detected_hz / 118.88 - 1.0).abs() < 0.01);
}

#[test]
fn cwru_130_outer_race_7_mils_is_outer_race() {
    let d = diagnose_recording("1797_ORat6_7_DE12");
    assert_eq!(d.verdict, Verdict::OuterRace, "{}", summary(&d));
    assert!((d.faults.outer_race.detected_hz / 107.30 - 1.0).abs() < 0.01);
}

#[test]
fn cwru_97_normal_is_healthy() {
    let d = diagnose_recording("1797_Normal_0_DE12");
    assert_eq!(d.verdict, Verdict::Healthy, "{}", summary(&d));
}

#[test]
fn cwru_197_outer_race_14_mils_is_not_a_confident_wrong_answer() {
    // The published benchmark rates it not diagnosable.
    let d = diagnose_recording("1797_ORat6_14_DE12");
    assert!(
        matches!(d.verdict, Verdict::Inconclusive | Verdict::OuterRace),
        "{:?} {}",
        d.verdict,
        summary(&d)
    );
}

#[test]
fn cwru_222_ball_21_mils_is_ball_or_inconclusive_with_the_two_bsf_evidence() {
    let d = diagnose_recording("1797_B_21_DE12");
    assert!(
        matches!(d.verdict, Verdict::Ball | Verdict::Inconclusive),
        "{:?} {}",
        d.verdict,
        summary(&d)
    );
    // 2·BSF = 141.2 Hz (CWRU's "BSF" column): its line is reported whatever the verdict.
    let ball = &d.faults.ball;
    assert!((ball.expected_hz - 141.17).abs() < 0.05);
    assert!(ball.harmonics[0].significant, "{}", summary(&d));
    // Its raw (not pre-whitened) envelope also carries a BPFI-like pattern at ≈161.9 Hz with
    // ±f_s sidebands (CWRU's own data note): pre-whitening removes it, the diagnosis reports it.
    let raw = d.without_prewhitening.as_ref().unwrap();
    let ir = &raw.faults.inner_race;
    assert!(
        ir.detected && (ir.detected_hz - 161.9).abs() < 0.5,
        "{}",
        serde_json::to_string(raw).unwrap()
    );
    assert!(ir.sidebands.iter().all(|l| l.significant));
    assert!(d.reasons.iter().any(|r| r.contains("inner_race pattern")));
}
