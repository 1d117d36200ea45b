//! `vpa`: the value of a constant expression to N significant decimal digits, evaluated in
//! arbitrary-precision binary floating point (the `astro-float` crate).
//!
//! Invariant: every digit returned is correct up to rounding of the last one. The expression
//! is evaluated twice, with 64 and with 128 guard bits beyond the bits N digits need; the two
//! results must round to the same N digits (otherwise more guard bits are tried, and a value
//! that never settles, such as a cancellation to zero, is a [`VpaError`]). Where `eval_f64`
//! can evaluate the expression, the result must also agree with it to f64 accuracy.

use std::collections::HashMap;
use std::fmt;

use astro_float::{BigFloat, Consts, Radix, RoundingMode};
use thiserror::Error;

use crate::expr::{Constant, Expr, FunctionKind, View};
use crate::number::Number;

/// The most significant digits `vpa` computes.
pub const MAX_VPA_DIGITS: usize = 10_000;

const ROUNDING: RoundingMode = RoundingMode::ToEven;

/// Why `vpa` declined.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum VpaError {
    /// The expression has a free symbol (or an undefined function), so it has no number value.
    #[error("vpa: `{name}` has no numeric value (substitute a number for it first)")]
    NotConstant {
        /// The symbol or function, in input form.
        name: String,
    },
    /// A part of the expression is not a finite real number.
    #[error("vpa: `{expression}` is not a finite real number")]
    NotReal {
        /// The part, in input form.
        expression: String,
    },
    /// The number of digits is outside `1..=MAX_VPA_DIGITS`.
    #[error("vpa: {digits} digits is outside 1..={MAX_VPA_DIGITS}")]
    DigitsOutOfRange {
        /// The requested number of digits.
        digits: usize,
    },
    /// The digits did not settle as the working precision grew (the value is zero, or
    /// cancellation swallowed every digit).
    #[error(
        "vpa: the digits of `{expression}` do not settle as the precision grows (is it exactly zero? `is_zero` decides that)"
    )]
    Unsettled {
        /// The expression, in input form.
        expression: String,
    },
    /// The result disagreed with the f64 evaluation (an engine bug, reported).
    #[error("vpa: `{expression}` gives {digits} but {float} in f64")]
    CheckFailed {
        /// The expression, in input form.
        expression: String,
        /// The digits found.
        digits: String,
        /// The f64 value, as Rust prints it.
        float: String,
    },
    /// The arbitrary-precision library failed (memory, exponent range).
    #[error("vpa: the arbitrary-precision evaluation failed: {message}")]
    Library {
        /// The library's error.
        message: String,
    },
}

/// A number to N significant digits: `±d.ddd… × 10^exponent`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct VpaValue {
    negative: bool,
    /// The N significant digits, the first non-zero (or the single digit `0` for zero).
    digits: Vec<u8>,
    /// The decimal exponent of the first digit.
    exponent: i64,
}

impl VpaValue {
    /// True if the value is negative.
    pub fn is_negative(&self) -> bool {
        self.negative
    }

    /// The significant digits as text, e.g. `31415926536` for π to 11 digits.
    pub fn digits(&self) -> String {
        self.digits
            .iter()
            .map(|digit| char::from(b'0' + digit))
            .collect()
    }

    /// The decimal exponent of the first digit (0 for π, −3 for 0.00123).
    pub fn exponent(&self) -> i64 {
        self.exponent
    }

    /// Scientific form with every digit, e.g. `3.1415926536e0`, `-1.2500e-3`.
    pub fn to_scientific(&self) -> String {
        let digits = self.digits();
        let (first, rest) = digits.split_at(1);
        let sign = if self.negative { "-" } else { "" };
        if rest.is_empty() {
            format!("{sign}{first}e{}", self.exponent)
        } else {
            format!("{sign}{first}.{rest}e{}", self.exponent)
        }
    }

    /// The nearest `f64`.
    pub fn to_f64(&self) -> f64 {
        self.to_scientific().parse().unwrap_or(f64::NAN)
    }

    /// `(mantissa, exponent)`: positional notation for exponents in −5..=20 (exponent
    /// `None`), otherwise a mantissa `d.ddd` and its power of ten. Trailing zeros after the
    /// decimal point are dropped, as MATLAB's `vpa` prints them.
    fn parts(&self) -> (String, Option<i64>) {
        let digits = self.digits();
        let sign = if self.negative { "-" } else { "" };
        let trim = |text: String| -> String {
            if text.contains('.') {
                text.trim_end_matches('0').trim_end_matches('.').to_string()
            } else {
                text
            }
        };
        if (-5..=20).contains(&self.exponent) {
            let text = if self.exponent < 0 {
                let zeros = "0".repeat((-self.exponent - 1) as usize);
                format!("0.{zeros}{digits}")
            } else {
                let point = self.exponent as usize + 1;
                if digits.len() <= point {
                    format!("{digits}{}", "0".repeat(point - digits.len()))
                } else {
                    format!("{}.{}", &digits[..point], &digits[point..])
                }
            };
            (format!("{sign}{}", trim(text)), None)
        } else {
            let (first, rest) = digits.split_at(1);
            let mantissa = if rest.is_empty() {
                first.to_string()
            } else {
                trim(format!("{first}.{rest}"))
            };
            (format!("{sign}{mantissa}"), Some(self.exponent))
        }
    }

    /// LaTeX, e.g. `3.1415926536` or `1.25 \cdot 10^{-30}`.
    pub fn to_latex(&self) -> String {
        match self.parts() {
            (mantissa, None) => mantissa,
            (mantissa, Some(exponent)) => format!("{mantissa} \\cdot 10^{{{exponent}}}"),
        }
    }

    /// Typst math, e.g. `1.25 dot 10^(-30)`.
    pub fn to_typst(&self) -> String {
        match self.parts() {
            (mantissa, None) => mantissa,
            (mantissa, Some(exponent)) => format!("{mantissa} dot 10^({exponent})"),
        }
    }

    /// Plain text, e.g. `3.1415926536` or `1.25e-30`.
    pub fn to_plain(&self) -> String {
        match self.parts() {
            (mantissa, None) => mantissa,
            (mantissa, Some(exponent)) => format!("{mantissa}e{exponent}"),
        }
    }
}

impl fmt::Display for VpaValue {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        formatter.write_str(&self.to_plain())
    }
}

/// The value of the constant expression `value` to `digits` significant digits (MATLAB's
/// `vpa(value, digits)`), rounded to nearest. A cancellation that leaves no digit at the
/// working precision (a true zero such as `atan(1/2) + atan(1/3) − π/4`) gives `0` or
/// [`VpaError::Unsettled`]; `is_zero` is the exact test.
///
/// ```
/// use symlab_cas::{exp, pi, rat, sqrt, vpa, Expr};
/// assert_eq!(vpa(pi(), 30).unwrap().to_plain(), "3.14159265358979323846264338328");
/// assert_eq!(vpa(sqrt(Expr::from(2)), 20).unwrap().to_plain(), "1.4142135623730950488");
/// assert_eq!(vpa(exp(Expr::one()), 10).unwrap().to_latex(), "2.718281828");
/// assert_eq!(vpa(rat(1, 8), 5).unwrap().to_plain(), "0.125");
/// assert_eq!(vpa(exp(Expr::from(-100)), 5).unwrap().to_latex(), "3.7201 \\cdot 10^{-44}");
/// ```
pub fn vpa(value: Expr, digits: usize) -> Result<VpaValue, VpaError> {
    if !(1..=MAX_VPA_DIGITS).contains(&digits) {
        return Err(VpaError::DigitsOutOfRange { digits });
    }
    let mut consts = Consts::new().map_err(|error| VpaError::Library {
        message: format!("{error:?}"),
    })?;
    // log2(10) < 3.3220 bits per decimal digit.
    let needed_bits = digits * 3322 / 1000 + 1;
    let mut previous: Option<VpaValue> = None;
    for guard in [64, 128, 256, 512, 1024] {
        let precision = needed_bits + guard;
        let evaluator = Evaluator { precision };
        let result = evaluator.evaluate(value, &mut consts)?;
        let rounded = round_to_digits(&result, digits, &mut consts)?;
        if let Some(earlier) = &previous
            && *earlier == rounded
        {
            check_against_f64(value, &rounded)?;
            return Ok(rounded);
        }
        previous = Some(rounded);
    }
    Err(VpaError::Unsettled {
        expression: value.to_input(),
    })
}

fn check_against_f64(value: Expr, rounded: &VpaValue) -> Result<(), VpaError> {
    let Ok(float) = value.eval_f64(&HashMap::new()) else {
        return Ok(());
    };
    if !float.is_normal() {
        return Ok(());
    }
    let mine = rounded.to_f64();
    let tolerance = 1e-12_f64.max(10f64.powi(1 - rounded.digits.len() as i32));
    if ((mine - float) / float).abs() <= tolerance {
        Ok(())
    } else {
        Err(VpaError::CheckFailed {
            expression: value.to_input(),
            digits: rounded.to_scientific(),
            float: float.to_string(),
        })
    }
}

/// Rounds a binary float to `digits` significant decimal digits (nearest, ties away from
/// zero on the decimal expansion, which is exact for the binary value).
fn round_to_digits(
    value: &BigFloat,
    digits: usize,
    consts: &mut Consts,
) -> Result<VpaValue, VpaError> {
    if value.is_zero() {
        return Ok(VpaValue {
            negative: false,
            digits: vec![0],
            exponent: 0,
        });
    }
    let (sign, mantissa, exponent) = value
        .convert_to_radix(Radix::Dec, RoundingMode::None, consts)
        .map_err(|error| VpaError::Library {
            message: format!("{error:?}"),
        })?;
    // value = 0.m₁m₂… × 10^exponent; skip leading zeros of the digit list.
    let first = mantissa.iter().position(|&digit| digit != 0).unwrap_or(0);
    let significant = &mantissa[first..];
    let mut decimal_exponent = i64::from(exponent) - 1 - first as i64;
    let mut kept: Vec<u8> = significant.iter().take(digits).copied().collect();
    while kept.len() < digits {
        kept.push(0);
    }
    if significant.get(digits).is_some_and(|&next| next >= 5) {
        let mut index = digits;
        loop {
            if index == 0 {
                kept.insert(0, 1);
                kept.truncate(digits);
                decimal_exponent += 1;
                break;
            }
            index -= 1;
            if kept[index] == 9 {
                kept[index] = 0;
            } else {
                kept[index] += 1;
                break;
            }
        }
    }
    Ok(VpaValue {
        negative: sign == astro_float::Sign::Neg,
        digits: kept,
        exponent: decimal_exponent,
    })
}

struct Evaluator {
    precision: usize,
}

impl Evaluator {
    fn not_real(&self, expression: Expr) -> VpaError {
        VpaError::NotReal {
            expression: expression.to_input(),
        }
    }

    fn checked(&self, result: BigFloat, expression: Expr) -> Result<BigFloat, VpaError> {
        if result.is_nan() || result.is_inf() {
            Err(self.not_real(expression))
        } else {
            Ok(result)
        }
    }

    fn integer(&self, text: &str, consts: &mut Consts) -> BigFloat {
        BigFloat::parse(text, Radix::Dec, self.precision, ROUNDING, consts)
    }

    fn number(&self, number: &Number, consts: &mut Consts) -> BigFloat {
        match number.as_exact() {
            Some(rational) => {
                let numerator = self.integer(&rational.numer().to_string(), consts);
                let denominator = self.integer(&rational.denom().to_string(), consts);
                numerator.div(&denominator, self.precision, ROUNDING)
            }
            None => BigFloat::from_f64(number.to_f64(), self.precision),
        }
    }

    fn evaluate(&self, value: Expr, consts: &mut Consts) -> Result<BigFloat, VpaError> {
        crate::stack::deep(|| self.evaluate_node(value, consts))
    }

    fn evaluate_node(&self, value: Expr, consts: &mut Consts) -> Result<BigFloat, VpaError> {
        let p = self.precision;
        let result = match value.view() {
            View::Number(number) => self.number(number, consts),
            View::Symbol(symbol) => match symbol.constant() {
                Some(Constant::Pi) => consts.pi(p, ROUNDING),
                None => {
                    return Err(VpaError::NotConstant {
                        name: symbol.name().to_string(),
                    });
                }
            },
            View::Applied { .. } => {
                return Err(VpaError::NotConstant {
                    name: value.to_input(),
                });
            }
            View::Add { constant, terms } => {
                let mut total = self.number(constant, consts);
                for term in terms {
                    let part = self.evaluate(term.rest, consts)?;
                    let coefficient = self.evaluate(term.coefficient, consts)?;
                    total = total.add(&part.mul(&coefficient, p, ROUNDING), p, ROUNDING);
                }
                total
            }
            View::Mul {
                coefficient,
                factors,
            } => {
                let mut product = self.number(coefficient, consts);
                for factor in factors {
                    let part = self.power(value, factor.rest, factor.coefficient, consts)?;
                    product = product.mul(&part, p, ROUNDING);
                }
                product
            }
            View::Pow { base, exponent } => self.power(value, base, exponent, consts)?,
            View::Function { kind, args } => self.function(value, kind, args, consts)?,
        };
        self.checked(result, value)
    }

    fn power(
        &self,
        whole: Expr,
        base: Expr,
        exponent: Expr,
        consts: &mut Consts,
    ) -> Result<BigFloat, VpaError> {
        let p = self.precision;
        let base_value = self.evaluate(base, consts)?;
        if let Some(n) = exponent.as_i64() {
            let magnitude = base_value.powi(n.unsigned_abs() as usize, p, ROUNDING);
            let result = if n < 0 {
                if base_value.is_zero() {
                    return Err(self.not_real(whole));
                }
                magnitude.reciprocal(p, ROUNDING)
            } else {
                magnitude
            };
            return self.checked(result, whole);
        }
        if exponent
            .as_rational()
            .is_some_and(|q| *q == symlab_poly::Rational::new(1, 2).unwrap_or_default())
        {
            if base_value.is_negative() {
                return Err(self.not_real(whole));
            }
            return self.checked(base_value.sqrt(p, ROUNDING), whole);
        }
        if base_value.is_negative() {
            return Err(self.not_real(whole));
        }
        if base_value.is_zero() {
            return Ok(BigFloat::from_word(0, p));
        }
        let exponent_value = self.evaluate(exponent, consts)?;
        self.checked(base_value.pow(&exponent_value, p, ROUNDING, consts), whole)
    }

    fn function(
        &self,
        whole: Expr,
        kind: FunctionKind,
        args: &[Expr],
        consts: &mut Consts,
    ) -> Result<BigFloat, VpaError> {
        let p = self.precision;
        let argument = self.evaluate(args[0], consts)?;
        let one = BigFloat::from_word(1, p);
        let zero = BigFloat::from_word(0, p);
        let result = match kind {
            FunctionKind::Sin => argument.sin(p, ROUNDING, consts),
            FunctionKind::Cos => argument.cos(p, ROUNDING, consts),
            FunctionKind::Tan => argument.tan(p, ROUNDING, consts),
            FunctionKind::Exp => argument.exp(p, ROUNDING, consts),
            FunctionKind::Log => {
                if !argument.is_positive() || argument.is_zero() {
                    return Err(self.not_real(whole));
                }
                argument.ln(p, ROUNDING, consts)
            }
            FunctionKind::Atan => argument.atan(p, ROUNDING, consts),
            FunctionKind::Sinh => argument.sinh(p, ROUNDING, consts),
            FunctionKind::Cosh => argument.cosh(p, ROUNDING, consts),
            FunctionKind::Abs => {
                if argument.is_negative() {
                    argument.neg()
                } else {
                    argument
                }
            }
            FunctionKind::Sign => {
                if argument.is_zero() {
                    zero
                } else if argument.is_negative() {
                    one.neg()
                } else {
                    one
                }
            }
            FunctionKind::Heaviside => {
                if argument.is_zero() {
                    one.div(&BigFloat::from_word(2, p), p, ROUNDING)
                } else if argument.is_negative() {
                    zero
                } else {
                    one
                }
            }
            FunctionKind::Dirac => {
                if argument.is_zero() {
                    return Err(self.not_real(whole));
                }
                zero
            }
            FunctionKind::Atan2 => {
                // atan2(y, x): atan(y/x) moved to the right quadrant by ±π.
                let y = argument;
                let x = self.evaluate(args[1], consts)?;
                if x.is_zero() {
                    if y.is_zero() {
                        return Err(self.not_real(whole));
                    }
                    let half_pi =
                        consts
                            .pi(p, ROUNDING)
                            .div(&BigFloat::from_word(2, p), p, ROUNDING);
                    if y.is_negative() {
                        half_pi.neg()
                    } else {
                        half_pi
                    }
                } else {
                    let base = y.div(&x, p, ROUNDING).atan(p, ROUNDING, consts);
                    if x.is_positive() {
                        base
                    } else if y.is_negative() {
                        base.sub(&consts.pi(p, ROUNDING), p, ROUNDING)
                    } else {
                        base.add(&consts.pi(p, ROUNDING), p, ROUNDING)
                    }
                }
            }
        };
        self.checked(result, whole)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assume::sym;
    use crate::constant::pi;
    use crate::ops::{atan, log, rat, sin, sqrt};

    #[test]
    fn digits_round_to_nearest() {
        assert_eq!(vpa(rat(2, 3), 5).unwrap().to_plain(), "0.66667");
        assert_eq!(vpa(rat(-2, 3), 3).unwrap().to_plain(), "-0.667");
        assert_eq!(vpa(Expr::from(99999), 3).unwrap().to_plain(), "100000");
        assert_eq!(vpa(Expr::from(0), 3).unwrap().to_plain(), "0");
        // A true zero (atan(1/2) + atan(1/3) = π/4) either cancels to an exact binary 0 at two
        // precisions in a row or does not settle; it never gets non-zero digits.
        let zero = atan(rat(1, 2)) + atan(rat(1, 3)) - pi() / 4;
        match vpa(zero, 5) {
            Ok(value) => assert_eq!(value.to_plain(), "0"),
            Err(error) => assert!(matches!(error, VpaError::Unsettled { .. }), "{error}"),
        }
    }

    #[test]
    fn declines_what_has_no_real_value() {
        assert!(matches!(
            vpa(sym("x"), 5),
            Err(VpaError::NotConstant { .. })
        ));
        assert!(matches!(
            vpa(log(Expr::from(-1)), 5),
            Err(VpaError::NotReal { .. })
        ));
        assert!(matches!(
            vpa(sqrt(Expr::from(-2)) + sin(Expr::one()), 5),
            Err(VpaError::NotReal { .. })
        ));
        assert!(matches!(
            vpa(pi(), 0),
            Err(VpaError::DigitsOutOfRange { .. })
        ));
    }
}
