//! The `bearing` command line: one module per subcommand, each with a clap `Args` struct and
//! a `run` function. Errors are one line on stderr and exit code 2 (see `CliError`).

pub mod calibrate;
pub mod case_study;
pub mod csv_row;
pub mod cwt;
pub mod diagnose;
pub mod envelope;
pub mod kurtogram;
pub mod signal_input;
pub mod simulate;
pub mod spectrum;
pub mod sweep;
pub mod variables;

use crate::analysis::AnalysisError;
use crate::atomic_file::OutputError;
use crate::case_study::StudyError;
use crate::model::driver::DriverError;
use crate::model::error::ModelError;
use crate::model::variables::AssignError;
use crate::sweep::SweepError;
use std::fmt;
use std::path::PathBuf;

/// A user-facing failure: printed as one line, exit code 2. It wraps the library's typed errors
/// unchanged; [`Display`](fmt::Display) is the one place a CLI error line is worded.
#[derive(Debug)]
pub enum CliError {
    /// An option, or a combination of options, the command refuses, worded by the command.
    Usage(String),
    /// The model refuses the parameters, the inputs or the run.
    Model(ModelError),
    /// A run cannot be set up or carried on (`--speed-profile`, `--input`, a step).
    Driver(DriverError),
    /// A `--set` (or a bearing file's value) the variable table refuses.
    Assign(AssignError),
    /// An analysis step failed.
    Analysis(AnalysisError),
    /// A sweep cannot be planned or run.
    Sweep(SweepError),
    /// The case study cannot run or write its report.
    Study(StudyError),
    /// An output file cannot be opened, written or moved into place.
    Output(OutputError),
    /// A folder or file that cannot be created or read: `{path}: {action}: {error}`.
    Io {
        /// The path as the user gave it.
        path: PathBuf,
        /// What failed (`cannot create`, `cannot read`).
        action: &'static str,
        /// The operating system's error.
        error: std::io::Error,
    },
    /// Standard output is closed or full.
    Stdout(std::io::Error),
    /// An error about the contents of one input file (the signal, the plan): `{path}: {error}`.
    InFile {
        /// The file.
        path: PathBuf,
        /// What is wrong with it.
        error: Box<CliError>,
    },
}

impl CliError {
    /// `error`, about the file `path`.
    pub fn in_file(path: &std::path::Path, error: impl Into<CliError>) -> CliError {
        CliError::InFile {
            path: path.to_path_buf(),
            error: Box::new(error.into()),
        }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CliError::Usage(text) => f.write_str(text),
            CliError::Model(e) => e.fmt(f),
            CliError::Driver(e) => e.fmt(f),
            CliError::Assign(e) => e.fmt(f),
            CliError::Analysis(e) => e.fmt(f),
            CliError::Sweep(e) => e.fmt(f),
            CliError::Study(e) => e.fmt(f),
            CliError::Output(e) => e.fmt(f),
            CliError::Io {
                path,
                action,
                error,
            } => write!(f, "{}: {action}: {error}", path.display()),
            CliError::Stdout(e) => write!(f, "standard output: {e}"),
            CliError::InFile { path, error } => write!(f, "{}: {error}", path.display()),
        }
    }
}

impl std::error::Error for CliError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            CliError::Model(e) => Some(e),
            CliError::Driver(e) => Some(e),
            CliError::Analysis(e) => Some(e),
            CliError::Sweep(e) => Some(e),
            CliError::Study(e) => Some(e),
            CliError::Output(e) => Some(e),
            CliError::Io { error, .. } | CliError::Stdout(error) => Some(error),
            CliError::InFile { error, .. } => Some(error),
            CliError::Usage(_) | CliError::Assign(_) => None,
        }
    }
}

impl From<String> for CliError {
    fn from(s: String) -> Self {
        CliError::Usage(s)
    }
}

impl From<crate::model::bearings::InputFileError> for CliError {
    fn from(e: crate::model::bearings::InputFileError) -> Self {
        match e {
            crate::model::bearings::InputFileError::Invalid(why) => CliError::Usage(why),
            crate::model::bearings::InputFileError::Read(e) => CliError::Analysis(e),
        }
    }
}

impl From<&str> for CliError {
    fn from(s: &str) -> Self {
        CliError::Usage(s.to_string())
    }
}

macro_rules! wraps {
    ($($variant:ident($ty:ty),)*) => {$(
        impl From<$ty> for CliError {
            fn from(e: $ty) -> Self {
                CliError::$variant(e)
            }
        }
    )*};
}

wraps! {
    Model(ModelError),
    Driver(DriverError),
    Assign(AssignError),
    Analysis(AnalysisError),
    Sweep(SweepError),
    Study(StudyError),
    Output(OutputError),
}

/// What a subcommand's `run` returns: an error is one line on stderr and exit code 2.
pub type CliResult<T = ()> = Result<T, CliError>;

/// Opens an optional `--out` file (destination checked now, before the work; see
/// [`crate::atomic_file`]).
pub fn open_out(path: Option<&std::path::Path>) -> CliResult<Option<crate::atomic_file::Output>> {
    Ok(path.map(crate::atomic_file::Output::create).transpose()?)
}

/// Opens an optional `--plot` file (extension and destination checked now).
pub fn open_plot(path: Option<&std::path::Path>) -> CliResult<Option<crate::atomic_file::Output>> {
    Ok(path.map(crate::analysis::plot::open_plot).transpose()?)
}

/// Moves a command's output files into place together: none is kept unless all are complete.
/// When standard error is a terminal, says which files were written (`wrote FILE`); scripts
/// reading standard error see only errors.
pub fn commit(outputs: impl IntoIterator<Item = Option<crate::atomic_file::Output>>) -> CliResult {
    let outputs: Vec<_> = outputs.into_iter().flatten().collect();
    let paths: Vec<std::path::PathBuf> = outputs.iter().map(|o| o.path().to_path_buf()).collect();
    crate::atomic_file::commit_all(outputs)?;
    if std::io::IsTerminal::is_terminal(&std::io::stderr()) {
        for p in paths {
            eprintln!("wrote {}", p.display());
        }
    }
    Ok(())
}

/// Writes to standard output, buffered; a closed or full standard output (`| head`,
/// `>/dev/full`) is an error of one line, never a panic. Commands write their files first, so
/// that a failing standard output does not cost them.
pub fn write_stdout(
    write: impl FnOnce(&mut dyn std::io::Write) -> std::io::Result<()>,
) -> CliResult {
    use std::io::Write;
    let stdout = std::io::stdout();
    let mut w = std::io::BufWriter::new(stdout.lock());
    write(&mut w)
        .and_then(|_| w.flush())
        .map_err(CliError::Stdout)
}

/// Prints text to standard output (see [`write_stdout`]).
pub fn print(text: &str) -> CliResult {
    write_stdout(|w| w.write_all(text.as_bytes()))
}
