//! Equilibria and linearisation of the nonlinear state space: the holding inputs of a rest
//! position, and the matrices A, B, C, D of the linear model in Δx, Δu, Δy (Section 1.5.2).
//!
//! Invariant: a [`LinearModel`] is only built at a verified equilibrium — `f(x_R, u_R) = 0`
//! proved by the trig normal form (or, outside its class, by the numeric spot check) — and
//! without inverting the symbolic `M(q)`. With `ẋ = [q̇; M(q)⁻¹·f(q, q̇, u)]` and `f = 0` at
//! the equilibrium, the product rule leaves `∂(M⁻¹f)/∂x = M(q_R)⁻¹·∂f/∂x` (the term
//! `∂(M⁻¹)/∂x·f` vanishes), so only the constant matrix `M(q_R)` is inverted, by Cramer's rule
//! with `det M(q_R)` as the one denominator (see Khalil, *Nonlinear Systems*, §2.3, for
//! linearisation about an equilibrium).

use symlab_cas::{Expr, LinSolution, Matrix, StateSpace, jacobian, linsolve};

use crate::error::MechanicsError;
use crate::lagrange::{StateSpaceModel, cramer};
use crate::normal_form::{
    ZeroCheck, linear_parts, shared_trig_normal_form, trig_normal_form, zero_check,
};

/// The value of one input at the operating point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum HoldingInput {
    /// The input has this value (e.g. 0 for an unused drive).
    Given(Expr),
    /// The input holds the system at rest and is solved from the static equations
    /// `f(q_R, 0, u_R) = 0`, in which it must appear linearly (e.g. a rope force F_Mr).
    Unknown,
}

/// A rest position `q_R` (velocities zero, as an equilibrium of (1.28) requires) with the
/// inputs that hold it there.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OperatingPoint {
    positions: Vec<Expr>,
    inputs: Vec<HoldingInput>,
}

impl OperatingPoint {
    /// The rest position `positions` (one value per coordinate, symbols allowed such as l_Wr)
    /// with `inputs` (one per input of the model, in order).
    pub fn new(positions: &[Expr], inputs: &[HoldingInput]) -> OperatingPoint {
        OperatingPoint {
            positions: positions.to_vec(),
            inputs: inputs.to_vec(),
        }
    }

    /// The rest position `q_R`.
    pub fn positions(&self) -> &[Expr] {
        &self.positions
    }

    /// The inputs as given.
    pub fn inputs(&self) -> &[HoldingInput] {
        &self.inputs
    }
}

/// The linear model `Δẋ = A·Δx + B·Δu`, `Δy = C·Δx + D·Δu` about an equilibrium: the engine's
/// [`StateSpace`] together with the operating point it was taken at.
///
/// It dereferences to its [`StateSpace`], so `linear.a`, `linear.b`, `linear.c`, `linear.d`
/// and the state-space methods (eigenvalues, transfer function, …) work on it directly.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LinearModel {
    /// The equilibrium state `x_R = [q_R; 0]`.
    pub state_at_rest: Vec<Expr>,
    /// The inputs `u_R`, with the unknown holding inputs solved.
    pub input_at_rest: Vec<Expr>,
    /// The outputs `y_R = h(x_R, u_R)`.
    pub output_at_rest: Vec<Expr>,
    /// `M(q_R)`, the only matrix that was inverted.
    pub mass_matrix_at_rest: Matrix,
    /// A = ∂F/∂x (2n×2n), B = ∂F/∂u (2n×m), C = ∂h/∂x (p×2n) and D = ∂h/∂u (p×m) at the
    /// equilibrium.
    pub system: StateSpace,
}

impl std::ops::Deref for LinearModel {
    type Target = StateSpace;

    fn deref(&self) -> &StateSpace {
        &self.system
    }
}

impl LinearModel {
    /// The model with `replacements` (e.g. numeric parameter values) substituted everywhere.
    pub fn subs_many(&self, replacements: &[(Expr, Expr)]) -> Result<LinearModel, MechanicsError> {
        let values = |list: &[Expr]| -> Result<Vec<Expr>, MechanicsError> {
            list.iter()
                .map(|&value| Ok(value.subs_many(replacements)?.expand()?))
                .collect()
        };
        let matrix = |m: &Matrix| -> Result<Matrix, MechanicsError> {
            Ok(m.subs_many(replacements)?.expand()?)
        };
        Ok(LinearModel {
            state_at_rest: values(&self.state_at_rest)?,
            input_at_rest: values(&self.input_at_rest)?,
            output_at_rest: values(&self.output_at_rest)?,
            mass_matrix_at_rest: matrix(&self.mass_matrix_at_rest)?,
            system: StateSpace::new(
                matrix(&self.a)?,
                matrix(&self.b)?,
                matrix(&self.c)?,
                matrix(&self.d)?,
            )?,
        })
    }
}

/// The holding inputs `u_R` at the rest position of `point`: the given ones as they are, the
/// unknown ones solved from `f(q_R, 0, u) = 0`. Errors name the equation that cannot hold.
pub fn holding_inputs(
    model: &StateSpaceModel,
    point: &OperatingPoint,
) -> Result<Vec<Expr>, MechanicsError> {
    check_lengths(model, point)?;
    let at_rest = rest_substitutions(model, point, None);
    let mut inputs: Vec<Expr> = Vec::with_capacity(model.inputs().len());
    let mut unknowns = Vec::new();
    let mut known = at_rest;
    for (&input, value) in model.inputs().iter().zip(point.inputs()) {
        match *value {
            HoldingInput::Given(given) => known.push((input, given)),
            HoldingInput::Unknown => unknowns.push(input),
        }
    }
    let static_terms = model
        .remaining_terms()
        .entries()
        .iter()
        .map(|&entry| Ok(trig_normal_form(entry.subs_many(&known)?)?))
        .collect::<Result<Vec<_>, MechanicsError>>()?;
    let mut solved: Vec<(Expr, Expr)> = Vec::new();
    if !unknowns.is_empty() {
        let mut coefficients = Vec::with_capacity(static_terms.len());
        let mut constants = Vec::with_capacity(static_terms.len());
        for (equation, &term) in static_terms.iter().enumerate() {
            match linear_parts(term, &unknowns)? {
                Ok((row, constant)) => {
                    coefficients.push(row);
                    constants.push(constant);
                }
                Err(index) => {
                    return Err(MechanicsError::NonlinearInput {
                        equation: equation + 1,
                        input: unknowns[index].to_input(),
                    });
                }
            }
        }
        let analysis = linsolve(
            &Matrix::try_from_rows(coefficients)?,
            &Matrix::column(constants.clone()),
        )?;
        match analysis.solution {
            LinSolution::Unique(values) => {
                for (&unknown, &value) in unknowns.iter().zip(values.entries()) {
                    solved.push((unknown, trig_normal_form(value)?));
                }
            }
            LinSolution::Infinite { .. } => {
                return Err(MechanicsError::HoldingInputNotUnique {
                    outcome: "have infinitely many solutions",
                    inputs: unknowns
                        .iter()
                        .map(|u| u.to_input())
                        .collect::<Vec<_>>()
                        .join(", "),
                });
            }
            LinSolution::None {
                inconsistent_row, ..
            } => {
                return Err(MechanicsError::NotAnEquilibrium {
                    equation: inconsistent_row + 1,
                    residual: constants[inconsistent_row].to_input(),
                });
            }
        }
    }
    for (equation, &term) in static_terms.iter().enumerate() {
        let residual = term.subs_many(&solved)?;
        match zero_check(residual)? {
            ZeroCheck::Zero { .. } | ZeroCheck::NumericallyZero { .. } => {}
            ZeroCheck::Nonzero { normal_form } | ZeroCheck::Undecided { normal_form } => {
                return Err(MechanicsError::NotAnEquilibrium {
                    equation: equation + 1,
                    residual: normal_form.to_input(),
                });
            }
        }
    }
    for (&input, value) in model.inputs().iter().zip(point.inputs()) {
        inputs.push(match *value {
            HoldingInput::Given(given) => given,
            HoldingInput::Unknown => solved
                .iter()
                .find(|(unknown, _)| *unknown == input)
                .map_or(Expr::zero(), |&(_, solved_value)| solved_value),
        });
    }
    Ok(inputs)
}

/// The linear model about the equilibrium `point` (see the module documentation): the
/// holding inputs are solved first ([`holding_inputs`]), then
///
/// ```text
/// A = [0, I; M_R⁻¹·∂f/∂q, M_R⁻¹·∂f/∂q̇],  B = [0; M_R⁻¹·∂f/∂u],  C = ∂h/∂x,  D = ∂h/∂u,
/// ```
///
/// all at `(x_R, u_R)`, with `M_R = M(q_R)`.
pub fn linearise(
    model: &StateSpaceModel,
    point: &OperatingPoint,
) -> Result<LinearModel, MechanicsError> {
    let input_at_rest = holding_inputs(model, point)?;
    let n = model.coordinates().len();
    let n_inputs = model.inputs().len();
    let substitutions = rest_substitutions(model, point, Some(&input_at_rest));
    let at_rest = |matrix: Matrix| -> Result<Matrix, MechanicsError> {
        Ok(matrix
            .subs_many(&substitutions)?
            .map(shared_trig_normal_form())?)
    };
    let forces = model.remaining_terms().entries();
    let mut variables = model.state().to_vec();
    variables.extend_from_slice(model.inputs());
    // [∂f/∂q | ∂f/∂q̇ | ∂f/∂u] at the equilibrium, n × (2n + m).
    let force_jacobian = at_rest(jacobian(forces, &variables)?)?;
    let mass_matrix_at_rest = at_rest(model.mass_matrix().clone())?;
    let (numerators, determinant) = cramer(
        &mass_matrix_at_rest,
        &force_jacobian,
        "the linearisation at the operating point (M(q_R) is singular)",
    )?;
    let lower = numerators.map(|numerator| numerator.try_div(determinant)?.expand())?;
    let mut a_rows = Vec::with_capacity(2 * n);
    let mut b_rows = Vec::with_capacity(2 * n);
    for row in 0..n {
        a_rows.push(
            (0..2 * n)
                .map(|col| Expr::integer(i64::from(col == n + row)))
                .collect::<Vec<_>>(),
        );
        b_rows.push(vec![Expr::zero(); n_inputs]);
    }
    for row in 0..n {
        a_rows.push((0..2 * n).map(|col| lower[(row, col)]).collect());
        b_rows.push((0..n_inputs).map(|col| lower[(row, 2 * n + col)]).collect());
    }
    let output_jacobian = at_rest(jacobian(model.outputs(), &variables)?)?;
    let n_outputs = model.outputs().len();
    let all_rows: Vec<usize> = (0..n_outputs).collect();
    let state_cols: Vec<usize> = (0..2 * n).collect();
    let input_cols: Vec<usize> = (2 * n..2 * n + n_inputs).collect();
    let select = |cols: &[usize]| {
        output_jacobian
            .select(&all_rows, cols)
            .unwrap_or_else(|| Matrix::zeros(n_outputs, cols.len()))
    };
    let output_at_rest = model
        .outputs()
        .iter()
        .map(|&output| Ok(trig_normal_form(output.subs_many(&substitutions)?)?))
        .collect::<Result<Vec<_>, MechanicsError>>()?;
    let mut state_at_rest = point.positions().to_vec();
    state_at_rest.extend(vec![Expr::zero(); n]);
    Ok(LinearModel {
        state_at_rest,
        input_at_rest,
        output_at_rest,
        mass_matrix_at_rest,
        system: StateSpace::new(
            Matrix::try_from_rows(a_rows)?,
            if n_inputs == 0 {
                Matrix::zeros(2 * n, 0)
            } else {
                Matrix::try_from_rows(b_rows)?
            },
            select(&state_cols),
            select(&input_cols),
        )?,
    })
}

/// An error unless the point has one position per coordinate and one value per input.
fn check_lengths(model: &StateSpaceModel, point: &OperatingPoint) -> Result<(), MechanicsError> {
    let n = model.coordinates().len();
    if point.positions().len() != n {
        return Err(MechanicsError::Shape {
            what: "the rest position (one value per coordinate)",
            expected: (n, 1),
            found: (point.positions().len(), 1),
        });
    }
    let m = model.inputs().len();
    if point.inputs().len() != m {
        return Err(MechanicsError::Shape {
            what: "the inputs at rest (one per input)",
            expected: (m, 1),
            found: (point.inputs().len(), 1),
        });
    }
    Ok(())
}

/// `q → q_R`, `q̇ → 0`, and the inputs when they are known.
fn rest_substitutions(
    model: &StateSpaceModel,
    point: &OperatingPoint,
    inputs: Option<&[Expr]>,
) -> Vec<(Expr, Expr)> {
    let mut substitutions: Vec<(Expr, Expr)> = model
        .coordinates()
        .iter()
        .zip(point.positions())
        .map(|(&q, &value)| (q, value))
        .collect();
    substitutions.extend(model.coordinates().iter().map(|&q| (q.dot(), Expr::zero())));
    if let Some(values) = inputs {
        substitutions.extend(model.inputs().iter().copied().zip(values.iter().copied()));
    }
    substitutions
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lagrange::LagrangeModel;
    use symlab_cas::{coord, cos, matrix, rat, sin, sym};

    /// A mass on a rope of variable length l held by the rope force F (up) against gravity,
    /// swinging by φ: the holding force is m·g, and the swing has ω² = g/l.
    #[test]
    fn rope_force_is_solved_and_the_swing_linearises() {
        let [l, phi] = [coord("l_S"), coord("phi")];
        let [m, g, force, l_r] = [sym("m"), sym("g"), sym("F_M"), sym("l_Sr")];
        // Position (0, l sin φ, −l cos φ): hanging below the suspension point.
        let kinetic = rat(1, 2) * m * (l.dot().pow(2) + l.pow(2) * phi.dot().pow(2));
        let potential = -m * g * l * cos(phi);
        // The rope pulls the mass towards the suspension: Q_l = −F, Q_φ = 0.
        let model = LagrangeModel::new(&[l, phi], kinetic, potential)
            .unwrap()
            .with_forces(&[-force, Expr::zero()])
            .unwrap()
            .with_inputs(&[force])
            .unwrap()
            .with_outputs(&[l * sin(phi)])
            .state_space()
            .unwrap();
        let point = OperatingPoint::new(&[l_r, Expr::zero()], &[HoldingInput::Unknown]);
        let linear = linearise(&model, &point).unwrap();
        assert_eq!(linear.input_at_rest, vec![m * g]);
        let expected_a = matrix![
            [0, 0, 1, 0],
            [0, 0, 0, 1],
            [0, 0, 0, 0],
            [0, -g / l_r, 0, 0]
        ];
        assert_eq!(linear.a, expected_a);
        assert_eq!(linear.b, matrix![[0], [0], [-1 / m], [0]]);
        assert_eq!(linear.c, matrix![[0, l_r, 0, 0]]);
        assert_eq!(linear.d, matrix![[0]]);
    }

    /// The upright pendulum without inputs or outputs: A = [0, 1; g/l, −k/(m·l²)] by hand
    /// from m·l²·φ̈ = m·g·l·sin φ − k·φ̇.
    #[test]
    fn a_model_without_inputs_or_outputs_linearises() {
        let phi = coord("phi");
        let [m, g, l, k] = [sym("m"), sym("g"), sym("l"), sym("k")];
        let model = LagrangeModel::new(
            &[phi],
            rat(1, 2) * m * l.pow(2) * phi.dot().pow(2),
            m * g * l * cos(phi),
        )
        .unwrap()
        .with_dissipation(rat(1, 2) * k * phi.dot().pow(2))
        .state_space()
        .unwrap();
        let linear = linearise(&model, &OperatingPoint::new(&[Expr::zero()], &[])).unwrap();
        assert_eq!(linear.a, matrix![[0, 1], [g / l, -k / (m * l.pow(2))]]);
        assert_eq!(linear.b.shape(), (2, 0));
        assert_eq!((linear.c.shape(), linear.d.shape()), ((0, 2), (0, 0)));
    }

    #[test]
    fn a_point_that_is_not_at_rest_is_named() {
        let phi = coord("phi");
        let [m, g, l] = [sym("m"), sym("g"), sym("l")];
        let model = LagrangeModel::new(
            &[phi],
            rat(1, 2) * m * l.pow(2) * phi.dot().pow(2),
            m * g * l * cos(phi),
        )
        .unwrap()
        .state_space()
        .unwrap();
        let tilted = OperatingPoint::new(&[sym("phi_r")], &[]);
        assert!(matches!(
            linearise(&model, &tilted),
            Err(MechanicsError::NotAnEquilibrium { equation: 1, .. })
        ));
        let wrong_length = OperatingPoint::new(&[], &[]);
        assert!(matches!(
            linearise(&model, &wrong_length),
            Err(MechanicsError::Shape { .. })
        ));
    }
}
