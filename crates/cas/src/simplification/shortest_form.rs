//! The shortest equivalent form of a result: [`operation_count`], SymPy's `count_ops` rule on
//! symlab's tree, and [`shortest_form`], which returns whichever of the input, the candidates
//! of `simplify` and the forms below has the fewest operations. The transforms and the ODE
//! solver pass their results through it, so that a result prints as short as it can.
//!
//! The forms added here (candidate H, computed with `simplify`'s candidates for this module
//! only): the rational normal form over the kernels with the numerator's common content and
//! monomial taken out and its remaining terms grouped by their functions (powers of `exp`, `sin`, `cos`, `heaviside`,
//! …), each group's coefficient, a polynomial in the other kernels, written expanded, factored
//! or collected, whichever is shortest, over the denominator written the same way:
//! `e^(−t)·(ω² + ω + 1)/(ω² + 1) − ω·cos(ω·t)/(ω² + 1)` and the like. Each is built twice: with
//! the kernels as they are, and with every `exp(k·u)` (rational `k`) written as a power of one
//! `exp(u/L)`, so that `e^(−2t) + e^(−t)/2` becomes `(2·e^t + 1)·e^(−2t)/2`. [`shortest_form`]
//! also tries each form with the exponentials of a product merged into one,
//! `e^(−T·a)·e^(−T·s) = e^(−T·(a + s))`, and then each form so far with the pairs of
//! exponentials of opposite arguments in a sum written as hyperbolic functions,
//! `a·r·e^u + b·r·e^(−u) = (a + b)·r·cosh(u) + (a − b)·r·sinh(u)` (same factor `r`, `u` not a
//! number), so that `e^(2t)/4 − e^(−2t)/4` becomes `sinh(2t)/2`.
//!
//! Invariant: every form considered equals the input for all values of its symbols (rational
//! arithmetic over the kernels, factorisation over Q, `exp(k·u) = exp(u)^k`,
//! `exp(a)·exp(b) = exp(a + b)`, `e^(±u) = cosh(u) ± sinh(u)`); ties keep the earlier form,
//! the input first, so a result that is already shortest comes back unchanged.

use std::collections::BTreeMap;

use num_integer::Integer;
use symlab_poly::{Poly, Rational, factor as factor_poly};

use crate::canonical;
use crate::expr::{Expr, FunctionKind, Node, View};
use crate::kernels::{KernelRing, PolyFraction, SimplifyError};
use crate::rational_function::factorisation_to_expr;
use crate::simplify::{
    SIMPLIFY_TERM_BUDGET, collected_polynomial, expression_size, simplify, simplify_candidates,
};

/// SymPy's `count_ops` (not visual) on symlab's tree: the number of operations needed to
/// write the expression.
///
/// A rational number costs one for a minus sign and one for a denominator; a symbol or a
/// float costs nothing; a function (including an undefined function) costs one plus its
/// arguments (`heaviside` one more, for SymPy's second argument 1/2), a derivative of an
/// undefined function one more; a power costs one plus base and exponent, except `b^(−1)`,
/// which costs one (a division) plus `b`. A sum of `n` terms costs `n − 1`, one more if every
/// term is negative, plus each term without its sign. A product costs one for a negative
/// coefficient; then it is split into a numerator and a denominator (the factors of negative
/// exponent, `exp` of a negative argument, the coefficient's denominator): a denominator costs
/// one (the division) plus numerator and denominator, each as a product; without one, `k`
/// factors (the coefficient counted as one if it is not 1) cost `k − 1` plus each factor. As
/// in SymPy, a side that is an integer times one sum counts as the sum with the integer
/// distributed over it (`2·(3s² − 1)` as `6s² − 2`), and so is a number times one sum.
///
/// ```
/// use symlab_cas::{exp, operation_count, sin, sym};
/// let t = sym("t");
/// // sin(t)·e^(−t) is sin(t)/e^t: a division, sin and exp.
/// assert_eq!(operation_count(sin(t) * exp(-t)), 3);
/// assert_eq!(operation_count(t.pow(2) + 1), 2);
/// ```
pub fn operation_count(value: Expr) -> usize {
    match value.view() {
        View::Number(number) => number_count(number.as_exact()),
        View::Symbol(_) => 0,
        View::Applied {
            derivative_order,
            argument,
            ..
        } => 1 + usize::from(derivative_order > 0) + operation_count(argument),
        // SymPy's Heaviside carries its value at zero, 1/2, as a second argument: a division.
        View::Function {
            kind: FunctionKind::Heaviside,
            args,
        } => 2 + operation_count(args[0]),
        View::Function { args, .. } => {
            1 + args.iter().map(|&arg| operation_count(arg)).sum::<usize>()
        }
        View::Pow { base, exponent } => power_count(base, exponent),
        View::Mul {
            coefficient,
            factors,
        } => {
            // SymPy builds a number times one sum as the sum with the number distributed.
            if let [pair] = factors
                && pair.coefficient.is_one()
                && matches!(pair.rest.view(), View::Add { .. })
                && let Ok(distributed) = canonical::add(&[value])
                && matches!(distributed.view(), View::Add { .. })
            {
                return operation_count(distributed);
            }
            let pairs: Vec<(Expr, Expr)> = factors
                .iter()
                .map(|pair| (pair.rest, pair.coefficient))
                .collect();
            product_count(coefficient.as_exact(), coefficient.is_negative(), &pairs)
        }
        View::Add { constant, terms } => {
            // Each argument of the sum as (is negative, count without its sign).
            let mut arguments: Vec<(bool, usize)> = Vec::new();
            if !constant.is_exact_zero() {
                let magnitude = constant.as_exact().map(|r| r.abs());
                arguments.push((constant.is_negative(), number_count(magnitude.as_ref())));
            }
            for term in terms {
                arguments.push(term_count(term.rest, term.coefficient));
            }
            let all_negative = arguments.iter().all(|(negative, _)| *negative);
            arguments.len().saturating_sub(1)
                + usize::from(all_negative)
                + arguments.iter().map(|(_, count)| count).sum::<usize>()
        }
    }
}

fn number_count(rational: Option<&Rational>) -> usize {
    rational.map_or(0, |rational| {
        usize::from(rational.is_negative()) + usize::from(!rational.is_integer())
    })
}

fn power_count(base: Expr, exponent: Expr) -> usize {
    if is_minus_one(exponent) {
        1 + operation_count(base)
    } else {
        1 + operation_count(base) + operation_count(exponent)
    }
}

fn is_minus_one(value: Expr) -> bool {
    matches!(value.view(), View::Number(number) if number.as_i64() == Some(-1))
}

fn is_one(value: Expr) -> bool {
    matches!(value.view(), View::Number(number) if number.is_exact_one())
}

/// A term `coefficient · rest` of a sum: whether it is negative, and its count without the
/// sign.
fn term_count(rest: Expr, coefficient: Expr) -> (bool, usize) {
    let View::Number(number) = coefficient.view() else {
        return (
            false,
            operation_count(rest) + 1 + operation_count(coefficient),
        );
    };
    let magnitude_one = number
        .as_exact()
        .is_some_and(|r| r.abs() == Rational::from(1));
    let pairs: Vec<(Expr, Expr)> = match rest.view() {
        // SymPy keeps `b^k` with the coefficient ±1 a power, otherwise a factor of a product.
        View::Pow { base, exponent } if magnitude_one => {
            return (number.is_negative(), power_count(base, exponent));
        }
        View::Pow { base, exponent } => vec![(base, exponent)],
        View::Mul {
            coefficient: inner,
            factors,
        } if inner.is_exact_one() => factors
            .iter()
            .map(|pair| (pair.rest, pair.coefficient))
            .collect(),
        _ => vec![(rest, Expr::from(1))],
    };
    (
        number.is_negative(),
        product_count(number.as_exact(), false, &pairs),
    )
}

/// Whether an exponent (or the argument of `exp`) carries a minus sign in SymPy's sense: a
/// negative number, a product with a negative coefficient, or a sum with more negative terms
/// than positive ones.
fn has_minus_sign(value: Expr) -> bool {
    match value.view() {
        View::Number(number) => number.is_negative(),
        View::Mul { coefficient, .. } => coefficient.is_negative(),
        View::Add { constant, terms } => {
            let mut negative = terms
                .iter()
                .filter(|term| has_minus_sign(term.coefficient))
                .count();
            let mut positive = terms.len() - negative;
            if !constant.is_exact_zero() {
                if constant.is_negative() {
                    negative += 1;
                } else {
                    positive += 1;
                }
            }
            negative > positive
        }
        _ => false,
    }
}

/// `−value` with the minus sign distributed over a sum, as SymPy builds it.
fn negated(value: Expr) -> Expr {
    canonical::neg(value)
        .and_then(|negative| canonical::add(&[negative]))
        .unwrap_or(value)
}

/// One factor `base^exponent` of a product; `flip` counts it as a factor of the
/// denominator, with the sign of its exponent (or of its `exp` argument) removed.
fn factor_count(base: Expr, exponent: Expr, flip: bool) -> usize {
    if !flip {
        return if is_one(exponent) {
            operation_count(base)
        } else {
            power_count(base, exponent)
        };
    }
    if let View::Function {
        kind: FunctionKind::Exp,
        args,
    } = base.view()
        && is_one(exponent)
    {
        return 1 + operation_count(negated(args[0]));
    }
    let positive = negated(exponent);
    if is_one(positive) {
        operation_count(base)
    } else {
        1 + operation_count(base) + operation_count(positive)
    }
}

/// One side of a product: `integer` (an integer other than 1, or `None`) times the factors.
/// An integer times a single sum is counted as SymPy's `Mul` builds it, distributed.
fn side_count(integer: Option<&Rational>, factors: &[(Expr, Expr)], flip: bool) -> usize {
    if let (Some(integer), [(base, exponent)]) = (integer, factors)
        && matches!(base.view(), View::Add { .. })
    {
        let unit_power = if flip {
            is_minus_one(*exponent)
        } else {
            is_one(*exponent)
        };
        if unit_power
            && let Ok(scaled) = canonical::mul(&[Expr::rational(integer.clone()), *base])
            && let Ok(distributed) = canonical::add(&[scaled])
            && matches!(distributed.view(), View::Add { .. })
        {
            return operation_count(distributed);
        }
    }
    let counts: Vec<usize> = factors
        .iter()
        .map(|(base, exponent)| factor_count(*base, *exponent, flip))
        .collect();
    let arguments = counts.len() + usize::from(integer.is_some());
    arguments.saturating_sub(1) + counts.iter().sum::<usize>()
}

/// A product of a coefficient and factors; `negative` is the coefficient's sign, which costs
/// one (the coefficient's magnitude is what is split into numerator and denominator).
fn product_count(
    coefficient: Option<&Rational>,
    negative: bool,
    factors: &[(Expr, Expr)],
) -> usize {
    let magnitude = coefficient.map(|r| r.abs());
    let numerator_integer = magnitude
        .as_ref()
        .map(|r| Rational::from_bigint(r.numer()))
        .filter(|integer| !integer.is_one());
    let denominator_integer = magnitude
        .as_ref()
        .filter(|r| !r.is_integer())
        .map(|r| Rational::from_bigint(r.denom()));
    let in_denominator = |(base, exponent): &(Expr, Expr)| -> bool {
        if is_one(*exponent) {
            matches!(
                base.view(),
                View::Function { kind: FunctionKind::Exp, args } if has_minus_sign(args[0])
            )
        } else {
            has_minus_sign(*exponent)
        }
    };
    let numerator: Vec<(Expr, Expr)> = factors
        .iter()
        .filter(|factor| !in_denominator(factor))
        .copied()
        .collect();
    let denominator: Vec<(Expr, Expr)> = factors
        .iter()
        .filter(|factor| in_denominator(factor))
        .copied()
        .collect();
    let sign = usize::from(negative);
    let numerator_count = side_count(numerator_integer.as_ref(), &numerator, false);
    if denominator.is_empty() && denominator_integer.is_none() {
        return sign + numerator_count;
    }
    sign + 1 + numerator_count + side_count(denominator_integer.as_ref(), &denominator, true)
}

/// The input, `simplify`'s candidates and the forms of the module documentation, each also
/// with its exponentials merged, and each of those with its exponential pairs written as
/// `sinh` and `cosh`: the one of fewest [`operation_count`] (then least
/// [`expression_size`], then the earliest), if it has fewer operations than the input;
/// otherwise the input. Powers `exp(u)^k` of the candidates are written `exp(k·u)`.
///
/// ```
/// use symlab_cas::{exp, shortest_form, sym};
/// let t = sym("t");
/// // e^(−2t)/2 + t·e^(−2t) (8 operations) = (t + 1/2)·e^(−2t) (5: exp, the product 2t,
/// // the division, the sum and its 1/2).
/// let sum = exp(-2 * t) / 2 + exp(-2 * t) * t;
/// assert_eq!(shortest_form(sum).unwrap(), (t + symlab_cas::rat(1, 2)) * exp(-2 * t));
/// ```
pub fn shortest_form(value: Expr) -> Result<Expr, SimplifyError> {
    let mut forms = vec![value];
    for form in simplify_candidates(value)? {
        let folded = folded_exponential_powers(form)?;
        if !forms.contains(&folded) {
            forms.push(folded);
        }
    }
    for index in 0..forms.len() {
        let merged = merged_exponentials(forms[index])?;
        if !forms.contains(&merged) {
            forms.push(merged);
        }
    }
    for index in 0..forms.len() {
        let hyperbolic = hyperbolic_pairs(forms[index])?;
        if !forms.contains(&hyperbolic) {
            forms.push(hyperbolic);
        }
    }
    // Only a form with fewer operations than the input replaces it.
    let input_count = operation_count(value);
    let mut best: Option<(usize, usize, Expr)> = None;
    for &form in &forms[1..] {
        let count = operation_count(form);
        if count >= input_count {
            continue;
        }
        let key = (count, expression_size(form));
        if best.is_none_or(|(best_count, best_size, _)| key < (best_count, best_size)) {
            best = Some((key.0, key.1, form));
        }
    }
    Ok(best.map_or(value, |(_, _, form)| form))
}

/// Candidate H (see the module documentation): the forms grouped by their
/// functions, with the kernels as they are and with the exponentials in one base. Empty when
/// a form would exceed the term budget.
pub(crate) fn function_grouped_candidates(value: Expr) -> Result<Vec<Expr>, SimplifyError> {
    let mut forms = Vec::with_capacity(2);
    let mut variants = vec![value];
    let in_base = exponentials_in_one_base(value)?;
    if in_base != value {
        variants.push(in_base);
    }
    for variant in variants {
        let Some((ring, fraction)) = within_budget(variant)? else {
            continue;
        };
        if fraction.is_zero() {
            return Ok(Vec::new());
        }
        let numerator = shortest_numerator(&ring, &fraction.numerator)?;
        let denominator = shortest_polynomial(&ring, &fraction.denominator)?;
        let form = folded_exponential_powers(canonical::div(numerator, denominator)?)?;
        if !forms.contains(&form) {
            forms.push(form);
        }
    }
    Ok(forms)
}

/// The kernel ring and fraction of `value`, or `None` beyond `simplify`'s term budget.
fn within_budget(value: Expr) -> Result<Option<(KernelRing, PolyFraction)>, SimplifyError> {
    match KernelRing::from_exprs_within(&[value], SIMPLIFY_TERM_BUDGET) {
        Ok((ring, fractions)) => Ok(fractions
            .into_iter()
            .next()
            .map(|fraction| (ring, fraction.normalised()))),
        Err(SimplifyError::TooLarge { .. } | SimplifyError::ExponentTooLarge { .. }) => Ok(None),
        Err(error) => Err(error),
    }
}

/// The shortest of a polynomial expanded, factored over Q, and collected (its content and
/// common monomial taken out).
fn shortest_polynomial(ring: &KernelRing, poly: &Poly) -> Result<Expr, SimplifyError> {
    let mut options = vec![ring.poly_to_expr(poly)?];
    if poly.n_terms() > 1 && factorable(poly) {
        options.push(factorisation_to_expr(ring, &factor_poly(poly))?);
    }
    if let Some((content, monomial, rest)) = collected_polynomial(poly) {
        let monomial = ring.poly_to_expr(&monomial)?;
        // The content taken out, or left in the sum: 2·(3s² − 1) or (t + 1/2)·t.
        options.push(canonical::mul(&[
            Expr::rational(content.clone()),
            monomial,
            ring.poly_to_expr(&rest)?,
        ])?);
        options.push(canonical::mul(&[
            monomial,
            ring.poly_to_expr(&rest.scale(&content))?,
        ])?);
    }
    Ok(fewest_operations(&options))
}

/// The numerator's shortest form: [`shortest_polynomial`], or its content and common monomial
/// times its other terms grouped by their functions (with either sign of the content).
fn shortest_numerator(ring: &KernelRing, poly: &Poly) -> Result<Expr, SimplifyError> {
    let mut options = vec![shortest_polynomial(ring, poly)?];
    let functions: Vec<bool> = ring
        .kernels()
        .iter()
        .map(|kernel| matches!(kernel.node(), Node::Function(..)))
        .collect();
    let (content, monomial, rest) = collected_polynomial(poly)
        .unwrap_or_else(|| (Rational::one(), Poly::one(poly.n_vars()), poly.clone()));
    let monomial = ring.poly_to_expr(&monomial)?;
    // The content taken out with either sign, or left in the sum.
    for (outside, inside) in [
        (content.clone(), Rational::one()),
        (-content.clone(), Rational::from(-1)),
        (Rational::one(), content.clone()),
    ] {
        let grouped = grouped_by_functions(ring, &rest.scale(&inside), &functions)?;
        options.push(canonical::mul(&[
            Expr::rational(outside),
            monomial,
            grouped,
        ])?);
    }
    Ok(fewest_operations(&options))
}

/// The terms of `poly` grouped by their monomial in the function kernels, each group's
/// coefficient (a polynomial in the other kernels) in its [`shortest_polynomial`] form.
fn grouped_by_functions(
    ring: &KernelRing,
    poly: &Poly,
    functions: &[bool],
) -> Result<Expr, SimplifyError> {
    let n_vars = poly.n_vars();
    let mut groups: BTreeMap<Vec<u32>, Vec<(Vec<u32>, Rational)>> = BTreeMap::new();
    for (exponents, coefficient) in poly.terms() {
        let split = |keep: bool| -> Vec<u32> {
            exponents
                .iter()
                .enumerate()
                .map(|(index, &exponent)| {
                    if functions.get(index).copied().unwrap_or(false) == keep {
                        exponent
                    } else {
                        0
                    }
                })
                .collect()
        };
        groups
            .entry(split(true))
            .or_default()
            .push((split(false), coefficient.clone()));
    }
    let mut terms = Vec::with_capacity(groups.len());
    for (key, parts) in groups {
        let coefficient = shortest_polynomial(ring, &Poly::from_terms(n_vars, parts))?;
        let monomial = ring.poly_to_expr(&Poly::monomial(&key, Rational::one(), n_vars))?;
        terms.push(canonical::mul(&[coefficient, monomial])?);
    }
    Ok(canonical::add(&terms)?)
}

/// True if `poly` is of low enough degree in every kernel for automatic factorisation.
fn factorable(poly: &Poly) -> bool {
    poly.used_variables()
        .into_iter()
        .all(|variable| poly.degree(variable) <= crate::simplify::MAX_AUTOMATIC_FACTOR_DEGREE)
}

/// The first of `options` with the fewest operations.
fn fewest_operations(options: &[Expr]) -> Expr {
    let mut best = options[0];
    let mut best_count = operation_count(best);
    for &option in &options[1..] {
        let count = operation_count(option);
        if count < best_count {
            best = option;
            best_count = count;
        }
    }
    best
}

/// `value` with every `exp(k·u)` (k rational, `u` not a product with a numeric coefficient)
/// written `exp(u/L)^(k·L)`, `L` the least common denominator of the `k` of one `u`: the
/// exponentials of one `u` become powers of one kernel.
pub(crate) fn exponentials_in_one_base(value: Expr) -> Result<Expr, SimplifyError> {
    let mut found: Vec<(Expr, Rational, Expr)> = Vec::new();
    let mut stack = vec![value];
    while let Some(current) = stack.pop() {
        if let Node::Function(FunctionKind::Exp, args) = current.node() {
            let (multiple, unit) = split_multiple(args[0])?;
            if !found.iter().any(|(known, _, _)| *known == current) {
                found.push((current, multiple, unit));
            }
            continue;
        }
        stack.extend(current.children());
    }
    let mut replacements = Vec::new();
    for (exponential, multiple, unit) in &found {
        let denominator = found
            .iter()
            .filter(|(_, _, other)| other == unit)
            .fold(num_bigint::BigInt::from(1), |lcm, (_, other, _)| {
                lcm.lcm(&other.denom())
            });
        let denominator = Rational::from_bigint(denominator);
        let base = canonical::function(
            FunctionKind::Exp,
            &[canonical::div(*unit, Expr::rational(denominator.clone()))?],
        )?;
        let power = multiple * &denominator;
        let Some(power) = power.to_i64() else {
            return Ok(value);
        };
        replacements.push((*exponential, canonical::pow(base, Expr::integer(power))?));
    }
    Ok(value.subs_many(&replacements)?)
}

/// An argument `k·u` as (k, u), k the rational coefficient of a product (or 1).
fn split_multiple(argument: Expr) -> Result<(Rational, Expr), SimplifyError> {
    if let View::Mul { coefficient, .. } = argument.view()
        && let Some(multiple) = coefficient.as_exact()
        && !multiple.is_one()
    {
        let unit = canonical::div(argument, Expr::rational(multiple.clone()))?;
        return Ok((multiple.clone(), unit));
    }
    Ok((Rational::one(), argument))
}

/// `value` with every power `exp(u)^k` (integer `k`) written `exp(k·u)`.
fn folded_exponential_powers(value: Expr) -> Result<Expr, SimplifyError> {
    let rebuilt = crate::rebuild::map_children(value, folded_exponential_powers)?;
    let folded = |base: Expr, exponent: Expr| -> Result<Option<Expr>, SimplifyError> {
        if let Node::Function(FunctionKind::Exp, args) = base.node()
            && !exponent.is_one()
            && exponent
                .as_rational()
                .is_some_and(|power| power.is_integer())
        {
            let argument = canonical::mul(&[exponent, args[0]])?;
            return Ok(Some(canonical::function(FunctionKind::Exp, &[argument])?));
        }
        Ok(None)
    };
    match rebuilt.node() {
        Node::Pow(base, exponent) => Ok(folded(*base, *exponent)?.unwrap_or(rebuilt)),
        Node::Mul(seq) => {
            let mut factors = vec![Expr::number(seq.number.clone())];
            let mut changed = false;
            for pair in seq.pairs.iter() {
                match folded(pair.rest, pair.coefficient)? {
                    Some(exponential) => {
                        changed = true;
                        factors.push(exponential);
                    }
                    None => factors.push(canonical::pow(pair.rest, pair.coefficient)?),
                }
            }
            if changed {
                Ok(canonical::mul(&factors)?)
            } else {
                Ok(rebuilt)
            }
        }
        _ => Ok(rebuilt),
    }
}

/// `value` with the exponentials of each product merged into one, `exp(a)·exp(b)^k =
/// exp(a + k·b)`, the merged argument simplified.
fn merged_exponentials(value: Expr) -> Result<Expr, SimplifyError> {
    let rebuilt = crate::rebuild::map_children(value, merged_exponentials)?;
    let Node::Mul(seq) = rebuilt.node() else {
        return Ok(rebuilt);
    };
    let mut arguments = Vec::new();
    let mut others = vec![Expr::number(seq.number.clone())];
    for pair in seq.pairs.iter() {
        match (pair.rest.node(), pair.coefficient.as_rational()) {
            (Node::Function(FunctionKind::Exp, args), Some(power)) if power.is_integer() => {
                arguments.push(canonical::mul(&[pair.coefficient, args[0]])?);
            }
            _ => others.push(canonical::pow(pair.rest, pair.coefficient)?),
        }
    }
    if arguments.len() < 2 {
        return Ok(rebuilt);
    }
    let argument = simplify(canonical::add(&arguments)?)?;
    others.push(canonical::function(FunctionKind::Exp, &[argument])?);
    Ok(canonical::mul(&others)?)
}

/// One term `coefficient · other · exp(argument)` of a sum, with the argument's sign taken out:
/// `unit` does not look negative and `argument = ±unit`.
struct ExponentialSummand {
    coefficient: Expr,
    other: Expr,
    unit: Expr,
    positive: bool,
}

/// A term `coefficient · rest` of a sum as an [`ExponentialSummand`], if `rest` is one
/// exponential of a non-numeric argument times factors without another exponential of that
/// kind (`exp(u)` to the first power).
fn exponential_summand(
    rest: Expr,
    coefficient: Expr,
) -> Result<Option<ExponentialSummand>, SimplifyError> {
    let (argument, other) = match rest.node() {
        Node::Function(FunctionKind::Exp, args) => (args[0], Expr::one()),
        Node::Mul(seq) => {
            let exponentials: Vec<usize> = seq
                .pairs
                .iter()
                .enumerate()
                .filter(|(_, pair)| {
                    matches!(pair.rest.node(), Node::Function(FunctionKind::Exp, _))
                })
                .map(|(index, _)| index)
                .collect();
            let [index] = exponentials[..] else {
                return Ok(None);
            };
            let pair = &seq.pairs[index];
            if !pair.coefficient.is_one() {
                return Ok(None);
            }
            let Node::Function(_, args) = pair.rest.node() else {
                return Ok(None);
            };
            let mut factors = vec![Expr::number(seq.number.clone())];
            for (position, other) in seq.pairs.iter().enumerate() {
                if position != index {
                    factors.push(canonical::pow(other.rest, other.coefficient)?);
                }
            }
            (args[0], canonical::mul(&factors)?)
        }
        _ => return Ok(None),
    };
    if argument.is_number() {
        return Ok(None);
    }
    let positive = !canonical::looks_negative(argument);
    let unit = if positive {
        argument
    } else {
        negated(argument)
    };
    Ok(Some(ExponentialSummand {
        coefficient,
        other,
        unit,
        positive,
    }))
}

/// `value` with each pair `a·r·e^u + b·r·e^(−u)` of a sum (the same factor `r`, `u` not a
/// number) written `(a + b)·r·cosh(u) + (a − b)·r·sinh(u)`, in every part.
fn hyperbolic_pairs(value: Expr) -> Result<Expr, SimplifyError> {
    let rebuilt = crate::rebuild::map_children(value, hyperbolic_pairs)?;
    let Node::Add(seq) = rebuilt.node() else {
        return Ok(rebuilt);
    };
    let mut parsed = Vec::with_capacity(seq.pairs.len());
    for pair in seq.pairs.iter() {
        parsed.push(exponential_summand(pair.rest, pair.coefficient)?);
    }
    let mut used = vec![false; parsed.len()];
    let mut terms = vec![Expr::number(seq.number.clone())];
    let mut changed = false;
    for first in 0..parsed.len() {
        if used[first] {
            continue;
        }
        used[first] = true;
        let partner = parsed[first].as_ref().and_then(|own| {
            (first + 1..parsed.len()).find_map(|later| {
                let other = parsed[later].as_ref()?;
                (!used[later]
                    && other.positive != own.positive
                    && other.unit == own.unit
                    && other.other == own.other)
                    .then_some((later, own, other))
            })
        });
        let Some((later, own, other)) = partner else {
            let pair = &seq.pairs[first];
            terms.push(canonical::mul(&[pair.coefficient, pair.rest])?);
            continue;
        };
        used[later] = true;
        changed = true;
        // a is the coefficient of e^u, b that of e^(−u).
        let (a, b) = if own.positive {
            (own.coefficient, other.coefficient)
        } else {
            (other.coefficient, own.coefficient)
        };
        let hyperbolic_cosine = canonical::function(FunctionKind::Cosh, &[own.unit])?;
        let hyperbolic_sine = canonical::function(FunctionKind::Sinh, &[own.unit])?;
        let sum = canonical::add(&[a, b])?;
        let difference = canonical::sub(a, b)?;
        terms.push(canonical::mul(&[sum, own.other, hyperbolic_cosine])?);
        terms.push(canonical::mul(&[difference, own.other, hyperbolic_sine])?);
    }
    if !changed {
        return Ok(rebuilt);
    }
    Ok(canonical::add(&terms)?)
}
