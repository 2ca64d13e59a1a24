//! The valid range of a parameter or input, written once in its row of the variable table: the
//! validation checks it, the error message and the documentation quote it, and
//! modelDescription.xml carries it as `min`/`max`.
//!
//! A range that depends on other parameters (clearance below the ball diameter, the ball count
//! that fits the pitch circle) is the widest bound that is always true plus the dependent
//! condition as data ([`Relation`]): the configuration checks it, and the table's text, the
//! documentation and the error message all write it from that one place. A limit that is no
//! single variable's (the Hertz and speed limits of `validity`) is named in words ([`Also::Limit`]).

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
    /// A further condition on other variables.
    pub also: Also,
}

/// What a range asks beyond its bounds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Also {
    /// The bounds are all.
    Nothing,
    /// A condition on other parameters, checked by the configuration from this data.
    Relation(Relation),
    /// A limit that is not one variable's (the Hertz deflection, the speed factor), in words;
    /// checked where the limit is computed.
    Limit(&'static str),
}

/// How two sides compare.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Cmp {
    /// `<`.
    Less,
    /// `<=`.
    AtMost,
    /// `>`.
    Greater,
}

impl Cmp {
    /// Whether `left cmp right` (false when either is NaN).
    pub fn holds(self, left: f64, right: f64) -> bool {
        match self {
            Cmp::Less => left < right,
            Cmp::AtMost => left <= right,
            Cmp::Greater => left > right,
        }
    }

    /// How the texts write it.
    pub fn symbol(self) -> &'static str {
        match self {
            Cmp::Less => "<",
            Cmp::AtMost => "<=",
            Cmp::Greater => ">",
        }
    }
}

/// A constant factor of a relation, with the way the text writes it ("" for 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Factor {
    /// What the other side is multiplied by (or divided into, for a `per` comparison).
    pub value: f64,
    /// How the text writes it.
    pub text: &'static str,
}

impl Factor {
    /// 1, written as nothing.
    pub const ONE: Factor = Factor {
        value: 1.0,
        text: "",
    };
    /// π, written `pi`.
    pub const PI: Factor = Factor {
        value: std::f64::consts::PI,
        text: "pi",
    };
    /// 2π, written `2*pi`.
    pub const TWO_PI: Factor = Factor {
        value: std::f64::consts::TAU,
        text: "2*pi",
    };
}

/// `x [* times] cmp factor * other`, or `x [* times] cmp factor / other` when `per`; `x` is the
/// row's variable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Compare {
    /// The variable `x` is multiplied by on the left, if any.
    pub times: Option<&'static str>,
    /// How the sides compare.
    pub cmp: Cmp,
    /// The constant on the right.
    pub factor: Factor,
    /// The variable on the right.
    pub other: &'static str,
    /// The right side is `factor / other` instead of `factor * other`.
    pub per: bool,
}

impl Compare {
    fn text(&self, name: &str) -> String {
        let left = self
            .times
            .map_or(String::new(), |t| format!("{name} * {t} "));
        let right = match (self.per, self.factor.text) {
            (true, f) => format!("{f}/{}", self.other),
            (false, "") => self.other.to_string(),
            (false, f) => format!("{f} * {}", self.other),
        };
        format!("{left}{} {right}", self.cmp.symbol())
    }

    /// The two sides' values.
    fn sides(&self, x: f64, value: impl Fn(&str) -> f64) -> (f64, f64) {
        let left = self.times.map_or(x, |t| x * value(t));
        let right = if self.per {
            self.factor.value / value(self.other)
        } else {
            self.factor.value * value(self.other)
        };
        (left, right)
    }
}

/// The shape of a condition on other parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Rule {
    /// A comparison of `x` (or a product with it) with another variable.
    Compare(Compare),
    /// `x` may differ from `value` only when `other > above`.
    Unless {
        /// The value `x` must keep otherwise.
        value: f64,
        /// The variable that allows another value.
        other: &'static str,
        /// What `other` must exceed.
        above: f64,
    },
}

/// A condition on other parameters, and why it is there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Relation {
    /// The condition.
    pub rule: Rule,
    /// Why, for the error message.
    pub because: Option<&'static str>,
}

impl Relation {
    const fn compare(
        times: Option<&'static str>,
        cmp: Cmp,
        factor: Factor,
        other: &'static str,
        per: bool,
    ) -> Relation {
        let compare = Compare {
            times,
            cmp,
            factor,
            other,
            per,
        };
        Relation {
            rule: Rule::Compare(compare),
            because: None,
        }
    }

    /// x < other.
    pub const fn less_than(other: &'static str) -> Relation {
        Relation::compare(None, Cmp::Less, Factor::ONE, other, false)
    }

    /// x <= other.
    pub const fn at_most(other: &'static str) -> Relation {
        Relation::compare(None, Cmp::AtMost, Factor::ONE, other, false)
    }

    /// x > other.
    pub const fn greater_than(other: &'static str) -> Relation {
        Relation::compare(None, Cmp::Greater, Factor::ONE, other, false)
    }

    /// x < factor / other.
    pub const fn less_than_per(factor: Factor, other: &'static str) -> Relation {
        Relation::compare(None, Cmp::Less, factor, other, true)
    }

    /// x * times < factor * other.
    pub const fn product_less_than(
        times: &'static str,
        factor: Factor,
        other: &'static str,
    ) -> Relation {
        Relation::compare(Some(times), Cmp::Less, factor, other, false)
    }

    /// x != value only when other > above.
    pub const fn unless(value: f64, other: &'static str, above: f64) -> Relation {
        Relation {
            rule: Rule::Unless {
                value,
                other,
                above,
            },
            because: None,
        }
    }

    /// The same relation, with the reason for it.
    pub const fn because(self, why: &'static str) -> Relation {
        Relation {
            because: Some(why),
            ..self
        }
    }

    /// The other variables it reads, in the order its text names them.
    pub fn others(&self) -> Vec<&'static str> {
        match self.rule {
            Rule::Compare(c) => c.times.into_iter().chain([c.other]).collect(),
            Rule::Unless { other, .. } => vec![other],
        }
    }

    /// The relation in words, for the variable `name`: `< bearing.ball_diameter`,
    /// `bearing.n_balls * bearing.ball_diameter < pi * bearing.pitch_diameter`.
    pub fn text(&self, name: &str) -> String {
        match self.rule {
            Rule::Compare(c) => c.text(name),
            Rule::Unless {
                value,
                other,
                above,
            } => {
                format!("!= {} requires {other} > {}", short(value), short(above))
            }
        }
    }

    /// Whether the relation holds for `x`, `value` giving the other variables' values; if not,
    /// what would be valid, with the value of the other side (`< bearing.ball_diameter =
    /// 0.00712`).
    pub fn check(&self, name: &str, x: f64, value: impl Fn(&str) -> f64) -> Result<(), String> {
        match self.rule {
            Rule::Compare(c) => {
                let (left, right) = c.sides(x, value);
                if c.cmp.holds(left, right) {
                    Ok(())
                } else {
                    Err(format!("{} = {}", self.text(name), short(right)))
                }
            }
            Rule::Unless {
                value: allowed,
                other,
                above,
            } => {
                if x == allowed || value(other) > above {
                    Ok(())
                } else {
                    Err(self.text(name))
                }
            }
        }
    }
}

/// A number as the range texts write it: short, no trailing ".0".
fn short(x: f64) -> String {
    format!("{x:?}").trim_end_matches(".0").to_string()
}

impl Range {
    /// Any finite value.
    pub const FINITE: Range = Range {
        lo: Bound::Unbounded,
        hi: Bound::Unbounded,
        also: Also::Nothing,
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
            also: Also::Nothing,
        }
    }

    /// x >= lo.
    pub const fn at_least(lo: f64) -> Range {
        Range {
            lo: Bound::Inclusive(lo),
            hi: Bound::Unbounded,
            also: Also::Nothing,
        }
    }

    /// lo < x < hi.
    pub const fn open(lo: f64, hi: f64) -> Range {
        Range {
            lo: Bound::Exclusive(lo),
            hi: Bound::Exclusive(hi),
            also: Also::Nothing,
        }
    }

    /// lo <= x < hi.
    pub const fn closed_open(lo: f64, hi: f64) -> Range {
        Range {
            lo: Bound::Inclusive(lo),
            hi: Bound::Exclusive(hi),
            also: Also::Nothing,
        }
    }

    /// lo <= x <= hi.
    pub const fn closed(lo: f64, hi: f64) -> Range {
        Range {
            lo: Bound::Inclusive(lo),
            hi: Bound::Inclusive(hi),
            also: Also::Nothing,
        }
    }

    /// The same range with a condition on other parameters.
    pub const fn and(self, relation: Relation) -> Range {
        Range {
            also: Also::Relation(relation),
            ..self
        }
    }

    /// The same range with a limit that is not one variable's, in words.
    pub const fn and_limit(self, text: &'static str) -> Range {
        Range {
            also: Also::Limit(text),
            ..self
        }
    }

    /// The condition on other parameters, if there is one.
    pub fn relation(&self) -> Option<&Relation> {
        match &self.also {
            Also::Relation(r) => Some(r),
            _ => None,
        }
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
        let num = short;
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

impl Range {
    /// The whole range of the variable `name` in words: the bounds, then the dependent
    /// condition (`>= 0; < bearing.ball_diameter`).
    pub fn text(&self, name: &str) -> String {
        let bounds = self.bounds_text();
        match &self.also {
            Also::Nothing => bounds,
            Also::Relation(r) => format!("{bounds}; {}", r.text(name)),
            Also::Limit(text) => format!("{bounds}; {text}"),
        }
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
        assert_eq!(Range::POSITIVE.text("x"), "> 0");
        assert_eq!(Range::open(0.5, 1.0).text("x"), "(0.5, 1)");
        assert_eq!(Range::closed(1.0, 2.0).text("x"), "[1, 2]");
        assert_eq!(Range::at_least(1e-9).text("x"), ">= 1e-9");
        assert_eq!(
            Range::NON_NEGATIVE
                .and(Relation::less_than("bearing.ball_diameter"))
                .text("x"),
            ">= 0; < bearing.ball_diameter"
        );
        assert_eq!(
            Range::at_least(3.0)
                .and(Relation::product_less_than("d", Factor::PI, "p"))
                .text("n"),
            ">= 3; n * d < pi * p"
        );
        assert_eq!(
            Relation::less_than_per(Factor::TWO_PI, "n").text("x"),
            "< 2*pi/n"
        );
        assert_eq!(
            Relation::unless(1.5, "k", 0.0).text("x"),
            "!= 1.5 requires k > 0"
        );
    }

    #[test]
    fn a_relation_that_fails_says_what_its_other_side_is() {
        let values = |name: &str| if name == "n" { 12.0 } else { 0.5 };
        let per = Relation::less_than_per(Factor::TWO_PI, "n");
        assert_eq!(per.check("x", 0.1, values), Ok(()));
        assert_eq!(
            per.check("x", 1.0, values),
            Err(format!("< 2*pi/n = {:?}", std::f64::consts::TAU / 12.0))
        );
        assert_eq!(
            Relation::at_most("n").check("x", 13.0, values),
            Err("<= n = 12".to_string())
        );
        let unless = Relation::unless(1.5, "k", 0.0);
        assert_eq!(unless.check("x", 1.5, values), Ok(()));
        assert_eq!(unless.check("x", 1.2, values), Ok(()));
        assert_eq!(
            unless.check("x", 1.2, |_| 0.0),
            Err("!= 1.5 requires k > 0".to_string())
        );
    }

    #[test]
    fn fmi_limits_are_the_widest_true_bounds() {
        let r = Range::open(0.0, 0.5);
        assert_eq!((r.lo.limit(), r.hi.limit()), (Some(0.0), Some(0.5)));
        assert_eq!(Range::FINITE.lo.limit(), None);
    }
}
