//! The trig normal form: a canonical expanded form for polynomials in sines, cosines and other
//! kernels, computed by two routes (sparse polynomials in [`polynomial`], a rewrite of the
//! expression graph in [`expression`]), and the one statement of the reduction modulo
//! `sin² + cos² = 1` ([`pythagorean_reduction`]) that both routes, `simplify` and `is_zero`
//! (through `trig.rs`) apply.
//!
//! Invariant: [`trig_normal_form`] never changes the value of an expression, and for a
//! polynomial in `sin(aⱼ)`, `cos(aⱼ)` and other kernels, where every angle is an integer
//! combination of independent atoms `aⱼ` (symbols, function values such as φ₁(t)), the result
//! is unique: two such expressions are equal exactly when their normal forms are the same
//! handle. So a normal form equal to 0 is a proof, not a sample.
//!
//! # The steps
//!
//! 1. Angles that are sums are split by the addition theorems
//!    `sin(a + b) = sin a cos b + cos a sin b`, `cos(a + b) = cos a cos b − sin a sin b`, and
//!    integer multiples `n·a` (|n| ≤ [`MAX_ANGLE_MULTIPLE`]) as `(n − 1)·a + a`; both routes
//!    apply the theorems of `angle_addition.rs`, each in its own arithmetic.
//! 2. The result is expanded: products multiplied out, like terms collected, zero coefficients
//!    dropped.
//! 3. The Pythagorean reduction: in every monomial, a power `eᵏ` (`k ≥ 2`) of the *eliminated*
//!    function of an angle becomes `e^(k mod 2) · (1 − f²)^h` with `h = ⌊k/2⌋`, written out as
//!    `e^(k mod 2) · Σⱼ C(h, j)·(−1)ʲ·f^(2j)`, where `f` is the other function of the same
//!    angle; so every monomial has degree ≤ 1 in each eliminated function. Which function is
//!    eliminated is the caller's parameter: this normal form eliminates sine powers (sines
//!    at most linear); `is_zero` eliminates cosine powers and `simplify` tries both, per
//!    angle (`trig.rs`). A reduction of more than `MAX_REDUCTION_TERMS` terms
//!    ([`exceeds_reduction_bound`]) is refused: an error here, left unreduced in `simplify`.
//!
//! Either choice in step 3 gives the classical basis of the quotient ring
//! `Q[sin a, cos a]/(sin²a + cos²a − 1)` (reduction by the one-element Gröbner basis
//! `{sin²a + cos²a − 1}`; Cox, Little and O'Shea, *Ideals, Varieties, and Algorithms*, §2.6
//! and §5.2), which is why the result is unique.
//!
//! # The two routes
//!
//! [`trig_normal_form`] first converts the expression to a [`TrigPolynomial`] of a
//! [`TrigKernelTable`] (the steps on flat term tables: step 1 when a sine or cosine is read,
//! step 2 as the product of monomials, step 3 on every monomial made), which is fast, and in
//! which derivatives, time derivatives and substitutions also work term by term. What that
//! representation cannot hold (listed in [`polynomial`]) goes through the expression route,
//! steps 1–3 as written, which computes the result or refuses it with the engine's error. The
//! form is unique, so both routes give the same expression (a tested claim, `tests.rs`).
//!
//! Why this stays beside `simplify`: `simplify` returns the *shortest* of several equal forms,
//! which is good for reading but not canonical, while a derivation needs a canonical expanded
//! polynomial (coefficients read off by differentiation, matrices compared entry by entry,
//! a determinant that is the same handle each time). Quotients are not brought to a common
//! denominator here; deciding whether something is zero is `is_zero`'s job.

pub(crate) mod expression;
pub(crate) mod polynomial;
#[cfg(test)]
mod tests;

use symlab_poly::Rational;

use crate::error::MathError;
use crate::expr::{Expr, View};
use crate::kernels::MAX_REDUCTION_TERMS;

pub use self::polynomial::{TrigKernelId, TrigKernelTable, TrigMonomial, TrigPolynomial};

/// The largest integer multiple `n` in `sin(n·a)` that step 1 expands; larger multiples stay
/// kernels of their own (the normal form is then unique only among expressions that use them
/// in the same way).
pub const MAX_ANGLE_MULTIPLE: i64 = 12;

/// The trig normal form of `value`: angles split into atoms, expanded, and sines at most
/// linear (reduced modulo `sin² + cos² = 1`); the steps are numbered in the documentation of
/// `simplification/trig_normal_form/`. Unique for polynomials in sines and cosines of integer
/// combinations of atoms, so equal values give the same handle.
///
/// ```
/// use symlab_cas::{coord, cos, sin, trig_normal_form};
/// let [a, b] = [coord("phi_1"), coord("phi_2")];
/// let left = cos(b - a);
/// let right = cos(a) * cos(b) + sin(a) * sin(b);
/// assert_eq!(trig_normal_form(left - right).unwrap(), 0.into());
/// assert_eq!(trig_normal_form(sin(a).pow(2) + cos(a).pow(2)).unwrap(), 1.into());
/// ```
pub fn trig_normal_form(value: Expr) -> Result<Expr, MathError> {
    TrigNormaliser::default().normal_form(value)
}

/// [`trig_normal_form`] for many expressions that share parts (the entries of one matrix):
/// one [`TrigKernelTable`] converts each shared part once.
#[derive(Default)]
pub struct TrigNormaliser {
    table: TrigKernelTable,
}

impl TrigNormaliser {
    /// A normaliser with an empty table.
    pub fn new() -> TrigNormaliser {
        TrigNormaliser::default()
    }

    /// The trig normal form of `value`, through this normaliser's table where the polynomial
    /// route holds it, by the expression route otherwise.
    pub fn normal_form(&mut self, value: Expr) -> Result<Expr, MathError> {
        if matches!(
            value.view(),
            View::Number(_) | View::Symbol(_) | View::Applied { .. }
        ) {
            return Ok(value);
        }
        match self.table.polynomial_of(value) {
            Some(polynomial) => self.table.to_expr(&polynomial),
            None => expression::trig_normal_form_by_rewriting(value),
        }
    }
}

/// Step 3 for one power: `e^power = e^remainder · Σ coefficient·f^kept_power`, returned as
/// `remainder` and the `(kept_power, coefficient)` pairs, where `e` is the eliminated and `f`
/// the kept function of one angle (see the module documentation). For `power < 2` this is
/// `e^power · 1`. The pairs are `(2j, C(h, j)·(−1)ʲ)` for `j = 0, …, h`, `h = ⌊power/2⌋`,
/// made one at a time; check [`exceeds_reduction_bound`] before asking for a large power.
pub(crate) fn pythagorean_reduction(power: u32) -> (u32, PythagoreanTerms) {
    let terms = PythagoreanTerms {
        half: power / 2,
        next: 0,
        binomial: Rational::one(),
    };
    (power % 2, terms)
}

/// Whether step 3 for `power` would write more than `MAX_REDUCTION_TERMS` terms
/// (`⌊power/2⌋ + 1` of them).
pub(crate) fn exceeds_reduction_bound(power: u64) -> bool {
    (power / 2).saturating_add(1) as f64 > MAX_REDUCTION_TERMS
}

/// The error of a route asked to reduce a power past [`exceeds_reduction_bound`].
pub(crate) fn reduction_too_large(power: u64) -> MathError {
    MathError::TooLarge {
        operation: "trig_normal_form",
        estimated_terms: format!("{:.3e}", (power / 2).saturating_add(1) as f64),
        limit: MAX_REDUCTION_TERMS as u64,
    }
}

/// The terms `C(h, j)·(−1)ʲ·f^(2j)` of `(1 − f²)^h`, as `(2j, C(h, j)·(−1)ʲ)` for
/// `j = 0, …, h`.
pub(crate) struct PythagoreanTerms {
    half: u32,
    next: u32,
    /// `C(h, next)`.
    binomial: Rational,
}

impl Iterator for PythagoreanTerms {
    type Item = (u32, Rational);

    fn next(&mut self) -> Option<(u32, Rational)> {
        if self.next > self.half {
            return None;
        }
        let j = self.next;
        let coefficient = if j.is_multiple_of(2) {
            self.binomial.clone()
        } else {
            -&self.binomial
        };
        // C(h, j + 1) = C(h, j)·(h − j)/(j + 1).
        let ratio = Rational::new(i64::from(self.half - j), i64::from(j) + 1).unwrap_or_default();
        self.binomial = &self.binomial * &ratio;
        self.next += 1;
        Some((2 * j, coefficient))
    }
}
