//! Seeded property tests for the rational-function and simplification
//! layer: `together`, `factor` and `simplify` preserve the numeric value at
//! random points, `simplify(e) − e` is never found non-zero, `together` is
//! an idempotent normal form that `factor` preserves, and
//! `simplify(diff(integrate(f)) − f) = 0` for random sums of supported terms.
//!
//! Tolerances: values are compared with a relative tolerance of 1e-7 (plus
//! 1e-7 absolute); points where either side cannot be evaluated (a pole of a
//! random denominator) or is larger than 1e6 in magnitude (near a pole,
//! where cancellation makes f64 comparisons meaningless) are skipped.

use std::collections::HashMap;

use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use symlab_cas::{
    Expr, ZeroTest, cos, diff, exp, factor, integrate, is_zero, rat, simplify, sin, sym, together,
};

#[derive(Clone, Debug)]
enum Tree {
    Symbol(usize),
    Integer(i32),
    Half,
    Add(Box<Tree>, Box<Tree>),
    Sub(Box<Tree>, Box<Tree>),
    Mul(Box<Tree>, Box<Tree>),
    Div(Box<Tree>, Box<Tree>),
    Pow(Box<Tree>, u32),
    Sin(Box<Tree>),
    Cos(Box<Tree>),
    SinSquaredPlusCosSquared(Box<Tree>),
    Exp(Box<Tree>),
}

fn symbols() -> [Expr; 3] {
    [sym("x"), sym("y"), sym("z")]
}

impl Tree {
    fn build(&self) -> Option<Expr> {
        let [x, y, z] = symbols();
        Some(match self {
            Tree::Symbol(index) => [x, y, z][*index],
            Tree::Integer(value) => Expr::from(*value),
            Tree::Half => rat(1, 2),
            Tree::Add(a, b) => a.build()? + b.build()?,
            Tree::Sub(a, b) => a.build()? - b.build()?,
            Tree::Mul(a, b) => a.build()? * b.build()?,
            Tree::Div(a, b) => a.build()?.try_div(b.build()?).ok()?,
            Tree::Pow(a, n) => a.build()?.pow(*n as i32),
            Tree::Sin(a) => sin(a.build()?),
            Tree::Cos(a) => cos(a.build()?),
            Tree::SinSquaredPlusCosSquared(a) => {
                let inner = a.build()?;
                sin(inner).pow(2) + cos(inner).pow(2)
            }
            Tree::Exp(a) => exp(sin(a.build()?)),
        })
    }
}

fn tree() -> impl Strategy<Value = Tree> {
    let leaf = prop_oneof![
        3 => (0usize..3).prop_map(Tree::Symbol),
        2 => (-3i32..=3).prop_map(Tree::Integer),
        1 => Just(Tree::Half),
    ];
    leaf.prop_recursive(4, 20, 2, |inner| {
        prop_oneof![
            (inner.clone(), inner.clone()).prop_map(|(a, b)| Tree::Add(Box::new(a), Box::new(b))),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| Tree::Sub(Box::new(a), Box::new(b))),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| Tree::Mul(Box::new(a), Box::new(b))),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| Tree::Div(Box::new(a), Box::new(b))),
            (inner.clone(), 0u32..4).prop_map(|(a, n)| Tree::Pow(Box::new(a), n)),
            inner.clone().prop_map(|a| Tree::Sin(Box::new(a))),
            inner.clone().prop_map(|a| Tree::Cos(Box::new(a))),
            inner
                .clone()
                .prop_map(|a| Tree::SinSquaredPlusCosSquared(Box::new(a))),
            inner.prop_map(|a| Tree::Exp(Box::new(a))),
        ]
    })
}

fn point() -> impl Strategy<Value = [f64; 3]> {
    [-2.0f64..2.0, -2.0f64..2.0, -2.0f64..2.0]
}

fn values_at(point: [f64; 3]) -> HashMap<Expr, f64> {
    symbols().into_iter().zip(point).collect()
}

/// Both values, unless either side is undefined or too large to compare.
fn comparable(left: Expr, right: Expr, point: [f64; 3]) -> Option<(f64, f64)> {
    let values = values_at(point);
    let (a, b) = (left.eval_f64(&values).ok()?, right.eval_f64(&values).ok()?);
    (a.abs() < 1e6 && b.abs() < 1e6).then_some((a, b))
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-7 * (1.0 + a.abs().max(b.abs()))
}

fn config(cases: u32) -> Config {
    Config {
        cases,
        rng_seed: RngSeed::Fixed(0x5EED_B41D),
        failure_persistence: None,
        ..Config::default()
    }
}

/// A term of the first supported class: `c · xⁿ · exp(αx + β) · trig(ωx + φ)^k`.
#[derive(Clone, Debug)]
struct ExponentialTerm {
    coefficient: i32,
    power: u32,
    exponential: Option<(i32, i32)>,
    trig: Option<(bool, i32, i32, u32)>,
}

/// A term of the second class: `c / (x − r)^m` or `(b x + c) / (x² + p x + q)^m`
/// with `4q > p²`.
#[derive(Clone, Debug)]
enum RationalTerm {
    Linear {
        numerator: i32,
        root: i32,
        power: u32,
    },
    Quadratic {
        slope: i32,
        constant: i32,
        p: i32,
        q_excess: u32,
        power: u32,
    },
    /// `c / (x − a − r)^m` with a symbolic `a`.
    SymbolicLinear {
        numerator: i32,
        shift: i32,
        power: u32,
    },
    /// `(b x + c) / (x² + w)^m` with a symbolic `w > 0`.
    SymbolicQuadratic {
        slope: i32,
        constant: i32,
        power: u32,
    },
}

fn exponential_term() -> impl Strategy<Value = ExponentialTerm> {
    (
        -4i32..=4,
        0u32..3,
        proptest::option::of((-2i32..=2, -1i32..=1)),
        proptest::option::of((any::<bool>(), -3i32..=3, -1i32..=1, 1u32..3)),
    )
        .prop_map(|(coefficient, power, exponential, trig)| ExponentialTerm {
            coefficient,
            power,
            exponential,
            trig,
        })
}

fn rational_term() -> impl Strategy<Value = RationalTerm> {
    prop_oneof![
        (-4i32..=4, -3i32..=3, 1u32..3).prop_map(|(numerator, shift, power)| {
            RationalTerm::SymbolicLinear {
                numerator,
                shift,
                power,
            }
        }),
        (-3i32..=3, -3i32..=3, 1u32..3).prop_map(|(slope, constant, power)| {
            RationalTerm::SymbolicQuadratic {
                slope,
                constant,
                power,
            }
        }),
        (-4i32..=4, -3i32..=3, 1u32..3).prop_map(|(numerator, root, power)| RationalTerm::Linear {
            numerator,
            root,
            power
        }),
        (-3i32..=3, -3i32..=3, -3i32..=3, 1u32..4, 1u32..3).prop_map(
            |(slope, constant, p, q_excess, power)| {
                RationalTerm::Quadratic {
                    slope,
                    constant,
                    p,
                    q_excess,
                    power,
                }
            }
        ),
    ]
}

impl ExponentialTerm {
    fn build(&self, x: Expr) -> Expr {
        let mut value = Expr::from(self.coefficient) * x.pow(self.power as i32);
        if let Some((slope, intercept)) = self.exponential {
            // A slope of 2 stands for the symbolic rate `a` (assumed non-zero
            // generically, like every parameter in a denominator).
            let rate = if slope == 2 {
                sym("a")
            } else {
                Expr::from(slope)
            };
            value = value * exp(rate * x + intercept);
        }
        if let Some((is_sine, frequency, phase, power)) = self.trig {
            let angle = frequency * x + phase;
            let function = if is_sine { sin(angle) } else { cos(angle) };
            value = value * function.pow(power as i32);
        }
        value
    }
}

impl RationalTerm {
    fn build(&self, x: Expr) -> Expr {
        match *self {
            RationalTerm::Linear {
                numerator,
                root,
                power,
            } => numerator / (x - root).pow(power as i32),
            RationalTerm::Quadratic {
                slope,
                constant,
                p,
                q_excess,
                power,
            } => {
                // q = ⌈p²/4⌉ + excess > p²/4: no real roots.
                let q = (p * p + 3) / 4 + q_excess as i32;
                (slope * x + constant) / (x.pow(2) + p * x + q).pow(power as i32)
            }
            RationalTerm::SymbolicLinear {
                numerator,
                shift,
                power,
            } => numerator / (x - sym("a") - shift).pow(power as i32),
            RationalTerm::SymbolicQuadratic {
                slope,
                constant,
                power,
            } => {
                let w = sym("w").assume(symlab_cas::positive());
                (slope * x + constant) / (x.pow(2) + w).pow(power as i32)
            }
        }
    }
}

proptest! {
    #![proptest_config(config(256))]

    #[test]
    fn together_preserves_value(tree in tree(), point in point()) {
        let Some(value) = tree.build() else { return Ok(()) };
        let normal_form = together(value).unwrap();
        if let Some((before, after)) = comparable(value, normal_form, point) {
            prop_assert!(close(before, after), "{value:?} = {before}, together {normal_form:?} = {after}");
        }
    }

    #[test]
    fn together_is_a_normal_form(tree in tree()) {
        let Some(value) = tree.build() else { return Ok(()) };
        let normal_form = together(value).unwrap();
        prop_assert_eq!(together(normal_form).unwrap(), normal_form, "together is idempotent on {:?}", value);
        prop_assert_eq!(together(factor(value).unwrap()).unwrap(), normal_form, "factor keeps the normal form of {:?}", value);
        prop_assert_eq!(is_zero(value - normal_form), ZeroTest::Proved(true), "{:?} vs {:?}", value, normal_form);
    }

    #[test]
    fn factor_preserves_value(tree in tree(), point in point()) {
        let Some(value) = tree.build() else { return Ok(()) };
        let factored = factor(value).unwrap();
        if let Some((before, after)) = comparable(value, factored, point) {
            prop_assert!(close(before, after), "{value:?} = {before}, factor {factored:?} = {after}");
        }
    }

    #[test]
    fn simplify_preserves_value(tree in tree(), point in point()) {
        let Some(value) = tree.build() else { return Ok(()) };
        let simplified = simplify(value).unwrap();
        if let Some((before, after)) = comparable(value, simplified, point) {
            prop_assert!(close(before, after), "{value:?} = {before}, simplify {simplified:?} = {after}");
        }
        let difference = is_zero(value - simplified);
        prop_assert!(!matches!(difference, ZeroTest::NumericallyNonzero { .. } | ZeroTest::Proved(false)),
            "{value:?} vs {simplified:?}: {difference:?}");
    }
}

proptest! {
    #![proptest_config(config(96))]

    #[test]
    fn antiderivative_differentiates_back(
        exponential_terms in proptest::collection::vec(exponential_term(), 0..3),
        rational_terms in proptest::collection::vec(rational_term(), 0..3),
    ) {
        let x = sym("x");
        let integrand: Expr = exponential_terms.iter().map(|term| term.build(x))
            .chain(rational_terms.iter().map(|term| term.build(x)))
            .sum();
        let antiderivative = integrate(integrand, x).unwrap();
        let derivative = diff(antiderivative, x).unwrap();
        prop_assert_eq!(simplify(derivative - integrand).unwrap(), Expr::zero(),
            "f = {:?}, F = {:?}", integrand, antiderivative);
        let point = HashMap::from([(x, 0.3), (sym("a"), 0.7), (sym("w").assume(symlab_cas::positive()), 1.3)]);
        if let (Ok(left), Ok(right)) = (derivative.eval_f64(&point), integrand.eval_f64(&point)) {
            prop_assert!(close(left, right), "F'(0.3) = {left}, f(0.3) = {right}");
        }
    }
}

/// Wider random expressions for the no-panic property: floats, every known
/// function, undefined functions, symbolic and rational exponents.
#[derive(Clone, Debug)]
enum WideTree {
    Leaf(Tree),
    Float(i32),
    Function(usize, Box<WideTree>),
    Applied(Box<WideTree>),
    Power(Box<WideTree>, Box<WideTree>),
    RationalPower(Box<WideTree>, i32, i32),
    Sum(Box<WideTree>, Box<WideTree>),
    Product(Box<WideTree>, Box<WideTree>),
    Quotient(Box<WideTree>, Box<WideTree>),
}

impl WideTree {
    fn build(&self) -> Option<Expr> {
        use symlab_cas::{FunctionKind, try_function};
        Some(match self {
            WideTree::Leaf(tree) => tree.build()?,
            WideTree::Float(value) => Expr::float(f64::from(*value) / 4.0).ok()?,
            WideTree::Function(index, argument) => {
                let kind = FunctionKind::ALL[*index % FunctionKind::ALL.len()];
                let argument = argument.build()?;
                let args = if kind.arity() == 2 {
                    vec![argument, Expr::one()]
                } else {
                    vec![argument]
                };
                try_function(kind, &args)?.ok()?
            }
            WideTree::Applied(argument) => symlab_cas::func("y", argument.build()?),
            WideTree::Power(base, exponent) => base.build()?.try_pow(exponent.build()?).ok()?,
            WideTree::RationalPower(base, numerator, denominator) => base
                .build()?
                .try_pow(symlab_cas::try_rat(i64::from(*numerator), i64::from(*denominator)).ok()?)
                .ok()?,
            WideTree::Sum(a, b) => a.build()?.try_add(b.build()?).ok()?,
            WideTree::Product(a, b) => a.build()?.try_mul(b.build()?).ok()?,
            WideTree::Quotient(a, b) => a.build()?.try_div(b.build()?).ok()?,
        })
    }
}

fn wide_tree() -> impl Strategy<Value = WideTree> {
    let leaf = prop_oneof![
        4 => tree().prop_map(WideTree::Leaf),
        1 => (-8i32..=8).prop_map(WideTree::Float),
    ];
    leaf.prop_recursive(3, 16, 2, |inner| {
        prop_oneof![
            (0..symlab_cas::FunctionKind::ALL.len(), inner.clone())
                .prop_map(|(index, a)| WideTree::Function(index, Box::new(a))),
            inner.clone().prop_map(|a| WideTree::Applied(Box::new(a))),
            (inner.clone(), inner.clone())
                .prop_map(|(a, b)| WideTree::Power(Box::new(a), Box::new(b))),
            (inner.clone(), -5i32..=5, 1i32..=4).prop_map(|(a, n, d)| WideTree::RationalPower(
                Box::new(a),
                n,
                d
            )),
            (inner.clone(), inner.clone())
                .prop_map(|(a, b)| WideTree::Sum(Box::new(a), Box::new(b))),
            (inner.clone(), inner.clone())
                .prop_map(|(a, b)| WideTree::Product(Box::new(a), Box::new(b))),
            (inner.clone(), inner).prop_map(|(a, b)| WideTree::Quotient(Box::new(a), Box::new(b))),
        ]
    })
}

proptest! {
    #![proptest_config(config(192))]

    /// No public operation of this layer panics, whatever the input; results
    /// are values or errors.
    #[test]
    fn no_operation_panics(tree in wide_tree()) {
        let Some(value) = tree.build() else { return Ok(()) };
        let x = sym("x");
        // integrate_definite is checked for panics only here (its values by tests/integration.rs).
        let _ = symlab_cas::integrate_definite(value, x, Expr::zero(), Expr::one());
        if let Ok((numerator, denominator)) = symlab_cas::numer_denom(value) {
            prop_assert!(!denominator.is_zero(), "{:?}: a zero denominator", value);
            prop_assert!(!matches!(is_zero(value - numerator / denominator), ZeroTest::NumericallyNonzero { .. } | ZeroTest::Proved(false)),
                "{:?}: numer_denom gave {:?} / {:?}", value, numerator, denominator);
        }
        // A value proved zero is zero wherever it can be evaluated.
        if is_zero(value) == ZeroTest::Proved(true)
            && let Some((at_point, _)) = comparable(value, Expr::zero(), [0.731, 1.37, -0.59])
        {
            prop_assert!(close(at_point, 0.0), "{:?} is proved zero but is {} at a point", value, at_point);
        }
        for (operation, result) in [("together", together(value)), ("factor", factor(value))] {
            if let Ok(result) = result {
                prop_assert!(!matches!(is_zero(value - result), ZeroTest::NumericallyNonzero { .. } | ZeroTest::Proved(false)),
                    "{:?}: {} gave {:?}", value, operation, result);
            }
        }
        if let Ok(antiderivative) = integrate(value, x)
            && let Ok(derivative) = symlab_cas::diff(antiderivative, x)
        {
            prop_assert!(!matches!(is_zero(derivative - value), ZeroTest::NumericallyNonzero { .. } | ZeroTest::Proved(false)),
                "{:?}: integrate gave {:?}", value, antiderivative);
        }
        if let Ok(simplified) = simplify(value) {
            prop_assert!(!matches!(is_zero(value - simplified), ZeroTest::NumericallyNonzero { .. } | ZeroTest::Proved(false)),
                "{:?} simplified to {:?}", value, simplified);
        }
    }
}
