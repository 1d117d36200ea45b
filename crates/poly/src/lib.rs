//! Exact rational numbers and sparse multivariate polynomials over Q: arithmetic, gcd, factorisation.
//!
//! This crate is the polynomial layer of symlab. It knows nothing about
//! symbolic expressions: the engine (`symlab-cas`) maps each kernel
//! (a symbol, `sin(q)`, `√2`, …) to a variable index `0..n_vars` and back.
//!
//! # Levels
//!
//! 1. **Numbers.** [`Rational`]: exact, arbitrary precision, with an
//!    `i64/i64` fast path; always in lowest terms, so `==` and `Hash` are
//!    numeric equality. [`BigInt`] is re-exported for the big parts.
//! 2. **Polynomials.** [`Poly`]: a sparse polynomial over Q in a fixed
//!    number of variables with ring arithmetic (`+ - *` on owned values and
//!    references), structure queries (`degree`, `coefficients_in`, …),
//!    calculus and evaluation, and division: [`Poly::exact_div`],
//!    [`Poly::div_rem`], [`Poly::pseudo_rem`], [`Poly::resultant`].
//! 3. **Algorithms.** [`gcd`], [`cofactors`] and [`lcm`] (heuristic gcd
//!    with an exact subresultant fallback, always verified);
//!    [`square_free`], [`factor`] and [`rational_roots`].
//!
//! # Conventions
//!
//! * Terms are kept in lexicographic order with variable 0 most
//!   significant, leading term first; see [`Poly`] for why.
//! * Polynomials with different `n_vars` can be combined: the smaller is
//!   read as not depending on the extra variables.
//! * A gcd or a factor is *primitive* (integer coefficients with gcd 1)
//!   with a positive leading coefficient; numbers go into
//!   [`Factorisation::unit`].
//!
//! # Limits
//!
//! * Exponents are `u32`. An operation whose result would need a larger
//!   exponent panics with a message saying so; that is the only panic
//!   reachable from this API.
//! * [`factor`] splits contents, multiplicities, linear and quadratic
//!   univariate factors, linear factors with a numeric root, and
//!   homogeneous polynomials; it does not split every multivariate
//!   polynomial into irreducibles (no Hensel lifting). The `factor` module
//!   documentation lists exactly what is found.
//!
//! # Example
//!
//! ```
#![doc = include_str!("../examples/front_page.rs")]
//! ```

mod division;
mod error;
mod factor;
mod gcd;
mod integer;
mod poly;
mod rational;

pub use error::PolyError;
pub use factor::{Factorisation, factor, rational_roots, square_free};
pub use gcd::{cofactors, gcd, lcm};
pub use num_bigint::BigInt;
pub use poly::Poly;
pub use rational::{ParseRationalError, Rational};
