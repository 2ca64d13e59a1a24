//! Helpers shared by the integration tests.
#![allow(dead_code)]

use bearing_fmu::model::cases;
use bearing_fmu::model::{Inputs, ModelKind, Params, Simulation};

// The development recordings' folder, by the rule the table examples follow:
// `BEARING_RECORDINGS`, else ../shared/data/recordings beside the repository (the library
// knows no such folder).
#[path = "../../examples/common/recordings_dir.rs"]
mod recordings_dir_rule;
pub use recordings_dir_rule::recordings_dir;

/// Parameters of a named case with slip switched off (sample-by-sample comparisons).
pub fn case_params(case: &str, slip: bool) -> Params {
    let mut p = Params::default();
    cases::case(case).expect("known case").apply(&mut p);
    if !slip {
        p.slip_amplitude_rad = 0.0;
    }
    p
}

/// Runs RollingBearing at constant inputs and returns `sensor.ay` sampled at `fs`.
pub fn sensor_signal(p: &Params, duration_s: f64, fs: f64) -> Vec<f64> {
    sensor_signal_and_stats(p, duration_s, fs).0
}

/// As [`sensor_signal`], with the integrator's counts at the end.
pub fn sensor_signal_and_stats(
    p: &Params,
    duration_s: f64,
    fs: f64,
) -> (Vec<f64>, bearing_fmu::solver::SolverStats) {
    let inputs = Inputs::default();
    let mut sim = Simulation::new(ModelKind::RollingBearing, p, &inputs, 0.0, None).unwrap();
    let n = (duration_s * fs).round() as usize;
    let mut out = Vec::with_capacity(n + 1);
    out.push(sim.outputs(&inputs).sensor_ay);
    for _ in 0..n {
        sim.do_step(&inputs, 1.0 / fs).unwrap();
        out.push(sim.outputs(&inputs).sensor_ay);
    }
    (out, sim.solver_stats())
}

pub fn rms(x: &[f64]) -> f64 {
    (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
}

/// The relative RMS error of `p`'s sensor signal sampled at `fs` against the same case at
/// rtol 1e-10 with slip (the reference of tests/suite/dynamics.rs and benches/floor.rs), after
/// the 50 ms start, and `p`'s counts.
pub fn error_against_tight(
    case: &str,
    p: &Params,
    duration_s: f64,
    fs: f64,
) -> (f64, bearing_fmu::solver::SolverStats) {
    let mut tight = case_params(case, true);
    tight.rel_tol = 1e-10;
    let (reference, _) = sensor_signal_and_stats(&tight, duration_s, fs);
    let (signal, stats) = sensor_signal_and_stats(p, duration_s, fs);
    let skip = (0.05 * fs) as usize;
    let diff: Vec<f64> = signal[skip..]
        .iter()
        .zip(&reference[skip..])
        .map(|(a, b)| a - b)
        .collect();
    (rms(&diff) / rms(&reference[skip..]), stats)
}

/// The communication rate of the envelope checks (Hz).
pub const ENVELOPE_FS: f64 = 51200.0;

/// Envelope spectrum of 1 s of `sensor.ay` of `p` at [`ENVELOPE_FS`], demodulated around the
/// 15 kHz resonance that carries the impacts and judged after 50 ms (the start's transient).
/// Zero-padding to 2^19 interpolates the 1.05 Hz bins to 0.1 Hz: 0.5 % of BPFO is 0.6 Hz.
pub fn resonance_envelope(p: &Params) -> bearing_fmu::analysis::Spectrum {
    use bearing_fmu::analysis::envelope::{EnvelopeOptions, envelope_spectrum};
    let fs = ENVELOPE_FS;
    let x = sensor_signal(p, 1.0, fs);
    let opts = EnvelopeOptions {
        band: Some((11_000.0, 19_000.0)),
        nfft: Some(1 << 19),
        ..EnvelopeOptions::default()
    };
    envelope_spectrum(&x[(0.05 * fs) as usize..], fs, &opts)
        .unwrap()
        .spectrum
}

/// Asserts that the envelope line of `s` nearest candidate `expected` of `candidates` (Hz;
/// each searched within ±1 %: the chapter's 2·BSF and BPFO are only 2.8 % apart) lies within
/// 0.5 % of it and beats the lines at the other candidates; `what` names the run.
pub fn assert_line_dominates(
    s: &bearing_fmu::analysis::Spectrum,
    candidates: [f64; 3],
    expected: usize,
    what: &str,
) {
    let peaks = candidates.map(|f| {
        let p = s.peak_in(0.99 * f, 1.01 * f).unwrap();
        (p.frequency_hz, p.amplitude)
    });
    let want = candidates[expected];
    let (found, amp) = peaks[expected];
    assert!(
        (found - want).abs() / want < 0.005,
        "{what}: line at {found} Hz, expected {want} Hz ({peaks:?})"
    );
    for (i, q) in peaks.iter().enumerate() {
        assert!(
            i == expected || q.1 < amp,
            "{what}: candidate {i} at {q:?} beats {amp} ({peaks:?})"
        );
    }
}

/// RollingBearing's outputs at rest (the start's static equilibrium) under `load_x` N along
/// +x, where ball 1 sits at t = 0 (the cage angle starts at 0).
pub fn at_rest_under_x(p: &Params, load_x: f64) -> bearing_fmu::model::Outputs {
    let inputs = Inputs {
        load_x_n: load_x,
        load_y_n: 0.0,
        ..Inputs::default()
    };
    let sim = Simulation::new(ModelKind::RollingBearing, p, &inputs, 0.0, None).unwrap();
    sim.outputs(&inputs)
}
