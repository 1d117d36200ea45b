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
//! 5. When the assumptions do not decide the sign of the discriminant D of the characteristic
//!    polynomial's quadratic factor, `dsolve` says so (an error naming D) and [`dsolve_cases`]
//!    solves each case: D > 0 with the two real exponentials, D = 0 with the double root
//!    (checked by showing that D divides the residual's numerator), D < 0 in real
//!    oscillating form.
//!
//! **Invariant:** a returned solution has been substituted back into the equation and its
//! initial values; the [`OdeCheck`] says whether the residuals were proved zero by normal form
//! or only found zero numerically at sample points, and a solution that fails is
//! [`DsolveError::Unverified`], never returned. The solution is returned in its shortest form
//! (`shortest_form.rs`) when that form passes the same check (exactly, if the computed form
//! does).

mod classified;
#[cfg(test)]
mod classified_tests;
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
use crate::solve::{PolynomialRoots, Root, RootValue, SolveError, roots, solve};
use crate::verify::{Check, CheckMethod};

use classify::{ForcingGroup, forcing_groups, linear_operator};

pub use classified::{
    ClassifiedOdeSolution, InitialValues, OdeClass, OdeSolutionForm, dsolve_classified,
};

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
        "dsolve: the coefficient of {derivative} is {coefficient}, which depends on {variable}; only constant coefficients are supported here (`dsolve_classified` solves first-order and Euler–Cauchy equations)"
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
        "dsolve: whether the characteristic roots of {polynomial} are real or complex depends on the sign of {discriminant}, which the assumptions do not decide; `dsolve_cases` gives the solution in each case, or add an assumption (e.g. `.assume(in_open(0, 1))`) or substitute values"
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
    /// The equation is outside every class `dsolve_classified` solves.
    #[error("dsolve: {equation} is not solved: {reason}")]
    Unclassified {
        /// The equation, in input form.
        equation: String,
        /// Why no class applies.
        reason: String,
    },
    /// An integral the method needs is not found by `integrate`.
    #[error(
        "dsolve: the method needs the integral of {integrand} with respect to {variable}, which has no closed form here ({reason})"
    )]
    Integral {
        /// The integrand, in input form.
        integrand: String,
        /// The variable of integration.
        variable: String,
        /// Why `integrate` declined it.
        reason: String,
    },
    /// The initial values are given where the solution is not defined.
    #[error("dsolve: initial values cannot be given at t = {point}: {reason}")]
    SingularInitialPoint {
        /// The point, in input form.
        point: String,
        /// Why.
        reason: String,
    },
    /// No branch of the solution passes through the initial value.
    #[error("dsolve: none of the solutions {branches} takes the value {value} at t = {point}")]
    NoBranchThroughInitialValue {
        /// The point t₀.
        point: String,
        /// The value y(t₀).
        value: String,
        /// The branches tried, in input form.
        branches: String,
    },
    /// A rational normal form failed.
    #[error("dsolve: {0}")]
    Simplify(#[from] crate::kernels::SimplifyError),
    /// Solving for coefficients or constants failed.
    #[error("dsolve: {0}")]
    Solve(#[from] SolveError),
    /// An expression operation failed.
    #[error("dsolve: {0}")]
    Math(#[from] MathError),
    /// Differentiation failed.
    #[error("dsolve: {0}")]
    Calculus(#[from] crate::calculus::CalculusError),
    /// The solution did not pass its check by substitution into the equation and the initial
    /// values: a fault of the engine, reported instead of a doubtful answer.
    #[error("{operation}: the result could not be confirmed, so none is given: {detail}")]
    Unverified {
        /// The operation, `dsolve`.
        operation: &'static str,
        /// What the check found.
        detail: String,
    },
}

/// How a solution was checked by substitution into the equation and its initial values
/// ([`OdeCheck::to_check`] gives the shared [`Check`]). A solution returned by the public
/// functions never carries `Failed`: that is [`DsolveError::Unverified`] instead.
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
        /// The residual L(y) − g, or y⁽ᵏ⁾(0) − v of an initial value, in input form.
        residual: String,
    },
}

impl OdeCheck {
    /// The shared [`Check`] of a check that passed, `None` for [`OdeCheck::Failed`] (which
    /// the public functions never return: a failed check is [`DsolveError::Unverified`]).
    pub fn to_check(&self) -> Option<Check> {
        let method = CheckMethod::Substitution;
        match self {
            OdeCheck::Proved => Some(Check::Exact { method }),
            OdeCheck::NumericallyZero { points } => Some(Check::Numeric {
                method,
                points: *points,
                tolerance: crate::spot_check::TOLERANCE,
            }),
            OdeCheck::Failed { .. } => None,
        }
    }
}

/// A solution whose check failed is an error, never a value.
fn confirmed(solution: &OdeSolution) -> Result<(), DsolveError> {
    match &solution.check {
        OdeCheck::Failed { residual } => Err(DsolveError::Unverified {
            operation: "dsolve",
            detail: format!(
                "substituted into the equation or its initial values, the solution leaves the residual {residual}"
            ),
        }),
        _ => Ok(()),
    }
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

impl std::fmt::Display for Stability {
    /// The verdict in words, for prose: "asymptotically stable", "marginally stable",
    /// "unstable", or "undecided by the assumptions".
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        formatter.write_str(match self {
            Stability::AsymptoticallyStable => "asymptotically stable",
            Stability::MarginallyStable => "marginally stable",
            Stability::Unstable => "unstable",
            Stability::Undecided => "undecided by the assumptions",
        })
    }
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
///
/// When the assumptions do not decide whether the characteristic roots are real or complex,
/// this is [`DsolveError::UndecidedRoots`]; [`dsolve_cases`] gives the solution in each case.
pub fn dsolve_with_initial_values(
    equation: &Equation,
    name: &str,
    t: Expr,
    initial: &[(u32, Expr)],
) -> Result<OdeSolution, DsolveError> {
    let prepared = Prepared::new(equation, name, t, initial)?;
    let undecided_roots = prepared.undecided_roots();
    if let Some(root) = undecided_roots.first() {
        // Name the discriminant when there is one, else the root that may be non-real.
        let undecided_value = prepared
            .undecided_quadratic(&undecided_roots)?
            .map_or(*root, |quadratic| quadratic.discriminant);
        return Err(undecided(
            &prepared.characteristic_polynomial,
            undecided_value,
        ));
    }
    let solution = prepared.solve_with_roots(prepared.characteristic_roots.clone(), initial)?;
    confirmed(&solution)?;
    Ok(solution)
}

/// Like [`dsolve_with_initial_values`], but when the sign of the discriminant of the
/// characteristic polynomial's quadratic factor is not decided by the assumptions, the answer
/// is the list of cases instead of an error: discriminant > 0 (two real exponentials),
/// = 0 (a repeated root) and < 0 (the oscillating real form), each with its own solution,
/// verified by substitution (the repeated-root case under its condition: the residual is shown
/// to be a multiple of the discriminant).
///
/// ```
/// use symlab_cas::{DsolveOutcome, dsolve_cases, eq, func, func_derivative, real, sym, time};
/// let t = time();
/// let alpha = sym("alpha").assume(real());
/// let ode = eq(func_derivative("y", 2, t) + 2 * alpha * func_derivative("y", 1, t) + func("y", t), 0);
/// let DsolveOutcome::Cases(cases) = dsolve_cases(&ode, "y", t, &[]).unwrap() else { panic!() };
/// assert_eq!(cases.discriminant, alpha.pow(2) - 1);
/// assert_eq!(cases.cases.len(), 3);
/// ```
pub fn dsolve_cases(
    equation: &Equation,
    name: &str,
    t: Expr,
    initial: &[(u32, Expr)],
) -> Result<DsolveOutcome, DsolveError> {
    let prepared = Prepared::new(equation, name, t, initial)?;
    let undecided_roots = prepared.undecided_roots();
    if undecided_roots.is_empty() {
        let solution = prepared.solve_with_roots(prepared.characteristic_roots.clone(), initial)?;
        confirmed(&solution)?;
        return Ok(DsolveOutcome::Solved(solution));
    }
    let Some(quadratic) = prepared.undecided_quadratic(&undecided_roots)? else {
        return Err(undecided(
            &prepared.characteristic_polynomial,
            undecided_roots[0],
        ));
    };
    let with_roots = |replacement: Vec<Root>| -> PolynomialRoots {
        let mut case_roots: Vec<Root> = prepared
            .characteristic_roots
            .roots
            .iter()
            .filter(|root| {
                !matches!(&root.value, RootValue::Exact(value) if undecided_roots.contains(value))
            })
            .cloned()
            .collect();
        case_roots.extend(replacement);
        PolynomialRoots {
            degree: prepared.characteristic_roots.degree,
            roots: case_roots,
        }
    };
    let mut cases = Vec::with_capacity(3);
    // Discriminant > 0: the roots as `roots` gives them, vertex ± √D/(2a), are real.
    let distinct = prepared.solve_with_roots(prepared.characteristic_roots.clone(), initial)?;
    cases.push(OdeCase {
        condition: DiscriminantSign::Positive,
        solution: distinct,
    });
    // Discriminant = 0: the vertex twice. The residual vanishes only where D = 0.
    let mut repeated = prepared.solve_with_roots(
        with_roots(vec![Root {
            value: RootValue::Exact(quadratic.vertex),
            multiplicity: 2,
        }]),
        initial,
    )?;
    repeated.check = check_under_vanishing(
        &prepared.operator,
        repeated.solution,
        t,
        quadratic.discriminant,
    )?;
    cases.push(OdeCase {
        condition: DiscriminantSign::Zero,
        solution: repeated,
    });
    // Discriminant < 0: the pair vertex ± i·√(−D)/(2a).
    let oscillating = prepared.solve_with_roots(
        with_roots(vec![Root {
            value: RootValue::ConjugatePair {
                real_part: quadratic.vertex,
                imaginary_part: quadratic.imaginary_part,
            },
            multiplicity: 1,
        }]),
        initial,
    )?;
    cases.push(OdeCase {
        condition: DiscriminantSign::Negative,
        solution: oscillating,
    });
    for case in &cases {
        confirmed(&case.solution)?;
    }
    Ok(DsolveOutcome::Cases(OdeCases {
        equation: *equation,
        function: prepared.function,
        discriminant: quadratic.discriminant,
        cases,
    }))
}

/// What `dsolve_cases` returns: one solution, or one per sign of a discriminant.
#[derive(Debug, Clone, PartialEq)]
pub enum DsolveOutcome {
    /// The assumptions decide the roots: one solution.
    Solved(OdeSolution),
    /// The sign of a discriminant is not decided: the solution in each case.
    Cases(OdeCases),
}

/// The solutions of one equation, case by case on the sign of a discriminant.
#[derive(Debug, Clone, PartialEq)]
pub struct OdeCases {
    /// The equation as given.
    pub equation: Equation,
    /// The unknown function, e.g. y(t).
    pub function: Expr,
    /// The discriminant b² − 4ac of the characteristic polynomial's quadratic factor
    /// aλ² + bλ + c, divided by its positive numeric content (so its sign is the
    /// discriminant's): e.g. α² − 2 for ½λ² + 2αλ + 4.
    pub discriminant: Expr,
    /// The cases, in the order discriminant > 0, = 0, < 0.
    pub cases: Vec<OdeCase>,
}

/// One case of [`OdeCases`].
#[derive(Debug, Clone, PartialEq)]
pub struct OdeCase {
    /// The sign of the discriminant in this case.
    pub condition: DiscriminantSign,
    /// The solution in this case (its `check` says how it was verified).
    pub solution: OdeSolution,
}

impl OdeCase {
    /// What the roots are in this case, in words.
    pub fn description(&self) -> &'static str {
        match self.condition {
            DiscriminantSign::Positive => "two distinct real roots",
            DiscriminantSign::Zero => "a repeated real root",
            DiscriminantSign::Negative => "a complex-conjugate pair",
        }
    }
}

/// The sign a case assumes for the discriminant.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DiscriminantSign {
    /// Discriminant > 0.
    Positive,
    /// Discriminant = 0.
    Zero,
    /// Discriminant < 0.
    Negative,
}

impl DiscriminantSign {
    /// The relation to 0: `>`, `=` or `<`.
    pub fn relation(self) -> &'static str {
        match self {
            DiscriminantSign::Positive => ">",
            DiscriminantSign::Zero => "=",
            DiscriminantSign::Negative => "<",
        }
    }
}

/// The quadratic factor aλ² + bλ + c whose discriminant's sign is undecided.
struct UndecidedQuadratic {
    /// b² − 4ac over its numeric content.
    discriminant: Expr,
    /// −b/(2a).
    vertex: Expr,
    /// √(4ac − b²)/(2a), the imaginary part when the discriminant is negative.
    imaginary_part: Expr,
}

/// The equation read as L(y) = g, with its characteristic polynomial and roots.
struct Prepared {
    function: Expr,
    operator: classify::LinearOperator,
    t: Expr,
    lambda: Expr,
    characteristic_polynomial: Expr,
    characteristic_roots: PolynomialRoots,
    equation: Equation,
}

impl Prepared {
    fn new(
        equation: &Equation,
        name: &str,
        t: Expr,
        initial: &[(u32, Expr)],
    ) -> Result<Prepared, DsolveError> {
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
        Ok(Prepared {
            function,
            operator,
            t,
            lambda,
            characteristic_polynomial,
            characteristic_roots,
            equation: *equation,
        })
    }

    /// The exact roots not known to be real (the square root of an undecided discriminant).
    fn undecided_roots(&self) -> Vec<Expr> {
        self.characteristic_roots
            .roots
            .iter()
            .filter_map(|root| match &root.value {
                RootValue::Exact(value) if !crate::sign::is_real(*value) => Some(*value),
                _ => None,
            })
            .collect()
    }

    /// The quadratic factor behind two undecided roots: the characteristic polynomial is
    /// λᵏ·(aλ² + bλ + c), the only shape `roots` leaves undecided. `None` otherwise.
    fn undecided_quadratic(
        &self,
        undecided_roots: &[Expr],
    ) -> Result<Option<UndecidedQuadratic>, DsolveError> {
        if undecided_roots.len() != 2 {
            return Ok(None);
        }
        let coefficients = &self.operator.coefficients;
        let lowest = coefficients
            .iter()
            .position(|coefficient| !coefficient.is_zero())
            .unwrap_or(0);
        let [c, b, a] = coefficients[lowest..] else {
            return Ok(None);
        };
        let full = (b * b - 4 * a * c).expand()?;
        let content = crate::matrix::elimination::numeric_content(full);
        let (discriminant, content) = if content.is_zero() {
            (full, Expr::from(1))
        } else {
            let content = Expr::rational(content);
            ((full / content).expand()?, content)
        };
        let vertex = (-b / (2 * a)).expand()?;
        let imaginary_part =
            crate::ops::sqrt(content) * crate::ops::sqrt((-discriminant).expand()?) / (2 * a);
        Ok(Some(UndecidedQuadratic {
            discriminant,
            vertex,
            imaginary_part,
        }))
    }

    /// The general (or, with `initial`, the particular) solution built on `characteristic_roots`.
    fn solve_with_roots(
        &self,
        characteristic_roots: PolynomialRoots,
        initial: &[(u32, Expr)],
    ) -> Result<OdeSolution, DsolveError> {
        let t = self.t;
        let operator = &self.operator;
        let characteristic_polynomial = self.characteristic_polynomial;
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
        let particular = particular_solution(operator, &groups, &characteristic_roots, t)?;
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
        let (solution, check) = checked_in_shortest_form(solution, |candidate| {
            let check = check_by_substitution(operator, candidate, t)?;
            check_initial_values(check, candidate, t, initial)
        })?;
        let stability = stability_of(&characteristic_roots.roots);
        Ok(OdeSolution {
            equation: self.equation,
            solution,
            homogeneous,
            particular,
            constants: remaining_constants,
            characteristic_polynomial,
            lambda: self.lambda,
            roots: characteristic_roots,
            stability,
            check,
            function: self.function,
        })
    }
}

/// `computed` in its [`shortest_form`](crate::shortest_form::shortest_form) with the check
/// `check` gives it; the computed form with its own check if the shorter form cannot be found
/// or does not pass.
fn checked_in_shortest_form(
    computed: Expr,
    check: impl Fn(Expr) -> Result<OdeCheck, DsolveError>,
) -> Result<(Expr, OdeCheck), DsolveError> {
    let Ok(shorter) = crate::shortest_form::shortest_form(computed) else {
        return Ok((computed, check(computed)?));
    };
    let shorter_check = if shorter == computed {
        None
    } else {
        check(shorter)
            .ok()
            .filter(|passed| !matches!(passed, OdeCheck::Failed { .. }))
    };
    match shorter_check {
        Some(OdeCheck::Proved) => Ok((shorter, OdeCheck::Proved)),
        // Numeric evidence for the shorter form: the computed form is kept if it is proved.
        Some(numeric) => match check(computed)? {
            OdeCheck::Proved => Ok((computed, OdeCheck::Proved)),
            _ => Ok((shorter, numeric)),
        },
        None => Ok((computed, check(computed)?)),
    }
}

/// The check of a solution that holds only where `discriminant` = 0: the residual
/// L(y) − g, over a common denominator, has a numerator that `discriminant` divides exactly
/// (so it is zero wherever the discriminant is, and the denominator is not).
fn check_under_vanishing(
    operator: &classify::LinearOperator,
    solution: Expr,
    t: Expr,
    discriminant: Expr,
) -> Result<OdeCheck, DsolveError> {
    let residual = (operator.apply(solution, t)? - operator.forcing).expand()?;
    if residual.is_zero() {
        return Ok(OdeCheck::Proved);
    }
    let failed = || OdeCheck::Failed {
        residual: residual.to_input(),
    };
    let Ok(numerator) = crate::rational_function::numer(residual) else {
        return Ok(failed());
    };
    let Ok(quotient) = crate::rational_function::cancel(numerator / discriminant) else {
        return Ok(failed());
    };
    let (_, remaining_denominator) = quotient.numer_denom();
    Ok(if remaining_denominator.is_number() {
        OdeCheck::Proved
    } else {
        failed()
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
        match &root.value {
            // A root not known to be real (an undecided discriminant) is rejected or split
            // into cases by the callers; here it is the case "discriminant > 0". A repeated
            // real root is one group, e^{rt}(C₁ + C₂t + …).
            RootValue::Exact(value) => basis.push(BasisGroup {
                envelope: exp(*value * t),
                factors: (0..root.multiplicity)
                    .map(|power| t.pow(power as i32))
                    .collect(),
            }),
            RootValue::ConjugatePair {
                real_part,
                imaginary_part,
            } => {
                for power in 0..root.multiplicity {
                    basis.push(BasisGroup {
                        envelope: t.pow(power as i32) * exp(*real_part * t),
                        factors: vec![cos(*imaginary_part * t), sin(*imaginary_part * t)],
                    });
                }
            }
            RootValue::Numeric { .. } => {
                return Err(DsolveError::NoClosedForm {
                    polynomial: polynomial.to_input(),
                });
            }
        }
    }
    Ok(basis)
}

/// The error for a sign the assumptions leave open: `value` is the discriminant (or a root
/// that may be non-real).
fn undecided(polynomial: &Expr, value: Expr) -> DsolveError {
    DsolveError::UndecidedRoots {
        polynomial: polynomial.to_input(),
        discriminant: value.to_input(),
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

/// `check` (of the equation) joined with the check of the initial values y⁽ᵏ⁾(0) = v.
fn check_initial_values(
    mut check: OdeCheck,
    solution: Expr,
    t: Expr,
    initial: &[(u32, Expr)],
) -> Result<OdeCheck, DsolveError> {
    for (derivative_order, value) in initial {
        if matches!(check, OdeCheck::Failed { .. }) {
            break;
        }
        let residual =
            (derivative_n(solution, t, *derivative_order)?.subs(t, 0)? - *value).expand()?;
        match crate::verify::residual_vanishes(residual, CheckMethod::Substitution) {
            Ok(crate::verify::Evidence::Exact) => {}
            Ok(crate::verify::Evidence::Numeric { points }) => {
                check = match check {
                    OdeCheck::NumericallyZero { points: earlier } => OdeCheck::NumericallyZero {
                        points: earlier.min(points),
                    },
                    _ => OdeCheck::NumericallyZero { points },
                };
            }
            Err(_) => {
                check = OdeCheck::Failed {
                    residual: residual.to_input(),
                }
            }
        }
    }
    Ok(check)
}

fn check_by_substitution(
    operator: &classify::LinearOperator,
    solution: Expr,
    t: Expr,
) -> Result<OdeCheck, DsolveError> {
    let residual = (operator.apply(solution, t)? - operator.forcing).expand()?;
    // The shared zero test: expansion, then the rational normal form (which sees the
    // coefficient of each exponential cancel, where a square root such as √(α² − 1) is
    // defined at too few sample points), then sampling.
    Ok(
        match crate::verify::residual_vanishes(residual, CheckMethod::Substitution) {
            Ok(crate::verify::Evidence::Exact) => OdeCheck::Proved,
            Ok(crate::verify::Evidence::Numeric { points }) => OdeCheck::NumericallyZero { points },
            Err(_) => OdeCheck::Failed {
                residual: residual.to_input(),
            },
        },
    )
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
