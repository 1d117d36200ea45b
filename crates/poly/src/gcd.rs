//! Greatest common divisors of multivariate polynomials over Q, contents
//! and primitive parts with respect to one variable, resultants and
//! discriminants.
//!
//! Invariant: a gcd returned from here is never a guess. Every candidate
//! produced by a heuristic or by evaluation is accepted only after exact
//! division of both inputs, and the last resort is an exact algorithm.
//! Results are normalised: primitive (integer coefficients with gcd 1) with
//! a positive leading coefficient in lex order; `gcd(0, 0) = 0`.
//!
//! [`gcd`] tries, in order:
//!
//! 1. Brown's modular algorithm over primes below 2³¹ (`modular.rs`), for
//!    inputs with machine-integer coefficients and a modest dense size —
//!    the usual case, and much the fastest; when it declines:
//! 2. trivial cases: a zero, a constant, equal inputs, a single term;
//! 3. degree bounds from univariate images modulo a prime (Brown 1971): a
//!    bound of zero in every variable proves the inputs coprime, which is
//!    the usual outcome when cancelling a fraction;
//! 4. a variable that occurs in only one input, which reduces the problem
//!    to the content of that input;
//! 5. the heuristic gcd GCDHEU (Char, Geddes & Gonnet 1989, "GCDHEU:
//!    Heuristic polynomial GCD algorithm based on integer GCD
//!    computation", J. Symbolic Computation 7), fast for few variables;
//! 6. evaluation of the last variable and interpolation of the image gcds
//!    (Brown 1971, dense scheme over Q), fast for many variables of low
//!    degree;
//! 7. the recursive subresultant algorithm (Collins 1967, Brown & Traub
//!    1971; Cohen, *A Course in Computational Algebraic Number Theory*,
//!    Algorithm 3.3.1), exact and always applicable.

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, ToPrimitive, Zero};

use crate::poly::Poly;
use crate::rational::Rational;

/// The greatest common divisor over Q, normalised to be primitive with a
/// positive leading coefficient. `gcd(0, b)` is `b` normalised and
/// `gcd(0, 0) = 0`. The result has `max(a.n_vars(), b.n_vars())` variables.
///
/// Never a guess: candidates from the fast methods are accepted only after
/// exact division of both inputs. In order: Brown's modular algorithm over
/// word-size primes, when the coefficients are machine integers and the
/// dense size is modest (the usual case); trivial cases; degree bounds
/// from images modulo a prime, which prove most coprime pairs coprime at
/// once; reduction to a content when a variable occurs in one input only;
/// the heuristic gcd GCDHEU (Char, Geddes & Gonnet 1989) for few
/// variables; evaluation and interpolation (Brown 1971) for many; and the
/// exact recursive subresultant algorithm (Collins 1967, Brown & Traub
/// 1971) as the last resort.
///
/// ```
/// use symlab_poly::{gcd, Poly, Rational};
/// let x = Poly::var(0, 2);
/// let y = Poly::var(1, 2);
/// let a = (&x + &y) * (&x - &y);
/// let b = (&x + &y).pow(2).scale(&Rational::from(6));
/// assert_eq!(gcd(&a, &b), &x + &y);
/// ```
pub fn gcd(a: &Poly, b: &Poly) -> Poly {
    let n_vars = a.n_vars().max(b.n_vars());
    if a.n_terms() > 1
        && b.n_terms() > 1
        && let Some(result) = crate::modular::modular_gcd(&widened(a, n_vars), &widened(b, n_vars))
    {
        return result;
    }
    classical_gcd(a, b)
}

/// [`gcd`] without the modular method at the top level: steps 2–7 of the
/// module documentation (recursive calls go through [`gcd`] again). Kept
/// separate so that tests can compare the two.
pub(crate) fn classical_gcd(a: &Poly, b: &Poly) -> Poly {
    let n_vars = a.n_vars().max(b.n_vars());
    let a = a.extend_vars(n_vars).primitive_part();
    let b = b.extend_vars(n_vars).primitive_part();
    if a.is_zero() {
        return b;
    }
    if b.is_zero() || a == b {
        return a;
    }
    if a.is_constant() || b.is_constant() {
        return Poly::one(n_vars);
    }
    if a.n_terms() == 1 {
        return monomial_gcd(&a, &b);
    }
    if b.n_terms() == 1 {
        return monomial_gcd(&b, &a);
    }
    let degree_bounds = gcd_degree_bounds(&a, &b);
    if degree_bounds.iter().all(|&bound| bound == 0) {
        return Poly::one(n_vars);
    }
    // A variable in only one input: the gcd divides the other's content.
    if let Some(variable) =
        (0..n_vars).find(|&variable| a.depends_on(variable) != b.depends_on(variable))
    {
        return if a.depends_on(variable) {
            gcd(&a.content_in(variable), &b)
        } else {
            gcd(&a, &b.content_in(variable))
        };
    }
    let mut budget = HEURISTIC_EVALUATION_BUDGET;
    if heuristic_is_promising(&a, &b)
        && let Some(candidate) = heuristic_integer_gcd(&a, &b, &mut budget)
    {
        return candidate.primitive_part();
    }
    if let Some(candidate) = interpolation_gcd(&a, &b, &degree_bounds) {
        return candidate;
    }
    recursive_gcd(&a, &b, &degree_bounds)
}

/// `poly` with `n_vars` variables, borrowed when it has them already.
fn widened(poly: &Poly, n_vars: usize) -> std::borrow::Cow<'_, Poly> {
    if poly.n_vars() == n_vars {
        std::borrow::Cow::Borrowed(poly)
    } else {
        std::borrow::Cow::Owned(poly.extend_vars(n_vars))
    }
}

/// `(g, a / g, b / g)` with `g = gcd(a, b)`. For `a = b = 0` all three are
/// zero; when only `a` is zero the first cofactor is zero.
pub fn cofactors(a: &Poly, b: &Poly) -> (Poly, Poly, Poly) {
    let common = gcd(a, b);
    let n_vars = common.n_vars();
    if common.is_zero() {
        return (common, Poly::zero(n_vars), Poly::zero(n_vars));
    }
    match (a.exact_div(&common), b.exact_div(&common)) {
        (Some(a_cofactor), Some(b_cofactor)) => (common, a_cofactor, b_cofactor),
        // Unreachable: every gcd is verified to divide both inputs. Falling
        // back to the trivial common divisor keeps the identity true.
        _ => (
            Poly::one(n_vars),
            a.extend_vars(n_vars),
            b.extend_vars(n_vars),
        ),
    }
}

/// The least common multiple, normalised like [`gcd`]; zero when either
/// argument is zero.
pub fn lcm(a: &Poly, b: &Poly) -> Poly {
    let n_vars = a.n_vars().max(b.n_vars());
    if a.is_zero() || b.is_zero() {
        return Poly::zero(n_vars);
    }
    let (_, a_cofactor, _) = cofactors(a, b);
    (&a_cofactor * b).primitive_part()
}

impl Poly {
    /// The content with respect to `variable`: the gcd (normalised like
    /// [`gcd`]) of the coefficients of `self` seen as a polynomial in
    /// `variable`. It does not depend on `variable`. Zero for zero.
    pub fn content_in(&self, variable: usize) -> Poly {
        let mut coefficients: Vec<Poly> = self
            .nonzero_coefficients_in(variable)
            .into_iter()
            .map(|(_, coefficient)| coefficient)
            .collect();
        // Small coefficients first: the running gcd then shrinks quickly
        // and often reaches 1 after a few steps.
        coefficients.sort_by_key(Poly::n_terms);
        let mut content = Poly::zero(self.n_vars());
        for coefficient in coefficients {
            content = gcd(&content, &coefficient);
            if content.is_one() {
                break;
            }
        }
        content
    }

    /// `self / content_in(variable)`, normalised to be primitive with a
    /// positive leading coefficient (zero stays zero).
    pub fn primitive_part_in(&self, variable: usize) -> Poly {
        let content = self.content_in(variable);
        if content.is_zero() {
            return self.clone();
        }
        self.exact_div(&content)
            .unwrap_or_else(|| self.clone())
            .primitive_part()
    }

    /// The resultant of `self` and `other` with respect to `variable`, a
    /// polynomial free of `variable`; zero exactly when the two have a
    /// common factor involving `variable` (or one of them is zero).
    ///
    /// Conventions: if `other` does not involve `variable`, the resultant
    /// is `other^deg(self)` (so two nonzero constants give 1), and
    /// `res(b, a) = (-1)^(deg a * deg b) res(a, b)`. Computed with the
    /// subresultant PRS (Collins 1967; Cohen, Algorithm 3.3.7), whose
    /// divisions are exact, so no fractions of polynomials appear.
    pub fn resultant(&self, other: &Poly, variable: usize) -> Poly {
        let n_vars = self.n_vars().max(other.n_vars());
        if self.is_zero() || other.is_zero() {
            return Poly::zero(n_vars);
        }
        let mut first = self.extend_vars(n_vars);
        let mut second = other.extend_vars(n_vars);
        let mut negate = false;
        if first.degree(variable) < second.degree(variable) {
            std::mem::swap(&mut first, &mut second);
            if first.degree(variable) % 2 == 1 && second.degree(variable) % 2 == 1 {
                negate = true;
            }
        }
        if second.degree(variable) == 0 {
            return signed(second.pow(first.degree(variable)), negate);
        }
        let mut leading = Poly::one(n_vars);
        let mut scale = Poly::one(n_vars);
        loop {
            let first_degree = first.degree(variable);
            let second_degree = second.degree(variable);
            let delta = first_degree - second_degree;
            if first_degree % 2 == 1 && second_degree % 2 == 1 {
                negate = !negate;
            }
            let remainder = match first.pseudo_rem(&second, variable) {
                Ok(remainder) => remainder,
                Err(_) => return Poly::zero(n_vars),
            };
            if remainder.is_zero() {
                return Poly::zero(n_vars);
            }
            let divisor = &leading * &scale.pow(delta);
            first = second;
            second = match remainder.exact_div(&divisor) {
                Some(quotient) => quotient,
                // The subresultant theorem makes this division exact.
                None => return Poly::zero(n_vars),
            };
            leading = first.leading_coefficient_in(variable);
            scale = next_subresultant_scale(&scale, &leading, delta);
            if second.degree(variable) == 0 {
                let first_degree = first.degree(variable);
                let numerator = second.pow(first_degree);
                let result = if first_degree == 0 {
                    numerator
                } else {
                    numerator
                        .exact_div(&scale.pow(first_degree - 1))
                        .unwrap_or_else(|| Poly::zero(n_vars))
                };
                return signed(result, negate);
            }
        }
    }
}

impl Poly {
    /// The discriminant with respect to `variable`:
    /// `(−1)^(n(n−1)/2) · res(f, ∂f/∂variable) / lc(f)` for degree `n ≥ 1`
    /// (so `b² − 4ac` for `a x² + b x + c`); zero exactly when `self` has
    /// a repeated factor involving `variable`. For degree 0 it is 1, and for
    /// the zero polynomial 0.
    ///
    /// ```
    /// use symlab_poly::{Poly, Rational};
    /// let x = Poly::var(0, 3);
    /// let (b, c) = (Poly::var(1, 3), Poly::var(2, 3));
    /// let quadratic = &(&x.pow(2) + &(&b * &x)) + &c;
    /// assert_eq!(quadratic.discriminant(0), &b.pow(2) - &c.scale(&Rational::from(4)));
    /// ```
    pub fn discriminant(&self, variable: usize) -> Poly {
        let n_vars = self.n_vars();
        if self.is_zero() {
            return Poly::zero(n_vars);
        }
        let degree = self.degree(variable) as u64;
        if degree == 0 {
            return Poly::one(n_vars);
        }
        let resultant = self.resultant(&self.derivative(variable), variable);
        let leading = self.leading_coefficient_in(variable);
        // res(f, f') is divisible by lc(f) (Sylvester matrix, first column).
        let quotient = resultant
            .exact_div(&leading)
            .unwrap_or_else(|| Poly::zero(n_vars));
        signed(quotient, (degree * (degree - 1) / 2) % 2 == 1)
    }
}

fn signed(poly: Poly, negate: bool) -> Poly {
    if negate { -poly } else { poly }
}

/// `h^(1-δ) * g^δ`, the scale update of the subresultant PRS; exact for
/// δ ≥ 2 by the subresultant theorem.
fn next_subresultant_scale(scale: &Poly, leading: &Poly, delta: u32) -> Poly {
    match delta {
        0 => scale.clone(),
        1 => leading.clone(),
        _ => leading
            .pow(delta)
            .exact_div(&scale.pow(delta - 1))
            .unwrap_or_else(|| leading.pow(delta)),
    }
}

/// gcd of a single term with a polynomial: the monomial whose exponent in
/// each variable is the smallest exponent found in either.
fn monomial_gcd(monomial: &Poly, other: &Poly) -> Poly {
    let n_vars = monomial.n_vars();
    let Some(monomial_exponents) = monomial.leading_exponents() else {
        return other.primitive_part();
    };
    let mut exponents = monomial_exponents.to_vec();
    for (term_exponents, _) in other.terms() {
        for (smallest, &exponent) in exponents.iter_mut().zip(term_exponents) {
            *smallest = (*smallest).min(exponent);
        }
    }
    Poly::monomial(&exponents, Rational::one(), n_vars)
}

/// Upper bounds for the degree of `gcd(a, b)` in each variable, from
/// univariate images modulo a prime (Brown 1971): with every other
/// variable replaced by a residue at which neither leading coefficient in
/// `variable` vanishes, the image of the gcd divides the gcd of the images
/// and keeps its degree. A bound of 0 everywhere proves the inputs coprime
/// without any multivariate arithmetic; that is the common case for
/// `cancel`. An attempt that hits a zero leading coefficient is retried
/// with other residues; if all fail the plain degree is kept as the bound.
fn gcd_degree_bounds(a: &Poly, b: &Poly) -> Vec<u32> {
    let n_vars = a.n_vars();
    let mut bounds: Vec<u32> = (0..n_vars)
        .map(|variable| a.degree(variable).min(b.degree(variable)))
        .collect();
    for (variable, bound) in bounds.iter_mut().enumerate() {
        let image_length = a.degree(variable).max(b.degree(variable));
        if *bound == 0 || image_length > MAX_DENSE_DEGREE {
            continue;
        }
        for attempt in 0..3 {
            let (Some(a_image), Some(b_image)) = (
                univariate_image_modulo_prime(a, variable, attempt),
                univariate_image_modulo_prime(b, variable, attempt),
            ) else {
                continue;
            };
            let preserves_degree = |image: &[u64], poly: &Poly| {
                image
                    .get(poly.degree(variable) as usize)
                    .is_some_and(|&c| c != 0)
            };
            if !preserves_degree(&a_image, a) || !preserves_degree(&b_image, b) {
                continue;
            }
            let image_degree = gcd_degree_modulo_prime(a_image, b_image);
            *bound = (*bound).min(image_degree as u32);
            break;
        }
    }
    bounds
}

/// Degrees above this are not expanded into dense coefficient vectors
/// (the bound is then just the degree).
pub(crate) const MAX_DENSE_DEGREE: u32 = 1 << 20;

/// The prime 2³¹ − 1: residues multiply without overflowing `u64`.
const BOUND_PRIME: u64 = 2_147_483_647;

fn multiply_modulo(left: u64, right: u64) -> u64 {
    left * right % BOUND_PRIME
}

fn power_modulo(mut base: u64, mut exponent: u64) -> u64 {
    let mut result = 1;
    while exponent > 0 {
        if exponent & 1 == 1 {
            result = multiply_modulo(result, base);
        }
        base = multiply_modulo(base, base);
        exponent >>= 1;
    }
    result
}

/// `value mod p`, `None` when the denominator is divisible by p.
fn residue(value: &Rational) -> Option<u64> {
    let prime = BigInt::from(BOUND_PRIME);
    let numerator = value.numer().mod_floor(&prime).to_u64()?;
    let denominator = value.denom().mod_floor(&prime).to_u64()?;
    if denominator == 0 {
        return None;
    }
    Some(multiply_modulo(
        numerator,
        power_modulo(denominator, BOUND_PRIME - 2),
    ))
}

/// Dense coefficients (lowest power first) of `poly` modulo p with every
/// variable except `kept` replaced by a residue chosen from the variable
/// index and the attempt number.
fn univariate_image_modulo_prime(poly: &Poly, kept: usize, attempt: u64) -> Option<Vec<u64>> {
    let values: Vec<u64> = (0..poly.n_vars() as u64)
        .map(|variable| (1_009 + 7_919 * variable + 104_729 * attempt) % BOUND_PRIME)
        .collect();
    let mut image = vec![0u64; poly.degree(kept) as usize + 1];
    for (exponents, coefficient) in poly.terms() {
        let mut value = residue(coefficient)?;
        for (variable, &exponent) in exponents.iter().enumerate() {
            if variable != kept && exponent > 0 {
                value = multiply_modulo(value, power_modulo(values[variable], exponent as u64));
            }
        }
        let slot = &mut image[exponents[kept] as usize];
        *slot = (*slot + value) % BOUND_PRIME;
    }
    Some(image)
}

/// The degree of the gcd of two dense univariate polynomials modulo p
/// (Euclid's algorithm over the field Z_p).
fn gcd_degree_modulo_prime(mut first: Vec<u64>, mut second: Vec<u64>) -> usize {
    let trim = |poly: &mut Vec<u64>| {
        while poly.last() == Some(&0) {
            poly.pop();
        }
    };
    trim(&mut first);
    trim(&mut second);
    while !second.is_empty() {
        // first ← first mod second
        let second_degree = second.len() - 1;
        let leading_inverse = power_modulo(second[second_degree], BOUND_PRIME - 2);
        while first.len() > second_degree {
            let shift = first.len() - 1 - second_degree;
            let factor = multiply_modulo(first[first.len() - 1], leading_inverse);
            for (index, &coefficient) in second.iter().enumerate() {
                let slot = &mut first[index + shift];
                *slot = (*slot + BOUND_PRIME - multiply_modulo(factor, coefficient)) % BOUND_PRIME;
            }
            trim(&mut first);
        }
        std::mem::swap(&mut first, &mut second);
    }
    first.len().saturating_sub(1)
}

/// The exact gcd by recursion on a main variable: contents in the
/// remaining variables by recursive gcds, primitive parts by the
/// subresultant PRS (Brown & Traub 1971; Cohen, Algorithm 3.3.1).
/// Inputs are nonzero and primitive; the result is normalised.
///
/// The main variable is chosen to keep the work small: a variable that
/// only one input contains (then the gcd divides the other's content), a
/// variable the gcd cannot contain by `degree_bounds` (then it divides
/// both contents), or else the common variable of smallest degree.
fn recursive_gcd(a: &Poly, b: &Poly, degree_bounds: &[u32]) -> Poly {
    let n_vars = a.n_vars().max(b.n_vars());
    let used: Vec<usize> = (0..n_vars)
        .filter(|&variable| a.depends_on(variable) || b.depends_on(variable))
        .collect();
    if used.is_empty() {
        return Poly::one(n_vars);
    }
    if let Some(&variable) = used
        .iter()
        .find(|&&variable| a.depends_on(variable) != b.depends_on(variable))
    {
        return if a.depends_on(variable) {
            gcd(&a.content_in(variable), b)
        } else {
            gcd(a, &b.content_in(variable))
        };
    }
    if let Some(&variable) = used
        .iter()
        .find(|&&variable| degree_bounds.get(variable) == Some(&0))
    {
        return gcd(&a.content_in(variable), &b.content_in(variable));
    }
    let variable = used
        .iter()
        .copied()
        .min_by_key(|&variable| (a.degree(variable).max(b.degree(variable)), variable))
        .unwrap_or(used[0]);
    let a_content = a.content_in(variable);
    let b_content = b.content_in(variable);
    let a_primitive = a.exact_div(&a_content).unwrap_or_else(|| a.clone());
    let b_primitive = b.exact_div(&b_content).unwrap_or_else(|| b.clone());
    let content_gcd = gcd(&a_content, &b_content);
    let primitive_gcd = subresultant_gcd(a_primitive, b_primitive, variable);
    (&content_gcd * &primitive_gcd).primitive_part()
}

/// gcd of two polynomials that are primitive in `variable` and both of
/// positive degree in it.
fn subresultant_gcd(a: Poly, b: Poly, variable: usize) -> Poly {
    let n_vars = a.n_vars();
    let univariate = |poly: &Poly| poly.used_variables().iter().all(|&v| v == variable);
    if univariate(&a) && univariate(&b) {
        return primitive_univariate_gcd(a, b, variable);
    }
    let (mut first, mut second) = if a.degree(variable) >= b.degree(variable) {
        (a, b)
    } else {
        (b, a)
    };
    let mut leading = Poly::one(n_vars);
    let mut scale = Poly::one(n_vars);
    loop {
        let delta = first.degree(variable) - second.degree(variable);
        let remainder = match first.pseudo_rem(&second, variable) {
            Ok(remainder) => remainder,
            Err(_) => return Poly::one(n_vars),
        };
        if remainder.is_zero() {
            return second.primitive_part_in(variable);
        }
        if remainder.degree(variable) == 0 {
            return Poly::one(n_vars);
        }
        let divisor = &leading * &scale.pow(delta);
        first = second;
        match remainder.exact_div(&divisor) {
            Some(quotient) => {
                second = quotient;
                leading = first.leading_coefficient_in(variable);
                scale = next_subresultant_scale(&scale, &leading, delta);
            }
            None => {
                // Not expected (the subresultant theorem makes the division
                // exact). Restarting the sequence from the primitive
                // remainder is always valid, so do that.
                second = remainder.primitive_part_in(variable);
                leading = Poly::one(n_vars);
                scale = Poly::one(n_vars);
            }
        }
    }
}

/// gcd of two univariate polynomials by the primitive PRS (Collins 1967;
/// Knuth, TAOCP vol. 2, 4.6.1, Algorithm E): over Z the content of each
/// pseudo-remainder is a cheap integer gcd, and removing it keeps the
/// coefficients as small as possible.
fn primitive_univariate_gcd(a: Poly, b: Poly, variable: usize) -> Poly {
    let n_vars = a.n_vars();
    let (mut first, mut second) = if a.degree(variable) >= b.degree(variable) {
        (a.primitive_part(), b.primitive_part())
    } else {
        (b.primitive_part(), a.primitive_part())
    };
    loop {
        let remainder = match first.pseudo_rem(&second, variable) {
            Ok(remainder) => remainder,
            Err(_) => return Poly::one(n_vars),
        };
        if remainder.is_zero() {
            return second;
        }
        if remainder.degree(variable) == 0 {
            return Poly::one(n_vars);
        }
        first = second;
        second = remainder.primitive_part();
    }
}

/// Most evaluation points [`interpolation_gcd`] tries for one variable.
const INTERPOLATION_MAX_POINTS: i64 = 64;

/// gcd by evaluation and interpolation over Q (Brown 1971, "On Euclid's
/// algorithm and the computation of polynomial greatest common divisors",
/// the dense evaluation scheme, here over Q instead of Z_p, with early
/// termination once the interpolant predicts the next image): the variable
/// `w` with the smallest gcd degree bound is replaced by integers α, the gcds of the images (one
/// variable fewer, computed by [`gcd`]) are scaled so that their leading
/// coefficient is `γ(α)` with `γ = gcd(lc(a), lc(b)) ∈ Q[w]`, and their
/// coefficients are interpolated in `w`. Images whose leading monomial is
/// too large are unlucky and skipped; a smaller one restarts the process.
/// The candidate's primitive part is accepted only if it divides both
/// inputs, which makes it the gcd: it is a common divisor with the leading
/// monomial of every image, so it is the gcd up to a factor in Q\[w\],
/// which the content removal excludes.
///
/// Inputs are nonzero, primitive, with the same variables; `None` when the
/// inputs are univariate or the point budget runs out.
fn interpolation_gcd(a: &Poly, b: &Poly, degree_bounds: &[u32]) -> Option<Poly> {
    let n_vars = a.n_vars();
    let used: Vec<usize> = (0..n_vars)
        .filter(|&variable| a.depends_on(variable) || b.depends_on(variable))
        .collect();
    if used.len() < 2 {
        return None;
    }
    // Evaluate the variable in which the gcd has the smallest degree bound:
    // it needs the fewest images.
    let variable = used.iter().copied().min_by_key(|&variable| {
        let bound = degree_bounds.get(variable).copied().unwrap_or(u32::MAX);
        (bound, a.degree(variable).max(b.degree(variable)), variable)
    })?;
    let a_groups = coefficients_over_other_variables(a, variable);
    let b_groups = coefficients_over_other_variables(b, variable);
    let a_content = univariate_gcd_of_all(a_groups.iter().map(|(_, c)| c), variable)?;
    let b_content = univariate_gcd_of_all(b_groups.iter().map(|(_, c)| c), variable)?;
    let a_primitive = a.exact_div(&a_content)?;
    let b_primitive = b.exact_div(&b_content)?;
    let a_leading = a_groups.first()?.1.exact_div(&a_content)?;
    let b_leading = b_groups.first()?.1.exact_div(&b_content)?;
    let content_gcd = primitive_univariate_gcd(a_content, b_content, variable);
    let leading_gcd = primitive_univariate_gcd(a_leading, b_leading, variable);
    let gcd_degree = a_primitive
        .degree(variable)
        .min(b_primitive.degree(variable))
        .min(degree_bounds.get(variable).copied().unwrap_or(u32::MAX));
    let degree_bound = (gcd_degree + leading_gcd.degree(variable)) as usize;
    if degree_bound as i64 >= INTERPOLATION_MAX_POINTS {
        return None;
    }
    let accept = |interpolated: &Poly| -> Option<Poly> {
        let groups = coefficients_over_other_variables(interpolated, variable);
        let content = univariate_gcd_of_all(groups.iter().map(|(_, c)| c), variable)?;
        let candidate = interpolated.exact_div(&content)?.primitive_part();
        if a_primitive.exact_div_integer(&candidate).is_some()
            && b_primitive.exact_div_integer(&candidate).is_some()
        {
            Some((&content_gcd * &candidate).primitive_part())
        } else {
            None
        }
    };
    let mut images: Vec<(Rational, Poly)> = Vec::new();
    let mut image_leading_monomial: Option<Vec<u32>> = None;
    for point in 1..=INTERPOLATION_MAX_POINTS {
        let point = Rational::from(point);
        let leading_value = leading_gcd.evaluate(variable, &point).constant_value()?;
        if leading_value.is_zero() {
            continue;
        }
        let a_image = a_primitive.evaluate(variable, &point);
        let b_image = b_primitive.evaluate(variable, &point);
        if a_image.is_zero() || b_image.is_zero() {
            continue;
        }
        let image_gcd = gcd(&a_image, &b_image);
        let scale = leading_value.checked_div(&image_gcd.leading_coefficient())?;
        let image_gcd = image_gcd.scale(&scale);
        let monomial = image_gcd.leading_exponents()?.to_vec();
        match image_leading_monomial
            .as_ref()
            .map(|known| monomial.cmp(known))
        {
            Some(std::cmp::Ordering::Greater) => continue,
            Some(std::cmp::Ordering::Equal) => {
                // Early termination: when the interpolant through the
                // earlier images already predicts this one, try it.
                if images.len() <= degree_bound {
                    let earlier = newton_interpolation(&images, variable, n_vars);
                    if earlier.evaluate(variable, &point) == image_gcd
                        && let Some(result) = accept(&earlier)
                    {
                        return Some(result);
                    }
                }
                images.push((point, image_gcd));
            }
            _ => {
                image_leading_monomial = Some(monomial);
                images = vec![(point, image_gcd)];
            }
        }
        if images.len() > degree_bound {
            let interpolated = newton_interpolation(&images, variable, n_vars);
            if let Some(result) = accept(&interpolated) {
                return Some(result);
            }
        }
    }
    None
}

/// `poly` seen as a polynomial in all variables but `variable` with
/// coefficients in Q\[variable\]: `(exponents with variable set to 0,
/// coefficient)`, leading monomial (in lex order) first.
fn coefficients_over_other_variables(poly: &Poly, variable: usize) -> Vec<(Vec<u32>, Poly)> {
    let n_vars = poly.n_vars();
    let mut groups: std::collections::BTreeMap<Vec<u32>, Poly> = std::collections::BTreeMap::new();
    for (exponents, coefficient) in poly.terms() {
        let mut others = exponents.to_vec();
        let power = others[variable];
        others[variable] = 0;
        let mut univariate_exponents = vec![0; n_vars];
        univariate_exponents[variable] = power;
        // Terms sharing the other exponents arrive with decreasing powers.
        groups
            .entry(others)
            .or_insert_with(|| Poly::zero(n_vars))
            .push_term_unchecked(&univariate_exponents, coefficient.clone());
    }
    groups.into_iter().rev().collect()
}

/// The primitive gcd of univariate polynomials in `variable`; `None` for
/// an empty list.
fn univariate_gcd_of_all<'a>(
    polys: impl Iterator<Item = &'a Poly>,
    variable: usize,
) -> Option<Poly> {
    let mut common: Option<Poly> = None;
    for poly in polys {
        common = Some(match common {
            None => poly.primitive_part(),
            Some(known) if known.is_one() => return Some(known),
            Some(known) => primitive_univariate_gcd(known, poly.clone(), variable),
        });
    }
    common
}

/// The polynomial of degree < `images.len()` in `variable` through the
/// given images (polynomials free of `variable`), coefficient by
/// coefficient with Newton's divided differences.
fn newton_interpolation(images: &[(Rational, Poly)], variable: usize, n_vars: usize) -> Poly {
    let mut values: std::collections::BTreeMap<Vec<u32>, Vec<Rational>> =
        std::collections::BTreeMap::new();
    for (index, (_, image)) in images.iter().enumerate() {
        for (exponents, coefficient) in image.terms() {
            values
                .entry(exponents.to_vec())
                .or_insert_with(|| vec![Rational::zero(); images.len()])[index] =
                coefficient.clone();
        }
    }
    let points: Vec<&Rational> = images.iter().map(|(point, _)| point).collect();
    let mut terms = Vec::new();
    for (exponents, mut differences) in values {
        // In place: differences[k] becomes f[x_0, …, x_k].
        for level in 1..differences.len() {
            for index in (level..differences.len()).rev() {
                let numerator = &differences[index] - &differences[index - 1];
                let denominator = points[index] - points[index - level];
                differences[index] = numerator
                    .checked_div(&denominator)
                    .unwrap_or_else(Rational::zero);
            }
        }
        // Horner in Newton form: p = d_n; p = p·(x − x_k) + d_k.
        let mut coefficients: Vec<Rational> = vec![Rational::zero(); differences.len()];
        for (length, k) in (0..differences.len()).rev().enumerate() {
            // Multiply the current polynomial (degree length−1) by (x − x_k).
            let mut shifted = vec![Rational::zero(); length + 1];
            for power in 0..length {
                shifted[power + 1] += &coefficients[power];
                shifted[power] -= &(&coefficients[power] * points[k]);
            }
            shifted[0] += &differences[k];
            coefficients[..=length].clone_from_slice(&shifted);
        }
        for (power, coefficient) in coefficients.into_iter().enumerate() {
            if !coefficient.is_zero() {
                let mut term_exponents = exponents.clone();
                term_exponents[variable] = power as u32;
                terms.push((term_exponents, coefficient));
            }
        }
    }
    Poly::from_terms(n_vars, terms)
}

/// GCDHEU evaluates one variable per level and the size of the integers
/// is multiplied by about `degree + 1` at each level, so with many
/// variables of higher degree it almost always gives up after a lot of
/// work. Measured on random and structured inputs: worth trying when the
/// product of `degree + 1` over the variables is moderate, or with at
/// most four variables.
fn heuristic_is_promising(a: &Poly, b: &Poly) -> bool {
    let mut used_variables = 0;
    let mut degree_product: u64 = 1;
    for variable in 0..a.n_vars() {
        let degree = a.degree(variable).max(b.degree(variable)) as u64;
        if degree > 0 {
            used_variables += 1;
            degree_product = degree_product.saturating_mul(degree + 1);
        }
    }
    used_variables <= 4 || degree_product <= HEURISTIC_MAX_DEGREE_PRODUCT
}

/// See [`heuristic_is_promising`].
const HEURISTIC_MAX_DEGREE_PRODUCT: u64 = 20_000;

/// How many evaluations the heuristic may spend before giving up.
const HEURISTIC_EVALUATION_BUDGET: usize = 64;

/// Largest coefficient size, in bits, of an evaluated image the heuristic
/// accepts; beyond this the integer arithmetic costs more than the PRS.
const HEURISTIC_MAX_IMAGE_BITS: u64 = 16_000;

/// The gcd over Z (including the gcd of integer contents, sign such that
/// the leading coefficient is positive) of two nonzero polynomials with
/// integer coefficients, by GCDHEU with one variable evaluated per level
/// (Char, Geddes & Gonnet 1989). `None` when the heuristic gives up.
fn heuristic_integer_gcd(a: &Poly, b: &Poly, budget: &mut usize) -> Option<Poly> {
    let n_vars = a.n_vars();
    let a_content = integer_content(a);
    let b_content = integer_content(b);
    let content_gcd = a_content.gcd(&b_content);
    if a.is_constant() || b.is_constant() {
        return Some(Poly::constant(Rational::from_bigint(content_gcd), n_vars));
    }
    let a = a.scale(&Rational::from_bigint(a_content).recip()?);
    let b = b.scale(&Rational::from_bigint(b_content).recip()?);
    let variable = (0..n_vars)
        .rev()
        .find(|&variable| a.depends_on(variable) || b.depends_on(variable))?;
    if !(a.depends_on(variable) && b.depends_on(variable)) {
        // gcd(a, b) = gcd(content of a in `variable`, b) when b is free of it.
        let (with_variable, without) = if a.depends_on(variable) {
            (&a, &b)
        } else {
            (&b, &a)
        };
        let mut common = without.clone();
        for (_, coefficient) in with_variable.nonzero_coefficients_in(variable) {
            common = heuristic_integer_gcd(&common, &coefficient, budget)?;
            if common.is_one() {
                break;
            }
        }
        return Some(common.scale(&Rational::from_bigint(content_gcd)));
    }
    let smaller_norm = max_norm(&a).min(max_norm(&b));
    // ξ > 2·min(|a|, |b|) + 2 makes a divisibility-checked reconstruction
    // the true gcd (Char, Geddes & Gonnet 1989, Theorem 1).
    let mut evaluation_point = smaller_norm * BigInt::from(2) + BigInt::from(2);
    let degree = a.degree(variable).max(b.degree(variable)) as u64;
    for _attempt in 0..6 {
        if *budget == 0 || evaluation_point.bits() * degree > HEURISTIC_MAX_IMAGE_BITS {
            return None;
        }
        *budget -= 1;
        let point = Rational::from_bigint(evaluation_point.clone());
        let a_image = a.evaluate(variable, &point);
        let b_image = b.evaluate(variable, &point);
        if !a_image.is_zero() && !b_image.is_zero() {
            let image_gcd = heuristic_integer_gcd(&a_image, &b_image, budget)?;
            let candidate =
                xi_adic_reconstruction(&image_gcd, &evaluation_point, variable).primitive_part();
            if !candidate.is_zero()
                && a.exact_div_integer(&candidate).is_some()
                && b.exact_div_integer(&candidate).is_some()
            {
                return Some(candidate.scale(&Rational::from_bigint(content_gcd)));
            }
        }
        // Grow ξ by a factor of about 2.73·ξ^(1/4): the constant is the
        // one suggested by Char, Geddes & Gonnet (it avoids returning to
        // the same unlucky values), the root makes room quickly for a
        // large spurious integer factor of the image gcd (as in the
        // gcdheu of Liao & Fateman 1995).
        let fourth_root = evaluation_point.sqrt().sqrt();
        evaluation_point =
            evaluation_point * fourth_root * BigInt::from(73_794) / BigInt::from(27_011);
    }
    None
}

/// Rebuilds a polynomial in `variable` from its image at `point` by the
/// symmetric `point`-adic expansion of every integer coefficient.
fn xi_adic_reconstruction(image: &Poly, point: &BigInt, variable: usize) -> Poly {
    let half = point / BigInt::from(2);
    let mut terms = Vec::new();
    for (exponents, coefficient) in image.terms() {
        let mut value = coefficient.numer();
        let mut power = 0u32;
        while !value.is_zero() {
            let mut digit = value.mod_floor(point);
            if digit > half {
                digit -= point;
            }
            if !digit.is_zero() {
                let mut digit_exponents = exponents.to_vec();
                digit_exponents[variable] = power;
                terms.push((digit_exponents, Rational::from_bigint(digit.clone())));
            }
            value = (value - digit) / point;
            power += 1;
        }
    }
    Poly::from_terms(image.n_vars(), terms)
}

/// The gcd of the (integer) coefficients, positive; 1 for zero.
fn integer_content(poly: &Poly) -> BigInt {
    let mut content = BigInt::zero();
    for coefficient in poly.coefficients() {
        content = content.gcd(&coefficient.numer());
        if content.is_one() {
            break;
        }
    }
    if content.is_zero() {
        BigInt::one()
    } else {
        content
    }
}

/// The largest absolute value of a coefficient.
fn max_norm(poly: &Poly) -> BigInt {
    poly.coefficients()
        .iter()
        .map(|coefficient| coefficient.numer().abs())
        .max()
        .unwrap_or_else(BigInt::zero)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::poly::tests::{constant, small_poly, text, xyz};
    use proptest::prelude::*;
    use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};

    #[test]
    fn gcd_cases() {
        let (x, y, z) = xyz();
        let one = constant(1);
        let cases = [
            (&x.pow(2) - &one, &x - &one, "x - 1"),
            (&x.pow(2) - &one, &x.pow(2) + &one, "1"),
            (Poly::zero(3), Poly::zero(3), "0"),
            (
                Poly::zero(3),
                (&x * &constant(-4)) + &constant(2),
                "2*x - 1",
            ),
            (x.pow(3) * y.pow(2), &x.pow(2) * &(&y + &one), "x^2"),
            (constant(6), constant(4), "1"),
            ((&x * &y) - (&z * &y), &(&x - &z) * &(&x + &y), "x - z"),
            (
                (&x + &y + &z).pow(3) * (&x - &one),
                (&x + &y + &z).pow(2) * (&y - &one),
                "x^2 + 2*x*y + 2*x*z + y^2 + 2*y*z + z^2",
            ),
            (
                (&x * &y + &one).scale(&Rational::new(3, 7).unwrap()),
                (&x * &y + &one) * (&x - &y),
                "x*y + 1",
            ),
        ];
        for (a, b, expected) in cases {
            assert_eq!(
                text(&gcd(&a, &b)),
                expected,
                "gcd({}, {})",
                text(&a),
                text(&b)
            );
            assert_eq!(
                text(&recursive_or_trivial(&a, &b)),
                expected,
                "recursive gcd"
            );
        }
    }

    /// The exact algorithm alone (the public entry point tries GCDHEU first).
    fn recursive_or_trivial(a: &Poly, b: &Poly) -> Poly {
        let (a, b) = (a.primitive_part(), b.primitive_part());
        if a.is_zero() {
            return b;
        }
        if b.is_zero() {
            return a;
        }
        recursive_gcd(&a, &b, &gcd_degree_bounds(&a, &b))
    }

    #[test]
    fn heuristic_succeeds_on_typical_inputs() {
        let (x, y, z) = xyz();
        let one = constant(1);
        let common = &(&x * &y) + &(&z.pow(2) * &constant(3)) - &one;
        let a = &common * &(&x.pow(2) + &y);
        let b = &common * &(&(&x * &z) - &constant(5));
        let mut budget = HEURISTIC_EVALUATION_BUDGET;
        let heuristic = heuristic_integer_gcd(&a, &b, &mut budget);
        assert_eq!(
            heuristic.map(|g| g.primitive_part()),
            Some(common.primitive_part())
        );
    }

    #[test]
    fn cofactors_and_lcm() {
        let (x, y, _) = xyz();
        let one = constant(1);
        let a = &(&x + &one) * &y;
        let b = (&x + &one).pow(2).scale(&Rational::from(2));
        let (common, a_cofactor, b_cofactor) = cofactors(&a, &b);
        assert_eq!(text(&common), "x + 1");
        assert_eq!(&common * &a_cofactor, a);
        assert_eq!(&common * &b_cofactor, b);
        assert_eq!(text(&lcm(&a, &b)), "x^2*y + 2*x*y + y");
        assert!(lcm(&a, &Poly::zero(3)).is_zero());
        assert_eq!(cofactors(&Poly::zero(1), &Poly::zero(1)).0, Poly::zero(1));
    }

    #[test]
    fn contents_in_a_variable() {
        let (x, y, _) = xyz();
        let one = constant(1);
        let poly = &(&x.pow(2) * &(&y.pow(2) - &one)) + &(&x * &(&y + &one));
        assert_eq!(text(&poly.content_in(0)), "y + 1");
        assert_eq!(text(&poly.primitive_part_in(0)), "x^2*y - x^2 + x");
        assert_eq!(text(&poly.content_in(1)), "x");
    }

    #[test]
    fn resultant_cases() {
        let (x, y, _) = xyz();
        let one = constant(1);
        let a = &x.pow(2) - &one;
        let b = &x - &constant(2);
        assert_eq!(text(&a.resultant(&b, 0)), "3");
        assert_eq!(text(&b.resultant(&a, 0)), "3");
        assert_eq!(text(&a.resultant(&(&x - &one), 0)), "0");
        // Eliminating x from x^2 + y^2 - 1 and x - y gives 2y^2 - 1.
        let circle = &(&x.pow(2) + &y.pow(2)) - &one;
        assert_eq!(text(&circle.resultant(&(&x - &y), 0)), "2*y^2 - 1");
        assert_eq!(text(&constant(3).resultant(&a, 0)), "9");
        assert_eq!(text(&constant(3).resultant(&constant(5), 0)), "1");
        // res(x^3, x^3 + 1) has sign (-1)^9 when the arguments are swapped.
        let cube = x.pow(3);
        let shifted = &cube + &one;
        assert_eq!(text(&cube.resultant(&shifted, 0)), "1");
        assert_eq!(text(&(&x * &x).resultant(&shifted, 0)), "1");
        let linear = &x + &one;
        assert_eq!(text(&x.pow(2).resultant(&linear, 0)), "1");
        assert_eq!(text(&x.resultant(&(&x.pow(2) + &constant(2)), 0)), "2");
    }

    #[test]
    fn discriminant_cases() {
        let (x, p, q) = xyz();
        // x³ + p x + q has discriminant −4p³ − 27q².
        let depressed_cubic = &(&x.pow(3) + &(&p * &x)) + &q;
        assert_eq!(text(&depressed_cubic.discriminant(0)), "-4*y^3 - 27*z^2");
        // A repeated root makes it vanish.
        let repeated = (&x - &constant(3)).pow(2) * (&x + &constant(1));
        assert!(repeated.discriminant(0).is_zero());
        assert_eq!(
            text(&(&x.pow(2) * &constant(2) - &constant(1)).discriminant(0)),
            "8"
        );
        assert_eq!(text(&constant(5).discriminant(0)), "1");
        assert!(Poly::zero(3).discriminant(0).is_zero());
    }

    #[test]
    fn mismatched_variable_counts_widen() {
        let x_in_one = Poly::var(0, 1);
        let product = &Poly::var(0, 2) * &Poly::var(1, 2);
        let common = gcd(&x_in_one, &product);
        assert_eq!(common.n_vars(), 2);
        assert_eq!(common, Poly::var(0, 2));
        let (_, x_cofactor, product_cofactor) = cofactors(&x_in_one, &product);
        assert!(x_cofactor.is_one());
        assert_eq!(product_cofactor, Poly::var(1, 2));
    }

    /// Random polynomials from a fixed seed, so failures reproduce.
    fn seeded_runner(cases: u32) -> TestRunner {
        TestRunner::new_with_rng(
            Config {
                cases,
                ..Config::default()
            },
            TestRng::from_seed(RngAlgorithm::ChaCha, &[7; 32]),
        )
    }

    #[test]
    fn gcd_divides_both_and_recovers_common_factors() {
        let mut runner = seeded_runner(160);
        let strategy = (small_poly(4, 2), small_poly(4, 2), small_poly(3, 2));
        runner
            .run(&strategy, |(a, b, common)| {
                let g = gcd(&a, &b);
                prop_assert!(a.is_divisible_by(&g) && b.is_divisible_by(&g));
                let with_common = gcd(&(&a * &common), &(&b * &common));
                let all_zero = a.is_zero() && b.is_zero();
                if !common.is_zero() && !all_zero {
                    prop_assert!(
                        with_common.is_divisible_by(&common),
                        "gcd {:?} lost {:?}",
                        with_common,
                        common
                    );
                    // gcd(a c, b c) = gcd(a, b) · c up to a constant.
                    let expected = (&g * &common).primitive_part();
                    prop_assert_eq!(with_common, expected);
                }
                Ok(())
            })
            .unwrap();
    }

    #[test]
    fn heuristic_and_exact_algorithms_agree() {
        let mut runner = seeded_runner(96);
        let strategy = (small_poly(4, 2), small_poly(4, 2), small_poly(3, 2));
        runner
            .run(&strategy, |(a, b, common)| {
                let a = (&a * &common).primitive_part();
                let b = (&b * &common).primitive_part();
                if a.is_zero() || b.is_zero() {
                    return Ok(());
                }
                let exact = recursive_gcd(&a, &b, &gcd_degree_bounds(&a, &b));
                prop_assert_eq!(gcd(&a, &b), exact.clone());
                let mut budget = HEURISTIC_EVALUATION_BUDGET;
                if let Some(heuristic) = heuristic_integer_gcd(&a, &b, &mut budget) {
                    prop_assert_eq!(heuristic.primitive_part(), exact);
                }
                Ok(())
            })
            .unwrap();
    }

    #[test]
    fn interpolation_agrees_with_the_subresultant_algorithm() {
        let mut runner = seeded_runner(96);
        let strategy = (small_poly(4, 2), small_poly(4, 2), small_poly(3, 2));
        runner
            .run(&strategy, |(a, b, common)| {
                let a = (&a * &common).primitive_part();
                let b = (&b * &common).primitive_part();
                let same_variables = (0..3).all(|v| a.depends_on(v) == b.depends_on(v));
                if a.is_constant() || b.is_constant() || !same_variables {
                    return Ok(());
                }
                if let Some(interpolated) = interpolation_gcd(&a, &b, &gcd_degree_bounds(&a, &b)) {
                    let exact = recursive_gcd(&a, &b, &gcd_degree_bounds(&a, &b));
                    prop_assert_eq!(interpolated, exact);
                }
                Ok(())
            })
            .unwrap();
        // A case that needs interpolation: three variables, common factor
        // with a leading coefficient that depends on the evaluated variable.
        let (x, y, z) = xyz();
        let common = &(&(&x * &z) + &y.pow(2)) - &constant(3);
        let a = &common * &(&(&x * &y) + &z.pow(2));
        let b = &common * &(&(&x.pow(2) * &z) - &y);
        assert_eq!(
            interpolation_gcd(&a, &b, &gcd_degree_bounds(&a, &b)),
            Some(common.primitive_part())
        );
    }

    #[test]
    fn degree_bounds_modulo_a_prime() {
        let (x, y, z) = xyz();
        let common = &(&x * &y) + &z;
        let a = &common * &(&x - &y);
        let b = &common * &(&x + &z.pow(2));
        assert_eq!(gcd_degree_bounds(&a, &b), vec![1, 1, 1]);
        assert_eq!(gcd_degree_bounds(&(&x - &y), &(&x + &y)), vec![0, 0, 0]);
        assert_eq!(
            gcd_degree_modulo_prime(vec![1, 0, 1], vec![BOUND_PRIME - 1, 1]),
            0
        );
        assert_eq!(
            gcd_degree_modulo_prime(vec![BOUND_PRIME - 1, 0, 1], vec![1, 1]),
            1
        );
        assert_eq!(
            residue(&Rational::new(1, 2).unwrap()),
            Some(BOUND_PRIME.div_ceil(2))
        );
    }

    #[test]
    fn resultant_is_multiplicative() {
        let mut runner = seeded_runner(64);
        let strategy = (small_poly(3, 2), small_poly(3, 2), small_poly(3, 2));
        runner
            .run(&strategy, |(a, b, c)| {
                let product = &a * &c;
                let left = product.resultant(&b, 0);
                let right = &a.resultant(&b, 0) * &c.resultant(&b, 0);
                prop_assert_eq!(left, right);
                Ok(())
            })
            .unwrap();
    }
}
