//! Golden printing tests: every case is printed in the input form, plain
//! Unicode, LaTeX and Typst, and compared with its `insta` snapshot under
//! `tests/snapshots/` (rewrite them with `INSTA_UPDATE=always`). Each case
//! also checks that the input form parses back to the same expression.

use symlab_cas::{
    Equation, Expr, Parsed, abs, atan, atan2, coord, cos, diff, dirac, dt, eq, exp, func,
    heaviside, in_open, log, nonnegative, parse, parse_with, pi, positive, rat, real, sign, sin,
    sqrt, sym, syms, tan, time,
};

/// Something printable: an expression or an equation.
enum Shown {
    Expr(Expr),
    Equation(Equation),
}

impl From<Expr> for Shown {
    fn from(value: Expr) -> Shown {
        Shown::Expr(value)
    }
}

impl From<Equation> for Shown {
    fn from(value: Equation) -> Shown {
        Shown::Equation(value)
    }
}

fn case(name: &'static str, value: impl Into<Shown>) -> (&'static str, Shown) {
    (name, value.into())
}

/// The named golden cases, lab sheet formulas first.
fn cases() -> Vec<(&'static str, Shown)> {
    let t = time();
    let [x, y, z, a, b, s, x1, x2, x3] = syms!(x, y, z, a, b, s, x1, x2, x3);
    let alpha = sym("alpha").assume(in_open(0, 1));
    let omega = sym("omega").assume(positive());
    let gamma = sym("gamma");
    let [phi_1, phi_2] = [coord("phi_1"), coord("phi_2")];
    let [l_1, l_s1, l_s2, m_g1, m_g2, j_g1, j_g2, g] = [
        sym("l_1"),
        sym("l_S1"),
        sym("l_S2"),
        sym("m_G1"),
        sym("m_G2"),
        sym("J_G1xx"),
        sym("J_G2xx"),
        sym("g"),
    ];
    let w_kin = rat(1, 2)
        * ((phi_2.dot().pow(2) * l_s2.pow(2)
            + 2 * l_1 * phi_1.dot() * phi_2.dot() * cos(phi_2 - phi_1) * l_s2
            + l_1.pow(2) * phi_1.dot().pow(2))
            * m_g2
            + phi_1.dot().pow(2) * l_s1.pow(2) * m_g1
            + j_g1 * phi_1.dot().pow(2)
            + j_g2 * phi_2.dot().pow(2));
    let w_pot = g * (cos(phi_2) * l_s2 + l_1 * cos(phi_1)) * m_g2 + g * cos(phi_1) * l_s1 * m_g1;
    let lagrangian = w_kin - w_pot;
    let euler_lagrange_1 =
        dt(diff(lagrangian, phi_1.dot()).unwrap()).unwrap() - diff(lagrangian, phi_1).unwrap();
    let y_t = func("y", t);
    vec![
        case("lab_w_kin", w_kin),
        case("lab_w_kin_expanded", w_kin.expand().unwrap()),
        case("lab_w_pot", w_pot),
        case("lab_w_pot_expanded", w_pot.expand().unwrap()),
        case(
            "lab_euler_lagrange_phi_1",
            euler_lagrange_1
                .collect(&[phi_1.ddot(), phi_2.ddot()])
                .unwrap(),
        ),
        case(
            "lab_ode_1_4",
            eq(
                rat(1, 2) * y_t.ddot() + 2 * alpha * y_t.dot() + 4 * y_t,
                gamma,
            ),
        ),
        case(
            "lab_ode_initial_values",
            eq(y_t.subs(t, 0).unwrap() + y_t.dot().subs(t, 0).unwrap(), 1),
        ),
        case("lab_f_1_5", cos(3 * omega * t) + t.pow(3) * exp(-a * t)),
        case(
            "lab_laplace_1_6",
            omega / ((s + a).pow(2) + omega.pow(4)) + 7 / s,
        ),
        case("lab_linear_system_row", eq(4 * x1 + x2 + 2 * x3, -3)),
        case(
            "lab_linear_system_parsed",
            parse_equation("5*x1 + 3*x2 = 10"),
        ),
        case(
            "lab_characteristic_polynomial",
            rat(1, 2) * s.pow(2) + 2 * alpha * s + 4,
        ),
        case("lab_discriminant_positive", sqrt(8 - 4 * alpha.pow(2))),
        case(
            "lab_rayleigh",
            rat(1, 2) * sym("k_G1") * phi_1.dot().pow(2)
                + rat(1, 2) * sym("k_G2") * phi_2.dot().pow(2),
        ),
        case("polynomial_descending", x.pow(3) - 2 * x + 5 + 4 * x.pow(2)),
        case("polynomial_expanded_cube", (x + y).pow(3).expand().unwrap()),
        case(
            "polynomial_multinomial",
            (x + y + 1).pow(2).expand().unwrap(),
        ),
        case("like_terms_combined", 2 * x + 3 * x - y + 4 * y),
        case("equal_bases_combined", x * x.pow(2) * y.pow(-1) * y.pow(3)),
        case("fraction_from_numerator_and_denominator", x / (2 * alpha)),
        case("fraction_negative", -3 / (2 * x)),
        case("fraction_of_sums", (x + 1) / (x - 1)),
        case("fraction_rational_coefficient", rat(3, 4) * x * y),
        case("negative_power_denominator", y / x.pow(2)),
        case("reciprocal_sqrt", 1 / sqrt(x)),
        case("sqrt_of_eight", sqrt(8)),
        case("sqrt_of_half", sqrt(rat(1, 2))),
        case("sqrt_of_omega_fourth", sqrt(omega.pow(4))),
        case("sqrt_of_sum", sqrt(x.pow(2) + 1)),
        case("cube_root", x.pow(rat(1, 3))),
        case("rational_exponent", x.pow(rat(2, 3)) * y),
        case("symbolic_exponent", x.pow(a + b)),
        case("number_to_symbolic_power", 2 * Expr::from(3).pow(x)),
        case("odd_function_sign_normalised", sin(b - a)),
        case("even_function_sign_normalised", cos(phi_2 - phi_1)),
        case("tan_of_negative", tan(-x)),
        case("exp_negative", t.pow(2) * exp(-2 * alpha * t)),
        case("log_and_exp", log(x) + exp(log(y))),
        case("abs_with_assumption", abs(alpha) + abs(x)),
        case(
            "abs_of_nonnegative",
            abs(sym("r").assume(nonnegative()) + 1),
        ),
        case("sign_of_positive", sign(omega) + sign(x)),
        case("heaviside_and_dirac", heaviside(t - 1) + dirac(t)),
        case("atan2_call", atan2(y, x)),
        case("atan_call", atan(x / 2) + atan(-y)),
        case("pi_alone", pi()),
        case("pi_multiples", pi() / 2 + 2 * pi() * x),
        case("pi_over_denominator", omega * t / (2 * pi())),
        case("sine_shifted_by_pi", sin(x + pi()) + cos(y - pi() / 2)),
        case("sine_of_pi_fifth", sin(pi() / 5)),
        case("function_power", sin(x).pow(2) + cos(x).pow(2)),
        case(
            "function_power_of_a_sum_and_in_a_fraction",
            tan(x - y).pow(3) / cos(2 * x).pow(2) + sin(x).pow(-2),
        ),
        case(
            "coordinate_and_derivatives",
            phi_1 + phi_1.dot() + phi_1.ddot(),
        ),
        case("third_derivative", phi_1.ddot().dot()),
        case("derivative_squared", phi_1.dot().pow(2)),
        case(
            "chain_rule_through_coordinate",
            dt(sin(phi_1) * phi_1.dot()).unwrap(),
        ),
        case(
            "function_value_at_point",
            func("y", 0) + 2 * y_t.dot().subs(t, 0).unwrap(),
        ),
        case("undefined_function_of_s", func("F", s) * s - func("f", 0)),
        case(
            "greek_names",
            sym("theta") + sym("lambda") * sym("Omega") + sym("epsilon"),
        ),
        case(
            "subscripts_from_underscores",
            sym("l_S1") * sym("J_G1xx") * sym("phi_x_t"),
        ),
        case("subscripts_from_digits", x1 + 2 * x2 + sym("theta12")),
        case("multi_letter_name", sym("W_kin") - sym("W_pot")),
        case("float_coefficients", 0.5 * x + 1.25 + 1e-7 * y),
        case("float_and_exact", rat(1, 2) * x + 0.25 * x),
        case("negated_sum", -(x + y - z)),
        case("difference_reversed", -(a - b)),
        // Print-order step 4: a positive term first (`1 − x`), except for a polynomial in
        // descending powers (`−x² + x − 1`).
        case("constant_minus_variable", 1 - x),
        case("constant_minus_two_variables", 1 - x - y),
        case("descending_powers_keep_a_leading_minus", -x.pow(2) + x - 1),
        case("linear_form_keeps_variable_order", -2 * x1 + 2 * x2 + x3),
        // `lambda` is a main variable: ½λ² + 2αλ + 4 in descending powers of λ.
        case(
            "characteristic_polynomial_in_lambda",
            rat(1, 2) * sym("lambda").pow(2) + 2 * alpha * sym("lambda") + 4,
        ),
        case("product_of_sums", (x + 1) * (y - 2) * z),
        case("power_of_product", (2 * x * y).pow(3)),
        case("derivative_of_product", diff(x.pow(3) * sin(x), x).unwrap()),
        case("derivative_of_quotient", diff(sin(x) / x, x).unwrap()),
        case("nested_functions", exp(sin(x.pow(2) + 1))),
        case("real_sqrt_of_square", sqrt(sym("u").assume(real()).pow(2))),
        case("big_integer", Expr::from(2).pow(100) * x),
        case("parsed_powers", parse_expression("2**x + x^-1 + sqrt(x)")),
    ]
}

fn parse_expression(text: &str) -> Expr {
    match parse(text) {
        Ok(Parsed::Expr(value)) => value,
        other => panic!("`{text}` did not parse to an expression: {other:?}"),
    }
}

fn parse_equation(text: &str) -> Equation {
    match parse(text) {
        Ok(Parsed::Equation(value)) => value,
        other => panic!("`{text}` did not parse to an equation: {other:?}"),
    }
}

/// The four printed forms of one case, one per line.
fn render(shown: &Shown) -> String {
    let (input, plain, latex, typst) = match shown {
        Shown::Expr(value) => (
            value.to_input(),
            value.to_plain(),
            value.to_latex(),
            value.to_typst(),
        ),
        Shown::Equation(value) => (
            value.to_input(),
            value.to_plain(),
            value.to_latex(),
            value.to_typst(),
        ),
    };
    format!("input: {input}\nplain: {plain}\nlatex: {latex}\ntypst: {typst}\n")
}

/// Parsing the input form (with the case's own symbols, so assumptions are
/// kept) gives back the same expression.
fn check_round_trip(name: &str, shown: &Shown) {
    let (text, symbols, expected) = match shown {
        Shown::Expr(value) => (value.to_input(), value.free_symbols(), Parsed::Expr(*value)),
        Shown::Equation(value) => {
            let mut symbols = value.lhs.free_symbols();
            symbols.extend(value.rhs.free_symbols());
            (value.to_input(), symbols, Parsed::Equation(*value))
        }
    };
    assert_eq!(
        parse_with(&text, &symbols),
        Ok(expected),
        "round trip of case `{name}` through `{text}`"
    );
}

#[test]
fn golden_printing() {
    let cases = cases();
    assert!(
        cases.len() >= 50,
        "the golden set must keep at least 50 cases"
    );
    for (name, shown) in &cases {
        check_round_trip(name, shown);
        insta::assert_snapshot!(*name, render(shown));
    }
}
