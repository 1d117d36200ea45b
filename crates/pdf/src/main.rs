//! `mdbook-symlab-pdf`: the PDF renderer as a program, for a stock `mdbook build`.
//!
//! mdBook runs the `command` of `[output.pdf]` with the render context as JSON on standard input
//! and the output directory (`<build-dir>/pdf`) as the working directory; this program writes the
//! PDF there. The `symlab` CLI links the same renderer in and does not need this program.

use anyhow::{Context, Result};
use mdbook_renderer::{RenderContext, Renderer};
use symlab_pdf::PdfRenderer;

fn main() {
    if let Err(error) = run() {
        eprintln!("error: {error}");
        for cause in error.chain().skip(1) {
            eprintln!("  caused by: {cause}");
        }
        std::process::exit(1);
    }
}

fn run() -> Result<()> {
    let context = RenderContext::from_json(std::io::stdin().lock())
        .context("reading the render context mdBook sends on standard input")?;
    PdfRenderer.render(&context).context("rendering the PDF")?;
    Ok(())
}
