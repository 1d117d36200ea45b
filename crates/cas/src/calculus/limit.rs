//! Limits: `limit` (two-sided) and `limit_directed` (one-sided, and at ±∞), with the outcome
//! as the enum [`Limit`] so that infinities and non-existence are values, not errors.
//!
//! Each one-sided limit is found by the first route that applies: the leading term of the
//! Laurent series at the point (`series.rs`, which covers substitution where the expression
//! is analytic, removable singularities and poles); otherwise by structure, with limits of
//! parts combined in the extended reals (exp and log growth, bounded oscillation times a
//! vanishing factor) and L'Hôpital's rule on 0/0 and ∞/∞ quotients where it terminates.
//!
//! Invariant: no limit is returned without a second route agreeing: the expression is
//! evaluated at points approaching the limit point (other symbols at fixed sample values)
//! and must approach the candidate. A two-sided limit is the common value of both one-sided
//! limits; when they differ it is [`Limit::DoesNotExist`]. Out-of-reach cases are a
//! [`LimitError`], never a guess.

use std::fmt;

use thiserror::Error;

use crate::calculus::diff;
use crate::constant::pi;
use crate::expr::{Expr, FunctionKind, View};
use crate::ops::{atan, cos, exp, log, sin, tan};
use crate::print::{print_latex, print_plain, print_typst};
use crate::series::{Expander, ExpansionPoint, SeriesError, sample_values};
use crate::sign::{SignOutcome, sign_of};
use crate::simplify::simplify;

/// The value of a limit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Limit {
    /// A finite limit.
    Finite(Expr),
    /// The expression grows without bound, positive.
    PlusInfinity,
    /// The expression grows without bound, negative.
    MinusInfinity,
    /// No limit: the one-sided limits differ, or the expression oscillates.
    DoesNotExist,
}

impl Limit {
    /// LaTeX, e.g. `\infty`, `-\infty`, `\text{does not exist}`, or the finite value.
    pub fn to_latex(&self) -> String {
        match self {
            Limit::Finite(value) => print_latex(*value),
            Limit::PlusInfinity => "\\infty".to_string(),
            Limit::MinusInfinity => "-\\infty".to_string(),
            Limit::DoesNotExist => "\\text{does not exist}".to_string(),
        }
    }

    /// Typst math, e.g. `infinity`, `-infinity`.
    pub fn to_typst(&self) -> String {
        match self {
            Limit::Finite(value) => print_typst(*value),
            Limit::PlusInfinity => "infinity".to_string(),
            Limit::MinusInfinity => "-infinity".to_string(),
            Limit::DoesNotExist => "\"does not exist\"".to_string(),
        }
    }

    /// Plain Unicode, e.g. `∞`, `−∞`.
    pub fn to_plain(&self) -> String {
        match self {
            Limit::Finite(value) => print_plain(*value),
            Limit::PlusInfinity => "∞".to_string(),
            Limit::MinusInfinity => "−∞".to_string(),
            Limit::DoesNotExist => "does not exist".to_string(),
        }
    }
}

impl fmt::Display for Limit {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        formatter.write_str(&self.to_plain())
    }
}

/// How the variable approaches the limit point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Approach {
    /// x → a from above (x > a).
    Right(Expr),
    /// x → a from below (x < a).
    Left(Expr),
    /// x → +∞.
    PlusInfinity,
    /// x → −∞.
    MinusInfinity,
}

/// Why a limit was not computed.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum LimitError {
    /// The variable is not a symbol.
    #[error("limit: the variable `{variable}` is not a symbol")]
    NotASymbol {
        /// The given variable, in input form.
        variable: String,
    },
    /// No route found the limit.
    #[error("limit: cannot find the limit of `{expression}` as {approach}: {reason}")]
    OutOfReach {
        /// The expression, in input form.
        expression: String,
        /// The approach, e.g. `x -> 0+`.
        approach: String,
        /// Why the routes failed.
        reason: String,
    },
    /// The candidate disagreed with the numeric approach (reported, not returned).
    #[error(
        "limit: the candidate {candidate} for `{expression}` as {approach} disagrees with the values approaching the point"
    )]
    CheckFailed {
        /// The expression, in input form.
        expression: String,
        /// The approach.
        approach: String,
        /// The candidate that failed, in plain form.
        candidate: String,
    },
}

/// The two-sided limit of `f` as `x → a` (MATLAB's `limit(f, x, a)`).
///
/// [`Limit::DoesNotExist`] when the one-sided limits differ (where MATLAB gives `NaN`).
///
/// ```
/// use symlab_cas::{cos, limit, rat, sin, sym, Limit};
/// let x = sym("x");
/// assert_eq!(limit(sin(x) / x, x, 0).unwrap(), Limit::Finite(1.into()));
/// assert_eq!(limit((1 - cos(x)) / x.pow(2), x, 0).unwrap(), Limit::Finite(rat(1, 2)));
/// assert_eq!(limit(1 / x.pow(2), x, 0).unwrap(), Limit::PlusInfinity);
/// assert_eq!(limit(1 / x, x, 0).unwrap(), Limit::DoesNotExist);
/// ```
pub fn limit(f: Expr, x: Expr, a: impl Into<Expr>) -> Result<Limit, LimitError> {
    let a = a.into();
    let from_right = limit_directed(f, x, Approach::Right(a))?;
    let from_left = limit_directed(f, x, Approach::Left(a))?;
    if from_right == from_left {
        return Ok(from_right);
    }
    if let (Limit::Finite(right), Limit::Finite(left)) = (from_right, from_left)
        && crate::simplify::is_zero(right - left) == crate::simplify::ZeroTest::Proved(true)
    {
        return Ok(from_right);
    }
    Ok(Limit::DoesNotExist)
}

/// The one-sided limit of `f` (x → a⁺ or a⁻), or the limit at ±∞ (MATLAB's
/// `limit(f, x, a, 'right')`, `limit(f, x, inf)`).
///
/// ```
/// use symlab_cas::{exp, limit_directed, log, sym, Approach, Limit};
/// let x = sym("x");
/// assert_eq!(limit_directed(1 / x, x, Approach::Left(0.into())).unwrap(), Limit::MinusInfinity);
/// assert_eq!(limit_directed(x * log(x), x, Approach::Right(0.into())).unwrap(), Limit::Finite(0.into()));
/// assert_eq!(limit_directed(x.pow(3) * exp(-x), x, Approach::PlusInfinity).unwrap(), Limit::Finite(0.into()));
/// assert_eq!(limit_directed((2 * x + 1) / (x - 3), x, Approach::MinusInfinity).unwrap(), Limit::Finite(2.into()));
/// ```
pub fn limit_directed(f: Expr, x: Expr, approach: Approach) -> Result<Limit, LimitError> {
    if x.as_symbol().is_none() || x.as_constant().is_some() {
        return Err(LimitError::NotASymbol {
            variable: x.to_input(),
        });
    }
    let finder = LimitFinder { x, approach };
    let candidate = match finder.find(f, 0) {
        Ok(Extended::Oscillating) => Limit::DoesNotExist,
        Ok(value) => value.to_limit(),
        Err(reason) => {
            return Err(LimitError::OutOfReach {
                expression: f.to_input(),
                approach: describe(x, approach),
                reason,
            });
        }
    };
    if finder.agrees_numerically(f, candidate) {
        Ok(candidate)
    } else {
        Err(LimitError::CheckFailed {
            expression: f.to_input(),
            approach: describe(x, approach),
            candidate: candidate.to_plain(),
        })
    }
}

fn describe(x: Expr, approach: Approach) -> String {
    match approach {
        Approach::Right(a) => format!("{} -> {}+", x.to_input(), a.to_input()),
        Approach::Left(a) => format!("{} -> {}-", x.to_input(), a.to_input()),
        Approach::PlusInfinity => format!("{} -> oo", x.to_input()),
        Approach::MinusInfinity => format!("{} -> -oo", x.to_input()),
    }
}

/// A limit value in the extended reals, plus "oscillates boundedly" (sin x at ∞).
#[derive(Clone, Copy, Debug, PartialEq)]
enum Extended {
    Finite(Expr),
    PlusInfinity,
    MinusInfinity,
    Oscillating,
}

impl Extended {
    fn to_limit(self) -> Limit {
        match self {
            Extended::Finite(value) => Limit::Finite(value),
            Extended::PlusInfinity => Limit::PlusInfinity,
            Extended::MinusInfinity => Limit::MinusInfinity,
            Extended::Oscillating => Limit::DoesNotExist,
        }
    }

    fn is_infinite(self) -> bool {
        matches!(self, Extended::PlusInfinity | Extended::MinusInfinity)
    }

    fn is_zero(self) -> bool {
        matches!(self, Extended::Finite(value) if value.is_zero())
    }
}

/// How many times L'Hôpital's rule (or a structural rewrite) may recurse.
const MAX_DEPTH: usize = 24;

struct LimitFinder {
    x: Expr,
    approach: Approach,
}

type Found = Result<Extended, String>;

impl LimitFinder {
    fn expansion_point(&self) -> ExpansionPoint {
        match self.approach {
            Approach::Right(a) => ExpansionPoint::Right(a),
            Approach::Left(a) => ExpansionPoint::Left(a),
            Approach::PlusInfinity => ExpansionPoint::PlusInfinity,
            Approach::MinusInfinity => ExpansionPoint::MinusInfinity,
        }
    }

    /// The limit by series, or `None` if the expression has no Laurent series there.
    fn by_series(&self, f: Expr) -> Result<Option<Extended>, String> {
        let expander = Expander::new("limit", self.x, self.expansion_point());
        match expander.leading_term(f) {
            Ok(Some((coefficient, power))) => {
                if power > 0 {
                    Ok(Some(Extended::Finite(Expr::zero())))
                } else if power == 0 {
                    Ok(Some(Extended::Finite(coefficient)))
                } else {
                    // h > 0 on every approach, so h^power is positive.
                    match sign_of(coefficient) {
                        SignOutcome::Positive => Ok(Some(Extended::PlusInfinity)),
                        SignOutcome::Negative => Ok(Some(Extended::MinusInfinity)),
                        _ => Err(format!(
                            "it grows without bound, but the sign of `{}` is not known",
                            coefficient.to_input()
                        )),
                    }
                }
            }
            // Every coefficient up to the working order vanishes: f = O(h^n), so f → 0.
            Ok(None) => Ok(Some(Extended::Finite(Expr::zero()))),
            Err(SeriesError::NoExpansion { .. }) => Ok(None),
            Err(error) => Err(error.to_string()),
        }
    }

    fn find(&self, f: Expr, depth: usize) -> Found {
        if depth > MAX_DEPTH {
            return Err("L'Hôpital's rule did not terminate".to_string());
        }
        if !f.has(self.x) {
            return Ok(Extended::Finite(f));
        }
        if let Some(found) = self.by_series(f)? {
            return Ok(found);
        }
        crate::stack::deep(|| self.by_structure(f, depth))
    }

    fn by_structure(&self, f: Expr, depth: usize) -> Found {
        match f.view() {
            View::Add { constant, terms } => {
                let mut total = Extended::Finite(Expr::number(constant.clone()));
                for term in terms {
                    let part = self.find(term.rest * term.coefficient, depth)?;
                    total = match add(total, part) {
                        Some(sum) => sum,
                        None => return self.indeterminate_sum(f, depth),
                    };
                }
                Ok(total)
            }
            View::Mul { factors, .. } => {
                // A bounded oscillating factor times a vanishing rest vanishes
                // (x²·sin(1/x)/sin x → 0), whatever L'Hôpital's rule says of the whole.
                let mut oscillating = Vec::new();
                for factor in factors {
                    let power = factor.rest.pow(factor.coefficient);
                    if let Ok(Extended::Oscillating) = self.find(power, depth + 1) {
                        oscillating.push(power);
                    }
                }
                if !oscillating.is_empty() {
                    let bounded: Expr = oscillating.into_iter().product();
                    let rest = f / bounded;
                    if let Ok(value) = self.find(rest, depth + 1)
                        && value.is_zero()
                    {
                        return Ok(Extended::Finite(Expr::zero()));
                    }
                }
                let (numerator, denominator) = f.numer_denom();
                // (x + sin x)/x: the expanded sum 1 + sin(x)/x has a limit where L'Hôpital's
                // rule on the quotient says nothing.
                if !denominator.is_one()
                    && matches!(numerator.view(), View::Add { .. })
                    && let Ok(expanded) = f.expand()
                    && matches!(expanded.view(), View::Add { .. })
                    && let Ok(found) = self.find(expanded, depth + 1)
                {
                    return Ok(found);
                }
                if !denominator.is_one() {
                    let top = self.find(numerator, depth)?;
                    let bottom = self.find(denominator, depth)?;
                    return self.quotient(numerator, denominator, top, bottom, depth);
                }
                let View::Mul {
                    coefficient,
                    factors,
                } = f.view()
                else {
                    unreachable_mul()
                };
                let mut product = Extended::Finite(Expr::number(coefficient.clone()));
                let mut parts = Vec::new();
                for factor in factors {
                    let power = factor.rest.pow(factor.coefficient);
                    let value = self.find(power, depth)?;
                    parts.push((power, value));
                    product = match multiply(product, value)? {
                        Some(value) => value,
                        None => return self.indeterminate_product(f, &parts, depth),
                    };
                }
                Ok(product)
            }
            View::Pow { base, exponent } => {
                if exponent.has(self.x) {
                    return self.find(exp(exponent * log(base)), depth + 1);
                }
                let base_limit = self.find(base, depth)?;
                power(base_limit, exponent, || self.sign_near(base))
            }
            View::Function { kind, args } if args.len() == 1 => {
                let inner = self.find(args[0], depth)?;
                self.function(kind, args[0], inner)
            }
            _ => Err("this kind of expression is not handled".to_string()),
        }
    }

    /// The sign of `g` near the point (from the assumptions, else its series' leading term).
    fn sign_near(&self, g: Expr) -> SignOutcome {
        // Exponentials of the real variable are positive.
        if let View::Function {
            kind: FunctionKind::Exp,
            ..
        } = g.view()
        {
            return SignOutcome::Positive;
        }
        let known = sign_of(g);
        if matches!(known, SignOutcome::Positive | SignOutcome::Negative) {
            return known;
        }
        let expander = Expander::new("limit", self.x, self.expansion_point());
        match expander.leading_term(g) {
            Ok(Some((coefficient, _))) => sign_of(coefficient),
            _ => SignOutcome::Unknown,
        }
    }

    fn function(&self, kind: FunctionKind, argument: Expr, inner: Extended) -> Found {
        let unknown = || {
            Err(format!(
                "{}(…) of this argument is not handled",
                kind.name()
            ))
        };
        match (kind, inner) {
            (_, Extended::Oscillating) => match kind {
                FunctionKind::Exp | FunctionKind::Atan => Ok(Extended::Oscillating),
                _ => unknown(),
            },
            (FunctionKind::Exp, Extended::PlusInfinity) => Ok(Extended::PlusInfinity),
            (FunctionKind::Exp, Extended::MinusInfinity) => Ok(Extended::Finite(Expr::zero())),
            (FunctionKind::Exp, Extended::Finite(value)) => Ok(Extended::Finite(exp(value))),
            (FunctionKind::Log, Extended::PlusInfinity) => Ok(Extended::PlusInfinity),
            (FunctionKind::Log, Extended::Finite(value)) if value.is_zero() => {
                match self.sign_near(argument) {
                    SignOutcome::Positive => Ok(Extended::MinusInfinity),
                    _ => Err("the logarithm's argument is not known to be positive there".into()),
                }
            }
            (FunctionKind::Log, Extended::Finite(value)) => match sign_of(value) {
                SignOutcome::Positive => Ok(Extended::Finite(log(value))),
                _ => Err("the logarithm of a limit not known to be positive".into()),
            },
            (FunctionKind::Atan, Extended::PlusInfinity) => Ok(Extended::Finite(pi() / 2)),
            (FunctionKind::Atan, Extended::MinusInfinity) => Ok(Extended::Finite(-pi() / 2)),
            (FunctionKind::Atan, Extended::Finite(value)) => Ok(Extended::Finite(atan(value))),
            (FunctionKind::Sin | FunctionKind::Cos, Extended::PlusInfinity)
            | (FunctionKind::Sin | FunctionKind::Cos, Extended::MinusInfinity) => {
                Ok(Extended::Oscillating)
            }
            (FunctionKind::Sinh, Extended::PlusInfinity)
            | (FunctionKind::Cosh, Extended::PlusInfinity | Extended::MinusInfinity) => {
                Ok(Extended::PlusInfinity)
            }
            (FunctionKind::Sinh, Extended::MinusInfinity) => Ok(Extended::MinusInfinity),
            (FunctionKind::Sinh, Extended::Finite(value)) => {
                Ok(Extended::Finite(crate::ops::sinh(value)))
            }
            (FunctionKind::Cosh, Extended::Finite(value)) => {
                Ok(Extended::Finite(crate::ops::cosh(value)))
            }
            (FunctionKind::Sin, Extended::Finite(value)) => Ok(Extended::Finite(sin(value))),
            (FunctionKind::Cos, Extended::Finite(value)) => Ok(Extended::Finite(cos(value))),
            (FunctionKind::Tan, Extended::Finite(value)) => {
                match crate::simplify::is_zero(cos(value)) {
                    crate::simplify::ZeroTest::Proved(false)
                    | crate::simplify::ZeroTest::NumericallyNonzero { .. } => {
                        Ok(Extended::Finite(tan(value)))
                    }
                    _ => unknown(),
                }
            }
            (FunctionKind::Abs, Extended::PlusInfinity | Extended::MinusInfinity) => {
                Ok(Extended::PlusInfinity)
            }
            (FunctionKind::Abs, Extended::Finite(value)) => {
                Ok(Extended::Finite(crate::ops::abs(value)))
            }
            (FunctionKind::Sign, Extended::PlusInfinity) => Ok(Extended::Finite(Expr::one())),
            (FunctionKind::Sign, Extended::MinusInfinity) => {
                Ok(Extended::Finite(Expr::integer(-1)))
            }
            (FunctionKind::Heaviside, Extended::PlusInfinity) => Ok(Extended::Finite(Expr::one())),
            (FunctionKind::Heaviside, Extended::MinusInfinity) => {
                Ok(Extended::Finite(Expr::zero()))
            }
            _ => unknown(),
        }
    }

    /// ∞ − ∞: combine over a common denominator and try again as a quotient; failing that,
    /// factor out a growing term t: if f/t tends to a non-zero c, f behaves like c·t.
    fn indeterminate_sum(&self, f: Expr, depth: usize) -> Found {
        let combined = crate::rational_function::together(f).map_err(|error| error.to_string())?;
        let (numerator, denominator) = combined.numer_denom();
        let mut last_error = "an ∞ − ∞ form that does not combine into a quotient".to_string();
        if !denominator.is_one() {
            let top = self.find(numerator, depth + 1)?;
            let bottom = self.find(denominator, depth + 1)?;
            match self.quotient(numerator, denominator, top, bottom, depth + 1) {
                Ok(found) => return Ok(found),
                Err(error) => last_error = error,
            }
        }
        let View::Add { terms, .. } = f.view() else {
            return Err(last_error);
        };
        for term in terms {
            let term = term.rest * term.coefficient;
            let growth = self.find(term, depth + 1)?;
            if !growth.is_infinite() {
                continue;
            }
            let ratio = (f / term).expand().map_err(|error| error.to_string())?;
            if let Ok(Extended::Finite(c)) = self.find(ratio, depth + 1)
                && !c.is_zero()
            {
                return multiply(Extended::Finite(c), growth)?
                    .ok_or_else(|| "an indeterminate sum".to_string());
            }
        }
        Err(last_error)
    }

    /// 0·∞: write the product as a quotient of the vanishing part by the reciprocal of the
    /// growing part (or the other way round) and use L'Hôpital's rule.
    fn indeterminate_product(&self, f: Expr, parts: &[(Expr, Extended)], depth: usize) -> Found {
        let View::Mul {
            coefficient,
            factors,
        } = f.view()
        else {
            unreachable_mul()
        };
        let mut vanishing = vec![Expr::number(coefficient.clone())];
        let mut growing = Vec::new();
        for (index, factor) in factors.iter().enumerate() {
            let power = factor.rest.pow(factor.coefficient);
            let value = match parts.get(index) {
                Some((_, value)) => *value,
                None => self.find(power, depth)?,
            };
            if value.is_infinite() {
                growing.push(power);
            } else {
                vanishing.push(power);
            }
        }
        let small: Expr = vanishing.into_iter().product();
        let large: Expr = growing.into_iter().product();
        // Prefer differentiating logarithms and powers: large / (1/small) first.
        let attempts = [(large, reciprocal(small)), (small, reciprocal(large))];
        let mut last_error = String::from("a 0·∞ form");
        for (numerator, denominator) in attempts {
            let top = self.find(numerator, depth + 1);
            let bottom = self.find(denominator, depth + 1);
            if let (Ok(top), Ok(bottom)) = (top, bottom) {
                match self.quotient(numerator, denominator, top, bottom, depth + 1) {
                    Ok(found) => return Ok(found),
                    Err(error) => last_error = error,
                }
            }
        }
        Err(last_error)
    }

    /// The limit of `numerator/denominator` from the limits of both parts; L'Hôpital's rule on
    /// 0/0 and ∞/∞.
    fn quotient(
        &self,
        numerator: Expr,
        denominator: Expr,
        top: Extended,
        bottom: Extended,
        depth: usize,
    ) -> Found {
        let both_zero = top.is_zero() && bottom.is_zero();
        let both_infinite = top.is_infinite() && bottom.is_infinite();
        if both_zero || both_infinite {
            let derivative_top = diff(numerator, self.x).map_err(|error| error.to_string())?;
            let derivative_bottom = diff(denominator, self.x).map_err(|error| error.to_string())?;
            let ratio = derivative_top
                .try_div(derivative_bottom)
                .map_err(|error| error.to_string())?;
            let ratio = simplify(ratio).unwrap_or(ratio);
            // The rule says nothing when f'/g' has no limit (x²·sin(1/x)/sin x → 0 although
            // its f'/g' oscillates).
            return match self.find(ratio, depth + 1)? {
                Extended::Oscillating => {
                    Err("L'Hôpital's rule gives a quotient without a limit".to_string())
                }
                found => Ok(found),
            };
        }
        match (top, bottom) {
            (_, Extended::Oscillating) | (Extended::Oscillating, Extended::Finite(_)) => {
                if top.is_zero() {
                    return Err("0 divided by an oscillating quantity".to_string());
                }
                if matches!(top, Extended::Oscillating)
                    && let Extended::Finite(value) = bottom
                    && !value.is_zero()
                {
                    return Ok(Extended::Oscillating);
                }
                Err("a quotient with an oscillating part".to_string())
            }
            (Extended::Oscillating, _) => Ok(Extended::Finite(Expr::zero())),
            (Extended::Finite(value), _) if bottom.is_infinite() => {
                let _ = value;
                Ok(Extended::Finite(Expr::zero()))
            }
            (_, Extended::Finite(value)) if value.is_zero() => {
                let sign_top = match top {
                    Extended::Finite(value) => sign_of(value),
                    Extended::PlusInfinity => SignOutcome::Positive,
                    Extended::MinusInfinity => SignOutcome::Negative,
                    Extended::Oscillating => SignOutcome::Unknown,
                };
                let sign_bottom = self.sign_near(denominator);
                match (sign_top, sign_bottom) {
                    (SignOutcome::Positive, SignOutcome::Positive)
                    | (SignOutcome::Negative, SignOutcome::Negative) => Ok(Extended::PlusInfinity),
                    (SignOutcome::Positive, SignOutcome::Negative)
                    | (SignOutcome::Negative, SignOutcome::Positive) => Ok(Extended::MinusInfinity),
                    _ => Err("division by a vanishing quantity of unknown sign".to_string()),
                }
            }
            (_, Extended::Finite(value)) => {
                let inverse = Expr::one()
                    .try_div(value)
                    .map_err(|error| error.to_string())?;
                multiply(top, Extended::Finite(inverse))?
                    .ok_or_else(|| "an indeterminate quotient".to_string())
            }
            _ => Err("an indeterminate quotient".to_string()),
        }
    }

    /// The second route: does `f` approach `candidate` at points approaching the limit point?
    fn agrees_numerically(&self, f: Expr, candidate: Limit) -> bool {
        let mut values = sample_values(f, self.x);
        let point = match self.approach {
            Approach::Right(a) | Approach::Left(a) => match a.eval_f64(&values) {
                Ok(value) => Some(value),
                Err(_) => return false,
            },
            _ => None,
        };
        let mut samples = Vec::new();
        for k in 1..=20 {
            // Distances 2⁻¹ … 2⁻²⁰ (about 10⁻⁶): growth such as e^(1/h) stays finite at the
            // first few, and the last ones are still above rounding for most expressions.
            let step = 2f64.powi(-k);
            let x_value = match (self.approach, point) {
                (Approach::Right(_), Some(a)) => a + step.max(a.abs() * step),
                (Approach::Left(_), Some(a)) => a - step.max(a.abs() * step),
                // 2, 4, …, 2²⁰: growth such as eˣ/x⁵ stays finite at the first few points.
                (Approach::PlusInfinity, _) => 2f64.powi(k),
                (Approach::MinusInfinity, _) => -(2f64.powi(k)),
                _ => return false,
            };
            values.insert(self.x, x_value);
            if let Ok(value) = f.eval_f64(&values) {
                samples.push(value);
            }
        }
        if samples.len() < 3 {
            return false;
        }
        match candidate {
            Limit::Finite(value) => {
                let Ok(target) = value.eval_f64(&values) else {
                    return false;
                };
                let scale = target.abs().max(1.0);
                let errors: Vec<f64> = samples
                    .iter()
                    .map(|sample| (sample - target).abs() / scale)
                    .collect();
                let best = errors.iter().copied().fold(f64::INFINITY, f64::min);
                // Slow convergence (log(x)²/√x → 0): the last five errors fall steadily.
                let tail = &errors[errors.len().saturating_sub(5)..];
                let decreasing = tail.len() == 5
                    && tail.windows(2).all(|pair| pair[1] <= pair[0])
                    && tail[4] <= 0.5 * tail[0]
                    && tail[4] < 0.2;
                best <= 1e-4 || decreasing
            }
            Limit::PlusInfinity | Limit::MinusInfinity => {
                let sign = if candidate == Limit::PlusInfinity {
                    1.0
                } else {
                    -1.0
                };
                // The last four values that could be evaluated have the sign, grow, and their
                // increments do not die out (a value creeping up to a finite limit has
                // increments shrinking like the distance).
                let closest: Vec<f64> = samples[samples.len().saturating_sub(4)..]
                    .iter()
                    .map(|value| value * sign)
                    .collect();
                let increments: Vec<f64> =
                    closest.windows(2).map(|pair| pair[1] - pair[0]).collect();
                closest.len() == 4
                    && closest.iter().all(|value| *value > 0.0)
                    && increments.iter().all(|increment| *increment > 0.0)
                    && increments[2] >= 0.5 * increments[1]
            }
            Limit::DoesNotExist => {
                // Oscillation: the values closest to the point still spread by a fixed amount.
                let closest = &samples[samples.len().saturating_sub(5)..];
                let spread = closest.iter().copied().fold(f64::NEG_INFINITY, f64::max)
                    - closest.iter().copied().fold(f64::INFINITY, f64::min);
                closest.len() >= 3 && spread > 1e-2
            }
        }
    }
}

/// `1/value`, with reciprocals of exponentials and powers folded into the exponent
/// (`1/e^u = e^(−u)`), so that L'Hôpital's rule sees a plain quotient.
fn reciprocal(value: Expr) -> Expr {
    match value.view() {
        View::Function {
            kind: FunctionKind::Exp,
            args,
        } => exp(-args[0]),
        View::Pow { base, exponent } => base.pow(-exponent),
        View::Mul {
            coefficient,
            factors,
        } => {
            let mut result = Expr::one() / Expr::number(coefficient.clone());
            for factor in factors {
                result = result * reciprocal(factor.rest.pow(factor.coefficient));
            }
            result
        }
        _ => Expr::one() / value,
    }
}

fn unreachable_mul() -> ! {
    // Both call sites have just matched `View::Mul` on the same expression.
    unreachable!("the expression was matched as a product")
}

/// Sum in the extended reals; `None` for ∞ − ∞.
fn add(left: Extended, right: Extended) -> Option<Extended> {
    use Extended::*;
    match (left, right) {
        (Finite(a), Finite(b)) => Some(Finite(a + b)),
        (PlusInfinity, MinusInfinity) | (MinusInfinity, PlusInfinity) => None,
        (PlusInfinity, _) | (_, PlusInfinity) => Some(PlusInfinity),
        (MinusInfinity, _) | (_, MinusInfinity) => Some(MinusInfinity),
        // Two oscillating parts may cancel (sin x − sin(x + 1/x) → 0).
        (Oscillating, Oscillating) => None,
        (Oscillating, _) | (_, Oscillating) => Some(Oscillating),
    }
}

fn sign_of_extended(value: Extended) -> SignOutcome {
    match value {
        Extended::Finite(value) => sign_of(value),
        Extended::PlusInfinity => SignOutcome::Positive,
        Extended::MinusInfinity => SignOutcome::Negative,
        Extended::Oscillating => SignOutcome::Unknown,
    }
}

/// Product in the extended reals; `Ok(None)` for 0·∞ and 0·oscillating... (resolved by the
/// caller), an error for ∞ times a value of unknown sign.
fn multiply(left: Extended, right: Extended) -> Result<Option<Extended>, String> {
    use Extended::*;
    Ok(match (left, right) {
        (Finite(a), Finite(b)) => Some(Finite(a * b)),
        (Oscillating, other) | (other, Oscillating) => {
            if other.is_zero() {
                // A bounded factor times a vanishing one.
                Some(Finite(Expr::zero()))
            } else if matches!(other, Finite(_)) {
                Some(Oscillating)
            } else {
                return Err("an oscillating factor times a growing one".to_string());
            }
        }
        (a, b) if a.is_zero() || b.is_zero() => None,
        (a, b) => match (sign_of_extended(a), sign_of_extended(b)) {
            (SignOutcome::Positive, SignOutcome::Positive)
            | (SignOutcome::Negative, SignOutcome::Negative) => Some(PlusInfinity),
            (SignOutcome::Positive, SignOutcome::Negative)
            | (SignOutcome::Negative, SignOutcome::Positive) => Some(MinusInfinity),
            _ => return Err("an infinite factor times one of unknown sign".to_string()),
        },
    })
}

/// `base^exponent` for a constant exponent, from the limit of the base.
fn power(base: Extended, exponent: Expr, sign_near: impl Fn() -> SignOutcome) -> Found {
    let exponent_sign = sign_of(exponent);
    match base {
        Extended::Finite(value) if value.is_zero() => match exponent_sign {
            SignOutcome::Positive => Ok(Extended::Finite(Expr::zero())),
            SignOutcome::Negative => {
                let even = exponent.as_rational().is_some_and(|value| {
                    value.is_integer() && (value.numer() % 2u32) == 0u32.into()
                });
                if even {
                    return Ok(Extended::PlusInfinity);
                }
                match sign_near() {
                    SignOutcome::Positive => Ok(Extended::PlusInfinity),
                    SignOutcome::Negative if exponent.as_i64().is_some() => {
                        Ok(Extended::MinusInfinity)
                    }
                    _ => Err("a negative power of a quantity of unknown sign that vanishes".into()),
                }
            }
            _ => Err("a power with an exponent of unknown sign".to_string()),
        },
        Extended::Finite(value) => Ok(Extended::Finite(value.pow(exponent))),
        Extended::PlusInfinity => match exponent_sign {
            SignOutcome::Positive => Ok(Extended::PlusInfinity),
            SignOutcome::Negative => Ok(Extended::Finite(Expr::zero())),
            _ => Err("a power with an exponent of unknown sign".to_string()),
        },
        Extended::MinusInfinity => match exponent.as_i64() {
            Some(n) if n > 0 && n % 2 == 0 => Ok(Extended::PlusInfinity),
            Some(n) if n > 0 => Ok(Extended::MinusInfinity),
            Some(n) if n < 0 => Ok(Extended::Finite(Expr::zero())),
            _ => Err("a non-integer power of a quantity that tends to −∞".to_string()),
        },
        Extended::Oscillating => Err("a power of an oscillating quantity".to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assume::sym;
    use crate::ops::{rat, sqrt};

    #[test]
    fn classic_limits() {
        let x = sym("x");
        let finite = |value: Expr| Limit::Finite(value);
        assert_eq!(limit(sin(x) / x, x, 0).unwrap(), finite(1.into()));
        assert_eq!(limit((exp(x) - 1) / x, x, 0).unwrap(), finite(1.into()));
        assert_eq!(
            limit((x.pow(2) - 1) / (x - 1), x, 1).unwrap(),
            finite(2.into())
        );
        assert_eq!(limit(x.pow(2) + 3, x, 2).unwrap(), finite(7.into()));
        assert_eq!(limit(tan(x) / x, x, 0).unwrap(), finite(1.into()));
        assert_eq!(
            limit((sin(x) - x) / x.pow(3), x, 0).unwrap(),
            finite(rat(-1, 6))
        );
        assert_eq!(limit(1 / x.pow(2), x, 0).unwrap(), Limit::PlusInfinity);
        assert_eq!(limit(-1 / x.pow(2), x, 0).unwrap(), Limit::MinusInfinity);
        assert_eq!(limit(1 / x, x, 0).unwrap(), Limit::DoesNotExist);
        assert_eq!(
            limit(crate::ops::sign(x), x, 0).unwrap(),
            Limit::DoesNotExist
        );
    }

    #[test]
    fn limits_at_infinity() {
        let x = sym("x");
        let at = |f: Expr| limit_directed(f, x, Approach::PlusInfinity).unwrap();
        assert_eq!(
            at((3 * x.pow(2) + x) / (x.pow(2) - 5)),
            Limit::Finite(3.into())
        );
        assert_eq!(at(x.pow(2) * exp(-x)), Limit::Finite(0.into()));
        assert_eq!(at(log(x) / x), Limit::Finite(0.into()));
        assert_eq!(at(exp(x) / x.pow(5)), Limit::PlusInfinity);
        assert_eq!(at((1 + 1 / x).pow(x)), Limit::Finite(exp(Expr::one())));
        assert_eq!(at(sin(x) / x), Limit::Finite(0.into()));
        assert_eq!(at(sin(x)), Limit::DoesNotExist);
        assert_eq!(at(atan(x)), Limit::Finite(pi() / 2));
        assert_eq!(at(sqrt(x.pow(2) + x) - x), Limit::Finite(rat(1, 2)));
        assert_eq!(
            limit_directed(exp(x), x, Approach::MinusInfinity).unwrap(),
            Limit::Finite(0.into())
        );
    }

    #[test]
    fn one_sided_limits() {
        let x = sym("x");
        let right = |f: Expr| limit_directed(f, x, Approach::Right(0.into())).unwrap();
        assert_eq!(right(log(x)), Limit::MinusInfinity);
        assert_eq!(right(x * log(x)), Limit::Finite(0.into()));
        assert_eq!(right(x.pow(x)), Limit::Finite(1.into()));
        assert_eq!(right(exp(-1 / x)), Limit::Finite(0.into()));
        assert_eq!(right(sqrt(x)), Limit::Finite(0.into()));
        assert_eq!(right(crate::ops::heaviside(x)), Limit::Finite(1.into()));
        assert_eq!(
            limit_directed(crate::ops::heaviside(x), x, Approach::Left(0.into())).unwrap(),
            Limit::Finite(0.into())
        );
    }

    #[test]
    fn lhopital_without_a_limit_proves_nothing() {
        let x = sym("x");
        // f'/g' = (2x·sin(1/x) − cos(1/x))/cos x oscillates, but x²·sin(1/x)/sin x → 0.
        assert_eq!(
            limit(x * x * sin(1 / x) / sin(x), x, 0).unwrap(),
            Limit::Finite(0.into())
        );
        assert_eq!(
            limit_directed(exp(x) - x.pow(10), x, Approach::PlusInfinity).unwrap(),
            Limit::PlusInfinity
        );
        assert_eq!(
            limit_directed(x / exp(x), x, Approach::MinusInfinity).unwrap(),
            Limit::MinusInfinity
        );
        assert_eq!(
            limit_directed((x + sin(x)) / x, x, Approach::PlusInfinity).unwrap(),
            Limit::Finite(1.into())
        );
        assert_eq!(
            limit_directed(log(x).pow(2) / sqrt(x), x, Approach::PlusInfinity).unwrap(),
            Limit::Finite(0.into())
        );
        // Oscillating parts that cancel are not called oscillating.
        let cancelling = limit_directed(sin(x) - sin(x + 1 / x), x, Approach::PlusInfinity);
        assert!(
            !matches!(cancelling, Ok(Limit::DoesNotExist)),
            "{cancelling:?}"
        );
    }

    #[test]
    fn parameters_stay_symbolic() {
        let [x, a] = [sym("x"), sym("a")];
        assert_eq!(limit(sin(a * x) / x, x, 0).unwrap(), Limit::Finite(a));
    }
}
