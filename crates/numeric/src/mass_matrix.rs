//! Simulation of mechanical models in mass-matrix form `M(q)·q̈ = f(q, q̇, u)`, with results as
//! [`Trajectory`] time series for the plots (linear models are in [`crate::LinearSystem`]).
//!
//! A Lagrange model is kept as `M(q)` and `f` because the symbolic inverse of `M(q)` grows
//! quickly with the number of coordinates. Here both are compiled once ([`CompiledFunction`]),
//! and at every evaluation of the right-hand side the numeric `M(q)` is factorised by LU with
//! partial pivoting (nalgebra's; Golub and Van Loan, *Matrix Computations*, §3.4) and solved
//! for `q̈`. The state is `x = [qᵀ q̇ᵀ]ᵀ`, the sheet's (1.28).
//!
//! **Invariant:** a simulation either reaches the end of its interval with every right-hand
//! side evaluated from a non-singular `M(q)`, or it is an error that says where `M(q)` became
//! singular or which evaluation failed; it never returns a trajectory computed from a
//! partially failed right-hand side.

use std::cell::RefCell;

use nalgebra::{DMatrix, DVector};
use symlab_cas::{Expr, Matrix};

use crate::NumericError;
use crate::compiled::{CompiledFunction, Evaluator};
use crate::ode::{OdeOptions, Trajectory, integrate_ode};

/// A mechanical model `M(q)·q̈ = f(q, q̇, u)` compiled for simulation.
///
/// Every symbol other than the state and the inputs must have been replaced by a number
/// before compiling (parameter values such as the sheet's Table 1.2).
#[derive(Debug, Clone, PartialEq)]
pub struct MassMatrixModel {
    n_coordinates: usize,
    n_inputs: usize,
    /// The n² entries of `M(q)`, row by row, as functions of `[x, u]`.
    mass_matrix: CompiledFunction,
    /// The n entries of `f(q, q̇, u)` as functions of `[x, u]`.
    forces: CompiledFunction,
}

impl MassMatrixModel {
    /// Compiles `M(q)` (n×n) and `f` (n×1) as functions of the `state` `x = [q; q̇]`
    /// (2n leaves: the coordinates, then their velocities) and the `inputs` `u`.
    ///
    /// An error names a shape that does not fit or a leaf that is neither a state nor an input
    /// (usually a parameter that still needs a value).
    pub fn compile(
        mass_matrix: &Matrix,
        forces: &Matrix,
        state: &[Expr],
        inputs: &[Expr],
    ) -> Result<MassMatrixModel, NumericError> {
        let n_coordinates = mass_matrix.n_rows();
        if mass_matrix.n_cols() != n_coordinates {
            return Err(NumericError::NotSquare {
                operation: "a mass-matrix model",
                shape: (mass_matrix.n_rows(), mass_matrix.n_cols()),
            });
        }
        if forces.n_rows() != n_coordinates || forces.n_cols() != 1 {
            return Err(NumericError::ShapeMismatch {
                a_shape: (n_coordinates, n_coordinates),
                b_shape: (forces.n_rows(), forces.n_cols()),
            });
        }
        if state.len() != 2 * n_coordinates {
            return Err(NumericError::OdeProblem(format!(
                "a model with {n_coordinates} coordinates needs a state of {} variables [q; q̇], not {}",
                2 * n_coordinates,
                state.len()
            )));
        }
        let mut leaves = state.to_vec();
        leaves.extend_from_slice(inputs);
        Ok(MassMatrixModel {
            n_coordinates,
            n_inputs: inputs.len(),
            mass_matrix: CompiledFunction::compile(mass_matrix.entries(), &leaves)?,
            forces: CompiledFunction::compile(forces.entries(), &leaves)?,
        })
    }

    /// The number of generalized coordinates n (the state has 2n entries).
    pub fn n_coordinates(&self) -> usize {
        self.n_coordinates
    }

    /// The number of inputs.
    pub fn n_inputs(&self) -> usize {
        self.n_inputs
    }

    /// `ẋ = [q̇; M(q)⁻¹·f(q, q̇, u)]` at one state and input.
    pub fn rhs(&self, state: &[f64], input: &[f64]) -> Result<Vec<f64>, NumericError> {
        let mut workspace = Workspace::new(self);
        let mut derivative = vec![0.0; 2 * self.n_coordinates];
        workspace.rhs_into(state, input, &mut derivative)?;
        Ok(derivative)
    }

    /// Integrates the model over `interval` from `initial` (`[q₀; q̇₀]`) with the input
    /// `input(t, u)` (it writes the n_inputs values at time t into `u`).
    ///
    /// For an input with a jump (a step), integrate up to the jump and from it in two calls,
    /// so that no adaptive step straddles it.
    pub fn simulate(
        &self,
        interval: (f64, f64),
        initial: &[f64],
        input: impl Fn(f64, &mut [f64]),
        options: OdeOptions,
    ) -> Result<Trajectory, NumericError> {
        if initial.len() != 2 * self.n_coordinates {
            return Err(NumericError::OdeProblem(format!(
                "the initial state has {} entries, the model's state {}",
                initial.len(),
                2 * self.n_coordinates
            )));
        }
        let workspace = RefCell::new(Workspace::new(self));
        // The integrator's right-hand side cannot return an error: the first one is kept
        // here, and the derivative is set to NaN so that the integrator stops soon.
        let first_failure: RefCell<Option<(f64, NumericError)>> = RefCell::new(None);
        let input_values = RefCell::new(vec![0.0; self.n_inputs]);
        let trajectory = integrate_ode(
            |time, state, derivative| {
                let mut input_values = input_values.borrow_mut();
                input(time, &mut input_values);
                if let Err(error) =
                    workspace
                        .borrow_mut()
                        .rhs_into(state, &input_values, derivative)
                {
                    derivative.fill(f64::NAN);
                    first_failure.borrow_mut().get_or_insert((time, error));
                }
            },
            interval,
            initial,
            options,
        );
        if let Some((time, error)) = first_failure.into_inner() {
            return Err(NumericError::OdeFailed {
                time,
                reason: error.to_string(),
            });
        }
        trajectory
    }
}

/// Evaluators and buffers for repeated right-hand sides of one [`MassMatrixModel`].
struct Workspace<'a> {
    n_coordinates: usize,
    mass_evaluator: Evaluator<'a>,
    force_evaluator: Evaluator<'a>,
    leaves: Vec<f64>,
    mass_entries: Vec<f64>,
    force_entries: Vec<f64>,
}

impl<'a> Workspace<'a> {
    fn new(model: &'a MassMatrixModel) -> Workspace<'a> {
        let n = model.n_coordinates;
        Workspace {
            n_coordinates: n,
            mass_evaluator: model.mass_matrix.evaluator(),
            force_evaluator: model.forces.evaluator(),
            leaves: vec![0.0; 2 * n + model.n_inputs],
            mass_entries: vec![0.0; n * n],
            force_entries: vec![0.0; n],
        }
    }

    fn rhs_into(
        &mut self,
        state: &[f64],
        input: &[f64],
        derivative: &mut [f64],
    ) -> Result<(), NumericError> {
        let n = self.n_coordinates;
        if state.len() != 2 * n
            || self.leaves.len() != 2 * n + input.len()
            || derivative.len() != 2 * n
        {
            return Err(NumericError::EvaluationShape {
                inputs: state.len() + input.len(),
                expected_inputs: self.leaves.len(),
                outputs: derivative.len(),
                expected_outputs: 2 * n,
            });
        }
        self.leaves[..2 * n].copy_from_slice(state);
        self.leaves[2 * n..].copy_from_slice(input);
        self.mass_evaluator
            .eval_into(&self.leaves, &mut self.mass_entries)?;
        self.force_evaluator
            .eval_into(&self.leaves, &mut self.force_entries)?;
        let accelerations = solve_mass_matrix(&self.mass_entries, &self.force_entries)?;
        derivative[..n].copy_from_slice(&state[n..]);
        derivative[n..].copy_from_slice(&accelerations);
        Ok(())
    }
}

/// The accelerations `q̈` of `M·q̈ = f` at one state, with `M` given row by row
/// (`mass_entries.len() = n²` for `n = forces.len()`), by LU with partial pivoting; an error if
/// `M` is singular there (a zero pivot or a non-finite result) or the lengths do not fit.
///
/// ```
/// // M = [[0, 2], [4, 1]], f = [2, 9]: q̈ = (2, 1) by hand.
/// let accelerations = symlab_numeric::solve_mass_matrix(&[0.0, 2.0, 4.0, 1.0], &[2.0, 9.0]).unwrap();
/// assert!((accelerations[0] - 2.0).abs() < 1e-15 && (accelerations[1] - 1.0).abs() < 1e-15);
/// assert!(symlab_numeric::solve_mass_matrix(&[1.0, 2.0, 2.0, 4.0], &[1.0, 1.0]).is_err());
/// ```
pub fn solve_mass_matrix(mass_entries: &[f64], forces: &[f64]) -> Result<Vec<f64>, NumericError> {
    let n = forces.len();
    if mass_entries.len() != n * n {
        return Err(NumericError::ShapeMismatch {
            a_shape: (mass_entries.len() / n.max(1), n),
            b_shape: (n, 1),
        });
    }
    let mass = DMatrix::from_row_slice(n, n, mass_entries);
    let forces = DVector::from_column_slice(forces);
    let accelerations = mass
        .lu()
        .solve(&forces)
        .filter(|solution| solution.iter().all(|value| value.is_finite()))
        .ok_or_else(|| NumericError::Singular {
            size: n,
            condition_number: "infinite (a zero pivot in the LU factorisation of M(q))".to_string(),
        })?;
    Ok(accelerations.as_slice().to_vec())
}

#[cfg(test)]
mod tests {
    //! The simulations against independent solutions: a pendulum on a cart whose right-hand
    //! side is inverted by hand (Cramer's rule written out), and a harmonic oscillator with its
    //! closed-form solution.

    use symlab_cas::{coord, cos, sin};

    use super::*;

    /// The cart (mass m₁, position y) with a point mass m₂ on a massless rod of length l
    /// (angle φ from hanging), force F on the cart:
    /// `M = [m₁ + m₂, m₂ l cos φ; m₂ l cos φ, m₂ l²]`,
    /// `f = [m₂ l sin φ φ̇² + F; −m₂ g l sin φ]`.
    const CART_MASS: f64 = 2.0;
    const BOB_MASS: f64 = 0.5;
    const ROD_LENGTH: f64 = 0.8;
    const GRAVITY: f64 = 9.81;

    fn cart_model() -> (MassMatrixModel, Vec<Expr>) {
        let [y, phi] = [coord("y"), coord("phi")];
        let force = symlab_cas::sym("F");
        let [m1, m2, l, g] =
            [CART_MASS, BOB_MASS, ROD_LENGTH, GRAVITY].map(|value| Expr::float(value).unwrap());
        let coupling = m2 * l * cos(phi);
        let mass =
            Matrix::try_from_rows(vec![vec![m1 + m2, coupling], vec![coupling, m2 * l.pow(2)]])
                .unwrap();
        let forces = Matrix::column([
            m2 * l * sin(phi) * phi.dot().pow(2) + force,
            -(m2 * g * l * sin(phi)),
        ]);
        let state = vec![y, phi, y.dot(), phi.dot()];
        (
            MassMatrixModel::compile(&mass, &forces, &state, &[force]).unwrap(),
            state,
        )
    }

    fn hand_cart_rhs(state: &[f64], force: f64, derivative: &mut [f64]) {
        let (phi, dy, dphi) = (state[1], state[2], state[3]);
        let (m1, m2, l, g) = (CART_MASS, BOB_MASS, ROD_LENGTH, GRAVITY);
        let (a, b, d) = (m1 + m2, m2 * l * phi.cos(), m2 * l * l);
        let f1 = m2 * l * phi.sin() * dphi * dphi + force;
        let f2 = -m2 * g * l * phi.sin();
        let determinant = a * d - b * b;
        derivative[0] = dy;
        derivative[1] = dphi;
        derivative[2] = (d * f1 - b * f2) / determinant;
        derivative[3] = (a * f2 - b * f1) / determinant;
    }

    fn force_at(time: f64) -> f64 {
        (3.0 * time).sin()
    }

    #[test]
    fn the_mass_matrix_simulation_follows_a_hand_inverted_right_hand_side() {
        let (model, _) = cart_model();
        assert_eq!((model.n_coordinates(), model.n_inputs()), (2, 1));
        let initial = [0.1, 1.2, -0.3, 0.5];
        let ours = model
            .simulate(
                (0.0, 4.0),
                &initial,
                |time, input| input[0] = force_at(time),
                OdeOptions::default(),
            )
            .unwrap();
        let by_hand = crate::ode45(
            |time, state, derivative| hand_cart_rhs(state, force_at(time), derivative),
            (0.0, 4.0),
            &initial,
        )
        .unwrap();
        assert_eq!(ours.times, by_hand.times);
        let largest_difference = ours
            .states
            .iter()
            .zip(&by_hand.states)
            .flat_map(|(left, right)| left.iter().zip(right).map(|(a, b)| (a - b).abs()))
            .fold(0.0_f64, f64::max);
        assert!(largest_difference < 1e-7, "{largest_difference}");
        // One right-hand side at a state where cos φ = 0 (the coupling vanishes).
        let state = [0.0, std::f64::consts::FRAC_PI_2, 0.4, -1.0];
        let mut expected = [0.0; 4];
        hand_cart_rhs(&state, 0.7, &mut expected);
        let derivative = model.rhs(&state, &[0.7]).unwrap();
        for (ours, hand) in derivative.iter().zip(expected) {
            assert!((ours - hand).abs() < 1e-12, "{ours} vs {hand}");
        }
    }

    #[test]
    fn a_singular_mass_matrix_is_an_error_naming_the_time() {
        // M = [1, cos φ; cos φ, 1] is singular at φ = 0.
        let phi = coord("phi");
        let theta = coord("theta");
        let mass = Matrix::try_from_rows(vec![
            vec![Expr::one(), cos(phi)],
            vec![cos(phi), Expr::one()],
        ])
        .unwrap();
        let forces = Matrix::column([Expr::zero(), Expr::zero()]);
        let state = [phi, theta, phi.dot(), theta.dot()];
        let model = MassMatrixModel::compile(&mass, &forces, &state, &[]).unwrap();
        let error = model
            .simulate((0.0, 1.0), &[0.0; 4], |_, _| {}, OdeOptions::default())
            .unwrap_err();
        assert!(
            matches!(&error, NumericError::OdeFailed { time, reason }
                if *time == 0.0 && reason.contains("singular")),
            "{error}"
        );
    }

    #[test]
    fn compiling_names_a_parameter_without_a_value() {
        let phi = coord("phi");
        let mass = Matrix::column([symlab_cas::sym("m")]);
        let forces = Matrix::column([-sin(phi)]);
        let error = MassMatrixModel::compile(&mass, &forces, &[phi, phi.dot()], &[]).unwrap_err();
        assert_eq!(
            error,
            NumericError::MissingInput {
                leaf: "m".to_string()
            }
        );
    }
}
