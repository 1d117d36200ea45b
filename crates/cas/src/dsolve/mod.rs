//! `dsolve`: linear ordinary differential equations with constant coefficients, solved in
//! closed form, with the characteristic roots, a stability verdict and a check by substitution.
//!
//! The method is the textbook one (e.g. Boyce & DiPrima, *Elementary Differential Equations*,
//! ch. 3–4):
//!
//! 1. Write the equation as L(y) = g(t) with L = Σ aₖ dᵏ/dtᵏ; every aₖ must be free of t and
//!    y (constant coefficients), and y may occur only linearly.
//! 2. The characteristic polynomial p(λ) = Σ aₖ λᵏ and its roots (`roots`, which takes the
//!    discriminant's sign from the symbols' assumptions). A real root r of multiplicity m gives
//!    tʲ e^{rt}, j < m; a conjugate pair a ± ib gives tʲ e^{at} cos(bt) and tʲ e^{at} sin(bt):
//!    the general solution is in real form.
//! 3. A particular solution by undetermined coefficients for g made of terms
//!    c·tᵏ·e^{at}·cos(bt) or sin(bt), with the trial multiplied by t^s where s is the
//!    multiplicity of a + ib as a characteristic root (resonance).
//! 4. Coefficients are matched without collecting terms: the residual R = L(y_p) − g lies in
//!    the span V of the functions tʲ e^{at} cos/sin(bt) that occur, which is the solution
//!    space of a constant-coefficient equation of order dim V. So R ≡ 0 exactly when
//!    R⁽ʲ⁾(0) = 0 for j < dim V — linear equations in the unknown coefficients. Initial
//!    conditions are matched the same way.
//!
//! **Invariant:** a returned solution has been substituted back into the equation; the
//! [`OdeCheck`] says whether the residual was proved zero by normal form or only found zero
//! numerically at sample points.

pub(crate) mod classify;
#[cfg(test)]
mod tests;

use crate::assume::sym;
use crate::calculus::{diff, func, func_derivative};
use crate::equation::{Equation, eq};
use crate::error::MathError;
use crate::expr::Expr;
use crate::ops::{cos, exp, sin};
use crate::sign::{SignOutcome, sign_of};
use crate::solve::{PolynomialRoots, RootValue, SolveError, roots, solve};
use crate::spot_check::SpotCheck;

use classify::{ForcingGroup, forcing_groups, linear_operator};

/// Why an equation could not be solved.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DsolveError {
    /// The equation does not contain the unknown function at all.
    #[error("dsolve: the equation does not contain {function} or its derivatives")]
    NoUnknown {
        /// The function, e.g. `y(t)`.
        function: String,
    },
    /// The unknown occurs nonlinearly.
    #[error("dsolve: the equation is nonlinear in {function}: term {term}")]
    Nonlinear {
        /// The function.
        function: String,
        /// The offending term, in input form.
        term: String,
    },
    /// A coefficient depends on t (or on the unknown).
    #[error(
        "dsolve: the coefficient of {derivative} is {coefficient}, which depends on {variable}; only constant coefficients are supported"
    )]
    VariableCoefficient {
        /// The derivative whose coefficient it is.
        derivative: String,
        /// The coefficient.
        coefficient: String,
        /// The independent variable.
        variable: String,
    },
    /// The right-hand side has a term outside polynomials × exponentials × sin/cos.
    #[error(
        "dsolve: the right-hand side term {term} is not of the form c·tᵏ·e^(a·t)·cos(b·t) or sin(b·t)"
    )]
    UnsupportedForcing {
        /// The term.
        term: String,
    },
    /// A characteristic root has no closed form.
    #[error("dsolve: the characteristic polynomial {polynomial} has roots without a closed form")]
    NoClosedForm {
        /// The polynomial.
        polynomial: String,
    },
    /// The sign of a discriminant is not decided by the assumptions.
    #[error(
        "dsolve: whether the characteristic roots of {polynomial} are real or complex depends on the sign of {discriminant}, which the assumptions do not decide; add an assumption (e.g. `.assume(in_open(0, 1))`) or substitute values"
    )]
    UndecidedRoots {
        /// The polynomial.
        polynomial: String,
        /// The discriminant.
        discriminant: String,
    },
    /// An initial condition is given for a derivative order the equation does not have.
    #[error(
        "dsolve: an initial condition for derivative {order} was given, but the equation has order {equation_order} (conditions are for orders 0..{equation_order})"
    )]
    BadInitialCondition {
        /// The order given.
        order: u32,
        /// The equation's order.
        equation_order: u32,
    },
    /// Solving for coefficients or constants failed.
    #[error("dsolve: {0}")]
    Solve(#[from] SolveError),
    /// An expression operation failed.
    #[error("dsolve: {0}")]
    Math(#[from] MathError),
    /// Differentiation failed.
    #[error("dsolve: {0}")]
    Calculus(#[from] crate::calculus::CalculusError),
}

/// How a solution was checked by substitution into the equation.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum OdeCheck {
    /// The residual L(y) − g expands to exactly zero.
    Proved,
    /// The residual did not reduce to zero, but is zero (to rounding) at sample points.
    NumericallyZero {
        /// How many points were checked.
        points: usize,
    },
    /// The residual is not zero: a bug, reported rather than hidden.
    Failed {
        /// The residual, in input form.
        residual: String,
    },
}

/// The stability of the homogeneous equation, from the real parts of its characteristic roots.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stability {
    /// Every root has a negative real part: every solution of L(y) = 0 decays to 0.
    AsymptoticallyStable,
    /// No root has a positive real part, and those on the imaginary axis are simple.
    MarginallyStable,
    /// A root has a positive real part, or a repeated root lies on the imaginary axis.
    Unstable,
    /// The assumptions do not decide the sign of a real part.
    Undecided,
}

/// The solution of `dsolve`.
#[derive(Debug, Clone, PartialEq)]
pub struct OdeSolution {
    /// The equation as given.
    pub equation: Equation,
    /// y(t) = the solution (with constants C₁…Cₙ unless initial conditions fixed them).
    pub solution: Expr,
    /// The general solution of the homogeneous equation, Σ Cᵢ φᵢ(t).
    pub homogeneous: Expr,
    /// A particular solution (0 for a homogeneous equation).
    pub particular: Expr,
    /// The constants C₁…Cₙ that remain in `solution` (empty after initial conditions).
    pub constants: Vec<Expr>,
    /// The characteristic polynomial in `lambda`.
    pub characteristic_polynomial: Expr,
    /// The variable of the characteristic polynomial, λ.
    pub lambda: Expr,
    /// Its roots.
    pub roots: PolynomialRoots,
    /// The stability verdict from the roots.
    pub stability: Stability,
    /// The check by substitution.
    pub check: OdeCheck,
    /// The unknown function, e.g. y(t).
    pub function: Expr,
}

impl OdeSolution {
    /// The solution as an equation y(t) = …, for display.
    pub fn as_equation(&self) -> Equation {
        eq(self.function, self.solution)
    }
}

/// Solves a linear ODE with constant coefficients for the function `name` of `t`: the general
/// solution with constants C₁, C₂, …
pub fn dsolve(equation: &Equation, name: &str, t: Expr) -> Result<OdeSolution, DsolveError> {
    dsolve_with_initial_values(equation, name, t, &[])
}

/// Solves with initial values: `initial[j] = (k, v)` means y⁽ᵏ⁾(0) = v.
pub fn dsolve_with_initial_values(
    equation: &Equation,
    name: &str,
    t: Expr,
    initial: &[(u32, Expr)],
) -> Result<OdeSolution, DsolveError> {
    let function = func(name, t);
    let operator = linear_operator(equation, name, t)?;
    let order = operator.order();
    if let Some(&(bad, _)) = initial
        .iter()
        .find(|(order_given, _)| *order_given >= order)
    {
        return Err(DsolveError::BadInitialCondition {
            order: bad,
            equation_order: order,
        });
    }
    let lambda = sym("lambda");
    let characteristic_polynomial = operator.characteristic_polynomial(lambda)?;
    let characteristic_roots = roots(characteristic_polynomial, lambda)
        .map_err(|error| DsolveError::Solve(SolveError::from(error)))?;
    let basis = homogeneous_basis(&characteristic_roots, t, &characteristic_polynomial)?;
    let n_constants: usize = basis.iter().map(|group| group.factors.len()).sum();
    let constants: Vec<Expr> = (1..=n_constants)
        .map(|index| sym(&format!("C_{index}")))
        .collect();
    let combine_all = |coefficients: &[Expr]| -> Result<Expr, DsolveError> {
        let mut offset = 0;
        let mut parts = Vec::with_capacity(basis.len());
        for group in &basis {
            parts.push(group.combine(&coefficients[offset..offset + group.factors.len()])?);
            offset += group.factors.len();
        }
        Ok(crate::ops::try_sum(&parts)?)
    };
    let homogeneous = combine_all(&constants)?;

    let groups = forcing_groups(operator.forcing, t)?;
    let particular = particular_solution(&operator, &groups, &characteristic_roots, t)?;
    let mut solution = homogeneous + particular;
    let mut remaining_constants = constants.clone();
    if !initial.is_empty() {
        let general = (homogeneous + particular).expand()?;
        let mut conditions = Vec::with_capacity(initial.len());
        for (derivative_order, value) in initial {
            let derivative = derivative_n(general, t, *derivative_order)?;
            conditions.push(eq(derivative.subs(t, 0)?.expand()?, *value));
        }
        let outcome = solve(&conditions, &constants)?;
        let values = match outcome.unique_values() {
            Some(values) => values,
            None => outcome.parametric_values().unwrap_or_default(),
        };
        let constant_values: Vec<Expr> = constants
            .iter()
            .map(|constant| {
                values
                    .iter()
                    .find(|(unknown, _)| unknown == constant)
                    .map_or(Ok(*constant), |(_, value)| value.expand())
            })
            .collect::<Result<_, _>>()?;
        solution = combine_all(&constant_values)? + particular;
        remaining_constants.retain(|constant| solution.has(*constant));
    }
    let check = check_by_substitution(&operator, solution, t)?;
    let stability = stability_of(&characteristic_roots.roots);
    Ok(OdeSolution {
        equation: *equation,
        solution,
        homogeneous,
        particular,
        constants: remaining_constants,
        characteristic_polynomial,
        lambda,
        roots: characteristic_roots,
        stability,
        check,
        function,
    })
}

fn derivative_n(expression: Expr, t: Expr, order: u32) -> Result<Expr, DsolveError> {
    let mut result = expression;
    for _ in 0..order {
        result = diff(result, t)?;
    }
    Ok(result)
}

/// The fundamental solutions sharing one envelope tʲ e^{at}: e.g. cos(bt) and sin(bt) for a
/// conjugate pair, or just 1 for a real root. Keeping them together prints the solution as
/// e^{at}(C₁ cos bt + C₂ sin bt), the form a person writes.
struct BasisGroup {
    envelope: Expr,
    factors: Vec<Expr>,
}

impl BasisGroup {
    /// envelope · Σ coefficientᵢ · factorᵢ.
    fn combine(&self, coefficients: &[Expr]) -> Result<Expr, DsolveError> {
        let terms: Vec<Expr> = coefficients
            .iter()
            .zip(&self.factors)
            .map(|(coefficient, factor)| *coefficient * *factor)
            .collect();
        Ok(self.envelope * crate::ops::try_sum(&terms)?)
    }
}

/// tʲ e^{rt} for real roots, tʲ e^{at} cos(bt) and sin(bt) for conjugate pairs.
fn homogeneous_basis(
    characteristic_roots: &PolynomialRoots,
    t: Expr,
    polynomial: &Expr,
) -> Result<Vec<BasisGroup>, DsolveError> {
    let mut basis = Vec::new();
    for root in &characteristic_roots.roots {
        for power in 0..root.multiplicity {
            let t_power = t.pow(power as i32);
            match &root.value {
                RootValue::Exact(value) => {
                    if !crate::sign::is_real(*value) {
                        return Err(undecided(polynomial, *value));
                    }
                    basis.push(BasisGroup {
                        envelope: t_power * exp(*value * t),
                        factors: vec![Expr::from(1)],
                    });
                }
                RootValue::ConjugatePair {
                    real_part,
                    imaginary_part,
                } => {
                    basis.push(BasisGroup {
                        envelope: t_power * exp(*real_part * t),
                        factors: vec![cos(*imaginary_part * t), sin(*imaginary_part * t)],
                    });
                }
                RootValue::Numeric { .. } => {
                    return Err(DsolveError::NoClosedForm {
                        polynomial: polynomial.to_input(),
                    });
                }
            }
        }
    }
    Ok(basis)
}

fn undecided(polynomial: &Expr, root: Expr) -> DsolveError {
    let discriminant = root
        .free_symbols()
        .first()
        .map(|_| root.to_input())
        .unwrap_or_else(|| root.to_input());
    DsolveError::UndecidedRoots {
        polynomial: polynomial.to_input(),
        discriminant,
    }
}

/// Multiplicity of a + ib as a characteristic root (0 if it is not one).
fn root_multiplicity(
    characteristic_roots: &PolynomialRoots,
    real: Expr,
    imaginary: Expr,
) -> Result<u32, DsolveError> {
    let is_zero = |value: Expr| -> Result<bool, DsolveError> { Ok(value.expand()?.is_zero()) };
    for root in &characteristic_roots.roots {
        let matches = match &root.value {
            RootValue::Exact(value) => imaginary.is_zero() && is_zero(*value - real)?,
            RootValue::ConjugatePair {
                real_part,
                imaginary_part,
            } => {
                !imaginary.is_zero()
                    && is_zero(*real_part - real)?
                    && (is_zero(*imaginary_part - imaginary)?
                        || is_zero(*imaginary_part + imaginary)?)
            }
            RootValue::Numeric { .. } => false,
        };
        if matches {
            return Ok(root.multiplicity);
        }
    }
    Ok(0)
}

/// Undetermined coefficients, matched through derivatives at t = 0 (step 4 of the module doc).
fn particular_solution(
    operator: &classify::LinearOperator,
    groups: &[ForcingGroup],
    characteristic_roots: &PolynomialRoots,
    t: Expr,
) -> Result<Expr, DsolveError> {
    if groups.is_empty() {
        return Ok(Expr::from(0));
    }
    let mut unknowns = Vec::new();
    let mut trial_terms = Vec::new();
    let mut dimension = 0usize;
    for group in groups {
        let shift = root_multiplicity(
            characteristic_roots,
            group.exponential_rate,
            group.frequency,
        )?;
        let envelope = exp(group.exponential_rate * t);
        let oscillating = !group.frequency.is_zero();
        for power in 0..=group.max_power {
            let t_power = t.pow((power + shift) as i32);
            let cosine_coefficient = sym(&format!("A_{}", unknowns.len() + 1));
            unknowns.push(cosine_coefficient);
            if oscillating {
                let sine_coefficient = sym(&format!("A_{}", unknowns.len() + 1));
                unknowns.push(sine_coefficient);
                trial_terms.push(
                    t_power
                        * envelope
                        * (cosine_coefficient * cos(group.frequency * t)
                            + sine_coefficient * sin(group.frequency * t)),
                );
            } else {
                trial_terms.push(t_power * envelope * cosine_coefficient);
            }
        }
        let functions_per_power = if oscillating { 2 } else { 1 };
        dimension += (group.max_power as usize + shift as usize + 1) * functions_per_power;
    }
    let trial = crate::ops::try_sum(&trial_terms)?;
    let residual = operator.apply(trial, t)? - operator.forcing;
    let mut conditions = Vec::with_capacity(dimension);
    let mut derivative = residual;
    for index in 0..dimension {
        if index > 0 {
            derivative = diff(derivative, t)?;
        }
        conditions.push(eq(derivative.subs(t, 0)?.expand()?, 0));
    }
    let outcome = solve(&conditions, &unknowns)?;
    let values = outcome.unique_values().ok_or_else(|| {
        DsolveError::Solve(SolveError::NotAnUnknown {
            unknown: "the particular solution's coefficients are not determined".to_string(),
        })
    })?;
    Ok(trial.subs_many(&values)?.expand()?)
}

fn check_by_substitution(
    operator: &classify::LinearOperator,
    solution: Expr,
    t: Expr,
) -> Result<OdeCheck, DsolveError> {
    let residual = (operator.apply(solution, t)? - operator.forcing).expand()?;
    if residual.is_zero() {
        return Ok(OdeCheck::Proved);
    }
    Ok(match residual.spot_check_zero() {
        SpotCheck::NumericallyZero { points } => OdeCheck::NumericallyZero { points },
        _ => OdeCheck::Failed {
            residual: residual.to_input(),
        },
    })
}

/// The stability verdict from characteristic roots (or eigenvalues): the signs of their real
/// parts, taken from the assumptions.
pub(crate) fn stability_of(characteristic_roots: &[crate::solve::Root]) -> Stability {
    let mut verdict = Stability::AsymptoticallyStable;
    for root in characteristic_roots {
        let real_part_sign = match &root.value {
            RootValue::Exact(value) => sign_of(*value),
            RootValue::ConjugatePair { real_part, .. } => sign_of(*real_part),
            RootValue::Numeric { real, .. } => {
                if *real < 0.0 {
                    SignOutcome::Negative
                } else if *real > 0.0 {
                    SignOutcome::Positive
                } else {
                    SignOutcome::Zero
                }
            }
        };
        match real_part_sign {
            SignOutcome::Negative => {}
            SignOutcome::Zero if root.multiplicity == 1 => {
                if verdict == Stability::AsymptoticallyStable {
                    verdict = Stability::MarginallyStable;
                }
            }
            SignOutcome::Zero | SignOutcome::Positive => return Stability::Unstable,
            SignOutcome::Nonpositive | SignOutcome::Nonnegative | SignOutcome::Unknown => {
                if verdict != Stability::Unstable {
                    verdict = Stability::Undecided;
                }
            }
        }
    }
    verdict
}

/// The unknown function's k-th derivative y⁽ᵏ⁾(t).
pub(crate) fn derivative_of_unknown(name: &str, order: u32, t: Expr) -> Expr {
    if order == 0 {
        func(name, t)
    } else {
        func_derivative(name, order, t)
    }
}
