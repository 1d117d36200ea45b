//! Results that carry the check they passed: [`Check`] (how a result was confirmed),
//! [`Verified`] (a value with its check), and the checkers the public operations run before
//! they return (antiderivatives, eigenvalues, matrix exponentials, and the shared zero test of
//! residuals).
//!
//! **Invariant:** a [`Check`] is only built after the check it names has passed. `Exact` means
//! the residual reduced to the number 0 (by expansion or the rational normal form);
//! `Numeric` means it did not, but was zero within the stated tolerance at every one of the
//! stated number of sample points (evidence, not proof). A residual that is neither is a
//! [`Mismatch`], which each operation turns into its own error naming the operation; it is
//! never returned as a value.

use std::fmt;

use crate::expr::{Expr, FunctionKind, View};
use crate::matrix::Matrix;
use crate::solve::{Root, RootValue};
use crate::spot_check::SpotCheck;

/// What was compared to confirm a result.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CheckMethod {
    /// `ilaplace`: the forward transform of the result minus the image, L{f} − F.
    ForwardTransform,
    /// `laplace`: the inverse transform of the result minus the time function, L⁻¹{F} − f.
    InverseTransform,
    /// `laplace` of derivatives of an unknown function: the rule L{y⁽ⁿ⁾} = sⁿY − Σ sⁿ⁻¹⁻ᵏ y⁽ᵏ⁾(0)
    /// with a known test function put in for y, against the transform of its derivatives.
    DerivativeRule,
    /// `integrate`: the derivative of the antiderivative minus the integrand.
    Derivative,
    /// `solve` and `dsolve`: the solution substituted into the equations (and initial values).
    Substitution,
    /// `linsolve`: A·x − b (and A·v = 0 for the nullspace, y·A = 0 with y·b ≠ 0 for none).
    LinearSystem,
    /// `eig`: det(A − λI) vanishes at each eigenvalue to its multiplicity, the eigenvalues are
    /// distinct and their multiplicities add up to n.
    CharacteristicPolynomial,
    /// `eigenvectors`: A·v − λ·v = 0 for each eigenvector, besides the eigenvalue check.
    EigenvectorEquation,
    /// `expm`: d/dt e^{At} − A·e^{At} = 0 and e^{A·0} = I.
    MatrixExponential,
    /// `fourier`: the transform minus a numeric quadrature of ∫ f(t)·e^{−iωt} dt at sample
    /// frequencies and parameter values.
    Quadrature,
    /// `ifourier`: the forward transform of the result minus the given transform, F{f} − F.
    ForwardFourierTransform,
}

impl CheckMethod {
    /// The relation checked, in words: "L{f} − F", "d/dx ∫f dx − f", …
    pub fn relation(self) -> &'static str {
        match self {
            CheckMethod::ForwardTransform => "L{f} − F",
            CheckMethod::InverseTransform => "L⁻¹{F} − f",
            CheckMethod::DerivativeRule => {
                "the derivative rule on a test function, minus its table transform,"
            }
            CheckMethod::Derivative => "d/dx ∫f dx − f",
            CheckMethod::Substitution => "every equation after substituting the solution",
            CheckMethod::LinearSystem => "A·x − b",
            CheckMethod::CharacteristicPolynomial => "det(A − λI) at each eigenvalue",
            CheckMethod::EigenvectorEquation => "A·v − λ·v for each eigenvector",
            CheckMethod::MatrixExponential => "d/dt e^{At} − A·e^{At} and e^{A·0} − I",
            CheckMethod::Quadrature => "F(ω) − ∫ f(t)·e^{−iωt} dt by quadrature",
            CheckMethod::ForwardFourierTransform => "F{f} − F",
        }
    }
}

/// How a result was confirmed before it was returned (see the module documentation).
#[derive(Clone, Debug, PartialEq)]
pub enum Check {
    /// The residual of `method` reduced exactly to 0.
    Exact {
        /// What was compared.
        method: CheckMethod,
    },
    /// The residual of `method` did not reduce to 0 exactly, but was zero to `tolerance`
    /// (relative to the size of its terms, at least 1) at each of `points` sample points.
    Numeric {
        /// What was compared.
        method: CheckMethod,
        /// How many sample points were evaluated.
        points: usize,
        /// The relative tolerance.
        tolerance: f64,
    },
}

impl Check {
    /// What was compared.
    pub fn method(&self) -> CheckMethod {
        match self {
            Check::Exact { method } | Check::Numeric { method, .. } => *method,
        }
    }

    /// True if the check is exact (no sampling).
    pub fn is_exact(&self) -> bool {
        matches!(self, Check::Exact { .. })
    }

    /// The weaker of two checks of one result: numeric wins over exact (two numeric ones give
    /// the smaller number of points), and the method is `self`'s.
    pub(crate) fn weakest(self, other: Evidence) -> Check {
        match (self, other) {
            (
                Check::Numeric {
                    method,
                    points,
                    tolerance,
                },
                Evidence::Numeric { points: other },
            ) => Check::Numeric {
                method,
                points: points.min(other),
                tolerance,
            },
            (numeric @ Check::Numeric { .. }, Evidence::Exact) => numeric,
            (Check::Exact { method }, Evidence::Numeric { points }) => Check::Numeric {
                method,
                points,
                tolerance: crate::spot_check::TOLERANCE,
            },
            (exact, Evidence::Exact) => exact,
        }
    }

    /// The weaker of two checks of one result (numeric wins over exact); the method is
    /// `self`'s, the sampling the other's when only it sampled.
    pub(crate) fn and(self, other: Check) -> Check {
        match other {
            Check::Exact { .. } => self,
            Check::Numeric { points, .. } => self.weakest(Evidence::Numeric { points }),
        }
    }

    /// The check of `method` backed by `evidence`.
    pub(crate) fn from_evidence(method: CheckMethod, evidence: Evidence) -> Check {
        Check::Exact { method }.weakest(evidence)
    }
}

impl fmt::Display for Check {
    /// A short sentence for prose: "checked: L{f} − F simplifies to 0", or "checked
    /// numerically: … is 0 to 1e-9 at 12 sample points".
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Check::Exact { method } => match method {
                CheckMethod::Derivative => write!(formatter, "checked: d/dx ∫f dx = f exactly"),
                CheckMethod::LinearSystem => write!(formatter, "checked: A·x = b exactly"),
                CheckMethod::Substitution => write!(
                    formatter,
                    "checked: the solution satisfies every equation exactly"
                ),
                CheckMethod::CharacteristicPolynomial => {
                    write!(
                        formatter,
                        "checked: det(A − λI) = 0 exactly for each eigenvalue"
                    )
                }
                CheckMethod::EigenvectorEquation => write!(
                    formatter,
                    "checked: A·v = λ·v and det(A − λI) = 0 exactly for each eigenpair"
                ),
                CheckMethod::MatrixExponential => write!(
                    formatter,
                    "checked: d/dt e^{{At}} = A·e^{{At}} and e^{{A·0}} = I exactly"
                ),
                other => write!(formatter, "checked: {} simplifies to 0", other.relation()),
            },
            Check::Numeric {
                method,
                points,
                tolerance,
            } => write!(
                formatter,
                "checked numerically: {} is 0 to {tolerance:e} at {points} sample points",
                method.relation()
            ),
        }
    }
}

/// A result with the check it passed.
#[derive(Clone, Debug, PartialEq)]
pub struct Verified<T> {
    /// The result.
    pub value: T,
    /// How it was confirmed.
    pub check: Check,
}

impl<T> Verified<T> {
    /// The result without its check.
    pub fn into_value(self) -> T {
        self.value
    }
}

/// `shorter` (an equal form of `computed`) with the check `check` passed on it, unless it
/// does not pass or passes only numerically where `computed` passes exactly: then `computed`
/// with its own check. The transforms and `integrate` return their shortest forms this way.
pub(crate) fn checked_preferring<E>(
    computed: Expr,
    shorter: Expr,
    check: impl Fn(Expr) -> Result<Check, E>,
) -> Result<Verified<Expr>, E> {
    let verified = |value: Expr, check: Check| Verified { value, check };
    let shorter_check = if shorter == computed {
        None
    } else {
        check(shorter).ok()
    };
    match shorter_check {
        Some(passed @ Check::Exact { .. }) => Ok(verified(shorter, passed)),
        // Numeric evidence for the shorter form: the computed form is kept if it is exact.
        Some(numeric) => match check(computed)? {
            exact @ Check::Exact { .. } => Ok(verified(computed, exact)),
            _ => Ok(verified(shorter, numeric)),
        },
        None => Ok(verified(computed, check(computed)?)),
    }
}

/// How strongly a residual was found to be zero.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Evidence {
    /// It reduced to the number 0.
    Exact,
    /// It was zero within tolerance at `points` sample points.
    Numeric {
        /// How many sample points were evaluated.
        points: usize,
    },
}

impl Evidence {
    /// The weaker of two pieces of evidence (of two numeric ones, the smaller number of
    /// points).
    pub(crate) fn and(self, other: Evidence) -> Evidence {
        match (self, other) {
            (Evidence::Numeric { points: first }, Evidence::Numeric { points: second }) => {
                Evidence::Numeric {
                    points: first.min(second),
                }
            }
            (Evidence::Numeric { points }, _) | (_, Evidence::Numeric { points }) => {
                Evidence::Numeric { points }
            }
            _ => Evidence::Exact,
        }
    }
}

/// A residual that is not zero, or could not be decided: why a result was not confirmed.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Mismatch {
    /// What was found, as a sentence fragment ("L{f} − F is 0.024 at s = 7.3").
    pub(crate) detail: String,
    /// False when the residual was neither reduced to a number nor evaluated at any sample
    /// point (e.g. it holds √(−4ω²) for an unrestricted ω): nothing is known to be wrong, the
    /// check just could not decide.
    pub(crate) decided: bool,
}

impl Mismatch {
    pub(crate) fn new(detail: impl Into<String>) -> Mismatch {
        Mismatch {
            detail: detail.into(),
            decided: true,
        }
    }
}

/// The bound on the size of a residual given to the rational normal form; a larger one is
/// only sampled, so that a check never costs much more than the operation it confirms.
const MAX_NORMAL_FORM_SIZE: usize = 4000;

/// Decides that `residual` (the relation of `method`, with `sinh` and `cosh` written as
/// exponentials) is zero: by expansion, then by the
/// rational normal form (for residuals up to [`MAX_NORMAL_FORM_SIZE`] nodes; with the kernels
/// as they are, then with the exponentials of one argument in one base), then by the numeric
/// spot check at a dozen sample points.
pub(crate) fn residual_vanishes(residual: Expr, method: CheckMethod) -> Result<Evidence, Mismatch> {
    let failed =
        |reason: String| Mismatch::new(format!("{} is not 0: {reason}", method.relation()));
    // sinh and cosh as the exponentials they are, so that they cancel against them.
    let expanded = crate::rewrite::hyperbolic_as_exponentials(residual)
        .and_then(Expr::expand)
        .map_err(|error| failed(format!("expanding it failed ({error})")))?;
    if expanded.is_zero() {
        return Ok(Evidence::Exact);
    }
    if let Some(value) = expanded.as_rational() {
        return Err(failed(format!("it is the number {value}")));
    }
    if crate::simplify::expression_size(expanded) <= MAX_NORMAL_FORM_SIZE
        && let Ok(normal_form) = crate::rational_function::cancel(expanded)
    {
        if normal_form.is_zero() {
            return Ok(Evidence::Exact);
        }
        if let Some(value) = normal_form.as_rational() {
            return Err(failed(format!("it is the number {value}")));
        }
        // Exponentials of one argument as powers of one kernel (e^(3t) = (e^t)³), so that a
        // result written with (e^t − 1)³ cancels against e^(3t): an identity over independent
        // kernels stays one after this substitution, so nothing proved before is lost.
        if let Ok(in_one_base) = crate::shortest_form::exponentials_in_one_base(expanded)
            && in_one_base != expanded
            && crate::rational_function::cancel(in_one_base).is_ok_and(|form| form.is_zero())
        {
            return Ok(Evidence::Exact);
        }
    }
    if let Some(kernel) = first_step_kernel(expanded) {
        return step_coefficients_vanish(expanded, kernel, method);
    }
    match expanded.spot_check_zero() {
        SpotCheck::NumericallyZero { points } => Ok(Evidence::Numeric { points }),
        SpotCheck::Nonzero { value, point } => {
            let at: Vec<String> = point
                .iter()
                .map(|(leaf, number)| format!("{} = {number:.6}", leaf.to_input()))
                .collect();
            Err(failed(format!("it is {value:.6e} at {}", at.join(", "))))
        }
        SpotCheck::Undecided => Err(Mismatch {
            decided: false,
            ..failed(
                "it reduced to neither 0 nor a number, and could not be evaluated at any sample point"
                    .to_string(),
            )
        }),
    }
}

/// The first Dirac delta in `value`, or else the first Heaviside step (outermost ones).
fn first_step_kernel(value: Expr) -> Option<Expr> {
    let mut heaviside = None;
    let mut stack = vec![value];
    while let Some(current) = stack.pop() {
        match current.view() {
            View::Function {
                kind: FunctionKind::Dirac,
                ..
            } => return Some(current),
            View::Function {
                kind: FunctionKind::Heaviside,
                ..
            } => {
                heaviside.get_or_insert(current);
            }
            _ => stack.extend(current.children()),
        }
    }
    heaviside
}

/// Decides a residual that holds the Dirac delta or Heaviside step `kernel` coefficient by
/// coefficient: sample points see δ(t − T) only as 0 and H(t − T) perhaps only on one side
/// of T (a time lies in [0.1, 1.1]), so neither may be sampled. The residual is a polynomial
/// Σ cₙ·kernelⁿ; it vanishes if every cₙ does (each decided by [`residual_vanishes`], which
/// splits the next kernel). In the coefficient of δ(a·v + b) itself, v is first set to its
/// support −b/a (g(v)·δ(a·v + b) = g(−b/a)·δ(a·v + b) for a continuous g). A residual that is
/// not a polynomial in the kernel is undecided.
fn step_coefficients_vanish(
    residual: Expr,
    kernel: Expr,
    method: CheckMethod,
) -> Result<Evidence, Mismatch> {
    let failed =
        |reason: String| Mismatch::new(format!("{} is not 0: {reason}", method.relation()));
    let degree = residual
        .degree(kernel)
        .map_err(|error| failed(error.to_string()))?;
    let Some(degree) = degree else {
        return Err(Mismatch {
            decided: false,
            ..failed(format!(
                "it holds {} other than as a polynomial factor, and steps and impulses cannot be sampled",
                kernel.to_input()
            ))
        });
    };
    let mut evidence = Evidence::Exact;
    for power in 0..=degree {
        let mut coefficient = residual
            .coeff(kernel, power)
            .map_err(|error| failed(error.to_string()))?;
        if power == 1
            && first_step_kernel(coefficient).is_none()
            && let Some((variable, support)) = dirac_support(kernel)
        {
            coefficient = coefficient
                .subs(variable, support)
                .map_err(|error| failed(error.to_string()))?;
        }
        evidence =
            evidence.and(
                residual_vanishes(coefficient, method).map_err(|mismatch| Mismatch {
                    detail: format!(
                        "in the coefficient of {}^{power}: {}",
                        kernel.to_input(),
                        mismatch.detail
                    ),
                    decided: mismatch.decided,
                })?,
            );
    }
    Ok(evidence)
}

/// For δ(a·v + b) with a number a ≠ 0 and b free of v: (v, −b/a).
fn dirac_support(kernel: Expr) -> Option<(Expr, Expr)> {
    let View::Function {
        kind: FunctionKind::Dirac,
        args,
    } = kernel.view()
    else {
        return None;
    };
    let argument = args[0].expand().ok()?;
    argument.free_symbols().into_iter().find_map(|variable| {
        if argument.degree(variable).ok()?? != 1 {
            return None;
        }
        let slope = argument.coeff(variable, 1).ok()?;
        if slope.as_rational().is_none_or(|value| value.is_zero()) {
            return None;
        }
        let offset = argument.coeff(variable, 0).ok()?;
        Some((variable, (-offset / slope).expand().ok()?))
    })
}

/// Checks every residual of `method`; the evidence is the weakest found.
pub(crate) fn residuals_vanish(
    residuals: &[Expr],
    method: CheckMethod,
) -> Result<Evidence, Mismatch> {
    let mut evidence = Evidence::Exact;
    for &residual in residuals {
        evidence = evidence.and(residual_vanishes(residual, method)?);
    }
    Ok(evidence)
}

/// Confirms that `antiderivative` is an antiderivative of `integrand` in `variable`.
pub(crate) fn check_antiderivative(
    integrand: Expr,
    antiderivative: Expr,
    variable: Expr,
) -> Result<Check, Mismatch> {
    let derivative = crate::calculus::diff(antiderivative, variable)
        .map_err(|error| Mismatch::new(format!("differentiating the result failed ({error})")))?;
    let method = CheckMethod::Derivative;
    let evidence = residual_vanishes(derivative - integrand, method)?;
    Ok(Check::from_evidence(method, evidence))
}

/// Confirms the eigenvalues of `matrix`: each is a root of p = det(λI − A) of at least its
/// claimed multiplicity m (p⁽ʲ⁾(λ) = 0 for j < m; conjugate pairs with i² = −1; numeric
/// values to a relative 10⁻⁸ of the polynomial's terms), distinct claimed values are shown to
/// differ, and the multiplicities add up to n. Together these make p = Π (λ − λₖ)^{mₖ}: no
/// eigenvalue is missing and none is counted twice.
pub(crate) fn check_eigenvalues(matrix: &Matrix, eigenvalues: &[Root]) -> Result<Check, Mismatch> {
    let method = CheckMethod::CharacteristicPolynomial;
    let coefficients = matrix.charpoly_coefficients().map_err(|error| {
        Mismatch::new(format!("the characteristic polynomial failed ({error})"))
    })?;
    let n = matrix.n_rows();
    let total: u32 = eigenvalues
        .iter()
        .map(|root| {
            if matches!(root.value, RootValue::ConjugatePair { .. }) {
                2 * root.multiplicity
            } else {
                root.multiplicity
            }
        })
        .sum();
    if total as usize != n {
        return Err(Mismatch::new(format!(
            "the multiplicities add up to {total}, not to the size {n}"
        )));
    }
    // det(λI − A) = Σ cₖ λⁿ⁻ᵏ with c₀ = 1 (Berkowitz's coefficients, highest power first).
    let lambda = crate::assume::sym("verify_eigenvalue_lambda");
    let mut terms = Vec::new();
    for (index, coefficient) in coefficients.iter().enumerate() {
        terms.push(*coefficient * lambda.pow((coefficients.len() - 1 - index) as i32));
    }
    let polynomial = crate::ops::try_sum(&terms)
        .map_err(|error| Mismatch::new(format!("building det(λI − A) failed ({error})")))?;
    let of_order = |order: u32| {
        if order == 0 {
            "det(λI − A)".to_string()
        } else {
            format!("the derivative of order {order} of det(λI − A)")
        }
    };
    let mut evidence = Evidence::Exact;
    for root in eigenvalues {
        let multiplicity = root.multiplicity;
        let mut derivative = polynomial;
        let mut derivative_coefficients = coefficients.clone();
        for order in 0..multiplicity {
            if order > 0 {
                derivative = crate::calculus::diff(derivative, lambda)
                    .map_err(|error| Mismatch::new(error.to_string()))?;
                derivative_coefficients = differentiate_coefficients(&derivative_coefficients);
            }
            let at_the = |what: String, mismatch: Mismatch| {
                Mismatch::new(format!(
                    "at {what} (multiplicity {multiplicity}), {}: {}",
                    of_order(order),
                    mismatch.detail
                ))
            };
            match &root.value {
                RootValue::Exact(value) => {
                    let at = derivative
                        .subs(lambda, *value)
                        .map_err(|error| Mismatch::new(error.to_string()))?;
                    let what = format!("the eigenvalue {}", value.to_input());
                    evidence = evidence.and(
                        residual_vanishes(at, method).map_err(|mismatch| at_the(what, mismatch))?,
                    );
                }
                RootValue::ConjugatePair {
                    real_part,
                    imaginary_part,
                } => {
                    let unit = crate::assume::sym("verify_imaginary_unit_i");
                    let point = *real_part + unit * *imaginary_part;
                    let at = derivative
                        .subs(lambda, point)
                        .map_err(|error| Mismatch::new(error.to_string()))?;
                    let (real, imaginary) = complex_parts(at, unit)?;
                    let what = format!(
                        "the eigenvalues {} ± i·{}",
                        real_part.to_input(),
                        imaginary_part.to_input()
                    );
                    for part in [real, imaginary] {
                        evidence = evidence.and(
                            residual_vanishes(part, method)
                                .map_err(|mismatch| at_the(what.clone(), mismatch))?,
                        );
                    }
                }
                RootValue::Numeric { real, imaginary } => {
                    check_numeric_root(&derivative_coefficients, *real, *imaginary).map_err(
                        |mismatch| {
                            at_the(format!("the eigenvalue {real} + {imaginary}i"), mismatch)
                        },
                    )?;
                    evidence = evidence.and(Evidence::Numeric { points: 1 });
                }
            }
        }
    }
    check_distinct_eigenvalues(eigenvalues)?;
    Ok(Check::from_evidence(method, evidence))
}

/// The coefficients of p′ from those of p = Σ cₖ λⁿ⁻ᵏ (highest power first).
fn differentiate_coefficients(coefficients: &[Expr]) -> Vec<Expr> {
    let degree = coefficients.len().saturating_sub(1);
    coefficients
        .iter()
        .take(degree)
        .enumerate()
        .map(|(index, coefficient)| *coefficient * Expr::from((degree - index) as i64))
        .collect()
}

/// Whether an expression is zero, as far as can be shown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Zeroness {
    /// It reduced to 0, or was 0 at every sample point.
    Zero,
    /// It reduced to a non-zero number, or was clearly non-zero at a sample point.
    Nonzero,
    /// Neither could be shown.
    Undecided,
}

/// Decides whether `value` is zero: by expansion and the rational normal form, else by
/// sampling (a clearly non-zero value at one point shows that it is not identically 0).
fn zeroness(value: Expr) -> Zeroness {
    let Ok(expanded) = value.expand() else {
        return Zeroness::Undecided;
    };
    let reduced = crate::rational_function::cancel(expanded).unwrap_or(expanded);
    if reduced.is_zero() || expanded.is_zero() {
        return Zeroness::Zero;
    }
    if reduced.as_rational().is_some() {
        return Zeroness::Nonzero;
    }
    match reduced.spot_check_zero() {
        SpotCheck::NumericallyZero { .. } => Zeroness::Zero,
        SpotCheck::Nonzero { .. } => Zeroness::Nonzero,
        SpotCheck::Undecided => Zeroness::Undecided,
    }
}

/// Shows that no two of the claimed eigenvalues are equal (a value counted twice would let
/// the multiplicities add up to n with an eigenvalue missing), and that the imaginary part of
/// each conjugate pair is not 0.
fn check_distinct_eigenvalues(eigenvalues: &[Root]) -> Result<(), Mismatch> {
    let describe = |value: &RootValue| match value {
        RootValue::Exact(value) => value.to_input(),
        RootValue::ConjugatePair {
            real_part,
            imaginary_part,
        } => format!("{} ± i·{}", real_part.to_input(), imaginary_part.to_input()),
        RootValue::Numeric { real, imaginary } => format!("{real} + {imaginary}i"),
    };
    for root in eigenvalues {
        if let RootValue::ConjugatePair { imaginary_part, .. } = &root.value
            && zeroness(*imaginary_part) != Zeroness::Nonzero
        {
            return Err(Mismatch::new(format!(
                "the imaginary part of the pair {} is not shown to be non-zero",
                describe(&root.value)
            )));
        }
    }
    for (index, left) in eigenvalues.iter().enumerate() {
        for right in &eigenvalues[index + 1..] {
            let differ = eigenvalues_differ(&left.value, &right.value);
            if differ != Zeroness::Nonzero {
                return Err(Mismatch {
                    detail: format!(
                        "the eigenvalues {} and {} are given separately but {}",
                        describe(&left.value),
                        describe(&right.value),
                        if differ == Zeroness::Zero {
                            "are equal"
                        } else {
                            "are not shown to differ"
                        }
                    ),
                    decided: differ == Zeroness::Zero,
                });
            }
        }
    }
    Ok(())
}

/// Whether two claimed eigenvalues differ (`Nonzero`), are equal (`Zero`) or neither is shown.
fn eigenvalues_differ(left: &RootValue, right: &RootValue) -> Zeroness {
    let empty = std::collections::HashMap::new();
    // Two numeric values differ if they are apart by more than 10⁻⁸ of their size.
    let apart = |(a_re, a_im): (f64, f64), (b_re, b_im): (f64, f64)| {
        let scale = a_re.hypot(a_im).max(b_re.hypot(b_im)).max(1.0);
        if (a_re - b_re).hypot(a_im - b_im) > 1e-8 * scale {
            Zeroness::Nonzero
        } else {
            Zeroness::Zero
        }
    };
    // A numeric value against an exact one: a constant is evaluated, a value with symbols
    // is not constant and so differs.
    let numeric_against = |point: (f64, f64), exact: (Expr, Expr)| {
        if exact.0.free_symbols().is_empty() && exact.1.free_symbols().is_empty() {
            match (exact.0.eval_f64(&empty), exact.1.eval_f64(&empty)) {
                (Ok(re), Ok(im)) => apart(point, (re, im.abs())),
                _ => Zeroness::Undecided,
            }
        } else {
            Zeroness::Nonzero
        }
    };
    let either = |first: Zeroness, second: Zeroness| match (first, second) {
        (Zeroness::Nonzero, _) | (_, Zeroness::Nonzero) => Zeroness::Nonzero,
        (Zeroness::Zero, Zeroness::Zero) => Zeroness::Zero,
        _ => Zeroness::Undecided,
    };
    match (left, right) {
        (RootValue::Exact(left), RootValue::Exact(right)) => zeroness(*left - *right),
        (
            RootValue::ConjugatePair {
                real_part: left_real,
                imaginary_part: left_imaginary,
            },
            RootValue::ConjugatePair {
                real_part: right_real,
                imaginary_part: right_imaginary,
            },
        ) => either(
            zeroness(*left_real - *right_real),
            zeroness(*left_imaginary - *right_imaginary),
        ),
        // A member of a pair has a non-zero imaginary part (shown separately), so it differs
        // from a real value.
        (RootValue::Exact(value), RootValue::ConjugatePair { .. })
        | (RootValue::ConjugatePair { .. }, RootValue::Exact(value)) => {
            if crate::sign::is_real(*value) {
                Zeroness::Nonzero
            } else {
                Zeroness::Undecided
            }
        }
        (
            RootValue::Numeric {
                real: a_re,
                imaginary: a_im,
            },
            RootValue::Numeric {
                real: b_re,
                imaginary: b_im,
            },
        ) => apart((*a_re, *a_im), (*b_re, *b_im)),
        (RootValue::Numeric { real, imaginary }, RootValue::Exact(value))
        | (RootValue::Exact(value), RootValue::Numeric { real, imaginary }) => {
            numeric_against((*real, *imaginary), (*value, Expr::zero()))
        }
        (
            RootValue::Numeric { real, imaginary },
            RootValue::ConjugatePair {
                real_part,
                imaginary_part,
            },
        )
        | (
            RootValue::ConjugatePair {
                real_part,
                imaginary_part,
            },
            RootValue::Numeric { real, imaginary },
        ) => numeric_against((*real, imaginary.abs()), (*real_part, *imaginary_part)),
    }
}

/// The relative size of p(z) for the numeric root z = re + i·im of p = Σ cₖ zⁿ⁻ᵏ, against
/// the largest term |cₖ zⁿ⁻ᵏ|; above 10⁻⁸ it is a mismatch.
fn check_numeric_root(coefficients: &[Expr], re: f64, im: f64) -> Result<(), Mismatch> {
    let empty = std::collections::HashMap::new();
    let (mut value_re, mut value_im, mut largest) = (0.0_f64, 0.0_f64, 0.0_f64);
    let modulus = re.hypot(im);
    for (index, coefficient) in coefficients.iter().enumerate() {
        let c = coefficient.eval_f64(&empty).map_err(|error| {
            Mismatch::new(format!(
                "a coefficient of det(λI − A) has no numeric value ({error})"
            ))
        })?;
        // Horner: value = value·z + c.
        let next_re = value_re * re - value_im * im + c;
        let next_im = value_re * im + value_im * re;
        (value_re, value_im) = (next_re, next_im);
        let power = (coefficients.len() - 1 - index) as i32;
        largest = largest.max(c.abs() * modulus.powi(power));
    }
    let size = value_re.hypot(value_im);
    if size <= 1e-8 * largest.max(1.0) {
        Ok(())
    } else {
        Err(Mismatch::new(format!(
            "det(λI − A) is {size:.3e} at the numeric eigenvalue {re} + {im}i"
        )))
    }
}

/// Real and imaginary parts of a polynomial in the symbol `unit` with unit² = −1.
fn complex_parts(value: Expr, unit: Expr) -> Result<(Expr, Expr), Mismatch> {
    let fail = |error: String| {
        Mismatch::new(format!(
            "splitting into real and imaginary parts failed ({error})"
        ))
    };
    let expanded = value.expand().map_err(|error| fail(error.to_string()))?;
    let degree = expanded
        .degree(unit)
        .map_err(|error| fail(error.to_string()))?
        .unwrap_or(0);
    let (mut real, mut imaginary) = (Vec::new(), Vec::new());
    for power in 0..=degree {
        let coefficient = expanded
            .coeff(unit, power)
            .map_err(|error| fail(error.to_string()))?;
        let sign = if (power / 2) % 2 == 0 { 1 } else { -1 };
        if power % 2 == 0 {
            real.push(coefficient * sign);
        } else {
            imaginary.push(coefficient * sign);
        }
    }
    let sum = |parts: &[Expr]| crate::ops::try_sum(parts).map_err(|error| fail(error.to_string()));
    Ok((sum(&real)?, sum(&imaginary)?))
}

/// Confirms eigenvectors: each vector is non-zero and A·v − λ·v = 0.
pub(crate) fn check_eigenvectors(
    matrix: &Matrix,
    eigenvalue: Expr,
    vectors: &[Matrix],
) -> Result<Evidence, Mismatch> {
    let method = CheckMethod::EigenvectorEquation;
    let mut evidence = Evidence::Exact;
    for vector in vectors {
        if vector.is_zero() {
            return Err(Mismatch::new(format!(
                "a zero vector was given as an eigenvector of {}",
                eigenvalue.to_input()
            )));
        }
        let residual = matrix
            .try_mul(vector)
            .and_then(|product| {
                product.try_sub(
                    &vector
                        .try_scale(eigenvalue)
                        .map_err(crate::matrix::MatrixError::from)?,
                )
            })
            .map_err(|error| Mismatch::new(error.to_string()))?;
        evidence = evidence.and(residuals_vanish(residual.entries(), method)?);
    }
    Ok(evidence)
}

/// Confirms that `exponential` is e^{At} for `matrix` = A: d/dt E − A·E = 0 and E(0) = I.
pub(crate) fn check_matrix_exponential(
    matrix: &Matrix,
    exponential: &Matrix,
    t: Expr,
) -> Result<Check, Mismatch> {
    let method = CheckMethod::MatrixExponential;
    let fail = |error: String| Mismatch::new(format!("forming the residuals failed ({error})"));
    if exponential.shape() != matrix.shape() {
        return Err(Mismatch::new(format!(
            "the result is {}×{}, not {}×{}",
            exponential.n_rows(),
            exponential.n_cols(),
            matrix.n_rows(),
            matrix.n_cols()
        )));
    }
    let derivative = exponential
        .diff(t)
        .map_err(|error| fail(error.to_string()))?;
    let product = matrix
        .try_mul(exponential)
        .map_err(|error| fail(error.to_string()))?;
    let equation = derivative
        .try_sub(&product)
        .map_err(|error| fail(error.to_string()))?;
    let at_zero = exponential
        .subs(t, 0)
        .map_err(|error| fail(error.to_string()))?
        .try_sub(&Matrix::identity(matrix.n_rows()))
        .map_err(|error| fail(error.to_string()))?;
    let evidence = residuals_vanish(equation.entries(), method)?
        .and(residuals_vanish(at_zero.entries(), method)?);
    Ok(Check::from_evidence(method, evidence))
}

#[cfg(test)]
#[path = "verify_tests.rs"]
mod tests;
