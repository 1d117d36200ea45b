//! Table pairs of the Fourier transform, each derived by hand in its comment, both ways.

use super::*;
use crate::assume::positive;
use crate::calculus::func_derivative;
use crate::ops::{abs, heaviside};

fn symbols() -> (Expr, Expr) {
    (sym("t"), sym("w"))
}

/// Asserts that `transform` has the parts `real` and `imaginary` (up to form).
fn assert_parts(transform: FourierTransform, real: Expr, imaginary: Expr) {
    assert_eq!(
        is_zero(transform.real - real),
        ZeroTest::Proved(true),
        "real part {} against {}",
        transform.real.to_input(),
        real.to_input()
    );
    assert_eq!(
        is_zero(transform.imaginary - imaginary),
        ZeroTest::Proved(true),
        "imaginary part {} against {}",
        transform.imaginary.to_input(),
        imaginary.to_input()
    );
}

#[test]
fn two_sided_exponential() {
    // ∫ e^{−a|t|} e^{−iωt} dt = 1/(a + iω) + 1/(a − iω) = 2a/(a² + ω²).
    let (t, w) = symbols();
    let a = sym("a").assume(positive());
    let transform = fourier(exp(-a * abs(t)), t, w).unwrap();
    assert_parts(transform, 2 * a / (a.pow(2) + w.pow(2)), Expr::zero());
}

#[test]
fn causal_exponential_and_its_delay() {
    // ∫₀^∞ e^{−at} e^{−iωt} dt = 1/(a + iω) = (a − iω)/(a² + ω²).
    let (t, w) = symbols();
    let a = sym("a").assume(positive());
    let transform = fourier(exp(-a * t) * heaviside(t), t, w).unwrap();
    assert_parts(
        transform,
        a / (a.pow(2) + w.pow(2)),
        -w / (a.pow(2) + w.pow(2)),
    );
    // Delayed by 1: e^{−iω}/(1 + iω) = (cos ω − ω sin ω − i(sin ω + ω cos ω))/(1 + ω²).
    let delayed = fourier(exp(-(t - 1)) * heaviside(t - 1), t, w).unwrap();
    assert_parts(
        delayed,
        (cos(w) - w * sin(w)) / (1 + w.pow(2)),
        -(sin(w) + w * cos(w)) / (1 + w.pow(2)),
    );
}

#[test]
fn rectangular_pulse() {
    // ∫_{−1}^{1} e^{−iωt} dt = (e^{iω} − e^{−iω})/(iω) = 2 sin(ω)/ω.
    let (t, w) = symbols();
    let transform = fourier(heaviside(t + 1) - heaviside(t - 1), t, w).unwrap();
    assert_parts(transform, 2 * sin(w) / w, Expr::zero());
    // A pulse on (0, 2): (1 − e^{−2iω})/(iω) = sin(2ω)/ω + i(cos(2ω) − 1)/ω.
    let late = fourier(heaviside(t) - heaviside(t - 2), t, w).unwrap();
    assert_parts(late, sin(2 * w) / w, (cos(2 * w) - 1) / w);
}

#[test]
fn impulses_and_gaussians() {
    let (t, w) = symbols();
    // δ(t − 2) ↦ e^{−2iω}.
    let impulse = fourier(3 * crate::ops::dirac(t - 2), t, w).unwrap();
    assert_parts(impulse, 3 * cos(2 * w), -3 * sin(2 * w));
    // ∫ e^{−t²} e^{−iωt} dt = √π e^{−ω²/4}.
    let gaussian = fourier(exp(-t.pow(2)), t, w).unwrap();
    assert_parts(
        gaussian,
        sqrt(crate::constant::pi()) * exp(-w.pow(2) / 4),
        Expr::zero(),
    );
    // t·e^{−t²} ↦ i·d/dω(√π e^{−ω²/4}) = −i·(ω/2)·√π e^{−ω²/4}.
    let odd = fourier(t * exp(-t.pow(2)), t, w).unwrap();
    assert_parts(
        odd,
        Expr::zero(),
        -w / 2 * sqrt(crate::constant::pi()) * exp(-w.pow(2) / 4),
    );
}

#[test]
fn derivative_rule() {
    // F{y'} = iω·Y(ω), F{y''} = −ω²·Y(ω).
    let (t, w) = symbols();
    let transform = fourier(
        func_derivative("y", 2, t) + func_derivative("y", 1, t),
        t,
        w,
    )
    .unwrap();
    let image = func("Y", w);
    assert_parts(transform, -w.pow(2) * image, w * image);
}

#[test]
fn signals_outside_the_class_are_declined() {
    let (t, w) = symbols();
    for signal in [
        exp(t) * heaviside(t),
        heaviside(t),
        sin(t),
        Expr::from(1),
        crate::ops::log(t.pow(2) + 1),
    ] {
        assert!(
            matches!(fourier(signal, t, w), Err(FourierError::Unsupported { .. })),
            "{}",
            signal.to_input()
        );
    }
}

#[test]
fn inverse_pairs() {
    let (t, w) = symbols();
    // 2/(1 + ω²) is the transform of e^{−|t|}; (1 − iω)/(1 + ω²) of e^{−t}·u(t).
    let two_sided = ifourier(2 / (1 + w.pow(2)), w, t).unwrap();
    assert_eq!(is_zero(two_sided - exp(-abs(t))), ZeroTest::Proved(true));
    let causal = ifourier(
        FourierTransform::new(1 / (1 + w.pow(2)), -w / (1 + w.pow(2))),
        w,
        t,
    )
    .unwrap();
    assert_eq!(
        is_zero(causal - exp(-t) * heaviside(t)),
        ZeroTest::Proved(true)
    );
    // 1/(1 − iω) = (1 + iω)/(1 + ω²) is the transform of e^{t}·u(−t).
    let anticausal = ifourier(
        FourierTransform::new(1 / (1 + w.pow(2)), w / (1 + w.pow(2))),
        w,
        t,
    )
    .unwrap();
    assert_eq!(
        is_zero(anticausal - exp(t) * heaviside(-t)),
        ZeroTest::Proved(true)
    );
    // √π e^{−ω²/4} is the transform of e^{−t²}; 1 of δ(t).
    let gaussian = ifourier(sqrt(crate::constant::pi()) * exp(-w.pow(2) / 4), w, t).unwrap();
    assert_eq!(is_zero(gaussian - exp(-t.pow(2))), ZeroTest::Proved(true));
    assert_eq!(ifourier(Expr::from(1), w, t).unwrap(), crate::ops::dirac(t));
}

#[test]
fn inverse_outside_the_class_is_declined() {
    let (t, w) = symbols();
    // 1/ω has its pole on the real axis; cos(ω)/(1 + ω²) holds a time shift.
    for transform in [1 / w, cos(w) / (1 + w.pow(2)), w / (1 + w.pow(2))] {
        assert!(
            matches!(
                ifourier(transform, w, t),
                Err(FourierError::Unsupported { .. })
            ),
            "{}",
            transform.to_input()
        );
    }
}

#[test]
fn printed_with_the_imaginary_unit() {
    let (t, w) = symbols();
    let transform = fourier(exp(-t) * heaviside(t), t, w).unwrap();
    let printed = transform.to_input();
    assert!(printed.contains('i'), "{printed}");
}

#[test]
fn the_checks_reject_a_wrong_transform() {
    let (t, w) = symbols();
    // The right transform of e^{−|t|} is 2/(1 + ω²); twice it must fail the quadrature.
    let signal = exp(-abs(t));
    let parts = transform_parts(signal, t, w).unwrap();
    let wrong = FourierTransform::new(4 / (1 + w.pow(2)), Expr::zero());
    assert!(matches!(
        check_by_quadrature(signal, t, w, &parts, wrong),
        Err(FourierError::Unverified { .. })
    ));
    // e^{−t}·u(t) is not the inverse of 2/(1 + ω²).
    assert!(matches!(
        inverse::check_by_forward_transform(
            exp(-t) * heaviside(t),
            t,
            w,
            FourierTransform::from(2 / (1 + w.pow(2)))
        ),
        Err(FourierError::Unverified { .. })
    ));
}

#[test]
fn a_repeated_complex_pole_pair_inverts() {
    // t·e^{−t}·sin(t)·u(t) has the repeated poles −1 ± i; its transform, checked by quadrature,
    // must invert back to it.
    let (t, w) = symbols();
    let signal = t * exp(-t) * sin(t) * heaviside(t);
    let transform = fourier(signal, t, w).unwrap();
    let back = ifourier(transform, w, t).unwrap();
    assert_eq!(is_zero(back - signal), ZeroTest::Proved(true));
}
