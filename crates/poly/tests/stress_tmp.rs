#![allow(missing_docs)]
use proptest::prelude::*;
use symlab_poly::*;

fn small_poly(max_terms: usize, max_degree: u32, n: usize) -> impl Strategy<Value = Poly> {
    prop::collection::vec(
        (
            prop::collection::vec(0..=max_degree, n),
            -9i64..=9,
            1i64..=4,
        ),
        0..=max_terms,
    )
    .prop_map(move |terms| {
        Poly::from_terms(
            n,
            terms
                .into_iter()
                .map(|(e, a, b)| (e, Rational::new(a, b).unwrap()))
                .collect(),
        )
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1500, ..ProptestConfig::default() })]
    #[test]
    fn gcd_stress(a in small_poly(8, 4, 3), b in small_poly(8, 4, 3), c in small_poly(5, 3, 3)) {
        let g = gcd(&a, &b);
        prop_assert!(a.is_divisible_by(&g) && b.is_divisible_by(&g));
        let (h, ac, bc) = cofactors(&(&a * &c), &(&b * &c));
        prop_assert_eq!(&h * &ac, &a * &c);
        prop_assert_eq!(&h * &bc, &b * &c);
        if !c.is_zero() && !(a.is_zero() && b.is_zero()) {
            prop_assert_eq!(h, (&g * &c).primitive_part());
        }
        // cofactors coprime
        let (_, ac2, bc2) = cofactors(&a, &b);
        if !(a.is_zero() && b.is_zero()) {
            prop_assert!(gcd(&ac2, &bc2).is_one() || ac2.is_zero() || bc2.is_zero());
        }
    }

    #[test]
    fn factor_stress(a in small_poly(4, 2, 3), b in small_poly(4, 2, 3), c in small_poly(3, 2, 3)) {
        let p = &(&a * &b) * &c.pow(2);
        let f = factor(&p);
        prop_assert_eq!(f.expand(), p.clone());
        let s = square_free(&p);
        prop_assert_eq!(s.expand(), p.clone());
        for (fa, _) in &f.factors { prop_assert!(!fa.is_constant()); }
        // distinct factors coprime
        for i in 0..f.factors.len() { for j in i+1..f.factors.len() {
            prop_assert!(gcd(&f.factors[i].0, &f.factors[j].0).is_one(), "{} {}", f.factors[i].0, f.factors[j].0);
        }}
    }

    #[test]
    fn univariate_stress(a in small_poly(6, 6, 1), b in small_poly(6, 6, 1), c in small_poly(4, 3, 1)) {
        let p = &(&a * &b) * &c;
        let f = factor(&p);
        prop_assert_eq!(f.expand(), p.clone());
        let roots = rational_roots(&p).unwrap();
        for (r, m) in roots {
            let mut q = p.clone();
            let lin = &Poly::var(0, 1) - &Poly::constant(r.clone(), 1);
            for _ in 0..m { q = q.exact_div(&lin).unwrap(); }
            prop_assert!(!q.evaluate(0, &r).is_zero() || q.is_zero());
        }
        if !a.is_zero() && !b.is_zero() {
            let r1 = (&a * &c).resultant(&b, 0);
            prop_assert_eq!(r1, &a.resultant(&b, 0) * &c.resultant(&b, 0));
        }
    }

    #[test]
    fn many_vars_stress(a in small_poly(6, 2, 8), b in small_poly(6, 2, 8), c in small_poly(5, 2, 8)) {
        let (h, ac, bc) = cofactors(&(&a * &c), &(&b * &c));
        prop_assert_eq!(&h * &ac, &a * &c);
        prop_assert_eq!(&h * &bc, &b * &c);
        prop_assert!(h.is_divisible_by(&c) || c.is_zero() || (a.is_zero() && b.is_zero()));
        let f = factor(&(&a * &c));
        prop_assert_eq!(f.expand(), &a * &c);
    }
}
