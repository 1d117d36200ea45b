//! Benchmarks of the toolbox operations beyond the lab sheet, the symlab side of the toolbox
//! comparison: each operation on one fixed input, the same input that `bench/sympy_toolbox.py`
//! gives SymPy, so that `bench/compare_toolbox.sh` can print the ratio.
//!
//! Every iteration works on symbols no earlier iteration used (`x_17`, …), so every node is
//! new to the hash-consed arena and the time is that of a first call (SymPy's cache is cleared
//! before its timed call, likewise). Each call includes the engine's check of its own result.
//!
//! Run with `cargo bench -p symlab-cas --bench toolbox`.

use std::sync::atomic::{AtomicU64, Ordering};

use divan::Bencher;
use symlab_cas::{
    Expr, InitialValues, Matrix, dsolve_classified, eq, exp, func, func_derivative, hessian,
    integrate, limit, log, partfrac, pi, series, sin, solve, sqrt, sym, taylor, vpa,
};

fn main() {
    divan::main();
}

/// Symbols named `name_k` for a `k` that no earlier call used.
fn fresh_symbols<const N: usize>(names: [&str; N]) -> [Expr; N] {
    static GENERATION: AtomicU64 = AtomicU64::new(0);
    let generation = GENERATION.fetch_add(1, Ordering::Relaxed);
    names.map(|name| sym(&format!("{name}_{generation}")))
}

/// taylor(exp(x)·sin(x), x, 0, 8).
#[divan::bench(sample_count = 30, sample_size = 1)]
fn taylor_exp_sin(bencher: Bencher) {
    bencher
        .with_inputs(|| fresh_symbols(["x"]))
        .bench_values(|[x]| taylor(exp(x) * sin(x), x, 0, 8).expect("expands"));
}

/// series(cos(x)/x, x, 0, 6), a Laurent series.
#[divan::bench(sample_count = 30, sample_size = 1)]
fn series_laurent(bencher: Bencher) {
    bencher
        .with_inputs(|| fresh_symbols(["x"]))
        .bench_values(|[x]| series(symlab_cas::cos(x) / x, x, 0, 6).expect("expands"));
}

/// limit((exp(x) − 1 − x)/x², x, 0) = 1/2.
#[divan::bench(sample_count = 30, sample_size = 1)]
fn limit_removable(bencher: Bencher) {
    bencher
        .with_inputs(|| fresh_symbols(["x"]))
        .bench_values(|[x]| limit((exp(x) - 1 - x) / x.pow(2), x, 0).expect("has a limit"));
}

/// hessian(x³y²z + sin(xy), [x, y, z]).
#[divan::bench(sample_count = 30, sample_size = 1)]
fn hessian_3(bencher: Bencher) {
    bencher
        .with_inputs(|| fresh_symbols(["x", "y", "z"]))
        .bench_values(|[x, y, z]| {
            hessian(x.pow(3) * y.pow(2) * z + sin(x * y), &[x, y, z]).expect("differentiates")
        });
}

/// solve([x² + y² = 5, x − y = 1], [x, y]) by a Gröbner basis.
#[divan::bench(sample_count = 30, sample_size = 1)]
fn solve_polynomial_system(bencher: Bencher) {
    bencher
        .with_inputs(|| fresh_symbols(["x", "y"]))
        .bench_values(|[x, y]| {
            solve(&[eq(x.pow(2) + y.pow(2), 5), eq(x - y, 1)], &[x, y]).expect("solves")
        });
}

/// dsolve(t·y' + y = t², y(1) = 1): first-order linear, integrating factor.
#[divan::bench(sample_count = 30, sample_size = 1)]
fn dsolve_first_order_linear(bencher: Bencher) {
    bencher
        .with_inputs(|| fresh_symbols(["t"]))
        .bench_values(|[t]| {
            let ode = eq(t * func_derivative("y", 1, t) + func("y", t), t.pow(2));
            dsolve_classified(&ode, "y", t, &InitialValues::at(1, &[(0, 1.into())]))
                .expect("solves")
        });
}

/// partfrac(1/((x + 1)²(x² + 1)), x).
#[divan::bench(sample_count = 30, sample_size = 1)]
fn partfrac_repeated(bencher: Bencher) {
    bencher
        .with_inputs(|| fresh_symbols(["x"]))
        .bench_values(|[x]| partfrac(1 / ((x + 1).pow(2) * (x.pow(2) + 1)), x).expect("splits"));
}

/// integrate(x²·log(x), x), by parts.
#[divan::bench(sample_count = 30, sample_size = 1)]
fn integrate_polynomial_log(bencher: Bencher) {
    bencher
        .with_inputs(|| fresh_symbols(["x"]))
        .bench_values(|[x]| integrate(x.pow(2) * log(x), x).expect("integrates"));
}

/// expm of a 3×3 matrix with eigenvalues −1 and −1 ± 2i, at symbolic t.
#[divan::bench(sample_count = 30, sample_size = 1)]
fn expm_3x3_complex(bencher: Bencher) {
    bencher
        .with_inputs(|| fresh_symbols(["t"]))
        .bench_values(|[t]| {
            let a = Matrix::from_rows(vec![
                vec![Expr::from(-1), Expr::from(2), Expr::from(0)],
                vec![Expr::from(-2), Expr::from(-1), Expr::from(0)],
                vec![Expr::from(0), Expr::from(1), Expr::from(-1)],
            ]);
            a.expm(t).expect("has an exponential")
        });
}

/// vpa(exp(√2)·π, 50).
#[divan::bench(sample_count = 30, sample_size = 1)]
fn vpa_50_digits(bencher: Bencher) {
    bencher.bench(|| vpa(exp(sqrt(Expr::from(2))) * pi(), 50).expect("evaluates"));
}
