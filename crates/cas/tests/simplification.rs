//! Named cases for the rational-function and simplification layer:
//! `together`, `factor`, `simplify` (including the lab sheet's double
//! pendulum and rotation matrices) and `is_zero`, one `check` per case.

use symlab_cas::{
    Expr, ZeroTest, cancel, coord, cos, denom, dt, exp, factor, is_zero, numer, numer_denom,
    prove_equal, rat, real, simplify, sin, sqrt, sym, tan, together,
};

fn check(name: &str, actual: Expr, expected: Expr) {
    assert_eq!(
        actual, expected,
        "{name}: got {actual:?}, expected {expected:?}"
    );
}

#[test]
fn together_cases() {
    let [x, y] = [sym("x"), sym("y")];
    check(
        "sum_of_reciprocals",
        together(1 / x + 1 / y).unwrap(),
        (x + y) / (x * y),
    );
    check(
        "common_factor_cancelled",
        together((x.pow(2) - 1) / (x + 1)).unwrap(),
        x - 1,
    );
    check(
        "inside_function_argument",
        together(sin(1 / x + 1)).unwrap(),
        sin((x + 1) / x),
    );
    check(
        "denominator_made_primitive",
        cancel((x.pow(2) + 2 * x + 1) / (2 * x + 2)).unwrap(),
        x / 2 + rat(1, 2),
    );
    check(
        "multivariate_gcd",
        together((x.pow(2) - y.pow(2)) / (x - y)).unwrap(),
        x + y,
    );
    check(
        "nested_fraction",
        together(1 / (1 + 1 / x)).unwrap(),
        x / (x + 1),
    );
    check(
        "root_kernel",
        together(sqrt(x) * sqrt(x) + x.pow(rat(3, 2)) / sqrt(x)).unwrap(),
        2 * x,
    );
    check("zero", together(x / y - x / y).unwrap(), Expr::zero());
    check(
        "negative_denominator_sign",
        together(1 / (1 - x)).unwrap(),
        -1 / (x - 1),
    );
}

#[test]
fn numer_denom_cases() {
    let x = sym("x");
    assert_eq!(numer_denom(1 / x + 1).unwrap(), (x + 1, x));
    check(
        "numer",
        numer(x / 2 + 1 / (2 * x)).unwrap(),
        x.pow(2) / 2 + rat(1, 2),
    );
    check("denom", denom(x / 2 + 1 / (2 * x)).unwrap(), x);
}

#[test]
fn factor_cases() {
    let [x, y] = [sym("x"), sym("y")];
    check(
        "difference_of_squares",
        factor(x.pow(2) - 1).unwrap(),
        (x - 1) * (x + 1),
    );
    check(
        "content_and_square",
        factor(4 * x.pow(2) + 8 * x + 4).unwrap(),
        4 * (x + 1).pow(2),
    );
    check(
        "fraction",
        factor((x.pow(2) - 1) / (x.pow(2) + 2 * x + 1)).unwrap(),
        (x - 1) / (x + 1),
    );
    check(
        "homogeneous",
        factor(x.pow(2) - y.pow(2)).unwrap(),
        (x - y) * (x + y),
    );
    check(
        "kernel_sin",
        factor(sin(x).pow(2) - 1).unwrap(),
        (sin(x) - 1) * (sin(x) + 1),
    );
}

#[test]
fn simplify_rational_and_trig_cases() {
    let [a, x, y] = [sym("a"), sym("x"), sym("y")];
    check(
        "pythagoras",
        simplify(sin(x).pow(2) + cos(x).pow(2)).unwrap(),
        Expr::one(),
    );
    check(
        "pythagoras_with_coefficient",
        simplify(a * sin(x).pow(2) + a * cos(x).pow(2)).unwrap(),
        a,
    );
    check(
        "pythagoras_in_long_sum",
        simplify(3 * sin(x).pow(2) + x + 3 * cos(x).pow(2) + y * sin(y).pow(2) + y * cos(y).pow(2))
            .unwrap(),
        x + y + 3,
    );
    check(
        "cos_difference",
        simplify(cos(x) * cos(y) + sin(x) * sin(y)).unwrap(),
        cos(x - y),
    );
    check(
        "cos_sum",
        simplify(cos(x) * cos(y) - sin(x) * sin(y)).unwrap(),
        cos(x + y),
    );
    check(
        "sin_sum",
        simplify(sin(x) * cos(y) + cos(x) * sin(y)).unwrap(),
        sin(x + y),
    );
    check(
        "sin_difference",
        simplify(sin(x) * cos(y) - cos(x) * sin(y)).unwrap(),
        sin(x - y),
    );
    check(
        "sin_difference_reversed",
        simplify(sin(y) * cos(x) - cos(y) * sin(x)).unwrap(),
        -sin(x - y),
    );
    check(
        "expanded_sum_angle",
        simplify(sin(x + y) - sin(x) * cos(y)).unwrap(),
        cos(x) * sin(y),
    );
    check(
        "rational",
        simplify((x.pow(2) - 1) / (x - 1)).unwrap(),
        x + 1,
    );
    check(
        "odd_even_signs",
        simplify(sin(x - y) + sin(y - x) + cos(x - y) - cos(y - x)).unwrap(),
        Expr::zero(),
    );
    check("tan_times_cos", simplify(tan(x) * cos(x)).unwrap(), sin(x));
    check(
        "one_minus_sin_squared",
        simplify(1 - sin(x).pow(2)).unwrap(),
        cos(x).pow(2),
    );
    check(
        "double_angle_is_not_expanded",
        simplify(sin(2 * x)).unwrap(),
        sin(2 * x),
    );
    check("already_simple", simplify(x + y).unwrap(), x + y);
    check(
        "inside_argument",
        simplify(exp(sin(x).pow(2) + cos(x).pow(2))).unwrap(),
        exp(Expr::one()),
    );
}

#[test]
fn simplify_square_roots_with_assumptions() {
    let x = sym("x").assume(real());
    let w = sym("omega").assume(real());
    let p = sym("p").assume(symlab_cas::positive());
    check(
        "perfect_square_real",
        simplify(sqrt(x.pow(2) + 2 * x + 1)).unwrap(),
        symlab_cas::abs(x + 1),
    );
    check(
        "perfect_square_positive",
        simplify(sqrt(p.pow(2) + 2 * p + 1)).unwrap(),
        p + 1,
    );
    check("omega_fourth", simplify(sqrt(w.pow(4))).unwrap(), w.pow(2));
    check(
        "square_times_rest",
        simplify(sqrt(4 * p.pow(2) * x)).unwrap(),
        2 * p * sqrt(x),
    );
    let alpha = sym("alpha").assume(symlab_cas::in_open(0, 1));
    check(
        "lab_discriminant_root",
        simplify(sqrt(8 - 4 * alpha.pow(2))).unwrap(),
        2 * sqrt(2 - alpha.pow(2)),
    );
    check(
        "content_root",
        simplify(sqrt(4 * x + 4)).unwrap(),
        2 * sqrt(x + 1),
    );
    check(
        "irrational_content_kept",
        simplify(sqrt(2 * x + 2)).unwrap(),
        sqrt(2 * x + 2),
    );
    let z = sym("z");
    check(
        "unknown_sign_kept",
        simplify(sqrt(z.pow(2) + 2 * z + 1)).unwrap(),
        sqrt((z + 1).pow(2)),
    );
}

#[test]
fn double_pendulum_kinetic_energy_reaches_sheet_form() {
    let [phi_1, phi_2] = [coord("phi_1"), coord("phi_2")];
    let [l_1, l_s2] = [sym("l_1"), sym("l_S2")];
    let x_2 = l_1 * sin(phi_1) + l_s2 * sin(phi_2);
    let z_2 = l_1 * cos(phi_1) + l_s2 * cos(phi_2);
    let v_squared = dt(x_2).unwrap().pow(2) + dt(z_2).unwrap().pow(2);
    let expected = l_1.pow(2) * phi_1.dot().pow(2)
        + 2 * l_1 * l_s2 * phi_1.dot() * phi_2.dot() * cos(phi_1 - phi_2)
        + l_s2.pow(2) * phi_2.dot().pow(2);
    check("v2_squared", simplify(v_squared).unwrap(), expected);
    check("cos_is_even", cos(phi_2 - phi_1), cos(phi_1 - phi_2));
    let v_1_squared = dt(l_1 * sin(phi_1)).unwrap().pow(2) + dt(l_1 * cos(phi_1)).unwrap().pow(2);
    check(
        "v1_squared",
        simplify(v_1_squared).unwrap(),
        l_1.pow(2) * phi_1.dot().pow(2),
    );
    // The whole kinetic energy with masses and an inertia term.
    let [m_1, m_2, j_1] = [sym("m_1"), sym("m_2"), sym("J_1")];
    let energy = rat(1, 2) * m_1 * v_1_squared
        + rat(1, 2) * m_2 * v_squared
        + rat(1, 2) * j_1 * phi_1.dot().pow(2);
    let simplified = simplify(energy).unwrap();
    assert!(simplified.has(cos(phi_1 - phi_2)), "{simplified:?}");
    assert!(!simplified.has(sin(phi_1)), "{simplified:?}");
    assert_eq!(prove_equal(simplified, energy), ZeroTest::Proved(true));
}

type Matrix3 = [[Expr; 3]; 3];

/// An elementary rotation as a function of its angle.
type Rotation = fn(Expr) -> Matrix3;

fn multiply(a: &Matrix3, b: &Matrix3) -> Matrix3 {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

fn transpose(a: &Matrix3) -> Matrix3 {
    std::array::from_fn(|i| std::array::from_fn(|j| a[j][i]))
}

fn rotation_x(angle: Expr) -> Matrix3 {
    let (c, s) = (cos(angle), sin(angle));
    let (zero, one) = (Expr::zero(), Expr::one());
    [[one, zero, zero], [zero, c, -s], [zero, s, c]]
}

fn rotation_y(angle: Expr) -> Matrix3 {
    let (c, s) = (cos(angle), sin(angle));
    let (zero, one) = (Expr::zero(), Expr::one());
    [[c, zero, s], [zero, one, zero], [-s, zero, c]]
}

fn rotation_z(angle: Expr) -> Matrix3 {
    let (c, s) = (cos(angle), sin(angle));
    let (zero, one) = (Expr::zero(), Expr::one());
    [[c, -s, zero], [s, c, zero], [zero, zero, one]]
}

#[test]
fn rotation_matrices_are_orthogonal_entrywise() {
    let [alpha, beta, gamma] = [sym("alpha"), sym("beta"), sym("gamma")];
    let orders: [[Rotation; 3]; 3] = [
        [rotation_z, rotation_y, rotation_x],
        [rotation_x, rotation_y, rotation_z],
        [rotation_z, rotation_x, rotation_z],
    ];
    for [first, second, third] in orders {
        let rotation = multiply(&multiply(&first(alpha), &second(beta)), &third(gamma));
        let product = multiply(&transpose(&rotation), &rotation);
        for (i, row) in product.iter().enumerate() {
            for (j, &entry) in row.iter().enumerate() {
                let expected = if i == j { Expr::one() } else { Expr::zero() };
                check(
                    &format!("RtR[{i}][{j}]"),
                    simplify(entry).unwrap(),
                    expected,
                );
                assert_eq!(is_zero(entry - expected), ZeroTest::Proved(true));
            }
        }
    }
}

/// The elementary rotations exactly as printed in the lab sheet (1.10),
/// whose `R_y` and `R_z` use the transposed sign convention.
fn sheet_rotation_x(angle: Expr) -> Matrix3 {
    rotation_x(angle)
}

fn sheet_rotation_y(angle: Expr) -> Matrix3 {
    transpose(&rotation_y(angle))
}

fn sheet_rotation_z(angle: Expr) -> Matrix3 {
    transpose(&rotation_z(angle))
}

#[test]
fn lab_sheet_rotation_is_orthogonal_and_gives_a_skew_angular_velocity() {
    let [phi_x, phi_y, phi_z] = [coord("phi_x"), coord("phi_y"), coord("phi_z")];
    let rotation = multiply(
        &multiply(&sheet_rotation_z(phi_z), &sheet_rotation_y(phi_y)),
        &sheet_rotation_x(phi_x),
    );
    let identity_checks = [
        multiply(&transpose(&rotation), &rotation),
        multiply(&rotation, &transpose(&rotation)),
    ];
    for product in identity_checks {
        for (i, row) in product.iter().enumerate() {
            for (j, &entry) in row.iter().enumerate() {
                let expected = if i == j { Expr::one() } else { Expr::zero() };
                check(
                    &format!("sheet_RtR[{i}][{j}]"),
                    simplify(entry).unwrap(),
                    expected,
                );
            }
        }
    }
    // S = Ṙ Rᵀ is skew-symmetric (the sheet's angular-velocity matrix).
    let rotation_rate: Matrix3 =
        std::array::from_fn(|i| std::array::from_fn(|j| dt(rotation[i][j]).unwrap()));
    let skew = multiply(&rotation_rate, &transpose(&rotation));
    let transposed_skew = transpose(&skew);
    for (i, (row, transposed_row)) in skew.iter().zip(&transposed_skew).enumerate() {
        check(
            &format!("S[{i}][{i}]"),
            simplify(row[i]).unwrap(),
            Expr::zero(),
        );
        for (j, (&entry, &mirrored)) in row.iter().zip(transposed_row).enumerate() {
            check(
                &format!("S[{i}][{j}] + S[{j}][{i}]"),
                simplify(entry + mirrored).unwrap(),
                Expr::zero(),
            );
        }
    }
    // A rotation about z alone turns at φ̇_z.
    let about_z = sheet_rotation_z(phi_z);
    let rate: Matrix3 =
        std::array::from_fn(|i| std::array::from_fn(|j| dt(about_z[i][j]).unwrap()));
    let skew_z = multiply(&rate, &transpose(&about_z));
    check("omega_z", simplify(skew_z[0][1]).unwrap(), phi_z.dot());
    check(
        "omega_z_other_side",
        simplify(skew_z[1][0]).unwrap(),
        -phi_z.dot(),
    );
}

#[test]
fn is_zero_cases() {
    let [x, y] = [sym("x"), sym("y")];
    assert_eq!(
        is_zero(sin(x + y) - sin(x) * cos(y) - cos(x) * sin(y)),
        ZeroTest::Proved(true)
    );
    assert_eq!(
        is_zero(cos(3 * x) - 4 * cos(x).pow(3) + 3 * cos(x)),
        ZeroTest::Proved(true)
    );
    assert_eq!(
        is_zero(sin(x / 2).pow(2) - (1 - cos(x)) / 2),
        ZeroTest::Proved(true)
    );
    assert_eq!(
        is_zero(exp(x + y) - exp(x) * exp(y)),
        ZeroTest::Proved(true)
    );
    assert_eq!(is_zero(tan(x) - sin(x) / cos(x)), ZeroTest::Proved(true));
    assert_eq!(
        is_zero(1 / (x + 1) + 1 / (x - 1) - 2 * x / (x.pow(2) - 1)),
        ZeroTest::Proved(true)
    );
    assert_eq!(
        is_zero(sin(x).pow(2) + cos(x).pow(2)),
        ZeroTest::Proved(false)
    );
    let two = Expr::integer(2);
    assert_eq!(
        is_zero((sqrt(two) + 1) * (sqrt(two) - 1) - 1),
        ZeroTest::Proved(true)
    );
    assert_eq!(
        is_zero((sqrt(x) + 1) * (sqrt(x) - 1) - x + 1),
        ZeroTest::Proved(true)
    );
    assert_eq!(
        is_zero(sin(x + 1) * sin(2 * x + 2) - 2 * sin(x + 1).pow(2) * cos(x + 1)),
        ZeroTest::Proved(true)
    );
    let q = coord("q");
    assert_eq!(
        is_zero(dt(sin(q).pow(2) + cos(q).pow(2)).unwrap()),
        ZeroTest::Proved(true)
    );
    assert!(matches!(
        is_zero(sin(x) - x),
        ZeroTest::NumericallyNonzero { .. }
    ));
    // log(x·y) = log x + log y holds for positive values only; it is not
    // proved, and the spot check (which samples positive values) says so.
    let sampled = is_zero(symlab_cas::log(x * y) - symlab_cas::log(x) - symlab_cas::log(y));
    assert!(
        matches!(sampled, ZeroTest::NumericallyZero { .. }),
        "{sampled:?}"
    );
}

#[test]
fn huge_exponents_are_errors_or_left_alone_never_panics() {
    let [x, y] = [sym("x"), sym("y")];
    // An exponent that fits the polynomial layer (N < 2^32), also when doubled:
    // (x^−N + 1)(x^−N + y) = (y·x^{2N} + y·x^N + x^N + 1)/x^{2N}.
    let n = Expr::integer(1_294_967_296);
    let double = Expr::integer(2_589_934_592);
    let product = (x.pow(-n) + 1) * (x.pow(-n) + y);
    assert_eq!(
        together(product).unwrap(),
        (y * x.pow(double) + y * x.pow(n) + x.pow(n) + 1) / x.pow(double)
    );
    let very_huge = x.pow(Expr::integer(6_000_000_000));
    assert!(matches!(
        together(very_huge + 1),
        Err(symlab_cas::SimplifyError::ExponentTooLarge { .. })
    ));
    let exponent = Expr::integer(3_000_000_000);
    let overflowing = (x.pow(exponent) + 1) * (x.pow(exponent) + y);
    assert!(matches!(
        together(overflowing),
        Err(symlab_cas::SimplifyError::ExponentTooLarge { .. })
    ));
    // simplify and is_zero never fail on size: they keep the input.
    assert_eq!(simplify(overflowing).unwrap(), overflowing);
    assert!(!matches!(is_zero(overflowing), ZeroTest::Proved(_)));
    let tall = cos(x).pow(Expr::integer(1_000_000)) + sin(x).pow(2);
    assert_eq!(simplify(tall).unwrap(), tall);
}

#[test]
fn kernel_order_is_canonical_whatever_the_discovery_order() {
    let [x, y] = [sym("x"), sym("y")];
    let q = coord("q");
    let first = sin(q) * x + exp(y) / (x + q.dot());
    let second = exp(y) / (q.dot() + x) + x * sin(q);
    let (ring_first, fractions_first) = symlab_cas::KernelRing::from_exprs(&[first]).unwrap();
    let (ring_second, fractions_second) = symlab_cas::KernelRing::from_exprs(&[second, x]).unwrap();
    assert_eq!(ring_first.kernels(), ring_second.kernels());
    let mut sorted = ring_first.kernels().to_vec();
    sorted.sort();
    assert_eq!(ring_first.kernels(), sorted.as_slice());
    assert_eq!(fractions_first[0], fractions_second[0]);
    assert_eq!(
        ring_first.fraction_to_expr(&fractions_first[0]).unwrap(),
        together(first).unwrap()
    );
}

#[test]
fn regression_equal_arguments_of_undefined_functions_are_not_reported_nonzero() {
    let [x, y] = [sym("x"), sym("y")];
    let half = rat(1, 2);
    let first = symlab_cas::func(
        "f",
        (x + sin(half).pow(2) + cos(half).pow(2)) / cos(Expr::one()),
    );
    let second = symlab_cas::func("f", (x + 1) / cos(Expr::one()));
    assert_eq!(is_zero(first - second), ZeroTest::Proved(true));
    // log(x·y) = log x + log y is not provable here; the spot check samples
    // f at the two arguments independently, so it must not claim non-zero.
    let log = symlab_cas::log;
    let unprovable = symlab_cas::func("f", log(x * y)) - symlab_cas::func("f", log(x) + log(y));
    assert_eq!(is_zero(unprovable), ZeroTest::Unknown);
}

#[test]
fn simplify_collects_a_common_factor() {
    let [x, t] = [sym("x"), sym("t")];
    // d/dx (x³ sin x) = x³ cos x + 3x² sin x; both terms carry x².
    check(
        "common_power",
        simplify(x.pow(3) * cos(x) + 3 * x.pow(2) * sin(x)).unwrap(),
        x.pow(2) * (x * cos(x) + 3 * sin(x)),
    );
    // ∫ x log x dx = x²/2 log x − x²/4 = x²/4 (2 log x − 1): content 1/4 and x² in common.
    check(
        "common_power_and_content",
        simplify(rat(1, 2) * x.pow(2) * symlab_cas::log(x) - rat(1, 4) * x.pow(2)).unwrap(),
        rat(1, 4) * x.pow(2) * (2 * symlab_cas::log(x) - 1),
    );
    // t e^(−t) − 2 e^(−t) = (t − 2) e^(−t), kept by the kernels as (t − 2)/e^t.
    check(
        "common_exponential",
        simplify(t * exp(-t) - 2 * exp(-t)).unwrap(),
        (t - 2) / exp(t),
    );
}

#[test]
fn simplify_collects_a_common_factor_of_the_denominator() {
    let [a, b, c] = [sym("a"), sym("b"), sym("c")];
    // 1/(a² b + a² c): the denominator's terms share a².
    check(
        "common_factor_below",
        simplify(1 / (a.pow(2) * b + a.pow(2) * c)).unwrap(),
        1 / (a.pow(2) * (b + c)),
    );
}
