//! The Lagrange formalism: from generalized coordinates, energies, dissipation and
//! generalized forces to the equations of motion, the mass matrix, the standard form and the
//! nonlinear state space.
//!
//! Invariant: the equations are the Euler–Lagrange equations with Rayleigh dissipation,
//! (1.13)–(1.16) of the sheet,
//!
//! ```text
//! d/dt ∂L/∂q̇ᵢ − ∂L/∂qᵢ + ∂R/∂q̇ᵢ − Qᵢ = 0,   L = W_kin − W_pot,   i = 1 … n,
//! ```
//!
//! written as `M(q)·q̈ = f(q, q̇, u)`: `M` holds the coefficients of q̈ (it is the Hessian of
//! W_kin in q̇, hence symmetric), `f` the remaining terms with the sign moved to the right. The
//! accelerations are `q̈ = adj(M)·f / det M` (Cramer's rule): `det M` is their one denominator,
//! so no entry that merely happened to be a pivot — such as `cos(φ₂ − φ₁)` in the double
//! pendulum — is ever divided by. Every expression is kept in the trig normal form.

use std::collections::HashMap;
use std::sync::OnceLock;

use symlab_cas::{Equation, Expr, Matrix, TrigKernelId, TrigKernelTable, TrigPolynomial, dt, eq};

use crate::error::MechanicsError;
use crate::normal_form::{linear_parts, shared_trig_normal_form, trig_normal_form};

/// A mechanical system in generalized coordinates, ready for the Lagrange formalism.
///
/// ```
/// use symlab_cas::{coord, cos, rat, sym};
/// use symlab_mechanics::LagrangeModel;
/// // A pendulum with its angle from the upward vertical: T = ½ m l² φ̇², V = m g l cos φ.
/// let phi = coord("phi");
/// let [m, l, g, k] = [sym("m"), sym("l"), sym("g"), sym("k")];
/// let model = LagrangeModel::new(&[phi], rat(1, 2) * m * l.pow(2) * phi.dot().pow(2), m * g * l * cos(phi))
///     .unwrap()
///     .with_dissipation(rat(1, 2) * k * phi.dot().pow(2));
/// assert_eq!(model.mass_matrix().unwrap()[(0, 0)], m * l.pow(2));
/// assert_eq!(model.remaining_terms().unwrap()[(0, 0)], m * g * l * symlab_cas::sin(phi) - k * phi.dot());
/// ```
#[derive(Clone, Debug)]
pub struct LagrangeModel {
    coordinates: Vec<Expr>,
    kinetic_energy: Expr,
    potential_energy: Expr,
    dissipation: Expr,
    generalized_forces: Vec<Expr>,
    inputs: Vec<Expr>,
    outputs: Vec<Expr>,
    prescribed: Vec<(Expr, Expr)>,
    derived: OnceLock<EquationsOfMotion>,
}

/// The equations of motion in the form `M(q)·q̈ = f(q, q̇, u)`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct EquationsOfMotion {
    /// `M(q)`, the coefficients of q̈ (n×n, symmetric).
    pub mass_matrix: Matrix,
    /// `f(q, q̇, u)` (n×1), so that `M·q̈ = f`.
    pub remaining_terms: Matrix,
}

/// The standard form `q̈ = adj(M)·f / det M` with its one denominator kept apart.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Accelerations {
    /// The coordinates `q`, in order.
    pub coordinates: Vec<Expr>,
    /// `adj(M)·f` (n×1), the numerators.
    pub numerators: Matrix,
    /// `det M`, the one denominator of every acceleration.
    pub determinant: Expr,
}

impl Accelerations {
    /// The accelerations `q̈ᵢ = numeratorᵢ / det M` as expressions.
    pub fn expressions(&self) -> Result<Vec<Expr>, MechanicsError> {
        self.numerators
            .entries()
            .iter()
            .map(|&numerator| Ok(numerator.try_div(self.determinant)?))
            .collect()
    }

    /// The same standard form written for reading in relative angles (see
    /// [`relative_angle_form`](crate::relative_angle_form)): for the double pendulum with
    /// `[(φ₂, φ₁)]` the determinant reads `a·d − b²·cos²(φ₂ − φ₁)`. Values are unchanged.
    pub fn in_relative_angles(
        &self,
        relative_angles: &[(Expr, Expr)],
    ) -> Result<Accelerations, MechanicsError> {
        let readable =
            |value: Expr| crate::normal_form::relative_angle_form(value, relative_angles);
        Ok(Accelerations {
            coordinates: self.coordinates.clone(),
            numerators: self.numerators.map(readable)?,
            determinant: readable(self.determinant)?,
        })
    }

    /// The standard form as equations `q̈ᵢ = …` (Exercise 1.8 (iii)).
    pub fn equations(&self) -> Result<Vec<Equation>, MechanicsError> {
        Ok(self
            .coordinates
            .iter()
            .zip(self.expressions()?)
            .map(|(&q, value)| eq(q.ddot(), value))
            .collect())
    }
}

impl LagrangeModel {
    /// A model with generalized coordinates `coordinates` (values `coord("name")`, distinct),
    /// kinetic energy `kinetic_energy` and potential energy `potential_energy`; no dissipation,
    /// no generalized forces, no inputs and no outputs until they are added.
    pub fn new(
        coordinates: &[Expr],
        kinetic_energy: Expr,
        potential_energy: Expr,
    ) -> Result<LagrangeModel, MechanicsError> {
        if coordinates.is_empty() {
            return Err(MechanicsError::NoCoordinates);
        }
        for (index, &coordinate) in coordinates.iter().enumerate() {
            let symlab_cas::View::Applied {
                name,
                derivative_order: 0,
                argument,
            } = coordinate.view()
            else {
                return Err(MechanicsError::NotACoordinate {
                    expression: coordinate.to_input(),
                });
            };
            if argument != symlab_cas::time() {
                return Err(MechanicsError::NotACoordinate {
                    expression: coordinate.to_input(),
                });
            }
            if coordinates[..index].contains(&coordinate) {
                return Err(MechanicsError::DuplicateCoordinate {
                    name: name.to_string(),
                });
            }
        }
        Ok(LagrangeModel {
            coordinates: coordinates.to_vec(),
            kinetic_energy,
            potential_energy,
            dissipation: Expr::zero(),
            generalized_forces: vec![Expr::zero(); coordinates.len()],
            inputs: Vec::new(),
            outputs: Vec::new(),
            prescribed: Vec::new(),
            derived: OnceLock::new(),
        })
    }

    /// The model with the Rayleigh dissipation function `dissipation` (1.15), (1.25).
    pub fn with_dissipation(mut self, dissipation: Expr) -> LagrangeModel {
        self.dissipation = dissipation;
        self.derived = OnceLock::new();
        self
    }

    /// The model with the generalized forces `forces` (1.26)–(1.27), one per coordinate.
    pub fn with_forces(mut self, forces: &[Expr]) -> Result<LagrangeModel, MechanicsError> {
        if forces.len() != self.coordinates.len() {
            return Err(MechanicsError::ForceCount {
                expected: self.coordinates.len(),
                found: forces.len(),
            });
        }
        self.generalized_forces = forces.to_vec();
        self.derived = OnceLock::new();
        Ok(self)
    }

    /// The model with the inputs `u` (symbols occurring in the forces), in order.
    pub fn with_inputs(mut self, inputs: &[Expr]) -> Result<LagrangeModel, MechanicsError> {
        if let Some(&input) = inputs.iter().find(|input| input.as_symbol().is_none()) {
            return Err(MechanicsError::NotAnInput {
                expression: input.to_input(),
            });
        }
        self.inputs = inputs.to_vec();
        Ok(self)
    }

    /// The model with the outputs `y = h(q, q̇, u)`.
    pub fn with_outputs(mut self, outputs: &[Expr]) -> LagrangeModel {
        self.outputs = outputs.to_vec();
        self
    }

    /// The model with replacements applied to the equations after the differentiation, for
    /// motion that is prescribed rather than a coordinate: `(y.ddot(), a_y)` makes a cart
    /// acceleration ÿ the input `a_y`, as in the sheet's double pendulum.
    pub fn with_prescribed_motion(mut self, replacements: &[(Expr, Expr)]) -> LagrangeModel {
        self.prescribed = replacements.to_vec();
        self.derived = OnceLock::new();
        self
    }

    /// The generalized coordinates `q`.
    pub fn coordinates(&self) -> &[Expr] {
        &self.coordinates
    }

    /// The velocities `q̇`.
    pub fn velocities(&self) -> Vec<Expr> {
        self.coordinates.iter().map(|&q| q.dot()).collect()
    }

    /// The inputs `u`.
    pub fn inputs(&self) -> &[Expr] {
        &self.inputs
    }

    /// The outputs `h`.
    pub fn outputs(&self) -> &[Expr] {
        &self.outputs
    }

    /// The kinetic energy W_kin.
    pub fn kinetic_energy(&self) -> Expr {
        self.kinetic_energy
    }

    /// The potential energy W_pot.
    pub fn potential_energy(&self) -> Expr {
        self.potential_energy
    }

    /// The Rayleigh dissipation function R.
    pub fn dissipation(&self) -> Expr {
        self.dissipation
    }

    /// The generalized forces Q.
    pub fn generalized_forces(&self) -> &[Expr] {
        &self.generalized_forces
    }

    /// The Lagrange function `L = W_kin − W_pot` (1.13).
    pub fn lagrangian(&self) -> Result<Expr, MechanicsError> {
        Ok(self.kinetic_energy.try_sub(self.potential_energy)?)
    }

    /// The equations of motion `d/dt ∂L/∂q̇ᵢ − ∂L/∂qᵢ + ∂R/∂q̇ᵢ = Qᵢ` (1.16), one per
    /// coordinate, with the left side in the trig normal form.
    pub fn equations(&self) -> Result<Vec<Equation>, MechanicsError> {
        self.residuals()?
            .iter()
            .zip(&self.generalized_forces)
            .map(|(&residual, &force)| Ok(eq(trig_normal_form(residual.try_add(force)?)?, force)))
            .collect()
    }

    /// The Euler–Lagrange residuals `d/dt ∂L/∂q̇ᵢ − ∂L/∂qᵢ + ∂R/∂q̇ᵢ − Qᵢ`, one per
    /// coordinate, in the trig normal form: `M(q)·q̈ − f` row by row.
    pub fn residuals(&self) -> Result<Vec<Expr>, MechanicsError> {
        let derived = self.equations_of_motion()?;
        let n = self.coordinates.len();
        (0..n)
            .map(|row| {
                let mut parts = Vec::with_capacity(n + 1);
                for (col, &q) in self.coordinates.iter().enumerate() {
                    parts.push(derived.mass_matrix[(row, col)].try_mul(q.ddot())?);
                }
                parts.push(derived.remaining_terms[(row, 0)].try_mul(Expr::integer(-1))?);
                Ok(trig_normal_form(symlab_cas::try_sum(&parts)?)?)
            })
            .collect()
    }

    /// The mass matrix `M(q)`: the coefficients of q̈ in the equations.
    pub fn mass_matrix(&self) -> Result<Matrix, MechanicsError> {
        Ok(self.equations_of_motion()?.mass_matrix)
    }

    /// The remaining terms `f(q, q̇, u)` with `M(q)·q̈ = f`.
    pub fn remaining_terms(&self) -> Result<Matrix, MechanicsError> {
        Ok(self.equations_of_motion()?.remaining_terms)
    }

    /// `M(q)` and `f`, derived once and kept.
    pub fn equations_of_motion(&self) -> Result<EquationsOfMotion, MechanicsError> {
        if let Some(known) = self.derived.get() {
            return Ok(known.clone());
        }
        let derived = self.derive()?;
        // Another thread may have set it meanwhile; both values are equal.
        let _ = self.derived.set(derived.clone());
        Ok(derived)
    }

    /// The derivation on polynomials where the model fits them, else on expressions.
    fn derive(&self) -> Result<EquationsOfMotion, MechanicsError> {
        let lagrangian = self.lagrangian()?;
        match self.derive_by_polynomials()? {
            Some(derived) => Ok(derived),
            None => self.derive_by_expressions(lagrangian),
        }
    }

    /// The derivation on expressions: every residual built with the engine's `diff` and `dt`,
    /// brought into the trig normal form, and split into `M` and `f`.
    fn derive_by_expressions(&self, lagrangian: Expr) -> Result<EquationsOfMotion, MechanicsError> {
        let velocities = self.velocities();
        let accelerations: Vec<Expr> = self.coordinates.iter().map(|&q| q.ddot()).collect();
        let mut parts = vec![
            ("kinetic energy", self.kinetic_energy),
            ("potential energy", self.potential_energy),
            ("dissipation function", self.dissipation),
        ];
        parts.extend(
            self.generalized_forces
                .iter()
                .map(|&force| ("generalized force", force)),
        );
        for (what, part) in parts {
            if let Some(q) = self.coordinates.iter().find(|q| part.has(q.ddot())) {
                return Err(MechanicsError::AccelerationInModel {
                    what,
                    coordinate: q.to_input(),
                });
            }
        }
        let mut residuals = Vec::with_capacity(self.coordinates.len());
        for (index, (&q, &q_dot)) in self.coordinates.iter().zip(&velocities).enumerate() {
            let momentum = lagrangian.diff(q_dot)?;
            let residual = dt(momentum)?
                .try_sub(lagrangian.diff(q)?)?
                .try_add(self.dissipation.diff(q_dot)?)?
                .try_sub(self.generalized_forces[index])?;
            let residual = trig_normal_form(residual)?;
            let residual = if self.prescribed.is_empty() {
                residual
            } else {
                trig_normal_form(residual.subs_many(&self.prescribed)?)?
            };
            residuals.push(residual);
        }
        let n = self.coordinates.len();
        let mut mass_rows = Vec::with_capacity(n);
        let mut remaining = Vec::with_capacity(n);
        for (equation, &residual) in residuals.iter().enumerate() {
            // Fast path: one walk over the terms instead of n derivatives and a substitution;
            // the parts of a normal-form residual are in the normal form already (see
            // `split_linear_in_accelerations`), so the result is the same.
            if let Some((coefficients, negated_rest)) =
                crate::elimination::split_linear_in_accelerations(residual, &accelerations)
            {
                mass_rows.push(coefficients);
                remaining.push(negated_rest);
                continue;
            }
            match linear_parts(residual, &accelerations)? {
                Ok((row, negated_rest)) => {
                    mass_rows.push(row);
                    remaining.push(negated_rest);
                }
                Err(index) => {
                    return Err(MechanicsError::NotLinearInAccelerations {
                        equation: equation + 1,
                        coordinate: self.coordinates[index].to_input(),
                    });
                }
            }
        }
        Ok(EquationsOfMotion {
            mass_matrix: Matrix::try_from_rows(mass_rows)?,
            remaining_terms: Matrix::column(remaining),
        })
    }

    /// The same derivation as `derive` on [`TrigPolynomial`]s: the residuals are built by
    /// differentiating term by term and split into `M` and `f`, and only the results become
    /// expressions. Since both work in the one trig normal form, the results are the same
    /// expressions. `None` when an energy, the dissipation, a force or a prescribed motion
    /// has a part the polynomials cannot hold, or a residual is not linear in the
    /// accelerations, or a part depends on an acceleration (the expression path then reports
    /// it).
    fn derive_by_polynomials(&self) -> Result<Option<EquationsOfMotion>, MechanicsError> {
        let mut table = TrigKernelTable::new();
        // T and V one by one, so that the acceleration check below sees both even where a
        // term of theirs cancels in T − V.
        let (Some(kinetic), Some(potential)) = (
            table.polynomial_of(self.kinetic_energy),
            table.polynomial_of(self.potential_energy),
        ) else {
            return Ok(None);
        };
        let lagrangian = kinetic.minus(&potential);
        let Some(dissipation) = table.polynomial_of(self.dissipation) else {
            return Ok(None);
        };
        let mut forces = Vec::with_capacity(self.generalized_forces.len());
        for &force in &self.generalized_forces {
            let Some(force) = table.polynomial_of(force) else {
                return Ok(None);
            };
            forces.push(force);
        }
        // The table holds only the kernels of what was converted, so an acceleration kernel
        // in it means a model part depends on an acceleration: the expression path names it.
        if self.coordinates.iter().any(|&q| table.has_atom(q.ddot())) {
            return Ok(None);
        }
        let mut prescribed = Vec::with_capacity(self.prescribed.len());
        for &(motion, value) in &self.prescribed {
            let (Some(motion), Some(value)) = (table.atom_id(motion), table.polynomial_of(value))
            else {
                return Ok(None);
            };
            prescribed.push((motion, value));
        }
        let mut ids = |expressions: Vec<Expr>| -> Option<Vec<TrigKernelId>> {
            expressions.into_iter().map(|e| table.atom_id(e)).collect()
        };
        let (Some(coordinates), Some(velocities), Some(accelerations)) = (
            ids(self.coordinates.clone()),
            ids(self.velocities()),
            ids(self.coordinates.iter().map(|&q| q.ddot()).collect()),
        ) else {
            return Ok(None);
        };
        let n = coordinates.len();
        let mut mass_rows = Vec::with_capacity(n);
        let mut remaining = Vec::with_capacity(n);
        for index in 0..n {
            let momentum = table.derivative(&lagrangian, velocities[index]);
            let mut residual = table
                .time_derivative(&momentum)
                .minus(&table.derivative(&lagrangian, coordinates[index]))
                .plus(&table.derivative(&dissipation, velocities[index]))
                .minus(&forces[index]);
            if !prescribed.is_empty() {
                let Some(substituted) = table.substitute(&residual, &prescribed) else {
                    return Ok(None);
                };
                residual = substituted;
            }
            let mut row = vec![TrigPolynomial::zero(); n];
            let mut rest = TrigPolynomial::zero();
            for (monomial, coefficient) in residual.terms() {
                let mut found = accelerations.iter().enumerate().filter_map(|(j, &a)| {
                    let exponent = monomial.exponent_of(a);
                    (exponent != 0).then_some((j, a, exponent))
                });
                match (found.next(), found.next()) {
                    (None, _) => rest.add_term(monomial.clone(), -coefficient),
                    (Some((j, a, 1)), None) => {
                        row[j].add_term(monomial.without(a), coefficient.clone())
                    }
                    _ => return Ok(None),
                }
            }
            if table.overflowed() {
                return Ok(None);
            }
            mass_rows.push(
                row.iter()
                    .map(|entry| table.to_expr(entry))
                    .collect::<Result<Vec<_>, _>>()?,
            );
            remaining.push(table.to_expr(&rest)?);
        }
        Ok(Some(EquationsOfMotion {
            mass_matrix: Matrix::try_from_rows(mass_rows)?,
            remaining_terms: Matrix::column(remaining),
        }))
    }

    /// The standard form `q̈ = adj(M)·f / det M` (Cramer's rule; see the module documentation).
    /// The adjugate's entries are cofactors, determinants of minors of `M`; all results are in
    /// the trig normal form. Determinant and cofactors come from one memoised Laplace
    /// expansion over the minors of `M`, reduced to the normal form at every step. An error
    /// if `det M` is identically zero.
    ///
    /// The engine's `linsolve` gives the same quotients for a symbolic `M`; this function keeps
    /// the numerators and the one denominator apart, and skips `linsolve`'s rank elimination.
    /// The expanded numerators grow quickly with the number of coordinates (the pendulum on a
    /// cart: 514 terms for 3 coordinates, 8 390 for 4, 126 528 for 5, which takes about 30 s in
    /// a debug build): beyond the double pendulum, keep `M(q)·q̈ = f` ([`LagrangeModel::state_space`],
    /// [`StateSpaceModel::eval_rhs`]) and linearise without inverting `M(q)`, or use
    /// [`LagrangeModel::accelerations_factored`] (unexpanded, O(n³) operations) to evaluate or
    /// compile the accelerations.
    pub fn accelerations(&self) -> Result<Accelerations, MechanicsError> {
        let derived = self.equations_of_motion()?;
        let (numerators, determinant) = cramer(
            &derived.mass_matrix,
            &derived.remaining_terms,
            "the standard form q̈ = M⁻¹·f",
        )?;
        Ok(Accelerations {
            coordinates: self.coordinates.clone(),
            numerators,
            determinant,
        })
    }

    /// The nonlinear state space (1.28) with `x = [qᵀ q̇ᵀ]ᵀ`, kept in the implicit form
    /// `M(q)·q̈ = f` (see [`StateSpaceModel::explicit_rhs`] for `ẋ = F(x, u)`).
    pub fn state_space(&self) -> Result<StateSpaceModel, MechanicsError> {
        let derived = self.equations_of_motion()?;
        let mut state = self.coordinates.clone();
        state.extend(self.velocities());
        Ok(StateSpaceModel {
            coordinates: self.coordinates.clone(),
            state,
            inputs: self.inputs.clone(),
            mass_matrix: derived.mass_matrix,
            remaining_terms: derived.remaining_terms,
            outputs: self.outputs.clone(),
        })
    }
}

/// `(adj(M)·f, det M)`, both in the trig normal form, or an error if `det M` is zero.
pub(crate) fn cramer(
    mass_matrix: &Matrix,
    right_hand_side: &Matrix,
    context: &'static str,
) -> Result<(Matrix, Expr), MechanicsError> {
    let (determinant, adjugate) = if mass_matrix.n_rows() <= MAX_LAPLACE_SIZE {
        mass_matrix.determinant_and_adjugate_by_minors(shared_trig_normal_form())?
    } else {
        (
            trig_normal_form(mass_matrix.det()?)?,
            mass_matrix.adjugate()?.map(shared_trig_normal_form())?,
        )
    };
    if determinant.is_zero() {
        return Err(MechanicsError::SingularMassMatrix { context });
    }
    let numerators = adjugate
        .try_mul(right_hand_side)?
        .map(shared_trig_normal_form())?;
    Ok((numerators, determinant))
}

/// The largest mass matrix whose adjugate comes from memoised minors in the trig normal form
/// (there are at most C(2n, n) of them, 184 756 for n = 10); larger ones take each cofactor's
/// Berkowitz determinant and reduce it afterwards.
const MAX_LAPLACE_SIZE: usize = 10;

/// The nonlinear state space `ẋ = F(x, u)`, `y = h(x, u)` with `x = [qᵀ q̇ᵀ]ᵀ` (1.28), held as
/// `M(q)·q̈ = f(q, q̇, u)` so that nothing is inverted until asked for.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StateSpaceModel {
    coordinates: Vec<Expr>,
    state: Vec<Expr>,
    inputs: Vec<Expr>,
    mass_matrix: Matrix,
    remaining_terms: Matrix,
    outputs: Vec<Expr>,
}

impl StateSpaceModel {
    /// The state `x = [q; q̇]`: coordinate values `q(t)`, then velocities `q̇(t)`.
    pub fn state(&self) -> &[Expr] {
        &self.state
    }

    /// The generalized coordinates `q`.
    pub fn coordinates(&self) -> &[Expr] {
        &self.coordinates
    }

    /// The inputs `u`.
    pub fn inputs(&self) -> &[Expr] {
        &self.inputs
    }

    /// `M(q)`.
    pub fn mass_matrix(&self) -> &Matrix {
        &self.mass_matrix
    }

    /// `f(q, q̇, u)`.
    pub fn remaining_terms(&self) -> &Matrix {
        &self.remaining_terms
    }

    /// The outputs `h(x, u)`.
    pub fn outputs(&self) -> &[Expr] {
        &self.outputs
    }

    /// The number of states, `2n`.
    pub fn n_states(&self) -> usize {
        self.state.len()
    }

    /// The model with `replacements` substituted in `M`, `f` and `h` — parameter values such
    /// as the sheet's Table 1.2. Replacing a state or an input is the caller's choice; the
    /// state and input lists are kept as they are.
    pub fn subs_many(
        &self,
        replacements: &[(Expr, Expr)],
    ) -> Result<StateSpaceModel, MechanicsError> {
        let outputs = self
            .outputs
            .iter()
            .map(|&output| Ok(trig_normal_form(output.subs_many(replacements)?)?))
            .collect::<Result<Vec<_>, MechanicsError>>()?;
        Ok(StateSpaceModel {
            coordinates: self.coordinates.clone(),
            state: self.state.clone(),
            inputs: self.inputs.clone(),
            mass_matrix: self
                .mass_matrix
                .subs_many(replacements)?
                .map(shared_trig_normal_form())?,
            remaining_terms: self
                .remaining_terms
                .subs_many(replacements)?
                .map(shared_trig_normal_form())?,
            outputs,
        })
    }

    /// `F(x, u) = [q̇; adj(M)·f / det M]` (2n×1) as expressions in the state and inputs.
    pub fn explicit_rhs(&self) -> Result<Matrix, MechanicsError> {
        let (numerators, determinant) = cramer(
            &self.mass_matrix,
            &self.remaining_terms,
            "the state space ẋ = F(x, u)",
        )?;
        let mut entries: Vec<Expr> = self.coordinates.iter().map(|&q| q.dot()).collect();
        for &numerator in numerators.entries() {
            entries.push(numerator.try_div(determinant)?);
        }
        Ok(Matrix::column(entries))
    }

    /// `F(x, u)` at numbers: `values` gives every state, input and parameter; `M·q̈ = f` is
    /// solved by the numeric crate's LU with partial pivoting ([`symlab_numeric::solve_mass_matrix`]).
    pub fn eval_rhs(&self, values: &HashMap<Expr, f64>) -> Result<Vec<f64>, MechanicsError> {
        let mass = self
            .mass_matrix
            .entries()
            .iter()
            .map(|entry| entry.eval_f64(values))
            .collect::<Result<Vec<_>, _>>()?;
        let forces = self
            .remaining_terms
            .entries()
            .iter()
            .map(|entry| entry.eval_f64(values))
            .collect::<Result<Vec<_>, _>>()?;
        let accelerations = symlab_numeric::solve_mass_matrix(&mass, &forces).map_err(|_| {
            MechanicsError::SingularMassMatrix {
                context: "the numeric right-hand side at the given state",
            }
        })?;
        let mut rhs = self
            .coordinates
            .iter()
            .map(|q| q.dot().eval_f64(values))
            .collect::<Result<Vec<_>, _>>()?;
        rhs.extend(accelerations);
        Ok(rhs)
    }

    /// The outputs `h(x, u)` at numbers (`values` as for [`StateSpaceModel::eval_rhs`]).
    pub fn eval_outputs(&self, values: &HashMap<Expr, f64>) -> Result<Vec<f64>, MechanicsError> {
        Ok(self
            .outputs
            .iter()
            .map(|output| output.eval_f64(values))
            .collect::<Result<Vec<_>, _>>()?)
    }
}

#[cfg(test)]
mod tests {
    /// The two derivations are independent implementations of the same equations in the same
    /// normal form, so they must give the same expressions, for every kind of pendulum model
    /// (force and acceleration drive, fixed cart, every link model and friction).
    /// Prescribed motion of a coordinate that occurs inside an angle cannot be substituted on
    /// polynomials (it would need the sine of its replacement), and several prescribed pairs
    /// are replaced at once, as `subs_many` does: both cases give the expression route's result.
    #[test]
    fn prescribed_motion_inside_angles_and_several_pairs_match_the_expression_route() {
        use symlab_cas::{coord, cos, rat, sym, time};
        let [phi, psi, y, z] = [coord("phi"), coord("psi"), coord("y"), coord("z")];
        let [m, l, r, g, omega, a, c] = ["m", "l", "r", "g", "Omega", "a", "c"].map(sym);
        // A pendulum on an arm that turns at the prescribed rate Ω.
        let kinetic = rat(1, 2) * m * l.pow(2) * phi.dot().pow(2)
            + m * l * r * psi.dot() * phi.dot() * cos(phi - psi);
        let turning = LagrangeModel::new(&[phi], kinetic, -m * g * l * cos(phi))
            .unwrap()
            .with_prescribed_motion(&[
                (psi, omega * time()),
                (psi.dot(), omega),
                (psi.ddot(), Expr::zero()),
            ]);
        // A mass dragged by a prescribed y, where ÿ is renamed z̈ and z̈ is the input a: at
        // once, ÿ becomes z̈ and stays so.
        let kinetic = rat(1, 2) * m * y.dot().pow(2) + c * y.dot() * coord("x").dot();
        let dragged = LagrangeModel::new(&[coord("x")], kinetic, Expr::zero())
            .unwrap()
            .with_prescribed_motion(&[(y.ddot(), z.ddot()), (z.ddot(), a)]);
        for model in [turning, dragged] {
            let lagrangian = model.lagrangian().unwrap();
            let by_expressions = model.derive_by_expressions(lagrangian).unwrap();
            if let Some(by_polynomials) = model.derive_by_polynomials().unwrap() {
                assert_eq!(by_polynomials, by_expressions);
            }
            assert_eq!(model.equations_of_motion().unwrap(), by_expressions);
        }
    }

    /// An acceleration in T that V cancels in T − V is still reported, as the expression
    /// route does.
    #[test]
    fn an_acceleration_cancelled_in_the_lagrangian_is_still_reported() {
        use symlab_cas::{coord, sym};
        let q = coord("q");
        let extra = sym("c") * q.ddot();
        let model = LagrangeModel::new(&[q], q.dot().pow(2) + extra, extra).unwrap();
        assert!(matches!(
            model.equations_of_motion(),
            Err(MechanicsError::AccelerationInModel { .. })
        ));
    }

    #[test]
    fn polynomial_and_expression_derivations_agree() {
        use crate::pendulum::{every_configuration, pendulum_on_cart};
        for config in every_configuration(3) {
            let model = pendulum_on_cart(&config).unwrap().model;
            let lagrangian = model.lagrangian().unwrap();
            let by_polynomials = model
                .derive_by_polynomials()
                .unwrap()
                .expect("the pendulum fits the polynomials");
            let by_expressions = model.derive_by_expressions(lagrangian).unwrap();
            assert_eq!(by_polynomials, by_expressions, "{config:?}");
        }
    }
    use super::*;
    use symlab_cas::{coord, cos, rat, sin, sym};

    fn pendulum() -> (LagrangeModel, [Expr; 5]) {
        let phi = coord("phi");
        let [m, l, g, k, torque] = [sym("m"), sym("l"), sym("g"), sym("k"), sym("M_T")];
        let model = LagrangeModel::new(
            &[phi],
            rat(1, 2) * m * l.pow(2) * phi.dot().pow(2),
            m * g * l * cos(phi),
        )
        .unwrap()
        .with_dissipation(rat(1, 2) * k * phi.dot().pow(2))
        .with_forces(&[torque])
        .unwrap()
        .with_inputs(&[torque])
        .unwrap();
        (model, [phi, m, l, g, k])
    }

    #[test]
    fn the_single_pendulum_has_the_textbook_equation() {
        let (model, [phi, m, l, g, k]) = pendulum();
        let torque = sym("M_T");
        // m l² φ̈ − m g l sin φ + k φ̇ = M_T (angle from the upward vertical).
        let equations = model.equations().unwrap();
        assert_eq!(
            equations,
            vec![eq(
                m * l.pow(2) * phi.ddot() - m * g * l * sin(phi) + k * phi.dot(),
                torque
            )]
        );
        let accelerations = model.accelerations().unwrap();
        assert_eq!(accelerations.determinant, m * l.pow(2));
        let rhs = model.state_space().unwrap().explicit_rhs().unwrap();
        let expected = (m * g * l * sin(phi) - k * phi.dot() + torque) / (m * l.pow(2));
        let numeric = model
            .state_space()
            .unwrap()
            .subs_many(&[(m, 2.into()), (l, 3.into())])
            .unwrap();
        assert_eq!(numeric.mass_matrix(), &Matrix::column([Expr::integer(18)]));
        assert_eq!(
            trig_normal_form((rhs[(1, 0)] - expected).expand().unwrap()).unwrap(),
            Expr::zero()
        );
    }

    #[test]
    fn bad_models_are_rejected_with_the_reason() {
        let [q, x] = [coord("q"), sym("x")];
        let cases: Vec<(&str, Result<LagrangeModel, MechanicsError>)> = vec![
            ("no coordinates", LagrangeModel::new(&[], x, x)),
            ("a symbol", LagrangeModel::new(&[x], x, x)),
            ("a velocity", LagrangeModel::new(&[q.dot()], x, x)),
            ("twice", LagrangeModel::new(&[q, q], x, x)),
            (
                "force count",
                LagrangeModel::new(&[q], x, x).and_then(|model| model.with_forces(&[x, x])),
            ),
        ];
        for (name, result) in cases {
            assert!(result.is_err(), "{name}");
        }
        let jerky = LagrangeModel::new(&[q], q.dot() * q.ddot(), Expr::zero()).unwrap();
        assert!(matches!(
            jerky.mass_matrix(),
            Err(MechanicsError::AccelerationInModel {
                what: "kinetic energy",
                ..
            })
        ));
    }

    /// The mass-matrix route (memoised minors in the trig normal form) and the Berkowitz
    /// cofactors agree, and `M·adj(M) = det(M)·I` once reduced.
    #[test]
    fn both_adjugates_agree_and_invert_up_to_the_determinant() {
        let [a, b, c] = [coord("q_1"), coord("q_2"), sym("c")];
        let matrix = symlab_cas::matrix![
            [1 + c, cos(a - b), sin(a)],
            [cos(a - b), 2 * c, 0],
            [sin(a), 0, c * cos(b).pow(2)]
        ];
        let (determinant, by_minors) = matrix
            .determinant_and_adjugate_by_minors(trig_normal_form)
            .unwrap();
        let by_berkowitz = matrix.adjugate().unwrap().map(trig_normal_form).unwrap();
        assert_eq!(by_minors.map(trig_normal_form).unwrap(), by_berkowitz);
        let product = (&matrix * &by_minors).map(trig_normal_form).unwrap();
        let scaled_identity = Matrix::identity(3).try_scale(determinant).unwrap();
        assert_eq!(product, scaled_identity);
    }
}
