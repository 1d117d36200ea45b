//! Eigenvalues (with multiplicities, exact where a closed form is found) and eigenvectors of
//! exact eigenvalues.
//!
//! Invariant: the eigenvalues are the roots of the characteristic polynomial from Berkowitz's
//! algorithm, found by [`roots_of_coefficients`], so each says whether it is exact or numeric.
//! A block-triangular matrix is split into its diagonal blocks first (its characteristic
//! polynomial is their product), so a triangular matrix's eigenvalues are read off its
//! diagonal, exact also for symbolic entries.
//! Eigenvectors are computed only for exact real eigenvalues, as the nullspace of `A − λI`.

use crate::matrix::{Matrix, MatrixError};
use crate::solve::{Root, RootValue, roots_of_coefficients, sort_roots};
use crate::verify::{
    Check, CheckMethod, Mismatch, Verified, check_eigenvalues, check_eigenvectors,
};

/// The mismatch of a check as the error of `operation`.
pub(crate) fn unverified(operation: &'static str) -> impl Fn(Mismatch) -> MatrixError {
    move |mismatch| MatrixError::Unverified {
        operation,
        detail: mismatch.detail,
    }
}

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

/// True if the two exact values are equal: structurally, or because their difference cancels
/// to 0 in the rational normal form (eigenvalues of different blocks may be written
/// differently, 1 and (x² − 1)/(x − 1) − x). Numeric values are never merged.
fn same_exact_value(left: &RootValue, right: &RootValue) -> bool {
    let cancels = |left: crate::expr::Expr, right: crate::expr::Expr| {
        left == right
            || (left - right)
                .expand()
                .ok()
                .and_then(|difference| crate::rational_function::cancel(difference).ok())
                .is_some_and(|difference| difference.is_zero())
    };
    match (left, right) {
        (RootValue::Exact(left), RootValue::Exact(right)) => cancels(*left, *right),
        (
            RootValue::ConjugatePair {
                real_part: left_real,
                imaginary_part: left_imaginary,
            },
            RootValue::ConjugatePair {
                real_part: right_real,
                imaginary_part: right_imaginary,
            },
        ) => cancels(*left_real, *right_real) && cancels(*left_imaginary, *right_imaginary),
        _ => false,
    }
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
        Ok(self.eig_verified()?.value)
    }

    /// The eigenvalues with the check they passed: each is a root of det(λI − A) of at least
    /// its claimed multiplicity (exactly, conjugate pairs with i² = −1; numeric values to a
    /// relative 10⁻⁸), distinct values are shown to differ, and the multiplicities add up to
    /// n. A failure is [`MatrixError::Unverified`].
    ///
    /// ```
    /// use symlab_cas::matrix;
    /// let eigenvalues = matrix![[0, -2], [2, 0]].eig_verified().unwrap();
    /// assert_eq!(eigenvalues.check.to_string(), "checked: det(A − λI) = 0 exactly for each eigenvalue");
    /// ```
    pub fn eig_verified(&self) -> Result<Verified<Vec<Eigenvalue>>, MatrixError> {
        let eigenvalues = self.eig_unverified()?;
        let check = check_eigenvalues(self, &eigenvalues).map_err(unverified("eig"))?;
        Ok(Verified {
            value: eigenvalues,
            check,
        })
    }

    /// The eigenvalues, unchecked.
    fn eig_unverified(&self) -> Result<Vec<Eigenvalue>, MatrixError> {
        self.require_square("eig")?;
        let mut found: Vec<Eigenvalue> = Vec::new();
        for block in self.diagonal_blocks() {
            let block_values = if block.n_rows() == 1 {
                vec![Root {
                    value: RootValue::Exact(block[(0, 0)].expand()?),
                    multiplicity: 1,
                }]
            } else {
                let mut coefficients = block.charpoly_coefficients()?;
                coefficients.reverse();
                roots_of_coefficients(&coefficients)?.roots
            };
            for root in block_values {
                match found
                    .iter_mut()
                    .find(|earlier| same_exact_value(&earlier.value, &root.value))
                {
                    Some(earlier) => earlier.multiplicity += root.multiplicity,
                    None => found.push(root),
                }
            }
        }
        sort_roots(&mut found);
        Ok(found)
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
        Ok(self.eigenvectors_verified()?.value)
    }

    /// The eigenpairs with the check they passed: the eigenvalues as in
    /// [`Matrix::eig_verified`], and A·v = λ·v with v ≠ 0 for every eigenvector.
    pub fn eigenvectors_verified(&self) -> Result<Verified<Vec<Eigenpair>>, MatrixError> {
        let verified_values = self.eig_verified()?;
        let pairs = self.eigenvectors_of(verified_values.value)?;
        let mut check = Check::Exact {
            method: CheckMethod::EigenvectorEquation,
        };
        for pair in &pairs {
            if let RootValue::Exact(value) = pair.eigenvalue.value {
                let evidence = check_eigenvectors(self, value, &pair.eigenvectors)
                    .map_err(unverified("eigenvectors"))?;
                check = check.weakest(evidence);
            }
        }
        Ok(Verified {
            value: pairs,
            check: check.and(verified_values.check),
        })
    }

    /// The eigenspaces of the given eigenvalues, unchecked.
    fn eigenvectors_of(&self, eigenvalues: Vec<Eigenvalue>) -> Result<Vec<Eigenpair>, MatrixError> {
        let mut pairs = Vec::new();
        for eigenvalue in eigenvalues {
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

    /// The diagonal blocks of a block-triangular form without reordering: the matrix is split
    /// at the first `k` where the block below (or above) the diagonal blocks `..k` and `k..` is
    /// zero, recursively. The eigenvalues are those of the blocks (the characteristic
    /// polynomial factors accordingly), so a triangular matrix gives its diagonal entries.
    fn diagonal_blocks(&self) -> Vec<Matrix> {
        let n = self.n_rows();
        for k in 1..n {
            let lower_zero = (k..n).all(|row| (0..k).all(|col| self[(row, col)].is_zero()));
            let upper_zero = (0..k).all(|row| (k..n).all(|col| self[(row, col)].is_zero()));
            if lower_zero || upper_zero {
                let head: Vec<usize> = (0..k).collect();
                let tail: Vec<usize> = (k..n).collect();
                let mut blocks = Vec::new();
                for indices in [head, tail] {
                    if let Some(block) = self.select(&indices, &indices) {
                        blocks.extend(block.diagonal_blocks());
                    }
                }
                return blocks;
            }
        }
        vec![self.clone()]
    }
}
