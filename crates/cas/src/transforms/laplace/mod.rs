//! Laplace transforms: `laplace` by linearity over a table, `ilaplace` of rational functions by
//! partial fractions, both with delays e^{−Ts} ↔ H(t − T).
//!
//! Forward (Doetsch, *Introduction to the Theory and Application of the Laplace
//! Transformation*, table of §37): L{tⁿ e^{at}} = n!/(s − a)ⁿ⁺¹,
//! L{e^{at} cos bt} = (s − a)/((s − a)² + b²), L{e^{at} sin bt} = b/((s − a)² + b²), a factor
//! tⁿ is (−1)ⁿ dⁿ/dsⁿ, L{H(t − T) g(t)} = e^{−Ts} L{g(t + T)}, L{δ(t − T)} = e^{−Ts}, and
//! L{y⁽ⁿ⁾} = sⁿ Y(s) − Σ sⁿ⁻¹⁻ᵏ y⁽ᵏ⁾(0).
//!
//! Inverse: each term N(s)/D(s) is split over the roots of D (`roots`, the discriminant's sign
//! from assumptions). A real root r of multiplicity m contributes the residue of
//! F(s)e^{st} at r, Σⱼ C(m−1, j) Gʲ(r) t^{m−1−j} e^{rt}/(m−1)! with G = (s − r)ᵐ F; a
//! conjugate pair p, p̄ = α ± iβ of multiplicity m contributes twice the real part of the
//! residue at p, 2e^{αt} Σⱼ C(m−1, j) t^{m−1−j} (Re Gʲ(p) cos βt − Im Gʲ(p) sin βt)/(m−1)! with
//! G = (s − p)ᵐ F = N/(others·(s − p̄)ᵐ), each Gʲ brought to one fraction before p is put in
//! and its real and imaginary parts taken with i² = −1. Results are real.
//!
//! **Invariant:** linearity is term by term: a term outside the table is an error naming it,
//! never an unevaluated transform that swallows the rest of the sum. Both public directions
//! check their result before returning it (`ilaplace`: L{f} − F = 0; `laplace`: L⁻¹{F} − f = 0,
//! and the derivative rule on a test function); a result that fails is
//! [`LaplaceError::Unverified`]. Internal recursion calls the unchecked `*_unverified`
//! functions, which the outer check covers. The public directions return their result in its
//! shortest form (`shortest_form.rs`; the image of each term, or of the terms of one delay,
//! on its own) and check that form; if it fails the check, or passes only numerically where
//! the computed form passes exactly, the computed form is returned.

mod denominator;
pub(crate) mod terms;
#[cfg(test)]
mod tests;

use crate::assume::sym;
use crate::calculus::{diff, func, func_derivative};
use crate::error::MathError;
use crate::expr::{Expr, FunctionKind, View};
use crate::number::{binomial, factorial};
use crate::ops::{cos, dirac, exp, heaviside, sin};
use crate::sign::{SignOutcome, sign_of};
use crate::solve::{RootValue, RootsError, roots};
use crate::verify::{Check, CheckMethod, Mismatch, Verified, residual_vanishes};

use terms::{Oscillation, classify, factors_of, terms_of};

/// Why a transform could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LaplaceError {
    /// A term of the time function is not in the table.
    #[error(
        "laplace: the term {term} is outside the table (sums of c·tⁿ·e^(a·t)·cos/sin(b·t), heaviside(t − T)·g(t), dirac(t − T) and derivatives of y(t))"
    )]
    OutsideTable {
        /// The term, in input form.
        term: String,
    },
    /// A delay or shift with a time that may be negative.
    #[error(
        "laplace: the shift {shift} must be known to be ≥ 0 (add an assumption such as `positive()`)"
    )]
    NegativeShift {
        /// The shift.
        shift: String,
    },
    /// A term of the image function is not a rational function of s (times a delay).
    #[error(
        "ilaplace: the term {term} is not a rational function of {variable} (possibly times e^(−T·{variable}))"
    )]
    NotRational {
        /// The term.
        term: String,
        /// The variable s.
        variable: String,
    },
    /// The numerator's degree is not below the denominator's.
    #[error(
        "ilaplace: the term {term} is not strictly proper (its inverse would contain derivatives of the Dirac delta)"
    )]
    Improper {
        /// The term.
        term: String,
    },
    /// The denominator's roots have no closed form, or repeated complex roots.
    #[error("ilaplace: the denominator {denominator} has {reason}")]
    Roots {
        /// The denominator.
        denominator: String,
        /// What is wrong with its roots.
        reason: String,
    },
    /// Finding roots failed.
    #[error("ilaplace: {0}")]
    RootFinding(#[from] RootsError),
    /// An expression operation failed.
    #[error("laplace: {0}")]
    Math(#[from] MathError),
    /// Differentiation failed.
    #[error("laplace: {0}")]
    Calculus(#[from] crate::calculus::CalculusError),
    /// Factoring a denominator failed.
    #[error("ilaplace: {0}")]
    Simplify(#[from] crate::kernels::SimplifyError),
    /// The result did not pass its check (see [`Check`]): a fault of the engine, reported
    /// instead of a doubtful answer.
    #[error("{operation}: the result could not be confirmed, so none is given: {detail}")]
    Unverified {
        /// The operation, `laplace` or `ilaplace`.
        operation: &'static str,
        /// What the check found.
        detail: String,
    },
}

/// The Laplace transform of `f(t)` as a function of `s`, confirmed as
/// [`laplace_verified`] describes (a result that fails its check is
/// [`LaplaceError::Unverified`]).
pub fn laplace(f: Expr, t: Expr, s: Expr) -> Result<Expr, LaplaceError> {
    Ok(laplace_verified(f, t, s)?.value)
}

/// The Laplace transform of `f(t)` with the check it passed: the inverse transform of the
/// image of the table terms equals those terms (L⁻¹{F} − f reduces to 0, or else is 0 at
/// sample points); the image of derivatives of an unknown function y(t) is checked by putting
/// a known function in for y and comparing the rule's image with the table's transform of its
/// derivatives.
///
/// ```
/// use symlab_cas::{laplace_verified, sym, time};
/// let t = time();
/// let image = laplace_verified(t * t, t, sym("s")).unwrap();
/// assert_eq!(image.value, 2 / sym("s").pow(3));
/// assert_eq!(image.check.to_string(), "checked: L⁻¹{F} − f simplifies to 0");
/// ```
pub fn laplace_verified(f: Expr, t: Expr, s: Expr) -> Result<Verified<Expr>, LaplaceError> {
    let (mut with_unknowns, mut plain) = (Vec::new(), Vec::new());
    for term in terms_of(f.expand()?) {
        if unknown_functions_of(term).is_empty() {
            plain.push(term);
        } else {
            with_unknowns.push(term);
        }
    }
    let plain = crate::ops::try_sum(&plain)?;
    let with_unknowns = crate::ops::try_sum(&with_unknowns)?;
    let plain_image = laplace_unverified(plain, t, s)?;
    let mut check = None;
    let plain_image = if !plain.is_zero() || with_unknowns.is_zero() {
        let shorter = shortest_image(plain, t, s).unwrap_or(plain_image);
        let checked = crate::verify::checked_preferring(plain_image, shorter, |image| {
            check_forward_transform(plain, image, t, s)
        })?;
        check = Some(checked.check);
        checked.value
    } else {
        plain_image
    };
    let unknowns_image = laplace_unverified(with_unknowns, t, s)?;
    let value = crate::ops::try_sum(&[plain_image, unknowns_image])?;
    if !with_unknowns.is_zero() {
        let rule = check_derivative_rule(with_unknowns, unknowns_image, t, s)?;
        check = Some(match check {
            Some(earlier) => earlier.and(rule),
            None => rule,
        });
    }
    let check = check.unwrap_or(Check::Exact {
        method: CheckMethod::InverseTransform,
    });
    Ok(Verified { value, check })
}

/// The mismatch of a check as the error of `operation`.
fn unverified(operation: &'static str) -> impl Fn(Mismatch) -> LaplaceError {
    move |mismatch| LaplaceError::Unverified {
        operation,
        detail: mismatch.detail,
    }
}

/// Confirms that `image` is the transform of `f` (no unknown functions): L⁻¹{image} − f = 0.
pub(crate) fn check_forward_transform(
    f: Expr,
    image: Expr,
    t: Expr,
    s: Expr,
) -> Result<Check, LaplaceError> {
    let method = CheckMethod::InverseTransform;
    match ilaplace_unverified(image, s, t) {
        Ok(back) => match residual_vanishes(back - f, method) {
            Ok(evidence) => Ok(Check::from_evidence(method, evidence)),
            // An inverse in complex form (e^{±t√(−4ω²)/2} for an unrestricted ω) cannot be
            // evaluated at real points: the instances below decide.
            Err(mismatch) if !mismatch.decided => {
                let reason = LaplaceError::Unverified {
                    operation: "laplace",
                    detail: mismatch.detail,
                };
                check_forward_transform_at_instances(f, image, t, s, &reason)
            }
            Err(mismatch) => Err(unverified("laplace")(mismatch)),
        },
        // The inverse may need signs that the assumptions do not give; then the check runs on
        // instances of the pair with the parameters replaced by numbers.
        Err(error) => check_forward_transform_at_instances(f, image, t, s, &error),
    }
}

/// How many instances [`check_forward_transform_at_instances`] checks.
const N_PARAMETER_INSTANCES: usize = 3;

/// The check of a transform pair at [`N_PARAMETER_INSTANCES`] instances: each parameter j is
/// given the value (7 + 3j + 5i)/(4 + i) in instance i (no two parameters equal, none 0), and
/// L⁻¹{F} − f of the instance must vanish.
fn check_forward_transform_at_instances(
    f: Expr,
    image: Expr,
    t: Expr,
    s: Expr,
    inverse_error: &LaplaceError,
) -> Result<Check, LaplaceError> {
    let method = CheckMethod::InverseTransform;
    let failed = |detail: String| LaplaceError::Unverified {
        operation: "laplace",
        detail,
    };
    let mut parameters: Vec<Expr> = f.free_symbols();
    parameters.extend(image.free_symbols());
    parameters.sort();
    parameters.dedup();
    parameters.retain(|symbol| *symbol != t && *symbol != s);
    if parameters.is_empty() {
        return Err(failed(format!(
            "the symbolic check failed ({inverse_error})"
        )));
    }
    for instance in 0..N_PARAMETER_INSTANCES as i64 {
        let values: Vec<(Expr, Expr)> = parameters
            .iter()
            .enumerate()
            .map(|(index, symbol)| {
                let numerator = 7 + 3 * index as i64 + 5 * instance;
                (*symbol, crate::ops::rat(numerator, 4 + instance))
            })
            .collect();
        let f_instance = f.subs_many(&values)?.expand()?;
        let image_instance = image.subs_many(&values)?;
        let back = ilaplace_unverified(image_instance, s, t).map_err(|error| {
            failed(format!(
                "the symbolic check failed ({inverse_error}), and so did the inverse transform of an instance with numbers for the parameters ({error})"
            ))
        })?;
        residual_vanishes(back - f_instance, method).map_err(|mismatch| {
            failed(format!(
                "with numbers for the parameters, {}",
                mismatch.detail
            ))
        })?;
    }
    Ok(Check::Numeric {
        method,
        points: N_PARAMETER_INSTANCES,
        tolerance: crate::spot_check::TOLERANCE,
    })
}

/// Confirms the image of c·y⁽ⁿ⁾(t) terms: each unknown function y is replaced by a known
/// test function g (a different one per name), Y(s) by the table's L{g} and y⁽ᵏ⁾(0) by
/// g⁽ᵏ⁾(0), and the result must equal the table's transform of the same terms with y = g.
fn check_derivative_rule(
    terms: Expr,
    image: Expr,
    t: Expr,
    s: Expr,
) -> Result<Check, LaplaceError> {
    let method = CheckMethod::DerivativeRule;
    let mut in_time = Vec::new();
    let mut in_image = Vec::new();
    for (index, (name, highest_order)) in unknown_functions_of(terms).into_iter().enumerate() {
        // g(t) = (1 + 2t)e^{−(j+1)t} + sin((j + 2)t): a repeated pole and a pair, different for
        // each function so that two unknowns cannot stand in for each other.
        let rate = Expr::from(index as i64 + 1);
        let frequency = Expr::from(index as i64 + 2);
        let test_function = (1 + 2 * t) * exp(-rate * t) + sin(frequency * t);
        let mut capitalised = name.clone();
        if let Some(first) = capitalised.get_mut(0..1) {
            first.make_ascii_uppercase();
        }
        in_image.push((
            func(&capitalised, s),
            laplace_unverified(test_function, t, s)?,
        ));
        let mut derivative = test_function;
        for order in 0..=highest_order {
            if order > 0 {
                derivative = diff(derivative, t)?;
            }
            let (at_t, at_zero) = if order == 0 {
                (func(&name, t), func(&name, 0))
            } else {
                (
                    func_derivative(&name, order, t),
                    func_derivative(&name, order, 0),
                )
            };
            in_time.push((at_t, derivative));
            in_image.push((at_zero, derivative.subs(t, 0)?));
        }
    }
    let direct = laplace_unverified(terms.subs_many(&in_time)?.expand()?, t, s)?;
    let by_rule = image.subs_many(&in_image)?;
    let evidence = residual_vanishes(direct - by_rule, method).map_err(unverified("laplace"))?;
    Ok(Check::from_evidence(method, evidence))
}

/// The unknown functions y(t) of `value` (by name) with the highest derivative order found.
fn unknown_functions_of(value: Expr) -> Vec<(String, u32)> {
    let mut found: Vec<(String, u32)> = Vec::new();
    let mut stack = vec![value];
    while let Some(current) = stack.pop() {
        if let View::Applied {
            name,
            derivative_order,
            ..
        } = current.view()
        {
            match found.iter_mut().find(|(known, _)| known == name) {
                Some((_, order)) => *order = (*order).max(derivative_order),
                None => found.push((name.to_string(), derivative_order)),
            }
        }
        stack.extend(current.children());
    }
    found.sort();
    found
}

/// The Laplace transform by the table, unchecked.
pub(crate) fn laplace_unverified(f: Expr, t: Expr, s: Expr) -> Result<Expr, LaplaceError> {
    // sinh(a·t) and cosh(a·t) are transformed as the exponentials they are.
    let f = crate::rewrite::hyperbolic_as_exponentials(f)?;
    let mut parts = Vec::new();
    for term in terms_of(f.expand()?) {
        parts.push(laplace_term(term, t, s)?);
    }
    Ok(crate::ops::try_sum(&parts)?)
}

fn laplace_term(term: Expr, t: Expr, s: Expr) -> Result<Expr, LaplaceError> {
    if !term.has(t) {
        return Ok(term / s);
    }
    if let Some((shift, rest)) = split_shifted(term, t, FunctionKind::Heaviside)? {
        let moved = rest.subs(t, t + shift)?.expand()?;
        return Ok(exp(-shift * s) * laplace_unverified(moved, t, s)?);
    }
    if let Some((shift, rest)) = split_shifted(term, t, FunctionKind::Dirac)? {
        return Ok(rest.subs(t, shift)? * exp(-shift * s));
    }
    if let Some(transform) = derivative_transform(term, t, s)? {
        return Ok(transform);
    }
    if let Some(linear) = linearise_trigonometry(term, t)? {
        return laplace_unverified(linear, t, s);
    }
    let outside = || LaplaceError::OutsideTable {
        term: term.to_input(),
    };
    let classified = classify(term, t).ok_or_else(outside)?;
    let shifted = s - classified.rate;
    if classified.oscillation == Oscillation::None {
        let factorial = Expr::from(factorial(classified.power));
        return Ok(classified.coefficient * factorial / shifted.pow(classified.power as i32 + 1));
    }
    // By the frequency shift L{e^{at} g(t)}(s) = G(s − a), the image of tⁿ cos/sin(bt) is
    // differentiated in its own variable u and brought to its shortest form there, then u is
    // replaced by s − a: ((s + a)² − ω²)/((s + a)² + ω²)² keeps s + a as one unit.
    let unshifted = if classified.power == 0 {
        shifted
    } else {
        sym("laplace_unshifted_variable")
    };
    let mut transform = match classified.oscillation {
        Oscillation::Cos(frequency) => unshifted / (unshifted.pow(2) + frequency.pow(2)),
        Oscillation::Sin(frequency) => frequency / (unshifted.pow(2) + frequency.pow(2)),
        Oscillation::None => unreachable!("handled above"),
    };
    if classified.power > 0 {
        for _ in 0..classified.power {
            transform = -diff(transform, unshifted)?;
        }
        let shortest = crate::shortest_form::shortest_form(transform).unwrap_or(transform);
        transform = shortest.subs(unshifted, shifted)?;
    }
    Ok(classified.coefficient * transform)
}

/// Rewrites a term whose sin/cos factors are not a single sin(bt) or cos(bt) into a sum that
/// the table covers: a phase by the addition theorems, sin(bt + φ) = sin φ cos bt +
/// cos φ sin bt; products and powers by the product-to-sum formulas, e.g.
/// sin a · sin b = (cos(a − b) − cos(a + b))/2. `None` when the term needs neither.
fn linearise_trigonometry(term: Expr, t: Expr) -> Result<Option<Expr>, LaplaceError> {
    let mut factors: Vec<Expr> = Vec::new();
    match term.view() {
        View::Mul {
            coefficient,
            factors: pairs,
        } => {
            factors.push(Expr::number(coefficient.clone()));
            for pair in pairs {
                // Powers of sin/cos count once per power, so sin² is a product of two sines.
                let repeat = match (pair.rest.view(), pair.coefficient.as_i64()) {
                    (
                        View::Function {
                            kind: FunctionKind::Sin | FunctionKind::Cos,
                            ..
                        },
                        Some(power),
                    ) if power > 1 => power,
                    _ => {
                        factors.push(pair.rest.pow(pair.coefficient));
                        continue;
                    }
                };
                for _ in 0..repeat {
                    factors.push(pair.rest);
                }
            }
        }
        View::Pow { base, exponent }
            if matches!(
                base.view(),
                View::Function {
                    kind: FunctionKind::Sin | FunctionKind::Cos,
                    ..
                }
            ) && exponent.as_i64().is_some_and(|power| power > 1) =>
        {
            for _ in 0..exponent.as_i64().unwrap_or(0) {
                factors.push(base);
            }
        }
        _ => factors.push(term),
    }
    let trigonometric = |factor: &Expr| matches!(factor.view(), View::Function { kind: FunctionKind::Sin | FunctionKind::Cos, args } if args[0].has(t));
    let trig_positions: Vec<usize> = (0..factors.len())
        .filter(|index| trigonometric(&factors[*index]))
        .collect();
    let rest_of = |skip: &[usize]| -> Expr {
        let mut product = Expr::from(1);
        for (index, factor) in factors.iter().enumerate() {
            if !skip.contains(&index) {
                product = product * *factor;
            }
        }
        product
    };
    let parts = |factor: Expr| -> Result<(FunctionKind, Expr), LaplaceError> {
        match factor.view() {
            View::Function { kind, args } => Ok((kind, args[0].expand()?)),
            _ => unreachable!("only sin and cos are collected"),
        }
    };
    if trig_positions.len() >= 2 {
        let (first_kind, a) = parts(factors[trig_positions[0]])?;
        let (second_kind, b) = parts(factors[trig_positions[1]])?;
        let half = crate::ops::rat(1, 2);
        let combined = match (first_kind, second_kind) {
            (FunctionKind::Sin, FunctionKind::Sin) => half * (cos(a - b) - cos(a + b)),
            (FunctionKind::Cos, FunctionKind::Cos) => half * (cos(a - b) + cos(a + b)),
            (FunctionKind::Sin, FunctionKind::Cos) => half * (sin(a + b) + sin(a - b)),
            (FunctionKind::Cos, FunctionKind::Sin) => half * (sin(a + b) - sin(a - b)),
            _ => unreachable!("only sin and cos are collected"),
        };
        return Ok(Some((rest_of(&trig_positions[..2]) * combined).expand()?));
    }
    if let [position] = trig_positions[..] {
        let (kind, argument) = parts(factors[position])?;
        let slope = argument.coeff(t, 1)?;
        let phase = (argument - slope * t).expand()?;
        if !phase.is_zero() && !phase.has(t) {
            let turned = slope * t;
            let split = match kind {
                FunctionKind::Sin => sin(phase) * cos(turned) + cos(phase) * sin(turned),
                _ => cos(phase) * cos(turned) - sin(phase) * sin(turned),
            };
            return Ok(Some((rest_of(&[position]) * split).expand()?));
        }
    }
    Ok(None)
}

/// Splits c·F(t − T)·rest for F = heaviside or dirac into (T, c·rest).
fn split_shifted(
    term: Expr,
    t: Expr,
    kind: FunctionKind,
) -> Result<Option<(Expr, Expr)>, LaplaceError> {
    let factors: Vec<Expr> = match term.view() {
        View::Mul { .. } => term.children(),
        _ => vec![term],
    };
    for factor in factors {
        let View::Function { kind: found, args } = factor.view() else {
            continue;
        };
        if found != kind {
            continue;
        }
        let argument = args[0].expand()?;
        // δ is even, so the canonical form may hold δ(T − t) for δ(t − T).
        let argument = if kind == FunctionKind::Dirac && argument.coeff(t, 1)? == Expr::from(-1) {
            (-argument).expand()?
        } else {
            argument
        };
        if argument.coeff(t, 1)? != Expr::from(1) {
            return Err(LaplaceError::OutsideTable {
                term: term.to_input(),
            });
        }
        let shift = (t - argument).expand()?;
        if shift.has(t) {
            return Err(LaplaceError::OutsideTable {
                term: term.to_input(),
            });
        }
        if !matches!(
            sign_of(shift),
            SignOutcome::Positive | SignOutcome::Zero | SignOutcome::Nonnegative
        ) {
            return Err(LaplaceError::NegativeShift {
                shift: shift.to_input(),
            });
        }
        let rest = (term / factor).expand()?;
        return Ok(Some((shift, rest)));
    }
    Ok(None)
}

/// L{c·y⁽ⁿ⁾(t)} = c(sⁿ Y(s) − Σ sⁿ⁻¹⁻ᵏ y⁽ᵏ⁾(0)) with Y the capitalised name.
fn derivative_transform(term: Expr, t: Expr, s: Expr) -> Result<Option<Expr>, LaplaceError> {
    let (coefficient, function) = match term.view() {
        View::Mul { .. } => {
            let children = term.children();
            let applied: Vec<Expr> = children
                .iter()
                .copied()
                .filter(|child| matches!(child.view(), View::Applied { .. }))
                .collect();
            if applied.len() != 1 {
                return Ok(None);
            }
            ((term / applied[0]).expand()?, applied[0])
        }
        View::Applied { .. } => (Expr::from(1), term),
        _ => return Ok(None),
    };
    let View::Applied {
        name,
        derivative_order,
        argument,
    } = function.view()
    else {
        return Ok(None);
    };
    if argument != t || coefficient.has(t) {
        return Ok(None);
    }
    let mut capitalised = name.to_string();
    if let Some(first) = capitalised.get_mut(0..1) {
        first.make_ascii_uppercase();
    }
    let image = func(&capitalised, s);
    let mut transform = s.pow(derivative_order as i32) * image;
    for order in 0..derivative_order {
        let initial = if order == 0 {
            func(name, 0)
        } else {
            func_derivative(name, order, 0)
        };
        transform = transform - s.pow((derivative_order - 1 - order) as i32) * initial;
    }
    Ok(Some(coefficient * transform))
}

/// The inverse Laplace transform of `image(s)` as a function of `t`, confirmed as
/// [`ilaplace_verified`] describes (a result that fails its check is
/// [`LaplaceError::Unverified`]).
pub fn ilaplace(image: Expr, s: Expr, t: Expr) -> Result<Expr, LaplaceError> {
    Ok(ilaplace_verified(image, s, t)?.value)
}

/// The inverse Laplace transform of `image(s)` with the check it passed: the forward
/// transform of the result equals the image, L{f} − F reducing to 0 in the rational normal
/// form (delays e^{−Ts} as kernels), or else being 0 at sample points.
///
/// ```
/// use symlab_cas::{ilaplace_verified, sym, time};
/// let (s, t) = (sym("s"), time());
/// let back = ilaplace_verified(1 / ((s.pow(2) + 1).pow(2) * (s + 1)), s, t).unwrap();
/// assert_eq!(back.check.to_string(), "checked: L{f} − F simplifies to 0");
/// ```
pub fn ilaplace_verified(image: Expr, s: Expr, t: Expr) -> Result<Verified<Expr>, LaplaceError> {
    let computed = ilaplace_unverified(image, s, t)?;
    let shorter = crate::shortest_form::shortest_form(computed).unwrap_or(computed);
    crate::verify::checked_preferring(computed, shorter, |value| {
        check_inverse_transform(image, value, s, t)
    })
}

/// The inverse transform as computed (not brought to its shortest form), checked like
/// [`ilaplace`]: for callers that read the result term by term.
pub(crate) fn ilaplace_as_computed(image: Expr, s: Expr, t: Expr) -> Result<Expr, LaplaceError> {
    let computed = ilaplace_unverified(image, s, t)?;
    check_inverse_transform(image, computed, s, t)?;
    Ok(computed)
}

/// The image of `f` (without unknown functions) in a short form: the terms of `f` delayed by
/// one heaviside(t − T) transformed together, every other term alone, and each image in its
/// [`shortest_form`](crate::shortest_form::shortest_form). The images of different terms are
/// not brought over one denominator: that is rarely shorter, and costly for long sums.
fn shortest_image(f: Expr, t: Expr, s: Expr) -> Result<Expr, LaplaceError> {
    let mut groups: Vec<(Option<Expr>, Vec<Expr>)> = Vec::new();
    for term in terms_of(f) {
        let delay = factors_of(term).into_iter().find_map(|(base, _)| {
            matches!(base.view(), View::Function { kind: FunctionKind::Heaviside, args } if args[0].has(t))
                .then_some(base)
        });
        match groups
            .iter_mut()
            .find(|(known, _)| delay.is_some() && *known == delay)
        {
            Some((_, members)) => members.push(term),
            None => groups.push((delay, vec![term])),
        }
    }
    let mut images = Vec::with_capacity(groups.len());
    for (_, members) in groups {
        let image = laplace_unverified(crate::ops::try_sum(&members)?, t, s)?;
        images.push(crate::shortest_form::shortest_form(image).unwrap_or(image));
    }
    Ok(crate::ops::try_sum(&images)?)
}

/// Confirms that `f` is the inverse transform of `image`: L{f} − image = 0.
pub(crate) fn check_inverse_transform(
    image: Expr,
    f: Expr,
    s: Expr,
    t: Expr,
) -> Result<Check, LaplaceError> {
    let method = CheckMethod::ForwardTransform;
    let forward = laplace_unverified(f, t, s).map_err(|error| LaplaceError::Unverified {
        operation: "ilaplace",
        detail: format!("the forward transform of the result failed ({error})"),
    })?;
    let evidence = residual_vanishes(forward - image, method).map_err(unverified("ilaplace"))?;
    Ok(Check::from_evidence(method, evidence))
}

/// The inverse transform by partial fractions, unchecked.
pub(crate) fn ilaplace_unverified(image: Expr, s: Expr, t: Expr) -> Result<Expr, LaplaceError> {
    let mut parts = Vec::new();
    for term in terms_of(image) {
        // A numerator that mixes delayed and undelayed parts, (1 − e^{−Ts})/D, is split
        // into one term per delay first.
        let (numerator, denominator) = term.numer_denom();
        let expanded_numerator = numerator.expand()?;
        let numerator_terms = terms_of(expanded_numerator);
        if numerator_terms.len() > 1 && numerator_terms.iter().any(|part| has_delay(*part, s)) {
            for part in numerator_terms {
                parts.push(ilaplace_term(part / denominator, s, t)?);
            }
            continue;
        }
        parts.push(ilaplace_term(term, s, t)?);
    }
    Ok(crate::ops::try_sum(&parts)?)
}

/// True if `term` has a factor e^{(…)s}.
fn has_delay(term: Expr, s: Expr) -> bool {
    let factors = match term.view() {
        View::Mul { .. } => term.children(),
        _ => vec![term],
    };
    factors.iter().any(|factor| matches!(factor.view(), View::Function { kind: FunctionKind::Exp, args } if args[0].has(s)))
}

/// True if `term` contains a Dirac delta.
fn has_dirac(term: Expr) -> bool {
    let mut stack = vec![term];
    while let Some(current) = stack.pop() {
        if matches!(
            current.view(),
            View::Function {
                kind: FunctionKind::Dirac,
                ..
            }
        ) {
            return true;
        }
        stack.extend(current.children());
    }
    false
}

fn ilaplace_term(term: Expr, s: Expr, t: Expr) -> Result<Expr, LaplaceError> {
    let not_rational = || LaplaceError::NotRational {
        term: term.to_input(),
        variable: s.to_input(),
    };
    // A delay e^{−Ts}: the inverse of the rest, shifted and switched on at T. A factor
    // e^{c} without s is a constant of the term, not a delay. A bare e^{−Ts} is a delay of
    // the constant 1, whose inverse is δ(t − T).
    // A power e^{(…)k} counts as the exponential e^{k(…)}.
    for (base, power) in factors_of(term) {
        if let View::Function {
            kind: FunctionKind::Exp,
            args,
        } = base.view()
            && args[0].has(s)
        {
            if power.as_i64().is_none() {
                return Err(not_rational());
            }
            let factor = base.pow(power);
            let exponent = (power * args[0]).expand()?;
            let shift = (-exponent.coeff(s, 1)?).expand()?;
            let constant_part = (exponent + shift * s).expand()?;
            if constant_part.has(s) || shift.has(s) {
                return Err(not_rational());
            }
            // e^{c − Ts} = e^{c}·e^{−Ts}: the factor e^{c} stays with the rest.
            let rest = (term / factor * exp(constant_part)).expand()?;
            let shifted = ilaplace_unverified(rest, s, t)?.subs(t, t - shift)?;
            // An impulse δ(t − T) is already zero before T; every other term is switched on
            // at T.
            let mut switched = Vec::new();
            for part in terms_of(shifted.expand()?) {
                switched.push(if has_dirac(part) {
                    part
                } else {
                    part * heaviside(t - shift)
                });
            }
            return Ok(crate::ops::try_sum(&switched)?);
        }
    }
    if !term.has(s) {
        return Ok(term * dirac(t));
    }
    let (numerator, denominator) = term.numer_denom();
    let (numerator, denominator) = (numerator.expand()?, denominator.expand()?);
    let numerator_degree = numerator.degree(s)?.ok_or_else(not_rational)?;
    let denominator_degree = denominator.degree(s)?.ok_or_else(not_rational)?;
    if numerator_degree >= denominator_degree {
        return Err(LaplaceError::Improper {
            term: term.to_input(),
        });
    }
    let (leading, found) = denominator_roots(term.numer_denom().1, s)?;
    // The factors of D: (s − r)^m for real roots, ((s − α)² + β²)^m for pairs.
    let factors: Vec<(Expr, u32)> = found
        .iter()
        .map(|root| match &root.value {
            RootValue::Exact(value) => Ok((s - *value, root.multiplicity)),
            RootValue::ConjugatePair {
                real_part,
                imaginary_part,
            } => Ok((
                (s - *real_part).pow(2) + imaginary_part.pow(2),
                root.multiplicity,
            )),
            RootValue::Numeric { .. } => Err(LaplaceError::Roots {
                denominator: denominator.to_input(),
                reason: "roots without a closed form".to_string(),
            }),
        })
        .collect::<Result<_, _>>()?;
    let others = |skip: usize| -> Expr {
        let mut product = leading;
        for (index, (factor, multiplicity)) in factors.iter().enumerate() {
            if index != skip {
                product = product * factor.pow(*multiplicity as i32);
            }
        }
        product
    };
    let mut parts = Vec::new();
    for (index, root) in found.iter().enumerate() {
        let cofactor = numerator / others(index);
        match &root.value {
            RootValue::Exact(value) => {
                let multiplicity = root.multiplicity;
                let mut derivative = cofactor;
                let mut sum = Vec::new();
                for order in 0..multiplicity {
                    if order > 0 {
                        derivative = diff(derivative, s)?;
                    }
                    let binomial = Expr::from(binomial(multiplicity - 1, order));
                    let at_root = derivative.subs(s, *value)?;
                    let factorial = Expr::from(factorial(multiplicity - 1));
                    sum.push(
                        at_root * binomial / factorial * t.pow((multiplicity - 1 - order) as i32),
                    );
                }
                parts.push(crate::ops::try_sum(&sum)? * exp(*value * t));
            }
            RootValue::ConjugatePair {
                real_part,
                imaginary_part,
            } => {
                // The residue of F(s)e^{st} at p = α + iβ (multiplicity m) with
                // G = (s − p)ᵐ F = N / (others · (s − p̄)ᵐ); the conjugate pole gives the complex
                // conjugate, so together they are 2·Re. i is a symbol with i² = −1.
                let unit = sym("imaginary_unit_i");
                let point = *real_part + unit * *imaginary_part;
                let conjugate_factor =
                    (s - *real_part + unit * *imaginary_part).pow(root.multiplicity as i32);
                let multiplicity = root.multiplicity;
                let mut derivative = cofactor / conjugate_factor;
                let factorial = Expr::from(factorial(multiplicity - 1));
                let envelope = exp(*real_part * t);
                let mut sum = Vec::new();
                for order in 0..multiplicity {
                    if order > 0 {
                        derivative = diff(derivative, s)?;
                    }
                    // After the first derivative G⁽ʲ⁾ is a sum of fractions; its value at p is
                    // split into real and imaginary parts only from one fraction, so the
                    // rational normal form comes first (a structural numerator of a sum would
                    // leave i inside denominators, where i² = −1 is never applied).
                    let (top, bottom) = crate::rational_function::numer_denom(derivative)?;
                    let top = complex_parts(top.subs(s, point)?, unit)?;
                    let bottom = complex_parts(bottom.subs(s, point)?, unit)?;
                    let (real, imaginary) = complex_divide(top, bottom)?;
                    let weight = 2 * Expr::from(binomial(multiplicity - 1, order)) / factorial;
                    let oscillation =
                        real * cos(*imaginary_part * t) - imaginary * sin(*imaginary_part * t);
                    sum.push(weight * t.pow((multiplicity - 1 - order) as i32) * oscillation);
                }
                parts.push(envelope * crate::ops::try_sum(&sum)?);
            }
            RootValue::Numeric { .. } => unreachable!("numeric roots were rejected above"),
        }
    }
    Ok(crate::ops::try_sum(&parts)?)
}

/// The roots of a denominator and its leading coefficient, found factor by factor: a
/// denominator such as (s + a)⁴ has symbolic coefficients once expanded, but each of its
/// factors has degree ≤ 2, which `roots` solves in closed form. A factor of degree ≥ 3 with
/// symbolic coefficients (an expanded s³ + (a + b)s² + ab·s) is first split over
/// Q(parameters) by `denominator::split_denominator`.
fn denominator_roots(
    denominator: Expr,
    s: Expr,
) -> Result<(Expr, Vec<crate::solve::Root>), LaplaceError> {
    let mut leading = Expr::from(1);
    let mut found: Vec<crate::solve::Root> = Vec::new();
    for (base, exponent) in factors_of(denominator) {
        if !base.has(s) {
            leading = leading * base.pow(exponent);
            continue;
        }
        let power = exponent
            .as_i64()
            .and_then(|value| u32::try_from(value).ok())
            .ok_or_else(|| LaplaceError::NotRational {
                term: denominator.to_input(),
                variable: s.to_input(),
            })?;
        for (piece, multiplicity) in denominator::split_denominator(base, s)? {
            let power = power * multiplicity;
            if !piece.has(s) {
                leading = leading * piece.pow(power as i32);
                continue;
            }
            let degree = piece.degree(s)?.unwrap_or(0);
            leading = leading * piece.coeff(s, degree)?.pow(power as i32);
            for mut root in roots(piece, s)?.roots {
                root.multiplicity *= power;
                match found.iter_mut().find(|earlier| earlier.value == root.value) {
                    Some(earlier) => earlier.multiplicity += root.multiplicity,
                    None => found.push(root),
                }
            }
        }
    }
    Ok((leading, found))
}

/// Real and imaginary parts of a polynomial in the imaginary unit `unit` (i² = −1).
fn complex_parts(value: Expr, unit: Expr) -> Result<(Expr, Expr), LaplaceError> {
    let expanded = value.expand()?;
    let degree = expanded.degree(unit)?.unwrap_or(0);
    let mut real = Vec::new();
    let mut imaginary = Vec::new();
    for power in 0..=degree {
        let coefficient = expanded.coeff(unit, power)?;
        let sign = if (power / 2) % 2 == 0 { 1 } else { -1 };
        if power % 2 == 0 {
            real.push(coefficient * sign);
        } else {
            imaginary.push(coefficient * sign);
        }
    }
    Ok((
        crate::ops::try_sum(&real)?.expand()?,
        crate::ops::try_sum(&imaginary)?.expand()?,
    ))
}

/// (a + ib)/(c + id) = ((ac + bd) + i(bc − ad))/(c² + d²).
fn complex_divide(
    (a, b): (Expr, Expr),
    (c, d): (Expr, Expr),
) -> Result<(Expr, Expr), LaplaceError> {
    let norm = (c.pow(2) + d.pow(2)).expand()?;
    Ok((
        ((a * c + b * d).expand()? / norm),
        ((b * c - a * d).expand()? / norm),
    ))
}
