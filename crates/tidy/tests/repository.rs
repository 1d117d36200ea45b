//! Every tracked file of the repository passes the hygiene checks of `symlab-tidy`; a failure
//! lists each finding as `path:line: message`.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The repository root: two levels above this crate's manifest.
fn repository_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The tracked files, relative to `root` with `/` separators: `git ls-files`, or, where git or
/// its metadata is missing (an unpacked source archive), every file below `root` outside
/// `target` directories and hidden directories.
fn tracked_files(root: &Path) -> Vec<String> {
    let listed = Command::new("git")
        .args(["ls-files", "-z"])
        .current_dir(root)
        .output();
    match listed {
        Ok(output) if output.status.success() => String::from_utf8(output.stdout)
            .expect("git ls-files prints UTF-8 paths")
            .split('\0')
            .filter(|path| !path.is_empty())
            .map(str::to_owned)
            .collect(),
        _ => {
            let mut files = Vec::new();
            walk(root, "", &mut files);
            files
        }
    }
}

fn walk(directory: &Path, prefix: &str, files: &mut Vec<String>) {
    let entries = std::fs::read_dir(directory)
        .unwrap_or_else(|error| panic!("reading {}: {error}", directory.display()));
    for entry in entries {
        let entry = entry.expect("a directory entry");
        let name = entry.file_name().to_string_lossy().into_owned();
        let relative = format!("{prefix}{name}");
        let file_type = entry.file_type().expect("a file type");
        if file_type.is_dir() {
            if !name.starts_with('.') && !name.starts_with("target") {
                walk(&entry.path(), &format!("{relative}/"), files);
            }
        } else if file_type.is_file() {
            files.push(relative);
        }
    }
}

#[test]
fn every_tracked_file_passes_the_hygiene_checks() {
    let root = repository_root();
    let files = tracked_files(&root);
    assert!(
        files.iter().any(|path| path == "crates/tidy/src/lib.rs"),
        "the file list does not hold this crate, so it is not the repository's: {} files",
        files.len()
    );
    let mut findings = Vec::new();
    let mut line_counts = HashMap::new();
    for path in &files {
        // A tracked file deleted in the working tree, or a binary file, has no text to check.
        let Ok(text) = std::fs::read_to_string(root.join(path)) else {
            continue;
        };
        line_counts.insert(path.clone(), text.lines().count());
        findings.extend(symlab_tidy::check_file(path, &text));
    }
    let read = |path: &str| {
        std::fs::read_to_string(root.join(path))
            .unwrap_or_else(|error| panic!("reading {path}: {error}"))
    };
    findings.extend(symlab_tidy::unknown_profile_packages(
        "Cargo.toml",
        &read("Cargo.toml"),
        &read("Cargo.lock"),
    ));
    findings.extend(symlab_tidy::stale_long_files(|path| {
        line_counts.get(path).copied()
    }));
    let report: Vec<String> = findings.iter().map(ToString::to_string).collect();
    assert!(
        report.is_empty(),
        "{} hygiene findings:\n{}",
        report.len(),
        report.join("\n")
    );
}
