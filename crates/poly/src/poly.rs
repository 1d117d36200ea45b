//! The sparse multivariate polynomial type [`Poly`] and its ring arithmetic.
//!
//! Architecture invariant: a `Poly` in `n_vars` variables stores its terms
//! in one flat exponent array (`n_vars` exponents per term) and one
//! coefficient array, sorted strictly decreasing in **lexicographic order
//! with variable 0 most significant**, with no zero coefficient and no
//! repeated exponent vector. The representation is therefore canonical and
//! the derived `PartialEq`/`Eq`/`Hash` are mathematical equality.
//!
//! Why lex and not graded reverse lex: every algorithm of this crate that
//! is not plain arithmetic (pseudo-remainders, subresultants, recursive
//! gcd, square-free decomposition) views a polynomial as univariate in one
//! main variable with polynomial coefficients. In lex order the leading
//! term is the leading term in variable 0, and the terms sharing a power of
//! any variable stay in relative order when that power is split off, so
//! `coefficients_in` and `leading_coefficient_in` need no re-sorting. Lex is
//! also the order a reader expects in printed output (descending degree in
//! the first variable).
//!
//! Binary operations on polynomials with different `n_vars` never panic:
//! the one with fewer variables is read as not depending on the extra ones
//! and the result has the larger `n_vars`.

use std::borrow::Cow;
use std::cmp::Ordering;
use std::collections::BTreeMap;
use std::fmt;
use std::ops::{Add, Mul, Neg, Sub};

use crate::error::PolyError;
use crate::rational::Rational;

/// A polynomial over Q in the variables `x_0, …, x_{n_vars-1}`.
///
/// ```
/// use symlab_poly::{Poly, Rational};
/// let x = Poly::var(0, 2);
/// let y = Poly::var(1, 2);
/// let square = (&x + &y).pow(2);
/// assert_eq!(square.n_terms(), 3);
/// assert_eq!(square.to_string(), "x0^2 + 2*x0*x1 + x1^2");
/// assert_eq!(square.degree(0), 2);
/// assert_eq!(square.evaluate(1, &Rational::from(1)).to_string(), "x0^2 + 2*x0 + 1");
/// ```
#[derive(Clone, PartialEq, Eq, Hash)]
pub struct Poly {
    n_vars: usize,
    /// Exponents of all terms, concatenated: term `i` owns
    /// `exponents[i * n_vars..(i + 1) * n_vars]`.
    exponents: Vec<u32>,
    /// One nonzero coefficient per term, in term order.
    coefficients: Vec<Rational>,
}

/// Adds two exponents. Exponents are `u32`; a product whose exponent would
/// exceed `u32::MAX` cannot be represented (see the crate's limits).
pub(crate) fn add_exponents(left: u32, right: u32) -> u32 {
    left.checked_add(right)
        .expect("symlab-poly: exponent above u32::MAX (polynomial too large to represent)")
}

impl Poly {
    /// The zero polynomial in `n_vars` variables.
    pub fn zero(n_vars: usize) -> Poly {
        Poly {
            n_vars,
            exponents: Vec::new(),
            coefficients: Vec::new(),
        }
    }

    /// The constant 1.
    pub fn one(n_vars: usize) -> Poly {
        Poly::constant(Rational::one(), n_vars)
    }

    /// The constant polynomial `value` (the zero polynomial when `value` is 0).
    pub fn constant(value: Rational, n_vars: usize) -> Poly {
        if value.is_zero() {
            return Poly::zero(n_vars);
        }
        Poly {
            n_vars,
            exponents: vec![0; n_vars],
            coefficients: vec![value],
        }
    }

    /// The variable `x_index`. The result has `max(n_vars, index + 1)`
    /// variables, so an index out of range widens instead of failing.
    pub fn var(index: usize, n_vars: usize) -> Poly {
        let n_vars = n_vars.max(index.saturating_add(1));
        let mut exponents = vec![0; n_vars];
        if let Some(exponent) = exponents.get_mut(index) {
            *exponent = 1;
        }
        Poly {
            n_vars,
            exponents,
            coefficients: vec![Rational::one()],
        }
    }

    /// The single term `coefficient * x^exponents`; `exponents` shorter than
    /// `n_vars` is padded with zeros, longer widens the polynomial.
    pub fn monomial(exponents: &[u32], coefficient: Rational, n_vars: usize) -> Poly {
        Poly::from_terms(n_vars, vec![(exponents.to_vec(), coefficient)])
    }

    /// Builds a polynomial from terms in any order: like terms are added,
    /// zero coefficients dropped, and the terms sorted. Exponent vectors
    /// shorter than `n_vars` are padded with zeros; a longer one widens the
    /// polynomial to its length.
    pub fn from_terms(n_vars: usize, terms: Vec<(Vec<u32>, Rational)>) -> Poly {
        let n_vars = terms
            .iter()
            .map(|(exponents, _)| exponents.len())
            .max()
            .unwrap_or(0)
            .max(n_vars);
        let mut flat_exponents = Vec::with_capacity(terms.len() * n_vars);
        let mut coefficients = Vec::with_capacity(terms.len());
        for (exponents, coefficient) in terms {
            flat_exponents.extend_from_slice(&exponents);
            flat_exponents.extend(std::iter::repeat_n(0, n_vars - exponents.len()));
            coefficients.push(coefficient);
        }
        Poly::from_unsorted_parts(n_vars, flat_exponents, coefficients)
    }

    /// Normalises flat, unsorted parts: sort, combine like terms, drop zeros.
    pub(crate) fn from_unsorted_parts(
        n_vars: usize,
        exponents: Vec<u32>,
        coefficients: Vec<Rational>,
    ) -> Poly {
        let term_count = coefficients.len();
        let exponents_of = |index: usize| &exponents[index * n_vars..(index + 1) * n_vars];
        let mut order: Vec<usize> = (0..term_count).collect();
        order.sort_unstable_by(|&left, &right| exponents_of(right).cmp(exponents_of(left)));
        let mut result = Poly::zero(n_vars);
        let mut coefficients: Vec<Option<Rational>> = coefficients.into_iter().map(Some).collect();
        let mut position = 0;
        while position < term_count {
            let first = order[position];
            let mut sum = coefficients[first].take().unwrap_or_else(Rational::zero);
            let mut next = position + 1;
            while next < term_count && exponents_of(order[next]) == exponents_of(first) {
                if let Some(coefficient) = coefficients[order[next]].take() {
                    sum += coefficient;
                }
                next += 1;
            }
            if !sum.is_zero() {
                result.exponents.extend_from_slice(exponents_of(first));
                result.coefficients.push(sum);
            }
            position = next;
        }
        result
    }

    /// Appends a term that is known to be smaller than every term present.
    pub(crate) fn push_term_unchecked(&mut self, exponents: &[u32], coefficient: Rational) {
        debug_assert_eq!(exponents.len(), self.n_vars);
        debug_assert!(!coefficient.is_zero());
        debug_assert!(
            self.n_terms() == 0 || self.exponents_of(self.n_terms() - 1) > exponents,
            "terms must be pushed in decreasing order"
        );
        self.exponents.extend_from_slice(exponents);
        self.coefficients.push(coefficient);
    }

    /// The number of variables.
    pub fn n_vars(&self) -> usize {
        self.n_vars
    }

    /// The number of (nonzero) terms.
    pub fn n_terms(&self) -> usize {
        self.coefficients.len()
    }

    /// The exponent vector of term `term_index`.
    fn exponents_of(&self, term_index: usize) -> &[u32] {
        &self.exponents[term_index * self.n_vars..(term_index + 1) * self.n_vars]
    }

    /// The terms as `(exponents, coefficient)`, leading (largest) term first.
    pub fn terms(&self) -> impl ExactSizeIterator<Item = (&[u32], &Rational)> + '_ {
        (0..self.n_terms()).map(move |index| (self.exponents_of(index), &self.coefficients[index]))
    }

    /// The coefficients in term order.
    pub fn coefficients(&self) -> &[Rational] {
        &self.coefficients
    }

    /// True for the zero polynomial.
    pub fn is_zero(&self) -> bool {
        self.coefficients.is_empty()
    }

    /// True for the constant 1.
    pub fn is_one(&self) -> bool {
        self.constant_value().is_some_and(|value| value.is_one())
    }

    /// True when no variable occurs (zero counts as constant).
    pub fn is_constant(&self) -> bool {
        match self.n_terms() {
            0 => true,
            1 => self.exponents.iter().all(|&exponent| exponent == 0),
            _ => false,
        }
    }

    /// The value of a constant polynomial (0 for the zero polynomial),
    /// `None` when a variable occurs.
    pub fn constant_value(&self) -> Option<Rational> {
        if !self.is_constant() {
            return None;
        }
        Some(
            self.coefficients
                .first()
                .cloned()
                .unwrap_or_else(Rational::zero),
        )
    }

    /// The exponents of the leading term in lex order, `None` for zero.
    pub fn leading_exponents(&self) -> Option<&[u32]> {
        (!self.is_zero()).then(|| self.exponents_of(0))
    }

    /// The coefficient of the leading term in lex order (0 for zero).
    pub fn leading_coefficient(&self) -> Rational {
        self.coefficients
            .first()
            .cloned()
            .unwrap_or_else(Rational::zero)
    }

    /// True when `variable` occurs with a positive exponent.
    pub fn depends_on(&self, variable: usize) -> bool {
        self.degree(variable) > 0
    }

    /// The variables that occur, in increasing order.
    pub fn used_variables(&self) -> Vec<usize> {
        (0..self.n_vars)
            .filter(|&variable| self.depends_on(variable))
            .collect()
    }

    /// The degree in `variable` (0 for the zero polynomial and for a
    /// variable index at or beyond `n_vars`).
    pub fn degree(&self, variable: usize) -> u32 {
        if variable >= self.n_vars {
            return 0;
        }
        (0..self.n_terms())
            .map(|index| self.exponents[index * self.n_vars + variable])
            .max()
            .unwrap_or(0)
    }

    /// The total degree, the largest sum of exponents of a term (0 for zero).
    pub fn total_degree(&self) -> u64 {
        (0..self.n_terms())
            .map(|index| {
                self.exponents_of(index)
                    .iter()
                    .map(|&exponent| exponent as u64)
                    .sum()
            })
            .max()
            .unwrap_or(0)
    }

    /// The coefficients of `self` seen as a polynomial in `variable`: entry
    /// `k` is the coefficient of `variable^k`, a polynomial (in the same
    /// `n_vars`) that does not depend on `variable`. The length is
    /// `degree(variable) + 1`, so the zero polynomial gives `[0]`.
    pub fn coefficients_in(&self, variable: usize) -> Vec<Poly> {
        if variable >= self.n_vars {
            return vec![self.clone()];
        }
        let mut buckets = vec![Poly::zero(self.n_vars); self.degree(variable) as usize + 1];
        let mut scratch = vec![0; self.n_vars];
        for (exponents, coefficient) in self.terms() {
            scratch.copy_from_slice(exponents);
            let power = scratch[variable] as usize;
            scratch[variable] = 0;
            // Lex order restricted to terms with one power of `variable` is
            // unchanged by zeroing that power, so pushing keeps each sorted.
            buckets[power].push_term_unchecked(&scratch, coefficient.clone());
        }
        buckets
    }

    /// The nonzero coefficients of `self` seen as a polynomial in
    /// `variable`, as `(power, coefficient)` in increasing power. Unlike
    /// [`Poly::coefficients_in`] the size does not grow with the degree, so
    /// this is the one to use for sparse polynomials such as `x^1000 + 1`.
    pub fn nonzero_coefficients_in(&self, variable: usize) -> Vec<(u32, Poly)> {
        if self.is_zero() {
            return Vec::new();
        }
        if variable >= self.n_vars {
            return vec![(0, self.clone())];
        }
        let mut buckets: BTreeMap<u32, Poly> = BTreeMap::new();
        let mut scratch = vec![0; self.n_vars];
        for (exponents, coefficient) in self.terms() {
            scratch.copy_from_slice(exponents);
            let power = scratch[variable];
            scratch[variable] = 0;
            buckets
                .entry(power)
                .or_insert_with(|| Poly::zero(self.n_vars))
                .push_term_unchecked(&scratch, coefficient.clone());
        }
        buckets.into_iter().collect()
    }

    /// The inverse of [`Poly::coefficients_in`]: `Σ coefficients[k] * variable^k`.
    pub fn from_coefficients_in(variable: usize, coefficients: &[Poly], n_vars: usize) -> Poly {
        let mut sum = Poly::zero(n_vars.max(variable + 1));
        for (power, coefficient) in coefficients.iter().enumerate() {
            let power = u32::try_from(power).unwrap_or(u32::MAX);
            sum = &sum + &coefficient.shift_in(variable, power);
        }
        sum
    }

    /// The leading coefficient in `variable`: the coefficient of
    /// `variable^degree(variable)`, a polynomial free of `variable`.
    pub fn leading_coefficient_in(&self, variable: usize) -> Poly {
        let degree = self.degree(variable);
        self.coefficient_of_power(variable, degree)
    }

    /// The coefficient of `variable^power` (free of `variable`).
    pub fn coefficient_of_power(&self, variable: usize, power: u32) -> Poly {
        if variable >= self.n_vars {
            return if power == 0 {
                self.clone()
            } else {
                Poly::zero(self.n_vars)
            };
        }
        let mut result = Poly::zero(self.n_vars);
        let mut scratch = vec![0; self.n_vars];
        for (exponents, coefficient) in self.terms() {
            if exponents[variable] == power {
                scratch.copy_from_slice(exponents);
                scratch[variable] = 0;
                result.push_term_unchecked(&scratch, coefficient.clone());
            }
        }
        result
    }

    /// `self * variable^power`.
    pub fn shift_in(&self, variable: usize, power: u32) -> Poly {
        if power == 0 || self.is_zero() {
            return self.extend_vars(variable + 1);
        }
        let mut exponents = vec![0; self.n_vars.max(variable + 1)];
        exponents[variable] = power;
        self.multiply_by_term(&exponents, &Rational::one())
    }

    /// `self * coefficient * x^exponents` (order preserving, no sort).
    pub(crate) fn multiply_by_term(&self, exponents: &[u32], coefficient: &Rational) -> Poly {
        let widened = self.extend_vars(exponents.len());
        let n_vars = widened.n_vars;
        if coefficient.is_zero() {
            return Poly::zero(n_vars);
        }
        let mut result = Poly {
            n_vars,
            exponents: Vec::with_capacity(widened.exponents.len()),
            coefficients: Vec::with_capacity(widened.n_terms()),
        };
        for (term_exponents, term_coefficient) in widened.terms() {
            result
                .exponents
                .extend(
                    term_exponents
                        .iter()
                        .enumerate()
                        .map(|(variable, &exponent)| {
                            add_exponents(exponent, exponents.get(variable).copied().unwrap_or(0))
                        }),
                );
            result.coefficients.push(term_coefficient * coefficient);
        }
        result
    }

    /// `value * self`.
    pub fn scale(&self, value: &Rational) -> Poly {
        if value.is_zero() {
            return Poly::zero(self.n_vars);
        }
        if value.is_one() {
            return self.clone();
        }
        Poly {
            n_vars: self.n_vars,
            exponents: self.exponents.clone(),
            coefficients: self
                .coefficients
                .iter()
                .map(|coefficient| coefficient * value)
                .collect(),
        }
    }

    /// `self^exponent` by repeated squaring; `p^0 = 1` (also for `p = 0`).
    pub fn pow(&self, exponent: u32) -> Poly {
        let mut result = Poly::one(self.n_vars);
        let mut square = self.clone();
        let mut remaining = exponent;
        while remaining > 0 {
            if remaining & 1 == 1 {
                result = &result * &square;
            }
            remaining >>= 1;
            if remaining > 0 {
                square = &square * &square;
            }
        }
        result
    }

    /// The partial derivative with respect to `variable`.
    pub fn derivative(&self, variable: usize) -> Poly {
        let mut result = Poly::zero(self.n_vars);
        if variable >= self.n_vars {
            return result;
        }
        let mut scratch = vec![0; self.n_vars];
        for (exponents, coefficient) in self.terms() {
            let power = exponents[variable];
            if power == 0 {
                continue;
            }
            scratch.copy_from_slice(exponents);
            scratch[variable] = power - 1;
            // Lowering the same variable by one in every surviving term
            // keeps their lex order.
            result.push_term_unchecked(&scratch, coefficient * &Rational::from(power));
        }
        result
    }

    /// Substitutes the number `value` for `variable`; the result keeps
    /// `n_vars` and no longer depends on `variable`.
    pub fn evaluate(&self, variable: usize, value: &Rational) -> Poly {
        if variable >= self.n_vars || !self.depends_on(variable) {
            return self.clone();
        }
        let mut powers: BTreeMap<u32, Rational> = BTreeMap::new();
        let mut exponents = Vec::with_capacity(self.exponents.len());
        let mut coefficients = Vec::with_capacity(self.n_terms());
        for (term_exponents, coefficient) in self.terms() {
            let power = term_exponents[variable];
            let factor = powers
                .entry(power)
                .or_insert_with(|| value.pow(power as i64).unwrap_or_else(Rational::zero));
            if factor.is_zero() {
                continue;
            }
            exponents.extend_from_slice(term_exponents);
            let last = exponents.len() - self.n_vars + variable;
            exponents[last] = 0;
            coefficients.push(coefficient * &*factor);
        }
        Poly::from_unsorted_parts(self.n_vars, exponents, coefficients)
    }

    /// Substitutes the polynomial `replacement` for `variable` (Horner's
    /// scheme in `variable`).
    pub fn substitute(&self, variable: usize, replacement: &Poly) -> Poly {
        if !self.depends_on(variable) {
            return self.extend_vars(replacement.n_vars);
        }
        let coefficients = self.coefficients_in(variable);
        let mut result = Poly::zero(self.n_vars.max(replacement.n_vars));
        for coefficient in coefficients.iter().rev() {
            result = &(&result * replacement) + coefficient;
        }
        result
    }

    /// The exact value at the point `values` (variable `i` takes
    /// `values[i]`); `None` when a variable that occurs has no value.
    pub fn evaluate_all(&self, values: &[Rational]) -> Option<Rational> {
        let mut total = Rational::zero();
        for (exponents, coefficient) in self.terms() {
            let mut term = coefficient.clone();
            for (variable, &exponent) in exponents.iter().enumerate() {
                if exponent > 0 {
                    term *= values.get(variable)?.pow(exponent as i64)?;
                }
            }
            total += term;
        }
        Some(total)
    }

    /// The value at the point `values` (variable `i` takes `values[i]`) in
    /// floating point. A variable without a value that actually occurs makes
    /// the result NaN.
    pub fn eval_f64(&self, values: &[f64]) -> f64 {
        self.terms()
            .map(|(exponents, coefficient)| {
                let mut term = coefficient.to_f64();
                for (variable, &exponent) in exponents.iter().enumerate() {
                    if exponent == 0 {
                        continue;
                    }
                    let base = values.get(variable).copied().unwrap_or(f64::NAN);
                    term *= match i32::try_from(exponent) {
                        Ok(small) => base.powi(small),
                        Err(_) => base.powf(exponent as f64),
                    };
                }
                term
            })
            .sum()
    }

    /// The rational content: the positive rational `c` of largest size such
    /// that `self / c` has coprime integer coefficients, with the sign of
    /// the leading coefficient. So `self = content * primitive_part` and the
    /// primitive part has a positive leading coefficient. 0 for zero.
    pub fn content(&self) -> Rational {
        let mut content = Rational::zero();
        for coefficient in &self.coefficients {
            content = content.gcd(coefficient);
        }
        if self.leading_coefficient().is_negative() {
            -content
        } else {
            content
        }
    }

    /// `self / content()`: integer coefficients with gcd 1 and a positive
    /// leading coefficient (zero stays zero).
    pub fn primitive_part(&self) -> Poly {
        match self.content().recip() {
            Some(inverse) => self.scale(&inverse),
            None => self.clone(),
        }
    }

    /// Both [`Poly::content`] and [`Poly::primitive_part`].
    pub fn content_and_primitive_part(&self) -> (Rational, Poly) {
        let content = self.content();
        let primitive = match content.recip() {
            Some(inverse) => self.scale(&inverse),
            None => self.clone(),
        };
        (content, primitive)
    }

    /// `self / leading_coefficient()` (zero stays zero).
    pub fn monic(&self) -> Poly {
        match self.leading_coefficient().recip() {
            Some(inverse) => self.scale(&inverse),
            None => self.clone(),
        }
    }

    /// The same polynomial in `n_vars` variables (the new ones do not
    /// occur). Never removes variables: a smaller `n_vars` is ignored.
    pub fn extend_vars(&self, n_vars: usize) -> Poly {
        if n_vars <= self.n_vars {
            return self.clone();
        }
        let mut exponents = Vec::with_capacity(self.n_terms() * n_vars);
        for (term_exponents, _) in self.terms() {
            exponents.extend_from_slice(term_exponents);
            exponents.extend(std::iter::repeat_n(0, n_vars - self.n_vars));
        }
        // Appending zero exponents keeps lex order.
        Poly {
            n_vars,
            exponents,
            coefficients: self.coefficients.clone(),
        }
    }

    /// Renames variables: old variable `i` becomes `mapping[i]` in a
    /// polynomial with `new_n_vars` variables. Mapping two variables to the
    /// same index multiplies their powers (the substitution `x_j = x_k`).
    ///
    /// Errors: `mapping` shorter than `n_vars`, or a target that is not
    /// below `new_n_vars`, give [`PolyError::VariableOutOfRange`] — except
    /// for variables that do not occur, whose mapping is never consulted.
    pub fn remap_vars(&self, mapping: &[usize], new_n_vars: usize) -> Result<Poly, PolyError> {
        for variable in self.used_variables() {
            match mapping.get(variable) {
                None => {
                    return Err(PolyError::VariableOutOfRange {
                        variable,
                        n_vars: mapping.len(),
                    });
                }
                Some(&target) if target >= new_n_vars => {
                    return Err(PolyError::VariableOutOfRange {
                        variable: target,
                        n_vars: new_n_vars,
                    });
                }
                Some(_) => {}
            }
        }
        let mut exponents = vec![0; self.n_terms() * new_n_vars];
        for (term_index, (term_exponents, _)) in self.terms().enumerate() {
            let row = &mut exponents[term_index * new_n_vars..(term_index + 1) * new_n_vars];
            for (variable, &exponent) in term_exponents.iter().enumerate() {
                if exponent > 0 {
                    let target = mapping[variable];
                    row[target] = add_exponents(row[target], exponent);
                }
            }
        }
        Ok(Poly::from_unsorted_parts(
            new_n_vars,
            exponents,
            self.coefficients.clone(),
        ))
    }

    /// Formats with the given variable names (`x{i}` for missing names),
    /// e.g. `3*x^2*y - y + 1/2`.
    pub fn to_string_with_names(&self, names: &[&str]) -> String {
        if self.is_zero() {
            return "0".to_string();
        }
        let mut text = String::new();
        for (term_index, (exponents, coefficient)) in self.terms().enumerate() {
            let magnitude = coefficient.abs();
            if term_index == 0 {
                if coefficient.is_negative() {
                    text.push('-');
                }
            } else if coefficient.is_negative() {
                text.push_str(" - ");
            } else {
                text.push_str(" + ");
            }
            let mut factors: Vec<String> = Vec::new();
            let is_constant_term = exponents.iter().all(|&exponent| exponent == 0);
            if !magnitude.is_one() || is_constant_term {
                factors.push(magnitude.to_string());
            }
            for (variable, &exponent) in exponents.iter().enumerate() {
                if exponent == 0 {
                    continue;
                }
                let name = names
                    .get(variable)
                    .map(|name| name.to_string())
                    .unwrap_or_else(|| format!("x{variable}"));
                if exponent == 1 {
                    factors.push(name);
                } else {
                    factors.push(format!("{name}^{exponent}"));
                }
            }
            text.push_str(&factors.join("*"));
        }
        text
    }
}

/// Both operands widened to the larger number of variables.
fn widened_pair<'a>(left: &'a Poly, right: &'a Poly) -> (Cow<'a, Poly>, Cow<'a, Poly>) {
    let n_vars = left.n_vars.max(right.n_vars);
    let widen = |poly: &'a Poly| {
        if poly.n_vars == n_vars {
            Cow::Borrowed(poly)
        } else {
            Cow::Owned(poly.extend_vars(n_vars))
        }
    };
    (widen(left), widen(right))
}

/// `left + sign * right` by merging the two sorted term lists.
fn add_scaled(left: &Poly, right: &Poly, subtract: bool) -> Poly {
    let (left, right) = widened_pair(left, right);
    let n_vars = left.n_vars;
    let mut result = Poly {
        n_vars,
        exponents: Vec::with_capacity(left.exponents.len() + right.exponents.len()),
        coefficients: Vec::with_capacity(left.n_terms() + right.n_terms()),
    };
    let signed = |coefficient: &Rational| {
        if subtract {
            -coefficient
        } else {
            coefficient.clone()
        }
    };
    let (mut left_index, mut right_index) = (0, 0);
    while left_index < left.n_terms() && right_index < right.n_terms() {
        let left_exponents = left.exponents_of(left_index);
        let right_exponents = right.exponents_of(right_index);
        match left_exponents.cmp(right_exponents) {
            Ordering::Greater => {
                result.exponents.extend_from_slice(left_exponents);
                result
                    .coefficients
                    .push(left.coefficients[left_index].clone());
                left_index += 1;
            }
            Ordering::Less => {
                result.exponents.extend_from_slice(right_exponents);
                result
                    .coefficients
                    .push(signed(&right.coefficients[right_index]));
                right_index += 1;
            }
            Ordering::Equal => {
                let sum = if subtract {
                    &left.coefficients[left_index] - &right.coefficients[right_index]
                } else {
                    &left.coefficients[left_index] + &right.coefficients[right_index]
                };
                if !sum.is_zero() {
                    result.exponents.extend_from_slice(left_exponents);
                    result.coefficients.push(sum);
                }
                left_index += 1;
                right_index += 1;
            }
        }
    }
    for index in left_index..left.n_terms() {
        result.exponents.extend_from_slice(left.exponents_of(index));
        result.coefficients.push(left.coefficients[index].clone());
    }
    for index in right_index..right.n_terms() {
        result
            .exponents
            .extend_from_slice(right.exponents_of(index));
        result.coefficients.push(signed(&right.coefficients[index]));
    }
    result
}

fn add_polys(left: &Poly, right: &Poly) -> Poly {
    add_scaled(left, right, false)
}

fn subtract_polys(left: &Poly, right: &Poly) -> Poly {
    add_scaled(left, right, true)
}

/// Schoolbook product: all pairwise term products, then one sort that
/// combines like terms.
fn multiply_polys(left: &Poly, right: &Poly) -> Poly {
    let (left, right) = widened_pair(left, right);
    let n_vars = left.n_vars;
    if left.is_zero() || right.is_zero() {
        return Poly::zero(n_vars);
    }
    if left.n_terms() == 1 {
        return right.multiply_by_term(left.exponents_of(0), &left.coefficients[0]);
    }
    if right.n_terms() == 1 {
        return left.multiply_by_term(right.exponents_of(0), &right.coefficients[0]);
    }
    let product_count = left.n_terms() * right.n_terms();
    let mut exponents = Vec::with_capacity(product_count * n_vars);
    let mut coefficients = Vec::with_capacity(product_count);
    for (left_exponents, left_coefficient) in left.terms() {
        for (right_exponents, right_coefficient) in right.terms() {
            exponents.extend(
                left_exponents
                    .iter()
                    .zip(right_exponents)
                    .map(|(&a, &b)| add_exponents(a, b)),
            );
            coefficients.push(left_coefficient * right_coefficient);
        }
    }
    Poly::from_unsorted_parts(n_vars, exponents, coefficients)
}

fn negate_poly(poly: &Poly) -> Poly {
    Poly {
        n_vars: poly.n_vars,
        exponents: poly.exponents.clone(),
        coefficients: poly.coefficients.iter().map(|c| -c).collect(),
    }
}

/// Implements a binary operator for all owned/borrowed combinations.
macro_rules! forward_poly_operator {
    ($trait_name:ident, $method:ident, $function:ident) => {
        impl $trait_name<&Poly> for &Poly {
            type Output = Poly;
            fn $method(self, right: &Poly) -> Poly {
                $function(self, right)
            }
        }
        impl $trait_name<Poly> for Poly {
            type Output = Poly;
            fn $method(self, right: Poly) -> Poly {
                $function(&self, &right)
            }
        }
        impl $trait_name<&Poly> for Poly {
            type Output = Poly;
            fn $method(self, right: &Poly) -> Poly {
                $function(&self, right)
            }
        }
        impl $trait_name<Poly> for &Poly {
            type Output = Poly;
            fn $method(self, right: Poly) -> Poly {
                $function(self, &right)
            }
        }
    };
}

forward_poly_operator!(Add, add, add_polys);
forward_poly_operator!(Sub, sub, subtract_polys);
forward_poly_operator!(Mul, mul, multiply_polys);

impl Neg for Poly {
    type Output = Poly;
    fn neg(self) -> Poly {
        negate_poly(&self)
    }
}

impl Neg for &Poly {
    type Output = Poly;
    fn neg(self) -> Poly {
        negate_poly(self)
    }
}

/// A total, run-independent order: by number of variables, then term by
/// term from the leading term (exponents, then coefficient), then by the
/// number of terms. Used to list factors deterministically.
impl Ord for Poly {
    fn cmp(&self, other: &Self) -> Ordering {
        self.n_vars.cmp(&other.n_vars).then_with(|| {
            for ((left_exponents, left_coefficient), (right_exponents, right_coefficient)) in
                self.terms().zip(other.terms())
            {
                let by_term = left_exponents
                    .cmp(right_exponents)
                    .then_with(|| left_coefficient.cmp(right_coefficient));
                if by_term != Ordering::Equal {
                    return by_term;
                }
            }
            self.n_terms().cmp(&other.n_terms())
        })
    }
}

impl PartialOrd for Poly {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl fmt::Display for Poly {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        formatter.write_str(&self.to_string_with_names(&[]))
    }
}

impl fmt::Debug for Poly {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(formatter, "Poly[{}]({self})", self.n_vars)
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use proptest::prelude::*;

    /// `x`, `y`, `z` as variables 0, 1, 2 of a three-variable ring.
    pub(crate) fn xyz() -> (Poly, Poly, Poly) {
        (Poly::var(0, 3), Poly::var(1, 3), Poly::var(2, 3))
    }

    pub(crate) fn constant(value: i64) -> Poly {
        Poly::constant(Rational::from(value), 3)
    }

    pub(crate) fn text(poly: &Poly) -> String {
        poly.to_string_with_names(&["x", "y", "z"])
    }

    #[test]
    fn construction_normalises() {
        let poly = Poly::from_terms(
            2,
            vec![
                (vec![0, 1], Rational::from(2)),
                (vec![1], Rational::from(3)),
                (vec![0, 1], Rational::from(-2)),
                (vec![2, 0], Rational::from(1)),
                (vec![0, 0], Rational::zero()),
            ],
        );
        assert_eq!(poly.to_string(), "x0^2 + 3*x0");
        assert_eq!(poly.n_terms(), 2);
        assert_eq!(Poly::var(4, 2).n_vars(), 5);
        assert!(Poly::constant(Rational::zero(), 2).is_zero());
        assert_eq!(
            Poly::from_terms(1, vec![(vec![0, 0, 1], Rational::one())]).n_vars(),
            3
        );
    }

    #[test]
    fn arithmetic_and_printing() {
        let (x, y, _) = xyz();
        let one = constant(1);
        let product = (&x + &one) * (&x - &one);
        assert_eq!(text(&product), "x^2 - 1");
        assert_eq!(text(&(&x - &x)), "0");
        assert_eq!(text(&(-(&x * &y) + constant(2))), "-x*y + 2");
        assert_eq!(text(&(&x + &y).pow(3)), "x^3 + 3*x^2*y + 3*x*y^2 + y^3");
        assert_eq!(text(&x.pow(0)), "1");
        assert_eq!(text(&Poly::zero(3).pow(0)), "1");
        let half = Rational::new(1, 2).unwrap();
        assert_eq!(text(&x.scale(&half)), "1/2*x");
        assert_eq!(text(&x.scale(&-half.clone())), "-1/2*x");
        // Mismatched variable counts widen instead of panicking.
        let sum = Poly::var(0, 1) + Poly::var(1, 2);
        assert_eq!(sum.n_vars(), 2);
        assert_eq!(sum.to_string(), "x0 + x1");
    }

    #[test]
    fn structure_queries() {
        let (x, y, z) = xyz();
        let poly = &(&x.pow(2) * &y) + &(&x * &z.pow(3)) - constant(5);
        assert_eq!(poly.degree(0), 2);
        assert_eq!(poly.degree(2), 3);
        assert_eq!(poly.degree(7), 0);
        assert_eq!(poly.total_degree(), 4);
        assert_eq!(poly.used_variables(), vec![0, 1, 2]);
        let coefficients = poly.coefficients_in(0);
        assert_eq!(
            coefficients.iter().map(text).collect::<Vec<_>>(),
            vec!["-5", "z^3", "y"]
        );
        assert_eq!(Poly::from_coefficients_in(0, &coefficients, 3), poly);
        let sparse = poly.nonzero_coefficients_in(2);
        assert_eq!(
            sparse
                .iter()
                .map(|(power, c)| (*power, text(c)))
                .collect::<Vec<_>>(),
            vec![(0, "x^2*y - 5".to_string()), (3, "x".to_string())]
        );
        assert!(Poly::zero(3).nonzero_coefficients_in(0).is_empty());
        assert_eq!(text(&poly.leading_coefficient_in(2)), "x");
        assert_eq!(text(&poly.coefficient_of_power(1, 0)), "x*z^3 - 5");
        assert_eq!(Poly::zero(2).coefficients_in(1), vec![Poly::zero(2)]);
        assert_eq!(poly.constant_value(), None);
        assert_eq!(constant(4).constant_value(), Some(Rational::from(4)));
        assert_eq!(Poly::zero(3).constant_value(), Some(Rational::zero()));
        assert!(constant(1).is_one() && !x.is_one());
    }

    #[test]
    fn calculus_and_evaluation() {
        let (x, y, _) = xyz();
        let poly = &(&x.pow(3) * &y) + &(&x * &y.pow(2)) + constant(7);
        assert_eq!(text(&poly.derivative(0)), "3*x^2*y + y^2");
        assert_eq!(text(&poly.derivative(1)), "x^3 + 2*x*y");
        assert_eq!(text(&poly.derivative(2)), "0");
        let two = Rational::from(2);
        assert_eq!(text(&poly.evaluate(0, &two)), "2*y^2 + 8*y + 7");
        assert_eq!(text(&poly.evaluate(1, &Rational::zero())), "7");
        assert_eq!(poly.eval_f64(&[2.0, 3.0, 0.0]), 8.0 * 3.0 + 2.0 * 9.0 + 7.0);
        assert!(poly.eval_f64(&[2.0]).is_nan());
        assert_eq!(constant(3).eval_f64(&[]), 3.0);
        let point = [Rational::from(2), Rational::new(1, 3).unwrap()];
        assert_eq!(
            poly.evaluate_all(&point),
            Some(Rational::new(24 + 2 + 63, 9).unwrap())
        );
        assert_eq!(poly.evaluate_all(&point[..1]), None);
        assert_eq!(constant(3).evaluate_all(&[]), Some(Rational::from(3)));
        let substituted = poly.substitute(1, &(&x + &constant(1)));
        assert_eq!(text(&substituted), "x^4 + 2*x^3 + 2*x^2 + x + 7");
    }

    #[test]
    fn content_and_primitive_part() {
        let (x, y, _) = xyz();
        let poly = (&x * &y).scale(&Rational::new(-6, 5).unwrap())
            + x.scale(&Rational::new(4, 15).unwrap());
        assert_eq!(poly.content(), Rational::new(-2, 15).unwrap());
        assert_eq!(text(&poly.primitive_part()), "9*x*y - 2*x");
        assert_eq!(Poly::zero(1).content(), Rational::zero());
        assert!(Poly::zero(1).primitive_part().is_zero());
        assert_eq!(text(&poly.monic()), "x*y - 2/9*x");
    }

    #[test]
    fn renaming_variables() {
        let (x, y, z) = xyz();
        let poly = &(&x * &y.pow(2)) + &z;
        let renamed = poly.remap_vars(&[2, 0, 1], 3).unwrap();
        assert_eq!(text(&renamed), "x^2*z + y");
        let merged = poly.remap_vars(&[0, 0, 1], 2).unwrap();
        assert_eq!(merged.to_string(), "x0^3 + x1");
        assert_eq!(
            poly.remap_vars(&[0, 5, 1], 3),
            Err(PolyError::VariableOutOfRange {
                variable: 5,
                n_vars: 3
            })
        );
        assert!(poly.remap_vars(&[0], 3).is_err());
        assert_eq!(poly.extend_vars(5).n_vars(), 5);
        assert_eq!(
            poly.extend_vars(5).remap_vars(&[0, 1, 2, 3, 4], 3).unwrap(),
            poly
        );
    }

    /// Random polynomials with small coefficients in up to three variables.
    pub(crate) fn small_poly(max_terms: usize, max_degree: u32) -> impl Strategy<Value = Poly> {
        prop::collection::vec(
            (
                prop::collection::vec(0..=max_degree, 3),
                -5i64..=5,
                1i64..=3,
            ),
            0..=max_terms,
        )
        .prop_map(|terms| {
            Poly::from_terms(
                3,
                terms
                    .into_iter()
                    .map(|(exponents, numer, denom)| {
                        (
                            exponents,
                            Rational::new(numer, denom).unwrap_or_else(Rational::zero),
                        )
                    })
                    .collect(),
            )
        })
    }

    fn is_canonical(poly: &Poly) -> bool {
        let sorted = (1..poly.n_terms())
            .all(|index| poly.exponents_of(index - 1) > poly.exponents_of(index));
        sorted && poly.coefficients.iter().all(|c| !c.is_zero())
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 128, rng_seed: proptest::test_runner::RngSeed::Fixed(20_261_212), ..ProptestConfig::default() })]

        #[test]
        fn ring_laws(a in small_poly(5, 3), b in small_poly(5, 3), c in small_poly(4, 2)) {
            prop_assert_eq!(&a + &b, &b + &a);
            prop_assert_eq!(&a * &b, &b * &a);
            prop_assert_eq!(&(&a * &b) * &c, &a * &(&b * &c));
            prop_assert_eq!(&a * &(&b + &c), &(&a * &b) + &(&a * &c));
            prop_assert_eq!(&(&a - &b) + &b, a.clone());
            for value in [&a + &b, &a - &b, &a * &b, a.derivative(1), a.evaluate(0, &Rational::from(3))] {
                prop_assert!(is_canonical(&value), "{:?}", value);
            }
        }

        #[test]
        fn evaluation_is_a_homomorphism(a in small_poly(5, 3), b in small_poly(5, 3), point in prop::collection::vec(-3i64..=3, 3)) {
            let evaluate_all = |poly: &Poly| {
                let mut value = poly.clone();
                for (variable, &coordinate) in point.iter().enumerate() {
                    value = value.evaluate(variable, &Rational::from(coordinate));
                }
                value.constant_value().unwrap()
            };
            prop_assert_eq!(evaluate_all(&(&a * &b)), evaluate_all(&a) * evaluate_all(&b));
            let floats: Vec<f64> = point.iter().map(|&v| v as f64).collect();
            prop_assert!((a.eval_f64(&floats) - evaluate_all(&a).to_f64()).abs() < 1e-9);
        }

        #[test]
        fn derivative_obeys_leibniz(a in small_poly(4, 3), b in small_poly(4, 3)) {
            let left = (&a * &b).derivative(0);
            let right = &(&a.derivative(0) * &b) + &(&a * &b.derivative(0));
            prop_assert_eq!(left, right);
        }

        #[test]
        fn content_times_primitive_part_is_identity(a in small_poly(5, 3)) {
            let (content, primitive) = a.content_and_primitive_part();
            prop_assert_eq!(primitive.scale(&content), a.clone());
            if !a.is_zero() {
                prop_assert!(primitive.leading_coefficient().is_positive());
                prop_assert!(primitive.coefficients().iter().all(Rational::is_integer));
                prop_assert!(primitive.content().is_one());
            }
        }
    }
}
