//! How the engine's values are shown: `Typeset` for expressions, equations and numbers.
//!
//! **Invariant:** every formula comes from the engine's own printers (one layout step, three
//! back ends), so LaTeX, Typst and text always agree; nothing here re-prints an expression.

use symlab_cas::{Equation, Expr, Rational};
use symlab_outputs::Formula;

use crate::typeset::Typeset;

/// Expressions and equations have the same four printers (inline and display, LaTeX and
/// Typst); their `Typeset` impls differ only in the type.
macro_rules! typeset_through_printers {
    ($($printable:ty),*) => {$(
        impl Typeset for $printable {
            fn typeset(&self) -> Formula {
                Formula { latex: self.to_latex(), typst: self.to_typst(), text: self.to_plain() }
            }

            fn typeset_display(&self) -> Formula {
                Formula { latex: self.to_latex_display(), typst: self.to_typst_display(), text: self.to_plain() }
            }
        }
    )*};
}

typeset_through_printers!(
    Expr,
    Equation,
    symlab_cas::FourierTransform,
    symlab_cas::Piecewise
);

impl Typeset for Rational {
    fn typeset(&self) -> Formula {
        Expr::from(self.clone()).typeset()
    }
}

// Linear algebra and solving: matrices, solutions and roots print through the engine's own
// matrix and solution printers; numeric results typeset their floats like every `f64`.

use symlab_cas::{
    Eigenpair, LinSolution, LinearSystemAnalysis, Matrix, PolynomialRoots, Root, SolveOutcome,
    Target, Verification,
};
use symlab_numeric::{Complex, DMatrix, NumericMethod, NumericSolution};

/// The three forms of a value that renders itself per [`Target`].
fn rendered(render: impl Fn(Target) -> String) -> Formula {
    Formula {
        latex: render(Target::Latex),
        typst: render(Target::Typst),
        text: render(Target::Plain),
    }
}

impl Typeset for Matrix {
    fn typeset(&self) -> Formula {
        Formula {
            latex: self.to_latex(),
            typst: self.to_typst(),
            text: self.to_plain(),
        }
    }
}

/// Values that render themselves per [`Target`] get their three forms from one call each.
macro_rules! typeset_through_render {
    ($($renderable:ty),*) => {$(
        impl Typeset for $renderable {
            fn typeset(&self) -> Formula {
                rendered(|target| self.render(target))
            }
        }
    )*};
}

typeset_through_render!(LinSolution, LinearSystemAnalysis, SolveOutcome, Root);

impl Typeset for PolynomialRoots {
    fn typeset(&self) -> Formula {
        self.roots.typeset()
    }
}

impl Typeset for Eigenpair {
    /// `λ, [v₁, v₂, …]`: the eigenvalue and its eigenvectors.
    fn typeset(&self) -> Formula {
        let value = self.eigenvalue.typeset();
        let vectors = self.eigenvectors.typeset();
        Formula {
            latex: format!("{},\\quad {}", value.latex, vectors.latex),
            typst: format!("{},quad {}", value.typst, vectors.typst),
            text: format!("{}, {}", value.text, vectors.text),
        }
    }
}

impl Typeset for Verification {
    fn typeset(&self) -> Formula {
        let words = match self {
            Verification::HoldsExactly => "every equation holds exactly".to_string(),
            Verification::HoldsNumerically { points } => {
                format!("every equation holds at {points} sample points (numeric check)")
            }
            Verification::Fails { equation, .. } => format!("equation {} fails", equation + 1),
        };
        crate::typeset::text_formula(&words)
    }
}

impl Typeset for DMatrix<f64> {
    /// A bracketed matrix of floats, each typeset like an `f64`.
    fn typeset(&self) -> Formula {
        let cells: Vec<Vec<Formula>> = (0..self.nrows())
            .map(|row| {
                (0..self.ncols())
                    .map(|col| self[(row, col)].typeset())
                    .collect()
            })
            .collect();
        let join = |pick: fn(&Formula) -> &str, cell_separator: &str, row_separator: &str| {
            cells
                .iter()
                .map(|row| {
                    row.iter()
                        .map(pick)
                        .collect::<Vec<_>>()
                        .join(cell_separator)
                })
                .collect::<Vec<_>>()
                .join(row_separator)
        };
        Formula {
            latex: format!(
                "\\begin{{bmatrix}} {} \\end{{bmatrix}}",
                join(|f| &f.latex, " & ", " \\\\ ")
            ),
            typst: format!("mat(delim: \"[\", {})", join(|f| &f.typst, ", ", "; ")),
            text: format!("[{}]", join(|f| &f.text, ", ", "; ")),
        }
    }
}

impl Typeset for Complex<f64> {
    /// `a + b i` (just `a` for a real value).
    fn typeset(&self) -> Formula {
        let real = self.re.typeset();
        if self.im == 0.0 {
            return real;
        }
        let imaginary = self.im.abs().typeset();
        let sign = if self.im < 0.0 { "-" } else { "+" };
        Formula {
            latex: format!("{} {sign} {} \\mathrm{{i}}", real.latex, imaginary.latex),
            typst: format!("{} {sign} {} upright(i)", real.typst, imaginary.typst),
            text: format!("{} {sign} {}i", real.text, imaginary.text),
        }
    }
}

impl Typeset for NumericSolution {
    /// The solution vector (its residual and condition number are fields to show separately).
    fn typeset(&self) -> Formula {
        self.x.typeset()
    }
}

impl Typeset for NumericMethod {
    fn typeset(&self) -> Formula {
        let words = self.description();
        Formula {
            latex: format!("\\text{{{words}}}"),
            typst: format!("\"{words}\""),
            text: words.to_string(),
        }
    }
}

// Ordinary differential equations: a solution shows as y(t) = …, broken across lines when long.

impl Typeset for symlab_cas::OdeSolution {
    fn typeset(&self) -> Formula {
        self.as_equation().typeset()
    }

    fn typeset_display(&self) -> Formula {
        self.as_equation().typeset_display()
    }
}

impl Typeset for symlab_cas::OdeCases {
    /// y(t) = { solution if condition, … }: one line per sign of the discriminant, each
    /// solution and condition from the engine's printers.
    fn typeset(&self) -> Formula {
        let function = self.function.typeset();
        let discriminant = self.discriminant.typeset();
        let mut latex_rows = Vec::new();
        let mut typst_rows = Vec::new();
        let mut text_rows = Vec::new();
        for case in &self.cases {
            let solution = case.solution.solution.typeset();
            let relation = case.condition.relation();
            latex_rows.push(format!(
                "{}, & \\text{{if }} {} {relation} 0",
                solution.latex, discriminant.latex
            ));
            typst_rows.push(format!(
                "{} & \"if \" {} {relation} 0",
                solution.typst, discriminant.typst
            ));
            text_rows.push(format!(
                "{} if {} {relation} 0",
                solution.text, discriminant.text
            ));
        }
        Formula {
            latex: format!(
                "{} = \\begin{{cases}} {} \\end{{cases}}",
                function.latex,
                latex_rows.join(" \\\\ ")
            ),
            typst: format!("{} = cases({})", function.typst, typst_rows.join(", ")),
            text: format!("{} = {}", function.text, text_rows.join("; ")),
        }
    }
}

impl Typeset for symlab_cas::DsolveOutcome {
    fn typeset(&self) -> Formula {
        match self {
            symlab_cas::DsolveOutcome::Solved(solution) => solution.typeset(),
            symlab_cas::DsolveOutcome::Cases(cases) => cases.typeset(),
        }
    }

    fn typeset_display(&self) -> Formula {
        match self {
            symlab_cas::DsolveOutcome::Solved(solution) => solution.typeset_display(),
            symlab_cas::DsolveOutcome::Cases(cases) => cases.typeset_display(),
        }
    }
}

impl Typeset for symlab_cas::StateSpace {
    /// ẋ = A x + B u, y = C x + D u with the matrices written out.
    fn typeset(&self) -> Formula {
        let [a, b, c, d] = [&self.a, &self.b, &self.c, &self.d].map(|matrix| matrix.typeset());
        Formula {
            latex: format!(
                "\\dot{{x}} = {} x + {} u,\\quad y = {} x + {} u",
                a.latex, b.latex, c.latex, d.latex
            ),
            typst: format!(
                "dot(x) = {} x + {} u, quad y = {} x + {} u",
                a.typst, b.typst, c.typst, d.typst
            ),
            text: format!(
                "ẋ = {} x + {} u, y = {} x + {} u",
                a.text, b.text, c.text, d.text
            ),
        }
    }
}

#[cfg(test)]
mod ode_case_tests {
    use super::*;
    use symlab_cas::{DsolveOutcome, dsolve_cases, eq, func, func_derivative, real, sym, time};

    #[test]
    fn undecided_roots_typeset_as_cases_with_their_conditions() {
        // ÿ + 2αẏ + y = 0 with α real: the sign of α² − 1 decides.
        let t = time();
        let alpha = sym("alpha").assume(real());
        let ode = eq(
            func_derivative("y", 2, t) + 2 * alpha * func_derivative("y", 1, t) + func("y", t),
            0,
        );
        let outcome = dsolve_cases(&ode, "y", t, &[]).unwrap();
        let DsolveOutcome::Cases(cases) = &outcome else {
            panic!("undecided for real α");
        };
        let formula = outcome.typeset();
        assert!(
            formula.latex.starts_with(&format!(
                "{} = \\begin{{cases}} ",
                cases.function.to_latex()
            )) && formula.latex.ends_with(" \\end{cases}"),
            "{}",
            formula.latex
        );
        let discriminant = cases.discriminant.to_latex();
        for relation in [">", "=", "<"] {
            assert!(
                formula
                    .latex
                    .contains(&format!("\\text{{if }} {discriminant} {relation} 0")),
                "{}",
                formula.latex
            );
        }
        assert_eq!(formula.latex.matches(" \\\\ ").count(), 2);
        assert!(
            formula
                .typst
                .starts_with(&format!("{} = cases(", cases.function.to_typst())),
            "{}",
            formula.typst
        );
        let rows: Vec<&str> = formula.text[cases.function.to_plain().len() + " = ".len()..]
            .split("; ")
            .collect();
        assert_eq!(rows.len(), 3, "{}", formula.text);
        assert!(rows[1].starts_with(&cases.cases[1].solution.solution.to_plain()));
        assert!(rows[2].ends_with("if α² − 1 < 0"), "{}", rows[2]);
    }
}

#[cfg(test)]
mod linear_algebra_tests {
    use super::*;
    use symlab_cas::{Matrix, linsolve, matrix, rat};

    #[test]
    fn matrices_typeset_as_bracketed_matrices_in_every_form() {
        let formula = matrix![[1, rat(1, 2)], [0, -3]].typeset();
        assert_eq!(
            formula.latex,
            "\\begin{bmatrix} 1 & \\frac{1}{2} \\\\ 0 & -3 \\end{bmatrix}"
        );
        assert_eq!(formula.typst, "mat(delim: \"[\", 1, 1/2; 0, -3)");
        assert_eq!(formula.text, "[1, 1/2; 0, −3]");
    }

    #[test]
    fn solutions_typeset_by_outcome() {
        let a = matrix![[1, 2], [2, 4]];
        let family = linsolve(&a, &Matrix::column([1, 2])).unwrap();
        assert_eq!(family.typeset().text, "[1; 0] + t₁·[−2; 1], t₁ ∈ ℝ");
        let none = linsolve(&a, &Matrix::column([1, 0])).unwrap();
        assert_eq!(none.typeset().latex, "\\text{no solution}");
    }

    #[test]
    fn numeric_values_typeset_like_floats() {
        let values = DMatrix::from_row_slice(2, 1, &[0.5, 2.0e-7]);
        assert_eq!(values.typeset().text, "[0.5; 2e-7]");
        let root = Complex::new(-1.0, -2.0);
        assert_eq!(root.typeset().text, "-1 - 2i");
        assert_eq!(
            NumericMethod::LuPartialPivoting.typeset().text,
            "LU with partial pivoting"
        );
    }
}

// Series and limits print through the engine's printers (`O(…)` and ±∞ added by the engine).
macro_rules! typeset_through_plain_printers {
    ($($printable:ty),*) => {$(
        impl Typeset for $printable {
            fn typeset(&self) -> Formula {
                Formula { latex: self.to_latex(), typst: self.to_typst(), text: self.to_plain() }
            }
        }
    )*};
}

typeset_through_plain_printers!(
    symlab_cas::SeriesExpansion,
    symlab_cas::Limit,
    symlab_cas::VpaValue
);
