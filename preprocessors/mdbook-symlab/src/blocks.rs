//! Finding the `rust,symlab` blocks and the author-written math of a chapter.
//!
//! **Invariant:** every byte range returned here is a range of the chapter text exactly as
//! given, so the renderer can splice replacements into the original Markdown without
//! re-serialising it; line numbers are 1-based lines of that same text.

use std::ops::Range;

use pulldown_cmark::{CodeBlockKind, Event, Options, Parser, Tag, TagEnd};

use crate::error::ChapterError;
use crate::inline_values::{InlineExpression, find_inline_values};
use crate::solutions::{SectionKind, SolutionSection, find_sections};

/// How a block is run and shown, from the words after `symlab` in its info string.
#[derive(Debug, Clone, Default, PartialEq, Eq, serde::Serialize)]
pub struct BlockOptions {
    /// Run the block but show only its outputs.
    pub hide: bool,
    /// Show the block but do not run it (it is still compiled).
    pub no_run: bool,
    /// The block must fail; its error is shown as its output.
    pub expect_error: bool,
    /// Seconds this block may run, overriding the book's limit.
    pub timeout_seconds: Option<u64>,
    /// Part of the solution: it runs in every build (later blocks may use its variables), and
    /// the handout leaves out its code and outputs. Not part of the cache key, since it does
    /// not change what the program does.
    #[serde(skip)]
    pub solution: bool,
}

/// One `rust,symlab` block of a chapter.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SymlabBlock {
    /// 0-based index among the chapter's symlab blocks.
    pub index: usize,
    /// Byte range of the whole fenced block (fences included) in the chapter text.
    pub range: Range<usize>,
    /// 1-based line of the opening fence.
    pub fence_line: usize,
    /// The code lines, without fences, as written (hidden lines still carry their `# `).
    pub lines: Vec<String>,
    /// The block's options.
    pub options: BlockOptions,
}

impl SymlabBlock {
    /// 1-based line of the first code line.
    pub fn first_code_line(&self) -> usize {
        self.fence_line + 1
    }
}

/// Author-written math in the prose of a chapter.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ProseMath {
    /// Byte range of the math including its `$` delimiters.
    pub range: Range<usize>,
    /// The LaTeX source between the delimiters.
    pub latex: String,
    /// Whether it was `$$...$$` display math.
    pub display: bool,
    /// 1-based line where it starts.
    pub line: usize,
}

/// Everything the preprocessor replaces in one chapter.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct ChapterScan {
    /// The symlab blocks, in order.
    pub blocks: Vec<SymlabBlock>,
    /// The prose math, in order.
    pub math: Vec<ProseMath>,
    /// The `::: solution` sections, in order.
    pub solutions: Vec<SolutionSection>,
    /// The inline values `{{ expr }}` of the prose, in order.
    pub inline_values: Vec<InlineExpression>,
}

impl ChapterScan {
    /// Whether the handout leaves `block` out: a `solution` block or one inside a section.
    pub fn is_solution(&self, block: &SymlabBlock) -> bool {
        block.options.solution || self.in_solution_section(&block.range)
    }

    /// Whether `range` lies inside a `::: solution` section.
    pub fn in_solution_section(&self, range: &Range<usize>) -> bool {
        self.solutions
            .iter()
            .any(|section| section.kind == SectionKind::Solution && section.contains(range))
    }
}

/// What a line of block code is when it is compiled and when it is shown.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CodeLine<'a> {
    /// Compiled and shown.
    Visible(&'a str),
    /// Compiled but not shown (written with a leading `# `, as in rustdoc).
    Hidden(&'a str),
}

impl<'a> CodeLine<'a> {
    /// Classifies a line with rustdoc's rules: `# x` and a lone `#` are hidden, `##x` is the
    /// visible line `#x`, everything else (including `#[attr]`) is visible.
    pub fn classify(line: &'a str) -> CodeLine<'a> {
        let trimmed = line.trim_start();
        let indent = line.len() - trimmed.len();
        if trimmed == "#" {
            CodeLine::Hidden("")
        } else if let Some(rest) = trimmed.strip_prefix("# ") {
            let _ = indent;
            CodeLine::Hidden(rest)
        } else if trimmed.starts_with("##") {
            CodeLine::Visible(&line[indent + 1..])
        } else {
            CodeLine::Visible(line)
        }
    }

    /// The text that is compiled.
    pub fn code(self) -> &'a str {
        match self {
            CodeLine::Visible(code) | CodeLine::Hidden(code) => code,
        }
    }

    /// How many bytes of the Markdown line come before the compiled text.
    pub fn column_offset(self, markdown_line: &str) -> usize {
        markdown_line.len() - self.code().len()
    }
}

/// Parses the words after `rust,symlab`; an unknown word is an error at `line`.
pub fn parse_options(words: &[&str], line: usize) -> Result<BlockOptions, ChapterError> {
    let mut options = BlockOptions::default();
    for word in words {
        match *word {
            "hide" => options.hide = true,
            "no_run" => options.no_run = true,
            "expect_error" => options.expect_error = true,
            "solution" => options.solution = true,
            other => {
                if let Some(value) = other.strip_prefix("timeout=") {
                    let seconds = value.parse::<u64>().ok().filter(|seconds| *seconds > 0);
                    match seconds {
                        Some(seconds) => options.timeout_seconds = Some(seconds),
                        None => {
                            return Err(ChapterError::at(
                                line,
                                format!(
                                    "`{other}`: the time limit must be a whole number of seconds, e.g. `timeout=300`"
                                ),
                            ));
                        }
                    }
                } else {
                    return Err(ChapterError::at(
                        line,
                        format!(
                            "unknown block option `{other}`; the options are `hide`, `no_run`, `expect_error`, `solution` and `timeout=N`"
                        ),
                    ));
                }
            }
        }
    }
    if options.no_run && options.expect_error {
        return Err(ChapterError::at(
            line,
            "a block cannot be both `no_run` and `expect_error`".to_string(),
        ));
    }
    Ok(options)
}

/// Splits an info string such as `rust,symlab,hide timeout=5` into its words.
fn info_words(info: &str) -> Vec<&str> {
    info.split(|character: char| character == ',' || character.is_whitespace())
        .filter(|word| !word.is_empty())
        .collect()
}

/// Finds the symlab blocks, the prose math, the solution sections and the inline values of a
/// chapter.
pub fn scan_chapter(text: &str) -> Result<ChapterScan, ChapterError> {
    let line_starts = line_starts(text);
    let line_of = |offset: usize| line_starts.partition_point(|start| *start <= offset);
    let mut scan = ChapterScan::default();
    let parser =
        Parser::new_ext(text, Options::ENABLE_MATH | Options::ENABLE_TABLES).into_offset_iter();
    let mut current: Option<(Range<usize>, BlockOptions, String)> = None;
    for (event, range) in parser {
        match event {
            Event::Start(Tag::CodeBlock(CodeBlockKind::Fenced(info))) => {
                let words = info_words(&info);
                if words.len() >= 2 && words[0] == "rust" && words[1] == "symlab" {
                    let options = parse_options(&words[2..], line_of(range.start))?;
                    current = Some((range, options, String::new()));
                }
            }
            Event::Text(code) if current.is_some() => {
                if let Some((_, _, body)) = current.as_mut() {
                    body.push_str(&code);
                }
            }
            Event::End(TagEnd::CodeBlock) => {
                if let Some((block_range, options, body)) = current.take() {
                    let fence_line = line_of(block_range.start);
                    check_closed(text, &block_range, fence_line)?;
                    scan.blocks.push(SymlabBlock {
                        index: scan.blocks.len(),
                        range: block_range,
                        fence_line,
                        lines: body.lines().map(str::to_string).collect(),
                        options,
                    });
                }
            }
            Event::InlineMath(latex) | Event::DisplayMath(latex) => {
                let display = text[range.clone()].starts_with("$$");
                scan.math.push(ProseMath {
                    range: range.clone(),
                    latex: latex.to_string(),
                    display,
                    line: line_of(range.start),
                });
            }
            _ => {}
        }
    }
    scan.solutions = find_sections(text)?;
    scan.inline_values = find_inline_values(text, &scan.blocks)?;
    Ok(scan)
}

/// A fenced block that runs to the end of the file was never closed: say so instead of
/// silently swallowing the rest of the chapter.
fn check_closed(text: &str, range: &Range<usize>, fence_line: usize) -> Result<(), ChapterError> {
    let block = text[range.clone()].trim_end();
    let opening = block.lines().next().unwrap_or("").trim_start();
    let fence_character = opening.chars().next().unwrap_or('`');
    let fence_length = opening
        .chars()
        .take_while(|character| *character == fence_character)
        .count();
    let closing = block.lines().skip(1).last().unwrap_or("").trim();
    let closed = closing.len() >= fence_length
        && closing
            .chars()
            .all(|character| character == fence_character);
    if block.lines().count() >= 2 && closed {
        Ok(())
    } else {
        Err(ChapterError::at(
            fence_line,
            format!(
                "this code block is never closed: add a line `{}` after its code",
                fence_character.to_string().repeat(fence_length)
            ),
        ))
    }
}

/// Byte offsets at which each line starts (line 1 starts at 0).
pub fn line_starts(text: &str) -> Vec<usize> {
    std::iter::once(0)
        .chain(text.match_indices('\n').map(|(offset, _)| offset + 1))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    const CHAPTER: &str = "# Title\n\nSome $x^2$ prose.\n\n```rust,symlab,hide timeout=5\nlet a = 1;\n# let hidden = 2;\n```\n\n$$\\frac{1}{2}$$\n\n```rust\nnot ours\n```\n\n```rust,symlab\nshow!(a);\n```\n";

    #[test]
    fn blocks_are_found_in_order_with_their_options_and_lines() {
        let scan = scan_chapter(CHAPTER).unwrap();
        assert_eq!(scan.blocks.len(), 2);
        let first = &scan.blocks[0];
        assert_eq!(first.fence_line, 5);
        assert_eq!(first.lines, vec!["let a = 1;", "# let hidden = 2;"]);
        assert_eq!(
            first.options,
            BlockOptions {
                hide: true,
                timeout_seconds: Some(5),
                ..BlockOptions::default()
            }
        );
        assert!(CHAPTER[first.range.clone()].starts_with("```rust,symlab"));
        assert!(CHAPTER[first.range.clone()].trim_end().ends_with("```"));
        assert_eq!(scan.blocks[1].fence_line, 16);
        assert_eq!(scan.blocks[1].index, 1);
    }

    #[test]
    fn prose_math_is_found_with_its_delimiters() {
        let scan = scan_chapter(CHAPTER).unwrap();
        assert_eq!(scan.math.len(), 2);
        assert_eq!(scan.math[0].latex, "x^2");
        assert!(!scan.math[0].display);
        assert_eq!(&CHAPTER[scan.math[0].range.clone()], "$x^2$");
        assert_eq!(scan.math[1].latex, "\\frac{1}{2}");
        assert!(scan.math[1].display);
        assert_eq!(scan.math[1].line, 10);
    }

    #[test]
    fn marking_a_block_as_solution_leaves_its_cache_key_alone() {
        let plain = scan_chapter("```rust,symlab,hide\nlet a = 1;\n```\n").unwrap();
        let marked = scan_chapter("```rust,symlab,hide,solution\nlet a = 1;\n```\n").unwrap();
        assert!(marked.blocks[0].options.solution);
        assert!(marked.is_solution(&marked.blocks[0]));
        assert!(!plain.is_solution(&plain.blocks[0]));
        assert_eq!(
            serde_json::to_string(&plain.blocks[0].options).unwrap(),
            serde_json::to_string(&marked.blocks[0].options).unwrap()
        );
        let in_section =
            scan_chapter("::: solution\n\n```rust,symlab\nlet a = 1;\n```\n\n:::\n").unwrap();
        assert!(in_section.is_solution(&in_section.blocks[0]));
    }

    #[test]
    fn an_unknown_option_is_an_error_naming_it_and_its_line() {
        let error = scan_chapter("text\n\n```rust,symlab,hidden\nlet a = 1;\n```\n").unwrap_err();
        assert_eq!(error.line, Some(3));
        assert!(
            error.message.contains("unknown block option `hidden`"),
            "{}",
            error.message
        );
    }

    #[test]
    fn an_unclosed_fence_is_an_error_at_the_fence() {
        let error = scan_chapter("text\n\n```rust,symlab\nlet a = 1;\nmore\n").unwrap_err();
        assert_eq!(error.line, Some(3));
        assert!(error.message.contains("never closed"), "{}", error.message);
    }

    #[test]
    fn hidden_lines_follow_rustdoc_rules() {
        assert_eq!(
            CodeLine::classify("# let x = 1;"),
            CodeLine::Hidden("let x = 1;")
        );
        assert_eq!(CodeLine::classify("#"), CodeLine::Hidden(""));
        assert_eq!(
            CodeLine::classify("#[derive(Debug)]"),
            CodeLine::Visible("#[derive(Debug)]")
        );
        assert_eq!(CodeLine::classify("##x"), CodeLine::Visible("#x"));
        assert_eq!(
            CodeLine::classify("    # indented"),
            CodeLine::Hidden("indented")
        );
        assert_eq!(
            CodeLine::classify("# let x = 1;").column_offset("# let x = 1;"),
            2
        );
    }

    #[test]
    fn crlf_line_endings_do_not_leak_into_code() {
        let scan = scan_chapter("text\r\n\r\n```rust,symlab\r\nlet a = 1;\r\n```\r\n").unwrap();
        assert_eq!(scan.blocks[0].lines, vec!["let a = 1;"]);
    }
}
