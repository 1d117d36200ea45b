//! The mathematical constant π and the exact values of functions at rational
//! multiples of it (rules 1b–1d of the function rules in `canonical.rs`).
//!
//! Invariant: π is one arena node, the symbol `pi` flagged as
//! [`Constant::Pi`] with the assumption `π ∈ (3.1415926, 3.1415927)`, so sign
//! queries and interval reasoning know `π > 0` (and `π − 3 > 0`) without any
//! special case, and polynomial code treats it, like any symbol, as the
//! transcendental indeterminate it is. Every value returned here is exact and
//! equal to the function value it replaces; nothing here rounds.

use symlab_poly::Rational;

use crate::assume::{Assumptions, in_open};
use crate::canonical;
use crate::error::MathError;
use crate::expr::{Constant, Expr, FunctionKind, Node};

/// The exact constant π.
///
/// It prints as `π` (plain), `\pi` (LaTeX), `pi` (Typst and input form),
/// parses from `pi`, evaluates to [`std::f64::consts::PI`], and is known to be
/// positive. Sine, cosine and tangent of rational multiples of π with
/// denominator 1, 2, 3, 4 or 6 are evaluated exactly when they are built.
///
/// ```
/// use symlab_cas::{cos, pi, rat, sin, sqrt};
/// assert_eq!(sin(pi()), 0.into());
/// assert_eq!(cos(pi() / 3), rat(1, 2));
/// assert_eq!(sin(pi() / 4), sqrt(2) / 2);
/// assert_eq!(pi().to_latex(), "\\pi");
/// ```
pub fn pi() -> Expr {
    let bounds = Assumptions::default()
        .with(&in_open(
            Rational::new(31_415_926, 10_000_000).unwrap_or_default(),
            Rational::new(31_415_927, 10_000_000).unwrap_or_default(),
        ))
        .unwrap_or_default();
    Expr::raw_constant(Constant::Pi, bounds)
}

/// The rational `q` when `value` is `q·π`.
fn pi_multiple(value: Expr) -> Option<Rational> {
    match value.node() {
        Node::Symbol(symbol) if symbol.constant() == Some(Constant::Pi) => Some(Rational::one()),
        Node::Mul(seq) => match (&*seq.pairs, seq.number.as_exact()) {
            ([pair], Some(coefficient)) if pair.coefficient.is_one() && pair.rest == pi() => {
                Some(coefficient.clone())
            }
            _ => None,
        },
        _ => None,
    }
}

/// `value mod modulus` in `[0, modulus)`.
fn modulo(value: &Rational, modulus: &Rational) -> Rational {
    let quotient = value.checked_div(modulus).unwrap_or_default().floor();
    value - &(&quotient * modulus)
}

/// `√n / d` as an exact expression.
fn root_over(radicand: i64, denominator: i64) -> Result<Expr, MathError> {
    canonical::mul(&[
        Expr::rational(Rational::new(1, denominator).unwrap_or_default()),
        canonical::pow(
            Expr::integer(radicand),
            Expr::rational(Rational::new(1, 2).unwrap_or_default()),
        )?,
    ])
}

/// `sin(k·π/12)` for an integer `k`, when it is one of the values of the
/// angles with denominators 1, 2, 3, 4, 6 (`k` a multiple of 2 or 3).
fn sine_of_twelfths(twelfths: i64) -> Result<Option<Expr>, MathError> {
    let mut k = twelfths.rem_euclid(24);
    let negative = k >= 12;
    if negative {
        k -= 12;
    }
    if k > 6 {
        k = 12 - k;
    }
    let magnitude = match k {
        0 => Expr::zero(),
        2 => Expr::rational(Rational::new(1, 2).unwrap_or_default()),
        3 => root_over(2, 2)?,
        4 => root_over(3, 2)?,
        6 => Expr::one(),
        _ => return Ok(None),
    };
    Ok(Some(if negative {
        canonical::neg(magnitude)?
    } else {
        magnitude
    }))
}

/// Rule 1b: the exact value of `kind(q·π)` for sine, cosine and tangent when
/// `q` has denominator 1, 2, 3, 4 or 6; `tan` at an odd multiple of π/2 is a
/// pole and reported as [`MathError::DivisionByZero`].
fn value_at_pi_multiple(
    kind: FunctionKind,
    multiple: &Rational,
) -> Result<Option<Expr>, MathError> {
    let twelfths = multiple * &Rational::from_i64(12);
    let Some(k) = twelfths.is_integer().then(|| twelfths.to_i64()).flatten() else {
        return Ok(None);
    };
    // Reduce first so that huge multiples cannot overflow `k + 6`.
    let k = k.rem_euclid(24);
    let sine = || sine_of_twelfths(k);
    let cosine = || sine_of_twelfths(k + 6);
    match kind {
        FunctionKind::Sin => sine(),
        FunctionKind::Cos => cosine(),
        FunctionKind::Tan => match (sine()?, cosine()?) {
            (Some(_), Some(cosine)) if cosine.is_zero() => Err(MathError::DivisionByZero),
            (Some(sine), Some(cosine)) => Ok(Some(canonical::div(sine, cosine)?)),
            _ => Ok(None),
        },
        _ => Ok(None),
    }
}

/// Rule 1c: `kind(u + q·π)` with `2q` an integer and `u` the rest of a sum,
/// rewritten with the period and the quarter-period shifts:
/// `sin(u + π/2) = cos(u)`, `sin(u + π) = −sin(u)`, `cos(u + π/2) = −sin(u)`,
/// `cos(u + π) = −cos(u)`, `tan(u + π) = tan(u)`. A tangent shifted by an odd
/// multiple of π/2 is left as it is.
fn shifted_by_pi_multiple(kind: FunctionKind, argument: Expr) -> Result<Option<Expr>, MathError> {
    let Node::Add(seq) = argument.node() else {
        return Ok(None);
    };
    let pi = pi();
    let Some(multiple) = seq
        .pairs
        .iter()
        .find(|pair| pair.rest == pi)
        .and_then(|pair| pair.coefficient.as_rational())
    else {
        return Ok(None);
    };
    let halves = multiple * &Rational::from_i64(2);
    if !halves.is_integer() {
        return Ok(None);
    }
    // The shift in quarter turns: 0, 1, 2 or 3 times π/2.
    let quarter_turns = modulo(&halves, &Rational::from_i64(4))
        .to_i64()
        .unwrap_or_default();
    let rest = canonical::sub(
        argument,
        canonical::mul(&[Expr::rational(multiple.clone()), pi])?,
    )?;
    let sine = || canonical::function(FunctionKind::Sin, &[rest]);
    let cosine = || canonical::function(FunctionKind::Cos, &[rest]);
    let value = match (kind, quarter_turns) {
        (FunctionKind::Sin, 0) | (FunctionKind::Cos, 3) => sine()?,
        (FunctionKind::Sin, 1) | (FunctionKind::Cos, 0) => cosine()?,
        (FunctionKind::Sin, 2) | (FunctionKind::Cos, 1) => canonical::neg(sine()?)?,
        (FunctionKind::Sin, 3) | (FunctionKind::Cos, 2) => canonical::neg(cosine()?)?,
        (FunctionKind::Tan, 0 | 2) => canonical::function(FunctionKind::Tan, &[rest])?,
        _ => return Ok(None),
    };
    Ok(Some(value))
}

/// Rule 1d: `atan` at the tangents of π/4, π/3 and π/6 (`1`, `√3`, `√3/3`);
/// negative arguments reach here after the odd-function normalisation.
fn arctangent_value(argument: Expr) -> Result<Option<Expr>, MathError> {
    let candidates = [
        (Expr::one(), 4),
        (root_over(3, 1)?, 3),
        (root_over(3, 3)?, 6),
    ];
    for (tangent, denominator) in candidates {
        if argument == tangent {
            let multiple = Expr::rational(Rational::new(1, denominator).unwrap_or_default());
            return Ok(Some(canonical::mul(&[multiple, pi()])?));
        }
    }
    Ok(None)
}

/// The exact value of `kind(argument)` given by rules 1b–1d, or `None` when
/// none applies.
pub(crate) fn special_value(kind: FunctionKind, argument: Expr) -> Result<Option<Expr>, MathError> {
    match kind {
        FunctionKind::Sin | FunctionKind::Cos | FunctionKind::Tan => {
            if let Some(multiple) = pi_multiple(argument) {
                return value_at_pi_multiple(kind, &multiple);
            }
            shifted_by_pi_multiple(kind, argument)
        }
        FunctionKind::Atan => arctangent_value(argument),
        _ => Ok(None),
    }
}
