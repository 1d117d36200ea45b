//! Systems of polynomial equations with rational coefficients in several unknowns, solved
//! through a lexicographic Gröbner basis (`symlab_poly::groebner_basis`, first unknown most
//! significant) and back-substitution with [`crate::roots()`].
//!
//! The back-substitution is the extension step of Gianni and Kalkbrener (P. Gianni, "Properties
//! of Gröbner bases under specializations", EUROCAL 1987; M. Kalkbrener 1987): for a partial
//! solution (x_{k+1}, …, x_n) = a, the basis element in x_k, …, x_n of least degree in x_k
//! whose leading coefficient does not vanish at a, specialised at a, has as roots exactly the
//! values of x_k that extend a. A zero-dimensional ideal has, for every unknown, a basis
//! element whose leading monomial is a power of it; otherwise the system has infinitely many
//! solutions and is a [`SolveError::PositiveDimensional`].
//!
//! **Invariant:** every solution returned has been substituted into the original equations
//! ([`SystemSolution::verification`]); a value is exact unless its solution says
//! `exact: false` (a float from a numeric root, where no closed form was found); non-real
//! solutions are counted, not listed.

use std::collections::HashMap;

use symlab_poly::{GroebnerLimits, Poly, groebner_basis};

use crate::equation::Equation;
use crate::expr::Expr;
use crate::kernels::KernelRing;
use crate::simplify::{ZeroTest, is_zero};
use crate::solve::verify::check_residuals;
use crate::solve::{RootValue, RootsError, SolveError, Verification, roots_of_coefficients};

/// One real solution of a polynomial system.
#[derive(Clone, Debug, PartialEq)]
pub struct SystemSolution {
    /// (unknown, value) pairs in the order of the unknowns, ready for `subs_many`.
    pub values: Vec<(Expr, Expr)>,
    /// True when every value is exact; false when some value is a float (no closed form).
    pub exact: bool,
    /// The substitution into the original equations.
    pub verification: Verification,
}

/// The solutions of a zero-dimensional polynomial system.
#[derive(Clone, Debug, PartialEq)]
pub struct PolynomialSystem {
    /// The unknowns, in the order given (the first the most significant in the lex order).
    pub unknowns: Vec<Expr>,
    /// The reduced lexicographic Gröbner basis of the equations, as expressions (each = 0).
    pub groebner_basis: Vec<Expr>,
    /// Every real solution, in the order of the roots of the last unknown.
    pub solutions: Vec<SystemSolution>,
    /// How many non-real solutions were found and left out.
    pub complex_solutions: usize,
}

/// A partial solution: values of the unknowns from index `level` on.
#[derive(Clone)]
struct Partial {
    values: Vec<Expr>,
    exact: bool,
}

/// Solves `equations` (each polynomial in `unknowns` with rational coefficients) for every
/// real solution. `Err(None)` when an equation is not such a polynomial (the caller reports
/// the term that is not linear).
pub(crate) fn solve_polynomial_system(
    equations: &[Equation],
    unknowns: &[Expr],
) -> Result<Option<PolynomialSystem>, SolveError> {
    let Some(generators) = polynomials_in(equations, unknowns)? else {
        return Ok(None);
    };
    let basis = groebner_basis(&generators, GroebnerLimits::default())
        .map_err(|error| SolveError::PolynomialSystemTooLarge(error.to_string()))?;
    let basis_exprs: Vec<Expr> = basis
        .iter()
        .map(|element| to_expr(element, unknowns))
        .collect::<Result<_, _>>()?;
    let n = unknowns.len();
    if basis.iter().any(Poly::is_constant) {
        return Ok(Some(PolynomialSystem {
            unknowns: unknowns.to_vec(),
            groebner_basis: basis_exprs,
            solutions: Vec::new(),
            complex_solutions: 0,
        }));
    }
    for (index, unknown) in unknowns.iter().enumerate() {
        let pure_power = basis.iter().any(|element| {
            element.leading_exponents().is_some_and(|exponents| {
                exponents[index] > 0
                    && exponents
                        .iter()
                        .enumerate()
                        .all(|(other, &power)| other == index || power == 0)
            })
        });
        if !pure_power {
            return Err(SolveError::PositiveDimensional {
                unknown: unknown.to_input(),
            });
        }
    }
    let mut partials = vec![Partial {
        values: Vec::new(),
        exact: true,
    }];
    let mut complex_solutions = 0usize;
    for level in (0..n).rev() {
        let elements: Vec<Expr> = basis
            .iter()
            .zip(&basis_exprs)
            .filter(|(element, _)| {
                element.depends_on(level) && (0..level).all(|other| !element.depends_on(other))
            })
            .map(|(_, expression)| *expression)
            .collect();
        let mut extended = Vec::new();
        for partial in &partials {
            let known: Vec<(Expr, Expr)> = unknowns[level + 1..]
                .iter()
                .copied()
                .zip(partial.values.iter().copied())
                .collect();
            let (values, complex) = extensions(&elements, unknowns[level], &known, partial.exact)?;
            complex_solutions += complex;
            for (value, exact) in values {
                let mut values = vec![value];
                values.extend(partial.values.iter().copied());
                extended.push(Partial { values, exact });
            }
        }
        partials = extended;
    }
    let mut solutions = Vec::with_capacity(partials.len());
    for partial in partials {
        let values: Vec<(Expr, Expr)> = unknowns.iter().copied().zip(partial.values).collect();
        let residuals = equations
            .iter()
            .map(|equation| Ok(equation.difference()?.subs_many(&values)?))
            .collect::<Result<Vec<_>, SolveError>>()?;
        let entries: Vec<Expr> = values.iter().map(|(_, value)| *value).collect();
        let verification = check_residuals(&residuals, &entries)?;
        solutions.push(SystemSolution {
            values,
            exact: partial.exact,
            verification,
        });
    }
    Ok(Some(PolynomialSystem {
        unknowns: unknowns.to_vec(),
        groebner_basis: basis_exprs,
        solutions,
        complex_solutions,
    }))
}

/// The values of `unknown` that extend the partial solution `known`: the real roots of the
/// specialised element of least degree whose leading coefficient does not vanish, each with
/// whether the extended solution is still exact, and how many non-real roots were dropped.
fn extensions(
    elements: &[Expr],
    unknown: Expr,
    known: &[(Expr, Expr)],
    exact: bool,
) -> Result<(Vec<(Expr, bool)>, usize), SolveError> {
    let mut best: Option<Vec<Expr>> = None;
    for element in elements {
        let specialised = element.subs_many(known)?.expand()?;
        let Some(degree) = specialised.degree(unknown)? else {
            continue;
        };
        let coefficients: Vec<Expr> = (0..=degree)
            .map(|power| specialised.coeff(unknown, power))
            .collect::<Result<_, _>>()?;
        let Some(&leading) = coefficients.last() else {
            continue;
        };
        if degree == 0 || vanishes(leading, exact) {
            continue;
        }
        if best
            .as_ref()
            .is_none_or(|found| found.len() > coefficients.len())
        {
            best = Some(coefficients);
        }
    }
    let Some(coefficients) = best else {
        return Ok((Vec::new(), 0));
    };
    let found = match roots_of_coefficients(&coefficients) {
        Ok(found) => found,
        Err(RootsError::NoClosedForm { .. }) => {
            let no_values = HashMap::new();
            let numeric: Vec<Expr> = coefficients
                .iter()
                .map(|coefficient| {
                    coefficient
                        .eval_f64(&no_values)
                        .ok()
                        .and_then(|value| Expr::float(value).ok())
                })
                .collect::<Option<_>>()
                .ok_or_else(|| {
                    SolveError::PolynomialSystemTooLarge(
                        "a specialised basis element has coefficients that do not evaluate to numbers"
                            .to_string(),
                    )
                })?;
            roots_of_coefficients(&numeric)?
        }
        Err(error) => return Err(error.into()),
    };
    let mut values = Vec::new();
    let mut complex = 0usize;
    for root in &found.roots {
        match &root.value {
            RootValue::Exact(value) if crate::sign::is_real(*value) => values.push((*value, exact)),
            RootValue::Numeric { real, imaginary } if *imaginary == 0.0 => {
                values.push((Expr::float(*real)?, false))
            }
            RootValue::ConjugatePair { .. } => complex += 2,
            _ => complex += 1,
        }
    }
    Ok((values, complex))
}

/// Whether a leading coefficient is zero at the partial solution: exactly for exact values,
/// to a relative 10⁻⁹ for floats.
fn vanishes(value: Expr, exact: bool) -> bool {
    if value.is_zero() {
        return true;
    }
    if exact {
        return matches!(is_zero(value), ZeroTest::Proved(true));
    }
    value
        .eval_f64(&HashMap::new())
        .is_ok_and(|number| number.abs() < 1e-9)
}

/// The equations as polynomials over Q with unknown i as variable i, or `None` when one is
/// not a polynomial in the unknowns with rational coefficients.
fn polynomials_in(
    equations: &[Equation],
    unknowns: &[Expr],
) -> Result<Option<Vec<Poly>>, SolveError> {
    let mut values = Vec::with_capacity(equations.len() + unknowns.len());
    for equation in equations {
        values.push(equation.difference()?.expand()?);
    }
    values.extend_from_slice(unknowns);
    let Ok((ring, fractions)) = KernelRing::from_exprs(&values) else {
        return Ok(None);
    };
    let mut mapping = Vec::with_capacity(ring.n_vars());
    for kernel in ring.kernels() {
        match unknowns.iter().position(|unknown| unknown == kernel) {
            Some(index) => mapping.push(index),
            None => return Ok(None),
        }
    }
    let mut generators = Vec::with_capacity(equations.len());
    for fraction in &fractions[..equations.len()] {
        let Some(denominator) = fraction.denominator.constant_value() else {
            return Ok(None);
        };
        let Some(scale) = denominator.recip() else {
            return Ok(None);
        };
        let numerator = fraction
            .numerator
            .remap_vars(&mapping, unknowns.len())
            .map_err(|error| SolveError::PolynomialSystemTooLarge(error.to_string()))?;
        generators.push(numerator.scale(&scale));
    }
    Ok(Some(generators))
}

/// A polynomial with variable i = `unknowns[i]` as an expression.
fn to_expr(polynomial: &Poly, unknowns: &[Expr]) -> Result<Expr, SolveError> {
    let mut terms = Vec::with_capacity(polynomial.n_terms());
    for (exponents, coefficient) in polynomial.terms() {
        let mut factors = vec![Expr::rational(coefficient.clone())];
        for (unknown, &power) in unknowns.iter().zip(exponents) {
            if power > 0 {
                factors.push(unknown.try_pow(Expr::integer(i64::from(power)))?);
            }
        }
        terms.push(crate::ops::try_product(&factors)?);
    }
    Ok(crate::ops::try_sum(&terms)?)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assume::sym;
    use crate::equation::eq;
    use crate::ops::sqrt;
    use crate::solve::{SolveOutcome, solve};

    fn system(equations: &[Equation], unknowns: &[Expr]) -> PolynomialSystem {
        match solve(equations, unknowns).unwrap() {
            SolveOutcome::PolynomialSystem(system) => *system,
            other => panic!("not a polynomial system: {other:?}"),
        }
    }

    /// The solutions as rows of values, each asserted exact and verified exactly.
    fn exact_rows(found: &PolynomialSystem) -> Vec<Vec<Expr>> {
        found
            .solutions
            .iter()
            .map(|solution| {
                assert!(solution.exact);
                assert!(solution.verification.holds_exactly(), "{solution:?}");
                solution.values.iter().map(|(_, value)| *value).collect()
            })
            .collect()
    }

    fn ints(rows: &[&[i64]]) -> Vec<Vec<Expr>> {
        rows.iter()
            .map(|row| row.iter().map(|&value| Expr::integer(value)).collect())
            .collect()
    }

    #[test]
    fn a_circle_and_a_line() {
        // x = y + 1 in x² + y² = 5: 2y² + 2y − 4 = 0, y = 1 or −2.
        let [x, y] = [sym("x"), sym("y")];
        let found = system(&[eq(x.pow(2) + y.pow(2), 5), eq(x - y, 1)], &[x, y]);
        assert_eq!(exact_rows(&found), ints(&[&[-1, -2], &[2, 1]]));
        assert_eq!(found.groebner_basis, vec![y.pow(2) + y - 2, x - y - 1]);
        assert_eq!(found.complex_solutions, 0);
        assert_eq!(
            found.render(crate::solve::Target::Latex),
            "x = -1, y = -2\\text{ or }x = 2, y = 1"
        );
    }

    #[test]
    fn a_basis_that_is_not_in_shape_position() {
        // y = x² − 1 in x² + y² = 1: y² + y = 0; y = 0 gives x = ±1, y = −1 gives x = 0.
        let [x, y] = [sym("x"), sym("y")];
        let found = system(&[eq(x.pow(2) + y.pow(2), 1), eq(y, x.pow(2) - 1)], &[x, y]);
        assert_eq!(exact_rows(&found), ints(&[&[0, -1], &[-1, 0], &[1, 0]]));
        // x² = 1, y² = 4: the four sign combinations.
        let found = system(&[eq(x.pow(2), 1), eq(y.pow(2), 4)], &[x, y]);
        assert_eq!(
            exact_rows(&found),
            ints(&[&[-1, -2], &[1, -2], &[-1, 2], &[1, 2]])
        );
    }

    #[test]
    fn radicals_and_omitted_complex_solutions() {
        // x = y in x² + y² = 4: y² = 2.
        let [x, y] = [sym("x"), sym("y")];
        let found = system(&[eq(x.pow(2) + y.pow(2), 4), eq(x, y)], &[x, y]);
        let root = sqrt(2);
        assert_eq!(
            exact_rows(&found),
            vec![vec![-root, -root], vec![root, root]]
        );
        // y = x² in x² + y² = 2: y² + y − 2 = 0; y = 1 gives x = ±1, y = −2 gives x² = −2.
        let found = system(&[eq(y, x.pow(2)), eq(x.pow(2) + y.pow(2), 2)], &[x, y]);
        assert_eq!(exact_rows(&found), ints(&[&[-1, 1], &[1, 1]]));
        assert_eq!(found.complex_solutions, 2);
    }

    #[test]
    fn three_unknowns_from_their_symmetric_functions() {
        // x + y + z = 6, xy + yz + zx = 11, xyz = 6: the roots of λ³ − 6λ² + 11λ − 6, i.e.
        // the six orders of 1, 2, 3.
        let [x, y, z] = [sym("x"), sym("y"), sym("z")];
        let found = system(
            &[
                eq(x + y + z, 6),
                eq(x * y + y * z + z * x, 11),
                eq(x * y * z, 6),
            ],
            &[x, y, z],
        );
        let mut rows = exact_rows(&found);
        rows.sort_by_key(|row| {
            row.iter()
                .map(|value| value.as_i64().unwrap())
                .collect::<Vec<_>>()
        });
        assert_eq!(
            rows,
            ints(&[
                &[1, 2, 3],
                &[1, 3, 2],
                &[2, 1, 3],
                &[2, 3, 1],
                &[3, 1, 2],
                &[3, 2, 1]
            ])
        );
    }

    #[test]
    fn no_closed_form_gives_a_marked_numeric_solution() {
        // x = y, y³ = y + 1: the real root of the irreducible cubic (the plastic number
        // 1.3247179572447460…, Cardano), two complex roots left out.
        let [x, y] = [sym("x"), sym("y")];
        let found = system(&[eq(x, y), eq(y.pow(3), y + 1)], &[x, y]);
        assert_eq!(found.solutions.len(), 1);
        let solution = &found.solutions[0];
        assert!(!solution.exact);
        assert!(solution.verification.holds());
        for (_, value) in &solution.values {
            let number = value.eval_f64(&HashMap::new()).unwrap();
            assert!((number - 1.324_717_957_244_746).abs() < 1e-12, "{number}");
        }
        assert_eq!(found.complex_solutions, 2);
        assert!(
            found
                .render(crate::solve::Target::Plain)
                .ends_with(" (numeric)")
        );
    }

    #[test]
    fn inconsistent_and_positive_dimensional_systems() {
        let [x, y] = [sym("x"), sym("y")];
        // x·y = 1 and x = 0: 1 is in the ideal.
        let found = system(&[eq(x * y, 1), eq(x.pow(2), 0)], &[x, y]);
        assert!(found.solutions.is_empty());
        assert_eq!(found.groebner_basis, vec![Expr::one()]);
        // x² = y² and x·y = y²: every point of the line x = y is a solution.
        let error = solve(&[eq(x.pow(2), y.pow(2)), eq(x * y, y.pow(2))], &[x, y]).unwrap_err();
        assert!(
            matches!(error, SolveError::PositiveDimensional { .. }),
            "{error}"
        );
        // A symbolic coefficient is not over Q: the original "not linear" error.
        let a = sym("a");
        let error = solve(&[eq(x.pow(2) + y, a), eq(x, y)], &[x, y]).unwrap_err();
        assert!(matches!(error, SolveError::Nonlinear { .. }), "{error}");
    }
}
