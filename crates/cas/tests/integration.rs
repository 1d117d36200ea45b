//! Named cases for `integrate` and `integrate_definite`: antiderivatives are
//! checked by differentiating back (`simplify(diff(F) − f) == 0`), definite
//! integrals against values computed by hand, and unsupported integrands
//! against the error they must give.

use std::collections::HashMap;

use symlab_cas::{
    Expr, IntegrationError, ZeroTest, abs, atan, cos, diff, exp, integrate, integrate_definite,
    log, prove_equal, rat, simplify, sin, sqrt, sym, tan,
};

/// The antiderivative of `integrand` differentiates back to it.
fn check_antiderivative(name: &str, integrand: Expr) -> Expr {
    let x = sym("x");
    let antiderivative = integrate(integrand, x).unwrap_or_else(|error| panic!("{name}: {error}"));
    let derivative = diff(antiderivative, x).unwrap();
    let difference = simplify(derivative - integrand).unwrap();
    assert_eq!(
        difference,
        Expr::zero(),
        "{name}: F = {antiderivative:?}, F' − f = {difference:?}"
    );
    antiderivative
}

#[test]
fn antiderivatives_differentiate_back() {
    let [x, a, b] = [sym("x"), sym("a"), sym("b")];
    let w = sym("w").assume(symlab_cas::positive());
    let cases = [
        ("constant", a),
        ("polynomial", 3 * x.pow(4) - 2 * x + 7),
        ("exponential", exp(3 * x + 1)),
        ("symbolic_rate", exp(a * x)),
        ("polynomial_times_exponential", x.pow(3) * exp(-2 * x)),
        ("sine_cosine", sin(2 * x) + cos(x / 3)),
        ("damped_oscillation", exp(-x) * sin(3 * x)),
        ("symbolic_damped", exp(a * x) * cos(b * x)),
        ("tabular", x.pow(2) * exp(x) * cos(x)),
        ("product_to_sum", sin(2 * x) * cos(3 * x)),
        ("sine_squared", sin(x).pow(2)),
        ("cosine_cubed", cos(x).pow(3) * x),
        ("merged_exponentials", exp(x) * exp(x + 1)),
        ("phase", sin(2 * x + a)),
        ("reciprocal", 1 / x),
        ("reciprocal_power", 1 / (x + 1).pow(3)),
        ("partial_fractions", 1 / (x.pow(2) - 1)),
        ("improper_fraction", (x.pow(3) + 1) / (x - 2)),
        ("arctangent", 1 / (x.pow(2) + 1)),
        ("completed_square", (2 * x + 3) / (x.pow(2) + 2 * x + 5)),
        ("irrational_roots", 1 / (x.pow(2) - 2)),
        ("quadratic_squared", 1 / (x.pow(2) + 1).pow(2)),
        (
            "mixed_factors",
            (x + 4) / ((x - 1).pow(2) * (x.pow(2) + x + 1)),
        ),
        (
            "parameter_in_numerator",
            a / (x + 1) + b * x / (x.pow(2) + 4),
        ),
        ("parameter_in_denominator", 1 / (a * (x + 1))),
        ("sum_of_classes", x * exp(x) + 1 / (x + 1) + sin(x)),
        ("symbolic_pole", 1 / (x + a)),
        ("symbolic_double_pole", b / (a * x + 1).pow(2)),
        ("symbolic_quadratic", 1 / (x.pow(2) + a.pow(2))),
        ("mixed_quadratic", (x + b) / (a * x.pow(2) + x + 1)),
        ("positive_parameter", 1 / (x.pow(2) + w)),
        ("negative_parameter", 1 / (x.pow(2) - w)),
        (
            "symbolic_quadratic_squared",
            x / (x.pow(2) + w).pow(2) + 1 / (x.pow(2) + w).pow(2),
        ),
        ("two_symbolic_poles", 1 / ((x - a) * (x - b))),
    ];
    for (name, integrand) in cases {
        check_antiderivative(name, integrand);
    }
}

#[test]
fn polynomials_times_powers_of_logarithms_differentiate_back() {
    let [x, a, b] = [sym("x"), sym("a"), sym("b")];
    let cases = [
        ("logarithm", log(x)),
        ("x_log", x * log(x)),
        ("polynomial_log", (3 * x.pow(2) - x + 5) * log(x)),
        ("log_squared", log(x).pow(2)),
        ("x_cubed_log_cubed", x.pow(3) * log(x).pow(3)),
        ("log_over_x", log(x) / x),
        ("log_squared_over_x", log(x).pow(2) / x),
        ("log_over_x_cubed", log(x) / x.pow(3)),
        ("scaled_argument", x * log(2 * x)),
        ("shifted_argument", log(x + 1)),
        (
            "polynomial_shifted_log_squared",
            (x.pow(2) + 1) * log(2 * x - 3).pow(2),
        ),
        ("symbolic_argument", x * log(a * x + b)),
        ("symbolic_coefficient", b * x.pow(2) * log(a * x).pow(2)),
        ("log_over_its_argument", log(x + 1) / (x + 1)),
        (
            "log_squared_over_argument_squared",
            log(2 * x + 3).pow(2) / (2 * x + 3).pow(2),
        ),
        (
            "symbolic_argument_power",
            (a * x + b).pow(2) * log(a * x + b),
        ),
        ("log_with_other_classes", log(x) + x * exp(x) + 1 / (x + 1)),
        ("arctangent", atan(x)),
        ("polynomial_arctangent", (x.pow(2) - 3 * x + 2) * atan(x)),
        ("shifted_arctangent", x * atan(2 * x - 1)),
        ("symbolic_arctangent", b * x.pow(2) * atan(a * x + b)),
        (
            "arctangent_with_rational_terms",
            atan(x) + 1 / (x.pow(2) + 1),
        ),
    ];
    for (name, integrand) in cases {
        check_antiderivative(name, integrand);
    }
}

#[test]
fn logarithm_closed_forms_by_hand() {
    let x = sym("x");
    // `integrate` returns its shortest form, so each hand-derived antiderivative is compared
    // by the zero test (no constant of integration is added on either side).
    let assert_same = |integral: Expr, by_hand: Expr| {
        assert_eq!(
            prove_equal(integral, by_hand),
            ZeroTest::Proved(true),
            "{} against {}",
            integral.to_plain(),
            by_hand.to_plain()
        );
    };
    // By parts with u = log x, dv = dx: x·log x − x.
    assert_same(integrate(log(x), x).unwrap(), x * log(x) - x);
    // u = log x, dv = x dx: x²/2·log x − ∫ x/2 dx = x²/2·log x − x²/4.
    assert_same(
        integrate(x * log(x), x).unwrap(),
        x.pow(2) * log(x) / 2 - x.pow(2) / 4,
    );
    // Twice by parts: x³/3·log²x − 2x³/9·log x + 2x³/27.
    assert_same(
        integrate(x.pow(2) * log(x).pow(2), x).unwrap(),
        x.pow(3) * log(x).pow(2) / 3 - 2 * x.pow(3) * log(x) / 9 + 2 * x.pow(3) / 27,
    );
    // The substitution u = log x: log²x / 2.
    assert_same(integrate(log(x) / x, x).unwrap(), log(x).pow(2) / 2);
    // u = log x, dv = dx/x²: −log(x)/x − 1/x.
    assert_same(
        integrate(log(x) / x.pow(2), x).unwrap(),
        -log(x) / x - 1 / x,
    );
    // By parts with u = atan x, dv = dx: x·atan x − ∫ x/(1 + x²) dx = x·atan x − log(x² + 1)/2.
    assert_same(
        integrate(atan(x), x).unwrap(),
        x * atan(x) - log(x.pow(2) + 1) / 2,
    );
    // (2x + 1)·log(2x + 1)/2 − (2x + 1)/2, without the constant −1/2.
    assert_same(
        integrate(log(2 * x + 1), x).unwrap(),
        (x + rat(1, 2)) * log(2 * x + 1) - x,
    );
}

#[test]
fn definite_integrals_of_logarithms() {
    let x = sym("x");
    // ∫₁ᵉ log x dx = [x log x − x]₁ᵉ = 1, ∫₁² x log x dx = 2 log 2 − 3/4 (by hand).
    let e = exp(Expr::one());
    let value = numeric(integrate_definite(log(x), x, Expr::one(), e).unwrap());
    assert!((value - 1.0).abs() < 1e-14, "{value} vs 1");
    let value = numeric(integrate_definite(x * log(x), x, Expr::one(), Expr::integer(2)).unwrap());
    let expected = 2.0 * 2f64.ln() - 0.75;
    assert!((value - expected).abs() < 1e-14, "{value} vs {expected}");
    // The logarithm's argument vanishes at 0: an improper integral is declined.
    assert!(matches!(
        integrate_definite(log(x), x, Expr::zero(), Expr::one()),
        Err(IntegrationError::LogarithmSingularInInterval { .. })
    ));
}

#[test]
fn constant_limits_are_checked_for_poles() {
    let x = sym("x");
    let e = exp(Expr::one());
    // 1/x has its pole at 0, inside [−1, e] (e ≈ 2.718): the integral diverges.
    assert!(matches!(
        integrate_definite(1 / x, x, Expr::integer(-1), e),
        Err(IntegrationError::PoleInInterval { .. })
    ));
    // log x is singular at 0, inside [−π, 1].
    assert!(matches!(
        integrate_definite(log(x), x, -symlab_cas::pi(), Expr::one()),
        Err(IntegrationError::LogarithmSingularInInterval { .. })
    ));
    // On [1, e] there is no pole: ∫₁ᵉ dx/x = log e − log 1 = 1.
    let value = numeric(integrate_definite(1 / x, x, Expr::one(), e).unwrap());
    assert!((value - 1.0).abs() < 1e-15, "{value} vs 1");
    // A constant limit without a real value cannot be placed relative to the pole.
    assert!(matches!(
        integrate_definite(1 / x, x, Expr::one(), log(Expr::integer(-1))),
        Err(IntegrationError::LimitNotReal { .. })
    ));
}

#[test]
fn the_definite_check_is_of_the_antiderivative_used() {
    // ∫₋₂⁻¹ dx/x = log|−1| − log|−2| = −log 2 comes from F = log|x|, whose derivative is
    // sign(x)/|x|: equal to 1/x for every real x ≠ 0, but not by rational simplification, so
    // the check of F is numeric (the plain log x of the indefinite integral checks exactly).
    let x = sym("x");
    let verified =
        symlab_cas::integrate_definite_verified(1 / x, x, Expr::integer(-2), Expr::integer(-1))
            .unwrap();
    assert_eq!(numeric(verified.value), -std::f64::consts::LN_2);
    assert!(!verified.check.is_exact(), "{}", verified.check);
    assert!(
        symlab_cas::integrate_verified(1 / x, x)
            .unwrap()
            .check
            .is_exact()
    );
}

#[test]
fn closed_forms() {
    let x = sym("x");
    assert_eq!(integrate(x.pow(2), x).unwrap(), x.pow(3) / 3);
    assert_eq!(integrate(cos(2 * x), x).unwrap(), sin(2 * x) / 2);
    assert_eq!(integrate(exp(2 * x), x).unwrap(), exp(2 * x) / 2);
    assert_eq!(integrate(x * exp(x), x).unwrap(), exp(x) * (x - 1));
    assert_eq!(integrate(1 / x, x).unwrap(), log(x));
    assert_eq!(integrate(1 / (x.pow(2) + 1), x).unwrap(), atan(x));
}

fn numeric(value: Expr) -> f64 {
    value
        .eval_f64(&HashMap::new())
        .unwrap_or_else(|error| panic!("{value:?}: {error}"))
}

#[test]
fn definite_integrals_match_hand_computed_values() {
    let x = sym("x");
    let (zero, one) = (Expr::zero(), Expr::one());
    let cases: [(&str, Expr, Expr, Expr, f64); 8] = [
        ("x_exp_x_on_0_1", x * exp(x), zero, one, 1.0),
        ("square_on_0_3", x.pow(2), zero, Expr::integer(3), 9.0),
        (
            "arctangent_quarter_pi",
            1 / (x.pow(2) + 1),
            zero,
            one,
            std::f64::consts::FRAC_PI_4,
        ),
        (
            "log_two",
            1 / x,
            one,
            Expr::integer(2),
            std::f64::consts::LN_2,
        ),
        (
            "log_on_negative_side",
            1 / x,
            Expr::integer(-2),
            Expr::integer(-1),
            -std::f64::consts::LN_2,
        ),
        (
            "sine_squared_on_0_1",
            sin(x).pow(2),
            zero,
            one,
            0.5 - (2.0f64).sin() / 4.0,
        ),
        (
            "damped_sine",
            exp(-x) * sin(x),
            zero,
            one,
            0.5 - (1.0f64.sin() + 1.0f64.cos()) / (2.0 * 1.0f64.exp()),
        ),
        (
            "partial_fractions",
            1 / (x.pow(2) - 1),
            Expr::integer(2),
            Expr::integer(3),
            0.5 * (1.5f64).ln(),
        ),
    ];
    for (name, integrand, lower, upper, expected) in cases {
        let value = integrate_definite(integrand, x, lower, upper)
            .unwrap_or_else(|error| panic!("{name}: {error}"));
        let actual = numeric(value);
        assert!(
            (actual - expected).abs() < 1e-12,
            "{name}: {value:?} = {actual}, expected {expected}"
        );
    }
    assert_eq!(integrate_definite(x * exp(x), x, zero, one).unwrap(), one);
    assert_eq!(
        integrate_definite(x.pow(2), x, zero, Expr::integer(3)).unwrap(),
        Expr::integer(9)
    );
    let limit = sym("b");
    assert_eq!(
        integrate_definite(2 * x, x, zero, limit).unwrap(),
        limit.pow(2)
    );
}

#[test]
fn unsupported_integrands_are_errors_naming_the_term() {
    let x = sym("x");
    let cases = [
        ("gaussian", exp(x.pow(2)), "exp(x^2)"),
        ("tangent", tan(x), "tan(x)"),
        ("root", sqrt(x), "sqrt(x)"),
        ("exp_over_x", exp(x) / x, "exp(x)"),
        ("cubic_denominator", 1 / (x.pow(3) + x + 1), "x^3 + x + 1"),
        ("cubic_with_parameter", 1 / (x.pow(3) + sym("a")), "x^3 + a"),
        ("dilogarithm", log(x + 1) / x, "log(x + 1)"),
        (
            "dilogarithm_times_the_argument",
            (x + 1) * log(x + 1) / x,
            "log(x + 1)",
        ),
        ("logarithm_over_shifted_pole", log(x) / (x + 1), "log(x)"),
        ("exponential_integral", exp(x) * log(x), "log(x)"),
        ("two_logarithms", log(x) * log(x + 1), "log(x)"),
        ("logarithm_of_quadratic", log(x.pow(2) + 1), "log(x^2 + 1)"),
        ("arctangent_squared", atan(x).pow(2), "atan(x)"),
        ("arctangent_over_x", atan(x) / x, "atan(x)"),
        ("absolute_value", abs(x), "abs(x)"),
    ];
    for (name, integrand, named) in cases {
        match integrate(integrand, x) {
            Err(error @ IntegrationError::Unsupported { .. }) => {
                let message = error.to_string();
                assert!(message.contains(named), "{name}: {message}");
                assert!(
                    message.contains("outside what is supported"),
                    "{name}: {message}"
                );
            }
            other => panic!("{name}: expected an unsupported-integrand error, got {other:?}"),
        }
    }
    assert!(matches!(
        integrate(x, x.pow(2)),
        Err(IntegrationError::NotAVariable { .. })
    ));
    assert!(matches!(
        integrate_definite(1 / (x - rat(1, 2)), x, Expr::zero(), Expr::one()),
        Err(IntegrationError::PoleInInterval { .. })
    ));
}
