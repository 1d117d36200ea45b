//! Data-driven tests of construction, assumptions and the operations, one
//! line per case: a computed value and the input form it must print as.

use std::collections::HashMap;

use symlab_cas::{
    CalculusError, EvalError, Expr, MathError, ParseError, Parsed, SignOutcome, SpotCheck, View,
    abs, coord, cos, diff, diff_n, dt, eq, exp, func, func_derivative, heaviside, in_closed,
    in_open, integer, log, negative, nonnegative, parse, parse_expr, positive, rat, real, sign,
    sign_of, sin, sqrt, sym, syms, tan, time, try_rat,
};

/// Compares every case's input form with its expected text and reports all
/// mismatches at once.
fn check(cases: &[(&str, Expr, &str)]) {
    let failures: Vec<String> = cases
        .iter()
        .filter(|(_, value, expected)| value.to_input() != *expected)
        .map(|(name, value, expected)| {
            format!("{name}: got `{}`, expected `{expected}`", value.to_input())
        })
        .collect();
    assert!(
        failures.is_empty(),
        "{} failing case(s):\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn canonical_construction_rules() {
    let [x, y, z] = syms!(x, y, z);
    let two = Expr::from(2);
    check(&[
        (
            "flatten nested sums",
            (x + y) + (z + 1) + 2,
            "x + y + z + 3",
        ),
        ("like terms", 2 * x + 3 * x, "5*x"),
        ("like terms cancel", x - x, "0"),
        ("like products", 2 * x * y + y * x, "3*x*y"),
        ("equal bases", x * x.pow(2), "x^3"),
        ("equal bases cancel", x.pow(2) / x.pow(2), "1"),
        ("symbolic exponents add", x.pow(y) * x.pow(z), "x^(y + z)"),
        ("zero power", x.pow(0), "1"),
        ("unit power", x.pow(1), "x"),
        ("zero factor", Expr::zero() * x, "0"),
        ("float zero factor is kept", 0.0 * x, "0.0*x"),
        ("unit factor", Expr::one() * x, "x"),
        ("exact folding", rat(1, 2) + rat(1, 3), "5/6"),
        ("float folding", rat(1, 2) + 0.25, "0.75"),
        ("float coefficient", rat(1, 2) * x + 0.5 * x, "1.0*x"),
        ("sqrt 8", sqrt(8), "2*sqrt(2)"),
        ("sqrt 4", sqrt(4), "2"),
        ("sqrt of fraction", sqrt(rat(9, 8)), "3/4*sqrt(2)"),
        ("power with integer part", two.pow(rat(5, 2)), "4*sqrt(2)"),
        (
            "cube roots combine",
            two.pow(rat(1, 3)) * Expr::from(4).pow(rat(1, 3)),
            "2",
        ),
        ("square roots combine", sqrt(2) * sqrt(2), "2"),
        ("exact negative power", two.pow(-3), "1/8"),
        (
            "power of power with integer outer",
            x.pow(rat(1, 2)).pow(4),
            "x^2",
        ),
        (
            "square root of square kept for complex x",
            sqrt(x.pow(2)),
            "sqrt(x^2)",
        ),
        ("product power distributes", (2 * x * y).pow(2), "4*x^2*y^2"),
        ("positive coefficient leaves root", sqrt(9 * x), "3*sqrt(x)"),
        ("number times sum stays a product", 2 * (x + 1), "2*(x + 1)"),
        (
            "scaled sum distributes as a term",
            z + 2 * (x + 1),
            "2*x + z + 2",
        ),
        ("negated difference stays a product", -(x - y), "-(x - y)"),
        (
            "subtracted difference distributes",
            z - (x - y),
            "-x + y + z",
        ),
        ("scaled sum in a quotient", 2 * (x + 1) / y, "2*(x + 1)/y"),
        ("sin odd", sin(-x), "-sin(x)"),
        ("cos even", cos(-x), "cos(x)"),
        ("tan odd", tan(-2 * x), "-tan(2*x)"),
        ("sin of reversed difference", sin(y - x) + sin(x - y), "0"),
        ("cos of reversed difference", cos(y - x) - cos(x - y), "0"),
        (
            "special values",
            sin(0) + cos(0) + exp(0) + log(1) + tan(0),
            "2",
        ),
        ("exp of log", exp(log(x)), "x"),
        ("float argument evaluated", cos(0.0), "1.0"),
        ("abs of number", abs(-3) + abs(rat(-1, 2)), "7/2"),
        ("sign of number", sign(-5) + sign(0) + sign(rat(1, 3)), "0"),
        ("heaviside at zero", heaviside(0), "1/2"),
        ("abs even", abs(-x), "abs(x)"),
        (
            "rational power of product with negative coefficient stays",
            sqrt(-2 * x),
            "sqrt(-2*x)",
        ),
    ]);
}

#[test]
fn construction_order_does_not_matter() {
    let [x, y, z] = syms!(x, y, z);
    let orders = [
        x.pow(2) * y + 3 * z - sin(x) + 1,
        1 - sin(x) + 3 * z + y * x.pow(2),
        3 * z + (1 + y * x * x) - sin(x),
    ];
    for value in orders {
        assert_eq!(value, orders[0]);
        assert_eq!(value.to_latex(), orders[0].to_latex());
    }
}

#[test]
fn assumptions_and_signs() {
    let alpha = sym("alpha").assume(in_open(0, 1));
    let omega = sym("omega").assume(real());
    let r = sym("r").assume(positive());
    let n = sym("n").assume(integer());
    let u = sym("u").assume(nonnegative());
    let v = sym("v").assume(negative());
    let w = sym("w").assume(in_closed(-1, 2));
    let x = sym("x");
    let cases = [
        ("8 - 4 alpha^2", 8 - 4 * alpha.pow(2), SignOutcome::Positive),
        ("alpha - 1", alpha - 1, SignOutcome::Negative),
        ("omega^2", omega.pow(2), SignOutcome::Nonnegative),
        ("omega^2 + 1", omega.pow(2) + 1, SignOutcome::Positive),
        ("r * alpha", r * alpha, SignOutcome::Positive),
        ("-r", -r, SignOutcome::Negative),
        ("exp(omega)", exp(omega), SignOutcome::Positive),
        ("u", u, SignOutcome::Nonnegative),
        ("u + r", u + r, SignOutcome::Positive),
        ("v * r", v * r, SignOutcome::Negative),
        ("w", w, SignOutcome::Unknown),
        ("w + 1", w + 1, SignOutcome::Nonnegative),
        ("n", n, SignOutcome::Unknown),
        ("complex x", x, SignOutcome::Unknown),
        ("x^2 for complex x", x.pow(2), SignOutcome::Unknown),
        ("abs(x)", abs(x), SignOutcome::Nonnegative),
        ("1/r", 1 / r, SignOutcome::Positive),
        ("sqrt(r)", sqrt(r), SignOutcome::Positive),
        ("zero", Expr::zero(), SignOutcome::Zero),
        ("one third", rat(1, 3), SignOutcome::Positive),
        ("sin(omega) + 2", sin(omega) + 2, SignOutcome::Positive),
        ("log(r)", log(r), SignOutcome::Unknown),
        ("log(alpha)", log(alpha), SignOutcome::Negative),
    ];
    for (name, value, expected) in cases {
        assert_eq!(
            sign_of(value),
            expected,
            "sign of {name} = {}",
            value.to_input()
        );
    }
    check(&[
        ("sqrt of omega^4", sqrt(omega.pow(4)), "omega^2"),
        ("sqrt of omega^2", sqrt(omega.pow(2)), "abs(omega)"),
        ("sqrt of r^2", sqrt(r.pow(2)), "r"),
        ("abs of nonnegative", abs(u), "u"),
        ("abs of negative", abs(v), "-v"),
        ("abs squared of real", abs(omega).pow(2), "omega^2"),
        ("sign of positive", sign(r), "1"),
        ("heaviside of positive", heaviside(r) + heaviside(v), "1"),
    ]);
    assert_ne!(
        sym("a"),
        sym("a").assume(positive()),
        "assumptions are part of a symbol's identity"
    );
    assert_eq!(sym("a").assume(positive()), sym("a").assume(positive()));
    assert!(
        sym("a")
            .assume(positive())
            .try_assume(in_open(-2, -1))
            .is_err()
    );
    assert!((x + 1).try_assume(positive()).is_err());
}

#[test]
fn substitution() {
    let [x, y, z] = syms!(x, y, z);
    let t = time();
    let y_t = func("f", t);
    check(&[
        ("one pair", (x.pow(2) + y).subs(x, 3).unwrap(), "y + 9"),
        (
            "simultaneous swap",
            (x + 2 * y).subs_many(&[(x, y), (y, x)]).unwrap(),
            "2*x + y",
        ),
        (
            "sequential",
            (x + 2 * y).subs_sequential(&[(x, y), (y, z)]).unwrap(),
            "3*z",
        ),
        (
            "whole subexpression",
            (sin(x) + sin(x).pow(2)).subs(sin(x), y).unwrap(),
            "y^2 + y",
        ),
        (
            "derivative at a point",
            y_t.dot().subs(t, 0).unwrap(),
            "f'(0)",
        ),
        (
            "coordinate velocity",
            (coord("q").dot().pow(2)).subs(coord("q").dot(), 2).unwrap(),
            "4",
        ),
    ]);
    assert_eq!((1 / x).subs(x, 0), Err(MathError::DivisionByZero));
}

#[test]
fn differentiation() {
    let [x, y] = syms!(x, y);
    let q = coord("q");
    check(&[
        ("power rule", diff(x.pow(5), x).unwrap(), "5*x^4"),
        (
            "product rule",
            diff(x * sin(x), x).unwrap(),
            "x*cos(x) + sin(x)",
        ),
        ("chain rule", diff(exp(2 * x), x).unwrap(), "2*exp(2*x)"),
        ("quotient", diff(1 / x, x).unwrap(), "-1/x^2"),
        ("sqrt", diff(sqrt(x), x).unwrap(), "1/(2*sqrt(x))"),
        ("log", diff(log(x), x).unwrap(), "1/x"),
        ("tan", diff(tan(x), x).unwrap(), "tan(x)^2 + 1"),
        ("abs", diff(abs(x), x).unwrap(), "sign(x)"),
        (
            "symbolic exponent",
            diff(y.pow(x), x).unwrap(),
            "y^x*log(y)",
        ),
        ("other symbol constant", diff(y.pow(2), x).unwrap(), "0"),
        ("second order", diff_n(x.pow(3), x, 2).unwrap(), "6*x"),
        ("time derivative of coordinate", dt(q).unwrap(), "q'(t)"),
        ("dot", q.dot().dot(), "q''(t)"),
        (
            "chain rule through coordinate",
            dt(cos(q)).unwrap(),
            "-q'(t)*sin(q(t))",
        ),
        (
            "velocity as variable",
            diff(q.dot().pow(2) * q, q.dot()).unwrap(),
            "2*q(t)*q'(t)",
        ),
        (
            "coordinate as variable",
            diff(q.dot().pow(2) * sin(q), q).unwrap(),
            "q'(t)^2*cos(q(t))",
        ),
        (
            "explicit time",
            dt(time().pow(2) * q).unwrap(),
            "t^2*q'(t) + 2*t*q(t)",
        ),
    ]);
    assert!(matches!(
        diff(x, x + 1),
        Err(CalculusError::NotAVariable { .. })
    ));
}

#[test]
fn expansion_and_structure() {
    let [x, y, a, b] = syms!(x, y, a, b);
    let qdd = coord("q").ddot();
    check(&[
        ("square", (x + 1).pow(2).expand().unwrap(), "x^2 + 2*x + 1"),
        (
            "product of sums",
            ((x + 1) * (x - 1)).expand().unwrap(),
            "x^2 - 1",
        ),
        (
            "inside functions",
            sin((x + 1).pow(2)).expand().unwrap(),
            "sin(x^2 + 2*x + 1)",
        ),
        (
            "denominator kept",
            ((x + 1) / (y + 1)).expand().unwrap(),
            "x/(y + 1) + 1/(y + 1)",
        ),
        (
            "coefficient",
            (a * x.pow(2) + b * x + 3).coeff(x, 1).unwrap(),
            "b",
        ),
        (
            "coefficient of constant",
            (a * x.pow(2) + b * x + 3).coeff(x, 0).unwrap(),
            "3",
        ),
        (
            "coefficient of kernel",
            (2 * a * qdd + b * qdd + 7).coeff(qdd, 1).unwrap(),
            "2*a + b",
        ),
        (
            "collect",
            (a * x + b * x + a).collect(&[x]).unwrap(),
            "x*(a + b) + a",
        ),
        ("numerator", (3 * x / (2 * y.pow(2))).numer(), "3*x"),
        ("denominator", (3 * x / (2 * y.pow(2))).denom(), "2*y^2"),
        ("numerator of a sum", (1 / x + 1).numer(), "1/x + 1"),
    ]);
    assert_eq!((x.pow(3) + x * y).degree(x), Ok(Some(3)));
    assert_eq!((x.pow(3) + 1 / x).degree(x), Ok(None));
    assert_eq!(sin(x).degree(x), Ok(None));
    assert_eq!((sin(x) + y).free_symbols(), vec![x, y]);
    assert!((sin(x) + y).has(sin(x)));
    assert!(!(sin(x) + y).has(cos(x)));
}

/// Guards the multinomial path of `expand` (used for powers of sums whose terms
/// share no kernel) against the general path, distribution of a product of
/// two different sums.
#[test]
fn multinomial_expansion_agrees_with_distribution() {
    let [x, y, z] = syms!(x, y, z);
    for base in [
        x + y + z + 1,
        2 * x - 3 * y + sin(z) + rat(1, 2),
        x * y - z.pow(2) + 7,
    ] {
        for power in 2..=6 {
            let multinomial = base.pow(power).expand().unwrap();
            let distributed = (base.pow(power - 1).expand().unwrap() * base)
                .expand()
                .unwrap();
            assert_eq!(multinomial, distributed, "({base:?})^{power}");
        }
    }
}

#[test]
fn numeric_evaluation() {
    let [x, y] = syms!(x, y);
    let q = coord("q");
    let values = HashMap::from([(x, 2.0), (q, 0.5), (q.dot(), 3.0)]);
    assert_eq!((x.pow(3) - 1).eval_f64(&values), Ok(7.0));
    assert_eq!((q.dot() * q).eval_f64(&values), Ok(1.5));
    assert_eq!(
        (x + y).eval_f64(&values),
        Err(EvalError::MissingSymbol { name: "y".into() })
    );
    assert_eq!(
        func("f", x).eval_f64(&values),
        Err(EvalError::UndefinedFunction { name: "f".into() })
    );
    assert!(matches!(
        log(x - 3).eval_f64(&values),
        Err(EvalError::NotFinite { .. })
    ));
}

#[test]
fn numeric_spot_check_is_labelled_evidence() {
    let [x, y] = syms!(x, y);
    assert!((sin(x).pow(2) + cos(x).pow(2) - 1).is_zero_numerically());
    assert!(((x + y).pow(2) - x.pow(2) - 2 * x * y - y.pow(2)).is_zero_numerically());
    assert!(!(sin(x) - x).is_zero_numerically());
    assert_eq!(SpotCheck::Undecided, log(-1 - x.pow(2)).spot_check_zero());
}

#[test]
fn parsing() {
    let [x, x1, x2] = syms!(x, x1, x2);
    check(&[
        ("precedence", parse_expr("1 + 2*x^2").unwrap(), "2*x^2 + 1"),
        ("double star", parse_expr("x**3").unwrap(), "x^3"),
        (
            "right associative power",
            parse_expr("2^x^2").unwrap(),
            "2^(x^2)",
        ),
        (
            "unary minus below power",
            parse_expr("-x^2").unwrap(),
            "-x^2",
        ),
        ("negative exponent", parse_expr("x^-1").unwrap(), "1/x"),
        ("rationals exact", parse_expr("1/3 + 1/6").unwrap(), "1/2"),
        ("decimals are floats", parse_expr("0.5*x").unwrap(), "0.5*x"),
        ("exponent notation", parse_expr("2.5e-3").unwrap(), "0.0025"),
        (
            "functions",
            parse_expr("sin(x)^2 + atan2(y, x)").unwrap(),
            "atan2(y, x) + sin(x)^2",
        ),
        ("sqrt", parse_expr("sqrt(8)").unwrap(), "2*sqrt(2)"),
        (
            "undefined function",
            parse_expr("y''(t) + y(0)").unwrap(),
            "y''(t) + y(0)",
        ),
    ]);
    assert_eq!(
        parse("5*x1 + 3*x2 = 10"),
        Ok(Parsed::Equation(eq(5 * x1 + 3 * x2, 10)))
    );
    assert_eq!(parse("x"), Ok(Parsed::Expr(x)));
    let errors = [
        ("5*x1 +", 6, "an expression"),
        ("(x + 1", 6, "`)`"),
        ("x y", 2, "an operator or the end of the input"),
        ("sin(x, y)", 0, "1 argument(s) for `sin`"),
        ("y'", 2, "`(` after the primes of a derivative"),
        ("", 0, "an expression"),
        ("f(x, y)", 0, "one argument for the undefined function `f`"),
    ];
    for (text, position, expected) in errors {
        assert_eq!(
            parse(text),
            Err(ParseError::Unexpected {
                position,
                expected: expected.into()
            }),
            "error for `{text}`"
        );
    }
    assert_eq!(
        parse("1/0"),
        Err(ParseError::Math {
            position: 1,
            source: MathError::DivisionByZero
        })
    );
    let deep = format!("{}x{}", "(".repeat(10_000), ")".repeat(10_000));
    assert!(matches!(parse(&deep), Err(ParseError::TooDeep { .. })));
    let minus_chain = format!("{}x", "-".repeat(100_000));
    assert!(matches!(
        parse(&minus_chain),
        Err(ParseError::TooDeep { .. })
    ));
}

#[test]
fn node_inspection() {
    let [x, y] = syms!(x, y);
    match (3 * x + y.pow(2) + 1).view() {
        View::Add { constant, terms } => {
            assert_eq!(constant.to_string(), "1");
            assert_eq!(terms.len(), 2);
            assert_eq!(terms[0].rest, x);
            assert_eq!(terms[0].coefficient, Expr::from(3));
        }
        other => panic!("expected a sum, got {other:?}"),
    }
    match (2 * x * y.pow(3)).view() {
        View::Mul {
            coefficient,
            factors,
        } => {
            assert_eq!(coefficient.to_string(), "2");
            assert_eq!(
                (factors[1].rest, factors[1].coefficient),
                (y, Expr::from(3))
            );
        }
        other => panic!("expected a product, got {other:?}"),
    }
    assert!(matches!(
        coord("q").dot().view(),
        View::Applied {
            name: "q",
            derivative_order: 1,
            ..
        }
    ));
    assert!(matches!(sqrt(x).view(), View::Pow { .. }));
    assert_eq!(
        func_derivative("y", 1, 0),
        func("y", time()).dot().subs(time(), 0).unwrap()
    );
    // A rewrite written outside the engine: replace sin(x) by a generator.
    let generator = sym("g1");
    let rewritten = (x * sin(x) + 2)
        .map_children(|child| child.subs(sin(x), generator))
        .unwrap();
    assert_eq!(rewritten, x * generator + 2);
    assert_eq!(try_rat(1, 0), Err(MathError::DivisionByZero));
    assert_eq!(Expr::float(f64::NAN), Err(MathError::NotANumber));
}

#[test]
fn float_overflow_and_nan_are_errors() {
    let x = sym("x");
    let huge = Expr::float(1e300).unwrap();
    assert_eq!((huge * x).try_mul(huge), Err(MathError::FloatOverflow));
    assert_eq!(Expr::float(f64::INFINITY), Err(MathError::NotANumber));
    assert_eq!(huge.try_pow(Expr::from(2)), Err(MathError::FloatOverflow));
}

#[test]
fn regression_scaled_sum_in_denominator_round_trips() {
    // Found by the property tests: distributing 2 over (x^2 + 1) inside a
    // product made `1/(2*(x^2 + 1))` parse to a different form.
    let x = sym("x");
    let value = rat(1, 2) / (x.pow(2) + 1);
    assert_eq!(value.to_input(), "1/(2*(x^2 + 1))");
    assert_eq!(parse_expr(&value.to_input()), Ok(value));
    assert_eq!(2 * ((x + 1) / x), (2 * (x + 1)) / x);
}

#[test]
fn arena_is_shared_between_threads() {
    let handles: Vec<_> = (0..4)
        .map(|_| {
            std::thread::spawn(|| {
                (0..200)
                    .map(|i| sym("x").pow(i) + sym("y"))
                    .collect::<Vec<_>>()
            })
        })
        .collect();
    let results: Vec<Vec<Expr>> = handles.into_iter().map(|h| h.join().unwrap()).collect();
    for result in &results {
        assert_eq!(result, &results[0]);
    }
}
