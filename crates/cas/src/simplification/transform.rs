//! Structural operations: substitution, expansion, coefficients, degrees,
//! numerator/denominator, collection, and queries over subexpressions.
//!
//! Invariant: every result is rebuilt through the canonical constructors and
//! has the same value as the input (substitution: the same value once the
//! replacements are made). Nothing here forms common denominators or
//! factors; those belong to the polynomial layer.

use std::collections::{BTreeMap, BTreeSet, HashMap, HashSet};

use crate::canonical;
use crate::error::MathError;
use symlab_poly::Rational;

use crate::expr::{Expr, Node};
use crate::number::Number;
use crate::rebuild::map_children;

impl Expr {
    /// `self` with every occurrence of `from` replaced by `to`.
    ///
    /// Occurrences are whole subexpressions equal to `from` (a symbol, a
    /// coordinate such as `q.dot()`, a function value such as `sin(x)`, or any
    /// other node); substituting `t = 0` in `ẏ(t)` gives `ẏ(0)`. Fails if the
    /// result divides by an exact zero.
    pub fn subs(self, from: Expr, to: impl Into<Expr>) -> Result<Expr, MathError> {
        self.subs_many(&[(from, to.into())])
    }

    /// Simultaneous substitution: all pairs are replaced at once, so
    /// `subs_many(&[(x, y), (y, x)])` swaps `x` and `y`.
    pub fn subs_many(self, replacements: &[(Expr, Expr)]) -> Result<Expr, MathError> {
        let table: HashMap<Expr, Expr> = replacements.iter().copied().collect();
        let mut memo = HashMap::new();
        substitute(self, &table, &mut memo)
    }

    /// Substitutes the pairs one after another (each sees the previous result).
    pub fn subs_sequential(self, replacements: &[(Expr, Expr)]) -> Result<Expr, MathError> {
        replacements
            .iter()
            .try_fold(self, |value, &(from, to)| value.subs(from, to))
    }

    /// True if `part` occurs in `self` as a subexpression.
    ///
    /// Each distinct node is visited once (a shared subexpression is not walked again), so
    /// the cost is linear in the size of the graph, not of the written-out tree.
    pub fn has(self, part: Expr) -> bool {
        let mut seen: HashSet<Expr> = HashSet::new();
        let mut pending = vec![self];
        let mut visit = |child: Expr, pending: &mut Vec<Expr>| {
            if seen.insert(child) {
                pending.push(child);
            }
        };
        while let Some(node) = pending.pop() {
            if node == part {
                return true;
            }
            match node.node() {
                Node::Number(_) | Node::Symbol(_) => {}
                Node::Applied(applied) => visit(applied.argument, &mut pending),
                Node::Function(_, args) => args.iter().for_each(|&arg| visit(arg, &mut pending)),
                Node::Pow(base, exponent) => {
                    visit(*base, &mut pending);
                    visit(*exponent, &mut pending);
                }
                Node::Mul(seq) | Node::Add(seq) => {
                    for pair in &seq.pairs {
                        visit(pair.rest, &mut pending);
                        visit(pair.coefficient, &mut pending);
                    }
                }
            }
        }
        false
    }

    /// The symbols occurring in `self` (including the `t` inside `y(t)`), in
    /// canonical order and without repetition. Constants such as π are not
    /// free symbols.
    pub fn free_symbols(self) -> Vec<Expr> {
        let mut found = BTreeSet::new();
        collect_symbols(self, &mut found);
        found.into_iter().collect()
    }

    /// Distributes products over sums and expands positive integer powers of
    /// sums (multinomially), recursively, also inside function arguments.
    pub fn expand(self) -> Result<Expr, MathError> {
        let mut memo = HashMap::new();
        expand(self, &mut memo)
    }

    /// The coefficient of `kernel^n` in the expanded form of `self`, where
    /// `kernel` is any subexpression (a symbol, `q.ddot()`, `sin(q)`, …) and
    /// the coefficient is free of it. `n = 0` gives the part free of `kernel`.
    pub fn coeff(self, kernel: Expr, n: i64) -> Result<Expr, MathError> {
        let mut matching = Vec::new();
        for term in terms(self.expand()?) {
            let (power, rest) = split_kernel(term, kernel)?;
            if power == n && !rest.has(kernel) {
                matching.push(rest);
            }
        }
        canonical::add(&matching)
    }

    /// The degree of the expanded `self` as a polynomial in `kernel`, or `None`
    /// if it is not a polynomial in it (negative powers, or `kernel` inside
    /// another function). The degree of zero is 0.
    pub fn degree(self, kernel: Expr) -> Result<Option<i64>, MathError> {
        let mut highest = 0;
        for term in terms(self.expand()?) {
            let (power, rest) = split_kernel(term, kernel)?;
            if power < 0 || rest.has(kernel) {
                return Ok(None);
            }
            highest = highest.max(power);
        }
        Ok(Some(highest))
    }

    /// The numerator: `self` without its factors with negative exponents (and
    /// the numerator of a rational coefficient). No common denominator is
    /// formed for sums: `numer(1/x + 1) = 1/x + 1`.
    pub fn numer(self) -> Expr {
        self.numer_denom().0
    }

    /// The denominator: the factors of `self` with negative exponents, with
    /// the exponent's sign flipped, times the coefficient's denominator.
    pub fn denom(self) -> Expr {
        self.numer_denom().1
    }

    /// `(numer, denom)` together; `numer / denom == self`.
    pub fn numer_denom(self) -> (Expr, Expr) {
        let (coefficient, factors) = match self.node() {
            Node::Number(number) => (number.clone(), Vec::new()),
            Node::Mul(seq) => (
                seq.number.clone(),
                seq.pairs
                    .iter()
                    .map(|pair| (pair.rest, pair.coefficient))
                    .collect(),
            ),
            Node::Pow(base, exponent) => (Number::one(), vec![(*base, *exponent)]),
            _ => return (self, Expr::one()),
        };
        let (mut numerator, mut denominator) = match &coefficient {
            Number::Exact(value) => (
                vec![Expr::rational(Rational::from_bigint(value.numer()))],
                vec![Expr::rational(Rational::from_bigint(value.denom()))],
            ),
            Number::Float(_) => (vec![Expr::number(coefficient.clone())], Vec::new()),
        };
        for (base, exponent) in factors {
            if crate::canonical::looks_negative(exponent) {
                let flipped =
                    canonical::neg(exponent).and_then(|positive| canonical::pow(base, positive));
                match flipped {
                    Ok(factor) => denominator.push(factor),
                    Err(_) => return (self, Expr::one()),
                }
            } else {
                match canonical::pow(base, exponent) {
                    Ok(factor) => numerator.push(factor),
                    Err(_) => return (self, Expr::one()),
                }
            }
        }
        match (canonical::mul(&numerator), canonical::mul(&denominator)) {
            (Ok(numerator), Ok(denominator)) => (numerator, denominator),
            _ => (self, Expr::one()),
        }
    }

    /// Groups the expanded `self` by products of powers of the `kernels`:
    /// `collect(a·x + b·x + c, &[x]) = (a + b)·x + c`.
    pub fn collect(self, kernels: &[Expr]) -> Result<Expr, MathError> {
        let mut groups: BTreeMap<Vec<i64>, Vec<Expr>> = BTreeMap::new();
        for term in terms(self.expand()?) {
            let mut powers = Vec::with_capacity(kernels.len());
            let mut rest = term;
            for &kernel in kernels {
                let (power, remaining) = split_kernel(rest, kernel)?;
                powers.push(power);
                rest = remaining;
            }
            groups.entry(powers).or_default().push(rest);
        }
        let mut result = Vec::with_capacity(groups.len());
        for (powers, coefficients) in groups {
            let mut factors = vec![canonical::add(&coefficients)?];
            for (&kernel, &power) in kernels.iter().zip(&powers) {
                factors.push(canonical::pow(kernel, Expr::integer(power))?);
            }
            result.push(canonical::mul(&factors)?);
        }
        canonical::add(&result)
    }
}

fn substitute(
    value: Expr,
    table: &HashMap<Expr, Expr>,
    memo: &mut HashMap<Expr, Expr>,
) -> Result<Expr, MathError> {
    crate::stack::deep(|| substitute_level(value, table, memo))
}

/// One level of [`substitute`].
fn substitute_level(
    value: Expr,
    table: &HashMap<Expr, Expr>,
    memo: &mut HashMap<Expr, Expr>,
) -> Result<Expr, MathError> {
    if let Some(&replacement) = table.get(&value) {
        return Ok(replacement);
    }
    if let Some(&known) = memo.get(&value) {
        return Ok(known);
    }
    let result = map_children(value, |child| substitute(child, table, memo))?;
    memo.insert(value, result);
    Ok(result)
}

fn collect_symbols(value: Expr, found: &mut BTreeSet<Expr>) {
    crate::stack::deep(|| collect_symbols_level(value, found));
}

/// One level of [`collect_symbols`].
fn collect_symbols_level(value: Expr, found: &mut BTreeSet<Expr>) {
    if let Node::Symbol(symbol) = value.node()
        && symbol.constant().is_none()
    {
        found.insert(value);
    }
    for child in value.children() {
        collect_symbols(child, found);
    }
}

/// The terms of a sum (the constant included), or the value itself.
fn terms(value: Expr) -> Vec<Expr> {
    match value.node() {
        Node::Add(seq) => {
            let mut result: Vec<Expr> = seq
                .pairs
                .iter()
                .map(|pair| canonical::mul(&[pair.coefficient, pair.rest]))
                .collect::<Result<_, _>>()
                .unwrap_or_else(|_| vec![value]);
            if !seq.number.is_zero() {
                result.push(Expr::number(seq.number.clone()));
            }
            result
        }
        _ if value.is_zero() => Vec::new(),
        _ => vec![value],
    }
}

/// Splits a product into (integer power of `kernel`, the other factors).
fn split_kernel(term: Expr, kernel: Expr) -> Result<(i64, Expr), MathError> {
    if term == kernel {
        return Ok((1, Expr::one()));
    }
    match term.node() {
        Node::Pow(base, exponent) if *base == kernel => match exponent.as_i64() {
            Some(power) => Ok((power, Expr::one())),
            None => Ok((0, term)),
        },
        Node::Mul(seq) => {
            let mut power = 0;
            let mut others = vec![Expr::number(seq.number.clone())];
            for pair in seq.pairs.iter() {
                match (pair.rest == kernel, pair.coefficient.as_i64()) {
                    (true, Some(exponent)) => power += exponent,
                    _ => others.push(canonical::pow(pair.rest, pair.coefficient)?),
                }
            }
            Ok((power, canonical::mul(&others)?))
        }
        _ => Ok((0, term)),
    }
}

fn expand(value: Expr, memo: &mut HashMap<Expr, Expr>) -> Result<Expr, MathError> {
    crate::stack::deep(|| expand_level(value, memo))
}

/// One level of [`expand`].
fn expand_level(value: Expr, memo: &mut HashMap<Expr, Expr>) -> Result<Expr, MathError> {
    if let Some(&known) = memo.get(&value) {
        return Ok(known);
    }
    let result = match value.node() {
        Node::Number(_) | Node::Symbol(_) => value,
        Node::Mul(seq) => {
            let mut product = vec![Expr::number(seq.number.clone())];
            for pair in seq.pairs.iter() {
                product = distribute_combined(
                    &product,
                    &terms(expand_power(pair.rest, pair.coefficient, memo)?),
                )?;
            }
            canonical::add(&product)?
        }
        Node::Pow(base, exponent) => expand_power(*base, *exponent, memo)?,
        _ => map_children(value, |child| expand(child, memo))?,
    };
    memo.insert(value, result);
    Ok(result)
}

/// The most terms [`Expr::expand`] builds when it multiplies out a power of a sum: like
/// `kernels.rs`'s reduction limit, far above what a report needs ((x + y)^100 has 101 terms),
/// far below what runs out of memory (the coefficients of (x + y)^p have up to p bits each).
pub const MAX_EXPANDED_TERMS: u64 = 10_000;

/// Refuses to expand a sum of `n_terms` terms to the power `power` when the result could
/// have more than [`MAX_EXPANDED_TERMS`] terms: with distinct kernels it has
/// C(n_terms + power − 1, power) of them, and that is the bound used (exact for two or more
/// terms without common kernels, an upper bound otherwise).
fn refuse_huge_expansion(n_terms: usize, power: i64) -> Result<(), MathError> {
    let estimate = expanded_power_terms(n_terms, power);
    if estimate > MAX_EXPANDED_TERMS as f64 {
        return Err(MathError::TooLarge {
            operation: "expand",
            estimated_terms: format!("{estimate:.3e}"),
            limit: MAX_EXPANDED_TERMS,
        });
    }
    Ok(())
}

/// The number of terms of a sum of `n_terms` terms to the power `power`, multiplied out, when
/// the terms share no kernels: C(n_terms + power − 1, power), estimated in `f64` (an upper
/// bound otherwise). [`Expr::expand`] refuses powers above [`MAX_EXPANDED_TERMS`] by it.
pub fn expanded_power_terms(n_terms: usize, power: i64) -> f64 {
    // C(n + p − 1, p) = Π_{i=1..n−1} (p + i) / i.
    let mut estimate = 1.0f64;
    for i in 1..n_terms {
        estimate *= (power as f64 + i as f64) / i as f64;
    }
    estimate
}

/// Expands `base^exponent`; a sum to a positive integer power is multiplied
/// out by repeated squaring of term lists.
fn expand_power(
    base: Expr,
    exponent: Expr,
    memo: &mut HashMap<Expr, Expr>,
) -> Result<Expr, MathError> {
    let expanded_base = expand(base, memo)?;
    let expanded_exponent = expand(exponent, memo)?;
    if let (Node::Add(_), Some(power)) = (expanded_base.node(), expanded_exponent.as_i64())
        && power > 1
    {
        let base_terms = terms(expanded_base);
        refuse_huge_expansion(base_terms.len(), power)?;
        if let Ok(power) = usize::try_from(power)
            && share_no_kernel(&base_terms)
        {
            return multinomial_power(&base_terms, power);
        }
        let mut result = vec![Expr::one()];
        let mut square = base_terms;
        let mut remaining = power;
        while remaining > 0 {
            if remaining & 1 == 1 {
                result = distribute_combined(&result, &square)?;
            }
            remaining >>= 1;
            if remaining > 0 {
                square = distribute_combined(&square, &square)?;
            }
        }
        return canonical::add(&result);
    }
    match canonical::pow(expanded_base, expanded_exponent) {
        Ok(power) => Ok(power),
        // The base expanded to zero under a negative power: keep the original
        // base, which has the same (undefined) value, rather than failing.
        Err(MathError::DivisionByZero) => canonical::pow(base, expanded_exponent),
        Err(error) => Err(error),
    }
}

/// The kernels (symbols, function values) of a monomial with an exact
/// coefficient and exact numeric exponents, or `None` for any other term (a
/// float, a sum or product under a power, a numeric radical, a symbolic
/// exponent).
fn monomial_kernels(term: Expr) -> Option<Vec<Expr>> {
    let is_kernel = |base: Expr| {
        matches!(
            base.node(),
            Node::Symbol(_) | Node::Applied(_) | Node::Function(..)
        )
    };
    let is_exact = |number: Expr| matches!(number.node(), Node::Number(Number::Exact(_)));
    match term.node() {
        Node::Number(Number::Exact(_)) => Some(Vec::new()),
        Node::Symbol(_) | Node::Applied(_) | Node::Function(..) => Some(vec![term]),
        Node::Pow(base, exponent) => (is_kernel(*base) && is_exact(*exponent)).then(|| vec![*base]),
        Node::Mul(seq) if matches!(seq.number, Number::Exact(_)) => seq
            .pairs
            .iter()
            .map(|pair| (is_kernel(pair.rest) && is_exact(pair.coefficient)).then_some(pair.rest))
            .collect(),
        _ => None,
    }
}

/// True if every term is a monomial (see [`monomial_kernels`]) and no kernel
/// occurs in two terms, as in `x + 2y + sin(z) + 1`.
fn share_no_kernel(terms: &[Expr]) -> bool {
    let mut seen = HashSet::new();
    terms.iter().all(|&term| {
        monomial_kernels(term)
            .is_some_and(|kernels| kernels.into_iter().all(|kernel| seen.insert(kernel)))
    })
}

/// `(t₁ + … + t_k)^n` by the multinomial theorem: the sum over exponent
/// vectors `e` with `|e| = n` of `n!/(e₁!…e_k!) · t₁^e₁ … t_k^e_k`.
///
/// For terms that share no kernel ([`share_no_kernel`]) every exponent vector
/// gives a different monomial, so each of the C(n+k−1, k−1) products is a
/// term of the result and none is formed in vain. Repeated squaring forms
/// many products that then combine: 19 800 at its last step for
/// `(x + y + z + 1)^15`, whose result has 816 terms.
fn multinomial_power(terms: &[Expr], power: usize) -> Result<Expr, MathError> {
    // powers[j][e] = terms[j]^e.
    let powers = terms
        .iter()
        .map(|&term| {
            (0..=power)
                .map(|exponent| canonical::pow(term, Expr::integer(exponent as i64)))
                .collect::<Result<Vec<_>, _>>()
        })
        .collect::<Result<Vec<_>, _>>()?;
    let mut products = Vec::new();
    let mut factors = Vec::with_capacity(terms.len() + 1);
    push_multinomial_terms(
        &powers,
        power,
        &Rational::one(),
        &mut factors,
        &mut products,
    )?;
    canonical::add(&products)
}

/// Pushes `coefficient · Π factors · Π powers[j][e_j]` for every exponent
/// vector `e` of the remaining terms with `|e| = remaining`, each times its
/// multinomial coefficient.
fn push_multinomial_terms(
    powers: &[Vec<Expr>],
    remaining: usize,
    coefficient: &Rational,
    factors: &mut Vec<Expr>,
    products: &mut Vec<Expr>,
) -> Result<(), MathError> {
    match powers {
        [] => Ok(()),
        [last] => {
            factors.push(last[remaining]);
            factors.push(Expr::rational(coefficient.clone()));
            products.push(canonical::mul(factors)?);
            factors.truncate(factors.len() - 2);
            Ok(())
        }
        [first, others @ ..] => {
            // C(remaining, exponent), updated as the exponent grows.
            let mut binomial = Rational::one();
            for (exponent, &first_power) in first.iter().enumerate().take(remaining + 1) {
                factors.push(first_power);
                let scaled = coefficient * &binomial;
                push_multinomial_terms(others, remaining - exponent, &scaled, factors, products)?;
                factors.pop();
                binomial = (&binomial * &Rational::from((remaining - exponent) as u64))
                    .checked_div(&Rational::from(exponent as u64 + 1))
                    .ok_or(MathError::DivisionByZero)?;
            }
            Ok(())
        }
    }
}

/// The terms of `(Σ left)·(Σ right)` with like terms combined.
///
/// Combining after every multiplication keeps the lists as short as the
/// partial results: without it, the products of `(x + y + z + 1)^15` by
/// repeated squaring pile up to 231 000 uncombined terms before the final
/// sum instead of at most 19 800 products at one step.
fn distribute_combined(left: &[Expr], right: &[Expr]) -> Result<Vec<Expr>, MathError> {
    let mut products = Vec::with_capacity(left.len() * right.len());
    for &a in left {
        for &b in right {
            products.push(canonical::mul(&[a, b])?);
        }
    }
    Ok(terms(canonical::add(&products)?))
}
