//! Trigonometric and exponential rewriting for `simplify` and `is_zero`:
//! expansion into base angles, reduction modulo `sin² + cos² = 1`, and
//! contraction of products into `cos(a ∓ b)`, `sin(a ∓ b)`, `cos 2u`, `sin 2u`.
//!
//! Invariant: every rewrite here is an identity valid for all complex values
//! of the kernels (the addition theorems, the Pythagorean
//! identity), so no function here changes the value of an expression.
//!
//! The reduction is step 3 of the trig normal form (`trig_normal_form/`, the one
//! statement of the rule), applied to the numerator and denominator over a
//! [`KernelRing`] with the eliminated function chosen per angle
//! ([`ReducedForm`]): with `s = sin u` and `c = cos u` as two kernels, replacing
//! `c^(2k+r)` by `c^r (1 − s²)^k` gives the same polynomial for any two
//! representatives of one element of `Q[…, s, c]/(s² + c² − 1)` (the ideal is
//! prime, so a reduced numerator that is zero proves the expression zero).
//! Applied after [`expand_to_base_angles`], which writes every `sin`, `cos`,
//! `tan` and `exp` in terms of functions of independent base angles, it
//! decides zero-equivalence for the rational functions of sines, cosines and
//! exponentials of linear combinations of the atoms (Geddes, Czapor, Labahn,
//! *Algorithms for Computer Algebra*, ch. 3, on normal forms for expressions
//! with transcendental kernels).

use std::collections::{BTreeMap, HashMap};

use num_integer::Integer;
use symlab_poly::{Poly, Rational};

use crate::angle_addition::{self, ExpressionArithmetic, SineAndCosine};
use crate::canonical;
use crate::expr::{Expr, FunctionKind, Node};
use crate::kernels::{KernelRing, PolyFraction, SimplifyError};
use crate::number::Number;
use crate::trig_normal_form::{exceeds_reduction_bound, pythagorean_reduction};

/// Integer multiples of a base angle above this are not expanded by de
/// Moivre's formula (the expansion has about `n` terms per power).
const MAX_EXPANDED_MULTIPLE: u64 = 16;

/// Functions of sums of more atoms than this are not expanded (the
/// addition theorem doubles the number of terms per atom).
const MAX_EXPANDED_ATOMS: usize = 8;

/// An angle `u` whose sine and cosine are both kernels of a ring.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Angle {
    /// The argument `u`.
    pub(crate) argument: Expr,
    /// The variable index of `sin(u)`.
    pub(crate) sine: usize,
    /// The variable index of `cos(u)`.
    pub(crate) cosine: usize,
}

/// Which of `sin` and `cos` keeps its higher powers in the reduction.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum ReducedForm {
    /// `cos²` is replaced by `1 − sin²`: cosine appears at most linearly.
    Sine,
    /// `sin²` is replaced by `1 − cos²`: sine appears at most linearly.
    Cosine,
}

/// The angles of `ring`: arguments `u` with both `sin(u)` and `cos(u)` as
/// kernels, in kernel order.
pub(crate) fn angles_of(ring: &KernelRing) -> Vec<Angle> {
    let mut sines: BTreeMap<usize, Expr> = BTreeMap::new();
    let mut cosines: HashMap<Expr, usize> = HashMap::new();
    for (index, &kernel) in ring.kernels().iter().enumerate() {
        if let Node::Function(kind, args) = kernel.node() {
            match kind {
                FunctionKind::Sin => {
                    sines.insert(index, args[0]);
                }
                FunctionKind::Cos => {
                    cosines.insert(args[0], index);
                }
                _ => {}
            }
        }
    }
    sines
        .into_iter()
        .filter_map(|(sine, argument)| {
            cosines.get(&argument).map(|&cosine| Angle {
                argument,
                sine,
                cosine,
            })
        })
        .collect()
}

/// `poly` with every power `x_eliminate^k` replaced by step 3 of the trig normal form
/// ([`pythagorean_reduction`]): `x_eliminate^(k mod 2) · (1 − x_keep²)^⌊k/2⌋`, written out.
/// Left as it is when that reduction would exceed its bound.
pub(crate) fn reduce_squares(poly: &Poly, eliminate: usize, keep: usize) -> Poly {
    let degree = poly.degree(eliminate);
    if degree < 2 || exceeds_reduction_bound(u64::from(degree)) {
        return poly.clone();
    }
    let n_vars = poly.n_vars().max(eliminate + 1).max(keep + 1);
    let mut reduced_terms = Vec::with_capacity(poly.terms().len());
    for (exponents, coefficient) in poly.terms() {
        let mut reduced = exponents.to_vec();
        reduced.resize(n_vars, 0);
        let (remainder, terms) = pythagorean_reduction(reduced[eliminate]);
        reduced[eliminate] = remainder;
        let kept_power = reduced[keep];
        for (extra_power, factor) in terms {
            let mut term = reduced.clone();
            term[keep] = kept_power + extra_power;
            reduced_terms.push((term, coefficient * &factor));
        }
    }
    Poly::from_terms(n_vars, reduced_terms)
}

/// The fraction with numerator and denominator reduced for `angle` in
/// `form`, then cancelled.
pub(crate) fn reduce_fraction(
    fraction: &PolyFraction,
    angle: Angle,
    form: ReducedForm,
) -> PolyFraction {
    let (eliminate, keep) = match form {
        ReducedForm::Sine => (angle.cosine, angle.sine),
        ReducedForm::Cosine => (angle.sine, angle.cosine),
    };
    let reduced = PolyFraction {
        numerator: reduce_squares(&fraction.numerator, eliminate, keep),
        denominator: reduce_squares(&fraction.denominator, eliminate, keep),
    };
    if reduced.denominator.is_zero() {
        // The denominator vanishes identically: the expression is undefined
        // everywhere; leave it unreduced rather than inventing a value.
        return fraction.clone();
    }
    reduced.normalised()
}

/// `value` with every `sin`, `cos`, `tan` and `exp` of a linear combination
/// `c₀ + Σ kᵢ·tᵢ` (rational `kᵢ`, atoms `tᵢ`, an exact `c₀` counting as a
/// multiple of the atom 1) rewritten through functions of
/// the base angles `tᵢ / Lᵢ`, where `Lᵢ` is the least common denominator of
/// the coefficients of `tᵢ` in the whole expression: the addition theorems
/// (`angle_addition.rs`) for sums and integer multiples, `tan = sin / cos`, and
/// `exp(a + b) = exp(a)·exp(b)`, `exp(k·t) = exp(t)^k`. Only the outermost
/// functions are rewritten; their arguments are kept as they are.
pub(crate) fn expand_to_base_angles(value: Expr) -> Result<Expr, SimplifyError> {
    let base_angles = BaseAngles::of(value);
    Ok(expand_with_base_angles(value, &base_angles)?.0)
}

/// For each atom `t`, the common denominator `L` of its coefficients in the
/// arguments of `sin`, `cos`, `tan`, `exp`: the base angle is `t / L`.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub(crate) struct BaseAngles {
    denominators: HashMap<Expr, Rational>,
}

impl BaseAngles {
    /// The base angles of every such argument anywhere in `value`.
    pub(crate) fn of(value: Expr) -> BaseAngles {
        let mut base_angles = BaseAngles::default();
        collect_atom_denominators(value, &mut base_angles.denominators);
        base_angles
    }

    /// Merges `other` in (least common multiples); true if anything changed.
    pub(crate) fn merge(&mut self, other: &BaseAngles) -> bool {
        let mut changed = false;
        for (atom, denominator) in &other.denominators {
            let entry = self.denominators.entry(*atom).or_insert_with(Rational::one);
            let lcm = Rational::from_bigint(entry.numer().lcm(&denominator.numer()));
            changed |= lcm != *entry;
            *entry = lcm;
        }
        changed
    }
}

/// [`expand_to_base_angles`] with given base angles; also returns the base
/// angles that were missing (atoms whose coefficient was not an integer
/// multiple of `1/L`), so that a caller can extend the map and repeat.
pub(crate) fn expand_with_base_angles(
    value: Expr,
    base_angles: &BaseAngles,
) -> Result<(Expr, BaseAngles), SimplifyError> {
    let mut expander = BaseAngleExpander {
        denominators: base_angles.denominators.clone(),
        missing: BaseAngles::default(),
        memo: HashMap::new(),
    };
    let result = expander.rewrite(value)?;
    Ok((result, expander.missing))
}

/// A sum `c₀ + Σ kᵢ·tᵢ` split into its exact rational coefficients.
struct LinearCombination {
    constant: Number,
    atoms: Vec<(Expr, Rational)>,
}

fn linear_combination(argument: Expr) -> Result<LinearCombination, SimplifyError> {
    let mut constant = Number::zero();
    let mut atoms = Vec::new();
    let mut push_term = |coefficient: &Number, rest: Expr| -> Result<(), SimplifyError> {
        match coefficient {
            Number::Exact(value) => atoms.push((rest, value.clone())),
            Number::Float(_) => atoms.push((
                canonical::mul(&[Expr::number(coefficient.clone()), rest])?,
                Rational::one(),
            )),
        }
        Ok(())
    };
    match argument.node() {
        Node::Number(number) => constant = number.clone(),
        Node::Add(seq) => {
            constant = seq.number.clone();
            for pair in seq.pairs.iter() {
                let coefficient = pair
                    .coefficient
                    .as_number()
                    .cloned()
                    .unwrap_or_else(Number::one);
                push_term(&coefficient, pair.rest)?;
            }
        }
        Node::Mul(seq) if !seq.number.is_exact_one() && matches!(seq.number, Number::Exact(_)) => {
            let rest = canonical::div(argument, Expr::number(seq.number.clone()))?;
            push_term(&seq.number.clone(), rest)?;
        }
        _ => push_term(&Number::one(), argument)?,
    }
    // An exact constant is a rational multiple of the atom 1, so that
    // `sin(2x + 2)` and `cos(x + 1)` share the base angles `x` and `1`.
    if let Number::Exact(value) = &constant
        && !value.is_zero()
    {
        atoms.push((Expr::one(), value.clone()));
        constant = Number::zero();
    }
    Ok(LinearCombination { constant, atoms })
}

fn is_expandable(kind: FunctionKind) -> bool {
    matches!(
        kind,
        FunctionKind::Sin | FunctionKind::Cos | FunctionKind::Tan | FunctionKind::Exp
    )
}

fn collect_atom_denominators(value: Expr, denominators: &mut HashMap<Expr, Rational>) {
    if let Node::Function(kind, args) = value.node()
        && is_expandable(*kind)
        && let Ok(combination) = linear_combination(args[0])
    {
        for (atom, coefficient) in combination.atoms {
            let entry = denominators.entry(atom).or_insert_with(Rational::one);
            *entry = Rational::from_bigint(entry.numer().lcm(&coefficient.denom()));
        }
    }
    for child in value.children() {
        collect_atom_denominators(child, denominators);
    }
}

struct BaseAngleExpander {
    /// For each atom `t`, the common denominator `L` of its coefficients.
    denominators: HashMap<Expr, Rational>,
    /// Atoms met with a coefficient that is not a multiple of `1/L`.
    missing: BaseAngles,
    memo: HashMap<Expr, Expr>,
}

impl BaseAngleExpander {
    fn rewrite(&mut self, value: Expr) -> Result<Expr, SimplifyError> {
        if let Some(&known) = self.memo.get(&value) {
            return Ok(known);
        }
        let result = match value.node() {
            Node::Function(kind, args) if is_expandable(*kind) => {
                self.expand_function(*kind, args[0])?
            }
            Node::Number(_) | Node::Symbol(_) | Node::Applied(_) | Node::Function(..) => value,
            _ => crate::rebuild::map_children(value, |child| self.rewrite(child))?,
        };
        self.memo.insert(value, result);
        Ok(result)
    }

    /// The base angle `t / L` and the integer multiple `k · L` for an atom.
    fn base_and_multiple(
        &mut self,
        atom: Expr,
        coefficient: &Rational,
    ) -> Result<(Expr, Rational), SimplifyError> {
        let denominator = self
            .denominators
            .get(&atom)
            .cloned()
            .unwrap_or_else(Rational::one);
        let base = canonical::div(atom, Expr::rational(denominator.clone()))?;
        let multiple = coefficient * &denominator;
        if !multiple.is_integer() {
            let needed = Rational::from_bigint(denominator.numer().lcm(&coefficient.denom()));
            self.missing.merge(&BaseAngles {
                denominators: HashMap::from([(atom, needed)]),
            });
        }
        Ok((base, multiple))
    }

    fn expand_function(
        &mut self,
        kind: FunctionKind,
        argument: Expr,
    ) -> Result<Expr, SimplifyError> {
        let combination = linear_combination(argument)?;
        if combination.atoms.len() > MAX_EXPANDED_ATOMS && kind != FunctionKind::Exp {
            return Ok(canonical::function(kind, &[argument])?);
        }
        if kind == FunctionKind::Exp {
            let mut factors = vec![canonical::function(
                FunctionKind::Exp,
                &[Expr::number(combination.constant.clone())],
            )?];
            for (atom, coefficient) in &combination.atoms {
                let (base, multiple) = self.base_and_multiple(*atom, coefficient)?;
                // exp(k·b) = exp(b)^k holds for integer k only (for complex b).
                if multiple.is_integer() {
                    let exponential = canonical::function(FunctionKind::Exp, &[base])?;
                    factors.push(canonical::pow(exponential, Expr::rational(multiple))?);
                } else {
                    let angle = canonical::mul(&[Expr::rational(multiple), base])?;
                    factors.push(canonical::function(FunctionKind::Exp, &[angle])?);
                }
            }
            return Ok(canonical::mul(&factors)?);
        }
        // The constant part first, then each atom's multiple of its base angle.
        let mut parts = Vec::with_capacity(combination.atoms.len() + 1);
        if !combination.constant.is_exact_zero() {
            let constant = Expr::number(combination.constant.clone());
            parts.push((angle_addition::of_expression(constant)?, 1));
        }
        for (atom, coefficient) in &combination.atoms {
            let (base, multiple) = self.base_and_multiple(*atom, coefficient)?;
            parts.push((multiple_angle(base, &multiple)?, 1));
        }
        let SineAndCosine { sine, cosine } =
            angle_addition::of_combination(&mut ExpressionArithmetic { expanded: true }, parts)?
                .unwrap_or(SineAndCosine {
                    sine: Expr::zero(),
                    cosine: Expr::one(),
                });
        Ok(match kind {
            FunctionKind::Sin => sine,
            FunctionKind::Cos => cosine,
            _ => canonical::div(sine, cosine)?,
        })
    }
}

/// `sin(m·b)` and `cos(m·b)` for a rational `m`: by the addition theorems for an integer
/// `m` with `|m| ≤ MAX_EXPANDED_MULTIPLE`, as functions of the angle `m·b` otherwise.
fn multiple_angle(base: Expr, multiple: &Rational) -> Result<SineAndCosine<Expr>, SimplifyError> {
    let small = multiple
        .to_i64()
        .filter(|&m| m != 0 && m.unsigned_abs() <= MAX_EXPANDED_MULTIPLE);
    Ok(match small {
        Some(multiple) => angle_addition::of_multiple(
            &mut ExpressionArithmetic { expanded: true },
            &angle_addition::of_expression(base)?,
            multiple,
        )?,
        None => {
            let magnitude = multiple.abs();
            let angle = canonical::mul(&[Expr::rational(magnitude), base])?;
            let SineAndCosine { sine, cosine } = angle_addition::of_expression(angle)?;
            SineAndCosine {
                sine: if multiple.is_negative() {
                    canonical::neg(sine)?
                } else {
                    sine
                },
                cosine,
            }
        }
    })
}

/// How a product of two cosines is recombined (or not).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum CosineRule {
    /// Left alone.
    Keep,
    /// `cos a cos b = cos(a − b) − sin a sin b`.
    Difference,
    /// `cos a cos b = cos(a + b) + sin a sin b`.
    Sum,
}

/// How a product of a sine and a cosine is recombined (or not).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum SineRule {
    /// Left alone.
    Keep,
    /// `sin a cos b = sin(a − b) + cos a sin b`.
    DifferenceFirst,
    /// `sin a cos b = sin(a + b) − cos a sin b`.
    SumFirst,
    /// `sin b cos a = sin(b − a) + cos b sin a`.
    DifferenceSecond,
    /// `sin b cos a = sin(a + b) − cos b sin a`.
    SumSecond,
}

/// All rule combinations tried for a pair of angles.
pub(crate) const PAIR_RULES: [(CosineRule, SineRule); 15] = {
    use CosineRule as C;
    use SineRule as S;
    [
        (C::Difference, S::Keep),
        (C::Sum, S::Keep),
        (C::Keep, S::DifferenceFirst),
        (C::Keep, S::SumFirst),
        (C::Keep, S::DifferenceSecond),
        (C::Keep, S::SumSecond),
        (C::Difference, S::DifferenceFirst),
        (C::Difference, S::SumFirst),
        (C::Difference, S::DifferenceSecond),
        (C::Difference, S::SumSecond),
        (C::Sum, S::DifferenceFirst),
        (C::Sum, S::SumFirst),
        (C::Sum, S::DifferenceSecond),
        (C::Sum, S::SumSecond),
        (C::Keep, S::Keep),
    ]
};

/// The function value `kind(argument)` as a polynomial in `ring`'s kernels,
/// appending the kernel if needed: a function, its negative (odd functions
/// of negative-looking arguments), or a number.
fn function_value_poly(
    ring: &mut KernelRing,
    kind: FunctionKind,
    argument: Expr,
) -> Result<Option<Poly>, SimplifyError> {
    let value = canonical::function(kind, &[argument])?;
    let (sign, kernel) = match value.node() {
        Node::Number(Number::Exact(number)) => {
            return Ok(Some(Poly::constant(number.clone(), ring.n_vars())));
        }
        Node::Function(..) => (Rational::one(), value),
        Node::Mul(seq)
            if seq.pairs.len() == 1
                && seq.pairs[0].coefficient.is_one()
                && seq.number.is_exact_one() =>
        {
            (Rational::one(), seq.pairs[0].rest)
        }
        Node::Mul(seq)
            if seq.pairs.len() == 1
                && seq.pairs[0].coefficient.is_one()
                && matches!(&seq.number, Number::Exact(number) if (-number).is_one()) =>
        {
            (-Rational::one(), seq.pairs[0].rest)
        }
        _ => return Ok(None),
    };
    let index = ring.index_or_append(kernel);
    Ok(Some(Poly::var(index, ring.n_vars()).scale(&sign)))
}

/// `poly` with, in every term divisible by `x_i·x_j` (`x_i²` when `i = j`),
/// one such factor replaced by `replacement`.
fn replace_product(poly: &Poly, i: usize, j: usize, replacement: &Poly) -> Poly {
    let n_vars = poly.n_vars().max(replacement.n_vars());
    let mut kept = Vec::new();
    let mut replaced = Vec::new();
    for (exponents, coefficient) in poly.terms() {
        let needed_i = if i == j { 2 } else { 1 };
        if exponents.get(i).is_some_and(|&e| e >= needed_i)
            && exponents.get(j).is_some_and(|&e| e > 0)
        {
            let mut lowered = exponents.to_vec();
            lowered[i] -= 1;
            lowered[j] -= 1;
            replaced.push((lowered, coefficient.clone()));
        } else {
            kept.push((exponents.to_vec(), coefficient.clone()));
        }
    }
    if replaced.is_empty() {
        return poly.clone();
    }
    &Poly::from_terms(n_vars, kept) + &(&Poly::from_terms(n_vars, replaced) * replacement)
}

/// `poly` with products of sines and cosines of the angles `a` and `b`
/// recombined by `rules`; `None` if a rule does not apply (no such
/// products, or the new function value is not a kernel).
pub(crate) fn contract_pair(
    ring: &mut KernelRing,
    poly: &Poly,
    a: Angle,
    b: Angle,
    rules: (CosineRule, SineRule),
) -> Result<Option<Poly>, SimplifyError> {
    let difference = canonical::sub(a.argument, b.argument)?;
    let sum = canonical::add(&[a.argument, b.argument])?;
    let mut result = poly.clone();
    let mut changed = false;
    let var = |index: usize, ring: &KernelRing| Poly::var(index, ring.n_vars());
    let (cosine_rule, sine_rule) = rules;
    if cosine_rule != CosineRule::Keep {
        let (angle, sign) = match cosine_rule {
            CosineRule::Difference => (difference, -Rational::one()),
            _ => (sum, Rational::one()),
        };
        let Some(new_cosine) = function_value_poly(ring, FunctionKind::Cos, angle)? else {
            return Ok(None);
        };
        let sine_product = &var(a.sine, ring) * &var(b.sine, ring);
        let replacement = &new_cosine + &sine_product.scale(&sign);
        let next = replace_product(&result, a.cosine, b.cosine, &replacement);
        changed |= next != result;
        result = next;
    }
    if sine_rule != SineRule::Keep {
        let (first, second) = match sine_rule {
            SineRule::DifferenceFirst | SineRule::SumFirst => (a, b),
            _ => (b, a),
        };
        let (angle, sign) = match sine_rule {
            SineRule::DifferenceFirst | SineRule::DifferenceSecond => (
                canonical::sub(first.argument, second.argument)?,
                Rational::one(),
            ),
            _ => (sum, -Rational::one()),
        };
        let Some(new_sine) = function_value_poly(ring, FunctionKind::Sin, angle)? else {
            return Ok(None);
        };
        let other_product = &var(first.cosine, ring) * &var(second.sine, ring);
        let replacement = &new_sine + &other_product.scale(&sign);
        let next = replace_product(&result, first.sine, second.cosine, &replacement);
        changed |= next != result;
        result = next;
    }
    Ok(changed.then_some(result))
}

/// How squares and products of the sine and cosine of one angle are
/// rewritten through the double angle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum DoubleAngleRule {
    /// `sin² u = (1 − cos 2u)/2`.
    SineSquare,
    /// `cos² u = (1 + cos 2u)/2`.
    CosineSquare,
    /// `sin u cos u = sin(2u)/2`.
    Product,
    /// Both `SineSquare` and `Product`.
    SineSquareAndProduct,
    /// Both `CosineSquare` and `Product`.
    CosineSquareAndProduct,
}

/// All double-angle rules tried for one angle.
pub(crate) const DOUBLE_ANGLE_RULES: [DoubleAngleRule; 5] = [
    DoubleAngleRule::SineSquare,
    DoubleAngleRule::CosineSquare,
    DoubleAngleRule::Product,
    DoubleAngleRule::SineSquareAndProduct,
    DoubleAngleRule::CosineSquareAndProduct,
];

/// `poly` with one square or product of `sin u`, `cos u` per term rewritten
/// by `rule`; `None` if nothing changed or the double angle is not a kernel.
pub(crate) fn contract_double(
    ring: &mut KernelRing,
    poly: &Poly,
    angle: Angle,
    rule: DoubleAngleRule,
) -> Result<Option<Poly>, SimplifyError> {
    let doubled = canonical::mul(&[Expr::integer(2), angle.argument])?;
    let half = Rational::new(1, 2).unwrap_or_default();
    let mut result = poly.clone();
    let squares = match rule {
        DoubleAngleRule::SineSquare | DoubleAngleRule::SineSquareAndProduct => {
            Some((angle.sine, -Rational::one()))
        }
        DoubleAngleRule::CosineSquare | DoubleAngleRule::CosineSquareAndProduct => {
            Some((angle.cosine, Rational::one()))
        }
        DoubleAngleRule::Product => None,
    };
    if let Some((index, sign)) = squares {
        let Some(double_cosine) = function_value_poly(ring, FunctionKind::Cos, doubled)? else {
            return Ok(None);
        };
        let replacement = (&Poly::one(ring.n_vars()) + &double_cosine.scale(&sign)).scale(&half);
        result = replace_product(&result, index, index, &replacement);
    }
    if rule != DoubleAngleRule::SineSquare && rule != DoubleAngleRule::CosineSquare {
        let Some(double_sine) = function_value_poly(ring, FunctionKind::Sin, doubled)? else {
            return Ok(None);
        };
        result = replace_product(&result, angle.sine, angle.cosine, &double_sine.scale(&half));
    }
    Ok((result != *poly).then_some(result))
}
