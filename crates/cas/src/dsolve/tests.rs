//! dsolve against solutions derived by hand (each derivation is in the comment of its case).

use super::*;
use crate::{in_open, rat, sym, time};

fn y(t: Expr) -> Expr {
    func("y", t)
}

fn dy(t: Expr, order: u32) -> Expr {
    func_derivative("y", order, t)
}

#[test]
fn the_lab_ode_has_a_decaying_oscillation_around_gamma_over_4() {
    // ½ÿ + 2αẏ + 4y = γ: λ² + 4αλ + 8 = 0 (times 2), λ = −2α ± i·2√(2 − α²) for α ∈ (0, 1);
    // the particular solution is the constant γ/4.
    let t = time();
    let alpha = sym("alpha").assume(in_open(0, 1));
    let gamma = sym("gamma");
    let ode = eq(
        rat(1, 2) * dy(t, 2) + 2 * alpha * dy(t, 1) + 4 * y(t),
        gamma,
    );
    let solution = dsolve(&ode, "y", t).unwrap();
    assert_eq!(solution.particular, gamma / 4);
    assert_eq!(solution.stability, Stability::AsymptoticallyStable);
    assert_eq!(solution.check, OdeCheck::Proved);
    assert_eq!(solution.constants.len(), 2);
    let RootValue::ConjugatePair {
        real_part,
        imaginary_part,
    } = &solution.roots.roots[0].value
    else {
        panic!("complex roots for α ∈ (0, 1): {:?}", solution.roots);
    };
    assert_eq!(*real_part, -2 * alpha);
    assert_eq!(
        (imaginary_part.pow(2) - (8 - 4 * alpha.pow(2)))
            .expand()
            .unwrap(),
        Expr::from(0)
    );
}

#[test]
fn initial_values_fix_the_constants() {
    // ÿ + y = 0, y(0) = 1, ẏ(0) = 2: y = cos t + 2 sin t.
    let t = time();
    let ode = eq(dy(t, 2) + y(t), 0);
    let solution =
        dsolve_with_initial_values(&ode, "y", t, &[(0, Expr::from(1)), (1, Expr::from(2))])
            .unwrap();
    assert_eq!(solution.solution.expand().unwrap(), cos(t) + 2 * sin(t));
    assert!(solution.constants.is_empty());
    assert_eq!(solution.stability, Stability::MarginallyStable);
}

#[test]
fn repeated_roots_and_resonance_multiply_by_t() {
    // ÿ − 2ẏ + y = eᵗ: λ = 1 twice, and eᵗ resonates twice: y_p = t²eᵗ/2.
    let t = time();
    let ode = eq(dy(t, 2) - 2 * dy(t, 1) + y(t), exp(t));
    let solution = dsolve(&ode, "y", t).unwrap();
    assert_eq!(solution.particular, t.pow(2) * exp(t) / 2);
    assert_eq!(solution.stability, Stability::Unstable);
    assert_eq!(solution.check, OdeCheck::Proved);
    // ÿ + 4y = sin 2t: resonance at 2i: y_p = −t cos(2t)/4.
    let ode = eq(dy(t, 2) + 4 * y(t), sin(2 * t));
    let solution = dsolve(&ode, "y", t).unwrap();
    assert_eq!(solution.particular, -t * cos(2 * t) / 4);
}

#[test]
fn polynomial_forcing_and_first_order_equations() {
    // ẏ + y = t: y_p = t − 1, y_h = C₁e^{−t}.
    let t = time();
    let solution = dsolve(&eq(dy(t, 1) + y(t), t), "y", t).unwrap();
    assert_eq!(solution.particular, t - 1);
    assert_eq!(
        solution.solution.expand().unwrap(),
        sym("C_1") * exp(-t) + t - 1
    );
}

#[test]
fn unsupported_input_is_an_error_naming_the_problem() {
    let t = time();
    let error = dsolve(&eq(dy(t, 1) * y(t) + y(t), 0), "y", t).unwrap_err();
    assert!(
        error
            .to_string()
            .starts_with("dsolve: the equation is nonlinear in y(t): term"),
        "{error}"
    );
    let error = dsolve(&eq(dy(t, 1) + t * y(t), 0), "y", t).unwrap_err();
    assert!(error.to_string().contains("depends on t"), "{error}");
    let error = dsolve(&eq(dy(t, 1) + y(t), crate::log(t)), "y", t).unwrap_err();
    assert!(
        error.to_string().contains("right-hand side term"),
        "{error}"
    );
    let error = dsolve(&eq(sym("x"), 1), "y", t).unwrap_err();
    assert!(matches!(error, DsolveError::NoUnknown { .. }), "{error}");
}

#[test]
fn the_lab_initial_value_problem_gives_the_sheets_self_check_value() {
    // The sheet: α = 4/7, γ = −0.8, y(0) = 1, ẏ(0) = 1 gives y(10) ≈ −0.2 (its self-check).
    let t = time();
    let alpha = sym("alpha").assume(in_open(0, 1));
    let gamma = sym("gamma");
    let ode = eq(
        rat(1, 2) * dy(t, 2) + 2 * alpha * dy(t, 1) + 4 * y(t),
        gamma,
    );
    let solution =
        dsolve_with_initial_values(&ode, "y", t, &[(0, Expr::from(1)), (1, Expr::from(1))])
            .unwrap();
    let values = std::collections::HashMap::from([(alpha, 4.0 / 7.0), (gamma, -0.8), (t, 10.0)]);
    let y_10 = solution.solution.eval_f64(&values).unwrap();
    assert!((y_10 + 0.2).abs() < 0.01, "y(10) = {y_10}");
    eprintln!("{}", solution.solution.to_plain());
    eprintln!("{}", solution.homogeneous.to_plain());
}
