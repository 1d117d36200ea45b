//! Rigid-body mechanics on the engine: rotations, frames, kinematics, energies, Lagrange equations and linearisation.
//!
//! The crate follows Section 1.5 of the lab sheet (equation numbers in the documentation are
//! the sheet's): elementary rotations (1.10)–(1.12), positions of points through chains of
//! frames (1.7)–(1.9), (1.17), velocities (1.18), angular velocities from Ṙ·Rᵀ (1.19)–(1.20),
//! inertia tensors (1.21)–(1.22), energies (1.23)–(1.24), Rayleigh dissipation (1.15), (1.25),
//! generalized forces (1.26)–(1.27), the Euler–Lagrange equations
//! `d/dt ∂L/∂q̇ᵢ − ∂L/∂qᵢ + ∂R/∂q̇ᵢ = Qᵢ`, the state space (1.28) and its linearisation.
//!
//! The sheet's double pendulum (Exercise 1.8) from first principles — frames, bodies,
//! energies, friction, Lagrange — in a few lines (`pendulum_on_cart` generates it too):
//!
//! ```
//! use symlab_cas::{coord, sym, Expr, Matrix};
//! use symlab_mechanics::*;
//!
//! let [phi_1, phi_2] = [coord("phi_1"), coord("phi_2")];
//! let [l_1, l_s1, l_s2, m_1, m_2, j_1, j_2, k_1, k_2, g] =
//!     ["l_1", "l_S1", "l_S2", "m_G1", "m_G2", "J_G1xx", "J_G2xx", "k_G1", "k_G2", "g"].map(sym);
//! // Each arm turns about x; its z axis runs along the arm (1.9), (1.11), (1.17).
//! let turn = |angle| elementary_rotation(Axis::X, angle, RotationConvention::SheetConvention);
//! let along_z = |distance| Matrix::column([Expr::zero(), Expr::zero(), distance]);
//! let arm_1 = Frame::inertial().child(&Matrix::zeros(3, 1), &turn(phi_1))?;
//! let arm_2 = arm_1.child(&along_z(l_1), &turn(phi_2 - phi_1))?;
//! assert!(is_rotation(arm_2.orientation())?.is_proved());
//! // Thin arms: inertia J about the x (and y) axis through the centre of gravity (1.21).
//! let thin = |j| inertia_tensor([j, j, Expr::zero()], [Expr::zero(); 3]);
//! let bodies = [
//!     RigidBody::new(m_1, arm_1, along_z(l_s1), thin(j_1))?,
//!     RigidBody::new(m_2, arm_2, along_z(l_s2), thin(j_2))?,
//! ];
//! let q = [phi_1, phi_2];
//! let (mut kinetic, mut potential) = (Expr::zero(), Expr::zero());
//! for body in &bodies {
//!     kinetic = kinetic + body.kinetic_energy(&q)?; // (1.23)
//!     potential = potential + body.potential_energy(g)?; // (1.24)
//! }
//! let friction = rayleigh_of_coordinates(&[(k_1, phi_1), (k_2, phi_2)])?; // (1.15), (1.29)
//! let model = LagrangeModel::new(&q, kinetic, potential)?.with_dissipation(friction);
//! let mass = model.mass_matrix()?;
//! assert_eq!(mass, mass.transpose());
//! let standard_form = model.accelerations()?; // q̈ = adj(M)·f / det M
//! assert_eq!(standard_form.determinant, trig_normal_form(mass.det()?)?);
//! # Ok::<(), MechanicsError>(())
//! ```
//!
//! Layout: `normal_form` (the engine's trig normal form as this crate uses it: zero tests, linear
//! parts, relative angles; derivation and energies run on the engine's `TrigPolynomial`), `rotation`,
//! `frames` (frames, points, velocities), `energy`, `lagrange`, `elimination` (the accelerations factored, for large models),
//! `linearise`, `pendulum` (the
//! n-link pendulum on a cart), `drawing` and `drawing_svg` (a model drawn from its own frames as
//! SVG), `animation` (the drawing along a simulated motion), `error`.

mod animation;
mod drawing;
mod drawing_svg;
mod elimination;
mod energy;
mod error;
mod frames;
mod lagrange;
mod linearise;
mod normal_form;
mod pendulum;
mod rotation;

pub use crate::animation::{
    AnimationOptions, MAX_ANIMATION_BYTES, MAX_ANIMATION_FRAMES, ModelAnimation, Motion, StillFrame,
};
pub use crate::drawing::{DrawingError, Label, LabelKind, ModelDrawing, Projection, Side};
pub use crate::elimination::FactoredAccelerations;
pub use crate::energy::{
    RigidBody, generalized_forces_of_force, generalized_forces_of_torque,
    inertia_in_inertial_frame, inertia_tensor, potential_energy, rayleigh_of_coordinates,
    rayleigh_term, rotational_kinetic_energy, translational_kinetic_energy,
};
pub use crate::error::MechanicsError;
pub use crate::frames::{
    Frame, SkewCheck, angular_velocity, angular_velocity_matrix, compose_angular_velocity,
    skew_symmetry, time_derivative, translational_velocity,
};
pub use crate::lagrange::{Accelerations, EquationsOfMotion, LagrangeModel, StateSpaceModel};
pub use crate::linearise::{HoldingInput, LinearModel, OperatingPoint, holding_inputs, linearise};
pub use crate::normal_form::{
    MAX_ANGLE_MULTIPLE, NormalFormMethod, ZeroCheck, relative_angle_form, trig_normal_form,
    zero_check,
};
pub use crate::pendulum::{
    CartDrive, JointFriction, LinkModel, LinkParameters, PendulumConfig, PendulumOnCart,
    pendulum_on_cart,
};
pub use crate::rotation::{
    Axis, RotationCheck, RotationConvention, compose, elementary_rotation, inverse_rotation,
    is_rotation,
};
