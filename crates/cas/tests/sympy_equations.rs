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

mod support;

use std::collections::HashMap;

use serde_json::Value;
use support::{
    KnownGap, RELATIVE_TOLERANCE, agree_at_points, cases, check_cases, initial_values, parse,
    parse_equation, points, reference_document, text_field,
};
use symlab_cas::{Expr, InitialValues, OdeCheck, SolveOutcome, dsolve_classified, sym, time};

/// The cases symlab cannot do; every other case must pass.
const KNOWN_GAPS: &[KnownGap] = &[];

const ODES: (&str, &str) = (
    "classified_odes.json",
    include_str!("reference/classified_odes.json"),
);
const SYSTEMS: (&str, &str) = (
    "polynomial_systems.json",
    include_str!("reference/polynomial_systems.json"),
);

#[test]
fn classified_initial_value_problems_agree_with_sympy() {
    run(ODES, 40, check_ode);
}

#[test]
fn polynomial_systems_agree_with_sympy() {
    run(SYSTEMS, 30, check_system);
}

fn run((file, text): (&str, &str), minimum_cases: usize, check: fn(&Value) -> Result<(), String>) {
    let document = reference_document(text);
    check_cases(
        file,
        cases(&document, "cases", minimum_cases),
        KNOWN_GAPS,
        check,
    );
}

fn check_ode(case: &Value) -> Result<(), String> {
    let t = time();
    let equation = parse_equation(text_field(case, "equation"), &[])?;
    let point = parse(text_field(case, "point"), &[])?;
    let initial = initial_values(case, &[])?;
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
    let expected = parse(text_field(case, "sympy"), &[])?;
    agree_at_points(ours, expected, &points(case, &[t])?)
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
        .map(|text| parse_equation(text.as_str().unwrap_or(""), &unknowns))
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
