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
//! 3. **Algorithms.** [`gcd()`], [`cofactors`] and [`lcm`] (Brown's modular
//!    gcd over word-size primes first, then the heuristic gcd and an exact
//!    subresultant fallback; always verified);
//!    [`square_free`], [`factor()`] and [`rational_roots`]; [`groebner_basis`]
//!    (lexicographic, Buchberger with his criteria, bounded by [`GroebnerLimits`]).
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
//! * Costs grow with the degree, not only with the number of terms:
//!   division, remainders and root finding walk through the powers of one
//!   variable, so `x^1000000 - 1` is representable but slow to factor.
//! * [`gcd()`] first runs Brown's dense modular algorithm (`modular.rs`)
//!   when the coefficients are machine integers after clearing
//!   denominators, both inputs have the same variables, and the dense size
//!   (the product of `degree + 1` over the variables) is at most 2¹⁶ and at
//!   most 64 times the number of terms; the gcd's coefficients may reach
//!   about 2¹²³. Outside that, the heuristic gcd and dense interpolation
//!   over Q are used, whose cost also grows like the dense size (about
//!   40 ms for random eight-variable inputs of degree 4 in a release
//!   build); there is no sparse (Zippel) interpolation yet.
//! * [`factor()`] splits contents, multiplicities, linear and quadratic
//!   univariate factors, polynomials quadratic in some variable with a
//!   square discriminant, and homogeneous polynomials; it does not split
//!   every multivariate polynomial into irreducibles (no Hensel lifting),
//!   nor univariate products of irreducible cubics or higher. The
//!   documentation of [`factor()`] lists exactly what is found.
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
mod groebner;
mod integer;
mod modular;
mod poly;
mod rational;

pub use error::PolyError;
pub use factor::{Factorisation, factor, rational_roots, square_free};
pub use gcd::{cofactors, gcd, lcm};
pub use groebner::{GroebnerLimits, groebner_basis};
pub use num_bigint::BigInt;
pub use poly::Poly;
pub use rational::{ParseRationalError, Rational};
