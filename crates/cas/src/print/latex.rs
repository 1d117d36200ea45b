//! The LaTeX back end (for KaTeX in the HTML book).
//!
//! Invariant: renders a [`Layout`] exactly as laid out; it adds no parentheses
//! of its own except around function arguments and delimiters it owns.

use crate::expr::FunctionKind;
use crate::print::layout::Layout;
use crate::print::names;

pub(crate) fn render(layout: &Layout, out: &mut String) {
    crate::stack::deep(|| render_level(layout, out));
}

/// One level of [`render`].
fn render_level(layout: &Layout, out: &mut String) {
    match layout {
        Layout::Integer(digits) => out.push_str(digits),
        Layout::Float(text) => out.push_str(&float_latex(text)),
        Layout::Symbol(name) => out.push_str(&names::latex_name(name)),
        Layout::Applied {
            name,
            derivative_order,
            argument,
            show_argument,
        } => {
            let parts = names::split(name);
            let base = names::latex_base(parts.base);
            let subscript = names::latex_subscript(parts.subscript);
            match derivative_order {
                0 => out.push_str(&format!("{base}{subscript}")),
                1 => out.push_str(&format!("\\dot{{{base}}}{subscript}")),
                2 => out.push_str(&format!("\\ddot{{{base}}}{subscript}")),
                order => out.push_str(&format!("{base}{subscript}^{{({order})}}")),
            }
            if *show_argument {
                parenthesised(std::slice::from_ref(&**argument), out);
            }
        }
        Layout::Sum(terms) => {
            for (index, (negative, term)) in terms.iter().enumerate() {
                match (index, negative) {
                    (0, true) => out.push('-'),
                    (0, false) => {}
                    (_, true) => out.push_str(" - "),
                    (_, false) => out.push_str(" + "),
                }
                render(term, out);
            }
        }
        Layout::Product(factors) => {
            for (index, factor) in factors.iter().enumerate() {
                if index > 0 {
                    if starts_with_digit(factor) {
                        out.push_str(" \\cdot ");
                    } else {
                        out.push(' ');
                    }
                }
                render(factor, out);
            }
        }
        Layout::Fraction(numerator, denominator) => {
            out.push_str("\\frac{");
            render(numerator, out);
            out.push_str("}{");
            render(denominator, out);
            out.push('}');
        }
        Layout::Power(..) if layout.as_power_of_trig_call().is_some() => {
            if let Some((kind, args, exponent)) = layout.as_power_of_trig_call() {
                out.push_str(function_name(kind));
                out.push_str("^{");
                render(exponent, out);
                out.push('}');
                parenthesised(args, out);
            }
        }
        Layout::Power(base, exponent) => {
            render(base, out);
            out.push_str("^{");
            match &**exponent {
                // A numeric fraction in an exponent reads better inline: x^{1/3}.
                Layout::Fraction(numerator, denominator)
                    if matches!(**numerator, Layout::Integer(_))
                        && matches!(**denominator, Layout::Integer(_)) =>
                {
                    render(numerator, out);
                    out.push('/');
                    render(denominator, out);
                }
                other => render(other, out),
            }
            out.push('}');
        }
        Layout::Sqrt(inner) => {
            out.push_str("\\sqrt{");
            render(inner, out);
            out.push('}');
        }
        Layout::Exp(inner) => {
            out.push_str("\\mathrm{e}^{");
            render(inner, out);
            out.push('}');
        }
        Layout::Call(kind, args) => {
            out.push_str(function_name(*kind));
            parenthesised(args, out);
        }
        Layout::Abs(inner) => {
            let (open, close) = if is_tall(inner) {
                ("\\left|", "\\right|")
            } else {
                ("|", "|")
            };
            out.push_str(open);
            render(inner, out);
            out.push_str(close);
        }
        Layout::Group(inner) => parenthesised(std::slice::from_ref(&**inner), out),
        Layout::Negate(inner) => {
            out.push('-');
            render(inner, out);
        }
    }
}

/// Renders `parts` separated by commas in parentheses. The parentheses grow with their
/// content (`\\left( … \\right)`) only when it is taller than a line of text; around plain
/// content, growing delimiters add space that a reader sees as a gap.
fn parenthesised(parts: &[Layout], out: &mut String) {
    let tall = parts.iter().any(is_tall);
    out.push_str(if tall { "\\left(" } else { "(" });
    for (index, part) in parts.iter().enumerate() {
        if index > 0 {
            out.push_str(", ");
        }
        render(part, out);
    }
    out.push_str(if tall { "\\right)" } else { ")" });
}

/// True if `layout` contains a built-up fraction or a root, outside exponents (which are set
/// small and inline).
fn is_tall(layout: &Layout) -> bool {
    crate::stack::deep(|| is_tall_level(layout))
}

/// One level of [`is_tall`].
fn is_tall_level(layout: &Layout) -> bool {
    match layout {
        Layout::Fraction(..) | Layout::Sqrt(_) => true,
        Layout::Integer(_) | Layout::Float(_) | Layout::Symbol(_) => false,
        Layout::Applied {
            argument,
            show_argument,
            ..
        } => *show_argument && is_tall(argument),
        Layout::Sum(terms) => terms.iter().any(|(_, term)| is_tall(term)),
        Layout::Product(factors) | Layout::Call(_, factors) => factors.iter().any(is_tall),
        Layout::Power(base, _) => is_tall(base),
        Layout::Exp(_) => false,
        Layout::Abs(inner) | Layout::Group(inner) | Layout::Negate(inner) => is_tall(inner),
    }
}

/// True if the rendering of `layout` begins with a digit, where juxtaposition
/// would read as one number and `\cdot` is needed.
pub(crate) fn starts_with_digit(layout: &Layout) -> bool {
    match layout {
        Layout::Integer(_) | Layout::Float(_) | Layout::Fraction(..) => true,
        Layout::Power(base, _) => starts_with_digit(base),
        Layout::Product(factors) => factors.first().is_some_and(starts_with_digit),
        _ => false,
    }
}

fn function_name(kind: FunctionKind) -> &'static str {
    match kind {
        FunctionKind::Sin => "\\sin",
        FunctionKind::Cos => "\\cos",
        FunctionKind::Tan => "\\tan",
        FunctionKind::Exp => "\\exp",
        FunctionKind::Log => "\\log",
        FunctionKind::Abs => "\\operatorname{abs}",
        FunctionKind::Sign => "\\operatorname{sign}",
        FunctionKind::Atan => "\\arctan",
        FunctionKind::Atan2 => "\\operatorname{atan2}",
        FunctionKind::Heaviside => "\\operatorname{H}",
        FunctionKind::Dirac => "\\delta",
        FunctionKind::Sinh => "\\sinh",
        FunctionKind::Cosh => "\\cosh",
    }
}

/// `1e-7` → `1 \cdot 10^{-7}`; other float texts unchanged.
fn float_latex(text: &str) -> String {
    match text.split_once('e') {
        Some((mantissa, exponent)) => format!("{mantissa} \\cdot 10^{{{exponent}}}"),
        None => text.to_string(),
    }
}
