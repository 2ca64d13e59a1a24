//! Time integration, generic over a small [`System`] trait.

// Every public item is documented; keep it so (issue 15).

use crate::simd::Isa;

mod control;
pub mod dopri5;
pub mod exponential;
mod stepper;

pub use dopri5::{Dopri5, SolverStats, StepFailure};
pub use exponential::{Etdrk4, LinearPart, Watched};
pub use stepper::{EXPONENTIAL_MAX_STEP_S, Method, Stepper};

/// A first-order ODE system ẏ = f(t, y) of fixed size N.
///
/// `isa` is the instruction set the integrator's loop is compiled for (see [`Isa::run`]):
/// passed at every call rather than kept by the system, so that in the loop compiled for AVX
/// it is a constant and the kernels it picks are inlined without a test.
pub trait System<const N: usize> {
    /// Writes f(t, y) into `dy`, computed with the instruction set `isa`.
    fn rhs(&self, isa: Isa, t: f64, y: &[f64; N], dy: &mut [f64; N]);

    /// Called by a Runge–Kutta step before it evaluates its stages at `stage_times`, so that
    /// what depends on time alone can be computed for all of them at once.
    #[inline(always)]
    fn begin_step(&self, _stage_times: &[f64; STAGES]) {}

    /// f at the `stage`-th of the times given to the last [`System::begin_step`] (`t` is that
    /// time); the same as [`System::rhs`] at `t`.
    #[inline(always)]
    fn rhs_stage(&self, isa: Isa, _stage: usize, t: f64, y: &[f64; N], dy: &mut [f64; N]) {
        self.rhs(isa, t, y, dy)
    }
}

/// Right-hand-side evaluations per step of the integrator (Dormand–Prince 5(4) with FSAL).
pub const STAGES: usize = 6;

/// Serde support for fixed-size arrays of any length (serde's own impls stop at 32 and are not
/// generic over the length).
pub mod array_serde {
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    /// Writes the array as a sequence of its `N` numbers.
    pub fn serialize<S: Serializer, const N: usize>(a: &[f64; N], s: S) -> Result<S::Ok, S::Error> {
        a.as_slice().serialize(s)
    }

    /// Reads a sequence of exactly `N` numbers (another length is an error, not a panic).
    pub fn deserialize<'de, D: Deserializer<'de>, const N: usize>(
        d: D,
    ) -> Result<[f64; N], D::Error> {
        let v = Vec::<f64>::deserialize(d)?;
        v.try_into().map_err(|v: Vec<f64>| {
            serde::de::Error::invalid_length(v.len(), &"an array of the state's length")
        })
    }
}
