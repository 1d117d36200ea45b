//! Division of polynomials: exact multivariate division, univariate
//! division with remainder in a chosen variable, and pseudo-division.
//!
//! Invariant: every function here either returns a quotient and remainder
//! that satisfy their defining identity exactly
//! (`a = q*b + r`, or `lc^k * a = q*b + r` for pseudo-division) or reports
//! that none exists; nothing is approximated.

use crate::error::PolyError;
use crate::poly::Poly;

impl Poly {
    /// `self / divisor` when the division is exact in Q[x_0, …], `None`
    /// otherwise (including for a zero divisor).
    ///
    /// Multivariate division by leading terms in lex order (Cox, Little,
    /// O'Shea, *Ideals, Varieties, and Algorithms*, §2.3): when `divisor`
    /// divides `self`, every intermediate remainder is again a multiple of
    /// `divisor`, so its leading term is divisible by the divisor's leading
    /// term; the first time it is not, the division is not exact. Degree
    /// bounds in every variable stop hopeless divisions early.
    ///
    /// ```
    /// use symlab_poly::Poly;
    /// let x = Poly::var(0, 2);
    /// let y = Poly::var(1, 2);
    /// let product = (&x + &y) * (&x - &y);
    /// assert_eq!(product.exact_div(&(&x - &y)), Some(&x + &y));
    /// assert_eq!(product.exact_div(&(&x + &x * &y)), None);
    /// ```
    pub fn exact_div(&self, divisor: &Poly) -> Option<Poly> {
        exact_division(self, divisor, false)
    }

    /// Exact division of integer polynomials by a primitive integer
    /// divisor: by Gauss's lemma the quotient, if any, has integer
    /// coefficients, so the first non-integer quotient coefficient proves
    /// that the division is not exact (much earlier than in Q).
    pub(crate) fn exact_div_integer(&self, divisor: &Poly) -> Option<Poly> {
        exact_division(self, divisor, true)
    }

    /// True when `divisor` divides `self` exactly (a zero divisor divides
    /// only zero).
    pub fn is_divisible_by(&self, divisor: &Poly) -> bool {
        if divisor.is_zero() {
            return self.is_zero();
        }
        self.exact_div(divisor).is_some()
    }

    /// Division with remainder in `variable`: `(quotient, remainder)` with
    /// `self = quotient * divisor + remainder` and
    /// `remainder.degree(variable) < divisor.degree(variable)`.
    ///
    /// Requires the divisor's leading coefficient in `variable` to be a
    /// number, so no fractions of polynomials arise (otherwise
    /// [`PolyError::LeadingCoefficientNotConstant`]; use
    /// [`Poly::pseudo_rem`]). A zero divisor is [`PolyError::DivisionByZero`].
    pub fn div_rem(&self, divisor: &Poly, variable: usize) -> Result<(Poly, Poly), PolyError> {
        if divisor.is_zero() {
            return Err(PolyError::DivisionByZero);
        }
        let divisor_degree = divisor.degree(variable);
        let divisor_leading = divisor
            .leading_coefficient_in(variable)
            .constant_value()
            .ok_or(PolyError::LeadingCoefficientNotConstant { variable })?;
        let divisor_leading_inverse = divisor_leading.recip().ok_or(PolyError::DivisionByZero)?;
        let n_vars = self.n_vars().max(divisor.n_vars());
        let mut quotient = Poly::zero(n_vars);
        let mut remainder = self.extend_vars(n_vars);
        while !remainder.is_zero() && remainder.degree(variable) >= divisor_degree {
            let shift = remainder.degree(variable) - divisor_degree;
            let term = remainder
                .leading_coefficient_in(variable)
                .shift_in(variable, shift)
                .scale(&divisor_leading_inverse);
            remainder = &remainder - &(&term * divisor);
            quotient = &quotient + &term;
        }
        Ok((quotient, remainder))
    }

    /// Pseudo-division in `variable` (Knuth, TAOCP vol. 2, 4.6.1, Algorithm
    /// R): with `l` the divisor's leading coefficient in `variable` and
    /// `k = max(deg self − deg divisor + 1, 0)`, returns `(q, r)` such that
    /// `l^k * self = q * divisor + r` and `deg r < deg divisor`, without
    /// dividing by polynomials. A zero divisor is an error.
    pub fn pseudo_div_rem(
        &self,
        divisor: &Poly,
        variable: usize,
    ) -> Result<(Poly, Poly), PolyError> {
        if divisor.is_zero() {
            return Err(PolyError::DivisionByZero);
        }
        let n_vars = self.n_vars().max(divisor.n_vars());
        let divisor_degree = divisor.degree(variable);
        let self_degree = self.degree(variable);
        if self.is_zero() || self_degree < divisor_degree {
            return Ok((Poly::zero(n_vars), self.extend_vars(n_vars)));
        }
        let divisor_leading = divisor.leading_coefficient_in(variable);
        let mut remaining_multiplications = self_degree - divisor_degree + 1;
        let mut quotient = Poly::zero(n_vars);
        let mut remainder = self.extend_vars(n_vars);
        while !remainder.is_zero() && remainder.degree(variable) >= divisor_degree {
            let shift = remainder.degree(variable) - divisor_degree;
            let term = remainder
                .leading_coefficient_in(variable)
                .shift_in(variable, shift);
            quotient = &(&quotient * &divisor_leading) + &term;
            remainder = &(&remainder * &divisor_leading) - &(&term * divisor);
            remaining_multiplications -= 1;
        }
        let scale = divisor_leading.pow(remaining_multiplications);
        Ok((&quotient * &scale, &remainder * &scale))
    }

    /// The pseudo-remainder `prem(self, divisor)` in `variable`; see
    /// [`Poly::pseudo_div_rem`].
    pub fn pseudo_rem(&self, divisor: &Poly, variable: usize) -> Result<Poly, PolyError> {
        Ok(self.pseudo_div_rem(divisor, variable)?.1)
    }
}

/// Division by leading terms; see [`Poly::exact_div`].
fn exact_division(dividend: &Poly, divisor: &Poly, integer_quotient: bool) -> Option<Poly> {
    let n_vars = dividend.n_vars().max(divisor.n_vars());
    let dividend = dividend.extend_vars(n_vars);
    let divisor = divisor.extend_vars(n_vars);
    if divisor.is_zero() {
        return None;
    }
    if dividend.is_zero() {
        return Some(Poly::zero(n_vars));
    }
    if let Some(value) = divisor.constant_value() {
        return Some(dividend.scale(&value.recip()?));
    }
    let mut quotient_degree_bounds = Vec::with_capacity(n_vars);
    for variable in 0..n_vars {
        let dividend_degree = dividend.degree(variable);
        let divisor_degree = divisor.degree(variable);
        if dividend_degree < divisor_degree {
            return None;
        }
        quotient_degree_bounds.push(dividend_degree - divisor_degree);
    }
    // The smallest terms multiply too (lex is a monomial order), so the
    // last term of the dividend must be divisible by the divisor's.
    let (dividend_last, dividend_last_coefficient) = dividend.terms().last()?;
    let (divisor_last, divisor_last_coefficient) = divisor.terms().last()?;
    if dividend_last.iter().zip(divisor_last).any(|(a, b)| a < b) {
        return None;
    }
    if integer_quotient
        && !dividend_last_coefficient
            .checked_div(divisor_last_coefficient)?
            .is_integer()
    {
        return None;
    }
    let divisor_leading = divisor.leading_exponents()?.to_vec();
    let divisor_leading_inverse = divisor.leading_coefficient().recip()?;
    let mut remainder = dividend;
    let mut quotient = Poly::zero(n_vars);
    let mut quotient_exponents = vec![0u32; n_vars];
    while let Some(remainder_leading) = remainder.leading_exponents() {
        for variable in 0..n_vars {
            let difference = remainder_leading[variable].checked_sub(divisor_leading[variable])?;
            if difference > quotient_degree_bounds[variable] {
                return None;
            }
            quotient_exponents[variable] = difference;
        }
        let quotient_coefficient = &remainder.leading_coefficient() * &divisor_leading_inverse;
        if integer_quotient && !quotient_coefficient.is_integer() {
            return None;
        }
        let subtrahend = divisor.multiply_by_term(&quotient_exponents, &quotient_coefficient);
        remainder = &remainder - &subtrahend;
        // Quotient terms come out in strictly decreasing order.
        quotient.push_term_unchecked(&quotient_exponents, quotient_coefficient);
    }
    Some(quotient)
}

#[cfg(test)]
mod tests {
    use crate::poly::tests::{constant, small_poly, text, xyz};
    use crate::{Poly, PolyError};
    use proptest::prelude::*;

    #[test]
    fn exact_division_cases() {
        let (x, y, z) = xyz();
        let one = constant(1);
        let factor = &(&x * &y) + &one;
        let other = &(&z.pow(2) - &x) + &constant(3);
        let product = &factor * &other;
        assert_eq!(product.exact_div(&factor), Some(other.clone()));
        assert_eq!(product.exact_div(&other), Some(factor.clone()));
        assert_eq!(product.exact_div(&(&factor + &one)), None);
        assert_eq!(product.exact_div(&Poly::zero(3)), None);
        assert_eq!(Poly::zero(3).exact_div(&x), Some(Poly::zero(3)));
        assert_eq!(text(&x.exact_div(&constant(2)).unwrap()), "1/2*x");
        assert_eq!(x.exact_div(&y), None);
        assert_eq!(constant(1).exact_div(&x), None);
        assert!(product.is_divisible_by(&factor));
        assert!(Poly::zero(3).is_divisible_by(&Poly::zero(3)));
        assert!(!x.is_divisible_by(&Poly::zero(3)));
    }

    #[test]
    fn integer_division_rejects_fractional_quotients() {
        let (x, y, _) = xyz();
        let divisor = &(&x * &constant(2)) + &y;
        let product = &divisor * &(&x - &constant(3));
        assert_eq!(product.exact_div_integer(&divisor), Some(&x - &constant(3)));
        // Divisible over Q only: 2x + y divides x + y/2, with quotient 1/2.
        let half_multiple = &x + &y.scale(&crate::Rational::new(1, 2).unwrap());
        assert!(half_multiple.exact_div(&divisor).is_some());
        let scaled = &half_multiple * &constant(2);
        assert_eq!(scaled.exact_div_integer(&divisor), Some(constant(1)));
        assert_eq!(
            (&x + &constant(1)).exact_div_integer(&(&x * &constant(2) + &constant(2))),
            None
        );
    }

    #[test]
    fn division_with_remainder() {
        let (x, y, _) = xyz();
        let dividend = &(&x.pow(3) * &y) + &constant(1);
        let divisor = (&x * &constant(2)) - &constant(1);
        let (quotient, remainder) = dividend.div_rem(&divisor, 0).unwrap();
        assert_eq!(&(&quotient * &divisor) + &remainder, dividend);
        assert_eq!(text(&remainder), "1/8*y + 1");
        assert_eq!(
            dividend.div_rem(&(&x * &y), 0),
            Err(PolyError::LeadingCoefficientNotConstant { variable: 0 })
        );
        assert_eq!(
            dividend.div_rem(&Poly::zero(3), 0),
            Err(PolyError::DivisionByZero)
        );
        let (quotient, remainder) = x.div_rem(&constant(2), 5).unwrap();
        assert_eq!(
            (text(&quotient), text(&remainder)),
            ("1/2*x".into(), "0".into())
        );
    }

    #[test]
    fn pseudo_division() {
        let (x, y, _) = xyz();
        let dividend = &x.pow(2) + &y;
        let divisor = &(&x * &y) + &constant(1);
        let (quotient, remainder) = dividend.pseudo_div_rem(&divisor, 0).unwrap();
        assert_eq!(&(&quotient * &divisor) + &remainder, &dividend * &y.pow(2));
        assert_eq!(text(&remainder), "y^3 + 1");
        assert_eq!(
            dividend.pseudo_rem(&Poly::zero(3), 0),
            Err(PolyError::DivisionByZero)
        );
        assert_eq!(y.pseudo_rem(&x, 0), Ok(y.clone()));
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 96, rng_seed: proptest::test_runner::RngSeed::Fixed(20_261_212), ..ProptestConfig::default() })]

        #[test]
        fn product_divides_exactly(a in small_poly(4, 3), b in small_poly(4, 3)) {
            let product = &a * &b;
            if !b.is_zero() {
                prop_assert_eq!(product.exact_div(&b), Some(a.clone()));
            }
        }

        #[test]
        fn non_multiples_are_rejected(a in small_poly(4, 3), b in small_poly(4, 2)) {
            let shifted = &(&a * &b) + &crate::poly::tests::constant(1);
            if !b.is_constant() {
                prop_assert_eq!(shifted.exact_div(&b), None);
            }
        }

        #[test]
        fn pseudo_division_identity(a in small_poly(5, 3), b in small_poly(4, 3), variable in 0usize..3) {
            if !b.is_zero() {
                let (quotient, remainder) = a.pseudo_div_rem(&b, variable).unwrap();
                let degree_difference = a.degree(variable) as i64 - b.degree(variable) as i64 + 1;
                let scale = b.leading_coefficient_in(variable).pow(degree_difference.max(0) as u32);
                if !a.is_zero() {
                    prop_assert_eq!(&(&quotient * &b) + &remainder, &a * &scale);
                }
                prop_assert!(remainder.is_zero() || remainder.degree(variable) < b.degree(variable) || b.degree(variable) == 0 && remainder.is_zero());
            }
        }
    }
}
