//! `bearing spectrum`: windowed amplitude spectrum, optionally Welch-averaged.

use crate::analysis::io::write_spectrum_csv;
use crate::analysis::plot::plot_spectrum;
use crate::analysis::spectrum::{SpectrumOptions, Window, amplitude_spectrum};
use crate::cli::signal_input::{BearingArgs, SignalArgs, fault_markers};
use crate::cli::{CliError, CliResult};
use clap::Args;
use std::path::PathBuf;

/// Amplitude spectrum (amplitude-correct: a sinusoid of amplitude A reads A), Hann window by default.
#[derive(Args, Debug)]
pub struct SpectrumArgs {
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
    #[command(flatten)]
    pub bearing: BearingArgs,
    /// Output CSV `frequency_hz,amplitude` (default: standard output).
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
    /// Plot (PNG or SVG by extension), with fault bands when the bearing is given.
    #[arg(long, value_name = "FILE.png")]
    pub plot: Option<PathBuf>,
    /// Highest frequency in the plot (default: fs/2).
    #[arg(long, value_name = "HZ")]
    pub fmax: Option<f64>,
}

pub fn run(args: SpectrumArgs) -> CliResult {
    let bearing = args.bearing.get()?;
    let window = Window::parse(&args.window)?;
    let min = args.segment.unwrap_or(16).max(16);
    let sig = args.signal.read(min)?;
    let opts = SpectrumOptions {
        window,
        nfft: args.nfft,
        segment: args.segment,
        overlap: Some(args.overlap),
        detrend_mean: args.detrend,
    };
    let s = amplitude_spectrum(&sig.samples, sig.fs, &opts)
        .map_err(|e| CliError(format!("{}: {e}", args.signal.file.display())))?;
    if let Some(p) = &args.plot {
        let markers = bearing
            .map(|(g, f)| fault_markers(&g, f))
            .unwrap_or_default();
        let title = format!(
            "Amplitude spectrum ({:?} window) of {}",
            window,
            args.signal.file.display()
        );
        plot_spectrum(
            p,
            &s,
            &title,
            "amplitude",
            &markers,
            args.fmax.unwrap_or(sig.fs / 2.0),
        )?;
    }
    write_output(args.out.as_deref(), &s)
}

/// Writes the spectrum CSV to the file (atomically) or to standard output.
pub fn write_output(out: Option<&std::path::Path>, s: &crate::analysis::Spectrum) -> CliResult {
    match out {
        Some(p) => Ok(write_spectrum_csv(p, s)?),
        None => {
            use std::io::Write;
            let stdout = std::io::stdout();
            let mut w = std::io::BufWriter::new(stdout.lock());
            let r = (|| -> std::io::Result<()> {
                writeln!(w, "frequency_hz,amplitude")?;
                for (f, a) in s.frequency_hz.iter().zip(&s.amplitude) {
                    writeln!(
                        w,
                        "{},{}",
                        crate::analysis::io::fmt_f64(*f),
                        crate::analysis::io::fmt_f64(*a)
                    )?;
                }
                w.flush()
            })();
            r.map_err(|e| CliError(format!("standard output: {e}")))
        }
    }
}
