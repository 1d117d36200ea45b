//! The records a chapter program writes and the preprocessor reads, and the Markdown dialect the preprocessor hands the PDF renderer: the output formats of a symlab block.
//!
//! A chapter program writes everything it shows to its standard output. Plain `println!` text
//! goes there unchanged; every structured output is one [`Record`] serialised as JSON on a line
//! of its own that starts with [`RECORD_MARKER`]. Because both travel through the same stream,
//! their order is exactly the order in which the program produced them, and the reader never
//! has to guess which block a line of text belongs to.
//!
//! **Invariant:** a record line is `RECORD_MARKER`, one JSON object without raw newlines
//! (serde_json escapes them), and `\n`. Everything between the end of one record line and the
//! next marker is plain text output of the block that was current at that point.
//!
//! ```
//! use symlab_outputs::{Record, StreamItem, encode_record, split_stream};
//!
//! let mut stream = String::from("hello\n");
//! stream.push_str(&encode_record(&Record::BlockStart { block: 1 }));
//! let items = split_stream(&stream);
//! assert_eq!(items[0], StreamItem::Text("hello\n".to_string()));
//! assert_eq!(items[1], StreamItem::Record(Record::BlockStart { block: 1 }));
//! ```

use serde::{Deserialize, Serialize};

pub mod pdf_exchange;

/// The ASCII record-separator character that starts every record line.
pub const RECORD_MARKER: char = '\u{1e}';

/// Environment variable through which the preprocessor tells a chapter program that its
/// standard output is read as a record stream.
pub const STREAM_ENV: &str = "SYMLAB_RECORD_STREAM";

/// One formula in the three forms every renderer needs.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Formula {
    /// LaTeX math (no surrounding `$`), rendered to MathML for HTML.
    pub latex: String,
    /// Typst math (no surrounding `$`), used verbatim by the PDF renderer.
    pub typst: String,
    /// Plain Unicode text, for terminals, alt text and search.
    pub text: String,
}

/// A table cell: prose, code or a formula.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(tag = "cell", rename_all = "snake_case")]
pub enum Cell {
    /// Plain text, escaped by every renderer.
    Text {
        /// The text.
        text: String,
    },
    /// Source code, set in the code font and escaped by every renderer; the PDF may break
    /// its lines after `.`, `::` and `,` and before the `(` of a call, without adding a
    /// character.
    Code {
        /// The code.
        code: String,
    },
    /// A formula, typeset inline.
    Math {
        /// The formula.
        formula: Formula,
    },
}

/// What an inline value `{{ expr }}` of the prose shows in place of itself.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(tag = "content", rename_all = "snake_case")]
pub enum InlineContent {
    /// A formula set as inline math: an engine value, or a number formatted by its spec.
    Math {
        /// The formula.
        formula: Formula,
    },
    /// Text set as prose, escaped by every renderer.
    Text {
        /// The text.
        text: String,
    },
}

/// One still frame of an animated figure: what renderers where nothing moves (the PDF) show
/// instead of the animation, side by side with the other frames.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct FilmstripFrame {
    /// The frame as a complete, static SVG document.
    pub svg: String,
    /// What the frame shows, e.g. its time `t = 1.20 s`.
    pub label: String,
}

/// Where in the generated chapter program something happened, as the program itself sees it.
/// The preprocessor maps the line back to the Markdown file.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct ProgramLocation {
    /// The source file as reported by the panic location (the generated `main.rs`).
    pub file: String,
    /// 1-based line in that file.
    pub line: u32,
    /// 1-based column in that file.
    pub column: u32,
}

/// How a block failed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FailureKind {
    /// The block panicked; a failed `assert!` is a failed self-check and lands here.
    Panic,
    /// The block returned an error with `?`.
    Returned,
}

/// One structured output of a chapter program.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Record {
    /// The block with this 0-based index (in Markdown order) starts now.
    BlockStart {
        /// 0-based index of the block within its chapter.
        block: usize,
    },
    /// A displayed formula, optionally with a label shown before it (`label = formula`).
    Math {
        /// The label typeset before ` = formula`, if any.
        label: Option<Formula>,
        /// The formula.
        formula: Formula,
        /// The cross-reference label (`eq-…`) that numbers the display and lets prose refer
        /// to it as `@eq-…`.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        reference_label: Option<String>,
    },
    /// Text shown as preformatted output.
    Text {
        /// The text.
        text: String,
    },
    /// Prose in Markdown; `inline_math[i]` replaces the placeholder [`math_placeholder`]`(i)`.
    Markdown {
        /// The Markdown text with placeholders.
        markdown: String,
        /// Formulas referenced by placeholders in `markdown`.
        inline_math: Vec<Formula>,
    },
    /// A table with a header row.
    Table {
        /// Header cells.
        header: Vec<Cell>,
        /// Body rows.
        rows: Vec<Vec<Cell>>,
        /// Optional caption shown under the table.
        caption: Option<String>,
        /// The cross-reference label (`tbl-…`) that numbers the table and lets prose refer to
        /// it as `@tbl-…`.
        #[serde(default, skip_serializing_if = "Option::is_none")]
        reference_label: Option<String>,
    },
    /// A figure given as a complete SVG document.
    Figure {
        /// The SVG source.
        svg: String,
        /// Optional caption shown under the figure.
        caption: Option<String>,
        /// The cross-reference label (`fig-…`) that lets prose refer to the figure as
        /// `@fig-…` (every figure is numbered, labelled or not).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        reference_label: Option<String>,
    },
    /// An animated figure: an SVG document that moves by itself (CSS or SMIL, no script), and
    /// still frames of it for renderers where nothing moves.
    AnimatedFigure {
        /// The animated SVG source.
        svg: String,
        /// The still frames, in order.
        still_frames: Vec<FilmstripFrame>,
        /// Optional caption shown under the figure.
        caption: Option<String>,
        /// The cross-reference label (`fig-…`) that lets prose refer to the figure as
        /// `@fig-…` (every figure is numbered, labelled or not).
        #[serde(default, skip_serializing_if = "Option::is_none")]
        reference_label: Option<String>,
    },
    /// The current block failed; the program stops after this record.
    Failure {
        /// What failed.
        failure: FailureKind,
        /// The panic or error message.
        message: String,
        /// Where the panic happened, if known.
        location: Option<ProgramLocation>,
    },
    /// An `expect_error` block failed as it should; the message is shown as its output.
    ExpectedFailure {
        /// The panic or error message.
        message: String,
    },
    /// An `expect_error` block did not fail.
    UnexpectedSuccess,
    /// The value of an inline expression `{{ expr }}` in the prose after a block: not an
    /// output of the block, but what replaces the `{{ … }}` in the text.
    InlineValue {
        /// 0-based index of the inline value among those of its chapter, in Markdown order.
        inline: usize,
        /// What replaces it.
        content: InlineContent,
    },
    /// Every block ran; the program is about to exit normally.
    ChapterEnd,
}

impl Record {
    /// The record with the cross-reference label `reference_label`, or `None` when it is a
    /// kind of record that prose cannot refer to (text, prose, failures). Whether the label's
    /// prefix suits the record (`eq-` for formulas, `fig-` for figures, `tbl-` for tables) is
    /// the preprocessor's check, so that a wrong one is reported at the author's line.
    pub fn with_reference_label(mut self, label: &str) -> Option<Record> {
        match &mut self {
            Record::Math {
                reference_label, ..
            }
            | Record::Table {
                reference_label, ..
            }
            | Record::Figure {
                reference_label, ..
            }
            | Record::AnimatedFigure {
                reference_label, ..
            } => *reference_label = Some(label.to_string()),
            _ => return None,
        }
        Some(self)
    }

    /// The cross-reference label the record carries, if any.
    pub fn reference_label(&self) -> Option<&str> {
        match self {
            Record::Math {
                reference_label, ..
            }
            | Record::Table {
                reference_label, ..
            }
            | Record::Figure {
                reference_label, ..
            }
            | Record::AnimatedFigure {
                reference_label, ..
            } => reference_label.as_deref(),
            _ => None,
        }
    }
}

/// One piece of a chapter program's standard output.
#[derive(Debug, Clone, PartialEq)]
pub enum StreamItem {
    /// Plain text printed by the program.
    Text(String),
    /// A structured record.
    Record(Record),
    /// A record line that could not be decoded (a program that prints the marker itself).
    Malformed(String),
}

/// Serialises one record as a complete record line (marker, JSON, newline).
pub fn encode_record(record: &Record) -> String {
    let json = serde_json::to_string(record).expect("records always serialise");
    format!("{RECORD_MARKER}{json}\n")
}

/// The placeholder that stands for `inline_math[index]` inside a [`Record::Markdown`].
pub fn math_placeholder(index: usize) -> String {
    format!("\u{1f}symlab-math-{index}\u{1f}")
}

/// Splits a complete stream into text and records, in order.
pub fn split_stream(stream: &str) -> Vec<StreamItem> {
    let mut items = Vec::new();
    let mut reader = StreamReader::default();
    reader.push(stream, &mut items);
    reader.finish(&mut items);
    items
}

/// Incremental reader for a record stream that arrives in chunks.
///
/// Text is passed on as soon as it is known not to be part of a record line; a record is
/// passed on when its terminating newline has arrived.
#[derive(Debug, Default)]
pub struct StreamReader {
    pending: String,
    in_record: bool,
}

impl StreamReader {
    /// Feeds a chunk and appends every complete item to `items`.
    pub fn push(&mut self, chunk: &str, items: &mut Vec<StreamItem>) {
        self.pending.push_str(chunk);
        loop {
            if self.in_record {
                let Some(end) = self.pending.find('\n') else {
                    return;
                };
                let line: String = self.pending.drain(..=end).collect();
                let json = &line[..line.len() - 1];
                items.push(match serde_json::from_str::<Record>(json) {
                    Ok(record) => StreamItem::Record(record),
                    Err(_) => StreamItem::Malformed(json.to_string()),
                });
                self.in_record = false;
            } else {
                match self.pending.find(RECORD_MARKER) {
                    Some(start) => {
                        if start > 0 {
                            items.push(StreamItem::Text(self.pending[..start].to_string()));
                        }
                        self.pending.drain(..start + RECORD_MARKER.len_utf8());
                        self.in_record = true;
                    }
                    None => {
                        if !self.pending.is_empty() {
                            items.push(StreamItem::Text(std::mem::take(&mut self.pending)));
                        }
                        return;
                    }
                }
            }
        }
    }

    /// Flushes what is left at the end of the stream.
    pub fn finish(&mut self, items: &mut Vec<StreamItem>) {
        let rest = std::mem::take(&mut self.pending);
        if self.in_record {
            items.push(StreamItem::Malformed(rest));
        } else if !rest.is_empty() {
            items.push(StreamItem::Text(rest));
        }
        self.in_record = false;
    }
}

/// Text made safe for the content and attribute values of HTML and XML (SVG): `&`, `<`, `>`,
/// `"` and `'` become character references, everything else stays.
///
/// ```
/// assert_eq!(symlab_outputs::escape_markup("a<b & 'c\""), "a&lt;b &amp; &#39;c&quot;");
/// ```
pub fn escape_markup(text: &str) -> String {
    let mut escaped = String::with_capacity(text.len());
    for character in text.chars() {
        match character {
            '&' => escaped.push_str("&amp;"),
            '<' => escaped.push_str("&lt;"),
            '>' => escaped.push_str("&gt;"),
            '"' => escaped.push_str("&quot;"),
            '\'' => escaped.push_str("&#39;"),
            _ => escaped.push(character),
        }
    }
    escaped
}

/// A Typst string literal holding `text` exactly: what a renderer writes when a record's text
/// (a caption, a table cell, a title) becomes Typst source. Shared by the preprocessor's `pdf`
/// rendering and the PDF renderer, so both quote the same way.
///
/// ```
/// assert_eq!(symlab_outputs::typst_string("a \"b\"\n"), "\"a \\\"b\\\"\\n\"");
/// ```
pub fn typst_string(text: &str) -> String {
    let mut quoted = String::with_capacity(text.len() + 2);
    quoted.push('"');
    for character in text.chars() {
        match character {
            '"' => quoted.push_str("\\\""),
            '\\' => quoted.push_str("\\\\"),
            '\n' => quoted.push_str("\\n"),
            '\r' => quoted.push_str("\\r"),
            '\t' => quoted.push_str("\\t"),
            other => quoted.push(other),
        }
    }
    quoted.push('"');
    quoted
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn markup_escaping_covers_every_special_character() {
        assert_eq!(
            escape_markup("<script>&\"'</script>"),
            "&lt;script&gt;&amp;&quot;&#39;&lt;/script&gt;"
        );
        assert_eq!(escape_markup("plain ä"), "plain ä");
    }

    #[test]
    fn text_and_records_keep_their_order_across_chunk_boundaries() {
        let mut stream = String::from("first line\nno newline");
        stream.push_str(&encode_record(&Record::Text {
            text: "a\nb".into(),
        }));
        stream.push_str("after\n");
        stream.push_str(&encode_record(&Record::ChapterEnd));
        let whole = split_stream(&stream);
        for chunk_size in 1..8 {
            let mut reader = StreamReader::default();
            let mut items = Vec::new();
            let chars: Vec<char> = stream.chars().collect();
            for chunk in chars.chunks(chunk_size) {
                reader.push(&chunk.iter().collect::<String>(), &mut items);
            }
            reader.finish(&mut items);
            let merged = merge_text(items);
            assert_eq!(merged, whole, "chunk size {chunk_size}");
        }
        assert_eq!(
            whole,
            vec![
                StreamItem::Text("first line\nno newline".into()),
                StreamItem::Record(Record::Text {
                    text: "a\nb".into()
                }),
                StreamItem::Text("after\n".into()),
                StreamItem::Record(Record::ChapterEnd),
            ]
        );
    }

    #[test]
    fn an_animated_figure_keeps_its_still_frames_through_the_stream() {
        let record = Record::AnimatedFigure {
            svg: "<svg><style>@keyframes a{}</style></svg>\n".into(),
            still_frames: vec![
                FilmstripFrame {
                    svg: "<svg>0</svg>".into(),
                    label: "t = 0.00 s".into(),
                },
                FilmstripFrame {
                    svg: "<svg>1</svg>".into(),
                    label: "t = 1.00 s".into(),
                },
            ],
            caption: Some("A swing".into()),
            reference_label: Some("fig-swing".into()),
        };
        let line = encode_record(&record);
        assert_eq!(line.matches('\n').count(), 1, "one line: {line}");
        assert!(line.contains("\"kind\":\"animated_figure\""));
        assert!(line.contains("\"reference_label\":\"fig-swing\""));
        assert_eq!(split_stream(&line), vec![StreamItem::Record(record)]);
    }

    #[test]
    fn a_record_without_a_reference_label_reads_as_before_and_writes_no_field() {
        let line = "{\"kind\":\"figure\",\"svg\":\"<svg/>\",\"caption\":null}";
        let record: Record = serde_json::from_str(line).unwrap();
        assert_eq!(record.reference_label(), None);
        assert!(!encode_record(&record).contains("reference_label"));
        let labelled = record.with_reference_label("fig-a").unwrap();
        assert_eq!(labelled.reference_label(), Some("fig-a"));
        assert_eq!(
            Record::Text { text: "t".into() }.with_reference_label("eq-a"),
            None
        );
    }

    #[test]
    fn a_truncated_record_is_reported_as_malformed() {
        let items = split_stream("\u{1e}{\"kind\":\"chap");
        assert_eq!(
            items,
            vec![StreamItem::Malformed("{\"kind\":\"chap".into())]
        );
    }

    fn merge_text(items: Vec<StreamItem>) -> Vec<StreamItem> {
        let mut merged: Vec<StreamItem> = Vec::new();
        for item in items {
            if let (Some(StreamItem::Text(previous)), StreamItem::Text(text)) =
                (merged.last_mut(), &item)
            {
                previous.push_str(text);
                continue;
            }
            merged.push(item);
        }
        merged
    }
}
