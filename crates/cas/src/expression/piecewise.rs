//! `piecewise` (MATLAB's `piecewise(cond1, val1, …, otherwise)`): a value chosen by the first
//! condition that holds, each condition a comparison of two expressions.
//!
//! A [`Piecewise`] is a value of its own, not an `Expr` node: it differentiates, substitutes,
//! evaluates and prints (a cases layout in LaTeX and Typst) branch by branch, and for a signal
//! in one variable whose conditions are thresholds (x < c, x ≥ c, …) it becomes an `Expr`
//! through heaviside ([`Piecewise::to_heaviside`]), which is how `laplace` and `fourier` see it.
//!
//! **Invariant:** the branches keep their order and the first condition that holds decides;
//! `subs` drops a branch only when the assumptions decide its condition (false: the branch
//! never applies; true: it applies and every later branch is dead), so the value is the same
//! at every point.

use std::collections::HashMap;

use thiserror::Error;

use crate::calculus::{CalculusError, diff};
use crate::error::{EvalError, MathError};
use crate::expr::Expr;
use crate::laplace::LaplaceError;
use crate::ops::heaviside;
use crate::sign::{SignOutcome, sign_of};

/// How the two sides of a [`Condition`] compare.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Relation {
    /// left < right.
    Less,
    /// left ≤ right.
    LessOrEqual,
    /// left > right.
    Greater,
    /// left ≥ right.
    GreaterOrEqual,
}

impl Relation {
    fn symbols(self) -> [&'static str; 4] {
        // LaTeX, Typst, plain, input.
        match self {
            Relation::Less => ["<", "<", "<", "<"],
            Relation::LessOrEqual => ["\\le", "<=", "≤", "<="],
            Relation::Greater => [">", ">", ">", ">"],
            Relation::GreaterOrEqual => ["\\ge", ">=", "≥", ">="],
        }
    }

    /// True if the relation holds for a difference left − right of the given sign; `None` if
    /// the sign does not decide it.
    fn holds_for(self, sign: SignOutcome) -> Option<bool> {
        use SignOutcome::*;
        match (self, sign) {
            (Relation::Less, Negative) | (Relation::LessOrEqual, Negative | Zero | Nonpositive) => {
                Some(true)
            }
            (Relation::Less, Positive | Zero | Nonnegative) | (Relation::LessOrEqual, Positive) => {
                Some(false)
            }
            (Relation::Greater, Positive)
            | (Relation::GreaterOrEqual, Positive | Zero | Nonnegative) => Some(true),
            (Relation::Greater, Negative | Zero | Nonpositive)
            | (Relation::GreaterOrEqual, Negative) => Some(false),
            _ => None,
        }
    }
}

/// A comparison `left relation right`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Condition {
    /// The left side.
    pub left: Expr,
    /// How the sides compare.
    pub relation: Relation,
    /// The right side.
    pub right: Expr,
}

/// `left < right`.
pub fn lt(left: impl Into<Expr>, right: impl Into<Expr>) -> Condition {
    condition(left.into(), Relation::Less, right.into())
}

/// `left ≤ right`.
pub fn le(left: impl Into<Expr>, right: impl Into<Expr>) -> Condition {
    condition(left.into(), Relation::LessOrEqual, right.into())
}

/// `left > right`.
pub fn gt(left: impl Into<Expr>, right: impl Into<Expr>) -> Condition {
    condition(left.into(), Relation::Greater, right.into())
}

/// `left ≥ right`.
pub fn ge(left: impl Into<Expr>, right: impl Into<Expr>) -> Condition {
    condition(left.into(), Relation::GreaterOrEqual, right.into())
}

fn condition(left: Expr, relation: Relation, right: Expr) -> Condition {
    Condition {
        left,
        relation,
        right,
    }
}

impl Condition {
    /// Whether the assumptions decide the condition.
    pub fn decided(&self) -> Option<bool> {
        self.relation.holds_for(sign_of(self.left - self.right))
    }

    fn print(&self, printer: fn(Expr) -> String, column: usize) -> String {
        format!(
            "{} {} {}",
            printer(self.left),
            self.relation.symbols()[column],
            printer(self.right)
        )
    }

    fn subs(&self, from: Expr, to: Expr) -> Result<Condition, MathError> {
        Ok(condition(
            self.left.subs(from, to)?,
            self.relation,
            self.right.subs(from, to)?,
        ))
    }
}

/// A piecewise value: the value of the first branch whose condition holds, else `otherwise`.
///
/// ```
/// use symlab_cas::{lt, piecewise, sym, Expr};
/// let t = sym("t");
/// let ramp = piecewise(&[(lt(t, 0), Expr::from(0)), (lt(t, 1), t)], 1);
/// assert_eq!(ramp.to_plain(), "piecewise(t < 0, 0, t < 1, t, 1)");
/// assert_eq!(ramp.subs(t, Expr::from(1) / 2).unwrap().value(), Some(Expr::from(1) / 2));
/// ```
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct Piecewise {
    /// The conditions and their values, tried in order.
    pub branches: Vec<(Condition, Expr)>,
    /// The value where no condition holds (MATLAB's last argument; its default NaN has no
    /// counterpart here).
    pub otherwise: Expr,
}

/// Why a piecewise operation failed.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PiecewiseError {
    /// A condition is not a threshold on the variable.
    #[error(
        "piecewise: the condition `{condition}` is not a threshold on {variable} (k·{variable} + m compared with 0, the sign of k known)"
    )]
    NotAThreshold {
        /// The condition, in input form.
        condition: String,
        /// The variable.
        variable: String,
    },
    /// Two thresholds whose order the assumptions do not decide.
    #[error("piecewise: the order of the thresholds {first} and {second} is not known")]
    UnknownOrder {
        /// One threshold.
        first: String,
        /// The other.
        second: String,
    },
    /// An expression operation failed.
    #[error("piecewise: {0}")]
    Math(#[from] MathError),
    /// Differentiation failed.
    #[error("piecewise: {0}")]
    Calculus(#[from] CalculusError),
    /// Evaluation failed.
    #[error("piecewise: {0}")]
    Eval(#[from] EvalError),
    /// The Laplace transform failed.
    #[error("piecewise: {0}")]
    Laplace(#[from] LaplaceError),
}

/// MATLAB's `piecewise(cond1, val1, …, otherwise)`.
pub fn piecewise(branches: &[(Condition, Expr)], otherwise: impl Into<Expr>) -> Piecewise {
    Piecewise {
        branches: branches.to_vec(),
        otherwise: otherwise.into(),
    }
}

/// An interval (lower, upper) of the variable; `None` is infinite.
type Interval = (Option<Expr>, Option<Expr>);

impl Piecewise {
    /// The value if no condition is left (every one was decided), else `None`.
    pub fn value(&self) -> Option<Expr> {
        self.branches.is_empty().then_some(self.otherwise)
    }

    /// The derivative with respect to `x`, branch by branch (MATLAB's meaning: it holds
    /// inside each branch's region, not at the thresholds, where a jump has no derivative).
    pub fn diff(&self, x: Expr) -> Result<Piecewise, PiecewiseError> {
        let mut branches = Vec::with_capacity(self.branches.len());
        for (condition, value) in &self.branches {
            branches.push((*condition, diff(*value, x)?));
        }
        Ok(Piecewise {
            branches,
            otherwise: diff(self.otherwise, x)?,
        })
    }

    /// `from` replaced by `to` in every condition and value; conditions that the assumptions
    /// then decide are resolved (see the module's invariant).
    pub fn subs(&self, from: Expr, to: impl Into<Expr>) -> Result<Piecewise, PiecewiseError> {
        let to = to.into();
        let mut branches = Vec::new();
        for (condition, value) in &self.branches {
            let condition = condition.subs(from, to)?;
            let value = value.subs(from, to)?;
            match condition.decided() {
                Some(false) => continue,
                Some(true) => {
                    return Ok(Piecewise {
                        branches,
                        otherwise: value,
                    });
                }
                None => branches.push((condition, value)),
            }
        }
        Ok(Piecewise {
            branches,
            otherwise: self.otherwise.subs(from, to)?,
        })
    }

    /// The value at the given numbers (as [`Expr::eval_f64`]).
    pub fn eval_f64(&self, values: &HashMap<Expr, f64>) -> Result<f64, PiecewiseError> {
        for (condition, value) in &self.branches {
            let difference = (condition.left - condition.right).eval_f64(values)?;
            let holds = match condition.relation {
                Relation::Less => difference < 0.0,
                Relation::LessOrEqual => difference <= 0.0,
                Relation::Greater => difference > 0.0,
                Relation::GreaterOrEqual => difference >= 0.0,
            };
            if holds {
                return Ok(value.eval_f64(values)?);
            }
        }
        Ok(self.otherwise.eval_f64(values)?)
    }

    /// The same function of `x` as a sum of values times heaviside steps, equal to `self`
    /// everywhere except at the thresholds (where a step is 1/2): a branch on (a, b) is
    /// value·(heaviside(x − a) − heaviside(x − b)), on (−∞, b) value·heaviside(b − x).
    pub fn to_heaviside(&self, x: Expr) -> Result<Expr, PiecewiseError> {
        let mut sum = Expr::zero();
        for (value, (lower, upper)) in self.regions(x)? {
            let indicator = match (lower, upper) {
                (None, None) => Expr::one(),
                (Some(lower), None) => heaviside(x - lower),
                (None, Some(upper)) => heaviside(upper - x),
                (Some(lower), Some(upper)) => heaviside(x - lower) - heaviside(x - upper),
            };
            sum = sum + value * indicator;
        }
        Ok(sum)
    }

    /// The Laplace transform of the signal for t ≥ 0 (the unilateral transform ignores t < 0,
    /// as MATLAB's does): each branch's region is cut to t > 0 and written with steps
    /// heaviside(t − c), c ≥ 0; the transform is `laplace`'s, checked as it checks.
    pub fn laplace(&self, t: Expr, s: Expr) -> Result<Expr, PiecewiseError> {
        let mut sum = Expr::zero();
        for (value, (lower, upper)) in self.regions(t)? {
            let start = match lower {
                Some(lower) if is_before(Expr::zero(), lower)? => lower,
                _ => Expr::zero(),
            };
            // A step at 0 is 1 for the unilateral transform (its check compares on t > 0).
            let step_at_start = if start.is_zero() {
                Expr::one()
            } else {
                heaviside(t - start)
            };
            let indicator = match upper {
                Some(upper) if !is_before(start, upper)? => continue,
                Some(upper) => step_at_start - heaviside(t - upper),
                None => step_at_start,
            };
            sum = sum + value * indicator;
        }
        let image = crate::laplace::laplace(sum, t, s)?;
        Ok(crate::simplify::simplify(image).unwrap_or(image))
    }

    /// Each branch's value with its region of `x`, `otherwise` last; empty regions left out.
    fn regions(&self, x: Expr) -> Result<Vec<(Expr, Interval)>, PiecewiseError> {
        let mut remaining: Interval = (None, None);
        let mut regions = Vec::new();
        for (condition, value) in &self.branches {
            let (above, threshold) = threshold(condition, x)?;
            let (inside, outside) = if above {
                (
                    intersect(remaining, (Some(threshold), None))?,
                    intersect(remaining, (None, Some(threshold)))?,
                )
            } else {
                (
                    intersect(remaining, (None, Some(threshold)))?,
                    intersect(remaining, (Some(threshold), None))?,
                )
            };
            if let Some(inside) = inside {
                regions.push((*value, inside));
            }
            match outside {
                Some(outside) => remaining = outside,
                None => return Ok(regions),
            }
        }
        regions.push((self.otherwise, remaining));
        Ok(regions)
    }

    fn print(&self, printer: fn(Expr) -> String, column: usize) -> String {
        match column {
            0 => {
                let mut rows: Vec<String> = self
                    .branches
                    .iter()
                    .map(|(condition, value)| {
                        format!(
                            "{} & \\text{{if }} {}",
                            printer(*value),
                            condition.print(printer, column)
                        )
                    })
                    .collect();
                rows.push(format!("{} & \\text{{otherwise}}", printer(self.otherwise)));
                format!("\\begin{{cases}} {} \\end{{cases}}", rows.join(" \\\\ "))
            }
            1 => {
                let mut rows: Vec<String> = self
                    .branches
                    .iter()
                    .map(|(condition, value)| {
                        format!(
                            "{} & \"if \" {}",
                            printer(*value),
                            condition.print(printer, column)
                        )
                    })
                    .collect();
                rows.push(format!("{} & \"otherwise\"", printer(self.otherwise)));
                format!("cases({})", rows.join(", "))
            }
            _ => {
                let mut arguments: Vec<String> = Vec::new();
                for (condition, value) in &self.branches {
                    arguments.push(condition.print(printer, column));
                    arguments.push(printer(*value));
                }
                arguments.push(printer(self.otherwise));
                format!("piecewise({})", arguments.join(", "))
            }
        }
    }

    /// LaTeX: a `cases` environment, "otherwise" last.
    pub fn to_latex(&self) -> String {
        self.print(crate::print::print_latex, 0)
    }

    /// LaTeX for a display of its own (the same cases layout).
    pub fn to_latex_display(&self) -> String {
        self.to_latex()
    }

    /// Typst math: `cases(…)`.
    pub fn to_typst(&self) -> String {
        self.print(crate::print::print_typst, 1)
    }

    /// Typst math for a display of its own.
    pub fn to_typst_display(&self) -> String {
        self.to_typst()
    }

    /// Plain Unicode in MATLAB's form, `piecewise(t < 0, 0, t < 1, t, 1)`.
    pub fn to_plain(&self) -> String {
        self.print(crate::print::print_plain, 2)
    }

    /// The input form, MATLAB's call with `<=` and `>=`.
    pub fn to_input(&self) -> String {
        self.print(crate::print::print_input, 3)
    }
}

/// The condition as `x > c` (true) or `x < c` (false), with c free of x.
fn threshold(condition: &Condition, x: Expr) -> Result<(bool, Expr), PiecewiseError> {
    let not_a_threshold = || PiecewiseError::NotAThreshold {
        condition: condition.print(crate::print::print_input, 3),
        variable: x.to_input(),
    };
    let difference = (condition.left - condition.right).expand()?;
    if difference.degree(x)? != Some(1) {
        return Err(not_a_threshold());
    }
    let slope = difference.coeff(x, 1)?;
    let offset = difference.coeff(x, 0)?;
    if slope.has(x) || offset.has(x) {
        return Err(not_a_threshold());
    }
    let root = (-offset / slope).expand()?;
    // left − right = k(x − c): "< 0" is x < c for k > 0 and x > c for k < 0.
    let positive_slope = match sign_of(slope) {
        SignOutcome::Positive => true,
        SignOutcome::Negative => false,
        _ => return Err(not_a_threshold()),
    };
    let greater = matches!(
        condition.relation,
        Relation::Greater | Relation::GreaterOrEqual
    );
    Ok((greater == positive_slope, root))
}

/// True if a < b, false if a ≥ b; an order the assumptions leave open is an error.
fn is_before(a: Expr, b: Expr) -> Result<bool, PiecewiseError> {
    match sign_of(b - a) {
        SignOutcome::Positive => Ok(true),
        SignOutcome::Negative | SignOutcome::Zero | SignOutcome::Nonpositive => Ok(false),
        _ => Err(PiecewiseError::UnknownOrder {
            first: a.to_input(),
            second: b.to_input(),
        }),
    }
}

/// The intersection of two intervals, `None` if it is empty.
fn intersect(first: Interval, second: Interval) -> Result<Option<Interval>, PiecewiseError> {
    let lower = match (first.0, second.0) {
        (Some(a), Some(b)) => Some(if is_before(a, b)? { b } else { a }),
        (a, b) => a.or(b),
    };
    let upper = match (first.1, second.1) {
        (Some(a), Some(b)) => Some(if is_before(a, b)? { a } else { b }),
        (a, b) => a.or(b),
    };
    if let (Some(lower), Some(upper)) = (lower, upper)
        && !is_before(lower, upper)?
    {
        return Ok(None);
    }
    Ok(Some((lower, upper)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assume::sym;
    use crate::simplify::{ZeroTest, is_zero};

    fn ramp(t: Expr) -> Piecewise {
        // 0 before 0, t on (0, 1), 1 after.
        piecewise(&[(lt(t, 0), Expr::zero()), (lt(t, 1), t)], 1)
    }

    #[test]
    fn evaluates_substitutes_and_differentiates() {
        let t = sym("t");
        let signal = ramp(t);
        for (at, expected) in [(-1.0, 0.0), (0.25, 0.25), (3.0, 1.0)] {
            assert_eq!(
                signal.eval_f64(&HashMap::from([(t, at)])).unwrap(),
                expected
            );
        }
        assert_eq!(signal.subs(t, 5).unwrap().value(), Some(Expr::one()));
        assert_eq!(signal.subs(t, -5).unwrap().value(), Some(Expr::zero()));
        let slope = signal.diff(t).unwrap();
        assert_eq!(slope.branches[1].1, Expr::one());
        assert_eq!(slope.otherwise, Expr::zero());
        // With t unknown nothing is resolved.
        assert_eq!(signal.subs(t, sym("u")).unwrap().branches.len(), 2);
    }

    #[test]
    fn prints_as_cases() {
        let t = sym("t");
        let signal = ramp(t);
        assert_eq!(
            signal.to_latex(),
            "\\begin{cases} 0 & \\text{if } t < 0 \\\\ t & \\text{if } t < 1 \\\\ 1 & \\text{otherwise} \\end{cases}"
        );
        assert_eq!(
            signal.to_typst(),
            "cases(0 & \"if \" t < 0, t & \"if \" t < 1, 1 & \"otherwise\")"
        );
        assert_eq!(
            piecewise(&[(ge(t, 2), t)], 0).to_input(),
            "piecewise(t >= 2, t, 0)"
        );
    }

    #[test]
    fn heaviside_form_and_laplace() {
        let t = sym("t");
        let s = sym("s");
        // ramp = t·(H(t) − H(t − 1)) + H(t − 1).
        let steps = ramp(t).to_heaviside(t).unwrap();
        let expected = t * (heaviside(t) - heaviside(t - 1)) + heaviside(t - 1);
        assert_eq!(is_zero(steps - expected), ZeroTest::Proved(true));
        // L{ramp} = ∫₀¹ t e^{−st} dt + e^{−s}/s = (1 − e^{−s})/s².
        let image = ramp(t).laplace(t, s).unwrap();
        let by_hand = (1 - crate::ops::exp(-s)) / s.pow(2);
        assert_eq!(is_zero(image - by_hand), ZeroTest::Proved(true));
        // A condition on t² is not a threshold.
        assert!(matches!(
            piecewise(&[(lt(t.pow(2), 1), t)], 0).to_heaviside(t),
            Err(PiecewiseError::NotAThreshold { .. })
        ));
    }
}
