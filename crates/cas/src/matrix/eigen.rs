//! Eigenvalues (with multiplicities, exact where a closed form is found) and eigenvectors of
//! exact eigenvalues.
//!
//! Invariant: the eigenvalues are the roots of the characteristic polynomial from Berkowitz's
//! algorithm, found by [`roots_of_coefficients`], so each says whether it is exact or numeric;
//! a triangular matrix's eigenvalues are read off its diagonal (exact, also for symbols).
//! Eigenvectors are computed only for exact real eigenvalues, as the nullspace of `A − λI`.

use crate::expr::Expr;
use crate::matrix::{Matrix, MatrixError};
use crate::solve::{Root, RootValue, roots_of_coefficients};

/// An eigenvalue with its algebraic multiplicity: the same type as a polynomial root, so it
/// says whether it is exact ([`RootValue::Exact`], [`RootValue::ConjugatePair`]) or numeric.
pub type Eigenvalue = Root;

/// An eigenvalue with a basis of its eigenspace.
#[derive(Clone, Debug, PartialEq)]
pub struct Eigenpair {
    /// The eigenvalue and its algebraic multiplicity.
    pub eigenvalue: Eigenvalue,
    /// A basis of the eigenspace (its length is the geometric multiplicity). Empty when the
    /// eigenvalue is not an exact real value (complex pairs and numeric values get no
    /// eigenvectors here).
    pub eigenvectors: Vec<Matrix>,
}

impl Matrix {
    /// The eigenvalues with their algebraic multiplicities (MATLAB's `eig`): exact where the
    /// characteristic polynomial has rational roots, factors over Q into pieces of degree ≤ 2,
    /// or has degree ≤ 2 (symbolic entries too, the discriminant's sign taken from
    /// assumptions); numeric otherwise, and each value says which.
    ///
    /// ```
    /// use symlab_cas::{matrix, RootValue};
    /// let eigenvalues = matrix![[2, 1], [1, 2]].eig().unwrap();
    /// assert_eq!(eigenvalues[0].value, RootValue::Exact(1.into()));
    /// assert_eq!(eigenvalues[1].value, RootValue::Exact(3.into()));
    /// ```
    pub fn eig(&self) -> Result<Vec<Eigenvalue>, MatrixError> {
        self.require_square("eig")?;
        if let Some(diagonal) = self.triangular_diagonal() {
            let mut found: Vec<Eigenvalue> = Vec::new();
            for value in diagonal {
                let value = value.expand()?;
                match found
                    .iter_mut()
                    .find(|earlier| earlier.value == RootValue::Exact(value))
                {
                    Some(earlier) => earlier.multiplicity += 1,
                    None => found.push(Root {
                        value: RootValue::Exact(value),
                        multiplicity: 1,
                    }),
                }
            }
            return Ok(found);
        }
        let mut coefficients = self.charpoly_coefficients()?;
        coefficients.reverse();
        Ok(roots_of_coefficients(&coefficients)?.roots)
    }

    /// The eigenvalues with eigenspace bases for the exact real ones (MATLAB's
    /// `[V, D] = eig(A)`, with multiplicities kept).
    ///
    /// ```
    /// use symlab_cas::{matrix, Matrix};
    /// let pairs = matrix![[2, 1], [1, 2]].eigenvectors().unwrap();
    /// assert_eq!(pairs[0].eigenvectors, vec![Matrix::column([-1, 1])]);
    /// assert_eq!(pairs[1].eigenvectors, vec![Matrix::column([1, 1])]);
    /// ```
    pub fn eigenvectors(&self) -> Result<Vec<Eigenpair>, MatrixError> {
        let mut pairs = Vec::new();
        for eigenvalue in self.eig()? {
            let eigenvectors = match eigenvalue.value {
                RootValue::Exact(value) => {
                    let shifted =
                        self.try_sub(&Matrix::identity(self.n_rows()).try_scale(value)?)?;
                    shifted.expand()?.nullspace()?
                }
                _ => Vec::new(),
            };
            pairs.push(Eigenpair {
                eigenvalue,
                eigenvectors,
            });
        }
        Ok(pairs)
    }

    /// The diagonal, if the matrix is upper or lower triangular.
    fn triangular_diagonal(&self) -> Option<Vec<Expr>> {
        let n = self.n_rows();
        let upper = (0..n).all(|row| (0..row).all(|col| self[(row, col)].is_zero()));
        let lower = (0..n).all(|row| (row + 1..n).all(|col| self[(row, col)].is_zero()));
        (upper || lower).then(|| (0..n).map(|index| self[(index, index)]).collect())
    }
}
