//! Factorisation over Q: numeric content, square-free decomposition,
//! rational roots, and the splitting of square-free parts into the factors
//! this crate can find.
//!
//! Invariant: a [`Factorisation`] always multiplies back to its input
//! exactly (`expand()` equals the input); every factor is primitive with a
//! positive leading coefficient and is not constant. What varies is only
//! how far factors are split; [`factor`] documents exactly how far.
//!
//! Candidate lists are capped (`DIVISOR_LIMIT`, `ROOT_CANDIDATE_LIMIT`,
//! `QUADRATIC_CANDIDATE_LIMIT` below; integers are factored by trial
//! division and Pollard's rho in `integer.rs`): for coefficients with very
//! many divisors a factor can be missed, never invented, because every
//! candidate is verified exactly.

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, Zero};

use crate::error::PolyError;
use crate::gcd::{MAX_DENSE_DEGREE, gcd};
use crate::integer::positive_divisors;
use crate::poly::Poly;
use crate::rational::Rational;

/// A polynomial written as `unit * Π factor^multiplicity`.
///
/// ```
/// use symlab_poly::{factor, Poly, Rational};
/// let x = Poly::var(0, 1);
/// let one = Poly::one(1);
/// let quartic = (&x.pow(4) - &one).scale(&Rational::from(3));
/// let factorisation = factor(&quartic);
/// assert_eq!(factorisation.unit, Rational::from(3));
/// assert_eq!(factorisation.to_string_with_names(&["x"]), "3*(x - 1)*(x + 1)*(x^2 + 1)");
/// assert_eq!(factorisation.expand(), quartic);
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Factorisation {
    /// The numeric factor (0 for the zero polynomial).
    pub unit: Rational,
    /// Non-constant factors, primitive with positive leading coefficient,
    /// pairwise distinct, sorted by total degree then by the [`Poly`] order.
    pub factors: Vec<(Poly, u32)>,
    /// The number of variables of the factorised polynomial.
    pub n_vars: usize,
}

impl Factorisation {
    /// The product `unit * Π factor^multiplicity`.
    pub fn expand(&self) -> Poly {
        let mut product = Poly::constant(self.unit.clone(), self.n_vars);
        for (factor, multiplicity) in &self.factors {
            product = &product * &factor.pow(*multiplicity);
        }
        product
    }

    /// Formats as `unit*(f1)^m1*(f2)…` with the given variable names; the
    /// unit is left out when it is 1 and printed as `-` when it is −1.
    pub fn to_string_with_names(&self, names: &[&str]) -> String {
        if self.factors.is_empty() {
            return self.unit.to_string();
        }
        let mut parts: Vec<String> = Vec::new();
        for (factor, multiplicity) in &self.factors {
            let body = factor.to_string_with_names(names);
            let alone = self.factors.len() == 1 && *multiplicity == 1 && self.unit.is_one();
            let wrapped =
                if factor.n_terms() > 1 && !alone || *multiplicity > 1 && body.contains('^') {
                    format!("({body})")
                } else {
                    body
                };
            parts.push(if *multiplicity > 1 {
                format!("{wrapped}^{multiplicity}")
            } else {
                wrapped
            });
        }
        let product = parts.join("*");
        if self.unit.is_one() {
            product
        } else if (-&self.unit).is_one() {
            format!("-{product}")
        } else {
            format!("{}*{product}", self.unit)
        }
    }
}

/// The square-free decomposition: `poly = unit * Π f_i^{m_i}` with each
/// `f_i` square-free, and the `f_i` pairwise coprime (Yun 1976, applied in
/// the main variable after removing the content in it, recursively for the
/// content). Factors with equal multiplicity are not multiplied together.
pub fn square_free(poly: &Poly) -> Factorisation {
    let (_, primitive) = poly.content_and_primitive_part();
    let pieces = if primitive.is_constant() {
        Vec::new()
    } else {
        square_free_pieces(&primitive)
    };
    finish(poly, pieces)
}

/// Factorises `poly` over Q. The result always multiplies back to `poly`
/// exactly; how far it is split:
///
/// * always: the numeric content (into `unit`), contents with respect to
///   every variable, and the square-free decomposition (Yun 1976), so
///   factors of different multiplicity are always separated;
/// * univariate factors: all linear factors (rational root theorem), then
///   quadratic factors by Kronecker's method (Kronecker 1882; candidates
///   from the divisors of f(0), f(1) and the leading coefficient). Hence
///   every polynomial of degree ≤ 5 in one variable is split into
///   irreducible factors over Q; a higher-degree remainder with no linear
///   or quadratic factor (e.g. a product of two irreducible cubics) is
///   returned unsplit;
/// * multivariate factors: factors free of some variable (contents in
///   each variable, recursively; this includes every factor in a single
///   variable, such as `x − 2` in `(x − 2)(x y + z)`, which is then split
///   like a univariate polynomial); a polynomial of degree 1 in some
///   variable is then known to be irreducible; a polynomial of degree 2 in
///   some variable is split when its discriminant in that variable is a
///   perfect square (so `(x + y + 1)(x − y + 2)` and `(x² − y)(x² + y)` are
///   found); and for homogeneous polynomials everything found for the
///   dehomogenised polynomial is used (so `x³ − y³` gives
///   `(x − y)(x² + xy + y²)`). Other multivariate factors, e.g. of
///   `(x² + y² + 1)(x³ + y³ + 2)`, are not separated: there is no Hensel
///   lifting here.
///
/// Candidate lists are capped: for coefficients with very many divisors a
/// factor can be missed, never invented.
///
/// ```
/// use symlab_poly::{factor, Poly};
/// let x = Poly::var(0, 2);
/// let y = Poly::var(1, 2);
/// let poly = &(&x.pow(2) * &y) - &y;
/// let factorisation = factor(&poly);
/// assert_eq!(factorisation.to_string_with_names(&["x", "y"]), "y*(x - 1)*(x + 1)");
/// ```
pub fn factor(poly: &Poly) -> Factorisation {
    let (_, primitive) = poly.content_and_primitive_part();
    if primitive.is_constant() {
        return finish(poly, Vec::new());
    }
    let mut pieces = Vec::new();
    for (square_free_factor, multiplicity) in square_free_pieces(&primitive) {
        for part in split_square_free(&square_free_factor) {
            pieces.push((part, multiplicity));
        }
    }
    finish(poly, pieces)
}

/// The rational roots with multiplicities of a polynomial in at most one
/// variable, in increasing order (rational root theorem: a root `p/q` in
/// lowest terms of an integer polynomial has `p | a_0` and `q | a_n`;
/// candidates are filtered by the Cauchy bound and by `(q − p) | f(1)`,
/// `(q + p) | f(−1)`, then verified exactly).
///
/// Constants (and the zero polynomial, whose roots are not isolated) give
/// an empty list; a polynomial in two or more variables is
/// [`PolyError::NotUnivariate`]. Above degree 2²⁰ only the root 0 is
/// looked for (the search needs the dense coefficient list).
///
/// ```
/// use symlab_poly::{rational_roots, Poly, Rational};
/// let x = Poly::var(0, 1);
/// let poly = (&x.scale(&Rational::from(2)) - &Poly::one(1)) * x.pow(2);
/// let roots = rational_roots(&poly).unwrap();
/// assert_eq!(roots, vec![(Rational::zero(), 2), (Rational::new(1, 2).unwrap(), 1)]);
/// ```
pub fn rational_roots(poly: &Poly) -> Result<Vec<(Rational, u32)>, PolyError> {
    let variables = poly.used_variables();
    if variables.len() > 1 {
        return Err(PolyError::NotUnivariate { variables });
    }
    let Some(&variable) = variables.first() else {
        return Ok(Vec::new());
    };
    let mut remaining = poly.primitive_part();
    let mut roots = Vec::new();
    let lowest_power = remaining
        .terms()
        .map(|(exponents, _)| exponents[variable])
        .min()
        .unwrap_or(0);
    if lowest_power > 0 {
        roots.push((Rational::zero(), lowest_power));
        let mut exponents = vec![0; remaining.n_vars()];
        exponents[variable] = lowest_power;
        let monomial = Poly::monomial(&exponents, Rational::one(), remaining.n_vars());
        remaining = remaining.exact_div(&monomial).unwrap_or(remaining);
    }
    for root in candidate_roots(&remaining, variable) {
        let linear = linear_factor(&root, variable, remaining.n_vars());
        let mut multiplicity = 0;
        while let Some(quotient) = remaining.exact_div(&linear) {
            remaining = quotient;
            multiplicity += 1;
        }
        if multiplicity > 0 {
            roots.push((root, multiplicity));
        }
    }
    roots.sort();
    Ok(roots)
}

/// Most divisors considered for one integer when generating candidates.
const DIVISOR_LIMIT: usize = 4096;

/// Most (numerator, denominator) pairs tried by the rational root search.
const ROOT_CANDIDATE_LIMIT: usize = 400_000;

/// Most coefficient triples tried by the quadratic factor search.
const QUADRATIC_CANDIDATE_LIMIT: usize = 400_000;

/// Verified rational roots of a univariate integer polynomial with nonzero
/// constant term, each listed once.
fn candidate_roots(poly: &Poly, variable: usize) -> Vec<Rational> {
    if poly.degree(variable) > MAX_DENSE_DEGREE {
        return Vec::new();
    }
    let coefficients = integer_coefficients(poly, variable);
    let degree = coefficients.len().saturating_sub(1);
    if degree == 0 {
        return Vec::new();
    }
    let constant_term = &coefficients[0];
    let leading = &coefficients[degree];
    let (Some(numerators), Some(denominators)) = (
        positive_divisors(constant_term, DIVISOR_LIMIT),
        positive_divisors(leading, DIVISOR_LIMIT),
    ) else {
        return Vec::new();
    };
    // Cauchy: every root satisfies |r| ≤ 1 + max |a_i / a_n|.
    let largest_ratio = coefficients[..degree]
        .iter()
        .map(|coefficient| {
            Rational::from_bigints(coefficient.abs(), leading.abs()).unwrap_or_else(Rational::zero)
        })
        .max()
        .unwrap_or_else(Rational::zero);
    let bound = &largest_ratio + &Rational::one();
    let value_at_one = evaluate_integer(&coefficients, &BigInt::one(), &BigInt::one());
    let value_at_minus_one = evaluate_integer(&coefficients, &-BigInt::one(), &BigInt::one());
    let mut roots = Vec::new();
    let mut tried = 0usize;
    for denominator in &denominators {
        for numerator_magnitude in &numerators {
            if !numerator_magnitude.gcd(denominator).is_one() {
                continue;
            }
            tried += 1;
            if tried > ROOT_CANDIDATE_LIMIT {
                return roots;
            }
            let magnitude =
                Rational::from_bigints(numerator_magnitude.clone(), denominator.clone())
                    .unwrap_or_else(Rational::zero);
            if magnitude > bound {
                continue;
            }
            for numerator in [numerator_magnitude.clone(), -numerator_magnitude] {
                let divides = |divisor: BigInt, value: &BigInt| {
                    value.is_zero() || (!divisor.is_zero() && (value % divisor).is_zero())
                };
                if !divides(denominator - &numerator, &value_at_one)
                    || !divides(denominator + &numerator, &value_at_minus_one)
                {
                    continue;
                }
                if evaluate_integer(&coefficients, &numerator, denominator).is_zero()
                    && let Some(root) = Rational::from_bigints(numerator, denominator.clone())
                {
                    roots.push(root);
                }
            }
        }
    }
    roots
}

/// The integer coefficients `a_0, …, a_n` of a univariate polynomial with
/// integer coefficients.
fn integer_coefficients(poly: &Poly, variable: usize) -> Vec<BigInt> {
    poly.coefficients_in(variable)
        .iter()
        .map(|coefficient| {
            coefficient
                .constant_value()
                .map(|value| value.numer())
                .unwrap_or_else(BigInt::zero)
        })
        .collect()
}

/// `q^n f(p/q) = Σ a_i p^i q^(n−i)`, an integer that is zero exactly when
/// `p/q` is a root (Horner's scheme in homogeneous form).
fn evaluate_integer(coefficients: &[BigInt], numerator: &BigInt, denominator: &BigInt) -> BigInt {
    let mut value = BigInt::zero();
    let mut denominator_power = BigInt::one();
    for coefficient in coefficients.iter().rev() {
        value = value * numerator + coefficient * &denominator_power;
        denominator_power *= denominator;
    }
    value
}

/// The primitive linear factor `q·x − p` for the root `p/q`.
fn linear_factor(root: &Rational, variable: usize, n_vars: usize) -> Poly {
    let (numerator, denominator) = root.to_bigint_pair();
    let variable_term = Poly::var(variable, n_vars).scale(&Rational::from_bigint(denominator));
    &variable_term - &Poly::constant(Rational::from_bigint(numerator), n_vars)
}

/// Normalises pieces, merges equal factors, sorts them, and sets the unit
/// so that the product is exactly `poly`.
fn finish(poly: &Poly, pieces: Vec<(Poly, u32)>) -> Factorisation {
    let n_vars = poly.n_vars();
    let mut factors: Vec<(Poly, u32)> = Vec::new();
    for (piece, multiplicity) in pieces {
        let piece = piece.primitive_part();
        if piece.is_constant() || multiplicity == 0 {
            continue;
        }
        match factors.iter_mut().find(|(existing, _)| *existing == piece) {
            Some((_, total)) => *total += multiplicity,
            None => factors.push((piece, multiplicity)),
        }
    }
    factors.sort_by(|(left, _), (right, _)| {
        left.total_degree()
            .cmp(&right.total_degree())
            .then_with(|| left.cmp(right))
    });
    // The lex leading coefficient is multiplicative, and every factor's is
    // a positive integer, so the unit is a quotient of leading coefficients.
    let mut factors_leading = Rational::one();
    for (factor, multiplicity) in &factors {
        factors_leading *= factor
            .leading_coefficient()
            .pow(*multiplicity as i64)
            .unwrap_or_else(Rational::one);
    }
    let unit = poly
        .leading_coefficient()
        .checked_div(&factors_leading)
        .unwrap_or_else(Rational::zero);
    Factorisation {
        unit,
        factors,
        n_vars,
    }
}

/// Square-free pieces of a primitive non-constant polynomial: the content
/// in the main variable recursively, then Yun's algorithm in that variable.
fn square_free_pieces(poly: &Poly) -> Vec<(Poly, u32)> {
    let Some(&variable) = poly.used_variables().first() else {
        return Vec::new();
    };
    let content = poly.content_in(variable);
    let mut pieces = if content.is_constant() {
        Vec::new()
    } else {
        square_free_pieces(&content)
    };
    let primitive = poly.exact_div(&content).unwrap_or_else(|| poly.clone());
    match yun_square_free(&primitive, variable) {
        Some(yun_pieces) => pieces.extend(yun_pieces),
        None => pieces.push((primitive, 1)),
    }
    pieces
}

/// Yun's square-free decomposition (Yun 1976, "On square-free
/// decomposition algorithms") of a polynomial primitive in `variable` of
/// positive degree, over the coefficient ring Q[other variables]. All
/// divisions are exact; `None` would mean one was not (not expected).
fn yun_square_free(poly: &Poly, variable: usize) -> Option<Vec<(Poly, u32)>> {
    let derivative = poly.derivative(variable);
    let common = gcd(poly, &derivative);
    if common.is_constant() {
        return Some(vec![(poly.clone(), 1)]);
    }
    let mut remaining = poly.exact_div(&common)?;
    let mut derivative_part = derivative.exact_div(&common)?;
    let mut difference = &derivative_part - &remaining.derivative(variable);
    let mut multiplicity = 1;
    let mut pieces = Vec::new();
    loop {
        let piece = gcd(&remaining, &difference);
        if !piece.is_constant() {
            pieces.push((piece.clone(), multiplicity));
        }
        remaining = remaining.exact_div(&piece)?;
        if remaining.is_constant() {
            return Some(pieces);
        }
        derivative_part = difference.exact_div(&piece)?;
        difference = &derivative_part - &remaining.derivative(variable);
        multiplicity += 1;
    }
}

/// Splits a primitive square-free polynomial into the factors described in
/// the module documentation.
fn split_square_free(poly: &Poly) -> Vec<Poly> {
    let variables = poly.used_variables();
    match variables.len() {
        0 => Vec::new(),
        1 => split_univariate(poly, variables[0]),
        _ => split_multivariate(poly, &variables),
    }
}

fn split_univariate(poly: &Poly, variable: usize) -> Vec<Poly> {
    let mut remaining = poly.primitive_part();
    let mut parts = Vec::new();
    if let Ok(roots) = rational_roots(&remaining) {
        for (root, _) in roots {
            let linear = linear_factor(&root, variable, remaining.n_vars());
            if let Some(quotient) = remaining.exact_div(&linear) {
                parts.push(linear);
                remaining = quotient;
            }
        }
    }
    while remaining.degree(variable) >= 4 {
        let Some(quadratic) = find_quadratic_factor(&remaining, variable) else {
            break;
        };
        match remaining.exact_div(&quadratic) {
            Some(quotient) => {
                parts.push(quadratic);
                remaining = quotient;
            }
            None => break,
        }
    }
    if !remaining.is_constant() {
        parts.push(remaining);
    }
    parts
}

/// A quadratic factor `a x² + b x + c` of a univariate integer polynomial
/// without rational roots, by Kronecker's method: `c = g(0)` divides
/// `f(0)`, `g(1)` divides `f(1)` and `a` divides the leading coefficient;
/// these determine `g(−1) = 2(a + c) − g(1)`, which must divide `f(−1)`,
/// and `g(2)` must divide `f(2)`; survivors are checked by exact division.
fn find_quadratic_factor(poly: &Poly, variable: usize) -> Option<Poly> {
    if poly.degree(variable) > MAX_DENSE_DEGREE {
        return None;
    }
    let poly = poly.primitive_part();
    let coefficients = integer_coefficients(&poly, variable);
    let leading = coefficients.last()?.clone();
    let one = BigInt::one();
    let two = BigInt::from(2);
    let at_zero = coefficients.first()?.clone();
    let at_one = evaluate_integer(&coefficients, &one, &one);
    let at_minus_one = evaluate_integer(&coefficients, &-&one, &one);
    let at_two = evaluate_integer(&coefficients, &two, &one);
    let zero_divisors = positive_divisors(&at_zero, DIVISOR_LIMIT)?;
    let one_divisors = positive_divisors(&at_one, DIVISOR_LIMIT)?;
    let leading_divisors = positive_divisors(&leading, DIVISOR_LIMIT)?;
    let combinations = zero_divisors
        .len()
        .checked_mul(one_divisors.len())?
        .checked_mul(leading_divisors.len())?
        .checked_mul(4)?;
    if combinations > QUADRATIC_CANDIDATE_LIMIT {
        return None;
    }
    let divides =
        |divisor: &BigInt, value: &BigInt| !divisor.is_zero() && (value % divisor).is_zero();
    let n_vars = poly.n_vars();
    // g(0) > 0 fixes the sign of g.
    for constant in &zero_divisors {
        for value_at_one in one_divisors.iter().flat_map(|d| [d.clone(), -d]) {
            for quadratic_coefficient in leading_divisors.iter().flat_map(|d| [d.clone(), -d]) {
                let value_at_minus_one = (&quadratic_coefficient + constant) * &two - &value_at_one;
                if !divides(&value_at_minus_one, &at_minus_one) {
                    continue;
                }
                let linear_coefficient = (&value_at_one - &value_at_minus_one) / &two;
                let value_at_two = &quadratic_coefficient * BigInt::from(4)
                    + &linear_coefficient * &two
                    + constant;
                if !divides(&value_at_two, &at_two) {
                    continue;
                }
                let candidate = Poly::from_coefficients_in(
                    variable,
                    &[
                        Poly::constant(Rational::from_bigint(constant.clone()), n_vars),
                        Poly::constant(Rational::from_bigint(linear_coefficient), n_vars),
                        Poly::constant(Rational::from_bigint(quadratic_coefficient), n_vars),
                    ],
                    n_vars,
                );
                if poly
                    .exact_div_integer(&candidate.primitive_part())
                    .is_some()
                {
                    return Some(candidate.primitive_part());
                }
            }
        }
    }
    None
}

fn split_multivariate(poly: &Poly, variables: &[usize]) -> Vec<Poly> {
    for &variable in variables {
        let content = poly.content_in(variable);
        if !content.is_constant()
            && let Some(quotient) = poly.exact_div(&content)
        {
            let mut parts = split_square_free(&content);
            parts.extend(split_square_free(&quotient));
            return parts;
        }
    }
    // Primitive in every variable now. Linear in one of them means
    // irreducible: a factorisation would put a factor free of that
    // variable, which would divide the content.
    if variables.iter().any(|&variable| poly.degree(variable) == 1) {
        return vec![poly.clone()];
    }
    if let Some(parts) = split_quadratic_in_a_variable(poly, variables) {
        return parts;
    }
    if let Some(parts) = split_homogeneous(poly, variables) {
        return parts;
    }
    vec![poly.clone()]
}

/// For a polynomial primitive in `x` of degree 2 in `x`,
/// `A x² + B x + C = (2A x + B − S)(2A x + B + S) / (4A)` when the
/// discriminant `B² − 4AC` is the square `S²` of a polynomial; the
/// primitive parts in `x` of the two linear factors are then the factors
/// (Gauss's lemma). Tried for every variable of degree 2.
fn split_quadratic_in_a_variable(poly: &Poly, variables: &[usize]) -> Option<Vec<Poly>> {
    let n_vars = poly.n_vars();
    for &variable in variables {
        if poly.degree(variable) != 2 {
            continue;
        }
        let coefficients = poly.coefficients_in(variable);
        let [constant, linear, quadratic] = coefficients.as_slice() else {
            continue;
        };
        let discriminant = &(linear * linear) - &(quadratic * constant).scale(&Rational::from(4));
        let Some(root) = polynomial_square_root(&discriminant) else {
            continue;
        };
        let doubled_leading = quadratic.scale(&Rational::from(2)).shift_in(variable, 1);
        let first = &(&doubled_leading + linear) - &root;
        let first = first.primitive_part_in(variable);
        if first.degree(variable) != 1 {
            continue;
        }
        let quotient = poly.exact_div(&first)?;
        let mut parts = vec![first];
        parts.extend(split_square_free(&quotient.primitive_part()));
        debug_assert!(parts.iter().all(|part| part.n_vars() == n_vars));
        return Some(parts);
    }
    None
}

/// The exact square root of a polynomial over Q, or `None` when it is not
/// a square. Term by term from the leading term, like long division: if
/// `D = (s₁ + s₂ + …)²` then the leading term of `D − (s₁ + … + s_k)²` is
/// `2 s₁ s_{k+1}`. Every term of a root has exponents at most half those
/// of `D`, which bounds the search.
fn polynomial_square_root(poly: &Poly) -> Option<Poly> {
    let n_vars = poly.n_vars();
    if poly.is_zero() {
        return Some(Poly::zero(n_vars));
    }
    let half_degrees: Vec<u32> = (0..n_vars).map(|v| poly.degree(v) / 2).collect();
    let leading_exponents = poly.leading_exponents()?;
    if leading_exponents.iter().any(|e| e % 2 == 1) {
        return None;
    }
    let root_exponents: Vec<u32> = leading_exponents.iter().map(|e| e / 2).collect();
    let root_coefficient = rational_square_root(&poly.leading_coefficient())?;
    let doubled_leading_inverse = (&root_coefficient * &Rational::from(2)).recip()?;
    let mut root = Poly::monomial(&root_exponents, root_coefficient, n_vars);
    let mut remainder = poly - &(&root * &root);
    let mut steps = 0usize;
    let step_limit = poly.n_terms().saturating_mul(4).saturating_add(8);
    while let Some(remainder_leading) = remainder.leading_exponents() {
        steps += 1;
        if steps > step_limit {
            return None;
        }
        let mut term_exponents = Vec::with_capacity(n_vars);
        for variable in 0..n_vars {
            let exponent = remainder_leading[variable].checked_sub(root_exponents[variable])?;
            if exponent > half_degrees[variable] {
                return None;
            }
            term_exponents.push(exponent);
        }
        let term_coefficient = &remainder.leading_coefficient() * &doubled_leading_inverse;
        let term = Poly::monomial(&term_exponents, term_coefficient, n_vars);
        // (root + t)² = root² + 2·root·t + t²
        let increment = &(&root.scale(&Rational::from(2)) * &term) + &(&term * &term);
        remainder = &remainder - &increment;
        root = &root + &term;
    }
    Some(root)
}

/// The square root of a nonnegative rational that is a square.
fn rational_square_root(value: &Rational) -> Option<Rational> {
    if value.is_negative() {
        return None;
    }
    let (numerator, denominator) = value.to_bigint_pair();
    let numerator_root = numerator.sqrt();
    let denominator_root = denominator.sqrt();
    if &numerator_root * &numerator_root != numerator
        || &denominator_root * &denominator_root != denominator
    {
        return None;
    }
    Rational::from_bigints(numerator_root, denominator_root)
}

/// For a homogeneous polynomial not divisible by its last variable `w`,
/// factors correspond one-to-one to those of `poly(w = 1)`; each found
/// factor is homogenised back and checked by exact division.
fn split_homogeneous(poly: &Poly, variables: &[usize]) -> Option<Vec<Poly>> {
    let total_degree = poly.total_degree();
    let homogeneous = poly
        .terms()
        .all(|(exponents, _)| exponents.iter().map(|&e| e as u64).sum::<u64>() == total_degree);
    let &last_variable = variables.last()?;
    if !homogeneous {
        return None;
    }
    let dehomogenised = poly.evaluate(last_variable, &Rational::one());
    let dehomogenised_parts = split_square_free(&dehomogenised.primitive_part());
    if dehomogenised_parts.len() < 2 {
        return None;
    }
    let mut remaining = poly.clone();
    let mut parts = Vec::new();
    for part in dehomogenised_parts {
        let homogenised = homogenise(&part, last_variable);
        remaining = remaining.exact_div(&homogenised)?;
        parts.push(homogenised);
    }
    if !remaining.is_constant() {
        parts.push(remaining);
    }
    Some(parts)
}

/// Multiplies each term by the power of `variable` that raises it to the
/// total degree.
fn homogenise(poly: &Poly, variable: usize) -> Poly {
    let total_degree = poly.total_degree();
    let terms = poly
        .terms()
        .map(|(exponents, coefficient)| {
            let mut exponents = exponents.to_vec();
            let degree: u64 = exponents.iter().map(|&e| e as u64).sum();
            let missing = u32::try_from(total_degree - degree).unwrap_or(u32::MAX);
            exponents[variable] = crate::poly::add_exponents(exponents[variable], missing);
            (exponents, coefficient.clone())
        })
        .collect();
    Poly::from_terms(poly.n_vars(), terms)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::poly::tests::{constant, small_poly, text, xyz};
    use proptest::prelude::*;

    fn factored(poly: &Poly) -> String {
        let factorisation = factor(poly);
        assert_eq!(
            factorisation.expand(),
            *poly,
            "product of factors of {}",
            text(poly)
        );
        factorisation.to_string_with_names(&["x", "y", "z"])
    }

    #[test]
    fn factor_cases() {
        let (x, y, z) = xyz();
        let one = constant(1);
        let cases = [
            (&x.pow(2) - &one, "(x - 1)*(x + 1)"),
            (
                (&x.pow(2) * &constant(4)) + &(&x * &constant(8)) + &constant(4),
                "4*(x + 1)^2",
            ),
            (&x.pow(3) - &x, "x*(x - 1)*(x + 1)"),
            (&(&x.pow(2) * &y) - &y, "y*(x - 1)*(x + 1)"),
            (&x.pow(4) - &one, "(x - 1)*(x + 1)*(x^2 + 1)"),
            (&x.pow(2) + &one, "x^2 + 1"),
            (constant(-6), "-6"),
            (Poly::zero(3), "0"),
            (-&x, "-x"),
            (x.pow(3).scale(&Rational::new(1, 2).unwrap()), "1/2*x^3"),
            (&x.pow(4) + &constant(4), "(x^2 - 2*x + 2)*(x^2 + 2*x + 2)"),
            (
                &x.pow(6) - &one,
                "(x - 1)*(x + 1)*(x^2 - x + 1)*(x^2 + x + 1)",
            ),
            ((&x * &constant(6)).pow(2) - &one, "(6*x - 1)*(6*x + 1)"),
            (&x.pow(2) - &y.pow(2), "(x - y)*(x + y)"),
            ((&x - &y).pow(2) * (&x + &z), "(x + z)*(x - y)^2"),
            ((&x - &constant(2)) * (&(&x * &y) + &z), "(x - 2)*(x*y + z)"),
            ((&(&x * &y) + &one).pow(3) * &y.pow(2), "y^2*(x*y + 1)^3"),
            ((&x.pow(2) - &y) * (&x.pow(2) + &y), "(x^2 - y)*(x^2 + y)"),
            (
                (&x + &y + &one) * (&x - &y + &constant(2)),
                "(x - y + 2)*(x + y + 1)",
            ),
            (
                (&(&x * &y) + &z.pow(2)) * (&(&x * &z) - &y.pow(2) + &one),
                "(x*z - y^2 + 1)*(x*y + z^2)",
            ),
            // s² + 2ζωs + ω²: the discriminant 4ω²(ζ² − 1) is not a square.
            (
                &(&x.pow(2) + &(&(&x * &y) * &z).scale(&Rational::from(2))) + &z.pow(2),
                "x^2 + 2*x*y*z + z^2",
            ),
            ((&x.pow(2) * &y) + &(&x * &z) + &one, "x^2*y + x*z + 1"),
        ];
        for (poly, expected) in cases {
            assert_eq!(factored(&poly), expected, "factor({})", text(&poly));
        }
    }

    #[test]
    fn huge_sparse_degrees_do_not_allocate_dense_vectors() {
        let (x, y, _) = xyz();
        let huge = &x.pow(3_000_000_000) - &constant(1);
        assert_eq!(
            rational_roots(&(&huge * &x)).unwrap(),
            vec![(Rational::zero(), 1)]
        );
        assert!(gcd(&huge, &(&x + &y)).is_one());
    }

    #[test]
    fn documented_limit_of_multivariate_splitting() {
        let (x, y, _) = xyz();
        let one = constant(1);
        let first = &(&x.pow(2) + &y.pow(2)) + &one;
        let second = &(&x.pow(3) + &y.pow(3)) + &constant(2);
        let factorisation = factor(&(&first * &second));
        assert_eq!(factorisation.expand(), &first * &second);
        assert_eq!(
            factorisation.factors.len(),
            1,
            "if this splits now, update the module docs"
        );
        assert_eq!(
            factored(&(&x.pow(3) - &y.pow(3))),
            "(x - y)*(x^2 + x*y + y^2)"
        );
    }

    #[test]
    fn polynomial_square_roots() {
        let (x, y, z) = xyz();
        let root = &(&(&x * &y) - &z.scale(&Rational::new(2, 3).unwrap())) + &constant(5);
        assert_eq!(
            polynomial_square_root(&(&root * &root)).map(|r| text(&r)),
            Some(text(&root))
        );
        assert_eq!(polynomial_square_root(&(&(&root * &root) + &x)), None);
        assert_eq!(polynomial_square_root(&(-&x.pow(2))), None);
        assert_eq!(polynomial_square_root(&x), None);
        assert_eq!(polynomial_square_root(&Poly::zero(3)), Some(Poly::zero(3)));
        assert_eq!(
            rational_square_root(&Rational::new(9, 4).unwrap()),
            Rational::new(3, 2)
        );
        assert_eq!(rational_square_root(&Rational::from(2)), None);
    }

    #[test]
    fn square_free_cases() {
        let (x, y, _) = xyz();
        let one = constant(1);
        let poly = (&x - &one).pow(3) * (&x + &one) * y.pow(2);
        let decomposition = square_free(&poly);
        assert_eq!(decomposition.expand(), poly);
        assert_eq!(
            decomposition.to_string_with_names(&["x", "y", "z"]),
            "y^2*(x - 1)^3*(x + 1)"
        );
        assert_eq!(
            square_free(&x.pow(2).scale(&Rational::from(-3))).to_string_with_names(&["x"]),
            "-3*x^2"
        );
    }

    #[test]
    fn rational_root_cases() {
        let (x, y, _) = xyz();
        let roots = |poly: &Poly| -> Vec<(String, u32)> {
            rational_roots(poly)
                .unwrap()
                .into_iter()
                .map(|(root, multiplicity)| (root.to_string(), multiplicity))
                .collect()
        };
        let cubic = (&x.scale(&Rational::from(3)) - &constant(2)) * (&x + &constant(5)).pow(2);
        assert_eq!(roots(&cubic), vec![("-5".into(), 2), ("2/3".into(), 1)]);
        assert_eq!(roots(&(&x.pow(2) + &constant(1))), vec![]);
        assert_eq!(roots(&constant(3)), vec![]);
        assert_eq!(roots(&y.pow(3)), vec![("0".into(), 3)]);
        assert!(matches!(
            rational_roots(&(&x + &y)),
            Err(PolyError::NotUnivariate { .. })
        ));
        // Large prime coefficients need Pollard's rho for the divisors.
        let big_root = Rational::new(1_000_003, 1_000_033).unwrap();
        let linear = linear_factor(&big_root, 0, 3);
        let poly = &linear * &(&x.pow(2) + &constant(7));
        assert_eq!(rational_roots(&poly).unwrap(), vec![(big_root, 1)]);
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 64, rng_seed: proptest::test_runner::RngSeed::Fixed(20_261_212), ..ProptestConfig::default() })]

        #[test]
        fn factors_multiply_back(a in small_poly(3, 2), b in small_poly(3, 2)) {
            let poly = &a * &b;
            let factorisation = factor(&poly);
            prop_assert_eq!(factorisation.expand(), poly.clone());
            for (factor, multiplicity) in &factorisation.factors {
                prop_assert!(!factor.is_constant() && *multiplicity > 0);
                prop_assert!(factor.leading_coefficient().is_positive());
            }
            let decomposition = square_free(&poly);
            prop_assert_eq!(decomposition.expand(), poly);
            for (factor, _) in &decomposition.factors {
                for variable in factor.used_variables() {
                    let derivative = factor.derivative(variable);
                    // A repeated factor involving `variable` would divide the derivative.
                    prop_assert_eq!(gcd(factor, &derivative).degree(variable), 0, "{:?} is not square-free", factor);
                }
            }
        }

        #[test]
        fn products_of_small_factors_split_completely(
            linears in prop::collection::vec((1i64..=3, -4i64..=4), 0..3),
            quadratics in prop::collection::vec((1i64..=2, -3i64..=3, 1i64..=4), 0..3),
        ) {
            let x = Poly::var(0, 1);
            let number = |value: i64| Poly::constant(Rational::from(value), 1);
            let mut poly = number(1);
            for (slope, offset) in &linears {
                poly = &poly * &(&(&x * &number(*slope)) + &number(*offset));
            }
            for (a, b, c) in &quadratics {
                let quadratic = &(&(&x.pow(2) * &number(*a)) + &(&x * &number(*b))) + &number(*c);
                poly = &poly * &quadratic;
            }
            let factorisation = factor(&poly);
            prop_assert_eq!(factorisation.expand(), poly.clone());
            for (factor, _) in &factorisation.factors {
                prop_assert!(factor.degree(0) <= 2, "{} was not split", factor);
            }
        }

        #[test]
        fn univariate_roots_are_found(roots in prop::collection::vec((-6i64..=6, 1i64..=4), 0..4), extra in small_poly(2, 2)) {
            let mut poly = extra.evaluate(1, &Rational::from(1)).evaluate(2, &Rational::from(1)).extend_vars(1);
            let poly_vars = poly.n_vars();
            let mut expected = Vec::new();
            for (numerator, denominator) in &roots {
                let root = Rational::new(*numerator, *denominator).unwrap();
                poly = &poly * &linear_factor(&root, 0, poly_vars);
                expected.push(root);
            }
            if !poly.is_zero() {
                let found = rational_roots(&poly).unwrap();
                for root in expected {
                    prop_assert!(found.iter().any(|(r, _)| *r == root), "missing root {}", root);
                }
                for (root, _) in found {
                    prop_assert!(poly.evaluate(0, &root).is_zero());
                }
            }
        }
    }
}
