//! The Typst backend that turns a processed mdBook book into one PDF, compiled in-process.
//!
//! [`PdfRenderer`] is an mdBook 0.5 renderer (`[output.pdf]` in `book.toml`; the `symlab` CLI
//! runs it after the HTML site, and the `mdbook-symlab-pdf` binary serves a stock `mdbook
//! build`). It writes every chapter, in the order of `SUMMARY.md`, into one Typst document
//! after a title page and a table of contents (module `document`), compiles it with the `typst`
//! crates against fonts compiled into the binary, and writes
//! `<destination>/<file-name>.pdf`.
//!
//! ```no_run
//! use symlab_pdf::{PdfOptions, render_pdf};
//! # fn example(context: &mdbook_renderer::RenderContext) -> Result<(), symlab_pdf::PdfError> {
//! let options = PdfOptions::from_config(&context.config)?;
//! let pdf = render_pdf(context, &options)?;
//! std::fs::write(format!("{}.pdf", options.file_name(&context.config)), pdf.bytes)?;
//! # Ok(()) }
//! ```
//!
//! **Architecture invariant:** the PDF is a function of the book alone. No network, no system
//! fonts, no external program, and the only clock is the date, which `SYMLAB_PDF_DATE`, the
//! `date` option or `SOURCE_DATE_EPOCH` fix; two builds of the same book with the same date are
//! byte-identical. The core (modules `document`, `markdown`, `latex`, `world`) does no I/O: it
//! turns the book and a [`BuildEnvironment`] into bytes. Reading images and the environment,
//! and writing the PDF (replaced only when compilation succeeded: written to a temporary file,
//! then renamed) happen in the module `disk`, the crate's edge.

mod disk;
mod document;
mod latex;
mod markdown;
mod world;

use serde::Deserialize;

pub use disk::{
    build_environment, compile_unless_current, prepare_pdf, render_pdf, stamp_path, write_pdf,
    write_pdf_and_stamp,
};
pub use document::{BuildEnvironment, TypstDocument, book_to_typst};
pub use latex::{LatexError, latex_to_typst};

/// Everything that can go wrong while making the PDF.
#[derive(Debug, thiserror::Error)]
pub enum PdfError {
    /// `[output.pdf]` has a bad value.
    #[error("[output.pdf] in book.toml: {0}")]
    Config(String),
    /// Chapters that cannot be converted, each problem at `file:line`.
    #[error("the PDF cannot be made from the book:\n{}", .0.join("\n"))]
    Chapters(Vec<String>),
    /// Typst rejected the generated document (mapped back to chapters where possible).
    #[error("Typst could not compile the book:\n{}", .0.join("\n"))]
    Typst(Vec<String>),
    /// An image of the book could not be read, or the PDF not written.
    #[error("{context}: {source}")]
    Io {
        /// What was being done.
        context: String,
        /// Why it failed.
        source: std::io::Error,
    },
}

impl From<std::io::Error> for PdfError {
    fn from(source: std::io::Error) -> PdfError {
        PdfError::Io {
            context: "writing the PDF".to_string(),
            source,
        }
    }
}

/// The options of `[output.pdf]` in `book.toml`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(rename_all = "kebab-case", deny_unknown_fields)]
pub struct PdfOptions {
    /// Typst paper name: `a4` (default), `us-letter`, `a5`, …
    pub paper: String,
    /// Body text size in points (default 11).
    pub font_size: f64,
    /// Whether the code of `rust,symlab` blocks is printed (default true); outputs always are.
    pub include_code: bool,
    /// Title-page title; the book's title by default.
    pub title: Option<String>,
    /// Title-page subtitle.
    pub subtitle: Option<String>,
    /// Title-page subtitle of the students' handout (`symlab build --handout` puts it in place of
    /// `subtitle`); the subtitle by default.
    pub handout_subtitle: Option<String>,
    /// Title-page authors; the book's authors by default.
    pub authors: Option<Vec<String>>,
    /// Title-page line under the authors (course, institution).
    pub affiliation: Option<String>,
    /// Title-page date, printed as written; `SYMLAB_PDF_DATE` overrides it, and without either
    /// it is the day of the build (from `SOURCE_DATE_EPOCH` when that is set).
    pub date: Option<String>,
    /// File name of the PDF without `.pdf`; the book title in lower case with dashes by default.
    pub file_name: Option<String>,
    /// Read by mdBook (the program of a stock `mdbook build`), not by this renderer.
    pub command: Option<String>,
    /// Read by mdBook, not by this renderer.
    pub optional: Option<bool>,
}

impl Default for PdfOptions {
    fn default() -> PdfOptions {
        PdfOptions {
            paper: "a4".to_string(),
            font_size: 11.0,
            include_code: true,
            title: None,
            subtitle: None,
            handout_subtitle: None,
            authors: None,
            affiliation: None,
            date: None,
            file_name: None,
            command: None,
            optional: None,
        }
    }
}

impl PdfOptions {
    /// The options of `[output.pdf]`, or the defaults when the table is absent.
    pub fn from_config(config: &mdbook_renderer::config::Config) -> Result<PdfOptions, PdfError> {
        #[derive(Deserialize)]
        #[serde(rename_all = "kebab-case", deny_unknown_fields)]
        struct Partial {
            paper: Option<String>,
            font_size: Option<f64>,
            include_code: Option<bool>,
            title: Option<String>,
            subtitle: Option<String>,
            handout_subtitle: Option<String>,
            authors: Option<Vec<String>>,
            affiliation: Option<String>,
            date: Option<String>,
            file_name: Option<String>,
            command: Option<String>,
            optional: Option<bool>,
        }
        let partial: Option<Partial> = config
            .get("output.pdf")
            .map_err(|error| PdfError::Config(format!("{error:#}")))?;
        let Some(partial) = partial else {
            return Ok(PdfOptions::default());
        };
        let defaults = PdfOptions::default();
        let options = PdfOptions {
            paper: partial.paper.unwrap_or(defaults.paper),
            font_size: partial.font_size.unwrap_or(defaults.font_size),
            include_code: partial.include_code.unwrap_or(defaults.include_code),
            title: partial.title,
            subtitle: partial.subtitle,
            handout_subtitle: partial.handout_subtitle,
            authors: partial.authors,
            affiliation: partial.affiliation,
            date: partial.date,
            file_name: partial.file_name,
            command: partial.command,
            optional: partial.optional,
        };
        if !(4.0..=30.0).contains(&options.font_size) {
            return Err(PdfError::Config(format!(
                "`font-size = {}`: give the body text size in points, between 4 and 30",
                options.font_size
            )));
        }
        if options.paper.is_empty()
            || !options
                .paper
                .chars()
                .all(|character| character.is_ascii_alphanumeric() || character == '-')
        {
            return Err(PdfError::Config(format!(
                "`paper = {:?}` is not a Typst paper name such as \"a4\" or \"us-letter\"",
                options.paper
            )));
        }
        if let Some(name) = &options.file_name
            && (name.is_empty() || name.contains(['/', '\\']) || name.starts_with('.'))
        {
            return Err(PdfError::Config(format!(
                "`file-name = {name:?}` must be a plain file name"
            )));
        }
        Ok(options)
    }

    /// The PDF's file name without `.pdf`.
    pub fn file_name(&self, config: &mdbook_renderer::config::Config) -> String {
        if let Some(name) = &self.file_name {
            return name.clone();
        }
        let title = self
            .title
            .clone()
            .or_else(|| config.book.title.clone())
            .unwrap_or_default();
        let mut slug = String::new();
        for character in title.chars() {
            if character.is_alphanumeric() {
                slug.extend(character.to_lowercase());
            } else if !slug.ends_with('-') && !slug.is_empty() {
                slug.push('-');
            }
        }
        let slug = slug.trim_end_matches('-').to_string();
        if slug.is_empty() {
            "book".to_string()
        } else {
            slug
        }
    }
}

/// A compiled PDF.
#[derive(Debug, Clone)]
pub struct CompiledPdf {
    /// The PDF file's bytes.
    pub bytes: Vec<u8>,
    /// Number of pages.
    pub n_pages: usize,
    /// Typst's warnings, mapped to chapters like errors.
    pub warnings: Vec<String>,
}

/// What [`compile_unless_current`] found or made.
#[derive(Debug, Clone)]
pub enum PdfBuild {
    /// The PDF at the path was made from the same document by the same program (its stamp
    /// says so), so it is what compiling would give again: nothing to do.
    Current {
        /// Its number of pages.
        n_pages: usize,
        /// The warnings of the compilation that made it.
        warnings: Vec<String>,
    },
    /// Compiled anew: write it with [`write_pdf_and_stamp`].
    Compiled {
        /// The PDF.
        pdf: CompiledPdf,
        /// The digest of the document it was compiled from, for its stamp.
        digest: String,
    },
}

impl PdfBuild {
    /// The warnings of the compilation, new or recorded.
    pub fn warnings(&self) -> &[String] {
        match self {
            PdfBuild::Current { warnings, .. } => warnings,
            PdfBuild::Compiled { pdf, .. } => &pdf.warnings,
        }
    }

    /// The number of pages.
    pub fn n_pages(&self) -> usize {
        match self {
            PdfBuild::Current { n_pages, .. } => *n_pages,
            PdfBuild::Compiled { pdf, .. } => pdf.n_pages,
        }
    }
}

/// The mdBook renderer `pdf`.
#[derive(Debug, Default, Clone, Copy)]
pub struct PdfRenderer;

impl PdfRenderer {
    /// The renderer's name, as in `[output.pdf]`.
    pub const NAME: &'static str = "pdf";
}
