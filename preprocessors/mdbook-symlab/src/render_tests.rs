//! Unit tests of `render.rs`: blocks and their outputs as Markdown and HTML for each target,
//! and what each edition keeps.

use super::*;
use crate::blocks::scan_chapter;

fn block(source: &str) -> SymlabBlock {
    scan_chapter(source).unwrap().blocks.remove(0)
}

#[test]
fn a_handout_section_is_left_out_of_the_full_book_and_kept_without_markers_in_the_handout() {
    let content = "# Sheet\n\n::: handout\nThese are the tasks.\n:::\n\n::: solution\nThis is the answer.\n:::\n\nThe end.\n";
    let scan = scan_chapter(content).unwrap();
    for target in [Target::Html, Target::Pdf] {
        let full = render_chapter(content, &scan, None, target, Edition::Full).unwrap();
        let handout = render_chapter(content, &scan, None, target, Edition::Handout).unwrap();
        assert!(!full.contains("These are the tasks"), "{full}");
        assert!(full.contains("This is the answer"), "{full}");
        assert!(handout.contains("These are the tasks"), "{handout}");
        assert!(!handout.contains("This is the answer"), "{handout}");
        assert!(!handout.contains(":::"), "{handout}");
        assert!(full.contains("The end.") && handout.contains("The end."));
    }
}

/// A chapter with a given-data block, a solution block, a solution section holding a
/// block and math, and a task after it; each block printed one line.
fn chapter_with_solutions() -> (String, ChapterScan, ChapterOutputs) {
    let content = "# Task sheet\n\nGiven $a = 2$.\n\n```rust,symlab\nlet given = 2;\n```\n\n\
                   ```rust,symlab,solution\nlet answer = given * 21;\n```\n\n\
                   ::: solution\nThe answer is $a \\cdot 21$.\n\n```rust,symlab\nprintln!(\"{answer}\");\n```\n:::\n\n\
                   ## Next task\n\nUse $b$.\n"
        .to_string();
    let scan = scan_chapter(&content).unwrap();
    let printed = |text: &str| {
        vec![Shown::Text {
            text: format!("{text}\n"),
        }]
    };
    let outputs = ChapterOutputs {
        blocks: vec![
            printed("given data"),
            printed("solution value"),
            printed("42"),
        ],
    };
    (content, scan, outputs)
}

#[test]
fn the_handout_leaves_out_solution_blocks_and_sections_and_keeps_the_task() {
    let (content, scan, outputs) = chapter_with_solutions();
    for target in [Target::Html, Target::Pdf] {
        let handout =
            render_chapter(&content, &scan, Some(&outputs), target, Edition::Handout).unwrap();
        for leaked in ["answer", "solution value", "42", "cdot", ":::", "Solution"] {
            assert!(
                !handout.contains(leaked),
                "{target:?}: {leaked} in\n{handout}"
            );
        }
        for kept in [
            "# Task sheet",
            "let given = 2;",
            "given data",
            "## Next task",
        ] {
            assert!(
                handout.contains(kept),
                "{target:?}: {kept} missing in\n{handout}"
            );
        }
    }
    let pdf = render_chapter(
        &content,
        &scan,
        Some(&outputs),
        Target::Pdf,
        Edition::Handout,
    )
    .unwrap();
    // The text after the section is line 20 of the source (a blank line before "## Next task").
    assert!(
        pdf.contains("<!-- symlab-source-line 20 -->\n\n\n## Next task"),
        "{pdf}"
    );
}

#[test]
fn later_figures_keep_their_full_book_numbers_in_the_handout() {
    let content = "```rust,symlab\ngiven();\n```\n\n```rust,symlab,solution\nsolved();\n```\n\n\
                   ::: solution\n```rust,symlab\nalso_solved();\n```\n:::\n\n```rust,symlab\nlast();\n```\n";
    let scan = crate::blocks::scan_chapter(content).unwrap();
    let figure = |caption: &str| {
        vec![Shown::Record {
            record: Record::Figure {
                svg: "<svg xmlns=\"http://www.w3.org/2000/svg\"/>".into(),
                caption: Some(caption.into()),
                reference_label: None,
            },
        }]
    };
    let outputs = ChapterOutputs {
        blocks: vec![
            figure("given"),
            figure("solved"),
            figure("also solved"),
            figure("last"),
        ],
    };
    // The figures counted before the last one's caption: in the HTML each `<figure` or
    // counter step, in the PDF each `#symlab-figure` call (a step included).
    let counted_before_last =
        |page: &str, mark: &str| page[..page.find("last").unwrap()].matches(mark).count();
    for (target, marks) in [
        (Target::Html, &["<figure", "symlab-figure-removed"][..]),
        (Target::Pdf, &["#symlab-figure"][..]),
    ] {
        let full = render_chapter(content, &scan, Some(&outputs), target, Edition::Full).unwrap();
        let handout =
            render_chapter(content, &scan, Some(&outputs), target, Edition::Handout).unwrap();
        assert!(!handout.contains("solved"), "{handout}");
        let count = |page: &str| -> usize {
            marks
                .iter()
                .map(|mark| counted_before_last(page, mark))
                .sum()
        };
        assert_eq!(count(&full), 3, "{target:?}: {full}");
        assert_eq!(count(&handout), 3, "{target:?}: {handout}");
    }
}

#[test]
fn the_full_book_keeps_and_marks_every_solution_part() {
    let (content, scan, outputs) = chapter_with_solutions();
    let html =
        render_chapter(&content, &scan, Some(&outputs), Target::Html, Edition::Full).unwrap();
    for kept in [
        "let answer = given * 21;",
        "solution value",
        "42",
        "<mo>⋅</mo>",
    ] {
        assert!(html.contains(kept), "{kept} missing in\n{html}");
    }
    assert_eq!(
        html.matches("<div class=\"symlab-solution\">").count(),
        2,
        "{html}"
    );
    assert_eq!(html.matches(">Solution</p>").count(), 1, "{html}");
    assert!(!html.contains(":::"), "{html}");
    let pdf = render_chapter(&content, &scan, Some(&outputs), Target::Pdf, Edition::Full).unwrap();
    assert!(pdf.contains("42") && !pdf.contains(":::"), "{pdf}");
    assert!(pdf.contains("\n**Solution.**\nThe answer is"), "{pdf}");
}

#[test]
fn hidden_lines_are_removed_and_outputs_follow_the_code() {
    let block = block("```rust,symlab\n# let hidden = 1;\nshow!(hidden);\n```\n");
    let shown = vec![Shown::Text {
        text: "<b>printed</b>\n".into(),
    }];
    let html = render_block(&block, &shown, Target::Html).unwrap();
    assert!(
        html.contains("```rust,noplayground\nshow!(hidden);\n```"),
        "{html}"
    );
    assert!(!html.contains("let hidden"), "{html}");
    assert!(html.contains("&lt;b&gt;printed&lt;/b&gt;"), "{html}");
}

#[test]
fn a_hidden_block_shows_only_its_outputs() {
    let block = block("```rust,symlab,hide\nshow!(1);\n```\n");
    let shown = vec![Shown::Record {
        record: Record::Math {
            label: None,
            formula: Formula {
                latex: "1".into(),
                typst: "1".into(),
                text: "1".into(),
            },
            reference_label: None,
        },
    }];
    let html = render_block(&block, &shown, Target::Html).unwrap();
    assert!(!html.contains("show!"), "{html}");
    assert!(html.contains("<math"), "{html}");
}

#[test]
fn the_test_renderer_gets_ignored_code_only() {
    let block = block("```rust,symlab,hide\nshow!(1);\n```\n");
    let rendered = render_block(&block, &[], Target::CodeOnly).unwrap();
    assert!(
        rendered.contains("```rust,ignore\nshow!(1);\n```"),
        "{rendered}"
    );
}

#[test]
fn an_animated_figure_is_an_animation_with_a_pause_control_in_html_and_a_filmstrip_in_pdf() {
    let record = Record::AnimatedFigure {
        svg: "<svg id=\"a\">\n\n<style>@keyframes a-f{}</style>\n<g class=\"f\"></g>\n</svg>\n"
            .into(),
        still_frames: vec![
            symlab_outputs::FilmstripFrame {
                svg: "<svg>first</svg>".into(),
                label: "t = 0.00 s".into(),
            },
            symlab_outputs::FilmstripFrame {
                svg: "<svg>\"last\"</svg>".into(),
                label: "t = 2.00 s".into(),
            },
        ],
        caption: Some("Two <swings>".into()),
        reference_label: None,
    };
    let html = render_record(&record).unwrap();
    assert!(html.contains("@keyframes a-f"), "{html}");
    assert!(html.contains("<input type=\"checkbox\">"), "{html}");
    assert!(
        !html.contains("\n\n"),
        "no blank line ends the raw HTML block: {html}"
    );
    assert!(
        html.contains("<figcaption>Two &lt;swings&gt;</figcaption>"),
        "{html}"
    );
    assert!(
        !html.contains("first"),
        "the still frames are for print only: {html}"
    );
    let block = block("```rust,symlab\nshow!(x);\n```\n");
    let pdf = render_block(&block, &[Shown::Record { record }], Target::Pdf).unwrap();
    assert!(
        pdf.contains(
            "#symlab-filmstrip(((\"<svg>first</svg>\", \"t = 0.00 s\"), (\"<svg>\\\"last\\\"</svg>\", \"t = 2.00 s\"),), caption: \"Two <swings>\")"
        ),
        "{pdf}"
    );
    assert!(!pdf.contains("keyframes"), "{pdf}");
}

#[test]
fn html_in_tables_and_labels_is_text() {
    let record = Record::Table {
        header: vec![Cell::Text {
            text: "<script>alert(1)</script>".into(),
        }],
        rows: vec![],
        caption: None,
        reference_label: None,
    };
    let html = render_record(&record).unwrap();
    assert!(!html.contains("<script>"), "{html}");
}

#[test]
fn code_cells_are_code_in_html_and_raw_in_the_pdf() {
    let record = Record::Table {
        header: vec![Cell::Text {
            text: "call".into(),
        }],
        rows: vec![vec![Cell::Code {
            code: "a.b(\"<c>\")".into(),
        }]],
        caption: None,
        reference_label: None,
    };
    let html = render_record(&record).unwrap();
    assert!(
        html.contains("<td><code>a.b(&quot;&lt;c&gt;&quot;)</code></td>"),
        "{html}"
    );
    let block = block("```rust,symlab\nshow!(table);\n```\n");
    let shown = vec![Shown::Record { record }];
    let pdf = render_block(&block, &shown, Target::Pdf).unwrap();
    assert!(
        pdf.contains("#symlab-table((\"call\",), ((raw(\"a.b(\\\"<c>\\\")\"),),)"),
        "{pdf}"
    );
}

#[test]
fn the_pdf_renderer_gets_the_engines_typst_and_no_latex() {
    let block = block("```rust,symlab\n# let hidden = 1;\nshow!(x);\n```\n");
    let formula = Formula {
        latex: "\\frac{47}{31}".into(),
        typst: "47/31".into(),
        text: "47/31".into(),
    };
    let shown = vec![
        Shown::Record {
            record: Record::Math {
                label: Some(Formula {
                    latex: "x_{1}".into(),
                    typst: "x_1".into(),
                    text: "x1".into(),
                }),
                formula: formula.clone(),
                reference_label: None,
            },
        },
        Shown::Text {
            text: "say \"hi\"\n".into(),
        },
        Shown::Record {
            record: Record::Markdown {
                markdown: format!("So {} and $x$.", math_placeholder(0)),
                inline_math: vec![Formula {
                    typst: "a->b".into(),
                    ..formula.clone()
                }],
            },
        },
    ];
    let rendered = render_block(&block, &shown, Target::Pdf).unwrap();
    assert!(
        rendered.contains("```rust,symlab-source\nshow!(x);\n```"),
        "{rendered}"
    );
    assert!(
        rendered.contains("```symlab-typst\n#symlab-equation($ x_1 $, $ 47/31 $)\n#symlab-output(\"say \\\"hi\\\"\")\n```"),
        "{rendered}"
    );
    assert!(
        rendered.contains("So <!--symlab-typst:a%2D%3Eb--> and $x$."),
        "{rendered}"
    );
    assert!(!rendered.contains("frac"), "{rendered}");
}

#[test]
fn typst_strings_hold_any_text() {
    assert_eq!(typst_string("a\"b\\c\nd"), "\"a\\\"b\\\\c\\nd\"");
    assert_eq!(
        symlab_outputs::pdf_exchange::inline_typst_comment("50% <-->\n"),
        "<!--symlab-typst:50%25 %3C%2D%2D%3E%0A-->"
    );
}

#[test]
fn inline_math_placeholders_become_mathml() {
    let record = Record::Markdown {
        markdown: format!("The value is {} and $x_1$.", math_placeholder(0)),
        inline_math: vec![Formula {
            latex: "\\frac{47}{31}".into(),
            typst: "47/31".into(),
            text: "47/31".into(),
        }],
    };
    let html = render_record(&record).unwrap();
    assert!(html.contains("<mfrac>"), "{html}");
    assert!(!html.contains('$'), "{html}");
}
