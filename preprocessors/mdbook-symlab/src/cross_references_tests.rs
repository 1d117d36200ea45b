//! Unit tests of `cross_references.rs`: scanning, numbering, resolving and rendering labels.

use symlab_outputs::{Cell, Formula, Record};

use super::*;
use crate::blocks::scan_chapter;
use crate::render::render_numbered_block;

fn formula(text: &str) -> Formula {
    Formula {
        latex: text.into(),
        typst: text.into(),
        text: text.into(),
    }
}

fn labelled_math(label: Option<&str>) -> Shown {
    Shown::Record {
        record: Record::Math {
            label: None,
            formula: formula("x"),
            reference_label: label.map(str::to_string),
        },
    }
}

fn figure(label: Option<&str>) -> Shown {
    Shown::Record {
        record: Record::Figure {
            svg: "<svg/>".into(),
            caption: Some("c".into()),
            reference_label: label.map(str::to_string),
        },
    }
}

fn table(label: Option<&str>) -> Shown {
    Shown::Record {
        record: Record::Table {
            header: Vec::new(),
            rows: Vec::new(),
            caption: None,
            reference_label: label.map(str::to_string),
        },
    }
}

fn prose(markdown: &str) -> Shown {
    Shown::Record {
        record: Record::Markdown {
            markdown: markdown.into(),
            inline_math: Vec::new(),
        },
    }
}

struct Chapter {
    place: ChapterPlace,
    content: String,
    scan: ChapterScan,
    outputs: ChapterOutputs,
}

fn chapter(path: &str, number: Option<&str>, content: &str, blocks: Vec<Vec<Shown>>) -> Chapter {
    Chapter {
        place: ChapterPlace::new(
            format!("book/{path}"),
            PathBuf::from(path),
            number.map(str::to_string),
        ),
        content: content.to_string(),
        scan: scan_chapter(content).unwrap(),
        outputs: ChapterOutputs { blocks },
    }
}

fn collect(chapters: &[Chapter], edition: Edition) -> (BookLabels, Vec<String>) {
    let sources: Vec<ChapterSource> = chapters
        .iter()
        .map(|chapter| ChapterSource {
            place: &chapter.place,
            content: &chapter.content,
            scan: &chapter.scan,
            outputs: Some(&chapter.outputs),
        })
        .collect();
    let (labels, problems) = BookLabels::collect(&sources, edition);
    (labels, problems.iter().map(ToString::to_string).collect())
}

#[test]
fn references_are_words_that_start_with_an_at_and_a_known_prefix() {
    let text = "See @eq-a, (@fig-b_2) and @tbl-c. Mail x@eq-lab.org, \\@eq-d, `@eq-e`, \
                $@eq-f$, @sec-g, @eq-, [@eq-h](x.html) and @eq-i-.\n\n```\n@eq-j\n```\n";
    let found = find_references(text);
    let labels: Vec<&str> = found.iter().map(|found| found.label.as_str()).collect();
    assert_eq!(labels, ["eq-a", "fig-b_2", "tbl-c", "eq-i"]);
    assert_eq!(&text[found[0].range.clone()], "@eq-a");
    assert_eq!(&text[found[1].range.clone()], "@fig-b_2");
    assert_eq!(&text[found[3].range.clone()], "@eq-i");
}

#[test]
fn labels_have_a_known_prefix_and_a_plain_name() {
    assert_eq!(check_label("eq-motion_2"), Ok(LabelKind::Equation));
    assert_eq!(check_label("fig-a"), Ok(LabelKind::Figure));
    assert_eq!(check_label("tbl-1"), Ok(LabelKind::Table));
    for bad in ["eq-", "eq-a-", "eq-ä", "eq-a b", "sec-a", "fig--a"] {
        assert!(check_label(bad).is_err(), "{bad}");
    }
}

#[test]
fn equations_figures_and_tables_are_numbered_per_chapter_in_their_order() {
    // Author math, then a block showing a labelled formula, two figures (the first
    // unlabelled but counted), a labelled table and an unlabelled formula, then author math.
    let content = "# Two\n\n$$a$$ {#eq-first}\n\n```rust,symlab\nshow!(x, label = \"eq-second\");\n```\n\n\
                   Inline $b$ and\n$$c$$   {#eq-third}\n";
    let blocks = vec![vec![
        labelled_math(Some("eq-second")),
        figure(None),
        figure(Some("fig-plot")),
        table(Some("tbl-data")),
        labelled_math(None),
    ]];
    let chapters = [chapter("two.md", Some("2."), content, blocks)];
    let (labels, problems) = collect(&chapters, Edition::Full);
    assert!(problems.is_empty(), "{problems:?}");
    assert_eq!(labels.reference_text("eq-first").unwrap(), "(2.1)");
    assert_eq!(labels.reference_text("eq-second").unwrap(), "(2.2)");
    assert_eq!(labels.reference_text("eq-third").unwrap(), "(2.3)");
    assert_eq!(labels.reference_text("fig-plot").unwrap(), "Figure 2.2");
    assert_eq!(labels.reference_text("tbl-data").unwrap(), "Table 2.1");
    let numbers = labels.chapter("book/two.md");
    assert_eq!(numbers.prefix, "2.");
    assert_eq!(numbers.records[&(0, 1)].number, "2.1");
    assert_eq!(numbers.records[&(0, 1)].label, None);
    assert!(!numbers.records.contains_key(&(0, 4)));
    let third = &numbers.math[&2];
    assert_eq!(&content[third.range.clone()], "   {#eq-third}");
}

#[test]
fn an_unnumbered_chapter_counts_without_a_prefix() {
    let chapters = [chapter("intro.md", None, "$$a$$ {#eq-only}\n", Vec::new())];
    let (labels, problems) = collect(&chapters, Edition::Full);
    assert!(problems.is_empty(), "{problems:?}");
    assert_eq!(labels.reference_text("eq-only").unwrap(), "(1)");
}

#[test]
fn a_reference_to_a_missing_label_is_an_error_at_its_line_and_column() {
    let chapters = [chapter(
        "one.md",
        Some("1."),
        "# One\n\nAs in — @eq-nope, done.\n",
        Vec::new(),
    )];
    let (_, problems) = collect(&chapters, Edition::Full);
    assert_eq!(problems.len(), 1);
    assert!(
        problems[0].starts_with(
            "book/one.md:3:9: `@eq-nope` refers to a label that does not exist: no formula"
        ),
        "{}",
        problems[0]
    );
}

#[test]
fn a_reference_in_block_prose_is_placed_at_the_block_code_that_writes_it() {
    let content = "# One\n\n```rust,symlab\nlet a = 1;\nmd!(\"by @fig-gone\");\n```\n";
    let chapters = [chapter(
        "one.md",
        Some("1."),
        content,
        vec![vec![prose("by @fig-gone")]],
    )];
    let (_, problems) = collect(&chapters, Edition::Full);
    assert_eq!(problems.len(), 1);
    assert!(
        problems[0].starts_with("book/one.md:5:9: `@fig-gone`"),
        "{}",
        problems[0]
    );
}

#[test]
fn a_label_defined_twice_or_on_the_wrong_kind_is_an_error() {
    let first = chapter("a.md", Some("1."), "$$a$$ {#eq-same}\n", Vec::new());
    let second = chapter(
        "b.md",
        Some("2."),
        "Text.\n\n$$b$$ {#eq-same}\n\n$$c$$ {#fig-c}\n\n```rust,symlab\nshow!(p, label = \"eq-p\");\n```\n",
        vec![vec![figure(Some("eq-p"))]],
    );
    let (_, problems) = collect(&[first, second], Edition::Full);
    assert_eq!(problems.len(), 3, "{problems:?}");
    assert_eq!(
        problems[0],
        "book/b.md:3:9: the label `eq-same` is defined twice; it is first defined at book/a.md:1:9, and a label must name one thing"
    );
    assert!(
        problems[1].starts_with("book/b.md:5:9: the label `fig-c` is on a formula"),
        "{}",
        problems[1]
    );
    assert!(
        problems[2].starts_with("book/b.md:8:19: the label `eq-p` is on a figure"),
        "{}",
        problems[2]
    );
}

#[test]
fn the_handout_refuses_task_text_that_refers_to_a_solution_only_label() {
    let content = "# Sheet\n\nTask: derive @eq-answer.\n\n::: solution\n$$x = 1$$ {#eq-answer}\n\nSo @eq-answer holds.\n:::\n";
    let chapters = [chapter("sheet.md", Some("1."), content, Vec::new())];
    let (labels, problems) = collect(&chapters, Edition::Full);
    assert!(problems.is_empty(), "{problems:?}");
    assert_eq!(labels.reference_text("eq-answer").unwrap(), "(1.1)");
    let (_, problems) = collect(&chapters, Edition::Handout);
    assert_eq!(problems.len(), 1, "{problems:?}");
    assert!(
        problems[0].starts_with("book/sheet.md:3:14: `@eq-answer` refers to a formula that only a solution part defines (book/sheet.md:6:13)"),
        "{}",
        problems[0]
    );
}

#[test]
fn references_become_links_to_the_labels_page_and_the_same_text_in_the_pdf() {
    let first = chapter(
        "a.md",
        Some("1."),
        "See @fig-b and @eq-a.\n\n$$a$$ {#eq-a}\n",
        Vec::new(),
    );
    let second = chapter(
        "part/b.md",
        Some("2."),
        "```rust,symlab\nshow!(plot, label = \"fig-b\");\n```\n\nBack to @eq-a, not \\@eq-a.\n",
        vec![vec![figure(Some("fig-b"))]],
    );
    let (labels, problems) = collect(&[first, second], Edition::Full);
    assert!(problems.is_empty(), "{problems:?}");
    let chapters_place = |path: &str| ChapterPlace::new(String::new(), PathBuf::from(path), None);
    let html = labels.link_references(
        "Back to @eq-a, not \\@eq-a.",
        &chapters_place("part/b.md"),
        Target::Html,
    );
    assert_eq!(
        html,
        "Back to <a class=\"symlab-reference\" href=\"../a.html#eq-a\">(1.1)</a>, not \\@eq-a."
    );
    let html = labels.link_references(
        "See @fig-b and @eq-a.",
        &chapters_place("a.md"),
        Target::Html,
    );
    assert_eq!(
        html,
        "See <a class=\"symlab-reference\" href=\"part/b.html#fig-b\">Figure 2.1</a> and <a class=\"symlab-reference\" href=\"#eq-a\">(1.1)</a>."
    );
    let pdf = labels.link_references(
        "See @fig-b and @eq-a.",
        &chapters_place("a.md"),
        Target::Pdf,
    );
    assert_eq!(
        pdf,
        "See [Figure 2.1](symlab-ref:fig-b) and [(1.1)](symlab-ref:eq-a)."
    );
}

#[test]
fn labelled_author_math_is_numbered_with_an_anchor_in_html_and_marked_for_the_pdf() {
    let content = "Then\n$$y = 2$$ {#eq-y}\nholds.\n";
    let chapters = [chapter("c.md", Some("3."), content, Vec::new())];
    let (labels, _) = collect(&chapters, Edition::Full);
    let numbers = labels.chapter("book/c.md");
    let scan = scan_chapter(content).unwrap();
    let render = |target| {
        crate::render::render_numbered_chapter(
            content,
            &scan,
            None,
            target,
            Edition::Full,
            &numbers,
        )
        .unwrap()
    };
    let html = render(Target::Html);
    assert!(
        html.starts_with("Then\n<span class=\"symlab-numbered\" id=\"eq-y\"><math"),
        "{html}"
    );
    assert!(
        html.contains("<span class=\"symlab-equation-number\">(3.1)</span></span>\nholds."),
        "{html}"
    );
    assert_eq!(
        render(Target::Pdf),
        "Then\n$$y = 2$$<!--symlab-equation:eq-y:(3.1)-->\nholds.\n"
    );
}

#[test]
fn page_links_are_relative_to_the_referring_page() {
    let link = |from: &str, to: &str| page_link(Path::new(from), Path::new(to), "eq-x");
    assert_eq!(link("a.md", "a.md"), "#eq-x");
    assert_eq!(link("a.md", "b.md"), "b.html#eq-x");
    assert_eq!(link("part/a.md", "b.md"), "../b.html#eq-x");
    assert_eq!(link("part/a.md", "part/b.md"), "b.html#eq-x");
}

#[test]
fn labelled_outputs_carry_their_number_and_anchor_in_html_and_pdf() {
    let block = scan_chapter("```rust,symlab\nshow!(x, label = \"eq-x\");\n```\n")
        .unwrap()
        .blocks
        .remove(0);
    let one = Formula {
        latex: "1".into(),
        typst: "1".into(),
        text: "1".into(),
    };
    let shown = vec![
        Shown::Record {
            record: Record::Math {
                label: None,
                formula: one.clone(),
                reference_label: Some("eq-x".into()),
            },
        },
        Shown::Record {
            record: Record::Table {
                header: vec![Cell::Math { formula: one }],
                rows: vec![],
                caption: None,
                reference_label: Some("tbl-t".into()),
            },
        },
    ];
    let mut numbers = ChapterNumbers {
        prefix: "4.".into(),
        ..ChapterNumbers::default()
    };
    for (position, label, number) in [(0, "eq-x", "4.2"), (1, "tbl-t", "4.1")] {
        numbers.records.insert(
            (0, position),
            Numbered {
                label: Some(label.into()),
                number: number.into(),
            },
        );
    }
    let html = render_numbered_block(&block, &shown, Target::Html, &numbers).unwrap();
    assert!(
        html.contains("<div class=\"symlab-outputs\" style=\"--symlab-chapter: '4.'\">"),
        "{html}"
    );
    assert!(
        html.contains("<div class=\"symlab-math symlab-numbered\" id=\"eq-x\"><math"),
        "{html}"
    );
    assert!(
        html.contains("<span class=\"symlab-equation-number\">(4.2)</span></div>"),
        "{html}"
    );
    assert!(
        html.contains("<div class=\"symlab-table\" id=\"tbl-t\">"),
        "{html}"
    );
    assert!(
        html.contains(
            "<p class=\"symlab-caption\"><span class=\"symlab-number\">Table 4.1</span></p>"
        ),
        "{html}"
    );
    let pdf = render_numbered_block(&block, &shown, Target::Pdf, &numbers).unwrap();
    assert!(
        pdf.contains(
            "#metadata(none) <eq-x>\n#symlab-numbered-equation(\"(4.2)\", none, $ 1 $)\n\
             #metadata(none) <tbl-t>\n#symlab-table(($1$,), (), caption: none, number: \"4.1\")\n"
        ),
        "{pdf}"
    );
}
