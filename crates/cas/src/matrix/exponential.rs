//! The matrix exponential e^{At} in closed, real form.
//!
//! For a 2×2 matrix, Cayley–Hamilton gives e^{At} = c₀(t) I + c₁(t) A; with μ = tr A / 2 and
//! the discriminant Δ = μ² − det A of the characteristic polynomial (Moler & Van Loan,
//! "Nineteen Dubious Ways to Compute the Exponential of a Matrix", SIAM Review 45 (2003),
//! method 8 for n = 2):
//!
//! * Δ < 0, ν = √(−Δ): e^{At} = e^{μt} (cos(νt) I + sin(νt)/ν · (A − μI));
//! * Δ = 0:            e^{At} = e^{μt} (I + t (A − μI));
//! * Δ > 0, ν = √Δ:    e^{At} = e^{μt} (cosh(νt) I + sinh(νt)/ν · (A − μI)), with cosh and
//!   sinh written through exponentials.
//!
//! The sign of Δ comes from the symbols' assumptions. Larger matrices are exponentiated by
//! diagonalisation, V e^{Λt} V⁻¹, when every eigenvalue is exact and real and the eigenvectors
//! span the space.
//!
//! **Invariant:** the result is real: complex eigenvalues only ever appear as cos and sin.

use super::{Matrix, MatrixError};
use crate::expr::Expr;
use crate::ops::{cos, exp, sin, sqrt};
use crate::sign::{SignOutcome, sign_of};
use crate::verify::Verified;

impl Matrix {
    /// e^{At} for this square matrix A and the time variable `t`, confirmed as
    /// [`Matrix::expm_verified`] describes.
    pub fn expm(&self, t: Expr) -> Result<Matrix, MatrixError> {
        Ok(self.expm_verified(t)?.value)
    }

    /// e^{At} with the check it passed: d/dt e^{At} − A·e^{At} and e^{A·0} − I reduce to 0
    /// (or, where the rational normal form does not decide it, are 0 at sample points). A
    /// failure is [`MatrixError::Unverified`].
    ///
    /// ```
    /// use symlab_cas::{matrix, time};
    /// let exponential = matrix![[0, 1], [-1, 0]].expm_verified(time()).unwrap();
    /// assert!(exponential.check.to_string().starts_with("checked"));
    /// ```
    pub fn expm_verified(&self, t: Expr) -> Result<Verified<Matrix>, MatrixError> {
        let exponential = self.expm_unverified(t)?;
        let check = crate::verify::check_matrix_exponential(self, &exponential, t)
            .map_err(super::eigen::unverified("expm"))?;
        Ok(Verified {
            value: exponential,
            check,
        })
    }

    /// e^{At}, unchecked.
    fn expm_unverified(&self, t: Expr) -> Result<Matrix, MatrixError> {
        if !self.is_square() {
            return Err(MatrixError::NotSquare {
                operation: "expm",
                shape: self.shape(),
            });
        }
        match self.n_rows() {
            1 => Ok(Matrix::from_rows(vec![vec![exp(self[(0, 0)] * t)]])),
            2 => self.expm_2x2(t),
            _ => self.expm_by_diagonalisation(t),
        }
    }

    fn expm_2x2(&self, t: Expr) -> Result<Matrix, MatrixError> {
        let half_trace = (self.trace()? / 2).expand()?;
        let discriminant = (half_trace.pow(2) - self.det()?).expand()?;
        let shifted = (self.clone() - Matrix::identity(2) * half_trace).expand()?;
        let envelope = exp(half_trace * t);
        let (diagonal_part, shifted_part) = match sign_of(discriminant) {
            SignOutcome::Negative => {
                let frequency = sqrt((-discriminant).expand()?);
                (cos(frequency * t), sin(frequency * t) / frequency)
            }
            SignOutcome::Zero => (Expr::from(1), t),
            SignOutcome::Positive => {
                let rate = sqrt(discriminant);
                let (grow, decay) = (exp(rate * t), exp(-rate * t));
                ((grow + decay) / 2, (grow - decay) / (2 * rate))
            }
            _ => {
                return Err(MatrixError::NoClosedForm {
                    operation: "expm",
                    reason: format!(
                        "whether the eigenvalues are real or complex depends on the sign of {}, which the assumptions do not decide; add assumptions or substitute values",
                        discriminant.to_plain()
                    ),
                });
            }
        };
        let result = (Matrix::identity(2) * diagonal_part + shifted * shifted_part) * envelope;
        Ok(result)
    }

    fn expm_by_diagonalisation(&self, t: Expr) -> Result<Matrix, MatrixError> {
        let pairs = self.eigenvectors()?;
        let mut columns = Vec::new();
        let mut exponentials = Vec::new();
        for pair in &pairs {
            let value = match &pair.eigenvalue.value {
                crate::solve::RootValue::Exact(value) if crate::sign::is_real(*value) => {
                    Some(*value)
                }
                _ => None,
            };
            let Some(value) = value else {
                return Err(MatrixError::NoClosedForm {
                    operation: "expm",
                    reason: "a matrix larger than 2×2 is exponentiated by diagonalisation, which needs exact real eigenvalues".to_string(),
                });
            };
            for vector in &pair.eigenvectors {
                columns.push(vector.clone());
                exponentials.push(exp(value * t));
            }
        }
        if columns.len() != self.n_rows() {
            return Err(MatrixError::NoClosedForm {
                operation: "expm",
                reason: "the matrix is not diagonalisable (too few eigenvectors); only 2×2 defective matrices are supported".to_string(),
            });
        }
        let column_refs: Vec<&Matrix> = columns.iter().collect();
        let vectors = Matrix::hstack(&column_refs)?;
        let inverse = vectors.inv()?;
        Ok((vectors * Matrix::diagonal(&exponentials) * inverse).expand()?)
    }
}

#[cfg(test)]
mod tests {
    use crate::{Matrix, coord, cos, diff, exp, in_open, matrix, rat, sin, sym, time};

    /// d/dt e^{At} = A e^{At} and e^{A·0} = I: the defining properties, checked entrywise.
    fn assert_is_exponential(a: &Matrix, exponential: &Matrix) {
        let t = time();
        let n = a.n_rows();
        let derivative = exponential.map(|entry| diff(entry, t)).unwrap();
        let difference = (derivative - a.clone() * exponential.clone())
            .expand()
            .unwrap();
        for entry in difference.entries() {
            assert!(
                entry.expand().unwrap().is_zero() || entry.is_zero_numerically(),
                "d/dt e^(At) − A e^(At) has entry {}",
                entry.to_plain()
            );
        }
        let at_zero = exponential.subs(t, 0).unwrap().expand().unwrap();
        assert_eq!(at_zero, Matrix::identity(n));
        let _ = coord;
    }

    #[test]
    fn the_lab_state_matrix_gives_a_damped_rotation() {
        // ẋ₁ = x₂, ẋ₂ = −8x₁ − 4αx₂ (from ½ÿ + 2αẏ + 4y = γ): eigenvalues −2α ± i·2√(2 − α²).
        let alpha = sym("alpha").assume(in_open(0, 1));
        let a = matrix![[0, 1], [-8, -4 * alpha]];
        let t = time();
        let exponential = a.expm(t).unwrap();
        assert_is_exponential(&a, &exponential);
        // By hand: the (1,1) entry is e^{−2αt}(cos νt + 2α/ν · sin νt) with ν = 2√(2 − α²).
        let (alpha_value, time_value) = (4.0 / 7.0, 1.3);
        let nu = 2.0 * (2.0f64 - alpha_value * alpha_value).sqrt();
        let expected = (-2.0 * alpha_value * time_value).exp()
            * ((nu * time_value).cos() + 2.0 * alpha_value / nu * (nu * time_value).sin());
        let values = std::collections::HashMap::from([(alpha, alpha_value), (t, time_value)]);
        let got = exponential[(0, 0)].eval_f64(&values).unwrap();
        assert!((got - expected).abs() < 1e-12, "{got} vs {expected}");
    }

    #[test]
    fn real_and_repeated_eigenvalues_and_larger_matrices() {
        let t = time();
        // Distinct real eigenvalues −1 and −2.
        let a = matrix![[0, 1], [-2, -3]];
        assert_is_exponential(&a, &a.expm(t).unwrap());
        // A Jordan block: e^{At} = e^{−t}[[1, t], [0, 1]] (by hand).
        let jordan = matrix![[-1, 1], [0, -1]];
        let exponential = jordan.expm(t).unwrap();
        assert_eq!(
            exponential.expand().unwrap(),
            matrix![[exp(-t), t * exp(-t)], [0, exp(-t)]]
        );
        // A rotation generator: e^{At} = [[cos t, sin t], [−sin t, cos t]].
        let rotation = matrix![[0, 1], [-1, 0]];
        assert_eq!(
            rotation.expm(t).unwrap().expand().unwrap(),
            matrix![[cos(t), sin(t)], [-sin(t), cos(t)]]
        );
        // Diagonalisable 3×3 with eigenvalues 1, 2, 3.
        let triangular = matrix![[1, 1, 0], [0, 2, 1], [0, 0, 3]];
        assert_is_exponential(&triangular, &triangular.expm(t).unwrap());
        let _ = rat;
    }

    #[test]
    fn an_undecided_discriminant_is_an_error_that_says_so() {
        let k = sym("k");
        let error = matrix![[0, 1], [k, 0]].expm(time()).unwrap_err();
        assert!(
            error.to_string().contains("depends on the sign of"),
            "{error}"
        );
    }
}
