//! Inline values: what a chapter program runs for a `{{ expr }}` written in the prose.
//!
//! The preprocessor generates, right after the block that precedes the prose, one call of
//! [`emit_inline_value`] per inline value, with the expression converted by [`value`] (no
//! format spec) or [`formatted`] (`{{ expr:spec }}`). The program writes one
//! `Record::InlineValue` for it, and the preprocessor puts what it shows in place of the
//! `{{ … }}`.
//!
//! **Invariant:** an inline value shows exactly what the expression evaluates to: an engine
//! value through the engine's printers (as `md!`'s `math(…)` does), a number formatted by
//! Rust's `format!` with the author's spec, text as text; an expression that fails stops the
//! chapter at the inline value's line, it is never shown as something else.

use std::collections::HashMap;
use std::fmt;

use symlab_outputs::{Formula, InlineContent, Record};

use crate::report::{BlockError, emit};
use crate::typeset::Typeset;

/// A value that `{{ expr }}` can show without a format spec.
///
/// Every [`Typeset`] value shows as inline math, strings as text. Implement
/// [`inline_content`](InlineValue::inline_content), the only required method.
pub trait InlineValue {
    /// What replaces the `{{ … }}` in the prose.
    fn inline_content(&self) -> InlineContent;
}

impl<T: Typeset + ?Sized> InlineValue for T {
    fn inline_content(&self) -> InlineContent {
        InlineContent::Math {
            formula: self.typeset(),
        }
    }
}

impl InlineValue for str {
    fn inline_content(&self) -> InlineContent {
        InlineContent::Text {
            text: self.to_string(),
        }
    }
}

impl InlineValue for &str {
    fn inline_content(&self) -> InlineContent {
        (**self).inline_content()
    }
}

impl InlineValue for String {
    fn inline_content(&self) -> InlineContent {
        self.as_str().inline_content()
    }
}

/// A value that `{{ expr:spec }}` can format: a number, or an engine expression that
/// evaluates to one (it must have no symbols left).
///
/// Implement [`inline_number`](InlineNumber::inline_number), the only required method.
pub trait InlineNumber {
    /// The number that the spec formats.
    type Number: fmt::Display + fmt::LowerExp;

    /// The number, or why there is none.
    fn inline_number(&self) -> Result<Self::Number, BlockError>;
}

macro_rules! inline_numbers {
    ($($number:ty),*) => {$(
        impl InlineNumber for $number {
            type Number = $number;

            fn inline_number(&self) -> Result<$number, BlockError> {
                Ok(*self)
            }
        }
    )*};
}
inline_numbers!(
    f64, f32, i8, i16, i32, i64, i128, isize, u8, u16, u32, u64, u128, usize
);

impl InlineNumber for symlab_cas::Expr {
    type Number = f64;

    fn inline_number(&self) -> Result<f64, BlockError> {
        Ok(self.eval_f64(&HashMap::new())?)
    }
}

impl<T: InlineNumber + ?Sized> InlineNumber for &T {
    type Number = T::Number;

    fn inline_number(&self) -> Result<T::Number, BlockError> {
        (**self).inline_number()
    }
}

/// What `{{ expr }}` shows.
pub fn value<T: InlineValue + ?Sized>(value: &T) -> InlineContent {
    value.inline_content()
}

/// What `{{ expr:spec }}` shows: the number formatted by `format` (the generated
/// `|number| format!("{:spec}", number)`), as inline math. Scientific notation from the `e`
/// spec (`3.36e-5`) is set as `3.36 · 10⁻⁵`.
pub fn formatted<T: InlineNumber + ?Sized>(
    value: &T,
    format: impl FnOnce(&T::Number) -> String,
) -> Result<InlineContent, BlockError> {
    let number = value.inline_number()?;
    Ok(InlineContent::Math {
        formula: number_formula(&format(&number)),
    })
}

/// A formatted number as a formula; `m e x` (Rust's exponent notation) becomes `m · 10^x`.
fn number_formula(formatted: &str) -> Formula {
    let trimmed = formatted.trim();
    if let Some((mantissa, exponent)) = trimmed.split_once(['e', 'E'])
        && !mantissa.is_empty()
        && exponent.parse::<i32>().is_ok()
    {
        let exponent = exponent.trim_start_matches('+');
        return Formula {
            latex: format!("{mantissa} \\cdot 10^{{{exponent}}}"),
            typst: format!("{mantissa} dot 10^({exponent})"),
            text: format!("{mantissa}·10^{exponent}"),
        };
    }
    Formula {
        latex: trimmed.to_string(),
        typst: trimmed.to_string(),
        text: trimmed.to_string(),
    }
}

/// Writes inline value number `inline` (0-based, in Markdown order) of the chapter; an
/// expression that failed (`?` inside it) stops the chapter with its error, located at the
/// inline value's generated line, which the preprocessor maps to the prose.
#[track_caller]
pub fn emit_inline_value(inline: usize, computed: Result<InlineContent, BlockError>) {
    match computed {
        Ok(content) => emit(&Record::InlineValue { inline, content }),
        Err(error) => panic!("the inline value failed: {error}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn math(content: InlineContent) -> Formula {
        match content {
            InlineContent::Math { formula } => formula,
            InlineContent::Text { text } => panic!("expected math, got text {text}"),
        }
    }

    #[test]
    fn a_spec_formats_the_number_as_rust_does() {
        let kappa = 3.361_f64;
        let formula = math(formatted(&kappa, |number| format!("{number:.2}")).unwrap());
        assert_eq!(
            (formula.latex.as_str(), formula.typst.as_str()),
            ("3.36", "3.36")
        );
        let small = 0.000_033_6_f64;
        let formula = math(formatted(&small, |number| format!("{number:.2e}")).unwrap());
        assert_eq!(formula.latex, "3.36 \\cdot 10^{-5}");
        assert_eq!(formula.typst, "3.36 dot 10^(-5)");
    }

    #[test]
    fn an_expression_is_formatted_through_its_value_and_one_with_symbols_is_an_error() {
        // 47/31 = 1.516129…
        let exact = symlab_cas::rat(47, 31);
        let formula = math(formatted(&exact, |number| format!("{number:.3}")).unwrap());
        assert_eq!(formula.text, "1.516");
        assert!(formatted(&symlab_cas::sym("x"), |number| format!("{number}")).is_err());
    }

    #[test]
    fn engine_values_are_math_and_strings_are_text() {
        let formula = math(value(&symlab_cas::rat(1, 2)));
        assert_eq!(formula.latex, "\\frac{1}{2}");
        assert_eq!(
            value("a <b>"),
            InlineContent::Text {
                text: "a <b>".into()
            }
        );
        assert_eq!(
            value(&String::from("c")),
            InlineContent::Text { text: "c".into() }
        );
    }
}
