//! symlab against SymPy: `dsolve_classified` on first-order and Euler–Cauchy initial value
//! problems, and `solve` on polynomial systems, compared with reference results computed by an
//! independent engine.
//!
//! The cases and SymPy's answers are in `tests/reference/classified_odes.json` and
//! `tests/reference/polynomial_systems.json`, written by `tests/reference/sympy_equations.py`
//! (which records the SymPy version; rerun it to regenerate them). An ODE must be solved as the
//! class the case names, check itself, and agree with SymPy's solution at the case's points
//! (where SymPy's solution is real) to |symlab − sympy| ≤ [`RELATIVE_TOLERANCE`]·max(1, |sympy|).
//! A polynomial system must have exactly SymPy's real solutions, to the same tolerance, each
//! verified by substitution.
//!
//! Nothing is skipped silently: a case symlab cannot do is listed in [`KNOWN_GAPS`] with the
//! reason, every other case must pass, and every listed case must still fail.

use std::collections::HashMap;

use serde_json::Value;
use symlab_cas::{
    Expr, InitialValues, OdeCheck, Parsed, SolveOutcome, dsolve_classified, parse_with, sym, time,
};

/// The largest accepted |symlab − sympy| / max(1, |sympy|).
const RELATIVE_TOLERANCE: f64 = 1e-9;

/// A case symlab does not do yet: it must fail, with an error containing `fails_with`.
struct KnownGap {
    case: &'static str,
    reason: &'static str,
    fails_with: &'static str,
}

/// The cases symlab cannot do; every other case must pass.
const KNOWN_GAPS: &[KnownGap] = &[];

const ODES: &str = include_str!("reference/classified_odes.json");
const SYSTEMS: &str = include_str!("reference/polynomial_systems.json");

#[test]
fn classified_initial_value_problems_agree_with_sympy() {
    run(ODES, 40, check_ode);
}

#[test]
fn polynomial_systems_agree_with_sympy() {
    run(SYSTEMS, 30, check_system);
}

fn run(text: &str, minimum_cases: usize, check: fn(&Value) -> Result<(), String>) {
    let document: Value = serde_json::from_str(text).expect("the reference file is JSON");
    assert!(document["sympy_version"].is_string());
    let cases = document["cases"].as_array().expect("a `cases` array");
    assert!(
        cases.len() >= minimum_cases,
        "{} cases, fewer than {minimum_cases}",
        cases.len()
    );
    let mut problems = Vec::new();
    for case in cases {
        let name = text_field(case, "name");
        let gap = KNOWN_GAPS.iter().find(|gap| gap.case == name);
        match (check(case), gap) {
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
        "{} of {} cases disagree:\n{}",
        problems.len(),
        cases.len(),
        problems.join("\n")
    );
}

fn check_ode(case: &Value) -> Result<(), String> {
    let t = time();
    let Parsed::Equation(equation) = parse_with(text_field(case, "equation"), &[])
        .map_err(|error| format!("the equation does not parse: {error}"))?
    else {
        return Err("the equation has no `=`".into());
    };
    let point = parse(text_field(case, "point"))?;
    let initial = case["initial"]
        .as_array()
        .ok_or("no `initial` array")?
        .iter()
        .map(|pair| {
            let order = pair[0].as_u64().ok_or("an initial order is not a number")?;
            let value = parse(pair[1].as_str().ok_or("an initial value is not text")?)?;
            Ok((order as u32, value))
        })
        .collect::<Result<Vec<_>, String>>()?;
    let solved = dsolve_classified(&equation, "y", t, &InitialValues::at(point, &initial))
        .map_err(|error| error.to_string())?;
    let class = format!("{:?}", solved.class);
    if class != text_field(case, "class") {
        return Err(format!(
            "solved as {class}, expected {}",
            text_field(case, "class")
        ));
    }
    if let OdeCheck::Failed { residual } = &solved.check {
        return Err(format!(
            "the solution's own check failed: residual {residual}"
        ));
    }
    let ours = solved
        .solution()
        .ok_or_else(|| format!("not one explicit solution: {:?}", solved.form))?;
    let expected = parse(text_field(case, "sympy"))?;
    for sample in case["points"].as_array().ok_or("no `points` array")? {
        let at = sample["t"].as_f64().ok_or("a point without t")?;
        let values = HashMap::from([(t, at)]);
        let reference = expected
            .eval_f64(&values)
            .map_err(|error| format!("SymPy's result at t = {at}: {error}"))?;
        let value = ours
            .eval_f64(&values)
            .map_err(|error| format!("our result {} at t = {at}: {error}", ours.to_input()))?;
        if (value - reference).abs() > RELATIVE_TOLERANCE * reference.abs().max(1.0) {
            return Err(format!(
                "at t = {at}: ours {} = {value}, SymPy's {} = {reference}",
                ours.to_input(),
                expected.to_input()
            ));
        }
    }
    Ok(())
}

fn check_system(case: &Value) -> Result<(), String> {
    let unknowns: Vec<Expr> = case["unknowns"]
        .as_array()
        .ok_or("no `unknowns`")?
        .iter()
        .map(|name| name.as_str().map(sym).ok_or("an unknown is not text"))
        .collect::<Result<_, _>>()?;
    let equations = case["equations"]
        .as_array()
        .ok_or("no `equations`")?
        .iter()
        .map(
            |text| match parse_with(text.as_str().unwrap_or(""), &unknowns) {
                Ok(Parsed::Equation(equation)) => Ok(equation),
                other => Err(format!("{text} is not an equation: {other:?}")),
            },
        )
        .collect::<Result<Vec<_>, String>>()?;
    let outcome = symlab_cas::solve(&equations, &unknowns).map_err(|error| error.to_string())?;
    let SolveOutcome::PolynomialSystem(system) = &outcome else {
        return Err(format!("not solved as a polynomial system: {outcome:?}"));
    };
    let no_values = HashMap::new();
    let mut ours = Vec::new();
    for solution in &system.solutions {
        if !solution.verification.holds() {
            return Err(format!(
                "a solution fails its substitution check: {solution:?}"
            ));
        }
        let values = solution
            .values
            .iter()
            .map(|(_, value)| {
                value
                    .eval_f64(&no_values)
                    .map_err(|error| format!("{}: {error}", value.to_input()))
            })
            .collect::<Result<Vec<f64>, String>>()?;
        ours.push(values);
    }
    ours.sort_by(|a, b| a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal));
    let expected: Vec<Vec<f64>> = case["real_solutions"]
        .as_array()
        .ok_or("no `real_solutions`")?
        .iter()
        .map(|row| {
            row.as_array()
                .map(|values| values.iter().filter_map(Value::as_f64).collect())
                .ok_or("a solution is not an array")
        })
        .collect::<Result<_, _>>()?;
    let close = |a: f64, b: f64| (a - b).abs() <= RELATIVE_TOLERANCE * b.abs().max(1.0);
    let same = ours.len() == expected.len()
        && ours.iter().zip(&expected).all(|(mine, theirs)| {
            mine.len() == theirs.len() && mine.iter().zip(theirs).all(|(a, b)| close(*a, *b))
        });
    if !same {
        return Err(format!("ours {ours:?}, SymPy's {expected:?}"));
    }
    Ok(())
}

fn parse(text: &str) -> Result<Expr, String> {
    match parse_with(text, &[]) {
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
