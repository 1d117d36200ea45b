//! Energies, dissipation and generalized forces of rigid bodies: inertia tensors turned into
//! the inertial frame, kinetic and potential energy, Rayleigh dissipation terms, and the
//! generalized forces of applied forces and torques.
//!
//! Invariant: every result is a function of the generalized coordinates `q(t)` and velocities
//! `q̇(t)` in the trig normal form of [`trig_normal_form`], all vectors in inertial coordinates
//! unless a function says otherwise. Gravity acts along −z_i, as the sheet assumes in (1.24).

use symlab_cas::{
    Expr, Matrix, Rational, TrigKernelTable, TrigPolynomial, dt, jacobian, matrix, rat,
};

use crate::error::MechanicsError;
use crate::frames::{Frame, require_column, require_shape, translational_velocity};
use crate::normal_form::{shared_trig_normal_form, trig_normal_form};

/// The symmetric inertia tensor (1.21) from its six entries.
pub fn inertia_tensor([j_xx, j_yy, j_zz]: [Expr; 3], [j_xy, j_xz, j_yz]: [Expr; 3]) -> Matrix {
    matrix![[j_xx, j_xy, j_xz], [j_xy, j_yy, j_yz], [j_xz, j_yz, j_zz]]
}

/// The inertia tensor of a body in the inertial frame, `J_i = R·J_k·Rᵀ` (1.22), from the
/// constant tensor `body_inertia` in the body frame k and the rotation `rotation = R_i^k`.
pub fn inertia_in_inertial_frame(
    body_inertia: &Matrix,
    rotation: &Matrix,
) -> Result<Matrix, MechanicsError> {
    require_shape(body_inertia, (3, 3), "a body-frame inertia tensor")?;
    require_shape(rotation, (3, 3), "a rotation matrix")?;
    Ok(rotation
        .try_mul(body_inertia)?
        .try_mul(&rotation.transpose())?
        .map(shared_trig_normal_form())?)
}

/// The rotational kinetic energy `½·ωᵀ·J·ω` (1.23) with the inertia tensor `inertia` and the
/// angular velocity `angular_velocity` in the same frame.
pub fn rotational_kinetic_energy(
    inertia: &Matrix,
    angular_velocity: &Matrix,
) -> Result<Expr, MechanicsError> {
    require_shape(inertia, (3, 3), "an inertia tensor")?;
    require_shape(angular_velocity, (3, 1), "an angular velocity")?;
    let quadratic = angular_velocity
        .transpose()
        .try_mul(&inertia.try_mul(angular_velocity)?)?;
    Ok(trig_normal_form(quadratic[(0, 0)].try_mul(rat(1, 2))?)?)
}

/// The translational kinetic energy `½·m·vᵀ·v` (1.23).
pub fn translational_kinetic_energy(mass: Expr, velocity: &Matrix) -> Result<Expr, MechanicsError> {
    require_column(velocity, "a velocity")?;
    Ok(trig_normal_form(
        dot(velocity, velocity)?.try_mul(mass)?.try_mul(rat(1, 2))?,
    )?)
}

/// The potential energy in gravity along −z_i, `W_pot = m·a_gravᵀ·s` with
/// `a_grav = [0 0 g]ᵀ` (1.24), of a mass `mass` at the inertial position `position`.
pub fn potential_energy(
    mass: Expr,
    position: &Matrix,
    gravity: Expr,
) -> Result<Expr, MechanicsError> {
    require_shape(position, (3, 1), "a position")?;
    Ok(trig_normal_form(
        mass.try_mul(gravity)?.try_mul(position[(2, 0)])?,
    )?)
}

/// A Rayleigh dissipation term `½·k·vᵀ·v` (1.25) of viscous friction with constant `k`
/// acting on the relative (angular or translational) velocity `relative_velocity`, given in
/// the frame where the friction acts. For one joint velocity `q̇` this is `½·k·q̇²` (1.15).
pub fn rayleigh_term(
    friction_constant: Expr,
    relative_velocity: &Matrix,
) -> Result<Expr, MechanicsError> {
    require_column(relative_velocity, "a relative velocity")?;
    Ok(trig_normal_form(
        dot(relative_velocity, relative_velocity)?
            .try_mul(friction_constant)?
            .try_mul(rat(1, 2))?,
    )?)
}

/// The Rayleigh dissipation function (1.15) `R = ½·Σⱼ kⱼ·q̇ⱼ²` of pairs (kⱼ, qⱼ).
pub fn rayleigh_of_coordinates(terms: &[(Expr, Expr)]) -> Result<Expr, MechanicsError> {
    let mut total = Expr::zero();
    for &(friction_constant, coordinate) in terms {
        total = total.try_add(rayleigh_term(
            friction_constant,
            &Matrix::column([dt(coordinate)?]),
        )?)?;
    }
    Ok(total)
}

/// The generalized forces `Q = (∂v/∂q̇)ᵀ·F` (1.26) of a force `force` (3×1, inertial
/// coordinates) acting at a point with velocity `velocity` (3×1, a function of `q` and `q̇`).
/// The sheet writes `∂v/∂q̇·F`; with `∂v/∂q̇` the 3×n Jacobian the product needs its
/// transpose, which gives one entry per coordinate (the virtual-work definition, e.g. Goldstein,
/// *Classical Mechanics*, §1.4).
pub fn generalized_forces_of_force(
    velocity: &Matrix,
    force: &Matrix,
    coordinates: &[Expr],
) -> Result<Matrix, MechanicsError> {
    require_shape(velocity, (3, 1), "a velocity")?;
    require_shape(force, (3, 1), "a force")?;
    project_onto_velocities(velocity, force, coordinates)
}

/// The generalized forces `Q = (∂ω/∂q̇)ᵀ·M` (1.27) of a torque `torque` (3×1, inertial
/// coordinates) acting on a body with angular velocity `angular_velocity` (inertial
/// coordinates).
pub fn generalized_forces_of_torque(
    angular_velocity: &Matrix,
    torque: &Matrix,
    coordinates: &[Expr],
) -> Result<Matrix, MechanicsError> {
    require_shape(angular_velocity, (3, 1), "an angular velocity")?;
    require_shape(torque, (3, 1), "a torque")?;
    project_onto_velocities(angular_velocity, torque, coordinates)
}

/// `(∂w/∂q̇)ᵀ·load`.
fn project_onto_velocities(
    velocity: &Matrix,
    load: &Matrix,
    coordinates: &[Expr],
) -> Result<Matrix, MechanicsError> {
    let velocities = coordinates
        .iter()
        .map(|&q| dt(q))
        .collect::<Result<Vec<_>, _>>()?;
    let jacobian = jacobian(velocity.entries(), &velocities)?;
    Ok(jacobian
        .transpose()
        .try_mul(load)?
        .map(shared_trig_normal_form())?)
}

/// `aᵀ·b` of two columns of the same length.
fn dot(a: &Matrix, b: &Matrix) -> Result<Expr, MechanicsError> {
    Ok(a.transpose().try_mul(b)?[(0, 0)])
}

/// A rigid body: its mass, its body-fixed frame, its centre of gravity in that frame and its
/// inertia tensor about the centre of gravity in that frame (constant, (1.21)).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RigidBody {
    mass: Expr,
    frame: Frame,
    centre_of_gravity: Matrix,
    inertia: Matrix,
}

impl RigidBody {
    /// A body with mass `mass`, body frame `frame`, centre of gravity `centre_of_gravity`
    /// (3×1, body coordinates) and inertia tensor `inertia` about the centre of gravity
    /// (3×3, body axes).
    pub fn new(
        mass: Expr,
        frame: Frame,
        centre_of_gravity: Matrix,
        inertia: Matrix,
    ) -> Result<RigidBody, MechanicsError> {
        require_shape(&centre_of_gravity, (3, 1), "a centre of gravity")?;
        require_shape(&inertia, (3, 3), "a body-frame inertia tensor")?;
        Ok(RigidBody {
            mass,
            frame,
            centre_of_gravity,
            inertia,
        })
    }

    /// A point mass at `position` (3×1, body coordinates of `frame`): no rotational energy.
    pub fn point_mass(
        mass: Expr,
        frame: Frame,
        position: Matrix,
    ) -> Result<RigidBody, MechanicsError> {
        RigidBody::new(mass, frame, position, Matrix::zeros(3, 3))
    }

    /// The mass.
    pub fn mass(&self) -> Expr {
        self.mass
    }

    /// The body frame.
    pub fn frame(&self) -> &Frame {
        &self.frame
    }

    /// The centre of gravity in inertial coordinates, `s_i = d + R·s_k` (1.17).
    pub fn centre_position(&self) -> Result<Matrix, MechanicsError> {
        self.frame.point(&self.centre_of_gravity)
    }

    /// The velocity of the centre of gravity, `∂s_i/∂q·q̇` (1.18).
    pub fn velocity(&self, coordinates: &[Expr]) -> Result<Matrix, MechanicsError> {
        translational_velocity(&self.centre_position()?, coordinates)
    }

    /// The angular velocity in inertial coordinates (1.19).
    pub fn angular_velocity(&self) -> Result<Matrix, MechanicsError> {
        self.frame.angular_velocity()
    }

    /// The inertia tensor in the inertial frame (1.22).
    pub fn inertia_inertial(&self) -> Result<Matrix, MechanicsError> {
        inertia_in_inertial_frame(&self.inertia, self.frame.orientation())
    }

    /// The kinetic energy `½·ωᵀ·J_i·ω + ½·m·vᵀ·v` (1.23), with the rotational part about the
    /// centre of gravity (König's theorem).
    pub fn kinetic_energy(&self, coordinates: &[Expr]) -> Result<Expr, MechanicsError> {
        match self.kinetic_energy_by_polynomials(coordinates)? {
            Some(energy) => Ok(energy),
            None => self.kinetic_energy_by_expressions(coordinates),
        }
    }

    /// [`RigidBody::kinetic_energy`] by matrix products of expressions, each normalised.
    fn kinetic_energy_by_expressions(&self, coordinates: &[Expr]) -> Result<Expr, MechanicsError> {
        let translational = translational_kinetic_energy(self.mass, &self.velocity(coordinates)?)?;
        if self.inertia.is_zero() {
            return Ok(translational);
        }
        let rotational =
            rotational_kinetic_energy(&self.inertia_inertial()?, &self.angular_velocity()?)?;
        Ok(trig_normal_form(translational.try_add(rotational)?)?)
    }

    /// [`RigidBody::kinetic_energy`] with the velocity `∂s/∂q·q̇` and `½·m·vᵀ·v` worked out
    /// on [`TrigPolynomial`]s, which gives the same normal form without building and
    /// normalising the intermediate expressions; `None` if a part does not fit them.
    fn kinetic_energy_by_polynomials(
        &self,
        coordinates: &[Expr],
    ) -> Result<Option<Expr>, MechanicsError> {
        let mut table = TrigKernelTable::new();
        let position = self.centre_position()?;
        let mut rates = Vec::with_capacity(coordinates.len());
        for &q in coordinates {
            let (Some(coordinate), Some(rate)) = (table.atom_id(q), table.atom_id(dt(q)?)) else {
                return Ok(None);
            };
            rates.push((coordinate, table.monomial(rate)));
        }
        let Some(mass) = table.polynomial_of(self.mass) else {
            return Ok(None);
        };
        let mut speed_squared = TrigPolynomial::zero();
        for &component in position.entries() {
            let Some(component) = table.polynomial_of(component) else {
                return Ok(None);
            };
            let mut velocity = TrigPolynomial::zero();
            for (coordinate, rate) in &rates {
                let partial = table.derivative(&component, *coordinate);
                velocity.add_scaled(&table.multiply(&partial, rate), &Rational::one());
            }
            speed_squared.add_scaled(&table.multiply(&velocity, &velocity), &Rational::one());
        }
        let mut energy = TrigPolynomial::zero();
        energy.add_scaled(
            &table.multiply(&mass, &speed_squared),
            &Rational::new(1, 2).expect("2 ≠ 0"),
        );
        if !self.inertia.is_zero() {
            let Some(rotational) = self.rotational_energy_polynomial(&mut table) else {
                return Ok(None);
            };
            energy.add_scaled(&rotational, &Rational::one());
        }
        if table.overflowed() {
            return Ok(None);
        }
        Ok(Some(table.to_expr(&energy)?))
    }

    /// `½·ωᵀ·J_i·ω` (1.19), (1.22), (1.23) on polynomials: `S = Ṙ·Rᵀ`, `ω` read off it once
    /// `S + Sᵀ` is exactly zero, and `J_i = R·J·Rᵀ`. `None` if an entry does not fit the
    /// polynomials or `S + Sᵀ` is not exactly zero (the expression route then decides, and
    /// reports a matrix that is not a rotation).
    fn rotational_energy_polynomial(&self, table: &mut TrigKernelTable) -> Option<TrigPolynomial> {
        let entries =
            |matrix: &Matrix, table: &mut TrigKernelTable| -> Option<Vec<TrigPolynomial>> {
                matrix
                    .entries()
                    .iter()
                    .map(|&entry| table.polynomial_of(entry).map(|p| (*p).clone()))
                    .collect()
            };
        let rotation = entries(self.frame.orientation(), table)?;
        let body_inertia = entries(&self.inertia, table)?;
        let rate: Vec<TrigPolynomial> = rotation.iter().map(|r| table.time_derivative(r)).collect();
        let at = |i: usize, j: usize| 3 * i + j;
        // S[i][j] = Σ_k Ṙ[i][k]·R[j][k].
        let mut skew = vec![TrigPolynomial::zero(); 9];
        for i in 0..3 {
            for j in 0..3 {
                for k in 0..3 {
                    let product = table.multiply(&rate[at(i, k)], &rotation[at(j, k)]);
                    skew[at(i, j)].add_scaled(&product, &Rational::one());
                }
            }
        }
        for i in 0..3 {
            for j in i..3 {
                if !skew[at(i, j)].plus(&skew[at(j, i)]).is_zero() {
                    return None;
                }
            }
        }
        let omega = [&skew[at(2, 1)], &skew[at(0, 2)], &skew[at(1, 0)]];
        // J_i[a][b] = Σ_c,d R[a][c]·J[c][d]·R[b][d], then ½·Σ_a,b ω_a·J_i[a][b]·ω_b.
        let mut turned = vec![TrigPolynomial::zero(); 9];
        for a in 0..3 {
            for b in 0..3 {
                for c in 0..3 {
                    for d in 0..3 {
                        if body_inertia[at(c, d)].is_zero() {
                            continue;
                        }
                        let left = table.multiply(&rotation[at(a, c)], &body_inertia[at(c, d)]);
                        let term = table.multiply(&left, &rotation[at(b, d)]);
                        turned[at(a, b)].add_scaled(&term, &Rational::one());
                    }
                }
            }
        }
        let mut energy = TrigPolynomial::zero();
        let half = Rational::new(1, 2).expect("2 ≠ 0");
        for a in 0..3 {
            for b in 0..3 {
                let left = table.multiply(omega[a], &turned[at(a, b)]);
                energy.add_scaled(&table.multiply(&left, omega[b]), &half);
            }
        }
        Some(energy)
    }

    /// The potential energy in gravity `gravity` along −z_i (1.24).
    pub fn potential_energy(&self, gravity: Expr) -> Result<Expr, MechanicsError> {
        potential_energy(self.mass, &self.centre_position()?, gravity)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::{Axis, RotationConvention, compose};
    use symlab_cas::{coord, cos, sin, sym};

    #[test]
    fn inertia_about_the_rotation_axis_is_unchanged_and_the_others_turn() {
        let phi = coord("phi");
        let [a, b, c] = [sym("J_xx"), sym("J_yy"), sym("J_zz")];
        let body = inertia_tensor([a, b, c], [0.into(), 0.into(), 0.into()]);
        let rotation = compose(&[(Axis::Z, phi)], RotationConvention::RightHanded).unwrap();
        let turned = inertia_in_inertial_frame(&body, &rotation).unwrap();
        let expected = matrix![
            [
                a * cos(phi).pow(2) + b * sin(phi).pow(2),
                (a - b) * sin(phi) * cos(phi),
                0
            ],
            [
                (a - b) * sin(phi) * cos(phi),
                a * sin(phi).pow(2) + b * cos(phi).pow(2),
                0
            ],
            [0, 0, c]
        ];
        let difference = (&turned - &expected).map(trig_normal_form).unwrap();
        assert!(difference.is_zero(), "{difference:?}");
    }

    #[test]
    fn a_rotating_rod_has_the_textbook_energies() {
        // A body turning about x at distance l: T = ½(J + m l²) φ̇², V = m g l cos φ.
        let phi = coord("phi");
        let [m, l, j, g] = [sym("m"), sym("l"), sym("J"), sym("g")];
        let frame = Frame::inertial()
            .child(
                &Matrix::zeros(3, 1),
                &compose(&[(Axis::X, phi)], RotationConvention::RightHanded).unwrap(),
            )
            .unwrap();
        let inertia = inertia_tensor([j, j, 0.into()], [0.into(), 0.into(), 0.into()]);
        let body =
            RigidBody::new(m, frame, Matrix::column([0.into(), 0.into(), l]), inertia).unwrap();
        let kinetic = body.kinetic_energy(&[phi]).unwrap();
        let expected = rat(1, 2) * (j + m * l.pow(2)) * phi.dot().pow(2);
        assert_eq!(trig_normal_form(kinetic - expected).unwrap(), Expr::zero());
        assert_eq!(
            body.potential_energy(g).unwrap(),
            trig_normal_form(m * g * l * cos(phi)).unwrap()
        );
    }

    /// Both routes to the kinetic energy give the same normal form, for a body that turns
    /// about two axes and moves with the coordinates (a chain of an x and a z rotation).
    #[test]
    fn both_kinetic_energy_routes_agree() {
        let [a, b, s] = [coord("a"), coord("b"), coord("s")];
        let [j_1, j_2, j_3, l] = [sym("J_1"), sym("J_2"), sym("J_3"), sym("l")];
        let rotation = compose(
            &[(Axis::Z, a), (Axis::X, b)],
            RotationConvention::RightHanded,
        )
        .unwrap();
        let frame = Frame::new(Matrix::column([s, 0.into(), s * b]), rotation).unwrap();
        let inertia = inertia_tensor([j_1, j_2, j_3], [0.into(), sym("J_4"), 0.into()]);
        let body =
            RigidBody::new(sym("m"), frame, Matrix::column([l, 0.into(), l]), inertia).unwrap();
        let coordinates = [a, b, s];
        let by_polynomials = body
            .kinetic_energy_by_polynomials(&coordinates)
            .unwrap()
            .expect("the body fits the polynomials");
        assert_eq!(
            by_polynomials,
            body.kinetic_energy_by_expressions(&coordinates).unwrap()
        );
    }

    #[test]
    fn generalized_forces_project_onto_the_coordinates() {
        // A horizontal force F on the tip of a pendulum (angle from the upward vertical,
        // position (0, −l sin φ, l cos φ)): Q = −F l cos φ; a torque M about x: Q = M.
        let phi = coord("phi");
        let [l, force, torque] = [sym("l"), sym("F"), sym("M")];
        let tip = Matrix::column([0.into(), -l * sin(phi), l * cos(phi)]);
        let velocity = translational_velocity(&tip, &[phi]).unwrap();
        let q_force = generalized_forces_of_force(
            &velocity,
            &Matrix::column([0.into(), force, 0.into()]),
            &[phi],
        )
        .unwrap();
        assert_eq!(q_force, Matrix::column([-force * l * cos(phi)]));
        let omega = Matrix::column([phi.dot(), 0.into(), 0.into()]);
        let q_torque = generalized_forces_of_torque(
            &omega,
            &Matrix::column([torque, 0.into(), 0.into()]),
            &[phi],
        )
        .unwrap();
        assert_eq!(q_torque, Matrix::column([torque]));
    }

    #[test]
    fn rayleigh_terms_are_half_k_times_the_squared_velocity() {
        let [q1, q2] = [coord("q_1"), coord("q_2")];
        let [k1, k2] = [sym("k_1"), sym("k_2")];
        let r = rayleigh_of_coordinates(&[(k1, q1), (k2, q2)]).unwrap();
        assert_eq!(
            r,
            rat(1, 2) * k1 * q1.dot().pow(2) + rat(1, 2) * k2 * q2.dot().pow(2)
        );
        let relative = Matrix::column([q2.dot() - q1.dot(), 0.into(), 0.into()]);
        let joint = rayleigh_term(k2, &relative).unwrap();
        assert_eq!(
            joint,
            (rat(1, 2) * k2 * (q2.dot() - q1.dot()).pow(2))
                .expand()
                .unwrap()
        );
    }
}
