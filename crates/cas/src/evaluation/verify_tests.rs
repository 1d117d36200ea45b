//! Unit tests of `verify.rs`.
use super::*;
use crate::{cos, exp, matrix, sin, sym, time};

#[test]
fn the_checks_read_as_sentences() {
    assert_eq!(
        Check::Exact {
            method: CheckMethod::ForwardTransform
        }
        .to_string(),
        "checked: L{f} − F simplifies to 0"
    );
    assert_eq!(
        Check::Exact {
            method: CheckMethod::Derivative
        }
        .to_string(),
        "checked: d/dx ∫f dx = f exactly"
    );
    assert_eq!(
        Check::Numeric {
            method: CheckMethod::InverseTransform,
            points: 12,
            tolerance: 1e-9
        }
        .to_string(),
        "checked numerically: L⁻¹{F} − f is 0 to 1e-9 at 12 sample points"
    );
}

#[test]
fn combined_numeric_checks_report_the_fewest_points() {
    // A result checked at 12 points and at 9 points is backed by 9 in each of them.
    let twelve = Evidence::Numeric { points: 12 };
    let nine = Evidence::Numeric { points: 9 };
    assert_eq!(twelve.and(nine), nine);
    assert_eq!(nine.and(twelve), nine);
    assert_eq!(Evidence::Exact.and(nine), nine);
    let method = CheckMethod::Derivative;
    let checked = Check::from_evidence(method, twelve).and(Check::from_evidence(method, nine));
    assert_eq!(
        checked,
        Check::Numeric {
            method,
            points: 9,
            tolerance: crate::spot_check::TOLERANCE
        }
    );
}

#[test]
fn a_wrong_antiderivative_is_rejected() {
    // ∫x·e^x dx = (x − 1)e^x (by parts); (x + 1)e^x differs by 2e^x in its derivative.
    let x = sym("x");
    let integrand = x * exp(x);
    let right = check_antiderivative(integrand, (x - 1) * exp(x), x).unwrap();
    assert!(right.is_exact(), "{right}");
    let wrong = check_antiderivative(integrand, (x + 1) * exp(x), x).unwrap_err();
    assert!(wrong.detail.contains("d/dx"), "{}", wrong.detail);
}

#[test]
fn a_wrong_eigenvalue_is_rejected() {
    // [[2, 1], [1, 2]]: det(λI − A) = (λ − 1)(λ − 3), so 1 and 3; 2 is not an eigenvalue.
    let a = matrix![[2, 1], [1, 2]];
    let exact = |value: i64, multiplicity| Root {
        value: RootValue::Exact(value.into()),
        multiplicity,
    };
    assert!(check_eigenvalues(&a, &[exact(1, 1), exact(3, 1)]).is_ok());
    assert!(check_eigenvalues(&a, &[exact(1, 1), exact(2, 1)]).is_err());
    // Multiplicities must add up to the size.
    assert!(check_eigenvalues(&a, &[exact(1, 1)]).is_err());
    // [[0, −2], [2, 0]] has ±2i; ±i is wrong.
    let rotation = matrix![[0, -2], [2, 0]];
    let pair = |imaginary: i64| Root {
        value: RootValue::ConjugatePair {
            real_part: Expr::zero(),
            imaginary_part: imaginary.into(),
        },
        multiplicity: 1,
    };
    assert!(check_eigenvalues(&rotation, &[pair(2)]).is_ok());
    assert!(check_eigenvalues(&rotation, &[pair(1)]).is_err());
    // A numeric value close to √2 passes for [[0, 2], [1, 0]], one far from it does not.
    let numeric = |real: f64| Root {
        value: RootValue::Numeric {
            real,
            imaginary: 0.0,
        },
        multiplicity: 1,
    };
    let root_two = matrix![[0, 2], [1, 0]];
    let good = [numeric(2f64.sqrt()), numeric(-(2f64.sqrt()))];
    assert!(!check_eigenvalues(&root_two, &good).unwrap().is_exact());
    assert!(check_eigenvalues(&root_two, &[numeric(1.5), numeric(-1.5)]).is_err());
}

#[test]
fn a_missing_or_repeated_eigenvalue_is_rejected() {
    let exact = |value: Expr, multiplicity| Root {
        value: RootValue::Exact(value),
        multiplicity,
    };
    // [[2, 1], [1, 2]]: p(λ) = (λ − 1)(λ − 3) = λ² − 4λ + 3. Claiming 1 twice makes the
    // multiplicities add up to 2, but p′(1) = 2·1 − 4 = −2 ≠ 0, so 1 is a simple root.
    let a = matrix![[2, 1], [1, 2]];
    let twice = check_eigenvalues(&a, &[exact(1.into(), 2)]).unwrap_err();
    assert!(
        twice.detail.contains("derivative of order 1"),
        "{}",
        twice.detail
    );
    // Listing 1 as two simple eigenvalues is caught as a repetition.
    let repeated = check_eigenvalues(&a, &[exact(1.into(), 1), exact(1.into(), 1)]);
    assert!(repeated.is_err());
    // [[1, 1], [0, e]] with e = (x² − 1)/(x − 1) − x = 1 is a Jordan block: p(λ) =
    // (λ − 1)(λ − e) = (λ − 1)², so 1 has multiplicity 2 (p(1) = 0, p′(1) = 1 − e = 0),
    // and 1 and e are not two eigenvalues.
    let x = sym("x");
    let e = (x.pow(2) - 1) / (x - 1) - x;
    let jordan = Matrix::from_rows(vec![vec![Expr::one(), Expr::one()], vec![Expr::zero(), e]]);
    assert!(check_eigenvalues(&jordan, &[exact(1.into(), 2)]).is_ok());
    let split = check_eigenvalues(&jordan, &[exact(1.into(), 1), exact(e, 1)]).unwrap_err();
    assert!(split.detail.contains("are equal"), "{}", split.detail);
    // A pair of multiplicity 2 needs (λ² + 1)² | p: [[0, −1], [1, 0]] ⊕ [[0, −1], [1, 0]]
    // has p = (λ² + 1)², while [[0, −1], [1, 0]] ⊕ [[0, −2], [2, 0]] has
    // (λ² + 1)(λ² + 4), where ±i is a simple pair.
    let pair = |imaginary: i64, multiplicity| Root {
        value: RootValue::ConjugatePair {
            real_part: Expr::zero(),
            imaginary_part: imaginary.into(),
        },
        multiplicity,
    };
    let doubled = matrix![[0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 0, -1], [0, 0, 1, 0]];
    assert!(check_eigenvalues(&doubled, &[pair(1, 2)]).is_ok());
    let different = matrix![[0, -1, 0, 0], [1, 0, 0, 0], [0, 0, 0, -2], [0, 0, 2, 0]];
    assert!(check_eigenvalues(&different, &[pair(1, 1), pair(2, 1)]).is_ok());
    assert!(check_eigenvalues(&different, &[pair(1, 2)]).is_err());
}

#[test]
fn a_wrong_eigenvector_is_rejected() {
    // A·(1, 1) = 3·(1, 1) for [[2, 1], [1, 2]]; (1, 0) is not an eigenvector, nor is 0.
    let a = matrix![[2, 1], [1, 2]];
    assert!(check_eigenvectors(&a, 3.into(), &[Matrix::column([1, 1])]).is_ok());
    assert!(check_eigenvectors(&a, 3.into(), &[Matrix::column([1, 0])]).is_err());
    assert!(check_eigenvectors(&a, 3.into(), &[Matrix::column([0, 0])]).is_err());
}

#[test]
fn a_wrong_matrix_exponential_is_rejected() {
    // e^{At} for A = [[0, 1], [−1, 0]] is [[cos t, sin t], [−sin t, cos t]] (a rotation);
    // its transpose satisfies E(0) = I but not E' = A·E.
    let t = time();
    let a = matrix![[0, 1], [-1, 0]];
    let right = Matrix::from_rows(vec![vec![cos(t), sin(t)], vec![-sin(t), cos(t)]]);
    assert!(check_matrix_exponential(&a, &right, t).is_ok());
    let wrong = right.transpose();
    assert!(check_matrix_exponential(&a, &wrong, t).is_err());
    // e^{t}·I solves E' = E for A = I, but [[e^t, t], [0, e^t]] does not.
    let identity = Matrix::identity(2);
    let off = Matrix::from_rows(vec![vec![exp(t), t], vec![Expr::zero(), exp(t)]]);
    assert!(check_matrix_exponential(&identity, &off, t).is_err());
}

#[test]
fn a_failed_substitution_is_no_check() {
    // x = 2 solves x + 1 = 3; x = 1 leaves the residual −1 in equation 1.
    let x = sym("x");
    let equations = [crate::eq(x + 1, 3)];
    let right = crate::solve(&equations, &[x]).unwrap();
    assert!(
        right
            .verify(&equations)
            .to_check(CheckMethod::Substitution)
            .is_ok()
    );
    let a = Matrix::from_rows(vec![vec![Expr::one()]]);
    let b = Matrix::column([3 - 1]);
    let wrong = crate::LinSolution::Unique(Matrix::column([1]));
    let detail = wrong
        .verify(&a, &b)
        .to_check(CheckMethod::LinearSystem)
        .unwrap_err();
    assert!(detail.contains("equation 1"), "{detail}");
}
