//! Bearing physics: plain Rust, SI units, no FMI, no I/O.

// Every public item is documented; keep it so (issue 15).

pub mod contact;
pub mod dynamics;
pub mod equilibrium;
pub mod fault;
pub mod geometry;
pub mod hertz;
pub mod kinematics;
pub mod line_contact;
pub mod rows;
pub mod slip;
pub mod trig;
pub mod waviness;
mod xy;
