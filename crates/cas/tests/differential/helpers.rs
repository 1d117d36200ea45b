//! What the classes of the differential suite share: reading a case's fields, and comparing an
//! answer with the reference values at the sample points to the suite's relative tolerance.

use std::collections::HashMap;

use serde_json::Value;
use symlab_cas::{Expr, Matrix};

use super::{Outcome, RELATIVE_TOLERANCE};

/// Compares `value(variable = point)` with the reference at every `[point, reference]` pair.
pub(crate) fn compare_at_points(value: Expr, variable: Expr, points: &[Value]) -> Outcome {
    for point in points {
        let (Some(at), Some(reference)) = (point[0].as_f64(), point[1].as_f64()) else {
            return Outcome::Wrong(format!("a malformed point {point}"));
        };
        let values = HashMap::from([(variable, at)]);
        if let Outcome::Wrong(message) = compare(value, &values, reference, "the answer") {
            return Outcome::Wrong(format!("at {} = {at}: {message}", variable.to_input()));
        }
    }
    Outcome::Ok
}

/// Compares one value with its reference to [`RELATIVE_TOLERANCE`].
pub(crate) fn compare(
    value: Expr,
    values: &HashMap<Expr, f64>,
    reference: f64,
    what: &str,
) -> Outcome {
    match value.eval_f64(values) {
        Ok(number)
            if (number - reference).abs() <= RELATIVE_TOLERANCE * reference.abs().max(1.0) =>
        {
            Outcome::Ok
        }
        Ok(number) => Outcome::Wrong(format!(
            "{what} {} = {number}, the reference {reference}",
            value.to_input()
        )),
        Err(error) => Outcome::Wrong(format!(
            "{what} {} does not evaluate: {error}",
            value.to_input()
        )),
    }
}

/// The largest absolute value of a matrix's entries at the given values.
pub(crate) fn matrix_scale(matrix: &Matrix, values: &HashMap<Expr, f64>) -> Result<f64, String> {
    matrix.entries().iter().try_fold(0.0_f64, |largest, entry| {
        Ok(largest.max(
            entry
                .eval_f64(values)
                .map_err(|error| error.to_string())?
                .abs(),
        ))
    })
}

pub(crate) fn points(case: &Value) -> Result<&[Value], String> {
    match case["points"].as_array() {
        Some(points) if !points.is_empty() => Ok(points),
        _ => Err("no sample points".into()),
    }
}

pub(crate) fn text<'a>(case: &'a Value, field: &str) -> Result<&'a str, String> {
    case[field]
        .as_str()
        .ok_or_else(|| format!("no text field `{field}`"))
}
