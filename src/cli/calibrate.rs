//! `bearing calibrate`: fits the rig around the bearing (docs/model.md "The rig around the
//! bearing") to a recording of a machine: its transfer path's modes (frequencies from the
//! smoothed spectrum's peaks, damping from their half-power bandwidths, gains from their
//! levels), its shaft lines (1–3×), its background and its sensor floor; then simulates the
//! healthy bearing with the fitted rig once and corrects the levels so that the simulated
//! spectrum's 1/3-octave band levels match the recording's. Writes a rig file (`--rig`).

use super::signal_input::{BearingArgs, SignalArgs};
use super::{CliError, CliResult};
use crate::analysis::calibration::{
    Psd, band_levels_db, line_amplitude, resonances, smoothed, third_octave_centres, welch_psd,
};
use crate::analysis::spectrum::{SpectrumOptions, Window, amplitude_spectrum};
use crate::bearing::geometry::BearingGeometry;
use crate::model::rig_file;
use crate::model::{Inputs, ModelKind, Params, Simulation};
use crate::rig::{MAX_MODES, ModeParams, Rig, RigParams};
use clap::Args as ClapArgs;
use std::f64::consts::TAU;
use std::path::PathBuf;

/// The arguments of `bearing calibrate`.
#[derive(ClapArgs, Debug)]
pub struct Args {
    /// The recording (healthy or any) of the machine.
    #[command(flatten)]
    pub signal: SignalArgs,
    /// The bearing and the shaft speed (--shaft-hz) of the recording.
    #[command(flatten)]
    pub bearing: BearingArgs,
    /// The recording's unit: m/s2 or g (9.80665 m/s2; the public bearing datasets store g).
    #[arg(long, default_value = "m/s2")]
    pub unit: String,
    /// Seconds of simulation for the level check (at most the recording's length).
    #[arg(long, default_value_t = 3.0)]
    pub check_duration: f64,
    /// The rig file to write (TOML).
    #[arg(long)]
    pub out: PathBuf,
}

/// How well a rig reproduces a recording: the simulated and recorded 1/3-octave band levels.
#[derive(Debug, Clone)]
pub struct Fit {
    /// The rig.
    pub rig: RigParams,
    /// `sensor.noise_rms` (m/s²).
    pub noise_rms: f64,
    /// Band centres (Hz).
    pub centres: Vec<f64>,
    /// Band level errors, simulated − recorded (dB).
    pub errors_db: Vec<f64>,
}

impl Fit {
    /// The median of |error| over the bands (dB).
    pub fn median_abs_error_db(&self) -> f64 {
        let mut e: Vec<f64> = self.errors_db.iter().map(|e| e.abs()).collect();
        e.sort_by(f64::total_cmp);
        e.get(e.len() / 2).copied().unwrap_or(f64::NAN)
    }
}

/// The Welch segment for the envelope: a power of two near fs/4 (≈ 4 Hz bins).
fn segment(fs: f64, len: usize) -> usize {
    ((fs / 4.0).max(256.0) as usize)
        .next_power_of_two()
        .min(len)
}

/// The band the fit works in: 10 Hz to 0.4 fs (below the acquisition's anti-alias roll-off).
fn band(fs: f64) -> (f64, f64) {
    (10.0, 0.4 * fs)
}

/// The modelled PSD of the background through `rig` plus the white floor, at `f`.
fn model_psd(rig: &Rig, p: &RigParams, floor_psd: f64, f: f64) -> f64 {
    let a = rig.accelerance(f);
    let lf = if p.lowfreq_rms_m_per_s2 > 0.0 {
        let fc = p.lowfreq_corner_hz;
        2.0 * p.lowfreq_rms_m_per_s2.powi(2)
            / (std::f64::consts::PI * fc)
            / (1.0 + (f / fc).powi(2))
    } else {
        0.0
    };
    a * a * p.force_psd_n2_per_hz + floor_psd + lf
}

/// The analytic fit of the rig to a recording's PSD and amplitude spectrum.
fn fit_analytic(x: &[f64], fs: f64, shaft_hz: f64) -> CliResult<(RigParams, f64, [f64; 3])> {
    let psd = welch_psd(x, fs, segment(fs, x.len()))?;
    let s = smoothed(&psd, 0.04, 3);
    let (_, hi) = band(fs);
    let in_band: Vec<f64> = psd
        .frequency_hz
        .iter()
        .zip(&s)
        .filter(|(f, _)| **f >= 200.0 && **f <= hi)
        .map(|(_, d)| *d)
        .collect();
    if in_band.is_empty() {
        return Err(CliError::Usage(
            "the recording's rate is too low to calibrate (it needs content above 200 Hz)".into(),
        ));
    }
    let mut sorted = in_band.clone();
    sorted.sort_by(f64::total_cmp);
    // the white floor: the quietest 2 % of the smoothed spectrum (the descent refines it)
    let floor_psd = sorted[sorted.len() / 50];
    let mut p = RigParams {
        resonator_gain: 0.0,
        force_psd_n2_per_hz: 1.0,
        ..RigParams::default()
    };
    // modes 1–3 from the strongest resonances above 200 Hz; mode 4 a frame mode below them
    let found = resonances(
        &psd,
        &s,
        floor_psd,
        (200.0, hi.min(20_000.0)),
        MAX_MODES - 1,
        1.25,
    );
    for (m, r) in p.modes.iter_mut().zip(&found) {
        let zeta =
            ((r.half_power_hz.1 - r.half_power_hz.0) / (2.0 * r.frequency_hz)).clamp(0.005, 0.25);
        *m = ModeParams {
            frequency_hz: r.frequency_hz,
            damping_ratio: zeta,
            gain_per_kg: 2.0 * zeta * (r.peak - floor_psd).max(0.0).sqrt(),
        };
    }
    p.modes[MAX_MODES - 1] = ModeParams {
        frequency_hz: (6.0 * shaft_hz).clamp(60.0, 400.0),
        damping_ratio: 0.05,
        gain_per_kg: 0.0,
    };
    // the gains, against each other (the modes' skirts overlap): three corrections at the peaks
    let peak_density = |f: f64| s[((f / psd.df()).round() as usize).min(s.len() - 1)];
    for _ in 0..3 {
        let rig = Rig::new(&p);
        let corrections: Vec<f64> = p
            .modes
            .iter()
            .take(found.len())
            .map(|m| {
                let want = (peak_density(m.frequency_hz) - floor_psd).max(1e-30);
                let got = (model_psd(&rig, &p, floor_psd, m.frequency_hz) - floor_psd).max(1e-30);
                (want / got).sqrt().clamp(0.2, 5.0)
            })
            .collect();
        for (m, c) in p.modes.iter_mut().zip(corrections) {
            m.gain_per_kg *= c;
        }
    }
    // the frame mode carries the shaft lines; the descent sets its gain
    p.modes[MAX_MODES - 1].gain_per_kg = 0.3
        * p.modes
            .iter()
            .map(|m| m.gain_per_kg)
            .fold(0.0, f64::max)
            .max(1e-3);
    // a low-frequency background at the floor's level to start from
    p.lowfreq_rms_m_per_s2 = (floor_psd * shaft_hz).sqrt().max(1e-6);
    p.lowfreq_corner_hz = (0.5 * shaft_hz).max(2.0);
    // shaft lines: 1×, 2×, 3× above their local floor (flat-top window: amplitude-true off a
    // bin)
    let opts = SpectrumOptions {
        window: Window::Flattop,
        ..SpectrumOptions::default()
    };
    let amp = amplitude_spectrum(x, fs, &opts)?;
    let lines = [1.0, 2.0, 3.0].map(|k| line_amplitude(&amp, k * shaft_hz, 0.02));
    Ok((p, floor_psd, lines))
}

/// The strongest mode scaled to 1 m/s² per N above resonance (a housing of ≈ 1 kg modal mass,
/// as the model's own outer race and resonator), the force PSD scaled the other way: the
/// absolute scale of path and force is not identifiable from a spectrum.
fn normalise(p: &mut RigParams) {
    let g_max = p.modes.iter().map(|m| m.gain_per_kg).fold(0.0, f64::max);
    if g_max > 0.0 {
        for m in p.modes.iter_mut() {
            m.gain_per_kg /= g_max;
        }
        p.force_psd_n2_per_hz *= g_max * g_max;
    }
}

/// The shaft-synchronous forces that give the recorded 1–3× line amplitudes `a` (m/s²)
/// through the path: looseness from 3× (its series decays by `looseness_decay`), unbalance
/// and misalignment from what is left at 1× and 2× (powers add: the phases are unrelated).
fn fit_shaft_forces(p: &mut RigParams, a: [f64; 3], shaft_hz: f64) {
    let rig = Rig::new(p);
    let force = |k: usize| a[k - 1] / rig.accelerance(k as f64 * shaft_hz).max(1e-30);
    let (f1, f2, f3) = (force(1), force(2), force(3));
    let d = p.looseness_decay;
    let loose = (f3 / (d * d)).min(f1).min(f2 / d);
    let w = TAU * shaft_hz;
    p.looseness_n = loose;
    p.unbalance_kg_m = (f1 * f1 - loose * loose).max(0.0).sqrt() / (w * w);
    p.misalignment_n = (f2 * f2 - (loose * d).powi(2)).max(0.0).sqrt();
}

/// The healthy bearing's own force on the housing (its ball-pass lines and their harmonics:
/// the varying compliance of the balls passing the load zone), as a force PSD on the Welch
/// grid of the fit's band. The path carries it to the sensor like the background, so it is what
/// makes the path's absolute scale identifiable: the background's force and the path's gain
/// trade off against each other, but the bearing's own force at the model's load is fixed.
struct OwnForce {
    frequency_hz: Vec<f64>,
    density_n2_per_hz: Vec<f64>,
    df: f64,
}

impl OwnForce {
    /// Simulates the healthy bearing through `rig`'s path with every other source off (no
    /// background, shaft forces or floor) and divides the sensor's PSD by the path's
    /// accelerance squared.
    fn estimate(
        geometry: &BearingGeometry,
        shaft_hz: f64,
        rig: &RigParams,
        fs: f64,
        duration: f64,
        segment: usize,
    ) -> CliResult<OwnForce> {
        let quiet = RigParams {
            force_psd_n2_per_hz: 0.0,
            lowfreq_rms_m_per_s2: 0.0,
            unbalance_kg_m: 0.0,
            misalignment_n: 0.0,
            looseness_n: 0.0,
            ..*rig
        };
        let y = simulate_healthy(geometry, shaft_hz, &quiet, 0.0, fs, duration)?;
        let psd = welch_psd(&y, fs, segment)?;
        let path = Rig::new(&quiet);
        let (lo, hi) = band(fs);
        let edge = 2f64.powf(1.0 / 6.0);
        let (frequency_hz, density_n2_per_hz) = psd
            .frequency_hz
            .iter()
            .zip(&psd.density)
            .filter(|(f, _)| **f >= lo / edge && **f < hi * edge)
            .map(|(&f, &d)| {
                let a = path.accelerance(f);
                (f, if a > 0.0 { d / (a * a) } else { 0.0 })
            })
            .unzip();
        Ok(OwnForce {
            frequency_hz,
            density_n2_per_hz,
            df: psd.df(),
        })
    }

    /// Whether through `p`'s path it alone exceeds the recorded power in some band: a healthy
    /// bearing's own vibration cannot be more than the sensor recorded, so the path is too
    /// strong for the model's load.
    fn exceeds_the_recording(&self, p: &RigParams, centres: &[f64], recorded_db: &[f64]) -> bool {
        let rig = Rig::new(p);
        let edge = 2f64.powf(1.0 / 6.0);
        centres
            .iter()
            .zip(recorded_db)
            .any(|(&c, &r)| self.band_power(&rig, c / edge, c * edge) > 10f64.powf(r / 10.0))
    }

    /// Its power through `rig`'s path between `lo` and `hi` (m²/s⁴).
    fn band_power(&self, rig: &Rig, lo: f64, hi: f64) -> f64 {
        self.frequency_hz
            .iter()
            .zip(&self.density_n2_per_hz)
            .filter(|(f, d)| **f >= lo && **f < hi && **d > 0.0)
            .map(|(&f, &d)| rig.accelerance(f).powi(2) * d * self.df)
            .sum()
    }
}

/// The analytic band levels (dB) of the rig's background through its path, the white floor
/// `floor_psd`, the recorded shaft lines (`lines`: (frequency, power)) and, once estimated, the
/// bearing's own force through the path; each band's background PSD averaged over 16
/// log-spaced points.
fn analytic_levels(
    p: &RigParams,
    floor_psd: f64,
    centres: &[f64],
    lines: &[(f64, f64)],
    own: Option<&OwnForce>,
) -> Vec<f64> {
    let rig = Rig::new(p);
    let edge = 2f64.powf(1.0 / 6.0);
    centres
        .iter()
        .map(|&c| {
            let (lo, hi) = (c / edge, c * edge);
            let own_power = own.map_or(0.0, |o| o.band_power(&rig, lo, hi));
            let mean: f64 = (0..16)
                .map(|i| {
                    model_psd(
                        &rig,
                        p,
                        floor_psd,
                        lo * (hi / lo).powf((f64::from(i) + 0.5) / 16.0),
                    )
                })
                .sum::<f64>()
                / 16.0;
            let line: f64 = lines
                .iter()
                .filter(|(f, _)| *f >= lo && *f < hi)
                .map(|(_, w)| w)
                .sum();
            10.0 * (mean * (hi - lo) + line + own_power).max(1e-300).log10()
        })
        .collect()
}

/// What the descent fits: the recording's band levels, its shaft lines (frequency, power) and
/// the highest frequency a mode may take.
struct Target {
    centres: Vec<f64>,
    recorded: Vec<f64>,
    lines: Vec<(f64, f64)>,
    top_hz: f64,
}

/// The misfit of analytic band levels: a Cauchy loss of the dB errors (scale 6 dB), which grows
/// for every error (so a band far off still pulls) but only logarithmically (so one band the
/// model cannot shape does not dominate the rest).
fn misfit(model: &[f64], recorded: &[f64]) -> f64 {
    model
        .iter()
        .zip(recorded)
        .map(|(m, r)| (1.0 + ((m - r) / 6.0).powi(2)).ln())
        .sum()
}

/// Refines the modes, the force level, the floor and the low-frequency background so that the
/// analytic band levels meet the recorded ones: coordinate descent in log space, 60 sweeps with
/// steps shrinking by 0.85 each.
fn refine_shape(
    p: &mut RigParams,
    floor_psd: &mut f64,
    target: &Target,
    peaks_hz: &[f64; MAX_MODES],
    own: Option<&OwnForce>,
) {
    let (centres, recorded, lines, top_hz) = (
        &target.centres,
        &target.recorded,
        &target.lines,
        target.top_hz,
    );
    const N: usize = 4 * 3 + 4;
    let get = |p: &RigParams, floor: f64| -> [f64; N] {
        let mut v = [0.0; N];
        for (k, m) in p.modes.iter().enumerate() {
            v[3 * k] = m.frequency_hz.ln();
            v[3 * k + 1] = m.damping_ratio.ln();
            v[3 * k + 2] = m.gain_per_kg.max(1e-6).ln();
        }
        v[12] = p.force_psd_n2_per_hz.max(1e-30).ln();
        v[13] = floor.max(1e-30).ln();
        v[14] = p.lowfreq_rms_m_per_s2.max(1e-6).ln();
        v[15] = p.lowfreq_corner_hz.ln();
        v
    };
    let put = |v: &[f64; N], p: &mut RigParams, floor: &mut f64| {
        for (k, m) in p.modes.iter_mut().enumerate() {
            m.frequency_hz = v[3 * k].exp().clamp(20.0, top_hz);
            m.damping_ratio = v[3 * k + 1].exp().clamp(0.003, 0.5);
            m.gain_per_kg = v[3 * k + 2].exp();
        }
        p.force_psd_n2_per_hz = v[12].exp();
        *floor = v[13].exp();
        p.lowfreq_rms_m_per_s2 = v[14].exp();
        p.lowfreq_corner_hz = v[15].exp().clamp(1.0, 2000.0);
    };
    let mut v = get(p, *floor_psd);
    // Each mode stays within a factor 1.25 of where the spectrum's peak put it (the frame mode
    // within 30–500 Hz): the band levels alone would let a housing mode slide down into the
    // low bands, where an impact would then ring.
    let anchors = peaks_hz.map(f64::ln);
    let keep = move |v: &mut [f64; N]| {
        for k in 0..MAX_MODES - 1 {
            let f0 = anchors[k];
            v[3 * k] = v[3 * k].clamp(f0 - 1.25f64.ln(), f0 + 1.25f64.ln());
        }
        let frame = 3 * (MAX_MODES - 1);
        v[frame] = v[frame].clamp(30f64.ln(), 500f64.ln());
    };
    let mut step = [0.3; N];
    for k in 0..4 {
        step[3 * k] = 0.05;
    }
    let cost = |v: &[f64; N]| {
        let mut q = *p;
        let mut f = 0.0;
        put(v, &mut q, &mut f);
        misfit(&analytic_levels(&q, f, centres, lines, own), recorded)
    };
    let mut best = cost(&v);
    for _ in 0..60 {
        for i in 0..N {
            for dir in [1.0, -1.0] {
                let mut t = v;
                t[i] += dir * step[i];
                keep(&mut t);
                let c = cost(&t);
                if c < best {
                    best = c;
                    v = t;
                    break;
                }
            }
        }
        for s in step.iter_mut() {
            *s *= 0.85;
        }
    }
    put(&v, p, floor_psd);
}

/// `sensor.ay` of the healthy bearing with `rig` at `fs`, `duration` s after a 0.2 s settle.
pub fn simulate_healthy(
    geometry: &BearingGeometry,
    shaft_hz: f64,
    rig: &RigParams,
    noise_rms: f64,
    fs: f64,
    duration: f64,
) -> CliResult<Vec<f64>> {
    let mut p = Params {
        n_balls: geometry.n_balls as i32,
        ball_diameter_m: geometry.ball_diameter_m,
        pitch_diameter_m: geometry.pitch_diameter_m,
        contact_angle_rad: geometry.contact_angle_rad,
        noise_rms_m_per_s2: noise_rms,
        ..Params::default()
    };
    p.rig = *rig;
    let inputs = Inputs {
        shaft_speed_rad_s: TAU * shaft_hz,
        ..Inputs::default()
    };
    let mut sim = Simulation::new(ModelKind::RollingBearing, &p, &inputs, 0.0, None)?;
    let settle = (0.2 * fs).round() as usize;
    let n = (duration * fs).round() as usize;
    let mut out = Vec::with_capacity(n);
    for k in 0..settle + n {
        sim.do_step(&inputs, 1.0 / fs)
            .map_err(|e| CliError::Usage(format!("the calibration run failed: {e}")))?;
        if k >= settle {
            out.push(sim.outputs(&inputs).sensor_ay);
        }
    }
    Ok(out)
}

/// Band levels of `x` at `fs` over the fit's band.
fn levels(x: &[f64], fs: f64, centres: &[f64]) -> CliResult<Vec<f64>> {
    let psd: Psd = welch_psd(x, fs, segment(fs, x.len()))?;
    Ok(band_levels_db(&psd, centres))
}

/// Fits a rig to `x` (m/s²) at `fs` of a machine with this bearing at `shaft_hz`: the analytic
/// fit, one simulation, a level correction, and a last simulation whose band errors the fit
/// reports.
pub fn fit(
    x: &[f64],
    fs: f64,
    geometry: &BearingGeometry,
    shaft_hz: f64,
    check_duration: f64,
) -> CliResult<Fit> {
    let (mut rig, mut floor_psd, lines) = fit_analytic(x, fs, shaft_hz)?;
    let (lo, hi) = band(fs);
    // bands at least ≈ 3 bins wide: a 1/3 octave is 0.23 of its centre
    let seg = segment(fs, x.len());
    let df = fs / seg as f64;
    let centres = third_octave_centres(lo.max(13.0 * df), hi);
    let target = Target {
        recorded: levels(x, fs, &centres)?,
        centres,
        lines: lines
            .iter()
            .enumerate()
            .map(|(k, a)| ((k + 1) as f64 * shaft_hz, 0.5 * a * a))
            .collect(),
        top_hz: hi,
    };
    let (centres, recorded) = (&target.centres, &target.recorded);
    let peaks_hz = rig.modes.map(|m| m.frequency_hz);
    refine_shape(&mut rig, &mut floor_psd, &target, &peaks_hz, None);
    normalise(&mut rig);
    fit_shaft_forces(&mut rig, lines, shaft_hz);
    let duration = check_duration.min(x.len() as f64 / fs).max(0.5);
    // The healthy bearing's own vibration through the path. Where its ball-pass lines alone
    // exceed the recording in some band, the path is weaker than the 1 m/s² per N `normalise`
    // assumed (and the background's force stronger): the descent runs again with them in the
    // analytic levels, which sets the path's scale too. The scale is the one at the model's
    // load (`load.*`'s defaults): a heavier bearing load and a weaker path give the same
    // spectrum.
    let own = OwnForce::estimate(geometry, shaft_hz, &rig, fs, duration, seg)?;
    if own.exceeds_the_recording(&rig, centres, recorded) {
        refine_shape(&mut rig, &mut floor_psd, &target, &peaks_hz, Some(&own));
        fit_shaft_forces(&mut rig, lines, shaft_hz);
    }
    let mut noise = (floor_psd * fs / 2.0).sqrt();
    let errors = |rig: &RigParams, noise: f64| -> CliResult<Vec<f64>> {
        let y = simulate_healthy(geometry, shaft_hz, rig, noise, fs, duration)?;
        let simulated = levels(&y, fs, centres)?;
        Ok(simulated.iter().zip(recorded).map(|(s, r)| s - r).collect())
    };
    let second = errors(&rig, noise)?;
    // Per mode: its band's error scales its gain; then the median error scales the force and
    // the floor together.
    let band_of = |f: f64| {
        centres
            .iter()
            .enumerate()
            .min_by(|a, b| {
                (a.1.ln() - f.ln())
                    .abs()
                    .total_cmp(&(b.1.ln() - f.ln()).abs())
            })
            .map(|(i, _)| i)
    };
    for m in rig.modes.iter_mut().take(MAX_MODES - 1) {
        if m.gain_per_kg > 0.0
            && let Some(i) = band_of(m.frequency_hz)
        {
            m.gain_per_kg *= 10f64.powf(-second[i] / 20.0).clamp(0.3, 3.0);
        }
    }
    let mut sorted = second.clone();
    sorted.sort_by(f64::total_cmp);
    let median = sorted.get(sorted.len() / 2).copied().unwrap_or(0.0);
    let k = 10f64.powf(-median / 10.0).clamp(0.01, 100.0);
    rig.force_psd_n2_per_hz *= k;
    noise *= k.sqrt();
    let last = errors(&rig, noise)?;
    Ok(Fit {
        rig,
        noise_rms: noise,
        centres: target.centres,
        errors_db: last,
    })
}

/// The rig file's variables of a fit, in table order.
pub fn assignments(f: &Fit) -> Vec<(String, f64)> {
    let mut values = crate::model::Values::default();
    values.params.rig = f.rig;
    values.params.noise_rms_m_per_s2 = f.noise_rms;
    crate::sweep::field::rig_variables()
        .into_iter()
        .filter(|n| *n != "rig.seed")
        .filter_map(|n| {
            let v = crate::model::variables::by_name(ModelKind::RollingBearing, n)?;
            match v.access {
                crate::model::variables::Access::Real { get, .. } => {
                    Some((n.to_string(), get(&values)))
                }
                crate::model::variables::Access::Integer { .. } => None,
            }
        })
        .collect()
}

/// Runs `bearing calibrate`.
pub fn run(args: Args) -> CliResult {
    let scale = match args.unit.as_str() {
        "m/s2" => 1.0,
        "g" => 9.80665,
        other => {
            return Err(CliError::Usage(format!(
                "--unit '{other}' is not m/s2 or g"
            )));
        }
    };
    if !(args.check_duration.is_finite() && args.check_duration > 0.0) {
        return Err(CliError::Usage(
            "--check-duration must be > 0 seconds".into(),
        ));
    }
    let sig = args.signal.read(4096)?;
    let (geometry, shaft_hz) = args.bearing.require()?;
    let x: Vec<f64> = sig.samples.iter().map(|v| v * scale).collect();
    let f = fit(&x, sig.fs, &geometry, shaft_hz, args.check_duration)?;
    let source = args
        .signal
        .file
        .file_name()
        .map_or(String::new(), |n| n.to_string_lossy().into_owned());
    let meta = [
        ("source", source),
        (
            "tool",
            format!(
                "bearing calibrate ({})",
                crate::sweep::dataset::TOOL_VERSION
            ),
        ),
        ("sample_rate_hz", format!("{}", sig.fs)),
        ("shaft_hz", format!("{shaft_hz}")),
        (
            "band_level_median_abs_error_db",
            format!("{:.2}", f.median_abs_error_db()),
        ),
    ];
    let text = rig_file::write(&meta, &assignments(&f));
    std::fs::write(&args.out, text).map_err(|error| CliError::Io {
        path: args.out.clone(),
        action: "cannot write",
        error,
    })?;
    super::print(&format!(
        "{}: rig fitted, 1/3-octave band levels within {:.2} dB (median |error| over {} bands)\n",
        args.out.display(),
        f.median_abs_error_db(),
        f.centres.len()
    ))
}
