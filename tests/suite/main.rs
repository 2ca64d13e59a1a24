//! Every Rust integration test of bearing-fmu, one test crate: one link of the library instead of
//! one per file, and one process whose test threads run the modules' tests side by side.
//!
//! Run one part with a filter on its module: `cargo test --release --test suite -- dynamics::`
//! (or any test-name substring); `-- --ignored` runs the long ones (`long_runs::`).
//!
//! Shared helpers: [`common`] (simulation set-ups and signal checks), [`fmu_host`] (the built
//! cdylib, the venv's Python, the official headers, and the FMI 2 host of crates/fmi-test-host).

mod common;
mod fmu_host;

mod analysis_recordings;
mod analysis_severity;
mod analysis_simulated;
mod antialias;
mod c_example;
mod c_host;
mod c_host_memory;
mod case_study;
mod cli_files;
mod doc_links;
mod double_row;
mod dynamics;
mod element_journal;
mod exponential_method;
mod fault_signatures;
mod fmi2_bad_arguments;
mod fmi2_fork;
mod fmi2_host;
mod fmi2_lifecycle;
mod fmi2_many_instances;
mod fmi2_state_corruption;
mod fmi2_state_machine;
mod fmi3_host;
mod fmi3_state_machine;
mod generated_files;
mod keep_angles;
mod long_runs;
mod platforms;
mod readme_cli;
mod rig_calibration;
mod rig_drive;
mod rig_physics;
mod rig_sweep;
mod roller_bearing;
mod several_defects;
mod simulate_cli;
mod simulate_npy;
mod static_equilibrium;
mod step_cap;
mod sweep_cli;
mod sweep_trust;
mod waviness;
