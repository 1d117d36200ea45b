//! The addition theorems, stated once: the sine and cosine of a sum of angles, and of an
//! integer multiple of one angle, from the sines and cosines of the parts. Step 1 of the trig
//! normal form (both of its routes) and the base-angle rewrite of `simplify` and `is_zero`
//! (`trig.rs`) all split angles here, each in its own arithmetic ([`AngleArithmetic`]:
//! expressions, or the polynomials of a [`TrigKernelTable`](super::trig_normal_form::TrigKernelTable)).
//!
//! Invariant: the results are the identities
//! `sin(a + b) = sin a·cos b + cos a·sin b`, `cos(a + b) = cos a·cos b − sin a·sin b` and
//! `sin(−a) = −sin a`, `cos(−a) = cos a`, applied in the arithmetic given, so they never
//! change a value; an integer multiple `m·a` is the sum `a + a + … + a` (|m| − 1 additions).

use crate::canonical;
use crate::error::MathError;
use crate::expr::{Expr, FunctionKind};

/// The ring operations the addition theorems need, on values of one representation.
pub(crate) trait AngleArithmetic {
    /// A value: the sine or cosine of some angle, or a product and sum of them.
    type Value: Clone;
    /// Why an operation failed (an arithmetic that cannot fail uses
    /// [`std::convert::Infallible`]).
    type Error;

    /// `left · right`.
    fn product(
        &mut self,
        left: &Self::Value,
        right: &Self::Value,
    ) -> Result<Self::Value, Self::Error>;
    /// `left + right`.
    fn sum(&mut self, left: Self::Value, right: Self::Value) -> Result<Self::Value, Self::Error>;
    /// `left − right`.
    fn difference(
        &mut self,
        left: Self::Value,
        right: Self::Value,
    ) -> Result<Self::Value, Self::Error>;
    /// `−value`.
    fn negative(&mut self, value: Self::Value) -> Result<Self::Value, Self::Error>;
}

/// The sine and the cosine of one angle, in the representation of an [`AngleArithmetic`].
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct SineAndCosine<Value> {
    /// `sin u`.
    pub(crate) sine: Value,
    /// `cos u`.
    pub(crate) cosine: Value,
}

/// `sin(a + b)` and `cos(a + b)` from those of `a` and `b`.
pub(crate) fn of_sum<A: AngleArithmetic>(
    arithmetic: &mut A,
    a: &SineAndCosine<A::Value>,
    b: &SineAndCosine<A::Value>,
) -> Result<SineAndCosine<A::Value>, A::Error> {
    let sine_cosine = arithmetic.product(&a.sine, &b.cosine)?;
    let cosine_sine = arithmetic.product(&a.cosine, &b.sine)?;
    let cosine_cosine = arithmetic.product(&a.cosine, &b.cosine)?;
    let sine_sine = arithmetic.product(&a.sine, &b.sine)?;
    Ok(SineAndCosine {
        sine: arithmetic.sum(sine_cosine, cosine_sine)?,
        cosine: arithmetic.difference(cosine_cosine, sine_sine)?,
    })
}

/// `sin(m·u)` and `cos(m·u)` for a non-zero integer `m` from those of `u`, as the sum of `|m|`
/// copies of `u` (negated sine for `m < 0`). The caller bounds `|m|`: the result has about
/// `|m|` terms per power of `sin u` and `cos u`.
pub(crate) fn of_multiple<A: AngleArithmetic>(
    arithmetic: &mut A,
    unit: &SineAndCosine<A::Value>,
    multiple: i64,
) -> Result<SineAndCosine<A::Value>, A::Error> {
    let mut result = unit.clone();
    for _ in 1..multiple.unsigned_abs() {
        result = of_sum(arithmetic, &result, unit)?;
    }
    if multiple < 0 {
        result.sine = arithmetic.negative(result.sine)?;
    }
    Ok(result)
}

/// The sine and cosine of `Σ mᵢ·uᵢ` from those of each `uᵢ` with its non-zero integer
/// multiple `mᵢ` ([`of_multiple`] for each part, then [`of_sum`] from left to right); `None`
/// for an empty sum (the angle 0, whose sine and cosine the caller writes in its own
/// representation).
pub(crate) fn of_combination<A: AngleArithmetic>(
    arithmetic: &mut A,
    parts: impl IntoIterator<Item = (SineAndCosine<A::Value>, i64)>,
) -> Result<Option<SineAndCosine<A::Value>>, A::Error> {
    let mut total: Option<SineAndCosine<A::Value>> = None;
    for (unit, multiple) in parts {
        let part = if multiple == 1 {
            unit
        } else {
            of_multiple(arithmetic, &unit, multiple)?
        };
        total = Some(match total {
            None => part,
            Some(sum) => of_sum(arithmetic, &sum, &part)?,
        });
    }
    Ok(total)
}

/// Expressions, built by the canonical constructors. With `expanded`, every sum and
/// difference is multiplied out, so that the repeated additions of a multiple stay flat
/// polynomials in the sines and cosines of the parts.
pub(crate) struct ExpressionArithmetic {
    /// Whether sums and differences are expanded as they are made.
    pub(crate) expanded: bool,
}

impl ExpressionArithmetic {
    fn finish(&self, value: Expr) -> Result<Expr, MathError> {
        if self.expanded {
            value.expand()
        } else {
            Ok(value)
        }
    }
}

impl AngleArithmetic for ExpressionArithmetic {
    type Value = Expr;
    type Error = MathError;

    fn product(&mut self, left: &Expr, right: &Expr) -> Result<Expr, MathError> {
        canonical::mul(&[*left, *right])
    }
    fn sum(&mut self, left: Expr, right: Expr) -> Result<Expr, MathError> {
        self.finish(canonical::add(&[left, right])?)
    }
    fn difference(&mut self, left: Expr, right: Expr) -> Result<Expr, MathError> {
        self.finish(canonical::sub(left, right)?)
    }
    fn negative(&mut self, value: Expr) -> Result<Expr, MathError> {
        canonical::neg(value)
    }
}

/// `sin(angle)` and `cos(angle)` as expressions, without splitting the angle.
pub(crate) fn of_expression(angle: Expr) -> Result<SineAndCosine<Expr>, MathError> {
    Ok(SineAndCosine {
        sine: canonical::function(FunctionKind::Sin, &[angle])?,
        cosine: canonical::function(FunctionKind::Cos, &[angle])?,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Plain `f64` arithmetic on numeric sines and cosines: the theorems must give the sine
    /// and cosine of the summed angle, as `f64::sin` and `f64::cos` compute them.
    struct Floats;

    impl AngleArithmetic for Floats {
        type Value = f64;
        type Error = std::convert::Infallible;

        fn product(&mut self, left: &f64, right: &f64) -> Result<f64, Self::Error> {
            Ok(left * right)
        }
        fn sum(&mut self, left: f64, right: f64) -> Result<f64, Self::Error> {
            Ok(left + right)
        }
        fn difference(&mut self, left: f64, right: f64) -> Result<f64, Self::Error> {
            Ok(left - right)
        }
        fn negative(&mut self, value: f64) -> Result<f64, Self::Error> {
            Ok(-value)
        }
    }

    fn of_angle(angle: f64) -> SineAndCosine<f64> {
        SineAndCosine {
            sine: angle.sin(),
            cosine: angle.cos(),
        }
    }

    fn assert_close(found: &SineAndCosine<f64>, angle: f64) {
        assert!(
            (found.sine - angle.sin()).abs() < 1e-12,
            "sin({angle}): {found:?}"
        );
        assert!(
            (found.cosine - angle.cos()).abs() < 1e-12,
            "cos({angle}): {found:?}"
        );
    }

    #[test]
    fn sums_multiples_and_combinations_give_the_summed_angle() {
        let Ok(sum) = of_sum(&mut Floats, &of_angle(0.3), &of_angle(-1.1));
        assert_close(&sum, 0.3 - 1.1);
        for multiple in [-7, -2, -1, 1, 2, 5, 12] {
            let Ok(found) = of_multiple(&mut Floats, &of_angle(0.7), multiple);
            assert_close(&found, multiple as f64 * 0.7);
        }
        let parts = [(of_angle(0.2), 3), (of_angle(1.3), -2), (of_angle(-0.4), 1)];
        let Ok(Some(found)) = of_combination(&mut Floats, parts) else {
            panic!("three parts give a sum");
        };
        assert_close(&found, 3.0 * 0.2 - 2.0 * 1.3 - 0.4);
        let Ok(empty) = of_combination(&mut Floats, []);
        assert_eq!(empty, None);
    }
}
