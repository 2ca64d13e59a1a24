//! What can go wrong in a sweep, with the parts a caller acts on as fields: the plan field and
//! why, the run and the model's error, the dataset folder. One `Display` words them for the CLI.

use crate::model::error::ModelError;
use std::fmt;

/// Why a sweep cannot be planned or run.
#[derive(Debug, Clone, PartialEq)]
pub enum SweepError {
    /// A field of the plan file is wrong: which (`duration`, `vary."load.y"`, `set."fault.width"`,
    /// or `line L, column C` for TOML syntax) and why.
    Plan {
        /// The field, as the plan names it.
        field: String,
        /// What is wrong with it.
        why: String,
    },
    /// The model refuses a run's values (checked for every run before any starts).
    Run {
        /// The run.
        run_id: u64,
        /// The plan field that set the variable the model refused, when one did.
        field: Option<String>,
        /// The run's varied values, `name = value, ...` (empty when nothing varies).
        values: String,
        /// The model's error (boxed: it is large beside the other variants).
        error: Box<ModelError>,
    },
    /// A `--runs` list that is malformed, empty or beyond the plan.
    RunIds(String),
    /// The dataset folder: another plan in it, runs missing for the table, or a file error.
    Dataset(String),
}

impl SweepError {
    /// A plan error on `field`.
    pub fn plan(field: &str, why: impl fmt::Display) -> SweepError {
        SweepError::Plan {
            field: field.to_string(),
            why: why.to_string(),
        }
    }
}

/// `text` with its control characters (a newline, an escape sequence that would drive the
/// terminal) written as escapes, the rest as it is: a plan's values inside a one-line message.
pub fn visible(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        if c.is_control() {
            out.extend(c.escape_debug());
        } else {
            out.push(c);
        }
    }
    out
}

impl fmt::Display for SweepError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SweepError::Plan { field, why } => write!(f, "{}: {}", visible(field), visible(why)),
            SweepError::Run {
                run_id,
                field,
                values,
                error,
            } => {
                let (values, error) = (visible(values), visible(&error.to_string()));
                match (field.as_deref().map(visible), values.is_empty()) {
                    (Some(field), true) => write!(f, "{field}: {error}"),
                    (None, true) => write!(f, "the plan's values: {error}"),
                    (Some(field), false) => write!(f, "{field}: run {run_id} ({values}): {error}"),
                    (None, false) => write!(f, "run {run_id} ({values}): {error}"),
                }
            }
            SweepError::RunIds(e) | SweepError::Dataset(e) => f.write_str(e),
        }
    }
}

impl std::error::Error for SweepError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn control_characters_in_a_plan_value_are_shown_escaped() {
        let e = SweepError::plan("set.\"x\"", "'25\u{1b}[2J\nHz' is not a number");
        assert_eq!(
            e.to_string(),
            "set.\"x\": '25\\u{1b}[2J\\nHz' is not a number"
        );
    }
}
