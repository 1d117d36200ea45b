//! Construction of expressions: the one place where nodes are built, and the
//! automatic simplifications applied while building them.
//!
//! Invariant: every node in the arena was produced by a function here and
//! satisfies the rules below, so structurally equal values are equal handles.
//! Only cheap rules that are valid for every value of the symbols (under their
//! assumptions) run here; everything else (`expand`, `collect`, …) is a named
//! call elsewhere.
//!
//! # Sums (`add`)
//!
//! 1. Flatten: a term that is itself a sum contributes its constant and its
//!    terms; a term `c·(sum)` (a number times one sum) contributes the sum's
//!    constant and terms scaled by `c`, so `x + 2(y + 1) = x + 2y + 2`.
//! 2. Split every term into numeric coefficient and rest: `3·x·y` is
//!    (`x·y`, 3), a number is added to the constant.
//! 3. Sort the (rest, coefficient) pairs by the canonical order (`order.rs`)
//!    and combine equal rests by adding coefficients: `2x + 3x = 5x`.
//! 4. Drop terms whose coefficient became zero (exact or float).
//! 5. Fold numbers: exact + exact stays exact, anything + float is a float. A
//!    float zero constant is dropped when there are other terms.
//! 6. Result: no terms → the constant; one term and zero constant → that term
//!    as a product (`coefficient · rest`); otherwise a sum node.
//!
//! # Products (`mul`)
//!
//! 1. Flatten: a factor that is a product contributes its coefficient and its
//!    factors; a power `b^e` contributes the pair (b, e); any other factor `f`
//!    the pair (f, 1); numbers multiply the coefficient.
//! 2. Sort the (base, exponent) pairs and combine equal bases by adding
//!    exponents: `x·x² = x³`, `√x·√x = x`.
//! 3. Drop pairs with exponent zero (`x⁰ = 1`).
//! 4. Rewrite pairs that are not in normal form, and repeat from step 2 until
//!    nothing changes:
//!    - numeric base with integer exponent: fold into the coefficient;
//!    - exact positive base with non-integer rational exponent: split off the
//!      integer part of the exponent and the largest perfect power, move
//!      denominators up, and write perfect-power bases as powers of their
//!      root: `√8 = 2√2`, `4^(1/2) = 2`, `(1/2)^(1/2) = √2/2`,
//!      `4^(1/3) = 2^(2/3)`;
//!    - float base (or exponent) with numeric exponent: fold to a float when
//!      the base is non-negative or the exponent an integer;
//!    - product base with integer exponent: distribute, `(2xy)² = 4x²y²`;
//!      with other exponents, a positive numeric coefficient is split off:
//!      `(4x)^(1/2) = 2√x`;
//!    - power base `(x^a)^b`: becomes `x^(ab)` when `b` is an integer or `x`
//!      is known non-negative; for real `x` and even integer `a`,
//!      `(x^a)^b = |x|^(ab)` (so `√(ω⁴) = ω²` for real ω);
//!    - `|x|^n = x^n` for real `x` and even integer `n`.
//! 5. An exact zero coefficient makes the product zero (`0·x = 0`); a float
//!    zero coefficient is kept (`0.0·x`), since it carries a float.
//! 6. Result: no pairs → the coefficient; one pair and coefficient 1 → the
//!    pair as a power (or its base if the exponent is 1); otherwise a product
//!    node. A product never distributes over a sum: `2·(x + y)` stays a
//!    product (it is distributed only when it becomes a term of a sum, step 1
//!    of the sum rules, or by `expand`). Distributing here would make the
//!    result depend on the order of construction — `(2·(x + 1))/y` would
//!    differ from `2·((x + 1)/y)` — which the canonical form must not.
//!
//! # Powers (`pow`)
//!
//! `x^0 = 1` and `x^1 = x`; every other power is the product of the single
//! pair (x, e), normalised by the product rules above.
//!
//! # Functions (`function`)
//!
//! 1. Exact special values: `sin(0) = 0`, `cos(0) = 1`, `tan(0) = 0`,
//!    `atan(0) = 0`, `sinh(0) = 0`, `cosh(0) = 1`, `exp(0) = 1`, `log(1) = 0`, `exp(log(x)) = x`,
//!    `atan2(0, c) = 0` for `c > 0`, and, in `constant.rs`, the values at
//!    multiples of π (π is a symbol flagged as a constant, see [`pi`]):
//!    - 1b. `sin`, `cos`, `tan` of `q·π` with `q` rational of denominator
//!      1, 2, 3, 4 or 6 are their exact values (`sin(π) = 0`,
//!      `cos(π/3) = 1/2`, `sin(π/4) = √2/2`, `tan(π/6) = √3/3`); the angle is
//!      first reduced modulo 2π. `tan` at an odd multiple of π/2 is a pole:
//!      [`MathError::DivisionByZero`].
//!    - 1c. A sum argument `u + q·π` with `2q` an integer loses its π term:
//!      `sin(u + π) = −sin(u)`, `sin(u + π/2) = cos(u)`,
//!      `cos(u + π) = −cos(u)`, `cos(u + π/2) = −sin(u)`, `tan(u + π) =
//!      tan(u)` (and the other quarter turns likewise); a tangent shifted by
//!      an odd multiple of π/2 stays. The rest `u` then goes through all the
//!      rules again (it contains no π term, so this terminates).
//!    - 1d. `atan(1) = π/4`, `atan(√3) = π/3`, `atan(√3/3) = π/6`.
//!
//!    These rules come before the sign normalisation of rule 3, which is
//!    consistent with them: `sin(−π/6)` is `−1/2` by either.
//!
//! [`pi`]: crate::pi
//! 2. A float argument is evaluated (when the result is a number).
//! 3. Sign normalisation of odd and even functions: if the argument is
//!    "negative-looking" — a negative number, a product with a negative
//!    coefficient, or a sum whose first term in canonical order has a negative
//!    coefficient — then, with `u` the negation distributed over a sum,
//!    `sin(−u) = −sin(u)`, `tan(−u) = −tan(u)`, `atan(−u) = −atan(u)`,
//!    `sign(−u) = −sign(u)`, `sinh(−u) = −sinh(u)`, `cos(−u) = cos(u)`,
//!    `|−u| = |u|`, `dirac(−u) = dirac(u)`, `cosh(−u) = cosh(u)`. This makes `sin(b − a) = −sin(a − b)`.
//! 4. `abs`, `sign`, `heaviside`, `dirac` of arguments whose sign is known
//!    from the assumptions (`sign.rs`): `|x| = x` for x ≥ 0, `sign(x) = 1`
//!    for x > 0, `heaviside(0) = 1/2`, and so on.
//!
//! # Division by zero
//!
//! There is no infinity or "undefined" node. The checked constructors return
//! [`MathError::DivisionByZero`] when an exact zero is raised to a negative
//! power, [`MathError::IndeterminateFloat`] when float folding gives NaN and
//! [`MathError::FloatOverflow`] when it overflows (floats are always finite).
//! The arithmetic operators (`/`, `pow`) are the unchecked convenience form
//! for literal code and panic on these errors, exactly as Rust's integer `/`
//! panics on a zero divisor; paths that take user input (parsing,
//! substitution, evaluation) use the checked functions and return `Result`.
//!
//! Sources: the rules follow the automatic evaluation of SymPy's `Add.flatten`
//! and `Mul.flatten` and GiNaC's `expairseq` (`add::eval`, `mul::eval`), with
//! the term order replaced by the structural order of `order.rs`.

use num_bigint::BigInt;
use num_traits::{One, Signed, ToPrimitive, Zero};
use symlab_poly::Rational;

use crate::error::MathError;
use crate::expr::{Expr, FunctionKind, Node, Pair, PairSeq};
use crate::number::{Float, Number};
use crate::order::compare;
use crate::sign::{SignOutcome, is_real, sign_of};

/// Exact integer powers whose result would exceed this many bits are left
/// unevaluated, so that `2^(10^9)` cannot exhaust memory.
const MAX_POWER_BITS: u64 = 1 << 20;

/// Perfect-power extraction divides by primes up to this bound, then tests
/// whether the remaining cofactor is itself a perfect power.
const TRIAL_DIVISION_LIMIT: u32 = 1000;

/// Exponent denominators above this are not searched for perfect powers.
const MAX_ROOT_DEGREE: u32 = 64;

/// The sum of `terms`.
pub(crate) fn add(terms: &[Expr]) -> Result<Expr, MathError> {
    let mut constant = Number::zero();
    let mut pairs: Vec<(Expr, Number)> = Vec::with_capacity(terms.len());
    for &term in terms {
        match term.node() {
            Node::Number(number) => constant = constant.add(number)?,
            Node::Add(seq) => {
                constant = constant.add(&seq.number)?;
                for pair in seq.pairs.iter() {
                    pairs.push((pair.rest, pair_number(pair.coefficient).clone()));
                }
            }
            Node::Mul(seq) if scaled_sum(seq).is_some() => {
                let sum = scaled_sum(seq).unwrap_or_else(|| unreachable!());
                constant = constant.add(&sum.number.mul(&seq.number)?)?;
                for pair in sum.pairs.iter() {
                    let scaled = pair_number(pair.coefficient).mul(&seq.number)?;
                    pairs.push((pair.rest, scaled));
                }
            }
            _ => pairs.push(split_coefficient(term)),
        }
    }
    pairs.sort_by(|a, b| compare(a.0, b.0));
    let mut merged: Vec<(Expr, Number)> = Vec::with_capacity(pairs.len());
    for (rest, coefficient) in pairs {
        match merged.last_mut() {
            Some(last) if last.0 == rest => last.1 = last.1.add(&coefficient)?,
            _ => merged.push((rest, coefficient)),
        }
    }
    merged.retain(|(_, coefficient)| !coefficient.is_zero());
    if merged.is_empty() {
        return Ok(Expr::number(constant));
    }
    if matches!(constant, Number::Float(_)) && constant.is_zero() {
        constant = Number::zero();
    }
    if merged.len() == 1 && constant.is_exact_zero() {
        let (rest, coefficient) = merged.pop().unwrap_or_else(|| unreachable!());
        return Ok(term_from_pair(coefficient, rest));
    }
    let pairs: Box<[Pair]> = merged
        .into_iter()
        .map(|(rest, coefficient)| Pair {
            rest,
            coefficient: Expr::number(coefficient),
        })
        .collect();
    let seq = PairSeq {
        number: constant,
        pairs,
    };
    debug_assert!(add_invariant_holds(&seq), "sum invariant violated: {seq:?}");
    Ok(Expr::intern(Node::Add(seq)))
}

/// The product of `factors`.
pub(crate) fn mul(factors: &[Expr]) -> Result<Expr, MathError> {
    let mut coefficient = Number::one();
    let mut pairs: Vec<(Expr, Expr)> = Vec::with_capacity(factors.len());
    for &factor in factors {
        match factor.node() {
            Node::Number(number) => coefficient = coefficient.mul(number)?,
            Node::Mul(seq) => {
                coefficient = coefficient.mul(&seq.number)?;
                pairs.extend(seq.pairs.iter().map(|pair| (pair.rest, pair.coefficient)));
            }
            Node::Pow(base, exponent) => pairs.push((*base, *exponent)),
            _ => pairs.push((factor, Expr::one())),
        }
    }
    finish_product(coefficient, pairs)
}

/// `base ^ exponent`.
pub(crate) fn pow(base: Expr, exponent: Expr) -> Result<Expr, MathError> {
    if exponent.is_zero() {
        return Ok(Expr::one());
    }
    if exponent.is_one() {
        return Ok(base);
    }
    finish_product(Number::one(), vec![(base, exponent)])
}

/// `-value`.
pub(crate) fn neg(value: Expr) -> Result<Expr, MathError> {
    mul(&[Expr::integer(-1), value])
}

/// `left - right`.
pub(crate) fn sub(left: Expr, right: Expr) -> Result<Expr, MathError> {
    add(&[left, neg(right)?])
}

/// `left / right`.
pub(crate) fn div(left: Expr, right: Expr) -> Result<Expr, MathError> {
    mul(&[left, pow(right, Expr::integer(-1))?])
}

/// The numeric coefficient stored in a sum's pair.
fn pair_number(coefficient: Expr) -> &'static Number {
    match coefficient.as_number() {
        Some(number) => number,
        None => unreachable!("a sum's coefficient is always a number"),
    }
}

/// Splits a non-number, non-sum term into (rest, numeric coefficient).
fn split_coefficient(term: Expr) -> (Expr, Number) {
    match term.node() {
        Node::Mul(seq) => {
            let rest = if seq.pairs.len() == 1 {
                factor_from_pair(seq.pairs[0])
            } else {
                Expr::intern(Node::Mul(PairSeq {
                    number: Number::one(),
                    pairs: seq.pairs.clone(),
                }))
            };
            (rest, seq.number.clone())
        }
        _ => (term, Number::one()),
    }
}

/// The expression `rest ^ coefficient` of a product's pair, which is in normal
/// form by the product invariants.
fn factor_from_pair(pair: Pair) -> Expr {
    if pair.coefficient.is_one() {
        pair.rest
    } else {
        Expr::intern(Node::Pow(pair.rest, pair.coefficient))
    }
}

/// The expression `coefficient · rest` for a sum's pair.
fn term_from_pair(coefficient: Number, rest: Expr) -> Expr {
    if coefficient.is_exact_one() {
        return rest;
    }
    let pairs: Box<[Pair]> = match rest.node() {
        Node::Mul(seq) => seq.pairs.clone(),
        Node::Pow(base, exponent) => Box::new([Pair {
            rest: *base,
            coefficient: *exponent,
        }]),
        _ => Box::new([Pair {
            rest,
            coefficient: Expr::one(),
        }]),
    };
    let seq = PairSeq {
        number: coefficient,
        pairs,
    };
    debug_assert!(
        mul_invariant_holds(&seq),
        "product invariant violated: {seq:?}"
    );
    Expr::intern(Node::Mul(seq))
}

/// Steps 2–6 of the product rules.
fn finish_product(
    mut coefficient: Number,
    mut pairs: Vec<(Expr, Expr)>,
) -> Result<Expr, MathError> {
    loop {
        if coefficient.is_exact_zero() {
            return Ok(Expr::zero());
        }
        pairs.sort_by(|a, b| compare(a.0, b.0));
        let mut merged: Vec<(Expr, Expr)> = Vec::with_capacity(pairs.len());
        for (base, exponent) in pairs {
            match merged.last_mut() {
                Some(last) if last.0 == base => last.1 = add(&[last.1, exponent])?,
                _ => merged.push((base, exponent)),
            }
        }
        let mut changed = false;
        let mut next: Vec<(Expr, Expr)> = Vec::with_capacity(merged.len());
        for (base, exponent) in merged {
            if let Some(number) = exponent.as_number()
                && number.is_zero()
            {
                if let Number::Float(_) = number {
                    coefficient = coefficient.mul(&Number::Float(one_float()))?;
                }
                continue;
            }
            match rewrite_factor(base, exponent)? {
                None => next.push((base, exponent)),
                Some((factor, new_pairs)) => {
                    coefficient = coefficient.mul(&factor)?;
                    next.extend(new_pairs);
                    changed = true;
                }
            }
        }
        pairs = next;
        if !changed {
            break;
        }
    }
    if coefficient.is_exact_zero() {
        return Ok(Expr::zero());
    }
    if pairs.is_empty() {
        return Ok(Expr::number(coefficient));
    }
    if pairs.len() == 1 {
        let (base, exponent) = pairs[0];
        if coefficient.is_exact_one() {
            return Ok(factor_from_pair(Pair {
                rest: base,
                coefficient: exponent,
            }));
        }
    }
    let seq = PairSeq {
        number: coefficient,
        pairs: pairs
            .into_iter()
            .map(|(rest, coefficient)| Pair { rest, coefficient })
            .collect(),
    };
    debug_assert!(
        mul_invariant_holds(&seq),
        "product invariant violated: {seq:?}"
    );
    Ok(Expr::intern(Node::Mul(seq)))
}

fn one_float() -> Float {
    Float::new(1.0).unwrap_or_else(|| unreachable!())
}

/// The sum `s` if `product` is `c · s` (a number times one sum to the power
/// 1), which a sum distributes when it takes the product as a term.
fn scaled_sum(product: &PairSeq) -> Option<&'static PairSeq> {
    match &*product.pairs {
        [pair] if pair.coefficient.is_one() => match pair.rest.node() {
            Node::Add(sum) => Some(sum),
            _ => None,
        },
        _ => None,
    }
}

/// `-value`, distributed over a sum (so that `-(a - b)` becomes `b - a`);
/// used by the sign normalisation of function arguments.
pub(crate) fn negate_distributing(value: Expr) -> Result<Expr, MathError> {
    add(&[neg(value)?])
}

/// A factor rewritten by step 4 of the product rules: a numeric factor for
/// the coefficient and the (base, exponent) pairs that replace the factor.
type Rewritten = (Number, Vec<(Expr, Expr)>);

/// A factor `base^exponent` rewritten into a numeric factor and new pairs, or
/// `None` if it is already in normal form (step 4 of the product rules).
fn rewrite_factor(base: Expr, exponent: Expr) -> Result<Option<Rewritten>, MathError> {
    let no_pairs = Vec::new;
    match base.node() {
        Node::Number(base_number) => {
            let Some(exponent_number) = exponent.as_number() else {
                // 1^x = 1; other numbers to symbolic powers stay.
                return Ok(base_number
                    .is_exact_one()
                    .then(|| (Number::one(), no_pairs())));
            };
            match (base_number, exponent_number) {
                (Number::Exact(base_value), Number::Exact(exponent_value)) => {
                    if exponent_value.is_integer() {
                        Ok(exact_integer_power(base_value, exponent_value)?
                            .map(|value| (Number::Exact(value), no_pairs())))
                    } else {
                        reduce_rational_power(base_value, exponent_value)
                    }
                }
                _ => {
                    let base_float = base_number.to_f64();
                    let exponent_float = exponent_number.to_f64();
                    let integer_exponent = exponent_float.fract() == 0.0;
                    if base_float == 0.0 && exponent_float < 0.0 {
                        return Err(MathError::DivisionByZero);
                    }
                    if base_float >= 0.0 || integer_exponent {
                        let value = base_float.powf(exponent_float);
                        Ok(Some((Number::from_float_result(value)?, no_pairs())))
                    } else {
                        Ok(None)
                    }
                }
            }
        }
        Node::Mul(seq) => {
            if exponent.as_rational().is_some_and(Rational::is_integer) {
                let Some(power) = exponent.as_i64() else {
                    return Ok(None);
                };
                let factor = match &seq.number {
                    Number::Exact(value) => {
                        match exact_integer_power(value, &Rational::from(power))? {
                            Some(value) => Number::Exact(value),
                            None => return Ok(None),
                        }
                    }
                    float => float.pow_integer(power)?,
                };
                let mut new_pairs = Vec::with_capacity(seq.pairs.len());
                for pair in seq.pairs.iter() {
                    new_pairs.push((pair.rest, mul(&[pair.coefficient, exponent])?));
                }
                Ok(Some((factor, new_pairs)))
            } else if seq.number.is_positive() && !seq.number.is_exact_one() {
                let rest = Expr::intern(Node::Mul(PairSeq {
                    number: Number::one(),
                    pairs: seq.pairs.clone(),
                }));
                let rest = if seq.pairs.len() == 1 {
                    factor_from_pair(seq.pairs[0])
                } else {
                    rest
                };
                Ok(Some((
                    Number::one(),
                    vec![
                        (Expr::number(seq.number.clone()), exponent),
                        (rest, exponent),
                    ],
                )))
            } else {
                Ok(None)
            }
        }
        Node::Pow(inner_base, inner_exponent) => {
            let outer_integer = exponent.as_rational().is_some_and(Rational::is_integer);
            let inner_real = is_real(*inner_exponent) && is_real(exponent);
            let base_nonnegative = matches!(
                sign_of(*inner_base),
                SignOutcome::Positive | SignOutcome::Nonnegative | SignOutcome::Zero
            );
            if outer_integer || (inner_real && base_nonnegative) {
                let product = mul(&[*inner_exponent, exponent])?;
                return Ok(Some((Number::one(), vec![(*inner_base, product)])));
            }
            let inner_even = inner_exponent
                .as_rational()
                .is_some_and(|value| value.is_integer() && is_even(value));
            if inner_even && is_real(*inner_base) && exponent.as_rational().is_some() {
                let product = mul(&[*inner_exponent, exponent])?;
                let absolute = function(FunctionKind::Abs, &[*inner_base])?;
                return Ok(Some((Number::one(), vec![(absolute, product)])));
            }
            Ok(None)
        }
        Node::Function(FunctionKind::Abs, args) => {
            let even = exponent
                .as_rational()
                .is_some_and(|value| value.is_integer() && is_even(value));
            if even && is_real(args[0]) {
                Ok(Some((Number::one(), vec![(args[0], exponent)])))
            } else {
                Ok(None)
            }
        }
        _ => Ok(None),
    }
}

fn is_even(value: &Rational) -> bool {
    value.is_integer() && (value.numer() % BigInt::from(2)).is_zero()
}

/// `base^exponent` for an integer exponent, or `None` if the result would be
/// too large to compute (it then stays unevaluated).
fn exact_integer_power(
    base: &Rational,
    exponent: &Rational,
) -> Result<Option<Rational>, MathError> {
    if base.is_zero() {
        return if exponent.is_negative() {
            Err(MathError::DivisionByZero)
        } else {
            Ok(Some(Rational::zero()))
        };
    }
    if base.is_one() {
        return Ok(Some(Rational::one()));
    }
    if *base == Rational::from(-1) {
        return Ok(Some(if is_even(exponent) {
            Rational::one()
        } else {
            Rational::from(-1)
        }));
    }
    let Some(power) = exponent.to_i64() else {
        return Ok(None);
    };
    let bits = base.numer().bits().max(base.denom().bits());
    if bits.saturating_mul(power.unsigned_abs()) > MAX_POWER_BITS {
        return Ok(None);
    }
    Ok(base.pow(power))
}

/// Normal form of `base^exponent` for an exact base and a non-integer rational
/// exponent: `(coefficient, pairs)` with every pair an integer base ≥ 2 to an
/// exponent in (0, 1) that has no perfect-power part, or `None` if the input
/// is already such a pair (or cannot be simplified, as for negative bases).
fn reduce_rational_power(
    base: &Rational,
    exponent: &Rational,
) -> Result<Option<Rewritten>, MathError> {
    if base.is_zero() {
        return if exponent.is_negative() {
            Err(MathError::DivisionByZero)
        } else {
            Ok(Some((Number::zero(), Vec::new())))
        };
    }
    if base.is_one() {
        return Ok(Some((Number::one(), Vec::new())));
    }
    if base.is_negative() {
        return Ok(None);
    }
    let whole = exponent.floor();
    let fraction = exponent - &whole;
    let Some(mut coefficient) = exact_integer_power(base, &whole)? else {
        return Ok(None);
    };
    let numerator = base.numer();
    let denominator = base.denom();
    let mut pairs = Vec::new();
    let mut changed = !whole.is_zero();
    // (a/b)^f = a^f · b^(1-f) / b, so that only positive powers of integers remain.
    let mut parts = vec![(numerator, fraction.clone())];
    if !denominator.is_one() {
        changed = true;
        coefficient = coefficient
            .checked_div(&Rational::from_bigint(denominator.clone()))
            .unwrap_or_else(|| unreachable!("a denominator is never zero"));
        parts.push((denominator, &Rational::one() - &fraction));
    }
    for (integer, power) in parts {
        let (root_part, cofactor) = extract_perfect_power(&integer, &power.denom());
        if !root_part.is_one() {
            changed = true;
            // root_part^(q·p/q) = root_part^p.
            let numerator_power = Rational::from_bigint(power.numer());
            match exact_integer_power(&Rational::from_bigint(root_part), &numerator_power)? {
                Some(value) => coefficient = &coefficient * &value,
                None => return Ok(None),
            }
        }
        if !cofactor.is_one() {
            // A cofactor that is itself a perfect power c^k becomes c to k
            // times the exponent (4^(1/3) = 2^(2/3)), so equal prime-power
            // bases meet and combine; the next round normalises the result.
            let (root, degree) = perfect_power_root(&cofactor);
            if degree > 1 {
                changed = true;
                let scaled = &power * &Rational::from(degree);
                pairs.push((
                    Expr::rational(Rational::from_bigint(root)),
                    Expr::rational(scaled),
                ));
            } else {
                pairs.push((
                    Expr::rational(Rational::from_bigint(cofactor)),
                    Expr::rational(power),
                ));
            }
        }
    }
    if !changed {
        return Ok(None);
    }
    Ok(Some((Number::Exact(coefficient), pairs)))
}

/// Writes `value = root^degree · cofactor` with `root` as large as trial
/// division up to [`TRIAL_DIVISION_LIMIT`] plus a final perfect-power test
/// can find; returns `(root, cofactor)`.
fn extract_perfect_power(value: &BigInt, degree: &BigInt) -> (BigInt, BigInt) {
    let Some(degree) = degree
        .to_u32()
        .filter(|&d| (2..=MAX_ROOT_DEGREE).contains(&d))
    else {
        return (BigInt::one(), value.clone());
    };
    let mut root = BigInt::one();
    let mut cofactor = BigInt::one();
    let mut remaining = value.abs();
    let mut prime = 2u32;
    while prime <= TRIAL_DIVISION_LIMIT && BigInt::from(prime) * BigInt::from(prime) <= remaining {
        let divisor = BigInt::from(prime);
        let mut multiplicity = 0u32;
        while (&remaining % &divisor).is_zero() {
            remaining /= &divisor;
            multiplicity += 1;
        }
        root *= divisor.pow(multiplicity / degree);
        cofactor *= divisor.pow(multiplicity % degree);
        prime += if prime == 2 { 1 } else { 2 };
    }
    if remaining > BigInt::one() {
        let candidate = remaining.nth_root(degree);
        if candidate.pow(degree) == remaining {
            root *= candidate;
        } else {
            cofactor *= remaining;
        }
    }
    (root, cofactor)
}

/// Writes `value = root^degree` with the largest possible `degree` (1 if
/// `value` is not a perfect power); values above 512 bits are not searched.
fn perfect_power_root(value: &BigInt) -> (BigInt, u32) {
    let bits = value.bits();
    if bits > 512 || *value <= BigInt::one() {
        return (value.clone(), 1);
    }
    for degree in (2..=bits as u32).rev() {
        let root = value.nth_root(degree);
        if root > BigInt::one() && root.pow(degree) == *value {
            return (root, degree);
        }
    }
    (value.clone(), 1)
}

/// True if `value` "looks negative" for sign normalisation (function rule 3).
pub(crate) fn looks_negative(value: Expr) -> bool {
    match value.node() {
        Node::Number(number) => number.is_negative(),
        Node::Mul(seq) => seq.number.is_negative(),
        Node::Add(seq) => seq
            .pairs
            .first()
            .is_some_and(|pair| pair_number(pair.coefficient).is_negative()),
        _ => false,
    }
}

/// The known function `kind` applied to `args`; the caller checks the arity.
pub(crate) fn function(kind: FunctionKind, args: &[Expr]) -> Result<Expr, MathError> {
    use FunctionKind as F;
    let argument = args[0];
    if let Some(value) = evaluate_float(kind, args) {
        return Ok(value);
    }
    if let Some(value) = crate::constant::special_value(kind, argument)? {
        return Ok(value);
    }
    let sign = || sign_of(argument);
    let simplified = match kind {
        F::Sin | F::Tan | F::Atan | F::Sinh if argument.is_zero() => Some(Expr::zero()),
        F::Cos | F::Exp | F::Cosh if argument.is_zero() => Some(Expr::one()),
        F::Log if argument.is_one() => Some(Expr::zero()),
        F::Exp => match argument.node() {
            Node::Function(F::Log, inner) => Some(inner[0]),
            _ => None,
        },
        F::Sin | F::Tan | F::Atan | F::Sign | F::Sinh if looks_negative(argument) => {
            Some(neg(function(kind, &[negate_distributing(argument)?])?)?)
        }
        F::Cos | F::Abs | F::Dirac | F::Cosh if looks_negative(argument) => {
            Some(function(kind, &[negate_distributing(argument)?])?)
        }
        F::Abs => match sign() {
            SignOutcome::Positive | SignOutcome::Nonnegative | SignOutcome::Zero => Some(argument),
            SignOutcome::Negative | SignOutcome::Nonpositive => Some(neg(argument)?),
            SignOutcome::Unknown => None,
        },
        F::Sign => match sign() {
            SignOutcome::Positive => Some(Expr::one()),
            SignOutcome::Negative => Some(Expr::integer(-1)),
            SignOutcome::Zero => Some(Expr::zero()),
            _ => None,
        },
        F::Heaviside => match sign() {
            SignOutcome::Positive => Some(Expr::one()),
            SignOutcome::Negative => Some(Expr::zero()),
            SignOutcome::Zero => Some(Expr::rational(Rational::new(1, 2).unwrap_or_default())),
            _ => None,
        },
        F::Dirac => match sign() {
            SignOutcome::Positive | SignOutcome::Negative => Some(Expr::zero()),
            _ => None,
        },
        F::Atan2 => {
            let x_positive = matches!(sign_of(args[1]), SignOutcome::Positive);
            (argument.is_zero() && x_positive).then(Expr::zero)
        }
        _ => None,
    };
    if let Some(value) = simplified {
        return Ok(value);
    }
    Ok(Expr::intern(Node::Function(kind, args.into())))
}

/// The float value of `kind(args)` when every argument is a number and at
/// least one is a float, and the result is a real number.
fn evaluate_float(kind: FunctionKind, args: &[Expr]) -> Option<Expr> {
    let numbers: Vec<&Number> = args
        .iter()
        .map(|arg| arg.as_number())
        .collect::<Option<_>>()?;
    if !numbers
        .iter()
        .any(|number| matches!(number, Number::Float(_)))
    {
        return None;
    }
    let x = numbers[0].to_f64();
    let value = match kind {
        FunctionKind::Sin => x.sin(),
        FunctionKind::Cos => x.cos(),
        FunctionKind::Tan => x.tan(),
        FunctionKind::Exp => x.exp(),
        FunctionKind::Log => x.ln(),
        FunctionKind::Abs => x.abs(),
        FunctionKind::Sign => {
            if x == 0.0 {
                0.0
            } else {
                x.signum()
            }
        }
        FunctionKind::Atan => x.atan(),
        FunctionKind::Sinh => x.sinh(),
        FunctionKind::Cosh => x.cosh(),
        FunctionKind::Atan2 => x.atan2(numbers[1].to_f64()),
        FunctionKind::Heaviside => {
            if x == 0.0 {
                0.5
            } else if x > 0.0 {
                1.0
            } else {
                0.0
            }
        }
        FunctionKind::Dirac => {
            if x == 0.0 {
                return None;
            }
            0.0
        }
    };
    value
        .is_finite()
        .then(|| Float::new(value).map(|float| Expr::number(Number::Float(float))))
        .flatten()
}

/// An undefined function value `name^(order)(argument)`.
pub(crate) fn applied(name: &str, derivative_order: u32, argument: Expr) -> Expr {
    Expr::raw_applied(name, derivative_order, argument)
}

/// The sum invariants: sorted distinct rests that are neither numbers nor
/// sums nor products with a coefficient other than 1; non-zero numeric
/// coefficients; more than one term unless the constant is non-zero.
fn add_invariant_holds(seq: &PairSeq) -> bool {
    let sorted = seq
        .pairs
        .windows(2)
        .all(|window| compare(window[0].rest, window[1].rest).is_lt());
    let terms_ok = seq.pairs.iter().all(|pair| {
        let rest_ok = match pair.rest.node() {
            Node::Number(_) | Node::Add(_) => false,
            Node::Mul(inner) => inner.number.is_exact_one(),
            _ => true,
        };
        rest_ok && pair.coefficient.as_number().is_some_and(|c| !c.is_zero())
    });
    let size_ok = seq.pairs.len() >= 2 || (seq.pairs.len() == 1 && !seq.number.is_exact_zero());
    sorted && terms_ok && size_ok
}

/// The product invariants: sorted distinct bases that are not products with an
/// integer exponent; non-zero exponents; a non-zero coefficient; more than one
/// factor unless the coefficient is not 1.
fn mul_invariant_holds(seq: &PairSeq) -> bool {
    let sorted = seq
        .pairs
        .windows(2)
        .all(|window| compare(window[0].rest, window[1].rest).is_lt());
    let factors_ok = seq.pairs.iter().all(|pair| {
        let integer_exponent = pair
            .coefficient
            .as_rational()
            .is_some_and(Rational::is_integer);
        let product_base = matches!(pair.rest.node(), Node::Mul(_));
        !(pair.coefficient.is_zero() || (integer_exponent && product_base))
    });
    let size_ok = seq.pairs.len() >= 2 || (seq.pairs.len() == 1 && !seq.number.is_exact_one());
    sorted && factors_ok && size_ok && !seq.number.is_exact_zero()
}
