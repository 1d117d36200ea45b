//! The whole book as one Typst document, and its compilation to PDF.
//!
//! The document is: the settings (`#let symlab-settings = (…)`, from `book.toml`), the layout in
//! `template.typ` (page, fonts, title page, table of contents, the `symlab-*` functions the
//! preprocessor's Typst calls), then every chapter in the order of `SUMMARY.md`, each starting
//! on a new page.
//!
//! **Invariants:** every byte of the generated source belongs to the preamble or to exactly one
//! chapter, and [`TypstDocument`] remembers which, so a Typst diagnostic names the chapter it
//! comes from. Nothing here reads the file system, the environment or the clock: what the
//! document takes from outside the book comes in a [`BuildEnvironment`] (the `disk` module
//! makes the real one), so the PDF is a function of the book and that value.

use std::collections::BTreeMap;
use std::ops::Range;
use std::path::{Path, PathBuf};

use mdbook_renderer::RenderContext;
use mdbook_renderer::book::BookItem;
use typst::WorldExt;
use typst::diag::{Severity, SourceDiagnostic};
use typst::foundations::{Datetime, Smart};
use typst_layout::PagedDocument;

use crate::markdown::{ChapterInput, LinkTargets, convert_chapter, typst_string};
use crate::world::BookWorld;
use crate::{CompiledPdf, PdfError, PdfOptions};

/// The layout of the document (fonts, pages, title page, the `symlab-*` functions).
const TEMPLATE: &str = include_str!("template.typ");

/// Environment variable that fixes the title page's date (and makes builds reproducible).
pub const DATE_ENV: &str = "SYMLAB_PDF_DATE";

/// What a document takes from outside the processed book.
#[derive(Debug, Clone)]
pub struct BuildEnvironment {
    /// A fixed title-page date (`SYMLAB_PDF_DATE`), which beats the `date` option.
    pub fixed_date: Option<String>,
    /// The build's time in seconds since 1970 (UTC), whose day is the date when nothing fixes
    /// one (`SOURCE_DATE_EPOCH`, else the clock).
    pub build_seconds: i64,
    /// What identifies the program that compiles the document, for [`TypstDocument::digest`]:
    /// any rebuild of the program must change it.
    pub program_identity: String,
    /// Reads a file of the book (an image), given its path.
    pub read_file: fn(&Path) -> std::io::Result<Vec<u8>>,
}

/// A generated Typst document, ready to compile.
#[derive(Debug, Clone)]
pub struct TypstDocument {
    /// The Typst source.
    pub source: String,
    /// The chapters' byte ranges in `source`, with their Markdown paths.
    chapters: Vec<(Range<usize>, PathBuf)>,
    /// Images by virtual path.
    files: BTreeMap<String, Vec<u8>>,
    /// The date `datetime.today()` gives.
    today: Datetime,
    /// The compiling program's identity (see [`BuildEnvironment::program_identity`]).
    program_identity: String,
}

/// Turns a processed book into one Typst document.
pub fn book_to_typst(
    context: &RenderContext,
    options: &PdfOptions,
    environment: &BuildEnvironment,
) -> Result<TypstDocument, PdfError> {
    let config = &context.config;
    let (date_text, today) = resolve_date(options.date.as_deref(), environment);
    let title = options
        .title
        .clone()
        .or_else(|| config.book.title.clone())
        .unwrap_or_else(|| "Untitled".to_string());
    let authors = options
        .authors
        .clone()
        .unwrap_or_else(|| config.book.authors.clone());
    let authors: Vec<String> = authors.iter().map(|author| typst_string(author)).collect();
    let optional = |text: &Option<String>| {
        text.as_deref()
            .map(typst_string)
            .unwrap_or_else(|| "none".to_string())
    };
    let mut source = format!(
        "#let symlab-settings = (\n  title: {},\n  subtitle: {},\n  authors: ({}),\n  affiliation: {},\n  date: {},\n  paper: {},\n  font-size: {}pt,\n  language: {},\n)\n",
        typst_string(&title),
        optional(&options.subtitle),
        if authors.is_empty() {
            String::new()
        } else {
            format!("{},", authors.join(", "))
        },
        optional(&options.affiliation),
        typst_string(&date_text),
        typst_string(&options.paper),
        options.font_size,
        typst_string(config.book.language.as_deref().unwrap_or("en")),
    );
    source.push_str(TEMPLATE);

    let chapters: Vec<_> = context
        .book
        .iter()
        .filter_map(|item| match item {
            BookItem::Chapter(chapter) => Some(chapter),
            _ => None,
        })
        .filter(|chapter| chapter.path.is_some())
        .collect();
    let mut targets = LinkTargets::default();
    for chapter in &chapters {
        if let Some(path) = chapter_path(chapter) {
            targets.add_chapter(&path, &chapter.content);
        }
    }
    let source_directory = context.root.join(&config.book.src);
    let mut problems = Vec::new();
    let mut files = BTreeMap::new();
    let mut ranges = Vec::new();
    for item in context.book.iter() {
        let chapter = match item {
            BookItem::Chapter(chapter) if chapter.path.is_some() => chapter,
            BookItem::PartTitle(part) => {
                source.push_str(&format!(
                    "\n#pagebreak(weak: true)\n#heading(level: 1)[{}]\n",
                    crate::markdown::escape_markup(part)
                ));
                continue;
            }
            _ => continue,
        };
        let Some(path) = chapter_path(chapter) else {
            continue;
        };
        let number = chapter.number.as_ref().map(|number| number.to_string());
        let title_level = chapter
            .number
            .as_ref()
            .map_or(1, |number| number.len().max(1));
        let input = ChapterInput {
            content: &chapter.content,
            source_path: &path,
            title_level,
            number,
            include_code: options.include_code,
        };
        let book_path = Path::new(&config.book.src).join(&path);
        match convert_chapter(&input, &targets) {
            Ok(converted) => {
                for image in &converted.images {
                    let file = source_directory.join(&image.source);
                    match (environment.read_file)(&file) {
                        Ok(bytes) => {
                            files.insert(image.virtual_path.clone(), bytes);
                        }
                        Err(error) => problems.push(format!(
                            "{}: the image {} cannot be read: {error}",
                            book_path.display(),
                            image.source.display()
                        )),
                    }
                }
                // Figures are numbered per chapter, as each HTML page numbers its own.
                source.push_str(
                    "\n#pagebreak(weak: true)\n#counter(figure.where(kind: image)).update(0)\n",
                );
                let start = source.len();
                source.push_str(&converted.markup);
                ranges.push((start..source.len(), book_path));
            }
            Err(chapter_problems) => {
                for problem in chapter_problems {
                    problems.push(format!(
                        "{}:{}: {}",
                        book_path.display(),
                        problem.line,
                        problem.message
                    ));
                }
            }
        }
    }
    if !problems.is_empty() {
        return Err(PdfError::Chapters(problems));
    }
    Ok(TypstDocument {
        source,
        chapters: ranges,
        files,
        today,
        program_identity: environment.program_identity.clone(),
    })
}

fn chapter_path(chapter: &mdbook_renderer::book::Chapter) -> Option<PathBuf> {
    chapter.source_path.clone().or_else(|| chapter.path.clone())
}

impl TypstDocument {
    /// A digest of everything the PDF is made from — the source, the images, the date, and
    /// the program that compiles it — for deciding whether a PDF on disk is current.
    pub fn digest(&self) -> String {
        use std::hash::{DefaultHasher, Hash, Hasher};
        // The hasher's output is only compared with digests written by the same program, so it
        // need not be stable across Rust versions.
        let mut hasher = DefaultHasher::new();
        self.source.hash(&mut hasher);
        self.files.hash(&mut hasher);
        format!("{:?}", self.today).hash(&mut hasher);
        self.program_identity.hash(&mut hasher);
        format!("{:016x}", hasher.finish())
    }

    /// Compiles the document to PDF.
    pub fn compile(&self) -> Result<CompiledPdf, PdfError> {
        let world = BookWorld::new(self.source.clone(), self.files.clone(), self.today);
        let warned = typst::compile::<PagedDocument>(&world);
        let warnings: Vec<String> = warned
            .warnings
            .iter()
            .map(|warning| self.describe(&world, warning))
            .collect();
        let document = warned.output.map_err(|errors| {
            PdfError::Typst(
                errors
                    .iter()
                    .filter(|error| error.severity == Severity::Error)
                    .map(|error| self.describe(&world, error))
                    .collect(),
            )
        })?;
        let pdf_options = typst_pdf::PdfOptions {
            ident: Smart::Custom("symlab-book".to_string()),
            creator: Smart::Custom(Some("symlab".to_string())),
            ..typst_pdf::PdfOptions::default()
        };
        let bytes = typst_pdf::pdf(&document, &pdf_options).map_err(|errors| {
            PdfError::Typst(
                errors
                    .iter()
                    .map(|error| self.describe(&world, error))
                    .collect(),
            )
        })?;
        Ok(CompiledPdf {
            bytes,
            n_pages: document.pages().len(),
            warnings,
        })
    }

    /// A diagnostic as `chapter: message (Typst line N: …)`, or as a layout problem when it
    /// comes from the preamble.
    fn describe(&self, world: &BookWorld, diagnostic: &SourceDiagnostic) -> String {
        let mut text = diagnostic.message.to_string();
        for hint in &diagnostic.hints {
            text.push_str(&format!("; hint: {}", hint.v));
        }
        let Some(range) = world.range(diagnostic.span) else {
            return text;
        };
        let source = world.main_source();
        let line = source
            .lines()
            .byte_to_line(range.start)
            .map_or(0, |line| line + 1);
        let line_text = source
            .text()
            .lines()
            .nth(line.saturating_sub(1))
            .unwrap_or("")
            .trim();
        let excerpt: String = line_text.chars().take(120).collect();
        match self
            .chapters
            .iter()
            .find(|(chapter_range, _)| chapter_range.contains(&range.start))
        {
            Some((_, path)) => format!(
                "{}: {text} (generated Typst line {line}: {excerpt})",
                path.display()
            ),
            None => format!("the PDF layout: {text} (generated Typst line {line}: {excerpt})"),
        }
    }
}

/// The title page's date text and Typst's "today": the environment's fixed date, else the
/// `date` option, else the day of the build.
fn resolve_date(option: Option<&str>, environment: &BuildEnvironment) -> (String, Datetime) {
    let fixed = environment
        .fixed_date
        .clone()
        .filter(|date| !date.trim().is_empty())
        .or_else(|| option.map(str::to_string));
    let (year, month, day) = civil_from_days(environment.build_seconds.div_euclid(86_400));
    let build_day = Datetime::from_ymd(year as i32, month as u8, day as u8)
        .expect("a civil date is a valid date");
    match fixed {
        Some(text) => {
            let today = parse_iso_date(&text).unwrap_or(build_day);
            let shown = match parse_iso_date(&text) {
                Some(_) => long_date(&text),
                None => text.clone(),
            };
            (shown, today)
        }
        None => (
            format!("{day} {} {year}", MONTHS[(month - 1) as usize]),
            build_day,
        ),
    }
}

const MONTHS: [&str; 12] = [
    "January",
    "February",
    "March",
    "April",
    "May",
    "June",
    "July",
    "August",
    "September",
    "October",
    "November",
    "December",
];

fn iso_parts(text: &str) -> Option<(i64, u32, u32)> {
    let mut parts = text.trim().splitn(3, '-');
    let year = parts.next()?.parse().ok()?;
    let month: u32 = parts.next()?.parse().ok()?;
    let day: u32 = parts.next()?.parse().ok()?;
    ((1..=12).contains(&month) && (1..=31).contains(&day)).then_some((year, month, day))
}

fn parse_iso_date(text: &str) -> Option<Datetime> {
    let (year, month, day) = iso_parts(text)?;
    Datetime::from_ymd(i32::try_from(year).ok()?, month as u8, day as u8)
}

/// `2026-12-12` as `12 December 2026`.
fn long_date(text: &str) -> String {
    match iso_parts(text) {
        Some((year, month, day)) => format!("{day} {} {year}", MONTHS[(month - 1) as usize]),
        None => text.to_string(),
    }
}

/// The proleptic Gregorian date of a day number counted from 1970-01-01 (Howard Hinnant's
/// `civil_from_days`, from his paper "chrono-Compatible Low-Level Date Algorithms").
fn civil_from_days(days: i64) -> (i64, u32, u32) {
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let day_of_era = z.rem_euclid(146_097);
    let year_of_era =
        (day_of_era - day_of_era / 1460 + day_of_era / 36_524 - day_of_era / 146_096) / 365;
    let day_of_year = day_of_era - (365 * year_of_era + year_of_era / 4 - year_of_era / 100);
    let month_index = (5 * day_of_year + 2) / 153;
    let day = (day_of_year - (153 * month_index + 2) / 5 + 1) as u32;
    let month = if month_index < 10 {
        month_index + 3
    } else {
        month_index - 9
    } as u32;
    let year = year_of_era + era * 400 + i64::from(month <= 2);
    (year, month, day)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn civil_dates_from_day_numbers() {
        // Day numbers counted by hand from 1970-01-01: 2000-03-01 is 11017 days later
        // (30 years of 365 days, 7 leap days, 59 days of 2000 before March).
        assert_eq!(civil_from_days(0), (1970, 1, 1));
        assert_eq!(civil_from_days(11_016), (2000, 2, 29));
        assert_eq!(civil_from_days(11_017), (2000, 3, 1));
        assert_eq!(civil_from_days(-1), (1969, 12, 31));
        assert_eq!(civil_from_days(365), (1971, 1, 1));
    }

    #[test]
    fn an_iso_date_is_printed_in_words_and_other_text_as_written() {
        assert_eq!(long_date("2026-12-12"), "12 December 2026");
        assert_eq!(long_date("Winter term"), "Winter term");
        assert!(parse_iso_date("2026-02-30").is_none());
    }

    #[test]
    fn the_date_comes_from_the_environment_then_the_option_then_the_build_day() {
        let environment = |fixed: Option<&str>| BuildEnvironment {
            fixed_date: fixed.map(str::to_string),
            // 2000-03-01, one hour after midnight (the day number is checked above).
            build_seconds: 11_017 * 86_400 + 3_600,
            program_identity: String::new(),
            read_file: |_| Err(std::io::ErrorKind::NotFound.into()),
        };
        let shown =
            |option: Option<&str>, fixed: Option<&str>| resolve_date(option, &environment(fixed)).0;
        assert_eq!(
            shown(Some("Winter term"), Some("2026-12-12")),
            "12 December 2026"
        );
        assert_eq!(shown(Some("Winter term"), None), "Winter term");
        assert_eq!(shown(None, None), "1 March 2000");
        assert_eq!(shown(None, Some("  ")), "1 March 2000");
    }
}
