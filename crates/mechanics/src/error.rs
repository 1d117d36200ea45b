//! The error type of the mechanics crate.
//!
//! Invariant: every message names what did not fit and why (the shape, the coordinate, the
//! equation and its residual), so a reader of the book sees the cause without the code.
//! Outcomes that are answers rather than failures (a matrix that is not a rotation, a
//! matrix that is not skew-symmetric) are enums in their own modules, not errors.

use symlab_cas::{CalculusError, EvalError, MathError, MatrixError, SolveError};
use thiserror::Error;

/// Why a mechanics computation has no result.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum MechanicsError {
    /// A vector or matrix argument has the wrong shape.
    #[error("{what} must be a {}×{} matrix, not a {}×{} one", expected.0, expected.1, found.0, found.1)]
    Shape {
        /// What the argument is, e.g. "a body-frame inertia tensor".
        what: &'static str,
        /// The required (rows, columns).
        expected: (usize, usize),
        /// The given (rows, columns).
        found: (usize, usize),
    },
    /// A generalized coordinate is not a coordinate value `q(t)`.
    #[error(
        "`{expression}` is not a generalized coordinate: use coord(\"name\"), the value q(t) (not q̇, not a symbol)"
    )]
    NotACoordinate {
        /// The offending expression, in input form.
        expression: String,
    },
    /// A generalized coordinate is listed twice.
    #[error("the generalized coordinate `{name}` is listed twice")]
    DuplicateCoordinate {
        /// The coordinate's name.
        name: String,
    },
    /// A model needs at least one generalized coordinate.
    #[error("a Lagrange model needs at least one generalized coordinate")]
    NoCoordinates,
    /// The number of generalized forces differs from the number of coordinates.
    #[error("{found} generalized forces were given for {expected} generalized coordinates")]
    ForceCount {
        /// The number of coordinates.
        expected: usize,
        /// The number of forces given.
        found: usize,
    },
    /// An input is not a symbol (inputs are differentiated with respect to).
    #[error("the input `{expression}` is not a symbol")]
    NotAnInput {
        /// The offending expression, in input form.
        expression: String,
    },
    /// The matrix Ṙ·Rᵀ is not skew-symmetric, so the matrix was not a rotation.
    #[error(
        "Ṙ·Rᵀ is not skew-symmetric: entry ({row}, {col}) plus its transpose partner is `{residual}`, not 0 — is the matrix a rotation?"
    )]
    NotSkewSymmetric {
        /// 1-based row of the offending entry.
        row: usize,
        /// 1-based column of the offending entry.
        col: usize,
        /// S_rc + S_cr after the normal form, in input form.
        residual: String,
    },
    /// An equation is not linear in the accelerations (the kinetic energy is not quadratic
    /// in the velocities), so there is no mass matrix.
    #[error(
        "equation {equation} is not linear in the accelerations: the coefficient of the second derivative of `{coordinate}` still contains accelerations"
    )]
    NotLinearInAccelerations {
        /// 1-based equation index.
        equation: usize,
        /// The coordinate, in input form.
        coordinate: String,
    },
    /// An energy, the dissipation function or a generalized force contains an acceleration;
    /// the Lagrange formalism needs them as functions of q and q̇ (and inputs) only.
    #[error(
        "the {what} contains the acceleration of `{coordinate}`; it must depend on q and q̇ only"
    )]
    AccelerationInModel {
        /// Which part of the model, e.g. "kinetic energy".
        what: &'static str,
        /// The coordinate, in input form.
        coordinate: String,
    },
    /// Whether Ṙ·Rᵀ is skew-symmetric could not be decided.
    #[error(
        "cannot decide whether Ṙ·Rᵀ is skew-symmetric: `{residual}` is neither proved zero nor non-zero at any sample point"
    )]
    SkewSymmetryUndecided {
        /// The undecided entry of S + Sᵀ, in input form.
        residual: String,
    },
    /// The mass matrix is singular, so the accelerations are not determined.
    #[error("the mass matrix M(q) is singular (det M = 0): {context}")]
    SingularMassMatrix {
        /// Where it was needed.
        context: &'static str,
    },
    /// An equation depends nonlinearly on an input that must be solved for.
    #[error("equation {equation} is not linear in the holding input `{input}`")]
    NonlinearInput {
        /// 1-based equation index.
        equation: usize,
        /// The input, in input form.
        input: String,
    },
    /// The static equations do not determine the unknown holding inputs uniquely.
    #[error("the static equations {outcome}, so the holding inputs {inputs} are not determined")]
    HoldingInputNotUnique {
        /// What the linear solve found ("have no solution", "have infinitely many solutions").
        outcome: &'static str,
        /// The unknown inputs, in input form.
        inputs: String,
    },
    /// The operating point does not satisfy the equations of motion at rest.
    #[error(
        "the operating point is not an equilibrium: equation {equation} leaves the residual `{residual}`"
    )]
    NotAnEquilibrium {
        /// 1-based equation index.
        equation: usize,
        /// The residual after substitution and normal form, in input form.
        residual: String,
    },
    /// The operating point gives no value to a state or input.
    #[error("the operating point gives no value for `{name}`")]
    MissingOperatingValue {
        /// The state or input, in input form.
        name: String,
    },
    /// A numeric evaluation needs a value the caller did not give.
    #[error("numeric evaluation: {0}")]
    Eval(#[from] EvalError),
    /// A matrix operation failed.
    #[error(transparent)]
    Matrix(#[from] MatrixError),
    /// A linear solve failed.
    #[error(transparent)]
    Solve(#[from] SolveError),
    /// A derivative could not be formed.
    #[error(transparent)]
    Calculus(#[from] CalculusError),
    /// Arithmetic failed.
    #[error(transparent)]
    Math(#[from] MathError),
}
