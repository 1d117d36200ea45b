//! Substituting a solution back: [`Verification`] and the `verify` methods.
//!
//! Invariant: `HoldsExactly` is claimed only when every residual, multiplied by the
//! solution's denominators, expands to exact zero; a residual that only vanishes at the
//! numeric spot check's sample points is reported as `HoldsNumerically`, never as exact.

use crate::error::MathError;
use crate::expr::Expr;
use crate::matrix::Matrix;
use crate::solve::{LinSolution, LinearSystemAnalysis};
use crate::spot_check::SpotCheck;
use crate::verify::{Check, CheckMethod};

/// The result of substituting a solution back into its equations.
#[derive(Clone, Debug, PartialEq)]
pub enum Verification {
    /// Every equation holds exactly (its residual expands to zero).
    HoldsExactly,
    /// Every residual is zero at all sample points of the numeric spot check, but did not
    /// expand to zero (evidence, not proof).
    HoldsNumerically {
        /// How many sample points were evaluated.
        points: usize,
    },
    /// An equation does not hold.
    Fails {
        /// The 0-based index of the equation (row).
        equation: usize,
        /// Its residual `lhs − rhs` after substitution.
        residual: Expr,
    },
}

impl Verification {
    /// True if every equation holds, exactly or numerically.
    pub fn holds(&self) -> bool {
        !matches!(self, Verification::Fails { .. })
    }

    /// True if every equation holds exactly.
    pub fn holds_exactly(&self) -> bool {
        matches!(self, Verification::HoldsExactly)
    }

    /// The shared [`Check`] of a verification that holds (with `method`, what was compared),
    /// or for a failure a sentence naming the equation and its residual.
    pub fn to_check(&self, method: CheckMethod) -> Result<Check, String> {
        match self {
            Verification::HoldsExactly => Ok(Check::Exact { method }),
            Verification::HoldsNumerically { points } => Ok(Check::Numeric {
                method,
                points: *points,
                tolerance: crate::spot_check::TOLERANCE,
            }),
            Verification::Fails { equation, residual } => Err(format!(
                "substituted back, equation {} leaves the residual {}",
                equation + 1,
                residual.to_input()
            )),
        }
    }

    /// The weaker of two verifications (a failure wins, then a numeric check).
    pub(crate) fn and(self, other: Verification) -> Verification {
        match (self, other) {
            (failure @ Verification::Fails { .. }, _)
            | (_, failure @ Verification::Fails { .. }) => failure,
            (
                Verification::HoldsNumerically { points: first },
                Verification::HoldsNumerically { points: second },
            ) => Verification::HoldsNumerically {
                points: first.min(second),
            },
            (Verification::HoldsNumerically { points }, _)
            | (_, Verification::HoldsNumerically { points }) => {
                Verification::HoldsNumerically { points }
            }
            _ => Verification::HoldsExactly,
        }
    }
}

/// Checks that every residual is zero; `denominators_of` are the values whose denominators
/// are multiplied in before expanding (the solution entries).
pub(crate) fn check_residuals(
    residuals: &[Expr],
    denominators_of: &[Expr],
) -> Result<Verification, MathError> {
    let mut denominators: Vec<Expr> = Vec::new();
    for &value in denominators_of {
        let denominator = value.denom();
        if !denominator.is_number() && !denominators.contains(&denominator) {
            denominators.push(denominator);
        }
    }
    let common = crate::ops::try_product(&denominators)?;
    let mut result = Verification::HoldsExactly;
    for (equation, &residual) in residuals.iter().enumerate() {
        let cleared = multiply_term_by_term(residual, common)?.expand()?;
        if cleared.is_zero() {
            continue;
        }
        let expanded = residual.expand()?;
        if expanded.is_zero() {
            continue;
        }
        match expanded.spot_check_zero() {
            SpotCheck::NumericallyZero { points } => {
                result = result.and(Verification::HoldsNumerically { points });
            }
            _ => {
                return Ok(Verification::Fails {
                    equation,
                    residual: expanded,
                });
            }
        }
    }
    Ok(result)
}

/// `value · factor` with the factor multiplied into each term of a sum separately, so that a
/// term `n·D⁻¹` meets `D` as the same base and cancels before anything is expanded
/// (expanding `(Σ terms)·D` first would distribute `D` and lose the cancellation).
fn multiply_term_by_term(value: Expr, factor: Expr) -> Result<Expr, MathError> {
    match value.view() {
        crate::expr::View::Add { constant, terms } => {
            let mut products = vec![Expr::number(constant.clone()).try_mul(factor)?];
            for term in terms {
                products.push(crate::ops::try_product(&[
                    term.coefficient,
                    term.rest,
                    factor,
                ])?);
            }
            crate::ops::try_sum(&products)
        }
        _ => value.try_mul(factor),
    }
}

/// The residuals `A·x − b`, row by row.
pub(crate) fn matrix_residuals(
    a: &Matrix,
    x: &Matrix,
    b: &Matrix,
) -> Result<Vec<Expr>, crate::matrix::MatrixError> {
    Ok(a.try_mul(x)?.try_sub(b)?.entries().to_vec())
}

impl LinearSystemAnalysis {
    /// Substitutes the solution into `A·x = b`: the unique solution, or for a family the
    /// particular solution (`A·p = b`) and every nullspace vector (`A·v = 0`); for "no
    /// solution" the certificate (`y·A = 0`, `y·b ≠ 0`).
    pub fn verify(&self, a: &Matrix, b: &Matrix) -> Verification {
        self.solution.verify(a, b)
    }
}

impl LinSolution {
    /// See [`LinearSystemAnalysis::verify`]. A shape that does not fit is a failure of
    /// equation 0.
    pub fn verify(&self, a: &Matrix, b: &Matrix) -> Verification {
        self.try_verify(a, b).unwrap_or(Verification::Fails {
            equation: 0,
            residual: Expr::one(),
        })
    }

    fn try_verify(
        &self,
        a: &Matrix,
        b: &Matrix,
    ) -> Result<Verification, crate::matrix::MatrixError> {
        match self {
            LinSolution::Unique(x) => {
                Ok(check_residuals(&matrix_residuals(a, x, b)?, x.entries())?)
            }
            LinSolution::Infinite {
                particular,
                nullspace_basis,
                ..
            } => {
                let mut result =
                    check_residuals(&matrix_residuals(a, particular, b)?, particular.entries())?;
                let zero = Matrix::zeros(b.n_rows(), 1);
                for vector in nullspace_basis {
                    result = result.and(check_residuals(
                        &matrix_residuals(a, vector, &zero)?,
                        vector.entries(),
                    )?);
                }
                Ok(result)
            }
            LinSolution::None { certificate, .. } => {
                let combination = certificate.try_mul(a)?;
                let mut result = check_residuals(combination.entries(), certificate.entries())?;
                let value = certificate.try_mul(b)?.entries()[0];
                if value.expand()?.is_zero() {
                    result = Verification::Fails {
                        equation: 0,
                        residual: value,
                    };
                }
                Ok(result)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Verification;

    #[test]
    fn two_numeric_verifications_report_the_fewest_points() {
        // Equations checked at 12 and at 9 points are backed by 9 points each.
        let twelve = Verification::HoldsNumerically { points: 12 };
        let nine = Verification::HoldsNumerically { points: 9 };
        assert_eq!(twelve.clone().and(nine.clone()), nine);
        assert_eq!(nine.clone().and(twelve), nine);
        assert_eq!(Verification::HoldsExactly.and(nine.clone()), nine);
    }
}
