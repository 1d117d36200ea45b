//! A canonical expanded form for polynomials in sines and cosines (the form in which this
//! crate keeps positions, energies, mass matrices and forces), the zero test of the crate's
//! checks (RᵀR = I, det R = 1, S + Sᵀ = 0, energies equal to the sheet's), which is the
//! engine's `is_zero`, and a readable form in relative angles (cos(φ₂ − φ₁) instead of its
//! expansion) for display.
//!
//! Invariant: [`trig_normal_form`] never changes the value of an expression, and for a
//! polynomial in `sin(aⱼ)`, `cos(aⱼ)` and other kernels, where every angle is an integer
//! combination of independent atoms `aⱼ` (coordinates such as φ₁(t), symbols), the result is
//! unique: two such expressions are equal exactly when their normal forms are the same handle.
//! So a normal form equal to 0 is a proof, not a sample.
//!
//! The reduction (the classical basis of the ring `Q[sin a, cos a]/(sin²a + cos²a − 1)`, see
//! Cox, Little and O'Shea, *Ideals, Varieties, and Algorithms*, §5.2):
//!
//! 1. angles that are sums are split by the addition theorems
//!    `sin(a + b) = sin a cos b + cos a sin b`, `cos(a + b) = cos a cos b − sin a sin b`, and
//!    integer multiples `n·a` (|n| ≤ [`MAX_ANGLE_MULTIPLE`]) as `(n − 1)·a + a`;
//! 2. the result is expanded ([`Expr::expand`]);
//! 3. every power `sinᵏ(a)` with `k ≥ 2` becomes `sin^(k mod 2)(a)·(1 − cos²a)^⌊k/2⌋`, and the
//!    result is expanded again, so that every monomial has degree ≤ 1 in each sine.
//!
//! Two implementations give this form. [`trig_normal_form`] first converts the expression to a
//! [`TrigPolynomial`](crate::trig_polynomial) (the steps on flat term tables, fast); what that
//! representation cannot hold (listed in its module) goes through the rewrite of the
//! expression graph, steps 1–3 as written. The form is unique, so both give the same expression (a tested claim).
//!
//! Why this stays beside the engine's `simplify`: `simplify` returns the *shortest* of several
//! equal forms, which is good for reading but not canonical, while the Lagrange steps need a
//! canonical expanded polynomial (coefficients of q̈ are read off by differentiation, the mass
//! matrix is compared entry by entry, `det M` must be the same handle each time). Quotients are
//! not brought to a common denominator here; the crate only builds polynomials in sines and
//! cosines. Deciding whether something is zero is the engine's job: [`zero_check`] calls
//! [`symlab_cas::is_zero`], which also handles quotients and roots.

use std::collections::HashMap;

use symlab_cas::{Expr, FunctionKind, MathError, View, ZeroTest, cos, sin, try_function, try_sum};

use crate::trig_polynomial::KernelTable;

/// The largest integer multiple `n` in `sin(n·a)` that step 1 expands; larger multiples stay
/// kernels of their own (the normal form is then unique only among expressions that use them
/// in the same way).
pub const MAX_ANGLE_MULTIPLE: i64 = 12;

/// Which normal form proved an identity.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NormalFormMethod {
    /// The engine's [`is_zero`](symlab_cas::is_zero): base angles, the rational normal form
    /// over the kernels and the reduction modulo `sin² + cos² = 1`.
    EngineZeroTest,
}

/// Whether an expression is zero, and how that is known.
#[derive(Clone, Debug, PartialEq)]
pub enum ZeroCheck {
    /// The engine's normal form is exactly 0: a proof.
    Zero {
        /// The normal form used.
        method: NormalFormMethod,
    },
    /// The engine could not prove it, but the expression vanished at every sample point of
    /// its numeric spot check: evidence, not proof.
    NumericallyZero {
        /// The trig normal form of the expression (for the error message).
        normal_form: Expr,
        /// How many sample points were evaluated.
        points: usize,
    },
    /// The expression is not zero: its normal form is a non-zero number, or it is non-zero
    /// at a sample point.
    Nonzero {
        /// Its trig normal form.
        normal_form: Expr,
    },
    /// Neither proved zero nor shown non-zero (e.g. it could not be evaluated at any sample
    /// point).
    Undecided {
        /// Its trig normal form.
        normal_form: Expr,
    },
}

impl ZeroCheck {
    /// True for [`ZeroCheck::Zero`] (proved) only.
    pub fn is_proved_zero(&self) -> bool {
        matches!(self, ZeroCheck::Zero { .. })
    }
}

/// The normal form of `value` described in the module documentation.
///
/// ```
/// use symlab_cas::{coord, cos, sin};
/// use symlab_mechanics::trig_normal_form;
/// let [a, b] = [coord("phi_1"), coord("phi_2")];
/// let left = cos(b - a);
/// let right = cos(a) * cos(b) + sin(a) * sin(b);
/// assert_eq!(trig_normal_form(left - right).unwrap(), 0.into());
/// assert_eq!(trig_normal_form(sin(a).pow(2) + cos(a).pow(2)).unwrap(), 1.into());
/// ```
pub fn trig_normal_form(value: Expr) -> Result<Expr, MathError> {
    TrigNormaliser::default().normal_form(value)
}

/// [`trig_normal_form`] for many expressions that share parts (the entries of one matrix),
/// converting the shared parts once: use it as `matrix.map(shared_trig_normal_form())`.
pub(crate) fn shared_trig_normal_form() -> impl FnMut(Expr) -> Result<Expr, MathError> {
    let mut normaliser = TrigNormaliser::default();
    move |value| normaliser.normal_form(value)
}

/// The normal form through one [`KernelTable`], falling back to the expression rewrite.
#[derive(Default)]
struct TrigNormaliser {
    table: KernelTable,
}

impl TrigNormaliser {
    fn normal_form(&mut self, value: Expr) -> Result<Expr, MathError> {
        if matches!(
            value.view(),
            View::Number(_) | View::Symbol(_) | View::Applied { .. }
        ) {
            return Ok(value);
        }
        match self.table.polynomial_of(value) {
            Some(polynomial) => self.table.to_expr(&polynomial),
            None => generic_trig_normal_form(value),
        }
    }
}

/// The normal form by rewriting the expression graph (steps 1–3 above), for what the
/// polynomial representation of [`crate::trig_polynomial`] cannot hold; it gives the same
/// result wherever both apply (a tested claim).
pub(crate) fn generic_trig_normal_form(value: Expr) -> Result<Expr, MathError> {
    let split = TrigRewriter::new(Rewrite::SplitAngles).rewrite(value)?;
    let expanded = split.expand()?;
    let reduced = TrigRewriter::new(Rewrite::ReduceSinePowers).rewrite(expanded)?;
    reduced.expand()
}

/// Whether `value` is zero, decided by the engine's [`is_zero`](symlab_cas::is_zero) (a
/// proof by its normal form, or its clearly labelled numeric spot check). The outcome carries
/// the [`trig_normal_form`] of `value` where it is not a proof, so that error messages show
/// the residual in the same form as the crate's other results.
pub fn zero_check(value: Expr) -> Result<ZeroCheck, MathError> {
    let normal_form = || trig_normal_form(value);
    Ok(match symlab_cas::is_zero(value) {
        ZeroTest::Proved(true) => ZeroCheck::Zero {
            method: NormalFormMethod::EngineZeroTest,
        },
        ZeroTest::NumericallyZero { points } => ZeroCheck::NumericallyZero {
            normal_form: normal_form()?,
            points,
        },
        ZeroTest::Proved(false) | ZeroTest::NumericallyNonzero { .. } => ZeroCheck::Nonzero {
            normal_form: normal_form()?,
        },
        ZeroTest::Unknown => ZeroCheck::Undecided {
            normal_form: normal_form()?,
        },
    })
}

/// The parts of `value` as a linear function of `unknowns`: `value = Σⱼ cⱼ·uⱼ − r` gives
/// `Ok(Ok(([c₁, …], r)))`, every part in the trig normal form (each `cⱼ = ∂value/∂uⱼ`, and
/// `r = −value` at `u = 0`); `Ok(Err(j))` if the coefficient of `unknowns[j]` still contains
/// an unknown, so `value` is not linear in them.
pub(crate) fn linear_parts(
    value: Expr,
    unknowns: &[Expr],
) -> Result<Result<(Vec<Expr>, Expr), usize>, crate::MechanicsError> {
    let mut coefficients = Vec::with_capacity(unknowns.len());
    for (index, &unknown) in unknowns.iter().enumerate() {
        let coefficient = trig_normal_form(symlab_cas::diff(value, unknown)?)?;
        if unknowns.iter().any(|&u| coefficient.has(u)) {
            return Ok(Err(index));
        }
        coefficients.push(coefficient);
    }
    let at_zero: Vec<(Expr, Expr)> = unknowns.iter().map(|&u| (u, Expr::zero())).collect();
    let negated_rest = trig_normal_form(value.subs_many(&at_zero)?.try_mul(Expr::integer(-1))?)?;
    Ok(Ok((coefficients, negated_rest)))
}

/// `value` rewritten in relative angles, for reading: the trig normal form of `value` in the
/// atoms `reference` and `angle − reference` for each pair `(angle, reference)`, with the
/// relative angle put back as the kernel `angle − reference`. So the double pendulum's
/// `cos φ₁ cos φ₂ + sin φ₁ sin φ₂` reads `cos(φ₂ − φ₁)` again, and `det M` reads
/// `a·d − b²·cos²(φ₂ − φ₁)`. Pairs are taken in order, so a chain `[(φ₂, φ₁), (φ₃, φ₂)]`
/// uses φ₁, φ₂ − φ₁ and φ₃ − φ₂. The value never changes; the result is meant for display
/// (apply [`trig_normal_form`] again to compare).
///
/// ```
/// use symlab_cas::{coord, cos, sin, sym};
/// use symlab_mechanics::relative_angle_form;
/// let [a, b] = [coord("phi_1"), coord("phi_2")];
/// let l = sym("l");
/// let expanded = l * (cos(a) * cos(b) + sin(a) * sin(b));
/// assert_eq!(relative_angle_form(expanded, &[(b, a)]).unwrap(), l * cos(b - a));
/// ```
pub fn relative_angle_form(
    value: Expr,
    relative_angles: &[(Expr, Expr)],
) -> Result<Expr, MathError> {
    let mut forward: Vec<(Expr, Expr)> = Vec::with_capacity(relative_angles.len());
    let mut backward: Vec<(Expr, Expr)> = Vec::with_capacity(relative_angles.len());
    for (index, &(angle, reference)) in relative_angles.iter().enumerate() {
        // A private symbol for the relative angle; it never survives the back-substitution.
        let relative = symlab_cas::sym(&format!("relative_angle_{}__", index + 1));
        let resolved_reference = forward
            .iter()
            .find(|(earlier, _)| *earlier == reference)
            .map_or(reference, |&(_, replacement)| replacement);
        forward.push((angle, resolved_reference.try_add(relative)?));
        backward.push((relative, angle.try_sub(reference)?));
    }
    let in_atoms = trig_normal_form(value.subs_many(&forward)?)?;
    in_atoms.subs_many(&backward)
}

/// The rewrite a [`TrigRewriter`] applies at each node.
#[derive(Clone, Copy)]
enum Rewrite {
    /// Step 1: addition theorems on the angles of sin and cos.
    SplitAngles,
    /// Step 3: `sinᵏ = sin^(k mod 2)·(1 − cos²)^⌊k/2⌋`.
    ReduceSinePowers,
}

/// A bottom-up rebuild of an expression with one rewrite, memoised per node.
struct TrigRewriter {
    rewrite: Rewrite,
    memo: HashMap<Expr, Expr>,
}

impl TrigRewriter {
    fn new(rewrite: Rewrite) -> TrigRewriter {
        TrigRewriter {
            rewrite,
            memo: HashMap::new(),
        }
    }

    fn rewrite(&mut self, value: Expr) -> Result<Expr, MathError> {
        if let Some(&known) = self.memo.get(&value) {
            return Ok(known);
        }
        let result = match value.view() {
            View::Number(_) | View::Symbol(_) | View::Applied { .. } => value,
            View::Add { constant, terms } => {
                let mut parts = vec![Expr::number(constant.clone())];
                for term in terms {
                    parts.push(self.rewrite(term.rest)?.try_mul(term.coefficient)?);
                }
                try_sum(&parts)?
            }
            View::Mul {
                coefficient,
                factors,
            } => {
                let mut product = Expr::number(coefficient.clone());
                for factor in factors {
                    product = product.try_mul(self.power(factor.rest, factor.coefficient)?)?;
                }
                product
            }
            View::Pow { base, exponent } => self.power(base, exponent)?,
            View::Function { kind, args } => {
                let args = args
                    .iter()
                    .map(|&argument| self.rewrite(argument))
                    .collect::<Result<Vec<_>, _>>()?;
                match (self.rewrite, kind) {
                    (Rewrite::SplitAngles, FunctionKind::Sin) => split_sine(args[0])?,
                    (Rewrite::SplitAngles, FunctionKind::Cos) => split_cosine(args[0])?,
                    _ => rebuild_function(kind, &args, value)?,
                }
            }
        };
        self.memo.insert(value, result);
        Ok(result)
    }

    /// `base^exponent` with both parts rewritten, and step 3 applied to sine powers.
    fn power(&mut self, base: Expr, exponent: Expr) -> Result<Expr, MathError> {
        let base = self.rewrite(base)?;
        let exponent = self.rewrite(exponent)?;
        if let (Rewrite::ReduceSinePowers, Some(power)) = (self.rewrite, exponent.as_i64())
            && power >= 2
            && let View::Function {
                kind: FunctionKind::Sin,
                args,
            } = base.view()
        {
            let cosine_squared = cos(args[0]).try_pow(Expr::integer(2))?;
            let one_minus = Expr::one().try_sub(cosine_squared)?;
            return base
                .try_pow(Expr::integer(power % 2))?
                .try_mul(one_minus.try_pow(Expr::integer(power / 2))?);
        }
        base.try_pow(exponent)
    }
}

/// A known function rebuilt on new arguments (the original if the arity does not fit, which
/// cannot happen for arguments taken from a canonical node).
fn rebuild_function(kind: FunctionKind, args: &[Expr], original: Expr) -> Result<Expr, MathError> {
    try_function(kind, args).unwrap_or(Ok(original))
}

/// An angle split into a first part and the rest, `angle = first + rest`, or `None` if it is
/// an atom for step 1.
fn split_angle(angle: Expr) -> Result<Option<(Expr, Expr)>, MathError> {
    match angle.view() {
        View::Add { constant, terms } => {
            let first = if constant.is_zero() && !terms.is_empty() {
                terms[0].rest.try_mul(terms[0].coefficient)?
            } else {
                Expr::number(constant.clone())
            };
            Ok(Some((first, angle.try_sub(first)?)))
        }
        View::Mul {
            coefficient,
            factors,
        } => {
            let Some(multiple) = Expr::number(coefficient.clone()).as_i64() else {
                return Ok(None);
            };
            if multiple.abs() < 2 || multiple.abs() > MAX_ANGLE_MULTIPLE || factors.is_empty() {
                return Ok(None);
            }
            let unit = angle.try_div(Expr::integer(multiple))?;
            let step = if multiple > 0 {
                unit
            } else {
                unit.try_mul(Expr::integer(-1))?
            };
            Ok(Some((step, angle.try_sub(step)?)))
        }
        _ => Ok(None),
    }
}

/// Step 1 for `sin(angle)`.
fn split_sine(angle: Expr) -> Result<Expr, MathError> {
    match split_angle(angle)? {
        None => Ok(sin(angle)),
        Some((first, rest)) => {
            let (sin_first, cos_first) = (split_sine(first)?, split_cosine(first)?);
            let (sin_rest, cos_rest) = (split_sine(rest)?, split_cosine(rest)?);
            sin_first
                .try_mul(cos_rest)?
                .try_add(cos_first.try_mul(sin_rest)?)
        }
    }
}

/// Step 1 for `cos(angle)`.
fn split_cosine(angle: Expr) -> Result<Expr, MathError> {
    match split_angle(angle)? {
        None => Ok(cos(angle)),
        Some((first, rest)) => {
            let (sin_first, cos_first) = (split_sine(first)?, split_cosine(first)?);
            let (sin_rest, cos_rest) = (split_sine(rest)?, split_cosine(rest)?);
            cos_first
                .try_mul(cos_rest)?
                .try_sub(sin_first.try_mul(sin_rest)?)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use symlab_cas::{coord, sym};

    /// Identities that the normal form must prove, one per line: `left => right`.
    #[test]
    fn proves_the_trig_identities_the_checks_need() {
        let [a, b, c] = [coord("phi_1"), coord("phi_2"), sym("c")];
        let cases: Vec<(&str, Expr, Expr)> = vec![
            ("pythagoras", sin(a).pow(2) + cos(a).pow(2), 1.into()),
            (
                "difference angle",
                cos(b - a),
                cos(a) * cos(b) + sin(a) * sin(b),
            ),
            ("odd difference", sin(a - b), -sin(b - a)),
            ("double angle", sin(2 * a), 2 * sin(a) * cos(a)),
            (
                "triple sum",
                cos(a + b + c),
                cos(a) * cos(b + c) - sin(a) * sin(b + c),
            ),
            ("fourth power", sin(a).pow(4), (1 - cos(a).pow(2)).pow(2)),
            ("negative multiple", cos(-3 * a), cos(3 * a)),
        ];
        for (name, left, right) in cases {
            assert_eq!(
                trig_normal_form(left - right).unwrap(),
                Expr::zero(),
                "{name}"
            );
        }
    }

    #[test]
    fn relative_angles_give_back_the_difference_kernels_of_a_chain() {
        let [a, b, c] = [coord("phi_1"), coord("phi_2"), coord("phi_3")];
        let chain = [(b, a), (c, b)];
        let cases: Vec<(&str, Expr, Expr)> = vec![
            ("difference", cos(a) * cos(b) + sin(a) * sin(b), cos(b - a)),
            (
                "square",
                (cos(a) * cos(b) + sin(a) * sin(b)).pow(2),
                cos(b - a).pow(2),
            ),
            ("second link", sin(c) * cos(b) - cos(c) * sin(b), sin(c - b)),
            ("no angle", sym("x"), sym("x")),
        ];
        for (name, value, expected) in cases {
            let readable = relative_angle_form(trig_normal_form(value).unwrap(), &chain).unwrap();
            assert_eq!(readable, expected, "{name}");
            let back = trig_normal_form(readable - value).unwrap();
            assert_eq!(back, Expr::zero(), "{name}: the value is kept");
        }
    }

    #[test]
    fn zero_check_distinguishes_proof_evidence_and_nonzero() {
        let a = coord("phi_1");
        assert!(
            zero_check(sin(a).pow(2) + cos(a).pow(2) - 1)
                .unwrap()
                .is_proved_zero()
        );
        assert!(matches!(
            zero_check(sin(a) - cos(a)).unwrap(),
            ZeroCheck::Nonzero { .. }
        ));
        let quotient = sin(a) / cos(a) - sin(a) * cos(a) / cos(a).pow(2);
        assert!(!matches!(
            zero_check(quotient).unwrap(),
            ZeroCheck::Nonzero { .. }
        ));
    }
}
