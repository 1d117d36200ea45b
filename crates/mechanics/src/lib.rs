//! Rigid-body mechanics on the engine: rotations, frames, kinematics, energies, Lagrange equations and linearisation.
//!
//! The crate follows Section 1.5 of the lab sheet (equation numbers in the documentation are
//! the sheet's): elementary rotations (1.10)–(1.12), positions of points through chains of
//! frames (1.7)–(1.9), (1.17), velocities (1.18), angular velocities from Ṙ·Rᵀ (1.19)–(1.20),
//! inertia tensors (1.21)–(1.22), energies (1.23)–(1.24), Rayleigh dissipation (1.15), (1.25),
//! generalized forces (1.26)–(1.27), the Euler–Lagrange equations
//! `d/dt ∂L/∂q̇ᵢ − ∂L/∂qᵢ + ∂R/∂q̇ᵢ = Qᵢ`, the state space (1.28) and its linearisation.
//!
//! Layout: `normal_form` (the trig normal form that proves the identities), `rotation`,
//! `frames` (frames, points, velocities), `energy`, `lagrange`, `linearise`, `pendulum` (the
//! n-link pendulum on a cart), `error`.

mod energy;
mod error;
mod frames;
mod normal_form;
mod rotation;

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
pub use crate::normal_form::{
    MAX_ANGLE_MULTIPLE, NormalFormMethod, ZeroCheck, trig_normal_form, zero_check,
};
pub use crate::rotation::{
    Axis, RotationCheck, RotationConvention, compose, elementary_rotation, inverse_rotation,
    is_rotation,
};
