//! Linearisation against central finite differences of the nonlinear right-hand side.
//!
//! For the pendulum on a cart (n = 1, 2, 3 links, force drive) at the upright rest position
//! with the holding force solved as an unknown, the linear model's A and B must equal the
//! Jacobians of `F(x, u) = [q̇; M⁻¹·f]` computed numerically by central differences
//! (step 1e-5, truncation error O(h²) ≈ 1e-10) to 1e-6, at seeded random parameter values.

use std::collections::HashMap;

use symlab_cas::{Expr, sym};
use symlab_mechanics::{
    CartDrive, HoldingInput, JointFriction, LinkModel, OperatingPoint, PendulumConfig,
    holding_inputs, linearise, pendulum_on_cart,
};

const STEP: f64 = 1e-5;
const TOLERANCE: f64 = 1e-6;

/// A seeded stream of parameter values in [0.2, 1.5] (a 64-bit linear congruential
/// generator, Knuth's MMIX constants).
struct ParameterSource(u64);

impl ParameterSource {
    fn next_value(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        0.2 + 1.3 * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
    }
}

#[test]
fn linear_model_matches_finite_differences_at_the_upright_equilibrium() {
    let mut source = ParameterSource(0x11AE_A815);
    let configs = [
        (1, LinkModel::PointMass, JointFriction::None),
        (2, LinkModel::General, JointFriction::RelativeRates),
        (3, LinkModel::UniformRod, JointFriction::AbsoluteRates),
    ];
    let no_values = HashMap::new();
    for (n_links, link_model, joint_friction) in configs {
        let pendulum = pendulum_on_cart(&PendulumConfig {
            n_links,
            link_model,
            cart_drive: CartDrive::Force,
            joint_friction,
        })
        .unwrap();
        let model = pendulum.model.state_space().unwrap();
        let cart_rest = sym("y_r");
        let mut positions = vec![cart_rest];
        positions.extend(vec![Expr::zero(); n_links]);
        let point = OperatingPoint::new(&positions, &[HoldingInput::Unknown]);
        assert_eq!(holding_inputs(&model, &point).unwrap(), vec![Expr::zero()]);
        let linear = linearise(&model, &point).unwrap();

        // Numbers for every parameter and for the cart's rest position.
        let mut parameters: Vec<Expr> = vec![cart_rest];
        let entries = model.mass_matrix().entries().iter();
        for entry in entries.chain(model.remaining_terms().entries()) {
            for symbol in entry.free_symbols() {
                let is_input = model.inputs().contains(&symbol);
                if symbol != symlab_cas::time() && !is_input && !parameters.contains(&symbol) {
                    parameters.push(symbol);
                }
            }
        }
        let numbers: Vec<(Expr, Expr)> = parameters
            .iter()
            .map(|&parameter| (parameter, Expr::float(source.next_value()).unwrap()))
            .collect();
        let numeric = linear.subs_many(&numbers).unwrap();
        let mut base: HashMap<Expr, f64> = numbers
            .iter()
            .map(|&(parameter, value)| (parameter, value.eval_f64(&no_values).unwrap()))
            .collect();
        let state = model.state().to_vec();
        for (&variable, &rest) in state.iter().zip(&numeric.state_at_rest) {
            base.insert(variable, rest.eval_f64(&no_values).unwrap());
        }
        let force = model.inputs()[0];
        base.insert(force, 0.0);

        let mut variables = state.clone();
        variables.push(force);
        for (column, &variable) in variables.iter().enumerate() {
            let shifted = |delta: f64| {
                let mut values = base.clone();
                values.insert(variable, base[&variable] + delta);
                model.eval_rhs(&values).unwrap()
            };
            let (plus, minus) = (shifted(STEP), shifted(-STEP));
            for row in 0..state.len() {
                let difference = (plus[row] - minus[row]) / (2.0 * STEP);
                let entry = if column < state.len() {
                    numeric.a[(row, column)]
                } else {
                    numeric.b[(row, column - state.len())]
                };
                let symbolic = entry.eval_f64(&no_values).unwrap();
                assert!(
                    (symbolic - difference).abs() <= TOLERANCE * difference.abs().max(1.0),
                    "n = {n_links}: ∂F{row}/∂{} = {symbolic} symbolically, {difference} by differences",
                    variable.to_input()
                );
            }
        }
        // The outputs are the cart position and the angles: C = [I 0], D = 0.
        let n = n_links + 1;
        for row in 0..n {
            for col in 0..2 * n {
                assert_eq!(linear.c[(row, col)], Expr::integer(i64::from(row == col)));
            }
            assert_eq!(linear.d[(row, 0)], Expr::zero());
        }
    }
}
