//! The `bearing` command line: one module per subcommand, each with a clap `Args` struct and
//! a `run` function. Errors are one line on stderr and exit code 2 (see `CliError`).

pub mod case_study;
pub mod cwt;
pub mod diagnose;
pub mod envelope;
pub mod kurtogram;
pub mod signal_input;
pub mod simulate;
pub mod spectrum;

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

impl From<&str> for CliError {
    fn from(s: &str) -> Self {
        CliError(s.to_string())
    }
}

pub type CliResult<T = ()> = Result<T, CliError>;
