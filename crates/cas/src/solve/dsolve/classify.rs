//! Reading an equation as L(y) = g(t): the constant coefficients of L, and the right-hand side
//! g sorted into groups tᵏ·e^{at}·cos/sin(bt) that share (a, b).
//!
//! **Invariant:** `LinearOperator::forcing` is free of the unknown function, and every
//! coefficient is free of t and of the unknown; anything else is reported as an error naming the
//! term.

use crate::equation::Equation;
use crate::expr::{Expr, FunctionKind, View};
use crate::laplace::terms::terms_of;

use super::{DsolveError, derivative_of_unknown};

/// The highest derivative order looked for.
pub(crate) const MAX_ORDER: u32 = 64;

/// L = Σ aₖ dᵏ/dtᵏ and the forcing g of L(y) = g.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct LinearOperator {
    /// aₖ for k = 0..=order.
    pub(crate) coefficients: Vec<Expr>,
    /// g(t).
    pub(crate) forcing: Expr,
}

impl LinearOperator {
    /// The order n (the highest k with aₖ ≠ 0).
    pub(crate) fn order(&self) -> u32 {
        (self.coefficients.len() - 1) as u32
    }

    /// Σ aₖ λᵏ.
    pub(crate) fn characteristic_polynomial(&self, lambda: Expr) -> Result<Expr, DsolveError> {
        let terms: Vec<Expr> = self
            .coefficients
            .iter()
            .enumerate()
            .map(|(power, coefficient)| *coefficient * lambda.pow(power as i32))
            .collect();
        Ok(crate::ops::try_sum(&terms)?)
    }

    /// L applied to `function` of `t`.
    pub(crate) fn apply(&self, function: Expr, t: Expr) -> Result<Expr, DsolveError> {
        let mut derivative = function;
        let mut terms = Vec::with_capacity(self.coefficients.len());
        for (order, coefficient) in self.coefficients.iter().enumerate() {
            if order > 0 {
                derivative = crate::calculus::diff(derivative, t)?;
            }
            terms.push(*coefficient * derivative);
        }
        Ok(crate::ops::try_sum(&terms)?)
    }
}

/// Reads `equation` as L(y) = g for y = `name`(t).
pub(crate) fn linear_operator(
    equation: &Equation,
    name: &str,
    t: Expr,
) -> Result<LinearOperator, DsolveError> {
    read_operator(equation, name, t, false)
}

/// Reads `equation` as L(y) = g; with `allow_variable`, the coefficients may depend on t
/// (still not on the unknown).
pub(crate) fn read_operator(
    equation: &Equation,
    name: &str,
    t: Expr,
    allow_variable: bool,
) -> Result<LinearOperator, DsolveError> {
    let function_text = format!("{name}({})", t.to_input());
    // A forcing term in sinh or cosh is read as the exponentials it is.
    let difference =
        crate::rewrite::hyperbolic_as_exponentials(equation.difference()?)?.expand()?;
    let kernels: Vec<Expr> = (0..=MAX_ORDER)
        .map(|order| derivative_of_unknown(name, order, t))
        .collect();
    let order = kernels
        .iter()
        .rposition(|kernel| difference.has(*kernel))
        .ok_or_else(|| DsolveError::NoUnknown {
            function: function_text.clone(),
        })?;
    let mut coefficients = Vec::with_capacity(order + 1);
    for kernel in &kernels[..=order] {
        if difference.degree(*kernel)?.is_some_and(|degree| degree > 1)
            || difference.degree(*kernel)?.is_none()
        {
            return Err(DsolveError::Nonlinear {
                function: function_text,
                term: first_term_with(difference, *kernel).to_input(),
            });
        }
        let coefficient = difference.coeff(*kernel, 1)?;
        if let Some(other) = kernels.iter().find(|other| coefficient.has(**other)) {
            return Err(DsolveError::Nonlinear {
                function: function_text,
                term: (*kernel * *other).to_input(),
            });
        }
        if !allow_variable && coefficient.has(t) {
            return Err(DsolveError::VariableCoefficient {
                derivative: kernel.to_plain(),
                coefficient: coefficient.to_input(),
                variable: t.to_input(),
            });
        }
        coefficients.push(coefficient);
    }
    let zeros: Vec<(Expr, Expr)> = kernels[..=order]
        .iter()
        .map(|kernel| (*kernel, Expr::from(0)))
        .collect();
    let remainder = difference.subs_many(&zeros)?.expand()?;
    if let Some(kernel) = kernels.iter().find(|kernel| remainder.has(**kernel)) {
        return Err(DsolveError::Nonlinear {
            function: function_text,
            term: first_term_with(remainder, *kernel).to_input(),
        });
    }
    Ok(LinearOperator {
        coefficients,
        forcing: (-remainder).expand()?,
    })
}

fn first_term_with(expression: Expr, part: Expr) -> Expr {
    terms_of(expression)
        .into_iter()
        .find(|term| term.has(part))
        .unwrap_or(expression)
}

/// Terms tᵏ e^{at} cos/sin(bt) with the same (a, b), and the largest k among them.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ForcingGroup {
    /// a.
    pub(crate) exponential_rate: Expr,
    /// b (0 for no oscillation).
    pub(crate) frequency: Expr,
    /// The largest k.
    pub(crate) max_power: u32,
}

/// Sorts the terms of the forcing into groups.
pub(crate) fn forcing_groups(forcing: Expr, t: Expr) -> Result<Vec<ForcingGroup>, DsolveError> {
    let mut groups: Vec<ForcingGroup> = Vec::new();
    if forcing.is_zero() {
        return Ok(groups);
    }
    for term in terms_of(forcing.expand()?) {
        let (power, rate, frequency) = classify_term(term, t)?;
        let same = |group: &ForcingGroup| -> Result<bool, DsolveError> {
            Ok((group.exponential_rate - rate).expand()?.is_zero()
                && (group.frequency - frequency).expand()?.is_zero())
        };
        let mut found = false;
        for group in &mut groups {
            if same(group)? {
                group.max_power = group.max_power.max(power);
                found = true;
                break;
            }
        }
        if !found {
            groups.push(ForcingGroup {
                exponential_rate: rate,
                frequency,
                max_power: power,
            });
        }
    }
    Ok(groups)
}

/// (k, a, b) of one term c·tᵏ·e^{at}·cos/sin(bt).
fn classify_term(term: Expr, t: Expr) -> Result<(u32, Expr, Expr), DsolveError> {
    let unsupported = || DsolveError::UnsupportedForcing {
        term: term.to_input(),
    };
    let factors: Vec<(Expr, Expr)> = match term.view() {
        View::Mul { factors, .. } => factors
            .iter()
            .map(|pair| (pair.rest, pair.coefficient))
            .collect(),
        View::Pow { base, exponent } => vec![(base, exponent)],
        _ => vec![(term, Expr::from(1))],
    };
    let mut power = 0u32;
    let mut rate = Expr::from(0);
    let mut frequency: Option<Expr> = None;
    for (base, exponent) in factors {
        if !base.has(t) {
            continue;
        }
        if base == t {
            power = exponent
                .as_i64()
                .and_then(|value| u32::try_from(value).ok())
                .ok_or_else(unsupported)?;
            continue;
        }
        let View::Function { kind, args } = base.view() else {
            return Err(unsupported());
        };
        let argument = args[0];
        let slope = argument.expand()?.coeff(t, 1)?;
        let offset = (argument - slope * t).expand()?;
        if slope.has(t) || offset.has(t) {
            return Err(unsupported());
        }
        match kind {
            FunctionKind::Exp => {
                let times = exponent.as_i64().ok_or_else(unsupported)?;
                rate = (rate + slope * Expr::from(times)).expand()?;
            }
            FunctionKind::Sin | FunctionKind::Cos if frequency.is_none() && exponent.is_one() => {
                frequency = Some(slope)
            }
            _ => return Err(unsupported()),
        }
    }
    Ok((power, rate, frequency.unwrap_or_else(|| Expr::from(0))))
}
