//! Inline values: a `{{ expr }}` in a chapter's prose shows what `expr` evaluates to.
//!
//! `expr` is a Rust expression over the variables of the blocks above it (the blocks of a
//! chapter share one `main`), optionally followed by a format spec for numbers:
//! `{{ kappa:.3 }}` (a `:` of a path, `a::b`, is never a spec). This module finds them
//! ([`find_inline_values`]), writes the code that evaluates each one right after the block
//! before it ([`generated_lines`], called by [`crate::generate`]), checks where they stand
//! ([`check_placement`]: after a block, and in a handout not naming a solution's variables),
//! and puts what the program computed in place of the `{{ … }}` ([`push_replacements`]).
//!
//! `{{` inside inline code, code blocks, math and HTML is left alone, `\{{` is a literal `{{`,
//! and `{{#…}}` is mdBook's (`{{#include …}}`), not an inline value.
//!
//! **Invariant:** every inline value of a chapter is evaluated exactly once, after the block
//! that precedes it and before the next one; each generated line of its code maps back to the
//! prose line, so a compile error names the Markdown file, line and column, and the rendered
//! chapter holds no `{{ … }}` of an inline value, only what the program computed for it.

use std::collections::BTreeMap;
use std::ops::Range;

use pulldown_cmark::{Event, Options, Parser, Tag};
use symlab_outputs::{InlineContent, Record};

use crate::blocks::{ChapterScan, CodeLine, SymlabBlock};
use crate::error::ChapterError;
use crate::generate::LineMap;
use crate::math::latex_to_mathml;
use crate::render::Target;
use crate::run::{ChapterOutputs, Shown};
use crate::solutions::Edition;

/// One `{{ expr }}` or `{{ expr:spec }}` of a chapter's prose.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InlineExpression {
    /// 0-based index among the chapter's inline values, in Markdown order.
    pub index: usize,
    /// Byte range of the whole `{{ … }}` in the chapter text.
    pub range: Range<usize>,
    /// The Rust expression, trimmed.
    pub expression: String,
    /// The format spec after the last top-level `:`, without it (`.3` of `{{ x:.3 }}`).
    pub spec: Option<String>,
    /// 1-based line of the `{{`.
    pub line: usize,
    /// 0-based character column of the `{{` in its line.
    pub column: usize,
    /// 0-based character column of the expression's first character in its line.
    pub expression_column: usize,
    /// The block the value is evaluated after: the last one that ends before it, if any.
    pub after_block: Option<usize>,
}

impl InlineExpression {
    /// The value as the author wrote it, for messages: `{{ expr:spec }}`.
    pub fn written(&self) -> String {
        match &self.spec {
            Some(spec) => format!("{{{{ {}:{spec} }}}}", self.expression),
            None => format!("{{{{ {} }}}}", self.expression),
        }
    }
}

/// Finds the inline values of a chapter; an `{{` that does not close on its line is an error
/// at that line.
pub fn find_inline_values(
    text: &str,
    blocks: &[SymlabBlock],
) -> Result<Vec<InlineExpression>, ChapterError> {
    if !text.contains("{{") {
        return Ok(Vec::new());
    }
    let skipped = skipped_ranges(text);
    let line_starts = crate::blocks::line_starts(text);
    let bytes = text.as_bytes();
    let mut found = Vec::new();
    let mut position = 0;
    while let Some(relative) = text[position..].find("{{") {
        let start = position + relative;
        position = start + 2;
        if let Some(skip) = skipped.iter().find(|range| range.contains(&start)) {
            position = position.max(skip.end);
            continue;
        }
        if start > 0 && bytes[start - 1] == b'\\' {
            continue;
        }
        if text[start + 2..].starts_with('#') {
            continue;
        }
        let line = line_starts.partition_point(|line_start| *line_start <= start);
        let line_start = line_starts[line - 1];
        let Some(inner_length) = closing_braces(&text[start + 2..]) else {
            return Err(ChapterError::at(
                line,
                "this inline value `{{` does not close on its line: write `{{ expression }}` on one line (or `\\{{` for literal braces)".to_string(),
            ));
        };
        let inner = &text[start + 2..start + 2 + inner_length];
        let end = start + 2 + inner_length + 2;
        let (expression, spec) = split_spec(inner);
        let expression_text = expression.trim();
        if expression_text.is_empty() {
            return Err(ChapterError::at(
                line,
                "this inline value `{{ }}` is empty: write the expression to show between the braces".to_string(),
            ));
        }
        let leading = expression.len() - expression.trim_start().len();
        let column = text[line_start..start].chars().count();
        let expression_column = column + 2 + inner[..leading].chars().count();
        found.push(InlineExpression {
            index: found.len(),
            range: start..end,
            expression: expression_text.to_string(),
            spec: spec.map(str::to_string),
            line,
            column,
            expression_column,
            after_block: blocks
                .iter()
                .rev()
                .find(|block| block.range.end <= start)
                .map(|block| block.index),
        });
        position = end;
    }
    Ok(found)
}

/// Byte ranges where `{{` is not an inline value: code, math and HTML.
fn skipped_ranges(text: &str) -> Vec<Range<usize>> {
    let mut ranges = Vec::new();
    let parser =
        Parser::new_ext(text, Options::ENABLE_MATH | Options::ENABLE_TABLES).into_offset_iter();
    for (event, range) in parser {
        match event {
            Event::Start(Tag::CodeBlock(_) | Tag::HtmlBlock)
            | Event::Code(_)
            | Event::InlineMath(_)
            | Event::DisplayMath(_)
            | Event::Html(_)
            | Event::InlineHtml(_) => ranges.push(range),
            _ => {}
        }
    }
    ranges
}

/// Where a left-to-right scan of Rust expression text stands with respect to string literals,
/// so that braces, colons and quotes inside a literal are not read as syntax.
#[derive(Default)]
struct StringLiteral {
    inside: bool,
    escaped: bool,
}

impl StringLiteral {
    /// A `"` outside a literal was read: a literal starts.
    fn open(&mut self) {
        self.inside = true;
    }

    /// Whether `character` belongs to a literal (its closing quote included), updating the
    /// state; `false` means the scan reads it as expression syntax.
    fn skips(&mut self, character: char) -> bool {
        if !self.inside {
            return false;
        }
        match character {
            _ if self.escaped => self.escaped = false,
            '\\' => self.escaped = true,
            '"' => self.inside = false,
            _ => {}
        }
        true
    }
}

/// The length of the text before the `}}` that closes an inline value, on the same line;
/// braces and string literals of the expression are skipped.
fn closing_braces(rest: &str) -> Option<usize> {
    let mut depth = 0usize;
    let mut string_literal = StringLiteral::default();
    let mut characters = rest.char_indices().peekable();
    while let Some((offset, character)) = characters.next() {
        if character == '\n' {
            return None;
        }
        if string_literal.skips(character) {
            continue;
        }
        match character {
            '"' => string_literal.open(),
            '{' => depth += 1,
            '}' if depth > 0 => depth -= 1,
            '}' if characters.peek().map(|(_, next)| *next) == Some('}') => return Some(offset),
            _ => {}
        }
    }
    None
}

/// Splits `expr:spec` at the last `:` outside brackets and strings that is not part of `::`
/// and is followed by a valid format spec; otherwise all of it is the expression.
pub fn split_spec(inner: &str) -> (&str, Option<&str>) {
    let bytes = inner.as_bytes();
    let mut depth = 0usize;
    let mut string_literal = StringLiteral::default();
    let mut candidate = None;
    for (offset, character) in inner.char_indices() {
        if string_literal.skips(character) {
            continue;
        }
        match character {
            '"' => string_literal.open(),
            '(' | '[' | '{' => depth += 1,
            ')' | ']' | '}' => depth = depth.saturating_sub(1),
            ':' if depth == 0 => {
                let before = offset > 0 && bytes[offset - 1] == b':';
                let after = bytes.get(offset + 1) == Some(&b':');
                if !before && !after {
                    candidate = Some(offset);
                }
            }
            _ => {}
        }
    }
    match candidate {
        Some(colon) if is_format_spec(inner[colon + 1..].trim()) => {
            (&inner[..colon], Some(inner[colon + 1..].trim()))
        }
        _ => (inner, None),
    }
}

/// Whether `spec` is a format spec of Rust's `format!` for a number:
/// `[[fill]align][sign][#][0][width][.precision][type]`, type one of `e E x X o b`, and not empty.
pub fn is_format_spec(spec: &str) -> bool {
    let characters: Vec<char> = spec.chars().collect();
    if characters.is_empty() {
        return false;
    }
    let is_align = |character: char| matches!(character, '<' | '^' | '>');
    let mut at = 0;
    if characters.len() >= 2 && is_align(characters[1]) && !matches!(characters[0], '{' | '}') {
        at = 2;
    } else if is_align(characters[0]) {
        at = 1;
    }
    if matches!(characters.get(at), Some('+' | '-')) {
        at += 1;
    }
    if characters.get(at) == Some(&'#') {
        at += 1;
    }
    let digits = |at: &mut usize| {
        let start = *at;
        while characters.get(*at).is_some_and(char::is_ascii_digit) {
            *at += 1;
        }
        *at > start
    };
    digits(&mut at);
    if characters.get(at) == Some(&'.') {
        at += 1;
        if !digits(&mut at) {
            return false;
        }
    }
    if matches!(characters.get(at), Some('e' | 'E' | 'x' | 'X' | 'o' | 'b')) {
        at += 1;
    }
    at == characters.len()
}

/// The generated lines that evaluate `value` and write its record, each with the number of
/// characters of the prose line before its first character (see [`crate::generate`]).
///
/// The expression stands on a line of its own, after `&(` and spaces, so that its tokens sit
/// at their own columns of the prose line and the line's start at the `{{`.
pub fn generated_lines(value: &InlineExpression) -> Vec<(String, usize)> {
    let padding = " ".repeat(value.expression_column.saturating_sub(value.column + 2));
    let opening = format!(
        "symlab::inline::emit_inline_value({}, (|| -> ::std::result::Result<symlab::InlineContent, symlab::BlockError> {{",
        value.index
    );
    let (call, closing) = match &value.spec {
        None => (
            "::std::result::Result::Ok(symlab::inline::value(".to_string(),
            "))) })());".to_string(),
        ),
        Some(spec) => (
            "symlab::inline::formatted(".to_string(),
            format!("), |number| ::std::format!(\"{{:{spec}}}\", number)) }})());"),
        ),
    };
    vec![
        (format!("{opening} {call}"), value.column),
        (format!("&({padding}{}", value.expression), value.column),
        (closing, value.column),
    ]
}

/// Checks where the inline values of a chapter stand: each after a block, and in the handout
/// none in the task text that names a variable bound in a solution block (it would show a
/// result the handout leaves out).
pub fn check_placement(scan: &ChapterScan, edition: Edition) -> Result<(), ChapterError> {
    for value in &scan.inline_values {
        if value.after_block.is_none() {
            return Err(ChapterError::at(
                value.line,
                format!(
                    "the inline value `{}` stands before the chapter's first block: it can only show variables of the blocks above it",
                    value.written()
                ),
            ));
        }
    }
    if edition != Edition::Handout {
        return Ok(());
    }
    // Which names are bound, and whether their latest binding is in a solution block, after
    // each block.
    let mut bound_in_solution: BTreeMap<String, bool> = BTreeMap::new();
    let mut after_block: Vec<BTreeMap<String, bool>> = Vec::new();
    for block in &scan.blocks {
        let solution = scan.is_solution(block);
        for line in &block.lines {
            for name in let_bindings(CodeLine::classify(line).code()) {
                bound_in_solution.insert(name, solution);
            }
        }
        after_block.push(bound_in_solution.clone());
    }
    for value in &scan.inline_values {
        if scan.in_solution_section(&value.range) {
            continue;
        }
        let Some(bindings) = value.after_block.and_then(|block| after_block.get(block)) else {
            continue;
        };
        if let Some(name) = identifiers(&value.expression)
            .into_iter()
            .find(|name| bindings.get(name) == Some(&true))
        {
            return Err(ChapterError::at(
                value.line,
                format!(
                    "the inline value `{}` in the task text names `{name}`, which a solution block binds: the handout leaves the solution out, so this would show its result; move the sentence into a `::: solution` section or show a given value",
                    value.written()
                ),
            ));
        }
    }
    Ok(())
}

/// The names a line of code binds with `let` (the identifiers of its patterns).
fn let_bindings(code: &str) -> Vec<String> {
    let mut names = Vec::new();
    let mut rest = code;
    while let Some(found) = find_word(rest, "let") {
        let pattern_start = found + 3;
        let after = &rest[pattern_start..];
        let after_bytes = after.as_bytes();
        let mut depth = 0usize;
        let mut end = after.len();
        for (offset, character) in after.char_indices() {
            let in_path = character == ':'
                && ((offset > 0 && after_bytes[offset - 1] == b':')
                    || after_bytes.get(offset + 1) == Some(&b':'));
            match character {
                '(' | '[' | '{' => depth += 1,
                ')' | ']' | '}' => depth = depth.saturating_sub(1),
                '=' | ':' | ';' if depth == 0 && !in_path => {
                    end = offset;
                    break;
                }
                _ => {}
            }
        }
        for name in identifiers(&after[..end]) {
            let is_binding = !matches!(name.as_str(), "mut" | "ref" | "_")
                && name
                    .chars()
                    .next()
                    .is_some_and(|first| first.is_lowercase() || first == '_');
            if is_binding {
                names.push(name);
            }
        }
        rest = &after[end..];
    }
    names
}

/// The byte offset of `word` in `text` where it stands as a whole word.
fn find_word(text: &str, word: &str) -> Option<usize> {
    let is_word = |character: char| character.is_alphanumeric() || character == '_';
    let mut from = 0;
    while let Some(relative) = text[from..].find(word) {
        let start = from + relative;
        let end = start + word.len();
        let before_ok = !text[..start].chars().next_back().is_some_and(is_word);
        let after_ok = !text[end..].chars().next().is_some_and(is_word);
        if before_ok && after_ok {
            return Some(start);
        }
        from = end;
    }
    None
}

/// The identifiers of an expression that can name variables: not a field or method after `.`,
/// not a path segment before or after `::`, not a macro name before `!`, not inside strings.
fn identifiers(expression: &str) -> Vec<String> {
    let characters: Vec<char> = expression.chars().collect();
    let mut names = Vec::new();
    let mut at = 0;
    let mut in_string = false;
    while at < characters.len() {
        let character = characters[at];
        if in_string {
            if character == '\\' {
                at += 1;
            } else if character == '"' {
                in_string = false;
            }
            at += 1;
            continue;
        }
        if character == '"' {
            in_string = true;
            at += 1;
            continue;
        }
        if character.is_alphabetic() || character == '_' {
            let start = at;
            while at < characters.len()
                && (characters[at].is_alphanumeric() || characters[at] == '_')
            {
                at += 1;
            }
            let name: String = characters[start..at].iter().collect();
            let before = characters[..start]
                .iter()
                .rev()
                .find(|character| !character.is_whitespace());
            let after: String = characters[at..]
                .iter()
                .skip_while(|character| character.is_whitespace())
                .take(2)
                .collect();
            let is_member = before == Some(&'.')
                || (before == Some(&':') && start >= 2 && characters[start - 2] == ':');
            if !is_member && !after.starts_with("::") && !after.starts_with('!') {
                names.push(name);
            }
            continue;
        }
        if character.is_ascii_digit() {
            while at < characters.len()
                && (characters[at].is_alphanumeric() || characters[at] == '_')
            {
                at += 1;
            }
            continue;
        }
        at += 1;
    }
    names
}

/// Whether `shown` is an inline value's record, which is not an output of its block.
pub fn is_inline_value(shown: &Shown) -> bool {
    matches!(
        shown,
        Shown::Record {
            record: Record::InlineValue { .. }
        }
    )
}

/// Adds the replacement of every inline value of the chapter to `replacements`: inline math
/// through the engine's printers (MathML for HTML, the engine's Typst for the PDF), text as
/// escaped text. The handout skips those inside solution sections, which go with the section.
///
/// For the PDF, a value that begins its line (after indentation or list and quote markers)
/// gets a zero-width space before its `<!--symlab-typst:…-->` comment: a line that begins with
/// `<!--` would be an HTML block, and the rest of the line would be lost with it.
pub fn push_replacements(
    chapter_text: &str,
    scan: &ChapterScan,
    outputs: Option<&ChapterOutputs>,
    target: Target,
    edition: Edition,
    replacements: &mut Vec<(Range<usize>, String)>,
) -> Result<(), String> {
    if scan.inline_values.is_empty() {
        return Ok(());
    }
    let mut computed: BTreeMap<usize, &InlineContent> = BTreeMap::new();
    for shown in outputs
        .into_iter()
        .flat_map(|outputs| outputs.blocks.iter().flatten())
    {
        if let Shown::Record {
            record: Record::InlineValue { inline, content },
        } = shown
        {
            computed.insert(*inline, content);
        }
    }
    for value in &scan.inline_values {
        if edition == Edition::Handout && scan.in_solution_section(&value.range) {
            continue;
        }
        let Some(content) = computed.get(&value.index) else {
            return Err(format!(
                "line {}: the inline value `{}` was not computed (the chapter program wrote no value for it)",
                value.line,
                value.written()
            ));
        };
        let replacement = match (content, target) {
            (InlineContent::Math { formula }, Target::Html) => {
                latex_to_mathml(&formula.latex, false).map_err(|error| {
                    format!(
                        "line {}: the inline value `{}` printed LaTeX that cannot be typeset ({error}): {}",
                        value.line,
                        value.written(),
                        formula.latex
                    )
                })?
            }
            (InlineContent::Math { formula }, Target::Pdf) => {
                let line_start = chapter_text[..value.range.start]
                    .rfind('\n')
                    .map_or(0, |newline| newline + 1);
                let begins_line = chapter_text[line_start..value.range.start]
                    .chars()
                    .all(|character| " \t>-*+.)0123456789".contains(character));
                format!(
                    "{}{}",
                    if begins_line { "&#8203;" } else { "" },
                    symlab_outputs::pdf_exchange::inline_typst_comment(&formula.typst)
                )
            }
            (InlineContent::Math { formula }, Target::CodeOnly) => formula.text.clone(),
            (InlineContent::Text { text }, _) => escape_markdown_text(text),
        };
        replacements.push((value.range.clone(), replacement));
    }
    Ok(())
}

/// Text that stands in Markdown as itself: ASCII punctuation escaped with a backslash, line
/// breaks as spaces (an inline value is part of one line).
fn escape_markdown_text(text: &str) -> String {
    let mut escaped = String::with_capacity(text.len());
    for character in text.chars() {
        match character {
            '\n' | '\r' => escaped.push(' '),
            _ if character.is_ascii_punctuation() => {
                escaped.push('\\');
                escaped.push(character);
            }
            _ => escaped.push(character),
        }
    }
    escaped
}

/// The message for a chapter program that failed in an inline value, or `None` when the
/// failure happened elsewhere.
pub fn describe_failure(
    chapter_label: &str,
    scan: &ChapterScan,
    line_map: &LineMap,
    record: &Record,
) -> Option<String> {
    let Record::Failure {
        message, location, ..
    } = record
    else {
        return None;
    };
    let index = line_map.inline_value_at(location.as_ref()?.line as usize)?;
    let value = scan.inline_values.get(index)?;
    let message = message
        .strip_prefix("the inline value failed: ")
        .unwrap_or(message);
    Some(format!(
        "the inline value `{}` at {chapter_label}:{}:{} failed: {message}",
        value.written(),
        value.line,
        value.column + 1
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::blocks::scan_chapter;

    fn found(text: &str) -> Vec<InlineExpression> {
        scan_chapter(text).unwrap().inline_values
    }

    #[test]
    fn a_spec_follows_the_last_single_colon_and_paths_are_not_specs() {
        assert_eq!(split_spec(" kappa:.3 "), (" kappa", Some(".3")));
        assert_eq!(split_spec("x:.2e"), ("x", Some(".2e")));
        assert_eq!(split_spec("x: >8.1"), ("x", Some(">8.1")));
        assert_eq!(split_spec(" f64::EPSILON "), (" f64::EPSILON ", None));
        assert_eq!(
            split_spec("std::f64::consts::PI:.4"),
            ("std::f64::consts::PI", Some(".4"))
        );
        assert_eq!(
            split_spec("Vec::<f64>::new().len()"),
            ("Vec::<f64>::new().len()", None)
        );
        // A colon inside brackets or a string, or one not followed by a spec, is the expression's.
        assert_eq!(split_spec("f(|v: f64| v)"), ("f(|v: f64| v)", None));
        assert_eq!(split_spec("\"a:.3\""), ("\"a:.3\"", None));
        assert_eq!(split_spec("x: y"), ("x: y", None));
        for spec in [".3", ".2e", "+.1", ">8.2", "*^10", "08.3", "e", "#x"] {
            assert!(is_format_spec(spec), "{spec}");
        }
        for spec in ["", ".", "y", ".3f", " .3", "3.x"] {
            assert!(!is_format_spec(spec), "{spec}");
        }
    }

    #[test]
    fn inline_values_are_found_with_their_lines_columns_and_blocks() {
        let text = "# T\n\n```rust,symlab\nlet kappa = 3.36;\n```\n\nHere κ ≈ {{ kappa:.2 }} and {{ \"two\" }}.\n";
        let values = found(text);
        assert_eq!(values.len(), 2);
        let kappa = &values[0];
        assert_eq!(kappa.expression, "kappa");
        assert_eq!(kappa.spec.as_deref(), Some(".2"));
        assert_eq!(kappa.line, 7);
        // "Here κ ≈ " is nine characters (κ and ≈ take two and three bytes).
        assert_eq!((kappa.column, kappa.expression_column), (9, 12));
        assert_eq!(&text[kappa.range.clone()], "{{ kappa:.2 }}");
        assert_eq!(kappa.after_block, Some(0));
        assert_eq!(values[1].expression, "\"two\"");
        assert_eq!(values[1].index, 1);
    }

    #[test]
    fn code_math_html_escapes_and_mdbook_links_are_not_inline_values() {
        let text = "```rust,symlab\nlet x = 1;\n```\n\n`{{ x }}` and $\\{{ x \\}}$ and \\{{ x }} and \
                    <!-- {{ x }} --> and {{#include file.rs}}.\n\n```rust\nlet y = {{ x }};\n```\n\n{{ { x } }}\n";
        let values = found(text);
        assert_eq!(values.len(), 1, "{values:?}");
        assert_eq!(values[0].expression, "{ x }");
    }

    #[test]
    fn an_unclosed_or_empty_inline_value_is_an_error_at_its_line() {
        let error = scan_chapter("text\n\nopen {{ x\n}}\n").unwrap_err();
        assert_eq!(error.line, Some(3));
        assert!(
            error.message.contains("does not close"),
            "{}",
            error.message
        );
        let error = scan_chapter("text\n{{ }}\n").unwrap_err();
        assert_eq!(error.line, Some(2));
    }

    #[test]
    fn an_inline_value_before_the_first_block_is_an_error_at_its_line() {
        let scan = scan_chapter("# T\n\nToo early: {{ x }}.\n\n```rust,symlab\nlet x = 1;\n```\n")
            .unwrap();
        let error = check_placement(&scan, Edition::Full).unwrap_err();
        assert_eq!(error.line, Some(3));
        assert!(
            error.message.contains("before the chapter's first block"),
            "{}",
            error.message
        );
    }

    #[test]
    fn the_handout_refuses_task_text_that_names_a_solution_variable() {
        let text = "```rust,symlab\nlet given = 2;\n```\n\n```rust,symlab,solution\nlet [answer, other] = [given * 21, 1];\n```\n\n\
                    Given {{ given }}.\n\n::: solution\nThe answer is {{ answer }}.\n:::\n\nLeaks {{ answer + 1 }}.\n";
        let scan = scan_chapter(text).unwrap();
        assert!(check_placement(&scan, Edition::Full).is_ok());
        let error = check_placement(&scan, Edition::Handout).unwrap_err();
        assert_eq!(error.line, Some(15));
        assert!(
            error.message.contains("names `answer`"),
            "{}",
            error.message
        );
        // A task block that binds the name again makes it the task's.
        let rebound = text.replace("Leaks", "```rust,symlab\nlet answer = given;\n```\n\nKeeps");
        let scan = scan_chapter(&rebound).unwrap();
        assert!(check_placement(&scan, Edition::Handout).is_ok());
    }

    #[test]
    fn names_are_variables_not_fields_methods_paths_or_macros() {
        assert_eq!(
            identifiers("analysis.rank_a + f64::EPSILON * format!(\"{x}\").len() + y2 + 1e3"),
            vec!["analysis", "y2"]
        );
        assert_eq!(
            let_bindings(
                "let SolveOutcome::Linear { coefficients, .. } = &outcome else { return; }; let mut n: usize = 1;"
            ),
            vec!["coefficients", "n"]
        );
    }

    #[test]
    fn the_expression_stands_at_its_prose_column_in_the_generated_code() {
        let text = "```rust,symlab\nlet x = 1.0;\n```\n\nAé {{  x:.1 }}\n";
        let value = &found(text)[0];
        let lines = generated_lines(value);
        assert_eq!(lines.len(), 3);
        let (expression_line, offset) = &lines[1];
        // `{{` is character 3 of the line; the line's first character stands for it.
        assert_eq!(*offset, 3);
        assert_eq!(expression_line, "&(  x");
        assert_eq!(
            expression_line.chars().position(|c| c == 'x').unwrap() + offset,
            value.expression_column
        );
        assert!(
            lines[2].0.contains("::std::format!(\"{:.1}\", number)"),
            "{:?}",
            lines[2]
        );
    }

    #[test]
    fn each_inline_value_runs_after_its_block_and_its_lines_map_to_the_prose() {
        let text = "```rust,symlab\nlet x = 1;\n```\n\nOne {{ x }}.\n\n```rust,symlab\nlet y = x;\n```\n\nTwo {{ y:.1 }}.\n";
        let scan = scan_chapter(text).unwrap();
        let program = crate::generate::generate_chapter_program("book/t.md", &scan);
        let lines: Vec<&str> = program.main_rs.lines().collect();
        let position = |needle: &str| lines.iter().position(|line| line.contains(needle)).unwrap();
        assert!(position("let x = 1;") < position("emit_inline_value(0,"));
        assert!(position("emit_inline_value(0,") < position("begin_block(1)"));
        assert!(position("begin_block(1)") < position("emit_inline_value(1,"));
        let expression_line = position("&(") + 1;
        assert_eq!(program.line_map.inline_value_at(expression_line), Some(0));
        let source = program.line_map.lookup(expression_line).unwrap();
        assert_eq!(
            (source.block, source.markdown_line, source.column_offset),
            (0, 5, 4)
        );
        assert_eq!(
            program.line_map.inline_value_at(position("let y = x;") + 1),
            None
        );
    }

    #[test]
    fn computed_values_replace_the_braces_in_each_target() {
        let text = "```rust,symlab\nlet x = 1;\n```\n\nValue {{ x }} and {{ name }}.\n";
        let scan = scan_chapter(text).unwrap();
        let formula = symlab_outputs::Formula {
            latex: "\\frac{1}{2}".into(),
            typst: "1/2".into(),
            text: "1/2".into(),
        };
        let outputs = ChapterOutputs {
            blocks: vec![vec![
                Shown::Record {
                    record: Record::InlineValue {
                        inline: 0,
                        content: InlineContent::Math { formula },
                    },
                },
                Shown::Record {
                    record: Record::InlineValue {
                        inline: 1,
                        content: InlineContent::Text {
                            text: "<b>*x*</b>".into(),
                        },
                    },
                },
            ]],
        };
        let render = |target| {
            crate::render::render_chapter(text, &scan, Some(&outputs), target, Edition::Full)
                .unwrap()
        };
        let html = render(Target::Html);
        assert!(html.contains("Value <math"), "{html}");
        assert!(html.contains("<mfrac>"), "{html}");
        assert!(html.contains(r"and \<b\>\*x\*\<\/b\>."), "{html}");
        assert!(!html.contains("{{"), "{html}");
        assert!(
            !html.contains("symlab-outputs"),
            "an inline value is no block output: {html}"
        );
        let pdf = render(Target::Pdf);
        assert!(pdf.contains("Value <!--symlab-typst:1/2--> and"), "{pdf}");
        // At the start of a line the comment would open an HTML block and swallow the line.
        let text = text.replace("Value {{ x }}", "Value\n{{ x }}");
        let scan = scan_chapter(&text).unwrap();
        let pdf =
            crate::render::render_chapter(&text, &scan, Some(&outputs), Target::Pdf, Edition::Full)
                .unwrap();
        assert!(
            pdf.contains("Value\n&#8203;<!--symlab-typst:1/2--> and"),
            "{pdf}"
        );
    }
}
