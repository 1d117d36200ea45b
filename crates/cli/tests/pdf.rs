//! End-to-end tests of the hand-in PDF: `symlab build` typesets the fixture book and the
//! repository's book with Typst, and poppler's tools read the result back.
//!
//! `pdftotext`, `pdfinfo` and `pdffonts` (Debian's poppler-utils, installed by
//! `scripts/install-test-tools`) are what a reader's viewer would see: the text of every heading
//! and selected results, a sane page count, and every font embedded.

mod support;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use support::{FixtureBook, assert_success, one_build_at_a_time, repository_root};

/// Runs `symlab build` on the fixture copy with `environment` set.
fn build(book: &FixtureBook, environment: &[(&str, &str)]) -> Output {
    symlab_build(book.root(), environment)
}

/// Where the fixture book's PDF lands.
fn pdf_path(book: &FixtureBook) -> PathBuf {
    book.root().join("target/book/pdf/symlab-fixture.pdf")
}

fn symlab_build(root: &Path, environment: &[(&str, &str)]) -> Output {
    let _guard = one_build_at_a_time();
    let mut command = Command::new(env!("CARGO_BIN_EXE_symlab"));
    command.arg("build").arg("--book").arg(root);
    command.env_remove("SYMLAB_PDF_DATE");
    for (name, value) in environment {
        command.env(name, value);
    }
    command.output().unwrap()
}

/// Runs a poppler tool on `pdf` and returns its standard output.
fn poppler(tool: &str, arguments: &[&str], pdf: &Path) -> String {
    let output = Command::new(tool)
        .args(arguments)
        .arg(pdf)
        .args(if tool == "pdftotext" {
            &["-"][..]
        } else {
            &[][..]
        })
        .output()
        .unwrap_or_else(|error| {
            panic!("{tool} cannot be run ({error}); install Debian's poppler-utils")
        });
    assert!(
        output.status.success(),
        "{tool} failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8(output.stdout).unwrap()
}

fn page_count(pdf: &Path) -> usize {
    let info = poppler("pdfinfo", &[], pdf);
    info.lines()
        .find_map(|line| line.strip_prefix("Pages:"))
        .expect("pdfinfo reports the pages")
        .trim()
        .parse()
        .unwrap()
}

/// Every font of the PDF is embedded: `pdffonts` prints "yes" in the `emb` column of each. The
/// name column can be wider than its header, so columns are counted from the right
/// (`emb sub uni object generation`).
fn assert_fonts_embedded(pdf: &Path) {
    let fonts = poppler("pdffonts", &[], pdf);
    let rows: Vec<&str> = fonts
        .lines()
        .skip(2)
        .filter(|line| !line.trim().is_empty())
        .collect();
    assert!(!rows.is_empty(), "the PDF uses fonts:\n{fonts}");
    for row in rows {
        let columns: Vec<&str> = row.split_whitespace().collect();
        assert!(columns.len() >= 6, "a pdffonts row: {row}");
        assert_eq!(
            columns[columns.len() - 5],
            "yes",
            "a font is not embedded:\n{fonts}"
        );
    }
}

/// Text with all white space removed, so that line breaks and the spacing of formulas do not
/// matter when looking for a phrase.
fn squeezed(text: &str) -> String {
    text.chars()
        .filter(|character| !character.is_whitespace())
        .collect()
}

#[test]
fn the_fixture_book_becomes_one_pdf_with_everything_a_reader_needs() {
    let book = FixtureBook::copy();
    assert_success(&build(&book, &[]));
    let pdf = pdf_path(&book);
    assert!(pdf.is_file(), "{} exists", pdf.display());
    let text = poppler("pdftotext", &["-layout"], &pdf);
    let compact = squeezed(&text);
    for phrase in [
        // The title page, from book.toml.
        "symlab fixture",
        "symlab tests",
        "PDF fixture",
        "15 January 2026",
        "Contents",
        // Every chapter, numbered like the book where SUMMARY.md numbers it.
        "Shared state",
        "1 Options",
        "Prose only",
        "Prose that the PDF must carry",
        // Block outputs: a labelled result, printed text, md! prose, an expected error.
        "plain output: answer = 42",
        "The answer is 42",
        "error:",
        // Prose features.
        "The footnote's text.",
        "A quoted remark.",
        "An admonition.",
        "a nested, numbered item",
        "let visible = 2;",
    ] {
        assert!(
            compact.contains(&squeezed(phrase)),
            "the PDF text lacks {phrase:?}:\n{text}"
        );
    }
    // n = 40 + 2 from the first block: the engine's Typst, typeset (n in math italic).
    assert!(compact.contains("\u{1d45b}=42"), "{text}");
    // Hidden lines and the code of `hide` blocks stay out, as in HTML.
    for absent in [
        "let hidden_offset",
        "let hidden = 1",
        "secret_line_of_code",
        "symlab-",
    ] {
        assert!(!text.contains(absent), "the PDF shows {absent:?}:\n{text}");
    }
    let pages = page_count(&pdf);
    assert!((4..=20).contains(&pages), "{pages} pages");
    assert_fonts_embedded(&pdf);
}

#[test]
fn a_pdf_is_reproducible_for_a_fixed_date_and_the_date_can_be_set_from_the_environment() {
    let book = FixtureBook::copy();
    assert_success(&build(&book, &[]));
    let first = std::fs::read(pdf_path(&book)).unwrap();
    // Without its stamp the PDF is typeset again, so this compares two compilations.
    std::fs::remove_file(symlab_pdf::stamp_path(&pdf_path(&book))).unwrap();
    assert_success(&build(&book, &[]));
    let second = std::fs::read(pdf_path(&book)).unwrap();
    assert!(first == second, "two builds of the same book differ");
    assert_success(&build(&book, &[("SYMLAB_PDF_DATE", "2031-05-06")]));
    let text = poppler("pdftotext", &[], &pdf_path(&book));
    assert!(text.contains("6 May 2031"), "{text}");
    assert!(!text.contains("15 January 2026"), "{text}");
}

/// A warm rebuild does not typeset an unchanged book again (the PDF file is not even
/// rewritten), but any change to the text, a damaged stamp, or a lost or replaced PDF does.
#[test]
fn an_unchanged_book_keeps_its_pdf_and_a_changed_one_is_typeset_again() {
    let book = FixtureBook::copy();
    let pdf = pdf_path(&book);
    let stamp = symlab_pdf::stamp_path(&pdf);
    let modified = |path: &Path| std::fs::metadata(path).unwrap().modified().unwrap();
    assert_success(&build(&book, &[]));
    let first = modified(&pdf);
    assert!(stamp.is_file(), "no stamp beside {}", pdf.display());

    assert_success(&build(&book, &[]));
    assert_eq!(modified(&pdf), first, "an unchanged book was typeset again");

    let chapter = book.root().join("book/prose-only.md");
    let mut content = std::fs::read_to_string(&chapter).unwrap();
    content.push_str("\nA sentence added after the first build.\n");
    std::fs::write(&chapter, content).unwrap();
    assert_success(&build(&book, &[]));
    assert_ne!(modified(&pdf), first, "a changed book kept its old PDF");
    let text = squeezed(&poppler("pdftotext", &[], &pdf));
    assert!(text.contains("Asentenceaddedafterthefirstbuild."), "{text}");

    std::fs::write(&stamp, "not a stamp").unwrap();
    let before = modified(&pdf);
    assert_success(&build(&book, &[]));
    assert_ne!(modified(&pdf), before, "a damaged stamp was trusted");

    std::fs::remove_file(&pdf).unwrap();
    assert_success(&build(&book, &[]));
    assert!(pdf.is_file(), "a lost PDF was not made again");

    let good = std::fs::read(&pdf).unwrap();
    std::fs::write(&pdf, b"%PDF-1.7 replaced by another program").unwrap();
    assert_success(&build(&book, &[]));
    assert_eq!(
        std::fs::read(&pdf).unwrap(),
        good,
        "a replaced PDF was trusted"
    );
}

#[test]
fn an_unconvertible_formula_fails_the_build_at_its_line_and_keeps_the_old_pdf() {
    let book = FixtureBook::copy();
    assert_success(&build(&book, &[]));
    let before = std::fs::read(pdf_path(&book)).unwrap();
    let chapter = book.root().join("book/prose-only.md");
    let mut content = std::fs::read_to_string(&chapter).unwrap();
    let line = content.lines().count() + 2;
    content.push_str("\nA formula no converter knows: $\\nosuchmacro{x}$.\n");
    std::fs::write(&chapter, content).unwrap();
    let output = build(&book, &[]);
    assert!(!output.status.success(), "the build succeeded");
    let stderr = String::from_utf8_lossy(&output.stderr);
    // The HTML run's LaTeX check or the PDF's converter rejects it, whichever runs first;
    // both name the line.
    let names_line = stderr.contains(&format!("book/prose-only.md:{line}:"))
        || (stderr.contains("prose-only.md") && stderr.contains(&format!("line {line}:")));
    assert!(names_line && stderr.contains("\\nosuchmacro"), "{stderr}");
    assert_eq!(std::fs::read(pdf_path(&book)).unwrap(), before);
}

#[test]
fn the_code_of_blocks_can_be_left_out_of_the_pdf() {
    let book = FixtureBook::copy();
    let manifest = book.root().join("book.toml");
    let text = std::fs::read_to_string(&manifest).unwrap().replace(
        "[output.pdf]",
        "[output.pdf]\ninclude-code = false\npaper = \"us-letter\"",
    );
    std::fs::write(&manifest, text).unwrap();
    assert_success(&build(&book, &[]));
    let text = poppler("pdftotext", &[], &pdf_path(&book));
    assert!(!text.contains("first_value"), "{text}");
    assert!(squeezed(&text).contains("plainoutput:answer=42"), "{text}");
    // Code that is not a block's (a plain Markdown code block) stays.
    assert!(text.contains("let visible = 2;"), "{text}");
    let info = poppler("pdfinfo", &[], &pdf_path(&book));
    assert!(info.contains("612 x 792 pts"), "US letter pages:\n{info}");
}

#[test]
fn the_lab_book_pdf_has_every_heading_and_the_results() {
    let repository = repository_root();
    assert_success(&symlab_build(
        &repository,
        &[("SYMLAB_PDF_DATE", "2026-01-15")],
    ));
    let pdf = repository.join("target/book/pdf/system-analysis-with-symlab.pdf");
    let text = poppler("pdftotext", &[], &pdf);
    let compact = squeezed(&text);
    let summary = std::fs::read_to_string(repository.join("book/SUMMARY.md")).unwrap();
    let mut n_headings = 0;
    for line in summary.lines() {
        let Some(start) = line.find("](") else {
            continue;
        };
        let chapter = &line[start + 2..line.rfind(')').unwrap()];
        let content = std::fs::read_to_string(repository.join("book").join(chapter)).unwrap();
        let mut in_code = false;
        for source_line in content.lines() {
            if source_line.starts_with("```") {
                in_code = !in_code;
                continue;
            }
            let Some(heading) = source_line.strip_prefix('#') else {
                continue;
            };
            if in_code || !(heading.starts_with(' ') || heading.starts_with('#')) {
                continue;
            }
            let heading = heading.trim_start_matches('#').trim();
            // Headings with formulas or code are compared without them.
            let words: String = heading
                .split('$')
                .step_by(2)
                .collect::<String>()
                .replace('`', "");
            for piece in words.split("  ").filter(|piece| !piece.trim().is_empty()) {
                assert!(
                    compact.contains(&squeezed(piece)),
                    "{chapter}: the heading {heading:?} is not in the PDF"
                );
            }
            n_headings += 1;
        }
    }
    assert!(n_headings >= 20, "{n_headings} headings checked");
    // Exercise 1.2's solution of (1.1): x1 = 47/31, x2 = 25/31 and x3 = -8/31 (by hand:
    // x1 = 1 - 2 x3 from the third equation, then 31 x3 = -8 from the other two).
    for fraction in ["47", "25"] {
        assert!(
            compact.contains(&format!("{fraction}31")),
            "{fraction}/31 in:\n{text}"
        );
    }
    let pages = page_count(&pdf);
    assert!((15..=150).contains(&pages), "{pages} pages");
    assert_fonts_embedded(&pdf);
}
