//! A generator for the n-link pendulum on a cart — the sheet's double pendulum (Section 1.6)
//! for n = 2 — returning its [`LagrangeModel`], for tests, benchmarks and the book.
//!
//! Invariant: the geometry is that of the sheet's Figure 1.2 for every n. The cart moves
//! along y_i; link k turns about the x axis by the absolute angle φ_k(t), measured from the
//! upward vertical z_i counter-clockwise (`R_x(φ_k)`, the same matrix in both conventions of
//! (1.11)); joint 1 sits on the cart, joint k + 1 at the end of link k. Link k has length
//! l_k, its centre of gravity at distance l_Sk from its joint, mass m_Gk, moment of inertia
//! J_Gkxx about the x axis through its centre of gravity, and joint friction k_Gk. Every
//! parameter is a symbol named like that (`l_1`, `l_S1`, `m_G1`, `J_G1xx`, `k_G1`, `g`, the
//! cart mass `m_W`), or derived from them by the [`LinkModel`]; so the model holds for any
//! values, none of the lab's numbers are built in.

use symlab_cas::{Expr, Matrix, coord, rat, sym};

use crate::drawing::{Label, ModelDrawing, Side};
use crate::energy::{RigidBody, generalized_forces_of_force, inertia_tensor, rayleigh_term};
use crate::error::MechanicsError;
use crate::frames::{Frame, time_derivative};
use crate::lagrange::LagrangeModel;
use crate::rotation::{Axis, RotationConvention, elementary_rotation};

/// How a link's mass is distributed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LinkModel {
    /// A point mass m_Gk at the end of a massless rod: l_Sk = l_k, J_Gkxx = 0.
    PointMass,
    /// A thin uniform rod: l_Sk = l_k/2, J_Gkxx = m_Gk·l_k²/12 (about its centre).
    UniformRod,
    /// Independent symbols l_Sk and J_Gkxx, as in the sheet's Table 1.2.
    General,
}

/// How the cart moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CartDrive {
    /// The cart position y(t) is the first generalized coordinate, with mass m_W, driven by
    /// the input force F_y along y_i.
    Force,
    /// The cart position is prescribed; its acceleration ÿ is the input `a_y` (the sheet's
    /// double pendulum, where a belt drive under a control loop sets ÿ). Coordinates: the
    /// angles only.
    Acceleration,
    /// The cart does not move (the sheet's Exercise 1.8 (ii)); no inputs.
    Fixed,
}

/// Where the viscous friction k_Gk of joint k acts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JointFriction {
    /// No friction.
    None,
    /// On the relative rate of the joint, `R_Gk = ½·k_Gk·(φ̇_k − φ̇_(k−1))²` (φ̇₀ = 0): the
    /// bearing between link k − 1 and link k, physically the usual choice.
    RelativeRates,
    /// On the absolute angular velocity of link k, `R_Gk = ½·k_Gk·ω_kᵀ·ω_k = ½·k_Gk·φ̇_k²`,
    /// (1.29) read literally.
    AbsoluteRates,
}

/// What to generate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PendulumConfig {
    /// The number of links, at least 1.
    pub n_links: usize,
    /// How the links' masses are distributed.
    pub link_model: LinkModel,
    /// How the cart moves.
    pub cart_drive: CartDrive,
    /// Where the joint friction acts.
    pub joint_friction: JointFriction,
}

/// The parameters of one link, as symbols or expressions in them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LinkParameters {
    /// Length l_k.
    pub length: Expr,
    /// Distance pivot to centre of gravity l_Sk.
    pub centre_distance: Expr,
    /// Mass m_Gk.
    pub mass: Expr,
    /// Moment of inertia J_Gkxx about the x axis through the centre of gravity.
    pub inertia: Expr,
    /// Joint friction constant k_Gk (zero without friction).
    pub friction: Expr,
}

/// The generated model with its parts named.
#[derive(Clone, Debug)]
pub struct PendulumOnCart {
    /// The Lagrange model: coordinates `[y, φ₁, …, φₙ]` (force drive) or `[φ₁, …, φₙ]`,
    /// outputs the cart position and the angles.
    pub model: LagrangeModel,
    /// The cart position y(t) (a coordinate, or prescribed motion).
    pub cart_position: Expr,
    /// The angles φ_k(t).
    pub angles: Vec<Expr>,
    /// The input: F_y, a_y, or none for a fixed cart.
    pub input: Option<Expr>,
    /// The cart mass m_W (force drive only).
    pub cart_mass: Option<Expr>,
    /// The gravitational acceleration g.
    pub gravity: Expr,
    /// The links' parameters, link 1 first.
    pub links: Vec<LinkParameters>,
    /// The cart's frame (at the inertial origin for a fixed cart).
    pub cart_frame: Frame,
    /// The frame of each link at its joint, z along the link, link 1 first.
    pub link_frames: Vec<Frame>,
}

impl PendulumOnCart {
    /// A drawing of the pendulum from its own frames, as the sheet's Figure 1.2 draws it for
    /// two links: the track (`track_length` long along y_i from the inertial origin) and the
    /// cart, each link with its joint, centre of gravity (or point mass), frame G_k, the angle
    /// φ_k from z_i and the lengths l_k and l_Sk, and the cart position y. The end of the last
    /// link is traced in animations.
    ///
    /// ```
    /// use symlab_cas::sym;
    /// use symlab_mechanics::*;
    /// let config = PendulumConfig {
    ///     n_links: 2,
    ///     link_model: LinkModel::General,
    ///     cart_drive: CartDrive::Acceleration,
    ///     joint_friction: JointFriction::None,
    /// };
    /// let pendulum = pendulum_on_cart(&config)?;
    /// let mut values = vec![(pendulum.cart_position, 0.5), (pendulum.angles[0], 0.3), (pendulum.angles[1], 0.8)];
    /// for link in &pendulum.links {
    ///     values.extend([(link.length, 0.4), (link.centre_distance, 0.2)]);
    /// }
    /// let svg = pendulum.drawing(1.0)?.to_svg(&values)?;
    /// assert!(svg.contains("<title>"));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn drawing(&self, track_length: f64) -> Result<ModelDrawing, MechanicsError> {
        let column = |y: f64, z: f64| -> Result<Matrix, MechanicsError> {
            Ok(Matrix::column([
                Expr::zero(),
                Expr::float(y)?,
                Expr::float(z)?,
            ]))
        };
        let along_link = |distance: Expr| Matrix::column([Expr::zero(), Expr::zero(), distance]);
        let (cart_width, cart_height) = (0.16 * track_length, 0.07 * track_length);
        let axis_length = 0.09 * track_length;
        let cart_point = self.cart_frame.origin().clone();
        let moving_cart = self.cart_position_is_drawn();
        let mut drawing = ModelDrawing::new(format!(
            "The {}-link pendulum on a cart, drawn from its frames",
            self.links.len()
        ));
        if moving_cart {
            let rail_height = -cart_height / 2.0;
            drawing = drawing
                .ground(
                    &column(0.0, rail_height)?,
                    &column(track_length, rail_height)?,
                )
                .block(&cart_point, cart_width, cart_height)
                .length(
                    &column(0.0, rail_height)?,
                    &self.cart_frame.point(&column(0.0, rail_height)?)?,
                    Label::from(self.cart_position),
                    Side::Right,
                );
        } else {
            let half = track_length / 4.0;
            drawing = drawing.ground(
                &column(-half, -0.02 * track_length)?,
                &column(half, -0.02 * track_length)?,
            );
        }
        drawing = drawing.frame(&Frame::inertial(), "i", axis_length);
        let upward = Frame::inertial().axis(Axis::Z);
        let mut tip = cart_point;
        for (k, (frame, link)) in self.link_frames.iter().zip(&self.links).enumerate() {
            let joint = frame.origin().clone();
            tip = frame.point(&along_link(link.length))?;
            drawing = drawing.link(&joint, &tip).length(
                &joint,
                &tip,
                Label::from(link.length),
                Side::Right,
            );
            if link.centre_distance == link.length {
                drawing = drawing.mass(&tip, link.mass);
            } else {
                let centre = frame.point(&along_link(link.centre_distance))?;
                drawing = drawing
                    .centre_of_gravity(&centre, Label::name(&format!("S_{}", k + 1)))
                    .length(
                        &joint,
                        &centre,
                        Label::from(link.centre_distance),
                        Side::Left,
                    );
            }
            drawing = drawing
                .frame(frame, &format!("G{}", k + 1), axis_length)
                .angle(&joint, &upward, &frame.axis(Axis::Z), self.angles[k])
                .joint(&joint);
        }
        Ok(drawing.trace(&tip))
    }

    /// Whether the cart moves (and so has a position to draw).
    fn cart_position_is_drawn(&self) -> bool {
        self.cart_frame
            .origin()
            .entries()
            .iter()
            .any(|entry| entry.has(self.cart_position))
    }
}

/// Generates the n-link pendulum on a cart described in the module documentation.
///
/// ```
/// use symlab_mechanics::{pendulum_on_cart, CartDrive, JointFriction, LinkModel, PendulumConfig};
/// let config = PendulumConfig {
///     n_links: 2,
///     link_model: LinkModel::General,
///     cart_drive: CartDrive::Force,
///     joint_friction: JointFriction::RelativeRates,
/// };
/// let pendulum = pendulum_on_cart(&config).unwrap();
/// assert_eq!(pendulum.model.coordinates().len(), 3);
/// assert_eq!(pendulum.model.mass_matrix().unwrap().shape(), (3, 3));
/// ```
pub fn pendulum_on_cart(config: &PendulumConfig) -> Result<PendulumOnCart, MechanicsError> {
    if config.n_links == 0 {
        return Err(MechanicsError::NoCoordinates);
    }
    let cart_position = coord("y");
    let angles: Vec<Expr> = (1..=config.n_links)
        .map(|k| coord(&format!("phi_{k}")))
        .collect();
    let gravity = sym("g");
    let links: Vec<LinkParameters> = (1..=config.n_links)
        .map(|k| link_parameters(k, config))
        .collect();
    let cart_origin = match config.cart_drive {
        CartDrive::Fixed => Matrix::zeros(3, 1),
        CartDrive::Force | CartDrive::Acceleration => {
            Matrix::column([Expr::zero(), cart_position, Expr::zero()])
        }
    };
    let cart_frame = Frame::new(cart_origin, Matrix::identity(3))?;
    // Every time-dependent quantity, for the velocities (1.18) of prescribed motion too.
    let mut moving: Vec<Expr> = Vec::new();
    if config.cart_drive != CartDrive::Fixed {
        moving.push(cart_position);
    }
    moving.extend(&angles);

    let mut kinetic = Expr::zero();
    let mut potential = Expr::zero();
    let mut dissipation = Expr::zero();
    let mut joint_frame = cart_frame.clone();
    let mut link_frames = Vec::with_capacity(config.n_links);
    let mut previous_angle = Expr::zero();
    let mut previous_length = Expr::zero();
    for (&angle, link) in angles.iter().zip(&links) {
        let relative = elementary_rotation(
            Axis::X,
            angle.try_sub(previous_angle)?,
            RotationConvention::RightHanded,
        );
        let offset = Matrix::column([Expr::zero(), Expr::zero(), previous_length]);
        joint_frame = joint_frame.child(&offset, &relative)?;
        link_frames.push(joint_frame.clone());
        let thin_link = inertia_tensor(
            [link.inertia, link.inertia, Expr::zero()],
            [Expr::zero(), Expr::zero(), Expr::zero()],
        );
        let body = RigidBody::new(
            link.mass,
            joint_frame.clone(),
            Matrix::column([Expr::zero(), Expr::zero(), link.centre_distance]),
            thin_link,
        )?;
        kinetic = kinetic.try_add(body.kinetic_energy(&moving)?)?;
        potential = potential.try_add(body.potential_energy(gravity)?)?;
        let joint_rate = match config.joint_friction {
            JointFriction::None => Expr::zero(),
            JointFriction::RelativeRates => angle.dot().try_sub(previous_angle.dot())?,
            JointFriction::AbsoluteRates => angle.dot(),
        };
        dissipation = dissipation.try_add(rayleigh_term(
            link.friction,
            &Matrix::column([joint_rate, Expr::zero(), Expr::zero()]),
        )?)?;
        previous_angle = angle;
        previous_length = link.length;
    }

    let (coordinates, input, cart_mass) = match config.cart_drive {
        CartDrive::Force => {
            let cart_mass = sym("m_W");
            let cart = RigidBody::point_mass(cart_mass, cart_frame.clone(), Matrix::zeros(3, 1))?;
            kinetic = kinetic.try_add(cart.kinetic_energy(&moving)?)?;
            let mut coordinates = vec![cart_position];
            coordinates.extend(&angles);
            (coordinates, Some(sym("F_y")), Some(cart_mass))
        }
        CartDrive::Acceleration => (angles.clone(), Some(sym("a_y")), None),
        CartDrive::Fixed => (angles.clone(), None, None),
    };
    let mut model = LagrangeModel::new(&coordinates, kinetic, potential)?
        .with_dissipation(dissipation)
        .with_outputs(&moving);
    match (config.cart_drive, input) {
        (CartDrive::Force, Some(force)) => {
            let cart_velocity = time_derivative(&cart_frame.point(&Matrix::zeros(3, 1))?)?;
            let forces = generalized_forces_of_force(
                &cart_velocity,
                &Matrix::column([Expr::zero(), force, Expr::zero()]),
                &coordinates,
            )?;
            model = model.with_forces(forces.entries())?.with_inputs(&[force])?;
        }
        (CartDrive::Acceleration, Some(acceleration)) => {
            model = model
                .with_prescribed_motion(&[(cart_position.ddot(), acceleration)])
                .with_inputs(&[acceleration])?;
        }
        _ => {}
    }
    Ok(PendulumOnCart {
        model,
        cart_position,
        angles,
        input,
        cart_mass,
        gravity,
        links,
        cart_frame,
        link_frames,
    })
}

/// Every configuration of the generator with 1 to `max_links` links, for checks that must
/// hold for all of them.
#[cfg(test)]
pub(crate) fn every_configuration(max_links: usize) -> Vec<PendulumConfig> {
    let mut configurations = Vec::new();
    for n_links in 1..=max_links {
        for link_model in [
            LinkModel::PointMass,
            LinkModel::UniformRod,
            LinkModel::General,
        ] {
            for cart_drive in [CartDrive::Force, CartDrive::Acceleration, CartDrive::Fixed] {
                for joint_friction in [
                    JointFriction::None,
                    JointFriction::RelativeRates,
                    JointFriction::AbsoluteRates,
                ] {
                    configurations.push(PendulumConfig {
                        n_links,
                        link_model,
                        cart_drive,
                        joint_friction,
                    });
                }
            }
        }
    }
    configurations
}

/// The parameters of link `k` (1-based) for the configuration's link model and friction.
fn link_parameters(k: usize, config: &PendulumConfig) -> LinkParameters {
    let length = sym(&format!("l_{k}"));
    let mass = sym(&format!("m_G{k}"));
    let (centre_distance, inertia) = match config.link_model {
        LinkModel::PointMass => (length, Expr::zero()),
        LinkModel::UniformRod => (rat(1, 2) * length, rat(1, 12) * mass * length.pow(2)),
        LinkModel::General => (sym(&format!("l_S{k}")), sym(&format!("J_G{k}xx"))),
    };
    let friction = match config.joint_friction {
        JointFriction::None => Expr::zero(),
        JointFriction::RelativeRates | JointFriction::AbsoluteRates => sym(&format!("k_G{k}")),
    };
    LinkParameters {
        length,
        centre_distance,
        mass,
        inertia,
        friction,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::normal_form::trig_normal_form;
    use symlab_cas::{cos, sin};

    #[test]
    fn the_single_point_mass_pendulum_on_a_fixed_cart_is_the_textbook_one() {
        let config = PendulumConfig {
            n_links: 1,
            link_model: LinkModel::PointMass,
            cart_drive: CartDrive::Fixed,
            joint_friction: JointFriction::AbsoluteRates,
        };
        let pendulum = pendulum_on_cart(&config).unwrap();
        let phi = pendulum.angles[0];
        let [m, l, g, k] = [sym("m_G1"), sym("l_1"), sym("g"), sym("k_G1")];
        assert_eq!(
            pendulum.model.mass_matrix().unwrap(),
            Matrix::column([m * l.pow(2)])
        );
        let f = pendulum.model.remaining_terms().unwrap();
        let expected = m * g * l * sin(phi) - k * phi.dot();
        assert_eq!(
            trig_normal_form(f[(0, 0)] - expected).unwrap(),
            Expr::zero()
        );
        assert_eq!(pendulum.model.potential_energy(), m * g * l * cos(phi));
    }

    #[test]
    fn a_prescribed_cart_acceleration_becomes_the_input() {
        let config = PendulumConfig {
            n_links: 2,
            link_model: LinkModel::UniformRod,
            cart_drive: CartDrive::Acceleration,
            joint_friction: JointFriction::None,
        };
        let pendulum = pendulum_on_cart(&config).unwrap();
        let y = pendulum.cart_position;
        let f = pendulum.model.remaining_terms().unwrap();
        for &entry in f.entries() {
            assert!(entry.has(sym("a_y")), "{}", entry.to_input());
            assert!(!entry.has(y) && !entry.has(y.dot()) && !entry.has(y.ddot()));
        }
        assert!(
            pendulum_on_cart(&PendulumConfig {
                n_links: 0,
                ..config
            })
            .is_err()
        );
    }
}
