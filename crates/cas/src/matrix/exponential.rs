//! The matrix exponential e^{At} in closed, real form.
//!
//! For a 2×2 matrix, Cayley–Hamilton gives e^{At} = c₀(t) I + c₁(t) A; with μ = tr A / 2 and
//! the discriminant Δ = μ² − det A of the characteristic polynomial (Moler & Van Loan,
//! "Nineteen Dubious Ways to Compute the Exponential of a Matrix", SIAM Review 45 (2003),
//! method 8 for n = 2):
//!
//! * Δ < 0, ν = √(−Δ): e^{At} = e^{μt} (cos(νt) I + sin(νt)/ν · (A − μI));
//! * Δ = 0:            e^{At} = e^{μt} (I + t (A − μI));
//! * Δ > 0, ν = √Δ:    e^{At} = e^{μt} (cosh(νt) I + sinh(νt)/ν · (A − μI)), with cosh and
//!   sinh written through exponentials.
//!
//! Larger matrices use the fundamental solutions of the characteristic polynomial p
//! (Moler & Van Loan, method 11, in real form): every entry of X(t) = e^{At} solves the scalar
//! equation p(d/dt) x = 0 (Cayley–Hamilton: p(d/dt) e^{At} = p(A) e^{At} = 0), so
//! X(t) = Σₗ φₗ(t) Cₗ with constant matrices Cₗ over the real fundamental system
//! φₗ ∈ {tᵏ e^{λt}} for a real eigenvalue λ of multiplicity m (k < m) and
//! {tᵏ e^{μt} cos νt, tᵏ e^{μt} sin νt} for a pair μ ± iν. The initial values
//! X⁽ⁱ⁾(0) = Aⁱ (i < n) give W·C = (I, A, …, A^{n−1}) with the confluent Vandermonde matrix
//! Wᵢₗ = φₗ⁽ⁱ⁾(0), which is invertible because the eigenvalues are proved distinct. Repeated
//! eigenvalues and Jordan blocks need no eigenvectors. Eigenvalues without a closed form
//! (an irreducible factor of degree ≥ 3), or whose distinctness or realness the assumptions
//! do not decide, are an error saying so.
//!
//! The sign of Δ, and the distinctness of eigenvalues, come from the symbols' assumptions.
//!
//! **Invariant:** the result is real: complex eigenvalues only ever appear as cos and sin.

use super::{Matrix, MatrixError};
use crate::expr::Expr;
use crate::integrate::complex_multiply;
use crate::ops::{cos, exp, sin, sqrt};
use crate::sign::{SignOutcome, sign_of};
use crate::verify::Verified;

impl Matrix {
    /// e^{At} for this square matrix A and the time variable `t`, confirmed as
    /// [`Matrix::expm_verified`] describes.
    pub fn expm(&self, t: Expr) -> Result<Matrix, MatrixError> {
        Ok(self.expm_verified(t)?.value)
    }

    /// e^{At} with the check it passed: d/dt e^{At} − A·e^{At} and e^{A·0} − I reduce to 0
    /// (or, where the rational normal form does not decide it, are 0 at sample points). A
    /// failure is [`MatrixError::Unverified`].
    ///
    /// ```
    /// use symlab_cas::{matrix, time};
    /// let exponential = matrix![[0, 1], [-1, 0]].expm_verified(time()).unwrap();
    /// assert_eq!(
    ///     exponential.check.to_string(),
    ///     "checked: d/dt e^{At} = A·e^{At} and e^{A·0} = I exactly"
    /// );
    /// ```
    pub fn expm_verified(&self, t: Expr) -> Result<Verified<Matrix>, MatrixError> {
        let exponential = self.expm_unverified(t)?;
        let check = crate::verify::check_matrix_exponential(self, &exponential, t)
            .map_err(super::eigen::unverified("expm"))?;
        Ok(Verified {
            value: exponential,
            check,
        })
    }

    /// e^{At}, unchecked.
    fn expm_unverified(&self, t: Expr) -> Result<Matrix, MatrixError> {
        if !self.is_square() {
            return Err(MatrixError::NotSquare {
                operation: "expm",
                shape: self.shape(),
            });
        }
        match self.n_rows() {
            1 => Ok(Matrix::from_rows(vec![vec![exp(self[(0, 0)] * t)]])),
            2 => self.expm_2x2(t),
            _ => self.expm_by_fundamental_solutions(t),
        }
    }

    fn expm_2x2(&self, t: Expr) -> Result<Matrix, MatrixError> {
        let half_trace = (self.trace()? / 2).expand()?;
        let discriminant = (half_trace.pow(2) - self.det()?).expand()?;
        let shifted = (self.clone() - Matrix::identity(2) * half_trace).expand()?;
        let envelope = exp(half_trace * t);
        let (diagonal_part, shifted_part) = match sign_of(discriminant) {
            SignOutcome::Negative => {
                let frequency = sqrt((-discriminant).expand()?);
                (cos(frequency * t), sin(frequency * t) / frequency)
            }
            SignOutcome::Zero => (Expr::from(1), t),
            SignOutcome::Positive => {
                let rate = sqrt(discriminant);
                let (grow, decay) = (exp(rate * t), exp(-rate * t));
                ((grow + decay) / 2, (grow - decay) / (2 * rate))
            }
            _ => {
                return Err(MatrixError::NoClosedForm {
                    operation: "expm",
                    reason: format!(
                        "whether the eigenvalues are real or complex depends on the sign of {}, which the assumptions do not decide; add assumptions or substitute values",
                        discriminant.to_plain()
                    ),
                });
            }
        };
        let result = (Matrix::identity(2) * diagonal_part + shifted * shifted_part) * envelope;
        Ok(result)
    }

    fn expm_by_fundamental_solutions(&self, t: Expr) -> Result<Matrix, MatrixError> {
        use crate::solve::RootValue;
        let no_closed_form = |reason: String| MatrixError::NoClosedForm {
            operation: "expm",
            reason,
        };
        let n = self.n_rows();
        let eigenvalues = self.eig()?;
        // (real part, imaginary part or None) of each distinct eigenvalue, checked distinct,
        // with its multiplicity.
        let mut nodes: Vec<((Expr, Option<Expr>), u32)> = Vec::new();
        for eigenvalue in &eigenvalues {
            let node = match &eigenvalue.value {
                RootValue::Exact(value) if crate::sign::is_real(*value) => (*value, None),
                RootValue::Exact(value) => {
                    return Err(no_closed_form(format!(
                        "whether the eigenvalue {} is real or complex is not decided by the assumptions; add assumptions or substitute values",
                        value.to_plain()
                    )));
                }
                RootValue::ConjugatePair {
                    real_part,
                    imaginary_part,
                } => (*real_part, Some(*imaginary_part)),
                RootValue::Numeric { .. } => {
                    return Err(no_closed_form(
                        "the characteristic polynomial has a factor of degree 3 or more whose roots have no closed form here, so e^{At} has none; substitute numbers and use a numeric method".to_string(),
                    ));
                }
            };
            let mut merged = false;
            for (earlier, multiplicity) in &mut nodes {
                match compare_eigenvalues(earlier, &node)? {
                    Some(true) => {}
                    Some(false) => {
                        // The same eigenvalue written twice (from two diagonal blocks).
                        *multiplicity += eigenvalue.multiplicity;
                        merged = true;
                        break;
                    }
                    None => {
                        return Err(no_closed_form(format!(
                            "whether the eigenvalues {} and {} are equal depends on values the assumptions do not decide; add assumptions or substitute values",
                            describe(earlier),
                            describe(&node)
                        )));
                    }
                }
            }
            if !merged {
                nodes.push((node, eigenvalue.multiplicity));
            }
        }
        let mut basis = Vec::new();
        for (node, multiplicity) in nodes {
            for power in 0..multiplicity {
                match node.1 {
                    None => basis.push(FundamentalSolution {
                        power,
                        rate: node.0,
                        oscillation: None,
                    }),
                    Some(nu) => {
                        for is_sine in [false, true] {
                            basis.push(FundamentalSolution {
                                power,
                                rate: node.0,
                                oscillation: Some((nu, is_sine)),
                            });
                        }
                    }
                }
            }
        }
        if basis.len() != n {
            return Err(no_closed_form(format!(
                "the eigenvalues found account for {} of the {n} dimensions",
                basis.len()
            )));
        }
        let mut rows = Vec::with_capacity(n);
        for order in 0..n {
            let order = u32::try_from(order).unwrap_or(u32::MAX);
            let row = basis
                .iter()
                .map(|solution| solution.derivative_at_zero(order))
                .collect::<Result<Vec<_>, _>>()?;
            rows.push(row);
        }
        let initial_values = Matrix::try_from_rows(rows)?.inv()?;
        let mut powers = vec![Matrix::identity(n)];
        for _ in 1..n {
            let next = powers[powers.len() - 1].try_mul(self)?.expand()?;
            powers.push(next);
        }
        let mut result = Matrix::zeros(n, n);
        for (index, solution) in basis.iter().enumerate() {
            let mut coefficient = Matrix::zeros(n, n);
            for (order, power) in powers.iter().enumerate() {
                let weight = initial_values[(index, order)];
                if !weight.is_zero() {
                    coefficient = coefficient.try_add(&power.try_scale(weight)?)?;
                }
            }
            let coefficient = coefficient.map(crate::simplify::simplify)?;
            if coefficient.is_zero() {
                continue;
            }
            result = result.try_add(&coefficient.try_scale(solution.value(t)?)?)?;
        }
        // Not expanded: each entry stays a sum of coefficient × fundamental solution.
        Ok(result)
    }
}

/// One function tᵏ e^{μt}·f(νt) of the real fundamental system, f = cos, sin or 1.
struct FundamentalSolution {
    power: u32,
    rate: Expr,
    /// `None` for a real eigenvalue; `Some((ν, is_sine))` for a conjugate pair μ ± iν.
    oscillation: Option<(Expr, bool)>,
}

impl FundamentalSolution {
    /// φ⁽ⁱ⁾(0) = i!/(i−k)! · Re or Im of (μ + iν)^{i−k} (zero for i < k).
    fn derivative_at_zero(&self, order: u32) -> Result<Expr, MatrixError> {
        if order < self.power {
            return Ok(Expr::zero());
        }
        let falling_factorial = Expr::from(crate::number::falling_factorial(order, self.power));
        let frequency = self
            .oscillation
            .as_ref()
            .map_or(Expr::zero(), |(nu, _)| *nu);
        let mut power = (Expr::one(), Expr::zero());
        for _ in 0..order - self.power {
            power = complex_multiply(power, (self.rate, frequency))?;
        }
        let part = match self.oscillation {
            Some((_, true)) => power.1,
            _ => power.0,
        };
        Ok(falling_factorial.try_mul(part)?)
    }

    fn value(&self, t: Expr) -> Result<Expr, MatrixError> {
        let mut factors = vec![
            t.try_pow(Expr::integer(i64::from(self.power)))?,
            exp(self.rate.try_mul(t)?),
        ];
        if let Some((nu, is_sine)) = self.oscillation {
            let angle = nu.try_mul(t)?;
            factors.push(if is_sine { sin(angle) } else { cos(angle) });
        }
        Ok(crate::ops::try_product(&factors)?)
    }
}

/// Whether the two eigenvalues (real part, imaginary part) differ: `Some(true)` if they differ
/// for all allowed values, `Some(false)` if they are equal, `None` if the assumptions do not
/// decide it.
fn compare_eigenvalues(
    left: &(Expr, Option<Expr>),
    right: &(Expr, Option<Expr>),
) -> Result<Option<bool>, MatrixError> {
    let differ = |left: Expr, right: Expr| -> Result<Option<bool>, MatrixError> {
        Ok(
            match sign_of(crate::simplify::simplify(left.try_sub(right)?)?) {
                SignOutcome::Positive | SignOutcome::Negative => Some(true),
                SignOutcome::Zero => Some(false),
                _ => None,
            },
        )
    };
    match (left.1, right.1) {
        (None, None) => differ(left.0, right.0),
        (Some(left_nu), Some(right_nu)) => {
            match (differ(left.0, right.0)?, differ(left_nu, right_nu)?) {
                (Some(true), _) | (_, Some(true)) => Ok(Some(true)),
                (Some(false), Some(false)) => Ok(Some(false)),
                _ => Ok(None),
            }
        }
        // A real eigenvalue never equals a member of a pair (whose imaginary part is positive).
        _ => Ok(Some(true)),
    }
}

fn describe(node: &(Expr, Option<Expr>)) -> String {
    match node.1 {
        None => node.0.to_plain(),
        Some(nu) => format!("{} ± i·{}", node.0.to_plain(), nu.to_plain()),
    }
}

#[cfg(test)]
mod tests {
    use crate::{Matrix, cos, diff, exp, in_open, matrix, positive, rat, sin, sym, time};

    /// d/dt e^{At} = A e^{At} and e^{A·0} = I: the defining properties, checked entrywise.
    fn assert_is_exponential(a: &Matrix, exponential: &Matrix) {
        let t = time();
        let n = a.n_rows();
        let derivative = exponential.map(|entry| diff(entry, t)).unwrap();
        let difference = (derivative - a.clone() * exponential.clone())
            .expand()
            .unwrap();
        for entry in difference.entries() {
            assert!(
                entry.expand().unwrap().is_zero() || entry.is_zero_numerically(),
                "d/dt e^(At) − A e^(At) has entry {}",
                entry.to_plain()
            );
        }
        let at_zero = exponential.subs(t, 0).unwrap().expand().unwrap();
        assert_eq!(at_zero, Matrix::identity(n));
    }

    #[test]
    fn the_lab_state_matrix_gives_a_damped_rotation() {
        // ẋ₁ = x₂, ẋ₂ = −8x₁ − 4αx₂ (from ½ÿ + 2αẏ + 4y = γ): eigenvalues −2α ± i·2√(2 − α²).
        let alpha = sym("alpha").assume(in_open(0, 1));
        let a = matrix![[0, 1], [-8, -4 * alpha]];
        let t = time();
        let exponential = a.expm(t).unwrap();
        assert_is_exponential(&a, &exponential);
        // By hand: the (1,1) entry is e^{−2αt}(cos νt + 2α/ν · sin νt) with ν = 2√(2 − α²).
        let (alpha_value, time_value) = (4.0 / 7.0, 1.3);
        let nu = 2.0 * (2.0f64 - alpha_value * alpha_value).sqrt();
        let expected = (-2.0 * alpha_value * time_value).exp()
            * ((nu * time_value).cos() + 2.0 * alpha_value / nu * (nu * time_value).sin());
        let values = std::collections::HashMap::from([(alpha, alpha_value), (t, time_value)]);
        let got = exponential[(0, 0)].eval_f64(&values).unwrap();
        assert!((got - expected).abs() < 1e-12, "{got} vs {expected}");
    }

    #[test]
    fn real_and_repeated_eigenvalues_and_larger_matrices() {
        let t = time();
        // Distinct real eigenvalues −1 and −2.
        let a = matrix![[0, 1], [-2, -3]];
        assert_is_exponential(&a, &a.expm(t).unwrap());
        // A Jordan block: e^{At} = e^{−t}[[1, t], [0, 1]] (by hand).
        let jordan = matrix![[-1, 1], [0, -1]];
        let exponential = jordan.expm(t).unwrap();
        assert_eq!(
            exponential.expand().unwrap(),
            matrix![[exp(-t), t * exp(-t)], [0, exp(-t)]]
        );
        // A rotation generator: e^{At} = [[cos t, sin t], [−sin t, cos t]].
        let rotation = matrix![[0, 1], [-1, 0]];
        assert_eq!(
            rotation.expm(t).unwrap().expand().unwrap(),
            matrix![[cos(t), sin(t)], [-sin(t), cos(t)]]
        );
        // Diagonalisable 3×3 with eigenvalues 1, 2, 3.
        let triangular = matrix![[1, 1, 0], [0, 2, 1], [0, 0, 3]];
        assert_is_exponential(&triangular, &triangular.expm(t).unwrap());
    }

    /// Compares `ours` with the hand-derived `expected` entry by entry at a few times (and the
    /// given parameter values), to a relative 10⁻¹⁰.
    fn assert_entries_match(
        ours: &Matrix,
        expected: &Matrix,
        parameters: &[(crate::Expr, f64)],
        name: &str,
    ) {
        let t = time();
        for time_value in [0.35, 1.2, 2.75] {
            let mut values: std::collections::HashMap<crate::Expr, f64> =
                parameters.iter().copied().collect();
            values.insert(t, time_value);
            for row in 0..ours.n_rows() {
                for col in 0..ours.n_cols() {
                    let got = ours[(row, col)].eval_f64(&values).unwrap();
                    let want = expected[(row, col)].eval_f64(&values).unwrap();
                    assert!(
                        (got - want).abs() <= 1e-10 * want.abs().max(1.0),
                        "{name}: entry ({row}, {col}) at t = {time_value} is {got}, by hand {want}"
                    );
                }
            }
        }
    }

    /// e^{At} of the companion matrix of p from its first row: row k + 1 of e^{At} is the
    /// derivative of row k (row k of A is the unit row e_{k+1}, and d/dt e^{At} = A·e^{At}).
    fn companion_exponential(first_row: Vec<crate::Expr>) -> Matrix {
        let t = time();
        let mut rows = vec![first_row];
        while rows.len() < rows[0].len() {
            let next = rows
                .last()
                .unwrap()
                .iter()
                .map(|entry| diff(*entry, t).unwrap())
                .collect();
            rows.push(next);
        }
        Matrix::from_rows(rows)
    }

    #[test]
    fn larger_matrices_with_complex_and_repeated_eigenvalues() {
        let t = time();
        // For a companion matrix with p(s) = s³ + a₂s² + a₁s + a₀ the first row of
        // (sI − A)⁻¹ is (s² + a₂s + a₁, s + a₂, 1)/p(s); its inverse transforms, by partial
        // fractions, give the first row of e^{At}.
        //
        // p = (s + 1)(s² + 2s + 5), −1 and −1 ± 2i:
        // 1/p = (1/4)/(s + 1) − (1/4)(s + 1)/((s + 1)² + 4) → e^{−t}(1 − cos 2t)/4;
        // (s + 3)/p = (1/2)/(s + 1) + (−(s + 1)/2 + 1)/((s + 1)² + 4)
        //   → e^{−t}(1 − cos 2t + sin 2t)/2;
        // (s² + 3s + 7)/p = (5/4)/(s + 1) + (−(s + 1)/4 + 1)/((s + 1)² + 4)
        //   → e^{−t}(5 − cos 2t + 2 sin 2t)/4.
        let pair = matrix![[0, 1, 0], [0, 0, 1], [-5, -7, -3]];
        let decay = exp(-t);
        let expected = companion_exponential(vec![
            decay * (5 - cos(2 * t) + 2 * sin(2 * t)) / 4,
            decay * (1 - cos(2 * t) + sin(2 * t)) / 2,
            decay * (1 - cos(2 * t)) / 4,
        ]);
        assert_entries_match(&pair.expm(t).unwrap(), &expected, &[], "pole and pair");
        // p = (s + 1)²(s + 2), defective: with A/(s + 2) + B/(s + 1) + C/(s + 1)²,
        // 1/p: A = 1, C = 1, B = −1; (s + 4)/p: A = 2, C = 3, B = −2;
        // (s² + 4s + 5)/p: A = 1, C = 2, B = 0.
        let defective = matrix![[0, 1, 0], [0, 0, 1], [-2, -5, -4]];
        let expected = companion_exponential(vec![
            exp(-2 * t) + 2 * t * exp(-t),
            2 * exp(-2 * t) - 2 * exp(-t) + 3 * t * exp(-t),
            exp(-2 * t) - exp(-t) + t * exp(-t),
        ]);
        assert_entries_match(&defective.expm(t).unwrap(), &expected, &[], "defective");
        // p = (s² + 1)² = s⁴ + 2s² + 1, first row of the resolvent (s³ + 2s, s² + 2, s, 1)/p:
        // L⁻¹{1/(s² + 1)²} = (sin t − t cos t)/2, L⁻¹{s/(s² + 1)²} = t sin t/2, so
        // (s² + 2)/p = 1/(s² + 1) + 1/p → (3 sin t − t cos t)/2 and
        // (s³ + 2s)/p = s/(s² + 1) + s/p → cos t + t sin t/2.
        let repeated_pair = matrix![[0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [-1, 0, -2, 0]];
        let expected = companion_exponential(vec![
            cos(t) + t * sin(t) / 2,
            (3 * sin(t) - t * cos(t)) / 2,
            t * sin(t) / 2,
            (sin(t) - t * cos(t)) / 2,
        ]);
        assert_entries_match(
            &repeated_pair.expm(t).unwrap(),
            &expected,
            &[],
            "repeated pair",
        );
        // Two coupled oscillators x₁″ = −2x₁ + x₃, x₃″ = x₁ − 2x₃ (state x₁, x₁′, x₃, x₃′):
        // u = x₁ + x₃ has u″ = −u and v = x₁ − x₃ has v″ = −3v. Column j is the state from
        // the j-th unit initial state: x₁ = (u + v)/2, x₃ = (u − v)/2 with u, v = cos or
        // sin/ω of their frequency.
        let oscillators = matrix![[0, 1, 0, 0], [-2, 0, 1, 0], [0, 0, 0, 1], [1, 0, -2, 0]];
        let root_three = crate::ops::sqrt(3);
        let (c1, s1) = (cos(t), sin(t));
        let (c3, s3) = (cos(root_three * t), sin(root_three * t));
        let half = rat(1, 2);
        let expected = Matrix::from_rows(vec![
            vec![
                half * (c1 + c3),
                half * (s1 + s3 / root_three),
                half * (c1 - c3),
                half * (s1 - s3 / root_three),
            ],
            vec![
                half * (-s1 - root_three * s3),
                half * (c1 + c3),
                half * (-s1 + root_three * s3),
                half * (c1 - c3),
            ],
            vec![
                half * (c1 - c3),
                half * (s1 - s3 / root_three),
                half * (c1 + c3),
                half * (s1 + s3 / root_three),
            ],
            vec![
                half * (-s1 + root_three * s3),
                half * (c1 - c3),
                half * (-s1 - root_three * s3),
                half * (c1 + c3),
            ],
        ]);
        assert_entries_match(&oscillators.expm(t).unwrap(), &expected, &[], "oscillators");
        // The all-ones J has J² = 3J, so e^{Jt} = I + J(e^{3t} − 1)/3: eigenvalues 0, 0, 3
        // with a two-dimensional eigenspace for 0.
        let ones = matrix![[1, 1, 1], [1, 1, 1], [1, 1, 1]];
        let grow = (exp(3 * t) - 1) / 3;
        let expected = matrix![
            [1 + grow, grow, grow],
            [grow, 1 + grow, grow],
            [grow, grow, 1 + grow]
        ];
        assert_entries_match(&ones.expm(t).unwrap(), &expected, &[], "ones");
        // A damped rotation with a positive rate a and frequency w, driving a decay at rate b:
        // the top-left block is e^{−at}[[cos wt, sin wt], [−sin wt, cos wt]], and
        // x₃ = ∫₀ᵗ e^{−b(t−τ)} x₁(τ) dτ; with c = b − a, ∫₀ᵗ e^{cτ}cos wτ dτ =
        // (e^{ct}(c cos wt + w sin wt) − c)/(c² + w²) and ∫₀ᵗ e^{cτ}sin wτ dτ =
        // (e^{ct}(c sin wt − w cos wt) + w)/(c² + w²).
        let (a, w, b) = (
            sym("a").assume(positive()),
            sym("w").assume(positive()),
            sym("b").assume(positive()),
        );
        let coupled = matrix![[-a, w, 0], [-w, -a, 0], [1, 0, -b]];
        let (c, envelope) = (b - a, exp(-a * t));
        let (cosine, sine) = (cos(w * t), sin(w * t));
        let norm = c.pow(2) + w.pow(2);
        let expected = Matrix::from_rows(vec![
            vec![envelope * cosine, envelope * sine, 0.into()],
            vec![-envelope * sine, envelope * cosine, 0.into()],
            vec![
                (envelope * (c * cosine + w * sine) - c * exp(-b * t)) / norm,
                (envelope * (c * sine - w * cosine) + w * exp(-b * t)) / norm,
                exp(-b * t),
            ],
        ]);
        assert_entries_match(
            &coupled.expm(t).unwrap(),
            &expected,
            &[(a, 0.7), (w, 1.3), (b, 0.4)],
            "rotation and decay",
        );
        // The lab's damped oscillator driving a first-order lag: −2α ± 2i√(2 − α²) and −1.
        let alpha = sym("alpha").assume(in_open(0, 1));
        let driven = matrix![[0, 1, 0], [-8, -4 * alpha, 0], [1, 0, -1]];
        let exponential = driven.expm(t).unwrap();
        assert_is_exponential(&driven, &exponential);
        // By hand, the lag's response to the first state: x₃ = ∫₀ᵗ e^{−(t−τ)} x₁(τ) dτ with
        // x₁ = e^{At}₁₁, so at α = 1/2, t = 1 it is a convolution computed here by Simpson's rule.
        let (alpha_value, time_value) = (0.5f64, 1.0f64);
        let nu = 2.0 * (2.0 - alpha_value * alpha_value).sqrt();
        let first = |tau: f64| {
            (-2.0 * alpha_value * tau).exp()
                * ((nu * tau).cos() + 2.0 * alpha_value / nu * (nu * tau).sin())
        };
        let steps = 2000;
        let h = time_value / f64::from(steps);
        let mut simpson = 0.0;
        for k in 0..=steps {
            let tau = f64::from(k) * h;
            let weight = if k == 0 || k == steps {
                1.0
            } else if k % 2 == 1 {
                4.0
            } else {
                2.0
            };
            simpson += weight * (-(time_value - tau)).exp() * first(tau);
        }
        simpson *= h / 3.0;
        let values = std::collections::HashMap::from([(alpha, alpha_value), (t, time_value)]);
        let got = exponential[(2, 0)].eval_f64(&values).unwrap();
        assert!((got - simpson).abs() < 1e-10, "{got} vs {simpson}");
    }

    #[test]
    fn jordan_blocks_and_block_rotations_by_hand() {
        let t = time();
        // e^{Jt} for a 3×3 Jordan block with eigenvalue λ: e^{λt}[[1, t, t²/2], [0, 1, t], [0, 0, 1]].
        let lambda = sym("lambda").assume(positive());
        let jordan = matrix![[lambda, 1, 0], [0, lambda, 1], [0, 0, lambda]];
        let envelope = exp(lambda * t);
        let expected = matrix![
            [envelope, t * envelope, t.pow(2) * envelope * rat(1, 2)],
            [0, envelope, t * envelope],
            [0, 0, envelope]
        ];
        assert_eq!(
            jordan.expm(t).unwrap().expand().unwrap(),
            expected.expand().unwrap()
        );
        // The nilpotent 4×4 shift: I + Nt + N²t²/2 + N³t³/6.
        let shift = matrix![[0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [0, 0, 0, 0]];
        let expected = matrix![
            [1, t, t.pow(2) * rat(1, 2), t.pow(3) * rat(1, 6)],
            [0, 1, t, t.pow(2) * rat(1, 2)],
            [0, 0, 1, t],
            [0, 0, 0, 1]
        ];
        assert_eq!(shift.expm(t).unwrap().expand().unwrap(), expected);
        // Two copies of one rotation generator: a repeated pair ±i without Jordan block.
        let twice = matrix![[0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 1], [0, 0, -1, 0]];
        let expected = matrix![
            [cos(t), sin(t), 0, 0],
            [-sin(t), cos(t), 0, 0],
            [0, 0, cos(t), sin(t)],
            [0, 0, -sin(t), cos(t)]
        ];
        assert_eq!(twice.expm(t).unwrap().expand().unwrap(), expected);
        // The same eigenvalue λ written differently in two blocks: λ and (λ² + λ)/(λ + 1).
        let written_twice = matrix![
            [lambda, 0, 0],
            [0, (lambda.pow(2) + lambda) / (lambda + 1), 1],
            [0, 0, 2 * lambda]
        ];
        assert_is_exponential(&written_twice, &written_twice.expm(t).unwrap());
        // Two independent rotation generators: rotations by t and by 2t.
        let rotations = matrix![[0, 1, 0, 0], [-1, 0, 0, 0], [0, 0, 0, 2], [0, 0, -2, 0]];
        let expected = matrix![
            [cos(t), sin(t), 0, 0],
            [-sin(t), cos(t), 0, 0],
            [0, 0, cos(2 * t), sin(2 * t)],
            [0, 0, -sin(2 * t), cos(2 * t)]
        ];
        assert_eq!(rotations.expm(t).unwrap().expand().unwrap(), expected);
    }

    #[test]
    fn eigenvalues_without_a_closed_form_or_undecided_are_errors() {
        let t = time();
        // s³ + s + 1 is irreducible over Q: its roots come out numeric.
        let cubic = matrix![[0, 1, 0], [0, 0, 1], [-1, -1, 0]];
        let error = cubic.expm(t).unwrap_err().to_string();
        assert!(error.contains("no closed form"), "{error}");
        // Whether a = b is not decided by a, b > 0.
        let (a, b) = (sym("a").assume(positive()), sym("b").assume(positive()));
        let diagonal = matrix![[a, 0, 0], [0, b, 0], [0, 0, 1]];
        let error = diagonal.expm(t).unwrap_err().to_string();
        assert!(error.contains("are equal depends"), "{error}");
    }

    #[test]
    fn an_undecided_discriminant_is_an_error_that_says_so() {
        let k = sym("k");
        let error = matrix![[0, 1], [k, 0]].expm(time()).unwrap_err();
        assert!(
            error.to_string().contains("depends on the sign of"),
            "{error}"
        );
    }
}
