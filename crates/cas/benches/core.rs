//! Benchmarks of the engine core, the symlab side of the engine-core comparison:
//! construction, expand, diff, multivariate gcd and simplify — the same
//! operations, on the same inputs, that `bench/sympy_core.py` times in SymPy,
//! so that `bench/compare_core.sh` can print the ratio.
//!
//! Each operation that builds expressions is measured twice:
//!
//! * `*_cold`: every iteration works on symbols that no earlier iteration
//!   used (`x_17`, `y_17`, …), so every node it builds is new to the
//!   process-wide hash-consed arena. This is the first-call cost, and it is
//!   compared with SymPy run on an empty cache.
//! * `*_warm`: every iteration repeats the same call on the same symbols, so
//!   the arena already holds every node (the canonicalisation rules still run
//!   each time). Compared with SymPy repeating the call on a warm cache.
//!
//! Inputs that are not part of the measured operation (the expression to
//! differentiate, the polynomials of the gcd, the entries of RᵀR) are built
//! outside the timing.
//! The gcd works on `Poly` values, which the arena never sees, so it has one
//! variant.
//!
//! Run with `cargo bench -p symlab-cas --bench core`.

use std::sync::atomic::{AtomicU64, Ordering};

use divan::{Bencher, black_box};
use symlab_cas::{Expr, View, cos, diff, simplify, sin, sym};
use symlab_poly::{Poly, Rational, gcd};

fn main() {
    divan::main();
}

/// Symbols named `name_k` for a `k` that no earlier call used, so that every
/// expression built from them is new to the arena.
fn fresh_symbols<const N: usize>(names: [&str; N]) -> [Expr; N] {
    static GENERATION: AtomicU64 = AtomicU64::new(0);
    let generation = GENERATION.fetch_add(1, Ordering::Relaxed);
    names.map(|name| sym(&format!("{name}_{generation}")))
}

/// The number of terms of a sum, its constant included (1 for anything else).
fn n_terms(value: Expr) -> usize {
    match value.view() {
        View::Add { constant, terms } => terms.len() + usize::from(!constant.is_zero()),
        _ => 1,
    }
}

// (a) Construction.

/// Σ_{i=1}^{1000} i·x^i·y^(i mod 7), built from scratch (one canonical sum of
/// 1000 canonical products).
fn sum_of_products([x, y]: [Expr; 2]) -> Expr {
    (1..=1000).map(|i: i32| i * x.pow(i) * y.pow(i % 7)).sum()
}

#[divan::bench(sample_count = 50, sample_size = 1)]
fn construction_cold(bencher: Bencher) {
    bencher
        .with_inputs(|| fresh_symbols(["x", "y"]))
        .bench_values(sum_of_products);
}

#[divan::bench(max_time = 5)]
fn construction_warm(bencher: Bencher) {
    let symbols = [sym("x"), sym("y")];
    bencher.bench(|| sum_of_products(black_box(symbols)));
}

// (b) Expand.

/// expand((x + y + z + 1)^15): 816 terms.
fn expand_power([x, y, z]: [Expr; 3]) -> Expr {
    let expanded = (x + y + z + 1).pow(15).expand().expect("the power expands");
    debug_assert_eq!(n_terms(expanded), 816);
    expanded
}

#[divan::bench(sample_count = 20, sample_size = 1)]
fn expand_cold(bencher: Bencher) {
    bencher
        .with_inputs(|| fresh_symbols(["x", "y", "z"]))
        .bench_values(expand_power);
}

#[divan::bench(max_time = 5)]
fn expand_warm(bencher: Bencher) {
    let symbols = [sym("x"), sym("y"), sym("z")];
    bencher.bench(|| expand_power(black_box(symbols)));
}

// (c) Differentiation of a large expression.

/// expand((1 + x + y + sin(x) + cos(x))^10): 1001 terms mixing powers of
/// x, y, sin(x) and cos(x), and the variable x to differentiate by.
fn trig_polynomial([x, y]: [Expr; 2]) -> (Expr, Expr) {
    let value = (1 + x + y + sin(x) + cos(x))
        .pow(10)
        .expand()
        .expect("the power expands");
    assert_eq!(n_terms(value), 1001, "1001 terms");
    (value, x)
}

fn differentiate((value, x): (Expr, Expr)) -> Expr {
    diff(value, x).expect("the expression differentiates")
}

#[divan::bench(sample_count = 20, sample_size = 1)]
fn diff_large_cold(bencher: Bencher) {
    bencher
        .with_inputs(|| trig_polynomial(fresh_symbols(["x", "y"])))
        .bench_values(differentiate);
}

#[divan::bench(max_time = 5)]
fn diff_large_warm(bencher: Bencher) {
    let input = trig_polynomial([sym("x"), sym("y")]);
    bencher.bench(|| differentiate(black_box(input)));
}

// (d) Multivariate gcd.

/// The pair (x+y+z+1)^5·(x−y+2)^3 and (x+y+z+1)^5·(x+3y−z)^3 as polynomials
/// in x, y, z, built directly in the polynomial layer.
fn gcd_inputs() -> (Poly, Poly) {
    let n_vars = 3;
    let [x, y, z] = [0, 1, 2].map(|index| Poly::var(index, n_vars));
    let constant = |value: i64| Poly::constant(Rational::from(value), n_vars);
    let common = (&(&(&x + &y) + &z) + &constant(1)).pow(5);
    let left = (&(&x - &y) + &constant(2)).pow(3);
    let right = (&(&x + &y.scale(&Rational::from(3))) - &z).pow(3);
    (&common * &left, &common * &right)
}

/// gcd of `gcd_inputs()`: (x+y+z+1)^5, 56 terms.
#[divan::bench(max_time = 5)]
fn gcd_multivariate(bencher: Bencher) {
    let (a, b) = gcd_inputs();
    assert_eq!(gcd(&a, &b).n_terms(), 56, "the gcd is (x+y+z+1)^5");
    bencher.bench(|| gcd(black_box(&a), black_box(&b)));
}

// (e) Simplify.

/// A 3×3 matrix of expressions, row by row.
type Matrix3 = [[Expr; 3]; 3];

fn matrix_product(left: &Matrix3, right: &Matrix3) -> Matrix3 {
    std::array::from_fn(|row| {
        std::array::from_fn(|column| (0..3).map(|k| left[row][k] * right[k][column]).sum())
    })
}

fn transpose(matrix: &Matrix3) -> Matrix3 {
    std::array::from_fn(|row| std::array::from_fn(|column| matrix[column][row]))
}

/// The nine entries of RᵀR for R = Rz(a)·Ry(b)·Rx(c), multiplied out by hand
/// (sums of products of sines and cosines, not expanded).
fn rotation_gram([a, b, c]: [Expr; 3]) -> [Expr; 9] {
    let (zero, one) = (Expr::zero(), Expr::one());
    let rz = [
        [cos(a), -sin(a), zero],
        [sin(a), cos(a), zero],
        [zero, zero, one],
    ];
    let ry = [
        [cos(b), zero, sin(b)],
        [zero, one, zero],
        [-sin(b), zero, cos(b)],
    ];
    let rx = [
        [one, zero, zero],
        [zero, cos(c), -sin(c)],
        [zero, sin(c), cos(c)],
    ];
    let r = matrix_product(&matrix_product(&rz, &ry), &rx);
    let gram = matrix_product(&transpose(&r), &r);
    std::array::from_fn(|index| gram[index / 3][index % 3])
}

/// Simplifies every entry; the result is the identity matrix.
fn simplify_entries(entries: [Expr; 9]) -> [Expr; 9] {
    entries.map(|entry| simplify(entry).expect("the entry simplifies"))
}

#[divan::bench(sample_count = 20, sample_size = 1)]
fn simplify_rotation_cold(bencher: Bencher) {
    bencher
        .with_inputs(|| rotation_gram(fresh_symbols(["a", "b", "c"])))
        .bench_values(simplify_entries);
}

#[divan::bench(max_time = 5)]
fn simplify_rotation_warm(bencher: Bencher) {
    let entries = rotation_gram([sym("a"), sym("b"), sym("c")]);
    let identity: [Expr; 9] = std::array::from_fn(|index| Expr::from(i32::from(index % 4 == 0)));
    assert_eq!(
        simplify_entries(entries),
        identity,
        "RᵀR simplifies to the identity"
    );
    bencher.bench(|| simplify_entries(black_box(entries)));
}
