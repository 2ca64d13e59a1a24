//! Automatic bearing diagnosis from an envelope spectrum.
//!
//! 1. Fault frequencies from the geometry and the shaft speed ([`BearingGeometry::defect_frequencies`]):
//!    outer race BPFO, inner race BPFI, ball 2·BSF (a ball spall strikes both races once per
//!    spin), cage FTF.
//! 2. Demodulation band: the fast kurtogram's most impulsive band among those wide enough to carry
//!    the third harmonic of the fastest fault frequency (or a band given by the user).
//! 3. Envelope spectrum of the cepstrally pre-whitened signal in that band (squared envelope by
//!    default), and a second one of the pre-whitened full band; each line is looked up in both and
//!    the stronger reading counts.
//! 4. Each expected line is searched within ±`slip_tolerance` (2 %: measured lines sit 0.1–0.8 %
//!    off the kinematic values) but never wider than half the distance to the nearest line of
//!    another fault family (for the chapter's bearing 2·BSF and BPFO are only 2.8 % apart).
//!    Strength = peak amplitude / median amplitude of the surrounding spectrum (the local noise
//!    floor), the search window itself excluded.
//! 5. Evidence per fault: the fundamental and its harmonics; sidebands ±f_s around BPFI (the
//!    inner-race spall enters the load zone once per turn), ±FTF around 2·BSF (the ball is carried
//!    by the cage). A fault is *detected* when its fundamental is strong and at least one more line
//!    (harmonic or sideband) supports it: a ball verdict always needs more than one line.
//! 6. Verdict: exactly one detected fault → that fault; several → `inconclusive` (all evidence is
//!    reported); none → `healthy` when the signal is not impulsive (kurtosis and the kurtogram's best
//!    spectral kurtosis below their limits) and no fault fundamental stands out, else `inconclusive`.

use super::envelope::{BandFilter, envelope, prewhiten, spectrum_of_envelope};
use super::indicators::{Indicators, band_energy, indicators};
use super::kurtogram::{Kurtogram, KurtogramOptions, kurtogram};
use super::spectrum::{SpectrumOptions, Window, amplitude_spectrum};
use super::{AnalysisError, AnalysisResult, Spectrum};
use crate::bearing::geometry::{BearingGeometry, DefectFrequencies};
use serde::Serialize;

/// Settings of [`diagnose`]; the defaults are the ones every test uses.
#[derive(Debug, Clone)]
pub struct DiagnoseOptions {
    /// Relative search half-width around each expected line (slip).
    pub slip_tolerance: f64,
    /// Harmonics examined per fault (including the fundamental).
    pub harmonics: usize,
    /// Demodulation band; `None`: the kurtogram chooses.
    pub band: Option<(f64, f64)>,
    /// Squared envelope (Randall) instead of the envelope.
    pub squared: bool,
    /// Cepstral pre-whitening before demodulation.
    pub prewhiten: bool,
    /// A fundamental counts when its strength (peak / local floor) reaches this.
    pub detect_strength: f64,
    /// A harmonic or sideband supports a fault when its strength reaches this.
    pub support_strength: f64,
    /// Above this kurtosis (3 for Gaussian noise) a signal is impulsive: never called healthy.
    pub healthy_max_kurtosis: f64,
    /// Above this spectral kurtosis in the best kurtogram band: never called healthy.
    pub healthy_max_spectral_kurtosis: f64,
    /// Deepest kurtogram level.
    pub kurtogram_max_level: usize,
}

impl Default for DiagnoseOptions {
    fn default() -> Self {
        DiagnoseOptions {
            slip_tolerance: 0.02,
            harmonics: 3,
            band: None,
            squared: true,
            prewhiten: true,
            detect_strength: 5.0,
            support_strength: 3.5,
            healthy_max_kurtosis: 4.0,
            healthy_max_spectral_kurtosis: 1.0,
            kurtogram_max_level: 6,
        }
    }
}

/// What was found at one expected line.
#[derive(Debug, Clone, Serialize)]
pub struct Line {
    /// "1x", "2x", … for harmonics; "1x-fs", "1x+ftf", … for sidebands.
    pub label: String,
    pub expected_hz: f64,
    /// Search window actually used.
    pub search_hz: [f64; 2],
    /// Interpolated frequency of the largest bin in the window.
    pub detected_hz: f64,
    pub amplitude: f64,
    /// amplitude / local noise floor.
    pub strength: f64,
    /// strength reached the threshold that applies to this line.
    pub significant: bool,
}

/// The evidence for one fault.
#[derive(Debug, Clone, Serialize)]
pub struct FaultEvidence {
    pub expected_hz: f64,
    /// The fundamental's detected frequency (present even when not significant).
    pub detected_hz: f64,
    /// The fundamental's strength.
    pub strength: f64,
    pub harmonics: Vec<Line>,
    pub sidebands: Vec<Line>,
    /// Significant lines, fundamental included.
    pub lines_significant: usize,
    pub detected: bool,
}

#[derive(Debug, Clone, Serialize)]
pub struct Faults {
    pub outer_race: FaultEvidence,
    pub inner_race: FaultEvidence,
    pub ball: FaultEvidence,
}

/// Evidence without pre-whitening, in its own kurtogram band.
#[derive(Debug, Clone, Serialize)]
pub struct CrossCheck {
    pub band_hz: [f64; 2],
    pub faults: Faults,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    Healthy,
    OuterRace,
    InnerRace,
    Ball,
    Inconclusive,
}

impl Verdict {
    pub fn as_str(self) -> &'static str {
        match self {
            Verdict::Healthy => "healthy",
            Verdict::OuterRace => "outer_race",
            Verdict::InnerRace => "inner_race",
            Verdict::Ball => "ball",
            Verdict::Inconclusive => "inconclusive",
        }
    }
}

/// Indicators reported with a diagnosis.
#[derive(Debug, Clone, Serialize)]
pub struct DiagnosisIndicators {
    pub rms: f64,
    pub peak: f64,
    pub crest_factor: f64,
    pub kurtosis: f64,
    pub skewness: f64,
    /// Kurtosis of the complex envelope in the demodulation band (kurtogram value).
    pub spectral_kurtosis: f64,
    /// Mean-square energy per band of the amplitude spectrum: `[lo_hz, hi_hz, energy]`.
    pub band_energies: Vec<[f64; 3]>,
}

/// The result of [`diagnose`].
#[derive(Debug, Clone, Serialize)]
pub struct Diagnosis {
    pub verdict: Verdict,
    pub faults: Faults,
    pub band_hz: [f64; 2],
    pub indicators: DiagnosisIndicators,
    pub shaft_hz: f64,
    pub frequencies_hz: FrequenciesHz,
    pub envelope: &'static str,
    /// One sentence per reason behind the verdict.
    pub reasons: Vec<String>,
    /// The same evidence read without pre-whitening (when pre-whitening is on): not used for
    /// the verdict, reported so that what pre-whitening removed is visible.
    pub without_prewhitening: Option<CrossCheck>,
    /// The envelope spectrum the evidence was read from (band-limited one), for plots.
    #[serde(skip)]
    pub envelope_spectrum: Spectrum,
    #[serde(skip)]
    pub kurtogram: Option<Kurtogram>,
}

#[derive(Debug, Clone, Copy, Serialize)]
pub struct FrequenciesHz {
    pub ftf: f64,
    pub bpfo: f64,
    pub bpfi: f64,
    pub bsf: f64,
    pub two_bsf: f64,
}

/// Local noise floor at `f`: the median amplitude over [f − w, f + w] outside the `exclude` window.
fn noise_floor(s: &Spectrum, f: f64, exclude: [f64; 2]) -> f64 {
    let w = (0.15 * f).max(40.0 * s.df());
    let lo = s.bin_of((f - w).max(s.df()));
    let hi = s.bin_of(f + w);
    let mut v: Vec<f64> = (lo..=hi)
        .filter(|&k| {
            let fk = k as f64 * s.df();
            fk < exclude[0] || fk > exclude[1]
        })
        .map(|k| s.amplitude[k])
        .collect();
    if v.is_empty() {
        return f64::MIN_POSITIVE;
    }
    v.sort_by(f64::total_cmp);
    v[v.len() / 2].max(f64::MIN_POSITIVE)
}

/// The search half-width for a line at `f`: ±tol·f, never more than half the distance to the
/// nearest entry of `others`, never less than two bins.
fn half_width(f: f64, tol: f64, others: &[f64], df: f64) -> f64 {
    let mut w = tol * f;
    for &o in others {
        let d = (o - f).abs();
        if d > 1e-9 {
            w = w.min(0.5 * d);
        }
    }
    w.max(2.0 * df)
}

/// Looks up a line in several spectra; the strongest reading wins.
fn look(spectra: &[&Spectrum], label: String, f: f64, hw: f64, threshold: f64) -> Line {
    let mut best: Option<Line> = None;
    for s in spectra {
        let window = [f - hw, f + hw];
        let Some(p) = s.peak_in(window[0], window[1]) else {
            continue;
        };
        let floor = noise_floor(s, f, window);
        let strength = p.amplitude / floor;
        if best.as_ref().is_none_or(|b| strength > b.strength) {
            best = Some(Line {
                label: label.clone(),
                expected_hz: f,
                search_hz: window,
                detected_hz: p.frequency_hz,
                amplitude: p.amplitude,
                strength,
                significant: strength >= threshold,
            });
        }
    }
    best.unwrap_or(Line {
        label,
        expected_hz: f,
        search_hz: [f - hw, f + hw],
        detected_hz: f,
        amplitude: 0.0,
        strength: 0.0,
        significant: false,
    })
}

/// Evidence for the three faults (outer race, inner race, ball) read from `spectra`.
fn collect_evidence(
    spectra: &[&Spectrum],
    f: &DefectFrequencies,
    shaft_hz: f64,
    opts: &DiagnoseOptions,
) -> [FaultEvidence; 3] {
    let two_bsf = 2.0 * f.bsf;
    let df = spectra[0].df();
    // Every fault line, for the neighbour rule.
    let families = [f.bpfo, f.bpfi, two_bsf];
    let all_lines: Vec<(usize, f64)> = (0..3)
        .flat_map(|fam| (1..=opts.harmonics).map(move |k| (fam, k as f64 * families[fam])))
        .collect();
    let neighbours = |fam: usize| -> Vec<f64> {
        all_lines
            .iter()
            .filter(|(g, _)| *g != fam)
            .map(|(_, v)| *v)
            .collect()
    };
    let evidence = |fam: usize, sidebands: &[(String, f64)]| -> FaultEvidence {
        let base = families[fam];
        let others = neighbours(fam);
        let wide = half_width(base, opts.slip_tolerance, &others, df);
        let first = look(spectra, "1x".into(), base, wide, opts.detect_strength);
        // Harmonics and sidebands follow the detected fundamental (slip scales every line of a
        // fault alike): they are searched narrowly around k·f1 and f1 ± offset.
        let f1 = if first.significant {
            first.detected_hz
        } else {
            base
        };
        let narrow = |f: f64| (0.005 * f).max(3.0 * df);
        let mut harmonics = vec![first];
        for k in 2..=opts.harmonics {
            let fk = k as f64 * f1;
            let hw = narrow(fk).min(half_width(fk, opts.slip_tolerance, &others, df));
            harmonics.push(look(
                spectra,
                format!("{k}x"),
                fk,
                hw,
                opts.support_strength,
            ));
        }
        let sbs: Vec<Line> = sidebands
            .iter()
            .map(|(label, off)| {
                let hw = (opts.slip_tolerance * off.abs())
                    .max(3.0 * df)
                    .min(0.5 * off.abs());
                look(spectra, label.clone(), f1 + off, hw, opts.support_strength)
            })
            .collect();
        FaultEvidence {
            expected_hz: base,
            detected_hz: harmonics[0].detected_hz,
            strength: harmonics[0].strength,
            lines_significant: 0,
            detected: false,
            harmonics,
            sidebands: sbs,
        }
    };
    let mut ev = [
        evidence(0, &[]),
        evidence(
            1,
            &[("1x-fs".into(), -shaft_hz), ("1x+fs".into(), shaft_hz)],
        ),
        evidence(2, &[("1x-ftf".into(), -f.ftf), ("1x+ftf".into(), f.ftf)]),
    ];
    // A line that another, stronger fault's pattern explains (its harmonics k·f1, with ±f_s
    // sidebands for the inner race or ±FTF for the ball) is no evidence of its own: an inner-race
    // spectrum is full of n·BPFI ± m·f_s lines that fall near other faults' frequencies.
    let mut order = [0usize, 1, 2];
    order.sort_by(|a, b| ev[*b].strength.total_cmp(&ev[*a].strength));
    let modulation = [0.0, shaft_hz, f.ftf];
    for (rank, &a) in order.iter().enumerate() {
        for &b in &order[..rank] {
            if !ev[b].detected {
                continue;
            }
            let f1 = ev[b].detected_hz;
            let pattern: Vec<f64> = (1..=opts.harmonics + 1)
                .flat_map(|k| (-2i32..=2).map(move |m| k as f64 * f1 + m as f64 * modulation[b]))
                .collect();
            let owner = ["outer_race", "inner_race", "ball"][b];
            for line in ev[a].harmonics.iter_mut().chain(ev[a].sidebands.iter_mut()) {
                let tol = (0.003 * line.detected_hz).max(2.0 * df);
                if line.significant && pattern.iter().any(|p| (p - line.detected_hz).abs() <= tol) {
                    line.significant = false;
                    line.label = format!("{} (explained by {owner})", line.label);
                }
            }
        }
        let e = &mut ev[a];
        let fundamental = e.harmonics[0].significant;
        let support = e.harmonics[1..]
            .iter()
            .chain(&e.sidebands)
            .filter(|l| l.significant)
            .count();
        e.lines_significant = if fundamental { 1 + support } else { 0 };
        e.detected = fundamental && support >= 1;
    }
    ev
}

/// Diagnoses a bearing from a vibration signal `x` sampled at `fs`.
pub fn diagnose(
    x: &[f64],
    fs: f64,
    geometry: &BearingGeometry,
    shaft_hz: f64,
    opts: &DiagnoseOptions,
) -> AnalysisResult<Diagnosis> {
    geometry.validate().map_err(AnalysisError)?;
    if !(shaft_hz.is_finite() && shaft_hz > 0.0) {
        return Err(AnalysisError(format!(
            "shaft speed {shaft_hz} Hz must be positive"
        )));
    }
    let f: DefectFrequencies = geometry.defect_frequencies(shaft_hz);
    let two_bsf = 2.0 * f.bsf;
    let h = opts.harmonics.max(1) as f64;
    let fmax = f.bpfi.max(f.bpfo).max(two_bsf);
    if (h + 1.0) * fmax >= fs / 2.0 {
        return Err(AnalysisError(format!(
            "fs = {fs} Hz is too low for {h} harmonics of {fmax:.1} Hz"
        )));
    }
    // The envelope spectrum must resolve FTF sidebands: at least 8 bins per FTF.
    let duration = x.len() as f64 / fs;
    if duration * f.ftf < 8.0 {
        return Err(AnalysisError(format!(
            "{duration:.3} s of signal is too short: the diagnosis needs at least {:.3} s (8 cage periods)",
            8.0 / f.ftf
        )));
    }
    let ind: Indicators = indicators(x);
    let white = if opts.prewhiten {
        prewhiten(x)
    } else {
        x.to_vec()
    };
    // Bands must carry the harmonics and the sidebands: wider than (harmonics + 1)·fmax.
    let kopts = KurtogramOptions {
        max_level: opts.kurtogram_max_level,
        min_bandwidth_hz: (h + 1.0) * fmax,
    };
    let kurt = kurtogram(&white, fs, &kopts)?;
    let band = opts.band.unwrap_or_else(|| kurt.best_band_hz());
    let sk = band_kurtosis(&kurt, band);
    let env_band = spectrum_of_envelope(
        &envelope(&white, fs, band, BandFilter::Fft, opts.squared)?,
        fs,
        None,
    )?;
    let env_full = spectrum_of_envelope(
        &envelope(&white, fs, (0.0, fs / 2.0), BandFilter::Fft, opts.squared)?,
        fs,
        None,
    )?;
    let spectra = [&env_band, &env_full];
    let [outer, inner, ball] = collect_evidence(&spectra, &f, shaft_hz, opts);
    // Cross-check without pre-whitening: reported, not used for the verdict (pre-whitening removes
    // discrete, strictly periodic components; what it removed is worth showing).
    let cross_check = if opts.prewhiten {
        let k_raw = kurtogram(x, fs, &kopts)?;
        let band_raw = opts.band.unwrap_or_else(|| k_raw.best_band_hz());
        let raw_band = spectrum_of_envelope(
            &envelope(x, fs, band_raw, BandFilter::Fft, opts.squared)?,
            fs,
            None,
        )?;
        let raw_full = spectrum_of_envelope(
            &envelope(x, fs, (0.0, fs / 2.0), BandFilter::Fft, opts.squared)?,
            fs,
            None,
        )?;
        let [o, i, b] = collect_evidence(&[&raw_band, &raw_full], &f, shaft_hz, opts);
        Some(CrossCheck {
            band_hz: [band_raw.0, band_raw.1],
            faults: Faults {
                outer_race: o,
                inner_race: i,
                ball: b,
            },
        })
    } else {
        None
    };

    let mut reasons = Vec::new();
    let detected: Vec<(Verdict, &FaultEvidence)> = [
        (Verdict::OuterRace, &outer),
        (Verdict::InnerRace, &inner),
        (Verdict::Ball, &ball),
    ]
    .into_iter()
    .filter(|(_, e)| e.detected)
    .collect();
    for (v, e) in &detected {
        reasons.push(format!(
            "{}: fundamental at {:.2} Hz (expected {:.2}) with strength {:.1}, {} significant lines",
            v.as_str(),
            e.detected_hz,
            e.expected_hz,
            e.strength,
            e.lines_significant
        ));
    }
    let impulsive =
        ind.kurtosis > opts.healthy_max_kurtosis || sk > opts.healthy_max_spectral_kurtosis;
    let lone = [
        ("outer_race", &outer),
        ("inner_race", &inner),
        ("ball", &ball),
    ]
    .into_iter()
    .filter(|(_, e)| e.harmonics[0].significant && !e.detected)
    .map(|(n, _)| n)
    .collect::<Vec<_>>();
    let verdict = match detected.len() {
        1 => detected[0].0,
        0 => {
            if impulsive {
                reasons.push(format!(
                    "no fault pattern, but the signal is impulsive (kurtosis {:.2}, spectral kurtosis {:.2} in {:.0}-{:.0} Hz)",
                    ind.kurtosis, sk, band.0, band.1
                ));
                Verdict::Inconclusive
            } else if !lone.is_empty() {
                reasons.push(format!(
                    "an unsupported fundamental line ({}): not enough for a verdict",
                    lone.join(", ")
                ));
                Verdict::Inconclusive
            } else {
                reasons.push(format!(
                    "no fault line stands out and the signal is not impulsive (kurtosis {:.2}, spectral kurtosis {:.2})",
                    ind.kurtosis, sk
                ));
                Verdict::Healthy
            }
        }
        _ => {
            reasons
                .push("more than one fault pattern: the evidence does not single one out".into());
            Verdict::Inconclusive
        }
    };

    if let Some(c) = &cross_check {
        for (name, e) in [
            ("outer_race", &c.faults.outer_race),
            ("inner_race", &c.faults.inner_race),
            ("ball", &c.faults.ball),
        ] {
            if e.detected && name != verdict.as_str() {
                reasons.push(format!(
                    "without pre-whitening ({:.0}-{:.0} Hz) lines fit the {name} pattern at {:.2} Hz (strength {:.1}, {} lines): discrete components that pre-whitening removes, not used for the verdict",
                    c.band_hz[0], c.band_hz[1], e.detected_hz, e.strength, e.lines_significant
                ));
            }
        }
    }
    let raw = amplitude_spectrum(
        x,
        fs,
        &SpectrumOptions {
            window: Window::Hann,
            ..Default::default()
        },
    )?;
    let edges = [0.0, 0.1, 0.25, 0.5, 1.0].map(|r: f64| r * fs / 2.0);
    let band_energies = edges
        .windows(2)
        .map(|w| [w[0], w[1], band_energy(&raw, w[0], w[1])])
        .collect();
    Ok(Diagnosis {
        verdict,
        faults: Faults {
            outer_race: outer,
            inner_race: inner,
            ball,
        },
        band_hz: [band.0, band.1],
        indicators: DiagnosisIndicators {
            rms: ind.rms,
            peak: ind.peak,
            crest_factor: ind.crest_factor,
            kurtosis: ind.kurtosis,
            skewness: ind.skewness,
            spectral_kurtosis: sk,
            band_energies,
        },
        shaft_hz,
        frequencies_hz: FrequenciesHz {
            ftf: f.ftf,
            bpfo: f.bpfo,
            bpfi: f.bpfi,
            bsf: f.bsf,
            two_bsf,
        },
        envelope: if opts.squared { "squared" } else { "envelope" },
        reasons,
        without_prewhitening: cross_check,
        envelope_spectrum: env_band,
        kurtogram: Some(kurt),
    })
}

/// The kurtogram value of the band `band` (its best match), or of the best band.
fn band_kurtosis(k: &Kurtogram, band: (f64, f64)) -> f64 {
    k.levels
        .iter()
        .flatten()
        .find(|b| (b.lo_hz - band.0).abs() < 1e-9 && (b.hi_hz - band.1).abs() < 1e-9)
        .map_or(k.best.kurtosis, |b| b.kurtosis)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::testdata::gaussian_noise as noise;
    use std::f64::consts::PI;

    /// Impulses at `rate` Hz ringing a 3 kHz resonance (5 % damping), amplitude-modulated by
    /// `1 + depth·cos(2π·f_mod·t)`, plus white noise of standard deviation `sigma`. Like real
    /// bearings (slip), each impact is jittered by up to ±1 % of the period: a strictly periodic
    /// train would be a set of discrete lines, which pre-whitening rightly removes.
    fn impulses(fs: f64, secs: f64, rate: f64, f_mod: f64, depth: f64, sigma: f64) -> Vec<f64> {
        let n = (fs * secs) as usize;
        let mut x: Vec<f64> = noise(n, 11).into_iter().map(|v| v * sigma).collect();
        let jitter = noise(n, 23);
        let wn = 2.0 * PI * 3000.0;
        let ring = (0.004 * fs) as usize;
        let mut k = 0;
        loop {
            let t0 = (k as f64 + 0.01 * jitter[k].clamp(-1.0, 1.0)) / rate;
            let i0 = (t0 * fs).ceil() as usize;
            if i0 >= n {
                break;
            }
            let a = 1.0 + depth * (2.0 * PI * f_mod * t0).cos();
            for (i, v) in x.iter_mut().enumerate().take((i0 + ring).min(n)).skip(i0) {
                let t = i as f64 / fs - t0;
                *v += a * (-0.05 * wn * t).exp() * (wn * t).sin();
            }
            k += 1;
        }
        x
    }

    const FS: f64 = 20000.0;
    const G: BearingGeometry = BearingGeometry::CHAPTER_1204;

    #[test]
    fn search_window_never_reaches_half_way_to_a_neighbouring_fault_line() {
        // The chapter's bearing at 25 Hz: 2·BSF = 115.76 Hz and BPFO = 118.99 Hz are 2.8 % apart;
        // ±2 % would overlap, so each window stops half way (1.61 Hz).
        let f = G.defect_frequencies(25.0);
        let w = half_width(f.bpfo, 0.02, &[2.0 * f.bsf, f.bpfi], 0.01);
        assert!((w - 0.5 * (f.bpfo - 2.0 * f.bsf)).abs() < 1e-12, "{w}");
        assert!(w < 0.02 * f.bpfo);
        // Far from any neighbour the slip tolerance applies.
        assert!((half_width(f.bpfi, 0.02, &[f.bpfo], 0.01) - 0.02 * f.bpfi).abs() < 1e-12);
    }

    #[test]
    fn impulses_at_bpfo_are_an_outer_race_fault() {
        let f = G.defect_frequencies(25.0);
        let x = impulses(FS, 4.0, f.bpfo, 0.0, 0.0, 0.3);
        let d = diagnose(&x, FS, &G, 25.0, &DiagnoseOptions::default()).unwrap();
        assert_eq!(d.verdict, Verdict::OuterRace, "{:?}", d.reasons);
        // The band chosen by the kurtogram contains the resonance.
        assert!(
            d.band_hz[0] <= 3000.0 && 3000.0 <= d.band_hz[1],
            "{:?}",
            d.band_hz
        );
    }

    #[test]
    fn impulses_at_bpfi_modulated_by_the_shaft_are_an_inner_race_fault() {
        let f = G.defect_frequencies(25.0);
        let x = impulses(FS, 4.0, f.bpfi, 25.0, 0.8, 0.3);
        let d = diagnose(&x, FS, &G, 25.0, &DiagnoseOptions::default()).unwrap();
        assert_eq!(d.verdict, Verdict::InnerRace, "{:?}", d.reasons);
        assert!(d.faults.inner_race.sidebands.iter().all(|l| l.significant));
    }

    #[test]
    fn impulses_at_two_bsf_modulated_by_the_cage_are_a_ball_fault() {
        // 2·BSF lies 2.8 % below BPFO: only the capped search windows keep them apart.
        let f = G.defect_frequencies(25.0);
        let x = impulses(FS, 4.0, 2.0 * f.bsf, f.ftf, 0.8, 0.3);
        let d = diagnose(&x, FS, &G, 25.0, &DiagnoseOptions::default()).unwrap();
        assert_eq!(d.verdict, Verdict::Ball, "{:?}", d.reasons);
        assert!(!d.faults.outer_race.harmonics[0].significant);
    }

    #[test]
    fn gaussian_noise_is_healthy() {
        let x = noise(80000, 5);
        let d = diagnose(&x, FS, &G, 25.0, &DiagnoseOptions::default()).unwrap();
        assert_eq!(d.verdict, Verdict::Healthy, "{:?}", d.reasons);
    }

    #[test]
    fn a_signal_shorter_than_eight_cage_turns_is_rejected() {
        let e = diagnose(&noise(10000, 1), FS, &G, 25.0, &DiagnoseOptions::default()).unwrap_err();
        assert!(e.0.contains("too short"), "{e}");
    }
}
