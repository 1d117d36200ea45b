//! Roots of univariate polynomials: exact where a closed form is found, numeric otherwise, and
//! every root says which it is.
//!
//! Invariant: a root is [`RootValue::Exact`] or [`RootValue::ConjugatePair`] only when it was
//! derived exactly — rational roots and the factors of a rational polynomial found by
//! `symlab_poly::factor` (degree ≤ 2 factors solved by the quadratic formula), or a symbolic
//! polynomial of degree ≤ 2 — and [`RootValue::Numeric`] otherwise. Multiplicities always add
//! up to the degree.
//!
//! The numeric method is the Weierstrass–Durand–Kerner iteration (K. Weierstrass 1891;
//! I. O. Kerner, "Ein Gesamtschrittverfahren zur Berechnung der Nullstellen von Polynomen",
//! Numer. Math. 8 (1966) 290–294), applied to one square-free factor at a time.

use std::cmp::Ordering;

use thiserror::Error;

use symlab_poly::{Poly, Rational, factor};

use crate::error::MathError;
use crate::expr::Expr;
use crate::ops::{sqrt, try_sum};
use crate::sign::{SignOutcome, sign_of};

/// One root's value.
#[derive(Clone, Debug, PartialEq)]
pub enum RootValue {
    /// An exact value. It is real, except when it holds the square root of a discriminant
    /// whose sign the assumptions do not determine.
    Exact(Expr),
    /// The exact complex-conjugate pair `real_part ± i·imaginary_part` (a negative
    /// discriminant), with `imaginary_part > 0`.
    ConjugatePair {
        /// The common real part.
        real_part: Expr,
        /// The imaginary part of the root with positive imaginary part.
        imaginary_part: Expr,
    },
    /// A floating-point approximation (no closed form was found).
    Numeric {
        /// The real part.
        real: f64,
        /// The imaginary part (0 for a real root).
        imaginary: f64,
    },
}

impl RootValue {
    /// True for exact values (including exact conjugate pairs).
    pub fn is_exact(&self) -> bool {
        !matches!(self, RootValue::Numeric { .. })
    }

    /// The exact value, if this is a single exact root.
    pub fn as_exact(&self) -> Option<Expr> {
        match self {
            RootValue::Exact(value) => Some(*value),
            _ => None,
        }
    }

    /// The value as `(real, imaginary)` floats, if it can be evaluated (exact values must be
    /// free of symbols).
    pub fn to_complex_f64(&self) -> Option<(f64, f64)> {
        let no_values = std::collections::HashMap::new();
        match self {
            RootValue::Exact(value) => value.eval_f64(&no_values).ok().map(|re| (re, 0.0)),
            RootValue::ConjugatePair {
                real_part,
                imaginary_part,
            } => Some((
                real_part.eval_f64(&no_values).ok()?,
                imaginary_part.eval_f64(&no_values).ok()?,
            )),
            RootValue::Numeric { real, imaginary } => Some((*real, *imaginary)),
        }
    }
}

/// A root with its multiplicity. A [`RootValue::ConjugatePair`] stands for two roots, each of
/// this multiplicity.
#[derive(Clone, Debug, PartialEq)]
pub struct Root {
    /// The value.
    pub value: RootValue,
    /// How many times the root occurs.
    pub multiplicity: u32,
}

impl Root {
    /// The number of roots this entry stands for, counted with multiplicity.
    pub fn count(&self) -> usize {
        let per_value = if matches!(self.value, RootValue::ConjugatePair { .. }) {
            2
        } else {
            1
        };
        per_value * self.multiplicity as usize
    }
}

/// All roots of a polynomial, as [`roots`] returns them.
#[derive(Clone, Debug, PartialEq)]
pub struct PolynomialRoots {
    /// The degree of the polynomial (the roots' multiplicities add up to it).
    pub degree: usize,
    /// The distinct roots: real exact roots first in increasing order, then conjugate pairs,
    /// then numeric roots.
    pub roots: Vec<Root>,
}

impl PolynomialRoots {
    /// True if every root is exact.
    pub fn all_exact(&self) -> bool {
        self.roots.iter().all(|root| root.value.is_exact())
    }

    /// The exact single roots (without conjugate pairs and numeric roots), with repetition
    /// by multiplicity.
    pub fn exact_values(&self) -> Vec<Expr> {
        self.roots
            .iter()
            .filter_map(|root| {
                root.value
                    .as_exact()
                    .map(|value| vec![value; root.multiplicity as usize])
            })
            .flatten()
            .collect()
    }
}

/// Why a polynomial's roots could not be found.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum RootsError {
    /// The expression is not a polynomial in the variable.
    #[error("`{expression}` is not a polynomial in `{variable}`")]
    NotPolynomial {
        /// The expression, in input form.
        expression: String,
        /// The variable, in input form.
        variable: String,
    },
    /// The zero polynomial: every value is a root.
    #[error("the polynomial is identically zero, so every value is a root")]
    ZeroPolynomial,
    /// Symbolic coefficients and degree above 2 with no factor found.
    #[error(
        "no closed form found for the roots of the degree-{degree} polynomial with symbolic coefficients {coefficients}; substitute numbers for the parameters to get numeric roots"
    )]
    NoClosedForm {
        /// The degree.
        degree: usize,
        /// The coefficients, lowest degree first, in input form.
        coefficients: String,
    },
    /// Arithmetic failed while forming a root.
    #[error(transparent)]
    Math(#[from] MathError),
}

/// The roots of the polynomial `polynomial` in `variable` (MATLAB's `roots`/`solve` for one
/// polynomial equation): exact rational roots, quadratic factors by the quadratic formula
/// (the discriminant's sign taken from the symbols' assumptions), factors of higher degree
/// numerically — each root says which.
///
/// ```
/// use symlab_cas::{roots, sym, RootValue, positive};
/// let x = sym("x");
/// let found = roots(x.pow(3) - 2 * x, x).unwrap();
/// assert_eq!(found.degree, 3);
/// assert!(found.all_exact());
/// assert_eq!(found.exact_values(), vec![-symlab_cas::sqrt(2), 0.into(), symlab_cas::sqrt(2)]);
/// let a = sym("a").assume(positive());
/// let pair = roots(x.pow(2) + a, x).unwrap();
/// assert!(matches!(pair.roots[0].value, RootValue::ConjugatePair { .. }));
/// ```
pub fn roots(polynomial: Expr, variable: Expr) -> Result<PolynomialRoots, RootsError> {
    let not_polynomial = || RootsError::NotPolynomial {
        expression: polynomial.to_input(),
        variable: variable.to_input(),
    };
    let degree = polynomial.degree(variable)?.ok_or_else(not_polynomial)?;
    let coefficients = (0..=degree.max(0))
        .map(|power| polynomial.coeff(variable, power))
        .collect::<Result<Vec<_>, _>>()?;
    if coefficients
        .iter()
        .any(|coefficient| coefficient.has(variable))
    {
        return Err(not_polynomial());
    }
    roots_of_coefficients(&coefficients)
}

/// The roots of `Σ coefficients[k]·xᵏ` (lowest degree first); see [`roots`].
pub fn roots_of_coefficients(coefficients: &[Expr]) -> Result<PolynomialRoots, RootsError> {
    let mut coefficients: Vec<Expr> = coefficients
        .iter()
        .map(|coefficient| coefficient.expand())
        .collect::<Result<_, _>>()?;
    while coefficients.last().is_some_and(|last| last.is_zero()) {
        coefficients.pop();
    }
    if coefficients.is_empty() {
        return Err(RootsError::ZeroPolynomial);
    }
    let degree = coefficients.len() - 1;
    let mut found = Vec::new();
    let zero_multiplicity = coefficients.iter().take_while(|c| c.is_zero()).count();
    if zero_multiplicity > 0 {
        found.push(Root {
            value: RootValue::Exact(Expr::zero()),
            multiplicity: zero_multiplicity as u32,
        });
    }
    let reduced = &coefficients[zero_multiplicity..];
    let exact: Option<Vec<Rational>> = reduced.iter().map(|c| c.as_rational().cloned()).collect();
    match exact {
        Some(rationals) => found.extend(rational_polynomial_roots(&rationals)?),
        None if reduced.iter().all(|c| c.is_number()) => {
            let floats: Vec<f64> = reduced
                .iter()
                .filter_map(|c| c.as_number().map(crate::number::Number::to_f64))
                .collect();
            found.extend(numeric_roots(&floats, 1));
        }
        None => found.extend(symbolic_low_degree_roots(reduced)?),
    }
    sort_roots(&mut found);
    Ok(PolynomialRoots {
        degree,
        roots: merge_equal(found),
    })
}

/// Roots of a rational polynomial with non-zero constant term, from its factorisation over Q.
fn rational_polynomial_roots(coefficients: &[Rational]) -> Result<Vec<Root>, RootsError> {
    if coefficients.len() <= 1 {
        return Ok(Vec::new());
    }
    let terms = coefficients
        .iter()
        .enumerate()
        .filter(|(_, c)| !c.is_zero())
        .map(|(power, c)| (vec![power as u32], c.clone()))
        .collect();
    let poly = Poly::from_terms(1, terms);
    let mut found = Vec::new();
    for (factor_poly, multiplicity) in factor(&poly).factors {
        let factor_coefficients: Vec<Rational> = (0..=factor_poly.degree(0))
            .map(|power| {
                factor_poly
                    .coefficient_of_power(0, power)
                    .constant_value()
                    .unwrap_or_else(Rational::zero)
            })
            .collect();
        let as_exprs: Vec<Expr> = factor_coefficients.iter().map(Expr::from).collect();
        if factor_coefficients.len() <= 3 {
            for value in symbolic_low_degree_roots(&as_exprs)? {
                found.push(Root {
                    value: value.value,
                    multiplicity: multiplicity * value.multiplicity,
                });
            }
        } else {
            let floats: Vec<f64> = factor_coefficients.iter().map(Rational::to_f64).collect();
            found.extend(numeric_roots(&floats, multiplicity));
        }
    }
    Ok(found)
}

/// Degree 1 and 2 by formula; higher degrees are [`RootsError::NoClosedForm`].
fn symbolic_low_degree_roots(coefficients: &[Expr]) -> Result<Vec<Root>, RootsError> {
    let single = |value: Expr, multiplicity: u32| Root {
        value: RootValue::Exact(value),
        multiplicity,
    };
    match coefficients {
        [] | [_] => Ok(Vec::new()),
        [c0, c1] => Ok(vec![single(
            (*c0).try_mul(Expr::integer(-1))?.try_div(*c1)?.expand()?,
            1,
        )]),
        [c, b, a] => {
            let discriminant = b
                .try_mul(*b)?
                .try_sub(Expr::integer(4).try_mul(*a)?.try_mul(*c)?)?
                .expand()?;
            let two_a = Expr::integer(2).try_mul(*a)?;
            let vertex = b.try_mul(Expr::integer(-1))?.try_div(two_a)?.expand()?;
            if discriminant.is_zero() {
                return Ok(vec![single(vertex, 2)]);
            }
            match sign_of(discriminant) {
                SignOutcome::Negative => {
                    let imaginary =
                        square_root(discriminant.try_mul(Expr::integer(-1))?)?.try_div(two_a)?;
                    let imaginary = match sign_of(imaginary) {
                        SignOutcome::Negative => imaginary.try_mul(Expr::integer(-1))?,
                        _ => imaginary,
                    };
                    Ok(vec![Root {
                        value: RootValue::ConjugatePair {
                            real_part: vertex,
                            imaginary_part: imaginary,
                        },
                        multiplicity: 1,
                    }])
                }
                _ => {
                    let offset = square_root(discriminant)?.try_div(two_a)?;
                    Ok(vec![
                        single(try_sum(&[vertex, offset.try_mul(Expr::integer(-1))?])?, 1),
                        single(try_sum(&[vertex, offset])?, 1),
                    ])
                }
            }
        }
        _ => Err(RootsError::NoClosedForm {
            degree: coefficients.len() - 1,
            coefficients: coefficients
                .iter()
                .map(|c| c.to_input())
                .collect::<Vec<_>>()
                .join(", "),
        }),
    }
}

/// `√radicand` with the radicand expanded and its numeric content written as a factor, so
/// that square factors leave the root: `√(32 − 16α²) = 4·√(2 − α²)`.
fn square_root(radicand: Expr) -> Result<Expr, MathError> {
    let radicand = radicand.expand()?;
    let content = crate::matrix::elimination::numeric_content(radicand);
    if radicand.is_number() || content.is_zero() || content.is_one() {
        return Ok(sqrt(radicand));
    }
    let primitive = radicand
        .try_div(Expr::rational(content.clone()))?
        .expand()?;
    Ok(sqrt(Expr::rational(content).try_mul(primitive)?))
}

/// A complex number for the numeric iteration.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Complex {
    re: f64,
    im: f64,
}

impl Complex {
    fn add(self, other: Complex) -> Complex {
        Complex {
            re: self.re + other.re,
            im: self.im + other.im,
        }
    }
    fn sub(self, other: Complex) -> Complex {
        Complex {
            re: self.re - other.re,
            im: self.im - other.im,
        }
    }
    fn mul(self, other: Complex) -> Complex {
        Complex {
            re: self.re * other.re - self.im * other.im,
            im: self.re * other.im + self.im * other.re,
        }
    }
    fn div(self, other: Complex) -> Complex {
        let norm = other.re * other.re + other.im * other.im;
        Complex {
            re: (self.re * other.re + self.im * other.im) / norm,
            im: (self.im * other.re - self.re * other.im) / norm,
        }
    }
    fn abs(self) -> f64 {
        self.re.hypot(self.im)
    }
}

/// Numeric roots of `Σ coefficients[k]·xᵏ` (lowest first, leading non-zero) by the
/// Durand–Kerner iteration, each with the given multiplicity.
fn numeric_roots(coefficients: &[f64], multiplicity: u32) -> Vec<Root> {
    let degree = coefficients.len().saturating_sub(1);
    if degree == 0 {
        return Vec::new();
    }
    let leading = coefficients[degree];
    let monic: Vec<f64> = coefficients.iter().map(|c| c / leading).collect();
    let evaluate = |z: Complex| {
        monic
            .iter()
            .rev()
            .fold(Complex { re: 0.0, im: 0.0 }, |accumulated, &c| {
                accumulated.mul(z).add(Complex { re: c, im: 0.0 })
            })
    };
    // Start on a circle of the Cauchy bound's radius, at angles that avoid symmetry.
    let radius = 1.0
        + monic[..degree]
            .iter()
            .fold(0.0_f64, |largest, c| largest.max(c.abs()));
    let mut estimates: Vec<Complex> = (0..degree)
        .map(|k| {
            let angle = 2.0 * std::f64::consts::PI * k as f64 / degree as f64 + 0.4;
            Complex {
                re: radius * angle.cos(),
                im: radius * angle.sin(),
            }
        })
        .collect();
    for _ in 0..1000 {
        let mut largest_step = 0.0_f64;
        for k in 0..degree {
            let mut denominator = Complex { re: 1.0, im: 0.0 };
            for j in 0..degree {
                if j != k {
                    denominator = denominator.mul(estimates[k].sub(estimates[j]));
                }
            }
            if denominator.abs() == 0.0 {
                denominator = Complex {
                    re: 1e-300,
                    im: 0.0,
                };
            }
            let step = evaluate(estimates[k]).div(denominator);
            largest_step = largest_step.max(step.abs() / (1.0 + estimates[k].abs()));
            estimates[k] = estimates[k].sub(step);
        }
        if largest_step < 1e-15 {
            break;
        }
    }
    estimates
        .into_iter()
        .map(|z| {
            let imaginary = if z.im.abs() <= 1e-12 * (1.0 + z.re.abs()) {
                0.0
            } else {
                z.im
            };
            Root {
                value: RootValue::Numeric {
                    real: z.re,
                    imaginary,
                },
                multiplicity,
            }
        })
        .collect()
}

fn sort_key(root: &Root) -> (u8, f64, f64) {
    let rank = match root.value {
        RootValue::Exact(_) => 0,
        RootValue::ConjugatePair { .. } => 1,
        RootValue::Numeric { .. } => 2,
    };
    let (re, im) = root.value.to_complex_f64().unwrap_or((f64::INFINITY, 0.0));
    (rank, re, im)
}

/// Sorts roots: exact real roots by value, then conjugate pairs, then numeric roots.
pub(crate) fn sort_roots(found: &mut [Root]) {
    found.sort_by(|a, b| {
        let (ka, kb) = (sort_key(a), sort_key(b));
        ka.0.cmp(&kb.0)
            .then(ka.1.partial_cmp(&kb.1).unwrap_or(Ordering::Equal))
            .then(ka.2.partial_cmp(&kb.2).unwrap_or(Ordering::Equal))
    });
}

/// Merges exact roots that are the same expression (multiplicities add).
fn merge_equal(found: Vec<Root>) -> Vec<Root> {
    let mut merged: Vec<Root> = Vec::with_capacity(found.len());
    for root in found {
        match merged
            .iter_mut()
            .find(|earlier| earlier.value.is_exact() && earlier.value == root.value)
        {
            Some(earlier) => earlier.multiplicity += root.multiplicity,
            None => merged.push(root),
        }
    }
    merged
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assume::{positive, sym};
    use crate::ops::rat;

    fn exact(values: &[Expr], multiplicities: &[u32]) -> Vec<Root> {
        values
            .iter()
            .zip(multiplicities)
            .map(|(&value, &multiplicity)| Root {
                value: RootValue::Exact(value),
                multiplicity,
            })
            .collect()
    }

    #[test]
    fn rational_roots_with_multiplicities_come_out_sorted() {
        let x = sym("x");
        let cases: Vec<(Expr, Vec<Root>)> = vec![
            (
                (x - 1) * (x - 1) * (2 * x + 3),
                exact(&[rat(-3, 2), 1.into()], &[1, 2]),
            ),
            (x.pow(2) - 5 * x + 6, exact(&[2.into(), 3.into()], &[1, 1])),
            (x.pow(3), exact(&[0.into()], &[3])),
            (3 * x - 7, exact(&[rat(7, 3)], &[1])),
        ];
        for (polynomial, expected) in cases {
            assert_eq!(
                roots(polynomial.expand().unwrap(), x).unwrap().roots,
                expected,
                "roots of {polynomial}"
            );
        }
    }

    #[test]
    fn a_negative_discriminant_gives_an_exact_conjugate_pair() {
        let x = sym("x");
        let found = roots(x.pow(2) + 2 * x + 5, x).unwrap();
        assert_eq!(
            found.roots,
            vec![Root {
                value: RootValue::ConjugatePair {
                    real_part: (-1).into(),
                    imaginary_part: 2.into()
                },
                multiplicity: 1
            }]
        );
    }

    #[test]
    fn the_discriminant_sign_comes_from_assumptions() {
        let x = sym("x");
        let a = sym("a").assume(positive());
        let found = roots(x.pow(2) - a, x).unwrap();
        assert_eq!(found.exact_values(), vec![-sqrt(a), sqrt(a)]);
        let pair = roots(x.pow(2) + a, x).unwrap();
        assert_eq!(
            pair.roots[0].value,
            RootValue::ConjugatePair {
                real_part: 0.into(),
                imaginary_part: sqrt(a)
            }
        );
    }

    #[test]
    fn an_irreducible_cubic_is_solved_numerically_and_says_so() {
        let x = sym("x");
        let found = roots(x.pow(3) - 2, x).unwrap();
        assert!(!found.all_exact());
        assert_eq!(found.roots.iter().map(Root::count).sum::<usize>(), 3);
        let real: Vec<f64> = found
            .roots
            .iter()
            .filter_map(|root| match root.value {
                RootValue::Numeric {
                    real,
                    imaginary: 0.0,
                } => Some(real),
                _ => None,
            })
            .collect();
        assert_eq!(real.len(), 1);
        assert!((real[0] - 2f64.cbrt()).abs() < 1e-12);
    }

    #[test]
    fn non_polynomials_and_zero_are_errors() {
        let x = sym("x");
        assert!(matches!(
            roots(crate::ops::sin(x), x),
            Err(RootsError::NotPolynomial { .. })
        ));
        assert_eq!(roots(Expr::zero(), x), Err(RootsError::ZeroPolynomial));
        let a = sym("a");
        assert!(matches!(
            roots(x.pow(3) + a, x),
            Err(RootsError::NoClosedForm { degree: 3, .. })
        ));
    }
}
