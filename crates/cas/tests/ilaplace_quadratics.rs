//! `ilaplace` of rational functions with irreducible quadratic factors (A·s + B)/((s + a)² + b²)^k,
//! alone and next to real poles, repeated poles and other quadratics, against two independent
//! references: SymPy's `inverse_laplace_transform` and mpmath's numeric inversion by Talbot's
//! method, both in `tests/reference/ilaplace_quadratics.json`, written by
//! `tests/reference/ilaplace_quadratics_reference.py` (which records the pinned versions).
//!
//! At every sample point symlab's result must agree with the Talbot value (and with SymPy's
//! expression where the file has one) to `RELATIVE_TOLERANCE`·max(1, |reference|) (10⁻⁹,
//! `support/mod.rs`), and the result must carry the check it passed.

mod support;

use std::collections::HashMap;

use serde_json::Value;
use support::{RELATIVE_TOLERANCE, cases, check_cases, parse, reference_document};
use symlab_cas::{Check, CheckMethod, Expr, ilaplace_verified, positive, sym, time};

const REFERENCE: &str = include_str!("reference/ilaplace_quadratics.json");

#[test]
fn inverse_transforms_with_quadratic_factors_agree_with_sympy_and_talbot() {
    let document = reference_document(REFERENCE);
    assert!(document["mpmath_version"].is_string(), "the mpmath version");
    check_cases(
        "ilaplace_quadratics.json",
        cases(&document, "cases", 19),
        &[],
        check,
    );
}

fn check(case: &Value) -> Result<(), String> {
    let (s, t) = (sym("s"), time());
    let symbols: Vec<Expr> = case["parameters"]
        .as_object()
        .ok_or("no `parameters` object")?
        .keys()
        .map(|name| sym(name).assume(positive()))
        .collect();
    let input = parse(case["input"].as_str().ok_or("no input")?, &symbols)?;
    let sympy = match case["sympy"].as_str() {
        Some(text) => Some(parse(text, &symbols)?),
        None => None,
    };
    let ours = ilaplace_verified(input, s, t).map_err(|error| error.to_string())?;
    // The inverse is confirmed by transforming it forward again, and the residual L{f} − F
    // of a rational image reduces to 0 in the rational normal form, without sampling.
    let exact = Check::Exact {
        method: CheckMethod::ForwardTransform,
    };
    if ours.check != exact {
        return Err(format!("the check reads {}", ours.check));
    }
    for point in case["points"].as_array().ok_or("no `points` array")? {
        let mut values: HashMap<Expr, f64> = HashMap::new();
        let mut talbot = None;
        for (name, value) in point.as_object().ok_or("a point is not an object")? {
            if name == "talbot" {
                let text = value.as_str().ok_or("a Talbot value is not text")?;
                talbot = Some(text.parse::<f64>().map_err(|error| error.to_string())?);
                continue;
            }
            let symbol = symbols
                .iter()
                .copied()
                .find(|symbol| symbol.as_symbol().is_some_and(|data| data.name() == name))
                .unwrap_or_else(|| sym(name));
            values.insert(
                symbol,
                value.as_f64().ok_or("a point value is not a number")?,
            );
        }
        let value = ours
            .value
            .eval_f64(&values)
            .map_err(|error| format!("our result at {point}: {error}"))?;
        let talbot = talbot.ok_or("a point without a Talbot value")?;
        let mut references = vec![("Talbot", talbot)];
        if let Some(sympy) = sympy {
            let reference = sympy
                .eval_f64(&values)
                .map_err(|error| format!("SymPy's result at {point}: {error}"))?;
            references.push(("SymPy", reference));
        }
        for (source, reference) in references {
            if (value - reference).abs() > RELATIVE_TOLERANCE * reference.abs().max(1.0) {
                return Err(format!(
                    "at {point}: ours {} = {value}, {source} {reference}",
                    ours.value.to_input()
                ));
            }
        }
    }
    Ok(())
}
