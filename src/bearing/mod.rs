//! Bearing physics: plain Rust, SI units, no FMI, no I/O.

pub mod geometry;
pub mod hertz;
