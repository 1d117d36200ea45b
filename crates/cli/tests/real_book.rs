//! The repository's own book builds: every chapter compiles, runs and passes its self-checks,
//! and the site lands in `target/book/html/`.

use std::path::Path;
use std::process::Command;

#[test]
fn the_lab_book_builds_and_passes_its_self_checks() {
    let repository = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .unwrap();
    let output = Command::new(env!("CARGO_BIN_EXE_symlab"))
        .arg("build")
        .arg("--book")
        .arg(&repository)
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "the book failed to build:\n{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let index = repository.join("target/book/html/index.html");
    assert!(index.is_file(), "{} exists", index.display());
    let summary = std::fs::read_to_string(repository.join("book/SUMMARY.md")).unwrap();
    for line in summary.lines() {
        let Some(start) = line.find("](") else {
            continue;
        };
        let chapter = &line[start + 2..line.rfind(')').unwrap()];
        let page = repository
            .join("target/book/html")
            .join(Path::new(chapter).with_extension("html"));
        assert!(page.is_file(), "the chapter {chapter} has a page");
    }
}
