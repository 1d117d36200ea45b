//! The errors a book author sees, each naming the chapter file and, where known, the line.
//!
//! **Invariant:** every message is complete on its own: it names the Markdown file (relative to
//! the book root), the block and line where that is known, and what to do about it; no message
//! mentions a path inside a generated crate.

use std::fmt;
use std::path::PathBuf;

/// A problem in one chapter, before its location in the book is attached.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ChapterError {
    /// 1-based line in the chapter file, if known.
    pub line: Option<usize>,
    /// What is wrong.
    pub message: String,
}

impl ChapterError {
    /// A problem at a known line.
    pub fn at(line: usize, message: String) -> ChapterError {
        ChapterError {
            line: Some(line),
            message,
        }
    }
}

/// A failed chapter: where and what.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ChapterFailure {
    /// The chapter file relative to the book root, e.g. `book/intro.md`.
    pub chapter: PathBuf,
    /// The message; compile errors are already rendered rustc-style with locations.
    pub message: String,
    /// 1-based line, for messages that do not carry their own location.
    pub line: Option<usize>,
}

impl fmt::Display for ChapterFailure {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.line {
            Some(line) => write!(
                formatter,
                "{}:{line}: {}",
                self.chapter.display(),
                self.message
            ),
            None => write!(formatter, "{}: {}", self.chapter.display(), self.message),
        }
    }
}

/// A problem at a line and column of a chapter file: a label or a reference the book cannot
/// resolve (see [`crate::cross_references`]).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LocatedProblem {
    /// The chapter file relative to the book root, e.g. `book/intro.md`.
    pub file: PathBuf,
    /// 1-based line.
    pub line: usize,
    /// 1-based column, in characters.
    pub column: usize,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for LocatedProblem {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            formatter,
            "{}:{}:{}: {}",
            self.file.display(),
            self.line,
            self.column,
            self.message
        )
    }
}

/// Why the preprocessor could not produce the book.
#[derive(Debug, thiserror::Error)]
pub enum PreprocessError {
    /// One or more chapters failed; each failure is listed.
    #[error("{} chapter(s) failed:\n\n{}", .0.len(), join_failures(.0))]
    Chapters(Vec<ChapterFailure>),
    /// Labels or references of the book cannot be resolved; each problem is listed at its
    /// place.
    #[error("{} problem(s) with labels and references:\n\n{}", .0.len(), join_problems(.0))]
    References(Vec<LocatedProblem>),
    /// The book's `[preprocessor.symlab]` table is malformed.
    #[error("book.toml, [preprocessor.symlab]: {0}")]
    Config(String),
    /// Something outside the book went wrong (cargo missing, a file not writable, ...).
    #[error("{context}: {source}")]
    Io {
        /// What was being done.
        context: String,
        /// The underlying error.
        source: std::io::Error,
    },
}

fn join_failures(failures: &[ChapterFailure]) -> String {
    failures
        .iter()
        .map(ToString::to_string)
        .collect::<Vec<_>>()
        .join("\n\n")
}

fn join_problems(problems: &[LocatedProblem]) -> String {
    problems
        .iter()
        .map(ToString::to_string)
        .collect::<Vec<_>>()
        .join("\n")
}

/// Attaches what was being done to an I/O error.
pub fn io_context(context: impl Into<String>) -> impl FnOnce(std::io::Error) -> PreprocessError {
    let context = context.into();
    move |source| PreprocessError::Io { context, source }
}
