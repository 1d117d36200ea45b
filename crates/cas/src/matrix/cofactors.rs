//! Cofactors and the adjugate `adj(A)`, with `A·adj(A) = det(A)·I`: each cofactor by the
//! Berkowitz determinant of its minor ([`Matrix::adjugate`]), or all minors at once by a
//! memoised Laplace expansion that passes every minor through a caller's normal form
//! ([`Matrix::determinant_and_adjugate_by_minors`]).
//!
//! Invariant: both routes assemble the adjugate in one place, [`adjugate_from_minors`], from
//! the same definition `adj(A)[col][row] = (−1)^(row+col)·det(A without row and col)`, so they
//! agree entry by entry up to the form the normaliser chooses.

use std::collections::HashMap;

use crate::error::MathError;
use crate::expr::Expr;
use crate::matrix::berkowitz::determinant_any;
use crate::matrix::{Matrix, MatrixError};

/// The largest matrix whose minors [`Matrix::determinant_and_adjugate_by_minors`] expands:
/// there are at most C(2n, n) of them (184 756 for n = 10, 601 080 390 for n = 16).
pub const MAX_MINOR_EXPANSION_SIZE: usize = 16;

impl Matrix {
    /// The adjugate (transposed cofactor matrix), `A·adj(A) = det(A)·I`, each cofactor an
    /// expanded division-free (Berkowitz) determinant of its minor.
    ///
    /// ```
    /// use symlab_cas::{matrix, sym};
    /// let [a, b, c, d] = [sym("a"), sym("b"), sym("c"), sym("d")];
    /// let m = matrix![[a, b], [c, d]];
    /// assert_eq!(m.adjugate().unwrap(), matrix![[d, -b], [-c, a]]);
    /// ```
    pub fn adjugate(&self) -> Result<Matrix, MatrixError> {
        self.require_square("adjugate")?;
        Ok(adjugate_by_determinants(self)?)
    }

    /// `(det A, adj A)` by Laplace expansion along the first remaining row, with every minor
    /// memoised by its (row set, column set) and passed through `normalise` as soon as it is
    /// made, so intermediate expressions stay as small as that normal form keeps them; the
    /// cofactors of the adjugate share most of their minors. Meant for matrices whose entries
    /// need a normal form that `expand` does not give (trigonometric ones, say) and for sizes up
    /// to about ten; larger than [`MAX_MINOR_EXPANSION_SIZE`] is refused.
    ///
    /// ```
    /// use symlab_cas::{matrix, sym};
    /// let [a, b, c, d] = [sym("a"), sym("b"), sym("c"), sym("d")];
    /// let m = matrix![[a, b], [c, d]];
    /// let (determinant, adjugate) = m
    ///     .determinant_and_adjugate_by_minors(|minor| minor.expand())
    ///     .unwrap();
    /// assert_eq!(determinant, a * d - b * c);
    /// assert_eq!(adjugate, matrix![[d, -b], [-c, a]]);
    /// ```
    pub fn determinant_and_adjugate_by_minors(
        &self,
        normalise: impl FnMut(Expr) -> Result<Expr, MathError>,
    ) -> Result<(Expr, Matrix), MatrixError> {
        self.require_square("adjugate by minors")?;
        let n = self.n_rows();
        if n > MAX_MINOR_EXPANSION_SIZE {
            return Err(MatrixError::NoClosedForm {
                operation: "adjugate by minors",
                reason: format!(
                    "a {n}×{n} matrix has too many minors to expand (the limit is \
                     {MAX_MINOR_EXPANSION_SIZE}×{MAX_MINOR_EXPANSION_SIZE}); use adjugate()"
                ),
            });
        }
        let mut minors = MinorDeterminants {
            matrix: self,
            normalise,
            memo: HashMap::new(),
        };
        let all = (1u64 << n) - 1;
        let determinant = minors.determinant(all, all)?;
        let adjugate = if n == 1 {
            Matrix::identity(1)
        } else {
            adjugate_from_minors(n, |row, col| {
                minors.determinant(all & !(1u64 << row), all & !(1u64 << col))
            })?
        };
        Ok((determinant, adjugate))
    }
}

/// The adjugate with each cofactor by the Berkowitz determinant of its minor.
pub(crate) fn adjugate_by_determinants(matrix: &Matrix) -> Result<Matrix, MathError> {
    let n = matrix.n_rows();
    if n == 1 {
        return Ok(Matrix::identity(1));
    }
    adjugate_from_minors(n, |row, col| {
        let keep_rows: Vec<usize> = (0..n).filter(|&r| r != row).collect();
        let keep_cols: Vec<usize> = (0..n).filter(|&c| c != col).collect();
        let minor = matrix
            .select(&keep_rows, &keep_cols)
            .unwrap_or_else(|| Matrix::zeros(n - 1, n - 1));
        determinant_any(&minor)
    })
}

/// The adjugate of an n×n matrix (n ≥ 2) from its minors: `adj(A)[col][row] =
/// (−1)^(row+col)·minor_determinant(row, col)`, the last the determinant of A without that row
/// and column.
fn adjugate_from_minors(
    n: usize,
    mut minor_determinant: impl FnMut(usize, usize) -> Result<Expr, MathError>,
) -> Result<Matrix, MathError> {
    let mut entries = vec![Expr::zero(); n * n];
    for row in 0..n {
        for col in 0..n {
            let minor = minor_determinant(row, col)?;
            entries[col * n + row] = if (row + col) % 2 == 0 {
                minor
            } else {
                minor.try_mul(Expr::integer(-1))?
            };
        }
    }
    let rows: Vec<Vec<Expr>> = entries.chunks(n).map(<[Expr]>::to_vec).collect();
    Ok(Matrix::from_rows(rows))
}

/// Determinants of the minors of one square matrix, memoised by (row set, column set).
struct MinorDeterminants<'matrix, Normalise> {
    matrix: &'matrix Matrix,
    normalise: Normalise,
    memo: HashMap<(u64, u64), Expr>,
}

impl<Normalise: FnMut(Expr) -> Result<Expr, MathError>> MinorDeterminants<'_, Normalise> {
    /// The determinant of the submatrix with the rows and columns whose bits are set (as
    /// many of each), by Laplace expansion along its first row.
    fn determinant(&mut self, rows: u64, cols: u64) -> Result<Expr, MathError> {
        if rows == 0 {
            return Ok(Expr::one());
        }
        if let Some(&known) = self.memo.get(&(rows, cols)) {
            return Ok(known);
        }
        let n = self.matrix.n_rows();
        let first_row = rows.trailing_zeros() as usize;
        let remaining_rows = rows & !(1u64 << first_row);
        let mut terms = Vec::new();
        let mut sign = 1;
        for col in (0..n).filter(|&c| cols >> c & 1 == 1) {
            let entry = self.matrix[(first_row, col)];
            if !entry.is_zero() {
                let minor = self.determinant(remaining_rows, cols & !(1u64 << col))?;
                terms.push(entry.try_mul(minor)?.try_mul(Expr::integer(sign))?);
            }
            sign = -sign;
        }
        let value = (self.normalise)(crate::ops::try_sum(&terms)?)?;
        self.memo.insert((rows, cols), value);
        Ok(value)
    }
}

#[cfg(test)]
mod tests {
    use crate::{Matrix, cos, matrix, sin, sym};

    /// A 3×3 matrix with a zero entry and trigonometric entries: both routes give the
    /// adjugate that a hand cofactor expansion gives, and `A·adj(A) = det(A)·I`.
    #[test]
    fn both_adjugates_agree_with_a_hand_expansion_and_invert_up_to_the_determinant() {
        let [a, b, c] = [sym("a"), sym("b"), sym("c")];
        let m = matrix![[c, cos(a), 0], [sin(b), 1, a], [0, b, 2]];
        // Cofactors by hand: C₁₁ = 2 − a·b, C₁₂ = −2·sin b, C₁₃ = b·sin b, C₂₁ = −2·cos a,
        // C₂₂ = 2c, C₂₃ = −b·c, C₃₁ = a·cos a, C₃₂ = −a·c, C₃₃ = c − cos a·sin b.
        let by_hand = matrix![
            [2 - a * b, -2 * cos(a), a * cos(a)],
            [-2 * sin(b), 2 * c, -a * c],
            [b * sin(b), -b * c, c - cos(a) * sin(b)]
        ];
        let by_determinants = m.adjugate().unwrap().map(|entry| entry.expand()).unwrap();
        let (determinant, by_minors) = m
            .determinant_and_adjugate_by_minors(|minor| minor.expand())
            .unwrap();
        let by_minors = by_minors.map(|entry| entry.expand()).unwrap();
        assert_eq!(
            by_determinants,
            by_hand.map(|entry| entry.expand()).unwrap()
        );
        assert_eq!(by_minors, by_determinants);
        // det = c·C₁₁ + cos a·C₁₂ = c(2 − a·b) − 2·cos a·sin b.
        assert_eq!(
            determinant,
            (c * (2 - a * b) - 2 * cos(a) * sin(b)).expand().unwrap()
        );
        let product = (&m * &by_minors).map(|entry| entry.expand()).unwrap();
        assert_eq!(product, Matrix::identity(3).try_scale(determinant).unwrap());
    }

    #[test]
    fn a_matrix_that_is_not_square_or_too_large_is_refused() {
        let x = sym("x");
        assert!(matches!(
            matrix![[x, 1, 2]].adjugate(),
            Err(crate::MatrixError::NotSquare { .. })
        ));
        let large = Matrix::identity(super::MAX_MINOR_EXPANSION_SIZE + 1);
        assert!(matches!(
            large.determinant_and_adjugate_by_minors(Ok),
            Err(crate::MatrixError::NoClosedForm { .. })
        ));
        assert_eq!(
            Matrix::identity(1)
                .determinant_and_adjugate_by_minors(Ok)
                .unwrap(),
            (crate::Expr::one(), Matrix::identity(1))
        );
    }
}
