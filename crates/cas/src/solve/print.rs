//! Solutions as LaTeX, Typst and plain text: unique solutions, parametric families, "no
//! solution", and lists of roots.
//!
//! Invariant: one function per value builds all three forms from the same parts (entries
//! printed by the expression printers, matrices by the matrix printers), choosing only the
//! spelling per [`Target`], so the three forms always show the same thing.

use crate::expr::{Expr, Node};
use crate::matrix::Matrix;
use crate::number::Number;
use crate::print::{print_latex, print_plain, print_typst};
use crate::solve::{
    LinSolution, LinearSystemAnalysis, PolynomialRoots, Root, RootValue, SolveOutcome,
};
use symlab_poly::Rational;

/// Which printer a formula is built for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    /// LaTeX math.
    Latex,
    /// Typst math.
    Typst,
    /// Plain Unicode text.
    Plain,
}

impl Target {
    fn expr(self, value: Expr) -> String {
        match self {
            Target::Latex => print_latex(value),
            Target::Typst => print_typst(value),
            Target::Plain => print_plain(value),
        }
    }

    fn matrix(self, value: &Matrix) -> String {
        match self {
            Target::Latex => value.to_latex(),
            Target::Typst => value.to_typst(),
            Target::Plain => value.to_plain(),
        }
    }

    fn text(self, words: &str) -> String {
        match self {
            Target::Latex => format!("\\text{{{words}}}"),
            Target::Typst => format!("\"{words}\""),
            Target::Plain => words.to_string(),
        }
    }

    fn separator(self) -> &'static str {
        match self {
            Target::Latex => ",\\quad ",
            Target::Typst => ",quad ",
            Target::Plain => ", ",
        }
    }

    fn times(self) -> &'static str {
        match self {
            Target::Latex => " ",
            Target::Typst => " ",
            Target::Plain => "·",
        }
    }

    fn in_reals(self) -> &'static str {
        match self {
            Target::Latex => " \\in \\mathbb{R}",
            Target::Typst => " in RR",
            Target::Plain => " ∈ ℝ",
        }
    }

    fn plus_minus(self) -> &'static str {
        match self {
            Target::Latex => " \\pm ",
            Target::Typst => " plus.minus ",
            Target::Plain => " ± ",
        }
    }

    fn imaginary_unit(self) -> &'static str {
        match self {
            Target::Latex => " \\mathrm{i}",
            Target::Typst => " upright(i)",
            Target::Plain => "·i",
        }
    }

    fn float(self, value: f64) -> String {
        Expr::float(value).map_or_else(|_| value.to_string(), |number| self.expr(number))
    }
}

impl LinSolution {
    /// The solution in the given form: the vector, `p + t₁·v₁ + …, t₁ ∈ ℝ`, or "no solution".
    pub fn render(&self, target: Target) -> String {
        match self {
            LinSolution::Unique(x) => target.matrix(x),
            LinSolution::Infinite {
                particular,
                nullspace_basis,
                ..
            } => {
                let parameters = self.parameters();
                let mut text = if particular.is_zero() {
                    String::new()
                } else {
                    target.matrix(particular)
                };
                for (parameter, vector) in parameters.iter().zip(nullspace_basis) {
                    if !text.is_empty() {
                        text.push_str(" + ");
                    }
                    text.push_str(&target.expr(*parameter));
                    text.push_str(target.times());
                    text.push_str(&target.matrix(vector));
                }
                let names: Vec<String> = parameters.iter().map(|&p| target.expr(p)).collect();
                format!(
                    "{text}{}{}{}",
                    target.separator(),
                    names.join(", "),
                    target.in_reals()
                )
            }
            LinSolution::None { .. } => target.text("no solution"),
        }
    }
}

impl LinearSystemAnalysis {
    /// The solution in the given form (see [`LinSolution::render`]).
    pub fn render(&self, target: Target) -> String {
        self.solution.render(target)
    }
}

impl Root {
    /// `value`, `re ± im·i`, or the float value, with the multiplicity when above 1.
    pub fn render(&self, target: Target) -> String {
        let value = match &self.value {
            RootValue::Exact(value) => target.expr(*value),
            RootValue::ConjugatePair {
                real_part,
                imaginary_part,
            } => {
                let real = if real_part.is_zero() {
                    String::new()
                } else {
                    target.expr(*real_part)
                };
                let sign = if real.is_empty() {
                    target.plus_minus().trim_start().to_string()
                } else {
                    target.plus_minus().to_string()
                };
                let imaginary = imaginary_term(target, *imaginary_part);
                format!("{real}{sign}{imaginary}")
            }
            RootValue::Numeric { real, imaginary } if *imaginary == 0.0 => target.float(*real),
            RootValue::Numeric { real, imaginary } => {
                let sign = if *imaginary < 0.0 { " - " } else { " + " };
                format!(
                    "{}{sign}{}{}",
                    target.float(*real),
                    target.float(imaginary.abs()),
                    target.imaginary_unit()
                )
            }
        };
        if self.multiplicity > 1 {
            format!(
                "{value}{}{}",
                target.separator(),
                target.text(&format!("multiplicity {}", self.multiplicity))
            )
        } else {
            value
        }
    }
}

/// `b·i` for the imaginary part `b` of a conjugate pair, written as textbooks do: the unit
/// right after an integer coefficient and before the other factors (`2i√(2 − α²)`, `i√3`,
/// `3i`). An imaginary part with a denominator or a sum keeps the unit at the end
/// (`1/2·√3·i`), where it cannot be misread as part of the fraction.
fn imaginary_term(target: Target, imaginary_part: Expr) -> String {
    let unit = target.imaginary_unit();
    let bare_unit = unit.trim_start_matches([' ', '·']);
    if imaginary_part.is_one() {
        return bare_unit.to_string();
    }
    let fallback = || format!("{}{unit}", target.expr(imaginary_part));
    // The imaginary part as an integer coefficient times a product without denominator.
    let (coefficient, rest) = match imaginary_part.node() {
        Node::Mul(product) => {
            let Number::Exact(coefficient) = &product.number else {
                return fallback();
            };
            if !coefficient.is_integer()
                || coefficient.is_negative()
                || product
                    .pairs
                    .iter()
                    .any(|pair| crate::canonical::looks_negative(pair.coefficient))
            {
                return fallback();
            }
            let factors: Result<Vec<Expr>, _> = product
                .pairs
                .iter()
                .map(|pair| crate::canonical::pow(pair.rest, pair.coefficient))
                .collect();
            match factors.and_then(|factors| crate::canonical::mul(&factors)) {
                Ok(rest) => (coefficient.clone(), rest),
                Err(_) => return fallback(),
            }
        }
        Node::Pow(_, exponent) if !crate::canonical::looks_negative(*exponent) => {
            (Rational::one(), imaginary_part)
        }
        Node::Symbol(_) | Node::Applied(_) | Node::Function(..) => {
            (Rational::one(), imaginary_part)
        }
        _ => return fallback(),
    };
    let coefficient_text = if coefficient.is_one() {
        String::new()
    } else {
        target.expr(Expr::from(&coefficient))
    };
    let rest_text = match rest.node() {
        Node::Add(_) => format!("({})", target.expr(rest)),
        _ => target.expr(rest),
    };
    if coefficient_text.is_empty() {
        format!("{bare_unit}{}{rest_text}", target.times())
    } else {
        format!("{coefficient_text}{unit}{}{rest_text}", target.times())
    }
}

impl PolynomialRoots {
    /// The roots as `x = r₁, x = r₂, …` for the given unknown.
    pub fn render(&self, unknown: Expr, target: Target) -> String {
        let name = target.expr(unknown);
        let parts: Vec<String> = self
            .roots
            .iter()
            .map(|root| format!("{name} = {}", root.render(target)))
            .collect();
        if parts.is_empty() {
            target.text("no roots")
        } else {
            parts.join(target.separator())
        }
    }
}

impl crate::solve::PolynomialSystem {
    /// Each real solution as `x₁ = …, x₂ = …` (a numeric one marked "numeric"), separated by
    /// "or", or "no real solution".
    pub fn render(&self, target: Target) -> String {
        let parts: Vec<String> = self
            .solutions
            .iter()
            .map(|solution| {
                let values: Vec<String> = solution
                    .values
                    .iter()
                    .map(|&(unknown, value)| {
                        format!("{} = {}", target.expr(unknown), target.expr(value))
                    })
                    .collect();
                let mut text = values.join(", ");
                if !solution.exact {
                    text.push_str(&target.text(" (numeric)"));
                }
                text
            })
            .collect();
        if parts.is_empty() {
            target.text("no real solution")
        } else {
            parts.join(&target.text(" or "))
        }
    }
}

impl SolveOutcome {
    /// The solution as equations `x₁ = …, x₂ = …` (parametric in `t₁, …` for a family), the
    /// roots of a polynomial equation, or "no solution".
    pub fn render(&self, target: Target) -> String {
        match self {
            SolveOutcome::Polynomial { unknown, roots } => roots.render(*unknown, target),
            SolveOutcome::PolynomialSystem(system) => system.render(target),
            SolveOutcome::Linear { .. } => match self.parametric_values() {
                None => target.text("no solution"),
                Some(pairs) => {
                    let mut parts: Vec<String> = pairs
                        .iter()
                        .map(|&(unknown, value)| {
                            format!("{} = {}", target.expr(unknown), target.expr(value))
                        })
                        .collect();
                    let parameters = self
                        .linear()
                        .map(|analysis| analysis.solution.parameters())
                        .unwrap_or_default();
                    if !parameters.is_empty() {
                        let names: Vec<String> =
                            parameters.iter().map(|&p| target.expr(p)).collect();
                        parts.push(format!("{}{}", names.join(", "), target.in_reals()));
                    }
                    parts.join(target.separator())
                }
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::matrix;
    use crate::solve::linsolve;

    #[test]
    fn a_family_prints_as_particular_plus_parameter_times_vector() {
        let a = matrix![[0, 1, 3], [2, 4, 0], [0, -2, -6]];
        let analysis = linsolve(&a, &Matrix::column([0, 0, 0])).unwrap();
        assert_eq!(
            analysis.render(Target::Latex),
            "t_{1} \\begin{bmatrix} 6 \\\\ -3 \\\\ 1 \\end{bmatrix},\\quad t_{1} \\in \\mathbb{R}"
        );
        assert_eq!(analysis.render(Target::Plain), "t₁·[6; −3; 1], t₁ ∈ ℝ");
        assert_eq!(
            analysis.render(Target::Typst),
            "t_1 mat(delim: \"[\", 6; -3; 1),quad t_1 in RR"
        );
    }

    #[test]
    fn roots_print_with_pairs_and_multiplicities() {
        let root = Root {
            value: RootValue::ConjugatePair {
                real_part: (-1).into(),
                imaginary_part: 2.into(),
            },
            multiplicity: 2,
        };
        assert_eq!(root.render(Target::Plain), "−1 ± 2·i, multiplicity 2");
        assert_eq!(
            root.render(Target::Typst),
            "-1 plus.minus 2 upright(i),quad \"multiplicity 2\""
        );
        assert_eq!(
            root.render(Target::Latex),
            "-1 \\pm 2 \\mathrm{i},\\quad \\text{multiplicity 2}"
        );
    }

    #[test]
    fn the_imaginary_unit_comes_before_a_root_as_in_textbooks() {
        // The zeros of ½λ² + 2αλ + 4 for α ∈ (0, 1): λ = −2α ± 2i√(2 − α²).
        let alpha = crate::sym("alpha").assume(crate::in_open(0, 1));
        let root = Root {
            value: RootValue::ConjugatePair {
                real_part: -2 * alpha,
                imaginary_part: 2 * crate::sqrt(2 - alpha.pow(2)),
            },
            multiplicity: 1,
        };
        assert_eq!(root.render(Target::Plain), "−2·α ± 2·i·√(2 − α²)");
        assert_eq!(
            root.render(Target::Latex),
            "-2 \\alpha \\pm 2 \\mathrm{i} \\sqrt{2 - \\alpha^{2}}"
        );
        assert_eq!(
            root.render(Target::Typst),
            "-2 alpha plus.minus 2 upright(i) sqrt(2 - alpha^2)"
        );
        // Without an integer coefficient the unit still leads: ± i√3.
        let unit_coefficient = Root {
            value: RootValue::ConjugatePair {
                real_part: 0.into(),
                imaginary_part: crate::sqrt(Expr::from(3)),
            },
            multiplicity: 1,
        };
        assert_eq!(unit_coefficient.render(Target::Plain), "± i·√3");
        // A fraction keeps the unit at the end, outside the fraction bar.
        let fraction = Root {
            value: RootValue::ConjugatePair {
                real_part: crate::rat(-1, 2),
                imaginary_part: crate::sqrt(Expr::from(3)) / 2,
            },
            multiplicity: 1,
        };
        assert_eq!(fraction.render(Target::Plain), "−1/2 ± 1/2·√3·i");
    }
}
