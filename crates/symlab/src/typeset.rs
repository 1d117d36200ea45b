//! The `Typeset` trait: every value a block can show as a formula, in LaTeX, Typst and text.
//!
//! **Invariant:** the three forms of a [`Formula`] always describe the same value; each type
//! builds them from one decision (for numbers: one choice of plain or scientific notation).

use symlab_outputs::Formula;

/// A value that can be shown as a formula.
///
/// Implement [`typeset`](Typeset::typeset); that is the only required method.
pub trait Typeset {
    /// The formula in LaTeX, Typst and plain text.
    fn typeset(&self) -> Formula;

    /// The formula as a display on its own line (what `show!` uses); long formulas may be
    /// broken across lines here. By default the same as [`typeset`](Typeset::typeset).
    fn typeset_display(&self) -> Formula {
        self.typeset()
    }
}

impl<T: Typeset + ?Sized> Typeset for &T {
    fn typeset(&self) -> Formula {
        (**self).typeset()
    }

    fn typeset_display(&self) -> Formula {
        (**self).typeset_display()
    }
}

macro_rules! typeset_integers {
    ($($integer:ty),*) => {$(
        impl Typeset for $integer {
            fn typeset(&self) -> Formula {
                let text = self.to_string();
                Formula { latex: text.clone(), typst: text.clone(), text }
            }
        }
    )*};
}
typeset_integers!(
    i8, i16, i32, i64, i128, isize, u8, u16, u32, u64, u128, usize
);

impl Typeset for f64 {
    fn typeset(&self) -> Formula {
        typeset_float(*self)
    }
}

impl Typeset for f32 {
    fn typeset(&self) -> Formula {
        typeset_float(f64::from(*self))
    }
}

impl Typeset for bool {
    fn typeset(&self) -> Formula {
        let word = if *self { "true" } else { "false" };
        Formula {
            latex: format!("\\text{{{word}}}"),
            typst: format!("\"{word}\""),
            text: word.to_string(),
        }
    }
}

impl<T: Typeset> Typeset for [T] {
    fn typeset(&self) -> Formula {
        let parts: Vec<Formula> = self.iter().map(Typeset::typeset).collect();
        let join = |pick: fn(&Formula) -> &str, separator: &str| {
            parts.iter().map(pick).collect::<Vec<_>>().join(separator)
        };
        Formula {
            latex: format!("\\left[ {} \\right]", join(|f| &f.latex, ",\\ ")),
            typst: format!("[{}]", join(|f| &f.typst, ", ")),
            text: format!("[{}]", join(|f| &f.text, ", ")),
        }
    }
}

impl<T: Typeset> Typeset for Vec<T> {
    fn typeset(&self) -> Formula {
        self.as_slice().typeset()
    }
}

impl<T: Typeset, const N: usize> Typeset for [T; N] {
    fn typeset(&self) -> Formula {
        self.as_slice().typeset()
    }
}

/// Formats a float the way a lab report prints it: the shortest decimal that reads back as the
/// same number, switching to `m·10ᵉ` notation outside 10⁻⁴ ≤ |x| < 10⁶.
fn typeset_float(value: f64) -> Formula {
    if !value.is_finite() {
        let (latex, typst, text) = if value.is_nan() {
            ("\\mathrm{NaN}", "\"NaN\"", "NaN")
        } else if value > 0.0 {
            ("\\infty", "infinity", "∞")
        } else {
            ("-\\infty", "-infinity", "-∞")
        };
        return Formula {
            latex: latex.into(),
            typst: typst.into(),
            text: text.into(),
        };
    }
    let magnitude = value.abs();
    if magnitude == 0.0 || (1e-4..1e6).contains(&magnitude) {
        let text = format!("{value}");
        return Formula {
            latex: text.clone(),
            typst: text.clone(),
            text,
        };
    }
    let scientific = format!("{value:e}");
    let (mantissa, exponent) = scientific
        .split_once('e')
        .expect("`{:e}` always has an exponent");
    Formula {
        latex: format!("{mantissa} \\cdot 10^{{{exponent}}}"),
        typst: format!("{mantissa} dot 10^({exponent})"),
        text: format!("{mantissa}e{exponent}"),
    }
}

/// Makes text safe inside LaTeX `\text{...}` as the MathML converter reads it: that converter
/// takes text literally and has no escapes, so the three characters that would end or break
/// the group (`\\`, `{`, `}`) are replaced by look-alikes (∖, ❴, ❵).
pub fn escape_latex_text(text: &str) -> String {
    text.chars()
        .map(|character| match character {
            '\\' => '∖',
            '{' => '❴',
            '}' => '❵',
            other => other,
        })
        .collect()
}

/// Typesets the label of `show!("label", value)`.
///
/// A label that reads as an expression (`m_total`, `phi_1`, `y(10)`) is typeset by the engine
/// with the book's naming conventions (m with subscript total, φ₁, y(10)); any other label is
/// set as text.
pub fn label_formula(label: &str) -> Formula {
    if let Some(formula) = function_label_formula(label).or_else(|| entry_label_formula(label)) {
        return formula;
    }
    match symlab_cas::parse_expr(label) {
        Ok(expression) if !label.trim().is_empty() => expression.typeset(),
        _ => text_formula(label),
    }
}

/// Words set as upright text in a formula: `\text{…}` in LaTeX, a string in Typst.
pub fn text_formula(words: &str) -> Formula {
    Formula {
        latex: format!("\\text{{{}}}", escape_latex_text(words)),
        typst: symlab_outputs::typst_string(words),
        text: words.to_string(),
    }
}

/// Typesets a label of the form `name(arguments)` (`f(t)`, `F(s)`, `x(t_0)`) with its
/// arguments shown. The engine prints a function of the time variable without its argument
/// (`y(t)` as y, like MATLAB's output), which is right in results but not in a label that
/// names the function being shown.
fn function_label_formula(label: &str) -> Option<Formula> {
    let label = label.trim();
    let (name, rest) = label.split_once('(')?;
    let arguments = rest.strip_suffix(')')?;
    let is_identifier = name
        .chars()
        .next()
        .is_some_and(|first| first.is_alphabetic())
        && name
            .chars()
            .all(|character| character.is_alphanumeric() || character == '_');
    if !is_identifier || arguments.contains(['(', ')']) {
        return None;
    }
    let name = symlab_cas::parse_expr(name).ok()?.typeset();
    let arguments: Vec<Formula> = arguments
        .split(',')
        .map(|argument| symlab_cas::parse_expr(argument).map(|value| value.typeset()))
        .collect::<Result<_, _>>()
        .ok()?;
    let join =
        |part: fn(&Formula) -> &str| arguments.iter().map(part).collect::<Vec<_>>().join(", ");
    Some(Formula {
        latex: format!("{}({})", name.latex, join(|formula| &formula.latex)),
        typst: format!("{}({})", name.typst, join(|formula| &formula.typst)),
        text: format!("{}({})", name.text, join(|formula| &formula.text)),
    })
}

/// Typesets a matrix-entry label with two indices, `A_5,10`, as A with subscript "5,10"
/// (what `show_entries` writes for matrices with ten or more rows or columns).
fn entry_label_formula(label: &str) -> Option<Formula> {
    let (name, indices) = label.trim().rsplit_once('_')?;
    let (row, col) = indices.split_once(',')?;
    let is_index =
        |text: &str| !text.is_empty() && text.chars().all(|digit| digit.is_ascii_digit());
    if !is_index(row) || !is_index(col) {
        return None;
    }
    let name = symlab_cas::parse_expr(name).ok()?.typeset();
    Some(Formula {
        latex: format!("{{{}}}_{{{row},{col}}}", name.latex),
        typst: format!("{}_({row},{col})", name.typst),
        text: format!("{}_{row},{col}", name.text),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(value: f64, latex: &str, typst: &str, text: &str) {
        let formula = value.typeset();
        assert_eq!(
            (
                formula.latex.as_str(),
                formula.typst.as_str(),
                formula.text.as_str()
            ),
            (latex, typst, text),
            "typesetting {value}"
        );
    }

    #[test]
    fn floats_use_plain_or_scientific_notation_by_magnitude() {
        check(0.0, "0", "0", "0");
        check(-0.2, "-0.2", "-0.2", "-0.2");
        check(123456.5, "123456.5", "123456.5", "123456.5");
        check(
            1.5e-10,
            "1.5 \\cdot 10^{-10}",
            "1.5 dot 10^(-10)",
            "1.5e-10",
        );
        check(2.0e6, "2 \\cdot 10^{6}", "2 dot 10^(6)", "2e6");
        check(f64::INFINITY, "\\infty", "infinity", "∞");
    }

    #[test]
    fn lists_join_their_elements_in_each_form() {
        let formula = vec![1, -2, 3].typeset();
        assert_eq!(formula.latex, "\\left[ 1,\\ -2,\\ 3 \\right]");
        assert_eq!(formula.typst, "[1, -2, 3]");
        assert_eq!(formula.text, "[1, -2, 3]");
    }

    #[test]
    fn labels_that_are_names_follow_the_naming_conventions() {
        let check_label = |label: &str, latex: &str, typst: &str| {
            let formula = label_formula(label);
            assert_eq!(
                (formula.latex.as_str(), formula.typst.as_str()),
                (latex, typst),
                "label {label}"
            );
        };
        check_label("W_1", "W_{1}", "W_1");
        check_label("alpha", "\\alpha", "alpha");
        check_label("phi_1", "\\varphi_{1}", "phi_1");
        check_label("total mass", "\\text{total mass}", "\"total mass\"");
        check_label("f(t)", "f(t)", "f(t)");
        check_label("F(s)", "F(s)", "F(s)");
        check_label("x_1(t_0, s)", "x_{1}(t_{0}, s)", "x_1(t_0, s)");
        check_label("y(10)", "y(10)", "y(10)");
        check_label("A_5,10", "{A}_{5,10}", "A_(5,10)");
    }

    #[test]
    fn text_escapes_protect_markup_characters() {
        assert_eq!(escape_latex_text("a_b {c} 50%"), "a_b ❴c❵ 50%");
        let words = text_formula("say \"hi\"\nthen");
        assert_eq!(words.typst, "\"say \\\"hi\\\"\\nthen\"");
        assert_eq!(words.latex, "\\text{say \"hi\"\nthen}");
    }
}
