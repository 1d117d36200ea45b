//! A small processed book (as the symlab preprocessor leaves it for the `pdf` renderer) is
//! typeset in-process, and the PDF is read back with poppler's `pdftotext`.

use std::path::Path;
use std::process::Command;
use std::str::FromStr;

use mdbook_renderer::RenderContext;
use mdbook_renderer::book::{Book, BookItem, Chapter, SectionNumber};
use mdbook_renderer::config::Config;
use symlab_pdf::{PdfError, PdfOptions, render_pdf};

const CONFIG: &str = r#"
[book]
title = "A test book"
authors = ["Ada", "Grace"]
src = "book"

[output.pdf]
date = "2026-01-15"
subtitle = "compiled in-process"
"#;

/// The processed Markdown of one chapter: a block's code, its outputs as the preprocessor
/// writes them for the PDF (engine Typst), prose with author LaTeX, and Markdown features.
const CHAPTER: &str = r##"# 1.1 Results

Some prose with $\frac{47}{31}$ and $\alpha \in (0, 1)$.

```rust,symlab-source
let x = linsolve(&a, &b)?;
```

```symlab-typst
#symlab-equation($ x_1 $, $ 47/31 $)
#symlab-output("printed: \"quoted\" text")
#symlab-table(("name", "value",), (("mass", $0.881$,), ("call", raw("CompiledFunction::compile(&[x.pow(2)+1,y.pow(3)],&[x,y])?.eval(&[2.0,3.0]).into_iter().map(f64::sqrt).collect::<Vec<_>>()"),),), caption: "A table")
#symlab-figure("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"200\" height=\"100\"><rect width=\"200\" height=\"100\" fill=\"#0072b2\"/></svg>", caption: "A figure")
#symlab-filmstrip((("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"80\" height=\"60\"><circle cx=\"20\" cy=\"30\" r=\"9\"/></svg>", "t = 0.00 s"), ("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"80\" height=\"60\"><circle cx=\"60\" cy=\"30\" r=\"9\"/></svg>", "t = 1.00 s"),), caption: "A motion")
#symlab-error("the block failed as expected")
```

The engine says <!--symlab-typst:a%2D%3Eb + 1/2--> inline.

<!-- symlab-source-line 9 -->

$$\sum_{k=1}^{n} k = \frac{n(n+1)}{2}$$

$$x_1 + x_2 + x_3 + x_4 + x_5 + x_6 + x_7 + x_8 + x_9 + x_10 + x_11 + x_12 + x_13 + x_14 + x_15 + x_16 + x_17 + x_18 + x_19 + x_20 + x_21 + x_22 + x_23 + x_24 + x_25 + x_26 + x_27 + x_28$$

## Exercise 1.2

- item *one*[^note]
- item **two**

| a | b |
|---|--:|
| 1 | 2 |

> [!TIP]
> A tip.

See [the start](intro.md).

[^note]: A footnote.
"##;

fn context(chapter: &str) -> RenderContext {
    let mut book = Book::new();
    book.push_item(BookItem::Chapter(Chapter::new(
        "Introduction",
        "# Introduction\n\nThe start.\n".to_string(),
        "intro.md",
        Vec::new(),
    )));
    let mut results = Chapter::new("Results", chapter.to_string(), "results.md", Vec::new());
    results.number = Some(SectionNumber::new(vec![1, 1]));
    book.push_item(BookItem::Chapter(results));
    let config = Config::from_str(CONFIG).unwrap();
    RenderContext::new(
        std::env::temp_dir(),
        book,
        config,
        std::env::temp_dir().join("symlab-pdf-test"),
    )
}

fn pdftotext(pdf: &[u8]) -> String {
    let directory = tempfile_directory();
    let path = directory.join("book.pdf");
    std::fs::write(&path, pdf).unwrap();
    let output = Command::new("pdftotext")
        .arg(&path)
        .arg("-")
        .output()
        .expect("pdftotext runs (Debian's poppler-utils)");
    assert!(output.status.success());
    String::from_utf8(output.stdout).unwrap()
}

fn tempfile_directory() -> std::path::PathBuf {
    let directory = std::env::temp_dir().join(format!("symlab-pdf-{}", std::process::id()));
    std::fs::create_dir_all(&directory).unwrap();
    directory
}

#[test]
fn a_processed_book_compiles_to_a_pdf_with_its_text() {
    let context = context(CHAPTER);
    let options = PdfOptions::from_config(&context.config).unwrap();
    let pdf = match render_pdf(&context, &options) {
        Ok(pdf) => pdf,
        Err(error) => panic!("{error}"),
    };
    assert!(pdf.bytes.starts_with(b"%PDF-"));
    assert!(pdf.n_pages >= 4, "{} pages", pdf.n_pages);
    let text = pdftotext(&pdf.bytes);
    let compact: String = text.chars().filter(|c| !c.is_whitespace()).collect();
    for phrase in [
        "A test book",
        "compiled in-process",
        "Ada, Grace",
        "15 January 2026",
        "Contents",
        "Introduction",
        "1.1 Results",
        "Exercise 1.2",
        "let x = linsolve(&a, &b)?;",
        "printed: \"quoted\" text",
        "A table",
        "Figure 1: A figure",
        "t = 0.00 s",
        "t = 1.00 s",
        "Figure 2: A motion",
        "error: the block failed as expected",
        "A footnote.",
        "A tip.",
        "See the start.",
    ] {
        let phrase: String = phrase.chars().filter(|c| !c.is_whitespace()).collect();
        assert!(
            compact.contains(&phrase),
            "{phrase:?} missing from:\n{text}"
        );
    }
    assert!(compact.contains("4731"), "47/31 in:\n{text}");
    // Code without spaces in a table cell breaks after `.`, `::` or `,` or before a call's `(`
    // instead of running past the column, and its text stays the code: no character is added
    // at the breaks.
    let code = "CompiledFunction::compile(&[x.pow(2)+1,y.pow(3)],&[x,y])?.eval(&[2.0,3.0])\
        .into_iter().map(f64::sqrt).collect::<Vec<_>>()";
    assert!(compact.contains(code), "the code cell in:\n{text}");
    assert!(
        !text.contains(code),
        "the code cell is on one line:\n{text}"
    );
    assert!(!text.contains('\u{200b}'), "a zero-width space in:\n{text}");
    assert_eq!(
        render_pdf(&context, &options).unwrap().bytes,
        pdf.bytes,
        "two compilations give the same bytes"
    );
}

#[test]
fn a_bad_formula_is_reported_at_its_source_line() {
    let chapter = "# T\n\n```symlab-typst\n#symlab-output(\"a\")\n```\n\n<!-- symlab-source-line 7 -->\n\nBad: $\\nosuchmacro x$.\n";
    let context = context(chapter);
    let options = PdfOptions::from_config(&context.config).unwrap();
    match render_pdf(&context, &options) {
        Err(PdfError::Chapters(problems)) => {
            assert_eq!(problems.len(), 1, "{problems:?}");
            assert!(
                problems[0].starts_with(&format!("{}:7:", Path::new("book/results.md").display())),
                "{problems:?}"
            );
        }
        Err(other) => panic!("expected a chapter problem, got {other}"),
        Ok(_) => panic!("a PDF was made from a chapter with a bad formula"),
    }
}

#[test]
fn typst_errors_name_the_chapter() {
    let chapter = "# T\n\n```symlab-typst\n#symlab-equation(none, $ undefined_name_xyz $)\n```\n";
    let context = context(chapter);
    let options = PdfOptions::from_config(&context.config).unwrap();
    match render_pdf(&context, &options) {
        Err(PdfError::Typst(messages)) => {
            assert!(
                messages
                    .iter()
                    .any(|message| message.starts_with("book/results.md:")),
                "{messages:?}"
            );
        }
        Err(other) => panic!("expected a Typst error, got {other}"),
        Ok(_) => panic!("a PDF was made from a chapter with a Typst error"),
    }
}
