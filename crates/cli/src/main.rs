//! The symlab command: builds, serves, tests and cleans a book, with mdBook embedded.
//!
//! `symlab` (or `cargo run --release` in the repository) builds the book found in the current
//! directory or above it: every chapter's `rust,symlab` blocks are compiled and run by the
//! preprocessor (`mdbook-symlab`, linked in), and the HTML site lands in
//! `target/book/html/`; when `book.toml` has `[output.pdf]`, the whole book is also typeset by
//! `symlab-pdf` into `target/book/pdf/<file-name>.pdf`. `symlab build --handout` makes the
//! students' handout of the same book in `target/book/handout/` (`html/`, `pdf/`), without its
//! solution parts (`mdbook_symlab::solutions`). `symlab new DIR` starts a report of one's own
//! ([`new_report`]).
//!
//! **Architecture invariant:** output directories are replaced only by a complete build: the
//! site is rendered into a staging directory next to the old one and swapped in by renames,
//! and a build killed between those renames is repaired by the next one (see
//! [`recover_interrupted_swap`]). One build of a book runs at a time: `build`, `test` and
//! `clean` hold the book lock (`mdbook_symlab::lock`) from loading the book to their last
//! rename.
//!
//! Exit codes: 0 success, 1 a failed command (a chapter that fails, a book that cannot be
//! read), 2 a usage error (clap's).

mod console;
mod new_report;
mod serve;

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::{Args, Parser, Subcommand};
use mdbook_driver::MDBook;
use mdbook_html::HtmlHandlebars;
use mdbook_renderer::{RenderContext, Renderer};
use mdbook_symlab::lock::BookLock;
use mdbook_symlab::solutions::Edition;
use mdbook_symlab::{BuildReport, ChapterStatus, SymlabPreprocessor};

use crate::console::{Console, Verbosity, count};

/// Builds a book whose chapters compute their own results.
#[derive(Debug, Parser)]
#[command(
    name = "symlab",
    version,
    about = "Builds a book whose chapters compute their own results",
    long_about = "Builds a book whose chapters compute their own results: every rust,symlab \
                  block is compiled and run, and what it shows appears below it, in the HTML \
                  site and in the PDF.",
    after_help = "Without a command, `symlab` builds. The book is DIR, or else the current \
                  directory or the nearest one above it with a book.toml. The site lands in \
                  target/book/html/ below the book, the PDF in target/book/pdf/; with \
                  --handout, the students' handout lands in target/book/handout/.",
    args_conflicts_with_subcommands = true
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,

    /// The book to build when no command is given.
    #[arg(long = "book", visible_alias = "dir", value_name = "DIR")]
    book: Option<PathBuf>,

    #[command(flatten)]
    edition: EditionFlag,

    #[command(flatten)]
    verbosity: VerbosityFlags,
}

#[derive(Debug, Args)]
struct VerbosityFlags {
    /// Print nothing but errors and warnings.
    #[arg(short, long, global = true, conflicts_with = "verbose")]
    quiet: bool,

    /// Print every phase, even when not on a terminal, and every chapter's status.
    #[arg(short, long, global = true)]
    verbose: bool,
}

impl VerbosityFlags {
    fn verbosity(&self) -> Verbosity {
        match (self.quiet, self.verbose) {
            (true, _) => Verbosity::Quiet,
            (false, true) => Verbosity::Verbose,
            (false, false) => Verbosity::Normal,
        }
    }
}

/// The book a command works on.
#[derive(Debug, Args)]
struct BookLocation {
    /// The book's directory, the one with book.toml [default: the current directory or the
    /// nearest one above it with a book.toml]
    #[arg(value_name = "DIR")]
    directory: Option<PathBuf>,

    /// The book's directory, as an option.
    #[arg(
        long = "book",
        visible_alias = "dir",
        value_name = "DIR",
        conflicts_with = "directory"
    )]
    book: Option<PathBuf>,
}

impl BookLocation {
    fn given(&self) -> Option<&Path> {
        self.directory.as_deref().or(self.book.as_deref())
    }
}

/// Which edition of the book a command makes.
#[derive(Debug, Args)]
struct EditionFlag {
    /// Make the students' handout in target/book/handout/ (html/ and pdf/ below it): blocks
    /// marked `solution`, their outputs and `::: solution` sections are left out; the chapter
    /// programs and their cache are the full book's.
    #[arg(long)]
    handout: bool,
}

impl EditionFlag {
    fn edition(&self) -> Edition {
        if self.handout {
            Edition::Handout
        } else {
            Edition::Full
        }
    }
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Compile and run every block, render the HTML site and, with [output.pdf] in book.toml,
    /// the PDF (the default command).
    Build {
        #[command(flatten)]
        location: BookLocation,

        #[command(flatten)]
        edition: EditionFlag,
    },
    /// Build, serve the site on http://127.0.0.1:PORT and rebuild on every change.
    Serve {
        #[command(flatten)]
        location: BookLocation,

        /// The port to listen on.
        #[arg(long, short, default_value_t = 3000)]
        port: u16,

        #[command(flatten)]
        edition: EditionFlag,
    },
    /// Run every block and self-check; render nothing.
    Test {
        #[command(flatten)]
        location: BookLocation,
    },
    /// Remove the built site, the PDF and the block cache.
    Clean {
        #[command(flatten)]
        location: BookLocation,
    },
    /// Start a report of one's own in a new directory, ready for `symlab build` there.
    New(new_report::NewArguments),
}

fn main() {
    let cli = Cli::parse();
    let console = Console::new(cli.verbosity.verbosity());
    if let Err(error) = run(cli, console) {
        console.error(&error.to_string());
        for cause in error.chain().skip(1) {
            console.cause(&cause.to_string());
        }
        std::process::exit(1);
    }
}

fn run(cli: Cli, console: Console) -> Result<()> {
    let command = cli.command.unwrap_or(Command::Build {
        location: BookLocation {
            directory: None,
            book: cli.book,
        },
        edition: cli.edition,
    });
    match command {
        Command::Build { location, edition } => {
            let root = find_book_root(location.given())?;
            let started = Instant::now();
            let built = build(&root, edition.edition(), console)?;
            print_summary(&built.report, console);
            console.finished(&built.closing_line(started.elapsed().as_secs_f64()));
            Ok(())
        }
        Command::Serve {
            location,
            port,
            edition,
        } => {
            let root = find_book_root(location.given())?;
            serve::serve(&root, port, edition.edition(), console)
        }
        Command::Test { location } => {
            let root = find_book_root(location.given())?;
            let report = test(&root, console)?;
            print_summary(&report, console);
            let n_blocks: usize = report.chapters.iter().map(|chapter| chapter.n_blocks).sum();
            if console.verbosity != Verbosity::Quiet {
                println!(
                    "symlab test: {n_blocks} blocks in {} chapters ran and passed their self-checks",
                    report.chapters.len()
                );
            }
            Ok(())
        }
        Command::Clean { location } => {
            let root = find_book_root(location.given())?;
            clean(&root, console)
        }
        Command::New(arguments) => {
            let created = new_report::create(&arguments)?;
            console.finished(&format!(
                "created the report {}; build it with `symlab build {}`",
                created.display(),
                shown(&created).display()
            ));
            Ok(())
        }
    }
}

/// The book's root: `given`, which must hold a `book.toml`, or else the nearest directory
/// with one from the current directory upwards.
fn find_book_root(given: Option<&Path>) -> Result<PathBuf> {
    if let Some(directory) = given {
        let canonical = directory.canonicalize().with_context(|| {
            format!("the book directory {} does not exist", directory.display())
        })?;
        if !canonical.join("book.toml").is_file() {
            bail!(
                "{} is not a book: it has no book.toml (`symlab new DIR` starts one)",
                directory.display()
            );
        }
        return Ok(canonical);
    }
    let start = std::env::current_dir()
        .context("reading the current directory")?
        .canonicalize()
        .context("reading the current directory")?;
    let mut directory = Some(start.as_path());
    while let Some(candidate) = directory {
        if candidate.join("book.toml").is_file() {
            return Ok(candidate.to_path_buf());
        }
        directory = candidate.parent();
    }
    bail!(
        "{} is not in a book: no book.toml there or in any directory above it (give the book's \
         directory, or start one with `symlab new DIR`)",
        start.display()
    )
}

/// `path` relative to the current directory when it lies below it, else as it is.
fn shown(path: &Path) -> PathBuf {
    std::env::current_dir()
        .ok()
        .and_then(|current| path.strip_prefix(current).ok().map(Path::to_path_buf))
        .filter(|relative| !relative.as_os_str().is_empty())
        .unwrap_or_else(|| path.to_path_buf())
}

/// The book with the symlab preprocessor linked in (it replaces the `command` of
/// `[preprocessor.symlab]`, which is there for stock `mdbook build`). The caller holds the
/// book lock.
///
/// Unlike stock mdBook, a chapter listed in `SUMMARY.md` whose file is missing is an error,
/// not a new empty file: a typo in a link would otherwise publish an empty chapter. And the
/// site loads nothing from the network, so mdBook's MathJax (from a CDN) is refused.
///
/// As with stock mdBook, `MDBOOK_*` environment variables override `book.toml` (e.g.
/// `MDBOOK_OUTPUT__HTML__SITE_URL`). The handout is the same book with `handout = true` in
/// `[preprocessor.symlab]`, `handout/` below the build directory and the PDF's
/// `handout-subtitle` (when given) as its subtitle.
fn load_book(
    root: &Path,
    edition: Edition,
    console: Console,
) -> Result<(MDBook, std::sync::Arc<SymlabPreprocessor>)> {
    let manifest = root.join("book.toml");
    let mut config = mdbook_driver::config::Config::from_disk(&manifest)
        .with_context(|| format!("reading {}", manifest.display()))?;
    config
        .update_from_env()
        .context("reading the MDBOOK_* environment variables")?;
    config.build.create_missing = false;
    if edition == Edition::Handout {
        config
            .set("preprocessor.symlab.handout", true)
            .context("setting `handout` in [preprocessor.symlab]")?;
        config.build.build_dir = config.build.build_dir.join("handout");
        let handout_subtitle: Option<String> = config
            .get("output.pdf.handout-subtitle")
            .context("reading `handout-subtitle` in [output.pdf]")?;
        if let Some(subtitle) = handout_subtitle {
            config
                .set("output.pdf.subtitle", subtitle)
                .context("setting the handout's subtitle in [output.pdf]")?;
        }
    }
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
    let preprocessor = std::sync::Arc::new(
        SymlabPreprocessor::for_caller_holding_lock().with_progress(console.progress_listener()),
    );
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

/// What a build made.
pub struct Built {
    /// The preprocessor's report of the run that compiled and ran what changed.
    pub report: BuildReport,
    /// The site's directory.
    pub site: PathBuf,
    /// The PDF, when the book has `[output.pdf]`: where it is, and whether it was typeset
    /// again (false when the one there was current).
    pub pdf: Option<(PathBuf, bool)>,
}

impl Built {
    /// The one line that says where the outputs went.
    fn closing_line(&self, seconds: f64) -> String {
        let site = shown(&self.site.join("index.html"));
        match &self.pdf {
            Some((pdf, typeset)) => format!(
                "built in {seconds:.1} s: the site is {}, the PDF {}{}",
                site.display(),
                shown(pdf).display(),
                if *typeset { "" } else { " (unchanged)" }
            ),
            None => format!("built in {seconds:.1} s: the site is {}", site.display()),
        }
    }
}

/// Builds the HTML site and the PDF of `edition` (the handout's below `handout/` of the build
/// directory); the previous ones stay in place unless this build completes.
pub fn build(root: &Path, edition: Edition, console: Console) -> Result<Built> {
    let _lock = lock_book(root)?;
    let (book, preprocessor) = load_book(root, edition, console)?;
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
        console.progress("typesetting the PDF");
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
    let mut written_pdf = None;
    if let Some((pdf_path, build)) = pdf {
        let typeset = matches!(build, symlab_pdf::PdfBuild::Compiled { .. });
        if let symlab_pdf::PdfBuild::Compiled { pdf, digest } = &build {
            symlab_pdf::write_pdf_and_stamp(&pdf_path, pdf, digest)
                .with_context(|| format!("putting the new PDF in {}", pdf_path.display()))?;
        }
        for warning in build.warnings() {
            console.warning(warning);
        }
        written_pdf = Some((pdf_path, typeset));
    }
    // The first report is the HTML run's: it compiled and ran what changed, and the PDF run
    // after it found every chapter in the cache.
    let report =
        preprocessor.reports().into_iter().next().context(
            "the symlab preprocessor did not run: is [preprocessor.symlab] in book.toml?",
        )?;
    Ok(Built {
        report,
        site: destination,
        pdf: written_pdf,
    })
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
fn test(root: &Path, console: Console) -> Result<BuildReport> {
    let _lock = lock_book(root)?;
    let (book, preprocessor) = load_book(root, Edition::Full, console)?;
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

fn clean(root: &Path, console: Console) -> Result<()> {
    let _lock = lock_book(root)?;
    let (book, _) = load_book(root, Edition::Full, console)?;
    for directory in [
        book.root.join(&book.config.build.build_dir),
        book.root.join("target").join("symlab"),
    ] {
        if directory.exists() {
            std::fs::remove_dir_all(&directory)
                .with_context(|| format!("removing {}", directory.display()))?;
            console.finished(&format!("removed {}", directory.display()));
        }
    }
    Ok(())
}

/// With `-v`: per-chapter times and what was cached.
fn print_summary(report: &BuildReport, console: Console) {
    if console.verbosity != Verbosity::Verbose {
        return;
    }
    for chapter in &report.chapters {
        let status = match chapter.status {
            ChapterStatus::Cached => "cached".to_string(),
            ChapterStatus::Ran => format!("ran in {:.2} s", chapter.run_seconds),
            ChapterStatus::Failed => "failed".to_string(),
            ChapterStatus::NoBlocks => "no blocks".to_string(),
        };
        console.detail(&format!(
            "  {:<40} {:>11}  {status}",
            chapter.chapter,
            count(chapter.n_blocks, "block")
        ));
    }
    console.detail(&format!(
        "  preprocessing took {:.2} s (compiling {:.2} s)",
        report.total_seconds, report.compile_seconds
    ));
}
