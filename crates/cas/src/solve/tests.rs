//! Tests of `linsolve` and `solve` on the lab sheet's systems (reference answers derived by
//! hand with Cramer's rule, written out below), on families and contradictions, and on the
//! error messages for input that is not linear.

use super::*;
use crate::assume::sym;
use crate::equation::eq;
use crate::matrix;
use crate::ops::{rat, sin, sqrt};

/// Exercise 1.2, system (1.1): det A = 5·16 − 3·6 = 62; Cramer's numerators are 94, 50 and
/// −16, so x = (47/31, 25/31, −8/31).
#[test]
fn exercise_1_2_has_the_hand_derived_unique_solution() {
    let a = matrix![[5, 3, 0], [2, 4, 1], [2, 0, 4]];
    let b = Matrix::column([10, 6, 2]);
    let analysis = linsolve(&a, &b).unwrap();
    assert_eq!(
        analysis.solution,
        LinSolution::Unique(Matrix::column([rat(47, 31), rat(25, 31), rat(-8, 31)]))
    );
    assert_eq!(
        (analysis.rank_a, analysis.rank_augmented, analysis.n_free()),
        (3, 3, 0)
    );

    let [x1, x2, x3] = [sym("x1"), sym("x2"), sym("x3")];
    let equations = [
        eq(5 * x1 + 3 * x2, 10),
        eq(2 * x1 + 4 * x2 + x3, 6),
        eq(2 * x1 + 4 * x3, 2),
    ];
    let outcome = solve(&equations, &[x1, x2, x3]).unwrap();
    assert_eq!(
        outcome.unique_values(),
        Some(vec![
            (x1, rat(47, 31)),
            (x2, rat(25, 31)),
            (x3, rat(-8, 31))
        ])
    );
    assert!(outcome.verify(&equations).holds_exactly());
    let SolveOutcome::Linear {
        coefficients,
        right_hand_side,
        ..
    } = &outcome
    else {
        panic!("linear")
    };
    assert_eq!((coefficients, right_hand_side), (&a, &b));
}

/// Exercise 1.3, system (1.2): the third equation is −2 times the first, rank 2, and
/// x = t·(6, −3, 1).
#[test]
fn exercise_1_3_is_a_one_parameter_family() {
    let a = matrix![[0, 1, 3], [2, 4, 0], [0, -2, -6]];
    let analysis = linsolve(&a, &Matrix::zeros(3, 1)).unwrap();
    assert_eq!(
        analysis.solution,
        LinSolution::Infinite {
            particular: Matrix::zeros(3, 1),
            nullspace_basis: vec![Matrix::column([6, -3, 1])],
            free_columns: vec![2],
        }
    );
    assert_eq!((analysis.rank_a, analysis.rank_augmented), (2, 2));
    let t = sym("t_1");
    assert_eq!(
        analysis.solution.parametric(),
        Some(Matrix::column([6 * t, -3 * t, t]))
    );
    assert!(analysis.verify(&a, &Matrix::zeros(3, 1)).holds_exactly());
}

/// Exercise 1.4, equation (1.3): det = −42; Cramer's numerators 18, −50, 52 give
/// x = (−3/7, 25/21, −26/21).
#[test]
fn exercise_1_4_has_the_hand_derived_unique_solution() {
    let a = matrix![[4, 1, 2], [-2, 2, 1], [4, 0, -3]];
    let b = Matrix::column([-3, 2, 2]);
    let expected = Matrix::column([rat(-3, 7), rat(25, 21), rat(-26, 21)]);
    assert_eq!(
        linsolve(&a, &b).unwrap().solution,
        LinSolution::Unique(expected.clone())
    );
    assert_eq!(&a.inv().unwrap() * &b, expected);
}

#[test]
fn contradictions_come_with_the_row_and_a_certificate() {
    // Row 3 is row 1 + row 2 on the left but not on the right.
    let a = matrix![[1, 1, 0], [0, 1, 1], [1, 2, 1]];
    let b = Matrix::column([1, 1, 3]);
    let analysis = linsolve(&a, &b).unwrap();
    let LinSolution::None {
        inconsistent_row,
        certificate,
    } = &analysis.solution
    else {
        panic!("no solution expected, got {:?}", analysis.solution)
    };
    assert_eq!(*inconsistent_row, 2);
    assert!((certificate * &a).is_zero());
    assert!(!(certificate * &b).expand().unwrap().is_zero());
    assert_eq!((analysis.rank_a, analysis.rank_augmented), (2, 3));
    assert!(analysis.verify(&a, &b).holds_exactly());
    assert!(analysis.explanation().contains("no solution"));
}

#[test]
fn rectangular_systems() {
    let cases: Vec<(Matrix, Matrix, usize, usize)> = vec![
        // Overdetermined and consistent: unique.
        (
            matrix![[1, 0], [0, 1], [1, 1]],
            Matrix::column([1, 2, 3]),
            2,
            0,
        ),
        // Underdetermined: one free unknown.
        (matrix![[1, 2, 3]], Matrix::column([6]), 1, 2),
        // Zero matrix with zero right-hand side: everything is free.
        (Matrix::zeros(2, 2), Matrix::zeros(2, 1), 0, 2),
    ];
    for (a, b, rank, free) in cases {
        let analysis = linsolve(&a, &b).unwrap();
        assert_eq!(
            (analysis.rank_a, analysis.n_free()),
            (rank, free),
            "system {a} x = {b}"
        );
        assert!(analysis.verify(&a, &b).holds_exactly());
    }
}

#[test]
fn symbolic_coefficients_are_extracted_and_solved() {
    let [x, y, k, m] = [sym("x"), sym("y"), sym("k"), sym("m")];
    let equations = [eq(k * x + y, 1), eq(x - m * y, 0)];
    let outcome = solve(&equations, &[x, y]).unwrap();
    let values = outcome.unique_values().expect("generically unique");
    // Cramer with det = −k·m − 1 as the one denominator, its sign made positive.
    assert_eq!(values[0].1.denom(), k * m + 1);
    assert_eq!(values[0].1, m / (k * m + 1));
    assert!(outcome.verify(&equations).holds_exactly());
}

#[test]
fn nonlinear_terms_are_named() {
    let [x, y] = [sym("x"), sym("y")];
    let cases = vec![
        (
            vec![eq(x * sin(y), 1), eq(x, 2)],
            "solve: equation 1 is not linear in the unknowns: term x*sin(y)",
        ),
        (
            vec![eq(x, 1), eq(sin(y) + x, 2)],
            "solve: equation 2 is not linear in the unknowns: term sin(y)",
        ),
        (
            vec![eq(x.pow(2) + y, sin(x)), eq(y, 0)],
            "solve: equation 1 is not linear in the unknowns: term -sin(x)",
        ),
    ];
    for (equations, message) in cases {
        assert_eq!(solve(&equations, &[x, y]).unwrap_err().to_string(), message);
    }
    assert_eq!(
        solve(&[eq(x, 1)], &[x + 1]).unwrap_err().to_string(),
        "solve: the unknown `x + 1` is not a symbol or a function value such as q(t)"
    );
}

#[test]
fn polynomial_equations_in_several_unknowns_are_solved_not_refused() {
    // x·y = 1 with x = 2 gives y = 1/2; x² + y = 1 with y = 0 gives x = ±1.
    let [x, y] = [sym("x"), sym("y")];
    let cases = [
        (
            vec![eq(x * y, 1), eq(x, 2)],
            vec![vec![2.into(), rat(1, 2)]],
        ),
        (
            vec![eq(x.pow(2) + y, 1), eq(y, 0)],
            vec![vec![(-1).into(), 0.into()], vec![1.into(), 0.into()]],
        ),
    ];
    for (equations, expected) in cases {
        let outcome = solve(&equations, &[x, y]).unwrap();
        let SolveOutcome::PolynomialSystem(system) = &outcome else {
            panic!("a polynomial system")
        };
        let values: Vec<Vec<Expr>> = system
            .solutions
            .iter()
            .map(|solution| solution.values.iter().map(|(_, value)| *value).collect())
            .collect();
        assert_eq!(values, expected);
        assert!(outcome.verify(&equations).holds_exactly());
    }
}

#[test]
fn one_polynomial_equation_gives_its_roots() {
    let x = sym("x");
    let equation = eq(x.pow(2), 2);
    let outcome = solve(&[equation], &[x]).unwrap();
    let SolveOutcome::Polynomial { roots, .. } = &outcome else {
        panic!("polynomial")
    };
    assert_eq!(roots.exact_values(), vec![-sqrt(2), sqrt(2)]);
    assert!(outcome.verify(&[equation]).holds());
    // A linear equation in one unknown stays a linear system.
    assert_eq!(
        solve(&[eq(3 * x, 1)], &[x]).unwrap().unique_values(),
        Some(vec![(x, rat(1, 3))])
    );
}

#[test]
fn a_wrong_right_hand_side_shape_is_an_error() {
    let error = linsolve(&Matrix::identity(2), &Matrix::column([1, 2, 3])).unwrap_err();
    assert_eq!(
        error.to_string(),
        "linsolve: A is 2×2 but b is 3×1; b must be a column with one entry per row of A"
    );
}

/// Lagrange-style equations `M(φ)·φ̈ = f(φ, φ̇)` solved for the accelerations, which are
/// function values: the coefficients involve cos(φ₁ − φ₂), the answer divides only by det M.
#[test]
fn equations_in_accelerations_are_solved_with_det_m_as_the_denominator() {
    let [phi_1, phi_2] = [
        crate::calculus::coord("phi_1"),
        crate::calculus::coord("phi_2"),
    ];
    let [a, b, c] = [sym("a"), sym("b"), sym("c")];
    let coupling = c * crate::ops::cos(phi_1 - phi_2);
    let equations = [
        eq(
            a * phi_1.ddot() + coupling * phi_2.ddot(),
            -c * sin(phi_1 - phi_2) * phi_2.dot().pow(2),
        ),
        eq(
            coupling * phi_1.ddot() + b * phi_2.ddot(),
            c * sin(phi_1 - phi_2) * phi_1.dot().pow(2),
        ),
    ];
    let outcome = solve(&equations, &[phi_1.ddot(), phi_2.ddot()]).unwrap();
    let determinant = (a * b - coupling * coupling).expand().unwrap();
    for (_, value) in outcome.unique_values().expect("generically unique") {
        assert_eq!(value.denom(), determinant);
    }
    assert!(outcome.verify(&equations).holds_exactly());
}
