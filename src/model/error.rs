//! The error of a parameter or input that cannot be simulated: below the modules that check
//! them (config, validity), so that each can return it without importing the other.

use std::fmt;

/// A parameter or input that cannot be simulated; the message names it and its valid range.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelError(pub String);

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ModelError {}
