//! End-to-end tests: the `symlab` binary builds the fixture book in `tests/fixture-book`.
//!
//! Each test copies the fixture to a temporary directory, points it at this repository's
//! engine crate and at the chapter build directory of the repository's own book (so the
//! engine is compiled once for every book), and runs the real binary. What ran and what came from the cache is read from
//! `target/symlab/last-build.json`, never inferred from timing.

mod support;

use std::path::{Path, PathBuf};

use support::{FixtureBook, assert_success, files_below, stderr};

#[test]
fn blocks_share_state_and_their_outputs_replace_them() {
    let book = FixtureBook::copy();
    assert_success(&book.symlab("build"));
    let page = book.page("shared-state.html");
    assert!(
        page.contains("let first_value = 40;"),
        "the visible code is shown"
    );
    assert!(
        !page.contains("hidden_offset = 2"),
        "hidden lines are not shown"
    );
    assert!(
        page.contains("<mn>42</mn>"),
        "show! of a value computed from a hidden line:\n{page}"
    );
    assert!(
        page.contains("plain output: answer = 42"),
        "println! output is kept"
    );
    assert!(page.contains("The answer is"), "md! prose is rendered");
    assert!(page.contains("<mfrac>"), "author math is MathML");
    assert!(
        !page.contains("$x_{1}"),
        "no raw LaTeX is left in the outputs"
    );

    let options = book.page("options.html");
    assert!(
        !options.contains("secret_line_of_code = 7"),
        "a `hide` block shows no code"
    );
    assert!(
        options.contains("hidden block output"),
        "a `hide` block shows its outputs"
    );
    assert!(
        options.contains("a no_run block is compiled but never run"),
        "a `no_run` block is shown"
    );
    assert!(
        options.contains("invalid digit found in string"),
        "the error of an `expect_error` block is its output"
    );
    assert!(
        !options.contains("<script>alert(1)</script>"),
        "text from a block is escaped"
    );
    assert!(options.contains("&lt;script&gt;alert(1)&lt;/script&gt;"));
    assert!(options.contains("text with &lt;b&gt;markup&lt;/b&gt;"));
    assert!(
        options.contains("<figure class=\"symlab-figure\"><svg"),
        "a plot is an inline SVG figure"
    );
    assert!(options.contains("a parabola"));
    let script_tags = |page: &str| page.matches("<script").count();
    assert_eq!(
        script_tags(&options),
        script_tags(&book.page("prose-only.html")),
        "a symbol named <script> adds no script tag: the page has only mdBook's own"
    );
    assert!(
        options.contains("<mo>&lt;</mo>"),
        "the symbol's angle brackets are escaped in the formula"
    );
    assert!(
        book.page("prose-only.html").contains("<math"),
        "math in a chapter without blocks"
    );
}

#[test]
fn the_site_loads_nothing_from_the_network() {
    let book = FixtureBook::copy();
    assert_success(&book.symlab("build"));
    let mut checked = 0;
    let site = book.root().join("target/book/html");
    for relative in files_below(&site) {
        let path = site.join(relative);
        let extension = path
            .extension()
            .and_then(|extension| extension.to_str())
            .unwrap_or_default();
        if !["html", "css", "js"].contains(&extension) {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap().replace(' ', "");
        for pattern in [
            "src=\"http",
            "src='http",
            "url(http",
            "url(\"http",
            "url('http",
            "@importurl",
            "<linkrel=\"stylesheet\"href=\"http",
        ] {
            assert!(
                !text.contains(pattern),
                "{} loads from the network: {pattern}",
                path.display()
            );
        }
        checked += 1;
    }
    assert!(
        checked > 5,
        "the site has pages, styles and scripts to check"
    );
}

#[test]
fn an_unchanged_book_is_served_from_the_cache_and_an_edit_reruns_one_chapter() {
    let book = FixtureBook::copy();
    assert_success(&book.symlab("build"));
    let first = book.statuses();
    assert!(first.iter().any(|(_, status)| status == "ran"), "{first:?}");

    assert_success(&book.symlab("build"));
    let second = book.statuses();
    assert!(
        second
            .iter()
            .all(|(_, status)| status == "cached" || status == "no_blocks"),
        "nothing runs the second time: {second:?}"
    );

    let options = std::fs::read_to_string(book.root().join("book/options.md")).unwrap();
    book.write_chapter(
        "options.md",
        &options.replace(
            "let secret_line_of_code = 7;",
            "let secret_line_of_code = 8;",
        ),
    );
    assert_success(&book.symlab("build"));
    let third = book.statuses();
    let status_of = |name: &str| {
        third
            .iter()
            .find(|(chapter, _)| chapter.ends_with(name))
            .unwrap()
            .1
            .clone()
    };
    assert_eq!(status_of("options.md"), "ran");
    assert_eq!(status_of("shared-state.md"), "cached");
}

#[test]
fn a_compile_error_points_at_the_markdown_line_and_column() {
    let book = FixtureBook::copy();
    book.write_chapter(
        "broken.md",
        "# Broken\n\n```rust,symlab\nlet a = 1;\nlet b = a + missing_value;\n```\n",
    );
    book.add_to_summary("[Broken](broken.md)");
    let output = book.symlab("build");
    assert!(!output.status.success());
    let message = stderr(&output);
    assert!(message.contains("book/broken.md:5:13"), "{message}");
    assert!(
        message.contains("let b = a + missing_value;"),
        "the Markdown line is shown: {message}"
    );
    assert!(
        message.contains("cannot find value `missing_value`"),
        "{message}"
    );
    assert!(
        !message.contains("main.rs"),
        "no generated path is mentioned: {message}"
    );
}

#[test]
fn a_panic_and_a_failed_self_check_name_chapter_block_and_line() {
    let book = FixtureBook::copy();
    book.write_chapter("panics.md", "# Panics\n\n```rust,symlab\nlet a = 1;\n```\n\n```rust,symlab\nlet values: Vec<i32> = Vec::new();\nlet first = values[0];\n```\n");
    book.write_chapter("asserts.md", "# Asserts\n\n```rust,symlab\nlet total = 2 + 2;\nassert_eq!(total, 5, \"arithmetic\");\n```\n");
    book.add_to_summary("[Panics](panics.md)");
    book.add_to_summary("[Asserts](asserts.md)");
    let output = book.symlab("build");
    assert!(!output.status.success());
    let message = stderr(&output);
    assert!(
        message.contains("book/panics.md: block 2 (line 7): panicked at book/panics.md:9:"),
        "{message}"
    );
    assert!(message.contains("index out of bounds"), "{message}");
    assert!(
        message
            .contains("book/asserts.md: block 1 (line 3): self-check failed at book/asserts.md:5:"),
        "{message}"
    );
    assert!(message.contains("arithmetic"), "{message}");
}

#[test]
fn a_block_that_never_ends_is_stopped_at_the_time_limit() {
    let book = FixtureBook::copy();
    let manifest = std::fs::read_to_string(book.root().join("book.toml")).unwrap();
    std::fs::write(
        book.root().join("book.toml"),
        manifest.replace(
            "[preprocessor.symlab]",
            "[preprocessor.symlab]\ntimeout = 2",
        ),
    )
    .unwrap();
    book.write_chapter("forever.md", "# Forever\n\n```rust,symlab\nlet a = 1;\n```\n\n```rust,symlab\nloop { std::thread::sleep(std::time::Duration::from_millis(50)); }\n```\n");
    book.add_to_summary("[Forever](forever.md)");
    let output = book.symlab("build");
    assert!(!output.status.success());
    let message = stderr(&output);
    assert!(
        message.contains(
            "book/forever.md: block 2 (line 7): still running after the time limit of 2 s"
        ),
        "{message}"
    );
}

#[test]
fn a_failed_build_leaves_the_previous_site_in_place() {
    let book = FixtureBook::copy();
    assert_success(&book.symlab("build"));
    let before = book.page("shared-state.html");
    book.write_chapter(
        "shared-state.md",
        "# Shared state\n\n```rust,symlab\nassert!(false, \"broken on purpose\");\n```\n",
    );
    let output = book.symlab("build");
    assert!(!output.status.success());
    assert!(stderr(&output).contains("broken on purpose"));
    assert_eq!(
        book.page("shared-state.html"),
        before,
        "the old page is still there, unchanged"
    );
}

#[test]
fn bad_block_options_and_exits_are_reported() {
    let book = FixtureBook::copy();
    book.write_chapter(
        "typo.md",
        "# Typo\n\nText.\n\n```rust,symlab,hidden\nlet a = 1;\n```\n",
    );
    book.write_chapter(
        "exits.md",
        "# Exits\n\n```rust,symlab\nstd::process::exit(3);\n```\n",
    );
    book.add_to_summary("[Typo](typo.md)");
    book.add_to_summary("[Exits](exits.md)");
    let output = book.symlab("build");
    assert!(!output.status.success());
    let message = stderr(&output);
    assert!(
        message.contains("book/typo.md:5: unknown block option `hidden`"),
        "{message}"
    );
    assert!(
        message.contains(
            "book/exits.md: block 1 (line 3): the chapter program ended early (exit code 3)"
        ),
        "{message}"
    );
}

#[test]
fn a_block_that_exhausts_memory_is_stopped_by_the_limit() {
    let book = FixtureBook::copy();
    let manifest = std::fs::read_to_string(book.root().join("book.toml")).unwrap();
    std::fs::write(
        book.root().join("book.toml"),
        manifest.replace(
            "[preprocessor.symlab]",
            "[preprocessor.symlab]\nmemory-limit = 512",
        ),
    )
    .unwrap();
    book.write_chapter("hungry.md", "# Hungry\n\n```rust,symlab\nlet mut blocks = Vec::new();\nloop { blocks.push(vec![1u8; 64 << 20]); }\n```\n");
    book.add_to_summary("[Hungry](hungry.md)");
    let output = book.symlab("build");
    assert!(!output.status.success());
    let message = stderr(&output);
    assert!(message.contains("book/hungry.md: block 1 (line 3): ran out of memory: the chapter program may use at most 512 MiB"), "{message}");
}

#[test]
fn two_builds_of_the_same_sources_give_identical_sites() {
    let book = FixtureBook::copy();
    assert_success(&book.symlab("build"));
    let first = site_digest(&book.root().join("target/book/html"));
    std::fs::remove_dir_all(book.root().join("target/symlab/cache")).unwrap();
    assert_success(&book.symlab("build"));
    let second = site_digest(&book.root().join("target/book/html"));
    assert!(
        book.statuses().iter().any(|(_, status)| status == "ran"),
        "the second build really ran the blocks again"
    );
    assert_eq!(first, second, "every file of the site is byte-identical");
}

/// Every file below `directory` with its contents, in a stable order.
fn site_digest(directory: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    files_below(directory)
        .into_iter()
        .map(|relative| {
            let contents = std::fs::read(directory.join(&relative)).unwrap();
            (relative, contents)
        })
        .collect()
}

#[test]
fn symlab_test_runs_the_self_checks_without_rendering() {
    let book = FixtureBook::copy();
    let output = book.symlab("test");
    assert_success(&output);
    assert!(String::from_utf8_lossy(&output.stdout).contains("ran and passed their self-checks"));
    assert!(
        !book.root().join("target/book/html").exists(),
        "test renders nothing"
    );
}
