//! Elementary rotation matrices, their composition in a chosen axis order, the inverse by
//! transposition, and the check that a matrix is a rotation.
//!
//! Invariant: every matrix built here is 3×3 and, for the [`RotationConvention::RightHanded`]
//! convention, a proper rotation (RᵀR = I, det R = 1 — [`is_rotation`] proves it by normal
//! form). The [`RotationConvention::SheetConvention`] matrices are exactly those printed in
//! (1.11) of the lab sheet; they are rotations too, but R_y and R_z turn the opposite way to
//! R_x (see [`RotationConvention`]).

use symlab_cas::{Expr, Matrix, cos, matrix, sin};

use crate::error::MechanicsError;
use crate::normal_form::{NormalFormMethod, ZeroCheck, zero_check};

/// A coordinate axis of a frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Axis {
    /// The x axis.
    X,
    /// The y axis.
    Y,
    /// The z axis.
    Z,
}

/// Which sign convention the elementary rotations follow.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum RotationConvention {
    /// The matrices exactly as the lab sheet prints them in (1.11):
    ///
    /// ```text
    /// R_x = [1 0 0; 0 cos −sin; 0 sin cos]      (standard, counter-clockwise about x)
    /// R_y = [cos 0 −sin; 0 1 0; sin 0 cos]      (the transpose of the standard R_y)
    /// R_z = [cos sin 0; −sin cos 0; 0 0 1]      (the transpose of the standard R_z)
    /// ```
    ///
    /// So, as printed, R_y(φ) and R_z(φ) turn by −φ in the right-handed sense while R_x(φ) turns
    /// by +φ. All three are still rotations (orthogonal with determinant 1); only the sense
    /// of the angle differs. Use this convention to reproduce the sheet's results.
    SheetConvention,
    /// The standard right-handed (counter-clockwise, active) elementary rotations, e.g.
    /// `R_z = [cos −sin 0; sin cos 0; 0 0 1]` (Siciliano et al., *Robotics: Modelling,
    /// Planning and Control*, §2.2).
    RightHanded,
}

/// The elementary rotation about `axis` by `angle` in the given convention (1.11).
///
/// ```
/// use symlab_cas::{cos, matrix, sin, sym};
/// use symlab_mechanics::{elementary_rotation, Axis, RotationConvention};
/// let phi = sym("phi");
/// let sheet = elementary_rotation(Axis::Z, phi, RotationConvention::SheetConvention);
/// assert_eq!(sheet, matrix![[cos(phi), sin(phi), 0], [-sin(phi), cos(phi), 0], [0, 0, 1]]);
/// let standard = elementary_rotation(Axis::Z, phi, RotationConvention::RightHanded);
/// assert_eq!(standard, sheet.transpose());
/// ```
pub fn elementary_rotation(axis: Axis, angle: Expr, convention: RotationConvention) -> Matrix {
    let (c, s) = (cos(angle), sin(angle));
    let right_handed = match axis {
        Axis::X => matrix![[1, 0, 0], [0, c, -s], [0, s, c]],
        Axis::Y => matrix![[c, 0, s], [0, 1, 0], [-s, 0, c]],
        Axis::Z => matrix![[c, -s, 0], [s, c, 0], [0, 0, 1]],
    };
    match (convention, axis) {
        (RotationConvention::RightHanded, _) | (RotationConvention::SheetConvention, Axis::X) => {
            right_handed
        }
        (RotationConvention::SheetConvention, Axis::Y | Axis::Z) => right_handed.transpose(),
    }
}

/// The rotation of a sequence of elementary rotations, listed in the order they are applied,
/// as in (1.10): the sequence x → y → z, `[(X, φx), (Y, φy), (Z, φz)]`, gives
/// `R = R_z(φz)·R_y(φy)·R_x(φx)` — the last rotation is the leftmost factor. The entries are
/// expanded. An empty sequence gives the identity.
///
/// ```
/// use symlab_cas::sym;
/// use symlab_mechanics::{compose, elementary_rotation, Axis, RotationConvention::RightHanded};
/// let [a, b] = [sym("a"), sym("b")];
/// let r = compose(&[(Axis::X, a), (Axis::Z, b)], RightHanded).unwrap();
/// let expected = &elementary_rotation(Axis::Z, b, RightHanded) * &elementary_rotation(Axis::X, a, RightHanded);
/// assert_eq!(r, expected.expand().unwrap());
/// ```
pub fn compose(
    sequence: &[(Axis, Expr)],
    convention: RotationConvention,
) -> Result<Matrix, MechanicsError> {
    let mut rotation = Matrix::identity(3);
    for &(axis, angle) in sequence {
        rotation = elementary_rotation(axis, angle, convention)
            .try_mul(&rotation)?
            .expand()?;
    }
    Ok(rotation)
}

/// The inverse of a rotation matrix, its transpose (1.12): `R₁² = (R₂¹)⁻¹ = (R₂¹)ᵀ`.
///
/// Precondition: `rotation` is a rotation ([`is_rotation`] checks it); for any other matrix
/// the transpose is not the inverse.
pub fn inverse_rotation(rotation: &Matrix) -> Matrix {
    rotation.transpose()
}

/// Whether a matrix is a proper rotation, and if not, what fails.
#[derive(Clone, Debug, PartialEq)]
pub enum RotationCheck {
    /// RᵀR = I and det R = 1, proved by the normal form `method`.
    Rotation {
        /// How the identities were proved.
        method: NormalFormMethod,
    },
    /// The identities hold at the sample points of the numeric spot check, but the normal
    /// form could not prove them (evidence only).
    NumericallyRotation {
        /// The first residual that the normal form left non-zero.
        residual: Expr,
    },
    /// The matrix is not 3×3.
    NotThreeByThree {
        /// Its (rows, columns).
        shape: (usize, usize),
    },
    /// An entry of RᵀR − I is not zero.
    NotOrthogonal {
        /// 1-based row of the entry.
        row: usize,
        /// 1-based column of the entry.
        col: usize,
        /// The entry's normal form.
        residual: Expr,
    },
    /// A residual could neither be proved zero nor shown non-zero (it cannot be evaluated at
    /// the sample points).
    Undecided {
        /// The residual's normal form.
        residual: Expr,
    },
    /// RᵀR = I but det R ≠ 1 (a reflection, det R = −1).
    Improper {
        /// The determinant's normal form.
        determinant: Expr,
    },
}

impl RotationCheck {
    /// True if the matrix was proved to be a rotation.
    pub fn is_proved(&self) -> bool {
        matches!(self, RotationCheck::Rotation { .. })
    }
}

/// Checks RᵀR = I and det R = 1 entry by entry with the engine's zero test
/// ([`zero_check`]).
///
/// ```
/// use symlab_cas::{coord, matrix};
/// use symlab_mechanics::{compose, is_rotation, Axis, RotationCheck, RotationConvention};
/// let [a, b, c] = [coord("phi_x"), coord("phi_y"), coord("phi_z")];
/// let r = compose(&[(Axis::X, a), (Axis::Y, b), (Axis::Z, c)], RotationConvention::SheetConvention).unwrap();
/// assert!(is_rotation(&r).unwrap().is_proved());
/// let reflection = matrix![[1, 0, 0], [0, 1, 0], [0, 0, -1]];
/// assert!(matches!(is_rotation(&reflection).unwrap(), RotationCheck::Improper { .. }));
/// ```
pub fn is_rotation(matrix: &Matrix) -> Result<RotationCheck, MechanicsError> {
    if matrix.shape() != (3, 3) {
        return Ok(RotationCheck::NotThreeByThree {
            shape: matrix.shape(),
        });
    }
    let gram = matrix.transpose().try_mul(matrix)?;
    let mut unproved = None;
    for row in 0..3 {
        for col in 0..3 {
            let target = if row == col {
                Expr::one()
            } else {
                Expr::zero()
            };
            match zero_check(gram[(row, col)].try_sub(target)?)? {
                ZeroCheck::Zero { .. } => {}
                ZeroCheck::NumericallyZero { normal_form, .. } => {
                    unproved.get_or_insert(normal_form);
                }
                ZeroCheck::Nonzero { normal_form } => {
                    return Ok(RotationCheck::NotOrthogonal {
                        row: row + 1,
                        col: col + 1,
                        residual: normal_form,
                    });
                }
                ZeroCheck::Undecided { normal_form } => {
                    return Ok(RotationCheck::Undecided {
                        residual: normal_form,
                    });
                }
            }
        }
    }
    let determinant = matrix.det()?;
    match zero_check(determinant.try_sub(Expr::one())?)? {
        ZeroCheck::Zero { method } => Ok(match unproved {
            None => RotationCheck::Rotation { method },
            Some(residual) => RotationCheck::NumericallyRotation { residual },
        }),
        ZeroCheck::NumericallyZero { normal_form, .. } => Ok(RotationCheck::NumericallyRotation {
            residual: unproved.unwrap_or(normal_form),
        }),
        ZeroCheck::Undecided { normal_form } => Ok(RotationCheck::Undecided {
            residual: normal_form,
        }),
        ZeroCheck::Nonzero { .. } => Ok(RotationCheck::Improper {
            determinant: crate::normal_form::trig_normal_form(determinant)?,
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use symlab_cas::{coord, sym};

    use Axis::{X, Y, Z};
    use RotationConvention::{RightHanded, SheetConvention};

    #[test]
    fn sheet_matrices_are_exactly_those_printed_in_1_11() {
        let phi = sym("phi");
        let (c, s) = (cos(phi), sin(phi));
        let cases = [
            (X, matrix![[1, 0, 0], [0, c, -s], [0, s, c]]),
            (Y, matrix![[c, 0, -s], [0, 1, 0], [s, 0, c]]),
            (Z, matrix![[c, s, 0], [-s, c, 0], [0, 0, 1]]),
        ];
        for (axis, printed) in cases {
            assert_eq!(
                elementary_rotation(axis, phi, SheetConvention),
                printed,
                "{axis:?}"
            );
        }
    }

    #[test]
    fn right_handed_rotations_turn_the_next_axis_into_the_one_after() {
        // A quarter turn about x takes y to z, about y takes z to x, about z takes x to y.
        let cases = [
            (X, [0, 1, 0], [0, 0, 1]),
            (Y, [0, 0, 1], [1, 0, 0]),
            (Z, [1, 0, 0], [0, 1, 0]),
        ];
        let phi = sym("phi");
        for (axis, from, to) in cases {
            let turned = &elementary_rotation(axis, phi, RightHanded) * &Matrix::column(from);
            let at_quarter_turn = turned
                .subs(cos(phi), 0)
                .and_then(|m| m.subs(sin(phi), 1))
                .unwrap();
            assert_eq!(at_quarter_turn, Matrix::column(to), "{axis:?}");
        }
    }

    #[test]
    fn compositions_in_both_conventions_are_proved_rotations() {
        let [a, b, c] = [coord("phi_x"), coord("phi_y"), coord("phi_z")];
        let sequences: [&[(Axis, Expr)]; 4] = [
            &[(X, a), (Y, b), (Z, c)],
            &[(Z, c), (X, a)],
            &[(Y, a - b), (Y, b)],
            &[],
        ];
        for convention in [SheetConvention, RightHanded] {
            for sequence in sequences {
                let rotation = compose(sequence, convention).unwrap();
                assert!(
                    is_rotation(&rotation).unwrap().is_proved(),
                    "{convention:?} {sequence:?}"
                );
                let inverse = inverse_rotation(&rotation);
                let product = (&inverse * &rotation).expand().unwrap();
                let reduced = product.map(crate::normal_form::trig_normal_form).unwrap();
                assert_eq!(reduced, Matrix::identity(3));
            }
        }
    }

    #[test]
    fn composition_follows_1_10_with_the_last_rotation_leftmost() {
        let [a, b, c] = [sym("a"), sym("b"), sym("c")];
        let r = compose(&[(X, a), (Y, b), (Z, c)], SheetConvention).unwrap();
        let rz = elementary_rotation(Z, c, SheetConvention);
        let ry = elementary_rotation(Y, b, SheetConvention);
        let rx = elementary_rotation(X, a, SheetConvention);
        assert_eq!(r, (&(&rz * &ry) * &rx).expand().unwrap());
    }

    #[test]
    fn non_rotations_are_named() {
        let a = sym("a");
        let stretched = matrix![[2, 0, 0], [0, 1, 0], [0, 0, 1]];
        assert!(matches!(
            is_rotation(&stretched).unwrap(),
            RotationCheck::NotOrthogonal { row: 1, col: 1, .. }
        ));
        let shear = matrix![[1, a, 0], [0, 1, 0], [0, 0, 1]];
        assert!(matches!(
            is_rotation(&shear).unwrap(),
            RotationCheck::NotOrthogonal { .. }
        ));
        assert_eq!(
            is_rotation(&Matrix::identity(2)).unwrap(),
            RotationCheck::NotThreeByThree { shape: (2, 2) }
        );
    }
}
