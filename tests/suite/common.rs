//! Helpers shared by the integration tests.
#![allow(dead_code)]

use bearing_fmu::model::cases;
use bearing_fmu::model::{Inputs, ModelKind, Params, Simulation};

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
    let inputs = Inputs::default();
    let mut sim = Simulation::new(ModelKind::RollingBearing, p, &inputs, 0.0, None).unwrap();
    let n = (duration_s * fs).round() as usize;
    let mut out = Vec::with_capacity(n + 1);
    out.push(sim.outputs(&inputs).sensor_ay);
    for _ in 0..n {
        sim.do_step(&inputs, 1.0 / fs).unwrap();
        out.push(sim.outputs(&inputs).sensor_ay);
    }
    out
}

pub fn rms(x: &[f64]) -> f64 {
    (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
}
