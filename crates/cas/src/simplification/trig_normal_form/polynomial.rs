//! The polynomial route of the trig normal form: sparse polynomials in sines, cosines and
//! atoms with rational coefficients, so that expanding, reducing sine powers, differentiating,
//! substituting and reading off coefficients work on flat term tables instead of rebuilding
//! expression graphs (the Lagrange derivation of `symlab-mechanics` runs on them).
//!
//! Invariant: a [`TrigPolynomial`] is always in the trig normal form of the [module
//! documentation](super): fully expanded, like terms collected, no zero coefficient, every
//! monomial of degree ≤ 1 in the sine of each atom. Its kernels are atoms (symbols and
//! undefined functions such as φ₁(t), φ̇₁(t)), and `sin a`, `cos a` of an atom `a`. Because
//! that form is unique, [`TrigKernelTable::to_expr`] gives exactly the expression the
//! expression route gives for the same value. What cannot be represented (floats, fractional
//! powers, functions other than sin and cos, angles that are not integer combinations of atoms
//! with multiples up to [`MAX_ANGLE_MULTIPLE`], exponents past [`MAX_EXPONENT`], powers past
//! the engine's bounds for multiplying out and for step 3) makes
//! [`TrigKernelTable::polynomial_of`] return `None`, and callers fall back to the expression
//! route, which computes the result or refuses it with the engine's error.
//!
//! The steps on monomials `c·Π kᵢ^eᵢ`, kept as kernel-sorted exponent lists: step 1 when a
//! sine or cosine is read (multiple-angle and addition theorems as polynomial products),
//! step 2 as the product of monomials (exponents added kernel by kernel, like terms collected
//! in a hash table, zero coefficients dropped), and step 3 on every monomial made (a sine
//! power reduced by [`pythagorean_reduction`]).
//!
//! Polynomials and kernel ids of one table must not be used with another table.
//!
//! This is the quotient ring of trig polynomials, not the rational functions of `kernels.rs`
//! (`symlab_poly::Poly`): why the two stay apart (`docs/decisions/two-polynomial-rings.md`).

use std::collections::HashMap;
use std::convert::Infallible;
use std::hash::BuildHasherDefault;
use std::rc::Rc;

use rustc_hash::FxHasher;
use symlab_poly::Rational;

use crate::angle_addition::{self, AngleArithmetic, SineAndCosine};
use crate::calculus::time;
use crate::error::MathError;
use crate::expr::{Expr, FunctionKind, Pair, View};
use crate::ops::{cos, sin, try_product, try_sum};
use crate::transform::{MAX_EXPANDED_TERMS, expanded_power_terms};

use super::{MAX_ANGLE_MULTIPLE, exceeds_reduction_bound, pythagorean_reduction};

type FastMap<K, V> = HashMap<K, V, BuildHasherDefault<FxHasher>>;

/// The index of a kernel in its [`TrigKernelTable`].
pub type TrigKernelId = u32;

/// A monomial of a [`TrigPolynomial`]: its kernels with their nonzero exponents, sorted by
/// kernel. Monomials are made by a table only; read them with [`TrigMonomial::exponent_of`]
/// or as a slice.
#[derive(Clone, Debug, Default, PartialEq, Eq, Hash)]
pub struct TrigMonomial(Vec<(TrigKernelId, i32)>);

impl TrigMonomial {
    /// The exponent of the kernel `id` (0 if it does not occur).
    pub fn exponent_of(&self, id: TrigKernelId) -> i32 {
        exponent_in(self, id)
    }

    /// The monomial without the kernel `id` (still reduced: removing a factor keeps every
    /// sine power ≤ 1).
    pub fn without(&self, id: TrigKernelId) -> TrigMonomial {
        TrigMonomial(
            self.0
                .iter()
                .copied()
                .filter(|&(kernel, _)| kernel != id)
                .collect(),
        )
    }
}

impl std::ops::Deref for TrigMonomial {
    type Target = [(TrigKernelId, i32)];

    fn deref(&self) -> &[(TrigKernelId, i32)] {
        &self.0
    }
}

impl<'a> IntoIterator for &'a TrigMonomial {
    type Item = &'a (TrigKernelId, i32);
    type IntoIter = std::slice::Iter<'a, (TrigKernelId, i32)>;

    fn into_iter(self) -> Self::IntoIter {
        self.0.iter()
    }
}

/// What a kernel is.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
enum Kernel {
    /// A symbol or an undefined function value, e.g. `m`, `φ₁(t)`, `φ̇₁(t)`.
    Atom(Expr),
    /// `sin` of the atom with this id.
    Sin(TrigKernelId),
    /// `cos` of the atom with this id.
    Cos(TrigKernelId),
}

/// How an atom changes in time.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum TimeDependence {
    /// A constant: a parameter symbol, or a function value at a fixed argument.
    Constant,
    /// The time `t` itself (`dt/dt = 1`).
    Time,
    /// A function of time, φ₁(t); its derivative φ̇₁(t) is the atom with this id once it
    /// has been asked for.
    Moving(Option<TrigKernelId>),
}

/// One entry of a [`TrigKernelTable`].
#[derive(Clone, Debug)]
struct KernelEntry {
    kernel: Kernel,
    /// The kernel as an expression (`sin(φ₁(t))` for `Sin`).
    expr: Expr,
    /// For an atom, how it depends on time (not used for sin and cos: their atom says).
    time: TimeDependence,
    /// For an atom: its `Sin` and `Cos` kernels once made.
    sine_and_cosine: Option<(TrigKernelId, TrigKernelId)>,
}

/// How the derivative of one kernel is formed in [`TrigKernelTable::differentiate`].
#[derive(Clone, Copy, Default)]
struct ChainFactor {
    /// For `sin a` or `cos a`: the atom `a` (the derivative is `cos a` or `−sin a`).
    trig_of: Option<TrigKernelId>,
    /// The inner derivative of the chain rule, as an atom (φ̇₁ for d/dt of φ₁), if any.
    rate: Option<TrigKernelId>,
}

/// A polynomial in the kernels of one [`TrigKernelTable`], in the trig normal form.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TrigPolynomial {
    terms: FastMap<TrigMonomial, Rational>,
}

/// The kernels that the polynomials of one computation share, with the conversions from and
/// to expressions. Polynomials and kernel ids from different tables must not be mixed: an id
/// the table did not make panics, like an index out of bounds.
#[derive(Default)]
pub struct TrigKernelTable {
    entries: Vec<KernelEntry>,
    index: FastMap<Kernel, TrigKernelId>,
    converted: FastMap<Expr, Rc<TrigPolynomial>>,
    /// Set once an exponent passed [`MAX_EXPONENT`]: every polynomial of the table is then
    /// suspect, and [`TrigKernelTable::overflowed`] tells callers to take the expression path.
    overflow: std::cell::Cell<bool>,
}

/// The largest exponent a monomial holds (in absolute value). Larger ones, read from an
/// expression or made by a product, are refused (the expression path handles them), so
/// exponent arithmetic never overflows.
const MAX_EXPONENT: i64 = 1 << 20;

impl TrigPolynomial {
    /// The zero polynomial.
    pub fn zero() -> TrigPolynomial {
        TrigPolynomial::default()
    }

    /// The constant `value`.
    pub fn constant(value: Rational) -> TrigPolynomial {
        let mut result = TrigPolynomial::zero();
        result.add_term(TrigMonomial::default(), value);
        result
    }

    /// The number of terms.
    pub fn n_terms(&self) -> usize {
        self.terms.len()
    }

    /// Whether this is the zero polynomial (no terms).
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    /// The terms, in no particular order.
    pub fn terms(&self) -> impl Iterator<Item = (&TrigMonomial, &Rational)> {
        self.terms.iter()
    }

    /// Adds `coefficient · monomial`, where the monomial has no sine power above 1 (one
    /// taken from a polynomial of the same table, or a part of one).
    pub fn add_term(&mut self, monomial: TrigMonomial, coefficient: Rational) {
        if coefficient.is_zero() {
            return;
        }
        match self.terms.entry(monomial) {
            std::collections::hash_map::Entry::Occupied(mut slot) => {
                *slot.get_mut() += &coefficient;
                if slot.get().is_zero() {
                    slot.remove();
                }
            }
            std::collections::hash_map::Entry::Vacant(slot) => {
                slot.insert(coefficient);
            }
        }
    }

    /// `self += factor · other`.
    pub fn add_scaled(&mut self, other: &TrigPolynomial, factor: &Rational) {
        if factor.is_zero() {
            return;
        }
        for (monomial, coefficient) in &other.terms {
            self.add_term(monomial.clone(), coefficient * factor);
        }
    }

    /// `self + other`.
    pub fn plus(&self, other: &TrigPolynomial) -> TrigPolynomial {
        let mut result = self.clone();
        result.add_scaled(other, &Rational::one());
        result
    }

    /// `self − other`.
    pub fn minus(&self, other: &TrigPolynomial) -> TrigPolynomial {
        let mut result = self.clone();
        result.add_scaled(other, &-Rational::one());
        result
    }
}

impl TrigKernelTable {
    /// An empty table.
    pub fn new() -> TrigKernelTable {
        TrigKernelTable::default()
    }

    fn kernel(&mut self, kernel: Kernel, expr: Expr, time: TimeDependence) -> TrigKernelId {
        if let Some(&id) = self.index.get(&kernel) {
            return id;
        }
        let id = self.entries.len() as TrigKernelId;
        self.entries.push(KernelEntry {
            kernel,
            expr,
            time,
            sine_and_cosine: None,
        });
        self.index.insert(kernel, id);
        id
    }

    /// The kernel of an atom, or `None` if `atom` is not one this representation handles.
    fn atom(&mut self, atom: Expr) -> Option<TrigKernelId> {
        if let Some(&id) = self.index.get(&Kernel::Atom(atom)) {
            return Some(id);
        }
        let time_dependence = match atom.view() {
            View::Symbol(symbol) => {
                if symbol.constant().is_some() {
                    return None;
                }
                if atom == time_symbol() {
                    TimeDependence::Time
                } else {
                    TimeDependence::Constant
                }
            }
            View::Applied { argument, .. } => {
                if argument == time_symbol() {
                    TimeDependence::Moving(None)
                } else if argument.is_number() {
                    TimeDependence::Constant
                } else {
                    return None;
                }
            }
            _ => return None,
        };
        Some(self.kernel(Kernel::Atom(atom), atom, time_dependence))
    }

    /// Whether the atom is a kernel of this table (it occurred in something converted, or
    /// was asked for by [`TrigKernelTable::atom_id`]).
    pub fn has_atom(&self, atom: Expr) -> bool {
        self.index.contains_key(&Kernel::Atom(atom))
    }

    /// The kernel id of an atom expression (a symbol or undefined function), for
    /// differentiation; `None` if it is not an atom.
    pub fn atom_id(&mut self, atom: Expr) -> Option<TrigKernelId> {
        self.atom(atom)
    }

    /// The ids of `sin a` and `cos a` for the atom `a`.
    fn sine_and_cosine(&mut self, atom: TrigKernelId) -> (TrigKernelId, TrigKernelId) {
        if let Some(pair) = self.entries[atom as usize].sine_and_cosine {
            return pair;
        }
        let angle = self.entries[atom as usize].expr;
        let sine = self.kernel(Kernel::Sin(atom), sin(angle), TimeDependence::Constant);
        let cosine = self.kernel(Kernel::Cos(atom), cos(angle), TimeDependence::Constant);
        self.entries[atom as usize].sine_and_cosine = Some((sine, cosine));
        (sine, cosine)
    }

    /// `value` as a polynomial, or `None` if it has a part this representation cannot hold
    /// (see the module documentation). Conversions are remembered per node.
    pub fn polynomial_of(&mut self, value: Expr) -> Option<Rc<TrigPolynomial>> {
        let result = self.convert(value);
        if self.overflowed() { None } else { result }
    }

    /// Whether an exponent of some polynomial of this table passed the largest one a monomial
    /// holds, 2²⁰ (then its results must not be used).
    pub fn overflowed(&self) -> bool {
        self.overflow.get()
    }

    /// `exponent` if it is within [`MAX_EXPONENT`]; otherwise the table is marked overflowed.
    fn checked_exponent(&self, exponent: i64) -> i32 {
        if exponent.abs() > MAX_EXPONENT {
            self.overflow.set(true);
            return 0;
        }
        exponent as i32
    }

    /// Adds `extra` to the exponent of `id` in a sorted monomial.
    fn add_exponent(&self, monomial: &mut TrigMonomial, id: TrigKernelId, extra: i64) {
        let exponent = self.checked_exponent(i64::from(exponent_in(monomial, id)) + extra);
        set_exponent(monomial, id, exponent);
    }

    /// [`TrigKernelTable::polynomial_of`] without the overflow check, for the recursion.
    fn convert(&mut self, value: Expr) -> Option<Rc<TrigPolynomial>> {
        if let Some(known) = self.converted.get(&value) {
            return Some(Rc::clone(known));
        }
        let result = Rc::new(match value.view() {
            View::Number(number) => TrigPolynomial::constant(number.as_exact()?.clone()),
            View::Symbol(_) | View::Applied { .. } => {
                let id = self.atom(value)?;
                self.monomial_polynomial(TrigMonomial(vec![(id, 1)]))
            }
            View::Add { constant, terms } => {
                let mut sum = TrigPolynomial::constant(constant.as_exact()?.clone());
                for term in terms {
                    let coefficient = term.coefficient.as_rational()?;
                    let part = self.convert(term.rest)?;
                    sum.add_scaled(&part, coefficient);
                }
                sum
            }
            View::Mul {
                coefficient,
                factors,
            } => {
                let coefficient = coefficient.as_exact()?.clone();
                // The common case, a product of kernel powers (every term of a normal form):
                // one monomial, without multiplying polynomials.
                if let Some(monomial) = self.kernel_monomial(factors) {
                    let mut product = TrigPolynomial::zero();
                    self.add_reduced(&mut product, monomial, coefficient);
                    let product = Rc::new(product);
                    self.converted.insert(value, Rc::clone(&product));
                    return Some(product);
                }
                let mut product = TrigPolynomial::constant(coefficient);
                for factor in factors {
                    let power = self.power(factor.rest, factor.coefficient)?;
                    product = self.multiply(&product, &power);
                }
                product
            }
            View::Pow { base, exponent } => self.power(base, exponent)?,
            View::Function { kind, args } => match kind {
                FunctionKind::Sin => self.sine_and_cosine_of_angle(args[0])?.0,
                FunctionKind::Cos => self.sine_and_cosine_of_angle(args[0])?.1,
                _ => return None,
            },
        });
        self.converted.insert(value, Rc::clone(&result));
        Some(result)
    }

    /// The monomial of a product whose factors are all kernels (atoms, or sin and cos of
    /// atoms) to integer powers, negative ones only on atoms; `None` otherwise.
    fn kernel_monomial(&mut self, factors: &[Pair]) -> Option<TrigMonomial> {
        let mut monomial = TrigMonomial(Vec::with_capacity(factors.len()));
        for factor in factors {
            let exponent = factor.coefficient.as_i64()?;
            if exponent.abs() > MAX_EXPONENT {
                return None;
            }
            let id = match factor.rest.view() {
                View::Symbol(_) | View::Applied { .. } => self.atom(factor.rest)?,
                View::Function {
                    kind: kind @ (FunctionKind::Sin | FunctionKind::Cos),
                    args,
                } if exponent > 0 => {
                    let atom = match args[0].view() {
                        View::Symbol(_) | View::Applied { .. } => self.atom(args[0])?,
                        _ => return None,
                    };
                    let (sine, cosine) = self.sine_and_cosine(atom);
                    if kind == FunctionKind::Cos {
                        cosine
                    } else if exceeds_sine_reduction_bound(exponent) {
                        return None;
                    } else {
                        sine
                    }
                }
                _ => return None,
            };
            self.add_exponent(&mut monomial, id, exponent);
        }
        Some(monomial)
    }

    /// The polynomial `1·kernel` of one kernel.
    pub fn monomial(&self, id: TrigKernelId) -> TrigPolynomial {
        self.monomial_polynomial(TrigMonomial(vec![(id, 1)]))
    }

    fn monomial_polynomial(&self, monomial: TrigMonomial) -> TrigPolynomial {
        let mut result = TrigPolynomial::zero();
        self.add_reduced(&mut result, monomial, Rational::one());
        result
    }

    /// `base^exponent` for an integer exponent; a negative one only on an atom.
    fn power(&mut self, base: Expr, exponent: Expr) -> Option<TrigPolynomial> {
        let exponent = exponent.as_i64()?;
        if exponent.abs() > MAX_EXPONENT {
            return None;
        }
        if exponent < 0 {
            let id = match base.view() {
                View::Symbol(_) | View::Applied { .. } => self.atom(base)?,
                _ => return None,
            };
            return Some(self.monomial_polynomial(TrigMonomial(vec![(id, exponent as i32)])));
        }
        let base = self.convert(base)?;
        // The engine's bounds on multiplying out powers: beyond them the expression path
        // refuses with an error that says so.
        let too_large = if base.n_terms() >= 2 {
            expanded_power_terms(base.n_terms(), exponent) > MAX_EXPANDED_TERMS as f64
        } else {
            base.terms()
                .flat_map(|(monomial, _)| monomial.iter())
                .any(|&(id, power)| {
                    matches!(self.entries[id as usize].kernel, Kernel::Sin(_))
                        && exceeds_sine_reduction_bound(i64::from(power) * exponent)
                })
        };
        if too_large {
            return None;
        }
        Some(self.integer_power(&base, exponent as u32))
    }

    /// `base^exponent` by repeated squaring.
    fn integer_power(&self, base: &TrigPolynomial, mut exponent: u32) -> TrigPolynomial {
        let mut result = TrigPolynomial::constant(Rational::one());
        let mut square = base.clone();
        while exponent > 0 {
            if exponent & 1 == 1 {
                result = self.multiply(&result, &square);
            }
            exponent >>= 1;
            if exponent > 0 {
                square = self.multiply(&square, &square);
            }
        }
        result
    }

    /// `(sin angle, cos angle)` for an angle that is an integer combination of atoms, by the
    /// addition theorems (`angle_addition.rs`).
    fn sine_and_cosine_of_angle(
        &mut self,
        angle: Expr,
    ) -> Option<(TrigPolynomial, TrigPolynomial)> {
        let mut combination: Vec<(Expr, i64)> = Vec::new();
        linear_combination(angle, 1, &mut combination)?;
        let mut parts = Vec::with_capacity(combination.len());
        for (atom, multiple) in combination {
            if multiple == 0 {
                continue;
            }
            if multiple.unsigned_abs() > MAX_ANGLE_MULTIPLE.unsigned_abs() {
                return None;
            }
            let id = self.atom(atom)?;
            let (sine_id, cosine_id) = self.sine_and_cosine(id);
            let unit = SineAndCosine {
                sine: self.monomial_polynomial(TrigMonomial(vec![(sine_id, 1)])),
                cosine: self.monomial_polynomial(TrigMonomial(vec![(cosine_id, 1)])),
            };
            parts.push((unit, multiple));
        }
        let Ok(total) = angle_addition::of_combination(self, parts);
        let SineAndCosine { sine, cosine } = total.unwrap_or_else(|| SineAndCosine {
            sine: TrigPolynomial::zero(),
            cosine: TrigPolynomial::constant(Rational::one()),
        });
        Some((sine, cosine))
    }

    /// `left · right` (steps 2 and 3 of the normal form).
    pub fn multiply(&self, left: &TrigPolynomial, right: &TrigPolynomial) -> TrigPolynomial {
        let mut result = TrigPolynomial::zero();
        if left.terms.is_empty() || right.terms.is_empty() {
            return result;
        }
        result.terms.reserve(left.n_terms().max(right.n_terms()));
        for (left_monomial, left_coefficient) in &left.terms {
            for (right_monomial, right_coefficient) in &right.terms {
                let monomial = self.multiply_monomials(left_monomial, right_monomial);
                self.add_reduced(&mut result, monomial, left_coefficient * right_coefficient);
            }
        }
        result
    }

    /// The product of two monomials: exponents added kernel by kernel (step 2 of the normal form).
    fn multiply_monomials(&self, left: &TrigMonomial, right: &TrigMonomial) -> TrigMonomial {
        let mut result: Vec<(TrigKernelId, i32)> = Vec::with_capacity(left.len() + right.len());
        let (mut i, mut j) = (0, 0);
        while i < left.len() && j < right.len() {
            let (left_id, left_exponent) = left[i];
            let (right_id, right_exponent) = right[j];
            match left_id.cmp(&right_id) {
                std::cmp::Ordering::Less => {
                    result.push(left[i]);
                    i += 1;
                }
                std::cmp::Ordering::Greater => {
                    result.push(right[j]);
                    j += 1;
                }
                std::cmp::Ordering::Equal => {
                    let exponent =
                        self.checked_exponent(i64::from(left_exponent) + i64::from(right_exponent));
                    if exponent != 0 {
                        result.push((left_id, exponent));
                    }
                    i += 1;
                    j += 1;
                }
            }
        }
        result.extend_from_slice(&left[i..]);
        result.extend_from_slice(&right[j..]);
        TrigMonomial(result)
    }

    /// Adds `coefficient · monomial` to `sum` after step 3, for a monomial whose exponents
    /// may include a sine power above 1.
    fn add_reduced(&self, sum: &mut TrigPolynomial, monomial: TrigMonomial, coefficient: Rational) {
        let high_sine = monomial.iter().position(|&(id, exponent)| {
            exponent >= 2 && matches!(self.entries[id as usize].kernel, Kernel::Sin(_))
        });
        let Some(position) = high_sine else {
            sum.add_term(monomial, coefficient);
            return;
        };
        let (sine_id, exponent) = monomial[position];
        let Kernel::Sin(atom) = self.entries[sine_id as usize].kernel else {
            unreachable!("the position was found for a sine kernel");
        };
        let cosine_id = self.entries[atom as usize]
            .sine_and_cosine
            .expect("a sine kernel's atom knows its cosine")
            .1;
        // Step 3: sin^exponent = sin^remainder · Σ coefficient·cos^cosine_power.
        let (remainder, terms) = pythagorean_reduction(exponent.unsigned_abs());
        let mut reduced = monomial;
        set_exponent(&mut reduced, sine_id, remainder as i32);
        for (cosine_power, factor) in terms {
            let mut term = reduced.clone();
            self.add_exponent(&mut term, cosine_id, i64::from(cosine_power));
            self.add_reduced(sum, term, &coefficient * &factor);
        }
    }

    /// `∂value/∂variable` for the atom `variable`: a partial derivative, in which every other
    /// atom is independent of it (φ̇₁ of φ₁, and φ₁(t) of `t` too; [`TrigKernelTable::time_derivative`]
    /// is the total derivative in time).
    pub fn derivative(&mut self, value: &TrigPolynomial, variable: TrigKernelId) -> TrigPolynomial {
        let trig = self.entries[variable as usize].sine_and_cosine;
        self.differentiate(value, |_, id| {
            if id == variable {
                Some(ChainFactor::default())
            } else if trig.is_some_and(|(sine, cosine)| id == sine || id == cosine) {
                Some(ChainFactor {
                    trig_of: Some(variable),
                    rate: None,
                })
            } else {
                None
            }
        })
    }

    /// The total time derivative `d value/dt` (chain rule through every moving atom).
    pub fn time_derivative(&mut self, value: &TrigPolynomial) -> TrigPolynomial {
        self.differentiate(value, |table, id| {
            let (atom, is_trig) = match table.entries[id as usize].kernel {
                Kernel::Atom(_) => (id, false),
                Kernel::Sin(atom) | Kernel::Cos(atom) => (atom, true),
            };
            let rate = match table.entries[atom as usize].time {
                TimeDependence::Constant => return None,
                TimeDependence::Time => None,
                TimeDependence::Moving(Some(rate)) => Some(rate),
                TimeDependence::Moving(None) => Some(table.rate_of(atom)),
            };
            Some(ChainFactor {
                trig_of: is_trig.then_some(atom),
                rate,
            })
        })
    }

    /// The product rule over every factor of every term: `factor_rule` says, for a kernel,
    /// how its derivative is formed (`None`: it is constant), and each factor `k^e` with a
    /// derivative contributes `e·k^(e−1)·k'·(the other factors)`, where `k'` is 1 for an atom,
    /// `cos a` for `sin a` and `−sin a` for `cos a`, times the rate of the chain rule if any.
    fn differentiate(
        &mut self,
        value: &TrigPolynomial,
        mut factor_rule: impl FnMut(&mut TrigKernelTable, TrigKernelId) -> Option<ChainFactor>,
    ) -> TrigPolynomial {
        let mut result = TrigPolynomial::zero();
        for (monomial, coefficient) in &value.terms {
            for &(id, exponent) in monomial {
                let Some(chain) = factor_rule(self, id) else {
                    continue;
                };
                let mut term = monomial.clone();
                set_exponent(&mut term, id, exponent - 1);
                let mut factor = coefficient * &Rational::from(i64::from(exponent));
                if let Some(atom) = chain.trig_of {
                    let (sine, cosine) = self.entries[atom as usize]
                        .sine_and_cosine
                        .expect("a trig kernel's atom knows its pair");
                    if id == sine {
                        self.add_exponent(&mut term, cosine, 1);
                    } else {
                        self.add_exponent(&mut term, sine, 1);
                        factor = -factor;
                    }
                }
                if let Some(rate) = chain.rate {
                    self.add_exponent(&mut term, rate, 1);
                }
                self.add_reduced(&mut result, term, factor);
            }
        }
        result
    }

    /// The kernel of the time derivative of a moving atom (φ₁(t) → φ̇₁(t)), made and
    /// remembered on first use.
    fn rate_of(&mut self, atom: TrigKernelId) -> TrigKernelId {
        let expr = self.entries[atom as usize].expr;
        let rate_expr = expr.dot();
        let rate = self
            .atom(rate_expr)
            .expect("the derivative of a function of time is a function of time");
        self.entries[atom as usize].time = TimeDependence::Moving(Some(rate));
        rate
    }

    /// The polynomial with every atom of `replacements` replaced by its polynomial, all at
    /// once (like the engine's `subs_many`). `None` where that cannot be done on polynomials:
    /// a negative power of a replaced atom, or a replaced atom inside a sine or cosine (that
    /// would need the sine of its replacement).
    pub fn substitute(
        &self,
        value: &TrigPolynomial,
        replacements: &[(TrigKernelId, Rc<TrigPolynomial>)],
    ) -> Option<TrigPolynomial> {
        let trig_of_replaced: Vec<TrigKernelId> = replacements
            .iter()
            .filter_map(|&(atom, _)| self.entries[atom as usize].sine_and_cosine)
            .flat_map(|(sine, cosine)| [sine, cosine])
            .collect();
        let mut result = TrigPolynomial::zero();
        for (monomial, coefficient) in &value.terms {
            if monomial.iter().any(|(id, _)| trig_of_replaced.contains(id)) {
                return None;
            }
            let mut rest = monomial.clone();
            let mut product: Option<TrigPolynomial> = None;
            for (atom, replacement) in replacements {
                let exponent = exponent_in(monomial, *atom);
                if exponent == 0 {
                    continue;
                }
                set_exponent(&mut rest, *atom, 0);
                let power = self.integer_power(replacement, u32::try_from(exponent).ok()?);
                product = Some(match product {
                    None => power,
                    Some(earlier) => self.multiply(&earlier, &power),
                });
            }
            match product {
                None => result.add_term(monomial.clone(), coefficient.clone()),
                Some(product) => {
                    let rest = self.monomial_polynomial(rest);
                    result.add_scaled(&self.multiply(&rest, &product), coefficient);
                }
            }
        }
        Some(result)
    }

    /// The polynomial as an expression, in the trig normal form.
    pub fn to_expr(&self, value: &TrigPolynomial) -> Result<Expr, MathError> {
        let mut terms = Vec::with_capacity(value.terms.len());
        let mut factors = Vec::new();
        for (monomial, coefficient) in &value.terms {
            factors.clear();
            factors.push(Expr::rational(coefficient.clone()));
            for &(id, exponent) in monomial {
                let kernel = self.entries[id as usize].expr;
                factors.push(if exponent == 1 {
                    kernel
                } else {
                    kernel.try_pow(Expr::integer(i64::from(exponent)))?
                });
            }
            terms.push(try_product(&factors)?);
        }
        try_sum(&terms)
    }
}

/// The polynomials of a table as the arithmetic of the addition theorems (step 1).
impl AngleArithmetic for TrigKernelTable {
    type Value = TrigPolynomial;
    type Error = Infallible;

    fn product(
        &mut self,
        left: &TrigPolynomial,
        right: &TrigPolynomial,
    ) -> Result<TrigPolynomial, Infallible> {
        Ok(self.multiply(left, right))
    }
    fn sum(
        &mut self,
        mut left: TrigPolynomial,
        right: TrigPolynomial,
    ) -> Result<TrigPolynomial, Infallible> {
        left.add_scaled(&right, &Rational::one());
        Ok(left)
    }
    fn difference(
        &mut self,
        mut left: TrigPolynomial,
        right: TrigPolynomial,
    ) -> Result<TrigPolynomial, Infallible> {
        left.add_scaled(&right, &-Rational::one());
        Ok(left)
    }
    fn negative(&mut self, value: TrigPolynomial) -> Result<TrigPolynomial, Infallible> {
        Ok(TrigPolynomial::zero().minus(&value))
    }
}

/// The exponent of the kernel `id` in a monomial (0 if it does not occur).
fn exponent_in(monomial: &TrigMonomial, id: TrigKernelId) -> i32 {
    monomial
        .iter()
        .find(|&&(kernel, _)| kernel == id)
        .map_or(0, |&(_, exponent)| exponent)
}

/// The time `t`, made once (building a symbol looks its name up).
fn time_symbol() -> Expr {
    static TIME: std::sync::OnceLock<Expr> = std::sync::OnceLock::new();
    *TIME.get_or_init(time)
}

/// Collects `scale · angle` as (atom, integer multiple) pairs; `None` if the angle is not an
/// integer combination of atoms (a constant part, a rational multiple, a product).
fn linear_combination(angle: Expr, scale: i64, combination: &mut Vec<(Expr, i64)>) -> Option<()> {
    match angle.view() {
        View::Symbol(_) | View::Applied { .. } => {
            match combination.iter_mut().find(|(atom, _)| *atom == angle) {
                Some((_, multiple)) => *multiple = multiple.checked_add(scale)?,
                None => combination.push((angle, scale)),
            }
            Some(())
        }
        View::Add { constant, terms } => {
            if !constant.is_exact_zero() {
                return None;
            }
            for term in terms {
                let multiple = term.coefficient.as_i64()?.checked_mul(scale)?;
                linear_combination(term.rest, multiple, combination)?;
            }
            Some(())
        }
        View::Mul {
            coefficient,
            factors,
        } => {
            let [factor] = factors else {
                return None;
            };
            if !factor.coefficient.is_one() {
                return None;
            }
            let multiple = coefficient.as_i64()?.checked_mul(scale)?;
            linear_combination(factor.rest, multiple, combination)
        }
        _ => None,
    }
}

/// Sets the exponent of `id` in a sorted monomial (0 removes it).
fn set_exponent(monomial: &mut TrigMonomial, id: TrigKernelId, exponent: i32) {
    let monomial = &mut monomial.0;
    match monomial.binary_search_by_key(&id, |&(kernel, _)| kernel) {
        Ok(position) if exponent == 0 => {
            monomial.remove(position);
        }
        Ok(position) => monomial[position].1 = exponent,
        Err(_) if exponent == 0 => {}
        Err(position) => monomial.insert(position, (id, exponent)),
    }
}

/// Whether step 3 for `sin^power` is beyond its bound ([`exceeds_reduction_bound`]), where
/// the expression route refuses with an error.
fn exceeds_sine_reduction_bound(power: i64) -> bool {
    exceeds_reduction_bound(power.unsigned_abs())
}
