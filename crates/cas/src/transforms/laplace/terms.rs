//! Exponential polynomials: terms c·tᵏ·e^{at}·cos(bt) or sin(bt), the functions whose Laplace
//! transforms are rational, read off an expression.
//!
//! **Invariant:** a classified term multiplies back to the term it came from:
//! c · tᵏ · e^{at} · osc(bt) equals the input (with e^{a·t+c₀} split into e^{c₀}·e^{at}).

use crate::expr::{Expr, FunctionKind, View};
use crate::ops::exp;

/// The oscillating factor of a term.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Oscillation {
    /// No oscillation.
    None,
    /// cos(b·t).
    Cos(Expr),
    /// sin(b·t).
    Sin(Expr),
}

/// c·tᵏ·e^{at}·osc(bt).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ExponentialPolynomialTerm {
    /// c, free of t.
    pub(crate) coefficient: Expr,
    /// k.
    pub(crate) power: u32,
    /// a.
    pub(crate) rate: Expr,
    /// cos or sin of b·t.
    pub(crate) oscillation: Oscillation,
}

/// The terms of a sum (the whole expression if it is not a sum; a non-zero constant counts as
/// a term). Shared with `dsolve`, which reads forcing terms the same way.
pub(crate) fn terms_of(expression: Expr) -> Vec<Expr> {
    match expression.view() {
        View::Add { constant, terms } => {
            let mut all: Vec<Expr> = terms
                .iter()
                .map(|pair| pair.coefficient * pair.rest)
                .collect();
            let constant = Expr::number(constant.clone());
            if !constant.is_zero() {
                all.push(constant);
            }
            all
        }
        _ => vec![expression],
    }
}

/// The (base, exponent) factors of a product, with its numeric coefficient as a factor of
/// exponent 1; a power or any other expression is one factor.
pub(crate) fn factors_of(expression: Expr) -> Vec<(Expr, Expr)> {
    match expression.view() {
        View::Mul {
            coefficient,
            factors,
        } => {
            let mut all: Vec<(Expr, Expr)> = factors
                .iter()
                .map(|pair| (pair.rest, pair.coefficient))
                .collect();
            all.push((Expr::number(coefficient.clone()), Expr::from(1)));
            all
        }
        View::Pow { base, exponent } => vec![(base, exponent)],
        _ => vec![(expression, Expr::from(1))],
    }
}

/// Reads `term` as c·tᵏ·e^{at}·osc(bt); `None` if it has another shape in t. A cos or sin
/// argument must be b·t with no phase.
pub(crate) fn classify(term: Expr, t: Expr) -> Option<ExponentialPolynomialTerm> {
    let factors = factors_of(term);
    let mut coefficient = Expr::from(1);
    let mut power = 0u32;
    let mut rate = Expr::from(0);
    let mut oscillation = Oscillation::None;
    for (base, exponent) in factors {
        if !base.has(t) {
            coefficient = coefficient * base.pow(exponent);
            continue;
        }
        if exponent.has(t) {
            return None;
        }
        if base == t {
            power = exponent
                .as_i64()
                .and_then(|value| u32::try_from(value).ok())?;
            continue;
        }
        let View::Function { kind, args } = base.view() else {
            return None;
        };
        let argument = args[0].expand().ok()?;
        let slope = argument.coeff(t, 1).ok()?;
        let offset = (argument - slope * t).expand().ok()?;
        if slope.has(t) || offset.has(t) {
            return None;
        }
        match kind {
            FunctionKind::Exp => {
                let times = exponent.as_i64()?;
                rate = (rate + slope * Expr::from(times)).expand().ok()?;
                coefficient = coefficient * exp(offset * Expr::from(times));
            }
            FunctionKind::Cos | FunctionKind::Sin
                if oscillation == Oscillation::None && exponent.is_one() && offset.is_zero() =>
            {
                oscillation = if kind == FunctionKind::Cos {
                    Oscillation::Cos(slope)
                } else {
                    Oscillation::Sin(slope)
                };
            }
            _ => return None,
        }
    }
    Some(ExponentialPolynomialTerm {
        coefficient,
        power,
        rate,
        oscillation,
    })
}
