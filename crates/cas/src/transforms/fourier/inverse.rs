//! `ifourier`: the inverse Fourier transform of rational transforms and Gaussians, by the
//! bilateral inverse Laplace transform of G(s) = F(s/i).
//!
//! **Invariant:** a result is returned only after its forward transform (unchecked, by the
//! rules of the parent module) was shown equal to the given transform, part by part.

use crate::assume::sym;
use crate::expr::{Expr, FunctionKind, View};
use crate::laplace::terms::{factors_of, terms_of};
use crate::ops::{abs, dirac, exp, heaviside, sign, sqrt};
use crate::sign::{SignOutcome, sign_of};
use crate::simplify::{ZeroTest, is_zero, simplify};
use crate::verify::{Check, CheckMethod, Verified};

use super::{FourierError, FourierTransform, Parts, failed, polynomial_at_imaginary_axis};

/// The signal f(t) whose Fourier transform is `transform(w)` (MATLAB's `ifourier(F, w, t)`),
/// for rational transforms without poles on the real axis and Gaussians c·e^{−kω²}; a real
/// transform may be passed as an `Expr`.
///
/// ```
/// use symlab_cas::{abs, exp, ifourier, sym, FourierTransform};
/// let [t, w] = [sym("t"), sym("w")];
/// assert_eq!(ifourier(2 / (w.pow(2) + 1), w, t).unwrap(), exp(-abs(t)));
/// // 1/(1 + iω) is e^{−t}·u(t).
/// let causal = FourierTransform::new(1 / (w.pow(2) + 1), -w / (w.pow(2) + 1));
/// assert_eq!(ifourier(causal, w, t).unwrap(), exp(-t) * symlab_cas::heaviside(t));
/// ```
pub fn ifourier(
    transform: impl Into<FourierTransform>,
    w: Expr,
    t: Expr,
) -> Result<Expr, FourierError> {
    Ok(ifourier_verified(transform, w, t)?.value)
}

/// [`ifourier`] with the check it passed.
pub fn ifourier_verified(
    transform: impl Into<FourierTransform>,
    w: Expr,
    t: Expr,
) -> Result<Verified<Expr>, FourierError> {
    let operation = "ifourier";
    let fail = failed(operation);
    let transform = transform.into();
    let mut gaussian_terms = Vec::new();
    let mut rational = Parts {
        re: Expr::zero(),
        im: transform.imaginary,
    };
    let real = transform
        .real
        .expand()
        .map_err(|error| fail(error.to_string()))?;
    for term in terms_of(real) {
        if has_exp_of(term, w) {
            gaussian_terms.push(term);
        } else {
            rational.re = rational.re + term;
        }
    }
    let mut signal = Expr::zero();
    for term in gaussian_terms {
        signal = signal + inverse_gaussian(term, w, t)?;
    }
    if !(rational.re.is_zero() && rational.im.is_zero()) {
        signal = signal + inverse_rational(rational, w, t)?;
    }
    let signal = simplify(signal).unwrap_or(signal);
    let check = check_by_forward_transform(signal, t, w, transform)?;
    Ok(Verified {
        value: signal,
        check,
    })
}

fn has_exp_of(term: Expr, w: Expr) -> bool {
    let mut stack = vec![term];
    while let Some(current) = stack.pop() {
        if let View::Function {
            kind: FunctionKind::Exp,
            args,
        } = current.view()
            && args[0].has(w)
        {
            return true;
        }
        stack.extend(current.children());
    }
    false
}

/// c·e^{−kω²} ↦ c/(2√(πk))·e^{−t²/(4k)}.
fn inverse_gaussian(term: Expr, w: Expr, t: Expr) -> Result<Expr, FourierError> {
    let operation = "ifourier";
    let fail = failed(operation);
    let outside = || FourierError::Unsupported {
        operation,
        term: term.to_input(),
        reason: "a term with an exponential in ω must be a Gaussian c·e^(−k·ω²)".to_string(),
    };
    let mut coefficient = Expr::one();
    let mut exponent = Expr::zero();
    for (base, power) in factors_of(term) {
        match base.view() {
            _ if !base.has(w) => coefficient = coefficient * base.pow(power),
            View::Function {
                kind: FunctionKind::Exp,
                args,
            } => exponent = exponent + args[0] * power,
            _ => return Err(outside()),
        }
    }
    let exponent = exponent.expand().map_err(|error| fail(error.to_string()))?;
    let k = -exponent
        .coeff(w, 2)
        .map_err(|error| fail(error.to_string()))?;
    let rest = (exponent + k * w.pow(2))
        .expand()
        .map_err(|error| fail(error.to_string()))?;
    if rest.has(w) || sign_of(k) != SignOutcome::Positive {
        return Err(outside());
    }
    Ok(coefficient * exp(rest) / (2 * sqrt(crate::constant::pi() * k)) * exp(-t.pow(2) / (4 * k)))
}

/// A rational F = A + iB: G(s) = F(s/i) split by the side of its poles.
fn inverse_rational(transform: Parts, w: Expr, t: Expr) -> Result<Expr, FourierError> {
    let operation = "ifourier";
    let fail = failed(operation);
    let unsupported = |term: Expr, reason: &str| FourierError::Unsupported {
        operation,
        term: term.to_input(),
        reason: reason.to_string(),
    };
    for part in [transform.re, transform.im] {
        if part.has_function_of(w) {
            return Err(unsupported(
                part,
                "a rational function of ω (time shifts, cos and sin of ω, are not inverted)",
            ));
        }
    }
    let s = sym("s_ifourier");
    // F(s/i): ωᵏ ↦ (−i)ᵏ·sᵏ, the parent's polynomial evaluation with direction −1 and s for ω.
    let at = |value: Expr| -> Result<Parts, FourierError> {
        let (numerator, denominator) = crate::rational_function::numer_denom(value)
            .map_err(|error| fail(error.to_string()))?;
        let as_s = |polynomial: Expr| -> Result<Parts, FourierError> {
            let in_s = polynomial
                .subs(w, s)
                .map_err(|error| fail(error.to_string()))?;
            polynomial_at_imaginary_axis(in_s, s, s, -1)
                .map_err(|_| unsupported(value, "the transform must be a rational function of ω"))
        };
        Ok(as_s(numerator)?.div(as_s(denominator)?))
    };
    // (−i·s)ᵏ above is s^k·(−i)^k: evaluating with "ω" = s and direction −1 gives that.
    let g = at(transform.re)?.add(at(transform.im)?.times_i_power(1));
    let real_part =
        crate::rational_function::cancel(g.re).map_err(|error| fail(error.to_string()))?;
    if is_zero(g.im) != ZeroTest::Proved(true) {
        return Err(unsupported(
            transform.re + transform.im,
            "not the transform of a real signal (the real part must be even in ω, the imaginary part odd)",
        ));
    }
    let fractions = crate::partial_fractions::partfrac(real_part, s)
        .map_err(|error| fail(error.to_string()))?;
    let mut causal = Vec::new();
    let mut anticausal = Vec::new();
    let mut impulse = Expr::zero();
    for term in terms_of(fractions) {
        if term.is_zero() {
            continue;
        }
        if !term.has(s) {
            impulse = impulse + term;
            continue;
        }
        // The pole factors are the bases with negative exponents (a partial fraction keeps its
        // power of one linear or quadratic factor).
        let bases: Vec<Expr> = factors_of(term)
            .into_iter()
            .filter(|(base, exponent)| {
                base.has(s) && exponent.as_i64().is_some_and(|power| power < 0)
            })
            .map(|(base, _)| base)
            .collect();
        let [base] = bases[..] else {
            return Err(unsupported(
                term,
                "a partial fraction with more than one pole",
            ));
        };
        let degree = base.degree(s).map_err(|error| fail(error.to_string()))?;
        let coefficient = |k: i64| base.coeff(s, k).map_err(|error| fail(error.to_string()));
        let real_part_of_pole = match degree {
            Some(1) => -coefficient(0)? / coefficient(1)?,
            Some(2) => -coefficient(1)? / (2 * coefficient(2)?),
            _ => {
                return Err(unsupported(
                    term,
                    "poles of a factor of degree above 2 are not located",
                ));
            }
        };
        match sign_of(real_part_of_pole) {
            SignOutcome::Negative => causal.push(term),
            SignOutcome::Positive => anticausal.push(term),
            SignOutcome::Zero => {
                return Err(unsupported(
                    term,
                    "a pole on the real ω axis (the signal is not integrable; its transform holds δ(ω))",
                ));
            }
            _ => {
                return Err(unsupported(
                    term,
                    "the side of a pole is not known from the assumptions",
                ));
            }
        }
    }
    let inverse = |terms: &[Expr]| -> Result<Expr, FourierError> {
        if terms.is_empty() {
            return Ok(Expr::zero());
        }
        let sum = crate::ops::try_sum(terms).map_err(|error| fail(error.to_string()))?;
        crate::laplace::ilaplace_unverified(sum, s, t).map_err(|error| fail(error.to_string()))
    };
    let right = inverse(&causal)?;
    // The bilateral inverse with the strip left of the poles is −L⁻¹, for t < 0.
    let left = -inverse(&anticausal)?;
    let mirrored = right.subs(t, -t).map_err(|error| fail(error.to_string()))?;
    let on_both_sides = if right.is_zero() {
        left * heaviside(-t)
    } else if left.is_zero() {
        right * heaviside(t)
    } else if is_zero(left - mirrored) == ZeroTest::Proved(true) {
        right
            .subs(t, abs(t))
            .map_err(|error| fail(error.to_string()))?
    } else if is_zero(left + mirrored) == ZeroTest::Proved(true) {
        sign(t)
            * right
                .subs(t, abs(t))
                .map_err(|error| fail(error.to_string()))?
    } else {
        right * heaviside(t) + left * heaviside(-t)
    };
    Ok(on_both_sides + impulse * dirac(t))
}

impl Expr {
    /// True if a function (other than a power) of `w` occurs in `self`.
    fn has_function_of(self, w: Expr) -> bool {
        let mut stack = vec![self];
        while let Some(current) = stack.pop() {
            if let View::Function { args, .. } = current.view()
                && args.iter().any(|argument| argument.has(w))
            {
                return true;
            }
            stack.extend(current.children());
        }
        false
    }
}

/// The check: the forward transform of the signal equals the given transform.
pub(super) fn check_by_forward_transform(
    signal: Expr,
    t: Expr,
    w: Expr,
    transform: FourierTransform,
) -> Result<Check, FourierError> {
    let operation = "ifourier";
    let unverified = |detail: String| FourierError::Unverified { operation, detail };
    let forward = super::transform_parts(signal, t, w)
        .map_err(|error| unverified(format!("its forward transform failed: {error}")))?
        .total();
    let method = CheckMethod::ForwardFourierTransform;
    let mut evidence = crate::verify::Evidence::Exact;
    for (found, given) in [
        (forward.real, transform.real),
        (forward.imaginary, transform.imaginary),
    ] {
        let found_evidence = crate::verify::residual_vanishes(found - given, method)
            .map_err(|mismatch| unverified(mismatch.detail))?;
        evidence = evidence.and(found_evidence);
    }
    Ok(Check::from_evidence(method, evidence))
}
