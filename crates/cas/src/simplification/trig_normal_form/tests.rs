//! Tests of the trig normal form: identities it must prove, the Pythagorean reduction by
//! hand, and seeded property tests that compare the polynomial route with the expression
//! route (two independent implementations of one unique form) on random trig polynomials,
//! their derivatives and substitutions, and with `is_zero`'s normal form on polynomials.

use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};

use super::expression::trig_normal_form_by_rewriting;
use super::*;
use crate::{MathError, coord, cos, diff, dt, rat, sin, sym, time};

/// Identities that the normal form must prove, one per line: `left => right`.
#[test]
fn proves_the_trig_identities_the_checks_need() {
    let [a, b, c] = [coord("phi_1"), coord("phi_2"), sym("c")];
    let cases: Vec<(&str, Expr, Expr)> = vec![
        ("pythagoras", sin(a).pow(2) + cos(a).pow(2), 1.into()),
        (
            "difference angle",
            cos(b - a),
            cos(a) * cos(b) + sin(a) * sin(b),
        ),
        ("odd difference", sin(a - b), -sin(b - a)),
        ("double angle", sin(2 * a), 2 * sin(a) * cos(a)),
        (
            "triple sum",
            cos(a + b + c),
            cos(a) * cos(b + c) - sin(a) * sin(b + c),
        ),
        ("fourth power", sin(a).pow(4), (1 - cos(a).pow(2)).pow(2)),
        ("negative multiple", cos(-3 * a), cos(3 * a)),
    ];
    for (name, left, right) in cases {
        assert_eq!(
            trig_normal_form(left - right).unwrap(),
            Expr::zero(),
            "{name}"
        );
    }
}

/// Step 3 by hand: `e⁵ = e·(1 − f²)² = e·(1 − 2f² + f⁴)`, `e⁶ = (1 − f²)³ = 1 − 3f² + 3f⁴ − f⁶`,
/// and powers below 2 are left as they are.
#[test]
fn the_pythagorean_reduction_is_the_binomial_expansion_of_one_minus_the_square() {
    let integer = |value: i64| Rational::from(value);
    // (power, remainder, [(kept power, coefficient)]).
    type Case = (u32, u32, Vec<(u32, Rational)>);
    let cases: [Case; 4] = [
        (0, 0, vec![(0, integer(1))]),
        (1, 1, vec![(0, integer(1))]),
        (
            5,
            1,
            vec![(0, integer(1)), (2, integer(-2)), (4, integer(1))],
        ),
        (
            6,
            0,
            vec![
                (0, integer(1)),
                (2, integer(-3)),
                (4, integer(3)),
                (6, integer(-1)),
            ],
        ),
    ];
    for (power, remainder, terms) in cases {
        let (found_remainder, found_terms) = pythagorean_reduction(power);
        assert_eq!(found_remainder, remainder, "power {power}");
        assert_eq!(found_terms.collect::<Vec<_>>(), terms, "power {power}");
    }
    // ⌊19 998 / 2⌋ + 1 = 10 000 terms is the most step 3 writes.
    assert!(!exceeds_reduction_bound(19_999));
    assert!(exceeds_reduction_bound(20_000));
}

/// The atoms of the random expressions: two angles, a cart position and its rate, a
/// parameter, and the time.
fn atoms() -> [Expr; 6] {
    let y = coord("y");
    [coord("phi_1"), coord("phi_2"), y, y.dot(), sym("m"), time()]
}

/// A random expression in the atoms, built from what the normal form handles: sums,
/// products, small integer powers, 1/atom, and sin and cos of integer combinations.
#[derive(Clone, Debug)]
enum Tree {
    Atom(usize),
    Integer(i32),
    Half,
    Add(Box<Tree>, Box<Tree>),
    Mul(Box<Tree>, Box<Tree>),
    Pow(Box<Tree>, u32),
    Reciprocal(usize),
    Sin(Vec<(usize, i8)>),
    Cos(Vec<(usize, i8)>),
}

impl Tree {
    fn build(&self) -> Expr {
        let atoms = atoms();
        let angle = |parts: &[(usize, i8)]| {
            parts.iter().fold(Expr::zero(), |sum, &(atom, multiple)| {
                sum + Expr::integer(i64::from(multiple)) * atoms[atom % 3]
            })
        };
        match self {
            Tree::Atom(index) => atoms[index % atoms.len()],
            Tree::Integer(value) => Expr::integer(i64::from(*value)),
            Tree::Half => rat(1, 2),
            Tree::Add(left, right) => left.build() + right.build(),
            Tree::Mul(left, right) => left.build() * right.build(),
            Tree::Pow(base, exponent) => base.build().pow(*exponent as i64),
            Tree::Reciprocal(index) => atoms[index % 5].pow(-1),
            Tree::Sin(parts) => crate::sin(angle(parts)),
            Tree::Cos(parts) => crate::cos(angle(parts)),
        }
    }
}

fn tree() -> impl Strategy<Value = Tree> {
    let angle = proptest::collection::vec((0usize..3, -3i8..=3), 1..3);
    let leaf = prop_oneof![
        (0usize..6).prop_map(Tree::Atom),
        (-3i32..=3).prop_map(Tree::Integer),
        Just(Tree::Half),
        (0usize..5).prop_map(Tree::Reciprocal),
        angle.clone().prop_map(Tree::Sin),
        angle.prop_map(Tree::Cos),
    ];
    leaf.prop_recursive(4, 24, 2, |inner| {
        prop_oneof![
            (inner.clone(), inner.clone()).prop_map(|(a, b)| Tree::Add(Box::new(a), Box::new(b))),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| Tree::Mul(Box::new(a), Box::new(b))),
            (inner, 0u32..4).prop_map(|(a, k)| Tree::Pow(Box::new(a), k)),
        ]
    })
}

/// [`tree`] without division: the polynomials in atoms, sines and cosines.
fn polynomial_tree() -> impl Strategy<Value = Tree> {
    tree().prop_filter("a polynomial", |tree| !tree.divides())
}

impl Tree {
    fn divides(&self) -> bool {
        match self {
            Tree::Reciprocal(_) => true,
            Tree::Add(left, right) | Tree::Mul(left, right) => left.divides() || right.divides(),
            Tree::Pow(base, _) => base.divides(),
            Tree::Atom(_) | Tree::Integer(_) | Tree::Half | Tree::Sin(_) | Tree::Cos(_) => false,
        }
    }
}

fn config() -> Config {
    Config {
        cases: 512,
        rng_seed: RngSeed::Fixed(0x7819_2026),
        failure_persistence: None,
        ..Config::default()
    }
}

proptest! {
    #![proptest_config(config())]

    /// The polynomial route and the expression rewrite give the same handle: the
    /// normal form is unique, and the two are independent implementations of it.
    #[test]
    fn the_polynomial_route_gives_the_rewrite_normal_form(tree in tree()) {
        let value = tree.build();
        let mut table = TrigKernelTable::new();
        let polynomial = table.polynomial_of(value);
        prop_assert!(polynomial.is_some(), "not representable: {}", value.to_input());
        let fast = table.to_expr(&polynomial.unwrap()).unwrap();
        prop_assert_eq!(fast, trig_normal_form_by_rewriting(value).unwrap(), "{}", value.to_input());
    }

    /// `is_zero`'s normal form (rational functions over kernels, `trig.rs`) keeps sines at
    /// most linear like this one, so on the polynomials both hold the two give one handle.
    #[test]
    fn the_zero_normal_form_is_this_normal_form_on_polynomials(tree in polynomial_tree()) {
        let value = tree.build();
        let zero_normal_form = crate::simplify::zero_normal_form(value);
        prop_assert!(zero_normal_form.is_ok(), "{}", value.to_input());
        prop_assert_eq!(
            zero_normal_form.unwrap(),
            trig_normal_form(value).unwrap(),
            "{}",
            value.to_input()
        );
    }

    /// Partial and time derivatives on polynomials agree with the engine's `diff` and
    /// `dt` brought into the normal form. (The engine's `diff` by `t` is the total
    /// derivative, so `t` is left out of the partial ones.)
    #[test]
    fn derivatives_agree_with_the_engine(tree in tree(), which in 0usize..5) {
        let value = tree.build();
        let variable = atoms()[which];
        let mut table = TrigKernelTable::new();
        let polynomial = table.polynomial_of(value).unwrap();
        let id = table.atom_id(variable).unwrap();
        let partial = table.derivative(&polynomial, id);
        prop_assert_eq!(
            table.to_expr(&partial).unwrap(),
            trig_normal_form_by_rewriting(diff(value, variable).unwrap()).unwrap()
        );
        let rate = table.time_derivative(&polynomial);
        prop_assert_eq!(
            table.to_expr(&rate).unwrap(),
            trig_normal_form_by_rewriting(dt(value).unwrap()).unwrap()
        );
    }

    /// Substituting two atoms at once agrees with the engine's simultaneous `subs_many`
    /// (a replacement may contain the other replaced atom).
    #[test]
    fn substitution_agrees_with_the_engine(
        tree in tree(),
        first in tree(),
        second in tree(),
    ) {
        let (value, first, second) = (tree.build(), first.build(), second.build());
        let [rate, mass] = [coord("y").dot(), sym("m")];
        let mut table = TrigKernelTable::new();
        let polynomial = table.polynomial_of(value).unwrap();
        let replacements = [
            (table.atom_id(rate).unwrap(), table.polynomial_of(first).unwrap()),
            (table.atom_id(mass).unwrap(), table.polynomial_of(second).unwrap()),
        ];
        let Some(substituted) = table.substitute(&polynomial, &replacements) else {
            // Only a negative power of a replaced atom has no polynomial substitution.
            let replaced = [replacements[0].0, replacements[1].0];
            let negative_power = polynomial.terms().any(|(monomial, _)| {
                monomial.iter().any(|&(id, exponent)| exponent < 0 && replaced.contains(&id))
            });
            prop_assert!(negative_power, "{}", value.to_input());
            return Ok(());
        };
        let expected = value.subs_many(&[(rate, first), (mass, second)]).unwrap();
        // The rewrite bounds expansions by the terms of unreduced sums, so it may refuse
        // what the polynomials, which reduce as they go, can still hold: compare where
        // both give a result.
        let Ok(expected) = trig_normal_form_by_rewriting(expected) else {
            return Ok(());
        };
        prop_assert_eq!(table.to_expr(&substituted).unwrap(), expected);
    }
}

#[test]
fn an_atom_inside_a_sine_is_not_substituted_on_polynomials() {
    let phi = coord("phi_1");
    let mut table = TrigKernelTable::new();
    let value = table.polynomial_of(phi * crate::cos(phi)).unwrap();
    let zero = table.polynomial_of(Expr::zero()).unwrap();
    let id = table.atom_id(phi).unwrap();
    assert!(table.substitute(&value, &[(id, zero)]).is_none());
}

#[test]
fn exponents_too_large_for_the_polynomials_are_refused() {
    let x = sym("x");
    let mut table = TrigKernelTable::new();
    assert!(table.polynomial_of(x.pow(1i64 << 40)).is_none());
    // Each factor is small; their product's exponent is not.
    let factor = table.polynomial_of(x.pow(1 << 18) + 1).unwrap();
    let square = table.multiply(&factor, &factor);
    let fourth = table.multiply(&square, &square);
    assert!(!table.overflowed());
    let _eighth = table.multiply(&fourth, &fourth);
    assert!(table.overflowed(), "x^(2^21) was made without notice");
    assert!(
        table.polynomial_of(x).is_none(),
        "an overflowed table still converts"
    );
}

#[test]
fn what_the_polynomials_cannot_hold_is_refused() {
    let x = sym("x");
    let refused = [
        Expr::float(0.5).unwrap() * x,
        x.pow(rat(1, 2)),
        crate::exp(x),
        crate::sin(rat(1, 2) * x),
        crate::sin(x + 1),
        crate::sin(13 * x),
        crate::sin(x * sym("y")),
        (x + 1).pow(-1),
        crate::sin(x).pow(-1),
        crate::pi() * x,
        (x + sym("y") + sym("z")).pow(200),
        crate::sin(x).pow(1_000_000),
        sym("m") * crate::sin(x).pow(1_000_000),
        (sym("m") * crate::sin(x)).pow(1_000_000),
        crate::sin(x - Expr::integer(i64::MIN) * sym("y")),
    ];
    for value in refused {
        assert!(
            TrigKernelTable::new().polynomial_of(value).is_none(),
            "{}",
            value.to_input()
        );
    }
}

/// The largest-magnitude multiple an `i64` holds is one part of the angle, not an overflow:
/// sin(x + m·y) = sin x·cos(m·y) + cos x·sin(m·y) with m = −2⁶³.
#[test]
fn a_multiple_of_the_least_integer_is_kept_whole() {
    let [x, y] = [sym("x"), sym("y")];
    let multiple = Expr::integer(i64::MIN) * y;
    let split = trig_normal_form_by_rewriting(sin(x + multiple)).unwrap();
    let by_hand = (sin(x) * cos(multiple) + cos(x) * sin(multiple))
        .expand()
        .unwrap();
    assert_eq!(split, trig_normal_form_by_rewriting(by_hand).unwrap());
}

#[test]
fn a_power_too_large_to_multiply_out_is_an_error_not_a_stall() {
    let [x, y, z] = [sym("x"), sym("y"), sym("z")];
    let error = trig_normal_form((x + y + crate::sin(z)).pow(300)).unwrap_err();
    assert!(matches!(error, MathError::TooLarge { .. }), "{error}");
}

#[test]
fn a_sine_power_past_the_reduction_bound_is_an_error_on_both_routes() {
    let x = sym("x");
    let value = sin(x).pow(1_000_000) + x;
    assert!(TrigKernelTable::new().polynomial_of(value).is_none());
    let error = trig_normal_form_by_rewriting(value).unwrap_err();
    assert!(matches!(error, MathError::TooLarge { .. }), "{error}");
}

/// The rule serves both conventions of `trig.rs`: with `s = x₀`, `c = x₁`,
/// `c⁵·s = c·s·(1 − s²)² = c·s − 2c·s³ + c·s⁵` when cosines are eliminated, and
/// `s³·c² = s·(1 − c²)·c² = s·c² − s·c⁴` when sines are.
#[test]
fn the_poly_reduction_of_simplify_and_is_zero_uses_the_rule_in_both_directions() {
    use crate::trig::reduce_squares;
    use symlab_poly::Poly;
    let [s, c] = [Poly::var(0, 2), Poly::var(1, 2)];
    let cosine_eliminated = reduce_squares(&(&c.pow(5) * &s), 1, 0);
    let twice = Rational::from(2);
    let by_hand = &(&(&c * &s) - &(&c * &s.pow(3)).scale(&twice)) + &(&c * &s.pow(5));
    assert_eq!(cosine_eliminated, by_hand);
    let sine_eliminated = reduce_squares(&(&s.pow(3) * &c.pow(2)), 0, 1);
    assert_eq!(sine_eliminated, &(&s * &c.pow(2)) - &(&s * &c.pow(4)));
}
