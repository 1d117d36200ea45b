//! The output channel of a chapter program: block boundaries, shown values, failures.
//!
//! The preprocessor generates a `main` that calls [`run_chapter`] with the chapter's blocks in
//! order, each preceded by [`begin_block`]. Everything shown goes to standard output as
//! [`Record`] lines (see `symlab_outputs`), interleaved in order with plain `println!` text.
//!
//! **Invariant:** a record is written with standard output locked and flushed, so a record
//! never lands in the middle of another write and every record before a crash is delivered.
//! Exactly one of `ChapterEnd` or `Failure` ends a program that is not killed from outside.

use std::cell::{Cell as StdCell, RefCell};
use std::fmt;
use std::io::Write;
use std::panic::{self, AssertUnwindSafe};

use symlab_outputs::{
    FailureKind, Formula, ProgramLocation, Record, encode_record, math_placeholder,
};

use crate::figure::Figure;
use crate::table::Table;
use crate::typeset::{Typeset, label_formula};

/// The error type of a block: any error can be returned from a block with `?`.
pub type BlockError = Box<dyn std::error::Error + Send + Sync + 'static>;

/// What a chapter (and an `expect_error` block) returns.
pub type BlockResult = Result<(), BlockError>;

thread_local! {
    static EXPECTING_FAILURE: StdCell<bool> = const { StdCell::new(false) };
    static LAST_PANIC_MESSAGE: RefCell<Option<String>> = const { RefCell::new(None) };
    static INLINE_MATH: RefCell<Option<Vec<Formula>>> = const { RefCell::new(None) };
}

/// Writes one record to standard output.
///
/// When the program does not run under the preprocessor (the stream variable is unset), the
/// record is printed in a readable text form instead, so a chapter program can be run by hand.
pub fn emit(record: &Record) {
    let mut stdout = std::io::stdout().lock();
    let line = if std::env::var_os(symlab_outputs::STREAM_ENV).is_some() {
        encode_record(record)
    } else {
        readable(record)
    };
    // A closed standard output means the preprocessor is gone; there is nobody left to tell.
    let _ = stdout.write_all(line.as_bytes());
    let _ = stdout.flush();
}

fn readable(record: &Record) -> String {
    match record {
        Record::BlockStart { block } => format!("--- block {block}\n"),
        Record::Math {
            label: Some(label),
            formula,
            ..
        } => format!("{} = {}\n", label.text, formula.text),
        Record::Math {
            label: None,
            formula,
            ..
        } => format!("{}\n", formula.text),
        Record::Text { text } => format!("{text}\n"),
        Record::Markdown {
            markdown,
            inline_math,
        } => {
            let mut text = markdown.clone();
            for (index, formula) in inline_math.iter().enumerate() {
                text = text.replace(&math_placeholder(index), &formula.text);
            }
            format!("{text}\n")
        }
        Record::Table { header, rows, .. } => {
            format!("[table: {} columns, {} rows]\n", header.len(), rows.len())
        }
        Record::Figure { .. } => "[figure]\n".to_string(),
        Record::AnimatedFigure { .. } => "[animated figure]\n".to_string(),
        Record::Failure { message, .. } => format!("error: {message}\n"),
        Record::ExpectedFailure { message } => format!("expected error: {message}\n"),
        Record::UnexpectedSuccess => "error: the block was expected to fail\n".to_string(),
        Record::InlineValue { inline, content } => match content {
            symlab_outputs::InlineContent::Math { formula } => {
                format!("inline value {inline}: {}\n", formula.text)
            }
            symlab_outputs::InlineContent::Text { text } => {
                format!("inline value {inline}: {text}\n")
            }
        },
        Record::ChapterEnd => String::new(),
    }
}

/// Marks the start of block `block` (0-based, in Markdown order).
pub fn begin_block(block: usize) {
    emit(&Record::BlockStart { block });
}

/// Runs a chapter: installs the panic reporter, runs the blocks, reports how it ended and
/// exits the process with 0 (all blocks ran) or 1 (a block failed).
pub fn run_chapter(chapter: fn() -> BlockResult) -> ! {
    panic::set_hook(Box::new(|info| {
        let message = panic_message(info.payload());
        if EXPECTING_FAILURE.with(StdCell::get) {
            LAST_PANIC_MESSAGE.with(|last| *last.borrow_mut() = Some(message));
            return;
        }
        let location = info.location().map(|location| ProgramLocation {
            file: location.file().to_string(),
            line: location.line(),
            column: location.column(),
        });
        emit(&Record::Failure {
            failure: FailureKind::Panic,
            message,
            location,
        });
    }));
    match panic::catch_unwind(chapter) {
        Ok(Ok(())) => {
            emit(&Record::ChapterEnd);
            std::process::exit(0)
        }
        Ok(Err(error)) => {
            emit(&Record::Failure {
                failure: FailureKind::Returned,
                message: error_chain(error.as_ref()),
                location: None,
            });
            std::process::exit(1)
        }
        Err(_) => std::process::exit(1),
    }
}

/// Runs an `expect_error` block: it must fail (return an error or panic). Its error becomes
/// its output; success is reported as a failure of the chapter.
pub fn expect_failure(block: impl FnOnce() -> BlockResult) {
    EXPECTING_FAILURE.with(|expecting| expecting.set(true));
    let outcome = panic::catch_unwind(AssertUnwindSafe(block));
    EXPECTING_FAILURE.with(|expecting| expecting.set(false));
    match outcome {
        Ok(Ok(())) => emit(&Record::UnexpectedSuccess),
        Ok(Err(error)) => emit(&Record::ExpectedFailure {
            message: error_chain(error.as_ref()),
        }),
        Err(payload) => {
            let message = LAST_PANIC_MESSAGE
                .with(|last| last.borrow_mut().take())
                .unwrap_or_else(|| panic_message(payload.as_ref()));
            emit(&Record::ExpectedFailure { message });
        }
    }
}

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(text) = payload.downcast_ref::<&str>() {
        (*text).to_string()
    } else if let Some(text) = payload.downcast_ref::<String>() {
        text.clone()
    } else {
        "the block panicked with a value that is not text".to_string()
    }
}

fn error_chain(error: &(dyn std::error::Error + 'static)) -> String {
    let mut message = error.to_string();
    let mut source = error.source();
    while let Some(cause) = source {
        message.push_str(": ");
        message.push_str(&cause.to_string());
        source = cause.source();
    }
    message
}

/// A value that `show!` can display.
///
/// Implemented for every [`Typeset`] value (a formula), for strings (text), [`Table`] and
/// [`Figure`]. Implement [`to_record`](Show::to_record), the only required method.
pub trait Show {
    /// The record that displays this value, with the label `show!` was given.
    fn to_record(&self, label: Option<&str>) -> Record;
}

impl<T: Typeset + ?Sized> Show for T {
    fn to_record(&self, label: Option<&str>) -> Record {
        Record::Math {
            label: label.map(label_formula),
            formula: self.typeset_display(),
            reference_label: None,
        }
    }
}

impl Show for str {
    fn to_record(&self, label: Option<&str>) -> Record {
        let text = match label {
            Some(label) => format!("{label}: {self}"),
            None => self.to_string(),
        };
        Record::Text { text }
    }
}

impl Show for &str {
    fn to_record(&self, label: Option<&str>) -> Record {
        (**self).to_record(label)
    }
}

impl Show for String {
    fn to_record(&self, label: Option<&str>) -> Record {
        self.as_str().to_record(label)
    }
}

impl Show for Table {
    fn to_record(&self, _label: Option<&str>) -> Record {
        self.to_record()
    }
}

impl Show for Figure {
    fn to_record(&self, _label: Option<&str>) -> Record {
        self.to_record()
    }
}

/// A plot is shown as a figure captioned with its title (drawn without it, so the title
/// appears once), or with its accessible name when it has no title.
macro_rules! show_plot {
    ($($plot:ty),* $(,)?) => {$(
        impl Show for $plot {
            fn to_record(&self, _label: Option<&str>) -> Record {
                let caption = self
                    .title_text()
                    .map(str::to_string)
                    .unwrap_or_else(|| self.accessible_name());
                plot_record(self.to_svg_without_title(), caption)
            }
        }
    )*};
}

show_plot!(
    symlab_plot::LinePlot,
    symlab_plot::TrajectoryPlot3,
    symlab_plot::PoleZeroPlot,
    symlab_plot::BodePlot,
    symlab_plot::PhasePortraitPlot,
);

/// A drawn plot becomes a figure; a plot that cannot be drawn fails its block with the
/// reason (the preprocessor stops the build at the first failure record).
fn plot_record(drawn: Result<String, symlab_plot::PlotError>, caption: String) -> Record {
    match drawn {
        Ok(svg) => Record::Figure {
            svg,
            caption: Some(caption),
            reference_label: None,
        },
        Err(error) => Record::Failure {
            failure: FailureKind::Returned,
            message: error.to_string(),
            location: None,
        },
    }
}

/// What `show!` calls.
pub fn show_value<T: Show + ?Sized>(label: Option<&dyn AsRef<str>>, value: &T) {
    emit(&value.to_record(label.map(|label| label.as_ref())));
}

/// What `show!(…, label = "eq-name")` calls: shows the value with a cross-reference label, so
/// that it is numbered and prose can refer to it as `@eq-name` (`fig-…` for a figure, `tbl-…`
/// for a table). A value shown as text or prose cannot carry one; the block fails saying so.
pub fn show_labelled_value<T: Show + ?Sized>(
    label: Option<&dyn AsRef<str>>,
    value: &T,
    reference_label: &str,
) {
    let record = value.to_record(label.map(|label| label.as_ref()));
    emit(&labelled_record(record, reference_label));
}

/// `record` with `reference_label`, or the failure that says why it cannot carry one.
fn labelled_record(record: Record, reference_label: &str) -> Record {
    record
        .with_reference_label(reference_label)
        .unwrap_or_else(|| Record::Failure {
            failure: FailureKind::Returned,
            message: format!(
                "`label = \"{reference_label}\"` is on a value shown as text; only formulas, figures and tables are numbered and can be referred to"
            ),
            location: None,
        })
}

/// Shows the entries of `matrix` as one display of aligned equations `name_ij = entry`
/// (`name_i` for a column or a row), for matrices too wide to read as one formula: the equals
/// signs stand under one another and a long entry continues on indented lines, broken at + or
/// −. Zero entries are left out, and a last line says so when there were any.
pub fn show_entries(name: &str, matrix: &symlab_cas::Matrix) {
    show_entries_of(name, matrix, None);
}

/// [`show_entries`] with a cross-reference label (`eq-…`) on the display of the entries, which
/// numbers it so that prose can refer to it as `@eq-…`.
pub fn show_entries_labelled(name: &str, matrix: &symlab_cas::Matrix, reference_label: &str) {
    show_entries_of(name, matrix, Some(reference_label));
}

fn show_entries_of(name: &str, matrix: &symlab_cas::Matrix, reference_label: Option<&str>) {
    let labelled = labelled_entries(name, matrix);
    let n_zero = matrix.n_rows() * matrix.n_cols() - labelled.len();
    if !labelled.is_empty() {
        emit(&Record::Math {
            label: None,
            formula: aligned_entries_formula(&labelled),
            reference_label: reference_label.map(str::to_string),
        });
    }
    if n_zero > 0 {
        let text = format!("The other {n_zero} entries of {name} are 0.");
        show_value(None, text.as_str());
    }
}

/// The labelled entries as one formula of aligned equations, in LaTeX, Typst and text (one
/// equation per line).
fn aligned_entries_formula(labelled: &[(String, symlab_cas::Expr)]) -> Formula {
    let labels: Vec<Formula> = labelled
        .iter()
        .map(|(label, _)| label_formula(label))
        .collect();
    let rows = |pick: fn(&Formula) -> &String| -> Vec<(String, symlab_cas::Expr)> {
        labels
            .iter()
            .zip(labelled)
            .map(|(label, (_, entry))| (pick(label).clone(), *entry))
            .collect()
    };
    let width = symlab_cas::DISPLAY_LINE_WIDTH;
    Formula {
        latex: symlab_cas::print_latex_aligned_equations(&rows(|label| &label.latex), width),
        typst: symlab_cas::print_typst_aligned_equations(&rows(|label| &label.typst), width),
        text: labels
            .iter()
            .zip(labelled)
            .map(|(label, (_, entry))| format!("{} = {}", label.text, entry.to_plain()))
            .collect::<Vec<_>>()
            .join("\n"),
    }
}

/// The non-zero entries of `matrix` with their labels for [`show_entries`], row by row.
pub fn labelled_entries(
    name: &str,
    matrix: &symlab_cas::Matrix,
) -> Vec<(String, symlab_cas::Expr)> {
    let is_vector = matrix.n_rows() == 1 || matrix.n_cols() == 1;
    let mut labelled = Vec::new();
    for row in 0..matrix.n_rows() {
        for col in 0..matrix.n_cols() {
            let entry = matrix[(row, col)];
            if entry.is_zero() {
                continue;
            }
            let label = if is_vector {
                format!("{name}_{}", row.max(col) + 1)
            } else if matrix.n_rows() > 9 || matrix.n_cols() > 9 {
                // A_{5,10}, not A_{510}: with ten or more rows or columns the indices need a
                // separator to be read unambiguously.
                format!("{name}_{},{}", row + 1, col + 1)
            } else {
                format!("{name}_{}{}", row + 1, col + 1)
            };
            labelled.push((label, entry));
        }
    }
    labelled
}

#[cfg(test)]
mod entry_tests {
    use symlab_cas::{Expr, Matrix, sym};

    use super::{aligned_entries_formula, labelled_entries};

    /// The entries of a matrix form one aligned display: one `&=` per entry, rows separated by
    /// line breaks, a long entry continued on indented lines that start with their sign.
    #[test]
    fn entries_are_shown_as_one_block_of_aligned_equations() {
        let [a, b] = [sym("a"), sym("b")];
        let square = Matrix::from_rows(vec![vec![a + b, Expr::zero()], vec![Expr::zero(), a * b]]);
        let formula = aligned_entries_formula(&labelled_entries("M", &square));
        assert_eq!(
            formula.latex,
            "\\begin{aligned} M_{11} &= a + b \\\\ M_{22} &= a b \\end{aligned}"
        );
        assert_eq!(formula.typst, "M_11 &= a + b \\\nM_22 &= a b");
        assert_eq!(formula.text, "M₁₁ = a + b\nM₂₂ = a·b");
        // Forty terms do not fit one line: the entry continues on lines of its own.
        let long: Expr = (1..=40)
            .map(|k| sym(&format!("x{k}")))
            .fold(Expr::zero(), |sum, x| sum + x);
        let formula = aligned_entries_formula(&[("f_1".to_string(), long), ("f_2".to_string(), a)]);
        let lines: Vec<&str> = formula.latex.split(" \\\\ ").collect();
        assert!(lines.len() > 3, "{}", formula.latex);
        assert!(
            lines[0].starts_with("\\begin{aligned} f_{1} &= x_{1} + "),
            "{}",
            lines[0]
        );
        assert!(lines[1].starts_with("&\\quad {}+ "), "{}", lines[1]);
        assert_eq!(*lines.last().unwrap(), "f_{2} &= a \\end{aligned}");
    }

    #[test]
    fn entries_are_labelled_by_position_and_zeros_are_left_out() {
        let [a, b] = [sym("a"), sym("b")];
        let square = Matrix::from_rows(vec![vec![a, Expr::zero()], vec![Expr::zero(), b]]);
        assert_eq!(
            labelled_entries("M", &square),
            vec![("M_11".to_string(), a), ("M_22".to_string(), b)]
        );
        let column = Matrix::column([Expr::zero(), a, b]);
        assert_eq!(
            labelled_entries("f", &column),
            vec![("f_2".to_string(), a), ("f_3".to_string(), b)]
        );
        let row = Matrix::row([a, b]);
        assert_eq!(
            labelled_entries("c", &row),
            vec![("c_1".to_string(), a), ("c_2".to_string(), b)]
        );
        let mut large = Matrix::zeros(10, 10);
        large[(4, 9)] = a;
        assert_eq!(
            labelled_entries("A", &large),
            vec![("A_5,10".to_string(), a)]
        );
    }
}

/// What `md!` uses: collects the formulas of [`math`] values while the prose is formatted.
///
/// `start` begins collecting; `finish` takes the formatted prose and the formulas and shows
/// them as one Markdown record.
#[derive(Debug)]
pub struct InlineMathCollector {
    _private: (),
}

impl InlineMathCollector {
    /// Begins collecting formulas for one piece of prose.
    pub fn start() -> InlineMathCollector {
        INLINE_MATH.with(|collected| *collected.borrow_mut() = Some(Vec::new()));
        InlineMathCollector { _private: () }
    }

    /// Shows `what` as a self-check line ([`show_check_line`]) with the formulas collected
    /// since `start`.
    pub fn finish_check(self, what: String) {
        let inline_math = INLINE_MATH
            .with(|collected| collected.borrow_mut().take())
            .unwrap_or_default();
        show_check_line(what, inline_math);
    }

    /// Shows `markdown` with the formulas collected since `start`.
    pub fn finish(self, markdown: String) {
        let inline_math = INLINE_MATH
            .with(|collected| collected.borrow_mut().take())
            .unwrap_or_default();
        emit(&Record::Markdown {
            markdown,
            inline_math,
        });
    }
}

/// Wraps a value so that `md!` typesets it as inline math; elsewhere it prints as plain text.
pub fn math<T: Typeset>(value: T) -> InlineMath {
    InlineMath {
        formula: value.typeset(),
    }
}

/// A formula to be placed inline in `md!` prose; see [`math`].
#[derive(Debug, Clone)]
pub struct InlineMath {
    formula: Formula,
}

impl fmt::Display for InlineMath {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        let placeholder = INLINE_MATH.with(|collected| {
            collected.borrow_mut().as_mut().map(|formulas| {
                formulas.push(self.formula.clone());
                math_placeholder(formulas.len() - 1)
            })
        });
        match placeholder {
            Some(placeholder) => formatter.write_str(&placeholder),
            None => formatter.write_str(&self.formula.text),
        }
    }
}

/// The HTML element that marks a self-check line in `md!` prose, and its end; the PDF renderer
/// turns the same element into its `symlab-check` box, so no record kind of its own is needed.
pub use symlab_outputs::pdf_exchange::{CHECK_LINE_END, CHECK_LINE_START};

/// Shows `what` as a self-check line below the block: "checked: …" set apart from the prose.
///
/// `what` is Markdown (as in `md!`) saying what was compared with what; it must not start with
/// "checked". The [`checked!`](crate::checked) macro asserts a condition and calls this.
pub fn show_check_line(what: String, inline_math: Vec<Formula>) {
    emit(&Record::Markdown {
        markdown: format!("{CHECK_LINE_START}checked: {what}{CHECK_LINE_END}"),
        inline_math,
    });
}

/// `show!(check)` or `show!("F(s)", check)` shows the check an engine operation passed (the
/// `check` of a `*_verified` result) as a self-check line, after the result it confirmed.
impl Show for symlab_cas::Check {
    fn to_record(&self, label: Option<&str>) -> Record {
        let sentence = escape_markdown(&self.to_string());
        let markdown = match label {
            Some(label) => format!(
                "{CHECK_LINE_START}{} — {sentence}{CHECK_LINE_END}",
                escape_markdown(label)
            ),
            None => format!("{CHECK_LINE_START}{sentence}{CHECK_LINE_END}"),
        };
        Record::Markdown {
            markdown,
            inline_math: Vec::new(),
        }
    }
}

/// Text made safe to stand in Markdown as itself: every ASCII punctuation character that
/// Markdown or the prose math could read as markup is escaped with a backslash.
pub fn escape_markdown(text: &str) -> String {
    let mut escaped = String::with_capacity(text.len());
    for character in text.chars() {
        if "\\`*_{}[]<>()#+-!|$~&".contains(character) {
            escaped.push('\\');
        }
        escaped.push(character);
    }
    escaped
}

/// What `checked!` calls when its condition is false: the block fails with the message.
#[doc(hidden)]
pub fn check_failed(message: String) -> ! {
    panic!("self-check failed: {message}")
}

#[cfg(test)]
mod reference_label_tests {
    use super::{Show, labelled_record};
    use symlab_outputs::Record;

    #[test]
    fn a_formula_carries_its_label_and_text_cannot() {
        let record = labelled_record(47.to_record(Some("x")), "eq-x");
        assert_eq!(record.reference_label(), Some("eq-x"));
        let Record::Failure { message, .. } = labelled_record("words".to_record(None), "eq-w")
        else {
            panic!("text cannot be numbered");
        };
        assert!(message.contains("`label = \"eq-w\"`"), "{message}");
    }
}

#[cfg(test)]
mod check_line_tests {
    use symlab_cas::{Check, CheckMethod};

    use super::{CHECK_LINE_END, CHECK_LINE_START, Show, escape_markdown};
    use symlab_outputs::Record;

    #[test]
    fn an_engine_check_becomes_one_marked_markdown_line_with_its_text_escaped() {
        let check = Check::Exact {
            method: CheckMethod::InverseTransform,
        };
        let Record::Markdown { markdown, .. } = check.to_record(Some("F(s)")) else {
            panic!("a check line is Markdown");
        };
        assert!(markdown.starts_with(CHECK_LINE_START), "{markdown}");
        assert!(markdown.ends_with(CHECK_LINE_END), "{markdown}");
        assert!(
            markdown.contains(r"checked: L⁻¹\{F\} − f simplifies to 0"),
            "{markdown}"
        );
        assert!(markdown.contains(r"F\(s\) — "), "{markdown}");
    }

    #[test]
    fn markdown_characters_are_escaped_and_others_kept() {
        assert_eq!(escape_markdown("a*b_c <x> $y$ ∫"), r"a\*b\_c \<x\> \$y\$ ∫");
    }
}
