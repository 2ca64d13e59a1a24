//! Throughput of `bearing sweep`, side by side with the shell loop it replaces: N runs of the
//! OR3 case (1 s at 51.2 kHz, sensor.ay, each with its own seeds) made
//! - as N `bearing simulate` processes one after another (CSV, one process per run);
//! - as one `bearing sweep` with --jobs 1 (float64 .npy, a row per run, the table);
//! - as one `bearing sweep` with --jobs 2.
//!
//! The three are alternated, best of R rounds each (the machine is shared: see BENCHMARKS.md).
//! Printed: wall and CPU time, simulated seconds per wall second, the per-run cost of each, the
//! sweep's overhead per run over a plain `bearing simulate` (wall, jobs 1), and the 1 → 2 jobs
//! scaling.
//!
//! Run: `cargo build --release && cargo bench --bench sweep` (add `-- --runs N --rounds R`;
//! defaults 24 and 3).

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

/// CPU time (user + system) of all waited-for children so far, in seconds.
fn children_cpu() -> f64 {
    // SAFETY: getrusage writes into the zeroed struct we own.
    let mut ru: libc::rusage = unsafe { std::mem::zeroed() };
    // SAFETY: as above; RUSAGE_CHILDREN is a valid `who`.
    unsafe { libc::getrusage(libc::RUSAGE_CHILDREN, &mut ru) };
    let t = |tv: libc::timeval| tv.tv_sec as f64 + tv.tv_usec as f64 * 1e-6;
    t(ru.ru_utime) + t(ru.ru_stime)
}

fn run(cmd: &mut Command) {
    let out = cmd.output().expect("run bearing");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// (wall, cpu) seconds of `work`.
fn timed(work: impl FnOnce()) -> (f64, f64) {
    let (c0, start) = (children_cpu(), Instant::now());
    work();
    (start.elapsed().as_secs_f64(), children_cpu() - c0)
}

fn arg(args: &[String], name: &str, default: usize) -> usize {
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1))
        .and_then(|n| n.parse().ok())
        .unwrap_or(default)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n = arg(&args, "--runs", 24);
    let rounds = arg(&args, "--rounds", 3);
    // target/release/deps/sweep-HASH → target/release/bearing
    let exe = std::env::current_exe().unwrap();
    let bearing = exe.parent().unwrap().parent().unwrap().join("bearing");
    assert!(
        bearing.exists(),
        "{} is missing: cargo build --release first",
        bearing.display()
    );
    let dir = std::env::temp_dir().join(format!("bearing-sweep-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let plan = dir.join("plan.toml");
    std::fs::write(
        &plan,
        format!(
            "duration = 1.0\noutputs = [\"sensor.ay\"]\ncase = \"OR3\"\nrepeats = {n}\n[set]\n\"sensor.noise_rms\" = 0.5\n"
        ),
    )
    .unwrap();
    let fresh = |name: &str| -> PathBuf {
        let d = dir.join(name);
        let _ = std::fs::remove_dir_all(&d);
        d
    };
    let plain = |out: &Path| {
        std::fs::create_dir_all(out).unwrap();
        for i in 0..n {
            run(Command::new(&bearing).args([
                "simulate",
                "--case",
                "OR3",
                "--set",
                "sensor.noise_rms=0.5",
                "--set",
                &format!("slip.seed={i}"),
                "--set",
                &format!("sensor.noise_seed={i}"),
                "--outputs",
                "sensor.ay",
                "--quiet",
                "--out",
                out.join(format!("run-{i}.csv")).to_str().unwrap(),
            ]));
        }
    };
    let sweep = |out: &Path, jobs: &str| {
        run(Command::new(&bearing).args([
            "sweep",
            plan.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--jobs",
            jobs,
            "--quiet",
        ]))
    };
    let mut best = [(f64::INFINITY, f64::INFINITY); 3];
    for _ in 0..rounds {
        let r = [
            timed(|| plain(&fresh("plain"))),
            timed(|| sweep(&fresh("jobs1"), "1")),
            timed(|| sweep(&fresh("jobs2"), "2")),
        ];
        for (b, x) in best.iter_mut().zip(r) {
            b.0 = b.0.min(x.0);
            b.1 = b.1.min(x.1);
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    let cores = std::thread::available_parallelism().map_or(1, |c| c.get());
    println!(
        "{n} runs of OR3, 1 s at 51.2 kHz (sensor.ay), best of {rounds} rounds, {cores} cores:"
    );
    println!("| how | wall s | CPU s | simulated s / wall s | wall ms per run |");
    println!("|---|---|---|---|---|");
    for (name, (wall, cpu)) in [
        "`bearing simulate` × N, one process a run (CSV)",
        "`bearing sweep --jobs 1` (.npy + rows + table)",
        "`bearing sweep --jobs 2`",
    ]
    .iter()
    .zip(best)
    {
        println!(
            "| {name} | {wall:.3} | {cpu:.3} | {:.1} | {:.1} |",
            n as f64 / wall,
            1e3 * wall / n as f64
        );
    }
    let [(p, _), (j1, _), (j2, _)] = best;
    println!(
        "sweep overhead per run over bearing simulate (jobs 1, wall): {:+.2} ms ({:+.1} %)",
        1e3 * (j1 - p) / n as f64,
        100.0 * (j1 / p - 1.0)
    );
    println!("scaling 1 -> 2 jobs: {:.2}x", j1 / j2);
}
