//! The two models as sets of named variables, and the simulation that advances them.

#[cfg(feature = "cli")]
pub mod bearings;
pub mod cases;
pub mod config;
#[cfg(feature = "cli")]
pub mod dotted_names;
pub mod driver;
pub mod error;
pub mod linear_part;
pub mod params;
pub mod range;
#[cfg(feature = "cli")]
pub mod rig_file;
pub mod simulation;
#[cfg(feature = "cli")]
pub mod units;
pub mod validity;
pub mod variables;

pub use error::{ModelError, OutOfRange};
pub use params::{Inputs, OutputGroups, Outputs, Params};
pub use simulation::{Simulation, StepError};
pub use variables::{ModelKind, Values};
