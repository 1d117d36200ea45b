//! symlab against SymPy: `integrate` of polynomials times powers of logarithms (or times an
//! arctangent) and `expm` of 3×3 to 5×5 matrices, compared with reference results computed by
//! an independent engine.
//!
//! The cases and SymPy's answers are in `tests/reference/log_integrals.json` and
//! `tests/reference/matrix_exponentials.json`, written by
//! `tests/reference/sympy_logarithms_and_exponentials.py` (which records the SymPy version; rerun
//! it to regenerate them). Antiderivatives may differ by a constant, so they are compared through
//! F(x) − F(x₀); matrix exponentials entry by entry. At each sample point the two must agree to
//! |symlab − sympy| ≤ [`RELATIVE_TOLERANCE`]·max(1, |sympy|). Every case must pass.

use std::collections::HashMap;

use serde_json::Value;
use symlab_cas::{Expr, Matrix, Parsed, integrate, parse_with, positive, sym, time};

/// The largest accepted |symlab − sympy| / max(1, |sympy|) at a sample point.
const RELATIVE_TOLERANCE: f64 = 1e-9;

const LOG_INTEGRALS: &str = include_str!("reference/log_integrals.json");
const MATRIX_EXPONENTIALS: &str = include_str!("reference/matrix_exponentials.json");

#[test]
fn antiderivatives_of_polynomials_times_logarithms_agree_with_sympy() {
    let x = sym("x");
    let problems = run(LOG_INTEGRALS, 19, |case, symbols| {
        let integrand = parse(text_field(case, "integrand"), symbols)?;
        let expected = parse(text_field(case, "sympy"), symbols)?;
        let ours = integrate(integrand, x).map_err(|error| error.to_string())?;
        let base = case["base_point"].as_f64().ok_or("no base point")?;
        for values in points(case, symbols)? {
            let mut at_base = values.clone();
            at_base.insert(x, base);
            let difference = |value: Expr| -> Result<f64, String> {
                let at_point = value.eval_f64(&values).map_err(|e| e.to_string())?;
                let at_base_point = value.eval_f64(&at_base).map_err(|e| e.to_string())?;
                Ok(at_point - at_base_point)
            };
            compare(
                difference(ours)?,
                difference(expected)?,
                &format!("{} at {values:?}", ours.to_input()),
            )?;
        }
        Ok(())
    });
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn matrix_exponentials_agree_with_sympy() {
    let t = time();
    let problems = run(MATRIX_EXPONENTIALS, 12, |case, symbols| {
        let matrix = parse_matrix(&case["matrix"], symbols)?;
        let expected = parse_matrix(&case["sympy"], symbols)?;
        let ours = matrix.expm(t).map_err(|error| error.to_string())?;
        for values in points(case, symbols)? {
            for row in 0..matrix.n_rows() {
                for col in 0..matrix.n_cols() {
                    let value = ours[(row, col)]
                        .eval_f64(&values)
                        .map_err(|e| e.to_string())?;
                    let reference = expected[(row, col)]
                        .eval_f64(&values)
                        .map_err(|e| e.to_string())?;
                    compare(
                        value,
                        reference,
                        &format!(
                            "entry ({row}, {col}) = {} at {values:?}",
                            ours[(row, col)].to_input()
                        ),
                    )?;
                }
            }
        }
        Ok(())
    });
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

/// Runs `check` on every case of a reference file and returns the failures, one line each.
fn run(
    text: &str,
    minimum_cases: usize,
    check: impl Fn(&Value, &[Expr]) -> Result<(), String>,
) -> Vec<String> {
    let document: Value = serde_json::from_str(text).expect("the reference file is JSON");
    assert!(document["sympy_version"].is_string(), "the SymPy version");
    let cases = document["cases"].as_array().expect("a `cases` array");
    assert!(
        cases.len() >= minimum_cases,
        "{} cases, fewer than {minimum_cases}",
        cases.len()
    );
    let mut problems = Vec::new();
    for case in cases {
        let name = text_field(case, "name");
        let outcome = parameters(case).and_then(|symbols| check(case, &symbols));
        if let Err(error) = outcome {
            problems.push(format!("{name}: {error}"));
        }
    }
    problems
}

fn compare(value: f64, reference: f64, what: &str) -> Result<(), String> {
    if (value - reference).abs() <= RELATIVE_TOLERANCE * reference.abs().max(1.0) {
        Ok(())
    } else {
        Err(format!("{what}: ours {value}, SymPy's {reference}"))
    }
}

/// The case's parameters as symbols with their assumptions, and the time variable.
fn parameters(case: &Value) -> Result<Vec<Expr>, String> {
    let mut symbols = case["parameters"]
        .as_object()
        .ok_or("no `parameters` object")?
        .iter()
        .map(|(name, assumption)| match assumption.as_str() {
            Some("positive") => Ok(sym(name).assume(positive())),
            _ => Err(format!("unknown assumption {assumption} for {name}")),
        })
        .collect::<Result<Vec<_>, String>>()?;
    symbols.push(time());
    Ok(symbols)
}

/// The sample points of a case, as values of the symbols named in them.
fn points(case: &Value, symbols: &[Expr]) -> Result<Vec<HashMap<Expr, f64>>, String> {
    let points = case["points"].as_array().ok_or("no `points` array")?;
    if points.is_empty() {
        return Err("no sample points".into());
    }
    points
        .iter()
        .map(|point| {
            point
                .as_object()
                .ok_or("a point is not an object")?
                .iter()
                .map(|(name, value)| {
                    let symbol = symbols
                        .iter()
                        .copied()
                        .find(|symbol| symbol.as_symbol().is_some_and(|data| data.name() == name))
                        .unwrap_or_else(|| sym(name));
                    Ok((
                        symbol,
                        value.as_f64().ok_or("a point value is not a number")?,
                    ))
                })
                .collect()
        })
        .collect()
}

fn parse_matrix(rows: &Value, symbols: &[Expr]) -> Result<Matrix, String> {
    let rows = rows
        .as_array()
        .ok_or("a matrix is not an array")?
        .iter()
        .map(|row| {
            row.as_array()
                .ok_or("a row is not an array")?
                .iter()
                .map(|entry| parse(entry.as_str().ok_or("an entry is not text")?, symbols))
                .collect::<Result<Vec<_>, String>>()
        })
        .collect::<Result<Vec<_>, String>>()?;
    Matrix::try_from_rows(rows).map_err(|error| error.to_string())
}

fn parse(text: &str, symbols: &[Expr]) -> Result<Expr, String> {
    match parse_with(text, symbols) {
        Ok(Parsed::Expr(value)) => Ok(value),
        Ok(Parsed::Equation(_)) => Err(format!("{text} is an equation, not an expression")),
        Err(error) => Err(format!("{text} does not parse: {error}")),
    }
}

fn text_field<'a>(case: &'a Value, field: &str) -> &'a str {
    case[field]
        .as_str()
        .unwrap_or_else(|| panic!("a case without the text field `{field}`: {case}"))
}
