//! State-space models ẋ = A x + B u, y = C x + D u (MATLAB's `ss`): built from matrices or
//! from an n-th order linear ODE, with eigenvalues, stability, transfer function and the
//! state-transition matrix e^{At}.
//!
//! **Invariant:** a `StateSpace` always has consistent shapes: A is n×n, B is n×m, C is p×n
//! and D is p×m; `new` checks them and names the mismatch.

use crate::dsolve::classify::linear_operator;
use crate::dsolve::{DsolveError, Stability, stability_of};
use crate::equation::Equation;
use crate::expr::Expr;
use crate::matrix::{Eigenvalue, Matrix, MatrixError};

/// A linear time-invariant model in state-space form.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct StateSpace {
    /// The system matrix A (n×n).
    pub a: Matrix,
    /// The input matrix B (n×m).
    pub b: Matrix,
    /// The output matrix C (p×n).
    pub c: Matrix,
    /// The feedthrough matrix D (p×m).
    pub d: Matrix,
}

/// MATLAB's `ss(A, B, C, D)`.
pub fn ss(a: Matrix, b: Matrix, c: Matrix, d: Matrix) -> Result<StateSpace, MatrixError> {
    StateSpace::new(a, b, c, d)
}

impl StateSpace {
    /// A model from its four matrices; shapes must fit.
    pub fn new(a: Matrix, b: Matrix, c: Matrix, d: Matrix) -> Result<StateSpace, MatrixError> {
        if !a.is_square() {
            return Err(MatrixError::NotSquare {
                operation: "ss (the matrix A)",
                shape: a.shape(),
            });
        }
        let n = a.n_rows();
        let mismatch = |operation: &'static str, left: (usize, usize), right: (usize, usize)| {
            MatrixError::ShapeMismatch {
                operation,
                left,
                right,
            }
        };
        if b.n_rows() != n {
            return Err(mismatch(
                "ss (A and B need the same number of rows)",
                a.shape(),
                b.shape(),
            ));
        }
        if c.n_cols() != n {
            return Err(mismatch(
                "ss (C needs one column per state)",
                a.shape(),
                c.shape(),
            ));
        }
        if d.shape() != (c.n_rows(), b.n_cols()) {
            return Err(mismatch(
                "ss (D must be outputs × inputs)",
                (c.n_rows(), b.n_cols()),
                d.shape(),
            ));
        }
        Ok(StateSpace { a, b, c, d })
    }

    /// The model of the n-th order ODE for `name`(t) with the states y, ẏ, …, y⁽ⁿ⁻¹⁾, the
    /// input `input` (which must enter the right-hand side linearly) and the output y.
    pub fn from_ode(
        equation: &Equation,
        name: &str,
        t: Expr,
        input: Expr,
    ) -> Result<StateSpace, DsolveError> {
        let operator = linear_operator(equation, name, t)?;
        let n = operator.order() as usize;
        let input_gain = operator.forcing.coeff(input, 1)?;
        let rest = (operator.forcing - input_gain * input).expand()?;
        if !rest.is_zero() || input_gain.has(input) || input_gain.has(t) {
            return Err(DsolveError::UnsupportedForcing {
                term: rest.to_input(),
            });
        }
        let leading = operator.coefficients[n];
        let mut a = Matrix::zeros(n, n);
        for row in 0..n.saturating_sub(1) {
            a[(row, row + 1)] = Expr::from(1);
        }
        for column in 0..n {
            a[(n - 1, column)] = (-operator.coefficients[column] / leading).expand()?;
        }
        let mut b = Matrix::zeros(n, 1);
        b[(n - 1, 0)] = (input_gain / leading).expand()?;
        let mut c = Matrix::zeros(1, n);
        c[(0, 0)] = Expr::from(1);
        Ok(StateSpace {
            a,
            b,
            c,
            d: Matrix::zeros(1, 1),
        })
    }

    /// Number of states n.
    pub fn n_states(&self) -> usize {
        self.a.n_rows()
    }

    /// The eigenvalues of A.
    pub fn eigenvalues(&self) -> Result<Vec<Eigenvalue>, MatrixError> {
        self.a.eig()
    }

    /// Stability from the eigenvalues of A.
    pub fn stability(&self) -> Result<Stability, MatrixError> {
        Ok(stability_of(&self.eigenvalues()?))
    }

    /// The transfer matrix G(s) = C (sI − A)⁻¹ B + D.
    pub fn transfer_function(&self, s: Expr) -> Result<Matrix, MatrixError> {
        let resolvent = (Matrix::identity(self.n_states()) * s - self.a.clone()).inv()?;
        Ok((self.c.clone() * resolvent * self.b.clone() + self.d.clone()).expand()?)
    }

    /// The state-transition matrix e^{At}.
    pub fn state_transition(&self, t: Expr) -> Result<Matrix, MatrixError> {
        self.a.expm(t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{eq, func, func_derivative, in_open, matrix, rat, sym, time};

    #[test]
    fn the_lab_ode_becomes_the_companion_model() {
        // ½ÿ + 2αẏ + 4y = γ: ẋ₁ = x₂, ẋ₂ = −8x₁ − 4αx₂ + 2γ (by hand).
        let t = time();
        let (alpha, gamma) = (sym("alpha").assume(in_open(0, 1)), sym("gamma"));
        let ode = eq(
            rat(1, 2) * func_derivative("y", 2, t)
                + 2 * alpha * func_derivative("y", 1, t)
                + 4 * func("y", t),
            gamma,
        );
        let model = StateSpace::from_ode(&ode, "y", t, gamma).unwrap();
        assert_eq!(model.a, matrix![[0, 1], [-8, -4 * alpha]]);
        assert_eq!(model.b, Matrix::column([0, 2]));
        assert_eq!(model.c, Matrix::row([1, 0]));
        assert_eq!(model.stability().unwrap(), Stability::AsymptoticallyStable);
        // G(s) = 2/(s² + 4αs + 8), checked at sample points.
        let s = sym("s");
        let transfer = model.transfer_function(s).unwrap()[(0, 0)];
        assert!(
            (transfer - 2 / (s.pow(2) + 4 * alpha * s + 8)).is_zero_numerically(),
            "{}",
            transfer.to_plain()
        );
    }

    #[test]
    fn shapes_are_checked_and_named() {
        let error = ss(
            matrix![[0, 1], [2, 3]],
            Matrix::column([1, 2, 3]),
            Matrix::row([1, 0]),
            Matrix::zeros(1, 1),
        )
        .unwrap_err();
        assert!(error.to_string().contains("same number of rows"), "{error}");
        let error = ss(
            matrix![[0, 1], [2, 3]],
            Matrix::column([0, 1]),
            Matrix::row([1, 0]),
            Matrix::zeros(2, 2),
        )
        .unwrap_err();
        assert!(error.to_string().contains("outputs × inputs"), "{error}");
    }

    #[test]
    fn an_unstable_model_is_called_unstable() {
        let model = ss(
            matrix![[0, 1], [2, -1]],
            Matrix::column([0, 1]),
            Matrix::row([1, 0]),
            Matrix::zeros(1, 1),
        )
        .unwrap();
        assert_eq!(model.stability().unwrap(), Stability::Unstable);
    }
}
