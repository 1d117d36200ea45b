//! `dsolve_classified`: an ordinary differential equation solved by its class, with initial
//! values at any point t₀.
//!
//! The classes are tried in this order (Boyce & DiPrima, *Elementary Differential Equations*,
//! §2.1–2.6 and §5.4):
//!
//! 1. Linear with constant coefficients: the route of [`super::dsolve`], unchanged.
//! 2. First order, written y' = f(t, y) (the equation must be linear in y'):
//!    - linear, f = −p(t)·y + q(t): integrating factor μ = e^{∫p}, y = (∫μq + C)/μ;
//!    - Bernoulli, f = a(t)·y + b(t)·yⁿ (n ≠ 0, 1): v = y^{1−n} is linear,
//!      v' = (1−n)(a·v + b);
//!    - separable, f = g(t)·h(y) (the factors of `factor(f)` split by variable):
//!      ∫dy/h = ∫g dt + C, solved for y where the left side can be inverted (logarithms are
//!      exponentiated, so |y| never appears and the constant takes every sign);
//!    - exact, M + N·y' = 0 with ∂M/∂y = ∂N/∂t: the potential F with F_t = M, F_y = N, and
//!      F(t, y) = C.
//! 3. Second order Euler–Cauchy, t²y'' + β·t·y' + γ·y = g(t) (after dividing by the leading
//!    coefficient): t = eˣ turns it into u'' + (β − 1)u' + γu = g(eˣ), solved by the
//!    constant-coefficient route and mapped back with x = log t (so the solutions hold for
//!    t > 0: tʳ, tʳ·log t, t^a·cos(b·log t)).
//!
//! Integrals come from [`crate::integrate()`]; an integrand it declines (and that is not of
//! the form c·u'(t)·e^{u(t)}) is a [`DsolveError::Integral`] naming it.
//!
//! **Invariant:** every explicit solution returned has been substituted into the equation and
//! into the initial values, and its [`OdeCheck`] says how the residual was found zero. An
//! implicit solution F(t, y) = C is returned only when no explicit form was found and
//! ∂F/∂t, ∂F/∂y were shown to be the equation's M and N (so F is constant along every
//! solution), and F(t₀, y₀) = C holds.

use num_traits::ToPrimitive;

use crate::assume::sym;
use crate::calculus::{diff, func, func_derivative};
use crate::equation::{Equation, eq};
use crate::expr::{Expr, FunctionKind, View};
use crate::laplace::terms::terms_of;
use crate::ops::{atan, exp, log, tan, try_product, try_sum};
use crate::rational_function::{cancel, factor, numer, together};
use crate::simplify::{ZeroTest, is_zero};
use crate::solve::{RootValue, roots, solve};

use super::classify::{self, MAX_ORDER};
use super::{DsolveError, OdeCheck, derivative_of_unknown, dsolve, dsolve_with_initial_values};

/// The class an equation was solved as.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OdeClass {
    /// Linear with constant coefficients (the route of `dsolve`).
    ConstantCoefficients,
    /// First-order linear with variable coefficients (integrating factor).
    Linear,
    /// First-order Bernoulli, y' = a(t)·y + b(t)·yⁿ.
    Bernoulli,
    /// First-order separable, y' = g(t)·h(y).
    Separable,
    /// First-order exact, M + N·y' = 0 with ∂M/∂y = ∂N/∂t.
    Exact,
    /// Second-order Euler–Cauchy, t²y'' + β·t·y' + γ·y = g(t).
    EulerCauchy,
}

impl std::fmt::Display for OdeClass {
    /// The class in words, e.g. "separable".
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        formatter.write_str(match self {
            OdeClass::ConstantCoefficients => "linear with constant coefficients",
            OdeClass::Linear => "first-order linear",
            OdeClass::Bernoulli => "Bernoulli",
            OdeClass::Separable => "separable",
            OdeClass::Exact => "exact",
            OdeClass::EulerCauchy => "Euler–Cauchy",
        })
    }
}

/// Initial values y⁽ᵏ⁾(t₀) = v at one point t₀.
#[derive(Debug, Clone, PartialEq)]
pub struct InitialValues {
    /// The point t₀.
    pub point: Expr,
    /// The pairs (k, v): y⁽ᵏ⁾(t₀) = v.
    pub values: Vec<(u32, Expr)>,
}

impl InitialValues {
    /// No initial values: the general solution, with constants C₁, C₂, …
    pub fn none() -> InitialValues {
        InitialValues {
            point: Expr::zero(),
            values: Vec::new(),
        }
    }

    /// y⁽ᵏ⁾(`point`) = v for each (k, v) of `values`.
    pub fn at(point: impl Into<Expr>, values: &[(u32, Expr)]) -> InitialValues {
        InitialValues {
            point: point.into(),
            values: values.to_vec(),
        }
    }
}

/// The form of a solution.
#[derive(Debug, Clone, PartialEq)]
pub enum OdeSolutionForm {
    /// y(t) = each branch (one branch, except where an even root or a quadratic leaves
    /// several and no initial value chose among them).
    Explicit(Vec<Expr>),
    /// No explicit form was found: the solutions satisfy F(t, y(t)) = C, given as this
    /// equation.
    Implicit(Equation),
}

/// What [`dsolve_classified`] returns.
#[derive(Debug, Clone, PartialEq)]
pub struct ClassifiedOdeSolution {
    /// The equation as given.
    pub equation: Equation,
    /// The unknown function, e.g. y(t).
    pub function: Expr,
    /// The class the equation was solved as.
    pub class: OdeClass,
    /// The solution, explicit or implicit.
    pub form: OdeSolutionForm,
    /// The constants C₁, … that remain (empty when initial values fixed them).
    pub constants: Vec<Expr>,
    /// The check by substitution into the equation and the initial values (the weakest over
    /// all branches).
    pub check: OdeCheck,
}

impl ClassifiedOdeSolution {
    /// The explicit solution, when there is exactly one branch.
    pub fn solution(&self) -> Option<Expr> {
        match &self.form {
            OdeSolutionForm::Explicit(branches) if branches.len() == 1 => Some(branches[0]),
            _ => None,
        }
    }

    /// The solution as an equation y(t) = … (or the implicit relation), for display; with
    /// several branches, the first.
    pub fn as_equation(&self) -> Equation {
        match &self.form {
            OdeSolutionForm::Explicit(branches) => eq(
                self.function,
                branches.first().copied().unwrap_or_else(Expr::zero),
            ),
            OdeSolutionForm::Implicit(relation) => *relation,
        }
    }
}

/// Solves the ODE `equation` for the function `name` of `t` by its class (see the module
/// documentation): linear with constant coefficients, first-order linear, Bernoulli,
/// separable or exact, or second-order Euler–Cauchy, with the initial values `initial` (at any
/// point; at t₀ = 0 for a constant-coefficient equation the result is that of
/// [`dsolve_with_initial_values`]).
///
/// ```
/// use symlab_cas::{InitialValues, OdeClass, dsolve_classified, eq, func, func_derivative, time};
/// let t = time();
/// let ode = eq(t * func_derivative("y", 1, t) + func("y", t), 0);
/// let solved = dsolve_classified(&ode, "y", t, &InitialValues::at(1, &[(0, 2.into())])).unwrap();
/// assert_eq!(solved.class, OdeClass::Linear);
/// assert_eq!(solved.solution(), Some(2 / t));
/// ```
pub fn dsolve_classified(
    equation: &Equation,
    name: &str,
    t: Expr,
    initial: &InitialValues,
) -> Result<ClassifiedOdeSolution, DsolveError> {
    match classify::linear_operator(equation, name, t) {
        Ok(operator) => match constant_coefficients(equation, name, t, initial) {
            // A first-order right-hand side outside undetermined coefficients (1/t, tan t)
            // is left to the integrating factor.
            Err(DsolveError::UnsupportedForcing { .. }) if operator.order() == 1 => {}
            outcome => return outcome,
        },
        Err(DsolveError::VariableCoefficient { .. } | DsolveError::Nonlinear { .. }) => {}
        Err(other) => return Err(other),
    }
    let difference = equation.difference()?.expand()?;
    let order = (0..=MAX_ORDER)
        .rev()
        .find(|order| difference.has(derivative_of_unknown(name, *order, t)))
        .unwrap_or(0);
    if let Some(&(bad, _)) = initial.values.iter().find(|(given, _)| *given >= order) {
        return Err(DsolveError::BadInitialCondition {
            order: bad,
            equation_order: order,
        });
    }
    let context = Context {
        equation: *equation,
        name: name.to_string(),
        t,
        order,
        initial: initial.clone(),
    };
    match order {
        1 => context.first_order(difference),
        2 => context.euler_cauchy(),
        _ => Err(DsolveError::Unclassified {
            equation: equation_text(equation),
            reason: format!(
                "of order {order} it is neither linear with constant coefficients nor first order nor Euler–Cauchy"
            ),
        }),
    }
}

fn equation_text(equation: &Equation) -> String {
    format!("{} = {}", equation.lhs.to_input(), equation.rhs.to_input())
}

/// The constant-coefficient route; initial values away from 0 fix the constants of the
/// general solution.
fn constant_coefficients(
    equation: &Equation,
    name: &str,
    t: Expr,
    initial: &InitialValues,
) -> Result<ClassifiedOdeSolution, DsolveError> {
    let (solution, constants, check) = if initial.point.is_zero() {
        let solved = dsolve_with_initial_values(equation, name, t, &initial.values)?;
        (solved.solution, solved.constants, solved.check)
    } else {
        let general = dsolve(equation, name, t)?;
        let solution = fit_constants(general.solution, &general.constants, t, initial)?;
        let remaining: Vec<Expr> = general
            .constants
            .iter()
            .copied()
            .filter(|constant| solution.has(*constant))
            .collect();
        (solution, remaining, general.check)
    };
    let context = Context {
        equation: *equation,
        name: name.to_string(),
        t,
        order: 0,
        initial: initial.clone(),
    };
    let check = weakest(check, context.initial_check(solution)?);
    Ok(ClassifiedOdeSolution {
        equation: *equation,
        function: func(name, t),
        class: OdeClass::ConstantCoefficients,
        form: OdeSolutionForm::Explicit(vec![solution]),
        constants,
        check,
    })
}

/// The constants of `general` fixed by the initial values (a linear system in them).
fn fit_constants(
    general: Expr,
    constants: &[Expr],
    t: Expr,
    initial: &InitialValues,
) -> Result<Expr, DsolveError> {
    if initial.values.is_empty() {
        return Ok(general);
    }
    let mut conditions = Vec::with_capacity(initial.values.len());
    for (order, value) in &initial.values {
        let derivative = super::derivative_n(general, t, *order)?;
        let at_point = collapse_exp_log(derivative.subs(t, initial.point)?)?;
        conditions.push(eq(at_point.expand()?, *value));
    }
    let outcome = solve(&conditions, constants)?;
    let values = match outcome.unique_values() {
        Some(values) => values,
        None => outcome.parametric_values().unwrap_or_default(),
    };
    let values: Vec<(Expr, Expr)> = values
        .into_iter()
        .map(|(constant, value)| Ok((constant, value.expand()?)))
        .collect::<Result<_, DsolveError>>()?;
    Ok(general.subs_many(&values)?.expand()?)
}

/// The equation, the unknown and the initial values, shared by the class routes.
struct Context {
    equation: Equation,
    name: String,
    t: Expr,
    order: u32,
    initial: InitialValues,
}

/// y' = f: the two sides M + N·y' of a first-order equation, in the placeholders `y` and `dy`.
struct FirstOrderParts {
    y: Expr,
    m: Expr,
    n: Expr,
    slope: Expr,
}

impl Context {
    fn function(&self) -> Expr {
        func(&self.name, self.t)
    }

    /// y(t₀) as given, if it is.
    fn initial_value(&self) -> Option<Expr> {
        self.initial
            .values
            .iter()
            .find(|(order, _)| *order == 0)
            .map(|(_, value)| *value)
    }

    fn solved(
        &self,
        class: OdeClass,
        form: OdeSolutionForm,
        constants: Vec<Expr>,
        check: OdeCheck,
    ) -> ClassifiedOdeSolution {
        ClassifiedOdeSolution {
            equation: self.equation,
            function: self.function(),
            class,
            form,
            constants,
            check,
        }
    }

    /// The residual of the equation with y = `solution`.
    fn residual(&self, solution: Expr) -> Result<Expr, DsolveError> {
        let mut replacements = Vec::with_capacity(self.order as usize + 1);
        let mut derivative = solution;
        for order in 0..=self.order.max(2) {
            if order > 0 {
                derivative = diff(derivative, self.t)?;
            }
            replacements.push((derivative_of_unknown(&self.name, order, self.t), derivative));
        }
        Ok(self.equation.difference()?.subs_many(&replacements)?)
    }

    /// The initial values checked on `solution`.
    fn initial_check(&self, solution: Expr) -> Result<OdeCheck, DsolveError> {
        let mut check = OdeCheck::Proved;
        for (order, value) in &self.initial.values {
            let derivative = super::derivative_n(solution, self.t, *order)?;
            let at_point = collapse_exp_log(derivative.subs(self.t, self.initial.point)?)?;
            check = weakest(check, zero_check(at_point - *value));
        }
        Ok(check)
    }

    /// The explicit branches checked by substitution into the equation and initial values.
    fn explicit(
        &self,
        class: OdeClass,
        branches: Vec<Expr>,
        constants: Vec<Expr>,
    ) -> Result<ClassifiedOdeSolution, DsolveError> {
        let mut check = OdeCheck::Proved;
        let mut cleaned = Vec::with_capacity(branches.len());
        for branch in branches {
            let branch = collapse_exp_log(branch)?;
            check = weakest(check, zero_check(self.residual(branch)?));
            check = weakest(check, self.initial_check(branch)?);
            cleaned.push(branch);
        }
        let constants = constants
            .into_iter()
            .filter(|constant| cleaned.iter().any(|branch| branch.has(*constant)))
            .collect();
        Ok(self.solved(class, OdeSolutionForm::Explicit(cleaned), constants, check))
    }

    /// The branches through the initial value (all of them without one).
    fn through_initial_value(&self, branches: Vec<Expr>) -> Result<Vec<Expr>, DsolveError> {
        let Some(value) = self.initial_value() else {
            return Ok(branches);
        };
        let mut kept = Vec::new();
        for branch in &branches {
            let Ok(at_point) = branch.subs(self.t, self.initial.point) else {
                continue;
            };
            if matches!(
                is_zero(collapse_exp_log(at_point)? - value),
                ZeroTest::Proved(true) | ZeroTest::NumericallyZero { .. }
            ) {
                kept.push(*branch);
            }
        }
        if kept.is_empty() {
            return Err(DsolveError::NoBranchThroughInitialValue {
                point: self.initial.point.to_input(),
                value: value.to_input(),
                branches: branches
                    .iter()
                    .map(|branch| branch.to_input())
                    .collect::<Vec<_>>()
                    .join(", "),
            });
        }
        Ok(kept)
    }

    /// The first-order classes, in the order of the module documentation.
    fn first_order(&self, difference: Expr) -> Result<ClassifiedOdeSolution, DsolveError> {
        let parts = self.first_order_parts(difference)?;
        // A class whose method fails (an integral it cannot do, an initial value its
        // substitution cannot take, like y(0) = 0 for v = 1/y) leaves the equation to the next
        // class; the first such error is reported if no class succeeds.
        type Route =
            fn(&Context, &FirstOrderParts) -> Result<Option<ClassifiedOdeSolution>, DsolveError>;
        let routes: [Route; 4] = [
            Context::linear,
            Context::bernoulli,
            Context::separable,
            Context::exact,
        ];
        let mut first_error = None;
        for route in routes {
            match route(self, &parts) {
                Ok(Some(solution)) => return Ok(solution),
                Ok(None) => {}
                Err(error) => {
                    first_error.get_or_insert(error);
                }
            }
        }
        if let Some(error) = first_error {
            return Err(error);
        }
        Err(DsolveError::Unclassified {
            equation: equation_text(&self.equation),
            reason: "the first-order equation is not linear, Bernoulli, separable or exact"
                .to_string(),
        })
    }

    /// M + N·y' with y and y' as placeholder symbols, and the slope f = −M/N.
    fn first_order_parts(&self, difference: Expr) -> Result<FirstOrderParts, DsolveError> {
        let y = sym("dsolve_y");
        let dy = sym("dsolve_dy");
        let placed = difference.subs_many(&[
            (func_derivative(&self.name, 1, self.t), dy),
            (self.function(), y),
        ])?;
        let not_linear = || DsolveError::Unclassified {
            equation: equation_text(&self.equation),
            reason: format!("it is not linear in {}'({})", self.name, self.t.to_input()),
        };
        let mut candidates = vec![placed.expand()?];
        if let Ok(numerator) = numer(together(placed)?) {
            candidates.push(numerator.expand()?);
        }
        for candidate in candidates {
            if candidate.degree(dy)? != Some(1) {
                continue;
            }
            let n = candidate.coeff(dy, 1)?;
            let m = candidate.coeff(dy, 0)?;
            if n.has(dy) || m.has(dy) {
                continue;
            }
            let slope = cancel((-m).try_div(n)?)?;
            return Ok(FirstOrderParts { y, m, n, slope });
        }
        Err(not_linear())
    }

    /// y' = −p·y + q with p, q free of y.
    fn linear(
        &self,
        parts: &FirstOrderParts,
    ) -> Result<Option<ClassifiedOdeSolution>, DsolveError> {
        let expanded = parts.slope.expand()?;
        if !matches!(expanded.degree(parts.y)?, Some(0 | 1)) {
            return Ok(None);
        }
        let p = (-expanded.coeff(parts.y, 1)?).expand()?;
        let q = expanded.coeff(parts.y, 0)?;
        if p.has(parts.y) || q.has(parts.y) {
            return Ok(None);
        }
        let constant = sym("C_1");
        let solution = self.linear_solution(p, q, self.initial_value(), constant)?;
        Ok(Some(self.explicit(
            OdeClass::Linear,
            vec![solution],
            vec![constant],
        )?))
    }

    /// v' + p·v = q by the integrating factor, with v(t₀) = v₀ when given.
    fn linear_solution(
        &self,
        p: Expr,
        q: Expr,
        initial_value: Option<Expr>,
        constant: Expr,
    ) -> Result<Expr, DsolveError> {
        let t = self.t;
        let integrating_factor = collapse_exp_log(exp(antiderivative(p, t)?))?;
        let integral = antiderivative(collapse_exp_log((integrating_factor * q).expand()?)?, t)?;
        let constant = match initial_value {
            Some(value) => {
                let point = self.initial.point;
                let factor_at = self.at_point(integrating_factor, point)?;
                let integral_at = self.at_point(integral, point)?;
                (value * factor_at - integral_at).expand()?
            }
            None => constant,
        };
        let solution = (integral + constant).try_div(integrating_factor)?;
        Ok(collapse_exp_log(solution.expand()?)?)
    }

    /// `value` at t = `point`, or a clear error where it is not defined there.
    fn at_point(&self, value: Expr, point: Expr) -> Result<Expr, DsolveError> {
        value
            .subs(self.t, point)
            .and_then(collapse_exp_log)
            .map_err(|_| DsolveError::SingularInitialPoint {
                point: point.to_input(),
                reason: format!("{} is not defined there", value.to_input()),
            })
    }

    /// y' = a·y + b·yⁿ with n ≠ 0, 1.
    fn bernoulli(
        &self,
        parts: &FirstOrderParts,
    ) -> Result<Option<ClassifiedOdeSolution>, DsolveError> {
        let y = parts.y;
        let mut linear_terms = Vec::new();
        let mut power_terms = Vec::new();
        let mut exponent: Option<Expr> = None;
        for term in terms_of(parts.slope.expand()?) {
            let Some((power, coefficient)) = power_of(term, y)? else {
                return Ok(None);
            };
            if power.is_one() {
                linear_terms.push(coefficient);
            } else if power.is_zero() || exponent.is_some_and(|known| known != power) {
                return Ok(None);
            } else {
                exponent = Some(power);
                power_terms.push(coefficient);
            }
        }
        let Some(n) = exponent else {
            return Ok(None);
        };
        if linear_terms.is_empty() {
            return Ok(None);
        }
        let a = try_sum(&linear_terms)?;
        let b = try_sum(&power_terms)?;
        let one_minus_n = Expr::one() - n;
        let p = (-one_minus_n * a).expand()?;
        let q = (one_minus_n * b).expand()?;
        let initial_v = self
            .initial_value()
            .map(|value| value.try_pow(one_minus_n))
            .transpose()?;
        let constant = sym("C_1");
        let v = self.linear_solution(p, q, initial_v, constant)?;
        let power = Expr::one().try_div(one_minus_n)?;
        let root = v.try_pow(power)?;
        let even_root = power.as_rational().is_some_and(|value| {
            value
                .denom()
                .to_i64()
                .is_some_and(|denominator| denominator % 2 == 0)
        });
        let branches = if even_root {
            vec![root, -root]
        } else {
            vec![root]
        };
        let branches = self.through_initial_value(branches)?;
        Ok(Some(self.explicit(
            OdeClass::Bernoulli,
            branches,
            vec![constant],
        )?))
    }

    /// y' = g(t)·h(y).
    fn separable(
        &self,
        parts: &FirstOrderParts,
    ) -> Result<Option<ClassifiedOdeSolution>, DsolveError> {
        let (t, y) = (self.t, parts.y);
        let factored = factor(parts.slope)?;
        let factors: Vec<Expr> = match factored.view() {
            View::Mul {
                coefficient,
                factors,
            } => std::iter::once(Expr::number(coefficient.clone()))
                .chain(factors.iter().map(|pair| pair.rest.pow(pair.coefficient)))
                .collect(),
            _ => vec![factored],
        };
        let mut time_part = Vec::new();
        let mut unknown_part = Vec::new();
        for factor in factors {
            if factor.has(t)
                && factor.has(y)
                && let Some((time_factor, unknown_factor)) = split_exponential(factor, t, y)?
            {
                time_part.push(time_factor);
                unknown_part.push(unknown_factor);
                continue;
            }
            match (factor.has(t), factor.has(y)) {
                (true, true) => return Ok(None),
                (false, true) => unknown_part.push(factor),
                _ => time_part.push(factor),
            }
        }
        if unknown_part.is_empty() {
            return Ok(None);
        }
        let g = try_product(&time_part)?;
        let h = try_product(&unknown_part)?;
        let left = antiderivative(cancel(Expr::one().try_div(h)?)?, y)?;
        let right = antiderivative(g, t)?;
        let constant = sym("C_1");
        let initial_value = self.initial_value();
        // Logarithms on the left are exponentiated: Σ cᵢ log uᵢ + r = H + C becomes
        // Π uᵢ^{m cᵢ} = K e^{m (H − r)}, K of any sign.
        if let Some((logs, rest)) = logarithm_form(left, y)? {
            let multiplier = Expr::integer(logs.iter().fold(1i64, |lcm, (coefficient, _)| {
                let denominator = coefficient
                    .as_rational()
                    .and_then(|value| value.denom().to_i64())
                    .unwrap_or(1);
                num_integer::lcm(lcm, denominator)
            }));
            // Powers with negative exponents go to the other side: P(y) = K·e^{m(H − r)}·Q(y),
            // and with y(t₀) = y₀ the constant K = P(y₀)/(Q(y₀)·e^{…}(t₀)) is multiplied out
            // (no division, so y₀ may be a zero of P or of Q).
            let mut numerator_factors = Vec::new();
            let mut denominator_factors = Vec::new();
            for (coefficient, argument) in &logs {
                let power = (*coefficient * multiplier).expand()?;
                if power.as_number().is_some_and(|number| number.is_negative()) {
                    denominator_factors.push(argument.try_pow(-power)?);
                } else {
                    numerator_factors.push(argument.try_pow(power)?);
                }
            }
            let numerator_side = try_product(&numerator_factors)?;
            let denominator_side = try_product(&denominator_factors)?;
            let exponential = exp((multiplier * (right - rest)).expand()?);
            let relation = match initial_value {
                Some(value) => {
                    let numerator_at = numerator_side.subs(y, value)?;
                    let other_at = (denominator_side.subs(y, value)?
                        * self.at_point(exponential, self.initial.point)?)
                    .expand()?;
                    if numerator_at.is_zero() && other_at.is_zero() {
                        None
                    } else {
                        Some(
                            numerator_side * other_at
                                - numerator_at * exponential * denominator_side,
                        )
                    }
                }
                None => Some(numerator_side - constant * exponential * denominator_side),
            };
            if let Some(relation) = relation
                && let Some(branches) = algebraic_branches(relation, y)?
            {
                let branches = self.through_initial_value(branches)?;
                return Ok(Some(self.explicit(
                    OdeClass::Separable,
                    branches,
                    vec![constant],
                )?));
            }
        }
        let constant_value = match initial_value {
            Some(value) => {
                (left.subs(y, value)? - self.at_point(right, self.initial.point)?).expand()?
            }
            None => constant,
        };
        let right_side = right + constant_value;
        if let Some(branches) = isolate(left, y, right_side)? {
            let branches = self.through_initial_value(branches)?;
            return Ok(Some(self.explicit(
                OdeClass::Separable,
                branches,
                vec![constant],
            )?));
        }
        // Implicit: G(y) − H(t) = C with G' = 1/h and H' = g, both checked.
        let check = weakest(
            zero_check(diff(left, y)? * h - 1),
            zero_check(diff(right, t)? - g),
        );
        Ok(Some(self.implicit(
            OdeClass::Separable,
            left - right,
            y,
            constant_value,
            constant,
            check,
        )?))
    }

    /// M + N·y' = 0 with ∂M/∂y = ∂N/∂t.
    fn exact(&self, parts: &FirstOrderParts) -> Result<Option<ClassifiedOdeSolution>, DsolveError> {
        let (t, y) = (self.t, parts.y);
        if parts.n.is_zero()
            || !matches!(
                is_zero(diff(parts.m, y)? - diff(parts.n, t)?),
                ZeroTest::Proved(true)
            )
        {
            return Ok(None);
        }
        let from_m = antiderivative(parts.m, t)?;
        let remainder = cancel(parts.n - diff(from_m, y)?)?;
        if remainder.has(t) && !matches!(is_zero(diff(remainder, t)?), ZeroTest::Proved(true)) {
            return Ok(None);
        }
        let potential = (from_m + antiderivative(remainder, y)?).expand()?;
        let constant = sym("C_1");
        let constant_value = match self.initial_value() {
            Some(value) => self.at_point(potential.subs(y, value)?, self.initial.point)?,
            None => constant,
        };
        if let Some(branches) = isolate(potential, y, constant_value)? {
            let branches = self.through_initial_value(branches)?;
            return Ok(Some(self.explicit(
                OdeClass::Exact,
                branches,
                vec![constant],
            )?));
        }
        let check = weakest(
            zero_check(diff(potential, t)? - parts.m),
            zero_check(diff(potential, y)? - parts.n),
        );
        Ok(Some(self.implicit(
            OdeClass::Exact,
            potential,
            y,
            constant_value,
            constant,
            check,
        )?))
    }

    /// The implicit outcome F(t, y(t)) = C, with F(t₀, y₀) = C checked.
    fn implicit(
        &self,
        class: OdeClass,
        potential: Expr,
        y: Expr,
        constant_value: Expr,
        constant: Expr,
        check: OdeCheck,
    ) -> Result<ClassifiedOdeSolution, DsolveError> {
        let mut check = check;
        if let Some(value) = self.initial_value() {
            let at_point = self.at_point(potential.subs(y, value)?, self.initial.point)?;
            check = weakest(check, zero_check(at_point - constant_value));
        }
        let relation = eq(potential.subs(y, self.function())?, constant_value);
        let constants = if constant_value.has(constant) {
            vec![constant]
        } else {
            Vec::new()
        };
        Ok(self.solved(class, OdeSolutionForm::Implicit(relation), constants, check))
    }

    /// t²y'' + β·t·y' + γ·y = g(t), through t = eˣ.
    fn euler_cauchy(&self) -> Result<ClassifiedOdeSolution, DsolveError> {
        let t = self.t;
        let not_euler_cauchy = |reason: &str| DsolveError::Unclassified {
            equation: equation_text(&self.equation),
            reason: format!(
                "the second-order equation {reason}; only constant coefficients and the Euler–Cauchy form t²y'' + β·t·y' + γ·y = g(t) are supported"
            ),
        };
        let operator = classify::read_operator(&self.equation, &self.name, t, true)?;
        let [c0, c1, c2] = operator.coefficients[..] else {
            return Err(not_euler_cauchy("has no second derivative"));
        };
        let beta = cancel((c1 * t).try_div(c2)?)?;
        let gamma = cancel((c0 * t.pow(2)).try_div(c2)?)?;
        if beta.has(t) || gamma.has(t) {
            return Err(not_euler_cauchy(&format!(
                "has coefficients {}, {}, {} of y'', y', y",
                c2.to_input(),
                c1.to_input(),
                c0.to_input()
            )));
        }
        let point = self.initial.point;
        if !self.initial.values.is_empty()
            && !matches!(
                crate::sign::sign_of(point),
                crate::sign::SignOutcome::Positive
            )
        {
            return Err(DsolveError::SingularInitialPoint {
                point: point.to_input(),
                reason:
                    "an Euler–Cauchy equation is solved for t > 0 (t = 0 is its singular point)"
                        .to_string(),
            });
        }
        let x = sym("dsolve_log_t");
        let forcing = cancel((operator.forcing * t.pow(2)).try_div(c2)?)?;
        let forcing_in_x = collapse_exp_log(forcing.subs(t, exp(x))?)?.expand()?;
        let transformed = eq(
            func_derivative(&self.name, 2, x)
                + (beta - 1) * func_derivative(&self.name, 1, x)
                + gamma * func(&self.name, x),
            forcing_in_x,
        );
        let general = dsolve(&transformed, &self.name, x)?;
        let general_in_t = collapse_exp_log(general.solution.subs(x, log(t))?)?.expand()?;
        let solution = fit_constants(general_in_t, &general.constants, t, &self.initial)?;
        self.explicit(
            OdeClass::EulerCauchy,
            vec![collapse_exp_log(solution)?],
            general.constants.clone(),
        )
    }
}

/// e^{a(t) + b(y)} as the factors e^{a(t)} and e^{b(y)} (which construction joins into one
/// exponential); `None` for any other factor.
fn split_exponential(factor: Expr, t: Expr, y: Expr) -> Result<Option<(Expr, Expr)>, DsolveError> {
    let View::Function {
        kind: FunctionKind::Exp,
        args,
    } = factor.view()
    else {
        return Ok(None);
    };
    let mut time_terms = Vec::new();
    let mut unknown_terms = Vec::new();
    for term in terms_of(args[0].expand()?) {
        match (term.has(t), term.has(y)) {
            (true, true) => return Ok(None),
            (false, true) => unknown_terms.push(term),
            _ => time_terms.push(term),
        }
    }
    Ok(Some((
        exp(try_sum(&time_terms)?),
        exp(try_sum(&unknown_terms)?),
    )))
}

/// The weaker of two checks (a failure over a numeric check over a proof).
fn weakest(first: OdeCheck, second: OdeCheck) -> OdeCheck {
    match (&first, &second) {
        (OdeCheck::Failed { .. }, _) => first,
        (_, OdeCheck::Failed { .. }) => second,
        (OdeCheck::NumericallyZero { .. }, _) => first,
        _ => second,
    }
}

/// `value` = 0, proved by normal form or seen numerically, or the failure with the value.
fn zero_check(value: Expr) -> OdeCheck {
    match is_zero(value) {
        ZeroTest::Proved(true) => OdeCheck::Proved,
        ZeroTest::NumericallyZero { points } => OdeCheck::NumericallyZero { points },
        _ => OdeCheck::Failed {
            residual: value.to_input(),
        },
    }
}

/// An antiderivative from [`crate::integrate()`], or, for an integrand it declines, the power
/// rule for c·xʳ (r rational, r ≠ −1) or c·e^{u(t)} for c·u'(t)·e^{u(t)} (the substitution
/// w = u(t)); anything else is a clear error.
fn antiderivative(integrand: Expr, variable: Expr) -> Result<Expr, DsolveError> {
    if integrand.is_zero() {
        return Ok(Expr::zero());
    }
    match crate::integrate::integrate(integrand, variable) {
        Ok(value) => Ok(value),
        Err(error) => {
            // The power rule for c·xʳ with a rational r ≠ −1, which `integrate` leaves to
            // the caller.
            if let Some((power, coefficient)) = power_of(integrand, variable)?
                && !coefficient.has(variable)
                && power.is_number()
                && !(power + 1).is_zero()
            {
                return Ok(coefficient * variable.pow(power + 1) / (power + 1));
            }
            for argument in exponential_arguments(integrand, variable) {
                let derivative = diff(argument, variable)?;
                if derivative.is_zero() {
                    continue;
                }
                let ratio = cancel(integrand.try_div(derivative * exp(argument))?)?;
                if !ratio.has(variable) {
                    return Ok(ratio * exp(argument));
                }
            }
            Err(DsolveError::Integral {
                integrand: integrand.to_input(),
                variable: variable.to_input(),
                reason: error.to_string(),
            })
        }
    }
}

/// The arguments u of the exponentials e^u in `value` that depend on `variable`.
fn exponential_arguments(value: Expr, variable: Expr) -> Vec<Expr> {
    let mut found = Vec::new();
    let mut stack = vec![value];
    while let Some(node) = stack.pop() {
        if let View::Function {
            kind: FunctionKind::Exp,
            args,
        } = node.view()
            && args[0].has(variable)
            && !found.contains(&args[0])
        {
            found.push(args[0]);
        }
        stack.extend(node.children());
    }
    found
}

/// e^{c·log u + r} → u^c·e^r (c a number), e^a·e^b → e^{a+b}, and log(e^u) → u, everywhere
/// in `value`: the forms an integrating factor or the substitution t = eˣ leaves (valid for
/// u > 0, the domain on which the logarithm was real).
pub(crate) fn collapse_exp_log(value: Expr) -> Result<Expr, crate::error::MathError> {
    let rebuilt = value.map_children(collapse_exp_log)?;
    match rebuilt.view() {
        View::Function {
            kind: FunctionKind::Exp,
            args,
        } => {
            let argument = args[0].expand()?;
            let mut powers = Vec::new();
            let mut rest = Vec::new();
            for term in terms_of(argument) {
                match logarithm_multiple(term) {
                    Some((coefficient, inner)) => powers.push(inner.try_pow(coefficient)?),
                    None => rest.push(term),
                }
            }
            if powers.is_empty() {
                return Ok(rebuilt);
            }
            powers.push(exp(try_sum(&rest)?));
            try_product(&powers)
        }
        View::Mul {
            coefficient,
            factors,
        } => {
            // e^a·e^b → e^{a+b}: construction keeps exponentials of different arguments apart.
            let mut exponent_terms = Vec::new();
            let mut others = vec![Expr::number(coefficient.clone())];
            for pair in factors {
                match pair.rest.view() {
                    View::Function {
                        kind: FunctionKind::Exp,
                        args,
                    } if pair.coefficient.is_number() => {
                        exponent_terms.push(pair.coefficient.try_mul(args[0])?)
                    }
                    _ => others.push(pair.rest.try_pow(pair.coefficient)?),
                }
            }
            if exponent_terms.len() < 2 {
                return Ok(rebuilt);
            }
            others.push(exp(try_sum(&exponent_terms)?.expand()?));
            try_product(&others)
        }
        View::Function {
            kind: FunctionKind::Log,
            args,
        } => match args[0].view() {
            View::Function {
                kind: FunctionKind::Exp,
                args: inner,
            } => Ok(inner[0]),
            _ => Ok(rebuilt),
        },
        _ => Ok(rebuilt),
    }
}

/// (c, u) for a term c·log(u) with c a number.
fn logarithm_multiple(term: Expr) -> Option<(Expr, Expr)> {
    match term.view() {
        View::Function {
            kind: FunctionKind::Log,
            args,
        } => Some((Expr::one(), args[0])),
        View::Mul {
            coefficient,
            factors,
        } if factors.len() == 1 && factors[0].coefficient.is_one() => {
            match factors[0].rest.view() {
                View::Function {
                    kind: FunctionKind::Log,
                    args,
                } => Some((Expr::number(coefficient.clone()), args[0])),
                _ => None,
            }
        }
        _ => None,
    }
}

/// The pairs (cᵢ, uᵢ) of Σ cᵢ·log(uᵢ) and the rest r.
type LogarithmForm = (Vec<(Expr, Expr)>, Expr);

/// `value` = Σ cᵢ·log(uᵢ) + r with every y-dependent term a rational multiple of a logarithm:
/// the pairs (cᵢ, uᵢ) and r. `None` when a term depends on y otherwise or no logarithm occurs.
fn logarithm_form(value: Expr, y: Expr) -> Result<Option<LogarithmForm>, DsolveError> {
    let mut logs = Vec::new();
    let mut rest = Vec::new();
    for term in terms_of(value.expand()?) {
        if !term.has(y) {
            rest.push(term);
            continue;
        }
        match logarithm_multiple(term) {
            Some((coefficient, argument)) if coefficient.as_rational().is_some() => {
                logs.push((coefficient, argument))
            }
            _ => return Ok(None),
        }
    }
    if logs.is_empty() {
        return Ok(None);
    }
    Ok(Some((logs, try_sum(&rest)?)))
}

/// (k, c) for a term c·yᵏ with c free of y and k a number; (0, term) for a term free of y.
fn power_of(term: Expr, y: Expr) -> Result<Option<(Expr, Expr)>, DsolveError> {
    if !term.has(y) {
        return Ok(Some((Expr::zero(), term)));
    }
    let power = match term.view() {
        View::Symbol(_) if term == y => Expr::one(),
        View::Pow { base, exponent } if base == y && exponent.is_number() => exponent,
        View::Mul { factors, .. } => match factors.iter().find(|pair| pair.rest == y) {
            Some(pair) if pair.coefficient.is_number() => pair.coefficient,
            _ => return Ok(None),
        },
        _ => return Ok(None),
    };
    let coefficient = term.try_div(y.pow(power))?;
    Ok((!coefficient.has(y)).then_some((power, coefficient)))
}

/// The real solutions y of `value` = 0 when its numerator is a polynomial of degree 1 or 2 in
/// y; `None` otherwise.
fn algebraic_branches(value: Expr, y: Expr) -> Result<Option<Vec<Expr>>, DsolveError> {
    let numerator = numer(together(value)?)?.expand()?;
    let degree = numerator.degree(y)?;
    match degree {
        Some(1) => {
            let slope = numerator.coeff(y, 1)?;
            let offset = numerator.coeff(y, 0)?;
            if slope.has(y) || offset.has(y) {
                return Ok(None);
            }
            Ok(Some(vec![cancel((-offset).try_div(slope)?)?]))
        }
        Some(2) => {
            let Ok(found) = roots(numerator, y) else {
                return Ok(None);
            };
            let values: Vec<Expr> = found
                .roots
                .iter()
                .filter_map(|root| match root.value {
                    RootValue::Exact(value) => Some(value),
                    _ => None,
                })
                .collect();
            Ok((!values.is_empty()).then_some(values))
        }
        _ => Ok(None),
    }
}

/// The solutions y of `left(y)` = `right` by undoing one operation at a time (sums,
/// products, powers, exp, log, tan, atan), or as a polynomial equation of degree ≤ 2; `None`
/// when neither works.
fn isolate(left: Expr, y: Expr, right: Expr) -> Result<Option<Vec<Expr>>, DsolveError> {
    if left == y {
        return Ok(Some(vec![right]));
    }
    let mut with_y = Vec::new();
    let mut without_y = Vec::new();
    match left.view() {
        View::Add { .. } => {
            for term in terms_of(left) {
                if term.has(y) {
                    with_y.push(term);
                } else {
                    without_y.push(term);
                }
            }
            if with_y.len() == 1 {
                return isolate(with_y[0], y, right - try_sum(&without_y)?);
            }
        }
        View::Mul {
            coefficient,
            factors,
        } => {
            without_y.push(Expr::number(coefficient.clone()));
            for pair in factors {
                let factor = pair.rest.pow(pair.coefficient);
                if factor.has(y) {
                    with_y.push(factor);
                } else {
                    without_y.push(factor);
                }
            }
            if with_y.len() == 1 {
                return isolate(with_y[0], y, right.try_div(try_product(&without_y)?)?);
            }
        }
        View::Pow { base, exponent } if !exponent.has(y) => {
            let root = right.expand()?.try_pow(Expr::one().try_div(exponent)?)?;
            if exponent.as_i64().is_some_and(|value| value % 2 == 0) {
                let (Some(first), Some(second)) =
                    (isolate(base, y, root)?, isolate(base, y, -root)?)
                else {
                    return Ok(None);
                };
                return Ok(Some(first.into_iter().chain(second).collect()));
            }
            return isolate(base, y, root);
        }
        View::Function { kind, args } if args.len() == 1 => {
            let inverse = match kind {
                FunctionKind::Log => exp(right),
                FunctionKind::Exp => log(right),
                FunctionKind::Atan => tan(right),
                FunctionKind::Tan => atan(right),
                _ => return Ok(None),
            };
            return isolate(args[0], y, inverse);
        }
        _ => {}
    }
    algebraic_branches(left - right, y)
}
