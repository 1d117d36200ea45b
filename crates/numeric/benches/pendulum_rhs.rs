//! Benchmark: the double pendulum's right-hand side (Exercise 1.8 of the lab sheet) evaluated
//! by a `CompiledFunction` against the same formulas written by hand in Rust.
//!
//! The goal is the compiled function within 3× of hand-written Rust. Run with
//! `cargo bench -p symlab-numeric --bench pendulum_rhs`; the ratio is the two medians of one run.
//! Before timing, both are checked to agree at a sample state.

use std::hint::black_box;

use symlab_cas::{Expr, coord, cos, sin};
use symlab_numeric::CompiledFunction;

#[path = "common/double_pendulum.rs"]
mod double_pendulum;
use double_pendulum::*;

/// The accelerations by Cramer's rule on M(φ)·φ̈ = f(φ, φ̇), with the mass matrix and forces of
/// the Lagrange equations derived by hand (joint friction on the relative velocity φ̇₂ − φ̇₁).
fn accelerations_symbolic() -> (Vec<Expr>, Vec<Expr>) {
    let [phi_1, phi_2] = [coord("phi_1"), coord("phi_2")];
    let [rate_1, rate_2] = [phi_1.dot(), phi_2.dot()];
    let number = |value: f64| Expr::float(value).expect("the parameters are finite");
    let coupling = number(M_G2 * L_1 * L_S2);
    let m11 = number(J_G1 + M_G1 * L_S1 * L_S1 + M_G2 * L_1 * L_1);
    let m22 = number(J_G2 + M_G2 * L_S2 * L_S2);
    let m12 = coupling * cos(phi_2 - phi_1);
    let f1 = coupling * rate_2.pow(2) * sin(phi_2 - phi_1)
        + number(G * (M_G2 * L_1 + M_G1 * L_S1)) * sin(phi_1)
        - number(K_G1) * rate_1
        + number(K_G2) * (rate_2 - rate_1);
    let f2 = -coupling * rate_1.pow(2) * sin(phi_2 - phi_1) + number(G * M_G2 * L_S2) * sin(phi_2)
        - number(K_G2) * (rate_2 - rate_1);
    let determinant = m11 * m22 - m12 * m12;
    let outputs = vec![
        rate_1,
        rate_2,
        (f1 * m22 - m12 * f2) / determinant,
        (m11 * f2 - m12 * f1) / determinant,
    ];
    (outputs, vec![phi_1, phi_2, rate_1, rate_2])
}

fn main() {
    let (outputs, inputs) = accelerations_symbolic();
    let compiled =
        CompiledFunction::compile(&outputs, &inputs).expect("the right-hand side compiles");
    let state = [0.3, -0.7, 1.1, -0.4];
    let mut by_hand = [0.0; 4];
    rhs_by_hand(&state, &mut by_hand);
    let from_compiled = compiled.eval(&state).expect("four inputs");
    for (compiled_value, hand_value) in from_compiled.iter().zip(by_hand) {
        assert!(
            (compiled_value - hand_value).abs() <= 1e-12 * hand_value.abs().max(1.0),
            "compiled {compiled_value} vs hand-written {hand_value}"
        );
    }
    println!(
        "compiled right-hand side: {} instructions",
        compiled.n_instructions()
    );
    divan::main();
}

#[divan::bench]
fn compiled(bencher: divan::Bencher) {
    let (outputs, inputs) = accelerations_symbolic();
    let compiled =
        CompiledFunction::compile(&outputs, &inputs).expect("the right-hand side compiles");
    let mut evaluator = compiled.evaluator();
    let mut derivative = [0.0; 4];
    bencher.bench_local(|| {
        evaluator
            .eval_into(black_box(&[0.3, -0.7, 1.1, -0.4]), &mut derivative)
            .expect("shapes fit");
        black_box(derivative);
    });
}

#[divan::bench]
fn hand_written(bencher: divan::Bencher) {
    let mut derivative = [0.0; 4];
    bencher.bench_local(|| {
        rhs_by_hand(black_box(&[0.3, -0.7, 1.1, -0.4]), &mut derivative);
        black_box(derivative);
    });
}
