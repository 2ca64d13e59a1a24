//! The chapter's CWT reading of a spall: "the time interval between consecutive amplitudes"
//! of the scalogram within one ball pass, entry to exit. The Morlet scalogram's energy over
//! the demodulation band (smoothed over one carrier period, which the real Morlet coefficients
//! oscillate at) is searched in each clear pass for its largest maximum (the exit) and the
//! largest other maximum before it; the median interval over the passes is the reading.

use super::WidthReading;
use super::passes::{Pass, quantile};
use crate::analysis::AnalysisResult;
use crate::analysis::wavelet::{CwtOptions, Wavelet, central_frequency, cwt};

/// Scales spread over the band.
const SCALES: usize = 6;
/// A second maximum counts when it rises this many robust standard deviations (1.4826 × the
/// median absolute deviation of the energy) above the energy's median.
const MIN_RISE: f64 = 4.0;
/// Fewest passes whose pair is read.
const MIN_READINGS: usize = 10;

/// Reads the interval from `x` (rate `fs`) in `band` over `passes`, looking for the entry up
/// to `max_lead` samples before each exit, and converts it with `speed` (m/s).
pub fn read(
    x: &[f64],
    fs: f64,
    band: (f64, f64),
    passes: &[Pass],
    max_lead: usize,
    speed: f64,
) -> AnalysisResult<WidthReading> {
    let cf = central_frequency(Wavelet::Morl, 10);
    let (lo, hi) = (band.0.max(fs / 200.0), band.1.min(0.45 * fs));
    let scales: Vec<f64> = (0..SCALES)
        .map(|i| {
            let f = lo * (hi / lo).powf((i as f64 + 0.5) / SCALES as f64);
            cf * fs / f
        })
        .collect();
    let c = cwt(x, fs, Wavelet::Morl, &scales, &CwtOptions { precision: 10 })?;
    let mut energy = vec![0.0; x.len()];
    for row in &c.coefficients {
        for (e, v) in energy.iter_mut().zip(row) {
            *e += v * v;
        }
    }
    // Smooth over one period of the band's centre frequency.
    let w = ((fs / (lo * hi).sqrt()).round() as usize).max(1);
    let smooth = moving_average(&energy, w);
    let med = quantile(&smooth, 0.5);
    let dev: Vec<f64> = smooth.iter().map(|v| (v - med).abs()).collect();
    let sigma = 1.4826 * quantile(&dev, 0.5);
    let threshold = med + MIN_RISE * sigma;
    let guard = 2 * w + 2;
    let mut intervals = Vec::new();
    for p in passes.iter().filter(|p| p.strong) {
        let a = p.index.saturating_sub(max_lead + guard);
        let b = (p.index + guard).min(smooth.len().saturating_sub(1));
        if b <= a + 2 {
            continue;
        }
        let maxima: Vec<usize> = (a + 1..b)
            .filter(|&i| smooth[i] >= smooth[i - 1] && smooth[i] > smooth[i + 1])
            .collect();
        let Some(&exit) = maxima
            .iter()
            .max_by(|i, j| smooth[**i].total_cmp(&smooth[**j]))
        else {
            continue;
        };
        let entry = maxima
            .iter()
            .filter(|&&i| i + guard <= exit && exit - i <= max_lead)
            .max_by(|i, j| smooth[**i].total_cmp(&smooth[**j]));
        if let Some(&i) = entry
            && smooth[i] >= threshold
        {
            // The valley between the two must be a real dip.
            let valley = smooth[i..exit]
                .iter()
                .copied()
                .fold(f64::INFINITY, f64::min);
            if valley < 0.7 * smooth[i] {
                intervals.push((exit - i) as f64);
            }
        }
    }
    let to_m = |s: f64| s / fs * speed;
    let clear = passes.iter().filter(|p| p.strong).count();
    if intervals.len() < MIN_READINGS {
        return Ok(WidthReading {
            method: "cwt_interval",
            width_m: None,
            low_m: None,
            high_m: None,
            events: intervals.len(),
            why: format!(
                "{} of {clear} clear passes show two separate scalogram maxima, {MIN_READINGS} needed",
                intervals.len()
            ),
        });
    }
    let m = quantile(&intervals, 0.5);
    Ok(WidthReading {
        method: "cwt_interval",
        width_m: Some(to_m(m)),
        low_m: Some(to_m(quantile(&intervals, 0.1))),
        high_m: Some(to_m(quantile(&intervals, 0.9))),
        events: intervals.len(),
        why: format!(
            "median interval {:.3} ms between the two largest Morlet scalogram maxima of {} of {clear} clear passes",
            1e3 * m / fs,
            intervals.len()
        ),
    })
}

/// Centred moving average over `w` samples.
fn moving_average(x: &[f64], w: usize) -> Vec<f64> {
    let n = x.len();
    let mut cum = Vec::with_capacity(n + 1);
    cum.push(0.0);
    let mut s = 0.0;
    for v in x {
        s += v;
        cum.push(s);
    }
    (0..n)
        .map(|i| {
            let a = i.saturating_sub(w / 2);
            let b = (i + w - w / 2).min(n);
            (cum[b] - cum[a]) / (b - a) as f64
        })
        .collect()
}
