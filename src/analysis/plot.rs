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
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{FontStyle, register_font};
use std::path::Path;
use std::sync::Once;

const FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");
const SIZE: (u32, u32) = (1000, 560);

/// Text sizes of every figure (plotters' font size; the em is about 0.8 of it in pixels):
/// titles, tick labels, axis names and legends. The case-study page shows a 1000 px figure no
/// narrower than 600 px, where a tick label is still as large as 12 px text.
pub const TITLE_PX: u32 = 28;
/// Tick labels.
pub const TICK_PX: u32 = 24;
/// Axis names.
pub const AXIS_PX: u32 = 24;
/// Legend entries.
pub const LEGEND_PX: u32 = 22;
/// Width of the legend column beside a spectrum (px): the legend never covers data.
const LEGEND_W: u32 = 215;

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
    /// The legend text (`BPFO`, `2·BSF`, …).
    pub label: String,
    /// Where the line is drawn (Hz).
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
        Err(AnalysisError::Plot {
            path: path.to_path_buf(),
            why: "plots are written as .png or .svg".into(),
        })
    }
}

/// Opens a plot output: checks the extension and the destination (see [`Output::create`]).
pub fn open_plot(path: &Path) -> AnalysisResult<Output> {
    check_plot_path(path)?;
    Ok(Output::create(path)?)
}

/// Draws a figure, writes it to `path` and moves it into place (nothing left on failure).
pub fn save_plot(
    path: &Path,
    draw: impl FnOnce(&mut Output) -> AnalysisResult<()>,
) -> AnalysisResult<()> {
    let mut out = open_plot(path)?;
    draw(&mut out)?;
    Ok(out.commit()?)
}

fn nothing_to_plot(out: &Output) -> AnalysisError {
    AnalysisError::Plot {
        path: out.path().to_path_buf(),
        why: "nothing to plot".into(),
    }
}

fn failed(out: &Output, e: impl std::fmt::Display) -> AnalysisError {
    AnalysisError::Plot {
        path: out.path().to_path_buf(),
        why: format!("cannot write the plot: {e}"),
    }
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

#[allow(clippy::too_many_arguments)]
fn draw_signal<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    x: &[f64],
    fs: f64,
    t0: f64,
    title: &str,
    unit: &str,
) -> R
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let pts: Vec<(f64, f64)> = decimate(x, fs, 2000)
        .into_iter()
        .map(|(t, v)| (t0 + t, v))
        .collect();
    let (lo, hi) = pts
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p.1), b.max(p.1))
        });
    let (lo, hi) = span(lo, hi);
    let t_end = t0 + x.len() as f64 / fs;
    let mut chart = ChartBuilder::on(root)
        .caption(title, ("sans-serif", TITLE_PX))
        .margin(12)
        .x_label_area_size(55)
        .y_label_area_size(120)
        .build_cartesian_2d(t0..t_end, lo..hi)?;
    let range = hi.abs().max(lo.abs());
    let t_range = t_end - t0;
    chart
        .configure_mesh()
        .x_desc("time (s)")
        .y_desc(unit)
        .label_style(("sans-serif", TICK_PX))
        .axis_desc_style(("sans-serif", AXIS_PX))
        .x_label_formatter(&|v| tick(*v, t_range))
        .y_label_formatter(&|v| tick(*v, range))
        .light_line_style(WHITE)
        .draw()?;
    chart.draw_series(LineSeries::new(pts, &BLUE))?;
    Ok(())
}

/// Time signal, the time axis from 0.
pub fn plot_signal(
    out: &mut Output,
    x: &[f64],
    fs: f64,
    title: &str,
    unit: &str,
) -> AnalysisResult<()> {
    plot_signal_from(out, x, fs, 0.0, title, unit)
}

/// Time signal whose first sample is at `t0_s`: the time axis shows the real time.
pub fn plot_signal_from(
    out: &mut Output,
    x: &[f64],
    fs: f64,
    t0_s: f64,
    title: &str,
    unit: &str,
) -> AnalysisResult<()> {
    if x.is_empty() {
        return Err(nothing_to_plot(out));
    }
    render!(out, root => draw_signal(&root, x, fs, t0_s, title, unit))
}

/// A found peak on a spectrum plot: frequency, amplitude and a short label.
#[derive(Debug, Clone)]
pub struct FoundPeak {
    /// Its frequency (Hz).
    pub frequency_hz: f64,
    /// Its amplitude, in the spectrum's unit.
    pub amplitude: f64,
    /// The text beside it.
    pub label: String,
}

/// How a spectrum figure is drawn beyond its markers.
#[derive(Debug, Clone, Default)]
pub struct SpectrumStyle {
    /// Sideband markers: dashed lines without a band, one legend entry per label (e.g.
    /// "BPFI ±f_r"), coloured as the family named by the label's first word.
    pub sidebands: Vec<Marker>,
    /// `Some(range)`: the amplitude in dB (20·log10 of the amplitude in its unit), from `range`
    /// dB below the highest point shown; `None`: linear from 0.
    pub db_range: Option<f64>,
}

/// 20·log10(a), floored far below any line.
fn db(a: f64) -> f64 {
    20.0 * a.max(1e-30).log10()
}

/// What one spectrum panel shows.
struct SpectrumFigure<'a> {
    s: &'a Spectrum,
    title: &'a str,
    y_desc: &'a str,
    markers: &'a [Marker],
    f_max: f64,
    style: &'a SpectrumStyle,
    peaks: &'a [FoundPeak],
}

impl SpectrumFigure<'_> {
    fn kmax(&self) -> usize {
        self.s
            .bin_of(self.f_max)
            .max(1)
            .min(self.s.amplitude.len() - 1)
    }

    /// The y range that shows every point of the panel (in dB when the style says so).
    fn y_range(&self) -> (f64, f64) {
        let kmax = self.kmax();
        let amax = self.s.amplitude[1.min(kmax)..=kmax]
            .iter()
            .fold(0.0f64, |m, v| m.max(*v));
        match self.style.db_range {
            Some(range) => {
                let top = if amax > 0.0 { db(amax) + 6.0 } else { 0.0 };
                (top - range.max(1.0), top)
            }
            None => (0.0, if amax > 0.0 { amax * 1.1 } else { 1.0 }),
        }
    }
}

const PALETTE: [RGBColor; 7] = [
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(140, 86, 75),
    RGBColor(31, 119, 180),
    RGBColor(227, 119, 194),
];

/// One entry of a legend column.
enum Legend {
    /// A solid line, with its shaded band when `banded`.
    Line(RGBColor, bool, String),
    Dashed(RGBColor, String),
    Circle(RGBColor, String),
}

/// Draws the legend entries top-down into `area` (a column beside the chart).
fn draw_legend<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, entries: &[Legend]) -> R
where
    DB::ErrorType: 'static,
{
    let font = ("sans-serif", LEGEND_PX)
        .into_font()
        .color(&BLACK)
        .pos(Pos::new(HPos::Left, VPos::Center));
    let step = (LEGEND_PX as f64 * 1.45).round() as i32;
    for (i, e) in entries.iter().enumerate() {
        let y = 30 + i as i32 * step;
        let (x0, x1) = (6, 36);
        let text = match e {
            Legend::Line(c, banded, t) => {
                if *banded {
                    area.draw(&Rectangle::new(
                        [(x0 + 10, y - 8), (x1 - 10, y + 8)],
                        c.mix(0.25).filled(),
                    ))?;
                }
                area.draw(&PathElement::new(vec![(x0, y), (x1, y)], c.stroke_width(2)))?;
                t
            }
            Legend::Dashed(c, t) => {
                for k in 0..3 {
                    let a = x0 + 11 * k;
                    area.draw(&PathElement::new(
                        vec![(a, y), (a + 7, y)],
                        c.stroke_width(2),
                    ))?;
                }
                t
            }
            Legend::Circle(c, t) => {
                area.draw(&Circle::new(((x0 + x1) / 2, y), 5, c.stroke_width(2)))?;
                t
            }
        };
        area.draw(&Text::new(text.clone(), (x1 + 8, y), font.clone()))?;
    }
    Ok(())
}

/// The colour of the family named by the label's first word, and whether the family is new.
/// The bearing's lines keep one colour in every plot (BPFO red, BPFI green, 2×BSF purple, BSF
/// orange, FTF brown, f_r blue); other families take the rest of the palette in order.
fn family_colour(label: &str, names: &mut Vec<String>) -> (RGBColor, bool) {
    const FIXED: [(&str, usize); 7] = [
        ("BPFO", 0),
        ("BPFI", 1),
        ("2×BSF", 2),
        ("2xBSF", 2),
        ("BSF", 3),
        ("FTF", 4),
        ("f_r", 5),
    ];
    let family = label.split_whitespace().next().unwrap_or("");
    let new = !names.iter().any(|n| n == family);
    if new {
        names.push(family.to_string());
    }
    let others = names
        .iter()
        .filter(|n| !FIXED.iter().any(|(f, _)| f == n))
        .position(|n| n == family);
    let i = match (FIXED.iter().find(|(f, _)| *f == family), others) {
        (Some((_, i)), _) => *i,
        (None, Some(k)) => 6 + k,
        (None, None) => 6,
    };
    (PALETTE[i % PALETTE.len()], new)
}

fn draw_spectrum_figure<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    f: &SpectrumFigure,
    y_range: (f64, f64),
) -> R
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let root = root.titled(f.title, ("sans-serif", TITLE_PX))?;
    let (w, _) = root.dim_in_pixel();
    let (main, side) = root.split_horizontally(w.saturating_sub(LEGEND_W));
    let s = f.s;
    let kmax = f.kmax();
    let (y0, y1) = y_range;
    let dbs = f.style.db_range.is_some();
    let y = move |a: f64| if dbs { db(a).clamp(y0, y1) } else { a };
    let mut chart = ChartBuilder::on(&main)
        .margin(12)
        .margin_top(4)
        .x_label_area_size(55)
        .y_label_area_size(120)
        .build_cartesian_2d(0.0..s.frequency_hz[kmax], y0..y1)?;
    let yr = y0.abs().max(y1.abs());
    chart
        .configure_mesh()
        .x_desc("frequency (Hz)")
        .y_desc(f.y_desc)
        .label_style(("sans-serif", TICK_PX))
        .axis_desc_style(("sans-serif", AXIS_PX))
        .x_label_formatter(&|v| format!("{v:.0}"))
        .y_label_formatter(&|v| tick(*v, yr))
        .light_line_style(WHITE)
        .draw()?;
    let mut names: Vec<String> = Vec::new();
    let mut legend = Vec::new();
    for m in f.markers {
        let family = m.label.split_whitespace().next().unwrap_or("");
        let (c, new) = family_colour(family, &mut names);
        if m.half_width_hz > 0.0 {
            chart.draw_series(std::iter::once(Rectangle::new(
                [
                    (m.frequency_hz - m.half_width_hz, y0),
                    (m.frequency_hz + m.half_width_hz, y1),
                ],
                c.mix(0.15).filled(),
            )))?;
        }
        chart.draw_series(LineSeries::new(
            vec![(m.frequency_hz, y0), (m.frequency_hz, y1)],
            c.mix(0.7).stroke_width(2),
        ))?;
        if new {
            // The label without its harmonic number: "BPFO 1x" → "BPFO".
            let name = match m.label.rsplit_once(' ') {
                Some((head, _)) => head,
                None => &m.label,
            };
            legend.push(Legend::Line(c, m.half_width_hz > 0.0, name.to_string()));
        }
    }
    let mut sideband_labels: Vec<&str> = Vec::new();
    for m in &f.style.sidebands {
        let (c, _) = family_colour(&m.label, &mut names);
        chart.draw_series(DashedLineSeries::new(
            vec![(m.frequency_hz, y0), (m.frequency_hz, y1)],
            7,
            5,
            c.mix(0.8).stroke_width(2),
        ))?;
        if !sideband_labels.contains(&m.label.as_str()) {
            sideband_labels.push(&m.label);
            legend.push(Legend::Dashed(c, m.label.clone()));
        }
    }
    let pts: Vec<(f64, f64)> = (0..=kmax)
        .map(|k| (s.frequency_hz[k], y(s.amplitude[k])))
        .collect();
    chart.draw_series(LineSeries::new(pts, &BLACK))?;
    let shown: Vec<&FoundPeak> = f
        .peaks
        .iter()
        .filter(|p| p.frequency_hz <= s.frequency_hz[kmax])
        .collect();
    if !shown.is_empty() {
        let red = RGBColor(214, 39, 40);
        chart.draw_series(
            shown
                .iter()
                .map(|p| Circle::new((p.frequency_hz, y(p.amplitude)), 6, red.stroke_width(2))),
        )?;
        chart.draw_series(shown.iter().map(|p| {
            Text::new(
                p.label.clone(),
                (p.frequency_hz, y(p.amplitude)),
                ("sans-serif", 16).into_font().color(&BLACK),
            )
        }))?;
        legend.push(Legend::Circle(red, "found peak".into()));
    }
    draw_legend(&side, &legend)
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
    plot_spectrum_styled(
        out,
        s,
        title,
        y_desc,
        markers,
        f_max_hz,
        &SpectrumStyle::default(),
    )
}

fn check_spectrum(out: &Output, s: &Spectrum) -> AnalysisResult<()> {
    if s.amplitude.len() < 2 || s.frequency_hz.len() != s.amplitude.len() {
        return Err(nothing_to_plot(out));
    }
    Ok(())
}

/// [`plot_spectrum`] with sidebands and a dB amplitude axis as `style` says.
pub fn plot_spectrum_styled(
    out: &mut Output,
    s: &Spectrum,
    title: &str,
    y_desc: &str,
    markers: &[Marker],
    f_max_hz: f64,
    style: &SpectrumStyle,
) -> AnalysisResult<()> {
    check_spectrum(out, s)?;
    let f = SpectrumFigure {
        s,
        title,
        y_desc,
        markers,
        f_max: f_max_hz,
        style,
        peaks: &[],
    };
    render!(out, root => draw_spectrum_figure(&root, &f, f.y_range()))
}

/// Height (px) of one panel of a stacked figure.
const PANEL_H: u32 = 430;

/// Spectra stacked one above the other on the same axes (the same amplitude range in every
/// panel, so that levels compare at a glance), each panel titled by its `(spectrum, title)`.
pub fn plot_spectrum_panels(
    out: &mut Output,
    panels: &[(&Spectrum, String)],
    y_desc: &str,
    markers: &[Marker],
    f_max_hz: f64,
    style: &SpectrumStyle,
) -> AnalysisResult<()> {
    if panels.is_empty() {
        return Err(nothing_to_plot(out));
    }
    for (s, _) in panels {
        check_spectrum(out, s)?;
    }
    let figs: Vec<SpectrumFigure> = panels
        .iter()
        .map(|(s, title)| SpectrumFigure {
            s,
            title,
            y_desc,
            markers,
            f_max: f_max_hz,
            style,
            peaks: &[],
        })
        .collect();
    let ranges: Vec<(f64, f64)> = figs.iter().map(|f| f.y_range()).collect();
    let top = ranges.iter().map(|r| r.1).fold(f64::NEG_INFINITY, f64::max);
    let bottom = match style.db_range {
        Some(range) => top - range.max(1.0),
        None => 0.0,
    };
    let n = figs.len() as u32;
    render!(out, (SIZE.0, n * PANEL_H), root => {
        let areas = root.split_evenly((figs.len(), 1));
        figs.iter()
            .zip(&areas)
            .try_for_each(|(f, a)| draw_spectrum_figure(a, f, (bottom, top)))
    })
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

/// Draws a colour bar for values lo..hi into `area`.
fn draw_colour_bar<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (lo, hi): (f64, f64),
    label: &str,
    margins: (u32, u32),
    whole_ticks: bool,
) -> R
where
    DB::ErrorType: 'static,
{
    let mut bar = ChartBuilder::on(area)
        .margin_top(margins.0)
        .margin_bottom(margins.1)
        .margin_right(10)
        .y_label_area_size(100)
        .build_cartesian_2d(0.0..1.0, lo..hi)?;
    let range = lo.abs().max(hi.abs());
    bar.configure_mesh()
        .disable_x_mesh()
        .disable_x_axis()
        .y_desc(label)
        .label_style(("sans-serif", TICK_PX - 2))
        .axis_desc_style(("sans-serif", AXIS_PX - 3))
        .y_label_formatter(&|v| {
            if whole_ticks {
                format!("{v:.0}")
            } else {
                tick(*v, range)
            }
        })
        .light_line_style(WHITE)
        .draw()?;
    let steps = 100;
    bar.draw_series((0..steps).map(|i| {
        let (a, b) = (i as f64 / steps as f64, (i + 1) as f64 / steps as f64);
        Rectangle::new(
            [(0.0, lo + a * (hi - lo)), (1.0, lo + b * (hi - lo))],
            colour(a).filled(),
        )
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

/// Round tick values for a log axis over [lo, hi]: 1-2-5 per decade when that gives at least
/// four, else 1, 1.5, 2, 3, 4, 5, 7; every decade alone when even 1-2-5 gives more than twelve.
pub fn log_ticks(lo: f64, hi: f64) -> Vec<f64> {
    if !(lo > 0.0 && hi > lo && lo.is_finite() && hi.is_finite()) {
        return Vec::new();
    }
    let within = |mantissas: &[f64]| -> Vec<f64> {
        let (d0, d1) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
        (d0..=d1)
            .flat_map(|d| mantissas.iter().map(move |m| m * 10f64.powi(d)))
            .filter(|v| *v >= lo * (1.0 - 1e-9) && *v <= hi * (1.0 + 1e-9))
            .collect()
    };
    let coarse = within(&[1.0, 2.0, 5.0]);
    if coarse.len() > 12 {
        within(&[1.0])
    } else if coarse.len() >= 4 {
        coarse
    } else {
        within(&[1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 7.0])
    }
}

/// How a scalogram is drawn.
#[derive(Debug, Clone, Copy)]
pub struct ScalogramStyle {
    /// Time of the first sample (s): the time axis shows the real time.
    pub t0_s: f64,
    /// Colour range in dB below the largest |coefficient| (20·log10 |c| / max |c|).
    pub db_range: f64,
}

impl Default for ScalogramStyle {
    fn default() -> Self {
        ScalogramStyle {
            t0_s: 0.0,
            db_range: 40.0,
        }
    }
}

/// The scalogram as rows of |coefficient| (max per pixel column), by ascending frequency.
struct ScalogramImage {
    freqs: Vec<f64>,
    mags: Vec<Vec<f64>>,
    /// Time per column (s) and the whole span (s).
    dt: f64,
    span: f64,
}

impl ScalogramImage {
    fn new(c: &Cwt, fs: f64) -> ScalogramImage {
        let n = c.coefficients[0].len();
        let cols = n.min(900);
        let per = n.div_ceil(cols);
        let mut rows: Vec<usize> = (0..c.scales.len()).collect();
        rows.sort_by(|a, b| c.frequencies_hz[*a].total_cmp(&c.frequencies_hz[*b]));
        ScalogramImage {
            freqs: rows.iter().map(|&r| c.frequencies_hz[r]).collect(),
            mags: rows
                .iter()
                .map(|&r| {
                    c.coefficients[r]
                        .chunks(per)
                        .map(|ch| ch.iter().fold(0.0f64, |m, v| m.max(v.abs())))
                        .collect()
                })
                .collect(),
            dt: per as f64 / fs,
            span: n as f64 / fs,
        }
    }

    fn max(&self) -> f64 {
        self.mags
            .iter()
            .flatten()
            .fold(0.0f64, |m, v| m.max(*v))
            .max(f64::MIN_POSITIVE)
    }
}

fn draw_scalogram_image<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    img: &ScalogramImage,
    title: &str,
    style: &ScalogramStyle,
    vmax: f64,
) -> R
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let root = root.titled(title, ("sans-serif", TITLE_PX))?;
    let (w, _) = root.dim_in_pixel();
    let (main, side) = root.split_horizontally(w.saturating_sub(150));
    let edges = log_edges(&img.freqs);
    let (f_lo, f_hi) = (edges[0], edges[edges.len() - 1]);
    let t0 = style.t0_s;
    let t_end = t0 + img.span;
    let (top, bottom) = (4, 67);
    let mut chart = ChartBuilder::on(&main)
        .margin(12)
        .margin_top(top)
        .x_label_area_size(bottom - 12)
        .y_label_area_size(95)
        .build_cartesian_2d(
            t0..t_end,
            (f_lo..f_hi)
                .log_scale()
                .with_key_points(log_ticks(f_lo, f_hi)),
        )?;
    let t_range = img.span;
    chart
        .configure_mesh()
        .x_desc("time (s)")
        .y_desc("pseudo-frequency (Hz)")
        .label_style(("sans-serif", TICK_PX))
        .axis_desc_style(("sans-serif", AXIS_PX))
        .x_label_formatter(&|v| tick(*v, t_range))
        .y_label_formatter(&|v| format!("{v:.0}"))
        .disable_mesh()
        .draw()?;
    let range = style.db_range.max(1.0);
    let dt = img.dt;
    chart.draw_series(img.mags.iter().enumerate().flat_map(|(i, row)| {
        let (f0, f1) = (edges[i], edges[i + 1]);
        row.iter().enumerate().map(move |(j, v)| {
            let a = t0 + j as f64 * dt;
            let level = (db(*v / vmax) + range) / range;
            Rectangle::new([(a, f0), ((a + dt).min(t_end), f1)], colour(level).filled())
        })
    }))?;
    draw_colour_bar(
        &side,
        (-range, 0.0),
        "dB re max |coefficient|",
        (top + 12, bottom),
        true,
    )?;
    Ok(())
}

fn check_cwt(out: &Output, c: &Cwt) -> AnalysisResult<()> {
    if c.coefficients.is_empty() || c.coefficients[0].is_empty() {
        return Err(nothing_to_plot(out));
    }
    Ok(())
}

/// Scalogram |CWT| with a time axis, a (log) frequency axis and a dB colour bar.
pub fn plot_scalogram(out: &mut Output, c: &Cwt, fs: f64, title: &str) -> AnalysisResult<()> {
    plot_scalogram_styled(out, c, fs, title, &ScalogramStyle::default())
}

/// [`plot_scalogram`] with the time origin and colour range of `style`.
pub fn plot_scalogram_styled(
    out: &mut Output,
    c: &Cwt,
    fs: f64,
    title: &str,
    style: &ScalogramStyle,
) -> AnalysisResult<()> {
    check_cwt(out, c)?;
    let img = ScalogramImage::new(c, fs);
    render!(out, root => draw_scalogram_image(&root, &img, title, style, img.max()))
}

/// Scalograms stacked one above the other with one colour scale (dB below the largest
/// |coefficient| of all panels), each titled by its `(cwt, title)`.
pub fn plot_scalogram_panels(
    out: &mut Output,
    panels: &[(&Cwt, String)],
    fs: f64,
    style: &ScalogramStyle,
) -> AnalysisResult<()> {
    if panels.is_empty() {
        return Err(nothing_to_plot(out));
    }
    for (c, _) in panels {
        check_cwt(out, c)?;
    }
    let imgs: Vec<ScalogramImage> = panels
        .iter()
        .map(|(c, _)| ScalogramImage::new(c, fs))
        .collect();
    let vmax = imgs.iter().map(|i| i.max()).fold(0.0, f64::max);
    let n = panels.len() as u32;
    render!(out, (SIZE.0, n * PANEL_H), root => {
        let areas = root.split_evenly((panels.len(), 1));
        imgs.iter()
            .zip(panels)
            .zip(&areas)
            .try_for_each(|((img, (_, title)), a)| draw_scalogram_image(a, img, title, style, vmax))
    })
}

/// One series of an x–y plot: points joined by a line (or markers only) with a legend label.
#[derive(Debug, Clone)]
pub struct Series {
    /// The legend text.
    pub label: String,
    /// (x, y) in the axes' units, in drawing order.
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
        .caption(title, ("sans-serif", TITLE_PX))
        .margin(12)
        .x_label_area_size(55)
        .y_label_area_size(120)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    let xr = x1.abs().max(x0.abs());
    let yr = y1.abs().max(y0.abs());
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .label_style(("sans-serif", TICK_PX))
        .axis_desc_style(("sans-serif", AXIS_PX))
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
        .label_font(("sans-serif", LEGEND_PX))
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
        return Err(nothing_to_plot(out));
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
        .caption(caption, ("sans-serif", TITLE_PX - 4))
        .margin(12)
        .x_label_area_size(55)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..fs / 2.0, 0.0..nl)?;
    chart
        .configure_mesh()
        .x_desc("frequency (Hz)")
        .y_desc("level (coarse bands on top)")
        .label_style(("sans-serif", TICK_PX))
        .axis_desc_style(("sans-serif", AXIS_PX))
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
    draw_colour_bar(&side, (0.0, vmax), "spectral kurtosis", (52, 67), false)?;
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
    passes: Option<&PassPanel>,
) -> AnalysisResult<()> {
    check_spectrum(out, s)?;
    let style = SpectrumStyle::default();
    let f = SpectrumFigure {
        s,
        title,
        y_desc: "amplitude",
        markers,
        f_max: f_max_hz,
        style: &style,
        peaks,
    };
    let panels = if passes.is_some() { 3 } else { 2 };
    render!(out, (SIZE.0, panels * SIZE.1), root => {
        let (top, rest) = root.split_vertically(SIZE.1);
        let (middle, bottom) = rest.split_vertically(SIZE.1);
        draw_spectrum_figure(&top, &f, f.y_range())
            .and_then(|_| draw_kurtogram_band(&middle, k, fs, "Kurtogram, chosen band outlined", Some(band)))
            .and_then(|_| match passes {
                Some(p) => draw_passes(&bottom, p),
                None => Ok(()),
            })
    })
}

/// A stretch of the signal with the entry and exit of each ball pass over the spall marked
/// (`bearing diagnose --plot` when the spall width was read).
#[derive(Debug, Clone)]
pub struct PassPanel<'a> {
    /// The signal over the stretch.
    pub samples: &'a [f64],
    /// Its sampling rate (Hz).
    pub fs: f64,
    /// The time of its first sample (s).
    pub t0_s: f64,
    /// (entry, exit) times (s) within the stretch.
    pub pairs_s: Vec<(f64, f64)>,
    /// The panel's title.
    pub title: String,
}

fn draw_passes<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, p: &PassPanel) -> R
where
    DB::ErrorType: 'static,
{
    draw_signal(root, p.samples, p.fs, p.t0_s, &p.title, "signal")?;
    let (lo, hi) = p
        .samples
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(*v), b.max(*v))
        });
    let (lo, hi) = span(lo, hi);
    let t_end = p.t0_s + p.samples.len() as f64 / p.fs;
    // The same plotting area as draw_signal's chart, so that the lines fall on its time axis.
    let mut chart = ChartBuilder::on(root)
        .caption(&p.title, ("sans-serif", TITLE_PX))
        .margin(12)
        .x_label_area_size(55)
        .y_label_area_size(120)
        .build_cartesian_2d(p.t0_s..t_end, lo..hi)?;
    let entry = ShapeStyle::from(RGBColor(44, 160, 44)).stroke_width(2);
    let exit = ShapeStyle::from(RGBColor(214, 39, 40)).stroke_width(2);
    for &(a, b) in &p.pairs_s {
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(a, lo), (a, hi)],
            entry,
        )))?;
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(b, lo), (b, hi)],
            exit,
        )))?;
    }
    Ok(())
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

    /// The text elements of an SVG: (x, trimmed text).
    fn svg_texts(svg: &str) -> Vec<(f64, String)> {
        svg.split("<text ")
            .skip(1)
            .filter_map(|t| {
                let x = t.split("x=\"").nth(1)?.split('"').next()?.parse().ok()?;
                let body = t.split_once('>')?.1.split("</text>").next()?;
                Some((x, body.trim().to_string()))
            })
            .collect()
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
    fn log_ticks_give_round_values_across_the_scalogram_band_each_once() {
        assert_eq!(
            log_ticks(3900.0, 24500.0),
            vec![4000.0, 5000.0, 7000.0, 10000.0, 15000.0, 20000.0]
        );
        // A wide band: 1-2-5 per decade.
        assert_eq!(
            log_ticks(9.0, 1100.0),
            vec![10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0]
        );
        assert!(log_ticks(0.0, 10.0).is_empty());
    }

    #[test]
    fn time_axes_start_at_the_first_sample_time() {
        let d = tmpdir("t0");
        let x = sine(1000, 1000.0);
        save_plot(&d.join("s.svg"), |o| {
            plot_signal_from(o, &x, 1000.0, 100.0, "Signal", "m/s²")
        })
        .unwrap();
        let c = cwt(
            &x,
            1000.0,
            Wavelet::Morl,
            &log_scales(2.0, 64.0, 8).unwrap(),
            &CwtOptions::default(),
        )
        .unwrap();
        let style = ScalogramStyle {
            t0_s: 100.0,
            db_range: 40.0,
        };
        save_plot(&d.join("c.svg"), |o| {
            plot_scalogram_styled(o, &c, 1000.0, "Scalogram", &style)
        })
        .unwrap();
        for f in ["s.svg", "c.svg"] {
            let svg = std::fs::read_to_string(d.join(f)).unwrap();
            let texts = svg_texts(&svg);
            assert!(
                texts.iter().any(|(_, t)| t == "100.00"),
                "{f}: no tick at t = 100 s: {texts:?}"
            );
        }
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn a_db_axis_spans_its_range_below_the_highest_point() {
        let s = Spectrum {
            frequency_hz: (0..500).map(|k| k as f64).collect(),
            amplitude: (0..500)
                .map(|k| if k == 100 { 0.1 } else { 1e-6 })
                .collect(),
        };
        let style = SpectrumStyle {
            sidebands: Vec::new(),
            db_range: Some(100.0),
        };
        let f = SpectrumFigure {
            s: &s,
            title: "",
            y_desc: "",
            markers: &[],
            f_max: 400.0,
            style: &style,
            peaks: &[],
        };
        let (lo, hi) = f.y_range();
        assert!((hi - (-20.0 + 6.0)).abs() < 1e-9, "{hi}");
        assert!((hi - lo - 100.0).abs() < 1e-9, "{lo}");
        // The floor at -120 dB lies below the range: drawn on its bottom edge.
    }

    #[test]
    fn spectrum_legend_sits_in_a_column_beside_the_chart_with_sidebands_listed() {
        let d = tmpdir("legend");
        let s = Spectrum {
            frequency_hz: (0..500).map(|k| k as f64).collect(),
            amplitude: (0..500).map(|k| (k % 50) as f64).collect(),
        };
        let m = vec![Marker {
            label: "BPFI 1x".into(),
            frequency_hz: 181.0,
            half_width_hz: 2.0,
        }];
        let style = SpectrumStyle {
            sidebands: [156.0, 206.0]
                .map(|f| Marker {
                    label: "BPFI ±f_r".into(),
                    frequency_hz: f,
                    half_width_hz: 0.0,
                })
                .to_vec(),
            db_range: None,
        };
        save_plot(&d.join("e.svg"), |o| {
            plot_spectrum_styled(o, &s, "Envelope", "amplitude", &m, 400.0, &style)
        })
        .unwrap();
        let texts = svg_texts(&std::fs::read_to_string(d.join("e.svg")).unwrap());
        for label in ["BPFI", "BPFI ±f_r"] {
            let (x, _) = texts
                .iter()
                .find(|(_, t)| t == label)
                .unwrap_or_else(|| panic!("no legend entry {label}: {texts:?}"));
            assert!(
                *x >= (SIZE.0 - LEGEND_W) as f64,
                "{label} at x = {x}: on the chart"
            );
        }
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn bearing_lines_keep_their_colour_whatever_the_order_of_the_markers() {
        let (mut a, mut b) = (Vec::new(), Vec::new());
        let first = family_colour("f_r (shaft) 1x", &mut a);
        family_colour("BPFO 1x", &mut b);
        family_colour("other 1x", &mut b);
        let later = family_colour("f_r (shaft) 1x", &mut b);
        assert_eq!(first.0, later.0);
        assert!(first.1 && later.1, "new in both lists");
        assert_eq!(
            family_colour("2×BSF 1x", &mut a).0,
            family_colour("2xBSF 1x", &mut b).0
        );
        assert!(!family_colour("f_r ±1", &mut a).1, "known by then");
    }

    #[test]
    fn unknown_extension_is_refused_before_anything_is_written() {
        let d = tmpdir("ext");
        let e = save_plot(&d.join("s.jpg"), |o| {
            plot_signal(o, &sine(100, 100.0), 100.0, "x", "y")
        })
        .unwrap_err();
        let AnalysisError::Plot { path, why } = e else {
            panic!("{e:?}")
        };
        assert_eq!(path, d.join("s.jpg"));
        assert_eq!(why, "plots are written as .png or .svg");
        assert_eq!(std::fs::read_dir(&d).unwrap().count(), 0);
        std::fs::remove_dir_all(&d).unwrap();
    }
}
