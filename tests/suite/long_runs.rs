//! Long runs without simulating them, for every case (healthy, outer race, inner race, ball),
//! slip on and off, both models: hour ten of a run from t = 0 (the model's clock at 36000 s),
//! 1e6 s into a run, and a run started at t = 1e6 s (an FMU may be started at any start time)
//! must give the signal of a run's first quarter second. Each run starts at rest in the same
//! static equilibrium with all angles zero at its start time, so the only difference a later
//! time makes is the coarser grid of double-precision time (ulp(1e6 s) = 1.2e-10 s): the
//! statistics of sensor.ay must agree closely, and the defect line must be there.
//!
//! Before time and angle arithmetic was made exact at any t, a faulted model failed every step
//! from t ≈ 4096 s ("more than … events in one step": an edge stepped past by an angle below
//! one ulp of time), a healthy one with slip from t ≈ 2.6e5 s.

use crate::fmu_host;

use bearing_fmu::fmi2::types::fmi2Status;
use bearing_fmu::model::cases;
use bearing_fmu::model::simulation::MAX_RUN_S;
use bearing_fmu::model::{Inputs, ModelKind, Params, Simulation, StepError};
use std::f64::consts::TAU;

const FS: f64 = 51200.0;
/// 0.25 s: 30 outer-race impacts (BPFO ≈ 119 Hz), 45 inner-race (BPFI ≈ 181 Hz), 29 of the
/// ball (2·BSF ≈ 116 Hz), 2.5 cage turns (30 slip redraws).
const SAMPLES: u64 = 12800;

/// (start time, the time the model's clock counts from): hour ten of a run from t = 0, 1e6 s
/// into a run, and a run that starts at t = 1e6 s.
const LATE_STARTS: [(f64, f64); 3] = [(36000.0, 0.0), (1e6, 0.0), (1e6, 1e6)];

#[derive(Debug, Clone, Copy)]
struct Run {
    kind: ModelKind,
    case: &'static str,
    slip: bool,
}

fn every_run() -> Vec<Run> {
    let mut runs = Vec::new();
    for kind in ModelKind::ALL {
        for case in ["healthy", "OR3", "IR3", "BALL"] {
            for slip in [false, true] {
                runs.push(Run { kind, case, slip });
            }
        }
    }
    runs
}

fn params(run: Run) -> Params {
    let mut p = Params::default();
    cases::case(run.case).unwrap().apply(&mut p);
    if !run.slip {
        p.slip_amplitude_rad = 0.0;
    }
    p
}

fn inputs(kind: ModelKind) -> Inputs {
    match kind {
        ModelKind::RollingBearing => Inputs::default(),
        // The journal pressed 3 µm into the bearing loads it (the housing settles in equilibrium).
        ModelKind::BearingElement => Inputs {
            journal_y_m: 3e-6,
            ..Inputs::default()
        },
    }
}

/// sensor.ay at the communication points start + k/FS, k = 1..=SAMPLES, stepping on the grid
/// an FMI host uses.
fn sensor_ay(run: Run, (start, epoch): (f64, f64)) -> Result<Vec<f64>, String> {
    let u = inputs(run.kind);
    let mut sim = Simulation::with_epoch(run.kind, &params(run), &u, start, epoch, None)
        .map_err(String::from)?;
    (1..=SAMPLES)
        .map(|k| {
            let t_next = start + k as f64 / FS;
            sim.do_step(&u, t_next - sim.time())
                .map_err(|e| format!("step to {t_next} failed: {e}"))?;
            Ok(sim.outputs(&u).sensor_ay)
        })
        .collect()
}

fn rms(x: &[f64]) -> f64 {
    (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
}

fn kurtosis(x: &[f64]) -> f64 {
    let n = x.len() as f64;
    let mean = x.iter().sum::<f64>() / n;
    let m2 = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n;
    let m4 = x.iter().map(|v| (v - mean).powi(4)).sum::<f64>() / n;
    m4 / (m2 * m2)
}

/// Amplitude of the squared signal (a crude envelope) at `f` Hz: a single DFT bin.
fn envelope_line(x: &[f64], f: f64) -> f64 {
    let e: Vec<f64> = x.iter().map(|v| v * v).collect();
    let mean = e.iter().sum::<f64>() / e.len() as f64;
    let (mut re, mut im) = (0.0, 0.0);
    for (k, v) in e.iter().enumerate() {
        let phase = TAU * f * k as f64 / FS;
        re += (v - mean) * phase.cos();
        im += (v - mean) * phase.sin();
    }
    2.0 * re.hypot(im) / e.len() as f64
}

/// The defect frequency the envelope shows for the case (Hz), with its off-line reference.
fn defect_hz(run: Run) -> Option<f64> {
    let u = inputs(run.kind);
    let sim = Simulation::new(run.kind, &params(run), &u, 0.0, None).unwrap();
    let f = sim.geometry().defect_frequencies(u.shaft_speed_rad_s / TAU);
    match run.case {
        "OR3" => Some(f.bpfo),
        "IR3" => Some(f.bpfi),
        // The ball's line 2·BSF comes with ±FTF sidebands (the spall passes the load zone
        // once per cage turn) that sit on the reference bins at 0.9 and 1.1 times it: its
        // second harmonic's sidebands do not.
        "BALL" => Some(4.0 * f.bsf),
        _ => None,
    }
}

struct Stats {
    rms: f64,
    kurtosis: f64,
    /// Envelope amplitude at the defect frequency over the mean of that at 0.9 and 1.1 times it.
    line_ratio: Option<f64>,
}

fn stats(run: Run, x: &[f64]) -> Stats {
    let line_ratio = defect_hz(run).map(|f| {
        envelope_line(x, f) / (0.5 * (envelope_line(x, 0.9 * f) + envelope_line(x, 1.1 * f)))
    });
    Stats {
        rms: rms(x),
        kurtosis: kurtosis(x),
        line_ratio,
    }
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs())
}

#[test]
fn every_case_started_at_hour_ten_or_at_1e6_s_gives_the_signal_of_t_0() {
    let mut failures = Vec::new();
    for run in every_run() {
        let reference = sensor_ay(run, (0.0, 0.0)).unwrap();
        let s0 = stats(run, &reference);
        assert!(s0.rms > 0.0, "{run:?}: no signal at t = 0");
        if let Some(r) = s0.line_ratio
            && r < 3.0
        {
            failures.push(format!("{run:?}: no defect line at t = 0 (ratio {r})"));
        }
        for start in LATE_STARTS {
            let late = match sensor_ay(run, start) {
                Ok(x) => x,
                Err(e) => {
                    failures.push(format!("{run:?} at {start:?}: {e}"));
                    continue;
                }
            };
            let s = stats(run, &late);
            // The same run on a time grid coarser by up to ulp(1e6 s) = 1.2e-10 s: edge, redraw
            // and step times move by that much, which changes the statistics by ~1e-6 of
            // themselves (measured: ≤ 3e-6). 1e-4 leaves room for the integrator to take other
            // steps, and none for a lost or doubled impact (one of 30 is 3 %).
            let ok = close(s.rms, s0.rms, 1e-4)
                && close(s.kurtosis, s0.kurtosis, 1e-4)
                && match (s.line_ratio, s0.line_ratio) {
                    (Some(a), Some(b)) => close(a, b, 1e-4),
                    _ => true,
                };
            if !ok {
                failures.push(format!(
                    "{run:?} at {start:?}: rms {} vs {}, kurtosis {} vs {}, line {:?} vs {:?}",
                    s.rms, s0.rms, s.kurtosis, s0.kurtosis, s.line_ratio, s0.line_ratio
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

/// sensor.ay of the FMU started at `start` by fmi2SetupExperiment, stepped as an FMI host does.
fn fmu_sensor_ay(api: &fmu_host::Api, run: Run, start: f64) -> Vec<f64> {
    let h = fmu_host::Host::new(api, run.kind, "late");
    let case = cases::case(run.case).unwrap();
    let ok = fmi2Status::fmi2OK;
    assert_eq!(
        h.set_integer(&["fault.location"], &[case.fault_location]),
        ok
    );
    let names = ["fault.width", "fault.depth", "slip.amplitude"];
    let slip = params(run).slip_amplitude_rad;
    assert_eq!(h.set_real(&names, &[case.width_m, case.depth_m, slip]), ok);
    if run.kind == ModelKind::BearingElement {
        assert_eq!(
            h.set_real(&["journal.y"], &[inputs(run.kind).journal_y_m]),
            ok
        );
    }
    h.initialize_at(start, None);
    (0..SAMPLES)
        .map(|k| {
            let t = start + k as f64 / FS;
            let st = h.step(t, start + (k + 1) as f64 / FS - t);
            assert_eq!(st, ok, "{run:?} from {start}: {}", h.last_message());
            h.get_real(&["sensor.ay"])[0]
        })
        .collect()
}

#[test]
fn every_case_of_an_fmu_started_at_hour_ten_or_at_1e6_s_gives_the_signal_of_t_0() {
    let api = fmu_host::Api::load(&fmu_host::cdylib_path());
    let mut failures = Vec::new();
    for run in every_run() {
        let s0 = stats(run, &sensor_ay(run, (0.0, 0.0)).unwrap());
        for start in [36000.0, 1e6] {
            let s = stats(run, &fmu_sensor_ay(&api, run, start));
            // As for the core above: the same run on a coarser grid of the host's time.
            let ok = close(s.rms, s0.rms, 1e-4)
                && close(s.kurtosis, s0.kurtosis, 1e-4)
                && match (s.line_ratio, s0.line_ratio) {
                    (Some(a), Some(b)) => close(a, b, 1e-4),
                    _ => true,
                };
            if !ok {
                failures.push(format!(
                    "{run:?} from {start}: rms {} vs {}, kurtosis {} vs {}",
                    s.rms, s0.rms, s.kurtosis, s0.kurtosis
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
fn a_step_beyond_the_longest_run_is_refused_naming_the_limit() {
    // Past MAX_RUN_S after its start the model's clock is too coarse to keep the signal: the
    // step is refused (the simulation is unchanged), not run into garbage. Any start time is
    // fine: the limit counts from it.
    let run = Run {
        kind: ModelKind::RollingBearing,
        case: "OR3",
        slip: true,
    };
    let u = inputs(run.kind);
    let start = 1e9;
    let mut sim =
        Simulation::with_epoch(run.kind, &params(run), &u, start, start - MAX_RUN_S, None).unwrap();
    match sim.do_step(&u, 0.01) {
        Err(StepError::Rejected(e)) => assert!(e.contains("longest run"), "{e}"),
        other => panic!("expected the step to be refused, got {other:?}"),
    }
    assert_eq!(sim.time(), start);
    let mut fresh = Simulation::new(run.kind, &params(run), &u, start, None).unwrap();
    fresh.do_step(&u, 1.0 / FS).unwrap();
    assert!(fresh.outputs(&u).sensor_ay.is_finite());
}

/// sensor.ay over `n` communication points from t = 1 s (past the start from rest) and over
/// the last `n` of a run of `hours` from t = 0, with one-second communication steps between.
fn early_and_late(run: Run, hours: f64, n: u64) -> (Vec<f64>, Vec<f64>) {
    let u = inputs(run.kind);
    let mut sim = Simulation::new(run.kind, &params(run), &u, 0.0, None).unwrap();
    let sample = |sim: &mut Simulation, from: f64| -> Vec<f64> {
        (1..=n)
            .map(|k| {
                let t_next = from + k as f64 / FS;
                sim.do_step(&u, t_next - sim.time()).unwrap();
                sim.outputs(&u).sensor_ay
            })
            .collect()
    };
    let run_to = |sim: &mut Simulation, until: f64| {
        let mut t = sim.time();
        while t < until {
            let next = (t.floor() + 1.0).min(until);
            sim.do_step(&u, next - t)
                .unwrap_or_else(|e| panic!("{run:?} at t = {t}: {e}"));
            t = sim.time();
        }
    };
    run_to(&mut sim, 1.0);
    let early = sample(&mut sim, 1.0);
    let last_start = hours * 3600.0 - n as f64 / FS;
    run_to(&mut sim, last_start);
    (early, sample(&mut sim, last_start))
}

#[test]
#[ignore = "simulates ten hours per case: about 12 minutes each (cargo test --release --test suite -- --ignored long_runs::)"]
fn ten_hours_from_t_0_end_with_the_signal_they_began_with() {
    let which = std::env::var("LONG_RUN_CASES").unwrap_or_else(|_| "all".to_string());
    for run in every_run() {
        let name = format!("{:?}/{}/{}", run.kind, run.case, run.slip);
        if which != "all" && !which.split(',').any(|w| w == name) {
            continue;
        }
        let started = std::time::Instant::now();
        let hours = std::env::var("LONG_RUN_HOURS").map_or(10.0, |h| h.parse().unwrap());
        // Four seconds: the ball spall's impacts depend on where its spin puts it as it passes
        // the load zone, a pattern a quarter second does not average out (its RMS differs by
        // 20 % between two quarter seconds).
        let (first, last) = early_and_late(run, hours, 4 * 51200);
        let (a, b) = (stats(run, &first), stats(run, &last));
        eprintln!(
            "{name}: {:.0} s; rms {:e} -> {:e}, kurtosis {} -> {}, line {:?} -> {:?}",
            started.elapsed().as_secs_f64(),
            a.rms,
            b.rms,
            a.kurtosis,
            b.kurtosis,
            a.line_ratio,
            b.line_ratio
        );
        // The angles at hour ten are not those at t = 1 s (the balls sit elsewhere relative
        // to the spall, slip has drawn other offsets), so the signal is another stretch of
        // the same stationary process: the statistics agree to their scatter over four
        // seconds (a few per cent), not to the bits.
        assert!(close(a.rms, b.rms, 0.05), "{name}: rms");
        assert!(close(a.kurtosis, b.kurtosis, 0.1), "{name}: kurtosis");
        // The line's height over its neighbours depends on where the stretch's impacts fall
        // in its quarter second (100 to 300 for OR3): present is what is asked.
        if let (Some(x), Some(y)) = (a.line_ratio, b.line_ratio) {
            assert!(x > 3.0 && y > 3.0, "{name}: the defect line");
        }
    }
}
