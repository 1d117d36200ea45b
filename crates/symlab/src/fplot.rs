//! Plots of expressions (MATLAB's `fplot`): an expression of one variable sampled on an
//! interval and drawn as a line plot.
//!
//! **Invariant:** a curve is drawn only from finite values: an expression that cannot be
//! evaluated somewhere on the interval (a pole, a free symbol, a logarithm of a negative number)
//! is an error naming the point, never a plot with a gap bridged by a straight line.

use std::collections::HashMap;

use symlab_cas::{EvalError, Expr};
use symlab_plot::LinePlot;

/// How many points `fplot` evaluates on its interval (like MATLAB, enough for a smooth curve of
/// an elementary function at page size).
pub const FPLOT_SAMPLES: usize = 401;

/// Why an expression could not be plotted.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FplotError {
    /// The interval is empty or not finite.
    #[error("fplot: the interval [{low}, {high}] must be finite with low < high")]
    BadInterval {
        /// Its lower end.
        low: f64,
        /// Its upper end.
        high: f64,
    },
    /// The expression has no finite value at a sample point.
    #[error("fplot: {expression} cannot be evaluated at {variable} = {at}: {reason}")]
    NotEvaluable {
        /// The expression, in input form.
        expression: String,
        /// The variable.
        variable: String,
        /// The sample point.
        at: f64,
        /// The evaluation error.
        reason: EvalError,
    },
}

/// The expression `f` of `x` sampled at [`FPLOT_SAMPLES`] equally spaced points of
/// `[low, high]`, as one named line (more with [`fplot_add`] or [`LinePlot::line`]).
///
/// ```
/// use symlab::prelude::*;
/// let x = sym("x");
/// let figure = fplot(sin(x) / (1 + x.pow(2)), x, (-5.0, 5.0)).unwrap().x_label("x");
/// show!(figure);
/// assert!(fplot(1 / x, x, (-1.0, 1.0)).is_err()); // the pole at 0 is a sample point
/// ```
pub fn fplot(f: Expr, x: Expr, (low, high): (f64, f64)) -> Result<LinePlot, FplotError> {
    fplot_add(LinePlot::new(), f.to_plain(), f, x, (low, high))
}

/// `plot` with one more curve: `f` of `x` on `[low, high]`, named `name` in the legend.
pub fn fplot_add(
    plot: LinePlot,
    name: impl Into<String>,
    f: Expr,
    x: Expr,
    (low, high): (f64, f64),
) -> Result<LinePlot, FplotError> {
    let (xs, ys) = sample(f, x, (low, high))?;
    Ok(plot.line(name, &xs, &ys))
}

/// The sample points and values of `f` on `[low, high]`.
fn sample(f: Expr, x: Expr, (low, high): (f64, f64)) -> Result<(Vec<f64>, Vec<f64>), FplotError> {
    if !(low.is_finite() && high.is_finite() && low < high) {
        return Err(FplotError::BadInterval { low, high });
    }
    let step = (high - low) / (FPLOT_SAMPLES - 1) as f64;
    let mut xs = Vec::with_capacity(FPLOT_SAMPLES);
    let mut ys = Vec::with_capacity(FPLOT_SAMPLES);
    let mut values = HashMap::new();
    for index in 0..FPLOT_SAMPLES {
        let at = if index == FPLOT_SAMPLES - 1 {
            high
        } else {
            low + step * index as f64
        };
        values.insert(x, at);
        let value = f
            .eval_f64(&values)
            .map_err(|reason| FplotError::NotEvaluable {
                expression: f.to_input(),
                variable: x.to_input(),
                at,
                reason,
            })?;
        xs.push(at);
        ys.push(value);
    }
    Ok((xs, ys))
}

#[cfg(test)]
mod tests {
    use super::*;
    use symlab_cas::{sin, sym};

    #[test]
    fn samples_cover_the_interval_with_the_expression_values() {
        let x = sym("x");
        let (xs, ys) = sample(x.pow(2) - 1, x, (-2.0, 2.0)).unwrap();
        assert_eq!(xs.len(), FPLOT_SAMPLES);
        assert_eq!((xs[0], xs[FPLOT_SAMPLES - 1]), (-2.0, 2.0));
        assert_eq!(ys[0], 3.0);
        assert_eq!(ys[FPLOT_SAMPLES / 2], -1.0);
        let (_, sines) = sample(sin(x), x, (0.0, 1.0)).unwrap();
        assert!((sines[FPLOT_SAMPLES - 1] - 1f64.sin()).abs() < 1e-15);
    }

    #[test]
    fn poles_free_symbols_and_bad_intervals_are_errors() {
        let [x, a] = [sym("x"), sym("a")];
        let pole = sample(1 / x, x, (-1.0, 1.0)).unwrap_err();
        assert!(
            matches!(pole, FplotError::NotEvaluable { at, .. } if at == 0.0),
            "{pole}"
        );
        assert!(sample(a * x, x, (0.0, 1.0)).is_err());
        assert!(matches!(
            sample(x, x, (1.0, 1.0)),
            Err(FplotError::BadInterval { .. })
        ));
    }
}
