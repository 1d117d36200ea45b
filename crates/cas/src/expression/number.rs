//! Numeric leaves of expressions: exact rationals and IEEE floats, kept apart; and exact
//! factorials and binomials of any size for the formulas that need them.
//!
//! Invariant: a [`Float`] is finite (never NaN or infinite) and never negative
//! zero, so floats can be hashed and ordered by their bit pattern, two equal
//! floats are the same expression, and every float prints in a form that
//! reads back exactly. Arithmetic between an exact number and a float gives a float
//! ("any float makes the numeric coefficient float"); arithmetic between two
//! exact numbers stays exact.

use std::cmp::Ordering;
use std::fmt;
use std::hash::{Hash, Hasher};

use symlab_poly::Rational;

use crate::error::MathError;

/// A finite floating-point number.
///
/// Negative zero is stored as positive zero, so that `Float` equality, hashing
/// and ordering can all be defined on the bit pattern.
#[derive(Clone, Copy, Debug)]
pub struct Float(f64);

impl Float {
    /// Wraps `value`, or returns `None` if it is NaN or infinite.
    pub fn new(value: f64) -> Option<Float> {
        if !value.is_finite() {
            None
        } else if value == 0.0 {
            Some(Float(0.0))
        } else {
            Some(Float(value))
        }
    }

    /// The wrapped `f64`.
    pub fn value(self) -> f64 {
        self.0
    }
}

impl PartialEq for Float {
    fn eq(&self, other: &Float) -> bool {
        self.0.to_bits() == other.0.to_bits()
    }
}

impl Eq for Float {}

impl Hash for Float {
    fn hash<H: Hasher>(&self, state: &mut H) {
        self.0.to_bits().hash(state);
    }
}

impl Ord for Float {
    fn cmp(&self, other: &Float) -> Ordering {
        self.0.total_cmp(&other.0)
    }
}

impl PartialOrd for Float {
    fn partial_cmp(&self, other: &Float) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// A number inside an expression: exact (arbitrary-size rational) or float.
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub enum Number {
    /// An exact rational number such as `3`, `-1/2`.
    Exact(Rational),
    /// A floating-point number, such as one written `0.5` by a user.
    Float(Float),
}

impl Number {
    /// The exact number zero.
    pub fn zero() -> Number {
        Number::Exact(Rational::zero())
    }

    /// The exact number one.
    pub fn one() -> Number {
        Number::Exact(Rational::one())
    }

    /// An exact integer.
    pub fn integer(value: i64) -> Number {
        Number::Exact(Rational::from_i64(value))
    }

    /// True for the exact number zero (a float `0.0` is not exact zero).
    pub fn is_exact_zero(&self) -> bool {
        matches!(self, Number::Exact(value) if value.is_zero())
    }

    /// True for the exact number one.
    pub fn is_exact_one(&self) -> bool {
        matches!(self, Number::Exact(value) if value.is_one())
    }

    /// True for exact or float zero.
    pub fn is_zero(&self) -> bool {
        match self {
            Number::Exact(value) => value.is_zero(),
            Number::Float(value) => value.value() == 0.0,
        }
    }

    /// True if the number is strictly negative.
    pub fn is_negative(&self) -> bool {
        match self {
            Number::Exact(value) => value.is_negative(),
            Number::Float(value) => value.value() < 0.0,
        }
    }

    /// True if the number is strictly positive.
    pub fn is_positive(&self) -> bool {
        match self {
            Number::Exact(value) => value.is_positive(),
            Number::Float(value) => value.value() > 0.0,
        }
    }

    /// The exact value, if the number is exact.
    pub fn as_exact(&self) -> Option<&Rational> {
        match self {
            Number::Exact(value) => Some(value),
            Number::Float(_) => None,
        }
    }

    /// The value as an exact `i64`, if the number is an exact integer that fits.
    pub fn as_i64(&self) -> Option<i64> {
        match self {
            Number::Exact(value) if value.is_integer() => value.to_i64(),
            _ => None,
        }
    }

    /// The nearest `f64` value.
    pub fn to_f64(&self) -> f64 {
        match self {
            Number::Exact(value) => value.to_f64(),
            Number::Float(value) => value.value(),
        }
    }

    /// Wraps an `f64` result, turning NaN and overflow into errors.
    pub(crate) fn from_float_result(value: f64) -> Result<Number, MathError> {
        if value.is_nan() {
            Err(MathError::IndeterminateFloat)
        } else if value.is_infinite() {
            Err(MathError::FloatOverflow)
        } else {
            Ok(Number::Float(Float(if value == 0.0 { 0.0 } else { value })))
        }
    }

    /// The sum `self + other`.
    pub(crate) fn add(&self, other: &Number) -> Result<Number, MathError> {
        match (self, other) {
            (Number::Exact(left), Number::Exact(right)) => Ok(Number::Exact(left + right)),
            _ => Number::from_float_result(self.to_f64() + other.to_f64()),
        }
    }

    /// The product `self · other`.
    pub(crate) fn mul(&self, other: &Number) -> Result<Number, MathError> {
        match (self, other) {
            (Number::Exact(left), Number::Exact(right)) => Ok(Number::Exact(left * right)),
            _ => Number::from_float_result(self.to_f64() * other.to_f64()),
        }
    }

    /// The negation `-self`.
    pub(crate) fn neg(&self) -> Number {
        match self {
            Number::Exact(value) => Number::Exact(-value),
            // Negation of a finite float is finite; zero stays positive zero.
            Number::Float(value) => Number::Float(Float::new(-value.value()).unwrap_or(*value)),
        }
    }

    /// The integer power `self^exponent`; exact zero to a negative power is an error.
    pub(crate) fn pow_integer(&self, exponent: i64) -> Result<Number, MathError> {
        match self {
            Number::Exact(value) => value
                .pow(exponent)
                .map(Number::Exact)
                .ok_or(MathError::DivisionByZero),
            Number::Float(value) => {
                let power = match i32::try_from(exponent) {
                    Ok(small) => value.value().powi(small),
                    Err(_) => value.value().powf(exponent as f64),
                };
                Number::from_float_result(power)
            }
        }
    }
}

impl fmt::Display for Number {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Number::Exact(value) => write!(formatter, "{value}"),
            Number::Float(value) => write!(formatter, "{}", format_float(value.value())),
        }
    }
}

/// Formats a float so that it reads back as the same float and always looks
/// like a float (`2.0`, not `2`), using Rust's shortest round-trip formatting.
pub(crate) fn format_float(value: f64) -> String {
    if value.is_infinite() {
        return if value > 0.0 {
            "inf".into()
        } else {
            "-inf".into()
        };
    }
    let text = format!("{value:?}");
    if text.contains('.') || text.contains('e') || text.contains("inf") {
        text
    } else {
        format!("{text}.0")
    }
}

/// The falling factorial n·(n − 1)·…·(n − count + 1) as an exact integer of any size (1 for
/// `count` = 0); `count` must not exceed `top`.
pub(crate) fn falling_factorial(top: u32, count: u32) -> Rational {
    let mut product = num_bigint::BigInt::from(1);
    for factor in top - count.min(top) + 1..=top {
        product *= factor;
    }
    Rational::from_bigint(product)
}

/// n! as an exact integer of any size.
pub(crate) fn factorial(n: u32) -> Rational {
    falling_factorial(n, n)
}

/// The binomial coefficient C(n, k) as an exact integer of any size (0 for k > n).
pub(crate) fn binomial(n: u32, k: u32) -> Rational {
    if k > n {
        return Rational::zero();
    }
    let numerator = falling_factorial(n, k);
    let denominator = factorial(k);
    numerator
        .checked_div(&denominator)
        .unwrap_or_else(Rational::zero)
}

#[cfg(test)]
mod exact_integer_tests {
    use super::*;

    #[test]
    fn factorials_and_binomials_beyond_i64_are_exact() {
        // 21! = 21 · 20! = 21 · 2432902008176640000 = 51090942171709440000 > 2⁶³.
        assert_eq!(
            factorial(21),
            Rational::parse("51090942171709440000").unwrap()
        );
        assert_eq!(factorial(0), Rational::one());
        // C(70, 35) = 112186277816662845432 (70!/(35!)², beyond 2⁶³ ≈ 9.22·10¹⁸).
        assert_eq!(
            binomial(70, 35),
            Rational::parse("112186277816662845432").unwrap()
        );
        assert_eq!(binomial(5, 2), Rational::from_i64(10));
        assert_eq!(falling_factorial(5, 2), Rational::from_i64(20));
        assert_eq!(falling_factorial(5, 0), Rational::one());
    }
}
