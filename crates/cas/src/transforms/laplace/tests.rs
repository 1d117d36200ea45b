//! Transform pairs derived by hand (each in its comment), checked in both directions.

use super::*;
use crate::{positive, rat, sym, time};

fn s() -> Expr {
    sym("s")
}

/// `ilaplace(laplace(f)) = f` numerically, and `laplace(f)` equals the hand-derived image.
fn check_pair(f: Expr, image: Expr) {
    let t = time();
    let transformed = laplace(f, t, s()).unwrap();
    assert!(
        (transformed - image).expand().unwrap().is_zero()
            || (transformed - image).is_zero_numerically(),
        "L{{{}}} = {} but expected {}",
        f.to_plain(),
        transformed.to_plain(),
        image.to_plain()
    );
    let back = ilaplace(image, s(), t).unwrap();
    assert!(
        (back - f).is_zero_numerically(),
        "L⁻¹{{{}}} = {} but expected {}",
        image.to_plain(),
        back.to_plain(),
        f.to_plain()
    );
}

#[test]
fn the_lab_sheets_pairs() {
    let t = time();
    let (a, omega) = (sym("a").assume(positive()), sym("omega").assume(positive()));
    // (1.5): L{cos(3ωt) + t³e^{−at}} = s/(s² + 9ω²) + 6/(s + a)⁴.
    check_pair(
        cos(3 * omega * t) + t.pow(3) * exp(-a * t),
        s() / (s().pow(2) + 9 * omega.pow(2)) + 6 / (s() + a).pow(4),
    );
    // (1.6): L⁻¹{ω/((s + a)² + ω⁴) + 7/s} = e^{−at} sin(ω²t)/ω + 7.
    let image = omega / ((s() + a).pow(2) + omega.pow(4)) + 7 / s();
    let back = ilaplace(image, s(), t).unwrap();
    let expected = exp(-a * t) * sin(omega.pow(2) * t) / omega + 7;
    assert!(
        (back - expected).is_zero_numerically(),
        "{}",
        back.to_plain()
    );
}

#[test]
fn table_entries_both_ways() {
    let t = time();
    let b = sym("b").assume(positive());
    let cases = [
        (Expr::from(1), 1 / s()),
        (t, 1 / s().pow(2)),
        (t.pow(4), 24 / s().pow(5)),
        (exp(-2 * t), 1 / (s() + 2)),
        (t * exp(3 * t), 1 / (s() - 3).pow(2)),
        (sin(b * t), b / (s().pow(2) + b.pow(2))),
        (cos(2 * t), s() / (s().pow(2) + 4)),
        (exp(-t) * sin(2 * t), 2 / ((s() + 1).pow(2) + 4)),
        (exp(-t) * cos(2 * t), (s() + 1) / ((s() + 1).pow(2) + 4)),
        (3 * exp(-t) - 2 * exp(-4 * t), 3 / (s() + 1) - 2 / (s() + 4)),
        (t * sin(t), 2 * s() / (s().pow(2) + 1).pow(2)),
    ];
    for (f, image) in cases {
        let transformed = laplace(f, t, s()).unwrap();
        assert!(
            (transformed - image).is_zero_numerically(),
            "L{{{}}} = {}",
            f.to_plain(),
            transformed.to_plain()
        );
    }
    // Inverse of a sum over a common denominator: 1/((s + 1)(s + 2)) = e^{−t} − e^{−2t}.
    let back = ilaplace(1 / ((s() + 1) * (s() + 2)), s(), t).unwrap();
    assert!(
        (back - (exp(-t) - exp(-2 * t))).is_zero_numerically(),
        "{}",
        back.to_plain()
    );
    // A repeated root: 1/(s + 1)³ = t²e^{−t}/2.
    let back = ilaplace(1 / (s() + 1).pow(3), s(), t).unwrap();
    assert!(
        (back - t.pow(2) * exp(-t) / 2).expand().unwrap().is_zero(),
        "{}",
        back.to_plain()
    );
    // A mixed denominator: 1/(s(s² + 1)) = 1 − cos t.
    let back = ilaplace(1 / (s() * (s().pow(2) + 1)), s(), t).unwrap();
    assert!(
        (back - (1 - cos(t))).is_zero_numerically(),
        "{}",
        back.to_plain()
    );
    // A rational frequency: L{sin(t/2)} = (1/2)/(s² + 1/4) = 2/(4s² + 1).
    check_pair(sin(rat(1, 2) * t), 2 / (4 * s().pow(2) + 1));
}

#[test]
fn delays_and_derivatives() {
    let t = time();
    let delay = sym("T").assume(positive());
    // L{H(t − T)} = e^{−Ts}/s and back.
    let transformed = laplace(heaviside(t - delay), t, s()).unwrap();
    assert!(
        (transformed - exp(-delay * s()) / s()).is_zero_numerically(),
        "{}",
        transformed.to_plain()
    );
    let back = ilaplace(exp(-delay * s()) / s(), s(), t).unwrap();
    assert_eq!(back, heaviside(t - delay));
    // L{δ(t)} = 1.
    assert_eq!(laplace(dirac(t), t, s()).unwrap(), Expr::from(1));
    // L{ÿ} = s²Y − s y(0) − ẏ(0).
    let y_dd = func_derivative("y", 2, t);
    let transformed = laplace(y_dd, t, s()).unwrap();
    let expected = s().pow(2) * func("Y", s()) - s() * func("y", 0) - func_derivative("y", 1, 0);
    assert_eq!(transformed, expected);
}

#[test]
fn terms_outside_the_table_are_errors_naming_them() {
    let t = time();
    let error = laplace(exp(t) + crate::log(t), t, s()).unwrap_err();
    assert!(error.to_string().contains("outside the table"), "{error}");
    assert!(error.to_string().contains("log(t)"), "{error}");
    let error = ilaplace(s().pow(2) / (s() + 1), s(), t).unwrap_err();
    assert!(error.to_string().contains("not strictly proper"), "{error}");
}

#[test]
fn the_lab_results_print_in_the_expected_form() {
    let t = time();
    let (a, omega) = (sym("a").assume(positive()), sym("omega").assume(positive()));
    let image = laplace(cos(3 * omega * t) + t.pow(3) * exp(-a * t), t, s()).unwrap();
    let back = ilaplace(omega / ((s() + a).pow(2) + omega.pow(4)) + 7 / s(), s(), t).unwrap();
    eprintln!("{}\n{}", image.to_plain(), back.to_plain());
    assert_eq!(back, exp(-a * t) * sin(omega.pow(2) * t) / omega + 7);
}

#[test]
fn a_delayed_impulse_transforms_both_ways() {
    // Regression: δ(t − T) is stored as δ(T − t) (δ is even), which laplace must still read;
    // and the inverse of 4e^{−Ts} is 4δ(t − T), not switched on by H(t − T) a second time.
    let t = time();
    let delay = sym("T").assume(positive());
    assert_eq!(
        laplace(4 * dirac(t - delay), t, s()).unwrap(),
        4 * exp(-delay * s())
    );
    assert_eq!(
        ilaplace(4 * exp(-delay * s()), s(), t).unwrap(),
        4 * dirac(t - delay)
    );
    // Regression: a bare e^{−Ts}, coefficient 1, is a delay too (it was "not rational").
    assert_eq!(
        ilaplace(exp(-delay * s()), s(), t).unwrap(),
        dirac(t - delay)
    );
    // (1 − e^{−Ts})/(s(s + 1)): the undelayed and the delayed part separately.
    let back = ilaplace((1 - exp(-delay * s())) / (s() * (s() + 1)), s(), t).unwrap();
    let undelayed = 1 - exp(-t);
    let delayed = (1 - exp(delay - t)) * heaviside(t - delay);
    assert!(
        (back - (undelayed - delayed)).is_zero_numerically(),
        "{}",
        back.to_plain()
    );
}

#[test]
fn phases_products_and_powers_of_sines_are_linearised() {
    // sin²t = (1 − cos 2t)/2 ⇒ L = 1/(2s) − s/(2(s² + 4)) = 2/(s(s² + 4)).
    let t = time();
    let transformed = laplace(sin(t).pow(2), t, s()).unwrap();
    assert!(
        (transformed - 2 / (s() * (s().pow(2) + 4))).is_zero_numerically(),
        "{}",
        transformed.to_plain()
    );
    // sin(t + 2) = sin 2 cos t + cos 2 sin t ⇒ L = (s sin 2 + cos 2)/(s² + 1).
    let transformed = laplace(sin(t + 2), t, s()).unwrap();
    let expected = (s() * sin(Expr::from(2)) + cos(Expr::from(2))) / (s().pow(2) + 1);
    assert!(
        (transformed - expected).is_zero_numerically(),
        "{}",
        transformed.to_plain()
    );
    // sin t cos t = sin(2t)/2 ⇒ L = 1/(s² + 4).
    let transformed = laplace(sin(t) * cos(t), t, s()).unwrap();
    assert!(
        (transformed - 1 / (s().pow(2) + 4)).is_zero_numerically(),
        "{}",
        transformed.to_plain()
    );
}

#[test]
fn a_repeated_complex_pair_gives_t_times_oscillations() {
    // 1/(s² + 1)² = (sin t − t cos t)/2 (by hand, from L{t sin t} = 2s/(s² + 1)²).
    let t = time();
    let back = ilaplace(1 / (s().pow(2) + 1).pow(2), s(), t).unwrap();
    assert!(
        (back - (sin(t) - t * cos(t)) / 2).is_zero_numerically(),
        "{}",
        back.to_plain()
    );
    // A simple pair still works the same way: 1/((s + 1)² + 4) = e^{−t} sin(2t)/2.
    let back = ilaplace(1 / ((s() + 1).pow(2) + 4), s(), t).unwrap();
    assert!(
        (back - exp(-t) * sin(2 * t) / 2).is_zero_numerically(),
        "{}",
        back.to_plain()
    );
}

#[test]
fn hyperbolic_functions_transform_through_their_exponentials() {
    // L{sinh(bt)} = b/(s² − b²), L{cosh(bt)} = s/(s² − b²) (for s > |b|).
    let t = time();
    let b = sym("b").assume(positive());
    let transformed = laplace(crate::sinh(b * t), t, s()).unwrap();
    assert!(
        (transformed - b / (s().pow(2) - b.pow(2))).is_zero_numerically(),
        "{}",
        transformed.to_plain()
    );
    let transformed = laplace(crate::parse_expr("cosh(2*t)").unwrap(), t, s()).unwrap();
    assert!(
        (transformed - s() / (s().pow(2) - 4)).is_zero_numerically(),
        "{}",
        transformed.to_plain()
    );
}

#[test]
fn a_repeated_complex_pair_with_a_real_pole() {
    // Regression: the derivatives of G = (s − p)ᵐF at a repeated pair p were split into real
    // and imaginary parts as one fraction although they were sums of fractions, which gave
    // f(0.7) ≈ −0.12244 here.
    // 1/((s² + 1)²(s + 1)) = (1/4)/(s + 1) + (1 − s)/(4(s² + 1)) + (1 − s)/(2(s² + 1)²), and
    // L⁻¹{1/(s² + 1)²} = (sin t − t cos t)/2, L⁻¹{s/(s² + 1)²} = t sin t/2, so
    // f(t) = e^{−t}/4 + (2 sin t − cos t − t sin t − t cos t)/4, f(0.7) = 0.0084591447….
    let t = time();
    let back = ilaplace(1 / ((s().pow(2) + 1).pow(2) * (s() + 1)), s(), t).unwrap();
    let expected = exp(-t) / 4 + (2 * sin(t) - cos(t) - t * sin(t) - t * cos(t)) / 4;
    assert!(
        (back - expected).expand().unwrap().is_zero(),
        "{}",
        back.to_plain()
    );
    let at = std::collections::HashMap::from([(t, 0.7)]);
    assert!((back.eval_f64(&at).unwrap() - 0.008_459_144_7).abs() < 1e-9);
    // The same pair cubed: 1/((s² + 1)³(s + 1)) = (1/8)/(s + 1) + (1 − s)/(8(s² + 1))
    // + (1 − s)/(4(s² + 1)²) + (1 − s)/(2(s² + 1)³); with L⁻¹{1/(s² + 1)³} =
    // ((3 − t²) sin t − 3t cos t)/8 and L⁻¹{s/(s² + 1)³} = (t sin t − t² cos t)/8:
    let back = ilaplace(1 / ((s().pow(2) + 1).pow(3) * (s() + 1)), s(), t).unwrap();
    let inverse_cubed = ((3 - t.pow(2)) * sin(t) - 3 * t * cos(t)) / 8;
    let inverse_s_cubed = (t * sin(t) - t.pow(2) * cos(t)) / 8;
    let inverse_squared = (sin(t) - t * cos(t)) / 2;
    let inverse_s_squared = t * sin(t) / 2;
    let expected = exp(-t) / 8
        + (sin(t) - cos(t)) / 8
        + (inverse_squared - inverse_s_squared) / 4
        + (inverse_cubed - inverse_s_cubed) / 2;
    assert!(
        (back - expected).expand().unwrap().is_zero(),
        "{}",
        back.to_plain()
    );
}

#[test]
fn a_constant_exponential_factor_is_kept_beside_a_delay() {
    // Regression: e^{−aT} was taken for a delay of 0 and dropped. L{H(t − T)e^{−at}} =
    // e^{−Ts}L{e^{−a(t + T)}} = e^{−aT}e^{−Ts}/(s + a), whose inverse is H(t − T)e^{−at};
    // and L⁻¹{e^{−2}/(s + 1)} = e^{−2}e^{−t}, printed in its shorter form e^{−t−2}.
    let t = time();
    let (a, delay) = (sym("a").assume(positive()), sym("T").assume(positive()));
    let image = exp(-a * delay) * exp(-delay * s()) / (s() + a);
    let back = ilaplace(image, s(), t).unwrap();
    assert!(
        (back - heaviside(t - delay) * exp(-a * t)).is_zero_numerically(),
        "{}",
        back.to_plain()
    );
    let back = ilaplace(exp(Expr::from(-2)) / (s() + 1), s(), t).unwrap();
    assert_eq!(back, exp(-t - 2));
}

#[test]
fn the_checks_reject_a_wrong_transform() {
    // The wrong inverse that 1/((s² + 1)²(s + 1)) used to get (the residue terms taken as one
    // fraction): e^{−t}/4 + (2 sin t − cos t − t sin t − t cos t)/4 is right; changing the
    // t·cos t coefficient to −1/2 is what a wrong residue does, and the check must refuse it.
    let t = time();
    let image = 1 / ((s().pow(2) + 1).pow(2) * (s() + 1));
    let right = exp(-t) / 4 + (2 * sin(t) - cos(t) - t * sin(t) - t * cos(t)) / 4;
    let check = check_inverse_transform(image, right, s(), t).unwrap();
    assert!(check.is_exact(), "{check}");
    let wrong = right - t * cos(t) / 4;
    let error = check_inverse_transform(image, wrong, s(), t).unwrap_err();
    assert!(
        error
            .to_string()
            .starts_with("ilaplace: the result could not be confirmed"),
        "{error}"
    );
    // Forward: L{t e^{−2t}} = 1/(s + 2)², not 1/(s + 2).
    let f = t * exp(-2 * t);
    assert!(check_forward_transform(f, 1 / (s() + 2).pow(2), t, s()).is_ok());
    let error = check_forward_transform(f, 1 / (s() + 2), t, s()).unwrap_err();
    assert!(
        error
            .to_string()
            .starts_with("laplace: the result could not be confirmed"),
        "{error}"
    );
}

#[test]
fn the_derivative_rule_is_checked_on_a_test_function() {
    // L{ÿ + 3ẏ} = s²Y − s y(0) − ẏ(0) + 3(sY − y(0)); a sign slip in the initial value of the
    // rule (+ s y(0)) must be refused.
    let t = time();
    let terms = func_derivative("y", 2, t) + 3 * func_derivative("y", 1, t);
    let verified = laplace_verified(terms, t, s()).unwrap();
    assert_eq!(verified.check.method(), CheckMethod::DerivativeRule);
    let y_at_zero = func("y", 0);
    let slipped = verified.value + 2 * s() * y_at_zero;
    assert!(check_derivative_rule(terms, verified.value, t, s()).is_ok());
    assert!(check_derivative_rule(terms, slipped, t, s()).is_err());
}

#[test]
fn a_frequency_without_assumptions_is_checked_at_numeric_instances() {
    // L{cos(wt)} = s/(s² + w²) for any w; the inverse of s/(s² + w²) without knowing w² > 0
    // is in complex form, (e^{t√(−4w²)/2} + e^{−t√(−4w²)/2})/2, which cannot be evaluated at
    // real points, so the check runs with numbers for w (cos(7t/4) for w = 7/4, …).
    let t = time();
    let w = sym("w");
    let verified = laplace_verified(cos(w * t), t, s()).unwrap();
    assert_eq!(verified.value, s() / (s().pow(2) + w.pow(2)));
    assert_eq!(
        verified.check.to_string(),
        "checked numerically: L⁻¹{F} − f is 0 to 1e-9 at 3 sample points"
    );
    // The instances refuse a wrong image: L⁻¹{1/(s² + w²)} is sin(wt)/w, not cos(wt).
    let error = check_forward_transform(cos(w * t), 1 / (s().pow(2) + w.pow(2)), t, s());
    assert!(error.is_err(), "{error:?}");
}

/// ∫₀^∞ e^{−st} f(t) dt by composite Simpson's rule on [0, 6] with 2400 intervals, for an
/// f growing at most like t²e^{2t} and s = 8: the tail beyond 6 is below 36·e^{−36} ≈ 10⁻¹⁴,
/// and Simpson's error h⁴/180·∫|d⁴/dt⁴ (e^{−st}f)| with h = 1/400 and a fourth derivative of
/// about 8⁴ times the integrand is about 10⁻⁹ relative.
fn numeric_laplace(f: Expr, t: Expr, s_value: f64) -> f64 {
    let (upper, intervals) = (6.0, 2400);
    let step = upper / intervals as f64;
    let mut values = std::collections::HashMap::new();
    let mut sum = 0.0;
    for index in 0..=intervals {
        let time_value = index as f64 * step;
        values.insert(t, time_value);
        let integrand = (-s_value * time_value).exp() * f.eval_f64(&values).unwrap();
        let weight = if index == 0 || index == intervals {
            1.0
        } else if index % 2 == 1 {
            4.0
        } else {
            2.0
        };
        sum += weight * integrand;
    }
    sum * step / 3.0
}

proptest::proptest! {
    #![proptest_config(proptest::test_runner::Config {
        cases: 16,
        rng_seed: proptest::test_runner::RngSeed::Fixed(0x11A7_1ACE),
        failure_persistence: None,
        ..proptest::test_runner::Config::default()
    })]

    /// (A·s + B)/((s + a)² + b²)^k times a real pole (s + c)^−m or a second quadratic
    /// 1/(s² + d²): the inverse passes its own check, and its transform computed numerically
    /// (the integral, not the table) equals the image at s = 8.
    #[test]
    fn quadratic_factors_of_any_power_invert_correctly(
        numerator_s in -3i32..=3,
        numerator_constant in 1i32..=3,
        shift in -2i32..=2,
        frequency in 1i32..=3,
        power in 1i32..=3,
        other in 0usize..=2,
        pole in -2i32..=2,
        pole_power in 1i32..=2,
        second_frequency in 1i32..=4,
    ) {
        let t = time();
        let quadratic = (s() + shift).pow(2) + frequency * frequency;
        let mut image = (numerator_s * s() + numerator_constant) / quadratic.pow(power);
        match other {
            1 => image = image / (s() + pole).pow(pole_power),
            2 if second_frequency != frequency || shift != 0 => {
                image = image / (s().pow(2) + second_frequency * second_frequency);
            }
            _ => {}
        }
        let verified = ilaplace_verified(image, s(), t).unwrap();
        let at = std::collections::HashMap::from([(s(), 8.0)]);
        let expected = image.eval_f64(&at).unwrap();
        let numeric = numeric_laplace(verified.value, t, 8.0);
        proptest::prop_assert!(
            (numeric - expected).abs() <= 1e-7 * expected.abs().max(1e-3),
            "{}: ∫ e^(−8t) f dt = {numeric}, F(8) = {expected}, f = {}",
            image.to_plain(),
            verified.value.to_plain()
        );
    }
}

#[test]
fn factorials_beyond_i64_are_exact_in_both_directions() {
    let t = time();
    // 21! = 21 · 20! = 21 · 2432902008176640000 = 51090942171709440000, above 2⁶³ − 1
    // ≈ 9.22·10¹⁸, so an i64 factorial would wrap.
    let factorial_21 = Expr::from(symlab_poly::Rational::parse("51090942171709440000").unwrap());
    // L{t²¹} = 21!/s²².
    let image = laplace_verified(t.pow(21), t, s()).unwrap();
    assert_eq!(image.value, factorial_21 / s().pow(22));
    // L⁻¹{1/s²²} = t²¹/21!, and L⁻¹{1/(s + 1)²²} = t²¹e^{−t}/21! (the residue at a pole of
    // order 22).
    let back = ilaplace_verified(1 / s().pow(22), s(), t).unwrap();
    assert_eq!(back.value.expand().unwrap(), t.pow(21) / factorial_21);
    let back = ilaplace(1 / (s() + 1).pow(22), s(), t).unwrap();
    let expected = t.pow(21) * exp(-t) / factorial_21;
    assert!(
        (back - expected).expand().unwrap().is_zero(),
        "{}",
        back.to_plain()
    );
}

#[test]
fn impulses_and_late_steps_are_checked_by_their_coefficients() {
    let t = time();
    // L{δ(t − 2)} = e^{−2s}; the candidate 2e^{−2s} leaves the residual
    // L⁻¹{2e^{−2s}} − δ(t − 2) = δ(t − 2), which is 0 at every sample point but t = 2.
    let right = check_forward_transform(dirac(t - 2), exp(-2 * s()), t, s());
    assert!(right.is_ok(), "{right:?}");
    let wrong = check_forward_transform(dirac(t - 2), 2 * exp(-2 * s()), t, s());
    assert!(
        matches!(wrong, Err(LaplaceError::Unverified { .. })),
        "{wrong:?}"
    );
    // L{H(t − 5)} = e^{−5s}/s; 2e^{−5s}/s leaves H(t − 5), which is 0 for t < 5.
    assert!(check_forward_transform(heaviside(t - 5), exp(-5 * s()) / s(), t, s()).is_ok());
    let wrong = check_forward_transform(heaviside(t - 5), 2 * exp(-5 * s()) / s(), t, s());
    assert!(
        matches!(wrong, Err(LaplaceError::Unverified { .. })),
        "{wrong:?}"
    );
    // t·δ(t − 2) = 2·δ(t − 2), so L{t·δ(t − 2)} = 2e^{−2s}: the coefficient t of the residual
    // 2δ(t − 2) − t·δ(t − 2) is taken at the support t = 2; 3e^{−2s} is wrong.
    assert!(check_forward_transform(t * dirac(t - 2), 2 * exp(-2 * s()), t, s()).is_ok());
    assert!(check_forward_transform(t * dirac(t - 2), 3 * exp(-2 * s()), t, s()).is_err());
    // The public operations still give the right images.
    assert_eq!(laplace(dirac(t - 2), t, s()).unwrap(), exp(-2 * s()));
    assert_eq!(
        laplace(heaviside(t - 5), t, s()).unwrap(),
        exp(-5 * s()) / s()
    );
    // A delta is never "numerically zero".
    assert_eq!(
        dirac(t - 2).spot_check_zero(),
        crate::spot_check::SpotCheck::Undecided
    );
}

#[test]
fn a_derivative_of_the_table_comes_out_over_one_denominator() {
    // L{t·cos(bt)} = −d/ds s/(s² + b²) = (s² − b²)/(s² + b²)², here with b = 2.
    let t = time();
    assert_eq!(
        laplace(t * cos(2 * t), t, s()).unwrap(),
        (s().pow(2) - 4) / (s().pow(2) + 4).pow(2)
    );
    // With e^{−at} the frequency shift s → s + a keeps s + a as one unit:
    // L{t·e^{−at}·cos(ωt)} = ((s + a)² − ω²)/((s + a)² + ω²)².
    let (a, omega) = (sym("a").assume(positive()), sym("omega").assume(positive()));
    let image = laplace(t * exp(-a * t) * cos(omega * t), t, s()).unwrap();
    let shifted = s() + a;
    let by_hand = (shifted.pow(2) - omega.pow(2)) / (shifted.pow(2) + omega.pow(2)).pow(2);
    assert!(crate::is_zero(image - by_hand) == crate::ZeroTest::Proved(true));
    assert!(
        crate::operation_count(image) <= crate::operation_count(by_hand) + 1,
        "{}",
        image.to_plain()
    );
}
