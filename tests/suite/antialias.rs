//! The acquisition's anti-alias filter (`sensor.antialias_hz`, `sensor.antialias_order`;
//! docs/model.md "The acquisition's anti-alias filter"): its magnitude against the
//! Butterworth's, the refusal of a corner at or above f_s/2, and the default's bits.

use bearing_fmu::model::{Inputs, ModelKind, Params, Simulation, StepError, cases};
use bearing_fmu::rig::RigParams;
use std::f64::consts::{PI, TAU};

const FS: f64 = 51_200.0;

/// `sensor.ay` of a healthy RollingBearing whose sensor sees only a pure tone at `tone_hz`
/// (the drive's carrier, unmodulated and without harmonics; the resonator off the path),
/// through the filter of `corner_hz` (0: none) and `order`, `n` samples after the first.
fn tone_through_filter(tone_hz: f64, corner_hz: f64, order: i32, n: usize) -> Vec<f64> {
    let mut p = Params::default();
    cases::case("healthy").unwrap().apply(&mut p);
    p.noise_rms_m_per_s2 = 0.0;
    p.rig = RigParams {
        resonator_gain: 0.0,
        drive_carrier_hz: tone_hz,
        drive_carrier_level_m_per_s2: 1.0,
        drive_carrier_decay: 0.0,
        drive_modulation: 0.0,
        antialias_hz: corner_hz,
        antialias_order: order,
        ..RigParams::default()
    };
    let inputs = Inputs::default();
    let mut sim = Simulation::new(ModelKind::RollingBearing, &p, &inputs, 0.0, None).unwrap();
    (0..n)
        .map(|_| {
            sim.do_step(&inputs, 1.0 / FS).unwrap();
            sim.outputs(&inputs).sensor_ay
        })
        .collect()
}

/// The amplitude of the sinusoid at `f` in `x` (an integer number of its periods long).
fn amplitude_at(x: &[f64], f: f64) -> f64 {
    let (re, im) = x.iter().enumerate().fold((0.0, 0.0), |(re, im), (i, v)| {
        let a = TAU * f * i as f64 / FS;
        (re + v * a.cos(), im - v * a.sin())
    });
    2.0 * re.hypot(im) / x.len() as f64
}

#[test]
fn a_tone_is_passed_with_the_butterworth_gain_of_its_frequency_and_minus_3_db_at_the_corner() {
    // The bilinear transform pre-warped to the corner maps the analog Butterworth
    // |H|² = 1/(1 + (Ω/Ω_c)^2N) onto Ω = tan(π f / f_s): at the corner −3.01 dB exactly, and
    // every other frequency at its warped ratio. The same tone with and without the filter, so
    // the sampling's own scaling of the tone cancels; 2048 samples of start-up left out (the
    // slowest pole at 20 kHz decays by e in under 3 samples), then 0.2 s: whole periods of
    // every tone (multiples of 5 Hz), so the DFT bin is the tone's amplitude.
    let (corner, skip, n) = (20_000.0, 2048, 10_240);
    for order in [1, 4, 5, 8] {
        for tone in [2_000.0, 12_800.0, 20_000.0, 22_400.0] {
            let bare = tone_through_filter(tone, 0.0, order, skip + n);
            let filtered = tone_through_filter(tone, corner, order, skip + n);
            let gain = amplitude_at(&filtered[skip..], tone) / amplitude_at(&bare[skip..], tone);
            let r = (PI * tone / FS).tan() / (PI * corner / FS).tan();
            let theory = 1.0 / (1.0 + r.powi(2 * order)).sqrt();
            assert!(
                (gain / theory - 1.0).abs() < 1e-7,
                "order {order}, {tone} Hz: gain {gain}, Butterworth {theory}"
            );
            if tone == corner {
                assert!((20.0 * gain.log10() + 3.0103).abs() < 1e-4, "{gain}");
            }
        }
    }
}

#[test]
fn a_corner_at_or_above_half_the_sample_rate_is_refused_and_the_simulation_is_unchanged() {
    let mut p = Params::default();
    p.rig.antialias_hz = 25_600.0;
    let inputs = Inputs::default();
    let mut sim = Simulation::new(ModelKind::RollingBearing, &p, &inputs, 0.0, None).unwrap();
    let before = sim.outputs(&inputs);
    match sim.do_step(&inputs, 1.0 / FS) {
        Err(StepError::Rejected(m)) => {
            assert!(
                m.contains("sensor.antialias_hz") && m.contains("25600"),
                "{m}"
            )
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(sim.time(), 0.0);
    assert_eq!(sim.outputs(&inputs), before);
    // a shorter step (a higher rate) puts the corner below its f_s/2
    sim.do_step(&inputs, 1.0 / (2.0 * FS)).unwrap();
}

#[test]
fn without_a_corner_the_sensor_bits_do_not_depend_on_the_order() {
    // sensor.antialias_hz = 0 is no filter: no state is used, whatever the order
    let mut p = crate::common::case_params("OR2", true);
    p.noise_rms_m_per_s2 = 0.3;
    let mut q = p.clone();
    q.rig.antialias_order = 7;
    let inputs = Inputs::default();
    let mut a = Simulation::new(ModelKind::RollingBearing, &p, &inputs, 0.0, None).unwrap();
    let mut b = Simulation::new(ModelKind::RollingBearing, &q, &inputs, 0.0, None).unwrap();
    for _ in 0..500 {
        a.do_step(&inputs, 1.0 / FS).unwrap();
        b.do_step(&inputs, 1.0 / FS).unwrap();
        assert_eq!(
            a.outputs(&inputs).sensor_ay.to_bits(),
            b.outputs(&inputs).sensor_ay.to_bits()
        );
    }
}
