//! The repository's own book builds: every chapter compiles, runs and passes its self-checks,
//! and the site lands in `target/book/html/`; every figure in it is valid SVG with an
//! accessible name and a caption, and their structure is snapshotted (not their bytes).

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
    let mut structure = String::new();
    for line in summary.lines() {
        let Some(start) = line.find("](") else {
            continue;
        };
        let chapter = &line[start + 2..line.rfind(')').unwrap()];
        let page = repository
            .join("target/book/html")
            .join(Path::new(chapter).with_extension("html"));
        let html = std::fs::read_to_string(&page).unwrap();
        structure.push_str(&figure_structure(chapter, &html));
    }
    let stylesheet = std::fs::read_to_string(repository.join("theme/symlab.css")).unwrap();
    assert!(
        stylesheet.contains("counter(symlab-figure)"),
        "the stylesheet numbers the figures' captions"
    );
    insta::assert_snapshot!("figures_of_the_lab_book", structure);
}

/// Every `<figure class="symlab-figure …">` of a page (still or animated): its SVG must parse as XML with an `<svg>`
/// root that has an accessible name (`<title>` or `aria-label`), and its caption must not be
/// empty. Returns one line per figure: chapter, number, caption, the SVG's name, the kinds of
/// element it uses and whether it is animated.
fn figure_structure(chapter: &str, html: &str) -> String {
    let mut lines = String::new();
    let mut rest = html;
    let mut number = 0;
    while let Some(start) = rest.find("<figure class=\"symlab-figure") {
        let end = start + rest[start..].find("</figure>").expect("a figure ends");
        let figure = &rest[start..end];
        rest = &rest[end..];
        number += 1;
        let place = format!("{chapter}, figure {number}");
        let svg_start = figure
            .find("<svg")
            .unwrap_or_else(|| panic!("{place} has an SVG"));
        let svg_end = figure
            .rfind("</svg>")
            .unwrap_or_else(|| panic!("{place} ends its SVG"));
        let svg = &figure[svg_start..svg_end + "</svg>".len()];
        let document = roxmltree::Document::parse(svg)
            .unwrap_or_else(|error| panic!("{place} is not valid SVG: {error}"));
        let root = document.root_element();
        assert_eq!(root.tag_name().name(), "svg", "{place}: the root is <svg>");
        let title = root
            .children()
            .find(|node| node.has_tag_name("title"))
            .and_then(|node| node.text())
            .map(str::to_string);
        let name = title
            .or_else(|| root.attribute("aria-label").map(str::to_string))
            .filter(|name| !name.trim().is_empty())
            .unwrap_or_else(|| panic!("{place} has no accessible name"));
        let caption = figure
            .find("<figcaption>")
            .map(|at| {
                let text = &figure[at + "<figcaption>".len()..];
                text[..text.find("</figcaption>").expect("a caption ends")].to_string()
            })
            .filter(|caption| !caption.trim().is_empty())
            .unwrap_or_else(|| panic!("{place} has no caption"));
        let mut kinds: Vec<&str> = root
            .descendants()
            .filter(|node| node.is_element())
            .map(|node| node.tag_name().name())
            .collect();
        kinds.sort_unstable();
        kinds.dedup();
        let animated = kinds
            .iter()
            .any(|kind| ["animate", "animateTransform", "animateMotion", "set"].contains(kind))
            || svg.contains("@keyframes");
        lines.push_str(&format!(
            "{place}: caption \"{caption}\"; name \"{name}\"; elements {}{}\n",
            kinds.join(" "),
            if animated { "; animated" } else { "" }
        ));
    }
    lines
}
