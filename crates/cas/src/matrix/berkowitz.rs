//! Division-free determinant and characteristic polynomial for matrices with symbolic
//! entries, by Berkowitz's algorithm (the adjugate's cofactors use it, in `cofactors.rs`).
//!
//! Invariant: nothing here divides. Every intermediate value is a sum of products of the
//! entries, kept expanded, so a determinant of polynomial entries is a polynomial and no
//! denominator can appear that the matrix did not already contain.
//!
//! S. J. Berkowitz, "On computing the determinant in small parallel time using a small number
//! of processors", Information Processing Letters 18 (1984) 147–150. The coefficient vector of
//! `det(λI − A)` is a product of Toeplitz matrices built from the partition
//! `A = [[a, R], [C, A₁]]`: the first column of the factor for `A` is
//! `1, −a, −R·C, −R·A₁·C, …, −R·A₁ⁿ⁻²·C`, and it multiplies the vector of `A₁`.

use crate::error::MathError;
use crate::expr::Expr;
use crate::matrix::Matrix;
use crate::ops::try_sum;

/// The coefficients `[1, c₁, …, cₙ]` of `det(λI − A) = λⁿ + c₁λⁿ⁻¹ + … + cₙ`, each expanded.
pub(crate) fn charpoly_coefficients(matrix: &Matrix) -> Result<Vec<Expr>, MathError> {
    let n = matrix.n_rows();
    let mut coefficients = vec![Expr::one()];
    // Work from the bottom-right 1×1 block up to the whole matrix.
    for k in (0..n).rev() {
        let size = n - k - 1;
        let diagonal = matrix[(k, k)];
        let row_part: Vec<Expr> = (k + 1..n).map(|col| matrix[(k, col)]).collect();
        let mut power_times_column: Vec<Expr> = (k + 1..n).map(|row| matrix[(row, k)]).collect();
        let mut toeplitz_column = Vec::with_capacity(size + 2);
        toeplitz_column.push(Expr::one());
        toeplitz_column.push(diagonal.try_mul(Expr::integer(-1))?);
        for step in 0..size {
            let product = dot(&row_part, &power_times_column)?;
            toeplitz_column.push(product.try_mul(Expr::integer(-1))?.expand()?);
            if step + 1 < size {
                power_times_column = (0..size)
                    .map(|row| {
                        let block_row: Vec<Expr> = (0..size)
                            .map(|col| matrix[(k + 1 + row, k + 1 + col)])
                            .collect();
                        dot(&block_row, &power_times_column).and_then(Expr::expand)
                    })
                    .collect::<Result<_, _>>()?;
            }
        }
        // New vector = T · old, T lower-triangular Toeplitz of size (size+2)×(size+1).
        let mut next = Vec::with_capacity(size + 2);
        for i in 0..size + 2 {
            let mut terms = Vec::new();
            for (j, coefficient) in coefficients.iter().enumerate().take(i + 1) {
                terms.push(toeplitz_column[i - j].try_mul(*coefficient)?);
            }
            next.push(try_sum(&terms)?.expand()?);
        }
        coefficients = next;
    }
    Ok(coefficients)
}

/// The determinant, `(−1)ⁿ·cₙ` from [`charpoly_coefficients`].
pub(crate) fn determinant(matrix: &Matrix) -> Result<Expr, MathError> {
    let n = matrix.n_rows();
    let coefficients = charpoly_coefficients(matrix)?;
    let last = coefficients[n];
    if n.is_multiple_of(2) {
        Ok(last)
    } else {
        last.try_mul(Expr::integer(-1))?.expand()
    }
}

/// The determinant of a square matrix: Bareiss for exact numbers, Berkowitz otherwise.
pub(crate) fn determinant_any(matrix: &Matrix) -> Result<Expr, MathError> {
    match crate::matrix::exact::RationalMatrix::from_matrix(matrix) {
        Some(exact) => Ok(Expr::rational(exact.bareiss_determinant())),
        None => determinant(matrix),
    }
}

fn dot(left: &[Expr], right: &[Expr]) -> Result<Expr, MathError> {
    let products = left
        .iter()
        .zip(right)
        .map(|(&a, &b)| a.try_mul(b))
        .collect::<Result<Vec<_>, _>>()?;
    try_sum(&products)
}
