//! Step-size control factors (Hairer's DOPRI5 PI controller) without libm's `powf`.
//!
//! The factors only steer the step size, so they need a few significant digits, not the last
//! ulp: `err^α / err_prev^β` is computed as one `2^(α log₂ err − β log₂ err_prev)` with short
//! series (relative error < 1e-8), about a fifth of the two `powf` calls it replaces. The
//! arithmetic is plain IEEE operations, so the step sequence is the same on every machine.

// PI controller (Hairer's DOPRI5 defaults): β = 0.04, α = 1/5 − 0.75 β.
const BETA: f64 = 0.04;
const ALPHA: f64 = 0.2 - 0.75 * BETA;
const SAFETY: f64 = 0.9;
/// Bounds of the factor h_old / h_new.
pub const MAX_SHRINK: f64 = 0.2;
/// Growth per accepted step (Hairer: 10). While a ball is in or just out of the spall the
/// error estimate swings with the phase of the 15 kHz resonance: a step in a quiet phase
/// asked for +30 % and the next one was rejected, every five steps or so (OR3: 4 496
/// rejections, all but 476 of them so). Growing by at most 10 % a step follows the swing
/// instead: OR3 404 308 -> 383 392 RHS evaluations, IR3 −3 %, BALL −1.5 %; healthy runs at
/// the cap and is unchanged. (β 0.08 instead removed the rejections too, but with as many
/// more accepted steps; 1.05 and 1.2 were each worse than 1.1.)
pub const MAX_GROW: f64 = 1.1;
/// The error is floored so that a tiny error does not ask for an unbounded step...
const ERR_FLOOR: f64 = 1e-10;
/// ...and the remembered error, so that one lucky step does not dominate the next.
pub const ERR_PREV_FLOOR: f64 = 1e-4;

/// The error estimate arrives as the mean square of the scaled errors (err²): the square root
/// that makes it the RMS norm is needed only by the logarithms of the PI controller, so the
/// common step, accepted with a small error, does not wait for it.
///
/// Whether a step with mean square error `err_sq` is accepted, i.e. √err_sq ≤ 1: the square
/// root is correctly rounded and monotone, and 1 + ε is the largest double whose root rounds
/// to 1 (√(1 + ε) = 1 + ε/2 − ε²/8, just below the midpoint between 1 and 1 + ε).
#[inline]
pub fn accepts(err_sq: f64) -> bool {
    err_sq <= 1.0 + f64::EPSILON
}

/// h_old / h_new after an accepted step with mean square error `err_sq`, the previous accepted
/// step's RMS error being `err_prev`.
#[inline]
pub fn accepted_factor(err_sq: f64, err_prev: f64) -> f64 {
    if err_sq <= SURE_GROWTH_ERR * SURE_GROWTH_ERR && err_prev >= ERR_PREV_FLOOR {
        return 1.0 / MAX_GROW;
    }
    pi_factor(err_sq.sqrt(), err_prev)
}

/// Below this error the PI factor is the growth bound whatever the previous error (≥ its
/// floor): α log₂ err − β log₂ err_prev ≤ α log₂ 0.03 + β log₂ 10⁴ = −0.33 < log₂(SAFETY /
/// MAX_GROW) = −0.29. That is every step at the step cap, so the logarithms are skipped there
/// and the next step need not wait for them. (The margin also covers the last ulp of the
/// squared threshold.)
const SURE_GROWTH_ERR: f64 = 0.03;

/// The PI controller's h_old / h_new.
#[inline]
fn pi_factor(err: f64, err_prev: f64) -> f64 {
    let log_fac = ALPHA * log2(err.max(ERR_FLOOR)) - BETA * log2(err_prev);
    (exp2(log_fac) * (1.0 / SAFETY)).clamp(1.0 / MAX_GROW, 1.0 / MAX_SHRINK)
}

/// h_old / h_new after a rejected step with a finite mean square error `err_sq` (> 1).
#[inline]
pub fn rejected_factor(err_sq: f64) -> f64 {
    (exp2(ALPHA * log2(err_sq.sqrt())) * (1.0 / SAFETY)).min(1.0 / MAX_SHRINK)
}

/// log₂ x for a positive, normal, finite x: exponent plus 2·atanh series of the mantissa
/// reduced to [√½, √2) (|z| ≤ 0.172, so five terms leave < 3e-9 of ln m).
#[inline]
fn log2(x: f64) -> f64 {
    let bits = x.to_bits();
    let mut e = ((bits >> 52) & 0x7ff) as i64 - 1023;
    let mut m = f64::from_bits((bits & ((1u64 << 52) - 1)) | (1023u64 << 52));
    if m > std::f64::consts::SQRT_2 {
        m *= 0.5;
        e += 1;
    }
    let z = (m - 1.0) / (m + 1.0);
    let z2 = z * z;
    let ln_m = 2.0 * z * (1.0 + z2 * (1.0 / 3.0 + z2 * (1.0 / 5.0 + z2 * (1.0 / 7.0 + z2 / 9.0))));
    e as f64 + ln_m * std::f64::consts::LOG2_E
}

/// 2^y for |y| < 1000: 2^round(y) built from its bits times a Taylor series of e^(f ln 2),
/// |f| ≤ ½ (eight terms leave < 1e-8).
#[inline]
fn exp2(y: f64) -> f64 {
    // Round to nearest by the 1.5·2^52 trick (f64::round is a libm call on baseline x86-64).
    const SHIFTER: f64 = 6_755_399_441_055_744.0;
    let n = (y + SHIFTER) - SHIFTER;
    let g = (y - n) * std::f64::consts::LN_2;
    let series = 1.0
        + g * (1.0
            + g * (1.0 / 2.0
                + g * (1.0 / 6.0
                    + g * (1.0 / 24.0 + g * (1.0 / 120.0 + g * (1.0 / 720.0 + g / 5040.0))))));
    let scale = f64::from_bits(((n as i64 + 1023) as u64) << 52);
    series * scale
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn log2_and_exp2_agree_with_libm() {
        for i in 0..20_000 {
            let x = 10f64.powf(-12.0 + i as f64 * 1e-3);
            assert!((log2(x) - x.log2()).abs() < 1e-8, "log2({x})");
            let y = -40.0 + i as f64 * 4e-3;
            assert!((exp2(y) / y.exp2() - 1.0).abs() < 1e-8, "exp2({y})");
        }
    }

    #[test]
    fn the_small_error_shortcut_gives_the_controllers_own_factor() {
        let threshold = SURE_GROWTH_ERR * SURE_GROWTH_ERR;
        // a grid up to the threshold, and the doubles just around it
        let grid = (0..=2_000).map(|i| 10f64.powf(-24.0 + i as f64 * 0.024).min(threshold));
        let edge = (0..64u64).map(|k| f64::from_bits(threshold.to_bits() - 32 + k));
        for err_sq in grid.chain(edge) {
            for j in 0..=40 {
                let err_prev = 10f64.powf(-4.0 + j as f64 * 0.1);
                assert_eq!(
                    accepted_factor(err_sq, err_prev),
                    pi_factor(err_sq.sqrt(), err_prev)
                );
            }
        }
    }

    #[test]
    fn a_step_is_accepted_exactly_when_its_rms_error_is_at_most_one() {
        let one = 1f64.to_bits();
        for x in (one - 1000..one + 1000).map(f64::from_bits) {
            assert_eq!(accepts(x), x.sqrt() <= 1.0, "{x:e}");
        }
        assert!(accepts(0.0) && !accepts(f64::NAN) && !accepts(f64::INFINITY));
    }

    #[test]
    fn factors_match_the_powf_controller() {
        for i in 0..1_000 {
            let err = 10f64.powf(-12.0 + i as f64 * 0.012);
            for err_prev in [1e-4f64, 0.03, 0.7, 1.0] {
                let exact = (err.max(ERR_FLOOR).powf(ALPHA) / err_prev.powf(BETA) / SAFETY)
                    .clamp(1.0 / MAX_GROW, 1.0 / MAX_SHRINK);
                assert!((accepted_factor(err * err, err_prev) / exact - 1.0).abs() < 1e-7);
            }
            let big = 1.0 + err * 1e6;
            let exact = (big.powf(ALPHA) / SAFETY).min(1.0 / MAX_SHRINK);
            assert!((rejected_factor(big * big) / exact - 1.0).abs() < 1e-7);
        }
    }
}
