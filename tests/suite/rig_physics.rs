//! The rig around the bearing (docs/model.md "The rig around the bearing"): with every `rig.*`
//! parameter at its default the model is today's bit for bit; switched on, each feature puts
//! into the sensor signal what its physics says.

use crate::common::rms;
use bearing_fmu::analysis::Spectrum;
use bearing_fmu::analysis::calibration;
use bearing_fmu::analysis::envelope::{EnvelopeOptions, envelope_spectrum};
use bearing_fmu::analysis::spectrum::{SpectrumOptions, amplitude_spectrum};
use bearing_fmu::bearing::geometry::BearingGeometry;
use bearing_fmu::model::{Inputs, ModelKind, Params, Simulation, cases};
use bearing_fmu::rig::{Mode, ModeParams, RigParams};
use std::f64::consts::TAU;
use std::process::Command;

/// FNV-1a 64 of some bytes.
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// `bearing simulate` of a case for 0.1 s (sensor.ax, sensor.ay with 0.01 m/s² noise), as bytes.
fn simulate_csv(case: &str, extra: &[&str]) -> Vec<u8> {
    let dir = std::env::temp_dir().join(format!("rig_defaults_{}_{case}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("out.csv");
    let mut args = vec![
        "simulate",
        "--case",
        case,
        "--duration",
        "0.1",
        "--outputs",
        "sensor.ax,sensor.ay",
        "--set",
        "sensor.noise_rms=0.01",
        "--quiet",
        "--out",
    ];
    let out_text = out.to_str().unwrap().to_string();
    args.push(&out_text);
    for e in extra {
        args.extend(["--set", e]);
    }
    let status = Command::new(env!("CARGO_BIN_EXE_bearing"))
        .args(&args)
        .status()
        .unwrap();
    assert!(status.success());
    let bytes = std::fs::read(&out).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    bytes
}

#[test]
fn every_rig_parameter_at_its_default_gives_the_bits_of_the_model_before_the_rig() {
    // FNV-1a of the CSV that `bearing simulate` wrote for these runs before the rig existed
    // (commit e3ddf5c): slip on, sensor noise on, so the slip and noise streams are checked too.
    let before = [
        ("OR3", 0x87f3_8315_c243_2606_u64),
        ("BALL", 0x2572_68eb_efee_1ed7),
        ("IR3", 0x03eb_e3ff_92fa_39df),
        ("healthy", 0x1b7c_f533_8491_98e9),
    ];
    // and the defaults spelled out change nothing either
    let spelled = [
        "rig.resonator.gain=1",
        "rig.mode1.gain=0",
        "rig.shaft.unbalance=0",
        "rig.background.force_psd=0",
        "rig.background.lowfreq_rms=0",
        "rig.speed.fluctuation_rms=0",
        "rig.ball.wander=0",
        "rig.seed=7",
    ];
    for (case, hash) in before {
        assert_eq!(fnv1a(&simulate_csv(case, &[])), hash, "{case}");
        assert_eq!(
            fnv1a(&simulate_csv(case, &spelled)),
            hash,
            "{case}, spelled out"
        );
    }
}

/// `sensor.ay` of RollingBearing with `rig`, sampled at `fs` for `duration_s`, the first
/// `settle_s` dropped.
fn sensor(case: &str, rig: RigParams, fs: f64, duration_s: f64, settle_s: f64) -> Vec<f64> {
    let mut p = Params::default();
    cases::case(case).unwrap().apply(&mut p);
    p.rig = rig;
    let inputs = Inputs::default();
    let mut sim = Simulation::new(ModelKind::RollingBearing, &p, &inputs, 0.0, None).unwrap();
    let n = (duration_s * fs).round() as usize;
    let skip = (settle_s * fs).round() as usize;
    let mut out = Vec::with_capacity(n);
    for k in 0..n {
        sim.do_step(&inputs, 1.0 / fs).unwrap();
        if k >= skip {
            out.push(sim.outputs(&inputs).sensor_ay);
        }
    }
    out
}

/// The rig with the resonator taken off the sensor path (so only the rig is seen).
fn bare_rig() -> RigParams {
    RigParams {
        resonator_gain: 0.0,
        ..RigParams::default()
    }
}

fn one_mode(f: f64, zeta: f64, g: f64) -> [ModeParams; 4] {
    let mut m = RigParams::default().modes;
    m[0] = ModeParams {
        frequency_hz: f,
        damping_ratio: zeta,
        gain_per_kg: g,
    };
    m
}

/// Welch amplitude spectrum (Hann) with `segment` samples.
fn welch(x: &[f64], fs: f64, segment: usize) -> Spectrum {
    let opts = SpectrumOptions {
        segment: Some(segment),
        detrend_mean: true,
        ..SpectrumOptions::default()
    };
    amplitude_spectrum(x, fs, &opts).unwrap()
}

/// The one-sided PSD (unit²/Hz) of a Hann-windowed Welch amplitude spectrum bin of a
/// noise-like signal: a² N / (3 fs) for segments of N samples.
fn psd(s: &Spectrum, f: f64, segment: usize, fs: f64) -> f64 {
    let k = s.bin_of(f);
    // average five bins: one bin of a Welch estimate scatters by ~1/√segments
    let a2: f64 = (k - 2..=k + 2).map(|i| s.amplitude[i].powi(2)).sum::<f64>() / 5.0;
    a2 * segment as f64 / (3.0 * fs)
}

#[test]
fn a_mode_driven_by_white_force_rings_at_its_frequency_with_the_level_of_its_accelerance() {
    let (fs, f_n, zeta, g, s_f) = (51200.0, 3000.0, 0.02, 1.5, 1e-3);
    let rig = RigParams {
        modes: one_mode(f_n, zeta, g),
        force_psd_n2_per_hz: s_f,
        ..bare_rig()
    };
    let x = sensor("healthy", rig, fs, 2.0, 0.05);
    let seg = 8192;
    let s = welch(&x, fs, seg);
    // The resonance of the PSD smoothed over ±1 % (a raw Welch bin scatters by ≈ 20 %, which
    // moves a bare maximum by up to ζ/2 = 1 % along the flat top): its half-power band is
    // centred on f_n (to second order in ζ) and 2ζ f_n wide.
    let p = calibration::welch_psd(&x, fs, seg).unwrap();
    let smooth = calibration::smoothed(&p, 0.01, 2);
    let r = calibration::resonances(&p, &smooth, 0.0, (500.0, 20000.0), 1, 1.25)[0];
    let centre = 0.5 * (r.half_power_hz.0 + r.half_power_hz.1);
    assert!(
        (centre / f_n - 1.0).abs() < 0.005,
        "resonance at {centre} Hz"
    );
    let width = r.half_power_hz.1 - r.half_power_hz.0;
    // 120 Hz wide on 6.25 Hz bins, its edges found to a bin or two each side
    assert!(
        (width / (2.0 * zeta * f_n) - 1.0).abs() < 0.25,
        "half-power band {width} Hz"
    );
    let mode = Mode::new(&one_mode(f_n, zeta, g)[0]);
    // The acceleration PSD is |A(f)|² S_F: at resonance (g/2ζ)² S_F, far below it
    // (g f²/f_n²)² S_F. A Welch estimate of 24 segments scatters by ≈ 20 % per bin, five bins
    // averaged by ≈ 9 %: 25 % is three of those; the zero-order hold of the step mean lowers
    // the level by sinc² (1 % at 3 kHz).
    for f in [f_n, 600.0] {
        let want = mode.accelerance(f).powi(2) * s_f;
        let got = psd(&s, f, seg, fs);
        assert!(
            (got / want - 1.0).abs() < 0.25,
            "{f} Hz: PSD {got:e}, want {want:e}"
        );
    }
}

#[test]
fn the_shaft_lines_have_the_amplitudes_the_transfer_path_predicts() {
    // 1× from an unbalance, 2× from a misalignment, through a mode at 700 Hz; the bearing's own
    // forcing at 25 and 50 Hz is many orders smaller.
    let (fs, f_s) = (12800.0, 25.0);
    let rig = RigParams {
        modes: one_mode(700.0, 0.03, 1.0),
        unbalance_kg_m: 2e-3,
        misalignment_n: 5.0,
        ..bare_rig()
    };
    // 1 s after a 0.2 s settle: both lines on a bin, so a Hann window reads their amplitude
    let x = sensor("healthy", rig, fs, 1.2, 0.2);
    let s = amplitude_spectrum(&x, fs, &SpectrumOptions::default()).unwrap();
    let sim_rig = bearing_fmu::rig::Rig::new(&rig);
    let w = TAU * f_s;
    for (order, force) in [(1.0, 2e-3 * w * w), (2.0, 5.0)] {
        let f = order * f_s;
        let want = sim_rig.accelerance(f) * force;
        let got = s.amplitude[s.bin_of(f)];
        // the step mean's sinc at 50 Hz and 12.8 kHz is 1 − 2e-5; 2 % is the bearing's own
        // 1×-free but not line-free contact force and the window's leakage of the other line
        assert!((got / want - 1.0).abs() < 0.02, "{order}×: {got} vs {want}");
    }
}

#[test]
fn on_a_flexible_mount_the_housing_moves_as_a_mass_at_the_shaft_line() {
    // No structural mode: the unbalance reaches the sensor only through the mount, a machine
    // of 50 kg (g = 0.02 per kg) on isolators at 5 Hz, driven at 25 Hz. A single-degree-of-
    // freedom base of frequency ratio r = 5 has accelerance g r² / |1 − r² + 2jζr| (Ewins,
    // Modal Testing, §2): 1.038 g, within 4 % of the mass line g that holds far above f_n.
    let (fs, f_s, zeta, g) = (12800.0, 25.0, 0.2, 0.02);
    let rig = RigParams {
        mount: ModeParams {
            frequency_hz: 5.0,
            damping_ratio: zeta,
            gain_per_kg: g,
        },
        unbalance_kg_m: 2e-3,
        ..bare_rig()
    };
    // the start's free vibration at 5 Hz decays as e^(−ζω_n t): 1 s is 6 time constants
    let x = sensor("healthy", rig, fs, 2.0, 1.0);
    let s = amplitude_spectrum(&x, fs, &SpectrumOptions::default()).unwrap();
    let r: f64 = f_s / 5.0;
    let accelerance = g * r * r / ((1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2)).sqrt();
    let force = 2e-3 * (TAU * f_s).powi(2);
    let got = s.amplitude[s.bin_of(f_s)];
    // 2 %: the step mean's sinc (1 − 1e-5 at 25 Hz) and the bearing's own small 1× force on the
    // same path, as for the modes' shaft lines
    assert!(
        (got / (accelerance * force) - 1.0).abs() < 0.02,
        "{got} vs {}",
        accelerance * force
    );
}

#[test]
fn the_low_frequency_background_has_its_rms_and_falls_as_a_first_order_low_pass() {
    let (fs, corner, level) = (5120.0, 20.0, 0.3);
    let rig = RigParams {
        lowfreq_rms_m_per_s2: level,
        lowfreq_corner_hz: corner,
        ..bare_rig()
    };
    let x = sensor("healthy", rig, fs, 8.0, 0.0);
    // 8 s hold 8·2π·20 ≈ 1000 correlation times: the RMS to ≈ 3 %
    assert!((rms(&x) / level - 1.0).abs() < 0.1, "rms {}", rms(&x));
    let seg = 2048;
    let s = welch(&x, fs, seg);
    // PSD ∝ 1/(1 + (f/f_c)²): 5 Hz against 200 Hz is (1 + 100)/(1 + 1/16) = 95 (19.8 dB)
    let ratio = psd(&s, 5.0, seg, fs) / psd(&s, 200.0, seg, fs);
    let want = 101.0 / (1.0 + 1.0 / 16.0);
    assert!(
        (10.0 * (ratio / want).log10()).abs() < 2.0,
        "ratio {ratio}, want {want}"
    );
}

#[test]
fn the_shaft_speed_fluctuates_by_its_rms_about_the_hosts_speed() {
    let (fs, level) = (2560.0, 0.01);
    let mut p = Params::default();
    p.rig.speed_fluctuation_rms = level;
    p.rig.speed_fluctuation_hz = 5.0;
    let inputs = Inputs::default();
    let mut sim = Simulation::new(ModelKind::RollingBearing, &p, &inputs, 0.0, None).unwrap();
    let cage_ratio = BearingGeometry::CHAPTER_1204.cage_ratio();
    let (mut last, mut dev) = (sim.outputs(&inputs).cage_angle, Vec::new());
    for _ in 0..(8.0 * fs) as usize {
        sim.do_step(&inputs, 1.0 / fs).unwrap();
        let a = sim.outputs(&inputs).cage_angle;
        let speed = (a - last).rem_euclid(TAU) * fs / cage_ratio;
        dev.push(speed / inputs.shaft_speed_rad_s - 1.0);
        last = a;
    }
    // three components, the slowest at 1.9 Hz: 8 s hold 15 of its periods, RMS to ≈ 5 %
    assert!((rms(&dev) / level - 1.0).abs() < 0.15, "rms {}", rms(&dev));
    let peak = dev.iter().fold(0.0f64, |m, d| m.max(d.abs()));
    assert!(
        peak <= 3.0 * level * (2.0f64 / 3.0).sqrt() + 1e-9,
        "peak {peak}"
    );
}

/// The BALL case's 2·BSF envelope line (around the 15 kHz resonance) and the walk's counts.
fn ball_line(rig: RigParams) -> (f64, Option<(u64, u64)>) {
    let fs = 51200.0;
    let mut p = Params::default();
    cases::case("BALL").unwrap().apply(&mut p);
    p.rig = rig;
    let inputs = Inputs::default();
    let mut sim = Simulation::new(ModelKind::RollingBearing, &p, &inputs, 0.0, None).unwrap();
    let mut x = Vec::new();
    for k in 0..(2.0 * fs) as usize {
        sim.do_step(&inputs, 1.0 / fs).unwrap();
        if k >= (0.05 * fs) as usize {
            x.push(sim.outputs(&inputs).sensor_ay);
        }
    }
    let opts = EnvelopeOptions {
        band: Some((11_000.0, 19_000.0)),
        ..EnvelopeOptions::default()
    };
    let e = envelope_spectrum(&x, fs, &opts).unwrap().spectrum;
    let two_bsf = 2.0 * BearingGeometry::CHAPTER_1204.defect_frequencies(25.0).bsf;
    let line = e.peak_in(0.99 * two_bsf, 1.01 * two_bsf).unwrap().amplitude;
    (line, sim.rig().wander().map(|w| w.counts()))
}

#[test]
fn with_a_wandering_spin_axis_a_ball_spall_strikes_at_the_fraction_of_passes_its_parameters_imply()
{
    let (fixed, none) = ball_line(RigParams::default());
    assert!(none.is_none());
    let rig = RigParams {
        ball_wander_rad: 3.0,
        ball_strike_halfangle_rad: 0.3,
        ..RigParams::default()
    };
    let (wandering, counts) = ball_line(rig);
    let (passes, strikes) = counts.unwrap();
    // 2·BSF = 115.8 passes a second: 2 s hold ≈ 230; a step of 3 rad per pass makes them
    // nearly independent, so the fraction scatters by √(p(1 − p)/230) ≈ 0.026 about
    // 2·0.3/π = 0.19: 0.08 is three of those.
    assert!((220..=240).contains(&passes), "{passes} passes");
    let fraction = strikes as f64 / passes as f64;
    assert!(
        (fraction - 0.6 / std::f64::consts::PI).abs() < 0.08,
        "{fraction}"
    );
    // A fifth of the strikes, irregularly: the 2·BSF line falls well below half its height.
    assert!(wandering < 0.5 * fixed, "2·BSF line {wandering} vs {fixed}");
}

#[test]
fn a_restored_state_of_a_running_rig_repeats_the_run_bit_for_bit() {
    use bearing_fmu::fmu::state_format::{self as state, RecordedState, Snapshot};
    let mut p = Params::default();
    cases::case("BALL").unwrap().apply(&mut p);
    p.rig = RigParams {
        modes: one_mode(2000.0, 0.05, 1.0),
        unbalance_kg_m: 1e-3,
        looseness_n: 1.0,
        force_psd_n2_per_hz: 1e-4,
        lowfreq_rms_m_per_s2: 0.1,
        speed_fluctuation_rms: 0.005,
        ball_wander_rad: 0.5,
        drive_carrier_level_m_per_s2: 0.05,
        mount: ModeParams {
            frequency_hz: 8.0,
            damping_ratio: 0.1,
            gain_per_kg: 0.02,
        },
        ..RigParams::default()
    };
    let inputs = Inputs::default();
    let mut sim = Simulation::new(ModelKind::RollingBearing, &p, &inputs, 0.0, None).unwrap();
    for _ in 0..500 {
        sim.do_step(&inputs, 1.0 / 51200.0).unwrap();
    }
    let snapshot = Snapshot {
        machine: RecordedState::StepComplete,
        values: bearing_fmu::model::Values {
            params: p.clone(),
            inputs,
            outputs: Default::default(),
        },
        experiment: Default::default(),
        simulation: Some(sim.clone()),
    };
    let bytes = state::serialize(ModelKind::RollingBearing, &snapshot).unwrap();
    let mut restored = state::deserialize(ModelKind::RollingBearing, &bytes)
        .unwrap()
        .simulation
        .unwrap();
    for _ in 0..500 {
        sim.do_step(&inputs, 1.0 / 51200.0).unwrap();
        restored.do_step(&inputs, 1.0 / 51200.0).unwrap();
        assert_eq!(
            sim.outputs(&inputs).sensor_ay.to_bits(),
            restored.outputs(&inputs).sensor_ay.to_bits()
        );
    }
    // A state of format 4 (before the rig) is refused, not misread; so is one of format 6
    // (before the drive's tones), one of format 7 (before the mount) and one of format 8
    // (before solver.keep_angles).
    for version in [4u16, 6, 7, 8] {
        let mut old = bytes.clone();
        old[8..10].copy_from_slice(&version.to_le_bytes());
        assert!(state::deserialize(ModelKind::RollingBearing, &old).is_err());
    }
}

#[test]
fn bearing_element_carries_the_rig_too() {
    // The element's contact force (the journal force's reaction) drives the same transfer path.
    let mut p = Params::default();
    cases::case("OR3").unwrap().apply(&mut p);
    p.rig = RigParams {
        modes: one_mode(4000.0, 0.03, 1.0),
        ..bare_rig()
    };
    let inputs = Inputs {
        journal_y_m: 3e-6,
        ..Inputs::default()
    };
    let mut sim = Simulation::new(ModelKind::BearingElement, &p, &inputs, 0.0, None).unwrap();
    let mut x = Vec::new();
    for _ in 0..5120 {
        sim.do_step(&inputs, 1.0 / 51200.0).unwrap();
        x.push(sim.outputs(&inputs).sensor_ay);
    }
    // the spall's force drops ring the mode: a signal, finite, and at its frequency
    assert!(x.iter().all(|v| v.is_finite()));
    assert!(rms(&x[1000..]) > 1e-3, "{}", rms(&x[1000..]));
    let s = welch(&x[1000..], 51200.0, 1024);
    let peak = s.peak_in(1000.0, 20000.0).unwrap().frequency_hz;
    assert!((peak / 4000.0 - 1.0).abs() < 0.05, "{peak}");
}
