//! An n-th order ODE as a first-order system (MATLAB's `odeToVectorField`): the states
//! Y₁ = y, Y₂ = y′, …, Yₙ = y⁽ⁿ⁻¹⁾ and the field Ẏ = (Y₂, …, Yₙ, y⁽ⁿ⁾ solved from the equation).
//!
//! **Invariant:** the equation must be linear in its highest derivative (which is all the
//! method needs; it may be nonlinear in everything else, like the pendulum's sin y). The last
//! component is checked before it is returned: the equation's residual, with y⁽ⁿ⁾ replaced by
//! it, is zero by the rational normal form.

use crate::calculus::{CalculusError, diff, func, func_derivative};
use crate::equation::Equation;
use crate::error::MathError;
use crate::expr::Expr;
use crate::kernels::SimplifyError;
use crate::rational_function::together;

/// The highest derivative order looked for.
const MAX_ORDER: u32 = 64;

/// A first-order system Ẏ = F(t, Y) equivalent to an n-th order ODE.
#[derive(Debug, Clone, PartialEq)]
pub struct VectorField {
    /// The state symbols Y₁ … Yₙ.
    pub states: Vec<Expr>,
    /// What each state stands for: y(t), y′(t), …, y⁽ⁿ⁻¹⁾(t) (MATLAB's `Subs` output).
    pub substitutions: Vec<Expr>,
    /// The right-hand sides F₁ … Fₙ, in the states and t.
    pub field: Vec<Expr>,
}

/// Why an ODE could not be written as a vector field.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum VectorFieldError {
    /// The equation has no derivative of the unknown.
    #[error("ode_to_vector_field: the equation contains no derivative of {function}")]
    NoDerivative {
        /// The unknown, e.g. `y(t)`.
        function: String,
    },
    /// The highest derivative enters nonlinearly (or its coefficient vanishes).
    #[error(
        "ode_to_vector_field: the equation cannot be solved for its highest derivative {derivative}: {reason}"
    )]
    NotSolvable {
        /// The highest derivative.
        derivative: String,
        /// Why.
        reason: String,
    },
    /// The equation already uses a name the states would take.
    #[error(
        "ode_to_vector_field: the equation already contains the symbol {name}, the name of a state; rename it"
    )]
    NameTaken {
        /// The clashing name.
        name: String,
    },
    /// The solved field did not satisfy the equation (an engine fault; the result is withheld).
    #[error(
        "ode_to_vector_field: substituting the solved highest derivative back does not give zero; the result is withheld"
    )]
    Unverified,
    /// Differentiation failed.
    #[error(transparent)]
    Calculus(#[from] CalculusError),
    /// The rational normal form failed.
    #[error(transparent)]
    Simplify(#[from] SimplifyError),
    /// Arithmetic failed.
    #[error(transparent)]
    Math(#[from] MathError),
}

/// The equation for `name`(t) as a first-order system, with states named `Y_1`, `Y_2`, ….
///
/// ```
/// use symlab_cas::{eq, func, func_derivative, ode_to_vector_field, sin, sym, time};
/// let t = time();
/// let y = func("y", t);
/// // y'' + 3 y' + sin(y) = t
/// let ode = eq(func_derivative("y", 2, t) + 3 * func_derivative("y", 1, t) + sin(y), t);
/// let system = ode_to_vector_field(&ode, "y", t).unwrap();
/// let [y1, y2] = [sym("Y_1"), sym("Y_2")];
/// assert_eq!(system.states, vec![y1, y2]);
/// assert_eq!(system.field, vec![y2, t - 3 * y2 - sin(y1)]);
/// ```
pub fn ode_to_vector_field(
    equation: &Equation,
    name: &str,
    t: Expr,
) -> Result<VectorField, VectorFieldError> {
    let residual = equation.lhs - equation.rhs;
    let derivative = |order: u32| {
        if order == 0 {
            func(name, t)
        } else {
            func_derivative(name, order, t)
        }
    };
    let Some(order) = (1..=MAX_ORDER)
        .rev()
        .find(|&order| residual.has(derivative(order)))
    else {
        return Err(VectorFieldError::NoDerivative {
            function: crate::print::print_input(func(name, t)),
        });
    };
    let states: Vec<Expr> = (1..=order)
        .map(|index| crate::assume::sym(&format!("Y_{index}")))
        .collect();
    if let Some(taken) = states.iter().find(|state| residual.has(**state)) {
        return Err(VectorFieldError::NameTaken {
            name: crate::print::print_input(*taken),
        });
    }
    let highest = derivative(order);
    let mut replacements: Vec<(Expr, Expr)> = (0..order)
        .map(|k| (derivative(k), states[k as usize]))
        .collect();
    // Higher orders first, so that no replacement sees a half-replaced derivative.
    replacements.reverse();
    let in_states = residual.subs_many(&replacements)?;
    let coefficient = diff(in_states, highest)?;
    let not_solvable = |reason: &str| VectorFieldError::NotSolvable {
        derivative: crate::print::print_input(highest),
        reason: reason.to_string(),
    };
    if coefficient.has(highest) {
        return Err(not_solvable("it enters nonlinearly"));
    }
    if together(coefficient)?.is_zero() {
        return Err(not_solvable("its coefficient is zero"));
    }
    let rest = in_states.subs(highest, 0)?;
    let solved = together(-rest / coefficient)?;
    if !together(in_states.subs(highest, solved)?)?.is_zero() {
        return Err(VectorFieldError::Unverified);
    }
    let mut field: Vec<Expr> = states[1..].to_vec();
    field.push(solved);
    Ok(VectorField {
        states,
        substitutions: (0..order).map(derivative).collect(),
        field,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assume::sym;
    use crate::calculus::time;
    use crate::equation::eq;
    use crate::ops::{cos, sin};

    fn y(order: u32) -> Expr {
        if order == 0 {
            func("y", time())
        } else {
            func_derivative("y", order, time())
        }
    }

    /// Each case solved by hand for the highest derivative.
    #[test]
    fn fields_match_hand_solutions() {
        let t = time();
        let [y1, y2, y3] = [sym("Y_1"), sym("Y_2"), sym("Y_3")];
        let omega = sym("omega");
        let cases: Vec<(Equation, Vec<Expr>)> = vec![
            // ẏ = −2y + t.
            (eq(y(1), -2 * y(0) + t), vec![t - 2 * y1]),
            // The pendulum: ÿ + ω² sin y = 0 → (Y₂, −ω² sin Y₁).
            (
                eq(y(2) + omega.pow(2) * sin(y(0)), 0),
                vec![y2, -omega.pow(2) * sin(y1)],
            ),
            // A coefficient in t: t² ÿ + t ẏ + y = cos t → ÿ = (cos t − t Y₂ − Y₁)/t².
            (
                eq(t.pow(2) * y(2) + t * y(1) + y(0), cos(t)),
                vec![y2, (cos(t) - t * y2 - y1) / t.pow(2)],
            ),
            // Third order, 2 y‴ = y ẏ: y‴ = Y₁Y₂/2.
            (eq(2 * y(3), y(0) * y(1)), vec![y2, y3, y1 * y2 / 2]),
        ];
        for (ode, expected) in cases {
            let system = ode_to_vector_field(&ode, "y", t).unwrap();
            assert_eq!(system.field.len(), expected.len(), "{ode:?}");
            for (got, want) in system.field.iter().zip(&expected) {
                assert!(
                    together(*got - *want).unwrap().is_zero(),
                    "field component {got}, expected {want}"
                );
            }
            assert_eq!(system.substitutions[0], y(0));
        }
    }

    #[test]
    fn equations_it_cannot_solve_are_errors() {
        let t = time();
        let error = ode_to_vector_field(&eq(y(1).pow(2), y(0)), "y", t).unwrap_err();
        assert!(
            matches!(error, VectorFieldError::NotSolvable { .. }),
            "{error}"
        );
        let error = ode_to_vector_field(&eq(y(0), t), "y", t).unwrap_err();
        assert!(
            matches!(error, VectorFieldError::NoDerivative { .. }),
            "{error}"
        );
        let error = ode_to_vector_field(&eq(y(1), sym("Y_1")), "y", t).unwrap_err();
        assert!(
            matches!(error, VectorFieldError::NameTaken { .. }),
            "{error}"
        );
    }
}
