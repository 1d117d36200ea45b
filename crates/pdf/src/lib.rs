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
//! byte-identical. The output file is replaced only when compilation succeeded (written to a
//! temporary file, then renamed).

mod document;
mod latex;
mod markdown;
mod world;

use std::path::{Path, PathBuf};

use mdbook_renderer::{RenderContext, Renderer};
use serde::Deserialize;

pub use document::{TypstDocument, book_to_typst};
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

/// Makes the PDF of a processed book (nothing is written).
pub fn render_pdf(context: &RenderContext, options: &PdfOptions) -> Result<CompiledPdf, PdfError> {
    let document = book_to_typst(context, options)?;
    document.compile()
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

/// The PDF for `document` at `pdf_path`: [`PdfBuild::Current`] when the file exists and its
/// stamp (written by [`write_pdf_and_stamp`] beside it) records `document`'s
/// [digest](TypstDocument::digest), else the document compiled. Typesetting is most of a
/// warm rebuild, so a book whose text did not change is not typeset again. Nothing is written.
pub fn compile_unless_current(
    document: &TypstDocument,
    pdf_path: &Path,
) -> Result<PdfBuild, PdfError> {
    let digest = document.digest();
    if let Some(stamp) = read_stamp(pdf_path)
        && stamp.digest == digest
        && std::fs::metadata(pdf_path)
            .is_ok_and(|file| file.is_file() && file.len() == stamp.n_bytes)
    {
        return Ok(PdfBuild::Current {
            n_pages: stamp.n_pages,
            warnings: stamp.warnings,
        });
    }
    let pdf = document.compile()?;
    Ok(PdfBuild::Compiled { pdf, digest })
}

/// Writes a compiled PDF to `pdf_path`, replacing the old file only when the new one is
/// complete, then its stamp (the document's `digest`, the PDF's size, pages and warnings). The
/// old stamp is removed before the new PDF takes the old one's place, so a crash or a failed
/// write anywhere in between leaves no stamp that could vouch for the wrong PDF: the next
/// build typesets again.
pub fn write_pdf_and_stamp(
    pdf_path: &Path,
    pdf: &CompiledPdf,
    digest: &str,
) -> Result<(), PdfError> {
    let mut stamp = format!(
        "{STAMP_HEADER}\ndigest {digest}\nbytes {}\npages {}\n",
        pdf.bytes.len(),
        pdf.n_pages
    );
    for warning in &pdf.warnings {
        let escaped = warning.replace('\\', "\\\\").replace('\n', "\\n");
        stamp.push_str(&format!("warning {escaped}\n"));
    }
    let stamp_file = stamp_path(pdf_path);
    let temporary = write_beside(pdf_path, &pdf.bytes)?;
    match std::fs::remove_file(&stamp_file) {
        Err(error) if error.kind() != std::io::ErrorKind::NotFound => {
            return Err(PdfError::Io {
                context: format!("removing {}", stamp_file.display()),
                source: error,
            });
        }
        _ => {}
    }
    rename(&temporary, pdf_path)?;
    let temporary = write_beside(&stamp_file, stamp.as_bytes())?;
    rename(&temporary, &stamp_file)
}

const STAMP_HEADER: &str = "symlab-pdf stamp 2";

/// Where the stamp of the PDF at `pdf_path` lives: `.<file name>.stamp` beside it.
pub fn stamp_path(pdf_path: &Path) -> PathBuf {
    let name = pdf_path
        .file_name()
        .map(|name| name.to_string_lossy().into_owned())
        .unwrap_or_default();
    pdf_path.with_file_name(format!(".{name}.stamp"))
}

/// A stamp's contents.
struct Stamp {
    digest: String,
    n_bytes: u64,
    n_pages: usize,
    warnings: Vec<String>,
}

/// The stamp beside `pdf_path`, or `None` if it is missing or not one this program wrote.
fn read_stamp(pdf_path: &Path) -> Option<Stamp> {
    let text = std::fs::read_to_string(stamp_path(pdf_path)).ok()?;
    let mut lines = text.lines();
    if lines.next()? != STAMP_HEADER {
        return None;
    }
    let digest = lines.next()?.strip_prefix("digest ")?.to_string();
    let n_bytes = lines.next()?.strip_prefix("bytes ")?.parse().ok()?;
    let n_pages = lines.next()?.strip_prefix("pages ")?.parse().ok()?;
    let mut warnings = Vec::new();
    for line in lines {
        let escaped = line.strip_prefix("warning ")?;
        let mut warning = String::with_capacity(escaped.len());
        let mut characters = escaped.chars();
        while let Some(character) = characters.next() {
            if character == '\\' {
                match characters.next()? {
                    'n' => warning.push('\n'),
                    other => warning.push(other),
                }
            } else {
                warning.push(character);
            }
        }
        warnings.push(warning);
    }
    Some(Stamp {
        digest,
        n_bytes,
        n_pages,
        warnings,
    })
}

/// Writes `bytes` to a temporary file beside `path` (made with its directory) and returns it.
fn write_beside(path: &Path, bytes: &[u8]) -> Result<PathBuf, PdfError> {
    let directory = path.parent().unwrap_or(Path::new("."));
    std::fs::create_dir_all(directory).map_err(|source| PdfError::Io {
        context: format!("creating {}", directory.display()),
        source,
    })?;
    let name = path
        .file_name()
        .map(|name| name.to_string_lossy().into_owned())
        .unwrap_or_default();
    let temporary = directory.join(format!(".{name}.partial"));
    std::fs::write(&temporary, bytes).map_err(|source| PdfError::Io {
        context: format!("writing {}", temporary.display()),
        source,
    })?;
    Ok(temporary)
}

/// Renames `from` over `to`.
fn rename(from: &Path, to: &Path) -> Result<(), PdfError> {
    std::fs::rename(from, to).map_err(|source| PdfError::Io {
        context: format!("renaming {} to {}", from.display(), to.display()),
        source,
    })
}

/// Where the book's PDF belongs (`<destination>/<file name>.pdf`) and what
/// [`compile_unless_current`] finds or makes for it; nothing is written, so a caller can
/// decide when to [`write_pdf_and_stamp`] (the CLI does it after swapping in the HTML site).
pub fn prepare_pdf(
    context: &RenderContext,
    destination: &Path,
) -> Result<(PathBuf, PdfBuild), PdfError> {
    let options = PdfOptions::from_config(&context.config)?;
    let document = book_to_typst(context, &options)?;
    let path = destination.join(format!("{}.pdf", options.file_name(&context.config)));
    let build = compile_unless_current(&document, &path)?;
    Ok((path, build))
}

/// Makes the PDF and writes it to `<destination>/<file name>.pdf` (unless the one there is
/// current, see [`compile_unless_current`]), replacing the old file only when the new one is
/// complete. Returns the path and what was done.
pub fn write_pdf(
    context: &RenderContext,
    destination: &Path,
) -> Result<(PathBuf, PdfBuild), PdfError> {
    let (path, build) = prepare_pdf(context, destination)?;
    if let PdfBuild::Compiled { pdf, digest } = &build {
        write_pdf_and_stamp(&path, pdf, digest)?;
    }
    Ok((path, build))
}

/// The mdBook renderer `pdf`.
#[derive(Debug, Default, Clone, Copy)]
pub struct PdfRenderer;

impl PdfRenderer {
    /// The renderer's name, as in `[output.pdf]`.
    pub const NAME: &'static str = "pdf";
}

impl Renderer for PdfRenderer {
    fn name(&self) -> &str {
        Self::NAME
    }

    fn render(&self, context: &RenderContext) -> mdbook_renderer::errors::Result<()> {
        let destination = context.destination.clone();
        let (path, build) = write_pdf(context, &destination)?;
        for warning in build.warnings() {
            eprintln!("warning: {warning}");
        }
        if std::env::var_os("SYMLAB_QUIET").is_none() {
            let done = match build {
                PdfBuild::Current { .. } => "unchanged",
                PdfBuild::Compiled { .. } => "wrote",
            };
            eprintln!("pdf: {done} {} ({} pages)", path.display(), build.n_pages());
        }
        Ok(())
    }
}
