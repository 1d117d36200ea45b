//! What the tests against SymPy's reference files share: reading a file a script in
//! `tests/reference/` wrote, running every case against the file's list of known gaps, and
//! reading a case's fields, symbols, expressions and sample points.
//!
//! Invariant of [`check_cases`]: nothing is skipped silently. A case listed as a known gap must
//! still fail (with the error it names), every other case must pass, a gap must name a case
//! that exists, and case names are unique; every problem is reported at once.
//!
//! Each test file uses the part it needs.
#![allow(dead_code)]

use std::collections::HashMap;

use serde_json::Value;
use symlab_cas::{Equation, Expr, Parsed, parse_with, positive, sym};

/// The largest accepted |symlab − sympy| / max(1, |sympy|) at a sample point.
pub const RELATIVE_TOLERANCE: f64 = 1e-9;

/// A case symlab does not do yet: it must fail, with an error containing `fails_with` (any
/// error if that is empty).
pub struct KnownGap {
    /// The file or section the case is in, as passed to [`check_cases`].
    pub group: &'static str,
    /// The case's `name`.
    pub case: &'static str,
    /// Why symlab fails it.
    pub reason: &'static str,
    /// A part of the error it must fail with.
    pub fails_with: &'static str,
}

/// The JSON document of a reference file, which must record the SymPy version it was made with.
pub fn reference_document(text: &str) -> Value {
    let document: Value = serde_json::from_str(text).expect("the reference file is JSON");
    assert!(
        document["sympy_version"].is_string(),
        "the reference file records the SymPy version"
    );
    document
}

/// The array `key` of a reference document (`"cases"`, or a section's name), with at least
/// `minimum_cases` entries.
pub fn cases<'a>(document: &'a Value, key: &str, minimum_cases: usize) -> &'a [Value] {
    let cases = document[key]
        .as_array()
        .unwrap_or_else(|| panic!("no `{key}` array in the reference file"));
    assert!(
        cases.len() >= minimum_cases,
        "{key}: {} cases, fewer than {minimum_cases}",
        cases.len()
    );
    cases
}

/// Runs `check` on every case of `group` and panics with every problem found (see the module
/// documentation for what counts as one).
pub fn check_cases(
    group: &str,
    cases: &[Value],
    known_gaps: &[KnownGap],
    mut check: impl FnMut(&Value) -> Result<(), String>,
) {
    let names: Vec<&str> = cases.iter().map(|case| text_field(case, "name")).collect();
    let gaps: Vec<&KnownGap> = known_gaps.iter().filter(|gap| gap.group == group).collect();
    let mut problems = Vec::new();
    for (index, name) in names.iter().enumerate() {
        if names[..index].contains(name) {
            problems.push(format!("the case name {name} occurs twice"));
        }
    }
    for gap in &gaps {
        if !names.contains(&gap.case) {
            problems.push(format!(
                "the known gap {group}/{} is not a case of {group}",
                gap.case
            ));
        }
    }
    for (case, name) in cases.iter().zip(&names) {
        let gap = gaps.iter().find(|gap| gap.case == *name);
        match (check(case), gap) {
            (Ok(()), None) => {}
            (Err(error), Some(gap)) if error.contains(gap.fails_with) => {}
            (Err(error), None) => problems.push(format!("{group}/{name}: {error}")),
            (Err(error), Some(gap)) => problems.push(format!(
                "{group}/{name} (a known gap: {}) fails differently now: {error}",
                gap.reason
            )),
            (Ok(()), Some(gap)) => problems.push(format!(
                "{group}/{name} passes now: remove it from the known gaps (listed because: {})",
                gap.reason
            )),
        }
    }
    assert!(
        problems.is_empty(),
        "{group}: {} of {} cases disagree:\n{}",
        problems.len(),
        cases.len(),
        problems.join("\n")
    );
}

/// The text field `field` of a case (a case without it is a broken reference file).
pub fn text_field<'a>(case: &'a Value, field: &str) -> &'a str {
    case[field]
        .as_str()
        .unwrap_or_else(|| panic!("a case without the text field `{field}`: {case}"))
}

/// `text` in the input syntax, with `symbols` standing for the names they carry.
pub fn parse(text: &str, symbols: &[Expr]) -> Result<Expr, String> {
    match parse_with(text, symbols) {
        Ok(Parsed::Expr(value)) => Ok(value),
        Ok(Parsed::Equation(_)) => Err(format!("{text} is an equation, not an expression")),
        Err(error) => Err(format!("{text} does not parse: {error}")),
    }
}

/// `text`, an equation `lhs = rhs` in the input syntax.
pub fn parse_equation(text: &str, symbols: &[Expr]) -> Result<Equation, String> {
    match parse_with(text, symbols) {
        Ok(Parsed::Equation(equation)) => Ok(equation),
        Ok(Parsed::Expr(_)) => Err(format!("{text} has no `=`")),
        Err(error) => Err(format!("the equation {text} does not parse: {error}")),
    }
}

/// The case's `initial` array of `[order, value]` pairs: y⁽ᵒʳᵈᵉʳ⁾ at the initial point.
pub fn initial_values(case: &Value, symbols: &[Expr]) -> Result<Vec<(u32, Expr)>, String> {
    case["initial"]
        .as_array()
        .ok_or("no `initial` array")?
        .iter()
        .map(|pair| {
            let order = pair[0].as_u64().ok_or("an initial order is not a number")?;
            let order = u32::try_from(order).map_err(|_| "an initial order is too large")?;
            let value = parse(
                pair[1].as_str().ok_or("an initial value is not text")?,
                symbols,
            )?;
            Ok((order, value))
        })
        .collect()
}

/// The case's `parameters` object (name → assumption) as symbols with their assumptions.
pub fn parameters(case: &Value) -> Result<Vec<Expr>, String> {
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

/// The case's `points` (objects of name → number) as values of `symbols`, or of plain
/// symbols for names not among them; at least one.
pub fn points(case: &Value, symbols: &[Expr]) -> Result<Vec<HashMap<Expr, f64>>, String> {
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

/// `Ok(())` if `value` agrees with SymPy's `reference` to [`RELATIVE_TOLERANCE`]; the error
/// names `what` was compared.
pub fn compare(value: f64, reference: f64, what: &str) -> Result<(), String> {
    if (value - reference).abs() <= RELATIVE_TOLERANCE * reference.abs().max(1.0) {
        Ok(())
    } else {
        Err(format!("{what}: ours {value}, SymPy's {reference}"))
    }
}

/// `Ok(())` if `ours` and SymPy's `expected` agree at every point (see [`compare`]).
pub fn agree_at_points(
    ours: Expr,
    expected: Expr,
    points: &[HashMap<Expr, f64>],
) -> Result<(), String> {
    for values in points {
        let reference = expected
            .eval_f64(values)
            .map_err(|error| format!("SymPy's result does not evaluate at {values:?}: {error}"))?;
        let value = ours
            .eval_f64(values)
            .map_err(|error| format!("our result {} at {values:?}: {error}", ours.to_input()))?;
        compare(
            value,
            reference,
            &format!(
                "at {values:?}, {} against SymPy's {}",
                ours.to_input(),
                expected.to_input()
            ),
        )?;
    }
    Ok(())
}
