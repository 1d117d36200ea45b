//! Integration of rational functions of one variable `x` whose coefficients
//! are rational functions of the other kernels (parameters): polynomial
//! division, partial fractions, and the classical antiderivatives of the
//! partial fractions; and the decomposition itself as MATLAB's [`partfrac`].
//!
//! Invariant: the antiderivative returned differentiates back to the
//! integrand as an identity of rational functions, for generic values of the
//! parameters (a parameter expression in a denominator, such as the `a` of
//! `∫ dx/(a x + 1) = log(a x + 1)/a`, is assumed non-zero, as in MATLAB and
//! SymPy). Coefficients are computed exactly in the field Q(parameters),
//! represented by [`PolyFraction`]s over one [`KernelRing`].
//!
//! The method: write the integrand as `P/(F·Q)` with `F` free of `x` and `Q`
//! the product of the factors `fᵢ^mᵢ` that depend on `x` (each of degree 1 or
//! 2 in `x`, found by `symlab_poly::factor`); divide `P` by `Q` in `x`; find
//! the numerators `Nᵢⱼ` (degree below `deg fᵢ`) of `R/Q = Σ Nᵢⱼ/fᵢ^j` by
//! solving the linear system for their coefficients (Geddes, Czapor, Labahn,
//! *Algorithms for Computer Algebra*, ch. 11; Bronstein, *Symbolic
//! Integration I*, ch. 2, Bernoulli's method); integrate each term: `log f` and `f^(1−j)/(1−j)`
//! for the derivative part, and for a quadratic `f = a x² + b x + c` the
//! `atan` form when `4ac − b²` is not known to be negative and the two-`log`
//! form when it is, with the reduction formula for higher powers.

use symlab_poly::{Poly, Rational, factor as factor_poly};

use crate::canonical;
use crate::error::MathError;
use crate::expr::{Expr, FunctionKind};
use crate::integrate::IntegrationError;
use crate::kernels::{KernelRing, PolyFraction};
use crate::rational_function::together;
use crate::sign::{SignOutcome, sign_of};

/// What the rational integration needs to know about the integral.
pub(crate) struct RationalIntegral<'a> {
    /// The kernels of the integrand.
    pub(crate) ring: &'a KernelRing,
    /// The variable of integration.
    pub(crate) variable: Expr,
    /// Its index in `ring`.
    pub(crate) variable_index: usize,
    /// Write `log|f|` (definite integrals) instead of `log f`.
    pub(crate) absolute_logs: bool,
    /// For definite integrals with numeric limits, the interval to check for
    /// poles.
    pub(crate) interval: Option<(f64, f64)>,
}

/// A polynomial in `x` with coefficients in Q(parameters); entry `k` is the
/// coefficient of `x^k`, and the last entry is non-zero (zero is empty).
type Univariate = Vec<PolyFraction>;

/// Which denominator factors a decomposition accepts.
#[derive(Clone, Copy, PartialEq, Eq)]
enum FactorDegrees {
    /// Degree one or two in the variable (what the antiderivatives need).
    AtMostTwo,
    /// Any degree: an irreducible factor of higher degree keeps its own fraction.
    Any,
}

/// A rational function split as `quotient + Σ Nᵢⱼ / fᵢ^j`.
struct Decomposition {
    /// The polynomial part.
    quotient: Univariate,
    /// The factors `fᵢ` of the denominator that depend on the variable, with multiplicities.
    factors: Vec<(Poly, u32)>,
    /// `(fᵢ, j, Nᵢⱼ)` with zero numerators left out.
    terms: Vec<(Poly, u32, Univariate)>,
}

fn zero_coefficient() -> PolyFraction {
    PolyFraction::constant(Rational::zero())
}

fn negate(value: &PolyFraction) -> PolyFraction {
    PolyFraction {
        numerator: -value.numerator.clone(),
        denominator: value.denominator.clone(),
    }
}

fn subtract(left: &PolyFraction, right: &PolyFraction) -> PolyFraction {
    left.add(&negate(right))
}

fn trim(mut poly: Univariate) -> Univariate {
    while poly.last().is_some_and(PolyFraction::is_zero) {
        poly.pop();
    }
    poly
}

/// A polynomial with rational coefficients as `content · primitive`, the primitive part with
/// coprime integer coefficients and a positive leading one; `None` when a coefficient depends on
/// the parameters.
fn rational_content(poly: &Univariate) -> Option<(Rational, Univariate)> {
    let coefficients: Vec<Rational> = poly
        .iter()
        .map(|coefficient| {
            let normalised = coefficient.normalised();
            let numerator = normalised.numerator.constant_value()?;
            let denominator = normalised.denominator.constant_value()?;
            numerator.checked_div(&denominator)
        })
        .collect::<Option<_>>()?;
    let leading = coefficients.iter().rev().find(|value| !value.is_zero())?;
    let mut content = coefficients
        .iter()
        .fold(Rational::zero(), |gcd, value| gcd.gcd(value));
    if leading.is_negative() {
        content = -content;
    }
    let primitive = coefficients
        .iter()
        .map(|value| Some(PolyFraction::constant(value.checked_div(&content)?)))
        .collect::<Option<_>>()?;
    Some((content, primitive))
}

/// The coefficients of `poly` in `variable`, each divided by `divisor`.
fn univariate(poly: &Poly, variable: usize, divisor: &PolyFraction) -> Option<Univariate> {
    let inverse = divisor.reciprocal()?;
    Some(trim(
        poly.coefficients_in(variable)
            .into_iter()
            .map(|coefficient| PolyFraction::from_poly(coefficient).mul(&inverse))
            .collect(),
    ))
}

/// Division with remainder over the coefficient field (`divisor` non-zero).
fn divide(dividend: &Univariate, divisor: &Univariate) -> (Univariate, Univariate) {
    let Some(leading) = divisor.last().and_then(PolyFraction::reciprocal) else {
        return (Vec::new(), dividend.clone());
    };
    let divisor_degree = divisor.len() - 1;
    let mut remainder = dividend.clone();
    let mut quotient = vec![zero_coefficient(); dividend.len().saturating_sub(divisor_degree)];
    while remainder.len() > divisor_degree {
        let degree = remainder.len() - 1;
        let shift = degree - divisor_degree;
        let factor = remainder[degree].mul(&leading);
        for (index, coefficient) in divisor.iter().enumerate() {
            remainder[index + shift] =
                subtract(&remainder[index + shift], &factor.mul(coefficient));
        }
        // The leading coefficient cancels exactly; drop it even if it is
        // represented by an unnormalised zero.
        remainder[degree] = zero_coefficient();
        quotient[shift] = factor;
        remainder = trim(remainder);
    }
    (trim(quotient), remainder)
}

/// Solves the square linear system `matrix · u = rhs` over Q(parameters) by
/// Gaussian elimination (the partial-fraction system is non-singular: the
/// basis `{xᵏ Q/fᵢ^j}` spans the polynomials of degree below `deg Q`). A
/// column without a pivot gives zero for its unknown.
fn solve(mut matrix: Vec<Vec<PolyFraction>>, n_unknowns: usize) -> Vec<PolyFraction> {
    let n_rows = matrix.len();
    let mut pivot_rows = vec![None; n_unknowns];
    let mut row = 0;
    for column in 0..n_unknowns {
        let Some(pivot) = (row..n_rows).find(|&candidate| !matrix[candidate][column].is_zero())
        else {
            continue;
        };
        matrix.swap(row, pivot);
        let Some(inverse) = matrix[row][column].reciprocal() else {
            continue;
        };
        matrix[row] = matrix[row]
            .iter()
            .map(|entry| entry.mul(&inverse))
            .collect();
        let pivot_row = matrix[row].clone();
        for (other, entries) in matrix.iter_mut().enumerate() {
            if other == row || entries[column].is_zero() {
                continue;
            }
            let factor = entries[column].clone();
            for (entry, pivot_entry) in entries.iter_mut().zip(&pivot_row) {
                *entry = subtract(entry, &factor.mul(pivot_entry));
            }
        }
        pivot_rows[column] = Some(row);
        row += 1;
    }
    pivot_rows
        .iter()
        .map(|pivot_row| match pivot_row {
            Some(pivot_row) => matrix[*pivot_row][n_unknowns].clone(),
            None => zero_coefficient(),
        })
        .collect()
}

impl RationalIntegral<'_> {
    fn unsupported(&self, term: Expr, reason: String) -> IntegrationError {
        IntegrationError::Unsupported {
            term: crate::print::print_input(term),
            reason,
        }
    }

    fn to_expr(&self, value: &PolyFraction) -> Result<Expr, IntegrationError> {
        Ok(together(self.ring.fraction_to_expr(&value.normalised())?)?)
    }

    fn log_of(&self, argument: Expr) -> Result<Expr, MathError> {
        let argument = if self.absolute_logs {
            canonical::function(FunctionKind::Abs, &[argument])?
        } else {
            argument
        };
        canonical::function(FunctionKind::Log, &[argument])
    }

    /// `∫ fraction dx` (`integrand` is the same value, named in errors).
    pub(crate) fn integrate(
        &self,
        fraction: &PolyFraction,
        integrand: Expr,
    ) -> Result<Expr, IntegrationError> {
        let decomposition = self.decompose(fraction, integrand, FactorDegrees::AtMostTwo)?;
        self.check_poles(&decomposition.factors)?;
        let x = self.variable;
        let mut results = Vec::new();
        // The polynomial part, term by term.
        for (power, coefficient) in decomposition.quotient.iter().enumerate() {
            if coefficient.is_zero() {
                continue;
            }
            let raised = (power + 1) as i64;
            let scale = Expr::rational(Rational::new(1, raised).unwrap_or_else(Rational::one));
            results.push(canonical::mul(&[
                self.to_expr(coefficient)?,
                scale,
                canonical::pow(x, Expr::integer(raised))?,
            ])?);
        }
        for (factor, power, partial_numerator) in &decomposition.terms {
            results.push(self.integrate_partial_fraction(factor, *power, partial_numerator)?);
        }
        Ok(canonical::add(&results)?)
    }

    /// `fraction` as its polynomial part plus a sum of partial fractions `N(x)/f(x)^j`, each
    /// `N` of lower degree than the irreducible factor `f` (MATLAB's `partfrac`).
    pub(crate) fn partial_fraction_sum(
        &self,
        fraction: &PolyFraction,
        value: Expr,
    ) -> Result<Expr, IntegrationError> {
        let decomposition = self.decompose(fraction, value, FactorDegrees::Any)?;
        let mut results = vec![self.univariate_to_expr(&decomposition.quotient)?];
        for (factor, power, partial_numerator) in &decomposition.terms {
            let power_of_factor = canonical::pow(
                self.ring.poly_to_expr(factor)?,
                Expr::integer(-i64::from(*power)),
            )?;
            let term = match rational_content(partial_numerator) {
                // (1/2 − x/2)/(x² + 1) reads −(x − 1)/(2(x² + 1)), as MATLAB writes it.
                Some((content, primitive)) => canonical::mul(&[
                    Expr::rational(content),
                    self.univariate_to_expr(&primitive)?,
                    power_of_factor,
                ])?,
                None => canonical::mul(&[
                    together(self.univariate_to_expr(partial_numerator)?)?,
                    power_of_factor,
                ])?,
            };
            results.push(term);
        }
        Ok(canonical::add(&results)?)
    }

    /// `Σ cₖ xᵏ` as an expression.
    fn univariate_to_expr(&self, poly: &Univariate) -> Result<Expr, IntegrationError> {
        let mut terms = Vec::with_capacity(poly.len());
        for (power, coefficient) in poly.iter().enumerate() {
            if coefficient.is_zero() {
                continue;
            }
            terms.push(canonical::mul(&[
                self.to_expr(coefficient)?,
                canonical::pow(self.variable, Expr::integer(power as i64))?,
            ])?);
        }
        Ok(canonical::add(&terms)?)
    }

    /// Splits `fraction` into its polynomial part and partial fractions over the factors of
    /// its denominator that depend on `x`; `degrees` says whether factors of degree above two
    /// are an error (integration) or kept whole (the decomposition itself).
    fn decompose(
        &self,
        fraction: &PolyFraction,
        integrand: Expr,
        degrees: FactorDegrees,
    ) -> Result<Decomposition, IntegrationError> {
        let index = self.variable_index;
        let factorisation = factor_poly(&fraction.denominator);
        let mut free_part = PolyFraction::constant(factorisation.unit.clone());
        let mut factors: Vec<(Poly, u32)> = Vec::new();
        for (factor, multiplicity) in &factorisation.factors {
            if !factor.depends_on(index) {
                free_part = free_part.mul(&PolyFraction::from_poly(factor.pow(*multiplicity)));
            } else if factor.degree(index) <= 2 || degrees == FactorDegrees::Any {
                // Orient the factor so that its leading coefficient in `x`
                // has a positive leading numeric coefficient (`x − a`, not
                // `a − x`); the sign goes into the free part.
                let leading = factor.coefficient_of_power(index, factor.degree(index));
                if leading.leading_coefficient().is_negative() {
                    if multiplicity % 2 == 1 {
                        free_part = free_part.mul(&PolyFraction::constant(-Rational::one()));
                    }
                    factors.push((-factor.clone(), *multiplicity));
                } else {
                    factors.push((factor.clone(), *multiplicity));
                }
            } else {
                return Err(self.unsupported(
                    integrand,
                    format!(
                        "the denominator has the factor `{}` of degree {} in the variable, irreducible over Q",
                        crate::print::print_input(self.ring.poly_to_expr(factor)?),
                        factor.degree(index)
                    ),
                ));
            }
        }
        let n_vars = self.ring.n_vars().max(fraction.numerator.n_vars());
        let mut denominator = Poly::one(n_vars);
        for (factor, multiplicity) in &factors {
            denominator = &denominator * &factor.pow(*multiplicity);
        }
        let one = PolyFraction::constant(Rational::one());
        let (Some(numerator), Some(denominator_in_x)) = (
            univariate(&fraction.numerator, index, &free_part),
            univariate(&denominator, index, &one),
        ) else {
            return Err(self.unsupported(
                integrand,
                "the denominator vanishes identically".to_string(),
            ));
        };
        let (quotient, remainder) = divide(&numerator, &denominator_in_x);
        let terms = if remainder.is_empty() {
            Vec::new()
        } else {
            self.partial_fractions(&remainder, &denominator, &factors)?
        };
        Ok(Decomposition {
            quotient,
            factors,
            terms,
        })
    }

    /// The decomposition `remainder / denominator = Σ Nᵢⱼ / fᵢ^j`; returns
    /// `(fᵢ, j, Nᵢⱼ)` with zero numerators left out.
    fn partial_fractions(
        &self,
        remainder: &Univariate,
        denominator: &Poly,
        factors: &[(Poly, u32)],
    ) -> Result<Vec<(Poly, u32, Univariate)>, IntegrationError> {
        let index = self.variable_index;
        let size = denominator.degree(index) as usize;
        let n_vars = denominator.n_vars();
        let x = Poly::var(index, n_vars);
        let one = PolyFraction::constant(Rational::one());
        // One column per unknown: (factor, power, degree, basis polynomial).
        let mut columns: Vec<(usize, u32, Univariate)> = Vec::new();
        for (factor_index, (factor, multiplicity)) in factors.iter().enumerate() {
            for power in 1..=*multiplicity {
                let Some(cofactor) = denominator.exact_div(&factor.pow(power)) else {
                    return Err(IntegrationError::Math(MathError::DivisionByZero));
                };
                for degree in 0..factor.degree(index) {
                    let basis =
                        univariate(&(&cofactor * &x.pow(degree)), index, &one).unwrap_or_default();
                    columns.push((factor_index, power, basis));
                }
            }
        }
        let entry =
            |poly: &Univariate, row: usize| poly.get(row).cloned().unwrap_or_else(zero_coefficient);
        let matrix: Vec<Vec<PolyFraction>> = (0..size)
            .map(|row| {
                let mut entries: Vec<PolyFraction> =
                    columns.iter().map(|column| entry(&column.2, row)).collect();
                entries.push(entry(remainder, row));
                entries
            })
            .collect();
        let solution = solve(matrix, columns.len());
        let mut decomposition: Vec<(Poly, u32, Univariate)> = Vec::new();
        let mut column_index = 0;
        for (factor, multiplicity) in factors {
            for power in 1..=*multiplicity {
                let degree = factor.degree(index) as usize;
                let numerator = trim(solution[column_index..column_index + degree].to_vec());
                column_index += degree;
                if !numerator.is_empty() {
                    decomposition.push((factor.clone(), power, numerator));
                }
            }
        }
        Ok(decomposition)
    }

    /// `∫ N / f^power dx` for a factor of degree 1 or 2 in `x` and a
    /// numerator of lower degree.
    fn integrate_partial_fraction(
        &self,
        factor: &Poly,
        power: u32,
        numerator: &Univariate,
    ) -> Result<Expr, IntegrationError> {
        let one = PolyFraction::constant(Rational::one());
        let coefficients = univariate(factor, self.variable_index, &one).unwrap_or_default();
        let coefficient = |k: usize| -> Result<Expr, IntegrationError> {
            self.to_expr(
                &coefficients
                    .get(k)
                    .cloned()
                    .unwrap_or_else(zero_coefficient),
            )
        };
        let numerator_coefficient = |k: usize| -> Result<Expr, IntegrationError> {
            self.to_expr(&numerator.get(k).cloned().unwrap_or_else(zero_coefficient))
        };
        let factor_expr = self.ring.poly_to_expr(factor)?;
        // ∫ scale · f'/f^power.
        let derivative_part = |scale: Expr| -> Result<Expr, IntegrationError> {
            if power == 1 {
                Ok(canonical::mul(&[scale, self.log_of(factor_expr)?])?)
            } else {
                let exponent = 1 - i64::from(power);
                Ok(canonical::mul(&[
                    scale,
                    Expr::rational(Rational::new(1, exponent).unwrap_or_else(Rational::one)),
                    canonical::pow(factor_expr, Expr::integer(exponent))?,
                ])?)
            }
        };
        if coefficients.len() == 2 {
            let slope = coefficient(1)?;
            return derivative_part(together(canonical::div(numerator_coefficient(0)?, slope)?)?);
        }
        let (a, b, c) = (coefficient(2)?, coefficient(1)?, coefficient(0)?);
        let (numerator_slope, numerator_constant) =
            (numerator_coefficient(1)?, numerator_coefficient(0)?);
        // B x + C = B/(2a) · (2a x + b) + (C − B b/(2a)).
        let two_a = canonical::mul(&[Expr::integer(2), a])?;
        let share = together(canonical::div(numerator_slope, two_a)?)?;
        let rest = together(canonical::sub(
            numerator_constant,
            canonical::mul(&[share, b])?,
        )?)?;
        let mut results = Vec::new();
        if !share.is_zero() {
            results.push(derivative_part(share)?);
        }
        if !rest.is_zero() {
            let reciprocal = self.reciprocal_quadratic_power(factor_expr, (a, b, c), power)?;
            results.push(canonical::mul(&[rest, reciprocal])?);
        }
        Ok(canonical::add(&results)?)
    }

    /// `∫ dx / f^power` for `f = a x² + b x + c`, by the reduction formula
    /// `I_j = (2ax + b) / ((j−1) Δ f^(j−1)) + 2a(2j − 3) / ((j−1) Δ) I_(j−1)`
    /// with `Δ = 4ac − b²`.
    fn reciprocal_quadratic_power(
        &self,
        factor: Expr,
        (a, b, c): (Expr, Expr, Expr),
        power: u32,
    ) -> Result<Expr, IntegrationError> {
        let x = self.variable;
        let half = Expr::rational(Rational::new(1, 2).unwrap_or_default());
        let two_a = canonical::mul(&[Expr::integer(2), a])?;
        let linear = canonical::add(&[canonical::mul(&[two_a, x])?, b])?;
        let delta = together(canonical::sub(
            canonical::mul(&[Expr::integer(4), a, c])?,
            canonical::pow(b, Expr::integer(2))?,
        )?)?;
        let known_negative = matches!(
            sign_of(delta),
            SignOutcome::Negative | SignOutcome::Nonpositive
        );
        let mut integral = if known_negative {
            // (log(x − r₋) − log(x − r₊)) / √D with the roots
            // r∓ = (−b ∓ √D)/(2a), D = b² − 4ac > 0.
            let root = canonical::pow(canonical::neg(delta)?, half)?;
            let shift = together(canonical::div(b, two_a)?)?;
            let half_width = together(canonical::div(root, two_a)?)?;
            let lower = self.log_of(canonical::add(&[x, shift, canonical::neg(half_width)?])?)?;
            let upper = self.log_of(canonical::add(&[x, shift, half_width])?)?;
            canonical::div(canonical::sub(lower, upper)?, root)?
        } else {
            // 2/√Δ · atan((2ax + b)/√Δ).
            let root = canonical::pow(delta, half)?;
            let argument = together(canonical::div(linear, root)?)?;
            let arctangent = canonical::function(FunctionKind::Atan, &[argument])?;
            canonical::mul(&[
                Expr::integer(2),
                canonical::pow(root, Expr::integer(-1))?,
                arctangent,
            ])?
        };
        for j in 2..=i64::from(power) {
            let scale = canonical::pow(
                canonical::mul(&[Expr::integer(j - 1), delta])?,
                Expr::integer(-1),
            )?;
            let first =
                canonical::mul(&[scale, linear, canonical::pow(factor, Expr::integer(1 - j))?])?;
            let second_scale =
                together(canonical::mul(&[Expr::integer(2 * (2 * j - 3)), a, scale])?)?;
            let second = canonical::mul(&[second_scale, integral])?;
            integral = canonical::add(&[first, second])?;
        }
        Ok(integral)
    }

    /// With numeric limits, rejects an interval containing a real root of a
    /// denominator factor with numeric coefficients (roots computed in f64;
    /// a root within 1e-12 of the interval counts as inside). Factors with
    /// symbolic coefficients are assumed to have no root in the interval.
    fn check_poles(&self, factors: &[(Poly, u32)]) -> Result<(), IntegrationError> {
        let Some((low, high)) = self.interval else {
            return Ok(());
        };
        for (factor, _) in factors {
            let coefficients: Option<Vec<f64>> = factor
                .coefficients_in(self.variable_index)
                .iter()
                .map(|coefficient| coefficient.constant_value().map(|value| value.to_f64()))
                .collect();
            let roots = match coefficients.as_deref() {
                Some([b, a]) => vec![-b / a],
                Some([c, b, a]) => {
                    let discriminant = b * b - 4.0 * a * c;
                    if discriminant < 0.0 {
                        Vec::new()
                    } else {
                        let root = discriminant.sqrt();
                        vec![(-b - root) / (2.0 * a), (-b + root) / (2.0 * a)]
                    }
                }
                _ => Vec::new(),
            };
            if roots
                .iter()
                .any(|&root| root >= low - 1e-12 && root <= high + 1e-12)
            {
                return Err(IntegrationError::PoleInInterval {
                    factor: crate::print::print_input(self.ring.poly_to_expr(factor)?),
                });
            }
        }
        Ok(())
    }
}

/// Why [`partfrac`] could not decompose a value.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PartialFractionError {
    /// The variable is not a symbol.
    #[error("partfrac: cannot decompose with respect to `{expression}`: it is not a symbol")]
    NotAVariable {
        /// The offending variable, in input form.
        expression: String,
    },
    /// The value is not a rational function of the variable.
    #[error(
        "partfrac: `{value}` is not a rational function of `{variable}` (its subterm `{kernel}` depends on it)"
    )]
    NotRational {
        /// The value, in input form.
        value: String,
        /// The variable, in input form.
        variable: String,
        /// The non-rational subterm.
        kernel: String,
    },
    /// The decomposition itself failed.
    #[error("partfrac: {0}")]
    Decomposition(String),
    /// The decomposition did not add up to the value (an engine fault, reported, never shown).
    #[error(
        "partfrac: the decomposition of `{value}` does not add up to it again; the result is withheld"
    )]
    Unverified {
        /// The value, in input form.
        value: String,
    },
}

impl From<IntegrationError> for PartialFractionError {
    fn from(error: IntegrationError) -> PartialFractionError {
        match error {
            IntegrationError::Unsupported { term, reason } => {
                PartialFractionError::Decomposition(format!("`{term}`: {reason}"))
            }
            other => PartialFractionError::Decomposition(other.to_string()),
        }
    }
}

impl From<crate::kernels::SimplifyError> for PartialFractionError {
    fn from(error: crate::kernels::SimplifyError) -> PartialFractionError {
        PartialFractionError::Decomposition(error.to_string())
    }
}

impl From<MathError> for PartialFractionError {
    fn from(error: MathError) -> PartialFractionError {
        PartialFractionError::Decomposition(error.to_string())
    }
}

/// The partial-fraction decomposition of a rational function of `variable` (MATLAB's
/// `partfrac`): its polynomial part plus one fraction `N(x)/f(x)^j` per power of each factor
/// `f` of the denominator that is irreducible over Q(parameters), with `deg N < deg f`.
/// Factors free of `variable` stay in the coefficients. The result is checked: it must add
/// up to `value` again by the rational normal form, or it is withheld as an error.
///
/// ```
/// use symlab_cas::{partfrac, sym};
/// let x = sym("x");
/// // (x² + 1)/(x(x − 1)²) = 1/x + 2/(x − 1)² by the cover-up rule; nothing is left for 1/(x − 1).
/// let parts = partfrac((x.pow(2) + 1) / (x * (x - 1).pow(2)), x).unwrap();
/// assert_eq!(parts.to_plain(), "1/x + 2/(x − 1)²");
/// ```
pub fn partfrac(value: Expr, variable: Expr) -> Result<Expr, PartialFractionError> {
    if variable.as_symbol().is_none() {
        return Err(PartialFractionError::NotAVariable {
            expression: crate::print::print_input(variable),
        });
    }
    let normal_form = together(value)?;
    let (ring, fractions) = KernelRing::from_exprs(&[normal_form])?;
    for &kernel in ring.kernels() {
        if kernel != variable && kernel.has(variable) {
            return Err(PartialFractionError::NotRational {
                value: crate::print::print_input(value),
                variable: crate::print::print_input(variable),
                kernel: crate::print::print_input(kernel),
            });
        }
    }
    let Some(variable_index) = ring.index_of(variable) else {
        return Ok(normal_form);
    };
    let Some(fraction) = fractions.into_iter().next() else {
        return Ok(normal_form);
    };
    let decomposition = RationalIntegral {
        ring: &ring,
        variable,
        variable_index,
        absolute_logs: false,
        interval: None,
    }
    .partial_fraction_sum(&fraction.normalised(), normal_form)?;
    check_adds_up(value, decomposition)
}

/// `decomposition` if it equals `value` by the rational normal form.
fn check_adds_up(value: Expr, decomposition: Expr) -> Result<Expr, PartialFractionError> {
    let difference = together(canonical::sub(decomposition, value)?)?;
    if difference.is_zero() {
        Ok(decomposition)
    } else {
        Err(PartialFractionError::Unverified {
            value: crate::print::print_input(value),
        })
    }
}

#[cfg(test)]
mod partfrac_tests {
    use super::*;
    use crate::assume::sym;

    /// Decompositions written out by hand (cover-up rule and comparing coefficients), with the
    /// form they print in (MATLAB's: each numerator's rational content in front).
    #[test]
    fn decompositions_match_hand_derivations() {
        let x = sym("x");
        let a = sym("a");
        let half = Expr::rational(Rational::new(1, 2).unwrap());
        let quarter = Expr::rational(Rational::new(1, 4).unwrap());
        let cases: Vec<(Expr, Expr, &str)> = vec![
            // 1/((x+1)(x+2)) = 1/(x+1) − 1/(x+2).
            (
                1 / ((x + 1) * (x + 2)),
                1 / (x + 1) - 1 / (x + 2),
                "1/(x + 1) − 1/(x + 2)",
            ),
            // (x³ + 1)/(x² − 1) = x + 1/(x − 1), since x³ + 1 = (x + 1)(x² − x + 1).
            (
                (x.pow(3) + 1) / (x.pow(2) - 1),
                x + 1 / (x - 1),
                "x + 1/(x − 1)",
            ),
            // 1/(x²(x+1)) = 1/x² − 1/x + 1/(x+1).
            (
                1 / (x.pow(2) * (x + 1)),
                1 / x.pow(2) - 1 / x + 1 / (x + 1),
                "1/x² + 1/(x + 1) − 1/x",
            ),
            // 1/((x²+1)(x+1)) = 1/(2(x+1)) + (1 − x)/(2(x²+1)).
            (
                1 / ((x.pow(2) + 1) * (x + 1)),
                half / (x + 1) + (1 - x) / (2 * (x.pow(2) + 1)),
                "1/(2·(x + 1)) − (x − 1)/(2·(x² + 1))",
            ),
            // 1/((x²+1)²(x+1)) = 1/(4(x+1)) + (1 − x)/(4(x²+1)) + (1 − x)/(2(x²+1)²).
            (
                1 / ((x.pow(2) + 1).pow(2) * (x + 1)),
                quarter / (x + 1)
                    + (1 - x) / (4 * (x.pow(2) + 1))
                    + (1 - x) / (2 * (x.pow(2) + 1).pow(2)),
                "1/(4·(x + 1)) − (x − 1)/(2·(x² + 1)²) − (x − 1)/(4·(x² + 1))",
            ),
            // A parameter: 1/(x(x + a)) = 1/(a x) − 1/(a (x + a)).
            (
                1 / (x * (x + a)),
                1 / (a * x) - 1 / (a * (x + a)),
                "1/(a·x) − 1/(a·(x + a))",
            ),
            // An irreducible cubic keeps its own fraction: the cover-up rule at x = 1 gives
            // 1/(1 − 2) = −1 for 1/(x − 1), and the rest is (x² + x + 1)/(x³ − 2).
            (
                1 / ((x.pow(3) - 2) * (x - 1)),
                -1 / (x - 1) + (x.pow(2) + x + 1) / (x.pow(3) - 2),
                "(x² + x + 1)/(x³ − 2) − 1/(x − 1)",
            ),
        ];
        for (value, expected, printed) in cases {
            let parts = partfrac(value, x).unwrap();
            assert!(
                together(parts - expected).unwrap().is_zero(),
                "partfrac({value}) = {parts}, expected {expected}"
            );
            assert_eq!(parts.to_plain(), printed, "partfrac({value})");
        }
    }

    #[test]
    fn non_rational_values_and_non_symbols_are_errors() {
        let x = sym("x");
        let error = partfrac(crate::ops::sin(x) / (x + 1), x).unwrap_err();
        assert!(
            matches!(error, PartialFractionError::NotRational { .. }),
            "{error}"
        );
        let error = partfrac(1 / (x + 1), x + 1).unwrap_err();
        assert!(
            matches!(error, PartialFractionError::NotAVariable { .. }),
            "{error}"
        );
    }

    #[test]
    fn a_decomposition_that_does_not_add_up_is_withheld() {
        let x = sym("x");
        let wrong = 1 / (x + 1) + 1 / (x + 2);
        let error = check_adds_up(1 / ((x + 1) * (x + 2)), wrong).unwrap_err();
        assert!(matches!(error, PartialFractionError::Unverified { .. }));
        assert_eq!(check_adds_up(x, x), Ok(x));
    }
}
