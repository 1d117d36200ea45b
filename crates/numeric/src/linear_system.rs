//! The numeric linear time-invariant model `ẋ = A·x + B·u`, `y = C·x + D·u`: the f64 twin of
//! the engine's symbolic [`StateSpace`], used to simulate a linearisation and by the control
//! views (step, impulse, Bode).
//!
//! **Invariant:** a [`LinearSystem`] always has consistent shapes (A n×n, B n×m, C p×n, D p×m); every constructor checks them and names the pair that does not fit.

use std::cell::RefCell;

use nalgebra::DMatrix;
use symlab_cas::{Matrix, StateSpace};

use crate::ode::{OdeOptions, Trajectory, integrate_ode};
use crate::{NumericError, to_nalgebra};

/// A linear model `ẋ = A·x + B·u`, `y = C·x + D·u` with numeric matrices, e.g. a linearisation
/// in Δx, Δu with the parameters' values substituted.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearSystem {
    a: DMatrix<f64>,
    b: DMatrix<f64>,
    c: DMatrix<f64>,
    d: DMatrix<f64>,
}

impl LinearSystem {
    /// The model with `a` (n×n) and `b` (n×m) whose output is the whole state (C = I, D = 0);
    /// entries must be numbers.
    pub fn new(a: &Matrix, b: &Matrix) -> Result<LinearSystem, NumericError> {
        LinearSystem::from_nalgebra(to_nalgebra(a)?, to_nalgebra(b)?)
    }

    /// The numeric form of a symbolic model; every entry of its four matrices must be a
    /// number.
    pub fn from_state_space(model: &StateSpace) -> Result<LinearSystem, NumericError> {
        LinearSystem::from_nalgebra_matrices(
            to_nalgebra(&model.a)?,
            to_nalgebra(&model.b)?,
            to_nalgebra(&model.c)?,
            to_nalgebra(&model.d)?,
        )
    }

    /// The model from nalgebra matrices `a` and `b`, output the whole state (C = I, D = 0).
    pub fn from_nalgebra(a: DMatrix<f64>, b: DMatrix<f64>) -> Result<LinearSystem, NumericError> {
        let (n, m) = (a.nrows(), b.ncols());
        LinearSystem::from_nalgebra_matrices(a, b, DMatrix::identity(n, n), DMatrix::zeros(n, m))
    }

    /// The model from its four nalgebra matrices.
    pub fn from_nalgebra_matrices(
        a: DMatrix<f64>,
        b: DMatrix<f64>,
        c: DMatrix<f64>,
        d: DMatrix<f64>,
    ) -> Result<LinearSystem, NumericError> {
        if !a.is_square() {
            return Err(NumericError::NotSquare {
                operation: "a linear system ẋ = A·x + B·u",
                shape: a.shape(),
            });
        }
        let mismatch = |left: &DMatrix<f64>, right: &DMatrix<f64>| NumericError::ShapeMismatch {
            a_shape: left.shape(),
            b_shape: right.shape(),
        };
        if b.nrows() != a.nrows() || c.ncols() != a.nrows() {
            return Err(mismatch(&a, if b.nrows() != a.nrows() { &b } else { &c }));
        }
        if d.shape() != (c.nrows(), b.ncols()) {
            return Err(mismatch(&c, &d));
        }
        Ok(LinearSystem { a, b, c, d })
    }

    /// The number of states.
    pub fn n_states(&self) -> usize {
        self.a.nrows()
    }

    /// The number of inputs.
    pub fn n_inputs(&self) -> usize {
        self.b.ncols()
    }

    /// The number of outputs.
    pub fn n_outputs(&self) -> usize {
        self.c.nrows()
    }

    /// The system matrix A.
    pub fn a(&self) -> &DMatrix<f64> {
        &self.a
    }

    /// The input matrix B.
    pub fn b(&self) -> &DMatrix<f64> {
        &self.b
    }

    /// The output matrix C.
    pub fn c(&self) -> &DMatrix<f64> {
        &self.c
    }

    /// The feedthrough matrix D.
    pub fn d(&self) -> &DMatrix<f64> {
        &self.d
    }

    /// The four matrices `(A, B, C, D)`, taken out of the model.
    pub fn into_matrices(self) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
        (self.a, self.b, self.c, self.d)
    }

    /// Integrates the state from `initial` over `interval` with the input `input(t, u)`, as
    /// [`MassMatrixModel::simulate`](crate::MassMatrixModel::simulate) does.
    pub fn simulate(
        &self,
        interval: (f64, f64),
        initial: &[f64],
        input: impl Fn(f64, &mut [f64]),
        options: OdeOptions,
    ) -> Result<Trajectory, NumericError> {
        let n = self.n_states();
        if initial.len() != n {
            return Err(NumericError::OdeProblem(format!(
                "the initial state has {} entries, the model's state {n}",
                initial.len()
            )));
        }
        let input_values = RefCell::new(vec![0.0; self.n_inputs()]);
        integrate_ode(
            |time, state, derivative| {
                let mut input_values = input_values.borrow_mut();
                input(time, &mut input_values);
                for (row, slot) in derivative.iter_mut().enumerate() {
                    let free: f64 = (0..n).map(|col| self.a[(row, col)] * state[col]).sum();
                    let forced: f64 = input_values
                        .iter()
                        .enumerate()
                        .map(|(col, value)| self.b[(row, col)] * value)
                        .sum();
                    *slot = free + forced;
                }
            },
            interval,
            initial,
            options,
        )
    }
}

#[cfg(test)]
mod tests {
    use symlab_cas::Expr;

    use super::*;

    #[test]
    fn the_linear_simulation_matches_the_closed_form_of_a_forced_oscillator() {
        // ẋ₁ = x₂, ẋ₂ = −4x₁ + u with u = 1 from x(0) = [1, 0]:
        // x₁(t) = 1/4 + (3/4)·cos 2t, x₂(t) = −(3/2)·sin 2t.
        let a = Matrix::try_from_rows(vec![
            vec![Expr::zero(), Expr::one()],
            vec![Expr::integer(-4), Expr::zero()],
        ])
        .unwrap();
        let b = Matrix::column([0, 1]);
        let system = LinearSystem::new(&a, &b).unwrap();
        assert_eq!((system.n_states(), system.n_inputs()), (2, 1));
        let trajectory = system
            .simulate(
                (0.0, 5.0),
                &[1.0, 0.0],
                |_, input| input[0] = 1.0,
                OdeOptions::default(),
            )
            .unwrap();
        for (time, state) in trajectory.times.iter().zip(&trajectory.states) {
            let exact = [0.25 + 0.75 * (2.0 * time).cos(), -1.5 * (2.0 * time).sin()];
            assert!((state[0] - exact[0]).abs() < 1e-7, "t = {time}");
            assert!((state[1] - exact[1]).abs() < 1e-7, "t = {time}");
        }
    }

    #[test]
    fn a_symbolic_model_becomes_numeric_with_its_output_equation() {
        // ẋ = −2x + u, y = 3x + u/2.
        let model = StateSpace::new(
            Matrix::column([-2]),
            Matrix::column([1]),
            Matrix::column([3]),
            Matrix::column([symlab_cas::rat(1, 2)]),
        )
        .unwrap();
        let system = LinearSystem::from_state_space(&model).unwrap();
        assert_eq!(
            (system.n_states(), system.n_inputs(), system.n_outputs()),
            (1, 1, 1)
        );
        assert_eq!(
            [
                system.a()[(0, 0)],
                system.b()[(0, 0)],
                system.c()[(0, 0)],
                system.d()[(0, 0)]
            ],
            [-2.0, 1.0, 3.0, 0.5]
        );
    }

    #[test]
    fn a_model_without_outputs_observes_its_whole_state() {
        let a = Matrix::try_from_rows(vec![
            vec![Expr::zero(), Expr::one()],
            vec![Expr::integer(-4), Expr::zero()],
        ])
        .unwrap();
        let system = LinearSystem::new(&a, &Matrix::column([0, 1])).unwrap();
        assert_eq!(system.c(), &DMatrix::<f64>::identity(2, 2));
        assert_eq!(system.d(), &DMatrix::<f64>::zeros(2, 1));
    }

    #[test]
    fn shapes_that_do_not_fit_are_named() {
        let error = LinearSystem::from_nalgebra_matrices(
            DMatrix::identity(2, 2),
            DMatrix::zeros(2, 1),
            DMatrix::zeros(1, 2),
            DMatrix::zeros(2, 2),
        )
        .unwrap_err();
        assert_eq!(
            error,
            NumericError::ShapeMismatch {
                a_shape: (1, 2),
                b_shape: (2, 2)
            }
        );
    }
}
