//! The unilateral z-transform `F(z) = Σ_{n≥0} f(n)·z⁻ⁿ` both ways (MATLAB's `ztrans` and
//! `iztrans`) for the sequences a course uses: polynomials in n times geometric sequences
//! `aⁿ` (or `e^(cn)`), times at most one `sin(ωn)` or `cos(ωn)`.
//!
//! `ztrans` works by rules: the table entries 1 → z/(z − 1), sin(ωn), cos(ωn); n·f(n) →
//! −z·F'(z); aⁿ·f(n) → F(z/a). `iztrans` reads the partial fractions of F(z)/z off the
//! inverse Laplace transform of the same rational function (the pole structure is the same):
//! tᵏ·e^(pt) ↔ k!/(s − p)^(k+1) corresponds to z·k!/(z − p)^(k+1) ↔ n(n − 1)…(n − k + 1)·p^(n − k),
//! and e^(αt)·cos(βt), e^(αt)·sin(βt) to rⁿ·cos(θn), rⁿ·sin(θn) with α + iβ = r·e^(iθ).
//!
//! Invariant: every result is checked before it is returned: the expansion of F(z) in powers
//! of 1/z (`series.rs`) must have the coefficients f(0), …, f(7), exactly (`is_zero`).
//! A sequence or image outside these classes is a [`ZTransformError`].

use thiserror::Error;

use crate::calculus::diff;
use crate::expr::{Expr, FunctionKind, View};
use crate::laplace::terms::factors_of;
use crate::ops::{atan, atan2, cos, exp, sin, sqrt};
use crate::series::{Expander, ExpansionPoint};
use crate::sign::{SignOutcome, sign_of};
use crate::simplify::{ZeroTest, is_zero, simplify};

/// How many leading terms the check compares.
const CHECKED_TERMS: i64 = 8;

/// Why a z-transform was declined.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum ZTransformError {
    /// A term is outside the supported classes.
    #[error("{operation}: the term `{term}` is outside what is supported ({reason})")]
    Unsupported {
        /// `ztrans` or `iztrans`.
        operation: &'static str,
        /// The term, in input form.
        term: String,
        /// What is supported instead.
        reason: String,
    },
    /// The result failed its check (an engine bug, reported, not returned).
    #[error("{operation}: the result for `{expression}` failed its check: {reason}")]
    CheckFailed {
        /// `ztrans` or `iztrans`.
        operation: &'static str,
        /// The input, in input form.
        expression: String,
        /// What disagreed.
        reason: String,
    },
    /// An underlying operation failed.
    #[error("{operation}: {message}")]
    Failed {
        /// `ztrans` or `iztrans`.
        operation: &'static str,
        /// The underlying error.
        message: String,
    },
}

fn failed(operation: &'static str) -> impl Fn(String) -> ZTransformError {
    move |message| ZTransformError::Failed { operation, message }
}

/// The z-transform of the sequence `f(n)` as a function of `z` (MATLAB's `ztrans(f, n, z)`).
///
/// ```
/// use symlab_cas::{rat, sym, ztrans};
/// let [n, z] = [sym("n"), sym("z")];
/// assert_eq!(ztrans(n, n, z).unwrap(), z / (z - 1).pow(2));
/// assert_eq!(ztrans(rat(1, 2).pow(n), n, z).unwrap(), 2 * z / (2 * z - 1));
/// ```
pub fn ztrans(f: Expr, n: Expr, z: Expr) -> Result<Expr, ZTransformError> {
    let operation = "ztrans";
    // sinh and cosh are transformed as the exponentials they are.
    let expanded = crate::rewrite::hyperbolic_as_exponentials(f)
        .and_then(Expr::expand)
        .map_err(|error| failed(operation)(error.to_string()))?;
    let terms: Vec<Expr> = match expanded.view() {
        View::Add { constant, terms } => std::iter::once(Expr::number(constant.clone()))
            .chain(terms.iter().map(|term| term.rest * term.coefficient))
            .filter(|term| !term.is_zero())
            .collect(),
        _ => vec![expanded],
    };
    let mut images = Vec::with_capacity(terms.len());
    for term in terms {
        images.push(transform_term(term, n, z)?);
    }
    let image =
        crate::ops::try_sum(&images).map_err(|error| failed(operation)(error.to_string()))?;
    let image = simplify(image).unwrap_or(image);
    check(operation, f, f, n, image, z)?;
    Ok(image)
}

/// The sequence `f(n)` whose z-transform is `image(z)` (MATLAB's `iztrans(F, z, n)`), for
/// rational images with no pole at z = 0 (a pole there would be a Kronecker delta, which the
/// engine does not represent).
///
/// ```
/// use symlab_cas::{iztrans, rat, sym};
/// let [n, z] = [sym("n"), sym("z")];
/// assert_eq!(iztrans(z / (z - 2), z, n).unwrap(), Expr::from(2).pow(n));
/// # use symlab_cas::Expr;
/// assert_eq!(iztrans(z / (z - 1).pow(2), z, n).unwrap(), n);
/// ```
pub fn iztrans(image: Expr, z: Expr, n: Expr) -> Result<Expr, ZTransformError> {
    let operation = "iztrans";
    let fail = failed(operation);
    let t = crate::assume::sym("t_iztrans").assume(crate::assume::positive());
    let divided = image.try_div(z).map_err(|error| fail(error.to_string()))?;
    let time_function =
        // The terms c·tᵏ·e^{at} are read one by one, so the form as computed is wanted.
        crate::laplace::ilaplace_as_computed(divided, z, t)
            .map_err(|error| fail(error.to_string()))?;
    let expanded = time_function
        .expand()
        .map_err(|error| fail(error.to_string()))?;
    let terms: Vec<Expr> = match expanded.view() {
        View::Add { constant, terms } => std::iter::once(Expr::number(constant.clone()))
            .chain(terms.iter().map(|term| term.rest * term.coefficient))
            .filter(|term| !term.is_zero())
            .collect(),
        _ => vec![expanded],
    };
    let mut sequence = Vec::with_capacity(terms.len());
    for term in terms {
        sequence.push(sequence_of_term(term, t, n)?);
    }
    let f = crate::ops::try_sum(&sequence).map_err(|error| fail(error.to_string()))?;
    let f = simplify(f).unwrap_or(f);
    check(operation, image, f, n, image, z)?;
    Ok(f)
}

/// One term `c·nᵏ·rⁿ·[sin|cos](ωn)` of a sequence, transformed.
fn transform_term(term: Expr, n: Expr, z: Expr) -> Result<Expr, ZTransformError> {
    let operation = "ztrans";
    let fail = failed(operation);
    let unsupported = |reason: &str| ZTransformError::Unsupported {
        operation,
        term: term.to_input(),
        reason: reason.to_string(),
    };
    let factors: Vec<Expr> = factors_of(term)
        .into_iter()
        .map(|(base, exponent)| base.pow(exponent))
        .collect();
    let mut power_of_n = 0_i64;
    let mut ratio = Expr::one();
    let mut constant = Expr::one();
    let mut oscillation: Option<(FunctionKind, Expr)> = None;
    let linear_in_n = |exponent: Expr| -> Option<(Expr, Expr)> {
        let degree = exponent.degree(n).ok()??;
        if degree > 1 {
            return None;
        }
        let slope = exponent.coeff(n, 1).ok()?;
        let offset = exponent.coeff(n, 0).ok()?;
        Some((slope, offset))
    };
    for factor in factors {
        if !factor.has(n) {
            constant = constant * factor;
            continue;
        }
        match factor.view() {
            View::Symbol(_) if factor == n => power_of_n += 1,
            View::Pow { base, exponent } if base == n => match exponent.as_i64() {
                Some(k) if k > 0 => power_of_n += k,
                _ => return Err(unsupported("powers of n must be positive integers")),
            },
            View::Pow { base, exponent } if !base.has(n) => {
                let (slope, offset) = linear_in_n(exponent)
                    .ok_or_else(|| unsupported("exponents must be linear in n"))?;
                constant = constant * base.pow(offset);
                ratio = ratio * base.pow(slope);
            }
            View::Function {
                kind: FunctionKind::Exp,
                args,
            } => {
                let (slope, offset) = linear_in_n(args[0])
                    .ok_or_else(|| unsupported("exponents must be linear in n"))?;
                constant = constant * exp(offset);
                ratio = ratio * exp(slope);
            }
            View::Function {
                kind: kind @ (FunctionKind::Sin | FunctionKind::Cos),
                args,
            } if oscillation.is_none() => {
                let (slope, offset) =
                    linear_in_n(args[0]).ok_or_else(|| unsupported("the angle must be ω·n"))?;
                if !offset.is_zero() {
                    return Err(unsupported("the angle must be ω·n without a phase"));
                }
                oscillation = Some((kind, slope));
            }
            _ => {
                return Err(unsupported(
                    "products of powers of n, geometric sequences a^n and one sin(ωn) or cos(ωn)",
                ));
            }
        }
    }
    let mut image = match oscillation {
        None => z / (z - 1),
        Some((kind, omega)) => {
            let denominator = z.pow(2) - 2 * z * cos(omega) + 1;
            if kind == FunctionKind::Sin {
                z * sin(omega) / denominator
            } else {
                z * (z - cos(omega)) / denominator
            }
        }
    };
    for _ in 0..power_of_n {
        image = -z * diff(image, z).map_err(|error| fail(error.to_string()))?;
    }
    if !ratio.is_one() {
        image = image
            .subs(z, z / ratio)
            .map_err(|error| fail(error.to_string()))?;
    }
    Ok(constant * image)
}

/// One term `c·tᵏ·e^(pt)·[cos|sin](βt)` of the inverse Laplace transform of F(z)/z, mapped to
/// its sequence.
fn sequence_of_term(term: Expr, t: Expr, n: Expr) -> Result<Expr, ZTransformError> {
    let operation = "iztrans";
    let unsupported = |reason: &str| ZTransformError::Unsupported {
        operation,
        term: term.to_input(),
        reason: reason.to_string(),
    };
    let factors: Vec<Expr> = factors_of(term)
        .into_iter()
        .map(|(base, exponent)| base.pow(exponent))
        .collect();
    let mut power_of_t = 0_i64;
    let mut rate = Expr::zero();
    let mut constant = Expr::one();
    let mut oscillation: Option<(FunctionKind, Expr)> = None;
    for factor in factors {
        if !factor.has(t) {
            constant = constant * factor;
            continue;
        }
        match factor.view() {
            View::Symbol(_) if factor == t => power_of_t += 1,
            View::Pow { base, exponent } if base == t => match exponent.as_i64() {
                Some(k) if k > 0 => power_of_t += k,
                _ => return Err(unsupported("the image is not a proper rational function")),
            },
            View::Function {
                kind: FunctionKind::Exp,
                args,
            } => {
                let slope = args[0]
                    .coeff(t, 1)
                    .map_err(|e| failed(operation)(e.to_string()))?;
                if args[0].degree(t).ok().flatten() != Some(1)
                    || !args[0].coeff(t, 0).is_ok_and(|c| c.is_zero())
                {
                    return Err(unsupported("the image is not a rational function"));
                }
                rate = rate + slope;
            }
            View::Function {
                kind: kind @ (FunctionKind::Sin | FunctionKind::Cos),
                args,
            } if oscillation.is_none() => {
                let slope = args[0]
                    .coeff(t, 1)
                    .map_err(|e| failed(operation)(e.to_string()))?;
                oscillation = Some((kind, slope));
            }
            View::Function {
                kind: FunctionKind::Dirac,
                ..
            } => {
                return Err(unsupported(
                    "a pole at z = 0 gives a Kronecker delta, which the engine does not represent",
                ));
            }
            _ => return Err(unsupported("the image is not a rational function of z")),
        }
    }
    match oscillation {
        None => {
            if rate.is_zero() {
                return Err(unsupported(
                    "a pole at z = 0 gives a Kronecker delta, which the engine does not represent",
                ));
            }
            // tᵏ e^(pt) ↔ n(n − 1)…(n − k + 1)·p^(n − k), with p the pole e^… stands for.
            let pole = rate;
            let mut falling = Expr::one();
            for j in 0..power_of_t {
                falling = falling * (n - Expr::integer(j));
            }
            // p^(n − k) written as p^n·p^(−k), so equal sequences get equal forms.
            Ok(constant * falling * pole.pow(-power_of_t as i32) * pole.pow(n))
        }
        Some((kind, beta)) => {
            if power_of_t > 0 {
                return Err(unsupported("repeated complex poles are not supported"));
            }
            let radius = sqrt(rate.pow(2) + beta.pow(2));
            // θ = arg(α + iβ), through atan so that the exact values at multiples of π apply.
            let angle = match (sign_of(rate), sign_of(beta)) {
                (_, SignOutcome::Zero) => {
                    return Err(unsupported("a real pole given as an oscillation"));
                }
                (SignOutcome::Zero, SignOutcome::Positive) => crate::constant::pi() / 2,
                (SignOutcome::Zero, SignOutcome::Negative) => -crate::constant::pi() / 2,
                _ if rate.is_zero() => {
                    return Err(unsupported(
                        "the sign of the oscillation's frequency is not known",
                    ));
                }
                (SignOutcome::Positive, _) => atan(beta / rate),
                (SignOutcome::Negative, _) => atan(beta / rate) + crate::constant::pi(),
                _ => atan2(beta, rate),
            };
            let wave = if kind == FunctionKind::Cos {
                cos(angle * n)
            } else {
                sin(angle * n)
            };
            Ok(constant * radius.pow(n) * wave)
        }
    }
}

/// The check: the coefficients of `image` in powers of 1/z are `f(0)`, `f(1)`, ….
fn check(
    operation: &'static str,
    input: Expr,
    f: Expr,
    n: Expr,
    image: Expr,
    z: Expr,
) -> Result<(), ZTransformError> {
    let fail = |reason: String| ZTransformError::CheckFailed {
        operation,
        expression: input.to_input(),
        reason,
    };
    let expander = Expander::new(operation, z, ExpansionPoint::PlusInfinity);
    let laurent = expander
        .expand_to_order(image, CHECKED_TERMS)
        .map_err(|error| fail(error.to_string()))?;
    for k in 0..CHECKED_TERMS {
        let term = f
            .subs(n, Expr::integer(k))
            .map_err(|error| fail(error.to_string()))?;
        let difference = laurent.coefficient(k) - term;
        match is_zero(difference) {
            ZeroTest::Proved(true) => {}
            outcome => {
                return Err(fail(format!(
                    "the coefficient of z^-{k} is {:?}, but f({k}) = {:?} ({outcome:?})",
                    laurent.coefficient(k),
                    term
                )));
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assume::sym;
    use crate::ops::rat;

    #[test]
    fn table_pairs_both_ways() {
        let [n, z] = [sym("n"), sym("z")];
        let pairs = [
            (Expr::one(), z / (z - 1)),
            (n, z / (z - 1).pow(2)),
            (n.pow(2), z * (z + 1) / (z - 1).pow(3)),
            (Expr::from(3).pow(n), z / (z - 3)),
            (n * rat(1, 2).pow(n), 2 * z / (2 * z - 1).pow(2)),
            (Expr::from(-1).pow(n), z / (z + 1)),
        ];
        for (sequence, image) in pairs {
            let transformed = ztrans(sequence, n, z).unwrap();
            assert_eq!(
                is_zero(transformed - image),
                ZeroTest::Proved(true),
                "{sequence:?}"
            );
            let back = iztrans(image, z, n).unwrap();
            assert_eq!(
                is_zero(back - sequence),
                ZeroTest::Proved(true),
                "{image:?}"
            );
        }
    }

    #[test]
    fn oscillations_and_their_inverses() {
        let [n, z] = [sym("n"), sym("z")];
        let image = ztrans(sin(n), n, z).unwrap();
        assert_eq!(
            is_zero(image - z * sin(Expr::one()) / (z.pow(2) - 2 * z * cos(Expr::one()) + 1)),
            ZeroTest::Proved(true)
        );
        // z/(z² + 1) is sin(πn/2).
        let back = iztrans(z / (z.pow(2) + 1), z, n).unwrap();
        assert_eq!(back, sin(crate::constant::pi() * n / 2));
    }

    #[test]
    fn out_of_reach_is_an_error() {
        let [n, z] = [sym("n"), sym("z")];
        assert!(matches!(
            ztrans(crate::ops::log(n + 1), n, z),
            Err(ZTransformError::Unsupported { .. })
        ));
        assert!(iztrans(Expr::one(), z, n).is_err());
    }
}
