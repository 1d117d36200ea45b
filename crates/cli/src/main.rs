//! The symlab command: builds, serves, tests and cleans a book, with mdBook embedded.
//!
//! `symlab` (or `cargo run --release` in the repository) builds the book found in the current
//! directory or above it: every chapter's `rust,symlab` blocks are compiled and run by the
//! preprocessor (`mdbook-symlab`, linked in), and the HTML site lands in
//! `target/book/html/`; when `book.toml` has `[output.pdf]`, the whole book is also typeset by
//! `symlab-pdf` into `target/book/pdf/<file-name>.pdf`.
//!
//! **Architecture invariant:** output directories are replaced only by a complete build: the
//! site is rendered into a staging directory next to the old one and swapped in by renames,
//! and a build killed between those renames is repaired by the next one (see
//! [`recover_interrupted_swap`]). One build of a book runs at a time: `build`, `test` and
//! `clean` hold the book lock (`mdbook_symlab::lock`) from loading the book to their last
//! rename.

mod serve;

use std::io::IsTerminal;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use mdbook_driver::MDBook;
use mdbook_html::HtmlHandlebars;
use mdbook_renderer::{RenderContext, Renderer};
use mdbook_symlab::lock::BookLock;
use mdbook_symlab::{BuildReport, ChapterStatus, SymlabPreprocessor};

const USAGE: &str = "\
symlab — builds a book whose chapters compute their own results

usage: symlab [COMMAND] [--book DIR]

commands:
  build         compile and run every block, render the HTML site and, with
                [output.pdf] in book.toml, the PDF (the default)
  serve         build, serve on http://127.0.0.1:3000 and rebuild on every change
                (--port N to choose the port)
  test          run every block and self-check, render nothing
  clean         remove the built site and the block cache

The book is the nearest directory with a book.toml, from the current directory upwards,
or DIR. The site lands in target/book/html/ below the book, the PDF in target/book/pdf/.";

fn main() {
    if let Err(error) = run() {
        eprintln!("error: {error}");
        for cause in error.chain().skip(1) {
            eprintln!("  caused by: {cause}");
        }
        std::process::exit(1);
    }
}

/// Parsed command line.
struct Invocation {
    command: String,
    book: Option<PathBuf>,
    port: u16,
}

fn parse_arguments(arguments: &[String]) -> Result<Invocation> {
    let mut invocation = Invocation {
        command: "build".to_string(),
        book: None,
        port: 3000,
    };
    let mut index = 0;
    let mut command_seen = false;
    while index < arguments.len() {
        let argument = arguments[index].as_str();
        match argument {
            "--book" => {
                index += 1;
                let value = arguments.get(index).context("`--book` needs a directory")?;
                invocation.book = Some(PathBuf::from(value));
            }
            "--port" => {
                index += 1;
                let value = arguments.get(index).context("`--port` needs a number")?;
                invocation.port = value
                    .parse()
                    .with_context(|| format!("`--port {value}`: not a port number"))?;
            }
            "-h" | "--help" | "help" => {
                println!("{USAGE}");
                std::process::exit(0);
            }
            "build" | "serve" | "test" | "clean" if !command_seen => {
                invocation.command = argument.to_string();
                command_seen = true;
            }
            other => bail!("unknown argument `{other}`\n\n{USAGE}"),
        }
        index += 1;
    }
    Ok(invocation)
}

fn run() -> Result<()> {
    let arguments: Vec<String> = std::env::args().skip(1).collect();
    let invocation = parse_arguments(&arguments)?;
    let root = find_book_root(invocation.book.as_deref())?;
    match invocation.command.as_str() {
        "build" => {
            let report = build(&root)?;
            print_summary(&report);
            Ok(())
        }
        "serve" => serve::serve(&root, invocation.port),
        "test" => {
            let report = test(&root)?;
            print_summary(&report);
            let n_blocks: usize = report.chapters.iter().map(|chapter| chapter.n_blocks).sum();
            println!(
                "symlab test: {n_blocks} blocks in {} chapters ran and passed their self-checks",
                report.chapters.len()
            );
            Ok(())
        }
        "clean" => clean(&root),
        _ => unreachable!("parse_arguments accepts only known commands"),
    }
}

/// The nearest directory with a `book.toml`, starting at `start` or the current directory.
fn find_book_root(start: Option<&Path>) -> Result<PathBuf> {
    let start = match start {
        Some(directory) => directory.to_path_buf(),
        None => std::env::current_dir().context("reading the current directory")?,
    };
    let start = start
        .canonicalize()
        .with_context(|| format!("the book directory {} does not exist", start.display()))?;
    let mut directory = Some(start.as_path());
    while let Some(candidate) = directory {
        if candidate.join("book.toml").is_file() {
            return Ok(candidate.to_path_buf());
        }
        directory = candidate.parent();
    }
    bail!(
        "no book.toml in {} or any directory above it",
        start.display()
    )
}

/// The book with the symlab preprocessor linked in (it replaces the `command` of
/// `[preprocessor.symlab]`, which is there for stock `mdbook build`). The caller holds the
/// book lock.
///
/// Unlike stock mdBook, a chapter listed in `SUMMARY.md` whose file is missing is an error,
/// not a new empty file: a typo in a link would otherwise publish an empty chapter. And the
/// site loads nothing from the network, so mdBook's MathJax (from a CDN) is refused.
fn load_book(root: &Path) -> Result<(MDBook, std::sync::Arc<SymlabPreprocessor>)> {
    let manifest = root.join("book.toml");
    let mut config = mdbook_driver::config::Config::from_disk(&manifest)
        .with_context(|| format!("reading {}", manifest.display()))?;
    config.build.create_missing = false;
    if config
        .html_config()
        .is_some_and(|html| html.mathjax_support)
    {
        bail!(
            "{}: `mathjax-support = true` in [output.html] would load MathJax from a CDN; symlab \
             typesets math as MathML, which needs no script: remove the setting",
            manifest.display()
        );
    }
    let mut book = MDBook::load_with_config(root, config).with_context(|| {
        format!(
            "loading the book at {} (every chapter listed in SUMMARY.md must exist)",
            root.display()
        )
    })?;
    let preprocessor = std::sync::Arc::new(SymlabPreprocessor::for_caller_holding_lock());
    book.with_preprocessor(SharedPreprocessor(preprocessor.clone()));
    Ok((book, preprocessor))
}

/// Lets the CLI keep a handle on the preprocessor that mdBook owns, to read its reports.
struct SharedPreprocessor(std::sync::Arc<SymlabPreprocessor>);

impl mdbook_preprocessor::Preprocessor for SharedPreprocessor {
    fn name(&self) -> &str {
        SymlabPreprocessor::NAME
    }
    fn run(
        &self,
        context: &mdbook_preprocessor::PreprocessorContext,
        book: mdbook_preprocessor::book::Book,
    ) -> mdbook_preprocessor::errors::Result<mdbook_preprocessor::book::Book> {
        self.0.run(context, book)
    }
    fn supports_renderer(&self, renderer: &str) -> mdbook_preprocessor::errors::Result<bool> {
        self.0.supports_renderer(renderer)
    }
}

/// The directory the site lands in.
fn html_directory(book: &MDBook) -> PathBuf {
    book.root.join(&book.config.build.build_dir).join("html")
}

/// Takes the book lock, saying so if another build holds it.
fn lock_book(root: &Path) -> Result<BookLock> {
    BookLock::acquire_with_notice(root).context("locking the book")
}

/// Repairs the one state a killed build can leave that is not a complete site: the old site
/// moved aside to `previous` and the new one not yet renamed into `destination`. The old site
/// goes back; every other leftover (a partial staging directory, a `previous` next to a
/// complete new site) is removed by the build that follows.
fn recover_interrupted_swap(destination: &Path, previous: &Path) -> Result<()> {
    if !destination.exists() && previous.exists() {
        std::fs::rename(previous, destination).with_context(|| {
            format!(
                "restoring the site {} from an interrupted build",
                destination.display()
            )
        })?;
    }
    Ok(())
}

/// Builds the HTML site; the previous site stays in place unless this build completes.
pub fn build(root: &Path) -> Result<BuildReport> {
    let _lock = lock_book(root)?;
    let (book, preprocessor) = load_book(root)?;
    let renderer = HtmlHandlebars::new();
    let destination = html_directory(&book);
    let parent = destination
        .parent()
        .context("the output directory has no parent")?
        .to_path_buf();
    let staging = parent.join(".html-staging");
    let previous = parent.join(".html-previous");
    // First, so that the old site is back in place even if this build fails.
    recover_interrupted_swap(&destination, &previous)?;
    let (processed, context) = book
        .preprocess_book(&renderer)
        .context("preparing the chapters")?;
    std::fs::create_dir_all(&parent).with_context(|| format!("creating {}", parent.display()))?;
    for leftover in [&staging, &previous] {
        if leftover.exists() {
            std::fs::remove_dir_all(leftover)
                .with_context(|| format!("removing {}", leftover.display()))?;
        }
    }
    let mut render_context = RenderContext::new(
        book.root.clone(),
        processed,
        book.config.clone(),
        staging.clone(),
    );
    render_context
        .chapter_titles
        .extend(context.chapter_titles.borrow_mut().drain());
    renderer
        .render(&render_context)
        .context("rendering the HTML site")?;
    // The PDF is made before anything is swapped in, so a book that fails to typeset leaves
    // both the old site and the old PDF in place.
    let pdf = if book.config.contains_key("output.pdf") {
        Some(render_pdf(&book, &parent).context("making the PDF")?)
    } else {
        None
    };
    if destination.exists() {
        std::fs::rename(&destination, &previous)
            .with_context(|| format!("moving the old site {} aside", destination.display()))?;
    }
    std::fs::rename(&staging, &destination)
        .with_context(|| format!("putting the new site in {}", destination.display()))?;
    if previous.exists() {
        std::fs::remove_dir_all(&previous)
            .with_context(|| format!("removing {}", previous.display()))?;
    }
    if let Some((pdf_path, build)) = pdf {
        if let symlab_pdf::PdfBuild::Compiled { pdf, digest } = &build {
            symlab_pdf::write_pdf_and_stamp(&pdf_path, pdf, digest)
                .with_context(|| format!("putting the new PDF in {}", pdf_path.display()))?;
        }
        for warning in build.warnings() {
            eprintln!("warning: {warning}");
        }
    }
    // The first report is the HTML run's: it compiled and ran what changed, and the PDF run
    // after it found every chapter in the cache.
    let report =
        preprocessor.reports().into_iter().next().context(
            "the symlab preprocessor did not run: is [preprocessor.symlab] in book.toml?",
        )?;
    Ok(report)
}

/// Prepares the book for the `pdf` renderer and typesets it unless the PDF there is current;
/// returns where the PDF belongs (`<build-dir>/pdf/<file-name>.pdf`) and what was found or
/// compiled. Nothing is written.
fn render_pdf(book: &MDBook, build_directory: &Path) -> Result<(PathBuf, symlab_pdf::PdfBuild)> {
    let renderer = symlab_pdf::PdfRenderer;
    let (processed, context) = book
        .preprocess_book(&renderer)
        .context("preparing the chapters for the PDF")?;
    let destination = build_directory.join("pdf");
    let mut render_context = RenderContext::new(
        book.root.clone(),
        processed,
        book.config.clone(),
        &destination,
    );
    render_context
        .chapter_titles
        .extend(context.chapter_titles.borrow_mut().drain());
    Ok(symlab_pdf::prepare_pdf(&render_context, &destination)?)
}

/// Runs every block and self-check without rendering.
fn test(root: &Path) -> Result<BuildReport> {
    let _lock = lock_book(root)?;
    let (book, preprocessor) = load_book(root)?;
    struct TestRenderer;
    impl Renderer for TestRenderer {
        fn name(&self) -> &str {
            "test"
        }
        fn render(&self, _: &RenderContext) -> mdbook_renderer::errors::Result<()> {
            Ok(())
        }
    }
    book.preprocess_book(&TestRenderer)
        .context("running the chapters")?;
    preprocessor
        .reports()
        .pop()
        .context("the symlab preprocessor did not run: is [preprocessor.symlab] in book.toml?")
}

fn clean(root: &Path) -> Result<()> {
    let _lock = lock_book(root)?;
    let (book, _) = load_book(root)?;
    for directory in [
        book.root.join(&book.config.build.build_dir),
        book.root.join("target").join("symlab"),
    ] {
        if directory.exists() {
            std::fs::remove_dir_all(&directory)
                .with_context(|| format!("removing {}", directory.display()))?;
            eprintln!("removed {}", directory.display());
        }
    }
    Ok(())
}

/// Prints per-chapter times and what was cached, when standard error is a terminal.
fn print_summary(report: &BuildReport) {
    if !std::io::stderr().is_terminal() {
        return;
    }
    eprintln!();
    for chapter in &report.chapters {
        let status = match chapter.status {
            ChapterStatus::Cached => "cached".to_string(),
            ChapterStatus::Ran => format!("ran in {:.2} s", chapter.run_seconds),
            ChapterStatus::Failed => "failed".to_string(),
            ChapterStatus::NoBlocks => "no blocks".to_string(),
        };
        eprintln!(
            "  {:<40} {:>3} blocks  {status}",
            chapter.chapter, chapter.n_blocks
        );
    }
    eprintln!(
        "symlab: done in {:.2} s (compiling {:.2} s)",
        report.total_seconds, report.compile_seconds
    );
}
