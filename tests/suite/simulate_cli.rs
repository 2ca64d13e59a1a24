//! `bearing simulate` as a user meets it: its CSV, its options, and a clear one-line error with
//! exit code 2 (and no file left behind) for every kind of bad input.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn bearing(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_bearing"))
        .args(args)
        .output()
        .expect("run bearing")
}

fn temp_dir() -> tempfile::TempDir {
    tempfile::tempdir().unwrap()
}

fn out_path(dir: &Path) -> PathBuf {
    dir.join("out.csv")
}

fn simulate(dir: &Path, extra: &[&str]) -> Output {
    let out = out_path(dir);
    let mut args = vec!["simulate", "--out", out.to_str().unwrap()];
    if !extra.contains(&"--duration") {
        args.extend_from_slice(&["--duration", "0.01"]);
    }
    args.extend_from_slice(extra);
    bearing(&args)
}

/// Asserts exit code 2, a single stderr line mentioning every `needle`, and no output file.
fn assert_rejected(dir: &Path, extra: &[&str], needles: &[&str]) {
    let o = simulate(dir, extra);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{extra:?}: {err}");
    assert_eq!(
        err.trim_end().lines().count(),
        1,
        "{extra:?}: not one line: {err}"
    );
    for n in needles {
        assert!(err.contains(n), "{extra:?}: '{err}' lacks '{n}'");
    }
    assert!(
        std::fs::read_dir(dir).unwrap().next().is_none(),
        "{extra:?}: left a file behind"
    );
}

fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(|c| c.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

#[test]
fn writes_time_and_every_output_at_the_sample_rate() {
    let d = temp_dir();
    let o = simulate(d.path(), &["--case", "OR3"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (header, rows) = read_csv(&out_path(d.path()));
    assert_eq!(header[0], "time");
    assert!(header.contains(&"sensor.ay".to_string()) && header.contains(&"freq.bpfo".to_string()));
    assert_eq!(rows.len(), 513, "t = 0 plus 512 steps of 1/51200 s");
    assert!((rows[512][0] - 0.01).abs() < 1e-15);
}

#[test]
fn outputs_option_keeps_only_the_named_columns() {
    let d = temp_dir();
    assert!(
        simulate(d.path(), &["--outputs", "sensor.ay,contact.loaded_balls"])
            .status
            .success()
    );
    let (header, rows) = read_csv(&out_path(d.path()));
    assert_eq!(header, ["time", "sensor.ay", "contact.loaded_balls"]);
    assert!(rows.iter().all(|r| r[2] >= 1.0 && r[2].fract() == 0.0));
}

#[test]
fn per_ball_loads_add_up_to_the_contact_force() {
    let d = temp_dir();
    assert!(
        simulate(
            d.path(),
            &[
                "--per-ball",
                "--set",
                "slip.amplitude=0",
                "--outputs",
                "contact.fy,cage.angle"
            ]
        )
        .status
        .success()
    );
    let (header, rows) = read_csv(&out_path(d.path()));
    assert_eq!(header.len(), 3 + 3 * 12);
    assert_eq!(
        [&header[3], &header[15], &header[27], &header[38]],
        [
            "ball1.load",
            "ball1.deflection",
            "ball1.angle",
            "ball12.angle"
        ]
    );
    for r in &rows {
        // f_y = Σ Q_j sin φ_j with φ_j = θ_c + 2π(j−1)/12 (slip off).
        let fy: f64 = (0..12)
            .map(|j| r[3 + j] * (r[2] + std::f64::consts::TAU * j as f64 / 12.0).sin())
            .sum();
        assert!(
            (fy - r[1]).abs() < 1e-9 * r[1].abs().max(1.0),
            "{fy} vs {}",
            r[1]
        );
    }
}

#[test]
fn per_ball_angles_are_the_cage_angle_plus_the_ball_spacing_and_loads_follow_deflections() {
    let d = temp_dir();
    assert!(
        simulate(
            d.path(),
            &[
                "--per-ball",
                "--set",
                "slip.amplitude=0",
                "--outputs",
                "cage.angle"
            ]
        )
        .status
        .success()
    );
    let (_, rows) = read_csv(&out_path(d.path()));
    for r in &rows {
        for j in 0..12 {
            let (load, deflection, angle) = (r[2 + j], r[14 + j], r[26 + j]);
            let expected =
                (r[1] + std::f64::consts::TAU * j as f64 / 12.0).rem_euclid(std::f64::consts::TAU);
            assert!(
                (angle - expected).abs() < 1e-12,
                "ball {j}: {angle} vs {expected}"
            );
            assert_eq!(
                load > 0.0,
                deflection > 0.0,
                "ball {j}: {load} N at {deflection} m"
            );
        }
    }
}

#[test]
fn same_arguments_give_byte_identical_files() {
    let (a, b) = (temp_dir(), temp_dir());
    for d in [&a, &b] {
        assert!(
            simulate(d.path(), &["--case", "IR3", "--set", "slip.seed=3"])
                .status
                .success()
        );
    }
    assert_eq!(
        std::fs::read(out_path(a.path())).unwrap(),
        std::fs::read(out_path(b.path())).unwrap()
    );
}

#[test]
fn input_table_rows_are_held_until_the_next_row() {
    let d = temp_dir();
    let table = d.path().join("in.csv");
    std::fs::write(
        &table,
        "time,load.y,shaft.speed\n0,50,157.07963267948966\n0.005,100,100\n",
    )
    .unwrap();
    let out = d.path().join("o.csv");
    let o = bearing(&[
        "simulate",
        "--duration",
        "0.01",
        "--input",
        table.to_str().unwrap(),
        "--outputs",
        "freq.bpfo",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (_, rows) = read_csv(&out);
    let bpfo_per_rad_s = 118.98954703832754 / 157.07963267948966;
    // Outputs at t report the inputs held over the step that ended at t: the new row takes
    // effect at t = 0.005 (sample 256) and shows from the next sample on.
    assert!((rows[256][1] - 118.98954703832754).abs() < 1e-9);
    assert!(
        (rows[257][1] - 100.0 * bpfo_per_rad_s).abs() < 1e-9,
        "{}",
        rows[257][1]
    );
}

#[test]
fn speed_ramp_moves_the_characteristic_frequencies() {
    let d = temp_dir();
    assert!(
        simulate(
            d.path(),
            &[
                "--speed-profile",
                "ramp:10:30:0.01",
                "--outputs",
                "freq.bpfi"
            ]
        )
        .status
        .success()
    );
    let (_, rows) = read_csv(&out_path(d.path()));
    let per_hz = 181.01045296167248 / 25.0;
    assert!((rows[1][1] - 10.0 * per_hz).abs() < 1e-9);
    assert!(
        (rows[512][1] - (10.0 + 20.0 * 511.0 / 512.0) * per_hz).abs() < 1e-6,
        "{}",
        rows[512][1]
    );
}

#[test]
fn unknown_variable_is_rejected_by_name() {
    assert_rejected(
        temp_dir().path(),
        &["--set", "bearing.balls=12"],
        &["bearing.balls", "unknown"],
    );
}

#[test]
fn non_numeric_value_is_rejected() {
    assert_rejected(
        temp_dir().path(),
        &["--set", "fault.width=wide"],
        &["fault.width", "not a number"],
    );
}

#[test]
fn negative_size_is_rejected_with_its_range() {
    assert_rejected(
        temp_dir().path(),
        &["--set", "bearing.ball_diameter=-1e-3"],
        &["bearing.ball_diameter", "> 0"],
    );
    assert_rejected(
        temp_dir().path(),
        &["--case", "OR1", "--set", "fault.depth=-1"],
        &["fault.depth", "> 0"],
    );
}

#[test]
fn ball_larger_than_pitch_diameter_is_rejected() {
    assert_rejected(
        temp_dir().path(),
        &["--set", "bearing.ball_diameter=0.04"],
        &["bearing.pitch_diameter", "ball_diameter"],
    );
}

#[test]
fn fewer_than_three_balls_are_rejected() {
    assert_rejected(
        temp_dir().path(),
        &["--set", "bearing.n_balls=2"],
        &["bearing.n_balls", ">= 3"],
    );
}

#[test]
fn zero_or_negative_tolerance_is_rejected() {
    assert_rejected(
        temp_dir().path(),
        &["--set", "solver.rel_tol=0"],
        &["solver.rel_tol", "(0, 1)"],
    );
    assert_rejected(
        temp_dir().path(),
        &["--set", "solver.rel_tol=-1e-6"],
        &["solver.rel_tol"],
    );
    assert_rejected(
        temp_dir().path(),
        &["--set", "solver.max_step=0"],
        &["solver.max_step"],
    );
}

#[test]
fn spall_wider_than_the_ball_is_rejected() {
    assert_rejected(
        temp_dir().path(),
        &["--case", "OR3", "--set", "fault.width=0.01"],
        &["fault.width", "ball_diameter"],
    );
}

#[test]
fn unknown_case_preset_and_profile_are_rejected() {
    assert_rejected(temp_dir().path(), &["--case", "OR9"], &["--case", "OR9"]);
    assert_rejected(temp_dir().path(), &["--preset", "fast"], &["--preset"]);
    assert_rejected(
        temp_dir().path(),
        &["--speed-profile", "ramp:1:2"],
        &["--speed-profile"],
    );
}

#[test]
fn outputs_cannot_be_set_and_unknown_outputs_are_named() {
    assert_rejected(
        temp_dir().path(),
        &["--set", "sensor.ay=1"],
        &["sensor.ay", "output"],
    );
    assert_rejected(
        temp_dir().path(),
        &["--outputs", "sensor.az"],
        &["sensor.az"],
    );
}

#[test]
fn malformed_input_table_names_file_and_line() {
    let d = temp_dir();
    let table = d.path().join("bad.csv");
    std::fs::write(&table, "time,load.y\n0,50\n0.001,abc\n").unwrap();
    let out = d.path().join("o.csv");
    let o = bearing(&[
        "simulate",
        "--input",
        table.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2));
    assert!(err.contains("bad.csv:3") && err.contains("abc"), "{err}");
    assert!(!out.exists());
}

#[test]
fn non_positive_duration_is_rejected() {
    assert_rejected(temp_dir().path(), &["--duration", "0"], &["--duration"]);
}

#[test]
fn usage_errors_are_one_line_with_exit_code_2() {
    for args in [
        &["simulate"][..],
        &["simulate", "--duration", "x", "--out", "o.csv"],
        &["frobnicate"],
    ] {
        let o = bearing(args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
    }
}

#[test]
fn absurd_operating_points_are_rejected_with_the_model_limit() {
    // beyond Hertz theory (1 % of the ball diameter of deflection) and beyond the n·d_m speed
    // limit: refused before the run, naming the input and its valid range
    assert_rejected(
        temp_dir().path(),
        &["--set", "load.y=1e9"],
        &["load", "<= 7.43"],
    );
    assert_rejected(
        temp_dir().path(),
        &["--set", "shaft.speed=1e5"],
        &["shaft.speed", "<= 3.04"],
    );
    assert_rejected(
        temp_dir().path(),
        &["--set", "bearing.radial_clearance=0.01"],
        &["bearing.radial_clearance", "ball_diameter"],
    );
    assert_rejected(
        temp_dir().path(),
        &["--set", "solver.max_step=1e-300"],
        &["solver.max_step", "1e-9"],
    );
}

#[test]
fn a_run_that_leaves_the_model_limits_midway_fails_without_a_partial_file() {
    // 1 kg·m of unbalance at 25 Hz is a 25 kN rotating load: the deflection limit is crossed
    // within the first millisecond
    assert_rejected(
        temp_dir().path(),
        &[
            "--set",
            "unbalance.mass_eccentricity=1",
            "--duration",
            "0.5",
        ],
        &["contact deflection", "t = "],
    );
}

#[test]
fn a_csv_that_cannot_fit_on_the_disk_is_refused_before_the_run() {
    // 1e10 samples (the cap) of every output and every ball: at least 4 bytes a value is
    // some 2.7 TB, beyond any test machine's free space; refused at once, as the sweep does
    let dir = temp_dir();
    assert_rejected(
        dir.path(),
        &[
            "--duration",
            "100000",
            "--sample-rate",
            "100000",
            "--per-ball",
        ],
        &["TB of CSV", "free", "--duration"],
    );
}

#[test]
fn a_fractional_sample_count_is_shown_to_six_digits() {
    let dir = temp_dir();
    assert_rejected(
        dir.path(),
        &["--duration", "1e-9", "--sample-rate", "51200"],
        &["is 0.0000512 samples"],
    );
}
