//! Waviness of the races and the balls (`waviness.*`, docs/model.md "Waviness"): the radial
//! force lines the literature derives (Yhland 1992; Aktürk 1999; Sopanen & Mikkola 2003,
//! Part 2), pinned to 0.5 %, and no line for the orders that give none.
//!
//! The line tests evaluate the contact force of the chapter's bearing with the races held
//! (no dynamics), as the derivation does: a preload of 5 µm on every ball (the uniform load of
//! the theory) or a radial displacement (a load zone). The waviness' part of the force is the
//! force less the round bearing's at the same instants, so the round bearing's own
//! varying-compliance lines do not enter.

use crate::common;

use bearing_fmu::analysis::spectrum::{SpectrumOptions, Window, amplitude_spectrum};
use bearing_fmu::analysis::{Peak, Spectrum};
use bearing_fmu::bearing::contact::{BallSet, ContactLaw, ContactModel};
use bearing_fmu::bearing::geometry::BearingGeometry;
use bearing_fmu::bearing::kinematics::Kinematics;
use bearing_fmu::bearing::waviness::{BallWaves, Wave, Waviness};
use bearing_fmu::model::Params;
use common::{case_params, sensor_signal};
use std::f64::consts::TAU;

const G: BearingGeometry = BearingGeometry::CHAPTER_1204;
const Z: f64 = 12.0;
const SHAFT_HZ: f64 = 25.0;
/// Sampling of the force: 4 s at 4096 Hz, 0.25 Hz bins (0.5 % of the lowest line, 106 Hz, is
/// 0.53 Hz; the peak's parabola puts it within a small part of a bin).
const FS: f64 = 4096.0;
const SECONDS: f64 = 4.0;
/// K of the chapter's bearing (N/m^1.5), about what geometry gives; the lines' frequencies do
/// not depend on it.
const K: f64 = 8.0e9;
/// A radius amplitude of 0.1 µm against a 5 µm deflection: the linear regime of the theory.
const A: f64 = 0.1e-6;

/// (f_s, f_c, f_b): shaft, cage and ball spin (relative to the cage) frequencies, Hz.
fn frequencies() -> (f64, f64, f64) {
    let f = G.defect_frequencies(SHAFT_HZ);
    (SHAFT_HZ, f.ftf, f.bsf)
}

/// How the races are held.
#[derive(Clone, Copy)]
enum Held {
    /// Centred with a 5 µm preload on every ball: the theory's uniform load.
    Preloaded,
    /// The inner race 10 µm down along +y, no clearance: a load zone.
    Loaded,
}

/// The y force of the waviness (N) over `SECONDS`: wavy bearing less round bearing.
fn wavy_force(waviness: &Waviness, held: Held) -> Vec<f64> {
    let (law, dy) = match held {
        Held::Preloaded => (
            ContactLaw {
                stiffness: K,
                exponent: 1.5,
                clearance_m: -5e-6,
            },
            0.0,
        ),
        Held::Loaded => (
            ContactLaw {
                stiffness: K,
                exponent: 1.5,
                clearance_m: 0.0,
            },
            10e-6,
        ),
    };
    let kin = Kinematics::new(&G, 0.0, TAU * SHAFT_HZ);
    let balls = BallSet::new(G.n_balls);
    let round = Waviness::default();
    let wavy = ContactModel::new(&law, &balls, &[], waviness, &kin);
    let healthy = ContactModel::new(&law, &balls, &[], &round, &kin);
    (0..(SECONDS * FS) as usize)
        .map(|k| {
            let t = k as f64 / FS;
            wavy.detail(t, 0.0, dy).fy - healthy.detail(t, 0.0, dy).fy
        })
        .collect()
}

fn spectrum(x: &[f64]) -> Spectrum {
    let opts = SpectrumOptions {
        window: Window::Hann,
        ..SpectrumOptions::default()
    };
    amplitude_spectrum(x, FS, &opts).unwrap()
}

/// The strongest line of the spectrum above 20 Hz.
fn strongest(s: &Spectrum) -> Peak {
    s.peak_in(20.0, 0.45 * FS).unwrap()
}

fn assert_at(found: f64, expected: f64, what: &str) {
    assert!(
        (found - expected).abs() < 0.005 * expected,
        "{what}: line at {found} Hz, theory {expected} Hz"
    );
}

fn outer(order: f64) -> Waviness {
    Waviness {
        outer: Some(Wave {
            order,
            amplitude_m: A,
            phase_rad: 0.3,
        }),
        ..Waviness::default()
    }
}

fn inner(order: f64) -> Waviness {
    Waviness {
        inner: Some(Wave {
            order,
            amplitude_m: A,
            phase_rad: 0.3,
        }),
        ..Waviness::default()
    }
}

fn balls(order: f64, phase_step: f64) -> Waviness {
    Waviness {
        ball: Some(BallWaves::new(order, A, 0.3, phase_step, G.n_balls)),
        ..Waviness::default()
    }
}

fn peak_amplitude(x: &[f64]) -> f64 {
    x.iter().fold(0.0, |m, v| m.max(v.abs()))
}

#[test]
fn outer_race_orders_qz_plus_minus_one_give_lines_at_qz_times_the_cage_frequency() {
    let (_, fc, _) = frequencies();
    for (order, q) in [(Z - 1.0, 1.0), (Z + 1.0, 1.0), (2.0 * Z + 1.0, 2.0)] {
        let p = strongest(&spectrum(&wavy_force(&outer(order), Held::Preloaded)));
        assert_at(p.frequency_hz, q * Z * fc, &format!("outer order {order}"));
    }
}

#[test]
fn outer_race_orders_not_qz_plus_minus_one_give_no_radial_line() {
    // Order Z: every ball meets the same radius at once, the races only breathe; order 5:
    // Σ_j e^{i(p±1)φ_j} vanishes, and so do the nonlinear terms up to the fifth power
    // (5·5 = 25 = 2Z + 1), which is (A/δ)^4 ≈ 2e-7 of the linear line.
    let reference = peak_amplitude(&wavy_force(&outer(Z + 1.0), Held::Preloaded));
    for order in [Z, 5.0, 2.0 * Z] {
        let f = peak_amplitude(&wavy_force(&outer(order), Held::Preloaded));
        assert!(
            f < 1e-4 * reference,
            "outer order {order}: radial force {f} N against {reference} N for order Z + 1"
        );
    }
}

#[test]
fn inner_race_orders_qz_plus_minus_one_give_lines_at_qz_times_fs_less_fc_plus_minus_fs() {
    let (fs, fc, _) = frequencies();
    for (order, q, sign) in [
        (Z + 1.0, 1.0, 1.0),
        (Z - 1.0, 1.0, -1.0),
        (2.0 * Z + 1.0, 2.0, 1.0),
    ] {
        let p = strongest(&spectrum(&wavy_force(&inner(order), Held::Preloaded)));
        assert_at(
            p.frequency_hz,
            q * Z * (fs - fc) + sign * fs,
            &format!("inner order {order}"),
        );
    }
}

#[test]
fn inner_race_orders_not_qz_plus_minus_one_give_no_radial_line() {
    let reference = peak_amplitude(&wavy_force(&inner(Z + 1.0), Held::Preloaded));
    for order in [Z, 5.0] {
        let f = peak_amplitude(&wavy_force(&inner(order), Held::Preloaded));
        assert!(
            f < 1e-4 * reference,
            "inner order {order}: {f} N against {reference} N"
        );
    }
}

#[test]
fn even_ball_orders_with_independent_phases_give_lines_at_2q_fb_plus_minus_fc() {
    // The phases step by 2.4 rad from ball to ball: not a multiple of 2π/Z, so neither
    // sideband's sum over the balls vanishes.
    let (_, fc, fb) = frequencies();
    for q in [1.0, 2.0] {
        let s = spectrum(&wavy_force(&balls(2.0 * q, 2.4), Held::Preloaded));
        let top = strongest(&s).amplitude;
        for f in [2.0 * q * fb - fc, 2.0 * q * fb + fc] {
            let p = s.peak_in(0.98 * f, 1.02 * f).unwrap();
            assert_at(p.frequency_hz, f, &format!("ball order {}", 2.0 * q));
            assert!(p.amplitude > 0.3 * top, "{p:?} against the strongest {top}");
        }
    }
}

#[test]
fn odd_ball_orders_give_no_line() {
    // An odd number of waves leaves every diameter of the ball the same.
    let f = peak_amplitude(&wavy_force(&balls(3.0, 2.4), Held::Loaded));
    assert!(f < 1e-9, "ball order 3: {f} N");
}

#[test]
fn balls_in_phase_give_no_line_under_a_uniform_load_and_2q_fb_in_a_load_zone() {
    let (_, _, fb) = frequencies();
    let reference = peak_amplitude(&wavy_force(&balls(4.0, 2.4), Held::Preloaded));
    let uniform = peak_amplitude(&wavy_force(&balls(4.0, 0.0), Held::Preloaded));
    assert!(
        uniform < 1e-6 * reference,
        "in phase, preloaded: {uniform} N against {reference} N"
    );
    let p = strongest(&spectrum(&wavy_force(&balls(4.0, 0.0), Held::Loaded)));
    assert_at(p.frequency_hz, 4.0 * fb, "balls in phase, order 4, loaded");
}

#[test]
fn an_order_0_outer_waviness_is_a_clearance() {
    // A race whose radius is A larger all round takes A from every ball's deflection.
    let law = ContactLaw {
        stiffness: K,
        exponent: 1.5,
        clearance_m: 0.0,
    };
    let kin = Kinematics::new(&G, 0.0, TAU * SHAFT_HZ);
    let balls = BallSet::new(G.n_balls);
    let w = Waviness {
        outer: Some(Wave {
            order: 0.0,
            amplitude_m: A,
            phase_rad: 0.0,
        }),
        ..Waviness::default()
    };
    let (mut wavy, mut round) = (Vec::new(), Vec::new());
    ContactModel::new(&law, &balls, &[], &w, &kin).ball_deflections(0.01, 0.0, 10e-6, &mut wavy);
    let none = Waviness::default();
    ContactModel::new(&law, &balls, &[], &none, &kin)
        .ball_deflections(0.01, 0.0, 10e-6, &mut round);
    for (a, b) in wavy.iter().zip(&round) {
        assert!((b - a - A).abs() < 1e-18, "{a} vs {b}");
    }
}

/// `sensor.ay` over 1 s of the full model with `p` (slip off), as an amplitude spectrum.
fn sensor_spectrum(p: &Params) -> Spectrum {
    const RATE: f64 = 51200.0;
    let x = sensor_signal(p, 1.0, RATE);
    let x = &x[(0.05 * RATE) as usize..];
    let opts = SpectrumOptions {
        window: Window::Hann,
        nfft: Some(1 << 19),
        ..SpectrumOptions::default()
    };
    amplitude_spectrum(x, RATE, &opts).unwrap()
}

#[test]
fn a_wavy_inner_race_shows_its_line_in_the_simulated_sensor_signal() {
    // Order Z + 1 under the default 50 N: the line at Z(f_s − f_c) + f_s, far above the round
    // bearing's at the same frequency.
    let (fs, fc, _) = frequencies();
    let f = Z * (fs - fc) + fs;
    let round = case_params("healthy", false);
    let mut wavy = round.clone();
    wavy.waviness.inner.order = 13;
    wavy.waviness.inner.amplitude_m = 0.5e-6;
    let (r, w) = (sensor_spectrum(&round), sensor_spectrum(&wavy));
    let pw = w.peak_in(0.98 * f, 1.02 * f).unwrap();
    let pr = r.peak_in(0.98 * f, 1.02 * f).unwrap();
    assert_at(pw.frequency_hz, f, "simulated inner order 13");
    assert!(
        pw.amplitude > 10.0 * pr.amplitude,
        "wavy {pw:?}, round {pr:?}"
    );
}
