//! symlab against SymPy: `laplace`, `ilaplace` and `dsolve_with_initial_values` compared with
//! reference results computed by an independent engine.
//!
//! The cases and SymPy's answers are in `tests/reference/laplace_pairs.json` and
//! `tests/reference/odes.json`, written by `tests/reference/sympy_reference.py` (which records
//! the SymPy version; rerun it to regenerate them). Each case carries its sample points:
//! positive parameters in (0.3, 3.2), t > 0 on both sides of every delay, and s real and above
//! every pole's real part. At each point symlab's result and SymPy's must agree to
//! |symlab − sympy| ≤ [`RELATIVE_TOLERANCE`]·max(1, |sympy|).
//!
//! Nothing is skipped silently: a case symlab cannot do is listed in [`KNOWN_GAPS`] with the
//! reason, every other case must pass, and every listed case must still fail, so that the list
//! stays true as the engine grows.

use std::collections::HashMap;

use serde_json::Value;
use symlab_cas::{
    Expr, OdeCheck, Parsed, dsolve_with_initial_values, ilaplace, laplace, parse_with, positive,
    sym, time,
};

/// The largest accepted |symlab − sympy| / max(1, |sympy|) at a sample point.
const RELATIVE_TOLERANCE: f64 = 1e-9;

/// A case symlab does not do yet: it must fail, with an error containing `fails_with`.
struct KnownGap {
    file: &'static str,
    case: &'static str,
    reason: &'static str,
    fails_with: &'static str,
}

/// The cases symlab cannot do; every other case must pass.
/// (Empty at the moment: every reference case passes. A new gap goes here with its reason.)
const KNOWN_GAPS: &[KnownGap] = &[];

const LAPLACE_PAIRS: (&str, &str) = (
    "laplace_pairs.json",
    include_str!("reference/laplace_pairs.json"),
);
const ODES: (&str, &str) = ("odes.json", include_str!("reference/odes.json"));

#[test]
fn laplace_pairs_agree_with_sympy() {
    run(LAPLACE_PAIRS, 39);
}

#[test]
fn initial_value_problems_agree_with_sympy() {
    run(ODES, 22);
}

/// Checks every case of one reference file against [`KNOWN_GAPS`].
fn run((file, text): (&str, &str), minimum_cases: usize) {
    let document: Value = serde_json::from_str(text).expect("the reference file is JSON");
    assert!(
        document["sympy_version"].is_string(),
        "{file} records the SymPy version"
    );
    let cases = document["cases"].as_array().expect("a `cases` array");
    assert!(
        cases.len() >= minimum_cases,
        "{file} has {} cases, fewer than {minimum_cases}",
        cases.len()
    );
    let names: Vec<&str> = cases.iter().map(|case| text_field(case, "name")).collect();
    let mut problems = Vec::new();
    for (index, name) in names.iter().enumerate() {
        if names[..index].contains(name) {
            problems.push(format!("the case name {name} occurs twice"));
        }
    }
    for gap in KNOWN_GAPS {
        if gap.file == file && !names.contains(&gap.case) {
            problems.push(format!(
                "KNOWN_GAPS names {}, which {file} does not have",
                gap.case
            ));
        }
    }
    for (case, name) in cases.iter().zip(&names) {
        let gap = KNOWN_GAPS
            .iter()
            .find(|gap| gap.file == file && gap.case == *name);
        match (check(file, case), gap) {
            (Ok(()), None) => {}
            (Err(error), Some(gap)) if error.contains(gap.fails_with) => {}
            (Err(error), None) => problems.push(format!("{name}: {error}")),
            (Err(error), Some(gap)) => problems.push(format!(
                "{name} (a known gap: {}) fails differently now: {error}",
                gap.reason
            )),
            (Ok(()), Some(gap)) => problems.push(format!(
                "{name} passes now: remove it from KNOWN_GAPS (listed because: {})",
                gap.reason
            )),
        }
    }
    assert!(
        problems.is_empty(),
        "{file}: {} of {} cases disagree with KNOWN_GAPS:\n{}",
        problems.len(),
        cases.len(),
        problems.join("\n")
    );
}

/// Runs one case through symlab and compares with SymPy at the case's sample points.
fn check(file: &str, case: &Value) -> Result<(), String> {
    let t = time();
    let s = sym("s");
    let symbols = parameters(case)?;
    let expected = parse(text_field(case, "sympy"), &symbols)?;
    let ours = if file == ODES.0 {
        let Parsed::Equation(equation) = parse_with(text_field(case, "equation"), &symbols)
            .map_err(|error| format!("the equation does not parse: {error}"))?
        else {
            return Err("the equation has no `=`".into());
        };
        let initial = case["initial"]
            .as_array()
            .ok_or("no `initial` array")?
            .iter()
            .map(|pair| {
                let order = pair[0].as_u64().ok_or("an initial order is not a number")?;
                let value = parse(
                    pair[1].as_str().ok_or("an initial value is not text")?,
                    &symbols,
                )?;
                Ok((order as u32, value))
            })
            .collect::<Result<Vec<_>, String>>()?;
        let solution = dsolve_with_initial_values(&equation, "y", t, &initial)
            .map_err(|error| error.to_string())?;
        if let OdeCheck::Failed { residual } = solution.check {
            return Err(format!("dsolve's own check failed: residual {residual}"));
        }
        solution.solution
    } else {
        let input = parse(text_field(case, "input"), &symbols)?;
        match text_field(case, "direction") {
            "forward" => laplace(input, t, s),
            "inverse" => ilaplace(input, s, t),
            other => return Err(format!("unknown direction {other}")),
        }
        .map_err(|error| error.to_string())?
    };
    let points = case["points"].as_array().ok_or("no `points` array")?;
    if points.is_empty() {
        return Err("no sample points".into());
    }
    for point in points {
        let values = point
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
            .collect::<Result<HashMap<Expr, f64>, String>>()?;
        let reference = expected
            .eval_f64(&values)
            .map_err(|error| format!("SymPy's result does not evaluate at {point}: {error}"))?;
        let value = ours
            .eval_f64(&values)
            .map_err(|error| format!("our result {} at {point}: {error}", ours.to_input()))?;
        if (value - reference).abs() > RELATIVE_TOLERANCE * reference.abs().max(1.0) {
            return Err(format!(
                "at {point}: ours {} = {value}, SymPy's {} = {reference}",
                ours.to_input(),
                expected.to_input()
            ));
        }
    }
    Ok(())
}

/// The case's parameters as symbols with their assumptions.
fn parameters(case: &Value) -> Result<Vec<Expr>, String> {
    case["parameters"]
        .as_object()
        .ok_or("no `parameters` object")?
        .iter()
        .map(|(name, assumption)| match assumption.as_str() {
            Some("positive") => Ok(sym(name).assume(positive())),
            _ => Err(format!("unknown assumption {assumption} for {name}")),
        })
        .collect()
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
