//! symlab against SymPy: `taylor`, `series`, `limit`/`limit_directed`, `gradient`, `hessian`,
//! `divergence`, `curl`, `coeffs`, `numden` and `rewrite` compared with reference results
//! computed by an independent engine, `vpa` digit for digit against mpmath, and `ztrans` against
//! SymPy's sums Σ f(n)·z⁻ⁿ with `iztrans` of each image against the sequence's first values.
//!
//! The cases and SymPy's answers are in `tests/reference/calculus.json`, written by
//! `tests/reference/calculus_reference.py` (which records the SymPy and mpmath versions; rerun it
//! to regenerate the file). Results must agree exactly: a difference the engine's `is_zero`
//! proves to vanish, or, for `rewrite`, the identical canonical expression.
//!
//! Nothing is skipped silently: a case symlab cannot do is listed in [`KNOWN_GAPS`] with the
//! reason, every other case must pass, and every listed case must still fail, so that the list
//! stays true as the engine grows.

mod support;

use serde_json::Value;
use support::{KnownGap, cases, check_cases, parse, reference_document, text_field};
use symlab_cas::{
    Approach, Expr, Limit, RewriteTarget, ZeroTest, coeffs, coeffs_with_terms, curl, divergence,
    gradient, hessian, is_zero, iztrans, limit, limit_directed, numden, positive, rewrite, series,
    sym, taylor, vpa, ztrans,
};

/// The cases symlab cannot do; every other case must pass.
const KNOWN_GAPS: &[KnownGap] = &[
    KnownGap {
        group: "ztrans",
        case: "sin_1",
        reason: "iztrans declines: ilaplace cannot tell the sign of cos(1)² − 1, so the poles come \
                 out with √−1 and its own check cannot evaluate the result at real sample points",
        fails_with: "",
    },
    KnownGap {
        group: "ztrans",
        case: "cos_2",
        reason: "iztrans declines: ilaplace cannot tell the sign of cos(2)² − 1, so the poles come \
                 out as cos 2 ± √−1·|sin 2| and the values cannot be proved equal",
        fails_with: "",
    },
    KnownGap {
        group: "ztrans",
        case: "damped_cos",
        reason: "iztrans declines: as for cos_2, the sign of cos(1)² − 1 is not known to ilaplace",
        fails_with: "",
    },
    KnownGap {
        group: "ztrans",
        case: "damped_sin",
        reason: "iztrans declines: as for cos_2, the sign of cos(2)² − 1 is not known to ilaplace",
        fails_with: "",
    },
];

const REFERENCE: &str = include_str!("reference/calculus.json");

fn symbols() -> [Expr; 4] {
    [sym("x"), sym("y"), sym("z"), sym("a").assume(positive())]
}

fn read(text: &str) -> Expr {
    parse(text, &symbols()).unwrap_or_else(|error| panic!("{error}"))
}

fn texts(value: &Value) -> Vec<&str> {
    value
        .as_array()
        .unwrap_or_else(|| panic!("{value} is not a list"))
        .iter()
        .map(|entry| {
            entry
                .as_str()
                .unwrap_or_else(|| panic!("{entry} is not text"))
        })
        .collect()
}

/// `Ok(())` if `mine` and `expected` are proved equal.
fn same(mine: Expr, expected: Expr) -> Result<(), String> {
    match is_zero(mine - expected) {
        ZeroTest::Proved(true) => Ok(()),
        outcome => Err(format!(
            "got {mine:?}, SymPy has {expected:?} (difference: {outcome:?})"
        )),
    }
}

fn same_lists(mine: &[Expr], expected: &[&str]) -> Result<(), String> {
    if mine.len() != expected.len() {
        return Err(format!("got {mine:?}, SymPy has {expected:?}"));
    }
    for (&entry, &reference) in mine.iter().zip(expected) {
        same(entry, read(reference))?;
    }
    Ok(())
}

fn point_of(text: &str, direction: &str) -> Approach {
    match (text, direction) {
        ("oo", _) => Approach::PlusInfinity,
        ("-oo", _) => Approach::MinusInfinity,
        (value, "+") => Approach::Right(read(value)),
        (value, _) => Approach::Left(read(value)),
    }
}

fn run_case(section: &str, case: &Value) -> Result<(), String> {
    let [x, y, z, _] = symbols();
    let variables = [x, y, z];
    let order = || case["order"].as_i64().unwrap_or_default();
    match section {
        "taylor" => {
            let mine = taylor(
                read(text_field(case, "f")),
                x,
                read(text_field(case, "point")),
                order(),
            )
            .map_err(|error| error.to_string())?;
            same(mine, read(text_field(case, "expected")))
        }
        "series" => {
            let mine = series(
                read(text_field(case, "f")),
                x,
                read(text_field(case, "point")),
                order(),
            )
            .map_err(|error| error.to_string())?;
            same(mine.polynomial, read(text_field(case, "expected")))
        }
        "limit" => {
            let f = read(text_field(case, "f"));
            let (point, direction) = (text_field(case, "point"), text_field(case, "direction"));
            let mine = if direction == "+-" {
                limit(f, x, read(point))
            } else {
                limit_directed(f, x, point_of(point, direction))
            }
            .map_err(|error| error.to_string())?;
            match (text_field(case, "expected"), mine) {
                ("oo", Limit::PlusInfinity)
                | ("-oo", Limit::MinusInfinity)
                | ("dne", Limit::DoesNotExist) => Ok(()),
                (expected, Limit::Finite(value)) if !["oo", "-oo", "dne"].contains(&expected) => {
                    same(value, read(expected))
                }
                (expected, mine) => Err(format!("got {mine}, SymPy has {expected}")),
            }
        }
        "gradient" => {
            let mine =
                gradient(read(text_field(case, "f")), &variables).map_err(|e| e.to_string())?;
            same_lists(mine.entries(), &texts(&case["expected"]))
        }
        "hessian" => {
            let mine =
                hessian(read(text_field(case, "f")), &variables).map_err(|e| e.to_string())?;
            let rows = case["expected"].as_array().ok_or("no rows")?;
            let expected: Vec<&str> = rows.iter().flat_map(texts).collect();
            same_lists(mine.entries(), &expected)
        }
        "divergence" => {
            let field: Vec<Expr> = texts(&case["field"]).into_iter().map(read).collect();
            let mine = divergence(&field, &variables).map_err(|e| e.to_string())?;
            same(mine, read(text_field(case, "expected")))
        }
        "curl" => {
            let field: Vec<Expr> = texts(&case["field"]).into_iter().map(read).collect();
            let mine = curl(&field, &variables).map_err(|e| e.to_string())?;
            same_lists(mine.entries(), &texts(&case["expected"]))
        }
        "coeffs" => {
            let p = read(text_field(case, "p"));
            let mine = coeffs(p, x).map_err(|e| e.to_string())?;
            same_lists(&mine, &texts(&case["expected"]))?;
            let mut terms: Vec<Expr> = coeffs_with_terms(p, x)
                .map_err(|e| e.to_string())?
                .into_iter()
                .map(|(_, term)| term)
                .collect();
            terms.reverse();
            let degrees: Vec<Expr> = case["degrees"]
                .as_array()
                .ok_or("no degrees")?
                .iter()
                .map(|degree| x.pow(Expr::from(degree.as_i64().unwrap_or(-1))))
                .collect();
            if terms == degrees {
                Ok(())
            } else {
                Err(format!("terms {terms:?}, SymPy has {degrees:?}"))
            }
        }
        "numden" => {
            let (numerator, denominator) =
                numden(read(text_field(case, "f"))).map_err(|e| e.to_string())?;
            same_lists(&[numerator, denominator], &texts(&case["expected"]))
        }
        "rewrite_sincos" | "rewrite_tan" => {
            let target = if section == "rewrite_tan" {
                RewriteTarget::Tan
            } else {
                RewriteTarget::SinCos
            };
            let mine = rewrite(read(text_field(case, "f")), target).map_err(|e| e.to_string())?;
            let expected = read(text_field(case, "expected"));
            if mine == expected {
                Ok(())
            } else {
                Err(format!("got {mine:?}, SymPy has {expected:?}"))
            }
        }
        "vpa" => {
            let digits = case["digits"].as_u64().unwrap_or_default() as usize;
            let mine = vpa(read(text_field(case, "f")), digits).map_err(|e| e.to_string())?;
            let expected = text_field(case, "expected");
            if mine.to_scientific() == expected {
                Ok(())
            } else {
                Err(format!(
                    "got {}, mpmath has {expected}",
                    mine.to_scientific()
                ))
            }
        }
        "ztrans" => {
            let [n, z] = [sym("n"), sym("z")];
            let f = read(text_field(case, "f"));
            let image = read(text_field(case, "expected"));
            let mine = ztrans(f, n, z).map_err(|e| format!("ztrans: {e}"))?;
            same(mine, image).map_err(|e| format!("ztrans: {e}"))?;
            // The inverse, compared with SymPy's values f(0), …, f(11).
            let back = iztrans(image, z, n).map_err(|e| format!("iztrans: {e}"))?;
            for (k, value) in texts(&case["values"]).into_iter().enumerate() {
                let at = back
                    .subs(n, Expr::integer(k as i64))
                    .map_err(|e| e.to_string())?;
                same(at, read(value)).map_err(|e| format!("iztrans at n = {k}: {e}"))?;
            }
            Ok(())
        }
        other => Err(format!("unknown section {other}")),
    }
}

fn run_section(section: &str, minimum_cases: usize) {
    let document = reference_document(REFERENCE);
    check_cases(
        section,
        cases(&document, section, minimum_cases),
        KNOWN_GAPS,
        |case| run_case(section, case),
    );
}

#[test]
fn taylor_agrees_with_sympy() {
    run_section("taylor", 40);
}

#[test]
fn laurent_series_agree_with_sympy() {
    run_section("series", 10);
}

#[test]
fn limits_agree_with_sympy() {
    run_section("limit", 40);
}

#[test]
fn gradients_and_hessians_agree_with_sympy() {
    run_section("gradient", 24);
    run_section("hessian", 24);
}

#[test]
fn divergences_and_curls_agree_with_sympy() {
    run_section("divergence", 24);
    run_section("curl", 24);
}

#[test]
fn coeffs_and_numden_agree_with_sympy() {
    run_section("coeffs", 20);
    run_section("numden", 15);
}

#[test]
fn rewrites_agree_with_sympy() {
    run_section("rewrite_sincos", 12);
    run_section("rewrite_tan", 12);
}

#[test]
fn vpa_digits_agree_with_mpmath() {
    run_section("vpa", 30);
}

#[test]
fn z_transforms_agree_with_sympy() {
    run_section("ztrans", 24);
}

/// The forward transform of every z-transform case, including those whose inverse is a known
/// gap, must agree with SymPy.
#[test]
fn every_forward_z_transform_agrees_with_sympy() {
    let document: Value = serde_json::from_str(REFERENCE).expect("the reference file is JSON");
    let [n, z] = [sym("n"), sym("z")];
    let mut problems = Vec::new();
    for case in document["ztrans"].as_array().expect("a ztrans section") {
        let outcome = ztrans(read(text_field(case, "f")), n, z)
            .map_err(|error| error.to_string())
            .and_then(|mine| same(mine, read(text_field(case, "expected"))));
        if let Err(error) = outcome {
            problems.push(format!("ztrans/{}: {error}", text_field(case, "name")));
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}
