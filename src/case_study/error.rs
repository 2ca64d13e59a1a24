//! What can stop the case study, with the parts a caller acts on as fields: the option and its
//! value, or the case and the model's or the analysis' error. One `Display` words them.

use crate::analysis::AnalysisError;
use crate::model::driver::DriverError;
use crate::model::error::ModelError;
use std::fmt;

/// Why the case study cannot run or write its report.
#[derive(Debug)]
pub enum StudyError {
    /// An option the study cannot run with: `{option} {value} {why}`.
    Option {
        /// The option (`--duration`, `--noise`, `sample rate`).
        option: &'static str,
        /// Its value as given, with its unit where the message has one.
        value: String,
        /// Why it is refused, starting with the verb (`is invalid: must be ≥ 0`).
        why: String,
    },
    /// The model refuses the study's set-up (the default or the chapter's preset).
    Model(ModelError),
    /// A case's run failed.
    Run {
        /// The case (`OR3`).
        case: &'static str,
        /// Why.
        error: DriverError,
    },
    /// An analysis step or a figure failed on a case, or a report file cannot be written.
    Analysis {
        /// The case, when the step was one case's.
        case: Option<&'static str>,
        /// The analysis' error.
        error: AnalysisError,
    },
    /// The study's own bookkeeping failed (a case not run, figure data missing).
    Internal(String),
}

impl StudyError {
    /// The error of case `case`'s analysis.
    pub fn in_case(case: &'static str, error: AnalysisError) -> StudyError {
        StudyError::Analysis {
            case: Some(case),
            error,
        }
    }
}

impl fmt::Display for StudyError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StudyError::Option { option, value, why } => write!(f, "{option} {value} {why}"),
            StudyError::Model(e) => e.fmt(f),
            StudyError::Run { case, error } => write!(f, "case {case}: {error}"),
            StudyError::Analysis {
                case: Some(case),
                error,
            } => write!(f, "case {case}: {error}"),
            StudyError::Analysis { case: None, error } => error.fmt(f),
            StudyError::Internal(why) => f.write_str(why),
        }
    }
}

impl std::error::Error for StudyError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            StudyError::Analysis { error, .. } => Some(error),
            StudyError::Model(e) => Some(e),
            StudyError::Run { error, .. } => Some(error),
            StudyError::Option { .. } | StudyError::Internal(_) => None,
        }
    }
}

impl From<AnalysisError> for StudyError {
    fn from(error: AnalysisError) -> Self {
        StudyError::Analysis { case: None, error }
    }
}

impl From<ModelError> for StudyError {
    fn from(e: ModelError) -> Self {
        StudyError::Model(e)
    }
}
