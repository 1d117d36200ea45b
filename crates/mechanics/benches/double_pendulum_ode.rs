//! Benchmark: the double pendulum of the lab sheet (Exercise 1.8 (ii),
//! cart fixed, parameters of Table 1.2) integrated for 100 s with `ode45` at rtol 1e-8, atol
//! 1e-10, once with the right-hand side symlab derives and compiles and once with the same
//! right-hand side written by hand in Rust.
//!
//! The compiled right-hand side is the whole pipeline a book block uses: `pendulum_on_cart`
//! (two links, independent parameters, friction on the relative joint rates) → the numbers of
//! Table 1.2 substituted → `explicit_rhs_factored` (M(q)·q̈ = f solved by LDLᵀ elimination,
//! unexpanded) → `CompiledFunction`. Before timing,
//! the two right-hand sides are checked to agree at a sample state.
//!
//! `cargo bench -p symlab-mechanics --bench double_pendulum_ode` gives divan's medians;
//! `SYMLAB_ODE_ONE_SHOT=1` set prints, for each right-hand side, one JSON line with the seconds
//! of one integration, the number of right-hand-side evaluations and the final state, which
//! `bench/compare_numeric.sh` compares with scipy.

use std::cell::{Cell, RefCell};
use std::hint::black_box;
use std::time::Instant;

use symlab_cas::{Expr, sym};
use symlab_mechanics::{CartDrive, JointFriction, LinkModel, PendulumConfig, pendulum_on_cart};
use symlab_numeric::{CompiledFunction, OdeOptions, Trajectory, integrate_ode};

// The hand-written right-hand side is shared with the numeric crate's `pendulum_rhs` benchmark.
#[path = "../../numeric/benches/common/double_pendulum.rs"]
mod double_pendulum;
use double_pendulum::*;

/// The initial state [φ₁, φ₂, φ̇₁, φ̇₂] (angles from the upward vertical), and the interval.
const INITIAL: [f64; 4] = [0.5, -0.3, 0.0, 0.0];
const END_TIME: f64 = 100.0;

/// The compiled right-hand side ẋ = F(x) with x = [φ₁, φ₂, φ̇₁, φ̇₂].
fn compiled_rhs() -> CompiledFunction {
    let config = PendulumConfig {
        n_links: 2,
        link_model: LinkModel::General,
        cart_drive: CartDrive::Fixed,
        joint_friction: JointFriction::RelativeRates,
    };
    let pendulum = pendulum_on_cart(&config).expect("two links");
    let state_space = pendulum.model.state_space().expect("the state space");
    let number = |value: f64| Expr::float(value).expect("finite");
    let parameters: Vec<(Expr, Expr)> = [
        ("l_1", L_1),
        ("l_S1", L_S1),
        ("l_S2", L_S2),
        ("m_G1", M_G1),
        ("m_G2", M_G2),
        ("J_G1xx", J_G1),
        ("J_G2xx", J_G2),
        ("k_G1", K_G1),
        ("k_G2", K_G2),
        ("g", G),
    ]
    .into_iter()
    .map(|(name, value)| (sym(name), number(value)))
    .collect();
    let rhs = state_space
        .subs_many(&parameters)
        .expect("numbers substitute")
        .explicit_rhs_factored()
        .expect("M is regular");
    CompiledFunction::compile(rhs.entries(), state_space.state()).expect("the rhs compiles")
}

fn options() -> OdeOptions {
    OdeOptions {
        relative_tolerance: 1e-8,
        absolute_tolerance: 1e-10,
        ..OdeOptions::default()
    }
}

/// One integration with the compiled right-hand side; (trajectory, evaluations).
fn integrate_compiled(compiled: &CompiledFunction) -> (Trajectory, u64) {
    let evaluator = RefCell::new(compiled.evaluator());
    let count = Cell::new(0u64);
    let trajectory = integrate_ode(
        |_, state, derivative| {
            count.set(count.get() + 1);
            evaluator
                .borrow_mut()
                .eval_into(state, derivative)
                .expect("four states in, four derivatives out");
        },
        (0.0, END_TIME),
        &INITIAL,
        options(),
    )
    .expect("the integration succeeds");
    (trajectory, count.get())
}

/// One integration with the hand-written right-hand side; (trajectory, evaluations).
fn integrate_by_hand() -> (Trajectory, u64) {
    let count = Cell::new(0u64);
    let trajectory = integrate_ode(
        |_, state, derivative| {
            count.set(count.get() + 1);
            let state = state.try_into().expect("four states");
            rhs_by_hand(state, derivative.try_into().expect("four derivatives"));
        },
        (0.0, END_TIME),
        &INITIAL,
        options(),
    )
    .expect("the integration succeeds");
    (trajectory, count.get())
}

/// The state at which the right-hand sides are compared (here and with scipy).
const SAMPLE: [f64; 4] = [0.3, -0.7, 1.1, -0.4];

fn check_agreement(compiled: &CompiledFunction) {
    let state = SAMPLE;
    let mut by_hand = [0.0; 4];
    rhs_by_hand(&state, &mut by_hand);
    let from_compiled = compiled.eval(&state).expect("four inputs");
    for (compiled_value, hand_value) in from_compiled.iter().zip(by_hand) {
        assert!(
            (compiled_value - hand_value).abs() <= 1e-12 * hand_value.abs().max(1.0),
            "compiled {compiled_value} vs hand-written {hand_value}"
        );
    }
}

fn json_numbers(values: &[f64]) -> String {
    let shown: Vec<String> = values.iter().map(|value| format!("{value:e}")).collect();
    format!("[{}]", shown.join(", "))
}

fn main() {
    let compiled = compiled_rhs();
    check_agreement(&compiled);
    eprintln!(
        "compiled right-hand side: {} instructions",
        compiled.n_instructions()
    );
    if std::env::var_os("SYMLAB_ODE_ONE_SHOT").is_none() {
        divan::main();
        return;
    }
    for name in ["symlab compiled", "hand-written Rust"] {
        // The best of ten (scipy takes its best of three; each of its runs takes seconds).
        let mut best = f64::INFINITY;
        let mut result = None;
        for _ in 0..10 {
            let start = Instant::now();
            let run = if name == "symlab compiled" {
                integrate_compiled(&compiled)
            } else {
                integrate_by_hand()
            };
            best = best.min(start.elapsed().as_secs_f64());
            result = Some(run);
        }
        let (trajectory, evaluations) = result.expect("ten runs");
        let last = trajectory.states.last().expect("a trajectory ends");
        let mut sample = [0.0; 4];
        if name == "symlab compiled" {
            sample.copy_from_slice(&compiled.eval(&SAMPLE).expect("four inputs"));
        } else {
            rhs_by_hand(&SAMPLE, &mut sample);
        }
        println!(
            "{{\"rhs\": \"{name}\", \"seconds\": {best:e}, \"evaluations\": {evaluations}, \"final_state\": {}, \"sample_rhs\": {}}}",
            json_numbers(last),
            json_numbers(&sample)
        );
    }
}

#[divan::bench(sample_count = 10)]
fn compiled_ode45(bencher: divan::Bencher) {
    let compiled = compiled_rhs();
    bencher.bench_local(|| black_box(integrate_compiled(&compiled)));
}

#[divan::bench(sample_count = 10)]
fn hand_written_ode45() {
    black_box(integrate_by_hand());
}
