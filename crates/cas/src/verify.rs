//! Results that carry the check they passed: [`Check`] (how a result was confirmed),
//! [`Verified`] (a value with its check), and the checkers the public operations run before
//! they return (antiderivatives, eigenvalues, matrix exponentials, and the shared zero test of
//! residuals).
//!
//! **Invariant:** a [`Check`] is only built after the check it names has passed. `Exact` means
//! the residual reduced to the number 0 (by expansion or the rational normal form);
//! `Numeric` means it did not, but was zero within the stated tolerance at every one of the
//! stated number of sample points (evidence, not proof). A residual that is neither is a
//! [`Mismatch`], which each operation turns into its own error naming the operation; it is
//! never returned as a value.

use std::fmt;

use crate::expr::Expr;
use crate::matrix::Matrix;
use crate::solve::{Root, RootValue};
use crate::spot_check::SpotCheck;

/// What was compared to confirm a result.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CheckMethod {
    /// `ilaplace`: the forward transform of the result minus the image, L{f} − F.
    ForwardTransform,
    /// `laplace`: the inverse transform of the result minus the time function, L⁻¹{F} − f.
    InverseTransform,
    /// `laplace` of derivatives of an unknown function: the rule L{y⁽ⁿ⁾} = sⁿY − Σ sⁿ⁻¹⁻ᵏ y⁽ᵏ⁾(0)
    /// with a known test function put in for y, against the transform of its derivatives.
    DerivativeRule,
    /// `integrate`: the derivative of the antiderivative minus the integrand.
    Derivative,
    /// `solve` and `dsolve`: the solution substituted into the equations (and initial values).
    Substitution,
    /// `linsolve`: A·x − b (and A·v = 0 for the nullspace, y·A = 0 with y·b ≠ 0 for none).
    LinearSystem,
    /// `eig`: det(A − λI) = 0 at each eigenvalue, its multiplicities adding up to n.
    CharacteristicPolynomial,
    /// `eigenvectors`: A·v − λ·v = 0 for each eigenvector, besides the eigenvalue check.
    EigenvectorEquation,
    /// `expm`: d/dt e^{At} − A·e^{At} = 0 and e^{A·0} = I.
    MatrixExponential,
}

impl CheckMethod {
    /// The relation checked, in words: "L{f} − F", "d/dx ∫f dx − f", …
    pub fn relation(self) -> &'static str {
        match self {
            CheckMethod::ForwardTransform => "L{f} − F",
            CheckMethod::InverseTransform => "L⁻¹{F} − f",
            CheckMethod::DerivativeRule => {
                "the derivative rule on a test function, minus its table transform,"
            }
            CheckMethod::Derivative => "d/dx ∫f dx − f",
            CheckMethod::Substitution => "every equation after substituting the solution",
            CheckMethod::LinearSystem => "A·x − b",
            CheckMethod::CharacteristicPolynomial => "det(A − λI) at each eigenvalue",
            CheckMethod::EigenvectorEquation => "A·v − λ·v for each eigenvector",
            CheckMethod::MatrixExponential => "d/dt e^{At} − A·e^{At} and e^{A·0} − I",
        }
    }
}

/// How a result was confirmed before it was returned (see the module documentation).
#[derive(Clone, Debug, PartialEq)]
pub enum Check {
    /// The residual of `method` reduced exactly to 0.
    Exact {
        /// What was compared.
        method: CheckMethod,
    },
    /// The residual of `method` did not reduce to 0 exactly, but was zero to `tolerance`
    /// (relative to the size of its terms, at least 1) at each of `points` sample points.
    Numeric {
        /// What was compared.
        method: CheckMethod,
        /// How many sample points were evaluated.
        points: usize,
        /// The relative tolerance.
        tolerance: f64,
    },
}

impl Check {
    /// What was compared.
    pub fn method(&self) -> CheckMethod {
        match self {
            Check::Exact { method } | Check::Numeric { method, .. } => *method,
        }
    }

    /// True if the check is exact (no sampling).
    pub fn is_exact(&self) -> bool {
        matches!(self, Check::Exact { .. })
    }

    /// The weaker of two checks of one result: numeric wins over exact, and the method is
    /// `self`'s.
    pub(crate) fn weakest(self, other: Evidence) -> Check {
        match (self, other) {
            (numeric @ Check::Numeric { .. }, _) => numeric,
            (Check::Exact { method }, Evidence::Numeric { points }) => Check::Numeric {
                method,
                points,
                tolerance: crate::spot_check::TOLERANCE,
            },
            (exact, Evidence::Exact) => exact,
        }
    }

    /// The weaker of two checks of one result (numeric wins over exact); the method is
    /// `self`'s, the sampling the other's when only it sampled.
    pub(crate) fn and(self, other: Check) -> Check {
        match other {
            Check::Exact { .. } => self,
            Check::Numeric { points, .. } => self.weakest(Evidence::Numeric { points }),
        }
    }

    /// The check of `method` backed by `evidence`.
    pub(crate) fn from_evidence(method: CheckMethod, evidence: Evidence) -> Check {
        Check::Exact { method }.weakest(evidence)
    }
}

impl fmt::Display for Check {
    /// A short sentence for prose: "checked: L{f} − F simplifies to 0", or "checked
    /// numerically: … is 0 to 1e-9 at 12 sample points".
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Check::Exact { method } => match method {
                CheckMethod::Derivative => write!(formatter, "checked: d/dx ∫f dx = f exactly"),
                CheckMethod::LinearSystem => write!(formatter, "checked: A·x = b exactly"),
                CheckMethod::Substitution => write!(
                    formatter,
                    "checked: the solution satisfies every equation exactly"
                ),
                CheckMethod::CharacteristicPolynomial => {
                    write!(
                        formatter,
                        "checked: det(A − λI) = 0 exactly for each eigenvalue"
                    )
                }
                CheckMethod::EigenvectorEquation => write!(
                    formatter,
                    "checked: A·v = λ·v and det(A − λI) = 0 exactly for each eigenpair"
                ),
                CheckMethod::MatrixExponential => write!(
                    formatter,
                    "checked: d/dt e^{{At}} = A·e^{{At}} and e^{{A·0}} = I exactly"
                ),
                other => write!(formatter, "checked: {} simplifies to 0", other.relation()),
            },
            Check::Numeric {
                method,
                points,
                tolerance,
            } => write!(
                formatter,
                "checked numerically: {} is 0 to {tolerance:e} at {points} sample points",
                method.relation()
            ),
        }
    }
}

/// A result with the check it passed.
#[derive(Clone, Debug, PartialEq)]
pub struct Verified<T> {
    /// The result.
    pub value: T,
    /// How it was confirmed.
    pub check: Check,
}

impl<T> Verified<T> {
    /// The result without its check.
    pub fn into_value(self) -> T {
        self.value
    }
}

/// How strongly a residual was found to be zero.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Evidence {
    /// It reduced to the number 0.
    Exact,
    /// It was zero within tolerance at `points` sample points.
    Numeric {
        /// How many sample points were evaluated.
        points: usize,
    },
}

impl Evidence {
    /// The weaker of two pieces of evidence.
    pub(crate) fn and(self, other: Evidence) -> Evidence {
        match (self, other) {
            (Evidence::Numeric { points }, _) | (_, Evidence::Numeric { points }) => {
                Evidence::Numeric { points }
            }
            _ => Evidence::Exact,
        }
    }
}

/// A residual that is not zero, or could not be decided: why a result was not confirmed.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Mismatch {
    /// What was found, as a sentence fragment ("L{f} − F is 0.024 at s = 7.3").
    pub(crate) detail: String,
    /// False when the residual was neither reduced to a number nor evaluated at any sample
    /// point (e.g. it holds √(−4ω²) for an unrestricted ω): nothing is known to be wrong, the
    /// check just could not decide.
    pub(crate) decided: bool,
}

impl Mismatch {
    pub(crate) fn new(detail: impl Into<String>) -> Mismatch {
        Mismatch {
            detail: detail.into(),
            decided: true,
        }
    }
}

/// The bound on the size of a residual given to the rational normal form; a larger one is
/// only sampled, so that a check never costs much more than the operation it confirms.
const MAX_NORMAL_FORM_SIZE: usize = 4000;

/// Decides that `residual` (the relation of `method`) is zero: by expansion, then by the
/// rational normal form (for residuals up to [`MAX_NORMAL_FORM_SIZE`] nodes), then by the
/// numeric spot check at a dozen sample points.
pub(crate) fn residual_vanishes(residual: Expr, method: CheckMethod) -> Result<Evidence, Mismatch> {
    let failed =
        |reason: String| Mismatch::new(format!("{} is not 0: {reason}", method.relation()));
    let expanded = residual
        .expand()
        .map_err(|error| failed(format!("expanding it failed ({error})")))?;
    if expanded.is_zero() {
        return Ok(Evidence::Exact);
    }
    if let Some(value) = expanded.as_rational() {
        return Err(failed(format!("it is the number {value}")));
    }
    if crate::simplify::expression_size(expanded) <= MAX_NORMAL_FORM_SIZE
        && let Ok(normal_form) = crate::rational_function::cancel(expanded)
    {
        if normal_form.is_zero() {
            return Ok(Evidence::Exact);
        }
        if let Some(value) = normal_form.as_rational() {
            return Err(failed(format!("it is the number {value}")));
        }
    }
    match expanded.spot_check_zero() {
        SpotCheck::NumericallyZero { points } => Ok(Evidence::Numeric { points }),
        SpotCheck::Nonzero { value, point } => {
            let at: Vec<String> = point
                .iter()
                .map(|(leaf, number)| format!("{} = {number:.6}", leaf.to_input()))
                .collect();
            Err(failed(format!("it is {value:.6e} at {}", at.join(", "))))
        }
        SpotCheck::Undecided => Err(Mismatch {
            decided: false,
            ..failed(
                "it reduced to neither 0 nor a number, and could not be evaluated at any sample point"
                    .to_string(),
            )
        }),
    }
}

/// Checks every residual of `method`; the evidence is the weakest found.
pub(crate) fn residuals_vanish(
    residuals: &[Expr],
    method: CheckMethod,
) -> Result<Evidence, Mismatch> {
    let mut evidence = Evidence::Exact;
    for &residual in residuals {
        evidence = evidence.and(residual_vanishes(residual, method)?);
    }
    Ok(evidence)
}

/// Confirms that `antiderivative` is an antiderivative of `integrand` in `variable`.
pub(crate) fn check_antiderivative(
    integrand: Expr,
    antiderivative: Expr,
    variable: Expr,
) -> Result<Check, Mismatch> {
    let derivative = crate::calculus::diff(antiderivative, variable)
        .map_err(|error| Mismatch::new(format!("differentiating the result failed ({error})")))?;
    let method = CheckMethod::Derivative;
    let evidence = residual_vanishes(derivative - integrand, method)?;
    Ok(Check::from_evidence(method, evidence))
}

/// Confirms the eigenvalues of `matrix`: each is a root of det(A − λI) (conjugate pairs with
/// i² = −1; numeric values to a relative 10⁻⁸ of the polynomial's terms), and the algebraic
/// multiplicities add up to n.
pub(crate) fn check_eigenvalues(matrix: &Matrix, eigenvalues: &[Root]) -> Result<Check, Mismatch> {
    let method = CheckMethod::CharacteristicPolynomial;
    let coefficients = matrix.charpoly_coefficients().map_err(|error| {
        Mismatch::new(format!("the characteristic polynomial failed ({error})"))
    })?;
    let n = matrix.n_rows();
    let total: u32 = eigenvalues
        .iter()
        .map(|root| {
            if matches!(root.value, RootValue::ConjugatePair { .. }) {
                2 * root.multiplicity
            } else {
                root.multiplicity
            }
        })
        .sum();
    if total as usize != n {
        return Err(Mismatch::new(format!(
            "the multiplicities add up to {total}, not to the size {n}"
        )));
    }
    // det(λI − A) = Σ cₖ λⁿ⁻ᵏ with c₀ = 1 (Berkowitz's coefficients, highest power first).
    let lambda = crate::assume::sym("verify_eigenvalue_lambda");
    let mut terms = Vec::new();
    for (index, coefficient) in coefficients.iter().enumerate() {
        terms.push(*coefficient * lambda.pow((coefficients.len() - 1 - index) as i32));
    }
    let polynomial = crate::ops::try_sum(&terms)
        .map_err(|error| Mismatch::new(format!("building det(λI − A) failed ({error})")))?;
    let mut evidence = Evidence::Exact;
    for root in eigenvalues {
        match &root.value {
            RootValue::Exact(value) => {
                let at = polynomial
                    .subs(lambda, *value)
                    .map_err(|error| Mismatch::new(error.to_string()))?;
                evidence = evidence.and(residual_vanishes(at, method).map_err(|mismatch| {
                    Mismatch::new(format!(
                        "at the eigenvalue {}: {}",
                        value.to_input(),
                        mismatch.detail
                    ))
                })?);
            }
            RootValue::ConjugatePair {
                real_part,
                imaginary_part,
            } => {
                let unit = crate::assume::sym("verify_imaginary_unit_i");
                let point = *real_part + unit * *imaginary_part;
                let at = polynomial
                    .subs(lambda, point)
                    .map_err(|error| Mismatch::new(error.to_string()))?;
                let (real, imaginary) = complex_parts(at, unit)?;
                for part in [real, imaginary] {
                    evidence =
                        evidence.and(residual_vanishes(part, method).map_err(|mismatch| {
                            Mismatch::new(format!(
                                "at the eigenvalues {} ± i·{}: {}",
                                real_part.to_input(),
                                imaginary_part.to_input(),
                                mismatch.detail
                            ))
                        })?);
                }
            }
            RootValue::Numeric { real, imaginary } => {
                check_numeric_root(&coefficients, *real, *imaginary)?;
                evidence = evidence.and(Evidence::Numeric { points: 1 });
            }
        }
    }
    Ok(Check::from_evidence(method, evidence))
}

/// The relative size of p(z) for the numeric root z = re + i·im of p = Σ cₖ zⁿ⁻ᵏ, against
/// the largest term |cₖ zⁿ⁻ᵏ|; above 10⁻⁸ it is a mismatch.
fn check_numeric_root(coefficients: &[Expr], re: f64, im: f64) -> Result<(), Mismatch> {
    let empty = std::collections::HashMap::new();
    let (mut value_re, mut value_im, mut largest) = (0.0_f64, 0.0_f64, 0.0_f64);
    let modulus = re.hypot(im);
    for (index, coefficient) in coefficients.iter().enumerate() {
        let c = coefficient.eval_f64(&empty).map_err(|error| {
            Mismatch::new(format!(
                "a coefficient of det(λI − A) has no numeric value ({error})"
            ))
        })?;
        // Horner: value = value·z + c.
        let next_re = value_re * re - value_im * im + c;
        let next_im = value_re * im + value_im * re;
        (value_re, value_im) = (next_re, next_im);
        let power = (coefficients.len() - 1 - index) as i32;
        largest = largest.max(c.abs() * modulus.powi(power));
    }
    let size = value_re.hypot(value_im);
    if size <= 1e-8 * largest.max(1.0) {
        Ok(())
    } else {
        Err(Mismatch::new(format!(
            "det(λI − A) is {size:.3e} at the numeric eigenvalue {re} + {im}i"
        )))
    }
}

/// Real and imaginary parts of a polynomial in the symbol `unit` with unit² = −1.
fn complex_parts(value: Expr, unit: Expr) -> Result<(Expr, Expr), Mismatch> {
    let fail = |error: String| {
        Mismatch::new(format!(
            "splitting into real and imaginary parts failed ({error})"
        ))
    };
    let expanded = value.expand().map_err(|error| fail(error.to_string()))?;
    let degree = expanded
        .degree(unit)
        .map_err(|error| fail(error.to_string()))?
        .unwrap_or(0);
    let (mut real, mut imaginary) = (Vec::new(), Vec::new());
    for power in 0..=degree {
        let coefficient = expanded
            .coeff(unit, power)
            .map_err(|error| fail(error.to_string()))?;
        let sign = if (power / 2) % 2 == 0 { 1 } else { -1 };
        if power % 2 == 0 {
            real.push(coefficient * sign);
        } else {
            imaginary.push(coefficient * sign);
        }
    }
    let sum = |parts: &[Expr]| crate::ops::try_sum(parts).map_err(|error| fail(error.to_string()));
    Ok((sum(&real)?, sum(&imaginary)?))
}

/// Confirms eigenvectors: each vector is non-zero and A·v − λ·v = 0.
pub(crate) fn check_eigenvectors(
    matrix: &Matrix,
    eigenvalue: Expr,
    vectors: &[Matrix],
) -> Result<Evidence, Mismatch> {
    let method = CheckMethod::EigenvectorEquation;
    let mut evidence = Evidence::Exact;
    for vector in vectors {
        if vector.is_zero() {
            return Err(Mismatch::new(format!(
                "a zero vector was given as an eigenvector of {}",
                eigenvalue.to_input()
            )));
        }
        let residual = matrix
            .try_mul(vector)
            .and_then(|product| {
                product.try_sub(
                    &vector
                        .try_scale(eigenvalue)
                        .map_err(crate::matrix::MatrixError::from)?,
                )
            })
            .map_err(|error| Mismatch::new(error.to_string()))?;
        evidence = evidence.and(residuals_vanish(residual.entries(), method)?);
    }
    Ok(evidence)
}

/// Confirms that `exponential` is e^{At} for `matrix` = A: d/dt E − A·E = 0 and E(0) = I.
pub(crate) fn check_matrix_exponential(
    matrix: &Matrix,
    exponential: &Matrix,
    t: Expr,
) -> Result<Check, Mismatch> {
    let method = CheckMethod::MatrixExponential;
    let fail = |error: String| Mismatch::new(format!("forming the residuals failed ({error})"));
    if exponential.shape() != matrix.shape() {
        return Err(Mismatch::new(format!(
            "the result is {}×{}, not {}×{}",
            exponential.n_rows(),
            exponential.n_cols(),
            matrix.n_rows(),
            matrix.n_cols()
        )));
    }
    let derivative = exponential
        .diff(t)
        .map_err(|error| fail(error.to_string()))?;
    let product = matrix
        .try_mul(exponential)
        .map_err(|error| fail(error.to_string()))?;
    let equation = derivative
        .try_sub(&product)
        .map_err(|error| fail(error.to_string()))?;
    let at_zero = exponential
        .subs(t, 0)
        .map_err(|error| fail(error.to_string()))?
        .try_sub(&Matrix::identity(matrix.n_rows()))
        .map_err(|error| fail(error.to_string()))?;
    let evidence = residuals_vanish(equation.entries(), method)?
        .and(residuals_vanish(at_zero.entries(), method)?);
    Ok(Check::from_evidence(method, evidence))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{cos, exp, matrix, sin, sym, time};

    #[test]
    fn the_checks_read_as_sentences() {
        assert_eq!(
            Check::Exact {
                method: CheckMethod::ForwardTransform
            }
            .to_string(),
            "checked: L{f} − F simplifies to 0"
        );
        assert_eq!(
            Check::Exact {
                method: CheckMethod::Derivative
            }
            .to_string(),
            "checked: d/dx ∫f dx = f exactly"
        );
        assert_eq!(
            Check::Numeric {
                method: CheckMethod::InverseTransform,
                points: 12,
                tolerance: 1e-9
            }
            .to_string(),
            "checked numerically: L⁻¹{F} − f is 0 to 1e-9 at 12 sample points"
        );
    }

    #[test]
    fn a_wrong_antiderivative_is_rejected() {
        // ∫x·e^x dx = (x − 1)e^x (by parts); (x + 1)e^x differs by 2e^x in its derivative.
        let x = sym("x");
        let integrand = x * exp(x);
        let right = check_antiderivative(integrand, (x - 1) * exp(x), x).unwrap();
        assert!(right.is_exact(), "{right}");
        let wrong = check_antiderivative(integrand, (x + 1) * exp(x), x).unwrap_err();
        assert!(wrong.detail.contains("d/dx"), "{}", wrong.detail);
    }

    #[test]
    fn a_wrong_eigenvalue_is_rejected() {
        // [[2, 1], [1, 2]]: det(λI − A) = (λ − 1)(λ − 3), so 1 and 3; 2 is not an eigenvalue.
        let a = matrix![[2, 1], [1, 2]];
        let exact = |value: i64, multiplicity| Root {
            value: RootValue::Exact(value.into()),
            multiplicity,
        };
        assert!(check_eigenvalues(&a, &[exact(1, 1), exact(3, 1)]).is_ok());
        assert!(check_eigenvalues(&a, &[exact(1, 1), exact(2, 1)]).is_err());
        // Multiplicities must add up to the size.
        assert!(check_eigenvalues(&a, &[exact(1, 1)]).is_err());
        // [[0, −2], [2, 0]] has ±2i; ±i is wrong.
        let rotation = matrix![[0, -2], [2, 0]];
        let pair = |imaginary: i64| Root {
            value: RootValue::ConjugatePair {
                real_part: Expr::zero(),
                imaginary_part: imaginary.into(),
            },
            multiplicity: 1,
        };
        assert!(check_eigenvalues(&rotation, &[pair(2)]).is_ok());
        assert!(check_eigenvalues(&rotation, &[pair(1)]).is_err());
        // A numeric value close to √2 passes for [[0, 2], [1, 0]], one far from it does not.
        let numeric = |real: f64| Root {
            value: RootValue::Numeric {
                real,
                imaginary: 0.0,
            },
            multiplicity: 1,
        };
        let root_two = matrix![[0, 2], [1, 0]];
        let good = [numeric(2f64.sqrt()), numeric(-(2f64.sqrt()))];
        assert!(!check_eigenvalues(&root_two, &good).unwrap().is_exact());
        assert!(check_eigenvalues(&root_two, &[numeric(1.5), numeric(-1.5)]).is_err());
    }

    #[test]
    fn a_wrong_eigenvector_is_rejected() {
        // A·(1, 1) = 3·(1, 1) for [[2, 1], [1, 2]]; (1, 0) is not an eigenvector, nor is 0.
        let a = matrix![[2, 1], [1, 2]];
        assert!(check_eigenvectors(&a, 3.into(), &[Matrix::column([1, 1])]).is_ok());
        assert!(check_eigenvectors(&a, 3.into(), &[Matrix::column([1, 0])]).is_err());
        assert!(check_eigenvectors(&a, 3.into(), &[Matrix::column([0, 0])]).is_err());
    }

    #[test]
    fn a_wrong_matrix_exponential_is_rejected() {
        // e^{At} for A = [[0, 1], [−1, 0]] is [[cos t, sin t], [−sin t, cos t]] (a rotation);
        // its transpose satisfies E(0) = I but not E' = A·E.
        let t = time();
        let a = matrix![[0, 1], [-1, 0]];
        let right = Matrix::from_rows(vec![vec![cos(t), sin(t)], vec![-sin(t), cos(t)]]);
        assert!(check_matrix_exponential(&a, &right, t).is_ok());
        let wrong = right.transpose();
        assert!(check_matrix_exponential(&a, &wrong, t).is_err());
        // e^{t}·I solves E' = E for A = I, but [[e^t, t], [0, e^t]] does not.
        let identity = Matrix::identity(2);
        let off = Matrix::from_rows(vec![vec![exp(t), t], vec![Expr::zero(), exp(t)]]);
        assert!(check_matrix_exponential(&identity, &off, t).is_err());
    }

    #[test]
    fn a_failed_substitution_is_no_check() {
        // x = 2 solves x + 1 = 3; x = 1 leaves the residual −1 in equation 1.
        let x = sym("x");
        let equations = [crate::eq(x + 1, 3)];
        let right = crate::solve(&equations, &[x]).unwrap();
        assert!(
            right
                .verify(&equations)
                .to_check(CheckMethod::Substitution)
                .is_ok()
        );
        let a = Matrix::from_rows(vec![vec![Expr::one()]]);
        let b = Matrix::column([3 - 1]);
        let wrong = crate::LinSolution::Unique(Matrix::column([1]));
        let detail = wrong
            .verify(&a, &b)
            .to_check(CheckMethod::LinearSystem)
            .unwrap_err();
        assert!(detail.contains("equation 1"), "{detail}");
    }
}
