//! The crate's edge: everything that touches the file system, the environment or the clock.
//! The rest of the crate is a pure function from a processed book and a [`BuildEnvironment`] to
//! PDF bytes; this module makes the real environment, reads the book's images, decides from the
//! stamp beside a PDF on disk whether it is current, and writes the PDF and its stamp.
//!
//! **Invariant:** a PDF on disk is replaced only by a complete new one (written beside it, then
//! renamed), and a stamp vouches only for the PDF it was written with: the old stamp is removed
//! before the new PDF takes the old one's place.

use std::path::{Path, PathBuf};

use mdbook_renderer::{RenderContext, Renderer};

use crate::document::{BuildEnvironment, DATE_ENV, TypstDocument, book_to_typst};
use crate::{CompiledPdf, PdfBuild, PdfError, PdfOptions, PdfRenderer};

/// The environment of a build on this machine: `SYMLAB_PDF_DATE`, the day of
/// `SOURCE_DATE_EPOCH` (else of the system clock), this program's size and modification time
/// (so that any rebuild of it counts as a change), and files read from disk.
pub fn build_environment() -> Result<BuildEnvironment, PdfError> {
    let build_seconds = match std::env::var("SOURCE_DATE_EPOCH") {
        Ok(epoch) => epoch.trim().parse::<i64>().map_err(|_| {
            PdfError::Config(format!(
                "SOURCE_DATE_EPOCH={epoch:?} is not a number of seconds"
            ))
        })?,
        Err(_) => std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |duration| duration.as_secs() as i64),
    };
    let program_identity = match std::env::current_exe()
        .and_then(std::fs::metadata)
        .map(|metadata| (metadata.len(), metadata.modified().ok()))
    {
        Ok(identity) => format!("{identity:?}"),
        // Without a program identity a stored PDF can never be trusted as current.
        Err(_) => format!("unknown program at {:?}", std::time::SystemTime::now()),
    };
    Ok(BuildEnvironment {
        fixed_date: std::env::var(DATE_ENV).ok(),
        build_seconds,
        program_identity,
        read_file: |path| std::fs::read(path),
    })
}

/// Makes the PDF of a processed book (nothing is written).
pub fn render_pdf(context: &RenderContext, options: &PdfOptions) -> Result<CompiledPdf, PdfError> {
    let document = book_to_typst(context, options, &build_environment()?)?;
    document.compile()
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
    let document = book_to_typst(context, &options, &build_environment()?)?;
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
