//! A numeric spot check for "is this expression zero?", clearly labelled as
//! evidence, not proof.
//!
//! Invariant: the check is deterministic — the sample points come from a
//! fixed-seed generator (SplitMix64, Steele, Lea and Flood, "Fast splittable
//! pseudorandom number generators", OOPSLA 2014) — and its outcome says how
//! much evidence there is; it never claims a proof.

use std::collections::HashMap;

use crate::expr::{Expr, FunctionKind, Node};

/// The outcome of [`Expr::spot_check_zero`]. `NumericallyZero` is evidence
/// from sampling only, never a proof.
#[derive(Clone, Debug, PartialEq)]
pub enum SpotCheck {
    /// The value was within the tolerance of zero at every sample point.
    NumericallyZero {
        /// How many points were evaluated.
        points: usize,
    },
    /// The value is clearly non-zero at a sample point.
    Nonzero {
        /// The value found.
        value: f64,
        /// The point, as (symbol or function value, number) pairs.
        point: Vec<(Expr, f64)>,
    },
    /// No sample point could be evaluated (e.g. every point hit a singularity).
    Undecided,
}

/// Number of sample points.
const N_POINTS: usize = 12;
/// How many of the sample points must evaluate for a `NumericallyZero` answer: a value that
/// is defined at only a few of them (a square root of a mostly negative argument) is
/// `Undecided`.
const MIN_EVALUATED_POINTS: usize = 8;
/// Values within this distance of zero (relative to the magnitude of the
/// terms, at least 1) count as zero.
pub(crate) const TOLERANCE: f64 = 1e-9;

impl Expr {
    /// Evaluates `self` at a dozen pseudo-random points and reports whether it
    /// looked like zero. Each symbol is sampled inside its assumed range: in
    /// [0.1, 1.1] without bounds (or with the lower bound 0), within 0.1 to 1.1
    /// of a single bound, strictly inside a bounded interval, and at integers
    /// for an integer symbol. `NumericallyZero` needs at least 8 of the 12
    /// points to evaluate; fewer is `Undecided`.
    ///
    /// This is a numeric spot check, labelled as such: a `NumericallyZero`
    /// answer is strong evidence but not a proof. An expression holding a
    /// Dirac delta is `Undecided`: δ(x − c) evaluates to 0 at every point but
    /// its support, so sampling can never see it.
    ///
    /// ```
    /// use symlab_cas::{cos, sin, sym, SpotCheck};
    /// let x = sym("x");
    /// assert_eq!((sin(x).pow(2) + cos(x).pow(2) - 1).spot_check_zero(), SpotCheck::NumericallyZero { points: 12 });
    /// assert!(matches!((sin(x) - x).spot_check_zero(), SpotCheck::Nonzero { .. }));
    /// ```
    pub fn spot_check_zero(self) -> SpotCheck {
        if self.has_dirac() {
            return SpotCheck::Undecided;
        }
        let mut leaves = Vec::new();
        collect_leaves(self, &mut leaves);
        let mut state = 0x5EED_5EED_u64;
        let mut evaluated = 0;
        for _ in 0..N_POINTS {
            let point: Vec<(Expr, f64)> = leaves
                .iter()
                .map(|&leaf| (leaf, sample_value(leaf, next_unit(&mut state))))
                .collect();
            let values: HashMap<Expr, f64> = point.iter().copied().collect();
            let Ok(value) = self.eval_f64(&values) else {
                continue;
            };
            evaluated += 1;
            let scale = magnitude(self, &values).max(1.0);
            if value.abs() > TOLERANCE * scale {
                return SpotCheck::Nonzero { value, point };
            }
        }
        if evaluated < MIN_EVALUATED_POINTS {
            SpotCheck::Undecided
        } else {
            SpotCheck::NumericallyZero { points: evaluated }
        }
    }
}

impl Expr {
    /// True if [`Expr::spot_check_zero`] found the value numerically zero at
    /// every sample point. This is a numeric spot check, not a proof.
    pub fn is_zero_numerically(self) -> bool {
        matches!(self.spot_check_zero(), SpotCheck::NumericallyZero { .. })
    }
}

impl Expr {
    /// True if a Dirac delta occurs in `self`.
    fn has_dirac(self) -> bool {
        let mut stack = vec![self];
        while let Some(current) = stack.pop() {
            if matches!(current.node(), Node::Function(FunctionKind::Dirac, _)) {
                return true;
            }
            stack.extend(current.children());
        }
        false
    }
}

/// A value for `leaf` inside its assumed range, from `unit` in [0, 1) (see
/// [`Expr::spot_check_zero`]).
pub(crate) fn sample_value(leaf: Expr, unit: f64) -> f64 {
    let Some(symbol) = leaf.as_symbol() else {
        return 0.1 + unit;
    };
    let assumptions = symbol.assumptions();
    let lower = assumptions.lower().map(|bound| bound.value.to_f64());
    let upper = assumptions.upper().map(|bound| bound.value.to_f64());
    let (low, high) = match (lower, upper) {
        (Some(low), Some(high)) => {
            let width = high - low;
            (low + 0.05 * width, high - 0.05 * width)
        }
        (Some(low), None) => (low + 0.1, low + 1.1),
        (None, Some(high)) => (high - 1.1, high - 0.1),
        (None, None) => (0.1, 1.1),
    };
    let value = low + (high - low) * unit;
    if !assumptions.is_integer() {
        return value;
    }
    // An integer symbol takes one of the (up to four) integers from its lower end on, or a
    // value of its range if that holds no integer.
    let lower_closed = assumptions.lower().is_some_and(|bound| bound.closed);
    let upper_closed = assumptions.upper().is_some_and(|bound| bound.closed);
    let first = match (lower, upper) {
        (Some(low), _) if low.ceil() == low && !lower_closed => low + 1.0,
        (Some(low), _) => low.ceil(),
        (None, Some(high)) => high.floor() - 3.0,
        (None, None) => 1.0,
    };
    let candidate = first + (4.0 * unit).floor();
    let inside = |value: f64| {
        lower.is_none_or(|low| value > low || (lower_closed && value == low))
            && upper.is_none_or(|high| value < high || (upper_closed && value == high))
    };
    if inside(candidate) {
        candidate
    } else if inside(first) {
        first
    } else {
        value
    }
}

/// The largest absolute value of the terms of a sum, to scale the tolerance.
fn magnitude(value: Expr, values: &HashMap<Expr, f64>) -> f64 {
    match value.node() {
        Node::Add(seq) => seq
            .pairs
            .iter()
            .filter_map(|pair| {
                let term = crate::canonical::mul(&[pair.coefficient, pair.rest]).ok()?;
                term.eval_f64(values).ok()
            })
            .fold(seq.number.to_f64().abs(), |largest, term| {
                largest.max(term.abs())
            }),
        _ => value.eval_f64(values).map_or(0.0, f64::abs),
    }
}

/// Symbols and undefined-function values, the leaves that need values
/// (a constant such as π has its own value and is not sampled).
fn collect_leaves(value: Expr, found: &mut Vec<Expr>) {
    match value.node() {
        Node::Symbol(symbol) if symbol.constant().is_some() => {}
        Node::Symbol(_) | Node::Applied(_) if !found.contains(&value) => found.push(value),
        Node::Symbol(_) | Node::Applied(_) => {}
        _ => {
            for child in value.children() {
                collect_leaves(child, found);
            }
        }
    }
}

/// The next number in [0, 1) from a SplitMix64 state.
fn next_unit(state: &mut u64) -> f64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut mixed = *state;
    mixed = (mixed ^ (mixed >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    mixed = (mixed ^ (mixed >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    mixed ^= mixed >> 31;
    (mixed >> 11) as f64 / (1u64 << 53) as f64
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assume::{in_open, integer, negative, sym};
    use crate::ops::{abs, cos, log, rat, sin};

    #[test]
    fn a_value_defined_at_few_points_is_undecided() {
        // log(x − 9/10) is defined only for x > 9/10, two of the twelve sample points in
        // [0.1, 1.1]; sin² + cos² − 1 is 0 there, which is too little to call the product 0.
        let x = sym("x");
        let few = log(x - rat(9, 10)) * (sin(x).pow(2) + cos(x).pow(2) - 1);
        assert_eq!(few.spot_check_zero(), SpotCheck::Undecided);
        // Defined everywhere, the same identity is numerically zero at all twelve points.
        let everywhere = sin(x).pow(2) + cos(x).pow(2) - 1;
        assert_eq!(
            everywhere.spot_check_zero(),
            SpotCheck::NumericallyZero { points: 12 }
        );
    }

    #[test]
    fn symbols_are_sampled_inside_their_assumed_range() {
        // For 2 < a < 3, p = a² − 5a + 6 = (a − 2)(a − 3) < 0, so |p| + p = 0; for a in
        // [0.1, 1.1] it would be 2p > 0.
        let a = sym("a").assume(in_open(2, 3));
        let p = a.pow(2) - 5 * a + 6;
        assert!(matches!(
            (abs(p) + p).spot_check_zero(),
            SpotCheck::NumericallyZero { .. }
        ));
        // For b < 0, |b| + b = 0.
        let b = sym("b").assume(negative());
        let q = b.pow(3) + b;
        assert!(matches!(
            (abs(q) + q).spot_check_zero(),
            SpotCheck::NumericallyZero { .. }
        ));
        // An integer n is sampled at integers, where sin(π·n) = 0.
        let n = sym("n").assume(integer());
        let sine = sin(crate::constant::pi() * n);
        assert!(
            matches!(sine.spot_check_zero(), SpotCheck::NumericallyZero { .. }),
            "{sine:?}"
        );
        for unit in [0.0, 0.3, 0.6, 0.99] {
            assert_eq!(sample_value(n, unit).fract(), 0.0);
            assert!(sample_value(a, unit) > 2.0 && sample_value(a, unit) < 3.0);
            assert!(sample_value(b, unit) < 0.0);
        }
    }
}
