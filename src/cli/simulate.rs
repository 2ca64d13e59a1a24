//! `bearing simulate`: runs RollingBearing through the same `Simulation` as the FMU and writes CSV.

use super::csv_row::{CsvRow, SampleClock};
use super::{CliError, CliResult};
use crate::analysis::limits::read_at_most;
use crate::atomic_file::{Output, OutputError, OutputProblem};
use crate::model::cases::{self, CASES, PRESETS};
use crate::model::driver::{InputTable, RunSpec, SpeedProfile};
use crate::model::variables::{self, Access, Causality, ModelKind, Values};
use crate::model::{Inputs, OutputGroups, Simulation};
use crate::model::{bearings, units};
use clap::Args as ClapArgs;
use std::f64::consts::TAU;
use std::path::{Path, PathBuf};

// One paragraph only: clap takes it for `about` (which the attribute overrides), and a second
// paragraph would become the `--help` text.
/// The arguments of `bearing simulate` (their help is the clap attributes below).
#[derive(ClapArgs, Debug)]
#[command(about = "Simulate the bearing rig (RollingBearing) and write its outputs as CSV or .npy")]
pub struct Args {
    /// Fault case of the chapter's Table 3.2: healthy, OR1, OR2, OR3, IR1, IR2, IR3, BALL
    #[arg(long, default_value = "healthy")]
    pub case: String,
    /// Parameter preset: default (docs/model.md) or chapter (the chapter's resonator values)
    #[arg(long, default_value = "default")]
    pub preset: String,
    /// Bearing geometry: 1204 (the chapter's, default), 6205 (CWRU drive end), 6203 (CWRU fan
    /// end), or a TOML/JSON file of bearing.n_balls, bearing.ball_diameter, bearing.pitch_diameter
    /// [, bearing.contact_angle] (m, rad); --set overrides it
    #[arg(long, value_name = "PRESET|FILE")]
    pub bearing: Option<String>,
    /// Rig file: a TOML table of rig.* (and sensor.*) values with an optional `[meta]` table, as
    /// `bearing calibrate` writes it (examples/rigs/); applied after --bearing, before --set
    #[arg(long, value_name = "FILE")]
    pub rig: Option<PathBuf>,
    /// Set a parameter or input: NAME=VALUE in the variable's unit (`bearing variables` lists
    /// them; shaft.speed in rad/s), or with a unit: shaft.speed=25Hz, =1500rpm, =157rad/s
    /// (repeatable; enumerations by number or item name)
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Simulated time in seconds: a whole number of samples at the sample rate
    #[arg(long, default_value_t = 1.0)]
    pub duration: f64,
    /// Output sample rate = communication rate (Hz)
    #[arg(long = "sample-rate", default_value_t = 51200.0)]
    pub sample_rate: f64,
    /// CSV of inputs over time: a `time` column plus input names; each row is held until the next
    #[arg(long)]
    pub input: Option<PathBuf>,
    /// Shaft speed profile: constant, or ramp:F0_HZ:F1_HZ:T_S (not with a shaft.speed from --set
    /// or --input)
    #[arg(long = "speed-profile", default_value = "constant")]
    pub speed_profile: String,
    /// Also write each ball's load (ball1.load ... ballN.load, N), contact deflection
    /// (ball1.deflection ... ballN.deflection, m) and angular position (ball1.angle ..., rad)
    #[arg(long = "per-ball")]
    pub per_ball: bool,
    /// Keep only these output columns (comma-separated names), besides `time`
    #[arg(long, value_delimiter = ',')]
    pub outputs: Option<Vec<String>>,
    /// Output file: CSV, or for a name ending in .npy the same columns as a (rows, columns)
    /// float64 NumPy array (no text to format; as `bearing sweep` writes signals). A regular file
    /// is replaced atomically (a symbolic link: its target); a pipe or a character device such
    /// as /dev/null is written through
    #[arg(long)]
    pub out: PathBuf,
    /// Show no progress bar
    #[arg(long)]
    pub quiet: bool,
}

/// Builds the run from the arguments: preset, then case, then `--bearing`, then `--rig`, then
/// `--set` in order.
pub fn run_spec(args: &Args) -> CliResult<RunSpec> {
    let params = cases::preset(&args.preset).ok_or_else(|| {
        CliError::Usage(format!(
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
        CliError::Usage(format!(
            "--case '{}' is unknown (valid: {})",
            args.case,
            CASES.iter().map(|c| c.name).collect::<Vec<_>>().join(", ")
        ))
    })?;
    case.apply(&mut values.params);
    if let Some(b) = &args.bearing {
        for (name, value) in bearings::assignments(&bearings::resolve(b)?) {
            variables::assign(ModelKind::RollingBearing, &mut values, name, &value)?;
        }
    }
    if let Some(path) = &args.rig {
        for (name, value) in crate::model::rig_file::read(path)? {
            variables::assign(ModelKind::RollingBearing, &mut values, &name, &value)
                .map_err(|e| CliError::Usage(format!("--rig {}: {e}", path.display())))?;
        }
    }
    for item in &args.set {
        let (name, value) = item
            .split_once('=')
            .ok_or_else(|| CliError::Usage(format!("--set '{item}' is not NAME=VALUE")))?;
        let name = name.trim();
        let unit = variables::by_name(ModelKind::RollingBearing, name).and_then(|v| v.unit);
        let value = units::to_table_unit(name, unit, value)
            .map_err(|e| CliError::Usage(format!("--set {e}")))?;
        variables::assign(ModelKind::RollingBearing, &mut values, name, &value)?;
    }
    let input_table = match &args.input {
        None => None,
        Some(path) => {
            let bytes = read_at_most(path, MAX_INPUT_TABLE_BYTES, "give a shorter input table")?;
            let text = String::from_utf8(bytes).map_err(|_| {
                CliError::Usage(format!("{}: not a text (CSV) file", path.display()))
            })?;
            // Excel's "CSV UTF-8" starts with a byte-order mark
            let text = text.strip_prefix('\u{feff}').unwrap_or(&text);
            Some(InputTable::parse_csv(text, &path.display().to_string())?)
        }
    };
    let speed_profile = SpeedProfile::parse(&args.speed_profile)?;
    if speed_profile != SpeedProfile::Constant {
        let set_speed = args
            .set
            .iter()
            .any(|s| s.split_once('=').is_some_and(|(n, _)| n.trim() == SPEED));
        let table_speed = input_table
            .as_ref()
            .is_some_and(|t| t.columns.iter().any(|c| c.name == SPEED));
        let other = match (set_speed, table_speed) {
            (true, _) => Some(format!("--set {SPEED}")),
            (_, true) => Some(format!(
                "the {SPEED} column of --input {}",
                args.input.as_deref().unwrap_or(Path::new("")).display()
            )),
            _ => None,
        };
        if let Some(other) = other {
            return Err(CliError::Usage(format!(
                "--speed-profile {} and {other} both set the shaft speed: give one of them",
                args.speed_profile
            )));
        }
    }
    check_samples(args.duration, args.sample_rate)?;
    Ok(RunSpec {
        values,
        duration_s: args.duration,
        sample_rate_hz: args.sample_rate,
        input_table,
        speed_profile,
    })
}

/// The input the speed profile sets.
const SPEED: &str = "shaft.speed";

/// Largest `--input` table read (its rows are held in memory: about 3 bytes per byte of CSV).
pub const MAX_INPUT_TABLE_BYTES: u64 = 256 << 20;

/// Most samples one run writes: 1e10 (54 hours at 51.2 kHz, several TB of CSV). Beyond, the
/// sample times would no longer be exact multiples of the step either (2^53).
pub const MAX_SAMPLES: f64 = 1e10;

/// The run must be a whole number of samples (duration × rate, within 1e-9 relative, which
/// tolerates a duration written as n/rate in decimal) and at most [`MAX_SAMPLES`].
fn check_samples(duration: f64, rate: f64) -> CliResult {
    if !(duration.is_finite() && duration > 0.0) {
        return Err(CliError::Usage(format!(
            "--duration {duration} is invalid: must be > 0"
        )));
    }
    if !(rate.is_finite() && rate > 0.0) {
        return Err(CliError::Usage(format!(
            "--sample-rate {rate} is invalid: must be > 0"
        )));
    }
    let n = duration * rate;
    if n > MAX_SAMPLES {
        return Err(CliError::Usage(format!(
            "--duration {duration} s at --sample-rate {rate} Hz is {n:e} samples, more than the {MAX_SAMPLES:e} one run writes"
        )));
    }
    let whole = n.round();
    if whole < 1.0 || (n - whole).abs() > 1e-9 * whole {
        let (below, above) = (n.floor(), n.ceil());
        let nearest = if below >= 1.0 {
            format!(
                "{} s ({below} samples) or {} s ({above} samples)",
                below / rate,
                above / rate
            )
        } else {
            format!("at least {} s (1 sample)", 1.0 / rate)
        };
        return Err(CliError::Usage(format!(
            "--duration {duration} s is {} samples at {rate} Hz, not a whole number: use {nearest}",
            units::samples_text(n)
        )));
    }
    Ok(())
}

/// The output columns: every RollingBearing output in table order, or the chosen ones.
pub fn output_columns(selected: Option<&[String]>) -> CliResult<Vec<&'static variables::Variable>> {
    let all: Vec<_> = variables::model_variables(ModelKind::RollingBearing)
        .filter(|v| v.causality == Causality::Output)
        .collect();
    let Some(names) = selected else {
        return Ok(all);
    };
    names
        .iter()
        .map(|n| n.trim())
        .filter(|n| *n != "time")
        .map(|n| {
            all.iter().copied().find(|v| v.name == n).ok_or_else(|| {
                let hint = if n.starts_with("ball") && n.ends_with(".load") {
                    " (each ball's load is written with --per-ball)"
                } else {
                    ""
                };
                CliError::Usage(format!(
                    "--outputs: '{n}' is not an output{hint} (outputs: {})",
                    all.iter().map(|v| v.name).collect::<Vec<_>>().join(", ")
                ))
            })
        })
        .collect()
}

/// `bearing simulate`: the run as CSV, its parameters checked before the file is created.
pub fn run(args: Args) -> CliResult {
    let spec = run_spec(&args)?;
    // Validate parameters before creating the file, so a bad value leaves nothing behind.
    Simulation::new(
        ModelKind::RollingBearing,
        &spec.values.params,
        &spec.inputs_at(0, &spec.values),
        0.0,
        None,
    )?;
    let columns = output_columns(args.outputs.as_deref())?;
    let n_balls = spec.values.params.rolling_elements();
    let arrays = variables::ball_arrays(ModelKind::RollingBearing).count();
    let per_row = 1 + columns.len() + if args.per_ball { arrays * n_balls } else { 0 };
    check_free_space(
        &args.out,
        (spec.samples() + 1).saturating_mul(per_row as u64),
    )?;
    let mut file = Output::create(&args.out)?;
    let npy = args
        .out
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("npy"));
    let mut header = String::from("time");
    for c in &columns {
        header.push(',');
        header.push_str(c.name);
    }
    if args.per_ball {
        for a in variables::ball_arrays(ModelKind::RollingBearing) {
            for j in 1..=n_balls {
                header.push_str(&format!(",ball{j}.{}", a.column));
            }
        }
    }
    header.push('\n');
    let io_err = |e| CliError::from(OutputError::new(&args.out, OutputProblem::WriteFailed(e)));
    let total = spec.samples();
    let speed = speed_report(&spec, args.input.as_deref());
    let progress = progress_bar(total, args.quiet || spec.duration_s <= 1.0);
    progress.set_message(speed.clone());
    // The sink borrows the file until the last row is written.
    {
        let mut row = CsvRow::new();
        let mut sink = if npy {
            Sink::Npy(begin_npy(file.writer(), total + 1, per_row as u64).map_err(io_err)?)
        } else {
            // CsvRow buffers the text itself: it goes to the file past the BufWriter, whose
            // buffer stays empty.
            row.push(header.as_bytes());
            Sink::Csv(file.writer().get_mut())
        };
        let mut clock = SampleClock::new(spec.sample_rate_hz);
        let mut values = spec.values.clone();
        let groups = columns
            .iter()
            .fold(OutputGroups::NONE, |g, c| g.union(c.needs));
        spec.run(|k, t, sim: &Simulation, inputs: &Inputs| {
            sim.update_outputs(inputs, groups, &mut values.outputs);
            match &mut sink {
                Sink::Csv(w) => {
                    row.push_time(&mut clock, k, t);
                    for c in &columns {
                        row.push(b",");
                        match c.access {
                            Access::Real { get, .. } => row.push_f64(get(&values)),
                            Access::Integer { get, .. } => row.push_i32(get(&values)),
                        }
                    }
                    if args.per_ball {
                        for a in variables::ball_arrays(ModelKind::RollingBearing) {
                            for x in (a.values)(sim, inputs) {
                                row.push(b",");
                                row.push_f64(x);
                            }
                        }
                    }
                    row.end_row(w).map_err(io_err)?;
                }
                Sink::Npy(w) => {
                    w.push(&t).map_err(io_err)?;
                    for c in &columns {
                        let x = match c.access {
                            Access::Real { get, .. } => get(&values),
                            // counts (contact.loaded_balls), exact as doubles
                            Access::Integer { get, .. } => f64::from(get(&values)),
                        };
                        w.push(&x).map_err(io_err)?;
                    }
                    if args.per_ball {
                        for a in variables::ball_arrays(ModelKind::RollingBearing) {
                            for x in (a.values)(sim, inputs) {
                                w.push(&x).map_err(io_err)?;
                            }
                        }
                    }
                }
            }
            if k % 4096 == 0 {
                progress.set_position(k);
            }
            Ok::<(), CliError>(())
        })?;
        match sink {
            Sink::Npy(w) => w.finish().map_err(io_err)?,
            // (commit flushes and syncs; this ends the sink's borrow of the file)
            Sink::Csv(w) => row.write_to(w).map_err(io_err)?,
        }
    }
    progress.finish_and_clear();
    file.commit()?;
    if !args.quiet {
        eprintln!(
            "simulate: wrote {} ({} rows, t = 0 to {} s at {} Hz, {} columns); {speed}",
            args.out.display(),
            total + 1,
            spec.duration_s,
            spec.sample_rate_hz,
            1 + columns.len() + if args.per_ball { n_balls } else { 0 }
        );
        if npy {
            eprintln!("simulate: the array's columns: {}", header.trim_end());
        }
    }
    Ok(())
}

/// Where the rows go: CSV text, or a `.npy` array of float64 (little-endian, C order).
enum Sink<'a> {
    Csv(&'a mut std::fs::File),
    Npy(npyz::NpyWriter<f64, &'a mut std::io::BufWriter<std::fs::File>>),
}

/// Starts a (rows, columns) float64 `.npy` array: the layout of a sweep's signals, which the
/// analysis commands read (`--column N`, `--fs`).
fn begin_npy(
    w: &mut std::io::BufWriter<std::fs::File>,
    rows: u64,
    columns: u64,
) -> std::io::Result<npyz::NpyWriter<f64, &mut std::io::BufWriter<std::fs::File>>> {
    use npyz::WriterBuilder;
    npyz::WriteOptions::new()
        .dtype(npyz::DType::Plain(
            "<f8".parse().expect("a valid NumPy type string"),
        ))
        .shape(&[rows, columns])
        .writer(w)
        .begin_nd()
}

/// The fewest bytes a CSV value takes with its separator: `0.0,` (most take 18 to 24).
const MIN_BYTES_PER_VALUE: u64 = 4;

/// Refuses a CSV of `values` values that cannot fit on the disk of `out`, before the run (a
/// run of 1e10 samples with every output is some 3 TB): the size is counted at
/// [`MIN_BYTES_PER_VALUE`], so only an output that certainly does not fit is refused. A device
/// or a pipe (`/dev/null`, `-`) takes any size.
fn check_free_space(out: &Path, values: u64) -> CliResult {
    if std::fs::metadata(out).is_ok_and(|m| !m.is_file()) {
        return Ok(());
    }
    let dir = match out.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let needed = values.saturating_mul(MIN_BYTES_PER_VALUE);
    match crate::sweep::dataset::free_bytes(dir) {
        Some(free) if needed > free => Err(CliError::Usage(format!(
            "{}: the run writes {values} values, at least {} of CSV, and the disk has {} free; shorten --duration, choose fewer --outputs or give another --out",
            out.display(),
            units::bytes_text(needed),
            units::bytes_text(free)
        ))),
        _ => Ok(()),
    }
}

/// The shaft speed the run uses, in Hz, rpm and rad/s: constant, the ramp, or the input table's
/// range.
pub fn speed_report(spec: &RunSpec, input: Option<&Path>) -> String {
    if let SpeedProfile::Ramp {
        f0_hz,
        f1_hz,
        duration_s,
    } = spec.speed_profile
    {
        return format!(
            "shaft speed ramp from {} to {} over {duration_s} s, then held",
            units::speed_text(TAU * f0_hz),
            units::speed_text(TAU * f1_hz)
        );
    }
    let base = spec.values.inputs.shaft_speed_rad_s;
    let column = spec.input_table.as_ref().and_then(|t| {
        t.columns
            .iter()
            .position(|c| c.name == SPEED)
            .map(|i| (t, i))
    });
    match column {
        Some((t, i)) => {
            let speeds = t.rows.iter().map(|(_, r)| r[i]);
            let lo = speeds.clone().fold(f64::INFINITY, f64::min);
            let hi = speeds.fold(f64::NEG_INFINITY, f64::max);
            format!(
                "shaft speed from the {SPEED} column (rad/s) of --input {}: {} to {}",
                input.unwrap_or(Path::new("")).display(),
                units::speed_text(lo),
                units::speed_text(hi)
            )
        }
        None => format!("shaft speed {}", units::speed_text(base)),
    }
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
