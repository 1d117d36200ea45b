//! Shared by the robustness tests (`bad_input.rs`, `faults.rs`): a temporary copy of the
//! fixture book in `tests/fixture-book`, run with the real `symlab` binary.
//!
//! Invariant: every copy compiles its chapters in the chapter build directory of the
//! repository's own book (so the engine is compiled once for all of them), and one build at
//! a time runs per test binary (builds of different copies would replace each other's
//! chapter executables, which have the same package names).

#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::sync::{Mutex, MutexGuard};

/// Held while a `symlab` process of this test binary runs.
static ONE_BUILD_AT_A_TIME: Mutex<()> = Mutex::new(());

/// Takes the one-build-at-a-time guard, for a test that runs several processes itself.
pub fn one_build_at_a_time() -> MutexGuard<'static, ()> {
    ONE_BUILD_AT_A_TIME
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
}

pub fn repository_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .unwrap()
}

/// A temporary copy of the fixture book.
pub struct FixtureBook {
    directory: tempfile::TempDir,
}

impl FixtureBook {
    pub fn copy() -> FixtureBook {
        let directory = tempfile::tempdir().unwrap();
        let source = repository_root().join("tests/fixture-book");
        copy_directory(&source.join("book"), &directory.path().join("book"));
        let engine = repository_root().join("crates/symlab");
        let build_directory = repository_root().join(mdbook_symlab::default_build_directory());
        let manifest = std::fs::read_to_string(source.join("book.toml"))
            .unwrap()
            .replace(
                "engine = \"../../crates/symlab\"",
                &format!(
                    "engine = {:?}\nbuild-dir = {:?}",
                    engine.display().to_string(),
                    build_directory.display().to_string()
                ),
            );
        std::fs::write(directory.path().join("book.toml"), manifest).unwrap();
        std::fs::copy(
            repository_root().join("Cargo.lock"),
            directory.path().join("Cargo.lock"),
        )
        .unwrap();
        FixtureBook { directory }
    }

    pub fn root(&self) -> &Path {
        self.directory.path()
    }

    pub fn site(&self) -> PathBuf {
        self.root().join("target/book/html")
    }

    pub fn write_chapter(&self, name: &str, content: &str) {
        std::fs::write(self.root().join("book").join(name), content).unwrap();
    }

    pub fn add_to_summary(&self, line: &str) {
        let summary = self.root().join("book/SUMMARY.md");
        let mut text = std::fs::read_to_string(&summary).unwrap();
        text.push('\n');
        text.push_str(line);
        text.push('\n');
        std::fs::write(summary, text).unwrap();
    }

    /// Adds `lines` to `[preprocessor.symlab]`.
    pub fn add_settings(&self, lines: &str) {
        let path = self.root().join("book.toml");
        let manifest = std::fs::read_to_string(&path).unwrap();
        std::fs::write(
            path,
            manifest.replace(
                "[preprocessor.symlab]",
                &format!("[preprocessor.symlab]\n{lines}"),
            ),
        )
        .unwrap();
    }

    pub fn command(&self, command: &str) -> Command {
        let mut process = Command::new(env!("CARGO_BIN_EXE_symlab"));
        process.arg(command).arg("--book").arg(self.root());
        process
    }

    /// Runs `symlab <command>` to the end.
    pub fn symlab(&self, command: &str) -> Output {
        let _guard = one_build_at_a_time();
        self.command(command).output().unwrap()
    }

    /// Starts `symlab <command>` with its output captured; the caller holds the guard.
    pub fn spawn(&self, command: &str) -> Child {
        self.command(command)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap()
    }

    pub fn page(&self, name: &str) -> String {
        std::fs::read_to_string(self.site().join(name)).unwrap()
    }

    /// `(chapter, status)` of the last build, from `target/symlab/last-build.json`.
    pub fn statuses(&self) -> Vec<(String, String)> {
        let report: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(self.root().join("target/symlab/last-build.json")).unwrap(),
        )
        .unwrap();
        report["chapters"]
            .as_array()
            .unwrap()
            .iter()
            .map(|chapter| {
                (
                    chapter["chapter"].as_str().unwrap().to_string(),
                    chapter["status"].as_str().unwrap().to_string(),
                )
            })
            .collect()
    }

    /// The status of the chapter whose file name ends with `name`.
    pub fn status_of(&self, name: &str) -> String {
        self.statuses()
            .into_iter()
            .find(|(chapter, _)| chapter.ends_with(name))
            .unwrap_or_else(|| panic!("no chapter {name} in {:?}", self.statuses()))
            .1
    }
}

/// The one entry of `directory` whose name starts with `prefix` (chapter crates and cache
/// entries are named `chapter-<name>-<tag of the book's location>`).
pub fn entry_starting_with(directory: &Path, prefix: &str) -> PathBuf {
    let matches: Vec<PathBuf> = std::fs::read_dir(directory)
        .unwrap()
        .map(|entry| entry.unwrap().path())
        .filter(|path| {
            path.file_name()
                .is_some_and(|name| name.to_string_lossy().starts_with(prefix))
        })
        .collect();
    assert_eq!(
        matches.len(),
        1,
        "{prefix}* in {}: {matches:?}",
        directory.display()
    );
    matches[0].clone()
}

/// Every file below `directory`, as paths relative to it, sorted.
pub fn files_below(directory: &Path) -> Vec<PathBuf> {
    let mut files = Vec::new();
    let mut stack = vec![directory.to_path_buf()];
    while let Some(path) = stack.pop() {
        if path.is_dir() {
            stack.extend(
                std::fs::read_dir(&path)
                    .unwrap()
                    .map(|entry| entry.unwrap().path()),
            );
        } else if path.exists() {
            files.push(path.strip_prefix(directory).unwrap().to_path_buf());
        }
    }
    files.sort();
    files
}

pub fn copy_directory(from: &Path, to: &Path) {
    for relative in files_below(from) {
        let target = to.join(&relative);
        std::fs::create_dir_all(target.parent().unwrap()).unwrap();
        std::fs::copy(from.join(&relative), target).unwrap();
    }
}

/// Every file below `directory` with its contents, in a stable order.
pub fn directory_contents(directory: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    files_below(directory)
        .into_iter()
        .map(|relative| {
            let contents = std::fs::read(directory.join(&relative)).unwrap();
            (relative, contents)
        })
        .collect()
}

pub fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

pub fn assert_success(output: &Output) {
    assert!(
        output.status.success(),
        "the build failed:\n{}",
        stderr(output)
    );
}

pub fn assert_failure(output: &Output) -> String {
    assert!(
        !output.status.success(),
        "the build succeeded but should have failed:\n{}",
        stderr(output)
    );
    stderr(output)
}

/// A small seeded pseudo-random generator (xorshift64*), so a failing run can be repeated.
pub struct Seeded(u64);

impl Seeded {
    pub fn new(seed: u64) -> Seeded {
        Seeded(seed.max(1))
    }

    /// A number in `0..bound`.
    pub fn below(&mut self, bound: u64) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) % bound.max(1)
    }
}
