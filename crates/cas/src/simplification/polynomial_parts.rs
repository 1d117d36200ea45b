//! MATLAB's `coeffs` and `numden`: the coefficients of a polynomial in one variable (with
//! their terms), and the numerator and denominator of the rational normal form.
//!
//! Invariant: what is returned reassembles to the input: `Σ coefficientₖ·termₖ` equals the
//! expanded polynomial (checked before returning), and `numden` is the rational normal form
//! of `rational_function.rs`, whose numerator and denominator are coprime.

use thiserror::Error;

use crate::error::MathError;
use crate::expr::Expr;
use crate::kernels::SimplifyError;

/// Why `coeffs` declined.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum CoefficientsError {
    /// The expression is not a polynomial in the variable.
    #[error("coeffs: `{expression}` is not a polynomial in `{variable}`")]
    NotAPolynomial {
        /// The expression, in input form.
        expression: String,
        /// The variable, in input form.
        variable: String,
    },
    /// Expanding the expression failed (for example, a result too large).
    #[error("coeffs: {0}")]
    Math(#[from] MathError),
    /// The coefficients did not reassemble to the expression (an engine bug, reported).
    #[error("coeffs: the coefficients of `{expression}` do not reassemble to it")]
    CheckFailed {
        /// The expression, in input form.
        expression: String,
    },
}

/// The non-zero coefficients of the polynomial `p` in `x`, lowest degree first (MATLAB's
/// one-output `c = coeffs(p, x)`).
///
/// ```
/// use symlab_cas::{coeffs, sym};
/// let [x, a] = [sym("x"), sym("a")];
/// assert_eq!(coeffs(16 * x.pow(2) + 19 * x + 11, x).unwrap(), vec![11.into(), 19.into(), 16.into()]);
/// assert_eq!(coeffs(a * x.pow(3) + 2 * x, x).unwrap(), vec![2.into(), a]);
/// ```
pub fn coeffs(p: Expr, x: Expr) -> Result<Vec<Expr>, CoefficientsError> {
    let mut pairs = coeffs_with_terms(p, x)?;
    pairs.reverse();
    Ok(pairs
        .into_iter()
        .map(|(coefficient, _)| coefficient)
        .collect())
}

/// The non-zero coefficients of `p` in `x` with their terms `x^k`, highest degree first
/// (MATLAB's two-output `[c, t] = coeffs(p, x)`).
///
/// ```
/// use symlab_cas::{coeffs_with_terms, sym, Expr};
/// let [x, y] = [sym("x"), sym("y")];
/// assert_eq!(
///     coeffs_with_terms(x.pow(3) + 2 * x * y + 5, x).unwrap(),
///     vec![(Expr::one(), x.pow(3)), (2 * y, x), (5.into(), Expr::one())]
/// );
/// ```
pub fn coeffs_with_terms(p: Expr, x: Expr) -> Result<Vec<(Expr, Expr)>, CoefficientsError> {
    let not_polynomial = || CoefficientsError::NotAPolynomial {
        expression: p.to_input(),
        variable: x.to_input(),
    };
    let expanded = p.expand()?;
    let degree = expanded.degree(x)?.ok_or_else(not_polynomial)?;
    let mut pairs = Vec::new();
    for power in (0..=degree).rev() {
        let coefficient = expanded.coeff(x, power)?;
        if !coefficient.is_zero() {
            pairs.push((coefficient, x.try_pow(Expr::integer(power))?));
        }
    }
    let mut products = Vec::with_capacity(pairs.len());
    for &(coefficient, term) in &pairs {
        products.push(coefficient.try_mul(term)?);
    }
    let reassembled = crate::ops::try_sum(&products)?.expand()?;
    if reassembled != expanded {
        return Err(CoefficientsError::CheckFailed {
            expression: p.to_input(),
        });
    }
    Ok(pairs)
}

/// The numerator and denominator of `f` in rational normal form, coprime, with the
/// denominator's leading coefficient positive (MATLAB's `[n, d] = numden(f)`); the same as
/// [`crate::numer_denom`].
///
/// ```
/// use symlab_cas::{numden, sym};
/// let x = sym("x");
/// assert_eq!(numden(1 / x + x / (x + 1)).unwrap(), (x.pow(2) + x + 1, x.pow(2) + x));
/// ```
pub fn numden(f: Expr) -> Result<(Expr, Expr), SimplifyError> {
    crate::rational_function::numer_denom(f)
}
