//! Control-engineering views of linear models under the names MATLAB users look for:
//! [`ss2tf`], [`pzmap`], [`step`], [`impulse`], [`bode`] and [`phase_portrait`].
//!
//! The workspace has three linear-model types, and every function here takes any of them
//! through [`ControlModel`]: the engine's symbolic [`StateSpace`] (`ss(A, B, C, D)`), the
//! linearisation [`LinearModel`] of a mechanical model, and the numeric [`LinearSystem`] (whose
//! output is its whole state). [`ss2tf`] stays exact, symbolic where the model is; the other
//! views need numbers and name the first entry that is still a symbol.
//!
//! **Invariant:** every view is computed from the model's own matrices by one stated method
//! (the characteristic polynomials of A and A − B·C for transfer functions, the matrix
//! exponential for time responses, a complex linear solve per frequency for Bode diagrams),
//! and a model outside a method's reach (a pole on the frequency axis, a channel that does not
//! exist) is a [`ControlError`], never a picture of something else.
//!
//! ```
//! use symlab::prelude::*;
//! // A mass on a spring with damping, driven by a force: ẍ + 2ẋ + 5x = u.
//! let model = ss(
//!     matrix![[0, 1], [-5, -2]],
//!     Matrix::column([0, 1]),
//!     Matrix::row([1, 0]),
//!     Matrix::zeros(1, 1),
//! )
//! .unwrap();
//! let s = sym("s");
//! let transfer = ss2tf(&model, s).unwrap();
//! assert_eq!(transfer.entry(0, 0).unwrap(), 1 / (s.pow(2) + 2 * s + 5));
//! let poles = pzmap(&model).unwrap();
//! assert!(poles.poles.iter().all(|pole| (pole.re + 1.0).abs() < 1e-12));
//! let response = step(&model, 10.0).unwrap();
//! let last = *response.output(0, 0).unwrap().last().unwrap();
//! assert!((last - 0.2).abs() < 1e-3); // the static gain 1/5
//! let diagram = bode(&model, (0.01, 100.0)).unwrap();
//! assert!((diagram.magnitude_db(0, 0).unwrap()[0] - 20.0 * 0.2f64.log10()).abs() < 0.01);
//! show!(poles.plot().title("Poles of the oscillator"));
//! show!(response.plot());
//! show!(diagram.plot());
//! ```

mod portrait;
mod response;
mod transfer;

pub use portrait::phase_portrait;
pub use response::{FrequencyResponse, ResponseKind, TimeResponse, bode, impulse, step};
pub use transfer::{PoleZeroMap, TransferFunction, pzmap, pzmap_channel, ss2tf};

use symlab_cas::{MatrixError, SimplifyError, StateSpace};
use symlab_mechanics::LinearModel;
use symlab_numeric::{LinearSystem, NumericError, from_nalgebra};

/// Why a control-engineering view could not be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ControlError {
    /// The model's matrices do not fit together, or a matrix operation failed.
    #[error("{operation}: {source}")]
    Matrix {
        /// The operation.
        operation: &'static str,
        /// What failed.
        source: MatrixError,
    },
    /// An entry is not a number where the view needs numbers (substitute the parameters).
    #[error("{operation}: {source}")]
    Numeric {
        /// The operation.
        operation: &'static str,
        /// What failed.
        source: NumericError,
    },
    /// Simplifying a transfer function failed.
    #[error("{operation}: {source}")]
    Simplify {
        /// The operation.
        operation: &'static str,
        /// What failed.
        source: SimplifyError,
    },
    /// The channel asked for does not exist.
    #[error(
        "{operation}: the model has {n_outputs} outputs and {n_inputs} inputs, so there is no channel from input {input} to output {output} (both count from 0)"
    )]
    NoSuchChannel {
        /// The operation.
        operation: &'static str,
        /// The output asked for.
        output: usize,
        /// The input asked for.
        input: usize,
        /// The model's number of outputs.
        n_outputs: usize,
        /// The model's number of inputs.
        n_inputs: usize,
    },
    /// A time span or frequency range is empty, not finite or (for frequencies) not positive.
    #[error("{operation}: the range [{low}, {high}] must be finite with 0 ≤ low < high")]
    BadRange {
        /// The operation.
        operation: &'static str,
        /// The lower end.
        low: f64,
        /// The upper end.
        high: f64,
    },
    /// A pole lies on the frequency axis at a frequency of the diagram, where G(jω) is infinite.
    #[error(
        "bode: the model has a pole at s = {frequency}·j, a frequency of the diagram, where the response is infinite; leave it out of the range"
    )]
    PoleOnFrequencyAxis {
        /// The frequency ω in rad/s.
        frequency: f64,
    },
    /// The system given to a phase portrait is not a planar autonomous one with numbers only.
    #[error("phase_portrait: {reason}")]
    NotPlanar {
        /// Why.
        reason: String,
    },
}

/// A linear model that the control views accept: anything that can state its matrices
/// A, B, C, D. Implement [`state_space`](ControlModel::state_space), the only method.
pub trait ControlModel {
    /// The model as ẋ = A·x + B·u, y = C·x + D·u.
    fn state_space(&self) -> Result<StateSpace, ControlError>;
}

impl ControlModel for StateSpace {
    fn state_space(&self) -> Result<StateSpace, ControlError> {
        Ok(self.clone())
    }
}

impl ControlModel for LinearModel {
    fn state_space(&self) -> Result<StateSpace, ControlError> {
        Ok(self.system.clone())
    }
}

impl ControlModel for LinearSystem {
    fn state_space(&self) -> Result<StateSpace, ControlError> {
        let operation = "the linear system as ss(A, B, C, D)";
        let numeric = |source| ControlError::Numeric { operation, source };
        StateSpace::new(
            from_nalgebra(self.a()).map_err(numeric)?,
            from_nalgebra(self.b()).map_err(numeric)?,
            from_nalgebra(self.c()).map_err(numeric)?,
            from_nalgebra(self.d()).map_err(numeric)?,
        )
        .map_err(|source| ControlError::Matrix { operation, source })
    }
}

/// The model with numeric matrices, for the numeric views, or an error naming `operation` and
/// the first entry that is not a number.
pub(crate) fn numeric_system(
    model: &StateSpace,
    operation: &'static str,
) -> Result<LinearSystem, ControlError> {
    LinearSystem::from_state_space(model)
        .map_err(|source| ControlError::Numeric { operation, source })
}

/// Checks that the channel from `input` to `output` exists in `model`.
pub(crate) fn check_channel(
    model: &StateSpace,
    operation: &'static str,
    output: usize,
    input: usize,
) -> Result<(), ControlError> {
    let (n_outputs, n_inputs) = (model.c.n_rows(), model.b.n_cols());
    if output < n_outputs && input < n_inputs {
        Ok(())
    } else {
        Err(ControlError::NoSuchChannel {
            operation,
            output,
            input,
            n_outputs,
            n_inputs,
        })
    }
}

/// The name of the channel from input `input` to output `output` in a legend: "u₁ → y₂",
/// counting from 1 as the book's formulas do.
pub(crate) fn channel_name(output: usize, input: usize) -> String {
    format!("u{} → y{}", subscript(input + 1), subscript(output + 1))
}

/// A number written with subscript digits.
fn subscript(number: usize) -> String {
    number
        .to_string()
        .chars()
        .map(|digit| match digit {
            '0' => '₀',
            '1' => '₁',
            '2' => '₂',
            '3' => '₃',
            '4' => '₄',
            '5' => '₅',
            '6' => '₆',
            '7' => '₇',
            '8' => '₈',
            _ => '₉',
        })
        .collect()
}
