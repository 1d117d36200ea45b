//! Solution parts of a chapter, and which edition of the book is being built.
//!
//! A teacher marks what belongs to the solution in two ways: the block option `solution` on a
//! `rust,symlab` block ([`crate::blocks::BlockOptions::solution`]), and for prose a
//! Pandoc-style fenced div, a line `::: solution` (or `::: {.solution}`) that opens a solution
//! section and a line of colons (`:::`) that closes it. The full book keeps every solution
//! part; the handout ([`Edition::Handout`]) leaves them out when the chapter is rendered. The
//! other way round, a `::: handout` section holds prose for the handout only (an introduction
//! that speaks of tasks rather than of solutions, say): the full book leaves it out. A handout
//! section holds prose only, no blocks, so both editions run the same program.
//!
//! **Invariant:** the handout is the full book minus the solution parts, decided on the source
//! text: a section's byte range covers both marker lines and everything between them, marker
//! lines inside code blocks are code, and a chapter whose sections would make anything differ
//! between the editions other than what is left out (an unclosed section, a formula across a
//! marker line, a heading id that mdBook would number differently) is an error at its line.

use std::ops::Range;

use pulldown_cmark::{Event, Options, Parser, Tag, TagEnd};

use crate::error::ChapterError;

/// Which edition of the book a build makes.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum Edition {
    /// Everything, solutions included.
    #[default]
    Full,
    /// The students' handout: every solution block, its outputs and every solution section
    /// are left out.
    Handout,
}

/// Which edition keeps a section.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SectionKind {
    /// `::: solution`: the full book only.
    Solution,
    /// `::: handout`: the handout only.
    HandoutOnly,
}

impl SectionKind {
    /// Whether `edition` leaves a section of this kind out.
    pub fn is_left_out_of(self, edition: Edition) -> bool {
        match self {
            SectionKind::Solution => edition == Edition::Handout,
            SectionKind::HandoutOnly => edition == Edition::Full,
        }
    }
}

/// One `::: solution` (or `::: handout`) … `:::` section of a chapter.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SolutionSection {
    /// Which edition keeps it.
    pub kind: SectionKind,
    /// Byte range from the start of the opening marker line to the end of the closing one
    /// (its line break included).
    pub range: Range<usize>,
    /// Byte range of the opening marker line, line break included.
    pub opening: Range<usize>,
    /// Byte range of the closing marker line, line break included.
    pub closing: Range<usize>,
    /// 1-based line of the opening marker.
    pub line: usize,
}

impl SolutionSection {
    /// Whether `range` lies inside this section.
    pub fn contains(&self, range: &Range<usize>) -> bool {
        self.range.start <= range.start && range.end <= self.range.end
    }
}

/// What a fenced-div marker line is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Marker {
    /// `::: solution` or `::: {.solution}`.
    OpensSolution,
    /// `::: handout` or `::: {.handout}`.
    OpensHandout,
    /// `::: anything-else`: another div, which only matters for nesting inside a solution.
    OpensOther,
    /// A line of three or more colons.
    Closes,
}

/// Reads a line as a fenced-div marker (up to three spaces of indentation, as Pandoc allows).
fn marker(line: &str) -> Option<Marker> {
    let line = line.trim_end_matches(['\n', '\r']);
    let indent = line.len() - line.trim_start_matches(' ').len();
    if indent > 3 {
        return None;
    }
    let rest = line.trim_start_matches(' ');
    let colons = rest.len() - rest.trim_start_matches(':').len();
    if colons < 3 {
        return None;
    }
    let attributes = rest[colons..].trim();
    let attributes = attributes.trim_end_matches(':').trim_end();
    if attributes.is_empty() {
        return Some(Marker::Closes);
    }
    let first_class = match attributes
        .strip_prefix('{')
        .and_then(|inner| inner.strip_suffix('}'))
    {
        Some(inner) => inner
            .split_whitespace()
            .find_map(|word| word.strip_prefix('.'))
            .unwrap_or(""),
        None => attributes.split_whitespace().next().unwrap_or(""),
    };
    Some(match first_class {
        "solution" => Marker::OpensSolution,
        "handout" => Marker::OpensHandout,
        _ => Marker::OpensOther,
    })
}

/// A heading of the chapter, as far as its HTML id is concerned.
struct Heading {
    range: Range<usize>,
    /// Lower-case letters and digits of its text: two headings whose ids mdBook could number
    /// against each other have the same key (the key is coarser than the id, never finer).
    key: String,
    explicit_id: bool,
}

/// Finds the solution sections of a chapter and checks them (see the module invariant).
pub fn find_sections(text: &str) -> Result<Vec<SolutionSection>, ChapterError> {
    if !text.contains(":::") {
        return Ok(Vec::new());
    }
    let line_starts = crate::blocks::line_starts(text);
    let line_of = |offset: usize| line_starts.partition_point(|start| *start <= offset);
    let mut code_blocks: Vec<Range<usize>> = Vec::new();
    let mut headings: Vec<Heading> = Vec::new();
    let mut math: Vec<Range<usize>> = Vec::new();
    let options =
        Options::ENABLE_MATH | Options::ENABLE_TABLES | Options::ENABLE_HEADING_ATTRIBUTES;
    let mut current_heading: Option<Heading> = None;
    for (event, range) in Parser::new_ext(text, options).into_offset_iter() {
        match event {
            Event::Start(Tag::CodeBlock(_)) => code_blocks.push(range),
            Event::Start(Tag::Heading { id, .. }) => {
                current_heading = Some(Heading {
                    range,
                    key: String::new(),
                    explicit_id: id.is_some(),
                });
            }
            Event::End(TagEnd::Heading(_)) => headings.extend(current_heading.take()),
            Event::InlineMath(content) | Event::DisplayMath(content) => {
                math.push(range);
                if let Some(heading) = current_heading.as_mut() {
                    heading.key.push_str(&key_of(&content));
                }
            }
            Event::Text(content) | Event::Code(content) => {
                if let Some(heading) = current_heading.as_mut() {
                    heading.key.push_str(&key_of(&content));
                }
            }
            _ => {}
        }
    }
    let in_code = |offset: usize| {
        code_blocks
            .iter()
            .any(|block| block.start <= offset && offset < block.end)
    };

    let mut sections = Vec::new();
    // The open section: its kind, its opening line, the depth of divs opened inside it and
    // its 1-based line.
    let mut open: Option<(SectionKind, Range<usize>, usize, usize)> = None;
    for (index, start) in line_starts.iter().copied().enumerate() {
        if start >= text.len() {
            break;
        }
        let end = line_starts.get(index + 1).copied().unwrap_or(text.len());
        let Some(kind) = marker(&text[start..end]) else {
            continue;
        };
        if in_code(start) {
            continue;
        }
        match (&mut open, kind) {
            (None, Marker::OpensSolution) => {
                open = Some((SectionKind::Solution, start..end, 0, index + 1));
            }
            (None, Marker::OpensHandout) => {
                open = Some((SectionKind::HandoutOnly, start..end, 0, index + 1));
            }
            (None, _) => {}
            (Some((_, _, depth, _)), Marker::Closes) if *depth > 0 => *depth -= 1,
            (Some((_, _, depth, _)), _) if kind != Marker::Closes => *depth += 1,
            (Some(_), _) => {
                if let Some((section_kind, opening, _, line)) = open.take() {
                    sections.push(SolutionSection {
                        kind: section_kind,
                        range: opening.start..end,
                        opening,
                        closing: start..end,
                        line,
                    });
                }
            }
        }
    }
    if let Some((section_kind, _, _, line)) = open {
        let name = match section_kind {
            SectionKind::Solution => "solution",
            SectionKind::HandoutOnly => "handout",
        };
        return Err(ChapterError::at(
            line,
            format!(
                "this `::: {name}` section is never closed: add a line `:::` after its last paragraph"
            ),
        ));
    }
    for section in sections
        .iter()
        .filter(|section| section.kind == SectionKind::HandoutOnly)
    {
        if let Some(block) = code_blocks.iter().find(|block| section.contains(block)) {
            return Err(ChapterError::at(
                line_of(block.start),
                format!(
                    "a `::: handout` section (line {}) holds prose only, and this is a code block: both editions run the same program, so put the block outside the section",
                    section.line
                ),
            ));
        }
    }

    for section in &sections {
        for formula in &math {
            let crosses =
                |marker: &Range<usize>| formula.start < marker.end && marker.start < formula.end;
            if crosses(&section.opening) || crosses(&section.closing) {
                return Err(ChapterError::at(
                    line_of(formula.start),
                    format!(
                        "this formula crosses a marker line of the solution section at line {}: close the formula before the `:::` line",
                        section.line
                    ),
                ));
            }
        }
    }
    check_heading_ids(&sections, &headings, &line_of)?;
    Ok(sections)
}

fn key_of(text: &str) -> String {
    text.chars()
        .filter(|character| character.is_alphanumeric())
        .flat_map(char::to_lowercase)
        .collect()
}

/// mdBook gives equal headings of a page the ids `x`, `x-1`, `x-2` in order. A heading inside
/// a solution section that equals a later heading outside would change that later heading's
/// id (and every link to it) in the handout, so it is refused.
fn check_heading_ids(
    sections: &[SolutionSection],
    headings: &[Heading],
    line_of: &dyn Fn(usize) -> usize,
) -> Result<(), ChapterError> {
    let removed = |heading: &Heading| {
        sections
            .iter()
            .any(|section| section.contains(&heading.range))
    };
    for (index, inside) in headings.iter().enumerate() {
        if inside.explicit_id || !removed(inside) {
            continue;
        }
        let later_equal = headings[index + 1..]
            .iter()
            .find(|later| !later.explicit_id && !removed(later) && later.key == inside.key);
        if let Some(later) = later_equal {
            return Err(ChapterError::at(
                line_of(later.range.start),
                format!(
                    "this heading has the text of the heading at line {} inside a solution section; mdBook numbers the ids of equal headings in order, so its link would differ between the handout and the full book: give one of them an id of its own, e.g. `## Title {{#title-solution}}`",
                    line_of(inside.range.start)
                ),
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn marker_lines_follow_pandoc_fenced_divs() {
        assert_eq!(marker("::: solution\n"), Some(Marker::OpensSolution));
        assert_eq!(marker(":::solution"), Some(Marker::OpensSolution));
        assert_eq!(marker("::: {.solution}\r\n"), Some(Marker::OpensSolution));
        assert_eq!(
            marker("  ::::: {#s1 .solution} :::"),
            Some(Marker::OpensSolution)
        );
        assert_eq!(marker("::: note"), Some(Marker::OpensOther));
        assert_eq!(marker("::: handout"), Some(Marker::OpensHandout));
        assert_eq!(marker("::: {.handout}"), Some(Marker::OpensHandout));
        assert_eq!(marker(":::\n"), Some(Marker::Closes));
        assert_eq!(marker("::::::"), Some(Marker::Closes));
        assert_eq!(marker(":: solution"), None);
        assert_eq!(marker("    ::: solution"), None);
        assert_eq!(marker("text ::: solution"), None);
    }

    #[test]
    fn a_section_covers_both_marker_lines_and_what_is_between() {
        let text = "Task.\n\n::: solution\nAnswer 42.\n:::\n\nNext task.\n";
        let sections = find_sections(text).unwrap();
        assert_eq!(sections.len(), 1);
        assert_eq!(
            &text[sections[0].range.clone()],
            "::: solution\nAnswer 42.\n:::\n"
        );
        assert_eq!(&text[sections[0].opening.clone()], "::: solution\n");
        assert_eq!(&text[sections[0].closing.clone()], ":::\n");
        assert_eq!(sections[0].line, 3);
    }

    #[test]
    fn nested_divs_close_in_order_and_code_is_not_a_marker() {
        let text =
            "::: solution\n::: note\ninner\n:::\n```text\n:::\n```\nstill solution\n:::\nafter\n";
        let sections = find_sections(text).unwrap();
        assert_eq!(sections.len(), 1);
        assert!(text[sections[0].range.clone()].ends_with("still solution\n:::\n"));
    }

    #[test]
    fn an_unclosed_section_is_an_error_at_its_opening_line() {
        let error = find_sections("Task\n\n::: solution\nanswer\n").unwrap_err();
        assert_eq!(error.line, Some(3));
        assert!(error.message.contains("never closed"), "{}", error.message);
    }

    #[test]
    fn a_removed_heading_that_would_renumber_a_later_id_is_refused() {
        let text = "# T\n\n::: solution\n## Result\n:::\n\n## Result\n";
        let error = find_sections(text).unwrap_err();
        assert_eq!(error.line, Some(7));
        assert!(error.message.contains("line 4"), "{}", error.message);
        // An id of its own, or an equal heading only before the section, changes nothing.
        assert!(find_sections("::: solution\n## Result\n:::\n\n## Result {#given}\n").is_ok());
        assert!(find_sections("## Result\n\n::: solution\n## Result\n:::\n").is_ok());
    }

    #[test]
    fn a_formula_across_a_marker_is_refused() {
        let error = find_sections("::: solution\n$$a\n:::\nb$$\n").unwrap_err();
        assert!(error.message.contains("crosses"), "{}", error.message);
    }

    #[test]
    fn a_handout_section_is_kept_by_the_handout_only_and_holds_no_blocks() {
        let text = "::: handout\nThe tasks.\n:::\n\n::: solution\nThe answers.\n:::\n";
        let sections = find_sections(text).unwrap();
        let kinds: Vec<SectionKind> = sections.iter().map(|section| section.kind).collect();
        assert_eq!(kinds, [SectionKind::HandoutOnly, SectionKind::Solution]);
        assert!(sections[0].kind.is_left_out_of(Edition::Full));
        assert!(!sections[0].kind.is_left_out_of(Edition::Handout));
        assert!(sections[1].kind.is_left_out_of(Edition::Handout));
        let error =
            find_sections("::: handout\n```rust,symlab\nlet a = 1;\n```\n:::\n").unwrap_err();
        assert_eq!(error.line, Some(2));
        assert!(error.message.contains("prose only"), "{}", error.message);
        let unclosed = find_sections("::: handout\ntext\n").unwrap_err();
        assert!(
            unclosed.message.contains("`::: handout`"),
            "{}",
            unclosed.message
        );
    }
}
