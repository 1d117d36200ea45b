//! The Markdown dialect that the preprocessor writes for the `pdf` renderer and `crates/pdf`
//! reads: every marker either side agrees on, written and read here, once.
//!
//! A processed chapter for the PDF is CommonMark (with the book's extensions) plus:
//! - block code as a fenced block with info string [`SOURCE_FENCE_INFO`] (the renderer drops it
//!   when the book leaves code out; it recognises it by the flag [`SOURCE_FENCE_FLAG`]);
//! - each block's outputs as a fenced block with info string [`TYPST_FENCE_INFO`] whose body is
//!   Typst markup the renderer takes verbatim ([`typst_fence`]);
//! - an engine formula inside prose as the inline HTML comment `<!--symlab-typst:MATH-->`, MATH
//!   being Typst math with `%`, `-`, `<`, `>` and line breaks percent-encoded
//!   ([`inline_typst_comment`], [`inline_typst_in_comment`]);
//! - after anything that replaced source text, the comment `<!-- symlab-source-line N -->`: the
//!   text after it is line N of the chapter's file ([`source_line_marker`],
//!   [`source_line_markers`]);
//! - an author's labelled display as `$$…$$<!--symlab-equation:LABEL:(NUMBER)-->`
//!   ([`labelled_display_marker`], [`labelled_display_after`]);
//! - a resolved cross-reference as the Markdown link `[TEXT](symlab-ref:LABEL)`
//!   ([`reference_link`], [`reference_label`]);
//! - a self-check line as the element [`CHECK_LINE_START`] … [`CHECK_LINE_END`] (the same
//!   element the HTML shows).
//!
//! **Invariant:** for every writer here, its reader gives back exactly what was written (the
//! round-trip test below), and nothing a writer puts inside an HTML comment can end the comment
//! or the line.

/// The info string of a fenced block holding a block's visible code.
pub const SOURCE_FENCE_INFO: &str = "rust,symlab-source";

/// The flag in [`SOURCE_FENCE_INFO`] by which the renderer tells block code from other code.
pub const SOURCE_FENCE_FLAG: &str = "symlab-source";

/// The info string of a fenced block of ready Typst markup.
pub const TYPST_FENCE_INFO: &str = "symlab-typst";

/// The element that opens a self-check line ("checked: …") in `md!` prose.
pub const CHECK_LINE_START: &str = "<span class=\"symlab-check\">";

/// The element that closes a self-check line (see [`CHECK_LINE_START`]).
pub const CHECK_LINE_END: &str = "</span>";

/// The scheme of a resolved cross-reference's link destination (`symlab-ref:eq-name`).
pub const REFERENCE_SCHEME: &str = "symlab-ref:";

const INLINE_TYPST_START: &str = "<!--symlab-typst:";
const SOURCE_LINE_START: &str = "<!-- symlab-source-line ";
const LABELLED_DISPLAY_START: &str = "<!--symlab-equation:";
const COMMENT_END: &str = "-->";

/// The characters percent-encoded inside an inline Typst comment, with their codes.
const INLINE_TYPST_ESCAPES: [(char, &str); 6] = [
    ('%', "%25"),
    ('-', "%2D"),
    ('<', "%3C"),
    ('>', "%3E"),
    ('\n', "%0A"),
    ('\r', "%0D"),
];

/// A fenced block of Typst markup, its fence longer than any backtick run in `typst`.
/// `typst` ends with a newline (or is empty).
pub fn typst_fence(typst: &str) -> String {
    let fence = "`".repeat(longest_backtick_run(typst).max(2) + 1);
    format!("{fence}{TYPST_FENCE_INFO}\n{typst}{fence}\n\n")
}

/// A fenced block of block code for the PDF, its fence longer than any backtick run in `code`.
pub fn source_fence(code: &str) -> String {
    let fence = "`".repeat(longest_backtick_run(code).max(2) + 1);
    format!("{fence}{SOURCE_FENCE_INFO}\n{code}\n{fence}\n\n")
}

/// The length of the longest run of backticks in `text`.
pub fn longest_backtick_run(text: &str) -> usize {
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

/// Typst math as the inline HTML comment `<!--symlab-typst:…-->`.
pub fn inline_typst_comment(typst: &str) -> String {
    let mut encoded = String::with_capacity(typst.len() + 24);
    encoded.push_str(INLINE_TYPST_START);
    for character in typst.chars() {
        match INLINE_TYPST_ESCAPES
            .iter()
            .find(|(escaped, _)| *escaped == character)
        {
            Some((_, code)) => encoded.push_str(code),
            None => encoded.push(character),
        }
    }
    encoded.push_str(COMMENT_END);
    encoded
}

/// The Typst math of an inline comment made by [`inline_typst_comment`], or `None` when `html`
/// (surrounding whitespace ignored) is not one. A `%` not followed by a known code stays as it is.
pub fn inline_typst_in_comment(html: &str) -> Option<String> {
    let encoded = html
        .trim()
        .strip_prefix(INLINE_TYPST_START)?
        .strip_suffix(COMMENT_END)?;
    let mut decoded = String::with_capacity(encoded.len());
    let mut rest = encoded;
    while let Some(position) = rest.find('%') {
        decoded.push_str(&rest[..position]);
        let code = rest.get(position..position + 3).unwrap_or("");
        match INLINE_TYPST_ESCAPES
            .iter()
            .find(|(_, escape)| *escape == code)
        {
            Some((character, _)) => {
                decoded.push(*character);
                rest = &rest[position + 3..];
            }
            None => {
                decoded.push('%');
                rest = &rest[position + 1..];
            }
        }
    }
    decoded.push_str(rest);
    Some(decoded)
}

/// The comment saying that the text after it is line `line` of the chapter's file, with the
/// blank line that keeps it a block of its own.
pub fn source_line_marker(line: usize) -> String {
    format!("{SOURCE_LINE_START}{line} {COMMENT_END}\n\n")
}

/// Every source-line marker in `content`: (offset of the first character after the marker and
/// the blank line after it, the line it names), in order. A marker without a readable number is
/// skipped.
pub fn source_line_markers(content: &str) -> Vec<(usize, usize)> {
    let mut markers = Vec::new();
    let mut search = 0;
    while let Some(found) = content[search..].find(SOURCE_LINE_START) {
        let start = search + found + SOURCE_LINE_START.len();
        let Some(end) = content[start..].find(COMMENT_END) else {
            break;
        };
        let after = start + end + COMMENT_END.len();
        let after =
            after + (content[after..].len() - content[after..].trim_start_matches('\n').len());
        if let Ok(line) = content[start..start + end].trim().parse() {
            markers.push((after, line));
        }
        search = after;
    }
    markers
}

/// What follows an author's labelled display `$$…$$` for the PDF:
/// `<!--symlab-equation:LABEL:(NUMBER)-->`.
pub fn labelled_display_marker(label: &str, number: &str) -> String {
    format!("{LABELLED_DISPLAY_START}{label}:({number}){COMMENT_END}")
}

/// The label and the parenthesised number of the [`labelled_display_marker`] at the start of
/// `text`, if there is one.
pub fn labelled_display_after(text: &str) -> Option<(String, String)> {
    let marker = text.strip_prefix(LABELLED_DISPLAY_START)?;
    let marker = &marker[..marker.find(COMMENT_END)?];
    let (label, number) = marker.split_once(':')?;
    Some((label.to_string(), number.to_string()))
}

/// A resolved reference to `label` shown as `text` (e.g. "(1.5.3)" or "Figure 2.1").
pub fn reference_link(text: &str, label: &str) -> String {
    format!("[{text}]({REFERENCE_SCHEME}{label})")
}

/// The label a link destination refers to, when it is a resolved reference.
pub fn reference_label(destination: &str) -> Option<&str> {
    destination.strip_prefix(REFERENCE_SCHEME)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every writer's output, read back by its reader, gives what was written — including
    /// contents that would end a comment or a line if they were not encoded.
    #[test]
    fn every_marker_reads_back_what_was_written() {
        for math in ["a -> b", "x^2 <-- y % 3", "f(t)\n= 1", "", "100%2D"] {
            let comment = inline_typst_comment(math);
            assert_eq!(comment.matches(COMMENT_END).count(), 1, "{comment}");
            assert!(!comment.contains('\n'), "{comment}");
            assert_eq!(
                inline_typst_in_comment(&format!(" {comment}\n")).as_deref(),
                Some(math)
            );
        }
        assert_eq!(inline_typst_in_comment("<!-- other -->"), None);

        let chapter = format!(
            "{}{}text\n{}",
            source_line_marker(4),
            source_fence("let x = 1;"),
            source_line_marker(17)
        );
        let markers = source_line_markers(&chapter);
        assert_eq!(
            markers.iter().map(|(_, line)| *line).collect::<Vec<_>>(),
            [4, 17]
        );
        assert!(chapter[markers[0].0..].starts_with("```rust,symlab-source\n"));

        let display = format!(
            "$$y = 2$${} holds",
            labelled_display_marker("eq-y", "1.3.1")
        );
        let after_display = &display[display.find("$$<").unwrap() + 2..];
        assert_eq!(
            labelled_display_after(after_display),
            Some(("eq-y".to_string(), "(1.3.1)".to_string()))
        );
        assert_eq!(labelled_display_after(" holds"), None);

        let link = reference_link("Figure 2.1", "fig-box");
        assert_eq!(link, "[Figure 2.1](symlab-ref:fig-box)");
        let destination = &link[link.find('(').unwrap() + 1..link.len() - 1];
        assert_eq!(reference_label(destination), Some("fig-box"));
        assert_eq!(reference_label("chapter.md#fig-box"), None);
    }

    #[test]
    fn fences_are_longer_than_any_backtick_run_inside() {
        assert_eq!(typst_fence("#x\n"), "```symlab-typst\n#x\n```\n\n");
        assert_eq!(
            typst_fence("#raw(\"````\")\n"),
            "`````symlab-typst\n#raw(\"````\")\n`````\n\n"
        );
        assert_eq!(
            source_fence("let s = \"```\";"),
            "````rust,symlab-source\nlet s = \"```\";\n````\n\n"
        );
        assert!(
            SOURCE_FENCE_INFO
                .split(',')
                .any(|flag| flag == SOURCE_FENCE_FLAG)
        );
    }
}
