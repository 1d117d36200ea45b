//! Tests of the nalgebra bridge and the numeric solvers, checked against the exact engine:
//! exact solutions (`linsolve`) and exact least squares (normal equations solved over Q).
//! Tolerances are stated per test and scale with the condition number where it matters.

use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};
use symlab_cas::{Expr, LinSolution, Matrix, linsolve, matrix, rat, sym};

use super::*;

fn exact_floats(matrix: &Matrix) -> Vec<f64> {
    let no_values = std::collections::HashMap::new();
    matrix
        .entries()
        .iter()
        .map(|entry| entry.eval_f64(&no_values).unwrap())
        .collect()
}

#[test]
fn conversion_round_trips_and_names_symbolic_entries() {
    let m = matrix![[1, rat(1, 2)], [-3, 0.25]];
    let values = to_nalgebra(&m).unwrap();
    assert_eq!(
        values,
        DMatrix::from_row_slice(2, 2, &[1.0, 0.5, -3.0, 0.25])
    );
    assert_eq!(
        to_nalgebra(&from_nalgebra(&values).unwrap()).unwrap(),
        values
    );
    let error = to_nalgebra(&matrix![[1, sym("k")]]).unwrap_err();
    assert_eq!(
        error.to_string(),
        "entry (0, 1) = `k` is not a number; substitute values for its symbols first"
    );
    assert_eq!(
        from_nalgebra(&DMatrix::from_row_slice(1, 1, &[f64::NAN])).unwrap_err(),
        NumericError::NotFinite { row: 0, col: 0 }
    );
}

#[test]
fn backslash_and_inverse_agree_with_the_exact_solution_of_exercise_1_4() {
    let a = matrix![[4, 1, 2], [-2, 2, 1], [4, 0, -3]];
    let b = Matrix::column([-3, 2, 2]);
    let exact = exact_floats(linsolve(&a, &b).unwrap().solution.unique().unwrap());
    for solution in [
        solve_numeric(&a, &b).unwrap(),
        solve_by_inverse(&a, &b).unwrap(),
    ] {
        for (value, expected) in solution.x.iter().zip(&exact) {
            assert!(
                (value - expected).abs() < 1e-14,
                "{:?}: {value} vs {expected}",
                solution.method
            );
        }
        assert!(solution.relative_residual < 1e-15);
        assert!(solution.condition_number > 1.0 && solution.condition_number < 10.0);
    }
}

#[test]
fn overdetermined_systems_give_the_least_squares_solution() {
    // Fitting a line through (0, 1), (1, 2), (2, 2), (3, 4): the exact least-squares solution
    // solves the normal equations AᵀA·x = Aᵀb, here over Q.
    let a = matrix![[1, 0], [1, 1], [1, 2], [1, 3]];
    let b = Matrix::column([1, 2, 2, 4]);
    let normal = linsolve(&(&a.transpose() * &a), &(&a.transpose() * &b)).unwrap();
    let exact = exact_floats(normal.solution.unique().unwrap());
    let solution = solve_numeric(&a, &b).unwrap();
    assert_eq!(solution.method, NumericMethod::LeastSquaresSvd);
    for (value, expected) in solution.x.iter().zip(&exact) {
        assert!((value - expected).abs() < 1e-13);
    }
    assert!(
        solution.residual_norm > 0.1,
        "no line passes through all four points"
    );
}

#[test]
fn underdetermined_systems_give_the_minimum_norm_solution() {
    let a = matrix![[1, 2, 3]];
    let b = Matrix::column([14]);
    let solution = solve_numeric(&a, &b).unwrap();
    // The minimum-norm solution lies in the row space: x = (14/14)·(1, 2, 3).
    for (value, expected) in solution.x.iter().zip([1.0, 2.0, 3.0]) {
        assert!((value - expected).abs() < 1e-13);
    }
}

#[test]
fn singular_and_mismatched_systems_are_errors() {
    let singular = matrix![[1, 2], [2, 4]];
    let b = Matrix::column([1, 1]);
    assert!(matches!(
        solve_numeric(&singular, &b),
        Err(NumericError::Singular { size: 2, .. })
    ));
    assert!(matches!(
        solve_by_inverse(&singular, &b),
        Err(NumericError::Singular { .. })
    ));
    assert!(matches!(
        solve_numeric(&Matrix::identity(2), &Matrix::column([1, 2, 3])),
        Err(NumericError::ShapeMismatch { .. })
    ));
    assert_eq!(condition_number(&singular).unwrap(), f64::INFINITY);
}

#[test]
fn on_an_ill_conditioned_hilbert_matrix_lu_keeps_the_residual_small() {
    // H[i][j] = 1/(i + j + 1), κ₂ ≈ 1.6e13 for n = 10; b = H·1 exactly, so x = 1.
    let n = 10;
    let hilbert = Matrix::from_fn(n, n, |i, j| rat(1, (i + j + 1) as i64));
    let b = &hilbert * &Matrix::column(vec![Expr::one(); n]);
    let lu = solve_numeric(&hilbert, &b).unwrap();
    let inverse = solve_by_inverse(&hilbert, &b).unwrap();
    assert!(lu.condition_number > 1e12);
    // Backward stability of LU with partial pivoting: the relative residual is a small
    // multiple of ε whatever κ is (Golub & Van Loan, §3.4).
    assert!(lu.relative_residual < 1e-15, "{}", lu.relative_residual);
    assert!(inverse.residual_norm > lu.residual_norm);
}

#[test]
fn numeric_eigenvalues_match_the_exact_ones() {
    let real = eigenvalues_numeric(&matrix![[0, 1], [-2, -3]]).unwrap();
    assert!((real[0].re + 2.0).abs() < 1e-14 && (real[1].re + 1.0).abs() < 1e-14);
    let rotation = eigenvalues_numeric(&matrix![[0, -1], [1, 0]]).unwrap();
    assert!((rotation[0].im + 1.0).abs() < 1e-14 && (rotation[1].im - 1.0).abs() < 1e-14);
}

fn config() -> Config {
    Config {
        cases: 64,
        rng_seed: RngSeed::Fixed(0x0BAC_C51A),
        failure_persistence: None,
        ..Config::default()
    }
}

proptest! {
    #![proptest_config(config())]

    /// For random integer systems with a unique exact solution, A\b is within
    /// 1e-13·κ(A)·(1 + ‖x‖) of it (forward error bound ≈ κ·backward error).
    #[test]
    fn backslash_is_close_to_the_exact_solution(
        (n, entries, rhs) in (1usize..=5).prop_flat_map(|n| (
            Just(n),
            proptest::collection::vec(-6i64..=6, n * n),
            proptest::collection::vec(-6i64..=6, n),
        ))
    ) {
        let a = Matrix::from_fn(n, n, |i, j| Expr::integer(entries[i * n + j]));
        let b = Matrix::column(rhs.iter().map(|&value| Expr::integer(value)));
        let exact = linsolve(&a, &b).unwrap();
        if let LinSolution::Unique(x) = &exact.solution {
            let solution = solve_numeric(&a, &b).unwrap();
            let expected = exact_floats(x);
            let size = expected.iter().map(|v| v * v).sum::<f64>().sqrt();
            for (value, wanted) in solution.x.iter().zip(&expected) {
                prop_assert!((value - wanted).abs() <= 1e-13 * solution.condition_number * (1.0 + size));
            }
            prop_assert!(solution.relative_residual < 1e-14);
        }
    }
}
