//! Assumptions on symbols: real, integer, and an interval with open or closed
//! rational endpoints.
//!
//! Invariant: a symbol's [`Assumptions`] are part of its identity, so
//! `sym("a")` and `sym("a").assume(positive())` are two different symbols
//! (both print as `a`). An interval bound implies `real`, `integer` implies
//! `real`, and a stored interval is never empty.

use std::cmp::Ordering;

use symlab_poly::Rational;

use crate::error::AssumptionError;
use crate::expr::{Expr, Node};

/// One end of an interval: a rational value, included (`closed`) or not.
#[derive(Clone, PartialEq, Eq, Hash, Debug, PartialOrd, Ord)]
pub struct Bound {
    /// The endpoint.
    pub value: Rational,
    /// Whether the endpoint itself belongs to the interval.
    pub closed: bool,
}

/// What is known about a symbol's values.
#[derive(Clone, PartialEq, Eq, Hash, Debug, Default, PartialOrd, Ord)]
pub struct Assumptions {
    real: bool,
    integer: bool,
    lower: Option<Bound>,
    upper: Option<Bound>,
}

impl Assumptions {
    /// True if the symbol is known to be real.
    pub fn is_real(&self) -> bool {
        self.real
    }

    /// True if the symbol is known to be an integer.
    pub fn is_integer(&self) -> bool {
        self.integer
    }

    /// The lower bound of the symbol's interval, if any.
    pub fn lower(&self) -> Option<&Bound> {
        self.lower.as_ref()
    }

    /// The upper bound of the symbol's interval, if any.
    pub fn upper(&self) -> Option<&Bound> {
        self.upper.as_ref()
    }

    /// These assumptions together with `assumption`, or `None` if that leaves
    /// no possible value.
    pub(crate) fn with(&self, assumption: &Assumption) -> Option<Assumptions> {
        let mut result = self.clone();
        let (lower, upper) = match assumption {
            Assumption::Real => (None, None),
            Assumption::Integer => {
                result.integer = true;
                (None, None)
            }
            Assumption::Interval { lower, upper } => (lower.clone(), upper.clone()),
        };
        result.real = true;
        if let Some(lower) = lower {
            result.lower = Some(match result.lower.take() {
                Some(old) => tighter_lower(old, lower),
                None => lower,
            });
        }
        if let Some(upper) = upper {
            result.upper = Some(match result.upper.take() {
                Some(old) => tighter_upper(old, upper),
                None => upper,
            });
        }
        if let (Some(lower), Some(upper)) = (&result.lower, &result.upper) {
            match lower.value.cmp(&upper.value) {
                Ordering::Greater => return None,
                Ordering::Equal if !(lower.closed && upper.closed) => return None,
                _ => {}
            }
        }
        Some(result)
    }
}

fn tighter_lower(first: Bound, second: Bound) -> Bound {
    match first.value.cmp(&second.value) {
        Ordering::Greater => first,
        Ordering::Less => second,
        Ordering::Equal => Bound {
            closed: first.closed && second.closed,
            value: first.value,
        },
    }
}

fn tighter_upper(first: Bound, second: Bound) -> Bound {
    match first.value.cmp(&second.value) {
        Ordering::Less => first,
        Ordering::Greater => second,
        Ordering::Equal => Bound {
            closed: first.closed && second.closed,
            value: first.value,
        },
    }
}

/// One fact to attach to a symbol with [`Expr::assume`].
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub enum Assumption {
    /// The symbol is real.
    Real,
    /// The symbol is an integer (and so real).
    Integer,
    /// The symbol lies between the bounds (a missing bound is unbounded).
    Interval {
        /// The lower end, or `None` for −∞.
        lower: Option<Bound>,
        /// The upper end, or `None` for +∞.
        upper: Option<Bound>,
    },
}

/// The symbol is real.
pub fn real() -> Assumption {
    Assumption::Real
}

/// The symbol is an integer.
pub fn integer() -> Assumption {
    Assumption::Integer
}

/// The symbol is real and strictly positive: the interval (0, ∞).
pub fn positive() -> Assumption {
    interval(Some(bound(Rational::zero(), false)), None)
}

/// The symbol is real and at least zero: the interval [0, ∞).
pub fn nonnegative() -> Assumption {
    interval(Some(bound(Rational::zero(), true)), None)
}

/// The symbol is real and strictly negative: the interval (−∞, 0).
pub fn negative() -> Assumption {
    interval(None, Some(bound(Rational::zero(), false)))
}

/// The symbol lies in the open interval (lower, upper).
pub fn in_open(lower: impl Into<Rational>, upper: impl Into<Rational>) -> Assumption {
    interval(
        Some(bound(lower.into(), false)),
        Some(bound(upper.into(), false)),
    )
}

/// The symbol lies in the closed interval [lower, upper].
pub fn in_closed(lower: impl Into<Rational>, upper: impl Into<Rational>) -> Assumption {
    interval(
        Some(bound(lower.into(), true)),
        Some(bound(upper.into(), true)),
    )
}

fn bound(value: Rational, closed: bool) -> Bound {
    Bound { value, closed }
}

fn interval(lower: Option<Bound>, upper: Option<Bound>) -> Assumption {
    Assumption::Interval { lower, upper }
}

/// A symbol named `name` with no assumptions (it may be complex).
pub fn sym(name: &str) -> Expr {
    Expr::raw_symbol(name, Assumptions::default())
}

impl Expr {
    /// The same-named symbol with `assumption` added to its assumptions.
    ///
    /// Returns an error if `self` is not a symbol or if the assumptions would
    /// contradict each other (e.g. `positive()` and then `in_open(-2, -1)`).
    pub fn try_assume(self, assumption: Assumption) -> Result<Expr, AssumptionError> {
        match self.node() {
            Node::Symbol(symbol) => symbol
                .assumptions()
                .with(&assumption)
                .map(|assumptions| match symbol.constant() {
                    // A constant stays the constant: `pi().assume(positive())` is π.
                    Some(constant) => Expr::raw_constant(constant, assumptions),
                    None => Expr::raw_symbol(symbol.name(), assumptions),
                })
                .ok_or_else(|| AssumptionError::Contradictory {
                    name: symbol.name().to_string(),
                }),
            _ => Err(AssumptionError::NotASymbol {
                expression: crate::print::print_input(self),
            }),
        }
    }

    /// The same-named symbol with `assumption` added, as in
    /// `sym("alpha").assume(in_open(0, 1))`.
    ///
    /// This is the convenient form of [`Expr::try_assume`] for literal code:
    /// if `self` is not a symbol, or the assumption contradicts the existing
    /// ones, `self` is returned unchanged. Use `try_assume` to detect that.
    pub fn assume(self, assumption: Assumption) -> Expr {
        self.try_assume(assumption).unwrap_or(self)
    }
}
