//! Tests of the matrix module: data-driven cases with hand-derived answers, the
//! double-pendulum singularity regression, and seeded property tests on random integer,
//! rational and symbolic matrices (all checks exact: rational arithmetic, no tolerance).

use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};

use super::berkowitz;
use super::*;
use crate::assume::{positive, sym};
use crate::calculus::coord;
use crate::ops::{cos, rat, sin, sqrt};
use crate::solve::{RootValue, roots};

fn exact_roots(values: &[(Expr, u32)]) -> Vec<Eigenvalue> {
    values
        .iter()
        .map(|&(value, multiplicity)| Eigenvalue {
            value: RootValue::Exact(value),
            multiplicity,
        })
        .collect()
}

#[test]
fn determinants_of_numeric_and_symbolic_matrices() {
    let [a, b, c, d] = [sym("a"), sym("b"), sym("c"), sym("d")];
    let cases: Vec<(Matrix, Expr)> = vec![
        (matrix![[4, 1, 2], [-2, 2, 1], [4, 0, -3]], (-42).into()),
        (matrix![[5, 3, 0], [2, 4, 1], [2, 0, 4]], 62.into()),
        (matrix![[0, 1, 3], [2, 4, 0], [0, -2, -6]], 0.into()),
        (matrix![[0, 1], [1, 0]], (-1).into()),
        (matrix![[rat(1, 2), 1], [1, 3]], rat(1, 2)),
        (matrix![[a, b], [c, d]], a * d - b * c),
        (matrix![[a, 1, 0], [1, a, 1], [0, 1, a]], a.pow(3) - 2 * a),
        (Matrix::identity(0), 1.into()),
    ];
    for (m, expected) in cases {
        assert_eq!(m.det().unwrap(), expected.expand().unwrap(), "det of {m}");
    }
}

#[test]
fn ranks_pivots_and_rref() {
    let cases: Vec<(Matrix, usize, Vec<usize>)> = vec![
        (matrix![[5, 3, 0], [2, 4, 1], [2, 0, 4]], 3, vec![0, 1, 2]),
        (matrix![[0, 1, 3], [2, 4, 0], [0, -2, -6]], 2, vec![0, 1]),
        (matrix![[1, 2, 3], [2, 4, 6]], 1, vec![0]),
        (matrix![[0, 0], [0, 0]], 0, vec![]),
        (matrix![[0, 0, 1], [0, 1, 0]], 2, vec![1, 2]),
    ];
    for (m, rank, pivots) in cases {
        let echelon = m.rref().unwrap();
        assert_eq!(
            (m.rank().unwrap(), echelon.pivot_columns),
            (rank, pivots),
            "rank of {m}"
        );
    }
    let echelon = matrix![[0, 1, 3], [2, 4, 0], [0, -2, -6]].rref().unwrap();
    assert_eq!(echelon.matrix, matrix![[1, 0, -6], [0, 1, 3], [0, 0, 0]]);
}

#[test]
fn nullspace_of_the_homogeneous_system_1_2() {
    // x2 + 3 x3 = 0 gives x2 = -3 x3; 2 x1 + 4 x2 = 0 gives x1 = -2 x2 = 6 x3.
    let a = matrix![[0, 1, 3], [2, 4, 0], [0, -2, -6]];
    assert_eq!(a.nullspace().unwrap(), vec![Matrix::column([6, -3, 1])]);
}

#[test]
fn inverse_of_the_matrix_of_1_3_by_hand() {
    // Cofactors of [[4, 1, 2], [-2, 2, 1], [4, 0, -3]] over det = -42, worked out by hand.
    let a = matrix![[4, 1, 2], [-2, 2, 1], [4, 0, -3]];
    let expected = matrix![
        [rat(1, 7), rat(-1, 14), rat(1, 14)],
        [rat(1, 21), rat(10, 21), rat(4, 21)],
        [rat(4, 21), rat(-2, 21), rat(-5, 21)]
    ];
    assert_eq!(a.inv().unwrap(), expected);
    assert_eq!(&a * &expected, Matrix::identity(3));
}

#[test]
fn shape_errors_name_both_shapes() {
    let a = matrix![[1, 2, 3]];
    let b = matrix![[1, 2]];
    assert_eq!(
        a.try_mul(&b).unwrap_err().to_string(),
        "matrix multiplication (the left factor's columns must match the right factor's rows): shapes 1×3 and 1×2 do not fit"
    );
    assert_eq!(
        a.try_add(&b).unwrap_err().to_string(),
        "matrix addition: shapes 1×3 and 1×2 do not fit"
    );
    assert_eq!(
        a.det().unwrap_err().to_string(),
        "det needs a square matrix, not a 1×3 one"
    );
    assert_eq!(
        Matrix::try_from_rows(vec![vec![1.into()], vec![]])
            .unwrap_err()
            .to_string(),
        "row 1 has 0 entries, but the first row has 1"
    );
}

#[test]
#[should_panic(expected = "shapes 1×3 and 1×2 do not fit")]
fn the_product_operator_panics_with_the_shapes() {
    let _ = matrix![[1, 2, 3]] * matrix![[1, 2]];
}

#[test]
fn construction_blocks_and_elementwise_operations() {
    let x = sym("x");
    let m = matrix![[x, 1], [0, x.pow(2)]];
    assert_eq!(m.transpose(), matrix![[x, 0], [1, x.pow(2)]]);
    assert_eq!(m.diff(x).unwrap(), matrix![[1, 0], [0, 2 * x]]);
    assert_eq!(m.subs(x, 3).unwrap(), matrix![[3, 1], [0, 9]]);
    assert_eq!(m.trace().unwrap(), x + x.pow(2));
    assert_eq!(2 * &m - &m, m);
    let stacked = Matrix::hstack(&[&Matrix::identity(2), &Matrix::column([5, 6])]).unwrap();
    assert_eq!(stacked, matrix![[1, 0, 5], [0, 1, 6]]);
    let tall = Matrix::vstack(&[&stacked, &Matrix::zeros(1, 3)]).unwrap();
    assert_eq!(tall.shape(), (3, 3));
    assert_eq!(tall[(2, 2)], 0.into());
    assert_eq!(
        m.to_latex(),
        "\\begin{bmatrix} x & 1 \\\\ 0 & x^{2} \\end{bmatrix}"
    );
}

#[test]
fn powers_and_entry_assignment() {
    let a = sym("a");
    let mut m = matrix![[a, 1], [0, a]];
    assert_eq!(m.pow(0).unwrap(), Matrix::identity(2));
    assert_eq!(
        m.pow(3).unwrap(),
        matrix![[a.pow(3), 3 * a.pow(2)], [0, a.pow(3)]]
    );
    m[(1, 0)] = Expr::one();
    assert_eq!(m.det().unwrap(), a.pow(2) - 1);
    assert!(matches!(
        matrix![[1, 2]].pow(2),
        Err(MatrixError::NotSquare {
            operation: "pow",
            shape: (1, 2)
        })
    ));
}

#[test]
fn jacobian_of_a_pendulum_like_vector_field() {
    let [q, w] = [sym("q"), sym("w")];
    let field = Matrix::column([w, -sin(q) - w / 2]);
    assert_eq!(
        field.jacobian(&[q, w]).unwrap(),
        matrix![[0, 1], [-cos(q), rat(-1, 2)]]
    );
}

#[test]
fn characteristic_polynomials_match_the_determinant_of_lambda_minus_a() {
    let lambda = sym("lambda");
    let a = sym("a");
    let cases = vec![
        matrix![[4, 1, 2], [-2, 2, 1], [4, 0, -3]],
        matrix![[0, 1], [-4, -2]],
        matrix![[a, 1, 0], [0, 2, a], [1, 0, 3]],
    ];
    for m in cases {
        let shifted = (&Matrix::identity(m.n_rows()) * lambda) - &m;
        let by_cofactors = shifted.det().unwrap();
        assert_eq!(m.charpoly(lambda).unwrap(), by_cofactors, "charpoly of {m}");
    }
}

#[test]
fn eigenvalues_exact_where_possible_numeric_otherwise() {
    let five = sqrt(5);
    let cases: Vec<(Matrix, Vec<Eigenvalue>)> = vec![
        (
            matrix![[2, 1], [1, 2]],
            exact_roots(&[(1.into(), 1), (3.into(), 1)]),
        ),
        (
            matrix![[0, 1], [-2, -3]],
            exact_roots(&[((-2).into(), 1), ((-1).into(), 1)]),
        ),
        (matrix![[1, 1], [0, 1]], exact_roots(&[(1.into(), 2)])),
        (
            matrix![[1, 1], [1, 0]],
            exact_roots(&[(rat(1, 2) - five / 2, 1), (rat(1, 2) + five / 2, 1)]),
        ),
        (
            matrix![[0, -1], [1, 0]],
            vec![Eigenvalue {
                value: RootValue::ConjugatePair {
                    real_part: 0.into(),
                    imaginary_part: 1.into(),
                },
                multiplicity: 1,
            }],
        ),
    ];
    for (m, expected) in cases {
        assert_eq!(m.eig().unwrap(), expected, "eig of {m}");
    }
    // x³ − 2 (companion matrix): irreducible over Q, so numeric, and it says so.
    let companion = matrix![[0, 0, 2], [1, 0, 0], [0, 1, 0]];
    let eigenvalues = companion.eig().unwrap();
    assert!(eigenvalues.iter().all(|e| !e.value.is_exact()));
    assert_eq!(eigenvalues.iter().map(Eigenvalue::count).sum::<usize>(), 3);
}

#[test]
fn eigenvectors_satisfy_a_v_equals_lambda_v() {
    let cases = vec![
        matrix![[2, 1], [1, 2]],
        matrix![[1, 1], [1, 0]],
        matrix![[2, 0, 0], [0, 2, 0], [0, 0, 3]],
        matrix![[4, 1, 2], [0, 2, 1], [0, 0, 4]],
    ];
    for m in cases {
        for pair in m.eigenvectors().unwrap() {
            let RootValue::Exact(value) = pair.eigenvalue.value else {
                continue;
            };
            assert!(
                !pair.eigenvectors.is_empty(),
                "an exact eigenvalue of {m} has a vector"
            );
            for v in &pair.eigenvectors {
                let residual = (&m * v - v * value).expand().unwrap();
                assert!(
                    residual.is_zero(),
                    "A v = λ v for {m}, λ = {value}, v = {v}"
                );
            }
        }
    }
    let repeated = matrix![[2, 0, 0], [0, 2, 0], [0, 0, 3]]
        .eigenvectors()
        .unwrap();
    assert_eq!(repeated[0].eigenvectors.len(), 2);
}

#[test]
fn equal_eigenvalues_of_different_blocks_are_merged() {
    // [[1, 1], [0, e]] with e = (x² − 1)/(x − 1) − x = (x + 1) − x = 1 is the Jordan block
    // J₂(1): the eigenvalue 1 has multiplicity 2 and a one-dimensional eigenspace spanned by
    // (1, 0), since A − I = [[0, 1], [0, 0]].
    let x = sym("x");
    let e = (x.pow(2) - 1) / (x - 1) - x;
    let jordan = Matrix::from_rows(vec![vec![Expr::one(), Expr::one()], vec![Expr::zero(), e]]);
    let eigenvalues = jordan.eig().unwrap();
    assert_eq!(eigenvalues.len(), 1, "{eigenvalues:?}");
    assert_eq!(eigenvalues[0].multiplicity, 2);
    let RootValue::Exact(value) = eigenvalues[0].value else {
        panic!("{eigenvalues:?}");
    };
    assert!(
        crate::rational_function::cancel(value - 1)
            .unwrap()
            .is_zero()
    );
    let pairs = jordan.eigenvectors().unwrap();
    assert_eq!(pairs.len(), 1);
    assert_eq!(pairs[0].eigenvectors, vec![Matrix::column([1, 0])]);
}

#[test]
fn symbolic_quadratic_eigenvalues_use_assumptions() {
    let k = sym("k").assume(positive());
    // The undamped oscillator x'' = -k x: eigenvalues ±i√k.
    let eigenvalues = matrix![[0, 1], [-k, 0]].eig().unwrap();
    assert_eq!(
        eigenvalues,
        vec![Eigenvalue {
            value: RootValue::ConjugatePair {
                real_part: 0.into(),
                imaginary_part: sqrt(k)
            },
            multiplicity: 1,
        }]
    );
    assert_eq!(
        roots(k.pow(2), k).unwrap().exact_values(),
        vec![0.into(), 0.into()]
    );
}

/// Regression for the pitfall in the design: elimination that pivots on
/// `m₂·l₁·l_S2·cos(φ₁ − φ₂)` divides by the cosine. The inverse and the solution of
/// `M(φ)·φ̈ = f` must have `det M` as their only denominator.
#[test]
fn double_pendulum_mass_matrix_inverse_divides_only_by_the_determinant() {
    let [j1, j2, m1, m2, l1, ls1, ls2] =
        ["J_G1xx", "J_G2xx", "m_G1", "m_G2", "l_1", "l_S1", "l_S2"]
            .map(|name| sym(name).assume(positive()));
    let [phi1, phi2] = [coord("phi_1"), coord("phi_2")];
    let coupling = m2 * l1 * ls2 * cos(phi1 - phi2);
    let mass = matrix![
        [j1 + m1 * ls1.pow(2) + m2 * l1.pow(2), coupling],
        [coupling, j2 + m2 * ls2.pow(2)]
    ];
    let determinant = mass.det().unwrap();
    let [f1, f2] = [sym("f_1"), sym("f_2")];
    let analysis = crate::solve::linsolve(&mass, &Matrix::column([f1, f2])).unwrap();
    let accelerations = analysis
        .solution
        .unique()
        .expect("M is generically nonsingular")
        .clone();
    for entry in accelerations
        .entries()
        .iter()
        .chain(mass.inv().unwrap().entries())
    {
        let denominator = entry.denom();
        let is_det = denominator == determinant || denominator == (-determinant).expand().unwrap();
        assert!(
            is_det,
            "the only denominator of {entry} is ±det M, not {denominator}"
        );
        assert!(
            !has_division(entry.numer()),
            "no nested division in {entry}"
        );
    }
    let verification = analysis.verify(&mass, &Matrix::column([f1, f2]));
    assert!(verification.holds_exactly(), "{verification:?}");
}

/// True if a negative power (a division) occurs anywhere in `value`.
fn has_division(value: Expr) -> bool {
    let here = match value.view() {
        crate::expr::View::Pow { exponent, .. } => crate::canonical::looks_negative(exponent),
        crate::expr::View::Mul { factors, .. } => factors
            .iter()
            .any(|factor| crate::canonical::looks_negative(factor.coefficient)),
        _ => false,
    };
    here || value.children().into_iter().any(has_division)
}

fn config() -> Config {
    Config {
        cases: 96,
        rng_seed: RngSeed::Fixed(0x11A5_0E1C),
        failure_persistence: None,
        ..Config::default()
    }
}

/// A random matrix of small integers, or of small rationals when `rational` is set.
fn matrix_strategy(n_rows: usize, n_cols: usize) -> impl Strategy<Value = Matrix> {
    (
        proptest::collection::vec((-4i64..=4, 1i64..=3), n_rows * n_cols),
        any::<bool>(),
    )
        .prop_map(move |(entries, rational)| {
            let mut values = entries.into_iter();
            Matrix::from_fn(n_rows, n_cols, |_, _| {
                let (numer, denom) = values.next().unwrap_or((0, 1));
                Expr::rational(
                    Rational::new(numer, if rational { denom } else { 1 }).unwrap_or_default(),
                )
            })
        })
}

/// A random matrix that is singular by construction: its last row is a combination of others.
fn singular_strategy(n: usize) -> impl Strategy<Value = Matrix> {
    (matrix_strategy(n, n), -2i64..=2, -2i64..=2).prop_map(move |(m, first, second)| {
        let mut rows = m.to_rows();
        let combination: Vec<Expr> = (0..n)
            .map(|col| {
                (Expr::integer(first) * rows[0][col]
                    + Expr::integer(second) * rows[n.saturating_sub(2)][col])
                    .expand()
                    .unwrap()
            })
            .collect();
        rows[n - 1] = combination;
        Matrix::from_rows(rows)
    })
}

fn shapes() -> impl Strategy<Value = (usize, usize)> {
    (1usize..=4, 1usize..=4)
}

use symlab_poly::Rational;

proptest! {
    #![proptest_config(config())]

    #[test]
    fn rank_nullspace_and_transpose_agree(m in shapes().prop_flat_map(|(r, c)| matrix_strategy(r, c))) {
        let rank = m.rank().unwrap();
        prop_assert!(rank <= m.n_rows().min(m.n_cols()));
        prop_assert_eq!(rank, m.transpose().rank().unwrap());
        let basis = m.nullspace().unwrap();
        prop_assert_eq!(basis.len(), m.n_cols() - rank);
        for v in &basis {
            prop_assert!((&m * v).expand().unwrap().is_zero(), "A v = 0 for {}", v);
        }
        let echelon = m.rref().unwrap();
        prop_assert_eq!(echelon.pivot_columns.len(), rank);
        prop_assert_eq!(echelon.matrix.rank().unwrap(), rank);
    }

    #[test]
    fn consistent_systems_are_solved_and_verified(
        (m, x0) in shapes().prop_flat_map(|(r, c)| (matrix_strategy(r, c), matrix_strategy(c, 1)))
    ) {
        let b = &m * &x0;
        let analysis = crate::solve::linsolve(&m, &b).unwrap();
        prop_assert!(analysis.verify(&m, &b).holds_exactly());
        prop_assert_eq!(analysis.rank_a, analysis.rank_augmented);
        match &analysis.solution {
            crate::solve::LinSolution::Unique(x) => prop_assert_eq!(x, &x0),
            crate::solve::LinSolution::Infinite { nullspace_basis, .. } => {
                prop_assert_eq!(nullspace_basis.len(), m.n_cols() - analysis.rank_a);
            }
            crate::solve::LinSolution::None { .. } => prop_assert!(false, "a consistent system has a solution"),
        }
    }

    #[test]
    fn arbitrary_right_hand_sides_agree_with_the_ranks(
        (m, b) in shapes().prop_flat_map(|(r, c)| (matrix_strategy(r, c), matrix_strategy(r, 1)))
    ) {
        let analysis = crate::solve::linsolve(&m, &b).unwrap();
        prop_assert_eq!(analysis.rank_a, m.rank().unwrap());
        prop_assert_eq!(analysis.rank_augmented, Matrix::hstack(&[&m, &b]).unwrap().rank().unwrap());
        prop_assert_eq!(analysis.solution.is_none(), analysis.rank_a < analysis.rank_augmented);
        prop_assert!(analysis.verify(&m, &b).holds_exactly());
    }

    #[test]
    fn determinants_multiply_and_inverses_invert(
        (a, b) in (1usize..=4).prop_flat_map(|n| (matrix_strategy(n, n), matrix_strategy(n, n)))
    ) {
        let product = (&a * &b).expand().unwrap();
        prop_assert_eq!(product.det().unwrap(), (a.det().unwrap() * b.det().unwrap()).expand().unwrap());
        // Bareiss (exact numbers) and Berkowitz (division-free) agree.
        prop_assert_eq!(berkowitz::determinant(&a).unwrap(), a.det().unwrap());
        match a.inv() {
            Ok(inverse) => prop_assert_eq!((&a * &inverse).expand().unwrap(), Matrix::identity(a.n_rows())),
            Err(MatrixError::Singular { rank, .. }) => {
                prop_assert!(a.det().unwrap().is_zero());
                prop_assert_eq!(rank, a.rank().unwrap());
            }
            Err(other) => prop_assert!(false, "unexpected error {}", other),
        }
    }

    #[test]
    fn singular_matrices_are_recognised(m in (2usize..=4).prop_flat_map(singular_strategy)) {
        prop_assert!(m.det().unwrap().is_zero());
        prop_assert!(m.rank().unwrap() < m.n_rows());
        let singular = matches!(m.inv(), Err(MatrixError::Singular { .. }));
        prop_assert!(singular, "inv of a singular matrix is an error");
    }

    /// A symbolic matrix `N + a·P` checked at a random exact point `a = p/q`: the symbolic
    /// determinant, inverse and solution, evaluated there, equal the exact answers for the
    /// numeric matrix.
    #[test]
    fn symbolic_matrices_agree_with_numbers_at_random_points(
        (n_part, p_part, b, numer, denom) in (1usize..=3).prop_flat_map(|n| (
            matrix_strategy(n, n), matrix_strategy(n, n), matrix_strategy(n, 1), -5i64..=5, 1i64..=4
        ))
    ) {
        let a = sym("a");
        let symbolic = (&n_part + &(&p_part * a)).expand().unwrap();
        let point = Expr::rational(Rational::new(numer, denom).unwrap_or_default());
        let at_point = symbolic.subs(a, point).unwrap().expand().unwrap();
        let determinant = symbolic.det().unwrap();
        prop_assert_eq!(determinant.subs(a, point).unwrap().expand().unwrap(), at_point.det().unwrap());
        if !determinant.is_zero() && !at_point.det().unwrap().is_zero() {
            let solution = crate::solve::linsolve(&symbolic, &b).unwrap();
            let exact = crate::solve::linsolve(&at_point, &b).unwrap();
            let symbolic_x = solution.solution.unique().expect("nonsingular").subs(a, point).unwrap().expand().unwrap();
            prop_assert_eq!(Some(&symbolic_x), exact.solution.unique());
            let inverse_at_point = symbolic.inv().unwrap().subs(a, point).unwrap().expand().unwrap();
            prop_assert_eq!(inverse_at_point, at_point.inv().unwrap());
        }
    }
}

#[test]
fn block_triangular_matrices_split_into_their_diagonal_blocks() {
    let [k, c, tau] = ["k", "c", "tau"].map(|name| sym(name).assume(positive()));
    // A mass–spring–damper driven through a first-order lag: block upper triangular.
    let system = matrix![[0, 1, 0], [-k, -c, 1], [0, 0, -1 / tau]];
    let eigenvalues = system.eig().unwrap();
    assert_eq!(eigenvalues.iter().map(Eigenvalue::count).sum::<usize>(), 3);
    assert!(eigenvalues.contains(&Eigenvalue {
        value: RootValue::Exact(-1 / tau),
        multiplicity: 1
    }));
    let upper = matrix![[1, 2, 3], [0, 1, 5], [0, 0, 2]].eig().unwrap();
    assert_eq!(upper, exact_roots(&[(1.into(), 2), (2.into(), 1)]));
}
