//! The mdBook preprocessor that compiles and runs a chapter's rust,symlab blocks and puts their results below them.
//!
//! For each chapter the preprocessor collects the ```` ```rust,symlab ```` blocks in order
//! ([`blocks`]), generates one program in which they run in order and share their variables
//! ([`generate`]), compiles all changed chapters with one cargo build ([`compile`]), runs
//! them under a time limit ([`run`]), keeps their outputs in a cache under `target/`
//! ([`cache`]) and replaces each block by its visible code and its outputs ([`render`]), and
//! each inline value `{{ expr }}` of the prose by what it evaluated to ([`inline_values`]).
//! [`pipeline`] runs these stages in order, one function each.
//!
//! It runs inside the `symlab` CLI and, as the `mdbook-symlab` binary, under a stock
//! `mdbook build`. It knows the record format of `symlab-outputs`, never the engine.
//!
//! ```
//! use mdbook_symlab::blocks::scan_chapter;
//! use mdbook_symlab::generate::generate_program;
//!
//! let chapter = "# Intro\n\n```rust,symlab\nlet x = 1;\n# let hidden = x;\nshow!(x);\n```\n";
//! let scan = scan_chapter(chapter).unwrap();
//! let program = generate_program("book/intro.md", &scan.blocks);
//! assert!(program.main_rs.contains("symlab::report::begin_block(0);"));
//! assert!(program.main_rs.contains("let hidden = x;"));
//! ```

pub mod blocks;
pub mod cache;
pub mod compile;
pub mod cross_references;
pub mod error;
pub mod generate;
pub mod inline_values;
pub mod lock;
pub mod math;
pub mod pipeline;
pub mod render;
pub mod run;
pub mod solutions;

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::Duration;

use mdbook_preprocessor::book::Book;
use mdbook_preprocessor::{Preprocessor, PreprocessorContext};
use serde::Serialize;

use crate::error::{PreprocessError, io_context};
use crate::solutions::Edition;

pub use crate::pipeline::process_book;

pub use crate::error::PreprocessError as Error;

/// The book's `[preprocessor.symlab]` settings.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Settings {
    /// Time limit of a chapter program.
    pub timeout: Duration,
    /// Where the crate chapter programs depend on comes from.
    pub engine: EngineSource,
    /// How many chapter programs run at once.
    pub jobs: usize,
    /// Cargo target directory of the chapter programs, relative to the book root.
    pub build_directory: PathBuf,
    /// Address-space limit of a chapter program, in MiB (0 = no limit).
    pub memory_limit_mib: u64,
    /// The edition rendered: `handout = true` leaves the solution parts out (`symlab build
    /// --handout` sets it).
    pub edition: Edition,
}

impl Settings {
    /// Reads `[preprocessor.symlab]`; an unknown key or a value of the wrong kind is an error.
    pub fn from_context(context: &PreprocessorContext) -> Result<Settings, PreprocessError> {
        let table: toml::Table = context
            .config
            .get("preprocessor.symlab")
            .map_err(|error| PreprocessError::Config(error.to_string()))?
            .unwrap_or_default();
        Settings::from_table(&table)
    }

    /// Reads the settings from the `[preprocessor.symlab]` table.
    pub fn from_table(table: &toml::Table) -> Result<Settings, PreprocessError> {
        let default_jobs = std::thread::available_parallelism()
            .map(usize::from)
            .unwrap_or(2);
        let mut settings = Settings {
            timeout: Duration::from_secs(120),
            engine: EngineSource::Path(PathBuf::from("crates/symlab")),
            jobs: default_jobs,
            build_directory: default_build_directory(),
            memory_limit_mib: 4096,
            edition: Edition::Full,
        };
        let mut engine_key: Option<String> = None;
        for (key, value) in table {
            match key.as_str() {
                "timeout" => match value.as_integer() {
                    Some(seconds) if seconds > 0 => {
                        settings.timeout = Duration::from_secs(seconds as u64)
                    }
                    _ => {
                        return Err(PreprocessError::Config(format!(
                            "`timeout = {value}`: give the time limit in whole seconds, e.g. `timeout = 120`"
                        )));
                    }
                },
                "engine" | "engine-git" | "engine-version" => {
                    let Some(text) = value.as_str() else {
                        return Err(PreprocessError::Config(format!(
                            "`{key} = {value}`: give {} as a string",
                            match key.as_str() {
                                "engine" => "the path of the symlab crate",
                                "engine-git" =>
                                    "the URL of the git repository that holds the symlab crate",
                                _ => "the version of the symlab crate",
                            }
                        )));
                    };
                    if let Some(earlier) = &engine_key {
                        return Err(PreprocessError::Config(format!(
                            "both `{earlier}` and `{key}` are set; the engine comes from one place: keep one of `engine` (a path), `engine-git` or `engine-version`"
                        )));
                    }
                    engine_key = Some(key.clone());
                    settings.engine = match key.as_str() {
                        "engine" => EngineSource::Path(PathBuf::from(text)),
                        "engine-git" => EngineSource::Git(text.to_string()),
                        _ => EngineSource::Version(text.to_string()),
                    };
                }
                "memory-limit" => match value.as_integer() {
                    Some(mebibytes) if mebibytes >= 0 => {
                        settings.memory_limit_mib = mebibytes as u64
                    }
                    _ => {
                        return Err(PreprocessError::Config(format!(
                            "`memory-limit = {value}`: give the limit in MiB as a whole number, e.g. `memory-limit = 4096` (0 for none)"
                        )));
                    }
                },
                "build-dir" => match value.as_str() {
                    Some(path) => settings.build_directory = PathBuf::from(path),
                    None => {
                        return Err(PreprocessError::Config(format!(
                            "`build-dir = {value}`: give a directory as a string"
                        )));
                    }
                },
                "handout" => match value.as_bool() {
                    Some(true) => settings.edition = Edition::Handout,
                    Some(false) => settings.edition = Edition::Full,
                    None => {
                        return Err(PreprocessError::Config(format!(
                            "`handout = {value}`: give `true` (leave the solution parts out) or `false`"
                        )));
                    }
                },
                "jobs" => match value.as_integer() {
                    Some(jobs) if jobs > 0 => settings.jobs = jobs as usize,
                    _ => {
                        return Err(PreprocessError::Config(format!(
                            "`jobs = {value}`: give a whole number of at least 1"
                        )));
                    }
                },
                "command" | "before" | "after" | "renderers" | "optional" => {}
                other => {
                    return Err(PreprocessError::Config(format!(
                        "unknown key `{other}`; symlab reads `timeout`, `memory-limit`, `engine`, `jobs`, `build-dir` and `handout`, or `engine-git` or `engine-version` in place of `engine` (and mdBook reads `command`, `before`, `after`, `renderers`, `optional`)"
                    )));
                }
            }
        }
        Ok(settings)
    }
}

/// Where the `symlab` crate that chapter programs depend on comes from: exactly one of the
/// keys `engine`, `engine-git` and `engine-version` of `[preprocessor.symlab]`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum EngineSource {
    /// `engine`: the crate's directory, relative to the book root or absolute (default
    /// `crates/symlab`, the lab book's own). Its sources, and those of every crate it reaches
    /// by path, are part of each chapter's cache key.
    Path(PathBuf),
    /// `engine-git`: a git repository whose workspace holds the crate. Cargo fetches it and
    /// pins the revision in the generated workspace's `Cargo.lock`; the cache key holds the
    /// URL, so `symlab clean` is what moves a report to a newer revision.
    Git(String),
    /// `engine-version`: a version requirement of the crate on crates.io, keyed like
    /// `engine-git`.
    Version(String),
}

impl EngineSource {
    /// The dependency's value in a chapter crate's `Cargo.toml`, with a path taken from
    /// `root` when it is relative; for a path, also checks that the crate is there.
    pub fn dependency(&self, root: &Path) -> Result<String, PreprocessError> {
        match self {
            EngineSource::Path(path) => {
                let directory = root.join(path);
                if !directory.join("Cargo.toml").is_file() {
                    return Err(PreprocessError::Config(format!(
                        "the engine crate `{}` (at {}) has no Cargo.toml; set `engine` in [preprocessor.symlab] to the directory of the symlab crate (`crates/symlab` of a symlab checkout), or use `engine-git` or `engine-version`",
                        path.display(),
                        directory.display()
                    )));
                }
                let directory = directory
                    .canonicalize()
                    .map_err(io_context(format!("finding {}", directory.display())))?;
                Ok(format!(
                    "{{ path = {} }}",
                    toml_string(&directory.display().to_string().replace('\\', "/"))
                ))
            }
            EngineSource::Git(url) => Ok(format!("{{ git = {} }}", toml_string(url))),
            EngineSource::Version(version) => {
                Ok(format!("{{ version = {} }}", toml_string(version)))
            }
        }
    }
}

/// `text` as a TOML basic string.
fn toml_string(text: &str) -> String {
    toml::Value::String(text.to_string()).to_string()
}

/// Where chapter programs are compiled unless `build-dir` says otherwise: beside the rest of
/// the user's cargo output, `$CARGO_TARGET_DIR/symlab/build` when that variable is set, else
/// `target/symlab/build` below the book root. A relative path is taken from the book root.
pub fn default_build_directory() -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(directory) if !directory.is_empty() => {
            PathBuf::from(directory).join("symlab").join("build")
        }
        _ => PathBuf::from("target/symlab/build"),
    }
}

/// What happened to one chapter in a build.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ChapterStatus {
    /// Outputs came from the cache: nothing compiled, nothing ran.
    Cached,
    /// Compiled and ran.
    Ran,
    /// Compiling or running failed.
    Failed,
    /// The chapter has no symlab blocks.
    NoBlocks,
}

/// One chapter's line in a build report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ChapterReport {
    /// The chapter file relative to the book root.
    pub chapter: String,
    /// What happened.
    pub status: ChapterStatus,
    /// Number of symlab blocks.
    pub n_blocks: usize,
    /// Seconds spent running its program (0 when cached).
    pub run_seconds: f64,
}

/// What one run of the preprocessor did; also written to `target/symlab/last-build.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BuildReport {
    /// The renderer the book was prepared for.
    pub renderer: String,
    /// Per chapter, in book order.
    pub chapters: Vec<ChapterReport>,
    /// Seconds spent in the one cargo build (0 when nothing was compiled).
    pub compile_seconds: f64,
    /// Seconds for the whole preprocessor run.
    pub total_seconds: f64,
}

/// A step of a build worth telling the user about while it happens.
#[derive(Debug, Clone, PartialEq)]
pub enum ProgressEvent {
    /// The outputs of these chapters come from the cache (sent once, before compiling).
    Cached {
        /// The chapter files, in book order.
        chapters: Vec<String>,
    },
    /// One cargo build starts to compile the programs of these chapters.
    Compiling {
        /// The chapter files, in book order.
        chapters: Vec<String>,
    },
    /// That cargo build finished.
    Compiled {
        /// How long it took.
        seconds: f64,
    },
    /// A chapter program started: the `number`th (from 1) of `total` programs to run.
    Running {
        /// The chapter file.
        chapter: String,
        /// Its place in the order the programs start.
        number: usize,
        /// How many programs this build runs.
        total: usize,
    },
}

/// Receives [`ProgressEvent`]s; called from the threads that run chapter programs too.
pub type ProgressListener = Box<dyn Fn(&ProgressEvent) + Send + Sync>;

/// The listener of the stand-alone preprocessor: one `symlab: …` line per event on standard
/// error, when it is a terminal and `SYMLAB_QUIET` is not set.
pub fn print_progress_on_terminal(event: &ProgressEvent) {
    if !std::io::stderr().is_terminal() || std::env::var_os("SYMLAB_QUIET").is_some() {
        return;
    }
    let line = match event {
        ProgressEvent::Cached { chapters } => {
            format!(
                "{} chapter(s) unchanged, outputs from the cache",
                chapters.len()
            )
        }
        ProgressEvent::Compiling { chapters } => format!(
            "compiling {} chapter program(s): {}",
            chapters.len(),
            chapters.join(", ")
        ),
        ProgressEvent::Compiled { seconds } => format!("compiled in {seconds:.1} s"),
        ProgressEvent::Running {
            chapter,
            number,
            total,
        } => format!("running chapter {number} of {total}: {chapter}"),
    };
    eprintln!("symlab: {line}");
}

/// The symlab preprocessor.
///
/// It reports progress on its first run only: the runs after it prepare the same book for
/// other renderers (the PDF after the HTML site), find every chapter in the cache, and would
/// only repeat each chapter's line.
#[derive(Default)]
pub struct SymlabPreprocessor {
    reports: Mutex<Vec<BuildReport>>,
    /// True when the caller holds the book's [`lock::BookLock`] for the whole build (the CLI
    /// holds it until the site is swapped in); otherwise each run takes it.
    caller_holds_lock: bool,
    /// Where progress goes; [`print_progress_on_terminal`] when none was given.
    progress: Option<ProgressListener>,
}

impl std::fmt::Debug for SymlabPreprocessor {
    fn fmt(&self, formatter: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        formatter
            .debug_struct("SymlabPreprocessor")
            .field("reports", &self.reports)
            .field("caller_holds_lock", &self.caller_holds_lock)
            .field("progress", &self.progress.as_ref().map(|_| "listener"))
            .finish()
    }
}

impl SymlabPreprocessor {
    /// The preprocessor's name in `book.toml`.
    pub const NAME: &'static str = "symlab";

    /// A preprocessor with no reports yet; each run takes the book lock itself.
    pub fn new() -> SymlabPreprocessor {
        SymlabPreprocessor::default()
    }

    /// A preprocessor for a caller that holds the book's [`lock::BookLock`] itself, from
    /// before the first run until its output is in place (taking it again would wait for
    /// ever: the lock is not reentrant).
    pub fn for_caller_holding_lock() -> SymlabPreprocessor {
        SymlabPreprocessor {
            caller_holds_lock: true,
            ..SymlabPreprocessor::default()
        }
    }

    /// Sends progress to `listener` instead of printing it.
    pub fn with_progress(mut self, listener: ProgressListener) -> SymlabPreprocessor {
        self.progress = Some(listener);
        self
    }

    /// The reports of every run so far (one per renderer), oldest first.
    pub fn reports(&self) -> Vec<BuildReport> {
        self.reports
            .lock()
            .map(|reports| reports.clone())
            .unwrap_or_default()
    }
}

impl Preprocessor for SymlabPreprocessor {
    fn name(&self) -> &str {
        Self::NAME
    }

    fn run(
        &self,
        context: &PreprocessorContext,
        book: Book,
    ) -> mdbook_preprocessor::errors::Result<Book> {
        let settings = Settings::from_context(context)?;
        let _lock = if self.caller_holds_lock {
            None
        } else {
            Some(lock::BookLock::acquire_with_notice(&context.root)?)
        };
        let first_run = self
            .reports
            .lock()
            .map(|reports| reports.is_empty())
            .unwrap_or(true);
        let silent = |_: &ProgressEvent| {};
        let progress: &(dyn Fn(&ProgressEvent) + Sync) = match (&self.progress, first_run) {
            (_, false) => &silent,
            (Some(listener), true) => listener.as_ref(),
            (None, true) => &print_progress_on_terminal,
        };
        let (book, report) = process_book(
            &context.root,
            &context.config.book.src,
            &context.renderer,
            &settings,
            progress,
            book,
        )?;
        if let Ok(mut reports) = self.reports.lock() {
            reports.push(report);
        }
        Ok(book)
    }

    fn supports_renderer(&self, renderer: &str) -> mdbook_preprocessor::errors::Result<bool> {
        Ok(supports_renderer(renderer))
    }
}

/// Whether the preprocessor prepares books for `renderer` (`html`, `pdf`, `test`, `markdown`).
pub fn supports_renderer(renderer: &str) -> bool {
    matches!(renderer, "html" | "pdf" | "test" | "markdown")
}
