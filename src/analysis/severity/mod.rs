//! How wide is the spall: the circumferential width of a race (or ball) spall from the signal.
//!
//! A ball crossing a spall makes two events: at the entry edge the race de-stresses (a step of
//! the contact load), at the exit edge the ball strikes (an impact). Their separation Δt is the
//! time the contact takes to roll across the spall, so the width is `W = v · Δt` with `v` the
//! contact's rolling speed over the surface that carries the spall (docs/severity.md):
//!
//! - outer race (fixed): the contact moves with the cage, `v = r_o · ω_c`;
//! - inner race: relative to the race the cage turns at `ω_s − ω_c`, `v = r_i · (ω_s − ω_c)`;
//! - ball: the contact moves over the ball at its spin relative to the cage, `v = R_b · ω_b`.
//!
//! With `r_o = (D_p + D_b)/2`, `r_i = (D_p − D_b)/2`, `ω_c = ω_s (1 − γ)/2`, `ω_b = ω_s
//! (D_p/2D_b)(1 − γ²)` all three equal `v = ω_s D_p (1 − γ²)/4` (pure rolling: the contact
//! point moves at one speed over every surface it touches).
//!
//! Two readings of Δt:
//! 1. [`entry_exit`]: the envelope in the diagnosis's demodulation band, averaged over the
//!    passes aligned on each pass's largest event (the exit impact), shows the entry as a
//!    separate bump before it (Sawalhi & Randall 2011, MSSP 25). The primary estimate.
//! 2. [`cwt_interval`]: the chapter's reading of the CWT scalogram, "the time interval between
//!    consecutive amplitudes": the two largest maxima of the scalogram energy within each pass,
//!    the median over the passes. A second estimate, reported beside the first.
//!
//! When the entry does not stand out (a spall narrower than the exit event's rise in the band,
//! or too much noise), the width is `None` with the reason and, where the limit is the rise,
//! an upper bound.

pub mod cwt_interval;
pub mod entry_exit;
pub mod passes;

use super::diagnose::{Diagnosis, Verdict};
use super::envelope::{BandFilter, envelope};
use super::{AnalysisResult, band_text};
use crate::bearing::geometry::BearingGeometry;
use serde::Serialize;
use std::f64::consts::PI;

/// One method's reading of the width.
#[derive(Debug, Clone, Serialize)]
pub struct WidthReading {
    /// `entry_exit_average` or `cwt_interval`.
    pub method: &'static str,
    /// The estimated width (m), `None` when the method could not read it.
    pub width_m: Option<f64>,
    /// Low end of the interval (m): the 10th percentile of the single-pass readings; for an
    /// unresolved entry, 0.
    pub low_m: Option<f64>,
    /// High end (m): the 90th percentile of the single-pass readings; for an unresolved entry
    /// the widest spall that would still merge with the exit (an upper bound).
    pub high_m: Option<f64>,
    /// Ball passes the reading rests on.
    pub events: usize,
    /// One sentence on how the figure was read, or why it could not be.
    pub why: String,
}

/// The spall size estimated from the signal (`"severity"` in `diagnose --json`).
#[derive(Debug, Clone, Serialize)]
pub struct Severity {
    /// Circumferential spall width (m), `None` when it cannot be estimated (`why` says why).
    pub width_m: Option<f64>,
    /// Low end of the interval (m).
    pub low_m: Option<f64>,
    /// High end of the interval (m).
    pub high_m: Option<f64>,
    /// The method that gave `width_m` (`entry_exit_average`; `none` when no method applies).
    pub method: &'static str,
    /// Ball passes the figure rests on.
    pub events: usize,
    /// One sentence on the figure, or why there is none.
    pub why: String,
    /// The faulty surface (`outer_race`, `inner_race`, `ball`), when a fault was named.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub location: Option<&'static str>,
    /// The contact's rolling speed over that surface (m/s).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rolling_speed_m_s: Option<f64>,
    /// The entry–exit interval (s) behind `width_m`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub interval_s: Option<f64>,
    /// Every method's reading, the primary one first.
    pub estimates: Vec<WidthReading>,
    /// (entry, exit) times (s) of the passes read, for plots.
    #[serde(skip)]
    pub pairs_s: Vec<(f64, f64)>,
}

impl Severity {
    fn none(why: String) -> Severity {
        Severity {
            width_m: None,
            low_m: None,
            high_m: None,
            method: "none",
            events: 0,
            why,
            location: None,
            rolling_speed_m_s: None,
            interval_s: None,
            estimates: Vec::new(),
            pairs_s: Vec::new(),
        }
    }
}

/// The contact's rolling speed (m/s) over the surface that carries a spall at `location`, at
/// shaft frequency `shaft_hz` (module docs).
pub fn rolling_speed_m_s(g: &BearingGeometry, shaft_hz: f64, location: Verdict) -> Option<f64> {
    let ws = 2.0 * PI * shaft_hz;
    match location {
        Verdict::OuterRace => Some(g.outer_race_radius_m() * g.cage_ratio() * ws),
        Verdict::InnerRace => Some(g.inner_race_radius_m() * (1.0 - g.cage_ratio()) * ws),
        Verdict::Ball => Some(g.ball_radius_m() * g.spin_ratio() * ws),
        _ => None,
    }
}

/// The widest spall the estimate looks for (m): below the ball's diameter (a wider spall lets
/// the ball fall to the bottom, the model's limit too) and below half the ball spacing along
/// the surface (`π r / N` on a race: beyond, one pass's exit and the next one's entry are
/// closer than its own pair).
pub fn widest_m(g: &BearingGeometry, location: Verdict) -> f64 {
    let n = g.n_balls as f64;
    let spacing_half = match location {
        Verdict::OuterRace => PI * g.outer_race_radius_m() / n,
        Verdict::InnerRace => PI * g.inner_race_radius_m() / n,
        // The spall meets the two races alternately, half a spin turn apart.
        _ => 0.5 * PI * g.ball_radius_m(),
    };
    g.ball_diameter_m.min(spacing_half)
}

/// Estimates the spall width from `x` (rate `fs`) for the fault `d` names.
pub fn estimate_severity(
    x: &[f64],
    fs: f64,
    g: &BearingGeometry,
    d: &Diagnosis,
) -> AnalysisResult<Severity> {
    let (line_hz, name) = match d.verdict {
        Verdict::OuterRace => (d.faults.outer_race.detected_hz, "outer_race"),
        Verdict::InnerRace => (d.faults.inner_race.detected_hz, "inner_race"),
        Verdict::Ball => (d.faults.ball.detected_hz, "ball"),
        v => {
            return Ok(Severity::none(format!(
                "no fault named ({}): a size is estimated only for a named spall",
                v.as_str()
            )));
        }
    };
    let v = rolling_speed_m_s(g, d.shaft_hz, d.verdict).expect("a fault verdict");
    let period = fs / line_hz;
    let max_lead = ((widest_m(g, d.verdict) / v) * fs).min(0.5 * period) as usize;
    let band = (d.band_hz[0], d.band_hz[1]);
    let mean = x.iter().sum::<f64>() / x.len().max(1) as f64;
    let x0: Vec<f64> = x.iter().map(|s| s - mean).collect();
    let env = envelope(&x0, fs, band, BandFilter::Fft, false)?;
    let found = passes::track(&env, period);
    let to_m = |samples: f64| samples / fs * v;
    let mut estimates = Vec::new();
    let mut pairs_s = Vec::new();
    let primary = match entry_exit::read(&env, &found, max_lead) {
        Ok(i) => {
            pairs_s = i
                .pairs
                .iter()
                .map(|&(a, b)| (a as f64 / fs, b as f64 / fs))
                .collect();
            WidthReading {
                method: "entry_exit_average",
                width_m: Some(to_m(i.samples)),
                low_m: Some(to_m(i.spread.0)),
                high_m: Some(to_m(i.spread.1)),
                events: i.passes,
                why: format!(
                    "entry {:.3} ms before the exit impact in the envelope ({}) averaged over {} passes ({} single passes read); width = {v:.3} m/s x interval",
                    1e3 * i.samples / fs,
                    band_text(band.0, band.1),
                    i.passes,
                    i.readings
                ),
            }
        }
        Err(entry_exit::NoInterval::TooFewPasses { strong, needed }) => WidthReading {
            method: "entry_exit_average",
            width_m: None,
            low_m: None,
            high_m: None,
            events: strong,
            why: format!("{strong} clear ball passes, the average needs {needed}"),
        },
        Err(entry_exit::NoInterval::NotResolved { resolution, snr }) => WidthReading {
            method: "entry_exit_average",
            width_m: None,
            low_m: Some(0.0),
            high_m: Some(to_m(resolution + 2.0)),
            events: found.iter().filter(|p| p.strong).count(),
            why: format!(
                "no entry event stands out before the exit impact (best {snr:.1} standard errors, {:.1} needed): the spall is narrower than the {:.2} mm the exit's rise in {} resolves, or the entry is lost in noise",
                entry_exit::MIN_BUMP_SNR,
                1e3 * to_m(resolution + 2.0),
                band_text(band.0, band.1)
            ),
        },
    };
    estimates.push(primary);
    estimates.push(cwt_interval::read(&x0, fs, band, &found, max_lead, v)?);
    let p = &estimates[0];
    let mut why = p.why.clone();
    if let (Some(a), Some(b)) = (p.width_m, estimates[1].width_m) {
        why += &format!(
            "; the CWT interval reads {:.2} mm ({:+.0} %)",
            1e3 * b,
            100.0 * (b / a - 1.0)
        );
    }
    Ok(Severity {
        width_m: p.width_m,
        low_m: p.low_m,
        high_m: p.high_m,
        method: if p.width_m.is_some() {
            p.method
        } else {
            "none"
        },
        events: p.events,
        why,
        location: Some(name),
        rolling_speed_m_s: Some(v),
        interval_s: p.width_m.map(|w| w / v),
        estimates,
        pairs_s,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_contact_rolls_at_one_speed_over_both_races_and_the_ball() {
        // Pure rolling: v = ω_s D_p (1 − γ²)/4 on every surface (module docs).
        let g = BearingGeometry::CHAPTER_1204;
        let ws = 2.0 * PI * 25.0;
        let v = ws * g.pitch_diameter_m * (1.0 - g.gamma().powi(2)) / 4.0;
        for loc in [Verdict::OuterRace, Verdict::InnerRace, Verdict::Ball] {
            let got = rolling_speed_m_s(&g, 25.0, loc).unwrap();
            assert!((got / v - 1.0).abs() < 1e-12, "{loc:?}: {got} vs {v}");
        }
        // docs/model.md §4: a 1 mm spall takes 0.772 ms at 25 Hz.
        assert!((1e-3 / v - 0.772e-3).abs() < 1e-6);
        assert!(rolling_speed_m_s(&g, 25.0, Verdict::Healthy).is_none());
    }
}
