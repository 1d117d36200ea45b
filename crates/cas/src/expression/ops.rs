//! The user-facing ways to build expressions: operators on values, `pow`,
//! the elementary functions, `rat`, and their checked `try_*` forms.
//!
//! Invariant: everything here delegates to `canonical.rs`; nothing builds a
//! node directly. The operators and unchecked functions panic only where Rust's
//! own integer arithmetic would (an exact division by zero), or on a float
//! computation that yields NaN or overflows; each has a checked form
//! returning `Result`.

use std::ops::{Add, Div, Mul, Neg, Sub};

use symlab_poly::Rational;

use crate::canonical;
use crate::error::MathError;
use crate::expr::{Expr, FunctionKind};

fn unwrap_math(result: Result<Expr, MathError>, operation: &str) -> Expr {
    match result {
        Ok(value) => value,
        // Documented panic, like `1 / 0` on integers; see the `try_*` forms.
        Err(error) => panic!("{operation}: {error}"),
    }
}

impl Expr {
    /// `self ^ exponent`, e.g. `x.pow(2)`, `x.pow(rat(1, 2))`, `x.pow(y)`.
    ///
    /// Panics if an exact zero is raised to a negative power; see
    /// [`Expr::try_pow`].
    pub fn pow(self, exponent: impl Into<Expr>) -> Expr {
        unwrap_math(self.try_pow(exponent.into()), "pow")
    }

    /// `self ^ exponent`, or an error for `0` to a negative power.
    pub fn try_pow(self, exponent: Expr) -> Result<Expr, MathError> {
        canonical::pow(self, exponent)
    }

    /// `self + other`, checked.
    pub fn try_add(self, other: Expr) -> Result<Expr, MathError> {
        canonical::add(&[self, other])
    }

    /// `self - other`, checked.
    pub fn try_sub(self, other: Expr) -> Result<Expr, MathError> {
        canonical::sub(self, other)
    }

    /// `self · other`, checked.
    pub fn try_mul(self, other: Expr) -> Result<Expr, MathError> {
        canonical::mul(&[self, other])
    }

    /// `self / other`, or an error if `other` is an exact zero.
    pub fn try_div(self, other: Expr) -> Result<Expr, MathError> {
        canonical::div(self, other)
    }

    /// The square root `self^(1/2)`.
    pub fn sqrt(self) -> Expr {
        sqrt(self)
    }

    /// True if a function of `kind` occurs in `self`. Each shared part is visited once, so
    /// the walk is linear in the number of distinct nodes.
    pub(crate) fn contains_function_kind(self, kind: FunctionKind) -> bool {
        let mut visited = std::collections::HashSet::new();
        let mut stack = vec![self];
        while let Some(current) = stack.pop() {
            if !visited.insert(current) {
                continue;
            }
            if let crate::expr::View::Function { kind: found, .. } = current.view()
                && found == kind
            {
                return true;
            }
            stack.extend(current.children());
        }
        false
    }
}

/// The sum of all `terms` (zero for none), checked.
pub fn try_sum(terms: &[Expr]) -> Result<Expr, MathError> {
    canonical::add(terms)
}

/// The product of all `factors` (one for none), checked.
pub fn try_product(factors: &[Expr]) -> Result<Expr, MathError> {
    canonical::mul(factors)
}

/// The exact rational `numer / denom`, e.g. `rat(1, 2)`.
///
/// Panics if `denom` is zero, like integer division; see [`try_rat`].
pub fn rat(numer: i64, denom: i64) -> Expr {
    match try_rat(numer, denom) {
        Ok(value) => value,
        Err(error) => panic!("rat({numer}, {denom}): {error}"),
    }
}

/// The exact rational `numer / denom`, or an error if `denom` is zero.
pub fn try_rat(numer: i64, denom: i64) -> Result<Expr, MathError> {
    Rational::new(numer, denom)
        .map(Expr::rational)
        .ok_or(MathError::DivisionByZero)
}

/// The known function `kind` applied to `args`, or `None` if the number of
/// arguments is not `kind.arity()`.
pub fn try_function(kind: FunctionKind, args: &[Expr]) -> Option<Result<Expr, MathError>> {
    (args.len() == kind.arity()).then(|| canonical::function(kind, args))
}

macro_rules! unary_functions {
    ($($(#[$doc:meta])* $name:ident => $kind:ident;)*) => {
        $(
            $(#[$doc])*
            pub fn $name(argument: impl Into<Expr>) -> Expr {
                let argument = argument.into();
                unwrap_math(canonical::function(FunctionKind::$kind, &[argument]), stringify!($name))
            }
        )*
    };
}

unary_functions! {
    /// The sine, with `sin(-x) = -sin(x)` and `sin(0) = 0` applied on construction.
    sin => Sin;
    /// The cosine, with `cos(-x) = cos(x)` and `cos(0) = 1` applied on construction.
    cos => Cos;
    /// The tangent.
    tan => Tan;
    /// The arctangent, with `atan(-x) = -atan(x)`, `atan(0) = 0` and
    /// `atan(1) = π/4` applied on construction.
    atan => Atan;
    /// The exponential function `e^x`.
    exp => Exp;
    /// The natural logarithm.
    log => Log;
    /// The absolute value; `|x| = x` when `x ≥ 0` is known from assumptions.
    abs => Abs;
    /// The sign function (−1, 0 or 1).
    sign => Sign;
    /// The Heaviside step, with `heaviside(0) = 1/2`.
    heaviside => Heaviside;
    /// The Dirac delta.
    dirac => Dirac;
    /// The hyperbolic sine, with `sinh(-x) = -sinh(x)` and `sinh(0) = 0` applied on
    /// construction; `rewrite(…, RewriteTarget::Exp)` writes it as `(eˣ − e⁻ˣ)/2`.
    sinh => Sinh;
    /// The hyperbolic cosine, with `cosh(-x) = cosh(x)` and `cosh(0) = 1` applied on
    /// construction; `rewrite(…, RewriteTarget::Exp)` writes it as `(eˣ + e⁻ˣ)/2`.
    cosh => Cosh;
}

/// The two-argument arctangent of `y / x` (angle of the point `(x, y)`).
pub fn atan2(y: impl Into<Expr>, x: impl Into<Expr>) -> Expr {
    unwrap_math(
        canonical::function(FunctionKind::Atan2, &[y.into(), x.into()]),
        "atan2",
    )
}

/// The square root `x^(1/2)`: `sqrt(8) = 2√2`, `sqrt(ω⁴) = ω²` for real ω.
pub fn sqrt(argument: impl Into<Expr>) -> Expr {
    let half = Expr::rational(Rational::new(1, 2).unwrap_or_default());
    argument.into().pow(half)
}

impl From<i32> for Expr {
    fn from(value: i32) -> Expr {
        Expr::integer(i64::from(value))
    }
}

impl From<i64> for Expr {
    fn from(value: i64) -> Expr {
        Expr::integer(value)
    }
}

impl From<u32> for Expr {
    fn from(value: u32) -> Expr {
        Expr::integer(i64::from(value))
    }
}

impl From<Rational> for Expr {
    fn from(value: Rational) -> Expr {
        Expr::rational(value)
    }
}

impl From<&Rational> for Expr {
    fn from(value: &Rational) -> Expr {
        Expr::rational(value.clone())
    }
}

impl From<f64> for Expr {
    /// A float expression. Panics on NaN and infinities, which an expression
    /// cannot hold; use [`Expr::float`] to check.
    fn from(value: f64) -> Expr {
        match Expr::float(value) {
            Ok(value) => value,
            Err(error) => panic!("Expr::from({value}): {error}"),
        }
    }
}

impl Neg for Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        unwrap_math(canonical::neg(self), "negation")
    }
}

// Only `i32` among the integer types gets operators: with more than one, an
// integer literal such as the `2` in `(2 * x).pow(2)` would have no single
// type and the method call would not compile. Other integers convert with
// `Expr::from`.
macro_rules! binary_operator {
    ($trait_name:ident, $method:ident, $build:expr, $label:literal) => {
        impl $trait_name<Expr> for Expr {
            type Output = Expr;
            fn $method(self, other: Expr) -> Expr {
                unwrap_math($build(self, other), $label)
            }
        }
        binary_operator!(@scalar $trait_name, $method, $build, $label, i32);
        binary_operator!(@scalar $trait_name, $method, $build, $label, f64);
        binary_operator!(@scalar $trait_name, $method, $build, $label, Rational);
    };
    (@scalar $trait_name:ident, $method:ident, $build:expr, $label:literal, $scalar:ty) => {
        impl $trait_name<$scalar> for Expr {
            type Output = Expr;
            fn $method(self, other: $scalar) -> Expr {
                unwrap_math($build(self, Expr::from(other)), $label)
            }
        }
        impl $trait_name<Expr> for $scalar {
            type Output = Expr;
            fn $method(self, other: Expr) -> Expr {
                unwrap_math($build(Expr::from(self), other), $label)
            }
        }
    };
}

binary_operator!(
    Add,
    add,
    |a: Expr, b: Expr| canonical::add(&[a, b]),
    "addition"
);
binary_operator!(Sub, sub, canonical::sub, "subtraction");
binary_operator!(
    Mul,
    mul,
    |a: Expr, b: Expr| canonical::mul(&[a, b]),
    "multiplication"
);
binary_operator!(Div, div, canonical::div, "division");

impl std::iter::Sum for Expr {
    fn sum<I: Iterator<Item = Expr>>(iter: I) -> Expr {
        let terms: Vec<Expr> = iter.collect();
        unwrap_math(canonical::add(&terms), "sum")
    }
}

impl std::iter::Product for Expr {
    fn product<I: Iterator<Item = Expr>>(iter: I) -> Expr {
        let factors: Vec<Expr> = iter.collect();
        unwrap_math(canonical::mul(&factors), "product")
    }
}
