//! The sweep plan keys `rig = "FILE"` and `randomize = "field"` (docs/sweep.md "Field
//! randomisation"): a rig file's values for every run, and for every run a draw of every rig
//! and transfer-path parameter from physically plausible ranges (around the rig file's values
//! when there is one), on top of what the plan fixes or varies.

use super::seeds;
use crate::model::variables::{self, Access, ModelKind, Values};
use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use std::f64::consts::TAU;

/// What `randomize` may name (the key's values are the contract).
pub const RANDOMIZE_VALUES: [&str; 1] = ["field"];

/// The acquisition's filter and the unbalance the bearing carries: drawn by the field, but
/// not part of a machine's fitted rig (`bearing calibrate` writes [`rig_variables`]).
const ACQUISITION_AND_ROTOR: [&str; 3] = [
    "sensor.antialias_hz",
    "sensor.antialias_order",
    "unbalance.mass_eccentricity",
];

/// The variables of a rig file that `bearing calibrate` fits, in table order.
pub fn rig_variables() -> Vec<&'static str> {
    variables::model_variables(ModelKind::RollingBearing)
        .map(|v| v.name)
        .filter(|n| n.starts_with("rig.") || *n == "sensor.noise_rms")
        .collect()
}

/// The variables a field draw sets, in table order: they are recorded in every run's row.
pub fn field_variables() -> Vec<&'static str> {
    variables::model_variables(ModelKind::RollingBearing)
        .map(|v| v.name)
        .filter(|n| {
            n.starts_with("rig.") || *n == "sensor.noise_rms" || ACQUISITION_AND_ROTOR.contains(n)
        })
        .collect()
}

fn log_uniform(rng: &mut ChaCha8Rng, lo: f64, hi: f64) -> f64 {
    rng.random_range(lo.ln()..hi.ln()).exp()
}

/// A value `centre` spread by a factor: centre · exp(σ·u), u uniform in [−1, 1].
fn around(rng: &mut ChaCha8Rng, centre: f64, factor: f64) -> f64 {
    centre * (factor.ln() * rng.random_range(-1.0..1.0)).exp()
}

fn get(values: &Values, name: &str) -> f64 {
    match variables::by_name(ModelKind::RollingBearing, name).map(|v| v.access) {
        Some(Access::Real { get, .. }) => get(values),
        Some(Access::Integer { get, .. }) => f64::from(get(values)),
        None => f64::NAN,
    }
}

/// The highest structural-mode frequency drawn at sample rate `fs`: 0.4 fs (below a real
/// accelerometer chain's anti-alias corner, ≈ 0.45 fs) and at most 20 kHz (the mounted
/// resonance of an industrial accelerometer, ISO 5348).
fn top_mode_hz(fs: f64) -> f64 {
    (0.4 * fs).min(20_000.0)
}

/// The 15 kHz resonator's frequency (Hz) of these parameters.
fn resonator_hz(values: &Values) -> f64 {
    let r = &values.params.resonator;
    (r.stiffness_n_per_m / r.mass_kg).sqrt() / TAU
}

/// Run `run_id`'s field draw: (name, value) for every field variable not in `given` (the
/// plan's `[set]` and `[vary]` names), from `values` (the run with the rig file applied, if
/// any: `fitted`) at sample rate `fs`.
pub fn draw(
    plan_seed: u64,
    run_id: u64,
    values: &Values,
    fitted: bool,
    fs: f64,
    given: &dyn Fn(&str) -> bool,
) -> Vec<(String, f64)> {
    let mut rng = seeds::field_rng(plan_seed, run_id);
    let mut out: Vec<(String, f64)> = Vec::new();
    let omega = values.inputs.shaft_speed_rad_s.abs().max(1.0);
    let top = top_mode_hz(fs);
    // Every draw is made whether or not the plan gives the variable, so that fixing one
    // variable leaves the others' draws as they were.
    let mut put = |name: &str, v: f64| out.push((name.to_string(), v));
    // The transfer path: 2–4 modes, a frame mode and housing modes from 300 Hz to the top, damping 1–8 % of critical
    // (bolted steel structures, Ewins, Modal Testing, 2000, §2.8; Beards, Structural
    // Vibration, 1996, table 1.1), accelerance above resonance 0.1–3 m/s² per N (a housing of
    // 0.3–10 kg modal mass).
    let n_modes = rng.random_range(2..=4usize);
    for k in 1..=4 {
        let prefix = format!("rig.mode{k}");
        let (f, z, g) = if fitted {
            let f0 = get(values, &format!("{prefix}.frequency"));
            let z0 = get(values, &format!("{prefix}.damping"));
            let g0 = get(values, &format!("{prefix}.gain"));
            let f = around(&mut rng, f0, 1.1);
            let z = around(&mut rng, z0, 1.5).clamp(0.005, 0.3);
            let g = around(&mut rng, g0, 1.5);
            // a fitted mode above what this rate's anti-alias filter passes is not seen
            (f.min(top), z, if f <= top { g } else { 0.0 })
        } else {
            // mode 1 is the machine frame's (rocking and bending of the housing on its
            // foundation, 40–400 Hz): it carries the shaft lines; the others are the housing's
            let f = if k == 1 {
                log_uniform(&mut rng, 40.0, 400.0)
            } else {
                log_uniform(&mut rng, 300.0, top.max(301.0))
            };
            let z = log_uniform(&mut rng, 0.01, 0.08);
            let g = log_uniform(&mut rng, 0.1, 3.0);
            (f, z, if k <= n_modes { g } else { 0.0 })
        };
        put(&format!("{prefix}.frequency"), f);
        put(&format!("{prefix}.damping"), z);
        put(&format!("{prefix}.gain"), g);
    }
    // The resonator on the sensor's path: at most as strong as the model's own (gain 1), and
    // off when its mode lies above what the sample rate's anti-alias filter passes.
    let res = if resonator_hz(values) > top {
        0.0
    } else if fitted {
        around(&mut rng, get(values, "rig.resonator.gain"), 1.5)
    } else {
        log_uniform(&mut rng, 0.05, 1.0)
    };
    put("rig.resonator.gain", res);
    // Unbalance from ISO 21940-11 balance grades G 1–16 mm/s on a 2–50 kg rotor:
    // m_u e = M · G / ω. Misalignment at 2× 10–100 % of the 1× force; looseness (half the
    // machines) 5–50 % of it, harmonics decaying by 0.3–0.8 each.
    let (unbalance, mis, loose, decay) = if fitted {
        (
            around(&mut rng, get(values, "rig.shaft.unbalance"), 2.0),
            around(&mut rng, get(values, "rig.shaft.misalignment"), 2.0),
            around(&mut rng, get(values, "rig.shaft.looseness"), 2.0),
            around(&mut rng, get(values, "rig.shaft.looseness_decay"), 1.3).min(0.95),
        )
    } else {
        let mass = log_uniform(&mut rng, 2.0, 50.0);
        let grade = log_uniform(&mut rng, 1e-3, 16e-3);
        let u = mass * grade / omega;
        let f1 = u * omega * omega;
        let mis = f1 * log_uniform(&mut rng, 0.1, 1.0);
        let loose = f1 * log_uniform(&mut rng, 0.05, 0.5);
        let on: bool = rng.random_bool(0.5);
        (
            u,
            mis,
            if on { loose } else { 0.0 },
            rng.random_range(0.3..0.8),
        )
    };
    put("rig.shaft.unbalance", unbalance);
    put("rig.shaft.misalignment", mis);
    put("rig.shaft.looseness", loose);
    put("rig.shaft.looseness_decay", decay);
    // Background: white force 1e-7–1e-3 N²/Hz through the modes (process and structure-borne
    // excitation), a low-frequency component 0.01–0.5 m/s² RMS with its corner at 5–100 Hz
    // (foundation and process), and the sensor chain's white floor 0.005–0.1 m/s² RMS
    // (IEPE accelerometer and 16–24-bit acquisition at 10–100 mV/g).
    let (psd, lf, corner, floor) = if fitted {
        (
            around(&mut rng, get(values, "rig.background.force_psd"), 2.0),
            around(&mut rng, get(values, "rig.background.lowfreq_rms"), 2.0),
            around(&mut rng, get(values, "rig.background.lowfreq_corner"), 1.5),
            around(&mut rng, get(values, "sensor.noise_rms"), 1.5),
        )
    } else {
        (
            log_uniform(&mut rng, 1e-7, 1e-3),
            log_uniform(&mut rng, 0.01, 0.5),
            log_uniform(&mut rng, 5.0, 100.0),
            log_uniform(&mut rng, 0.005, 0.1),
        )
    };
    put("rig.background.force_psd", psd);
    put("rig.background.lowfreq_rms", lf);
    put("rig.background.lowfreq_corner", corner);
    put("sensor.noise_rms", floor);
    // Speed: 0.1–1 % RMS (induction-motor slip and load ripple), up to 0.2–5 Hz.
    let (rms, f) = if fitted && get(values, "rig.speed.fluctuation_rms") > 0.0 {
        (
            around(&mut rng, get(values, "rig.speed.fluctuation_rms"), 1.5).min(0.05),
            around(
                &mut rng,
                get(values, "rig.speed.fluctuation_frequency"),
                1.5,
            ),
        )
    } else {
        (
            log_uniform(&mut rng, 1e-3, 1e-2),
            log_uniform(&mut rng, 0.2, 5.0),
        )
    };
    put("rig.speed.fluctuation_rms", rms);
    put("rig.speed.fluctuation_frequency", f);
    // The ball's spin axis: 0.1–1 rad per pass, a strike half-angle 0.15–0.6 rad (10–38 % of
    // passes strike).
    put("rig.ball.wander", log_uniform(&mut rng, 0.1, 1.0));
    put("rig.ball.strike_halfangle", rng.random_range(0.15..0.6));
    put(
        "rig.seed",
        f64::from(seeds::run_seed(plan_seed, run_id, seeds::RIG)),
    );
    // The electric drive (drawn last, so that every draw above is what it was before it): on
    // two machines in three, tones beating at twice an electrical frequency f_e, either the
    // motor's own, f_e = p f_shaft / (1 − s) with 1–3 pole pairs and slip 0.1–4 %, or the
    // mains' (50 or 60 Hz: transformers, an inverter's rectifier, machines nearby); a tone
    // series at 1–16 kHz (inverters switch at 2–16 kHz; slot tones), 0.01–30 m/s² RMS,
    // harmonics falling by 0.2–0.8, modulation depth 0.2–1. The healthy recordings show it,
    // 80 % of their power at 0.02–0.45 fs in tones (docs/sim2real.md "What separates sim from
    // real"); the level spans from negligible to dominant against the 3–90 m/s² RMS of the
    // draws above.
    let shaft_hz = omega / TAU;
    let motor: bool = rng.random_bool(0.5);
    let pole_pairs = f64::from(rng.random_range(1..=3u8));
    let slip = log_uniform(&mut rng, 1e-3, 0.04);
    let mains = if rng.random_bool(0.5) { 50.0 } else { 60.0 };
    let line = if motor {
        pole_pairs * shaft_hz / (1.0 - slip)
    } else {
        mains
    };
    let carrier = log_uniform(&mut rng, 1000.0, 16_000.0f64.min(top).max(1001.0));
    let level = log_uniform(&mut rng, 0.01, 30.0);
    let decay = rng.random_range(0.2..0.8);
    let depth = rng.random_range(0.2..1.0);
    let on = rng.random_bool(2.0 / 3.0);
    let fitted_level = get(values, "rig.drive.carrier_level");
    if fitted && fitted_level > 0.0 {
        put(
            "rig.drive.line_frequency",
            get(values, "rig.drive.line_frequency"),
        );
        put(
            "rig.drive.modulation",
            around(&mut rng, get(values, "rig.drive.modulation"), 1.3).min(1.0),
        );
        put(
            "rig.drive.carrier_frequency",
            get(values, "rig.drive.carrier_frequency"),
        );
        put(
            "rig.drive.carrier_level",
            around(&mut rng, fitted_level, 2.0),
        );
        put(
            "rig.drive.carrier_decay",
            get(values, "rig.drive.carrier_decay"),
        );
    } else {
        put("rig.drive.line_frequency", line);
        put("rig.drive.modulation", depth);
        put("rig.drive.carrier_frequency", carrier);
        put("rig.drive.carrier_level", if on { level } else { 0.0 });
        put("rig.drive.carrier_decay", decay);
    }
    // The machine's mount (drawn after the drive, so that every draw above is what it was
    // before it). ISO 20816-1 tells a flexible support, the lowest natural frequency of the
    // machine on its support below the main excitation (1×), from a rigid one: half the
    // machines stand on flexible mounts, f_n 0.2–0.7 f_s (isolators isolate above √2 f_n), ζ
    // 0.05–0.2 (elastomer mounts), g = 1/M of a 10–300 kg machine, so above f_n the housing
    // moves as that mass at the shaft lines; on a rigid support the gain is 0 and the frame
    // mode carries them. A fitted mount (gain > 0) is spread around, otherwise the field draw.
    let mount_f = shaft_hz * log_uniform(&mut rng, 0.2, 0.7);
    let mount_z = log_uniform(&mut rng, 0.05, 0.2);
    let mount_g = 1.0 / log_uniform(&mut rng, 10.0, 300.0);
    let flexible = rng.random_bool(0.5);
    let fitted_mount = get(values, "rig.mount.gain");
    let (f, z, g) = if fitted && fitted_mount > 0.0 {
        (
            around(&mut rng, get(values, "rig.mount.frequency"), 1.1),
            around(&mut rng, get(values, "rig.mount.damping"), 1.5).clamp(0.005, 0.5),
            around(&mut rng, fitted_mount, 1.5),
        )
    } else {
        (mount_f, mount_z, if flexible { mount_g } else { 0.0 })
    };
    put("rig.mount.frequency", f);
    put("rig.mount.damping", z);
    put("rig.mount.gain", g);
    // The acquisition's anti-alias filter (drawn after the mount, so that every draw above is
    // what it was before it): every machine's acquisition has one. A sigma-delta converter's
    // decimation filter passes 0.45 f_s (IEPE cards), an FFT analyser's anti-alias filter
    // f_s/2.56 = 0.39 f_s (docs/model.md): the −3 dB corner uniform in 0.39–0.45 f_s, the
    // Butterworth order 4–8 (flat to 0.01 dB below 0.3 f_s, as the cards' pass bands are). A
    // rig file's corner (the machine's known acquisition) is kept.
    let corner = fs * rng.random_range(0.39..0.45);
    let order = f64::from(rng.random_range(4..=8u8));
    let file_corner = get(values, "sensor.antialias_hz");
    if fitted && file_corner > 0.0 {
        put("sensor.antialias_hz", file_corner);
        put(
            "sensor.antialias_order",
            get(values, "sensor.antialias_order"),
        );
    } else {
        put("sensor.antialias_hz", corner);
        put("sensor.antialias_order", order);
    }
    // The rotor's unbalance carried by the bearing (drawn last): the rotating load at 1× that
    // amplitude-modulates every spall's impacts, an outer race's too. Half a 2–50 kg rotor's
    // (two bearings) at ISO 21940-11 grades G 1–16 mm/s, m_u e = (M/2) G / ω, log-uniform
    // between the extremes: the same unbalance whose force on the housing is
    // `rig.shaft.unbalance` above. A plan that sets or varies `unbalance.mass_eccentricity`
    // keeps its own (and so the field's runs before this draw).
    put(
        "unbalance.mass_eccentricity",
        log_uniform(&mut rng, 1.0 * 1e-3 / omega, 25.0 * 16e-3 / omega),
    );
    out.retain(|(n, _)| !given(n));
    out
}
