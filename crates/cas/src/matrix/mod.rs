//! Matrices of expressions: construction, shape-checked arithmetic, elementwise operations
//! and calculus, and (in the submodules) exact linear algebra.
//!
//! Invariant: a [`Matrix`] always holds exactly `n_rows · n_cols` entries in row-major order,
//! and every entry is a canonical [`Expr`]. Shape errors of the checked operations
//! (`try_add`, `try_mul`, …) are [`MatrixError`] values naming both shapes; the operators
//! `+ - *` panic with that same message, because a shape mismatch in a book block is a
//! programming error like an out-of-range index.
//!
//! Submodules: `state_space` (the symbolic state-space model), `exact` (rational matrices:
//! Bareiss determinant, incremental elimination), `berkowitz` (division-free determinant and
//! characteristic polynomial for symbolic entries), `cofactors` (the adjugate, by Berkowitz
//! cofactors or by memoised minors under a normal form), `elimination` (rank, rref, nullspace and inverse on top of both), `eigen`
//! (eigenvalues and eigenvectors), `exponential` (the matrix exponential e^{At}), `print`
//! (LaTeX, Typst and plain text).

mod berkowitz;
mod cofactors;
pub use cofactors::MAX_MINOR_EXPANSION_SIZE;
mod eigen;
pub(crate) mod elimination;
mod error;
pub(crate) mod exact;
mod exponential;
mod print;
pub(crate) mod state_space;

use std::ops::{Add, Index, IndexMut, Mul, Neg, Sub};

use crate::calculus::{CalculusError, diff};
use crate::error::MathError;
use crate::expr::Expr;

pub use self::eigen::{Eigenpair, Eigenvalue};
pub use self::elimination::{PivotStructure, RowEchelon};
pub use self::error::MatrixError;

/// A dense matrix of expressions, `n_rows × n_cols`, stored row-major.
///
/// Build one with [`matrix!`](crate::matrix!), [`Matrix::from_rows`], [`Matrix::column`],
/// [`Matrix::row`], [`Matrix::identity`] or [`Matrix::zeros`]; read entries with `m[(i, j)]`
/// (0-based).
///
/// ```
/// use symlab_cas::{matrix, sym, Matrix};
/// let a = sym("a");
/// let m = matrix![[a, 1], [0, 2]];
/// assert_eq!(m[(0, 1)], 1.into());
/// assert_eq!(m.det().unwrap(), 2 * a);
/// assert_eq!((&m * &Matrix::identity(2)), m);
/// ```
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub struct Matrix {
    n_rows: usize,
    n_cols: usize,
    entries: Vec<Expr>,
}

/// A matrix from rows of entries that convert into [`Expr`]:
/// `matrix![[4, 1, 2], [-2, 2, 1], [4, 0, -3]]`.
///
/// Panics if the rows have different lengths (a programming error in the literal); use
/// [`Matrix::try_from_rows`] for rows built at run time.
///
/// ```
/// use symlab_cas::{matrix, rat};
/// let m = matrix![[1, rat(1, 2)], [3, 4]];
/// assert_eq!((m.n_rows(), m.n_cols()), (2, 2));
/// ```
#[macro_export]
macro_rules! matrix {
    ($([$($entry:expr),* $(,)?]),* $(,)?) => {
        $crate::Matrix::from_rows(::std::vec![$(::std::vec![$($crate::Expr::from($entry)),*]),*])
    };
}

impl Matrix {
    /// A matrix from its rows. Panics if they have different lengths; see
    /// [`Matrix::try_from_rows`].
    pub fn from_rows(rows: Vec<Vec<Expr>>) -> Matrix {
        match Matrix::try_from_rows(rows) {
            Ok(matrix) => matrix,
            Err(error) => panic!("matrix: {error}"),
        }
    }

    /// A matrix from its rows, or an error naming the first row whose length differs from
    /// the first row's.
    pub fn try_from_rows(rows: Vec<Vec<Expr>>) -> Result<Matrix, MatrixError> {
        let n_cols = rows.first().map_or(0, Vec::len);
        let n_rows = rows.len();
        let mut entries = Vec::with_capacity(n_rows * n_cols);
        for (row_index, row) in rows.into_iter().enumerate() {
            if row.len() != n_cols {
                return Err(MatrixError::RaggedRows {
                    row: row_index,
                    expected: n_cols,
                    found: row.len(),
                });
            }
            entries.extend(row);
        }
        Ok(Matrix {
            n_rows,
            n_cols,
            entries,
        })
    }

    /// The `n_rows × n_cols` matrix whose entry `(i, j)` is `entry(i, j)`.
    pub fn from_fn(
        n_rows: usize,
        n_cols: usize,
        mut entry: impl FnMut(usize, usize) -> Expr,
    ) -> Matrix {
        let mut entries = Vec::with_capacity(n_rows * n_cols);
        for row in 0..n_rows {
            for col in 0..n_cols {
                entries.push(entry(row, col));
            }
        }
        Matrix {
            n_rows,
            n_cols,
            entries,
        }
    }

    /// A column vector (`n × 1`).
    pub fn column<T: Into<Expr>>(entries: impl IntoIterator<Item = T>) -> Matrix {
        let entries: Vec<Expr> = entries.into_iter().map(Into::into).collect();
        Matrix {
            n_rows: entries.len(),
            n_cols: 1,
            entries,
        }
    }

    /// A row vector (`1 × n`).
    pub fn row<T: Into<Expr>>(entries: impl IntoIterator<Item = T>) -> Matrix {
        let entries: Vec<Expr> = entries.into_iter().map(Into::into).collect();
        Matrix {
            n_rows: 1,
            n_cols: entries.len(),
            entries,
        }
    }

    /// The `n × n` identity matrix.
    pub fn identity(n: usize) -> Matrix {
        Matrix::from_fn(n, n, |row, col| {
            if row == col {
                Expr::one()
            } else {
                Expr::zero()
            }
        })
    }

    /// The `n_rows × n_cols` zero matrix.
    pub fn zeros(n_rows: usize, n_cols: usize) -> Matrix {
        Matrix::from_fn(n_rows, n_cols, |_, _| Expr::zero())
    }

    /// The square matrix with `diagonal` on its diagonal and zeros elsewhere.
    pub fn diagonal(diagonal: &[Expr]) -> Matrix {
        let n = diagonal.len();
        Matrix::from_fn(n, n, |row, col| {
            if row == col {
                diagonal[row]
            } else {
                Expr::zero()
            }
        })
    }

    /// The blocks side by side, `[A B …]`; an error names the first block whose number of
    /// rows differs.
    pub fn hstack(blocks: &[&Matrix]) -> Result<Matrix, MatrixError> {
        let n_rows = blocks.first().map_or(0, |block| block.n_rows);
        if let Some(block) = blocks.iter().find(|block| block.n_rows != n_rows) {
            return Err(MatrixError::ShapeMismatch {
                operation: "hstack (all blocks need the same number of rows)",
                left: (n_rows, blocks[0].n_cols),
                right: block.shape(),
            });
        }
        let n_cols = blocks.iter().map(|block| block.n_cols).sum();
        let mut entries = Vec::with_capacity(n_rows * n_cols);
        for row in 0..n_rows {
            for block in blocks {
                entries.extend_from_slice(block.row_slice(row));
            }
        }
        Ok(Matrix {
            n_rows,
            n_cols,
            entries,
        })
    }

    /// The blocks stacked on top of each other, `[A; B; …]`; an error names the first block
    /// whose number of columns differs.
    pub fn vstack(blocks: &[&Matrix]) -> Result<Matrix, MatrixError> {
        let n_cols = blocks.first().map_or(0, |block| block.n_cols);
        if let Some(block) = blocks.iter().find(|block| block.n_cols != n_cols) {
            return Err(MatrixError::ShapeMismatch {
                operation: "vstack (all blocks need the same number of columns)",
                left: (blocks[0].n_rows, n_cols),
                right: block.shape(),
            });
        }
        let entries: Vec<Expr> = blocks
            .iter()
            .flat_map(|block| block.entries.iter().copied())
            .collect();
        Ok(Matrix {
            n_rows: entries.len().checked_div(n_cols).unwrap_or(0),
            n_cols,
            entries,
        })
    }

    /// Number of rows.
    pub fn n_rows(&self) -> usize {
        self.n_rows
    }

    /// Number of columns.
    pub fn n_cols(&self) -> usize {
        self.n_cols
    }

    /// `(n_rows, n_cols)`.
    pub fn shape(&self) -> (usize, usize) {
        (self.n_rows, self.n_cols)
    }

    /// True for a square matrix.
    pub fn is_square(&self) -> bool {
        self.n_rows == self.n_cols
    }

    /// True for a column or row vector (one of the dimensions is 1).
    pub fn is_vector(&self) -> bool {
        self.n_rows == 1 || self.n_cols == 1
    }

    /// The entries in row-major order (for a vector: its elements in order).
    pub fn entries(&self) -> &[Expr] {
        &self.entries
    }

    /// The entry `(row, col)`, or `None` outside the matrix.
    pub fn get(&self, row: usize, col: usize) -> Option<Expr> {
        (row < self.n_rows && col < self.n_cols).then(|| self.entries[row * self.n_cols + col])
    }

    /// The rows as vectors of entries.
    pub fn to_rows(&self) -> Vec<Vec<Expr>> {
        (0..self.n_rows)
            .map(|row| self.row_slice(row).to_vec())
            .collect()
    }

    /// Row `row` as a `1 × n_cols` matrix, or `None` outside the matrix.
    pub fn row_at(&self, row: usize) -> Option<Matrix> {
        (row < self.n_rows).then(|| Matrix::row(self.row_slice(row).to_vec()))
    }

    /// Column `col` as an `n_rows × 1` matrix, or `None` outside the matrix.
    pub fn column_at(&self, col: usize) -> Option<Matrix> {
        (col < self.n_cols).then(|| {
            Matrix::column((0..self.n_rows).map(|row| self.entries[row * self.n_cols + col]))
        })
    }

    /// The submatrix of the given rows and columns, in the order given; `None` if an index is
    /// outside the matrix.
    pub fn select(&self, rows: &[usize], cols: &[usize]) -> Option<Matrix> {
        if rows.iter().any(|&row| row >= self.n_rows) || cols.iter().any(|&col| col >= self.n_cols)
        {
            return None;
        }
        Some(Matrix::from_fn(rows.len(), cols.len(), |i, j| {
            self.entries[rows[i] * self.n_cols + cols[j]]
        }))
    }

    pub(crate) fn row_slice(&self, row: usize) -> &[Expr] {
        &self.entries[row * self.n_cols..(row + 1) * self.n_cols]
    }

    /// True if every entry is an exact rational number.
    pub fn is_exact_numeric(&self) -> bool {
        self.entries
            .iter()
            .all(|entry| entry.as_rational().is_some())
    }

    /// The transpose.
    pub fn transpose(&self) -> Matrix {
        Matrix::from_fn(self.n_cols, self.n_rows, |row, col| {
            self.entries[col * self.n_cols + row]
        })
    }

    /// `function` applied to every entry.
    pub fn map<E>(&self, mut function: impl FnMut(Expr) -> Result<Expr, E>) -> Result<Matrix, E> {
        let entries = self
            .entries
            .iter()
            .map(|&entry| function(entry))
            .collect::<Result<Vec<_>, E>>()?;
        Ok(Matrix {
            n_rows: self.n_rows,
            n_cols: self.n_cols,
            entries,
        })
    }

    /// Every entry with `from` replaced by `to` (see [`Expr::subs`]).
    pub fn subs(&self, from: Expr, to: impl Into<Expr>) -> Result<Matrix, MathError> {
        let to = to.into();
        self.map(|entry| entry.subs(from, to))
    }

    /// Every entry with all pairs substituted at once (see [`Expr::subs_many`]).
    pub fn subs_many(&self, replacements: &[(Expr, Expr)]) -> Result<Matrix, MathError> {
        self.map(|entry| entry.subs_many(replacements))
    }

    /// Every entry expanded (see [`Expr::expand`]).
    pub fn expand(&self) -> Result<Matrix, MathError> {
        self.map(Expr::expand)
    }

    /// Every entry simplified (see [`crate::simplify()`]), MATLAB's `simplify(A)`.
    pub fn simplify(&self) -> Result<Matrix, crate::SimplifyError> {
        self.map(crate::simplify)
    }

    /// The elementwise derivative with respect to `variable`.
    pub fn diff(&self, variable: Expr) -> Result<Matrix, CalculusError> {
        self.map(|entry| diff(entry, variable))
    }

    /// The Jacobian of this vector (row or column) of functions with respect to `variables`;
    /// see [`jacobian`].
    pub fn jacobian(&self, variables: &[Expr]) -> Result<Matrix, MatrixError> {
        if !self.is_vector() {
            return Err(MatrixError::NotAVector {
                operation: "jacobian",
                shape: self.shape(),
            });
        }
        jacobian(&self.entries, variables)
    }

    /// The sum of the diagonal entries; an error for a non-square matrix.
    pub fn trace(&self) -> Result<Expr, MatrixError> {
        self.require_square("trace")?;
        let diagonal: Vec<Expr> = (0..self.n_rows)
            .map(|index| self.entries[index * self.n_cols + index])
            .collect();
        Ok(crate::ops::try_sum(&diagonal)?)
    }

    pub(crate) fn require_square(&self, operation: &'static str) -> Result<(), MatrixError> {
        if self.is_square() {
            Ok(())
        } else {
            Err(MatrixError::NotSquare {
                operation,
                shape: self.shape(),
            })
        }
    }

    /// `self + other`, or an error naming both shapes.
    pub fn try_add(&self, other: &Matrix) -> Result<Matrix, MatrixError> {
        self.elementwise(other, "addition", Expr::try_add)
    }

    /// `self − other`, or an error naming both shapes.
    pub fn try_sub(&self, other: &Matrix) -> Result<Matrix, MatrixError> {
        self.elementwise(other, "subtraction", Expr::try_sub)
    }

    fn elementwise(
        &self,
        other: &Matrix,
        operation: &'static str,
        combine: fn(Expr, Expr) -> Result<Expr, MathError>,
    ) -> Result<Matrix, MatrixError> {
        if self.shape() != other.shape() {
            return Err(MatrixError::ShapeMismatch {
                operation,
                left: self.shape(),
                right: other.shape(),
            });
        }
        let entries = self
            .entries
            .iter()
            .zip(&other.entries)
            .map(|(&left, &right)| combine(left, right))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Matrix {
            n_rows: self.n_rows,
            n_cols: self.n_cols,
            entries,
        })
    }

    /// The matrix product `self · other`, or an error naming both shapes when the inner
    /// dimensions differ.
    pub fn try_mul(&self, other: &Matrix) -> Result<Matrix, MatrixError> {
        if self.n_cols != other.n_rows {
            return Err(MatrixError::ShapeMismatch {
                operation: "multiplication (the left factor's columns must match the right factor's rows)",
                left: self.shape(),
                right: other.shape(),
            });
        }
        let mut entries = Vec::with_capacity(self.n_rows * other.n_cols);
        let mut products = Vec::with_capacity(self.n_cols);
        for row in 0..self.n_rows {
            for col in 0..other.n_cols {
                products.clear();
                for inner in 0..self.n_cols {
                    products.push(
                        self.entries[row * self.n_cols + inner]
                            .try_mul(other.entries[inner * other.n_cols + col])?,
                    );
                }
                entries.push(crate::ops::try_sum(&products)?);
            }
        }
        Ok(Matrix {
            n_rows: self.n_rows,
            n_cols: other.n_cols,
            entries,
        })
    }

    /// The `exponent`-th power of a square matrix by repeated squaring (MATLAB's `A^n`), with
    /// the entries expanded after each product; `A⁰ = I`.
    ///
    /// ```
    /// use symlab_cas::matrix;
    /// assert_eq!(matrix![[1, 1], [0, 1]].pow(5).unwrap(), matrix![[1, 5], [0, 1]]);
    /// ```
    pub fn pow(&self, exponent: u32) -> Result<Matrix, MatrixError> {
        self.require_square("pow")?;
        let mut result = Matrix::identity(self.n_rows);
        let mut square = self.clone();
        let mut remaining = exponent;
        while remaining > 0 {
            if remaining & 1 == 1 {
                result = result.try_mul(&square)?.expand()?;
            }
            remaining >>= 1;
            if remaining > 0 {
                square = square.try_mul(&square)?.expand()?;
            }
        }
        Ok(result)
    }

    /// Every entry multiplied by `factor`.
    pub fn try_scale(&self, factor: Expr) -> Result<Matrix, MathError> {
        self.map(|entry| entry.try_mul(factor))
    }

    /// Every entry divided by `divisor`, or an error if it is an exact zero.
    pub fn try_div_scalar(&self, divisor: Expr) -> Result<Matrix, MathError> {
        self.map(|entry| entry.try_div(divisor))
    }

    /// True if every entry is the exact number zero.
    pub fn is_zero(&self) -> bool {
        self.entries.iter().all(|entry| entry.is_zero())
    }
}

/// The Jacobian matrix `∂fᵢ/∂xⱼ` of `functions` (rows) with respect to `variables` (columns),
/// like MATLAB's `jacobian(f, v)`.
///
/// ```
/// use symlab_cas::{jacobian, matrix, sin, sym};
/// let [x, y] = [sym("x"), sym("y")];
/// let j = jacobian(&[x * y, sin(x)], &[x, y]).unwrap();
/// assert_eq!(j, matrix![[y, x], [symlab_cas::cos(x), 0]]);
/// ```
pub fn jacobian(functions: &[Expr], variables: &[Expr]) -> Result<Matrix, MatrixError> {
    let mut entries = Vec::with_capacity(functions.len() * variables.len());
    for &function in functions {
        for &variable in variables {
            entries.push(diff(function, variable)?);
        }
    }
    Ok(Matrix {
        n_rows: functions.len(),
        n_cols: variables.len(),
        entries,
    })
}

impl Index<(usize, usize)> for Matrix {
    type Output = Expr;

    /// The entry `(row, col)`, 0-based. Panics outside the matrix, like slice indexing; see
    /// [`Matrix::get`].
    fn index(&self, (row, col): (usize, usize)) -> &Expr {
        assert!(
            row < self.n_rows && col < self.n_cols,
            "matrix index ({row}, {col}) is outside the {}×{} matrix",
            self.n_rows,
            self.n_cols
        );
        &self.entries[row * self.n_cols + col]
    }
}

impl IndexMut<(usize, usize)> for Matrix {
    /// The entry `(row, col)` for assignment, `m[(0, 1)] = x`. Panics outside the matrix.
    fn index_mut(&mut self, (row, col): (usize, usize)) -> &mut Expr {
        assert!(
            row < self.n_rows && col < self.n_cols,
            "matrix index ({row}, {col}) is outside the {}×{} matrix",
            self.n_rows,
            self.n_cols
        );
        &mut self.entries[row * self.n_cols + col]
    }
}

fn unwrap_shape<T>(result: Result<T, MatrixError>) -> T {
    match result {
        Ok(value) => value,
        // Documented panic: a shape mismatch in an operator is a programming error; the
        // `try_*` methods return it as a value.
        Err(error) => panic!("{error}"),
    }
}

/// Implements a binary matrix operator for all owned/borrowed combinations.
macro_rules! matrix_operator {
    ($trait_name:ident, $method:ident, $checked:ident) => {
        impl $trait_name<&Matrix> for &Matrix {
            type Output = Matrix;
            /// Panics with a message naming both shapes if they do not fit; see the `try_*`
            /// method for a `Result`.
            fn $method(self, other: &Matrix) -> Matrix {
                unwrap_shape(self.$checked(other))
            }
        }
        impl $trait_name<Matrix> for Matrix {
            type Output = Matrix;
            fn $method(self, other: Matrix) -> Matrix {
                unwrap_shape(self.$checked(&other))
            }
        }
        impl $trait_name<&Matrix> for Matrix {
            type Output = Matrix;
            fn $method(self, other: &Matrix) -> Matrix {
                unwrap_shape(self.$checked(other))
            }
        }
        impl $trait_name<Matrix> for &Matrix {
            type Output = Matrix;
            fn $method(self, other: Matrix) -> Matrix {
                unwrap_shape(self.$checked(&other))
            }
        }
    };
}

matrix_operator!(Add, add, try_add);
matrix_operator!(Sub, sub, try_sub);
matrix_operator!(Mul, mul, try_mul);

fn unwrap_math(result: Result<Matrix, MathError>) -> Matrix {
    match result {
        Ok(value) => value,
        // Documented panic, as for the operators on `Expr`.
        Err(error) => panic!("matrix scaling: {error}"),
    }
}

/// Implements `matrix * scalar` and `scalar * matrix` for one scalar type.
macro_rules! scalar_operator {
    ($scalar:ty) => {
        impl Mul<$scalar> for &Matrix {
            type Output = Matrix;
            fn mul(self, factor: $scalar) -> Matrix {
                unwrap_math(self.try_scale(Expr::from(factor)))
            }
        }
        impl Mul<$scalar> for Matrix {
            type Output = Matrix;
            fn mul(self, factor: $scalar) -> Matrix {
                unwrap_math(self.try_scale(Expr::from(factor)))
            }
        }
        impl Mul<&Matrix> for $scalar {
            type Output = Matrix;
            fn mul(self, matrix: &Matrix) -> Matrix {
                unwrap_math(matrix.try_scale(Expr::from(self)))
            }
        }
        impl Mul<Matrix> for $scalar {
            type Output = Matrix;
            fn mul(self, matrix: Matrix) -> Matrix {
                unwrap_math(matrix.try_scale(Expr::from(self)))
            }
        }
    };
}

scalar_operator!(Expr);
scalar_operator!(i32);
scalar_operator!(f64);

impl Neg for &Matrix {
    type Output = Matrix;
    fn neg(self) -> Matrix {
        unwrap_math(self.try_scale(Expr::integer(-1)))
    }
}

impl Neg for Matrix {
    type Output = Matrix;
    fn neg(self) -> Matrix {
        -&self
    }
}

#[cfg(test)]
mod tests;
