//! The crate's use of the engine's trig normal form ([`symlab_cas::trig_normal_form`], the
//! canonical expanded form in which this crate keeps positions, energies, mass matrices and
//! forces): the zero test of the crate's checks (RᵀR = I, det R = 1, S + Sᵀ = 0, energies equal
//! to the sheet's), which is the engine's `is_zero`, the split of a residual into the parts
//! linear in unknowns, and a readable form in relative angles (cos(φ₂ − φ₁) instead of its
//! expansion) for display.
//!
//! Invariant: nothing here changes the value of an expression; every part it returns is in the
//! trig normal form (or, for [`relative_angle_form`], is meant for display only). The normal
//! form itself, its steps and its two routes live in the engine; this crate only re-exports
//! [`trig_normal_form`] and [`MAX_ANGLE_MULTIPLE`], so that its public names stay.

use symlab_cas::{Expr, MathError, TrigNormaliser, ZeroTest};

pub use symlab_cas::{MAX_ANGLE_MULTIPLE, trig_normal_form};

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

/// [`trig_normal_form`] for many expressions that share parts (the entries of one matrix),
/// converting the shared parts once: use it as `matrix.map(shared_trig_normal_form())`.
pub(crate) fn shared_trig_normal_form() -> impl FnMut(Expr) -> Result<Expr, MathError> {
    let mut normaliser = TrigNormaliser::new();
    move |value| normaliser.normal_form(value)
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
#[cfg(test)]
mod tests {
    use super::*;
    use symlab_cas::{coord, cos, sin, sym};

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
