//! No typed-in results in the lab book's prose: every number written in a chapter's prose
//! (outside blocks, inline code, math and inline values `{{ … }}`) is given data, a reference
//! to a numbered part of the lab sheet, or explicitly allowed below with a reason.
//!
//! Given data are the numbers of the chapter's one parameter table: the numeric literals of
//! the block that shows the table named `parameters` (`show!(parameters)`). A result of a
//! computation belongs in an inline value `{{ expr }}`, so that the prose says what the engine
//! computed, not what someone once copied from its output.

use std::ops::Range;
use std::path::{Path, PathBuf};

use mdbook_symlab::blocks::{ChapterScan, scan_chapter};
use pulldown_cmark::{Event, Options, Parser, Tag, TagEnd};

/// Numbers in prose that are neither given data nor references, each with why it may stand
/// there: `(chapter file, the number as written, text right before it, reason)`.
const ALLOWED: &[(&str, &str, &str, &str)] = &[
    (
        "introduction.md",
        "120",
        "the book's default is ",
        "a setting of the preprocessor (its default time limit), not a result",
    ),
    ("symbolic-basics.md", "2", "", "part of a name: the 2-norm"),
    (
        "symbolic-basics.md",
        "5",
        "Dormand–Prince ",
        "part of a name: the orders of the method, Dormand–Prince 5(4)",
    ),
    (
        "symbolic-basics.md",
        "4",
        "Dormand–Prince 5(",
        "part of a name: the orders of the method, Dormand–Prince 5(4)",
    ),
    (
        "symbolic-basics.md",
        "3",
        "a ",
        "part of a word: a 3-D trajectory",
    ),
];

/// Words after which a number refers to a numbered part of the lab sheet or another text, or
/// names a numbered part of a model (the sheet's arm 1 and arm 2).
const REFERENCE_WORDS: &[&str] = &[
    "Exercise",
    "Exercises",
    "Section",
    "Sections",
    "Table",
    "Tables",
    "Figure",
    "Figures",
    "Fig.",
    "Theorem",
    "equation",
    "equations",
    "Equation",
    "Ex",
    "Ex.",
    "§",
    "Chapter",
    "chapter",
    "Lecture",
    "arm",
    "arms",
];

/// One number of a chapter's prose.
#[derive(Debug, Clone, PartialEq)]
struct ProseNumber {
    line: usize,
    text: String,
    before: String,
    /// Whether the number opens a heading (`# 1 System analysis`, `## 1.5.2 …`).
    opens_heading: bool,
}

#[test]
fn every_number_in_the_books_prose_is_given_data_a_reference_or_allowed() {
    let book = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../book");
    let mut chapters: Vec<PathBuf> = std::fs::read_dir(&book)
        .unwrap()
        .map(|entry| entry.unwrap().path())
        .filter(|path| {
            path.extension().is_some_and(|extension| extension == "md")
                && path.file_name().is_some_and(|name| name != "SUMMARY.md")
        })
        .collect();
    chapters.sort();
    assert!(chapters.len() >= 8, "the book's chapters: {chapters:?}");
    let mut typed_in = Vec::new();
    let mut used_allowances = vec![false; ALLOWED.len()];
    for path in &chapters {
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        let text = std::fs::read_to_string(path).unwrap();
        let scan = scan_chapter(&text).unwrap();
        let given = given_data(&scan);
        for number in prose_numbers(&text, &scan) {
            if is_reference(&number) || is_given(&number.text, &given) {
                continue;
            }
            let allowance = ALLOWED.iter().position(|(chapter, allowed, before, _)| {
                *chapter == name && *allowed == number.text && number.before.ends_with(before)
            });
            match allowance {
                Some(index) => used_allowances[index] = true,
                None => typed_in.push(format!(
                    "book/{name}:{}: {} (after \"{}\")",
                    number.line, number.text, number.before
                )),
            }
        }
    }
    assert!(
        typed_in.is_empty(),
        "numbers typed into the prose; write them as inline values {{{{ expr }}}} from the blocks, \
         enter given data in the chapter's parameter table, or allow them in ALLOWED with a reason:\n{}",
        typed_in.join("\n")
    );
    let unused: Vec<_> = ALLOWED
        .iter()
        .zip(&used_allowances)
        .filter(|(_, used)| !**used)
        .map(|(allowance, _)| allowance)
        .collect();
    assert!(
        unused.is_empty(),
        "allowances that no longer match: {unused:?}"
    );
}

#[test]
fn the_scan_finds_typed_in_numbers_and_skips_code_math_inline_values_and_references() {
    let chapter = "# 1.3 Title\n\n```rust,symlab\nlet mut parameters = Table::new([\"p\"]);\nlet g = 9.81;\nshow!(parameters);\n```\n\n\
                   Exercise 1.5 and (1.4) and Sections 1.2–1.4 with g = 9.81 m/s², `x = 7`, $y = 8$, \
                   {{ kappa:.3 }} and κ ≈ 3.36.\n";
    let scan = scan_chapter(chapter).unwrap();
    let numbers = prose_numbers(chapter, &scan);
    let given = given_data(&scan);
    let left: Vec<&str> = numbers
        .iter()
        .filter(|number| !is_reference(number) && !is_given(&number.text, &given))
        .map(|number| number.text.as_str())
        .collect();
    assert_eq!(left, vec!["3.36"], "{numbers:?}");
    assert_eq!(numbers.first().map(|number| number.line), Some(1));
}

/// The numbers of the chapter's parameter table: the numeric literals of the block that shows
/// `parameters`.
fn given_data(scan: &ChapterScan) -> Vec<f64> {
    scan.blocks
        .iter()
        .filter(|block| {
            block
                .lines
                .iter()
                .any(|line| line.trim() == "show!(parameters);")
        })
        .flat_map(|block| block.lines.iter())
        .flat_map(|line| numbers_in(line.split("//").next().unwrap_or("")))
        .filter_map(|(_, number)| number.parse::<f64>().ok())
        .collect()
}

fn is_given(number: &str, given: &[f64]) -> bool {
    number
        .parse::<f64>()
        .is_ok_and(|value| given.contains(&value))
}

/// Whether the number refers to a numbered part: after a reference word (possibly as a list,
/// `Exercises 1.2–1.4`, `Sections 1.5 and 1.6`), in an equation reference `(1.4)`, or at the
/// start of a heading's text.
fn is_reference(number: &ProseNumber) -> bool {
    if number.opens_heading {
        return true;
    }
    // A numbered part as the text of a link: `[1.1 Symbolic basics](…)`.
    if number.before.ends_with('[') && number.text.contains('.') {
        return true;
    }
    // Emphasis, list markers and link brackets around a reference do not count.
    let before = number
        .before
        .trim_end_matches(['*', '_', '[', ' '])
        .trim_end();
    let starts_its_text = before
        .chars()
        .all(|character| !character.is_alphanumeric() && character != '(');
    if starts_its_text && number.text.contains('.') {
        return true;
    }
    if before.ends_with('(') && number.text.contains('.') {
        return true;
    }
    let mut rest = before;
    loop {
        if REFERENCE_WORDS.iter().any(|word| {
            rest.ends_with(word)
                && !rest[..rest.len() - word.len()]
                    .chars()
                    .next_back()
                    .is_some_and(char::is_alphanumeric)
        }) {
            return true;
        }
        // Step back over one list element: a separator and the number before it.
        let Some(stripped) = ["–", ",", " and", " to", " or", "-"]
            .iter()
            .find_map(|separator| rest.strip_suffix(separator))
        else {
            return false;
        };
        let stripped = stripped.trim_end();
        let previous = stripped.trim_end_matches(|character: char| {
            character.is_ascii_digit() || character == '.' || character.is_ascii_lowercase()
        });
        if previous.len() == stripped.len() {
            return false;
        }
        rest = previous.trim_end();
    }
}

/// Every number in the chapter's prose text, with its line and up to 30 characters of the
/// same text before it.
fn prose_numbers(text: &str, scan: &ChapterScan) -> Vec<ProseNumber> {
    let line_starts: Vec<usize> = std::iter::once(0)
        .chain(text.match_indices('\n').map(|(offset, _)| offset + 1))
        .collect();
    let inline_values: Vec<Range<usize>> = scan
        .inline_values
        .iter()
        .map(|value| value.range.clone())
        .collect();
    let mut numbers = Vec::new();
    let mut in_code_block = false;
    let mut in_heading = false;
    let mut text_start: Option<usize> = None;
    let options =
        Options::ENABLE_MATH | Options::ENABLE_TABLES | Options::ENABLE_HEADING_ATTRIBUTES;
    for (event, range) in Parser::new_ext(text, options).into_offset_iter() {
        match event {
            Event::Start(Tag::CodeBlock(_)) => in_code_block = true,
            Event::End(TagEnd::CodeBlock) => in_code_block = false,
            Event::Start(Tag::Heading { .. }) => {
                in_heading = true;
                text_start = Some(range.start)
            }
            Event::End(TagEnd::Heading(_)) => in_heading = false,
            Event::Start(Tag::Paragraph | Tag::Item | Tag::TableCell) => {
                text_start = Some(range.start)
            }
            Event::Text(_) if !in_code_block => {
                if inline_values
                    .iter()
                    .any(|value| value.start <= range.start && range.end <= value.end)
                {
                    continue;
                }
                let piece = &text[range.clone()];
                for (offset, number) in numbers_in(piece) {
                    let start = range.start + offset;
                    if inline_values.iter().any(|value| value.contains(&start)) {
                        continue;
                    }
                    // The text before it, within its paragraph or heading, for the reference
                    // rules and the message.
                    let from = text_start
                        .unwrap_or(range.start)
                        .max(start.saturating_sub(30));
                    let mut from = from.min(start);
                    while !text.is_char_boundary(from) {
                        from += 1;
                    }
                    let before = text[from..start]
                        .trim_start_matches('#')
                        .trim_start()
                        .to_string();
                    numbers.push(ProseNumber {
                        line: line_starts.partition_point(|line_start| *line_start <= start),
                        text: number,
                        opens_heading: in_heading && before.is_empty(),
                        before,
                    });
                }
            }
            _ => {}
        }
    }
    numbers
}

/// The decimal numbers of a piece of text (`3`, `0.81`, `1.5.2`), with their byte offsets;
/// digits inside words (`x1`, `H2O`) are not numbers.
fn numbers_in(piece: &str) -> Vec<(usize, String)> {
    let bytes = piece.as_bytes();
    let mut numbers = Vec::new();
    let mut at = 0;
    while at < bytes.len() {
        if bytes[at].is_ascii_digit() {
            let start = at;
            while at < bytes.len()
                && (bytes[at].is_ascii_digit()
                    || (bytes[at] == b'.' && bytes.get(at + 1).is_some_and(u8::is_ascii_digit)))
            {
                at += 1;
            }
            let inside_word = piece[..start]
                .chars()
                .next_back()
                .is_some_and(|character| character.is_alphabetic() || character == '_');
            if !inside_word {
                numbers.push((start, piece[start..at].to_string()));
            }
        } else {
            at += 1;
        }
    }
    numbers
}
