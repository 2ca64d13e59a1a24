//! The command line as the README teaches it: every README command of "Simulate from the command
//! line" and "Analyse signals" runs as written on the shipped example inputs, and the conventions
//! it states hold (speeds with units, `--bearing` presets, `bearing variables`, one band format,
//! default CWT scales, a spectrum summary on a terminal).

use bearing_fmu::model::variables::VARIABLES;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn bearing(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_bearing"))
        .args(args)
        .current_dir(repo())
        .output()
        .expect("run bearing")
}

fn ok(o: &Output) -> String {
    assert!(
        o.status.success(),
        "exit {:?}: {}",
        o.status,
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout.clone()).unwrap()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The `sh` blocks of the README section with this heading.
fn readme_block(heading: &str) -> String {
    let readme = std::fs::read_to_string(repo().join("README.md")).unwrap();
    let section = readme
        .split("\n## ")
        .find(|s| s.starts_with(heading))
        .unwrap_or_else(|| panic!("README has no section {heading}"));
    section
        .split("```sh\n")
        .skip(1)
        .map(|b| b.split("```").next().unwrap())
        .collect()
}

/// Runs a README block as a shell script in the repository, with `out/` in a temporary folder
/// and `target/release/bearing` the binary under test.
fn run_readme_block(heading: &str, out: &Path) {
    let script = readme_block(heading)
        .replace("out/", &format!("{}/", out.display()))
        .replace("target/release/bearing", env!("CARGO_BIN_EXE_bearing"));
    let o = Command::new("sh")
        .args(["-e", "-x", "-c", &script])
        .current_dir(repo())
        // scripts/diagnose_dataset.py's CLI
        .env("BEARING_EXE", env!("CARGO_BIN_EXE_bearing"))
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "README {heading}:\n{script}\n{}",
        stderr(&o)
    );
}

#[test]
fn the_readme_simulate_and_analyse_commands_run_as_written() {
    let d = tempfile::tempdir().unwrap();
    run_readme_block("Simulate from the command line", d.path());
    for f in ["or3.csv", "ir2.csv", "6205.csv", "runup.csv", "loads.csv"] {
        assert!(d.path().join(f).exists(), "{f}");
    }
    run_readme_block("Analyse signals", d.path());
    for f in [
        "spectrum.csv",
        "spectrum.png",
        "env.csv",
        "env.png",
        "kurtogram.png",
        "scalogram.png",
    ] {
        assert!(d.path().join(f).exists(), "{f}");
    }
}

#[test]
fn the_readme_dataset_commands_make_the_example_dataset_and_its_confusion_matrix() {
    let d = tempfile::tempdir().unwrap();
    run_readme_block("Make datasets", d.path());
    let table = std::fs::read_to_string(d.path().join("chapter-cases/runs.csv")).unwrap();
    assert_eq!(table.lines().count(), 1 + 384);
    assert!(
        table.lines().skip(1).all(|l| l.contains(",ok,")),
        "every run completes"
    );
}

#[test]
fn the_shipped_recording_is_diagnosed_as_its_inner_race_fault() {
    let text = ok(&bearing(&[
        "diagnose",
        "examples/data/cwru_105_IR007_DE12_1s.csv",
        "--fs",
        "12000",
        "--bearing",
        "6205",
        "--shaft-hz",
        "29.95",
    ]));
    assert!(text.starts_with("verdict: inner_race\n"), "{text}");
}

#[test]
fn bearing_variables_lists_every_row_of_the_variable_table() {
    let text = ok(&bearing(&["variables"]));
    let lines: Vec<&str> = text.lines().collect();
    assert!(lines[0].starts_with("name") && lines[0].contains("unit"));
    for (v, line) in VARIABLES.iter().zip(&lines[1..]) {
        assert!(line.starts_with(&format!("{} ", v.name)), "{line}");
        if let Some(u) = v.unit {
            assert!(line.contains(&format!(" {u} ")), "{line}");
        }
        assert!(line.ends_with(v.description), "{line}");
    }
    assert_eq!(lines.len(), VARIABLES.len() + 2, "header, rows, a note");
}

#[test]
fn bearing_variables_json_gives_unit_default_and_range_of_every_variable() {
    let text = ok(&bearing(&["variables", "--json"]));
    let list: Vec<serde_json::Value> = serde_json::from_str(&text).unwrap();
    assert_eq!(list.len(), VARIABLES.len());
    let speed = list.iter().find(|v| v["name"] == "shaft.speed").unwrap();
    assert_eq!(speed["unit"], "rad/s");
    assert_eq!(speed["causality"], "input");
    assert_eq!(speed["default"], "157.07963267948966");
    assert!(speed["valid"].as_str().unwrap().contains("finite"));
}

/// `freq.bpfo` at t = 0 of a run with these extra arguments, and what simulate said.
fn bpfo(extra: &[&str]) -> (f64, String) {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("o.csv");
    let mut args = vec![
        "simulate",
        "--duration",
        "0.01",
        "--outputs",
        "freq.bpfo",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let o = bearing(&args);
    ok(&o);
    let text = std::fs::read_to_string(&out).unwrap();
    let row = text.lines().nth(1).unwrap();
    (row.split(',').nth(1).unwrap().parse().unwrap(), stderr(&o))
}

#[test]
fn a_speed_in_hz_rpm_or_rad_per_s_is_the_same_speed() {
    let (hz, said) = bpfo(&["--set", "shaft.speed=30Hz"]);
    let (rpm, _) = bpfo(&["--set", "shaft.speed=1800rpm"]);
    let (rad, _) = bpfo(&["--set", "shaft.speed=188.49555921538757rad/s"]);
    assert!((hz - rpm).abs() < 1e-12 * hz && (hz - rad).abs() < 1e-12 * hz);
    assert!(
        said.contains("shaft speed 30 Hz = 1800 rpm = 188.496 rad/s"),
        "{said}"
    );
}

#[test]
fn a_bare_speed_is_rad_per_s_and_simulate_says_so() {
    let (_, said) = bpfo(&["--set", "shaft.speed=25"]);
    assert!(
        said.contains("shaft speed 3.97887 Hz = 238.732 rpm = 25 rad/s"),
        "{said}"
    );
}

#[test]
fn an_unknown_speed_unit_is_one_error_line_naming_the_units() {
    let o = bearing(&[
        "simulate",
        "--set",
        "shaft.speed=25kHz",
        "--out",
        "/dev/null",
    ]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert_eq!(e.lines().count(), 1, "{e}");
    assert!(
        e.contains("unknown unit 'kHz'") && e.contains("Hz, rpm or rad/s"),
        "{e}"
    );
}

#[test]
fn the_bearing_preset_sets_the_geometry_and_set_overrides_it() {
    // CWRU's 6205: BPFO = 3.5848 x the shaft speed (../shared/data/README.md)
    let (b, _) = bpfo(&["--bearing", "6205", "--set", "shaft.speed=10Hz"]);
    assert!((b - 35.848).abs() < 0.01, "{b}");
    let (b10, _) = bpfo(&[
        "--bearing",
        "6205",
        "--set",
        "shaft.speed=10Hz",
        "--set",
        "bearing.n_balls=10",
    ]);
    assert!((b10 - b * 10.0 / 9.0).abs() < 1e-9 * b, "{b10}");
}

#[test]
fn an_analysis_bearing_preset_equals_its_geometry_given_in_full() {
    let file = "examples/data/cwru_105_IR007_DE12_1s.csv";
    let common = [
        "diagnose",
        file,
        "--fs",
        "12000",
        "--shaft-hz",
        "29.95",
        "--json",
    ];
    let preset = ok(&bearing(&[&common[..], &["--bearing", "6205"]].concat()));
    let full = ok(&bearing(
        &[
            &common[..],
            &[
                "--balls",
                "9",
                "--ball-diameter",
                "7.94004e-3",
                "--pitch-diameter",
                "39.0398e-3",
            ],
        ]
        .concat(),
    ));
    let f = |t: &str, k: &str| {
        serde_json::from_str::<serde_json::Value>(t).unwrap()["frequencies_hz"][k]
            .as_f64()
            .unwrap()
    };
    for k in ["bpfo", "bpfi", "ftf"] {
        let (a, b) = (f(&preset, k), f(&full, k));
        assert!((a - b).abs() < 1e-9 * a, "{k}: {a} vs {b}");
    }
}

/// A short simulated OR3 signal in `dir`.
fn or3(dir: &Path) -> PathBuf {
    let p = dir.join("or3.csv");
    ok(&bearing(&[
        "simulate",
        "--case",
        "OR3",
        "--duration",
        "0.2",
        "--outputs",
        "sensor.ay",
        "--out",
        p.to_str().unwrap(),
    ]));
    p
}

#[test]
fn envelope_and_kurtogram_print_a_band_the_one_way() {
    let d = tempfile::tempdir().unwrap();
    let x = or3(d.path());
    let env = d.path().join("env.csv");
    let text = ok(&bearing(&[
        "envelope",
        x.to_str().unwrap(),
        "--band",
        "11000:19000",
        "--out",
        env.to_str().unwrap(),
    ]));
    assert_eq!(text, "band: 11000.0–19000.0 Hz\n");
    let text = ok(&bearing(&["kurtogram", x.to_str().unwrap()]));
    let band = text
        .strip_prefix("best band: ")
        .and_then(|t| t.split(" (").next())
        .unwrap();
    assert!(band.ends_with(" Hz") && band.contains('–'), "{text}");
    // and the printed band is accepted back as --band
    ok(&bearing(&[
        "envelope",
        x.to_str().unwrap(),
        "--band",
        band,
        "--out",
        env.to_str().unwrap(),
    ]));
}

#[test]
fn cwt_without_scales_uses_64_frequencies_from_1_khz_to_half_the_rate() {
    let d = tempfile::tempdir().unwrap();
    let x = or3(d.path());
    let out = d.path().join("cwt.csv");
    let o = bearing(&["cwt", x.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    ok(&o);
    assert!(stderr(&o).contains("64 scales"), "{}", stderr(&o));
    let text = std::fs::read_to_string(&out).unwrap();
    let f: Vec<f64> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(1).unwrap().parse().unwrap())
        .collect();
    assert_eq!(f.len(), 64);
    let (lo, hi) = (
        f.iter().cloned().fold(f64::MAX, f64::min),
        f.iter().cloned().fold(0.0, f64::max),
    );
    assert!(
        (lo - 1000.0).abs() < 1e-6 && (hi - 25600.0).abs() < 1e-6,
        "{lo} {hi}"
    );
}

#[test]
fn spectrum_without_out_writes_the_csv_to_a_pipe_and_a_summary_to_a_terminal() {
    let d = tempfile::tempdir().unwrap();
    let x = or3(d.path());
    let piped = ok(&bearing(&["spectrum", x.to_str().unwrap()]));
    assert!(piped.starts_with("frequency_hz,amplitude\n"));
    assert!(piped.lines().count() > 5000, "the whole table");
    // `script` gives the command a terminal for standard output
    let cmd = format!("{} spectrum {}", env!("CARGO_BIN_EXE_bearing"), x.display());
    let o = Command::new("script")
        .args(["-qec", &cmd, "/dev/null"])
        .output()
        .expect("script (util-linux)");
    let shown = ok(&o);
    assert!(shown.lines().count() < 20, "{shown}");
    assert!(
        shown.contains("highest peaks") && shown.contains("--out FILE.csv"),
        "{shown}"
    );
}

#[test]
fn simulate_ends_with_one_line_naming_the_file_and_the_speed() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("run.csv");
    let o = bearing(&[
        "simulate",
        "--duration",
        "0.01",
        "--outputs",
        "sensor.ay",
        "--out",
        out.to_str().unwrap(),
    ]);
    ok(&o);
    let said = stderr(&o);
    assert_eq!(
        said,
        format!(
            "simulate: wrote {} (513 rows, t = 0 to 0.01 s at 51200 Hz, 2 columns); shaft speed 25 Hz = 1500 rpm = 157.08 rad/s\n",
            out.display()
        )
    );
    let quiet = bearing(&[
        "simulate",
        "--duration",
        "0.01",
        "--quiet",
        "--out",
        out.to_str().unwrap(),
    ]);
    ok(&quiet);
    assert_eq!(stderr(&quiet), "", "--quiet says nothing");
}

#[test]
fn analysis_commands_name_the_files_they_wrote_when_stderr_is_a_terminal() {
    let d = tempfile::tempdir().unwrap();
    let x = or3(d.path());
    let (csv, png) = (d.path().join("s.csv"), d.path().join("s.png"));
    let cmd = format!(
        "{} spectrum {} --out {} --plot {}",
        env!("CARGO_BIN_EXE_bearing"),
        x.display(),
        csv.display(),
        png.display()
    );
    let o = Command::new("script")
        .args(["-qec", &cmd, "/dev/null"])
        .output()
        .expect("script (util-linux)");
    let shown = ok(&o);
    assert!(
        shown.contains(&format!("wrote {}", csv.display())),
        "{shown}"
    );
    assert!(
        shown.contains(&format!("wrote {}", png.display())),
        "{shown}"
    );
    // not a terminal: standard error stays empty on success
    let piped = bearing(&[
        "spectrum",
        x.to_str().unwrap(),
        "--out",
        csv.to_str().unwrap(),
    ]);
    ok(&piped);
    assert_eq!(stderr(&piped), "");
}

#[test]
fn bearing_variables_of_one_model_lists_only_that_model_s_variables() {
    use bearing_fmu::model::ModelKind;
    use bearing_fmu::model::variables::model_variables;
    let text = ok(&bearing(&[
        "variables",
        "--model",
        "BearingElement",
        "--json",
    ]));
    let list: Vec<serde_json::Value> = serde_json::from_str(&text).unwrap();
    let names: Vec<&str> = list.iter().map(|v| v["name"].as_str().unwrap()).collect();
    let expected: Vec<&str> = model_variables(ModelKind::BearingElement)
        .map(|v| v.name)
        .collect();
    assert_eq!(names, expected);
    let o = bearing(&["variables", "--model", "Rotor"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("expected RollingBearing or BearingElement"));
}
