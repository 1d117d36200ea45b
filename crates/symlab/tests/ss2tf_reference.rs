//! `ss2tf` against SymPy: for each model in `tests/control/ss2tf.json` (written by
//! `tests/control/generate.py`, which forms C (sI − A)⁻¹ B + D with SymPy's exact inverse and
//! multiplies out the common denominator det(sI − A)), the engine's denominator and every
//! numerator must equal SymPy's after expansion.

use serde_json::Value;
use symlab::prelude::*;

/// The matrix of a JSON array of rows of expression strings.
fn matrix_of(rows: &Value) -> Matrix {
    let rows = rows
        .as_array()
        .expect("rows")
        .iter()
        .map(|row| {
            row.as_array()
                .expect("a row")
                .iter()
                .map(|entry| {
                    parse_expr(entry.as_str().expect("a string")).expect("SymPy's text parses")
                })
                .collect()
        })
        .collect();
    Matrix::from_rows(rows)
}

fn expression(value: &Value) -> Expr {
    parse_expr(value.as_str().expect("a string")).expect("SymPy's text parses")
}

#[test]
fn ss2tf_matches_sympy_on_every_reference_model() {
    let models: Value = serde_json::from_str(include_str!("control/ss2tf.json")).unwrap();
    let s = sym("s");
    let models = models.as_array().unwrap();
    assert!(models.len() >= 3, "the reference file has its models");
    for model in models {
        let name = model["name"].as_str().unwrap();
        let state_space = ss(
            matrix_of(&model["a"]),
            matrix_of(&model["b"]),
            matrix_of(&model["c"]),
            matrix_of(&model["d"]),
        )
        .unwrap();
        let transfer = ss2tf(&state_space, s).unwrap();
        let denominator =
            together(transfer.denominator() - expression(&model["denominator"])).unwrap();
        assert!(denominator.is_zero(), "{name}: denominator");
        for (output, row) in model["numerators"].as_array().unwrap().iter().enumerate() {
            for (input, numerator) in row.as_array().unwrap().iter().enumerate() {
                let difference = (transfer.numerator(output, input).unwrap()
                    - expression(numerator))
                .expand()
                .unwrap();
                // A numerator with 1/m (the parameter in B) is compared over a common
                // denominator: zero after `together` is zero.
                let difference = together(difference).unwrap();
                assert!(
                    difference.is_zero(),
                    "{name}: numerator ({output}, {input}) differs by {}",
                    difference.to_plain()
                );
            }
        }
    }
}
