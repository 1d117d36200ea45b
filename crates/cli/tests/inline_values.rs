//! End-to-end tests of inline values: a `{{ expr }}` in a chapter's prose is replaced by the
//! value the chapter program computed, in the HTML site and in the PDF, and every way one can
//! go wrong is an error at its line.

mod support;

use std::process::Command;

use support::{FixtureBook, assert_failure, assert_success, one_build_at_a_time};

/// A chapter whose prose shows a formatted number, an exact engine value and text, next to
/// a `{{` in inline code and an escaped one that stay as they are.
const CHAPTER: &str = "# Inline values\n\n```rust,symlab\nlet kappa = 3.3612_f64;\nlet half = rat(1, 2) + sym(\"q\");\nlet unit = \"metres per second\";\n```\n\nThe condition number is {{ kappa:.2 }}, the sum {{ half }} and the unit {{ unit }}; `{{ kappa }}` stays code and \\{{ stays braces.\n";

fn book_with(name: &str, chapter: &str) -> FixtureBook {
    let book = FixtureBook::copy();
    book.write_chapter(name, chapter);
    book.add_to_summary(&format!("[Inline]({name})"));
    book
}

fn pdf_text(book: &FixtureBook) -> String {
    let pdf = book.root().join("target/book/pdf/symlab-fixture.pdf");
    let output = Command::new("pdftotext")
        .arg(&pdf)
        .arg("-")
        .output()
        .expect("pdftotext runs (Debian's poppler-utils)");
    assert!(output.status.success());
    String::from_utf8(output.stdout).unwrap()
}

#[test]
fn an_inline_value_shows_the_computed_value_in_html_and_pdf_and_an_edit_reruns_the_chapter() {
    let book = book_with("inline.md", CHAPTER);
    assert_success(&book.symlab("build"));
    let page = book.page("inline.html");
    assert!(
        page.contains("The condition number is <math"),
        "the number is inline math: {page}"
    );
    // 3.3612 to two decimals, as `format!("{:.2}")` gives it.
    assert!(page.contains("<mn>3.36</mn>"), "{page}");
    assert!(
        page.contains("<mfrac>"),
        "the exact 1/2 from the engine's printer: {page}"
    );
    assert!(page.contains("the unit metres per second;"), "{page}");
    assert!(page.contains("<code>{{ kappa }}</code>"), "{page}");
    assert!(page.contains("and {{ stays braces."), "{page}");
    assert!(!page.contains("{{ kappa:.2 }}"), "{page}");

    let text = pdf_text(&book);
    assert!(text.contains("3.36"), "{text}");
    assert!(text.contains("metres per second"), "{text}");
    assert!(!text.contains("kappa:.2"), "{text}");

    book.write_chapter("inline.md", &CHAPTER.replace("kappa:.2", "kappa:.3"));
    assert_success(&book.symlab("build"));
    assert_eq!(
        book.status_of("inline.md"),
        "ran",
        "a changed inline value is a changed chapter"
    );
    assert!(book.page("inline.html").contains("<mn>3.361</mn>"));
    assert_eq!(book.status_of("shared-state.md"), "cached");
}

#[test]
fn an_unknown_name_in_an_inline_value_is_a_compile_error_at_its_prose_line_and_column() {
    let book = book_with(
        "inline.md",
        "# Inline\n\n```rust,symlab\nlet a = 1;\n```\n\nThe value is {{ a + missing_value }}.\n",
    );
    let message = assert_failure(&book.symlab("build"));
    // Line 7, `missing_value` starting at character 21 (1-based).
    assert!(message.contains("book/inline.md:7:21"), "{message}");
    assert!(
        message.contains("cannot find value `missing_value`"),
        "{message}"
    );
    assert!(
        message.contains("The value is {{ a + missing_value }}."),
        "the prose line is shown: {message}"
    );
    assert!(!message.contains("main.rs"), "{message}");
}

#[test]
fn an_inline_value_that_fails_at_run_time_or_stands_before_any_block_is_an_error_at_its_line() {
    let book = book_with(
        "inline.md",
        "# Inline\n\n```rust,symlab\nlet text = \"x\";\n```\n\nParsed: {{ text.parse::<i32>()? }}.\n",
    );
    let message = assert_failure(&book.symlab("build"));
    assert!(
        message.contains(
            "the inline value `{{ text.parse::<i32>()? }}` at book/inline.md:7:9 failed: invalid digit"
        ),
        "{message}"
    );

    let book = book_with(
        "early.md",
        "# Early\n\nToo early: {{ a }}.\n\n```rust,symlab\nlet a = 1;\n```\n",
    );
    let message = assert_failure(&book.symlab("build"));
    assert!(
        message.contains(
            "book/early.md:3: the inline value `{{ a }}` stands before the chapter's first block"
        ),
        "{message}"
    );
}

#[test]
fn the_handout_refuses_task_text_that_would_show_a_solution_value() {
    let chapter = "# Task\n\n```rust,symlab\nlet given = 2;\n```\n\n```rust,symlab,solution\nlet answer = given * 21;\n```\n\n\
                   The given value is {{ given }}.\n\n::: solution\nThe answer is {{ answer }}.\n:::\n";
    let book = book_with("task.md", chapter);
    assert_success(&book.symlab("build"));
    let full = book.page("task.html");
    assert!(
        full.contains("<mn>42</mn>"),
        "the full book shows the answer: {full}"
    );
    let handout = || {
        let _guard = one_build_at_a_time();
        book.command("build").arg("--handout").output().unwrap()
    };
    assert_success(&handout());
    let page =
        std::fs::read_to_string(book.root().join("target/book/handout/html/task.html")).unwrap();
    assert!(page.contains("The given value is <math"), "{page}");
    assert!(
        !page.contains("<mn>42</mn>") && !page.contains("The answer is"),
        "the section's inline value went with it: {page}"
    );

    book.write_chapter(
        "task.md",
        &format!("{chapter}\nIt leaks {{{{ answer }}}}.\n"),
    );
    let message = assert_failure(&handout());
    assert!(
        message.contains(
            "book/task.md:17: the inline value `{{ answer }}` in the task text names `answer`"
        ),
        "{message}"
    );
}
