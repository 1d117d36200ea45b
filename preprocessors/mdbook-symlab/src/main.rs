//! The `mdbook-symlab` binary: the symlab preprocessor for a stock `mdbook build`.
//!
//! mdBook calls it as `mdbook-symlab supports <renderer>` (exit 0 when supported) and then
//! with the book as JSON on standard input, expecting the processed book as JSON on standard
//! output.

use std::io::Write;

use anyhow::Context;
use mdbook_preprocessor::Preprocessor;
use mdbook_symlab::SymlabPreprocessor;

fn main() {
    let arguments: Vec<String> = std::env::args().skip(1).collect();
    if arguments.first().map(String::as_str) == Some("supports") {
        let renderer = arguments.get(1).map(String::as_str).unwrap_or_default();
        std::process::exit(if mdbook_symlab::supports_renderer(renderer) {
            0
        } else {
            1
        });
    }
    if let Err(error) = preprocess() {
        eprintln!("error: {error}");
        for cause in error.chain().skip(1) {
            eprintln!("  caused by: {cause}");
        }
        std::process::exit(1);
    }
}

fn preprocess() -> anyhow::Result<()> {
    let (context, book) = mdbook_preprocessor::parse_input(std::io::stdin())
        .context("reading the book from mdBook")?;
    let processed = SymlabPreprocessor::new().run(&context, book)?;
    let mut stdout = std::io::stdout().lock();
    serde_json::to_writer(&mut stdout, &processed).context("writing the processed book")?;
    stdout.flush().context("writing the processed book")?;
    Ok(())
}
