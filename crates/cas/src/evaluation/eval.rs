//! Numeric evaluation of expressions to `f64`.
//!
//! Invariant: evaluation reads the expression and the value map only; a
//! missing value or a non-finite intermediate result is reported as an
//! [`EvalError`] naming the culprit, never as NaN.

use std::collections::HashMap;

use crate::error::EvalError;
use crate::expr::{Expr, FunctionKind, Node};

impl Expr {
    /// The value of `self` with the symbols (and coordinate values such as
    /// `q`, `q.dot()`) given by `values`.
    ///
    /// ```
    /// use std::collections::HashMap;
    /// use symlab_cas::sym;
    /// let [x, y] = [sym("x"), sym("y")];
    /// let values = HashMap::from([(x, 2.0)]);
    /// assert_eq!((x.pow(2) + 1).eval_f64(&values), Ok(5.0));
    /// assert_eq!((x + y).eval_f64(&values).unwrap_err().to_string(), "no value given for the symbol `y`");
    /// ```
    pub fn eval_f64(self, values: &HashMap<Expr, f64>) -> Result<f64, EvalError> {
        let mut memo = HashMap::new();
        evaluate(self, values, &mut memo)
    }
}

fn finite(value: f64, expression: Expr) -> Result<f64, EvalError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(EvalError::NotFinite {
            expression: crate::print::print_input(expression),
        })
    }
}

fn evaluate(
    value: Expr,
    values: &HashMap<Expr, f64>,
    memo: &mut HashMap<Expr, f64>,
) -> Result<f64, EvalError> {
    crate::stack::deep(|| evaluate_level(value, values, memo))
}

/// One level of [`evaluate`].
fn evaluate_level(
    value: Expr,
    values: &HashMap<Expr, f64>,
    memo: &mut HashMap<Expr, f64>,
) -> Result<f64, EvalError> {
    if let Some(&given) = values.get(&value) {
        return Ok(given);
    }
    if let Some(&known) = memo.get(&value) {
        return Ok(known);
    }
    let result = match value.node() {
        Node::Number(number) => number.to_f64(),
        Node::Symbol(symbol) => match symbol.constant() {
            // A constant (π) has its value; it needs no entry in the map.
            Some(constant) => constant.value(),
            None => {
                return Err(EvalError::MissingSymbol {
                    name: symbol.name().to_string(),
                });
            }
        },
        Node::Applied(applied) => {
            return Err(EvalError::UndefinedFunction {
                name: applied.name.to_string(),
            });
        }
        Node::Add(seq) => {
            let mut total = seq.number.to_f64();
            for pair in seq.pairs.iter() {
                total +=
                    evaluate(pair.coefficient, values, memo)? * evaluate(pair.rest, values, memo)?;
            }
            total
        }
        Node::Mul(seq) => {
            let mut total = seq.number.to_f64();
            for pair in seq.pairs.iter() {
                total *= power(pair.rest, pair.coefficient, values, memo)?;
            }
            total
        }
        Node::Pow(base, exponent) => power(*base, *exponent, values, memo)?,
        Node::Function(kind, args) => {
            let x = evaluate(args[0], values, memo)?;
            match kind {
                FunctionKind::Sin => x.sin(),
                FunctionKind::Cos => x.cos(),
                FunctionKind::Tan => x.tan(),
                FunctionKind::Exp => x.exp(),
                FunctionKind::Log if x > 0.0 => x.ln(),
                FunctionKind::Log => f64::NAN,
                FunctionKind::Abs => x.abs(),
                FunctionKind::Sign if x == 0.0 => 0.0,
                FunctionKind::Sign => x.signum(),
                FunctionKind::Atan => x.atan(),
                FunctionKind::Sinh => x.sinh(),
                FunctionKind::Cosh => x.cosh(),
                FunctionKind::Atan2 => x.atan2(evaluate(args[1], values, memo)?),
                FunctionKind::Heaviside if x == 0.0 => 0.5,
                FunctionKind::Heaviside => f64::from(u8::from(x > 0.0)),
                FunctionKind::Dirac if x == 0.0 => f64::INFINITY,
                FunctionKind::Dirac => 0.0,
            }
        }
    };
    let result = finite(result, value)?;
    memo.insert(value, result);
    Ok(result)
}

fn power(
    base: Expr,
    exponent: Expr,
    values: &HashMap<Expr, f64>,
    memo: &mut HashMap<Expr, f64>,
) -> Result<f64, EvalError> {
    let base_value = evaluate(base, values, memo)?;
    let result = match exponent
        .as_i64()
        .and_then(|power| i32::try_from(power).ok())
    {
        Some(power) => base_value.powi(power),
        None => base_value.powf(evaluate(exponent, values, memo)?),
    };
    finite(result, base)
}
