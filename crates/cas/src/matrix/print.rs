//! Matrices as LaTeX (`bmatrix`), Typst (`mat(delim: "[", …)`) and plain text.
//!
//! Invariant: every entry is printed by the engine's expression printers, so a matrix shows
//! its entries exactly as they would show on their own; this module only arranges them.

use crate::matrix::Matrix;
use crate::print::{print_input, print_latex, print_plain, print_typst};

impl Matrix {
    /// LaTeX, `\begin{bmatrix} a & b \\ c & d \end{bmatrix}`.
    ///
    /// ```
    /// use symlab_cas::matrix;
    /// assert_eq!(matrix![[1, 2], [3, 4]].to_latex(), "\\begin{bmatrix} 1 & 2 \\\\ 3 & 4 \\end{bmatrix}");
    /// ```
    pub fn to_latex(&self) -> String {
        let rows: Vec<String> = (0..self.n_rows())
            .map(|row| {
                self.row_slice(row)
                    .iter()
                    .map(|&entry| print_latex(entry))
                    .collect::<Vec<_>>()
                    .join(" & ")
            })
            .collect();
        format!(
            "\\begin{{bmatrix}} {} \\end{{bmatrix}}",
            rows.join(" \\\\ ")
        )
    }

    /// Typst math, `mat(delim: "[", a, b; c, d)`.
    ///
    /// ```
    /// use symlab_cas::matrix;
    /// assert_eq!(matrix![[1, 2], [3, 4]].to_typst(), "mat(delim: \"[\", 1, 2; 3, 4)");
    /// ```
    pub fn to_typst(&self) -> String {
        let rows: Vec<String> = (0..self.n_rows())
            .map(|row| {
                self.row_slice(row)
                    .iter()
                    .map(|&entry| print_typst(entry))
                    .collect::<Vec<_>>()
                    .join(", ")
            })
            .collect();
        format!("mat(delim: \"[\", {})", rows.join("; "))
    }

    /// Plain Unicode text in MATLAB's notation, `[1, 2; 3, 4]`.
    pub fn to_plain(&self) -> String {
        self.join_rows(print_plain)
    }

    /// The ASCII input form of the entries, `[1, 2; 3, 4]`.
    pub fn to_input(&self) -> String {
        self.join_rows(print_input)
    }

    fn join_rows(&self, print: fn(crate::expr::Expr) -> String) -> String {
        let rows: Vec<String> = (0..self.n_rows())
            .map(|row| {
                self.row_slice(row)
                    .iter()
                    .map(|&entry| print(entry))
                    .collect::<Vec<_>>()
                    .join(", ")
            })
            .collect();
        format!("[{}]", rows.join("; "))
    }
}

impl std::fmt::Display for Matrix {
    /// The plain Unicode form, `[1, 2; 3, 4]`.
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        formatter.write_str(&self.to_plain())
    }
}
