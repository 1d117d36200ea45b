//! Sparse polynomials in sines, cosines and atoms with rational coefficients: the fast
//! representation behind [`trig_normal_form`](crate::trig_normal_form) and the Lagrange
//! derivation, so that expanding, reducing sine powers, differentiating and reading off
//! coefficients work on flat term tables instead of rebuilding expression graphs.
//!
//! Invariant: a [`TrigPolynomial`] is always in the trig normal form of
//! [`normal_form`](crate::normal_form): fully expanded, like terms collected, no zero
//! coefficient, every monomial of degree ≤ 1 in the sine of each atom. Its kernels are atoms
//! (symbols and undefined functions such as φ₁(t), φ̇₁(t)), and `sin a`, `cos a` of an atom
//! `a`. Because that form is unique, [`KernelTable::to_expr`] gives exactly the expression the
//! generic rewrite of `normal_form` gives for the same value. What cannot be represented
//! (floats, fractional powers, functions other than sin and cos, angles that are not integer
//! combinations of atoms with multiples up to
//! [`MAX_ANGLE_MULTIPLE`](crate::normal_form::MAX_ANGLE_MULTIPLE), exponents past
//! [`MAX_EXPONENT`], powers past the engine's bound for multiplying out) makes
//! [`KernelTable::polynomial_of`] return `None`, and callers fall back to the generic path,
//! which computes the result or refuses it with the engine's error.
//!
//! The steps of the normal form (numbered in [`normal_form`](crate::normal_form)) on monomials
//! `c·Π kᵢ^eᵢ`, kept as kernel-sorted exponent lists: step 1 when a sine or cosine is read
//! (multiple-angle and addition theorems as polynomial products), step 2 as the product of
//! monomials (exponents added kernel by kernel, like terms collected in a hash table, zero
//! coefficients dropped), and step 3 on every monomial made (`sin^k a` with `k ≥ 2` written out
//! by the binomial theorem as `sin^(k mod 2) a · (1 − cos² a)^⌊k/2⌋`).

use std::collections::HashMap;
use std::hash::BuildHasherDefault;
use std::rc::Rc;

use rustc_hash::FxHasher;
use symlab_cas::{
    Expr, FunctionKind, MathError, Rational, View, cos, sin, time, try_product, try_sum,
};

use crate::normal_form::MAX_ANGLE_MULTIPLE;

type FastMap<K, V> = HashMap<K, V, BuildHasherDefault<FxHasher>>;

/// The index of a kernel in its [`KernelTable`].
pub(crate) type KernelId = u32;

/// A monomial's kernels with their nonzero exponents, sorted by kernel.
pub(crate) type Monomial = Vec<(KernelId, i32)>;

/// What a kernel is.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
enum Kernel {
    /// A symbol or an undefined function value, e.g. `m`, `φ₁(t)`, `φ̇₁(t)`.
    Atom(Expr),
    /// `sin` of the atom with this id.
    Sin(KernelId),
    /// `cos` of the atom with this id.
    Cos(KernelId),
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
    Moving(Option<KernelId>),
}

/// One entry of a [`KernelTable`].
#[derive(Clone, Debug)]
struct KernelEntry {
    kernel: Kernel,
    /// The kernel as an expression (`sin(φ₁(t))` for `Sin`).
    expr: Expr,
    /// For an atom, how it depends on time (not used for sin and cos: their atom says).
    time: TimeDependence,
    /// For an atom: its `Sin` and `Cos` kernels once made.
    sine_and_cosine: Option<(KernelId, KernelId)>,
}

/// How the derivative of one kernel is formed in [`KernelTable::differentiate`].
#[derive(Clone, Copy, Default)]
struct ChainFactor {
    /// For `sin a` or `cos a`: the atom `a` (the derivative is `cos a` or `−sin a`).
    trig_of: Option<KernelId>,
    /// The inner derivative of the chain rule, as an atom (φ̇₁ for d/dt of φ₁), if any.
    rate: Option<KernelId>,
}

/// A polynomial in the kernels of one [`KernelTable`], in the trig normal form.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct TrigPolynomial {
    terms: FastMap<Monomial, Rational>,
}

/// The kernels that the polynomials of one computation share, with the conversions from and
/// to expressions. Polynomials from different tables must not be mixed.
#[derive(Default)]
pub(crate) struct KernelTable {
    entries: Vec<KernelEntry>,
    index: FastMap<Kernel, KernelId>,
    converted: FastMap<Expr, Rc<TrigPolynomial>>,
    /// Set once an exponent passed [`MAX_EXPONENT`]: every polynomial of the table is then
    /// suspect, and [`KernelTable::overflowed`] tells callers to take the expression path.
    overflow: std::cell::Cell<bool>,
}

/// The largest exponent a monomial holds (in absolute value). Larger ones, read from an
/// expression or made by a product, are refused (the expression path handles them), so
/// exponent arithmetic never overflows.
const MAX_EXPONENT: i64 = 1 << 20;

impl TrigPolynomial {
    /// The zero polynomial.
    pub(crate) fn zero() -> TrigPolynomial {
        TrigPolynomial::default()
    }

    /// The constant `value`.
    pub(crate) fn constant(value: Rational) -> TrigPolynomial {
        let mut result = TrigPolynomial::zero();
        result.add_term(Vec::new(), value);
        result
    }

    /// The number of terms.
    pub(crate) fn len(&self) -> usize {
        self.terms.len()
    }

    /// Whether this is the zero polynomial (no terms).
    pub(crate) fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    /// The terms, in no particular order.
    pub(crate) fn terms(&self) -> impl Iterator<Item = (&Monomial, &Rational)> {
        self.terms.iter()
    }

    /// Adds `coefficient · monomial`, where the monomial has no sine power above 1 (one
    /// taken from a polynomial of the same table, or a part of one).
    pub(crate) fn add_term(&mut self, monomial: Monomial, coefficient: Rational) {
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
    pub(crate) fn add_scaled(&mut self, other: &TrigPolynomial, factor: &Rational) {
        if factor.is_zero() {
            return;
        }
        for (monomial, coefficient) in &other.terms {
            self.add_term(monomial.clone(), coefficient * factor);
        }
    }

    /// `self + other`.
    pub(crate) fn plus(&self, other: &TrigPolynomial) -> TrigPolynomial {
        let mut result = self.clone();
        result.add_scaled(other, &Rational::one());
        result
    }

    /// `self − other`.
    pub(crate) fn minus(&self, other: &TrigPolynomial) -> TrigPolynomial {
        let mut result = self.clone();
        result.add_scaled(other, &-Rational::one());
        result
    }
}

impl KernelTable {
    /// An empty table.
    pub(crate) fn new() -> KernelTable {
        KernelTable::default()
    }

    fn kernel(&mut self, kernel: Kernel, expr: Expr, time: TimeDependence) -> KernelId {
        if let Some(&id) = self.index.get(&kernel) {
            return id;
        }
        let id = self.entries.len() as KernelId;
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
    fn atom(&mut self, atom: Expr) -> Option<KernelId> {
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
    /// was asked for by [`KernelTable::atom_id`]).
    pub(crate) fn has_atom(&self, atom: Expr) -> bool {
        self.index.contains_key(&Kernel::Atom(atom))
    }

    /// The kernel id of an atom expression (a symbol or undefined function), for
    /// differentiation; `None` if it is not an atom.
    pub(crate) fn atom_id(&mut self, atom: Expr) -> Option<KernelId> {
        self.atom(atom)
    }

    /// The ids of `sin a` and `cos a` for the atom `a`.
    fn sine_and_cosine(&mut self, atom: KernelId) -> (KernelId, KernelId) {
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
    pub(crate) fn polynomial_of(&mut self, value: Expr) -> Option<Rc<TrigPolynomial>> {
        let result = self.convert(value);
        if self.overflowed() { None } else { result }
    }

    /// Whether an exponent of some polynomial of this table passed [`MAX_EXPONENT`] (its
    /// results must not be used).
    pub(crate) fn overflowed(&self) -> bool {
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
    fn add_exponent(&self, monomial: &mut Monomial, id: KernelId, extra: i64) {
        let exponent = self.checked_exponent(i64::from(exponent_in(monomial, id)) + extra);
        set_exponent(monomial, id, exponent);
    }

    /// [`KernelTable::polynomial_of`] without the overflow check, for the recursion.
    fn convert(&mut self, value: Expr) -> Option<Rc<TrigPolynomial>> {
        if let Some(known) = self.converted.get(&value) {
            return Some(Rc::clone(known));
        }
        let result = Rc::new(match value.view() {
            View::Number(number) => TrigPolynomial::constant(number.as_exact()?.clone()),
            View::Symbol(_) | View::Applied { .. } => {
                let id = self.atom(value)?;
                self.monomial_polynomial(vec![(id, 1)])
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
    fn kernel_monomial(&mut self, factors: &[symlab_cas::Pair]) -> Option<Monomial> {
        let mut monomial: Monomial = Vec::with_capacity(factors.len());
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
    pub(crate) fn monomial(&self, id: KernelId) -> TrigPolynomial {
        self.monomial_polynomial(vec![(id, 1)])
    }

    fn monomial_polynomial(&self, monomial: Monomial) -> TrigPolynomial {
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
            return Some(self.monomial_polynomial(vec![(id, exponent as i32)]));
        }
        let base = self.convert(base)?;
        // The engine's bounds on multiplying out powers: beyond them the expression path
        // refuses with an error that says so.
        let too_large = if base.len() >= 2 {
            symlab_cas::expanded_power_terms(base.len(), exponent)
                > symlab_cas::MAX_EXPANDED_TERMS as f64
        } else {
            base.terms()
                .flat_map(|(monomial, _)| monomial)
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
    /// multiple-angle and addition theorems.
    fn sine_and_cosine_of_angle(
        &mut self,
        angle: Expr,
    ) -> Option<(TrigPolynomial, TrigPolynomial)> {
        let mut combination: Vec<(Expr, i64)> = Vec::new();
        linear_combination(angle, 1, &mut combination)?;
        let mut sine = TrigPolynomial::zero();
        let mut cosine = TrigPolynomial::constant(Rational::one());
        for (atom, multiple) in combination {
            if multiple == 0 {
                continue;
            }
            if multiple.unsigned_abs() > MAX_ANGLE_MULTIPLE.unsigned_abs() {
                return None;
            }
            let id = self.atom(atom)?;
            let (sine_id, cosine_id) = self.sine_and_cosine(id);
            let unit_sine = self.monomial_polynomial(vec![(sine_id, 1)]);
            let unit_cosine = self.monomial_polynomial(vec![(cosine_id, 1)]);
            let unit = (unit_sine, unit_cosine);
            let mut multiple_angle = unit.clone();
            for _ in 1..multiple.abs() {
                multiple_angle = self.angle_sum(&multiple_angle, &unit);
            }
            if multiple < 0 {
                multiple_angle.0 = TrigPolynomial::zero().minus(&multiple_angle.0);
            }
            (sine, cosine) = self.angle_sum(&(sine, cosine), &multiple_angle);
        }
        Some((sine, cosine))
    }

    /// `(sin(a + b), cos(a + b))` from `(sin a, cos a)` and `(sin b, cos b)` by the addition
    /// theorems.
    fn angle_sum(
        &self,
        (sine_a, cosine_a): &(TrigPolynomial, TrigPolynomial),
        (sine_b, cosine_b): &(TrigPolynomial, TrigPolynomial),
    ) -> (TrigPolynomial, TrigPolynomial) {
        let sine = self
            .multiply(sine_a, cosine_b)
            .plus(&self.multiply(cosine_a, sine_b));
        let cosine = self
            .multiply(cosine_a, cosine_b)
            .minus(&self.multiply(sine_a, sine_b));
        (sine, cosine)
    }

    /// `left · right` (steps 2 and 3 of the normal form).
    pub(crate) fn multiply(&self, left: &TrigPolynomial, right: &TrigPolynomial) -> TrigPolynomial {
        let mut result = TrigPolynomial::zero();
        if left.terms.is_empty() || right.terms.is_empty() {
            return result;
        }
        result.terms.reserve(left.len().max(right.len()));
        for (left_monomial, left_coefficient) in &left.terms {
            for (right_monomial, right_coefficient) in &right.terms {
                let monomial = self.multiply_monomials(left_monomial, right_monomial);
                self.add_reduced(&mut result, monomial, left_coefficient * right_coefficient);
            }
        }
        result
    }

    /// The product of two monomials: exponents added kernel by kernel (step 2 of the normal form).
    fn multiply_monomials(&self, left: &Monomial, right: &Monomial) -> Monomial {
        let mut result = Vec::with_capacity(left.len() + right.len());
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
        result
    }

    /// Adds `coefficient · monomial` to `sum` after step 3, for a monomial whose exponents
    /// may include a sine power above 1.
    fn add_reduced(&self, sum: &mut TrigPolynomial, monomial: Monomial, coefficient: Rational) {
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
        let half = exponent / 2;
        let mut reduced = monomial.clone();
        set_exponent(&mut reduced, sine_id, exponent % 2);
        // (1 − cos²)^half = Σ_j C(half, j)·(−1)^j·cos^(2j).
        let mut binomial = Rational::one();
        for j in 0..=half {
            let mut term = reduced.clone();
            self.add_exponent(&mut term, cosine_id, 2 * i64::from(j));
            let sign = if j % 2 == 0 {
                Rational::one()
            } else {
                -Rational::one()
            };
            self.add_reduced(sum, term, &coefficient * &binomial * sign);
            binomial = binomial
                * Rational::from(i64::from(half - j))
                * Rational::new(1, i64::from(j + 1)).expect("j + 1 > 0");
        }
    }

    /// `∂value/∂variable` for the atom `variable`: a partial derivative, in which every other
    /// atom is independent of it (φ̇₁ of φ₁, and φ₁(t) of `t` too; [`KernelTable::time_derivative`]
    /// is the total derivative in time).
    pub(crate) fn derivative(
        &mut self,
        value: &TrigPolynomial,
        variable: KernelId,
    ) -> TrigPolynomial {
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
    pub(crate) fn time_derivative(&mut self, value: &TrigPolynomial) -> TrigPolynomial {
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
        mut factor_rule: impl FnMut(&mut KernelTable, KernelId) -> Option<ChainFactor>,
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
    fn rate_of(&mut self, atom: KernelId) -> KernelId {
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
    pub(crate) fn substitute(
        &self,
        value: &TrigPolynomial,
        replacements: &[(KernelId, Rc<TrigPolynomial>)],
    ) -> Option<TrigPolynomial> {
        let trig_of_replaced: Vec<KernelId> = replacements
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
    pub(crate) fn to_expr(&self, value: &TrigPolynomial) -> Result<Expr, MathError> {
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

/// The exponent of the kernel `id` in a monomial (0 if it does not occur).
pub(crate) fn exponent_in(monomial: &Monomial, id: KernelId) -> i32 {
    monomial
        .iter()
        .find(|&&(kernel, _)| kernel == id)
        .map_or(0, |&(_, exponent)| exponent)
}

/// The monomial without the kernel `id`.
pub(crate) fn monomial_without(monomial: &Monomial, id: KernelId) -> Monomial {
    monomial
        .iter()
        .copied()
        .filter(|&(kernel, _)| kernel != id)
        .collect()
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
fn set_exponent(monomial: &mut Monomial, id: KernelId, exponent: i32) {
    match monomial.binary_search_by_key(&id, |&(kernel, _)| kernel) {
        Ok(position) if exponent == 0 => {
            monomial.remove(position);
        }
        Ok(position) => monomial[position].1 = exponent,
        Err(_) if exponent == 0 => {}
        Err(position) => monomial.insert(position, (id, exponent)),
    }
}

/// Whether `sin^power` is beyond the engine's bound for multiplying out: step 3 writes it
/// with `(1 − cos²)^⌊power/2⌋`, which the expression path refuses to expand past
/// [`MAX_EXPANDED_TERMS`](symlab_cas::MAX_EXPANDED_TERMS) terms.
fn exceeds_sine_reduction_bound(power: i64) -> bool {
    symlab_cas::expanded_power_terms(2, power / 2) > symlab_cas::MAX_EXPANDED_TERMS as f64
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::normal_form::generic_trig_normal_form;
    use proptest::prelude::*;
    use proptest::test_runner::{Config, RngSeed};
    use symlab_cas::{coord, diff, dt, rat, sym};

    /// The atoms of the random expressions: two angles, a cart position and its rate, a
    /// parameter, and the time.
    fn atoms() -> [Expr; 6] {
        let y = coord("y");
        [coord("phi_1"), coord("phi_2"), y, y.dot(), sym("m"), time()]
    }

    /// A random expression in the atoms, built from what the normal form handles: sums,
    /// products, small integer powers, 1/atom, and sin and cos of integer combinations.
    #[derive(Clone, Debug)]
    enum Tree {
        Atom(usize),
        Integer(i32),
        Half,
        Add(Box<Tree>, Box<Tree>),
        Mul(Box<Tree>, Box<Tree>),
        Pow(Box<Tree>, u32),
        Reciprocal(usize),
        Sin(Vec<(usize, i8)>),
        Cos(Vec<(usize, i8)>),
    }

    impl Tree {
        fn build(&self) -> Expr {
            let atoms = atoms();
            let angle = |parts: &[(usize, i8)]| {
                parts.iter().fold(Expr::zero(), |sum, &(atom, multiple)| {
                    sum + Expr::integer(i64::from(multiple)) * atoms[atom % 3]
                })
            };
            match self {
                Tree::Atom(index) => atoms[index % atoms.len()],
                Tree::Integer(value) => Expr::integer(i64::from(*value)),
                Tree::Half => rat(1, 2),
                Tree::Add(left, right) => left.build() + right.build(),
                Tree::Mul(left, right) => left.build() * right.build(),
                Tree::Pow(base, exponent) => base.build().pow(*exponent as i64),
                Tree::Reciprocal(index) => atoms[index % 5].pow(-1),
                Tree::Sin(parts) => symlab_cas::sin(angle(parts)),
                Tree::Cos(parts) => symlab_cas::cos(angle(parts)),
            }
        }
    }

    fn tree() -> impl Strategy<Value = Tree> {
        let angle = proptest::collection::vec((0usize..3, -3i8..=3), 1..3);
        let leaf = prop_oneof![
            (0usize..6).prop_map(Tree::Atom),
            (-3i32..=3).prop_map(Tree::Integer),
            Just(Tree::Half),
            (0usize..5).prop_map(Tree::Reciprocal),
            angle.clone().prop_map(Tree::Sin),
            angle.prop_map(Tree::Cos),
        ];
        leaf.prop_recursive(4, 24, 2, |inner| {
            prop_oneof![
                (inner.clone(), inner.clone())
                    .prop_map(|(a, b)| Tree::Add(Box::new(a), Box::new(b))),
                (inner.clone(), inner.clone())
                    .prop_map(|(a, b)| Tree::Mul(Box::new(a), Box::new(b))),
                (inner, 0u32..4).prop_map(|(a, k)| Tree::Pow(Box::new(a), k)),
            ]
        })
    }

    fn config() -> Config {
        Config {
            cases: 512,
            rng_seed: RngSeed::Fixed(0x7819_2026),
            failure_persistence: None,
            ..Config::default()
        }
    }

    proptest! {
        #![proptest_config(config())]

        /// The polynomial route and the expression rewrite give the same handle: the
        /// normal form is unique, and the two are independent implementations of it.
        #[test]
        fn the_polynomial_route_gives_the_rewrite_normal_form(tree in tree()) {
            let value = tree.build();
            let mut table = KernelTable::new();
            let polynomial = table.polynomial_of(value);
            prop_assert!(polynomial.is_some(), "not representable: {}", value.to_input());
            let fast = table.to_expr(&polynomial.unwrap()).unwrap();
            prop_assert_eq!(fast, generic_trig_normal_form(value).unwrap(), "{}", value.to_input());
        }

        /// Partial and time derivatives on polynomials agree with the engine's `diff` and
        /// `dt` brought into the normal form. (The engine's `diff` by `t` is the total
        /// derivative, so `t` is left out of the partial ones.)
        #[test]
        fn derivatives_agree_with_the_engine(tree in tree(), which in 0usize..5) {
            let value = tree.build();
            let variable = atoms()[which];
            let mut table = KernelTable::new();
            let polynomial = table.polynomial_of(value).unwrap();
            let id = table.atom_id(variable).unwrap();
            let partial = table.derivative(&polynomial, id);
            prop_assert_eq!(
                table.to_expr(&partial).unwrap(),
                generic_trig_normal_form(diff(value, variable).unwrap()).unwrap()
            );
            let rate = table.time_derivative(&polynomial);
            prop_assert_eq!(
                table.to_expr(&rate).unwrap(),
                generic_trig_normal_form(dt(value).unwrap()).unwrap()
            );
        }

        /// Substituting two atoms at once agrees with the engine's simultaneous `subs_many`
        /// (a replacement may contain the other replaced atom).
        #[test]
        fn substitution_agrees_with_the_engine(
            tree in tree(),
            first in tree(),
            second in tree(),
        ) {
            let (value, first, second) = (tree.build(), first.build(), second.build());
            let [rate, mass] = [coord("y").dot(), sym("m")];
            let mut table = KernelTable::new();
            let polynomial = table.polynomial_of(value).unwrap();
            let replacements = [
                (table.atom_id(rate).unwrap(), table.polynomial_of(first).unwrap()),
                (table.atom_id(mass).unwrap(), table.polynomial_of(second).unwrap()),
            ];
            let Some(substituted) = table.substitute(&polynomial, &replacements) else {
                // Only a negative power of a replaced atom has no polynomial substitution.
                let replaced = [replacements[0].0, replacements[1].0];
                let negative_power = polynomial.terms().any(|(monomial, _)| {
                    monomial.iter().any(|&(id, exponent)| exponent < 0 && replaced.contains(&id))
                });
                prop_assert!(negative_power, "{}", value.to_input());
                return Ok(());
            };
            let expected = value.subs_many(&[(rate, first), (mass, second)]).unwrap();
            // The rewrite bounds expansions by the terms of unreduced sums, so it may refuse
            // what the polynomials, which reduce as they go, can still hold: compare where
            // both give a result.
            let Ok(expected) = generic_trig_normal_form(expected) else {
                return Ok(());
            };
            prop_assert_eq!(table.to_expr(&substituted).unwrap(), expected);
        }
    }

    #[test]
    fn an_atom_inside_a_sine_is_not_substituted_on_polynomials() {
        let phi = coord("phi_1");
        let mut table = KernelTable::new();
        let value = table.polynomial_of(phi * symlab_cas::cos(phi)).unwrap();
        let zero = table.polynomial_of(Expr::zero()).unwrap();
        let id = table.atom_id(phi).unwrap();
        assert!(table.substitute(&value, &[(id, zero)]).is_none());
    }

    #[test]
    fn exponents_too_large_for_the_polynomials_are_refused() {
        let x = sym("x");
        let mut table = KernelTable::new();
        assert!(table.polynomial_of(x.pow(1i64 << 40)).is_none());
        // Each factor is small; their product's exponent is not.
        let factor = table.polynomial_of(x.pow(1 << 18) + 1).unwrap();
        let square = table.multiply(&factor, &factor);
        let fourth = table.multiply(&square, &square);
        assert!(!table.overflowed());
        let _eighth = table.multiply(&fourth, &fourth);
        assert!(table.overflowed(), "x^(2^21) was made without notice");
        assert!(
            table.polynomial_of(x).is_none(),
            "an overflowed table still converts"
        );
    }

    #[test]
    fn what_the_polynomials_cannot_hold_is_refused() {
        let x = sym("x");
        let refused = [
            Expr::float(0.5).unwrap() * x,
            x.pow(rat(1, 2)),
            symlab_cas::exp(x),
            symlab_cas::sin(rat(1, 2) * x),
            symlab_cas::sin(x + 1),
            symlab_cas::sin(13 * x),
            symlab_cas::sin(x * sym("y")),
            (x + 1).pow(-1),
            symlab_cas::sin(x).pow(-1),
            symlab_cas::pi() * x,
            (x + sym("y") + sym("z")).pow(200),
            symlab_cas::sin(x).pow(1_000_000),
            sym("m") * symlab_cas::sin(x).pow(1_000_000),
            (sym("m") * symlab_cas::sin(x)).pow(1_000_000),
            symlab_cas::sin(x - Expr::integer(i64::MIN) * sym("y")),
        ];
        for value in refused {
            assert!(
                KernelTable::new().polynomial_of(value).is_none(),
                "{}",
                value.to_input()
            );
        }
    }

    #[test]
    fn a_power_too_large_to_multiply_out_is_an_error_not_a_stall() {
        let [x, y, z] = [sym("x"), sym("y"), sym("z")];
        let error = crate::trig_normal_form((x + y + symlab_cas::sin(z)).pow(300)).unwrap_err();
        assert!(matches!(error, MathError::TooLarge { .. }), "{error}");
    }
}
