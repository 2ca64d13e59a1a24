//! `bearing spectrum`: windowed amplitude spectrum, optionally Welch-averaged.

use crate::analysis::io::write_spectrum_csv;
use crate::analysis::plot::plot_spectrum;
use crate::analysis::spectrum::{SpectrumOptions, Window, amplitude_spectrum};
use crate::atomic_file::{Output, OutputError, OutputProblem};
use crate::cli::signal_input::{BearingArgs, SignalArgs, fault_markers};
use crate::cli::{CliError, CliResult, commit, open_out, open_plot, print, write_stdout};
use clap::Args;
use std::path::PathBuf;

/// Amplitude spectrum (amplitude-correct: a sinusoid of amplitude A reads A), Hann window by default.
#[derive(Args, Debug)]
pub struct SpectrumArgs {
    /// The signal to analyse.
    #[command(flatten)]
    pub signal: SignalArgs,
    /// Window: hann, hamming, rect, flattop.
    #[arg(long, default_value = "hann")]
    pub window: String,
    /// Welch averaging with segments of this many samples (default: one segment, the whole signal).
    #[arg(long, value_name = "SAMPLES")]
    pub segment: Option<usize>,
    /// Welch overlap fraction in [0, 1).
    #[arg(long, default_value_t = 0.5)]
    pub overlap: f64,
    /// Zero-pad each FFT to this length.
    #[arg(long)]
    pub nfft: Option<usize>,
    /// Subtract the mean of each segment first.
    #[arg(long)]
    pub detrend: bool,
    /// The bearing, if its fault frequencies should be marked (optional).
    #[command(flatten)]
    pub bearing: BearingArgs,
    /// Output CSV `frequency_hz,amplitude` (default: standard output when it is a pipe or a
    /// file; a terminal gets a summary of the highest peaks instead).
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
    /// Plot (PNG or SVG by extension), with fault bands when the bearing is given.
    #[arg(long, value_name = "FILE.png")]
    pub plot: Option<PathBuf>,
    /// Highest frequency in the plot (default: fs/2).
    #[arg(long, value_name = "HZ")]
    pub fmax: Option<f64>,
}

/// Fewest samples `spectrum` reads: 16, or the Welch segment if longer.
pub fn min_samples(segment: Option<usize>) -> usize {
    segment.unwrap_or(16).max(16)
}

/// `bearing spectrum`: the amplitude spectrum as CSV (or a peak summary) and/or a figure.
pub fn run(args: SpectrumArgs) -> CliResult {
    let bearing = args.bearing.get()?;
    let window = Window::parse(&args.window)?;
    let mut plot = open_plot(args.plot.as_deref())?;
    let out = open_out(args.out.as_deref())?;
    let sig = args.signal.read(min_samples(args.segment))?;
    let opts = SpectrumOptions {
        window,
        nfft: args.nfft,
        segment: args.segment,
        overlap: Some(args.overlap),
        detrend_mean: args.detrend,
    };
    let s = amplitude_spectrum(&sig.samples, sig.fs, &opts)
        .map_err(|e| CliError::in_file(&args.signal.file, e))?;
    if let Some(o) = &mut plot {
        let markers = bearing
            .map(|(g, f)| fault_markers(&g, f))
            .unwrap_or_default();
        let title = format!(
            "Amplitude spectrum ({:?} window) of {}",
            window,
            args.signal.file.display()
        );
        plot_spectrum(
            o,
            &s,
            &title,
            "amplitude",
            &markers,
            args.fmax.unwrap_or(sig.fs / 2.0),
        )?;
    }
    write_output(out, plot, &s, "")
}

/// Writes the spectrum CSV to `out` (or, without it, to standard output after the files), with
/// the other files of the command, and then `report` to standard output.
pub fn write_output(
    out: Option<Output>,
    plot: Option<Output>,
    s: &crate::analysis::Spectrum,
    report: &str,
) -> CliResult {
    match out {
        Some(mut o) => {
            let r = write_spectrum_csv(o.writer(), s);
            r.map_err(|e| OutputError::new(o.path(), OutputProblem::WriteFailed(e)))?;
            commit([Some(o), plot])?;
            print(report)
        }
        None if std::io::IsTerminal::is_terminal(&std::io::stdout()) => {
            commit([plot])?;
            print(&format!("{report}{}", terminal_summary(s, PEAKS)))
        }
        None => {
            commit([plot])?;
            write_stdout(|w| {
                w.write_all(report.as_bytes())?;
                write_spectrum_csv(w, s)
            })
        }
    }
}

/// Peaks a terminal summary lists.
const PEAKS: usize = 10;

/// What a terminal gets instead of one line per bin: the size of the table, the highest peaks
/// (local maxima above 0 Hz, by amplitude) and how to get the whole table.
pub fn terminal_summary(s: &crate::analysis::Spectrum, peaks: usize) -> String {
    let a = &s.amplitude;
    let mut found: Vec<usize> = (1..a.len())
        .filter(|&k| a[k] > a[k - 1] && a.get(k + 1).is_none_or(|&next| a[k] >= next))
        .collect();
    found.sort_by(|&i, &j| a[j].total_cmp(&a[i]));
    found.truncate(peaks);
    let last = s.frequency_hz.last().copied().unwrap_or(0.0);
    let mut text = format!(
        "{} bins from 0 to {last:.1} Hz ({:.4} Hz apart); the {} highest peaks:\n  frequency_hz  amplitude\n",
        a.len(),
        s.frequency_hz.get(1).copied().unwrap_or(0.0),
        found.len()
    );
    for k in found {
        text += &format!("  {:12.2}  {:.4e}\n", s.frequency_hz[k], a[k]);
    }
    text += "the whole table (frequency_hz,amplitude): --out FILE.csv, or pipe the output (| head, > file.csv)\n";
    text
}
