//! The one bridge between expressions and the polynomial layer: an [`Expr`]
//! becomes a ratio of polynomials over Q in *kernels*, and back.
//!
//! A kernel is every subterm that is not built from numbers by `+`, `·` and
//! integer powers: symbols, undefined-function values (`y(t)`, `q̇`), known
//! functions (`sin(q)`, `exp(t)`), float numbers, powers with a symbolic
//! exponent (`x^y`) and roots (`x^(1/2)`, `2^(1/3)`). Each kernel is one
//! variable of a [`symlab_poly::Poly`]. A power with a rational exponent
//! `p/q` is the `p`-th power of the kernel `base^(1/q)`, so `x^(3/2)` and
//! `√x` share the kernel `√x`; negative integer powers go to the
//! denominator. This is the generator substitution of SymPy's `Poly`
//! construction and GiNaC's `normal()` (Bernardin et al., GiNaC tutorial,
//! "Rational expressions").
//!
//! Architecture invariant: the variable order of a [`KernelRing`] is the
//! canonical expression order of its kernels (`order.rs`), never a hash or
//! discovery order, so every result built from it is reproducible. The
//! polynomial layer never sees an `Expr`; only this module translates.
//! Translating a polynomial back goes through the canonical constructors, so
//! relations between kernels the polynomial layer does not know
//! (`(√x)² = x`) are applied on the way back.
//!
//! The trig normal form reads expressions into a ring of its own, sparse trig polynomials
//! (`trig_normal_form/polynomial.rs`); why there are two (`docs/decisions/two-polynomial-rings.md`).

use std::collections::HashMap;

use symlab_poly::{Poly, Rational, gcd};
use thiserror::Error;

use crate::canonical;
use crate::error::MathError;
use crate::expr::{Expr, Node};
use crate::number::Number;
use crate::order::compare;

/// Integer powers of sums above this exponent are not multiplied out: the
/// sum becomes a kernel, so that `(x + 1)^1000` stays small.
const MAX_EXPANDED_POWER_OF_SUM: u64 = 64;

/// Root and Pythagorean reductions whose replacement power could have more
/// terms than this are skipped (the unreduced form has the same value).
pub(crate) const MAX_REDUCTION_TERMS: f64 = 10_000.0;
/// The most bits an exact number to an integer power may have to be computed here; above
/// it the power stays a kernel, as construction leaves it unevaluated (`canonical.rs` uses
/// the same bound). `(1/3)^(11^6)` has 2.8 million bits; computing it and then taking gcds
/// with it made `simplify` run for minutes (found by `tests/fuzz.rs`).
const MAX_NUMBER_POWER_BITS: u64 = 1 << 20;

/// Why an expression could not be brought into a rational normal form, or
/// simplified.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum SimplifyError {
    /// An integer exponent does not fit the polynomial layer's `u32` exponents.
    #[error(
        "the exponent in `{expression}` is too large for the polynomial layer (at most 2^32 - 1)"
    )]
    ExponentTooLarge {
        /// The power, in input form.
        expression: String,
    },
    /// An intermediate polynomial would exceed the term budget of an
    /// automatic step (`simplify`, `is_zero`); explicit calls such as
    /// `together` have no budget.
    #[error("the polynomial form would have more than {budget} terms")]
    TooLarge {
        /// The budget that was exceeded.
        budget: usize,
    },
    /// Arithmetic failed while rebuilding an expression.
    #[error(transparent)]
    Math(#[from] MathError),
}

/// An upper bound on the number of terms of a product of polynomials with
/// `left` and `right` terms.
fn product_terms_bound(left: usize, right: usize) -> f64 {
    left as f64 * right as f64
}

/// An upper bound on the number of terms of the `power`-th power of a
/// polynomial with `terms` terms: the number of multisets of size `power`
/// from `terms` monomials, `C(terms + power − 1, power)`.
fn power_terms_bound(terms: usize, power: u64) -> f64 {
    if terms <= 1 {
        return 1.0;
    }
    let k = power.min(terms as u64 - 1) as f64;
    let n = terms as f64 + power as f64 - 1.0;
    // ln C(n, k) by summing logarithms; k ≤ terms − 1 keeps this short.
    let log_binomial: f64 = (0..k as u64)
        .map(|i| ((n - i as f64) / (i as f64 + 1.0)).ln())
        .sum();
    log_binomial.exp()
}

/// A quotient of two polynomials in the variables of a [`KernelRing`].
///
/// Invariant: the denominator is never the zero polynomial.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PolyFraction {
    /// The numerator.
    pub numerator: Poly,
    /// The denominator (never zero).
    pub denominator: Poly,
}

impl PolyFraction {
    /// The polynomial `poly` over 1.
    pub fn from_poly(poly: Poly) -> PolyFraction {
        let n_vars = poly.n_vars();
        PolyFraction {
            numerator: poly,
            denominator: Poly::one(n_vars),
        }
    }

    /// The constant `value`.
    pub fn constant(value: Rational) -> PolyFraction {
        PolyFraction::from_poly(Poly::constant(value, 0))
    }

    /// True when the numerator is zero.
    pub fn is_zero(&self) -> bool {
        self.numerator.is_zero()
    }

    /// The fraction in lowest terms: the gcd of numerator and denominator
    /// divided out, and the denominator made primitive (integer coefficients
    /// with gcd 1) with a positive leading coefficient, the numeric content
    /// moved into the numerator. Zero is `0/1`.
    pub fn normalised(&self) -> PolyFraction {
        let n_vars = self.numerator.n_vars().max(self.denominator.n_vars());
        if self.numerator.is_zero() {
            return PolyFraction::from_poly(Poly::zero(n_vars));
        }
        let (mut numerator, mut denominator) = if self.denominator.is_constant() {
            (self.numerator.clone(), self.denominator.clone())
        } else {
            let common = gcd(&self.numerator, &self.denominator);
            match (
                self.numerator.exact_div(&common),
                self.denominator.exact_div(&common),
            ) {
                (Some(numerator), Some(denominator)) => (numerator, denominator),
                // A gcd always divides both; keep the fraction as it is otherwise.
                _ => (self.numerator.clone(), self.denominator.clone()),
            }
        };
        let content = denominator.content();
        if let Some(inverse) = content.recip() {
            numerator = numerator.scale(&inverse);
            denominator = denominator.scale(&inverse);
        }
        PolyFraction {
            numerator: numerator.extend_vars(n_vars),
            denominator: denominator.extend_vars(n_vars),
        }
    }

    /// The sum, with the denominators' gcd used to keep it small.
    pub fn add(&self, other: &PolyFraction) -> PolyFraction {
        if self.denominator == other.denominator {
            return PolyFraction {
                numerator: &self.numerator + &other.numerator,
                denominator: self.denominator.clone(),
            };
        }
        if self.denominator.is_constant() && other.denominator.is_constant() {
            let left = self
                .denominator
                .constant_value()
                .unwrap_or_else(Rational::one);
            let right = other
                .denominator
                .constant_value()
                .unwrap_or_else(Rational::one);
            let left_inverse = left.recip().unwrap_or_else(Rational::one);
            let right_inverse = right.recip().unwrap_or_else(Rational::one);
            return PolyFraction::from_poly(
                &self.numerator.scale(&left_inverse) + &other.numerator.scale(&right_inverse),
            );
        }
        let common = gcd(&self.denominator, &other.denominator);
        let left_cofactor = self.denominator.exact_div(&common);
        let right_cofactor = other.denominator.exact_div(&common);
        match (left_cofactor, right_cofactor) {
            (Some(left_cofactor), Some(right_cofactor)) => PolyFraction {
                numerator: &(&self.numerator * &right_cofactor)
                    + &(&other.numerator * &left_cofactor),
                denominator: &self.denominator * &right_cofactor,
            }
            .normalised(),
            _ => PolyFraction {
                numerator: &(&self.numerator * &other.denominator)
                    + &(&other.numerator * &self.denominator),
                denominator: &self.denominator * &other.denominator,
            }
            .normalised(),
        }
    }

    /// The product, cancelled.
    pub fn mul(&self, other: &PolyFraction) -> PolyFraction {
        let product = PolyFraction {
            numerator: &self.numerator * &other.numerator,
            denominator: &self.denominator * &other.denominator,
        };
        if product.denominator.is_constant() {
            product
        } else {
            product.normalised()
        }
    }

    /// The reciprocal, or `None` for zero.
    pub fn reciprocal(&self) -> Option<PolyFraction> {
        (!self.numerator.is_zero()).then(|| PolyFraction {
            numerator: self.denominator.clone(),
            denominator: self.numerator.clone(),
        })
    }

    /// The power with an integer exponent (`None` for zero to a negative power).
    pub fn pow(&self, exponent: i64) -> Option<PolyFraction> {
        let magnitude = u32::try_from(exponent.unsigned_abs()).ok()?;
        let power = PolyFraction {
            numerator: self.numerator.pow(magnitude),
            denominator: self.denominator.pow(magnitude),
        };
        if exponent >= 0 {
            Some(power)
        } else {
            power.reciprocal()
        }
    }
}

/// The kernels of one computation, in canonical order: kernel `i` is the
/// polynomial variable `i`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct KernelRing {
    kernels: Vec<Expr>,
}

impl KernelRing {
    /// Translates `values` into fractions over one common ring of kernels.
    ///
    /// ```
    /// use symlab_cas::{sin, sym, KernelRing};
    /// let [x, y] = [sym("x"), sym("y")];
    /// let (ring, fractions) = KernelRing::from_exprs(&[(x + sin(y)) / y]).unwrap();
    /// assert_eq!(ring.kernels(), &[x, y, sin(y)]);
    /// assert_eq!(fractions[0].denominator.to_string(), "x1");
    /// assert_eq!(ring.fraction_to_expr(&fractions[0]).unwrap(), (x + sin(y)) / y);
    /// ```
    pub fn from_exprs(values: &[Expr]) -> Result<(KernelRing, Vec<PolyFraction>), SimplifyError> {
        KernelRing::from_exprs_within(values, usize::MAX)
    }

    /// Like [`KernelRing::from_exprs`], but fails with
    /// [`SimplifyError::TooLarge`] before forming a polynomial that could
    /// have more than `term_budget` terms (bounds are checked before each
    /// product and power, so the work stays proportional to the budget).
    pub fn from_exprs_within(
        values: &[Expr],
        term_budget: usize,
    ) -> Result<(KernelRing, Vec<PolyFraction>), SimplifyError> {
        let mut converter = Converter {
            term_budget,
            ..Converter::default()
        };
        let fractions = values
            .iter()
            .map(|&value| converter.convert(value))
            .collect::<Result<Vec<_>, _>>()?;
        let mut order: Vec<usize> = (0..converter.kernels.len()).collect();
        order.sort_by(|&a, &b| compare(converter.kernels[a], converter.kernels[b]));
        let mut mapping = vec![0; order.len()];
        for (new_index, &old_index) in order.iter().enumerate() {
            mapping[old_index] = new_index;
        }
        let n_vars = order.len();
        let remap = |poly: &Poly| {
            poly.remap_vars(&mapping, n_vars)
                .unwrap_or_else(|_| unreachable!("every kernel index has a target"))
        };
        let fractions = fractions
            .iter()
            .map(|fraction| PolyFraction {
                numerator: remap(&fraction.numerator),
                denominator: remap(&fraction.denominator),
            })
            .collect();
        let kernels = order
            .iter()
            .map(|&index| converter.kernels[index])
            .collect();
        Ok((KernelRing { kernels }, fractions))
    }

    /// The kernels; kernel `i` is polynomial variable `i`.
    pub fn kernels(&self) -> &[Expr] {
        &self.kernels
    }

    /// The number of kernels (polynomial variables).
    pub fn n_vars(&self) -> usize {
        self.kernels.len()
    }

    /// The variable index of `kernel`, if it is one of this ring's kernels.
    pub fn index_of(&self, kernel: Expr) -> Option<usize> {
        self.kernels.iter().position(|&known| known == kernel)
    }

    /// The index of `kernel`, appending it as a new last variable if it is
    /// not yet a kernel. (Appended kernels break the canonical variable
    /// order, which only matters for the polynomial layer's term order; the
    /// expressions built back are canonical either way.)
    pub fn index_or_append(&mut self, kernel: Expr) -> usize {
        match self.index_of(kernel) {
            Some(index) => index,
            None => {
                self.kernels.push(kernel);
                self.kernels.len() - 1
            }
        }
    }

    /// The expression of a polynomial in this ring's kernels.
    pub fn poly_to_expr(&self, poly: &Poly) -> Result<Expr, MathError> {
        let mut terms = Vec::with_capacity(poly.n_terms());
        for (exponents, coefficient) in poly.terms() {
            let mut factors = vec![Expr::rational(coefficient.clone())];
            for (variable, &exponent) in exponents.iter().enumerate() {
                if exponent == 0 {
                    continue;
                }
                let Some(&kernel) = self.kernels.get(variable) else {
                    continue;
                };
                factors.push(canonical::pow(kernel, Expr::integer(i64::from(exponent)))?);
            }
            terms.push(canonical::mul(&factors)?);
        }
        canonical::add(&terms)
    }

    /// The expression `numerator / denominator` of a fraction in this ring.
    pub fn fraction_to_expr(&self, fraction: &PolyFraction) -> Result<Expr, MathError> {
        let numerator = self.poly_to_expr(&fraction.numerator)?;
        if fraction.denominator.is_one() {
            return Ok(numerator);
        }
        let denominator = self.poly_to_expr(&fraction.denominator)?;
        canonical::div(numerator, denominator)
    }
}

/// Walks an expression and assigns kernel indices in discovery order; the
/// caller renumbers them into canonical order.
#[derive(Default)]
struct Converter {
    kernels: Vec<Expr>,
    index: HashMap<Expr, usize>,
    memo: HashMap<Expr, PolyFraction>,
    term_budget: usize,
}

fn n_terms(fraction: &PolyFraction) -> usize {
    fraction
        .numerator
        .n_terms()
        .max(fraction.denominator.n_terms())
}

/// The largest exponent of any variable in the fraction.
fn max_exponent(fraction: &PolyFraction) -> u64 {
    [&fraction.numerator, &fraction.denominator]
        .into_iter()
        .flat_map(|poly| {
            poly.used_variables()
                .into_iter()
                .map(move |variable| poly.degree(variable))
        })
        .max()
        .map_or(0, u64::from)
}

/// The polynomial layer's exponents are `u32`; products and powers whose
/// exponents could exceed that are refused before they are formed.
fn check_exponents(bound: u64, expression: impl FnOnce() -> String) -> Result<(), SimplifyError> {
    if bound > u64::from(u32::MAX) {
        Err(SimplifyError::ExponentTooLarge {
            expression: expression(),
        })
    } else {
        Ok(())
    }
}

impl Converter {
    fn check(&self, bound: f64) -> Result<(), SimplifyError> {
        if bound > self.term_budget as f64 {
            Err(SimplifyError::TooLarge {
                budget: self.term_budget,
            })
        } else {
            Ok(())
        }
    }

    /// The product, within the budget; `context` is the expression being
    /// converted, named in an error.
    fn multiply(
        &self,
        left: &PolyFraction,
        right: &PolyFraction,
        context: Expr,
    ) -> Result<PolyFraction, SimplifyError> {
        self.check(product_terms_bound(n_terms(left), n_terms(right)))?;
        check_exponents(max_exponent(left) + max_exponent(right), || {
            crate::print::print_input(context)
        })?;
        Ok(left.mul(right))
    }

    /// The sum, within the budget (a sum of fractions multiplies cofactors);
    /// `context` as for [`Converter::multiply`].
    fn add(
        &self,
        left: &PolyFraction,
        right: &PolyFraction,
        context: Expr,
    ) -> Result<PolyFraction, SimplifyError> {
        check_exponents(max_exponent(left) + max_exponent(right), || {
            crate::print::print_input(context)
        })?;
        if left.denominator != right.denominator
            && !(left.denominator.is_constant() && right.denominator.is_constant())
        {
            self.check(product_terms_bound(n_terms(left), n_terms(right)))?;
        } else {
            self.check((n_terms(left) + n_terms(right)) as f64)?;
        }
        Ok(left.add(right))
    }

    fn kernel(&mut self, kernel: Expr) -> PolyFraction {
        let next = self.kernels.len();
        let index = *self.index.entry(kernel).or_insert(next);
        if index == next {
            self.kernels.push(kernel);
        }
        PolyFraction::from_poly(Poly::var(index, index + 1))
    }

    fn number(&mut self, number: &Number) -> PolyFraction {
        match number {
            Number::Exact(value) => PolyFraction::constant(value.clone()),
            Number::Float(_) => self.kernel(Expr::number(number.clone())),
        }
    }

    fn convert(&mut self, value: Expr) -> Result<PolyFraction, SimplifyError> {
        if let Some(known) = self.memo.get(&value) {
            return Ok(known.clone());
        }
        let result = match value.node() {
            Node::Number(number) => self.number(number),
            Node::Add(seq) => {
                let mut total = self.number(&seq.number);
                for pair in seq.pairs.iter() {
                    let coefficient = self.convert(pair.coefficient)?;
                    let term = self.convert(pair.rest)?;
                    let scaled = self.multiply(&coefficient, &term, value)?;
                    total = self.add(&total, &scaled, value)?;
                }
                total
            }
            Node::Mul(seq) => {
                let mut product = self.number(&seq.number);
                for pair in seq.pairs.iter() {
                    let factor = self.convert_power(pair.rest, pair.coefficient)?;
                    product = self.multiply(&product, &factor, value)?;
                }
                product
            }
            Node::Pow(base, exponent) => self.convert_power(*base, *exponent)?,
            Node::Symbol(_) | Node::Applied(_) | Node::Function(..) => self.kernel(value),
        };
        self.memo.insert(value, result.clone());
        Ok(result)
    }

    fn convert_power(&mut self, base: Expr, exponent: Expr) -> Result<PolyFraction, SimplifyError> {
        let power_expression =
            || crate::print::print_input(canonical::pow(base, exponent).unwrap_or(base));
        if let Some(rational) = exponent.as_rational() {
            if rational.is_integer() {
                let Some(power) = rational
                    .to_i64()
                    .filter(|power| power.unsigned_abs() <= u64::from(u32::MAX))
                else {
                    return Err(SimplifyError::ExponentTooLarge {
                        expression: power_expression(),
                    });
                };
                if let Some(number) = base.as_rational()
                    && number
                        .numer()
                        .bits()
                        .max(number.denom().bits())
                        .saturating_mul(power.unsigned_abs())
                        > MAX_NUMBER_POWER_BITS
                {
                    return Ok(self.kernel(canonical::pow(base, exponent)?));
                }
                let converted_base = if matches!(base.node(), Node::Add(_))
                    && power.unsigned_abs() > MAX_EXPANDED_POWER_OF_SUM
                {
                    self.kernel(base)
                } else {
                    self.convert(base)?
                };
                self.check(power_terms_bound(
                    n_terms(&converted_base),
                    power.unsigned_abs(),
                ))?;
                check_exponents(
                    max_exponent(&converted_base).saturating_mul(power.unsigned_abs()),
                    power_expression,
                )?;
                return match converted_base.pow(power) {
                    Some(fraction) => Ok(fraction),
                    // The base's polynomial vanished (kernels that are
                    // dependent in a way the ring does not see): keep the
                    // power whole as a kernel, which is always valid.
                    None => Ok(self.kernel(canonical::pow(base, exponent)?)),
                };
            }
            // base^(p/q) = (base^(1/q))^p.
            let root_exponent = Rational::from_bigints(1.into(), rational.denom())
                .unwrap_or_else(|| unreachable!("a denominator is never zero"));
            let root = canonical::pow(base, Expr::rational(root_exponent))?;
            let Some(power) = Rational::from_bigint(rational.numer())
                .to_i64()
                .filter(|power| power.unsigned_abs() <= u64::from(u32::MAX))
            else {
                return Err(SimplifyError::ExponentTooLarge {
                    expression: power_expression(),
                });
            };
            let root_kernel = self.kernel(root);
            return Ok(root_kernel
                .pow(power)
                .unwrap_or_else(|| unreachable!("a kernel is never zero")));
        }
        if canonical::looks_negative(exponent) {
            let positive = canonical::pow(base, canonical::neg(exponent)?)?;
            let kernel = self.kernel(positive);
            return Ok(kernel
                .reciprocal()
                .unwrap_or_else(|| unreachable!("a kernel is never zero")));
        }
        Ok(self.kernel(canonical::pow(base, exponent)?))
    }
}

/// `fraction` with powers of root kernels reduced by their defining
/// relation: for a kernel `r = b^(1/q)` whose radicand `b` is a polynomial in
/// kernels (appended to `ring` if new), `r^k` becomes `r^(k mod q) ·
/// b^(k div q)`. The result has the same value; it is what makes
/// `(x − √2)(x + √2) − (x² − 2)` reduce to zero in the polynomial layer.
pub(crate) fn reduce_root_powers(
    ring: &mut KernelRing,
    fraction: &PolyFraction,
) -> Result<PolyFraction, SimplifyError> {
    let mut result = fraction.clone();
    let n_initial = ring.n_vars();
    for root_index in 0..n_initial {
        let kernel = ring.kernels()[root_index];
        let Node::Pow(base, exponent) = kernel.node() else {
            continue;
        };
        let Some(degree) = exponent
            .as_rational()
            .filter(|value| value.numer() == 1.into())
            .and_then(|value| Rational::from_bigint(value.denom()).to_i64())
            .and_then(|degree| u32::try_from(degree).ok())
        else {
            continue;
        };
        if result.numerator.degree(root_index) < degree
            && result.denominator.degree(root_index) < degree
        {
            continue;
        }
        let (base_ring, base_fractions) = KernelRing::from_exprs(&[*base])?;
        let base_fraction = &base_fractions[0];
        let Some(base_denominator) = base_fraction
            .denominator
            .constant_value()
            .and_then(|value| value.recip())
        else {
            continue;
        };
        let mapping: Vec<usize> = base_ring
            .kernels()
            .iter()
            .map(|&sub_kernel| ring.index_or_append(sub_kernel))
            .collect();
        let Ok(radicand) = base_fraction.numerator.remap_vars(&mapping, ring.n_vars()) else {
            continue;
        };
        let radicand = radicand.scale(&base_denominator);
        let reduce = |poly: &Poly| reduce_powers_of(poly, root_index, degree, &radicand);
        result = PolyFraction {
            numerator: reduce(&result.numerator),
            denominator: reduce(&result.denominator),
        };
    }
    if result.denominator.is_zero() {
        return Ok(fraction.clone());
    }
    Ok(result.normalised())
}

/// `poly` with `x_index^k` replaced by `x_index^(k mod degree) · replacement^(k div degree)`.
fn reduce_powers_of(poly: &Poly, index: usize, degree: u32, replacement: &Poly) -> Poly {
    let times = poly.degree(index) / degree;
    // The replacement's coefficients grow to about `times` times their bits: past
    // MAX_NUMBER_POWER_BITS the power stays as it is, as in `convert_power`
    // (`(sqrt(1/3))^(7^8 + 7)` would need (1/3)^2882404, found by `tests/fuzz.rs`).
    let coefficient_bits = replacement
        .terms()
        .map(|(_, coefficient)| coefficient.numer().bits().max(coefficient.denom().bits()))
        .max()
        .unwrap_or(0);
    if times == 0
        || power_terms_bound(replacement.n_terms(), u64::from(times)) > MAX_REDUCTION_TERMS
        || coefficient_bits.saturating_mul(u64::from(times)) > MAX_NUMBER_POWER_BITS
    {
        return poly.clone();
    }
    let n_vars = poly.n_vars().max(replacement.n_vars());
    let mut groups: std::collections::BTreeMap<u32, Vec<(Vec<u32>, Rational)>> =
        std::collections::BTreeMap::new();
    for (exponents, coefficient) in poly.terms() {
        let mut reduced = exponents.to_vec();
        let power = reduced[index];
        reduced[index] = power % degree;
        groups
            .entry(power / degree)
            .or_default()
            .push((reduced, coefficient.clone()));
    }
    let mut result = Poly::zero(n_vars);
    for (times, terms) in groups {
        result = &result + &(&Poly::from_terms(n_vars, terms) * &replacement.pow(times));
    }
    result
}
