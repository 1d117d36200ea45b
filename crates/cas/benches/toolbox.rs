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
    Expr, InitialValues, Matrix, RewriteTarget, abs, coeffs, curl, divergence, dsolve_classified,
    eq, exp, fourier, func, func_derivative, gradient, hessian, ifourier, integrate, iztrans,
    limit, log, lt, numden, partfrac, pi, piecewise, rat, rewrite, series, sin, solve, sqrt, sym,
    tan, taylor, vpa, ztrans,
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

/// fourier(e^{−2|x|}, x, w) = 4/(w² + 4), checked by quadrature.
#[divan::bench(sample_count = 30, sample_size = 1)]
fn fourier_two_sided_exponential(bencher: Bencher) {
    bencher
        .with_inputs(|| fresh_symbols(["x", "w"]))
        .bench_values(|[x, w]| fourier(exp(-2 * abs(x)), x, w).expect("transforms"));
}

/// ifourier(4/(w² + 4), w, x) = e^{−2|x|}, checked by the forward transform.
#[divan::bench(sample_count = 30, sample_size = 1)]
fn ifourier_lorentzian(bencher: Bencher) {
    bencher
        .with_inputs(|| fresh_symbols(["x", "w"]))
        .bench_values(|[x, w]| ifourier(4 / (w.pow(2) + 4), w, x).expect("inverts"));
}

/// laplace of piecewise(t < 0, 0, t < 1, t, 1), a ramp that saturates.
#[divan::bench(sample_count = 30, sample_size = 1)]
fn piecewise_ramp_laplace(bencher: Bencher) {
    bencher
        .with_inputs(|| fresh_symbols(["t", "s"]))
        .bench_values(|[t, s]| {
            piecewise(&[(lt(t, 0), Expr::zero()), (lt(t, 1), t)], 1)
                .laplace(t, s)
                .expect("transforms")
        });
}

/// gradient(x²·y·sin z, [x, y, z]).
#[divan::bench(sample_count = 30, sample_size = 1)]
fn gradient_3(bencher: Bencher) {
    bencher
        .with_inputs(|| fresh_symbols(["x", "y", "z"]))
        .bench_values(|[x, y, z]| {
            gradient(x.pow(2) * y * sin(z), &[x, y, z]).expect("differentiates")
        });
}

/// divergence([x·y, y·z, z·x], [x, y, z]).
#[divan::bench(sample_count = 30, sample_size = 1)]
fn divergence_3(bencher: Bencher) {
    bencher
        .with_inputs(|| fresh_symbols(["x", "y", "z"]))
        .bench_values(|[x, y, z]| {
            divergence(&[x * y, y * z, z * x], &[x, y, z]).expect("differentiates")
        });
}

/// curl([−y·z, x·z, x·y], [x, y, z]).
#[divan::bench(sample_count = 30, sample_size = 1)]
fn curl_3(bencher: Bencher) {
    bencher
        .with_inputs(|| fresh_symbols(["x", "y", "z"]))
        .bench_values(|[x, y, z]| {
            curl(&[-y * z, x * z, x * y], &[x, y, z]).expect("differentiates")
        });
}

/// ztrans(n·(1/2)ⁿ, n, z) = 2z/(2z − 1)².
#[divan::bench(sample_count = 30, sample_size = 1)]
fn ztrans_geometric_ramp(bencher: Bencher) {
    bencher
        .with_inputs(|| fresh_symbols(["n", "z"]))
        .bench_values(|[n, z]| ztrans(n * rat(1, 2).pow(n), n, z).expect("transforms"));
}

/// iztrans(z/((z − 1)(z − 1/2)), z, n) = 2 − 2·(1/2)ⁿ.
#[divan::bench(sample_count = 30, sample_size = 1)]
fn iztrans_two_poles(bencher: Bencher) {
    bencher
        .with_inputs(|| fresh_symbols(["n", "z"]))
        .bench_values(|[n, z]| iztrans(z / ((z - 1) * (z - rat(1, 2))), z, n).expect("inverts"));
}

/// rewrite(tan(x)², sin/cos).
#[divan::bench(sample_count = 30, sample_size = 1)]
fn rewrite_tan_sin_cos(bencher: Bencher) {
    bencher
        .with_inputs(|| fresh_symbols(["x"]))
        .bench_values(|[x]| rewrite(tan(x).pow(2), RewriteTarget::SinCos).expect("rewrites"));
}

/// numden(1/x + x/(x + 1)).
#[divan::bench(sample_count = 30, sample_size = 1)]
fn numden_sum(bencher: Bencher) {
    bencher
        .with_inputs(|| fresh_symbols(["x"]))
        .bench_values(|[x]| numden(1 / x + x / (x + 1)).expect("splits"));
}

/// coeffs((x + 2)⁵, x).
#[divan::bench(sample_count = 30, sample_size = 1)]
fn coeffs_binomial(bencher: Bencher) {
    bencher
        .with_inputs(|| fresh_symbols(["x"]))
        .bench_values(|[x]| coeffs((x + 2).pow(5), x).expect("has coefficients"));
}

/// dsolve(y' = t·(1 + y²), y(0) = 0): separable, y = tan(t²/2).
#[divan::bench(sample_count = 30, sample_size = 1)]
fn dsolve_separable(bencher: Bencher) {
    bencher
        .with_inputs(|| fresh_symbols(["t"]))
        .bench_values(|[t]| {
            let ode = eq(func_derivative("y", 1, t), t * (1 + func("y", t).pow(2)));
            dsolve_classified(&ode, "y", t, &InitialValues::at(0, &[(0, 0.into())]))
                .expect("solves")
        });
}

/// dsolve(y' + y = y², y(0) = 1/2): Bernoulli.
#[divan::bench(sample_count = 30, sample_size = 1)]
fn dsolve_bernoulli(bencher: Bencher) {
    bencher
        .with_inputs(|| fresh_symbols(["t"]))
        .bench_values(|[t]| {
            let y = func("y", t);
            let ode = eq(func_derivative("y", 1, t) + y, y.pow(2));
            dsolve_classified(&ode, "y", t, &InitialValues::at(0, &[(0, rat(1, 2))]))
                .expect("solves")
        });
}

/// dsolve(2ty + 1 + (t² + 2y)·y' = 0, y(1) = 1): exact.
#[divan::bench(sample_count = 30, sample_size = 1)]
fn dsolve_exact(bencher: Bencher) {
    bencher
        .with_inputs(|| fresh_symbols(["t"]))
        .bench_values(|[t]| {
            let y = func("y", t);
            let ode = eq(
                2 * t * y + 1 + (t.pow(2) + 2 * y) * func_derivative("y", 1, t),
                0,
            );
            dsolve_classified(&ode, "y", t, &InitialValues::at(1, &[(0, 1.into())]))
                .expect("solves")
        });
}

/// dsolve(t²y'' − 2t·y' + 2y = 0, y(1) = 1, y'(1) = 0): Euler–Cauchy.
#[divan::bench(sample_count = 30, sample_size = 1)]
fn dsolve_euler_cauchy(bencher: Bencher) {
    bencher
        .with_inputs(|| fresh_symbols(["t"]))
        .bench_values(|[t]| {
            let ode = eq(
                t.pow(2) * func_derivative("y", 2, t) - 2 * t * func_derivative("y", 1, t)
                    + 2 * func("y", t),
                0,
            );
            let initial = InitialValues::at(1, &[(0, 1.into()), (1, 0.into())]);
            dsolve_classified(&ode, "y", t, &initial).expect("solves")
        });
}
