//! The study's outputs: `summary.json` (numbers only: no timestamps, no paths), and one document
//! rendered twice, as `report.md` and as a self-contained `index.html`, with the figures beside.

use super::chapter::{self, CwtReading, Table33, Table34Row};
use super::measure::LineReading;
use super::{
    CaseResult, DETECTION_STRENGTH, NoisyResult, Setting, SpallSize, StudyError, figure_names,
};
use crate::analysis::io::write_atomic;
use crate::analysis::plot::{
    ScalogramStyle, Series, SpectrumStyle, plot_scalogram_panels, plot_spectrum_panels, plot_xy,
    save_plot,
};
use crate::bearing::fault::{FaultLocation, Spall, SpallProfile, SpallSpec};
use crate::model::cases::preset;
use crate::model::{Inputs, ModelKind, Simulation};
use serde::Serialize;
use std::f64::consts::PI;
use std::path::Path;

/// One row of the Table 3.3 analogue.
#[derive(Debug, Clone, Serialize)]
pub struct Table33Row {
    /// The line (`FTF`, `BPFO`, `BPFI`, …).
    pub line: &'static str,
    /// Eq. 3.27 for the geometry at the run's speed (Hz).
    pub theory_hz: f64,
    /// The chapter's Table 3.3 value, where it gives one.
    pub chapter_hz: Option<f64>,
    /// The cases the line was read in, and the detected frequency in each.
    pub cases: Vec<&'static str>,
    /// The detected frequency in each of `cases` (Hz).
    pub detected_hz: Vec<f64>,
    /// Line over its local floor in each case (≥ 5: distinct).
    pub strength: Vec<f64>,
    /// Whether the line was found in each case: strength ≥ [`DETECTION_STRENGTH`]; below, the
    /// detected frequency is only the largest point of the search window.
    pub found: Vec<bool>,
    /// Over the lines found (`None`: none found).
    pub max_relative_error: Option<f64>,
}

/// Severity against spall width for one race.
#[derive(Debug, Clone, Serialize)]
pub struct TrendSeries {
    /// The race's three sizes, smallest first (`OR1`–`OR3` or `IR1`–`IR3`).
    pub cases: Vec<&'static str>,
    /// Their spall widths W (m).
    pub widths_m: Vec<f64>,
    /// The fault line in the envelope spectrum (m/s²).
    pub envelope_amplitude_m_s2: Vec<f64>,
    /// The fault line in the raw FFT (m/s²).
    pub fft_amplitude_m_s2: Vec<f64>,
    /// RMS of sensor.ay (m/s²).
    pub rms_m_s2: Vec<f64>,
    /// Kurtosis of sensor.ay.
    pub kurtosis: Vec<f64>,
    /// The measured entry–exit interval (s; NaN where there is none).
    pub entry_exit_s: Vec<f64>,
    /// W / (r_o ω_c).
    pub passage_theory_s: Vec<f64>,
    /// The burst interval T (s; NaN where none was found).
    pub burst_interval_s: Vec<f64>,
    /// Whether the envelope line grows strictly with the size.
    pub envelope_amplitude_rises: bool,
    /// Whether the FFT line grows strictly with the size.
    pub fft_amplitude_rises: bool,
    /// Whether the RMS grows strictly with the size.
    pub rms_rises: bool,
    /// Whether the entry–exit interval grows strictly with the size.
    pub entry_exit_rises: bool,
    /// Largest relative spread of T over the three sizes; None when T was not found for one of
    /// them (a spread of the others would read as agreement).
    pub burst_interval_spread: Option<f64>,
}

/// The severity trend of both races (the chapter's claims are about it).
#[derive(Debug, Clone, Serialize)]
pub struct Trend {
    /// OR1–OR3.
    pub outer_race: TrendSeries,
    /// IR1–IR3.
    pub inner_race: TrendSeries,
}

/// One place where the model departs from the chapter, as facts.
#[derive(Debug, Clone, Serialize)]
pub struct Difference {
    /// What it concerns (a parameter, a formula, a reading).
    pub topic: &'static str,
    /// What the chapter has.
    pub chapter: String,
    /// What the model uses instead.
    pub used: String,
    /// What that changes in the results.
    pub consequence: String,
}

/// The chapter's numbers, as quoted.
#[derive(Debug, Clone, Serialize)]
pub struct ChapterQuotes {
    /// Where they come from ([`super::chapter::SOURCE`]).
    pub source: &'static str,
    /// Table 3.3.
    pub table_3_3: Table33,
    /// Table 3.4.
    pub table_3_4: Vec<Table34Row>,
    /// The CWT intervals of Figures 3.9, 3.12, 3.15 and 3.18.
    pub cwt_intervals: Vec<CwtReading>,
}

/// Everything `summary.json` holds.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    /// What the runs share.
    pub setting: Setting,
    /// The eight cases, in Table 3.2's order.
    pub cases: Vec<CaseResult>,
    /// The same cases with sensor noise (empty when the variant was not run).
    pub noisy_variant: Vec<NoisyResult>,
    /// The Table 3.3 analogue: each characteristic line as detected.
    pub table_3_3: Vec<Table33Row>,
    /// Severity against size.
    pub trend: Trend,
    /// Where the model departs from the chapter.
    pub differences_from_chapter: Vec<Difference>,
    /// The chapter's own numbers.
    pub chapter: ChapterQuotes,
}

fn find<'a>(cases: &'a [CaseResult], name: &str) -> &'a CaseResult {
    cases
        .iter()
        .find(|c| c.name == name)
        .unwrap_or_else(|| panic!("case {name} is in Table 3.2"))
}

fn rising(v: &[f64]) -> bool {
    v.windows(2).all(|w| w[1] > w[0])
}

fn extra_line(c: &CaseResult, label: &str) -> (&'static str, LineReading) {
    let l = c
        .envelope_lines
        .iter()
        .find(|l| l.label == label)
        .unwrap_or_else(|| panic!("{} has an envelope line {label}", c.name));
    (c.name, l.line)
}

/// Lines read in named cases.
type Readings = Vec<(&'static str, LineReading)>;

fn table_3_3(s: &Setting, cases: &[CaseResult]) -> Vec<Table33Row> {
    let f = s.frequencies_hz;
    let ball = find(cases, "BALL");
    let fault = |names: [&str; 3]| {
        names
            .map(|n| {
                let c = find(cases, n);
                (c.name, c.envelope_line)
            })
            .to_vec()
    };
    let rows: [(&str, f64, Option<f64>, Readings); 5] = [
        ("FTF", f.ftf, None, vec![extra_line(ball, "FTF")]),
        (
            "BPFO",
            f.bpfo,
            Some(chapter::TABLE_3_3.bpfo_hz),
            fault(["OR1", "OR2", "OR3"]),
        ),
        (
            "BPFI",
            f.bpfi,
            Some(chapter::TABLE_3_3.bpfi_hz),
            fault(["IR1", "IR2", "IR3"]),
        ),
        (
            "BSF",
            f.bsf,
            Some(chapter::TABLE_3_3.bsf_hz),
            vec![extra_line(ball, "BSF")],
        ),
        (
            "2×BSF",
            f.two_bsf,
            None,
            vec![(ball.name, ball.envelope_line)],
        ),
    ];
    rows.into_iter()
        .map(|(line, theory, ch, det)| Table33Row {
            line,
            theory_hz: theory,
            chapter_hz: ch,
            cases: det.iter().map(|d| d.0).collect(),
            detected_hz: det.iter().map(|d| d.1.detected_hz).collect(),
            strength: det.iter().map(|d| d.1.strength).collect(),
            found: det.iter().map(|d| found(&d.1)).collect(),
            max_relative_error: det
                .iter()
                .filter(|d| found(&d.1))
                .map(|d| d.1.relative_error.abs())
                .reduce(f64::max),
        })
        .collect()
}

/// A line reading counts as found at [`DETECTION_STRENGTH`] over its local floor.
fn found(l: &LineReading) -> bool {
    l.strength >= DETECTION_STRENGTH
}

fn trend_series(cases: &[CaseResult], names: [&'static str; 3]) -> TrendSeries {
    let cs: Vec<&CaseResult> = names.iter().map(|n| find(cases, n)).collect();
    let get = |g: &dyn Fn(&CaseResult) -> f64| cs.iter().map(|c| g(c)).collect::<Vec<f64>>();
    let env = get(&|c| c.envelope_line.amplitude_m_s2);
    let fft = get(&|c| c.fft_line.amplitude_m_s2);
    let rms = get(&|c| c.severity.rms_m_s2);
    let ee = get(&|c| c.entry_exit.map_or(f64::NAN, |e| e.measured_s));
    let t = get(&|c| c.burst_interval.interval_s.unwrap_or(f64::NAN));
    let t_mean = t.iter().sum::<f64>() / t.len() as f64;
    TrendSeries {
        cases: names.to_vec(),
        widths_m: get(&|c| c.width_m),
        envelope_amplitude_rises: rising(&env),
        fft_amplitude_rises: rising(&fft),
        rms_rises: rising(&rms),
        entry_exit_rises: rising(&ee),
        burst_interval_spread: t.iter().all(|v| v.is_finite()).then(|| {
            t.iter()
                .map(|v| ((v - t_mean) / t_mean).abs())
                .fold(0.0, f64::max)
        }),
        envelope_amplitude_m_s2: env,
        fft_amplitude_m_s2: fft,
        rms_m_s2: rms,
        kurtosis: get(&|c| c.severity.kurtosis),
        entry_exit_s: ee,
        passage_theory_s: get(&|c| c.entry_exit.map_or(f64::NAN, |e| e.theory_s)),
        burst_interval_s: t,
    }
}

fn spread_text(spread: Option<f64>) -> String {
    spread.map_or("(not found for every size)".into(), |x| {
        format!("{:.2} %", x * 100.0)
    })
}

fn yes_no(b: bool) -> &'static str {
    if b { "yes" } else { "no" }
}

fn differences(
    s: &Setting,
    cases: &[CaseResult],
    trend: &Trend,
) -> Result<Vec<Difference>, StudyError> {
    let c31 = &chapter::TABLE_3_1;
    let chapter_params = preset("chapter").expect("the chapter preset exists");
    let sim = Simulation::new(
        ModelKind::RollingBearing,
        &chapter_params,
        &Inputs::default(),
        0.0,
        None,
    )?;
    let chapter_resonance = sim
        .linear_modes(&Inputs::default())
        .1
        .into_iter()
        .fold(0.0, f64::max);
    let alone = |k: f64, m: f64| (k / m).sqrt() / (2.0 * PI);
    let p = &s.params;
    let ball = Spall::new(
        &s.geometry,
        &SpallSpec {
            location: FaultLocation::Ball(0),
            width_m: find(cases, "BALL").width_m,
            depth_m: find(cases, "BALL").depth_m,
            angle_rad: p.fault_angle_rad,
            profile: SpallProfile::Rectangular,
        },
    )
    .expect("a ball spall");
    let ball_t = &find(cases, "BALL").burst_interval;
    let (or, ir) = (&trend.outer_race, &trend.inner_race);
    Ok(vec![
        Difference {
            topic: "contact stiffness K",
            chapter: format!("K_h = {:.3e} \"N/m\" (Table 3.1)", c31.contact_stiffness_printed),
            used: format!(
                "K = {:.4e} N/m^1.5 from geometry and material (Harris/Hamrock, docs/model.md §3)",
                s.contact_stiffness_n_per_m1_5
            ),
            consequence: format!(
                "the chapter's value is off by units (its formula works in N/mm^1.5 with curvatures in 1/mm); taken as N/m^1.5 it would be {:.2e} times too soft",
                s.contact_stiffness_n_per_m1_5 / c31.contact_stiffness_printed
            ),
        },
        Difference {
            topic: "outer race (housing) stiffness",
            chapter: format!("k_o = {:.3e} N/m", c31.outer_stiffness_n_per_m),
            used: format!("k_o = {:.3e} N/m (read as N/mm)", p.outer.stiffness_n_per_m),
            consequence: format!(
                "√(k_o/m_o)/2π = {:.0} Hz instead of {:.0} Hz (the coupled housing modes are near 2 kHz)",
                alone(p.outer.stiffness_n_per_m, p.outer.mass_kg),
                alone(c31.outer_stiffness_n_per_m, p.outer.mass_kg)
            ),
        },
        Difference {
            topic: "unit resonator",
            chapter: format!(
                "k_r = {:.3e} N/m, c_r = {} N s/m: {:.0} Hz alone, {:.0} Hz on the housing (the `chapter` preset)",
                c31.resonator_stiffness_n_per_m,
                c31.resonator_damping_ns_per_m,
                alone(c31.resonator_stiffness_n_per_m, p.resonator.mass_kg),
                chapter_resonance
            ),
            used: format!(
                "k_r = {:.4e} N/m, c_r = {} N s/m: resonance {:.0} Hz on the housing",
                p.resonator.stiffness_n_per_m, p.resonator.damping_ns_per_m, s.resonance_hz
            ),
            consequence: format!(
                "the intended 15 kHz resonance is kept; the envelope band is {:.0}–{:.0} Hz around it",
                s.band_hz[0], s.band_hz[1]
            ),
        },
        Difference {
            topic: "ball spin frequency",
            chapter: format!(
                "BSF = {} Hz (Table 3.3); its simulated line {} Hz (Table 3.4)",
                chapter::TABLE_3_3.bsf_hz,
                chapter::table_3_4("BALL").map_or(f64::NAN, |r| r.simulated_hz)
            ),
            used: format!(
                "BSF = {:.3} Hz from eq. 3.27(c) with the chapter's geometry; the ball line is 2×BSF = {:.3} Hz",
                s.frequencies_hz.bsf, s.frequencies_hz.two_bsf
            ),
            consequence: format!(
                "57.438 is a typo: eq. 3.27(c) gives {:.3} Hz; 58.59 Hz is {:.0} × 1.953125 Hz, the bin nearest {:.2} Hz on the grid of a 0.512 s record (docs/model.md §6)",
                s.frequencies_hz.bsf,
                (s.frequencies_hz.bsf * 0.512).round(),
                s.frequencies_hz.bsf
            ),
        },
        Difference {
            topic: "ball-fault switch (eq. 3.20)",
            chapter: "garbled: its outer-race depth exceeds the inner one, against its own text".into(),
            used: format!(
                "spall faces the inner race at spin angle 0 and the outer at π, each within ±{:.4} rad; depths felt min(D, C_dr + C_di) = {:.2} µm (inner), min(D, C_dr − C_do) = {:.2} µm (outer)",
                ball.half_angle,
                ball.depth_inner_m * 1e6,
                ball.depth_outer_m * 1e6
            ),
            consequence: match (&ball_t.matches, ball_t.interval_s) {
                (Some(m), Some(t)) => format!(
                    "the ball's bursts repeat at T = {:.2} ms, nearest {m} (the chapter reads {:.1} ms)",
                    t * 1e3,
                    chapter::cwt_reading("BALL").map_or(f64::NAN, |r| r.simulated_s * 1e3)
                ),
                _ => "no burst period found in the ball case".into(),
            },
        },
        Difference {
            topic: "slip",
            chapter: format!(
                "φ_slip of {}–{} rad drawn with rand inside the equations of motion",
                c31.slip_range_rad.0, c31.slip_range_rad.1
            ),
            used: format!(
                "φ_slip = {} rad, seed {}: each ball redrawn once per cage turn on the unloaded side (ChaCha8)",
                s.slip_amplitude_rad, s.slip_seed
            ),
            consequence: "deterministic and repeatable: two runs give identical numbers".into(),
        },
        Difference {
            topic: "shaft speed",
            chapter: format!("\"ω_s = {} rad/s²\"", c31.shaft_speed_printed),
            used: format!("ω_s = 2π·{} rad/s (1500 rpm)", s.shaft_hz),
            consequence: "unit slip: Table 3.3 is at 1500 rpm".into(),
        },
        Difference {
            topic: "severity trend (amplitude)",
            chapter: format!("\"{}\" (§3.4.2, Table 3.4)", chapter::AMPLITUDE_CLAIM),
            used: format!(
                "envelope line amplitude rises with W: outer {} ({}), inner {} ({}); raw FFT line: outer {}, inner {}; RMS: outer {}, inner {}",
                yes_no(or.envelope_amplitude_rises),
                fmt_list(&or.envelope_amplitude_m_s2),
                yes_no(ir.envelope_amplitude_rises),
                fmt_list(&ir.envelope_amplitude_m_s2),
                yes_no(or.fft_amplitude_rises),
                yes_no(ir.fft_amplitude_rises),
                yes_no(or.rms_rises),
                yes_no(ir.rms_rises)
            ),
            consequence: if or.envelope_amplitude_rises && ir.envelope_amplitude_rises {
                "agrees with the chapter's claim in the envelope spectrum".into()
            } else {
                "does not agree with the chapter's claim in every case: see the trend table".into()
            },
        },
        Difference {
            topic: "severity trend (CWT interval)",
            chapter: format!("\"{}\" (§3.4.2), yet T1 = T2 = T3", chapter::INTERVAL_CLAIM),
            used: format!(
                "burst interval T varies by at most {} (outer) and {} (inner) over the sizes; the entry–exit interval rises with W: outer {}, inner {}",
                spread_text(or.burst_interval_spread),
                spread_text(ir.burst_interval_spread),
                yes_no(or.entry_exit_rises),
                yes_no(ir.entry_exit_rises)
            ),
            consequence: "T is set by kinematics (1/BPFO, 1/BPFI); what grows with the fault is the entry–exit interval W/(r_o ω_c) inside each burst".into(),
        },
    ])
}

fn fmt_list(v: &[f64]) -> String {
    v.iter().map(|x| sig(*x)).collect::<Vec<_>>().join(" → ")
}

/// Assembles the summary from the case results.
/// The summary of the runs: the Table 3.3 analogue, the trends and the differences from the
/// chapter computed from `cases`.
pub fn summary(
    setting: Setting,
    cases: Vec<CaseResult>,
    noisy_variant: Vec<NoisyResult>,
) -> Result<Summary, StudyError> {
    let trend = Trend {
        outer_race: trend_series(&cases, ["OR1", "OR2", "OR3"]),
        inner_race: trend_series(&cases, ["IR1", "IR2", "IR3"]),
    };
    let differences_from_chapter = differences(&setting, &cases, &trend)?;
    Ok(Summary {
        table_3_3: table_3_3(&setting, &cases),
        trend,
        differences_from_chapter,
        chapter: ChapterQuotes {
            source: chapter::SOURCE,
            table_3_3: chapter::TABLE_3_3,
            table_3_4: chapter::TABLE_3_4.to_vec(),
            cwt_intervals: chapter::CWT_READINGS.to_vec(),
        },
        setting,
        cases,
        noisy_variant,
    })
}

/// The trend figures: line amplitude vs W, and entry–exit interval vs W/(r_o ω_c).
pub const TREND_FIGURES: [&str; 2] = ["trend_amplitude.png", "trend_interval.png"];

/// Draws [`TREND_FIGURES`] into `dir`.
pub fn draw_trend(s: &Summary, dir: &Path) -> Result<(), StudyError> {
    let mm = |v: &[f64]| v.iter().map(|w| w * 1e3).collect::<Vec<_>>();
    let pts = |x: &[f64], y: &[f64]| x.iter().copied().zip(y.iter().copied()).collect::<Vec<_>>();
    let (or, ir) = (&s.trend.outer_race, &s.trend.inner_race);
    let series = |label: &str, points: Vec<(f64, f64)>| Series {
        label: label.into(),
        points,
        line: true,
        markers: true,
    };
    save_plot(&dir.join(TREND_FIGURES[0]), |o| {
        plot_xy(
            o,
            "Fault-line amplitude (envelope spectrum) against spall width",
            "spall width W (mm)",
            "envelope line amplitude (m/s²)",
            &[
                series(
                    "outer race, BPFO (OR1–OR3)",
                    pts(&mm(&or.widths_m), &or.envelope_amplitude_m_s2),
                ),
                series(
                    "inner race, BPFI (IR1–IR3)",
                    pts(&mm(&ir.widths_m), &ir.envelope_amplitude_m_s2),
                ),
            ],
        )
    })?;
    let ms = |v: &[f64]| v.iter().map(|t| t * 1e3).collect::<Vec<_>>();
    let lo = or
        .passage_theory_s
        .iter()
        .chain(&ir.passage_theory_s)
        .copied()
        .fold(f64::INFINITY, f64::min);
    let hi = or
        .passage_theory_s
        .iter()
        .chain(&ir.passage_theory_s)
        .copied()
        .fold(0.0, f64::max);
    save_plot(&dir.join(TREND_FIGURES[1]), |o| {
        plot_xy(
            o,
            "Entry–exit interval (per-ball loads) against W/(r_o ω_c)",
            "W / (r_o ω_c) (ms)",
            "measured entry–exit interval (ms)",
            &[
                series(
                    "outer race (OR1–OR3)",
                    pts(&ms(&or.passage_theory_s), &ms(&or.entry_exit_s)),
                ),
                series(
                    "inner race (IR1–IR3)",
                    pts(&ms(&ir.passage_theory_s), &ms(&ir.entry_exit_s)),
                ),
                Series {
                    label: "measured = W/(r_o ω_c)".into(),
                    points: vec![(lo * 1e3, lo * 1e3), (hi * 1e3, hi * 1e3)],
                    line: true,
                    markers: false,
                },
            ],
        )
    })?;
    Ok(())
}

/// The side-by-side figures of one race: its three sizes on the same axes, as the chapter's
/// Figures 3.11/3.12 (outer race: FFT, CWT) and 3.14/3.15 (inner race), with the envelope
/// spectra beside.
pub struct SideBySide {
    /// The race's three sizes.
    pub cases: [&'static str; 3],
    /// `outer race` or `inner race`.
    pub race: &'static str,
    /// The chapter's figures they correspond to.
    pub chapter_figures: &'static str,
    /// FFT, envelope spectrum, scalogram.
    pub files: [&'static str; 3],
}

/// The outer race's and the inner race's.
pub const SIDE_BY_SIDE: [SideBySide; 2] = [
    SideBySide {
        cases: ["OR1", "OR2", "OR3"],
        race: "outer race",
        chapter_figures: "Figures 3.11 (FFT) and 3.12 (CWT)",
        files: [
            "outer_race_fft.png",
            "outer_race_envelope.png",
            "outer_race_scalogram.png",
        ],
    },
    SideBySide {
        cases: ["IR1", "IR2", "IR3"],
        race: "inner race",
        chapter_figures: "Figures 3.14 (FFT) and 3.15 (CWT)",
        files: [
            "inner_race_fft.png",
            "inner_race_envelope.png",
            "inner_race_scalogram.png",
        ],
    },
];

/// Which spectrum of a case's figure data a side-by-side figure shows.
type PickSpectrum = dyn Fn(&super::CasePlots) -> &crate::analysis::Spectrum;

fn draw_side_by_side(s: &Summary, dir: &Path) -> Result<(), StudyError> {
    let st = &s.setting;
    let f = &st.frequencies_hz;
    for sbs in &SIDE_BY_SIDE {
        let cases: Vec<&CaseResult> = sbs.cases.iter().map(|n| find(&s.cases, n)).collect();
        let plots = cases
            .iter()
            .map(|c| {
                c.plots
                    .as_deref()
                    .ok_or_else(|| StudyError::Internal(format!("case {}: no figure data", c.name)))
            })
            .collect::<Result<Vec<_>, StudyError>>()?;
        let titles: Vec<String> = cases
            .iter()
            .zip("abc".chars())
            .map(|(c, k)| format!("({k}) {}", case_heading(c)))
            .collect();
        let location = cases[0].location;
        let loc = match location {
            "inner_race" => 2,
            _ => 1,
        };
        let marks = super::markers(f, st.shaft_hz, super::SPECTRUM_F_MAX_HZ);
        let side = super::sidebands(f, st.shaft_hz, loc, super::SPECTRUM_F_MAX_HZ);
        let panels = |pick: &PickSpectrum, what: &str| {
            plots
                .iter()
                .zip(&titles)
                .map(|(p, t)| (pick(p), format!("{t}: {what}")))
                .collect::<Vec<_>>()
        };
        let spectra: [(_, &PickSpectrum, _, _, _); 2] = [
            (
                sbs.files[0],
                &|p| &p.fft,
                "FFT",
                "amplitude (dB re 1 m/s²)",
                Some(super::FFT_DB_RANGE),
            ),
            (
                sbs.files[1],
                &|p| &p.envelope,
                "envelope spectrum",
                "envelope amplitude (m/s²)",
                None,
            ),
        ];
        for (file, pick, what, y_desc, db_range) in spectra {
            save_plot(&dir.join(file), |o| {
                plot_spectrum_panels(
                    o,
                    &panels(pick, what),
                    y_desc,
                    &marks,
                    super::SPECTRUM_F_MAX_HZ,
                    &SpectrumStyle {
                        sidebands: side.clone(),
                        db_range,
                    },
                )
            })?;
        }
        let cwts: Vec<_> = plots
            .iter()
            .zip(&titles)
            .map(|(p, t)| (&p.scalogram, format!("{t}: sym12 scalogram")))
            .collect();
        save_plot(&dir.join(sbs.files[2]), |o| {
            plot_scalogram_panels(
                o,
                &cwts,
                st.sample_rate_hz,
                &ScalogramStyle {
                    t0_s: st.settle_s,
                    db_range: super::SCALOGRAM_DB_RANGE,
                },
            )
        })?;
    }
    Ok(())
}

/// A block of the report; rendered to Markdown and to HTML alike.
pub enum Block {
    /// A heading of level 1–3 (`#`…`###`) and its text.
    Heading(u8, String),
    /// A paragraph (Markdown inline syntax: `code` spans and links).
    Para(String),
    /// A bulleted list.
    List(Vec<String>),
    /// A table: its header cells, then its rows.
    Table(Vec<String>, Vec<Vec<String>>),
    /// Image file names side by side, with one caption.
    Figures(Vec<String>, String),
    /// A list of links to every level-2 and level-3 heading of the document.
    Contents,
}

impl Block {
    /// Applies `f` to every text of the block (headings and figure files excepted).
    fn map_text(&mut self, f: &dyn Fn(&str) -> String) {
        match self {
            Block::Para(t) => *t = f(t),
            Block::List(items) => items.iter_mut().for_each(|t| *t = f(t)),
            Block::Table(head, rows) => head
                .iter_mut()
                .chain(rows.iter_mut().flatten())
                .for_each(|t| *t = f(t)),
            Block::Figures(_, caption) => *caption = f(caption),
            Block::Heading(..) | Block::Contents => {}
        }
    }
}

/// Links from the page to the repository's documents, relative to the output folder.
#[derive(Debug, Clone)]
pub struct DocLinks {
    /// From the output folder up to the repository root ("../../").
    prefix: String,
    /// docs/model.md's numbered sections: ("5", anchor of "## 5. Default parameters …").
    sections: Vec<(String, String)>,
}

/// The documents the page names, as it names them.
const DOCS: [&str; 2] = ["docs/model.md", "docs/case-study.md"];

impl DocLinks {
    /// The links for a page written into `out`, when `out` lies inside the checkout the binary
    /// was built from (whose docs/ it then links); `None` elsewhere: the page names the
    /// documents without a link rather than point outside the folder's tree.
    pub fn find(out: &Path) -> Option<DocLinks> {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).canonicalize().ok()?;
        let model = std::fs::read_to_string(root.join(DOCS[0])).ok()?;
        let depth = out
            .canonicalize()
            .ok()?
            .strip_prefix(&root)
            .ok()?
            .components()
            .count();
        Some(DocLinks::new("../".repeat(depth), &model))
    }

    /// The links for `prefix` (the way up to the repository root) and docs/model.md's text.
    pub fn new(prefix: String, model_md: &str) -> DocLinks {
        let sections = model_md
            .lines()
            .filter_map(|l| {
                let title = l.strip_prefix("## ")?;
                let (n, _) = title.split_once(". ")?;
                n.chars()
                    .all(|c| c.is_ascii_digit())
                    .then(|| (n.to_string(), slug(title)))
            })
            .collect();
        DocLinks { prefix, sections }
    }

    /// `text` with every "docs/model.md §N" and document name as a Markdown link: to the
    /// section's heading where docs/model.md has it, else to the document.
    pub fn link(&self, text: &str) -> String {
        let mut out = String::new();
        let mut rest = text;
        while let Some((at, doc)) = DOCS
            .iter()
            .filter_map(|d| rest.find(d).map(|i| (i, *d)))
            .min()
        {
            out.push_str(&rest[..at]);
            let after = &rest[at + doc.len()..];
            let section = after.strip_prefix(" §").map(|a| {
                let n: String = a.chars().take_while(|c| c.is_ascii_digit()).collect();
                n
            });
            let anchor = section.as_deref().and_then(|n| {
                self.sections
                    .iter()
                    .find(|(k, _)| k == n)
                    .map(|(_, a)| (n, a))
            });
            match anchor {
                Some((n, a)) if doc == DOCS[0] => {
                    out.push_str(&format!("[{doc} §{n}]({}{doc}#{a})", self.prefix));
                    rest = &after[" §".len() + n.len()..];
                }
                _ => {
                    out.push_str(&format!("[{doc}]({}{doc})", self.prefix));
                    rest = after;
                }
            }
        }
        out.push_str(rest);
        out
    }
}

/// The anchor a heading gets: GitHub's rule (lower case; letters, digits, '-' and '_' kept,
/// spaces to '-', the rest dropped), so that report.md's links work where it is rendered and
/// index.html's ids are the same.
pub fn slug(heading: &str) -> String {
    heading
        .to_lowercase()
        .chars()
        .filter_map(|c| match c {
            ' ' => Some('-'),
            c if c.is_alphanumeric() || c == '-' || c == '_' => Some(c),
            _ => None,
        })
        .collect()
}

/// The level-2 and level-3 headings of a document, in order.
fn contents(doc: &[Block]) -> Vec<(u8, &str)> {
    doc.iter()
        .filter_map(|b| match b {
            Block::Heading(l @ 2..=3, t) => Some((*l, t.as_str())),
            _ => None,
        })
        .collect()
}

/// Four significant digits: fixed notation for moderate magnitudes, else scientific.
pub fn sig(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let e = x.abs().log10().floor() as i32;
    if (-2..4).contains(&e) {
        let digits = (3 - e).max(0) as usize;
        format!("{x:.digits$}")
    } else {
        format!("{x:.3e}")
    }
}

fn ms(v: f64) -> String {
    format!("{:.3}", v * 1e3)
}

fn pct(v: f64) -> String {
    format!("{:+.3} %", v * 100.0)
}

/// What the report says, in order.
pub fn document(s: &Summary, version: &str, links: Option<&DocLinks>) -> Vec<Block> {
    let mut d = document_text(s, version);
    if let Some(l) = links {
        for b in &mut d {
            b.map_text(&|t| l.link(t));
        }
    }
    d
}

fn document_text(s: &Summary, version: &str) -> Vec<Block> {
    use Block::*;
    let st = &s.setting;
    let mut d = vec![
        Heading(1, "Case study: the chapter's eight bearing cases".into()),
        Para(format!(
            "Eight cases of the chapter's Table 3.2 simulated with the default parameters (docs/model.md §5) at {} Hz shaft speed, {} N load; each analysed as the chapter does — time signal, FFT, envelope spectrum and sym12 scalogram — plus the entry–exit interval of the spall passage. The chapter's own numbers are quoted with their source: {}.",
            st.shaft_hz, st.load_y_n, chapter::SOURCE
        )),
        Contents,
        Heading(2, "Run".into()),
        List(vec![
            format!("code: bearing-fmu {version}"),
            format!("reproduce: `bearing case-study --out DIR --duration {}`", st.duration_s),
            format!(
                "{} s simulated per case at {} Hz (sensor.ay), the first {} s (start-up transient) left out of every reading",
                st.duration_s, st.sample_rate_hz, st.settle_s
            ),
            format!(
                "preset `{}`; slip {} rad, seed {}; sensor noise {} m/s²; rel_tol {:e}, max step {:.4e} s",
                st.preset, st.slip_amplitude_rad, st.slip_seed, st.sensor_noise_rms_m_s2, st.rel_tol, st.max_step_s
            ),
            format!(
                "K = {:.4e} N/m^1.5; linearised modes (damped) {} Hz; envelope and CWT band {:.0}–{:.0} Hz around the resonance at {:.0} Hz",
                st.contact_stiffness_n_per_m1_5,
                st.modes_hz.iter().map(|m| format!("{m:.0}")).collect::<Vec<_>>().join(", "),
                st.band_hz[0], st.band_hz[1], st.resonance_hz
            ),
        ]),
        Heading(2, "Table 3.3 analogue: characteristic frequencies".into()),
        Table(
            ["line", "theory (Hz)", "chapter Table 3.3 (Hz)", "detected (Hz), case, strength", "max |error|"]
                .map(String::from)
                .to_vec(),
            s.table_3_3
                .iter()
                .map(|r| {
                    vec![
                        r.line.into(),
                        format!("{:.3}", r.theory_hz),
                        r.chapter_hz.map_or("—".into(), |v| format!("{v}")),
                        r.cases
                            .iter()
                            .zip(r.detected_hz.iter().zip(&r.strength))
                            .zip(&r.found)
                            .map(|((c, (v, k)), found)| {
                                if *found {
                                    format!("{v:.3} ({c}, {k:.1}×)")
                                } else {
                                    format!("not found ({c}: strongest point {v:.3} Hz is {k:.1}× the floor, below {DETECTION_STRENGTH}×)")
                                }
                            })
                            .collect::<Vec<_>>()
                            .join(", "),
                        r.max_relative_error
                            .map_or("— (not found)".into(), |e| format!("{:.3} %", e * 100.0)),
                    ]
                })
                .collect(),
        ),
        Para(format!("Detected lines are read in the envelope spectrum (FTF and BSF in the ball case: the cage carries the ball in and out of the load zone, and a difference between its inner- and outer-race strikes would show at BSF), each the largest peak within ±{tol} % of theory (at least ±2 resolution bins), refined by a parabola on a 4× zero-padded grid. Strength is the line over the median of the spectrum within ±15 % (the search window left out); below {DETECTION_STRENGTH}× a reading is no distinct line and is shown as not found, and the error column covers found lines only.", tol = super::measure::LINE_SEARCH * 100.0)),
        Heading(2, "Table 3.4 analogue: detected line, amplitude and severity".into()),
        Table(
            [
                "case", "line", "envelope line (Hz)", "envelope amp. (m/s²)", "FFT amp. (m/s²)",
                "chapter simulated", "chapter experimental", "RMS (m/s²)", "kurtosis", "crest factor", "diagnose verdict",
            ]
            .map(String::from)
            .to_vec(),
            s.cases
                .iter()
                .map(|c| {
                    let q = chapter::table_3_4(c.name);
                    vec![
                        c.name.into(),
                        c.fault_line_label.into(),
                        format!("{:.3}", c.envelope_line.detected_hz),
                        sig(c.envelope_line.amplitude_m_s2),
                        sig(c.fft_line.amplitude_m_s2),
                        q.map_or("—".into(), |r| format!("{} {} Hz, {} m/s²", r.line, r.simulated_hz, r.simulated_amplitude_m_s2)),
                        q.map_or("—".into(), |r| format!("{} {} Hz, {} m/s²", r.line, r.experimental_hz, r.experimental_amplitude_m_s2)),
                        sig(c.severity.rms_m_s2),
                        format!("{:.2}", c.severity.kurtosis),
                        format!("{:.2}", c.severity.crest_factor),
                        c.verdict.unwrap_or("— (run too short)").into(),
                    ]
                })
                .collect(),
        ),
        Para(format!(
            "Chapter values quoted from its Table 3.4 ({}). Its amplitudes are raw FFT lines of an accelerometer; ours are far smaller in the raw FFT (the stiff housing passes little low-frequency motion, docs/model.md §4) and the fault shows in the envelope of the resonance band.",
            chapter::SOURCE
        )),
        Para({
            let (h, o) = (find(&s.cases, "healthy"), find(&s.cases, "OR1"));
            format!(
                "The healthy bearing's RMS is {} m/s², {:.2e} of OR1's, with kurtosis {:.2}; `bearing diagnose` weighs impulsiveness and calls it {}. A noise-free healthy signal is judged by its absolute level (docs/model.md §6): its BPFO line is the varying compliance of the balls passing the load zone, {:.2e} of OR1's.",
                sig(h.severity.rms_m_s2),
                h.severity.rms_m_s2 / o.severity.rms_m_s2,
                h.severity.kurtosis,
                h.verdict.unwrap_or("— (run too short)"),
                h.envelope_bpfo_m_s2 / o.envelope_bpfo_m_s2
            )
        }),
    ];
    if !s.noisy_variant.is_empty() {
        d.push(Heading(2, "With sensor noise".into()));
        d.push(Para(format!(
            "Every case run again with Gaussian sensor noise of {} m/s² RMS on sensor.ay (`sensor.noise_rms`, seed {}), as an accelerometer would add: the healthy bearing is then judged as on a test rig. Noise-free verdicts beside.",
            st.noise_variant_rms_m_s2, st.params.noise_seed
        )));
        d.push(Table(
            [
                "case",
                "line",
                "envelope line (Hz)",
                "envelope amp. (m/s²)",
                "strength",
                "RMS (m/s²)",
                "kurtosis",
                "verdict",
                "noise-free verdict",
            ]
            .map(String::from)
            .to_vec(),
            s.noisy_variant
                .iter()
                .map(|n| {
                    let c = find(&s.cases, n.name);
                    vec![
                        n.name.into(),
                        n.fault_line_label.into(),
                        format!("{:.3}", n.envelope_line.detected_hz),
                        sig(n.envelope_line.amplitude_m_s2),
                        format!("{:.1}", n.envelope_line.strength),
                        sig(n.severity.rms_m_s2),
                        format!("{:.2}", n.severity.kurtosis),
                        n.verdict.unwrap_or("— (run too short)").into(),
                        c.verdict.unwrap_or("— (run too short)").into(),
                    ]
                })
                .collect(),
        ));
    }
    d.extend([
        Heading(2, "The chapter's CWT reading: burst interval T".into()),
        Para(format!(
            "T is the lag of the first autocorrelation peak of the sym12 band energy ({:.0}–{:.0} Hz, 12 scales summed) that reaches {} % of the highest peak between {:.1} and {:.1} ms ({} × 1/BSF, the slowest strike period: the shaft and cage turns modulate the bursts but are no interval between strikes).",
            st.band_hz[0], st.band_hz[1], super::measure::PROMINENCE * 100.0,
            st.lag_range_s().0 * 1e3, st.lag_range_s().1 * 1e3, super::measure::MAX_LAG_PERIODS
        )),
        Table(
            ["case", "T measured (ms)", "compared with (ms)", "matches", "chapter simulated / experimental (ms, as printed)"]
                .map(String::from)
                .to_vec(),
            s.cases
                .iter()
                .map(|c| {
                    let b = &c.burst_interval;
                    let q = chapter::cwt_reading(c.name);
                    vec![
                        c.name.into(),
                        b.interval_s.map_or("—".into(), ms),
                        b.candidates
                            .iter()
                            .map(|k| format!("{} = {} ({})", k.label, ms(k.period_s), pct(k.relative_error)))
                            .collect::<Vec<_>>()
                            .join("; "),
                        b.matches.clone().unwrap_or_else(|| "none within 5 %".into()),
                        q.map_or("—".into(), |r| {
                            format!("{} / {} ({}: {})", ms(r.simulated_printed_s), ms(r.experimental_printed_s), r.figure, r.note)
                        }),
                    ]
                })
                .collect(),
        ),
        Heading(2, "Severity trend".into()),
        Table(
            ["case", "W (mm)", "envelope amp. (m/s²)", "RMS (m/s²)", "kurtosis", "entry–exit (ms)", "W/(r_o ω_c) (ms)", "error", "passages"]
                .map(String::from)
                .to_vec(),
            s.cases
                .iter()
                .filter(|c| c.entry_exit.is_some())
                .map(|c| {
                    let e = c.entry_exit.expect("filtered");
                    vec![
                        c.name.into(),
                        format!("{}", c.width_m * 1e3),
                        sig(c.envelope_line.amplitude_m_s2),
                        sig(c.severity.rms_m_s2),
                        format!("{:.2}", c.severity.kurtosis),
                        format!("{} ± {}", ms(e.measured_s), ms(e.spread_s)),
                        ms(e.theory_s),
                        pct(e.relative_error),
                        format!("{}", e.passages),
                    ]
                })
                .collect(),
        ),
        Para("The entry–exit interval is read from the per-ball loads: a ball unloads as it enters the spall and is loaded again when it leaves; the unloaded samples of each passage are counted and averaged over passages. For BALL the comparison is W/(R_b ω_spin), the spall's passage over a race.".into()),
        Figures(TREND_FIGURES.map(String::from).to_vec(), "Severity against spall width (OR1–OR3, IR1–IR3)".into()),
        Heading(2, "Spall width from the signal".into()),
        Table(
            ["case", "true W (mm)", "estimated (mm)", "interval (mm)", "error", "passes", "with noise (mm)", "error with noise"]
                .map(String::from)
                .to_vec(),
            s.cases
                .iter()
                .filter(|c| c.entry_exit.is_some())
                .map(|c| {
                    let noisy = s.noisy_variant.iter().find(|n| n.name == c.name);
                    let est = |e: Option<&SpallSize>| e.and_then(|e| e.width_m);
                    let mm = |w: Option<f64>| w.map_or("—".to_string(), |w| format!("{:.3}", 1e3 * w));
                    let err = |w: Option<f64>| w.map_or("—".to_string(), |w| pct(w / c.width_m - 1.0));
                    let e = c.width_estimate.as_ref();
                    let n = noisy.and_then(|n| n.width_estimate.as_ref());
                    vec![
                        c.name.into(),
                        format!("{}", c.width_m * 1e3),
                        mm(est(e)),
                        e.and_then(|e| e.low_m.zip(e.high_m))
                            .filter(|_| est(e).is_some())
                            .map_or("—".into(), |(a, b)| format!("{:.3}–{:.3}", 1e3 * a, 1e3 * b)),
                        err(est(e)),
                        e.map_or("—".into(), |e| e.events.to_string()),
                        mm(est(n)),
                        err(est(n)),
                    ]
                })
                .collect(),
        ),
        Para("`bearing diagnose` reads the width from sensor.ay alone (its `\"severity\"`, docs/severity.md): the entry and exit events of each ball pass in the envelope of its demodulation band, averaged over the passes aligned on the exit impact, their interval times the contact's rolling speed. No width is given where no fault is named (the healthy bearing, and a verdict that is not conclusive).".into()),
        Heading(2, "Differences from the chapter".into()),
        Table(
            ["topic", "chapter", "used here", "consequence"].map(String::from).to_vec(),
            s.differences_from_chapter
                .iter()
                .map(|x| vec![x.topic.into(), x.chapter.clone(), x.used.clone(), x.consequence.clone()])
                .collect(),
        ),
        Heading(2, "Fault size side by side".into()),
        Para("The three sizes of each race on the same axes — one amplitude range for the three spectra, one colour scale for the three scalograms — as the chapter's figures show them (its panels (a)–(c) set the simulated beside the experimental response; here only the simulated).".into()),
    ]);
    for sbs in &SIDE_BY_SIDE {
        let mut race = sbs.race.to_string();
        race[..1].make_ascii_uppercase();
        d.push(Heading(3, format!("{race}: {}", sbs.cases.join(", "))));
        d.push(Figures(
            sbs.files.map(String::from).to_vec(),
            format!(
                "{}–{} ({}, the chapter's {}): FFT in dB, envelope spectrum and sym12 scalogram over {} shaft turns from {} s; compare the fault line's level and the burst spacing across the sizes (numbers in the severity trend above).",
                sbs.cases[0], sbs.cases[2], sbs.race, sbs.chapter_figures, super::TURNS_SHOWN, st.settle_s
            ),
        ));
    }
    d.push(Heading(2, "Cases".into()));
    for c in &s.cases {
        d.push(Heading(3, case_heading(c)));
        d.push(Para(format!(
            "{} envelope line {:.3} Hz (theory {:.3}, {}), {} m/s²; T = {} ms{}; RMS {} m/s², kurtosis {:.2}, crest factor {:.2}{}; verdict {}. Chapter figures: {}.",
            c.fault_line_label,
            c.envelope_line.detected_hz,
            c.envelope_line.expected_hz,
            pct(c.envelope_line.relative_error),
            sig(c.envelope_line.amplitude_m_s2),
            c.burst_interval.interval_s.map_or("—".into(), ms),
            c.burst_interval.matches.as_ref().map_or(String::new(), |m| format!(" ≈ {m}")),
            sig(c.severity.rms_m_s2),
            c.severity.kurtosis,
            c.severity.crest_factor,
            c.entry_exit.map_or(String::new(), |e| format!("; entry–exit {} ms", ms(e.measured_s))),
            c.verdict.unwrap_or("— (run too short)"),
            chapter_figures(c.name)
        )));
        d.push(Figures(
            figure_names(c.name).to_vec(),
            format!(
                "{}: time signal over {} shaft turns from {} s; FFT in dB and envelope spectrum with every harmonic of BPFO, BPFI and 2×BSF up to {} Hz, BSF, FTF and the shaft frequency f_r marked (±{} % search bands shaded){}; sym12 scalogram over the same turns (T is read in {:.1}–{:.1} kHz). Click a figure for full size.",
                c.name,
                super::TURNS_SHOWN,
                st.settle_s,
                super::SPECTRUM_F_MAX_HZ,
                super::measure::LINE_SEARCH * 100.0,
                match c.location {
                    "inner_race" => ", sidebands ±f_r around the BPFI harmonics dashed",
                    "ball" => ", sidebands ±FTF around the 2×BSF harmonics dashed",
                    _ => "",
                },
                st.band_hz[0] / 1e3,
                st.band_hz[1] / 1e3
            ),
        ));
    }
    d.push(Heading(2, "References".into()));
    d.push(List(vec![
        format!("{}: the source of the Tables 3.1–3.4, equations 3.1–3.27 and Figures 3.7–3.18 quoted on this page. It is not part of the repository; docs/model.md §9 lists where the model departs from it.", chapter::SOURCE),
        "docs/model.md: the model as implemented (bodies, kinematics, contact, faults, default parameters, reference numbers), in the bearing-fmu repository.".into(),
        "docs/case-study.md: how this page is made and what each table holds.".into(),
    ]));
    d
}

/// "OR3 (outer race, W 1 mm, D 0.75 mm)"; "healthy (no spall)".
pub fn case_heading(c: &CaseResult) -> String {
    if c.location == "none" {
        format!("{} (no spall)", c.name)
    } else {
        format!(
            "{} ({}, W {} mm, D {} mm)",
            c.name,
            c.location.replace('_', " "),
            c.width_m * 1e3,
            c.depth_m * 1e3
        )
    }
}

fn chapter_figures(case: &str) -> &'static str {
    match case {
        "healthy" => "3.7–3.9",
        "OR1" | "OR2" | "OR3" => "3.10–3.12",
        "IR1" | "IR2" | "IR3" => "3.13–3.15",
        _ => "3.16–3.18",
    }
}

fn md_cell(s: &str) -> String {
    s.replace('|', "\\|")
}

/// `doc` as report.md.
pub fn markdown(doc: &[Block]) -> String {
    let mut out = String::new();
    for b in doc {
        match b {
            Block::Heading(l, t) => out.push_str(&format!("{} {t}\n\n", "#".repeat(*l as usize))),
            Block::Para(t) => out.push_str(&format!("{t}\n\n")),
            Block::List(items) => {
                for i in items {
                    out.push_str(&format!("- {i}\n"));
                }
                out.push('\n');
            }
            Block::Table(h, rows) => {
                out.push_str(&format!(
                    "| {} |\n",
                    h.iter().map(|c| md_cell(c)).collect::<Vec<_>>().join(" | ")
                ));
                out.push_str(&format!("|{}\n", "---|".repeat(h.len())));
                for r in rows {
                    out.push_str(&format!(
                        "| {} |\n",
                        r.iter().map(|c| md_cell(c)).collect::<Vec<_>>().join(" | ")
                    ));
                }
                out.push('\n');
            }
            Block::Figures(files, caption) => {
                for f in files {
                    out.push_str(&format!("[![{caption}]({f})]({f}) "));
                }
                out.push_str(&format!("\n\n*{caption}*\n\n"));
            }
            Block::Contents => {
                for (l, t) in contents(doc) {
                    let indent = "  ".repeat(l as usize - 2);
                    out.push_str(&format!("{indent}- [{}](#{})\n", md_link_text(t), slug(t)));
                }
                out.push('\n');
            }
        }
    }
    out
}

/// A heading as the text of a Markdown link: no inline code, no brackets.
fn md_link_text(t: &str) -> String {
    t.replace(['`', '[', ']'], "")
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Inline `code` spans and [text](target) links of the Markdown text as HTML.
fn inline(s: &str) -> String {
    let mut out = String::new();
    for (i, part) in esc(s).split('`').enumerate() {
        if i % 2 == 1 {
            out.push_str(&format!("<code>{part}</code>"));
        } else {
            out.push_str(&links(part));
        }
    }
    out
}

/// Markdown links `[text](target)` (target without spaces or parentheses) as <a>; the rest as is.
fn links(s: &str) -> String {
    let mut out = String::new();
    let mut rest = s;
    while let Some(open) = rest.find('[') {
        let after = &rest[open + 1..];
        let parsed = after.find("](").and_then(|close| {
            let target = &after[close + 2..];
            let end = target.find(')')?;
            let t = &target[..end];
            (!t.is_empty() && !t.contains([' ', '(']))
                .then(|| (&after[..close], t, open + 1 + close + 2 + end + 1))
        });
        match parsed {
            Some((text, target, len)) => {
                out.push_str(&rest[..open]);
                out.push_str(&format!("<a href=\"{target}\">{text}</a>"));
                rest = &rest[len..];
            }
            None => {
                out.push_str(&rest[..=open]);
                rest = &rest[open + 1..];
            }
        }
    }
    out.push_str(rest);
    out
}

/// Figures two abreast where each gets at least [`MIN_FIGURE_PX`] (a 1000 px figure at ≥ 0.6
/// scale: 20 px ticks stay ≥ 12 px), else one per row at up to its own size; each links to
/// its file at full size.
const CSS: &str = "body{font-family:sans-serif;max-width:1400px;margin:2em auto;padding:0 1em;color:#222;line-height:1.4}\
table{border-collapse:collapse;margin:1em 0;font-size:0.9em}th,td{border:1px solid #bbb;padding:4px 8px;text-align:left;vertical-align:top}\
th{background:#eee}figure{margin:1em 0}.figures{display:grid;grid-template-columns:repeat(auto-fit,minmax(min(100%,600px),1fr));gap:8px;align-items:start}\
.figures a{display:block}.figures img{display:block;width:100%;max-width:1000px;height:auto;border:1px solid #ddd}\
figcaption{font-style:italic;margin-top:0.3em}code{background:#f4f4f4}nav ul{columns:2}";

/// The narrowest a figure is shown on the page (px, CSS).
pub const MIN_FIGURE_PX: u32 = 600;

/// `doc` as index.html: one self-contained page (styles inline, figures beside it).
pub fn html(doc: &[Block]) -> String {
    let title = doc
        .iter()
        .find_map(|b| match b {
            Block::Heading(1, t) => Some(t.as_str()),
            _ => None,
        })
        .unwrap_or("Case study");
    let mut out = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n<style>{CSS}</style>\n</head>\n<body>\n",
        esc(title)
    );
    for b in doc {
        match b {
            Block::Heading(l, t) => out.push_str(&format!(
                "<h{l} id=\"{}\">{}</h{l}>\n",
                esc(&slug(t)),
                inline(t)
            )),
            Block::Para(t) => out.push_str(&format!("<p>{}</p>\n", inline(t))),
            Block::List(items) => {
                out.push_str("<ul>\n");
                for i in items {
                    out.push_str(&format!("<li>{}</li>\n", inline(i)));
                }
                out.push_str("</ul>\n");
            }
            Block::Table(h, rows) => {
                out.push_str("<table>\n<tr>");
                for c in h {
                    out.push_str(&format!("<th>{}</th>", inline(c)));
                }
                out.push_str("</tr>\n");
                for r in rows {
                    out.push_str("<tr>");
                    for c in r {
                        out.push_str(&format!("<td>{}</td>", inline(c)));
                    }
                    out.push_str("</tr>\n");
                }
                out.push_str("</table>\n");
            }
            Block::Contents => {
                out.push_str("<nav>\n<ul>\n");
                for (l, t) in contents(doc) {
                    let style = if l == 3 {
                        " style=\"margin-left:1.5em\""
                    } else {
                        ""
                    };
                    out.push_str(&format!(
                        "<li{style}><a href=\"#{}\">{}</a></li>\n",
                        esc(&slug(t)),
                        inline(t)
                    ));
                }
                out.push_str("</ul>\n</nav>\n");
            }
            Block::Figures(files, caption) => {
                out.push_str("<figure>\n<div class=\"figures\">\n");
                for f in files {
                    out.push_str(&format!(
                        "<a href=\"{0}\"><img src=\"{0}\" alt=\"{1}\" width=\"1000\"></a>\n",
                        esc(f),
                        esc(caption)
                    ));
                }
                out.push_str("</div>\n");
                out.push_str(&format!(
                    "<figcaption>{}</figcaption>\n</figure>\n",
                    inline(caption)
                ));
            }
        }
    }
    out.push_str("</body>\n</html>\n");
    out
}

/// The figure files the report shows (beside index.html), in page order.
pub fn figure_files(s: &Summary) -> Vec<String> {
    document(s, "", None)
        .into_iter()
        .filter_map(|b| match b {
            Block::Figures(files, _) => Some(files),
            _ => None,
        })
        .flatten()
        .collect()
}

/// Writes summary.json, report.md, index.html and the trend figures into `dir`.
pub fn write_all(s: &Summary, dir: &Path, version: &str) -> Result<(), StudyError> {
    draw_trend(s, dir)?;
    draw_side_by_side(s, dir)?;
    let json = serde_json::to_string_pretty(s)
        .map_err(|e| StudyError::Internal(format!("summary.json: {e}")))?
        + "\n";
    let doc = document(s, version, DocLinks::find(dir).as_ref());
    for (name, text) in [
        ("summary.json", json),
        ("report.md", markdown(&doc)),
        ("index.html", html(&doc)),
    ] {
        write_atomic(&dir.join(name), |w| w.write_all(text.as_bytes()))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const MODEL: &str = "# The model\n## 5. Default parameters (the chapter's Table 3.1, made consistent)\n## 10. Later\n";

    #[test]
    fn a_model_section_reference_links_to_its_heading() {
        let l = DocLinks::new("../../".into(), MODEL);
        assert_eq!(
            l.link("defaults (docs/model.md §5) here"),
            "defaults ([docs/model.md §5](../../docs/model.md#5-default-parameters-the-chapters-table-31-made-consistent)) here"
        );
        assert_eq!(
            l.link("docs/model.md §10."),
            "[docs/model.md §10](../../docs/model.md#10-later)."
        );
    }

    #[test]
    fn a_document_or_unknown_section_links_to_the_document() {
        let l = DocLinks::new("../".into(), MODEL);
        assert_eq!(
            l.link("see docs/case-study.md and docs/model.md §7"),
            "see [docs/case-study.md](../docs/case-study.md) and [docs/model.md](../docs/model.md) §7"
        );
        assert_eq!(l.link("no document"), "no document");
    }

    #[test]
    fn every_numbered_section_of_docs_model_md_gets_an_anchor() {
        let text =
            std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/model.md"))
                .unwrap();
        let l = DocLinks::new(String::new(), &text);
        let numbers: Vec<&str> = l.sections.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(numbers, ["1", "2", "3", "4", "5", "6", "7", "8", "9"]);
    }

    #[test]
    fn html_renders_markdown_links_and_leaves_other_brackets() {
        assert_eq!(
            inline("see [docs](../d.md#x) and [a] (b)"),
            "see <a href=\"../d.md#x\">docs</a> and [a] (b)"
        );
    }

    #[test]
    fn slugs_follow_the_github_rule() {
        assert_eq!(
            slug("Table 3.3 analogue: characteristic frequencies"),
            "table-33-analogue-characteristic-frequencies"
        );
        assert_eq!(
            slug("OR1 (outer race, W 0.5 mm, D 0.3 mm)"),
            "or1-outer-race-w-05-mm-d-03-mm"
        );
    }
}
