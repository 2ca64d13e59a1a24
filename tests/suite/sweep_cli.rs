//! `bearing sweep`: a dataset's bytes depend on the plan alone (not on jobs, shards, or a kill
//! and a rerun), its signals are `bearing simulate`'s outputs, and a bad plan is one line.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn bearing(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_bearing"))
        .args(args)
        .output()
        .expect("run bearing")
}

pub fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

pub fn ok(out: &Output) {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Every file under `dir` (hidden temporaries excluded: they are never part of the dataset).
fn tree(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut files = BTreeMap::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap().flatten() {
            let p = e.path();
            if e.file_name().to_string_lossy().starts_with('.') {
                continue;
            }
            if p.is_dir() {
                stack.push(p);
            } else {
                files.insert(
                    p.strip_prefix(dir).unwrap().to_path_buf(),
                    std::fs::read(&p).unwrap(),
                );
            }
        }
    }
    files
}

fn hidden_files(dir: &Path) -> Vec<String> {
    ["signals", "runs"]
        .iter()
        .flat_map(|sub| std::fs::read_dir(dir.join(sub)).unwrap().flatten())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with('.'))
        .collect()
}

/// Eight chapter cases × two speeds × a random noise level, 2 repeats: 32 runs of 0.05 s.
const PLAN: &str = r#"duration = 0.05
sample_rate = 51200
outputs = ["sensor.ay", "contact.loaded_balls"]
dtype = "float32"
seed = 5
repeats = 2
[set]
"load.y" = 120
[vary]
case = ["healthy", "OR1", "OR2", "OR3", "IR1", "IR2", "IR3", "BALL"]
"shaft.speed" = ["20Hz", "1800rpm"]
"sensor.noise_rms" = { uniform = [0.0, 1.0] }
"#;

fn write_plan(dir: &Path, text: &str) -> PathBuf {
    let p = dir.join("plan.toml");
    std::fs::write(&p, text).unwrap();
    p
}

/// A complete reference dataset of `PLAN`, made with one job.
fn reference(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    let plan = write_plan(dir, PLAN);
    let out = dir.join("reference");
    ok(&bearing(&[
        "sweep",
        s(&plan),
        "--out",
        s(&out),
        "--jobs",
        "1",
        "--quiet",
    ]));
    tree(&out)
}

#[test]
fn the_same_plan_gives_the_same_bytes_on_one_and_on_two_jobs() {
    let dir = tempfile::tempdir().unwrap();
    let one = reference(dir.path());
    let plan = dir.path().join("plan.toml");
    let out = dir.path().join("two");
    ok(&bearing(&[
        "sweep",
        s(&plan),
        "--out",
        s(&out),
        "--jobs",
        "2",
        "--quiet",
    ]));
    assert_eq!(
        one.len(),
        2 * 32 + 4,
        "32 signals, 32 rows, plan, table, json, card"
    );
    assert!(one == tree(&out), "the two datasets differ");
}

#[test]
fn shards_run_apart_then_the_table_give_the_same_bytes() {
    // what the Dask package does: disjoint --runs with --no-table, then --table-only
    let dir = tempfile::tempdir().unwrap();
    let whole = reference(dir.path());
    let plan = dir.path().join("plan.toml");
    let out = dir.path().join("shards");
    for runs in ["20..32", "0..7,9", "7..20"] {
        ok(&bearing(&[
            "sweep",
            s(&plan),
            "--out",
            s(&out),
            "--runs",
            runs,
            "--no-table",
            "--quiet",
        ]));
    }
    assert!(!out.join("runs.csv").exists(), "--no-table writes no table");
    ok(&bearing(&[
        "sweep",
        s(&plan),
        "--out",
        s(&out),
        "--table-only",
        "--quiet",
    ]));
    assert!(whole == tree(&out), "the sharded dataset differs");
}

/// Starts a sweep of `PLAN` × 4 repeats (64 runs of 0.25 s) and sends it `signal` once a few
/// runs are complete; returns the folder.
fn interrupted_sweep(dir: &Path, signal: libc::c_int) -> PathBuf {
    let plan = write_plan(
        dir,
        &PLAN
            .replace("repeats = 2", "repeats = 4")
            .replace("duration = 0.05", "duration = 0.25"),
    );
    let out = dir.join("interrupted");
    let mut child = Command::new(env!("CARGO_BIN_EXE_bearing"))
        .args([
            "sweep",
            s(&plan),
            "--out",
            s(&out),
            "--jobs",
            "2",
            "--quiet",
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let started = Instant::now();
    let rows = || {
        std::fs::read_dir(out.join("runs"))
            .map(|d| {
                d.flatten()
                    .filter(|e| !e.file_name().to_string_lossy().starts_with('.'))
                    .count()
            })
            .unwrap_or(0)
    };
    while rows() < 4 {
        assert!(
            started.elapsed() < Duration::from_secs(60),
            "no run completed"
        );
        std::thread::sleep(Duration::from_millis(1));
    }
    // SAFETY: a plain kill(2) of our own child process.
    unsafe { libc::kill(child.id() as libc::pid_t, signal) };
    let status = child.wait().unwrap();
    assert!(
        !status.success(),
        "the sweep finished before the signal: make it longer"
    );
    assert!(rows() < 64, "the signal came too late to test anything");
    assert!(!out.join("runs.csv").exists());
    out
}

/// The interrupted folder, rerun, equals a sweep that was never interrupted.
fn rerun_matches_uninterrupted(dir: &Path, out: &Path) {
    let plan = dir.join("plan.toml");
    ok(&bearing(&["sweep", s(&plan), "--out", s(out), "--quiet"]));
    let fresh = dir.join("fresh");
    ok(&bearing(&[
        "sweep",
        s(&plan),
        "--out",
        s(&fresh),
        "--quiet",
    ]));
    assert!(tree(&fresh) == tree(out), "the resumed dataset differs");
}

#[test]
fn a_sweep_killed_mid_run_leaves_only_whole_runs_and_a_rerun_completes_it() {
    let dir = tempfile::tempdir().unwrap();
    let out = interrupted_sweep(dir.path(), libc::SIGKILL);
    // every row names a signal that is there and whole (a .npy of the full shape)
    for e in std::fs::read_dir(out.join("runs")).unwrap().flatten() {
        let name = e.file_name().to_string_lossy().into_owned();
        if name.starts_with('.') {
            continue;
        }
        let signal = out.join("signals").join(name.replace(".json", ".npy"));
        let bytes = std::fs::read(&signal).unwrap();
        let npy = npyz::NpyFile::new(&bytes[..]).unwrap();
        assert_eq!(npy.shape(), &[12800, 2]);
        assert_eq!(npy.into_vec::<f32>().unwrap().len(), 25600);
    }
    rerun_matches_uninterrupted(dir.path(), &out);
    assert!(
        hidden_files(&out).is_empty(),
        "the completed dataset keeps no temporaries"
    );
}

#[test]
fn ctrl_c_removes_the_partial_files_and_a_rerun_completes_the_dataset() {
    let dir = tempfile::tempdir().unwrap();
    let out = interrupted_sweep(dir.path(), libc::SIGINT);
    assert_eq!(hidden_files(&out), Vec::<String>::new());
    rerun_matches_uninterrupted(dir.path(), &out);
}

#[test]
fn a_rerun_of_a_complete_dataset_runs_nothing_and_rewrites_nothing() {
    let dir = tempfile::tempdir().unwrap();
    reference(dir.path());
    let out = dir.path().join("reference");
    let mtimes = |d: &Path| -> Vec<_> {
        tree(d)
            .keys()
            .map(|p| std::fs::metadata(d.join(p)).unwrap().modified().unwrap())
            .collect()
    };
    let before = mtimes(&out);
    let r = bearing(&["sweep", s(&dir.path().join("plan.toml")), "--out", s(&out)]);
    ok(&r);
    assert_eq!(before, mtimes(&out));
    assert!(String::from_utf8_lossy(&r.stderr).contains("ran 0 runs"));
}

#[test]
fn a_float64_signal_is_bearing_simulate_s_output_bit_for_bit() {
    let dir = tempfile::tempdir().unwrap();
    let plan = write_plan(
        dir.path(),
        "duration = 0.02\noutputs = [\"sensor.ay\", \"outer.x\"]\ncase = \"IR2\"\n[set]\n\"slip.seed\" = 4\n\"sensor.noise_seed\" = 9\n\"sensor.noise_rms\" = 0.3\n\"shaft.speed\" = \"1500rpm\"\n",
    );
    let out = dir.path().join("d");
    ok(&bearing(&["sweep", s(&plan), "--out", s(&out), "--quiet"]));
    let csv = dir.path().join("sim.csv");
    ok(&bearing(&[
        "simulate",
        "--case",
        "IR2",
        "--duration",
        "0.02",
        "--set",
        "slip.seed=4",
        "--set",
        "sensor.noise_seed=9",
        "--set",
        "sensor.noise_rms=0.3",
        "--set",
        "shaft.speed=1500rpm",
        "--outputs",
        "sensor.ay,outer.x",
        "--quiet",
        "--out",
        s(&csv),
    ]));
    let text = std::fs::read_to_string(&csv).unwrap();
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').skip(1).map(|x| x.parse().unwrap()).collect())
        .collect();
    let bytes = std::fs::read(out.join("signals/run-000000.npy")).unwrap();
    let npy = npyz::NpyFile::new(&bytes[..]).unwrap();
    // x[k] at t = k/fs for k < n: simulate's rows 0..n (it also writes t = duration)
    assert_eq!(npy.shape(), &[1024, 2]);
    let x = npy.into_vec::<f64>().unwrap();
    assert_eq!(rows.len(), 1025);
    for k in 0..1024 {
        assert_eq!(x[2 * k], rows[k][0], "sensor.ay at sample {k}");
        assert_eq!(x[2 * k + 1], rows[k][1], "outer.x at sample {k}");
    }
}

#[test]
fn a_bad_plan_is_one_line_naming_the_field_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    for (text, field) in [
        (
            "duration = 0.01\n[vary]\n\"shaft.sped\" = [1]\n",
            "vary.\"shaft.sped\"",
        ),
        (
            "duration = 0.01\n[vary]\n\"load.y\" = [50, 1e9]\n",
            "vary.\"load.y\"",
        ),
        ("duration = 0.01\n[vary]\n\"load.y\" = []\n", "empty list"),
        ("duration = 0.01\nrepeat = 2\n", "repeat"),
        (
            "duration = 0.01\n[set]\n\"fault.width\" = 0.02\n",
            "set.\"fault.width\"",
        ),
    ] {
        let plan = write_plan(dir.path(), text);
        let out = dir.path().join("never");
        let r = bearing(&["sweep", s(&plan), "--out", s(&out)]);
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(2), "{text}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        assert!(err.contains(field), "{text}: {err}");
        assert!(!out.exists(), "nothing is written for a bad plan");
    }
}

#[test]
fn a_folder_of_another_plan_is_refused_and_an_incomplete_table_names_the_missing_runs() {
    let dir = tempfile::tempdir().unwrap();
    let plan = write_plan(dir.path(), "duration = 0.01\nrepeats = 5\n");
    let out = dir.path().join("d");
    ok(&bearing(&[
        "sweep",
        s(&plan),
        "--out",
        s(&out),
        "--runs",
        "0..2",
        "--quiet",
    ]));
    let r = bearing(&["sweep", s(&plan), "--out", s(&out), "--table-only"]);
    assert_eq!(r.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&r.stderr).contains("3 of 5 runs are not complete (2..5)"));
    let other = write_plan(dir.path(), "duration = 0.01\nrepeats = 6\n");
    let r = bearing(&["sweep", s(&other), "--out", s(&out)]);
    assert_eq!(r.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&r.stderr).contains("holds another plan"));
}

#[test]
fn the_example_plan_is_the_chapter_s_eight_cases_over_speeds_loads_and_noise() {
    let plan = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/sweep/chapter-cases.toml"
    );
    let r = bearing(&["sweep", plan, "--out", "unused", "--dry-run", "--json"]);
    ok(&r);
    let v: serde_json::Value = serde_json::from_slice(&r.stdout).unwrap();
    // 8 cases × 3 speeds × 2 loads × 4 noise levels × 2 repeats
    assert_eq!(v["runs"], 384);
    assert_eq!(
        v["classes"],
        serde_json::json!({"healthy": 48, "outer_race": 144, "inner_race": 144, "ball": 48})
    );
    assert!(!Path::new("unused").exists(), "a dry run writes nothing");
}

#[test]
fn the_plan_reference_in_docs_sweep_md_is_a_valid_plan() {
    let doc =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/sweep.md")).unwrap();
    let block = doc
        .split("```toml\n")
        .nth(1)
        .and_then(|b| b.split("```").next())
        .expect("a toml block");
    let dir = tempfile::tempdir().unwrap();
    let plan = write_plan(dir.path(), block);
    let r = bearing(&["sweep", s(&plan), "--out", "unused", "--dry-run", "--json"]);
    ok(&r);
    let v: serde_json::Value = serde_json::from_slice(&r.stdout).unwrap();
    // 4 cases × 3 speeds × 3 loads × 4 widths grid points, 1 draw, 2 repeats
    assert_eq!(v["runs"], 4 * 3 * 3 * 4 * 2);
}
