//! Figures as PNG or SVG (chosen by the file extension) with plotters and an embedded font
//! (DejaVu Sans, Bitstream Vera licence, `assets/fonts/`): no system font is needed.
//!
//! Each function draws in memory and writes the figure into an [`Output`] (opened by the caller
//! before the work, committed with the other outputs of the command); [`save_plot`] does all
//! three for one figure. A failed plot leaves nothing behind.

use super::kurtogram::Kurtogram;
use super::wavelet::Cwt;
use super::{AnalysisError, AnalysisResult, Spectrum};
use crate::atomic_file::Output;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::{FontStyle, register_font};
use std::path::Path;
use std::sync::Once;

const FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");
const SIZE: (u32, u32) = (1000, 560);

type R = Result<(), Box<dyn std::error::Error>>;

fn ensure_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The embedded bytes are a valid TrueType file; a failure here is a packaging bug.
        register_font("sans-serif", FontStyle::Normal, FONT)
            .unwrap_or_else(|_| panic!("embedded font does not load"));
    });
}

/// A vertical marker on a spectrum: a fault frequency, drawn with its search band.
#[derive(Debug, Clone)]
pub struct Marker {
    pub label: String,
    pub frequency_hz: f64,
    /// Half-width of the shaded band around the marker (0: a line only).
    pub half_width_hz: f64,
}

fn is_svg(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("svg"))
}

/// A plot path must end in .png or .svg (the format follows the extension): checked before any
/// work, so that a bad name costs nothing.
pub fn check_plot_path(path: &Path) -> AnalysisResult<()> {
    let ext_ok = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("png") || e.eq_ignore_ascii_case("svg"));
    if ext_ok {
        Ok(())
    } else {
        Err(AnalysisError(format!(
            "{}: plots are written as .png or .svg",
            path.display()
        )))
    }
}

/// Opens a plot output: checks the extension and the destination (see [`Output::create`]).
pub fn open_plot(path: &Path) -> AnalysisResult<Output> {
    check_plot_path(path)?;
    Output::create(path).map_err(AnalysisError)
}

/// Draws a figure, writes it to `path` and moves it into place (nothing left on failure).
pub fn save_plot(
    path: &Path,
    draw: impl FnOnce(&mut Output) -> AnalysisResult<()>,
) -> AnalysisResult<()> {
    let mut out = open_plot(path)?;
    draw(&mut out)?;
    out.commit().map_err(AnalysisError)
}

fn failed(out: &Output, e: impl std::fmt::Display) -> AnalysisError {
    AnalysisError(format!(
        "{}: cannot write the plot: {e}",
        out.path().display()
    ))
}

/// PNG bytes of an RGB image of [`SIZE`].
fn encode_png(out: &mut Output, rgb: &[u8], size: (u32, u32)) -> AnalysisResult<()> {
    use image::ImageEncoder;
    let r = image::codecs::png::PngEncoder::new(&mut *out.writer()).write_image(
        rgb,
        size.0,
        size.1,
        image::ColorType::Rgb8,
    );
    r.map_err(|e| failed(out, e))
}

/// Draws into memory (an SVG string or an RGB buffer) and writes the figure to the output.
macro_rules! render {
    ($out:expr, $root:ident => $body:expr) => {
        render!($out, SIZE, $root => $body)
    };
    ($out:expr, $size:expr, $root:ident => $body:expr) => {{
        ensure_font();
        let out: &mut Output = $out;
        check_plot_path(out.path())?;
        if is_svg(out.path()) {
            let mut svg = String::new();
            let result: R = {
                let $root = SVGBackend::with_string(&mut svg, $size).into_drawing_area();
                let r: R = $body;
                r.and_then(|_| Ok($root.present()?))
            };
            result.map_err(|e| failed(out, e))?;
            use std::io::Write;
            let r = out.writer().write_all(svg.as_bytes());
            r.map_err(|e| failed(out, e))
        } else {
            let size: (u32, u32) = $size;
            let mut rgb = vec![0u8; size.0 as usize * size.1 as usize * 3];
            let result: R = {
                let $root = BitMapBackend::with_buffer(&mut rgb, size).into_drawing_area();
                let r: R = $body;
                r.and_then(|_| Ok($root.present()?))
            };
            result.map_err(|e| failed(out, e))?;
            encode_png(out, &rgb, size)
        }
    }};
}

/// Min/max per pixel column so that long signals draw fast and keep their peaks.
fn decimate(x: &[f64], fs: f64, columns: usize) -> Vec<(f64, f64)> {
    if x.len() <= 2 * columns {
        return x
            .iter()
            .enumerate()
            .map(|(i, v)| (i as f64 / fs, *v))
            .collect();
    }
    let per = x.len().div_ceil(columns);
    let mut out = Vec::with_capacity(2 * columns);
    for (c, chunk) in x.chunks(per).enumerate() {
        let t = (c * per) as f64 / fs;
        let (lo, hi) = chunk
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(*v), b.max(*v))
            });
        out.push((t, lo));
        out.push((t + 0.5 * per as f64 / fs, hi));
    }
    out
}

/// Tick label with enough digits for an axis whose largest magnitude is `range`.
fn tick(v: f64, range: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else if !(1e-2..1e4).contains(&range) {
        format!("{v:.2e}")
    } else {
        let digits = (2 - range.log10().floor() as i32).clamp(0, 4) as usize;
        format!("{v:.digits$}")
    }
}

fn span(lo: f64, hi: f64) -> (f64, f64) {
    if hi > lo {
        (lo, hi)
    } else {
        (lo - 1.0, lo + 1.0)
    }
}

fn draw_signal<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    x: &[f64],
    fs: f64,
    title: &str,
    unit: &str,
) -> R
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let pts = decimate(x, fs, 2000);
    let (lo, hi) = pts
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p.1), b.max(p.1))
        });
    let (lo, hi) = span(lo, hi);
    let t_end = x.len() as f64 / fs;
    let mut chart = ChartBuilder::on(root)
        .caption(title, ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(80)
        .build_cartesian_2d(0.0..t_end, lo..hi)?;
    let range = hi.abs().max(lo.abs());
    chart
        .configure_mesh()
        .x_desc("time (s)")
        .y_desc(unit)
        .y_label_formatter(&|v| tick(*v, range))
        .light_line_style(WHITE)
        .draw()?;
    chart.draw_series(LineSeries::new(pts, &BLUE))?;
    Ok(())
}

/// Time signal.
pub fn plot_signal(
    out: &mut Output,
    x: &[f64],
    fs: f64,
    title: &str,
    unit: &str,
) -> AnalysisResult<()> {
    render!(out, root => draw_signal(&root, x, fs, title, unit))
}

fn draw_spectrum<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    s: &Spectrum,
    title: &str,
    y_desc: &str,
    markers: &[Marker],
    f_max: f64,
) -> R
where
    DB::ErrorType: 'static,
{
    draw_spectrum_with_peaks(root, s, title, y_desc, markers, f_max, &[])
}

/// A found peak on a spectrum plot: frequency, amplitude and a short label.
#[derive(Debug, Clone)]
pub struct FoundPeak {
    pub frequency_hz: f64,
    pub amplitude: f64,
    pub label: String,
}

fn draw_spectrum_with_peaks<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    s: &Spectrum,
    title: &str,
    y_desc: &str,
    markers: &[Marker],
    f_max: f64,
    peaks: &[FoundPeak],
) -> R
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let kmax = s.bin_of(f_max).max(1);
    let amax = s.amplitude[1.min(kmax)..=kmax]
        .iter()
        .fold(0.0f64, |m, v| m.max(*v));
    let amax = if amax > 0.0 { amax * 1.1 } else { 1.0 };
    let mut chart = ChartBuilder::on(root)
        .caption(title, ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(80)
        .build_cartesian_2d(0.0..s.frequency_hz[kmax], 0.0..amax)?;
    chart
        .configure_mesh()
        .x_desc("frequency (Hz)")
        .y_desc(y_desc)
        .y_label_formatter(&|v| tick(*v, amax))
        .light_line_style(WHITE)
        .draw()?;
    let palette = [
        RGBColor(214, 39, 40),
        RGBColor(44, 160, 44),
        RGBColor(148, 103, 189),
        RGBColor(255, 127, 14),
        RGBColor(140, 86, 75),
    ];
    let mut names: Vec<&str> = Vec::new();
    for m in markers {
        let family = m.label.split_whitespace().next().unwrap_or("");
        let idx = names.iter().position(|n| *n == family).unwrap_or_else(|| {
            names.push(family);
            names.len() - 1
        });
        let c = palette[idx % palette.len()];
        if m.half_width_hz > 0.0 {
            chart.draw_series(std::iter::once(Rectangle::new(
                [
                    (m.frequency_hz - m.half_width_hz, 0.0),
                    (m.frequency_hz + m.half_width_hz, amax),
                ],
                c.mix(0.15).filled(),
            )))?;
        }
        let series = chart.draw_series(LineSeries::new(
            vec![(m.frequency_hz, 0.0), (m.frequency_hz, amax)],
            c.mix(0.7),
        ))?;
        if m.label.ends_with(" 1x") || !m.label.contains(' ') {
            series
                .label(family.to_string())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c));
        }
    }
    let pts: Vec<(f64, f64)> = (0..=kmax)
        .map(|k| (s.frequency_hz[k], s.amplitude[k]))
        .collect();
    chart.draw_series(LineSeries::new(pts, &BLACK))?;
    let shown: Vec<&FoundPeak> = peaks
        .iter()
        .filter(|p| p.frequency_hz <= s.frequency_hz[kmax])
        .collect();
    if !shown.is_empty() {
        let red = RGBColor(214, 39, 40);
        chart
            .draw_series(
                shown
                    .iter()
                    .map(|p| Circle::new((p.frequency_hz, p.amplitude), 5, red.stroke_width(2))),
            )?
            .label("found peak")
            .legend(move |(x, y)| Circle::new((x + 10, y), 5, red.stroke_width(2)));
        chart.draw_series(shown.iter().map(|p| {
            Text::new(
                p.label.clone(),
                (p.frequency_hz, p.amplitude),
                ("sans-serif", 13).into_font().color(&BLACK),
            )
        }))?;
    }
    if !markers.is_empty() || !shown.is_empty() {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .label_font(("sans-serif", 16))
            .draw()?;
    }
    Ok(())
}

/// Spectrum (or envelope spectrum) up to `f_max_hz`, with fault-frequency markers and their bands.
pub fn plot_spectrum(
    out: &mut Output,
    s: &Spectrum,
    title: &str,
    y_desc: &str,
    markers: &[Marker],
    f_max_hz: f64,
) -> AnalysisResult<()> {
    if s.amplitude.len() < 2 {
        return Err(AnalysisError(format!(
            "{}: nothing to plot",
            out.path().display()
        )));
    }
    render!(out, root => draw_spectrum(&root, s, title, y_desc, markers, f_max_hz))
}

/// Viridis-like colour map on [0, 1].
fn colour(v: f64) -> RGBColor {
    const STOPS: [(f64, f64, f64); 6] = [
        (68.0, 1.0, 84.0),
        (65.0, 68.0, 135.0),
        (42.0, 120.0, 142.0),
        (34.0, 168.0, 132.0),
        (122.0, 209.0, 81.0),
        (253.0, 231.0, 37.0),
    ];
    let v = v.clamp(0.0, 1.0) * (STOPS.len() - 1) as f64;
    let i = (v.floor() as usize).min(STOPS.len() - 2);
    let t = v - i as f64;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    let mix = |p: f64, q: f64| (p + (q - p) * t).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// Draws a colour bar for values 0..vmax into `area`.
fn draw_colour_bar<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, vmax: f64, label: &str) -> R
where
    DB::ErrorType: 'static,
{
    let mut bar = ChartBuilder::on(area)
        .margin_top(52)
        .margin_bottom(57)
        .margin_right(10)
        .y_label_area_size(90)
        .build_cartesian_2d(0.0..1.0, 0.0..vmax)?;
    bar.configure_mesh()
        .disable_x_mesh()
        .disable_x_axis()
        .y_desc(label)
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 15))
        .y_label_formatter(&|v| tick(*v, vmax))
        .light_line_style(WHITE)
        .draw()?;
    let steps = 100;
    bar.draw_series((0..steps).map(|i| {
        let (a, b) = (i as f64 / steps as f64, (i + 1) as f64 / steps as f64);
        Rectangle::new([(0.0, a * vmax), (1.0, b * vmax)], colour(a).filled())
    }))?;
    Ok(())
}

/// Row edges on a log axis between geometric midpoints of `centres` (ascending).
fn log_edges(centres: &[f64]) -> Vec<f64> {
    let n = centres.len();
    if n == 1 {
        return vec![centres[0] / 1.1, centres[0] * 1.1];
    }
    let mut e = Vec::with_capacity(n + 1);
    e.push(centres[0] * (centres[0] / centres[1]).sqrt());
    for w in centres.windows(2) {
        e.push((w[0] * w[1]).sqrt());
    }
    e.push(centres[n - 1] * (centres[n - 1] / centres[n - 2]).sqrt());
    e
}

fn draw_scalogram<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    c: &Cwt,
    fs: f64,
    title: &str,
) -> R
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let (main, side) = root.split_horizontally(SIZE.0 - 150);
    let n = c.coefficients[0].len();
    let cols = n.min(900);
    let per = n.div_ceil(cols);
    // Rows by ascending frequency.
    let mut rows: Vec<usize> = (0..c.scales.len()).collect();
    rows.sort_by(|a, b| {
        c.frequencies_hz[*a]
            .partial_cmp(&c.frequencies_hz[*b])
            .unwrap()
    });
    let freqs: Vec<f64> = rows.iter().map(|&r| c.frequencies_hz[r]).collect();
    let edges = log_edges(&freqs);
    let mags: Vec<Vec<f64>> = rows
        .iter()
        .map(|&r| {
            c.coefficients[r]
                .chunks(per)
                .map(|ch| ch.iter().fold(0.0f64, |m, v| m.max(v.abs())))
                .collect()
        })
        .collect();
    let vmax = mags
        .iter()
        .flatten()
        .fold(0.0f64, |m, v| m.max(*v))
        .max(f64::MIN_POSITIVE);
    let t_end = n as f64 / fs;
    let mut chart = ChartBuilder::on(&main)
        .caption(title, ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(80)
        .build_cartesian_2d(0.0..t_end, (edges[0]..edges[edges.len() - 1]).log_scale())?;
    chart
        .configure_mesh()
        .x_desc("time (s)")
        .y_desc("frequency (Hz)")
        .disable_mesh()
        .draw()?;
    let dt = per as f64 / fs;
    chart.draw_series(mags.iter().enumerate().flat_map(|(i, row)| {
        let (f0, f1) = (edges[i], edges[i + 1]);
        row.iter().enumerate().map(move |(j, v)| {
            let t0 = j as f64 * dt;
            Rectangle::new(
                [(t0, f0), ((t0 + dt).min(t_end), f1)],
                colour(v / vmax).filled(),
            )
        })
    }))?;
    draw_colour_bar(&side, vmax, "|coefficient|")?;
    Ok(())
}

/// Scalogram |CWT| with a time axis, a (log) frequency axis and a colour bar.
pub fn plot_scalogram(out: &mut Output, c: &Cwt, fs: f64, title: &str) -> AnalysisResult<()> {
    if c.coefficients.is_empty() || c.coefficients[0].is_empty() {
        return Err(AnalysisError(format!(
            "{}: nothing to plot",
            out.path().display()
        )));
    }
    render!(out, root => draw_scalogram(&root, c, fs, title))
}

/// One series of an x–y plot: points joined by a line (or markers only) with a legend label.
#[derive(Debug, Clone)]
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    /// Join the points with a line (else markers only).
    pub line: bool,
    /// Draw a circle at every point.
    pub markers: bool,
}

fn draw_xy<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    x_desc: &str,
    y_desc: &str,
    series: &[Series],
) -> R
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let all = series.iter().flat_map(|s| s.points.iter());
    let (x0, x1, y0, y1) = all.fold(
        (f64::INFINITY, f64::NEG_INFINITY, 0.0f64, f64::NEG_INFINITY),
        |(a, b, c, d), p| (a.min(p.0), b.max(p.0), c.min(p.1), d.max(p.1)),
    );
    let pad = 0.08 * (x1 - x0).abs().max(f64::MIN_POSITIVE);
    let (x0, x1) = span(x0 - pad, x1 + pad);
    let (y0, y1) = span(y0, y1 * 1.12);
    let mut chart = ChartBuilder::on(root)
        .caption(title, ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(80)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    let xr = x1.abs().max(x0.abs());
    let yr = y1.abs().max(y0.abs());
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .x_label_formatter(&|v| tick(*v, xr))
        .y_label_formatter(&|v| tick(*v, yr))
        .light_line_style(WHITE)
        .draw()?;
    let palette = [
        RGBColor(31, 119, 180),
        RGBColor(214, 39, 40),
        RGBColor(44, 160, 44),
        RGBColor(148, 103, 189),
        RGBColor(255, 127, 14),
    ];
    for (i, s) in series.iter().enumerate() {
        let c = palette[i % palette.len()];
        let style = ShapeStyle::from(c).stroke_width(2);
        // Earlier series get larger markers, so that coinciding points stay visible.
        let radius = (8 - 2 * i as i32).max(3);
        if s.line {
            chart
                .draw_series(LineSeries::new(s.points.clone(), style))?
                .label(s.label.clone())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
        }
        if s.markers {
            let a = chart.draw_series(
                s.points
                    .iter()
                    .map(move |p| Circle::new(*p, radius, c.filled())),
            )?;
            if !s.line {
                a.label(s.label.clone())
                    .legend(move |(x, y)| Circle::new((x + 10, y), radius, c.filled()));
            }
        }
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .label_font(("sans-serif", 16))
        .draw()?;
    Ok(())
}

/// An x–y plot of a few labelled series (lines and/or markers) with a legend.
pub fn plot_xy(
    out: &mut Output,
    title: &str,
    x_desc: &str,
    y_desc: &str,
    series: &[Series],
) -> AnalysisResult<()> {
    if series.iter().all(|s| s.points.is_empty()) {
        return Err(AnalysisError(format!(
            "{}: nothing to plot",
            out.path().display()
        )));
    }
    render!(out, root => draw_xy(&root, title, x_desc, y_desc, series))
}

fn draw_kurtogram<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    k: &Kurtogram,
    fs: f64,
    title: &str,
) -> R
where
    DB::ErrorType: 'static,
{
    draw_kurtogram_band(root, k, fs, title, None)
}

fn draw_kurtogram_band<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    k: &Kurtogram,
    fs: f64,
    title: &str,
    band: Option<(f64, f64)>,
) -> R
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let (main, side) = root.split_horizontally(SIZE.0 - 150);
    let vmax = k
        .levels
        .iter()
        .flatten()
        .fold(0.0f64, |m, b| m.max(b.kurtosis))
        .max(f64::MIN_POSITIVE);
    let nl = k.levels.len() as f64;
    let caption = format!(
        "{title}: best band {} (level {}, SK {:.2})",
        super::band_text(k.best.lo_hz, k.best.hi_hz),
        k.best.level,
        k.best.kurtosis
    );
    let mut chart = ChartBuilder::on(&main)
        .caption(caption, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(80)
        .build_cartesian_2d(0.0..fs / 2.0, 0.0..nl)?;
    chart
        .configure_mesh()
        .x_desc("frequency (Hz)")
        .y_desc("level (coarse bands on top)")
        .disable_mesh()
        .y_labels(0)
        .draw()?;
    chart.draw_series(k.levels.iter().enumerate().flat_map(|(i, l)| {
        let y1 = nl - i as f64;
        l.iter().map(move |b| {
            Rectangle::new(
                [(b.lo_hz, y1 - 1.0), (b.hi_hz, y1)],
                colour(b.kurtosis.max(0.0) / vmax).filled(),
            )
        })
    }))?;
    // Level names at the left edge of each row, in white over the dark end of the colour map.
    chart.draw_series(k.levels.iter().enumerate().map(|(i, l)| {
        Text::new(
            format!("level {}", l[0].level),
            (0.005 * fs, nl - i as f64 - 0.35),
            ("sans-serif", 14).into_font().color(&WHITE),
        )
    }))?;
    if let Some((lo, hi)) = band {
        // The band's own cell when it is a kurtogram band, else its span over every level.
        let row = k.levels.iter().position(|l| {
            l.iter()
                .any(|b| (b.lo_hz - lo).abs() < 1e-6 && (b.hi_hz - hi).abs() < 1e-6)
        });
        let (y0, y1) = match row {
            Some(i) => (nl - i as f64 - 1.0, nl - i as f64),
            None => (0.0, nl),
        };
        let red = RGBColor(214, 39, 40);
        chart.draw_series(std::iter::once(Rectangle::new(
            [(lo, y0), (hi, y1)],
            red.stroke_width(3),
        )))?;
    }
    draw_colour_bar(&side, vmax, "spectral kurtosis")?;
    Ok(())
}

/// The kurtogram as a map of levels (rows, coarse on top) against frequency.
pub fn plot_kurtogram(out: &mut Output, k: &Kurtogram, fs: f64, title: &str) -> AnalysisResult<()> {
    render!(out, root => draw_kurtogram(&root, k, fs, title))
}

/// The evidence of a diagnosis in one figure: the envelope spectrum of the chosen band with the
/// expected lines (and their search windows) and the found peaks marked, above the kurtogram
/// with the band outlined.
#[allow(clippy::too_many_arguments)]
pub fn plot_diagnosis(
    out: &mut Output,
    s: &Spectrum,
    title: &str,
    markers: &[Marker],
    peaks: &[FoundPeak],
    f_max_hz: f64,
    k: &Kurtogram,
    fs: f64,
    band: (f64, f64),
) -> AnalysisResult<()> {
    if s.amplitude.len() < 2 {
        return Err(AnalysisError(format!(
            "{}: nothing to plot",
            out.path().display()
        )));
    }
    render!(out, (SIZE.0, 2 * SIZE.1), root => {
        let (top, bottom) = root.split_vertically(SIZE.1);
        draw_spectrum_with_peaks(&top, s, title, "amplitude", markers, f_max_hz, peaks)
            .and_then(|_| draw_kurtogram_band(&bottom, k, fs, "Kurtogram, chosen band outlined", Some(band)))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::wavelet::{CwtOptions, Wavelet, cwt, log_scales};
    use std::path::PathBuf;

    fn tmpdir(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("bearing-plot-{name}-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    fn sine(n: usize, fs: f64) -> Vec<f64> {
        (0..n)
            .map(|i| (2.0 * std::f64::consts::PI * 50.0 * i as f64 / fs).sin())
            .collect()
    }

    #[test]
    fn png_and_svg_are_written_with_text_and_no_temporary_left() {
        let d = tmpdir("sig");
        let x = sine(4000, 1000.0);
        for name in ["s.png", "s.svg"] {
            save_plot(&d.join(name), |o| {
                plot_signal(o, &x, 1000.0, "Signal", "m/s²")
            })
            .unwrap();
        }
        let png = std::fs::read(d.join("s.png")).unwrap();
        assert_eq!(&png[1..4], b"PNG");
        let svg = std::fs::read_to_string(d.join("s.svg")).unwrap();
        assert!(
            svg.contains("time (s)"),
            "the axis label is rendered as text"
        );
        assert_eq!(std::fs::read_dir(&d).unwrap().count(), 2);
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn spectrum_plot_shows_markers_in_the_legend() {
        let d = tmpdir("spec");
        let s = Spectrum {
            frequency_hz: (0..500).map(|k| k as f64).collect(),
            amplitude: (0..500).map(|k| (k % 50) as f64).collect(),
        };
        let m = vec![
            Marker {
                label: "BPFO 1x".into(),
                frequency_hz: 107.0,
                half_width_hz: 2.0,
            },
            Marker {
                label: "BPFO 2x".into(),
                frequency_hz: 214.0,
                half_width_hz: 2.0,
            },
        ];
        save_plot(&d.join("e.svg"), |o| {
            plot_spectrum(o, &s, "Envelope spectrum", "amplitude", &m, 400.0)
        })
        .unwrap();
        assert!(
            std::fs::read_to_string(d.join("e.svg"))
                .unwrap()
                .contains("BPFO")
        );
        save_plot(&d.join("e.png"), |o| {
            plot_spectrum(o, &s, "Envelope spectrum", "amplitude", &m, 400.0)
        })
        .unwrap();
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn scalogram_has_time_and_frequency_axes_and_a_colour_bar() {
        let d = tmpdir("cwt");
        let x = sine(2000, 1000.0);
        let c = cwt(
            &x,
            1000.0,
            Wavelet::Morl,
            &log_scales(2.0, 64.0, 16).unwrap(),
            &CwtOptions::default(),
        )
        .unwrap();
        save_plot(&d.join("c.svg"), |o| {
            plot_scalogram(o, &c, 1000.0, "Scalogram")
        })
        .unwrap();
        let svg = std::fs::read_to_string(d.join("c.svg")).unwrap();
        assert!(
            svg.contains("time (s)")
                && svg.contains("frequency (Hz)")
                && svg.contains("|coefficient|")
        );
        save_plot(&d.join("c.png"), |o| {
            plot_scalogram(o, &c, 1000.0, "Scalogram")
        })
        .unwrap();
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn unknown_extension_is_refused_before_anything_is_written() {
        let d = tmpdir("ext");
        let e = save_plot(&d.join("s.jpg"), |o| {
            plot_signal(o, &sine(100, 100.0), 100.0, "x", "y")
        })
        .unwrap_err();
        assert!(e.0.contains(".png or .svg"), "{e}");
        assert_eq!(std::fs::read_dir(&d).unwrap().count(), 0);
        std::fs::remove_dir_all(&d).unwrap();
    }
}
