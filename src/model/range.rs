//! The valid range of a parameter or input, written once in its row of the variable table: the
//! validation checks it, the error message and the documentation quote it, and
//! modelDescription.xml carries it as `min`/`max`.
//!
//! A range that depends on other parameters (clearance below the ball diameter, the ball count
//! that fits the pitch circle) is the widest bound that is always true plus the dependent
//! condition in words (`also`); the configuration checks that condition with its own message.

#![deny(missing_docs)]

use std::fmt;

/// One end of a range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Bound {
    /// No bound on this side (beyond finiteness, which every range requires).
    Unbounded,
    /// The value itself is allowed (≥ or ≤).
    Inclusive(f64),
    /// The value itself is not allowed (> or <).
    Exclusive(f64),
}

impl Bound {
    /// The value an FMI `min`/`max` attribute carries (FMI's bounds are inclusive, so an open
    /// end gives its limit: the widest bound that is true).
    pub fn limit(self) -> Option<f64> {
        match self {
            Bound::Unbounded => None,
            Bound::Inclusive(x) | Bound::Exclusive(x) => Some(x),
        }
    }
}

/// The valid values of one variable: finite, between `lo` and `hi`, and the condition `also`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    /// The lower end.
    pub lo: Bound,
    /// The upper end.
    pub hi: Bound,
    /// A further condition on other parameters, in words ("" if none).
    pub also: &'static str,
}

impl Range {
    /// Any finite value.
    pub const FINITE: Range = Range {
        lo: Bound::Unbounded,
        hi: Bound::Unbounded,
        also: "",
    };
    /// x > 0.
    pub const POSITIVE: Range = Range::above(0.0);
    /// x >= 0.
    pub const NON_NEGATIVE: Range = Range::at_least(0.0);

    /// x > lo.
    pub const fn above(lo: f64) -> Range {
        Range {
            lo: Bound::Exclusive(lo),
            hi: Bound::Unbounded,
            also: "",
        }
    }

    /// x >= lo.
    pub const fn at_least(lo: f64) -> Range {
        Range {
            lo: Bound::Inclusive(lo),
            hi: Bound::Unbounded,
            also: "",
        }
    }

    /// lo < x < hi.
    pub const fn open(lo: f64, hi: f64) -> Range {
        Range {
            lo: Bound::Exclusive(lo),
            hi: Bound::Exclusive(hi),
            also: "",
        }
    }

    /// lo <= x < hi.
    pub const fn closed_open(lo: f64, hi: f64) -> Range {
        Range {
            lo: Bound::Inclusive(lo),
            hi: Bound::Exclusive(hi),
            also: "",
        }
    }

    /// lo <= x <= hi.
    pub const fn closed(lo: f64, hi: f64) -> Range {
        Range {
            lo: Bound::Inclusive(lo),
            hi: Bound::Inclusive(hi),
            also: "",
        }
    }

    /// The same range with a condition on other parameters.
    pub const fn and(self, also: &'static str) -> Range {
        Range { also, ..self }
    }

    /// Is `x` finite and within the bounds? (`also` is checked where the other parameters are
    /// known.)
    pub fn contains(&self, x: f64) -> bool {
        let lo = match self.lo {
            Bound::Unbounded => true,
            Bound::Inclusive(l) => x >= l,
            Bound::Exclusive(l) => x > l,
        };
        let hi = match self.hi {
            Bound::Unbounded => true,
            Bound::Inclusive(h) => x <= h,
            Bound::Exclusive(h) => x < h,
        };
        x.is_finite() && lo && hi
    }

    /// The bounds alone, as messages and the documentation write them ("> 0", "(0.5, 1)").
    pub fn bounds_text(&self) -> String {
        let num = |x: f64| format!("{x:?}").trim_end_matches(".0").to_string();
        match (self.lo, self.hi) {
            (Bound::Unbounded, Bound::Unbounded) => "finite".to_string(),
            (Bound::Exclusive(l), Bound::Unbounded) => format!("> {}", num(l)),
            (Bound::Inclusive(l), Bound::Unbounded) => format!(">= {}", num(l)),
            (Bound::Unbounded, Bound::Exclusive(h)) => format!("< {}", num(h)),
            (Bound::Unbounded, Bound::Inclusive(h)) => format!("<= {}", num(h)),
            (lo, hi) => {
                let (open, l) = match lo {
                    Bound::Inclusive(l) => ('[', l),
                    Bound::Exclusive(l) => ('(', l),
                    Bound::Unbounded => unreachable!(),
                };
                let (close, h) = match hi {
                    Bound::Inclusive(h) => (']', h),
                    Bound::Exclusive(h) => (')', h),
                    Bound::Unbounded => unreachable!(),
                };
                format!("{open}{}, {}{close}", num(l), num(h))
            }
        }
    }
}

/// The whole range in words: the bounds, then the dependent condition.
impl fmt::Display for Range {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.bounds_text())?;
        if !self.also.is_empty() {
            write!(f, "; {}", self.also)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn open_ends_exclude_their_limit_and_closed_ends_include_it() {
        let r = Range::closed_open(0.0, 1.0);
        assert!(r.contains(0.0) && r.contains(0.5) && !r.contains(1.0));
        assert!(!Range::POSITIVE.contains(0.0) && Range::NON_NEGATIVE.contains(0.0));
    }

    #[test]
    fn no_range_contains_a_non_finite_value() {
        for r in [Range::FINITE, Range::POSITIVE, Range::open(0.0, 1.0)] {
            assert!(!r.contains(f64::NAN) && !r.contains(f64::INFINITY));
        }
        assert!(!Range::FINITE.contains(f64::NEG_INFINITY));
    }

    #[test]
    fn text_is_the_usual_notation() {
        assert_eq!(Range::POSITIVE.to_string(), "> 0");
        assert_eq!(Range::open(0.5, 1.0).to_string(), "(0.5, 1)");
        assert_eq!(Range::closed(1.0, 2.0).to_string(), "[1, 2]");
        assert_eq!(Range::at_least(1e-9).to_string(), ">= 1e-9");
        assert_eq!(
            Range::NON_NEGATIVE
                .and("< bearing.ball_diameter")
                .to_string(),
            ">= 0; < bearing.ball_diameter"
        );
    }

    #[test]
    fn fmi_limits_are_the_widest_true_bounds() {
        let r = Range::open(0.0, 0.5);
        assert_eq!((r.lo.limit(), r.hi.limit()), (Some(0.0), Some(0.5)));
        assert_eq!(Range::FINITE.lo.limit(), None);
    }
}
