//! How the engine's values are shown: `Typeset` for expressions, equations and numbers.
//!
//! **Invariant:** every formula comes from the engine's own printers (one layout step, three
//! back ends), so LaTeX, Typst and text always agree; nothing here re-prints an expression.

use symlab_cas::{Equation, Expr, Rational};
use symlab_outputs::Formula;

use crate::typeset::Typeset;

impl Typeset for Expr {
    fn typeset(&self) -> Formula {
        Formula { latex: self.to_latex(), typst: self.to_typst(), text: self.to_plain() }
    }
}

impl Typeset for Equation {
    fn typeset(&self) -> Formula {
        Formula { latex: self.to_latex(), typst: self.to_typst(), text: self.to_plain() }
    }
}

impl Typeset for Rational {
    fn typeset(&self) -> Formula {
        Expr::from(self.clone()).typeset()
    }
}
