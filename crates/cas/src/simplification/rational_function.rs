//! Rational normal form of expressions: `together`/`cancel`, `numer_denom`,
//! and `factor`, all over Q in the kernels of `kernels.rs`.
//!
//! Invariant: every function here returns an expression with the same value
//! as its input wherever the input is defined; the rational normal form is
//! `numerator / denominator` with both polynomials in the kernels expanded,
//! their gcd divided out (multivariate gcd of `symlab_poly`), and the
//! denominator primitive with a positive leading coefficient (its numeric
//! content moved to the numerator). The normal form is applied recursively
//! inside function arguments and the bases and exponents of non-integer
//! powers, so kernels are themselves in normal form. Two expressions that
//! are equal as rational functions of their kernels get the same normal form
//! (Geddes, Czapor, Labahn, *Algorithms for Computer Algebra*, ch. 3 on
//! normal forms, ch. 7 on polynomial gcds).

use std::collections::HashMap;

use symlab_poly::{Factorisation, factor as factor_poly};

use crate::canonical;
use crate::expr::{Expr, Node};
use crate::kernels::{KernelRing, PolyFraction, SimplifyError};

/// The rational normal form of `value`: one fraction `p/q` over Q in the
/// kernels, with common factors cancelled (see the module documentation).
///
/// ```
/// use symlab_cas::{sin, sym, together};
/// let [x, y] = [sym("x"), sym("y")];
/// assert_eq!(together(1 / x + 1 / y).unwrap(), (x + y) / (x * y));
/// assert_eq!(together((x.pow(2) - 1) / (x + 1)).unwrap(), x - 1);
/// assert_eq!(together(sin(1 / x + 1)).unwrap(), sin((x + 1) / x));
/// ```
pub fn together(value: Expr) -> Result<Expr, SimplifyError> {
    RationalNormaliser::default().normal_form(value)
}

/// The same rational normal form as [`together`] (MATLAB's
/// `simplifyFraction`, SymPy's `cancel`): a common denominator is formed and
/// the gcd of numerator and denominator is cancelled.
///
/// ```
/// use symlab_cas::{cancel, rat, sym};
/// let x = sym("x");
/// assert_eq!(cancel((x.pow(2) + 2 * x + 1) / (2 * x + 2)).unwrap(), x / 2 + rat(1, 2));
/// ```
pub fn cancel(value: Expr) -> Result<Expr, SimplifyError> {
    together(value)
}

/// The numerator and denominator of the rational normal form of `value`:
/// `numer_denom(value) = (p, q)` with `p / q == together(value)`, `q`
/// primitive with a positive leading coefficient.
///
/// ```
/// use symlab_cas::{numer_denom, sym};
/// let x = sym("x");
/// assert_eq!(numer_denom(1 / x + 1).unwrap(), (x + 1, x));
/// ```
pub fn numer_denom(value: Expr) -> Result<(Expr, Expr), SimplifyError> {
    let mut normaliser = RationalNormaliser::default();
    let (ring, fraction) = normaliser.fraction(value)?;
    Ok((
        ring.poly_to_expr(&fraction.numerator)?,
        ring.poly_to_expr(&fraction.denominator)?,
    ))
}

/// The numerator of the rational normal form (see [`numer_denom`]).
pub fn numer(value: Expr) -> Result<Expr, SimplifyError> {
    Ok(numer_denom(value)?.0)
}

/// The denominator of the rational normal form (see [`numer_denom`]).
pub fn denom(value: Expr) -> Result<Expr, SimplifyError> {
    Ok(numer_denom(value)?.1)
}

/// `value` as a product of factors over Q: the numerator and denominator of
/// the rational normal form are factorised by `symlab_poly::factor` (numeric
/// content, square-free decomposition, rational roots, quadratic factors;
/// the limits are listed in that function's documentation) and rebuilt as
/// `unit · Π fᵢ^mᵢ / Π gⱼ^nⱼ`.
///
/// ```
/// use symlab_cas::{factor, sym};
/// let x = sym("x");
/// assert_eq!(factor(x.pow(2) - 1).unwrap(), (x - 1) * (x + 1));
/// assert_eq!(factor(4 * x.pow(2) + 8 * x + 4).unwrap(), 4 * (x + 1).pow(2));
/// ```
pub fn factor(value: Expr) -> Result<Expr, SimplifyError> {
    let mut normaliser = RationalNormaliser::default();
    let (ring, fraction) = normaliser.fraction(value)?;
    if fraction.is_zero() {
        return Ok(Expr::zero());
    }
    let numerator = factorisation_to_expr(&ring, &factor_poly(&fraction.numerator))?;
    let denominator = factorisation_to_expr(&ring, &factor_poly(&fraction.denominator))?;
    Ok(canonical::div(numerator, denominator)?)
}

/// The product `unit · Π factor^multiplicity` as an expression.
pub(crate) fn factorisation_to_expr(
    ring: &KernelRing,
    factorisation: &Factorisation,
) -> Result<Expr, SimplifyError> {
    let mut factors = vec![Expr::rational(factorisation.unit.clone())];
    for (factor, multiplicity) in &factorisation.factors {
        let base = ring.poly_to_expr(factor)?;
        factors.push(canonical::pow(
            base,
            Expr::integer(i64::from(*multiplicity)),
        )?);
    }
    Ok(canonical::mul(&factors)?)
}

/// Computes normal forms bottom-up, remembering those of shared subterms.
#[derive(Default)]
pub(crate) struct RationalNormaliser {
    memo: HashMap<Expr, Expr>,
}

impl RationalNormaliser {
    /// The rational normal form of `value`.
    pub(crate) fn normal_form(&mut self, value: Expr) -> Result<Expr, SimplifyError> {
        if let Some(&known) = self.memo.get(&value) {
            return Ok(known);
        }
        let (ring, fraction) = self.fraction(value)?;
        let result = ring.fraction_to_expr(&fraction)?;
        self.memo.insert(value, result);
        Ok(result)
    }

    /// The kernel ring and the normalised fraction of `value` (whose kernels
    /// are already in normal form).
    pub(crate) fn fraction(
        &mut self,
        value: Expr,
    ) -> Result<(KernelRing, PolyFraction), SimplifyError> {
        let inner = self.normalise_kernels(value)?;
        let (ring, fractions) = KernelRing::from_exprs(&[inner])?;
        let fraction = fractions
            .into_iter()
            .next()
            .unwrap_or_else(|| unreachable!("one expression gives one fraction"));
        Ok((ring, fraction.normalised()))
    }
}

impl KernelPartsNormaliser for RationalNormaliser {
    fn part_normal_form(&mut self, value: Expr) -> Result<Expr, SimplifyError> {
        self.normal_form(value)
    }
}

/// A bottom-up normaliser that brings every kernel's own parts (function
/// arguments, the base and exponent of a non-integer power) to its normal
/// form while keeping the rational structure (sums, products, integer
/// powers) of the expression around them. The rational normal form, the
/// zero-test normal form and `simplify` differ only in what they do to a
/// part and to a power with a non-integer exponent; the walk is this one.
///
/// Invariant: [`normalise_kernels`](Self::normalise_kernels) returns an
/// expression equal to its input wherever the input is defined, provided
/// [`part_normal_form`](Self::part_normal_form) and
/// [`non_integer_power`](Self::non_integer_power) do.
pub(crate) trait KernelPartsNormaliser {
    /// The normal form of one kernel part (a function argument, the base or
    /// exponent of a non-integer power), usually the normaliser's own
    /// memoised entry point.
    fn part_normal_form(&mut self, value: Expr) -> Result<Expr, SimplifyError>;

    /// The kernel `base^exponent` whose exponent is not an integer; by
    /// default both parts are brought to normal form.
    fn non_integer_power(&mut self, base: Expr, exponent: Expr) -> Result<Expr, SimplifyError> {
        Ok(canonical::pow(
            self.part_normal_form(base)?,
            self.part_normal_form(exponent)?,
        )?)
    }

    /// `value` with every kernel's own parts in normal form; the rational
    /// structure (sums, products, integer powers) is kept.
    fn normalise_kernels(&mut self, value: Expr) -> Result<Expr, SimplifyError> {
        Ok(match value.node() {
            Node::Number(_) | Node::Symbol(_) => value,
            Node::Applied(applied) => canonical::applied(
                &applied.name,
                applied.derivative_order,
                self.part_normal_form(applied.argument)?,
            ),
            Node::Function(kind, args) => {
                let args = args
                    .iter()
                    .map(|&arg| self.part_normal_form(arg))
                    .collect::<Result<Vec<_>, _>>()?;
                canonical::function(*kind, &args)?
            }
            Node::Pow(base, exponent) => self.normalise_power(*base, *exponent)?,
            Node::Mul(seq) => {
                let mut factors = vec![Expr::number(seq.number.clone())];
                for pair in seq.pairs.iter() {
                    factors.push(self.normalise_power(pair.rest, pair.coefficient)?);
                }
                canonical::mul(&factors)?
            }
            Node::Add(seq) => {
                let mut terms = vec![Expr::number(seq.number.clone())];
                for pair in seq.pairs.iter() {
                    terms.push(canonical::mul(&[
                        pair.coefficient,
                        self.normalise_kernels(pair.rest)?,
                    ])?);
                }
                canonical::add(&terms)?
            }
        })
    }

    /// `base^exponent` with an integer exponent kept as rational structure
    /// (its base normalised kernel-wise) and any other exponent handed to
    /// [`non_integer_power`](Self::non_integer_power).
    fn normalise_power(&mut self, base: Expr, exponent: Expr) -> Result<Expr, SimplifyError> {
        let integer_exponent = exponent
            .as_rational()
            .is_some_and(|value| value.is_integer());
        if integer_exponent {
            Ok(canonical::pow(self.normalise_kernels(base)?, exponent)?)
        } else {
            self.non_integer_power(base, exponent)
        }
    }
}
