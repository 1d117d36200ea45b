//! The error types of the engine, one `thiserror` enum per kind of failure.
//!
//! Invariant: every fallible public operation returns one of these, and each
//! message says what failed and why, in words a user of the book understands.

use thiserror::Error;

/// Arithmetic that has no value as an expression.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum MathError {
    /// An exact zero was divided by, or raised to a negative power.
    #[error("division by zero (an exact 0 was raised to a negative power)")]
    DivisionByZero,
    /// A float computation gave NaN (for example `inf - inf` or `0.0 * inf`).
    #[error("the float computation is indeterminate (it gave NaN)")]
    IndeterminateFloat,
    /// A float computation overflowed to infinity.
    #[error("the float computation overflowed (the result is not finite)")]
    FloatOverflow,
    /// A NaN or an infinity was given where a number was expected.
    #[error("NaN and infinities are not numbers that an expression can hold")]
    NotANumber,
    /// The result would be too large to build (for example expanding `(x + y)^1000000`).
    #[error(
        "{operation}: the result would have about {estimated_terms} terms, more than the limit of {limit}"
    )]
    TooLarge {
        /// The operation that was refused, e.g. `expand`.
        operation: &'static str,
        /// An estimate of the number of terms of the result, e.g. `1.000e6`.
        estimated_terms: String,
        /// The largest number of terms the operation builds.
        limit: u64,
    },
}

/// Why an expression could not be evaluated to an `f64`.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum EvalError {
    /// A symbol of the expression has no value in the map.
    #[error("no value given for the symbol `{name}`")]
    MissingSymbol {
        /// The name of the symbol without a value.
        name: String,
    },
    /// An undefined function such as `y(t)` has no numeric meaning.
    #[error("the undefined function `{name}` cannot be evaluated numerically")]
    UndefinedFunction {
        /// The name of the function.
        name: String,
    },
    /// The value is not a finite real number (e.g. `log(-1)`, `1/0`).
    #[error("the value of `{expression}` is not a finite real number")]
    NotFinite {
        /// The subexpression whose value is not finite, in input form.
        expression: String,
    },
}

/// Why an assumption could not be attached to an expression.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum AssumptionError {
    /// Assumptions can only be attached to symbols.
    #[error("assumptions can only be attached to a symbol, not to `{expression}`")]
    NotASymbol {
        /// The expression, in input form.
        expression: String,
    },
    /// The new assumption leaves no possible value.
    #[error("the assumptions on `{name}` contradict each other (no value satisfies all of them)")]
    Contradictory {
        /// The symbol's name.
        name: String,
    },
}

/// Why a text could not be parsed into an expression or equation.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum ParseError {
    /// The text does not follow the grammar at `position`.
    #[error("parse error at byte {position}: expected {expected}")]
    Unexpected {
        /// Byte offset into the text where the problem was found.
        position: usize,
        /// What the parser expected there, e.g. "`)`" or "an expression".
        expected: String,
    },
    /// Nesting deeper than the parser's limit.
    #[error("parse error at byte {position}: nesting deeper than {limit} levels")]
    TooDeep {
        /// Byte offset where the limit was exceeded.
        position: usize,
        /// The nesting limit.
        limit: usize,
    },
    /// The text is well-formed but its value is undefined (e.g. `1/0`).
    #[error("parse error at byte {position}: {source}")]
    Math {
        /// Byte offset of the operation.
        position: usize,
        /// The arithmetic failure.
        source: MathError,
    },
}
