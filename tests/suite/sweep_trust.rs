//! `bearing sweep` folders a data engineer can trust when resuming a colleague's half-finished
//! dataset on a shared folder: the plan says what every run did (speed profile, bearing file),
//! a resume cannot mix geometries, links and other processes' files in the folder are never
//! written through or deleted, `--table-only` trusts no row it cannot check, and the options
//! are bounded and validated.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn bearing_in(cwd: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_bearing"))
        .current_dir(cwd)
        .args(args)
        .output()
        .expect("run bearing")
}

fn bearing(args: &[&str]) -> Output {
    bearing_in(Path::new(env!("CARGO_MANIFEST_DIR")), args)
}

use super::sweep_cli::{ok, s};

/// `bearing sweep PLAN --out OUT --quiet EXTRA...`.
fn sweep(plan: &Path, out: &Path, extra: &[&str]) -> Output {
    let mut args = vec!["sweep", s(plan), "--out", s(out), "--quiet"];
    args.extend_from_slice(extra);
    bearing(&args)
}

/// Exit code 2 and one stderr line containing `needle`; the line.
fn refused(out: &Output, needle: &str) -> String {
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "not one line: {err}");
    assert!(err.contains(needle), "'{err}' lacks '{needle}'");
    err
}

fn write(path: &Path, text: &str) -> PathBuf {
    std::fs::write(path, text).unwrap();
    path.to_path_buf()
}

/// The rows of DIR/runs.csv as (header, rows of cells).
fn table(dir: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(dir.join("runs.csv")).unwrap();
    let mut lines = text
        .lines()
        .map(|l| l.split(',').map(String::from).collect());
    (lines.next().unwrap(), lines.collect())
}

fn cell<'a>(header: &[String], row: &'a [String], name: &str) -> &'a str {
    let k = header.iter().position(|h| h == name).unwrap_or_else(|| {
        panic!("no column {name} in {header:?}");
    });
    &row[k]
}

const TINY: &str = "duration = 0.01\nsample_rate = 12800\nrepeats = 2\n";

#[test]
fn a_speed_profile_with_a_shaft_speed_is_refused_naming_the_field() {
    let dir = tempfile::tempdir().unwrap();
    for (extra, field) in [
        ("[set]\n\"shaft.speed\" = 1\n", "set.\"shaft.speed\""),
        (
            "[vary]\n\"shaft.speed\" = [\"20Hz\", \"30Hz\"]\n",
            "vary.\"shaft.speed\"",
        ),
    ] {
        let plan = write(
            &dir.path().join("plan.toml"),
            &format!("{TINY}speed_profile = \"ramp:10:40:1\"\n{extra}"),
        );
        let out = dir.path().join("never");
        let e = refused(&bearing(&["sweep", s(&plan), "--out", s(&out)]), field);
        assert!(e.contains("speed_profile"), "{e}");
        assert!(!out.exists());
    }
}

#[test]
fn a_profile_run_records_its_profile_and_speed_range_not_a_constant_speed() {
    let dir = tempfile::tempdir().unwrap();
    // a ramp 10 Hz -> 40 Hz over 1 s: a run of 0.01 s passes 10 to 10.3 Hz
    let plan = write(
        &dir.path().join("plan.toml"),
        &format!("{TINY}speed_profile = \"ramp:10:40:1\"\n"),
    );
    let out = dir.path().join("d");
    ok(&sweep(&plan, &out, &[]));
    let (header, rows) = table(&out);
    for row in &rows {
        assert_eq!(cell(&header, row, "speed_profile"), "ramp:10:40:1");
        assert_eq!(cell(&header, row, "shaft_speed_min_hz"), "10.0");
        assert_eq!(cell(&header, row, "shaft_speed_max_hz"), "10.3");
        assert_eq!(cell(&header, row, "shaft_speed_hz"), "", "no one speed");
        assert_eq!(cell(&header, row, "shaft.speed"), "");
    }
    let meta: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("dataset.json")).unwrap()).unwrap();
    assert_eq!(meta["speed_profile"]["profile"], "ramp:10:40:1");
}

const NINE: &str =
    "bearing.n_balls = 9\nbearing.ball_diameter = 7.94e-3\nbearing.pitch_diameter = 39.04e-3\n";
const TWELVE: &str =
    "bearing.n_balls = 12\nbearing.ball_diameter = 7.94e-3\nbearing.pitch_diameter = 39.04e-3\n";

#[test]
fn a_bearing_file_is_read_beside_the_plan_and_recorded_in_row_table_and_folder() {
    let dir = tempfile::tempdir().unwrap();
    let plans = dir.path().join("plans");
    std::fs::create_dir(&plans).unwrap();
    write(&plans.join("my-bearing.toml"), NINE);
    let plan = write(
        &plans.join("plan.toml"),
        &format!("{TINY}bearing = \"my-bearing.toml\"\n"),
    );
    let out = dir.path().join("d");
    // run from another folder: the file is the plan's neighbour, not the working directory's
    ok(&bearing_in(
        dir.path(),
        &["sweep", s(&plan), "--out", s(&out), "--quiet"],
    ));
    let (header, rows) = table(&out);
    assert!(
        rows.iter()
            .all(|r| cell(&header, r, "bearing.n_balls") == "9")
    );
    assert_eq!(
        std::fs::read_to_string(out.join("bearing.toml")).unwrap(),
        "bearing.n_balls = 9\nbearing.ball_diameter = 0.00794\n\
         bearing.pitch_diameter = 0.03904\nbearing.contact_angle = 0.0\n"
    );
    let meta: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("dataset.json")).unwrap()).unwrap();
    assert_eq!(meta["bearing"]["bearing.n_balls"], 9);
    let card = std::fs::read_to_string(out.join("README.md")).unwrap();
    assert!(card.contains("bearing.n_balls = 9"), "{card}");
}

#[test]
fn a_resume_after_the_bearing_file_changed_is_refused_and_mixes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let geometry = write(&dir.path().join("b.toml"), NINE);
    let plan = write(
        &dir.path().join("plan.toml"),
        &format!("{TINY}bearing = \"b.toml\"\n"),
    );
    let out = dir.path().join("d");
    ok(&sweep(&plan, &out, &["--runs", "0"]));
    write(&geometry, TWELVE);
    refused(&sweep(&plan, &out, &[]), "another bearing geometry");
    assert!(!out.join("runs/run-000001.json").exists(), "no 12-ball run");
    // a cluster worker given the client's geometry (the 9 balls) completes it consistently
    let client = write(&dir.path().join("client.toml"), NINE);
    ok(&sweep(&plan, &out, &["--geometry", s(&client)]));
    let (header, rows) = table(&out);
    assert!(
        rows.iter()
            .all(|r| cell(&header, r, "bearing.n_balls") == "9")
    );
}

#[test]
fn jobs_beyond_the_runs_are_capped_and_the_cap_is_said() {
    let dir = tempfile::tempdir().unwrap();
    let plan = write(&dir.path().join("plan.toml"), TINY);
    let out = dir.path().join("d");
    let r = bearing(&["sweep", s(&plan), "--out", s(&out), "--jobs", "100000"]);
    ok(&r);
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(
        err.contains("--jobs 100000 capped at 2: 2 runs to do"),
        "{err}"
    );
    assert!(err.contains("on 2 jobs"), "{err}");
}

#[cfg(unix)]
#[test]
fn a_link_planted_in_the_folder_is_refused_and_its_target_is_untouched() {
    let dir = tempfile::tempdir().unwrap();
    let plan = write(&dir.path().join("plan.toml"), TINY);
    let out = dir.path().join("d");
    ok(&sweep(&plan, &out, &["--runs", "0"]));
    let victim = write(&dir.path().join("victim.txt"), "keep me\n");
    for planted in ["signals/run-000001.npy", "runs/run-000001.json"] {
        let link = out.join(planted);
        std::os::unix::fs::symlink(&victim, &link).unwrap();
        let e = refused(&sweep(&plan, &out, &[]), "is a symbolic link");
        assert!(e.contains(planted), "{e}");
        assert_eq!(std::fs::read_to_string(&victim).unwrap(), "keep me\n");
        std::fs::remove_file(&link).unwrap();
    }
    // the folder's own sub-folder as a link elsewhere is refused too
    let elsewhere = dir.path().join("elsewhere");
    std::fs::create_dir(&elsewhere).unwrap();
    let fresh = dir.path().join("fresh");
    std::fs::create_dir(&fresh).unwrap();
    std::os::unix::fs::symlink(&elsewhere, fresh.join("signals")).unwrap();
    refused(&sweep(&plan, &fresh, &[]), "is a symbolic link");
    assert_eq!(std::fs::read_dir(&elsewhere).unwrap().count(), 0);
}

#[cfg(unix)]
#[test]
fn the_table_writer_leaves_a_live_sweep_s_temporaries_alone() {
    use std::os::fd::AsRawFd;
    let dir = tempfile::tempdir().unwrap();
    let plan = write(&dir.path().join("plan.toml"), TINY);
    let out = dir.path().join("d");
    ok(&sweep(&plan, &out, &[]));
    // another sweep is live in the folder (it holds the shared lock) and writing a temporary
    let temp = write(
        &out.join("signals/.run-000001.npy.partial-999999-0"),
        "half",
    );
    let lock = std::fs::File::open(out.join(".sweep.lock")).unwrap();
    // SAFETY: flock on a descriptor the File owns.
    assert_eq!(unsafe { libc::flock(lock.as_raw_fd(), libc::LOCK_SH) }, 0);
    ok(&sweep(&plan, &out, &["--table-only"]));
    assert!(temp.exists(), "a live sweep's temporary was deleted");
    drop(lock);
    ok(&sweep(&plan, &out, &["--table-only"]));
    assert!(
        !temp.exists(),
        "alone, a killed process's temporary is removed"
    );
}

#[test]
fn table_only_refuses_rows_that_are_not_this_plan_s_runs() {
    let dir = tempfile::tempdir().unwrap();
    let plan = write(&dir.path().join("plan.toml"), TINY);
    let out = dir.path().join("d");
    ok(&sweep(&plan, &out, &[]));
    let row_path = out.join("runs/run-000001.json");
    let good = std::fs::read_to_string(&row_path).unwrap();
    let table_before = std::fs::read(out.join("runs.csv")).unwrap();
    for (edit, needle) in [
        (
            good.replace("\"run_id\": \"1\"", "\"run_id\": \"0\""),
            "run_id = '0'",
        ),
        (
            good.replace("signals/run-000001.npy", "../../../etc/passwd"),
            "signal = '../../../etc/passwd'",
        ),
        (
            good.replace("\"status\": \"ok\"", "\"status\": \"ok\\nforged,row\""),
            "status = 'ok\\nforged,row' is neither ok",
        ),
        (
            good.replace("\"status\": \"ok\"", "\"status\": \"ok\", \"extra\": \"x\""),
            "'extra' is not a column",
        ),
        ("junk".to_string(), "not a run row"),
        (" ".repeat(300_000), "a run row is about 1 KB"),
    ] {
        write(&row_path, &edit);
        let e = refused(&sweep(&plan, &out, &["--table-only"]), needle);
        assert!(e.contains("run-000001.json"), "{e}");
        assert_eq!(std::fs::read(out.join("runs.csv")).unwrap(), table_before);
    }
}

#[test]
fn a_dry_run_honours_and_checks_runs() {
    let dir = tempfile::tempdir().unwrap();
    let plan = write(
        &dir.path().join("plan.toml"),
        "duration = 0.01\nrepeats = 10\n",
    );
    let dry = |runs: &str| {
        bearing(&[
            "sweep",
            s(&plan),
            "--out",
            "unused",
            "--dry-run",
            "--json",
            "--runs",
            runs,
        ])
    };
    refused(&dry("a"), "--runs 'a'");
    refused(&dry("0..11"), "goes beyond");
    let r = dry("2..5,7");
    ok(&r);
    let v: serde_json::Value = serde_json::from_slice(&r.stdout).unwrap();
    assert_eq!(
        (v["runs"].as_u64(), v["plan_runs"].as_u64()),
        (Some(4), Some(10))
    );
    assert_eq!(v["classes"], serde_json::json!({"healthy": 4}));
}

#[test]
fn control_characters_in_a_plan_value_are_escaped_in_the_message() {
    let dir = tempfile::tempdir().unwrap();
    let plan = write(
        &dir.path().join("plan.toml"),
        "duration = 0.01\n[set]\n\"shaft.speed\" = \"25\\u001b[2JHz\"\n",
    );
    let r = bearing(&["sweep", s(&plan), "--out", "unused", "--dry-run"]);
    let e = refused(&r, "\\u{1b}[2J");
    assert!(!e.contains('\u{1b}'), "{e:?}");
}

#[test]
fn a_fractional_sample_count_is_shown_to_six_digits() {
    let dir = tempfile::tempdir().unwrap();
    let plan = write(&dir.path().join("plan.toml"), "duration = 1e-9\n");
    refused(
        &bearing(&["sweep", s(&plan), "--out", "unused", "--dry-run"]),
        "is 0.0000512 samples",
    );
}
