//! `vpasolve`: a numeric root of a square system of nonlinear equations from a start point,
//! by Newton's method with the exact Jacobian and a backtracking line search (damped Newton:
//! the full step is halved until ‖F‖₂ decreases by the Armijo factor 1 − 10⁻⁴·λ; Dennis and
//! Schnabel, *Numerical Methods for Unconstrained Optimization and Nonlinear Equations*,
//! SIAM 1996, §6.3).
//!
//! The Jacobian is derived symbolically by `symlab_cas::jacobian`; the equations and the
//! Jacobian are compiled once ([`CompiledFunction`]) and each Newton step is an LU solve with
//! partial pivoting (nalgebra). This is f64 work on top of the exact engine, so it lives in
//! this crate and the dependencies keep pointing one way (`symlab-cas` ← `symlab-numeric`):
//! the engine stays exact and free of floating-point iteration.
//!
//! **Invariant:** a returned root has been verified by its residual: every `lhs − rhs`,
//! evaluated by the engine's own `eval_f64` at the root (not by the compiled code that found
//! it), is at most [`VpasolveOptions::tolerance`] in absolute value; anything else is a
//! [`NumericError::NewtonFailed`] with the best residual reached.

use std::collections::HashMap;

use nalgebra::{DMatrix, DVector};
use symlab_cas::{Equation, Expr, jacobian};

use crate::{CompiledFunction, NumericError};

/// Settings of [`vpasolve_with`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VpasolveOptions {
    /// The most Newton steps.
    pub max_iterations: usize,
    /// The largest accepted |lhs − rhs| of any equation at the root.
    pub tolerance: f64,
}

impl Default for VpasolveOptions {
    /// 100 steps and a residual tolerance of 10⁻¹⁰.
    fn default() -> VpasolveOptions {
        VpasolveOptions {
            max_iterations: 100,
            tolerance: 1e-10,
        }
    }
}

/// A numeric root found by [`vpasolve`].
#[derive(Debug, Clone, PartialEq)]
pub struct NumericRoot {
    /// (unknown, value) pairs in the order of the unknowns.
    pub values: Vec<(Expr, f64)>,
    /// The largest |lhs − rhs| at the root, by the engine's `eval_f64`.
    pub residual: f64,
    /// The Newton steps taken.
    pub iterations: usize,
}

/// A root of `equations` in `unknowns` near `start` (MATLAB's `vpasolve(eqns, vars, x0)` in
/// double precision), with the default [`VpasolveOptions`].
///
/// ```
/// use symlab_cas::{eq, sym};
/// use symlab_numeric::vpasolve;
/// let [x, y] = [sym("x"), sym("y")];
/// let root = vpasolve(&[eq(x.pow(2) + y.pow(2), 5), eq(x - y, 1)], &[x, y], &[1.0, 0.5]).unwrap();
/// assert!((root.values[0].1 - 2.0).abs() < 1e-12 && (root.values[1].1 - 1.0).abs() < 1e-12);
/// assert!(root.residual <= 1e-10);
/// ```
pub fn vpasolve(
    equations: &[Equation],
    unknowns: &[Expr],
    start: &[f64],
) -> Result<NumericRoot, NumericError> {
    vpasolve_with(equations, unknowns, start, VpasolveOptions::default())
}

/// [`vpasolve`] with explicit options.
pub fn vpasolve_with(
    equations: &[Equation],
    unknowns: &[Expr],
    start: &[f64],
    options: VpasolveOptions,
) -> Result<NumericRoot, NumericError> {
    let n = unknowns.len();
    if equations.len() != n || start.len() != n || n == 0 {
        return Err(NumericError::NewtonProblem(format!(
            "vpasolve needs as many equations as unknowns and one start value per unknown; given {} equations, {} unknowns, {} start values",
            equations.len(),
            n,
            start.len()
        )));
    }
    let failed_math = |error: symlab_cas::MathError| NumericError::NewtonProblem(error.to_string());
    let functions: Vec<Expr> = equations
        .iter()
        .map(|equation| equation.difference())
        .collect::<Result<_, _>>()
        .map_err(failed_math)?;
    let derivatives = jacobian(&functions, unknowns)
        .map_err(|error| NumericError::NewtonProblem(error.to_string()))?;
    let residual_code = CompiledFunction::compile(&functions, unknowns)?;
    let jacobian_code = CompiledFunction::compile(derivatives.entries(), unknowns)?;
    let norm = |values: &[f64]| values.iter().map(|value| value * value).sum::<f64>().sqrt();

    let mut point = start.to_vec();
    let mut residual = residual_code.eval(&point)?;
    let mut iterations = 0;
    loop {
        let finite = residual.iter().all(|value| value.is_finite());
        if finite
            && residual
                .iter()
                .all(|value| value.abs() <= options.tolerance)
        {
            break;
        }
        if !finite || iterations == options.max_iterations {
            return Err(newton_failed(iterations, &residual, "no convergence"));
        }
        let entries = jacobian_code.eval(&point)?;
        let matrix = DMatrix::from_row_slice(n, n, &entries);
        let right = DVector::from_iterator(n, residual.iter().map(|value| -value));
        let Some(step) = matrix.lu().solve(&right) else {
            return Err(newton_failed(
                iterations,
                &residual,
                "the Jacobian is singular at the current point; try another start point",
            ));
        };
        let current_norm = norm(&residual);
        let mut damping = 1.0;
        loop {
            let trial: Vec<f64> = point
                .iter()
                .zip(step.iter())
                .map(|(value, delta)| value + damping * delta)
                .collect();
            let trial_residual = residual_code.eval(&trial)?;
            let trial_norm = norm(&trial_residual);
            if trial_norm.is_finite() && trial_norm <= (1.0 - 1e-4 * damping) * current_norm {
                point = trial;
                residual = trial_residual;
                break;
            }
            damping /= 2.0;
            if damping < 1e-12 {
                return Err(newton_failed(
                    iterations,
                    &residual,
                    "the damped Newton step no longer decreases the residual (a local minimum of ‖F‖ that is not a root?)",
                ));
            }
        }
        iterations += 1;
    }
    let values: HashMap<Expr, f64> = unknowns
        .iter()
        .copied()
        .zip(point.iter().copied())
        .collect();
    let mut largest: f64 = 0.0;
    for function in &functions {
        let value = function
            .eval_f64(&values)
            .map_err(|error| NumericError::NewtonProblem(error.to_string()))?;
        largest = largest.max(value.abs());
    }
    if largest.is_nan() || largest > options.tolerance {
        return Err(newton_failed(
            iterations,
            &[largest],
            "the residual evaluated by the engine is above the tolerance",
        ));
    }
    Ok(NumericRoot {
        values: unknowns.iter().copied().zip(point).collect(),
        residual: largest,
        iterations,
    })
}

fn newton_failed(iterations: usize, residual: &[f64], reason: &str) -> NumericError {
    NumericError::NewtonFailed {
        iterations,
        residual: residual
            .iter()
            .fold(0.0f64, |max, value| max.max(value.abs())),
        reason: reason.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use symlab_cas::{atan, cos, eq, exp, sin, sym};

    fn value_of(root: &NumericRoot, index: usize) -> f64 {
        root.values[index].1
    }

    #[test]
    fn the_start_point_picks_the_root() {
        // x = y + 1 in x² + y² = 5: y² + y − 2 = 0, so (2, 1) and (−1, −2).
        let [x, y] = [sym("x"), sym("y")];
        let equations = [eq(x.pow(2) + y.pow(2), 5), eq(x - y, 1)];
        let near_first = vpasolve(&equations, &[x, y], &[3.0, 3.0]).unwrap();
        assert!((value_of(&near_first, 0) - 2.0).abs() < 1e-12);
        assert!((value_of(&near_first, 1) - 1.0).abs() < 1e-12);
        let near_second = vpasolve(&equations, &[x, y], &[-3.0, -3.0]).unwrap();
        assert!((value_of(&near_second, 0) + 1.0).abs() < 1e-12);
        assert!((value_of(&near_second, 1) + 2.0).abs() < 1e-12);
    }

    #[test]
    fn transcendental_equations() {
        // cos x = x: the Dottie number 0.7390851332151607 (the fixed point of cos).
        let x = sym("x");
        let root = vpasolve(&[eq(cos(x), x)], &[x], &[1.0]).unwrap();
        assert!((value_of(&root, 0) - 0.739_085_133_215_160_7).abs() < 1e-12);
        // x·eˣ = 1: the omega constant W(1) = 0.5671432904097838.
        let root = vpasolve(&[eq(x * exp(x), 1)], &[x], &[2.0]).unwrap();
        assert!((value_of(&root, 0) - 0.567_143_290_409_783_8).abs() < 1e-12);
        // sin x = y, y = x/2: x = 1.895494267033981 (sin x = x/2, the positive root).
        let y = sym("y");
        let root = vpasolve(&[eq(sin(x), y), eq(2 * y, x)], &[x, y], &[2.0, 1.0]).unwrap();
        assert!((value_of(&root, 0) - 1.895_494_267_033_981).abs() < 1e-12);
        assert!((value_of(&root, 1) - 1.895_494_267_033_981 / 2.0).abs() < 1e-12);
    }

    #[test]
    fn damping_rescues_a_start_where_plain_newton_diverges() {
        // atan x = 0 from x₀ = 2: plain Newton, x ↦ x − (1 + x²)·atan x, overshoots to −3.54,
        // then 13.95, … (it diverges for |x₀| above 1.3917); the line search brings it to 0.
        let x = sym("x");
        let root = vpasolve(&[eq(atan(x), 0)], &[x], &[2.0]).unwrap();
        assert!(value_of(&root, 0).abs() < 1e-10);
    }

    #[test]
    fn failures_are_errors_with_the_residual() {
        let x = sym("x");
        // x² + 1 = 0 has no real root: Newton stalls at the minimum of ‖F‖.
        let error = vpasolve(&[eq(x.pow(2) + 1, 0)], &[x], &[1.0]).unwrap_err();
        assert!(
            matches!(error, NumericError::NewtonFailed { .. }),
            "{error}"
        );
        // x² = 1 from 0: the Jacobian 2x vanishes at the start.
        let error = vpasolve(&[eq(x.pow(2), 1)], &[x], &[0.0]).unwrap_err();
        assert!(error.to_string().contains("singular"), "{error}");
        let error = vpasolve(&[eq(x, 1)], &[x, sym("y")], &[0.0, 0.0]).unwrap_err();
        assert!(matches!(error, NumericError::NewtonProblem(_)), "{error}");
    }
}
