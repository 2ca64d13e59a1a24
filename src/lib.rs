//! # bearing-fmu
//!
//! A non-linear rolling-element bearing vibration model (docs/model.md), exported as FMI 2.0
//! Co-Simulation FMUs, with signal-analysis tools for the vibration it produces.
//!
//! - [`bearing`]: the physics, plain Rust in SI units: geometry, Hertz contact, kinematics,
//!   faults, contact forces and the equations of motion.
//! - [`solver`]: the adaptive Dormand–Prince integrator with breakpoints and snapshot-able state.
//! - [`simd`]: the hot kernels, portable and with AVX + FMA (same bits), and the token that
//!   proves the CPU has AVX and FMA.
//! - [`model`]: the models as sets of named variables ([`model::variables`]) and the
//!   [`model::Simulation`] that both the FMI layer and the CLI drive.
//! - [`fmi2`]: the FMI 2.0 Co-Simulation C API over [`model::Simulation`] (one library, both
//!   models), its model descriptions and FMU states.
//! - [`case_study`]: the chapter's eight cases simulated, analysed and reported (`bearing case-study`).

#[cfg(feature = "cli")]
pub mod analysis;
#[cfg(feature = "cli")]
pub mod atomic_file;
pub mod bearing;
#[cfg(feature = "cli")]
pub mod case_study;
#[cfg(feature = "cli")]
pub mod cli;
pub mod fmi2;
pub mod fmi3;
pub mod fmu;
pub mod model;
pub mod simd;
pub mod solver;
#[cfg(feature = "cli")]
pub mod sweep;
