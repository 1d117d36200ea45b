//! Splitting a denominator D(s) with symbolic coefficients into factors of degree ≤ 2 in s, so
//! that partial fractions need only the quadratic formula.
//!
//! A denominator such as s³ + (a + b)s² + ab·s, or (s + 1)(s² + ω²) multiplied out, has
//! coefficients in Q[a, b, ω] and degree 3 in s, so `roots` has no closed form for it as it
//! stands. Two steps factor it over Q(parameters):
//!
//! 1. `factor` (the polynomial layer's multivariate factorisation): contents in every variable,
//!    the square-free decomposition, quadratic factors with a square discriminant.
//! 2. For a piece still of degree ≥ 3 in s, its linear factors q·s + p by the rational root
//!    theorem over Q\[parameters\] (Gauss's lemma: in a primitive polynomial Σ cₖ sᵏ, a linear
//!    factor q·s + p has p | c₀ and q | cₙ in Q\[parameters\]). The candidates are ± the
//!    products of the irreducible factors of c₀ and cₙ (with multiplicity) times the divisors
//!    of their integer contents, each tested exactly by Σ cₖ (−p)ᵏ qⁿ⁻ᵏ = 0 and divided out.
//!
//! **Invariant:** the pieces multiply back to the input exactly (each division is checked by
//! multiplying back); a piece that cannot be split further is returned whole, so a factor can
//! be missed (the candidate list is capped at [`CANDIDATE_LIMIT`]), never invented.

use crate::expr::Expr;
use crate::rational_function::{cancel, factor};

use super::LaplaceError;
use super::terms::factors_of;

/// The most candidate linear factors tried for one piece.
pub(crate) const CANDIDATE_LIMIT: usize = 4096;

/// The largest integer content whose divisors are enumerated (by trial division).
const DIVISOR_LIMIT: i64 = 1_000_000;

/// `polynomial` (a polynomial in `s`) as `(piece, multiplicity)` pairs whose product is
/// `polynomial`; pieces free of `s` are constants. Pieces of degree ≤ 2 in `s`, or with
/// numeric coefficients (which `roots` factors itself), are left as they are.
pub(crate) fn split_denominator(
    polynomial: Expr,
    s: Expr,
) -> Result<Vec<(Expr, u32)>, LaplaceError> {
    let expanded = polynomial.expand()?;
    if !needs_splitting(expanded, s)? {
        return Ok(vec![(expanded, 1)]);
    }
    let mut pieces = Vec::new();
    for (base, exponent) in factors_of(factor(expanded)?) {
        let Some(multiplicity) = exponent.as_i64().and_then(|e| u32::try_from(e).ok()) else {
            // `factor` writes integer multiplicities; anything else stays whole.
            pieces.push((base.pow(exponent), 1));
            continue;
        };
        let base = base.expand()?;
        if !needs_splitting(base, s)? {
            pieces.push((base, multiplicity));
            continue;
        }
        for (piece, inner) in linear_factors(base, s)? {
            pieces.push((piece, inner * multiplicity));
        }
    }
    Ok(pieces)
}

/// True for a polynomial of degree ≥ 3 in `s` with a coefficient that is not a number.
fn needs_splitting(polynomial: Expr, s: Expr) -> Result<bool, LaplaceError> {
    let Some(degree) = polynomial.degree(s)? else {
        return Ok(false);
    };
    if degree < 3 {
        return Ok(false);
    }
    for power in 0..=degree {
        if !polynomial.coeff(s, power)?.is_number() {
            return Ok(true);
        }
    }
    Ok(false)
}

/// The linear factors of `polynomial` in `s` found by the rational root theorem over
/// Q\[parameters\] (step 2 of the module doc), each with its multiplicity, and the remaining
/// cofactor (multiplicity 1).
fn linear_factors(polynomial: Expr, s: Expr) -> Result<Vec<(Expr, u32)>, LaplaceError> {
    let mut remaining = polynomial;
    let mut found: Vec<(Expr, u32)> = Vec::new();
    'search: loop {
        let degree = remaining.degree(s)?.unwrap_or(0);
        if degree < 3 {
            break;
        }
        let coefficients = (0..=degree)
            .map(|power| remaining.coeff(s, power).and_then(|c| c.expand()))
            .collect::<Result<Vec<_>, _>>()?;
        let constant_divisors = divisors(coefficients[0])?;
        let leading_divisors = divisors(coefficients[coefficients.len() - 1])?;
        let mut tried = 0usize;
        for p in &constant_divisors {
            for q in &leading_divisors {
                for sign in [1, -1] {
                    tried += 1;
                    if tried > CANDIDATE_LIMIT {
                        break 'search;
                    }
                    let p = *p * sign;
                    if !is_root_of(&coefficients, p, *q)? {
                        continue;
                    }
                    let linear = (*q * s + p).expand()?;
                    let quotient = cancel(remaining / linear)?.expand()?;
                    if !(quotient * linear - remaining).expand()?.is_zero() {
                        continue;
                    }
                    match found.iter_mut().find(|(earlier, _)| *earlier == linear) {
                        Some((_, multiplicity)) => *multiplicity += 1,
                        None => found.push((linear, 1)),
                    }
                    remaining = quotient;
                    continue 'search;
                }
            }
        }
        break;
    }
    found.push((remaining, 1));
    Ok(found)
}

/// True if q·s + p divides Σ cₖ sᵏ, i.e. Σ cₖ (−p)ᵏ qⁿ⁻ᵏ = 0 (the polynomial at s = −p/q,
/// times qⁿ, so no fractions arise).
fn is_root_of(coefficients: &[Expr], p: Expr, q: Expr) -> Result<bool, LaplaceError> {
    let degree = coefficients.len() - 1;
    let terms: Vec<Expr> = coefficients
        .iter()
        .enumerate()
        .map(|(power, coefficient)| {
            *coefficient * (-p).pow(power as i32) * q.pow((degree - power) as i32)
        })
        .collect();
    Ok(crate::ops::try_sum(&terms)?.expand()?.is_zero())
}

/// The divisors of a polynomial coefficient up to sign: every product of its irreducible
/// factors (with multiplicity) times a positive divisor of its integer content. Empty when the
/// coefficient is not a polynomial with integer content the search can handle.
fn divisors(coefficient: Expr) -> Result<Vec<Expr>, LaplaceError> {
    let mut numeric = Vec::new();
    let mut polynomial_factors: Vec<(Expr, u32)> = Vec::new();
    for (base, exponent) in factors_of(factor(coefficient)?) {
        if base.is_number() && exponent.is_one() {
            numeric.push(base);
            continue;
        }
        let Some(multiplicity) = exponent.as_i64().and_then(|e| u32::try_from(e).ok()) else {
            return Ok(Vec::new());
        };
        polynomial_factors.push((base, multiplicity));
    }
    let content = numeric
        .iter()
        .try_fold(Expr::from(1), |product, factor| product.try_mul(*factor))?;
    let Some(content) = content.as_i64().map(i64::unsigned_abs) else {
        return Ok(Vec::new());
    };
    if content == 0 || content > DIVISOR_LIMIT as u64 {
        return Ok(Vec::new());
    }
    let integers: Vec<i64> = (1..=content as i64)
        .take_while(|d| (*d as u64) * (*d as u64) <= content)
        .filter(|d| content % (*d as u64) == 0)
        .flat_map(|d| {
            let other = (content / d as u64) as i64;
            if other == d { vec![d] } else { vec![d, other] }
        })
        .collect();
    let mut products = vec![Expr::from(1)];
    for (base, multiplicity) in polynomial_factors {
        let mut next = Vec::with_capacity(products.len() * (multiplicity as usize + 1));
        for product in &products {
            for power in 0..=multiplicity {
                next.push(*product * base.pow(power as i32));
            }
        }
        products = next;
        if products.len() > CANDIDATE_LIMIT {
            products.truncate(CANDIDATE_LIMIT);
            break;
        }
    }
    let mut all = Vec::with_capacity(products.len() * integers.len());
    // Small candidates first: the roots of denominators people write have small numbers.
    let mut integers = integers;
    integers.sort_unstable();
    for product in &products {
        for integer in &integers {
            all.push((*product * Expr::from(*integer)).expand()?);
        }
    }
    Ok(all)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{positive, sym};

    fn product_of(pieces: &[(Expr, u32)]) -> Expr {
        pieces
            .iter()
            .fold(Expr::from(1), |product, (piece, multiplicity)| {
                product * piece.pow(*multiplicity as i32)
            })
    }

    #[test]
    fn a_linear_factor_with_a_parameter_root_is_split_off_when_factor_alone_cannot() {
        // (s + 2a)(s² + a²s + 1) has degree 3 in both s and a, so neither contents nor a
        // square discriminant split it; s = −2a is a root found from the divisors of c₀ = 2a.
        let s = sym("s");
        let a = sym("a").assume(positive());
        let cubic = ((s + 2 * a) * (s.pow(2) + a.pow(2) * s + 1))
            .expand()
            .unwrap();
        // The multivariate factorisation alone leaves it whole.
        let factored = factor(cubic).unwrap();
        assert!(
            factors_of(factored)
                .iter()
                .any(|(base, _)| base.degree(s).unwrap() == Some(3)),
            "{}",
            factored.to_plain()
        );
        let pieces = split_denominator(cubic, s).unwrap();
        assert!(
            pieces.contains(&((s + 2 * a).expand().unwrap(), 1)),
            "{pieces:?}"
        );
        assert!(
            pieces
                .iter()
                .all(|(piece, _)| piece.degree(s).unwrap().unwrap_or(0) <= 2)
        );
        assert!((product_of(&pieces) - cubic).expand().unwrap().is_zero());
    }

    #[test]
    fn repeated_and_scaled_linear_factors_keep_their_multiplicity() {
        // (2s + a)²(s + b)(s² + 1) expanded: the square-free step separates the square, the
        // content in b splits off s + b.
        let s = sym("s");
        let (a, b) = (sym("a"), sym("b"));
        let quintic = ((2 * s + a).pow(2) * (s + b) * (s.pow(2) + 1))
            .expand()
            .unwrap();
        let pieces = split_denominator(quintic, s).unwrap();
        assert!((product_of(&pieces) - quintic).expand().unwrap().is_zero());
        assert!(
            pieces
                .iter()
                .all(|(piece, _)| piece.degree(s).unwrap().unwrap_or(0) <= 2)
        );
        assert!(
            pieces
                .iter()
                .any(|(piece, multiplicity)| *multiplicity == 2 && piece.has(a)),
            "{pieces:?}"
        );
    }

    #[test]
    fn an_irreducible_symbolic_cubic_stays_whole() {
        // s³ + a·s + 1 has no linear factor over Q(a): candidates ±1 fail (1 ± a + 1 ≠ 0).
        let s = sym("s");
        let a = sym("a");
        let cubic = s.pow(3) + a * s + 1;
        let pieces = split_denominator(cubic, s).unwrap();
        assert_eq!(pieces.len(), 1, "{pieces:?}");
        assert!((product_of(&pieces) - cubic).expand().unwrap().is_zero());
    }
}
