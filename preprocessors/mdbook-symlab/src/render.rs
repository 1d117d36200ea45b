//! What replaces a block in the chapter: its visible code and its outputs, for one renderer.
//!
//! For HTML every formula is MathML made here (no script at view time), every text is
//! escaped, and Markdown from `md!` stays Markdown so mdBook renders it. For the `test`
//! renderer the code is handed on as `rust,ignore`, so `mdbook test` does not try to compile
//! it with rustdoc.
//!
//! **Invariant:** replacements are self-contained Markdown: they begin and end with a blank
//! line, raw HTML blocks contain no blank lines, and nothing a block printed can open or close
//! an element of the page.

use symlab_outputs::{Cell, Formula, Record, math_placeholder};

use crate::blocks::{CodeLine, SymlabBlock};
use crate::math::{escape_html, latex_to_mathml};
use crate::run::Shown;

/// Which output a replacement is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Target {
    /// The HTML site.
    Html,
    /// `mdbook test` and other renderers that only need the code.
    CodeOnly,
}

impl Target {
    /// The target for an mdBook renderer name.
    pub fn for_renderer(renderer: &str) -> Target {
        match renderer {
            "html" => Target::Html,
            _ => Target::CodeOnly,
        }
    }
}

/// The visible lines of a block (hidden `# ` lines removed).
pub fn visible_code(block: &SymlabBlock) -> String {
    block
        .lines
        .iter()
        .filter_map(|line| match CodeLine::classify(line) {
            CodeLine::Visible(code) => Some(code),
            CodeLine::Hidden(_) => None,
        })
        .collect::<Vec<_>>()
        .join("\n")
}

/// The Markdown that replaces `block`, given what it showed.
pub fn render_block(
    block: &SymlabBlock,
    shown: &[Shown],
    target: Target,
) -> Result<String, String> {
    let mut out = String::from("\n");
    let code = visible_code(block);
    let show_code = !block.options.hide || target == Target::CodeOnly;
    if show_code && !code.trim().is_empty() {
        let fence = longest_backtick_run(&code).max(2) + 1;
        let fence = "`".repeat(fence);
        let language = match target {
            Target::Html => "rust,noplayground",
            Target::CodeOnly => "rust,ignore",
        };
        out.push_str(&format!("{fence}{language}\n{code}\n{fence}\n\n"));
    }
    if target == Target::CodeOnly || shown.is_empty() {
        return Ok(out);
    }
    out.push_str("<div class=\"symlab-outputs\">\n\n");
    let mut pending_text = String::new();
    for item in shown {
        if let Shown::Text { text } = item {
            pending_text.push_str(text);
            continue;
        }
        flush_text(&mut out, &mut pending_text);
        if let Shown::Record { record } = item {
            out.push_str(&render_record(record)?);
            out.push_str("\n\n");
        }
    }
    flush_text(&mut out, &mut pending_text);
    out.push_str("</div>\n\n");
    Ok(out)
}

fn flush_text(out: &mut String, pending_text: &mut String) {
    if pending_text.is_empty() {
        return;
    }
    let text = pending_text.trim_end_matches('\n');
    out.push_str(&format!(
        "<pre class=\"symlab-stdout\">{}</pre>\n\n",
        escape_pre(text)
    ));
    pending_text.clear();
}

/// Escapes preformatted text; blank lines inside an HTML block are fine in `<pre>`, which ends
/// only at `</pre>`, but `</pre>` itself in the text must not end it early: escaping `<` does that.
fn escape_pre(text: &str) -> String {
    escape_html(text)
}

fn longest_backtick_run(text: &str) -> usize {
    let mut longest = 0;
    let mut current = 0;
    for character in text.chars() {
        if character == '`' {
            current += 1;
            longest = longest.max(current);
        } else {
            current = 0;
        }
    }
    longest
}

fn mathml(formula: &Formula, display: bool) -> Result<String, String> {
    latex_to_mathml(&formula.latex, display).map_err(|error| {
        format!(
            "the engine printed LaTeX that cannot be typeset ({error}): {}",
            formula.latex
        )
    })
}

fn render_record(record: &Record) -> Result<String, String> {
    Ok(match record {
        Record::Math { label, formula } => {
            let formula = match label {
                Some(label) => Formula {
                    latex: format!("{} = {}", label.latex, formula.latex),
                    typst: format!("{} = {}", label.typst, formula.typst),
                    text: format!("{} = {}", label.text, formula.text),
                },
                None => formula.clone(),
            };
            format!(
                "<div class=\"symlab-math\">{}</div>",
                mathml(&formula, true)?
            )
        }
        Record::Text { text } => format!("<pre class=\"symlab-text\">{}</pre>", escape_pre(text)),
        Record::Markdown {
            markdown,
            inline_math,
        } => {
            let mut text = markdown.clone();
            for (index, formula) in inline_math.iter().enumerate() {
                text = text.replace(&math_placeholder(index), &mathml(formula, false)?);
            }
            prose_math_to_mathml(&text)?
        }
        Record::Table {
            header,
            rows,
            caption,
        } => {
            let mut html = String::from("<div class=\"symlab-table\"><table><thead><tr>");
            for cell in header {
                html.push_str(&format!("<th>{}</th>", render_cell(cell)?));
            }
            html.push_str("</tr></thead><tbody>");
            for row in rows {
                html.push_str("<tr>");
                for cell in row {
                    html.push_str(&format!("<td>{}</td>", render_cell(cell)?));
                }
                html.push_str("</tr>");
            }
            html.push_str("</tbody></table>");
            if let Some(caption) = caption {
                html.push_str(&format!(
                    "<p class=\"symlab-caption\">{}</p>",
                    escape_html(caption)
                ));
            }
            html.push_str("</div>");
            html
        }
        Record::Figure { svg, caption } => {
            let svg: Vec<&str> = svg.lines().filter(|line| !line.trim().is_empty()).collect();
            let mut html = format!("<figure class=\"symlab-figure\">{}", svg.join("\n"));
            if let Some(caption) = caption {
                html.push_str(&format!(
                    "<figcaption>{}</figcaption>",
                    escape_html(caption)
                ));
            }
            html.push_str("</figure>");
            html
        }
        Record::ExpectedFailure { message } => {
            format!(
                "<pre class=\"symlab-error\">error: {}</pre>",
                escape_pre(message)
            )
        }
        Record::BlockStart { .. }
        | Record::Failure { .. }
        | Record::UnexpectedSuccess
        | Record::ChapterEnd => String::new(),
    })
}

fn render_cell(cell: &Cell) -> Result<String, String> {
    match cell {
        Cell::Text { text } => Ok(escape_html(text)),
        Cell::Math { formula } => mathml(formula, false),
    }
}

/// Converts the `$...$` and `$$...$$` math in a piece of Markdown prose to MathML.
pub fn prose_math_to_mathml(markdown: &str) -> Result<String, String> {
    let scan = crate::blocks::scan_chapter(markdown).map_err(|error| error.message)?;
    let mut replacements = Vec::new();
    for math in &scan.math {
        let mathml = latex_to_mathml(&math.latex, math.display).map_err(|error| {
            format!(
                "line {}: this formula cannot be typeset ({error}): {}",
                math.line, math.latex
            )
        })?;
        replacements.push((math.range.clone(), mathml));
    }
    Ok(splice(markdown, replacements))
}

/// Replaces non-overlapping byte ranges (given in ascending order) of `text`.
pub fn splice(text: &str, replacements: Vec<(std::ops::Range<usize>, String)>) -> String {
    let mut out = String::with_capacity(text.len());
    let mut position = 0;
    for (range, replacement) in replacements {
        out.push_str(&text[position..range.start]);
        out.push_str(&replacement);
        position = range.end;
    }
    out.push_str(&text[position..]);
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::blocks::scan_chapter;

    fn block(source: &str) -> SymlabBlock {
        scan_chapter(source).unwrap().blocks.remove(0)
    }

    #[test]
    fn hidden_lines_are_removed_and_outputs_follow_the_code() {
        let block = block("```rust,symlab\n# let hidden = 1;\nshow!(hidden);\n```\n");
        let shown = vec![Shown::Text {
            text: "<b>printed</b>\n".into(),
        }];
        let html = render_block(&block, &shown, Target::Html).unwrap();
        assert!(
            html.contains("```rust,noplayground\nshow!(hidden);\n```"),
            "{html}"
        );
        assert!(!html.contains("let hidden"), "{html}");
        assert!(html.contains("&lt;b&gt;printed&lt;/b&gt;"), "{html}");
    }

    #[test]
    fn a_hidden_block_shows_only_its_outputs() {
        let block = block("```rust,symlab,hide\nshow!(1);\n```\n");
        let shown = vec![Shown::Record {
            record: Record::Math {
                label: None,
                formula: Formula {
                    latex: "1".into(),
                    typst: "1".into(),
                    text: "1".into(),
                },
            },
        }];
        let html = render_block(&block, &shown, Target::Html).unwrap();
        assert!(!html.contains("show!"), "{html}");
        assert!(html.contains("<math"), "{html}");
    }

    #[test]
    fn the_test_renderer_gets_ignored_code_only() {
        let block = block("```rust,symlab,hide\nshow!(1);\n```\n");
        let rendered = render_block(&block, &[], Target::CodeOnly).unwrap();
        assert!(
            rendered.contains("```rust,ignore\nshow!(1);\n```"),
            "{rendered}"
        );
    }

    #[test]
    fn html_in_tables_and_labels_is_text() {
        let record = Record::Table {
            header: vec![Cell::Text {
                text: "<script>alert(1)</script>".into(),
            }],
            rows: vec![],
            caption: None,
        };
        let html = render_record(&record).unwrap();
        assert!(!html.contains("<script>"), "{html}");
    }

    #[test]
    fn inline_math_placeholders_become_mathml() {
        let record = Record::Markdown {
            markdown: format!("The value is {} and $x_1$.", math_placeholder(0)),
            inline_math: vec![Formula {
                latex: "\\frac{47}{31}".into(),
                typst: "47/31".into(),
                text: "47/31".into(),
            }],
        };
        let html = render_record(&record).unwrap();
        assert!(html.contains("<mfrac>"), "{html}");
        assert!(!html.contains('$'), "{html}");
    }
}
