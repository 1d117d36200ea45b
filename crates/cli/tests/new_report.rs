//! End to end: `symlab new` makes a report in a temporary directory outside the repository,
//! `symlab build` there writes its site and its PDF, an edited block is run again on the next
//! build, and `symlab test` works from inside the report's directory.
//!
//! The report compiles its chapter in the chapter build directory of the repository's own book
//! (one line added to its `book.toml`), so the engine is compiled once for every test book.

mod support;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use support::{assert_success, one_build_at_a_time, repository_root, stderr};

fn symlab_in(directory: &Path, arguments: &[&str]) -> Output {
    let _guard = one_build_at_a_time();
    Command::new(env!("CARGO_BIN_EXE_symlab"))
        .current_dir(directory)
        .args(arguments)
        .env_remove("SYMLAB_QUIET")
        .output()
        .unwrap()
}

/// `e^{-t} sin(ω t)` at `t`, as the chapter's table prints it (four decimals).
fn damped_sine(omega: f64, time: f64) -> String {
    format!("{:.4}", (-time).exp() * (omega * time).sin())
}

fn chapter_statuses(report: &Path) -> Vec<String> {
    let json: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(report.join("target/symlab/last-build.json")).unwrap(),
    )
    .unwrap();
    json["chapters"]
        .as_array()
        .unwrap()
        .iter()
        .map(|chapter| chapter["status"].as_str().unwrap().to_string())
        .collect()
}

#[test]
fn a_new_report_builds_its_site_and_pdf_and_follows_an_edit() {
    let parent = tempfile::tempdir().unwrap();
    let parent_path = parent.path().canonicalize().unwrap();
    assert!(
        !parent_path.starts_with(repository_root()),
        "the report lives outside the repository"
    );
    let output = symlab_in(&parent_path, &["new", "my-report", "--title", "My report"]);
    assert_success(&output);
    let report: PathBuf = parent_path.join("my-report");

    let manifest_path = report.join("book.toml");
    let manifest = std::fs::read_to_string(&manifest_path).unwrap();
    let build_directory = repository_root().join(mdbook_symlab::default_build_directory());
    std::fs::write(
        &manifest_path,
        manifest.replace(
            "[preprocessor.symlab]",
            &format!(
                "[preprocessor.symlab]\nbuild-dir = {:?}",
                build_directory.display().to_string()
            ),
        ),
    )
    .unwrap();

    // Piped, a build says nothing but where its outputs went.
    let output = symlab_in(&parent_path, &["build", "my-report"]);
    assert_success(&output);
    let message = stderr(&output);
    let lines: Vec<&str> = message.lines().collect();
    assert_eq!(lines.len(), 1, "one closing line when piped:\n{message}");
    let site = report.join("target/book/html");
    let pdf = report.join("target/book/pdf/my-report.pdf");
    assert!(
        lines[0].contains("my-report/target/book/html/index.html")
            && lines[0].contains("my-report/target/book/pdf/my-report.pdf"),
        "the closing line names the site and the PDF, from the current directory: {}",
        lines[0]
    );
    assert_eq!(chapter_statuses(&report), ["ran"]);

    let page = std::fs::read_to_string(site.join("first-steps.html")).unwrap();
    assert!(page.contains("<math"), "a formula is MathML:\n{page}");
    assert!(page.contains("<table"), "a table");
    assert!(
        page.contains("<figure class=\"symlab-figure\"><svg"),
        "a plot"
    );
    assert!(page.contains("Self-check passed"), "the self-check's prose");
    assert!(
        page.contains(&damped_sine(2.0, 1.0)),
        "the table has y(1) for ω = 2, {}",
        damped_sine(2.0, 1.0)
    );
    // mdBook names an additional stylesheet after its content hash: symlab-<hash>.css.
    assert!(
        page.contains("href=\"theme/symlab-") && page.contains(".css\""),
        "the page loads the lab book's stylesheet"
    );
    assert_eq!(
        std::fs::read(site.join("assets/fonts/latinmodern-math.woff2")).unwrap(),
        std::fs::read(repository_root().join("book/assets/fonts/latinmodern-math.woff2")).unwrap(),
        "the math font is in the site, where the stylesheet looks for it"
    );
    let pdf_bytes = std::fs::read(&pdf).unwrap();
    assert!(pdf_bytes.starts_with(b"%PDF-"), "a PDF");

    // An edited block runs again, and only its chapter's outputs change.
    let chapter_path = report.join("src/first-steps.md");
    let chapter = std::fs::read_to_string(&chapter_path).unwrap();
    assert!(chapter.contains("y.subs(omega, 2)?"));
    std::fs::write(
        &chapter_path,
        chapter
            .replace("y.subs(omega, 2)?", "y.subs(omega, 3)?")
            .replace("ω = 2 rad/s", "ω = 3 rad/s"),
    )
    .unwrap();
    let output = symlab_in(&report, &["build", "-v"]);
    assert_success(&output);
    assert_eq!(chapter_statuses(&report), ["ran"]);
    let verbose = stderr(&output);
    assert_eq!(
        verbose
            .matches("running chapter 1 of 1: src/first-steps.md")
            .count(),
        1,
        "-v names the running chapter once:\n{verbose}"
    );
    assert!(verbose.contains("typesetting the PDF"), "{verbose}");
    let page = std::fs::read_to_string(site.join("first-steps.html")).unwrap();
    assert!(page.contains(&damped_sine(3.0, 1.0)), "y(1) for ω = 3");
    assert!(
        !page.contains(&damped_sine(2.0, 1.0)),
        "the old value is gone"
    );
    assert!(page.contains("ω = 3 rad/s"));
    assert_ne!(
        std::fs::read(&pdf).unwrap(),
        pdf_bytes,
        "the PDF was typeset again"
    );

    // Unchanged, each chapter is reported once (not once per renderer).
    let output = symlab_in(&report, &["build", "-v"]);
    assert_success(&output);
    assert_eq!(chapter_statuses(&report), ["cached"]);
    let verbose = stderr(&output);
    assert_eq!(
        verbose.matches("1 chapter unchanged").count(),
        1,
        "the PDF run, all cache hits, says nothing:\n{verbose}"
    );
    assert_eq!(
        verbose.matches("src/first-steps.md").count(),
        1,
        "one status line for the chapter:\n{verbose}"
    );
    assert!(
        verbose.contains("(unchanged)"),
        "the PDF was current:\n{verbose}"
    );

    // `symlab test` finds the book in the current directory.
    let output = symlab_in(&report.join("src"), &["test"]);
    assert_success(&output);
    assert!(
        String::from_utf8_lossy(&output.stdout)
            .contains("4 blocks in 1 chapters ran and passed their self-checks"),
        "{}",
        String::from_utf8_lossy(&output.stdout)
    );

    // A failing self-check fails the build with exit code 1 and keeps the site.
    let chapter = std::fs::read_to_string(&chapter_path).unwrap();
    std::fs::write(
        &chapter_path,
        chapter.replace("samples[0].abs() < 1e-12", "samples[0].abs() > 1.0"),
    )
    .unwrap();
    let output = symlab_in(&report, &["build"]);
    assert_eq!(output.status.code(), Some(1), "{}", stderr(&output));
    let message = stderr(&output);
    assert!(
        message.contains("src/first-steps.md") && message.contains("y(0) = 0"),
        "the failure names the chapter and the check: {message}"
    );
    assert!(
        std::fs::read_to_string(site.join("first-steps.html"))
            .unwrap()
            .contains(&damped_sine(3.0, 1.0)),
        "the previous site stays"
    );
}
