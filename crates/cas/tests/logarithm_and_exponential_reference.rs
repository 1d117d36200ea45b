//! symlab against SymPy: `integrate` of polynomials times powers of logarithms (or times an
//! arctangent) and `expm` of 3×3 to 5×5 matrices, compared with reference results computed by
//! an independent engine.
//!
//! The cases and SymPy's answers are in `tests/reference/log_integrals.json` and
//! `tests/reference/matrix_exponentials.json`, written by
//! `tests/reference/sympy_logarithms_and_exponentials.py` (which records the SymPy version; rerun
//! it to regenerate them). Antiderivatives may differ by a constant, so they are compared through
//! F(x) − F(x₀); matrix exponentials entry by entry. At each sample point the two must agree to
//! |symlab − sympy| ≤ `RELATIVE_TOLERANCE`·max(1, |sympy|) (10⁻⁹, `support/mod.rs`). Every case
//! must pass.

mod support;

use serde_json::Value;
use support::{cases, check_cases, compare, parse, points, reference_document, text_field};
use symlab_cas::{Expr, Matrix, integrate, sym, time};

const LOG_INTEGRALS: (&str, &str) = (
    "log_integrals.json",
    include_str!("reference/log_integrals.json"),
);
const MATRIX_EXPONENTIALS: (&str, &str) = (
    "matrix_exponentials.json",
    include_str!("reference/matrix_exponentials.json"),
);

#[test]
fn antiderivatives_of_polynomials_times_logarithms_agree_with_sympy() {
    let x = sym("x");
    run(LOG_INTEGRALS, 19, |case, symbols| {
        let integrand = parse(text_field(case, "integrand"), symbols)?;
        let expected = parse(text_field(case, "sympy"), symbols)?;
        let ours = integrate(integrand, x).map_err(|error| error.to_string())?;
        let base = case["base_point"].as_f64().ok_or("no base point")?;
        for values in points(case, symbols)? {
            let mut at_base = values.clone();
            at_base.insert(x, base);
            let difference = |value: Expr| -> Result<f64, String> {
                let at_point = value.eval_f64(&values).map_err(|e| e.to_string())?;
                let at_base_point = value.eval_f64(&at_base).map_err(|e| e.to_string())?;
                Ok(at_point - at_base_point)
            };
            compare(
                difference(ours)?,
                difference(expected)?,
                &format!("{} at {values:?}", ours.to_input()),
            )?;
        }
        Ok(())
    });
}

#[test]
fn matrix_exponentials_agree_with_sympy() {
    let t = time();
    run(MATRIX_EXPONENTIALS, 12, |case, symbols| {
        let matrix = parse_matrix(&case["matrix"], symbols)?;
        let expected = parse_matrix(&case["sympy"], symbols)?;
        let ours = matrix.expm(t).map_err(|error| error.to_string())?;
        for values in points(case, symbols)? {
            for row in 0..matrix.n_rows() {
                for col in 0..matrix.n_cols() {
                    let value = ours[(row, col)]
                        .eval_f64(&values)
                        .map_err(|e| e.to_string())?;
                    let reference = expected[(row, col)]
                        .eval_f64(&values)
                        .map_err(|e| e.to_string())?;
                    compare(
                        value,
                        reference,
                        &format!(
                            "entry ({row}, {col}) = {} at {values:?}",
                            ours[(row, col)].to_input()
                        ),
                    )?;
                }
            }
        }
        Ok(())
    });
}

/// Runs `check` on every case of a reference file, with the case's parameters and the time as
/// its symbols; every case must pass.
fn run(
    (file, text): (&str, &str),
    minimum_cases: usize,
    check: impl Fn(&Value, &[Expr]) -> Result<(), String>,
) {
    let document = reference_document(text);
    check_cases(
        file,
        cases(&document, "cases", minimum_cases),
        &[],
        |case| {
            let mut symbols = support::parameters(case)?;
            symbols.push(time());
            check(case, &symbols)
        },
    );
}

fn parse_matrix(rows: &Value, symbols: &[Expr]) -> Result<Matrix, String> {
    let rows = rows
        .as_array()
        .ok_or("a matrix is not an array")?
        .iter()
        .map(|row| {
            row.as_array()
                .ok_or("a row is not an array")?
                .iter()
                .map(|entry| parse(entry.as_str().ok_or("an entry is not text")?, symbols))
                .collect::<Result<Vec<_>, String>>()
        })
        .collect::<Result<Vec<_>, String>>()?;
    Matrix::try_from_rows(rows).map_err(|error| error.to_string())
}
