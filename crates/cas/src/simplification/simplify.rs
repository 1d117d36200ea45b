//! `simplify`: the rational normal form plus trigonometric rules, choosing
//! the shortest of several equivalent forms; and `is_zero`, which proves
//! zero-equivalence by a normal form before falling back to a clearly
//! labelled numeric spot check.
//!
//! Invariant: `simplify` never changes the value of an expression. Every
//! candidate it considers is obtained from the input by identities valid for
//! all values (rational arithmetic, the addition theorems, `sin² + cos² = 1`,
//! and roots of perfect powers only where the assumptions make
//! `√(f²) = |f|` true); the choice between candidates only picks among
//! equal values.
//!
//! # The steps of `simplify`
//!
//! 1. Simplify the parts first, bottom-up: the arguments of functions and
//!    undefined functions, and the base and exponent of every non-integer
//!    power. For a rational exponent `p/q`, factors of the base that are
//!    perfect `q`-th powers are taken out of the root when that is valid:
//!    `f^(2k)` for real `f` (giving `|f|^k`, which the assumptions may turn
//!    into `f^k`), `f^(qk)` for odd `q` and `f ≥ 0`, and a numeric content
//!    whose root is rational (a negative content first moved into a factor
//!    of odd multiplicity); so `√(x² + 2x + 1) = |x + 1|` for real `x` and
//!    `√(8 − 4α²) = 2√(2 − α²)`.
//! 2. If the zero-equivalence normal form of [`is_zero`] is a number, that
//!    number is the result (`sin²x + cos²x − 1 → 0`, `e^x e^(−x) → 1`,
//!    `cosh²x − sinh²x → 1`: that normal form writes `sinh` and `cosh` as
//!    exponentials; the candidates below keep them as kernels).
//! 3. Candidate A: the rational normal form at the top level (one fraction
//!    over Q in the kernels, gcd cancelled; `rational_function.rs`).
//! 4. Candidate B: A reduced modulo `sin²(u) + cos²(u) = 1` for every angle
//!    `u` whose sine or cosine occurs squared; for each angle in turn, the
//!    shorter of "cosine at most linear" and "sine at most linear" is kept
//!    (`trig.rs`). `a·sin²x + a·cos²x` becomes `a` here.
//! 5. Candidate C: B recombined while that shortens it, one rewrite at a
//!    time, each followed by the reduction of step 4 again: per angle the
//!    double-angle rules (`sin²u = (1 − cos 2u)/2`, `cos²u = (1 + cos 2u)/2`,
//!    `sin u cos u = sin(2u)/2`) when they remove `sin u` and `cos u`
//!    altogether (no result mixes `u` and `2u`), and per pair of angles every combination
//!    of the addition theorems (`cos a cos b + sin a sin b = cos(a − b)`,
//!    `cos a cos b − sin a sin b = cos(a + b)`, `sin a cos b ∓ cos a sin b =
//!    sin(a ∓ b)`).
//! 6. Candidates D and E: steps 4 and 5 applied to the input rewritten in
//!    base angles (`sin(x + y)`, `sin(2x)`, `tan x`, `exp(x + y)` expanded
//!    by the addition theorems, de Moivre's formula, `tan = sin/cos`), if
//!    that rewrite is at most [`MAX_EXPANSION_GROWTH`] times larger than the
//!    input (and E only if D is at most twice the best size so far).
//! 7. Candidate F: numerator and denominator of the best candidate so far
//!    factorised over Q (`factor`), when that gives at least two non-trivial
//!    factors (counted with multiplicity) on one side.
//! 8. Candidate G: the terms of the best candidate's numerator and of its
//!    denominator collected over their common factor: the rational content
//!    (the numerator's with either sign) and the common monomial in the
//!    kernels (powers of symbols, exponentials, sines and cosines) taken out
//!    of each sum of at least two terms (`x³·cos x + 3x²·sin x = x²·(x·cos x + 3·sin x)`,
//!    `t·e^(−t) − 2·e^(−t) = (t − 2)·e^(−t)`).
//! 9. Choose the candidate of least [`expression_size`]; ties go to the
//!    earlier candidate in the order A, B, C, D, E, F, G. If even the best is
//!    more than [`MAX_GROWTH_RATIO`] times the size of the input after step 1,
//!    the input (after step 1) is returned instead, as SymPy's `simplify`
//!    does with its `ratio` parameter. A candidate whose polynomial form
//!    would exceed [`SIMPLIFY_TERM_BUDGET`] terms is skipped (if that is
//!    candidate A, the input after step 1 is returned).
//!
//! [`shortest_form`](crate::shortest_form::shortest_form) chooses among the
//! same candidates plus candidate H, the best one with its numerator's terms
//! grouped by their functions (`shortest_form.rs`), by operation count.
//!
//! Sources: the candidate-and-measure strategy and the growth ratio follow
//! SymPy's `simplify`; the rewriting of products of sines and cosines by
//! trial application of identities, kept when shorter, follows the spirit of
//! Fu, Zhong and Zeng, "Automated and readable simplification of
//! trigonometric expressions" (Math. Comput. Modelling 44, 2006), with the
//! reduction modulo `sin² + cos² − 1` as the normal form underneath.
//!
//! What simplify cannot do: it uses no identities between kernels beyond
//! `sin² + cos² = 1`, the addition theorems, the double angle, `tan =
//! sin/cos`, `exp(a + b) = exp(a) exp(b)` and `(b^(1/q))^q = b` (so no
//! `log(x y) = log x + log y`, no contraction back to `tan`, no
//! recombination of three or more angles in one step, no denesting of
//! roots), it does not collect by common factors other than by `factor`,
//! and it knows no `π` (so `sin(x + π/2)` is not recognised). Its result is
//! a short form, not a canonical one: use [`is_zero`] to decide equality.

use std::collections::HashMap;

use symlab_poly::{Rational, factor as factor_poly};

use crate::canonical;
use crate::expr::{Expr, FunctionKind, Node, View};
use crate::kernels::{KernelRing, PolyFraction, SimplifyError, reduce_root_powers};
use crate::rational_function::{KernelPartsNormaliser, factorisation_to_expr};
use crate::shortest_form::function_grouped_candidates;
use crate::sign::{SignOutcome, is_real, sign_of};
use crate::spot_check::SpotCheck;
use crate::trig::{
    Angle, BaseAngles, DOUBLE_ANGLE_RULES, PAIR_RULES, ReducedForm, angles_of, contract_double,
    contract_pair, expand_to_base_angles, expand_with_base_angles, reduce_fraction,
};

/// Step 9: a simplified form larger than this many times the input is
/// rejected in favour of the input.
pub const MAX_GROWTH_RATIO: f64 = 1.7;

/// Step 6: the base-angle rewrite is skipped when it is larger than this
/// many times the input.
pub const MAX_EXPANSION_GROWTH: usize = 20;

/// Step 6: the recombination of the base-angle form is tried only when that
/// form is at most this many times the best size found before it.
const MAX_RECOMBINATION_GROWTH: usize = 2;

/// At most this many successful recombinations (step 5) per candidate.
const MAX_CONTRACTIONS: usize = 12;

/// The term budget of the polynomial forms `simplify` and `is_zero` build
/// (see [`KernelRing::from_exprs_within`]): a candidate that would be larger
/// is not considered, and `is_zero` falls back to the numeric check.
pub const SIMPLIFY_TERM_BUDGET: usize = 20_000;

/// Automatic factorisation (steps 1 and 7) is skipped for polynomials of
/// higher degree than this in some kernel: square-free decomposition of a
/// very high degree costs far more than the candidate can be worth.
pub const MAX_AUTOMATIC_FACTOR_DEGREE: u32 = 200;

/// True if `poly` has at most [`MAX_AUTOMATIC_FACTOR_DEGREE`] in every kernel.
fn factorable(poly: &symlab_poly::Poly) -> bool {
    poly.used_variables()
        .into_iter()
        .all(|variable| poly.degree(variable) <= MAX_AUTOMATIC_FACTOR_DEGREE)
}

/// `Ok(None)` for a candidate over the term budget (or beyond the
/// polynomial layer's exponents), so that it is skipped.
fn within_budget<T>(result: Result<T, SimplifyError>) -> Result<Option<T>, SimplifyError> {
    match result {
        Ok(value) => Ok(Some(value)),
        Err(SimplifyError::TooLarge { .. } | SimplifyError::ExponentTooLarge { .. }) => Ok(None),
        Err(error) => Err(error),
    }
}

/// Simplifies `value` by the steps in the module documentation.
///
/// ```
/// use symlab_cas::{cos, simplify, sin, sym};
/// let [a, x, y] = [sym("a"), sym("x"), sym("y")];
/// assert_eq!(simplify(a * sin(x).pow(2) + a * cos(x).pow(2)).unwrap(), a);
/// assert_eq!(simplify(cos(x) * cos(y) + sin(x) * sin(y)).unwrap(), cos(x - y));
/// assert_eq!(simplify((x.pow(2) - 1) / (x - 1)).unwrap(), x + 1);
/// ```
pub fn simplify(value: Expr) -> Result<Expr, SimplifyError> {
    Simplifier::default().simplify(value)
}

/// The size measure `simplify` minimises: roughly the number of symbols,
/// numbers, function names and operators needed to write the expression.
///
/// * a number, symbol or undefined-function value counts 1;
/// * a function counts 1 plus its arguments;
/// * a power counts its base and exponent plus 1 (an exponent of 1 is not
///   written);
/// * a product counts its factors, one per multiplication between them, and
///   1 for a numeric coefficient other than ±1;
/// * a sum counts its terms, one per addition between them, and for a term
///   with a numeric coefficient other than ±1, 2 more (the number and the
///   multiplication).
///
/// ```
/// use symlab_cas::{cos, expression_size, sym};
/// let x = sym("x");
/// assert_eq!(expression_size(x), 1);
/// assert_eq!(expression_size(x.pow(2) + 1), 5);
/// assert_eq!(expression_size(2 * cos(x)), 4);
/// ```
pub fn expression_size(value: Expr) -> usize {
    match value.node() {
        Node::Number(_) | Node::Symbol(_) | Node::Applied(_) => 1,
        Node::Function(_, args) => 1 + args.iter().map(|&arg| expression_size(arg)).sum::<usize>(),
        Node::Pow(base, exponent) => expression_size(*base) + expression_size(*exponent) + 1,
        Node::Mul(seq) => {
            let coefficient = usize::from(!is_unit(&seq.number));
            let factors: usize = seq
                .pairs
                .iter()
                .map(|pair| {
                    let base = expression_size(pair.rest);
                    if pair.coefficient.is_one() {
                        base
                    } else {
                        base + expression_size(pair.coefficient) + 1
                    }
                })
                .sum();
            let items = seq.pairs.len() + coefficient;
            coefficient + factors + items.saturating_sub(1)
        }
        Node::Add(seq) => {
            let constant = usize::from(!seq.number.is_zero());
            let terms: usize = seq
                .pairs
                .iter()
                .map(|pair| {
                    let rest = expression_size(pair.rest);
                    let scaled = pair
                        .coefficient
                        .as_number()
                        .is_some_and(|number| !is_unit(number));
                    rest + if scaled { 2 } else { 0 }
                })
                .sum();
            let items = seq.pairs.len() + constant;
            constant + terms + items.saturating_sub(1)
        }
    }
}

fn is_unit(number: &crate::number::Number) -> bool {
    match number.as_exact() {
        Some(value) => value.abs().is_one(),
        None => false,
    }
}

/// The outcome of [`is_zero`]: a proof, or numeric evidence labelled as such.
#[derive(Clone, Debug, PartialEq)]
pub enum ZeroTest {
    /// Decided by the normal form: `Proved(true)` if the expression is
    /// identically zero (wherever it is defined), `Proved(false)` if its
    /// normal form is a non-zero number.
    Proved(bool),
    /// Not proved: the value was zero within tolerance at every one of
    /// `points` pseudo-random sample points. Evidence, not proof.
    NumericallyZero {
        /// How many sample points were evaluated.
        points: usize,
    },
    /// Not proved: the value is clearly non-zero at a sample point.
    NumericallyNonzero {
        /// The value found.
        value: f64,
        /// The sample point, as (symbol or function value, number) pairs.
        point: Vec<(Expr, f64)>,
    },
    /// Neither a proof nor numeric evidence (no sample point could be
    /// evaluated, e.g. because of undefined functions).
    Unknown,
}

/// Decides whether `value` is zero: first by a normal form (sines, cosines,
/// tangents and exponentials rewritten in base angles common to the whole
/// expression, the rational normal form over the kernels, reduction modulo
/// `sin² + cos² = 1` with sines at most linear and of roots by their
/// defining relation, recursively inside function arguments); if that does
/// not give a number, by the numeric spot check [`Expr::spot_check_zero`]
/// on the normal form. A non-zero sample is reported as
/// [`ZeroTest::NumericallyNonzero`] only when it is evidence: if one
/// undefined function occurs at two different arguments (which the sampler
/// values independently), the answer is [`ZeroTest::Unknown`].
///
/// This is not [`Expr::is_zero`], which only tests for the literal number 0.
///
/// ```
/// use symlab_cas::{cos, is_zero, sin, sym, ZeroTest};
/// let [x, y] = [sym("x"), sym("y")];
/// assert_eq!(is_zero(sin(x + y) - sin(x) * cos(y) - cos(x) * sin(y)), ZeroTest::Proved(true));
/// assert_eq!(is_zero(sin(x).pow(2) + cos(x).pow(2)), ZeroTest::Proved(false));
/// assert!(matches!(is_zero(sin(x) - x), ZeroTest::NumericallyNonzero { .. }));
/// ```
pub fn is_zero(value: Expr) -> ZeroTest {
    let normal_form = zero_normal_form(value).ok();
    if let Some(normal_form) = normal_form {
        if normal_form.is_zero() {
            return ZeroTest::Proved(true);
        }
        if normal_form.as_rational().is_some() {
            return ZeroTest::Proved(false);
        }
    }
    // The spot check runs on the normal form, where equal arguments of
    // undefined functions have become identical.
    let sampled = normal_form.unwrap_or(value);
    match sampled.spot_check_zero() {
        SpotCheck::NumericallyZero { points } => ZeroTest::NumericallyZero { points },
        // The spot check gives independent values to `y(a)` and `y(b)`; when
        // one undefined function occurs with different arguments, a non-zero
        // sample is no evidence (the arguments may be equal).
        SpotCheck::Nonzero { .. } if has_undefined_function_at_two_arguments(sampled) => {
            ZeroTest::Unknown
        }
        SpotCheck::Nonzero { value, point } => ZeroTest::NumericallyNonzero { value, point },
        SpotCheck::Undecided => ZeroTest::Unknown,
    }
}

/// True if some undefined function (with one derivative order) occurs
/// applied to two different arguments.
fn has_undefined_function_at_two_arguments(value: Expr) -> bool {
    fn collect(value: Expr, seen: &mut Vec<(String, u32, Expr)>) {
        if let View::Applied {
            name,
            derivative_order,
            argument,
        } = value.view()
            && !seen.iter().any(|(known, order, at)| {
                known == name && *order == derivative_order && *at == argument
            })
        {
            seen.push((name.to_string(), derivative_order, argument));
        }
        for child in value.children() {
            collect(child, seen);
        }
    }
    let mut seen = Vec::new();
    collect(value, &mut seen);
    seen.iter().enumerate().any(|(index, (name, order, _))| {
        seen[index + 1..]
            .iter()
            .any(|(other, other_order, _)| other == name && other_order == order)
    })
}

/// The normal form of `is_zero`: `sinh` and `cosh` written as exponentials, then
/// [`ZeroNormaliser`] with base angles taken from the whole expression, repeated (at most
/// four times) while the normalisation of inner parts reveals base angles not yet in the
/// map, so that every level uses the same base angles.
pub(crate) fn zero_normal_form(value: Expr) -> Result<Expr, SimplifyError> {
    // sinh and cosh are exponentials here, so that cosh² − sinh² − 1 is the zero it is.
    let value = crate::rewrite::hyperbolic_as_exponentials(value)?;
    let mut base_angles = BaseAngles::of(value);
    let mut result = value;
    for _ in 0..4 {
        let mut normaliser = ZeroNormaliser {
            memo: HashMap::new(),
            base_angles: base_angles.clone(),
            missing: BaseAngles::default(),
        };
        result = normaliser.normal_form(value)?;
        if !base_angles.merge(&normaliser.missing) {
            break;
        }
    }
    Ok(result)
}

/// [`is_zero`] of `left − right`.
///
/// ```
/// use symlab_cas::{cos, prove_equal, sin, sym, ZeroTest};
/// let x = sym("x");
/// assert_eq!(prove_equal(sin(2 * x), 2 * sin(x) * cos(x)), ZeroTest::Proved(true));
/// ```
pub fn prove_equal(left: Expr, right: Expr) -> ZeroTest {
    match canonical::sub(left, right) {
        Ok(difference) => is_zero(difference),
        Err(_) => ZeroTest::Unknown,
    }
}

/// The normal form used by [`is_zero`] (see [`zero_normal_form`]).
struct ZeroNormaliser {
    memo: HashMap<Expr, Expr>,
    base_angles: BaseAngles,
    missing: BaseAngles,
}

impl ZeroNormaliser {
    fn normal_form(&mut self, value: Expr) -> Result<Expr, SimplifyError> {
        if let Some(&known) = self.memo.get(&value) {
            return Ok(known);
        }
        let inner = self.normalise_kernels(value)?;
        let (expanded, missing) = expand_with_base_angles(inner, &self.base_angles)?;
        self.missing.merge(&missing);
        let (mut ring, mut fraction) = top_level_fraction(expanded)?;
        // Sines at most linear, as in the trig normal form (a squared sine without its cosine
        // gets it), so that the two normal forms agree on the polynomials both hold.
        for angle in angles_with_partners(&mut ring, &fraction)? {
            fraction = reduce_fraction(&fraction, angle, ReducedForm::Cosine);
        }
        let fraction = reduce_root_powers(&mut ring, &fraction)?;
        let result = ring.fraction_to_expr(&fraction)?;
        self.memo.insert(value, result);
        Ok(result)
    }
}

impl KernelPartsNormaliser for ZeroNormaliser {
    fn part_normal_form(&mut self, value: Expr) -> Result<Expr, SimplifyError> {
        self.normal_form(value)
    }
}

/// The kernel ring of `value` (kernels taken as they are) and its fraction
/// in lowest terms.
fn top_level_fraction(value: Expr) -> Result<(KernelRing, PolyFraction), SimplifyError> {
    let (ring, fractions) = KernelRing::from_exprs_within(&[value], SIMPLIFY_TERM_BUDGET)?;
    let fraction = fractions
        .into_iter()
        .next()
        .unwrap_or_else(|| unreachable!("one expression gives one fraction"))
        .normalised();
    Ok((ring, fraction))
}

/// One candidate form: the expression and its size.
#[derive(Clone, Copy)]
struct Candidate {
    value: Expr,
    size: usize,
}

impl Candidate {
    fn new(value: Expr) -> Candidate {
        Candidate {
            value,
            size: expression_size(value),
        }
    }
}

/// Keeps the first candidate of least size.
fn shortest(candidates: &[Candidate]) -> Candidate {
    let mut best = candidates[0];
    for &candidate in &candidates[1..] {
        if candidate.size < best.size {
            best = candidate;
        }
    }
    best
}

#[derive(Default)]
struct Simplifier {
    memo: HashMap<Expr, Expr>,
}

impl Simplifier {
    fn simplify(&mut self, value: Expr) -> Result<Expr, SimplifyError> {
        if let Some(&known) = self.memo.get(&value) {
            return Ok(known);
        }
        let inner = self.normalise_kernels(value)?;
        let result = best_form(inner)?;
        self.memo.insert(value, result);
        Ok(result)
    }
}

/// Step 1: the walk of [`KernelPartsNormaliser`] with every part simplified
/// and the roots of perfect powers taken.
impl KernelPartsNormaliser for Simplifier {
    fn part_normal_form(&mut self, value: Expr) -> Result<Expr, SimplifyError> {
        self.simplify(value)
    }

    fn non_integer_power(&mut self, base: Expr, exponent: Expr) -> Result<Expr, SimplifyError> {
        match exponent.as_rational() {
            Some(rational) => root_of_perfect_powers(self.simplify(base)?, rational),
            None => Ok(canonical::pow(
                self.simplify(base)?,
                self.simplify(exponent)?,
            )?),
        }
    }
}

/// Steps 2–9 for an expression whose parts are already simplified.
fn best_form(inner: Expr) -> Result<Expr, SimplifyError> {
    let candidates = match candidate_forms(inner, false)? {
        Forms::Settled(value) => return Ok(value),
        Forms::Candidates(candidates) => candidates,
    };
    let best = shortest(&candidates);
    let input_size = expression_size(inner);
    if best.size as f64 > MAX_GROWTH_RATIO * input_size as f64 {
        return Ok(inner);
    }
    Ok(best.value)
}

/// What steps 2–8 find: a number or the input itself (step 2, or over the budget), or the
/// candidates to choose from.
enum Forms {
    Settled(Expr),
    Candidates(Vec<Candidate>),
}

/// `value` after step 1 and every candidate of steps 2–8 for it, candidate H included (in
/// the order of the steps): the forms [`crate::shortest_form::shortest_form`] chooses from.
pub(crate) fn simplify_candidates(value: Expr) -> Result<Vec<Expr>, SimplifyError> {
    let inner = Simplifier::default().normalise_kernels(value)?;
    let mut forms = vec![inner];
    match candidate_forms(inner, true)? {
        Forms::Settled(settled) => forms.push(settled),
        Forms::Candidates(candidates) => {
            forms.extend(candidates.iter().map(|candidate| candidate.value));
        }
    }
    Ok(forms)
}

/// Steps 2–8 without the final choice; candidate H (for `shortest_form`) if `grouped`.
fn candidate_forms(inner: Expr, grouped: bool) -> Result<Forms, SimplifyError> {
    if let Ok(normal_form) = zero_normal_form(inner)
        && normal_form.is_number()
    {
        return Ok(Forms::Settled(normal_form));
    }
    let Some((ring, fraction)) = within_budget(top_level_fraction(inner))? else {
        return Ok(Forms::Settled(inner));
    };
    let normal_form = Candidate::new(ring.fraction_to_expr(&fraction)?);
    let mut candidates = vec![normal_form];
    if let Some(reduced) = within_budget(reduce_shortest(&ring, &fraction))? {
        if reduced.value != normal_form.value {
            candidates.push(reduced);
        }
        if !angles_of(&ring).is_empty()
            && let Some(contracted) = within_budget(contract_shortest(reduced))?
        {
            candidates.push(contracted);
        }
    }
    if has_expandable_function(inner) {
        let best_so_far = shortest(&candidates).size;
        candidates.extend(
            within_budget(expanded_candidates(inner, best_so_far))?
                .into_iter()
                .flatten(),
        );
    }
    let best = shortest(&candidates);
    if let Some(Some(factored)) = within_budget(factored_candidate(best.value))? {
        candidates.push(factored);
    }
    let best = shortest(&candidates);
    if let Some(collected) = within_budget(collected_candidates(best.value))? {
        candidates.extend(collected);
    }
    let best = shortest(&candidates);
    if grouped && let Some(grouped) = within_budget(function_grouped_candidates(best.value))? {
        candidates.extend(grouped.into_iter().map(Candidate::new));
    }
    Ok(Forms::Candidates(candidates))
}

/// Step 6: candidates D and E from the base-angle rewrite; E (the costly
/// recombination) only when D is at most [`MAX_RECOMBINATION_GROWTH`] times
/// the best size found so far.
fn expanded_candidates(inner: Expr, best_so_far: usize) -> Result<Vec<Candidate>, SimplifyError> {
    let expanded = expand_to_base_angles(inner)?;
    if expanded == inner
        || expression_size(expanded) > MAX_EXPANSION_GROWTH * expression_size(inner).max(1)
    {
        return Ok(Vec::new());
    }
    let (ring, fraction) = top_level_fraction(expanded)?;
    let reduced = reduce_shortest(&ring, &fraction)?;
    let mut candidates = vec![reduced];
    if reduced.size <= MAX_RECOMBINATION_GROWTH * best_so_far
        && let Some(contracted) = within_budget(contract_shortest(reduced))?
    {
        candidates.push(contracted);
    }
    Ok(candidates)
}

fn has_expandable_function(value: Expr) -> bool {
    if let Node::Function(kind, args) = value.node()
        && matches!(
            kind,
            FunctionKind::Sin | FunctionKind::Cos | FunctionKind::Tan | FunctionKind::Exp
        )
        && (matches!(args[0].node(), Node::Add(_) | Node::Mul(_)) || *kind == FunctionKind::Tan)
    {
        return true;
    }
    value.children().into_iter().any(has_expandable_function)
}

/// Step 4: reduction per angle, keeping the shorter form each time.
fn reduce_shortest(ring: &KernelRing, fraction: &PolyFraction) -> Result<Candidate, SimplifyError> {
    let mut ring = ring.clone();
    let angles = angles_with_partners(&mut ring, fraction)?;
    let ring = &ring;
    let mut current = fraction.clone();
    let mut best = Candidate::new(ring.fraction_to_expr(&current)?);
    for angle in angles {
        let mut options = Vec::with_capacity(2);
        for form in [ReducedForm::Sine, ReducedForm::Cosine] {
            let reduced = reduce_fraction(&current, angle, form);
            let candidate = Candidate::new(ring.fraction_to_expr(&reduced)?);
            options.push((candidate, reduced));
        }
        let (sine, cosine) = (&options[0], &options[1]);
        let (candidate, reduced) = if cosine.0.size < sine.0.size {
            cosine
        } else {
            sine
        };
        current = reduced.clone();
        best = *candidate;
    }
    Ok(best)
}

/// The angles of `ring`, plus those of a sine or cosine that occurs squared
/// without its partner (whose partner is appended to the ring), so that
/// `1 − sin²x` can become `cos²x`.
fn angles_with_partners(
    ring: &mut KernelRing,
    fraction: &PolyFraction,
) -> Result<Vec<Angle>, SimplifyError> {
    let mut angles = angles_of(ring);
    let kernels: Vec<Expr> = ring.kernels().to_vec();
    for (index, kernel) in kernels.into_iter().enumerate() {
        let Node::Function(kind, args) = kernel.node() else {
            continue;
        };
        let partner_kind = match kind {
            FunctionKind::Sin => FunctionKind::Cos,
            FunctionKind::Cos => FunctionKind::Sin,
            _ => continue,
        };
        let squared =
            fraction.numerator.degree(index) >= 2 || fraction.denominator.degree(index) >= 2;
        let known = angles
            .iter()
            .any(|angle| angle.sine == index || angle.cosine == index);
        if !squared || known {
            continue;
        }
        let partner = canonical::function(partner_kind, &[args[0]])?;
        if !matches!(partner.node(), Node::Function(..)) {
            continue;
        }
        let partner_index = ring.index_or_append(partner);
        let (sine, cosine) = if *kind == FunctionKind::Sin {
            (index, partner_index)
        } else {
            (partner_index, index)
        };
        angles.push(Angle {
            argument: args[0],
            sine,
            cosine,
        });
    }
    Ok(angles)
}

/// Step 5: recombination of products for pairs of angles while it shortens.
fn contract_shortest(start: Candidate) -> Result<Candidate, SimplifyError> {
    let mut best = start;
    'improve: for _ in 0..MAX_CONTRACTIONS {
        let (mut ring, fraction) = top_level_fraction(best.value)?;
        let angles = angles_with_partners(&mut ring, &fraction)?;
        for &angle in &angles {
            let mut angle_best: Option<Candidate> = None;
            for rule in DOUBLE_ANGLE_RULES {
                let mut extended = ring.clone();
                let numerator = contract_double(&mut extended, &fraction.numerator, angle, rule)?;
                let denominator =
                    contract_double(&mut extended, &fraction.denominator, angle, rule)?;
                // Only a complete conversion is kept: a result mixing `u`
                // and `2u` is harder to read than either.
                let sine = canonical::function(FunctionKind::Sin, &[angle.argument])?;
                let cosine = canonical::function(FunctionKind::Cos, &[angle.argument])?;
                if let Some(candidate) =
                    rebuilt_candidate(&extended, &fraction, numerator, denominator)?
                    && !candidate.value.has(sine)
                    && !candidate.value.has(cosine)
                    && angle_best.is_none_or(|known| candidate.size < known.size)
                {
                    angle_best = Some(candidate);
                }
            }
            if let Some(candidate) = angle_best
                && candidate.size < best.size
            {
                best = candidate;
                continue 'improve;
            }
        }
        for (first_index, &first) in angles.iter().enumerate() {
            for &second in &angles[first_index + 1..] {
                let mut pair_best: Option<Candidate> = None;
                for rules in PAIR_RULES {
                    let mut extended = ring.clone();
                    let numerator =
                        contract_pair(&mut extended, &fraction.numerator, first, second, rules)?;
                    let denominator =
                        contract_pair(&mut extended, &fraction.denominator, first, second, rules)?;
                    if let Some(candidate) =
                        rebuilt_candidate(&extended, &fraction, numerator, denominator)?
                        && pair_best.is_none_or(|known| candidate.size < known.size)
                    {
                        pair_best = Some(candidate);
                    }
                }
                if let Some(candidate) = pair_best
                    && candidate.size < best.size
                {
                    best = candidate;
                    continue 'improve;
                }
            }
        }
        break;
    }
    Ok(best)
}

/// The candidate from a recombined numerator and/or denominator (`None`
/// for an unchanged side), reduced again as in step 4; `None` if neither
/// side changed.
fn rebuilt_candidate(
    ring: &KernelRing,
    fraction: &PolyFraction,
    numerator: Option<symlab_poly::Poly>,
    denominator: Option<symlab_poly::Poly>,
) -> Result<Option<Candidate>, SimplifyError> {
    if numerator.is_none() && denominator.is_none() {
        return Ok(None);
    }
    let contracted = PolyFraction {
        numerator: numerator.unwrap_or_else(|| fraction.numerator.clone()),
        denominator: denominator.unwrap_or_else(|| fraction.denominator.clone()),
    };
    if contracted.denominator.is_zero() {
        return Ok(None);
    }
    let rebuilt = ring.fraction_to_expr(&contracted.normalised())?;
    let (new_ring, new_fraction) = top_level_fraction(rebuilt)?;
    Ok(Some(reduce_shortest(&new_ring, &new_fraction)?))
}

/// Step 7: the factorised form, when it has at least two non-trivial
/// factors on one side.
fn factored_candidate(value: Expr) -> Result<Option<Candidate>, SimplifyError> {
    let (ring, fraction) = top_level_fraction(value)?;
    if fraction.is_zero() {
        return Ok(None);
    }
    if !factorable(&fraction.numerator) || !factorable(&fraction.denominator) {
        return Ok(None);
    }
    let numerator = factor_poly(&fraction.numerator);
    let denominator = factor_poly(&fraction.denominator);
    let non_trivial = |factors: &[(symlab_poly::Poly, u32)]| {
        factors
            .iter()
            .filter(|(factor, _)| factor.n_terms() > 1)
            .map(|(_, multiplicity)| *multiplicity as usize)
            .sum::<usize>()
    };
    if non_trivial(&numerator.factors) < 2 && non_trivial(&denominator.factors) < 2 {
        return Ok(None);
    }
    let product = canonical::div(
        factorisation_to_expr(&ring, &numerator)?,
        factorisation_to_expr(&ring, &denominator)?,
    )?;
    Ok(Some(Candidate::new(product)))
}

/// Step 8: candidate G, numerator and denominator of `value` each written as
/// its content times its common monomial times the remaining sum (the
/// numerator's content taken with each sign). Empty when neither side has
/// two terms with something in common.
fn collected_candidates(value: Expr) -> Result<Vec<Candidate>, SimplifyError> {
    let (ring, fraction) = top_level_fraction(value)?;
    let numerator = collected_polynomial(&fraction.numerator);
    let denominator = collected_polynomial(&fraction.denominator);
    if numerator.is_none() && denominator.is_none() {
        return Ok(Vec::new());
    }
    let denominator = match denominator {
        Some((content, monomial, rest)) => canonical::mul(&[
            Expr::rational(content),
            ring.poly_to_expr(&monomial)?,
            ring.poly_to_expr(&rest)?,
        ])?,
        None => ring.poly_to_expr(&fraction.denominator)?,
    };
    let Some((content, monomial, rest)) = numerator else {
        let numerator = ring.poly_to_expr(&fraction.numerator)?;
        return Ok(vec![Candidate::new(canonical::div(
            numerator,
            denominator,
        )?)]);
    };
    let monomial = ring.poly_to_expr(&monomial)?;
    let mut candidates = Vec::with_capacity(2);
    for sign in [1, -1] {
        let scaled = rest.scale(&Rational::from(sign));
        let mut signed_content = content.clone();
        signed_content *= Rational::from(sign);
        let factor = Expr::rational(signed_content);
        let product = canonical::mul(&[factor, monomial, ring.poly_to_expr(&scaled)?])?;
        candidates.push(Candidate::new(canonical::div(product, denominator)?));
    }
    Ok(candidates)
}

/// A polynomial of at least two terms as (content, common monomial, rest)
/// with `poly = content · monomial · rest`; `None` if it has fewer terms or
/// its content is ±1 and its terms have no variable in common.
pub(crate) fn collected_polynomial(
    poly: &symlab_poly::Poly,
) -> Option<(Rational, symlab_poly::Poly, symlab_poly::Poly)> {
    if poly.n_terms() < 2 {
        return None;
    }
    let n_vars = poly.n_vars();
    let mut common = vec![u32::MAX; n_vars];
    for (exponents, _) in poly.terms() {
        for (least, &exponent) in common.iter_mut().zip(exponents) {
            *least = (*least).min(exponent);
        }
    }
    let content = poly.content();
    if common.iter().all(|&exponent| exponent == 0) && content.abs().is_one() {
        return None;
    }
    let inverse = Rational::one().checked_div(&content)?;
    let rest = symlab_poly::Poly::from_terms(
        n_vars,
        poly.terms()
            .map(|(exponents, coefficient)| {
                let reduced = exponents
                    .iter()
                    .zip(&common)
                    .map(|(exponent, least)| exponent - least)
                    .collect();
                let mut scaled = coefficient.clone();
                scaled *= &inverse;
                (reduced, scaled)
            })
            .collect(),
    );
    let monomial = symlab_poly::Poly::monomial(&common, Rational::one(), n_vars);
    Some((content, monomial, rest))
}

/// Step 1 for a rational exponent: factors of `base` that are perfect
/// powers of the root's degree are taken out where that is valid.
fn root_of_perfect_powers(base: Expr, exponent: &Rational) -> Result<Expr, SimplifyError> {
    let exponent_expr = Expr::rational(exponent.clone());
    let unchanged = canonical::pow(base, exponent_expr)?;
    let Some(degree) = Rational::from_bigint(exponent.denom()).to_i64() else {
        return Ok(unchanged);
    };
    let Some((ring, fraction)) = within_budget(top_level_fraction(base))? else {
        return Ok(unchanged);
    };
    if fraction.is_zero() || fraction.numerator.is_constant() && fraction.denominator.is_constant()
    {
        return Ok(unchanged);
    }
    if !factorable(&fraction.numerator) || !factorable(&fraction.denominator) {
        return Ok(unchanged);
    }
    let mut outside = Vec::new();
    let mut inside = Vec::new();
    let mut moved = false;
    for (side, factorisation) in [
        (1i64, factor_poly(&fraction.numerator)),
        (-1i64, factor_poly(&fraction.denominator)),
    ] {
        // A negative unit is moved into a factor of odd multiplicity, so that
        // −4(α² − 2) is read as 4(2 − α²) and √(8 − 4α²) becomes 2√(2 − α²).
        let mut unit = factorisation.unit.clone();
        let mut factors = factorisation.factors.clone();
        if unit.is_negative()
            && let Some(odd) = factors
                .iter()
                .position(|(_, multiplicity)| multiplicity % 2 == 1)
        {
            factors[odd].0 = -factors[odd].0.clone();
            unit = -unit;
        }
        let unit_expr = Expr::rational(unit.clone()).try_pow(Expr::integer(side))?;
        let unit_root = canonical::pow(unit_expr, exponent_expr)?;
        if unit.is_positive() && unit_root.as_rational().is_some() {
            moved |= !unit_root.is_one();
            outside.push(unit_root);
        } else {
            inside.push(unit_expr);
        }
        for (factor, multiplicity) in &factors {
            let factor_expr = ring.poly_to_expr(factor)?;
            let multiplicity = i64::from(*multiplicity);
            let whole_powers = multiplicity / degree;
            let extracted = whole_powers * degree;
            let allowed = whole_powers > 0
                && if extracted % 2 == 0 {
                    is_real(factor_expr)
                } else {
                    matches!(
                        sign_of(factor_expr),
                        SignOutcome::Positive | SignOutcome::Nonnegative
                    )
                };
            if allowed {
                moved = true;
                let perfect_power = canonical::pow(factor_expr, Expr::integer(side * extracted))?;
                outside.push(canonical::pow(perfect_power, exponent_expr)?);
                inside.push(canonical::pow(
                    factor_expr,
                    Expr::integer(side * (multiplicity - extracted)),
                )?);
            } else {
                inside.push(canonical::pow(
                    factor_expr,
                    Expr::integer(side * multiplicity),
                )?);
            }
        }
    }
    if !moved {
        return Ok(unchanged);
    }
    outside.push(canonical::pow(canonical::mul(&inside)?, exponent_expr)?);
    Ok(canonical::mul(&outside)?)
}
