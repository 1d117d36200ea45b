//! Sign questions answered from the symbols' assumptions by interval
//! arithmetic.
//!
//! Invariant: the answers are sound. [`sign_of`] says `Positive` only when the
//! expression is positive for every value of its symbols allowed by their
//! assumptions; when it cannot tell, it says `Unknown`. Interval endpoints are
//! `f64`s rounded outward whenever an operation is inexact (detected exactly
//! with the two-sum and fused-multiply-add error terms, as in Rump's
//! interval arithmetic), so exact endpoints such as 0 stay exact and rounding
//! never turns a "maybe zero" into "positive".

use crate::expr::{Expr, FunctionKind, Node};
use crate::number::Number;
use symlab_poly::Rational;

/// What is known about the sign of an expression.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum SignOutcome {
    /// Greater than zero for all allowed values.
    Positive,
    /// Less than zero for all allowed values.
    Negative,
    /// Exactly zero.
    Zero,
    /// Greater than or equal to zero.
    Nonnegative,
    /// Less than or equal to zero.
    Nonpositive,
    /// Not known (the expression may also be non-real).
    Unknown,
}

impl std::fmt::Display for SignOutcome {
    /// The outcome in words, for prose: "positive", "not known from the assumptions", ...
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        formatter.write_str(match self {
            SignOutcome::Positive => "positive",
            SignOutcome::Negative => "negative",
            SignOutcome::Zero => "zero",
            SignOutcome::Nonnegative => "nonnegative",
            SignOutcome::Nonpositive => "nonpositive",
            SignOutcome::Unknown => "not known from the assumptions",
        })
    }
}

/// The sign of `value` as far as the assumptions on its symbols determine it.
///
/// ```
/// use symlab_cas::{in_open, sign_of, sym, SignOutcome};
/// let alpha = sym("alpha").assume(in_open(0, 1));
/// assert_eq!(sign_of(8 - 4 * alpha.pow(2)), SignOutcome::Positive);
/// assert_eq!(sign_of(alpha - 1), SignOutcome::Negative);
/// assert_eq!(sign_of(sym("x")), SignOutcome::Unknown);
/// assert_eq!(sign_of(alpha).to_string(), "positive");
/// ```
pub fn sign_of(value: Expr) -> SignOutcome {
    match interval_of(value) {
        None => SignOutcome::Unknown,
        Some(range) => range.sign(),
    }
}

/// True if `value` is known to be real.
pub fn is_real(value: Expr) -> bool {
    interval_of(value).is_some()
}

/// A real interval with open or closed ends; infinite ends are open.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Interval {
    lower: f64,
    lower_closed: bool,
    upper: f64,
    upper_closed: bool,
}

impl Interval {
    fn point(value: f64) -> Interval {
        Interval {
            lower: value,
            lower_closed: true,
            upper: value,
            upper_closed: true,
        }
    }

    fn new(lower: f64, lower_closed: bool, upper: f64, upper_closed: bool) -> Interval {
        Interval {
            lower,
            lower_closed: lower_closed && lower.is_finite(),
            upper,
            upper_closed: upper_closed && upper.is_finite(),
        }
    }

    fn everything() -> Interval {
        Interval::new(f64::NEG_INFINITY, false, f64::INFINITY, false)
    }

    fn sign(self) -> SignOutcome {
        let above_zero = self.lower > 0.0 || (self.lower == 0.0 && !self.lower_closed);
        let below_zero = self.upper < 0.0 || (self.upper == 0.0 && !self.upper_closed);
        if above_zero {
            SignOutcome::Positive
        } else if below_zero {
            SignOutcome::Negative
        } else if self.lower == 0.0 && self.upper == 0.0 {
            SignOutcome::Zero
        } else if self.lower >= 0.0 {
            SignOutcome::Nonnegative
        } else if self.upper <= 0.0 {
            SignOutcome::Nonpositive
        } else {
            SignOutcome::Unknown
        }
    }

    fn contains_zero(self) -> bool {
        !matches!(self.sign(), SignOutcome::Positive | SignOutcome::Negative)
    }

    fn add(self, other: Interval) -> Interval {
        let (lower, lower_exact) = sum_rounded(self.lower, other.lower);
        let (upper, upper_exact) = sum_rounded(self.upper, other.upper);
        Interval::new(
            if lower_exact {
                lower
            } else {
                lower.next_down()
            },
            self.lower_closed && other.lower_closed,
            if upper_exact { upper } else { upper.next_up() },
            self.upper_closed && other.upper_closed,
        )
    }

    fn mul(self, other: Interval) -> Interval {
        let ends_a = [
            (self.lower, self.lower_closed),
            (self.upper, self.upper_closed),
        ];
        let ends_b = [
            (other.lower, other.lower_closed),
            (other.upper, other.upper_closed),
        ];
        let mut lowest: Option<(f64, bool)> = None;
        let mut highest: Option<(f64, bool)> = None;
        for (a, a_closed) in ends_a {
            for (b, b_closed) in ends_b {
                // 0 · ∞ is taken as 0, the limit along the finite factor.
                let (product, error) = if a == 0.0 || b == 0.0 {
                    (0.0, 0.0)
                } else {
                    product_with_error(a, b)
                };
                let zero_attained = (a == 0.0 && a_closed) || (b == 0.0 && b_closed);
                let attained = (a_closed && b_closed) || zero_attained;
                let low = if error < 0.0 {
                    product.next_down()
                } else {
                    product
                };
                let high = if error > 0.0 {
                    product.next_up()
                } else {
                    product
                };
                let low_closed = attained || error != 0.0;
                let high_closed = attained || error != 0.0;
                lowest = Some(match lowest {
                    Some((value, closed)) if value < low => (value, closed),
                    Some((value, closed)) if value == low => (value, closed || low_closed),
                    _ => (low, low_closed),
                });
                highest = Some(match highest {
                    Some((value, closed)) if value > high => (value, closed),
                    Some((value, closed)) if value == high => (value, closed || high_closed),
                    _ => (high, high_closed),
                });
            }
        }
        let (lower, lower_closed) = lowest.unwrap_or((f64::NEG_INFINITY, false));
        let (upper, upper_closed) = highest.unwrap_or((f64::INFINITY, false));
        Interval::new(lower, lower_closed, upper, upper_closed)
    }

    /// The interval of `x^power` for an integer power.
    fn powi(self, power: i64) -> Interval {
        if power == 0 {
            return Interval::point(1.0);
        }
        if power < 0 {
            return self.powi(-power).reciprocal();
        }
        let mut result = self;
        if power % 2 == 0 {
            // An even power of x is the same power of |x|, which is monotone.
            result = self.abs();
        }
        let monotone = result;
        let mut lower = (monotone.lower, monotone.lower_closed);
        let mut upper = (monotone.upper, monotone.upper_closed);
        let (mut low_value, mut high_value) = (Interval::point(lower.0), Interval::point(upper.0));
        for _ in 1..power.min(64) {
            low_value = low_value.mul(Interval::point(lower.0));
            high_value = high_value.mul(Interval::point(upper.0));
        }
        if power > 64 {
            // Very high powers are only bounded by sign.
            return match monotone.sign() {
                SignOutcome::Positive => Interval::new(0.0, false, f64::INFINITY, false),
                SignOutcome::Nonnegative | SignOutcome::Zero => {
                    Interval::new(0.0, true, f64::INFINITY, false)
                }
                _ => Interval::everything(),
            };
        }
        lower.0 = low_value.lower;
        upper.0 = high_value.upper;
        Interval::new(
            lower.0,
            lower.1 && low_value.lower_closed,
            upper.0,
            upper.1 && high_value.upper_closed,
        )
    }

    fn abs(self) -> Interval {
        if self.lower >= 0.0 {
            self
        } else if self.upper <= 0.0 {
            Interval::new(
                -self.upper,
                self.upper_closed,
                -self.lower,
                self.lower_closed,
            )
        } else {
            let (upper, upper_closed) = if -self.lower > self.upper {
                (-self.lower, self.lower_closed)
            } else {
                (self.upper, self.upper_closed)
            };
            Interval::new(0.0, true, upper, upper_closed)
        }
    }

    fn reciprocal(self) -> Interval {
        if self.contains_zero() {
            return Interval::everything();
        }
        let invert = |value: f64| {
            if value.is_infinite() {
                0.0
            } else {
                1.0 / value
            }
        };
        let lower = invert(self.upper);
        let upper = invert(self.lower);
        // Division is correctly rounded, so one ulp outward is always enough.
        Interval::new(
            if lower == 0.0 { 0.0 } else { lower.next_down() },
            self.upper_closed || lower != 0.0,
            if upper == 0.0 { 0.0 } else { upper.next_up() },
            self.lower_closed || upper != 0.0,
        )
    }

    /// `x^power` for a non-negative `x` and a non-integer real power.
    fn powf(self, power: f64) -> Option<Interval> {
        if self.lower < 0.0 {
            return None;
        }
        // `powf` is not correctly rounded; four ulps outward covers its error.
        let down = |value: f64| {
            if value == 0.0 || value.is_infinite() {
                value
            } else {
                value
                    .next_down()
                    .next_down()
                    .next_down()
                    .next_down()
                    .max(0.0)
            }
        };
        let up = |value: f64| {
            if value == 0.0 || value.is_infinite() {
                value
            } else {
                value.next_up().next_up().next_up().next_up()
            }
        };
        let at = |value: f64| {
            if value == 0.0 {
                if power > 0.0 { 0.0 } else { f64::INFINITY }
            } else {
                value.powf(power)
            }
        };
        let (a, b) = (at(self.lower), at(self.upper));
        Some(if power > 0.0 {
            Interval::new(down(a), self.lower_closed, up(b), self.upper_closed)
        } else {
            Interval::new(down(b), self.upper_closed, up(a), self.lower_closed)
        })
    }

    /// The image under a monotone increasing function evaluated with an error
    /// of at most a few ulps.
    ///
    /// `exact` is one input whose image is known exactly (1 for `ln`, 0 for
    /// `exp`), so an endpoint there is not widened.
    fn monotone(self, function: fn(f64) -> f64, floor: f64, exact: (f64, f64)) -> Interval {
        let down = |value: f64| {
            value
                .next_down()
                .next_down()
                .next_down()
                .next_down()
                .max(floor)
        };
        let up = |value: f64| value.next_up().next_up().next_up().next_up();
        let image = |value: f64, widen: &dyn Fn(f64) -> f64| {
            if value == exact.0 {
                exact.1
            } else {
                let result = function(value);
                if result.is_finite() {
                    widen(result)
                } else {
                    result
                }
            }
        };
        let lower = image(self.lower, &down);
        let upper = image(self.upper, &up);
        Interval::new(
            lower,
            self.lower_closed && lower > floor,
            upper,
            self.upper_closed,
        )
    }
}

/// `a + b` rounded to nearest, and whether that is exact (Knuth's two-sum).
fn sum_rounded(a: f64, b: f64) -> (f64, bool) {
    let sum = a + b;
    if !sum.is_finite() {
        return (sum, true);
    }
    let b_virtual = sum - a;
    let a_virtual = sum - b_virtual;
    let error = (a - a_virtual) + (b - b_virtual);
    (sum, error == 0.0)
}

/// `a · b` rounded to nearest and the sign of the rounding error
/// (`exact − rounded`), from a fused multiply-add.
fn product_with_error(a: f64, b: f64) -> (f64, f64) {
    let product = a * b;
    if !product.is_finite() {
        return (product, 0.0);
    }
    (product, a.mul_add(b, -product))
}

/// The interval containing the exact rational `value`.
fn rational_interval(value: &Rational) -> Interval {
    let approximate = value.to_f64();
    if Rational::from_f64_exact(approximate).as_ref() == Some(value) {
        Interval::point(approximate)
    } else {
        Interval::new(approximate.next_down(), true, approximate.next_up(), true)
    }
}

fn number_interval(number: &Number) -> Interval {
    match number {
        Number::Exact(value) => rational_interval(value),
        Number::Float(value) => Interval::point(value.value()),
    }
}

/// The interval of values of `value`, or `None` if it may be non-real.
fn interval_of(value: Expr) -> Option<Interval> {
    match value.node() {
        Node::Number(number) => Some(number_interval(number)),
        Node::Symbol(symbol) => {
            let assumptions = symbol.assumptions();
            if !assumptions.is_real() {
                return None;
            }
            let (lower, lower_closed) = match assumptions.lower() {
                Some(bound) => {
                    let range = rational_interval(&bound.value);
                    let exact = range.lower == range.upper;
                    (range.lower, bound.closed || !exact)
                }
                None => (f64::NEG_INFINITY, false),
            };
            let (upper, upper_closed) = match assumptions.upper() {
                Some(bound) => {
                    let range = rational_interval(&bound.value);
                    let exact = range.lower == range.upper;
                    (range.upper, bound.closed || !exact)
                }
                None => (f64::INFINITY, false),
            };
            Some(Interval::new(lower, lower_closed, upper, upper_closed))
        }
        Node::Applied(_) => None,
        Node::Add(seq) => {
            let mut total = number_interval(&seq.number);
            for pair in seq.pairs.iter() {
                let coefficient = interval_of(pair.coefficient)?;
                total = total.add(coefficient.mul(interval_of(pair.rest)?));
            }
            Some(total)
        }
        Node::Mul(seq) => {
            let mut total = number_interval(&seq.number);
            for pair in seq.pairs.iter() {
                total = total.mul(power_interval(pair.rest, pair.coefficient)?);
            }
            Some(total)
        }
        Node::Pow(base, exponent) => power_interval(*base, *exponent),
        Node::Function(kind, args) => function_interval(*kind, args),
    }
}

fn power_interval(base: Expr, exponent: Expr) -> Option<Interval> {
    let base_range = interval_of(base);
    if let Some(power) = exponent.as_i64() {
        return Some(base_range?.powi(power));
    }
    let base_range = base_range?;
    if let Some(number) = exponent.as_number() {
        return base_range.powf(number.to_f64());
    }
    // A positive base to a real power is positive.
    interval_of(exponent)?;
    matches!(base_range.sign(), SignOutcome::Positive)
        .then(|| Interval::new(0.0, false, f64::INFINITY, false))
}

fn function_interval(kind: FunctionKind, args: &[Expr]) -> Option<Interval> {
    let unit = Interval::new(-1.0, true, 1.0, true);
    match kind {
        FunctionKind::Abs => Some(match interval_of(args[0]) {
            Some(range) => range.abs(),
            None => Interval::new(0.0, true, f64::INFINITY, false),
        }),
        FunctionKind::Sin | FunctionKind::Cos => interval_of(args[0]).map(|_| unit),
        FunctionKind::Tan => interval_of(args[0]).map(|_| Interval::everything()),
        FunctionKind::Atan => {
            let floor = -std::f64::consts::FRAC_PI_2.next_up();
            interval_of(args[0]).map(|range| range.monotone(f64::atan, floor, (0.0, 0.0)))
        }
        FunctionKind::Exp => {
            interval_of(args[0]).map(|range| range.monotone(f64::exp, 0.0, (0.0, 1.0)))
        }
        // sinh is increasing with sinh(0) = 0; cosh is increasing in |u| with cosh(0) = 1.
        FunctionKind::Sinh => interval_of(args[0])
            .map(|range| range.monotone(f64::sinh, f64::NEG_INFINITY, (0.0, 0.0))),
        FunctionKind::Cosh => {
            interval_of(args[0]).map(|range| range.abs().monotone(f64::cosh, 0.0, (0.0, 1.0)))
        }
        FunctionKind::Log => {
            let range = interval_of(args[0])?;
            matches!(range.sign(), SignOutcome::Positive)
                .then(|| range.monotone(f64::ln, f64::NEG_INFINITY, (1.0, 0.0)))
        }
        FunctionKind::Sign => interval_of(args[0]).map(|range| match range.sign() {
            SignOutcome::Positive => Interval::point(1.0),
            SignOutcome::Negative => Interval::point(-1.0),
            SignOutcome::Zero => Interval::point(0.0),
            SignOutcome::Nonnegative => Interval::new(0.0, true, 1.0, true),
            SignOutcome::Nonpositive => Interval::new(-1.0, true, 0.0, true),
            SignOutcome::Unknown => unit,
        }),
        FunctionKind::Heaviside => {
            interval_of(args[0]).map(|_| Interval::new(0.0, true, 1.0, true))
        }
        FunctionKind::Dirac => {
            interval_of(args[0]).map(|_| Interval::new(0.0, true, f64::INFINITY, false))
        }
        FunctionKind::Atan2 => {
            interval_of(args[0])?;
            interval_of(args[1])?;
            let pi = std::f64::consts::PI;
            Some(Interval::new(-pi.next_up(), true, pi.next_up(), true))
        }
    }
}
