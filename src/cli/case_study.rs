//! `bearing case-study`: the chapter's eight cases simulated, analysed and reported in one run.

use super::simulate::progress_bar;
use super::{CliError, CliResult};
use crate::case_study::{self, Setting, StudyOptions, report};
use clap::Args as ClapArgs;
use std::path::PathBuf;

// One paragraph only: clap takes it for `about` (which the attribute overrides), and a second
// paragraph would become the `--help` text.
/// The arguments of `bearing case-study` (their help is the clap attributes below).
#[derive(ClapArgs, Debug)]
#[command(
    about = "Run the chapter's case study (healthy, OR1–OR3, IR1–IR3, BALL): DIR/index.html, report.md, figures, summary.json"
)]
pub struct Args {
    /// Output folder (created if missing; files in it are replaced)
    #[arg(long)]
    pub out: PathBuf,
    /// Simulated time per case in seconds (the first 0.05 s are left out as start-up transient)
    #[arg(long, default_value_t = 1.0)]
    pub duration: f64,
    /// Cases simulated at once
    #[arg(long, default_value_t = 2)]
    pub threads: usize,
    /// Sensor noise (RMS, m/s²) of a second, noisy run of every case (0: no noisy variant)
    #[arg(long, default_value_t = 1.0)]
    pub noise: f64,
    /// Show no progress bar and print nothing when done (errors still go to stderr)
    #[arg(long)]
    pub quiet: bool,
}

/// The code version written into the report: the crate version and, when the checkout the
/// binary was built in is still there, its `git describe --dirty` now. It is read when the
/// report is written rather than baked in at build time, so that a commit does not rebuild the
/// library; a checkout changed since the build shows as such only through `-dirty`.
pub fn version() -> String {
    let crate_version = env!("CARGO_PKG_VERSION");
    let describe = std::process::Command::new("git")
        .args(["-C", env!("CARGO_MANIFEST_DIR")])
        .args(["describe", "--always", "--dirty", "--tags"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string());
    match describe {
        Some(d) if !d.is_empty() => format!("{crate_version} ({d})"),
        _ => crate_version.to_string(),
    }
}

/// `bearing case-study`: runs the study and writes the report into `--out`.
pub fn run(args: Args) -> CliResult {
    if args.threads == 0 {
        return Err(CliError::Usage(
            "--threads 0 is invalid: must be ≥ 1".into(),
        ));
    }
    let opts = StudyOptions {
        duration_s: args.duration,
        threads: args.threads,
        noise_variant_rms_m_s2: args.noise,
        ..StudyOptions::default()
    };
    let setting = Setting::new(&opts)?;
    let created = !args.out.exists();
    std::fs::create_dir_all(&args.out).map_err(|error| CliError::Io {
        path: args.out.clone(),
        action: "cannot create",
        error,
    })?;
    let r = study(&args, &opts, setting);
    if r.is_err() && created {
        // A folder this run made and left empty is no output either (only ever removes it empty).
        let _ = std::fs::remove_dir(&args.out);
    }
    r
}

fn study(args: &Args, opts: &StudyOptions, setting: Setting) -> CliResult {
    let started = std::time::Instant::now();
    let samples = (opts.duration_s * opts.sample_rate_hz).round() as u64;
    // Analysis and figures of one case cost about as much as a third of its simulation.
    let analysis_weight = samples / 3;
    let runs = case_study::task_count(&setting) as u64;
    let bar = progress_bar(runs * (samples + analysis_weight), args.quiet);
    bar.set_message(format!("simulating and analysing {runs} runs"));
    let (clean, noisy) =
        case_study::run_cases(&setting, opts, &args.out, &|n| bar.inc(n), analysis_weight)?;
    bar.set_message("writing the report");
    let summary = report::summary(setting, clean, noisy)?;
    report::write_all(&summary, &args.out, &version())?;
    bar.finish_and_clear();
    if !args.quiet {
        println!("{}", done_message(args, &summary, runs, started.elapsed()));
    }
    Ok(())
}

/// What the run wrote where, for the terminal.
fn done_message(
    args: &Args,
    summary: &report::Summary,
    runs: u64,
    took: std::time::Duration,
) -> String {
    let dir = args.out.display();
    let noisy = if summary.noisy_variant.is_empty() {
        String::new()
    } else {
        format!(
            ", each again with {} m/s² sensor noise",
            summary.setting.noise_variant_rms_m_s2
        )
    };
    format!(
        "case study: {runs} runs ({} cases{noisy}) in {:.1} s, written to {dir}:\n  \
         {dir}/index.html    the report: open it in a browser\n  \
         {dir}/report.md     the same document in Markdown\n  \
         {dir}/summary.json  every number of the report\n  \
         {} figures (PNG) beside them",
        summary.cases.len(),
        took.as_secs_f64(),
        report::figure_files(summary).len()
    )
}
