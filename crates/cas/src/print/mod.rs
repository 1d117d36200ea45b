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

/// The ASCII input form that [`crate::parse`] reads back, e.g. `x/(2*alpha)`.
pub fn print_input(value: Expr) -> String {
    let mut out = String::new();
    plain::render(&layout::layout(value), plain::Style::Input, &mut out);
    out
}

impl Expr {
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

    /// The ASCII input form, `lhs = rhs`, which [`crate::parse`] reads back.
    pub fn to_input(&self) -> String {
        format!("{} = {}", print_input(self.lhs), print_input(self.rhs))
    }
}
