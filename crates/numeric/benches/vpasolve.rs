//! Benchmark: `vpasolve` on a small nonlinear system, the symlab side of the toolbox
//! comparison's `vpasolve_circle_exponential` row; `bench/sympy_toolbox.py` times SymPy's
//! `nsolve` on the same system from the same start point.
//!
//! The system is x² + y² = 4, eˣ + y = 1 from (1, −1.7), whose root there is near
//! (1.0042, −1.7296); it has no closed form (x solves x² + (1 − eˣ)² = 4). Every iteration
//! builds the equations on symbols no earlier iteration used, so each call is a first call:
//! it derives and compiles the Jacobian and checks the root by the engine's own evaluation
//! (SymPy's cache is cleared before its timed call, likewise).
//!
//! Run with `cargo bench -p symlab-numeric --bench vpasolve`; `bench/compare_toolbox.sh` runs
//! it with the other toolbox operations.

use std::sync::atomic::{AtomicU64, Ordering};

use divan::Bencher;
use symlab_cas::{Expr, eq, exp, sym};
use symlab_numeric::{NumericRoot, vpasolve};

fn main() {
    // The root found must be one: on the circle of radius 2 and on the curve y = 1 − eˣ.
    let root = circle_exponential(fresh_symbols(["x", "y"]));
    let (x, y) = (root.values[0].1, root.values[1].1);
    assert!(
        (x * x + y * y - 4.0).abs() < 1e-10 && (x.exp() + y - 1.0).abs() < 1e-10,
        "vpasolve's root ({x}, {y}) does not solve the system"
    );
    assert!(
        (x - 1.0042).abs() < 1e-3 && (y + 1.7296).abs() < 1e-3,
        "vpasolve found ({x}, {y}), not the root near the start point"
    );
    divan::main();
}

/// Symbols named `name_k` for a `k` that no earlier call used.
fn fresh_symbols<const N: usize>(names: [&str; N]) -> [Expr; N] {
    static GENERATION: AtomicU64 = AtomicU64::new(0);
    let generation = GENERATION.fetch_add(1, Ordering::Relaxed);
    names.map(|name| sym(&format!("{name}_{generation}")))
}

/// vpasolve([x² + y² = 4, eˣ + y = 1], [x, y], [1, −1.7]).
fn circle_exponential([x, y]: [Expr; 2]) -> NumericRoot {
    vpasolve(
        &[eq(x.pow(2) + y.pow(2), 4), eq(exp(x) + y, 1)],
        &[x, y],
        &[1.0, -1.7],
    )
    .expect("converges from the start point")
}

/// vpasolve([x² + y² = 4, eˣ + y = 1], [x, y], [1, −1.7]), a first call each time.
#[divan::bench(sample_count = 30, sample_size = 1)]
fn vpasolve_circle_exponential(bencher: Bencher) {
    bencher
        .with_inputs(|| fresh_symbols(["x", "y"]))
        .bench_values(circle_exponential);
}
