//! A three-dimensional system of the tower crane's kind (Section 1.5, Figure 1.1), built from
//! the crate's pieces: frames i, t, s with the sheet's rotations, a rotating tower-jib unit with
//! a full inertia tensor, a carriage on the jib, a load on a rope of variable length swinging
//! about x_t and y_t, forces, a torque and viscous friction. Checked: the rotations are
//! rotations, the angular-velocity composition (1.20), the symmetry of M, the holding rope
//! force (m_M·g by hand: the rope carries the load), and A, B against central finite
//! differences of the nonlinear right-hand side.

use std::collections::HashMap;

use symlab_cas::{Expr, Matrix, coord, sym};
use symlab_mechanics::{
    Axis, Frame, HoldingInput, LagrangeModel, OperatingPoint, RigidBody,
    RotationConvention::SheetConvention, angular_velocity, compose, compose_angular_velocity,
    generalized_forces_of_force, generalized_forces_of_torque, inertia_tensor, is_rotation,
    linearise, rayleigh_term, time_derivative, trig_normal_form,
};

fn column(entries: [Expr; 3]) -> Matrix {
    Matrix::column(entries)
}

fn sum_columns(parts: &[Matrix]) -> Matrix {
    parts
        .iter()
        .skip(1)
        .fold(parts[0].clone(), |total, part| &total + part)
}

#[test]
fn crane_model_is_consistent_and_linearises_like_its_finite_differences() {
    let zero = Expr::zero();
    let [l_w, l_s, phi_z, phi_x, phi_y] = ["l_W", "l_S", "phi_zi", "phi_xt", "phi_yt"].map(coord);
    let q = [l_w, l_s, phi_z, phi_x, phi_y];
    let [h, a_ta, m_ta, m_w, m_m, g] = ["h", "a_TA", "m_TA", "m_W", "m_M", "g"].map(sym);
    let [j_xx, j_yy, j_zz, j_xy] = ["J_TAxx", "J_TAyy", "J_TAzz", "J_TAxy"].map(sym);
    let [k_t, k_w, k_s] = ["k_T", "k_W", "k_S"].map(sym);
    let [force_w, force_m, torque_t] = ["F_W", "F_M", "M_T"].map(sym);

    // Frames (1.17): tower t at height h turned by φ_zi; rope s at the carriage, swung by
    // φ_xt then φ_yt.
    let rotation_it = compose(&[(Axis::Z, phi_z)], SheetConvention).unwrap();
    let rotation_ts = compose(&[(Axis::X, phi_x), (Axis::Y, phi_y)], SheetConvention).unwrap();
    let tower = Frame::inertial()
        .child(&column([zero, zero, h]), &rotation_it)
        .unwrap();
    let rope = tower
        .child(&column([zero, l_w, zero]), &rotation_ts)
        .unwrap();
    for rotation in [&rotation_it, &rotation_ts, rope.orientation()] {
        assert!(is_rotation(rotation).unwrap().is_proved());
    }
    // (1.19)–(1.20): ω_si = ω_ti + R_i^t·ω_st equals ω read off R_i^s directly.
    let omega_ti = angular_velocity(&rotation_it).unwrap();
    let omega_st = angular_velocity(&rotation_ts).unwrap();
    let omega_si = compose_angular_velocity(&omega_ti, &rotation_it, &omega_st).unwrap();
    assert_eq!(omega_si, rope.angular_velocity().unwrap());

    let jib_inertia = inertia_tensor([j_xx, j_yy, j_zz], [j_xy, zero, zero]);
    let jib = RigidBody::new(m_ta, tower.clone(), column([zero, a_ta, zero]), jib_inertia).unwrap();
    let carriage = RigidBody::point_mass(m_w, tower.clone(), column([zero, l_w, zero])).unwrap();
    let load = RigidBody::point_mass(m_m, rope.clone(), column([zero, zero, -l_s])).unwrap();
    let bodies = [&jib, &carriage, &load];
    let kinetic = bodies
        .iter()
        .map(|body| body.kinetic_energy(&q).unwrap())
        .fold(zero, |a, b| a + b);
    let potential = bodies
        .iter()
        .map(|body| body.potential_energy(g).unwrap())
        .fold(zero, |a, b| a + b);

    // Forces (1.26)–(1.27): F_W along the jib on the carriage; the rope force F_M pulls the
    // load towards the carriage and the carriage towards the load; M_T turns the tower.
    let v_w = carriage.velocity(&q).unwrap();
    let v_m = load.velocity(&q).unwrap();
    let along_rope = rope.orientation() * &column([zero, zero, force_m]);
    let on_carriage = &rotation_it * &column([zero, force_w, zero]);
    let forces = sum_columns(&[
        generalized_forces_of_force(&v_w, &on_carriage, &q).unwrap(),
        generalized_forces_of_force(&v_m, &along_rope, &q).unwrap(),
        generalized_forces_of_force(&v_w, &(-&along_rope), &q).unwrap(),
        generalized_forces_of_torque(&omega_ti, &column([zero, zero, torque_t]), &q).unwrap(),
    ])
    .map(trig_normal_form)
    .unwrap();
    // Friction (1.25) in the tower bearing, the carriage rail and the rope suspension.
    let carriage_on_jib = time_derivative(&column([zero, l_w, zero])).unwrap();
    let dissipation = rayleigh_term(k_t, &omega_ti).unwrap()
        + rayleigh_term(k_w, &carriage_on_jib).unwrap()
        + rayleigh_term(k_s, &omega_st).unwrap();

    let model = LagrangeModel::new(&q, kinetic, potential)
        .unwrap()
        .with_dissipation(dissipation)
        .with_forces(forces.entries())
        .unwrap()
        .with_inputs(&[force_w, force_m, torque_t])
        .unwrap()
        .with_outputs(&[l_w, l_s, phi_z]);
    let mass = model.mass_matrix().unwrap();
    assert_eq!(mass, mass.transpose(), "M(q) is symmetric");

    let state_space = model.state_space().unwrap();
    let [l_wr, l_sr, phi_r] = ["l_Wr", "l_Sr", "phi_zir"].map(sym);
    let point = OperatingPoint::new(
        &[l_wr, l_sr, phi_r, zero, zero],
        &[
            HoldingInput::Given(zero),
            HoldingInput::Unknown,
            HoldingInput::Given(zero),
        ],
    );
    let linear = linearise(&state_space, &point).unwrap();
    assert_eq!(
        linear.input_at_rest,
        vec![zero, m_m * g, zero],
        "F_Mr = m_M·g"
    );
    assert_eq!(linear.output_at_rest, vec![l_wr, l_sr, phi_r]);

    // Numbers for all parameters and the rest position, then A, B against differences.
    let parameters = [
        (h, 20.0),
        (a_ta, 3.0),
        (m_ta, 900.0),
        (m_w, 40.0),
        (m_m, 150.0),
        (g, 9.81),
        (j_xx, 5.0e4),
        (j_yy, 2.0e3),
        (j_zz, 5.5e4),
        (j_xy, 1.0e2),
        (k_t, 300.0),
        (k_w, 60.0),
        (k_s, 8.0),
        (l_wr, 12.0),
        (l_sr, 6.0),
        (phi_r, 0.7),
    ];
    let replacements: Vec<(Expr, Expr)> = parameters
        .iter()
        .map(|&(symbol, value)| (symbol, Expr::float(value).unwrap()))
        .collect();
    let numeric = linear.subs_many(&replacements).unwrap();
    let no_values = HashMap::new();
    let mut base: HashMap<Expr, f64> = parameters.iter().copied().collect();
    for (&variable, &rest) in state_space.state().iter().zip(&numeric.state_at_rest) {
        base.insert(variable, rest.eval_f64(&no_values).unwrap());
    }
    for (&input, &rest) in state_space.inputs().iter().zip(&numeric.input_at_rest) {
        base.insert(input, rest.eval_f64(&no_values).unwrap());
    }
    let rest_rhs = state_space.eval_rhs(&base).unwrap();
    assert!(
        rest_rhs.iter().all(|value| value.abs() < 1e-9),
        "F(x_R, u_R) = 0: {rest_rhs:?}"
    );
    let mut variables = state_space.state().to_vec();
    variables.extend_from_slice(state_space.inputs());
    let n_states = state_space.n_states();
    for (column_index, &variable) in variables.iter().enumerate() {
        let step = 1e-6 * base[&variable].abs().max(1.0);
        let shifted = |delta: f64| {
            let mut values = base.clone();
            values.insert(variable, base[&variable] + delta);
            state_space.eval_rhs(&values).unwrap()
        };
        let (plus, minus) = (shifted(step), shifted(-step));
        for row in 0..n_states {
            let difference = (plus[row] - minus[row]) / (2.0 * step);
            let entry = if column_index < n_states {
                numeric.a[(row, column_index)]
            } else {
                numeric.b[(row, column_index - n_states)]
            };
            let symbolic = entry.eval_f64(&no_values).unwrap();
            assert!(
                (symbolic - difference).abs() <= 1e-6 * difference.abs().max(1.0),
                "∂F{row}/∂{} = {symbolic} symbolically, {difference} by differences",
                variable.to_input()
            );
        }
    }
}
