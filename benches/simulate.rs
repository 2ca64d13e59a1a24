//! Speed of the physics core: simulated seconds per CPU second for the chapter's cases at the
//! default tolerance, RHS evaluations per simulated second, and the cost of one right-hand side
//! (the floor: ≥ 6 evaluations per 1/51200 s step), all measured in the same run. The host
//! records the sensor at every communication point (the outputs group `MOTION`: what an FMU
//! host reading `sensor.ay` makes the FMU compute); `OR3-all` reads every output; `OR3-elem` is
//! BearingElement driven by a rotor host (a whirling journal, new inputs at every step), and
//! `OR3-elem-keep` the same with `solver.keep_angles` on.
//!
//! Baseline in the same run: the independent SciPy implementation of the same model
//! (tests/python/reference_model.py, DOP853) at the same default tolerances, timed as a child
//! process's CPU over 0.1 s of OR3 and scaled to one second (needs ./venv or $BEARING_PYTHON).
//!
//! Run: `cargo bench --bench simulate` (add `-- --quick` for one repetition without the clock
//! measurement, e.g. under callgrind: `valgrind --tool=callgrind target/release/deps/simulate-* --quick OR3`).

use bearing_fmu::model::cases;
use bearing_fmu::model::{Inputs, ModelKind, OutputGroups, Outputs, Params, Simulation};

fn cpu_seconds() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime writes into the timespec we own.
    unsafe { libc::clock_gettime(libc::CLOCK_PROCESS_CPUTIME_ID, &mut ts) };
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}

/// Iterations per CPU second of a loop whose every iteration waits one cycle for the last
/// (a dependent integer add): the clock rate this process actually gets. On a shared virtual
/// machine it varies by 1.5× within minutes, so CPU times are reported with it, measured
/// around each case, and `M cycles` = CPU time × this rate compares across runs.
#[cfg(target_arch = "x86_64")]
fn reference_clock_hz() -> Option<f64> {
    const ITERATIONS: u64 = 200_000_000;
    let start = cpu_seconds();
    let mut x = 0u64;
    for _ in 0..ITERATIONS {
        // SAFETY: one register add, no memory access.
        unsafe { std::arch::asm!("add {0}, 1", inout(reg) x, options(nomem, nostack)) };
    }
    std::hint::black_box(x);
    Some(ITERATIONS as f64 / (cpu_seconds() - start))
}

#[cfg(not(target_arch = "x86_64"))]
fn reference_clock_hz() -> Option<f64> {
    None
}

fn params(case: &str) -> Params {
    let mut p = Params::default();
    cases::case(case).unwrap().apply(&mut p);
    p
}

/// One simulated second at 51.2 kHz communication, the outputs of `groups` computed at every
/// step as a host reading them would (the FMU computes only the groups a host reads).
fn run_once(p: &Params, groups: OutputGroups) -> (f64, u64, u64, u64) {
    let inputs = Inputs::default();
    let start = cpu_seconds();
    let mut sim = Simulation::new(ModelKind::RollingBearing, p, &inputs, 0.0, None).unwrap();
    let h = 1.0 / 51200.0;
    let mut acc = 0.0;
    let mut out = Outputs::default();
    for _ in 0..51200 {
        sim.do_step(&inputs, h).unwrap();
        sim.update_outputs(&inputs, groups, &mut out);
        acc += out.sensor_ay + out.contact_fy;
    }
    let cpu = cpu_seconds() - start;
    std::hint::black_box(acc);
    let s = sim.solver_stats();
    (cpu, s.rhs_evaluations, s.accepted_steps, s.rejected_steps)
}

/// BearingElement under a rotor host: at each of the 51 200 steps the host sets the journal on
/// its orbit (1.5 µm into the load zone, 0.2 µm of 25 Hz whirl, the velocity its derivative),
/// steps, and reads the sensor, the journal force and the step's mean journal force.
fn run_element_once(p: &Params) -> (f64, u64, u64, u64) {
    let h = 1.0 / 51200.0;
    let w = std::f64::consts::TAU * 25.0;
    let orbit = |t: f64| Inputs {
        journal_x_m: 0.2e-6 * (w * t).cos(),
        journal_y_m: 1.5e-6 + 0.2e-6 * (w * t).sin(),
        journal_vx_m_s: -0.2e-6 * w * (w * t).sin(),
        journal_vy_m_s: 0.2e-6 * w * (w * t).cos(),
        ..Inputs::default()
    };
    let groups = OutputGroups::MOTION
        .union(OutputGroups::CONTACT)
        .union(OutputGroups::STEP);
    let start = cpu_seconds();
    let mut sim = Simulation::new(ModelKind::BearingElement, p, &orbit(0.0), 0.0, None).unwrap();
    let mut acc = 0.0;
    let mut out = Outputs::default();
    for k in 0..51200 {
        let inputs = orbit(k as f64 * h);
        sim.do_step(&inputs, h).unwrap();
        sim.update_outputs(&inputs, groups, &mut out);
        acc += out.sensor_ay + out.journal_fy + out.journal_fy_mean;
    }
    let cpu = cpu_seconds() - start;
    std::hint::black_box(acc);
    let s = sim.solver_stats();
    (cpu, s.rhs_evaluations, s.accepted_steps, s.rejected_steps)
}

/// CPU seconds per simulated second of the SciPy reference model, if Python is available.
fn scipy_baseline() -> Option<f64> {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let python = std::env::var_os("BEARING_PYTHON")
        .map_or_else(|| root.join("venv/bin/python"), std::path::PathBuf::from);
    let out = std::env::temp_dir().join(format!("bearing-bench-ref-{}.csv", std::process::id()));
    let duration = 0.1;
    let before = children_cpu_seconds();
    let status = std::process::Command::new(python)
        .arg(root.join("tests/python/reference_model.py"))
        .args([
            "--case",
            "OR3",
            "--duration",
            &duration.to_string(),
            "--rtol",
            "5e-7",
            "--atol-pos",
            "5e-13",
            "--atol-vel",
            "5e-9",
            "--out",
        ])
        .arg(&out)
        .status()
        .ok()?;
    let _ = std::fs::remove_file(&out);
    status
        .success()
        .then(|| (children_cpu_seconds() - before) / duration)
}

fn children_cpu_seconds() -> f64 {
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    // SAFETY: getrusage fills the struct we own.
    unsafe { libc::getrusage(libc::RUSAGE_CHILDREN, &mut usage) };
    let t = |tv: libc::timeval| tv.tv_sec as f64 + tv.tv_usec as f64 * 1e-6;
    t(usage.ru_utime) + t(usage.ru_stime)
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let reps = if quick { 1 } else { 7 };
    let mut or3_best = f64::NAN;
    println!(
        "bearing-fmu simulate benchmark: 1 s simulated, 51.2 kHz communication, default tolerance, best of {reps}"
    );
    println!(
        "{:<8} {:>10} {:>12} {:>12} {:>10} {:>10} {:>10} {:>9} {:>9}",
        "case",
        "ms CPU",
        "x real time",
        "RHS evals",
        "accepted",
        "rejected",
        "ns/eval",
        "ref GHz",
        "M cycles"
    );
    let only: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with("--"))
        .collect();
    // The sensor recorded, as the target asks; OR3 again with every output read.
    let runs = [
        ("healthy", "healthy", OutputGroups::MOTION),
        ("OR3", "OR3", OutputGroups::MOTION),
        ("IR3", "IR3", OutputGroups::MOTION),
        ("BALL", "BALL", OutputGroups::MOTION),
        ("OR3-all", "OR3", OutputGroups::ALL),
        // BearingElement on a whirling journal (`run_element_once`); the groups are its own
        ("OR3-elem", "OR3", OutputGroups::NONE),
        // the same with `solver.keep_angles` = 1: no re-referencing at each journal input
        ("OR3-elem-keep", "OR3", OutputGroups::NONE),
    ];
    for (label, case, groups) in runs {
        if !only.is_empty() && !only.iter().any(|o| o == label) {
            continue;
        }
        let mut p = params(case);
        p.keep_angles = i32::from(label == "OR3-elem-keep");
        let mut best = f64::INFINITY;
        let mut stats = (0, 0, 0);
        // Not with --quick: one repetition is for profilers (callgrind would count the loop).
        let clock_before = if quick { None } else { reference_clock_hz() };
        for _ in 0..reps {
            let (cpu, e, a, r) = if label.starts_with("OR3-elem") {
                run_element_once(&p)
            } else {
                run_once(&p, groups)
            };
            best = best.min(cpu);
            stats = (e, a, r);
        }
        let clock = clock_before
            .and_then(|a| reference_clock_hz().map(|b| (a, b)))
            .map(|(a, b)| 0.5 * (a + b));
        println!(
            "{label:<8} {:>10.2} {:>12.0} {:>12} {:>10} {:>10} {:>10.1} {:>9} {:>9}",
            best * 1e3,
            1.0 / best,
            stats.0,
            stats.1,
            stats.2,
            best * 1e9 / stats.0 as f64,
            clock.map_or("-".into(), |c| format!("{:.2}", c * 1e-9)),
            clock.map_or("-".into(), |c| format!("{:.1}", best * c * 1e-6)),
        );
        if label == "OR3" {
            or3_best = best;
        }
    }
    if or3_best.is_finite() {
        match scipy_baseline() {
            Some(base) => println!(
                "baseline: SciPy reference model (DOP853, same tolerances), OR3: {:.0} ms CPU per simulated second; bearing-fmu is {:.0}x faster",
                base * 1e3,
                base / or3_best
            ),
            None => {
                println!("baseline: SciPy reference model not run (no ./venv or $BEARING_PYTHON)")
            }
        }
    }
}
