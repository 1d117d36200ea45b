//! LaTeX to MathML at build time, so the published pages need no script and no network.
//!
//! **Invariant:** the MathML returned contains no blank line and no character that Markdown
//! would interpret (`*`, `_`, `` ` ``, `[`, `]`, `\`, `$`, `~`) outside tags; those are written
//! as numeric character references. It can therefore be spliced into Markdown prose or HTML
//! blocks unchanged.

use pulldown_latex::config::DisplayMode;
use pulldown_latex::{Parser, RenderConfig, Storage, push_mathml};

/// Renders LaTeX math to a `<math>` element; an error names what the LaTeX parser rejected.
pub fn latex_to_mathml(latex: &str, display: bool) -> Result<String, String> {
    let latex = group_operator_names_under_scripts(latex);
    let storage = Storage::new();
    let parser = Parser::new(&latex, &storage);
    let mut events = Vec::new();
    for event in parser {
        match event {
            Ok(event) => events.push(Ok::<_, pulldown_latex::ParserError>(event)),
            Err(error) => return Err(error.to_string()),
        }
    }
    let config = RenderConfig {
        display_mode: if display {
            DisplayMode::Block
        } else {
            DisplayMode::Inline
        },
        ..RenderConfig::default()
    };
    let mut mathml = String::new();
    push_mathml(&mut mathml, events.into_iter(), config).map_err(|error| error.to_string())?;
    // pulldown-latex writes the spaces `\ ` and `~` as the entity `&nbsp;` inside text it
    // escapes again, which would show the letters "&nbsp;" on the page; a numeric reference to
    // the no-break space is what was meant.
    let mathml = mathml.replace("&amp;nbsp;", "&#160;");
    Ok(protect_from_markdown(&mathml))
}

/// Operator names that pulldown-latex sets with a leading thin space of their own.
const OPERATOR_NAMES: [&str; 16] = [
    "sin", "cos", "tan", "cot", "sec", "csc", "sinh", "cosh", "tanh", "arcsin", "arccos", "arctan",
    "log", "ln", "exp", "det",
];

/// Writes `\cos^{2}` as `{\cos}^{2}` (and so for every name in [`OPERATOR_NAMES`] directly
/// followed by `^` or `_`). pulldown-latex puts the operator's leading thin space inside the
/// script element, which then has three children instead of two and shows the exponent as a
/// second base ("cos2"); in a group the space and the name form one base. LaTeX sets both
/// spellings alike.
fn group_operator_names_under_scripts(latex: &str) -> String {
    let mut grouped = String::with_capacity(latex.len());
    let mut rest = latex;
    while let Some(position) = rest.find('\\') {
        grouped.push_str(&rest[..position]);
        let after = &rest[position + 1..];
        let name_length = after
            .find(|character: char| !character.is_ascii_alphabetic())
            .unwrap_or(after.len());
        let name = &after[..name_length];
        let scripted = after[name_length..].starts_with(['^', '_']);
        if name_length == 0 {
            // An escaped symbol such as `\\` or `\{`: copy it whole, so the character after
            // the backslash is never read as the start of a command.
            let symbol_length = after.chars().next().map_or(0, char::len_utf8);
            grouped.push('\\');
            grouped.push_str(&after[..symbol_length]);
            rest = &after[symbol_length..];
            continue;
        }
        if scripted && OPERATOR_NAMES.contains(&name) {
            grouped.push_str(&format!("{{\\{name}}}"));
        } else {
            grouped.push('\\');
            grouped.push_str(name);
        }
        rest = &after[name_length..];
    }
    grouped.push_str(rest);
    grouped
}

/// Replaces Markdown-significant characters in text content by character references and
/// newlines by spaces.
fn protect_from_markdown(markup: &str) -> String {
    let mut protected = String::with_capacity(markup.len());
    let mut inside_tag = false;
    for character in markup.chars() {
        match character {
            '<' => {
                inside_tag = true;
                protected.push(character);
            }
            '>' => {
                inside_tag = false;
                protected.push(character);
            }
            '\n' | '\r' => protected.push(' '),
            '*' | '_' | '`' | '[' | ']' | '\\' | '$' | '~' if !inside_tag => {
                protected.push_str(&format!("&#{};", character as u32));
            }
            _ => protected.push(character),
        }
    }
    protected
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A power of a named function is one superscript with the name as its base.
    #[test]
    fn a_power_of_a_named_function_has_the_name_as_its_base() {
        assert_eq!(
            super::group_operator_names_under_scripts(
                "a \\cos^{2}(x) + \\cosh(y) + \\sin_1 \\\\ \\log x"
            ),
            "a {\\cos}^{2}(x) + \\cosh(y) + {\\sin}_1 \\\\ \\log x"
        );
        let mathml = latex_to_mathml("\\cos^{2}(x)", false).unwrap();
        let superscript = &mathml[mathml.find("<msup>").unwrap()..mathml.find("</msup>").unwrap()];
        assert!(superscript.starts_with("<msup><mrow>"), "{mathml}");
        assert!(
            superscript.contains("<mi>cos</mi></mrow><mn>2</mn>")
                || superscript.contains("<mi>cos</mi></mrow><mrow><mn>2</mn>"),
            "{mathml}"
        );
    }

    #[test]
    fn fractions_become_mathml_fractions() {
        let mathml = latex_to_mathml("\\frac{47}{31}", false).unwrap();
        assert!(mathml.starts_with("<math"), "{mathml}");
        assert!(mathml.contains("<mfrac>"), "{mathml}");
        assert!(mathml.contains("47") && mathml.contains("31"), "{mathml}");
    }

    #[test]
    fn display_math_is_marked_as_block() {
        let mathml = latex_to_mathml("x^2", true).unwrap();
        assert!(mathml.contains("display=\"block\""), "{mathml}");
    }

    #[test]
    fn markdown_characters_in_text_content_are_references() {
        let mathml = latex_to_mathml("a * b", false).unwrap();
        assert!(!mathml.contains('*'), "{mathml}");
        assert!(!mathml.contains('\n'));
    }

    #[test]
    fn malformed_latex_is_an_error() {
        assert!(latex_to_mathml("\\frac{1}{", false).is_err());
    }

    #[test]
    fn latex_spaces_become_spaces_not_visible_entities() {
        for latex in ["a,\\ b", "a~b", "a\\,b\\;c\\quad d"] {
            let mathml = latex_to_mathml(latex, false).unwrap();
            assert!(!mathml.contains("nbsp"), "{latex}: {mathml}");
        }
    }
}
