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

/// y at t from a solution with every symbol given a value.
fn value_at(solution: &OdeSolution, values: &[(Expr, f64)]) -> f64 {
    let values: std::collections::HashMap<Expr, f64> = values.iter().copied().collect();
    solution.solution.eval_f64(&values).unwrap()
}

#[test]
fn an_undecided_discriminant_gives_three_cases_each_verified() {
    // ÿ + 2αẏ + y = 0, y(0) = 1, ẏ(0) = 0, α real: λ² + 2αλ + 1 has discriminant
    // 4α² − 4 = 4(α² − 1), whose sign the assumption "real" does not decide.
    let t = time();
    let alpha = sym("alpha").assume(crate::real());
    let ode = eq(dy(t, 2) + 2 * alpha * dy(t, 1) + y(t), 0);
    let initial = [(0, Expr::from(1)), (1, Expr::from(0))];
    let error = dsolve_with_initial_values(&ode, "y", t, &initial).unwrap_err();
    assert!(
        matches!(error, DsolveError::UndecidedRoots { .. })
            && error.to_string().contains("dsolve_cases")
            && error.to_string().contains("the sign of alpha^2 - 1,"),
        "{error}"
    );
    let DsolveOutcome::Cases(cases) = dsolve_cases(&ode, "y", t, &initial).unwrap() else {
        panic!("the sign of α² − 1 is not decided");
    };
    assert_eq!(cases.discriminant, alpha.pow(2) - 1);
    let conditions: Vec<DiscriminantSign> = cases.cases.iter().map(|case| case.condition).collect();
    assert_eq!(
        conditions,
        [
            DiscriminantSign::Positive,
            DiscriminantSign::Zero,
            DiscriminantSign::Negative
        ]
    );
    for case in &cases.cases {
        assert!(case.solution.constants.is_empty());
        assert!(
            !matches!(case.solution.check, OdeCheck::Failed { .. }),
            "{:?}: {:?}",
            case.condition,
            case.solution.check
        );
    }
    // D > 0, at α = 2: r = −2 ± √3, y = (r₂e^{r₁t} − r₁e^{r₂t})/(r₂ − r₁) (from y(0) = 1,
    // ẏ(0) = 0).
    let (r1, r2) = (-2.0 - 3f64.sqrt(), -2.0 + 3f64.sqrt());
    let expected = (r2 * (r1 * 1.3).exp() - r1 * (r2 * 1.3).exp()) / (r2 - r1);
    let got = value_at(&cases.cases[0].solution, &[(alpha, 2.0), (t, 1.3)]);
    assert!((got - expected).abs() < 1e-12, "{got} vs {expected}");
    // D = 0: the double root −α, y = e^{−αt}(1 + αt) exactly, proved on α² = 1.
    let repeated = &cases.cases[1].solution;
    assert_eq!(repeated.check, OdeCheck::Proved);
    assert_eq!(
        (repeated.solution - exp(-alpha * t) * (1 + alpha * t))
            .expand()
            .unwrap(),
        Expr::from(0)
    );
    // D < 0, at α = 1/2: ω = √(1 − α²), y = e^{−αt}(cos ωt + (α/ω) sin ωt).
    let omega = (1.0f64 - 0.25).sqrt();
    let expected =
        (-0.5f64 * 1.3).exp() * ((omega * 1.3).cos() + 0.5 / omega * (omega * 1.3).sin());
    let oscillating = &cases.cases[2].solution;
    let got = value_at(oscillating, &[(alpha, 0.5), (t, 1.3)]);
    assert!((got - expected).abs() < 1e-12, "{got} vs {expected}");
    assert!(
        oscillating
            .solution
            .has(cos(crate::sqrt(1 - alpha.pow(2)) * t))
    );
}

#[test]
fn the_lab_ode_without_the_interval_assumption_splits_at_alpha_squared_equal_to_two() {
    // ½ÿ + 2αẏ + 4y = γ with α only real: discriminant 4α² − 8 = 4(α² − 2); the
    // particular solution is γ/4 in every case, and the repeated root is −2α.
    let t = time();
    let alpha = sym("alpha").assume(crate::real());
    let gamma = sym("gamma");
    let ode = eq(
        rat(1, 2) * dy(t, 2) + 2 * alpha * dy(t, 1) + 4 * y(t),
        gamma,
    );
    let DsolveOutcome::Cases(cases) = dsolve_cases(&ode, "y", t, &[]).unwrap() else {
        panic!("undecided for real α");
    };
    assert_eq!(cases.discriminant, alpha.pow(2) - 2);
    for case in &cases.cases {
        assert_eq!(
            case.solution.check,
            OdeCheck::Proved,
            "{:?}",
            case.condition
        );
        assert_eq!(case.solution.particular, gamma / 4);
        assert_eq!(case.solution.constants.len(), 2);
    }
    let repeated = &cases.cases[1].solution;
    assert_eq!(
        repeated.homogeneous.expand().unwrap(),
        (exp(-2 * alpha * t) * (sym("C_1") + sym("C_2") * t))
            .expand()
            .unwrap()
    );
    let RootValue::ConjugatePair { imaginary_part, .. } =
        &cases.cases[2].solution.roots.roots[0].value
    else {
        panic!("{:?}", cases.cases[2].solution.roots);
    };
    // λ = −2α ± i·2√(2 − α²).
    assert_eq!(
        (imaginary_part.pow(2) - (8 - 4 * alpha.pow(2)))
            .expand()
            .unwrap(),
        Expr::from(0)
    );
    // With α ∈ (0, 1) the sign is decided and there is one solution.
    let decided = sym("alpha").assume(in_open(0, 1));
    let ode = eq(
        rat(1, 2) * dy(t, 2) + 2 * decided * dy(t, 1) + 4 * y(t),
        gamma,
    );
    assert!(matches!(
        dsolve_cases(&ode, "y", t, &[]).unwrap(),
        DsolveOutcome::Solved(_)
    ));
}

#[test]
fn a_zero_root_stays_in_every_case() {
    // y''' + 2αÿ + ẏ = 0: λ(λ² + 2αλ + 1); the constant C·1 from λ = 0 is in all three cases.
    let t = time();
    let alpha = sym("alpha").assume(crate::real());
    let ode = eq(dy(t, 3) + 2 * alpha * dy(t, 2) + dy(t, 1), 0);
    let DsolveOutcome::Cases(cases) = dsolve_cases(&ode, "y", t, &[]).unwrap() else {
        panic!("undecided for real α");
    };
    assert_eq!(cases.discriminant, alpha.pow(2) - 1);
    for case in &cases.cases {
        let roots = &case.solution.roots;
        assert_eq!(
            roots.roots.iter().map(Root::count).sum::<usize>(),
            3,
            "{roots:?}"
        );
        assert!(
            roots
                .roots
                .iter()
                .any(|root| root.value == RootValue::Exact(Expr::from(0)))
        );
        assert_eq!(case.solution.constants.len(), 3);
        assert!(!matches!(case.solution.check, OdeCheck::Failed { .. }));
    }
}

#[test]
fn the_repeated_root_check_fails_for_the_wrong_condition() {
    // y = e^{−αt}(1 + αt) solves ÿ + 2αẏ + y = 0 where α² − 1 = 0, not where α² − 4 = 0:
    // its residual is (1 − α²)(1 + αt)e^{−αt} + … , a multiple of α² − 1 only.
    let t = time();
    let alpha = sym("alpha").assume(crate::real());
    let ode = eq(dy(t, 2) + 2 * alpha * dy(t, 1) + y(t), 0);
    let operator = linear_operator(&ode, "y", t).unwrap();
    let candidate = exp(-alpha * t) * (1 + alpha * t);
    assert_eq!(
        check_under_vanishing(&operator, candidate, t, alpha.pow(2) - 1).unwrap(),
        OdeCheck::Proved
    );
    assert!(matches!(
        check_under_vanishing(&operator, candidate, t, alpha.pow(2) - 4).unwrap(),
        OdeCheck::Failed { .. }
    ));
}

#[test]
fn stability_verdicts_read_as_words() {
    // The prose form of each verdict, as a report would write it (not the enum's Debug name).
    assert_eq!(
        Stability::AsymptoticallyStable.to_string(),
        "asymptotically stable"
    );
    assert_eq!(Stability::MarginallyStable.to_string(), "marginally stable");
    assert_eq!(Stability::Unstable.to_string(), "unstable");
    assert_eq!(
        Stability::Undecided.to_string(),
        "undecided by the assumptions"
    );
}

#[test]
fn a_solution_that_misses_an_initial_value_is_refused() {
    // y = e^{−2t} solves ẏ + 2y = 0 with y(0) = 1, but not with y(0) = 3: the residual of the
    // initial value, 1 − 3, must fail the check, which the public functions turn into an error.
    let t = time();
    let solution = exp(-2 * t);
    let right = check_initial_values(OdeCheck::Proved, solution, t, &[(0, 1.into())]).unwrap();
    assert_eq!(right, OdeCheck::Proved);
    let wrong = check_initial_values(OdeCheck::Proved, solution, t, &[(0, 3.into())]).unwrap();
    assert_eq!(
        wrong,
        OdeCheck::Failed {
            residual: "-2".to_string()
        }
    );
    let mut refused = dsolve(&eq(dy(t, 1) + 2 * y(t), 0), "y", t).unwrap();
    refused.check = wrong;
    assert!(
        confirmed(&refused)
            .unwrap_err()
            .to_string()
            .starts_with("dsolve: the result could not be confirmed")
    );
    assert_eq!(
        right.to_check().unwrap().to_string(),
        "checked: the solution satisfies every equation exactly"
    );
}
