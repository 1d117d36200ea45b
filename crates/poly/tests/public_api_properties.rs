//! Seeded property checks of the public API on random polynomials, as the
//! engine uses it: gcds and cofactors reconstruct their inputs, common
//! factors are recovered, factorisations multiply back, and resultants are
//! multiplicative. Inputs go up to eight variables.

use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use symlab_poly::{Poly, Rational, cofactors, factor, gcd, rational_roots, square_free};

/// Random polynomials in `n_vars` variables with small rational coefficients.
fn random_poly(max_terms: usize, max_degree: u32, n_vars: usize) -> impl Strategy<Value = Poly> {
    prop::collection::vec(
        (
            prop::collection::vec(0..=max_degree, n_vars),
            -9i64..=9,
            1i64..=4,
        ),
        0..=max_terms,
    )
    .prop_map(move |terms| {
        let terms = terms
            .into_iter()
            .map(|(exponents, numer, denom)| {
                (
                    exponents,
                    Rational::new(numer, denom).unwrap_or_else(Rational::zero),
                )
            })
            .collect();
        Poly::from_terms(n_vars, terms)
    })
}

fn seeded(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        rng_seed: RngSeed::Fixed(20_261_212),
        ..ProptestConfig::default()
    }
}

proptest! {
    #![proptest_config(seeded(96))]

    #[test]
    fn gcd_recovers_common_factors_in_three_variables(
        a in random_poly(6, 3, 3),
        b in random_poly(6, 3, 3),
        common in random_poly(4, 2, 3),
    ) {
        let g = gcd(&a, &b);
        prop_assert!(a.is_divisible_by(&g) && b.is_divisible_by(&g));
        let (with_common, a_cofactor, b_cofactor) = cofactors(&(&a * &common), &(&b * &common));
        prop_assert_eq!(&with_common * &a_cofactor, &a * &common);
        prop_assert_eq!(&with_common * &b_cofactor, &b * &common);
        let all_zero = a.is_zero() && b.is_zero();
        if !common.is_zero() && !all_zero {
            prop_assert_eq!(with_common, (&g * &common).primitive_part());
            prop_assert!(gcd(&a_cofactor, &b_cofactor).is_one());
        }
    }

    #[test]
    fn gcd_recovers_common_factors_in_eight_variables(
        a in random_poly(5, 2, 8),
        b in random_poly(5, 2, 8),
        common in random_poly(4, 2, 8),
    ) {
        let (with_common, a_cofactor, b_cofactor) = cofactors(&(&a * &common), &(&b * &common));
        prop_assert_eq!(&with_common * &a_cofactor, &a * &common);
        prop_assert_eq!(&with_common * &b_cofactor, &b * &common);
        let all_zero = a.is_zero() && b.is_zero();
        if !common.is_zero() && !all_zero {
            prop_assert!(with_common.is_divisible_by(&common));
        }
    }

    #[test]
    fn factorisations_multiply_back(
        a in random_poly(4, 2, 3),
        b in random_poly(4, 2, 3),
        repeated in random_poly(3, 2, 3),
    ) {
        let poly = &(&a * &b) * &repeated.pow(2);
        let factorisation = factor(&poly);
        prop_assert_eq!(factorisation.expand(), poly.clone());
        prop_assert_eq!(square_free(&poly).expand(), poly.clone());
        for (index, (first, _)) in factorisation.factors.iter().enumerate() {
            prop_assert!(!first.is_constant());
            for (second, _) in &factorisation.factors[index + 1..] {
                prop_assert!(gcd(first, second).is_one(), "{} and {} share a factor", first, second);
            }
        }
    }

    #[test]
    fn univariate_roots_and_resultants(
        a in random_poly(6, 6, 1),
        b in random_poly(6, 6, 1),
        c in random_poly(4, 3, 1),
    ) {
        let poly = &(&a * &b) * &c;
        prop_assert_eq!(factor(&poly).expand(), poly.clone());
        for (root, multiplicity) in rational_roots(&poly).unwrap_or_default() {
            let linear = &Poly::var(0, 1) - &Poly::constant(root.clone(), 1);
            let mut quotient = poly.clone();
            for _ in 0..multiplicity {
                quotient = quotient.exact_div(&linear).unwrap_or_else(|| Poly::zero(1));
            }
            prop_assert!(!quotient.is_zero() && !quotient.evaluate(0, &root).is_zero());
        }
        if !a.is_zero() && !b.is_zero() {
            let product_resultant = (&a * &c).resultant(&b, 0);
            prop_assert_eq!(product_resultant, &a.resultant(&b, 0) * &c.resultant(&b, 0));
        }
    }
}
