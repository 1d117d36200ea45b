//! Vector calculus in Cartesian coordinates: `gradient`, `hessian`, `divergence`, `curl`
//! (MATLAB's names and shapes), built on `diff` beside the matrix module's `jacobian`.
//!
//! Invariant: every entry is an exact derivative (no simplification beyond the canonical
//! form), and shapes are MATLAB's: the gradient and the curl are column vectors, the Hessian
//! is the symmetric n×n matrix `∂²f/∂xᵢ∂xⱼ`; a field whose length does not match the
//! variables is a [`MatrixError::ShapeMismatch`].

use crate::calculus::diff;
use crate::expr::Expr;
use crate::matrix::{Matrix, MatrixError};

/// The gradient `∇f` as a column vector `[∂f/∂x₁; …; ∂f/∂xₙ]` (MATLAB's `gradient(f, v)`).
///
/// ```
/// use symlab_cas::{gradient, sym, Matrix};
/// let [x, y] = [sym("x"), sym("y")];
/// assert_eq!(gradient(x.pow(2) * y, &[x, y]).unwrap(), Matrix::column([2 * x * y, x.pow(2)]));
/// ```
pub fn gradient(f: Expr, variables: &[Expr]) -> Result<Matrix, MatrixError> {
    let entries = variables
        .iter()
        .map(|&variable| diff(f, variable))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Matrix::column(entries))
}

/// The Hessian `[∂²f/∂xᵢ∂xⱼ]` (MATLAB's `hessian(f, v)`), the Jacobian of the gradient.
///
/// ```
/// use symlab_cas::{hessian, matrix, sym};
/// let [x, y] = [sym("x"), sym("y")];
/// assert_eq!(hessian(x.pow(3) * y, &[x, y]).unwrap(), matrix![[6 * x * y, 3 * x.pow(2)], [3 * x.pow(2), 0]]);
/// ```
pub fn hessian(f: Expr, variables: &[Expr]) -> Result<Matrix, MatrixError> {
    let first: Vec<Expr> = variables
        .iter()
        .map(|&variable| diff(f, variable))
        .collect::<Result<Vec<_>, _>>()?;
    crate::matrix::jacobian(&first, variables)
}

/// The divergence `Σ ∂Fᵢ/∂xᵢ` of the field `F` (MATLAB's `divergence(V, X)`).
///
/// ```
/// use symlab_cas::{divergence, sym};
/// let [x, y, z] = [sym("x"), sym("y"), sym("z")];
/// assert_eq!(divergence(&[x * y, y * z, z * x], &[x, y, z]).unwrap(), x + y + z);
/// ```
pub fn divergence(field: &[Expr], variables: &[Expr]) -> Result<Expr, MatrixError> {
    check_lengths("divergence", field, variables)?;
    let mut terms = Vec::with_capacity(field.len());
    for (&component, &variable) in field.iter().zip(variables) {
        terms.push(diff(component, variable)?);
    }
    Ok(crate::ops::try_sum(&terms)?)
}

/// The curl `∇ × F` of a 3-D field as a column vector (MATLAB's `curl(V, X)`).
///
/// ```
/// use symlab_cas::{curl, sym, Matrix};
/// let [x, y, z] = [sym("x"), sym("y"), sym("z")];
/// // The rotation field (−y, x, 0) has curl (0, 0, 2).
/// assert_eq!(curl(&[-y, x, 0.into()], &[x, y, z]).unwrap(), Matrix::column([0, 0, 2]));
/// ```
pub fn curl(field: &[Expr], variables: &[Expr]) -> Result<Matrix, MatrixError> {
    check_lengths("curl", field, variables)?;
    if field.len() != 3 {
        return Err(MatrixError::ShapeMismatch {
            operation: "curl (a field of three components in three variables)",
            left: (field.len(), 1),
            right: (3, 1),
        });
    }
    let d = |component: usize, variable: usize| diff(field[component], variables[variable]);
    Ok(Matrix::column([
        d(2, 1)? - d(1, 2)?,
        d(0, 2)? - d(2, 0)?,
        d(1, 0)? - d(0, 1)?,
    ]))
}

fn check_lengths(
    operation: &'static str,
    field: &[Expr],
    variables: &[Expr],
) -> Result<(), MatrixError> {
    if field.len() == variables.len() {
        Ok(())
    } else {
        Err(MatrixError::ShapeMismatch {
            operation,
            left: (field.len(), 1),
            right: (variables.len(), 1),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assume::sym;
    use crate::ops::{cos, exp, sin};

    #[test]
    fn the_curl_of_a_gradient_and_the_divergence_of_a_curl_vanish() {
        let [x, y, z] = [sym("x"), sym("y"), sym("z")];
        let variables = [x, y, z];
        let potentials = [
            x * y * z,
            sin(x) * exp(y) + z.pow(3),
            cos(x * y) / (1 + z.pow(2)),
        ];
        for potential in potentials {
            let grad = gradient(potential, &variables).unwrap();
            let rotation = curl(grad.entries(), &variables).unwrap();
            assert!(
                rotation.simplify().unwrap().is_zero(),
                "curl grad {potential:?}"
            );
            let field = [x * y.pow(2), potential, sin(z) * x];
            let rotation = curl(&field, &variables).unwrap();
            let div = divergence(rotation.entries(), &variables).unwrap();
            assert!(
                crate::simplify::simplify(div).unwrap().is_zero(),
                "div curl {field:?}"
            );
            // The Hessian is symmetric and equals the Jacobian of the gradient.
            let hess = hessian(potential, &variables).unwrap();
            assert_eq!(hess, hess.transpose());
            assert_eq!(
                hess,
                crate::matrix::jacobian(grad.entries(), &variables).unwrap()
            );
        }
    }

    #[test]
    fn mismatched_lengths_are_errors() {
        let [x, y] = [sym("x"), sym("y")];
        assert!(matches!(
            divergence(&[x, y], &[x]),
            Err(MatrixError::ShapeMismatch { .. })
        ));
        assert!(matches!(
            curl(&[x, y], &[x, y]),
            Err(MatrixError::ShapeMismatch { .. })
        ));
    }
}
