//! MATLAB's `rewrite` for the conversions the engine's expression model can hold: tangents
//! as sines over cosines, sines and cosines as tangents of the half angle, and hyperbolic
//! sines and cosines as exponentials.
//!
//! The other conversions a student meets are absent on purpose: exp ↔ sin/cos needs the
//! imaginary unit, which the engine does not have (its expressions are real).
//!
//! [`hyperbolic_as_exponentials`] is the rewrite to exponentials for the engine's own use:
//! the zero test, the checks' residuals, `laplace`, `fourier`, `ztrans`, the integrator and
//! the forcing term of `dsolve` see `sinh` and `cosh` only in that form, so every rule for
//! exponentials applies to them (decision record: `docs/decisions/hyperbolic-functions.md`).
//!
//! Invariant: the result equals the input wherever both are defined; it is checked with
//! `is_zero` before it is returned.

use std::collections::HashMap;

use thiserror::Error;

use crate::error::MathError;
use crate::expr::{Expr, FunctionKind, View};
use crate::ops::{cos, sin, tan};
use crate::simplify::{ZeroTest, is_zero};

/// The form `rewrite` converts to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RewriteTarget {
    /// `tan(u) → sin(u)/cos(u)` (MATLAB's `rewrite(f, 'sincos')`).
    SinCos,
    /// `sin(u) → 2 tan(u/2)/(1 + tan²(u/2))`, `cos(u) → (1 − tan²(u/2))/(1 + tan²(u/2))`
    /// (MATLAB's `rewrite(f, 'tan')`).
    Tan,
    /// `sinh(u) → (eᵘ − e⁻ᵘ)/2`, `cosh(u) → (eᵘ + e⁻ᵘ)/2` (MATLAB's `rewrite(f, 'exp')`).
    Exp,
}

/// Why `rewrite` failed.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum RewriteError {
    /// Building the rewritten expression failed.
    #[error("rewrite: {0}")]
    Math(#[from] MathError),
    /// The rewritten expression did not check out equal to the input (an engine bug, reported).
    #[error("rewrite: the rewritten form of `{expression}` is not equal to it")]
    CheckFailed {
        /// The expression, in input form.
        expression: String,
    },
}

/// `f` with its trigonometric functions rewritten in the `target` form (MATLAB's
/// `rewrite(f, target)`).
///
/// ```
/// use symlab_cas::{cos, rewrite, sin, sym, tan, RewriteTarget};
/// let x = sym("x");
/// assert_eq!(rewrite(tan(x), RewriteTarget::SinCos).unwrap(), sin(x) / cos(x));
/// let half = tan(x / 2);
/// assert_eq!(rewrite(sin(x), RewriteTarget::Tan).unwrap(), 2 * half / (1 + half.pow(2)));
/// ```
pub fn rewrite(f: Expr, target: RewriteTarget) -> Result<Expr, RewriteError> {
    let rewritten = rewrite_node(f, target, &mut HashMap::new())?;
    if rewritten != f {
        match is_zero(f - rewritten) {
            ZeroTest::Proved(true) | ZeroTest::NumericallyZero { .. } => {}
            _ => {
                return Err(RewriteError::CheckFailed {
                    expression: f.to_input(),
                });
            }
        }
    }
    Ok(rewritten)
}

/// `f` rewritten part by part; `memo` holds the parts already rewritten, so that a shared
/// part is rewritten once.
fn rewrite_node(
    f: Expr,
    target: RewriteTarget,
    memo: &mut HashMap<Expr, Expr>,
) -> Result<Expr, MathError> {
    if let Some(&known) = memo.get(&f) {
        return Ok(known);
    }
    let rewritten = rewrite_own_node(f, target, memo)?;
    memo.insert(f, rewritten);
    Ok(rewritten)
}

/// `f` with its children rewritten, then `f`'s own function if the target converts it.
fn rewrite_own_node(
    f: Expr,
    target: RewriteTarget,
    memo: &mut HashMap<Expr, Expr>,
) -> Result<Expr, MathError> {
    let inner = crate::stack::deep(|| f.map_children(|child| rewrite_node(child, target, memo)))?;
    let View::Function { kind, args } = inner.view() else {
        return Ok(inner);
    };
    let [argument] = args else {
        return Ok(inner);
    };
    let argument = *argument;
    Ok(match (target, kind) {
        (RewriteTarget::SinCos, FunctionKind::Tan) => sin(argument).try_div(cos(argument))?,
        (RewriteTarget::Tan, FunctionKind::Sin | FunctionKind::Cos) => {
            let half = tan(argument.try_div(Expr::integer(2))?.expand()?);
            let square = half.try_pow(Expr::integer(2))?;
            let denominator = Expr::one().try_add(square)?;
            let numerator = if kind == FunctionKind::Sin {
                Expr::integer(2).try_mul(half)?
            } else {
                Expr::one().try_sub(square)?
            };
            numerator.try_div(denominator)?
        }
        (RewriteTarget::Exp, FunctionKind::Sinh | FunctionKind::Cosh) => {
            let up = crate::canonical::function(FunctionKind::Exp, &[argument])?;
            let negative = crate::canonical::neg(argument)?;
            let down = crate::canonical::function(FunctionKind::Exp, &[negative])?;
            let sum = if kind == FunctionKind::Sinh {
                up.try_sub(down)?
            } else {
                up.try_add(down)?
            };
            sum.try_div(Expr::integer(2))?
        }
        _ => inner,
    })
}

/// `value` with every `sinh(u)` written `(eᵘ − e⁻ᵘ)/2` and every `cosh(u)` written
/// `(eᵘ + e⁻ᵘ)/2`, inside every part; `value` itself when it has neither.
pub(crate) fn hyperbolic_as_exponentials(value: Expr) -> Result<Expr, MathError> {
    if !has_hyperbolic(value) {
        return Ok(value);
    }
    rewrite_node(value, RewriteTarget::Exp, &mut HashMap::new())
}

/// True if `sinh` or `cosh` occurs in `value`.
fn has_hyperbolic(value: Expr) -> bool {
    value.contains_function_kind(FunctionKind::Sinh)
        || value.contains_function_kind(FunctionKind::Cosh)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assume::sym;
    use crate::ops::{cosh, exp, sinh};

    #[test]
    fn rewrites_reach_inside_other_expressions() {
        let x = sym("x");
        assert_eq!(
            rewrite(exp(tan(x)) + tan(2 * x), RewriteTarget::SinCos).unwrap(),
            exp(sin(x) / cos(x)) + sin(2 * x) / cos(2 * x)
        );
        let half = tan(x / 2);
        assert_eq!(
            rewrite(cos(x), RewriteTarget::Tan).unwrap(),
            (1 - half.pow(2)) / (1 + half.pow(2))
        );
        assert_eq!(rewrite(x.pow(2), RewriteTarget::Tan).unwrap(), x.pow(2));
    }

    #[test]
    fn hyperbolic_functions_rewrite_to_exponentials() {
        // By the definitions sinh u = (eᵘ − e⁻ᵘ)/2 and cosh u = (eᵘ + e⁻ᵘ)/2.
        let x = sym("x");
        assert_eq!(
            rewrite(sinh(2 * x), RewriteTarget::Exp).unwrap(),
            (exp(2 * x) - exp(-2 * x)) / 2
        );
        assert_eq!(
            rewrite(x * cosh(x), RewriteTarget::Exp).unwrap(),
            x * (exp(x) + exp(-x)) / 2
        );
        assert_eq!(rewrite(sin(x), RewriteTarget::Exp).unwrap(), sin(x));
    }
}
