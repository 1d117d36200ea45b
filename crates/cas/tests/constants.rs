//! The constant π and the function `atan`: exact values at construction
//! (rules 1b–1d of `canonical.rs`), printing, parsing, evaluation, sign
//! queries, derivatives, and the antiderivatives that now use `atan`.
//!
//! Expected values are the textbook ones (sin 30° = 1/2, tan 60° = √3, …),
//! written out here, and every exact value is also checked against `f64`.

use std::collections::HashMap;
use std::f64::consts::PI;

use symlab_cas::{
    Expr, FunctionKind, MathError, SignOutcome, atan, cos, diff, integrate, integrate_definite,
    parse_expr, pi, rat, sign_of, sin, sqrt, sym, tan, try_function,
};

fn value(expression: Expr) -> f64 {
    expression
        .eval_f64(&HashMap::new())
        .unwrap_or_else(|error| panic!("{expression:?}: {error}"))
}

#[test]
fn pi_prints_parses_and_evaluates() {
    let p = pi();
    assert_eq!(p.to_plain(), "π");
    assert_eq!(p.to_latex(), "\\pi");
    assert_eq!(p.to_typst(), "pi");
    assert_eq!(p.to_input(), "pi");
    assert_eq!(parse_expr("pi").unwrap(), p);
    assert_eq!(parse_expr("2*pi/3").unwrap(), 2 * p / 3);
    assert_eq!(value(p), PI);
    assert_eq!(value(p / 2 + 1), PI / 2.0 + 1.0);
    // π is not the user's symbol named `pi`.
    assert_ne!(sym("pi"), p);
    // Assumptions that π satisfies leave it π; contradicting ones are errors.
    assert_eq!(p.assume(symlab_cas::positive()), p);
    assert_eq!(p.assume(symlab_cas::in_open(3, 4)), p);
    assert!(p.try_assume(symlab_cas::negative()).is_err());
}

#[test]
fn pi_is_not_a_free_symbol_and_spot_checks_use_its_value() {
    let x = sym("x");
    assert_eq!((pi() * x + 1).free_symbols(), vec![x]);
    // 4·cos(π/5) = 1 + √5 holds only at π's value, so the numeric check
    // must not sample π like a symbol.
    let identity = 4 * cos(pi() / 5) - 1 - sqrt(5);
    assert!(identity.is_zero_numerically());
    assert!(!(4 * cos(pi() / 5) - 1).is_zero_numerically());
}

#[test]
fn sign_queries_know_pi() {
    let p = pi();
    assert_eq!(sign_of(p), SignOutcome::Positive);
    assert_eq!(sign_of(-p), SignOutcome::Negative);
    assert_eq!(sign_of(p - 3), SignOutcome::Positive);
    assert_eq!(sign_of(p - rat(22, 7)), SignOutcome::Negative);
    assert_eq!(sign_of(p.pow(2) - 9), SignOutcome::Positive);
    // |π − 4| = −(π − 4), since π − 4 < 0.
    assert_eq!(symlab_cas::abs(p - 4), -(p - 4));
}

#[test]
fn sine_cosine_tangent_at_multiples_of_pi() {
    let p = pi();
    let half = rat(1, 2);
    // (angle as a multiple of π, sin, cos), from the unit circle.
    let table: Vec<(Expr, Expr, Expr)> = vec![
        (0.into(), 0.into(), 1.into()),
        (rat(1, 6), half, sqrt(3) / 2),
        (rat(1, 4), sqrt(2) / 2, sqrt(2) / 2),
        (rat(1, 3), sqrt(3) / 2, half),
        (half, 1.into(), 0.into()),
        (rat(2, 3), sqrt(3) / 2, -half),
        (rat(3, 4), sqrt(2) / 2, -sqrt(2) / 2),
        (rat(5, 6), half, -sqrt(3) / 2),
        (1.into(), 0.into(), (-1).into()),
        (rat(7, 6), -half, -sqrt(3) / 2),
        (rat(3, 2), (-1).into(), 0.into()),
        (rat(5, 3), -sqrt(3) / 2, half),
        (rat(7, 4), -sqrt(2) / 2, sqrt(2) / 2),
        (2.into(), 0.into(), 1.into()),
        (rat(-1, 6), -half, sqrt(3) / 2),
        (rat(13, 4), -sqrt(2) / 2, -sqrt(2) / 2),
        (rat(-101, 3), sqrt(3) / 2, half),
    ];
    for (multiple, sine, cosine) in table {
        let angle = multiple * p;
        assert_eq!(sin(angle), sine, "sin({angle:?})");
        assert_eq!(cos(angle), cosine, "cos({angle:?})");
        let angle_value = value(multiple) * PI;
        assert!((value(sine) - angle_value.sin()).abs() < 1e-12);
        assert!((value(cosine) - angle_value.cos()).abs() < 1e-12);
    }
    assert_eq!(tan(p / 4), 1.into());
    assert_eq!(tan(p / 3), sqrt(3));
    assert_eq!(tan(p / 6), sqrt(3) / 3);
    assert_eq!(tan(-p / 3), -sqrt(3));
    assert_eq!(tan(5 * p / 4), 1.into());
    assert_eq!(tan(p), 0.into());
    assert_eq!(
        try_function(FunctionKind::Tan, &[p / 2]),
        Some(Err(MathError::DivisionByZero))
    );
    // Denominators other than 1, 2, 3, 4, 6 stay unevaluated.
    assert_eq!(sin(p / 5).to_input(), "sin(1/5*pi)");
    assert_eq!(cos(p / 12).to_input(), "cos(1/12*pi)");
}

#[test]
fn shifts_by_multiples_of_pi() {
    let [x, y] = [sym("x"), sym("y")];
    let p = pi();
    assert_eq!(sin(x + p), -sin(x));
    assert_eq!(cos(x + p), -cos(x));
    assert_eq!(sin(x + p / 2), cos(x));
    assert_eq!(cos(x + p / 2), -sin(x));
    assert_eq!(sin(x - p / 2), -cos(x));
    assert_eq!(cos(x + 3 * p / 2), sin(x));
    assert_eq!(sin(x + 2 * p), sin(x));
    assert_eq!(sin(p - x), sin(x));
    assert_eq!(cos(p - x), -cos(x));
    assert_eq!(tan(x + p), tan(x));
    assert_eq!(sin(x + y + 3 * p), -sin(x + y));
    // A tangent shifted by π/2 and a shift by π/3 stay as they are.
    assert_eq!(tan(x + p / 2).to_input(), "tan(x + 1/2*pi)");
    assert_eq!(sin(x + p / 3).to_input(), "sin(x + 1/3*pi)");
    // Numeric agreement of a shifted value.
    let values = HashMap::from([(x, 0.7)]);
    let shifted = cos(x + p / 2).eval_f64(&values).unwrap();
    assert!((shifted - (0.7 + PI / 2.0).cos()).abs() < 1e-12);
}

#[test]
fn arctangent_values_derivative_and_printing() {
    let x = sym("x");
    let p = pi();
    assert_eq!(atan(0), 0.into());
    assert_eq!(atan(1), p / 4);
    assert_eq!(atan(-1), -p / 4);
    assert_eq!(atan(sqrt(3)), p / 3);
    assert_eq!(atan(sqrt(3) / 3), p / 6);
    assert_eq!(atan(-x), -atan(x));
    assert_eq!(atan(2).to_latex(), "\\arctan(2)");
    assert_eq!(atan(x).to_typst(), "arctan(x)");
    assert_eq!(atan(x).to_plain(), "atan(x)");
    assert_eq!(parse_expr("atan(x)").unwrap(), atan(x));
    assert_eq!(diff(atan(x), x).unwrap(), 1 / (1 + x.pow(2)));
    assert_eq!(diff(atan(2 * x), x).unwrap(), 2 / (1 + 4 * x.pow(2)));
    assert!((value(atan(rat(1, 2))) - 0.5f64.atan()).abs() < 1e-15);
    assert_eq!(
        sign_of(atan(sym("r").assume(symlab_cas::positive()))),
        SignOutcome::Positive
    );
}

#[test]
fn antiderivatives_use_atan() {
    let x = sym("x");
    assert_eq!(integrate(1 / (x.pow(2) + 1), x).unwrap(), atan(x));
    // ∫ 1/(x² + 2x + 5) dx = atan((x + 1)/2)/2.
    assert_eq!(
        integrate(1 / (x.pow(2) + 2 * x + 5), x).unwrap(),
        atan(x / 2 + rat(1, 2)) / 2
    );
    // ∫₀¹ 1/(1 + x²) dx = π/4, exactly.
    assert_eq!(
        integrate_definite(1 / (x.pow(2) + 1), x, 0.into(), 1.into()).unwrap(),
        pi() / 4
    );
    // ∫_{-1}^{√3} 1/(1 + x²) dx = π/3 + π/4 = 7π/12.
    assert_eq!(
        integrate_definite(1 / (x.pow(2) + 1), x, (-1).into(), sqrt(3)).unwrap(),
        7 * pi() / 12
    );
}
