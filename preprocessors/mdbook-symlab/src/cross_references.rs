//! Labels, numbers and cross-references: what a label names, the number it gets in its
//! chapter, and what a reference `@eq-name` in prose becomes.
//!
//! Labels follow Quarto: `eq-…` for displayed equations, `fig-…` for figures, `tbl-…` for
//! tables. An author labels displayed math as `$$ … $$ {#eq-name}`; a block labels what it
//! shows with `show!(…, label = "eq-name")`, which its record carries
//! (`symlab_outputs::Record::reference_label`). Prose, the author's or a block's `md!`, refers
//! to a label as `@eq-name`; `\@` escapes the `@`, and an `@` inside a word (an e-mail
//! address) is no reference.
//!
//! Numbers are per chapter, prefixed with the chapter's number from `SUMMARY.md` (none for an
//! unnumbered chapter): labelled equations count in the order they appear, the author's and
//! the blocks' together, and read `(c.k)`; every figure counts, labelled or not, as the figure
//! counters of the HTML page and of the PDF count them, and reads `Figure c.k`; labelled
//! tables count and read `Table c.k`. The numbers are taken from the full chapter, so the
//! handout, which leaves solution parts out, numbers everything as the full book does.
//!
//! The preprocessor sees every chapter in one run: [`BookLabels::collect`] numbers the labels
//! of all chapters after they ran, then checks every reference; [`BookLabels::link_references`]
//! turns the references of a rendered chapter into links.
//!
//! **Invariant:** every reference left in a rendered chapter names exactly one label of the
//! book. A reference to a missing label, a label defined twice, a label whose prefix does not
//! suit what it labels, and, in the handout, a reference from task text to a label that only a
//! solution part defines are each a [`LocatedProblem`] at the file, line and column of the
//! author's text.

use std::collections::BTreeMap;
use std::ops::Range;
use std::path::{Component, Path, PathBuf};

use pulldown_cmark::{Event, Options, Parser, Tag, TagEnd};
use symlab_outputs::{Record, escape_markup};

use crate::blocks::{ChapterScan, line_starts};
use crate::error::LocatedProblem;
use crate::render::Target;
use crate::run::{ChapterOutputs, Shown};
use crate::solutions::Edition;

/// What a label names, read from its prefix.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum LabelKind {
    /// `eq-…`: a displayed equation.
    Equation,
    /// `fig-…`: a figure.
    Figure,
    /// `tbl-…`: a table.
    Table,
}

impl LabelKind {
    /// The kind a label's prefix names, or `None` for any other word.
    pub fn of_label(label: &str) -> Option<LabelKind> {
        if label.starts_with("eq-") {
            Some(LabelKind::Equation)
        } else if label.starts_with("fig-") {
            Some(LabelKind::Figure)
        } else if label.starts_with("tbl-") {
            Some(LabelKind::Table)
        } else {
            None
        }
    }

    /// What a reference to the `number`th (e.g. `4.2`) of this kind reads.
    pub fn reference_text(self, number: &str) -> String {
        match self {
            LabelKind::Equation => format!("({number})"),
            LabelKind::Figure => format!("Figure {number}"),
            LabelKind::Table => format!("Table {number}"),
        }
    }

    fn prefix(self) -> &'static str {
        match self {
            LabelKind::Equation => "eq-",
            LabelKind::Figure => "fig-",
            LabelKind::Table => "tbl-",
        }
    }

    fn noun(self) -> &'static str {
        match self {
            LabelKind::Equation => "formula",
            LabelKind::Figure => "figure",
            LabelKind::Table => "table",
        }
    }

    fn thing(self) -> &'static str {
        match self {
            LabelKind::Equation => "a formula",
            LabelKind::Figure => "a figure",
            LabelKind::Table => "a table",
        }
    }
}

/// Whether `label` is a label: a known prefix and a name of ASCII letters, digits, `-` and
/// `_` that starts and ends with a letter or digit. Returns its kind.
pub fn check_label(label: &str) -> Result<LabelKind, String> {
    let kind = LabelKind::of_label(label).ok_or_else(|| {
        format!("`{label}` is not a label: labels start with `eq-` (equations), `fig-` (figures) or `tbl-` (tables)")
    })?;
    let name = &label[kind.prefix().len()..];
    let well_formed = !name.is_empty()
        && name.chars().all(is_name_character)
        && name.starts_with(|character: char| character.is_ascii_alphanumeric())
        && name.ends_with(|character: char| character.is_ascii_alphanumeric());
    if well_formed {
        Ok(kind)
    } else {
        Err(format!(
            "`{label}` is not a label: after `{}` come ASCII letters, digits, `-` and `_`, starting and ending with a letter or digit",
            kind.prefix()
        ))
    }
}

fn is_name_character(character: char) -> bool {
    character.is_ascii_alphanumeric() || character == '-' || character == '_'
}

/// A reference `@label` in Markdown.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ProseReference {
    /// The label, without `@`.
    pub label: String,
    /// Byte range of `@label` in the Markdown.
    pub range: Range<usize>,
}

/// The references of a piece of Markdown, in order: `@eq-…`, `@fig-…` and `@tbl-…` in its text,
/// not in code, math, HTML or link text. An `@` after a backslash (`\@`) or inside a word
/// (`name@example.org`) starts none.
pub fn find_references(markdown: &str) -> Vec<ProseReference> {
    let options = Options::ENABLE_MATH
        | Options::ENABLE_TABLES
        | Options::ENABLE_FOOTNOTES
        | Options::ENABLE_STRIKETHROUGH
        | Options::ENABLE_HEADING_ATTRIBUTES;
    let mut references = Vec::new();
    let mut in_code = false;
    let mut in_link = 0usize;
    for (event, range) in Parser::new_ext(markdown, options).into_offset_iter() {
        match event {
            Event::Start(Tag::CodeBlock(_)) => in_code = true,
            Event::End(TagEnd::CodeBlock) => in_code = false,
            Event::Start(Tag::Link { .. } | Tag::Image { .. }) => in_link += 1,
            Event::End(TagEnd::Link | TagEnd::Image) => in_link = in_link.saturating_sub(1),
            Event::Text(_) if !in_code && in_link == 0 => {
                references.extend(references_in_text(markdown, range));
            }
            _ => {}
        }
    }
    references
}

/// The references in the text at `range` of `markdown`, deciding escapes and word boundaries
/// on the source itself.
fn references_in_text(markdown: &str, range: Range<usize>) -> Vec<ProseReference> {
    let mut found = Vec::new();
    let text = &markdown[range.clone()];
    for (offset, _) in text.match_indices('@') {
        let at = range.start + offset;
        let before = markdown[..at].chars().next_back();
        let starts_word = match before {
            None => true,
            Some(character) => !(character.is_alphanumeric() || "\\/.+-_@".contains(character)),
        };
        if !starts_word {
            continue;
        }
        let rest = &markdown[at + 1..range.end];
        if LabelKind::of_label(rest).is_none() {
            continue;
        }
        let length = rest
            .find(|character: char| !is_name_character(character))
            .unwrap_or(rest.len());
        let label = rest[..length].trim_end_matches(['-', '_']);
        if check_label(label).is_ok() {
            found.push(ProseReference {
                label: label.to_string(),
                range: at..at + 1 + label.len(),
            });
        }
    }
    found
}

/// Where a chapter sits in the book.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ChapterPlace {
    /// The chapter file as messages name it, relative to the book root (`book/intro.md`).
    pub file: String,
    /// The chapter's path relative to the source directory (`intro.md`); its page is this path
    /// with `.html`.
    pub path: PathBuf,
    /// Its number from `SUMMARY.md` without the last dot (`1.5`), if it has one.
    pub number: Option<String>,
}

impl ChapterPlace {
    /// A place from mdBook's section number (`1.5.`), which unnumbered chapters lack.
    pub fn new(file: String, path: PathBuf, section_number: Option<String>) -> ChapterPlace {
        let number = section_number
            .map(|number| number.trim_end_matches('.').to_string())
            .filter(|number| !number.is_empty());
        ChapterPlace { file, path, number }
    }

    /// What comes before the count in the chapter's numbers: `1.5.`, or nothing.
    pub fn number_prefix(&self) -> String {
        self.number
            .as_ref()
            .map(|number| format!("{number}."))
            .unwrap_or_default()
    }
}

/// A numbered display, figure or table of a chapter, as the renderer needs it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Numbered {
    /// Its label, if it has one (figures are numbered without).
    pub label: Option<String>,
    /// Its number, e.g. `1.5.2`.
    pub number: String,
}

/// A label the author wrote after displayed math: `$$ … $$ {#eq-name}`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MathLabel {
    /// The label and number.
    pub numbered: Numbered,
    /// Byte range of ` {#eq-name}` after the math (the spaces before it included).
    pub range: Range<usize>,
}

/// The numbers of one chapter, for its renderer.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct ChapterNumbers {
    /// What comes before each count: the chapter's number and a dot (`1.5.`), or nothing.
    pub prefix: String,
    /// By (block index, index among what the block showed): labelled formulas and tables, and
    /// every figure.
    pub records: BTreeMap<(usize, usize), Numbered>,
    /// By index in [`ChapterScan::math`]: the author's labelled displays.
    pub math: BTreeMap<usize, MathLabel>,
}

/// One chapter as the labels see it.
#[derive(Debug, Clone, Copy)]
pub struct ChapterSource<'a> {
    /// Where it is.
    pub place: &'a ChapterPlace,
    /// Its Markdown as written.
    pub content: &'a str,
    /// Its blocks, math and solution sections.
    pub scan: &'a ChapterScan,
    /// What its blocks showed (none when it did not run).
    pub outputs: Option<&'a ChapterOutputs>,
}

/// Where a label is defined and what a reference to it reads.
#[derive(Debug, Clone, PartialEq, Eq)]
struct Definition {
    kind: LabelKind,
    number: String,
    chapter_path: PathBuf,
    in_solution: bool,
    location: (String, usize, usize),
}

/// Every label of the book with its number, and the numbers of each chapter.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct BookLabels {
    definitions: BTreeMap<String, Definition>,
    chapters: BTreeMap<String, ChapterNumbers>,
}

impl BookLabels {
    /// Numbers the labels of every chapter (in book order) and checks every reference of the
    /// book against them; the problems are returned with the labels, which stay usable.
    pub fn collect(
        chapters: &[ChapterSource<'_>],
        edition: Edition,
    ) -> (BookLabels, Vec<LocatedProblem>) {
        let mut labels = BookLabels::default();
        let mut problems = Vec::new();
        for chapter in chapters {
            let numbers = labels.number_chapter(chapter, &mut problems);
            labels.chapters.insert(chapter.place.file.clone(), numbers);
        }
        for chapter in chapters {
            labels.check_references(chapter, edition, &mut problems);
        }
        (labels, problems)
    }

    /// The numbers of the chapter `file` (empty for a chapter the book did not have).
    pub fn chapter(&self, file: &str) -> ChapterNumbers {
        self.chapters.get(file).cloned().unwrap_or_default()
    }

    /// What a reference to `label` reads (`(1.5.2)`, `Figure 1.5.1`), if the label exists.
    pub fn reference_text(&self, label: &str) -> Option<String> {
        self.definitions
            .get(label)
            .map(|definition| definition.kind.reference_text(&definition.number))
    }

    /// `rendered` (a chapter at `place` as the renderer made it) with every reference replaced:
    /// for HTML a link to the label's element on its page, for the PDF a Markdown link to
    /// `symlab-ref:LABEL` that the PDF renderer makes a link to the Typst label, elsewhere the
    /// number text alone. A reference to a label that does not exist is left as it is
    /// ([`BookLabels::collect`] has reported it).
    pub fn link_references(&self, rendered: &str, place: &ChapterPlace, target: Target) -> String {
        let mut replacements = Vec::new();
        for reference in find_references(rendered) {
            let Some(definition) = self.definitions.get(&reference.label) else {
                continue;
            };
            let text = definition.kind.reference_text(&definition.number);
            let replacement = match target {
                Target::Html => format!(
                    "<a class=\"symlab-reference\" href=\"{}\">{}</a>",
                    escape_markup(&page_link(
                        &place.path,
                        &definition.chapter_path,
                        &reference.label
                    )),
                    escape_markup(&text)
                ),
                Target::Pdf => {
                    symlab_outputs::pdf_exchange::reference_link(&text, &reference.label)
                }
                Target::CodeOnly => text,
            };
            replacements.push((reference.range, replacement));
        }
        crate::render::splice(rendered, replacements)
    }

    fn define(&mut self, label: &str, definition: Definition, problems: &mut Vec<LocatedProblem>) {
        if let Some(first) = self.definitions.get(label) {
            let (file, line, column) = &definition.location;
            problems.push(LocatedProblem {
                file: file.into(),
                line: *line,
                column: *column,
                message: format!(
                    "the label `{label}` is defined twice; it is first defined at {}:{}:{}, and a label must name one thing",
                    first.location.0, first.location.1, first.location.2
                ),
            });
            return;
        }
        self.definitions.insert(label.to_string(), definition);
    }

    fn number_chapter(
        &mut self,
        chapter: &ChapterSource<'_>,
        problems: &mut Vec<LocatedProblem>,
    ) -> ChapterNumbers {
        let place = chapter.place;
        let mut numbers = ChapterNumbers {
            prefix: place.number_prefix(),
            ..ChapterNumbers::default()
        };
        let locate = Locator::new(chapter.content);
        // Everything that may be numbered, by where it is in the chapter.
        enum Item<'r> {
            AuthorMath(usize, String, Range<usize>),
            Shown(usize, usize, &'r Record),
        }
        let mut items: Vec<(usize, usize, Item)> = Vec::new();
        for (index, math) in chapter.scan.math.iter().enumerate() {
            match author_label(chapter.content, math.range.end) {
                Some(Ok((label, range))) if math.display => {
                    items.push((math.range.start, 0, Item::AuthorMath(index, label, range)));
                }
                Some(Ok((label, range))) => problems.push(locate.problem(
                    &place.file,
                    range.start,
                    format!(
                        "`{{#{label}}}` follows inline math; only displayed math `$$ … $$` is numbered"
                    ),
                )),
                Some(Err((message, offset))) => {
                    problems.push(locate.problem(&place.file, offset, message));
                }
                None => {}
            }
        }
        if let Some(outputs) = chapter.outputs {
            for block in &chapter.scan.blocks {
                let Some(shown) = outputs.blocks.get(block.index) else {
                    continue;
                };
                for (position, item) in shown.iter().enumerate() {
                    if let Shown::Record { record } = item {
                        items.push((
                            block.range.start,
                            position,
                            Item::Shown(block.index, position, record),
                        ));
                    }
                }
            }
        }
        items.sort_by_key(|(offset, position, _)| (*offset, *position));
        let mut counts: BTreeMap<LabelKind, usize> = BTreeMap::new();
        let mut next_number = |kind: LabelKind| {
            let count = counts.entry(kind).or_insert(0);
            *count += 1;
            format!("{}{count}", numbers.prefix)
        };
        let mut record_numbers = BTreeMap::new();
        let mut math_numbers = BTreeMap::new();
        for (offset, _, item) in items {
            match item {
                Item::AuthorMath(index, label, range) => {
                    let at = range.end - 1 - label.len();
                    if let Err(message) = check_kind(&label, LabelKind::Equation) {
                        problems.push(locate.problem(&place.file, at, message));
                        continue;
                    }
                    let number = next_number(LabelKind::Equation);
                    let (line, column) = locate.line_column(at);
                    let definition = Definition {
                        kind: LabelKind::Equation,
                        number: number.clone(),
                        chapter_path: place.path.clone(),
                        in_solution: chapter.scan.in_solution_section(&range),
                        location: (place.file.clone(), line, column),
                    };
                    self.define(&label, definition, problems);
                    math_numbers.insert(
                        index,
                        MathLabel {
                            numbered: Numbered {
                                label: Some(label),
                                number,
                            },
                            range,
                        },
                    );
                }
                Item::Shown(block_index, position, record) => {
                    let kind = match record {
                        Record::Math { .. } => LabelKind::Equation,
                        Record::Figure { .. } | Record::AnimatedFigure { .. } => LabelKind::Figure,
                        Record::Table { .. } => LabelKind::Table,
                        _ => continue,
                    };
                    let label = record.reference_label();
                    if label.is_none() && kind != LabelKind::Figure {
                        continue;
                    }
                    let block = &chapter.scan.blocks[block_index];
                    let at = label
                        .and_then(|label| {
                            chapter.content[block.range.clone()]
                                .find(&format!("\"{label}\""))
                                .map(|found| block.range.start + found + 1)
                        })
                        .unwrap_or(offset);
                    if let Some(label) = label
                        && let Err(message) = check_kind(label, kind)
                    {
                        problems.push(locate.problem(&place.file, at, message));
                        continue;
                    }
                    let number = next_number(kind);
                    if let Some(label) = label {
                        let (line, column) = locate.line_column(at);
                        let definition = Definition {
                            kind,
                            number: number.clone(),
                            chapter_path: place.path.clone(),
                            in_solution: chapter.scan.is_solution(block),
                            location: (place.file.clone(), line, column),
                        };
                        self.define(label, definition, problems);
                    }
                    record_numbers.insert(
                        (block_index, position),
                        Numbered {
                            label: label.map(str::to_string),
                            number,
                        },
                    );
                }
            }
        }
        numbers.records = record_numbers;
        numbers.math = math_numbers;
        numbers
    }

    fn check_references(
        &self,
        chapter: &ChapterSource<'_>,
        edition: Edition,
        problems: &mut Vec<LocatedProblem>,
    ) {
        let place = chapter.place;
        let locate = Locator::new(chapter.content);
        // The author's prose (symlab blocks are code, so their text is not searched).
        let mut found: Vec<(String, usize, bool)> = find_references(chapter.content)
            .into_iter()
            .map(|reference| {
                let in_solution = chapter.scan.in_solution_section(&reference.range);
                (reference.label, reference.range.start, in_solution)
            })
            .collect();
        // The prose blocks wrote with `md!`, placed at the reference in the block's code when
        // it is written there, else at the block's fence.
        if let Some(outputs) = chapter.outputs {
            for block in &chapter.scan.blocks {
                let Some(shown) = outputs.blocks.get(block.index) else {
                    continue;
                };
                for item in shown {
                    let Shown::Record {
                        record: Record::Markdown { markdown, .. },
                    } = item
                    else {
                        continue;
                    };
                    for reference in find_references(markdown) {
                        let code = &chapter.content[block.range.clone()];
                        let at = code
                            .find(&format!("@{}", reference.label))
                            .map_or(block.range.start, |found| block.range.start + found);
                        found.push((reference.label, at, chapter.scan.is_solution(block)));
                    }
                }
            }
        }
        for (label, at, in_solution) in found {
            match self.definitions.get(&label) {
                None => problems.push(locate.problem(
                    &place.file,
                    at,
                    format!(
                        "`@{label}` refers to a label that does not exist: no {} of the book is labelled `{label}` (write `\\@` for an `@` that is no reference)",
                        LabelKind::of_label(&label).map_or("display", LabelKind::noun)
                    ),
                )),
                Some(definition)
                    if edition == Edition::Handout && definition.in_solution && !in_solution =>
                {
                    problems.push(locate.problem(
                        &place.file,
                        at,
                        format!(
                            "`@{label}` refers to {} that only a solution part defines ({}:{}:{}); the handout leaves it out, so its task text cannot refer to it",
                            definition.kind.thing(),
                            definition.location.0,
                            definition.location.1,
                            definition.location.2
                        ),
                    ));
                }
                Some(_) => {}
            }
        }
    }
}

/// Whether `label` is a well-formed label of `kind`.
fn check_kind(label: &str, kind: LabelKind) -> Result<(), String> {
    let found = check_label(label)?;
    if found == kind {
        Ok(())
    } else {
        Err(format!(
            "the label `{label}` is on {}, whose labels start with `{}`",
            kind.thing(),
            kind.prefix()
        ))
    }
}

/// An author's label after math: the label and the range it takes, or why it is not a label and
/// where.
type AuthorLabel = Result<(String, Range<usize>), (String, usize)>;

/// The label written right after math that ends at `end`: spaces or tabs, then `{#label}`.
/// Returns the label and the byte range from `end` to the closing brace, or a message and the
/// offset of an attribute that is not a well-formed label.
fn author_label(content: &str, end: usize) -> Option<AuthorLabel> {
    let rest = &content[end..];
    let spaces = rest.len() - rest.trim_start_matches([' ', '\t']).len();
    let attribute = rest[spaces..].strip_prefix("{#")?;
    let close = attribute.find('}')?;
    let label = &attribute[..close];
    if label.contains(char::is_whitespace) {
        return None;
    }
    let range = end..end + spaces + 2 + close + 1;
    Some(match check_label(label) {
        Ok(_) => Ok((label.to_string(), range)),
        Err(message) => Err((message, end + spaces + 2)),
    })
}

/// Lines and columns (1-based, columns in characters) of byte offsets of one text.
struct Locator<'a> {
    text: &'a str,
    line_starts: Vec<usize>,
}

impl<'a> Locator<'a> {
    fn new(text: &'a str) -> Locator<'a> {
        Locator {
            text,
            line_starts: line_starts(text),
        }
    }

    fn line_column(&self, offset: usize) -> (usize, usize) {
        let line = self.line_starts.partition_point(|start| *start <= offset);
        let start = self.line_starts[line - 1];
        let column = self.text[start..offset].chars().count() + 1;
        (line, column)
    }

    fn problem(&self, file: &str, offset: usize, message: String) -> LocatedProblem {
        let (line, column) = self.line_column(offset);
        LocatedProblem {
            file: file.into(),
            line,
            column,
            message,
        }
    }
}

/// The link from the page of the chapter at `from` to the element `id` on the page of the
/// chapter at `to` (both relative to the source directory): `#id` on the same page, else the
/// relative path of the other page and `#id`.
pub fn page_link(from: &Path, to: &Path, id: &str) -> String {
    if from == to {
        return format!("#{id}");
    }
    let directory: Vec<Component> = from
        .parent()
        .map(|parent| parent.components().collect())
        .unwrap_or_default();
    let page = to.with_extension("html");
    let target: Vec<Component> = page.components().collect();
    let shared = directory
        .iter()
        .zip(&target)
        .take_while(|(one, other)| one == other)
        .count();
    let mut parts: Vec<String> = vec!["..".to_string(); directory.len() - shared];
    parts.extend(
        target[shared..]
            .iter()
            .map(|component| component.as_os_str().to_string_lossy().into_owned()),
    );
    format!("{}#{id}", parts.join("/"))
}

/// ` id="LABEL"` for a numbered output that has a label, else nothing.
pub fn html_anchor(numbered: Option<&Numbered>) -> String {
    match numbered.and_then(|numbered| numbered.label.as_ref()) {
        Some(label) => format!(" id=\"{}\"", escape_markup(label)),
        None => String::new(),
    }
}

/// A labelled display in HTML: a `div` (a block's output) or `span` (the author's math, inside
/// a paragraph) holding the MathML and, at the right, its number.
pub fn numbered_display_html(element: &str, numbered: &Numbered, mathml: &str) -> String {
    let class = if element == "div" {
        "symlab-math symlab-numbered"
    } else {
        "symlab-numbered"
    };
    format!(
        "<{element} class=\"{class}\"{}>{mathml}<span class=\"symlab-equation-number\">({})</span></{element}>",
        html_anchor(Some(numbered)),
        escape_markup(&numbered.number)
    )
}

/// A table's caption in HTML: `Table 1.5.1: caption` for a numbered table, the caption alone
/// for another, nothing for an unnumbered table without a caption.
pub fn table_caption_html(numbered: Option<&Numbered>, caption: Option<&str>) -> String {
    match (numbered, caption) {
        (Some(numbered), caption) => format!(
            "<p class=\"symlab-caption\"><span class=\"symlab-number\">Table {}{}</span>{}</p>",
            escape_markup(&numbered.number),
            if caption.is_some() { ":" } else { "" },
            caption
                .map(|caption| format!(" {}", escape_markup(caption)))
                .unwrap_or_default()
        ),
        (None, Some(caption)) => {
            format!("<p class=\"symlab-caption\">{}</p>", escape_markup(caption))
        }
        (None, None) => String::new(),
    }
}

/// What puts the chapter's number before the count of a figure's caption in HTML: the page's
/// CSS counter counts the figures, and `--symlab-chapter`, set on each block's outputs, holds
/// the `1.5.` the count is prefixed with (nothing in an unnumbered chapter).
pub fn figure_chapter_style(prefix: &str) -> String {
    if prefix.is_empty() {
        String::new()
    } else {
        format!(" style=\"--symlab-chapter: '{}'\"", escape_markup(prefix))
    }
}

/// The argument that makes the PDF template's figure counter read `1.5.k` (nothing in an
/// unnumbered chapter, whose figures read `k`).
pub fn figure_chapter_argument(prefix: &str) -> String {
    if prefix.is_empty() {
        String::new()
    } else {
        format!(", chapter: {}", symlab_outputs::typst_string(prefix))
    }
}

/// What replaces an author's ` {#eq-…}` for the PDF renderer, right after the `$$`:
/// `<!--symlab-equation:LABEL:(NUMBER)-->`.
pub fn pdf_display_marker(label: &MathLabel) -> String {
    symlab_outputs::pdf_exchange::labelled_display_marker(
        label.numbered.label.as_deref().unwrap_or_default(),
        &label.numbered.number,
    )
}

#[cfg(test)]
#[path = "cross_references_tests.rs"]
mod tests;
