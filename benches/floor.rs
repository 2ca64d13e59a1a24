//! The step-cap floor (docs/model.md §7, issue 29): right-hand-side evaluations per simulated
//! second and the error against the tight reference, for the chapter's cases under each
//! integration scheme. The counts are deterministic work measures: they do not depend on the
//! machine's load; the CPU time per simulated second (best of three runs) does.
//!
//! Run: `cargo bench --bench floor` (add `-- --duration S`, default 0.5).
//! Per case and configuration it prints evaluations per simulated second, accepted and
//! rejected steps, the relative RMS error of `sensor.ay` against an rtol-1e-10 run of the
//! default scheme (after the 50 ms start, as tests/suite/dynamics.rs judges it), the RMS and
//! the CPU time. `-- --exponential` runs only the default and `solver.method = exponential`.

use bearing_fmu::model::cases;
use bearing_fmu::model::{Inputs, ModelKind, Params, Simulation};

const FS: f64 = 51200.0;

fn params(case: &str) -> Params {
    let mut p = Params::default();
    cases::case(case).unwrap().apply(&mut p);
    p
}

/// The process's CPU time (s).
fn cpu_s() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: clock_gettime writes into the struct we own.
    unsafe { libc::clock_gettime(libc::CLOCK_PROCESS_CPUTIME_ID, &mut ts) };
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}

/// `sensor.ay` at FS over `duration_s`, and the solver's counts.
fn run(p: &Params, duration_s: f64) -> (Vec<f64>, bearing_fmu::solver::SolverStats) {
    let inputs = Inputs::default();
    let mut sim = Simulation::new(ModelKind::RollingBearing, p, &inputs, 0.0, None).unwrap();
    let n = (duration_s * FS).round() as usize;
    let mut out = Vec::with_capacity(n + 1);
    out.push(sim.outputs(&inputs).sensor_ay);
    for _ in 0..n {
        sim.do_step(&inputs, 1.0 / FS).unwrap();
        out.push(sim.outputs(&inputs).sensor_ay);
    }
    (out, sim.solver_stats())
}

fn rms(x: &[f64]) -> f64 {
    (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let duration = args
        .iter()
        .position(|a| a == "--duration")
        .and_then(|i| args.get(i + 1))
        .map_or(0.5, |s| s.parse().expect("--duration S"));
    let exponential_only = args.iter().any(|a| a == "--exponential");
    let configs: Vec<(String, f64, f64, i32)> = {
        let mut c = vec![(
            "default (dopri5, cap 1/51200)".to_string(),
            5e-7,
            1.0 / 51200.0,
            1,
        )];
        // solver.method = exponential (ETDRK4, the step cap does not apply)
        for rtol in [5e-7, 3e-7, 1e-7] {
            c.push((format!("exponential rtol {rtol:e}"), rtol, 1.0 / 51200.0, 2));
        }
        if exponential_only {
            c
        } else {
            c.extend(dopri5_variants());
            c
        }
    };
    println!(
        "{:<8} {:<34} {:>12} {:>9} {:>8} {:>10} {:>10} {:>12}",
        "case", "scheme", "RHS/sim s", "accepted", "rejected", "rel err", "RMS", "CPU ms/sim s"
    );
    for case in ["healthy", "OR3", "IR3", "BALL"] {
        report_case(case, &configs, duration, |_| {});
    }
    if exponential_only {
        return;
    }
    // What the rest of the model asks of the step when the resonator does not: its stiffness
    // 100x lower (1.5 kHz), its damping 10x (the same 5 % of critical), no cap. An estimate of
    // the work left for a scheme that integrates the resonator's linear mode exactly.
    println!(
        "resonator softened to 1.5 kHz (k_r / 100, c_r / 10), error against its own reference:"
    );
    let soft: Vec<(String, f64, f64, i32)> =
        vec![("dopri5 rtol 5e-7 cap none".into(), 5e-7, 1.0, 1)];
    for case in ["healthy", "OR3", "IR3", "BALL"] {
        report_case(case, &soft, duration, |p| {
            p.resonator.stiffness_n_per_m /= 100.0;
            p.resonator.damping_ns_per_m /= 10.0;
        });
    }
}

/// Dormand–Prince with other tolerances and caps (docs/model.md §7's table).
fn dopri5_variants() -> Vec<(String, f64, f64, i32)> {
    let mut c = vec![];
    for (rtol, cap) in [
        (5e-7, 1.0),
        (1e-7, 1.0),
        (5e-9, 1.0),
        (5e-7, 1.0 / 46080.0),
        (5e-7, 1.0 / 40960.0),
        (3e-7, 1.0 / 46080.0),
        (3e-7, 1.0 / 40960.0),
        (2e-7, 1.0 / 40960.0),
    ] {
        let cap_name = if cap >= 1.0 {
            "none".to_string()
        } else {
            format!("1/{:.0}", 1.0 / cap)
        };
        c.push((format!("dopri5 rtol {rtol:e} cap {cap_name}"), rtol, cap, 1));
    }
    c
}

fn report_case(
    case: &str,
    configs: &[(String, f64, f64, i32)],
    duration: f64,
    model: fn(&mut Params),
) {
    let skip = (0.05 * FS) as usize;
    {
        let mut tight = params(case);
        model(&mut tight);
        tight.rel_tol = 1e-10;
        let (reference, _) = run(&tight, duration);
        let ref_rms = rms(&reference[skip..]);
        for (name, rtol, cap, method) in configs {
            let mut p = params(case);
            model(&mut p);
            (p.rel_tol, p.max_step_s, p.solver_method) = (*rtol, *cap, *method);
            // CPU per simulated second: the best of three runs (the counts are the same)
            let mut cpu = f64::INFINITY;
            let mut result = None;
            for _ in 0..3 {
                let t0 = cpu_s();
                result = Some(run(&p, duration));
                cpu = cpu.min(cpu_s() - t0);
            }
            let (signal, stats) = result.expect("three runs");
            let diff: Vec<f64> = signal[skip..]
                .iter()
                .zip(&reference[skip..])
                .map(|(a, b)| a - b)
                .collect();
            println!(
                "{:<8} {:<34} {:>12.4e} {:>9} {:>8} {:>10.2e} {:>10.3e} {:>12.2}",
                case,
                name,
                stats.rhs_evaluations as f64 / duration,
                stats.accepted_steps,
                stats.rejected_steps,
                rms(&diff) / ref_rms,
                rms(&signal[skip..]),
                1e3 * cpu / duration
            );
        }
        println!(
            "{:<8} {:<34} {:>12} {:>9} {:>8} {:>10} {:>10.3e}",
            case, "reference rtol 1e-10", "", "", "", "", ref_rms
        );
    }
}
