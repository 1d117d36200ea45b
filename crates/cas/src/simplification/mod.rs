//! Simplification: structural transformations (`subs`, `expand`, `collect`), the bridge from
//! expressions to polynomials in kernels, rational normal forms, `simplify`, the trigonometric
//! normal form, partial fractions, coefficients and rewriting.
//!
//! Invariant: every transformation returns an expression equal in value to its input;
//! `kernels.rs` is the one place an expression becomes a polynomial over Q in general kernels,
//! and `trig_normal_form/` the one place it becomes a sparse polynomial in sines, cosines and
//! atoms (the trig normal form, whose reduction modulo `sin² + cos² = 1` `trig.rs` applies to
//! the former); `angle_addition.rs` is the one statement of the addition theorems that both
//! use.

pub(crate) mod angle_addition;
pub(crate) mod kernels;
pub(crate) mod partial_fractions;
pub(crate) mod polynomial_parts;
pub(crate) mod rational_function;
pub(crate) mod rewrite;
pub(crate) mod shortest_form;
pub(crate) mod simplify;
pub(crate) mod transform;
pub(crate) mod trig;
pub(crate) mod trig_normal_form;
