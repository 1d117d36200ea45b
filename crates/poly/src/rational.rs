//! Exact rational numbers with a machine-word fast path.
//!
//! Architecture invariant: a [`Rational`] is always canonical — the
//! denominator is positive, numerator and denominator are coprime, zero is
//! `0/1`, and the small (`i64`/`i64`) representation is used whenever both
//! parts fit in an `i64`. Because of this, the derived `PartialEq`, `Eq` and
//! `Hash` are structural and agree with numeric equality.
//!
//! Arithmetic on two small values is done in `i128`, where the products of
//! two `i64` values cannot overflow, and the result drops back to the small
//! form when it fits; otherwise it is carried as a pair of [`BigInt`]s.
//! Nothing here panics or wraps on overflow.

use std::cmp::Ordering;
use std::fmt;
use std::iter::{Product, Sum};
use std::ops::{Add, AddAssign, Mul, MulAssign, Neg, Sub, SubAssign};
use std::str::FromStr;

use num_bigint::{BigInt, Sign};
use num_integer::Integer;
use num_traits::{One, Signed, ToPrimitive, Zero};

/// An exact rational number of arbitrary size, always in lowest terms.
///
/// ```
/// use symlab_poly::Rational;
/// let three_quarters = Rational::new(6, -8).unwrap();
/// assert_eq!(three_quarters.to_string(), "-3/4");
/// assert_eq!(&three_quarters + &Rational::from(1), Rational::new(1, 4).unwrap());
/// ```
#[derive(Clone, PartialEq, Eq, Hash)]
pub struct Rational(Representation);

/// The two storage forms. `Small` is used exactly when both parts fit.
#[derive(Clone, PartialEq, Eq, Hash)]
enum Representation {
    /// `numer / denom` with `denom > 0` and `gcd(numer, denom) == 1`.
    Small { numer: i64, denom: i64 },
    /// The same invariant with at least one part outside the `i64` range.
    Big { numer: BigInt, denom: BigInt },
}

/// Why [`Rational::from_str`] rejected its input.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ParseRationalError {
    /// The text is not an integer, a fraction `p/q` or a decimal `d.ddd`.
    #[error("`{text}` is not a rational number (expected forms: 12, -3/4, 0.25)")]
    Malformed {
        /// The rejected text.
        text: String,
    },
    /// The text is a fraction with denominator zero.
    #[error("`{text}` has a zero denominator")]
    ZeroDenominator {
        /// The rejected text.
        text: String,
    },
}

/// Greatest common divisor of two unsigned 128-bit integers (Euclid).
fn gcd_u128(mut a: u128, mut b: u128) -> u128 {
    while b != 0 {
        let remainder = a % b;
        a = b;
        b = remainder;
    }
    a
}

impl Rational {
    /// The number 0.
    pub fn zero() -> Rational {
        Rational(Representation::Small { numer: 0, denom: 1 })
    }

    /// The number 1.
    pub fn one() -> Rational {
        Rational(Representation::Small { numer: 1, denom: 1 })
    }

    /// The integer `value`.
    pub fn from_i64(value: i64) -> Rational {
        Rational(Representation::Small {
            numer: value,
            denom: 1,
        })
    }

    /// `numer / denom` in lowest terms, or `None` when `denom == 0`.
    pub fn new(numer: i64, denom: i64) -> Option<Rational> {
        Self::from_i128_pair(numer as i128, denom as i128)
    }

    /// The integer `value`.
    pub fn from_bigint(value: BigInt) -> Rational {
        Self::from_canonical_bigints(value, BigInt::one())
    }

    /// `numer / denom` in lowest terms, or `None` when `denom` is zero.
    pub fn from_bigints(numer: BigInt, denom: BigInt) -> Option<Rational> {
        if denom.is_zero() {
            return None;
        }
        if denom.is_one() {
            // Integers need no reduction; skipping the gcd matters because
            // a binary gcd with 1 still walks every bit of the numerator.
            return Some(Self::from_canonical_bigints(numer, denom));
        }
        let divisor = numer.gcd(&denom);
        let (mut numer, mut denom) = (numer / &divisor, denom / &divisor);
        if denom.is_negative() {
            numer = -numer;
            denom = -denom;
        }
        Some(Self::from_canonical_bigints(numer, denom))
    }

    /// The exact value of a finite `f64` (every finite float is a dyadic
    /// rational), or `None` for NaN and infinities.
    pub fn from_f64_exact(value: f64) -> Option<Rational> {
        if !value.is_finite() {
            return None;
        }
        if value == 0.0 {
            return Some(Rational::zero());
        }
        // IEEE 754 binary64: value = (-1)^s * mantissa * 2^exponent.
        let bits = value.to_bits();
        let negative = bits >> 63 == 1;
        let biased_exponent = ((bits >> 52) & 0x7ff) as i64;
        let fraction = bits & ((1u64 << 52) - 1);
        let (mantissa, exponent) = if biased_exponent == 0 {
            (fraction, -1074)
        } else {
            (fraction | (1u64 << 52), biased_exponent - 1075)
        };
        let mut numer = BigInt::from(mantissa);
        if negative {
            numer = -numer;
        }
        let two = Rational::from_i64(2);
        let scale = two.pow(exponent)?;
        Some(Rational::from_bigint(numer) * scale)
    }

    /// Parses an integer (`"12"`, `"-7"`, arbitrarily long), a fraction
    /// (`"-3/4"`, `"6/8"` is reduced) or a decimal (`"0.25"`, read exactly as
    /// `1/4`). Surrounding whitespace is ignored. Returns `None` otherwise,
    /// including for a zero denominator.
    pub fn parse(text: &str) -> Option<Rational> {
        text.parse().ok()
    }

    /// Builds from a pair already known to be canonical (coprime, positive
    /// denominator), choosing the small form when it fits.
    fn from_canonical_bigints(numer: BigInt, denom: BigInt) -> Rational {
        match (numer.to_i64(), denom.to_i64()) {
            (Some(numer), Some(denom)) => Rational(Representation::Small { numer, denom }),
            _ => Rational(Representation::Big { numer, denom }),
        }
    }

    /// `numer / denom` from 128-bit parts; `None` when `denom == 0`.
    fn from_i128_pair(numer: i128, denom: i128) -> Option<Rational> {
        if denom == 0 {
            return None;
        }
        let divisor = gcd_u128(numer.unsigned_abs(), denom.unsigned_abs());
        // Work with magnitudes so that i128::MIN never needs negating.
        let numer_magnitude = numer.unsigned_abs() / divisor;
        let denom_magnitude = denom.unsigned_abs() / divisor;
        let negative = (numer < 0) != (denom < 0) && numer_magnitude != 0;
        if let Ok(denom_small) = i64::try_from(denom_magnitude) {
            let numer_small = if negative {
                if numer_magnitude <= i64::MAX as u128 + 1 {
                    Some((numer_magnitude as i128).wrapping_neg() as i64)
                } else {
                    None
                }
            } else {
                i64::try_from(numer_magnitude).ok()
            };
            if let Some(numer_small) = numer_small {
                return Some(Rational(Representation::Small {
                    numer: numer_small,
                    denom: denom_small,
                }));
            }
        }
        let mut numer_big = BigInt::from(numer_magnitude);
        if negative {
            numer_big = -numer_big;
        }
        Some(Rational(Representation::Big {
            numer: numer_big,
            denom: BigInt::from(denom_magnitude),
        }))
    }

    /// The numerator (carries the sign).
    pub fn numer(&self) -> BigInt {
        match &self.0 {
            Representation::Small { numer, .. } => BigInt::from(*numer),
            Representation::Big { numer, .. } => numer.clone(),
        }
    }

    /// The denominator (always positive).
    pub fn denom(&self) -> BigInt {
        match &self.0 {
            Representation::Small { denom, .. } => BigInt::from(*denom),
            Representation::Big { denom, .. } => denom.clone(),
        }
    }

    /// Numerator and denominator as `BigInt`s.
    pub fn to_bigint_pair(&self) -> (BigInt, BigInt) {
        (self.numer(), self.denom())
    }

    /// True for 0.
    pub fn is_zero(&self) -> bool {
        matches!(self.0, Representation::Small { numer: 0, .. })
    }

    /// True for 1.
    pub fn is_one(&self) -> bool {
        matches!(self.0, Representation::Small { numer: 1, denom: 1 })
    }

    /// True when the denominator is 1.
    pub fn is_integer(&self) -> bool {
        match &self.0 {
            Representation::Small { denom, .. } => *denom == 1,
            Representation::Big { denom, .. } => denom.is_one(),
        }
    }

    /// True for values below zero.
    pub fn is_negative(&self) -> bool {
        self.signum() < 0
    }

    /// True for values above zero.
    pub fn is_positive(&self) -> bool {
        self.signum() > 0
    }

    /// -1, 0 or 1 according to the sign.
    pub fn signum(&self) -> i32 {
        match &self.0 {
            Representation::Small { numer, .. } => numer.signum() as i32,
            Representation::Big { numer, .. } => match numer.sign() {
                Sign::Minus => -1,
                Sign::NoSign => 0,
                Sign::Plus => 1,
            },
        }
    }

    /// The absolute value.
    pub fn abs(&self) -> Rational {
        if self.is_negative() {
            -self
        } else {
            self.clone()
        }
    }

    /// `1 / self`, or `None` for zero.
    pub fn recip(&self) -> Option<Rational> {
        match &self.0 {
            Representation::Small { numer, denom } => {
                Self::from_i128_pair(*denom as i128, *numer as i128)
            }
            Representation::Big { numer, denom } => {
                Self::from_bigints(denom.clone(), numer.clone())
            }
        }
    }

    /// `self / divisor`, or `None` when `divisor` is zero.
    pub fn checked_div(&self, divisor: &Rational) -> Option<Rational> {
        Some(self * &divisor.recip()?)
    }

    /// `self ^ exponent`; `None` for zero to a negative power. `0^0 = 1`.
    ///
    /// The cost grows with the size of the result: `2^(10^9)` is valid but
    /// needs about 125 MB.
    pub fn pow(&self, exponent: i64) -> Option<Rational> {
        let base = if exponent < 0 {
            self.recip()?
        } else {
            self.clone()
        };
        let mut remaining = exponent.unsigned_abs();
        // Square-and-multiply (Knuth, TAOCP vol. 2, 4.6.3).
        let mut result = Rational::one();
        let mut square = base;
        while remaining > 0 {
            if remaining & 1 == 1 {
                result = &result * &square;
            }
            remaining >>= 1;
            if remaining > 0 {
                square = &square * &square;
            }
        }
        Some(result)
    }

    /// The nearest `f64` (correctly scaled even when numerator and
    /// denominator are individually out of the `f64` range; the last bit
    /// may differ from correct rounding).
    pub fn to_f64(&self) -> f64 {
        match &self.0 {
            Representation::Small { numer, denom } => {
                if numer.unsigned_abs() < (1 << 53) && *denom < (1 << 53) {
                    *numer as f64 / *denom as f64
                } else {
                    Self::big_to_f64(&BigInt::from(*numer), &BigInt::from(*denom))
                }
            }
            Representation::Big { numer, denom } => Self::big_to_f64(numer, denom),
        }
    }

    /// Divides with 64 significant bits of quotient, then scales by a power
    /// of two, so huge parts do not overflow to `inf / inf`.
    fn big_to_f64(numer: &BigInt, denom: &BigInt) -> f64 {
        if numer.is_zero() {
            return 0.0;
        }
        let shift = denom.bits() as i64 - numer.bits() as i64 + 64;
        let quotient = if shift >= 0 {
            (numer << shift as usize) / denom
        } else {
            numer / (denom << (-shift) as usize)
        };
        let mantissa = quotient.to_f64().unwrap_or(f64::NAN);
        scale_by_power_of_two(mantissa, -shift)
    }

    /// The value as an `i64` when it is an integer in range.
    pub fn to_i64(&self) -> Option<i64> {
        match &self.0 {
            Representation::Small { numer, denom: 1 } => Some(*numer),
            _ => None,
        }
    }

    /// The value as a `BigInt` when it is an integer.
    pub fn to_bigint(&self) -> Option<BigInt> {
        if self.is_integer() {
            Some(self.numer())
        } else {
            None
        }
    }

    /// The largest integer not above `self`.
    pub fn floor(&self) -> Rational {
        match &self.0 {
            Representation::Small { numer, denom } => Rational::from_i64(numer.div_euclid(*denom)),
            Representation::Big { numer, denom } => Rational::from_bigint(numer.div_floor(denom)),
        }
    }

    /// The smallest integer not below `self`.
    pub fn ceil(&self) -> Rational {
        -(-self).floor()
    }

    /// The greatest common divisor of two rationals: the largest positive
    /// `g` such that `a / g` and `b / g` are both integers, that is
    /// `gcd(numerators) / lcm(denominators)`. `gcd(0, 0) = 0`.
    pub fn gcd(&self, other: &Rational) -> Rational {
        if self.is_zero() {
            return other.abs();
        }
        if other.is_zero() {
            return self.abs();
        }
        // Machine words: contents and gcds take the gcd of every coefficient,
        // and the path through `BigInt` took a sixth of a multivariate gcd.
        if let (
            Representation::Small {
                numer: left_numer,
                denom: left_denom,
            },
            Representation::Small {
                numer: right_numer,
                denom: right_denom,
            },
        ) = (&self.0, &other.0)
        {
            let numer = gcd_u128(
                u128::from(left_numer.unsigned_abs()),
                u128::from(right_numer.unsigned_abs()),
            );
            let (left_denom, right_denom) = (
                u128::from(left_denom.unsigned_abs()),
                u128::from(right_denom.unsigned_abs()),
            );
            // Below 2^126: both denominators are below 2^63.
            let denom = left_denom / gcd_u128(left_denom, right_denom) * right_denom;
            if let (Ok(numer), Ok(denom)) = (i128::try_from(numer), i128::try_from(denom)) {
                return Self::from_i128_pair(numer, denom).unwrap_or_else(Rational::zero);
            }
        }
        let numer = self.numer().gcd(&other.numer());
        let denom = self.denom().lcm(&other.denom());
        Self::from_bigints(numer, denom).unwrap_or_else(Rational::zero)
    }

    /// The least common multiple of the two denominators, as an integer.
    pub fn lcm_of_denominators(&self, other: &Rational) -> BigInt {
        self.denom().lcm(&other.denom())
    }

    /// `(numerator, denominator)` when both fit an `i64` (the machine-word
    /// representation), for algorithms with a machine-integer fast path.
    pub(crate) fn small_parts(&self) -> Option<(i64, i64)> {
        match &self.0 {
            Representation::Small { numer, denom } => Some((*numer, *denom)),
            Representation::Big { .. } => None,
        }
    }

    /// True when `self` fits the machine-word representation (for tests and
    /// performance diagnostics).
    pub fn is_small(&self) -> bool {
        matches!(self.0, Representation::Small { .. })
    }
}

/// `mantissa * 2^exponent` without intermediate overflow of the scale.
fn scale_by_power_of_two(mut mantissa: f64, mut exponent: i64) -> f64 {
    while exponent > 1000 {
        mantissa *= 2f64.powi(1000);
        exponent -= 1000;
        if mantissa.is_infinite() {
            return mantissa;
        }
    }
    while exponent < -1000 {
        mantissa *= 2f64.powi(-1000);
        exponent += 1000;
        if mantissa == 0.0 {
            return mantissa;
        }
    }
    mantissa * 2f64.powi(exponent as i32)
}

impl Default for Rational {
    fn default() -> Self {
        Rational::zero()
    }
}

impl From<i64> for Rational {
    fn from(value: i64) -> Self {
        Rational::from_i64(value)
    }
}

impl From<i32> for Rational {
    fn from(value: i32) -> Self {
        Rational::from_i64(value as i64)
    }
}

impl From<u32> for Rational {
    fn from(value: u32) -> Self {
        Rational::from_i64(value as i64)
    }
}

impl From<u64> for Rational {
    fn from(value: u64) -> Self {
        Rational::from_bigint(BigInt::from(value))
    }
}

impl From<BigInt> for Rational {
    fn from(value: BigInt) -> Self {
        Rational::from_bigint(value)
    }
}

impl FromStr for Rational {
    type Err = ParseRationalError;

    fn from_str(text: &str) -> Result<Self, Self::Err> {
        let malformed = || ParseRationalError::Malformed {
            text: text.to_string(),
        };
        let trimmed = text.trim();
        let parse_integer = |part: &str| -> Option<BigInt> {
            let digits = part.strip_prefix(['+', '-']).unwrap_or(part);
            if digits.is_empty() || !digits.bytes().all(|byte| byte.is_ascii_digit()) {
                return None;
            }
            part.parse::<BigInt>().ok()
        };
        if let Some((numer_text, denom_text)) = trimmed.split_once('/') {
            let numer = parse_integer(numer_text.trim()).ok_or_else(malformed)?;
            let denom = parse_integer(denom_text.trim()).ok_or_else(malformed)?;
            return Rational::from_bigints(numer, denom).ok_or_else(|| {
                ParseRationalError::ZeroDenominator {
                    text: text.to_string(),
                }
            });
        }
        if let Some((whole_text, fraction_text)) = trimmed.split_once('.') {
            if fraction_text.is_empty() || !fraction_text.bytes().all(|byte| byte.is_ascii_digit())
            {
                return Err(malformed());
            }
            let negative = whole_text.starts_with('-');
            let whole_digits = whole_text.strip_prefix(['+', '-']).unwrap_or(whole_text);
            let whole = if whole_digits.is_empty() {
                BigInt::zero()
            } else {
                parse_integer(whole_digits).ok_or_else(malformed)?
            };
            let fraction: BigInt = fraction_text.parse().map_err(|_| malformed())?;
            let scale = num_traits::pow(BigInt::from(10), fraction_text.len());
            let mut numer = whole * &scale + fraction;
            if negative {
                numer = -numer;
            }
            return Rational::from_bigints(numer, scale).ok_or_else(malformed);
        }
        parse_integer(trimmed)
            .map(Rational::from_bigint)
            .ok_or_else(malformed)
    }
}

impl fmt::Display for Rational {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.0 {
            Representation::Small { numer, denom: 1 } => write!(formatter, "{numer}"),
            Representation::Small { numer, denom } => write!(formatter, "{numer}/{denom}"),
            Representation::Big { numer, denom } if denom.is_one() => {
                write!(formatter, "{numer}")
            }
            Representation::Big { numer, denom } => write!(formatter, "{numer}/{denom}"),
        }
    }
}

impl fmt::Debug for Rational {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(formatter, "Rational({self})")
    }
}

impl Ord for Rational {
    fn cmp(&self, other: &Self) -> Ordering {
        match (&self.0, &other.0) {
            (
                Representation::Small { numer: a, denom: b },
                Representation::Small { numer: c, denom: d },
            ) => (*a as i128 * *d as i128).cmp(&(*c as i128 * *b as i128)),
            _ => {
                let signs = self.signum().cmp(&other.signum());
                if signs != Ordering::Equal {
                    return signs;
                }
                (self.numer() * other.denom()).cmp(&(other.numer() * self.denom()))
            }
        }
    }
}

impl PartialOrd for Rational {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

fn add_rationals(left: &Rational, right: &Rational) -> Rational {
    match (&left.0, &right.0) {
        (Representation::Small { numer: 0, .. }, _) => right.clone(),
        (_, Representation::Small { numer: 0, .. }) => left.clone(),
        (
            Representation::Small { numer: a, denom: b },
            Representation::Small { numer: c, denom: d },
        ) => {
            // |a*d| and |c*b| are below 2^126, so the sum fits in i128.
            let numer = *a as i128 * *d as i128 + *c as i128 * *b as i128;
            let denom = *b as i128 * *d as i128;
            Rational::from_i128_pair(numer, denom).unwrap_or_else(Rational::zero)
        }
        _ => {
            let (a, b) = left.to_bigint_pair();
            let (c, d) = right.to_bigint_pair();
            if b.is_one() && d.is_one() {
                return Rational::from_canonical_bigints(a + c, b);
            }
            if b == d {
                return Rational::from_bigints(a + c, b).unwrap_or_else(Rational::zero);
            }
            Rational::from_bigints(a * &d + c * &b, b * d).unwrap_or_else(Rational::zero)
        }
    }
}

/// `gcd(value, other)`, answering 1 at once when either is ±1 (common cases:
/// integers have denominator 1, unit fractions numerator 1). The binary gcd
/// would still walk every bit of the other number, which for a power such as
/// 3^2882404 takes minutes.
fn gcd_skipping_units(value: &BigInt, other: &BigInt) -> BigInt {
    if value.magnitude().is_one() || other.magnitude().is_one() {
        BigInt::one()
    } else {
        value.gcd(other)
    }
}

fn multiply_rationals(left: &Rational, right: &Rational) -> Rational {
    match (&left.0, &right.0) {
        (
            Representation::Small { numer: a, denom: b },
            Representation::Small { numer: c, denom: d },
        ) => Rational::from_i128_pair(*a as i128 * *c as i128, *b as i128 * *d as i128)
            .unwrap_or_else(Rational::zero),
        _ => {
            let (a, b) = left.to_bigint_pair();
            let (c, d) = right.to_bigint_pair();
            if b.is_one() && d.is_one() {
                return Rational::from_canonical_bigints(a * c, b);
            }
            // Cross-cancel first (Knuth, TAOCP vol. 2, 4.5.1): the gcds are
            // of smaller numbers and the product is already reduced.
            let left_cancel = gcd_skipping_units(&a, &d);
            let right_cancel = gcd_skipping_units(&c, &b);
            let numer = (a / &left_cancel) * (c / &right_cancel);
            let denom = (b / &right_cancel) * (d / &left_cancel);
            if numer.is_zero() {
                return Rational::zero();
            }
            Rational::from_canonical_bigints(numer, denom)
        }
    }
}

fn negate_rational(value: &Rational) -> Rational {
    match &value.0 {
        Representation::Small { numer, denom } => match numer.checked_neg() {
            Some(negated) => Rational(Representation::Small {
                numer: negated,
                denom: *denom,
            }),
            None => Rational::from_canonical_bigints(-BigInt::from(*numer), BigInt::from(*denom)),
        },
        Representation::Big { numer, denom } => {
            Rational::from_canonical_bigints(-numer.clone(), denom.clone())
        }
    }
}

/// Implements a binary operator for all four owned/borrowed combinations in
/// terms of one function on references.
macro_rules! forward_binary_operator {
    ($trait_name:ident, $method:ident, $function:ident) => {
        impl $trait_name<&Rational> for &Rational {
            type Output = Rational;
            fn $method(self, right: &Rational) -> Rational {
                $function(self, right)
            }
        }
        impl $trait_name<Rational> for Rational {
            type Output = Rational;
            fn $method(self, right: Rational) -> Rational {
                $function(&self, &right)
            }
        }
        impl $trait_name<&Rational> for Rational {
            type Output = Rational;
            fn $method(self, right: &Rational) -> Rational {
                $function(&self, right)
            }
        }
        impl $trait_name<Rational> for &Rational {
            type Output = Rational;
            fn $method(self, right: Rational) -> Rational {
                $function(self, &right)
            }
        }
    };
}

fn subtract_rationals(left: &Rational, right: &Rational) -> Rational {
    add_rationals(left, &negate_rational(right))
}

forward_binary_operator!(Add, add, add_rationals);
forward_binary_operator!(Sub, sub, subtract_rationals);
forward_binary_operator!(Mul, mul, multiply_rationals);

impl Neg for Rational {
    type Output = Rational;
    fn neg(self) -> Rational {
        negate_rational(&self)
    }
}

impl Neg for &Rational {
    type Output = Rational;
    fn neg(self) -> Rational {
        negate_rational(self)
    }
}

impl AddAssign<&Rational> for Rational {
    fn add_assign(&mut self, right: &Rational) {
        *self = add_rationals(self, right);
    }
}

impl AddAssign<Rational> for Rational {
    fn add_assign(&mut self, right: Rational) {
        *self = add_rationals(self, &right);
    }
}

impl SubAssign<&Rational> for Rational {
    fn sub_assign(&mut self, right: &Rational) {
        *self = subtract_rationals(self, right);
    }
}

impl SubAssign<Rational> for Rational {
    fn sub_assign(&mut self, right: Rational) {
        *self = subtract_rationals(self, &right);
    }
}

impl MulAssign<&Rational> for Rational {
    fn mul_assign(&mut self, right: &Rational) {
        *self = multiply_rationals(self, right);
    }
}

impl MulAssign<Rational> for Rational {
    fn mul_assign(&mut self, right: Rational) {
        *self = multiply_rationals(self, &right);
    }
}

impl Sum for Rational {
    fn sum<I: Iterator<Item = Rational>>(iter: I) -> Rational {
        iter.fold(Rational::zero(), |total, item| total + item)
    }
}

impl<'a> Sum<&'a Rational> for Rational {
    fn sum<I: Iterator<Item = &'a Rational>>(iter: I) -> Rational {
        iter.fold(Rational::zero(), |total, item| total + item)
    }
}

impl Product for Rational {
    fn product<I: Iterator<Item = Rational>>(iter: I) -> Rational {
        iter.fold(Rational::one(), |total, item| total * item)
    }
}

impl<'a> Product<&'a Rational> for Rational {
    fn product<I: Iterator<Item = &'a Rational>>(iter: I) -> Rational {
        iter.fold(Rational::one(), |total, item| total * item)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn rational(text: &str) -> Rational {
        Rational::parse(text).unwrap_or_else(|| panic!("test input `{text}` must parse"))
    }

    #[test]
    fn construction_is_canonical() {
        assert_eq!(Rational::new(6, -8), Rational::new(-3, 4));
        assert_eq!(Rational::new(0, -5), Some(Rational::zero()));
        assert_eq!(Rational::new(1, 0), None);
        assert_eq!(
            Rational::from_bigints(BigInt::from(10), BigInt::from(-4)),
            Rational::new(-5, 2)
        );
        assert_eq!(
            Rational::from_bigints(BigInt::from(1), BigInt::zero()),
            None
        );
        // A BigInt pair that fits after reduction uses the small form.
        let big = BigInt::from(i64::MAX) * BigInt::from(4);
        let reduced = Rational::from_bigints(big.clone(), big * BigInt::from(2)).unwrap();
        assert!(reduced.is_small());
        assert_eq!(reduced, Rational::new(1, 2).unwrap());
    }

    #[test]
    fn parse_and_display_round_trip() {
        for (input, expected) in [
            ("12", "12"),
            ("-3/4", "-3/4"),
            ("6/8", "3/4"),
            (" +5 ", "5"),
            ("3/-6", "-1/2"),
            ("0.25", "1/4"),
            ("-1.5", "-3/2"),
            ("-0.5", "-1/2"),
            (".5", "1/2"),
            (
                "123456789012345678901234567890",
                "123456789012345678901234567890",
            ),
            (
                "-123456789012345678901234567890/2",
                "-61728394506172839450617283945",
            ),
        ] {
            assert_eq!(rational(input).to_string(), expected, "input {input}");
        }
        for bad in [
            "", "x", "1/0", "1/", "/2", "1.", "1.2.3", "--1", "1e5", "1/2/3",
        ] {
            assert_eq!(Rational::parse(bad), None, "input {bad:?}");
        }
        assert!(matches!(
            "1/0".parse::<Rational>(),
            Err(ParseRationalError::ZeroDenominator { .. })
        ));
    }

    #[test]
    fn predicates_and_accessors() {
        let value = rational("-3/4");
        assert!(value.is_negative() && !value.is_positive() && !value.is_integer());
        assert_eq!(value.signum(), -1);
        assert_eq!(value.abs(), rational("3/4"));
        assert_eq!(value.numer(), BigInt::from(-3));
        assert_eq!(value.denom(), BigInt::from(4));
        assert_eq!(value.recip(), Some(rational("-4/3")));
        assert_eq!(Rational::zero().recip(), None);
        assert!(Rational::zero().is_zero() && Rational::one().is_one());
        assert_eq!(Rational::zero().signum(), 0);
        assert_eq!(rational("7").to_i64(), Some(7));
        assert_eq!(rational("7/2").to_i64(), None);
        assert_eq!(rational("7/2").floor(), rational("3"));
        assert_eq!(rational("-7/2").floor(), rational("-4"));
        assert_eq!(rational("-7/2").ceil(), rational("-3"));
        assert_eq!(rational("-4").floor(), rational("-4"));
        assert_eq!(
            rational("1/3").checked_div(&rational("2/3")),
            Some(rational("1/2"))
        );
        assert_eq!(rational("1/3").checked_div(&Rational::zero()), None);
        assert_eq!(rational("4/9").gcd(&rational("2/3")), rational("2/9"));
        assert_eq!(rational("-6").gcd(&Rational::zero()), rational("6"));
        assert_eq!(rational("-6/5").gcd(&rational("4/15")), rational("2/15"));
        assert_eq!(
            Rational::from(i64::MIN).gcd(&Rational::from(i64::MIN)),
            rational("9223372036854775808")
        );
        assert_eq!(Rational::from(3u32), Rational::from(3i32));
    }

    #[test]
    fn powers() {
        assert_eq!(rational("2/3").pow(3), Some(rational("8/27")));
        assert_eq!(rational("2/3").pow(-2), Some(rational("9/4")));
        assert_eq!(rational("0").pow(0), Some(Rational::one()));
        assert_eq!(rational("0").pow(-1), None);
        assert_eq!(
            rational("2").pow(100).unwrap().to_string(),
            "1267650600228229401496703205376"
        );
        assert_eq!(rational("-1").pow(i64::MIN), Some(Rational::one()));
    }

    #[test]
    fn overflow_boundaries_fall_back_to_bigint() {
        let min = Rational::from(i64::MIN);
        let max = Rational::from(i64::MAX);
        assert!(min.is_small() && max.is_small());
        let negated_min = -&min;
        assert!(!negated_min.is_small());
        assert_eq!(negated_min.to_string(), "9223372036854775808");
        assert_eq!(-negated_min.clone(), min);
        assert!((-&min).abs() == min.abs());
        assert_eq!((&max + &Rational::one()).to_string(), "9223372036854775808");
        assert_eq!(
            (&min - &Rational::one()).to_string(),
            "-9223372036854775809"
        );
        assert_eq!(
            (&min * &min).to_string(),
            "85070591730234615865843651857942052864"
        );
        // Reducing back into range returns to the small form.
        assert!((&(&max + &Rational::one()) - &Rational::one()).is_small());
        assert_eq!(min.recip().unwrap().to_string(), "-1/9223372036854775808");
        assert_eq!(min.recip().unwrap().recip(), Some(min.clone()));
        assert!(Rational::new(1, i64::MIN).unwrap().is_negative());
        assert_eq!(Rational::new(i64::MIN, -1).unwrap(), negated_min);
        assert_eq!(Rational::new(i64::MIN, i64::MIN), Some(Rational::one()));
        assert!(min < max && -&max > min);
    }

    #[test]
    fn float_conversions() {
        assert_eq!(rational("-3/4").to_f64(), -0.75);
        let huge = rational("2").pow(2000).unwrap();
        let ratio = &huge * &rational("3").recip().unwrap();
        let quotient = ratio.checked_div(&huge).unwrap();
        assert!((quotient.to_f64() - 1.0 / 3.0).abs() < 1e-15);
        assert_eq!(huge.to_f64(), f64::INFINITY);
        assert_eq!(huge.recip().unwrap().to_f64(), 0.0);
        let big_ratio = rational("123456789012345678901234567890/987654321098765432109876543210");
        assert!((big_ratio.to_f64() - 0.124_999_998_860_937_5).abs() < 1e-15);
        assert_eq!(Rational::from_f64_exact(0.5), Some(rational("1/2")));
        assert_eq!(Rational::from_f64_exact(-3.0), Some(rational("-3")));
        assert_eq!(Rational::from_f64_exact(f64::NAN), None);
        assert_eq!(Rational::from_f64_exact(0.1).unwrap().to_f64(), 0.1);
        assert_eq!(
            Rational::from_f64_exact(f64::MIN_POSITIVE / 4.0)
                .unwrap()
                .to_f64(),
            f64::MIN_POSITIVE / 4.0
        );
    }

    fn any_rational() -> impl Strategy<Value = Rational> {
        prop_oneof![
            (-20i64..20, 1i64..20).prop_map(|(n, d)| Rational::new(n, d).unwrap()),
            (any::<i64>(), any::<i64>())
                .prop_filter_map("nonzero denominator", |(n, d)| Rational::new(n, d)),
            (any::<i64>(), any::<i64>(), any::<i64>(), 1i64..i64::MAX).prop_map(
                |(high, low, denom_high, denom_low)| {
                    let numer = BigInt::from(high) * BigInt::from(u64::MAX) + BigInt::from(low);
                    let denom = BigInt::from(denom_high).abs() * BigInt::from(u64::MAX)
                        + BigInt::from(denom_low);
                    Rational::from_bigints(numer, denom).unwrap()
                }
            ),
            (any::<i64>(), any::<i64>(), 1i64..1000).prop_map(|(high, low, d)| {
                let numer = BigInt::from(high) * BigInt::from(u64::MAX) + BigInt::from(low);
                Rational::from_bigints(numer, BigInt::from(d)).unwrap()
            }),
        ]
    }

    fn is_canonical(value: &Rational) -> bool {
        let (numer, denom) = value.to_bigint_pair();
        let fits = numer.to_i64().is_some() && denom.to_i64().is_some();
        denom.is_positive() && numer.gcd(&denom).is_one() && fits == value.is_small()
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 256, rng_seed: proptest::test_runner::RngSeed::Fixed(20_261_212), ..ProptestConfig::default() })]

        #[test]
        fn field_axioms(a in any_rational(), b in any_rational(), c in any_rational()) {
            prop_assert_eq!(&a + &b, &b + &a);
            prop_assert_eq!(&a * &b, &b * &a);
            prop_assert_eq!(&(&a + &b) + &c, &a + &(&b + &c));
            prop_assert_eq!(&(&a * &b) * &c, &a * &(&b * &c));
            prop_assert_eq!(&a * &(&b + &c), &(&a * &b) + &(&a * &c));
            prop_assert_eq!(&a - &a, Rational::zero());
            prop_assert_eq!(&a + &Rational::zero(), a.clone());
            prop_assert_eq!(&a * &Rational::one(), a.clone());
            if !a.is_zero() {
                prop_assert_eq!(&a * &a.recip().unwrap(), Rational::one());
            }
            for value in [&a + &b, &a - &b, &a * &b, -&a] {
                prop_assert!(is_canonical(&value), "{:?} not canonical", value);
            }
        }

        #[test]
        fn ordering_is_consistent(a in any_rational(), b in any_rational()) {
            prop_assert_eq!(a.cmp(&b), (&a - &b).signum().cmp(&0));
            prop_assert_eq!(a < b, b > a);
            if a.cmp(&b) != Ordering::Equal && (a.to_f64() - b.to_f64()).abs() > 1e-9 * a.to_f64().abs().max(1.0) {
                prop_assert_eq!(a.to_f64() < b.to_f64(), a < b);
            }
        }

        #[test]
        fn gcd_matches_its_bigint_definition(a in any_rational(), b in any_rational()) {
            let expected = if a.is_zero() || b.is_zero() {
                (&a + &b).abs()
            } else {
                Rational::from_bigints(a.numer().gcd(&b.numer()), a.denom().lcm(&b.denom())).unwrap()
            };
            let actual = a.gcd(&b);
            prop_assert!(is_canonical(&actual), "{:?} not canonical", actual);
            prop_assert_eq!(actual, expected);
        }

        #[test]
        fn small_values_match_floats(n in -1000i64..1000, d in 1i64..1000) {
            let value = Rational::new(n, d).unwrap();
            prop_assert!((value.to_f64() - n as f64 / d as f64).abs() < 1e-12);
            prop_assert!(value.floor() <= value && &value.floor() + &Rational::one() > value);
            prop_assert_eq!(Rational::parse(&value.to_string()), Some(value));
        }
    }
}
