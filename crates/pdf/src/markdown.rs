//! One processed chapter's Markdown turned into Typst markup.
//!
//! The chapter arrives as the symlab preprocessor left it for the `pdf` renderer (see
//! `preprocessors/mdbook-symlab/src/render.rs` for the exchange format): block code as
//! `rust,symlab-source` fences, outputs as `symlab-typst` fences of ready Typst, engine formulas
//! in prose as `<!--symlab-typst:…-->` comments, and `<!-- symlab-source-line N -->` markers
//! after blocks. Cross-references arrive resolved: a reference as a Markdown link to
//! `symlab-ref:LABEL` (its text the number, as in the HTML), which becomes a link to the Typst
//! label `<LABEL>`, and an author's labelled display as `$$…$$<!--symlab-equation:LABEL:(N)-->`,
//! which becomes the numbered display with that label. Everything else is ordinary CommonMark
//! with GitHub's tables, footnotes, strikethrough, task lists and admonitions, and
//! `$…$`/`$$…$$` LaTeX math, which the `latex` module converts.
//!
//! **Invariant:** text of the book never becomes Typst syntax. Prose is escaped character by
//! character, code and strings go through Typst string literals, and every element is written
//! with function syntax (`#strong[…]`, `#list(…)`), so Markdown nesting maps to Typst nesting
//! without depending on indentation or on what characters surround it. The only Typst taken
//! verbatim is the preprocessor's (made from the engine's Typst printer) and the math this
//! crate converts.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use pulldown_cmark::{
    Alignment, BlockQuoteKind, CodeBlockKind, Event, HeadingLevel, Options, Parser, Tag, TagEnd,
};

use symlab_outputs::pdf_exchange::{self, CHECK_LINE_START};
pub use symlab_outputs::typst_string;

use crate::latex::latex_to_typst;

/// The Markdown extensions the book may use.
pub fn markdown_options() -> Options {
    Options::ENABLE_TABLES
        | Options::ENABLE_FOOTNOTES
        | Options::ENABLE_STRIKETHROUGH
        | Options::ENABLE_TASKLISTS
        | Options::ENABLE_MATH
        | Options::ENABLE_GFM
        | Options::ENABLE_HEADING_ATTRIBUTES
}

/// What the converter needs to know about one chapter.
pub struct ChapterInput<'a> {
    /// The processed Markdown.
    pub content: &'a str,
    /// The chapter's source path relative to the book's source directory (for messages and
    /// for resolving relative links and images).
    pub source_path: &'a Path,
    /// Heading level of the chapter's own title in the document (1 for top-level chapters).
    pub title_level: usize,
    /// mdBook's section number ("1.2."), put before the title unless the title already starts
    /// with it.
    pub number: Option<String>,
    /// Whether block code is shown.
    pub include_code: bool,
}

/// Everything the book's chapters may link to: chapter files and heading ids.
#[derive(Debug, Default)]
pub struct LinkTargets {
    /// Typst labels that exist, by chapter source path and heading id ("" for the chapter).
    labels: BTreeSet<(PathBuf, String)>,
}

impl LinkTargets {
    /// Records the chapter at `source_path` and the ids of its headings.
    pub fn add_chapter(&mut self, source_path: &Path, content: &str) {
        self.labels
            .insert((source_path.to_path_buf(), String::new()));
        let mut slugs = SlugCounter::default();
        let mut in_heading: Option<String> = None;
        for event in Parser::new_ext(content, markdown_options()) {
            match event {
                Event::Start(Tag::Heading { id, .. }) => {
                    in_heading = Some(id.map(|id| id.to_string()).unwrap_or_default());
                }
                Event::Text(text) | Event::Code(text) => {
                    if let Some(heading) = in_heading.as_mut()
                        && !heading.starts_with('#')
                    {
                        heading.push_str(&text);
                    }
                }
                Event::End(TagEnd::Heading(_)) => {
                    if let Some(text) = in_heading.take() {
                        let id = slugs.id(&text);
                        self.labels.insert((source_path.to_path_buf(), id));
                    }
                }
                _ => {}
            }
        }
    }

    fn contains(&self, source_path: &Path, id: &str) -> bool {
        self.labels
            .contains(&(source_path.to_path_buf(), id.to_string()))
    }
}

/// mdBook-style heading ids: lower case, spaces to `-`, other punctuation dropped, repeats
/// numbered.
#[derive(Debug, Default)]
struct SlugCounter {
    seen: BTreeMap<String, usize>,
}

impl SlugCounter {
    fn id(&mut self, text: &str) -> String {
        let base: String = text
            .trim()
            .chars()
            .filter_map(|character| {
                if character.is_alphanumeric() || character == '_' || character == '-' {
                    Some(character.to_lowercase().next().unwrap_or(character))
                } else if character.is_whitespace() {
                    Some('-')
                } else {
                    None
                }
            })
            .collect();
        let count = self.seen.entry(base.clone()).or_insert(0);
        let id = if *count == 0 {
            base.clone()
        } else {
            format!("{base}-{count}")
        };
        *count += 1;
        id
    }
}

/// The Typst label of a chapter (heading id empty) or of a heading in it.
pub fn label_for(source_path: &Path, id: &str) -> String {
    let path: String = source_path
        .with_extension("")
        .to_string_lossy()
        .chars()
        .map(|character| {
            if character.is_ascii_alphanumeric() {
                character.to_ascii_lowercase()
            } else {
                '-'
            }
        })
        .collect();
    let id: String = id
        .chars()
        .map(|character| {
            if character.is_alphanumeric() || character == '-' || character == '_' {
                character
            } else {
                '-'
            }
        })
        .collect();
    if id.is_empty() {
        format!("chapter:{path}")
    } else {
        format!("chapter:{path}:{id}")
    }
}

/// A problem in a chapter, at a line of its Markdown source.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ChapterProblem {
    /// 1-based line in the chapter's source file.
    pub line: usize,
    /// What is wrong.
    pub message: String,
}

/// An image the chapter refers to: its path in the book's source directory and in the world.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ImageReference {
    /// Path relative to the book's source directory.
    pub source: PathBuf,
    /// Path in the Typst world.
    pub virtual_path: String,
}

/// The converted chapter.
#[derive(Debug, Default)]
pub struct ChapterTypst {
    /// Typst markup.
    pub markup: String,
    /// Images it uses.
    pub images: Vec<ImageReference>,
}

/// Maps byte offsets of the processed chapter to lines of its source, using the
/// `<!-- symlab-source-line N -->` markers.
struct SourceLines {
    /// Newline offsets of the processed text.
    newlines: Vec<usize>,
    /// (offset of the first character after a marker, source line there), ascending.
    anchors: Vec<(usize, usize)>,
}

impl SourceLines {
    fn new(content: &str) -> SourceLines {
        let newlines = content
            .match_indices('\n')
            .map(|(offset, _)| offset)
            .collect();
        SourceLines {
            newlines,
            anchors: pdf_exchange::source_line_markers(content),
        }
    }

    fn processed_line(&self, offset: usize) -> usize {
        self.newlines.partition_point(|&newline| newline < offset) + 1
    }

    /// The source line of the byte at `offset` of the processed text.
    fn source_line(&self, offset: usize) -> usize {
        let anchor = self
            .anchors
            .iter()
            .rev()
            .find(|(anchor_offset, _)| *anchor_offset <= offset);
        match anchor {
            Some(&(anchor_offset, line)) => {
                line + self.processed_line(offset) - self.processed_line(anchor_offset)
            }
            None => self.processed_line(offset),
        }
    }
}

/// What is being collected while a container is open.
enum Frame {
    /// Inline or block content of an element that becomes `#name[…]` or similar.
    Content(String),
    /// A list: its items so far.
    List {
        ordered_start: Option<u64>,
        items: Vec<String>,
        tight: bool,
    },
    /// A table: alignments, header cells, body rows.
    Table {
        alignments: Vec<Alignment>,
        header: Vec<String>,
        rows: Vec<Vec<String>>,
        in_header: bool,
    },
    /// A table row.
    Row(Vec<String>),
}

struct Converter<'a> {
    input: &'a ChapterInput<'a>,
    targets: &'a LinkTargets,
    lines: SourceLines,
    frames: Vec<Frame>,
    slugs: SlugCounter,
    seen_title: bool,
    footnotes: BTreeMap<String, String>,
    images: Vec<ImageReference>,
    problems: Vec<ChapterProblem>,
    /// The code block being read: (language, flags, text).
    code: Option<(String, Vec<String>, String)>,
    /// The heading being read: its level and explicit id.
    heading: Option<(usize, Option<String>)>,
    /// Links being read (their destinations), innermost last.
    links: Vec<String>,
    /// Whether an image's alt text is being read (it is dropped).
    in_image: usize,
    /// The `<span>`s open inside self-check lines (`<span class="symlab-check">`), innermost
    /// last: true for a check line, false for a span inside one.
    open_spans: Vec<bool>,
    /// The label and number of the display math being converted, read from the
    /// `<!--symlab-equation:…-->` marker right after it.
    display_label: Option<(String, String)>,
}

/// Converts one chapter, or says what in it cannot be converted (with source lines).
pub fn convert_chapter(
    input: &ChapterInput<'_>,
    targets: &LinkTargets,
) -> Result<ChapterTypst, Vec<ChapterProblem>> {
    let mut converter = Converter {
        input,
        targets,
        lines: SourceLines::new(input.content),
        frames: vec![Frame::Content(String::new())],
        slugs: SlugCounter::default(),
        seen_title: false,
        footnotes: BTreeMap::new(),
        images: Vec::new(),
        problems: Vec::new(),
        code: None,
        heading: None,
        links: Vec::new(),
        in_image: 0,
        open_spans: Vec::new(),
        display_label: None,
    };
    // Footnote definitions are collected first, so a reference can carry its text.
    converter.collect_footnotes();
    let parser = Parser::new_ext(input.content, markdown_options()).into_offset_iter();
    let mut footnote_depth = 0usize;
    for (event, range) in parser {
        match &event {
            Event::Start(Tag::FootnoteDefinition(_)) => {
                footnote_depth += 1;
                continue;
            }
            Event::End(TagEnd::FootnoteDefinition) => {
                footnote_depth -= 1;
                continue;
            }
            _ if footnote_depth > 0 => continue,
            Event::DisplayMath(_) => {
                converter.display_label =
                    pdf_exchange::labelled_display_after(&input.content[range.end..]);
            }
            _ => {}
        }
        converter.event(event, range.start);
    }
    if !converter.problems.is_empty() {
        return Err(converter.problems);
    }
    let markup = match converter.frames.pop() {
        Some(Frame::Content(markup)) => markup,
        _ => String::new(),
    };
    Ok(ChapterTypst {
        markup,
        images: converter.images,
    })
}

impl Converter<'_> {
    fn collect_footnotes(&mut self) {
        let parser = Parser::new_ext(self.input.content, markdown_options()).into_offset_iter();
        let mut current: Option<String> = None;
        let mut depth = 0usize;
        for (event, range) in parser {
            match event {
                Event::Start(Tag::FootnoteDefinition(label)) => {
                    depth += 1;
                    if depth == 1 {
                        current = Some(label.to_string());
                        self.frames.push(Frame::Content(String::new()));
                    }
                }
                Event::End(TagEnd::FootnoteDefinition) => {
                    depth -= 1;
                    if depth == 0
                        && let Some(label) = current.take()
                    {
                        let text = self.pop_content();
                        self.footnotes.insert(label, text.trim().to_string());
                    }
                }
                event if depth > 0 => self.event(event, range.start),
                _ => {}
            }
        }
    }

    fn problem(&mut self, offset: usize, message: String) {
        let line = self.lines.source_line(offset);
        self.problems.push(ChapterProblem { line, message });
    }

    fn out(&mut self) -> &mut String {
        for frame in self.frames.iter_mut().rev() {
            if let Frame::Content(text) = frame {
                return text;
            }
        }
        unreachable!("the bottom frame is content")
    }

    fn push(&mut self, text: &str) {
        self.out().push_str(text);
    }

    /// Starts a block element: ends the current line if there is text on it.
    fn block_break(&mut self) {
        let out = self.out();
        if !out.is_empty() && !out.ends_with("\n\n") {
            if out.ends_with('\n') {
                out.push('\n');
            } else {
                out.push_str("\n\n");
            }
        }
    }

    fn pop_content(&mut self) -> String {
        match self.frames.pop() {
            Some(Frame::Content(text)) => text,
            _ => unreachable!("content frames are popped by their own end event"),
        }
    }

    fn event(&mut self, event: Event<'_>, offset: usize) {
        if let Some((_, _, text)) = self.code.as_mut() {
            match event {
                Event::Text(code) => {
                    text.push_str(&code);
                    return;
                }
                Event::End(TagEnd::CodeBlock) => {}
                _ => return,
            }
        }
        if self.in_image > 0 {
            match event {
                Event::Start(Tag::Image { .. }) => self.in_image += 1,
                Event::End(TagEnd::Image) => self.in_image -= 1,
                _ => {}
            }
            return;
        }
        match event {
            Event::Start(tag) => self.start(tag, offset),
            Event::End(tag) => self.end(tag, offset),
            Event::Text(text) => {
                let escaped = escape_markup(&text);
                self.push(&escaped);
            }
            Event::Code(code) => {
                let raw = format!("#raw({});", typst_string(&code));
                self.push(&raw);
            }
            Event::InlineMath(latex) => match latex_to_typst(&latex) {
                Ok(typst) => {
                    let typst = typst.trim().to_string();
                    self.push(&format!("${typst}$"));
                }
                Err(error) => self.problem(
                    offset,
                    format!("this formula cannot be converted to Typst ({error}): ${latex}$"),
                ),
            },
            Event::DisplayMath(latex) => match latex_to_typst(&latex) {
                Ok(typst) => {
                    self.block_break();
                    let markup = match self.display_label.take() {
                        Some((label, number)) => format!(
                            "#metadata(none) <{label}>\n#symlab-numbered-math({}, $ {typst} $)\n\n",
                            typst_string(&number)
                        ),
                        None => format!("#symlab-display-math($ {typst} $)\n\n"),
                    };
                    self.push(&markup);
                }
                Err(error) => self.problem(
                    offset,
                    format!("this formula cannot be converted to Typst ({error}): $${latex}$$"),
                ),
            },
            Event::Html(html) => self.html(&html, true),
            Event::InlineHtml(html) => self.html(&html, false),
            Event::FootnoteReference(label) => match self.footnotes.get(label.as_ref()) {
                Some(text) => {
                    let footnote = format!("#footnote[{text}];");
                    self.push(&footnote);
                }
                None => self.problem(offset, format!("the footnote [^{label}] is not defined")),
            },
            Event::SoftBreak => self.push(" "),
            Event::HardBreak => self.push("\\\n"),
            Event::Rule => {
                self.block_break();
                self.push("#line(length: 100%, stroke: 0.5pt + luma(160))\n\n");
            }
            Event::TaskListMarker(done) => self.push(if done { "☑ " } else { "☐ " }),
        }
    }

    fn html(&mut self, html: &str, block: bool) {
        let trimmed = html.trim();
        if let Some(typst) = pdf_exchange::inline_typst_in_comment(trimmed) {
            self.push(&format!("${}$", typst.trim()));
            return;
        }
        // A block's self-check line (`checked!` in `crates/symlab`): its own box in the PDF.
        if trimmed == CHECK_LINE_START {
            self.open_spans.push(true);
            self.push("#symlab-check[");
            return;
        }
        if !self.open_spans.is_empty() {
            if trimmed.starts_with("<span") {
                self.open_spans.push(false);
            } else if trimmed == "</span>" && self.open_spans.pop() == Some(true) {
                self.push("]");
            }
            return;
        }
        if trimmed.eq_ignore_ascii_case("<br>") || trimmed.eq_ignore_ascii_case("<br/>") {
            self.push("\\\n");
            return;
        }
        // Other HTML (comments, the line markers, layout tags) has no meaning in the PDF.
        let _ = block;
    }

    fn start(&mut self, tag: Tag<'_>, offset: usize) {
        match tag {
            Tag::Paragraph => {
                if !matches!(self.frames.last(), Some(Frame::Content(text)) if text.is_empty()) {
                    self.block_break();
                }
            }
            Tag::Heading { level, id, .. } => {
                self.block_break();
                self.heading = Some((heading_level(level), id.map(|id| id.to_string())));
                self.frames.push(Frame::Content(String::new()));
            }
            Tag::BlockQuote(_) => {
                self.block_break();
                self.frames.push(Frame::Content(String::new()));
            }
            Tag::CodeBlock(kind) => {
                let info = match kind {
                    CodeBlockKind::Fenced(info) => info.to_string(),
                    CodeBlockKind::Indented => String::new(),
                };
                let mut words = info
                    .split([',', ' '])
                    .map(str::trim)
                    .filter(|word| !word.is_empty());
                let language = words.next().unwrap_or_default().to_string();
                let flags = words.map(str::to_string).collect();
                self.code = Some((language, flags, String::new()));
            }
            Tag::HtmlBlock => {}
            Tag::List(start) => {
                self.block_break();
                self.frames.push(Frame::List {
                    ordered_start: start,
                    items: Vec::new(),
                    tight: true,
                });
            }
            Tag::Item => self.frames.push(Frame::Content(String::new())),
            Tag::FootnoteDefinition(_) => {}
            Tag::DefinitionList
            | Tag::DefinitionListTitle
            | Tag::DefinitionListDefinition
            | Tag::MetadataBlock(_) => {}
            Tag::Table(alignments) => {
                self.block_break();
                self.frames.push(Frame::Table {
                    alignments,
                    header: Vec::new(),
                    rows: Vec::new(),
                    in_header: false,
                });
            }
            Tag::TableHead => {
                if let Some(Frame::Table { in_header, .. }) = self.frames.last_mut() {
                    *in_header = true;
                }
                self.frames.push(Frame::Row(Vec::new()));
            }
            Tag::TableRow => self.frames.push(Frame::Row(Vec::new())),
            Tag::TableCell => self.frames.push(Frame::Content(String::new())),
            Tag::Emphasis
            | Tag::Strong
            | Tag::Strikethrough
            | Tag::Superscript
            | Tag::Subscript => self.frames.push(Frame::Content(String::new())),
            Tag::Link { dest_url, .. } => {
                self.links.push(dest_url.to_string());
                self.frames.push(Frame::Content(String::new()));
            }
            Tag::Image { dest_url, .. } => {
                self.in_image = 1;
                self.image(&dest_url, offset);
            }
        }
    }

    fn end(&mut self, tag: TagEnd, offset: usize) {
        match tag {
            TagEnd::Paragraph => {
                let in_item = self.frames.len() >= 2
                    && matches!(self.frames[self.frames.len() - 2], Frame::List { .. });
                if in_item {
                    // A paragraph inside an item makes the list loose.
                    let index = self.frames.len() - 2;
                    if let Frame::List { tight, .. } = &mut self.frames[index] {
                        *tight = false;
                    }
                }
                self.push("\n\n");
            }
            TagEnd::Heading(_) => {
                let text = self.pop_content();
                let (level, explicit_id) = self.heading.take().unwrap_or((1, None));
                self.heading_markup(level, explicit_id, text.trim());
            }
            TagEnd::BlockQuote(kind) => {
                let text = self.pop_content();
                let markup = match kind {
                    None => format!("#quote(block: true)[{}]\n\n", text.trim()),
                    Some(kind) => {
                        let (title, colour) = admonition(kind);
                        format!(
                            "#symlab-admonition({}, {colour})[{}]\n\n",
                            typst_string(title),
                            text.trim()
                        )
                    }
                };
                self.push(&markup);
            }
            TagEnd::CodeBlock => {
                if let Some((language, flags, text)) = self.code.take() {
                    self.code_block(&language, &flags, &text);
                }
            }
            TagEnd::HtmlBlock => {}
            TagEnd::List(_) => {
                if let Some(Frame::List {
                    ordered_start,
                    items,
                    tight,
                }) = self.frames.pop()
                {
                    let items: Vec<String> = items
                        .iter()
                        .map(|item| format!("[{}]", item.trim()))
                        .collect();
                    let markup = match ordered_start {
                        Some(start) => format!(
                            "#enum(tight: {tight}, start: {start}, {})\n\n",
                            items.join(", ")
                        ),
                        None => format!("#list(tight: {tight}, {})\n\n", items.join(", ")),
                    };
                    self.push(&markup);
                }
            }
            TagEnd::Item => {
                let text = self.pop_content();
                if let Some(Frame::List { items, .. }) = self.frames.last_mut() {
                    items.push(text);
                }
            }
            TagEnd::FootnoteDefinition => {}
            TagEnd::DefinitionList
            | TagEnd::DefinitionListTitle
            | TagEnd::DefinitionListDefinition
            | TagEnd::MetadataBlock(_) => {}
            TagEnd::Table => {
                if let Some(Frame::Table {
                    alignments,
                    header,
                    rows,
                    ..
                }) = self.frames.pop()
                {
                    let markup = table_markup(&alignments, &header, &rows);
                    self.push(&markup);
                }
            }
            TagEnd::TableHead | TagEnd::TableRow => {
                if let Some(Frame::Row(cells)) = self.frames.pop()
                    && let Some(Frame::Table {
                        header,
                        rows,
                        in_header,
                        ..
                    }) = self.frames.last_mut()
                {
                    if *in_header {
                        *header = cells;
                        *in_header = false;
                    } else {
                        rows.push(cells);
                    }
                }
            }
            TagEnd::TableCell => {
                let text = self.pop_content();
                if let Some(Frame::Row(cells)) = self.frames.last_mut() {
                    cells.push(text.trim().to_string());
                }
            }
            TagEnd::Emphasis => self.wrap("emph"),
            TagEnd::Strong => self.wrap("strong"),
            TagEnd::Strikethrough => self.wrap("strike"),
            TagEnd::Superscript => self.wrap("super"),
            TagEnd::Subscript => self.wrap("sub"),
            TagEnd::Link => {
                let text = self.pop_content();
                let destination = self.links.pop().unwrap_or_default();
                let markup = self.link_markup(&destination, &text, offset);
                self.push(&markup);
            }
            TagEnd::Image => {}
        }
    }

    fn wrap(&mut self, function: &str) {
        let text = self.pop_content();
        self.push(&format!("#{function}[{text}];"));
    }

    fn heading_markup(&mut self, markdown_level: usize, explicit_id: Option<String>, text: &str) {
        let plain = plain_heading_text(text);
        let id = explicit_id.unwrap_or_else(|| self.slugs.id(&plain));
        let source_path = self.input.source_path;
        let is_title = !self.seen_title && markdown_level == 1;
        let level = if is_title {
            self.seen_title = true;
            self.input.title_level
        } else {
            (self.input.title_level + markdown_level.saturating_sub(1)).max(1)
        };
        let mut body = text.to_string();
        let mut labels = vec![label_for(source_path, &id)];
        if is_title {
            if let Some(number) = &self.input.number {
                let number = number.trim_end_matches('.');
                if !plain.trim_start().starts_with(number) {
                    body = format!("{} {body}", escape_markup(number));
                }
            }
            labels.push(label_for(source_path, ""));
        }
        self.block_break();
        // A heading carries one label; a chapter title is also the chapter's link target,
        // which gets an empty anchor of its own just before it.
        let mut markup = String::new();
        if labels.len() == 2 {
            markup.push_str(&format!("#metadata(none) <{}>\n", labels[1]));
        }
        markup.push_str(&format!(
            "#heading(level: {level})[{body}] <{}>\n\n",
            labels[0]
        ));
        self.push(&markup);
    }

    fn code_block(&mut self, language: &str, flags: &[String], text: &str) {
        if language == pdf_exchange::TYPST_FENCE_INFO {
            self.block_break();
            self.push(text);
            self.push("\n");
            return;
        }
        let from_block = flags
            .iter()
            .any(|flag| flag == pdf_exchange::SOURCE_FENCE_FLAG);
        if from_block && !self.input.include_code {
            return;
        }
        let code = if language == "rust" {
            remove_hidden_lines(text)
        } else {
            text.trim_end_matches('\n').to_string()
        };
        self.block_break();
        let language = if language.is_empty() {
            "none".to_string()
        } else {
            typst_string(language)
        };
        self.push(&format!(
            "#symlab-code({language}, {})\n\n",
            typst_string(&code)
        ));
    }

    fn link_markup(&mut self, destination: &str, text: &str, offset: usize) -> String {
        if let Some(label) = pdf_exchange::reference_label(destination) {
            return format!("#link(<{label}>)[{text}];");
        }
        let is_external = destination.contains("://") || destination.starts_with("mailto:");
        if is_external {
            return format!("#link({})[{text}];", typst_string(destination));
        }
        let (path, fragment) = match destination.split_once('#') {
            Some((path, fragment)) => (path, fragment),
            None => (destination, ""),
        };
        let target_path = if path.is_empty() {
            self.input.source_path.to_path_buf()
        } else {
            let base = self.input.source_path.parent().unwrap_or(Path::new(""));
            normalise(&base.join(path))
        };
        let target_path = if target_path.extension().is_some_and(|ext| ext == "html") {
            target_path.with_extension("md")
        } else {
            target_path
        };
        if self.targets.contains(&target_path, fragment) {
            return format!("#link(<{}>)[{text}];", label_for(&target_path, fragment));
        }
        if self.targets.contains(&target_path, "") {
            return format!("#link(<{}>)[{text}];", label_for(&target_path, ""));
        }
        let _ = offset;
        // A link to something outside the book (a file of the repository) is shown as text.
        text.to_string()
    }

    fn image(&mut self, destination: &str, offset: usize) {
        if destination.contains("://") {
            self.problem(
                offset,
                format!("the image {destination} is not a file of the book: the PDF embeds only local images"),
            );
            return;
        }
        let base = self.input.source_path.parent().unwrap_or(Path::new(""));
        let source = normalise(&base.join(destination));
        let virtual_path = format!("/images/{}", source.to_string_lossy().replace('\\', "/"));
        self.images.push(ImageReference {
            source,
            virtual_path: virtual_path.clone(),
        });
        self.push(&format!("#symlab-image({});", typst_string(&virtual_path)));
    }
}

fn heading_level(level: HeadingLevel) -> usize {
    match level {
        HeadingLevel::H1 => 1,
        HeadingLevel::H2 => 2,
        HeadingLevel::H3 => 3,
        HeadingLevel::H4 => 4,
        HeadingLevel::H5 => 5,
        HeadingLevel::H6 => 6,
    }
}

fn admonition(kind: BlockQuoteKind) -> (&'static str, &'static str) {
    match kind {
        BlockQuoteKind::Note => ("Note", "rgb(\"#0072b2\")"),
        BlockQuoteKind::Tip => ("Tip", "rgb(\"#009e73\")"),
        BlockQuoteKind::Important => ("Important", "rgb(\"#cc79a7\")"),
        BlockQuoteKind::Warning => ("Warning", "rgb(\"#e69f00\")"),
        BlockQuoteKind::Caution => ("Caution", "rgb(\"#d55e00\")"),
    }
}

fn table_markup(alignments: &[Alignment], header: &[String], rows: &[Vec<String>]) -> String {
    let n_columns = alignments
        .len()
        .max(header.len())
        .max(rows.iter().map(Vec::len).max().unwrap_or(0))
        .max(1);
    let align: Vec<&str> = (0..n_columns)
        .map(|column| match alignments.get(column) {
            Some(Alignment::Center) => "center",
            Some(Alignment::Right) => "right",
            _ => "left",
        })
        .collect();
    let cell = |text: &String| format!("[{text}]");
    let mut markup = format!(
        "#symlab-markdown-table(columns: {n_columns}, align: ({},), ",
        align.join(", ")
    );
    let header_cells: Vec<String> = header.iter().map(cell).collect();
    markup.push_str(&format!("header: ({},), ", header_cells.join(", ")));
    let body: Vec<String> = rows
        .iter()
        .flat_map(|row| {
            let mut cells: Vec<String> = row.iter().map(cell).collect();
            cells.resize(n_columns, "[]".to_string());
            cells
        })
        .collect();
    markup.push_str(&format!("body: ({},))\n\n", body.join(", ")));
    markup
}

/// The text of a heading's Typst markup without markup, for its id.
fn plain_heading_text(markup: &str) -> String {
    let mut plain = String::new();
    let mut characters = markup.chars().peekable();
    while let Some(character) = characters.next() {
        match character {
            '\\' => {
                if let Some(next) = characters.next() {
                    plain.push(next);
                }
            }
            '#' => {
                // Skip a function name; its bracketed or quoted content is kept.
                while characters
                    .peek()
                    .is_some_and(|next| next.is_alphanumeric() || *next == '.')
                {
                    characters.next();
                }
            }
            '[' | ']' | '(' | ')' | '"' | '$' => {}
            other => plain.push(other),
        }
    }
    plain
}

/// Removes rustdoc's hidden lines (`# ` at the start, or a lone `#`); `##` becomes `#`.
fn remove_hidden_lines(code: &str) -> String {
    code.trim_end_matches('\n')
        .lines()
        .filter_map(|line| {
            let trimmed = line.trim_start();
            if trimmed == "#" || trimmed.starts_with("# ") {
                None
            } else if let Some(rest) = trimmed.strip_prefix("##") {
                let indent = &line[..line.len() - trimmed.len()];
                Some(format!("{indent}#{rest}"))
            } else {
                Some(line.to_string())
            }
        })
        .collect::<Vec<_>>()
        .join("\n")
}

fn normalise(path: &Path) -> PathBuf {
    let mut normal = PathBuf::new();
    for component in path.components() {
        match component {
            std::path::Component::ParentDir => {
                normal.pop();
            }
            std::path::Component::CurDir => {}
            other => normal.push(other),
        }
    }
    normal
}

/// Escapes prose so that no character of it is Typst markup syntax.
pub fn escape_markup(text: &str) -> String {
    let mut escaped = String::with_capacity(text.len());
    for character in text.chars() {
        match character {
            '\\' | '*' | '_' | '`' | '#' | '$' | '<' | '>' | '@' | '[' | ']' | '~' | '/' | '='
            | '-' | '+' | '"' | '\'' => {
                escaped.push('\\');
                escaped.push(character);
            }
            '\n' => escaped.push(' '),
            other => escaped.push(other),
        }
    }
    escaped
}

#[cfg(test)]
mod tests {
    use super::*;

    fn convert(content: &str) -> Result<String, Vec<ChapterProblem>> {
        let path = Path::new("chapter.md");
        let mut targets = LinkTargets::default();
        targets.add_chapter(path, content);
        targets.add_chapter(Path::new("other.md"), "# Other\n\n## Part two\n");
        let input = ChapterInput {
            content,
            source_path: path,
            title_level: 2,
            number: Some("1.3.".into()),
            include_code: true,
        };
        convert_chapter(&input, &targets).map(|chapter| chapter.markup)
    }

    #[test]
    fn the_title_gets_the_books_number_and_sections_sit_below_it() {
        let markup = convert("# Title\n\n## Section *one*\n").unwrap();
        assert!(
            markup.contains("#heading(level: 2)[1.3 Title] <chapter:chapter:title>"),
            "{markup}"
        );
        assert!(
            markup.contains("#metadata(none) <chapter:chapter>"),
            "{markup}"
        );
        assert!(
            markup
                .contains("#heading(level: 3)[Section #emph[one];] <chapter:chapter:section-one>"),
            "{markup}"
        );
        let numbered = convert("# 1.3 Title\n").unwrap();
        assert!(numbered.contains("[1.3 Title]"), "{numbered}");
    }

    #[test]
    fn resolved_references_link_to_their_labels_and_a_labelled_display_carries_one() {
        let markup = convert(concat!(
            "Then\n$$y = 2$$<!--symlab-equation:eq-y:(1.3.1)-->\nholds, by ",
            "[(1.3.1)](symlab-ref:eq-y) and [Figure 2.1](symlab-ref:fig-box).\n",
        ))
        .unwrap();
        assert!(
            markup.contains(
                "#metadata(none) <eq-y>\n#symlab-numbered-math(\"(1.3.1)\", $ y = 2 $)\n\n"
            ),
            "{markup}"
        );
        assert!(
            markup.contains("by #link(<eq-y>)[(1.3.1)]; and #link(<fig-box>)[Figure 2.1];."),
            "{markup}"
        );
        assert!(!markup.contains("symlab-equation:"), "{markup}");
        let unlabelled = convert("$$y = 2$$\n").unwrap();
        assert!(
            unlabelled.contains("#symlab-display-math($ y = 2 $)"),
            "{unlabelled}"
        );
    }

    #[test]
    fn prose_characters_never_become_markup() {
        let markup = convert("a *b* `c#d` = [x] 1 < 2 @z 5 - 3 // not a comment\n").unwrap();
        assert!(
            markup.contains(
                "a #emph[b]; #raw(\"c#d\"); \\= \\[x\\] 1 \\< 2 \\@z 5 \\- 3 \\/\\/ not a comment"
            ),
            "{markup}"
        );
    }

    #[test]
    fn lists_tables_quotes_links_and_footnotes() {
        let markup = convert(concat!(
            "- one\n- two\n  1. nested\n\n",
            "| a | b |\n|:--|--:|\n| 1 | $x$ |\n\n",
            "> quoted\n\n",
            "> [!NOTE]\n> noted\n\n",
            "See [the other](other.md#part-two), [web](https://example.org) and [gone](gone.md).[^n]\n\n",
            "[^n]: The note.\n",
        ))
        .unwrap();
        assert!(
            markup.contains(
                "#list(tight: true, [one], [two\n\n#enum(tight: true, start: 1, [nested])])"
            ),
            "{markup}"
        );
        assert!(
            markup.contains("#symlab-markdown-table(columns: 2, align: (left, right,), header: ([a], [b],), body: ([1], [$x$],))"),
            "{markup}"
        );
        assert!(markup.contains("#quote(block: true)[quoted]"), "{markup}");
        assert!(markup.contains("#symlab-admonition(\"Note\""), "{markup}");
        assert!(
            markup.contains("#link(<chapter:other:part-two>)[the other];"),
            "{markup}"
        );
        assert!(
            markup.contains("#link(\"https://example.org\")[web];"),
            "{markup}"
        );
        assert!(
            markup.contains(" and gone.#footnote[The note.];"),
            "{markup}"
        );
    }

    #[test]
    fn code_loses_hidden_lines_and_typst_blocks_pass_through() {
        let markup = convert(concat!(
            "```rust\n# hidden\nshown\n##[attr]\n```\n\n",
            "```rust,symlab-source\nlet x = 1;\n```\n\n",
            "```symlab-typst\n#symlab-equation(none, $ 47/31 $)\n```\n\n",
            "So <!--symlab-typst:a%2D%3Eb--> holds.\n",
        ))
        .unwrap();
        assert!(
            markup.contains("#symlab-code(\"rust\", \"shown\\n#[attr]\")"),
            "{markup}"
        );
        assert!(
            markup.contains("#symlab-code(\"rust\", \"let x = 1;\")"),
            "{markup}"
        );
        assert!(
            markup.contains("#symlab-equation(none, $ 47/31 $)"),
            "{markup}"
        );
        assert!(markup.contains("So $a->b$ holds."), "{markup}");
    }

    #[test]
    fn a_self_check_line_becomes_its_box_with_its_math_and_escaped_text() {
        let markup = convert(concat!(
            "<span class=\"symlab-check\">checked: L\\{F\\} at <!--symlab-typst:a%2D%3Eb--> ",
            "and <span>kept</span></span>\n",
        ))
        .unwrap();
        assert!(
            markup.contains("#symlab-check[checked: L{F} at $a->b$ and kept]"),
            "{markup}"
        );
    }

    #[test]
    fn block_code_can_be_left_out() {
        let path = Path::new("chapter.md");
        let content = "```rust,symlab-source\nlet x = 1;\n```\n\n```rust\nkept\n```\n";
        let input = ChapterInput {
            content,
            source_path: path,
            title_level: 1,
            number: None,
            include_code: false,
        };
        let markup = convert_chapter(&input, &LinkTargets::default())
            .unwrap()
            .markup;
        assert!(!markup.contains("let x"), "{markup}");
        assert!(markup.contains("kept"), "{markup}");
    }

    #[test]
    fn an_unconvertible_formula_names_its_source_line_after_a_block() {
        // Lines 1-3 of the source were a block; the preprocessor's marker says that the text
        // after it is line 4, whatever the outputs in between made of the processed lines.
        let content = concat!(
            "```symlab-typst\n#symlab-output(\"a\")\n#symlab-output(\"b\")\n```\n\n",
            "<!-- symlab-source-line 4 -->\n\n",
            "Fine $x$.\n\nBroken $\\nosuchcommand$ here.\n",
        );
        let problems = convert(content).unwrap_err();
        assert_eq!(problems.len(), 1, "{problems:?}");
        assert_eq!(problems[0].line, 6, "{problems:?}");
        assert!(
            problems[0].message.contains("\\nosuchcommand"),
            "{problems:?}"
        );
        let problems = convert("# T\n\nline 3 $\\bad$\n").unwrap_err();
        assert_eq!(problems[0].line, 3);
    }
}
