//! The pipeline's stages one at a time, on books built in memory. Compiling and running
//! chapter programs needs cargo; those two stages are tested on fixture books in
//! `crates/cli/tests`.

use std::path::Path;

use mdbook_preprocessor::book::{Book, BookItem, Chapter};

use super::*;
use crate::run::Shown;

const ONE_BLOCK: &str = "# One\n\n```rust,symlab\nlet x = 1;\nprintln!(\"{x}\");\n```\n\nAfter.\n";

fn book(chapters: &[(&str, &str)]) -> Book {
    let mut book = Book::new();
    for (path, content) in chapters {
        book.push_item(BookItem::Chapter(Chapter::new(
            path,
            content.to_string(),
            *path,
            Vec::new(),
        )));
    }
    book
}

fn settings() -> Settings {
    Settings::from_table(&toml::Table::new()).unwrap()
}

fn key_inputs(engine: &str) -> CacheKeyInputs {
    CacheKeyInputs {
        toolchain: "rustc 1.90.0".to_string(),
        lock: b"lock file".to_vec(),
        engine: engine.to_string(),
    }
}

fn scan(chapters: &[(&str, &str)]) -> (Vec<ChapterWork>, Vec<ChapterFailure>) {
    scan_chapters(
        &book(chapters),
        Path::new("src"),
        "tag",
        &settings(),
        &key_inputs("engine sources"),
    )
}

fn text_output(text: &str) -> Vec<Shown> {
    vec![Shown::Text {
        text: text.to_string(),
    }]
}

#[test]
fn scanning_keeps_each_readable_chapter_and_reports_the_others_at_their_line() {
    let (works, failures) = scan(&[
        ("one.md", ONE_BLOCK),
        ("prose.md", "# Prose\n\nNo blocks here.\n"),
        (
            "broken.md",
            "# Broken\n\nText.\n\n```rust,symlab\nlet x = 1;\n",
        ),
        ("part/one.md", ONE_BLOCK),
    ]);
    let summary: Vec<(&str, ChapterStatus, &str)> = works
        .iter()
        .map(|work| (work.label.as_str(), work.status, work.package.as_str()))
        .collect();
    assert_eq!(
        summary,
        [
            ("src/one.md", ChapterStatus::Ran, "chapter-one-tag"),
            ("src/prose.md", ChapterStatus::NoBlocks, "chapter-prose-tag"),
            (
                "src/part/one.md",
                ChapterStatus::Ran,
                "chapter-part-one-tag"
            ),
        ]
    );
    assert_eq!(failures.len(), 1);
    assert_eq!(failures[0].chapter, Path::new("src/broken.md"));
    assert_eq!(failures[0].line, Some(5), "{}", failures[0].message);
    assert!(works[0].program.main_rs.contains("let x = 1;"));
}

#[test]
fn chapters_whose_files_share_a_name_get_packages_of_their_own() {
    let (works, _) = scan(&[("a/b.md", ONE_BLOCK), ("a-b.md", ONE_BLOCK)]);
    assert_eq!(works[0].package, "chapter-a-b-tag");
    assert_eq!(works[1].package, "chapter-a-b-tag-2");
}

#[test]
fn an_inline_value_before_the_first_block_is_a_failure_at_its_line() {
    let (works, failures) = scan(&[(
        "early.md",
        "# Early\n\nToo soon: {{ x }}.\n\n```rust,symlab\nlet x = 1;\n```\n",
    )]);
    assert!(works.is_empty());
    assert_eq!(failures[0].line, Some(3), "{}", failures[0].message);
}

#[test]
fn the_cache_key_changes_with_the_program_the_options_and_the_engine() {
    let key_of = |content: &str, engine: &str| {
        let (works, _) = scan_chapters(
            &book(&[("one.md", content)]),
            Path::new("src"),
            "tag",
            &settings(),
            &key_inputs(engine),
        );
        works[0].key.clone()
    };
    let original = key_of(ONE_BLOCK, "engine");
    assert_eq!(original, key_of(ONE_BLOCK, "engine"));
    assert_eq!(original.len(), 64);
    assert_ne!(
        original,
        key_of(&ONE_BLOCK.replace("x = 1", "x = 2"), "engine")
    );
    assert_ne!(
        original,
        key_of(
            &ONE_BLOCK.replace("rust,symlab", "rust,symlab,hide"),
            "engine"
        )
    );
    assert_ne!(original, key_of(ONE_BLOCK, "changed engine"));
    // Prose is not part of the program: editing it reuses the outputs.
    assert_eq!(
        original,
        key_of(&ONE_BLOCK.replace("After.", "Later."), "engine")
    );
}

#[test]
fn stored_outputs_are_loaded_for_an_unchanged_chapter_only() {
    let directory = tempfile::tempdir().unwrap();
    let cache = OutputCache::new(directory.path().join("cache"));
    let (mut works, _) = scan(&[("one.md", ONE_BLOCK), ("two.md", ONE_BLOCK)]);
    assert!(load_cached_outputs(&mut works, &cache).is_empty());
    works[0].outputs = Some(ChapterOutputs {
        blocks: vec![text_output("1\n")],
    });
    // An entry with the wrong number of blocks is not used.
    works[1].outputs = Some(ChapterOutputs {
        blocks: vec![text_output("1\n"), text_output("2\n")],
    });
    store_outputs(&works, &cache).unwrap();

    let (mut again, _) = scan(&[("one.md", ONE_BLOCK), ("two.md", ONE_BLOCK)]);
    assert_eq!(load_cached_outputs(&mut again, &cache), ["src/one.md"]);
    assert_eq!(again[0].status, ChapterStatus::Cached);
    assert_eq!(again[0].outputs, works[0].outputs);
    assert_eq!(again[1].status, ChapterStatus::Ran);
    assert_eq!(again[1].outputs, None);

    let (mut edited, _) = scan(&[("one.md", &ONE_BLOCK.replace("x = 1", "x = 3"))]);
    assert!(load_cached_outputs(&mut edited, &cache).is_empty());
}

#[test]
fn rendering_replaces_blocks_by_their_outputs_and_the_book_takes_the_result() {
    let chapters = [("one.md", ONE_BLOCK), ("prose.md", "# Prose\n\nPlain.\n")];
    let (mut works, _) = scan(&chapters);
    works[0].outputs = Some(ChapterOutputs {
        blocks: vec![text_output("the value 1\n")],
    });
    let mut failures = Vec::new();
    let (rendered, problems) = render_chapters(&works, Target::Html, Edition::Full, &mut failures);
    assert!(failures.is_empty() && problems.is_empty());
    let one = &rendered["src/one.md"];
    assert!(one.contains("the value 1"), "{one}");
    assert!(one.contains("let x = 1;"), "{one}");
    assert!(!one.contains("rust,symlab\n"), "{one}");
    assert!(one.ends_with("After.\n"), "{one}");

    let mut book = book(&chapters);
    replace_chapter_contents(&mut book, Path::new("src"), rendered);
    let contents: Vec<String> = book
        .iter()
        .filter_map(|item| match item {
            BookItem::Chapter(chapter) => Some(chapter.content.clone()),
            _ => None,
        })
        .collect();
    assert!(contents[0].contains("the value 1"));
    assert_eq!(contents[1], "# Prose\n\nPlain.\n");
}

#[test]
fn a_reference_to_a_missing_label_is_a_problem_at_its_place() {
    let (works, _) = scan(&[("prose.md", "# Prose\n\nAs @eq-missing shows.\n")]);
    let mut failures = Vec::new();
    let (_, problems) = render_chapters(&works, Target::Html, Edition::Full, &mut failures);
    assert_eq!(problems.len(), 1);
    assert_eq!(problems[0].file, Path::new("src/prose.md"));
    assert_eq!((problems[0].line, problems[0].column), (3, 4));
}
