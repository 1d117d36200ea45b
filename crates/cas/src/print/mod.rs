//! Printers: LaTeX, Typst math, plain Unicode text and the ASCII input form,
//! all rendered from one layout step.
//!
//! Invariant: the printers are visitors over [`layout::Layout`], separate from
//! the node types; the three typeset forms therefore show the same terms in
//! the same order with the same grouping.

mod latex;
mod layout;
mod names;
mod plain;
mod typst;

use crate::equation::Equation;
use crate::expr::Expr;

/// LaTeX math (no surrounding `$`), e.g. `\frac{x}{2 \alpha}`.
pub fn print_latex(value: Expr) -> String {
    let mut out = String::new();
    latex::render(&layout::layout(value), &mut out);
    out
}

/// Typst math (no surrounding `$`), e.g. `(x)/(2 alpha)`.
pub fn print_typst(value: Expr) -> String {
    let mut out = String::new();
    typst::render(&layout::layout(value), &mut out);
    out
}

/// Plain Unicode text, e.g. `x/(2·α)`, `φ̇₁`.
pub fn print_plain(value: Expr) -> String {
    let mut out = String::new();
    plain::render(&layout::layout(value), plain::Style::Unicode, &mut out);
    out
}

/// The ASCII input form that [`crate::parse()`] reads back, e.g. `x/(2*alpha)`.
pub fn print_input(value: Expr) -> String {
    let mut out = String::new();
    plain::render(&layout::layout(value), plain::Style::Input, &mut out);
    out
}

/// How wide a line of display math may be, in characters of the plain form, before a sum
/// is broken across lines. About what fits the text width of the HTML book and an A4 page.
pub const DISPLAY_LINE_WIDTH: usize = 72;

/// The terms of a top-level sum, grouped into lines of at most `max_width` plain characters
/// (a single wider term gets a line of its own); `None` when `value` is not a sum that needs
/// breaking.
fn broken_sum_lines(value: Expr, max_width: usize) -> Option<Vec<layout::Layout>> {
    // Layouts drop iteratively (a `Drop` impl), so the terms are taken out, not moved out.
    let mut whole = layout::layout(value);
    let layout::Layout::Sum(terms) = &mut whole else {
        return None;
    };
    let terms = std::mem::take(terms);
    let width_of = |term: &layout::Layout| {
        let mut text = String::new();
        plain::render(term, plain::Style::Unicode, &mut text);
        text.chars().count() + 3
    };
    if terms.iter().map(|(_, term)| width_of(term)).sum::<usize>() <= max_width {
        return None;
    }
    let mut lines: Vec<Vec<(bool, layout::Layout)>> = vec![Vec::new()];
    let mut line_width = 0;
    for (negative, term) in terms {
        let width = width_of(&term);
        let current = lines.last_mut().expect("there is always a current line");
        if !current.is_empty() && line_width + width > max_width {
            lines.push(Vec::new());
            line_width = 0;
        }
        line_width += width;
        lines
            .last_mut()
            .expect("a line was just ensured")
            .push((negative, term));
    }
    Some(lines.into_iter().map(layout::Layout::Sum).collect())
}

/// Renders broken lines with `render`, each continuation line starting with its sign:
/// `(first line, [(negative, rest of line)])`.
fn render_lines(
    lines: Vec<layout::Layout>,
    render: impl Fn(&layout::Layout) -> String,
) -> (String, Vec<(bool, String)>) {
    let mut rendered = lines.into_iter().map(|mut line| {
        let layout::Layout::Sum(terms) = &mut line else {
            unreachable!("lines are sums")
        };
        let mut terms = std::mem::take(terms);
        let negative = terms.first().is_some_and(|(negative, _)| *negative);
        if let Some(first) = terms.first_mut() {
            first.0 = false;
        }
        (negative, render(&layout::Layout::Sum(terms)))
    });
    let (first_negative, first) = rendered.next().unwrap_or_default();
    let first = if first_negative {
        format!("-{first}")
    } else {
        first
    };
    (first, rendered.collect())
}

/// LaTeX for display math: like [`print_latex`], but a sum wider than `max_width` plain
/// characters is set over several lines in an `aligned` environment, each continuation line
/// starting with its sign.
pub fn print_latex_display(value: Expr, max_width: usize) -> String {
    latex_display_with_prefix(None, value, max_width)
}

fn latex_display_with_prefix(left_side: Option<String>, value: Expr, max_width: usize) -> String {
    if broken_sum_lines(value, max_width).is_none() {
        return match left_side {
            Some(left) => format!("{left} = {}", print_latex(value)),
            None => print_latex(value),
        };
    }
    let rows = latex_aligned_rows(left_side.as_deref(), value, max_width);
    format!(
        "\\begin{{aligned}} {} \\end{{aligned}}",
        rows.join(" \\\\ ")
    )
}

/// The lines of `left = value` (or of `value` alone) inside an `aligned` environment: the
/// alignment point before `=`, continuation lines indented and starting with their sign.
fn latex_aligned_rows(left_side: Option<&str>, value: Expr, max_width: usize) -> Vec<String> {
    let Some(lines) = broken_sum_lines(value, max_width) else {
        return vec![match left_side {
            Some(left) => format!("{left} &= {}", print_latex(value)),
            None => format!("& {}", print_latex(value)),
        }];
    };
    let (first, rest) = render_lines(lines, |line| {
        let mut out = String::new();
        latex::render(line, &mut out);
        out
    });
    let mut rows = vec![match left_side {
        Some(left) => format!("{left} &= {first}"),
        None => format!("& {first}"),
    }];
    let indent = if left_side.is_some() {
        "&\\quad {}"
    } else {
        "& {}"
    };
    for (negative, line) in rest {
        let sign = if negative { "-" } else { "+" };
        rows.push(format!("{indent}{sign} {line}"));
    }
    rows
}

/// LaTeX for a list of equations `leftᵢ = valueᵢ` (left sides given as LaTeX) as one `aligned`
/// block with the equals signs under one another, each long sum broken as in
/// [`print_latex_display`]: how a hand-in writes the entries of a matrix that is too wide to
/// show whole.
///
/// ```
/// use symlab_cas::{print_latex_aligned_equations, sym};
/// let [a, b] = [sym("a"), sym("b")];
/// let rows = [("M_{11}".to_string(), a + b), ("M_{12}".to_string(), a * b)];
/// assert_eq!(
///     print_latex_aligned_equations(&rows, 60),
///     "\\begin{aligned} M_{11} &= a + b \\\\ M_{12} &= a b \\end{aligned}"
/// );
/// ```
pub fn print_latex_aligned_equations(rows: &[(String, Expr)], max_width: usize) -> String {
    let lines: Vec<String> = rows
        .iter()
        .flat_map(|(left, value)| latex_aligned_rows(Some(left), *value, max_width))
        .collect();
    format!(
        "\\begin{{aligned}} {} \\end{{aligned}}",
        lines.join(" \\\\ ")
    )
}

/// Typst math for a list of equations `leftᵢ = valueᵢ` (left sides given as Typst math), the
/// counterpart of [`print_latex_aligned_equations`]: `&=` alignment points and `\` line
/// breaks.
///
/// ```
/// use symlab_cas::{print_typst_aligned_equations, sym};
/// let [a, b] = [sym("a"), sym("b")];
/// let rows = [("M_(11)".to_string(), a + b), ("M_(12)".to_string(), a * b)];
/// assert_eq!(
///     print_typst_aligned_equations(&rows, 60),
///     "M_(11) &= a + b \\\nM_(12) &= a b"
/// );
/// ```
pub fn print_typst_aligned_equations(rows: &[(String, Expr)], max_width: usize) -> String {
    let lines: Vec<String> = rows
        .iter()
        .flat_map(|(left, value)| typst_aligned_rows(Some(left), *value, max_width))
        .collect();
    lines.join(" \\\n")
}

/// Typst math for display: like [`print_typst`], with sums wider than `max_width` plain
/// characters broken over lines (`\` line breaks, `&` alignment points).
pub fn print_typst_display(value: Expr, max_width: usize) -> String {
    typst_display_with_prefix(None, value, max_width)
}

fn typst_display_with_prefix(left_side: Option<String>, value: Expr, max_width: usize) -> String {
    if broken_sum_lines(value, max_width).is_none() {
        return match left_side {
            Some(left) => format!("{left} = {}", print_typst(value)),
            None => print_typst(value),
        };
    }
    typst_aligned_rows(left_side.as_deref(), value, max_width).join(" \\\n")
}

/// The lines of `left = value` (or of `value` alone) for Typst: `&` alignment points,
/// continuation lines indented and starting with their sign.
fn typst_aligned_rows(left_side: Option<&str>, value: Expr, max_width: usize) -> Vec<String> {
    let Some(lines) = broken_sum_lines(value, max_width) else {
        return vec![match left_side {
            Some(left) => format!("{left} &= {}", print_typst(value)),
            None => format!("& {}", print_typst(value)),
        }];
    };
    let (first, rest) = render_lines(lines, |line| {
        let mut out = String::new();
        typst::render(line, &mut out);
        out
    });
    let mut rows = vec![match left_side {
        Some(left) => format!("{left} &= {first}"),
        None => format!("& {first}"),
    }];
    let indent = if left_side.is_some() { "& quad" } else { "&" };
    for (negative, line) in rest {
        let sign = if negative { "-" } else { "+" };
        rows.push(format!("{indent} {sign} {line}"));
    }
    rows
}

impl Expr {
    /// LaTeX for display math with long sums broken, see [`print_latex_display`].
    pub fn to_latex_display(self) -> String {
        print_latex_display(self, DISPLAY_LINE_WIDTH)
    }

    /// Typst for display math with long sums broken, see [`print_typst_display`].
    pub fn to_typst_display(self) -> String {
        print_typst_display(self, DISPLAY_LINE_WIDTH)
    }

    /// LaTeX math, see [`print_latex`].
    pub fn to_latex(self) -> String {
        print_latex(self)
    }

    /// Typst math, see [`print_typst`].
    pub fn to_typst(self) -> String {
        print_typst(self)
    }

    /// Plain Unicode text, see [`print_plain`].
    pub fn to_plain(self) -> String {
        print_plain(self)
    }

    /// The ASCII input form, see [`print_input`].
    pub fn to_input(self) -> String {
        print_input(self)
    }
}

impl Equation {
    /// LaTeX for display math, `lhs = rhs` with a long right-hand side broken across aligned
    /// lines.
    pub fn to_latex_display(&self) -> String {
        latex_display_with_prefix(Some(print_latex(self.lhs)), self.rhs, DISPLAY_LINE_WIDTH)
    }

    /// Typst for display math, `lhs = rhs` with a long right-hand side broken across aligned
    /// lines.
    pub fn to_typst_display(&self) -> String {
        typst_display_with_prefix(Some(print_typst(self.lhs)), self.rhs, DISPLAY_LINE_WIDTH)
    }

    /// LaTeX math, `lhs = rhs`.
    pub fn to_latex(&self) -> String {
        format!("{} = {}", print_latex(self.lhs), print_latex(self.rhs))
    }

    /// Typst math, `lhs = rhs`.
    pub fn to_typst(&self) -> String {
        format!("{} = {}", print_typst(self.lhs), print_typst(self.rhs))
    }

    /// Plain Unicode text, `lhs = rhs`.
    pub fn to_plain(&self) -> String {
        format!("{} = {}", print_plain(self.lhs), print_plain(self.rhs))
    }

    /// The ASCII input form, `lhs = rhs`, which [`crate::parse()`] reads back.
    pub fn to_input(&self) -> String {
        format!("{} = {}", print_input(self.lhs), print_input(self.rhs))
    }
}
