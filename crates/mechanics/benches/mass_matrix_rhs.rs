//! Benchmark: the right-hand side `ẋ = [q̇; M(q)⁻¹·f]` of the n-link pendulum on a cart
//! (force-driven cart, n = 1, 2, 3) evaluated two ways: compiled (`symlab_numeric::
//! MassMatrixModel::rhs`, M and f compiled, then an LU solve) and interpreted
//! (`StateSpaceModel::eval_rhs`, which walks the expressions with a map of values and solves by
//! Gaussian elimination). Both are checked to agree before timing.
//!
//! Run with `cargo bench -p symlab-mechanics --bench mass_matrix_rhs`.

use std::collections::HashMap;
use std::hint::black_box;

use symlab_cas::{Expr, sym};
use symlab_mechanics::{
    CartDrive, JointFriction, LinkModel, PendulumConfig, StateSpaceModel, pendulum_on_cart,
};
use symlab_numeric::MassMatrixModel;

/// The model with every parameter replaced by a number (lengths, masses and inertias of a
/// laboratory pendulum), its state and input values at one point.
fn numeric_model(n_links: usize) -> (StateSpaceModel, Vec<f64>, Vec<f64>) {
    let pendulum = pendulum_on_cart(&PendulumConfig {
        n_links,
        link_model: LinkModel::General,
        cart_drive: CartDrive::Force,
        joint_friction: JointFriction::RelativeRates,
    })
    .expect("the pendulum is generated");
    let mut numbers = vec![
        (sym("g"), Expr::float(9.81).unwrap()),
        (sym("m_W"), Expr::float(2.0).unwrap()),
    ];
    for (k, link) in pendulum.links.iter().enumerate() {
        let scale = 1.0 / (k as f64 + 1.0);
        for (symbol, value) in [
            (link.length, 0.4 * scale),
            (link.centre_distance, 0.2 * scale),
            (link.mass, 0.8 * scale),
            (link.inertia, 0.01 * scale),
            (link.friction, 0.003),
        ] {
            numbers.push((symbol, Expr::float(value).unwrap()));
        }
    }
    let model = pendulum
        .model
        .state_space()
        .expect("the state space is derived")
        .subs_many(&numbers)
        .expect("numbers substitute");
    let n_states = model.n_states();
    let state: Vec<f64> = (0..n_states).map(|i| 0.3 - 0.17 * i as f64).collect();
    (model, state, vec![0.5])
}

fn values_of(model: &StateSpaceModel, state: &[f64], input: &[f64]) -> HashMap<Expr, f64> {
    model
        .state()
        .iter()
        .copied()
        .zip(state.iter().copied())
        .chain(model.inputs().iter().copied().zip(input.iter().copied()))
        .collect()
}

fn compiled_model(model: &StateSpaceModel) -> MassMatrixModel {
    MassMatrixModel::compile(
        model.mass_matrix(),
        model.remaining_terms(),
        model.state(),
        model.inputs(),
    )
    .expect("the model compiles")
}

fn main() {
    for n_links in [1, 2, 3] {
        let (model, state, input) = numeric_model(n_links);
        let compiled = compiled_model(&model)
            .rhs(&state, &input)
            .expect("M is regular");
        let interpreted = model
            .eval_rhs(&values_of(&model, &state, &input))
            .expect("M is regular");
        for (compiled_value, interpreted_value) in compiled.iter().zip(&interpreted) {
            assert!(
                (compiled_value - interpreted_value).abs()
                    <= 1e-10 * interpreted_value.abs().max(1.0),
                "{n_links} links: compiled {compiled_value} vs interpreted {interpreted_value}"
            );
        }
    }
    divan::main();
}

#[divan::bench(args = [1, 2, 3])]
fn compiled(bencher: divan::Bencher, n_links: usize) {
    let (model, state, input) = numeric_model(n_links);
    let simulator = compiled_model(&model);
    bencher.bench_local(|| {
        black_box(
            simulator
                .rhs(black_box(&state), black_box(&input))
                .expect("M is regular"),
        )
    });
}

#[divan::bench(args = [1, 2, 3])]
fn interpreted(bencher: divan::Bencher, n_links: usize) {
    let (model, state, input) = numeric_model(n_links);
    let values = values_of(&model, &state, &input);
    bencher.bench_local(|| black_box(model.eval_rhs(black_box(&values)).expect("M is regular")));
}
