//! Truncated power series: `taylor` (MATLAB's meaning of `order`), `series` with the remainder
//! term shown, and the Laurent-series arithmetic that `limit` reads leading terms from.
//!
//! An expression in `x` is expanded at a point by walking its tree with truncated Laurent
//! series in `h` (x = a + h, or x = ±1/h at ±∞): sums and products term by term, inverses and
//! powers by J. C. P. Miller's recurrence, `exp`, `log`, `sin`, `cos` by their first-order
//! differential equations (Knuth, TAOCP vol. 2, §4.7), `atan` by integrating `g'/(1 + g²)`.
//!
//! Invariant: every [`Laurent`] value is correct up to its `order`, i.e. the expression equals
//! `Σ coefficientₖ·h^(valuation + k) + O(h^order)`; an operation that cannot keep that
//! promise (an essential singularity, a branch point, a coefficient whose vanishing cannot be
//! decided) is a [`SeriesError`], never a guess. Results are verified before they are
//! returned: the k-th derivative of the polynomial part at the point equals that of the
//! expression (exactly, through `is_zero`), or, where the expression cannot be evaluated at the
//! point, the difference is checked numerically to vanish like the remainder term.

use std::collections::HashMap;
use std::fmt;

use symlab_poly::Rational;
use thiserror::Error;

use crate::calculus::diff_n;
use crate::expr::{Expr, FunctionKind, View};
use crate::ops::{atan, cos, cosh, exp, log, sin, sinh};
use crate::print::{print_latex, print_plain, print_typst};
use crate::sign::{SignOutcome, sign_of};
use crate::simplify::{ZeroTest, is_zero, simplify};

/// Why a series expansion was declined.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum SeriesError {
    /// The expansion variable is not a symbol.
    #[error("{operation}: the expansion variable `{variable}` is not a symbol")]
    NotASymbol {
        /// `taylor`, `series` or `limit`.
        operation: &'static str,
        /// The given variable, in input form.
        variable: String,
    },
    /// The expression has no power series of the requested kind at the point.
    #[error("{operation}: `{expression}` has no power series at {variable} = {point}: {reason}")]
    NoExpansion {
        /// `taylor`, `series` or `limit`.
        operation: &'static str,
        /// The subexpression that cannot be expanded, in input form.
        expression: String,
        /// The expansion variable.
        variable: String,
        /// The point, in input form (`oo` or `-oo` for infinity).
        point: String,
        /// Why: a pole in `taylor`, an essential singularity, a branch point, ...
        reason: String,
    },
    /// A coefficient could not be decided to be zero or non-zero.
    #[error("{operation}: cannot decide whether the coefficient `{coefficient}` is zero")]
    UndecidedCoefficient {
        /// `taylor`, `series` or `limit`.
        operation: &'static str,
        /// The coefficient, in input form.
        coefficient: String,
    },
    /// The requested order is outside the supported range.
    #[error("{operation}: the order {order} is outside 1..={MAX_ORDER}")]
    OrderOutOfRange {
        /// `taylor` or `series`.
        operation: &'static str,
        /// The requested order.
        order: i64,
    },
    /// The result failed its own check (this would be an engine bug; it is reported, not returned).
    #[error("{operation}: the expansion of `{expression}` failed its check: {reason}")]
    CheckFailed {
        /// `taylor` or `series`.
        operation: &'static str,
        /// The expression, in input form.
        expression: String,
        /// What disagreed.
        reason: String,
    },
    /// Building a coefficient failed (division by an exact zero, a result too large).
    #[error("{operation}: {message}")]
    Arithmetic {
        /// `taylor`, `series` or `limit`.
        operation: &'static str,
        /// The underlying error.
        message: String,
    },
}

/// The largest order `taylor` and `series` accept.
pub const MAX_ORDER: i64 = 40;

/// How a series result was checked.
#[derive(Clone, Debug, PartialEq)]
pub enum SeriesCheck {
    /// Every derivative of order below the expansion order agrees exactly at the point.
    DerivativesAgree {
        /// How many derivatives (orders 0, 1, …) were compared.
        n_derivatives: usize,
    },
    /// The expression cannot be evaluated at the point (a removable singularity or a pole);
    /// the difference between it and the expansion was evaluated at shrinking distances and
    /// vanished like the remainder term. Evidence, not proof.
    NumericRemainder {
        /// How many distances were evaluated.
        points: usize,
    },
}

/// A series expansion `polynomial + O((x − a)^order)` (or `O(1/x^order)` at infinity).
#[derive(Clone, Debug, PartialEq)]
pub struct SeriesExpansion {
    /// The expansion variable.
    pub variable: Expr,
    /// The point: `Some(a)` for x → a, `None` for x → ±∞.
    pub point: Option<Expr>,
    /// The sum of the terms of degree below `order` (in `x − a`; in `1/x` at infinity).
    pub polynomial: Expr,
    /// The non-zero terms of `polynomial`, in increasing powers (the printing order).
    pub terms: Vec<Expr>,
    /// The exponent `n` of the remainder term `O((x − a)^n)`.
    pub order: i64,
    /// How the expansion was checked.
    pub check: SeriesCheck,
}

impl SeriesExpansion {
    /// The base of the remainder term: `x − a`, or `1/x` at infinity.
    pub fn remainder_base(&self) -> Expr {
        match self.point {
            Some(point) => self.variable - point,
            None => Expr::one() / self.variable,
        }
    }

    /// The remainder term's argument, `(x − a)^order`.
    pub fn remainder(&self) -> Expr {
        self.remainder_base().pow(Expr::integer(self.order))
    }

    /// The terms in increasing powers, then the remainder, each printed by `print`.
    fn join(&self, print: fn(Expr) -> String, open: &str, close: &str) -> String {
        let mut text = String::new();
        for (index, term) in self.terms.iter().enumerate() {
            let printed = print(*term);
            let negative = printed
                .strip_prefix('-')
                .or_else(|| printed.strip_prefix('−'));
            match (index, negative) {
                (0, _) => text.push_str(&printed),
                (_, Some(rest)) => {
                    text.push_str(" - ");
                    text.push_str(rest.trim_start());
                }
                (_, None) => {
                    text.push_str(" + ");
                    text.push_str(&printed);
                }
            }
        }
        if !text.is_empty() {
            text.push_str(" + ");
        }
        format!("{text}O{open}{}{close}", print(self.remainder()))
    }

    /// LaTeX, e.g. `1 + x + \frac{1}{2} x^{2} + O\left(x^{3}\right)`.
    pub fn to_latex(&self) -> String {
        self.join(print_latex, "\\left(", "\\right)")
    }

    /// Typst math, e.g. `1 + x + 1/2 x^2 + O(x^3)`.
    pub fn to_typst(&self) -> String {
        self.join(print_typst, "(", ")")
    }

    /// Plain Unicode, e.g. `1 + x + x²/2 + O(x³)`.
    pub fn to_plain(&self) -> String {
        self.join(print_plain, "(", ")").replace(" - ", " − ")
    }
}

impl fmt::Display for SeriesExpansion {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        formatter.write_str(&self.to_plain())
    }
}

/// The Taylor polynomial of `f` in `x` at `a`: the terms of degree below `order`, in powers of
/// `x − a` (MATLAB's `taylor(f, x, a, 'Order', order)`).
///
/// Exact coefficients; declines (with [`SeriesError::NoExpansion`]) where `f` has no Taylor
/// series at `a` (a pole, a branch point, an essential singularity). The result is checked:
/// its derivatives of order below `order` at `a` agree with those of `f`.
///
/// ```
/// use symlab_cas::{exp, rat, sin, sym, taylor};
/// let x = sym("x");
/// assert_eq!(taylor(exp(x), x, 0, 4).unwrap(), 1 + x + x.pow(2) / 2 + x.pow(3) / 6);
/// assert_eq!(taylor(sin(x) / x, x, 0, 4).unwrap(), 1 - rat(1, 6) * x.pow(2));
/// ```
pub fn taylor(f: Expr, x: Expr, a: impl Into<Expr>, order: i64) -> Result<Expr, SeriesError> {
    let a = a.into();
    let expansion = expand_checked("taylor", f, x, Some(a), order)?;
    Ok(expansion.polynomial)
}

/// The series of `f` in `x` at `a` up to the remainder `O((x − a)^order)`, Laurent terms
/// (negative powers) included (MATLAB's `series(f, x, a, 'Order', order)`, with the remainder
/// shown).
///
/// ```
/// use symlab_cas::{cos, series, sym};
/// let x = sym("x");
/// let expansion = series(cos(x) / x, x, 0, 3).unwrap();
/// assert_eq!(expansion.polynomial, 1 / x - x / 2);
/// assert_eq!(expansion.to_plain(), "1/x − 1/2·x + O(x³)");
/// assert_eq!(expansion.to_latex(), "\\frac{1}{x} - \\frac{1}{2} x + O\\left(x^{3}\\right)");
/// ```
pub fn series(
    f: Expr,
    x: Expr,
    a: impl Into<Expr>,
    order: i64,
) -> Result<SeriesExpansion, SeriesError> {
    expand_checked("series", f, x, Some(a.into()), order)
}

/// The asymptotic series of `f` as `x → +∞`, in powers of `1/x`, up to `O(1/x^order)`.
///
/// ```
/// use symlab_cas::{series_at_infinity, sym};
/// let x = sym("x");
/// let expansion = series_at_infinity(x / (x + 1), x, 3).unwrap();
/// assert_eq!(expansion.polynomial, 1 - 1 / x + x.pow(-2));
/// ```
pub fn series_at_infinity(f: Expr, x: Expr, order: i64) -> Result<SeriesExpansion, SeriesError> {
    expand_checked("series", f, x, None, order)
}

fn expand_checked(
    operation: &'static str,
    f: Expr,
    x: Expr,
    point: Option<Expr>,
    order: i64,
) -> Result<SeriesExpansion, SeriesError> {
    if x.as_symbol().is_none() || x.as_constant().is_some() {
        return Err(SeriesError::NotASymbol {
            operation,
            variable: x.to_string(),
        });
    }
    if !(1..=MAX_ORDER).contains(&order) {
        return Err(SeriesError::OrderOutOfRange { operation, order });
    }
    let expansion_point = match point {
        Some(a) => ExpansionPoint::Finite(a),
        None => ExpansionPoint::PlusInfinity,
    };
    let expander = Expander {
        operation,
        variable: x,
        point: expansion_point,
    };
    let laurent = expander.expand_to_order(f, order)?;
    if operation == "taylor" && laurent.valuation < 0 {
        return Err(expander.no_expansion(
            f,
            "it has a pole there (use `series` for the Laurent series)",
        ));
    }
    let base = match point {
        Some(a) => x - a,
        None => Expr::one() / x,
    };
    let mut terms = Vec::new();
    for (index, coefficient) in laurent.coefficients.iter().enumerate() {
        let power = laurent.valuation + index as i64;
        if power >= order {
            break;
        }
        let coefficient = tidy(*coefficient);
        if !coefficient.is_zero() {
            terms.push(
                coefficient
                    .try_mul(
                        base.try_pow(Expr::integer(power))
                            .map_err(|error| expander.arithmetic(error))?,
                    )
                    .map_err(|error| expander.arithmetic(error))?,
            );
        }
    }
    let polynomial = crate::ops::try_sum(&terms).map_err(|error| expander.arithmetic(error))?;
    let check = match point {
        Some(a) => check_expansion(operation, f, x, a, polynomial, &laurent, order)?,
        None => check_at_infinity(operation, f, x, polynomial, order)?,
    };
    Ok(SeriesExpansion {
        variable: x,
        point,
        polynomial,
        terms,
        order,
        check,
    })
}

/// Where the series is taken: `x = a + h`, or `x = 1/h`, `x = −1/h` with `h → 0+`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum ExpansionPoint {
    /// x = a + h, h small of either sign.
    Finite(Expr),
    /// x = a + h with h > 0 (from the right).
    Right(Expr),
    /// x = a − h with h > 0 (from the left).
    Left(Expr),
    /// x = 1/h with h > 0.
    PlusInfinity,
    /// x = −1/h with h > 0.
    MinusInfinity,
}

impl ExpansionPoint {
    fn describe(self) -> String {
        match self {
            ExpansionPoint::Finite(a) => a.to_input(),
            ExpansionPoint::Right(a) => format!("{}+", a.to_input()),
            ExpansionPoint::Left(a) => format!("{}-", a.to_input()),
            ExpansionPoint::PlusInfinity => "oo".to_string(),
            ExpansionPoint::MinusInfinity => "-oo".to_string(),
        }
    }
}

/// A truncated Laurent series `Σ coefficients[k]·h^(valuation + k) + O(h^order)`, with
/// `valuation + coefficients.len() == order` (zero coefficients stored as zeros).
#[derive(Clone, Debug)]
pub(crate) struct Laurent {
    pub(crate) valuation: i64,
    pub(crate) coefficients: Vec<Expr>,
    pub(crate) order: i64,
}

impl Laurent {
    fn from_terms(valuation: i64, coefficients: Vec<Expr>) -> Laurent {
        Laurent {
            order: valuation + coefficients.len() as i64,
            valuation,
            coefficients,
        }
    }

    fn unknown(order: i64) -> Laurent {
        Laurent {
            valuation: order,
            coefficients: Vec::new(),
            order,
        }
    }

    /// The coefficient of `h^power` (zero outside the stored range below `order`).
    pub(crate) fn coefficient(&self, power: i64) -> Expr {
        if power < self.valuation || power >= self.order {
            return Expr::zero();
        }
        self.coefficients[(power - self.valuation) as usize]
    }

    fn constant(value: Expr, order: i64) -> Laurent {
        if order <= 0 {
            return Laurent::unknown(order);
        }
        let mut coefficients = vec![Expr::zero(); order as usize];
        coefficients[0] = value;
        Laurent::from_terms(0, coefficients)
    }

    fn truncate(mut self, order: i64) -> Laurent {
        if order < self.order {
            let keep = (order - self.valuation).max(0) as usize;
            self.coefficients.truncate(keep);
            self.order = order.max(self.valuation);
            if self.coefficients.is_empty() {
                self.valuation = self.order;
            }
        }
        self
    }
}

pub(crate) struct Expander {
    pub(crate) operation: &'static str,
    pub(crate) variable: Expr,
    pub(crate) point: ExpansionPoint,
}

/// Extra orders tried when cancellation or division loses precision.
const PADDINGS: [i64; 6] = [0, 2, 4, 8, 12, 20];

impl Expander {
    pub(crate) fn new(operation: &'static str, variable: Expr, point: ExpansionPoint) -> Expander {
        Expander {
            operation,
            variable,
            point,
        }
    }

    /// The series of `f` known at least up to `O(h^order)`, working with more terms where
    /// cancellation or division by a power of `h` needs them.
    pub(crate) fn expand_to_order(&self, f: Expr, order: i64) -> Result<Laurent, SeriesError> {
        for padding in PADDINGS {
            let mut memo = HashMap::new();
            let laurent = self.expand(f, order + padding, &mut memo)?;
            if laurent.order >= order {
                return Ok(laurent.truncate(order));
            }
        }
        Err(self.no_expansion(
            f,
            "too many leading terms cancel (the working order was exhausted)",
        ))
    }

    /// The leading term `(coefficient, power)` of `f`'s series, skipping coefficients that
    /// are proved zero; `None` if every coefficient up to the working limit vanishes.
    pub(crate) fn leading_term(&self, f: Expr) -> Result<Option<(Expr, i64)>, SeriesError> {
        let mut order = 4;
        while order <= 24 {
            let laurent = self.expand_to_order(f, order)?;
            for (index, &coefficient) in laurent.coefficients.iter().enumerate() {
                let coefficient = tidy(coefficient);
                if !self.vanishes(coefficient)? {
                    return Ok(Some((coefficient, laurent.valuation + index as i64)));
                }
            }
            order += 8;
        }
        Ok(None)
    }

    pub(crate) fn no_expansion(&self, expression: Expr, reason: &str) -> SeriesError {
        SeriesError::NoExpansion {
            operation: self.operation,
            expression: expression.to_input(),
            variable: self.variable.to_input(),
            point: self.point.describe(),
            reason: reason.to_string(),
        }
    }

    fn arithmetic(&self, error: impl fmt::Display) -> SeriesError {
        SeriesError::Arithmetic {
            operation: self.operation,
            message: error.to_string(),
        }
    }

    /// True if `coefficient` is proved zero, false if it is non-zero (proved or by a clearly
    /// non-zero sample); an error if only numeric evidence of zero exists.
    fn vanishes(&self, coefficient: Expr) -> Result<bool, SeriesError> {
        if coefficient.is_zero() {
            return Ok(true);
        }
        if coefficient.is_number() {
            return Ok(false);
        }
        match is_zero(coefficient) {
            ZeroTest::Proved(zero) => Ok(zero),
            ZeroTest::NumericallyNonzero { .. } => Ok(false),
            ZeroTest::NumericallyZero { .. } | ZeroTest::Unknown => {
                Err(SeriesError::UndecidedCoefficient {
                    operation: self.operation,
                    coefficient: coefficient.to_input(),
                })
            }
        }
    }

    /// Removes leading coefficients that are proved zero, so `valuation` is the true one.
    fn trim(&self, mut series: Laurent) -> Result<Laurent, SeriesError> {
        let mut skip = 0;
        while skip < series.coefficients.len() && self.vanishes(series.coefficients[skip])? {
            skip += 1;
        }
        series.coefficients.drain(..skip);
        series.valuation += skip as i64;
        Ok(series)
    }

    fn expand(
        &self,
        f: Expr,
        order: i64,
        memo: &mut HashMap<Expr, Laurent>,
    ) -> Result<Laurent, SeriesError> {
        if let Some(known) = memo.get(&f) {
            return Ok(known.clone());
        }
        let result = crate::stack::deep(|| self.expand_node(f, order, memo))?;
        memo.insert(f, result.clone());
        Ok(result)
    }

    fn expand_node(
        &self,
        f: Expr,
        order: i64,
        memo: &mut HashMap<Expr, Laurent>,
    ) -> Result<Laurent, SeriesError> {
        if f == self.variable {
            return Ok(match self.point {
                ExpansionPoint::Finite(a) | ExpansionPoint::Right(a) => {
                    let mut series = Laurent::constant(a, order.max(2));
                    series.coefficients[1] = Expr::one();
                    series.truncate(order)
                }
                ExpansionPoint::Left(a) => {
                    let mut series = Laurent::constant(a, order.max(2));
                    series.coefficients[1] = Expr::integer(-1);
                    series.truncate(order)
                }
                ExpansionPoint::PlusInfinity => Laurent::from_terms(-1, vec![Expr::one()])
                    .pad_to(order)
                    .truncate(order),
                ExpansionPoint::MinusInfinity => Laurent::from_terms(-1, vec![Expr::integer(-1)])
                    .pad_to(order)
                    .truncate(order),
            });
        }
        if !f.has(self.variable) {
            return Ok(Laurent::constant(f, order));
        }
        match f.view() {
            View::Number(_) | View::Symbol(_) => Ok(Laurent::constant(f, order)),
            View::Add { constant, terms } => {
                let mut total = Laurent::constant(Expr::number(constant.clone()), order);
                for term in terms {
                    let part = self.expand(term.rest, order, memo)?;
                    let scaled = self.scale(&part, term.coefficient)?;
                    total = self.add(&total, &scaled)?;
                }
                Ok(total)
            }
            View::Mul {
                coefficient,
                factors,
            } => {
                // Each factor is expanded with the others' valuations in mind: a factor
                // multiplied by h^v needs only `order − v` terms of its own.
                let mut parts = Vec::with_capacity(factors.len());
                for factor in factors {
                    let power = if factor.coefficient.is_one() {
                        factor.rest
                    } else {
                        crate::canonical::pow(factor.rest, factor.coefficient)
                            .map_err(|error| self.arithmetic(error))?
                    };
                    parts.push(self.trim(self.expand(power, order, memo)?)?);
                }
                let total_valuation: i64 = parts.iter().map(|part| part.valuation).sum();
                let mut product = Laurent::constant(Expr::number(coefficient.clone()), order);
                for (index, part) in parts.iter().enumerate() {
                    let others = total_valuation - part.valuation;
                    let needed = order - others;
                    let part = if part.order < needed {
                        let power = if factors[index].coefficient.is_one() {
                            factors[index].rest
                        } else {
                            crate::canonical::pow(factors[index].rest, factors[index].coefficient)
                                .map_err(|error| self.arithmetic(error))?
                        };
                        let mut fresh = HashMap::new();
                        self.trim(self.expand(power, needed, &mut fresh)?)?
                    } else {
                        part.clone()
                    };
                    product = self.mul(&product, &part)?;
                }
                Ok(product)
            }
            View::Pow { base, exponent } => self.expand_pow(f, base, exponent, order, memo),
            View::Function { kind, args } => self.expand_function(f, kind, args, order, memo),
            View::Applied { .. } => Err(self.no_expansion(
                f,
                "undefined functions of the expansion variable are not expanded",
            )),
        }
    }

    fn expand_pow(
        &self,
        f: Expr,
        base: Expr,
        exponent: Expr,
        order: i64,
        memo: &mut HashMap<Expr, Laurent>,
    ) -> Result<Laurent, SeriesError> {
        if exponent.has(self.variable) {
            // b^e = exp(e·log b).
            let rewritten = exp(exponent * log(base));
            return self.expand(rewritten, order, memo);
        }
        if let Some(n) = exponent.as_i64() {
            let mut base_series = self.trim(self.expand(base, order, memo)?)?;
            // A base whose leading terms cancel (x − sin x) needs more terms to show one.
            for extra in [4, 8, 16, 24] {
                if !base_series.coefficients.is_empty() {
                    break;
                }
                let mut fresh = HashMap::new();
                base_series = self.trim(self.expand(base, order + extra, &mut fresh)?)?;
            }
            if base_series.coefficients.is_empty() {
                return Err(self.no_expansion(base, "every computed coefficient vanishes"));
            }
            // Precision: a relative precision of r terms stays r terms under powers.
            let relative = base_series.order - base_series.valuation;
            let target_valuation = base_series.valuation * n;
            let base_series = if target_valuation + relative < order {
                // Ask for the missing relative terms beyond the order already reached.
                let extra = order - (target_valuation + relative);
                let mut fresh = HashMap::new();
                let finer =
                    self.trim(self.expand(base, base_series.order + extra, &mut fresh)?)?;
                if finer.coefficients.is_empty() {
                    base_series
                } else {
                    finer
                }
            } else {
                base_series
            };
            return self.power(&base_series, Expr::integer(n), n);
        }
        let base_series = self.trim(self.expand(base, order, memo)?)?;
        if base_series.valuation != 0 {
            // On a one-sided approach h > 0, so (c·h^v·(1 + w))^p = c^p·h^(v·p)·(1 + w)^p
            // for c > 0 whenever v·p is an integer.
            let one_sided = !matches!(self.point, ExpansionPoint::Finite(_));
            let shifted = exponent
                .as_rational()
                .map(|p| p * &Rational::from(base_series.valuation))
                .filter(|product| product.is_integer())
                .and_then(|product| Expr::rational(product).as_i64());
            let leading_positive = base_series
                .coefficients
                .first()
                .is_some_and(|&leading| sign_of(leading) == SignOutcome::Positive);
            if let (true, Some(shift), true) = (one_sided, shifted, leading_positive) {
                let mut unit = base_series.clone();
                unit.order -= unit.valuation;
                unit.valuation = 0;
                let mut result = self.power(&unit, exponent, 0)?;
                result.valuation += shift;
                result.order += shift;
                return Ok(result);
            }
            return Err(self.no_expansion(
                f,
                "a non-integer power of a quantity that vanishes or has a pole there is a branch point",
            ));
        }
        self.power(&base_series, exponent, 0)
    }

    fn expand_function(
        &self,
        f: Expr,
        kind: FunctionKind,
        args: &[Expr],
        order: i64,
        memo: &mut HashMap<Expr, Laurent>,
    ) -> Result<Laurent, SeriesError> {
        let argument = match args {
            [argument] => *argument,
            _ => {
                return Err(self.no_expansion(f, "two-argument functions are not expanded"));
            }
        };
        let inner = self.trim(self.expand(argument, order.max(1), memo)?)?;
        match kind {
            FunctionKind::Exp
            | FunctionKind::Sin
            | FunctionKind::Cos
            | FunctionKind::Tan
            | FunctionKind::Atan
            | FunctionKind::Sinh
            | FunctionKind::Cosh => {
                if inner.valuation < 0 {
                    return Err(self.no_expansion(
                        f,
                        "the argument has a pole there (an essential singularity)",
                    ));
                }
                let constant = inner.coefficient(0);
                let rest = self.without_constant(&inner);
                match kind {
                    FunctionKind::Exp => {
                        let unit = self.exp_of_small(&rest)?;
                        self.scale(&unit, exp(constant))
                    }
                    FunctionKind::Sinh | FunctionKind::Cosh => {
                        // With r the small rest, cosh(r) and sinh(r) from e^r and e^(−r),
                        // then the addition theorems about the constant c.
                        let half = Expr::rational(Rational::new(1, 2).unwrap_or_default());
                        let up = self.exp_of_small(&rest)?;
                        let down = self.exp_of_small(&self.scale(&rest, Expr::integer(-1))?)?;
                        let negative_down = self.scale(&down, Expr::integer(-1))?;
                        let cosh_small = self.scale(&self.add(&up, &down)?, half)?;
                        let sinh_small = self.scale(&self.add(&up, &negative_down)?, half)?;
                        let (first, second) = if kind == FunctionKind::Sinh {
                            (sinh(constant), cosh(constant))
                        } else {
                            (cosh(constant), sinh(constant))
                        };
                        self.add(
                            &self.scale(&cosh_small, first)?,
                            &self.scale(&sinh_small, second)?,
                        )
                    }
                    FunctionKind::Sin | FunctionKind::Cos | FunctionKind::Tan => {
                        let (sine, cosine) = self.sin_cos_of_small(&rest)?;
                        let sin_total = self.add(
                            &self.scale(&cosine, sin(constant))?,
                            &self.scale(&sine, cos(constant))?,
                        )?;
                        let cos_total = self.add(
                            &self.scale(&cosine, cos(constant))?,
                            &self.scale(&sine, -sin(constant))?,
                        )?;
                        match kind {
                            FunctionKind::Sin => Ok(sin_total),
                            FunctionKind::Cos => Ok(cos_total),
                            _ => {
                                let cos_total = self.trim(cos_total)?;
                                let inverse = self.inverse(&cos_total, f)?;
                                self.mul(&sin_total, &inverse)
                            }
                        }
                    }
                    _ => {
                        // atan(g) = atan(g₀) + ∫ g'/(1 + g²).
                        let derivative = derivative(&inner);
                        let one_plus_square = self.trim(self.add(
                            &Laurent::constant(Expr::one(), inner.order),
                            &self.mul(&inner, &inner)?,
                        )?)?;
                        let quotient =
                            self.mul(&derivative, &self.inverse(&one_plus_square, f)?)?;
                        let integral = integral(&quotient, f, self)?;
                        self.add(
                            &Laurent::constant(atan(constant), integral.order),
                            &integral,
                        )
                    }
                }
            }
            FunctionKind::Log => {
                if inner.valuation != 0 {
                    return Err(self.no_expansion(
                        f,
                        "the logarithm's argument vanishes or has a pole there (a logarithmic branch point)",
                    ));
                }
                let leading = inner.coefficient(0);
                // log(g) = log(g₀) + log(g/g₀), and log(1 + u) by b' = g'/g.
                let unit = self.scale(
                    &inner,
                    Expr::one()
                        .try_div(leading)
                        .map_err(|error| self.arithmetic(error))?,
                )?;
                let derivative = derivative(&unit);
                let quotient = self.mul(&derivative, &self.inverse(&unit, f)?)?;
                let integral = integral(&quotient, f, self)?;
                self.add(&Laurent::constant(log(leading), integral.order), &integral)
            }
            FunctionKind::Abs | FunctionKind::Sign | FunctionKind::Heaviside => {
                let leading = inner.coefficient(inner.valuation);
                // h > 0 on a one-sided approach, so the leading term decides the sign.
                let one_sided = !matches!(self.point, ExpansionPoint::Finite(_));
                let sign = if inner.valuation == 0 || one_sided {
                    sign_of(leading)
                } else {
                    SignOutcome::Unknown
                };
                let (positive, negative) = match sign {
                    SignOutcome::Positive => (true, false),
                    SignOutcome::Negative => (false, true),
                    _ => (false, false),
                };
                if !positive && !negative {
                    return Err(self.no_expansion(
                        f,
                        "the argument's sign near the point is not known (the function is not analytic there)",
                    ));
                }
                let factor = if positive { 1 } else { -1 };
                match kind {
                    FunctionKind::Abs => self.scale(&inner, Expr::integer(factor)),
                    FunctionKind::Sign => Ok(Laurent::constant(Expr::integer(factor), order)),
                    _ => Ok(Laurent::constant(
                        Expr::integer(if positive { 1 } else { 0 }),
                        order,
                    )),
                }
            }
            FunctionKind::Dirac => {
                let leading = inner.coefficient(inner.valuation);
                let one_sided = !matches!(self.point, ExpansionPoint::Finite(_));
                if (inner.valuation == 0 || one_sided)
                    && matches!(
                        sign_of(leading),
                        SignOutcome::Positive | SignOutcome::Negative
                    )
                {
                    Ok(Laurent::constant(Expr::zero(), order))
                } else {
                    Err(self.no_expansion(
                        f,
                        "the Dirac delta has no series where its argument vanishes",
                    ))
                }
            }
            FunctionKind::Atan2 => {
                Err(self.no_expansion(f, "two-argument functions are not expanded"))
            }
        }
    }

    fn without_constant(&self, series: &Laurent) -> Laurent {
        let mut rest = series.clone();
        if rest.valuation <= 0 && rest.order > 0 {
            let index = (-rest.valuation) as usize;
            rest.coefficients[index] = Expr::zero();
        }
        rest
    }

    fn arith<T>(&self, result: Result<T, crate::error::MathError>) -> Result<T, SeriesError> {
        result.map_err(|error| self.arithmetic(error))
    }

    fn scale(&self, series: &Laurent, factor: Expr) -> Result<Laurent, SeriesError> {
        let coefficients = series
            .coefficients
            .iter()
            .map(|&coefficient| self.arith(coefficient.try_mul(factor)))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Laurent {
            valuation: series.valuation,
            coefficients,
            order: series.order,
        })
    }

    fn add(&self, left: &Laurent, right: &Laurent) -> Result<Laurent, SeriesError> {
        let order = left.order.min(right.order);
        let valuation = left.valuation.min(right.valuation).min(order);
        let mut coefficients = Vec::with_capacity((order - valuation) as usize);
        for power in valuation..order {
            coefficients
                .push(self.arith(left.coefficient(power).try_add(right.coefficient(power)))?);
        }
        Ok(Laurent {
            valuation,
            coefficients,
            order,
        })
    }

    fn mul(&self, left: &Laurent, right: &Laurent) -> Result<Laurent, SeriesError> {
        let order = (left.order + right.valuation).min(right.order + left.valuation);
        let valuation = (left.valuation + right.valuation).min(order);
        let mut coefficients = Vec::with_capacity((order - valuation) as usize);
        for power in valuation..order {
            let mut products = Vec::new();
            for (index, &coefficient) in left.coefficients.iter().enumerate() {
                let left_power = left.valuation + index as i64;
                let right_power = power - left_power;
                if right_power < right.valuation {
                    break;
                }
                let other = right.coefficient(right_power);
                if !coefficient.is_zero() && !other.is_zero() {
                    products.push(self.arith(coefficient.try_mul(other))?);
                }
            }
            coefficients.push(tidy_sum(self, &products)?);
        }
        Ok(Laurent {
            valuation,
            coefficients,
            order,
        })
    }

    /// `1/series` for a trimmed series with a non-zero leading coefficient.
    fn inverse(&self, series: &Laurent, context: Expr) -> Result<Laurent, SeriesError> {
        if series.coefficients.is_empty() {
            return Err(self.no_expansion(context, "a divisor vanishes to every computed order"));
        }
        let leading = series.coefficients[0];
        let inverse_leading = self.arith(Expr::one().try_div(leading))?;
        let n_terms = series.coefficients.len();
        let mut result: Vec<Expr> = Vec::with_capacity(n_terms);
        result.push(inverse_leading);
        for n in 1..n_terms {
            let mut products = Vec::new();
            for k in 1..=n {
                let a = series.coefficients[k];
                if !a.is_zero() && !result[n - k].is_zero() {
                    products.push(self.arith(a.try_mul(result[n - k]))?);
                }
            }
            let sum = tidy_sum(self, &products)?;
            result.push(tidy(
                self.arith(
                    self.arith(sum.try_mul(inverse_leading))?
                        .try_mul(Expr::integer(-1)),
                )?,
            ));
        }
        Ok(Laurent::from_terms(-series.valuation, result))
    }

    /// `series^exponent` for a trimmed series: an integer power `n` (exponent the integer
    /// `n`) of any trimmed series, or any constant power of a series with valuation 0, by
    /// Miller's recurrence b_n = 1/(n a₀) Σ_{k=1..n} (k·p − n + k) a_k b_{n−k}.
    fn power(
        &self,
        series: &Laurent,
        exponent: Expr,
        integer: i64,
    ) -> Result<Laurent, SeriesError> {
        if series.coefficients.is_empty() {
            return Err(SeriesError::Arithmetic {
                operation: self.operation,
                message: "a power of a series with no known terms".to_string(),
            });
        }
        let leading = series.coefficients[0];
        let n_terms = series.coefficients.len();
        let mut result: Vec<Expr> = Vec::with_capacity(n_terms);
        result.push(self.arith(leading.try_pow(exponent))?);
        let inverse_leading = self.arith(Expr::one().try_div(leading))?;
        for n in 1..n_terms {
            let mut products = Vec::new();
            for k in 1..=n {
                let a = series.coefficients[k];
                if a.is_zero() || result[n - k].is_zero() {
                    continue;
                }
                let weight = self.arith(
                    Expr::integer(k as i64)
                        .try_mul(exponent)
                        .and_then(|value| value.try_add(Expr::integer(k as i64 - n as i64))),
                )?;
                products.push(
                    self.arith(
                        weight
                            .try_mul(a)
                            .and_then(|value| value.try_mul(result[n - k])),
                    )?,
                );
            }
            let sum = tidy_sum(self, &products)?;
            let scale = self.arith(inverse_leading.try_mul(Expr::rational(
                Rational::new(1, n as i64).unwrap_or_default(),
            )))?;
            result.push(tidy(self.arith(sum.try_mul(scale))?));
        }
        Ok(Laurent::from_terms(series.valuation * integer, result))
    }

    /// `exp(u)` for a series `u` with positive valuation: e' = u'·e.
    fn exp_of_small(&self, small: &Laurent) -> Result<Laurent, SeriesError> {
        let order = small.order.max(0);
        let mut result: Vec<Expr> = Vec::with_capacity(order as usize);
        if order == 0 {
            return Ok(Laurent::unknown(0));
        }
        result.push(Expr::one());
        for n in 1..order {
            let mut products = Vec::new();
            for k in 1..=n {
                let u = small.coefficient(k);
                let previous = result[(n - k) as usize];
                if !u.is_zero() && !previous.is_zero() {
                    products.push(
                        self.arith(
                            Expr::integer(k)
                                .try_mul(u)
                                .and_then(|value| value.try_mul(previous)),
                        )?,
                    );
                }
            }
            let sum = tidy_sum(self, &products)?;
            result.push(tidy(self.arith(sum.try_mul(Expr::rational(
                Rational::new(1, n).unwrap_or_default(),
            )))?));
        }
        Ok(Laurent::from_terms(0, result))
    }

    /// `(sin u, cos u)` for a series `u` with positive valuation: s' = u'·c, c' = −u'·s.
    fn sin_cos_of_small(&self, small: &Laurent) -> Result<(Laurent, Laurent), SeriesError> {
        let order = small.order.max(0);
        if order == 0 {
            return Ok((Laurent::unknown(0), Laurent::unknown(0)));
        }
        let mut sine: Vec<Expr> = vec![Expr::zero()];
        let mut cosine: Vec<Expr> = vec![Expr::one()];
        for n in 1..order {
            let mut sine_products = Vec::new();
            let mut cosine_products = Vec::new();
            for k in 1..=n {
                let u = small.coefficient(k);
                if u.is_zero() {
                    continue;
                }
                let weighted = self.arith(Expr::integer(k).try_mul(u))?;
                let previous_cosine = cosine[(n - k) as usize];
                let previous_sine = sine[(n - k) as usize];
                if !previous_cosine.is_zero() {
                    sine_products.push(self.arith(weighted.try_mul(previous_cosine))?);
                }
                if !previous_sine.is_zero() {
                    cosine_products.push(self.arith(weighted.try_mul(previous_sine))?);
                }
            }
            let inverse_n = Expr::rational(Rational::new(1, n).unwrap_or_default());
            sine.push(tidy(
                self.arith(tidy_sum(self, &sine_products)?.try_mul(inverse_n))?,
            ));
            cosine.push(tidy(
                self.arith(
                    tidy_sum(self, &cosine_products)?
                        .try_mul(self.arith(inverse_n.try_mul(Expr::integer(-1)))?),
                )?,
            ));
        }
        Ok((Laurent::from_terms(0, sine), Laurent::from_terms(0, cosine)))
    }
}

impl Laurent {
    fn pad_to(mut self, order: i64) -> Laurent {
        while self.order < order {
            self.coefficients.push(Expr::zero());
            self.order += 1;
        }
        self
    }
}

/// The term-by-term derivative in `h`.
fn derivative(series: &Laurent) -> Laurent {
    let mut coefficients = Vec::with_capacity(series.coefficients.len());
    for (index, &coefficient) in series.coefficients.iter().enumerate() {
        let power = series.valuation + index as i64;
        coefficients.push(coefficient * Expr::integer(power));
    }
    Laurent {
        valuation: series.valuation - 1,
        coefficients,
        order: series.order - 1,
    }
}

/// The antiderivative in `h` without constant term; a `1/h` term (a logarithm) is an error.
fn integral(series: &Laurent, context: Expr, expander: &Expander) -> Result<Laurent, SeriesError> {
    let mut coefficients = Vec::with_capacity(series.coefficients.len());
    for (index, &coefficient) in series.coefficients.iter().enumerate() {
        let power = series.valuation + index as i64;
        if power == -1 {
            if !expander.vanishes(tidy(coefficient))? {
                return Err(expander.no_expansion(context, "the series would need a logarithm"));
            }
            coefficients.push(Expr::zero());
            continue;
        }
        coefficients.push(coefficient / Expr::integer(power + 1));
    }
    let valuation = series.valuation + 1;
    let mut result = Laurent {
        valuation,
        coefficients,
        order: series.order + 1,
    };
    if result.valuation < 1 {
        // Drop the stored constant-term slot, which the constant of integration replaces.
        let index = (-result.valuation) as usize;
        if index < result.coefficients.len() {
            result.coefficients[index] = Expr::zero();
        }
    }
    Ok(result)
}

/// Expands a coefficient so like terms combine (a failure keeps the coefficient as it is,
/// which is the same value).
fn tidy(value: Expr) -> Expr {
    if value.is_number() {
        return value;
    }
    match value.expand() {
        Ok(expanded) if expanded.is_number() => expanded,
        Ok(expanded) => match simplify(expanded) {
            Ok(simplified) => simplified,
            Err(_) => expanded,
        },
        Err(_) => value,
    }
}

fn tidy_sum(expander: &Expander, terms: &[Expr]) -> Result<Expr, SeriesError> {
    let sum = expander.arith(crate::ops::try_sum(terms))?;
    Ok(if sum.is_number() {
        sum
    } else {
        sum.expand().unwrap_or(sum)
    })
}

/// Checks a finite-point expansion: derivatives agree at `a` exactly where `f` can be
/// evaluated there, otherwise the difference vanishes numerically like the remainder.
fn check_expansion(
    operation: &'static str,
    f: Expr,
    x: Expr,
    a: Expr,
    polynomial: Expr,
    laurent: &Laurent,
    order: i64,
) -> Result<SeriesCheck, SeriesError> {
    let failed = |reason: String| SeriesError::CheckFailed {
        operation,
        expression: f.to_input(),
        reason,
    };
    if laurent.valuation >= 0 {
        let mut exact = true;
        let mut derivative_of_f = f;
        let mut factorial = Expr::one();
        for k in 0..order {
            if k > 0 {
                factorial = factorial * Expr::integer(k);
                match diff_n(derivative_of_f, x, 1) {
                    Ok(next) => derivative_of_f = next,
                    Err(_) => {
                        exact = false;
                        break;
                    }
                }
            }
            let Ok(at_f) = derivative_of_f.subs(x, a) else {
                exact = false;
                break;
            };
            if has_float(at_f) {
                exact = false;
                break;
            }
            let at_expansion = tidy(laurent.coefficient(k)) * factorial;
            match is_zero(at_f - at_expansion) {
                ZeroTest::Proved(true) => {}
                ZeroTest::Proved(false) | ZeroTest::NumericallyNonzero { .. } => {
                    return Err(failed(format!(
                        "the derivative of order {k} at the point is {} for the expression and {} for the expansion",
                        at_f.to_input(),
                        at_expansion.to_input()
                    )));
                }
                _ => {
                    exact = false;
                    break;
                }
            }
        }
        if exact {
            return Ok(SeriesCheck::DerivativesAgree {
                n_derivatives: order as usize,
            });
        }
    }
    let values = sample_values(f + a, x);
    let a_value = a.eval_f64(&values).ok();
    a_value
        .and_then(|a_value| {
            numeric_remainder_check(f, x, polynomial, order, values, |h| a_value + h)
        })
        .ok_or_else(|| {
            failed(
                "the remainder did not vanish like the stated order at the sample points"
                    .to_string(),
            )
        })
}

fn check_at_infinity(
    operation: &'static str,
    f: Expr,
    x: Expr,
    polynomial: Expr,
    order: i64,
) -> Result<SeriesCheck, SeriesError> {
    let values = sample_values(f, x);
    numeric_remainder_check(f, x, polynomial, order, values, |h| 1.0 / h).ok_or_else(|| {
        SeriesError::CheckFailed {
            operation,
            expression: f.to_input(),
            reason: "the remainder did not vanish like the stated order at large x".to_string(),
        }
    })
}

fn has_float(value: Expr) -> bool {
    if let Some(number) = value.as_number() {
        return number.as_exact().is_none();
    }
    value.children().into_iter().any(has_float)
}

/// Evaluates `D(h) = |f − polynomial|` at h = 0.2, 0.1, 0.05 (other symbols at fixed sample
/// values): a remainder `O(h^order)` shrinks by about `2^order` per halving. Accepts when the
/// last halving shrinks it by at least `2^(order − 1/2)`, or when it is at rounding level.
/// Returns `None` otherwise, or when too few points can be evaluated.
fn numeric_remainder_check(
    f: Expr,
    x: Expr,
    polynomial: Expr,
    order: i64,
    mut values: HashMap<Expr, f64>,
    place: impl Fn(f64) -> f64,
) -> Option<SeriesCheck> {
    let mut differences = Vec::new();
    for h in [0.2, 0.1, 0.05] {
        values.insert(x, place(h));
        let (Ok(at_f), Ok(at_polynomial)) = (f.eval_f64(&values), polynomial.eval_f64(&values))
        else {
            return None;
        };
        let scale = at_f.abs().max(at_polynomial.abs()).max(1.0);
        differences.push((at_f - at_polynomial).abs() / scale);
    }
    let last = differences[2];
    let previous = differences[1];
    let shrinks = last * 2f64.powf(order as f64 - 0.5) <= previous;
    (last <= 1e-11 || shrinks).then_some(SeriesCheck::NumericRemainder { points: 3 })
}

/// Sample values for every free symbol of `f` other than `x`, respecting positivity.
pub(crate) fn sample_values(f: Expr, x: Expr) -> HashMap<Expr, f64> {
    let mut values = HashMap::new();
    for (index, symbol) in f.free_symbols().into_iter().enumerate() {
        if symbol == x {
            continue;
        }
        let value = 0.7 + 0.37 * index as f64;
        let signed = if sign_of(symbol) == SignOutcome::Negative {
            -value
        } else {
            value
        };
        values.insert(symbol, signed);
    }
    values
}

#[cfg(test)]
#[path = "series_tests.rs"]
mod tests;
