//! The error type of matrix operations.
//!
//! Invariant: every message names the operation and the shapes (or the rank) involved, so a
//! reader of the book sees what did not fit without looking at the code.

use thiserror::Error;

use crate::calculus::CalculusError;
use crate::error::MathError;
use crate::kernels::SimplifyError;
use crate::solve::RootsError;

/// Why a matrix operation has no result.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum MatrixError {
    /// The shapes of two operands do not fit the operation.
    #[error("matrix {operation}: shapes {}×{} and {}×{} do not fit", left.0, left.1, right.0, right.1)]
    ShapeMismatch {
        /// The operation, with the rule it needs.
        operation: &'static str,
        /// The left operand's (rows, columns).
        left: (usize, usize),
        /// The right operand's (rows, columns).
        right: (usize, usize),
    },
    /// The operation needs a square matrix.
    #[error("{operation} needs a square matrix, not a {}×{} one", shape.0, shape.1)]
    NotSquare {
        /// The operation.
        operation: &'static str,
        /// The matrix's (rows, columns).
        shape: (usize, usize),
    },
    /// The operation needs a row or column vector.
    #[error("{operation} needs a row or column vector, not a {}×{} matrix", shape.0, shape.1)]
    NotAVector {
        /// The operation.
        operation: &'static str,
        /// The matrix's (rows, columns).
        shape: (usize, usize),
    },
    /// The rows given to build a matrix have different lengths.
    #[error("row {row} has {found} entries, but the first row has {expected}")]
    RaggedRows {
        /// The 0-based index of the first row of the wrong length.
        row: usize,
        /// The first row's length.
        expected: usize,
        /// This row's length.
        found: usize,
    },
    /// The matrix has no inverse.
    #[error("the {size}×{size} matrix is singular (its rank is {rank}), so it has no inverse")]
    Singular {
        /// The matrix's size.
        size: usize,
        /// Its rank.
        rank: usize,
    },
    /// The operation has no closed form for this matrix with what the engine knows.
    #[error("{operation}: {reason}")]
    NoClosedForm {
        /// The operation, e.g. `expm`.
        operation: &'static str,
        /// Why, and what would help.
        reason: String,
    },
    /// The eigenvalues could not be found (see [`RootsError`]).
    #[error("eig: {0}")]
    Roots(#[from] RootsError),
    /// An entry could not be brought to rational normal form.
    #[error(transparent)]
    Simplify(#[from] SimplifyError),
    /// An entry could not be differentiated.
    #[error(transparent)]
    Calculus(#[from] CalculusError),
    /// Arithmetic on the entries failed.
    #[error(transparent)]
    Math(#[from] MathError),
    /// The result did not pass its check (see [`crate::Check`]): a fault of the engine,
    /// reported instead of a doubtful answer.
    #[error("{operation}: the result could not be confirmed, so none is given: {detail}")]
    Unverified {
        /// The operation, e.g. `eig` or `expm`.
        operation: &'static str,
        /// What the check found.
        detail: String,
    },
}
