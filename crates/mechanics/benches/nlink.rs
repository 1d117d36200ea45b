//! Benchmark, the symlab side of the n-link suite: the equations of motion of the n-link
//! pendulum on a cart, n = 1…12, (a) derived — `pendulum_on_cart` and `M(q)·q̈ = f` — and
//! (b) solved for the accelerations by [`LagrangeModel::accelerations_factored`].
//!
//! Two modes:
//! - `cargo bench -p symlab-mechanics --bench nlink`: divan medians, warm (the arena already
//!   holds the model's nodes after the first sample; the canonical rules still run).
//! - With `SYMLAB_NLINK_ONE_SHOT=n` set, the binary derives and solves the n-link model once,
//!   cold (a fresh process), and prints two JSON lines — `derive` with `M` and `f` at a fixed
//!   pseudo-random state, `solve` with the accelerations there and their operation counts —
//!   which `bench/compare_nlink.sh` compares with SymPy, Maxima and symplex. The state comes
//!   from the Lehmer generator every tool of the comparison implements (see [`State`]).
//!   `SYMLAB_NLINK_DERIVE_ONLY` set as well stops after the first line.

use std::collections::HashMap;
use std::hint::black_box;
use std::time::Instant;

use symlab_cas::{Expr, View, coord, sym};
use symlab_mechanics::{
    CartDrive, JointFriction, LagrangeModel, LinkModel, PendulumConfig, pendulum_on_cart,
};

fn main() {
    match std::env::var("SYMLAB_NLINK_ONE_SHOT") {
        Ok(n) => one_shot(
            n.parse()
                .expect("SYMLAB_NLINK_ONE_SHOT is a number of links"),
        ),
        Err(_) => divan::main(),
    }
}

/// The model of the comparison: force on the cart, independent link parameters, friction in
/// the joints on the relative rates (the configuration of `reference/pendulum_on_cart.py`).
fn config(n_links: usize) -> PendulumConfig {
    PendulumConfig {
        n_links,
        link_model: LinkModel::General,
        cart_drive: CartDrive::Force,
        joint_friction: JointFriction::RelativeRates,
    }
}

fn derive(n_links: usize) -> LagrangeModel {
    let pendulum = pendulum_on_cart(&config(n_links)).expect("the generator accepts n ≥ 1");
    pendulum
        .model
        .equations_of_motion()
        .expect("the pendulum's equations derive");
    pendulum.model
}

#[divan::bench(args = [1, 2, 3, 4, 6, 8, 10, 12], sample_count = 5, sample_size = 1)]
fn derive_equations(n_links: usize) {
    black_box(derive(black_box(n_links)));
}

#[divan::bench(args = [1, 2, 3, 4, 6, 8, 10, 12], sample_count = 5, sample_size = 1)]
fn derive_and_solve(n_links: usize) {
    let model = derive(black_box(n_links));
    black_box(model.accelerations_factored().expect("M(q) is regular"));
}

/// The pseudo-random parameter values and state shared by all tools of the comparison: the
/// Lehmer generator `s ← 48271·s mod (2³¹ − 1)` from the seed 20261212, `u = s / (2³¹ − 1)`,
/// drawn in this order: for each link k = 1…n `l_k, l_Sk, m_Gk, J_Gkxx, k_Gk` (each
/// `0.5 + u`), then `m_W` (`0.5 + u`), `F_y` (`2u − 1`), then `y, φ_1…φ_n, ẏ, φ̇_1…φ̇_n`
/// (each `2u − 1`); `g = 9.81`.
struct State {
    seed: u64,
}

impl State {
    fn next(&mut self) -> f64 {
        const MODULUS: u64 = 2_147_483_647;
        self.seed = self.seed * 48_271 % MODULUS;
        self.seed as f64 / MODULUS as f64
    }

    fn values(n_links: usize) -> HashMap<Expr, f64> {
        let mut state = State { seed: 20_261_212 };
        let mut values = HashMap::from([(sym("g"), 9.81)]);
        for k in 1..=n_links {
            for name in [
                format!("l_{k}"),
                format!("l_S{k}"),
                format!("m_G{k}"),
                format!("J_G{k}xx"),
                format!("k_G{k}"),
            ] {
                values.insert(sym(&name), 0.5 + state.next());
            }
        }
        values.insert(sym("m_W"), 0.5 + state.next());
        values.insert(sym("F_y"), 2.0 * state.next() - 1.0);
        let mut coordinates = vec![coord("y")];
        coordinates.extend((1..=n_links).map(|k| coord(&format!("phi_{k}"))));
        for &q in &coordinates {
            values.insert(q, 2.0 * state.next() - 1.0);
        }
        for &q in &coordinates {
            values.insert(q.dot(), 2.0 * state.next() - 1.0);
        }
        values
    }
}

/// The operations of one node: n − 1 for a sum or product of n parts (the number counts as a
/// part unless it is 0 or 1), one per coefficient or exponent other than ±1, and one for a
/// power or a function; SymPy's `count_ops` counts the same way, up to signs.
fn local_operations(node: Expr) -> u64 {
    let non_unit =
        |coefficient: Expr| u64::from(!(coefficient.is_one() || coefficient == -Expr::one()));
    match node.view() {
        View::Number(_) | View::Symbol(_) | View::Applied { .. } => 0,
        View::Function { .. } | View::Pow { .. } => 1,
        View::Mul {
            coefficient,
            factors,
        } => {
            let parts = factors.len() as u64 + u64::from(!coefficient.is_exact_one());
            parts.saturating_sub(1) + factors.iter().map(|p| non_unit(p.coefficient)).sum::<u64>()
        }
        View::Add { constant, terms } => {
            let parts = terms.len() as u64 + u64::from(!constant.is_zero());
            parts.saturating_sub(1) + terms.iter().map(|p| non_unit(p.coefficient)).sum::<u64>()
        }
    }
}

/// (distinct operations of the graph, operations of the written-out tree) of `roots`.
fn operation_counts(roots: &[Expr]) -> (u64, f64) {
    let mut tree: HashMap<Expr, f64> = HashMap::new();
    let mut order = Vec::new();
    let mut stack: Vec<(Expr, bool)> = roots.iter().map(|&root| (root, false)).collect();
    while let Some((node, children_done)) = stack.pop() {
        if tree.contains_key(&node) {
            continue;
        }
        if children_done {
            let below: f64 = node.children().iter().map(|child| tree[child]).sum();
            tree.insert(node, local_operations(node) as f64 + below);
            order.push(node);
        } else {
            stack.push((node, true));
            stack.extend(node.children().into_iter().map(|child| (child, false)));
        }
    }
    let distinct = order.iter().map(|&node| local_operations(node)).sum();
    let written_out = roots.iter().map(|root| tree[root]).sum();
    (distinct, written_out)
}

fn json_numbers(values: &[f64]) -> String {
    let shown: Vec<String> = values.iter().map(|value| format!("{value:e}")).collect();
    format!("[{}]", shown.join(", "))
}

fn one_shot(n_links: usize) {
    let values = State::values(n_links);
    let evaluate = |expression: Expr| {
        expression
            .eval_f64(&values)
            .expect("every symbol has a value")
    };

    let start = Instant::now();
    let model = derive(n_links);
    let derive_seconds = start.elapsed().as_secs_f64();
    let equations = model.equations_of_motion().expect("derived above");
    let mass: Vec<f64> = equations
        .mass_matrix
        .entries()
        .iter()
        .map(|&e| evaluate(e))
        .collect();
    let forcing: Vec<f64> = equations
        .remaining_terms
        .entries()
        .iter()
        .map(|&e| evaluate(e))
        .collect();
    println!(
        "{{\"tool\": \"symlab\", \"n\": {n_links}, \"stage\": \"derive\", \"seconds\": {derive_seconds:e}, \"mass\": {}, \"forcing\": {}}}",
        json_numbers(&mass),
        json_numbers(&forcing)
    );

    if std::env::var_os("SYMLAB_NLINK_DERIVE_ONLY").is_some() {
        return;
    }
    let start = Instant::now();
    let factored = model.accelerations_factored().expect("M(q) is regular");
    let solve_seconds = start.elapsed().as_secs_f64();
    let accelerations: Vec<f64> = factored
        .accelerations
        .iter()
        .map(|&e| evaluate(e))
        .collect();
    let (distinct, written_out) = operation_counts(&factored.accelerations);
    println!(
        "{{\"tool\": \"symlab\", \"n\": {n_links}, \"stage\": \"solve\", \"seconds\": {:e}, \"accelerations\": {}, \"operations_graph\": {distinct}, \"operations_tree\": {written_out:e}}}",
        derive_seconds + solve_seconds,
        json_numbers(&accelerations)
    );
}
