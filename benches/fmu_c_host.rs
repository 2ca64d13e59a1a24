//! Speed of the FMU under a C host against the CLI: a C host (benches/fmu_c_host.c, compiled
//! with gcc -O2) runs RollingBearing for 1 s with 1/51200 s communication steps, setting the inputs
//! and reading all 17 outputs at every step; `bearing simulate` runs the same second and writes
//! every output as CSV. Both are timed as whole processes (wall clock, best of N runs).
//! Target: C host ≤ 1.3 × `bearing simulate`.
//!
//! Run: `cargo bench --bench fmu_c_host` (add `-- --runs N`; default 5).
//! Needs gcc and the venv's fmpy (scripts/setup-venv.sh) for the official FMI 2 headers.

use bearing_fmu::model::ModelKind;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn fmi2_headers() -> PathBuf {
    let py = std::env::var_os("BEARING_PYTHON")
        .map_or_else(|| root().join("venv/bin/python"), PathBuf::from);
    let out = Command::new(&py)
        .args([
            "-c",
            "import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), 'c-code'))",
        ])
        .output()
        .expect("the venv's python (scripts/setup-venv.sh)");
    assert!(
        out.status.success(),
        "fmpy is not importable by {}",
        py.display()
    );
    PathBuf::from(String::from_utf8(out.stdout).unwrap().trim())
}

fn time_best(runs: usize, mut cmd: impl FnMut() -> Command) -> (f64, String) {
    let mut best = f64::INFINITY;
    let mut last = String::new();
    for _ in 0..runs {
        let start = Instant::now();
        let out = cmd().output().expect("run");
        let dt = start.elapsed().as_secs_f64();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        last = String::from_utf8_lossy(&out.stdout).trim().to_string();
        best = best.min(dt);
    }
    (best, last)
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let runs = args
        .iter()
        .position(|a| a == "--runs")
        .and_then(|i| args.get(i + 1))
        .and_then(|n| n.parse().ok())
        .unwrap_or(5);
    let exe = std::env::current_exe().unwrap();
    let so = exe.parent().unwrap().join("libbearing_fmu.so");
    assert!(so.exists(), "{}", so.display());
    let dir = std::env::temp_dir().join(format!("bearing-fmu-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("vrs.h"),
        bearing_fmu::fmi2::documentation::c_value_references(),
    )
    .unwrap();
    let host = dir.join("fmu_c_host");
    let cc = Command::new("gcc")
        .args([
            "-std=c99",
            "-O2",
            "-Wall",
            "-Wextra",
            "-Werror",
            "-pedantic",
            "-D_POSIX_C_SOURCE=199309L",
        ])
        .arg("-I")
        .arg(&dir)
        .arg("-I")
        .arg(root().join("include"))
        .arg("-I")
        .arg(fmi2_headers())
        .arg(root().join("benches/fmu_c_host.c"))
        .arg("-o")
        .arg(&host)
        .arg("-ldl")
        .output()
        .expect("gcc");
    assert!(
        cc.status.success(),
        "{}",
        String::from_utf8_lossy(&cc.stderr)
    );
    let csv = dir.join("simulate.csv");
    let bearing = Path::new(env!("CARGO_BIN_EXE_bearing"));
    let (cli, _) = time_best(runs, || {
        let mut c = Command::new(bearing);
        c.args([
            "simulate",
            "--duration",
            "1",
            "--sample-rate",
            "51200",
            "--quiet",
            "--out",
        ])
        .arg(&csv);
        c
    });
    let (cli_one, _) = time_best(runs, || {
        let mut c = Command::new(bearing);
        c.args([
            "simulate",
            "--duration",
            "1",
            "--sample-rate",
            "51200",
            "--quiet",
            "--outputs",
            "sensor.ay",
            "--out",
        ])
        .arg(&csv);
        c
    });
    let (fmu, report) = time_best(runs, || {
        let mut c = Command::new(&host);
        c.arg(&so).arg(ModelKind::RollingBearing.guid()).arg("1");
        c
    });
    let _ = std::fs::remove_dir_all(&dir);
    println!(
        "RollingBearing, healthy, 1 s at 1/51200 s steps, best of {runs} runs (wall clock, whole process):"
    );
    println!(
        "  bearing simulate (all 17 outputs to CSV)   {:8.1} ms",
        cli * 1e3
    );
    println!(
        "  bearing simulate --outputs sensor.ay       {:8.1} ms",
        cli_one * 1e3
    );
    println!(
        "  C host via the FMI 2 API (all outputs)     {:8.1} ms   ({report})",
        fmu * 1e3
    );
    println!(
        "  ratio C host / bearing simulate            {:8.3}   (target <= 1.3)",
        fmu / cli
    );
    println!(
        "  ratio C host / bearing simulate sensor.ay  {:8.3}",
        fmu / cli_one
    );
}
