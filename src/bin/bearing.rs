//! `bearing`: simulate the bearing model and analyse vibration signals.

use bearing_fmu::cli::{self, CliResult, cwt, diagnose, envelope, kurtogram, spectrum};
use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(
    name = "bearing",
    version,
    about = "Rolling-element bearing vibration: simulate and analyse"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Simulate the bearing rig and write its outputs as CSV
    Simulate(cli::simulate::Args),
    /// Windowed amplitude spectrum (Hann default, amplitude-correct, optional Welch averaging).
    Spectrum(spectrum::SpectrumArgs),
    /// Envelope spectrum in a given or kurtogram-chosen band.
    Envelope(envelope::EnvelopeArgs),
    /// Fast kurtogram: the most impulsive frequency band.
    Kurtogram(kurtogram::KurtogramArgs),
    /// Continuous wavelet transform (sym12 or morl) and scalogram.
    Cwt(cwt::CwtArgs),
    /// Automatic bearing diagnosis with evidence.
    Diagnose(diagnose::DiagnoseArgs),
    /// Every model variable and output: unit, default, valid range (the variable table).
    Variables(cli::variables::VariablesArgs),
    /// A dataset from a plan file: many runs on all cores, resumable, with a run table.
    Sweep(cli::sweep::Args),
    /// Fit the rig around the bearing (transfer path, shaft lines, background) to a recording; writes a rig file for --rig.
    Calibrate(cli::calibrate::Args),
    /// The chapter's case study: eight cases simulated, analysed and reported (HTML, Markdown, JSON).
    CaseStudy(cli::case_study::Args),
}

fn run(command: Command) -> CliResult {
    match command {
        Command::Simulate(a) => cli::simulate::run(a),
        Command::Sweep(a) => cli::sweep::run(a),
        Command::Spectrum(a) => spectrum::run(a),
        Command::Envelope(a) => envelope::run(a),
        Command::Kurtogram(a) => kurtogram::run(a),
        Command::Cwt(a) => cwt::run(a),
        Command::Diagnose(a) => diagnose::run(a),
        Command::CaseStudy(a) => cli::case_study::run(a),
        Command::Variables(a) => cli::variables::run(a),
        Command::Calibrate(a) => cli::calibrate::run(a),
    }
}

/// Parses the command line; a usage error becomes one line naming the problem (clap's own
/// message, without its multi-line usage block) and exit code 2. Help and version print as usual.
fn parse() -> Cli {
    match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => e.exit(),
        Err(e) => {
            let text = e.render().to_string();
            let message: Vec<&str> = text
                .lines()
                .map(str::trim)
                .take_while(|l| !l.starts_with("Usage:") && !l.starts_with("tip:"))
                .filter(|l| !l.is_empty())
                .collect();
            let message = message.join(" ");
            say(&format!(
                "{} (see --help)",
                message.trim_start_matches("error: ")
            ));
            std::process::exit(2);
        }
    }
}

/// One line on standard error (a closed or full standard error is no reason to panic).
fn say(message: &str) {
    use std::io::Write;
    let _ = writeln!(std::io::stderr(), "bearing: {message}");
}

fn main() {
    let cli = parse();
    if let Err(e) = run(cli.command) {
        say(&e.to_string());
        std::process::exit(2);
    }
}
