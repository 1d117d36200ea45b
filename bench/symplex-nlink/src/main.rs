//! The n-link pendulum on a cart with symplex, for the n-link suite: the model of
//! `symlab_mechanics::pendulum_on_cart` (force on the cart, independent link parameters,
//! friction on the relative joint rates) written with symplex's `dynamics` module, timed.
//!
//! Usage: `symplex-nlink N [derive]` (`derive` stops after the first line). Prints two JSON lines like the other tools of
//! `bench/compare_nlink.sh`: `derive` (positions by sin/cos, velocities by
//! `total_time_derivative`, energies, `euler_lagrange` plus the friction and force terms,
//! `mass_matrix` and `f = −(equations at q̈ = 0)`, so that `M·q̈ = f`) with M and f at the shared
//! pseudo-random state, and `solve` (the above plus `Matrix::solve(M, f)`) with the
//! accelerations there and their `count_ops`. The state is drawn as in `bench/nlink/state.py`.

use std::time::Instant;

use symplex::dynamics::{
    GeneralizedCoordinate, euler_lagrange, mass_matrix, total_time_derivative,
};
use symplex::prelude::*;

/// The values of bench/nlink/state.py, as (name, value) in the order drawn.
fn shared_values(n: usize) -> Vec<(String, f64)> {
    const MODULUS: u64 = 2_147_483_647;
    let mut seed: u64 = 20_261_212;
    let mut draw = || {
        seed = seed * 48_271 % MODULUS;
        seed as f64 / MODULUS as f64
    };
    let mut values = vec![("g".to_string(), 9.81)];
    for k in 1..=n {
        for name in [
            format!("l_{k}"),
            format!("l_S{k}"),
            format!("m_G{k}"),
            format!("J_G{k}xx"),
            format!("k_G{k}"),
        ] {
            values.push((name, 0.5 + draw()));
        }
    }
    values.push(("m_W".to_string(), 0.5 + draw()));
    values.push(("F_y".to_string(), 2.0 * draw() - 1.0));
    let coordinates: Vec<String> = std::iter::once("y".to_string())
        .chain((1..=n).map(|k| format!("phi_{k}")))
        .collect();
    for name in &coordinates {
        values.push((name.clone(), 2.0 * draw() - 1.0));
    }
    for name in &coordinates {
        values.push((format!("dot_{name}"), 2.0 * draw() - 1.0));
    }
    values
}

fn json_numbers(values: &[f64]) -> String {
    let shown: Vec<String> = values.iter().map(|value| format!("{value:e}")).collect();
    format!("[{}]", shown.join(", "))
}

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|arg| arg.parse().ok())
        .expect("usage: symplex-nlink N");
    let ctx = Context::new();
    let names: Vec<String> = std::iter::once("y".to_string())
        .chain((1..=n).map(|k| format!("phi_{k}")))
        .collect();

    let start = Instant::now();
    let q: Vec<Ex> = names.iter().map(|name| ctx.symbol(name)).collect();
    let q_dot: Vec<Ex> = names
        .iter()
        .map(|name| ctx.symbol(&format!("dot_{name}")))
        .collect();
    let q_ddot: Vec<Ex> = names
        .iter()
        .map(|name| ctx.symbol(&format!("ddot_{name}")))
        .collect();
    let coordinates: Vec<GeneralizedCoordinate<'_>> = (0..=n)
        .map(|i| GeneralizedCoordinate {
            q: &q[i],
            q_dot: &q_dot[i],
            q_ddot: &q_ddot[i],
        })
        .collect();
    let half = ctx.rational(1, 2);
    let g = ctx.symbol("g");
    let force = ctx.symbol("F_y");
    let mut joint_y = q[0].clone();
    let mut joint_z = ctx.int(0);
    let mut kinetic = &(&half * &ctx.symbol("m_W")) * &q_dot[0].powi(2);
    let mut potential = ctx.int(0);
    let mut dissipation = ctx.int(0);
    for k in 1..=n {
        let length = ctx.symbol(&format!("l_{k}"));
        let centre = ctx.symbol(&format!("l_S{k}"));
        let mass = ctx.symbol(&format!("m_G{k}"));
        let inertia = ctx.symbol(&format!("J_G{k}xx"));
        let friction = ctx.symbol(&format!("k_G{k}"));
        let (sine, cosine) = (q[k].sin(), q[k].cos());
        let centre_y = &joint_y - &(&centre * &sine);
        let centre_z = &joint_z + &(&centre * &cosine);
        let velocity_y = total_time_derivative(&centre_y, &coordinates);
        let velocity_z = total_time_derivative(&centre_z, &coordinates);
        let speed_squared = &velocity_y.powi(2) + &velocity_z.powi(2);
        kinetic = &(&kinetic + &(&(&half * &mass) * &speed_squared))
            + &(&(&half * &inertia) * &q_dot[k].powi(2));
        potential = &potential + &(&(&mass * &g) * &centre_z);
        let relative_rate = if k == 1 {
            q_dot[1].clone()
        } else {
            &q_dot[k] - &q_dot[k - 1]
        };
        dissipation = &dissipation + &(&(&half * &friction) * &relative_rate.powi(2));
        joint_y = &joint_y - &(&length * &sine);
        joint_z = &joint_z + &(&length * &cosine);
    }
    let lagrange = euler_lagrange(&kinetic, &potential, &coordinates);
    let residuals: Vec<Ex> = lagrange
        .iter()
        .enumerate()
        .map(|(i, equation)| {
            let with_friction = equation + &dissipation.diff(&q_dot[i]);
            if i == 0 {
                (&with_friction - &force).eval()
            } else {
                with_friction.eval()
            }
        })
        .collect();
    let velocities: Vec<&Ex> = q_dot.iter().collect();
    let mass = mass_matrix(&kinetic, &velocities).expect("n + 1 ≥ 1 velocities");
    let forcing_entries: Vec<Ex> = residuals
        .iter()
        .map(|residual| {
            let at_rest = q_ddot
                .iter()
                .fold(residual.clone(), |value, a| value.subs(a, &ctx.int(0)));
            (-&at_rest).eval()
        })
        .collect();
    let forcing = Matrix::col_vector(forcing_entries).expect("n + 1 ≥ 1 entries");
    let derive_seconds = start.elapsed().as_secs_f64();

    let values = shared_values(n);
    let symbols: Vec<Ex> = values.iter().map(|(name, _)| ctx.symbol(name)).collect();
    let pairs: Vec<(&Ex, f64)> = symbols.iter().zip(values.iter().map(|(_, v)| *v)).collect();
    let at_state = |entry: &Ex| {
        entry
            .eval_f64_with(&pairs)
            .expect("every symbol has a value")
    };
    let mass_values: Vec<f64> = mass.iter().map(at_state).collect();
    let forcing_values: Vec<f64> = forcing.iter().map(at_state).collect();
    println!(
        "{{\"tool\": \"symplex\", \"version\": \"0.57.0\", \"n\": {n}, \"stage\": \"derive\", \"seconds\": {derive_seconds:e}, \"mass\": {}, \"forcing\": {}}}",
        json_numbers(&mass_values),
        json_numbers(&forcing_values)
    );

    if std::env::args().nth(2).as_deref() == Some("derive") {
        return;
    }
    let start = Instant::now();
    match mass.solve(&forcing) {
        Ok(solution) => {
            let solve_seconds = start.elapsed().as_secs_f64();
            let accelerations: Vec<f64> = solution.iter().map(at_state).collect();
            let operations: usize = solution.iter().map(Ex::count_ops).sum();
            println!(
                "{{\"tool\": \"symplex\", \"n\": {n}, \"stage\": \"solve\", \"seconds\": {:e}, \"accelerations\": {}, \"operations_tree\": {operations}}}",
                derive_seconds + solve_seconds,
                json_numbers(&accelerations)
            );
        }
        Err(error) => {
            let message = error.to_string().replace('"', "'");
            println!(
                "{{\"tool\": \"symplex\", \"n\": {n}, \"stage\": \"solve\", \"error\": \"{message}\"}}"
            );
        }
    }
}
