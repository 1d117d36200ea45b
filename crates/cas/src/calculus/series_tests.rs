//! Unit tests of `series.rs`.
use super::*;
use crate::assume::sym;
use crate::ops::{rat, sqrt, tan};

#[test]
fn taylor_follows_the_matlab_meaning_of_order() {
    let x = sym("x");
    assert_eq!(
        taylor(exp(x), x, 0, 4).unwrap(),
        1 + x + x.pow(2) / 2 + x.pow(3) / 6
    );
    assert_eq!(
        taylor(sin(x), x, 0, 6).unwrap(),
        x - x.pow(3) / 6 + x.pow(5) / 120
    );
    assert_eq!(
        taylor(tan(x), x, 0, 6).unwrap(),
        x + x.pow(3) / 3 + rat(2, 15) * x.pow(5)
    );
    assert_eq!(
        taylor(log(1 + x), x, 0, 4).unwrap(),
        x - x.pow(2) / 2 + x.pow(3) / 3
    );
    assert_eq!(
        taylor(sqrt(1 + x), x, 0, 3).unwrap(),
        1 + x / 2 - x.pow(2) / 8
    );
    assert_eq!(
        taylor(atan(x), x, 0, 6).unwrap(),
        x - x.pow(3) / 3 + x.pow(5) / 5
    );
    assert_eq!(
        taylor(1 / (1 - x), x, 0, 4).unwrap(),
        1 + x + x.pow(2) + x.pow(3)
    );
}

#[test]
fn taylor_at_a_point_uses_powers_of_x_minus_a() {
    let x = sym("x");
    // log x at 1: (x−1) − (x−1)²/2.
    assert_eq!(
        taylor(log(x), x, 1, 3).unwrap(),
        (x - 1) - (x - 1).pow(2) / 2
    );
    // exp at 1: e + e(x−1).
    assert_eq!(
        taylor(exp(x), x, 1, 2).unwrap(),
        exp(Expr::one()) + exp(Expr::one()) * (x - 1)
    );
}

#[test]
fn removable_singularities_expand_and_are_checked_numerically() {
    let x = sym("x");
    let expansion = series(sin(x) / x, x, 0, 5).unwrap();
    assert_eq!(expansion.polynomial, 1 - x.pow(2) / 6 + x.pow(4) / 120);
    assert!(matches!(
        expansion.check,
        SeriesCheck::NumericRemainder { .. }
    ));
    assert_eq!(
        taylor((1 - cos(x)) / x.pow(2), x, 0, 3).unwrap(),
        rat(1, 2) - x.pow(2) / 24
    );
}

#[test]
fn series_shows_negative_powers_and_the_remainder() {
    let x = sym("x");
    let expansion = series(1 / sin(x), x, 0, 3).unwrap();
    assert_eq!(expansion.polynomial, 1 / x + x / 6);
    assert_eq!(expansion.to_plain(), "1/x + 1/6·x + O(x³)");
    assert_eq!(
        expansion.to_latex(),
        "\\frac{1}{x} + \\frac{1}{6} x + O\\left(x^{3}\\right)"
    );
    assert!(taylor(1 / sin(x), x, 0, 3).is_err());
}

#[test]
fn bases_whose_leading_terms_cancel_get_more_terms() {
    let x = sym("x");
    // x³/(x − sin x) = 6 + 3x²/10 + …
    assert_eq!(
        taylor(x.pow(3) / (x - sin(x)), x, 0, 3).unwrap(),
        6 + rat(3, 10) * x.pow(2)
    );
}

#[test]
fn symbolic_parameters_stay_exact() {
    let [x, a] = [sym("x"), sym("a")];
    assert_eq!(
        taylor(exp(a * x), x, 0, 3).unwrap(),
        1 + a * x + a.pow(2) * x.pow(2) / 2
    );
}

#[test]
fn branch_points_and_essential_singularities_decline() {
    let x = sym("x");
    assert!(matches!(
        taylor(sqrt(x), x, 0, 3),
        Err(SeriesError::NoExpansion { .. })
    ));
    assert!(matches!(
        taylor(log(x), x, 0, 3),
        Err(SeriesError::NoExpansion { .. })
    ));
    assert!(matches!(
        taylor(exp(1 / x), x, 0, 3),
        Err(SeriesError::NoExpansion { .. })
    ));
    assert!(matches!(
        taylor(exp(x), x, 0, 0),
        Err(SeriesError::OrderOutOfRange { .. })
    ));
}

#[test]
fn series_at_infinity_is_in_powers_of_one_over_x() {
    let x = sym("x");
    let expansion = series_at_infinity(x / (x + 1), x, 3).unwrap();
    assert_eq!(expansion.polynomial, 1 - 1 / x + x.pow(-2));
}
