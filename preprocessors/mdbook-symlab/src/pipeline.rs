//! The preprocessor's pipeline: the stages that turn a book's chapters into their processed
//! Markdown, in the order [`process_book`] runs them.
//!
//! 1. `scan_chapters`: each chapter's blocks and prose (`blocks`), checked for placement
//!    (`inline_values`), and its program generated (`generate`), with the cache key of that
//!    program (`CacheKeyInputs`).
//! 2. `load_cached_outputs`: a chapter whose key has an entry in the cache takes its outputs
//!    from there and is neither compiled nor run.
//! 3. `compile_changed_chapters`: every other chapter with blocks, in ONE cargo build of the
//!    generated workspace (`compile`); a chapter that does not compile becomes a failure with its
//!    diagnostics at Markdown lines.
//! 4. `run_chapters`: the compiled programs, `jobs` at a time, under their limits (`run`).
//! 5. `store_outputs`: the outputs of the chapters that ran, into the cache.
//! 6. `render_chapters`: labels numbered over the whole book (`cross_references`), then each
//!    chapter's blocks and inline values replaced by what they showed (`render`).
//!
//! **Invariant:** the book is changed only when every stage succeeded for every chapter: any
//! failure is returned with all others found in the same build, and the chapters keep their
//! original text. The build report is written either way.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::{Duration, Instant};

use mdbook_preprocessor::book::{Book, BookItem};

use crate::blocks::{ChapterScan, scan_chapter};
use crate::cache::{self, KeyBuilder, OutputCache, engine_digest};
use crate::compile::{ChapterCrate, CompileOutcome, GeneratedWorkspace, render_diagnostics};
use crate::cross_references;
use crate::error::{ChapterFailure, LocatedProblem, PreprocessError, io_context};
use crate::generate::{ChapterProgram, generate_chapter_program};
use crate::render::{self, Target};
use crate::run::{self, ChapterOutputs, RunLimits, RunOutcome, run_chapter_program};
use crate::solutions::Edition;
use crate::{
    BuildReport, ChapterReport, ChapterStatus, EngineSource, ProgressEvent, Settings, compile,
    inline_values,
};

/// One chapter as it goes through the stages.
pub(crate) struct ChapterWork {
    pub(crate) label: String,
    pub(crate) content: String,
    pub(crate) scan: ChapterScan,
    pub(crate) package: String,
    pub(crate) program: ChapterProgram,
    pub(crate) key: String,
    pub(crate) outputs: Option<ChapterOutputs>,
    pub(crate) status: ChapterStatus,
    pub(crate) run_seconds: f64,
    pub(crate) memory_limit_mib: u64,
    pub(crate) place: cross_references::ChapterPlace,
}

/// Runs the whole pipeline on `book` for `renderer`, telling `progress` what it does.
pub fn process_book(
    root: &Path,
    source_directory: &Path,
    renderer: &str,
    settings: &Settings,
    progress: &(dyn Fn(&ProgressEvent) + Sync),
    mut book: Book,
) -> Result<(Book, BuildReport), PreprocessError> {
    let started = Instant::now();
    let target = Target::for_renderer(renderer);
    let work_directory = root.join("target").join("symlab");
    let engine_dependency = settings.engine.dependency(root)?;
    let lock_file = root.join("Cargo.lock");
    let key_inputs = CacheKeyInputs {
        toolchain: toolchain_version(),
        lock: std::fs::read(&lock_file).unwrap_or_default(),
        engine: match &settings.engine {
            EngineSource::Path(path) => {
                engine_digest(&root.join(path)).map_err(io_context("reading the engine sources"))?
            }
            EngineSource::Git(_) | EngineSource::Version(_) => engine_dependency.clone(),
        },
    };

    let (mut works, mut failures) = scan_chapters(
        &book,
        source_directory,
        &book_tag(root),
        settings,
        &key_inputs,
    );
    let cache = OutputCache::new(work_directory.join("cache"));
    let cached = load_cached_outputs(&mut works, &cache);
    if !cached.is_empty() {
        progress(&ProgressEvent::Cached { chapters: cached });
    }
    let workspace = GeneratedWorkspace {
        directory: work_directory.clone(),
        target_directory: root.join(&settings.build_directory),
        engine_dependency,
        lock_file: lock_file.exists().then_some(lock_file),
    };
    let compiled = compile_changed_chapters(&mut works, &workspace, progress, &mut failures)?;
    run_chapters(
        &mut works,
        &compiled.executables,
        &workspace,
        settings,
        progress,
        &mut failures,
    );
    store_outputs(&works, &cache)?;
    let (rendered, reference_problems) =
        render_chapters(&works, target, settings.edition, &mut failures);

    let report = BuildReport {
        renderer: renderer.to_string(),
        chapters: works
            .iter()
            .map(|work| ChapterReport {
                chapter: work.label.clone(),
                status: work.status,
                n_blocks: work.scan.blocks.len(),
                run_seconds: work.run_seconds,
            })
            .collect(),
        compile_seconds: compiled.seconds,
        total_seconds: started.elapsed().as_secs_f64(),
    };
    write_report(&work_directory, &report);
    if !failures.is_empty() {
        return Err(PreprocessError::Chapters(failures));
    }
    if !reference_problems.is_empty() {
        return Err(PreprocessError::References(reference_problems));
    }
    replace_chapter_contents(&mut book, source_directory, rendered);
    Ok((book, report))
}

/// What every chapter's cache key shares: the toolchain (`rustc -vV`), the lock file and the
/// engine (a digest of its sources, or its git URL or version).
pub(crate) struct CacheKeyInputs {
    pub(crate) toolchain: String,
    pub(crate) lock: Vec<u8>,
    pub(crate) engine: String,
}

impl CacheKeyInputs {
    /// The key of a chapter's outputs: SHA-256 of the shared inputs, the preprocessor's version,
    /// the generated program and the blocks' options.
    pub(crate) fn chapter_key(&self, program: &ChapterProgram, scan: &ChapterScan) -> String {
        let options = serde_json::to_string(
            &scan
                .blocks
                .iter()
                .map(|block| &block.options)
                .collect::<Vec<_>>(),
        )
        .unwrap_or_default();
        KeyBuilder::default()
            .part("format", b"symlab-cache-1")
            .part("preprocessor", env!("CARGO_PKG_VERSION").as_bytes())
            .part("toolchain", self.toolchain.as_bytes())
            .part("lock", &self.lock)
            .part("engine", self.engine.as_bytes())
            .part("program", program.main_rs.as_bytes())
            .part("options", options.as_bytes())
            .finish()
    }
}

/// The label of a chapter: its file below the book root, with `/` separators.
fn chapter_label(source_directory: &Path, path: &Path) -> String {
    source_directory
        .join(path)
        .display()
        .to_string()
        .replace('\\', "/")
}

/// Stage 1: scans every chapter and generates its program. A chapter that cannot be scanned
/// (an unclosed fence, a bad option, an inline value before the first block) becomes a failure
/// at its line and is left out of the later stages.
pub(crate) fn scan_chapters(
    book: &Book,
    source_directory: &Path,
    book_tag: &str,
    settings: &Settings,
    key_inputs: &CacheKeyInputs,
) -> (Vec<ChapterWork>, Vec<ChapterFailure>) {
    let mut failures = Vec::new();
    let mut works = Vec::new();
    let mut used_packages = BTreeMap::new();
    for item in book.iter() {
        let BookItem::Chapter(chapter) = item else {
            continue;
        };
        let Some(path) = chapter.source_path.as_ref().or(chapter.path.as_ref()) else {
            continue;
        };
        let label = chapter_label(source_directory, path);
        let scanned = scan_chapter(&chapter.content).and_then(|scan| {
            inline_values::check_placement(&scan, settings.edition).map(|()| scan)
        });
        let scan = match scanned {
            Ok(scan) => scan,
            Err(error) => {
                failures.push(ChapterFailure {
                    chapter: label.into(),
                    message: error.message,
                    line: error.line,
                });
                continue;
            }
        };
        let package = unique_package_name(path, book_tag, &mut used_packages);
        let program = generate_chapter_program(&label, &scan);
        let key = key_inputs.chapter_key(&program, &scan);
        let status = if scan.blocks.is_empty() {
            ChapterStatus::NoBlocks
        } else {
            ChapterStatus::Ran
        };
        works.push(ChapterWork {
            label: label.clone(),
            content: chapter.content.clone(),
            scan,
            package,
            program,
            key,
            outputs: None,
            status,
            run_seconds: 0.0,
            memory_limit_mib: settings.memory_limit_mib,
            place: cross_references::ChapterPlace::new(
                label,
                path.clone(),
                chapter.number.as_ref().map(ToString::to_string),
            ),
        });
    }
    (works, failures)
}

/// Stage 2: takes the outputs of every chapter whose key is in `cache` (and whose entry has
/// one output list per block) and returns those chapters' labels, in book order.
pub(crate) fn load_cached_outputs(works: &mut [ChapterWork], cache: &OutputCache) -> Vec<String> {
    let mut cached = Vec::new();
    for work in works
        .iter_mut()
        .filter(|work| work.status == ChapterStatus::Ran)
    {
        if let Some(outputs) = cache.load(&work.package, &work.key)
            && outputs.blocks.len() == work.scan.blocks.len()
        {
            work.outputs = Some(outputs);
            work.status = ChapterStatus::Cached;
            cached.push(work.label.clone());
        }
    }
    cached
}

/// What stage 3 produced: each compiled chapter's executable, and how long the build took.
pub(crate) struct CompiledChapters {
    pub(crate) executables: BTreeMap<String, PathBuf>,
    pub(crate) seconds: f64,
}

/// Stage 3: writes the generated workspace (every chapter with blocks is a member, so cached
/// ones keep their place) and compiles the chapters still to run in one cargo build. A chapter
/// that does not compile is marked failed, with its diagnostics at Markdown lines.
pub(crate) fn compile_changed_chapters(
    works: &mut [ChapterWork],
    workspace: &GeneratedWorkspace,
    progress: &(dyn Fn(&ProgressEvent) + Sync),
    failures: &mut Vec<ChapterFailure>,
) -> Result<CompiledChapters, PreprocessError> {
    let mut compiled = CompiledChapters {
        executables: BTreeMap::new(),
        seconds: 0.0,
    };
    let crates: Vec<ChapterCrate> = works
        .iter()
        .filter(|work| work.status == ChapterStatus::Ran)
        .map(|work| ChapterCrate {
            package: work.package.clone(),
            main_rs: work.program.main_rs.clone(),
        })
        .collect();
    if crates.is_empty() {
        return Ok(compiled);
    }
    let all_packages: Vec<String> = works
        .iter()
        .filter(|work| work.status != ChapterStatus::NoBlocks)
        .map(|work| work.package.clone())
        .collect();
    let packages: Vec<String> = crates
        .iter()
        .map(|chapter| chapter.package.clone())
        .collect();
    workspace.write(&all_packages, &crates)?;
    progress(&ProgressEvent::Compiling {
        chapters: works
            .iter()
            .filter(|work| work.status == ChapterStatus::Ran)
            .map(|work| work.label.clone())
            .collect(),
    });
    let compile_started = Instant::now();
    let outcomes = workspace.build(&packages)?;
    compiled.seconds = compile_started.elapsed().as_secs_f64();
    progress(&ProgressEvent::Compiled {
        seconds: compiled.seconds,
    });
    for work in works
        .iter_mut()
        .filter(|work| work.status == ChapterStatus::Ran)
    {
        match outcomes.get(&work.package) {
            Some(CompileOutcome::Built(executable)) => {
                compiled
                    .executables
                    .insert(work.package.clone(), executable.clone());
            }
            Some(CompileOutcome::Failed(diagnostics)) => {
                work.status = ChapterStatus::Failed;
                failures.push(ChapterFailure {
                    chapter: work.label.clone().into(),
                    message: format!(
                        "the code does not compile:\n\n{}",
                        render_diagnostics(
                            diagnostics,
                            &work.label,
                            &work.content,
                            &work.program.line_map
                        )
                    ),
                    line: None,
                });
            }
            None => work.status = ChapterStatus::Failed,
        }
    }
    Ok(compiled)
}

/// Stage 5: stores the outputs of every chapter that ran in `cache`.
pub(crate) fn store_outputs(
    works: &[ChapterWork],
    cache: &OutputCache,
) -> Result<(), PreprocessError> {
    for work in works
        .iter()
        .filter(|work| work.status == ChapterStatus::Ran)
    {
        if let Some(outputs) = &work.outputs {
            cache
                .store(&work.package, &work.key, outputs)
                .map_err(io_context(format!(
                    "writing the cache entry of {}",
                    work.label
                )))?;
        }
    }
    Ok(())
}

/// Stage 6: numbers the labels of the whole book (once every chapter has run, so references
/// work across chapters) and renders each chapter for `target`. Returns the rendered chapters
/// by label and the reference problems; a chapter that cannot be rendered becomes a failure.
pub(crate) fn render_chapters(
    works: &[ChapterWork],
    target: Target,
    edition: Edition,
    failures: &mut Vec<ChapterFailure>,
) -> (BTreeMap<String, String>, Vec<LocatedProblem>) {
    let (labels, reference_problems) = cross_references::BookLabels::collect(
        &works
            .iter()
            .map(|work| cross_references::ChapterSource {
                place: &work.place,
                content: &work.content,
                scan: &work.scan,
                outputs: work.outputs.as_ref(),
            })
            .collect::<Vec<_>>(),
        edition,
    );
    let mut rendered = BTreeMap::new();
    for work in works {
        match render::render_numbered_chapter(
            &work.content,
            &work.scan,
            work.outputs.as_ref(),
            target,
            edition,
            &labels.chapter(&work.label),
        ) {
            Ok(content) => {
                let content = labels.link_references(&content, &work.place, target);
                rendered.insert(work.label.clone(), content);
            }
            Err(message) => failures.push(ChapterFailure {
                chapter: work.label.clone().into(),
                message,
                line: None,
            }),
        }
    }
    (rendered, reference_problems)
}

/// Puts each rendered chapter in place of its source text.
fn replace_chapter_contents(
    book: &mut Book,
    source_directory: &Path,
    mut rendered: BTreeMap<String, String>,
) {
    book.for_each_chapter_mut(|chapter| {
        let Some(path) = chapter.source_path.as_ref().or(chapter.path.as_ref()) else {
            return;
        };
        if let Some(content) = rendered.remove(&chapter_label(source_directory, path)) {
            chapter.content = content;
        }
    });
}

/// Stage 4: runs the compiled chapter programs, `jobs` at a time, in book order.
pub(crate) fn run_chapters(
    works: &mut [ChapterWork],
    executables: &BTreeMap<String, PathBuf>,
    workspace: &GeneratedWorkspace,
    settings: &Settings,
    progress: &(dyn Fn(&ProgressEvent) + Sync),
    failures: &mut Vec<ChapterFailure>,
) {
    // Reversed, so that popping from the end starts the programs in book order.
    let queue: Mutex<Vec<&mut ChapterWork>> = Mutex::new(
        works
            .iter_mut()
            .filter(|work| {
                work.status == ChapterStatus::Ran && executables.contains_key(&work.package)
            })
            .rev()
            .collect(),
    );
    let total = queue.lock().map(|queue| queue.len()).unwrap_or_default();
    let started_programs = std::sync::atomic::AtomicUsize::new(0);
    let collected_failures = Mutex::new(Vec::new());
    std::thread::scope(|scope| {
        for _ in 0..settings.jobs.max(1) {
            scope.spawn(|| {
                // The closure drops the lock before the chapter runs.
                let next_chapter = || queue.lock().ok().and_then(|mut queue| queue.pop());
                while let Some(work) = next_chapter() {
                    let number =
                        1 + started_programs.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
                    progress(&ProgressEvent::Running {
                        chapter: work.label.clone(),
                        number,
                        total,
                    });
                    let limits = RunLimits {
                        chapter: settings.timeout,
                        per_block: work
                            .scan
                            .blocks
                            .iter()
                            .map(|block| block.options.timeout_seconds.map(Duration::from_secs))
                            .collect(),
                        memory_bytes: (settings.memory_limit_mib > 0)
                            .then(|| settings.memory_limit_mib * 1024 * 1024),
                    };
                    let started = Instant::now();
                    let executable = &executables[&work.package];
                    let outcome = run_chapter_program(
                        executable,
                        &workspace.chapter_directory(&work.package),
                        work.scan.blocks.len(),
                        &limits,
                    );
                    work.run_seconds = started.elapsed().as_secs_f64();
                    match outcome {
                        Ok(RunOutcome::Completed(outputs)) => work.outputs = Some(outputs),
                        Ok(other) => {
                            work.status = ChapterStatus::Failed;
                            if let Ok(mut failures) = collected_failures.lock() {
                                failures.push(describe_run_failure(work, other));
                            }
                        }
                        Err(error) => {
                            work.status = ChapterStatus::Failed;
                            if let Ok(mut failures) = collected_failures.lock() {
                                failures.push(ChapterFailure {
                                    chapter: work.label.clone().into(),
                                    message: format!(
                                        "could not start the chapter program: {error}"
                                    ),
                                    line: None,
                                });
                            }
                        }
                    }
                }
            });
        }
    });
    let mut collected = collected_failures.into_inner().unwrap_or_default();
    collected.sort_by(|one, other| one.chapter.cmp(&other.chapter));
    failures.extend(collected);
}

fn describe_run_failure(work: &ChapterWork, outcome: RunOutcome) -> ChapterFailure {
    let block_description =
        |block: Option<usize>| match block.and_then(|index| work.scan.blocks.get(index)) {
            Some(block) => format!("block {} (line {})", block.index + 1, block.fence_line),
            None => "before the first block".to_string(),
        };
    if let RunOutcome::BlockFailed { record, .. } = &outcome
        && let Some(message) =
            inline_values::describe_failure(&work.label, &work.scan, &work.program.line_map, record)
    {
        return ChapterFailure {
            chapter: work.label.clone().into(),
            message,
            line: None,
        };
    }
    let message = match outcome {
        RunOutcome::Completed(_) => String::new(),
        RunOutcome::BlockFailed { block, record } => {
            let where_ = block_description(Some(block));
            match record {
                symlab_outputs::Record::Failure {
                    failure,
                    message,
                    location,
                } => {
                    let at = location
                        .and_then(|location| {
                            let source = work.program.line_map.lookup(location.line as usize)?;
                            let column = location.column as usize + source.column_offset;
                            Some(format!(
                                " at {}:{}:{column}",
                                work.label, source.markdown_line
                            ))
                        })
                        .unwrap_or_default();
                    match failure {
                        symlab_outputs::FailureKind::Panic if message.starts_with("assertion") => {
                            format!("{where_}: self-check failed{at}: {message}")
                        }
                        symlab_outputs::FailureKind::Panic => {
                            format!("{where_}: panicked{at}: {message}")
                        }
                        symlab_outputs::FailureKind::Returned => {
                            format!("{where_}: returned an error: {message}")
                        }
                    }
                }
                _ => format!("{where_} is marked `expect_error` but did not fail"),
            }
        }
        RunOutcome::TimedOut { block, limit } => format!(
            "{}: still running after the time limit of {} s; raise it with `timeout=N` on the block or `timeout` in [preprocessor.symlab]",
            block_description(block),
            limit.as_secs()
        ),
        RunOutcome::TooMuchOutput { block } => format!(
            "{}: printed more than {} MiB; the program was stopped",
            block_description(block),
            run::STREAM_LIMIT / (1024 * 1024)
        ),
        RunOutcome::Vanished {
            block,
            status,
            stderr_tail,
        } => {
            let stderr = if stderr_tail.is_empty() {
                String::new()
            } else {
                format!("\n{stderr_tail}")
            };
            if stderr_tail.contains("memory allocation of") {
                format!(
                    "{}: ran out of memory: the chapter program may use at most {} MiB (`memory-limit` in [preprocessor.symlab]){stderr}",
                    block_description(block),
                    work.memory_limit_mib
                )
            } else {
                format!(
                    "{}: the chapter program ended early ({status}) without finishing its blocks; does the block call std::process::exit?{stderr}",
                    block_description(block)
                )
            }
        }
    };
    ChapterFailure {
        chapter: work.label.clone().into(),
        message,
        line: None,
    }
}

/// A short tag of the book's location. Chapter packages carry it because the chapter build
/// directory may be shared by several books (`$CARGO_TARGET_DIR/symlab/build`): cargo puts
/// each package's executable at `<target>/debug/<package>` and does not put it there again
/// when that package is already fresh, so two books with a chapter of the same name would
/// otherwise run each other's programs.
fn book_tag(root: &Path) -> String {
    let location = root.canonicalize().unwrap_or_else(|_| root.to_path_buf());
    cache::sha256_hex(location.display().to_string().as_bytes())[..8].to_string()
}

fn unique_package_name(path: &Path, tag: &str, used: &mut BTreeMap<String, usize>) -> String {
    let stem = path.with_extension("").display().to_string();
    let mut name: String = stem
        .chars()
        .map(|character| {
            if character.is_ascii_alphanumeric() {
                character.to_ascii_lowercase()
            } else {
                '-'
            }
        })
        .collect();
    name = name
        .split('-')
        .filter(|part| !part.is_empty())
        .collect::<Vec<_>>()
        .join("-");
    let base = format!("chapter-{name}-{tag}");
    let count = used.entry(base.clone()).or_insert(0);
    *count += 1;
    if *count == 1 {
        base
    } else {
        format!("{base}-{count}")
    }
}

fn toolchain_version() -> String {
    let rustc = std::env::var_os("RUSTC").unwrap_or_else(|| "rustc".into());
    std::process::Command::new(rustc)
        .arg("-vV")
        .output()
        .map(|output| String::from_utf8_lossy(&output.stdout).into_owned())
        .unwrap_or_default()
}

/// Writes the report to `last-build.json`; the PDF run's report goes to `last-build-pdf.json`
/// instead, because that run follows the HTML run of the same build and finds every chapter in
/// the cache, and `last-build.json` should say what the build compiled and ran.
fn write_report(work_directory: &Path, report: &BuildReport) {
    let file_name = if report.renderer == "pdf" {
        "last-build-pdf.json"
    } else {
        "last-build.json"
    };
    if std::fs::create_dir_all(work_directory).is_ok()
        && let Ok(json) = serde_json::to_string_pretty(report)
    {
        let _ = compile::write_if_changed(&work_directory.join(file_name), &json);
    }
}

#[cfg(test)]
#[path = "pipeline_tests.rs"]
mod tests;
