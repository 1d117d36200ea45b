//! Bad input at book level: each case is built with the real `symlab` binary on a copy of the
//! fixture book, and the test asserts the message the author sees.
//!
//! Chapters that fail are put into one book and built once (the preprocessor reports every
//! failing chapter of a build, each with its file, block and line), and so are the unusual
//! chapters that must build; the configuration errors stop before anything is compiled.

mod support;

use support::{FixtureBook, assert_failure, assert_success};

#[test]
fn configuration_errors_name_the_key_and_what_to_write() {
    let cases = [
        (
            "timeout = \"soon\"",
            "book.toml, [preprocessor.symlab]: `timeout = \"soon\"`: give the time limit in whole seconds, e.g. `timeout = 120`",
        ),
        (
            "timout = 5",
            "book.toml, [preprocessor.symlab]: unknown key `timout`; symlab reads `timeout`, `memory-limit`, `engine`, `jobs`, `build-dir` and `handout`",
        ),
        (
            "memory-limit = -1",
            "`memory-limit = -1`: give the limit in MiB as a whole number",
        ),
        ("jobs = 0", "`jobs = 0`: give a whole number of at least 1"),
        (
            "timeout = 0",
            "`timeout = 0`: give the time limit in whole seconds",
        ),
    ];
    for (setting, expected) in cases {
        let book = FixtureBook::copy();
        book.add_settings(setting);
        let message = assert_failure(&book.symlab("build"));
        assert!(message.contains(expected), "{setting}: {message}");
        assert!(
            !book.root().join("target/symlab/chapters").exists(),
            "{setting}: nothing was generated"
        );
    }
}

#[test]
fn a_book_toml_that_is_not_toml_is_reported_with_its_path() {
    let book = FixtureBook::copy();
    std::fs::write(
        book.root().join("book.toml"),
        "[book\ntitle = \"unclosed table header\"\n",
    )
    .unwrap();
    let message = assert_failure(&book.symlab("build"));
    let manifest = book.root().join("book.toml");
    assert!(
        message.contains(&format!("reading {}", manifest.display())),
        "{message}"
    );
    // toml's own message says what is wrong, with the line.
    assert!(message.contains("line 1"), "{message}");
}

#[test]
fn mathjax_from_a_cdn_is_refused() {
    let book = FixtureBook::copy();
    let path = book.root().join("book.toml");
    let manifest = std::fs::read_to_string(&path).unwrap();
    std::fs::write(
        &path,
        manifest.replace("[output.html]\n", "[output.html]\nmathjax-support = true\n"),
    )
    .unwrap();
    let message = assert_failure(&book.symlab("build"));
    assert!(
        message.contains("`mathjax-support = true` in [output.html] would load MathJax from a CDN"),
        "{message}"
    );
}

#[test]
fn a_missing_chapter_file_is_an_error_and_is_not_created() {
    let book = FixtureBook::copy();
    book.add_to_summary("[Gone](gone.md)");
    let message = assert_failure(&book.symlab("build"));
    assert!(
        message.contains("every chapter listed in SUMMARY.md must exist"),
        "{message}"
    );
    assert!(message.contains("gone.md"), "{message}");
    assert!(
        !book.root().join("book/gone.md").exists(),
        "symlab does not create the missing file (stock mdBook would, silently)"
    );
    assert!(!book.site().exists(), "no site from a failed build");
}

#[test]
fn every_failing_chapter_is_reported_with_its_block_and_line() {
    let book = FixtureBook::copy();
    // Short enough for the never-ending block; the blocks that need longer say so.
    book.add_settings("timeout = 4\nmemory-limit = 512");
    let chapters = [
        (
            "typo.md",
            "# Typo\n\n```rust,symlab,hidden\nlet a = 1;\n```\n".to_string(),
        ),
        (
            "unclosed.md",
            "# Unclosed\n\nText.\n\n```rust,symlab\nlet a = 1;\n\nMore text that the block swallows.\n"
                .to_string(),
        ),
        (
            "forever.md",
            "# Forever\n\n```rust,symlab\nloop { std::thread::sleep(std::time::Duration::from_millis(50)); }\n```\n"
                .to_string(),
        ),
        (
            "hungry.md",
            "# Hungry\n\n```rust,symlab,timeout=120\nlet mut blocks = Vec::new();\nloop { blocks.push(vec![1u8; 64 << 20]); }\n```\n"
                .to_string(),
        ),
        (
            "exits.md",
            "# Exits\n\n```rust,symlab\nprintln!(\"before\");\n```\n\n```rust,symlab\nstd::process::exit(0);\n```\n\n```rust,symlab\nlet never = 3;\n```\n"
                .to_string(),
        ),
        (
            "flood.md",
            "# Flood\n\n```rust,symlab,timeout=300\nlet line = \"y\".repeat(1 << 20);\nfor _ in 0..80 { println!(\"{line}\"); }\n```\n"
                .to_string(),
        ),
        (
            "open-solution.md",
            "# Open\n\nTask.\n\n::: solution\nThe answer, never closed.\n".to_string(),
        ),
        (
            "renumbered.md",
            "# Renumbered\n\n::: solution\n## Result\n:::\n\n## Result\n".to_string(),
        ),
        (
            "crlf-broken.md",
            "# Broken\r\n\r\n```rust,symlab\r\nlet a = 1;\r\nlet b = a + missing_value;\r\n```\r\n"
                .to_string(),
        ),
    ];
    for (name, content) in &chapters {
        book.write_chapter(name, content);
        book.add_to_summary(&format!("[{name}]({name})"));
    }
    let message = assert_failure(&book.symlab("build"));
    let expected = [
        "book/typo.md:3: unknown block option `hidden`; the options are `hide`, `no_run`, `expect_error`, `solution` and `timeout=N`",
        "book/unclosed.md:5: this code block is never closed: add a line ````` after its code",
        "book/forever.md: block 1 (line 3): still running after the time limit of 4 s; raise it with `timeout=N` on the block or `timeout` in [preprocessor.symlab]",
        "book/hungry.md: block 1 (line 3): ran out of memory: the chapter program may use at most 512 MiB (`memory-limit` in [preprocessor.symlab])",
        "book/exits.md: block 2 (line 7): the chapter program ended early (exit code 0) without finishing its blocks; does the block call std::process::exit?",
        "book/flood.md: block 1 (line 3): printed more than 64 MiB; the program was stopped",
        "book/open-solution.md:5: this `::: solution` section is never closed: add a line `:::` after its last paragraph",
        "book/renumbered.md:7: this heading has the text of the heading at line 4 inside a solution section",
        "book/crlf-broken.md:5:13",
    ];
    for line in expected {
        assert!(message.contains(line), "missing `{line}` in:\n{message}");
    }
    assert!(
        message.contains("cannot find value `missing_value`"),
        "{message}"
    );
    assert!(
        message.contains(&format!("{} chapter(s) failed", chapters.len())),
        "{message}"
    );
    assert!(!book.site().exists(), "no site from a failed build");
    // The good chapters of the same build still ran, and their outputs were kept.
    assert_eq!(book.status_of("shared-state.md"), "ran");
    assert_eq!(book.status_of("forever.md"), "failed");
}

/// A line of `length` characters of words.
fn long_line(length: usize) -> String {
    let mut line = String::with_capacity(length + 8);
    while line.len() < length {
        line.push_str("word ");
    }
    line.truncate(length);
    line
}

#[test]
fn unusual_chapters_build() {
    let book = FixtureBook::copy();
    let long_prose = long_line(200_000);
    let long_literal = "a".repeat(100_000);
    let chapters = [
        (
            "noblocks.md",
            "# No blocks\n\nJust prose with math $x^2$ and a plain Rust block:\n\n```rust\nfn not_run() {}\n```\n"
                .to_string(),
        ),
        (
            "crlf.md",
            "# Grüße\r\n\r\nUnicode prose: π ≈ 3.14159, ∀ε > 0.\r\n\r\n```rust,symlab\r\nlet grüße = \"Ωmega ✓\";\r\nprintln!(\"{grüße} 日本語\");\r\n```\r\n\r\nAfter the block.\r\n"
                .to_string(),
        ),
        (
            "long.md",
            format!(
                "# Long lines\n\n{long_prose}\n\n```rust,symlab\nlet long = \"{long_literal}\";\nprintln!(\"the literal has {{}} bytes\", long.len());\n```\n"
            ),
        ),
        (
            "megabytes.md",
            "# Megabytes\n\n```rust,symlab\nlet line = \"z\".repeat(1000);\nfor _ in 0..3000 { println!(\"{line}\"); }\n```\n\n```rust,symlab\nprintln!(\"the next block is not cut\");\n```\n"
                .to_string(),
        ),
        (
            "writes.md",
            "# Writes\n\n```rust,symlab\nstd::fs::write(\"written-by-block.txt\", \"hello\").unwrap();\nprintln!(\"working directory: {}\", std::env::current_dir().unwrap().display());\n```\n"
                .to_string(),
        ),
    ];
    for (name, content) in &chapters {
        book.write_chapter(name, content);
        book.add_to_summary(&format!("[{name}]({name})"));
    }
    assert_success(&book.symlab("build"));

    assert_eq!(book.status_of("noblocks.md"), "no_blocks");
    let noblocks = book.page("noblocks.html");
    assert!(noblocks.contains("Just prose with math"));
    assert!(
        noblocks.contains("fn not_run() {}"),
        "plain Rust stays code"
    );

    let crlf = book.page("crlf.html");
    assert!(crlf.contains("Ωmega ✓ 日本語"), "{crlf}");
    assert!(crlf.contains("π ≈ 3.14159, ∀ε &gt; 0.") || crlf.contains("π ≈ 3.14159, ∀ε > 0."));
    assert!(crlf.contains("After the block."));
    assert!(crlf.contains("let grüße = "), "the code is shown");

    let long = book.page("long.html");
    // Markdown drops the line's trailing space; the rest is intact.
    assert!(
        long.contains(long_prose.trim_end()),
        "the long prose line is intact"
    );
    assert!(long.contains("the literal has 100000 bytes"));

    let megabytes = book.page("megabytes.html");
    assert!(
        megabytes
            .contains("[symlab: output cut here; this block printed more than 64 KiB of text]"),
        "a block's text is cut with a note"
    );
    assert!(
        megabytes.len() < 512 * 1024,
        "3 MB of output became a page of {} bytes",
        megabytes.len()
    );
    assert!(megabytes.contains("the next block is not cut"));

    // A block runs in its chapter crate's directory, so a relative path lands there, not in
    // book/. (A block is the author's own code, like a build script: it may write anywhere
    // the author can; the working directory keeps the ordinary case out of the sources.)
    let working_directory = support::entry_starting_with(
        &book.root().join("target/symlab/chapters"),
        "chapter-writes-",
    )
    .canonicalize()
    .unwrap();
    assert_eq!(
        std::fs::read_to_string(working_directory.join("written-by-block.txt")).unwrap(),
        "hello"
    );
    assert!(!book.root().join("book/written-by-block.txt").exists());
    assert!(!book.root().join("written-by-block.txt").exists());
    assert!(
        book.page("writes.html").contains(&format!(
            "working directory: {}",
            working_directory.display()
        )),
        "{}",
        book.page("writes.html")
    );
}
