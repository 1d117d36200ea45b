//! Fuzzing the parser and the simplifier with seeded random inputs (proptest).
//!
//! The inputs are random sequences of the grammar's tokens (names, numbers, operators,
//! function calls, primes, stray commas and `=`), with random bytes mixed in, so most are
//! ill-formed and some parse. Properties:
//!
//! - `parse` never panics, and whatever parses prints back (input form) to text that parses
//!   to the same expression;
//! - `simplify`, `expand`, `together` and `diff` never panic on what parses, and a
//!   simplified, expanded or combined expression has the value of the original wherever both
//!   are finite.
//!
//! CI runs `FUZZ_CASES_DEFAULT` cases per property; a long run sets `PROPTEST_CASES`
//! (RELIABILITY.md records the runs). Failures found by a run are kept by proptest in
//! `tests/fuzz.proptest-regressions` and replayed first.

use std::collections::HashMap;

use proptest::prelude::*;
use symlab_cas::{Expr, Parsed, diff, parse, simplify, sym, together};

/// Cases per property in an ordinary test run.
const FUZZ_CASES_DEFAULT: u32 = 200;

fn config() -> ProptestConfig {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|cases| cases.parse().ok())
        .unwrap_or(FUZZ_CASES_DEFAULT);
    ProptestConfig {
        cases,
        // The inputs are cheap to make; shrinking long failures is what takes time.
        max_shrink_iters: 2000,
        ..ProptestConfig::default()
    }
}

const TOKENS: &[&str] = &[
    "x",
    "y",
    "t",
    "alpha",
    "omega_1",
    "0",
    "1",
    "2",
    "3",
    "10",
    "0.5",
    "1e3",
    "2.5e-3",
    "123456789012345678901234567890",
    "+",
    "-",
    "*",
    "/",
    "^",
    "**",
    "(",
    ")",
    "sin(",
    "cos(",
    "tan(",
    "exp(",
    "log(",
    "sqrt(",
    "abs(",
    "sign(",
    "atan2(",
    "heaviside(",
    "dirac(",
    "sinh(",
    "cosh(",
    "q(",
    "y'(",
    "y''(",
    ",",
    "=",
    " ",
];

/// A random input: grammar tokens, sometimes with random characters in between.
fn input() -> impl Strategy<Value = String> {
    let token = prop_oneof![
        8 => proptest::sample::select(TOKENS).prop_map(str::to_string),
        1 => "\\PC{0,3}",
    ];
    proptest::collection::vec(token, 0..24).prop_map(|tokens| tokens.concat())
}

/// A well-formed expression text built from the grammar (up to 4 levels deep, a few dozen
/// tokens): what the simplifier property needs, since most token soups do not parse.
fn expression_text() -> impl Strategy<Value = String> {
    let leaf = prop_oneof![
        proptest::sample::select(&["x", "y", "t", "alpha", "omega_1", "q(t)", "y'(t)"][..])
            .prop_map(str::to_string),
        (0i64..12).prop_map(|value| value.to_string()),
        proptest::sample::select(&["0.5", "1e-3", "2.25", "1/3", "-2"][..])
            .prop_map(|text| format!("({text})")),
    ];
    let exponent = leaf.clone();
    leaf.prop_recursive(4, 48, 3, move |inner| {
        prop_oneof![
            (
                inner.clone(),
                proptest::sample::select(&["+", "-", "*", "/"][..]),
                inner.clone()
            )
                .prop_map(|(left, operator, right)| format!("({left} {operator} {right})")),
            (inner.clone(), -3i64..5).prop_map(|(base, power)| format!("({base})^({power})")),
            // Exponents are leaves: a tower such as (1/3)^(11^6) is a huge-exponent case,
            // covered by tests/bad_input.rs; RELIABILITY.md lists the ones found slow here.
            (inner.clone(), exponent.clone())
                .prop_map(|(base, power)| format!("({base})^({power})")),
            (
                proptest::sample::select(
                    &[
                        "sin", "cos", "tan", "exp", "log", "sqrt", "abs", "sign", "sinh", "cosh"
                    ][..]
                ),
                inner.clone()
            )
                .prop_map(|(function, argument)| format!("{function}({argument})")),
            (inner.clone(), inner).prop_map(|(y, x)| format!("atan2({y}, {x})")),
        ]
    })
}

/// What the simplifier is fed: mostly well-formed expressions, some token soup.
fn balanced_input() -> impl Strategy<Value = String> {
    prop_oneof![
        6 => expression_text(),
        1 => input().prop_map(|mut text| {
            let open = text.matches('(').count();
            let close = text.matches(')').count();
            text.push_str(&")".repeat(open.saturating_sub(close)));
            text
        }),
    ]
}

fn values() -> HashMap<Expr, f64> {
    HashMap::from([
        (sym("x"), 0.37),
        (sym("y"), -1.21),
        (sym("t"), 2.05),
        (sym("alpha"), 0.61),
        (sym("omega_1"), 3.3),
    ])
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn parsing_never_panics_and_round_trips(text in prop_oneof![input(), expression_text()]) {
        if let Ok(Parsed::Expr(value)) = parse(&text) {
            let printed = value.to_input();
            let reparsed = parse(&printed);
            prop_assert_eq!(
                reparsed.clone(),
                Ok(Parsed::Expr(value)),
                "{:?} printed as {:?}, which parses to {:?}", text, printed, reparsed
            );
        }
    }

    #[test]
    fn simplifying_never_panics_and_keeps_the_value(text in balanced_input()) {
        if std::env::var_os("FUZZ_TRACE").is_some() {
            eprintln!("simplify input: {text}");
        }
        let Ok(Parsed::Expr(value)) = parse(&text) else {
            return Ok(());
        };
        // diff is checked for panics only; its values are checked by the calculus tests.
        let _ = diff(value, sym("x"));
        let values = values();
        let rewritten = [
            ("expand", value.expand().ok()),
            ("together", together(value).ok()),
            ("simplify", simplify(value).ok()),
        ];
        for (operation, result) in rewritten {
            let Some(result) = result else { continue };
            if let (Ok(before), Ok(after)) = (value.eval_f64(&values), result.eval_f64(&values))
                && before.abs() < 1e6
            {
                prop_assert!(
                    (before - after).abs() <= 1e-6 * (1.0 + before.abs()),
                    "{:?}: {} gave {:?}; at the test point {} became {}",
                    text, operation, result, before, after
                );
            }
        }
    }
}
