//! `bearing envelope`: envelope spectrum in a given or kurtogram-chosen band.

use crate::analysis::envelope::{BandFilter, EnvelopeOptions, envelope_spectrum};
use crate::analysis::kurtogram::KurtogramOptions;
use crate::analysis::plot::plot_spectrum;
use crate::analysis::{Spectrum, band_text};
use crate::cli::signal_input::{BearingArgs, SignalArgs, fault_markers, parse_pair};
use crate::cli::spectrum::write_output;
use crate::cli::{CliError, CliResult, open_out, open_plot};
use clap::Args;
use std::path::PathBuf;

/// Envelope spectrum: band-pass, analytic signal by FFT, |z| (default) or |z|² (--squared),
/// amplitude spectrum of the mean-removed envelope (rectangular window, 2|FFT|/N).
///
/// Defaults: the plain envelope |z| of the signal as given (no pre-whitening), the quantity
/// scipy.signal.hilbert gives, so that its numbers can be checked against SciPy. `diagnose`
/// uses the squared envelope of the pre-whitened signal (better for weak faults): `--squared
/// --prewhiten` gives the spectrum diagnose reads.
#[derive(Args, Debug)]
pub struct EnvelopeArgs {
    /// The signal to demodulate.
    #[command(flatten)]
    pub signal: SignalArgs,
    /// Demodulation band LO:HI in Hz (default: the fast kurtogram's best band).
    #[arg(long, value_name = "LO:HI", value_parser = parse_pair)]
    pub band: Option<(f64, f64)>,
    /// Squared envelope |z|² instead of the envelope |z| (default: |z|; diagnose uses |z|²).
    #[arg(long)]
    pub squared: bool,
    /// Cepstral pre-whitening before demodulation (default: off; diagnose has it on).
    #[arg(long)]
    pub prewhiten: bool,
    /// Band-pass filter: fft (ideal, zero-phase) or butter4 (4th-order Butterworth, filtfilt).
    #[arg(long, default_value = "fft")]
    pub filter: String,
    /// Deepest kurtogram level when the band is chosen automatically.
    #[arg(long, default_value_t = 6)]
    pub max_level: usize,
    /// Narrowest band the kurtogram may choose, Hz.
    #[arg(long, default_value_t = 0.0, value_name = "HZ")]
    pub min_bandwidth: f64,
    /// Zero-pad the envelope FFT to this length.
    #[arg(long)]
    pub nfft: Option<usize>,
    /// Write and plot only up to this frequency (default: all bins; plot: 1 kHz).
    #[arg(long, value_name = "HZ")]
    pub fmax: Option<f64>,
    /// The bearing, if its fault frequencies should be marked (optional).
    #[command(flatten)]
    pub bearing: BearingArgs,
    /// Output CSV `frequency_hz,amplitude` (default: standard output when it is a pipe or a
    /// file; a terminal gets a summary of the highest peaks instead).
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
    /// Plot of the envelope spectrum (PNG or SVG), with fault bands when the bearing is given.
    #[arg(long, value_name = "FILE.png")]
    pub plot: Option<PathBuf>,
}

/// Fewest samples `envelope` reads.
pub const MIN_SAMPLES: usize = 64;

/// The band-pass filter `--filter` names: fft or butter4.
pub fn parse_filter(name: &str) -> CliResult<BandFilter> {
    match name {
        "fft" => Ok(BandFilter::Fft),
        "butter4" => Ok(BandFilter::Butterworth4),
        f => Err(CliError::Usage(format!(
            "--filter {f:?}: expected fft or butter4"
        ))),
    }
}

/// `bearing envelope`: the envelope spectrum as CSV (or a peak summary) and/or a figure.
pub fn run(args: EnvelopeArgs) -> CliResult {
    let bearing = args.bearing.get()?;
    let filter = parse_filter(&args.filter)?;
    let mut plot = open_plot(args.plot.as_deref())?;
    let out = open_out(args.out.as_deref())?;
    let sig = args.signal.read(MIN_SAMPLES)?;
    let opts = EnvelopeOptions {
        band: args.band,
        filter,
        squared: args.squared,
        prewhiten: args.prewhiten,
        nfft: args.nfft,
        kurtogram: KurtogramOptions {
            max_level: args.max_level,
            min_bandwidth_hz: args.min_bandwidth,
        },
    };
    let e = envelope_spectrum(&sig.samples, sig.fs, &opts)
        .map_err(|e| CliError::in_file(&args.signal.file, e))?;
    let mut s = e.spectrum;
    if let Some(fmax) = args.fmax {
        let k = s.bin_of(fmax) + 1;
        s = Spectrum {
            frequency_hz: s.frequency_hz[..k].to_vec(),
            amplitude: s.amplitude[..k].to_vec(),
        };
    }
    if let Some(o) = &mut plot {
        let markers = bearing
            .map(|(g, f)| fault_markers(&g, f))
            .unwrap_or_default();
        let kind = if args.squared {
            "squared envelope"
        } else {
            "envelope"
        };
        let title = format!(
            "Spectrum of the {kind}, band {}",
            band_text(e.band_hz.0, e.band_hz.1)
        );
        plot_spectrum(
            o,
            &s,
            &title,
            "amplitude",
            &markers,
            args.fmax.unwrap_or(1000.0).min(sig.fs / 2.0),
        )?;
    }
    let report = match out {
        Some(_) => format!("band: {}\n", band_text(e.band_hz.0, e.band_hz.1)),
        None => String::new(),
    };
    write_output(out, plot, &s, &report)
}
