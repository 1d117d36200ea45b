//! The core expression and its canonical rules: the `Expr` handle and its arena, numbers,
//! constants, symbols with assumptions and sign queries, the construction rules, the total
//! order, rebuilding, operators, equations, parsing, piecewise values and the engine's error
//! enums.
//!
//! Invariant: every expression is built through `canonical.rs`, whose numbered rules are the
//! only normalisation that happens without being asked for.

pub(crate) mod arena;
pub(crate) mod assume;
pub(crate) mod canonical;
pub(crate) mod constant;
pub(crate) mod equation;
pub(crate) mod error;
pub(crate) mod expr;
pub(crate) mod number;
pub(crate) mod ops;
pub(crate) mod order;
pub(crate) mod parse;
pub(crate) mod piecewise;
pub(crate) mod rebuild;
pub(crate) mod sign;
pub(crate) mod stack;
