//! Dormand–Prince 5(4) with PI step-size control, FSAL, per-component absolute tolerances,
//! a step cap, dense output, and exact stops at caller-given breakpoints.
//!
//! The integrator is a plain value (a few hundred bytes): cloning it is a snapshot, so an FMU
//! state is just a copy, and advancing again from a restored copy repeats the run bit for bit.

// Index loops over the stages read like the tableau they implement.
#![allow(clippy::needless_range_loop)]

use super::control::{ERR_PREV_FLOOR, MAX_SHRINK, accepted_factor, accepts, rejected_factor};
use super::{System, array_serde};
use crate::simd::{ForIsa, Isa};
use serde::{Deserialize, Serialize};

// Butcher tableau (Dormand & Prince 1980; Hairer, Nørsett & Wanner, Table 5.2).
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
// Error coefficients: 5th-order minus 4th-order weights.
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
// Dense output (Hairer's CONTD5 coefficients).
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// Counters for benchmarks and diagnostics.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct SolverStats {
    /// Calls of the right-hand side: six per step attempt (FSAL), and one more whenever the
    /// first-stage derivative is evaluated afresh (at the start and after a breakpoint).
    pub rhs_evaluations: u64,
    /// Steps whose error estimate met the tolerances.
    pub accepted_steps: u64,
    /// Steps retried with a smaller step size.
    pub rejected_steps: u64,
}

/// Why the integrator could not go on.
#[derive(Debug, Clone, PartialEq)]
pub enum StepFailure {
    /// The step size fell below what the time's precision can represent.
    StepSizeUnderflow {
        /// Where the integrator stood (s, on the model's clock).
        t: f64,
        /// The step size it would have needed (s).
        h: f64,
    },
    /// The right-hand side or the solution stopped being finite.
    NonFinite {
        /// Where the integrator stood (s, on the model's clock).
        t: f64,
    },
    /// Too many rejected steps in a row (the problem changed beyond what the tolerances allow).
    TooManyRejections {
        /// Where the integrator stood (s, on the model's clock).
        t: f64,
    },
    /// Far more steps than the step cap asks for (see [`work_limit`]): the step size collapsed.
    TooMuchWork {
        /// How far the integrator got (s, on the model's clock).
        t: f64,
        /// The steps it took to get there.
        steps: u64,
    },
}

/// The most steps one `advance` over `span` seconds may take: a thousand times what the step cap
/// `max_step` alone needs, plus 10^5. Reaching it means the step size collapsed far below the
/// cap, e.g. under contact forces from an absurd input (a journal displaced by 1e77 m), where
/// fmi2DoStep would otherwise take ~forever (found by fuzzing); like CVODE's mxstep.
pub fn work_limit(span: f64, max_step: f64) -> u64 {
    let cap_steps = (span / max_step.min(STEP_SCALE_CAP)).ceil();
    if cap_steps.is_finite() {
        (1000.0 * cap_steps).min(1e15) as u64 + WORK_LIMIT_FLOOR
    } else {
        u64::MAX
    }
}

/// The step to try from `t` with `remaining` to the stop, the controller proposing `h` under
/// the cap `max_step`, and whether it was shortened: land exactly on the stop, and avoid a
/// sliver step just before it (unless half the way is below the time's resolution: then the
/// whole way).
#[inline(always)]
pub(super) fn step_towards(t: f64, remaining: f64, h: f64, max_step: f64) -> (f64, bool) {
    let proposed = h.min(max_step);
    if proposed >= remaining * (1.0 - 1e-9) {
        (remaining, true)
    } else if proposed > 0.5 * remaining && remaining <= max_step {
        if t + 0.5 * remaining > t {
            (0.5 * remaining, true)
        } else {
            (remaining, true)
        }
    } else {
        (proposed, false)
    }
}

/// Checks a restored integrator's last step [t_prev, t] and step size h: finite, ordered,
/// non-negative. The reason when not.
pub(super) fn check_restored_step(t_prev: f64, t: f64, h: f64) -> Result<(), String> {
    if !(t.is_finite() && t_prev.is_finite() && t_prev <= t) {
        return Err(format!(
            "the integrator's last step [{t_prev}, {t}] is not an ordered finite interval"
        ));
    }
    if !(h.is_finite() && h >= 0.0) {
        return Err(format!("the integrator's step size {h} is invalid"));
    }
    Ok(())
}

/// The smallest [`work_limit`].
const WORK_LIMIT_FLOOR: u64 = 100_000;

/// The largest step cap the work limit and the underflow test take as the scale of a step (s).
/// The bearing's stiff modes (the 10 kHz resonator, the contacts) hold the error-controlled
/// step near 1e-5 s, so a larger `max_step` caps nothing; taken at its word, a cap of 1.7e10 s
/// made 3e-5 s (a normal first step) an "underflow", and one of 1e12 s would have allowed only
/// 1e5 steps per advance (one second of 1e-5 s steps). Above 1 ms the scale stays at 1 ms.
const STEP_SCALE_CAP: f64 = 1e-3;

impl StepFailure {
    /// The failure with its time counted from `epoch` (the caller's clock, where the
    /// integrator's counts from a start time).
    pub fn after(self, epoch: f64) -> StepFailure {
        match self {
            StepFailure::StepSizeUnderflow { t, h } => {
                StepFailure::StepSizeUnderflow { t: epoch + t, h }
            }
            StepFailure::NonFinite { t } => StepFailure::NonFinite { t: epoch + t },
            StepFailure::TooManyRejections { t } => StepFailure::TooManyRejections { t: epoch + t },
            StepFailure::TooMuchWork { t, steps } => StepFailure::TooMuchWork {
                t: epoch + t,
                steps,
            },
        }
    }
}

impl std::fmt::Display for StepFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StepFailure::StepSizeUnderflow { t, h } => write!(
                f,
                "integrator step size underflow (h = {h:e} s at t = {t} s)"
            ),
            StepFailure::NonFinite { t } => write!(f, "the state became non-finite at t = {t} s"),
            StepFailure::TooManyRejections { t } => write!(
                f,
                "the integrator rejected too many steps in a row at t = {t} s"
            ),
            StepFailure::TooMuchWork { t, steps } => write!(
                f,
                "the integrator took {steps} steps and got to t = {t} s only (the step size collapsed)"
            ),
        }
    }
}

/// The Dormand–Prince 5(4) integrator of an `N`-state system, with FSAL, PI step-size control,
/// a step cap, dense output over the last step, rewinding within it and breakpoints that the
/// caller steps onto exactly. Serializable: its whole state is part of an FMU state.
///
/// The last `Q` of the `N` components are quadratures (as CVODES calls them): integrals
/// ∫ g(t, y) dt of functions of the others, such as the impulse of a force. They are integrated
/// with the same stages and dense output, but outside the error control and the starting-step
/// heuristic, so that the other components take exactly the steps, and have exactly the bits,
/// they would have without them. Their derivative must not depend on them.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Dopri5<const N: usize, const Q: usize = 0> {
    t: f64,
    #[serde(with = "array_serde")]
    y: [f64; N],
    /// f(t, y): the first stage of the next step (FSAL). Valid when `derivative_valid`.
    #[serde(with = "array_serde")]
    k1: [f64; N],
    derivative_valid: bool,
    /// Proposed size of the next step (0: not chosen yet).
    h: f64,
    err_prev: f64,
    rel_tol: f64,
    #[serde(with = "array_serde")]
    abs_tol: [f64; N],
    max_step: f64,
    /// Dense-output polynomial of the last accepted step over [t_prev, t].
    t_prev: f64,
    #[serde(with = "dense_serde")]
    dense: [[f64; N]; 5],
    stats: SolverStats,
    /// Stages k2..k7 and the candidate solution of the step being tried: scratch, rebuilt by
    /// every step, so neither copied between calls nor part of a snapshot.
    #[serde(skip, default = "Scratch::zeroed")]
    scratch: Scratch<N>,
}

/// One `advance`: the stepping loop as a body for [`Isa::run`] to compile per instruction set.
struct Stepping<'a, S, const N: usize, const Q: usize> {
    solver: &'a mut Dopri5<N, Q>,
    sys: &'a S,
    t_target: f64,
    t_stop: f64,
}

impl<S: System<N>, const N: usize, const Q: usize> ForIsa for Stepping<'_, S, N, Q> {
    type Output = Result<(), StepFailure>;

    #[inline(always)]
    fn run(self, isa: Isa) -> Self::Output {
        self.solver
            .advance_steps(isa, self.sys, self.t_target, self.t_stop)
    }
}

#[derive(Debug, Clone)]
struct Scratch<const N: usize> {
    k: [[f64; N]; 6],
    y_new: [f64; N],
}

impl<const N: usize> Scratch<N> {
    fn zeroed() -> Self {
        Scratch {
            k: [[0.0; N]; 6],
            y_new: [0.0; N],
        }
    }
}

mod dense_serde {
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    pub fn serialize<S: Serializer, const N: usize>(
        a: &[[f64; N]; 5],
        s: S,
    ) -> Result<S::Ok, S::Error> {
        a.iter()
            .flat_map(|r| r.iter().copied())
            .collect::<Vec<f64>>()
            .serialize(s)
    }

    pub fn deserialize<'de, D: Deserializer<'de>, const N: usize>(
        d: D,
    ) -> Result<[[f64; N]; 5], D::Error> {
        let v = Vec::<f64>::deserialize(d)?;
        if v.len() != 5 * N {
            return Err(serde::de::Error::invalid_length(
                v.len(),
                &"5 x state length",
            ));
        }
        let mut out = [[0.0; N]; 5];
        for (i, row) in out.iter_mut().enumerate() {
            row.copy_from_slice(&v[i * N..(i + 1) * N]);
        }
        Ok(out)
    }
}

impl<const N: usize> Dopri5<N> {
    /// Starts at `y0` at `t0`, with relative tolerance `rel_tol`, per-component absolute
    /// tolerances `abs_tol` (in the states' units) and no step longer than `max_step` (s).
    pub fn new(t0: f64, y0: [f64; N], rel_tol: f64, abs_tol: [f64; N], max_step: f64) -> Self {
        Self::with_quadratures(t0, y0, rel_tol, abs_tol, max_step)
    }
}

impl<const N: usize, const Q: usize> Dopri5<N, Q> {
    /// The components under error control: all but the `Q` quadratures.
    const CONTROLLED: usize = {
        assert!(
            Q < N,
            "a system needs at least one component that is not a quadrature"
        );
        N - Q
    };

    /// As [`Dopri5::new`], with the last `Q` components quadratures (their absolute tolerances
    /// are kept but not used).
    pub fn with_quadratures(
        t0: f64,
        y0: [f64; N],
        rel_tol: f64,
        abs_tol: [f64; N],
        max_step: f64,
    ) -> Self {
        // Evaluated here, so that a `Q` of `N` or more fails to compile.
        let _ = Self::CONTROLLED;
        Dopri5 {
            t: t0,
            y: y0,
            k1: [0.0; N],
            derivative_valid: false,
            h: 0.0,
            err_prev: 1e-4,
            rel_tol,
            abs_tol,
            max_step,
            t_prev: t0,
            dense: [y0, [0.0; N], [0.0; N], [0.0; N], [0.0; N]],
            stats: SolverStats::default(),
            scratch: Scratch::zeroed(),
        }
    }

    /// Where the integrator stands (s): the end of the last accepted step.
    pub fn time(&self) -> f64 {
        self.t
    }

    /// Checks an integrator restored from bytes: the settings must be those given, and with
    /// `usable` (a state it can step on from) every number finite, the last step ordered and the
    /// step size non-negative. The reason when not.
    pub fn check_restored(
        &self,
        rel_tol: f64,
        abs_tol: &[f64; N],
        max_step: f64,
        usable: bool,
    ) -> Result<(), String> {
        if self.rel_tol != rel_tol || self.abs_tol != *abs_tol || self.max_step != max_step {
            return Err(
                "the integrator's tolerances or step cap differ from the parameters".into(),
            );
        }
        if !usable {
            return Ok(());
        }
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        check_restored_step(self.t_prev, self.t, self.h)?;
        if !(self.err_prev.is_finite() && self.err_prev >= ERR_PREV_FLOOR) {
            return Err(format!(
                "the integrator's previous error {} is invalid",
                self.err_prev
            ));
        }
        if !(finite(&self.y) && finite(&self.k1) && self.dense.iter().all(|r| finite(r))) {
            return Err("the integrator's state is not finite".into());
        }
        Ok(())
    }

    /// Where the last accepted step began (its dense output covers [this, time()]).
    pub fn last_step_start(&self) -> f64 {
        self.t_prev
    }

    /// y at [`Dopri5::time`].
    pub fn state(&self) -> &[f64; N] {
        &self.y
    }

    /// The counts since the start.
    pub fn stats(&self) -> SolverStats {
        self.stats
    }

    /// The right-hand side changed at the current time (a breakpoint was processed): the FSAL
    /// derivative must be evaluated afresh before the next step.
    pub fn invalidate_derivative(&mut self) {
        self.derivative_valid = false;
    }

    /// Moves the integrator back to `t` inside the last accepted step, taking the interpolated
    /// state (used when inputs change at a communication point the integrator has passed).
    pub fn rewind_to(&mut self, t: f64) {
        if t != self.t {
            self.y = self.interpolate(t);
            self.t = t;
            self.t_prev = t;
            self.dense = [self.y, [0.0; N], [0.0; N], [0.0; N], [0.0; N]];
            self.derivative_valid = false;
        }
    }

    /// The solution at `t` in [t_prev, t] by the 4th-order dense output of the last step.
    #[inline(always)]
    pub fn interpolate(&self, t: f64) -> [f64; N] {
        if t == self.t {
            return self.y;
        }
        let h = self.t - self.t_prev;
        let s = if h > 0.0 { (t - self.t_prev) / h } else { 1.0 };
        let s1 = 1.0 - s;
        let d = &self.dense;
        let mut out = [0.0; N];
        for i in 0..N {
            out[i] = d[0][i] + s * (d[1][i] + s1 * (d[2][i] + s * (d[3][i] + s1 * d[4][i])));
        }
        out
    }

    /// The quadratures (the last `Q` components) at `t` in [t_prev, t], by the dense output.
    #[inline(always)]
    pub fn quadratures_at(&self, t: f64) -> [f64; Q] {
        let y = self.interpolate(t);
        let mut q = [0.0; Q];
        q.copy_from_slice(&y[Self::CONTROLLED..]);
        q
    }

    /// Subtracts `offset` from the quadratures everywhere (the state and the last step's dense
    /// output): an integral's origin is the caller's to choose, and moving it to the start of
    /// each interval keeps a run of hours from accumulating a total whose last digits are the
    /// interval's whole integral. Nothing else changes: no derivative depends on a quadrature.
    pub fn shift_quadratures(&mut self, offset: &[f64; Q]) {
        for (i, o) in offset.iter().enumerate() {
            self.y[Self::CONTROLLED + i] -= o;
            self.dense[0][Self::CONTROLLED + i] -= o;
        }
    }

    /// Takes accepted steps until the time reaches at least `t_target`, never stepping past
    /// `t_stop` (≥ t_target): stops exactly on `t_stop` when it gets there. With
    /// `t_stop == t_target` the integrator ends exactly on the target. The stepping loop and
    /// the right-hand side inlined into it are compiled for `isa`: with AVX, the stage
    /// combinations, the error norm and the dense output run on four states per instruction
    /// instead of two, with the same bits (element-wise IEEE operations only, fused
    /// multiply-adds exactly where the portable build calls `mul_add`, sums in source order).
    pub fn advance<S: System<N>>(
        &mut self,
        isa: Isa,
        sys: &S,
        t_target: f64,
        t_stop: f64,
    ) -> Result<(), StepFailure> {
        isa.run(Stepping {
            solver: self,
            sys,
            t_target,
            t_stop,
        })
    }

    /// The stepping loop, compiled for `isa` by [`Isa::run`] (see [`Stepping`]).
    #[inline(always)]
    fn advance_steps<S: System<N>>(
        &mut self,
        isa: Isa,
        sys: &S,
        t_target: f64,
        t_stop: f64,
    ) -> Result<(), StepFailure> {
        debug_assert!(t_stop >= t_target);
        if !self.derivative_valid {
            sys.rhs(isa, self.t, &self.y, &mut self.k1);
            self.stats.rhs_evaluations += 1;
            self.derivative_valid = true;
        }
        if self.h <= 0.0 {
            self.h = self.initial_step(isa, sys, t_stop - self.t);
        }
        let mut rejections_in_a_row = 0u32;
        // The work limit is at least 10^5 steps: it is computed only when that many are reached.
        let (mut steps, mut limit) = (0u64, WORK_LIMIT_FLOOR);
        let span = t_target - self.t;
        while self.t < t_target {
            steps += 1;
            if steps > limit {
                limit = work_limit(span, self.max_step);
                if steps > limit {
                    return Err(StepFailure::TooMuchWork { t: self.t, steps });
                }
            }
            let remaining = t_stop - self.t;
            let (h, clipped) = step_towards(self.t, remaining, self.h, self.max_step);
            // A step the controller chose that is a few ulps of t has collapsed. Near t = 0 the
            // time itself gives no scale: the step cap does (up to STEP_SCALE_CAP: a cap beyond
            // any step the error control allows, even 1e300 s, means no cap). A step shortened to
            // land on a stop is as short as the stop is near, which can be an ulp late in a run
            // (two events a nanosecond apart at t = 1e6 s): it is taken.
            let scale = self.t.abs().max(self.max_step.min(STEP_SCALE_CAP));
            if h.is_nan() || (!clipped && h <= f64::EPSILON * 8.0 * scale) {
                return Err(StepFailure::StepSizeUnderflow { t: self.t, h });
            }
            let err_sq = self.try_step(isa, sys, h);
            if !err_sq.is_finite() {
                // A non-finite stage: shrink hard; a finite state can still be reached.
                if !self.scratch.y_new.iter().all(|v| v.is_finite()) && h < 1e-3 * self.max_step {
                    return Err(StepFailure::NonFinite { t: self.t });
                }
                self.h = h * MAX_SHRINK;
                self.stats.rejected_steps += 1;
                rejections_in_a_row += 1;
            } else if accepts(err_sq) {
                self.accept(isa, h, clipped && h == remaining, t_stop);
                let h_new = h / accepted_factor(err_sq, self.err_prev);
                self.err_prev = err_sq.sqrt().max(ERR_PREV_FLOOR);
                // A step shortened to meet a stop says nothing against the longer proposal.
                self.h = if clipped { h_new.max(self.h) } else { h_new };
                rejections_in_a_row = 0;
            } else {
                self.h = h / rejected_factor(err_sq);
                self.stats.rejected_steps += 1;
                rejections_in_a_row += 1;
            }
            if rejections_in_a_row > 60 {
                return Err(StepFailure::TooManyRejections { t: self.t });
            }
        }
        Ok(())
    }

    #[inline(always)]
    fn accept(&mut self, isa: Isa, h: f64, exact_stop: bool, t_stop: f64) {
        let (y0, k1) = (&self.y, &self.k1);
        let Scratch { k, y_new } = &self.scratch;
        let k7 = &k[5];
        for i in 0..N {
            let dy = y_new[i] - y0[i];
            let bspl = h * k1[i] - dy;
            self.dense[0][i] = y0[i];
            self.dense[1][i] = dy;
            self.dense[2][i] = bspl;
            self.dense[3][i] = dy - h * k7[i] - bspl;
        }
        let weights = [D1, D3, D4, D5, D6, D7];
        let stages = [k1, &k[1], &k[2], &k[3], &k[4], k7];
        isa.combination(None, h, weights, stages, &mut self.dense[4]);
        self.t_prev = self.t;
        self.t = if exact_stop { t_stop } else { self.t + h };
        self.y = *y_new;
        self.k1 = *k7;
        self.stats.accepted_steps += 1;
    }

    /// Tries a step of size h from the current state; leaves the stages and the candidate in
    /// the scratch space and returns the mean square of the scaled error estimate.
    #[inline(always)]
    fn try_step<S: System<N>>(&mut self, isa: Isa, sys: &S, h: f64) -> f64 {
        let (t, y, k1) = (self.t, &self.y, &self.k1);
        let Scratch { k, y_new } = &mut self.scratch;
        let times = [t + C2 * h, t + C3 * h, t + C4 * h, t + C5 * h, t + h, t + h];
        sys.begin_step(&times);
        let mut yt = [0.0; N];
        // k1, the last step's final stage, is the newest term: fused on last, as in `combination`
        let h21 = h * A21;
        for i in 0..N {
            yt[i] = h21.mul_add(k1[i], y[i]);
        }
        sys.rhs_stage(isa, 0, times[0], &yt, &mut k[0]);
        isa.combination(Some(y), h, [A31, A32], [k1, &k[0]], &mut yt);
        sys.rhs_stage(isa, 1, times[1], &yt, &mut k[1]);
        isa.combination(Some(y), h, [A41, A42, A43], [k1, &k[0], &k[1]], &mut yt);
        sys.rhs_stage(isa, 2, times[2], &yt, &mut k[2]);
        let a5 = [A51, A52, A53, A54];
        isa.combination(Some(y), h, a5, [k1, &k[0], &k[1], &k[2]], &mut yt);
        sys.rhs_stage(isa, 3, times[3], &yt, &mut k[3]);
        let a6 = [A61, A62, A63, A64, A65];
        isa.combination(Some(y), h, a6, [k1, &k[0], &k[1], &k[2], &k[3]], &mut yt);
        sys.rhs_stage(isa, 4, times[4], &yt, &mut k[4]);
        let a7 = [A71, A73, A74, A75, A76];
        isa.combination(Some(y), h, a7, [k1, &k[1], &k[2], &k[3], &k[4]], y_new);
        sys.rhs_stage(isa, 5, times[5], y_new, &mut k[5]);
        self.stats.rhs_evaluations += 6;
        self.error_mean_square(isa, h)
    }

    /// The square of Hairer's scaled RMS norm of the error estimate h Σ eᵢ kᵢ of the step in
    /// the scratch space, each component scaled by atol + rtol·max(|y|, |y_new|) (the root is
    /// taken by the controller only when it needs it: see `control`).
    #[inline(always)]
    fn error_mean_square(&self, isa: Isa, h: f64) -> f64 {
        let (y, k1) = (&self.y, &self.k1);
        let Scratch { k, y_new } = &self.scratch;
        let mut err = [0.0; N];
        let weights = [E1, E3, E4, E5, E6, E7];
        isa.combination(
            None,
            h,
            weights,
            [k1, &k[1], &k[2], &k[3], &k[4], &k[5]],
            &mut err,
        );
        // The quadratures are not controlled: only the first CONTROLLED ratios are filled.
        let mut ratio = [0.0; N];
        for i in 0..Self::CONTROLLED {
            let e = err[i];
            // A plain comparison rather than f64::max (whose NaN rule costs a blend per
            // component); a NaN here makes the error NaN anyway through e.
            let (a, b) = (y[i].abs(), y_new[i].abs());
            let scale = self.abs_tol[i] + self.rel_tol * if a > b { a } else { b };
            ratio[i] = e / scale;
        }
        // Two interleaved partial sums: the squares add in vector lanes instead of one chain.
        let mut sum = [0.0; 2];
        let m = Self::CONTROLLED;
        for pair in ratio[..m].chunks_exact(2) {
            sum[0] += pair[0] * pair[0];
            sum[1] += pair[1] * pair[1];
        }
        if m % 2 == 1 {
            sum[0] += ratio[m - 1] * ratio[m - 1];
        }
        (sum[0] + sum[1]) / m as f64
    }

    /// Hairer's starting-step heuristic, bounded by the cap and the span.
    fn initial_step<S: System<N>>(&mut self, isa: Isa, sys: &S, span: f64) -> f64 {
        let scale = |i: usize, y: &[f64; N]| self.abs_tol[i] + self.rel_tol * y[i].abs();
        let m = Self::CONTROLLED;
        let norm = |v: &[f64; N], y: &[f64; N]| {
            ((0..m).map(|i| (v[i] / scale(i, y)).powi(2)).sum::<f64>() / m as f64).sqrt()
        };
        let d0 = norm(&self.y, &self.y);
        let d1 = norm(&self.k1, &self.y);
        let h0 = if d0 < 1e-5 || d1 < 1e-5 {
            1e-6
        } else {
            0.01 * d0 / d1
        };
        let h0 = h0.min(self.max_step).min(span.max(f64::MIN_POSITIVE));
        let mut y1 = [0.0; N];
        for i in 0..N {
            y1[i] = self.y[i] + h0 * self.k1[i];
        }
        let mut f1 = [0.0; N];
        sys.rhs(isa, self.t + h0, &y1, &mut f1);
        self.stats.rhs_evaluations += 1;
        let mut diff = [0.0; N];
        for i in 0..N {
            diff[i] = f1[i] - self.k1[i];
        }
        let d2 = norm(&diff, &self.y) / h0;
        let h1 = if d1.max(d2) <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            (0.01 / d1.max(d2)).powf(0.2)
        };
        (100.0 * h0).min(h1).min(self.max_step)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Undamped oscillator ẍ = −ω² x: exact solution cos(ωt).
    struct Oscillator(f64);
    impl System<2> for Oscillator {
        fn rhs(&self, _isa: Isa, _t: f64, y: &[f64; 2], dy: &mut [f64; 2]) {
            dy[0] = y[1];
            dy[1] = -self.0 * self.0 * y[0];
        }
    }

    fn solver(rtol: f64) -> Dopri5<2> {
        Dopri5::new(0.0, [1.0, 0.0], rtol, [rtol * 1e-3; 2], 1.0)
    }

    #[test]
    fn a_collapsed_step_size_stops_at_the_work_limit() {
        // An oscillator at 1e7 rad/s needs ≈ 3e-7 s steps for stability: 3e5 steps for 0.1 s,
        // beyond the limit of 1000 × (0.1 s / 0.1 s) + 1e5 that a 0.1 s step cap allows.
        let mut s = solver(1e-6);
        s.max_step = 0.1;
        s.h = 1e-7; // start near the stable step (the initial-step guess is far below it)
        let t0 = std::time::Instant::now();
        match s.advance(Isa::detect(), &Oscillator(1e7), 0.1, 0.1) {
            Err(StepFailure::TooMuchWork { steps, .. }) => {
                assert_eq!(steps, work_limit(0.1, 0.1) + 1)
            }
            other => panic!("expected the work limit, got {other:?}"),
        }
        assert!(t0.elapsed().as_secs() < 5);
    }

    #[test]
    fn oscillator_error_shrinks_with_tolerance() {
        let w = 2.0 * std::f64::consts::PI;
        let mut errs = vec![];
        for rtol in [1e-4, 1e-7, 1e-10] {
            let mut s = solver(rtol);
            s.advance(Isa::detect(), &Oscillator(w), 3.0, 3.0).unwrap();
            assert_eq!(s.time(), 3.0);
            errs.push((s.state()[0] - (w * 3.0).cos()).abs());
        }
        assert!(
            errs[1] < errs[0] * 0.05 && errs[2] < errs[1] * 0.05,
            "{errs:?}"
        );
        assert!(errs[2] < 1e-8, "{errs:?}");
    }

    #[test]
    fn repeated_advances_equal_one_advance_when_stops_are_free() {
        // Advancing to intermediate targets with a free stop must not change the step sequence.
        let sys = Oscillator(5.0);
        let mut once = solver(1e-8);
        once.advance(Isa::detect(), &sys, 2.0, 2.0).unwrap();
        let mut many = solver(1e-8);
        for k in 1..=40 {
            let t = k as f64 * 0.05;
            many.advance(
                Isa::detect(),
                &sys,
                t,
                if k == 40 { 2.0 } else { f64::INFINITY },
            )
            .unwrap();
        }
        assert_eq!(once.stats().accepted_steps, many.stats().accepted_steps);
        assert!((once.state()[0] - many.state()[0]).abs() < 1e-15);
    }

    #[test]
    fn dense_output_is_accurate_inside_a_step() {
        let w = 3.0;
        let mut s = Dopri5::new(0.0, [1.0, 0.0], 1e-9, [1e-12; 2], 0.5);
        s.advance(Isa::detect(), &Oscillator(w), 1.0, f64::INFINITY)
            .unwrap();
        let (a, b) = (s.t_prev, s.time());
        let tm = 0.5 * (a + b);
        assert!((s.interpolate(tm)[0] - (w * tm).cos()).abs() < 1e-8);
    }

    #[test]
    fn step_cap_bounds_every_step() {
        let mut s = Dopri5::new(0.0, [1.0, 0.0], 1e-3, [1e-3; 2], 0.01);
        s.advance(Isa::detect(), &Oscillator(1.0), 1.0, 1.0)
            .unwrap();
        assert!(s.stats().accepted_steps >= 100);
    }

    /// Twelve coupled oscillators, nonlinear enough that every stage matters.
    struct Chain;
    impl System<12> for Chain {
        fn rhs(&self, _isa: Isa, t: f64, y: &[f64; 12], dy: &mut [f64; 12]) {
            for i in 0..6 {
                let left = if i > 0 { y[i - 1] } else { t.sin() };
                dy[i] = y[i + 6];
                dy[i + 6] = -(y[i] - left) * (1.0 + y[i] * y[i]) - 0.1 * y[i + 6];
            }
        }
    }

    #[test]
    #[cfg_attr(not(target_arch = "x86_64"), ignore = "AVX exists only on x86-64")]
    fn the_avx_path_of_the_stepping_loop_gives_the_portable_bits() {
        let avx = crate::simd::avx_to_compare();
        let y0 = [
            0.3, -0.2, 0.1, 0.0, 0.5, -0.4, 0.0, 0.1, 0.0, -0.3, 0.2, 0.0,
        ];
        let mut a = Dopri5::new(0.0, y0, 1e-8, [1e-10; 12], 0.05);
        let mut b = a.clone();
        a.advance(Isa::Portable, &Chain, 20.0, 20.0).unwrap();
        b.advance(avx, &Chain, 20.0, 20.0).unwrap();
        assert_eq!(a.stats(), b.stats());
        assert_eq!(a.state(), b.state());
        assert_eq!(a.dense, b.dense);
    }

    #[test]
    fn a_restored_clone_repeats_the_run_bit_for_bit() {
        let sys = Oscillator(7.0);
        let mut a = solver(1e-6);
        a.advance(Isa::detect(), &sys, 0.3, f64::INFINITY).unwrap();
        let snapshot: Dopri5<2> =
            serde_json::from_str(&serde_json::to_string(&a).unwrap()).unwrap();
        a.advance(Isa::detect(), &sys, 1.0, 1.0).unwrap();
        let mut b = snapshot;
        b.advance(Isa::detect(), &sys, 1.0, 1.0).unwrap();
        assert_eq!(a.state(), b.state());
    }

    /// The oscillator with its displacement's integral ∫ x dt as a quadrature (third component).
    struct OscillatorWithIntegral(f64);
    impl System<3> for OscillatorWithIntegral {
        fn rhs(&self, isa: Isa, t: f64, y: &[f64; 3], dy: &mut [f64; 3]) {
            let (mut d, state) = ([0.0; 2], [y[0], y[1]]);
            Oscillator(self.0).rhs(isa, t, &state, &mut d);
            dy[..2].copy_from_slice(&d);
            dy[2] = y[0];
        }
    }

    #[test]
    fn a_quadrature_leaves_the_steps_and_bits_of_the_other_components_alone() {
        // Its tolerance is absurdly tight: were it controlled, the step sequence would change.
        let w = 7.0;
        let mut plain = Dopri5::new(0.0, [1.0, 0.0], 1e-7, [1e-10; 2], 0.5);
        let mut with_q = Dopri5::<3, 1>::with_quadratures(
            0.0,
            [1.0, 0.0, 0.0],
            1e-7,
            [1e-10, 1e-10, 1e-30],
            0.5,
        );
        plain
            .advance(Isa::detect(), &Oscillator(w), 2.0, 2.0)
            .unwrap();
        with_q
            .advance(Isa::detect(), &OscillatorWithIntegral(w), 2.0, 2.0)
            .unwrap();
        assert_eq!(plain.stats(), with_q.stats());
        assert_eq!(plain.state()[..], with_q.state()[..2]);
    }

    #[test]
    fn a_quadrature_integrates_to_the_exact_integral_inside_and_at_the_end_of_steps() {
        // ∫₀ᵗ cos(ωs) ds = sin(ωt)/ω. Dense output is 4th order: 1e-9 of the amplitude 1/ω at
        // rtol 1e-9 inside a step; the 5th-order solution at the end of the run.
        let w = 3.0;
        let mut s = Dopri5::<3, 1>::with_quadratures(0.0, [1.0, 0.0, 0.0], 1e-9, [1e-12; 3], 0.5);
        s.advance(
            Isa::detect(),
            &OscillatorWithIntegral(w),
            1.0,
            f64::INFINITY,
        )
        .unwrap();
        let tm = 0.5 * (s.last_step_start() + s.time());
        assert!((s.quadratures_at(tm)[0] - (w * tm).sin() / w).abs() < 1e-9 / w);
        s.advance(Isa::detect(), &OscillatorWithIntegral(w), 2.0, 2.0)
            .unwrap();
        assert!((s.state()[2] - (w * 2.0).sin() / w).abs() < 1e-9 / w);
    }

    #[test]
    fn shifting_a_quadrature_moves_its_origin_and_nothing_else() {
        let w = 3.0;
        let mut s = Dopri5::<3, 1>::with_quadratures(0.0, [1.0, 0.0, 0.0], 1e-9, [1e-12; 3], 0.5);
        s.advance(
            Isa::detect(),
            &OscillatorWithIntegral(w),
            0.7,
            f64::INFINITY,
        )
        .unwrap();
        let (ta, tb) = (0.7, s.time());
        let before = (
            s.quadratures_at(ta)[0],
            s.quadratures_at(tb)[0],
            s.interpolate(ta),
        );
        s.shift_quadratures(&[before.0]);
        assert!(s.quadratures_at(ta)[0].abs() < 1e-16);
        assert!((s.quadratures_at(tb)[0] - (before.1 - before.0)).abs() < 1e-16);
        assert_eq!(s.interpolate(ta)[..2], before.2[..2]);
    }
}
