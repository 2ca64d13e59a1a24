//! `bearing kurtogram`: the fast kurtogram and the band it chooses.

use crate::analysis::io::fmt_f64;
use crate::analysis::kurtogram::{KurtogramOptions, kurtogram};
use crate::analysis::plot::plot_kurtogram;
use crate::atomic_file::{OutputError, OutputProblem};
use crate::cli::signal_input::SignalArgs;
use crate::cli::{CliError, CliResult, commit, open_out, open_plot, print};
use clap::Args;
use std::io::Write;
use std::path::PathBuf;

/// Fast kurtogram (Antoni 2007): spectral kurtosis over the 1/3-binary tree of bands. Prints the
/// best band; `--out` writes every band as `level,lo_hz,hi_hz,kurtosis`.
#[derive(Args, Debug)]
pub struct KurtogramArgs {
    /// The signal to analyse.
    #[command(flatten)]
    pub signal: SignalArgs,
    /// Deepest binary level (bands of fs/2^(level+1)).
    #[arg(long, default_value_t = 6)]
    pub max_level: usize,
    /// Narrowest band considered, Hz.
    #[arg(long, default_value_t = 0.0, value_name = "HZ")]
    pub min_bandwidth: f64,
    /// Output CSV of all bands.
    #[arg(long, value_name = "FILE.csv")]
    pub out: Option<PathBuf>,
    /// Kurtogram map (PNG or SVG).
    #[arg(long, value_name = "FILE.png")]
    pub plot: Option<PathBuf>,
}

/// Fewest samples `kurtogram` reads.
pub const MIN_SAMPLES: usize = 64;

/// `bearing kurtogram`: the best band, the map as CSV and/or a figure.
pub fn run(args: KurtogramArgs) -> CliResult {
    let mut plot = open_plot(args.plot.as_deref())?;
    let mut out = open_out(args.out.as_deref())?;
    let sig = args.signal.read(MIN_SAMPLES)?;
    let opts = KurtogramOptions {
        max_level: args.max_level,
        min_bandwidth_hz: args.min_bandwidth,
    };
    let k = kurtogram(&sig.samples, sig.fs, &opts)
        .map_err(|e| CliError::in_file(&args.signal.file, e))?;
    if let Some(o) = &mut plot {
        plot_kurtogram(o, &k, sig.fs, "Fast kurtogram")?;
    }
    if let Some(o) = &mut out {
        let w = o.writer();
        let r = (|| -> std::io::Result<()> {
            writeln!(w, "level,lo_hz,hi_hz,kurtosis")?;
            for b in k.levels.iter().flatten() {
                writeln!(
                    w,
                    "{},{},{},{}",
                    b.level,
                    fmt_f64(b.lo_hz),
                    fmt_f64(b.hi_hz),
                    fmt_f64(b.kurtosis)
                )?;
            }
            Ok(())
        })();
        r.map_err(|e| OutputError::new(o.path(), OutputProblem::WriteFailed(e)))?;
    }
    commit([plot, out])?;
    print(&format!(
        "best band: {} (level {}, spectral kurtosis {:.4})\n",
        crate::analysis::band_text(k.best.lo_hz, k.best.hi_hz),
        k.best.level,
        k.best.kurtosis
    ))
}
