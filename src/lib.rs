//! # bearing-fmu
//!
//! A non-linear rolling-element bearing vibration model (docs/model.md), exported as FMI 2.0 and
//! FMI 3.0 Co-Simulation FMUs, with signal-analysis tools for the vibration it produces. The user
//! contract (artifacts, variable names, CLI) is docs/interface.md.
//!
//! ## Layers
//!
//! Each layer calls only the ones below it:
//!
//! 1. The C exports, [`fmi2::ffi`] and [`fmi3::ffi`] (over [`fmu::ffi`]): pointer checks, the
//!    panic guard, the standard's state machine ([`fmi2::machine`], [`fmi3::machine`]).
//! 2. One FMU instance, [`fmi2::instance`] and [`fmi3::instance`] over the standard-neutral
//!    [`fmu::core`]: experiment set-up, get/set through the variable table, FMU states.
//! 3. [`model`]: the two models (RollingBearing, the test rig; BearingElement, a force element for
//!    a host rotor model) as sets of named variables ([`model::variables`]), and the
//!    [`model::Simulation`] that both the FMI layer and the CLI drive, so that a standalone run and
//!    an FMI host give the same bits.
//! 4. [`bearing`] (the physics, plain Rust in SI units: geometry, Hertz contact, kinematics,
//!    faults, contact forces, the equations of motion) and [`solver`] (the adaptive
//!    Dormand–Prince integrator with breakpoints and snapshot-able state), with [`simd`] (the hot
//!    kernels, portable and with AVX + FMA, same bits, and the token that proves the CPU has AVX
//!    and FMA).
//!
//! Beside them, with the `cli` feature (the FMU library is built without it): [`analysis`] (spectra,
//! envelope, kurtogram, wavelets, the fault diagnosis; no knowledge of the model), [`case_study`]
//! (the chapter's eight cases simulated, analysed and reported, `bearing case-study`), [`sweep`]
//! (datasets of runs from a plan, `bearing sweep`), [`cli`] (the `bearing` subcommands) and
//! [`atomic_file`] (output files that appear whole or not at all).
//!
//! # Example
//!
//! The rig with the default parameters, healthy and with the chapter's largest outer-race spall
//! (OR3), each stepped for 50 ms at the sensor's 51.2 kHz as an FMI host would step it:
//!
//! ```
//! use bearing_fmu::model::{cases, ModelKind, OutputGroups, Outputs, Simulation, Values};
//! use std::f64::consts::TAU;
//!
//! // Steps `case` for 2560 communication steps of 1/51200 s; returns the simulation and the
//! // peak |sensor.ay| after the first 10 ms.
//! let run = |case: &str| -> Result<(Simulation, Values, f64), Box<dyn std::error::Error>> {
//!     let mut values = Values::default();
//!     values.params = cases::preset("default").ok_or("no such preset")?;
//!     cases::case(case).ok_or("no such case")?.apply(&mut values.params);
//!     // Inputs: the shaft at 25 Hz, 50 N along +y on the inner race (the defaults, spelled out).
//!     values.inputs.shaft_speed_rad_s = TAU * 25.0;
//!     values.inputs.load_y_n = 50.0;
//!     let (kind, p, u) = (ModelKind::RollingBearing, &values.params, &values.inputs);
//!     let mut sim = Simulation::new(kind, p, u, 0.0, None)?;
//!     let mut out = Outputs::default();
//!     let mut peak = 0.0_f64;
//!     for k in 1..=2560 {
//!         sim.do_step(&values.inputs, 1.0 / 51200.0)?;
//!         // Only the sensor: the contact outputs are not computed.
//!         sim.update_outputs(&values.inputs, OutputGroups::MOTION, &mut out);
//!         assert!(out.sensor_ay.is_finite());
//!         if k > 512 {
//!             peak = peak.max(out.sensor_ay.abs());
//!         }
//!     }
//!     Ok((sim, values, peak))
//! };
//! let (_, _, healthy) = run("healthy")?;
//! let (sim, values, or3) = run("OR3")?;
//! assert!((sim.time() - 0.05).abs() < 1e-12);
//! // Started in static equilibrium, the healthy rig stays all but still (2e-4 m/s²); every ball
//! // that rolls into the spall rings the resonator (tens of m/s²).
//! assert!(healthy < 1e-2, "healthy: peak |sensor.ay| = {healthy} m/s²");
//! assert!(or3 > 10.0, "OR3: peak |sensor.ay| = {or3} m/s²");
//!
//! // The cage turns at the fundamental train frequency of the geometry,
//! // FTF = f_shaft / 2 · (1 − D_b/D_p · cos α), and the cage angle has advanced by 2π · FTF · t.
//! let p = &values.params;
//! let ftf = 25.0 / 2.0 * (1.0 - p.ball_diameter_m / p.pitch_diameter_m * p.contact_angle_rad.cos());
//! let all = sim.outputs(&values.inputs);
//! assert!((all.ftf_hz - ftf).abs() < 1e-12 * ftf);
//! assert!((all.cage_angle - (TAU * ftf * 0.05).rem_euclid(TAU)).abs() < 1e-9);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

#![deny(missing_docs)]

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
pub mod rig;
pub mod simd;
pub mod solver;
#[cfg(feature = "cli")]
pub mod sweep;
