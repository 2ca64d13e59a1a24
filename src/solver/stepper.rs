//! The integrator a simulation runs: the default Dormand–Prince pair or, opted into with
//! `solver.method`, the exponential integrator of the constant linear part (docs/model.md §7).
//! One type with the methods of both, so that the simulation's code does not depend on which.

use super::exponential::LinearPart;
use super::{Dopri5, Etdrk4, SolverStats, StepFailure, System};
use crate::simd::Isa;
use serde::{Deserialize, Serialize};

/// Which integration scheme (`solver.method`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Method {
    /// Dormand–Prince 5(4) under the step cap `solver.max_step` (the default).
    DormandPrince,
    /// ETDRK4 with the housing's, the resonator's and the shaft's springs and dampers
    /// integrated exactly; `solver.max_step` does not apply (see [`EXPONENTIAL_MAX_STEP_S`]).
    Exponential,
}

/// The step cap of the exponential method (s). `solver.max_step` exists for the explicit
/// pair's stability on the resonator mode, which the exponential method integrates exactly;
/// its steps are the error control's, bounded only by this (far above any the contacts allow).
pub const EXPONENTIAL_MAX_STEP_S: f64 = 1e-3;

/// Either integrator over `N` components, the last `Q` of them quadratures.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, Serialize, Deserialize)]
pub enum Stepper<const N: usize, const Q: usize = 0> {
    /// [`Dopri5`].
    DormandPrince(Dopri5<N, Q>),
    /// [`Etdrk4`] (boxed: its decomposition is larger than the default's state).
    Exponential(Box<Etdrk4<N, Q>>),
}

/// The step cap `method` works with when `solver.max_step` is `max_step`.
fn cap(method: Method, max_step: f64) -> f64 {
    match method {
        Method::DormandPrince => max_step,
        Method::Exponential => EXPONENTIAL_MAX_STEP_S,
    }
}

impl<const N: usize, const Q: usize> Stepper<N, Q> {
    /// Starts `method` at `y0` at `t0` (see [`Dopri5::with_quadratures`] for the tolerances;
    /// `linear` gives the constant linear part of the right-hand side, which only the
    /// exponential method uses).
    pub fn new(
        method: Method,
        t0: f64,
        y0: [f64; N],
        rel_tol: f64,
        abs_tol: [f64; N],
        max_step: f64,
        linear: impl FnOnce() -> LinearPart<N>,
    ) -> Self {
        match method {
            Method::DormandPrince => {
                Stepper::DormandPrince(Dopri5::with_quadratures(t0, y0, rel_tol, abs_tol, max_step))
            }
            Method::Exponential => Stepper::Exponential(Box::new(Etdrk4::new(
                t0,
                y0,
                rel_tol,
                abs_tol,
                cap(method, max_step),
                &linear(),
            ))),
        }
    }

    /// Checks an integrator restored from bytes against the settings (see
    /// [`Dopri5::check_restored`]): the method too, and for the exponential one its linear part.
    #[allow(clippy::too_many_arguments)]
    pub fn check_restored(
        &self,
        method: Method,
        rel_tol: f64,
        abs_tol: &[f64; N],
        max_step: f64,
        linear: impl FnOnce() -> LinearPart<N>,
        usable: bool,
    ) -> Result<(), String> {
        match (self, method) {
            (Stepper::DormandPrince(s), Method::DormandPrince) => {
                s.check_restored(rel_tol, abs_tol, max_step, usable)
            }
            (Stepper::Exponential(s), Method::Exponential) => {
                s.check_restored(rel_tol, abs_tol, cap(method, max_step), &linear(), usable)
            }
            _ => Err("the integrator's method differs from solver.method".into()),
        }
    }

    /// Where the integrator stands (s).
    pub fn time(&self) -> f64 {
        match self {
            Stepper::DormandPrince(s) => s.time(),
            Stepper::Exponential(s) => s.time(),
        }
    }

    /// Where the last accepted step began.
    pub fn last_step_start(&self) -> f64 {
        match self {
            Stepper::DormandPrince(s) => s.last_step_start(),
            Stepper::Exponential(s) => s.last_step_start(),
        }
    }

    /// y at [`Stepper::time`].
    pub fn state(&self) -> &[f64; N] {
        match self {
            Stepper::DormandPrince(s) => s.state(),
            Stepper::Exponential(s) => s.state(),
        }
    }

    /// The counts since the start.
    pub fn stats(&self) -> SolverStats {
        match self {
            Stepper::DormandPrince(s) => s.stats(),
            Stepper::Exponential(s) => s.stats(),
        }
    }

    /// The right-hand side changed at the current time (a breakpoint).
    pub fn invalidate_derivative(&mut self) {
        match self {
            Stepper::DormandPrince(s) => s.invalidate_derivative(),
            Stepper::Exponential(s) => s.invalidate_derivative(),
        }
    }

    /// Moves back to `t` inside the last accepted step.
    pub fn rewind_to(&mut self, t: f64) {
        match self {
            Stepper::DormandPrince(s) => s.rewind_to(t),
            Stepper::Exponential(s) => s.rewind_to(t),
        }
    }

    /// The solution at `t` in the last accepted step, by the dense output.
    #[inline(always)]
    pub fn interpolate(&self, t: f64) -> [f64; N] {
        match self {
            Stepper::DormandPrince(s) => s.interpolate(t),
            Stepper::Exponential(s) => s.interpolate(t),
        }
    }

    /// The quadratures at `t` in the last accepted step.
    #[inline(always)]
    pub fn quadratures_at(&self, t: f64) -> [f64; Q] {
        match self {
            Stepper::DormandPrince(s) => s.quadratures_at(t),
            Stepper::Exponential(s) => s.quadratures_at(t),
        }
    }

    /// Moves the quadratures' origin by `offset`.
    pub fn shift_quadratures(&mut self, offset: &[f64; Q]) {
        match self {
            Stepper::DormandPrince(s) => s.shift_quadratures(offset),
            Stepper::Exponential(s) => s.shift_quadratures(offset),
        }
    }

    /// Takes accepted steps until `t_target`, never past `t_stop`.
    pub fn advance<S: System<N>>(
        &mut self,
        isa: Isa,
        sys: &S,
        t_target: f64,
        t_stop: f64,
    ) -> Result<(), StepFailure> {
        match self {
            Stepper::DormandPrince(s) => s.advance(isa, sys, t_target, t_stop),
            Stepper::Exponential(s) => s.advance(isa, sys, t_target, t_stop),
        }
    }
}
