//! symlab's results against SymPy's `simplify()`: is each result printed in its shortest form?
//!
//! The corpus `tests/reference/shortest_form_corpus.json` holds results in the engine's
//! plain-text output (`plain`) and its ASCII input form (`input`): 16 of the book's printed
//! results, re-derived here with the chapters' calls, and the engine's own results for the
//! Laplace pairs and initial value problems of `laplace_pairs.json` and `odes.json`. Rewrite it with
//! `SYMLAB_WRITE_SHORTEST_FORM_CORPUS=1 cargo test -p symlab-cas --test shortest_form`; the test
//! `corpus_is_current` fails while it is stale. `tests/reference/shortest_form_reference.py`
//! parses each `input` with SymPy and writes `shortest_form_reference.json`: SymPy's
//! `count_ops` of the result as parsed (`printed_ops`), of `simplify()` of it
//! (`simplified_ops`), and of the SymPy function the entry is held to (`reference_ops`, field
//! `reference` of the corpus): `simplify()` for every result except those of `factor`, which
//! are held to SymPy's `factor()` of the same value. A `factor` call asks for the product, so
//! its shortest form is not the measure (`simplify` multiplies `(x − 1)·(x + 1)·(x² + 1)` back
//! out to `x⁴ − 1`); like is compared with like.
//!
//! The measure is the engine's [`operation_count`], SymPy's `count_ops` rule written once on
//! symlab's tree (the measure `shortest_form` minimises). It is checked here by hand on a few
//! trees and against SymPy's `printed_ops` on every entry.
//!
//! The goal is symlab's count ≤ SymPy's reference count on at least 95 % of the entries and
//! never more than 1.5 times it. The test reports the entries above SymPy's count and asserts
//! the current bounds ([`MINIMUM_ENTRIES_AT_MOST_SYMPY`], [`MAXIMUM_RATIO`]), both inside the
//! goal, so that the measure cannot get worse.

use std::collections::HashMap;

use serde_json::{Value, json};
use symlab_cas::{
    Expr, OdeCheck, Parsed, ZeroTest, cos, diff, dsolve, dsolve_with_initial_values, eq, exp,
    factor, func, func_derivative, ilaplace, in_open, integrate, laplace, log, operation_count,
    parse_with, positive, print_input, print_plain, prove_equal, rat, shortest_form, simplify, sin,
    sym, syms, time, together,
};

/// How many entries have a count at most SymPy's today (the goal is 95 % of the corpus).
const MINIMUM_ENTRIES_AT_MOST_SYMPY: usize = 100;

/// The largest symlab count / SymPy count over the corpus today (the goal is 1.5).
const MAXIMUM_RATIO: f64 = 14.0 / 11.0;

const CORPUS_PATH: &str = "tests/reference/shortest_form_corpus.json";
const CORPUS: &str = include_str!("reference/shortest_form_corpus.json");
const REFERENCE: &str = include_str!("reference/shortest_form_reference.json");
const LAPLACE_PAIRS: &str = include_str!("reference/laplace_pairs.json");
const ODES: &str = include_str!("reference/odes.json");

/// One corpus entry computed now: its name, where it comes from, its parameters and its value.
struct Entry {
    name: String,
    source: &'static str,
    parameters: Vec<(String, &'static str)>,
    value: Expr,
    /// The SymPy function whose result's count this entry is held to: `simplify`, or `factor`
    /// for a `factor` result, whose product form is what the call asks for.
    reference: &'static str,
}

/// The book's printed results (chapters on symbolic basics, Laplace transformation, ordinary
/// differential equations and the toolbox coverage), computed with the chapters' calls.
fn book_entries() -> Vec<Entry> {
    let t = time();
    let s = sym("s");
    let [x, y, a, b] = syms!(x, y, a, b);
    let a_positive = sym("a").assume(positive());
    let omega = sym("omega").assume(positive());
    let alpha_unit = sym("alpha").assume(in_open(0, 1));
    let gamma = sym("gamma");
    let laplace_parameters = || {
        vec![
            ("a".to_string(), "positive"),
            ("omega".to_string(), "positive"),
        ]
    };
    let mut entries = Vec::new();
    let mut push = |name: &str, parameters: Vec<(String, &'static str)>, value: Expr| {
        entries.push(Entry {
            reference: if name.starts_with("factor_") {
                "factor"
            } else {
                "simplify"
            },
            name: format!("book_{name}"),
            source: "book",
            parameters,
            value,
        });
    };
    let f = cos(3 * omega * t) + t.pow(3) * exp(-a_positive * t);
    push(
        "laplace_cosine_and_damped_cubic",
        laplace_parameters(),
        laplace(f, t, s).expect("laplace"),
    );
    let image = omega / ((s + a_positive).pow(2) + omega.pow(4)) + 7 / s;
    push(
        "ilaplace_damped_sine_and_step",
        laplace_parameters(),
        ilaplace(image, s, t).expect("ilaplace"),
    );
    push(
        "together_damped_sine_image",
        laplace_parameters(),
        together(image).expect("together"),
    );
    push(
        "derivative_of_cubic_sine",
        vec![],
        diff(x.pow(3) * sin(x), x).expect("diff"),
    );
    push(
        "derivative_of_damped_cosine",
        vec![("alpha".into(), "unit"), ("omega".into(), "positive")],
        diff(exp(-alpha_unit * x) * cos(omega * x), x).expect("diff"),
    );
    push(
        "together_two_fractions",
        vec![],
        together(1 / (x - 1) - 1 / (x + 1)).expect("together"),
    );
    push(
        "factor_quartic",
        vec![],
        factor(x.pow(4) - 1).expect("factor"),
    );
    push(
        "factor_square",
        vec![],
        factor(4 * x.pow(2) + 8 * x + 4).expect("factor"),
    );
    push(
        "together_difference_of_squares",
        vec![],
        together((x.pow(2) - y.pow(2)) / (x + y)).expect("together"),
    );
    push(
        "simplify_pythagoras",
        vec![],
        simplify(a * sin(x).pow(2) + a * cos(x).pow(2)).expect("simplify"),
    );
    push(
        "simplify_addition_theorem",
        vec![],
        simplify(cos(a) * cos(b) + sin(a) * sin(b)).expect("simplify"),
    );
    push(
        "integrate_x_log_x",
        vec![],
        integrate(x * log(x), x).expect("integrate"),
    );
    push(
        "laplace_damped_ramp",
        vec![],
        laplace(t * exp(-2 * t), t, s).expect("laplace"),
    );
    push(
        "ilaplace_double_quadratic",
        vec![],
        ilaplace(1 / ((s.pow(2) + 1).pow(2) * (s + 1)), s, t).expect("ilaplace"),
    );
    push(
        "dsolve_harmonic",
        vec![],
        dsolve(
            &eq(func_derivative("y", 2, t) + 4 * func("y", t), 0),
            "y",
            t,
        )
        .expect("dsolve")
        .solution,
    );
    let ode = eq(
        rat(1, 2) * func_derivative("y", 2, t)
            + 2 * alpha_unit * func_derivative("y", 1, t)
            + 4 * func("y", t),
        gamma,
    );
    push(
        "dsolve_damped_oscillator",
        vec![("alpha".into(), "unit")],
        dsolve(&ode, "y", t).expect("dsolve").solution,
    );
    entries
}

/// The engine's results for the cases of one reference file (`laplace` or `odes`).
fn reference_entries(file: &'static str, text: &str) -> Vec<Entry> {
    let document: Value = serde_json::from_str(text).expect("the reference file is JSON");
    let t = time();
    let s = sym("s");
    let mut entries = Vec::new();
    for case in document["cases"].as_array().expect("cases") {
        let name = case["name"].as_str().expect("a name");
        let mut parameters = Vec::new();
        let mut symbols = Vec::new();
        for (parameter, assumption) in case["parameters"].as_object().expect("parameters") {
            assert_eq!(assumption.as_str(), Some("positive"), "{name}");
            symbols.push(sym(parameter).assume(positive()));
            parameters.push((parameter.clone(), "positive"));
        }
        let parse = |text: &str| match parse_with(text, &symbols) {
            Ok(Parsed::Expr(value)) => value,
            _ => panic!("{name}: {text} does not parse as an expression"),
        };
        let value = if file == "odes" {
            let Ok(Parsed::Equation(equation)) =
                parse_with(case["equation"].as_str().expect("equation"), &symbols)
            else {
                panic!("{name}: the equation does not parse");
            };
            let initial: Vec<(u32, Expr)> = case["initial"]
                .as_array()
                .expect("initial")
                .iter()
                .map(|pair| {
                    let order = u32::try_from(pair[0].as_u64().expect("order")).expect("order");
                    (order, parse(pair[1].as_str().expect("value")))
                })
                .collect();
            let solution = dsolve_with_initial_values(&equation, "y", t, &initial)
                .unwrap_or_else(|error| panic!("{name}: {error}"));
            assert!(!matches!(solution.check, OdeCheck::Failed { .. }), "{name}");
            solution.solution
        } else {
            let input = parse(case["input"].as_str().expect("input"));
            let result = if case["direction"].as_str() == Some("forward") {
                laplace(input, t, s)
            } else {
                ilaplace(input, s, t)
            };
            result.unwrap_or_else(|error| panic!("{name}: {error}"))
        };
        entries.push(Entry {
            name: format!("{file}_{name}"),
            source: file,
            parameters,
            value,
            reference: "simplify",
        });
    }
    entries
}

fn all_entries() -> Vec<Entry> {
    let mut entries = book_entries();
    entries.extend(reference_entries("laplace", LAPLACE_PAIRS));
    entries.extend(reference_entries("odes", ODES));
    entries
}

fn corpus_document(entries: &[Entry]) -> String {
    let cases: Vec<Value> = entries
        .iter()
        .map(|entry| {
            let parameters: serde_json::Map<String, Value> = entry
                .parameters
                .iter()
                .map(|(name, assumption)| (name.clone(), json!(assumption)))
                .collect();
            json!({
                "name": entry.name,
                "source": entry.source,
                "parameters": parameters,
                "plain": print_plain(entry.value),
                "input": print_input(entry.value),
                "reference": entry.reference,
            })
        })
        .collect();
    let mut text = serde_json::to_string_pretty(&json!({
        "generator": "crates/cas/tests/shortest_form.rs",
        "description": "Results of symlab: 'plain' is the engine's plain-text output, 'input' its ASCII input form. A parameter 'positive' is positive, 'unit' lies in (0, 1); t is positive, every other symbol is real.",
        "cases": cases,
    }))
    .expect("JSON");
    text.push('\n');
    text
}

#[test]
fn corpus_is_current() {
    let entries = all_entries();
    assert!(entries.len() >= 66, "{} entries", entries.len());
    let document = corpus_document(&entries);
    if std::env::var_os("SYMLAB_WRITE_SHORTEST_FORM_CORPUS").is_some() {
        std::fs::write(CORPUS_PATH, &document).expect("the corpus is written");
        return;
    }
    assert!(
        document == CORPUS,
        "{CORPUS_PATH} is stale: rewrite it with SYMLAB_WRITE_SHORTEST_FORM_CORPUS=1 and rerun \
         shortest_form_reference.py"
    );
}

fn parsed(text: &str) -> Expr {
    match parse_with(text, &[]) {
        Ok(Parsed::Expr(value)) => value,
        other => panic!("{text}: {other:?}"),
    }
}

#[test]
fn operation_count_follows_sympy_count_ops_by_hand() {
    // x/(2y): one division, the denominator 2·y one multiplication.
    assert_eq!(operation_count(parsed("x/(2*y)")), 2);
    // −x − y: one subtraction and the leading minus.
    assert_eq!(operation_count(parsed("-x - y")), 2);
    // sin(t)·e^(−t) is sin(t)/e^t: a division, sin and exp.
    assert_eq!(operation_count(parsed("sin(t)*exp(-t)")), 3);
    // √x + 1: the power, the exponent's denominator 1/2, the addition.
    assert_eq!(operation_count(parsed("sqrt(x) + 1")), 3);
    // 3/(s + 2)²: a division by a power of a sum.
    assert_eq!(operation_count(parsed("3/(s + 2)^2")), 3);
    // −2·x·y²: the minus, two multiplications, the power.
    assert_eq!(operation_count(parsed("-2*x*y^2")), 4);
    // 1 − cos(x)²: subtraction, cos, power; sin(x)² is two.
    assert_eq!(operation_count(parsed("1 - cos(x)^2")), 3);
    assert_eq!(operation_count(parsed("sin(x)^2")), 2);
    // SymPy's fraction() rebuilds the numerator 2·(3s² − 1) as 6s² − 2 (subtraction,
    // multiplication, power), then the division and (s² + 1)³ (power, addition, power).
    assert_eq!(operation_count(parsed("2*(3*s^2 - 1)/(s^2 + 1)^3")), 7);
    // e^(−T·a − T·s) has more negative terms than positive ones, so it is the denominator
    // e^(T·a + T·s) (exp, addition, two multiplications), times s + a: the division, one
    // multiplication, the addition.
    assert_eq!(operation_count(parsed("exp(-T*a - T*s)/(s + a)")), 7);
    // e^(−T·(a + s)): exp, the product T·(a + s) and its sum; the division, the multiplication
    // and s + a.
    assert_eq!(operation_count(parsed("exp(-T*(a + s))/(s + a)")), 6);
    // sinh(2t)/2: the function, the product 2t and the division, as for any function.
    assert_eq!(operation_count(parsed("sinh(2*t)/2")), 3);
    // cosh(t) − t²/2: subtraction, cosh, the division and the power.
    assert_eq!(operation_count(parsed("cosh(t) - t^2/2")), 4);
}

/// One measured entry: name, symlab's count, SymPy's count of the parsed result and of its
/// simplification.
struct Measured {
    name: String,
    ours: usize,
    /// symlab's count of `simplify` of the result.
    ours_simplified: usize,
    printed: usize,
    simplified: usize,
    plain: String,
}

fn measure() -> Vec<Measured> {
    let reference: Value = serde_json::from_str(REFERENCE).expect("the reference is JSON");
    let counts: HashMap<&str, &Value> = reference["cases"]
        .as_array()
        .expect("cases")
        .iter()
        .map(|case| (case["name"].as_str().expect("name"), case))
        .collect();
    all_entries()
        .into_iter()
        .map(|entry| {
            let case = counts.get(entry.name.as_str()).unwrap_or_else(|| {
                panic!("{} has no reference count: rerun the script", entry.name)
            });
            let number = |field: &str| case[field].as_u64().expect("a count") as usize;
            Measured {
                ours: operation_count(entry.value),
                ours_simplified: simplify(entry.value).map_or(usize::MAX, operation_count),
                printed: number("printed_ops"),
                simplified: number("reference_ops"),
                plain: print_plain(entry.value),
                name: entry.name,
            }
        })
        .collect()
}

#[test]
fn operation_count_agrees_with_sympy_on_the_printed_results() {
    let measured = measure();
    let disagreements: Vec<String> = measured
        .iter()
        .filter(|entry| entry.ours != entry.printed)
        .map(|entry| {
            format!(
                "{}: ours {}, SymPy {}: {}",
                entry.name, entry.ours, entry.printed, entry.plain
            )
        })
        .collect();
    assert!(
        disagreements.is_empty(),
        "the rule disagrees with SymPy's count_ops:\n{}",
        disagreements.join("\n")
    );
}

#[test]
fn results_are_as_short_as_sympy_simplify() {
    let measured = measure();
    let at_most = measured
        .iter()
        .filter(|entry| entry.ours <= entry.simplified)
        .count();
    let share = at_most as f64 / measured.len() as f64;
    let mut worst: Vec<(&Measured, f64)> = measured
        .iter()
        .map(|entry| (entry, entry.ours as f64 / entry.simplified.max(1) as f64))
        .collect();
    worst.sort_by(|left, right| right.1.total_cmp(&left.1));
    let report: Vec<String> = worst
        .iter()
        .filter(|(entry, _)| entry.ours > entry.simplified)
        .map(|(entry, ratio)| {
            format!(
                "| {} | {} | {} | {} | {ratio:.2} | {} |",
                entry.name, entry.ours, entry.ours_simplified, entry.simplified, entry.plain
            )
        })
        .collect();
    let maximum = worst.first().map_or(1.0, |(_, ratio)| *ratio);
    let simplified_at_most = measured
        .iter()
        .filter(|entry| entry.ours_simplified <= entry.simplified)
        .count();
    println!(
        "{at_most} of {} ({:.1} %) at most SymPy's count, largest ratio {maximum:.2}; \
         after symlab's simplify {simplified_at_most} ({:.1} %)\n\
         | entry | symlab | symlab simplify | SymPy reference | ratio | symlab's result |\n{}",
        measured.len(),
        100.0 * share,
        100.0 * simplified_at_most as f64 / measured.len() as f64,
        report.join("\n")
    );
    assert!(
        at_most >= MINIMUM_ENTRIES_AT_MOST_SYMPY,
        "only {at_most} entries at most SymPy's count, fewer than before"
    );
    assert!(
        maximum <= MAXIMUM_RATIO + 1e-12,
        "the largest ratio {maximum} exceeds the bound {MAXIMUM_RATIO}"
    );
}

#[test]
fn shortest_form_keeps_each_value_and_never_lengthens_it() {
    // Every corpus result, once more through `shortest_form`: the form it returns has at most
    // as many operations and is proved equal to the result by the normal form of `is_zero`.
    for entry in all_entries() {
        let shortest = shortest_form(entry.value).expect("shortest_form");
        assert!(
            operation_count(shortest) <= operation_count(entry.value),
            "{}: {} is longer than {}",
            entry.name,
            print_plain(shortest),
            print_plain(entry.value)
        );
        assert_eq!(
            prove_equal(shortest, entry.value),
            ZeroTest::Proved(true),
            "{}: {} against {}",
            entry.name,
            print_plain(shortest),
            print_plain(entry.value)
        );
    }
}
