//! The error type of the polynomial layer.
//!
//! Invariant: every fallible public function of this crate returns
//! [`PolyError`]; outcomes that are not failures (a polynomial that is not
//! divisible, a number without a reciprocal) are `Option`s instead.

/// Why a polynomial operation could not be carried out.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum PolyError {
    /// The divisor of a division or remainder is the zero polynomial.
    #[error("division by the zero polynomial")]
    DivisionByZero,
    /// `div_rem` needs a divisor whose leading coefficient in the chosen
    /// variable is a number; use `pseudo_rem` or `exact_div` otherwise.
    #[error(
        "the divisor's leading coefficient in variable {variable} is not a constant; \
         use pseudo_rem or exact_div"
    )]
    LeadingCoefficientNotConstant {
        /// The variable in which the division was asked for.
        variable: usize,
    },
    /// The operation is defined for polynomials in one variable only.
    #[error("expected a polynomial in at most one variable, found variables {variables:?}")]
    NotUnivariate {
        /// The variables the polynomial actually depends on.
        variables: Vec<usize>,
    },
    /// A variable index is not below the number of variables it must fit in.
    #[error("variable index {variable} is out of range for {n_vars} variables")]
    VariableOutOfRange {
        /// The offending index.
        variable: usize,
        /// The number of variables available.
        n_vars: usize,
    },
    /// A Gröbner basis computation went past its bounds.
    #[error("the Gröbner basis computation went past its bound of {limit}")]
    GroebnerTooLarge {
        /// The bound that was reached, in words.
        limit: String,
    },
}
