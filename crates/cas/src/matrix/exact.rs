//! Exact linear algebra over Q for matrices whose entries are all exact rational numbers:
//! the Bareiss determinant, incremental row elimination (rank and pivots) and Gauss–Jordan
//! solving of a nonsingular block.
//!
//! Invariant: every operation is exact rational arithmetic; a division is only ever by a
//! pivot that was tested to be non-zero, so nothing here can fail or round.

use symlab_poly::Rational;

use crate::expr::Expr;
use crate::matrix::Matrix;

/// A dense row-major matrix of rationals, the working form of an exact numeric [`Matrix`].
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct RationalMatrix {
    pub(crate) n_rows: usize,
    pub(crate) n_cols: usize,
    pub(crate) entries: Vec<Rational>,
}

impl RationalMatrix {
    /// The rational form of `matrix`, or `None` if an entry is not an exact number.
    pub(crate) fn from_matrix(matrix: &Matrix) -> Option<RationalMatrix> {
        let entries = matrix
            .entries()
            .iter()
            .map(|entry| entry.as_rational().cloned())
            .collect::<Option<Vec<_>>>()?;
        Some(RationalMatrix {
            n_rows: matrix.n_rows(),
            n_cols: matrix.n_cols(),
            entries,
        })
    }

    pub(crate) fn to_matrix(&self) -> Matrix {
        Matrix::from_fn(self.n_rows, self.n_cols, |row, col| {
            Expr::rational(self.entries[row * self.n_cols + col].clone())
        })
    }

    fn row(&self, row: usize) -> &[Rational] {
        &self.entries[row * self.n_cols..(row + 1) * self.n_cols]
    }

    /// The determinant of a square matrix by fraction-free elimination (E. H. Bareiss,
    /// "Sylvester's identity and multistep integer-preserving Gaussian elimination",
    /// Math. Comp. 22 (1968) 565–578): step k replaces `a_ij` by
    /// `(a_kk·a_ij − a_ik·a_kj) / a_(k−1)(k−1)`, a division that is exact for integer
    /// matrices, so intermediate entries stay minors of the input and never blow up.
    pub(crate) fn bareiss_determinant(&self) -> Rational {
        let n = self.n_rows;
        let mut work: Vec<Vec<Rational>> = (0..n).map(|row| self.row(row).to_vec()).collect();
        let mut previous_pivot = Rational::one();
        let mut negate = false;
        for k in 0..n {
            if work[k][k].is_zero() {
                let Some(swap) = (k + 1..n).find(|&row| !work[row][k].is_zero()) else {
                    return Rational::zero();
                };
                work.swap(k, swap);
                negate = !negate;
            }
            for i in k + 1..n {
                for j in k + 1..n {
                    let numerator = &work[k][k] * &work[i][j] - &work[i][k] * &work[k][j];
                    work[i][j] = numerator
                        .checked_div(&previous_pivot)
                        .unwrap_or_else(Rational::zero);
                }
                work[i][k] = Rational::zero();
            }
            previous_pivot = work[k][k].clone();
        }
        let determinant = if n == 0 {
            Rational::one()
        } else {
            work[n - 1][n - 1].clone()
        };
        if negate { -determinant } else { determinant }
    }

    /// Rows taken one at a time, each reduced against the independent rows found before it
    /// (Gaussian elimination, processed row by row): the result lists, in order, each row
    /// that is independent of the earlier ones with its pivot column, and the first row that
    /// reduces to a row whose only non-zero entry is in `stop_column` (if given).
    pub(crate) fn incremental_pivots(&self, stop_column: Option<usize>) -> IncrementalPivots {
        let mut basis: Vec<(Vec<Rational>, usize)> = Vec::new();
        let mut result = IncrementalPivots::default();
        for row_index in 0..self.n_rows {
            let mut row = self.row(row_index).to_vec();
            for (basis_row, pivot) in &basis {
                if row[*pivot].is_zero() {
                    continue;
                }
                let factor = row[*pivot]
                    .checked_div(&basis_row[*pivot])
                    .unwrap_or_else(Rational::zero);
                for (entry, basis_entry) in row.iter_mut().zip(basis_row) {
                    *entry -= &factor * basis_entry;
                }
            }
            if let Some(pivot) = row.iter().position(|entry| !entry.is_zero()) {
                if Some(pivot) == stop_column && result.first_dependent_contradiction.is_none() {
                    result.first_dependent_contradiction = Some(row_index);
                }
                result.independent_rows.push((row_index, pivot));
                basis.push((row, pivot));
            }
        }
        result
    }

    /// `B⁻¹·U` for a nonsingular square `self = B` by Gauss–Jordan elimination on `[B | U]`,
    /// or `None` if `B` turns out singular.
    pub(crate) fn solve_block(&self, right_hand_sides: &RationalMatrix) -> Option<RationalMatrix> {
        let n = self.n_rows;
        let width = n + right_hand_sides.n_cols;
        let mut work: Vec<Vec<Rational>> = (0..n)
            .map(|row| {
                let mut combined = self.row(row).to_vec();
                combined.extend_from_slice(right_hand_sides.row(row));
                combined
            })
            .collect();
        for col in 0..n {
            let pivot_row = (col..n).find(|&row| !work[row][col].is_zero())?;
            work.swap(col, pivot_row);
            let pivot = work[col][col].clone();
            for entry in work[col].iter_mut() {
                *entry = entry.checked_div(&pivot)?;
            }
            let pivot_line = work[col].clone();
            for (row, line) in work.iter_mut().enumerate() {
                if row == col || line[col].is_zero() {
                    continue;
                }
                let factor = line[col].clone();
                for (entry, pivot_entry) in line.iter_mut().zip(&pivot_line) {
                    *entry -= &factor * pivot_entry;
                }
            }
        }
        let entries = work
            .into_iter()
            .flat_map(|line| line.into_iter().skip(n).take(width - n))
            .collect();
        Some(RationalMatrix {
            n_rows: n,
            n_cols: right_hand_sides.n_cols,
            entries,
        })
    }
}

/// What [`RationalMatrix::incremental_pivots`] (and its symbolic twin) found.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub(crate) struct IncrementalPivots {
    /// `(original row index, pivot column)` of each independent row, in row order.
    pub(crate) independent_rows: Vec<(usize, usize)>,
    /// The first row whose reduced form is non-zero only in the stop column.
    pub(crate) first_dependent_contradiction: Option<usize>,
}
