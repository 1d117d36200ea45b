//! The expression handle [`Expr`], the node kinds it points to, and the
//! read-only [`View`] through which other modules inspect a node.
//!
//! Invariant: every stored node is canonical (see `canonical.rs`); this module
//! only wraps and unwraps nodes and never builds a node from parts itself, with
//! one exception, the leaf constructors `Expr::raw_*`, which `canonical.rs`
//! calls once it has established the invariants.

use std::fmt;
use std::sync::atomic::{AtomicU32, Ordering as AtomicOrdering};

use symlab_poly::Rational;

use crate::arena;
use crate::assume::Assumptions;
use crate::number::Number;

/// Integers up to this magnitude have a cached handle (see [`Expr::integer`]).
const SMALL_INTEGER_LIMIT: i64 = 1024;

/// A symbolic expression: a `Copy` handle into the process-wide arena.
///
/// Structurally equal expressions are the same handle, so `==` is a single
/// integer comparison. `Ord` is the canonical structural order (defined in
/// `order.rs`), identical on every run and machine.
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
pub struct Expr(u32);

/// One entry of a sum or product in the shared GiNaC-style representation.
///
/// In a sum the entry stands for `coefficient · rest` and `coefficient` is
/// always a number; in a product it stands for `rest ^ coefficient` (the
/// coefficient is the exponent, any expression).
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub struct Pair {
    /// The term of a sum, or the base of a product's factor.
    pub rest: Expr,
    /// The numeric coefficient of a sum's term, or the exponent of a factor.
    pub coefficient: Expr,
}

/// A sum or a product: an overall number and sorted pairs.
///
/// For a sum, the value is `number + Σ coefficientᵢ·restᵢ`; for a product it is
/// `number · Π restᵢ^coefficientᵢ`. Invariants are listed in `canonical.rs`.
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub(crate) struct PairSeq {
    pub(crate) number: Number,
    pub(crate) pairs: Box<[Pair]>,
}

/// A named symbol with the assumptions it was created with.
///
/// A symbol can also stand for a mathematical constant ([`Constant`]): π is
/// the symbol `pi` flagged as the constant, with the assumption that it lies
/// in a narrow rational interval around its value. Because π is
/// transcendental, treating it as an indeterminate in polynomial and rational
/// arithmetic is exact; only numeric evaluation and the exact trigonometric
/// values of `canonical.rs` look at the flag.
#[derive(Clone, PartialEq, Eq, Hash, Debug, PartialOrd, Ord)]
pub struct Symbol {
    name: Box<str>,
    assumptions: Assumptions,
    constant: Option<Constant>,
}

/// A mathematical constant that is stored as a flagged symbol (see [`Symbol`]).
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug, PartialOrd, Ord)]
pub enum Constant {
    /// π, the ratio of a circle's circumference to its diameter.
    Pi,
}

impl Constant {
    /// The constant's value as the nearest `f64`.
    pub fn value(self) -> f64 {
        match self {
            Constant::Pi => std::f64::consts::PI,
        }
    }

    /// The constant's name in input form, e.g. `pi`.
    pub fn name(self) -> &'static str {
        match self {
            Constant::Pi => "pi",
        }
    }
}

impl Symbol {
    /// The symbol's name as written by the user, e.g. `phi_1`.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The assumptions attached to the symbol.
    pub fn assumptions(&self) -> &Assumptions {
        &self.assumptions
    }

    /// The constant this symbol stands for, if it is one (π), or `None` for
    /// an ordinary symbol.
    pub fn constant(&self) -> Option<Constant> {
        self.constant
    }
}

/// The known functions. `sqrt` is not here: it is the power `x^(1/2)`.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug, PartialOrd, Ord)]
pub enum FunctionKind {
    /// Sine.
    Sin,
    /// Cosine.
    Cos,
    /// Tangent.
    Tan,
    /// The exponential function.
    Exp,
    /// The natural logarithm.
    Log,
    /// Absolute value.
    Abs,
    /// Sign: −1, 0 or 1.
    Sign,
    /// Arctangent, with values in (−π/2, π/2).
    Atan,
    /// Two-argument arctangent `atan2(y, x)`.
    Atan2,
    /// Heaviside step with `heaviside(0) = 1/2` (MATLAB's convention).
    Heaviside,
    /// Dirac delta.
    Dirac,
    /// Hyperbolic sine, `sinh(u) = (eᵘ − e⁻ᵘ)/2`.
    Sinh,
    /// Hyperbolic cosine, `cosh(u) = (eᵘ + e⁻ᵘ)/2`.
    Cosh,
}

impl FunctionKind {
    /// All kinds, in their canonical order.
    pub const ALL: [FunctionKind; 13] = [
        FunctionKind::Sin,
        FunctionKind::Cos,
        FunctionKind::Tan,
        FunctionKind::Exp,
        FunctionKind::Log,
        FunctionKind::Abs,
        FunctionKind::Sign,
        FunctionKind::Atan,
        FunctionKind::Atan2,
        FunctionKind::Heaviside,
        FunctionKind::Dirac,
        FunctionKind::Sinh,
        FunctionKind::Cosh,
    ];

    /// The name used in input form, e.g. `sin`.
    pub fn name(self) -> &'static str {
        match self {
            FunctionKind::Sin => "sin",
            FunctionKind::Cos => "cos",
            FunctionKind::Tan => "tan",
            FunctionKind::Exp => "exp",
            FunctionKind::Log => "log",
            FunctionKind::Abs => "abs",
            FunctionKind::Sign => "sign",
            FunctionKind::Atan => "atan",
            FunctionKind::Atan2 => "atan2",
            FunctionKind::Heaviside => "heaviside",
            FunctionKind::Dirac => "dirac",
            FunctionKind::Sinh => "sinh",
            FunctionKind::Cosh => "cosh",
        }
    }

    /// The number of arguments the function takes.
    pub fn arity(self) -> usize {
        match self {
            FunctionKind::Atan2 => 2,
            _ => 1,
        }
    }

    /// The kind with input-form name `name`.
    pub fn from_name(name: &str) -> Option<FunctionKind> {
        FunctionKind::ALL
            .into_iter()
            .find(|kind| kind.name() == name)
    }
}

/// An undefined function of one argument, possibly differentiated:
/// `y(t)`, `ẏ(t)`, `y(0)`, `ẏ(0)` are all `Applied` nodes.
///
/// The value is the `derivative_order`-th derivative of the function `name`,
/// evaluated at `argument`. Because the function has one argument, the
/// derivative at a point is simply the derivative function applied to the
/// point, so substituting `t = 0` in `ẏ(t)` gives `ẏ(0)` with no extra node.
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub(crate) struct Applied {
    pub(crate) name: Box<str>,
    pub(crate) derivative_order: u32,
    pub(crate) argument: Expr,
}

/// A stored node. See `canonical.rs` for the invariants of each kind.
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub(crate) enum Node {
    Number(Number),
    /// Boxed: a symbol's assumptions are large, and every node takes the
    /// size of the largest kind in the arena.
    Symbol(Box<Symbol>),
    Applied(Applied),
    Function(FunctionKind, Box<[Expr]>),
    Pow(Expr, Expr),
    Mul(PairSeq),
    Add(PairSeq),
}

/// A borrowed look at one node: what kind it is and its parts.
///
/// This is the inspection interface for code outside the engine core (the
/// polynomial bridge, printers, numeric compilers): match on it instead of
/// relying on how nodes are stored.
#[derive(Clone, Copy, Debug)]
pub enum View<'a> {
    /// A number.
    Number(&'a Number),
    /// A symbol.
    Symbol(&'a Symbol),
    /// An undefined function value, `name^(derivative_order)(argument)`.
    Applied {
        /// The function's name, e.g. `phi_1`.
        name: &'a str,
        /// How many times the function is differentiated (0 for `y(t)`).
        derivative_order: u32,
        /// The argument, e.g. `t` or `0`.
        argument: Expr,
    },
    /// A known function applied to its arguments.
    Function {
        /// Which function.
        kind: FunctionKind,
        /// Its arguments (`kind.arity()` of them).
        args: &'a [Expr],
    },
    /// `base ^ exponent` standing alone (inside products, powers are pairs).
    Pow {
        /// The base.
        base: Expr,
        /// The exponent.
        exponent: Expr,
    },
    /// `coefficient · Π factorᵢ.rest ^ factorᵢ.coefficient`.
    Mul {
        /// The overall numeric factor (never exact zero).
        coefficient: &'a Number,
        /// The factors as (base, exponent) pairs, in canonical order.
        factors: &'a [Pair],
    },
    /// `constant + Σ termᵢ.coefficient · termᵢ.rest`.
    Add {
        /// The numeric constant term (possibly zero).
        constant: &'a Number,
        /// The terms as (rest, numeric coefficient) pairs, in canonical order.
        terms: &'a [Pair],
    },
}

impl Expr {
    pub(crate) fn intern(node: Node) -> Expr {
        Expr(arena::intern(node))
    }

    pub(crate) fn node(self) -> &'static Node {
        arena::node(self.0)
    }

    /// A borrowed view of this expression's node.
    pub fn view(self) -> View<'static> {
        match self.node() {
            Node::Number(number) => View::Number(number),
            Node::Symbol(symbol) => View::Symbol(symbol),
            Node::Applied(applied) => View::Applied {
                name: &applied.name,
                derivative_order: applied.derivative_order,
                argument: applied.argument,
            },
            Node::Function(kind, args) => View::Function { kind: *kind, args },
            Node::Pow(base, exponent) => View::Pow {
                base: *base,
                exponent: *exponent,
            },
            Node::Mul(seq) => View::Mul {
                coefficient: &seq.number,
                factors: &seq.pairs,
            },
            Node::Add(seq) => View::Add {
                constant: &seq.number,
                terms: &seq.pairs,
            },
        }
    }

    /// An exact or float number as an expression.
    pub fn number(number: Number) -> Expr {
        match number.as_i64() {
            Some(value) if value.unsigned_abs() <= SMALL_INTEGER_LIMIT as u64 => {
                Expr::integer(value)
            }
            _ => Expr::intern(Node::Number(number)),
        }
    }

    /// The exact integer `value`.
    ///
    /// Integers in `-SMALL_INTEGER_LIMIT..=SMALL_INTEGER_LIMIT` (exponents,
    /// coefficients, the constants of the canonical rules) are remembered
    /// after their first construction, so building them again neither hashes
    /// nor locks.
    pub fn integer(value: i64) -> Expr {
        static SMALL: [AtomicU32; 2 * SMALL_INTEGER_LIMIT as usize + 1] =
            [const { AtomicU32::new(u32::MAX) }; 2 * SMALL_INTEGER_LIMIT as usize + 1];
        let Some(slot) = value
            .checked_add(SMALL_INTEGER_LIMIT)
            .and_then(|offset| usize::try_from(offset).ok())
            .and_then(|offset| SMALL.get(offset))
        else {
            return Expr::intern(Node::Number(Number::integer(value)));
        };
        match slot.load(AtomicOrdering::Relaxed) {
            u32::MAX => {
                // Racing threads intern the same node, so they store the same index.
                let expr = Expr::intern(Node::Number(Number::integer(value)));
                slot.store(expr.0, AtomicOrdering::Relaxed);
                expr
            }
            index => Expr(index),
        }
    }

    /// The exact rational `value`.
    pub fn rational(value: Rational) -> Expr {
        Expr::number(Number::Exact(value))
    }

    /// The float `value`, or an error if it is NaN or infinite.
    pub fn float(value: f64) -> Result<Expr, crate::error::MathError> {
        crate::number::Float::new(value)
            .map(|float| Expr::number(Number::Float(float)))
            .ok_or(crate::error::MathError::NotANumber)
    }

    /// Exact zero.
    pub fn zero() -> Expr {
        Expr::integer(0)
    }

    /// Exact one.
    pub fn one() -> Expr {
        Expr::integer(1)
    }

    pub(crate) fn raw_symbol(name: &str, assumptions: Assumptions) -> Expr {
        Expr::intern(Node::Symbol(Box::new(Symbol {
            name: name.into(),
            assumptions,
            constant: None,
        })))
    }

    pub(crate) fn raw_constant(constant: Constant, assumptions: Assumptions) -> Expr {
        Expr::intern(Node::Symbol(Box::new(Symbol {
            name: constant.name().into(),
            assumptions,
            constant: Some(constant),
        })))
    }

    /// The constant this expression is, if it is one (π).
    pub fn as_constant(self) -> Option<Constant> {
        self.as_symbol().and_then(Symbol::constant)
    }

    pub(crate) fn raw_applied(name: &str, derivative_order: u32, argument: Expr) -> Expr {
        Expr::intern(Node::Applied(Applied {
            name: name.into(),
            derivative_order,
            argument,
        }))
    }

    /// The number, if this expression is one.
    pub fn as_number(self) -> Option<&'static Number> {
        match self.node() {
            Node::Number(number) => Some(number),
            _ => None,
        }
    }

    /// The symbol, if this expression is one.
    pub fn as_symbol(self) -> Option<&'static Symbol> {
        match self.node() {
            Node::Symbol(symbol) => Some(&**symbol),
            _ => None,
        }
    }

    /// True for a number node (exact or float).
    pub fn is_number(self) -> bool {
        matches!(self.node(), Node::Number(_))
    }

    /// True for the exact number zero.
    pub fn is_zero(self) -> bool {
        self.as_number().is_some_and(Number::is_exact_zero)
    }

    /// True for the exact number one.
    pub fn is_one(self) -> bool {
        self.as_number().is_some_and(Number::is_exact_one)
    }

    /// The exact rational value, if this is an exact number.
    pub fn as_rational(self) -> Option<&'static Rational> {
        self.as_number().and_then(Number::as_exact)
    }

    /// The exact integer value, if this is an exact integer fitting in `i64`.
    pub fn as_i64(self) -> Option<i64> {
        self.as_number().and_then(Number::as_i64)
    }

    /// The direct children of this node, in canonical order (pair parts
    /// rest-then-coefficient, numbers included as their own nodes).
    pub fn children(self) -> Vec<Expr> {
        match self.node() {
            Node::Number(_) | Node::Symbol(_) => Vec::new(),
            Node::Applied(applied) => vec![applied.argument],
            Node::Function(_, args) => args.to_vec(),
            Node::Pow(base, exponent) => vec![*base, *exponent],
            Node::Mul(seq) | Node::Add(seq) => seq
                .pairs
                .iter()
                .flat_map(|pair| [pair.rest, pair.coefficient])
                .collect(),
        }
    }
}

impl fmt::Debug for Expr {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(formatter, "{}", crate::print::print_input(*self))
    }
}

impl fmt::Display for Expr {
    /// Displays the plain Unicode form, e.g. `5·x₁ + 3·x₂`.
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(formatter, "{}", crate::print::print_plain(*self))
    }
}
