//! The expression route of the trig normal form: steps 1–3 of the [module
//! documentation](super) as rewrites of the expression graph, with [`Expr::expand`] as step 2.
//! It holds everything the engine's expressions hold, and serves what the polynomial route
//! ([`super::polynomial`]) cannot represent.
//!
//! Invariant: every rewrite is an identity (the addition theorems and the Pythagorean
//! reduction of [`super::pythagorean_reduction`]), so the value never changes; where both
//! routes apply they give the same handle (a tested claim).

use std::collections::HashMap;

use crate::angle_addition::{self, ExpressionArithmetic, SineAndCosine};
use crate::error::MathError;
use crate::expr::{Expr, FunctionKind, View};
use crate::ops::{cos, sin, try_function, try_sum};

use super::{
    MAX_ANGLE_MULTIPLE, exceeds_reduction_bound, pythagorean_reduction, reduction_too_large,
};

/// The normal form by rewriting the expression graph: split the angles (step 1), expand
/// (step 2), reduce sine powers (step 3) and expand again.
pub(crate) fn trig_normal_form_by_rewriting(value: Expr) -> Result<Expr, MathError> {
    let split = TrigRewriter::new(Rewrite::SplitAngles).rewrite(value)?;
    let expanded = split.expand()?;
    let reduced = TrigRewriter::new(Rewrite::ReduceSinePowers).rewrite(expanded)?;
    reduced.expand()
}

/// The rewrite a [`TrigRewriter`] applies at each node.
#[derive(Clone, Copy)]
enum Rewrite {
    /// Step 1: addition theorems on the angles of sin and cos.
    SplitAngles,
    /// Step 3: sine powers reduced by [`pythagorean_reduction`], sine kept at most linear.
    ReduceSinePowers,
}

/// A bottom-up rebuild of an expression with one rewrite, memoised per node.
struct TrigRewriter {
    rewrite: Rewrite,
    memo: HashMap<Expr, Expr>,
}

impl TrigRewriter {
    fn new(rewrite: Rewrite) -> TrigRewriter {
        TrigRewriter {
            rewrite,
            memo: HashMap::new(),
        }
    }

    fn rewrite(&mut self, value: Expr) -> Result<Expr, MathError> {
        if let Some(&known) = self.memo.get(&value) {
            return Ok(known);
        }
        let result = match value.view() {
            View::Number(_) | View::Symbol(_) | View::Applied { .. } => value,
            View::Add { constant, terms } => {
                let mut parts = vec![Expr::number(constant.clone())];
                for term in terms {
                    parts.push(self.rewrite(term.rest)?.try_mul(term.coefficient)?);
                }
                try_sum(&parts)?
            }
            View::Mul {
                coefficient,
                factors,
            } => {
                let mut product = Expr::number(coefficient.clone());
                for factor in factors {
                    product = product.try_mul(self.power(factor.rest, factor.coefficient)?)?;
                }
                product
            }
            View::Pow { base, exponent } => self.power(base, exponent)?,
            View::Function { kind, args } => {
                let args = args
                    .iter()
                    .map(|&argument| self.rewrite(argument))
                    .collect::<Result<Vec<_>, _>>()?;
                match (self.rewrite, kind) {
                    (Rewrite::SplitAngles, FunctionKind::Sin) => split_sine_and_cosine(args[0])?.0,
                    (Rewrite::SplitAngles, FunctionKind::Cos) => split_sine_and_cosine(args[0])?.1,
                    _ => rebuild_function(kind, &args, value)?,
                }
            }
        };
        self.memo.insert(value, result);
        Ok(result)
    }

    /// `base^exponent` with both parts rewritten, and step 3 applied to sine powers.
    fn power(&mut self, base: Expr, exponent: Expr) -> Result<Expr, MathError> {
        let base = self.rewrite(base)?;
        let exponent = self.rewrite(exponent)?;
        if let (Rewrite::ReduceSinePowers, Some(power)) = (self.rewrite, exponent.as_i64())
            && power >= 2
            && let View::Function {
                kind: FunctionKind::Sin,
                args,
            } = base.view()
        {
            let power = u64::try_from(power).unwrap_or(u64::MAX);
            if exceeds_reduction_bound(power) {
                return Err(reduction_too_large(power));
            }
            let power = u32::try_from(power).map_err(|_| reduction_too_large(power))?;
            let (remainder, terms) = pythagorean_reduction(power);
            let cosine = cos(args[0]);
            let mut parts = Vec::new();
            for (cosine_power, factor) in terms {
                let cosine_power = cosine.try_pow(Expr::integer(i64::from(cosine_power)))?;
                parts.push(cosine_power.try_mul(Expr::rational(factor))?);
            }
            return base
                .try_pow(Expr::integer(i64::from(remainder)))?
                .try_mul(try_sum(&parts)?);
        }
        base.try_pow(exponent)
    }
}

/// A known function rebuilt on new arguments (the original if the arity does not fit, which
/// cannot happen for arguments taken from a canonical node).
fn rebuild_function(kind: FunctionKind, args: &[Expr], original: Expr) -> Result<Expr, MathError> {
    try_function(kind, args).unwrap_or(Ok(original))
}

/// Step 1 for `sin(angle)` and `cos(angle)` together: the angle read as a sum of parts with
/// integer multiples ([`angle_parts`]) and put together by the addition theorems
/// (`angle_addition.rs`).
fn split_sine_and_cosine(angle: Expr) -> Result<(Expr, Expr), MathError> {
    let mut parts = Vec::new();
    for (part, multiple) in angle_parts(angle)? {
        parts.push((angle_addition::of_expression(part)?, multiple));
    }
    let mut arithmetic = ExpressionArithmetic { expanded: false };
    match angle_addition::of_combination(&mut arithmetic, parts)? {
        Some(SineAndCosine { sine, cosine }) => Ok((sine, cosine)),
        None => Ok((sin(angle), cos(angle))),
    }
}

/// The parts of an angle for step 1, each with its integer multiple: the constant and the
/// terms of a sum, and for a term (or the whole angle) `n·u` with `2 ≤ |n| ≤`
/// [`MAX_ANGLE_MULTIPLE`] the part `u` with the multiple `n`; any other angle is one part.
fn angle_parts(angle: Expr) -> Result<Vec<(Expr, i64)>, MathError> {
    let with_multiple = |term: Expr| -> Result<(Expr, i64), MathError> {
        if let View::Mul {
            coefficient,
            factors,
        } = term.view()
            && !factors.is_empty()
            && let Some(multiple) = Expr::number(coefficient.clone()).as_i64()
            && (2..=MAX_ANGLE_MULTIPLE.unsigned_abs()).contains(&multiple.unsigned_abs())
        {
            return Ok((term.try_div(Expr::integer(multiple))?, multiple));
        }
        Ok((term, 1))
    };
    match angle.view() {
        View::Add { constant, terms } => {
            let mut parts = Vec::with_capacity(terms.len() + 1);
            if !constant.is_zero() {
                parts.push((Expr::number(constant.clone()), 1));
            }
            for term in terms {
                parts.push(with_multiple(term.rest.try_mul(term.coefficient)?)?);
            }
            Ok(parts)
        }
        _ => Ok(vec![with_multiple(angle)?]),
    }
}
