//! Repository hygiene checks: no words about how the project was built, a `//!` header on every
//! Rust module, no source file over 1000 lines without a stated reason, no file-system,
//! environment or process access in the core crates outside their edge modules, and no profile
//! override in `Cargo.toml` for a package the build does not have.
//!
//! The checks are pure functions from a file's repository path and text to [`Finding`]s, each
//! naming `path:line`; the integration test `tests/repository.rs` feeds them every tracked file
//! (`git ls-files`) and fails on any finding, so `scripts/check` runs them with the workspace
//! tests.
//!
//! **Invariant:** each rule is defined once, here. The phrases about how the project was built
//! are [`BUILD_HISTORY_PHRASES`]; the files allowed past [`MAX_SOURCE_LINES`] are
//! [`LONG_FILES`], each with its reason, and an entry that no longer names a long file is itself
//! a finding, so the list only ever shrinks with the code. The phrase list is spelled in pieces
//! (`concat!`), so this file passes its own check like every other file.

use std::fmt;

/// A rule broken at one line of one file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Finding {
    /// The file's path relative to the repository root, with `/` separators.
    pub path: String,
    /// The 1-based line the finding points at.
    pub line: usize,
    /// What is wrong there, as a sentence.
    pub message: String,
}

impl fmt::Display for Finding {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(formatter, "{}:{}: {}", self.path, self.line, self.message)
    }
}

/// Phrases that speak about how the project was built instead of about the project. Words are
/// matched whole and case-insensitively; between the words of a phrase any run of spaces, line
/// breaks, comment markers (`//`, `///`, `//!`, `#`, `*`), `_` or `-` may stand, so a phrase
/// broken across comment lines or spelled as a snake-case identifier matches too. The word `#`
/// stands for any number; it is never the first word.
pub const BUILD_HISTORY_PHRASES: &[&str] = &[
    concat!("ses", "sion"),
    concat!("ses", "sions"),
    concat!("iss", "ue #"),
    concat!("iss", "ues #"),
    concat!("suite ", "item #"),
    concat!("suite ", "items #"),
    concat!("previous ", "run"),
    concat!("previous ", "runs"),
    concat!("earlier ", "run"),
    concat!("earlier ", "runs"),
    concat!("filed ", "by"),
    concat!("other ", "engineers"),
];

/// The longest a source file may be without an entry in [`LONG_FILES`].
pub const MAX_SOURCE_LINES: usize = 1000;

/// A source file allowed past [`MAX_SOURCE_LINES`], and why.
#[derive(Clone, Copy, Debug)]
pub struct LongFile {
    /// The file's path relative to the repository root.
    pub path: &'static str,
    /// Why the file is one piece, or that it is to be split.
    pub reason: &'static str,
}

/// The source files allowed past [`MAX_SOURCE_LINES`]. Unit tests sit beside the code they test,
/// so a module's length includes its `mod tests`.
pub const LONG_FILES: &[LongFile] = &[
    LongFile {
        path: "crates/cas/tests/differential/generate.py",
        reason: "one generator function per class of the differential suite with its seed and \
                 description beside the others, so that a class is added in one place and \
                 the shared printers and numeric routes stay one copy. To be split (the \
                 numeric routes into a module of their own) when it grows further.",
    },
    LongFile {
        path: "crates/cas/src/calculus/series.rs",
        reason: "truncated Laurent-series arithmetic: the series type, its products, quotients \
                 and compositions with exp, log, sin, cos, atan and powers, and the check by \
                 derivatives share one private representation. To be split (the elementary \
                 function expansions apart from the arithmetic).",
    },
    LongFile {
        path: "crates/cas/src/solve/dsolve/classified.rs",
        reason: "one solver per class (linear, Bernoulli, separable, exact, Euler-Cauchy) over \
                 one shared context of equation, unknown and initial values. To be split, one \
                 file per class.",
    },
    LongFile {
        path: "crates/poly/src/modular.rs",
        reason: "Brown's modular gcd is one algorithm whose prime loop, evaluation and \
                 interpolation, and univariate Euclid modulo p share private dense types; \
                 about 200 of its lines are unit tests. To be split (dense modular \
                 arithmetic apart from the gcd).",
    },
    LongFile {
        path: "crates/poly/src/gcd.rs",
        reason: "the gcd entry point and its chain of methods (heuristic, modular, \
                 subresultant) with contents, resultants and discriminants; the code is under \
                 the limit, the rest (about 280 lines) is its unit tests.",
    },
    LongFile {
        path: "crates/poly/src/poly.rs",
        reason: "the polynomial type and its ring arithmetic, whose invariant (one sorted flat \
                 term table) every method keeps; the code is under the limit, the rest (about \
                 230 lines) is its unit tests.",
    },
    LongFile {
        path: "crates/pdf/src/markdown.rs",
        reason: "one pulldown-cmark event loop that turns a chapter into Typst, with the escaping \
                 invariant in one place; the code is under the limit, the rest (about 150 lines) \
                 is its unit tests.",
    },
    LongFile {
        path: "crates/poly/src/rational.rs",
        reason: "the rational number type with its machine-word fast path and every operator \
                 on both representations; the code is under the limit, the rest (about 240 \
                 lines) is its unit tests.",
    },
    LongFile {
        path: "crates/pdf/src/latex.rs",
        reason: "the tokenizer and recursive-descent parser of the LaTeX subset with its symbol \
                 tables; the code is under the limit, the rest (about 120 lines) is its unit \
                 tests.",
    },
];

/// Whether a file's words are checked: every tracked text file except lock files, which tools
/// write.
pub fn is_checked_for_words(path: &str) -> bool {
    !path.ends_with(".lock")
}

/// Whether a file is source code, whose length is limited.
pub fn is_source_file(path: &str) -> bool {
    const SOURCE_EXTENSIONS: &[&str] = &[".rs", ".py", ".sh", ".mac", ".typ", ".css"];
    SOURCE_EXTENSIONS
        .iter()
        .any(|extension| path.ends_with(extension))
}

/// Every check that applies to the file at `path` (relative to the repository root, `/`
/// separators) with contents `text`.
pub fn check_file(path: &str, text: &str) -> Vec<Finding> {
    let mut findings = Vec::new();
    if is_checked_for_words(path) {
        findings.extend(build_history_words(path, text));
    }
    findings.extend(module_header(path, text));
    findings.extend(file_length(path, text));
    findings.extend(input_output_outside_the_edge(path, text));
    findings
}

/// The source folders of the core crates, which compute and do no I/O.
pub const CORE_SOURCE_FOLDERS: &[&str] = &[
    "crates/poly/src/",
    "crates/cas/src/",
    "crates/numeric/src/",
    "crates/mechanics/src/",
    "crates/plot/src/",
    "crates/outputs/src/",
    "crates/pdf/src/",
];

/// The modules of core crates where their I/O lives: a binary's `main.rs`, and the PDF
/// renderer's `disk` module (images, the environment, the PDF and its stamp).
pub const EDGE_MODULES: &[&str] = &["crates/pdf/src/disk.rs"];

/// What a core module must not call: the file system, the environment, the clock, processes.
const INPUT_OUTPUT_CALLS: &[&str] = &[
    "std::fs",
    "std::env::var",
    "std::env::current_exe",
    "std::process::Command",
    "SystemTime::now",
    "File::open",
    "File::create",
];

/// One finding per line of a core crate's module (see [`CORE_SOURCE_FOLDERS`]) outside its
/// edge ([`EDGE_MODULES`], `main.rs`) that calls the file system, the environment, the clock or
/// a process. Comments and the module's unit tests (after `#[cfg(test)]`) are not checked.
pub fn input_output_outside_the_edge(path: &str, text: &str) -> Vec<Finding> {
    let is_core = CORE_SOURCE_FOLDERS
        .iter()
        .any(|folder| path.starts_with(folder));
    if !is_core
        || !path.ends_with(".rs")
        || path.ends_with("/main.rs")
        || EDGE_MODULES.contains(&path)
    {
        return Vec::new();
    }
    let mut findings = Vec::new();
    for (index, line) in text.lines().enumerate() {
        let code = line.trim_start();
        if code.starts_with("#[cfg(test)]") {
            break;
        }
        if code.starts_with("//") {
            continue;
        }
        if let Some(call) = INPUT_OUTPUT_CALLS.iter().find(|call| code.contains(**call)) {
            findings.push(Finding {
                path: path.to_owned(),
                line: index + 1,
                message: format!(
                    "`{call}` in a core crate: I/O belongs at the edge (a binary, the CLI, or a \
                     module listed in EDGE_MODULES); pass the data in instead"
                ),
            });
        }
    }
    findings
}

/// One finding per occurrence of a [`BUILD_HISTORY_PHRASES`] phrase in `text`.
pub fn build_history_words(path: &str, text: &str) -> Vec<Finding> {
    let words = words_of(text);
    let phrases: Vec<Vec<&str>> = BUILD_HISTORY_PHRASES
        .iter()
        .map(|phrase| phrase.split(' ').collect())
        .collect();
    let mut findings = Vec::new();
    for start in 0..words.len() {
        for phrase in &phrases {
            if let Some(matched) = phrase_at(&words, start, phrase) {
                findings.push(Finding {
                    path: path.to_owned(),
                    line: words[start].line,
                    message: format!(
                        "`{matched}` speaks of how the project was built; say what the thing is"
                    ),
                });
            }
        }
    }
    findings
}

/// A finding when a `.rs` file does not start with a `//!` line saying what the module owns.
pub fn module_header(path: &str, text: &str) -> Option<Finding> {
    (path.ends_with(".rs") && !text.starts_with("//!")).then(|| Finding {
        path: path.to_owned(),
        line: 1,
        message: "a Rust module starts with `//!` saying what it owns and which invariant it \
                  keeps"
            .to_owned(),
    })
}

/// A finding when a source file is longer than [`MAX_SOURCE_LINES`] and not in [`LONG_FILES`].
pub fn file_length(path: &str, text: &str) -> Option<Finding> {
    let n_lines = text.lines().count();
    let allowed = LONG_FILES.iter().any(|long_file| long_file.path == path);
    (is_source_file(path) && n_lines > MAX_SOURCE_LINES && !allowed).then(|| Finding {
        path: path.to_owned(),
        line: MAX_SOURCE_LINES + 1,
        message: format!(
            "{n_lines} lines, over the limit of {MAX_SOURCE_LINES}: split the file, or list it \
             in LONG_FILES (crates/tidy/src/lib.rs) with a reason"
        ),
    })
}

/// One finding per `[profile.<name>.package.<package>]` table of the workspace manifest
/// `manifest` (at `path`) whose package is not in the lock file `lock`: cargo only warns about
/// such an override, so a renamed or dropped dependency would silently lose its optimisation
/// level. The wildcard `"*"` matches any package.
pub fn unknown_profile_packages(path: &str, manifest: &str, lock: &str) -> Vec<Finding> {
    let locked: Vec<&str> = lock
        .lines()
        .filter_map(|line| line.strip_prefix("name = \""))
        .filter_map(|rest| rest.strip_suffix('"'))
        .collect();
    manifest
        .lines()
        .enumerate()
        .filter_map(|(index, line)| {
            let table = line.trim().strip_prefix("[profile.")?.strip_suffix(']')?;
            let (_, package) = table.split_once(".package.")?;
            let package = package.trim_matches('"');
            (package != "*" && !locked.contains(&package)).then(|| Finding {
                path: path.to_owned(),
                line: index + 1,
                message: format!(
                    "the profile override names `{package}`, which is not a package of the \
                     build (Cargo.lock); remove it or correct the name"
                ),
            })
        })
        .collect()
}

/// Findings for [`LONG_FILES`] entries that no longer name a long source file. `line_count`
/// gives a tracked file's number of lines, or `None` when the repository has no such file.
pub fn stale_long_files(line_count: impl Fn(&str) -> Option<usize>) -> Vec<Finding> {
    LONG_FILES
        .iter()
        .filter_map(|long_file| {
            let message = match line_count(long_file.path) {
                None => "is listed in LONG_FILES but does not exist: remove its entry".to_owned(),
                Some(n_lines) if n_lines <= MAX_SOURCE_LINES => format!(
                    "is listed in LONG_FILES but has {n_lines} lines, within the limit: remove \
                     its entry"
                ),
                Some(_) => return None,
            };
            Some(Finding {
                path: long_file.path.to_owned(),
                line: 1,
                message,
            })
        })
        .collect()
}

/// A run of ASCII letters and digits, with the line it is on and the characters between it and
/// the previous word.
struct Word<'text> {
    text: &'text str,
    line: usize,
    gap_before: &'text str,
}

/// The words of `text`: maximal runs of ASCII letters and digits. Everything else, `_`
/// included, separates words.
fn words_of(text: &str) -> Vec<Word<'_>> {
    let mut words = Vec::new();
    let mut line = 1;
    let mut gap_start = 0;
    let mut word_start = None;
    for (index, character) in text.char_indices() {
        if character.is_ascii_alphanumeric() {
            if word_start.is_none() {
                word_start = Some(index);
            }
            continue;
        }
        if let Some(start) = word_start.take() {
            words.push(Word {
                text: &text[start..index],
                line,
                gap_before: &text[gap_start..start],
            });
            gap_start = index;
        }
        if character == '\n' {
            line += 1;
        }
    }
    if let Some(start) = word_start {
        words.push(Word {
            text: &text[start..],
            line,
            gap_before: &text[gap_start..start],
        });
    }
    words
}

/// The text of `phrase` as it occurs at `words[start..]`, if it does.
fn phrase_at(words: &[Word<'_>], start: usize, phrase: &[&str]) -> Option<String> {
    if words[start].text.len() != phrase[0].len() {
        return None;
    }
    let mut matched = String::new();
    for (offset, phrase_word) in phrase.iter().enumerate() {
        let word = words.get(start + offset)?;
        let word_matches = if *phrase_word == "#" {
            word.text.bytes().all(|byte| byte.is_ascii_digit())
        } else {
            word.text.eq_ignore_ascii_case(phrase_word)
        };
        let joined = offset == 0
            || word
                .gap_before
                .chars()
                .all(|character| character.is_whitespace() || "_-#/!*".contains(character));
        if !word_matches || !joined {
            return None;
        }
        if offset > 0 {
            matched.push(' ');
        }
        matched.push_str(&word.text.to_ascii_lowercase());
    }
    Some(matched)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lines_flagged(text: &str) -> Vec<usize> {
        build_history_words("sample.md", text)
            .iter()
            .map(|finding| finding.line)
            .collect()
    }

    #[test]
    fn words_about_how_the_project_was_built_are_rejected_at_their_line() {
        let sample = format!(
            "A clean first line.\nMeasured in this {}'s run.\nThe goal of ({} 3) is met.\n",
            concat!("ses", "sion"),
            concat!("Iss", "ue")
        );
        assert_eq!(lines_flagged(&sample), vec![2, 3]);
        let finding = &build_history_words("docs/sample.md", &sample)[0];
        assert_eq!(finding.path, "docs/sample.md");
        assert!(finding.to_string().starts_with("docs/sample.md:2: `"));
    }

    #[test]
    fn a_phrase_broken_across_lines_or_in_an_identifier_is_rejected() {
        let across_lines = format!("the PDF ({}\n7) writes", concat!("iss", "ue"));
        assert_eq!(lines_flagged(&across_lines), vec![1]);
        let across_comment_lines = format!("/// the PDF ({}\n/// 7) writes", concat!("iss", "ue"));
        assert_eq!(lines_flagged(&across_comment_lines), vec![1]);
        let identifier = format!("fn {}_4_guard() {{}}", concat!("suite_", "item"));
        assert_eq!(lines_flagged(&identifier), vec![1]);
        let spaced = format!("numbers of the {} (quiet)", concat!("Previous  ", "Run"));
        assert_eq!(lines_flagged(&spaced), vec![1]);
    }

    #[test]
    fn ordinary_words_near_the_phrases_are_accepted() {
        let sample = "The previous site stays in place; the parser issues a warning.\n\
                      A sessionless server, the leading issue of numbers, run 3 times.\n\
                      The previous, run-time value; issue: 3 cases.";
        assert_eq!(lines_flagged(sample), Vec::<usize>::new());
    }

    #[test]
    fn the_phrase_list_does_not_flag_its_own_definition() {
        let this_file = include_str!("lib.rs");
        assert_eq!(build_history_words("crates/tidy/src/lib.rs", this_file), []);
    }

    #[test]
    fn a_rust_module_without_a_header_is_rejected() {
        let finding = module_header("crates/x/src/y.rs", "use std::fmt;\n").unwrap();
        assert_eq!(finding.line, 1);
        assert!(module_header("crates/x/src/y.rs", "//! Owns y.\n").is_none());
        assert!(module_header("book/y.md", "# Title\n").is_none());
    }

    #[test]
    fn a_long_source_file_is_rejected_unless_listed() {
        let long_text = "let x = 1;\n".repeat(MAX_SOURCE_LINES + 1);
        let finding = file_length("crates/x/src/y.rs", &long_text).unwrap();
        assert_eq!(finding.line, MAX_SOURCE_LINES + 1);
        assert!(finding.message.starts_with("1001 lines"));
        assert!(file_length("crates/poly/src/modular.rs", &long_text).is_none());
        let limit_text = "let x = 1;\n".repeat(MAX_SOURCE_LINES);
        assert!(file_length("crates/x/src/y.rs", &limit_text).is_none());
        assert!(file_length("book/long.md", &long_text).is_none());
    }

    #[test]
    fn a_stale_long_file_entry_is_rejected() {
        let findings = stale_long_files(|path| {
            (path != "crates/poly/src/gcd.rs").then_some(MAX_SOURCE_LINES + 1)
        });
        assert_eq!(findings.len(), 1);
        assert_eq!(findings[0].path, "crates/poly/src/gcd.rs");
        assert_eq!(
            stale_long_files(|_| Some(MAX_SOURCE_LINES)).len(),
            LONG_FILES.len()
        );
    }

    #[test]
    fn a_profile_override_for_a_package_outside_the_lock_file_is_rejected() {
        let lock = "[[package]]\nname = \"typst-library\"\nversion = \"0.15.1\"\n";
        let manifest = "[profile.release]\nopt-level = 1\n\n[profile.release.package.typst-library]\nopt-level = 3\n\n[profile.release.package.\"typst-libary\"]\nopt-level = 3\n\n[profile.dev.package.\"*\"]\nopt-level = 2\n";
        let findings = unknown_profile_packages("Cargo.toml", manifest, lock);
        assert_eq!(
            findings
                .iter()
                .map(|finding| finding.line)
                .collect::<Vec<_>>(),
            vec![7]
        );
        assert!(findings[0].message.contains("`typst-libary`"));
    }

    #[test]
    fn input_output_in_a_core_module_is_rejected_outside_the_edge() {
        let text = "//! Owns x.\n// std::fs in a comment is fine.\nlet bytes = std::fs::read(path)?;\n#[cfg(test)]\nmod tests { fn f() { std::fs::read(\"x\"); } }\n";
        let findings = input_output_outside_the_edge("crates/cas/src/x.rs", text);
        assert_eq!(
            findings
                .iter()
                .map(|finding| finding.line)
                .collect::<Vec<_>>(),
            vec![3]
        );
        assert!(findings[0].message.contains("`std::fs`"));
        assert!(input_output_outside_the_edge("crates/pdf/src/disk.rs", text).is_empty());
        assert!(input_output_outside_the_edge("crates/pdf/src/main.rs", text).is_empty());
        assert!(input_output_outside_the_edge("crates/cli/src/build.rs", text).is_empty());
        assert!(input_output_outside_the_edge("crates/cas/tests/x.rs", text).is_empty());
    }

    #[test]
    fn check_file_combines_every_rule() {
        let sample = format!("fn main() {{}} // {}\n", concat!("ses", "sion"));
        let findings = check_file("crates/x/src/main.rs", &sample);
        assert_eq!(findings.len(), 2, "{findings:?}");
        assert!(check_file("Cargo.lock", &sample).is_empty());
    }
}
