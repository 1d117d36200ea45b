//! The hyperbolic sine and cosine as functions of their own: construction, printing,
//! parsing, evaluation, calculus, transforms and the zero test, each against values derived
//! by hand from `sinh u = (eᵘ − e⁻ᵘ)/2`, `cosh u = (eᵘ + e⁻ᵘ)/2` or computed by the standard
//! library's `f64::sinh` and `f64::cosh`.

use std::collections::HashMap;

use symlab_cas::{
    Expr, Limit, Parsed, RewriteTarget, SignOutcome, ZeroTest, cosh, diff, exp, ilaplace,
    integrate, integrate_definite, is_zero, laplace, limit, parse, positive, print_input,
    print_latex, print_plain, print_typst, real, rewrite, shortest_form, sign_of, simplify, sinh,
    sym, taylor, time, vpa,
};

#[test]
fn construction_applies_the_values_at_zero_and_the_parity() {
    let x = sym("x");
    assert_eq!(sinh(0), Expr::zero());
    assert_eq!(cosh(0), Expr::one());
    assert_eq!(sinh(-x), -sinh(x));
    assert_eq!(cosh(-x), cosh(x));
    assert_eq!(sinh(1 - x), -sinh(x - 1));
    // A float argument is evaluated.
    assert_eq!(
        sinh(Expr::float(0.5).unwrap()),
        Expr::float(0.5f64.sinh()).unwrap()
    );
}

#[test]
fn every_printer_names_the_functions() {
    let x = sym("x");
    let value = sinh(2 * x) / 2 + cosh(x).pow(2);
    assert_eq!(print_plain(sinh(2 * x)), "sinh(2·x)");
    assert_eq!(print_input(value), "cosh(x)^2 + 1/2*sinh(2*x)");
    // Written as the cosine is, with the name's own command.
    assert_eq!(print_latex(cosh(x)), "\\cosh(x)");
    assert_eq!(
        print_latex(cosh(x).pow(2)),
        print_latex(symlab_cas::cos(x).pow(2)).replace("\\cos", "\\cosh")
    );
    assert_eq!(
        print_typst(sinh(x).pow(2)),
        print_typst(symlab_cas::sin(x).pow(2)).replace("sin", "sinh")
    );
    assert_eq!(print_typst(sinh(x)), "sinh(x)");
    // The input form parses back to the same expression.
    assert_eq!(parse(&print_input(value)).unwrap(), Parsed::Expr(value));
}

#[test]
fn evaluation_agrees_with_the_standard_library() {
    let x = sym("x");
    let values = HashMap::from([(x, 0.7)]);
    let value = (sinh(3 * x) - 2 * cosh(x)).eval_f64(&values).unwrap();
    let expected = 2.1f64.sinh() - 2.0 * 0.7f64.cosh();
    assert!((value - expected).abs() < 1e-14, "{value} vs {expected}");
    // sinh(1) = 1.1752011936438014568823818505956…, cosh(1) = 1.5430806348152437784779056207570…
    // (the digits of (e − 1/e)/2 and (e + 1/e)/2).
    assert!(
        vpa(sinh(1), 25)
            .unwrap()
            .to_string()
            .starts_with("1.17520119364380145688238")
    );
    assert!(
        vpa(cosh(1), 25)
            .unwrap()
            .to_string()
            .starts_with("1.54308063481524377847790")
    );
}

#[test]
fn derivatives_follow_sinh_prime_cosh_and_cosh_prime_sinh() {
    let x = sym("x");
    assert_eq!(diff(sinh(x), x).unwrap(), cosh(x));
    assert_eq!(diff(cosh(x), x).unwrap(), sinh(x));
    // The chain rule: d/dx cosh(x²) = 2x·sinh(x²).
    assert_eq!(diff(cosh(x.pow(2)), x).unwrap(), 2 * x * sinh(x.pow(2)));
}

#[test]
fn the_zero_test_knows_cosh_squared_minus_sinh_squared() {
    let [x, y] = [sym("x"), sym("y")];
    assert_eq!(
        is_zero(cosh(x).pow(2) - sinh(x).pow(2) - 1),
        ZeroTest::Proved(true)
    );
    assert_eq!(
        is_zero(sinh(x).pow(2) - cosh(x).pow(2) + 1),
        ZeroTest::Proved(true)
    );
    // The addition theorem sinh(x + y) = sinh x cosh y + cosh x sinh y.
    assert_eq!(
        is_zero(sinh(x + y) - sinh(x) * cosh(y) - cosh(x) * sinh(y)),
        ZeroTest::Proved(true)
    );
    assert!(matches!(
        is_zero(cosh(x) - exp(x)),
        ZeroTest::NumericallyNonzero { .. } | ZeroTest::Proved(false)
    ));
    assert_eq!(
        simplify(cosh(x).pow(2) - sinh(x).pow(2)).unwrap(),
        Expr::one()
    );
}

#[test]
fn integrals_are_the_other_function() {
    let x = sym("x");
    assert_eq!(integrate(sinh(x), x).unwrap(), cosh(x));
    assert_eq!(integrate(cosh(x), x).unwrap(), sinh(x));
    // A linear argument divides by its slope: ∫ sinh(3x + 1) dx = cosh(3x + 1)/3.
    assert_eq!(integrate(sinh(3 * x + 1), x).unwrap(), cosh(3 * x + 1) / 3);
    // ∫ x·cosh(x) dx = x·sinh(x) − cosh(x), by parts.
    let antiderivative = integrate(x * cosh(x), x).unwrap();
    assert_eq!(
        is_zero(antiderivative - (x * sinh(x) - cosh(x))),
        ZeroTest::Proved(true),
        "{}",
        print_plain(antiderivative)
    );
    // ∫₀¹ cosh x dx = sinh 1.
    let definite = integrate_definite(cosh(x), x, Expr::zero(), Expr::one()).unwrap();
    assert_eq!(is_zero(definite - sinh(1)), ZeroTest::Proved(true));
}

#[test]
fn laplace_pairs_of_sinh_and_cosh() {
    // L{sinh(at)} = a/(s² − a²) and L{cosh(at)} = s/(s² − a²).
    let (t, s) = (time(), sym("s"));
    let a = sym("a").assume(positive());
    let image = laplace(sinh(a * t), t, s).unwrap();
    assert_eq!(
        is_zero(image - a / (s.pow(2) - a.pow(2))),
        ZeroTest::Proved(true)
    );
    let image = laplace(cosh(3 * t), t, s).unwrap();
    assert_eq!(is_zero(image - s / (s.pow(2) - 9)), ZeroTest::Proved(true));
}

#[test]
fn inverse_transforms_of_real_symmetric_poles_print_as_hyperbolic_functions() {
    // 1/(s² − 4) = (1/4)·(1/(s − 2) − 1/(s + 2)), so f = (e^(2t) − e^(−2t))/4 = sinh(2t)/2.
    let (t, s) = (time(), sym("s"));
    assert_eq!(ilaplace(1 / (s.pow(2) - 4), s, t).unwrap(), sinh(2 * t) / 2);
    // s/(s² − 9) = (1/2)·(1/(s − 3) + 1/(s + 3)): cosh(3t).
    assert_eq!(ilaplace(s / (s.pow(2) - 9), s, t).unwrap(), cosh(3 * t));
}

#[test]
fn shortest_form_writes_exponential_pairs_as_hyperbolic_functions() {
    let [x, y] = [sym("x"), sym("y")];
    assert_eq!(
        shortest_form(3 * exp(x) - 3 * exp(-x)).unwrap(),
        6 * sinh(x)
    );
    assert_eq!(
        shortest_form(y * exp(2 * x) + y * exp(-2 * x)).unwrap(),
        2 * y * cosh(2 * x)
    );
    // 2eˣ + e⁻ˣ = (2 + 1)·cosh x + (2 − 1)·sinh x: 4 operations (two functions, a product, a
    // sum) against 5 (e⁻ˣ is a division).
    assert_eq!(
        shortest_form(2 * exp(x) + exp(-x)).unwrap(),
        3 * cosh(x) + sinh(x)
    );
    // Exponentials of arguments that are not opposite stay as they are.
    let unpaired = 2 * exp(2 * x) + exp(-x);
    assert_eq!(shortest_form(unpaired).unwrap(), unpaired);
    assert_eq!(shortest_form(exp(x) - exp(-y)).unwrap(), exp(x) - exp(-y));
    // A common factor pairs too: x·e^y − x·e^(−y) = 2x·sinh(y); with different factors
    // (x·e^y − e^(−y)) there is no pair.
    assert_eq!(
        shortest_form(x * exp(y) - x * exp(-y)).unwrap(),
        2 * x * sinh(y)
    );
    assert_eq!(
        shortest_form(x * exp(y) - exp(-y)).unwrap(),
        x * exp(y) - exp(-y)
    );
}

#[test]
fn series_limits_signs_and_the_rewrite() {
    let x = sym("x");
    // sinh x = x + x³/6 + x⁵/120 + …, cosh x = 1 + x²/2 + x⁴/24 + ….
    assert_eq!(
        taylor(sinh(x), x, 0, 6).unwrap(),
        x + x.pow(3) / 6 + x.pow(5) / 120
    );
    assert_eq!(
        taylor(cosh(x), x, 0, 5).unwrap(),
        1 + x.pow(2) / 2 + x.pow(4) / 24
    );
    assert_eq!(
        limit(sinh(x) / x, x, 0).unwrap(),
        Limit::Finite(Expr::one())
    );
    let real_x = sym("x").assume(real());
    assert_eq!(
        sign_of(cosh(real_x)),
        SignOutcome::Positive,
        "cosh is at least 1"
    );
    assert_eq!(sign_of(sinh(real_x)), SignOutcome::Unknown);
    let p = sym("p").assume(positive());
    assert_eq!(sign_of(sinh(p)), SignOutcome::Positive);
    assert_eq!(
        rewrite(sinh(x), RewriteTarget::Exp).unwrap(),
        (exp(x) - exp(-x)) / 2
    );
}

#[test]
fn an_ode_with_a_hyperbolic_forcing_term_is_solved_and_checked() {
    // y'' − 4y = 0 with y(0) = 0, y'(0) = 2: y = A·e^(2t) + B·e^(−2t) with A + B = 0 and
    // 2A − 2B = 2, so A = 1/2, B = −1/2 and y = sinh(2t).
    let t = time();
    let equation = symlab_cas::eq(
        symlab_cas::func_derivative("y", 2, t) - 4 * symlab_cas::func("y", t),
        0,
    );
    let solution =
        symlab_cas::dsolve_with_initial_values(&equation, "y", t, &[(0, 0.into()), (1, 2.into())])
            .unwrap();
    assert_eq!(solution.solution, sinh(2 * t));
    // y' + y = cosh(t): y = C·e^(−t) + eᵗ/4 + t·e^(−t)/2, whose derivative plus itself is
    // (eᵗ + e^(−t))/2; the solver's own check substitutes it back.
    let forced = symlab_cas::eq(
        symlab_cas::func_derivative("y", 1, t) + symlab_cas::func("y", t),
        cosh(t),
    );
    let solution = symlab_cas::dsolve(&forced, "y", t).unwrap();
    let residual = diff(solution.solution, t).unwrap() + solution.solution - cosh(t);
    assert_eq!(is_zero(residual), ZeroTest::Proved(true));
}

#[test]
fn the_checks_of_hyperbolic_results_are_exact() {
    // Each residual cancels once sinh and cosh are exponentials; none needs sample points.
    let (t, s, x) = (time(), sym("s"), sym("x"));
    let exact = |check: symlab_cas::Check| matches!(check, symlab_cas::Check::Exact { .. });
    let back = symlab_cas::ilaplace_verified(1 / (s.pow(2) - 4), s, t).unwrap();
    assert!(exact(back.check.clone()), "{}", back.check);
    let antiderivative = symlab_cas::integrate_verified(x * cosh(x) + exp(x), x).unwrap();
    assert!(
        exact(antiderivative.check.clone()),
        "{}",
        antiderivative.check
    );
    let image = symlab_cas::laplace_verified(t * sinh(2 * t), t, s).unwrap();
    assert!(exact(image.check.clone()), "{}", image.check);
    let forced = symlab_cas::eq(
        symlab_cas::func_derivative("y", 1, t) + symlab_cas::func("y", t),
        cosh(t),
    );
    let solution = symlab_cas::dsolve(&forced, "y", t).unwrap();
    assert!(
        matches!(solution.check, symlab_cas::OdeCheck::Proved),
        "{:?}",
        solution.check
    );
}
