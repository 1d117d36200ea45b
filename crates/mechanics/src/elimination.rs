//! The accelerations `q̈ = M(q)⁻¹·f` as a factored expression graph, by a root-free Cholesky
//! (LDLᵀ) elimination on the symbolic mass matrix, for models too large for Cramer's rule.
//!
//! Invariant: nothing is expanded or normalised. Every entry of the factors `L` and `D` and
//! every intermediate of the two triangular solves is one node of the engine's hash-consed
//! graph, built from earlier ones by sums, products and one reciprocal per pivot, so the
//! result has O(n³) distinct operations for an n×n mass matrix (plus the size of `M` and `f`
//! themselves), whereas the expanded standard form `adj(M)·f / det M` grows combinatorially
//! with n. The values are those of [`LagrangeModel::accelerations`]; only the form differs.
//!
//! The pivots `D_j` are quotients of consecutive leading principal minors of `M`
//! (`D_j = Δ_j / Δ_(j−1)`), so for a mass matrix — symmetric and positive definite, being the
//! Hessian of a kinetic energy — no pivot is zero at any state and no row exchange is needed
//! (Golub & Van Loan, *Matrix Computations*, §4.1).

use symlab_cas::{Expr, Matrix, View, try_product, try_sum};

use crate::error::MechanicsError;
use crate::lagrange::{LagrangeModel, StateSpaceModel};

/// The accelerations of a model in factored form: `M = L·D·Lᵀ` and `q̈ = L⁻ᵀ·D⁻¹·L⁻¹·f`, each
/// acceleration one node of a shared expression graph.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FactoredAccelerations {
    /// The coordinates `q`, in order.
    pub coordinates: Vec<Expr>,
    /// `q̈ᵢ`, one expression per coordinate, sharing their subexpressions.
    pub accelerations: Vec<Expr>,
    /// The pivots `D_j` of the elimination, `det M = Π D_j`.
    pub pivots: Vec<Expr>,
}

impl LagrangeModel {
    /// The accelerations `q̈ = M(q)⁻¹·f` by LDLᵀ elimination, unexpanded (see the module
    /// documentation): fast and compact for any number of coordinates, but not in the trig
    /// normal form — use [`LagrangeModel::accelerations`] to read or typeset them, this one to
    /// evaluate or compile them.
    ///
    /// ```
    /// use std::collections::HashMap;
    /// use symlab_mechanics::{pendulum_on_cart, CartDrive, JointFriction, LinkModel, PendulumConfig};
    /// let config = PendulumConfig {
    ///     n_links: 2,
    ///     link_model: LinkModel::UniformRod,
    ///     cart_drive: CartDrive::Fixed,
    ///     joint_friction: JointFriction::None,
    /// };
    /// let model = pendulum_on_cart(&config).unwrap().model;
    /// let factored = model.accelerations_factored().unwrap();
    /// let cramer = model.accelerations().unwrap().expressions().unwrap();
    /// let values: HashMap<_, _> = ["l_1", "l_2", "m_G1", "m_G2", "g"]
    ///     .map(|name| (symlab_cas::sym(name), 1.5))
    ///     .into_iter()
    ///     .chain(model.coordinates().iter().map(|&q| (q, 0.3)))
    ///     .chain(model.velocities().into_iter().map(|q_dot| (q_dot, -0.7)))
    ///     .collect();
    /// for (a, b) in factored.accelerations.iter().zip(cramer) {
    ///     let (a, b) = (a.eval_f64(&values).unwrap(), b.eval_f64(&values).unwrap());
    ///     assert!((a - b).abs() < 1e-12 * b.abs().max(1.0));
    /// }
    /// ```
    pub fn accelerations_factored(&self) -> Result<FactoredAccelerations, MechanicsError> {
        let derived = self.equations_of_motion()?;
        let (accelerations, pivots) =
            solve_symmetric_by_ldlt(&derived.mass_matrix, &derived.remaining_terms)?;
        Ok(FactoredAccelerations {
            coordinates: self.coordinates().to_vec(),
            accelerations,
            pivots,
        })
    }
}

impl StateSpaceModel {
    /// `F(x, u) = [q̇; M(q)⁻¹·f]` (2n×1) with the accelerations by LDLᵀ elimination, unexpanded:
    /// the same values as [`StateSpaceModel::explicit_rhs`], as a compact shared graph for
    /// compiling or evaluating (substitute parameter values first, with
    /// [`StateSpaceModel::subs_many`], so that constant parts fold to numbers).
    pub fn explicit_rhs_factored(&self) -> Result<Matrix, MechanicsError> {
        let (accelerations, _) =
            solve_symmetric_by_ldlt(self.mass_matrix(), self.remaining_terms())?;
        let mut entries: Vec<Expr> = self.coordinates().iter().map(|&q| q.dot()).collect();
        entries.extend(accelerations);
        Ok(Matrix::column(entries))
    }
}

/// The coefficients of the accelerations in one residual and the negated rest, read off its
/// terms in one pass: for a residual `Σ_j c_j·q̈_j + r` in which every q̈_j occurs only as a
/// plain factor (exponent 1) of a term, returns `([c_1, …, c_n], −r)`, each a sum of the
/// residual's own terms (with q̈_j divided out, or negated), so a residual in the trig normal
/// form gives parts in the trig normal form: an expanded sum's sub-sums are expanded, and no
/// compound angle or power of a sine appears that the residual did not have. `None` for any
/// other shape (a term with two accelerations, a power or a function of one), which the
/// caller then treats by differentiation. For an expanded residual this replaces n
/// differentiations and a substitution, each a walk over the whole residual, and n + 1
/// normalisations, by one walk.
pub(crate) fn split_linear_in_accelerations(
    residual: Expr,
    accelerations: &[Expr],
) -> Option<(Vec<Expr>, Expr)> {
    let single = [symlab_cas::Pair {
        rest: residual,
        coefficient: Expr::one(),
    }];
    let (constant, terms): (Expr, &[symlab_cas::Pair]) = match residual.view() {
        View::Add { constant, terms } => (Expr::number(constant.clone()), terms),
        _ => (Expr::zero(), &single),
    };
    let minus_one = Expr::integer(-1);
    let mut coefficients: Vec<Vec<Expr>> = vec![Vec::new(); accelerations.len()];
    let mut negated_rest = vec![minus_one.try_mul(constant).ok()?];
    for term in terms {
        let found = accelerations
            .iter()
            .position(|&a| term.rest.has(a))
            .map(|index| (index, accelerations[index]));
        let Some((index, acceleration)) = found else {
            let negated = minus_one.try_mul(term.coefficient).ok()?;
            negated_rest.push(negated.try_mul(term.rest).ok()?);
            continue;
        };
        let coefficient = if term.rest == acceleration {
            term.coefficient
        } else {
            let View::Mul {
                coefficient,
                factors,
            } = term.rest.view()
            else {
                return None;
            };
            let mut others = vec![Expr::number(coefficient.clone()), term.coefficient];
            let mut seen = false;
            for factor in factors {
                if factor.rest == acceleration && factor.coefficient.is_one() && !seen {
                    seen = true;
                } else {
                    others.push(factor.rest.try_pow(factor.coefficient).ok()?);
                }
            }
            let coefficient = try_product(&others).ok()?;
            if !seen || accelerations.iter().any(|&a| coefficient.has(a)) {
                return None;
            }
            coefficient
        };
        coefficients[index].push(coefficient);
    }
    let coefficients = coefficients
        .iter()
        .map(|parts| try_sum(parts))
        .collect::<Result<Vec<_>, _>>()
        .ok()?;
    Some((coefficients, try_sum(&negated_rest).ok()?))
}

/// Solves `M·x = b` for a symmetric `M` whose leading principal minors are nonzero, by
/// `M = L·D·Lᵀ` without expansion; returns `x` and the pivots `D`. An error if a pivot is
/// the exact zero (then `M` is singular or needs row exchanges, which a mass matrix never does).
fn solve_symmetric_by_ldlt(
    matrix: &Matrix,
    right_hand_side: &Matrix,
) -> Result<(Vec<Expr>, Vec<Expr>), MechanicsError> {
    let n = matrix.n_rows();
    // lower[i][k] = L_ik for k < i (unit diagonal); scaled[i][k] = L_ik·D_k, kept so that each
    // product L_ik·D_k is formed once.
    let mut lower = vec![vec![Expr::zero(); n]; n];
    let mut scaled = vec![vec![Expr::zero(); n]; n];
    let mut pivots = Vec::with_capacity(n);
    let mut reciprocals = Vec::with_capacity(n);
    for j in 0..n {
        let mut terms = vec![matrix[(j, j)]];
        for k in 0..j {
            terms.push(
                Expr::integer(-1)
                    .try_mul(lower[j][k])?
                    .try_mul(scaled[j][k])?,
            );
        }
        let pivot = try_sum(&terms)?;
        if pivot.is_zero() {
            return Err(MechanicsError::SingularMassMatrix {
                context: "the LDLᵀ elimination of M(q)",
            });
        }
        let reciprocal = Expr::one().try_div(pivot)?;
        pivots.push(pivot);
        reciprocals.push(reciprocal);
        for i in j + 1..n {
            let mut terms = vec![matrix[(i, j)]];
            for k in 0..j {
                terms.push(
                    Expr::integer(-1)
                        .try_mul(lower[i][k])?
                        .try_mul(scaled[j][k])?,
                );
            }
            let numerator = try_sum(&terms)?;
            scaled[i][j] = numerator;
            lower[i][j] = numerator.try_mul(reciprocal)?;
        }
    }
    // Forward: L·y = b. Then D·z = y and Lᵀ·x = z, backwards.
    let mut forward = Vec::with_capacity(n);
    for i in 0..n {
        let mut terms = vec![right_hand_side[(i, 0)]];
        for (k, &y_k) in forward.iter().enumerate() {
            terms.push(Expr::integer(-1).try_mul(lower[i][k])?.try_mul(y_k)?);
        }
        forward.push(try_sum(&terms)?);
    }
    let mut solution = vec![Expr::zero(); n];
    for i in (0..n).rev() {
        let mut terms = vec![forward[i].try_mul(reciprocals[i])?];
        for k in i + 1..n {
            terms.push(
                Expr::integer(-1)
                    .try_mul(lower[k][i])?
                    .try_mul(solution[k])?,
            );
        }
        solution[i] = try_sum(&terms)?;
    }
    Ok((solution, pivots))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashMap;
    use symlab_cas::{cos, sym};

    /// A 3×3 symmetric system solved by hand: M = [[a, b, 0], [b, c, d], [0, d, e]] with
    /// numbers where the solution is known exactly.
    #[test]
    fn a_symmetric_system_is_solved_exactly() {
        // M = [[4, 2, 0], [2, 5, 1], [0, 1, 3]], x = [1, −1, 2] gives b = M·x = [2, −1, 5].
        let m = Matrix::try_from_rows(vec![
            vec![Expr::integer(4), Expr::integer(2), Expr::zero()],
            vec![Expr::integer(2), Expr::integer(5), Expr::integer(1)],
            vec![Expr::zero(), Expr::integer(1), Expr::integer(3)],
        ])
        .unwrap();
        let b = Matrix::column([Expr::integer(2), Expr::integer(-1), Expr::integer(5)]);
        let (x, pivots) = solve_symmetric_by_ldlt(&m, &b).unwrap();
        assert_eq!(
            x,
            vec![Expr::integer(1), Expr::integer(-1), Expr::integer(2)]
        );
        // D₁ = 4, D₂ = 5 − 2²/4 = 4, D₃ = 3 − 1²/4 = 11/4: the product is det M = 44.
        let det: Expr = pivots.iter().fold(Expr::one(), |p, &d| p * d);
        assert_eq!(det, Expr::integer(44));
    }

    #[test]
    fn symbolic_entries_agree_with_the_two_by_two_inverse() {
        // [[a, b·cos φ], [b·cos φ, c]]⁻¹·[u, v] = [c·u − b·cos φ·v, a·v − b·cos φ·u] / (a·c − b²cos²φ).
        let [a, b, c, u, v, phi] = ["a", "b", "c", "u", "v", "phi"].map(sym);
        let m = Matrix::try_from_rows(vec![vec![a, b * cos(phi)], vec![b * cos(phi), c]]).unwrap();
        let rhs = Matrix::column([u, v]);
        let (x, _) = solve_symmetric_by_ldlt(&m, &rhs).unwrap();
        let values: HashMap<Expr, f64> = [
            (a, 2.0),
            (b, 0.5),
            (c, 1.5),
            (u, 0.25),
            (v, -1.0),
            (phi, 0.4),
        ]
        .into_iter()
        .collect();
        let (av, bv, cv, uv, vv, cphi) = (2.0, 0.5, 1.5, 0.25, -1.0, 0.4f64.cos());
        let det = av * cv - bv * bv * cphi * cphi;
        let expected = [
            (cv * uv - bv * cphi * vv) / det,
            (av * vv - bv * cphi * uv) / det,
        ];
        for (value, expected) in x.iter().zip(expected) {
            let value = value.eval_f64(&values).unwrap();
            assert!((value - expected).abs() < 1e-14, "{value} vs {expected}");
        }
    }

    #[test]
    fn coefficients_of_the_accelerations_are_read_off_the_terms() {
        use symlab_cas::{coord, sin};
        // r = 3·m·q̈₁ + m·cos(φ)·q̈₂ − k·φ̇ + 5: coefficients [3m, m·cos φ], −rest k·φ̇ − 5.
        let [q_1, q_2, phi] = [coord("q_1"), coord("q_2"), coord("phi")];
        let [m, k] = [sym("m"), sym("k")];
        let accelerations = [q_1.ddot(), q_2.ddot()];
        let residual = Expr::integer(3) * m * q_1.ddot() + m * cos(phi) * q_2.ddot()
            - k * phi.dot()
            + Expr::integer(5);
        let (coefficients, rest) = split_linear_in_accelerations(residual, &accelerations).unwrap();
        assert_eq!(coefficients, vec![Expr::integer(3) * m, m * cos(phi)]);
        assert_eq!(rest, k * phi.dot() - Expr::integer(5));
        // A single acceleration alone, and shapes that need differentiation.
        let (alone, nothing) = split_linear_in_accelerations(q_2.ddot(), &accelerations).unwrap();
        assert_eq!(alone, vec![Expr::zero(), Expr::one()]);
        assert_eq!(nothing, Expr::zero());
        for other_shape in [
            m * q_1.ddot().pow(2),
            m * sin(q_1.ddot()),
            m * q_1.ddot() * q_2.ddot(),
        ] {
            assert_eq!(
                split_linear_in_accelerations(other_shape + Expr::one(), &accelerations),
                None
            );
        }
    }

    #[test]
    fn the_factored_state_space_agrees_with_cramers_rule() {
        use crate::{CartDrive, JointFriction, LinkModel, PendulumConfig, pendulum_on_cart};
        let config = PendulumConfig {
            n_links: 2,
            link_model: LinkModel::General,
            cart_drive: CartDrive::Force,
            joint_friction: JointFriction::RelativeRates,
        };
        let pendulum = pendulum_on_cart(&config).unwrap();
        let state_space = pendulum.model.state_space().unwrap();
        let factored = state_space.explicit_rhs_factored().unwrap();
        let cramer = state_space.explicit_rhs().unwrap();
        let mut values: HashMap<Expr, f64> = HashMap::new();
        for (index, &variable) in state_space.state().iter().enumerate() {
            values.insert(variable, 0.3 * index as f64 - 0.8);
        }
        let names = [
            "g", "m_W", "F_y", "l_1", "l_2", "l_S1", "l_S2", "m_G1", "m_G2",
        ];
        let more = ["J_G1xx", "J_G2xx", "k_G1", "k_G2"];
        for (index, name) in names.iter().chain(&more).enumerate() {
            values.insert(sym(name), 0.5 + 0.1 * index as f64);
        }
        assert_eq!(factored.shape(), (6, 1));
        for (a, b) in factored.entries().iter().zip(cramer.entries()) {
            let (a, b) = (a.eval_f64(&values).unwrap(), b.eval_f64(&values).unwrap());
            assert!((a - b).abs() <= 1e-12 * b.abs().max(1.0), "{a} vs {b}");
        }
    }

    /// `equations_of_motion` does not normalise M and f again: the polynomial route makes
    /// them in the normal form, and the expression route reads them off normal-form
    /// residuals (`split_linear_in_accelerations`, whose parts are in normal form already;
    /// `polynomial_and_expression_derivations_agree` compares the two routes). This checks
    /// the result on models of every configuration of the generator.
    #[test]
    fn mass_matrix_and_forcing_come_out_in_the_normal_form() {
        use crate::normal_form::trig_normal_form;
        use crate::pendulum::{every_configuration, pendulum_on_cart};
        for config in every_configuration(3) {
            let model = pendulum_on_cart(&config).unwrap().model;
            let equations = model.equations_of_motion().unwrap();
            let entries = equations.mass_matrix.entries().iter();
            for &entry in entries.chain(equations.remaining_terms.entries()) {
                assert_eq!(trig_normal_form(entry).unwrap(), entry, "{config:?}");
            }
        }
    }

    #[test]
    fn a_zero_pivot_is_reported() {
        let m = Matrix::try_from_rows(vec![
            vec![Expr::zero(), Expr::one()],
            vec![Expr::one(), Expr::zero()],
        ])
        .unwrap();
        let rhs = Matrix::column([Expr::one(), Expr::one()]);
        assert!(solve_symmetric_by_ldlt(&m, &rhs).is_err());
    }
}
