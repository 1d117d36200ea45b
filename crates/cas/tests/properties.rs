//! Seeded property tests on random expression trees over three symbols:
//! value-preserving operations are checked numerically at random points, the
//! input form is checked to parse back, and construction order is checked not
//! to matter.
//!
//! Tolerances: values are compared with a relative tolerance of 1e-9 (plus
//! 1e-9 absolute); derivatives against a central finite difference with step
//! h = 1e-5, whose truncation error O(h²) and rounding error O(ε/h) give a
//! stated tolerance of 1e-4 relative (plus 1e-4 absolute).

use std::collections::HashMap;

use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use symlab_cas::{
    Expr, SignOutcome, cos, diff, exp, in_open, parse_expr, positive, real, sign_of, sin, sym,
};

/// A random expression shape, turned into an `Expr` by [`Tree::build`].
#[derive(Clone, Debug)]
enum Tree {
    Symbol(usize),
    Integer(i32),
    Half,
    Add(Box<Tree>, Box<Tree>),
    Sub(Box<Tree>, Box<Tree>),
    Mul(Box<Tree>, Box<Tree>),
    /// Division by `u^2 + 1` keeps the value finite at every point.
    DivideBySquarePlusOne(Box<Tree>, Box<Tree>),
    Pow(Box<Tree>, u32),
    Sin(Box<Tree>),
    Cos(Box<Tree>),
    /// `exp(sin(u))` stays bounded.
    ExpSin(Box<Tree>),
    /// `sqrt(u^2 + 1)`.
    SqrtSquarePlusOne(Box<Tree>),
}

fn symbols() -> [Expr; 3] {
    [sym("x"), sym("y"), sym("z")]
}

/// Symbols with assumptions, for the soundness check of `sign_of`: r > 0,
/// alpha in (0, 1), w real.
fn assumed_symbols() -> [Expr; 3] {
    [
        sym("r").assume(positive()),
        sym("alpha").assume(in_open(0, 1)),
        sym("w").assume(real()),
    ]
}

impl Tree {
    fn build(&self) -> Expr {
        self.build_over(symbols())
    }

    fn build_over(&self, [x, y, z]: [Expr; 3]) -> Expr {
        let build = |tree: &Tree| tree.build_over([x, y, z]);
        match self {
            Tree::Symbol(index) => [x, y, z][*index],
            Tree::Integer(value) => Expr::from(*value),
            Tree::Half => symlab_cas::rat(1, 2),
            Tree::Add(a, b) => build(a) + build(b),
            Tree::Sub(a, b) => build(a) - build(b),
            Tree::Mul(a, b) => build(a) * build(b),
            Tree::DivideBySquarePlusOne(a, b) => build(a) / (build(b).pow(2) + 1),
            Tree::Pow(a, n) => build(a).pow(*n as i32),
            Tree::Sin(a) => sin(build(a)),
            Tree::Cos(a) => cos(build(a)),
            Tree::ExpSin(a) => exp(sin(build(a))),
            Tree::SqrtSquarePlusOne(a) => (build(a).pow(2) + 1).sqrt(),
        }
    }
}

fn tree() -> impl Strategy<Value = Tree> {
    let leaf = prop_oneof![
        (0usize..3).prop_map(Tree::Symbol),
        (-3i32..=3).prop_map(Tree::Integer),
        Just(Tree::Half),
    ];
    leaf.prop_recursive(4, 24, 2, |inner| {
        prop_oneof![
            (inner.clone(), inner.clone()).prop_map(|(a, b)| Tree::Add(Box::new(a), Box::new(b))),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| Tree::Sub(Box::new(a), Box::new(b))),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| Tree::Mul(Box::new(a), Box::new(b))),
            (inner.clone(), inner.clone())
                .prop_map(|(a, b)| Tree::DivideBySquarePlusOne(Box::new(a), Box::new(b))),
            (inner.clone(), 0u32..4).prop_map(|(a, n)| Tree::Pow(Box::new(a), n)),
            inner.clone().prop_map(|a| Tree::Sin(Box::new(a))),
            inner.clone().prop_map(|a| Tree::Cos(Box::new(a))),
            inner.clone().prop_map(|a| Tree::ExpSin(Box::new(a))),
            inner.prop_map(|a| Tree::SqrtSquarePlusOne(Box::new(a))),
        ]
    })
}

fn point() -> impl Strategy<Value = [f64; 3]> {
    [-2.0f64..2.0, -2.0f64..2.0, -2.0f64..2.0]
}

fn values_at(point: [f64; 3]) -> HashMap<Expr, f64> {
    symbols().into_iter().zip(point).collect()
}

fn close(a: f64, b: f64, tolerance: f64) -> bool {
    (a - b).abs() <= tolerance * (1.0 + a.abs().max(b.abs()))
}

fn config() -> Config {
    Config {
        cases: 256,
        rng_seed: RngSeed::Fixed(0x05EE_DCA5),
        failure_persistence: None,
        ..Config::default()
    }
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn expand_preserves_value(tree in tree(), point in point()) {
        let value = tree.build();
        let values = values_at(point);
        let expanded = value.expand().unwrap();
        let (before, after) = (value.eval_f64(&values).unwrap(), expanded.eval_f64(&values).unwrap());
        prop_assert!(close(before, after, 1e-9), "{value:?} = {before}, expanded {expanded:?} = {after}");
    }

    #[test]
    fn subs_preserves_value(tree in tree(), point in point()) {
        let [x, y, z] = symbols();
        let value = tree.build();
        let substituted = value.subs_many(&[(x, y + 1), (y, z * 2)]).unwrap();
        let moved = values_at([point[1] + 1.0, point[2] * 2.0, point[2]]);
        let direct = value.eval_f64(&moved).unwrap();
        let via_subs = substituted.eval_f64(&values_at(point)).unwrap();
        prop_assert!(close(direct, via_subs, 1e-9), "{value:?}: {direct} vs {via_subs}");
    }

    #[test]
    fn diff_agrees_with_central_difference(tree in tree(), point in point()) {
        let [x, _, _] = symbols();
        let value = tree.build();
        let derivative = diff(value, x).unwrap();
        let h = 1e-5;
        let at = |offset: f64| value.eval_f64(&values_at([point[0] + offset, point[1], point[2]])).unwrap();
        let numeric = (at(h) - at(-h)) / (2.0 * h);
        let symbolic = derivative.eval_f64(&values_at(point)).unwrap();
        prop_assert!(close(numeric, symbolic, 1e-4), "d/dx {value:?} = {derivative:?}: {symbolic} vs {numeric}");
    }

    #[test]
    fn input_form_parses_back(tree in tree()) {
        let value = tree.build();
        let text = value.to_input();
        prop_assert_eq!(parse_expr(&text), Ok(value), "through `{}`", text);
    }

    #[test]
    fn construction_order_does_not_matter(trees in proptest::collection::vec(tree(), 1..6), rotation in 0usize..6) {
        let terms: Vec<Expr> = trees.iter().map(Tree::build).collect();
        let mut rotated = terms.clone();
        rotated.rotate_left(rotation % terms.len());
        rotated.reverse();
        let forward: Expr = terms.iter().copied().sum();
        let backward: Expr = rotated.iter().copied().fold(Expr::zero(), |sum, term| sum + term);
        prop_assert_eq!(forward, backward);
        prop_assert_eq!(forward.to_latex(), backward.to_latex());
        let product_forward: Expr = terms.iter().copied().product();
        let product_backward: Expr = rotated.iter().copied().fold(Expr::one(), |product, factor| factor * product);
        prop_assert_eq!(product_forward, product_backward);
        prop_assert_eq!(product_forward.to_typst(), product_backward.to_typst());
    }

    #[test]
    fn sign_of_is_sound(tree in tree(), r in 0.001f64..10.0, alpha in 0.001f64..0.999, w in -10.0f64..10.0) {
        let value = tree.build_over(assumed_symbols());
        let values: HashMap<Expr, f64> = assumed_symbols().into_iter().zip([r, alpha, w]).collect();
        let number = value.eval_f64(&values).unwrap();
        let consistent = match sign_of(value) {
            SignOutcome::Positive => number > 0.0,
            SignOutcome::Negative => number < 0.0,
            SignOutcome::Zero => number == 0.0,
            SignOutcome::Nonnegative => number >= 0.0,
            SignOutcome::Nonpositive => number <= 0.0,
            SignOutcome::Unknown => true,
        };
        prop_assert!(consistent, "sign_of({value:?}) = {:?} but the value is {number}", sign_of(value));
    }

    #[test]
    fn parser_never_panics_and_round_trips(text in "[-+*/^()xy0-9.,= sinco'_e]{0,40}") {
        if let Ok(symlab_cas::Parsed::Expr(value)) = symlab_cas::parse(&text) {
            let printed = value.to_input();
            prop_assert_eq!(
                symlab_cas::parse(&printed),
                Ok(symlab_cas::Parsed::Expr(value)),
                "{:?} printed as {:?}", text, printed
            );
        }
    }
}
