//! Fourier transforms with MATLAB's convention, F(ω) = ∫ f(t)·e^{−iωt} dt and
//! f(t) = (1/2π) ∫ F(ω)·e^{iωt} dω (`fourier`, `ifourier`), for the table pairs a course uses.
//!
//! The engine's expressions are real, so a transform is a [`FourierTransform`], the pair of
//! its real and imaginary parts (decision record: `docs/decisions/fourier-real-imaginary-pair.md`).
//!
//! Forward, by linearity over the terms of the expanded signal:
//! - δ(t − b) → e^{−ibω};
//! - a Gaussian c·tᵏ·e^{q(t)}, q quadratic with leading coefficient −α < 0:
//!   F{e^{−α(t − t₀)²}} = √(π/α)·e^{−ω²/(4α)}·e^{−iωt₀}, and a factor tᵏ is iᵏ·dᵏ/dωᵏ;
//! - an exponential polynomial g(t) (sums of c·tⁿ·e^{at}·cos/sin(bt)) on an interval cut out
//!   by heaviside(±(t − b)) factors, with abs(u) and sign(u) splitting a term where u = 0: on
//!   (L, ∞) the transform is e^{−iωL}·G(iω) with G = L{g(τ + L)}, on (−∞, U) it is
//!   e^{−iωU}·H(−iω) with H = L{g(U − τ)}, on (L, U) the first at L minus the first at U.
//!   A half-line needs every exponent of g to decay on it, except for pieces whose sum
//!   vanishes beyond their last step (a rectangular pulse heaviside(t + T) − heaviside(t − T));
//! - the derivative rule c·y⁽ⁿ⁾(t) → c·(iω)ⁿ·Y(ω), Y the capitalised name.
//!
//! Inverse: rational transforms with no pole on the real ω axis, and Gaussians. G(s) = F(s/i)
//! is a real rational function when F is the transform of a real signal; its partial
//! fractions with poles left of the imaginary axis invert to causal terms (`ilaplace`, times
//! heaviside(t)), those right of it to anticausal ones (−L⁻¹, times heaviside(−t)), and a
//! constant is c·δ(t). A result that is even or odd in t is written with |t| and sign(t).
//!
//! **Invariant:** every result is checked before it is returned: `fourier` against a numeric
//! quadrature of ∫ f(t)·cos ωt dt and −∫ f(t)·sin ωt dt at sample frequencies and parameter
//! values, after its pieces were compared with f at sample times (the derivative rule against
//! a Gaussian put in for y); `ifourier` by transforming its result back. A signal outside these
//! classes is a [`FourierError`], never an unevaluated transform.

mod check;
mod inverse;
mod quadrature;

use thiserror::Error;

use crate::assume::sym;
use crate::calculus::{diff, func};
use crate::expr::{Expr, FunctionKind, View};
use crate::laplace::terms::{factors_of, terms_of};
use crate::ops::{cos, exp, sin, sqrt};
use crate::sign::{SignOutcome, sign_of};
use crate::simplify::{ZeroTest, is_zero, simplify};
use crate::verify::{Check, CheckMethod, Verified};

use check::{check_by_quadrature, check_derivative_rule};

pub use inverse::{ifourier, ifourier_verified};

/// A Fourier transform F(ω) = `real` + i·`imaginary`, both real expressions (for a real signal
/// `real` is even in ω and `imaginary` odd). When the signal holds an unknown function y(t),
/// its transform Y(ω) is a formal factor of both parts.
///
/// ```
/// use symlab_cas::{abs, exp, fourier, sym};
/// let [t, w] = [sym("t"), sym("w")];
/// let transform = fourier(exp(-2 * abs(t)), t, w).unwrap();
/// assert_eq!(transform.real, 4 / (w.pow(2) + 4));
/// assert!(transform.imaginary.is_zero());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct FourierTransform {
    /// The real part.
    pub real: Expr,
    /// The imaginary part.
    pub imaginary: Expr,
}

impl From<Expr> for FourierTransform {
    /// A real transform (imaginary part 0).
    fn from(real: Expr) -> FourierTransform {
        FourierTransform {
            real,
            imaginary: Expr::zero(),
        }
    }
}

impl FourierTransform {
    /// The transform with the given parts.
    pub fn new(real: Expr, imaginary: Expr) -> FourierTransform {
        FourierTransform { real, imaginary }
    }

    /// `real + i·imaginary` as one expression in which `i` is a symbol named `i`: the form
    /// every printer shows (MATLAB writes the unit the same way). It is for printing only:
    /// the engine does not know that this symbol squares to −1.
    pub fn printed_form(&self) -> Expr {
        self.real + sym("i") * self.imaginary
    }

    /// LaTeX, e.g. `\frac{1}{\omega^{2} + 1} - \frac{i \omega}{\omega^{2} + 1}`.
    pub fn to_latex(&self) -> String {
        self.printed_form().to_latex()
    }

    /// LaTeX for a display of its own.
    pub fn to_latex_display(&self) -> String {
        self.printed_form().to_latex_display()
    }

    /// Typst math.
    pub fn to_typst(&self) -> String {
        self.printed_form().to_typst()
    }

    /// Typst math for a display of its own.
    pub fn to_typst_display(&self) -> String {
        self.printed_form().to_typst_display()
    }

    /// Plain Unicode.
    pub fn to_plain(&self) -> String {
        self.printed_form().to_plain()
    }

    /// The parseable input form (`i` a symbol).
    pub fn to_input(&self) -> String {
        self.printed_form().to_input()
    }
}

/// Why a Fourier transform was declined.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum FourierError {
    /// A term is outside the supported classes.
    #[error("{operation}: the term `{term}` is outside what is supported ({reason})")]
    Unsupported {
        /// `fourier` or `ifourier`.
        operation: &'static str,
        /// The term, in input form.
        term: String,
        /// What is supported instead, or why this term cannot be.
        reason: String,
    },
    /// The result failed its check: a fault of the engine, reported instead of a doubtful
    /// answer.
    #[error("{operation}: the result could not be confirmed, so none is given: {detail}")]
    Unverified {
        /// `fourier` or `ifourier`.
        operation: &'static str,
        /// What the check found.
        detail: String,
    },
    /// An underlying operation failed.
    #[error("{operation}: {message}")]
    Failed {
        /// `fourier` or `ifourier`.
        operation: &'static str,
        /// The underlying error.
        message: String,
    },
}

fn failed(operation: &'static str) -> impl Fn(String) -> FourierError {
    move |message| FourierError::Failed { operation, message }
}

fn unsupported(operation: &'static str, term: Expr, reason: &str) -> FourierError {
    FourierError::Unsupported {
        operation,
        term: term.to_input(),
        reason: reason.to_string(),
    }
}

/// The Fourier transform of `f(t)` as a function of `w` (MATLAB's `fourier(f, t, w)`),
/// confirmed as the module documentation says.
///
/// ```
/// use symlab_cas::{exp, fourier, heaviside, sym};
/// let [t, w] = [sym("t"), sym("w")];
/// // e^{−t}·u(t) ↦ 1/(1 + iω) = 1/(1 + ω²) − i·ω/(1 + ω²).
/// let transform = fourier(exp(-t) * heaviside(t), t, w).unwrap();
/// assert_eq!(transform.real, 1 / (w.pow(2) + 1));
/// assert_eq!(transform.imaginary, -w / (w.pow(2) + 1));
/// ```
pub fn fourier(f: Expr, t: Expr, w: Expr) -> Result<FourierTransform, FourierError> {
    Ok(fourier_verified(f, t, w)?.value)
}

/// [`fourier`] with the check it passed.
pub fn fourier_verified(
    f: Expr,
    t: Expr,
    w: Expr,
) -> Result<Verified<FourierTransform>, FourierError> {
    let parts = transform_parts(f, t, w)?;
    let value = parts.total();
    let mut check = check_by_quadrature(f, t, w, &parts, value)?;
    if !parts.derivative_terms.is_empty() {
        check_derivative_rule(&parts.derivative_terms, t, w, parts.derivatives)?;
        check = check.and(Check::Exact {
            method: CheckMethod::DerivativeRule,
        });
    }
    Ok(Verified { value, check })
}

/// A + iB with real expressions A and B: the arithmetic of the transform's parts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Parts {
    pub(crate) re: Expr,
    pub(crate) im: Expr,
}

impl Parts {
    pub(crate) fn zero() -> Parts {
        Parts {
            re: Expr::zero(),
            im: Expr::zero(),
        }
    }

    fn real(re: Expr) -> Parts {
        Parts {
            re,
            im: Expr::zero(),
        }
    }

    pub(crate) fn add(self, other: Parts) -> Parts {
        Parts {
            re: self.re + other.re,
            im: self.im + other.im,
        }
    }

    fn sub(self, other: Parts) -> Parts {
        Parts {
            re: self.re - other.re,
            im: self.im - other.im,
        }
    }

    pub(crate) fn mul(self, other: Parts) -> Parts {
        Parts {
            re: self.re * other.re - self.im * other.im,
            im: self.re * other.im + self.im * other.re,
        }
    }

    pub(crate) fn scale(self, factor: Expr) -> Parts {
        Parts {
            re: self.re * factor,
            im: self.im * factor,
        }
    }

    pub(crate) fn div(self, other: Parts) -> Parts {
        let size = other.re.pow(2) + other.im.pow(2);
        Parts {
            re: (self.re * other.re + self.im * other.im) / size,
            im: (self.im * other.re - self.re * other.im) / size,
        }
    }

    /// iᵏ·self.
    pub(crate) fn times_i_power(self, k: i64) -> Parts {
        match k.rem_euclid(4) {
            0 => self,
            1 => Parts {
                re: -self.im,
                im: self.re,
            },
            2 => Parts {
                re: -self.re,
                im: -self.im,
            },
            _ => Parts {
                re: self.im,
                im: -self.re,
            },
        }
    }

    /// e^{−iωb} = cos(bω) − i·sin(bω).
    fn delay(b: Expr, w: Expr) -> Parts {
        Parts {
            re: cos(b * w),
            im: -sin(b * w),
        }
    }
}

/// The transform's terms by kind; the check treats each kind its own way.
struct TransformParts {
    /// Pieces of exponential polynomials and Gaussians, checked by quadrature.
    pieces: Vec<Piece>,
    smooth: Parts,
    /// δ(t − b) terms as (c, b), exact by the sifting property.
    impulses: Vec<(Expr, Expr)>,
    impulse_parts: Parts,
    /// c·y⁽ⁿ⁾(t) terms, by the derivative rule.
    derivative_terms: Vec<Expr>,
    derivatives: Parts,
}

impl TransformParts {
    fn total(&self) -> FourierTransform {
        let sum = self.smooth.add(self.impulse_parts).add(self.derivatives);
        let tidy = |value: Expr| simplify(value).unwrap_or(value);
        FourierTransform {
            real: tidy(sum.re),
            imaginary: tidy(sum.im),
        }
    }
}

/// A term of the signal on an interval of t: `g` on (lower, upper), a missing bound infinite.
#[derive(Debug, Clone, Copy)]
struct Piece {
    g: Expr,
    lower: Option<Expr>,
    upper: Option<Expr>,
    /// True for a half-line piece that does not decay and is cancelled by others.
    cancelled: bool,
}

/// The unchecked transform, by kind of term.
fn transform_parts(f: Expr, t: Expr, w: Expr) -> Result<TransformParts, FourierError> {
    let operation = "fourier";
    let fail = failed(operation);
    // sinh and cosh are transformed as the exponentials they are.
    let expanded = crate::rewrite::hyperbolic_as_exponentials(f)
        .and_then(Expr::expand)
        .map_err(|error| fail(error.to_string()))?;
    let mut parts = TransformParts {
        pieces: Vec::new(),
        smooth: Parts::zero(),
        impulses: Vec::new(),
        impulse_parts: Parts::zero(),
        derivative_terms: Vec::new(),
        derivatives: Parts::zero(),
    };
    for term in terms_of(expanded) {
        if term.is_zero() {
            continue;
        }
        if !term.has(t) {
            return Err(unsupported(
                operation,
                term,
                "a constant is not integrable over the whole line (its transform 2π·c·δ(ω) is a distribution)",
            ));
        }
        if let Some((coefficient, shift)) = impulse(term, t)? {
            parts.impulse_parts = parts
                .impulse_parts
                .add(Parts::delay(shift, w).scale(coefficient));
            parts.impulses.push((coefficient, shift));
            continue;
        }
        if let Some(image) = derivative_rule(term, t, w)? {
            parts.derivatives = parts.derivatives.add(image);
            parts.derivative_terms.push(term);
            continue;
        }
        for piece in split_into_pieces(term, t)? {
            parts.pieces.push(piece);
        }
    }
    mark_cancelled_pieces(&mut parts.pieces, t)?;
    let s = sym("s_fourier");
    for piece in &parts.pieces {
        let image = piece_transform(*piece, t, w, s)?;
        parts.smooth = parts.smooth.add(image);
    }
    Ok(parts)
}

/// c·δ(t − b) as (c, b); `None` for a term without a Dirac delta.
fn impulse(term: Expr, t: Expr) -> Result<Option<(Expr, Expr)>, FourierError> {
    let operation = "fourier";
    let fail = failed(operation);
    let mut delta = None;
    for (base, exponent) in factors_of(term) {
        if let View::Function {
            kind: FunctionKind::Dirac,
            args,
        } = base.view()
            && args[0].has(t)
        {
            if delta.is_some() || !exponent.is_one() {
                return Err(unsupported(
                    operation,
                    term,
                    "a product or power of Dirac deltas",
                ));
            }
            delta = Some((base, args[0]));
        }
    }
    let Some((factor, argument)) = delta else {
        return Ok(None);
    };
    let argument = argument.expand().map_err(|error| fail(error.to_string()))?;
    let slope = argument
        .coeff(t, 1)
        .map_err(|error| fail(error.to_string()))?;
    // δ is even, so δ(b − t) = δ(t − b).
    let argument = if slope == Expr::from(-1) {
        -argument
    } else if slope.is_one() {
        argument
    } else {
        return Err(unsupported(
            operation,
            term,
            "a Dirac delta of t − b (scale its argument first)",
        ));
    };
    let shift = (t - argument)
        .expand()
        .map_err(|error| fail(error.to_string()))?;
    let rest = (term / factor)
        .expand()
        .map_err(|error| fail(error.to_string()))?;
    if shift.has(t) || rest.contains_function_kind(FunctionKind::Dirac) {
        return Err(unsupported(operation, term, "a Dirac delta of t − b"));
    }
    let coefficient = rest
        .subs(t, shift)
        .map_err(|error| fail(error.to_string()))?;
    Ok(Some((coefficient, shift)))
}

/// c·y⁽ⁿ⁾(t) ↦ c·(iω)ⁿ·Y(ω); `None` for a term without an unknown function.
fn derivative_rule(term: Expr, t: Expr, w: Expr) -> Result<Option<Parts>, FourierError> {
    let operation = "fourier";
    let applied: Vec<Expr> = factors_of(term)
        .into_iter()
        .filter(|(base, _)| matches!(base.view(), View::Applied { .. }))
        .map(|(base, exponent)| base.pow(exponent))
        .collect();
    if applied.is_empty() {
        if contains_applied(term) {
            return Err(unsupported(
                operation,
                term,
                "an unknown function may only appear as c·y⁽ⁿ⁾(t)",
            ));
        }
        return Ok(None);
    }
    let [function] = applied[..] else {
        return Err(unsupported(
            operation,
            term,
            "a product of unknown functions",
        ));
    };
    let coefficient = term / function;
    let View::Applied {
        name,
        derivative_order,
        argument,
    } = function.view()
    else {
        return Err(unsupported(
            operation,
            term,
            "a power of an unknown function",
        ));
    };
    if argument != t || coefficient.has(t) || contains_applied(coefficient) {
        return Err(unsupported(
            operation,
            term,
            "the derivative rule needs c·y⁽ⁿ⁾(t) with c free of t",
        ));
    }
    let image = func(&capitalised(name), w);
    let rule = Parts::real(coefficient * w.pow(derivative_order as i32) * image)
        .times_i_power(i64::from(derivative_order));
    Ok(Some(rule))
}

fn contains_applied(value: Expr) -> bool {
    let mut stack = vec![value];
    while let Some(current) = stack.pop() {
        if matches!(current.view(), View::Applied { .. }) {
            return true;
        }
        stack.extend(current.children());
    }
    false
}

fn capitalised(name: &str) -> String {
    let mut capitalised = name.to_string();
    if let Some(first) = capitalised.get_mut(0..1) {
        first.make_ascii_uppercase();
    }
    capitalised
}

/// A linear `u = k·t + m` with the sign of k known: (k > 0, −m/k).
fn linear_root(u: Expr, t: Expr, term: Expr) -> Result<(bool, Expr), FourierError> {
    let operation = "fourier";
    let fail = failed(operation);
    let u = u.expand().map_err(|error| fail(error.to_string()))?;
    let not_linear = || {
        unsupported(
            operation,
            term,
            "heaviside, abs and sign need an argument k·t + m with the sign of k known",
        )
    };
    if u.degree(t).map_err(|error| fail(error.to_string()))? != Some(1) {
        return Err(not_linear());
    }
    let slope = u.coeff(t, 1).map_err(|error| fail(error.to_string()))?;
    let offset = u.coeff(t, 0).map_err(|error| fail(error.to_string()))?;
    if slope.has(t) || offset.has(t) {
        return Err(not_linear());
    }
    let root = (-offset / slope)
        .expand()
        .map_err(|error| fail(error.to_string()))?;
    match sign_of(slope) {
        SignOutcome::Positive => Ok((true, root)),
        SignOutcome::Negative => Ok((false, root)),
        _ => Err(not_linear()),
    }
}

/// The first abs(u) or sign(u) with u depending on t, anywhere in `value`.
fn first_split(value: Expr, t: Expr) -> Option<Expr> {
    let mut stack = vec![value];
    while let Some(current) = stack.pop() {
        if let View::Function {
            kind: FunctionKind::Abs | FunctionKind::Sign,
            args,
        } = current.view()
            && args[0].has(t)
        {
            return Some(args[0]);
        }
        stack.extend(current.children());
    }
    None
}

/// The pieces of one term: abs and sign split it where their argument vanishes, heaviside
/// factors give the bounds, and what remains must be an exponential polynomial or a Gaussian.
fn split_into_pieces(term: Expr, t: Expr) -> Result<Vec<Piece>, FourierError> {
    let operation = "fourier";
    let fail = failed(operation);
    let mut pending: Vec<(Expr, Option<Expr>, Option<Expr>)> = vec![(term, None, None)];
    let mut pieces = Vec::new();
    while let Some((current, lower, upper)) = pending.pop() {
        if let Some(u) = first_split(current, t) {
            let (rising, root) = linear_root(u, t, term)?;
            for positive_side in [true, false] {
                let sign = if positive_side { 1 } else { -1 };
                let replaced = current
                    .subs_many(&[
                        (crate::ops::abs(u), Expr::from(sign) * u),
                        (crate::ops::sign(u), Expr::from(sign)),
                    ])
                    .map_err(|error| fail(error.to_string()))?
                    .expand()
                    .map_err(|error| fail(error.to_string()))?;
                // u > 0 is t > root when u rises, t < root when it falls.
                let above = rising == positive_side;
                let (mut low, mut high) = (lower, upper);
                if above {
                    low = Some(tighter(low, root, true, term)?);
                } else {
                    high = Some(tighter(high, root, false, term)?);
                }
                for part in terms_of(replaced) {
                    if !part.is_zero() {
                        pending.push((part, low, high));
                    }
                }
            }
            continue;
        }
        let mut g = Expr::one();
        let (mut low, mut high) = (lower, upper);
        for (base, exponent) in factors_of(current) {
            match base.view() {
                View::Function {
                    kind: FunctionKind::Heaviside,
                    args,
                } if args[0].has(t) => {
                    if exponent.as_i64().is_none_or(|power| power < 1) {
                        return Err(unsupported(operation, term, "a power of a step"));
                    }
                    let (rising, root) = linear_root(args[0], t, term)?;
                    if rising {
                        low = Some(tighter(low, root, true, term)?);
                    } else {
                        high = Some(tighter(high, root, false, term)?);
                    }
                }
                _ => g = g * base.pow(exponent),
            }
        }
        if let (Some(low), Some(high)) = (low, high) {
            match sign_of(high - low) {
                SignOutcome::Positive => {}
                SignOutcome::Negative | SignOutcome::Zero | SignOutcome::Nonpositive => continue,
                _ => {
                    return Err(unsupported(
                        operation,
                        term,
                        "the order of its step times is not known from the assumptions",
                    ));
                }
            }
        }
        if g.contains_function_kind(FunctionKind::Heaviside)
            || g.contains_function_kind(FunctionKind::Dirac)
        {
            return Err(unsupported(
                operation,
                term,
                "steps must be factors heaviside(k·t + m) of a term",
            ));
        }
        pieces.push(Piece {
            g,
            lower: low,
            upper: high,
            cancelled: false,
        });
    }
    Ok(pieces)
}

/// The tighter of an existing bound and a new one (the larger lower, the smaller upper bound).
fn tighter(
    existing: Option<Expr>,
    new: Expr,
    lower: bool,
    term: Expr,
) -> Result<Expr, FourierError> {
    let Some(existing) = existing else {
        return Ok(new);
    };
    let new_is_larger = match sign_of(new - existing) {
        SignOutcome::Positive | SignOutcome::Nonnegative => true,
        SignOutcome::Negative | SignOutcome::Nonpositive | SignOutcome::Zero => false,
        SignOutcome::Unknown => {
            return Err(unsupported(
                "fourier",
                term,
                "the order of its step times is not known from the assumptions",
            ));
        }
    };
    Ok(if new_is_larger == lower {
        new
    } else {
        existing
    })
}

/// The exponents' slopes in t of the terms of `g`: the real parts of its poles.
fn rates(g: Expr, t: Expr) -> Result<Vec<Expr>, FourierError> {
    let fail = failed("fourier");
    let mut found = Vec::new();
    for term in terms_of(g.expand().map_err(|error| fail(error.to_string()))?) {
        let mut rate = Expr::zero();
        for (base, exponent) in factors_of(term) {
            if let View::Function {
                kind: FunctionKind::Exp,
                args,
            } = base.view()
            {
                let slope = args[0]
                    .coeff(t, 1)
                    .map_err(|error| fail(error.to_string()))?;
                rate = rate + slope * exponent;
            }
        }
        found.push(rate);
    }
    Ok(found)
}

/// Half-line pieces that do not decay must cancel: on each side, the sum of the non-decaying
/// ones must vanish identically (then beyond their last step they add up to 0, and the
/// transform formula of each holds for the sum by analytic continuation).
fn mark_cancelled_pieces(pieces: &mut [Piece], t: Expr) -> Result<(), FourierError> {
    let operation = "fourier";
    for right_side in [true, false] {
        let mut growing = Vec::new();
        for (index, piece) in pieces.iter().enumerate() {
            let bounded_on_this_side = if right_side {
                piece.upper.is_some()
            } else {
                piece.lower.is_some()
            };
            if bounded_on_this_side || is_gaussian(piece.g, t)?.is_some() {
                continue;
            }
            if piece.lower.is_none() && piece.upper.is_none() {
                return Err(unsupported(
                    operation,
                    piece.g,
                    "not integrable over the whole line (restrict it with heaviside, or use e^(−a·|t|))",
                ));
            }
            let decays = rates(piece.g, t)?.into_iter().all(|rate| {
                let outcome = sign_of(rate);
                if right_side {
                    outcome == SignOutcome::Negative
                } else {
                    outcome == SignOutcome::Positive
                }
            });
            if !decays {
                growing.push(index);
            }
        }
        if growing.is_empty() {
            continue;
        }
        let mut sum = Expr::zero();
        for index in &growing {
            sum = sum + pieces[*index].g;
        }
        if is_zero(sum) != ZeroTest::Proved(true) {
            let first = pieces[growing[0]].g;
            return Err(unsupported(
                operation,
                first,
                "it does not decay on its half-line (every exponent must be known to decay, or steps must add up to a pulse)",
            ));
        }
        for index in growing {
            pieces[index].cancelled = true;
        }
    }
    Ok(())
}

/// A Gaussian c·tᵏ·e^{q(t)}: (c, k, q); `None` if `g` has no exponent quadratic in t.
fn is_gaussian(g: Expr, t: Expr) -> Result<Option<(Expr, i64, Expr)>, FourierError> {
    let fail = failed("fourier");
    let mut exponent_sum = Expr::zero();
    let mut power = 0;
    let mut coefficient = Expr::one();
    let mut other = false;
    for (base, exponent) in factors_of(g) {
        if !base.has(t) {
            coefficient = coefficient * base.pow(exponent);
        } else if base == t && exponent.as_i64().is_some_and(|k| k > 0) {
            power += exponent.as_i64().unwrap_or(0);
        } else if let View::Function {
            kind: FunctionKind::Exp,
            args,
        } = base.view()
        {
            exponent_sum = exponent_sum + args[0] * exponent;
        } else {
            other = true;
        }
    }
    let exponent_sum = exponent_sum
        .expand()
        .map_err(|error| fail(error.to_string()))?;
    let degree = exponent_sum
        .degree(t)
        .map_err(|error| fail(error.to_string()))?;
    if degree != Some(2) {
        return Ok(None);
    }
    if other {
        return Err(unsupported(
            "fourier",
            g,
            "a Gaussian may only be multiplied by powers of t",
        ));
    }
    Ok(Some((coefficient, power, exponent_sum)))
}

/// The transform of one piece.
fn piece_transform(piece: Piece, t: Expr, w: Expr, s: Expr) -> Result<Parts, FourierError> {
    let operation = "fourier";
    let fail = failed(operation);
    if let Some((coefficient, power, exponent)) = is_gaussian(piece.g, t)? {
        if piece.lower.is_some() || piece.upper.is_some() {
            return Err(unsupported(
                operation,
                piece.g,
                "a Gaussian cut by a step (its transform needs erf)",
            ));
        }
        let alpha = -exponent
            .coeff(t, 2)
            .map_err(|error| fail(error.to_string()))?;
        let beta = exponent
            .coeff(t, 1)
            .map_err(|error| fail(error.to_string()))?;
        let gamma = exponent
            .coeff(t, 0)
            .map_err(|error| fail(error.to_string()))?;
        if sign_of(alpha) != SignOutcome::Positive {
            return Err(unsupported(
                operation,
                piece.g,
                "the coefficient of t² in a Gaussian must be known to be negative",
            ));
        }
        let centre = beta / (2 * alpha);
        let peak = gamma + beta.pow(2) / (4 * alpha);
        let mut image = Parts::delay(centre, w).scale(
            coefficient
                * exp(peak)
                * sqrt(crate::constant::pi() / alpha)
                * exp(-w.pow(2) / (4 * alpha)),
        );
        for _ in 0..power {
            image = Parts {
                re: diff(image.re, w).map_err(|error| fail(error.to_string()))?,
                im: diff(image.im, w).map_err(|error| fail(error.to_string()))?,
            };
        }
        return Ok(image.times_i_power(power));
    }
    let from_lower = |lower: Expr| -> Result<Parts, FourierError> {
        let moved = piece
            .g
            .subs(t, t + lower)
            .map_err(|error| fail(error.to_string()))?;
        let image = crate::laplace::laplace_unverified(moved, t, s)
            .map_err(|error| unsupported(operation, piece.g, &error.to_string()))?;
        Ok(Parts::delay(lower, w).mul(at_imaginary_axis(image, s, w, 1)?))
    };
    let to_upper = |upper: Expr| -> Result<Parts, FourierError> {
        let mirrored = piece
            .g
            .subs(t, upper - t)
            .map_err(|error| fail(error.to_string()))?;
        let image = crate::laplace::laplace_unverified(mirrored, t, s)
            .map_err(|error| unsupported(operation, piece.g, &error.to_string()))?;
        Ok(Parts::delay(upper, w).mul(at_imaginary_axis(image, s, w, -1)?))
    };
    match (piece.lower, piece.upper) {
        (Some(lower), Some(upper)) => Ok(from_lower(lower)?.sub(from_lower(upper)?)),
        (Some(lower), None) => from_lower(lower),
        (None, Some(upper)) => to_upper(upper),
        (None, None) => Err(unsupported(
            operation,
            piece.g,
            "not integrable over the whole line",
        )),
    }
}

/// A rational function G(s) at s = direction·iω, as real and imaginary parts.
pub(crate) fn at_imaginary_axis(
    image: Expr,
    s: Expr,
    w: Expr,
    direction: i64,
) -> Result<Parts, FourierError> {
    let fail = failed("fourier");
    let (numerator, denominator) =
        crate::rational_function::numer_denom(image).map_err(|error| fail(error.to_string()))?;
    let numerator = polynomial_at_imaginary_axis(numerator, s, w, direction)?;
    let denominator = polynomial_at_imaginary_axis(denominator, s, w, direction)?;
    Ok(numerator.div(denominator))
}

/// A polynomial P(s) at s = direction·iω: Σ pₖ·(direction·i)ᵏ·ωᵏ.
pub(crate) fn polynomial_at_imaginary_axis(
    polynomial: Expr,
    s: Expr,
    w: Expr,
    direction: i64,
) -> Result<Parts, FourierError> {
    let fail = failed("fourier");
    let degree = polynomial
        .degree(s)
        .map_err(|error| fail(error.to_string()))?
        .ok_or_else(|| fail(format!("{} is not a polynomial", polynomial.to_input())))?;
    let mut value = Parts::zero();
    for k in 0..=degree {
        let coefficient = polynomial
            .coeff(s, k)
            .map_err(|error| fail(error.to_string()))?;
        let power = Parts::real(coefficient * (Expr::integer(direction) * w).pow(k as i32))
            .times_i_power(k);
        value = value.add(power);
    }
    Ok(value)
}

#[cfg(test)]
mod tests;
