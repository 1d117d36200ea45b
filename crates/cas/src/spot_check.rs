//! A numeric spot check for "is this expression zero?", clearly labelled as
//! evidence, not proof.
//!
//! Invariant: the check is deterministic — the sample points come from a
//! fixed-seed generator (SplitMix64, Steele, Lea and Flood, "Fast splittable
//! pseudorandom number generators", OOPSLA 2014) — and its outcome says how
//! much evidence there is; it never claims a proof.

use std::collections::HashMap;

use crate::expr::{Expr, Node};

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
/// Values within this distance of zero (relative to the magnitude of the
/// terms, at least 1) count as zero.
pub(crate) const TOLERANCE: f64 = 1e-9;

impl Expr {
    /// Evaluates `self` at a dozen pseudo-random points (symbols in
    /// [0.1, 1.1], so that positive and interval assumptions up to that range
    /// are typically respected) and reports whether it looked like zero.
    ///
    /// This is a numeric spot check, labelled as such: a `NumericallyZero`
    /// answer is strong evidence but not a proof.
    ///
    /// ```
    /// use symlab_cas::{cos, sin, sym, SpotCheck};
    /// let x = sym("x");
    /// assert_eq!((sin(x).pow(2) + cos(x).pow(2) - 1).spot_check_zero(), SpotCheck::NumericallyZero { points: 12 });
    /// assert!(matches!((sin(x) - x).spot_check_zero(), SpotCheck::Nonzero { .. }));
    /// ```
    pub fn spot_check_zero(self) -> SpotCheck {
        let mut leaves = Vec::new();
        collect_leaves(self, &mut leaves);
        let mut state = 0x5EED_5EED_u64;
        let mut evaluated = 0;
        for _ in 0..N_POINTS {
            let point: Vec<(Expr, f64)> = leaves
                .iter()
                .map(|&leaf| (leaf, 0.1 + next_unit(&mut state)))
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
        if evaluated == 0 {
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
