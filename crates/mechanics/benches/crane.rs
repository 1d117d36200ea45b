//! Benchmark: the tower crane of the lab sheet (Section 1.5,
//! Figure 1.1) — model, equations of motion and linearisation, total time.
//!
//! The model is the five-coordinate crane of `tests/tower_crane.rs` (carriage position l_W,
//! rope length l_S, slewing angle φ_zi, rope angles φ_xt and φ_yt; a tower-jib unit with a full
//! inertia tensor, the carriage, the load, three inputs F_W, F_M, M_T and friction in three
//! places), linearised about a symbolic rest position with the rope force as the unknown
//! holding input. The test checks that model against finite differences; this bench times it.
//!
//! `cargo bench -p symlab-mechanics --bench crane` gives divan's median (warm: the arena holds
//! the nodes after the first sample); `SYMLAB_CRANE_ONE_SHOT=1` set runs it once, cold, and
//! prints the seconds of each phase as one JSON line.

use std::hint::black_box;
use std::time::Instant;

use symlab_cas::{Expr, Matrix, coord, sym};
use symlab_mechanics::{
    Axis, Frame, HoldingInput, LagrangeModel, LinearModel, OperatingPoint, RigidBody,
    RotationConvention::SheetConvention, compose, generalized_forces_of_force,
    generalized_forces_of_torque, inertia_tensor, linearise, rayleigh_term, time_derivative,
    trig_normal_form,
};

fn main() {
    if std::env::var_os("SYMLAB_CRANE_ONE_SHOT").is_some() {
        let start = Instant::now();
        let model = crane_model();
        let model_seconds = start.elapsed().as_secs_f64();
        model
            .equations_of_motion()
            .expect("the crane's equations derive");
        let equations_seconds = start.elapsed().as_secs_f64() - model_seconds;
        let linear = linearise_crane(&model);
        let total_seconds = start.elapsed().as_secs_f64();
        assert_eq!(
            linear.input_at_rest[1],
            sym("m_M") * sym("g"),
            "F_Mr = m_M·g"
        );
        println!(
            "{{\"model\": {model_seconds:e}, \"equations\": {equations_seconds:e}, \"linearisation\": {:e}, \"total\": {total_seconds:e}}}",
            total_seconds - model_seconds - equations_seconds
        );
    } else {
        divan::main();
    }
}

#[divan::bench(sample_count = 10, sample_size = 1)]
fn model_equations_linearisation() {
    let model = crane_model();
    model
        .equations_of_motion()
        .expect("the crane's equations derive");
    black_box(linearise_crane(&model));
}

fn column(entries: [Expr; 3]) -> Matrix {
    Matrix::column(entries)
}

/// The crane's Lagrange model, built from frames and bodies as in `tests/tower_crane.rs`.
fn crane_model() -> LagrangeModel {
    let zero = Expr::zero();
    let [l_w, l_s, phi_z, phi_x, phi_y] = ["l_W", "l_S", "phi_zi", "phi_xt", "phi_yt"].map(coord);
    let q = [l_w, l_s, phi_z, phi_x, phi_y];
    let [h, a_ta, m_ta, m_w, m_m, g] = ["h", "a_TA", "m_TA", "m_W", "m_M", "g"].map(sym);
    let [j_xx, j_yy, j_zz, j_xy] = ["J_TAxx", "J_TAyy", "J_TAzz", "J_TAxy"].map(sym);
    let [k_t, k_w, k_s] = ["k_T", "k_W", "k_S"].map(sym);
    let [force_w, force_m, torque_t] = ["F_W", "F_M", "M_T"].map(sym);

    let rotation_it = compose(&[(Axis::Z, phi_z)], SheetConvention).expect("a rotation");
    let rotation_ts =
        compose(&[(Axis::X, phi_x), (Axis::Y, phi_y)], SheetConvention).expect("a rotation");
    let tower = Frame::inertial()
        .child(&column([zero, zero, h]), &rotation_it)
        .expect("a frame");
    let rope = tower
        .child(&column([zero, l_w, zero]), &rotation_ts)
        .expect("a frame");
    let jib_inertia = inertia_tensor([j_xx, j_yy, j_zz], [j_xy, zero, zero]);
    let jib = RigidBody::new(m_ta, tower.clone(), column([zero, a_ta, zero]), jib_inertia)
        .expect("a body");
    let carriage =
        RigidBody::point_mass(m_w, tower.clone(), column([zero, l_w, zero])).expect("a body");
    let load =
        RigidBody::point_mass(m_m, rope.clone(), column([zero, zero, -l_s])).expect("a body");
    let bodies = [&jib, &carriage, &load];
    let kinetic = bodies
        .iter()
        .map(|body| body.kinetic_energy(&q).expect("T"))
        .fold(zero, |a, b| a + b);
    let potential = bodies
        .iter()
        .map(|body| body.potential_energy(g).expect("V"))
        .fold(zero, |a, b| a + b);

    let omega_ti = symlab_mechanics::angular_velocity(&rotation_it).expect("ω");
    let omega_st = symlab_mechanics::angular_velocity(&rotation_ts).expect("ω");
    let v_w = carriage.velocity(&q).expect("v");
    let v_m = load.velocity(&q).expect("v");
    let along_rope = rope.orientation() * &column([zero, zero, force_m]);
    let on_carriage = &rotation_it * &column([zero, force_w, zero]);
    let parts = [
        generalized_forces_of_force(&v_w, &on_carriage, &q).expect("Q"),
        generalized_forces_of_force(&v_m, &along_rope, &q).expect("Q"),
        generalized_forces_of_force(&v_w, &(-&along_rope), &q).expect("Q"),
        generalized_forces_of_torque(&omega_ti, &column([zero, zero, torque_t]), &q).expect("Q"),
    ];
    let forces = parts
        .iter()
        .skip(1)
        .fold(parts[0].clone(), |total, part| &total + part)
        .map(trig_normal_form)
        .expect("Q in normal form");
    let carriage_on_jib = time_derivative(&column([zero, l_w, zero])).expect("v");
    let dissipation = rayleigh_term(k_t, &omega_ti).expect("R")
        + rayleigh_term(k_w, &carriage_on_jib).expect("R")
        + rayleigh_term(k_s, &omega_st).expect("R");
    LagrangeModel::new(&q, kinetic, potential)
        .expect("a model")
        .with_dissipation(dissipation)
        .with_forces(forces.entries())
        .expect("five forces")
        .with_inputs(&[force_w, force_m, torque_t])
        .expect("symbols")
        .with_outputs(&[l_w, l_s, phi_z])
}

/// The linear model about the rest position (l_Wr, l_Sr, φ_zir, 0, 0) with F_W = M_T = 0 and
/// the rope force solved.
fn linearise_crane(model: &LagrangeModel) -> LinearModel {
    let state_space = model.state_space().expect("the state space");
    let [l_wr, l_sr, phi_r] = ["l_Wr", "l_Sr", "phi_zir"].map(sym);
    let zero = Expr::zero();
    let point = OperatingPoint::new(
        &[l_wr, l_sr, phi_r, zero, zero],
        &[
            HoldingInput::Given(zero),
            HoldingInput::Unknown,
            HoldingInput::Given(zero),
        ],
    );
    linearise(&state_space, &point).expect("an equilibrium")
}
