//! symlab against SymPy: `laplace`, `ilaplace` and `dsolve_with_initial_values` compared with
//! reference results computed by an independent engine.
//!
//! The cases and SymPy's answers are in `tests/reference/laplace_pairs.json` and
//! `tests/reference/odes.json`, written by `tests/reference/sympy_reference.py` (which records
//! the SymPy version; rerun it to regenerate them). Each case carries its sample points:
//! positive parameters in (0.3, 3.2), t > 0 on both sides of every delay, and s real and above
//! every pole's real part. At each point symlab's result and SymPy's must agree to
//! |symlab − sympy| ≤ `RELATIVE_TOLERANCE`·max(1, |sympy|) (10⁻⁹, `support/mod.rs`).
//!
//! Nothing is skipped silently: a case symlab cannot do is listed in [`KNOWN_GAPS`] with the
//! reason, every other case must pass, and every listed case must still fail, so that the list
//! stays true as the engine grows.

mod support;

use serde_json::Value;
use support::{
    KnownGap, agree_at_points, cases, check_cases, initial_values, parameters, parse,
    parse_equation, points, reference_document, text_field,
};
use symlab_cas::{OdeCheck, dsolve_with_initial_values, ilaplace, laplace, sym, time};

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
    let document = reference_document(text);
    check_cases(
        file,
        cases(&document, "cases", minimum_cases),
        KNOWN_GAPS,
        |case| check(file, case),
    );
}

/// Runs one case through symlab and compares with SymPy at the case's sample points.
fn check(file: &str, case: &Value) -> Result<(), String> {
    let t = time();
    let s = sym("s");
    let symbols = parameters(case)?;
    let expected = parse(text_field(case, "sympy"), &symbols)?;
    let ours = if file == ODES.0 {
        let equation = parse_equation(text_field(case, "equation"), &symbols)?;
        let initial = initial_values(case, &symbols)?;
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
    agree_at_points(ours, expected, &points(case, &symbols)?)
}
