//! Rank, pivots, reduced row echelon form, nullspace, determinant and inverse.
//!
//! Invariant: no result divides by anything but the determinant of one pivot block. The
//! pivot structure (which rows are independent, which columns hold pivots) is found by
//! elimination — exact rational Gaussian elimination for exact numeric matrices, division-free
//! (cross-multiplying) elimination for symbolic ones — and every value is then obtained from
//! the nonsingular pivot block `B = A[pivot rows, pivot columns]` as `B⁻¹·U`: by Gauss–Jordan
//! over Q for numbers, and as `adj(B)·U / det(B)` (Cramer's rule, adjugate and determinant from
//! Berkowitz's division-free algorithm) for symbols. So a symbolic answer has `det(B)` as its
//! only denominator and never divides by an entry that merely happened to be chosen as a pivot.
//!
//! The rank of a symbolic matrix is its rank over the field of rational functions of its
//! symbols ("generic rank"): an entry counts as zero when it expands to zero, or when it
//! expands to something non-zero that vanishes at every sample point of the numeric spot
//! check (identities such as sin² + cos² = 1 that expansion alone does not see).

use crate::error::MathError;
use symlab_poly::Rational;

use crate::expr::{Expr, View};
use crate::matrix::exact::{IncrementalPivots, RationalMatrix};
use crate::matrix::{Matrix, MatrixError};
use crate::matrix::{berkowitz, cofactors};

/// Which rows of a matrix are independent and which columns hold the pivots.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PivotStructure {
    /// The rank.
    pub rank: usize,
    /// The pivot columns, ascending (the columns of the leading ones of the rref).
    pub pivot_columns: Vec<usize>,
    /// Rows that are independent of the rows above them, ascending; `rank` of them.
    pub independent_rows: Vec<usize>,
}

/// The reduced row echelon form with its pivot columns, as MATLAB's `[R, p] = rref(A)`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RowEchelon {
    /// The reduced row echelon form.
    pub matrix: Matrix,
    /// The pivot columns, ascending (0-based).
    pub pivot_columns: Vec<usize>,
}

/// True if `value` is zero: it expands to zero, or it vanishes at every sample point of the
/// numeric spot check (see the module documentation).
pub(crate) fn is_zero_entry(value: Expr) -> Result<bool, MathError> {
    let expanded = value.expand()?;
    if let Some(number) = expanded.as_number() {
        return Ok(number.is_zero());
    }
    Ok(expanded.is_zero_numerically())
}

/// Division-free incremental elimination for symbolic matrices: each row is reduced against
/// the independent rows before it by `row ← p·row − c·basis_row`, with `p` the basis row's
/// pivot and `c` the row's entry in the pivot column.
fn symbolic_incremental_pivots(
    matrix: &Matrix,
    stop_column: Option<usize>,
) -> Result<IncrementalPivots, MathError> {
    let mut basis: Vec<(Vec<Expr>, usize)> = Vec::new();
    let mut result = IncrementalPivots::default();
    for row_index in 0..matrix.n_rows() {
        let mut row: Vec<Expr> = matrix
            .row_slice(row_index)
            .iter()
            .map(|entry| entry.expand())
            .collect::<Result<_, _>>()?;
        for (basis_row, pivot) in &basis {
            let entry = row[*pivot];
            if is_zero_entry(entry)? {
                continue;
            }
            let pivot_value = basis_row[*pivot];
            row = row
                .iter()
                .zip(basis_row)
                .map(|(&value, &basis_value)| {
                    pivot_value
                        .try_mul(value)?
                        .try_sub(entry.try_mul(basis_value)?)?
                        .expand()
                })
                .collect::<Result<_, _>>()?;
        }
        let mut pivot = None;
        for (col, &value) in row.iter().enumerate() {
            if !is_zero_entry(value)? {
                pivot = Some(col);
                break;
            }
        }
        if let Some(pivot) = pivot {
            if Some(pivot) == stop_column && result.first_dependent_contradiction.is_none() {
                result.first_dependent_contradiction = Some(row_index);
            }
            result.independent_rows.push((row_index, pivot));
            basis.push((row, pivot));
        }
    }
    Ok(result)
}

/// Incremental pivots by the exact or the symbolic method.
pub(crate) fn incremental_pivots(
    matrix: &Matrix,
    stop_column: Option<usize>,
) -> Result<IncrementalPivots, MathError> {
    match RationalMatrix::from_matrix(matrix) {
        Some(exact) => Ok(exact.incremental_pivots(stop_column)),
        None => symbolic_incremental_pivots(matrix, stop_column),
    }
}

/// `B⁻¹·U` for a square `block = B`: Gauss–Jordan over Q for exact numbers, otherwise
/// `adj(B)·U / det(B)` with `det(B)` the one denominator. An error if `B` is singular.
pub(crate) fn solve_with_block(
    block: &Matrix,
    right_hand_sides: &Matrix,
) -> Result<Matrix, MatrixError> {
    if let (Some(exact_block), Some(exact_rhs)) = (
        RationalMatrix::from_matrix(block),
        RationalMatrix::from_matrix(right_hand_sides),
    ) {
        return match exact_block.solve_block(&exact_rhs) {
            Some(solution) => Ok(solution.to_matrix()),
            None => Err(MatrixError::Singular {
                size: block.n_rows(),
                rank: block.rank()?,
            }),
        };
    }
    let determinant = berkowitz::determinant_any(block)?;
    if is_zero_entry(determinant)? {
        return Err(MatrixError::Singular {
            size: block.n_rows(),
            rank: block.rank()?,
        });
    }
    let numerators = cofactors::adjugate_by_determinants(block)?.try_mul(right_hand_sides)?;
    Ok(numerators.map(|numerator| over_determinant(numerator, determinant))?)
}

/// `numerator / determinant` with the numerator expanded; a numeric determinant is folded in.
/// For a symbolic determinant, the common rational content of numerator and determinant is
/// divided out and the determinant's sign made positive (`2/(−2a − 2) → −1/(a + 1)`): only
/// numbers are moved, so the denominator is still `det` up to a numeric factor.
pub(crate) fn over_determinant(numerator: Expr, determinant: Expr) -> Result<Expr, MathError> {
    let numerator = numerator.expand()?;
    if numerator.is_zero() {
        return Ok(numerator);
    }
    if determinant.is_number() {
        return numerator.try_div(determinant)?.expand();
    }
    let content = numeric_content(numerator).gcd(&numeric_content(determinant));
    let sign = if crate::canonical::looks_negative(determinant) {
        -Rational::one()
    } else {
        Rational::one()
    };
    let scale = match (sign * Rational::one()).checked_div(&content) {
        Some(scale) if !content.is_zero() => Expr::rational(scale),
        _ => Expr::one(),
    };
    if scale.is_one() {
        return numerator.try_div(determinant);
    }
    let numerator = numerator.try_mul(scale)?.expand()?;
    let determinant = determinant.try_mul(scale)?.expand()?;
    numerator.try_div(determinant)
}

/// The gcd of the numeric coefficients of an expanded expression (its terms' coefficients
/// and constant for a sum, the coefficient for a product, the value for a number, else 1).
pub(crate) fn numeric_content(value: Expr) -> Rational {
    let number_of = |expression: Expr| expression.as_rational().cloned();
    match value.view() {
        View::Add { constant, terms } => {
            let mut content = constant.as_exact().cloned().unwrap_or_else(Rational::zero);
            for term in terms {
                match number_of(term.coefficient) {
                    Some(coefficient) => content = content.gcd(&coefficient),
                    None => return Rational::one(),
                }
            }
            if constant.as_exact().is_none() {
                Rational::one()
            } else {
                content
            }
        }
        View::Mul { coefficient, .. } => coefficient
            .as_exact()
            .map_or_else(Rational::one, Rational::abs),
        View::Number(number) => number.as_exact().map_or_else(Rational::one, Rational::abs),
        _ => Rational::one(),
    }
}

impl Matrix {
    /// The rank, the pivot columns and the independent rows (see the module documentation
    /// for what "zero" means for symbolic entries).
    ///
    /// ```
    /// use symlab_cas::matrix;
    /// let a = matrix![[0, 1, 3], [2, 4, 0], [0, -2, -6]];
    /// let pivots = a.pivot_structure().unwrap();
    /// assert_eq!((pivots.rank, pivots.pivot_columns, pivots.independent_rows), (2, vec![0, 1], vec![0, 1]));
    /// ```
    pub fn pivot_structure(&self) -> Result<PivotStructure, MatrixError> {
        let found = incremental_pivots(self, None)?;
        let mut pivot_columns: Vec<usize> =
            found.independent_rows.iter().map(|&(_, col)| col).collect();
        pivot_columns.sort_unstable();
        Ok(PivotStructure {
            rank: found.independent_rows.len(),
            pivot_columns,
            independent_rows: found.independent_rows.iter().map(|&(row, _)| row).collect(),
        })
    }

    /// The rank (MATLAB's `rank`), exact.
    pub fn rank(&self) -> Result<usize, MatrixError> {
        Ok(self.pivot_structure()?.rank)
    }

    /// The determinant: exact Bareiss elimination for exact numeric matrices, Berkowitz's
    /// division-free algorithm (expanded) for symbolic ones.
    ///
    /// ```
    /// use symlab_cas::matrix;
    /// assert_eq!(matrix![[4, 1, 2], [-2, 2, 1], [4, 0, -3]].det().unwrap(), (-42).into());
    /// ```
    pub fn det(&self) -> Result<Expr, MatrixError> {
        self.require_square("det")?;
        Ok(berkowitz::determinant_any(self)?)
    }

    /// The coefficients `[1, c₁, …, cₙ]` of `det(λI − A) = λⁿ + c₁λⁿ⁻¹ + … + cₙ` (Berkowitz).
    pub fn charpoly_coefficients(&self) -> Result<Vec<Expr>, MatrixError> {
        self.require_square("charpoly")?;
        Ok(berkowitz::charpoly_coefficients(self)?)
    }

    /// The characteristic polynomial `det(λI − A)` in the variable `lambda`, expanded
    /// (MATLAB's `charpoly(A, lambda)`).
    ///
    /// ```
    /// use symlab_cas::{matrix, sym};
    /// let lambda = sym("lambda");
    /// let p = matrix![[0, 1], [-4, -2]].charpoly(lambda).unwrap();
    /// assert_eq!(p, lambda.pow(2) + 2 * lambda + 4);
    /// ```
    pub fn charpoly(&self, lambda: Expr) -> Result<Expr, MatrixError> {
        let coefficients = self.charpoly_coefficients()?;
        let degree = coefficients.len() - 1;
        let terms = coefficients
            .iter()
            .enumerate()
            .map(|(index, &coefficient)| {
                coefficient.try_mul(lambda.try_pow(Expr::integer((degree - index) as i64))?)
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(crate::ops::try_sum(&terms)?.expand()?)
    }

    /// The inverse, or [`MatrixError::Singular`] naming the rank. Exact numeric matrices use
    /// Gauss–Jordan over Q; symbolic ones `adj(A)/det(A)`, so `det(A)` is the only denominator.
    ///
    /// ```
    /// use symlab_cas::{matrix, rat};
    /// let a = matrix![[2, 1], [1, 1]];
    /// assert_eq!(a.inv().unwrap(), matrix![[1, -1], [-1, 2]]);
    /// assert_eq!(matrix![[1, 2], [2, 4]].inv().unwrap_err().to_string(),
    ///     "the 2×2 matrix is singular (its rank is 1), so it has no inverse");
    /// ```
    pub fn inv(&self) -> Result<Matrix, MatrixError> {
        self.require_square("inv")?;
        solve_with_block(self, &Matrix::identity(self.n_rows()))
    }

    /// The reduced row echelon form and its pivot columns (MATLAB's `rref`). For symbolic
    /// matrices the entries share the pivot block's determinant as their one denominator.
    pub fn rref(&self) -> Result<RowEchelon, MatrixError> {
        let pivots = self.pivot_structure()?;
        let all_columns: Vec<usize> = (0..self.n_cols()).collect();
        let block = self.pivot_block(&pivots);
        let rows = self
            .select(&pivots.independent_rows, &all_columns)
            .unwrap_or_else(|| Matrix::zeros(0, self.n_cols()));
        let reduced = if pivots.rank == 0 {
            Matrix::zeros(0, self.n_cols())
        } else {
            solve_with_block(&block, &rows)?
        };
        let padding = Matrix::zeros(self.n_rows() - pivots.rank, self.n_cols());
        Ok(RowEchelon {
            matrix: Matrix::vstack(&[&reduced, &padding])?,
            pivot_columns: pivots.pivot_columns,
        })
    }

    /// A basis of the nullspace `{v : A·v = 0}`, one column vector per free column (MATLAB's
    /// `null(A, "r")`): the free variable is 1 and the others follow. When the pivot block's
    /// determinant is symbolic, each vector is multiplied by it, so the entries are
    /// denominator-free.
    ///
    /// ```
    /// use symlab_cas::{matrix, Matrix};
    /// let a = matrix![[0, 1, 3], [2, 4, 0], [0, -2, -6]];
    /// assert_eq!(a.nullspace().unwrap(), vec![Matrix::column([6, -3, 1])]);
    /// ```
    pub fn nullspace(&self) -> Result<Vec<Matrix>, MatrixError> {
        let pivots = self.pivot_structure()?;
        self.nullspace_from(&pivots)
    }

    pub(crate) fn pivot_block(&self, pivots: &PivotStructure) -> Matrix {
        self.select(&pivots.independent_rows, &pivots.pivot_columns)
            .unwrap_or_else(|| Matrix::zeros(0, 0))
    }

    pub(crate) fn nullspace_from(
        &self,
        pivots: &PivotStructure,
    ) -> Result<Vec<Matrix>, MatrixError> {
        let free_columns: Vec<usize> = (0..self.n_cols())
            .filter(|col| !pivots.pivot_columns.contains(col))
            .collect();
        let block = self.pivot_block(pivots);
        let symbolic_determinant = if pivots.rank > 0 && !self.is_exact_numeric() {
            let determinant = berkowitz::determinant_any(&block)?;
            (!determinant.is_number()).then_some(determinant)
        } else {
            None
        };
        let mut basis = Vec::with_capacity(free_columns.len());
        for &free in &free_columns {
            let mut vector = vec![Expr::zero(); self.n_cols()];
            vector[free] = Expr::one();
            if pivots.rank > 0 {
                let column = self
                    .select(&pivots.independent_rows, &[free])
                    .unwrap_or_else(|| Matrix::zeros(pivots.rank, 1));
                match symbolic_determinant {
                    Some(determinant) => {
                        let adjugate_part =
                            cofactors::adjugate_by_determinants(&block)?.try_mul(&column)?;
                        vector[free] = determinant;
                        for (index, &pivot_col) in pivots.pivot_columns.iter().enumerate() {
                            vector[pivot_col] = adjugate_part.entries()[index]
                                .try_mul(Expr::integer(-1))?
                                .expand()?;
                        }
                    }
                    None => {
                        let solved = solve_with_block(&block, &column)?;
                        for (index, &pivot_col) in pivots.pivot_columns.iter().enumerate() {
                            vector[pivot_col] =
                                solved.entries()[index].try_mul(Expr::integer(-1))?;
                        }
                    }
                }
            }
            basis.push(Matrix::column(vector));
        }
        Ok(basis)
    }
}
