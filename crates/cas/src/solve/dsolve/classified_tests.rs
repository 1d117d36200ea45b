//! Tests of `dsolve_classified`: one case per class, each against a solution derived by hand
//! in the comment above it, and the declines.

use crate::assume::sym;
use crate::calculus::{func, func_derivative, time};
use crate::equation::{Equation, eq};
use crate::expr::Expr;
use crate::ops::{cos, exp, log, rat, sin, sqrt, tan};
use crate::simplify::{ZeroTest, is_zero};

use super::{DsolveError, InitialValues, OdeCheck, OdeClass, OdeSolutionForm, dsolve_classified};

fn y() -> Expr {
    func("y", time())
}

fn dy(order: u32) -> Expr {
    func_derivative("y", order, time())
}

/// Solves with y⁽ᵏ⁾(`point`) = values[k], asserts the class and that the solution equals
/// `expected` (by normal form) and checked itself.
fn check(equation: Equation, point: i64, values: &[Expr], class: OdeClass, expected: Expr) {
    let initial: Vec<(u32, Expr)> = values
        .iter()
        .enumerate()
        .map(|(order, value)| (order as u32, *value))
        .collect();
    let solved = dsolve_classified(&equation, "y", time(), &InitialValues::at(point, &initial))
        .unwrap_or_else(|error| panic!("{}: {error}", equation.lhs.to_input()));
    assert_eq!(solved.class, class, "{}", equation.lhs.to_input());
    assert!(
        !matches!(solved.check, OdeCheck::Failed { .. }),
        "{:?}",
        solved.check
    );
    let solution = solved
        .solution()
        .unwrap_or_else(|| panic!("one explicit branch expected, got {:?}", solved.form));
    assert_eq!(
        is_zero(solution - expected),
        ZeroTest::Proved(true),
        "{} ≠ {}",
        solution.to_input(),
        expected.to_input()
    );
    assert!(solved.constants.is_empty());
}

#[test]
fn linear_with_variable_coefficients_by_the_integrating_factor() {
    let t = time();
    // t·y' + y = (t·y)' = 0, so t·y = 2 with y(1) = 2.
    check(
        eq(t * dy(1) + y(), 0),
        1,
        &[2.into()],
        OdeClass::Linear,
        2 / t,
    );
    // μ = t: (t·y)' = t², t·y = t³/3 + C, y(1) = 1 gives C = 2/3.
    check(
        eq(dy(1) + y() / t, t),
        1,
        &[1.into()],
        OdeClass::Linear,
        t.pow(2) / 3 + rat(2, 3) / t,
    );
    // μ = e^{t²}: (e^{t²}y)' = t·e^{t²}, e^{t²}y = e^{t²}/2 + C, y(0) = 1 gives C = 1/2.
    check(
        eq(dy(1) + 2 * t * y(), t),
        0,
        &[1.into()],
        OdeClass::Linear,
        rat(1, 2) + exp(-t.pow(2)) / 2,
    );
    // μ = t²: (t²y)' = t²·t = t³, t²y = t⁴/4 + C, y(1) = 0 gives C = −1/4.
    check(
        eq(t * dy(1) + 2 * y(), t.pow(2)),
        1,
        &[0.into()],
        OdeClass::Linear,
        t.pow(2) / 4 - rat(1, 4) / t.pow(2),
    );
}

#[test]
fn constant_coefficients_with_a_forcing_outside_the_table_use_the_integrating_factor() {
    let t = time();
    // y' − 2y = e^{2t}/t is outside undetermined coefficients; with y(1) = 0: μ = e^{−2t},
    // (e^{−2t}y)' = 1/t, e^{−2t}y = log t, y = e^{2t}·log t.
    check(
        eq(dy(1) - 2 * y(), exp(2 * t) / t),
        1,
        &[0.into()],
        OdeClass::Linear,
        exp(2 * t) * log(t),
    );
}

#[test]
fn the_general_solution_keeps_its_constant() {
    let t = time();
    let solved =
        dsolve_classified(&eq(t * dy(1) + y(), 0), "y", t, &InitialValues::none()).unwrap();
    let c = sym("C_1");
    assert_eq!(solved.solution(), Some(c / t));
    assert_eq!(solved.constants, vec![c]);
    assert_eq!(solved.check, OdeCheck::Proved);
}

#[test]
fn bernoulli_through_v_equal_to_a_power_of_y() {
    let t = time();
    // Logistic y' = y − y²: v = 1/y, v' = 1 − v, v(0) = 2, v = 1 + e^{−t}.
    check(
        eq(dy(1), y() - y().pow(2)),
        0,
        &[rat(1, 2)],
        OdeClass::Bernoulli,
        1 / (1 + exp(-t)),
    );
    // y' = y − y³: v = y^{−2}, v' = −2v + 2, v(0) = 4, v = 1 + 3e^{−2t}, y = v^{−1/2} > 0.
    check(
        eq(dy(1), y() - y().pow(3)),
        0,
        &[rat(1, 2)],
        OdeClass::Bernoulli,
        (1 + 3 * exp(-2 * t)).pow(rat(-1, 2)),
    );
    // y' + y/t = t·y²: v = 1/y, v' − v/t = −t, μ = 1/t, (v/t)' = −1, v = −t² + C·t,
    // v(1) = 1 gives C = 2.
    check(
        eq(dy(1) + y() / t, t * y().pow(2)),
        1,
        &[1.into()],
        OdeClass::Bernoulli,
        1 / (2 * t - t.pow(2)),
    );
}

#[test]
fn separable_equations_solved_for_y() {
    let t = time();
    // The logistic y' = y − y² with y(0) = 0: v = 1/y has no initial value, so Bernoulli
    // gives way to separation, y/(y − 1) = K·eᵗ with K = 0: the equilibrium y = 0.
    check(
        eq(dy(1), y() - y().pow(2)),
        0,
        &[0.into()],
        OdeClass::Separable,
        Expr::zero(),
    );
    // y' = t·y²: −1/y = t²/2 − 1 with y(0) = 1.
    check(
        eq(dy(1), t * y().pow(2)),
        0,
        &[1.into()],
        OdeClass::Separable,
        2 / (2 - t.pow(2)),
    );
    // y' = t/y: y²/2 = t²/2 + 2 with y(0) = 2, the positive root.
    check(
        eq(y() * dy(1), t),
        0,
        &[2.into()],
        OdeClass::Separable,
        sqrt(t.pow(2) + 4),
    );
    // The negative root when y(0) = −2.
    check(
        eq(y() * dy(1), t),
        0,
        &[Expr::integer(-2)],
        OdeClass::Separable,
        -sqrt(t.pow(2) + 4),
    );
    // y' = 1 + y²: atan(y) = t with y(0) = 0.
    check(
        eq(dy(1), 1 + y().pow(2)),
        0,
        &[0.into()],
        OdeClass::Separable,
        tan(t),
    );
    // y' = y² − 1: ½log(y − 1) − ½log(y + 1) = t + C, (y − 1)/(y + 1) = K·e^{2t}; y(0) = 0
    // gives K = −1, y = (1 − e^{2t})/(1 + e^{2t}).
    check(
        eq(dy(1), y().pow(2) - 1),
        0,
        &[0.into()],
        OdeClass::Separable,
        (1 - exp(2 * t)) / (1 + exp(2 * t)),
    );
    // y' = e^{t}/y²·… : y²·y' = e^t, y³/3 = e^t − 1/3 + 3 with y(0) = 2... written as
    // y³ = 3e^t + 5.
    check(
        eq(y().pow(2) * dy(1), exp(t)),
        0,
        &[2.into()],
        OdeClass::Separable,
        (3 * exp(t) + 5).pow(rat(1, 3)),
    );
}

#[test]
fn exact_equations_explicit_and_implicit() {
    let t = time();
    // (2t + y) + (t + 2y)·y' = 0: F = t² + t·y + y², F(0, 1) = 1, the root with y(0) = 1:
    // y = (−t + √(4 − 3t²))/2.
    check(
        eq(2 * t + y() + (t + 2 * y()) * dy(1), 0),
        0,
        &[1.into()],
        OdeClass::Exact,
        (-t + sqrt(4 - 3 * t.pow(2))) / 2,
    );
    // 2ty + (t² + 3y²)·y' = 0: F = t²y + y³ = 2 with y(1) = 1, a cubic in y: implicit.
    let solved = dsolve_classified(
        &eq(2 * t * y() + (t.pow(2) + 3 * y().pow(2)) * dy(1), 0),
        "y",
        t,
        &InitialValues::at(1, &[(0, 1.into())]),
    )
    .unwrap();
    assert_eq!(solved.class, OdeClass::Exact);
    assert_eq!(
        solved.form,
        OdeSolutionForm::Implicit(eq(t.pow(2) * y() + y().pow(3), 2))
    );
    assert_eq!(solved.check, OdeCheck::Proved);
    // (y·cos t + 2t·e^y) + (sin t + t²·e^y − 1)·y' = 0: ∂M/∂y = cos t + 2t·e^y = ∂N/∂t,
    // F = ∫M dt = y·sin t + t²·e^y, plus ∫(N − ∂F/∂y) dy = ∫−1 dy = −y; F(0, 0) = 0.
    let solved = dsolve_classified(
        &eq(
            y() * cos(t) + 2 * t * exp(y()) + (sin(t) + t.pow(2) * exp(y()) - 1) * dy(1),
            0,
        ),
        "y",
        t,
        &InitialValues::at(0, &[(0, 0.into())]),
    )
    .unwrap();
    assert_eq!(solved.class, OdeClass::Exact);
    let OdeSolutionForm::Implicit(relation) = solved.form else {
        panic!("implicit expected, got {:?}", solved.form)
    };
    let expected = y() * sin(t) + t.pow(2) * exp(y()) - y();
    assert!((relation.lhs - expected).expand().unwrap().is_zero());
    assert!(relation.rhs.is_zero());
    assert_eq!(solved.check, OdeCheck::Proved);
}

#[test]
fn euler_cauchy_in_its_three_root_cases() {
    let t = time();
    // r(r − 1) − 2 = 0: r = 2, −1; y = C₁t² + C₂/t, y(1) = 1, y'(1) = 0: C₁ = 1/3, C₂ = 2/3.
    check(
        eq(t.pow(2) * dy(2) - 2 * y(), 0),
        1,
        &[1.into(), 0.into()],
        OdeClass::EulerCauchy,
        t.pow(2) / 3 + rat(2, 3) / t,
    );
    // r(r − 1) + 3r + 1 = (r + 1)²: y = (C₁ + C₂ log t)/t, y(1) = 1, y'(1) = 0: C₁ = C₂ = 1.
    check(
        eq(t.pow(2) * dy(2) + 3 * t * dy(1) + y(), 0),
        1,
        &[1.into(), 0.into()],
        OdeClass::EulerCauchy,
        (1 + log(t)) / t,
    );
    // r² + 1 = 0: y = C₁cos(log t) + C₂sin(log t), y(1) = 1, y'(1) = 1: C₁ = C₂ = 1.
    check(
        eq(t.pow(2) * dy(2) + t * dy(1) + y(), 0),
        1,
        &[1.into(), 1.into()],
        OdeClass::EulerCauchy,
        cos(log(t)) + sin(log(t)),
    );
    // t²y'' − 2y = t: y_p = A·t with −2A = 1 − 0, A = −1/2; y(1) = 0, y'(1) = 0:
    // C₁ + C₂ = 1/2, 2C₁ − C₂ = 1/2, C₁ = 1/3, C₂ = 1/6.
    check(
        eq(t.pow(2) * dy(2) - 2 * y(), t),
        1,
        &[0.into(), 0.into()],
        OdeClass::EulerCauchy,
        t.pow(2) / 3 + rat(1, 6) / t - t / 2,
    );
    // Divided by t²: y'' + y'/t − y/t² = 0 is t²y'' + ty' − y = 0, r = ±1,
    // y(1) = 2, y'(1) = 0: C₁ = C₂ = 1.
    check(
        eq(dy(2) + dy(1) / t - y() / t.pow(2), 0),
        1,
        &[2.into(), 0.into()],
        OdeClass::EulerCauchy,
        t + 1 / t,
    );
}

#[test]
fn constant_coefficients_keep_their_route() {
    let t = time();
    // y' + 2y = 0: y = y(0)·e^{−2t}; from y(1) = 3, y = 3e^{2 − 2t}.
    check(
        eq(dy(1) + 2 * y(), 0),
        0,
        &[3.into()],
        OdeClass::ConstantCoefficients,
        3 * exp(-2 * t),
    );
    check(
        eq(dy(1) + 2 * y(), 0),
        1,
        &[3.into()],
        OdeClass::ConstantCoefficients,
        3 * exp(2 - 2 * t),
    );
}

#[test]
fn declines_say_why() {
    let t = time();
    let none = InitialValues::none();
    let error = dsolve_classified(&eq(dy(1), sin(t * y())), "y", t, &none).unwrap_err();
    assert!(matches!(error, DsolveError::Unclassified { .. }), "{error}");
    assert!(
        error
            .to_string()
            .contains("not linear, Bernoulli, separable or exact")
    );
    // μ = e^{t²} and ∫e^{t²} dt is not elementary.
    let error = dsolve_classified(&eq(dy(1) + 2 * t * y(), 1), "y", t, &none).unwrap_err();
    assert!(error.to_string().contains("exp(t^2)"), "{error}");
    let error = dsolve_classified(
        &eq(t.pow(2) * dy(2) - 2 * y(), 0),
        "y",
        t,
        &InitialValues::at(0, &[(0, 1.into()), (1, 0.into())]),
    )
    .unwrap_err();
    assert!(
        matches!(error, DsolveError::SingularInitialPoint { .. }),
        "{error}"
    );
    let error = dsolve_classified(&eq(dy(2) + t * y(), 0), "y", t, &none).unwrap_err();
    assert!(error.to_string().contains("Euler–Cauchy"), "{error}");
    let error = dsolve_classified(&eq(dy(1).pow(2), y()), "y", t, &none).unwrap_err();
    assert!(error.to_string().contains("not linear in y'(t)"), "{error}");
}
