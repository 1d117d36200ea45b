//! Solving: linear systems `A·x = b` ([`linsolve`]), equations in unknowns ([`solve`]) and
//! polynomial roots ([`roots()`]), each with an outcome that says what was found and a
//! substitution check ([`Verification`]). Its folder also holds differential equations
//! (`dsolve/`) and the reduction of an ODE to a first-order system (`vector_field.rs`).
//!
//! Invariant: an outcome is a value, not an error — "infinitely many solutions" and "no
//! solution" are [`LinSolution`] variants with the ranks that explain them; errors are only
//! for input that is not a linear (or polynomial) problem. Symbolic solutions have the
//! determinant of one pivot block as their only denominator (see `matrix::elimination`), so
//! solving never divides by an entry that merely happened to be a pivot.

pub(crate) mod dsolve;
mod equations;
mod polynomial_system;
mod print;
mod roots;
pub(crate) mod vector_field;
mod verify;

use thiserror::Error;

use crate::error::MathError;
use crate::expr::Expr;
use crate::matrix::elimination::{incremental_pivots, solve_with_block};
use crate::matrix::{Matrix, MatrixError, PivotStructure};
use crate::verify::{CheckMethod, Verified};

pub use self::equations::{SolveOutcome, linear_coefficients, solve, solve_verified};
pub use self::polynomial_system::{PolynomialSystem, SystemSolution};
pub use self::print::Target;
pub(crate) use self::roots::sort_roots;
pub use self::roots::{PolynomialRoots, Root, RootValue, RootsError, roots, roots_of_coefficients};
pub use self::verify::Verification;

/// What the linear system `A·x = b` has: one solution, a family, or none.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum LinSolution {
    /// Exactly one solution (rank A = rank [A | b] = number of unknowns).
    Unique(Matrix),
    /// Infinitely many solutions `x = particular + Σ tᵢ·nullspace_basis[i]`
    /// (rank A = rank [A | b] < number of unknowns).
    Infinite {
        /// One solution: the free unknowns set to zero.
        particular: Matrix,
        /// A basis of the nullspace of `A`, one column per free unknown.
        nullspace_basis: Vec<Matrix>,
        /// The free unknowns' indices (the non-pivot columns of `A`), ascending.
        free_columns: Vec<usize>,
    },
    /// No solution (rank A < rank [A | b]).
    None {
        /// The first equation (0-based row) that contradicts the equations above it.
        inconsistent_row: usize,
        /// A row vector `y` with `y·A = 0` and `y·b ≠ 0`: the combination of equations that
        /// reads `0 = y·b` (Fredholm's alternative), the proof that no solution exists.
        certificate: Matrix,
    },
}

/// The outcome of [`linsolve`]: the solution and the ranks that explain it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LinearSystemAnalysis {
    /// What was found.
    pub solution: LinSolution,
    /// The rank of the coefficient matrix `A`.
    pub rank_a: usize,
    /// The rank of the augmented matrix `[A | b]`.
    pub rank_augmented: usize,
    /// The number of unknowns (columns of `A`).
    pub n_unknowns: usize,
    /// The number of equations (rows of `A`).
    pub n_equations: usize,
    /// The pivot columns of `A` (the unknowns the others are solved for), ascending.
    pub pivot_columns: Vec<usize>,
}

/// Why a linear system could not be set up or solved.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum SolveError {
    /// The right-hand side does not fit the coefficient matrix.
    #[error(
        "linsolve: A is {}×{} but b is {}×{}; b must be a column with one entry per row of A",
        a_shape.0, a_shape.1, b_shape.0, b_shape.1
    )]
    RightHandSideShape {
        /// The shape of `A`.
        a_shape: (usize, usize),
        /// The shape of `b`.
        b_shape: (usize, usize),
    },
    /// An equation is not linear in the unknowns.
    #[error("solve: equation {} is not linear in the unknowns: term {term}", equation + 1)]
    Nonlinear {
        /// The 0-based index of the equation.
        equation: usize,
        /// The offending term, in input form.
        term: String,
    },
    /// An unknown is not a symbol or a function value.
    #[error("solve: the unknown `{unknown}` is not a symbol or a function value such as q(t)")]
    NotAnUnknown {
        /// The unknown, in input form.
        unknown: String,
    },
    /// A polynomial system has infinitely many solutions.
    #[error(
        "solve: the polynomial system has infinitely many solutions (no equation of its Gröbner basis fixes {unknown} given the unknowns after it); add equations or solve for fewer unknowns"
    )]
    PositiveDimensional {
        /// An unknown the basis leaves free, in input form.
        unknown: String,
    },
    /// The Gröbner basis of a polynomial system is beyond the engine's bounds.
    #[error("solve: the polynomial system is too large to solve exactly: {0}; try vpasolve")]
    PolynomialSystemTooLarge(String),
    /// The polynomial equation's roots could not be found.
    #[error("solve: {0}")]
    Roots(#[from] RootsError),
    /// A matrix operation failed.
    #[error(transparent)]
    Matrix(#[from] MatrixError),
    /// Arithmetic failed.
    #[error(transparent)]
    Math(#[from] MathError),
    /// The solution did not pass its check by substitution: a fault of the engine, reported
    /// instead of a doubtful answer.
    #[error("{operation}: the result could not be confirmed, so none is given: {detail}")]
    Unverified {
        /// The operation, `solve` or `linsolve`.
        operation: &'static str,
        /// What the check found.
        detail: String,
    },
}

/// Solves `A·x = b` exactly (MATLAB's `linsolve`, without its warnings: the outcome says what
/// was found). `b` is a column vector with one entry per row of `A`.
///
/// The ranks of `A` and `[A | b]` come from one elimination of the augmented matrix, processed
/// equation by equation; the solution from the pivot block `B` (see the module documentation)
/// as `x_pivots = B⁻¹·(b − A_free·x_free)`.
///
/// ```
/// use symlab_cas::{linsolve, matrix, rat, LinSolution, Matrix};
/// let a = matrix![[5, 3, 0], [2, 4, 1], [2, 0, 4]];
/// let b = Matrix::column([10, 6, 2]);
/// let analysis = linsolve(&a, &b).unwrap();
/// assert_eq!(analysis.solution, LinSolution::Unique(Matrix::column([rat(47, 31), rat(25, 31), rat(-8, 31)])));
/// assert_eq!((analysis.rank_a, analysis.rank_augmented), (3, 3));
/// assert!(analysis.verify(&a, &b).holds_exactly());
/// ```
pub fn linsolve(a: &Matrix, b: &Matrix) -> Result<LinearSystemAnalysis, SolveError> {
    Ok(linsolve_verified(a, b)?.value)
}

/// [`linsolve`] with the check the analysis passed ([`LinearSystemAnalysis::verify`]: A·x = b,
/// A·v = 0 for the nullspace, or the certificate of no solution). A failure is
/// [`SolveError::Unverified`].
///
/// ```
/// use symlab_cas::{linsolve_verified, matrix, Matrix};
/// let analysis = linsolve_verified(&matrix![[1, 1], [1, -1]], &Matrix::column([3, 1])).unwrap();
/// assert_eq!(analysis.check.to_string(), "checked: A·x = b exactly");
/// ```
pub fn linsolve_verified(
    a: &Matrix,
    b: &Matrix,
) -> Result<Verified<LinearSystemAnalysis>, SolveError> {
    let analysis = linsolve_unverified(a, b)?;
    let check = analysis
        .verify(a, b)
        .to_check(CheckMethod::LinearSystem)
        .map_err(|detail| SolveError::Unverified {
            operation: "linsolve",
            detail,
        })?;
    Ok(Verified {
        value: analysis,
        check,
    })
}

/// The analysis of `A·x = b`, unchecked.
pub(crate) fn linsolve_unverified(
    a: &Matrix,
    b: &Matrix,
) -> Result<LinearSystemAnalysis, SolveError> {
    if b.n_cols() != 1 || b.n_rows() != a.n_rows() {
        return Err(SolveError::RightHandSideShape {
            a_shape: a.shape(),
            b_shape: b.shape(),
        });
    }
    let n_unknowns = a.n_cols();
    let augmented = Matrix::hstack(&[a, b])?;
    let found = incremental_pivots(&augmented, Some(n_unknowns))?;
    let rank_augmented = found.independent_rows.len();
    let a_rows: Vec<(usize, usize)> = found
        .independent_rows
        .iter()
        .copied()
        .filter(|&(_, pivot)| pivot < n_unknowns)
        .collect();
    let mut pivot_columns: Vec<usize> = a_rows.iter().map(|&(_, pivot)| pivot).collect();
    pivot_columns.sort_unstable();
    let pivots = PivotStructure {
        rank: a_rows.len(),
        pivot_columns: pivot_columns.clone(),
        independent_rows: a_rows.iter().map(|&(row, _)| row).collect(),
    };
    let solution = match found.first_dependent_contradiction {
        Some(inconsistent_row) => LinSolution::None {
            inconsistent_row,
            certificate: inconsistency_certificate(a, b)?,
        },
        None => {
            let block = a.pivot_block(&pivots);
            let mut x = vec![Expr::zero(); n_unknowns];
            if pivots.rank > 0 {
                let rhs = b
                    .select(&pivots.independent_rows, &[0])
                    .unwrap_or_else(|| Matrix::zeros(pivots.rank, 1));
                let solved = solve_with_block(&block, &rhs)?;
                for (index, &col) in pivots.pivot_columns.iter().enumerate() {
                    x[col] = solved.entries()[index];
                }
            }
            let particular = Matrix::column(x);
            let free_columns: Vec<usize> = (0..n_unknowns)
                .filter(|col| !pivots.pivot_columns.contains(col))
                .collect();
            if free_columns.is_empty() {
                LinSolution::Unique(particular)
            } else {
                LinSolution::Infinite {
                    particular,
                    nullspace_basis: a.nullspace_from(&pivots)?,
                    free_columns,
                }
            }
        }
    };
    Ok(LinearSystemAnalysis {
        solution,
        rank_a: pivots.rank,
        rank_augmented,
        n_unknowns,
        n_equations: a.n_rows(),
        pivot_columns,
    })
}

/// A row vector `y` with `y·A = 0` and `y·b ≠ 0`, from the nullspace of `Aᵀ`.
fn inconsistency_certificate(a: &Matrix, b: &Matrix) -> Result<Matrix, SolveError> {
    for candidate in a.transpose().nullspace()? {
        let value = candidate.transpose().try_mul(b)?.entries()[0];
        if !crate::matrix::elimination::is_zero_entry(value)? {
            return Ok(candidate.transpose());
        }
    }
    Ok(Matrix::zeros(1, a.n_rows()))
}

impl LinSolution {
    /// The solution, if it is unique.
    pub fn unique(&self) -> Option<&Matrix> {
        match self {
            LinSolution::Unique(x) => Some(x),
            _ => None,
        }
    }

    /// The parametric solution `x = p + Σ tᵢ·vᵢ` with the given parameters (one per nullspace
    /// vector); the unique solution itself for `Unique`; `None` when there is no solution or
    /// the number of parameters is wrong.
    pub fn parametric_with(&self, parameters: &[Expr]) -> Option<Matrix> {
        match self {
            LinSolution::Unique(x) => Some(x.clone()),
            LinSolution::Infinite {
                particular,
                nullspace_basis,
                ..
            } if parameters.len() == nullspace_basis.len() => {
                let mut sum = particular.clone();
                for (&parameter, vector) in parameters.iter().zip(nullspace_basis) {
                    sum = sum.try_add(&vector.try_scale(parameter).ok()?).ok()?;
                }
                Some(sum)
            }
            _ => None,
        }
    }

    /// The parameters `t₁, t₂, …` (symbols `t_1`, `t_2`, …), one per nullspace vector.
    pub fn parameters(&self) -> Vec<Expr> {
        match self {
            LinSolution::Infinite {
                nullspace_basis, ..
            } => (1..=nullspace_basis.len())
                .map(|index| crate::assume::sym(&format!("t_{index}")))
                .collect(),
            _ => Vec::new(),
        }
    }

    /// The parametric solution in the parameters of [`LinSolution::parameters`].
    pub fn parametric(&self) -> Option<Matrix> {
        self.parametric_with(&self.parameters())
    }
}

impl LinearSystemAnalysis {
    /// The number of free parameters of the solution set (0 for a unique solution; also 0
    /// when there is no solution).
    pub fn n_free(&self) -> usize {
        match &self.solution {
            LinSolution::Infinite { free_columns, .. } => free_columns.len(),
            _ => 0,
        }
    }

    /// A one-sentence explanation of the outcome from the ranks (Rouché–Capelli), in
    /// Markdown with `$…$` math, e.g. "rank A = rank [A | b] = 3 = number of unknowns: …".
    pub fn explanation(&self) -> String {
        let ranks = format!(
            "$\\operatorname{{rank}} A = {}$, $\\operatorname{{rank}} [A \\mid b] = {}$, ${}$ unknowns",
            self.rank_a, self.rank_augmented, self.n_unknowns
        );
        match &self.solution {
            LinSolution::Unique(_) => format!(
                "{ranks}: both ranks equal the number of unknowns, so there is exactly one solution."
            ),
            LinSolution::Infinite { free_columns, .. } => format!(
                "{ranks}: the ranks agree, so the system is consistent, but {} of the unknowns {} free, so there are infinitely many solutions (a {}-parameter family).",
                free_columns.len(),
                if free_columns.len() == 1 { "is" } else { "are" },
                free_columns.len()
            ),
            LinSolution::None {
                inconsistent_row, ..
            } => format!(
                "{ranks}: the augmented matrix has the larger rank, so the equations contradict each other (equation {} cannot hold together with the ones above it) and there is no solution.",
                inconsistent_row + 1
            ),
        }
    }
}

#[cfg(test)]
mod tests;
