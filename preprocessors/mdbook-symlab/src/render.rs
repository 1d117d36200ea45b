//! What replaces a block in the chapter: its visible code and its outputs, for one renderer.
//!
//! For HTML every formula is MathML made here (no script at view time), every text is
//! escaped, and Markdown from `md!` stays Markdown so mdBook renders it. For the `test`
//! renderer the code is handed on as `rust,ignore`, so `mdbook test` does not try to compile
//! it with rustdoc.
//!
//! For the `pdf` renderer (`crates/pdf`) outputs become Typst, written here from the records'
//! Typst forms (the engine's own Typst printer, never converted from LaTeX). The exchange format
//! (its markers written and read by `symlab_outputs::pdf_exchange`, for both sides):
//! - the code as a fenced block with info string `rust,symlab-source` (the renderer may drop it);
//! - each output as a fenced block with info string `symlab-typst` whose body is Typst markup,
//!   calling only `symlab-equation`, `symlab-output`, `symlab-error`, `symlab-table`,
//!   `symlab-figure`, `symlab-filmstrip` (an animated figure's still frames as an array of
//!   `(svg, label)` pairs), `symlab-figure-removed` (a step of the figure counter where the
//!   handout left a figure out) and `symlab-numbered-equation` (a labelled formula with its
//!   number), which the PDF renderer defines, and `#metadata(none) <LABEL>` before a labelled
//!   output, the target of references;
//! - an author's labelled display as `$$…$$<!--symlab-equation:LABEL:(NUMBER)-->`, and a
//!   reference as the Markdown link `[NUMBER TEXT](symlab-ref:LABEL)` (see
//!   [`crate::cross_references`]);
//! - an engine formula inside `md!` prose as the inline HTML comment
//!   `<!--symlab-typst:MATH-->`, MATH being Typst math with `%`, `-`, `<`, `>` and newlines
//!   percent-encoded;
//! - after each block, an HTML comment `<!-- symlab-source-line N -->` saying that the text after
//!   it is line N of the chapter's file, so that the renderer can name lines of the Markdown
//!   source in its errors.
//!
//! Author-written `$…$` math is left in place for the PDF renderer, which converts it.
//!
//! **Invariant:** replacements are self-contained Markdown: they begin and end with a blank
//! line, raw HTML blocks contain no blank lines, and nothing a block printed can open or close
//! an element of the page.

use symlab_outputs::pdf_exchange::{self, longest_backtick_run};
use symlab_outputs::{Cell, Formula, Record, escape_markup, math_placeholder, typst_string};

use crate::blocks::{ChapterScan, CodeLine, SymlabBlock};
use crate::cross_references::{self as references, ChapterNumbers, Numbered};
use crate::math::latex_to_mathml;
use crate::run::{ChapterOutputs, Shown};
use crate::solutions::{Edition, SectionKind};

/// Which output a replacement is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Target {
    /// The HTML site.
    Html,
    /// The PDF renderer of `crates/pdf`: outputs as Typst (see the module documentation).
    Pdf,
    /// `mdbook test` and other renderers that only need the code.
    CodeOnly,
}

impl Target {
    /// The target for an mdBook renderer name.
    pub fn for_renderer(renderer: &str) -> Target {
        match renderer {
            "html" => Target::Html,
            "pdf" => Target::Pdf,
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
    render_numbered_block(block, shown, target, &ChapterNumbers::default())
}

/// [`render_block`] with the chapter's numbers: labelled formulas and tables get their number
/// and an anchor, figures their chapter's number (see [`crate::cross_references`]).
pub fn render_numbered_block(
    block: &SymlabBlock,
    shown: &[Shown],
    target: Target,
    numbers: &ChapterNumbers,
) -> Result<String, String> {
    let mut out = String::from("\n");
    let code = visible_code(block);
    let show_code = !block.options.hide || target == Target::CodeOnly;
    if show_code && !code.trim().is_empty() {
        let fence = "`".repeat(longest_backtick_run(&code).max(2) + 1);
        match target {
            Target::Html => out.push_str(&format!("{fence}rust,noplayground\n{code}\n{fence}\n\n")),
            Target::Pdf => out.push_str(&pdf_exchange::source_fence(&code)),
            Target::CodeOnly => out.push_str(&format!("{fence}rust,ignore\n{code}\n{fence}\n\n")),
        }
    }
    let shows_outputs = shown
        .iter()
        .any(|item| !crate::inline_values::is_inline_value(item));
    if target == Target::CodeOnly || !shows_outputs {
        return Ok(out);
    }
    if target == Target::Pdf {
        out.push_str(&render_pdf_outputs(shown, block.index, numbers));
        return Ok(out);
    }
    out.push_str(&format!(
        "<div class=\"symlab-outputs\"{}>\n\n",
        references::figure_chapter_style(&numbers.prefix)
    ));
    let mut pending_text = String::new();
    for (position, item) in shown.iter().enumerate() {
        if let Shown::Text { text } = item {
            pending_text.push_str(text);
            continue;
        }
        flush_text(&mut out, &mut pending_text);
        if let Shown::Record { record } = item {
            let numbered = numbers.records.get(&(block.index, position));
            out.push_str(&render_numbered_record(record, numbered)?);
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
    escape_markup(text)
}

fn mathml(formula: &Formula, display: bool) -> Result<String, String> {
    latex_to_mathml(&formula.latex, display).map_err(|error| {
        format!(
            "the engine printed LaTeX that cannot be typeset ({error}): {}",
            formula.latex
        )
    })
}

/// The HTML of a record without a number (what the tests look at).
#[cfg(test)]
fn render_record(record: &Record) -> Result<String, String> {
    render_numbered_record(record, None)
}

/// The HTML of `record`; `numbered` is its number and label.
fn render_numbered_record(record: &Record, numbered: Option<&Numbered>) -> Result<String, String> {
    let anchor = || references::html_anchor(numbered);
    Ok(match record {
        Record::Math { label, formula, .. } => {
            let formula = match label {
                Some(label) => Formula {
                    latex: format!("{} = {}", label.latex, formula.latex),
                    typst: format!("{} = {}", label.typst, formula.typst),
                    text: format!("{} = {}", label.text, formula.text),
                },
                None => formula.clone(),
            };
            match numbered {
                Some(numbered) => {
                    references::numbered_display_html("div", numbered, &mathml(&formula, true)?)
                }
                None => format!(
                    "<div class=\"symlab-math\">{}</div>",
                    mathml(&formula, true)?
                ),
            }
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
            ..
        } => {
            let mut html = format!("<div class=\"symlab-table\"{}><table><thead><tr>", anchor());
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
            html.push_str(&references::table_caption_html(
                numbered,
                caption.as_deref(),
            ));
            html.push_str("</div>");
            html
        }
        Record::Figure { svg, caption, .. } => {
            figure_html("symlab-figure", &anchor(), "", svg, caption.as_deref())
        }
        // The pause control is a checkbox: the page's style sheet stops every animation of the
        // figure while it is checked, without a script.
        Record::AnimatedFigure { svg, caption, .. } => figure_html(
            "symlab-figure symlab-animated",
            &anchor(),
            "<label class=\"symlab-pause\"><input type=\"checkbox\"> <span>pause</span></label>\n",
            svg,
            caption.as_deref(),
        ),
        Record::ExpectedFailure { message } => {
            format!(
                "<pre class=\"symlab-error\">error: {}</pre>",
                escape_pre(message)
            )
        }
        Record::BlockStart { .. }
        | Record::Failure { .. }
        | Record::UnexpectedSuccess
        | Record::InlineValue { .. }
        | Record::ChapterEnd => String::new(),
    })
}

/// The chapter with every block replaced by its code and outputs and the prose math made
/// MathML (HTML); the handout leaves out the solution blocks and sections (see
/// [`crate::solutions`]), the full book marks them and leaves out the `::: handout` sections.
pub fn render_chapter(
    content: &str,
    scan: &ChapterScan,
    outputs: Option<&ChapterOutputs>,
    target: Target,
    edition: Edition,
) -> Result<String, String> {
    render_numbered_chapter(
        content,
        scan,
        outputs,
        target,
        edition,
        &ChapterNumbers::default(),
    )
}

/// [`render_chapter`] with the chapter's numbers (see [`crate::cross_references`]): labelled
/// displays and tables show their number, figures their chapter's, and the author's
/// `{#eq-…}` after displayed math becomes the display's number and anchor.
pub fn render_numbered_chapter(
    content: &str,
    scan: &ChapterScan,
    outputs: Option<&ChapterOutputs>,
    target: Target,
    edition: Edition,
    numbers: &ChapterNumbers,
) -> Result<String, String> {
    let handout = edition == Edition::Handout;
    // What the PDF renderer needs after anything it replaced, to name source lines in errors.
    let source_line_marker = |end: usize| {
        if target == Target::Pdf {
            pdf_exchange::source_line_marker(content[..end].matches('\n').count() + 1)
        } else {
            String::new()
        }
    };
    let mut replacements: Vec<(std::ops::Range<usize>, String)> = Vec::new();
    let shown_by = |block: &SymlabBlock| -> &[Shown] {
        outputs
            .and_then(|outputs| outputs.blocks.get(block.index))
            .map(Vec::as_slice)
            .unwrap_or(&[])
    };
    for section in &scan.solutions {
        if section.kind == SectionKind::HandoutOnly {
            if section.kind.is_left_out_of(edition) {
                let removed = format!("\n{}", source_line_marker(section.range.end));
                replacements.push((section.range.clone(), removed));
            } else {
                replacements.push((section.opening.clone(), "\n".to_string()));
                let closing = format!("\n{}", source_line_marker(section.closing.end));
                replacements.push((section.closing.clone(), closing));
            }
            continue;
        }
        if handout {
            let figures: usize = scan
                .blocks
                .iter()
                .filter(|block| section.contains(&block.range))
                .map(|block| count_figures(shown_by(block)))
                .sum();
            let removed = format!(
                "\n{}{}",
                removed_figures(figures, target),
                source_line_marker(section.range.end)
            );
            replacements.push((section.range.clone(), removed));
        } else {
            replacements.push((section.opening.clone(), solution_opening(target, true)));
            replacements.push((section.closing.clone(), solution_closing(target)));
        }
    }
    for block in &scan.blocks {
        let in_section = scan.in_solution_section(&block.range);
        if handout && in_section {
            continue;
        }
        if handout && block.options.solution {
            let removed = format!(
                "\n{}{}",
                removed_figures(count_figures(shown_by(block)), target),
                source_line_marker(block.range.end)
            );
            replacements.push((block.range.clone(), removed));
            continue;
        }
        let mut replacement = render_numbered_block(block, shown_by(block), target, numbers)
            .map_err(|message| {
                format!(
                    "block {} (line {}): {message}",
                    block.index + 1,
                    block.fence_line
                )
            })?;
        if block.options.solution && !in_section {
            replacement = format!(
                "{}{replacement}{}",
                solution_opening(target, false),
                solution_closing(target)
            );
        }
        replacement.push_str(&source_line_marker(block.range.end));
        replacements.push((block.range.clone(), replacement));
    }
    for (index, math) in scan.math.iter().enumerate() {
        if target == Target::CodeOnly || handout && scan.in_solution_section(&math.range) {
            continue;
        }
        let label = numbers.math.get(&index);
        if target == Target::Pdf {
            // The PDF renderer converts the author's math itself; a marker after it says
            // which number and anchor the display gets.
            if let Some(label) = label {
                replacements.push((label.range.clone(), references::pdf_display_marker(label)));
            }
            continue;
        }
        let mathml = latex_to_mathml(&math.latex, math.display).map_err(|error| {
            format!(
                "line {}: this formula cannot be typeset ({error}): {}",
                math.line, math.latex
            )
        })?;
        match label {
            Some(label) => replacements.push((
                math.range.start..label.range.end,
                references::numbered_display_html("span", &label.numbered, &mathml),
            )),
            None => replacements.push((math.range.clone(), mathml)),
        }
    }
    crate::inline_values::push_replacements(
        content,
        scan,
        outputs,
        target,
        edition,
        &mut replacements,
    )?;
    replacements.sort_by_key(|(range, _)| range.start);
    Ok(splice(content, replacements))
}

fn count_figures(shown: &[Shown]) -> usize {
    shown
        .iter()
        .filter(|item| {
            matches!(
                item,
                Shown::Record {
                    record: Record::Figure { .. } | Record::AnimatedFigure { .. }
                }
            )
        })
        .count()
}

/// What stands in the handout for `count` figures of left-out solution parts: a step of the
/// figure counter each, showing nothing, so that every later figure keeps the number it has in
/// the full book (figures are numbered by counting, in the HTML by the `symlab-figure` CSS
/// counter, in the PDF by Typst's figure counter).
pub fn removed_figures(count: usize, target: Target) -> String {
    if count == 0 {
        return String::new();
    }
    match target {
        Target::Html => "<div class=\"symlab-figure-removed\"></div>\n\n".repeat(count),
        Target::Pdf => pdf_exchange::typst_fence(&"#symlab-figure-removed()\n".repeat(count)),
        Target::CodeOnly => String::new(),
    }
}

/// What replaces the opening of a solution part in the full book: for HTML a
/// `symlab-solution` box (with a visible "Solution" label for a `::: solution` section, none
/// for a single `solution` block); for the PDF a section's marker line becomes the line
/// `**Solution.**`, a single block's a line break, so the lines of the PDF's source stay where
/// they were.
pub fn solution_opening(target: Target, labelled: bool) -> String {
    match (target, labelled) {
        (Target::Pdf, true) => "**Solution.**\n".to_string(),
        (Target::Html, true) => {
            "<div class=\"symlab-solution\"><p class=\"symlab-solution-label\">Solution</p>\n\n"
                .to_string()
        }
        (Target::Html, false) => "\n<div class=\"symlab-solution\">\n".to_string(),
        _ => "\n".to_string(),
    }
}

/// What replaces the end of a solution part in the full book (see [`solution_opening`]).
pub fn solution_closing(target: Target) -> String {
    match target {
        Target::Html => "\n</div>\n\n".to_string(),
        _ => "\n".to_string(),
    }
}

/// The outputs of block `block_index` for the PDF renderer: Typst blocks and `md!` prose, in
/// order; a labelled output is preceded by its Typst label (`#metadata(none) <eq-…>`), which
/// references link to.
fn render_pdf_outputs(shown: &[Shown], block_index: usize, numbers: &ChapterNumbers) -> String {
    let mut out = String::new();
    let mut typst = String::new();
    let mut pending_text = String::new();
    let flush_typst = |out: &mut String, typst: &mut String| {
        if !typst.is_empty() {
            out.push_str(&pdf_exchange::typst_fence(typst));
            typst.clear();
        }
    };
    for (position, item) in shown.iter().enumerate() {
        if let Shown::Text { text } = item {
            pending_text.push_str(text);
            continue;
        }
        if !pending_text.is_empty() {
            let text = pending_text.trim_end_matches('\n');
            typst.push_str(&format!("#symlab-output({})\n", typst_string(text)));
            pending_text.clear();
        }
        let Shown::Record { record } = item else {
            continue;
        };
        let numbered = numbers.records.get(&(block_index, position));
        if let Some(label) = numbered.and_then(|numbered| numbered.label.as_ref()) {
            typst.push_str(&format!("#metadata(none) <{label}>\n"));
        }
        match record {
            Record::Math { label, formula, .. } => {
                let label = match label {
                    Some(label) => format!("$ {} $", label.typst),
                    None => "none".to_string(),
                };
                let number = numbered.map_or(String::new(), |numbered| {
                    format!("{}, ", typst_string(&format!("({})", numbered.number)))
                });
                let function = if numbered.is_some() {
                    "symlab-numbered-equation"
                } else {
                    "symlab-equation"
                };
                typst.push_str(&format!(
                    "#{function}({number}{label}, $ {} $)\n",
                    formula.typst
                ));
            }
            Record::Text { text } => {
                typst.push_str(&format!("#symlab-output({})\n", typst_string(text)));
            }
            Record::Markdown {
                markdown,
                inline_math,
            } => {
                flush_typst(&mut out, &mut typst);
                let mut text = markdown.clone();
                for (index, formula) in inline_math.iter().enumerate() {
                    let comment = pdf_exchange::inline_typst_comment(&formula.typst);
                    text = text.replace(&math_placeholder(index), &comment);
                }
                out.push_str(&text);
                out.push_str("\n\n");
            }
            Record::Table {
                header,
                rows,
                caption,
                ..
            } => {
                let cells = |cells: &[Cell]| {
                    let cells: Vec<String> = cells.iter().map(pdf_cell).collect();
                    format!("({},)", cells.join(", "))
                };
                let rows: Vec<String> = rows.iter().map(|row| cells(row)).collect();
                let number = numbered
                    .map(|numbered| format!(", number: {}", typst_string(&numbered.number)))
                    .unwrap_or_default();
                typst.push_str(&format!(
                    "#symlab-table({}, ({}), caption: {}{number})\n",
                    cells(header),
                    if rows.is_empty() {
                        String::new()
                    } else {
                        format!("{},", rows.join(", "))
                    },
                    optional_string(caption.as_deref())
                ));
            }
            Record::Figure { svg, caption, .. } => {
                typst.push_str(&format!(
                    "#symlab-figure({}, caption: {}{})\n",
                    typst_string(svg),
                    optional_string(caption.as_deref()),
                    references::figure_chapter_argument(&numbers.prefix)
                ));
            }
            Record::AnimatedFigure {
                still_frames,
                caption,
                ..
            } => {
                let frames: Vec<String> = still_frames
                    .iter()
                    .map(|frame| {
                        format!(
                            "({}, {})",
                            typst_string(&frame.svg),
                            typst_string(&frame.label)
                        )
                    })
                    .collect();
                typst.push_str(&format!(
                    "#symlab-filmstrip(({},), caption: {}{})\n",
                    frames.join(", "),
                    optional_string(caption.as_deref()),
                    references::figure_chapter_argument(&numbers.prefix)
                ));
            }
            Record::ExpectedFailure { message } => {
                typst.push_str(&format!("#symlab-error({})\n", typst_string(message)));
            }
            Record::BlockStart { .. }
            | Record::Failure { .. }
            | Record::UnexpectedSuccess
            | Record::InlineValue { .. }
            | Record::ChapterEnd => {}
        }
    }
    if !pending_text.is_empty() {
        let text = pending_text.trim_end_matches('\n');
        typst.push_str(&format!("#symlab-output({})\n", typst_string(text)));
    }
    flush_typst(&mut out, &mut typst);
    out
}

/// A figure's HTML: the SVG without blank lines (a blank line would end mdBook's HTML block),
/// after `controls`, and the caption as text.
fn figure_html(
    class: &str,
    anchor: &str,
    controls: &str,
    svg: &str,
    caption: Option<&str>,
) -> String {
    let svg: Vec<&str> = svg.lines().filter(|line| !line.trim().is_empty()).collect();
    let mut html = format!(
        "<figure class=\"{class}\"{anchor}>{controls}{}",
        svg.join("\n")
    );
    if let Some(caption) = caption {
        html.push_str(&format!(
            "<figcaption>{}</figcaption>",
            escape_markup(caption)
        ));
    }
    html.push_str("</figure>");
    html
}

fn pdf_cell(cell: &Cell) -> String {
    match cell {
        Cell::Text { text } => typst_string(text),
        Cell::Code { code } => format!("raw({})", typst_string(code)),
        Cell::Math { formula } => format!("${}$", formula.typst),
    }
}

fn optional_string(text: Option<&str>) -> String {
    text.map(typst_string).unwrap_or_else(|| "none".to_string())
}

fn render_cell(cell: &Cell) -> Result<String, String> {
    match cell {
        Cell::Text { text } => Ok(escape_markup(text)),
        Cell::Code { code } => Ok(format!("<code>{}</code>", escape_markup(code))),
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
#[path = "render_tests.rs"]
mod tests;
