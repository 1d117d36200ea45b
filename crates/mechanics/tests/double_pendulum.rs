//! The sheet's double pendulum (Section 1.6, Exercise 1.8) on a fixed cart: our energies
//! against the expressions the sheet prints, and our standard form against a hand derivation.
//!
//! Hand derivation (written out here, independent of the crate). With
//! `a = J_G1xx + m_G1·l_S1² + m_G2·l_1²`, `b = m_G2·l_1·l_S2`, `d = J_G2xx + m_G2·l_S2²`,
//! `e = g·(m_G1·l_S1 + m_G2·l_1)`, `h = g·m_G2·l_S2`, `c = cos(φ₂ − φ₁)`, `s = sin(φ₂ − φ₁)`:
//!
//! ```text
//! W_kin = ½·(a·φ̇₁² + 2·b·c·φ̇₁·φ̇₂ + d·φ̇₂²),   W_pot = e·cos φ₁ + h·cos φ₂,
//! d/dt ∂L/∂φ̇₁ − ∂L/∂φ₁ = a·φ̈₁ + b·c·φ̈₂ − b·s·φ̇₂² − e·sin φ₁,
//! d/dt ∂L/∂φ̇₂ − ∂L/∂φ₂ = b·c·φ̈₁ + d·φ̈₂ + b·s·φ̇₁² − h·sin φ₂,
//! ```
//!
//! so `M = [a, b·c; b·c, d]`, `f = [b·s·φ̇₂² + e·sin φ₁ − ∂R/∂φ̇₁; −b·s·φ̇₁² + h·sin φ₂ − ∂R/∂φ̇₂]`.
//! A cart moving along y with prescribed acceleration ÿ = a_y adds `−ẏ·(m_G1·l_S1 + m_G2·l_1)·cos φ₁·φ̇₁`
//! and `−ẏ·m_G2·l_S2·cos φ₂·φ̇₂` to W_kin (plus ½·(m_G1 + m_G2)·ẏ²), whose Lagrange terms leave
//! `+(e/g)·cos φ₁·a_y` in f₁ and `+(h/g)·cos φ₂·a_y` in f₂ (the ẏ terms cancel). By Cramer's rule `φ̈₁ = (d·f₁ − b·c·f₂)/Δ`, `φ̈₂ = (a·f₂ − b·c·f₁)/Δ`, `Δ = a·d − b²·c²`.

use std::collections::HashMap;
use std::f64::consts::FRAC_PI_2;

use symlab_cas::{Expr, LinSolution, View, coord, cos, linsolve, rat, sym};
use symlab_mechanics::{
    CartDrive, JointFriction, LinkModel, PendulumConfig, PendulumOnCart, pendulum_on_cart,
    relative_angle_form, trig_normal_form, zero_check,
};
use symlab_numeric::{MassMatrixModel, OdeOptions, ode45};

fn sheet_pendulum(joint_friction: JointFriction) -> PendulumOnCart {
    pendulum_with(CartDrive::Fixed, joint_friction)
}

fn pendulum_with(cart_drive: CartDrive, joint_friction: JointFriction) -> PendulumOnCart {
    pendulum_on_cart(&PendulumConfig {
        n_links: 2,
        link_model: LinkModel::General,
        cart_drive,
        joint_friction,
    })
    .unwrap()
}

/// SplitMix64 (Steele, Lea and Flood, OOPSLA 2014), for seeded sample points.
struct SampleSource(u64);

impl SampleSource {
    fn unit(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }

    fn between(&mut self, low: f64, high: f64) -> f64 {
        low + (high - low) * self.unit()
    }
}

const PARAMETER_NAMES: [&str; 11] = [
    "l_1", "l_S1", "m_G1", "J_G1xx", "k_G1", "l_2", "l_S2", "m_G2", "J_G2xx", "k_G2", "g",
];

/// Table 1.2 of the sheet, and g.
const TABLE_1_2: [f64; 11] = [
    0.3230, 0.1870, 0.8810, 0.0134, 0.0032, 0.4800, 0.1940, 0.5510, 0.0208, 0.0012, 9.81,
];

/// A point: the parameters, and the angles and rates.
fn sample_point(parameters: &[f64; 11], angles: [f64; 2], rates: [f64; 2]) -> HashMap<Expr, f64> {
    let mut values: HashMap<Expr, f64> = PARAMETER_NAMES
        .iter()
        .zip(parameters)
        .map(|(name, &value)| (sym(name), value))
        .collect();
    for (k, (angle, rate)) in angles.iter().zip(rates).enumerate() {
        let phi = coord(&format!("phi_{}", k + 1));
        values.insert(phi, *angle);
        values.insert(phi.dot(), rate);
    }
    values
}

/// The hand-derived accelerations (module documentation) at a point.
fn hand_accelerations(values: &HashMap<Expr, f64>, joint_friction: JointFriction) -> [f64; 2] {
    let value = |name: &str| values[&sym(name)];
    let (phi_1, phi_2) = (values[&coord("phi_1")], values[&coord("phi_2")]);
    let (rate_1, rate_2) = (values[&coord("phi_1").dot()], values[&coord("phi_2").dot()]);
    let (l_1, l_s1, m_1, j_1, k_1) = (
        value("l_1"),
        value("l_S1"),
        value("m_G1"),
        value("J_G1xx"),
        value("k_G1"),
    );
    let (l_s2, m_2, j_2, k_2, g) = (
        value("l_S2"),
        value("m_G2"),
        value("J_G2xx"),
        value("k_G2"),
        value("g"),
    );
    let a = j_1 + m_1 * l_s1 * l_s1 + m_2 * l_1 * l_1;
    let b = m_2 * l_1 * l_s2;
    let d = j_2 + m_2 * l_s2 * l_s2;
    let e = g * (m_1 * l_s1 + m_2 * l_1);
    let h = g * m_2 * l_s2;
    let (c, s) = ((phi_2 - phi_1).cos(), (phi_2 - phi_1).sin());
    let (friction_1, friction_2) = match joint_friction {
        JointFriction::None => (0.0, 0.0),
        JointFriction::AbsoluteRates => (k_1 * rate_1, k_2 * rate_2),
        JointFriction::RelativeRates => (
            k_1 * rate_1 - k_2 * (rate_2 - rate_1),
            k_2 * (rate_2 - rate_1),
        ),
    };
    // A prescribed cart acceleration a_y adds (e/g)·cos φ₁·a_y and (h/g)·cos φ₂·a_y.
    let a_y = values.get(&sym("a_y")).copied().unwrap_or(0.0);
    let f_1 = b * s * rate_2 * rate_2 + e * phi_1.sin() - friction_1 + e / g * phi_1.cos() * a_y;
    let f_2 = -b * s * rate_1 * rate_1 + h * phi_2.sin() - friction_2 + h / g * phi_2.cos() * a_y;
    let determinant = a * d - b * b * c * c;
    [
        (d * f_1 - b * c * f_2) / determinant,
        (a * f_2 - b * c * f_1) / determinant,
    ]
}

#[test]
fn energies_equal_the_sheets_given_expressions() {
    let pendulum = sheet_pendulum(JointFriction::AbsoluteRates);
    let [phi_1, phi_2] = [coord("phi_1"), coord("phi_2")];
    let [l_1, l_s1, l_s2, m_1, m_2, j_1, j_2, g] = [
        "l_1", "l_S1", "l_S2", "m_G1", "m_G2", "J_G1xx", "J_G2xx", "g",
    ]
    .map(sym);
    let (rate_1, rate_2) = (phi_1.dot(), phi_2.dot());
    let sheet_kinetic = rat(1, 2)
        * ((rate_2.pow(2) * l_s2.pow(2)
            + 2 * l_1 * rate_1 * rate_2 * cos(phi_2 - phi_1) * l_s2
            + l_1.pow(2) * rate_1.pow(2))
            * m_2
            + rate_1.pow(2) * l_s1.pow(2) * m_1
            + j_1 * rate_1.pow(2)
            + j_2 * rate_2.pow(2));
    let sheet_potential =
        g * (cos(phi_2) * l_s2 + l_1 * cos(phi_1)) * m_2 + g * cos(phi_1) * l_s1 * m_1;
    let cases = [
        ("W_kin", pendulum.model.kinetic_energy(), sheet_kinetic),
        ("W_pot", pendulum.model.potential_energy(), sheet_potential),
    ];
    let mut source = SampleSource(0x00DB_1E9E_4D01);
    for (name, ours, sheet) in cases {
        assert_eq!(
            trig_normal_form(ours - sheet).unwrap(),
            Expr::zero(),
            "{name}: normal form"
        );
        assert!(zero_check(ours - sheet).unwrap().is_proved_zero(), "{name}");
        // W_kin read in the relative angle φ₂ − φ₁ is the sheet's expression term by term
        // (W_pot the sheet writes in the absolute angles, which our normal form keeps).
        let readable = match name {
            "W_kin" => relative_angle_form(ours, &[(phi_2, phi_1)]).unwrap(),
            _ => ours,
        };
        assert_eq!(
            readable,
            sheet.expand().unwrap(),
            "{name}: the sheet's form"
        );
        for _ in 0..20 {
            let parameters: [f64; 11] = std::array::from_fn(|_| source.between(0.05, 2.0));
            let values = sample_point(
                &parameters,
                [source.between(-3.2, 3.2), source.between(-3.2, 3.2)],
                [source.between(-3.0, 3.0), source.between(-3.0, 3.0)],
            );
            let (ours, sheet) = (
                ours.eval_f64(&values).unwrap(),
                sheet.eval_f64(&values).unwrap(),
            );
            assert!(
                (ours - sheet).abs() <= 1e-12 * sheet.abs().max(1.0),
                "{name}: {ours} vs {sheet}"
            );
        }
    }
}

#[test]
fn mass_matrix_is_the_hand_derived_symmetric_one() {
    let pendulum = sheet_pendulum(JointFriction::RelativeRates);
    let mass = pendulum.model.mass_matrix().unwrap();
    let [phi_1, phi_2] = [coord("phi_1"), coord("phi_2")];
    let [l_1, l_s1, l_s2, m_1, m_2, j_1, j_2] =
        ["l_1", "l_S1", "l_S2", "m_G1", "m_G2", "J_G1xx", "J_G2xx"].map(sym);
    let a = j_1 + m_1 * l_s1.pow(2) + m_2 * l_1.pow(2);
    let b_c = m_2 * l_1 * l_s2 * cos(phi_2 - phi_1);
    let d = j_2 + m_2 * l_s2.pow(2);
    let hand = [[a, b_c], [b_c, d]];
    for (row, hand_row) in hand.iter().enumerate() {
        for (col, &entry) in hand_row.iter().enumerate() {
            assert_eq!(
                trig_normal_form(mass[(row, col)] - entry).unwrap(),
                Expr::zero(),
                "M[{row},{col}]"
            );
            assert_eq!(mass[(row, col)], mass[(col, row)], "symmetry");
        }
    }
}

#[test]
fn accelerations_match_the_hand_formula_including_a_right_angle_between_the_arms() {
    let mut source = SampleSource(0x5EED_0108);
    let cases = [
        (CartDrive::Fixed, JointFriction::None),
        (CartDrive::Fixed, JointFriction::AbsoluteRates),
        (CartDrive::Fixed, JointFriction::RelativeRates),
        (CartDrive::Acceleration, JointFriction::RelativeRates),
    ];
    for (cart_drive, joint_friction) in cases {
        let pendulum = pendulum_with(cart_drive, joint_friction);
        let accelerations = pendulum.model.accelerations().unwrap();
        let expressions = accelerations.expressions().unwrap();
        let mut points = Vec::new();
        for sample in 0..24 {
            let parameters: [f64; 11] = if sample % 3 == 0 {
                TABLE_1_2
            } else {
                std::array::from_fn(|_| source.between(0.05, 2.0))
            };
            let phi_1 = source.between(-3.2, 3.2);
            // Every fourth point puts the arms at a right angle, φ₂ − φ₁ = ±π/2 (cos = 0),
            // where an elimination that pivots on b·cos(φ₂ − φ₁) would divide by zero.
            let phi_2 = match sample % 4 {
                0 => phi_1 + FRAC_PI_2,
                2 => phi_1 - FRAC_PI_2,
                _ => source.between(-3.2, 3.2),
            };
            let rates = [source.between(-3.0, 3.0), source.between(-3.0, 3.0)];
            let mut point = sample_point(&parameters, [phi_1, phi_2], rates);
            if cart_drive == CartDrive::Acceleration {
                point.insert(sym("a_y"), source.between(-5.0, 5.0));
            }
            points.push(point);
        }
        for values in &points {
            let hand = hand_accelerations(values, joint_friction);
            for (ours, reference) in expressions.iter().zip(hand) {
                let ours = ours.eval_f64(values).unwrap();
                assert!(
                    (ours - reference).abs() <= 1e-9 * reference.abs().max(1.0),
                    "{cart_drive:?}, {joint_friction:?}: {ours} vs hand {reference}"
                );
            }
        }
    }
}

#[test]
fn the_compiled_mass_matrix_simulation_follows_the_hand_formula() {
    // The carriage-driven pendulum with Table 1.2: M(q) and f compiled, M·q̈ = f solved by LU
    // (symlab_numeric::MassMatrixModel), against the hand formula, state by state and over a
    // simulated interval.
    let joint_friction = JointFriction::RelativeRates;
    let pendulum = pendulum_with(CartDrive::Acceleration, joint_friction);
    let numbers: Vec<(Expr, Expr)> = PARAMETER_NAMES
        .iter()
        .zip(TABLE_1_2)
        .map(|(name, value)| (sym(name), Expr::float(value).unwrap()))
        .collect();
    let state_space = pendulum
        .model
        .state_space()
        .unwrap()
        .subs_many(&numbers)
        .unwrap();
    let simulator = MassMatrixModel::compile(
        state_space.mass_matrix(),
        state_space.remaining_terms(),
        state_space.state(),
        state_space.inputs(),
    )
    .unwrap();
    let hand_rhs = |state: &[f64], a_y: f64| -> [f64; 4] {
        let mut point = sample_point(&TABLE_1_2, [state[0], state[1]], [state[2], state[3]]);
        point.insert(sym("a_y"), a_y);
        let [acceleration_1, acceleration_2] = hand_accelerations(&point, joint_friction);
        [state[2], state[3], acceleration_1, acceleration_2]
    };
    let mut source = SampleSource(0x514D_0108);
    for sample in 0..40 {
        let phi_1 = source.between(-3.2, 3.2);
        let phi_2 = match sample % 4 {
            0 => phi_1 + FRAC_PI_2,
            2 => phi_1 - FRAC_PI_2,
            _ => source.between(-3.2, 3.2),
        };
        let state = [
            phi_1,
            phi_2,
            source.between(-3.0, 3.0),
            source.between(-3.0, 3.0),
        ];
        let a_y = source.between(-5.0, 5.0);
        let ours = simulator.rhs(&state, &[a_y]).unwrap();
        for (ours, hand) in ours.iter().zip(hand_rhs(&state, a_y)) {
            assert!(
                (ours - hand).abs() <= 1e-9 * hand.abs().max(1.0),
                "{ours} vs hand {hand}"
            );
        }
    }
    let input = |time: f64| 2.0 * (3.0 * time).sin();
    let initial = [0.3, -0.2, 0.0, 0.5];
    let ours = simulator
        .simulate(
            (0.0, 3.0),
            &initial,
            |time, u| u[0] = input(time),
            OdeOptions::default(),
        )
        .unwrap();
    let by_hand = ode45(
        |time, state, derivative| derivative.copy_from_slice(&hand_rhs(state, input(time))),
        (0.0, 3.0),
        &initial,
    )
    .unwrap();
    let largest_difference = ours
        .states
        .iter()
        .zip(&by_hand.states)
        .flat_map(|(left, right)| left.iter().zip(right).map(|(a, b)| (a - b).abs()))
        .fold(0.0_f64, f64::max);
    assert!(largest_difference < 1e-6, "{largest_difference}");
}

/// True if `value` divides anywhere: a power with a negative exponent.
fn divides(value: Expr) -> bool {
    let negative = |exponent: Expr| exponent.as_rational().is_some_and(|r| r.is_negative());
    match value.view() {
        View::Pow { base, exponent } => negative(exponent) || divides(base),
        View::Mul { factors, .. } => factors
            .iter()
            .any(|factor| negative(factor.coefficient) || divides(factor.rest)),
        _ => value.children().into_iter().any(divides),
    }
}

#[test]
fn the_only_denominator_of_the_standard_form_is_det_m() {
    let pendulum = sheet_pendulum(JointFriction::RelativeRates);
    let accelerations = pendulum.model.accelerations().unwrap();
    let mass = pendulum.model.mass_matrix().unwrap();
    let determinant = trig_normal_form(mass.det().unwrap()).unwrap();
    assert_eq!(accelerations.determinant, determinant);
    assert!(!divides(accelerations.determinant));
    // Δ = a·d − b²·cos²(φ₂ − φ₁), by hand.
    let [phi_1, phi_2] = [coord("phi_1"), coord("phi_2")];
    let [l_1, l_s1, l_s2, m_1, m_2, j_1, j_2] =
        ["l_1", "l_S1", "l_S2", "m_G1", "m_G2", "J_G1xx", "J_G2xx"].map(sym);
    let hand_determinant = (j_1 + m_1 * l_s1.pow(2) + m_2 * l_1.pow(2)) * (j_2 + m_2 * l_s2.pow(2))
        - (m_2 * l_1 * l_s2 * cos(phi_2 - phi_1)).pow(2);
    assert_eq!(
        trig_normal_form(determinant - hand_determinant).unwrap(),
        Expr::zero()
    );
    let readable = relative_angle_form(determinant, &[(phi_2, phi_1)]).unwrap();
    assert_eq!(
        readable,
        hand_determinant.expand().unwrap(),
        "det M with cos(φ₂ − φ₁)"
    );
    for (&numerator, expression) in accelerations
        .numerators
        .entries()
        .iter()
        .zip(accelerations.expressions().unwrap())
    {
        assert!(!divides(numerator), "numerator {}", numerator.to_input());
        assert_eq!(expression.numer_denom(), (numerator, determinant));
    }
    // Written in the relative angle for reading, the values stay the same.
    let readable = accelerations.in_relative_angles(&[(phi_2, phi_1)]).unwrap();
    assert_eq!(readable.determinant, hand_determinant.expand().unwrap());
    for (&numerator, &readable_numerator) in accelerations
        .numerators
        .entries()
        .iter()
        .zip(readable.numerators.entries())
    {
        assert_eq!(trig_normal_form(readable_numerator).unwrap(), numerator);
    }
    let equations = accelerations.equations().unwrap();
    assert_eq!(equations[0].lhs, phi_1.ddot());
}

#[test]
fn the_engines_linsolve_gives_the_same_standard_form() {
    let pendulum = sheet_pendulum(JointFriction::RelativeRates);
    let ours = pendulum
        .model
        .accelerations()
        .unwrap()
        .expressions()
        .unwrap();
    let mass = pendulum.model.mass_matrix().unwrap();
    let forces = pendulum.model.remaining_terms().unwrap();
    let LinSolution::Unique(engine) = linsolve(&mass, &forces).unwrap().solution else {
        panic!("M(q) of the double pendulum is regular");
    };
    let mut source = SampleSource(0x0114_501E);
    for _ in 0..10 {
        let parameters: [f64; 11] = std::array::from_fn(|_| source.between(0.05, 2.0));
        let angles = [source.between(-3.2, 3.2), source.between(-3.2, 3.2)];
        let rates = [source.between(-3.0, 3.0), source.between(-3.0, 3.0)];
        let values = sample_point(&parameters, angles, rates);
        for (&ours, &engine) in ours.iter().zip(engine.entries()) {
            let (ours, engine) = (
                ours.eval_f64(&values).unwrap(),
                engine.eval_f64(&values).unwrap(),
            );
            assert!(
                (ours - engine).abs() <= 1e-9 * engine.abs().max(1.0),
                "{ours} vs linsolve {engine}"
            );
        }
    }
}
