//! Transfer functions from state-space models (`ss2tf`) and pole–zero maps (`pzmap`).
//!
//! **Invariant:** the transfer function is exact. The common denominator is det(sI − A) and
//! the numerator of the channel from input j to output i is
//! det(sI − A + b_j c_i) + (d_ij − 1)·det(sI − A), both characteristic polynomials by
//! Berkowitz's division-free algorithm; for one input and one output this is the matrix
//! determinant lemma det(sI − A + b c) = det(sI − A)·(1 + c (sI − A)⁻¹ b). Nothing is
//! cancelled unless asked for ([`TransferFunction::entry_cancelled`]), as in MATLAB.

use symlab_cas::{Expr, Matrix, StateSpace, cancel};
use symlab_numeric::{Complex, DMatrix};
use symlab_plot::PoleZeroPlot;

use super::{ControlError, ControlModel, check_channel};

/// A model's transfer matrix G(s) = N(s)/den(s) over one common denominator (MATLAB's
/// `[num, den] = ss2tf(A, B, C, D)`, for every input at once).
#[derive(Debug, Clone, PartialEq)]
pub struct TransferFunction {
    variable: Expr,
    n_outputs: usize,
    n_inputs: usize,
    /// The numerator coefficients of each channel, highest power first, row-major by
    /// (output, input).
    numerators: Vec<Vec<Expr>>,
    /// The coefficients `[1, c₁, …, cₙ]` of det(sI − A).
    denominator: Vec<Expr>,
}

/// The transfer matrix of `model` in the variable `s`: exact, symbolic where the model is.
///
/// ```
/// use symlab::prelude::*;
/// // ½ÿ + 2αẏ + 4y = γ as a model with input γ: G(s) = 2/(s² + 4αs + 8).
/// let alpha = sym("alpha");
/// let model = ss(
///     matrix![[0, 1], [-8, -4 * alpha]],
///     Matrix::column([0, 2]),
///     Matrix::row([1, 0]),
///     Matrix::zeros(1, 1),
/// )
/// .unwrap();
/// let s = sym("s");
/// let transfer = ss2tf(&model, s).unwrap();
/// assert_eq!(transfer.numerator(0, 0).unwrap(), Expr::from(2));
/// assert_eq!(transfer.denominator(), s.pow(2) + 4 * alpha * s + 8);
/// ```
pub fn ss2tf(model: &impl ControlModel, s: Expr) -> Result<TransferFunction, ControlError> {
    let model = model.state_space()?;
    let matrix_error = |source| ControlError::Matrix {
        operation: "ss2tf",
        source,
    };
    let denominator = model.a.charpoly_coefficients().map_err(matrix_error)?;
    let (n_outputs, n_inputs) = (model.c.n_rows(), model.b.n_cols());
    let mut numerators = Vec::with_capacity(n_outputs * n_inputs);
    for output in 0..n_outputs {
        for input in 0..n_inputs {
            numerators.push(channel_numerator(&model, output, input, &denominator)?);
        }
    }
    Ok(TransferFunction {
        variable: s,
        n_outputs,
        n_inputs,
        numerators,
        denominator,
    })
}

/// The numerator coefficients of one channel, highest power of s first (n + 1 of them).
fn channel_numerator(
    model: &StateSpace,
    output: usize,
    input: usize,
    denominator: &[Expr],
) -> Result<Vec<Expr>, ControlError> {
    let matrix_error = |source| ControlError::Matrix {
        operation: "ss2tf",
        source,
    };
    let n = model.n_states();
    let b_column = Matrix::from_fn(n, 1, |row, _| model.b[(row, input)]);
    let c_row = Matrix::from_fn(1, n, |_, col| model.c[(output, col)]);
    let coupling = b_column.try_mul(&c_row).map_err(matrix_error)?;
    let closed = model.a.try_sub(&coupling).map_err(matrix_error)?;
    let closed_polynomial = closed.charpoly_coefficients().map_err(matrix_error)?;
    let feedthrough_minus_one = model.d[(output, input)] - 1;
    closed_polynomial
        .iter()
        .zip(denominator)
        .map(|(&closed, &open)| {
            (closed + feedthrough_minus_one * open)
                .expand()
                .map_err(|source| ControlError::Matrix {
                    operation: "ss2tf",
                    source: source.into(),
                })
        })
        .collect()
}

impl TransferFunction {
    /// The number of outputs (rows of G).
    pub fn n_outputs(&self) -> usize {
        self.n_outputs
    }

    /// The number of inputs (columns of G).
    pub fn n_inputs(&self) -> usize {
        self.n_inputs
    }

    /// The variable s.
    pub fn variable(&self) -> Expr {
        self.variable
    }

    /// The common denominator det(sI − A), expanded.
    pub fn denominator(&self) -> Expr {
        polynomial(&self.denominator, self.variable)
    }

    /// The coefficients of the denominator, highest power first (MATLAB's `den`).
    pub fn denominator_coefficients(&self) -> &[Expr] {
        &self.denominator
    }

    /// The numerator of the channel from `input` to `output` (counting from 0), expanded.
    pub fn numerator(&self, output: usize, input: usize) -> Result<Expr, ControlError> {
        Ok(polynomial(
            self.numerator_coefficients(output, input)?,
            self.variable,
        ))
    }

    /// The numerator coefficients of a channel, highest power first, with as many entries as
    /// the denominator (MATLAB's row of `num`; leading zeros kept).
    pub fn numerator_coefficients(
        &self,
        output: usize,
        input: usize,
    ) -> Result<&[Expr], ControlError> {
        if output >= self.n_outputs || input >= self.n_inputs {
            return Err(ControlError::NoSuchChannel {
                operation: "ss2tf",
                output,
                input,
                n_outputs: self.n_outputs,
                n_inputs: self.n_inputs,
            });
        }
        Ok(&self.numerators[output * self.n_inputs + input])
    }

    /// The channel's transfer function numerator/denominator, uncancelled.
    pub fn entry(&self, output: usize, input: usize) -> Result<Expr, ControlError> {
        Ok(self.numerator(output, input)? / self.denominator())
    }

    /// The channel's transfer function with common factors of numerator and denominator
    /// cancelled (the poles a channel does not see, such as an unobservable integrator).
    pub fn entry_cancelled(&self, output: usize, input: usize) -> Result<Expr, ControlError> {
        cancel(self.entry(output, input)?).map_err(|source| ControlError::Simplify {
            operation: "ss2tf (cancelling the common factors)",
            source,
        })
    }

    /// The whole transfer matrix G(s), entry by entry uncancelled.
    pub fn matrix(&self) -> Result<Matrix, ControlError> {
        let mut rows = Vec::with_capacity(self.n_outputs);
        for output in 0..self.n_outputs {
            let row = (0..self.n_inputs)
                .map(|input| self.entry(output, input))
                .collect::<Result<Vec<_>, _>>()?;
            rows.push(row);
        }
        Ok(Matrix::from_rows(rows))
    }
}

/// Σ `coefficients[k]`·s^(degree − k), expanded.
fn polynomial(coefficients: &[Expr], s: Expr) -> Expr {
    let degree = coefficients.len().saturating_sub(1);
    let mut sum = Expr::from(0);
    for (index, &coefficient) in coefficients.iter().enumerate() {
        sum = sum + coefficient * s.pow((degree - index) as i64);
    }
    sum.expand().unwrap_or(sum)
}

/// The poles and zeros of a model (MATLAB's `[p, z] = pzmap(sys)`), as complex numbers
/// sorted by real part and then imaginary part.
#[derive(Debug, Clone, PartialEq)]
pub struct PoleZeroMap {
    /// The eigenvalues of A.
    pub poles: Vec<Complex<f64>>,
    /// The zeros of the channel's numerator (empty for a model with several inputs or outputs
    /// unless a channel was chosen with [`pzmap_channel`]).
    pub zeros: Vec<Complex<f64>>,
    /// The channel (output, input) whose zeros are shown, if any.
    pub channel: Option<(usize, usize)>,
}

/// The poles of a model with numeric matrices and, if it has one input and one output, its
/// zeros. For a model with several inputs or outputs the zeros depend on the channel: use
/// [`pzmap_channel`].
///
/// ```
/// use symlab::prelude::*;
/// // ẍ = −x − 2ẋ + u with y = x + ẋ: G(s) = (s + 1)/(s² + 2s + 1), a zero at −1.
/// let model = ss(matrix![[0, 1], [-1, -2]], Matrix::column([0, 1]), Matrix::row([1, 1]),
///     Matrix::zeros(1, 1)).unwrap();
/// let map = pzmap(&model).unwrap();
/// assert_eq!(map.zeros.len(), 1);
/// assert!((map.zeros[0].re + 1.0).abs() < 1e-12);
/// ```
pub fn pzmap(model: &impl ControlModel) -> Result<PoleZeroMap, ControlError> {
    let model = model.state_space()?;
    let poles = poles(&model)?;
    if model.c.n_rows() == 1 && model.b.n_cols() == 1 {
        let zeros = zeros(&model, 0, 0)?;
        Ok(PoleZeroMap {
            poles,
            zeros,
            channel: Some((0, 0)),
        })
    } else {
        Ok(PoleZeroMap {
            poles,
            zeros: Vec::new(),
            channel: None,
        })
    }
}

/// The poles of a model and the zeros of its channel from `input` to `output` (counting
/// from 0).
pub fn pzmap_channel(
    model: &impl ControlModel,
    output: usize,
    input: usize,
) -> Result<PoleZeroMap, ControlError> {
    let model = model.state_space()?;
    check_channel(&model, "pzmap", output, input)?;
    Ok(PoleZeroMap {
        poles: poles(&model)?,
        zeros: zeros(&model, output, input)?,
        channel: Some((output, input)),
    })
}

impl PoleZeroMap {
    /// The map as a figure: poles ×, zeros ○, the stable and unstable half-planes shaded.
    pub fn plot(&self) -> PoleZeroPlot {
        let points =
            |values: &[Complex<f64>]| values.iter().map(|value| (value.re, value.im)).collect();
        let poles: Vec<(f64, f64)> = points(&self.poles);
        let zeros: Vec<(f64, f64)> = points(&self.zeros);
        PoleZeroPlot::new().poles(&poles).zeros(&zeros)
    }

    /// Whether every pole lies in the open left half-plane, with `tolerance` for rounding.
    pub fn is_stable(&self, tolerance: f64) -> bool {
        self.poles.iter().all(|pole| pole.re < -tolerance)
    }
}

/// The eigenvalues of A, sorted.
fn poles(model: &StateSpace) -> Result<Vec<Complex<f64>>, ControlError> {
    symlab_numeric::eigenvalues_numeric(&model.a).map_err(|source| ControlError::Numeric {
        operation: "pzmap (the poles, eigenvalues of A)",
        source,
    })
}

/// The roots of one channel's exact numerator, from its coefficients in f64: leading
/// coefficients that vanish (exactly, or below 1e-12 of the largest for a model with float
/// entries) are dropped, the rest are the eigenvalues of the companion matrix.
fn zeros(
    model: &StateSpace,
    output: usize,
    input: usize,
) -> Result<Vec<Complex<f64>>, ControlError> {
    let s = symlab_cas::sym("s_ss2tf");
    let transfer = ss2tf(model, s)?;
    let numeric = |source| ControlError::Numeric {
        operation: "pzmap (the zeros, roots of the numerator)",
        source,
    };
    let row = Matrix::from_rows(vec![
        transfer.numerator_coefficients(output, input)?.to_vec(),
    ]);
    let values = symlab_numeric::to_nalgebra(&row).map_err(numeric)?;
    let coefficients: Vec<f64> = values.iter().copied().collect();
    let largest = coefficients
        .iter()
        .fold(0.0_f64, |max, value| max.max(value.abs()));
    let Some(first) = coefficients
        .iter()
        .position(|value| value.abs() > 1e-12 * largest)
    else {
        return Ok(Vec::new());
    };
    let kept = &coefficients[first..];
    let degree = kept.len() - 1;
    if degree == 0 {
        return Ok(Vec::new());
    }
    let companion = DMatrix::from_fn(degree, degree, |row, col| {
        if row == 0 {
            -kept[col + 1] / kept[0]
        } else if row == col + 1 {
            1.0
        } else {
            0.0
        }
    });
    let mut roots: Vec<Complex<f64>> = companion.complex_eigenvalues().iter().copied().collect();
    roots.sort_by(|left, right| {
        left.re
            .total_cmp(&right.re)
            .then(left.im.total_cmp(&right.im))
    });
    Ok(roots)
}

#[cfg(test)]
mod tests {
    use super::*;
    use symlab_cas::{matrix, rat, sym};

    #[test]
    fn a_two_input_two_output_model_matches_the_resolvent_by_hand() {
        // A = [[−1, 1], [0, −2]], B = I, C = [[1, 0], [1, 1]], D = [[0, 0], [0, 1]]:
        // (sI − A)⁻¹ = [[1/(s+1), 1/((s+1)(s+2))], [0, 1/(s+2)]] by back substitution, so
        // with den = (s+1)(s+2) = s² + 3s + 2 the numerators are C·adj·B + D·den:
        // [[s + 2, 1], [s + 2, s + 1 + 1 + s² + 3s + 2]] = [[s + 2, 1], [s + 2, s² + 4s + 4]].
        let model = StateSpace::new(
            matrix![[-1, 1], [0, -2]],
            Matrix::identity(2),
            matrix![[1, 0], [1, 1]],
            matrix![[0, 0], [0, 1]],
        )
        .unwrap();
        let s = sym("s");
        let transfer = ss2tf(&model, s).unwrap();
        assert_eq!(transfer.denominator(), s.pow(2) + 3 * s + 2);
        assert_eq!(transfer.numerator(0, 0).unwrap(), s + 2);
        assert_eq!(transfer.numerator(0, 1).unwrap(), Expr::from(1));
        assert_eq!(transfer.numerator(1, 0).unwrap(), s + 2);
        assert_eq!(transfer.numerator(1, 1).unwrap(), s.pow(2) + 4 * s + 4);
        assert_eq!(transfer.entry_cancelled(0, 0).unwrap(), 1 / (s + 1));
        assert!(matches!(
            transfer.numerator(2, 0),
            Err(ControlError::NoSuchChannel { n_outputs: 2, .. })
        ));
    }

    #[test]
    fn the_zeros_of_a_channel_are_the_roots_of_its_numerator() {
        // The channel (1, 1) above has the double zero −2 and (0, 0) the zero −2; the poles
        // are −2 and −1.
        let model = StateSpace::new(
            matrix![[-1, 1], [0, -2]],
            Matrix::identity(2),
            matrix![[1, 0], [1, 1]],
            matrix![[0, 0], [0, 1]],
        )
        .unwrap();
        let map = pzmap_channel(&model, 1, 1).unwrap();
        assert_eq!(map.poles.len(), 2);
        assert!((map.poles[0].re + 2.0).abs() < 1e-12 && (map.poles[1].re + 1.0).abs() < 1e-12);
        assert_eq!(map.zeros.len(), 2);
        for zero in &map.zeros {
            assert!(
                (zero.re + 2.0).abs() < 1e-6 && zero.im.abs() < 1e-6,
                "{zero}"
            );
        }
        let map = pzmap(&model).unwrap();
        assert!(map.zeros.is_empty() && map.channel.is_none());
        assert!(map.is_stable(1e-9));
    }

    #[test]
    fn a_symbolic_model_has_no_numeric_poles() {
        let k = sym("k");
        let model = StateSpace::new(
            matrix![[0, 1], [-k, rat(-1, 2)]],
            Matrix::column([0, 1]),
            Matrix::row([1, 0]),
            Matrix::zeros(1, 1),
        )
        .unwrap();
        let error = pzmap(&model).unwrap_err();
        assert!(error.to_string().contains("`-k`"), "{error}");
    }
}
