//! THE variable table: every variable's name, value reference, type, causality, variability,
//! unit, description, valid range and accessor, written once. The FMI model description, the
//! get/set dispatch, the CLI's `--set`, the documentation page and the tests are all derived
//! from it.
//!
//! - [`types`]: what a row is made of ([`Variable`], [`Access`], [`Causality`], ...), the two
//!   models ([`ModelKind`]) and the values an instance holds ([`Values`]);
//! - [`table`]: the rows ([`VARIABLES`]);
//! - [`enums`]: the enumeration types of the integer parameters;
//! - [`ball_arrays`](mod@ball_arrays): the per-ball outputs;
//! - [`lookup`]: finding a variable by name or value reference, and its direct dependencies;
//! - [`assign`](mod@assign): setting one from text.

pub mod assign;
pub mod ball_arrays;
pub mod enums;
pub mod lookup;
pub mod table;
pub mod types;

pub use super::range::{Bound, Range};
pub use assign::{AssignError, assign};
pub use ball_arrays::{
    BALL_ARRAYS, BALL_COUNT, BallArray, ROW_COUNT, array_dependencies, ball_arrays,
};
pub use enums::{
    BEARING_TYPE, ENUM_TYPES, FAULT_LOCATION, OUTER_RACEWAY, SOLVER_METHOD, SPALL_PROFILE,
    bearing_type, fault_location, outer_raceway, solver_method, spall_profile,
};
pub use lookup::{by_name, by_value_reference, direct_dependencies, model_variables};
pub use table::{MIN_MAX_STEP_S, VARIABLES};
pub use types::{
    Access, Causality, EnumType, Feedthrough, ModelKind, Models, Values, Variability, Variable,
    settable,
};
