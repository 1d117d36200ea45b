//! The layout step shared by all printers: an expression becomes a small
//! tree of typographic shapes (signed sums, fractions, powers, calls, dotted
//! derivatives) in print order.
//!
//! Invariant: every decision about *what* is shown — term order, which
//! factors go below the fraction bar, where grouping parentheses are needed,
//! where a minus sign goes — is made here, once; the back ends (`latex.rs`,
//! `typst.rs`, `plain.rs`) only decide *how* each shape is spelled. Grouping
//! is explicit ([`Layout::Group`]) and inserted only where precedence
//! requires it.
//!
//! Print order, which may differ from the canonical (stored) order; only the
//! printed order changes, the stored expression never does. The terms of a sum
//! are ordered in these steps:
//!
//! 1. by descending degree in the function values of time (coordinates,
//!    higher derivatives first), then by descending total degree in the
//!    symbols;
//! 2. then by descending degree in the symbols, variables (first letter
//!    `r`–`z`) by closeness to `x` as MATLAB's `symvar` orders them, then
//!    `lambda` (the variable of characteristic polynomials), then parameters
//!    alphabetically; then positive before negative terms;
//! 3. the constant term comes last;
//! 4. a sum that would then start with a subtracted term while it has an
//!    added one starts with its first added term instead, as SymPy and
//!    MATLAB print it: `2 − α²`, `1 − x`, `y − x`, not `−α² + 2`. Exceptions,
//!    for sums of three or more terms: strictly descending powers of the
//!    leading generator keep their order (`−x² + x − 1`, a polynomial is read
//!    by degree), and so does a linear form in distinct variables
//!    (`−2x₁ + 2x₂ + x₃`, read by variable).
//!
//! Factors of a product are shown as number, symbols, function values,
//! functions, then parenthesised sums.

use std::cmp::{Ordering, Reverse};

use symlab_poly::Rational;

use crate::calculus::time;
use crate::expr::{Expr, FunctionKind, Node, Pair};
use crate::number::{Number, format_float};

/// A typographic shape.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Layout {
    /// A non-negative integer, as digits.
    Integer(String),
    /// A non-negative float, in Rust's round-trip form (`0.5`, `1e-7`).
    Float(String),
    /// A symbol, by its raw name.
    Symbol(String),
    /// An undefined function value; `show_argument` is false for functions of
    /// time, which print as `q`, `q̇`.
    Applied {
        name: String,
        derivative_order: u32,
        argument: Box<Layout>,
        show_argument: bool,
    },
    /// Terms with their signs (`true` = subtracted).
    Sum(Vec<(bool, Layout)>),
    /// Factors shown side by side.
    Product(Vec<Layout>),
    /// Numerator over denominator.
    Fraction(Box<Layout>, Box<Layout>),
    /// Base to an exponent.
    Power(Box<Layout>, Box<Layout>),
    /// Square root.
    Sqrt(Box<Layout>),
    /// The exponential `e^x`.
    Exp(Box<Layout>),
    /// A function call.
    Call(FunctionKind, Vec<Layout>),
    /// Absolute value bars.
    Abs(Box<Layout>),
    /// Parentheses required by precedence.
    Group(Box<Layout>),
    /// A leading minus sign.
    Negate(Box<Layout>),
}

impl Drop for Layout {
    /// Drops the children iteratively, so that dropping the layout of an expression nested
    /// 100 000 levels deep does not overflow the stack (the derived drop would recurse once
    /// per level; see `crate::stack`).
    fn drop(&mut self) {
        let mut pending = Vec::new();
        take_children(self, &mut pending);
        while let Some(mut child) = pending.pop() {
            take_children(&mut child, &mut pending);
            // `child` is dropped here without children, so its own drop does not recurse.
        }
    }
}

/// Moves the children of `layout` to `pending`, leaving empty leaves in their place.
fn take_children(layout: &mut Layout, pending: &mut Vec<Layout>) {
    let mut take = |slot: &mut Box<Layout>| {
        pending.push(std::mem::replace(
            &mut **slot,
            Layout::Integer(String::new()),
        ));
    };
    match layout {
        Layout::Integer(_) | Layout::Float(_) | Layout::Symbol(_) => {}
        Layout::Applied {
            argument: inner, ..
        }
        | Layout::Sqrt(inner)
        | Layout::Exp(inner)
        | Layout::Abs(inner)
        | Layout::Group(inner)
        | Layout::Negate(inner) => take(inner),
        Layout::Fraction(first, second) | Layout::Power(first, second) => {
            take(first);
            take(second);
        }
        Layout::Sum(terms) => {
            pending.extend(std::mem::take(terms).into_iter().map(|(_, term)| term))
        }
        Layout::Product(parts) | Layout::Call(_, parts) => pending.extend(std::mem::take(parts)),
    }
}

/// The layout of `value`.
pub(crate) fn layout(value: Expr) -> Layout {
    let (negative, magnitude) = signed_layout(value);
    if negative {
        Layout::Negate(Box::new(magnitude))
    } else {
        magnitude
    }
}

/// A value split into a sign and the layout of its magnitude.
fn signed_layout(value: Expr) -> (bool, Layout) {
    crate::stack::deep(|| signed_layout_level(value))
}

/// One level of [`signed_layout`].
fn signed_layout_level(value: Expr) -> (bool, Layout) {
    match value.node() {
        Node::Number(number) => (number.is_negative(), number_layout(&number.neg_abs())),
        Node::Mul(seq) => {
            let negative = seq.number.is_negative();
            let coefficient = seq.number.neg_abs();
            match product_layout(&coefficient, &seq.pairs) {
                // `-(x + y)`: a negated sum keeps its parentheses.
                sum @ Layout::Sum(_) => (negative, Layout::Group(Box::new(sum))),
                other => (negative, other),
            }
        }
        Node::Pow(base, exponent) => (
            false,
            product_layout(
                &Number::one(),
                &[Pair {
                    rest: *base,
                    coefficient: *exponent,
                }],
            ),
        ),
        Node::Add(seq) => (false, sum_layout(&seq.number, &seq.pairs)),
        Node::Symbol(symbol) => (false, Layout::Symbol(symbol.name().to_string())),
        Node::Applied(applied) => (
            false,
            Layout::Applied {
                name: applied.name.to_string(),
                derivative_order: applied.derivative_order,
                argument: Box::new(layout(applied.argument)),
                show_argument: applied.argument != time(),
            },
        ),
        Node::Function(FunctionKind::Abs, args) => (false, Layout::Abs(Box::new(layout(args[0])))),
        Node::Function(FunctionKind::Exp, args) => (false, Layout::Exp(Box::new(layout(args[0])))),
        Node::Function(kind, args) => (
            false,
            Layout::Call(*kind, args.iter().map(|&arg| layout(arg)).collect()),
        ),
    }
}

impl Number {
    /// The absolute value (used after the sign has been taken out).
    fn neg_abs(&self) -> Number {
        if self.is_negative() {
            self.neg()
        } else {
            self.clone()
        }
    }
}

/// A non-negative number: integer, float, or fraction.
fn number_layout(number: &Number) -> Layout {
    match number {
        Number::Exact(value) if value.is_integer() => Layout::Integer(value.to_string()),
        Number::Exact(value) => Layout::Fraction(
            Box::new(Layout::Integer(value.numer().to_string())),
            Box::new(Layout::Integer(value.denom().to_string())),
        ),
        Number::Float(value) => Layout::Float(format_float(value.value())),
    }
}

/// The rank of a factor in print order (see the module documentation).
fn factor_rank(base: Expr) -> u8 {
    match base.node() {
        Node::Number(_) => 0,
        Node::Symbol(_) => 1,
        Node::Applied(_) => 2,
        Node::Function(..) => 3,
        Node::Pow(..) | Node::Mul(_) => 4,
        Node::Add(_) => 5,
    }
}

/// A positive coefficient times the factors, with negative powers below a
/// fraction bar.
fn product_layout(coefficient: &Number, factors: &[Pair]) -> Layout {
    let mut ordered: Vec<Pair> = factors.to_vec();
    ordered.sort_by(|a, b| {
        factor_rank(a.rest)
            .cmp(&factor_rank(b.rest))
            .then(a.rest.cmp(&b.rest))
    });
    let mut numerator = Vec::new();
    let mut denominator = Vec::new();
    for pair in ordered {
        if crate::canonical::looks_negative(pair.coefficient) {
            let positive = crate::canonical::neg(pair.coefficient).unwrap_or(pair.coefficient);
            denominator.push(power_layout(pair.rest, positive));
        } else {
            numerator.push(power_layout(pair.rest, pair.coefficient));
        }
    }
    let (coefficient_numerator, coefficient_denominator) = match coefficient {
        Number::Exact(value) => (
            Rational::from_bigint(value.numer()),
            Rational::from_bigint(value.denom()),
        ),
        Number::Float(_) => (Rational::one(), Rational::one()),
    };
    let float_coefficient = matches!(coefficient, Number::Float(_));
    if float_coefficient {
        numerator.insert(0, number_layout(coefficient));
    }
    if denominator.is_empty() {
        if !coefficient_denominator.is_one() {
            numerator.insert(0, number_layout(coefficient));
        } else if !coefficient_numerator.is_one() {
            numerator.insert(0, Layout::Integer(coefficient_numerator.to_string()));
        }
        return product_of(numerator);
    }
    if !coefficient_numerator.is_one() {
        numerator.insert(0, Layout::Integer(coefficient_numerator.to_string()));
    }
    if !coefficient_denominator.is_one() {
        denominator.insert(0, Layout::Integer(coefficient_denominator.to_string()));
    }
    Layout::Fraction(
        Box::new(product_of(numerator)),
        Box::new(product_of(denominator)),
    )
}

fn product_of(mut factors: Vec<Layout>) -> Layout {
    match factors.len() {
        0 => Layout::Integer("1".into()),
        1 => factors.pop().unwrap_or_else(|| unreachable!()),
        _ => Layout::Product(
            factors
                .into_iter()
                .map(|factor| match factor {
                    Layout::Sum(_) | Layout::Negate(_) => Layout::Group(Box::new(factor)),
                    other => other,
                })
                .collect(),
        ),
    }
}

impl Layout {
    /// The function and arguments of `sin(x)^n`, `cos(x)^n`, `tan(x)^n`, `sinh(x)^n` or
    /// `cosh(x)^n` with a whole exponent n ≥ 2, which mathematics writes with the exponent on
    /// the name (cos²φ, and so
    /// the LaTeX and Typst forms); `None` for every other shape. The plain form keeps
    /// MATLAB's `cos(phi)^2`.
    pub(crate) fn as_power_of_trig_call(&self) -> Option<(FunctionKind, &[Layout], &Layout)> {
        let Layout::Power(base, exponent) = self else {
            return None;
        };
        match (&**base, &**exponent) {
            (
                Layout::Call(
                    kind @ (FunctionKind::Sin
                    | FunctionKind::Cos
                    | FunctionKind::Tan
                    | FunctionKind::Sinh
                    | FunctionKind::Cosh),
                    args,
                ),
                Layout::Integer(digits),
            ) if digits != "0" && digits != "1" => Some((*kind, args, exponent)),
            _ => None,
        }
    }
}

/// `base^exponent` for a positive-looking exponent.
fn power_layout(base: Expr, exponent: Expr) -> Layout {
    if exponent.is_one() {
        return layout(base);
    }
    if exponent.as_rational() == Rational::new(1, 2).as_ref() {
        return Layout::Sqrt(Box::new(layout(base)));
    }
    let base_layout = match layout(base) {
        atom @ (Layout::Integer(_)
        | Layout::Float(_)
        | Layout::Symbol(_)
        | Layout::Applied { .. }) => atom,
        call @ (Layout::Call(..) | Layout::Abs(_)) => call,
        other => Layout::Group(Box::new(other)),
    };
    Layout::Power(Box::new(base_layout), Box::new(layout(exponent)))
}

/// The generators whose degrees order the terms of a sum, with their rank.
#[derive(PartialEq, Eq, PartialOrd, Ord)]
enum GeneratorRank {
    Applied(Reverse<u32>, String),
    Symbol((u32, u32), String),
}

fn generator_rank(value: Expr) -> Option<GeneratorRank> {
    match value.node() {
        Node::Applied(applied) => Some(GeneratorRank::Applied(
            Reverse(applied.derivative_order),
            applied.name.to_string(),
        )),
        Node::Symbol(symbol) => Some(GeneratorRank::Symbol(
            closeness_to_x(symbol.name()),
            symbol.name().to_string(),
        )),
        _ => None,
    }
}

/// The rank of a symbol as a "main variable": names starting with one of
/// the letters `r`–`z` (the usual variables x, y, z, t, s, …) come first,
/// ordered by closeness of that letter to `x` as MATLAB's `symvar` does
/// (the later letter first on ties), then `lambda`, the variable of
/// characteristic polynomials (so `λ²/2 + 2αλ + 4`, not `2αλ + λ²/2 + 4`);
/// all other names (parameters such as a, b, ω) follow alphabetically.
fn closeness_to_x(name: &str) -> (u32, u32) {
    let Some(first) = name.chars().next() else {
        return (2, 0);
    };
    if name == "lambda" {
        return (0, u32::MAX);
    }
    if ('r'..='z').contains(&first) {
        let distance = (first as i64 - 'x' as i64).unsigned_abs() as u32;
        (0, distance * 2 + u32::from(first < 'x'))
    } else {
        (1, 0)
    }
}

fn collect_generators(value: Expr, found: &mut Vec<Expr>) {
    crate::stack::deep(|| collect_generators_level(value, found));
}

/// One level of [`collect_generators`].
fn collect_generators_level(value: Expr, found: &mut Vec<Expr>) {
    match value.node() {
        Node::Symbol(_) | Node::Applied(_) if !found.contains(&value) => found.push(value),
        Node::Mul(seq) | Node::Add(seq) => {
            for pair in seq.pairs.iter() {
                collect_generators(pair.rest, found);
            }
        }
        Node::Pow(base, _) => collect_generators(*base, found),
        _ => {}
    }
}

/// The degree of `value` in `generator`, counting only positive integer
/// powers (numerator degree).
fn numerator_degree(value: Expr, generator: Expr) -> i64 {
    crate::stack::deep(|| numerator_degree_level(value, generator))
}

/// One level of [`numerator_degree`].
fn numerator_degree_level(value: Expr, generator: Expr) -> i64 {
    if value == generator {
        return 1;
    }
    let power_degree = |base: Expr, exponent: Expr| match exponent.as_i64() {
        Some(power) if power > 0 => power.saturating_mul(numerator_degree(base, generator)),
        _ => 0,
    };
    match value.node() {
        Node::Mul(seq) => seq
            .pairs
            .iter()
            .map(|pair| power_degree(pair.rest, pair.coefficient))
            .fold(0i64, i64::saturating_add),
        Node::Pow(base, exponent) => power_degree(*base, *exponent),
        Node::Add(seq) => seq
            .pairs
            .iter()
            .map(|pair| numerator_degree(pair.rest, generator))
            .max()
            .unwrap_or(0),
        _ => 0,
    }
}

fn sum_layout(constant: &Number, terms: &[Pair]) -> Layout {
    let mut values: Vec<Expr> = terms
        .iter()
        .map(|pair| crate::canonical::mul(&[pair.coefficient, pair.rest]).unwrap_or(pair.rest))
        .collect();
    let mut generators = Vec::new();
    for &value in &values {
        collect_generators(value, &mut generators);
    }
    generators.sort_by_key(|&generator| generator_rank(generator));
    let (applied, symbols): (Vec<Expr>, Vec<Expr>) = generators
        .iter()
        .partition(|generator| matches!(generator.node(), Node::Applied(_)));
    // Print key, compared in this order: degrees in the function values of
    // time (lexicographic, descending); total degree in the symbols
    // (descending); degrees in the symbols (lexicographic, descending);
    // positive terms before negative ones. A leading minus is then avoided by
    // step 4 (`put_a_positive_term_first`).
    let key = |value: Expr| {
        let applied_degrees: Vec<i64> = applied
            .iter()
            .map(|&generator| numerator_degree(value, generator))
            .collect();
        let symbol_degrees: Vec<i64> = symbols
            .iter()
            .map(|&generator| numerator_degree(value, generator))
            .collect();
        let total: i64 = symbol_degrees.iter().copied().fold(0, i64::saturating_add);
        let negative = crate::canonical::looks_negative(value);
        (
            Reverse(applied_degrees),
            Reverse(total),
            Reverse(symbol_degrees),
            negative,
        )
    };
    values.sort_by(|&a, &b| match key(a).cmp(&key(b)) {
        Ordering::Equal => a.cmp(&b),
        other => other,
    });
    // Degrees in the leading generator, and whether the sum is a linear form in distinct
    // symbols (`−2x₁ + 2x₂ + x₃`), for the exceptions of step 4.
    let mut leading_degrees: Vec<i64> = match generators.first() {
        Some(&leading) => values
            .iter()
            .map(|&value| numerator_degree(value, leading))
            .collect(),
        None => vec![0; values.len()],
    };
    let symbol_monomials: Vec<Vec<i64>> = values
        .iter()
        .map(|&value| {
            generators
                .iter()
                .map(|&generator| numerator_degree(value, generator))
                .collect()
        })
        .collect();
    let linear_form = constant.is_zero()
        && symbol_monomials.iter().all(|degrees| {
            degrees.iter().copied().fold(0, i64::saturating_add) == 1
                && degrees.iter().all(|&degree| degree >= 0)
        })
        && symbol_monomials
            .iter()
            .enumerate()
            .all(|(index, degrees)| !symbol_monomials[..index].contains(degrees));
    let mut shown: Vec<(bool, Layout)> = values.into_iter().map(signed_layout).collect();
    if !constant.is_zero() {
        shown.push((constant.is_negative(), number_layout(&constant.neg_abs())));
        leading_degrees.push(0);
    }
    put_a_positive_term_first(&mut shown, &leading_degrees, linear_form);
    Layout::Sum(shown)
}

/// Step 4 of the print order: a sum that would start with a subtracted term starts with its
/// first added term instead (`1 − x`, `2 − α²`, `y − x`), unless it has three or more terms
/// and is written in strictly descending powers of its leading generator (`−x² + x − 1`, as
/// a polynomial is read by degree) or is a linear form in distinct variables
/// (`−2x₁ + 2x₂ + x₃`, read by variable). `leading_degrees[i]` is the degree of `shown[i]`
/// in the leading generator.
fn put_a_positive_term_first(
    shown: &mut [(bool, Layout)],
    leading_degrees: &[i64],
    linear_form: bool,
) {
    let starts_negative = shown.first().is_some_and(|&(negative, _)| negative);
    let Some(first_positive) = shown.iter().position(|&(negative, _)| !negative) else {
        return;
    };
    let descending_powers = leading_degrees.windows(2).all(|pair| pair[0] > pair[1]);
    let keeps_order = shown.len() >= 3 && (descending_powers || linear_form);
    if starts_negative && !keeps_order {
        shown[..=first_positive].rotate_right(1);
    }
}
