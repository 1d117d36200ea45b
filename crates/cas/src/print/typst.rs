//! The Typst math back end (for the PDF), emitted directly in Typst syntax.
//!
//! Invariant: the output is valid inside `$ … $`: multi-letter words are
//! quoted so Typst does not read them as variables, and fraction operands and
//! exponents are wrapped in parentheses, which Typst drops when rendering.

use crate::expr::FunctionKind;
use crate::print::latex::starts_with_digit;
use crate::print::layout::Layout;
use crate::print::names;

pub(crate) fn render(layout: &Layout, out: &mut String) {
    crate::stack::deep(|| render_level(layout, out));
}

/// One level of [`render`].
fn render_level(layout: &Layout, out: &mut String) {
    match layout {
        Layout::Integer(digits) => out.push_str(digits),
        Layout::Float(text) => match text.split_once('e') {
            Some((mantissa, exponent)) => out.push_str(&format!("{mantissa} dot 10^({exponent})")),
            None => out.push_str(text),
        },
        Layout::Symbol(name) => out.push_str(&names::typst_name(name)),
        Layout::Applied {
            name,
            derivative_order,
            argument,
            show_argument,
        } => {
            let parts = names::split(name);
            let base = names::typst_base(parts.base);
            let subscript = names::typst_subscript(parts.subscript);
            match derivative_order {
                0 => out.push_str(&format!("{base}{subscript}")),
                1 => out.push_str(&format!("dot({base}){subscript}")),
                2 => out.push_str(&format!("dot.double({base}){subscript}")),
                order => out.push_str(&format!("{base}{subscript}^(({order}))")),
            }
            if *show_argument {
                out.push('(');
                render(argument, out);
                out.push(')');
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
                    out.push_str(if starts_with_digit(factor) {
                        " dot "
                    } else {
                        " "
                    });
                }
                render(factor, out);
            }
        }
        Layout::Fraction(numerator, denominator) => {
            render_operand(numerator, out, true);
            out.push('/');
            render_operand(denominator, out, true);
        }
        Layout::Power(..) if layout.as_power_of_trig_call().is_some() => {
            if let Some((kind, args, exponent)) = layout.as_power_of_trig_call() {
                out.push_str(function_name(kind));
                out.push('^');
                render(exponent, out);
                render_arguments(args, out);
            }
        }
        Layout::Power(base, exponent) => {
            render(base, out);
            out.push('^');
            render_operand(exponent, out, false);
        }
        Layout::Sqrt(inner) => {
            out.push_str("sqrt(");
            render(inner, out);
            out.push(')');
        }
        Layout::Exp(inner) => {
            out.push_str("e^(");
            render(inner, out);
            out.push(')');
        }
        Layout::Call(kind, args) => {
            out.push_str(function_name(*kind));
            render_arguments(args, out);
        }
        Layout::Abs(inner) => {
            out.push_str("abs(");
            render(inner, out);
            out.push(')');
        }
        Layout::Group(inner) => {
            out.push('(');
            render(inner, out);
            out.push(')');
        }
        Layout::Negate(inner) => {
            out.push('-');
            render(inner, out);
        }
    }
}

/// Renders a call's arguments, in parentheses and separated by commas.
fn render_arguments(args: &[Layout], out: &mut String) {
    out.push('(');
    for (index, arg) in args.iter().enumerate() {
        if index > 0 {
            out.push_str(", ");
        }
        render(arg, out);
    }
    out.push(')');
}

/// Renders an operand of `/` or `^`, in parentheses unless it is a single
/// token (Typst drops these parentheses when it typesets the fraction or
/// exponent).
fn render_operand(layout: &Layout, out: &mut String, in_fraction: bool) {
    let single_token = match layout {
        Layout::Integer(_) => true,
        // `sin^2(x)` is two atoms for Typst, the attached name and the group.
        Layout::Power(..) if layout.as_power_of_trig_call().is_some() => false,
        // Attachments and calls bind tighter than `/` in Typst.
        Layout::Power(..)
        | Layout::Sqrt(_)
        | Layout::Call(..)
        | Layout::Abs(_)
        | Layout::Exp(_) => in_fraction,
        Layout::Applied { .. } => in_fraction,
        Layout::Float(text) => !text.contains('e'),
        Layout::Symbol(name) => !name.contains('_') && names::split(name).subscript.is_none(),
        _ => false,
    };
    if single_token {
        render(layout, out);
    } else {
        out.push('(');
        render(layout, out);
        out.push(')');
    }
}

fn function_name(kind: FunctionKind) -> &'static str {
    match kind {
        FunctionKind::Sin => "sin",
        FunctionKind::Cos => "cos",
        FunctionKind::Tan => "tan",
        FunctionKind::Exp => "exp",
        FunctionKind::Log => "log",
        FunctionKind::Abs => "op(\"abs\")",
        FunctionKind::Sign => "op(\"sign\")",
        FunctionKind::Atan => "arctan",
        FunctionKind::Atan2 => "op(\"atan2\")",
        FunctionKind::Heaviside => "op(\"H\")",
        FunctionKind::Dirac => "delta",
        FunctionKind::Sinh => "sinh",
        FunctionKind::Cosh => "cosh",
    }
}
