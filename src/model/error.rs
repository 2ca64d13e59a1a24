//! The error of a parameter, input or run that cannot be simulated: below the modules that check
//! them (config, validity, simulation), so that each can return it without importing the other.
//!
//! The variants carry what went wrong as fields — the variable, its value, the valid range — so
//! that callers and tests can act on them; [`Display`](fmt::Display) is the one place that words
//! them, for the FMI logger and the CLI alike.

use std::fmt;

/// Why a configuration, its inputs or a step cannot be simulated.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    /// A parameter or input outside what the model can simulate.
    OutOfRange(OutOfRange),
    /// BearingElement's journal is too far into its housing: the contact deflection it would
    /// impose exceeds the Hertz limit.
    JournalBeyondReach {
        /// The journal position (x, y) the host gave (m).
        journal_m: (f64, f64),
        /// Where the housing is at the communication time (x, y, m).
        housing_m: (f64, f64),
        /// |journal − housing| − clearance.
        deflection_m: f64,
        /// The largest deflection the model accepts (m).
        limit_m: f64,
        /// The limit as a fraction of the ball diameter.
        limit_per_ball_diameter: f64,
    },
    /// A step took the contact deflection beyond the Hertz limit (the load or the imposed
    /// motion is too large).
    DeflectionLimit {
        /// Where the integrator stood, on the host's clock (s; it may be ahead of the end of
        /// the step).
        time_s: f64,
        /// |inner race − outer race| − clearance there (m).
        deflection_m: f64,
        /// The largest deflection the model accepts (m).
        limit_m: f64,
        /// The limit as a fraction of the ball diameter.
        limit_per_ball_diameter: f64,
    },
    /// The run cannot be set up as asked (start time, epoch, geometry, no static equilibrium);
    /// the text says why.
    Setup(String),
}

/// A variable whose value is outside what the model can simulate.
#[derive(Debug, Clone, PartialEq)]
pub struct OutOfRange {
    /// The variable's table name (`fault.width`), or the names of a vector quantity
    /// (`load (load.x, load.y)`).
    pub variable: String,
    /// The value as given, with its unit where the range has one.
    pub value: String,
    /// What would be valid: a range (`[0, 1)`; for a condition on other parameters, the
    /// condition with the value of its other side, `< bearing.ball_diameter = 0.00712`) or the
    /// items of an enumeration.
    pub valid: String,
    /// Whether `valid` lists enumeration items rather than a range.
    pub enumeration: bool,
    /// Why the limit is there, when it is not the variable's own range.
    pub reason: Option<String>,
}

impl OutOfRange {
    /// `variable = value`, outside the range `valid`.
    pub fn new(
        variable: impl Into<String>,
        value: impl Into<String>,
        valid: impl Into<String>,
    ) -> Self {
        Self {
            variable: variable.into(),
            value: value.into(),
            valid: valid.into(),
            enumeration: false,
            reason: None,
        }
    }

    /// The same, with the reason for the limit.
    pub fn because(mut self, reason: impl Into<String>) -> Self {
        self.reason = Some(reason.into());
        self
    }
}

impl From<OutOfRange> for ModelError {
    fn from(e: OutOfRange) -> Self {
        ModelError::OutOfRange(e)
    }
}

impl ModelError {
    /// The variable the error names, if it is about one.
    pub fn variable(&self) -> Option<&str> {
        match self {
            ModelError::OutOfRange(e) => Some(&e.variable),
            ModelError::JournalBeyondReach { .. } => Some("journal"),
            _ => None,
        }
    }
}

fn percent(fraction: f64) -> String {
    format!("{} %", fraction * 100.0)
}

impl fmt::Display for OutOfRange {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let what = if self.enumeration { "values" } else { "range" };
        write!(
            f,
            "{} = {} is invalid: valid {what} {}",
            self.variable, self.value, self.valid
        )?;
        if let Some(reason) = &self.reason {
            write!(f, " ({reason})")?;
        }
        Ok(())
    }
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::OutOfRange(e) => e.fmt(f),
            ModelError::JournalBeyondReach {
                journal_m,
                housing_m,
                deflection_m,
                limit_m,
                limit_per_ball_diameter,
            } => {
                let rel = (journal_m.0 - housing_m.0).hypot(journal_m.1 - housing_m.1);
                write!(
                    f,
                    "journal (journal.x, journal.y) = ({:?}, {:?}) m is invalid: it is {rel:.5e} m \
                     from the housing at ({:e}, {:e}) m, a contact deflection of {deflection_m:.5e} m \
                     beyond the valid {limit_m:.5e} m ({} of bearing.ball_diameter, the limit of \
                     Hertz theory)",
                    journal_m.0,
                    journal_m.1,
                    housing_m.0,
                    housing_m.1,
                    percent(*limit_per_ball_diameter),
                )
            }
            ModelError::DeflectionLimit {
                time_s,
                deflection_m,
                limit_m,
                limit_per_ball_diameter,
            } => write!(
                f,
                "the contact deflection reached {deflection_m:.5e} m at t = {time_s} s, beyond the \
                 valid {limit_m:.5e} m ({} of bearing.ball_diameter, the limit of Hertz theory): \
                 the load or the motion imposed on the bearing is too large",
                percent(*limit_per_ball_diameter),
            ),
            ModelError::Setup(text) => f.write_str(text),
        }
    }
}

impl std::error::Error for ModelError {}

impl From<ModelError> for String {
    fn from(e: ModelError) -> Self {
        e.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_out_of_range_value_is_worded_with_its_range_and_reason() {
        let e = ModelError::from(
            OutOfRange::new(
                "shaft.speed",
                "4000.0 rad/s",
                "|shaft.speed| <= 3.04e3 rad/s",
            )
            .because("speed factor"),
        );
        assert_eq!(
            e.to_string(),
            "shaft.speed = 4000.0 rad/s is invalid: valid range |shaft.speed| <= 3.04e3 rad/s (speed factor)"
        );
        assert_eq!(e.variable(), Some("shaft.speed"));
    }

    #[test]
    fn an_enumeration_lists_its_values() {
        let mut e = OutOfRange::new("fault.location", "7", "0 none, 1 outer race");
        e.enumeration = true;
        assert_eq!(
            e.to_string(),
            "fault.location = 7 is invalid: valid values 0 none, 1 outer race"
        );
    }
}
