//! The `bearing` command line: one module per subcommand, each with a clap `Args` struct and
//! a `run` function. Errors are one line on stderr and exit code 2 (see `CliError`).

pub mod bearings;
pub mod case_study;
pub mod cwt;
pub mod diagnose;
pub mod envelope;
pub mod kurtogram;
pub mod signal_input;
pub mod simulate;
pub mod spectrum;
pub mod sweep;
pub mod units;
pub mod variables;

use std::fmt;

/// A user-facing failure: printed as one line, exit code 2.
#[derive(Debug)]
pub struct CliError(pub String);

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for CliError {}

impl From<String> for CliError {
    fn from(s: String) -> Self {
        CliError(s)
    }
}

impl From<crate::model::variables::AssignError> for CliError {
    fn from(e: crate::model::variables::AssignError) -> Self {
        CliError(e.to_string())
    }
}

impl From<&str> for CliError {
    fn from(s: &str) -> Self {
        CliError(s.to_string())
    }
}

/// What a subcommand's `run` returns: an error is one line on stderr and exit code 2.
pub type CliResult<T = ()> = Result<T, CliError>;

/// Opens an optional `--out` file (destination checked now, before the work; see
/// [`crate::atomic_file`]).
pub fn open_out(path: Option<&std::path::Path>) -> CliResult<Option<crate::atomic_file::Output>> {
    path.map(crate::atomic_file::Output::create)
        .transpose()
        .map_err(CliError)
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
    crate::atomic_file::commit_all(outputs).map_err(CliError)?;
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
        .map_err(|e| CliError(format!("standard output: {e}")))
}

/// Prints text to standard output (see [`write_stdout`]).
pub fn print(text: &str) -> CliResult {
    write_stdout(|w| w.write_all(text.as_bytes()))
}
