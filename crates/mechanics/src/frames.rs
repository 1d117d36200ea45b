//! Frames and kinematics: positions of points through chains of frames, translational
//! velocities, and angular velocities from the skew-symmetric matrix Ṙ·Rᵀ.
//!
//! Invariant: a [`Frame`] is the pose of a body-fixed frame in the inertial frame i — an
//! origin `d` (3×1) and an orientation `R` (3×3) with `p_i = d + R·p_k` (1.9) — and both are
//! kept in the trig normal form, so a chain of relative rotations R_x(φ₁)·R_x(φ₂ − φ₁) is
//! stored as the absolute R_x(φ₂). Vectors are 3×1 [`Matrix`] columns of expressions in the generalized
//! coordinates `q(t)` and their velocities `q̇(t)`; an angular velocity is only returned after
//! Ṙ·Rᵀ has been proved skew-symmetric (or found so numerically), never read off a matrix that
//! is not.

use symlab_cas::{Expr, Matrix, dt, jacobian};

use crate::error::MechanicsError;
use crate::normal_form::{NormalFormMethod, ZeroCheck, shared_trig_normal_form, zero_check};
use crate::rotation::Axis;

/// The pose of a frame in the inertial frame: `p_inertial = origin + orientation · p_local`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Frame {
    origin: Matrix,
    orientation: Matrix,
}

impl Frame {
    /// The inertial frame itself: origin 0, orientation I.
    pub fn inertial() -> Frame {
        Frame {
            origin: Matrix::zeros(3, 1),
            orientation: Matrix::identity(3),
        }
    }

    /// A frame with the given origin (3×1, inertial coordinates) and orientation (3×3, the
    /// rotation from frame coordinates to inertial ones). Shapes are checked; whether the
    /// orientation is a rotation is not (see [`is_rotation`](crate::is_rotation)).
    pub fn new(origin: Matrix, orientation: Matrix) -> Result<Frame, MechanicsError> {
        require_shape(&origin, (3, 1), "a frame origin")?;
        require_shape(&orientation, (3, 3), "a frame orientation")?;
        Ok(Frame {
            origin: origin.map(shared_trig_normal_form())?,
            orientation: orientation.map(shared_trig_normal_form())?,
        })
    }

    /// The origin `d` in inertial coordinates.
    pub fn origin(&self) -> &Matrix {
        &self.origin
    }

    /// The orientation `R` (frame coordinates → inertial coordinates).
    pub fn orientation(&self) -> &Matrix {
        &self.orientation
    }

    /// The frame reached from this one by the offset `offset` (in this frame's coordinates)
    /// and the rotation `rotation` relative to this frame — one link of the chains (1.17):
    /// origin `d + R·offset`, orientation `R·rotation`.
    ///
    /// ```
    /// use symlab_cas::{coord, cos, sin, sym, Matrix};
    /// use symlab_mechanics::{elementary_rotation, Axis, Frame, RotationConvention};
    /// let (phi, l) = (coord("phi_1"), sym("l_1"));
    /// let arm = Frame::inertial()
    ///     .child(&Matrix::zeros(3, 1), &elementary_rotation(Axis::X, phi, RotationConvention::RightHanded))
    ///     .unwrap();
    /// let tip = arm.point(&Matrix::column([0.into(), 0.into(), l])).unwrap();
    /// assert_eq!(tip, Matrix::column([0.into(), -l * sin(phi), l * cos(phi)]));
    /// ```
    pub fn child(&self, offset: &Matrix, rotation: &Matrix) -> Result<Frame, MechanicsError> {
        require_shape(rotation, (3, 3), "a relative rotation")?;
        let origin = self.point(offset)?;
        let orientation = self
            .orientation
            .try_mul(rotation)?
            .map(shared_trig_normal_form())?;
        Ok(Frame {
            origin,
            orientation,
        })
    }

    /// The inertial coordinates `d + R·p` (1.9) of the point with coordinates `local` (3×1)
    /// in this frame, in the trig normal form.
    pub fn point(&self, local: &Matrix) -> Result<Matrix, MechanicsError> {
        require_shape(local, (3, 1), "a point's coordinates")?;
        Ok(self
            .origin
            .try_add(&self.orientation.try_mul(local)?)?
            .map(shared_trig_normal_form())?)
    }

    /// The unit vector of one of this frame's axes in inertial coordinates: that column of
    /// `R` (the direction a drawing shows the axis in, or measures an angle from).
    ///
    /// ```
    /// use symlab_cas::{coord, cos, sin, Matrix};
    /// use symlab_mechanics::{elementary_rotation, Axis, Frame, RotationConvention};
    /// let phi = coord("phi");
    /// let turned = Frame::inertial()
    ///     .child(&Matrix::zeros(3, 1), &elementary_rotation(Axis::X, phi, RotationConvention::RightHanded))
    ///     .unwrap();
    /// assert_eq!(turned.axis(Axis::Z), Matrix::column([0.into(), -sin(phi), cos(phi)]));
    /// ```
    pub fn axis(&self, axis: Axis) -> Matrix {
        let column = match axis {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        };
        Matrix::column([0, 1, 2].map(|row| self.orientation[(row, column)]))
    }

    /// The angular velocity of this frame relative to the inertial frame, in inertial
    /// coordinates, from `S = Ṙ·Rᵀ` (1.19); see [`angular_velocity`].
    pub fn angular_velocity(&self) -> Result<Matrix, MechanicsError> {
        angular_velocity(&self.orientation)
    }
}

/// The translational velocity `v = ∂s/∂q · q̇` (1.18): the Jacobian of the position (3×1) with
/// respect to the coordinates, times the column of their velocities. Equal to
/// [`time_derivative`] of the position when it depends on time only through `q`.
///
/// ```
/// use symlab_cas::{coord, cos, sin, sym, Matrix};
/// use symlab_mechanics::{time_derivative, translational_velocity};
/// let (phi, l) = (coord("phi"), sym("l"));
/// let s = Matrix::column([0.into(), -l * sin(phi), l * cos(phi)]);
/// let v = translational_velocity(&s, &[phi]).unwrap();
/// assert_eq!(v, time_derivative(&s).unwrap());
/// ```
pub fn translational_velocity(
    position: &Matrix,
    coordinates: &[Expr],
) -> Result<Matrix, MechanicsError> {
    require_column(position, "a position")?;
    let velocities = Matrix::column(
        coordinates
            .iter()
            .map(|&q| dt(q))
            .collect::<Result<Vec<_>, _>>()?,
    );
    let jacobian = jacobian(position.entries(), coordinates)?;
    Ok(jacobian.try_mul(&velocities)?.expand()?)
}

/// The total time derivative `d/dt` of every entry (chain rule through the coordinates),
/// expanded.
pub fn time_derivative(matrix: &Matrix) -> Result<Matrix, MechanicsError> {
    Ok(matrix.map(dt)?.expand()?)
}

/// The angular-velocity matrix `S = Ṙ·Rᵀ` (1.19) of a rotation `R(q(t))`, in the trig normal
/// form. (1.19) writes it as `Σⱼ (∂R/∂qⱼ)·Rᵀ·q̇ⱼ`; the total time derivative is the same sum.
pub fn angular_velocity_matrix(rotation: &Matrix) -> Result<Matrix, MechanicsError> {
    require_shape(rotation, (3, 3), "a rotation matrix")?;
    let derivative = time_derivative(rotation)?;
    Ok(derivative
        .try_mul(&rotation.transpose())?
        .map(shared_trig_normal_form())?)
}

/// Whether a 3×3 matrix is skew-symmetric, `S + Sᵀ = 0`, and how that is known.
#[derive(Clone, Debug, PartialEq)]
pub enum SkewCheck {
    /// Every entry of `S + Sᵀ` has normal form 0.
    SkewSymmetric {
        /// The normal form that proved it.
        method: NormalFormMethod,
    },
    /// `S + Sᵀ` vanished at the sample points of the numeric spot check only (evidence).
    NumericallySkewSymmetric {
        /// The first entry of `S + Sᵀ` that the normal form left non-zero.
        residual: Expr,
    },
    /// An entry of `S + Sᵀ` could neither be proved zero nor shown non-zero.
    Undecided {
        /// The entry's normal form.
        residual: Expr,
    },
    /// An entry of `S + Sᵀ` is not zero.
    NotSkewSymmetric {
        /// 1-based row.
        row: usize,
        /// 1-based column.
        col: usize,
        /// The entry's normal form.
        residual: Expr,
    },
}

impl SkewCheck {
    /// True if the matrix was proved skew-symmetric or found so at every sample point.
    pub fn holds(&self) -> bool {
        matches!(
            self,
            SkewCheck::SkewSymmetric { .. } | SkewCheck::NumericallySkewSymmetric { .. }
        )
    }
}

/// Checks `S + Sᵀ = 0` entry by entry with the engine's zero test ([`zero_check`]).
pub fn skew_symmetry(matrix: &Matrix) -> Result<SkewCheck, MechanicsError> {
    require_shape(matrix, (3, 3), "an angular-velocity matrix")?;
    let mut unproved = None;
    for row in 0..3 {
        for col in row..3 {
            match zero_check(matrix[(row, col)].try_add(matrix[(col, row)])?)? {
                ZeroCheck::Zero { .. } => {}
                ZeroCheck::NumericallyZero { normal_form, .. } => {
                    unproved.get_or_insert(normal_form);
                }
                ZeroCheck::Nonzero { normal_form } => {
                    return Ok(SkewCheck::NotSkewSymmetric {
                        row: row + 1,
                        col: col + 1,
                        residual: normal_form,
                    });
                }
                ZeroCheck::Undecided { normal_form } => {
                    return Ok(SkewCheck::Undecided {
                        residual: normal_form,
                    });
                }
            }
        }
    }
    Ok(match unproved {
        None => SkewCheck::SkewSymmetric {
            method: NormalFormMethod::EngineZeroTest,
        },
        Some(residual) => SkewCheck::NumericallySkewSymmetric { residual },
    })
}

/// The angular velocity `ω = (S₃₂, S₁₃, S₂₁)` read off `S = Ṙ·Rᵀ` (1.19), in the coordinates
/// of the frame `R` maps into. An error names the entry if `S` is not skew-symmetric (then `R`
/// was not a rotation).
///
/// ```
/// use symlab_cas::{coord, Matrix};
/// use symlab_mechanics::{angular_velocity, compose, Axis, RotationConvention};
/// let [a, b] = [coord("a"), coord("b")];
/// let r = compose(&[(Axis::Z, a), (Axis::Z, b)], RotationConvention::RightHanded).unwrap();
/// assert_eq!(angular_velocity(&r).unwrap(), Matrix::column([0.into(), 0.into(), a.dot() + b.dot()]));
/// ```
pub fn angular_velocity(rotation: &Matrix) -> Result<Matrix, MechanicsError> {
    let skew = angular_velocity_matrix(rotation)?;
    match skew_symmetry(&skew)? {
        SkewCheck::SkewSymmetric { .. } | SkewCheck::NumericallySkewSymmetric { .. } => {}
        SkewCheck::NotSkewSymmetric { row, col, residual } => {
            return Err(MechanicsError::NotSkewSymmetric {
                row,
                col,
                residual: residual.to_input(),
            });
        }
        SkewCheck::Undecided { residual } => {
            return Err(MechanicsError::SkewSymmetryUndecided {
                residual: residual.to_input(),
            });
        }
    }
    Ok(Matrix::column([skew[(2, 1)], skew[(0, 2)], skew[(1, 0)]]))
}

/// The composition (1.20) `ω_si = ω_ti + R_i^t·ω_st`: the angular velocity `outer` of frame t
/// in i, plus the angular velocity `inner` of frame s relative to t (in t coordinates) turned
/// into i by `rotation_outer = R_i^t`. Expanded and in the trig normal form.
pub fn compose_angular_velocity(
    outer: &Matrix,
    rotation_outer: &Matrix,
    inner: &Matrix,
) -> Result<Matrix, MechanicsError> {
    require_shape(outer, (3, 1), "an angular velocity")?;
    require_shape(inner, (3, 1), "an angular velocity")?;
    require_shape(rotation_outer, (3, 3), "a rotation matrix")?;
    Ok(outer
        .try_add(&rotation_outer.try_mul(inner)?)?
        .map(shared_trig_normal_form())?)
}

/// An error unless `matrix` has the shape `expected`.
pub(crate) fn require_shape(
    matrix: &Matrix,
    expected: (usize, usize),
    what: &'static str,
) -> Result<(), MechanicsError> {
    if matrix.shape() == expected {
        Ok(())
    } else {
        Err(MechanicsError::Shape {
            what,
            expected,
            found: matrix.shape(),
        })
    }
}

/// An error unless `matrix` is a column (any length).
pub(crate) fn require_column(matrix: &Matrix, what: &'static str) -> Result<(), MechanicsError> {
    require_shape(matrix, (matrix.n_rows(), 1), what)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::{Axis, RotationConvention, compose};
    use symlab_cas::{coord, cos, sin, sym};

    #[test]
    fn velocity_from_the_jacobian_equals_the_time_derivative() {
        let [a, b, length] = [coord("q_1"), coord("q_2"), coord("l_rope")];
        let [h, offset] = [sym("h"), sym("d")];
        let tower = Frame::inertial()
            .child(
                &Matrix::column([0.into(), 0.into(), h]),
                &compose(&[(Axis::Z, a)], RotationConvention::SheetConvention).unwrap(),
            )
            .unwrap();
        let rope = tower
            .child(
                &Matrix::column([0.into(), offset, 0.into()]),
                &compose(
                    &[(Axis::X, b), (Axis::Y, a - b)],
                    RotationConvention::SheetConvention,
                )
                .unwrap(),
            )
            .unwrap();
        let load = rope
            .point(&Matrix::column([0.into(), 0.into(), -length]))
            .unwrap();
        let by_jacobian = translational_velocity(&load, &[a, b, length]).unwrap();
        assert_eq!(by_jacobian, time_derivative(&load).unwrap());
    }

    #[test]
    fn angular_velocity_matrices_are_skew_symmetric_and_compose_by_1_20() {
        let [z, x, y] = [coord("phi_z"), coord("phi_x"), coord("phi_y")];
        for convention in [
            RotationConvention::SheetConvention,
            RotationConvention::RightHanded,
        ] {
            let outer = compose(&[(Axis::Z, z)], convention).unwrap();
            let inner = compose(&[(Axis::X, x), (Axis::Y, y)], convention).unwrap();
            let total = (&outer * &inner).expand().unwrap();
            for rotation in [&outer, &inner, &total] {
                let s = angular_velocity_matrix(rotation).unwrap();
                assert!(skew_symmetry(&s).unwrap().holds(), "{convention:?}");
            }
            let composed = compose_angular_velocity(
                &angular_velocity(&outer).unwrap(),
                &outer,
                &angular_velocity(&inner).unwrap(),
            )
            .unwrap();
            assert_eq!(
                composed,
                angular_velocity(&total).unwrap(),
                "{convention:?}"
            );
        }
    }

    #[test]
    fn a_single_axis_rotation_has_the_angle_rate_as_angular_velocity() {
        let phi = coord("phi");
        let cases = [
            (
                Axis::X,
                RotationConvention::RightHanded,
                [phi.dot(), 0.into(), 0.into()],
            ),
            (
                Axis::Z,
                RotationConvention::RightHanded,
                [0.into(), 0.into(), phi.dot()],
            ),
            // As printed in (1.11), R_z turns the other way: ω = −φ̇ e_z.
            (
                Axis::Z,
                RotationConvention::SheetConvention,
                [0.into(), 0.into(), -phi.dot()],
            ),
            (
                Axis::Y,
                RotationConvention::SheetConvention,
                [0.into(), -phi.dot(), 0.into()],
            ),
        ];
        for (axis, convention, expected) in cases {
            let rotation = compose(&[(axis, phi)], convention).unwrap();
            assert_eq!(
                angular_velocity(&rotation).unwrap(),
                Matrix::column(expected)
            );
        }
    }

    #[test]
    fn a_matrix_that_is_not_a_rotation_has_no_angular_velocity() {
        let phi = coord("phi");
        let stretched = symlab_cas::matrix![[2 * cos(phi), 0, 0], [0, 1, 0], [0, 0, sin(phi)]];
        assert!(matches!(
            angular_velocity(&stretched),
            Err(MechanicsError::NotSkewSymmetric { .. })
        ));
        assert!(matches!(
            Frame::new(Matrix::zeros(2, 1), Matrix::identity(3)),
            Err(MechanicsError::Shape { .. })
        ));
    }
}
