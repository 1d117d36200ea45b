//! Equations `lhs = rhs` as values (not expression nodes).
//!
//! Invariant: an equation is just its two sides; it is never simplified or
//! moved to one side behind the user's back.

use std::fmt;

use crate::expr::Expr;

/// An equation `lhs = rhs`, as written by [`eq`] or parsed from `a = b`.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub struct Equation {
    /// The left-hand side.
    pub lhs: Expr,
    /// The right-hand side.
    pub rhs: Expr,
}

/// The equation `lhs = rhs`.
pub fn eq(lhs: impl Into<Expr>, rhs: impl Into<Expr>) -> Equation {
    Equation {
        lhs: lhs.into(),
        rhs: rhs.into(),
    }
}

impl Equation {
    /// `lhs - rhs`, the expression that is zero when the equation holds.
    pub fn difference(&self) -> Result<Expr, crate::error::MathError> {
        self.lhs.try_sub(self.rhs)
    }
}

impl fmt::Display for Equation {
    /// The plain Unicode form, e.g. `5·x₁ + 3·x₂ = 10`.
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(formatter, "{}", self.to_plain())
    }
}
