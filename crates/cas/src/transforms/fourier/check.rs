//! The checks of `fourier`: the numeric quadrature of the defining integral, and the
//! derivative rule on a Gaussian test function.
//!
//! **Invariant:** a check passes only when every sample agrees to its stated tolerance; a
//! sample that cannot be evaluated fails the check, it is never skipped (sample times on a
//! step are left out before evaluation, since the pieces' value there is a convention).

use std::collections::HashMap;

use crate::calculus::{diff, func, func_derivative};
use crate::expr::{Expr, FunctionKind, View};
use crate::laplace::terms::{factors_of, terms_of};
use crate::ops::{exp, sqrt};
use crate::simplify::{ZeroTest, is_zero};
use crate::verify::{Check, CheckMethod};

use super::quadrature::{Interval, integrate_pair};
use super::{
    FourierError, FourierTransform, Parts, TransformParts, capitalised, contains_applied, failed,
    transform_parts,
};

/// Sample frequencies of the check (away from 0, where removable singularities sit).
const SAMPLE_FREQUENCIES: [f64; 2] = [0.8, 2.3];
/// Sample times of the comparison of the pieces with the signal.
const SAMPLE_TIMES: [f64; 5] = [-2.3, -0.7, 0.45, 1.35, 2.85];
/// How far the quadrature may be from the transform, relative to max(1, |value|).
const QUADRATURE_TOLERANCE: f64 = 1e-7;

/// The numeric check: pieces against f at sample times, then the transform's value at sample
/// frequencies against the quadrature of the pieces plus the sifted impulses.
pub(super) fn check_by_quadrature(
    f: Expr,
    t: Expr,
    w: Expr,
    parts: &TransformParts,
    value: FourierTransform,
) -> Result<Check, FourierError> {
    let operation = "fourier";
    let unverified = |detail: String| FourierError::Unverified { operation, detail };
    let mut parameters = f.free_symbols();
    parameters.extend(value.real.free_symbols());
    parameters.extend(value.imaginary.free_symbols());
    parameters.sort();
    parameters.dedup();
    parameters.retain(|symbol| *symbol != t && *symbol != w);
    let mut values: HashMap<Expr, f64> = HashMap::new();
    for (index, parameter) in parameters.iter().enumerate() {
        let unit = (0.45 + 0.17 * index as f64).fract();
        values.insert(
            *parameter,
            crate::spot_check::sample_value(*parameter, unit),
        );
    }
    let evaluate = |expression: Expr, extra: &[(Expr, f64)]| -> Result<f64, String> {
        let mut at = values.clone();
        at.extend(extra.iter().copied());
        expression.eval_f64(&at).map_err(|error| error.to_string())
    };
    // Y(ω) of the derivative rule is checked on its own; here it counts as 0.
    let without_unknowns = |expression: Expr| -> Result<Expr, String> {
        let mut result = expression;
        for term in &parts.derivative_terms {
            if let View::Applied { name, .. } = derivative_factor(*term).view() {
                result = result
                    .subs(func(&capitalised(name), w), Expr::zero())
                    .map_err(|error| error.to_string())?;
            }
        }
        Ok(result)
    };
    let numeric_pieces: Vec<(Expr, Option<f64>, Option<f64>, bool)> = parts
        .pieces
        .iter()
        .map(|piece| {
            let bound = |bound: Option<Expr>| bound.map(|b| evaluate(b, &[])).transpose();
            Ok((
                piece.g,
                bound(piece.lower)?,
                bound(piece.upper)?,
                piece.cancelled,
            ))
        })
        .collect::<Result<_, String>>()
        .map_err(|detail| unverified(format!("a step time could not be evaluated: {detail}")))?;
    // 1. The pieces add up to the signal (Dirac and unknown-function terms aside).
    let mut smooth_signal = f;
    for term in terms_of(
        f.expand()
            .map_err(|error| failed(operation)(error.to_string()))?,
    ) {
        if term.contains_function_kind(FunctionKind::Dirac) || contains_applied(term) {
            smooth_signal = smooth_signal - term;
        }
    }
    let mut breakpoints: Vec<f64> = vec![0.0];
    for (_, lower, upper, _) in &numeric_pieces {
        breakpoints.extend(lower.iter().chain(upper.iter()).copied());
    }
    breakpoints.sort_by(f64::total_cmp);
    breakpoints.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
    for time in SAMPLE_TIMES {
        if breakpoints.iter().any(|point| (point - time).abs() < 1e-6) {
            continue;
        }
        let expected = evaluate(smooth_signal, &[(t, time)])
            .map_err(|detail| unverified(format!("the signal at t = {time}: {detail}")))?;
        let mut total = 0.0;
        for (g, lower, upper, _) in &numeric_pieces {
            if lower.is_none_or(|low| time > low) && upper.is_none_or(|high| time < high) {
                total += evaluate(*g, &[(t, time)])
                    .map_err(|detail| unverified(format!("a piece at t = {time}: {detail}")))?;
            }
        }
        if (total - expected).abs() > 1e-9 * expected.abs().max(1.0) {
            return Err(unverified(format!(
                "the signal's pieces add up to {total} at t = {time}, the signal is {expected}"
            )));
        }
    }
    // 2. The transform against the quadrature, interval by interval between breakpoints.
    let real = without_unknowns(value.real).map_err(unverified)?;
    let imaginary = without_unknowns(value.imaginary).map_err(unverified)?;
    let mut intervals = vec![Interval::Below(breakpoints[0])];
    for pair in breakpoints.windows(2) {
        intervals.push(Interval::Finite(pair[0], pair[1]));
    }
    intervals.push(Interval::Above(breakpoints[breakpoints.len() - 1]));
    for frequency in SAMPLE_FREQUENCIES {
        let mut numeric = [0.0, 0.0];
        for (coefficient, shift) in &parts.impulses {
            let at = evaluate(*shift, &[]).map_err(unverified)?;
            let weight = evaluate(*coefficient, &[]).map_err(unverified)?;
            numeric[0] += weight * (frequency * at).cos();
            numeric[1] -= weight * (frequency * at).sin();
        }
        for interval in &intervals {
            let (probe, infinite) = match *interval {
                Interval::Below(b) => (b - 1.0, true),
                Interval::Above(a) => (a + 1.0, true),
                Interval::Finite(a, b) => (0.5 * (a + b), false),
            };
            let active: Vec<Expr> = numeric_pieces
                .iter()
                .filter(|(_, lower, upper, cancelled)| {
                    !(infinite && *cancelled)
                        && lower.is_none_or(|low| probe > low)
                        && upper.is_none_or(|high| probe < high)
                })
                .map(|(g, ..)| *g)
                .collect();
            if active.is_empty() {
                continue;
            }
            let integrand_sum =
                crate::ops::try_sum(&active).map_err(|error| unverified(error.to_string()))?;
            let mut at = values.clone();
            let mut integrand = |time: f64| -> Result<[f64; 2], String> {
                at.insert(t, time);
                let value = integrand_sum
                    .eval_f64(&at)
                    .map_err(|error| error.to_string())?;
                Ok([
                    value * (frequency * time).cos(),
                    -value * (frequency * time).sin(),
                ])
            };
            let integral = integrate_pair(&mut integrand, *interval, 1e-11)
                .map_err(|detail| unverified(format!("at ω = {frequency}: {detail}")))?;
            numeric[0] += integral[0];
            numeric[1] += integral[1];
        }
        let symbolic = [
            evaluate(real, &[(w, frequency)]).map_err(unverified)?,
            evaluate(imaginary, &[(w, frequency)]).map_err(unverified)?,
        ];
        for part in 0..2 {
            if (symbolic[part] - numeric[part]).abs()
                > QUADRATURE_TOLERANCE * numeric[part].abs().max(1.0)
            {
                return Err(unverified(format!(
                    "at ω = {frequency} the {} part is {}, the quadrature gives {}",
                    if part == 0 { "real" } else { "imaginary" },
                    symbolic[part],
                    numeric[part]
                )));
            }
        }
    }
    Ok(Check::Numeric {
        method: CheckMethod::Quadrature,
        points: SAMPLE_FREQUENCIES.len(),
        tolerance: QUADRATURE_TOLERANCE,
    })
}

/// The unknown-function factor of a derivative-rule term.
fn derivative_factor(term: Expr) -> Expr {
    factors_of(term)
        .into_iter()
        .map(|(base, _)| base)
        .find(|base| matches!(base.view(), View::Applied { .. }))
        .unwrap_or(term)
}

/// The derivative rule's check: y(t) = e^{−t²}, whose transform is √π·e^{−ω²/4}; the rule's
/// image must equal the direct transform of the terms with y replaced.
pub(super) fn check_derivative_rule(
    terms: &[Expr],
    t: Expr,
    w: Expr,
    image: Parts,
) -> Result<(), FourierError> {
    let operation = "fourier";
    let unverified = |detail: String| FourierError::Unverified { operation, detail };
    let test_function = exp(-t.pow(2));
    let test_image = sqrt(crate::constant::pi()) * exp(-w.pow(2) / 4);
    let mut in_time = Vec::new();
    let mut in_image = Vec::new();
    for term in terms {
        let View::Applied {
            name,
            derivative_order,
            ..
        } = derivative_factor(*term).view()
        else {
            continue;
        };
        let mut derivative = test_function;
        for _ in 0..derivative_order {
            derivative = diff(derivative, t).map_err(|error| unverified(error.to_string()))?;
        }
        let applied = if derivative_order == 0 {
            func(name, t)
        } else {
            func_derivative(name, derivative_order, t)
        };
        in_time.push((applied, derivative));
        in_image.push((func(&capitalised(name), w), test_image));
    }
    let sum = crate::ops::try_sum(terms).map_err(|error| unverified(error.to_string()))?;
    let direct = transform_parts(
        sum.subs_many(&in_time)
            .map_err(|error| unverified(error.to_string()))?,
        t,
        w,
    )?;
    let direct = direct.smooth;
    for (by_rule, by_table) in [(image.re, direct.re), (image.im, direct.im)] {
        let by_rule = by_rule
            .subs_many(&in_image)
            .map_err(|error| unverified(error.to_string()))?;
        if is_zero(by_rule - by_table) != ZeroTest::Proved(true) {
            return Err(unverified(format!(
                "the derivative rule gives {} for a Gaussian, its transform is {}",
                by_rule.to_input(),
                by_table.to_input()
            )));
        }
    }
    Ok(())
}
