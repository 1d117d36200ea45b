//! The plain-text back ends: Unicode (`5·x₁ + 3·x₂`, `φ̇₁`) for reading, and
//! the ASCII input form (`5*x1 + 3*x2`, `phi_1'(t)`) that [`crate::parse()`]
//! reads back to the same expression.
//!
//! Invariant: the input form is exact — rationals as `p/q`, floats in Rust's
//! shortest round-trip form, undefined functions with their argument and
//! primes — so `parse(print_input(e)) == e` for expressions whose symbols have
//! no assumptions.

use crate::print::layout::Layout;
use crate::print::names;

/// Which of the two plain forms to write.
#[derive(Clone, Copy, PartialEq, Eq)]
pub(crate) enum Style {
    Unicode,
    Input,
}

fn is_atom(layout: &Layout) -> bool {
    matches!(
        layout,
        Layout::Integer(_)
            | Layout::Float(_)
            | Layout::Symbol(_)
            | Layout::Applied { .. }
            | Layout::Call(..)
            | Layout::Abs(_)
            | Layout::Group(_)
            | Layout::Sqrt(_)
            | Layout::Exp(_)
    )
}

fn render_wrapped(layout: &Layout, style: Style, out: &mut String, wrap: bool) {
    if wrap {
        out.push('(');
        render(layout, style, out);
        out.push(')');
    } else {
        render(layout, style, out);
    }
}

pub(crate) fn render(layout: &Layout, style: Style, out: &mut String) {
    crate::stack::deep(|| render_level(layout, style, out));
}

/// One level of [`render`].
fn render_level(layout: &Layout, style: Style, out: &mut String) {
    let unicode = style == Style::Unicode;
    match layout {
        Layout::Integer(digits) => out.push_str(digits),
        Layout::Float(text) => out.push_str(text),
        Layout::Symbol(name) => {
            if unicode {
                out.push_str(&names::unicode_name(name));
            } else {
                out.push_str(name);
            }
        }
        Layout::Applied {
            name,
            derivative_order,
            argument,
            show_argument,
        } => {
            if unicode {
                let parts = names::split(name);
                let base = names::unicode_base(parts.base);
                let subscript = names::unicode_subscript(parts.subscript);
                match derivative_order {
                    0 => out.push_str(&format!("{base}{subscript}")),
                    1 => out.push_str(&format!("{base}\u{307}{subscript}")),
                    2 => out.push_str(&format!("{base}\u{308}{subscript}")),
                    order => out.push_str(&format!(
                        "{base}{subscript}⁽{}⁾",
                        names::superscript_integer(&order.to_string())
                    )),
                }
                if *show_argument {
                    out.push('(');
                    render(argument, style, out);
                    out.push(')');
                }
            } else {
                out.push_str(name);
                for _ in 0..*derivative_order {
                    out.push('\'');
                }
                out.push('(');
                render(argument, style, out);
                out.push(')');
            }
        }
        Layout::Sum(terms) => {
            let minus = if unicode { "−" } else { "-" };
            for (index, (negative, term)) in terms.iter().enumerate() {
                match (index, negative) {
                    (0, true) => out.push_str(minus),
                    (0, false) => {}
                    (_, true) => out.push_str(&format!(" {minus} ")),
                    (_, false) => out.push_str(" + "),
                }
                render(term, style, out);
            }
        }
        Layout::Product(factors) => {
            for (index, factor) in factors.iter().enumerate() {
                if index > 0 {
                    out.push_str(if unicode { "·" } else { "*" });
                }
                // A fraction factor such as 1/2 needs no group on the left
                // (left-associative), but does after another factor.
                let wrap = matches!(factor, Layout::Fraction(..)) && index > 0;
                render_wrapped(factor, style, out, wrap);
            }
        }
        Layout::Fraction(numerator, denominator) => {
            render_wrapped(
                numerator,
                style,
                out,
                matches!(**numerator, Layout::Sum(_) | Layout::Negate(_)),
            );
            out.push('/');
            let power = matches!(**denominator, Layout::Power(..));
            render_wrapped(denominator, style, out, !(is_atom(denominator) || power));
        }
        Layout::Power(base, exponent) => {
            render_wrapped(base, style, out, !is_atom(base));
            match (&**exponent, unicode) {
                (Layout::Integer(digits), true) => {
                    out.push_str(&names::superscript_integer(digits))
                }
                _ => {
                    out.push('^');
                    let wrap = !matches!(
                        **exponent,
                        Layout::Integer(_) | Layout::Float(_) | Layout::Symbol(_)
                    );
                    render_wrapped(exponent, style, out, wrap);
                }
            }
        }
        Layout::Sqrt(inner) => {
            if unicode {
                out.push('√');
                render_wrapped(inner, style, out, !is_atom(inner));
            } else {
                out.push_str("sqrt(");
                render(inner, style, out);
                out.push(')');
            }
        }
        Layout::Exp(inner) => {
            if unicode {
                out.push_str("e^");
                let wrap = !matches!(**inner, Layout::Integer(_) | Layout::Symbol(_));
                render_wrapped(inner, style, out, wrap);
            } else {
                out.push_str("exp(");
                render(inner, style, out);
                out.push(')');
            }
        }
        Layout::Call(kind, args) => {
            out.push_str(kind.name());
            out.push('(');
            for (index, arg) in args.iter().enumerate() {
                if index > 0 {
                    out.push_str(", ");
                }
                render(arg, style, out);
            }
            out.push(')');
        }
        Layout::Abs(inner) => {
            if unicode {
                out.push('|');
                render(inner, style, out);
                out.push('|');
            } else {
                out.push_str("abs(");
                render(inner, style, out);
                out.push(')');
            }
        }
        Layout::Group(inner) => render_wrapped(inner, style, out, true),
        Layout::Negate(inner) => {
            out.push_str(if unicode { "−" } else { "-" });
            render_wrapped(inner, style, out, matches!(**inner, Layout::Sum(_)));
        }
    }
}
