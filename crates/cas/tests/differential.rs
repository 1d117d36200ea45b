//! The differential suite: symlab against SymPy and mpmath on hundreds of random problems per
//! class (laplace, ilaplace, dsolve, integrate, linsolve, eig, expm, limit, taylor, fourier,
//! ifourier, polynomial systems, the first-order ODE classes and Euler–Cauchy).
//!
//! The problems and their reference values are in `tests/differential/<class>.json`, written by
//! `tests/differential/generate.py` (seeded; it records the SymPy and mpmath versions). Every
//! reference value is a number at a sample point computed numerically by an independent route
//! (see the script), so a case checks symlab's answer, not its form.
//!
//! Each case ends in one of four ways:
//! - **ok**: the answer agrees with the reference at every sample point to
//!   |symlab − reference| ≤ [`RELATIVE_TOLERANCE`]·max(1, |reference|), or a problem that must be
//!   refused (a non-elementary integral) was refused with an error;
//! - **declined**: symlab returned an error on a problem that has an answer, or a right answer
//!   short of the one asked for (numeric eigenvalues where closed forms exist, an implicit
//!   solution F(t, y) = C of an ODE where y(t) was asked for);
//! - **wrong**: an answer that disagrees with the reference, or an answer where there is none;
//! - **panic**: caught per case, so one panic does not hide the others.
//!
//! A class fails on any wrong answer or panic, or when an input does not parse; the counts per
//! class (and per family, where the cases name one) and every decline are printed (`cargo test -p symlab-cas --test differential --
//! --nocapture` shows them) and recorded in RELIABILITY.md.

use std::collections::{BTreeMap, HashMap};
use std::fmt::Write as _;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::time::Instant;

use serde_json::Value;
use symlab_cas::{
    Approach, Expr, FourierTransform, InitialValues, Limit, LinSolution, Matrix, OdeSolutionForm,
    Parsed, RootValue, SolveOutcome, diff, dsolve_classified, dsolve_with_initial_values, fourier,
    func, ifourier, ilaplace, integrate, integrate_definite, laplace, limit, limit_directed,
    linsolve, parse_with, solve, sym, taylor, time,
};

/// The largest accepted |symlab − reference| / max(1, |reference|) at a sample point. The
/// reference values are accurate to far better than this (30-digit mpmath, rounded to f64);
/// the bound leaves room for symlab's own f64 evaluation of its exact answer.
const RELATIVE_TOLERANCE: f64 = 1e-8;

/// The fewest cases a class file must hold.
const MINIMUM_CASES: usize = 300;

/// How one case ended.
enum Outcome {
    Ok,
    Declined(String),
    Wrong(String),
}

/// The per-class counts and the messages behind them.
#[derive(Default)]
struct Tally {
    ok: usize,
    declined: Vec<String>,
    wrong: Vec<String>,
    panicked: Vec<String>,
}

#[test]
fn laplace_agrees_with_the_reference() {
    run_class(
        "laplace",
        include_str!("differential/laplace.json"),
        laplace_case,
    );
}

#[test]
fn ilaplace_agrees_with_the_reference() {
    run_class(
        "ilaplace",
        include_str!("differential/ilaplace.json"),
        ilaplace_case,
    );
}

#[test]
fn dsolve_agrees_with_the_reference() {
    run_class(
        "dsolve",
        include_str!("differential/dsolve.json"),
        dsolve_case,
    );
}

#[test]
fn integrate_agrees_with_the_reference() {
    run_class(
        "integrate",
        include_str!("differential/integrate.json"),
        integrate_case,
    );
}

#[test]
fn linsolve_agrees_with_the_reference() {
    run_class(
        "linsolve",
        include_str!("differential/linsolve.json"),
        linsolve_case,
    );
}

#[test]
fn eig_agrees_with_the_reference() {
    run_class("eig", include_str!("differential/eig.json"), eig_case);
}

#[test]
fn expm_agrees_with_the_reference() {
    run_class("expm", include_str!("differential/expm.json"), expm_case);
}

#[test]
fn limit_agrees_with_the_reference() {
    run_class("limit", include_str!("differential/limit.json"), limit_case);
}

#[test]
fn taylor_agrees_with_the_reference() {
    run_class(
        "taylor",
        include_str!("differential/taylor.json"),
        taylor_case,
    );
}

#[test]
fn fourier_agrees_with_the_reference() {
    run_class(
        "fourier",
        include_str!("differential/fourier.json"),
        fourier_case,
    );
}

#[test]
fn ifourier_agrees_with_the_reference() {
    run_class(
        "ifourier",
        include_str!("differential/ifourier.json"),
        ifourier_case,
    );
}

#[test]
fn polynomial_systems_agree_with_the_reference() {
    run_class(
        "polynomial_system",
        include_str!("differential/polynomial_system.json"),
        polynomial_system_case,
    );
}

#[test]
fn ode_classes_agree_with_the_reference() {
    run_class(
        "ode_classes",
        include_str!("differential/ode_classes.json"),
        ode_class_case,
    );
}

/// The classifier's own cases, in `differential/classifier.rs`.
#[path = "differential/classifier.rs"]
mod classifier;

/// Runs every case of one class file, prints the tally and fails on a wrong answer or a panic.
fn run_class(class: &str, text: &str, check: fn(&Value) -> Result<Outcome, String>) {
    let document: Value = serde_json::from_str(text).expect("the class file is JSON");
    assert!(
        document["sympy_version"].is_string() && document["mpmath_version"].is_string(),
        "{class}.json records the SymPy and mpmath versions"
    );
    let cases = document["cases"].as_array().expect("a `cases` array");
    assert!(
        cases.len() >= MINIMUM_CASES,
        "{class}.json has {} cases, fewer than {MINIMUM_CASES}",
        cases.len()
    );
    let started = Instant::now();
    let mut tally = Tally::default();
    let mut broken = Vec::new();
    // ok, declined, wrong, panics per family, for the class files whose cases name one.
    let mut families: BTreeMap<&str, [usize; 4]> = BTreeMap::new();
    for case in cases {
        let name = case["name"].as_str().unwrap_or("(unnamed)");
        let column = match catch_unwind(AssertUnwindSafe(|| check(case))) {
            Ok(Ok(Outcome::Ok)) => {
                tally.ok += 1;
                Some(0)
            }
            Ok(Ok(Outcome::Declined(message))) => {
                tally.declined.push(format!("{name}: {message}"));
                Some(1)
            }
            Ok(Ok(Outcome::Wrong(message))) => {
                tally.wrong.push(format!("{name}: {message}"));
                Some(2)
            }
            Ok(Err(problem)) => {
                broken.push(format!("{name}: {problem}"));
                None
            }
            Err(payload) => {
                let message = payload
                    .downcast_ref::<String>()
                    .cloned()
                    .or_else(|| payload.downcast_ref::<&str>().map(|text| text.to_string()))
                    .unwrap_or_else(|| "a panic without a message".into());
                tally.panicked.push(format!("{name}: {message}"));
                Some(3)
            }
        };
        if let (Some(family), Some(column)) = (case["family"].as_str(), column) {
            families.entry(family).or_default()[column] += 1;
        }
    }
    let mut report = format!(
        "{class}: {} cases: {} ok, {} declined, {} wrong, {} panics ({:.1} s)",
        cases.len(),
        tally.ok,
        tally.declined.len(),
        tally.wrong.len(),
        tally.panicked.len(),
        started.elapsed().as_secs_f64()
    );
    for (family, [ok, declined, wrong, panics]) in &families {
        let cases = ok + declined + wrong + panics;
        let _ = write!(
            report,
            "\n  {family}: {cases} cases: {ok} ok, {declined} declined, {wrong} wrong, {panics} panics"
        );
    }
    for (label, list) in [
        ("declined", &tally.declined),
        ("wrong", &tally.wrong),
        ("panic", &tally.panicked),
        ("broken case", &broken),
    ] {
        for line in list {
            let _ = write!(report, "\n  {label}: {line}");
        }
    }
    println!("{report}");
    assert!(
        tally.wrong.is_empty() && tally.panicked.is_empty() && broken.is_empty(),
        "{report}"
    );
}

// ---------------------------------------------------------------------------------------------
// The classes.

fn laplace_case(case: &Value) -> Result<Outcome, String> {
    let (t, s) = (time(), sym("s"));
    let input = parse(text(case, "input")?, &[])?;
    let image = match laplace(input, t, s) {
        Ok(image) => image,
        Err(error) => return Ok(Outcome::Declined(error.to_string())),
    };
    Ok(compare_at_points(image, s, points(case)?))
}

fn ilaplace_case(case: &Value) -> Result<Outcome, String> {
    let (t, s) = (time(), sym("s"));
    let input = parse(text(case, "input")?, &[])?;
    let function = match ilaplace(input, s, t) {
        Ok(function) => function,
        Err(error) => return Ok(Outcome::Declined(error.to_string())),
    };
    Ok(compare_at_points(function, t, points(case)?))
}

fn dsolve_case(case: &Value) -> Result<Outcome, String> {
    let t = time();
    let equation = parse_equation(text(case, "equation")?, &[])?;
    let initial = initial_values(case, &[])?;
    let solution = match dsolve_with_initial_values(&equation, "y", t, &initial) {
        Ok(solution) => solution,
        Err(error) => return Ok(Outcome::Declined(error.to_string())),
    };
    Ok(compare_at_points(solution.solution, t, points(case)?))
}

/// An equation of one of the first-order classes (linear with variable coefficients,
/// separable, Bernoulli, exact) or Euler–Cauchy, with initial values at `point`. Every explicit
/// branch returned must agree with the reference y(t); an implicit answer F(t, y(t)) = C must
/// hold with the reference's y(t) at every point, and then counts as declined (y(t) was asked
/// for).
fn ode_class_case(case: &Value) -> Result<Outcome, String> {
    let t = time();
    let equation = parse_equation(text(case, "equation")?, &[])?;
    let point = parse(text(case, "point")?, &[])?;
    let initial = InitialValues::at(point, &initial_values(case, &[])?);
    let solved = match dsolve_classified(&equation, "y", t, &initial) {
        Ok(solved) => solved,
        Err(error) => return Ok(Outcome::Declined(error.to_string())),
    };
    let class = solved.class;
    let relation = match solved.form {
        OdeSolutionForm::Explicit(branches) => {
            if branches.is_empty() {
                return Ok(Outcome::Wrong(format!("solved as {class}, with no branch")));
            }
            for branch in branches {
                if let Outcome::Wrong(message) = compare_at_points(branch, t, points(case)?) {
                    return Ok(Outcome::Wrong(format!("solved as {class}: {message}")));
                }
            }
            return Ok(Outcome::Ok);
        }
        OdeSolutionForm::Implicit(relation) => relation,
    };
    let unknown = func("y", t);
    for point in points(case)? {
        let (Some(at), Some(reference)) = (point[0].as_f64(), point[1].as_f64()) else {
            return Err(format!("a malformed point {point}"));
        };
        let values = HashMap::from([(t, at)]);
        let side = |side: Expr| -> Option<f64> {
            let value = Expr::float(reference).ok()?;
            side.subs(unknown, value).ok()?.eval_f64(&values).ok()
        };
        let agrees = match (side(relation.lhs), side(relation.rhs)) {
            (Some(left), Some(right)) => {
                (left - right).abs() <= RELATIVE_TOLERANCE * left.abs().max(right.abs()).max(1.0)
            }
            _ => false,
        };
        if !agrees {
            return Ok(Outcome::Wrong(format!(
                "solved as {class}, the implicit solution {} = {} does not hold with the reference y({at}) = {reference}",
                relation.lhs.to_input(),
                relation.rhs.to_input()
            )));
        }
    }
    Ok(Outcome::Declined(format!(
        "solved as {class} only implicitly, {} = {} (it holds at the reference points)",
        relation.lhs.to_input(),
        relation.rhs.to_input()
    )))
}

fn integrate_case(case: &Value) -> Result<Outcome, String> {
    let x = sym("x");
    let integrand = parse(text(case, "integrand")?, &[])?;
    let must_decline = match text(case, "kind")? {
        "elementary" => false,
        "nonelementary" => true,
        other => return Err(format!("unknown kind {other}")),
    };
    let antiderivative = match integrate(integrand, x) {
        Ok(antiderivative) => antiderivative,
        Err(_) if must_decline => return Ok(Outcome::Ok),
        Err(error) => return Ok(Outcome::Declined(error.to_string())),
    };
    if must_decline {
        return Ok(Outcome::Wrong(format!(
            "an antiderivative {} of an integrand that has no elementary one",
            antiderivative.to_input()
        )));
    }
    // The derivative of the answer must be the integrand at the sample points.
    let derivative = match diff(antiderivative, x) {
        Ok(derivative) => derivative,
        Err(error) => {
            return Ok(Outcome::Wrong(format!(
                "the answer {} cannot be differentiated: {error}",
                antiderivative.to_input()
            )));
        }
    };
    if let Outcome::Wrong(message) = compare_at_points(derivative, x, points(case)?) {
        return Ok(Outcome::Wrong(format!(
            "the derivative of {}: {message}",
            antiderivative.to_input()
        )));
    }
    // The definite integral over the interval must be the quadrature's.
    let interval = case["interval"].as_array().ok_or("no `interval`")?;
    let bound = |index: usize| {
        parse(
            interval
                .get(index)
                .and_then(Value::as_str)
                .ok_or("an interval bound is not text")?,
            &[],
        )
    };
    let (low, high) = (bound(0)?, bound(1)?);
    let definite = match integrate_definite(integrand, x, low, high) {
        Ok(definite) => definite,
        Err(error) => {
            return Ok(Outcome::Declined(format!(
                "the indefinite integral was found, the definite one declined: {error}"
            )));
        }
    };
    let reference = case["definite"].as_f64().ok_or("no `definite` number")?;
    Ok(compare(
        definite,
        &HashMap::new(),
        reference,
        "the definite integral",
    ))
}

fn linsolve_case(case: &Value) -> Result<Outcome, String> {
    let k = sym("k");
    let rows = case["a"]
        .as_array()
        .ok_or("no `a` rows")?
        .iter()
        .map(|row| {
            row.as_array()
                .ok_or("a row is not an array")?
                .iter()
                .map(|entry| parse(entry.as_str().ok_or("an entry is not text")?, &[k]))
                .collect::<Result<Vec<_>, String>>()
        })
        .collect::<Result<Vec<_>, String>>()?;
    let a = Matrix::try_from_rows(rows).map_err(|error| error.to_string())?;
    let b = Matrix::column(
        case["b"]
            .as_array()
            .ok_or("no `b`")?
            .iter()
            .map(|entry| parse(entry.as_str().ok_or("an entry is not text")?, &[k]))
            .collect::<Result<Vec<_>, String>>()?,
    );
    let analysis = match linsolve(&a, &b) {
        Ok(analysis) => analysis,
        Err(error) => return Ok(Outcome::Declined(error.to_string())),
    };
    let expected_ranks = (
        case["rank_a"].as_u64().ok_or("no `rank_a`")? as usize,
        case["rank_augmented"]
            .as_u64()
            .ok_or("no `rank_augmented`")? as usize,
    );
    if (analysis.rank_a, analysis.rank_augmented) != expected_ranks {
        return Ok(Outcome::Wrong(format!(
            "ranks (A, [A | b]) = {:?}, expected {expected_ranks:?}",
            (analysis.rank_a, analysis.rank_augmented)
        )));
    }
    let kind = text(case, "kind")?;
    let found = match &analysis.solution {
        LinSolution::Unique(_) => "unique",
        LinSolution::Infinite { .. } => "infinite",
        LinSolution::None { .. } => "none",
    };
    if found != kind {
        return Ok(Outcome::Wrong(format!(
            "a {found} solution, expected {kind}"
        )));
    }
    let samples = case["points"].as_array().ok_or("no `points`")?;
    for sample in samples {
        let mut values = HashMap::new();
        if let Some(k_value) = sample.get("k").and_then(Value::as_f64) {
            values.insert(k, k_value);
        }
        let residual_of = |x: &Matrix, values: &HashMap<Expr, f64>| -> Result<Vec<f64>, String> {
            let residual = a
                .try_mul(x)
                .and_then(|product| product.try_sub(&b))
                .map_err(|error| error.to_string())?;
            residual
                .entries()
                .iter()
                .map(|entry| entry.eval_f64(values).map_err(|error| error.to_string()))
                .collect()
        };
        let scale = matrix_scale(&a, &values)?.max(matrix_scale(&b, &values)?);
        match &analysis.solution {
            LinSolution::Unique(x) => {
                let expected = sample["x"].as_array().ok_or("no `x` for a unique system")?;
                for (entry, reference) in x.entries().iter().zip(expected) {
                    let reference = reference.as_f64().ok_or("an `x` entry is not a number")?;
                    if let Outcome::Wrong(message) =
                        compare(*entry, &values, reference, "a solution entry")
                    {
                        return Ok(Outcome::Wrong(message));
                    }
                }
            }
            LinSolution::Infinite { .. } => {
                let solution = analysis.solution.parametric().ok_or("no parametric form")?;
                for (index, parameter) in analysis.solution.parameters().into_iter().enumerate() {
                    values.insert(parameter, 0.37 + 0.61 * index as f64);
                }
                let residual = match residual_of(&solution, &values) {
                    Ok(residual) => residual,
                    Err(error) => return Ok(Outcome::Wrong(format!("A·x − b: {error}"))),
                };
                if residual
                    .iter()
                    .any(|entry| entry.abs() > RELATIVE_TOLERANCE * scale)
                {
                    return Ok(Outcome::Wrong(format!(
                        "A·x − b = {residual:?} for x = {} at {values:?}",
                        solution.to_input()
                    )));
                }
            }
            LinSolution::None { certificate, .. } => {
                // y·A = 0 and y·b ≠ 0 at the sample point.
                let y_a = certificate.try_mul(&a).map_err(|error| error.to_string())?;
                let y_b = certificate.try_mul(&b).map_err(|error| error.to_string())?;
                let evaluate = |entries: &[Expr]| -> Result<Vec<f64>, String> {
                    entries
                        .iter()
                        .map(|entry| entry.eval_f64(&values).map_err(|error| error.to_string()))
                        .collect()
                };
                let (y_a, y_b) = match (evaluate(y_a.entries()), evaluate(y_b.entries())) {
                    (Ok(y_a), Ok(y_b)) => (y_a, y_b),
                    (Err(error), _) | (_, Err(error)) => {
                        return Ok(Outcome::Wrong(format!("the certificate: {error}")));
                    }
                };
                let certificate_scale = matrix_scale(certificate, &values)?.max(1.0) * scale;
                if y_a
                    .iter()
                    .any(|entry| entry.abs() > RELATIVE_TOLERANCE * certificate_scale)
                    || y_b[0].abs() <= RELATIVE_TOLERANCE * certificate_scale
                {
                    return Ok(Outcome::Wrong(format!(
                        "the certificate {} gives y·A = {y_a:?}, y·b = {y_b:?}",
                        certificate.to_input()
                    )));
                }
            }
        }
    }
    Ok(Outcome::Ok)
}

/// The case's `matrix`, rows of entries in input form.
fn integer_matrix(case: &Value) -> Result<Matrix, String> {
    let rows = case["matrix"]
        .as_array()
        .ok_or("no `matrix`")?
        .iter()
        .map(|row| {
            row.as_array()
                .ok_or("a row is not an array")?
                .iter()
                .map(|entry| parse(entry.as_str().ok_or("an entry is not text")?, &[]))
                .collect::<Result<Vec<_>, String>>()
        })
        .collect::<Result<Vec<_>, String>>()?;
    Matrix::try_from_rows(rows).map_err(|error| error.to_string())
}

fn eig_case(case: &Value) -> Result<Outcome, String> {
    let a = integer_matrix(case)?;
    let pairs = match a.eigenvectors() {
        Ok(pairs) => pairs,
        Err(error) => return Ok(Outcome::Declined(error.to_string())),
    };
    let no_values = HashMap::new();
    // Every eigenvalue symlab found, as (re, im, multiplicity, eigenvectors, exact).
    let mut found = Vec::new();
    for pair in &pairs {
        let multiplicity = pair.eigenvalue.multiplicity;
        match &pair.eigenvalue.value {
            RootValue::Exact(value) => match value.eval_f64(&no_values) {
                Ok(real) => found.push((real, 0.0, multiplicity, Some(pair), true)),
                Err(error) => {
                    return Ok(Outcome::Wrong(format!(
                        "the eigenvalue {} has no real value: {error}",
                        value.to_input()
                    )));
                }
            },
            RootValue::ConjugatePair {
                real_part,
                imaginary_part,
            } => match (
                real_part.eval_f64(&no_values),
                imaginary_part.eval_f64(&no_values),
            ) {
                (Ok(re), Ok(im)) => {
                    found.push((re, im, multiplicity, None, true));
                    found.push((re, -im, multiplicity, None, true));
                }
                _ => {
                    return Ok(Outcome::Wrong(format!(
                        "the pair {} ± i·{} does not evaluate",
                        real_part.to_input(),
                        imaginary_part.to_input()
                    )));
                }
            },
            RootValue::Numeric { real, imaginary } => {
                found.push((*real, *imaginary, multiplicity, None, false));
            }
        }
    }
    let expected = case["eigenvalues"].as_array().ok_or("no `eigenvalues`")?;
    if found.len() != expected.len() {
        return Ok(Outcome::Wrong(format!(
            "{} distinct eigenvalues, expected {}: {:?}",
            found.len(),
            expected.len(),
            found
                .iter()
                .map(|(re, im, m, _, _)| (re, im, m))
                .collect::<Vec<_>>()
        )));
    }
    let mut used = vec![false; found.len()];
    let mut numeric_where_exact = false;
    for reference in expected {
        let re = reference["re"].as_f64().ok_or("no `re`")?;
        let im = reference["im"].as_f64().ok_or("no `im`")?;
        let multiplicity = reference["multiplicity"]
            .as_u64()
            .ok_or("no `multiplicity`")? as u32;
        let tolerance = RELATIVE_TOLERANCE * re.hypot(im).max(1.0);
        let Some(index) = (0..found.len()).find(|&index| {
            !used[index]
                && (found[index].0 - re).hypot(found[index].1 - im) <= tolerance
                && found[index].2 == multiplicity
        }) else {
            return Ok(Outcome::Wrong(format!(
                "no eigenvalue {re} + {im}i of multiplicity {multiplicity} among {:?}",
                found
                    .iter()
                    .map(|(re, im, m, _, _)| (re, im, m))
                    .collect::<Vec<_>>()
            )));
        };
        used[index] = true;
        let (value, _, _, pair, exact) = found[index];
        numeric_where_exact |= !exact;
        let Some(pair) = pair else { continue };
        // Exact real eigenvalues come with eigenvectors: A·v = λ·v, as many as the geometric
        // multiplicity where the reference knows it.
        if let Some(geometric) = reference["geometric"].as_u64()
            && pair.eigenvectors.len() as u64 != geometric
        {
            return Ok(Outcome::Wrong(format!(
                "{} eigenvectors for {value}, expected {geometric}",
                pair.eigenvectors.len()
            )));
        }
        if pair.eigenvectors.is_empty() {
            return Ok(Outcome::Wrong(format!("no eigenvector for {value}")));
        }
        let RootValue::Exact(lambda) = pair.eigenvalue.value else {
            continue;
        };
        for vector in &pair.eigenvectors {
            let residual = a
                .try_mul(vector)
                .and_then(|product| product.try_sub(&vector.try_scale(lambda)?))
                .map_err(|error| error.to_string())?;
            let size = matrix_scale(vector, &no_values)?;
            for entry in residual.entries() {
                let entry_value = entry
                    .eval_f64(&no_values)
                    .map_err(|error| error.to_string())?;
                if entry_value.abs() > RELATIVE_TOLERANCE * size.max(1.0) * value.abs().max(1.0)
                    || size == 0.0
                {
                    return Ok(Outcome::Wrong(format!(
                        "the eigenvector {} of {} gives A·v − λ·v = {}",
                        vector.to_input(),
                        lambda.to_input(),
                        residual.to_input()
                    )));
                }
            }
        }
    }
    if numeric_where_exact && case["exact"].as_bool() == Some(true) {
        return Ok(Outcome::Declined(
            "right values, but some only numeric where every factor of the characteristic polynomial has degree ≤ 2"
                .into(),
        ));
    }
    Ok(Outcome::Ok)
}

fn expm_case(case: &Value) -> Result<Outcome, String> {
    let t = time();
    let a = integer_matrix(case)?;
    let exponential = match a.expm(t) {
        Ok(exponential) => exponential,
        Err(error) => return Ok(Outcome::Declined(error.to_string())),
    };
    for point in points(case)? {
        let at = point[0].as_f64().ok_or("a time is not a number")?;
        let rows = point[1].as_array().ok_or("no matrix of values")?;
        let values = HashMap::from([(t, at)]);
        for (row_index, row) in rows.iter().enumerate() {
            for (col_index, reference) in row
                .as_array()
                .ok_or("a row is not an array")?
                .iter()
                .enumerate()
            {
                let reference = reference.as_f64().ok_or("an entry is not a number")?;
                let entry = exponential
                    .get(row_index, col_index)
                    .ok_or("the result has the wrong shape")?;
                if let Outcome::Wrong(message) = compare(entry, &values, reference, "an entry") {
                    return Ok(Outcome::Wrong(format!(
                        "at t = {at}, entry ({row_index}, {col_index}): {message}"
                    )));
                }
            }
        }
    }
    Ok(Outcome::Ok)
}

fn limit_case(case: &Value) -> Result<Outcome, String> {
    let x = sym("x");
    let input = parse(text(case, "input")?, &[])?;
    let point = text(case, "point")?;
    let found = match text(case, "approach")? {
        "infinity" => {
            let approach = match point {
                "oo" => Approach::PlusInfinity,
                "-oo" => Approach::MinusInfinity,
                other => return Err(format!("a limit at infinity with the point {other}")),
            };
            limit_directed(input, x, approach)
        }
        approach => {
            let at = parse(point, &[])?;
            match approach {
                "both" => limit(input, x, at),
                "right" => limit_directed(input, x, Approach::Right(at)),
                "left" => limit_directed(input, x, Approach::Left(at)),
                other => return Err(format!("unknown approach {other}")),
            }
        }
    };
    let found = match found {
        Ok(found) => found,
        Err(error) => return Ok(Outcome::Declined(error.to_string())),
    };
    let expected = &case["limit"];
    let matches = match (&found, expected.as_str()) {
        (Limit::PlusInfinity, Some("oo"))
        | (Limit::MinusInfinity, Some("-oo"))
        | (Limit::DoesNotExist, Some("dne")) => true,
        (Limit::Finite(value), None) => {
            let reference = expected
                .as_f64()
                .ok_or("`limit` is neither a word nor a number")?;
            return Ok(compare(*value, &HashMap::new(), reference, "the limit"));
        }
        _ => false,
    };
    Ok(if matches {
        Outcome::Ok
    } else {
        Outcome::Wrong(format!(
            "the limit {}, expected {expected}",
            found.to_latex()
        ))
    })
}

fn taylor_case(case: &Value) -> Result<Outcome, String> {
    let x = sym("x");
    let input = parse(text(case, "input")?, &[])?;
    let point = parse(text(case, "point")?, &[])?;
    let order = case["order"].as_i64().ok_or("no `order`")?;
    let polynomial = match taylor(input, x, point, order) {
        Ok(polynomial) => polynomial,
        Err(error) => return Ok(Outcome::Declined(error.to_string())),
    };
    Ok(compare_at_points(polynomial, x, points(case)?))
}

fn fourier_case(case: &Value) -> Result<Outcome, String> {
    let (x, w) = (sym("x"), sym("w"));
    let input = parse(text(case, "input")?, &[])?;
    let transform = match fourier(input, x, w) {
        Ok(transform) => transform,
        Err(error) => return Ok(Outcome::Declined(error.to_string())),
    };
    for point in points(case)? {
        let (Some(at), Some(real), Some(imaginary)) =
            (point[0].as_f64(), point[1].as_f64(), point[2].as_f64())
        else {
            return Err(format!("a malformed point {point}"));
        };
        let values = HashMap::from([(w, at)]);
        for (part, reference, what) in [
            (transform.real, real, "the real part"),
            (transform.imaginary, imaginary, "the imaginary part"),
        ] {
            if let Outcome::Wrong(message) = compare(part, &values, reference, what) {
                return Ok(Outcome::Wrong(format!("at w = {at}: {message}")));
            }
        }
    }
    Ok(Outcome::Ok)
}

fn ifourier_case(case: &Value) -> Result<Outcome, String> {
    let (x, w) = (sym("x"), sym("w"));
    let transform = FourierTransform::new(
        parse(text(case, "real")?, &[])?,
        parse(text(case, "imaginary")?, &[])?,
    );
    let signal = match ifourier(transform, w, x) {
        Ok(signal) => signal,
        Err(error) => return Ok(Outcome::Declined(error.to_string())),
    };
    Ok(compare_at_points(signal, x, points(case)?))
}

fn polynomial_system_case(case: &Value) -> Result<Outcome, String> {
    let equations = case["equations"]
        .as_array()
        .ok_or("no `equations`")?
        .iter()
        .map(|equation| {
            match parse_with(equation.as_str().ok_or("an equation is not text")?, &[]) {
                Ok(Parsed::Equation(equation)) => Ok(equation),
                _ => Err(format!("{equation} is not an equation")),
            }
        })
        .collect::<Result<Vec<_>, String>>()?;
    let unknowns: Vec<Expr> = case["unknowns"]
        .as_array()
        .ok_or("no `unknowns`")?
        .iter()
        .map(|name| name.as_str().map(sym).ok_or("an unknown is not text"))
        .collect::<Result<_, _>>()?;
    let mut expected: Vec<Vec<f64>> = case["solutions"]
        .as_array()
        .ok_or("no `solutions`")?
        .iter()
        .map(|solution| {
            solution
                .as_array()
                .ok_or("a solution is not a list")?
                .iter()
                .map(|value| value.as_f64().ok_or("a value is not a number"))
                .collect::<Result<Vec<f64>, _>>()
        })
        .collect::<Result<_, _>>()?;
    let system = match solve(&equations, &unknowns) {
        Ok(SolveOutcome::PolynomialSystem(system)) => system,
        Ok(other) => {
            return Ok(Outcome::Declined(format!(
                "not solved as a system: {other:?}"
            )));
        }
        Err(error) => return Ok(Outcome::Declined(error.to_string())),
    };
    let mut found = Vec::new();
    for solution in &system.solutions {
        let mut values = Vec::new();
        for unknown in &unknowns {
            let Some((_, value)) = solution.values.iter().find(|(name, _)| name == unknown) else {
                return Ok(Outcome::Wrong(format!(
                    "a solution without {}",
                    unknown.to_input()
                )));
            };
            match value.eval_f64(&HashMap::new()) {
                Ok(number) => values.push(number),
                Err(error) => {
                    return Ok(Outcome::Wrong(format!(
                        "the value {} does not evaluate: {error}",
                        value.to_input()
                    )));
                }
            }
        }
        found.push(values);
    }
    let close = |a: &[f64], b: &[f64]| {
        a.iter()
            .zip(b)
            .all(|(a, b)| (a - b).abs() <= RELATIVE_TOLERANCE * b.abs().max(1.0))
    };
    // Solutions are compared as sets (a repeated root counts once).
    let mut distinct: Vec<Vec<f64>> = Vec::new();
    for solution in found {
        if !distinct.iter().any(|known| close(known, &solution)) {
            distinct.push(solution);
        }
    }
    expected.dedup_by(|a, b| close(a, b));
    let all_expected_found = expected
        .iter()
        .all(|reference| distinct.iter().any(|solution| close(solution, reference)));
    if all_expected_found && distinct.len() == expected.len() {
        Ok(Outcome::Ok)
    } else {
        Ok(Outcome::Wrong(format!(
            "the real solutions {distinct:?}, the reference {expected:?}"
        )))
    }
}

/// Reading cases and comparing answers, in `differential/helpers.rs`.
#[path = "differential/helpers.rs"]
mod helpers;
use helpers::*;

/// What every test against SymPy's reference files shares, in `support/mod.rs`.
mod support;
use support::{initial_values, parse, parse_equation};
