//! `bearing cwt`: continuous wavelet transform (sym12 or morl) and its scalogram.

use crate::analysis::io::fmt_f64;
use crate::analysis::plot::plot_scalogram;
use crate::analysis::wavelet::{
    CwtOptions, Wavelet, central_frequency, cwt, integrate_wavelet, linear_scales, log_scales,
    wavelet_function,
};
use crate::atomic_file::{Output, OutputError, OutputProblem};
use crate::cli::signal_input::{SignalArgs, parse_numbers};
use crate::cli::{CliError, CliResult, commit, open_out, open_plot};
use clap::Args;
use std::path::PathBuf;

/// Continuous wavelet transform by the integrate-then-differentiate algorithm of PyWavelets'
/// `cwt` and MATLAB's legacy `cwt` (FFT convolution). `--out` writes one row per scale:
/// `scale,frequency_hz,` then the coefficient at every sample.
#[derive(Args, Debug)]
pub struct CwtArgs {
    /// The signal to transform (`--input`, `--column`, `--fs`, `--start`).
    #[command(flatten)]
    pub signal: SignalArgs,
    /// Mother wavelet: sym12 (cascade algorithm from the sym12 filters) or morl.
    #[arg(long, default_value = "sym12")]
    pub wavelet: String,
    /// Linear scales A to B inclusive, step STEP (default 1).
    #[arg(long, value_name = "A:B[:STEP]", conflicts_with_all = ["log_scales", "frequencies"])]
    pub scales: Option<String>,
    /// N geometrically spaced scales from A to B.
    #[arg(long, value_name = "A:B:N", conflicts_with = "frequencies")]
    pub log_scales: Option<String>,
    /// N geometrically spaced pseudo-frequencies from LO to HI Hz (converted to scales). Without
    /// any scale option: 64 from 1 kHz (or fs/20, if lower) to fs/2.
    #[arg(long, value_name = "LO:HI:N")]
    pub frequencies: Option<String>,
    /// Resolution of the wavelet function (PyWavelets' `precision`, default 12 as in PyWavelets).
    #[arg(long, default_value_t = 12)]
    pub precision: u32,
    /// Also write the wavelet function at --precision as CSV `x,psi` (sym12: ψ by the cascade
    /// algorithm, as `pywt.Wavelet('sym12').wavefun(level=precision)`), and `int_psi` (∫ψ).
    #[arg(long, value_name = "FILE.csv")]
    pub wavefun: Option<PathBuf>,
    /// Output CSV, one row per scale.
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
    /// Scalogram (PNG or SVG) with time and frequency axes and a colour bar.
    #[arg(long, value_name = "FILE.png")]
    pub plot: Option<PathBuf>,
}

fn count(v: f64, what: &str) -> CliResult<usize> {
    if v >= 1.0 && v.fract() == 0.0 && v <= 100_000.0 {
        Ok(v as usize)
    } else {
        Err(CliError::Usage(format!(
            "{what}: N = {v} must be a whole number from 1 to 100000"
        )))
    }
}

/// Fewest samples a CWT is computed for.
pub const MIN_SAMPLES: usize = 16;

/// The scales the options ask for: `--scales`, `--log-scales`, `--frequencies` or none of them
/// (the default pseudo-frequencies), parsed and checked before the signal is read.
#[derive(Debug, Clone, PartialEq)]
pub enum ScaleChoice {
    /// Scales given outright (`--scales`, `--log-scales`).
    Scales(Vec<f64>),
    /// `n` geometric pseudo-frequencies from `lo` to `hi` Hz, converted at the signal's rate.
    Frequencies {
        /// Lowest pseudo-frequency (Hz).
        lo: f64,
        /// Highest pseudo-frequency (Hz).
        hi: f64,
        /// How many.
        n: usize,
        /// No scale option was given: [`default_frequencies`].
        default: bool,
    },
}

impl ScaleChoice {
    /// Parses the three scale options (at most one given; clap enforces it in the CLI).
    pub fn parse(
        scales: Option<&str>,
        log: Option<&str>,
        frequencies: Option<&str>,
    ) -> CliResult<ScaleChoice> {
        Ok(match (scales, log, frequencies) {
            (Some(s), _, _) => ScaleChoice::Scales(match parse_numbers(s)?[..] {
                [a, b] => linear_scales(a, b, 1.0)?,
                [a, b, step] => linear_scales(a, b, step)?,
                _ => {
                    return Err(CliError::Usage(format!(
                        "--scales {s:?}: expected A:B or A:B:STEP"
                    )));
                }
            }),
            (_, Some(s), _) => ScaleChoice::Scales(match parse_numbers(s)?[..] {
                [a, b, n] => log_scales(a, b, count(n, "--log-scales")?)?,
                _ => {
                    return Err(CliError::Usage(format!(
                        "--log-scales {s:?}: expected A:B:N"
                    )));
                }
            }),
            (_, _, Some(s)) => match parse_numbers(s)?[..] {
                [lo, hi, n] => {
                    if !(lo > 0.0 && hi > lo) {
                        return Err(CliError::Usage(format!(
                            "--frequencies {s:?}: need 0 < LO < HI"
                        )));
                    }
                    ScaleChoice::Frequencies {
                        lo,
                        hi,
                        n: count(n, "--frequencies")?,
                        default: false,
                    }
                }
                _ => {
                    return Err(CliError::Usage(format!(
                        "--frequencies {s:?}: expected LO:HI:N"
                    )));
                }
            },
            (None, None, None) => ScaleChoice::Frequencies {
                lo: f64::NAN,
                hi: f64::NAN,
                n: DEFAULT_SCALES,
                default: true,
            },
        })
    }

    /// The scales for a signal sampled at `fs`: pseudo-frequencies from the highest to the
    /// lowest (the scales ascending).
    pub fn scales(&self, wavelet: Wavelet, precision: u32, fs: f64) -> CliResult<Vec<f64>> {
        let (lo, hi, n) = match *self {
            ScaleChoice::Scales(ref s) => return Ok(s.clone()),
            ScaleChoice::Frequencies { default: true, .. } => default_frequencies(fs),
            ScaleChoice::Frequencies { lo, hi, n, .. } => (lo, hi, n),
        };
        let cf = central_frequency(wavelet, precision);
        let mut scales = log_scales(cf * fs / hi, cf * fs / lo, n)?;
        scales.reverse();
        Ok(scales)
    }
}

/// `--precision` must be 4..16.
pub fn check_precision(precision: u32) -> CliResult {
    if !(4..=16).contains(&precision) {
        return Err(CliError::Usage(format!(
            "--precision {precision}: must be 4..16"
        )));
    }
    Ok(())
}

/// `bearing cwt`: the scalogram as CSV and/or a figure.
pub fn run(args: CwtArgs) -> CliResult {
    let wavelet = Wavelet::parse(&args.wavelet)?;
    check_precision(args.precision)?;
    if args.out.is_none() && args.plot.is_none() && args.wavefun.is_none() {
        return Err(CliError::Usage(
            "nothing to do: give --out FILE.csv and/or --plot FILE.png".into(),
        ));
    }
    let mut files = Files {
        wavefun: open_out(args.wavefun.as_deref())?,
        out: open_out(args.out.as_deref())?,
        plot: open_plot(args.plot.as_deref())?,
    };
    if let Some(o) = &mut files.wavefun {
        let (psi, x) = wavelet_function(wavelet, args.precision);
        let w = integrate_wavelet(wavelet, args.precision);
        write_to(o, |out| {
            writeln!(out, "x,psi,int_psi")?;
            for i in 0..psi.len() {
                writeln!(
                    out,
                    "{},{},{}",
                    fmt_f64(x[i]),
                    fmt_f64(psi[i]),
                    fmt_f64(w.int_psi[i])
                )?;
            }
            Ok(())
        })?;
    }
    let choice = ScaleChoice::parse(
        args.scales.as_deref(),
        args.log_scales.as_deref(),
        args.frequencies.as_deref(),
    )?;
    let default = matches!(choice, ScaleChoice::Frequencies { default: true, .. });
    // --wavefun alone: the wavelet function was all that was asked for.
    if default && args.out.is_none() && args.plot.is_none() {
        return commit([files.wavefun, files.out, files.plot]);
    }
    let sig = args.signal.read(MIN_SAMPLES)?;
    let scales = choice.scales(wavelet, args.precision, sig.fs)?;
    let fs = sig.fs;
    run_scales(sig, wavelet, &args, files, scales)?;
    if default {
        // said once the transform is done: an error stays one line
        let (lo, hi, n) = default_frequencies(fs);
        eprintln!(
            "cwt: {n} scales, pseudo-frequencies {} log-spaced (the default; choose with --frequencies LO:HI:N)",
            crate::analysis::band_text(lo, hi)
        );
    }
    Ok(())
}

/// Default scales: 64 pseudo-frequencies log-spaced from 1 kHz (or fs/20, if lower) to fs/2,
/// the band where bearing resonances ring.
pub fn default_frequencies(fs: f64) -> (f64, f64, usize) {
    (DEFAULT_LO_HZ.min(fs / 20.0), fs / 2.0, DEFAULT_SCALES)
}

/// Lowest default pseudo-frequency, Hz.
const DEFAULT_LO_HZ: f64 = 1000.0;
/// Number of default scales.
const DEFAULT_SCALES: usize = 64;

/// The output files of a run, opened before the work.
struct Files {
    wavefun: Option<Output>,
    out: Option<Output>,
    plot: Option<Output>,
}

fn write_to(
    o: &mut Output,
    write: impl FnOnce(&mut dyn std::io::Write) -> std::io::Result<()>,
) -> CliResult {
    let r = write(o.writer());
    Ok(r.map_err(|e| OutputError::new(o.path(), OutputProblem::WriteFailed(e)))?)
}

fn run_scales(
    sig: crate::analysis::Signal,
    wavelet: Wavelet,
    args: &CwtArgs,
    mut files: Files,
    scales: Vec<f64>,
) -> CliResult {
    let c = cwt(
        &sig.samples,
        sig.fs,
        wavelet,
        &scales,
        &CwtOptions {
            precision: args.precision,
        },
    )
    .map_err(|e| CliError::in_file(&args.signal.file, e))?;
    if let Some(o) = &mut files.plot {
        let title = format!(
            "Scalogram ({}) of {}",
            wavelet.name(),
            args.signal.file.display()
        );
        plot_scalogram(o, &c, sig.fs, &title)?;
    }
    if let Some(o) = &mut files.out {
        write_to(o, |w| {
            write!(w, "scale,frequency_hz")?;
            for i in 0..sig.samples.len() {
                write!(w, ",c{i}")?;
            }
            writeln!(w)?;
            for ((s, f), row) in c.scales.iter().zip(&c.frequencies_hz).zip(&c.coefficients) {
                write!(w, "{},{}", fmt_f64(*s), fmt_f64(*f))?;
                for v in row {
                    write!(w, ",{}", fmt_f64(*v))?;
                }
                writeln!(w)?;
            }
            Ok(())
        })?;
    }
    commit([files.wavefun, files.out, files.plot])
}
