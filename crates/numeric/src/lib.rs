//! f64 work: numeric linear algebra with nalgebra, compiled evaluation of expressions and ODE integration.
//!
//! The bridge between the exact engine and floating point: [`to_nalgebra`] turns a
//! [`Matrix`] of numbers into an nalgebra [`DMatrix<f64>`] (an error names the first entry that
//! is not a number), [`from_nalgebra`] goes back. On top of it:
//!
//! * [`solve_numeric`] — MATLAB's backslash `A\b`: LU factorisation with partial pivoting for
//!   square systems, least squares via the singular value decomposition otherwise;
//! * [`solve_by_inverse`] — `inv(A)*b`, for comparison;
//! * both report the residual `‖A·x − b‖₂` and the condition number `κ₂(A) = σ_max/σ_min`,
//!   the two numbers that explain why the backslash is preferred;
//! * [`eigenvalues_numeric`] — eigenvalues from the real Schur form;
//! * [`CompiledFunction`] — expressions compiled to straight-line register code with shared
//!   subexpressions, for right-hand sides evaluated many times;
//! * [`integrate_ode`], [`ode45`], [`ode23s`] — initial value problems with adaptive steps:
//!   Dormand–Prince 5(4) (through the `ode_solvers` crate) and MATLAB's `ode23s` Rosenbrock
//!   method for stiff systems;
//! * [`vpasolve()`] — a root of a square nonlinear system from a start point: damped Newton
//!   with the engine's exact Jacobian, verified by the residual;
//! * [`MassMatrixModel`], [`LinearSystem`] — simulation of mechanical models
//!   `M(q)·q̈ = f(q, q̇, u)` (compiled, `M(q)` factorised by LU at every step) and of linear
//!   models `ẋ = A·x + B·u`.
//!
//! ```
//! use symlab_cas::matrix;
//! use symlab_numeric::{solve_numeric, NumericMethod};
//! let a = matrix![[4, 1, 2], [-2, 2, 1], [4, 0, -3]];
//! let b = symlab_cas::Matrix::column([-3, 2, 2]);
//! let solution = solve_numeric(&a, &b).unwrap();
//! assert_eq!(solution.method, NumericMethod::LuPartialPivoting);
//! assert!((solution.x[0] + 3.0 / 7.0).abs() < 1e-14);
//! assert!(solution.residual_norm < 1e-14);
//! ```
//!
//! **Invariant:** nothing here rounds silently. A conversion that would lose an entry (a
//! symbol, a non-finite float) is an error; every solution carries its own residual and the
//! condition number, so a reader can judge its accuracy.
//!
//! Algorithms: LU with partial pivoting, Householder QR, the Golub–Kahan SVD and the
//! Francis QR iteration for the Schur form are nalgebra's; see G. H. Golub and C. F. Van Loan,
//! *Matrix Computations*, 4th ed. (2013), §3.4 (partial pivoting), §5.3–5.5 (least squares,
//! SVD), §7.5 (the QR algorithm), and §2.6 and §3.5 for the condition number and why
//! `inv(A)*b` has residuals of order `κ(A)·ε` where the LU solve has order `ε`.

mod compiled;
mod linear_system;
mod mass_matrix;
mod ode;
mod vpasolve;

pub use compiled::{CompiledFunction, Evaluator};
pub use linear_system::LinearSystem;
pub use mass_matrix::{MassMatrixModel, solve_mass_matrix};
pub use nalgebra;
pub use nalgebra::{Complex, DMatrix};
pub use ode::{OdeMethod, OdeOptions, OdeStatistics, Trajectory, integrate_ode, ode23s, ode45};
use symlab_cas::{Expr, Matrix};
use thiserror::Error;
pub use vpasolve::{NumericRoot, VpasolveOptions, vpasolve, vpasolve_with};

/// Why a numeric operation has no result.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum NumericError {
    /// An entry is not a number (a symbol remained, or the value is not finite).
    #[error(
        "entry ({row}, {col}) = `{entry}` is not a number; substitute values for its symbols first"
    )]
    NotNumeric {
        /// The 0-based row.
        row: usize,
        /// The 0-based column.
        col: usize,
        /// The entry, in input form.
        entry: String,
    },
    /// A float entry is NaN or infinite and cannot become an expression.
    #[error("entry ({row}, {col}) is not a finite number")]
    NotFinite {
        /// The 0-based row.
        row: usize,
        /// The 0-based column.
        col: usize,
    },
    /// The right-hand side does not have as many rows as `A`.
    #[error(
        "A is {}×{} but b is {}×{}; b needs one row per row of A",
        a_shape.0, a_shape.1, b_shape.0, b_shape.1
    )]
    ShapeMismatch {
        /// The shape of `A`.
        a_shape: (usize, usize),
        /// The shape of `b`.
        b_shape: (usize, usize),
    },
    /// The operation needs a square matrix.
    #[error("{operation} needs a square matrix, not a {}×{} one", shape.0, shape.1)]
    NotSquare {
        /// The operation.
        operation: &'static str,
        /// The shape.
        shape: (usize, usize),
    },
    /// The square matrix is singular to working precision (a zero pivot or a failed inverse).
    #[error(
        "the {size}×{size} matrix is singular to working precision (condition number {condition_number}); use least squares or the exact linsolve"
    )]
    Singular {
        /// The size.
        size: usize,
        /// Its 2-norm condition number (infinite for an exactly singular matrix).
        condition_number: String,
    },
    /// The singular value decomposition did not converge.
    #[error("the singular value decomposition did not converge")]
    NoConvergence,
    /// A leaf of the expressions being compiled is not one of the inputs.
    #[error("compile: `{leaf}` occurs in the expressions but is not one of the inputs")]
    MissingInput {
        /// The leaf, in plain text.
        leaf: String,
    },
    /// A function has no numeric value (the Dirac delta).
    #[error("compile: `{expression}` has no numeric value")]
    NoNumericValue {
        /// The expression, in plain text.
        expression: String,
    },
    /// A compiled function was called with slices of the wrong lengths.
    #[error(
        "evaluate: given {inputs} inputs and room for {outputs} outputs, but the function has {expected_inputs} inputs and {expected_outputs} outputs"
    )]
    EvaluationShape {
        /// Inputs given.
        inputs: usize,
        /// Inputs the function takes.
        expected_inputs: usize,
        /// Output slots given.
        outputs: usize,
        /// Outputs the function has.
        expected_outputs: usize,
    },
    /// A nonlinear system given to `vpasolve` is malformed (not square, no start value per
    /// unknown, or its Jacobian cannot be formed).
    #[error("vpasolve: {0}")]
    NewtonProblem(String),
    /// Newton's method did not reach a root.
    #[error(
        "vpasolve: no root found after {iterations} Newton steps (largest residual {residual:e}): {reason}"
    )]
    NewtonFailed {
        /// The steps taken.
        iterations: usize,
        /// The largest |lhs − rhs| at the last point.
        residual: f64,
        /// Why it stopped.
        reason: String,
    },
    /// The ODE problem is malformed (empty state, bad interval, bad tolerances).
    #[error("ode: {0}")]
    OdeProblem(String),
    /// The integrator could not reach the end of the interval.
    #[error("ode: stopped at t = {time}: {reason}")]
    OdeFailed {
        /// Where it stopped.
        time: f64,
        /// Why.
        reason: String,
    },
}

/// How a numeric solution was computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NumericMethod {
    /// `P·A = L·U` with partial (row) pivoting, then two triangular solves: what MATLAB's `\`
    /// does for a general square matrix.
    LuPartialPivoting,
    /// The minimum-norm least-squares solution from the singular value decomposition: for a
    /// full-column-rank overdetermined system the same as MATLAB's QR-based `\`; for an
    /// underdetermined one MATLAB returns a basic solution instead (as many zeros as
    /// possible), which solves the system equally well but is not the one of smallest norm.
    LeastSquaresSvd,
    /// `x = inv(A)·b` with the explicitly computed inverse.
    Inverse,
}

impl NumericMethod {
    /// A short name for tables and prose, e.g. "LU with partial pivoting".
    pub fn description(self) -> &'static str {
        match self {
            NumericMethod::LuPartialPivoting => "LU with partial pivoting",
            NumericMethod::LeastSquaresSvd => "least squares (SVD)",
            NumericMethod::Inverse => "explicit inverse",
        }
    }
}

/// A numeric solution of `A·x = b` with the numbers that judge it.
#[derive(Clone, Debug, PartialEq)]
pub struct NumericSolution {
    /// The solution (one column per column of `b`).
    pub x: DMatrix<f64>,
    /// How it was computed.
    pub method: NumericMethod,
    /// `‖A·x − b‖₂` (Frobenius norm for several right-hand sides).
    pub residual_norm: f64,
    /// `‖A·x − b‖ / (‖A‖·‖x‖ + ‖b‖)`: the backward error, about the unit roundoff `ε ≈ 1.1e-16`
    /// for a backward-stable method whatever the conditioning.
    pub relative_residual: f64,
    /// The 2-norm condition number `σ_max / σ_min` of `A` (infinite if a singular value is
    /// zero): roughly how many digits the data's rounding can cost, `log₁₀ κ`.
    pub condition_number: f64,
}

/// The matrix as an nalgebra `DMatrix<f64>`, or an error naming the first entry that is not a
/// number.
pub fn to_nalgebra(matrix: &Matrix) -> Result<DMatrix<f64>, NumericError> {
    let no_values = std::collections::HashMap::new();
    let mut values = Vec::with_capacity(matrix.n_rows() * matrix.n_cols());
    for row in 0..matrix.n_rows() {
        for col in 0..matrix.n_cols() {
            let entry = matrix[(row, col)];
            let not_numeric = || NumericError::NotNumeric {
                row,
                col,
                entry: entry.to_input(),
            };
            if !entry.free_symbols().is_empty() {
                return Err(not_numeric());
            }
            values.push(entry.eval_f64(&no_values).map_err(|_| not_numeric())?);
        }
    }
    Ok(DMatrix::from_row_slice(
        matrix.n_rows(),
        matrix.n_cols(),
        &values,
    ))
}

/// The nalgebra matrix as a [`Matrix`] of float expressions; an error for NaN or infinity.
pub fn from_nalgebra(matrix: &DMatrix<f64>) -> Result<Matrix, NumericError> {
    let mut rows = Vec::with_capacity(matrix.nrows());
    for row in 0..matrix.nrows() {
        let mut entries = Vec::with_capacity(matrix.ncols());
        for col in 0..matrix.ncols() {
            entries.push(
                Expr::float(matrix[(row, col)])
                    .map_err(|_| NumericError::NotFinite { row, col })?,
            );
        }
        rows.push(entries);
    }
    Ok(Matrix::from_rows(rows))
}

/// MATLAB's `A\b` for a matrix of numbers: LU with partial pivoting for a square `A`, the
/// minimum-norm least-squares solution (SVD) for a rectangular one. See [`NumericMethod`].
pub fn solve_numeric(a: &Matrix, b: &Matrix) -> Result<NumericSolution, NumericError> {
    backslash(&to_nalgebra(a)?, &to_nalgebra(b)?)
}

/// `A\b` on nalgebra matrices; see [`solve_numeric`].
pub fn backslash(a: &DMatrix<f64>, b: &DMatrix<f64>) -> Result<NumericSolution, NumericError> {
    check_rows(a, b)?;
    let condition_number = condition_number_of(a)?;
    if a.is_square() {
        let x = a
            .clone()
            .lu()
            .solve(b)
            .ok_or_else(|| singular(a, condition_number))?;
        Ok(judge(
            a,
            b,
            x,
            NumericMethod::LuPartialPivoting,
            condition_number,
        ))
    } else {
        let svd = a.clone().svd(true, true);
        let tolerance = f64::EPSILON * a.nrows().max(a.ncols()) as f64 * svd.singular_values.max();
        let x = svd
            .solve(b, tolerance)
            .map_err(|_| NumericError::NoConvergence)?;
        Ok(judge(
            a,
            b,
            x,
            NumericMethod::LeastSquaresSvd,
            condition_number,
        ))
    }
}

/// `inv(A)*b` for a square matrix of numbers: the explicit inverse (nalgebra's, by LU), then a
/// matrix–vector product, for comparison with [`solve_numeric`].
pub fn solve_by_inverse(a: &Matrix, b: &Matrix) -> Result<NumericSolution, NumericError> {
    by_inverse(&to_nalgebra(a)?, &to_nalgebra(b)?)
}

/// `inv(A)*b` on nalgebra matrices; see [`solve_by_inverse`].
pub fn by_inverse(a: &DMatrix<f64>, b: &DMatrix<f64>) -> Result<NumericSolution, NumericError> {
    check_rows(a, b)?;
    if !a.is_square() {
        return Err(NumericError::NotSquare {
            operation: "solving with the inverse",
            shape: a.shape(),
        });
    }
    let condition_number = condition_number_of(a)?;
    let inverse = a
        .clone()
        .try_inverse()
        .ok_or_else(|| singular(a, condition_number))?;
    let x = inverse * b;
    Ok(judge(a, b, x, NumericMethod::Inverse, condition_number))
}

/// The 2-norm condition number `σ_max/σ_min` of a matrix of numbers (MATLAB's `cond`).
pub fn condition_number(a: &Matrix) -> Result<f64, NumericError> {
    condition_number_of(&to_nalgebra(a)?)
}

/// The eigenvalues of a square matrix of numbers as complex numbers, sorted by real part and
/// then imaginary part (MATLAB's `eig` on doubles).
pub fn eigenvalues_numeric(a: &Matrix) -> Result<Vec<Complex<f64>>, NumericError> {
    let values = to_nalgebra(a)?;
    if !values.is_square() {
        return Err(NumericError::NotSquare {
            operation: "eigenvalues_numeric",
            shape: values.shape(),
        });
    }
    let mut eigenvalues: Vec<Complex<f64>> = values.complex_eigenvalues().iter().copied().collect();
    eigenvalues.sort_by(|left, right| {
        left.re
            .total_cmp(&right.re)
            .then(left.im.total_cmp(&right.im))
    });
    Ok(eigenvalues)
}

fn check_rows(a: &DMatrix<f64>, b: &DMatrix<f64>) -> Result<(), NumericError> {
    if a.nrows() == b.nrows() {
        Ok(())
    } else {
        Err(NumericError::ShapeMismatch {
            a_shape: a.shape(),
            b_shape: b.shape(),
        })
    }
}

fn singular(a: &DMatrix<f64>, condition_number: f64) -> NumericError {
    NumericError::Singular {
        size: a.nrows(),
        condition_number: format!("{condition_number:e}"),
    }
}

/// `σ_max / σ_min` over the `min(rows, cols)` singular values; infinite when one is zero.
fn condition_number_of(a: &DMatrix<f64>) -> Result<f64, NumericError> {
    if a.is_empty() {
        return Ok(1.0);
    }
    let singular_values = a.clone().svd(false, false).singular_values;
    let largest = singular_values.max();
    let smallest = singular_values.min();
    Ok(if smallest == 0.0 {
        f64::INFINITY
    } else {
        largest / smallest
    })
}

fn judge(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    x: DMatrix<f64>,
    method: NumericMethod,
    condition_number: f64,
) -> NumericSolution {
    let residual_norm = (a * &x - b).norm();
    let scale = a.norm() * x.norm() + b.norm();
    NumericSolution {
        relative_residual: if scale == 0.0 {
            0.0
        } else {
            residual_norm / scale
        },
        x,
        method,
        residual_norm,
        condition_number,
    }
}

#[cfg(test)]
mod tests;
