//! Symbolic integration: `integrate` (indefinite) and `integrate_definite`
//! for the classes of integrands listed below, and a precise error for
//! everything else.
//!
//! Invariant: an antiderivative returned from here differentiates back to
//! the integrand (as an identity of expressions, for generic values of the
//! other symbols: a parameter in a denominator such as `1/a` in
//! `∫ exp(a·x) = exp(a·x)/a` is assumed non-zero, as in MATLAB and SymPy).
//! Nothing is guessed: a term outside the supported classes is an
//! [`IntegrationError::Unsupported`] naming the term.
//!
//! # Supported integrands
//!
//! After expansion, the integrand is split into terms (linearity), and each
//! term must be one of:
//!
//! 1. **Exponential–trigonometric–polynomial**: `c · xⁿ · Π exp(uᵢ) ·
//!    Π sin/cos(vⱼ)^kⱼ` (`sinh` and `cosh` written as exponentials first; the
//!    result's shortest form gives them back) with `c` free of `x`, `n ≥ 0` an
//!    integer and all `uᵢ`, `vⱼ` linear in `x` (coefficients may be symbolic).
//!    The exponentials are merged into one `exp(αx + β)`, the trigonometric
//!    product is turned into a sum of single sines and cosines by the
//!    product-to-sum formulas,
//!    and each `xⁿ e^{αx+β} cos(ωx + φ)` (or `sin`) is integrated in closed
//!    form from `∫ xⁿ e^{zx} dx = e^{zx} Σₖ (−1)ᵏ n!/(n−k)! x^{n−k} / z^{k+1}`
//!    with `z = α + iω`, taking real and imaginary parts (repeated
//!    integration by parts done once in closed form; Gradshteyn and Ryzhik,
//!    *Table of Integrals, Series, and Products*, 2.321).
//! 2. **Rational in `x`**: all terms that are rational functions of `x` (with
//!    coefficients that may be rational functions of other symbols) are
//!    added into one fraction `P/Q`. Every factor of `Q` over Q that depends
//!    on `x` must have degree 1 or 2 in `x`. Then polynomial division,
//!    partial fractions and the classical integrals (`log` for linear
//!    factors, `log` and `atan` for quadratics,
//!    two `log`s for a quadratic whose `4ac − b²` is known to be negative,
//!    the reduction formula for powers of quadratics), all computed exactly
//!    over Q(parameters): see `partial_fractions.rs`.
//! 3. **Polynomial times a power of a logarithm**: `c · xⁿ · log(a·x + b)^k` with
//!    `k ≥ 1`, `a`, `b`, `c` free of `x`, and `n ≥ 0` an integer (any integer when
//!    `b = 0`), times `(a·x + b)ʲ` for any integer `j`.
//!    With `u = a·x + b`, `xⁿ = ((u − b)/a)ⁿ` is expanded by the binomial theorem
//!    and each `∫ uʲ log(u)^k du` is the reduction formula of repeated integration by parts,
//!    `∫ uʲ log(u)^k du = u^{j+1} Σᵢ₌₀ᵏ (−1)ⁱ k!/(k−i)! · log(u)^{k−i} / (j+1)^{i+1}`
//!    for `j ≠ −1` and `log(u)^{k+1}/(k+1)` for `j = −1` (Gradshteyn and Ryzhik, 2.722).
//!    The polynomial multiplying each power of the logarithm is expanded in `x`, and the
//!    constant term of the one without logarithm is dropped (a constant of integration).
//!    `xⁿ log(a·x + b)` with `n < 0` and `b ≠ 0` is a dilogarithm, not elementary, and is
//!    declined.
//! 4. **Polynomial times an arctangent**: `c · xⁿ · atan(a·x + b)` with `n ≥ 0`, by parts once:
//!    with `Q = c·x^{n+1}/(n+1)`, `∫ c·xⁿ atan(u) dx = Q·atan(u) − ∫ Q·a/(1 + u²) dx`, and the
//!    remaining integrand is rational (class 2).
//!
//! Definite integrals are `F(b) − F(a)` with `log|f|` in place of `log f`,
//! after checking (when neither limit has a free symbol) that no real root of a
//! denominator factor lies in the closed interval.

use symlab_poly::Rational;
use thiserror::Error;

use crate::canonical;
use crate::error::MathError;
use crate::expr::{Expr, FunctionKind, Node};
use crate::kernels::{KernelRing, SimplifyError};
use crate::partial_fractions::RationalIntegral;
use crate::rational_function::together;
use crate::simplify::simplify;
use crate::verify::Verified;

/// Why an integral could not be computed.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum IntegrationError {
    /// The variable of integration is not a symbol.
    #[error("cannot integrate with respect to `{expression}`: it is not a symbol")]
    NotAVariable {
        /// The offending variable, in input form.
        expression: String,
    },
    /// A term of the integrand is outside what `integrate` supports.
    #[error(
        "integrate: the term `{term}` is outside what is supported ({reason}); supported are sums of \
         products of polynomials, exp and sin/cos of linear arguments, rational functions whose \
         denominators factor over Q into factors of degree 1 and 2 in the variable, and polynomials \
         times powers of log(a*x + b) or times atan(a*x + b)"
    )]
    Unsupported {
        /// The term, in input form.
        term: String,
        /// Why it is not supported.
        reason: String,
    },
    /// A definite integral whose interval contains the zero of a logarithm's argument.
    #[error(
        "integrate_definite: the argument `{argument}` of a logarithm in the integrand vanishes in the interval, so the integral is improper"
    )]
    LogarithmSingularInInterval {
        /// The logarithm's argument, in input form.
        argument: String,
    },
    /// A definite integral whose interval contains a pole of the integrand.
    #[error(
        "integrate_definite: the denominator factor `{factor}` vanishes in the interval, so the integral diverges or is improper"
    )]
    PoleInInterval {
        /// The factor of the denominator, in input form.
        factor: String,
    },
    /// A limit of a definite integral is a constant without a finite real value, so whether
    /// the interval holds a pole cannot be decided.
    #[error(
        "integrate_definite: the limit `{limit}` has no finite real value, so the interval cannot be checked for poles"
    )]
    LimitNotReal {
        /// The limit, in input form.
        limit: String,
    },
    /// The rational normal form could not be computed.
    #[error(transparent)]
    Simplify(#[from] SimplifyError),
    /// Arithmetic failed while building the result.
    #[error(transparent)]
    Math(#[from] MathError),
    /// The result did not pass its check (the derivative of the antiderivative is not the
    /// integrand): a fault of the engine, reported instead of a doubtful answer.
    #[error("{operation}: the result could not be confirmed, so none is given: {detail}")]
    Unverified {
        /// The operation, `integrate` or `integrate_definite`.
        operation: &'static str,
        /// What the check found.
        detail: String,
    },
}

/// An antiderivative of `value` with respect to the symbol `variable` (no
/// constant of integration is added).
///
/// ```
/// use symlab_cas::{cos, diff, exp, integrate, is_zero, sin, sym, ZeroTest};
/// let x = sym("x");
/// assert_eq!(integrate(x.pow(2), x).unwrap(), x.pow(3) / 3);
/// assert_eq!(integrate(cos(2 * x), x).unwrap(), sin(2 * x) / 2);
/// let f = x * exp(x) * sin(x);
/// let antiderivative = integrate(f, x).unwrap();
/// assert_eq!(is_zero(diff(antiderivative, x).unwrap() - f), ZeroTest::Proved(true));
/// assert!(integrate(exp(x.pow(2)), x).unwrap_err().to_string().contains("exp(x^2)"));
/// ```
pub fn integrate(value: Expr, variable: Expr) -> Result<Expr, IntegrationError> {
    Ok(integrate_verified(value, variable)?.value)
}

/// An antiderivative of `value` with the check it passed: its derivative minus the integrand
/// reduces to 0 (or, where the rational normal form does not decide it, is 0 at sample
/// points). A result that fails is [`IntegrationError::Unverified`]. The antiderivative is
/// returned in its [`shortest_form`](crate::shortest_form::shortest_form) when that passes
/// the check exactly (`x²·(2·log(x) − 1)/4` for `∫ x·log(x) dx`), else as computed.
///
/// ```
/// use symlab_cas::{integrate_verified, sym};
/// let x = sym("x");
/// let antiderivative = integrate_verified(x.pow(2), x).unwrap();
/// assert_eq!(antiderivative.value, x.pow(3) / 3);
/// assert_eq!(antiderivative.check.to_string(), "checked: d/dx ∫f dx = f exactly");
/// ```
pub fn integrate_verified(value: Expr, variable: Expr) -> Result<Verified<Expr>, IntegrationError> {
    let antiderivative = integrate_unverified(value, variable)?;
    // The shortest form, e.g. exponential pairs back as the sinh and cosh they came from.
    let shorter = crate::shortest_form::shortest_form(antiderivative).unwrap_or(antiderivative);
    crate::verify::checked_preferring(antiderivative, shorter, |candidate| {
        crate::verify::check_antiderivative(value, candidate, variable).map_err(|mismatch| {
            IntegrationError::Unverified {
                operation: "integrate",
                detail: mismatch.detail,
            }
        })
    })
}

/// The antiderivative, unchecked.
fn integrate_unverified(value: Expr, variable: Expr) -> Result<Expr, IntegrationError> {
    Integrator::new(variable, LogStyle::Plain)?.integrate(value)
}

/// The definite integral of `value` for `variable` from `lower` to `upper`,
/// `F(upper) − F(lower)` simplified, with `log|f|` for the logarithms of an
/// antiderivative `F`. When neither limit has a free symbol (numbers, e, π, …), an
/// interval containing a real root of a denominator factor is
/// [`IntegrationError::PoleInInterval`]; with symbolic limits the interval is assumed to
/// contain no pole.
///
/// ```
/// use symlab_cas::{exp, integrate_definite, sym, Expr};
/// let x = sym("x");
/// assert_eq!(integrate_definite(x * exp(x), x, Expr::zero(), Expr::one()).unwrap(), Expr::one());
/// assert!(integrate_definite(1 / x, x, Expr::integer(-1), Expr::one()).is_err());
/// ```
pub fn integrate_definite(
    value: Expr,
    variable: Expr,
    lower: Expr,
    upper: Expr,
) -> Result<Expr, IntegrationError> {
    Ok(integrate_definite_verified(value, variable, lower, upper)?.value)
}

/// The definite integral with the check it passed: the antiderivative it is built from
/// (with `log|f|`) differentiates back to the integrand.
pub fn integrate_definite_verified(
    value: Expr,
    variable: Expr,
    lower: Expr,
    upper: Expr,
) -> Result<Verified<Expr>, IntegrationError> {
    let (antiderivative, definite) = integrate_definite_unverified(value, variable, lower, upper)?;
    let check = crate::verify::check_antiderivative(value, antiderivative, variable).map_err(
        |mismatch| IntegrationError::Unverified {
            operation: "integrate_definite",
            detail: mismatch.detail,
        },
    )?;
    Ok(Verified {
        value: definite,
        check,
    })
}

/// The antiderivative (with `log|f|`) and the definite integral built from it, unchecked.
fn integrate_definite_unverified(
    value: Expr,
    variable: Expr,
    lower: Expr,
    upper: Expr,
) -> Result<(Expr, Expr), IntegrationError> {
    let mut integrator = Integrator::new(variable, LogStyle::Absolute)?;
    integrator.interval = numeric_interval(lower, upper)?;
    let antiderivative = integrator.integrate(value)?;
    let at_upper = antiderivative.subs(variable, upper)?;
    let at_lower = antiderivative.subs(variable, lower)?;
    let definite = simplify(canonical::sub(at_upper, at_lower)?)?;
    Ok((antiderivative, definite))
}

/// The interval between two limits without free symbols (numbers, or constants such as e
/// and π, evaluated in f64), to be checked for poles; `None` when a limit has a free symbol.
/// A constant limit without a real value is [`IntegrationError::LimitNotReal`].
fn numeric_interval(lower: Expr, upper: Expr) -> Result<Option<(f64, f64)>, IntegrationError> {
    if !lower.free_symbols().is_empty() || !upper.free_symbols().is_empty() {
        return Ok(None);
    }
    let empty = std::collections::HashMap::new();
    let value_of = |limit: Expr| {
        limit
            .eval_f64(&empty)
            .ok()
            .filter(|value| value.is_finite())
            .ok_or_else(|| IntegrationError::LimitNotReal {
                limit: crate::print::print_input(limit),
            })
    };
    let (a, b) = (value_of(lower)?, value_of(upper)?);
    Ok(Some((a.min(b), a.max(b))))
}

/// How logarithms are written in an antiderivative.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum LogStyle {
    /// `log(f)`, the usual indefinite form (valid where `f > 0`, and as a
    /// complex antiderivative everywhere).
    Plain,
    /// `log(|f|)`, the real antiderivative used for definite integrals.
    Absolute,
}

struct Integrator {
    variable: Expr,
    log_style: LogStyle,
    /// For definite integrals with numeric limits: the interval to check
    /// for poles.
    interval: Option<(f64, f64)>,
}

/// A coefficient times a single sine or cosine (`Some((kind, argument))`)
/// or times 1 (`None`).
type TrigTerm = (Expr, Option<(FunctionKind, Expr)>);

/// One term `coefficient · xⁿ · exp(α x + β) · trig` of class 1.
struct ExponentialTerm {
    coefficient: Expr,
    power: u32,
    exponential_slope: Expr,
    exponential_intercept: Expr,
    trig_factors: Vec<(FunctionKind, Expr)>,
}

impl Integrator {
    fn new(variable: Expr, log_style: LogStyle) -> Result<Integrator, IntegrationError> {
        if !matches!(variable.node(), Node::Symbol(_)) {
            return Err(IntegrationError::NotAVariable {
                expression: crate::print::print_input(variable),
            });
        }
        Ok(Integrator {
            variable,
            log_style,
            interval: None,
        })
    }

    fn unsupported(&self, term: Expr, reason: impl Into<String>) -> IntegrationError {
        IntegrationError::Unsupported {
            term: crate::print::print_input(term),
            reason: reason.into(),
        }
    }

    fn integrate(&self, value: Expr) -> Result<Expr, IntegrationError> {
        // sinh and cosh are integrated as the exponentials they are (class 1).
        let value = crate::rewrite::hyperbolic_as_exponentials(value)?;
        let expanded = value.expand()?;
        let mut results = Vec::new();
        let mut rational_terms = Vec::new();
        let mut logarithmic_terms = Vec::new();
        for term in sum_terms(expanded)? {
            if !term.has(self.variable) {
                results.push(canonical::mul(&[term, self.variable])?);
            } else if let Some(parsed) = self.exponential_term(term)? {
                results.push(self.integrate_exponential_term(parsed)?);
            } else if let Some(parsed) = self.logarithmic_term(term)? {
                logarithmic_terms.push((term, parsed));
            } else if let Some((integrated_part, remaining_integrand)) =
                self.arctangent_term(term)?
            {
                results.push(integrated_part);
                rational_terms.push(remaining_integrand);
            } else if self.is_rational_in_variable(term)? {
                rational_terms.push(term);
            } else {
                return Err(self.unsupported(term, self.reason_for(term)));
            }
        }
        if !logarithmic_terms.is_empty() {
            results.push(self.integrate_logarithmic_terms(logarithmic_terms)?);
        }
        if !rational_terms.is_empty() {
            results.push(self.integrate_rational(canonical::add(&rational_terms)?)?);
        }
        Ok(canonical::add(&results)?)
    }

    /// A short explanation naming the innermost unsupported part.
    fn reason_for(&self, term: Expr) -> String {
        for factor in product_factors(term) {
            let (base, exponent) = factor;
            if !base.has(self.variable) && !exponent.has(self.variable) {
                continue;
            }
            if base.has(self.variable) && !exponent.as_rational().is_some_and(Rational::is_integer)
            {
                return "a power of the variable with a non-integer exponent is not supported"
                    .to_string();
            }
            if exponent.has(self.variable)
                && !matches!(base.node(), Node::Function(FunctionKind::Exp, _))
            {
                return format!(
                    "the exponent of `{}` depends on the variable",
                    crate::print::print_input(canonical::pow(base, exponent).unwrap_or(base))
                );
            }
            if let Node::Function(kind, args) = base.node() {
                if *kind == FunctionKind::Atan {
                    return "an arctangent is supported only as atan(a*x + b) times a polynomial"
                        .to_string();
                }
                if *kind == FunctionKind::Log {
                    return "a logarithm is supported only as a power of log(a*x + b) times a \
                            polynomial and a power of a*x + b"
                        .to_string();
                }
                if matches!(
                    kind,
                    FunctionKind::Sin | FunctionKind::Cos | FunctionKind::Exp
                ) {
                    if self.linear(args[0]).ok().flatten().is_none() {
                        return format!(
                            "the argument of {} is not linear in the variable",
                            kind.name()
                        );
                    }
                    return format!(
                        "{} of a linear argument times a rational function is not supported",
                        kind.name()
                    );
                }
                return format!(
                    "the function {} of the variable is not supported",
                    kind.name()
                );
            }
        }
        "it is neither of the supported classes".to_string()
    }

    /// `argument = slope · x + intercept` with both free of `x`, or `None`.
    fn linear(&self, argument: Expr) -> Result<Option<(Expr, Expr)>, IntegrationError> {
        let expanded = argument.expand()?;
        if expanded
            .degree(self.variable)?
            .is_none_or(|degree| degree > 1)
        {
            return Ok(None);
        }
        let slope = expanded.coeff(self.variable, 1)?;
        let intercept = expanded.coeff(self.variable, 0)?;
        if slope.has(self.variable) || intercept.has(self.variable) {
            return Ok(None);
        }
        let rebuilt = canonical::add(&[canonical::mul(&[slope, self.variable])?, intercept])?;
        if canonical::sub(rebuilt, expanded)?.expand()?.is_zero() {
            Ok(Some((slope, intercept)))
        } else {
            Ok(None)
        }
    }

    /// Parses a term of class 1, or `None` if it is not of that form.
    fn exponential_term(&self, term: Expr) -> Result<Option<ExponentialTerm>, IntegrationError> {
        let mut parsed = ExponentialTerm {
            coefficient: Expr::one(),
            power: 0,
            exponential_slope: Expr::zero(),
            exponential_intercept: Expr::zero(),
            trig_factors: Vec::new(),
        };
        let mut constant_factors = Vec::new();
        let mut slopes = Vec::new();
        let mut intercepts = Vec::new();
        for (base, exponent) in product_factors(term) {
            if !base.has(self.variable) && !exponent.has(self.variable) {
                constant_factors.push(canonical::pow(base, exponent)?);
                continue;
            }
            if exponent.has(self.variable) {
                return Ok(None);
            }
            let Some(integer_exponent) = exponent.as_i64() else {
                return Ok(None);
            };
            if base == self.variable {
                match u32::try_from(integer_exponent) {
                    Ok(power) => parsed.power += power,
                    Err(_) => return Ok(None),
                }
                continue;
            }
            let Node::Function(kind, args) = base.node() else {
                return Ok(None);
            };
            let Some((slope, intercept)) = self.linear(args[0])? else {
                return Ok(None);
            };
            match kind {
                FunctionKind::Exp => {
                    let multiple = Expr::integer(integer_exponent);
                    slopes.push(canonical::mul(&[multiple, slope])?);
                    intercepts.push(canonical::mul(&[multiple, intercept])?);
                }
                FunctionKind::Sin | FunctionKind::Cos if (1..=64).contains(&integer_exponent) => {
                    for _ in 0..integer_exponent {
                        parsed.trig_factors.push((*kind, args[0]));
                    }
                }
                _ => return Ok(None),
            }
        }
        parsed.coefficient = canonical::mul(&constant_factors)?;
        parsed.exponential_slope = canonical::add(&slopes)?;
        parsed.exponential_intercept = canonical::add(&intercepts)?;
        Ok(Some(parsed))
    }

    /// Integrates one class-1 term: product-to-sum, then the closed form.
    fn integrate_exponential_term(&self, term: ExponentialTerm) -> Result<Expr, IntegrationError> {
        let mut results = Vec::new();
        for (coefficient, trig) in product_to_sum(&term.trig_factors, self.variable)? {
            let (kind, slope, intercept) = match trig {
                None => (None, Expr::zero(), Expr::zero()),
                Some((kind, argument)) => {
                    let Some((slope, intercept)) = self.linear(argument)? else {
                        return Err(
                            self.unsupported(argument, "a trigonometric argument is not linear")
                        );
                    };
                    (Some(kind), slope, intercept)
                }
            };
            let integral =
                self.closed_form(term.power, term.exponential_slope, slope, kind, intercept)?;
            results.push(canonical::mul(&[coefficient, integral])?);
        }
        let exponential = canonical::function(
            FunctionKind::Exp,
            &[canonical::add(&[
                canonical::mul(&[term.exponential_slope, self.variable])?,
                term.exponential_intercept,
            ])?],
        )?;
        Ok(canonical::mul(&[
            term.coefficient,
            exponential,
            canonical::add(&results)?,
        ])?)
    }

    /// `∫ xⁿ e^{αx} f(ωx + φ) dx / e^{αx}` for `f` = cos, sin or 1 (see the
    /// module documentation).
    fn closed_form(
        &self,
        power: u32,
        alpha: Expr,
        omega: Expr,
        kind: Option<FunctionKind>,
        phi: Expr,
    ) -> Result<Expr, IntegrationError> {
        let x = self.variable;
        let angle = canonical::add(&[canonical::mul(&[omega, x])?, phi])?;
        let trig_value = |kind: FunctionKind| canonical::function(kind, &[angle]);
        if alpha.is_zero() && omega.is_zero() {
            let constant = match kind {
                None => Expr::one(),
                Some(kind) => trig_value(kind)?,
            };
            let raised = canonical::pow(x, Expr::integer(i64::from(power) + 1))?;
            return Ok(canonical::mul(&[
                constant,
                raised,
                Expr::rational(
                    Rational::new(1, i64::from(power) + 1).unwrap_or_else(Rational::one),
                ),
            ])?);
        }
        // conj(z)^(k+1) / |z|^(2(k+1)), z = α + iω.
        let modulus_squared = canonical::add(&[
            canonical::pow(alpha, Expr::integer(2))?,
            canonical::pow(omega, Expr::integer(2))?,
        ])?;
        let conjugate = (alpha, canonical::neg(omega)?);
        let mut conjugate_power = (Expr::one(), Expr::zero());
        let mut real_sum = Vec::new();
        let mut imaginary_sum = Vec::new();
        let mut falling_factorial = Rational::one();
        for k in 0..=power {
            conjugate_power = complex_multiply(conjugate_power, conjugate)?;
            let sign = if k % 2 == 0 {
                Rational::one()
            } else {
                -Rational::one()
            };
            let numeric = &sign * &falling_factorial;
            let denominator = canonical::pow(modulus_squared, Expr::integer(-(i64::from(k) + 1)))?;
            let monomial = canonical::pow(x, Expr::integer(i64::from(power - k)))?;
            let scale = canonical::mul(&[Expr::rational(numeric), monomial, denominator])?;
            real_sum.push(canonical::mul(&[scale, conjugate_power.0])?);
            imaginary_sum.push(canonical::mul(&[scale, conjugate_power.1])?);
            falling_factorial = &falling_factorial * &Rational::from(power - k);
        }
        let real_part = together(canonical::add(&real_sum)?)?;
        let imaginary_part = together(canonical::add(&imaginary_sum)?)?;
        let bracket = match kind {
            None => real_part,
            Some(FunctionKind::Cos) => canonical::sub(
                canonical::mul(&[trig_value(FunctionKind::Cos)?, real_part])?,
                canonical::mul(&[trig_value(FunctionKind::Sin)?, imaginary_part])?,
            )?,
            Some(_) => canonical::add(&[
                canonical::mul(&[trig_value(FunctionKind::Sin)?, real_part])?,
                canonical::mul(&[trig_value(FunctionKind::Cos)?, imaginary_part])?,
            ])?,
        };
        Ok(together(bracket)?)
    }

    /// True if every kernel of `term` other than the variable is free of it.
    fn is_rational_in_variable(&self, term: Expr) -> Result<bool, IntegrationError> {
        let (ring, _) = KernelRing::from_exprs(&[term])?;
        Ok(ring
            .kernels()
            .iter()
            .all(|&kernel| kernel == self.variable || !kernel.has(self.variable)))
    }

    /// Integrates a rational function of the variable (class 2, see
    /// `partial_fractions.rs`).
    fn integrate_rational(&self, value: Expr) -> Result<Expr, IntegrationError> {
        let normal_form = together(value)?;
        let (ring, fractions) = KernelRing::from_exprs(&[normal_form])?;
        let fraction = fractions
            .into_iter()
            .next()
            .unwrap_or_else(|| unreachable!("one expression gives one fraction"))
            .normalised();
        let Some(variable_index) = ring.index_of(self.variable) else {
            return Ok(canonical::mul(&[normal_form, self.variable])?);
        };
        RationalIntegral {
            ring: &ring,
            variable: self.variable,
            variable_index,
            absolute_logs: self.log_style == LogStyle::Absolute,
            interval: self.interval,
        }
        .integrate(&fraction, normal_form)
    }
}

/// One term `coefficient · xⁿ · uʲ · log(u)^k` of class 3, `u = slope·x + intercept`.
struct LogarithmicTerm {
    coefficient: Expr,
    power: i64,
    argument_power: i64,
    argument: Expr,
    slope: Expr,
    intercept: Expr,
    log_power: u32,
}

impl Integrator {
    /// Parses a term of class 3, or `None` if it is not of that form.
    fn logarithmic_term(&self, term: Expr) -> Result<Option<LogarithmicTerm>, IntegrationError> {
        let mut constant_factors = Vec::new();
        let mut power = 0i64;
        let mut logarithm: Option<(Expr, u32)> = None;
        // Powers of other bases, allowed only when the base is the logarithm's argument.
        let mut argument_powers: Vec<(Expr, i64)> = Vec::new();
        for (base, exponent) in product_factors(term) {
            if !base.has(self.variable) && !exponent.has(self.variable) {
                constant_factors.push(canonical::pow(base, exponent)?);
                continue;
            }
            let Some(integer_exponent) = exponent.as_i64() else {
                return Ok(None);
            };
            if base == self.variable {
                power = match power.checked_add(integer_exponent) {
                    Some(sum) if sum.abs() <= 64 => sum,
                    _ => return Ok(None),
                };
                continue;
            }
            let Node::Function(FunctionKind::Log, args) = base.node() else {
                if !(-64..=64).contains(&integer_exponent) {
                    return Ok(None);
                }
                argument_powers.push((base, integer_exponent));
                continue;
            };
            let Ok(log_power) = u32::try_from(integer_exponent) else {
                return Ok(None);
            };
            logarithm = match logarithm {
                None => Some((args[0], log_power)),
                Some((argument, earlier)) if argument == args[0] => {
                    Some((argument, earlier + log_power))
                }
                Some(_) => return Ok(None),
            };
        }
        let Some((argument, log_power)) = logarithm else {
            return Ok(None);
        };
        if !(1..=64).contains(&log_power) {
            return Ok(None);
        }
        let mut argument_power = 0i64;
        for (base, exponent) in argument_powers {
            if base != argument {
                return Ok(None);
            }
            argument_power += exponent;
        }
        let Some((slope, intercept)) = self.linear(argument)? else {
            return Ok(None);
        };
        Ok(Some(LogarithmicTerm {
            coefficient: canonical::mul(&constant_factors)?,
            power,
            argument_power,
            argument,
            slope,
            intercept,
            log_power,
        }))
    }

    /// A class-4 term `c · xⁿ · atan(a·x + b)` integrated by parts: `Q·atan(u)` and the
    /// rational integrand `−Q·a/(1 + u²)` still to integrate, or `None` if the term is not of
    /// that form.
    fn arctangent_term(&self, term: Expr) -> Result<Option<(Expr, Expr)>, IntegrationError> {
        let mut constant_factors = Vec::new();
        let mut power = 0i64;
        let mut arctangent = None;
        for (base, exponent) in product_factors(term) {
            if !base.has(self.variable) && !exponent.has(self.variable) {
                constant_factors.push(canonical::pow(base, exponent)?);
                continue;
            }
            let Some(integer_exponent) = exponent.as_i64() else {
                return Ok(None);
            };
            if base == self.variable && (0..=64).contains(&integer_exponent) {
                power += integer_exponent;
                continue;
            }
            match base.node() {
                Node::Function(FunctionKind::Atan, args)
                    if integer_exponent == 1 && arctangent.is_none() =>
                {
                    arctangent = Some((base, args[0]));
                }
                _ => return Ok(None),
            }
        }
        let Some((arctangent, argument)) = arctangent else {
            return Ok(None);
        };
        if power > 64 {
            return Ok(None);
        }
        let Some((slope, _)) = self.linear(argument)? else {
            return Ok(None);
        };
        let antiderivative_of_polynomial = canonical::mul(&[
            canonical::mul(&constant_factors)?,
            canonical::pow(self.variable, Expr::integer(power + 1))?,
            Expr::rational(Rational::new(1, power + 1).unwrap_or_else(Rational::one)),
        ])?;
        let derivative_of_arctangent = canonical::mul(&[
            slope,
            canonical::pow(
                canonical::add(&[Expr::one(), canonical::pow(argument, Expr::integer(2))?])?,
                Expr::integer(-1),
            )?,
        ])?;
        Ok(Some((
            canonical::mul(&[antiderivative_of_polynomial, arctangent])?,
            canonical::neg(canonical::mul(&[
                antiderivative_of_polynomial,
                derivative_of_arctangent,
            ])?)?,
        )))
    }

    /// Integrates class-3 terms, collecting those with the same logarithm: one polynomial
    /// in the variable for each power of each logarithm.
    fn integrate_logarithmic_terms(
        &self,
        terms: Vec<(Expr, LogarithmicTerm)>,
    ) -> Result<Expr, IntegrationError> {
        // (argument, intercept, the parts multiplying log(argument)^m indexed by m).
        let mut groups: Vec<(Expr, Expr, Vec<Vec<Expr>>)> = Vec::new();
        for (term, parsed) in terms {
            let (argument, intercept) = (parsed.argument, parsed.intercept);
            let parts = self.integrate_logarithmic_term(term, parsed)?;
            let index = match groups.iter().position(|group| group.0 == argument) {
                Some(index) => index,
                None => {
                    groups.push((argument, intercept, Vec::new()));
                    groups.len() - 1
                }
            };
            let group = &mut groups[index].2;
            if group.len() < parts.len() {
                group.resize(parts.len(), Vec::new());
            }
            for (m, part) in parts.into_iter().enumerate() {
                group[m].push(part);
            }
        }
        let mut results = Vec::new();
        for (argument, intercept, parts) in groups {
            let logarithm = canonical::function(FunctionKind::Log, &[argument])?;
            for (m, part) in parts.into_iter().enumerate() {
                let mut polynomial = canonical::add(&part)?.expand()?;
                if m == 0 && !intercept.is_zero() {
                    polynomial = canonical::sub(polynomial, polynomial.coeff(self.variable, 0)?)?;
                }
                let log_factor = canonical::pow(logarithm, Expr::integer(m as i64))?;
                results.push(canonical::mul(&[polynomial, log_factor])?);
            }
        }
        Ok(canonical::add(&results)?)
    }

    /// Integrates one class-3 term by the reduction formula (see the module documentation):
    /// the parts multiplying `log(u)^m`, indexed by `m`, before expansion.
    fn integrate_logarithmic_term(
        &self,
        term: Expr,
        parsed: LogarithmicTerm,
    ) -> Result<Vec<Expr>, IntegrationError> {
        let LogarithmicTerm {
            coefficient,
            power,
            argument_power,
            argument,
            slope,
            intercept,
            log_power,
        } = parsed;
        if let (Some((low, high)), Some(a), Some(b)) =
            (self.interval, slope.as_number(), intercept.as_number())
        {
            let root = -b.to_f64() / a.to_f64();
            if (low..=high).contains(&root) {
                return Err(IntegrationError::LogarithmSingularInInterval {
                    argument: crate::print::print_input(argument),
                });
            }
        }
        // xⁿ = Σⱼ weightⱼ · uʲ with u = a·x + b (and dx = du/a).
        let scale = canonical::pow(slope, Expr::integer(-(power + 1)))?;
        let mut pieces: Vec<(i64, Expr)> = Vec::new();
        if intercept.is_zero() {
            pieces.push((power, scale));
        } else if power < 0 {
            return Err(self.unsupported(
                term,
                "a negative power of the variable times the logarithm of a shifted argument has \
                 no elementary antiderivative (it is a dilogarithm)",
            ));
        } else {
            let negated_intercept = canonical::neg(intercept)?;
            let mut binomial = Rational::one();
            for j in (0..=power).rev() {
                let shift = canonical::pow(negated_intercept, Expr::integer(power - j))?;
                pieces.push((
                    j,
                    canonical::mul(&[Expr::rational(binomial.clone()), shift, scale])?,
                ));
                // binomial(n, j − 1) = binomial(n, j) · j / (n − j + 1).
                binomial = &(&binomial * &Rational::from(j))
                    * &Rational::new(1, power - j + 1).unwrap_or_else(Rational::one);
            }
        }
        // The factor u^{argument_power} shifts every power of u.
        for piece in &mut pieces {
            piece.0 += argument_power;
        }
        let log_power = i64::from(log_power);
        let mut results = Vec::new();
        for m in 0..=log_power + 1 {
            let mut polynomial = Vec::new();
            for (j, weight) in &pieces {
                let numeric = if *j == -1 {
                    if m != log_power + 1 {
                        continue;
                    }
                    Rational::new(1, log_power + 1).unwrap_or_else(Rational::one)
                } else {
                    if m > log_power {
                        continue;
                    }
                    // (−1)ⁱ k!/m! / (j+1)^{i+1} with i = k − m.
                    let i = log_power - m;
                    let mut value = Rational::new(1, j + 1)
                        .and_then(|reciprocal| reciprocal.pow(i + 1))
                        .unwrap_or_else(Rational::one);
                    for factor in m + 1..=log_power {
                        value = &value * &Rational::from(factor);
                    }
                    if i % 2 == 1 {
                        value = -value;
                    }
                    value
                };
                let raised = canonical::pow(argument, Expr::integer(j + 1))?;
                polynomial.push(canonical::mul(&[Expr::rational(numeric), *weight, raised])?);
            }
            results.push(canonical::mul(&[
                coefficient,
                canonical::add(&polynomial)?,
            ])?);
        }
        Ok(results)
    }
}

/// `(a + ib)(c + id)` for expressions, expanded.
pub(crate) fn complex_multiply(
    left: (Expr, Expr),
    right: (Expr, Expr),
) -> Result<(Expr, Expr), MathError> {
    let real = canonical::sub(
        canonical::mul(&[left.0, right.0])?,
        canonical::mul(&[left.1, right.1])?,
    )?;
    let imaginary = canonical::add(&[
        canonical::mul(&[left.0, right.1])?,
        canonical::mul(&[left.1, right.0])?,
    ])?;
    Ok((real.expand()?, imaginary.expand()?))
}

/// The terms of a sum (its constant included), or the value itself.
fn sum_terms(value: Expr) -> Result<Vec<Expr>, MathError> {
    match value.node() {
        Node::Add(seq) => {
            let mut terms = Vec::with_capacity(seq.pairs.len() + 1);
            for pair in seq.pairs.iter() {
                terms.push(canonical::mul(&[pair.coefficient, pair.rest])?);
            }
            if !seq.number.is_zero() {
                terms.push(Expr::number(seq.number.clone()));
            }
            Ok(terms)
        }
        _ if value.is_zero() => Ok(Vec::new()),
        _ => Ok(vec![value]),
    }
}

/// The (base, exponent) factors of a product, a power or a single factor;
/// the numeric coefficient of a product is one factor with exponent 1.
fn product_factors(value: Expr) -> Vec<(Expr, Expr)> {
    match value.node() {
        Node::Mul(seq) => {
            let mut factors = vec![(Expr::number(seq.number.clone()), Expr::one())];
            factors.extend(seq.pairs.iter().map(|pair| (pair.rest, pair.coefficient)));
            factors
        }
        Node::Pow(base, exponent) => vec![(*base, *exponent)],
        _ => vec![(value, Expr::one())],
    }
}

/// A product of sines and cosines as a sum `Σ cᵢ · fᵢ(uᵢ)` of single sines
/// and cosines (or constants, `None`) by the product-to-sum formulas
/// `sin A sin B = (cos(A−B) − cos(A+B))/2`, `cos A cos B = (cos(A−B) +
/// cos(A+B))/2`, `sin A cos B = (sin(A+B) + sin(A−B))/2`.
fn product_to_sum(
    factors: &[(FunctionKind, Expr)],
    variable: Expr,
) -> Result<Vec<TrigTerm>, IntegrationError> {
    let half = Expr::rational(Rational::new(1, 2).unwrap_or_default());
    let mut terms: Vec<TrigTerm> = vec![(Expr::one(), None)];
    for &(kind, argument) in factors {
        let mut next = Vec::with_capacity(terms.len() * 2);
        for (coefficient, trig) in terms {
            let Some((existing_kind, existing_argument)) = trig else {
                next.push((coefficient, Some((kind, argument))));
                continue;
            };
            let difference = canonical::sub(existing_argument, argument)?;
            let sum = canonical::add(&[existing_argument, argument])?;
            use FunctionKind::{Cos, Sin};
            // (sign, kind, angle) of the two resulting terms.
            let pieces: [(i64, FunctionKind, Expr); 2] = match (existing_kind, kind) {
                (Sin, Sin) => [(1, Cos, difference), (-1, Cos, sum)],
                (Cos, Cos) => [(1, Cos, difference), (1, Cos, sum)],
                (Sin, _) => [(1, Sin, sum), (1, Sin, difference)],
                _ => [(1, Sin, sum), (-1, Sin, difference)],
            };
            for (sign, piece_kind, angle) in pieces {
                let value = canonical::function(piece_kind, &[angle])?;
                let scale = canonical::mul(&[Expr::integer(sign), half, coefficient])?;
                next.push(split_trig(value, scale, variable)?);
            }
        }
        terms = next;
    }
    Ok(terms)
}

/// Splits a canonical `sin`/`cos` value (possibly negated by the odd-function
/// rule, or a constant) into coefficient and function.
fn split_trig(value: Expr, scale: Expr, variable: Expr) -> Result<TrigTerm, IntegrationError> {
    let not_split = || IntegrationError::Unsupported {
        term: crate::print::print_input(value),
        reason: "a product of sines and cosines did not reduce to single functions".to_string(),
    };
    if !value.has(variable) {
        return Ok((canonical::mul(&[scale, value])?, None));
    }
    match value.node() {
        Node::Function(kind, args) => Ok((scale, Some((*kind, args[0])))),
        Node::Mul(seq) if seq.pairs.len() == 1 && seq.pairs[0].coefficient.is_one() => {
            if let Node::Function(kind, args) = seq.pairs[0].rest.node() {
                let coefficient = canonical::mul(&[scale, Expr::number(seq.number.clone())])?;
                return Ok((coefficient, Some((*kind, args[0]))));
            }
            Err(not_split())
        }
        _ => Err(not_split()),
    }
}
