//! Labels and cross-references end to end: a book of two numbered chapters, the second
//! referring to an author's display, a block's formula, a figure and a table of the first,
//! built with the real `symlab` binary into HTML and PDF; then the same book with a reference
//! to a missing label, and its handout, whose task text refers to a solution's figure.

mod support;

use std::path::Path;
use std::process::Command;

use support::{FixtureBook, assert_failure, assert_success};

const MOTION: &str = r#"# Motion

The pendulum swings by
$$\ddot\varphi = -\frac{g}{l}\sin\varphi$$ {#eq-swing}

```rust,symlab
let x = sym("x");
show!("y", x * x, label = "eq-square");
let mut numbers = Table::new(["a", "b"]);
numbers.row([cell(1), cell(2)]);
numbers.caption("Two numbers");
show!(numbers, label = "tbl-numbers");
```

```rust,symlab,solution
show!(Figure::from_svg("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"40\" height=\"20\"><rect width=\"40\" height=\"20\"/></svg>").caption("A box"), label = "fig-box");
```
"#;

const RESULTS: &str = "# Results\n\nBy @eq-swing and @eq-square, see @fig-box and @tbl-numbers. \
                       Mail x@eq-lab.org; \\@eq-swing is no reference.\n";

fn book_with_references() -> FixtureBook {
    let book = FixtureBook::copy();
    book.write_chapter("motion.md", MOTION);
    book.write_chapter("results.md", RESULTS);
    std::fs::write(
        book.root().join("book/SUMMARY.md"),
        "# Summary\n\n- [Motion](motion.md)\n- [Results](results.md)\n",
    )
    .unwrap();
    book
}

fn pdf_text(pdf: &Path) -> String {
    let output = Command::new("pdftotext")
        .args(["-layout"])
        .arg(pdf)
        .arg("-")
        .output()
        .unwrap_or_else(|error| {
            panic!("pdftotext cannot be run ({error}); install Debian's poppler-utils")
        });
    assert!(output.status.success(), "pdftotext failed");
    String::from_utf8(output.stdout).unwrap()
}

#[test]
fn references_across_chapters_are_links_with_the_same_number_in_html_and_pdf() {
    let book = book_with_references();
    assert_success(&book.symlab("build"));

    let results = book.page("results.html");
    for (label, text) in [
        ("eq-swing", "(1.1)"),
        ("eq-square", "(1.2)"),
        ("fig-box", "Figure 1.1"),
        ("tbl-numbers", "Table 1.1"),
    ] {
        let link = format!("<a class=\"symlab-reference\" href=\"motion.html#{label}\">{text}</a>");
        assert!(results.contains(&link), "{link} in\n{results}");
    }
    assert!(results.contains("x@eq-lab.org"), "{results}");
    assert!(results.contains("@eq-swing is no reference"), "{results}");

    let motion = book.page("motion.html");
    assert!(
        motion.contains("<span class=\"symlab-numbered\" id=\"eq-swing\"><math"),
        "{motion}"
    );
    assert!(
        motion.contains("<span class=\"symlab-equation-number\">(1.1)</span>"),
        "{motion}"
    );
    assert!(
        motion.contains("<div class=\"symlab-math symlab-numbered\" id=\"eq-square\">"),
        "{motion}"
    );
    assert!(
        motion.contains("<span class=\"symlab-equation-number\">(1.2)</span>"),
        "{motion}"
    );
    assert!(
        motion.contains("<span class=\"symlab-number\">Table 1.1:</span> Two numbers"),
        "{motion}"
    );
    assert!(
        motion.contains("<figure class=\"symlab-figure\" id=\"fig-box\">"),
        "{motion}"
    );
    // The figure's caption counts with the page's CSS counter, after the chapter's number.
    assert!(
        motion.contains("<div class=\"symlab-outputs\" style=\"--symlab-chapter: &#39;1.&#39;\">"),
        "{motion}"
    );

    // The PDF says the same, and Typst compiled every link to its label (a link to a label
    // that does not exist would have failed the build).
    let pdf = pdf_text(&book.root().join("target/book/pdf/symlab-fixture.pdf"));
    let pdf = pdf.split_whitespace().collect::<Vec<_>>().join(" ");
    assert!(
        pdf.contains("By (1.1) and (1.2), see Figure 1.1 and Table 1.1."),
        "{pdf}"
    );
    assert!(pdf.contains("Figure 1.1: A box"), "{pdf}");
    assert!(pdf.contains("Table 1.1: Two numbers"), "{pdf}");
    assert!(pdf.contains("x@eq-lab.org"), "{pdf}");
    assert!(pdf.contains("@eq-swing is no reference"), "{pdf}");

    // The handout leaves out the figure that the task text refers to.
    let message = {
        let _guard = support::one_build_at_a_time();
        assert_failure(&book.command("build").arg("--handout").output().unwrap())
    };
    assert!(
        message.contains(
            "book/results.md:3:34: `@fig-box` refers to a figure that only a solution part defines (book/motion.md:16:"
        ),
        "{message}"
    );

    // A reference to a label that does not exist fails the build at its place.
    book.write_chapter(
        "results.md",
        &format!("{RESULTS}\nAnd then\nsee @eq-nowhere.\n"),
    );
    let message = assert_failure(&book.symlab("build"));
    assert!(
        message
            .contains("book/results.md:6:5: `@eq-nowhere` refers to a label that does not exist"),
        "{message}"
    );
}
