//! `bearing simulate`: runs RollingBearing through the same `Simulation` as the FMU and writes CSV.

use super::{CliError, CliResult};
use crate::atomic_file::{AtomicFile, write_f64};
use crate::model::cases::{self, CASES, PRESETS};
use crate::model::driver::{InputTable, RunSpec, SpeedProfile};
use crate::model::variables::{self, Access, Causality, ModelKind, Values};
use crate::model::{Inputs, OutputGroups, Simulation};
use clap::Args as ClapArgs;
use std::io::Write;
use std::path::PathBuf;

#[derive(ClapArgs, Debug)]
#[command(about = "Simulate the bearing rig (RollingBearing) and write its outputs as CSV")]
pub struct Args {
    /// Fault case of the chapter's Table 3.2: healthy, OR1, OR2, OR3, IR1, IR2, IR3, BALL
    #[arg(long, default_value = "healthy")]
    pub case: String,
    /// Parameter preset: default (docs/model.md) or chapter (the chapter's resonator values)
    #[arg(long, default_value = "default")]
    pub preset: String,
    /// Set a parameter or input: NAME=VALUE (repeatable; enumerations by number or item name)
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Simulated time in seconds
    #[arg(long, default_value_t = 1.0)]
    pub duration: f64,
    /// Output sample rate = communication rate (Hz)
    #[arg(long = "sample-rate", default_value_t = 51200.0)]
    pub sample_rate: f64,
    /// CSV of inputs over time: a `time` column plus input names; each row is held until the next
    #[arg(long)]
    pub input: Option<PathBuf>,
    /// Shaft speed profile: constant, or ramp:F0_HZ:F1_HZ:T_S
    #[arg(long = "speed-profile", default_value = "constant")]
    pub speed_profile: String,
    /// Also write each ball's load (ball1.load ... ballN.load, N)
    #[arg(long = "per-ball")]
    pub per_ball: bool,
    /// Keep only these output columns (comma-separated names), besides `time`
    #[arg(long, value_delimiter = ',')]
    pub outputs: Option<Vec<String>>,
    /// Output CSV file
    #[arg(long)]
    pub out: PathBuf,
    /// Show no progress bar
    #[arg(long)]
    pub quiet: bool,
}

/// Builds the run from the arguments: preset, then case, then `--set` in order.
pub fn run_spec(args: &Args) -> CliResult<RunSpec> {
    let params = cases::preset(&args.preset).ok_or_else(|| {
        CliError(format!(
            "--preset '{}' is unknown (valid: {})",
            args.preset,
            PRESETS.join(", ")
        ))
    })?;
    let mut values = Values {
        params,
        inputs: Inputs::default(),
        outputs: Default::default(),
    };
    let case = cases::case(&args.case).ok_or_else(|| {
        CliError(format!(
            "--case '{}' is unknown (valid: {})",
            args.case,
            CASES.iter().map(|c| c.name).collect::<Vec<_>>().join(", ")
        ))
    })?;
    case.apply(&mut values.params);
    for item in &args.set {
        let (name, value) = item
            .split_once('=')
            .ok_or_else(|| CliError(format!("--set '{item}' is not NAME=VALUE")))?;
        variables::assign(ModelKind::RollingBearing, &mut values, name.trim(), value)
            .map_err(CliError)?;
    }
    let input_table = match &args.input {
        None => None,
        Some(path) => {
            let text = std::fs::read_to_string(path)
                .map_err(|e| CliError(format!("{}: cannot read: {e}", path.display())))?;
            Some(InputTable::parse_csv(&text, &path.display().to_string()).map_err(CliError)?)
        }
    };
    Ok(RunSpec {
        values,
        duration_s: args.duration,
        sample_rate_hz: args.sample_rate,
        input_table,
        speed_profile: SpeedProfile::parse(&args.speed_profile).map_err(CliError)?,
    })
}

/// The output columns: every RollingBearing output in table order, or the chosen ones.
fn output_columns(selected: Option<&[String]>) -> CliResult<Vec<&'static variables::Variable>> {
    let all: Vec<_> = variables::model_variables(ModelKind::RollingBearing)
        .filter(|v| v.causality == Causality::Output)
        .collect();
    let Some(names) = selected else {
        return Ok(all);
    };
    names
        .iter()
        .filter(|n| n.as_str() != "time" && !n.starts_with("ball"))
        .map(|n| {
            all.iter()
                .copied()
                .find(|v| v.name == n.trim())
                .ok_or_else(|| {
                    CliError(format!(
                        "--outputs: '{n}' is not an output (outputs: {})",
                        all.iter().map(|v| v.name).collect::<Vec<_>>().join(", ")
                    ))
                })
        })
        .collect()
}

pub fn run(args: Args) -> CliResult {
    let spec = run_spec(&args)?;
    // Validate parameters before creating the file, so a bad value leaves nothing behind.
    Simulation::new(
        ModelKind::RollingBearing,
        &spec.values.params,
        &spec.inputs_at(0, &spec.values),
        0.0,
        None,
    )
    .map_err(|e| CliError(e.0))?;
    let columns = output_columns(args.outputs.as_deref())?;
    let n_balls = spec.values.params.n_balls.max(0) as usize;
    let mut file = AtomicFile::create(&args.out).map_err(CliError)?;
    let mut header = String::from("time");
    for c in &columns {
        header.push(',');
        header.push_str(c.name);
    }
    if args.per_ball {
        for j in 1..=n_balls {
            header.push_str(&format!(",ball{j}.load"));
        }
    }
    header.push('\n');
    let io_err = |e: std::io::Error| CliError(format!("{}: write failed: {e}", args.out.display()));
    file.writer().write_all(header.as_bytes()).map_err(io_err)?;
    let total = spec.samples();
    let progress = progress_bar(total, args.quiet || spec.duration_s <= 1.0);
    let mut buf = ryu::Buffer::new();
    let mut values = spec.values.clone();
    let groups = columns
        .iter()
        .fold(OutputGroups::NONE, |g, c| g.union(c.needs));
    spec.run(|k, t, sim: &Simulation, inputs: &Inputs| {
        let w = file.writer();
        sim.update_outputs(inputs, groups, &mut values.outputs);
        write_f64(w, t, &mut buf).map_err(io_err)?;
        for c in &columns {
            w.write_all(b",").map_err(io_err)?;
            match c.access {
                Access::Real { get, .. } => write_f64(w, get(&values), &mut buf).map_err(io_err)?,
                Access::Integer { get, .. } => write!(w, "{}", get(&values)).map_err(io_err)?,
            }
        }
        if args.per_ball {
            for q in sim.ball_loads(inputs) {
                w.write_all(b",").map_err(io_err)?;
                write_f64(w, q, &mut buf).map_err(io_err)?;
            }
        }
        w.write_all(b"\n").map_err(io_err)?;
        if k % 4096 == 0 {
            progress.set_position(k);
        }
        Ok::<(), CliError>(())
    })?;
    progress.finish_and_clear();
    file.commit().map_err(CliError)
}

/// A progress bar on stderr (hidden for short runs or on request).
pub fn progress_bar(total: u64, hidden: bool) -> indicatif::ProgressBar {
    if hidden {
        return indicatif::ProgressBar::hidden();
    }
    let bar = indicatif::ProgressBar::new(total);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {percent}% {msg}")
            .expect("valid template")
            .progress_chars("=> "),
    );
    bar
}
