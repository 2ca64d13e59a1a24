//! The simulated validation of `bearing diagnose`'s spall width (docs/severity.md): outer- and
//! inner-race spalls from 0.5 mm to the widest the estimate looks for, on the 1204 and 6205
//! bearings, at two speeds, two loads and two sensor-noise levels, slip on; each run diagnosed
//! from sensor.ay alone and its estimated width set against the true one.
//!
//! `cargo run --release --example severity_table [-- --write]` prints the table (or writes it
//! into docs/analysis-usage.md); a test regenerates a few of its rows and compares them with
//! the document's.

use crate::analysis::diagnose::{DiagnoseOptions, Verdict, diagnose};
use crate::analysis::severity::{estimate_severity, widest_m};
use crate::bearing::geometry::BearingGeometry;
use crate::model::{Inputs, ModelKind, Params, Simulation};
use std::f64::consts::PI;

/// The sampling rate of the runs (Hz; the CLI's default).
pub const SAMPLE_RATE_HZ: f64 = 51200.0;
/// The start-up transient left out (s; docs/model.md §2).
pub const SETTLE_S: f64 = 0.05;
/// The spall depth of every run (m): deeper than the ball drops into any spall below 4 mm.
pub const DEPTH_M: f64 = 1.0e-3;

/// One run of the sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WidthCase {
    /// `1204` or `6205`.
    pub bearing: &'static str,
    /// Outer or inner race.
    pub location: Verdict,
    /// The true spall width (m).
    pub width_m: f64,
    /// Shaft speed (Hz).
    pub shaft_hz: f64,
    /// Radial load `load.y` (N).
    pub load_n: f64,
    /// `sensor.noise_rms` (m/s²).
    pub noise_rms: f64,
    /// `slip.seed` and `sensor.noise_seed`.
    pub seed: i32,
}

/// What the diagnosis made of one run.
#[derive(Debug, Clone)]
pub struct WidthRow {
    /// The run.
    pub case: WidthCase,
    /// The verdict.
    pub verdict: Verdict,
    /// The estimated width (m), when the entry was resolved.
    pub estimated_m: Option<f64>,
    /// The CWT interval's reading (m).
    pub cwt_m: Option<f64>,
    /// Passes averaged.
    pub events: usize,
}

/// The bearing of a name.
pub fn geometry(name: &str) -> BearingGeometry {
    match name {
        "6205" => BearingGeometry {
            n_balls: 9,
            ball_diameter_m: 0.3126 * 0.0254,
            pitch_diameter_m: 1.537 * 0.0254,
            contact_angle_rad: 0.0,
        },
        _ => BearingGeometry::CHAPTER_1204,
    }
}

/// The widths swept for a bearing and race (m): 0.5, 1, 2, 3, 4, 5 mm up to 95 % of
/// [`widest_m`].
pub fn widths(g: &BearingGeometry, location: Verdict) -> Vec<f64> {
    let top = 0.95 * widest_m(g, location);
    [0.5e-3, 1.0e-3, 2.0e-3, 3.0e-3, 4.0e-3, 5.0e-3]
        .into_iter()
        .filter(|w| *w <= top)
        .collect()
}

/// The full plan: every width × speed (25, 40 Hz) × load (50, 400 N) × noise (0.5, 2 m/s²).
pub fn plan() -> Vec<WidthCase> {
    let mut v = Vec::new();
    let mut seed = 1;
    for bearing in ["1204", "6205"] {
        let g = geometry(bearing);
        for location in [Verdict::OuterRace, Verdict::InnerRace] {
            for width_m in widths(&g, location) {
                for shaft_hz in [25.0, 40.0] {
                    for load_n in [50.0, 400.0] {
                        for noise_rms in [0.5, 2.0] {
                            v.push(WidthCase {
                                bearing,
                                location,
                                width_m,
                                shaft_hz,
                                load_n,
                                noise_rms,
                                seed,
                            });
                            seed += 1;
                        }
                    }
                }
            }
        }
    }
    v
}

/// Simulates one run and diagnoses it.
pub fn run(c: &WidthCase) -> Result<WidthRow, String> {
    let g = geometry(c.bearing);
    let p = Params {
        n_balls: g.n_balls as i32,
        pitch_diameter_m: g.pitch_diameter_m,
        ball_diameter_m: g.ball_diameter_m,
        fault_location: if c.location == Verdict::OuterRace {
            1
        } else {
            2
        },
        fault_width_m: c.width_m,
        fault_depth_m: DEPTH_M,
        noise_rms_m_per_s2: c.noise_rms,
        slip_seed: c.seed,
        noise_seed: c.seed,
        ..Params::default()
    };
    let inputs = Inputs {
        shaft_speed_rad_s: 2.0 * PI * c.shaft_hz,
        load_y_n: c.load_n,
        ..Inputs::default()
    };
    // Ten cage turns after the start-up: the diagnosis needs eight.
    let duration = SETTLE_S + 10.0 / g.defect_frequencies(c.shaft_hz).ftf;
    let mut sim = Simulation::new(ModelKind::RollingBearing, &p, &inputs, 0.0, None)
        .map_err(|e| format!("{c:?}: {e}"))?;
    let n = (duration * SAMPLE_RATE_HZ).round() as usize;
    let skip = (SETTLE_S * SAMPLE_RATE_HZ).round() as usize;
    let mut x = Vec::with_capacity(n - skip);
    for i in 0..n {
        sim.do_step(&inputs, 1.0 / SAMPLE_RATE_HZ)
            .map_err(|e| format!("{c:?}: {e}"))?;
        if i + 1 >= skip {
            x.push(sim.outputs(&inputs).sensor_ay);
        }
    }
    let d = diagnose(
        &x,
        SAMPLE_RATE_HZ,
        &g,
        c.shaft_hz,
        &DiagnoseOptions::default(),
    )
    .map_err(|e| format!("{c:?}: {e}"))?;
    let s = estimate_severity(&x, SAMPLE_RATE_HZ, &g, &d).map_err(|e| format!("{c:?}: {e}"))?;
    Ok(WidthRow {
        case: *c,
        verdict: d.verdict,
        estimated_m: s.width_m,
        cwt_m: s.estimates.get(1).and_then(|e| e.width_m),
        events: s.events,
    })
}

/// A row of the Markdown table.
pub fn row_text(r: &WidthRow) -> String {
    let c = &r.case;
    let mm = |w: Option<f64>| w.map_or("—".to_string(), |w| format!("{:.3}", 1e3 * w));
    let err = |w: Option<f64>| {
        w.map_or("—".to_string(), |w| {
            format!("{:+.1} %", 100.0 * (w / c.width_m - 1.0))
        })
    };
    format!(
        "| {} | {} | {:.1} | {:.0} | {:.0} | {} | {} | {} | {} | {} | {} |",
        c.bearing,
        c.location.as_str(),
        1e3 * c.width_m,
        c.shaft_hz,
        c.load_n,
        c.noise_rms,
        r.verdict.as_str(),
        mm(r.estimated_m),
        err(r.estimated_m),
        mm(r.cwt_m),
        r.events
    )
}

/// The table's header.
pub const HEADER: &str = "| bearing | race | W (mm) | f_s (Hz) | load (N) | noise (m/s²) | verdict | estimated (mm) | error | CWT (mm) | passes |\n|---|---|---|---|---|---|---|---|---|---|---|";

/// The summary per bearing and race: runs, named correctly, resolved, median and largest
/// |error| where resolved.
pub fn summary(rows: &[WidthRow]) -> String {
    let mut out = String::from(
        "| bearing | race | runs | fault named | width resolved | median abs. error | largest abs. error |\n|---|---|---|---|---|---|---|\n",
    );
    for bearing in ["1204", "6205"] {
        for location in [Verdict::OuterRace, Verdict::InnerRace] {
            let sel: Vec<&WidthRow> = rows
                .iter()
                .filter(|r| r.case.bearing == bearing && r.case.location == location)
                .collect();
            if sel.is_empty() {
                continue;
            }
            let named = sel.iter().filter(|r| r.verdict == location).count();
            let mut errs: Vec<f64> = sel
                .iter()
                .filter_map(|r| r.estimated_m.map(|w| (w / r.case.width_m - 1.0).abs()))
                .collect();
            errs.sort_by(|a, b| a.total_cmp(b));
            let med = if errs.is_empty() {
                "—".into()
            } else {
                format!("{:.1} %", 100.0 * errs[errs.len() / 2])
            };
            let max = errs
                .last()
                .map_or("—".into(), |e| format!("{:.1} %", 100.0 * e));
            out += &format!(
                "| {bearing} | {} | {} | {named} | {} | {med} | {max} |\n",
                location.as_str(),
                sel.len(),
                errs.len()
            );
        }
    }
    out
}

/// The whole section between the document's markers: summary, then every row.
pub fn table(rows: &[WidthRow]) -> String {
    let mut t = summary(rows);
    t += "\n";
    t += HEADER;
    t += "\n";
    for r in rows {
        t += &row_text(r);
        t += "\n";
    }
    t
}

/// The marker lines of the table in docs/analysis-usage.md.
pub const MARKERS: (&str, &str) = (
    "<!-- severity-table:begin -->",
    "<!-- severity-table:end -->",
);

/// `doc` with the text between [`MARKERS`] replaced by `table`.
pub fn splice(doc: &str, table: &str) -> Option<String> {
    let a = doc.find(MARKERS.0)? + MARKERS.0.len();
    let b = doc.find(MARKERS.1)?;
    (a <= b).then(|| format!("{}\n{}{}", &doc[..a], table, &doc[b..]))
}
