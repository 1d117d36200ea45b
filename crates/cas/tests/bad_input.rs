//! Bad input to the engine: every case is an `Err` or an outcome value whose message names the
//! operation and the reason, never a panic and never a wrong answer.
//!
//! Each test states the mathematical reason the input has no (closed-form) answer, so the
//! expected outcome is derived here, not copied from the engine. The deep-nesting tests run on
//! a thread with a 2 MiB stack (Rust's default for spawned threads) and nest 100 000 levels.

use std::collections::HashMap;

use symlab_cas::{
    CalculusError, DsolveError, Expr, LaplaceError, LinSolution, MathError, Matrix, MatrixError,
    ParseError, SolveError, cos, diff, dsolve, eq, exp, func_derivative, ilaplace, integrate,
    laplace, linsolve, log, matrix, parse, parse_expr, sin, solve, sym, time,
};

/// Runs `work` on a fresh thread with the default 2 MiB stack of spawned threads.
fn on_small_stack<T: Send + 'static>(work: impl FnOnce() -> T + Send + 'static) -> T {
    std::thread::Builder::new()
        .stack_size(2 * 1024 * 1024)
        .spawn(work)
        .expect("spawning a thread")
        .join()
        .expect("the work did not panic or overflow its stack")
}

#[test]
fn division_by_an_exact_zero_is_an_error() {
    let x = sym("x");
    assert_eq!(x.try_div(Expr::zero()), Err(MathError::DivisionByZero));
    assert_eq!(
        Expr::zero().try_pow(Expr::integer(-2)),
        Err(MathError::DivisionByZero)
    );
    // x - x is exactly zero after construction, so dividing by it is dividing by zero.
    assert_eq!(x.try_div(x - x), Err(MathError::DivisionByZero));
    assert_eq!(
        symlab_cas::try_rat(1, 0),
        Err(MathError::DivisionByZero),
        "rat(1, 0)"
    );
    let error = parse("1/(2 - 2)").unwrap_err();
    assert_eq!(
        error.to_string(),
        "parse error at byte 1: division by zero (an exact 0 was raised to a negative power)"
    );
}

#[test]
fn zero_to_the_zero_is_one_by_the_convention_of_polynomials() {
    // 0^0 = 1 is the convention every CAS and the binomial theorem use: (x + 0)^0 = 1 for all x.
    assert_eq!(Expr::zero().try_pow(Expr::zero()), Ok(Expr::one()));
    // A symbolic zero exponent gives 1 even when the base is a symbol that might be 0.
    assert_eq!(sym("x").try_pow(Expr::zero()), Ok(Expr::one()));
    // But 0^x stays unevaluated: its value depends on the sign of x.
    let zero_to_x = Expr::zero().try_pow(sym("x")).unwrap();
    assert!(!zero_to_x.is_number(), "{zero_to_x:?}");
}

#[test]
fn log_of_zero_has_no_finite_value() {
    let value = log(Expr::zero());
    // It stays the unevaluated log(0), and evaluating it numerically says why it fails.
    assert!(!value.is_number());
    let error = value.eval_f64(&HashMap::new()).unwrap_err();
    assert_eq!(
        error.to_string(),
        "the value of `log(0)` is not a finite real number"
    );
    // 1/x at x = 0 likewise.
    let x = sym("x");
    let reciprocal = 1 / x;
    let error = reciprocal.eval_f64(&HashMap::from([(x, 0.0)])).unwrap_err();
    assert!(
        error.to_string().contains("not a finite real number"),
        "{error}"
    );
}

#[test]
fn a_singular_matrix_has_no_inverse_and_says_its_rank() {
    // Row 2 is twice row 1, so the rank is 1.
    let singular = matrix![[1, 2], [2, 4]];
    assert_eq!(singular.det().unwrap(), Expr::zero());
    let error = singular.inv().unwrap_err();
    assert_eq!(error, MatrixError::Singular { size: 2, rank: 1 }, "{error}");
    assert_eq!(
        error.to_string(),
        "the 2×2 matrix is singular (its rank is 1), so it has no inverse"
    );
    let not_square = matrix![[1, 2, 3], [4, 5, 6]];
    assert!(
        not_square
            .inv()
            .unwrap_err()
            .to_string()
            .contains("needs a square matrix, not a 2×3 one")
    );
}

#[test]
fn a_matrix_exponential_without_a_closed_form_says_why() {
    let t = time();
    // s³ − 3s + 1 has no rational root (±1 are not roots), so it is irreducible over Q; its
    // real roots 2cos(2π/9), 2cos(4π/9), 2cos(8π/9) have no real radical form (the casus
    // irreducibilis).
    let companion = matrix![[0, 1, 0], [0, 0, 1], [-1, 3, 0]];
    let error = companion.expm(t).unwrap_err();
    assert!(
        matches!(
            error,
            MatrixError::NoClosedForm {
                operation: "expm",
                ..
            }
        ),
        "{error:?}"
    );
    assert!(
        error
            .to_string()
            .starts_with("expm: the characteristic polynomial has a factor of degree 3"),
        "{error}"
    );
    // With k unknown, k and 1 may be equal (a Jordan block) or not: the form of e^{At} differs.
    let k = sym("k").assume(symlab_cas::positive());
    let error = matrix![[k, 0, 0], [0, 1, 0], [0, 0, 2]]
        .expm(t)
        .unwrap_err();
    assert!(
        error.to_string().contains("are equal depends on values"),
        "{error}"
    );
}

#[test]
fn an_inconsistent_system_is_an_outcome_with_its_proof() {
    // x + y = 1 and 2x + 2y = 3: twice the first equation reads 2 = 3.
    let a = matrix![[1, 1], [2, 2]];
    let b = Matrix::column([1, 3]);
    let analysis = linsolve(&a, &b).unwrap();
    match &analysis.solution {
        LinSolution::None {
            inconsistent_row,
            certificate,
        } => {
            assert_eq!(*inconsistent_row, 1);
            // y·A = 0 and y·b ≠ 0 is what makes it a proof.
            let y_a = certificate.try_mul(&a).unwrap();
            assert!(y_a.is_zero(), "{y_a:?}");
            let y_b = certificate.try_mul(&b).unwrap();
            assert!(!y_b.is_zero());
        }
        other => panic!("expected no solution, got {other:?}"),
    }
    assert_eq!((analysis.rank_a, analysis.rank_augmented), (1, 2));
    // A right-hand side of the wrong shape is an error naming linsolve.
    let error = linsolve(&a, &Matrix::column([1, 2, 3])).unwrap_err();
    assert!(matches!(error, SolveError::RightHandSideShape { .. }));
    assert!(error.to_string().starts_with("linsolve:"), "{error}");
    // A system that is neither linear nor polynomial is an error naming the term.
    let [x, y] = [sym("x"), sym("y")];
    let error = solve(&[eq(x * y, symlab_cas::sin(x)), eq(x + y, 2)], &[x, y]).unwrap_err();
    assert_eq!(
        error.to_string(),
        "solve: equation 1 is not linear in the unknowns: term x*y"
    );
}

#[test]
fn dsolve_rejects_a_nonlinear_equation_naming_the_term() {
    let t = time();
    let y = func_derivative("y", 0, t);
    let y_dot = func_derivative("y", 1, t);
    // ẏ = y² is nonlinear in y.
    let error = dsolve(&eq(y_dot, y.pow(2)), "y", t).unwrap_err();
    assert!(matches!(error, DsolveError::Nonlinear { .. }), "{error:?}");
    let message = error.to_string();
    assert!(
        message.starts_with("dsolve: the equation is nonlinear in y(t)"),
        "{message}"
    );
    // ẏ = sin(y) too.
    let error = dsolve(&eq(y_dot, sin(y)), "y", t).unwrap_err();
    assert!(
        error
            .to_string()
            .starts_with("dsolve: the equation is nonlinear"),
        "{error}"
    );
    // An equation without the unknown.
    let error = dsolve(&eq(t, 1), "y", t).unwrap_err();
    assert!(
        error.to_string().contains("does not contain y(t)"),
        "{error}"
    );
}

#[test]
fn a_transform_outside_the_table_is_an_error_naming_the_term() {
    let t = time();
    let s = sym("s");
    // e^(t²) grows faster than any exponential: it has no Laplace transform at all.
    let error = laplace(exp(t.pow(2)), t, s).unwrap_err();
    assert!(
        matches!(error, LaplaceError::OutsideTable { .. }),
        "{error:?}"
    );
    assert!(
        error
            .to_string()
            .starts_with("laplace: the term exp(t^2) is outside the table"),
        "{error}"
    );
    // log(s) is not a rational function of s.
    let error = ilaplace(log(s), s, t).unwrap_err();
    assert!(
        error.to_string().starts_with("ilaplace: the term log(s)"),
        "{error}"
    );
    // s/(s+1) is not strictly proper: its inverse contains δ(t).
    let error = ilaplace(s / (s + 1), s, t).unwrap_err();
    assert!(
        error.to_string().contains("is not strictly proper"),
        "{error}"
    );
}

#[test]
fn an_unsupported_integral_is_an_error_naming_the_term() {
    let x = sym("x");
    // e^(x²) has no elementary antiderivative (Liouville).
    let error = integrate(exp(x.pow(2)), x).unwrap_err();
    let message = error.to_string();
    assert!(
        message.starts_with("integrate: the term `exp(x^2)` is outside what is supported"),
        "{message}"
    );
    // sin(x)/x neither (it is the sine integral Si).
    let error = integrate(sin(x) / x, x).unwrap_err();
    assert!(error.to_string().starts_with("integrate:"), "{error}");
    // Integrating with respect to a non-symbol.
    let error = integrate(x, x.pow(2)).unwrap_err();
    assert_eq!(
        error.to_string(),
        "cannot integrate with respect to `x^2`: it is not a symbol"
    );
    // Differentiating with respect to a non-symbol is an error too.
    let error = diff(x, x + 1).unwrap_err();
    assert!(
        matches!(error, CalculusError::NotAVariable { .. }),
        "{error:?}"
    );
}

#[test]
fn huge_exponents_stay_symbolic_or_are_refused() {
    // 2^(10^12) has 10^12 bits: it stays an unevaluated power instead of filling memory.
    let huge = Expr::integer(2)
        .try_pow(Expr::integer(1_000_000_000_000))
        .unwrap();
    assert!(!huge.is_number());
    assert_eq!(huge.to_input(), "2^1000000000000");
    // Arithmetic on it stays exact without evaluating it: a quotient by itself is 1, and a
    // product with 2 keeps the two factors.
    assert_eq!(huge / huge, Expr::one());
    assert_eq!((huge * 2).to_input(), "2*2^1000000000000");
    // x^(10^18) differentiates by the power rule without expanding anything.
    let x = sym("x");
    let derivative = diff(x.pow(Expr::integer(1_000_000_000_000_000_000)), x).unwrap();
    assert_eq!(
        derivative.to_input(),
        "1000000000000000000*x^999999999999999999"
    );
    // Expanding (x + y)^(10^6) would build 10^6 + 1 terms with coefficients of up to
    // 10^6 bits: refused with the size, instead of running out of memory.
    let y = sym("y");
    let error = (x + y).pow(1_000_000).expand().unwrap_err();
    assert!(matches!(error, MathError::TooLarge { .. }), "{error:?}");
    assert!(error.to_string().starts_with("expand:"), "{error}");
    // simplify keeps such a power whole instead of computing its 2.8 million bits (it ran
    // for minutes before; found by tests/fuzz.rs).
    let third_to_a_huge_power = Expr::rational(symlab_cas::Rational::new(1, 3).unwrap())
        .try_pow(Expr::integer(1_771_561))
        .unwrap();
    let value = symlab_cas::tan(y) * third_to_a_huge_power;
    assert_eq!(symlab_cas::simplify(value).unwrap(), value);
    // (sqrt(1/3))^(7^8 + 7) = (1/3)^2882404: the root reduction keeps 3^2882404 a power
    // instead of computing its 4.6 million bits (five minutes before; found by tests/fuzz.rs).
    let root_power = symlab_cas::parse_expr("(sqrt(1/3))^(7^8 + 7)").unwrap();
    let simplified = symlab_cas::simplify(root_power).unwrap();
    let keeps_the_power = |pair: &symlab_cas::Pair| {
        pair.rest == Expr::integer(3) && pair.coefficient == Expr::integer(2_882_404)
    };
    let kept = match simplified.view() {
        symlab_cas::View::Mul { factors, .. } => factors.iter().any(keeps_the_power),
        _ => false,
    };
    assert!(kept, "the power was computed out");
    // A float power that overflows is an error, not an infinity.
    let float = Expr::float(10.0).unwrap();
    assert_eq!(
        float.try_pow(Expr::integer(400)),
        Err(MathError::FloatOverflow)
    );
}

#[test]
fn parse_errors_say_where_and_what_was_expected() {
    let cases = [
        ("5*x1 +", "parse error at byte 6: expected an expression"),
        ("(x + 1", "parse error at byte 6: expected `)`"),
        (
            "x $ y",
            "parse error at byte 2: expected an operator or the end of the input",
        ),
    ];
    for (text, expected) in cases {
        assert_eq!(parse(text).unwrap_err().to_string(), expected, "{text}");
    }
    // Nesting beyond the parser's limit is an error, not a stack overflow, even on a small
    // stack.
    let deep = format!("{}x{}", "(".repeat(100_000), ")".repeat(100_000));
    let error = on_small_stack(move || parse_expr(&deep).unwrap_err());
    assert!(matches!(error, ParseError::TooDeep { .. }), "{error:?}");
    assert!(error.to_string().contains("nesting deeper than"), "{error}");
    // An equation where an expression was wanted.
    assert!(
        parse_expr("x = 1")
            .unwrap_err()
            .to_string()
            .contains("an expression without `=`")
    );
}

/// Depth of the nested expressions below: 20 000 levels of a recursive walk take tens of MiB
/// of stack in a debug build, ten times what a 2 MiB thread holds, so without the guards of
/// the engine's `stack` module every walk below overflows. `SYMLAB_NESTING_DEPTH` sets
/// another depth (RELIABILITY.md records a run at 100 000; that is not the default because
/// these tests run unoptimised).
fn depth() -> usize {
    std::env::var("SYMLAB_NESTING_DEPTH")
        .ok()
        .and_then(|depth| depth.parse().ok())
        .unwrap_or(20_000)
}

/// `e_depth()` of `e_0 = x`, `e_k = sin(e_(k-1)) + x`, built bottom-up.
fn nested_sines(x: Expr) -> Expr {
    let mut value = x;
    for _ in 0..depth() {
        value = sin(value) + x;
    }
    value
}

#[test]
fn deeply_nested_expressions_print_without_overflowing_the_stack() {
    let (plain_length, typst_length, input) = on_small_stack(|| {
        let value = nested_sines(sym("x"));
        (
            value.to_plain().len(),
            symlab_cas::print_typst(value).len(),
            value.to_input(),
        )
    });
    // Every level adds `sin(`, `)` and ` + x` to the innermost `x`.
    assert_eq!(input.len(), depth() * "sin() + x".len() + 1);
    assert_eq!(input.matches("sin(").count(), depth());
    for length in [plain_length, typst_length] {
        assert!(length > depth() * 5, "{length}");
    }
    // LaTeX asks at every call whether the argument holds a fraction (to size the
    // parentheses), which looks at the whole argument: quadratic in the depth, so a tenth.
    let latex = on_small_stack(|| {
        let mut value = sym("x");
        for _ in 0..depth() / 10 {
            value = sin(value) + sym("x");
        }
        value.to_latex()
    });
    assert_eq!(latex.matches("\\sin").count(), depth() / 10);
}

#[test]
fn deeply_nested_expressions_substitute_differentiate_and_evaluate() {
    on_small_stack(|| {
        let [x, y] = [sym("x"), sym("y")];
        let value = nested_sines(x);
        // subs rebuilds every level.
        let substituted = value.subs(x, y).unwrap();
        assert_eq!(substituted, nested_sines(y));
        assert!(substituted.has(y) && !substituted.has(x));
        assert_eq!(substituted.free_symbols(), vec![y]);
        // The chain rule by hand: e_k' = cos(e_(k-1))·e_(k-1)' + 1 with e_0' = 1.
        let derivative = diff(value, x).unwrap();
        let (mut level, mut expected) = (x, Expr::one());
        for _ in 0..depth() {
            expected = cos(level) * expected + 1;
            level = sin(level) + x;
        }
        assert_eq!(level, value);
        assert_eq!(derivative, expected);
        // expand changes nothing here (there are no products of sums), at every level.
        assert_eq!(value.expand().unwrap(), value);
        // Numerically: the iteration v ↦ sin(v) + x from v = x, computed directly.
        let x_value = 0.5f64;
        let mut direct = x_value;
        for _ in 0..depth() {
            direct = direct.sin() + x_value;
        }
        let evaluated = value.eval_f64(&HashMap::from([(x, x_value)])).unwrap();
        assert!((evaluated - direct).abs() < 1e-9, "{evaluated} vs {direct}");
    });
}

#[test]
fn deeply_nested_products_and_sums_compare_substitute_and_print() {
    on_small_stack(|| {
        let [x, y, z] = [sym("x"), sym("y"), sym("z")];
        // x·(x·(… + 1) + 1): products and sums alternate, and two such towers that differ
        // only at the bottom compare level by level down to it.
        let tower = |bottom: Expr, depth: usize| {
            let mut value = bottom;
            for _ in 0..depth {
                value = x * (value + 1);
            }
            value
        };
        let left = tower(y, depth());
        let right = tower(z, depth());
        assert_ne!(left, right);
        // The canonical order puts y before z, at the bottom as at the top.
        assert_eq!(left.cmp(&right), y.cmp(&z));
        assert_eq!(left.subs(y, z).unwrap(), right);
        let sum = left + right;
        assert_eq!(sum.subs(z, y).unwrap(), 2 * left);
        // Printing orders the terms of every sum by degree, which looks at the whole sum
        // below it: quadratic in the depth, so a tenth of the depth here (still far beyond
        // what fits a 2 MiB stack without the guards of `crate::stack`).
        let printed = tower(y, depth() / 10).to_input();
        assert_eq!(printed.len(), depth() / 10 * "x*( + 1)".len() + 1);
        assert!(printed.starts_with("x*(x*(x*("), "{}", &printed[..40]);
    });
}
