//! The `mdbook-symlab` binary speaks mdBook's preprocessor protocol: `supports <renderer>`
//! answers by exit code, and a `[context, book]` JSON pair on standard input comes back as the
//! processed book on standard output. This is what a stock `mdbook build` does with it.
//!
//! The test pipes the book through the binary as mdBook would, instead of running a stock
//! `mdbook build`: mdBook is not installed in CI, since its release build would cost more than
//! this test needs.

use std::io::Write;
use std::path::Path;
use std::process::{Command, Stdio};

use mdbook_preprocessor::PreprocessorContext;
use mdbook_preprocessor::book::{Book, BookItem, Chapter};
use mdbook_preprocessor::config::Config;

fn binary() -> Command {
    Command::new(env!("CARGO_BIN_EXE_mdbook-symlab"))
}

#[test]
fn supports_answers_by_exit_code() {
    for renderer in ["html", "pdf", "test"] {
        assert!(
            binary()
                .args(["supports", renderer])
                .status()
                .unwrap()
                .success(),
            "{renderer}"
        );
    }
    assert!(
        !binary()
            .args(["supports", "epub"])
            .status()
            .unwrap()
            .success()
    );
}

#[test]
fn a_book_piped_through_the_binary_comes_back_with_outputs() {
    let root = tempfile::tempdir().unwrap();
    let repository = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .unwrap();
    std::fs::copy(
        repository.join("Cargo.lock"),
        root.path().join("Cargo.lock"),
    )
    .unwrap();
    let mut config = Config::default();
    config
        .set(
            "preprocessor.symlab.engine",
            repository.join("crates/symlab").display().to_string(),
        )
        .unwrap();
    config
        .set(
            "preprocessor.symlab.build-dir",
            repository
                .join("target/symlab-protocol-build")
                .display()
                .to_string(),
        )
        .unwrap();
    let context = PreprocessorContext::new(root.path().to_path_buf(), config, "html".to_string());
    let mut book = Book::new();
    let content = "# Piped\n\n```rust,symlab\nlet value = 6 * 7;\nshow!(\"value\", value);\n```\n";
    book.push_item(BookItem::Chapter(Chapter::new(
        "Piped",
        content.to_string(),
        "piped.md",
        Vec::new(),
    )));
    let input = serde_json::to_string(&(&context, &book)).unwrap();

    let mut child = binary()
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child
        .stdin
        .take()
        .unwrap()
        .write_all(input.as_bytes())
        .unwrap();
    let output = child.wait_with_output().unwrap();
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let processed: Book = serde_json::from_slice(&output.stdout).unwrap();
    let chapter = processed.chapters().next().unwrap();
    assert!(
        chapter.content.contains("<mn>42</mn>"),
        "{}",
        chapter.content
    );
    assert!(
        chapter
            .content
            .contains("```rust,noplayground\nlet value = 6 * 7;"),
        "{}",
        chapter.content
    );
}
