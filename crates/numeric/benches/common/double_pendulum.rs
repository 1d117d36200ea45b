//! The sheet's double pendulum (Exercise 1.8, cart fixed, Table 1.2) written by hand, shared
//! by the numeric benches as the reference every compiled right-hand side is measured against.

/// Table 1.2 of the lab sheet.
pub const L_1: f64 = 0.323;
pub const L_S1: f64 = 0.187;
pub const L_S2: f64 = 0.194;
pub const M_G1: f64 = 0.881;
pub const M_G2: f64 = 0.551;
pub const J_G1: f64 = 0.0134;
pub const J_G2: f64 = 0.0208;
pub const K_G1: f64 = 0.0032;
pub const K_G2: f64 = 0.0012;
pub const G: f64 = 9.81;

/// The right-hand side ẋ = F(x), x = [φ₁, φ₂, φ̇₁, φ̇₂] (angles from the upward vertical,
/// joint friction on the relative rate φ̇₂ − φ̇₁), with the mass matrix and forces of the
/// Lagrange equations derived by hand, the accelerations by Cramer's rule, and the common
/// subexpressions a person would share.
pub fn rhs_by_hand(state: &[f64; 4], derivative: &mut [f64; 4]) {
    let [phi_1, phi_2, rate_1, rate_2] = *state;
    let (sine, cosine) = (phi_2 - phi_1).sin_cos();
    let coupling = M_G2 * L_1 * L_S2;
    let m11 = J_G1 + M_G1 * L_S1 * L_S1 + M_G2 * L_1 * L_1;
    let m22 = J_G2 + M_G2 * L_S2 * L_S2;
    let m12 = coupling * cosine;
    let f1 = coupling * rate_2 * rate_2 * sine + G * (M_G2 * L_1 + M_G1 * L_S1) * phi_1.sin()
        - K_G1 * rate_1
        + K_G2 * (rate_2 - rate_1);
    let f2 = -coupling * rate_1 * rate_1 * sine + G * M_G2 * L_S2 * phi_2.sin()
        - K_G2 * (rate_2 - rate_1);
    let determinant = m11 * m22 - m12 * m12;
    derivative[0] = rate_1;
    derivative[1] = rate_2;
    derivative[2] = (f1 * m22 - m12 * f2) / determinant;
    derivative[3] = (m11 * f2 - m12 * f1) / determinant;
}
