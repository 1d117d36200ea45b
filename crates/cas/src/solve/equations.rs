//! `solve`: equations in named unknowns, linear systems (the coefficient matrix is extracted
//! from the equations) and single polynomial equations.
//!
//! Invariant: an equation is accepted as linear only if, after expansion, `lhs − rhs` is
//! exactly `Σ cⱼ·xⱼ + c₀` with every `cⱼ` and `c₀` free of the unknowns; anything else is a
//! [`SolveError::Nonlinear`] naming the first offending term.

use std::borrow::Borrow;

use crate::equation::Equation;
use crate::expr::{Expr, Node};
use crate::matrix::Matrix;
use crate::solve::polynomial_system::solve_polynomial_system;
use crate::solve::verify::check_residuals;
use crate::solve::{
    LinSolution, LinearSystemAnalysis, PolynomialRoots, PolynomialSystem, RootValue, SolveError,
    Verification, linsolve_unverified, roots,
};
use crate::verify::{CheckMethod, Verified};

/// What [`solve`] found.
#[derive(Clone, Debug, PartialEq)]
pub enum SolveOutcome {
    /// A linear system: the extracted `A·x = b` and its analysis.
    Linear {
        /// The unknowns, in the order of the columns of `coefficients`.
        unknowns: Vec<Expr>,
        /// The coefficient matrix `A`.
        coefficients: Matrix,
        /// The right-hand side `b`.
        right_hand_side: Matrix,
        /// The solution and its ranks (boxed: it is much larger than the other variant).
        analysis: Box<LinearSystemAnalysis>,
    },
    /// One polynomial equation (degree ≥ 2) in one unknown.
    Polynomial {
        /// The unknown.
        unknown: Expr,
        /// Its roots.
        roots: PolynomialRoots,
    },
    /// Polynomial equations in several unknowns with finitely many solutions (boxed: it is
    /// larger than the other variants).
    PolynomialSystem(Box<PolynomialSystem>),
}

/// Solves `equations` for `unknowns` (MATLAB's `solve`).
///
/// Linear equations (coefficients may be symbolic) give [`SolveOutcome::Linear`] with the same
/// analysis as [`linsolve`](crate::linsolve); one polynomial equation of degree ≥ 2 in one unknown gives
/// [`SolveOutcome::Polynomial`] with its roots; several polynomial equations with rational
/// coefficients and finitely many solutions give [`SolveOutcome::PolynomialSystem`] with every
/// real solution (by a lexicographic Gröbner basis), each checked by substitution.
///
/// ```
/// use symlab_cas::{eq, rat, solve, syms, SolveOutcome};
/// let [x1, x2] = syms!(x1, x2);
/// let outcome = solve(&[eq(x1 + x2, 3), eq(x1 - x2, 1)], &[x1, x2]).unwrap();
/// assert_eq!(outcome.unique_values(), Some(vec![(x1, 2.into()), (x2, 1.into())]));
/// // x1² + x2² = 5 and x1 − x2 = 1: x2² + x2 − 2 = 0, so (2, 1) and (−1, −2).
/// let SolveOutcome::PolynomialSystem(system) =
///     solve(&[eq(x1.pow(2) + x2.pow(2), 5), eq(x1 - x2, 1)], &[x1, x2]).unwrap() else { panic!() };
/// assert_eq!(system.solutions[0].values, vec![(x1, (-1).into()), (x2, (-2).into())]);
/// assert_eq!(system.solutions[1].values, vec![(x1, 2.into()), (x2, 1.into())]);
/// assert!(system.solutions.iter().all(|solution| solution.exact && solution.verification.holds_exactly()));
/// assert!(solve(&[eq(x1 * x2, 1)], &[x1, x2]).unwrap_err().to_string().contains("infinitely many"));
/// assert_eq!(solve(&[eq(x1 * symlab_cas::sin(x2), 1), eq(x1, x2)], &[x1, x2]).unwrap_err().to_string(),
///     "solve: equation 1 is not linear in the unknowns: term x1*sin(x2)");
/// ```
pub fn solve(equations: &[Equation], unknowns: &[Expr]) -> Result<SolveOutcome, SolveError> {
    Ok(solve_verified(equations, unknowns)?.value)
}

/// [`solve`] with the check the outcome passed ([`SolveOutcome::verify`], substitution into
/// every equation). A failure is [`SolveError::Unverified`].
///
/// ```
/// use symlab_cas::{eq, solve_verified, syms};
/// let [x1, x2] = syms!(x1, x2);
/// let outcome = solve_verified(&[eq(x1 + x2, 3), eq(x1 - x2, 1)], &[x1, x2]).unwrap();
/// assert_eq!(outcome.check.to_string(), "checked: the solution satisfies every equation exactly");
/// ```
pub fn solve_verified(
    equations: &[Equation],
    unknowns: &[Expr],
) -> Result<Verified<SolveOutcome>, SolveError> {
    let outcome = solve_unverified(equations, unknowns)?;
    let check = outcome
        .verify(equations)
        .to_check(CheckMethod::Substitution)
        .map_err(|detail| SolveError::Unverified {
            operation: "solve",
            detail,
        })?;
    Ok(Verified {
        value: outcome,
        check,
    })
}

/// The outcome of `solve`, unchecked.
fn solve_unverified(equations: &[Equation], unknowns: &[Expr]) -> Result<SolveOutcome, SolveError> {
    for &unknown in unknowns {
        if !matches!(unknown.node(), Node::Symbol(_) | Node::Applied(_)) {
            return Err(SolveError::NotAnUnknown {
                unknown: unknown.to_input(),
            });
        }
    }
    if let ([equation], [unknown]) = (equations, unknowns) {
        let difference = equation.difference()?.expand()?;
        if difference
            .degree(*unknown)?
            .is_some_and(|degree| degree >= 2)
        {
            return Ok(SolveOutcome::Polynomial {
                unknown: *unknown,
                roots: roots(difference, *unknown)?,
            });
        }
    }
    let (coefficients, right_hand_side) = match linear_coefficients(equations, unknowns) {
        Ok(extracted) => extracted,
        Err(nonlinear @ SolveError::Nonlinear { .. }) => {
            return match solve_polynomial_system(equations, unknowns)? {
                Some(system) => Ok(SolveOutcome::PolynomialSystem(Box::new(system))),
                None => Err(nonlinear),
            };
        }
        Err(other) => return Err(other),
    };
    let analysis = linsolve_unverified(&coefficients, &right_hand_side)?;
    Ok(SolveOutcome::Linear {
        unknowns: unknowns.to_vec(),
        coefficients,
        right_hand_side,
        analysis: Box::new(analysis),
    })
}

/// The coefficient matrix `A` and right-hand side `b` of linear equations in `unknowns`
/// (MATLAB's `equationsToMatrix`).
pub fn linear_coefficients(
    equations: &[Equation],
    unknowns: &[Expr],
) -> Result<(Matrix, Matrix), SolveError> {
    let mut rows = Vec::with_capacity(equations.len());
    let mut right_hand_side = Vec::with_capacity(equations.len());
    for (index, equation) in equations.iter().enumerate() {
        let difference = equation.difference()?.expand()?;
        let mut row = Vec::with_capacity(unknowns.len());
        let mut linear_part = Vec::with_capacity(unknowns.len());
        for &unknown in unknowns {
            let coefficient = difference.coeff(unknown, 1)?;
            if let Some(&other) = unknowns.iter().find(|&&other| coefficient.has(other)) {
                let offending = first_term_containing(coefficient, other).try_mul(unknown)?;
                return Err(SolveError::Nonlinear {
                    equation: index,
                    term: offending.to_input(),
                });
            }
            linear_part.push(coefficient.try_mul(unknown)?);
            row.push(coefficient);
        }
        let constant = difference
            .try_sub(crate::ops::try_sum(&linear_part)?)?
            .expand()?;
        if let Some(&unknown) = unknowns.iter().find(|&&unknown| constant.has(unknown)) {
            return Err(SolveError::Nonlinear {
                equation: index,
                term: first_term_containing(constant, unknown).to_input(),
            });
        }
        rows.push(row);
        right_hand_side.push(constant.try_mul(Expr::integer(-1))?);
    }
    let coefficients = Matrix::try_from_rows(rows).map_err(SolveError::Matrix)?;
    let coefficients = if equations.is_empty() {
        Matrix::zeros(0, unknowns.len())
    } else {
        coefficients
    };
    Ok((coefficients, Matrix::column(right_hand_side)))
}

/// The first term of a sum (or the value itself) that contains `part`.
fn first_term_containing(value: Expr, part: Expr) -> Expr {
    match value.node() {
        Node::Add(seq) => seq
            .pairs
            .iter()
            .filter_map(|pair| pair.coefficient.try_mul(pair.rest).ok())
            .find(|term| term.has(part))
            .unwrap_or(value),
        _ => value,
    }
}

impl SolveOutcome {
    /// The linear analysis, if this was a linear system.
    pub fn linear(&self) -> Option<&LinearSystemAnalysis> {
        match self {
            SolveOutcome::Linear { analysis, .. } => Some(analysis),
            SolveOutcome::Polynomial { .. } | SolveOutcome::PolynomialSystem(_) => None,
        }
    }

    /// `(unknown, value)` pairs of a unique linear solution, ready for `subs_many`.
    pub fn unique_values(&self) -> Option<Vec<(Expr, Expr)>> {
        self.linear_values(LinSolution::unique)
    }

    /// `(unknown, value)` pairs of the general solution: the unique solution, or the
    /// parametric family in `t₁, t₂, …`; `None` if there is no solution (or for polynomials).
    pub fn parametric_values(&self) -> Option<Vec<(Expr, Expr)>> {
        self.linear_values(LinSolution::parametric)
    }

    /// The unknowns paired with the entries of the solution column that `pick` reads off a
    /// linear solution; `None` where `pick` finds none, and always for polynomials.
    fn linear_values<'outcome, Column: Borrow<Matrix>>(
        &'outcome self,
        pick: impl FnOnce(&'outcome LinSolution) -> Option<Column>,
    ) -> Option<Vec<(Expr, Expr)>> {
        match self {
            SolveOutcome::Linear {
                unknowns, analysis, ..
            } => pick(&analysis.solution).map(|x| {
                unknowns
                    .iter()
                    .copied()
                    .zip(x.borrow().entries().iter().copied())
                    .collect()
            }),
            SolveOutcome::Polynomial { .. } | SolveOutcome::PolynomialSystem(_) => None,
        }
    }

    /// Substitutes the solution into `equations`: a linear solution (the parametric family
    /// with symbolic parameters, or for "no solution" its certificate), or every exact root of
    /// a polynomial equation (numeric roots are checked to a relative 10⁻⁹ of the terms).
    pub fn verify(&self, equations: &[Equation]) -> Verification {
        self.try_verify(equations).unwrap_or(Verification::Fails {
            equation: 0,
            residual: Expr::one(),
        })
    }

    fn try_verify(&self, equations: &[Equation]) -> Result<Verification, SolveError> {
        match self {
            SolveOutcome::Linear {
                unknowns,
                coefficients,
                right_hand_side,
                analysis,
            } => {
                let Some(x) = analysis.solution.parametric() else {
                    return Ok(analysis.verify(coefficients, right_hand_side));
                };
                let pairs: Vec<(Expr, Expr)> = unknowns
                    .iter()
                    .copied()
                    .zip(x.entries().iter().copied())
                    .collect();
                let residuals = equations
                    .iter()
                    .map(|equation| Ok(equation.difference()?.subs_many(&pairs)?))
                    .collect::<Result<Vec<_>, SolveError>>()?;
                Ok(check_residuals(&residuals, x.entries())?)
            }
            SolveOutcome::Polynomial { unknown, roots } => {
                let mut result = Verification::HoldsExactly;
                for root in &roots.roots {
                    let value = match &root.value {
                        RootValue::Exact(value) => *value,
                        RootValue::ConjugatePair { .. } => continue,
                        RootValue::Numeric { imaginary, .. } if *imaginary != 0.0 => continue,
                        RootValue::Numeric { real, .. } => Expr::float(*real)?,
                    };
                    let residuals = equations
                        .iter()
                        .map(|equation| Ok(equation.difference()?.subs(*unknown, value)?))
                        .collect::<Result<Vec<_>, SolveError>>()?;
                    let checked = check_residuals(&residuals, &[value])?;
                    result = result.and(checked);
                }
                Ok(result)
            }
            SolveOutcome::PolynomialSystem(system) => {
                let mut result = Verification::HoldsExactly;
                for solution in &system.solutions {
                    let residuals = equations
                        .iter()
                        .map(|equation| Ok(equation.difference()?.subs_many(&solution.values)?))
                        .collect::<Result<Vec<_>, SolveError>>()?;
                    let entries: Vec<Expr> =
                        solution.values.iter().map(|(_, value)| *value).collect();
                    result = result.and(check_residuals(&residuals, &entries)?);
                }
                Ok(result)
            }
        }
    }
}

impl LinSolution {
    /// True if there is no solution.
    pub fn is_none(&self) -> bool {
        matches!(self, LinSolution::None { .. })
    }
}
