//! The two models as sets of named variables, and the simulation that advances them.

pub mod params;
pub mod variables;

pub use params::{Inputs, Outputs, Params};
pub use variables::{ModelKind, Values};
