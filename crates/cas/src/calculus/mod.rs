//! Calculus. This module: differentiation, `diff` with respect to a symbol or an
//! undefined-function value, `dt` (total time derivative) and generalized coordinates; its
//! folder also holds integrals (`integrate.rs`), limits (`limit.rs`), series (`series.rs`) and
//! vector calculus (`vector_calculus.rs`).
//!
//! Invariant: the derivative is computed by the sum, product, power and chain
//! rules on the canonical form, so `diff` never changes the value it
//! differentiates; an undefined function value `y⁽ᵏ⁾(u)` differentiates to
//! `y⁽ᵏ⁺¹⁾(u) · u'` (chain rule), which is how `dt` reaches through
//! coordinates `q = q(t)`. Differentiating with respect to a value such as `q̇`
//! treats it as an independent variable, as Lagrange's equations require for
//! `∂L/∂q̇`.

pub(crate) mod integrate;
pub(crate) mod limit;
pub(crate) mod series;
pub(crate) mod vector_calculus;

use std::collections::HashMap;

use thiserror::Error;

use crate::assume::sym;
use crate::canonical;
use crate::error::MathError;
use crate::expr::{Expr, FunctionKind, Node};

/// Why a derivative could not be formed.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum CalculusError {
    /// The variable is not a symbol or an undefined-function value.
    #[error(
        "cannot differentiate with respect to `{expression}`: it is not a symbol or a function value such as q(t) or q̇(t)"
    )]
    NotAVariable {
        /// The offending variable, in input form.
        expression: String,
    },
    /// The function has no derivative expressible in the engine.
    #[error("the derivative of `{function}` is not supported")]
    NoDerivative {
        /// The function's name.
        function: &'static str,
    },
    /// Arithmetic failed while building the derivative.
    #[error(transparent)]
    Math(#[from] MathError),
}

/// The global time symbol `t` (a plain symbol without assumptions, the same
/// as `sym("t")`); coordinates are functions of it.
pub fn time() -> Expr {
    sym("t")
}

/// A generalized coordinate: the undefined function `name` of time, `q(t)`.
///
/// ```
/// use symlab_cas::{coord, diff, dt, sin};
/// let q = coord("phi_1");
/// assert_eq!(dt(sin(q)).unwrap(), sin(q).diff(symlab_cas::time()).unwrap());
/// assert_eq!(diff(q.dot().pow(2), q.dot()).unwrap(), 2 * q.dot());
/// ```
pub fn coord(name: &str) -> Expr {
    canonical::applied(name, 0, time())
}

/// The undefined function `name` applied to `argument`, e.g. `func("y", t)`
/// for y(t) or `func("y", 0)` for y(0).
pub fn func(name: &str, argument: impl Into<Expr>) -> Expr {
    canonical::applied(name, 0, argument.into())
}

/// The `derivative_order`-th derivative of the undefined function `name` at
/// `argument`: `func_derivative("y", 1, 0)` is ẏ(0), the value an initial
/// condition names.
pub fn func_derivative(name: &str, derivative_order: u32, argument: impl Into<Expr>) -> Expr {
    canonical::applied(name, derivative_order, argument.into())
}

/// The derivative of `value` with respect to `variable`.
pub fn diff(value: Expr, variable: Expr) -> Result<Expr, CalculusError> {
    match variable.node() {
        Node::Symbol(_) | Node::Applied(_) => {}
        _ => {
            return Err(CalculusError::NotAVariable {
                expression: crate::print::print_input(variable),
            });
        }
    }
    Differentiator {
        variable,
        memo: HashMap::new(),
    }
    .derivative(value)
}

/// The `order`-th derivative of `value` with respect to `variable`.
pub fn diff_n(value: Expr, variable: Expr, order: u32) -> Result<Expr, CalculusError> {
    let mut result = value;
    for _ in 0..order {
        result = diff(result, variable)?;
    }
    Ok(result)
}

/// The total time derivative `d/dt`, with the chain rule through coordinates.
pub fn dt(value: Expr) -> Result<Expr, CalculusError> {
    diff(value, time())
}

impl Expr {
    /// `diff(self, variable)`.
    pub fn diff(self, variable: Expr) -> Result<Expr, CalculusError> {
        diff(self, variable)
    }

    /// The time derivative: `q.dot()` is q̇. For a coordinate this is a single
    /// node; for other expressions it is [`dt`].
    ///
    /// Panics only where [`dt`] fails (a Dirac delta, which has no
    /// derivative here, or float overflow); use `dt` to get a `Result`.
    pub fn dot(self) -> Expr {
        match dt(self) {
            Ok(value) => value,
            Err(error) => panic!("dot: {error}"),
        }
    }

    /// The second time derivative: `q.ddot()` is q̈.
    pub fn ddot(self) -> Expr {
        self.dot().dot()
    }
}

struct Differentiator {
    variable: Expr,
    memo: HashMap<Expr, Expr>,
}

impl Differentiator {
    fn derivative(&mut self, value: Expr) -> Result<Expr, CalculusError> {
        crate::stack::deep(|| self.derivative_level(value))
    }

    /// One level of [`Differentiator::derivative`].
    fn derivative_level(&mut self, value: Expr) -> Result<Expr, CalculusError> {
        if value == self.variable {
            return Ok(Expr::one());
        }
        if let Some(&known) = self.memo.get(&value) {
            return Ok(known);
        }
        let result = self.compute(value)?;
        self.memo.insert(value, result);
        Ok(result)
    }

    fn compute(&mut self, value: Expr) -> Result<Expr, CalculusError> {
        Ok(match value.node() {
            Node::Number(_) | Node::Symbol(_) => Expr::zero(),
            Node::Applied(applied) => {
                let inner = self.derivative(applied.argument)?;
                if inner.is_zero() {
                    Expr::zero()
                } else {
                    let next = canonical::applied(
                        &applied.name,
                        applied.derivative_order + 1,
                        applied.argument,
                    );
                    canonical::mul(&[next, inner])?
                }
            }
            Node::Add(seq) => {
                let mut terms = Vec::with_capacity(seq.pairs.len());
                for pair in seq.pairs.iter() {
                    let rest = self.derivative(pair.rest)?;
                    terms.push(canonical::mul(&[pair.coefficient, rest])?);
                }
                canonical::add(&terms)?
            }
            Node::Mul(seq) => {
                // Product rule: Σᵢ (Πⱼ≠ᵢ fⱼ) · fᵢ'.
                let factors: Vec<Expr> = seq
                    .pairs
                    .iter()
                    .map(|pair| canonical::pow(pair.rest, pair.coefficient))
                    .collect::<Result<_, _>>()?;
                let mut terms = Vec::with_capacity(factors.len());
                for (index, pair) in seq.pairs.iter().enumerate() {
                    let factor_derivative = self.power_derivative(pair.rest, pair.coefficient)?;
                    if factor_derivative.is_zero() {
                        continue;
                    }
                    let mut product = Vec::with_capacity(factors.len() + 1);
                    product.push(Expr::number(seq.number.clone()));
                    product.extend(
                        factors
                            .iter()
                            .enumerate()
                            .filter(|(other, _)| *other != index)
                            .map(|(_, factor)| *factor),
                    );
                    product.push(factor_derivative);
                    terms.push(canonical::mul(&product)?);
                }
                canonical::add(&terms)?
            }
            Node::Pow(base, exponent) => self.power_derivative(*base, *exponent)?,
            Node::Function(kind, args) => self.function_derivative(*kind, args)?,
        })
    }

    /// d(b^e) = b^e · (e' · log b + e · b'/b), which for constant e is
    /// e · b^(e−1) · b'.
    fn power_derivative(&mut self, base: Expr, exponent: Expr) -> Result<Expr, CalculusError> {
        let base_derivative = self.derivative(base)?;
        let exponent_derivative = self.derivative(exponent)?;
        let mut terms = Vec::with_capacity(2);
        if !base_derivative.is_zero() {
            let lowered = canonical::pow(base, canonical::add(&[exponent, Expr::integer(-1)])?)?;
            terms.push(canonical::mul(&[exponent, lowered, base_derivative])?);
        }
        if !exponent_derivative.is_zero() {
            let power = canonical::pow(base, exponent)?;
            let logarithm = canonical::function(FunctionKind::Log, &[base])?;
            terms.push(canonical::mul(&[power, logarithm, exponent_derivative])?);
        }
        Ok(canonical::add(&terms)?)
    }

    fn function_derivative(
        &mut self,
        kind: FunctionKind,
        args: &[Expr],
    ) -> Result<Expr, CalculusError> {
        use FunctionKind as F;
        let argument = args[0];
        if kind == F::Atan2 {
            // d atan2(y, x) = (x·y' − y·x') / (x² + y²).
            let (y, x) = (args[0], args[1]);
            let (dy, dx) = (self.derivative(y)?, self.derivative(x)?);
            let numerator = canonical::sub(canonical::mul(&[x, dy])?, canonical::mul(&[y, dx])?)?;
            let denominator = canonical::add(&[
                canonical::pow(x, Expr::integer(2))?,
                canonical::pow(y, Expr::integer(2))?,
            ])?;
            return Ok(canonical::div(numerator, denominator)?);
        }
        let inner = self.derivative(argument)?;
        if inner.is_zero() {
            return Ok(Expr::zero());
        }
        let outer = match kind {
            F::Sin => canonical::function(F::Cos, &[argument])?,
            F::Cos => canonical::neg(canonical::function(F::Sin, &[argument])?)?,
            F::Tan => canonical::add(&[
                Expr::one(),
                canonical::pow(canonical::function(F::Tan, &[argument])?, Expr::integer(2))?,
            ])?,
            F::Exp => canonical::function(F::Exp, &[argument])?,
            F::Sinh => canonical::function(F::Cosh, &[argument])?,
            F::Cosh => canonical::function(F::Sinh, &[argument])?,
            F::Log => canonical::pow(argument, Expr::integer(-1))?,
            // d atan(u) = u' / (1 + u²).
            F::Atan => canonical::pow(
                canonical::add(&[Expr::one(), canonical::pow(argument, Expr::integer(2))?])?,
                Expr::integer(-1),
            )?,
            F::Abs => canonical::function(F::Sign, &[argument])?,
            F::Sign => canonical::mul(&[
                Expr::integer(2),
                canonical::function(F::Dirac, &[argument])?,
            ])?,
            F::Heaviside => canonical::function(F::Dirac, &[argument])?,
            F::Dirac | F::Atan2 => {
                return Err(CalculusError::NoDerivative {
                    function: kind.name(),
                });
            }
        };
        Ok(canonical::mul(&[outer, inner])?)
    }
}
